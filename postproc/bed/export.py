# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The bed files engineers use, written from a run (:func:`export_bed`): CSV tables,
VTK for ParaView and PNG figures. pyvista and matplotlib are imported inside the
writers, so this module imports with numpy only (YADE's Python exports CSV).

Files (``export_bed``, under RUN/bed/; every write atomic)
----------------------------------------------------------
    z_bed_<t>.csv       x_m, y_m, z_bed_m, dz_m for every column (nan in the pile)
    profiles_<t>.csv    profile, s_m, z_bed_m, dz_m (centreline and transverse)
    scour_history.csv   t_s, front_m, side_left_m, side_right_m, back_m, max_m (all t)
    bed_<t>.vts         the surface as a StructuredGrid (points at the column centres,
                        z = z_bed; point data z_bed_m, dz_m, scour_depth_m,
                        z_bed_initial_m; cells in the pile hidden) - ParaView
    grains_<t>.vtp      the grains as points with radius_m, diameter_m, id
    bed_change_<t>.png  map of dz with the pile, the deepest point and the samples
    profiles_<t>.png    the two profiles at t and at t = 0
    scour_history.png   S(t) at the front, sides, back and the maximum
    metrics_bed.json    :func:`metrics_bed`
<t> is the snapshot's own name; by default only the last snapshot's field files are
written (``times='all'``: every snapshot, plus bed.pvd, a ParaView time series);
the history always covers every snapshot.
"""
from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np

from scour.core.atomic import write_json, write_text
from scour.core.errors import CaseError

from ..plots import pyplot, save_fig, tmp_beside
from .geometry import Grid, Pile
from .measures import profiles, sample_points
from .run import HISTORY_COLUMNS, BedRun, metrics_bed, scour_history

#: The columns of profiles_<t>.csv.
PROFILE_COLUMNS = ("profile", "s_m", "z_bed_m", "dz_m")
#: What export_bed can write.
FORMATS = ("csv", "vtk", "png")


def _f(v) -> str:
    return f"{float(v):.9g}"


def write_surface_csv(path, grid: Grid, z_bed, dz) -> None:
    X, Y = grid.centres()
    rows = ["x_m,y_m,z_bed_m,dz_m"]
    rows += [f"{_f(a)},{_f(b)},{_f(c)},{_f(d)}"
             for a, b, c, d in zip(X.ravel(), Y.ravel(), np.ravel(z_bed), np.ravel(dz))]
    write_text(path, "\n".join(rows) + "\n")


def write_profiles_csv(path, prof: dict) -> None:
    rows = [",".join(PROFILE_COLUMNS)]
    for name, p in prof.items():
        rows += [f"{name},{_f(s)},{_f(zb)},{_f(d)}"
                 for s, zb, d in zip(p["s_m"], p["z_bed_m"], p["dz_m"])]
    write_text(path, "\n".join(rows) + "\n")


def write_history_csv(path, rows) -> None:
    lines = [",".join(HISTORY_COLUMNS)] + [",".join(_f(v) for v in r) for r in rows]
    write_text(path, "\n".join(lines) + "\n")


def _save_mesh(mesh, path: Path) -> None:
    tmp = tmp_beside(path)
    mesh.save(str(tmp))
    os.replace(tmp, path)


def surface_vtk(grid: Grid, z_bed, dz, level: float, z_bed0=None, t_s: float | None = None):
    """pyvista.StructuredGrid of the bed surface: points at the column centres,
    z = z_bed (the level inside the pile, whose cells are hidden)."""
    import pyvista as pv
    X, Y = grid.centres()
    z = np.asarray(z_bed, float)
    pile = ~np.isfinite(z)
    Z = np.where(pile, level, z)
    sg = pv.StructuredGrid(X.T[:, :, None], Y.T[:, :, None], Z.T[:, :, None])
    sg.point_data["z_bed_m"] = z.ravel()
    sg.point_data["dz_m"] = np.asarray(dz, float).ravel()
    sg.point_data["scour_depth_m"] = (level - z).ravel()
    if z_bed0 is not None:
        sg.point_data["z_bed_initial_m"] = np.asarray(z_bed0, float).ravel()
    if t_s is not None:
        sg.field_data["time_s"] = np.array([t_s])
    if grid.nx > 1 and grid.ny > 1:
        hide = pile[:-1, :-1] | pile[1:, :-1] | pile[:-1, 1:] | pile[1:, 1:]
        if hide.any():
            sg = sg.hide_cells(np.flatnonzero(hide.ravel()))
    return sg


def grains_vtk(grains: dict):
    import pyvista as pv
    pts = np.column_stack([grains["x_m"], grains["y_m"], grains["z_m"]])
    cloud = pv.PolyData(pts if len(pts) else np.zeros((0, 3)))
    cloud.point_data["radius_m"] = grains["r_m"]
    cloud.point_data["diameter_m"] = 2.0 * grains["r_m"]
    cloud.point_data["id"] = grains["id"]
    return cloud


def figure_bed_change(path, grid: Grid, pile: Pile, dz, metrics: dict, title: str = "") -> None:
    plt = pyplot()
    from matplotlib.patches import Circle
    X, Y = grid.centres()
    d = np.ma.masked_invalid(np.asarray(dz, float))
    lim = float(np.nanmax(np.abs(dz))) if np.isfinite(dz).any() else 0.0
    lim = max(lim, 1e-6 * pile.diameter_m)
    aspect = (grid.y1 - grid.y0) / (grid.x1 - grid.x0)
    fig, ax = plt.subplots(figsize=(10, max(3.0, 10 * aspect) + 1.0))
    from matplotlib.ticker import MaxNLocator
    levels = np.linspace(-lim, lim, 22)          # an odd number of bands: 0 in the middle one
    ticks = MaxNLocator(nbins=8, symmetric=True).tick_values(-lim, lim)
    cs = ax.contourf(X, Y, d, levels=levels, cmap="RdBu", extend="neither")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")      # a flat field has no contour lines
        ax.contour(X, Y, d, levels=ticks[ticks != 0], colors="k", linewidths=0.4)
    fig.colorbar(cs, ax=ax, ticks=ticks[np.abs(ticks) <= lim],
                 label="bed change dz (m): < 0 erosion, > 0 deposition")
    ax.add_patch(Circle((pile.x_m, pile.y_m), pile.radius_m, fc="0.6", ec="k", zorder=3))
    xm, ym = metrics["max_scour_location_m"]
    if xm is not None:
        ax.plot(xm, ym, "kx", ms=9, mew=2,
                label=f"max scour {metrics['max_scour_depth_m']:.4g} m "
                      f"({metrics['max_scour_over_D']:.3g} D)")
    for name, (px, py) in sample_points(grid, pile).items():
        ax.plot(px, py, "k.", ms=5)
    ax.set(xlim=(grid.x0, grid.x1), ylim=(grid.y0, grid.y1), aspect="equal",
           xlabel="x (m), from the inlet", ylabel="y (m)",
           title=title or f"bed change at t = {metrics['time_s']:g} s")
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save_fig(fig, path)
    plt.close(fig)


def figure_profiles(path, pile: Pile, prof: dict, prof0: dict | None, level, t_s: float,
                    title: str = "") -> None:
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(9, 7))
    spans = {"centreline": (pile.x_m, "x (m), from the inlet, at y = W/2"),
             "transverse": (pile.y_m, "y (m), at x = pile axis")}
    for ax, (name, p) in zip(axes, prof.items()):
        c, xlabel = spans[name]
        if prof0 is not None:
            ax.plot(prof0[name]["s_m"], prof0[name]["z_bed_m"], "0.5", lw=1, label="t = 0")
        ax.plot(p["s_m"], p["z_bed_m"], "b.-", ms=3, label=f"t = {t_s:g} s")
        if level is not None:
            ax.axhline(level, color="k", lw=0.6, ls="--", label="initial bed level")
        ax.axvspan(c - pile.radius_m, c + pile.radius_m, color="0.8", label="pile")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set(xlabel=xlabel, ylabel="z_bed (m)", title=name)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title or f"bed profiles at t = {t_s:g} s")
    fig.tight_layout()
    save_fig(fig, path)
    plt.close(fig)


def figure_history(path, rows, title: str = "") -> None:
    plt = pyplot()
    a = np.array(rows, float).reshape(-1, len(HISTORY_COLUMNS))
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for k, name in enumerate(HISTORY_COLUMNS[1:], start=1):
        ax.plot(a[:, 0], a[:, k], "o-" if name == "max_m" else ".-", ms=4,
                lw=2 if name == "max_m" else 1, label=name[:-2].replace("_", " "))
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set(xlabel="t (s)", ylabel="scour depth (m)", title=title or "scour depth at the pile")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_fig(fig, path)
    plt.close(fig)


def _pvd(path: Path, entries) -> None:
    body = "\n".join(f'    <DataSet timestep="{t!r}" group="" part="0" file="{f}"/>'
                     for t, f in entries)
    write_text(path, '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                     f"  <Collection>\n{body}\n  </Collection>\n</VTKFile>\n")


def export_bed(run_dir, formats=FORMATS, out_dir=None, times: str = "last",
               history: bool = True, **options) -> dict:
    """Write the bed files (module docstring) under RUN/bed/ (or out_dir).

    formats: any of 'csv', 'vtk', 'png' (a list or 'csv,vtk,png'); times: 'last' (the
    field files of the last snapshot) or 'all' (of every snapshot); metrics_bed.json is
    always written; history: the scour history over every snapshot too (a running
    run's per-snapshot export leaves it to the end: it reads every snapshot, 41 s a
    write at the 20th snapshot of the paper's 390,729-grain bed).
    Returns {'out_dir', 'times', 'files', 'metrics'}.
    """
    if isinstance(formats, str):
        formats = [f.strip() for f in formats.split(",") if f.strip()]
    bad = sorted(set(formats) - set(FORMATS))
    if bad or not formats:
        raise CaseError(f"--format {','.join(formats)!r}: format(s) {bad} unknown; known: "
                        f"{', '.join(FORMATS)}")
    if times not in ("last", "all"):
        raise CaseError(f"times = {times!r}: 'last' or 'all'")
    bed = BedRun(run_dir, **options)
    out = Path(out_dir) if out_dir is not None else bed.run_dir / "bed"
    out.mkdir(parents=True, exist_ok=True)
    names = bed.names if times == "all" else bed.names[-1:]
    files, series = [], []
    prof0 = (profiles(bed.z0, bed.grid, bed.pile, bed.z0) if bed.z0 is not None else None)
    for name in names:
        z = bed.surface(name)
        t = bed.time_of(name)
        dz = bed.dz(z)
        lev = bed.level_for(z)
        prof = profiles(z, bed.grid, bed.pile, bed.z0, lev)
        if "csv" in formats:
            write_surface_csv(out / f"z_bed_{name}.csv", bed.grid, z, dz)
            write_profiles_csv(out / f"profiles_{name}.csv", prof)
            files += [f"z_bed_{name}.csv", f"profiles_{name}.csv"]
        if "vtk" in formats:
            _save_mesh(surface_vtk(bed.grid, z, dz, lev, bed.z0, t), out / f"bed_{name}.vts")
            _save_mesh(grains_vtk(bed.grains(name)), out / f"grains_{name}.vtp")
            files += [f"bed_{name}.vts", f"grains_{name}.vtp"]
            series.append((t, f"bed_{name}.vts"))
        if "png" in formats:
            m = metrics_bed(bed, name)
            figure_bed_change(out / f"bed_change_{name}.png", bed.grid, bed.pile, dz, m)
            figure_profiles(out / f"profiles_{name}.png", bed.pile, prof, prof0, lev, t)
            files += [f"bed_change_{name}.png", f"profiles_{name}.png"]
    if len(series) > 1:
        _pvd(out / "bed.pvd", series)
        files.append("bed.pvd")
    rows = scour_history(bed) if history else None
    if rows is not None and "csv" in formats:
        write_history_csv(out / "scour_history.csv", rows)
        files.append("scour_history.csv")
    if rows is not None and "png" in formats:
        figure_history(out / "scour_history.png", rows)
        files.append("scour_history.png")
    metrics = metrics_bed(bed)
    write_json(out / "metrics_bed.json", metrics)
    files.append("metrics_bed.json")
    return {"out_dir": str(out), "times": names, "files": files, "metrics": metrics}
