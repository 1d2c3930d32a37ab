"""The OpenFOAM dictionaries carry the case's values (read back with PyFoam)."""
from PyFoam.RunDictionary.ParsedParameterFile import ParsedParameterFile

from scour import case as case_mod
from scour.foam import render_foam
from conftest import ROOT


def test_coupling_properties_from_case(tmp_path):
    c = case_mod.load(ROOT / "cases" / "resting_bed", ["coupling.eps_min=0.35"])
    render_foam.write_case(c, tmp_path)
    cp = ParsedParameterFile(str(tmp_path / "constant" / "couplingProperties"))
    assert float(cp["kernel"]["epsMin"]) == 0.35
    assert float(cp["rhoFluid"]) == c.fluid.rho_kg_m3
    assert cp["drag"]["model"] == "DiFelice"
    assert cp["wall"]["model"] == "none"              # no lubrication range: off
    # nu is written once, in transportProperties (the solver's transport model)
    assert "nu" not in cp
    tp = ParsedParameterFile(str(tmp_path / "constant" / "transportProperties"))
    nu = tp["nu"][-1] if isinstance(tp["nu"], list) else str(tp["nu"]).split()[-1]
    assert abs(float(nu) - c.fluid.mu_Pa_s / c.fluid.rho_kg_m3) < 1e-18
    ctrl = ParsedParameterFile(str(tmp_path / "system" / "controlDict"))
    assert float(ctrl["deltaT"]) == c.coupling.dt_fluid_s
    dec = ParsedParameterFile(str(tmp_path / "system" / "decomposeParDict"))
    assert int(dec["numberOfSubdomains"]) == c.run.fluid_ranks


def test_idle_sleep_fraction_reaches_the_solver(tmp_path):
    # coupling.idle_sleep_fraction: the fluid sleeps that part of its expected wait
    # for YADE before the count broadcast (idleWait.H); 0, the default, never sleeps
    for value, over in ((0.0, []), (0.9, ["coupling.idle_sleep_fraction=0.9"])):
        c = case_mod.load(ROOT / "cases" / "resting_bed", over)
        assert c.coupling.idle_sleep_fraction == value
        render_foam.write_case(c, tmp_path / str(value))
        cp = ParsedParameterFile(str(tmp_path / str(value) / "constant" / "couplingProperties"))
        assert float(cp["exchange"]["idleSleepFraction"]) == value
        assert cp["exchange"]["forceExchange"] == "point"


def test_wall_and_history_options_reach_the_solver(tmp_path):
    c = case_mod.load(ROOT / "cases" / "tencate2002")
    render_foam.write_case(c, tmp_path)
    cp = ParsedParameterFile(str(tmp_path / "constant" / "couplingProperties"))
    assert cp["wall"]["model"] == "Brenner"
    # the range is the case's (a declared calibration: cases/tencate2002/validation/README.md)
    assert c.coupling.wall_lubrication_range > 0
    assert float(cp["wall"]["range"]) == c.coupling.wall_lubrication_range
    assert cp["wall"]["tangential"] == "Faxen"
    assert float(cp["rhoParticle"]) == c.grains.rho_kg_m3   # the wall damping's cap
    assert cp["undisturbed"]["correction"] == "history"
    assert int(cp["undisturbed"]["length"]) == c.coupling.history_length
    assert cp["history"]["model"] == "MeiAdrian"


def test_fluid_only_case_has_no_coupling_properties(tmp_path):
    c = case_mod.load(ROOT / "cases" / "rigid-pile")
    render_foam.write_case(c, tmp_path, coupled=False)
    assert not (tmp_path / "constant" / "couplingProperties").exists()
    ctrl = ParsedParameterFile(str(tmp_path / "system" / "controlDict"))
    assert ctrl["application"] == "scourFluidFoam"


def test_convection_scheme_of_the_coupled_momentum_equation(tmp_path):
    for name, scheme in (("limitedLinear", "Gauss limitedLinearV 1"), ("linear", "Gauss linear")):
        c = case_mod.load(ROOT / "cases" / "tencate2002", [f"fluid.convection={name}"])
        render_foam.write_case(c, tmp_path / name)
        fv = ParsedParameterFile(str(tmp_path / name / "system" / "fvSchemes"))
        entry = fv["divSchemes"]["div(alphaPhi,U)"]
        words = entry if isinstance(entry, list) else str(entry).split()
        assert " ".join(str(w) for w in words) == scheme


