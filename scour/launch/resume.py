# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Continuing a killed sand-bed run from the newest checkpoint that both sides hold whole."""
from __future__ import annotations

import re
import shutil
from pathlib import Path

from scour import case as case_mod
from scour.core import checkpoint_files
from scour.core.errors import RunError

from .run import launch


def _times_in(d: Path, probe: str) -> dict:
    out = {}
    if d.is_dir():
        for p in d.iterdir():
            try:
                t = float(p.name)
            except ValueError:
                continue
            if t > 0 and (p / probe).exists():
                out[round(t, 9)] = p.name
    return out


FLUID_WRITE_MARKER = "write.complete"   # scourFoam writes it after a time's fields


def fluid_times_written(fluid: Path) -> dict:
    """{t: time name} of the fluid times written whole on every rank.

    scourFoam puts FLUID_WRITE_MARKER into a time directory after all its fields,
    so a time cut short by a kill is not offered for a restart. Runs from before
    the marker (no time carries one) fall back to the times holding U."""
    bases = sorted(fluid.glob("processor*")) or [fluid]
    per_rank = [_times_in(b, FLUID_WRITE_MARKER) for b in bases]
    if not any(per_rank):
        per_rank = [_times_in(b, "U") for b in bases]
    return {t: n for t, n in per_rank[0].items() if all(t in r for r in per_rank)}


def resume_point(run_dir: Path) -> tuple:
    """(time name, t) of the newest checkpoint both sides hold, or a RunError."""
    ck = {}
    for f in (run_dir / "yade" / "checkpoints").glob("*.json"):
        if checkpoint_files.scene_file(f.parent, f.name[:-5]):
            ck[round(float(f.name[:-5]), 9)] = f.name[:-5]
    ft = fluid_times_written(run_dir / "fluid")
    common = sorted(set(ck) & set(ft))
    if not common:
        raise RunError(f"{run_dir}: no checkpoint held by both sides (YADE: "
                       f"{sorted(ck)}, fluid: {sorted(ft)}); start the run again")
    t = common[-1]
    return ck[t], ft[t], t


def resume(run_dir: Path, echo=True) -> dict:
    """Continue a killed sand-bed run from its newest consistent checkpoint."""
    run_dir = Path(run_dir).resolve()
    if not (run_dir / "case.json").exists():
        raise RunError(f"{run_dir} is not a run directory (no case.json)")
    case = case_mod.load(run_dir / "case.json")
    yname, fname, t = resume_point(run_dir)
    fluid = run_dir / "fluid"
    # drop what lies beyond the checkpoint, on both sides
    for base in [fluid] + sorted(fluid.glob("processor*")):
        for name_t, name in _times_in(base, "").items():
            if name_t > t:
                shutil.rmtree(base / name)
    for f in (run_dir / "yade" / "grains").glob("*.csv"):
        try:
            if float(f.name[:-4]) > t + 1e-9:
                f.unlink()
        except ValueError:
            pass
    ctrl = fluid / "system" / "controlDict"
    ctrl.write_text(re.sub(r"startFrom\s+\w+;", "startFrom latestTime;", ctrl.read_text()))
    if echo:
        print(f"[scour] resuming {run_dir} at t = {t:g} s", flush=True)
    return launch(case, run_dir, echo=echo, resume_t=yname)
