# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The bench layer: run time against error, ours beside a peer on the same case.

    timings.py    wall-time shares of a finished run, from its logs
    profile.py    `scour bench profile|exchange`
    settling.py   `scour bench settling`: ours and DPMFoam, same mesh and dt
    pareto.py     `scour bench settling --pareto`
    scour_case.py `scour bench scour`
    stability.py  `scour bench stability`: which steps and stiffnesses blow up
"""
