"""The DPMFoam case carries our case's box, mesh, fluid, sphere and time step, with the
fluid fraction forced to 1; the bench reads DPMFoam's log and positions back (10 real
DPMFoam steps: tests/integration/test_foam_tools.py)."""
import math

import numpy as np
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from common_cases import e4
from scour.bench import settling as bench_settling
from scour.foam import render_dpmfoam


def parsed(path):
    return ParsedParameterFile(str(path))


def test_dictionaries_carry_the_case(tmp_path):
    c = e4()
    info = render_dpmfoam.write_case(c, tmp_path)
    ctrl = parsed(tmp_path / "system/controlDict")
    assert ctrl["application"] == "DPMFoam"
    assert float(ctrl["deltaT"]) == c.coupling.dt_fluid_s == 5e-4
    assert math.isclose(float(ctrl["endTime"]), c.run.end_time_s)
    tp = parsed(tmp_path / "constant/transportProperties")
    assert tp["continuousPhase"] == "water"
    assert float(tp["rho.water"]) == c.fluid.rho_kg_m3
    assert math.isclose(float(tp["nu"]), c.fluid.mu_Pa_s / c.fluid.rho_kg_m3, rel_tol=1e-14)
    kc = parsed(tmp_path / "constant/kinematicCloudProperties")
    cp = kc["constantProperties"]
    assert float(cp["alphaMax"]) == 1e-6          # alpha_c = max(1 - theta, 1 - 1e-6) = 1
    assert float(cp["rho0"]) == c.grains.rho_kg_m3
    inj = kc["subModels"]["injectionModels"]["sphere"]
    assert float(inj["sizeDistribution"]["fixedValueDistribution"]["value"]) == c.grains.diameter_m
    forces = kc["subModels"]["particleForces"]
    assert "sphereDrag" in forces and "gravity" in forces and "pressureGradient" in forces
    assert kc["solution"]["coupled"] in (True, "true")
    g = parsed(tmp_path / "constant/g")
    assert [float(x) for x in g["value"]] == c.run.gravity_m_s2
    # the sphere at the case's centre; (0.05, 0.05) is a cell vertex of the 10 mm mesh,
    # so it is nudged by 0.1 um off the faces
    assert info["start_m"][2] == c.scene.centre_m[2]
    assert all(0 < info["start_m"][k] - c.scene.centre_m[k] <= 1.1e-7 for k in (0, 1))
    text = (tmp_path / "system/blockMeshDict").read_text()
    assert "(10 10 16)" in text and "(0.1 0.1 0.16)" in text
    assert info["cells"] == c.domain.n_cells == 1600


def test_paper_box_and_default_alpha(tmp_path):
    c = e4(*bench_settling.PAPER_BOX, "coupling.dt_fluid_s=1e-4", "domain.cells=[10,10,60]")
    info = render_dpmfoam.write_case(c, tmp_path, alpha_max=render_dpmfoam.ALPHA_MAX_DEFAULT,
                                     end_time_s=0.2)
    assert info["cells"] == 6000 and info["n_steps"] == 2000
    assert math.isclose(info["sphere_volume_over_cell"], math.pi * 0.015 ** 3 / 6 / 4.5e-6)
    assert float(parsed(tmp_path / "system/controlDict")["deltaT"]) == 1e-4
    assert float(parsed(tmp_path / "constant/kinematicCloudProperties")
                 ["constantProperties"]["alphaMax"]) == 0.99
    assert "(10 10 60)" in (tmp_path / "system/blockMeshDict").read_text()


LOG = """Time = 0.0005

Cloud: kinematicCloud
    Current number of parcels       = 1
    Current mass in system          = 0.002
    Linear momentum                 = (0 0 -2e-06)
   |Linear momentum|                = 2e-06
ExecutionTime = 0.06 s  ClockTime = 0 s

Time = 0.001
    Current mass in system          = 0.002
    Linear momentum                 = (2e-13 0 -4e-06)
ExecutionTime = 0.07 s  ClockTime = 0 s
"""


def test_log_parser():
    r = bench_settling.parse_dpmfoam_log(LOG)
    assert list(r["t_s"]) == [0.0005, 0.001]
    assert np.allclose(r["u_m_s"][:, 2], [-1e-3, -2e-3])


def test_trajectory_anchored_on_positions(tmp_path):
    (tmp_path / "log.DPMFoam").write_text(LOG)
    d = tmp_path / "0.001" / "lagrangian" / "kinematicCloud"
    d.mkdir(parents=True)
    # integrated z at 0.001: 0.1 - (0.5 * 0.5e-3 + 1.5 * 0.5e-3) * 1e-3 = 0.099999; written 0.0999985
    (d / "positions").write_text("FoamFile\n{\n    class Cloud<basicKinematicCollidingParcel>;\n}\n"
                                 "1\n(\n(0.05 0.05 0.0999985) 12\n)\n")
    tr = bench_settling.dpmfoam_trajectory(tmp_path, [0.05, 0.05, 0.1])
    assert list(tr["t_s"]) == [0, 0.0005, 0.001]
    assert math.isclose(tr["z_m"][-1], 0.0999985, rel_tol=1e-12)
    assert tr["z_m"][0] == 0.1 and tr["anchors"] == 1
