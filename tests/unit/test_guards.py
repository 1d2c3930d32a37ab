"""Stability guards before launch (scour/guards.py) and the launcher's blow-up message."""
import functools
import math

import pytest

from scour import case as case_mod
from scour.case import drag_laws
from scour.case import guards
from scour.case import lag_stability
from scour.launch import failures
from conftest import ROOT

RESTING = ROOT / "cases" / "resting_bed"


def load(*over, name=RESTING):
    return case_mod.load(name, over)


def test_shipped_demo_has_no_refusal():
    c = load(name=ROOT / "cases" / "scour-demo")
    assert not [f for f in guards.findings(c) if f.level == "refuse"]


def test_dem_step_refused_with_value_and_limit():
    # t_c = 1e-6 s, e = 0.5: critical step 1.87e-7 s against the case's 1e-5 s DEM step
    with pytest.raises(case_mod.CaseError) as e:
        load("grains.contact_time_s=1e-6")
    msg = str(e.value)
    for w in ("coupling.dt_fluid_s / coupling.dem_steps_per_exchange", "1e-05 s",
              "DEM critical step 1.865e-07 s", "allowed range (0, 1.865e-07] s"):
        assert w in msg, (w, msg)


def test_allow_unstable_turns_refusals_into_warnings():
    c = load("grains.contact_time_s=1e-6", "run.allow_unstable=true")
    w = guards.warnings(c)
    assert any("would refuse" in x and "DEM critical step" in x for x in w), w


def test_centroid_cells_smaller_than_grain_refused():
    # 1 mm grains in 0.5 mm cells: one grain alone fills its cell
    with pytest.raises(case_mod.CaseError) as e:
        load("domain.cells=[80, 80, 20]")
    msg = str(e.value)
    assert "cell/grain volume" in msg and "'centroid'" in msg and "allowed >= 1.43" in msg
    assert "'kernel'" in msg


def test_centroid_small_ratio_warns_with_number():
    c = load("domain.cells=[20, 20, 5]")   # 2 mm cells, 1 mm grains: ratio 15
    assert [f.level for f in guards.findings(c, ("cell_grain",))] == []
    c = load("domain.cells=[24, 24, 6]")   # 1.67 mm cells: ratio 8.8
    (f,) = guards.findings(c, ("cell_grain",))
    assert f.level == "warn" and "8.8" in f.message and "below 10" in f.message


def test_kernel_too_narrow_refused():
    with pytest.raises(case_mod.CaseError) as e:
        load("domain.cells=[40, 40, 10]", "coupling.void_fraction=kernel",
             "coupling.kernel_sigma_over_cell=0.1")
    msg = str(e.value)
    assert "kernel/grain volume" in msg and "coupling.kernel_sigma_over_cell = 0.1" in msg


def test_relaxation_time_and_cfl_pass_through_guards():
    stokes = ROOT / "cases" / "stokes_settling"
    with pytest.raises(case_mod.CaseError, match="relaxation time"):
        load("coupling.dt_fluid_s=5e-4", "coupling.dem_steps_per_exchange=100", name=stokes)
    c = load("coupling.dt_fluid_s=5e-4", "coupling.dem_steps_per_exchange=100",
             "run.allow_unstable=true", name=stokes)
    assert any("relaxation_time" in x for x in guards.warnings(c))


def test_velocity_limit_in_resolved_case():
    c = load()
    v = c.as_dict()["derived"]["blowup_velocity_m_s"]
    # free fall over the 10 mm box, sqrt(2 g H) = 0.443 m/s, times 20
    assert v == pytest.approx(20 * (2 * 9.81 * 0.01) ** 0.5, rel=1e-6)


