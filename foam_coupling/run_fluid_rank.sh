#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
# One fluid rank of the MPMD job: exec the solver with its output in a log of
# its own (log.scourFoam.<world rank>). exec keeps the PID, so mpiexec sees the
# solver itself die or end.
#   run_fluid_rank.sh SOLVER FLUID_CASE_DIR RUN_DIR [-parallel]
# The solver finds libyadeCoupling.so through LD_LIBRARY_PATH (build/lib, from
# build/foam_env.sh), which mpiexec hands to this rank (scour/run.py).
solver=$1; fluid=$2; run=$3; shift 3
# setpriv --pdeathsig: the solver is killed when mpiexec dies (scour/lifeline.py)
die_with_mpiexec=()
command -v setpriv > /dev/null && die_with_mpiexec=(setpriv --pdeathsig KILL --)
exec "${die_with_mpiexec[@]}" "$solver" -case "$fluid" "$@" \
    > "$run/log.scourFoam.${OMPI_COMM_WORLD_RANK:-1}" 2>&1
