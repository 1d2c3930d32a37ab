# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The closing step of a sand-bed run: bed files for every snapshot and metrics.json.

metrics.json keys (SI): max_scour_depth_m (below the initial bed level),
max_scour_location_m [x, y], far_field_bed_change_m, max_scour_below_far_field_m
(below the far field's level at the same time), d50_m, grains_initial, grains_in_bed, grains_removed,
grains_lost, simulated_s, wall_s, fluid_ranks, plus the bed module's details
(front/side/back depths, definitions) under "bed" and, under "equilibrium", the
empirical equilibrium S/D of postproc/equilibrium.py for the run's conditions
beside the simulated S/D (seconds of scour against hours in a flume).
"""
from __future__ import annotations

import json
from pathlib import Path

from scour.core.atomic import write_json

from postproc import bed


def finish(run_dir, record: dict) -> dict:
    run_dir = Path(run_dir)
    res = bed.export_bed(run_dir, formats="csv,vtk,png", times="all")
    mb = res["metrics"]
    balance = json.loads((run_dir / "yade" / "grain_balance.json").read_text())
    case = json.loads((run_dir / "case.json").read_text())
    m = {
        "max_scour_depth_m": mb["max_scour_depth_m"],
        "max_scour_location_m": mb["max_scour_location_m"],
        "far_field_bed_change_m": mb["far_field_bed_change_m"],
        "max_scour_below_far_field_m": mb["max_scour_below_far_field_m"],
        "d50_m": case["grains"]["diameter_m"],
        **{k: balance[k] for k in ("grains_initial", "grains_in_bed", "grains_removed",
                                   "grains_lost")},
        "grain_balance_ok": balance["balanced"],
        "simulated_s": mb["time_s"],
        "wall_s": record["wall_s"],
        "fluid_ranks": case["run"]["fluid_ranks"],
        "bed": mb,
        "equilibrium": _equilibrium(run_dir, mb["max_scour_depth_m"]),
    }
    write_json(run_dir / "metrics.json", m, default=str)
    return m


def _equilibrium(run_dir: Path, max_scour_m: float) -> dict:
    from scour import case as case_mod
    from scour.case import sediment
    from postproc import equilibrium
    c = case_mod.load(run_dir / "case.json")
    n = sediment.numbers(c)
    D = c.pile.diameter_m
    refs = equilibrium.S_over_D(D, n["water_depth_m"], n["froude"], c.grains.diameter_m)
    sim = max_scour_m / D
    return {"simulated_S_over_D": sim, "froude": n["froude"], "shields_ratio": n["shields_ratio"],
            "references_S_over_D": refs,
            "simulated_over_reference": {k: sim / v for k, v in refs.items()}}
