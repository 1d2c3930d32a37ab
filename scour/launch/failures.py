# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""What a failed run's output says: which side died or blew up, and where to look."""
from __future__ import annotations

import re
import time
from pathlib import Path

from scour import case as case_mod
from scour.core import checkpoint_files, disk_full

from .processes import Proc
from .resume_point import resume_point

_DEATH = re.compile(r"rank (\d+) with PID (\d+) on node \S+ (exited on signal (\d+)|"
                    r"exited with status (\d+)|returned a non-zero exit code)")


def blowup(output: str, run_dir: Path) -> str:
    """The blow-up a side stopped on (YADE's BLOW-UP line, scourFoam's FatalError or a
    floating-point trap), with the last good checkpoint; '' if there was none."""
    what = ""
    m = re.search(r"\[yade\] ERROR (BLOW-UP: .*)", output)
    if m:
        what = "YADE stopped on a blow-up: " + m.group(1).split("; last good")[0]
    for log in sorted(run_dir.glob("log.scourFoam*")):
        text = log.read_text(errors="replace")
        f = re.search(r"scourFoam blow-up: ([^\n]*)", text)
        if f and not what:
            what = "the fluid solver stopped on a blow-up: " + f.group(1).strip().replace('"', "")
        elif "sigFpe" in text and not what:
            times = re.findall(r"^Time = (\S+)", text, re.M)
            what = (f"the fluid solver hit a floating-point trap (NaN or overflow) in the step "
                    f"to t = {times[-1] if times else '?'} s ({log.name})")
    if not what:
        return ""
    ck = checkpoint_files.newest(run_dir / "yade" / "checkpoints")
    last = (f"last good checkpoint: {Path(ck).relative_to(run_dir)} (scour run --resume "
            f"{run_dir} continues from it)" if ck else "no checkpoint was written before it")
    return f"{what}; {last}"


_YADE_FULL = re.compile(r"\[yade\] ERROR " + re.escape(disk_full.LINE_MARK)
                        + r"(.+?); (?:[\d.]+ MB|\?) free")


def full_disk(output: str, run_dir: Path, seen_full: bool = False, log_error=None) -> str:
    """The message of a run stopped by a full disk (one line: ENOSPC, the file that
    could not be written, the checkpoint to resume from), or '' if it was not one.

    Evidence, best first: YADE's DISK FULL line (it names its file), the launcher's
    own failed log write, "No space left on device" in the output, the launcher
    having seen the file system full while the job ran, or full now."""
    m = _YADE_FULL.search(output)
    if m:
        what = f"YADE could not write {m.group(1)}"
    elif log_error is not None and disk_full.is_enospc(log_error):
        what = f"could not write {disk_full.path_of(log_error, run_dir)}"
    elif "No space left on device" in output or seen_full or disk_full.is_full(run_dir):
        what = f"the file system of {run_dir} filled up"
    else:
        return ""
    return (f"disk full (ENOSPC): {what} ({disk_full.mb_free(run_dir)} free now); the job "
            f"was stopped; {resume_advice(run_dir)}")


def resume_advice(run_dir: Path) -> str:
    """What to do after a full disk stopped a sand-bed run in run_dir."""
    try:
        yname, fname, t = resume_point(run_dir)
    except case_mod.CaseError:
        return "no complete checkpoint was written before it: free space, then run it again"
    scene = checkpoint_files.scene_file(run_dir / "yade" / "checkpoints", yname)
    return (f"the last complete checkpoint, t = {t:g} s ({Path(scene).relative_to(run_dir)} "
            f"and fluid/{fname}), is intact: free space there, then `scour run --resume "
            f"{run_dir}` continues from it")


def explain_failure(rc: int, output: str, run_dir: Path, stalled: bool, seen_full=False,
                    log_error=None) -> str:
    full = full_disk(output, run_dir, seen_full, log_error)
    if full:
        return full
    blown = blowup(output, run_dir)
    if blown:
        return blown + f". Logs: {run_dir}/log.yade, {run_dir}/log.scourFoam.*"
    if isinstance(stalled, str):
        return stalled
    if stalled:
        return ("the coupled job stalled (no output from either side) and was killed; "
                f"see {run_dir}/log.yade and {run_dir}/log.scourFoam.*")
    side = None
    m = _DEATH.search(output)
    if m:
        rank = int(m.group(1))
        side = "YADE (world rank 0)" if rank == 0 else f"the fluid solver (world rank {rank})"
        how = f"signal {m.group(4)}" if m.group(4) else "a non-zero exit"
        msg = f"{side} died ({how}); mpiexec stopped the other side"
    elif "MPI_ABORT" in output:
        who = re.search(r"MPI_ABORT was invoked on rank (\d+)", output)
        rank = int(who.group(1)) if who else -1
        side = "YADE (world rank 0)" if rank == 0 else "the fluid solver"
        msg = f"{side} aborted the job"
    else:
        msg = f"mpiexec exited with {rc}"
    fatal = []
    for log in sorted(run_dir.glob("log.scourFoam.*")):
        text = log.read_text(errors="replace")
        i = text.find("FOAM FATAL")
        if i >= 0:
            fatal.append(f"{log.name}: " + " ".join(text[i:i + 600].split()))
    return msg + (("; " + " | ".join(fatal)) if fatal else "") + \
        f". Logs: {run_dir}/log.yade, {run_dir}/log.scourFoam.*"


