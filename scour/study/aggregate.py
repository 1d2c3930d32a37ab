# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Aggregation of a parameter study (scour/study/sweep.py): results.csv, plots, bed profiles.

OUT/results.csv, one row per run (SI units):
    run_id, status, <each varied case key>, d50_m, pile_diameter_m, velocity_m_s,
    water_depth_m, shields, shields_critical, shields_ratio, Re_D, D_over_d50, froude,
    max_scour_depth_m, max_scour_time_s, max_scour_x_m, max_scour_y_m,
    max_scour_theta_deg, scour_depth_end_m, scour_end_over_D, t50_s,
    scour_depth_initial_m, t50_growth_s, simulated_s,
    wall_s, run_wall_s, attempts, error
  max_scour_*      the largest maximum scour depth of any snapshot, and where and when
                   (postproc/bed/measures.py: deepest column within 3 D of the pile)
  scour_depth_end  the maximum scour depth at the last snapshot (metrics.json)
  t50_s            first time the history's maximum scour depth reaches half of
                   scour_depth_end (linear between snapshots; bed/scour_history.csv).
                   The t = 0 surface already reads ~0.3-0.6 d50 of bed roughness as
                   "depth" (scour_depth_initial_m), so t50 is 0 when scour_depth_end
                   is below twice that; t50_growth_s: first time the depth reaches
                   initial + half of (end - initial), the half-time of this run's growth.
  froude           V / sqrt(g h), h = water depth above the bed (domain top - bed
                   thickness); shields etc. from scour/case/sediment.py (far field, log law)
  wall_s           the sweep's wall time for the run, summed over attempts (deposition,
                   meshing, coupled run, bed export); run_wall_s: the coupled job only
OUT/plots/scour_vs_<key>.png    S/D against each varied key, with the equilibrium
                   references of scour_equilibrium_references.csv for the same runs
OUT/bed_profiles.csv            run_id, <varied keys>, x_m, y_m, z_bed_m, dz_m: every
                   finished run's last bed on one grid (NaN in the pile)
OUT/bed_profiles.vtm            the same as a VTK multi-block, one block per run
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from postproc import bed, equilibrium
from scour.case import sediment
from scour.core import tables
from scour.core.atomic import write_text

from postproc.plots import pyplot, save_fig

from .layout import run_dir

G_M_S2 = 9.81
DERIVED = ("d50_m", "pile_diameter_m", "velocity_m_s", "water_depth_m", "shields",
           "shields_critical", "shields_ratio", "Re_D", "D_over_d50", "froude")
OUTPUTS = ("max_scour_depth_m", "max_scour_time_s", "max_scour_x_m", "max_scour_y_m",
           "max_scour_theta_deg", "scour_depth_end_m", "scour_end_over_D", "t50_s",
           "scour_depth_initial_m", "t50_growth_s", "simulated_s", "wall_s", "run_wall_s", "attempts", "error")


def _json(path: Path):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None


# ==== numbers ========================================================================
def derived(case) -> dict:
    """Shields, Re_D, D/d50 and Froude of a sand-bed pile case (scour.case.Case)."""
    n = sediment.numbers(case)
    g = math.sqrt(sum(c * c for c in case.run.gravity_m_s2)) or G_M_S2
    V, h = case.flow.mean_velocity_m_s, n["water_depth_m"]
    return {"d50_m": case.grains.diameter_m, "pile_diameter_m": case.pile.diameter_m,
            "velocity_m_s": V, "water_depth_m": h, "shields": n["shields"],
            "shields_critical": n["shields_critical"], "shields_ratio": n["shields_ratio"],
            "Re_D": n["Re_D"], "D_over_d50": n["D_over_d50"], "froude": n["froude"]}


def read_history(run_dir) -> tuple:
    """(t_s, max_m) arrays of bed/scour_history.csv."""
    a = np.genfromtxt(Path(run_dir) / "bed" / "scour_history.csv", delimiter=",", names=True)
    a = np.atleast_1d(a)
    return np.asarray(a["t_s"], float), np.asarray(a["max_m"], float)


def time_to_fraction(t, s, target: float) -> float | None:
    """First time s(t) reaches target, linear between samples; None if never."""
    if not (target > 0 and math.isfinite(target)):
        return None
    for k in range(len(t)):
        if s[k] >= target:
            if k == 0:
                return float(t[0])
            f = (target - s[k - 1]) / (s[k] - s[k - 1])
            return float(t[k - 1] + f * (t[k] - t[k - 1]))
    return None


