"""Bad input is refused before launch, naming the parameter, value and range."""
import subprocess
import sys

import pytest

from scour import case as case_mod
from conftest import ROOT

STOKES = ROOT / "cases" / "stokes_settling"


def load(*over, name=STOKES):
    return case_mod.load(name, over)


@pytest.mark.parametrize("override, words", [
    ("grains.diameter_m=-0.001", ["grains.diameter_m", "-0.001", "(0.0, 1.0]"]),
    ("coupling.eps_min=0", ["coupling.eps_min", "0", "(0.0, 1.0)"]),
    ("coupling.eps_min=1.0", ["coupling.eps_min", "1.0", "(0.0, 1.0)"]),
    ("coupling.eps_min=1.5", ["coupling.eps_min", "1.5"]),
    ("fluid.mu_Pa_s=0", ["fluid.mu_Pa_s", "(0.0, 1000.0]"]),
    ("coupling.drag=\"Magic\"", ["coupling.drag", "Magic", "SchillerNaumann"]),
    ("coupling.kernel_reuse_over_sigma=0.6",
     ["coupling.kernel_reuse_over_sigma", "0.6", "[0.0, 0.5]"]),
])
def test_out_of_range_is_named(override, words):
    with pytest.raises(case_mod.CaseError) as e:
        load(override)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_dem_step_above_critical():
    # contact time 1e-4 s -> critical step ~1.9e-5 s; 1.4e-5 s per exchange in 1 step is fine,
    # 1e-4 s in 1 step is not
    with pytest.raises(case_mod.CaseError) as e:
        load("coupling.dt_fluid_s=1e-4", "coupling.dem_steps_per_exchange=1")
    msg = str(e.value)
    assert "DEM critical step" in msg and "dem_steps_per_exchange" in msg and "allowed range" in msg


def test_cfd_step_too_large_for_coupling():
    # tau_p of the 1 mm sphere in mu = 1 Pa s is 1.39e-4 s
    with pytest.raises(case_mod.CaseError) as e:
        load("coupling.dt_fluid_s=5e-4", "coupling.dem_steps_per_exchange=100")
    msg = str(e.value)
    assert "coupling.dt_fluid_s" in msg and "relaxation time" in msg and "0.0001389" in msg


def test_cfl_refused_with_numbers():
    with pytest.raises(case_mod.CaseError) as e:
        load("scene.velocity_m_s=[0, 0, -300]")  # 300 m/s x 1.4e-5 s / 6 mm = 0.7
    assert "Courant number" in str(e.value) and "run.cfl_max" in str(e.value)


def test_unknown_key_and_section():
    with pytest.raises(case_mod.CaseError, match="unknown key"):
        load("grains.colour=1")
    with pytest.raises(case_mod.CaseError, match="unknown section"):
        case_mod.from_dict({"grain": {}})


def test_ten_grains_with_killmpi_terminate_refused():
    with pytest.raises(case_mod.CaseError, match="10 coupled grains"):
        load("scene.kind=\"floor_layer\"", "scene.layer_counts=[10, 1, 1]",
             "coupling.terminate_signal=\"ten\"", "scene.floor=true",
             "domain.min_m=[-0.06, -0.06, -0.06]")


