# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour yade` runs a user's FoamCoupling script through this file, unchanged (runpy),
with the checks the job cannot make from outside, at the first O.run(): a YADE periodic
cell is refused (scourFoam's meshes are closed boxes or the pile channel, with no cyclic
patches; FoamCoupling sends positions wrapped into the cell, so a grain crossing it
would jump across the fluid), and so are exactly 10 coupled grains when the fluid ends
on killMPI()'s 10; and initMPI() must come before FoamCoupling and before mpi4py.

    /usr/bin/python3 -u yade_scripts/script_guard.py SCRIPT.py [ARGS...]
"""
import importlib
import json
import os
import runpy
import sys

REFUSED = "[scour-guard] REFUSED"


def _terminate_signal():
    """The fluid's terminate signal, from the run's case.json ('ten' if unknown)."""
    try:
        with open(os.environ["SCOUR_CASE"]) as fh:
            return json.load(fh)["coupling"]["terminate_signal"]
    except (KeyError, OSError, ValueError):
        return "ten"


_INIT = {"called": False}
FIX_INIT = ("call initMPI() right after `from yadeimport import *`, before FoamCoupling "
            "and before importing mpi4py")


def _refuse(why):
    print(f"{REFUSED} {why}", flush=True)
    mpi = sys.modules.get("mpi4py.MPI")
    if mpi is not None and mpi.Is_initialized() and not mpi.Is_finalized():
        mpi.COMM_WORLD.Abort(4)
    # MPI not up: a rank that ends without it makes mpiexec stop the job
    os._exit(4)


def _guard_init(yadeimport):
    """initMPI() must come first: mpi4py imported before it has initialised MPI already
    (Open MPI then aborts, and under load its message can be lost)."""
    init = yadeimport.initMPI

    def checked_init(*a, **k):
        mpi = sys.modules.get("mpi4py.MPI")
        if mpi is not None and mpi.Is_initialized():
            _refuse(f"mpi4py was imported before initMPI() (mpi4py initialises MPI on "
                    f"import): {FIX_INIT}")
        _INIT["called"] = True
        return init(*a, **k)

    yadeimport.initMPI = checked_init      # what the script's `import *` will bind
    get_rank = yadeimport.yade.wrapper.FoamCoupling.getRank

    def checked_get_rank(self, *a, **k):
        _require_init()
        return get_rank(self, *a, **k)

    yadeimport.yade.wrapper.FoamCoupling.getRank = checked_get_rank


def _require_init():
    if not _INIT["called"]:
        _refuse(f"FoamCoupling was used before initMPI() (or initMPI() is missing): {FIX_INIT}")


def _check_before_run(omega):
    couplings = [e for e in omega.engines if type(e).__name__ == "FoamCoupling"]
    if not couplings:
        return
    _require_init()
    if omega.periodic:
        _refuse("O.periodic = True with FoamCoupling: scourFoam has no cyclic fluid mesh, so "
                "a grain crossing the periodic cell would jump across the fluid; bound the "
                "scene with walls instead")
    if len(couplings[0].getIdList()) == 10 and _terminate_signal() == "ten":
        _refuse("exactly 10 coupled grains: YADE 2023.02a's killMPI() sends 10 too, so the "
                "fluid would take the first exchange for the end of the run; couple another "
                "number of grains (or end the script with a negative count and set "
                "coupling.terminate_signal = negative)")


def main():
    script, args = sys.argv[1], sys.argv[2:]
    # YADE reads and strips sys.argv on import: it sees what it would see run directly
    sys.argv = [script, *args]
    yadeimport = importlib.import_module("yadeimport")   # YADE up, as the script's would
    import yade.wrapper
    sys.argv = [script, *args]
    _guard_init(yadeimport)
    run = yade.wrapper.Omega.run

    def checked_run(self, *a, **k):
        _check_before_run(self)
        return run(self, *a, **k)

    yade.wrapper.Omega.run = checked_run
    sys.path.insert(0, os.path.dirname(os.path.abspath(script)))
    runpy.run_path(script, run_name="__main__")


if __name__ == "__main__":
    main()