def test_box_faces_joined_into_cyclic_pairs_and_moving_walls(tmp_path):
    # YADE's own FoamCoupling examples: a cube periodic in x and z between two walls
    # sliding in x (cases/yade-example-icofoam)
    c = case_mod.load(ROOT / "cases" / "yade-example-icofoam", ["scene.kind=none"])
    render_foam.write_case(c, tmp_path)
    mesh = ParsedParameterFile(str(tmp_path / "system" / "blockMeshDict"))
    b = mesh["boundary"]
    patches = {b[i]: b[i + 1] for i in range(0, len(b), 2)}
    assert set(patches) == {"ymin", "ymax", "xmin", "xmax", "zmin", "zmax"}
    for a in "xz":
        assert patches[f"{a}min"]["type"] == "cyclic"
        assert patches[f"{a}min"]["neighbourPatch"] == f"{a}max"
        assert patches[f"{a}max"]["neighbourPatch"] == f"{a}min"
    assert patches["ymin"]["type"] == patches["ymax"]["type"] == "wall"
    from scour.foam import render_fields
    roles = {p[0]: p[1] for p in render_foam.box_patches(c.domain)}
    bcs = render_fields.boundary_fields(roles, "laminar", wall_velocity={
        p[0]: p[3] for p in render_foam.box_patches(c.domain) if p[3]})
    assert bcs["U"]["ymax"]["type"] == "fixedValue"
    assert "0.05" in str(bcs["U"]["ymax"]["value"])
    assert bcs["U"]["xmin"] == bcs["p"]["zmax"] == {"type": "cyclic"}
    assert bcs["p"]["ymin"] == {"type": "zeroGradient"}


def test_a_still_closed_box_is_one_wall_patch(tmp_path):
    c = case_mod.load(ROOT / "cases" / "script-box", ["scene.kind=none"])
    assert render_foam.box_patches(c.domain) == [
        ("walls", "wall", list(render_foam.BOX_FACES.values()), None)]


def test_turbulence_drag_damping_is_an_fv_option_only_when_asked(tmp_path):
    # no file without it: the cases that do not ask keep their fluid case byte for byte
    c = case_mod.load(ROOT / "cases" / "bedload-coarse", [])
    render_foam.write_case(c, tmp_path / "off")
    assert not (tmp_path / "off" / "system" / "fvOptions").exists()
    c = case_mod.load(ROOT / "cases" / "bedload-coarse", ["coupling.turbulence_drag_damping=0.8"])
    render_foam.write_case(c, tmp_path / "on")
    fo = ParsedParameterFile(str(tmp_path / "on" / "system" / "fvOptions"))
    assert fo["grainDamping"]["type"] == "grainDragDamping"
    assert fo["grainDamping"]["field"] == "k" and float(fo["grainDamping"]["coefficient"]) == 0.8


def test_near_bed_profile_reaches_the_solver_only_when_asked(tmp_path):
    c = case_mod.load(ROOT / "cases" / "bedload-coarse", [])
    render_foam.write_case(c, tmp_path / "off")
    assert "nearBed" not in ParsedParameterFile(
        str(tmp_path / "off" / "constant" / "couplingProperties"))
    c = case_mod.load(ROOT / "cases" / "bedload-coarse",
                      ['coupling.near_bed_profile="logLaw"', "coupling.near_bed_zero_plane_d50=0.5"])
    render_foam.write_case(c, tmp_path / "on")
    nb = ParsedParameterFile(str(tmp_path / "on" / "constant" / "couplingProperties"))["nearBed"]
    assert nb["profile"] == "logLaw" and float(nb["zeroPlaneOverDiameter"]) == 0.5
    # the rough bed's z0 = k_s/30 with k_s = 2.5 d50, per unit diameter
    assert abs(float(nb["z0OverDiameter"]) - 2.5 / 30) < 1e-15
    assert nb["fluctuations"] is False or str(nb["fluctuations"]) == "false"
    c = case_mod.load(ROOT / "cases" / "bedload-coarse",
                      ['coupling.near_bed_profile="logLaw"', "coupling.near_bed_fluctuations=true",
                       "scene.seed=7"])
    render_foam.write_case(c, tmp_path / "walk")
    nb = ParsedParameterFile(str(tmp_path / "walk" / "constant" / "couplingProperties"))["nearBed"]
    assert str(nb["fluctuations"]).lower() in ("true", "yes", "on") and int(nb["seed"]) == 7
