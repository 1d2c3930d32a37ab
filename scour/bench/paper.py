# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour bench paper --out DIR`: what the reference paper's own scour case costs here.

Runs cases/scour-paper (390k real 270 um grains; --set overrides it) through its
spin-up and then a measured stretch of --stretch simulated seconds (default 0.01 s),
and writes DIR/cost.json. Only the stretch after the release is measured: the bed
comes from the cache (deposited once), the spin-up holds every grain and is reported
apart (`spinup_wall_s`). The shares follow YADE's clock over the stretch and add up
to 1 (scour/bench/timings.py):

    share_dem            YADE's DEM engines
    share_exchange_yade  YADE's FoamCoupling time minus its waits for the fluid's
                         locate, kernel map and solve: its packing and force
                         re-adding, the wire, and the fluid's per-grain forces/send
                         (share_fluid_forces of it)
    share_fluid_locate   the fluid finding each grain's cell, YADE blocked
    share_fluid_kernel   the fluid's kernel map and fluid fraction, YADE blocked
    share_fluid_solve    the fluid's solve where the DEM did not hide it
    share_io             snapshots, checkpoints, fluid writes not hidden
    share_other          the rest: guard, sleep/wake checks, progress, Python loop

effective_particle_steps_per_s_per_core = grains in the scene x DEM steps / wall /
cores, with every grain counted, asleep or frozen ones too: what the skips buy.
"""
from __future__ import annotations

import os
from pathlib import Path

from scour import case as case_mod

from . import timings

CASE = "scour-paper"
DEFAULT_STRETCH_S = 0.01
# the long-term goal (../shared/docs/dem-throughput.md): LIGGGHTS's raw rate here
LIGGGHTS_PARTICLE_STEPS_PER_S_PER_CORE = 4.1e6


def stretch_case(name: str, overrides=(), stretch_s=DEFAULT_STRETCH_S) -> case_mod.Case:
    """Case `name` with its overrides, ending stretch_s after its spin-up."""
    from scour.core.paths import resolve_case
    if not stretch_s > 0:
        raise case_mod.CaseError(f"--stretch {stretch_s:g} s: the measured stretch must be "
                                 f"> 0 s (at least 0.01 s is representative)")
    c = case_mod.load(resolve_case(name), list(overrides))
    end = c.scene.spinup_time_s + stretch_s
    return case_mod.load(resolve_case(name), list(overrides) + [f"run.end_time_s={end!r}"])


def _peak_fluid_kib(run_dir: Path):
    for log in sorted(run_dir.glob("log.scourFoam*")):
        for line in log.read_text(errors="replace").splitlines():
            if line.startswith("Peak resident memory: "):
                return int(line.split()[3])
    return None


def cost(run_dir: Path, stretch_s: float) -> dict:
    """cost.json of a finished paper run: the released stretch's clocks."""
    from scour.core import files
    p = timings.analyse(run_dir, released_only=True)
    ty = files.read_json(run_dir / "yade" / "timing.json", "timing file")
    case = case_mod.load(run_dir / "case.json")
    W = p["wall_s"]
    s = p["seconds"]
    st = p["fluid_stage_s"]
    cores = min(os.cpu_count() or 1, p["yade_threads"] + case.run.fluid_ranks)
    grains = ty["at_release"].get("grains") or case.n_grains
    simulated = p["exchanges"] * case.coupling.dt_fluid_s
    locate, kernel = st["locate"], st["map+eps"]
    forces = st["forces"] + st["send"]
    exchange_yade = max(0.0, s["exchange"] - locate - kernel)
    fluid_kib = _peak_fluid_kib(run_dir)
    eff = grains * p["dem_steps"] / W / cores
    out = {
        "case": case.name, "run_dir": str(run_dir), "grains": grains,
        "cells": case.n_cells, "simulated_s": simulated, "wall_s": W,
        "wall_h_per_simulated_s": W / simulated / 3600.0,
        "spinup_wall_s": ty["at_release"]["loop_wall_s"],
        "dem_steps": p["dem_steps"], "exchanges": p["exchanges"], "cores": cores,
        "yade_threads": p["yade_threads"], "fluid_ranks": case.run.fluid_ranks,
        "effective_particle_steps_per_s_per_core": eff,
        "against_liggghts_raw": eff / LIGGGHTS_PARTICLE_STEPS_PER_S_PER_CORE,
        "share_dem": p["share_dem"],
        "share_exchange_yade": exchange_yade / W,
        "share_fluid_forces": min(forces, exchange_yade) / W,
        "share_fluid_locate": locate / W,
        "share_fluid_kernel": kernel / W,
        "share_fluid_solve": p["share_cfd"],
        "share_io": p["share_io"],
        "share_other": p["share_other"],
        "peak_rss_gb": {"yade": ty.get("peak_rss_kib", 0) * 1024 / 1e9,
                        "fluid": None if fluid_kib is None else fluid_kib * 1024 / 1e9},
        "dt_fluid_s": case.coupling.dt_fluid_s,
        "dem_steps_per_exchange": case.coupling.dem_steps_per_exchange,
        "skips": {k: getattr(case.scene, k) for k in (
            "frozen_depth_m", "fixed_base_m", "sleep_move_d50", "sleep_wake_force",
            "sleep_exclusion_radius_m", "sleep_exclusion_wake_m", "sleep_exclusion_depth_m",
            "sleep_at_release", "sleep_delay_s", "frozen_exclusion_radius_m")},
        "freezing_at_end": files.read_json(run_dir / "yade" / "final.json",
                                           "final state").get("freezing"),
        "requested_stretch_s": stretch_s,
    }
    return out


