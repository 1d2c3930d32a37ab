"""Starting, killing and checking coupled scour runs from the tests (tests/ is on
sys.path, as for conftest): the restart, soak and disk-full tests share these."""
import contextlib
import json
import os
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ROOT

D50 = 3.0e-3          # cases/scour-tiny


def scour(*args):
    return [sys.executable, "-m", "scour", *args]


def env():
    # faulthandler: the CLI died of SIGSEGV twice in ~30 disk-full runs (libc free(),
    # not reproduced since); a traceback in the test's output would say where
    return dict(os.environ, PYTHONPATH=str(ROOT), PYTHONFAULTHANDLER="1")


def start(*args, **kw):
    """`scour ARGS` in a session of its own (killpg reaches the CLI, the job dies
    with it: scour/core/lifeline.py)."""
    kw.setdefault("stdout", subprocess.DEVNULL)
    kw.setdefault("stderr", subprocess.DEVNULL)
    return subprocess.Popen(scour(*args), cwd=ROOT, env=env(), start_new_session=True, **kw)


def run(*args, timeout=900):
    return subprocess.run(scour(*args), cwd=ROOT, env=env(), capture_output=True, text=True,
                          timeout=timeout)


def z_bed(run_dir, t="0.2"):
    a = np.genfromtxt(run_dir / "bed" / f"z_bed_{t}.csv", delimiter=",", names=True)
    return a["z_bed_m"]


def metrics(run_dir):
    return json.loads((run_dir / "metrics.json").read_text())


def job_processes(run_dir):
    """{PID: (state, command line)} of the live (not zombie) processes of the job in
    run_dir: its path in their command line (the CLI, mpiexec, the fluid ranks) or in
    their SCOUR_RUN_DIR (the YADE rank, whose command line does not name it)."""
    mark = f"SCOUR_RUN_DIR={run_dir}".encode()
    out = {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmd = open(f"/proc/{pid}/cmdline", "rb").read().replace(b"\0", b" ").decode()
            state = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]
            environ = open(f"/proc/{pid}/environ", "rb").read().split(b"\0")
        except OSError:
            continue
        if state != "Z" and (str(run_dir) in cmd or mark in environ):
            out[int(pid)] = (state, cmd)
    return out


def job_process(run_dir, pattern):
    """The one live process of the job in run_dir whose command line matches the regex
    pattern. Never a machine-wide pgrep -f: on a shared machine its first match can be
    another suite's coupled run (that is how test_exchange_modes once failed, killed
    by test_side_dies of a suite beside it: tests/unit/test_process_hygiene.py)."""
    rx = re.compile(pattern)
    found = [pid for pid, (_, cmd) in job_processes(run_dir).items() if rx.search(cmd)]
    if len(found) != 1:
        pytest.fail(f"{len(found)} processes of the job in {run_dir} match {pattern}")
    return found[0]


def live_processes_of(run_dir):
    """Command lines of the live processes of the job in run_dir (job_processes)."""
    return [cmd for _, cmd in job_processes(run_dir).values()]


def kill(proc, run_dir, wait_s=10.0):
    """SIGKILL the CLI's session; returns the processes of the job still alive
    wait_s later (none expected: an orphan would write into the resumed run)."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()
    t0 = time.time()
    while live_processes_of(run_dir) and time.time() - t0 < wait_s:
        time.sleep(0.1)
    return live_processes_of(run_dir)


def assert_same_bed(ref, cut, t="0.2"):
    """The bed of cut within 0.05 d50 of ref on every column, its grains all
    accounted for (tests/integration/test_scour_restart.py says why 0.05 d50)."""
    za, zb = z_bed(ref, t), z_bed(cut, t)
    assert za.shape == zb.shape
    assert np.nanmax(np.abs(za - zb)) <= 0.05 * D50, np.nanmax(np.abs(za - zb)) / D50
    assert_balanced(cut, metrics(ref)["grains_in_bed"])


def assert_balanced(run_dir, in_bed=None):
    m = metrics(run_dir)
    if in_bed is not None:
        assert m["grains_in_bed"] == in_bed
    assert m["grains_lost"] == 0
    assert m["grains_initial"] == m["grains_in_bed"] + m["grains_removed"]


@contextlib.contextmanager
def small_tmpfs(path, size_mb):
    """A tmpfs of size_mb mounted on path for the test's time; skips the test
    without root (mount) or where mounting is refused (an unprivileged container)."""
    if os.geteuid() != 0:
        pytest.skip("needs root: mounts a small tmpfs to fill up")
    path.mkdir(parents=True, exist_ok=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_mb}m", "tmpfs", str(path)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs on {path}: {r.stderr.strip()}")
    try:
        yield path
    finally:
        # lazy: a process the test failed to end must not keep the mount forever
        subprocess.run(["umount", "-l", str(path)], capture_output=True)


def resize(path, size_bytes):
    """Remount the tmpfs on path at size_bytes; False if it holds more than that."""
    r = subprocess.run(["mount", "-o", f"remount,size={size_bytes // 1024}k", str(path)],
                       capture_output=True, text=True)
    return r.returncode == 0


def shrink(path, leave_bytes):
    """Shrink the tmpfs on path to what it holds plus leave_bytes, as in one step: a
    filler file that no longer fits while the run writes would fill the disk for a
    moment and free it again (a full disk nobody can see afterwards)."""
    for _ in range(50):
        st = os.statvfs(path)
        used = (st.f_blocks - st.f_bfree) * st.f_frsize
        if resize(path, used + leave_bytes + 1023):
            return
    raise RuntimeError(f"could not shrink {path} to {leave_bytes} bytes free")
