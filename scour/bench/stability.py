# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour bench stability`: which time steps, stiffnesses and grain/cell sizes stay bounded.

Each sweep point is a short coupled run of a small settling cloud (the default base:
cases/settling_cloud shrunk by BASE_SET to 216 grains of 0.5 mm in a 6 x 6 x 8 mm box,
landing on the floor after about 15 ms), run with run.allow_unstable = true so that
the pre-launch guards (scour/case/guards.py) only warn. The axes are varied one at a time
around that base, plus a few corners (`points()`):

- dem_safety: dt_dem / dt_crit via coupling.dem_steps_per_exchange at fixed dt_fluid;
- stiffness: the same ratio via grains.contact_time_s at fixed steps;
- coupling_interval: dem_steps_per_exchange at fixed dt_dem (dt_fluid grows with it);
- dt_fluid: dt_fluid / tau_p at fixed dt_dem, in a viscous fluid (VISCOUS_MU_PA_S) where
  tau_p is reached long before the Courant limit (in water tau_p = 28 ms: Courant 20);
- grain_cell: d / dx via domain.cells.

Each run is classified (classify()): bounded, blew-up-detected (a RunError naming the
blow-up: YADE's BLOW-UP, scourFoam's field check or its floating-point trap),
unbounded (finished, no guard fired, but above the physical bounds: a guard gap),
failed-other, silent-NaN (finished, but a non-finite value in yade/final.json,
trajectory.csv, the per-grain CSVs, the last U/p or the Courant log) or hung (wall
timeout, or the launcher's stall timeout). Silent NaNs and hangs are bugs.

Bounded (documented in docs/performance.md, "Stability map"): the largest grain
speed (every per-grain CSV write plus final.json) and the largest fluid speed (the
solver log's max Courant of every step times dx / dt_fluid, and the last U) stay
below v_phys = 2 max(u_T, sqrt(2 g H)), and the grains' kinetic energy never exceeds
the submerged potential energy the cloud can release (energy conservation: in still
fluid nothing else feeds it).
"""
from __future__ import annotations

import json
import math
import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from scour import case as case_mod
from scour.case import guards
from scour.core.errors import RunError
from scour.core.paths import ROOT

DEFAULT_CASE = "settling_cloud"
# The default base: small enough for seconds per run (d/dx = 0.5, 288 cells).
BASE_SET = ["grains.diameter_m=5e-4", "domain.max_m=[0.006,0.006,0.008]",
            "domain.cells=[6,6,8]", "scene.layer_counts=[6,6,6]", "scene.lift_m=0.001",
            "coupling.dt_fluid_s=5e-4", "coupling.dem_steps_per_exchange=50",
            "run.write_interval_s=0.01"]
# Every point: the guards only warn, the launcher's stall timeout catches silent hangs.
RUN_SET = ["run.allow_unstable=true", "run.stall_timeout_s=30", "run.progress_interval_s=30"]
VISCOUS_MU_PA_S = 0.02      # tau_p 1.4 ms for 0.45 mm sand: the dt_fluid axis reaches it
END_TIME_S = {True: 0.05, False: 0.08}     # quick / full: the cloud lands at ~15 ms
WALL_TIMEOUT_S = 300.0      # a point still running after this counts as hung
STATUSES = ("bounded", "blew-up-detected", "unbounded", "failed-other", "silent-NaN", "hung",
            "refused")


def _value(case, key):
    sec, name = key.split(".")
    return getattr(getattr(case, sec), name)


def _cells_for(case, d_over_dx: float) -> list:
    d = case.grains.diameter_m
    return [max(1, int(round((case.domain.max_m[k] - case.domain.min_m[k]) * d_over_dx / d)))
            for k in range(3)]


def points(b: Base, quick: bool) -> list:
    """The sweep: dicts {id, axis, set}, one-at-a-time around the base plus corners."""
    base = b.case
    c = base.coupling
    crit, dt_f, N = base.dem_critical_step_s, c.dt_fluid_s, c.dem_steps_per_exchange
    dt_dem = dt_f / N
    r0 = dt_dem / crit
    pts = [dict(id="base", axis="base", set=[])]

    def add(pid, axis, *ov):
        pts.append(dict(id=pid, axis=axis, set=list(ov)))

    for r in ((3.0, 6.0) if quick else (1.5, 3.0, 6.0)):
        add(f"dem_safety_{r:g}", "dem_safety",
            f"coupling.dem_steps_per_exchange={max(1, round(dt_f / (r * crit)))}")
    for r in ((6.0,) if quick else (0.2, 2.0, 6.0)):
        add(f"stiffness_{r:g}", "stiffness",
            f"grains.contact_time_s={base.grains.contact_time_s * r0 / r:.4g}")
    for k in ((4,) if quick else (0.2, 4, 10)):
        n = max(1, round(N * k))
        add(f"interval_{n}", "coupling_interval", f"coupling.dem_steps_per_exchange={n}",
            f"coupling.dt_fluid_s={n * dt_dem:.6g}")
    visc = b.load([f"fluid.mu_Pa_s={VISCOUS_MU_PA_S}"])
    tau = visc.particle_relaxation_time_s
    for k in ((3.0,) if quick else (0.1, 0.25, 0.5, 1.5, 3.0)):
        n = max(1, round(k * tau / dt_dem))
        add(f"dt_fluid_{k:g}tau", "dt_fluid", f"fluid.mu_Pa_s={VISCOUS_MU_PA_S}",
            f"coupling.dem_steps_per_exchange={n}", f"coupling.dt_fluid_s={n * dt_dem:.6g}")
    for r in ((0.25, 2.0) if quick else (0.25, 1.0, 2.0)):
        add(f"d_dx_{r:g}", "grain_cell", f"domain.cells={json.dumps(_cells_for(base, r))}")
    if not quick:   # the remedy the guard names for d > dx
        add("d_dx_2_kernel", "grain_cell", f"domain.cells={json.dumps(_cells_for(base, 2.0))}",
            "coupling.void_fraction=kernel", "coupling.velocity_sampling=kernel")
    # corners: every axis small; every axis large (the DEM ratio via stiffness, so the
    # large dt_fluid keeps few DEM steps); large dt_fluid/tau_p with a safe DEM step
    add("corner_safe", "corner", f"coupling.dt_fluid_s={dt_f / 2:.6g}",
        f"grains.contact_time_s={base.grains.contact_time_s * r0 / 0.25:.4g}",
        f"domain.cells={json.dumps(_cells_for(base, 0.25))}")
    add("corner_extreme", "corner", f"coupling.dem_steps_per_exchange={4 * N}",
        f"coupling.dt_fluid_s={4 * N * dt_dem:.6g}",
        f"grains.contact_time_s={base.grains.contact_time_s * r0 / 6:.4g}",
        f"domain.cells={json.dumps(_cells_for(base, 2.0))}")
    if not quick:
        n = max(1, round(3.0 * tau / dt_dem))
        add("corner_viscous_fine", "corner", f"fluid.mu_Pa_s={VISCOUS_MU_PA_S}",
            f"coupling.dem_steps_per_exchange={n}", f"coupling.dt_fluid_s={n * dt_dem:.6g}",
            f"domain.cells={json.dumps(_cells_for(base, 2.0))}")
    return pts


@dataclass(frozen=True)
class Base:
    """The base case, the file it came from and its overrides (every point adds its own)."""
    case: case_mod.Case
    path: Path
    over: list

    def load(self, extra=()) -> case_mod.Case:
        return case_mod.load(self.path, self.over + RUN_SET + list(extra))


def load_base(case_name: str | None, quick: bool) -> Base:
    from scour.core.paths import resolve_case
    path = resolve_case(case_name or DEFAULT_CASE)
    over = (BASE_SET if case_name in (None, DEFAULT_CASE) else [])
    over = over + [f"run.end_time_s={END_TIME_S[quick]}"]
    return Base(case_mod.load(path, over + RUN_SET), path, over)


# ---- one point -------------------------------------------------------------------
def _descendants(pid: int) -> list:
    """PIDs whose parent is pid (our child's mpiexec: it runs in a session of its own)."""
    out = []
    for p in Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            stat = (p / "stat").read_text()
        except OSError:
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
            out.append(int(p.name))
    return out


def _stop(proc) -> None:
    """Kill our child's job: its mpiexec's process group, then the child itself."""
    for kid in _descendants(proc.pid):
        try:
            os.killpg(kid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def run_point(base: Base, pt: dict, out: Path, timeout_s: float = WALL_TIMEOUT_S) -> dict:
    """Launch one point in a child process (so a hang can be timed out); returns
    {rc, message, wall_s, timed_out}."""
    run_dir = out / pt["id"]
    spec = out / "specs" / f"{pt['id']}.json"
    spec.parent.mkdir(parents=True, exist_ok=True)
    spec.write_text(json.dumps({"case": str(base.path), "run_dir": str(run_dir),
                                "set": base.over + RUN_SET + pt["set"]}))
    t0 = time.time()
    proc = subprocess.Popen([sys.executable, "-m", "scour.bench_stability", "--child",
                             str(spec)], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        text, _ = proc.communicate(timeout=timeout_s)
        timed_out = False
    except subprocess.TimeoutExpired:
        _stop(proc)
        text, timed_out = "", True
    (out / "specs" / f"{pt['id']}.log").write_text(text or "")
    m = re.search(r"^(RUNERROR|CASEERROR): (.*)", text or "", re.M | re.S)
    res = dict(rc=proc.returncode, timed_out=timed_out, wall_s=time.time() - t0,
               kind=m.group(1) if m else "", message=m.group(2).strip() if m else "")
    (out / "specs" / f"{pt['id']}.result.json").write_text(json.dumps(res))
    return res


def _child(spec_path: str) -> int:
    from scour.launch import run
    spec = json.loads(Path(spec_path).read_text())
    try:
        c = case_mod.load(spec["case"], spec["set"])
    except case_mod.CaseError as e:
        print(f"CASEERROR: {e}", flush=True)
        return 2
    try:
        run.launch(c, Path(spec["run_dir"]), echo=False)
    except RunError as e:
        print(f"RUNERROR: {e}", flush=True)
        return 1
    return 0


# ---- classification ---------------------------------------------------------------
def derived(case) -> dict:
    """Swept values and the ratios the guards judge, plus the guards' verdict."""
    c, g = case.coupling, case.grains
    co, _, dx = case.courant()
    Vc, _ = guards.smallest_cell_volume_m3(case)
    found = guards.findings(case, guards.applicable(case))
    return {"dt_fluid_s": c.dt_fluid_s, "dem_steps_per_exchange": c.dem_steps_per_exchange,
            "dt_dem_s": c.dt_fluid_s / c.dem_steps_per_exchange,
            "contact_time_s": g.contact_time_s, "mu_Pa_s": case.fluid.mu_Pa_s,
            "cells": "x".join(str(n) for n in case.domain.cells),
            "void_fraction": c.void_fraction,
            "dt_dem_over_dt_crit": c.dt_fluid_s / c.dem_steps_per_exchange / case.dem_critical_step_s,
            "dt_fluid_over_tau_p": c.dt_fluid_s / case.particle_relaxation_time_s,
            "courant_estimate": co, "d_over_dx": g.diameter_m / dx,
            "cell_over_grain_volume": Vc / (math.pi / 6 * (g.diameter_m * (1 + g.diameter_spread)) ** 3),
            "guards_refuse": "+".join(f.check for f in found if f.level == "refuse"),
            "guards_warn": "+".join(f.check for f in found if f.level == "warn")}


def physical_bounds(case) -> tuple:
    """(v_phys m/s, E_avail J): the speed and grain kinetic energy a settling cloud in
    still fluid cannot exceed (free fall over the box, with a factor 2; the submerged
    potential energy of the lattice above the floor)."""
    H = case.domain.max_m[2] - case.domain.min_m[2]
    gmag = math.sqrt(sum(x * x for x in case.run.gravity_m_s2))
    v_phys = 2.0 * max(case.terminal_velocity_m_s, math.sqrt(2 * gmag * H))
    s, g = case.scene, case.grains
    nx, ny, nz = s.layer_counts
    pitch = g.diameter_m * (1 + s.layer_gap_over_d)
    V = math.pi / 6 * g.diameter_m ** 3 * (1 + g.diameter_spread ** 2)
    dm = (g.rho_kg_m3 - case.fluid.rho_kg_m3) * V
    E = nx * ny * sum(dm * gmag * (s.lift_m + k * pitch) for k in range(nz))
    return v_phys, max(E, 1e-30)


def _finite_file(path: Path) -> bool:
    return not re.search(r"\b(nan|inf)\b", path.read_text(errors="replace"), re.I)


def measure(case, run_dir: Path) -> dict:
    """Largest grain and fluid speeds, grain kinetic energy, and whether every output
    is finite, from what the run wrote (whatever exists)."""
    import numpy as np

    from postproc import readers
    res = {"max_grain_speed_m_s": None, "max_fluid_speed_m_s": None, "max_courant": None,
           "max_flux_speed_m_s": None, "max_grain_ke_J": None, "nonfinite": []}
    vmax, kmax = [], []
    pdir = run_dir / "fluid" / "postProcessing" / "particles"
    rho_p = case.grains.rho_kg_m3
    for f in sorted(pdir.glob("*.csv")) if pdir.is_dir() else []:
        if not _finite_file(f):
            res["nonfinite"].append(f"particles/{f.name}")
            continue
        a = np.genfromtxt(f, delimiter=",", names=True, ndmin=1)
        if a.size == 0:
            continue
        v2 = a["vx_m_s"] ** 2 + a["vy_m_s"] ** 2 + a["vz_m_s"] ** 2
        vmax.append(float(np.sqrt(v2.max())))
        kmax.append(float((0.5 * rho_p * math.pi / 6 * a["d_m"] ** 3 * v2).sum()))
    for name in ("final.json", "trajectory.csv"):
        f = run_dir / "yade" / name
        if f.exists() and not _finite_file(f):
            res["nonfinite"].append(f"yade/{name}")
    fj = run_dir / "yade" / "final.json"
    if fj.exists() and "yade/final.json" not in res["nonfinite"]:
        gr = json.loads(fj.read_text()).get("grains", [])
        if gr:
            vmax.append(max(math.sqrt(sum(x * x for x in g["vel"])) for g in gr))
    fluid = run_dir / "fluid"
    times = readers.time_dirs(fluid) if fluid.is_dir() else []
    umax = []
    for t in times:     # every write time: the cell velocities
        bad = [fld for fld in ("U", "p") if (t / fld).exists() and not _finite_file(t / fld)]
        res["nonfinite"] += [f"fluid/{t.name}/{fld}" for fld in bad]
        if "U" not in bad and (t / "U").exists():
            U = readers.read_internal_field(t / "U")
            umax.append(float(np.sqrt((np.atleast_2d(U) ** 2).sum(axis=1)).max()))
    res["max_fluid_speed_m_s"] = max(umax) if umax else None
    # every step: the face-flux speed behind the solver's max Courant number (it
    # includes the one-step flux pulses of d(eps)/dt as grains cross cell faces)
    log = run_dir / "log.scourFoam.1"
    if log.exists():
        co = re.findall(r"^Courant Number mean: (\S+) max: (\S+)", log.read_text(errors="replace"),
                        re.M)
        vals = [float(m) for _, m in co]
        if any(not math.isfinite(v) for v in vals):
            res["nonfinite"].append("log.scourFoam.1 Courant")
        vals = [v for v in vals if math.isfinite(v)]
        if vals:
            res["max_courant"] = max(vals)
            res["max_flux_speed_m_s"] = (max(vals) * min(case.domain.cell_size_m)
                                         / case.coupling.dt_fluid_s)
    res["max_grain_speed_m_s"] = max(vmax) if vmax else None
    res["max_grain_ke_J"] = max(kmax) if kmax else None
    return res


def classify(case, run_dir: Path, result: dict) -> dict:
    """One row of the map: the status, the measured maxima and the message."""
    m = measure(case, run_dir) if run_dir.exists() else {"nonfinite": []}
    v_phys, E = physical_bounds(case)
    row = {k: m.get(k) for k in ("max_grain_speed_m_s", "max_fluid_speed_m_s", "max_courant",
                                 "max_flux_speed_m_s")}
    row["v_phys_m_s"] = v_phys
    # v_phys is an energy bound, loose in a viscous fluid: the speed over u_T shows more
    u_T = case.terminal_velocity_m_s
    row["grain_speed_over_u_T"] = (row["max_grain_speed_m_s"] / u_T
                                   if row["max_grain_speed_m_s"] is not None else None)
    row["grain_ke_over_available"] = (m["max_grain_ke_J"] / E
                                      if m.get("max_grain_ke_J") is not None else None)
    msg = result.get("message", "")
    if result["timed_out"]:
        status, msg = "hung", f"no end after {WALL_TIMEOUT_S:g} s wall (killed)"
    elif result["kind"] == "CASEERROR":
        status = "refused"
    elif result["rc"] == 0:
        over = [k for k in ("max_grain_speed_m_s", "max_fluid_speed_m_s", "max_flux_speed_m_s")
                if row[k] is not None and row[k] > v_phys]
        if (row["grain_ke_over_available"] or 0) > 1.0:
            over.append("grain kinetic energy")
        if m["nonfinite"]:
            status, msg = "silent-NaN", "non-finite: " + ", ".join(m["nonfinite"])
        elif over:
            status, msg = "unbounded", "finished, no guard fired, above the bound: " + ", ".join(over)
        else:
            status = "bounded"
    elif "stalled" in msg:
        status = "hung"
    elif re.search(r"stopped on a blow-up|floating-point trap", msg):
        status = "blew-up-detected"
    else:
        status = "failed-other"
    row.update(status=status, message=" ".join(msg.split())[:400], wall_s=result["wall_s"])
    return row


# ---- the sweep --------------------------------------------------------------------
COLS = ["id", "axis", "dt_fluid_s", "dem_steps_per_exchange", "dt_dem_s", "contact_time_s",
        "mu_Pa_s", "cells", "void_fraction", "dt_dem_over_dt_crit", "dt_fluid_over_tau_p",
        "courant_estimate", "max_courant", "d_over_dx", "cell_over_grain_volume",
        "guards_refuse", "guards_warn", "status", "max_grain_speed_m_s",
        "max_fluid_speed_m_s", "max_flux_speed_m_s", "v_phys_m_s", "grain_speed_over_u_T",
        "grain_ke_over_available",
        "wall_s", "message"]


def sweep(base: Base, pts: list, out: Path, echo=True, reuse=False) -> list:
    """Run (or with reuse, re-classify the finished runs in out) every point; the CSV
    is rewritten after each."""
    from scour.core.tables import write_csv
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for i, pt in enumerate(pts):
        c = base.load(pt["set"])
        row = {"id": pt["id"], "axis": pt["axis"], **derived(c)}
        done = out / "specs" / f"{pt['id']}.result.json"
        res = json.loads(done.read_text()) if reuse and done.exists() else run_point(base, pt, out)
        row.update(classify(c, out / pt["id"], res))
        rows.append(row)
        write_csv(out / "stability_map.csv", COLS, rows)   # after every point: partial maps
        if echo:
            print(f"[stability] {i + 1}/{len(pts)} {pt['id']}: {row['status']} "
                  f"({row['wall_s']:.0f} s; dt_dem/crit {row['dt_dem_over_dt_crit']:.3g}, "
                  f"dt_f/tau_p {row['dt_fluid_over_tau_p']:.3g}, Co est {row['courant_estimate']:.3g}, "
                  f"d/dx {row['d_over_dx']:.3g}; guards refuse: {row['guards_refuse'] or '-'})"
                  + (f" {row['message'][:160]}" if row["message"] else ""), flush=True)
    return rows


def command(args) -> int:
    quick = bool(getattr(args, "quick", False))
    out = Path(args.out or ("runs/bench-stability" + ("-quick" if quick else "")))
    base = load_base(getattr(args, "case", None), quick)
    pts = points(base, quick)
    print(f"[stability] {len(pts)} runs of {base.case.name} ({base.case.n_grains} grains, "
          f"{base.case.run.end_time_s:g} s each) -> {out}", flush=True)
    rows = sweep(base, pts, out, reuse=bool(getattr(args, "reuse", False)))
    from postproc import stability_plot
    stability_plot.plot(rows, out / "stability_map.png")
    print(stability_plot.table(rows))
    print(f"[stability] map: {out}/stability_map.csv, {out}/stability_map.png")
    bugs = [r["id"] for r in rows if r["status"] in ("silent-NaN", "hung")]
    if bugs:
        print(f"[stability] BUG: silent NaN or hang in {bugs}", flush=True)
    return 1 if bugs else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        sys.exit(_child(sys.argv[2]))
    sys.exit("usage: python3 -m scour.bench_stability --child SPEC.json")
