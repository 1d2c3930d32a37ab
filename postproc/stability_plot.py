# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The stability map of `scour bench stability` (scour/bench/stability.py): a PNG of
the runs on pairs of the ratios the guards judge, coloured by outcome, and a markdown
table."""
from __future__ import annotations

from pathlib import Path

from scour.core import tables

from .plots import pyplot

COLOURS = {"bounded": "tab:green", "blew-up-detected": "tab:red", "unbounded": "tab:orange",
           "failed-other": "tab:purple", "silent-NaN": "black", "hung": "tab:brown",
           "refused": "tab:gray"}
# (x, y, guard limit on x, guard limit on y): the guards refuse above 1 on the
# DEM and tau_p ratios and above run.cfl_max (0.5) on the Courant estimate; the
# cell/grain volume is shown as d/dx, where 'centroid' refuses above 1.0 for the
# default base (eps_min 0.3, diameter spread 0.1: (0.7 6/pi / 1.1^3)^(1/3))
PANELS = [("dt_dem_over_dt_crit", "dt_fluid_over_tau_p", 1.0, 1.0),
          ("dt_dem_over_dt_crit", "d_over_dx", 1.0, 1.0),
          ("courant_estimate", "dt_fluid_over_tau_p", 0.5, 1.0),
          ("d_over_dx", "courant_estimate", 1.0, 0.5)]


def plot(rows: list, path: Path) -> None:
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(11, 9))
    for ax, (kx, ky, lx, ly) in zip(axes.flat, PANELS):
        for r in rows:
            refused = bool(r.get("guards_refuse"))
            ax.scatter(float(r[kx]), float(r[ky]), s=60, c=COLOURS.get(r["status"], "k"),
                       marker="x" if refused else "o", linewidths=2, zorder=3, alpha=0.8)
            ax.annotate(r["id"], (float(r[kx]), float(r[ky])), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
        for lim, line in ((lx, ax.axvline), (ly, ax.axhline)):
            if lim is not None:
                line(lim, color="0.5", ls="--", lw=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(kx)
        ax.set_ylabel(ky)
        ax.grid(True, which="both", alpha=0.3)
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=s)
               for s, c in COLOURS.items() if any(r["status"] == s for r in rows)]
    handles += [plt.Line2D([], [], marker="o", ls="", color="k", label="guards pass"),
                plt.Line2D([], [], marker="x", ls="", color="k", label="guards refuse")]
    fig.legend(handles=handles, loc="upper center", ncol=4, fontsize=9)
    fig.suptitle("Stability map (dashed: the guards' limits)", y=0.93, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _g(v) -> str:
    if v in (None, ""):
        return "-"
    try:
        return f"{float(v):.3g}"
    except (TypeError, ValueError):
        return str(v)


def table(rows: list) -> str:
    cols = ["id", "dt_dem/crit", "dt_f/tau_p", "Co est", "Co max", "d/dx", "guards refuse",
            "status", "v_grain m/s", "U max m/s", "flux m/s", "KE/E_avail", "wall s"]
    keys = ["dt_dem_over_dt_crit", "dt_fluid_over_tau_p", "courant_estimate", "max_courant",
            "d_over_dx", "guards_refuse", "status", "max_grain_speed_m_s",
            "max_fluid_speed_m_s", "max_flux_speed_m_s", "grain_ke_over_available", "wall_s"]
    cells = [dict(zip(cols, [r["id"]] + [_g(r.get(k)) or "-" for k in keys])) for r in rows]
    return "\n".join(tables.markdown(cols, cells, cell=str))
