# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""system/blockMeshDict of a pile channel (scour/case/pile_mesh.py's O-grid), through
PyFoam's FoamFileGenerator like the other dictionaries (scour/foam/render_foam.py)."""
from __future__ import annotations

from dataclasses import fields
from pathlib import Path

from PyFoam.Basics.DataStructures import DictProxy
from PyFoam.Basics.FoamFileGenerator import FoamFileGenerator

from scour.case.pile_mesh import PileMesh, cell_count, check, topology

LATER_FIELDS = ("shape", "count", "spacing_m", "n_between")
from scour.core.atomic import write_text


def _num(v: float) -> str:
    v = float(v)
    return repr(0.0 if v == 0.0 else v)      # no '-0.0'; repr keeps all digits


def _vec_text(p) -> str:
    return "(" + " ".join(_num(c) for c in p) + ")"


def block_mesh_dict(pm: PileMesh) -> dict:
    """The blockMeshDict as a Python dict for PyFoam's FoamFileGenerator.

    Token sequences that blockMesh reads as one list entry (a vertex, a ``hex``
    block, an ``arc`` edge, a face) are strings with full float precision
    (FoamFileGenerator would print numbers in lists with %g, six digits).
    """
    check(pm)
    t = topology(pm)
    blocks = [f"hex ({' '.join(map(str, v))}) ({n[0]} {n[1]} {n[2]}) "
              f"simpleGrading ({_num(g[0])} {_num(g[1])} {_num(g[2])})"
              for v, n, g in t["blocks"]]
    edges = [f"arc {s} {e} {_vec_text(p)}" for s, e, p in t["arcs"]]
    boundary = []
    for name, kind, faces in t["patches"]:
        boundary.append(name)
        boundary.append({"type": kind,
                         "faces": ["(" + " ".join(map(str, f)) + ")" for f in faces]})
    return {
        "convertToMeters": 1,
        "vertices": [_vec_text(p) for p in t["vertices"]],
        "blocks": blocks,
        "edges": edges,
        "boundary": boundary,
        "mergePatchPairs": [],
    }


def _proxy(value):
    """dicts -> DictProxy (keeps the order), recursively, also inside lists."""
    if isinstance(value, dict):
        d = DictProxy()
        for k, v in value.items():
            d[k] = _proxy(v)
        return d
    if isinstance(value, list):
        return [_proxy(v) for v in value]
    return value


def render_block_mesh_dict(pm: PileMesh) -> str:
    """The text of system/blockMeshDict."""
    header = {"version": "2.0", "format": "ascii", "class": "dictionary",
              "location": '"system"', "object": "blockMeshDict"}
    # The fields added for other shapes and tandem piles are named only when they
    # differ from their defaults: a one-circle mesh's file stays as it was written.
    summary = ", ".join(f"{f.name}={getattr(pm, f.name)!r}" for f in fields(pm)
                        if f.name not in LATER_FIELDS or getattr(pm, f.name) != f.default)
    # longListThreshold=None: no element counts in front of the lists.
    text = str(FoamFileGenerator(_proxy(block_mesh_dict(pm)), header=header,
                                 longListThreshold=None))
    return (f"// Written by scour.foam.block_mesh; do not edit.\n// PileMesh({summary})\n"
            f"// {cell_count(pm)} cells\n" + text)


def write_block_mesh_dict(pm: PileMesh, case_dir) -> Path:
    """Write <case_dir>/system/blockMeshDict; returns its path."""
    path = Path(case_dir) / "system" / "blockMeshDict"
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text(path, render_block_mesh_dict(pm))
    return path
