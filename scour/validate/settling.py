# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour validate settling`: the ten Cate et al. (2002) cases E1-E4 with one model setting.

Each case is cases/tencate2002/case.toml with only the fluid (rho_f, mu_f from
validation/data/tencate2002_cases.csv), the stated Re (checked against the derived
one) and the simulated time changed. Per case it writes, under OUT/<case>/:
    trajectory.csv  t_s, z_centre_m, gap_over_d, w_m_per_s (w < 0 downward)
    metrics.json    plateau velocity and its error against the measured maximum,
                    gap RMS error against the digitised trajectory, arrival, wall time
    settling_<case>.png
and OUT/summary.csv, OUT/summary.md over the cases run.
"""
from __future__ import annotations

import time
from pathlib import Path

from postproc import readers, settling
from scour import case as case_mod
from scour.core import tables
from scour.core.atomic import write_json, write_text
from scour.core.paths import ROOT
from scour.launch import run as run_mod
from scour.launch.prepare import check_out

CASE_DIR = ROOT / "cases" / "tencate2002"
CASES = ("E1", "E2", "E3", "E4")


def overrides(name: str) -> list:
    tab = settling.cases_table()[name]
    # Long enough to reach the floor at 0.9 of the measured maximum, plus the landing
    base = case_mod.load(CASE_DIR)
    fall_m = base.scene.centre_m[2] - 0.5 * base.grains.diameter_m - base.domain.min_m[2]
    end = round(fall_m / (0.9 * tab["umax_exp_m_s_derived"]) + 0.4, 1)
    return [f"fluid.rho_kg_m3={tab['rho_f_kg_m3']}", f"fluid.mu_Pa_s={tab['mu_f_Pa_s']}",
            f"scene.expected_Re={tab['Re']}", f"run.end_time_s={end}",
            f"run.write_interval_s={end}"]


def run_case(name: str, out: Path, extra=(), echo=False) -> dict:
    out = Path(out)
    c = case_mod.load(CASE_DIR, overrides(name) + list(extra))
    run_dir = out / "run"
    t0 = time.time()
    run_mod.launch(c, run_dir, echo=echo)
    wall = time.time() - t0
    tr = readers.read_trajectory(run_dir)
    traj = settling.trajectory(tr["t_s"], tr["z_m"], tr["vz_m_s"], c.grains.diameter_m,
                               c.domain.min_m[2])
    m = settling.metrics(traj, name)
    m.update(wall_s=wall, cells=c.domain.n_cells, fluid_ranks=c.run.fluid_ranks,
             dt_s=c.coupling.dt_fluid_s, coupling_interval=c.coupling.dem_steps_per_exchange)
    settling.write_csv(traj, out / "trajectory.csv")
    write_json(out / "metrics.json", m)
    settling.figure({f"scourFoam ({c.domain.n_cells} cells)": traj}, name,
                    out / f"settling_{name}.png")
    return m


def write_summary(rows: list, out: Path) -> None:
    cols = ["case", "plateau_velocity_m_s", "umax_exp_m_s", "plateau_rel_error",
            "gap_rms_error_d", "arrival_time_s", "cells", "fluid_ranks", "wall_s"]
    tables.write_csv(out / "summary.csv", cols, rows)
    write_text(out / "summary.md", "\n".join(tables.markdown(cols, rows)) + "\n")


def main(which: str, out: Path, extra=()) -> list:
    names = CASES if which == "all" else (which,)
    if not set(names) <= set(CASES):
        raise case_mod.CaseError(f"--case {which!r}: one of {', '.join(CASES)}, all")
    out = Path(out)
    for name in names:      # every case and folder checked before the first run starts
        case_mod.load(CASE_DIR, overrides(name) + list(extra))
        check_out(out / name / "run", "--out")
    rows = []
    for name in names:
        print(f"[validate] settling {name} ...", flush=True)
        m = run_case(name, out / name, extra)
        rows.append(m)
        gap = m["gap_rms_error_d"]
        print(f"[validate] {name}: plateau {m['plateau_velocity_m_s']:.4f} m/s "
              f"({100 * m['plateau_rel_error']:+.1f} % vs measured {m['umax_exp_m_s']:.4f}), "
              f"gap RMS {'-' if gap is None else f'{gap:.3f} d'}, wall {m['wall_s']:.0f} s",
              flush=True)
        write_summary(rows, out)
    return rows


def command(args) -> int:
    """`scour validate settling [--case ...]`."""
    out = Path(args.out or "runs/validate-settling")
    main(args.case, out, args.set or [])
    print(f"[validate] summary: {out}/summary.md")
    return 0
