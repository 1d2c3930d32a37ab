# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Build a run directory from a case and launch the MPMD job YADE : scourFoam.

    run dir/
      case.json        the resolved case (YADE and post-processing read it)
      run.json         launch record: command, ranks, versions, git commit
      fluid/           the OpenFOAM case (0/ constant/ system/, processor*/)
      yade/            trajectory.csv, final.json
      log.yade         YADE's output (also echoed: progress, warnings)
      log.scourFoam.R  one log per fluid world rank R; log.blockMesh, log.decomposePar
"""
from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from pathlib import Path

from scour import case as case_mod
from scour.core import disk_full, lifeline
from scour.core.atomic import write_json
from scour.core.errors import RunError
from scour.core.paths import BUILD, ROOT, SYSTEM_PYTHON, YADE_SCRIPTS

from . import processes, script_mistakes
from .environment import foam_env, run_tool, solver_binary, versions, yadeimport_link
from .failures import explain_failure, explain_fluid_failure, explain_stall
from .prepare import prepare

YADE_SCRIPT = YADE_SCRIPTS / "run_coupled.py"


FLUID_RANK = ROOT / "foam_coupling" / "run_fluid_rank.sh"
# The run's file system seen full this long ends the job. OpenFOAM's writes fail
# without a word and the solver runs on; YADE stops at its next write, and
# meanwhile frees what its failed write took, so a disk that stays full is one
# nobody else has noticed.
DISK_FULL_GRACE_S = 5.0


def mpiexec_command(case: case_mod.Case, run_dir: Path, yade_argv=None) -> list:
    """yade_argv: the DEM side's program and arguments (default: our run_coupled.py
    with the case's threads; `scour yade` gives a user's script)."""
    K = case.run.fluid_ranks
    env = foam_env()
    fluid_ld = f"{env['FOAM_PSTREAM_SPLIT']}:{env.get('LD_LIBRARY_PATH', '')}"
    if yade_argv is None:
        yade_argv = [str(YADE_SCRIPT), "-j", str(case.run.yade_threads)]
    cmd = ["mpiexec", "--oversubscribe",
           "-n", "1", SYSTEM_PYTHON, "-u", *yade_argv,
           ":",
           # -x applies per application context (protocol spec 2.1): after the ':'.
           "-n", str(K), "-x", f"LD_LIBRARY_PATH={fluid_ld}",
           "bash", str(FLUID_RANK), str(solver_binary()), str(run_dir / "fluid"), str(run_dir)]
    if K > 1:
        cmd.append("-parallel")
    return cmd


def fluid_only_command(case: case_mod.Case, run_dir: Path) -> list:
    """No YADE and no coupling peer: the solver alone, under mpiexec only for K > 1.

    The stock libPstream serves here (all ranks are fluid ranks), so the
    colour-1 split library is not put on the path.
    """
    K = case.run.fluid_ranks
    solver = [str(solver_binary("scourFluidFoam")), "-case", str(run_dir / "fluid")]
    if K == 1:
        return solver
    return ["mpiexec", "--oversubscribe", "-n", str(K)] + solver + ["-parallel"]


def launch(case: case_mod.Case, run_dir: Path, echo=True, resume_t=None,
           prepared=False, yade_argv=None) -> dict:
    """Run the job to the end; returns run.json. Raises RunError on failure.

    A scene with grains runs the MPMD job YADE : scourFoam; a scene without
    grains (scene.kind = 'none') runs the fluid solver alone. resume_t: continue
    from that checkpoint (resume()), without preparing the run directory again.
    prepared: the caller ran prepare() already (tests that edit the case first).
    yade_argv: a user's script as the DEM side (`scour yade`): the guard, the script
    and its arguments (user_script.script_argv).
    """
    run_dir = Path(run_dir).resolve()
    if resume_t is None and not prepared:
        prepare(case, run_dir)
    env = foam_env()
    # Waiting MPI processes give up the core instead of busy-polling: on a shared
    # machine this halved the per-grain exchange collectives (docs/performance.md).
    # A value in the user's environment wins.
    env.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")
    if resume_t is not None:
        env["SCOUR_RESUME_T"] = resume_t
    # a user's script is the DEM side of a case read as a fluid (scene.kind none)
    fluid_only = case.fluid_only and yade_argv is None
    if fluid_only:
        cmd = fluid_only_command(case, run_dir)
        log_name = "log.scourFoam"
    else:
        cmd = mpiexec_command(case, run_dir, yade_argv)
        env["SCOUR_CASE"] = str(run_dir / "case.json")
        env["SCOUR_RUN_DIR"] = str(run_dir)
        env["PYTHONPATH"] = f"{BUILD / 'yadeimport'}:{ROOT}"
        yadeimport_link()
        log_name = "log.yade" if resume_t is None else f"log.yade.resume-{resume_t}"
    record = {"command": cmd, "fluid_ranks": case.run.fluid_ranks,
              "fluid_only": fluid_only,
              **({"yade_script": yade_argv} if yade_argv is not None else {}),
              "started": time.strftime("%Y-%m-%dT%H:%M:%S"), **versions()}
    write_json(run_dir / "run.json", record, default=str)

    t0 = time.time()
    proc = subprocess.Popen(lifeline.wrap(cmd), cwd=run_dir, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    last = [time.time()]
    lines: list = []
    repeats = {"not found in FOAM": 0}
    progress = _FluidProgress(case, echo and fluid_only)
    log = _Log(run_dir / log_name)

    def pump():
        for line in proc.stdout:
            log.write(line)
            lines.append(line)
            last[0] = time.time()
            progress.see(line)
            if "not found in FOAM" in line:
                # YADE repeats this on every exchange: show it once
                repeats["not found in FOAM"] += 1
                if repeats["not found in FOAM"] > 1:
                    continue
            if echo and (line.startswith("[yade]") or "WARNING" in line
                         or "ERROR" in line or "Error" in line):
                print(line, end="", flush=True)
        log.close()

    reader = threading.Thread(target=pump, daemon=True)
    reader.start()
    stalled, full_since, seen_full, ended_full = False, None, False, False
    while proc.poll() is None:
        try:
            # back at once when the job ends (a sleep here added up to 0.5 s a run)
            proc.wait(timeout=0.5)
            break
        except subprocess.TimeoutExpired:
            pass
        fluid_mtime = max((p.stat().st_mtime for p in run_dir.glob("log.scourFoam.*")),
                          default=0.0)
        quiet = time.time() - max(last[0], fluid_mtime)
        if disk_full.is_full(run_dir):
            seen_full = True
            full_since = full_since or time.time()
            if time.time() - full_since > DISK_FULL_GRACE_S:
                _kill_job(proc.pid)
                ended_full = True
                break
        else:
            full_since = None
        if quiet > case.run.stall_timeout_s:
            stalled = _end_stalled(proc.pid, run_dir, log_name, last[0], case, fluid_only)
            break
    rc = proc.wait()
    reader.join(timeout=5)
    record.update(returncode=rc, wall_s=time.time() - t0)
    failed = rc != 0 or stalled or ended_full
    try:
        write_json(run_dir / "run.json", record, default=str)
    except OSError as e:
        # a full disk: the job's own failure is the news (and says so); a finished job
        # whose record cannot be written is reported as the full disk it is
        if not (failed and disk_full.is_enospc(e)):
            raise
    if rc == 0 and not stalled and fluid_only and case.run.fluid_ranks > 1:
        run_tool(["reconstructPar", "-case", str(run_dir / "fluid")], run_dir,
                  run_dir / "log.reconstructPar", env)
    if failed and not ended_full and yade_argv is not None:
        script = yade_argv[1]      # after the guard (user_script.script_argv)
        why = ((script_mistakes.explain_stall(run_dir, script) if stalled else "")
               or script_mistakes.explain("".join(lines), run_dir, script))
        if why:
            raise RunError(f"run failed: {why}. Logs: {run_dir}/log.yade, "
                           f"{run_dir}/log.scourFoam.*")
    if failed:
        full = dict(seen_full=seen_full, log_error=log.error)
        if fluid_only:
            raise RunError("fluid-only run failed: " + explain_fluid_failure(
                rc, "".join(lines), run_dir, stalled, **full))
        raise RunError("run failed: " + explain_failure(rc, "".join(lines), run_dir, stalled,
                                                        **full))
    if seen_full and echo:
        print(f"[scour] WARNING the disk of {run_dir} was full for a moment during the run: "
              "writes may have failed", flush=True)
    return record


class _Log:
    """The launcher's log of the job's output. A write that fails (a full disk) ends
    the logging, not the reading: a reader that stopped would leave the job blocked on
    a full pipe, and the stall watchdog would then call a full disk a hang."""

    def __init__(self, path: Path):
        self.error = None
        try:
            self.fh = open(path, "w")
        except OSError as e:
            self.fh, self.error = None, e

    def write(self, line: str) -> None:
        if self.fh is None:
            return
        try:
            self.fh.write(line)
            self.fh.flush()
        except OSError as e:
            self.error = e
            self.close()

    def close(self) -> None:
        fh, self.fh = self.fh, None
        if fh is not None:
            try:
                fh.close()       # closes the file even when its last flush fails
            except OSError:
                pass


def _kill_job(root: int, procs: list | None = None) -> list:
    """SIGKILL every process of the job; returns those still alive 5 s later.

    mpiexec's process group does not hold the ranks (each has its own group), so every
    process of the job is sent SIGKILL by PID too: a stopped rank would hold a SIGTERM
    until continued, and a rank whose lifeline failed would outlive mpiexec."""
    procs = processes.of_job(root) if procs is None else procs
    try:
        os.killpg(root, signal.SIGKILL)
    except OSError:
        pass
    return processes.kill(procs)


def _end_stalled(root: int, run_dir: Path, log_name: str, last_line: float,
                 case: case_mod.Case, fluid_only: bool) -> str:
    """Kill a job that went quiet; returns the message naming the side that hung.

    Its processes are read before the kill (a stopped one is in state T)."""
    procs = processes.of_job(root)
    why = explain_stall(procs, run_dir, log_name, last_line, case.run.stall_timeout_s,
                        fluid_only)
    left = _kill_job(root, procs)
    if left:
        why += "; still alive 5 s after SIGKILL: " + ", ".join(
            f"PID {p.pid} ({p.state_words})" for p in left)
    return why


class _FluidProgress:
    """Progress lines of a fluid-only run: simulated time, share done, ETA."""

    def __init__(self, case: case_mod.Case, on: bool):
        self.on, self.end = on, case.run.end_time_s
        self.every = case.run.progress_interval_s
        self.t0 = time.time()
        self.next = self.t0 + self.every

    def see(self, line: str) -> None:
        if not self.on or not line.startswith("Time = "):
            return
        now = time.time()
        if now < self.next:
            return
        self.next = now + self.every
        try:
            t = float(line.split("=", 1)[1])
        except ValueError:
            return
        done = min(1.0, t / self.end)
        eta = (now - self.t0) * (1 - done) / done if done > 0 else float("nan")
        print(f"[fluid] t = {t:.4g} / {self.end:g} s ({100 * done:.0f} %), "
              f"wall {now - self.t0:.0f} s, ETA {eta:.0f} s", flush=True)
