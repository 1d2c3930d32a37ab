# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The launch layer: a checked case becomes a run directory and a running job.

    environment.py  OpenFOAM's environment, the solver binary, versions, tool runs
    prepare.py      the run directory: case.json, the OpenFOAM case, mesh, bed, decomposition
    failures.py     which side died or blew up, from the job's output and logs
    run.py          the MPMD job YADE : scourFoam (or the fluid alone), watched to its end
    resume.py       continuing a killed run from its newest consistent checkpoint
"""
