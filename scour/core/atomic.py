# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Atomic file writes (stdlib only; YADE's Python imports it too): a crash mid-write
leaves the previous file, never half of a new one."""
from __future__ import annotations

import json
import os
from pathlib import Path


def write_text(path, text: str) -> None:
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    try:
        tmp.write_text(text)
    except BaseException:
        # a failed write (a full disk: ENOSPC) leaves no partial temporary file to
        # hold space or be mistaken for output; the previous file is untouched
        remove_quietly(tmp)
        raise
    os.replace(tmp, path)


def write_json(path, data, **kw) -> None:
    write_text(path, json.dumps(data, indent=2, **kw))


def remove_quietly(path) -> None:
    """Remove path if it is there; a file already gone (or not removable) is no error."""
    try:
        os.remove(path)
    except OSError:
        pass
