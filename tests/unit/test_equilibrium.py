"""Equilibrium scour references (postproc/equilibrium.py) against hand values."""
import pytest

from postproc import equilibrium

REFS = {"sumer_fredsoe_livebed": {}, "hec18_csu": {}, "froehlich_1991": {}}


def test_hec18_and_froehlich_for_the_demo_conditions():
    # D = 20 mm, h = 41 mm, Fr = 0.16 / sqrt(9.81 * 0.041) = 0.2523, d50 = 1.8 mm
    r = equilibrium.S_over_D(0.02, 0.041, 0.2523, 1.8e-3, REFS)
    # by hand: 2.2 * 0.02^0.65 * 0.041^0.35 * 0.2523^0.43 = 2.2 * 0.07867 * 0.3273 * 0.5527
    assert r["HEC-18 CSU"] == pytest.approx(2.2 * 0.07867 * 0.3273 * 0.5527 / 0.02, rel=2e-3)
    # 0.32 * 0.02^0.62 * 0.041^0.47 * 0.2523^0.22 * 0.0018^-0.09
    assert r["Froehlich (1991)"] == pytest.approx(
        0.32 * 0.08848 * 0.2232 * 0.7385 * 1.7656 / 0.02, rel=2e-3)
    assert r["Sumer & Fredsoe live bed, S/D = 1.3"] == 1.3


def test_the_cap_of_2_4_D_below_froude_0_8_and_3_D_above():
    deep = equilibrium.S_over_D(0.02, 100.0, 0.7, 1e-3, REFS)
    assert deep["HEC-18 CSU"] == pytest.approx(2.4)
    assert equilibrium.S_over_D(0.02, 100.0, 0.9, 1e-3, REFS)["HEC-18 CSU"] == pytest.approx(3.0)


def test_only_the_references_asked_for_and_all_by_default():
    assert equilibrium.S_over_D(0.02, 0.04, 0.25, 1e-3, {"hec18_csu": {}}).keys() == {"HEC-18 CSU"}
    assert len(equilibrium.S_over_D(0.02, 0.04, 0.25, 1e-3)) == 3
    assert equilibrium.read_references("/nonexistent.csv") == {}


def test_the_coded_references_are_the_files_where_it_is_present():
    refs = equilibrium.read_references()
    if not refs:
        pytest.skip(f"{equilibrium.REFERENCES_CSV} is not on this machine")
    assert set(equilibrium.KNOWN) <= refs.keys()
