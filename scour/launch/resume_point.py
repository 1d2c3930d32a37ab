# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Which checkpoint a killed (or disk-full) run can continue from: the newest time
both sides hold whole. No launch here (failures.py names this point too)."""
from __future__ import annotations

import re
from pathlib import Path

from scour import case as case_mod
from scour.core import checkpoint_files

FLUID_WRITE_MARKER = "write.complete"   # scourFoam writes it after a time's fields
# OpenFOAM ends every file it writes with this divider (IOobject::writeEndDivider)
_FOAM_END = re.compile(rb"// \*+ //\s*$")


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


def foam_file_whole(f: Path) -> bool:
    """False for an OpenFOAM file cut short: empty, or without the end divider its
    writer puts last. OpenFOAM does not check its writes, so a full disk leaves such
    files and the solver runs on. A file without a FoamFile header is not judged."""
    try:
        size = f.stat().st_size
        if size == 0:
            return False
        with open(f, "rb") as fh:
            if b"FoamFile" not in fh.read(4096):
                return True
            fh.seek(max(0, size - 256))
            return bool(_FOAM_END.search(fh.read()))
    except OSError:
        return False


def fluid_time_whole(d: Path) -> bool:
    """The time directory d holds a non-empty marker and its files end whole. On a
    full disk the marker is created but stays empty (the name fits in an inode,
    its text needs a block), and a field may be cut while the marker is not (space
    freed between the two writes): both are checked."""
    try:
        if not (d / FLUID_WRITE_MARKER).read_text().strip():
            return False
        files = [f for f in d.iterdir() if f.is_file() and f.name != FLUID_WRITE_MARKER]
    except OSError:
        return False
    return all(foam_file_whole(f) for f in files)


def fluid_times_written(fluid: Path) -> dict:
    """{t: time name} of the fluid times written whole on every rank.

    scourFoam puts FLUID_WRITE_MARKER into a time directory after all its fields,
    so a time cut short by a kill is not offered for a restart. Runs from before
    the marker (no time carries one) fall back to the times holding U."""
    bases = sorted(fluid.glob("processor*")) or [fluid]
    marked = [_times_in(b, FLUID_WRITE_MARKER) for b in bases]
    if not any(marked):
        per_rank = [_times_in(b, "U") for b in bases]
    else:
        per_rank = [{t: n for t, n in r.items() if fluid_time_whole(b / n)}
                    for b, r in zip(bases, marked)]
    return {t: n for t, n in per_rank[0].items() if all(t in r for r in per_rank)}


def yade_checkpoints(run_dir: Path) -> dict:
    """{t: name} of the DEM checkpoints with both their scene and their counters."""
    ck = {}
    for f in (run_dir / "yade" / "checkpoints").glob("*.json"):
        if checkpoint_files.scene_file(f.parent, f.name[:-5]):
            ck[round(float(f.name[:-5]), 9)] = f.name[:-5]
    return ck


def resume_point(run_dir: Path) -> tuple:
    """(YADE's checkpoint name, the fluid's time name, t) of the newest checkpoint both
    sides hold, or a CaseError."""
    ck = yade_checkpoints(run_dir)
    ft = fluid_times_written(run_dir / "fluid")
    common = sorted(set(ck) & set(ft))
    if not common:
        # nothing to continue from: refused before anything is launched (exit 2)
        raise case_mod.CaseError(f"{run_dir}: no checkpoint held by both sides (YADE: "
                                 f"{sorted(ck)}, fluid: {sorted(ft)}); start the run again")
    t = common[-1]
    return ck[t], ft[t], t
