"""`scour sweep` with real coupled runs (cases/scour-tiny, 0.1-0.2 s each).

1. Two runs; the sweep's process group is killed with SIGKILL once the first run has
   its metrics.json and the second its first checkpoint; the sweep started again must
   leave the first run alone (same metrics.json, one attempt), resume the second from
   its checkpoint, and aggregate both (results.csv, bed profiles, plots).
2. A run that fails records its error in its row and does not stop the sweep.
3. Two runs at a time (--concurrency 2) give the results of one at a time.
(The same study as a SLURM job array: tests/cluster/, `make test-cluster`.)
"""
import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT
from figure_checks import TAB_BLUE, assert_figure_png
from sweep_checks import assert_same_results, scour_env, sweep_cmd

STUDY = """
[study]
base = "scour-tiny"
max_runs = 2
[set]
"run.end_time_s" = {end}
"run.write_interval_s" = 0.05
[vary]
"flow.mean_velocity_m_s" = [0.12, 0.16]
"""


def _sweep(study, out, **kw):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return [sys.executable, "-m", "scour", "sweep", str(study), "--out", str(out)], \
        dict(cwd=ROOT, env=env, **kw)


def _rows(out):
    with open(out / "results.csv") as f:
        return list(csv.DictReader(f))


def _leftovers(path):
    """PIDs of live processes (ours: the mpiexec of a killed run) naming path."""
    key, pids = str(path).encode(), []
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                if key in (p / "cmdline").read_bytes():
                    pids.append(int(p.name))
            except OSError:
                pass
    return pids


def _wait_for(cond, proc, timeout_s=300):
    t0 = time.time()
    while not cond() and proc.poll() is None and time.time() - t0 < timeout_s:
        time.sleep(0.05)
    return cond()


def test_killed_sweep_restarts_only_unfinished_runs(built, tmp_path):
    study = tmp_path / "study.toml"
    study.write_text(STUDY.format(end=0.2))
    out = tmp_path / "sweep"
    r0 = out / "runs" / "r000-flow.mean_velocity_m_s=0.12"
    r1 = out / "runs" / "r001-flow.mean_velocity_m_s=0.16"
    cmd, kw = _sweep(study, out)
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True, **kw)
    try:
        assert _wait_for(lambda: (r0 / "metrics.json").exists(), proc), "run 0 did not finish"
        assert _wait_for(lambda: (r1 / "yade" / "checkpoints" / "0.05.json").exists(), proc), \
            "run 1 wrote no checkpoint"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)       # the sweep and the runs in its group
        proc.wait()
    assert not (r1 / "metrics.json").exists(), "run 1 ended before the kill"
    m0_mtime = (r0 / "metrics.json").stat().st_mtime_ns
    st0 = json.loads((r0 / "sweep_status.json").read_text())
    assert st0["status"] == "finished" and st0["attempts"] == 1

    t0 = time.time()
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    wall = time.time() - t0
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "1 already finished, 1 to run" in r.stdout
    # run 0 untouched, run 1 resumed from its checkpoint
    assert (r0 / "metrics.json").stat().st_mtime_ns == m0_mtime
    assert json.loads((r0 / "sweep_status.json").read_text())["attempts"] == 1
    st1 = json.loads((r1 / "sweep_status.json").read_text())
    assert st1["status"] == "finished" and st1["attempts"] == 2 and st1["mode"] == "resumable"
    assert "resuming" in (r1 / "sweep.log").read_text()
    for d in (r0, r1):
        assert json.loads((d / "study_params.json").read_text())["params"]
    print(f"restart wall {wall:.1f} s")

    rows = _rows(out)
    assert [x["run_id"] for x in rows] == [r0.name, r1.name]
    for x in rows:
        assert x["status"] == "finished" and not x["error"]
        assert float(x["simulated_s"]) == pytest.approx(0.2)
        assert float(x["scour_depth_end_m"]) > 0 and float(x["wall_s"]) > 0
        assert float(x["Re_D"]) == pytest.approx(float(x["flow.mean_velocity_m_s"]) * 0.02 / 1e-6)
    with open(out / "bed_profiles.csv") as f:
        prof = list(csv.DictReader(f))
    assert set(prof[0]) == {"run_id", "flow.mean_velocity_m_s", "x_m", "y_m", "z_bed_m", "dz_m"}
    n = sum(1 for p in prof if p["run_id"] == r0.name)
    assert n > 50 and len(prof) == 2 * n
    import pyvista as pv
    mb = pv.read(str(out / "bed_profiles.vtm"))
    assert mb.n_blocks == 2 and mb[0].n_points == n
    # scour/study/aggregate.py plot_vs: 11.5 x 5 in at 120 dpi, the one group in C0
    assert_figure_png(out / "plots" / "scour_vs_flow.mean_velocity_m_s.png", (11.5, 5), 120,
                      colours=(TAB_BLUE,))
    assert not _leftovers(tmp_path)


