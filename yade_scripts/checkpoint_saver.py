# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A checkpoint written by a forked copy of the YADE process (run.checkpoint_in_background).

Why: on the paper bed YADE's O.save of the scene takes about 20 s (262 MB, 395,225
grains and 357,000 contacts), and the coupled run stood still for it at every write.
fork() gives a child the scene as it is at this instant (copy-on-write pages), so the
child saves exactly what a blocking O.save would have saved, while the parent goes on.

The rules the child keeps:
- it never touches MPI: os._exit() ends it, so no atexit handler or destructor of
  YADE, Python or OpenMPI runs twice;
- it writes as the blocking path does (a temporary file, then renames), so a kill
  at any moment leaves the checkpoints before it whole;
- it publishes (renames the scene, writes the counters, prunes the old ones) only
  if YADE is still its parent when the scene is written: a child of a killed run
  removes its temporary file and goes, so it never writes into a checkpoint folder a
  resume is reading. (Not PR_SET_PDEATHSIG as the ranks use: that signal follows
  the forking thread, YADE's loop thread, and a save still under way when O.run
  returned was killed with it: measured on scour-paper-tiny);
- one save at a time: the parent waits for the last child before forking the next,
  and at the run's end (wait()).
Where fork is unsafe beside MPI (InfiniBand verbs across nodes: the HCA may write into
a page the fork made copy-on-write) set run.checkpoint_in_background = false.
"""
import os
import signal
import sys
import time

from scour.core import disk_full

EXIT_OK, EXIT_FAILED, EXIT_DISK_FULL, EXIT_ORPHANED = 0, 1, 3, 4


def _private_dirty_mb():
    """This process's private dirty memory, MB: for the child, the pages the parent
    changed while it saved (copy-on-write) plus its own. None if unreadable."""
    try:
        with open("/proc/self/smaps_rollup") as fh:
            for line in fh:
                if line.startswith("Private_Dirty:"):
                    return int(line.split()[1]) / 1024.0
    except (OSError, ValueError, IndexError):
        pass
    return None


def _off_the_parents_cores():
    """Move this process to the CPUs its parent is not bound to, if there are any.
    mpiexec binds each rank to a core (on 2 cores: YADE on one, the fluid on the other),
    and a child inherits its parent's: it would take half of YADE's core. The fluid
    rank, which idles most of the time and yields while it waits
    (OMPI_MCA_mpi_yield_when_idle), leaves its core to the save. Returns the CPUs
    moved to, or None."""
    try:
        mine = os.sched_getaffinity(0)
        others = set(range(os.cpu_count() or 0)) - mine
        if others:
            os.sched_setaffinity(0, others)
            return others
    except (AttributeError, OSError):      # unknown CPUs, or not allowed: stay
        pass
    return None


class BackgroundSaver:
    """save(prepare, publish, discard, what, path): prepare() then publish() in a
    forked child; wait() reaps it."""

    def __init__(self, log):
        self.log = log
        self.pid = None
        self.what = self.path = None
        self.waited_s = 0.0        # parent time spent waiting for a child, in all

    def save(self, prepare, publish, discard, what, path):
        """In a child: prepare() (the slow part, into a temporary file), then, if YADE
        is still there, publish() (what a resume sees: renames, counters, pruning),
        else discard(). Returns at once; a save still under way is waited for first.
        None of them logs; the child says how the save went."""
        self.wait()
        sys.stdout.flush()
        sys.stderr.flush()
        parent = os.getpid()
        pid = os.fork()
        if pid == 0:                       # the child: save, say so, and go
            code = EXIT_FAILED
            t0 = time.perf_counter()
            try:
                cpus = _off_the_parents_cores()
                prepare()
                if os.getppid() != parent:
                    # YADE was killed while this was saved: a resume may be reading
                    # the checkpoints now, so nothing is renamed or pruned
                    discard()
                    code = EXIT_ORPHANED
                else:
                    publish()
                    code = EXIT_OK
                    mb = _private_dirty_mb()
                    self.log(f"{what} saved in the background in "
                             f"{time.perf_counter() - t0:.1f} s"
                             + (f" ({mb:.0f} MB copied on write)" if mb is not None else "")
                             + (f" on CPU {','.join(map(str, sorted(cpus)))}" if cpus else ""))
            except BaseException as e:     # noqa: B036  (the child must reach _exit)
                code = EXIT_DISK_FULL if disk_full.is_enospc(e) else EXIT_FAILED
                try:
                    discard()
                finally:
                    self.log(f"WARNING {what} failed in the background: {e}")
            finally:
                try:
                    sys.stdout.flush()
                    sys.stderr.flush()
                finally:
                    os._exit(code)
        self.pid, self.what, self.path = pid, what, path

    def wait(self, timeout_s=None):
        """Wait for the save under way, if any. A disk that was full raises the
        ENOSPC OSError of its file; another failure raises RuntimeError. timeout_s:
        a save still running then is killed and said (a failed run must not keep the
        fluid waiting on a saver that hangs)."""
        if self.pid is None:
            return
        pid, what, path = self.pid, self.what, self.path
        self.pid = None
        t0 = time.perf_counter()
        while True:
            try:
                done, status = os.waitpid(pid, 0 if timeout_s is None else os.WNOHANG)
            except InterruptedError:
                continue
            except ChildProcessError:      # reaped elsewhere: nothing to tell
                return
            if done:
                break
            if time.perf_counter() - t0 > timeout_s:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                self.waited_s += time.perf_counter() - t0
                raise RuntimeError(f"{what}: the background save had not finished after "
                                   f"{timeout_s:g} s and was killed")
            time.sleep(0.05)
        self.waited_s += time.perf_counter() - t0
        code = os.waitstatus_to_exitcode(status)
        if code == EXIT_OK:
            return
        if code == EXIT_DISK_FULL:
            raise disk_full.error(path)
        how = f"was killed by signal {-code}" if code < 0 else \
            "failed (its WARNING line above says why)"
        raise RuntimeError(f"{what}: the background save {how}")
