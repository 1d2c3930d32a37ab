# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The launch layer: a checked case becomes a run directory and a running job.

    environment.py  OpenFOAM's environment, the solver binary, versions, tool runs
    prepare.py      the run directory: case.json, the OpenFOAM case, mesh, bed, decomposition
    processes.py    a running job's processes from /proc: which rank, stopped or not, SIGKILL
    failures.py     which side died, blew up or hung, or the disk filled up, and where to look
    run.py          the MPMD job YADE : scourFoam (or the fluid alone), watched to its end
    resume.py       continuing a killed run from its newest consistent checkpoint
    resume_point.py which checkpoint both sides hold whole (fluid files checked to their end)
"""
