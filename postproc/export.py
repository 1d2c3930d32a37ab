# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""ParaView-ready output of a run: grains as VTK point clouds, the fluid via its .foam file.

    vtk/grains_<time>.vtp   one per particle write time: diameter, velocity and the
                            fluid forces (drag, pressure, buoyancy, added mass, total)
    fluid/fluid.foam        open it in ParaView for U, p, alpha (fluid fraction), fPart
    summary.json            grains, exchanges, wall time, bed top, largest momentum imbalance
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from scour.core.atomic import write_json

from postproc import readers


def grains_vtk(run_dir, time: str):
    import pyvista as pv
    p = readers.read_particles(run_dir, time)
    pts = np.column_stack([p["x_m"], p["y_m"], p["z_m"]])
    cloud = pv.PolyData(pts)
    cloud["diameter_m"] = p["d_m"]
    cloud["velocity_m_s"] = np.column_stack([p["vx_m_s"], p["vy_m_s"], p["vz_m_s"]])
    cloud["eps"] = p["eps"]
    for name in ("Fdrag", "Fpress", "Fbuoy", "Fam", "F"):
        cloud[f"{name}_N"] = np.column_stack([p[f"{name}_x_N"], p[f"{name}_y_N"], p[f"{name}_z_N"]])
    return cloud


def export(run_dir) -> dict:
    run_dir = Path(run_dir)
    if not (run_dir / "yade").exists():
        return _export_fluid_only(run_dir)
    out = run_dir / "vtk"
    out.mkdir(exist_ok=True)
    times = readers.particle_times(run_dir)
    for t in times:
        grains_vtk(run_dir, t).save(out / f"grains_{t}.vtp")
    (run_dir / "fluid" / "fluid.foam").touch()
    final = readers.read_final(run_dir)
    z = np.array([g["pos"][2] for g in final["grains"]]) if final["grains"] else np.zeros(0)
    bal = readers.read_balance(run_dir)
    summary = {
        "grains": len(final["grains"]),
        "exchanges": final["exchanges"],
        "yade_wall_s": final["wall_s"],
        "grain_top_z_m": float(z.max()) if z.size else None,
        "grain_mean_z_m": float(z.mean()) if z.size else None,
        "max_momentum_imbalance": float(bal[:, -1].max()) if bal.size else None,
        "vtk_files": len(times),
    }
    write_json(run_dir / "summary.json", summary)
    return summary


def _export_fluid_only(run_dir: Path) -> dict:
    """A run without grains: the fluid case and its write times."""
    fluid = run_dir / "fluid"
    (fluid / "fluid.foam").touch()
    times = sorted((p.name for p in fluid.iterdir() if _is_time(p.name) and p.name != "0"),
                   key=float)
    if not times:   # a decomposed run: the time directories are per processor
        proc0 = fluid / "processor0"
        times = sorted((p.name for p in proc0.iterdir() if _is_time(p.name) and p.name != "0"),
                       key=float) if proc0.exists() else []
    summary = {"grains": 0, "fluid_only": True, "write_times": times}
    write_json(run_dir / "summary.json", summary)
    return summary


def _is_time(name: str) -> bool:
    try:
        float(name)
        return True
    except ValueError:
        return False
