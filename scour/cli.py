"""Command line: `scour check|run CASE ...` (also `python3 -m scour`)."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from scour import case as case_mod
from scour.core.errors import RunError
from scour.core.paths import resolve_case


def _load(args):
    over = list(args.set or [])
    if getattr(args, "fluid_ranks", None):
        over.append(f"run.fluid_ranks={args.fluid_ranks}")
    if getattr(args, "end_time", None):
        over.append(f"run.end_time_s={args.end_time}")
    return case_mod.load(resolve_case(args.case), over)


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.3g}"


def _stability_warnings(c, prefix: str) -> None:
    from scour.case import guards
    for w in guards.warnings(c):
        print(f"{prefix}{w}", flush=True)


def cmd_check(args) -> int:
    c = _load(args)
    _stability_warnings(c, f"case {c.name}: ")
    if c.fluid_only:
        co, u, dx = c.courant()
        extra = (f", pile Re_D {c.pile_Re:.3g}" if c.domain.kind == "pile_channel" else "")
        print(f"case {c.name}: ok (fluid only, {c.n_cells} cells, turbulence "
              f"{c.fluid.turbulence}, dt {c.coupling.dt_fluid_s:g} s, Courant {co:.2g} "
              f"(u {u:.3g} m/s, cell {dx:.3g} m){extra})")
        return 0
    if c.scene.kind == "sand_bed":
        from scour.case import sediment
        print(f"case {c.name}: sediment: {sediment.describe(c)}")
    print(f"case {c.name}: ok ({c.n_grains} grains, {c.n_cells} cells, "
          f"dt_fluid {c.coupling.dt_fluid_s:g} s, dt_dem {c.coupling.dt_dem_s:.4g} s, "
          f"DEM critical {c.dem_critical_step_s:.4g} s, tau_p {c.particle_relaxation_time_s:.4g} s; "
          f"grain settling u_T {c.terminal_velocity_m_s:.4g} m/s, Re {c.settling_Re:.4g}, "
          f"St {c.stokes_number:.3g})")
    from scour.case import lag_stability
    r = lag_stability.analyse(c)
    print(f"case {c.name}: drag exchange: fluid fraction {r.eps:.3g} ({r.where}), slip gain "
          f"{r.factor:.3g} per exchange, dt_fluid limit {r.dt_limit_s:.4g} s")
    return 0


def cmd_run(args) -> int:
    from scour.launch import resume, run
    if args.resume:
        out = Path(args.resume)
        rec = resume.resume(out)
        c = case_mod.load(out / "case.json")
        return _finish_run(c, out, rec)
    if not args.case:
        raise case_mod.CaseError("scour run needs a case (or --resume RUN_DIR)")
    c = _load(args)
    _stability_warnings(c, "[scour] ")
    out = Path(args.out) if args.out else (Path("runs") / f"{c.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    if c.fluid_only:
        print(f"[scour] {c.name}: fluid only (no YADE), {c.n_cells} cells, "
              f"{c.run.fluid_ranks} rank(s), turbulence {c.fluid.turbulence} -> {out}",
              flush=True)
    else:
        if c.scene.kind == "sand_bed":
            from scour.case import sediment
            n = sediment.numbers(c)
            print(f"[scour] {c.name}: {sediment.describe(c)}", flush=True)
            if not n["clear_water"]:
                print(f"[scour] WARNING: far-field Shields {n['shields']:.4f} is above the "
                      f"critical {n['shields_critical']:.4f}: live-bed conditions, the whole "
                      f"bed moves", flush=True)
        print(f"[scour] {c.name}: {c.n_grains} grains, {c.n_cells} cells, "
              f"{c.run.fluid_ranks} fluid rank(s), grain Re {c.settling_Re:.3g}, "
              f"St {c.stokes_number:.3g} -> {out}", flush=True)
    rec = run.launch(c, out)
    return _finish_run(c, out, rec)


def _finish_run(c, out, rec) -> int:
    if c.scene.kind == "sand_bed":
        from postproc import scour_run
        m = scour_run.finish(out, rec)
        below = m["max_scour_below_far_field_m"]
        print(f"[scour] done in {rec['wall_s']:.1f} s: {out}  max scour "
              f"{m['max_scour_depth_m']:.4g} m ({m['max_scour_depth_m'] / m['d50_m']:.2f} d50) "
              f"at {m['max_scour_location_m']} ({_fmt(below)} m below the far field's "
              f"current level), far-field change "
              f"{_fmt(m['far_field_bed_change_m'])} m; grains {m['grains_initial']} = "
              f"{m['grains_in_bed']} in bed + {m['grains_removed']} removed + "
              f"{m['grains_lost']} lost; bed files: {out}/bed/, metrics: {out}/metrics.json")
        eq = m["equilibrium"]
        refs = ", ".join(f"{k} {v:.2f}" for k, v in eq["references_S_over_D"].items())
        print(f"[scour] S/D simulated {eq['simulated_S_over_D']:.3f} after "
              f"{m['simulated_s']:.3g} s; equilibrium references (hours of scour): {refs}")
        return 0
    from postproc import export
    summ = export.export(out)
    if summ.get("fluid_only"):
        print(f"[scour] done in {rec['wall_s']:.1f} s: {out}  (fluid only, "
              f"{len(summ['write_times'])} write times; ParaView: {out}/fluid/fluid.foam)")
        return 0
    print(f"[scour] done in {rec['wall_s']:.1f} s: {out}  ({summ['grains']} grains, "
          f"{summ['exchanges']} exchanges, momentum imbalance <= "
          f"{summ['max_momentum_imbalance']:.1e}; ParaView: {out}/vtk/, {out}/fluid/fluid.foam)")
    return 0


def cmd_validate(args) -> int:
    out = Path(args.out or f"runs/validate-{args.what}")
    if args.what == "settling":
        from scour.validate import settling as validate_settling
        validate_settling.main(args.case, out, args.set or [])
        print(f"[validate] summary: {out}/summary.md")
        return 0
    from scour.validate import rigid_pile as validate_pile
    extra = list(args.set or [])
    if args.fluid_ranks:
        extra.append(f"run.fluid_ranks={args.fluid_ranks}")
    levels = args.levels.split(",") if args.levels else validate_pile.DEFAULT_LEVELS
    validate_pile.main(levels, out, extra)
    print(f"[validate] grid convergence: {out}/convergence.md")
    return 0


def cmd_export_bed(args) -> int:
    from postproc import bed
    res = bed.export_bed(Path(args.run_dir), formats=args.format, times=args.times)
    m = res["metrics"]
    print(f"[export-bed] {res['out_dir']}: {len(res['files'])} files for t = "
          f"{', '.join(str(t) for t in res['times'])}; max scour "
          f"{m['max_scour_depth_m']:.4g} m at {m['max_scour_location_m']}, far-field change "
          f"{m['far_field_bed_change_m']:.3g} m")
    return 0


def cmd_bench(args) -> int:
    if args.what in ("profile", "exchange"):
        from scour.bench import profile as bench_profile
        return bench_profile.command(args)
    if args.what == "stability":
        from scour.bench import stability as bench_stability
        return bench_stability.command(args)
    if args.what == "scour":
        from scour.bench import scour_case as bench_scour
        rows = bench_scour.main(args.target or bench_scour.DEFAULT_CASE,
                                Path(args.out or "runs/bench-scour"),
                                end_s=args.end_time or bench_scour.DEFAULT_END_S,
                                only=args.only.split(",") if args.only else None)
        return 1 if any(r.get("failed") for r in rows) else 0
    if args.pareto:
        if args.case not in (None, "E4", "E1"):
            raise case_mod.CaseError(f"bench settling --pareto --case {args.case!r}: E4 or E1")
        from scour.bench import pareto as bench_pareto
        out = Path(args.out or "runs/bench-settling-pareto")
        rows = bench_pareto.main(args.case or "E4", out, end_time=args.end_time)
        print(f"[bench] table: {out}/bench_pareto.md, plot: {out}/bench_pareto.png")
        return 1 if any(r.get("failed") for r in rows) else 0
    if args.case not in (None, "E1", "E3", "E4", "all"):
        raise case_mod.CaseError(f"bench settling --case {args.case!r}: one of E1, E3, E4, all")
    from scour.bench import settling as bench_settling
    out = Path(args.out or f"runs/bench-{args.what}")
    rows = bench_settling.main(args.case, out, paper_box=args.paper_box,
                               fine_mesh=args.fine_mesh, end_time=args.end_time)
    print(f"[bench] table: {out}/bench_settling.md")
    return 1 if any(r.get("failed") for r in rows) else 0


def cmd_sweep(args) -> int:
    from scour.study import sweep
    return sweep.command(args)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="scour", description=__doc__)
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name, fn, help_ in (("check", cmd_check, "validate a case, launch nothing"),
                            ("run", cmd_run, "run a coupled case")):
        p = sub.add_parser(name, help=help_)
        p.add_argument("case", nargs="?" if name == "run" else None,
                       help="case directory, case.toml, or a name under cases/")
        p.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                       help="override a case value (repeatable)")
        p.add_argument("--fluid-ranks", type=int, help="OpenFOAM ranks K")
        p.add_argument("--end-time", type=float, help="simulated time, s")
        if name == "run":
            p.add_argument("--out", help="run directory (default runs/<case>-<time>)")
            p.add_argument("--resume", metavar="RUN_DIR",
                           help="continue a killed sand-bed run from its last checkpoint")
        p.set_defaults(fn=fn)
    e = sub.add_parser("export-bed", help="bed surface, profiles and scour depth of a run")
    e.add_argument("run_dir", help="a sand-bed run directory")
    e.add_argument("--format", default="csv,vtk,png", help="comma-separated: csv, vtk, png")
    e.add_argument("--times", default="last", choices=["last", "all"],
                   help="snapshots to export (the scour history always covers all)")
    e.set_defaults(fn=cmd_export_bed)
    v = sub.add_parser("validate", help="run a validation against experiment")
    v.add_argument("what", choices=["settling", "rigid-pile"],
                   help="settling: ten Cate et al. (2002) sphere settling; rigid-pile: "
                        "Roulund et al. (2005) pile on a rigid bed, mesh series")
    v.add_argument("--case", default="all", choices=["E1", "E2", "E3", "E4", "all"],
                   help="settling case")
    v.add_argument("--levels", help="rigid-pile mesh levels, comma-separated "
                                    "(xcoarse,coarse,medium,fine; default xcoarse,coarse,medium)")
    v.add_argument("--fluid-ranks", type=int, help="OpenFOAM ranks K (rigid-pile)")
    v.add_argument("--out", help="output folder (default runs/validate-<what>)")
    v.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="override a model setting for every case (repeatable)")
    v.set_defaults(fn=cmd_validate)
    b = sub.add_parser("bench", help="run time against error: ours and DPMFoam on one case")
    b.add_argument("what", choices=["settling", "profile", "exchange", "stability", "scour"],
                   help="settling: ten Cate et al. (2002) sphere settling; profile: wall-time "
                        "shares of a run (RUN_OR_CASE); exchange: exchange cost vs grain count; "
                        "stability: stability map of time steps, stiffness, grain/cell size; "
                        "scour: run time against error on a scour case (RUN_OR_CASE, default "
                        "scour-demo) against a fine reference run")
    b.add_argument("target", nargs="?", metavar="RUN_OR_CASE",
                   help="profile: a finished run directory, or a case to run first")
    b.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="profile/exchange: override a case value (repeatable)")
    b.add_argument("--grains", help="exchange: grain counts, comma-separated "
                                    "(default 1000,10000,100000)")
    b.add_argument("--case", help="settling: E1, E3, E4 or all (default: E4 and E1); "
                                  "stability: the base case (default settling_cloud, shrunk)")
    b.add_argument("--quick", action="store_true",
                   help="stability: the short sweep (a few minutes) instead of the full one")
    b.add_argument("--out", help="output folder (default runs/bench-<what>)")
    b.add_argument("--paper-box", action="store_true",
                   help="the paper's 300 mm box, 10x10x60 cells, dt 1e-4 s, both solvers")
    b.add_argument("--fine-mesh", action="store_true",
                   help="5 mm cells (20x20x32), dt 5e-4 s, both solvers (slow: ours ~0.3 s/step)")
    b.add_argument("--pareto", action="store_true",
                   help="settling: run time against error over mesh, dt, coupling interval and "
                        "fluid fraction, both solvers, one case (--case E4 (default) or E1)")
    b.add_argument("--end-time", type=float, help="cap the simulated time of every run, s "
                                                  "(scour: every run's end, default 2.5)")
    b.add_argument("--only", help="scour: settings to run again, comma-separated")
    b.add_argument("--fluid-ranks", type=int, help="exchange: OpenFOAM ranks K")
    b.add_argument("--reuse", action="store_true",
                   help="exchange/stability: re-analyse finished runs in --out instead of running again")
    b.set_defaults(fn=cmd_bench)
    w = sub.add_parser("sweep", help="a parameter study: one run per row of a study table")
    w.add_argument("study", help="study file (TOML or CSV), or a name under cases/studies/")
    w.add_argument("--out", help="study folder (default runs/studies/<study>)")
    w.add_argument("--yes", action="store_true", help="launch more runs than max_runs")
    w.add_argument("--only-run", type=int, metavar="I",
                   help="run only row I (0-based; e.g. $SLURM_ARRAY_TASK_ID), no aggregation")
    w.add_argument("--collect", action="store_true",
                   help="launch nothing: aggregate the finished runs (results.csv, plots, profiles)")
    w.add_argument("--list", action="store_true", help="print the expanded runs, launch nothing")
    w.add_argument("--concurrency", type=int, help="runs at a time (default: the study's)")
    w.add_argument("--base", help="base case (overrides the study's)")
    w.set_defaults(fn=cmd_sweep)
    args = ap.parse_args(argv)
    try:
        return args.fn(args)
    except case_mod.CaseError as e:
        print(f"scour: bad input: {e}", file=sys.stderr)
        return 2
    except RunError as e:
        print(f"scour: {e}", file=sys.stderr)
        return 1
