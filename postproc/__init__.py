"""Post-processing of coupled runs: readers of the run directory's outputs."""
