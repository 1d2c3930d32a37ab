"""A study as a SLURM job array on a real (local) SLURM: `make test-cluster`.

tools/slurm_local.sh starts Debian's slurmctld and slurmd for this host (installing
slurm-wlm if it is missing) with their state in a temporary folder; the docs' own
submission, tools/slurm/submit_sweep.sh, submits cases/studies/scour-tiny-2run as a
2-task array of `scour sweep STUDY --only-run $SLURM_ARRAY_TASK_ID` plus a collect job
(`--collect`, afterany); the test waits for both, then compares the collect job's
results.csv with a serial sweep of the same study (tests/sweep_checks.py: every column
but the wall times equal, bed profiles byte for byte). Submitted again, both tasks skip
their finished row and results.csv stays the same. The daemons are stopped after.

Not in the default suite (marker `cluster`, deselected by `make test`): it installs
packages and runs daemons as root.
"""
import os
import re
import subprocess
import time
from pathlib import Path

import pytest

from conftest import ROOT
from sweep_checks import assert_same_results, scour_env, sweep_cmd

pytestmark = pytest.mark.cluster

STUDY = "scour-tiny-2run"
SLURM_LOCAL = ROOT / "tools" / "slurm_local.sh"
SUBMIT = ROOT / "tools" / "slurm" / "submit_sweep.sh"
TIMEOUT_S = 3600          # two tiny runs; generous, the machine may be shared


@pytest.fixture
def slurm(tmp_path_factory):
    state = tmp_path_factory.mktemp("slurm")
    r = subprocess.run(["bash", str(SLURM_LOCAL), "start", str(state)], capture_output=True,
                       text=True, timeout=1800)           # may apt-get install slurm-wlm
    if r.returncode != 0:
        subprocess.run(["bash", str(SLURM_LOCAL), "stop", str(state)], timeout=300)
        pytest.fail(f"local SLURM did not start:\n{r.stdout[-3000:]}{r.stderr[-3000:]}")
    try:
        yield {"SLURM_CONF": str(state / "slurm.conf"), "state": state}
    finally:
        subprocess.run(["bash", str(SLURM_LOCAL), "stop", str(state)], timeout=300)


def _job(env, jobid) -> list:
    """scontrol's records of a job (one per array task): {JobId, ArrayTaskId, JobState,
    ExitCode, ...}. Finished jobs stay listed for MinJobAge (tools/slurm_local.sh)."""
    r = subprocess.run(["scontrol", "show", "job", "-o", str(jobid)], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return [dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
            for line in r.stdout.splitlines() if line.strip()]


def test_slurm_array_equals_a_serial_sweep(built, slurm, tmp_path):
    # `scour` on the jobs' PATH is this checkout (the installed console script may be
    # another checkout's editable install); sbatch passes this environment on
    bindir = tmp_path / "bin"
    bindir.mkdir()
    (bindir / "scour").write_text('#!/bin/sh\nexec /usr/bin/python3 -m scour "$@"\n')
    (bindir / "scour").chmod(0o755)
    env = scour_env(ROOT, SLURM_CONF=slurm["SLURM_CONF"],
                    PATH=f"{bindir}:{os.environ['PATH']}")
    jobs = tmp_path / "jobs"                 # the jobs' working folder: their slurm-*.out
    jobs.mkdir()
    out = tmp_path / "array"

    t0 = time.time()
    r = subprocess.run(["bash", str(SUBMIT), STUDY, str(out)], cwd=jobs, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    m = re.search(r"array job (\d+) \(rows 0-1\), collect job (\d+)", r.stdout)
    assert m, r.stdout
    array, collect = m.groups()

    while time.time() - t0 < TIMEOUT_S:
        q = subprocess.run(["squeue", "-h", "-j", f"{array},{collect}"], env=env,
                           capture_output=True, text=True)
        if q.returncode == 0 and not q.stdout.strip():
            break
        time.sleep(5)
    else:
        pytest.fail(f"jobs {array}, {collect} still queued or running after {TIMEOUT_S} s")
    wall_array = time.time() - t0
    logs = "\n".join(f"--- {p.name}\n{p.read_text()[-3000:]}" for p in sorted(jobs.iterdir()))
    tasks = _job(env, array)
    assert sorted(t.get("ArrayTaskId") for t in tasks) == ["0", "1"], (tasks, logs)
    for t in tasks + _job(env, collect):
        assert (t["JobState"], t["ExitCode"]) == ("COMPLETED", "0:0"), (t, logs)
        print(f"job {t['JobId']} ({t.get('JobName')}, task "
              f"{t.get('ArrayTaskId', '-')}): {t['StartTime']} -> {t['EndTime']}")
    # each task ran its own row, inside SLURM, and only that row
    for i in (0, 1):
        log = (jobs / f"slurm-scour-sweep-{array}_{i}.out").read_text()
        assert "1 runs, 0 already finished, 1 to run" in log, log
    assert "2/2 runs finished" in (jobs / f"slurm-scour-collect-{collect}.out").read_text()
    results = (out / "results.csv").read_bytes()

    # submitted again (docs: "resubmitting the array reruns only rows without
    # metrics.json"): both tasks skip their finished row, collect writes the same table
    r = subprocess.run(["bash", str(SUBMIT), STUDY, str(out)], cwd=jobs, env=env,
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    array2, collect2 = re.search(r"array job (\d+) .*, collect job (\d+)", r.stdout).groups()
    t2 = time.time()
    while time.time() - t2 < 600:
        if not subprocess.run(["squeue", "-h", "-j", f"{array2},{collect2}"], env=env,
                              capture_output=True, text=True).stdout.strip():
            break
        time.sleep(2)
    for t in _job(env, array2) + _job(env, collect2):
        assert (t["JobState"], t["ExitCode"]) == ("COMPLETED", "0:0"), t
    for i in (0, 1):
        log = (jobs / f"slurm-scour-sweep-{array2}_{i}.out").read_text()
        assert "1 runs, 1 already finished, 0 to run" in log, log
    assert (out / "results.csv").read_bytes() == results

    t1 = time.time()
    r = subprocess.run(sweep_cmd(STUDY, tmp_path / "serial"), cwd=ROOT, env=env,
                       capture_output=True, text=True, timeout=TIMEOUT_S)
    wall_serial = time.time() - t1
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    compared = assert_same_results(out, tmp_path / "serial")
    print(f"SLURM array + collect {wall_array:.0f} s, serial sweep {wall_serial:.0f} s; "
          f"{len(compared)} columns equal: {', '.join(compared)}")
