# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Running a study's runs: concurrency fitted to the machine, progress and ETA, and
`scour sweep` itself (list, run, collect). Each run is its own `python3 -m scour run`
process in the sweep's process group, so a crash of one run cannot stop the sweep,
and killing the sweep's group kills its runs (the layout: scour/study/layout.py)."""
from __future__ import annotations

import os
import re
import subprocess
import time
from pathlib import Path

from scour import case as case_mod
from scour.core.atomic import write_json
from scour.core.paths import ROOT, SYSTEM_PYTHON

from . import aggregate as study_pp
from .layout import check_owner, error_text, others_in, read_json, run_dir, state, write_status
from .spec import Err, RunSpec, Study, describe, load_study


# ==== scheduling =====================================================================
def cores_per_run(case) -> int:
    # run.yade_threads (yade -j) where the case declares it; YADE is single-threaded otherwise
    return case.run.fluid_ranks + int(getattr(case.run, "yade_threads", 1))


def sweep_cores() -> int:
    """The cores a sweep fills: SCOUR_SWEEP_CORES if set, else the machine's. Set above
    the machine's, it oversubscribes on purpose: the concurrency test runs 2 tiny runs at
    once on a 2-core machine (tests/integration/test_sweep.py), which the clamp below
    would otherwise reduce to 1."""
    v = os.environ.get("SCOUR_SWEEP_CORES", "").strip()
    if not v:
        return os.cpu_count() or 1
    try:
        n = int(v)
    except ValueError:
        n = 0
    if n < 1:
        raise Err(f"SCOUR_SWEEP_CORES = {v!r}: must be an integer >= 1")
    return n


def fit_concurrency(study: Study, wanted: int | None, echo=print) -> int:
    """Runs at a time such that (fluid ranks + YADE threads) x runs <= cores. A coupled
    run keeps its YADE process and its fluid ranks on a core each (MPI waits spin)."""
    cores = sweep_cores()
    per = max(cores_per_run(r.case) for r in study.runs)
    n = wanted or study.concurrency
    fit = max(1, cores // per)
    if n > fit:
        echo(f"[sweep] concurrency {n} x {per} cores per run > {cores} cores: running {fit} "
             f"at a time")
        n = fit
    return max(1, min(n, len(study.runs)))


class _Running:
    def __init__(self, spec, rdir, proc, log, fh, mode):
        self.spec, self.rdir, self.proc, self.log, self.fh, self.mode = \
            spec, rdir, proc, log, fh, mode
        self.t0 = time.time()

    def fraction(self) -> float | None:
        """Share of simulated time done, from the run's last YADE progress line."""
        try:
            with open(self.log, "rb") as f:
                f.seek(max(0, f.seek(0, 2) - 4000))
                tail = f.read().decode(errors="replace")
        except OSError:
            return None
        m = re.findall(r"progress t = ([0-9.eE+-]+) / ([0-9.eE+-]+) s", tail)
        if not m:
            return None
        t, end = map(float, m[-1])
        return min(1.0, t / end) if end > 0 else None


def _start(study: Study, spec: RunSpec, out: Path) -> _Running:
    rdir = run_dir(out, spec)
    check_owner(rdir, spec, study)
    others = others_in(rdir)
    t_wait = time.time()
    while others and time.time() - t_wait < 60:      # let a killed job's leftovers end
        time.sleep(1.0)
        others = others_in(rdir)
    if others:
        raise RuntimeError(f"processes {others} still run in {rdir}")
    mode = state(rdir)
    if mode == "resumable" and spec.fresh:
        mode = "fresh"
    rdir.mkdir(parents=True, exist_ok=True)
    write_json(rdir / "study_params.json", spec.record(study))
    if mode == "resumable":
        cmd = [SYSTEM_PYTHON, "-m", "scour", "run", "--resume", str(rdir)]
    else:
        # a case.json makes the directory a run directory: `scour run --out` then
        # cleans what a killed attempt left instead of refusing the folder
        case_mod.save_json(spec.case, rdir / "case.json")
        cmd = [SYSTEM_PYTHON, "-m", "scour", "run", str(study.base_path),
               "--out", str(rdir)]
        for ov in spec.overrides:
            cmd += ["--set", ov]
    st = read_json(rdir / "sweep_status.json") or {}
    write_status(rdir, run_id=spec.run_id, status="running", mode=mode, command=cmd,
            attempts=st.get("attempts", 0) + 1, error=None,
            started=time.strftime("%Y-%m-%dT%H:%M:%S"))
    log = rdir / "sweep.log"
    fh = open(log, "a")
    fh.write(f"\n[sweep] {time.strftime('%Y-%m-%dT%H:%M:%S')} {mode}: {' '.join(cmd)}\n")
    fh.flush()
    env = dict(os.environ, PYTHONPATH=f"{ROOT}:{os.environ.get('PYTHONPATH', '')}")
    # same process group as the sweep: killing the sweep's group kills its runs
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=fh, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL)
    return _Running(spec, rdir, proc, log, fh, mode)


def _end(r: _Running) -> str:
    rc = r.proc.returncode
    r.fh.close()
    wall = time.time() - r.t0
    st = read_json(r.rdir / "sweep_status.json") or {}
    ok = rc == 0 and (r.rdir / "metrics.json").exists()
    write_status(r.rdir, status="finished" if ok else "failed", returncode=rc,
            wall_s=float(st.get("wall_s", 0.0)) + wall, last_attempt_wall_s=wall,
            ended=time.strftime("%Y-%m-%dT%H:%M:%S"),
            error=None if ok else (error_text(r.log) if rc != 0 else
                                   "run exited 0 without metrics.json"))
    return "finished" if ok else "failed"


