# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The usual mistakes of a user's FoamCoupling script (`scour yade`), told from the job's
output: the side, what went wrong and the fix. '' when none is recognised (the general
explanation in failures.py then applies).

Each signature is what Open MPI, YADE or our solver printed when the mistake was made on
purpose in a copy of yade_scripts/examples/plain_foamcoupling.py
(tests/integration/test_user_script.py)."""
from __future__ import annotations

import re
from pathlib import Path

FIX_INIT = ("call initMPI() right after `from yadeimport import *`, before FoamCoupling "
            "and before importing mpi4py")


def explain(output: str, run_dir: Path, script: str) -> str:
    name = Path(script).name
    refused = re.search(r"\[scour-guard\] REFUSED (.*)", output)
    if refused:
        return f"the YADE script {name} is refused: {refused.group(1).strip()}"
    if "attempted to initialize" in output and "more than once" in output:
        return (f"the YADE script {name} initialised MPI twice: mpi4py was imported before "
                f"initMPI() (mpi4py initialises MPI on import); {FIX_INIT}")
    if re.search(r"called before MPI_INIT was invoked|before MPI_INIT completed", output):
        return f"the YADE script {name} used MPI before initMPI() (or never called it): {FIX_INIT}"
    if re.search(r"shared_ptr<T>::operator->\(\).*T = yade::Sphere", output):
        return (f"the id list of {name} holds a body that is not a sphere (FoamCoupling reads "
                f"the radius of every listed body): give setIdList the ids of spheres only")
    raised = _raised(output, name)
    if raised:
        return raised
    if "exited without calling \"finalize\"" in output or \
            "exited without calling 'finalize'" in output:
        return (f"the YADE script {name} ended without killMPI(): end it with "
                f"fluidCoupling.killMPI() (it tells the fluid to stop, then finalises MPI)")
    return ""


def warnings(run_dir: Path, script: str) -> list:
    """Mistakes a script run survives, told after it ended: no grain coupled on any
    exchange (no id list), YADE's clock drifting from the fluid's."""
    out, name = [], Path(script).name
    counts, drift = [], ""
    for log in sorted(Path(run_dir).glob("log.scourFoam.*")):
        text = log.read_text(errors="replace")
        counts += [int(n) for n in re.findall(r"^Coupling: (\d+) grains, stage", text, re.M)]
        m = re.search(r"^\s*(YADE dt .* the clocks drift apart)", text, re.M)
        drift = drift or (m.group(1) if m else "")
    if counts and max(counts) == 0:
        out.append(f"the fluid saw no coupled grain on any exchange: {name} set no id list "
                   f"(fluidCoupling.setIdList(ids)), so nothing felt the fluid")
    if drift:
        out.append(f"{drift} ({name}: set O.dt = dt_fluid / N, a hair below, and keep it "
                   f"fixed)")
    return out


def explain_stall(run_dir: Path, script: str) -> str:
    """A stalled script run whose fluid had already ended on the terminate signal at the
    first exchange: 10 coupled grains read as killMPI()'s 10."""
    for log in sorted(run_dir.glob("log.scourFoam.*")):
        if "YADE ended the run after 0 exchanges" in log.read_text(errors="replace"):
            return (f"the fluid ended at the first exchange, on what it took for killMPI()'s "
                    f"terminate signal: {Path(script).name} coupled exactly 10 grains, a count "
                    f"YADE 2023.02a's killMPI() also sends. Couple another number of grains "
                    f"(or end the script with a negative count and set "
                    f"coupling.terminate_signal = negative)")
    return ""


def _raised(output: str, name: str) -> str:
    """The script's own exception: its type and message, and the script's deepest line."""
    i = output.rfind("Traceback (most recent call last):")
    if i < 0:
        return ""
    tb = output[i:].splitlines()
    lines = [ln for ln in tb if ln.startswith("  File ")]
    where = [re.search(r'File "([^"]+)", line (\d+)', ln) for ln in lines]
    mine = [m for m in where if m and Path(m.group(1)).name == name]
    exc = next((ln.strip() for ln in tb[1:] if ln and not ln.startswith(" ")), "")
    if not mine and not exc:
        return ""
    at = f" at {name} line {mine[-1].group(2)}" if mine else ""
    return (f"the YADE script {name} raised {exc or 'an exception'}{at}; mpiexec stopped "
            f"the fluid (the traceback is in log.yade)")
