# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Where the project's parts live, from the checkout's root, how a case name resolves, and
whether a folder the user names is a run directory."""
from __future__ import annotations

from pathlib import Path

from .errors import CaseError

ROOT = Path(__file__).resolve().parents[2]        # scour/core/paths.py -> the checkout
BUILD = ROOT / "build"                            # tools/build_foam.sh's output, never committed
CASES = ROOT / "cases"
STUDIES = CASES / "studies"
BED_CACHE = ROOT / "runs" / "beds"
YADE_SCRIPTS = ROOT / "yade_scripts"
SYSTEM_PYTHON = "/usr/bin/python3"   # YADE's interpreter, not the pyenv python3


def resolve_case(name: str) -> Path:
    """A case given as a path, or as a name under cases/."""
    p = Path(name)
    if p.exists():
        return p
    if (CASES / name).exists():
        return CASES / name
    raise CaseError(f"case {name!r} not found (neither a path nor cases/{name}); "
                    f"known: {sorted(q.name for q in CASES.iterdir() if q.is_dir())}")


def existing_run(run_dir, command: str = "this command") -> Path:
    """A run directory the user named: it must exist, be a directory and hold the run's
    case.json (whether that file parses is the case loader's to say)."""
    p = Path(run_dir)
    if not p.exists():
        raise CaseError(f"run directory {p} does not exist ({command} needs a run "
                        f"directory, one that `scour run` wrote)")
    if not p.is_dir():
        raise CaseError(f"{p} is a file, not a run directory ({command} needs the folder "
                        f"`scour run` wrote)")
    if not (p / "case.json").is_file():
        raise CaseError(f"{p} is not a run directory: no case.json ({command} needs the "
                        f"folder `scour run` wrote)")
    return p
