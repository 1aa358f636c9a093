"""Simulator-side judgement of a run: grading against the truth, and the report."""
