# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A full disk (ENOSPC), for YADE's side and the CLI alike (stdlib only).

What fails when the run's file system fills up, and why this module exists:
- Python's writes raise OSError(ENOSPC): the atomic writers (core/atomic.py) drop
  their temporary file and re-raise, so the previous file stays whole.
- YADE's O.save may raise a C++ stream error without an errno, or leave a file cut
  short without raising: is_full() after the save tells the two apart from a whole
  file, by the space left on the file system.
- OpenFOAM's writes fail silently (regIOobject::writeObject returns false and the
  solver runs on): the launcher watches the free space (run.py) and the resume
  takes a fluid time only if its files end whole (launch/resume.py).

YADE prints LINE_MARK + the path, so the CLI names the file that could not be
written (launch/failures.py).
"""
from __future__ import annotations

import errno
import os
import re

LINE_MARK = "DISK FULL (ENOSPC): cannot write "
# A write that cut a file short left the file system full; a few free blocks are
# slack for a write that ended at a block boundary. Below this, the disk counts as full.
FULL_BELOW_BYTES = 64 * 1024
_STRERROR = os.strerror(errno.ENOSPC)     # "No space left on device"
_PATH_IN_TEXT = re.compile(re.escape(_STRERROR) + r"[^']*'([^']+)'")


def is_enospc(exc) -> bool:
    """True if exc, or an exception it was raised from, is a write that found the
    disk full (an errno of ENOSPC, or YADE's engine error quoting its message)."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        if isinstance(exc, OSError) and exc.errno == errno.ENOSPC:
            return True
        if _STRERROR in str(exc):
            return True
        exc = exc.__cause__ or exc.__context__
    return False


def path_of(exc, default=None):
    """The file an ENOSPC exception names, if any."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        if isinstance(exc, OSError) and exc.filename:
            return str(exc.filename)
        m = _PATH_IN_TEXT.search(str(exc))
        if m:
            return m.group(1)
        exc = exc.__cause__ or exc.__context__
    return default


def free_bytes(path):
    """Bytes an unprivileged write may still use on path's file system (its nearest
    existing folder), or None if it cannot be read."""
    p = os.path.abspath(str(path))
    while not os.path.exists(p) and os.path.dirname(p) != p:
        p = os.path.dirname(p)
    try:
        st = os.statvfs(p)
    except OSError:
        return None
    return st.f_bavail * st.f_frsize


def is_full(path) -> bool:
    free = free_bytes(path)
    return free is not None and free < FULL_BELOW_BYTES


def error(path) -> OSError:
    """The OSError of a write to path that found the disk full."""
    return OSError(errno.ENOSPC, _STRERROR, str(path))


def mb_free(path) -> str:
    free = free_bytes(path)
    return "?" if free is None else f"{free / 1e6:.1f} MB"
