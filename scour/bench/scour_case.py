# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour bench scour`: run time against error on the scour demo, against a fine reference.

Every setting is one `scour run` of the same case (cases/scour-demo by default) to the
same simulated time (2.5 s by default), one at a time; one thing changes per setting:

    reference   dt_fluid 2.5e-3 s with 10 DEM steps per exchange (both steps halved)
    base        the case as it is (the demo: dt_fluid 5e-3 s, 10 DEM steps, no freezing)
    seed2       another bed realisation (scene.seed = 2), same setting: the noise floor
    dem20       20 DEM steps per exchange (DEM step halved, fluid step kept)
    fluid2.5e-3 dt_fluid 2.5e-3 s with 5 DEM steps (fluid step halved, DEM step kept)
    coarse      the pile mesh about 2.5x coarser (3,888 instead of 9,728 cells)
    frozen2d    grains more than 2 d50 below the local surface frozen (scene.frozen_depth_m,
                yade_scripts/freezing.py; 2 d50 is the smallest depth the case allows)
    frozen_sleep  frozen2d plus sleeping resting grains (scene.sleep_move_d50 = 0.01), none
                within 30 mm (1.5 D) of the pile axis
    frozen_sleep_wake  frozen_sleep, and a sleeper wakes when its fluid force has changed
                by 0.02 submerged weights (scene.sleep_wake_force)
freezing_pairs() sets each bed's frozen run against its unfrozen one (speed-up, change
of the maximum scour and of the hole volume), spread() the unfrozen beds' spread.

The fluid step cannot go up: the demo's 5e-3 s is at the Courant guard's limit (5.4e-3 s),
nor the DEM step: 5e-4 s is 0.65 of the critical step (scour/case/guards.py refuses above).

Errors, against the reference run's last bed (postproc/bed/ surfaces on the case's bed
grid, 2 d50 columns):
    max_scour_rel_error   (S - S_ref) / S_ref, S the maximum scour depth below the
                          initial far-field level
    bed_rms_d50           RMS over all bed columns of the bed change (z - z(t=0)) minus
                          the reference's, in d50
    near_rms_d50          the same within 3 D of the pile axis
Cost: wall_s, the coupled run's wall time (metrics.json; the bed deposition of a new
seed is not in it), and cpu_s, the children's CPU time of the whole command.

