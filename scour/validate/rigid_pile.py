# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour validate rigid-pile`: Roulund et al. (2005) rigid-bed pile flow on a mesh series.

Each level is cases/rigid-pile with the O-grid of scour.case.pile_mesh.roulund_preset(level)
and the time step cut to the level's Courant limit. Per level, under OUT/<level>/:
    run/            the fluid-only run (no YADE)
    profiles.csv/png, bed_shear.csv/png, metrics.json   (postproc.pile_flow)
and OUT/convergence.csv, OUT/convergence.md over the levels run, with the change of
the bed-shear amplification maximum between the two finest levels.
"""
from __future__ import annotations

import time
from pathlib import Path

from scour import case as case_mod
from scour.case import pile_mesh as mesh_pile
from scour.core import tables
from scour.core.atomic import write_json, write_text
from scour.core.paths import ROOT
from scour.launch import run as run_mod
from scour.launch.prepare import check_out

CASE_DIR = ROOT / "cases" / "rigid-pile"
LEVELS = ("xcoarse", "coarse", "medium", "fine")
DEFAULT_LEVELS = ("xcoarse", "coarse", "medium")
COLUMNS = ["level", "cells", "dt_s", "fluid_ranks", "tau_amplification_max", "tau_max_theta_deg",
           "separation_x_over_D_from_front", "strouhal", "shedding_cycles", "cd_mean", "wall_s"]


def level_overrides(level: str, base: case_mod.Case) -> list:
    pm = mesh_pile.roulund_preset(level)
    h = mesh_pile.first_cell_heights(pm)
    # the case's Courant estimate (V on the first radial cell) at 0.8
    dt = min(base.coupling.dt_fluid_s, 0.8 * h["pile_min_m"] / base.flow.mean_velocity_m_s)
    dt = float(f"{dt:.2g}")
    keys = ("n_perimeter", "n_radial", "square_half_width_over_D", "radial_grading", "nz",
            "z_grading", "n_upstream", "n_downstream", "n_side")
    return [f"pile.{k}={getattr(pm, k)}" for k in keys] + [f"coupling.dt_fluid_s={dt}"]


def run_level(level: str, out: Path, extra=()) -> dict:
    from postproc import pile_flow
    base = case_mod.load(CASE_DIR, list(extra))
    c = case_mod.load(CASE_DIR, level_overrides(level, base) + list(extra))
    t0 = time.time()
    run_mod.launch(c, out / "run")
    wall = time.time() - t0
    m = pile_flow.analyse(out / "run", out)
    m.update(level=level, cells=c.n_cells, dt_s=c.coupling.dt_fluid_s,
             fluid_ranks=c.run.fluid_ranks, wall_s=wall)
    write_json(out / "metrics.json", m)
    return m


def write_convergence(rows: list, out: Path) -> dict:
    tables.write_csv(out / "convergence.csv", COLUMNS, rows)
    lines = tables.markdown(COLUMNS, rows)
    change = None
    if len(rows) >= 2 and rows[-1].get("tau_amplification_max") and rows[-2].get("tau_amplification_max"):
        a, b = rows[-2]["tau_amplification_max"], rows[-1]["tau_amplification_max"]
        change = abs(b - a) / abs(b)
        lines.append(f"\nAmplification maximum, {rows[-2]['level']} -> {rows[-1]['level']}: "
                     f"{100 * change:.1f} % change (target < 10 %).")
    write_text(out / "convergence.md", "\n".join(lines) + "\n")
    return {"tau_max_change_two_finest": change}


def main(levels, out: Path, extra=()) -> list:
    out = Path(out)
    for level in levels:    # every level, case and folder checked before the first run
        if level not in LEVELS:
            raise case_mod.CaseError(f"--levels: {level!r} is not one of {LEVELS}")
        base = case_mod.load(CASE_DIR, list(extra))
        case_mod.load(CASE_DIR, level_overrides(level, base) + list(extra))
        check_out(out / level / "run", "--out")
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for level in levels:
        print(f"[validate] rigid pile, mesh {level} ...", flush=True)
        m = run_level(level, out / level, extra)
        rows.append(m)
        print(f"[validate] {level}: {m['cells']} cells, tau/tau_inf max "
              f"{m.get('tau_amplification_max')}, separation "
              f"{m.get('separation_x_over_D_from_front')} D ahead of the pile, "
              f"St {m.get('strouhal')}, wall {m['wall_s']:.0f} s", flush=True)
        write_convergence(rows, out)
    return rows


def command(args) -> int:
    """`scour validate rigid-pile [--levels ...] [--fluid-ranks K]`."""
    out = Path(args.out or "runs/validate-rigid-pile")
    extra = list(args.set or [])
    if args.fluid_ranks is not None:
        extra.append(f"run.fluid_ranks={args.fluid_ranks}")
    main(args.levels.split(",") if args.levels else DEFAULT_LEVELS, out, extra)
    print(f"[validate] grid convergence: {out}/convergence.md")
    return 0
