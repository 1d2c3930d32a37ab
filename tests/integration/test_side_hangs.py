"""Stopping either side mid-run (SIGSTOP: a hang, not a death) ends the job through
the stall timeout: `scour run` exits 1 with a message that names the stopped side,
and no process of the job is left, the stopped one included (scour/launch/run.py,
scour/launch/processes.py)."""
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT
from run_control import job_process, job_processes

STALL_S = 5          # the least run.stall_timeout_s allows (scour/case/sections.py)
HANG_GUARD_S = 120   # only keeps a broken watchdog from hanging the test


def _start(out):
    p = subprocess.Popen([sys.executable, "-m", "scour", "run", "resting_bed", "--out", str(out),
                          "--set", "run.end_time_s=100", "--set", "run.write_interval_s=100",
                          "--set", f"run.stall_timeout_s={STALL_S}"],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while time.time() - t0 < 60 and p.poll() is None:
        log = out / "log.scourFoam.1"
        if log.exists() and log.read_text().count("Time = ") > 20:
            return p
        time.sleep(0.2)
    p.kill()
    pytest.fail("the coupled run did not start exchanging: " + p.communicate()[1][-2000:])


@pytest.mark.parametrize("victim, pattern, side", [
    ("yade", r"^/usr/bin/python3 -u \S*run_coupled.py", "YADE (world rank 0, PID {pid})"),
    ("solver", r"^/\S*build/bin/scourFoam -case \S*/run/fluid",
     "the fluid solver (world rank 1, PID {pid})"),
])
def test_a_stopped_side_is_named_and_the_job_ends(built, tmp_path, victim, pattern, side):
    out = tmp_path / "run"
    p = _start(out)
    pid = job_process(out, pattern)
    os.kill(pid, signal.SIGSTOP)
    try:
        _, err = p.communicate(timeout=HANG_GUARD_S)
    except subprocess.TimeoutExpired:
        err = None
    # a stopped process ignores SIGTERM until continued: the watchdog must SIGKILL it
    t0 = time.time()
    left = job_processes(out)
    while left and time.time() - t0 < 5:
        time.sleep(0.1)
        left = job_processes(out)
    for q in left:                       # a failed test must not leave a stopped job behind
        os.kill(q, signal.SIGKILL)
    if err is None:
        p.kill()
        pytest.fail(f"the stall timeout did not end the job {HANG_GUARD_S} s after "
                    f"stopping the {victim}")
    print(err.strip())
    assert p.returncode == 1, err            # a RunError
    assert not left, left
    assert "stalled" in err, err
    assert err.count("was stopped") == 1, err
    assert f"{side.format(pid=pid)} was stopped (process state T" in err, err
    log = out / ("log.yade" if victim == "yade" else "log.scourFoam.1")
    assert f"look at {log}" in err, err
