# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour bench profile RUN_OR_CASE` and `scour bench exchange`: measured wall-time shares.

profile: a finished run directory is analysed (scour/bench/timings.py); a case name is run
first (use --end-time to keep it short) into --out (default runs/profile-<case>).

exchange: the exchange cost against the grain count. One short coupled run per count
of a floor layer of 1 mm grains (4 layers, cells 2 d, the demo's coupling: Di Felice,
semi-implicit, kernel sigma 0.5 cell with kernel sampling), 20 exchanges of 10 DEM
steps each; no deposition, so 1e5 grains take about a minute. Per count: the exchange's
seconds per exchange (median of exchanges 2..n: the first builds every grain's
kernel candidate list) and microseconds per grain, the fluid's stage split, the DEM's
seconds per step, and from these the exchange share at 10 / 50 / 100 DEM steps per
exchange on a DEM-bound run, x / (x + X t_step).
"""
from __future__ import annotations

import math
from pathlib import Path

from scour import case as case_mod

from . import timings as profile


def _overrides(args) -> list:
    over = list(getattr(args, "set", None) or [])
    if getattr(args, "end_time", None) is not None:
        over.append(f"run.end_time_s={args.end_time}")
    return over


def run_profile(target: str, overrides=(), out=None) -> dict:
    from scour.core.paths import existing_run, resolve_case
    p = Path(target)
    if p.is_dir() and not (p / "case.toml").exists():      # a run directory, or nothing
        run_dir = existing_run(p, "scour bench profile RUN")
        case_mod.load(run_dir / "case.json")               # a corrupt one is refused here
    else:
        from scour.launch import prepare, run
        c = case_mod.load(resolve_case(target), list(overrides))
        run_dir = prepare.check_out(out or f"runs/profile-{c.name}")
        print(f"[bench] profile: running {c.name} for {c.run.end_time_s:g} s -> {run_dir}",
              flush=True)
        run.launch(c, run_dir)
    res = profile.analyse(run_dir)
    profile.write(res, run_dir)
    return res


def sweep_case(n_grains: int, fluid_ranks: int = 1, extra=()) -> case_mod.Case:
    """A floor layer of about n_grains 1 mm grains under the demo's coupling settings."""
    d, gap, layers = 1.0e-3, 0.05, 4
    n_side = max(2, int(round(math.sqrt(n_grains / layers))))
    if n_side * n_side * layers == 10:       # killMPI()'s terminate count
        n_side += 1
    L = n_side * d * (1 + gap) + d
    cells_xy = max(2, int(round(L / (2 * d))))
    data = {
        "fluid": {"rho_kg_m3": 1000.0, "mu_Pa_s": 1.0e-3},
        "grains": {"diameter_m": d, "rho_kg_m3": 2500.0, "contact_time_s": 1.0e-4,
                   "restitution": 0.5, "friction": 0.5},
        "domain": {"min_m": [0, 0, 0], "max_m": [L, L, 8 * d], "cells": [cells_xy, cells_xy, 4]},
        "scene": {"kind": "floor_layer", "layer_counts": [n_side, n_side, layers],
                  "layer_gap_over_d": gap, "settle_time_s": 0.0, "floor": True},
        "coupling": {"dt_fluid_s": 1.0e-4, "dem_steps_per_exchange": 10, "drag": "DiFelice",
                     "drag_treatment": "semiImplicit", "void_fraction": "kernel",
                     "velocity_sampling": "kernel", "kernel_sigma_over_cell": 0.5,
                     "displacement_flow": False, "check_momentum_balance": False},
        "run": {"end_time_s": 2.0e-3, "write_interval_s": 1.0, "fluid_ranks": fluid_ranks,
                "progress_interval_s": 30.0},
    }
    for ov in extra:
        if "=" not in ov:
            raise case_mod.CaseError(f"override {ov!r} must be section.key=value")
        k, v = ov.split("=", 1)
        case_mod.set_dotted(data, k.strip(), v.strip())
    return case_mod.from_dict(data, name=f"exchange-{n_side * n_side * layers}")


def grain_counts(text: str) -> list:
    """--grains '1000,10000': positive whole grain counts, or a CaseError."""
    out = []
    for x in text.split(","):
        try:
            n = float(x)
        except ValueError:
            n = float("nan")
        if not (math.isfinite(n) and n >= 1 and n == int(n)):
            raise case_mod.CaseError(f"--grains {text!r}: {x.strip()!r} is not a whole number "
                                     f"of grains >= 1")
        out.append(int(n))
    return out


