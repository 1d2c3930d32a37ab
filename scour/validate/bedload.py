# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour validate bedload`: threshold of motion and bedload rate on a flat bed.

One periodic-bed case (cases/bedload-coarse: the demo's grains; cases/bedload-paper:
the paper's sand) is run at a series of Shields numbers, each set by the body force
(scour.case.sediment.body_force_for_shields), with the coupled 3-D solver and the
coupling model of the scour cases. Per point, under OUT/theta-<theta>/:
    run/           the coupled run (scour run)
    metrics.json   postproc.bedload.analyse: q*, the Shields number at the measured
                   bed surface, the laws at that Shields number
    hydroforce/    the baseline on the same bed: YADE's HydroForceEngine (1-D fluid,
                   hydroforce_baseline.py), unless --baseline none
and in OUT/:
    bedload.csv    shields, q_star (+- stderr), q_star_hydroforce, q_star_wong_parker,
                   q_star_mpm, ...
    bedload.png    q* against the Shields number, with both laws and the threshold
    metrics.json   critical_shields, its criterion, d_star, Soulsby & Whitehouse's value
A point whose metrics.json exists, made from the same case and settings, is not run
again: a long series can be stopped and continued.

Threshold criterion (stated in metrics.json): the Shields number at which q* reaches
Q_STAR_REFERENCE = 1e-3, interpolated linearly in (theta, log q*) between the two
points that bracket it. Wong & Parker's law reaches 1e-3 at theta = 0.0535, 8 % above
its own threshold 0.0495, so the reference rate measures the threshold, not the rate.

