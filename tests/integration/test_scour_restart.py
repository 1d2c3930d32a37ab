"""Checkpoint and restart of a coupled sand-bed run (cases/scour-tiny).

A run killed with SIGKILL after its first checkpoint and resumed with
`scour run --resume` must end with the bed of an uninterrupted run. The
tolerance, 0.05 d50 on every bed column, is a third of the bed surface's own
column-to-column roughness (0.16 d50, docs/scour.md): the restart is exact up
to the fluid fields' 17 written digits, so only round-off can separate the runs.
"""
import json
import os
import signal
import subprocess
import time

import numpy as np
import pytest

from conftest import ROOT
from run_control import live_processes_of as _live_processes_of
from run_control import scour as _scour
from run_control import z_bed as _z_bed
from scour.launch import resume as run_mod

OVERRIDES = ["--set", "run.end_time_s=0.2", "--set", "run.write_interval_s=0.05"]


# "release at the checkpoint": the spin-up ends on the checkpoint's iteration. The
# checkpoint is written first in that iteration, with the bed still held; a resume
# from it once skipped the release and left the whole bed held for good
@pytest.mark.parametrize("spinup", [[], ["--set", "scene.spinup_time_s=0.05"]],
                         ids=["release-before-checkpoint", "release-at-checkpoint"])
def test_killed_and_resumed_run_ends_with_the_uninterrupted_bed(built, tmp_path, spinup):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    overrides = OVERRIDES + spinup
    ref, cut = tmp_path / "uninterrupted", tmp_path / "killed"
    subprocess.run(_scour("run", "scour-tiny", "--out", str(ref), *overrides), check=True,
                   cwd=ROOT, env=env, capture_output=True)

    proc = subprocess.Popen(_scour("run", "scour-tiny", "--out", str(cut), *overrides),
                            cwd=ROOT, env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    # both sides whole at 0.05 s: the DEM checkpoint and the fluid's marker
    # (a kill during the fluid's write would send the resume back to t = 0)
    ck = cut / "yade" / "checkpoints" / "0.05.json"
    done = cut / "fluid" / "0.05" / run_mod.FLUID_WRITE_MARKER
    t0 = time.time()
    while not (ck.exists() and done.exists()) and proc.poll() is None \
            and time.time() - t0 < 300:
        time.sleep(0.05)
    assert ck.exists(), "no checkpoint was written"
    assert done.exists(), "the fluid did not finish writing 0.05 s"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (cut / "metrics.json").exists(), "the run ended before it was killed"
    # the coupled job dies with the CLI: an orphan would write on into the run
    # directory while it is resumed (scour/lifeline.py)
    t0 = time.time()
    while _live_processes_of(cut) and time.time() - t0 < 1:
        time.sleep(0.1)
    assert not _live_processes_of(cut), _live_processes_of(cut)

    r = subprocess.run(_scour("run", "--resume", str(cut)), cwd=ROOT, env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "resuming" in r.stdout

    d50 = 3.0e-3
    za, zb = _z_bed(ref), _z_bed(cut)
    assert za.shape == zb.shape
    assert np.nanmax(np.abs(za - zb)) <= 0.05 * d50, np.nanmax(np.abs(za - zb)) / d50
    ma = json.loads((ref / "metrics.json").read_text())
    mb = json.loads((cut / "metrics.json").read_text())
    assert ma["grains_in_bed"] == mb["grains_in_bed"]
    assert mb["grains_lost"] == 0
    assert mb["grains_initial"] == mb["grains_in_bed"] + mb["grains_removed"]