def run_exchange(counts, out: Path, fluid_ranks: int = 1, extra=(), reuse=False) -> list:
    from scour.launch import run
    rows = []
    for n in counts:
        c = sweep_case(n, fluid_ranks, extra)
        run_dir = out / f"{c.name}-K{fluid_ranks}"
        print(f"[bench] exchange: {c.n_grains} grains, {c.n_cells} cells, K = {fluid_ranks} "
              f"-> {run_dir}", flush=True)
        if not (reuse and (run_dir / "yade" / "timing.json").exists()):
            run.launch(c, run_dir, echo=False)
        p = profile.analyse(run_dir)
        profile.write(p, run_dir)
        # Steady cost: the first exchange builds every grain's kernel candidate
        # list (tens of us per grain), later ones only refresh the few that moved
        # out of their skin; so the median of exchanges 2..n, plus YADE's own
        # per-exchange share (its FoamCoupling time beyond the fluid's stages)
        fl = profile.parse_fluid_log(profile._fluid_log(run_dir))["exchanges"]
        per = sorted(sum(r.get(k, 0.0) for k in ("locate", "map+eps", "forces", "send"))
                     for r in fl[1:])
        fluid_total = sum(sum(r.get(k, 0.0) for k in ("locate", "map+eps", "forces", "send"))
                          for r in fl)
        yade_extra = max(0.0, p["seconds"]["exchange"] - fluid_total) / len(fl)
        x = per[len(per) // 2] + yade_extra
        t_step = p["seconds"]["dem"] / p["dem_steps"]
        row = {"grains": c.n_grains, "cells": c.n_cells, "fluid_ranks": fluid_ranks,
               "exchange_s": x, "exchange_us_per_grain": x / c.n_grains * 1e6,
               "exchange_s_mean": p["exchange_s_per_exchange"],
               "first_exchange_s": sum(fl[0].get(k, 0.0) for k in ("locate", "map+eps",
                                                                  "forces", "send")),
               "fluid_stages_s": p["fluid_stage_s_per_exchange"], "dem_s_per_step": t_step,
               "particle_steps_per_s_per_core": p["particle_steps_per_s_per_core"],
               "share_exchange_measured": p["share_exchange"],
               "dem_steps_per_exchange": p["dem_steps_per_exchange"]}
        for X in (10, 50, 100):
            row[f"share_at_{X}"] = x / (x + X * t_step)
        rows.append(row)
        print(f"[bench]   exchange {x:.4g} s ({row['exchange_us_per_grain']:.3g} us/grain), "
              f"DEM {t_step:.4g} s/step; share at 10/50/100 steps: "
              f"{100 * row['share_at_10']:.1f} / {100 * row['share_at_50']:.1f} / "
              f"{100 * row['share_at_100']:.1f} %", flush=True)
    return rows


def exchange_table(rows) -> str:
    lines = ["| grains | K | exchange s (median) | us/grain | first exchange s | "
             "locate / map+eps / forces / send s (mean) | DEM s/step | "
             "share at 10 / 50 / 100 steps per exchange |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        f = r["fluid_stages_s"]
        lines.append(f"| {r['grains']} | {r['fluid_ranks']} | {r['exchange_s']:.3g} | "
                     f"{r['exchange_us_per_grain']:.3g} | {r['first_exchange_s']:.3g} | "
                     f"{f['locate']:.2g} / {f['map+eps']:.2g} / "
                     f"{f['forces']:.2g} / {f['send']:.2g} | {r['dem_s_per_step']:.3g} | "
                     f"{100 * r['share_at_10']:.1f} / {100 * r['share_at_50']:.1f} / "
                     f"{100 * r['share_at_100']:.1f} % |")
    return "\n".join(lines)


def command(args) -> int:
    from scour.core.atomic import write_json, write_text
    if args.what == "profile":
        if not args.target:
            raise case_mod.CaseError("scour bench profile needs RUN_OR_CASE")
        res = run_profile(args.target, _overrides(args), args.out)
        print(profile.table(res))
        for k, v in profile.DEFINITIONS.items():
            print(f"[bench]   {k}: {v}")
        print(f"[bench] profile: {Path(res.get('run_dir', args.target)) / 'profile.json'}")
        return 0
    out = Path(args.out or "runs/bench-exchange")
    out.mkdir(parents=True, exist_ok=True)
    counts = grain_counts(args.grains or "1000,10000,100000")
    K = getattr(args, "fluid_ranks", None) or 1
    rows = run_exchange(counts, out, fluid_ranks=K, extra=_overrides(args),
                        reuse=getattr(args, "reuse", False))
    # one table per K, so a K = 2 sweep does not overwrite the K = 1 one
    write_json(out / f"exchange_cost_K{K}.json", rows)
    write_text(out / f"exchange_cost_K{K}.md", exchange_table(rows) + "\n")
    print(exchange_table(rows))
    print(f"[bench] table: {out}/exchange_cost_K{K}.md")
    return 0
