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


@pytest.mark.parametrize("case,over", [("rigid-pile", []),
                                       ("channel-body-force", ['scene.kind="single_sphere"'])])
def test_a_body_force_is_refused_on_a_pile_channel_and_with_grains(case, over):
    from scour import case as case_mod
    from scour.core.paths import resolve_case
    with pytest.raises(case_mod.CaseError, match="flow.body_force_m_s2"):
        case_mod.load(resolve_case(case), ["flow.body_force_m_s2=[0.01, 0.0, 0.0]"] + over)
