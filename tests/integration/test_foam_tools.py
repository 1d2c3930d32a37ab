"""OpenFOAM's own tools on cases we write: the pile mesh through blockMesh, checkMesh
and postProcess (scour/case/pile_mesh.py, scour/foam/block_mesh.py,
scour/foam/inflow_profile.py), and the DPMFoam bench case through blockMesh and 10
DPMFoam steps (scour/foam/render_dpmfoam.py). Moved here from tests/unit: they run
OpenFOAM, so they take the `built` fixture like the other integration tests."""
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from common_cases import H, V, e4, small_mesh
from conftest import ROOT
from scour.bench import settling as bench_settling
from scour.case import pile_mesh as mp
from scour.foam import block_mesh
from scour.foam import inflow_profile as ip
from scour.foam import render_dpmfoam


# ---- a real mesh ----------------------------------------------------------------------------
_SYSTEM = {
    "controlDict": "application blockMesh; startFrom startTime; startTime 0; stopAt endTime; "
                   "endTime 1; deltaT 1; writeControl timeStep; writeInterval 1; "
                   "writeFormat ascii; writePrecision 12; writeCompression off; "
                   "timeFormat general; timePrecision 6;",
    "fvSchemes": "ddtSchemes { default Euler; } gradSchemes { default Gauss linear; } "
                 "divSchemes { default none; } "
                 "laplacianSchemes { default Gauss linear corrected; } "
                 "interpolationSchemes { default linear; } snGradSchemes { default corrected; }",
    "fvSolution": "",
}

_U = """FoamFile { version 2.0; format ascii; class volVectorField; location "0"; object U; }
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    inlet  { type fixedValue; #include "include/inletU" }
    outlet { type zeroGradient; }
    sides  { type symmetry; }
    top    { type symmetry; }
    bed    { type noSlip; }
    pile   { type noSlip; }
}
"""


def _foam(cmd, case):
    from scour.launch.environment import foam_env
    r = subprocess.run(["bash", "-c", cmd], cwd=case, env=foam_env(), capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0, f"{cmd} failed:\n{r.stdout[-3000:]}\n{r.stderr[-2000:]}"
    return r.stdout


def test_blockmesh_checkmesh_and_inlet_profile(built, tmp_path):
    pm = small_mesh()
    case = tmp_path / "pile"
    path = block_mesh.write_block_mesh_dict(pm, case)
    assert path == case / "system" / "blockMeshDict"
    for name, body in _SYSTEM.items():
        (case / "system" / name).write_text(
            f"FoamFile {{ version 2.0; format ascii; class dictionary; object {name}; }}\n{body}\n")
    _foam("blockMesh", case)
    out = _foam("checkMesh", case)
    assert "Mesh OK." in out
    assert int(re.search(r"^\s*cells:\s+(\d+)", out, re.M).group(1)) == mp.cell_count(pm)
    assert int(re.search(r"hexahedra:\s+(\d+)", out).group(1)) == mp.cell_count(pm)
    assert float(re.search(r"non-orthogonality Max: ([\d.eE+-]+)", out).group(1)) < 50.0

    bnd = ip.read_boundary(case / "constant/polyMesh")
    assert list(bnd) == list(mp.PATCH_NAMES)
    assert {n: t for n, (t, _, _) in bnd.items()} == {
        "inlet": "patch", "outlet": "patch", "sides": "symmetry", "bed": "wall",
        "top": "symmetry", "pile": "wall"}
    q = pm.n_perimeter // 4
    assert bnd["pile"][2] == pm.n_perimeter * pm.nz
    assert bnd["inlet"][2] == (2 * pm.n_side + q) * pm.nz

    # first-cell sizes against the mesh points
    pts = ip.read_points(case / "constant/polyMesh")
    fc = mp.first_cell_heights(pm)
    zs = np.unique(np.round(pts[:, 2], 10))
    assert math.isclose(zs[1], fc["bed_m"], rel_tol=1e-6)
    bed = pts[np.abs(pts[:, 2]) < 1e-12]
    dx, dy = bed[:, 0] - pm.x_m, bed[:, 1] - pm.y_m
    r = np.hypot(dx, dy) - pm.R_m
    theta = np.degrees(np.arctan2(dy, dx))
    for ang, key in ((0.0, "pile_min_m"), (180.0, "pile_min_m"), (45.0, "pile_max_m")):
        on = (np.abs((theta - ang + 180) % 360 - 180) < 1e-6) & (r > 1e-9)
        assert math.isclose(r[on].min(), fc[key], rel_tol=1e-6), key

    # the inflow on the inlet faces, read by OpenFOAM: flux = V W H
    prof = ip.LogLawInflow(V, H)
    paths = ip.write_inlet_values(case, prof)
    assert set(paths) == {"U", "k", "omega", "nut"}
    (case / "0" / "U").write_text(_U)
    out = _foam("postProcess -func 'patchIntegrate(name=inlet,U)' -time 0", case)
    flux = re.search(r"areaIntegrate\(inlet\) of U = \(([^ ]+) ", out)
    assert flux, out[-2000:]
    assert abs(float(flux.group(1)) - V * pm.W_m * H) < 1e-6 * V * pm.W_m * H


def test_dpmfoam_runs_ten_steps(built, tmp_path):
    """blockMesh and 10 DPMFoam steps (about 1 s): the case is accepted and the bench
    reads a falling sphere back from the log."""
    env_file = ROOT / "build" / "foam_env.sh"
    if not (Path(bench_settling.DPMFOAM).exists() and env_file.exists()):
        pytest.skip("DPMFoam or build/foam_env.sh missing")
    from scour.launch import environment as run_mod
    c = e4()
    info = render_dpmfoam.write_case(c, tmp_path, end_time_s=10 * c.coupling.dt_fluid_s,
                                     write_interval_s=5 * c.coupling.dt_fluid_s)
    env = run_mod.foam_env()
    for tool in ("blockMesh", bench_settling.DPMFOAM):
        p = subprocess.run([tool, "-case", str(tmp_path)], env=env, capture_output=True,
                           text=True, timeout=120)
        (tmp_path / f"log.{Path(tool).name}").write_text(p.stdout + p.stderr)
        assert p.returncode == 0, p.stdout[-2000:]
    tr = bench_settling.dpmfoam_trajectory(tmp_path, info["start_m"])
    assert len(tr["t_s"]) == 11 and tr["anchors"] == 2
    assert np.all(np.diff(tr["w_m_s"]) < 0)          # accelerating downward from rest
    assert tr["anchor_max_abs_m"] < 1e-6             # integrated z agrees with DPMFoam's
    shutil.rmtree(tmp_path)
