"""Pile mesh (scour/case/pile_mesh.py, scour/foam/block_mesh.py) and channel inflow profile
(scour/foam/inflow_profile.py).

Fast checks of the formulas and the refusals; the small real mesh through blockMesh +
checkMesh is in tests/integration/test_foam_tools.py.
"""
import math
import re

import numpy as np
import pytest

from common_cases import D, H, V, small_mesh
from scour.case import pile_mesh as mp
from scour.foam import block_mesh
from scour.foam import inflow_profile as ip


# ---- counts, gradings, resolution ----------------------------------------------------
def test_cell_count_formula():
    for pm in (small_mesh(), small_mesh(n_perimeter=44, n_radial=9, nz=3, n_side=7),
               mp.roulund_preset("coarse"), mp.roulund_preset("paper")):
        q = pm.n_perimeter // 4
        expected = pm.nz * (pm.n_radial * pm.n_perimeter
                            + (pm.n_upstream + q + pm.n_downstream) * (2 * pm.n_side + q) - q * q)
        assert mp.cell_count(pm) == expected
        blocks = mp.topology(pm)["blocks"]
        assert len(blocks) == 12
        assert sum(n[0] * n[1] * n[2] for _, n, _ in blocks) == expected
    assert mp.cell_count(small_mesh()) == 6 * (6 * 32 + (5 + 8 + 10) * (10 + 8) - 64)


def test_presets_sizes():
    counts = {lv: mp.cell_count(mp.roulund_preset(lv)) for lv in ("coarse", "medium", "fine")}
    assert counts["coarse"] < counts["medium"] < counts["fine"]
    assert 30_000 <= counts["coarse"] <= 60_000
    assert mp.roulund_preset() == mp.roulund_preset("coarse") == mp.PileMesh()
    paper = mp.roulund_preset("paper")
    assert paper.n_perimeter == 32
    assert abs(paper.L_m / D - 120) < 1e-9 and abs(paper.W_m / D - 80) < 1e-9
    assert abs(mp.cell_count(paper) - 853_000) < 0.01 * 853_000


def test_grading_arithmetic():
    h = mp.cell_sizes(2.0, 10, 7.0)
    assert math.isclose(sum(h), 2.0, rel_tol=1e-12)
    assert math.isclose(h[-1] / h[0], 7.0, rel_tol=1e-12)
    g = mp.grading_for_first_cell(2.0, 10, h[0])
    assert math.isclose(g, 7.0, rel_tol=1e-9)
    assert mp.grading_for_first_cell(1.0, 10, 0.5) == 1.0          # uniform is finer already
    pm = small_mesh()
    fc = mp.first_cell_heights(pm)
    assert math.isclose(fc["bed_m"], mp.cell_sizes(H, 6, 5.0)[0], rel_tol=1e-12)
    assert math.isclose(fc["pile_max_m"] / fc["pile_min_m"],
                        (math.sqrt(2) * D - D / 2) / (D - D / 2), rel_tol=1e-12)
    # None gradings: the outer strips start with the ring's outermost axis cell
    ring_last = mp.cell_sizes(pm.a_m - pm.R_m, pm.n_radial, pm.radial_grading)[-1]
    g = mp.outer_gradings(pm)
    assert math.isclose(mp.cell_sizes(pm.x_m - pm.a_m, pm.n_upstream, g["upstream"])[0],
                        ring_last, rel_tol=1e-9)
    assert mp.outer_gradings(small_mesh(side_grading=3.0))["side"] == 3.0


def test_dict_structure():
    d = block_mesh.block_mesh_dict(small_mesh())
    assert len(d["vertices"]) == 40 and len(d["blocks"]) == 12 and len(d["edges"]) == 8
    names = d["boundary"][0::2]
    assert names == list(mp.PATCH_NAMES)
    types = {n: b["type"] for n, b in zip(names, d["boundary"][1::2])}
    assert types == {"inlet": "patch", "outlet": "patch", "sides": "symmetry", "bed": "wall",
                     "top": "symmetry", "pile": "wall"}
    text = block_mesh.render_block_mesh_dict(small_mesh(sides_type="patch"))
    assert "FoamFile" in text and "arc 16 17" in text
    assert re.search(r"sides\s*\{\s*type patch;", text)


# ---- refusals --------------------------------------------------------------------------
def test_refuses_n_perimeter_12():
    with pytest.raises(ValueError, match=r"n_perimeter = 12 .*\[16, 4096\]"):
        small_mesh(n_perimeter=12)


