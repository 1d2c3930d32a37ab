"""Killing either side mid-run ends the other, non-zero, within 30 s, with a
message that says what happened."""
import subprocess
import sys
import time

import pytest

from conftest import ROOT
from run_control import job_process, job_processes


def _start(tmp_path):
    out = tmp_path / "run"
    p = subprocess.Popen([sys.executable, "-m", "scour", "run", "resting_bed", "--out", str(out),
                          "--set", "run.end_time_s=100", "--set", "run.write_interval_s=100"],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while time.time() - t0 < 60:
        log = out / "log.scourFoam.1"
        if log.exists() and log.read_text().count("Time = ") > 20:
            return p, out
        time.sleep(0.2)
    p.kill()
    pytest.fail("the coupled run did not start")


def _kill_job(out):
    """Stop what is left of this test's job (a failed test must not leave it running)."""
    for pid in job_processes(out):
        subprocess.run(["kill", "-9", str(pid)], capture_output=True)


@pytest.mark.parametrize("victim, pattern, who", [
    ("solver", r"^/\S*build/bin/scourFoam -case \S*/run/fluid", "fluid solver (world rank 1) died"),
    ("yade", r"^/usr/bin/python3 -u \S*run_coupled.py", "YADE (world rank 0) died"),
])
def test_killing_one_side_ends_the_other(built, tmp_path, victim, pattern, who):
    p, out = _start(tmp_path)
    subprocess.run(["kill", "-9", str(job_process(out, pattern))])
    t0 = time.time()
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        _kill_job(out)
        p.kill()
        pytest.fail(f"killing the {victim} did not end the job within 30 s")
    print(f"ended {time.time() - t0:.1f} s after the kill: {err.strip()}")
    assert p.returncode != 0
    assert who in err
    assert not job_processes(out)
