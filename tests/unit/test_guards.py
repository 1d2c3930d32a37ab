"""Stability guards before launch (scour/guards.py) and the launcher's blow-up message."""
import pytest

from scour import case as case_mod
from scour import guards
from scour import run as run_mod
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
    msg = run_mod._explain_failure(1, out, tmp_path, False)
    assert "grain 17" in msg and "DEM step 1210" in msg and "yade/checkpoints/1.yade.gz" in msg


def test_launcher_names_solver_blowup(tmp_path):
    (tmp_path / "log.scourFoam.1").write_text(
        "--> FOAM FATAL ERROR:\nscourFoam blow-up: non-finite U in cell 42 at (0.1 0.02 0.003)"
        " m, time 0.35 s, time step 70\n")
    msg = run_mod._explain_failure(1, "", tmp_path, False)
    assert "non-finite U in cell 42" in msg and "time 0.35 s" in msg
    assert "no checkpoint was written" in msg


def test_relaxation_time_warns_between_a_quarter_and_one_tau_p():
    # stokes_settling: tau_p = 1.389e-4 s; the stability map's dense cloud blew up at 0.5
    stokes = ROOT / "cases" / "stokes_settling"
    c = load("coupling.dt_fluid_s=6.94e-5", "coupling.dem_steps_per_exchange=100", name=stokes)
    warn = [f for f in guards.findings(c) if f.check == "relaxation_time"]
    assert [f.level for f in warn] == ["warn"]
    assert "0.50 tau_p" in warn[0].message and "3.472e-05 s" in warn[0].message
    c = load("coupling.dt_fluid_s=3.4e-5", "coupling.dem_steps_per_exchange=100", name=stokes)
    assert not [f for f in guards.findings(c) if f.check == "relaxation_time"]