def table(c: dict) -> str:
    rows = [("DEM (YADE engines)", "share_dem"),
            ("exchange, YADE side and wire (incl. the fluid's per-grain forces)",
             "share_exchange_yade"),
            ("fluid locate (YADE blocked)", "share_fluid_locate"),
            ("fluid kernel map + fluid fraction (YADE blocked)", "share_fluid_kernel"),
            ("fluid solve, not hidden", "share_fluid_solve"),
            ("I/O", "share_io"), ("other", "share_other")]
    lines = ["| part | share of wall |", "|---|---|"]
    lines += [f"| {name} | {100 * c[k]:.1f} % |" for name, k in rows]
    rss = c["peak_rss_gb"]
    fluid_gb = "-" if rss["fluid"] is None else f"{rss['fluid']:.2f}"
    lines += ["", f"{c['grains']} grains, {c['cells']} cells, {c['simulated_s']:.4g} s "
              f"simulated in {c['wall_s']:.1f} s wall: **{c['wall_h_per_simulated_s']:.3g} h "
              f"per simulated second**; effective {c['effective_particle_steps_per_s_per_core']:.3g}"
              f" particle-steps/s/core ({100 * c['against_liggghts_raw']:.1f} % of LIGGGHTS's "
              f"raw 4.1e6); peak RSS YADE {rss['yade']:.2f} GB, fluid {fluid_gb} GB; "
              f"spin-up {c['spinup_wall_s']:.0f} s wall (not counted)"]
    return "\n".join(lines)


def command(args) -> int:
    from scour.core.atomic import write_json, write_text
    from scour.launch import prepare, run
    over = list(getattr(args, "set", None) or [])
    if getattr(args, "full_set", None) and not getattr(args, "accuracy", False):
        raise case_mod.CaseError(f"--full-set {args.full_set[0]}: sets the full runs of "
                                 f"`bench paper --accuracy`, and this bench has none: add "
                                 f"--accuracy, or use --set")
    if getattr(args, "accuracy", False):
        if not 2 <= args.seeds <= ACCURACY_SEEDS_MAX:
            raise case_mod.CaseError(f"--seeds = {args.seeds}: allowed range [2, {ACCURACY_SEEDS_MAX}] "
                            f"(the spread needs two full runs at least)")
        name = args.case or ACCURACY_CASE
        if name not in ACCURACY_CASES:
            raise case_mod.CaseError(f"bench paper --accuracy --case {name!r}: one of "
                                     f"{', '.join(ACCURACY_CASES)}")
        out = Path(args.out or "runs/bench-paper-accuracy")
        a = accuracy(out, over, args.stretch if args.stretch is not None else 0.03,
                     reuse=args.reuse, seeds=tuple(range(1, args.seeds + 1)), case_name=name,
                     full_overrides=list(getattr(args, "full_set", None) or []))
        write_json(out / "accuracy.json", a)
        write_text(out / "accuracy.md", accuracy_table(a) + "\n")
        print(accuracy_table(a))
        print(f"[bench] accuracy: {out / 'accuracy.json'}")
        return 0
    stretch = args.stretch if args.stretch is not None else DEFAULT_STRETCH_S
    if getattr(args, "fluid_ranks", None):
        over.append(f"run.fluid_ranks={args.fluid_ranks}")
    c = stretch_case(CASE, over, stretch)
    out = Path(args.out or "runs/bench-paper")
    run_dir = out / "run"
    if not (args.reuse and (run_dir / "yade" / "timing.json").exists()):
        run_dir = prepare.check_out(run_dir)
        print(f"[bench] paper: {c.n_grains} grains (estimated), {c.n_cells} cells, spin-up "
              f"{c.scene.spinup_time_s:g} s then {stretch:g} s measured -> {run_dir}",
              flush=True)
        run.launch(c, run_dir)
    res = cost(run_dir, stretch)
    write_json(out / "cost.json", res)
    write_text(out / "cost.md", table(res) + "\n")
    print(table(res))
    print(f"[bench] cost: {out / 'cost.json'}")
    return 0