def test_launcher_names_yade_blowup_and_checkpoint(tmp_path):
    ck = tmp_path / "yade" / "checkpoints"
    ck.mkdir(parents=True)
    for t in ("0.5", "1"):
        (ck / f"{t}.yade.gz").write_text("x")
    out = ("[yade] ERROR BLOW-UP: grain 17 moves at 3e4 m/s at (0.1, 0.02, 0.003) m at DEM "
           "step 1210 (coupled time 0.605 s), above the limit 20 m/s; last good checkpoint: "
           "yade/checkpoints/1.yade.gz\nMPI_ABORT was invoked on rank 0\n")
    msg = failures.explain_failure(1, out, tmp_path, False)
    assert "grain 17" in msg and "DEM step 1210" in msg and "yade/checkpoints/1.yade.gz" in msg
    # the uncompressed scenes written since, newest first, and not one still being written
    (ck / "1.5.yade").write_text("x")
    (ck / ".2.tmp.yade").write_text("x")
    msg = failures.explain_failure(1, out, tmp_path, False)
    assert "last good checkpoint: yade/checkpoints/1.5.yade" in msg


def test_launcher_names_solver_blowup(tmp_path):
    (tmp_path / "log.scourFoam.1").write_text(
        "--> FOAM FATAL ERROR:\nscourFoam blow-up: non-finite U in cell 42 at (0.1 0.02 0.003)"
        " m, time 0.35 s, time step 70\n")
    msg = failures.explain_failure(1, "", tmp_path, False)
    assert "non-finite U in cell 42" in msg and "time 0.35 s" in msg
    assert "no checkpoint was written" in msg


def _load_without_spin(*over, name):
    return case_mod.load(name, over + ("coupling.rotational_drag=false",))


def test_relaxation_time_limit_is_twice_tau_p_for_a_lone_grain():
    # stokes_settling: a lone 1 mm grain, tau_p = 1.389e-4 s; the lagged explicit
    # exchange multiplies the slip by 1 - dt/tau_p: unstable beyond 2 tau_p
    # (the spin's own, shorter limit is the rotational_drag check's: off here)
    stokes = ROOT / "cases" / "stokes_settling"
    load = functools.partial(_load_without_spin, name=stokes)
    c = load("coupling.dt_fluid_s=2.7e-4", "coupling.dem_steps_per_exchange=100", name=stokes)
    (f,) = [f for f in guards.findings(c) if f.check == "relaxation_time"]
    assert f.level == "warn" and "rings" in f.message
    with pytest.raises(case_mod.CaseError) as e:
        load("coupling.dt_fluid_s=2.85e-4", "coupling.dem_steps_per_exchange=100", name=stokes)
    msg = str(e.value)
    assert "tau_p = 0.0001389 s" in msg and "allowed range (0, 0.0002777) s" in msg   # 2 tau_p, less its fluid share
    c = load("coupling.dt_fluid_s=6.9e-5", "coupling.dem_steps_per_exchange=100", name=stokes)
    assert not [f for f in guards.findings(c) if f.check == "relaxation_time"]


CLOUD = ROOT / "cases" / "settling_cloud"
MAP_CLOUD = ("fluid.mu_Pa_s=0.02", "coupling.dem_steps_per_exchange=50")


def test_relaxation_guard_reproduces_the_stability_map_cloud():
    """The stability map's dense viscous cloud (`scour bench stability`,
    docs/performance.md) stayed bounded at dt = 3.5e-4 s and blew up at 7e-4 s; the
    lone-grain tau_p (1.4e-3 s) would allow both. With the lattice's fluid fraction
    and mass loading the guard passes the first and refuses the second."""
    c = load(*MAP_CLOUD, "coupling.dt_fluid_s=3.5e-4", name=CLOUD)
    assert not [f for f in guards.findings(c) if f.check == "relaxation_time"]
    assert c.particle_relaxation_time_s > 7e-4
    with pytest.raises(case_mod.CaseError) as e:
        load(*MAP_CLOUD, "coupling.dt_fluid_s=7e-4", name=CLOUD)
    msg = str(e.value)
    assert "fluid fraction 0.697" in msg and "floor_layer lattice" in msg and "'DiFelice'" in msg


