# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour bench settling --tolerances`: the fluid's linear-solver stopping rules against
the settling trajectory, on the ten Cate cases at the validated mesh and step.

Each setting (pressure solver, pressure tolerance, relative tolerance of the first PISO
corrector, velocity tolerance) runs once per case, one run at a time. Every run is
compared with the TIGHT one (the old box setting, converged to round-off): the change
of the plateau error and of the gap RMS, and the largest gap difference over the whole
trajectory. A setting is "converged" when the plateau moves by at most 0.1 point and the
gap RMS by at most 0.01 d (the issue's allowance for the model's error): the criterion
is numerical convergence against the tight run, not a fit to the measured data, which
is reported beside it.

Writes OUT/tolerance.csv, tolerance.md and tolerance.json.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from scour.core import tables
from scour.core.atomic import write_json, write_text

from . import settling as bench
from . import timings

# (label, pressure solver, tolerance, relTol of the first corrector, velocity tolerance)
TIGHT = ("tight", "GAMG", 1e-11, 0.0, 1e-13)
SETTINGS = (TIGHT,
            ("GAMG-1e-8", "GAMG", 1e-8, 0.01, 1e-9),
            ("GAMG-1e-7", "GAMG", 1e-7, 0.01, 1e-8),
            ("GAMG-1e-6", "GAMG", 1e-6, 0.01, 1e-7),
            ("PCG-1e-8", "PCG", 1e-8, 0.01, 1e-9),
            ("PCG-1e-7", "PCG", 1e-7, 0.01, 1e-8),
            ("PCG-1e-6", "PCG", 1e-6, 0.01, 1e-7))
PLATEAU_POINTS = 0.1      # allowed change of the plateau error, percentage points
GAP_D = 0.01              # allowed change of the gap RMS, sphere diameters
COLUMNS = ["case", "setting", "pressure_solver", "pressure_tolerance", "pressure_rel_tol",
           "velocity_tolerance", "wall_s", "fluid_solve_ms_per_step", "plateau_rel_error",
           "gap_rms_error_d", "d_plateau_points", "d_gap_rms_d", "max_gap_change_d",
           "converged"]


def overrides(setting) -> list:
    _, solver, tol, rel, utol = setting
    return [f"fluid.pressure_solver={solver}", f"fluid.pressure_tolerance={tol!r}",
            f"fluid.pressure_rel_tol={rel!r}", f"fluid.velocity_tolerance={utol!r}"]


def _solve_ms(run_dir: Path) -> float:
    """Mean of the fluid log's per-step solve time, ms (the profile's parser)."""
    steps = timings.parse_fluid_log(timings._fluid_log(Path(run_dir)))["steps"]
    return 1e3 * float(np.mean([solve for solve, _ in steps])) if steps else float("nan")


def study(names, out: Path, dt_s=5e-4, dem_steps=50) -> list:
    out = Path(out)
    rows = []
    for name in names:
        ref = None
        for st in SETTINGS:
            s = bench.Setting("scourFoam", st[0], [10, 10, 16], dt_s, dem_steps,
                              note="tolerance study")
            m, traj = bench.run_row(name, s, out, overrides(st))
            if m.get("failed"):
                rows.append(m)
                continue
            row = {"case": name, "setting": st[0], "pressure_solver": st[1],
                   "pressure_tolerance": st[2], "pressure_rel_tol": st[3],
                   "velocity_tolerance": st[4], "wall_s": m["wall_s"],
                   "fluid_solve_ms_per_step": _solve_ms(Path(m["run_dir"]) / "run"),
                   "plateau_rel_error": m["plateau_rel_error"],
                   "gap_rms_error_d": m["gap_rms_error_d"]}
            if ref is None:
                ref = (row, traj)
            r0, t0 = ref
            row["d_plateau_points"] = 100 * abs(row["plateau_rel_error"]
                                                - r0["plateau_rel_error"])
            # E2 has no digitised trajectory: no gap RMS to compare
            g, g0 = row["gap_rms_error_d"], r0["gap_rms_error_d"]
            row["d_gap_rms_d"] = abs(g - g0) if g is not None and g0 is not None else 0.0
            gap = np.interp(t0["t_s"], traj["t_s"], traj["gap_over_d"])
            row["max_gap_change_d"] = float(np.max(np.abs(gap - t0["gap_over_d"])))
            row["converged"] = (row["d_plateau_points"] <= PLATEAU_POINTS
                                and row["d_gap_rms_d"] <= GAP_D)
            rows.append(row)
            write(rows, out)
    return rows


def write(rows: list, out: Path) -> None:
    ok = [r for r in rows if not r.get("failed")]
    tables.write_csv(out / "tolerance.csv", COLUMNS, ok)
    write_text(out / "tolerance.md", "\n".join(tables.markdown(COLUMNS, ok)) + "\n")
    write_json(out / "tolerance.json", {"rows": rows, "criterion": {
        "plateau_points": PLATEAU_POINTS, "gap_rms_d": GAP_D, "against": TIGHT[0]}},
        default=str)


def command(args) -> int:
    names = bench.case_names(args.case)
    out = Path(args.out or "runs/bench-tolerance")
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    rows = study(names, out)
    for r in rows:
        if not r.get("failed"):
            print(f"[bench] {r['case']} {r['setting']}: wall {r['wall_s']:.1f} s, solve "
                  f"{r['fluid_solve_ms_per_step']:.2f} ms/step, plateau change "
                  f"{r['d_plateau_points']:.3f} points, gap RMS change {r['d_gap_rms_d']:.4f} d"
                  f"{'' if r['converged'] else ' (NOT converged)'}")
    print(f"[bench] tolerances: {time.time() - t0:.0f} s -> {out}/tolerance.md")
    return 0
