"""A body force alone drives the fluid (flow.body_force_m_s2): plane Poiseuille flow in
a box periodic in x and y between two walls (cases/channel-body-force), against its
exact profile u(z) = g z (h - z) / (2 nu). Fluid only (scourFluidFoam), about 1 s."""
import numpy as np
import pytest

from postproc import readers

H_M, NU_M2_S, G_M_S2 = 0.01, 1.0e-4, 0.01


def _profile(run_case, tmp_path, nz):
    d = run_case("channel-body-force", f"domain.cells=[1, 1, {nz}]", out=tmp_path / f"nz{nz}")
    ux = readers.read_field(d, "U")[:, 0]
    z = (np.arange(nz) + 0.5) * H_M / nz
    return ux, G_M_S2 * z * (H_M - z) / (2 * NU_M2_S)


def test_the_body_force_drives_plane_poiseuille_flow(run_case, tmp_path):
    ux, exact = _profile(run_case, tmp_path, 20)
    u_max = exact.max()
    # 1 s = 1 h^2/nu: the slowest start-up mode has decayed to exp(-pi^2) = 5e-5
    assert np.max(np.abs(ux - exact)) < 0.01 * u_max
    assert np.allclose(ux, ux[::-1], rtol=0, atol=1e-9 * u_max)   # symmetric about h/2
    # the error is the finite volumes' wall offset, second order: 4x less on 2x the cells
    e20 = np.max(np.abs(ux - exact))
    ux40, exact40 = _profile(run_case, tmp_path, 40)
    e40 = np.max(np.abs(ux40 - exact40))
    assert 3.5 < e20 / e40 < 4.5


def test_without_a_body_force_the_channel_stays_at_rest(run_case, tmp_path):
    d = run_case("channel-body-force", "flow.body_force_m_s2=[0.0, 0.0, 0.0]",
                 out=tmp_path / "rest")
    assert not (d / "fluid" / "constant" / "bodyForce").exists()
    assert np.abs(readers.read_field(d, "U")).max() < 1e-12


def test_a_body_force_on_a_pile_channel_is_refused():
    from scour import case as case_mod
    from scour.core.paths import resolve_case
    with pytest.raises(case_mod.CaseError, match="flow.body_force_m_s2"):
        case_mod.load(resolve_case("rigid-pile"), ["flow.body_force_m_s2=[0.01, 0.0, 0.0]"])


# a neutral 0.5 mm sphere in the channel widened to 8 x 8 mm, off the cells' corners
# (with the centroid fluid fraction a grain on a corner changes cell on a 1e-12 m move,
# and the displacement flow's d(eps)/dt of that jump blew the fluid up); its spin's
# relaxation time (4.2e-5 s) is below half the 1e-4 s exchange, so its torque is off
SPHERE = ['domain.max_m=[0.008, 0.008, 0.01]', 'domain.cells=[8, 8, 20]',
          'scene.kind="single_sphere"', 'scene.centre_m=[0.00413, 0.00427, 0.00511]',
          'grains.diameter_m=5e-4', 'grains.rho_kg_m3=1000.0', 'grains.contact_time_s=1e-3',
          'coupling.drag_treatment="semiImplicit"', 'coupling.dt_fluid_s=1e-4',
          'coupling.rotational_drag=false', 'run.end_time_s=0.3', 'run.write_interval_s=0.3']


def test_a_neutral_sphere_is_carried_at_the_fluids_speed(run_case, tmp_path):
    """The coupled solver (scourFoam) with the body force: the sphere, pushed by nothing
    but the fluid's drag, moves at the fluid's velocity at its height."""
    d = run_case("channel-body-force", *SPHERE, out=tmp_path / "sphere")
    tr = readers.read_trajectory(d)
    U = readers.read_field(d, "U").reshape(20, 8, 8, 3)       # z slowest, x fastest
    z = (np.arange(20) + 0.5) * H_M / 20
    u_at = np.interp(tr["z_m"][-1], z, U[:, :, :, 0].mean(axis=(1, 2)))
    zg = tr["z_m"][-1]
    # the flow is up: at 0.3 s = 0.3 h^2/nu the start-up's slowest mode is down to about
    # exp(-0.3 pi^2) = 5 % of the steady Poiseuille speed
    assert u_at > 0.9 * G_M_S2 * zg * (H_M - zg) / (2 * NU_M2_S)
    assert abs(tr["vx_m_s"][-1] / u_at - 1) < 0.02
    assert abs(tr["z_m"][-1] - 0.00511) < 1e-6 and abs(tr["vy_m_s"][-1]) < 1e-3 * u_at


def test_a_slip_top_makes_it_an_open_channel(run_case, tmp_path):
    """domain.slip_faces = 'zmax': the free surface as a shear-free lid, so the profile
    is the half parabola u(z) = g z (2 h - z) / (2 nu) (4 s = 4 h^2/nu: the slowest
    mode, decaying as exp(-pi^2 nu t / (4 h^2)), is down to 5e-5)."""
    d = run_case("channel-body-force", 'domain.slip_faces="zmax"', "run.end_time_s=4.0",
                 "run.write_interval_s=2.0", out=tmp_path / "open")
    ux = readers.read_field(d, "U")[:, 0]
    z = (np.arange(20) + 0.5) * H_M / 20
    exact = G_M_S2 * z * (2 * H_M - z) / (2 * NU_M2_S)
    assert np.max(np.abs(ux - exact)) < 0.002 * exact.max()
    assert ux[-1] > ux[-2]                  # no wall at the top: fastest at the surface


@pytest.mark.parametrize("over,words", [
    (['domain.slip_faces="ztop"'], "no face of the box"),
    (['domain.slip_faces="xmax"'], "cyclic face is no wall"),
    (['domain.slip_faces="zmax"', "domain.wall_velocity_zmax_m_s=[0.1, 0.0, 0.0]"],
     "not both")])
def test_bad_slip_faces_are_refused(over, words):
    from scour import case as case_mod
    from scour.core.paths import resolve_case
    with pytest.raises(case_mod.CaseError, match=words):
        case_mod.load(resolve_case("channel-body-force"), over)