def test_cli_refuses_before_launch(tmp_path):
    r = subprocess.run([sys.executable, "-m", "scour", "run", str(STOKES), "--out", str(tmp_path / "x"),
                        "--set", "grains.diameter_m=-1e-3"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 2
    assert "grains.diameter_m = -0.001" in r.stderr
    assert not (tmp_path / "x").exists()


def test_resolved_case_roundtrip(tmp_path):
    c = load()
    case_mod.save_json(c, tmp_path / "case.json")
    c2 = case_mod.load(tmp_path / "case.json")
    assert c2 == c
    assert abs(c.coupling.dt_dem_s * c.coupling.dem_steps_per_exchange / c.coupling.dt_fluid_s - 1) < 2e-9


def test_history_options_need_the_history_correction():
    bed = ROOT / "cases" / "resting_bed"
    with pytest.raises(case_mod.CaseError) as e:
        load("coupling.history_force=MeiAdrian", name=bed)
    assert "undisturbed_correction = 'history'" in str(e.value), str(e.value)
    with pytest.raises(case_mod.CaseError) as e:
        load("coupling.wall_lubrication_model=Stokes")
    assert "coupling.wall_lubrication_model" in str(e.value) and "Brenner" in str(e.value)


def test_pruned_models_are_refused_by_name():
    # no shipped case used them; the solver has no class for them any more
    for opt, valid in (("coupling.history_force=Basset", "MeiAdrian"),
                       ("coupling.wall_lubrication_model=asymptote", "Brenner")):
        with pytest.raises(case_mod.CaseError) as e:
            load(opt, name=ROOT / "cases" / "tencate2002")
        assert opt.split("=")[0] in str(e.value) and valid in str(e.value), str(e.value)
    with pytest.raises(case_mod.CaseError) as e:
        load("coupling.history_advection=sampled", name=ROOT / "cases" / "tencate2002")
    assert "unknown key(s) ['history_advection']" in str(e.value), str(e.value)


def test_tangential_wall_drag_needs_a_range():
    with pytest.raises(case_mod.CaseError) as e:
        load("coupling.wall_lubrication_range=0", name=ROOT / "cases" / "tencate2002")
    assert "coupling.wall_tangential" in str(e.value) and "range" in str(e.value)


def test_turbulence_drag_damping_needs_the_implicit_drag_and_a_k():
    # the sink uses the implicit drag coefficient Kimp and acts on the RANS k
    for over, named in (('coupling.drag_treatment="explicit"', "'explicit'"),
                        ('fluid.turbulence="laminar"', "'laminar'")):
        with pytest.raises(case_mod.CaseError) as e:
            load("coupling.turbulence_drag_damping=1", over,
                 name=ROOT / "cases" / "bedload-coarse")
        assert "coupling.turbulence_drag_damping = 1" in str(e.value) and named in str(e.value)
    with pytest.raises(case_mod.CaseError, match="turbulence_drag_damping"):
        load("coupling.turbulence_drag_damping=1.5", name=ROOT / "cases" / "bedload-coarse")
    with pytest.raises(case_mod.CaseError) as e:
        load('coupling.near_bed_profile="logLaw"', 'fluid.turbulence="laminar"',
             name=ROOT / "cases" / "bedload-coarse")
    assert "coupling.near_bed_profile = 'logLaw'" in str(e.value) and "'laminar'" in str(e.value)
    with pytest.raises(case_mod.CaseError, match="near_bed_fluctuations = true .* needs "
                                                 "coupling.near_bed_profile = 'logLaw'"):
        load("coupling.near_bed_fluctuations=true", name=ROOT / "cases" / "bedload-coarse")


@pytest.mark.parametrize("override, words", [
    ('domain.periodic="xq"', ["domain.periodic", "'xq'", "distinct axes"]),
    ('domain.periodic="xx"', ["domain.periodic", "'xx'"]),
    ("domain.wall_velocity_ymax_m_s=[0.0, 0.1, 0.0]",
     ["domain.wall_velocity_ymax_m_s[1]", "along itself"]),
])
def test_joined_and_moving_box_faces_are_checked(override, words):
    with pytest.raises(case_mod.CaseError) as e:
        load(override)
    for w in words:
        assert w in str(e.value), str(e.value)


def test_a_cyclic_face_cannot_move():
    with pytest.raises(case_mod.CaseError) as e:
        load('domain.periodic="x"', "domain.wall_velocity_xmin_m_s=[0.0, 0.1, 0.0]")
    assert "domain.wall_velocity_xmin_m_s" in str(e.value) and "cyclic" in str(e.value)