# ---------------------------------------------------------------- accuracy of the skips
ACCURACY_CASE = "scour-paper-tiny"
# the other case the bench takes (--case): the same rules around a 2.5x larger pile
ACCURACY_CASES = (ACCURACY_CASE, "scour-paper-medium")
ACCURACY_SEEDS = (1, 2, 3, 4)
ACCURACY_SEEDS_MAX = 20
NO_SKIPS = ["scene.frozen_depth_m=0", "scene.sleep_move_d50=0", "scene.sleep_at_release=false",
            "scene.sleep_delay_s=0", "scene.frozen_exclusion_radius_m=0",
            "scene.sleep_exclusion_wake_m=0", "scene.sleep_exclusion_depth_m=0"]
# the bed's metrics (metrics.json, the whole bed within 3 D of the pile), then the same
# change within the sleep exclusion radius (where every grain above the frozen layer
# moves in both runs) and outside it (where the skips put the bed to sleep)
# the width of the strips along the side walls and the bed's ends that the accuracy
# table reports apart (about 7 d50 of the paper's sand: the slump reaches 2 mm)
EDGE_STRIP_M = 2.0e-3
ACCURACY_METRICS = ("max_scour_depth_m", "scour_hole_volume_m3", "max_deposition_near_pile_m",
                    "inside_max_scour_m", "inside_change_rms_m", "outside_max_scour_m",
                    "outside_change_rms_m", "near_eroded_volume_m3", "near_max_erosion_m",
                    "near_max_deposition_m")
# metrics.json's three (the first above) measure from the t = 0 bed's far-field level,
# so they hold the bed's initial shape too: the tiling's looser ring at the pile's foot
# (scour-paper: 0.38 mm "scour" at the release), and its seeds' spread then is mostly
# that shape's. The near_* three measure the same region (3 D) on the bed change since
# the skips start, which the initial shape drops out of.


def _change_inside_outside(run_dir: Path, radius_m: float, t_from_s: float = 0.0) -> dict:
    """Maximum scour and RMS of the bed change (last snapshot - the one at t_from_s) over
    the columns within radius_m of the pile axis and beyond it."""
    import numpy as np
    from postproc.bed import BedRun
    from postproc.bed.geometry import open_fraction
    from postproc.bed.measures import near_pile_mask
    bed = BedRun(run_dir)
    at = [n for n in bed.names if abs(bed.time_of(n) - t_from_s) < 1e-9]
    if not at:
        raise case_mod.CaseError(f"{run_dir}: no grain snapshot at t = {t_from_s:g} s, where "
                                 f"the skips start (run.write_interval_s must divide it)")
    dz = bed.surface(bed.names[-1]) - bed.surface(at[0])
    g, p = bed.grid, bed.pile
    X, Y = np.meshgrid(g.xc, g.yc)
    r = np.hypot(X - p.x_m, Y - p.y_m)
    out = {}
    for name, region in (("inside", r < radius_m), ("outside", r >= radius_m)):
        d = np.where(region & np.isfinite(dz), dz, np.nan)
        out[f"{name}_max_scour_m"] = float(max(0.0, -np.nanmin(d)))
        out[f"{name}_change_rms_m"] = float(np.sqrt(np.nanmean(d ** 2)))
    # where inside the radius a gap sits: the mean change ahead of the pile, beside it
    # and behind it (angle from the flow direction; a diagnostic, not in the verdict)
    a = np.degrees(np.abs(np.arctan2(Y - p.y_m, X - p.x_m)))
    for name, sector in (("front", a > 135), ("side", (a >= 45) & (a <= 135)), ("back", a < 45)):
        d = np.where((r < radius_m) & sector & np.isfinite(dz), dz, np.nan)
        out[f"inside_{name}_mean_change_m"] = float(np.nanmean(d))
    # outside the radius, the strips along the bed's cut faces (side walls and ends) apart
    # from the rest: a tiled bed slumps into the voids its cut leaves there (docs/scour.md,
    # "With the paper case's own 0.1 s spin-up"); a diagnostic, not in the verdict
    lo, hi = bed.case["domain"]["min_m"], bed.case["domain"]["max_m"]
    x0, x1 = (float(v) for v in bed.case["scene"].get("bed_x_range_m", [lo[0], hi[0]]))
    edge = ((np.minimum(Y - float(lo[1]), float(hi[1]) - Y) < EDGE_STRIP_M)
            | (np.minimum(X - x0, x1 - X) < EDGE_STRIP_M))
    for name, strip in (("edge", edge), ("interior", ~edge)):
        d = np.where((r >= radius_m) & strip & np.isfinite(dz), dz, np.nan)
        out[f"outside_{name}_change_rms_m"] = float(np.sqrt(np.nanmean(d ** 2)))
    # metrics.json's hole volume, deepest scour and deposition over its near region, but
    # on the change since t_from_s (per column) instead of below the t = 0 level
    near = near_pile_mask(g, p, bed.radius_over_D) & np.isfinite(dz)
    d = np.where(near, dz, np.nan)
    area = g.hx * g.hy * np.nan_to_num(open_fraction(g, p))
    out["near_eroded_volume_m3"] = float(np.nansum(np.clip(-d, 0.0, None) * area))
    out["near_max_erosion_m"] = float(max(0.0, -np.nanmin(d)))
    out["near_max_deposition_m"] = float(max(0.0, np.nanmax(d)))
    out["near_radius_over_D"] = bed.radius_over_D
    return out


