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


def grid_uncertainty(values: list, cells: list) -> dict:
    """Richardson extrapolation and the grid-convergence index of the finest of three
    levels (Roache's GCI with safety factor 1.25, in the procedure of Celik et al. 2008,
    J. Fluids Eng. 130, 078001), values and cells coarsest first. The refinement
    ratios are (cells ratio)^(1/3); the observed order p solves
        p = |ln|e32/e21| + ln((r21^p - s)/(r32^p - s))| / ln r21,  s = sign(e32/e21),
    by fixed-point iteration. Oscillating or unchanged values give no order: said so."""
    import math
    f3, f2, f1 = values
    r21 = (cells[2] / cells[1]) ** (1 / 3)
    r32 = (cells[1] / cells[0]) ** (1 / 3)
    e21, e32 = f1 - f2, f2 - f3
    out = {"r21": r21, "r32": r32, "change_fine_pct": 100 * abs(e21 / f1)}
    if e21 == 0 or e32 == 0:
        return dict(out, order=None, note="two levels give the same value")
    if e32 / e21 < 0:
        return dict(out, order=None, note="oscillatory convergence: the changes alternate in "
                                          "sign, so no order and no GCI")
    s = 1.0
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)
    for _ in range(100):
        p_new = abs(math.log(abs(e32 / e21)) + math.log((r21 ** p - s) / (r32 ** p - s))) \
            / math.log(r21)
        if abs(p_new - p) < 1e-10:
            break
        p = p_new
    ext = (r21 ** p * f1 - f2) / (r21 ** p - 1)
    gci = 1.25 * abs(e21 / f1) / (r21 ** p - 1)
    out.update(order=p, extrapolated=ext, gci_fine_pct=100 * gci)
    if abs(e21) > abs(e32):
        out["note"] = ("the change grows with refinement: not in the asymptotic range, the "
                       "GCI is no bound")
    return out


def write_convergence(rows: list, out: Path) -> dict:
    tables.write_csv(out / "convergence.csv", COLUMNS, rows)
    lines = tables.markdown(COLUMNS, rows)
    change = None
    if len(rows) >= 2 and rows[-1].get("tau_amplification_max") and rows[-2].get("tau_amplification_max"):
        a, b = rows[-2]["tau_amplification_max"], rows[-1]["tau_amplification_max"]
        change = abs(b - a) / abs(b)
        lines.append(f"\nAmplification maximum, {rows[-2]['level']} -> {rows[-1]['level']}: "
                     f"{100 * change:.1f} % change (target < 10 %).")
    gci = {}
    if len(rows) >= 3:
        last = rows[-3:]
        for key in ("tau_amplification_max", "separation_x_over_D_from_front"):
            vals = [r.get(key) for r in last]
            if all(isinstance(v, (int, float)) for v in vals):
                g = grid_uncertainty(vals, [r["cells"] for r in last])
                gci[key] = g
                lines.append(f"\n{key}, {' -> '.join(r['level'] for r in last)}: "
                             + (f"observed order {g['order']:.2f}, Richardson extrapolation "
                                f"{g['extrapolated']:.4g}, GCI of the finest "
                                f"{g['gci_fine_pct']:.1f} %" if g.get("order") is not None
                                else f"change {g['change_fine_pct']:.1f} %")
                             + (f" ({g['note']})" if g.get("note") else ""))
        write_json(out / "grid_uncertainty.json", gci)
    write_text(out / "convergence.md", "\n".join(lines) + "\n")
    return {"tau_max_change_two_finest": change, "grid_uncertainty": gci}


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
