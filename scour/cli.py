# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Command line: `scour check|run CASE ...` (also `python3 -m scour`)."""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from scour import case as case_mod
from scour.case import describe
from scour.core import disk_full
from scour.core.errors import RunError
from scour.core.paths import resolve_case


def _load(args):
    over = list(args.set or [])
    if getattr(args, "fluid_ranks", None) is not None:
        over.append(f"run.fluid_ranks={args.fluid_ranks}")
    if getattr(args, "end_time", None) is not None:
        over.append(f"run.end_time_s={args.end_time}")
    return case_mod.load(resolve_case(args.case), over)


def _default_out(name: str) -> Path:
    """runs/<name>-<date>-<time>: a run directory of its own when --out is not given."""
    return Path("runs") / f"{name}-{time.strftime('%Y%m%d-%H%M%S')}"


def _say(lines) -> None:
    for line in lines:
        print(line, flush=True)


def _check_inflow(c) -> None:
    """The pile channel's inflow is built when the fluid case is written (scour.foam, a
    layer above the case's checks): `scour check` and `scour run` build it first, so a
    current with no log layer is refused before anything is launched."""
    if c.domain.kind == "pile_channel":
        from scour.foam.render_foam import channel_inflow
        channel_inflow(c)


def cmd_check(args) -> int:
    c = _load(args)
    _check_inflow(c)
    _say(describe.check_lines(c))
    return 0


def cmd_run(args) -> int:
    from scour.launch import finish, prepare, resume, run
    out = None
    try:
        if args.resume:
            out = Path(args.resume)
            rec = resume.resume(out)
            c = case_mod.load(out / "case.json")
        else:
            if not args.case:
                raise case_mod.CaseError("scour run needs a case (or --resume RUN_DIR)")
            c = _load(args)
            _check_inflow(c)
            out = prepare.check_out(args.out if args.out else _default_out(c.name))
            _say(describe.launch_lines(c, out))
            rec = run.launch(c, out)
        _say(finish.finish(c, out, rec))
    except OSError as e:
        # a write of the CLI's own (run.json, the bed files, metrics.json) on a full disk
        if out is None or not disk_full.is_enospc(e):
            raise
        from scour.launch.failures import resume_advice
        raise RunError(f"disk full (ENOSPC): cannot write {disk_full.path_of(e, out)} "
                       f"({disk_full.mb_free(out)} free now); "
                       f"{resume_advice(Path(out).resolve())}") from None
    return 0


def _fluid_overrides(args) -> list:
    over = list(args.set or [])
    if args.fluid_ranks is not None:
        over.append(f"run.fluid_ranks={args.fluid_ranks}")
    return over


def cmd_fluid_case(args) -> int:
    from scour.launch import user_script
    c = user_script.load_fluid(args.case, _fluid_overrides(args))
    out = user_script.fluid_case(c, Path(args.out))
    print(f"[fluid-case] {out}: {c.n_cells} cells, dt {c.coupling.dt_fluid_s:g} s, K = "
          f"{c.run.fluid_ranks}, drag {c.coupling.drag}, ends on YADE's "
          f"{'killMPI() (10)' if c.coupling.terminate_signal == 'ten' else 'negative count'}; "
          f"run a script against it with `scour yade SCRIPT.py --fluid {out}`", flush=True)
    return 0


def cmd_yade(args) -> int:
    from scour.launch import user_script
    if args.resume:
        if args.script or args.fluid or args.out or args.set or args.fluid_ranks \
                or args.script_args:
            raise case_mod.CaseError("scour yade --resume RUN takes the run folder alone: the "
                                     "script, its arguments and the fluid are the run's own")
        out = Path(args.resume)
        rec, warnings = user_script.resume_script(out)
    else:
        if not args.script or not args.fluid:
            raise case_mod.CaseError("scour yade needs a SCRIPT and --fluid CASE_OR_DIR (or "
                                     "--resume RUN)")
        out = Path(args.out) if args.out else _default_out(Path(args.script).stem)
        rec, warnings = user_script.run_script(Path(args.script), args.script_args, args.fluid,
                                               _fluid_overrides(args), out,
                                               echo=lambda m: print(m, flush=True))
    for w in warnings:
        print(f"[yade] WARNING {w}", flush=True)
    print(f"[yade] done: rc {rec['returncode']}, wall {rec['wall_s']:.1f} s; logs "
          f"{out}/log.yade, {out}/log.scourFoam.*", flush=True)
    return 0


def cmd_env(args) -> int:
    from scour.launch import user_script
    for line in user_script.env_lines(args.fluid or "FLUID_CASE_DIR", args.fluid_ranks or 1,
                                      args.script or "script.py"):
        print(line)
    return 0


def cmd_validate(args) -> int:
    if args.what == "settling":
        from scour.validate import settling
        return settling.command(args)
    if args.what == "bedload":
        from scour.validate import bedload
        return bedload.command(args)
    from scour.validate import rigid_pile
    return rigid_pile.command(args)


