# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A run directory from a case: case.json, the OpenFOAM case and its mesh, the sand bed
(deposited once per parameter set and cached in runs/beds/), the decomposition."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import time
from pathlib import Path

from scour import case as case_mod
from scour.core import lifeline
from scour.core.errors import RunError
from scour.core.paths import BED_CACHE, BUILD, ROOT, SYSTEM_PYTHON, YADE_SCRIPTS
from scour.foam import render_foam

from .environment import foam_env, run_tool, yadeimport_link


def check_out(run_dir, option: str = "--out") -> Path:
    """Refuse, before anything is started, a run directory prepare() could not use: a
    file, a folder under a file, or a non-empty folder that is not a run of ours."""
    p = Path(run_dir)
    try:
        up = next(a for a in [p, *p.parents] if a.exists())
        if not up.is_dir():
            raise case_mod.CaseError(f"{option} {p}: {up} is a file, not a folder")
        if p.is_dir() and any(p.iterdir()) and not (p / "case.json").exists():
            raise case_mod.CaseError(f"{option} {p} exists and is not a run directory (no "
                                     f"case.json); choose another {option}")
    except (OSError, ValueError) as e:
        if isinstance(e, case_mod.CaseError):
            raise
        raise case_mod.CaseError(f"{option} {p}: cannot be used: {e}") from None
    return p


def prepare(case: case_mod.Case, run_dir: Path) -> Path:
    """Write the run directory and mesh the fluid case."""
    run_dir = fresh_run_dir(run_dir)
    case_mod.save_json(case, run_dir / "case.json")
    fluid = make_fluid(case, run_dir / "fluid", run_dir, coupled=not case.fluid_only)
    if case.scene.kind in ("sand_bed", "periodic_bed"):
        deposit_bed(run_dir)
    if case.run.fluid_ranks > 1:
        decompose(fluid, run_dir)
    return fluid


def fresh_run_dir(run_dir) -> Path:
    """run_dir, checked (check_out) and made; a previous run of ours there loses its
    fluid/, yade/ and logs, so no stale time or processor folders mix with the new run's."""
    run_dir = check_out(run_dir)
    if run_dir.exists() and any(run_dir.iterdir()):
        for name in ("fluid", "yade"):
            shutil.rmtree(run_dir / name, ignore_errors=True)
        for log in run_dir.glob("log.*"):
            log.unlink()
    run_dir.mkdir(parents=True, exist_ok=True)
    return run_dir


def make_fluid(case: case_mod.Case, fluid_dir: Path, log_dir: Path, coupled: bool = True) -> Path:
    """The OpenFOAM case of a case: constant/, system/, the mesh and 0/ (logs in log_dir)."""
    fluid = render_foam.write_case(case, fluid_dir, coupled=coupled)
    run_tool(["blockMesh", "-case", str(fluid)], log_dir, log_dir / "log.blockMesh", foam_env())
    render_foam.write_fields(case, fluid)
    return fluid


def decompose(fluid_dir: Path, log_dir: Path) -> None:
    """processor*/ for `-parallel` (system/decomposeParDict holds the rank count)."""
    run_tool(["decomposePar", "-force", "-case", str(fluid_dir)], log_dir,
             log_dir / "log.decomposePar", foam_env())


DEPOSIT_SCRIPT = YADE_SCRIPTS / "deposit_bed.py"


def deposit_bed(run_dir: Path) -> None:
    """The sand bed, deposited once per parameter set and cached (runs/beds/)."""
    env = dict(os.environ)
    env.update(SCOUR_CASE=str(run_dir / "case.json"),
               SCOUR_BED_CACHE=os.environ.get("SCOUR_BED_CACHE", str(BED_CACHE)),
               PYTHONPATH=f"{BUILD / 'yadeimport'}:{ROOT}", SAND_BED_DEBUG="1")
    yadeimport_link()
    log = run_dir / "log.deposit"
    with open(log, "w") as fh:
        # yadeimport reads -j from argv: OpenMP threads of the deposition
        threads = str(json.loads((run_dir / "case.json").read_text())["run"]["yade_threads"])
        proc = subprocess.Popen(lifeline.wrap([SYSTEM_PYTHON, "-u", str(DEPOSIT_SCRIPT),
                                               "-j", threads]),
                                cwd=run_dir,
                                env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True)
        last = 0.0
        for line in proc.stdout:
            fh.write(line)
            fh.flush()
            # progress at most every 10 s of wall time
            if line.startswith("[deposit]") or "ERROR" in line or time.time() - last > 10:
                print(line, end="", flush=True)
                last = time.time()
        rc = proc.wait()
    if rc != 0:
        tail = "".join(log.read_text().splitlines(True)[-15:])
        raise RunError(f"bed deposition failed (exit {rc}); see {log}:\n{tail}")