def _num(v):
    return None if v is None or not math.isfinite(float(v)) else float(v)


def run_outputs(run_dir) -> dict:
    """The scour numbers of a finished run (see the module docstring)."""
    run_dir = Path(run_dir)
    m = _json(run_dir / "metrics.json")
    t, s = read_history(run_dir)
    k = int(np.nanargmax(s))
    end = float(m["max_scour_depth_m"])
    br = bed.BedRun(run_dir)
    mk = bed.metrics_bed(br, br.names[k]) if br.names[k] != br.names[-1] else m["bed"]
    D = float(m["bed"]["pile_diameter_m"])
    return {"max_scour_depth_m": float(s[k]), "max_scour_time_s": float(t[k]),
            "max_scour_x_m": mk["max_scour_location_m"][0],
            "max_scour_y_m": mk["max_scour_location_m"][1],
            "max_scour_theta_deg": mk["max_scour_theta_deg"],
            "scour_depth_end_m": end, "scour_end_over_D": end / D,
            "t50_s": time_to_fraction(t, s, 0.5 * end),
            "scour_depth_initial_m": float(s[0]),
            "t50_growth_s": (time_to_fraction(t, s, s[0] + 0.5 * (end - s[0]))
                             if end > s[0] else None),
            "simulated_s": m["simulated_s"],
            "run_wall_s": m["wall_s"]}


def results_rows(study, out) -> list:
    rows = []
    for spec in study.runs:
        rdir = run_dir(out, spec)
        st = _json(rdir / "sweep_status.json") or {}
        finished = (rdir / "metrics.json").exists()
        row = {"run_id": spec.run_id,
               "status": "finished" if finished else st.get("status", "not started"),
               **spec.params, **derived(spec.case)}
        row.update({k: None for k in OUTPUTS})
        row.update(wall_s=st.get("wall_s"), attempts=st.get("attempts"),
                   error=None if finished else st.get("error"))
        if finished:
            try:
                row.update(run_outputs(rdir))
            except Exception as e:            # a run whose bed files cannot be read
                row.update(status="failed", error=f"aggregation: {type(e).__name__}: {e}")
        rows.append(row)
    return rows


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, dict)):
        return json.dumps(v)
    return str(v)


def write_csv(path, rows: list, columns: list) -> None:
    tables.write_csv(path, columns, rows, cell=_cell)


# ==== equilibrium references =========================================================
def equilibrium_S_over_D(row: dict, refs=equilibrium.KNOWN) -> dict:
    """postproc/equilibrium.S_over_D for a results row (D50: the model grain)."""
    return equilibrium.S_over_D(row["pile_diameter_m"], row["water_depth_m"], row["froude"],
                                row["d50_m"], refs)


