# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Continuing a killed sand-bed run from the newest checkpoint that both sides hold whole."""
from __future__ import annotations

import re
import shutil
from pathlib import Path

from scour import case as case_mod
from scour.core import checkpoint_files
from scour.core.atomic import write_text
from scour.core.paths import existing_run

# re-exported: the tests and scour/study read them here
from .resume_point import (FLUID_WRITE_MARKER, _times_in, fluid_times_written,  # noqa: F401
                           resume_point)
from .run import launch


def drop_beyond(run_dir: Path, t: float) -> None:
    """Remove what lies beyond t, on both sides: fluid times, grain snapshots and
    DEM checkpoints. A DEM checkpoint beyond t whose fluid time was cut short
    belongs to the killed run's history; kept, it could later pair with the
    resumed run's own fluid time of the same name (a kill of the resumed run
    between its fluid write and its DEM checkpoint), mixing two runs' states."""
    fluid = run_dir / "fluid"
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
    ck = run_dir / "yade" / "checkpoints"
    for f in sorted(ck.iterdir()) if ck.is_dir() else []:
        if f.name.startswith(".") or f.name.endswith(".tmp"):
            f.unlink(missing_ok=True)   # a write the kill cut short (".<t>.tmp.yade")
            continue
        for ext in (".json",) + checkpoint_files.READ_EXTS:
            if f.name.endswith(ext):
                try:
                    if float(f.name[:-len(ext)]) > t + 1e-9:
                        f.unlink(missing_ok=True)
                except ValueError:
                    pass
                break


def resume(run_dir: Path, echo=True) -> dict:
    """Continue a killed sand-bed run from its newest consistent checkpoint."""
    run_dir = existing_run(run_dir, "scour run --resume").resolve()
    case = case_mod.load(run_dir / "case.json")
    if case.scene.kind != "sand_bed":
        raise case_mod.CaseError(f"{run_dir} is a {case.scene.kind!r} run: only a sand-bed run "
                                 f"(scene.kind = 'sand_bed') writes checkpoints to resume from")
    return continue_run(run_dir, case, echo=echo)


def continue_run(run_dir: Path, case, echo=True, yade_argv=None) -> dict:
    """The launch of a resume: both sides from the newest checkpoint they hold whole
    (everything beyond it dropped), the fluid from its latest time. yade_argv: a user's
    script run (`scour yade --resume`), launched again with its own argv."""
    yname, fname, t = resume_point(run_dir)
    drop_beyond(run_dir, t)
    fluid = run_dir / "fluid"
    ctrl = fluid / "system" / "controlDict"
    # atomic: a resume killed here must leave a controlDict the next resume can read
    write_text(ctrl, re.sub(r"startFrom\s+\w+;", "startFrom latestTime;", ctrl.read_text()))
    if echo:
        print(f"[scour] resuming {run_dir} at t = {t:g} s", flush=True)
    return launch(case, run_dir, echo=echo, resume_t=yname, yade_argv=yade_argv)
