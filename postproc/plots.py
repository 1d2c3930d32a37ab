# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Matplotlib helpers shared by the postprocessing figures.

:func:`pyplot` is matplotlib on the Agg backend (no display: batch runs, CI, YADE's
Python); :func:`save_fig` writes a PNG through a temporary file beside the target
(:func:`tmp_beside`, also used for atomic VTK writes), so a crash leaves the previous
figure, never half of a new one. matplotlib is imported inside the functions: importing
this module costs nothing (postproc.bed imports it in YADE's Python, numpy only).
"""
from __future__ import annotations

import os
from pathlib import Path

#: Resolution of the saved figures.
DPI = 120


def pyplot():
    """matplotlib.pyplot on the Agg backend."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def tmp_beside(path: Path) -> Path:
    """The temporary file an atomic save writes before os.replace: hidden, in the same
    directory (same file system, so the replace is atomic), and with path's suffix
    (pyvista picks the writer by it)."""
    return path.with_name(f".{path.stem}.tmp{path.suffix}")


def save_fig(fig, path) -> None:
    """fig as a PNG at path, atomically."""
    path = Path(path)
    tmp = tmp_beside(path)
    fig.savefig(tmp, dpi=DPI, format="png")
    os.replace(tmp, path)
