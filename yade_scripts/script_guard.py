# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour yade` runs a user's FoamCoupling script through this file, unchanged (runpy),
with one check the job cannot make from outside: a YADE periodic cell is refused at the
first O.run(), because scourFoam's meshes are closed boxes or the pile channel, with no
cyclic patches; FoamCoupling sends positions wrapped into the cell, so a grain crossing
it would jump across the fluid.

    /usr/bin/python3 -u yade_scripts/script_guard.py SCRIPT.py [ARGS...]
"""
import importlib
import os
import runpy
import sys

REFUSED = "[scour-guard] REFUSED"


def _check_before_run(omega):
    if omega.periodic and any(type(e).__name__ == "FoamCoupling" for e in omega.engines):
        print(f"{REFUSED} O.periodic = True with FoamCoupling: scourFoam has no cyclic fluid "
              f"mesh, so a grain crossing the periodic cell would jump across the fluid; "
              f"bound the scene with walls instead", flush=True)
        from mpi4py import MPI   # only now: initMPI() has run (FoamCoupling is up)
        MPI.COMM_WORLD.Abort(4)


def main():
    script, args = sys.argv[1], sys.argv[2:]
    # YADE reads and strips sys.argv on import: it sees what it would see run directly
    sys.argv = [script, *args]
    importlib.import_module("yadeimport")   # YADE up, as the script's own import would
    import yade.wrapper
    sys.argv = [script, *args]
    run = yade.wrapper.Omega.run

    def checked_run(self, *a, **k):
        _check_before_run(self)
        return run(self, *a, **k)

    yade.wrapper.Omega.run = checked_run
    sys.path.insert(0, os.path.dirname(os.path.abspath(script)))
    runpy.run_path(script, run_name="__main__")


if __name__ == "__main__":
    main()
