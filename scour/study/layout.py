# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Where a study's runs live and what state each is in.

Each run is an ordinary run directory OUT/runs/<run_id>/ (case.json, metrics.json,
bed/, ...) plus study_params.json (the parameters the sweep gave it) and
sweep_status.json (status, attempts, wall time, error) and sweep.log (the run's
terminal output). A run is finished when its metrics.json exists; a sweep that is
started again skips finished runs, resumes a killed run from its last checkpoint
(`scour run --resume`), and starts the others from scratch. Each run is its own
`python3 -m scour run` process in the sweep's process group, so a crash of one
run cannot stop the sweep, and killing the sweep's group kills its runs.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from scour.core.atomic import write_json
from scour.launch.resume import resume_point

from .spec import Err, RunSpec, Study


# ==== run directories ================================================================
def run_dir(out: Path, spec: RunSpec) -> Path:
    return Path(out) / "runs" / spec.run_id


def read_json(path: Path):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None


def state(rdir: Path) -> str:
    """finished (metrics.json), resumable (a checkpoint both sides hold) or fresh."""
    if (rdir / "metrics.json").exists():
        return "finished"
    if (rdir / "case.json").exists():
        try:
            resume_point(rdir)
            return "resumable"
        except Exception:            # RunError, or a half-written checkpoint
            return "fresh"
    return "fresh"


def check_owner(rdir: Path, spec: RunSpec, study: Study) -> None:
    """A run directory of another parameter set must not be reused."""
    old = read_json(rdir / "study_params.json")
    if old is None:
        if rdir.exists() and any(rdir.iterdir()):
            raise Err(f"{rdir} exists but has no study_params.json: not a run of this "
                      f"sweep; choose another --out")
        return
    if old.get("params") != spec.params or old.get("set") != study.fixed:
        raise Err(f"{rdir} holds a run with other parameters (params {old.get('params')}, "
                  f"set {old.get('set')}); the study asks for {spec.params}, set "
                  f"{study.fixed}: choose another --out")


def others_in(rdir: Path) -> list:
    """PIDs of live processes whose command line names this run directory (e.g. the
    mpiexec of a killed sweep, which lives in its own session until its pipe breaks)."""
    key, me, pids = str(rdir.resolve()).encode(), os.getpid(), []
    for p in Path("/proc").iterdir():
        if not p.name.isdigit() or int(p.name) == me:
            continue
        try:
            cmd = (p / "cmdline").read_bytes()
        except OSError:
            continue
        if key in cmd:
            pids.append(int(p.name))
    return pids


def error_text(log: Path) -> str:
    """The `scour: ...` message of a failed run (cli.py prints it on stderr), or the
    last lines of its output."""
    try:
        text = log.read_text(errors="replace")
    except OSError:
        return "no output"
    i = text.rfind("\nscour: ")
    tail = text[i + 1:] if i >= 0 else "\n".join(text.splitlines()[-6:])
    return " ".join(tail.split())[:800]


def write_status(rdir: Path, **upd) -> dict:
    st = read_json(rdir / "sweep_status.json") or {"attempts": 0, "wall_s": 0.0}
    st.update(upd)
    write_json(rdir / "sweep_status.json", st)
    return st