def _same_settings(run_dir: Path, case) -> None:
    """Refuse to reuse a finished run whose case differs from the one the bench would
    run: its numbers would be reported under the wrong settings. Keys the run's
    case.json lacks (declared after it ran) are not compared."""
    from scour.core import files
    ran = files.read_json(run_dir / "case.json", "case")
    want = case.as_dict()
    for sec, values in want.items():
        if sec in ("derived", "name") or not isinstance(values, dict):
            continue
        for key, v in values.items():
            old = ran.get(sec, {}).get(key, v)
            if old != v:
                raise case_mod.CaseError(
                    f"--reuse: {run_dir} ran with {sec}.{key} = {old!r}, this bench asks "
                    f"{v!r}: run without --reuse, or with another --out")


def accuracy(out: Path, overrides=(), stretch_s=0.03, reuse=False,
             seeds=ACCURACY_SEEDS, case_name=ACCURACY_CASE, full_overrides=()) -> dict:
    """case_name (scour-paper-tiny by default) with the skips and without, on bed seeds
    1..n: the bed change and the scour metrics of each pair against the seed-to-seed
    spread of the full runs (their range: max - min over the seeds). full_overrides
    apply to the full runs only (after overrides): the reference is then the full
    model with those settings, and the comparison measures the skips and the settings
    together."""
    from scour.core import files
    from scour.launch import prepare, run
    rows = []
    # The bed change is compared from where the skips start, the release or, with
    # scene.sleep_delay_s, that much later: until then both runs integrate the same bed
    # (the full run's t = 0 surface equals its release's: the spin-up holds the bed)
    skip = stretch_case(case_name, list(overrides), stretch_s)
    t_from = skip.scene.spinup_time_s + skip.scene.sleep_delay_s
    # every run's case, and every reused run's settings, checked before the first
    # launch: a bad --full-set or a stale run is refused now, not after hours of runs
    cases = {}
    for seed in seeds:
        for label, extra in (("skips", []), ("full", NO_SKIPS + list(full_overrides))):
            c = stretch_case(case_name, list(overrides) + extra + [f"scene.seed={seed}"],
                             stretch_s)
            done = reuse and (out / f"seed{seed}-{label}" / "metrics.json").exists()
            if done:
                _same_settings(out / f"seed{seed}-{label}", c)
            cases[(seed, label)] = c, done
    for seed in seeds:
        for label in ("skips", "full"):
            c, done = cases[(seed, label)]
            run_dir = out / f"seed{seed}-{label}"
            if not done:
                run_dir = prepare.check_out(run_dir)
                print(f"[bench] paper accuracy: seed {seed}, {label} -> {run_dir}", flush=True)
                from scour.launch import finish
                finish.finish(c, run_dir, run.launch(c, run_dir))
            m = files.read_json(run_dir / "metrics.json", "metrics")
            row = {"seed": seed, "setting": label, "wall_s": m["wall_s"],
                   "grains": m["grains_initial"]}
            row.update({k: m["bed"][k] for k in ACCURACY_METRICS[:3]})
            # the radius of the skipped runs (the full runs set no sleeping, not another radius)
            row.update(_change_inside_outside(run_dir, skip.scene.sleep_exclusion_radius_m,
                                              t_from))
            rows.append(row)
    get = {(r["seed"], r["setting"]): r for r in rows}
    verdict = {}
    for k in ACCURACY_METRICS:
        full = [get[(s, "full")][k] for s in seeds]
        spread = max(full) - min(full)
        diffs = [abs(get[(s, "skips")][k] - get[(s, "full")][k]) for s in seeds]
        verdict[k] = {"seed_spread": spread, "skips_minus_full": diffs,
                      "within_spread": all(d <= spread for d in diffs)}
    speed = [get[(s, "full")]["wall_s"] / get[(s, "skips")]["wall_s"] for s in seeds]
    return {"case": case_name, "stretch_s": stretch_s, "seeds": list(seeds),
            "change_from_t_s": t_from, "overrides": list(overrides),
            "full_overrides": list(full_overrides),
            "rows": rows, "verdict": verdict,
            "speedup": speed}


