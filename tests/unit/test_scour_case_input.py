"""Bad input for a scour case is refused before launch, naming the parameter."""
import json

import pytest

from conftest import ROOT
from scour import case as case_mod
from scour.case import sediment

DEMO = ROOT / "cases" / "scour-demo"


@pytest.mark.parametrize("override, words", [
    ("scene.bed_thickness_m=0.004", ["scene.bed_thickness_m", "0.004", "3 grain layers", "0.0054"]),
    ("pile.x_m=0.155", ["pile.x_m", "0.155"]),
    ("pile.x_m=0.5", ["pile.x_m", "0.5"]),
    ("flow.mean_velocity_m_s=-0.16", ["flow.mean_velocity_m_s", "-0.16", "[0.0, 100.0]"]),
    ("grains.diameter_m=2e-4", ["grains.diameter_m", "0.0002", "real_d50_m", "0.00027"]),
    ("scene.bed_x_range_m=[0.05,0.2]", ["scene.bed_x_range_m", "0.16"]),
    ("run.max_grains=1000", ["run.max_grains", "1000", "grains"]),
    ("scene.frozen_depth_m=0.001", ["scene.frozen_depth_m", "2 d50"]),
    ("scene.sleep_move_d50=0.5", ["scene.sleep_move_d50", "0.5", "0.1"]),
    ("scene.sleep_exclusion_radius_m=-1", ["scene.sleep_exclusion_radius_m", "-1", "[0.0, 100.0]"]),
])
def test_bad_scour_input_is_refused(override, words):
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(DEMO, [override])
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_demo_is_clear_water_and_the_numbers_are_the_textbook_ones():
    c = case_mod.load(DEMO)
    n = sediment.numbers(c)
    assert n["clear_water"] and 0.5 < n["shields_ratio"] < 1.0
    assert abs(n["Re_D"] - c.flow.mean_velocity_m_s * 0.02 / 1e-6) < 1e-6
    assert abs(n["D_over_d50"] - 0.02 / 1.8e-3) < 1e-9
    # Soulsby-Whitehouse at D* = 25.1: 0.30/(1 + 1.2 D*) + 0.055 (1 - exp(-0.02 D*))
    import math
    d_star = 1.8e-3 * (0.4 * 9.81 / 1e-12) ** (1 / 3)
    assert abs(n["shields_critical"] - (0.30 / (1 + 1.2 * d_star)
                                        + 0.055 * (1 - math.exp(-0.02 * d_star)))) < 1e-12
    assert 20000 <= c.n_grains <= 30000


def test_sleeping_is_for_sand_beds_only():
    with pytest.raises(case_mod.CaseError, match=r"scene.sleep_move_d50 = 0.01 .*'single_sphere'"):
        case_mod.load(ROOT / "cases" / "tencate2002", ["scene.sleep_move_d50=0.01"])
    assert case_mod.load(DEMO, ["scene.sleep_move_d50=0.01"]).scene.sleep_move_d50 == 0.01


def test_sleep_wake_force_needs_sleeping():
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-demo", ["scene.sleep_wake_force=0.05"])
    assert "scene.sleep_wake_force" in str(e.value) and "sleep_move_d50" in str(e.value)
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-demo", ["scene.sleep_move_d50=0.01",
                                                      "scene.sleep_wake_force=20"])
    assert "scene.sleep_wake_force" in str(e.value) and "[0.0, 10.0]" in str(e.value)


def test_frozen_exclusion_needs_freezing():
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-demo", ["scene.frozen_exclusion_radius_m=0.03"])
    assert "scene.frozen_exclusion_radius_m" in str(e.value) and "frozen_depth_m" in str(e.value)
    case_mod.load(ROOT / "cases" / "scour-demo", ["scene.frozen_depth_m=3.6e-3",
                                                  "scene.frozen_exclusion_radius_m=0.03"])


def test_floating_grains_refused_before_launch():
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-demo", ["grains.rho_kg_m3=900"])
    assert "grains.rho_kg_m3" in str(e.value) and "fluid.rho_kg_m3" in str(e.value)


def test_sleep_at_release_needs_sleep_rules():
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-demo", ["scene.sleep_at_release=true"])
    assert "scene.sleep_at_release" in str(e.value) and "sleep_move_d50" in str(e.value)
    c = case_mod.load(ROOT / "cases" / "scour-demo", ["scene.sleep_at_release=true",
                                                      "scene.sleep_move_d50=0.01"])
    assert c.scene.sleep_at_release is True


def test_sleep_delay_needs_sleep_at_release():
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-demo", ["scene.sleep_delay_s=0.01"])
    assert "scene.sleep_delay_s" in str(e.value) and "sleep_at_release" in str(e.value)
    c = case_mod.load(ROOT / "cases" / "scour-paper-tiny", ["scene.sleep_delay_s=0.01"])
    assert c.scene.sleep_delay_s == 0.01