Writes under OUT/: bench_scour.csv, bench_scour.md (with the Pareto fronts of wall time
against |max scour error| and against bed RMS, over the settings a user can choose: not
the reference, not the other beds, which are drawn as the noise floor), bench_scour.json, bench_scour.png and
runs/<setting>/ (ordinary run directories). A setting whose run finished (metrics.json
present) is not run again: the bench resumes; --only re-runs named settings.
"""
from __future__ import annotations

import json
import math
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from postproc import plots
from scour import case as case_mod
from scour.core import tables
from scour.core.atomic import write_json, write_text
from scour.core.paths import ROOT

from . import pareto as bench_pareto

DEFAULT_CASE = "scour-demo"
DEFAULT_END_S = 2.5
COARSE_MESH = ["pile.n_perimeter=24", "pile.n_radial=4", "pile.nz=12", "pile.n_upstream=6",
               "pile.n_downstream=10", "pile.n_side=3"]
SETTINGS = [      # (label, overrides, what it is); the reference first
    ("reference", ["coupling.dt_fluid_s=2.5e-3", "coupling.dem_steps_per_exchange=10"],
     "fluid and DEM steps halved"),
    ("base", [], "the case as it is"),
    ("seed2", ["scene.seed=2"], "another bed realisation: the noise floor"),
    ("dem20", ["coupling.dem_steps_per_exchange=20"], "DEM step halved"),
    ("fluid2.5e-3", ["coupling.dt_fluid_s=2.5e-3", "coupling.dem_steps_per_exchange=5"],
     "fluid step halved, DEM step kept"),
    ("coarse", COARSE_MESH, "pile mesh ~2.5x coarser"),
    ("frozen2d", ["scene.frozen_depth_m=3.6e-3"], "freezing below 2 d50"),
    ("frozen_sleep", ["scene.frozen_depth_m=3.6e-3", "scene.sleep_move_d50=0.01",
                      "scene.sleep_exclusion_radius_m=0.03"],
     "freezing below 2 d50 and sleeping resting grains (not within 1.5 D of the pile)"),
    ("frozen_sleep_wake", ["scene.frozen_depth_m=3.6e-3", "scene.sleep_move_d50=0.01",
                           "scene.sleep_exclusion_radius_m=0.03", "scene.sleep_wake_force=0.02"],
     "frozen_sleep, and sleepers woken by a change of their fluid force (the recommendation)"),
]
CSV_COLUMNS = ["setting", "cells", "dt_fluid_s", "dt_dem_s", "frozen_depth_m", "seed",
               "wall_s", "cpu_s", "max_scour_m", "max_scour_rel_error", "hole_volume_rel_error",
               "bed_rms_d50", "near_rms_d50"]


ERRORS = {"max_scour": bench_pareto.error_of("max_scour_rel_error", absolute=True),
          "bed_rms": bench_pareto.error_of("bed_rms_d50")}


def run_setting(case: str, label: str, overrides: list, out: Path, end_s: float) -> dict:
    """One `scour run` into OUT/runs/<label>; returns wall/CPU and the run's numbers.
    A finished run (metrics.json present) is read, not re-run."""
    rdir = out / "runs" / label
    done = rdir / "metrics.json"
    timing = rdir / "bench_timing.json"
    if not done.exists():
        rdir.parent.mkdir(parents=True, exist_ok=True)
        cmd = [sys.executable, "-m", "scour", "run", case, "--out", str(rdir),
               "--end-time", repr(end_s)] + [a for o in overrides for a in ("--set", o)]
        print(f"[bench] {label}: {' '.join(cmd[2:])}", flush=True)
        c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.time()
        with open(out / "runs" / f"{label}.log", "w") as fh:
            rc = subprocess.call(cmd, cwd=ROOT, stdout=fh, stderr=subprocess.STDOUT,
                                 env=dict(os.environ))
        c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)
        if rc != 0 or not done.exists():
            tail = (out / "runs" / f"{label}.log").read_text().splitlines()[-6:]
            return {"setting": label, "failed": f"exit {rc}: " + " / ".join(tail)}
        rdir.mkdir(parents=True, exist_ok=True)
        write_json(timing, {"command_wall_s": time.time() - t0, "cpu_s": cpu,
                            "load_avg_end": os.getloadavg()[0]})
    m = json.loads(done.read_text())
    c = json.loads((rdir / "case.json").read_text())
    t = json.loads(timing.read_text()) if timing.exists() else {}
    n = c["coupling"]["dem_steps_per_exchange"]
    return {"setting": label, "run_dir": str(rdir),
            "cells": case_mod.load(rdir / "case.json").n_cells,
            "dt_fluid_s": c["coupling"]["dt_fluid_s"],
            "dt_dem_s": c["coupling"]["dt_fluid_s"] / n,
            "frozen_depth_m": c["scene"]["frozen_depth_m"], "seed": c["scene"]["seed"],
            "wall_s": m["wall_s"], "cpu_s": t.get("cpu_s"),
            "command_wall_s": t.get("command_wall_s"), "load_avg_end": t.get("load_avg_end"),
            "max_scour_m": m["max_scour_depth_m"],
            "max_scour_below_far_field_m": m.get("max_scour_below_far_field_m"),
            "hole_volume_m3": m["bed"].get("scour_hole_volume_m3"),
            "simulated_s": m["simulated_s"], "grains_lost": m["grains_lost"]}


def bed_change(run_dir):
    """(bed change z - z(t=0) on the case's bed grid, d50, near-pile mask)."""
    from postproc import bed
    br = bed.BedRun(run_dir)
    if br.z0 is None:
        raise ValueError(f"{run_dir}: no t = 0 snapshot, the bed change is undefined")
    return br.dz(br.surface(br.names[-1])), br.d50, bed.near_pile_mask(br.grid, br.pile)


def _rms(a) -> float:
    a = np.asarray(a, float)
    a = a[np.isfinite(a)]
    return float(np.sqrt(np.mean(a ** 2))) if a.size else float("nan")


def add_errors(rows: list) -> None:
    """Errors of every finished row against the first (the reference)."""
    ref = rows[0]
    if ref.get("failed"):
        return
    dz_ref, d50, near = bed_change(ref["run_dir"])
    for r in rows:
        if r.get("failed"):
            continue
        dz, _, _ = bed_change(r["run_dir"])
        if dz.shape != dz_ref.shape:
            raise ValueError(f"{r['setting']}: bed grid {dz.shape} differs from the "
                             f"reference's {dz_ref.shape}")
        diff = (dz - dz_ref) / d50
        r["max_scour_rel_error"] = r["max_scour_m"] / ref["max_scour_m"] - 1
        if r.get("hole_volume_m3") and ref.get("hole_volume_m3"):
            r["hole_volume_rel_error"] = r["hole_volume_m3"] / ref["hole_volume_m3"] - 1
        r["bed_rms_d50"] = _rms(diff)
        r["near_rms_d50"] = _rms(diff[near])


FROZEN = "frozen2d"       # the frozen setting; "<bed>_frozen2d" is the same on another bed
SKIPS = (FROZEN, "frozen_sleep", "frozen_sleep_wake")   # settings paired with their bed's run without skipping


def _change(a: dict, b: dict, key: str):
    """b[key] / a[key] - 1, or None where either is missing."""
    return b[key] / a[key] - 1 if a.get(key) and b.get(key) else None


def freezing_pairs(rows: list) -> list:
    """Per bed and skip setting (SKIPS: "frozen2d" or "frozen_sleep" against "base", or
    "<bed>_<skip>" against "<bed>"): the speed-up and the change of the maximum scour
    (below the initial level and below the far field's) and of the hole volume."""
    by = {r["setting"]: r for r in rows if not r.get("failed")}
    out = []
    for on in by:
        skip = next((k for k in SKIPS if on == k or on.endswith("_" + k)), None)
        if skip is None:
            continue
        off = "base" if on == skip else on[:-len("_" + skip)]
        if off not in by:
            continue
        a, b = by[off], by[on]
        out.append({"seed": a.get("seed"), "skip": skip, "wall_off_s": a["wall_s"],
                    "wall_on_s": b["wall_s"], "speed_up": a["wall_s"] / b["wall_s"],
                    "max_scour_off_m": a["max_scour_m"], "max_scour_on_m": b["max_scour_m"],
                    "max_scour_change": _change(a, b, "max_scour_m"),
                    "hole_volume_change": _change(a, b, "hole_volume_m3"),
                    "below_far_field_change": _change(a, b, "max_scour_below_far_field_m")})
    return out


def _unfrozen_bed(label: str) -> bool:
    return label == "base" or (label.startswith("seed") and not any(k in label for k in SKIPS))


def spread(rows: list, key: str = "max_scour_m") -> dict | None:
    """Mean and sample standard deviation of key over the unfrozen beds (base, seed*)."""
    v = [r[key] for r in rows if not r.get("failed") and _unfrozen_bed(r["setting"])
         and r.get(key) is not None]
    if len(v) < 2:
        return None
    return {"n": len(v), "mean": float(np.mean(v)), "std": float(np.std(v, ddof=1))}


def _is_option(r) -> bool:
    """A setting a user can choose: not the reference, not another bed (the noise)."""
    return not r.get("failed") and r["setting"] != "reference" and not r["setting"].startswith("seed")


def mark_fronts(rows: list) -> None:
    ok = [r for r in rows if _is_option(r)]
    for key, fn in ERRORS.items():
        on = {id(ok[i]) for i in bench_pareto.pareto_front(ok, fn)}
        for r in rows:
            r[f"front_{key}"] = id(r) in on


def _cell(k, v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if k in ("max_scour_rel_error", "hole_volume_rel_error"):
        return f"{100 * v:+.1f} %"
    if k == "max_scour_m":
        return f"{1e3 * v:.2f} mm"
    if k in ("bed_rms_d50", "near_rms_d50"):
        return f"{v:.3f}"
    if k in ("wall_s", "cpu_s"):
        return f"{v:.0f}"
    if k.startswith("front_"):
        return "yes" if v else ""
    return tables.fmt(v)


def _pair_cell(k, v):
    if v is None:
        return "-"
    if k.endswith("_m"):
        return f"{1e3 * v:.2f} mm"
    if k.endswith("_change"):
        return f"{100 * v:+.1f} %"
    if k == "speed_up":
        return f"{v:.2f}x"
    return _cell(k, v)


def write_tables(rows: list, out: Path, end_s: float, case: str) -> None:
    mark_fronts(rows)
    tables.write_csv(out / "bench_scour.csv", CSV_COLUMNS, rows)
    cols = CSV_COLUMNS + ["front_max_scour", "front_bed_rms"]
    lines = [f"Case {case}, {end_s:g} s simulated per run; errors against the reference "
             f"run's last bed.", ""]
    lines += tables.markdown(cols, [{k: _cell(k, r.get(k)) for k in cols} for r in rows],
                             cell=str)
    for r in rows:
        if r.get("failed"):
            lines.append(f"- {r['setting']} failed: {r['failed']}")
    pairs = freezing_pairs(rows)
    if pairs:
        pc = ["seed", "skip", "wall_off_s", "wall_on_s", "speed_up", "max_scour_off_m",
              "max_scour_on_m", "max_scour_change", "below_far_field_change", "hole_volume_change"]
        lines += ["", "Freezing (and sleeping), bed by bed:", ""]
        lines += tables.markdown(pc, [{k: _pair_cell(k, p.get(k)) for k in pc} for p in pairs],
                                 cell=str)
    for key in ("max_scour_m", "max_scour_below_far_field_m", "hole_volume_m3"):
        sp = spread(rows, key)
        if sp:
            unit, f = ("mm3", 1e9) if key.endswith("m3") else ("mm", 1e3)
            lines.append(f"- {key} over {sp['n']} unfrozen beds: mean {f * sp['mean']:.2f} {unit}, "
                         f"std {f * sp['std']:.2f} {unit} ({100 * sp['std'] / sp['mean']:.0f} %)")
    write_text(out / "bench_scour.md", "\n".join(lines) + "\n")
    write_json(out / "bench_scour.json", {"case": case, "end_time_s": end_s, "rows": rows,
                                          "freezing_pairs": pairs,
                                          "spread_max_scour": spread(rows)}, default=str)


def figure(rows: list, path: Path, title: str) -> None:
    plt = plots.pyplot()
    ok = [r for r in rows if not r.get("failed") and r.get("bed_rms_d50") is not None]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    panels = [("max_scour", "|max scour depth - reference| / reference (%)", 100.0),
              ("bed_rms", "bed change RMS vs reference (d50)", 1.0)]
    seed = next((r for r in ok if r["setting"] == "seed2"), None)
    for ax, (key, ylabel, scale) in zip(axes, panels):
        fn = ERRORS[key]
        sel = [r for r in ok if _is_option(r)]
        ax.plot([r["wall_s"] for r in sel], [scale * fn(r) for r in sel], "o", color="tab:blue")
        for r in sel:
            ax.annotate(r["setting"], (r["wall_s"], scale * fn(r)), fontsize=8,
                        xytext=(4, 3), textcoords="offset points")
        ref = rows[0]
        if not ref.get("failed"):
            ax.axvline(ref["wall_s"], color="k", lw=0.8, ls=":", label="reference run's time")
        if seed is not None:
            ax.axhline(scale * fn(seed), color="tab:red", lw=0.8, ls="--",
                       label="another bed realisation (noise floor)")
        idx = bench_pareto.pareto_front(sel, fn)
        if idx:
            ax.step([sel[i]["wall_s"] for i in idx], [scale * fn(sel[i]) for i in idx],
                    where="post", color="k", lw=1, ls="--", label="Pareto front")
        ax.set(xlabel="coupled run wall time (s), 2 cores", ylabel=ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def check_settings(case: str, end_s: float) -> None:
    """Every setting's case through the case loader's refusals (scour/case/) before
    anything is launched: a bad case name, end time or override is refused at once,
    naming the setting, instead of failing run after run."""
    from scour.core.paths import resolve_case
    path = resolve_case(case)
    for label, overrides, _ in SETTINGS:
        try:
            case_mod.load(path, list(overrides) + [f"run.end_time_s={end_s!r}"])
        except case_mod.CaseError as e:
            raise case_mod.CaseError(f"bench scour, setting {label!r}: {e}") from None


def main(case: str = DEFAULT_CASE, out: Path | str = "runs/bench-scour",
         end_s: float = DEFAULT_END_S, only=None) -> list:
    """Run (or resume) every setting, then the errors, tables and figure; returns rows.
    only: labels to run again from scratch (their run directories are removed)."""
    import shutil
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    labels = [s[0] for s in SETTINGS]
    for lab in only or []:
        if lab not in labels:
            raise ValueError(f"bench scour --only {lab!r}: one of {', '.join(labels)}")
        shutil.rmtree(out / "runs" / lab, ignore_errors=True)
    check_settings(case, end_s)
    rows, t_all = [], time.time()
    for label, overrides, note in SETTINGS:
        r = run_setting(case, label, overrides, out, end_s)
        r["note"] = note
        rows.append(r)
        if not r.get("failed"):
            print(f"[bench] {label}: wall {r['wall_s']:.0f} s, max scour "
                  f"{1e3 * r['max_scour_m']:.2f} mm", flush=True)
        else:
            print(f"[bench] {label} failed: {r['failed']}", flush=True)
        write_tables(rows, out, end_s, case)
    add_errors(rows)
    write_tables(rows, out, end_s, case)
    figure(rows, out / "bench_scour.png",
           title=f"{case}, {end_s:g} s: run time against error, one setting changed at a "
                 f"time, against a run with both time steps halved")
    print(f"[bench] total {time.time() - t_all:.0f} s -> {out}/bench_scour.md", flush=True)
    return rows


def command(args) -> int:
    """`scour bench scour [RUN_OR_CASE]`: 1 if a run failed."""
    rows = main(args.target or DEFAULT_CASE, Path(args.out or "runs/bench-scour"),
                end_s=args.end_time or DEFAULT_END_S,
                only=args.only.split(",") if args.only else None)
    return 1 if any(r.get("failed") for r in rows) else 0
