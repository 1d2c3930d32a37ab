"""Sub-model switches that change the wire or the fluid source, not the physics:
point forces vs YADE's Gaussian-sum exchange, explicit vs semi-implicit drag."""
import numpy as np
import pytest

from postproc import readers

SHORT = ["run.end_time_s=0.003", "run.write_interval_s=0.003", "run.fluid_ranks=2",
         "scene.centre_m=[0.0, 0.0, 5e-6]"]


def test_gaussian_sum_exchange_equals_point_forces(run_case, tmp_path):
    a = run_case("stokes_settling", *SHORT, out=tmp_path / "point")
    b = run_case("stokes_settling", *SHORT, 'coupling.force_exchange="gaussianSum"',
                 out=tmp_path / "gauss")
    ta, tb = readers.read_trajectory(a), readers.read_trajectory(b)
    assert np.abs(ta["vz_m_s"][-1]) > 0
    assert np.array_equal(ta["vz_m_s"], tb["vz_m_s"])


@pytest.mark.parametrize("treatment", ["semiImplicit"])
def test_semi_implicit_drag_keeps_a_resting_bed_at_rest(run_case, treatment):
    d = run_case("resting_bed", f'coupling.drag_treatment="{treatment}"')
    p = readers.read_particles(d)
    B = 1000.0 * np.pi * p["d_m"] ** 3 / 6 * 9.81
    assert np.max(np.abs(p["F_z_N"] / B - 1)) < 0.01
    assert np.linalg.norm(readers.read_field(d, "U"), axis=1).max() < 1e-6


def test_semi_implicit_drag_settles_at_the_same_speed(run_case, tmp_path):
    over = ["run.end_time_s=0.003", "run.write_interval_s=0.003"]
    a = run_case("stokes_settling", *over, out=tmp_path / "explicit")
    b = run_case("stokes_settling", *over, 'coupling.drag_treatment="semiImplicit"',
                 out=tmp_path / "implicit")
    va, vb = readers.read_trajectory(a)["vz_m_s"][-1], readers.read_trajectory(b)["vz_m_s"][-1]
    print(f"explicit {va:.6e}, semi-implicit {vb:.6e} m/s")
    assert abs(vb / va - 1) < 5e-3