def test_semi_implicit_drag_moves_the_limit_and_demo_stays_quiet():
    demo = ROOT / "cases" / "scour-demo"
    c = load(name=demo)
    assert not [f for f in guards.findings(c) if f.check == "relaxation_time"]
    explicit = load("coupling.drag_treatment=explicit", name=demo)
    (f,) = [f for f in guards.findings(explicit) if f.check == "relaxation_time"]
    assert f.level == "warn" and "deposited sand bed" in f.message
    r_semi, r_exp = lag_stability.analyse(c), lag_stability.analyse(explicit)
    # explicit: 2 / (1/tau_p + 1/tau_f); semi-implicit lies between tau_p and 2 tau_p
    assert r_exp.dt_limit_s == pytest.approx(2 / (1 / r_exp.tau_grain_s + 1 / r_exp.tau_fluid_s))
    assert r_semi.tau_grain_s < r_semi.dt_limit_s < 2 * r_semi.tau_grain_s
    a = r_semi.dt_limit_s / r_semi.tau_fluid_s
    assert 1 / (1 + a) - r_semi.dt_limit_s / r_semi.tau_grain_s == pytest.approx(-1.0, abs=1e-9)


def test_drag_law_mirror_crowding_and_stiffness():
    d, nu, rho = 1e-3, 1e-6, 1000.0
    k1 = drag_laws.coefficient_N_s_m("DiFelice", d, 1e-9, 1.0, nu, rho)
    k4 = drag_laws.coefficient_N_s_m("DiFelice", d, 1e-9, 0.4, nu, rho)
    assert k1 == pytest.approx(2.88 * math.pi * rho * nu * d, rel=1e-3)   # 4.8^2/8 of Stokes
    assert k4 / k1 == pytest.approx(0.4 ** -2.7, rel=1e-3)                # eps^(1 - chi), chi 3.7
    w = drag_laws.balancing_slip_m_s("SchillerNaumann", d, 1.0, nu, rho, 1e-5)
    assert drag_laws.force_N("SchillerNaumann", d, w, 1.0, nu, rho) == pytest.approx(1e-5)
    assert drag_laws.stiffness_N_s_m("SchillerNaumann", d, w, 1.0, nu, rho) > \
        drag_laws.coefficient_N_s_m("SchillerNaumann", d, w, 1.0, nu, rho)
    with pytest.raises(ValueError, match="unknown drag law"):
        drag_laws.coefficient_N_s_m("Bogus", d, w, 1.0, nu, rho)


NEUTRAL_SPHERE = ['scene.kind="single_sphere"', "scene.centre_m=[0.00413, 0.00427, 0.00511]",
                  "domain.max_m=[0.008, 0.008, 0.01]", "domain.cells=[8, 8, 20]",
                  "flow.body_force_m_s2=[0.0, 0.0, 0.0]", "grains.diameter_m=5e-4",
                  "grains.rho_kg_m3=1000.0", "grains.contact_time_s=1e-3",
                  'coupling.drag_treatment="semiImplicit"', "coupling.dt_fluid_s=1e-4"]


def test_a_spin_that_outruns_the_exchange_is_refused():
    # the neutral 0.5 mm sphere in 0.1 Pa s whose spin grew 1.4x per exchange until its
    # force overflowed: tau_rot = 1000 (5e-4)^2 / (60 x 0.1) = 4.2e-5 s (no size spread)
    name = ROOT / "cases" / "channel-body-force"
    with pytest.raises(case_mod.CaseError) as e:
        load(*NEUTRAL_SPHERE, name=name)
    msg = str(e.value)
    for w in ("coupling.dt_fluid_s = 0.0001 s", "tau_rot", "4.167e-05 s", "grows by 1.4x",
              "allowed range (0, 8.333e-05) s", "coupling.rotational_drag = false"):
        assert w in msg, (w, msg)
    c = load(*NEUTRAL_SPHERE, "coupling.rotational_drag=false", name=name)
    assert not [f for f in guards.findings(c) if f.check == "rotational_drag"]
    c = load(*NEUTRAL_SPHERE, "coupling.dt_fluid_s=7e-5", name=name)
    assert [f.level for f in guards.findings(c) if f.check == "rotational_drag"] == ["warn"]
