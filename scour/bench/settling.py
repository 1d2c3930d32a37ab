# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour bench settling`: our solver and OpenFOAM's own DPMFoam on the same ten Cate case.

For each case (E4 and E1 by default) and each setting (mesh, time step, coupling
interval) it runs, one after another, never two at once:
    scourFoam  the validated model (cases/tencate2002, `scour validate settling`'s run)
    DPMFoam    /usr/bin/DPMFoam from the same Debian OpenFOAM v1912, written by
               scour.render_dpmfoam from the same case object: same box, mesh, fluid,
               start point, time step and end time; its best stable setting (the fluid
               fraction forced to 1, alphaMax = 1e-6; its default runs away)
and scores both with postproc.settling's trajectory() and metrics(), so the errors are
computed identically. DPMFoam's trajectory: w every step from the cloud's linear
momentum / mass in its log, z integrated from w and re-anchored on the lagrangian
`positions` written every write interval (the baseline's method).

Writes under OUT/:
    bench_settling.csv   solver,case,cells,dt_s,coupling_interval,wall_s,
                         plateau_rel_error,gap_rms_error_d  (one row per run)
    bench_settling.md    the same table with the setting, CPU time, plateau, arrival,
                         and the scourFoam/DPMFoam wall-clock ratios at equal mesh and dt
    bench_settling.json  every row with all its fields
    bench_settling.png   wall time (log) against plateau error, one marker per run
    <case>/settling_<case>.png, <case>/<run>/  trajectories and run directories
wall_s is the whole run as a user sees it: writing the case, blockMesh and the solver.
scourFoam is two processes (YADE + one fluid rank), DPMFoam one; CPU time is recorded too.
"""
from __future__ import annotations

import math
import os
import re
import resource
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from postproc import plots, settling
from scour import case as case_mod
from scour.core import tables
from scour.core.atomic import write_json, write_text
from scour.core.errors import CaseError, RunError
from scour.foam import render_dpmfoam
from scour.launch.environment import foam_env
from scour.validate import settling as validate_settling

DPMFOAM = "/usr/bin/DPMFoam"
CSV_COLUMNS = ["solver", "case", "cells", "dt_s", "coupling_interval", "wall_s",
               "plateau_rel_error", "gap_rms_error_d"]
DEFAULT_CASES = ("E4", "E1")
# E2 has no digitised trajectory: its gap RMS is "-", its plateau is scored
ALL_CASES = ("E1", "E2", "E3", "E4")

# The paper's variant (Nguyen-Thi et al.): 300 mm box, 30 x 30 x 5 mm cells, dt 1e-4 s;
# the sphere on the box axis, its bottom 120 mm above the floor as in the experiment.
PAPER_BOX = ["domain.min_m=[0.0,0.0,0.0]", "domain.max_m=[0.3,0.3,0.3]",
             "domain.cells=[10,10,60]", "scene.centre_m=[0.15,0.15,0.1275]"]

# Our fluid fraction by the containing cell instead of the Gaussian kernel. The case
# ties the rest of the validated model to the kernel (kernel velocity sampling ->
# undisturbed correction -> history force), so 'centroid' also samples the velocity
# cellPoint, without the undisturbed correction and without the history force; a
# 15 mm sphere fills a 10 mm cell, which the cell/grain guard refuses, hence
# allow_unstable (the bench reports what happens).
CENTROID = ["coupling.void_fraction=centroid", "coupling.velocity_sampling=cellPoint",
            "coupling.undisturbed_correction=none", "coupling.history_force=none",
            "run.allow_unstable=true"]


@dataclass
class Setting:
    solver: str                 # "scourFoam" or "DPMFoam"
    label: str                  # short name of the setting (run directory name)
    cells: list
    dt_s: float
    dem_steps: int = 50         # scourFoam: DEM steps per exchange (the coupling interval)
    domain: list = field(default_factory=list)   # extra domain/scene overrides
    note: str = ""
    void_fraction: str = "kernel"   # scourFoam: "kernel" (validated) or "centroid"

    @property
    def coupling_interval(self) -> int:
        # DPMFoam moves the cloud and exchanges momentum once per fluid step (it
        # sub-cycles only the collision inside it).
        return self.dem_steps if self.solver == "scourFoam" else 1

    @property
    def fluid_fraction(self) -> str:
        # DPMFoam's alpha_c is pinned at 1 (render_dpmfoam.ALPHA_MAX_UNITY)
        return self.void_fraction if self.solver == "scourFoam" else "alpha_c=1"

    def overrides(self) -> list:
        over = list(self.domain) + [f"domain.cells={list(self.cells)}",
                                    f"coupling.dt_fluid_s={self.dt_s!r}"]
        if self.solver == "scourFoam":
            over.append(f"coupling.dem_steps_per_exchange={self.dem_steps}")
            if self.void_fraction == "centroid":
                over += CENTROID
        return over


def _mesh(cells) -> str:
    return "x".join(str(c) for c in cells)


def default_settings(case: str) -> list:
    """The default bench for one case: ours at the validated setting and at a coarser
    coupling interval, DPMFoam (alpha_c = 1) on the same mesh and time steps, and
    DPMFoam at the baseline's own time step (1e-4 s) on the same mesh.

    The finer-mesh variant (20x20x32, 5 mm cells) is left out of the default: our
    history correction costs about 0.3 s per exchange there (measured on E4's first
    0.1 s), 15 min or more for E4 alone; `--fine-mesh` runs it (finer_mesh_settings)."""
    base, dt = [10, 10, 16], 5e-4
    lab, clab = f"{_mesh(base)}_dt{dt:g}", f"{_mesh(base)}_dt0.001"
    return [
        Setting("scourFoam", lab, base, dt, 50, note="validated setting"),
        # one exchange (and one CFD step) per 1 ms, the same DEM step (1e-5 s)
        Setting("scourFoam", clab, base, 1e-3, 100, note="coarser coupling interval"),
        Setting("DPMFoam", lab, base, dt, note="alpha_c = 1"),
        Setting("DPMFoam", clab, base, 1e-3, note="alpha_c = 1"),
        Setting("DPMFoam", f"{_mesh(base)}_dt0.0001", base, 1e-4,
                note="alpha_c = 1, the baseline's dt"),
    ]


def finer_mesh_settings(case: str) -> list:
    cells, dt = [20, 20, 32], 5e-4
    lab = f"{_mesh(cells)}_dt{dt:g}"
    return [Setting("scourFoam", lab, cells, dt, 50, note="5 mm cells"),
            Setting("DPMFoam", lab, cells, dt, note="5 mm cells, alpha_c = 1")]


def paper_settings(case: str) -> list:
    cells, dt = [10, 10, 60], 1e-4
    lab = f"paper_{_mesh(cells)}_dt{dt:g}"
    return [Setting("scourFoam", lab, cells, dt, 50, PAPER_BOX, "paper's 300 mm box"),
            Setting("DPMFoam", lab, cells, dt, domain=PAPER_BOX,
                    note="paper's 300 mm box, alpha_c = 1")]


# ---- DPMFoam's outputs ---------------------------------------------------------

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_VEC = re.compile(rf"\(\s*({_NUM})\s+({_NUM})\s+({_NUM})\s*\)")


def parse_dpmfoam_log(text: str) -> dict:
    """Per time step: t and the cloud's mean velocity (linear momentum / mass).

    Steps where the cloud is empty (before injection, or after the sphere was lost)
    give no row."""
    t, vel, mass = [], [], []
    cur_t, cur_m = None, None
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("Time = "):
            cur_t, cur_m = float(s.split("=", 1)[1]), None
        elif s.startswith("Current mass in system"):
            cur_m = float(s.split("=", 1)[1])
        elif s.startswith("Linear momentum") and cur_t is not None and cur_m:
            m = _VEC.search(s)
            if m:
                t.append(cur_t)
                vel.append([float(m.group(k)) / cur_m for k in (1, 2, 3)])
                mass.append(cur_m)
    v = np.array(vel, float).reshape(-1, 3)
    return {"t_s": np.array(t, float), "u_m_s": v, "mass_kg": np.array(mass, float)}


def read_position(path: Path) -> list | None:
    """The first particle's Cartesian centre from a lagrangian `positions` file
    (v1912 writes `(x y z) celli` lines there, barycentric ones in `coordinates`)."""
    text = Path(path).read_text()
    i = text.find("}")                       # end of the FoamFile header
    m = _VEC.search(text, i + 1 if i >= 0 else 0)
    return [float(m.group(k)) for k in (1, 2, 3)] if m else None


def dpmfoam_trajectory(case_dir: Path, start_m) -> dict:
    """t, z_centre, w of the sphere: w per step from the log, z integrated from w
    (trapezoid rule from the start point at t = 0) and corrected, linearly in time,
    onto the lagrangian positions written at each write time."""
    case_dir = Path(case_dir)
    log = parse_dpmfoam_log((case_dir / "log.DPMFoam").read_text(errors="replace"))
    t = np.concatenate([[0.0], log["t_s"]])
    w = np.concatenate([[0.0], log["u_m_s"][:, 2]])   # released from rest (U0 in the case)
    z = float(start_m[2]) + np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1])
                                                             * np.diff(t))])
    tk, ck = [0.0], [0.0]
    for d in case_dir.iterdir():
        pos = d / "lagrangian" / "kinematicCloud" / "positions"
        try:
            td = float(d.name)
        except ValueError:
            continue
        if td > 0 and pos.exists() and td <= t[-1] + 1e-12:
            p = read_position(pos)
            if p is not None:
                tk.append(td)
                ck.append(p[2] - float(np.interp(td, t, z)))
    order = np.argsort(tk)
    tk, ck = np.asarray(tk)[order], np.asarray(ck)[order]
    z = z + np.interp(t, tk, ck)
    return {"t_s": t, "z_m": z, "w_m_s": w, "anchor_max_abs_m": float(np.max(np.abs(ck))),
            "anchors": int(len(tk) - 1)}


_TRIGGER = re.compile(r"description\s+\"([^\"]*)\";.*?totalTime\s+(" + _NUM + r");", re.S)


def dpmfoam_profile(case_dir: Path) -> dict:
    """DPMFoam's own clocks (uniform/profiling of its last write), s: the cloud, the
    pressure and momentum solves, and the whole run; {} if none was written."""
    times = []
    for d in Path(case_dir).iterdir():
        try:
            times.append((float(d.name), d))
        except ValueError:
            continue
    for _, d in sorted(times, reverse=True):
        f = d / "uniform" / "profiling"
        if f.exists():
            tot = {}
            for desc, val in _TRIGGER.findall(f.read_text(errors="replace")):
                tot[desc] = tot.get(desc, 0.0) + float(val)
            def part(prefix):
                return sum(v for k, v in tot.items() if k.startswith(prefix))
            return {"main": part("application::main"), "cloud": part("cloud::solve"),
                    "pressure": part("fvMatrix::solve.p"),
                    "momentum": part("fvMatrix::solve.U")}
    return {}


# ---- the runs ---------------------------------------------------------------

def _cpu_children() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _load_case(name: str, s: Setting, extra=()) -> case_mod.Case:
    return case_mod.load(validate_settling.CASE_DIR,
                         validate_settling.overrides(name) + s.overrides() + list(extra))


def run_ours(name: str, s: Setting, out: Path, extra=()) -> tuple:
    cpu0 = _cpu_children()
    m = validate_settling.run_case(name, out, s.overrides() + list(extra))
    cpu = _cpu_children() - cpu0
    tr = np.genfromtxt(out / "trajectory.csv", delimiter=",", names=True)
    traj = {k: tr[k] for k in tr.dtype.names}
    c = _load_case(name, s, extra)
    m.update(cpu_s=cpu, end_time_s=c.run.end_time_s)
    return m, traj


def run_dpmfoam(name: str, s: Setting, out: Path, extra=()) -> tuple:
    c = _load_case(name, s, extra)
    out = Path(out)
    if out.exists():
        shutil.rmtree(out)
    env = foam_env()
    cpu0 = _cpu_children()
    t0 = time.time()
    info = render_dpmfoam.write_case(c, out)
    for tool in ("blockMesh", DPMFOAM):
        with open(out / f"log.{Path(tool).name}", "w") as fh:
            rc = subprocess.run([tool, "-case", str(out)], stdout=fh,
                                stderr=subprocess.STDOUT, env=env).returncode
        if rc != 0:
            raise RunError(f"{tool} failed (exit {rc}); see {out}/log.{Path(tool).name}")
    wall = time.time() - t0
    cpu = _cpu_children() - cpu0
    raw = dpmfoam_trajectory(out, info["start_m"])
    traj = settling.trajectory(raw["t_s"], raw["z_m"], raw["w_m_s"], c.grains.diameter_m,
                               c.domain.min_m[2])
    m = settling.metrics(traj, name)
    m.update(wall_s=wall, cpu_s=cpu, cells=c.domain.n_cells, fluid_ranks=1,
             dt_s=c.coupling.dt_fluid_s, coupling_interval=1, end_time_s=info["end_time_s"],
             alpha_max=info["alpha_max"], drag=info["drag"], start_m=info["start_m"],
             position_anchor_max_m=raw["anchor_max_abs_m"], position_anchors=raw["anchors"],
             sphere_volume_over_cell=info["sphere_volume_over_cell"],
             dpmfoam_profile_s=dpmfoam_profile(out))
    settling.write_csv(traj, out / "trajectory.csv")
    write_json(out / "metrics.json", m)
    return m, traj


def run_setting(name: str, s: Setting, out: Path, extra=()) -> tuple:
    d = Path(out) / name / f"{s.solver}_{s.label}"
    d.mkdir(parents=True, exist_ok=True)
    fn = run_ours if s.solver == "scourFoam" else run_dpmfoam
    load0 = os.getloadavg()[0]
    m, traj = fn(name, s, d, extra)
    # the machine is shared: the load says how much of the wall time was waiting
    m.update(load_avg_start=load0, load_avg_end=os.getloadavg()[0])
    m.update(solver=s.solver, setting=s.label, note=s.note, mesh=_mesh(s.cells),
             coupling_interval=s.coupling_interval, void_fraction=s.fluid_fraction,
             run_dir=str(d))
    return m, traj


def run_row(name: str, s: Setting, out: Path, extra=()) -> tuple:
    """One setting as a bench row, (row, traj): a failed run gives a row with 'failed'
    (its error) and traj None; the bench goes on."""
    print(f"[bench] {name} {s.solver} {s.label} ({s.note}) ...", flush=True)
    try:
        m, traj = run_setting(name, s, out, extra)
    except (RunError, case_mod.CaseError, OSError) as e:
        print(f"[bench] {name} {s.solver} {s.label} FAILED: {e}", flush=True)
        return ({"solver": s.solver, "case": name, "setting": s.label, "mesh": _mesh(s.cells),
                 "cells": math.prod(s.cells), "dt_s": s.dt_s, "note": s.note,
                 "coupling_interval": s.coupling_interval, "void_fraction": s.fluid_fraction,
                 "failed": str(e)}, None)
    m["domain"] = " ".join(s.domain)
    gap = m.get("gap_rms_error_d")
    print(f"[bench] {name} {s.solver} {s.label}: wall {m['wall_s']:.1f} s, plateau "
          f"{m['plateau_velocity_m_s']:.4f} m/s ({100 * m['plateau_rel_error']:+.1f} %), "
          f"gap RMS {'-' if gap is None else f'{gap:.3f} d'}", flush=True)
    return m, traj


def cap_overrides(end_time: float | None) -> list:
    """--end-time: cap the simulated time (one write at the end)."""
    return [f"run.end_time_s={end_time}", f"run.write_interval_s={end_time}"] if end_time else []


# ---- tables and figure -------------------------------------------------------

def _f(v, spec=".4g"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return format(v, spec) if isinstance(v, float) else str(v)


def ratios(rows: list) -> list:
    """scourFoam wall / DPMFoam wall for each case, mesh and dt both ran."""
    out = []
    for r in rows:
        if r["solver"] != "scourFoam" or r.get("failed"):
            continue
        for q in rows:
            if (q["solver"] == "DPMFoam" and not q.get("failed") and q["case"] == r["case"]
                    and q["mesh"] == r["mesh"] and q.get("domain") == r.get("domain")
                    and math.isclose(q["dt_s"], r["dt_s"])):
                out.append({"case": r["case"], "mesh": r["mesh"], "dt_s": r["dt_s"],
                            "wall_ratio": r["wall_s"] / q["wall_s"],
                            "cpu_ratio": r["cpu_s"] / q["cpu_s"] if q.get("cpu_s") else None,
                            "ours_error": r["plateau_rel_error"],
                            "dpm_error": q["plateau_rel_error"]})
    return out


def write_tables(rows: list, out: Path) -> None:
    tables.write_csv(out / "bench_settling.csv", CSV_COLUMNS, rows)
    cols = ["solver", "case", "setting", "cells", "dt_s", "coupling_interval", "wall_s",
            "wall_s_runs", "cpu_s", "plateau_velocity_m_s", "plateau_rel_error", "gap_rms_error_d",
            "arrival_time_s", "end_time_s"]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        cells = []
        for k in cols:
            v = r.get(k)
            if k == "plateau_rel_error" and isinstance(v, float):
                cells.append(f"{100 * v:+.1f} %")
            elif k == "wall_s_runs" and isinstance(v, list):
                cells.append(" / ".join(f"{x:.1f}" for x in v))
            elif k in ("wall_s", "cpu_s") and isinstance(v, float):
                cells.append(f"{v:.1f}")
            else:
                cells.append(_f(v))
        lines.append("| " + " | ".join(cells) + " |")
    rat = ratios(rows)
    if rat:
        lines += ["", "| case | mesh | dt_s | wall scourFoam / DPMFoam | CPU scourFoam / DPMFoam "
                  "| plateau error scourFoam | plateau error DPMFoam |", "|---|---|---|---|---|---|---|"]
        lines += [f"| {q['case']} | {q['mesh']} | {q['dt_s']:g} | {q['wall_ratio']:.2f} | "
                  f"{_f(q['cpu_ratio'], '.2f')} | {100 * q['ours_error']:+.1f} % | "
                  f"{100 * q['dpm_error']:+.1f} % |" for q in rat]
    write_text(out / "bench_settling.md", "\n".join(lines) + "\n")
    write_json(out / "bench_settling.json", {"rows": rows, "ratios": rat}, default=str)


def figure(rows: list, path: Path) -> None:
    """Wall time (x, log) against plateau error (y): one panel per case, one marker
    per solver and setting."""
    plt = plots.pyplot()
    rows = [r for r in rows if not r.get("failed")]
    cases = sorted({r["case"] for r in rows}, key=lambda c: (c != "E4", c))
    fig, axes = plt.subplots(1, len(cases), figsize=(5.2 * len(cases), 4.2), squeeze=False)
    colour = {"scourFoam": "tab:blue", "DPMFoam": "tab:red"}
    markers = "os^Dvp*hX"
    for ax, name in zip(axes[0], cases):
        sel = [r for r in rows if r["case"] == name]
        labels = sorted({r["setting"] for r in sel})
        for r in sel:
            ax.plot(r["wall_s"], 100 * r["plateau_rel_error"], linestyle="none",
                    marker=markers[labels.index(r["setting"]) % len(markers)], ms=8,
                    color=colour.get(r["solver"], "k"), label=f"{r['solver']} {r['setting']}")
        ax.axhline(0, color="k", lw=0.8)
        ax.set_xscale("log")
        ax.set(xlabel="wall-clock time (s), 2-core machine", title=f"ten Cate {name}",
               ylabel="plateau speed error vs measured maximum (%)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("scourFoam vs DPMFoam (alpha_c = 1): same box, mesh, dt", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def case_names(which: str | None) -> tuple:
    """--case: None for E4 and E1, a case, or all; anything else is refused."""
    if which not in (None, *ALL_CASES, "all"):
        raise CaseError(f"bench settling --case {which!r}: one of {', '.join(ALL_CASES)}, all")
    return DEFAULT_CASES if which is None else (ALL_CASES if which == "all" else (which,))


def _paired(settings: list) -> list:
    """The settings whose mesh and dt both solvers run (the ones in the wall ratios)."""
    key = {(s.solver, _mesh(s.cells), s.dt_s) for s in settings}
    return [s for s in settings
            if (("DPMFoam" if s.solver == "scourFoam" else "scourFoam"), _mesh(s.cells),
                s.dt_s) in key]


def _best_of(row: dict, again: dict) -> None:
    """A repeat of a row's run: the row keeps the shortest wall (and CPU) time, and
    every wall time in wall_s_runs. The runs are deterministic: the trajectory and the
    errors are the first run's."""
    row.setdefault("wall_s_runs", [row["wall_s"]]).append(again["wall_s"])
    row["wall_s"] = min(row["wall_s_runs"])
    if again.get("cpu_s") is not None and row.get("cpu_s") is not None:
        row["cpu_s"] = min(row["cpu_s"], again["cpu_s"])


def main(which: str | None, out: Path, paper_box: bool = False, fine_mesh: bool = False,
         end_time: float | None = None, repeat: int = 1) -> list:
    """Run the bench; returns its rows. which: E1-E4/all, or None for E4 and E1.
    paper_box / fine_mesh: the paper's 300 mm box, or 5 mm cells, instead of the default
    settings; end_time caps the simulated time of every run. repeat: the runs that
    enter a wall-time ratio run this many times in rounds (all of them, then all
    again), each row keeping its shortest wall time: this machine's speed drifts by
    10-25 % between identical runs minutes apart, and both solvers get the same."""
    names = case_names(which)
    settings_fn = (paper_settings if paper_box else
                   finer_mesh_settings if fine_mesh else default_settings)
    extra = cap_overrides(end_time)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows, t_all = [], time.time()
    for name in names:
        trajs = {}
        for s in settings_fn(name):
            m, traj = run_row(name, s, out, extra)
            rows.append(m)
            if m.get("failed"):
                continue
            if "t_s" in traj and "gap_over_d" in traj:
                trajs[f"{s.solver} {s.label}"] = traj
            write_tables(rows, out)
        first = {(r["solver"], r["setting"]): r for r in rows
                 if r.get("case") == name and not r.get("failed")}
        for k in range(1, repeat):
            for s in _paired(settings_fn(name)):
                row = first.get((s.solver, s.label))
                if row is None:
                    continue
                print(f"[bench] repeat {k + 1} of {repeat}:", end=" ", flush=True)
                again, _ = run_row(name, s, out / f"repeat{k + 1}", extra)
                if not again.get("failed"):
                    _best_of(row, again)
            write_tables(rows, out)
        if trajs:
            settling.figure(trajs, name, out / name / f"settling_{name}.png",
                            title=f"ten Cate {name}: scourFoam and DPMFoam (alpha_c = 1)")
    write_tables(rows, out)
    if any(not r.get("failed") for r in rows):
        figure(rows, out / "bench_settling.png")
    for q in ratios(rows):
        print(f"[bench] {q['case']} {q['mesh']} dt {q['dt_s']:g}: wall scourFoam/DPMFoam "
              f"{q['wall_ratio']:.2f} (plateau error {100 * q['ours_error']:+.1f} % vs "
              f"{100 * q['dpm_error']:+.1f} %)", flush=True)
    print(f"[bench] total {time.time() - t_all:.0f} s -> {out}/bench_settling.csv", flush=True)
    return rows


def command(args) -> int:
    """`scour bench settling [--case E1|E2|E3|E4|all]`: 1 if a run failed."""
    case_names(args.case)
    out = Path(args.out or f"runs/bench-{args.what}")
    repeat = getattr(args, "repeat", None)
    repeat = 1 if repeat is None else repeat
    if repeat < 1:
        raise CaseError(f"bench settling --repeat {repeat}: at least 1")
    rows = main(args.case, out, paper_box=args.paper_box, fine_mesh=args.fine_mesh,
                end_time=args.end_time, repeat=repeat)
    print(f"[bench] table: {out}/bench_settling.md")
    return 1 if any(r.get("failed") for r in rows) else 0