def _skips_vs_full(a: dict, title: str, fields) -> list:
    """title, then a line per seed: each (key, scale, format) of fields, skips vs full
    (seeds whose rows lack a key, from a bench before it existed, are left out)."""
    lines = [title]
    for seed in a["seeds"]:
        pair = {r["setting"]: r for r in a["rows"] if r["seed"] == seed}
        if all(k in pair["full"] for k, _, _ in fields):
            lines.append(f"  - seed {seed}: " + ", ".join(
                f"{f * pair['skips'][k]:{fmt}} vs {f * pair['full'][k]:{fmt}}"
                for k, f, fmt in fields))
    return lines


def accuracy_table(a: dict) -> str:
    lines = ["| seed | setting | grains | wall s | max scour mm | hole volume mm3 | "
             "max deposition mm | inside R: max scour / change rms mm | "
             "outside R: max scour / change rms mm |", "|---|---|---|---|---|---|---|---|---|"]
    for r in a["rows"]:
        lines.append(f"| {r['seed']} | {r['setting']} | {r['grains']} | {r['wall_s']:.1f} | "
                     f"{1e3 * r['max_scour_depth_m']:.4f} | {1e9 * r['scour_hole_volume_m3']:.4f} | "
                     f"{1e3 * r['max_deposition_near_pile_m']:.4f} | "
                     f"{1e3 * r['inside_max_scour_m']:.4f} / {1e3 * r['inside_change_rms_m']:.4f} | "
                     f"{1e3 * r['outside_max_scour_m']:.4f} / {1e3 * r['outside_change_rms_m']:.4f} |")
    lines.append("")
    lines.append(f"- bed change (inside / outside R) from t = {a['change_from_t_s']:g} s, where "
                 f"the skips start, to the end")
    for k, v in a["verdict"].items():
        lines.append(f"- {k}: |skips - full| = "
                     f"{', '.join(f'{d:.3g}' for d in v['skips_minus_full'])} against the seed "
                     f"spread {v['seed_spread']:.3g}: "
                     f"{'within' if v['within_spread'] else 'NOT within'}")
    lines.append(f"- wall time full / skips: {', '.join(f'{s:.2f}x' for s in a['speedup'])}")
    lines += _skips_vs_full(
        a, f"- within {a['rows'][0].get('near_radius_over_D', 0):g} D, on the change since "
           f"t = {a['change_from_t_s']:g} s: eroded volume mm3 / deepest erosion / highest "
           f"deposition um, skips vs full:",
        [("near_eroded_volume_m3", 1e9, ".3f"), ("near_max_erosion_m", 1e6, ".0f"),
         ("near_max_deposition_m", 1e6, ".0f")])
    lines += _skips_vs_full(
        a, f"- outside R, change RMS within {1e3 * EDGE_STRIP_M:g} mm of a side wall or a bed "
           f"end / farther (um), skips vs full (a diagnostic):",
        [(f"outside_{s}_change_rms_m", 1e6, ".1f") for s in ("edge", "interior")])
    lines += _skips_vs_full(
        a, "- inside R, mean bed change ahead / beside / behind the pile (um), skips vs full:",
        [(f"inside_{s}_mean_change_m", 1e6, "+.0f") for s in ("front", "side", "back")])
    return "\n".join(lines)