def test_fixed_base_leaves_a_free_bed_on_top():
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-paper-tiny", ["scene.fixed_base_m=0.9e-3"])
    msg = str(e.value)
    assert "scene.fixed_base_m" in msg and "allowed range [0, 0.00056)" in msg, msg
    with pytest.raises(case_mod.CaseError):
        case_mod.load(ROOT / "cases" / "scour-paper-tiny", ["scene.fixed_base_m=-1e-4"])
    assert case_mod.load(ROOT / "cases" / "scour-paper-tiny").scene.fixed_base_m == 2.7e-4


@pytest.mark.parametrize("name, value, shown", [
    ("sleep_exclusion_wake_m", 0.008, "0.008"),      # the band behind the pile
    ("sleep_exclusion_depth_m", 5e-4, "0.0005"),     # deep sleepers near the pile
])
def test_refinements_of_the_sleep_exclusion_need_the_sleep_rules_and_a_circle(name, value,
                                                                              shown):
    for over in ([f"scene.{name}={value}", "scene.sleep_move_d50=0",
                  "scene.sleep_at_release=false"],
                 [f"scene.{name}={value}", "scene.sleep_exclusion_radius_m=0"]):
        with pytest.raises(case_mod.CaseError) as e:
            case_mod.load(ROOT / "cases" / "scour-paper-tiny", over)
        assert f"scene.{name} = {shown} m" in str(e.value), str(e.value)
    c = case_mod.load(ROOT / "cases" / "scour-paper-tiny", [f"scene.{name}={value}"])
    assert getattr(c.scene, name) == value


def test_a_negative_deep_sleep_depth_is_refused():
    with pytest.raises(case_mod.CaseError, match="sleep_exclusion_depth_m"):
        case_mod.load(ROOT / "cases" / "scour-paper-tiny", ["scene.sleep_exclusion_depth_m=-1"])


@pytest.mark.parametrize("case, overrides, words", [
    ("bedload-paper", ["scene.bed_relax=true"], ["scene.bed_relax", "periodic_bed"]),
    ("scour-paper-tiny", ["scene.bed_contact_time_s=1e-4"],
     ["scene.bed_contact_time_s", "0.0001", "grains.contact_time_s", "0.0002",
      "scene.bed_relax"]),
])
def test_a_bed_relax_is_refused_where_it_cannot_do_what_it_says(case, overrides, words):
    """scene.bed_relax relaxes a deposited channel bed (sand_bed.py), and a bed deposited
    with other contacts than the run's must be relaxed."""
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / case, overrides)
    for w in words:
        assert w in str(e.value), (w, str(e.value))



def test_a_bed_deposited_with_the_grains_own_contact_time_needs_no_relax():
    case_mod.load(ROOT / "cases" / "scour-paper-tiny", ["scene.bed_contact_time_s=2e-4"])
    case_mod.load(ROOT / "cases" / "scour-paper-tiny", [
        "scene.bed_contact_time_s=2e-4", "grains.contact_time_s=5e-4", "scene.bed_relax=true",
        "coupling.dem_steps_per_exchange=8"])


def test_the_accuracy_bench_refuses_to_reuse_a_run_of_other_settings(tmp_path):
    """--reuse reports finished runs under the bench's settings: a run made with
    others is refused, naming the setting; keys its case.json lacks are not compared."""
    from scour.bench import paper
    c = paper.stretch_case("scour-paper-tiny", [], 0.01)
    ran = c.as_dict()
    del ran["scene"]["bed_contact_time_s"]           # declared after the run
    (tmp_path / "case.json").write_text(json.dumps(ran))
    paper._same_settings(tmp_path, c)
    softer = paper.stretch_case("scour-paper-tiny", ["grains.contact_time_s=5e-4"], 0.01)
    with pytest.raises(case_mod.CaseError) as e:
        paper._same_settings(tmp_path, softer)
    assert "grains.contact_time_s" in str(e.value) and "--reuse" in str(e.value)


def test_full_run_settings_without_the_accuracy_bench_are_refused(capsys, tmp_path):
    from scour import cli
    assert cli.main(["bench", "paper", "--full-set", "grains.contact_time_s=2e-4",
                     "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "bad input" in err and "--full-set" in err and "--accuracy" in err
    assert not (tmp_path / "o").exists(), "nothing may be launched or written"


@pytest.mark.parametrize("value", ["grains.contact_time_s=nan", "grains.contact_time_s=abc",
                                   "foo.bar=1"])
def test_a_bad_full_run_setting_is_refused_before_any_run(capsys, tmp_path, value):
    """The full runs' cases are built before the first (skipped) run is launched."""
    from scour import cli
    assert cli.main(["bench", "paper", "--accuracy", "--seeds", "2", "--out",
                     str(tmp_path / "o"), "--full-set", value]) == 2
    err = capsys.readouterr().err
    assert "bad input" in err and value.split("=")[0].split(".")[0] in err
    assert not (tmp_path / "o").exists(), "nothing may be launched or written"