def _eta(walls: list, pending: int, running: list, conc: int) -> float | None:
    now = time.time()
    if walls:
        mean = sum(walls) / len(walls)
    else:
        est = [(now - r.t0) / f for r in running if (f := r.fraction())]
        if not est:
            return None
        mean = sum(est) / len(est)
    left = sum(max(0.0, mean - (now - r.t0)) for r in running) + pending * mean
    return left / conc


def _hms(s) -> str:
    if s is None:
        return "?"
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def run_sweep(study: Study, out, *, concurrency: int | None = None, only: int | None = None,
              echo=print, progress_s: float = 30.0, poll_s: float = 0.5) -> dict:
    """Run the study's unfinished runs; returns {run_id: status}."""
    out = Path(out)
    if only is not None and not 0 <= only < len(study.runs):
        raise Err(f"--only-run {only}: the study has runs 0..{len(study.runs) - 1}")
    out.mkdir(parents=True, exist_ok=True)
    if only is None:
        write_json(out / "study.json", {"name": study.name, "file": str(study.path),
                                        "base": str(study.base_path), "mode": study.mode,
                                        "set": study.fixed, "vary": study.vary,
                                        "runs": [r.record(study) for r in study.runs]})
    todo = study.runs if only is None else [study.runs[only]]
    conc = fit_concurrency(study, concurrency, echo) if only is None else 1
    status, pending = {}, []
    for spec in todo:
        rdir = run_dir(out, spec)
        check_owner(rdir, spec, study)
        if state(rdir) == "finished":
            status[spec.run_id] = "finished"
        else:
            pending.append(spec)
    skipped = len(status)
    echo(f"[sweep] {study.name}: {len(todo)} runs, {skipped} already finished, "
         f"{len(pending)} to run, {conc} at a time -> {out}")
    running, walls, last = [], [], 0.0

    def report(force=False):
        nonlocal last
        if not force and time.time() - last < progress_s:
            return
        last = time.time()
        done = sum(1 for v in status.values() if v == "finished")
        failed = sum(1 for v in status.values() if v == "failed")
        now = ", ".join(f"{r.spec.run_id} {100 * (r.fraction() or 0):.0f} %" for r in running)
        echo(f"[sweep] {done}/{len(todo)} done ({skipped} skipped), {len(running)} running"
             f"{' (' + now + ')' if now else ''}, {failed} failed, {len(pending)} queued; "
             f"ETA {_hms(_eta(walls, len(pending), running, conc))}")

    try:
        while pending or running:
            while pending and len(running) < conc:
                spec = pending.pop(0)
                try:
                    r = _start(study, spec, out)
                except (RuntimeError, OSError) as e:
                    rdir = run_dir(out, spec)
                    rdir.mkdir(parents=True, exist_ok=True)
                    write_status(rdir, run_id=spec.run_id, status="failed", error=str(e))
                    status[spec.run_id] = "failed"
                    echo(f"[sweep] {spec.run_id}: FAILED to start: {e}")
                    continue
                running.append(r)
                status[spec.run_id] = "running"
                echo(f"[sweep] start {spec.run_id} ({r.mode}); log {r.log}")
                report(force=True)
            time.sleep(poll_s)
            for r in [r for r in running if r.proc.poll() is not None]:
                running.remove(r)
                s = _end(r)
                status[r.spec.run_id] = s
                wall = time.time() - r.t0
                if s == "failed" and r.mode == "resumable":
                    # a checkpoint that does not restart: once more from scratch
                    echo(f"[sweep] resume of {r.spec.run_id} failed "
                         f"({error_text(r.log)[:200]}); starting it again from scratch")
                    r.spec.fresh = True
                    pending.insert(0, r.spec)
                    continue
                if s == "finished":
                    walls.append(wall)
                    echo(f"[sweep] finished {r.spec.run_id} in {wall:.0f} s")
                else:
                    err = (read_json(r.rdir / "sweep_status.json") or {}).get("error")
                    echo(f"[sweep] FAILED {r.spec.run_id} after {wall:.0f} s: {err}")
                report(force=True)
            report()
    finally:
        for r in running:           # an exception or Ctrl-C: do not leave runs behind
            if r.proc.poll() is None:
                r.proc.terminate()
    return status


# ==== command line ===================================================================
def command(args) -> int:
    """`scour sweep STUDY ...` (scour/cli.py): 0 all finished, 1 a run failed or is
    unfinished, 2 bad input (CaseError)."""
    for opt, v in (("--concurrency", args.concurrency), ("--only-run", args.only_run)):
        if v is not None and v < (1 if opt == "--concurrency" else 0):
            raise Err(f"{opt} {v}: must be {'>= 1' if opt == '--concurrency' else '>= 0'}")
    study = load_study(args.study, yes=args.yes, base=args.base)
    out = Path(args.out) if args.out else ROOT / "runs" / "studies" / study.name
    up = next(a for a in [out, *out.parents] if a.exists())
    if not up.is_dir():
        raise Err(f"--out {out}: {up} is a file, not a folder")
    if args.list:
        print(describe(study))
        return 0
    if not args.collect:
        status = run_sweep(study, out, concurrency=args.concurrency, only=args.only_run)
        if args.only_run is not None:          # one job of an array: the collect job aggregates
            return 0 if all(v == "finished" for v in status.values()) else 1
    res = study_pp.aggregate(study, out)
    n_ok = sum(1 for r in res["rows"] if r["status"] == "finished")
    print(f"[sweep] {study.name}: {n_ok}/{len(res['rows'])} runs finished; "
          f"results {res['results_csv']}; plots {', '.join(res['plots']) or '-'}; "
          f"bed profiles {res['profiles_csv']}, {res['profiles_vtm']}")
    return 0 if n_ok == len(res["rows"]) else 1
