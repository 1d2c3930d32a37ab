# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Where a coupled run's wall time goes: DEM, CFD, the exchange and I/O (`scour bench profile`).

Sources (all real clocks, no estimates from models):
- yade/timing.json: YADE's engine timing (O.timingEnabled) over the coupled loop, and
  the loop's wall time (time.perf_counter) = the run's wall time W here;
- log.scourFoam.<rank>: per exchange the fluid's stage clocks (receive, locate,
  map+eps, forces, send, sources; particleCoupling::exchange), the part of receive
  it slept (slept; coupling.idle_sleep_fraction, idleWait.H) and per step
  "Timing: solve S s, write W s" (scourFoam.C).

The two sides run in lockstep: at an exchange YADE sends the grains and waits
until the fluid has located and mapped them and returned the forces; then the
fluid solves its step while YADE runs its N DEM steps, and whichever finishes first
waits for the other at the next exchange. The shares below are exclusive (they add
up to 1 with share_other) and follow YADE's clock, which spans the whole loop:

    share_dem      DEM engines (collider, contacts, integrator, force reset) / W
    share_exchange (YADE's FoamCoupling time - its wait for the fluid's solve) / W:
                   the fluid's locate/map/forces while YADE is blocked, YADE's own
                   packing, unpacking and force re-adding, and the wire
    share_cfd      YADE's wait for the fluid's solve (the part of the CFD not hidden
                   behind the DEM) / W
    share_io       YADE's snapshot and checkpoint PyRunners, plus the fluid's field
                   writes as far as they were not hidden behind the DEM / W
    share_other    the rest (guard, progress, blow-up check, Python loop overhead)

