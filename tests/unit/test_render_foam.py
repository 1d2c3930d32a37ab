"""The OpenFOAM dictionaries carry the case's values (read back with PyFoam)."""
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from scour import case as case_mod
from scour.foam import render_foam
from conftest import ROOT


def test_coupling_properties_from_case(tmp_path):
    c = case_mod.load(ROOT / "cases" / "resting_bed", ["coupling.eps_min=0.35"])
    render_foam.write_case(c, tmp_path)
    cp = ParsedParameterFile(str(tmp_path / "constant" / "couplingProperties"))
    assert float(cp["epsMin"]) == 0.35
    assert float(cp["rhoFluid"]) == c.fluid.rho_kg_m3
    assert abs(float(cp["nu"]) - c.fluid.mu_Pa_s / c.fluid.rho_kg_m3) < 1e-18
    assert cp["drag"] == "DiFelice"
    ctrl = ParsedParameterFile(str(tmp_path / "system" / "controlDict"))
    assert float(ctrl["deltaT"]) == c.coupling.dt_fluid_s
    dec = ParsedParameterFile(str(tmp_path / "system" / "decomposeParDict"))
    assert int(dec["numberOfSubdomains"]) == c.run.fluid_ranks


def test_wall_and_history_options_reach_the_solver(tmp_path):
    c = case_mod.load(ROOT / "cases" / "tencate2002",
                      [])
    render_foam.write_case(c, tmp_path)
    cp = ParsedParameterFile(str(tmp_path / "constant" / "couplingProperties"))
    assert cp["wallLubricationModel"] == "Brenner"
    # the range is the case's (a declared calibration: cases/tencate2002/validation/README.md)
    assert c.coupling.wall_lubrication_range > 0
    assert float(cp["wallLubricationRange"]) == c.coupling.wall_lubrication_range
    assert cp["wallTangential"] == "Faxen"
    assert float(cp["rhoParticle"]) == c.grains.rho_kg_m3   # the wall damping's cap
    assert cp["historyForce"] == "MeiAdrian"


def test_convection_scheme_of_the_coupled_momentum_equation(tmp_path):
    for name, scheme in (("limitedLinear", "Gauss limitedLinearV 1"), ("linear", "Gauss linear")):
        c = case_mod.load(ROOT / "cases" / "tencate2002", [f"fluid.convection={name}"])
        render_foam.write_case(c, tmp_path / name)
        fv = ParsedParameterFile(str(tmp_path / name / "system" / "fvSchemes"))
        entry = fv["divSchemes"]["div(alphaPhi,U)"]
        words = entry if isinstance(entry, list) else str(entry).split()
        assert " ".join(str(w) for w in words) == scheme
