# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A run's processes die with the process that started them (Linux).

Killing `scour run` (SIGKILL, an out-of-memory kill, a closed terminal) must not
leave its coupled job running: mpiexec is started in a session of its own, and
OpenMPI puts each rank into a process group of its own, so neither goes down with
the CLI's process group. An orphaned job kept writing fluid times and DEM
checkpoints into the run directory while `scour run --resume` restarted it, and
the two runs overwrote each other. PR_SET_PDEATHSIG makes the kernel send SIGKILL
to a child the moment its parent dies: the CLI -> mpiexec link by `setpriv`
(util-linux, essential in Debian), the mpiexec -> rank links from inside the
ranks (yade_scripts/run_coupled.py, foam_coupling/run_fluid_rank.sh).
"""
import ctypes
import os
import shutil
import signal

PR_SET_PDEATHSIG = 1


def wrap(cmd: list) -> list:
    """cmd, started so that it is killed when the calling process dies."""
    setpriv = shutil.which("setpriv")
    return [setpriv, "--pdeathsig", "KILL", "--", *cmd] if setpriv else list(cmd)


def die_with_parent() -> bool:
    """Ask for SIGKILL when this process's parent dies; True if in force.

    A parent that died before the request leaves us orphaned already: then we
    end now rather than run on unwatched."""
    parent = os.getppid()
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) != 0:
            return False
    except (OSError, AttributeError):
        return False
    if os.getppid() != parent:
        os.kill(os.getpid(), signal.SIGKILL)
    return True