# ==== plots ==========================================================================
def plot_vs(path, rows: list, key: str, others: list, refs) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(11.5, 5))
    groups = {}
    for r in rows:
        groups.setdefault(tuple((k, json.dumps(r[k])) for k in others), []).append(r)
    styles = {"Sumer & Fredsoe live bed, S/D = 1.3": ":", "HEC-18 CSU": "--",
              "Froehlich (1991)": "-."}
    for n, (g, rs) in enumerate(sorted(groups.items())):
        rs = sorted(rs, key=lambda r: r[key])
        colour = f"C{n % 10}"
        label = ", ".join(f"{k.split('.')[-1]} = {json.loads(v)}" for k, v in g) or "runs"
        x = [r[key] for r in rs]
        done = [r for r in rs if r["status"] == "finished"]
        if done:
            ax.plot([r[key] for r in done], [r["scour_end_over_D"] for r in done], "o-",
                    color=colour, label=f"{label}: simulated, end of run")
            ax.plot([r[key] for r in done],
                    [r["max_scour_depth_m"] / r["pile_diameter_m"] for r in done], "^",
                    color=colour, mfc="none", label=f"{label}: simulated, largest")
        # the deepest column of a flat bed reads 0.65 d50 (postproc/bed/surface.py): below it,
        # a "scour depth" is the bed's own roughness
        ax.plot(x, [0.65 * r["d50_m"] / r["pile_diameter_m"] for r in rs], "-", color=colour,
                lw=3, alpha=0.25, label=f"{label}: flat-bed roughness 0.65 d50")
        for name, ls in styles.items():
            ys = [equilibrium_S_over_D(r, refs).get(name) for r in rs]
            if any(y is not None for y in ys):
                ax.plot(x, ys, ls, color=colour, lw=1,
                        label=f"{label}: {name} (equilibrium)" if n == 0 or len(groups) < 3
                        else None)
    ax.set_yscale("log")
    ax.set(xlabel=key, ylabel="scour depth S / D",
           title=f"scour depth against {key}\n(simulated: seconds of scour; references: "
                 f"equilibrium)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save_fig(fig, path)
    plt.close(fig)


# ==== bed profiles on one grid =======================================================
def common_grid(cases: list) -> bed.Grid:
    """The bed grid (postproc/bed/geometry.py Grid.from_case) of the coarsest run, over the bed
    region all runs share: every run's surface is computed on these columns."""
    ds = [bed.case_dict(c) for c in cases]
    c = json.loads(json.dumps(max(ds, key=lambda d: d["grains"]["diameter_m"])))
    xr = [d["scene"]["bed_x_range_m"] for d in ds]
    c["scene"]["bed_x_range_m"] = [max(r[0] for r in xr), min(r[1] for r in xr)]
    c["domain"]["min_m"][1] = max(d["domain"]["min_m"][1] for d in ds)
    c["domain"]["max_m"][1] = min(d["domain"]["max_m"][1] for d in ds)
    return bed.Grid.from_case(c)


def final_bed_on(run_dir, grid: bed.Grid) -> tuple:
    """(z_bed, dz, z_bed at t = 0 or None, level, t_s) of a run's last snapshot on grid."""
    br = bed.BedRun(run_dir)

    def surf(name):
        g = br.grains(name)
        return bed.bed_surface(g["x_m"], g["y_m"], g["z_m"], g["r_m"], grid, br.pile,
                               d50=br.d50, z_floor=br.z_floor, phi_threshold=br.phi_threshold)
    z = surf(br.names[-1])
    z0 = surf(br.initial) if br.initial is not None else None
    level = (bed.bed_level(z0, grid, br.pile) if z0 is not None
             else (br.bed_thickness or bed.bed_level(z, grid, br.pile)))
    dz = z - z0 if z0 is not None else z - level
    return z, dz, z0, level, br.time_of(br.names[-1])


def export_profiles(study, out, rows: list) -> tuple:
    """bed_profiles.csv (long format) and bed_profiles.vtm of the finished runs."""
    import pyvista as pv
    out = Path(out)
    done = [(s, r) for s, r in zip(study.runs, rows) if r["status"] == "finished"]
    keys = study.keys
    lines = [",".join(["run_id", *keys, "x_m", "y_m", "z_bed_m", "dz_m"])]
    blocks = pv.MultiBlock()
    if done:
        grid = common_grid([s.case for s, _ in done])
        X, Y = grid.centres()
        for spec, _ in done:
            z, dz, z0, level, t = final_bed_on(run_dir(out, spec), grid)
            head = ",".join([spec.run_id, *(_cell(spec.params[k]) for k in keys)])
            lines += [f"{head},{x:.9g},{y:.9g},{a:.9g},{b:.9g}"
                      for x, y, a, b in zip(X.ravel(), Y.ravel(), z.ravel(), dz.ravel())]
            sg = bed.surface_vtk(grid, z, dz, level, z0, t)
            for k in keys:
                v = spec.params[k]
                if isinstance(v, (int, float)) and not isinstance(v, bool):
                    sg.field_data[k] = np.array([float(v)])
            blocks[spec.run_id] = sg
    csv_path, vtm = out / "bed_profiles.csv", out / "bed_profiles.vtm"
    write_text(csv_path, "\n".join(lines) + "\n")
    blocks.save(str(vtm))
    return csv_path, vtm


def aggregate(study, out) -> dict:
    """results.csv, plots/ and the bed profiles of a study folder."""
    out = Path(out)
    rows = results_rows(study, out)
    cols = ["run_id", "status", *study.keys, *DERIVED, *OUTPUTS]
    write_csv(out / "results.csv", rows, cols)
    refs = equilibrium.KNOWN
    plots = []
    (out / "plots").mkdir(exist_ok=True)
    for key in study.keys:
        if len({json.dumps(r[key]) for r in rows}) < 2:
            continue
        if not all(isinstance(r[key], (int, float)) for r in rows):
            continue
        p = out / "plots" / f"scour_vs_{key}.png"
        plot_vs(p, rows, key, [k for k in study.keys if k != key], refs)
        plots.append(str(p))
    csv_path, vtm = export_profiles(study, out, rows)
    return {"rows": rows, "results_csv": str(out / "results.csv"), "plots": plots,
            "profiles_csv": str(csv_path), "profiles_vtm": str(vtm)}
