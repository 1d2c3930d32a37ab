"""Structures the fluid sees too (issue 18, part 5): the square pier and the tandem piles
of cases/script-pier and cases/script-tandem through blockMesh and checkMesh, and
yade_scripts/examples/tandem_piles.py (a plain FoamCoupling script, facet-cylinder piles
where the fluid mesh has its two piles) coupled through `scour yade`, about 30 s.

Physical check: the beads let go in the first pile's wake move at about half the speed
of those beside it, and the fluid's last U on the centreline between the piles is about
half of the U beside them (read with postproc.pile_flow's reader)."""
import math
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT
from scour.case import pile_mesh as mp
from scour import case as case_mod

EXAMPLE = ROOT / "yade_scripts" / "examples" / "tandem_piles.py"


def _scour(*args):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "scour", *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("name", ["script-pier", "script-tandem"])
def test_fluid_cases_mesh_and_check(built, tmp_path, name):
    out = tmp_path / name
    r = _scour("fluid-case", name, "--out", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    from scour.launch.environment import foam_env
    chk = subprocess.run(["checkMesh", "-case", str(out)], env=foam_env(), capture_output=True,
                         text=True, timeout=120).stdout
    assert "Mesh OK." in chk, chk[-3000:]
    case = case_mod.load(ROOT / "cases" / name)
    assert int(re.search(r"^\s*cells:\s+(\d+)", chk, re.M).group(1)) == case.n_cells
    assert float(re.search(r"non-orthogonality Max: ([\d.eE+-]+)", chk).group(1)) < 45.0
    pm = case.pile_mesh()
    vol = float(re.search(r"Total volume = (\d+\.?\d*(?:e[+-]?\d+)?)", chk).group(1))
    box = pm.L_m * pm.W_m * pm.H_m
    if pm.shape == "square":     # straight edges: the pier is cut out exactly
        assert vol == pytest.approx(box - pm.count * pm.D_m ** 2 * pm.H_m, rel=1e-9)
    else:                        # the arcs' faces: the 16-gon inscribed in each circle
        gon = 0.5 * pm.n_perimeter * pm.R_m ** 2 * math.sin(2 * math.pi / pm.n_perimeter)
        assert vol == pytest.approx(box - pm.count * gon * pm.H_m, rel=1e-6)


def test_tandem_piles_example_beads_are_slow_in_the_first_piles_wake(built, tmp_path):
    out = tmp_path / "tandem"
    r = _scour("yade", str(EXAMPLE), "--fluid", "script-tandem", "--out", str(out))
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    log = (out / "log.yade").read_text()
    vx = {m.group(1): (int(m.group(2)), float(m.group(3))) for m in re.finditer(
        r"\[example\] t = 0\.6 s \(0\.2 s free\), (\w[\w ]*) \(.*?\): (\d+) beads, "
        r"mean vx ([0-9.e+-]+) m/s", log)}
    assert set(vx) == {"wake", "shear layer", "beside"}, log[-2000:]
    assert vx["wake"][0] == 120 and vx["beside"][0] == 120
    # beside the piles the beads have taken up about the current (0.1 m/s); in the
    # first pile's wake they move at about half of it
    assert 0.08 < vx["beside"][1] < 0.12, vx
    assert 0.2 < vx["wake"][1] / vx["beside"][1] < 0.7, vx
    assert vx["wake"][1] < vx["shear layer"][1] < vx["beside"][1], vx

    from postproc.pile_flow import latest_reader, sample_points
    mesh = latest_reader(out / "fluid").read()["internalMesh"]
    yc, H = 0.06, 0.05
    u = sample_points(mesh, [[0.12, yc, 0.5 * H], [0.12, yc + 2 * 0.02, 0.5 * H],
                             [0.05, yc, 0.5 * H]], "U")[:, 0]
    wake, beside, ahead = u
    assert beside > 0.09 and ahead > 0.08, u
    assert wake < 0.6 * beside, u
