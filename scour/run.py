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

import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from . import checkpoint_files
from . import lifeline
from . import case as case_mod
from .atomic import write_json
from . import render_foam

ROOT = Path(__file__).resolve().parent.parent
BUILD = ROOT / "build"
YADE_SCRIPT = ROOT / "yade_scripts" / "run_coupled.py"
FLUID_RANK = ROOT / "foam_coupling" / "run_fluid_rank.sh"
SYSTEM_PYTHON = "/usr/bin/python3"   # YADE's interpreter, not the pyenv python3


class RunError(RuntimeError):
    """The coupled job failed; the message says which side and where to look."""


_foam_env_cache: dict | None = None


def foam_env() -> dict:
    """The environment of build/foam_env.sh (OpenFOAM v1912 plus our build)."""
    global _foam_env_cache
    if _foam_env_cache is None:
        env_file = BUILD / "foam_env.sh"
        if not env_file.exists():
            raise RunError(f"{env_file} is missing: run `make build` (tools/build_foam.sh)")
        out = subprocess.run(["bash", "-c", f"source {shlex.quote(str(env_file))} && env -0"],
                             check=True, capture_output=True).stdout
        env = dict(item.split("=", 1) for item in out.decode().split("\0") if "=" in item)
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
        _foam_env_cache = env
    return dict(_foam_env_cache)


def solver_binary(name: str = "scourFoam") -> Path:
    exe = BUILD / "bin" / name
    if not exe.exists():
        raise RunError(f"{exe} is missing: run `make build`")
    return exe


def _run_tool(args, cwd: Path, log: Path, env: dict) -> None:
    with open(log, "w") as fh:
        rc = subprocess.run(args, cwd=cwd, stdout=fh, stderr=subprocess.STDOUT, env=env).returncode
    if rc != 0:
        tail = "".join(log.read_text().splitlines(True)[-15:])
        raise RunError(f"{args[0]} failed (exit {rc}); see {log}:\n{tail}")


def prepare(case: case_mod.Case, run_dir: Path) -> Path:
    """Write the run directory and mesh the fluid case."""
    run_dir = Path(run_dir)
    if run_dir.exists() and any(run_dir.iterdir()):
        if not (run_dir / "case.json").exists():
            raise RunError(f"{run_dir} exists and is not a run directory; choose another --out")
        # A previous run of ours: start clean, so no stale time or processor
        # directories mix with the new run's.
        for name in ("fluid", "yade"):
            shutil.rmtree(run_dir / name, ignore_errors=True)
        for log in run_dir.glob("log.*"):
            log.unlink()
    run_dir.mkdir(parents=True, exist_ok=True)
    case_mod.save_json(case, run_dir / "case.json")
    fluid = render_foam.write_case(case, run_dir / "fluid", coupled=not case.fluid_only)
    env = foam_env()
    _run_tool(["blockMesh", "-case", str(fluid)], run_dir, run_dir / "log.blockMesh", env)
    render_foam.write_fields(case, fluid)
    if case.scene.kind == "sand_bed":
        deposit_bed(run_dir)
    if case.run.fluid_ranks > 1:
        _run_tool(["decomposePar", "-force", "-case", str(fluid)], run_dir,
                  run_dir / "log.decomposePar", env)
    return fluid


BED_CACHE = ROOT / "runs" / "beds"
DEPOSIT_SCRIPT = ROOT / "yade_scripts" / "deposit_bed.py"


def deposit_bed(run_dir: Path) -> None:
    """The sand bed, deposited once per parameter set and cached (runs/beds/)."""
    env = dict(os.environ)
    env.update(SCOUR_CASE=str(run_dir / "case.json"),
               SCOUR_BED_CACHE=os.environ.get("SCOUR_BED_CACHE", str(BED_CACHE)),
               PYTHONPATH=f"{BUILD / 'yadeimport'}:{ROOT}", SAND_BED_DEBUG="1")
    _yadeimport_link()
    log = run_dir / "log.deposit"
    with open(log, "w") as fh:
        # yadeimport reads -j from argv: OpenMP threads of the deposition
        threads = str(json.loads((run_dir / "case.json").read_text())["run"]["yade_threads"])
        proc = subprocess.Popen(lifeline.wrap([SYSTEM_PYTHON, "-u", str(DEPOSIT_SCRIPT),
                                               "-j", threads]),
                                cwd=run_dir,
                                env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True)
        last = 0.0
        for line in proc.stdout:
            fh.write(line)
            fh.flush()
            # progress at most every 10 s of wall time
            if line.startswith("[deposit]") or "ERROR" in line or time.time() - last > 10:
                print(line, end="", flush=True)
                last = time.time()
        rc = proc.wait()
    if rc != 0:
        tail = "".join(log.read_text().splitlines(True)[-15:])
        raise RunError(f"bed deposition failed (exit {rc}); see {log}:\n{tail}")


