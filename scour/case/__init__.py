# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The case layer: one description of a run, declared once, checked before launch.

    params.py        how a parameter is declared (unit, range, meaning)
    sections.py      the sections [fluid] [grains] [domain] [pile] [flow] [scene] [coupling] [run]
    pile_mesh.py     the pile channel's O-grid: fit checks, block layout, cell counts
    drag_laws.py     the solver's drag laws, mirrored for the stability analysis
    cell_volumes.py  smallest cell and kernel volume
    lag_stability.py the explicit drag exchange's slip gain
    guards.py        stability limits: DEM step, CFD step, Courant, cell/grain volume
    sediment.py      Shields number, critical Shields, clear water or live bed
    model.py         Case: the sections together and the numbers derived from them
    checks.py        the cross-parameter checks
    load.py          TOML / case.json (+ --set overrides) -> a checked Case

Stdlib only: YADE's interpreter imports it (the sand bed asks the same checks).
Imports go one way, down this list; nothing here imports the layers above.
"""
from scour.core.errors import CaseError

from .load import from_dict, load, parse_value, save_json, set_dotted
from .model import Case
from .sections import SECTIONS

__all__ = ["Case", "CaseError", "SECTIONS", "from_dict", "load", "parse_value", "save_json",
           "set_dotted"]
