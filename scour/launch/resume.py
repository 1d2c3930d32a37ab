# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Continuing a killed sand-bed run from the newest checkpoint that both sides hold whole."""
from __future__ import annotations

import re
import shutil
from pathlib import Path

from scour import case as case_mod
from scour.core import checkpoint_files
from scour.core.paths import existing_run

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
    """(time name, t) of the newest checkpoint both sides hold, or a CaseError."""
    ck = {}
    for f in (run_dir / "yade" / "checkpoints").glob("*.json"):
        if checkpoint_files.scene_file(f.parent, f.name[:-5]):
            ck[round(float(f.name[:-5]), 9)] = f.name[:-5]
    ft = fluid_times_written(run_dir / "fluid")
    common = sorted(set(ck) & set(ft))
    if not common:
        # nothing to continue from: refused before anything is launched (exit 2)
        raise case_mod.CaseError(f"{run_dir}: no checkpoint held by both sides (YADE: "
                                 f"{sorted(ck)}, fluid: {sorted(ft)}); start the run again")
    t = common[-1]
    return ck[t], ft[t], t


def resume(run_dir: Path, echo=True) -> dict:
    """Continue a killed sand-bed run from its newest consistent checkpoint."""
    run_dir = existing_run(run_dir, "scour run --resume").resolve()
    case = case_mod.load(run_dir / "case.json")
    if case.scene.kind != "sand_bed":
        raise case_mod.CaseError(f"{run_dir} is a {case.scene.kind!r} run: only a sand-bed run "
                                 f"(scene.kind = 'sand_bed') writes checkpoints to resume from")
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
