# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Summary tables of validations and benchmarks: one CSV and one markdown writer."""
from __future__ import annotations

import csv
import io
from pathlib import Path

from .atomic import write_text


def fmt(v) -> str:
    """Markdown cell: 4 significant digits for floats, '-' for a missing value."""
    return f"{v:.4g}" if isinstance(v, float) else ("-" if v is None else str(v))


def write_csv(path: Path, cols: list, rows: list, cell=None) -> None:
    """rows: dicts; a missing key is an empty cell; cell(value), if given, formats each
    entry. Written atomically."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in rows:
        w.writerow([cell(r.get(k)) if cell else r.get(k) for k in cols])
    write_text(path, buf.getvalue())


def markdown(cols: list, rows: list, cell=fmt) -> list:
    """The lines of a markdown table; cell(value) formats each entry."""
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(cell(r.get(k)) for k in cols) + " |" for r in rows]
    return lines
