# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""YADE side of a coupled run: build the scene of a case and exchange with scourFoam.

Launched by `scour run` (scour/launch/run.py), never by hand:

    mpiexec --oversubscribe -n 1 /usr/bin/python3 -u yade_scripts/run_coupled.py -j N \
          : -n K scourFoam -case RUN/fluid [-parallel]

The case comes from the resolved JSON named by $SCOUR_CASE (YADE's argparse eats
command-line options). Output goes to $SCOUR_RUN_DIR/yade/. Wall time: seconds for
the test cases; the DEM dominates for beds (see docs/).

Every part of the run is a function of yade_scripts/scour_yade.py, the library a
user's own script calls too (docs/user-scripts.md): this file only puts them in order.
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import quick_import  # noqa: E402,F401  (before YADE: its start-up without IPython)
from yadeimport import O, initMPI  # noqa: E402  (YADE via yade-double)

CASE = json.load(open(os.environ["SCOUR_CASE"]))
OUT = os.path.join(os.environ["SCOUR_RUN_DIR"], "yade")
os.makedirs(OUT, exist_ok=True)
T0 = time.time()

initMPI()                     # the one collective split YADE takes part in (colour 2)
from mpi4py import MPI        # noqa: E402,F401  only after initMPI(): MPI is up already

from scour.core import lifeline  # noqa: E402  (repo root on path)
from scour.core.atomic import write_json  # noqa: E402

lifeline.die_with_parent()    # with mpiexec: a killed `scour run` leaves no DEM running
import scour_yade as sy  # noqa: E402  (the library: every part below is one of its functions)


def main():
    O.reset()
    resumed = sy.resume_checkpoint(OUT)
    run = sy.CoupledRun(CASE, out_dir=OUT, resumed=resumed)
    run.T0 = T0
    if resumed is not None:
        ids = resumed["ids"]
        sy.log(f"resumed from checkpoint {os.environ['SCOUR_RESUME_T']}: "
               f"t = {resumed['t_s']:.6g} s, iteration {resumed['iter']}, {len(ids)} coupled")
    else:
        ids = sy.build_scene(CASE)
    O.dt = CASE["derived"]["dt_dem_s"]
    sy.log(f"scene {CASE['scene']['kind']}: {len(ids)} coupled grains, dt_dem = {O.dt:.6g} s, "
           f"{run.N} DEM steps per exchange, {O.numThreads} OpenMP thread(s)")
    if resumed is None:
        sy.settle(run, ids)

    run.fc = sy.coupling_engine(CASE, ids)
    sy.coupled_engines(run)
    if CASE["scene"]["kind"] == "sand_bed":
        sy.bed_account(run)
        sy.recorder(run)
        sy.spin_up(run, ids)
        sy.freezing(run)
    elif CASE["scene"]["kind"] == "periodic_bed":
        sy.spin_up(run, ids)
        sy.transport(run, ids)
    run.start_clock()             # coupled t = 0 here (after the settling)
    if run.bed is not None:
        sy.checkpointer(run)
    sy.blowup_guard(run)
    sy.probe_trajectory(run, ids)

    sy.run_to_end(run)
    sy.finish(run)
    fcp = run.fc
    n_exchanges = sy.n_exchange_steps(run) + 1
    final = {"iterations": O.iter, "exchanges": n_exchanges, "lost_bodies": sorted(run.lost),
             "foam_dt_s": fcp.foamDeltaT, "exchange_interval": fcp.dataExchangeInterval,
             "wall_s": time.time() - T0,
             "freezing": run.freezer.counts() if run.freezer is not None else None,
             "grains": [{"id": b, "pos": list(O.bodies[b].state.pos),
                         "vel": list(O.bodies[b].state.vel)} for b in ids
                        if CASE["scene"]["kind"] not in ("sand_bed", "periodic_bed")]}
    write_json(os.path.join(OUT, "final.json"), final)
    sy.log(f"done: {n_exchanges} exchanges, interval {fcp.dataExchangeInterval}, "
           f"wall {final['wall_s']:.1f} s")
    return run


if __name__ == "__main__":
    try:
        run = main()
    except BaseException as e:
        sy.abort_mpi(e, OUT)
    sy.end_mpi(run)
