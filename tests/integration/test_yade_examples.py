"""YADE's own FoamCoupling example, written by YADE's authors, runs unchanged from its
installed path against scourFoam (issue 18): example_icoFoamYade/scriptYade.py, shipped
by Debian's yade package (tools/install_system.sh installs it), through `scour yade
SCRIPT --fluid yade-example-icofoam` at K = 1 and K = 2.

Its scene: 1000 grains of 1.5 mm at rest, no gravity, in a 0.1 m periodic cell between
two facet walls at y = 0 and 0.1 m; the fluid (cases/yade-example-icofoam, from the
example's own OpenFOAM case) is the same cube, cyclic in x and z, its y walls sliding
at -0.05 and +0.05 m/s. Without the fluid no grain would move. With it, the grains in
the cells next to each wall are dragged along with that wall (the shear has not yet
diffused further: the wall layer is sqrt(nu t) = 1.6 mm at 0.025 s), the bulk stays
at rest, and the two rank counts agree.
"""
import csv
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

EXAMPLE = Path("/usr/share/doc/yade/examples/openfoam/example_icoFoamYade/scriptYade.py")
WALL_SPEED = 0.05          # ex/0/U: y0 (-0.05 0 0), y1 (0.05 0 0)
CELL = 0.005               # ex/system/blockMeshDict: 0.1 m over 20 cells

pytestmark = pytest.mark.skipif(
    not EXAMPLE.is_file(),
    reason=f"{EXAMPLE} is absent: it comes with Debian's yade package (installed by "
           f"tools/install_system.sh); an image that drops /usr/share/doc lacks it")


def _wall_layers(run_dir):
    """Mean vx of the grains within one cell of y = 0, in the bulk, and within one cell
    of y = 0.1 m, at the fluid's write time 0.025 s (the particles' record)."""
    rows = list(csv.DictReader(open(run_dir / "fluid/postProcessing/particles/0.025.csv")))
    band = {"low": [], "bulk": [], "high": []}
    for r in rows:
        y, vx = float(r["y_m"]), float(r["vx_m_s"])
        key = "low" if y < CELL else "high" if y > 0.1 - CELL else (
            "bulk" if 2 * CELL < y < 0.1 - 2 * CELL else None)
        if key:
            band[key].append(vx)
    return len(rows), {k: statistics.mean(v) for k, v in band.items()}


@pytest.mark.parametrize("K", [1, 2])
def test_yade_icofoam_example_runs_unchanged_and_feels_the_shear(built, tmp_path, K):
    out = tmp_path / f"k{K}"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "scour", "yade", str(EXAMPLE), "--fluid",
                        "yade-example-icofoam", "--fluid-ranks", str(K), "--out", str(out),
                        "--set", "run.stall_timeout_s=60"],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    rec = json.loads((out / "run.json").read_text())
    assert rec["returncode"] == 0 and rec["yade_script"][1] == str(EXAMPLE)
    log = (out / "log.yade").read_text()
    # the script's own check at iteration 4000 (no grain faster than the walls) ran
    assert "YADE-ITER = 4000" in log
    # its VTKRecorder wrote into yadep/, which the guard made in the run folder
    assert (out / "yadep" / "3d-vtk-spheres.4000.vtu").is_file()
    # its GlobalStiffnessTimeStepper sets O.dt: YADE's clock drifts from the fluid's,
    # which scour yade says (the run is still the example's)
    assert "the clocks drift apart" in r.stdout
    n, v = _wall_layers(out)
    assert n > 900, n                  # makeCloud's 1000 grains, all coupled
    # dragged along with their wall, slower than it; the bulk untouched
    assert 0.1 * WALL_SPEED < v["high"] < WALL_SPEED, v
    assert -WALL_SPEED < v["low"] < -0.1 * WALL_SPEED, v
    assert v["high"] == pytest.approx(-v["low"], rel=0.05), v
    assert abs(v["bulk"]) < 1e-3 * WALL_SPEED, v


def test_a_periodic_cell_the_fluid_does_not_match_is_refused_in_one_line(built, tmp_path):
    # the same example against a fluid box twice as long in z as its cell
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "scour", "yade", str(EXAMPLE), "--fluid",
                        "yade-example-icofoam", "--out", str(tmp_path / "run"), "--set",
                        "domain.max_m=[0.1, 0.1, 0.2]", "--set", "domain.cells=[20, 20, 40]",
                        "--set", "run.stall_timeout_s=20"],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 1, r.stdout[-2000:] + r.stderr[-2000:]
    msg = r.stderr.strip().splitlines()[-1]
    assert "Traceback" not in r.stderr, r.stderr
    assert "scriptYade.py is refused: O.periodic = True: the cell spans z = [0, 0.1] m" in msg
    assert "domain.max_m[2] = 0.1" in msg, msg