def mpiexec_command(case: case_mod.Case, run_dir: Path) -> list:
    K = case.run.fluid_ranks
    env = foam_env()
    fluid_ld = f"{env['FOAM_PSTREAM_SPLIT']}:{env.get('LD_LIBRARY_PATH', '')}"
    cmd = ["mpiexec", "--oversubscribe",
           "-n", "1", SYSTEM_PYTHON, "-u", str(YADE_SCRIPT), "-j", str(case.run.yade_threads),
           ":",
           # -x applies per application context (protocol spec 2.1): after the ':'.
           "-n", str(K), "-x", f"LD_LIBRARY_PATH={fluid_ld}",
           "bash", str(FLUID_RANK), str(solver_binary()), str(run_dir / "fluid"), str(run_dir)]
    if K > 1:
        cmd.append("-parallel")
    return cmd


def _versions() -> dict:
    def out(args):
        try:
            return subprocess.run(args, capture_output=True, text=True, cwd=ROOT).stdout.strip()
        except OSError:
            return ""
    return {"git_commit": out(["git", "rev-parse", "HEAD"]),
            "yade": out(["dpkg-query", "-W", "-f=${Version}", "yade"]),
            "openfoam": out(["dpkg-query", "-W", "-f=${Version}", "openfoam"]),
            "python": sys.version.split()[0]}


_DEATH = re.compile(r"rank (\d+) with PID (\d+) on node \S+ (exited on signal (\d+)|"
                    r"exited with status (\d+)|returned a non-zero exit code)")


def _blowup(output: str, run_dir: Path) -> str:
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


def _explain_failure(rc: int, output: str, run_dir: Path, stalled: bool) -> str:
    blown = _blowup(output, run_dir)
    if blown:
        return blown + f". Logs: {run_dir}/log.yade, {run_dir}/log.scourFoam.*"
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


def _times_in(d: Path, probe: str) -> dict:
    out = {}
    if d.is_dir():
        for p in d.iterdir():
            try:
                t = float(p.name)
            except ValueError:
                continue
            if t > 0 and (p / probe).exists():
                out[round(t, 9)] = p.name
    return out


FLUID_WRITE_MARKER = "write.complete"   # scourFoam writes it after a time's fields


def fluid_times_written(fluid: Path) -> dict:
    """{t: time name} of the fluid times written whole on every rank.

    scourFoam puts FLUID_WRITE_MARKER into a time directory after all its fields,
    so a time cut short by a kill is not offered for a restart. Runs from before
    the marker (no time carries one) fall back to the times holding U."""
    bases = sorted(fluid.glob("processor*")) or [fluid]
    per_rank = [_times_in(b, FLUID_WRITE_MARKER) for b in bases]
    if not any(per_rank):
        per_rank = [_times_in(b, "U") for b in bases]
    return {t: n for t, n in per_rank[0].items() if all(t in r for r in per_rank)}


def resume_point(run_dir: Path) -> tuple:
    """(time name, t) of the newest checkpoint both sides hold, or a RunError."""
    ck = {}
    for f in (run_dir / "yade" / "checkpoints").glob("*.json"):
        if checkpoint_files.scene_file(f.parent, f.name[:-5]):
            ck[round(float(f.name[:-5]), 9)] = f.name[:-5]
    ft = fluid_times_written(run_dir / "fluid")
    common = sorted(set(ck) & set(ft))
    if not common:
        raise RunError(f"{run_dir}: no checkpoint held by both sides (YADE: "
                       f"{sorted(ck)}, fluid: {sorted(ft)}); start the run again")
    t = common[-1]
    return ck[t], ft[t], t


