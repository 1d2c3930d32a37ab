"""Killing either side mid-run ends the other, non-zero, within 30 s, with a
message that says what happened."""
import re
import subprocess
import sys
import time

import pytest

from conftest import ROOT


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


def _descendants(pid):
    out, todo = [], [pid]
    while todo:
        r = subprocess.run(["pgrep", "-P", str(todo.pop())], capture_output=True, text=True)
        kids = [int(x) for x in r.stdout.split()]
        out += kids
        todo += kids
    return out


def _pid(pattern, root):
    """The process of this test's own job matching pattern. A machine-wide
    pgrep -f would also find other users' coupled runs on a shared machine."""
    rx = re.compile(pattern)
    for pid in _descendants(root):
        try:
            cmd = open(f"/proc/{pid}/cmdline").read().replace("\0", " ").strip()
        except OSError:
            continue
        if rx.search(cmd):
            return pid
    pytest.fail(f"no process of this job matches {pattern}")


def _kill_job(root):
    """Stop what is left of this test's job (its mpiexec runs in a session of its own)."""
    for pid in reversed(_descendants(root)):
        subprocess.run(["kill", "-9", str(pid)], capture_output=True)


@pytest.mark.parametrize("victim, pattern, who", [
    ("solver", r"^/\S*build/bin/scourFoam -case \S*/run/fluid", "fluid solver (world rank 1) died"),
    ("yade", r"^/usr/bin/python3 -u \S*run_coupled.py", "YADE (world rank 0) died"),
])
def test_killing_one_side_ends_the_other(built, tmp_path, victim, pattern, who):
    p, out = _start(tmp_path)
    subprocess.run(["kill", "-9", str(_pid(pattern, p.pid))])
    t0 = time.time()
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        _kill_job(p.pid)
        p.kill()
        pytest.fail(f"killing the {victim} did not end the job within 30 s")
    print(f"ended {time.time() - t0:.1f} s after the kill: {err.strip()}")
    assert p.returncode != 0
    assert who in err
    assert not subprocess.run(["pgrep", "-f", str(out)], capture_output=True).stdout
