"""The periodic bed's input (scene.kind periodic_bed), its Shields number from the body
force, the stated sediment regime (flow.regime), and the threshold criterion of
`scour validate bedload`: all without running anything."""
import math

import pytest

from scour import case as case_mod
from scour.case import sediment
from scour.validate import bedload
from conftest import ROOT

COARSE = ROOT / "cases" / "bedload-coarse"


def load(*over, name=COARSE):
    return case_mod.load(name, over)


def test_the_body_force_of_a_shields_number_gives_that_shields_number():
    base = load()
    for theta in (0.03, 0.1, 0.6):
        c = load(*bedload.point_overrides(base, theta))
        n = sediment.numbers(c)
        assert abs(n["shields"] / theta - 1) < 1e-12
        # tau_b = rho_f g_b (H - T): u* from the column above the bed top
        h = c.domain.max_m[2] - c.scene.bed_thickness_m
        assert abs(n["u_star_m_s"] - math.sqrt(c.flow.body_force_m_s2[0] * h)) < 1e-15


def test_a_faster_point_gets_a_shorter_fluid_step_and_keeps_the_dem_step():
    paper = ROOT / "cases" / "bedload-paper"
    base = load(name=paper)
    slow, fast = (load(*bedload.point_overrides(base, t), name=paper) for t in (0.03, 0.6))
    assert fast.coupling.dt_fluid_s < slow.coupling.dt_fluid_s == base.coupling.dt_fluid_s
    assert abs(fast.coupling.dt_dem_s / base.coupling.dt_dem_s - 1) < 1e-12


@pytest.mark.parametrize("over, words", [
    (['domain.periodic="x"'], ["periodic_bed", "domain.periodic = 'xy'"]),
    (['domain.slip_faces=""'], ["domain.slip_faces", "zmax"]),
    (["flow.body_force_m_s2=[0.01, 0.0, 0.001]"], ["flow.body_force_m_s2", "+x only"]),
    (["flow.body_force_m_s2=[-0.01, 0.0, 0.0]"], ["flow.body_force_m_s2", "g_b >= 0"]),
    (["domain.max_m=[0.01, 0.018, 0.0324]", "domain.cells=[3, 5, 18]"],
     ["domain.max_m[0] = 0.01", "10 d50"]),
    (["scene.frozen_depth_m=0.004"], ["scene.frozen_depth_m", "not frozen"]),
    (["scene.bed_thickness_m=0.003"], ["scene.bed_thickness_m", "3 grain layers"]),
    (["scene.fixed_base_m=0.01"], ["scene.fixed_base_m", "2 d50"]),
    (['domain.kind="pile_channel"'], ["periodic"]),
])
def test_a_bad_periodic_bed_is_refused_in_one_line(over, words):
    with pytest.raises(case_mod.CaseError) as e:
        load(*over)
    msg = str(e.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg, (w, msg)


def test_a_stated_clear_water_regime_the_shields_number_contradicts_is_refused():
    base = load()
    live = bedload.point_overrides(base, 0.1)      # 3.1 x critical (D* 28)
    with pytest.raises(case_mod.CaseError) as e:
        load(*live, 'flow.regime="clear_water"')
    msg = str(e.value)
    for w in ("flow.regime = 'clear_water'", "0.1", "critical", "moves from the start"):
        assert w in msg, (w, msg)
    load(*live, 'flow.regime="live_bed"')
    with pytest.raises(case_mod.CaseError, match="stays at rest"):
        load(*bedload.point_overrides(base, 0.02), 'flow.regime="live_bed"')


def test_the_scour_cases_are_clear_water_and_a_faster_current_is_refused():
    demo = ROOT / "cases" / "scour-demo"
    load('flow.regime="clear_water"', name=demo)
    with pytest.raises(case_mod.CaseError, match="clear_water"):
        load('flow.regime="clear_water"', "flow.mean_velocity_m_s=0.3", name=demo)


def rows(*pts):
    return [{"shields": t, "q_star": q} for t, q in pts]


def test_the_threshold_is_where_q_star_reaches_the_reference_rate():
    # two points on a power law q* = 1e-4 * 100^((theta - 0.1) / 0.1): 1e-3 at 0.15
    c = bedload.critical_shields(rows((0.1, 1e-4), (0.2, 1e-2), (0.3, 0.1)))
    assert abs(c["critical_shields"] - 0.15) < 1e-12 and c["bracket"] == [0.1, 0.2]
    # no transport at all below: the upper point, said so
    c = bedload.critical_shields(rows((0.05, -1e-6), (0.1, 0.01)))
    assert c["critical_shields"] == 0.1 and "upper point" in c["note"]
    # never reached, or reached already at the lowest point: none, and why
    assert bedload.critical_shields(rows((0.1, 1e-5), (0.2, 5e-4)))["critical_shields"] is None
    c = bedload.critical_shields(rows((0.1, 0.01), (0.2, 0.1)))
    assert c["critical_shields"] is None and "lowest" in c["note"]


def test_the_laws_are_the_published_ones():
    from postproc import bedload as pb
    assert abs(pb.q_star_wong_parker(0.0495 + 0.04) - 3.97 * 0.04 ** 1.5) < 1e-15
    assert abs(pb.q_star_mpm(0.147) - 8 * 0.1 ** 1.5) < 1e-15
    assert pb.q_star_wong_parker(0.03) == 0.0 and pb.q_star_mpm(0.03) == 0.0


def test_sheet_flow_is_warned_with_its_shields_number():
    from scour.case.describe import check_lines
    base = load()
    lines = check_lines(load(*bedload.point_overrides(base, 1.5)))
    warn = [x for x in lines if "sheet flow" in x]
    assert len(warn) == 1 and "1.5" in warn[0] and "fixed base" in warn[0]
    assert not any("sheet flow" in x for x in check_lines(load(*bedload.point_overrides(base, 0.6))))