def cmd_export_bed(args) -> int:
    from postproc import bed
    from scour.launch.finish import measure_text
    res = bed.export_bed(Path(args.run_dir), formats=args.format, times=args.times)
    m = res["metrics"]
    print(f"[export-bed] {res['out_dir']}: {len(res['files'])} files for t = "
          f"{', '.join(str(t) for t in res['times'])}; max scour "
          f"{m['max_scour_depth_m']:.4g} m at {m['max_scour_location_m']}, far-field change "
          f"{measure_text(m['far_field_bed_change_m'])} m")
    if args.paper_figures:
        from postproc import paper_figures
        for f in paper_figures.write_all(Path(args.run_dir)):
            print(f"[export-bed] {f}")
    return 0


def cmd_bench(args) -> int:
    if args.what in ("profile", "exchange"):
        from scour.bench import profile as bench
    elif args.what == "stability":
        from scour.bench import stability as bench
    elif args.what == "scour":
        from scour.bench import scour_case as bench
    elif args.what == "paper":
        from scour.bench import paper as bench
    elif args.pareto:
        from scour.bench import pareto as bench
    elif args.tolerances:
        from scour.bench import tolerance as bench
    else:
        from scour.bench import settling as bench
    return bench.command(args)


def cmd_sweep(args) -> int:
    from scour.study import sweep
    return sweep.command(args)


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is bad input like any other: one line, exit 2."""

    def error(self, message):
        raise case_mod.CaseError(f"{message} (see {self.prog} --help)")


def main(argv=None) -> int:
    ap = _Parser(prog="scour", description=__doc__)
    ap.add_argument("--debug", action="store_true",
                    help="show the Python traceback of an error instead of one line")
    sub = ap.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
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
    f = sub.add_parser("fluid-case", help="write the OpenFOAM case scourFoam runs against "
                                          "your own YADE script (no scene needed)")
    f.add_argument("case", help="case directory, case.toml, or a name under cases/")
    f.add_argument("--out", required=True, help="the OpenFOAM case folder to write")
    f.add_argument("--fluid-ranks", type=int, help="OpenFOAM ranks K (decomposed for K >= 2)")
    f.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="override a case value (repeatable)")
    f.set_defaults(fn=cmd_fluid_case)
    y = sub.add_parser("yade", help="run your own YADE script (FoamCoupling) against scourFoam")
    y.add_argument("script", nargs="?",
                   help="the YADE script (from yadeimport import *; initMPI(); ...); "
                        "its own arguments go after --")
    y.add_argument("--fluid",
                   help="a case (name, folder or TOML) or a folder written by scour fluid-case")
    y.add_argument("--resume", metavar="RUN",
                   help="continue a killed script run from its newest checkpoint (a script "
                        "using scour_yade.checkpointer)")
    y.add_argument("--fluid-ranks", type=int, help="OpenFOAM ranks K")
    y.add_argument("--out", help="run directory (default runs/<script>-<time>)")
    y.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="override a value of the fluid's case (repeatable)")
    y.set_defaults(fn=cmd_yade)
    n = sub.add_parser("env", help="print the environment and the mpiexec line of a by-hand "
                                   "coupled job")
    n.add_argument("script", nargs="?", help="the YADE script to show in the command line")
    n.add_argument("--fluid", help="the fluid case folder to show in the command line")
    n.add_argument("--fluid-ranks", type=int, help="OpenFOAM ranks K")
    n.set_defaults(fn=cmd_env)
    e = sub.add_parser("export-bed", help="bed surface, profiles and scour depth of a run")
    e.add_argument("run_dir", help="a sand-bed run directory")
    e.add_argument("--format", default="csv,vtk,png", help="comma-separated: csv, vtk, png")
    e.add_argument("--times", default="last", choices=["last", "all"],
                   help="snapshots to export (the scour history always covers all)")
    e.add_argument("--paper-figures", action="store_true",
                   help="also the reference paper's Figs. 7-9 (bed along the centreline over "
                        "time, U_x at z = 3 and 20 mm, bed change behind the pile) as CSV/PNG")
    e.set_defaults(fn=cmd_export_bed)
    v = sub.add_parser("validate", help="run a validation against experiment")
    v.add_argument("what", choices=["settling", "rigid-pile", "bedload"],
                   help="settling: ten Cate et al. (2002) sphere settling; rigid-pile: "
                        "Roulund et al. (2005) pile on a rigid bed, mesh series; bedload: "
                        "threshold and rate on a flat periodic bed against Wong & Parker "
                        "(2006) and Meyer-Peter & Mueller (1948)")
    v.add_argument("--case", default="all", choices=["E1", "E2", "E3", "E4", "all"],
                   help="settling case")
    v.add_argument("--levels", help="rigid-pile mesh levels, comma-separated "
                                    "(xcoarse,coarse,medium,fine; default xcoarse,coarse,medium)")
    v.add_argument("--fluid-ranks", type=int, help="OpenFOAM ranks K (rigid-pile)")
    v.add_argument("--grains", default="coarse", help="bedload: coarse (the demo's grains, "
                   "cases/bedload-coarse) or paper (the paper's sand, cases/bedload-paper)")
    v.add_argument("--shields", help="bedload: Shields numbers, comma-separated (default "
                   "0.03,0.06,0.1,0.2,0.3,0.45,0.6)")
    v.add_argument("--baseline", default="hydroforce",
                   help="bedload: YADE's 1-D HydroForceEngine model on the same bed beside "
                        "ours: hydroforce (mean flow), hydroforce-fluctuations (its random "
                        "walk, not repeatable) or none")
    v.add_argument("--out", help="output folder (default runs/validate-<what>)")
    v.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="override a model setting for every case (repeatable)")
    v.set_defaults(fn=cmd_validate)
    b = sub.add_parser("bench", help="run time against error: ours and DPMFoam on one case")
    b.add_argument("what", choices=["settling", "profile", "exchange", "stability", "scour",
                                    "paper"],
                   help="settling: ten Cate et al. (2002) sphere settling; profile: wall-time "
                        "shares of a run (RUN_OR_CASE); exchange: exchange cost vs grain count; "
                        "stability: stability map of time steps, stiffness, grain/cell size; "
                        "scour: run time against error on a scour case (RUN_OR_CASE, default "
                        "scour-demo) against a fine reference run; paper: the cost of the "
                        "reference paper's 390k-grain case (cost.json)")
    b.add_argument("target", nargs="?", metavar="RUN_OR_CASE",
                   help="profile: a finished run directory, or a case to run first")
    b.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="profile/exchange: override a case value (repeatable)")
    b.add_argument("--grains", help="exchange: grain counts, comma-separated "
                                    "(default 1000,10000,100000)")
    b.add_argument("--case", help="settling: E1, E2, E3, E4 or all (default: E4 and E1); "
                                  "stability: the base case (default settling_cloud, shrunk); "
                                  "paper --accuracy: scour-paper-tiny (default) or "
                                  "scour-paper-medium")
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
    b.add_argument("--repeat", type=int,
                   help="settling: run the paired settings (both solvers, same mesh and dt) "
                        "this many times in rounds and keep each one's shortest wall time "
                        "(default 1)")
    b.add_argument("--tolerances", action="store_true",
                   help="settling: the fluid solver's stopping rules against the trajectory "
                        "(--case, default E4 and E1), each against the tightest")
    b.add_argument("--accuracy", action="store_true",
                   help="paper: the skips against full runs on scour-paper-tiny (or --case), "
                        "--seeds seeds")
    b.add_argument("--full-set", action="append", metavar="SECTION.KEY=VALUE",
                   help="paper --accuracy: override a case value in the full runs only, after "
                        "--set: the reference is then the full model with another setting "
                        "(e.g. the stiffer grains a softer contact is checked against)")
    b.add_argument("--seeds", type=int, default=4,
                   help="paper --accuracy: bed seeds 1..N, each with and without the skips "
                        "(default 4; at least 2: the spread is the full runs' range)")
    b.add_argument("--stretch", type=float,
                   help="paper: simulated seconds measured after the spin-up (default 0.01)")
    b.add_argument("--fluid-ranks", type=int, help="exchange: OpenFOAM ranks K")
    b.add_argument("--reuse", action="store_true",
                   help="exchange/stability/paper: re-analyse finished runs in --out instead "
                        "of running again")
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
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = _top_level_debug(argv)
    # `scour yade SCRIPT ... -- ARGS`: everything after the first -- is the script's
    script_args = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[:argv.index("--")] if "--" in argv else argv
    try:
        args = ap.parse_args(argv)
        if script_args and args.cmd != "yade":
            raise case_mod.CaseError(f"arguments after -- ({' '.join(script_args)}) are only "
                                     f"for scour yade (the script's own)")
        args.script_args = script_args
        return args.fn(args)
    except case_mod.CaseError as e:
        if debug:
            raise
        print(f"scour: bad input: {_one_line(e)}", file=sys.stderr)
        return 2
    except RunError as e:
        if debug:
            raise
        print(f"scour: {e}", file=sys.stderr)
        return 1
    except Exception as e:     # a bug, not bad input: still one line, the traceback on request
        if debug:
            raise
        if disk_full.is_enospc(e):     # not a bug: a full disk, said as such
            print(f"scour: disk full (ENOSPC): cannot write {disk_full.path_of(e, '?')}; free "
                  f"space there and run the command again", file=sys.stderr)
            return 1
        print(f"scour: internal error {type(e).__name__}: {_one_line(e)}; rerun with --debug "
              f"for the traceback", file=sys.stderr)
        return 1


def _top_level_debug(argv) -> bool:
    """`scour --debug CMD ...`: the flag before the subcommand (known even when the rest
    of the command line does not parse)."""
    for a in argv:
        if a == "--debug":
            return True
        if not a.startswith("-"):
            return False
    return False


def _one_line(e) -> str:
    return " ".join(str(e).split())
