# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The YADE community's own bedload model beside ours: HydroForceEngine (Maurin et al.
2015, Phys. Fluids 27:113302; 2016, JFM 804:490), a 1-D volume-averaged mixing-length
fluid two-way coupled to the same 3-D DEM, run by yade_scripts/hydroforce_bedload.py
(DEM only, no OpenFOAM) on the very bed of one point of `scour validate bedload`.

What it shares with the point: the grains as the 3-D run started them (its first
yade/bedload snapshot), the cell, bed top, fixed base, water depth, the grains' and the
fluid's properties, the Shields number (the body force on the fluid alone, the grains'
gravity vertical), the DEM step and the exchange period. What is its own: the 1-D
fluid (cells of d50/30, the Li & Sawamoto mixing length damped by the solid fraction),
Richardson-Zaki hindered drag, its own spin-up of the fluid over the held bed, and, with
fluctuations, its random walk of turbulent velocity (seeded from the clock: not
repeatable). Writes <point>/hydroforce/ (config.json, log.txt, transport.csv,
fluid_profile.csv, summary.json).
"""
from __future__ import annotations

import json
import os
import subprocess
import time
from pathlib import Path

import numpy as np

from scour import case as case_mod
from scour.core.atomic import write_json, write_text
from scour.core.errors import RunError
from scour.core.files import read_json
from scour.core.paths import BUILD, ROOT, SYSTEM_PYTHON, YADE_SCRIPTS
from scour.launch import environment

SCRIPT = YADE_SCRIPTS / "hydroforce_bedload.py"
CHOICES = ("none", "hydroforce", "hydroforce-fluctuations")


def first_snapshot(run_dir: Path) -> Path:
    files = sorted((run_dir / "yade" / "bedload").glob("*.csv"), key=lambda p: float(p.stem))
    if not files:
        raise RunError(f"{run_dir}/yade/bedload: no grain snapshot to start the baseline from")
    return files[0]


def write_bed(run_dir: Path, bed: Path) -> None:
    """The grains as the 3-D run started them, in the bed-cache format the script reads."""
    a = np.loadtxt(first_snapshot(run_dir), delimiter=",", skiprows=1, ndmin=2)
    write_text(bed, "x_m,y_m,z_m,r_m\n" + "".join(f"{x!r},{y!r},{z!r},{r!r}\n"
                                                 for x, y, z, r in a[:, 1:5]))


def config(c: case_mod.Case, theta: float, bed: Path, out: Path, fluctuations: bool) -> dict:
    g = c.grains
    return {"bed_csv": str(bed), "cell_m": list(c.domain.max_m[:2]),
            "bed_top_m": c.scene.bed_thickness_m, "fixed_base_m": c.scene.fixed_base_m,
            "water_top_m": c.domain.max_m[2], "d50_m": g.diameter_m,
            "grain_rho_kg_m3": g.rho_kg_m3, "contact_time_s": g.contact_time_s,
            "restitution": g.restitution, "friction": g.friction,
            "fluid_rho_kg_m3": c.fluid.rho_kg_m3, "fluid_mu_Pa_s": c.fluid.mu_Pa_s,
            "gravity_m_s2": list(c.run.gravity_m_s2), "shields": theta,
            "end_time_s": c.run.end_time_s - c.scene.spinup_time_s,
            "fluctuations": fluctuations, "dt_dem_s": c.coupling.dt_dem_s,
            "fluid_period_s": c.coupling.dt_fluid_s, "out_dir": str(out)}


def run(c: case_mod.Case, theta: float, point: Path, which: str) -> dict | None:
    """The baseline of one point (None for which = 'none'); kept: a rerun reads it."""
    if which == "none":
        return None
    out = point / "hydroforce"
    done = out / "summary.json"
    bed = out / "bed.csv"
    cfg = config(c, theta, bed, out, which == "hydroforce-fluctuations")
    old = out / "config.json"
    if done.exists() and old.exists() and read_json(old, "baseline config") == cfg:
        return read_json(done, "baseline summary")
    out.mkdir(parents=True, exist_ok=True)
    write_bed(point / "run", bed)
    write_json(old, cfg)
    environment.yadeimport_link()
    env = dict(os.environ, HFE_CONFIG=str(old), OMP_NUM_THREADS="1",
               PYTHONPATH=f"{BUILD / 'yadeimport'}:{ROOT}")
    print(f"[bedload] theta {theta:g}: HydroForceEngine baseline ({which}) -> {out}", flush=True)
    t0 = time.time()
    with open(out / "log.txt", "w") as log:
        rc = subprocess.call([SYSTEM_PYTHON, "-u", str(SCRIPT)], env=env, stdout=log,
                             stderr=subprocess.STDOUT)
    if rc != 0 or not done.exists():
        tail = "".join((out / "log.txt").read_text().splitlines(True)[-8:])
        raise RunError(f"HydroForceEngine baseline failed (exit {rc}); see {out}/log.txt:\n{tail}")
    s = json.loads(done.read_text())
    print(f"[bedload] theta {theta:g}: HydroForceEngine q* {s['q_star']:.3g} +- "
          f"{s['q_star_stderr']:.2g}; {time.time() - t0:.0f} s", flush=True)
    return s