@pytest.mark.parametrize("kw, words", [
    (dict(n_perimeter=18), ["n_perimeter = 18", "multiple of 4"]),
    (dict(D_m=-0.5), ["D_m = -0.5 m", "(0, 100.0]"]),
    (dict(H_m=0.0), ["H_m = 0.0 m"]),
    (dict(x_m=0.6), ["x_m = 0.6 m", "allowed range [0.67", "O-grid"]),
    (dict(x_m=9.5 * D), ["x_m = ", "allowed range"]),
    (dict(W_m=2.4 * D), ["W_m = ", "too narrow", "allowed range [1.34"]),
    (dict(L_m=2 * D, x_m=D), ["L_m = 1.072 m", "too short"]),
    (dict(nz=0), ["nz = 0", "[1, 10000]"]),
    (dict(n_radial=4.0), ["n_radial = 4.0", "integer"]),
    (dict(z_grading=0.5), ["z_grading = 0.5", "[1.0, 1000.0]"]),
    (dict(square_half_width_over_D=0.55), ["square_half_width_over_D = 0.55", "[0.75, 10.0]"]),
    (dict(top_type="wall"), ["top_type = 'wall'", "'symmetry', 'patch'"]),
    (dict(L_m=float("nan")), ["L_m = nan", "finite"]),
])
def test_refusals_name_parameter_value_and_range(kw, words):
    with pytest.raises(ValueError) as e:
        small_mesh(**kw)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


# ---- inflow profile ----------------------------------------------------------------------
def test_profile_depth_average_is_V():
    p = ip.LogLawInflow(V, H)
    # independent quadrature (trapezoid on a fine geometric grid), not the closed form
    z = np.concatenate([[0.0], np.geomspace(1e-10, H, 400_001)])
    u = p.u(z)
    mean = np.sum(0.5 * (u[1:] + u[:-1]) * np.diff(z)) / H
    assert abs(mean - V) < 1e-6 * V
    assert abs(p.depth_mean_u() - V) < 1e-12
    # u* of the smooth-bed log law: V/u* = (ln(E u* H/nu) - 1)/kappa up to the sublayer
    assert 0.0125 < p.u_star < 0.014
    assert math.isclose(p.z0_m, 1e-6 / (9.8 * p.u_star))
    # face means over any partition of the depth carry the same flux
    edges = np.array(mp.z_nodes(small_mesh()))
    fm = p.mean_u(edges[:-1], edges[1:])
    assert abs(np.sum(fm * np.diff(edges)) - V * H) < 1e-12


def test_profile_shape():
    p = ip.LogLawInflow(V, H)
    z = np.geomspace(1e-7, H, 2000)
    u = p.u(z)
    assert np.all(u > 0) and np.all(np.diff(u) > 0)
    zp = z * p.u_star / 1e-6
    lam = zp < p.y_plus_lam
    assert np.allclose(u[lam], p.u_star * zp[lam])
    # continuous where the sublayer meets the log law
    zl = p.y_plus_lam * 1e-6 / p.u_star
    assert math.isclose(float(p.u(zl * (1 - 1e-12))), float(p.u(zl * (1 + 1e-12))), rel_tol=1e-9)
    k, w = p.k(z), p.omega(z)
    assert np.all(k > 0) and np.all(np.diff(k) <= 0)
    assert math.isclose(float(p.k(0.0)), p.u_star ** 2 / 0.3)
    assert math.isclose(float(p.k(H)), 0.2 * p.u_star ** 2 / 0.3)
    assert np.all(w > 0) and np.all(np.diff(w) < 0)
    # below the k floor, nut = k/omega_log = kappa u* z (1 - z/H), omega_vis blended in
    zz = np.array([0.001, 0.01, 0.1, 0.3])
    vis_over_log = 9.84 / (zz * p.u_star / 1e-6)
    assert np.allclose(p.nut(zz) * np.sqrt(1 + vis_over_log ** 2),
                       0.41 * p.u_star * zz * (1 - zz / H), rtol=1e-12)


def test_profile_refusals():
    with pytest.raises(ValueError, match="V_m_s = -1"):
        ip.LogLawInflow(-1.0, H)
    with pytest.raises(ValueError, match="no log layer"):
        ip.LogLawInflow(1e-4, 1e-3)


def test_nonuniform_list_text():
    s = ip.nonuniform_list([[1.0, 0.0, 0.0], [0.5, 0.0, 0.0]])
    assert s.startswith("nonuniform List<vector>\n2\n(\n(1.0 0.0 0.0)\n(0.5 0.0 0.0)\n)")
    assert ip.nonuniform_list([0.1, 0.2]).startswith("nonuniform List<scalar>\n2\n(\n0.1\n0.2\n)")