def test_failed_run_records_its_error_and_the_sweep_goes_on(built, tmp_path, capsys):
    from scour.study import spec, sweep
    from scour.study import aggregate as study_pp
    study = tmp_path / "study.toml"
    study.write_text(STUDY.format(end=0.1))
    st = spec.load_study(study)
    # a value only the run's own loader sees (the sweep checked the others): the child
    # refuses it, as a run that crashes would fail
    st.runs[0].overrides.append("grains.diameter_m=-0.001")
    out = tmp_path / "sweep"
    status = sweep.run_sweep(st, out, progress_s=5.0)
    assert status == {st.runs[0].run_id: "failed", st.runs[1].run_id: "finished"}
    res = study_pp.aggregate(st, out)
    rows = {r["run_id"]: r for r in res["rows"]}
    bad = rows[st.runs[0].run_id]
    assert bad["status"] == "failed"
    assert "grains.diameter_m = -0.001 m is outside the allowed range" in bad["error"]
    assert rows[st.runs[1].run_id]["status"] == "finished"
    csv_rows = _rows(out)
    assert csv_rows[0]["status"] == "failed" and "grains.diameter_m" in csv_rows[0]["error"]
    assert csv_rows[1]["status"] == "finished" and float(csv_rows[1]["scour_depth_end_m"]) > 0
    printed = capsys.readouterr().out
    assert "FAILED r000" in printed and "1 failed" in printed


def _stamp(rdir, key):
    return time.mktime(time.strptime(
        json.loads((rdir / "sweep_status.json").read_text())[key], "%Y-%m-%dT%H:%M:%S"))


def test_two_runs_at_a_time_give_the_serial_results(built, tmp_path):
    """cases/studies/scour-tiny-2run (0.1 s each) one at a time, then two at a time.
    Each tiny run wants 2 cores (1 fluid rank + YADE), so on a 2-core machine the sweep
    would clamp --concurrency 2 to 1: SCOUR_SWEEP_CORES=4 lets it oversubscribe."""
    walls = {}
    for name, args, extra in (("serial", (), {}),
                              ("conc2", ("--concurrency", "2"), {"SCOUR_SWEEP_CORES": "4"})):
        t0 = time.time()
        r = subprocess.run(sweep_cmd("scour-tiny-2run", tmp_path / name, *args), cwd=ROOT,
                           env=scour_env(ROOT, **extra), capture_output=True, text=True,
                           timeout=1200)
        walls[name] = time.time() - t0
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        assert f"{args[1] if args else 1} at a time" in r.stdout, r.stdout[-2000:]
    runs = sorted((tmp_path / "conc2" / "runs").iterdir())
    assert len(runs) == 2
    # the two runs did overlap: each started before the other ended
    assert _stamp(runs[1], "started") < _stamp(runs[0], "ended")
    assert _stamp(runs[0], "started") < _stamp(runs[1], "ended")
    compared = assert_same_results(tmp_path / "serial", tmp_path / "conc2")
    print(f"serial {walls['serial']:.0f} s, two at a time {walls['conc2']:.0f} s; "
          f"{len(compared)} columns equal")
    assert not _leftovers(tmp_path)
