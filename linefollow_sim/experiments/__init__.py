"""Experiments over many runs: Section V calibration lines and the Table I experiment."""
