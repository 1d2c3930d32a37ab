# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour yade` runs a user's FoamCoupling script through this file, unchanged (runpy),
with the checks the job cannot make from outside, at the first O.run(): a YADE periodic
cell must be matched by the fluid (FoamCoupling sends positions wrapped into the cell,
so a grain crossing it jumps across the fluid unless the fluid box is joined the same
way: domain.periodic, cyclic patches, along axes where the box spans the cell from 0),
exactly 10 coupled grains are refused when the fluid ends on killMPI()'s 10, and
initMPI() must come before FoamCoupling and before mpi4py. A recorder's output folder
inside the run folder is made if missing.

    /usr/bin/python3 -u yade_scripts/script_guard.py SCRIPT.py [ARGS...]
"""
import builtins
import importlib
import json
import os
import runpy
import sys

REFUSED = "[scour-guard] REFUSED"


def _case():
    """The run's case.json ({} if unknown)."""
    try:
        with open(os.environ["SCOUR_CASE"]) as fh:
            return json.load(fh)
    except (KeyError, OSError, ValueError):
        return {}


def _terminate_signal():
    """The fluid's terminate signal, from the run's case.json ('ten' if unknown)."""
    return _case().get("coupling", {}).get("terminate_signal", "ten")


AXES = "xyz"


def _periodic_mismatch(omega):
    """Why the fluid does not match YADE's periodic cell, or '' when it does: the fluid
    box joined (domain.periodic) along some axes, on each of them spanning the cell from
    0 (the wrapped positions lie in [0, L)), and the cell not sheared. The other axes
    are the script's to bound with walls, as in a closed box."""
    dom = _case().get("domain", {})
    axes = dom.get("periodic", "")
    if not axes:
        return ("O.periodic = True with FoamCoupling, but this fluid case has no cyclic "
                "patches, so a grain crossing the periodic cell would jump across the "
                "fluid: join the fluid box the same way (domain.periodic, e.g. 'xz', over "
                "the cell's size from 0) or bound the scene with walls instead")
    h = omega.cell.hSize
    if any(abs(h[i][j]) > 1e-12 * abs(h[i][i]) for i in range(3) for j in range(3) if i != j):
        return ("O.periodic = True with a sheared or rotated cell: the fluid's cyclic "
                "patches join the faces of a box; give O.cell.setBox(Lx, Ly, Lz)")
    for a in axes:
        k = AXES.index(a)
        L, lo, hi = h[k][k], dom["min_m"][k], dom["max_m"][k]
        if abs(lo) > 1e-9 * L or abs(hi - L) > 1e-9 * L:
            return (f"O.periodic = True: the cell spans {a} = [0, {L:g}] m but the fluid box "
                    f"joined along {a} (domain.periodic = {axes!r}) spans [{lo:g}, {hi:g}] m: "
                    f"set domain.min_m[{k}] = 0 and domain.max_m[{k}] = {L!r}")
    return ""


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

    # what the script's `import *` will bind: yadeimport's, and the same function that
    # yade.utils (and yade._utils) export, so `from yade.utils import *` after
    # `from yadeimport import *` (YADE's own examples) binds the checked one too
    for mod in list(sys.modules.values()):
        if mod is not None and getattr(mod, "initMPI", None) is init:
            mod.initMPI = checked_init
    get_rank = yadeimport.yade.wrapper.FoamCoupling.getRank

    def checked_get_rank(self, *a, **k):
        _require_init()
        return get_rank(self, *a, **k)

    yadeimport.yade.wrapper.FoamCoupling.getRank = checked_get_rank


def _require_init():
    if not _INIT["called"]:
        _refuse(f"FoamCoupling was used before initMPI() (or initMPI() is missing): {FIX_INIT}")


def _make_output_folders(omega):
    """A recorder writing into a folder of the run that does not exist yet gets it made
    (YADE's FoamCoupling examples expect `mkdir yadep` by hand for their VTKRecorder;
    VTK then only logs an error per write and records nothing). Relative paths inside
    the run folder only: nothing is made elsewhere."""
    for e in omega.engines:
        for attr in ("fileName", "file"):        # VTKRecorder, Recorder (e.g. ForceRecorder)
            name = getattr(e, attr, None)
            if not isinstance(name, str):
                continue
            folder = os.path.dirname(name)
            if not folder or os.path.isabs(folder) or ".." in folder.split(os.sep):
                continue
            if not os.path.isdir(folder):
                os.makedirs(folder, exist_ok=True)
                print(f"[scour-guard] made {folder}/ in the run folder for "
                      f"{type(e).__name__}.{attr} = {name!r}", flush=True)


def _check_before_run(omega):
    _make_output_folders(omega)
    couplings = [e for e in omega.engines if type(e).__name__ == "FoamCoupling"]
    if not couplings:
        return
    _require_init()
    if omega.periodic:
        why = _periodic_mismatch(omega)
        if why:
            _refuse(why)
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
    # __builtins__ the module, as in a script run directly (exec would give the dict):
    # YADE binds engine labels with `__builtins__.<label> = ...` in __main__
    runpy.run_path(script, init_globals={"__builtins__": builtins}, run_name="__main__")


if __name__ == "__main__":
    main()
