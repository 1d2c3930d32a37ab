"""A user's script on the library (yade_scripts/scour_yade.py, issue 18 part 4).

yade_scripts/examples/bed_with_fines.py builds scour-tiny's sand bed and pile through
the library, as `scour run` does, and adds its own twist: 128 fines of d50 / 2 on a
lattice one d50 above the bed top, upstream of the pile. Against `scour fluid-case
scour-tiny` for 0.2 s the current must carry every fine downstream as it settles onto
(and into) the coarse bed; the library's recorder must make the run one that `scour
export-bed` and `scour bench profile` read, and its checkpoints one that `scour yade
--resume` continues to the bed of the uninterrupted run. About 25 s.
"""
import json
import shutil

import numpy as np
import pytest

from conftest import ROOT
from run_control import run as _scour
from scour.launch.resume import drop_beyond

EXAMPLE = ROOT / "yade_scripts" / "examples" / "bed_with_fines.py"
D50 = 3.0e-3      # cases/scour-tiny


@pytest.fixture(scope="module")
def fines_run(built, tmp_path_factory):
    base = tmp_path_factory.mktemp("library")
    fluid, run = base / "tiny-fluid", base / "fines"
    r = _scour("fluid-case", "scour-tiny", "--out", str(fluid), "--set", "run.end_time_s=0.2")
    assert r.returncode == 0, r.stdout + r.stderr
    r = _scour("yade", str(EXAMPLE), "--fluid", str(fluid), "--out", str(run))
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return run


def test_fines_are_carried_downstream_and_settle_into_the_bed(fines_run):
    f = json.loads((fines_run / "yade" / "fines.json").read_text())
    assert f["in_scene"] == f["fines"] == 128
    T, r_f = f["bed_top_m"], 0.25 * D50
    # the current (0.165 m/s) carries every fine downstream while it falls and rolls
    # (measured: 11.6 mm on average, the least 4.2 mm)
    assert f["min_dx_m"] > 0.0, f
    assert f["mean_dx_m"] > 0.5 * D50, f
    # they fell from one d50 above the bed top and sit in its rough surface, between
    # the top grains (measured: mean centre 1.9 mm under the nominal top)
    assert f["max_z_m"] < f["z_start_m"] - r_f, f
    assert T - D50 < f["mean_z_m"] < T + r_f, f
    bal = f["grain_balance"]
    assert bal["balanced"] and bal["grains_lost"] == 0, bal


def test_export_bed_and_profile_read_the_script_run(fines_run):
    r = _scour("export-bed", str(fines_run))
    assert r.returncode == 0, r.stdout + r.stderr
    for name in ("z_bed_0.2.csv", "profiles_0.2.csv", "metrics_bed.json", "bed_0.2.vts"):
        assert (fines_run / "bed" / name).exists(), name
    m = json.loads((fines_run / "bed" / "metrics_bed.json").read_text())
    assert 0.0 <= m["max_scour_depth_m"] < D50, m      # 0.2 s of clear-water scour
    r = _scour("bench", "profile", str(fines_run))
    assert r.returncode == 0, r.stdout + r.stderr
    p = json.loads((fines_run / "profile.json").read_text())
    assert p.get("fluid_only") is not True and p["share_dem"] > 0.0, p


def test_yade_resume_continues_the_script_run(fines_run, tmp_path):
    cut = tmp_path / "cut"
    shutil.copytree(fines_run, cut)
    # as if killed after both sides wrote 0.15 s
    drop_beyond(cut, 0.15)
    for name in ("fines.json", "grain_balance.json", "timing.json"):
        (cut / "yade" / name).unlink()
    r = _scour("yade", "--resume", str(cut))
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert "resuming" in r.stdout and (cut / "log.yade.resume-0.15").exists()
    a = np.genfromtxt(fines_run / "yade" / "grains" / "0.2.csv", delimiter=",", names=True)
    b = np.genfromtxt(cut / "yade" / "grains" / "0.2.csv", delimiter=",", names=True)
    assert np.array_equal(a["id"], b["id"])
    # the same run but for round-off, which the grains' contacts amplify (measured:
    # at most 4e-6 m = 0.0013 d50; tests/integration/test_scour_restart.py allows 0.05 d50
    # on the bed surface)
    for k in ("x_m", "y_m", "z_m"):
        assert np.max(np.abs(a[k] - b[k])) < 0.02 * D50, (k, np.max(np.abs(a[k] - b[k])))
    r = _scour("yade", "--resume", str(cut), str(EXAMPLE))
    assert r.returncode == 2 and "takes the run folder alone" in r.stderr, r.stderr