YADE's wait for the fluid is counted on the steps where the fluid did not wait for
YADE's next grains (its next "receive" no longer than YADE's own packing time): there
it is the fluid's post-exchange work minus YADE's mean work between exchanges. The busy_* figures
are per side and overlap: busy_cfd is the fluid's solve time / W whether or not
YADE was computing at the same time. fluid_asleep is the part of fluid_idle the
fluid slept instead of busy-polling in the count broadcast.
"""
from __future__ import annotations

import re
from pathlib import Path

from scour.core import files
from scour.core.errors import CaseError
from scour.core.paths import existing_run

DEM_CLASSES = {"ForceResetter", "InsertionSortCollider", "InteractionLoop", "NewtonIntegrator"}
IO_LABELS = {"snapshot", "checkpoint"}
STAGES = ("receive", "locate", "map+eps", "forces", "send", "sources")
# parts of "forces" (logs before these were written have none: 0)
FORCE_PARTS = ("forces sample", "forces wall", "forces history")

_STAGE = re.compile(r"^Coupling: (\d+) grains, stage wall s: (.*?)(?:, kernel lists rebuilt (\d+))?$")
# the momentum / pressure split is in logs written since it was added
_TIMING = re.compile(r"^Timing: solve (\S+) s(?:, momentum (\S+) s, pressure (\S+) s)?, "
                     r"write (\S+) s")


DEFINITIONS = {
    "wall": "YADE's coupled loop (time.perf_counter around O.run); shares are exclusive "
            "and add up to 1 with share_other",
    "share_dem": "YADE's DEM engines (collider, contacts, integrator, force reset) / wall",
    "share_exchange": "YADE's FoamCoupling time minus its wait for the fluid's solve / wall: "
                      "the fluid's locate/map/forces/send while YADE is blocked, YADE's "
                      "packing and force re-adding, the wire",
    "share_cfd": "YADE's wait for the fluid's solve (the CFD not hidden behind the DEM) / wall",
    "share_io": "YADE's snapshot + checkpoint PyRunners, plus fluid writes not hidden behind "
                "the DEM / wall",
    "overlap": "the fluid solves while YADE runs its DEM steps (lockstep MPMD): busy_cfd is "
               "the fluid's solve time / wall whether hidden or not; fluid_idle is the "
               "fluid waiting for YADE, fluid_asleep the part of it slept "
               "(coupling.idle_sleep_fraction), the rest spent spinning in MPI",
}


class ProfileError(CaseError):
    """The run directory lacks what the profile needs (bad input: exit 2)."""


def parse_fluid_log(path: Path) -> dict:
    """Per-exchange stage clocks and per-step solve/write clocks of one fluid log."""
    ex, steps, parts = [], [], []
    for line in Path(path).read_text(errors="replace").splitlines():
        m = _STAGE.match(line)
        if m:
            rec = {"grains": int(m.group(1))}
            for part in m.group(2).split(", "):
                name, _, val = part.rpartition(" ")
                rec[name] = float(val)
            ex.append(rec)
            continue
        m = _TIMING.match(line)
        if m:
            steps.append((float(m.group(1)), float(m.group(4))))
            if m.group(2):
                parts.append((float(m.group(2)), float(m.group(3))))
    return {"exchanges": ex, "steps": steps, "solve_parts": parts}


def _fluid_log(run_dir: Path) -> Path:
    logs = sorted(run_dir.glob("log.scourFoam.*"), key=lambda p: p.name)
    logs = [p for p in logs if p.suffix.lstrip(".").isdigit()] or logs
    if logs:
        return logs[0]        # the first fluid rank: the ranks wait for each other
    if (run_dir / "log.scourFoam").exists():
        return run_dir / "log.scourFoam"
    raise ProfileError(f"{run_dir}: no log.scourFoam* (not a finished run directory?)")


def _yade_totals(rows) -> dict:
    """DEM, FoamCoupling and I/O seconds and the DEM steps of engine-timing rows
    (by class, so an engine replaced during the run still counts)."""
    return {"dem": sum(e["exec_s"] for e in rows if e["class"] in DEM_CLASSES),
            "foam": sum(e["exec_s"] for e in rows if e["class"] == "FoamCoupling"),
            "io": sum(e["exec_s"] for e in rows if e["label"] in IO_LABELS),
            "steps": sum(e["count"] for e in rows if e["class"] == "InteractionLoop")}


def analyse(run_dir, released_only=False) -> dict:
    """The shares of a finished run; released_only: of the stretch after the spin-up
    (the release), from the clocks YADE kept at the release."""
    run_dir = existing_run(run_dir, "scour bench profile")
    from scour import case as case_mod
    case = case_mod.load(run_dir / "case.json")
    fl = parse_fluid_log(_fluid_log(run_dir))
    ex, steps, parts = fl["exchanges"], fl["steps"], fl["solve_parts"]
    if len(parts) != len(steps):
        parts = []                    # a log from before the split: no split
    # a user's script run (`scour yade`) reads its case as a fluid (scene.kind none) but
    # is coupled: run.json says which the run was
    rec = files.read_json(run_dir / "run.json", "run record") \
        if (run_dir / "run.json").exists() else {}
    if rec.get("fluid_only", case.fluid_only):
        return _fluid_only(case, steps)
    timing_path = run_dir / "yade" / "timing.json"
    if not timing_path.exists():
        raise ProfileError(f"{timing_path} is missing: the run predates the timing "
                           f"instrumentation or did not finish; profile a new run")
    if not ex or not steps:
        raise ProfileError(f"{run_dir}: the fluid log has no stage/step clocks (solver "
                           f"older than the timing lines?)")
    ty = files.read_json(timing_path, "timing file")
    W = ty["loop_wall_s"]
    tot = _yade_totals(ty["engines"])
    if released_only:
        rel = ty.get("at_release")
        if not rel:
            raise ProfileError(f"{timing_path} has no clocks at the release: the run had "
                               f"no spin-up, or predates `scour bench paper`")
        before = _yade_totals(rel["engines"])
        tot = {k: tot[k] - before[k] for k in tot}
        W -= rel["loop_wall_s"]
        # exchange k happened at the release itself; the fluid step after it and
        # the exchanges after it belong to the stretch
        k = int(rel["exchange"])
        ex, steps, parts = ex[k + 1:], steps[k:], parts[k:]
        if not ex or not steps:
            raise ProfileError(f"{run_dir}: no exchange after the release")
    dem, foam, yade_io, dem_steps = tot["dem"], tot["foam"], tot["io"], tot["steps"]
    # YADE's sleep ahead of an exchange (coupling.yade_idle_sleep_fraction) is part of
    # its wait for the fluid, though the guard's clock holds it
    yade_slept = 0.0 if released_only else float(ty.get("yade_slept_s") or 0.0)
    foam += yade_slept

    def total(key):
        return sum(r.get(key, 0.0) for r in ex)
    fluid_exchange = total("locate") + total("map+eps") + total("forces") + total("send")
    fluid_wait = total("receive")           # the fluid idle, waiting for YADE's grains
    fluid_slept = total("slept")            # the part of it asleep, not spinning
    solve = sum(s for s, _ in steps)
    write = sum(w for _, w in steps)
    yade_between = W - foam                   # YADE work outside FoamCoupling
    wait_fluid = min(_wait_for_fluid(ex, steps, yade_between / len(ex)), foam)
    # the fluid's writes are on the critical path only where its wait for YADE
    # (the next exchange's receive) did not cover them
    write_crit = 0.0
    for k, (_, w) in enumerate(steps):
        slack = ex[k + 1]["receive"] if k + 1 < len(ex) else 0.0
        write_crit += max(0.0, w - slack)
    write_crit = min(write_crit, wait_fluid)
    exchange = foam - wait_fluid
    cfd = wait_fluid - write_crit
    io = yade_io + write_crit
    grains = sum(r["grains"] for r in ex) / len(ex)
    n_cells = case.n_cells
    threads = max(1, int(ty.get("threads", 1)))
    out = {
        "run_dir": str(run_dir), "case": case.name, "released_only": released_only,
        "wall_s": W, "exchanges": len(ex), "dem_steps": dem_steps, "fluid_steps": len(steps),
        "grains_mean": grains, "cells": n_cells, "yade_threads": threads,
        "fluid_ranks": case.run.fluid_ranks,
        "dem_steps_per_exchange": case.coupling.dem_steps_per_exchange,
        "share_dem": dem / W, "share_cfd": cfd / W, "share_exchange": exchange / W,
        "share_io": io / W,
        "share_other": max(0.0, 1.0 - (dem + cfd + exchange + io) / W),
        "busy_dem": dem / W, "busy_cfd": (solve + total("sources")) / W,
        "busy_fluid_exchange": fluid_exchange / W, "fluid_idle": fluid_wait / W,
        "fluid_asleep": fluid_slept / W,
        "particle_steps_per_s_per_core": grains * dem_steps / dem / threads if dem > 0 else None,
        "cell_steps_per_s": n_cells * len(steps) / solve if solve > 0 else None,
        "exchange_s_per_exchange": exchange / len(ex),
        "exchange_us_per_grain": exchange / len(ex) / grains * 1e6 if grains else None,
        "fluid_stage_s_per_exchange": {k: total(k) / len(ex) for k in STAGES},
        "fluid_stage_s": {k: total(k) for k in STAGES},
        "seconds": {"dem": dem, "foam_coupling_yade": foam, "wait_for_fluid": wait_fluid,
                    "exchange": exchange, "cfd_critical": cfd, "fluid_solve": solve,
                    "fluid_write": write, "fluid_write_critical": write_crit,
                    "yade_io": yade_io, "fluid_wait_for_yade": fluid_wait,
                    "fluid_slept": fluid_slept, "yade_slept": yade_slept},
        "definitions": DEFINITIONS,
    }
    if parts:
        mom, pres = sum(m for m, _ in parts), sum(q for _, q in parts)
        out["fluid_solve_split_s"] = {"momentum": mom, "pressure": pres,
                                      "other": max(0.0, solve - mom - pres)}
    out["fluid_force_parts_s"] = {k: total(k) for k in FORCE_PARTS}
    run_wall = files.read_json(run_dir / "run.json", "run record").get("wall_s") \
        if (run_dir / "run.json").exists() and not released_only else None
    if run_wall:
        # the job as a user waits for it, less YADE's loop: mpiexec, YADE's import and
        # scene, the fluid's start (beside YADE's), the finish
        out["startup_and_finish_s"] = max(0.0, run_wall - W)
        out["job_wall_s"] = run_wall
    return out


def _wait_for_fluid(ex, steps, d_mean_s) -> float:
    """YADE's total wait for the fluid's solve. After step k the fluid waits
    r_{k+1} for YADE's next grains; that includes YADE's own packing and sending
    (p, about the smallest r seen). A step whose r clearly exceeds p was DEM-bound:
    YADE did not wait. Otherwise YADE waited about s_k - d, the fluid's work after
    the exchange minus YADE's mean work between exchanges."""
    r = [e.get("receive", 0.0) for e in ex[1:]]
    if not r:
        return 0.0
    p = min(r)
    wait = 0.0
    for k, (solve, write) in enumerate(steps):
        if k + 1 >= len(ex) or r[k] > 2 * p + 1e-3:
            continue
        s_k = ex[k].get("sources", 0.0) + solve + write
        wait += max(0.0, s_k - d_mean_s)
    return wait


