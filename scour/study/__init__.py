# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The study layer: parameter sweeps over ordinary runs.

    spec.py       a study file (TOML or CSV) -> checked, expanded runs
    layout.py     where each run lives, its state and status files
    sweep.py      running the runs (concurrency, progress, ETA) and `scour sweep`
    aggregate.py  results.csv, S/D plots, every run's final bed on one grid
"""