def resume(run_dir: Path, echo=True) -> dict:
    """Continue a killed sand-bed run from its newest consistent checkpoint."""
    run_dir = Path(run_dir).resolve()
    if not (run_dir / "case.json").exists():
        raise RunError(f"{run_dir} is not a run directory (no case.json)")
    case = case_mod.load(run_dir / "case.json")
    yname, fname, t = resume_point(run_dir)
    fluid = run_dir / "fluid"
    # drop what lies beyond the checkpoint, on both sides
    for base in [fluid] + sorted(fluid.glob("processor*")):
        for name_t, name in _times_in(base, "").items():
            if name_t > t:
                shutil.rmtree(base / name)
    for f in (run_dir / "yade" / "grains").glob("*.csv"):
        try:
            if float(f.name[:-4]) > t + 1e-9:
                f.unlink()
        except ValueError:
            pass
    ctrl = fluid / "system" / "controlDict"
    ctrl.write_text(re.sub(r"startFrom\s+\w+;", "startFrom latestTime;", ctrl.read_text()))
    if echo:
        print(f"[scour] resuming {run_dir} at t = {t:g} s", flush=True)
    return launch(case, run_dir, echo=echo, resume_t=yname)


def launch(case: case_mod.Case, run_dir: Path, echo=True, resume_t=None,
           prepared=False) -> dict:
    """Run the job to the end; returns run.json. Raises RunError on failure.

    A scene with grains runs the MPMD job YADE : scourFoam; a scene without
    grains (scene.kind = 'none') runs the fluid solver alone. resume_t: continue
    from that checkpoint (resume()), without preparing the run directory again.
    prepared: the caller ran prepare() already (tests that edit the case first).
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
    if case.fluid_only:
        cmd = fluid_only_command(case, run_dir)
        log_name = "log.scourFoam"
    else:
        cmd = mpiexec_command(case, run_dir)
        env["SCOUR_CASE"] = str(run_dir / "case.json")
        env["SCOUR_RUN_DIR"] = str(run_dir)
        env["PYTHONPATH"] = f"{BUILD / 'yadeimport'}:{ROOT}"
        _yadeimport_link()
        log_name = "log.yade" if resume_t is None else f"log.yade.resume-{resume_t}"
    record = {"command": cmd, "fluid_ranks": case.run.fluid_ranks,
              "fluid_only": case.fluid_only,
              "started": time.strftime("%Y-%m-%dT%H:%M:%S"), **_versions()}
    write_json(run_dir / "run.json", record, default=str)

    t0 = time.time()
    proc = subprocess.Popen(lifeline.wrap(cmd), cwd=run_dir, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    last = [time.time()]
    lines: list = []
    repeats = {"not found in FOAM": 0}
    progress = _FluidProgress(case, echo and case.fluid_only)

    def pump():
        with open(run_dir / log_name, "w") as log:
            for line in proc.stdout:
                log.write(line)
                log.flush()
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

    reader = threading.Thread(target=pump, daemon=True)
    reader.start()
    stalled = False
    while proc.poll() is None:
        time.sleep(0.5)
        fluid_mtime = max((p.stat().st_mtime for p in run_dir.glob("log.scourFoam.*")),
                          default=0.0)
        quiet = time.time() - max(last[0], fluid_mtime)
        if quiet > case.run.stall_timeout_s:
            stalled = True
            os.killpg(proc.pid, signal.SIGKILL)
            break
    rc = proc.wait()
    reader.join(timeout=5)
    record.update(returncode=rc, wall_s=time.time() - t0)
    write_json(run_dir / "run.json", record, default=str)
    if rc == 0 and not stalled and case.fluid_only and case.run.fluid_ranks > 1:
        _run_tool(["reconstructPar", "-case", str(run_dir / "fluid")], run_dir,
                  run_dir / "log.reconstructPar", env)
    if rc != 0 or stalled:
        if case.fluid_only:
            raise RunError("fluid-only run failed: " + _explain_fluid_failure(
                rc, "".join(lines), run_dir, stalled))
        raise RunError("run failed: " + _explain_failure(rc, "".join(lines), run_dir, stalled))
    return record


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


def _explain_fluid_failure(rc: int, output: str, run_dir: Path, stalled: bool) -> str:
    blown = _blowup(output, run_dir)
    if blown:
        return blown.split("; ")[0] + f". Log: {run_dir}/log.scourFoam"
    if stalled:
        return f"the solver stalled (no output) and was killed; see {run_dir}/log.scourFoam"
    i = output.find("FOAM FATAL")
    detail = (" " + " ".join(output[i:i + 600].split())) if i >= 0 else ""
    return f"scourFoam exited with {rc}.{detail} Log: {run_dir}/log.scourFoam"


def _yadeimport_link() -> None:
    """`from yadeimport import *` imports YADE from a plain script (spec 6)."""
    d = BUILD / "yadeimport"
    d.mkdir(parents=True, exist_ok=True)
    link = d / "yadeimport.py"
    if not link.exists():
        link.symlink_to("/usr/bin/yade-double")   # double only: the wire is MPI_DOUBLE
