"""The simulation: the run spec, the loop that steps world and firmware, the run log."""