def _fluid_only(case, steps) -> dict:
    solve = sum(s for s, _ in steps)
    write = sum(w for _, w in steps)
    W = solve + write
    return {"case": case.name, "fluid_only": True, "wall_s": W, "fluid_steps": len(steps),
            "cells": case.n_cells, "share_dem": 0.0, "share_exchange": 0.0,
            "share_cfd": solve / W if W else None, "share_io": write / W if W else None,
            "particle_steps_per_s_per_core": None,
            "cell_steps_per_s": case.n_cells * len(steps) / solve if solve else None}


def table(p: dict) -> str:
    """The profile as a Markdown table (docs/performance.md uses the same layout)."""
    def pct(x):
        return "-" if x is None else f"{100 * x:.1f} %"
    s = p.get("seconds", {})
    rows = [("DEM (YADE engines)", p["share_dem"], s.get("dem")),
            ("CFD (YADE waiting for the fluid's solve)", p["share_cfd"], s.get("cfd_critical")),
            ("exchange (FoamCoupling minus that wait)", p["share_exchange"], s.get("exchange")),
            ("I/O (snapshots, checkpoints, fluid writes not hidden)", p["share_io"],
             (s.get("yade_io", 0) + s.get("fluid_write_critical", 0)) if s else None)]
    if "share_other" in p:
        rows.append(("other (guard, progress, Python loop)", p["share_other"],
                     p["wall_s"] * p["share_other"]))
    lines = ["| part | share of wall | s |", "|---|---|---|"]
    for name, sh, sec in rows:
        lines.append(f"| {name} | {pct(sh)} | {'-' if sec is None else f'{sec:.1f}'} |")
    ps, cs = p.get("particle_steps_per_s_per_core"), p.get("cell_steps_per_s")
    lines.append("")
    lines.append(f"wall {p['wall_s']:.1f} s; DEM {'-' if ps is None else f'{ps:.3g}'} "
                 f"particle-steps/s/core; CFD {'-' if cs is None else f'{cs:.3g}'} cell-steps/s"
                 + (f"; exchange {p['exchange_s_per_exchange']:.3g} s per exchange "
                    f"({p['exchange_us_per_grain']:.2g} us per grain); fluid busy "
                    f"{pct(p['busy_cfd'])} solving, idle {pct(p['fluid_idle'])} waiting for YADE"
                    + (f" ({pct(p['fluid_asleep'])} asleep)" if p.get("fluid_asleep") else "")
                    if "exchange_s_per_exchange" in p else ""))
    sp, fp = p.get("fluid_solve_split_s"), p.get("fluid_force_parts_s") or {}
    if sp:
        lines.append(f"fluid solve {s.get('fluid_solve', 0):.2f} s: momentum "
                     f"{sp['momentum']:.2f}, pressure {sp['pressure']:.2f}, the rest (d(U)/dt, "
                     f"turbulence, checks) {sp['other']:.2f} s")
    if any(fp.values()):
        st = p.get("fluid_stage_s", {})
        lines.append(f"fluid exchange: locate {st.get('locate', 0):.2f}, map+eps "
                     f"{st.get('map+eps', 0):.2f}, sampling {fp['forces sample']:.2f}, wall terms "
                     f"{fp['forces wall']:.2f}, history (undisturbed slip, history force) "
                     f"{fp['forces history']:.2f}, forces in all {st.get('forces', 0):.2f}, "
                     f"sources {st.get('sources', 0):.2f} s")
    if p.get("startup_and_finish_s") is not None:
        lines.append(f"the job {p['job_wall_s']:.1f} s: {p['startup_and_finish_s']:.1f} s outside "
                     f"YADE's loop (mpiexec, YADE's import and scene, the fluid's start, the "
                     f"finish)")
    return "\n".join(lines)


def write(p: dict, run_dir) -> Path:
    from scour.core.atomic import write_json
    path = Path(run_dir) / "profile.json"
    write_json(path, p)
    return path