def explain_fluid_failure(rc: int, output: str, run_dir: Path, stalled: bool, seen_full=False,
                          log_error=None) -> str:
    if full_disk(output, run_dir, seen_full, log_error):
        # a fluid-only run writes no checkpoints: the resume part does not apply
        return (f"disk full (ENOSPC): the file system of {run_dir} filled up "
                f"({disk_full.mb_free(run_dir)} free now); free space, then run it again")
    blown = blowup(output, run_dir)
    if blown:
        return blown.split("; ")[0] + f". Log: {run_dir}/log.scourFoam"
    if isinstance(stalled, str):
        return stalled
    if stalled:
        return f"the solver stalled (no output) and was killed; see {run_dir}/log.scourFoam"
    i = output.find("FOAM FATAL")
    detail = (" " + " ".join(output[i:i + 600].split())) if i >= 0 else ""
    return f"scourFoam exited with {rc}.{detail} Log: {run_dir}/log.scourFoam"


def _side(p: Proc, fluid_only: bool) -> str:
    if p.role == "yade":
        return f"YADE (world rank {p.rank if p.rank is not None else 0}, PID {p.pid})"
    if p.role == "fluid":
        where = f"world rank {p.rank}, " if p.rank is not None and not fluid_only else ""
        return f"the fluid solver ({where}PID {p.pid})"
    if p.role == "mpiexec":
        return f"mpiexec (PID {p.pid})"
    return f"process {p.pid} ({p.cmd[:80]})"


def _log(p: Proc, run_dir: Path, pipe_log: str, fluid_only: bool):
    """The log p writes to, or None (mpiexec's own lines go to pipe_log too)."""
    if p.role == "fluid" and not fluid_only:
        return run_dir / f"log.scourFoam.{p.rank if p.rank is not None else 1}"
    if p.role in ("yade", "fluid", "mpiexec"):
        return run_dir / pipe_log
    return None


def explain_stall(procs: list, run_dir: Path, pipe_log: str, pipe_last: float,
                  timeout_s: float, fluid_only: bool, now: float | None = None) -> str:
    """Why the job went quiet, from its processes at the moment of the stall (procs,
    processes.of_job) and when each log last grew. pipe_log: the log of the
    launcher's pipe (YADE's and mpiexec's output, or a lone solver's), whose last
    line came at pipe_last (time.time()). A process in state T was stopped (SIGSTOP,
    Ctrl-Z, a debugger) and the other side waited on it; with none stopped, the job
    hung inside, and which side printed last is the lead."""
    now = time.time() if now is None else now
    what = "the solver" if fluid_only else "the coupled job"
    procs = [p for p in procs if p.role != "other" or p.stopped]

    def last_line(p):
        log = _log(p, run_dir, pipe_log, fluid_only)
        if log is None:
            return None, None
        if log.name == pipe_log:
            return log, pipe_last
        try:
            return log, log.stat().st_mtime
        except OSError:
            return log, None

    def when(t):
        return (f"at {time.strftime('%H:%M:%S', time.localtime(t))}, {now - t:.1f} s before "
                f"the kill" if t else "never")

    stopped = [p for p in procs if p.stopped]
    if stopped:
        parts = []
        for p in stopped:
            log, t = last_line(p)
            look = f"; look at {log} (its last line {when(t)})" if log else ""
            parts.append(f"{_side(p, fluid_only)} was stopped (process state {p.state}: a "
                         f"SIGSTOP, a Ctrl-Z or a debugger){look}")
        others = "" if fluid_only else ", and the other side waited on it"
        return (f"{what} stalled: " + "; ".join(parts) + f"{others}. Nothing was printed for "
                f"{timeout_s:g} s, so the job was killed (SIGKILL, which ends a stopped "
                "process too)")
    sides = [p for p in procs if p.role in ("yade", "fluid")]
    if not sides:
        return (f"{what} stalled (no output for {timeout_s:g} s) and was killed; none of its "
                f"ranks was left to look at; see the logs in {run_dir}")
    seen = sorted(((last_line(p), p) for p in sides), key=lambda x: -(x[0][1] or 0.0))
    lines = [f"{_side(p, fluid_only)}, {p.state_words}, printed "
             + ("last " if i == 0 and len(seen) > 1 else "") + f"{when(t)} ({log})"
             for i, ((log, t), p) in enumerate(seen)]
    return (f"{what} stalled (no output for {timeout_s:g} s) and was killed; none of its "
            "processes had been stopped, so it hung inside (a deadlock, or a wait that never ended): "
            + "; ".join(lines))
