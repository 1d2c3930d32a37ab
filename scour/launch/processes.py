# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The processes of a running job, read from /proc: who they are, their state, and
their end.

A job's tree (Linux, OpenMPI 4): `scour run` -> mpiexec (setpriv execs it, so the
Popen's PID is mpiexec's) -> the YADE rank (`/usr/bin/python3 -u .../run_coupled.py`)
and the fluid ranks (`bash run_fluid_rank.sh`, which execs setpriv, which execs
`scourFoam`). A fluid-only run with one rank is the solver alone. OpenMPI puts
each rank into a process group of its own, so killing mpiexec's group does not
reach the ranks; they go by PR_SET_PDEATHSIG when mpiexec dies (core/lifeline.py),
and kill() below sends them SIGKILL by name as well. SIGKILL is the one signal that
ends a stopped process (state T) without continuing it: a SIGTERM waits in its queue.
"""
from __future__ import annotations

import os
import signal
import time
from dataclasses import dataclass
from pathlib import Path

FLUID_SOLVERS = ("scourFoam", "scourFluidFoam")
MPIEXEC = ("mpiexec", "mpirun", "orterun", "prterun")
STATES = {"R": "running", "S": "sleeping", "D": "in an uninterruptible wait",
          "T": "stopped", "t": "stopped by a tracer", "Z": "a zombie", "X": "dead"}


@dataclass(frozen=True)
class Proc:
    pid: int
    start: int          # start time in clock ticks since boot: tells a reused PID apart
    state: str          # /proc/<pid>/stat's state letter
    role: str           # "yade", "fluid", "mpiexec" or "other"
    rank: int | None    # OMPI_COMM_WORLD_RANK, None outside MPI
    cmd: str

    @property
    def stopped(self) -> bool:
        return self.state in ("T", "t")

    @property
    def state_words(self) -> str:
        return STATES.get(self.state, f"state {self.state}")


def _stat(pid: int):
    """(state, parent PID, start time) of pid; None if it is gone."""
    try:
        rest = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    return rest[0], int(rest[1]), int(rest[19])


def _role(argv: list) -> str:
    names = [os.path.basename(a) for a in argv]
    if any(n in FLUID_SOLVERS or n == "run_fluid_rank.sh" for n in names):
        return "fluid"
    if "run_coupled.py" in names:
        return "yade"
    if names and names[0] in MPIEXEC:
        return "mpiexec"
    return "other"


def _rank(pid: int):
    try:
        env = Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
    except OSError:
        return None
    for kv in env:
        if kv.startswith(b"OMPI_COMM_WORLD_RANK="):
            return int(kv.split(b"=", 1)[1])
    return None


def of_job(root: int) -> list:
    """root and every process below it, parents before children."""
    children: dict = {}
    for name in os.listdir("/proc"):
        if name.isdigit():
            st = _stat(int(name))
            if st:
                children.setdefault(st[1], []).append(int(name))
    out, todo = [], [root]
    while todo:
        pid = todo.pop(0)
        st = _stat(pid)
        if st is None:
            continue
        try:
            argv = Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
        except OSError:
            continue
        argv = argv.rstrip("\0").split("\0")
        out.append(Proc(pid, st[2], st[0], _role(argv), _rank(pid), " ".join(argv)))
        todo += sorted(children.get(pid, []))
    return out


def alive(procs: list) -> list:
    """Those of procs still there (not zombies), by PID and start time."""
    left = []
    for p in procs:
        st = _stat(p.pid)
        if st and st[2] == p.start and st[0] not in ("Z", "X"):
            left.append(p)
    return left


def kill(procs: list, wait_s: float = 5.0) -> list:
    """SIGKILL each of procs that is still the same process, children first; wait up to
    wait_s for them to go. Returns those still alive then."""
    for p in reversed(alive(procs)):
        try:
            os.kill(p.pid, signal.SIGKILL)
        except OSError:
            pass
    t0 = time.time()
    while alive(procs) and time.time() - t0 < wait_s:
        time.sleep(0.05)
    return alive(procs)