The fluid step of each point: the case's, cut to Courant 0.5 of the log-law surface
velocity of its u* (the model's own flow is slower, docs/validation-sediment.md),
with as many DEM steps per exchange as keep the case's DEM step.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

from scour import case as case_mod
from scour.case import sediment
from scour.core import tables
from scour.core.atomic import write_json
from scour.core.files import read_json
from scour.core.paths import ROOT
from scour.launch import run as run_mod
from scour.launch.prepare import check_out

from . import hydroforce_baseline

CASES = {"coarse": "bedload-coarse", "paper": "bedload-paper"}
DEFAULT_SHIELDS = (0.03, 0.06, 0.1, 0.2, 0.3, 0.45, 0.6)
Q_STAR_REFERENCE = 1e-3
COURANT = 0.5
COLUMNS = ["shields_target", "shields", "shields_nominal", "q_star", "q_star_stderr",
           "q_star_hydroforce", "q_star_hydroforce_stderr", "q_star_wong_parker",
           "q_star_mpm", "ratio_to_wong_parker", "n_moving_mean", "rate_drift",
           "bed_surface_m", "body_force_m_s2", "dt_fluid_s", "simulated_s", "wall_s"]


def point_overrides(base: case_mod.Case, theta: float) -> list:
    """The --set overrides of one Shields number on the base case."""
    if not 0.0 < theta <= 2.0:
        raise case_mod.CaseError(f"--shields {theta:g}: allowed range (0, 2] (beyond 1 the "
                                 f"whole bed is sheet flow, outside every bedload law)")
    g_b = sediment.body_force_for_shields(base, theta)
    h = base.domain.max_m[2] - base.scene.bed_thickness_m
    u_star = math.sqrt(g_b * h)
    z0 = sediment.roughness_length_m(base.grains.diameter_m)
    u_top = u_star / sediment.KAPPA * math.log1p(h / z0)
    dx = base.domain.cell_size_m[0]
    dt_dem = base.coupling.dt_fluid_s / base.coupling.dem_steps_per_exchange
    dt = min(base.coupling.dt_fluid_s, COURANT * dx / u_top)
    n = max(1, int(dt / dt_dem))
    return [f"flow.body_force_m_s2=[{g_b!r}, 0.0, 0.0]",
            f"coupling.dt_fluid_s={n * dt_dem!r}", f"coupling.dem_steps_per_exchange={n}"]


def point_dir(out: Path, theta: float) -> Path:
    return out / f"theta-{theta:.4g}"


def run_point(case_name: str, theta: float, out: Path, extra=()) -> dict:
    """One Shields number: the run and its metrics (kept: a rerun reads them)."""
    from postproc import bedload
    d = point_dir(out, theta)
    done = d / "metrics.json"
    base = case_mod.load(ROOT / "cases" / case_name, list(extra))
    over = point_overrides(base, theta) + list(extra)
    if done.exists():
        m = read_json(done, "bedload point")
        if m.get("case") == case_name and m.get("overrides") == over:
            print(f"[bedload] theta {theta:g}: done before ({done}), q* {m['q_star']:.3g}",
                  flush=True)
            return m
        print(f"[bedload] theta {theta:g}: {done} was run with other settings: running again",
              flush=True)
    c = case_mod.load(ROOT / "cases" / case_name, over)
    print(f"[bedload] theta {theta:g}: {c.bed_grain_estimate} grains, body force "
          f"{c.flow.body_force_m_s2[0]:.4g} m/s2, dt_fluid {c.coupling.dt_fluid_s:.3g} s, "
          f"{c.run.end_time_s:g} s simulated -> {d / 'run'}", flush=True)
    t0 = time.time()
    run_mod.launch(c, d / "run")
    m = bedload.analyse(d / "run", c)
    m.update(case=case_name, overrides=over, shields_target=theta, dt_fluid_s=c.coupling.dt_fluid_s,
             simulated_s=c.run.end_time_s, wall_s=time.time() - t0,
             ratio_to_wong_parker=(m["q_star"] / m["q_star_wong_parker"]
                                   if m["q_star_wong_parker"] > 0 else None))
    write_json(done, m)
    print(f"[bedload] theta {theta:g}: q* {m['q_star']:.3g} +- {m['q_star_stderr']:.2g} "
          f"(Wong & Parker {m['q_star_wong_parker']:.3g}, MPM {m['q_star_mpm']:.3g}) at "
          f"Shields {m['shields']:.4g} on the measured surface; {m['wall_s']:.0f} s", flush=True)
    return m


def critical_shields(rows: list) -> dict:
    """The threshold by the reference-rate criterion (module docstring)."""
    pts = sorted((r["shields"], r["q_star"]) for r in rows)
    crit = {"criterion": f"q* = {Q_STAR_REFERENCE:g}, interpolated linearly in (theta, "
                         f"log q*) between the bracketing points", "critical_shields": None}
    for (t0, q0), (t1, q1) in zip(pts, pts[1:]):
        if q0 < Q_STAR_REFERENCE <= q1:
            if q0 <= 0:     # no transport below: the threshold lies between, say where
                crit.update(critical_shields=t1, bracket=[t0, t1],
                            note=f"q* = {q0:.3g} <= 0 at {t0:g}: the upper point is given")
            else:
                f = math.log(Q_STAR_REFERENCE / q0) / math.log(q1 / q0)
                crit.update(critical_shields=t0 + f * (t1 - t0), bracket=[t0, t1])
            return crit
    if pts and pts[0][1] >= Q_STAR_REFERENCE:
        crit["note"] = f"q* >= {Q_STAR_REFERENCE:g} already at the lowest Shields {pts[0][0]:g}"
    elif pts:
        crit["note"] = f"q* < {Q_STAR_REFERENCE:g} up to the highest Shields {pts[-1][0]:g}"
    return crit


def plot(rows: list, crit: dict, theta_sw: float, path: Path, title: str) -> None:
    import numpy as np
    from postproc import bedload, plots
    plt = plots.pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    th = np.linspace(0.02, max(0.7, max(r["shields"] for r in rows) * 1.1), 200)
    ax.plot(th, bedload.q_star_wong_parker(th), "k-", label="Wong & Parker (2006)")
    ax.plot(th, bedload.q_star_mpm(th), "k--", label="Meyer-Peter & Mueller (1948)")
    ax.fill_between(th, bedload.q_star_wong_parker(th) / 1.5, bedload.q_star_wong_parker(th) * 1.5,
                    color="0.85", label="Wong & Parker x/÷ 1.5")
    floor = 1.5e-5      # the axis' bottom: a bed at rest (q* ~ 0, either sign) sits on it
    th_m = np.array([r["shields"] for r in rows])
    q = np.array([r["q_star"] for r in rows])
    up = q > floor
    ax.errorbar(th_m[up], q[up], yerr=np.array([r["q_star_stderr"] for r in rows])[up],
                fmt="o", color="C0", label="3-D VANS-DEM (ours)")
    hfe = [(r["shields_target"], r["q_star_hydroforce"]) for r in rows
           if r.get("q_star_hydroforce") is not None]
    if hfe:
        ax.plot([t for t, _ in hfe], [max(q, floor) for _, q in hfe], "s", color="C1",
                mfc="none", label="HydroForceEngine 1-D (YADE)")
    if (~up).any():
        ax.plot(th_m[~up], np.full((~up).sum(), floor), "v", color="C0", mfc="none",
                label=f"ours, q* < {floor:g} (bed at rest)")
    ax.axvline(theta_sw, color="C2", ls=":", label=f"Soulsby & Whitehouse {theta_sw:.3f}")
    if crit.get("critical_shields"):
        ax.axvline(crit["critical_shields"], color="C0", ls=":",
                   label=f"ours (q* = {Q_STAR_REFERENCE:g}) {crit['critical_shields']:.3f}")
    ax.axhline(Q_STAR_REFERENCE, color="0.6", lw=0.8)
    ax.set_yscale("log")
    ax.set_ylim(1e-5, 20)
    ax.set_xlabel("Shields number")
    ax.set_ylabel("q* = q_s / sqrt((s-1) g d^3)")
    ax.set_title(title)
    ax.legend(fontsize=7)
    fig.tight_layout()
    plots.save_fig(fig, path)
    plt.close(fig)


def validate(which: str = "coarse", out=None, shields=DEFAULT_SHIELDS, extra=(),
             baseline: str = "hydroforce") -> dict:
    if which not in CASES:
        raise case_mod.CaseError(f"scour validate bedload --grains {which!r}: allowed "
                                 f"{', '.join(CASES)}")
    name = CASES[which]
    out = Path(out) if out else ROOT / "runs" / f"validate-bedload-{which}"
    if out.is_dir() and any(out.iterdir()) and not any(out.glob("theta-*")):
        raise case_mod.CaseError(f"--out {out} exists and is not a bedload series (no "
                                 f"theta-* folders): choose another --out")
    base = case_mod.load(ROOT / "cases" / name, list(extra))
    for th in shields:          # every point's input and folder checked before the first runs
        case_mod.load(ROOT / "cases" / name, point_overrides(base, th) + list(extra))
        check_out(point_dir(out, th) / "run")
    rows = []
    if baseline not in hydroforce_baseline.CHOICES:
        raise case_mod.CaseError(f"--baseline {baseline!r}: allowed "
                                 f"{', '.join(hydroforce_baseline.CHOICES)}")
    for th in shields:
        m = run_point(name, th, out, extra)
        row = {k: m.get(k) for k in COLUMNS}
        c = case_mod.load(ROOT / "cases" / name, m["overrides"])
        b = hydroforce_baseline.run(c, th, point_dir(out, th), baseline)
        if b is not None:
            row.update(q_star_hydroforce=b["q_star"], q_star_hydroforce_stderr=b["q_star_stderr"])
        rows.append(row)
    n = sediment.numbers(base)
    crit = critical_shields(rows)
    hfe_rows = [{"shields": r["shields_target"], "q_star": r["q_star_hydroforce"]}
                for r in rows if r.get("q_star_hydroforce") is not None]
    summary = dict(crit, case=name, d_star=n["d_star"], baseline=baseline,
                   critical_shields_soulsby_whitehouse=n["shields_critical"],
                   critical_ratio=(crit["critical_shields"] / n["shields_critical"]
                                   if crit["critical_shields"] else None),
                   points=len(rows),
                   critical_shields_hydroforce=(critical_shields(hfe_rows)["critical_shields"]
                                                if hfe_rows else None))
    tables.write_csv(out / "bedload.csv", COLUMNS, rows)
    write_json(out / "metrics.json", summary)
    plot(rows, crit, n["shields_critical"], out / "bedload.png",
         f"{name}: D* {n['d_star']:.3g}, {base.bed_grain_estimate} grains")
    return {"out": out, "rows": rows, "summary": summary}


def command(args) -> int:
    """`scour validate bedload [--grains coarse|paper] [--shields a,b,...]`."""
    shields = DEFAULT_SHIELDS
    if args.shields:
        try:
            shields = tuple(float(v) for v in args.shields.split(","))
        except ValueError:
            raise case_mod.CaseError(f"--shields {args.shields!r}: comma-separated numbers, "
                                     f"e.g. 0.05,0.1,0.3") from None
        if any(not math.isfinite(v) for v in shields):
            raise case_mod.CaseError(f"--shields {args.shields!r}: finite numbers only")
    res = validate(args.grains, args.out, shields, list(args.set or []), args.baseline)
    s = res["summary"]
    crit = s["critical_shields"]
    print(f"[validate] bedload {s['case']}: critical Shields "
          f"{'-' if crit is None else f'{crit:.4g}'} ({s['criterion']}"
          f"{'; ' + s['note'] if s.get('note') else ''}) against Soulsby & Whitehouse "
          f"{s['critical_shields_soulsby_whitehouse']:.4g} at D* {s['d_star']:.3g}; "
          f"{res['out']}/bedload.csv, bedload.png, metrics.json")
    return 0
