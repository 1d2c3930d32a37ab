# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The reference paper's scour figures (its Figs. 7-9) from a sand-bed run, as CSV and PNG.

- Fig. 7, ``paper_fig7_bed_profiles``: bed elevation along the zx plane through the pile
  axis (the centreline, y = W/2) at every snapshot;
- Fig. 8, ``paper_fig8_ux``: U_x at the last fluid time along the symmetry line
  (y = W/2, along x) and beside the pile (x = pile axis, from the pile surface to the
  side wall at y = W), at z = 3 mm and 20 mm above the domain floor (the paper's z). The
  paper's "beside the pile (at y = 2.5m)" is a misprint; this is the rigid-pile
  validation's line (postproc/pile_flow.py);
- Fig. 9, ``paper_fig9_bed_change``: the bed level change over time just downstream of
  the pile (mean over x in [R, R + D/2] behind its surface, |y - y_axis| < D/4), with the
  same strip upstream for contrast.

Written into RUN/bed/ by `scour export-bed RUN --paper-figures`.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .bed import BedRun
from .bed.measures import profiles
from .pile_flow import latest_reader, sample_points, write_table

HEIGHTS_M = (0.003, 0.020)        # the paper's Fig. 8 levels above the floor
STRIP_OVER_D = (0.5, 0.25)        # Fig. 9: strip length behind the pile, half width


def bed_profiles(bed: BedRun) -> dict:
    """{'x_m', 't_s': [...], 'z_bed_m': (n_t, n_x)} along the centreline."""
    rows, x = [], None
    for name in bed.names:
        p = profiles(bed.surface(name), bed.grid, bed.pile)["centreline"]
        x = p["s_m"]
        rows.append(p["z_bed_m"])
    return {"x_m": x, "t_s": [bed.time_of(n) for n in bed.names], "z_bed_m": np.array(rows)}


def strip_change(bed: BedRun) -> dict:
    """Mean bed change (m) over time in the strips just behind and just ahead of the pile."""
    g, p = bed.grid, bed.pile
    D, R = p.diameter_m, p.radius_m
    X, Y = np.meshgrid(g.xc, g.yc)
    near_y = np.abs(Y - p.y_m) < STRIP_OVER_D[1] * D
    behind = near_y & (X > p.x_m + R) & (X < p.x_m + R + STRIP_OVER_D[0] * D)
    ahead = near_y & (X < p.x_m - R) & (X > p.x_m - R - STRIP_OVER_D[0] * D)
    out = {"t_s": [], "downstream_m": [], "upstream_m": []}
    for name in bed.names:
        dz = bed.dz(bed.surface(name))
        out["t_s"].append(bed.time_of(name))
        out["downstream_m"].append(float(np.nanmean(np.where(behind, dz, np.nan))))
        out["upstream_m"].append(float(np.nanmean(np.where(ahead, dz, np.nan))))
    return out


def ux_lines(run_dir: Path, case) -> dict:
    """U_x on the Fig. 8 lines at the newest fluid time: {name: {'s_m', 'Ux_m_s'}}, time."""
    reader = latest_reader(Path(run_dir) / "fluid")
    mesh = reader.read()["internalMesh"]
    L, W, _ = case.domain.max_m
    D, xa, ya = case.pile.diameter_m, case.pile.x_m, 0.5 * W
    step = 0.01 * D
    xs = np.linspace(0.0, L, int(round(L / step)) + 1)
    ys = np.linspace(ya + 0.5 * D, W, int(round((W - ya - 0.5 * D) / step)) + 1)
    out = {}
    for z in HEIGHTS_M:
        tag = f"z{1000 * z:g}mm"
        for name, pts, s in ((f"symmetry_{tag}", np.column_stack(
                                [xs, np.full_like(xs, ya), np.full_like(xs, z)]), xs),
                             (f"beside_{tag}", np.column_stack(
                                [np.full_like(ys, xa), ys, np.full_like(ys, z)]), ys)):
            u = sample_points(mesh, pts, "U")[:, 0]
            u[np.hypot(pts[:, 0] - xa, pts[:, 1] - ya) < 0.5 * D] = np.nan
            out[name] = {"s_m": s, "Ux_m_s": u}
    return out, float(reader.active_time_value)


def write_all(run_dir, out_dir=None) -> list:
    """Write the three figures' CSV and PNG into out_dir (default RUN/bed); the paths."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from scour import case as case_mod
    run_dir = Path(run_dir)
    out = Path(out_dir or run_dir / "bed")
    out.mkdir(parents=True, exist_ok=True)
    case = case_mod.load(run_dir / "case.json")
    bed = BedRun(run_dir)
    xa, D = case.pile.x_m, case.pile.diameter_m
    files = []

    prof = bed_profiles(bed)
    cols = [list(prof["x_m"])] + [list(r) for r in prof["z_bed_m"]]
    names = ["x_m"] + [f"z_bed_m_t{t:g}s" for t in prof["t_s"]]
    write_table(out / "paper_fig7_bed_profiles.csv", names, cols)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for t, z in zip(prof["t_s"], prof["z_bed_m"]):
        ax.plot(1e3 * (prof["x_m"] - xa), 1e3 * z, lw=1, label=f"t = {t:g} s")
    ax.axvspan(-0.5e3 * D, 0.5e3 * D, color="0.8", label="pile")
    ax.set(xlabel="x from the pile axis (mm)", ylabel="bed elevation (mm)",
           title=f"{case.name}: bed along the zx plane through the pile axis (Fig. 7)")
    ax.legend(fontsize=6, ncol=3)
    fig.tight_layout()
    fig.savefig(out / "paper_fig7_bed_profiles.png", dpi=130)
    plt.close(fig)
    files += [out / "paper_fig7_bed_profiles.csv", out / "paper_fig7_bed_profiles.png"]

    lines, t_fluid = ux_lines(run_dir, case)
    cols, names = [], []
    for name, ln in lines.items():
        cols += [list(ln["s_m"]), list(ln["Ux_m_s"])]
        names += [f"{name}_s_m", f"{name}_Ux_m_s"]
    n = max(len(c) for c in cols)
    cols = [c + [float("nan")] * (n - len(c)) for c in cols]
    write_table(out / "paper_fig8_ux.csv", names, cols)
    fig, axs = plt.subplots(1, 2, figsize=(10, 3.5))
    for name, ln in lines.items():
        ax = axs[0] if name.startswith("symmetry") else axs[1]
        s = ln["s_m"] - (xa if name.startswith("symmetry") else 0.5 * case.domain.max_m[1])
        ax.plot(1e3 * s, ln["Ux_m_s"], label=name.split("_")[1].replace("z", "z = "))
    axs[0].set(xlabel="x from the pile axis (mm)", ylabel="U_x (m/s)",
               title=f"symmetry line, t = {t_fluid:g} s")
    axs[1].set(xlabel="y from the pile axis (mm)", title="beside the pile (x = pile axis)")
    for ax in axs:
        ax.axhline(0, color="0.6", lw=0.5)
        ax.legend(fontsize=7)
    fig.suptitle(f"{case.name}: horizontal velocity (Fig. 8)")
    fig.tight_layout()
    fig.savefig(out / "paper_fig8_ux.png", dpi=130)
    plt.close(fig)
    files += [out / "paper_fig8_ux.csv", out / "paper_fig8_ux.png"]

    ch = strip_change(bed)
    write_table(out / "paper_fig9_bed_change.csv",
                ["t_s", "downstream_change_m", "upstream_change_m"],
                [ch["t_s"], ch["downstream_m"], ch["upstream_m"]])
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(ch["t_s"], 1e3 * np.array(ch["downstream_m"]), "o-", label="behind the pile")
    ax.plot(ch["t_s"], 1e3 * np.array(ch["upstream_m"]), "s--", label="ahead of the pile")
    ax.set(xlabel="t (s)", ylabel="mean bed change (mm)",
           title=f"{case.name}: bed level change next to the pile (Fig. 9)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "paper_fig9_bed_change.png", dpi=130)
    plt.close(fig)
    files += [out / "paper_fig9_bed_change.csv", out / "paper_fig9_bed_change.png"]
    return files
