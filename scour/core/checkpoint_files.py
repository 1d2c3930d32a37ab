# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""File names of the DEM checkpoints in RUN/yade/checkpoints, for YADE and the CLI.

<t>.yade is YADE's uncompressed binary archive of the scene, beside <t>.json with the
run's counters. Written uncompressed since 2026-12-13: on the demo's 4 s state
(21,655 grains) O.save took 0.88 s for 30 MB against 2.17 s for 19 MB as .yade.gz.
Checkpoints of older runs (<t>.yade.gz) are still found and loaded. A name that
starts with "." is a checkpoint still being written.
"""
import os

SCENE_EXT = ".yade"
READ_EXTS = (".yade", ".yade.gz")


def scene_file(directory, name):
    """Path of checkpoint `name`'s scene (either extension), or None."""
    for ext in READ_EXTS:
        p = os.path.join(directory, name + ext)
        if os.path.exists(p):
            return p
    return None


def names(directory) -> list:
    """Names (times as written) of the complete checkpoint scenes, oldest first."""
    try:
        files = os.listdir(directory)
    except OSError:
        return []
    out = set()
    for f in files:
        if f.startswith("."):
            continue
        for ext in READ_EXTS:
            if f.endswith(ext):
                out.add(f[:-len(ext)])
    return sorted(out, key=float)


def newest(directory):
    """Path of the newest complete checkpoint scene, or None."""
    n = names(directory)
    return scene_file(directory, n[-1]) if n else None


def newest_resumable(directory):
    """Path of the newest scene that has its <t>.json beside it (what `scour run
    --resume` can use on YADE's side), or None."""
    n = [t for t in names(directory) if os.path.exists(os.path.join(directory, t + ".json"))]
    return scene_file(directory, n[-1]) if n else None
