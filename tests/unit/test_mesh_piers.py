"""A square pier and two piles in tandem in the pile channel's O-grid (pile.shape,
pile.count, pile.spacing_m, pile.n_between; scour/case/pile_mesh.py): the layout, the
counts, the one-line refusals, and that the one-circle mesh is the one it always was.
The real meshes through blockMesh + checkMesh and a coupled example are in
tests/integration/test_piers.py."""
import math

import pytest

from common_cases import D, small_mesh
from conftest import ROOT
from scour import case as case_mod
from scour.case import pile_mesh as mp
from scour.foam import block_mesh


def _quad_area(pts):
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = pts
    return 0.5 * abs((x0 - x2) * (y1 - y3) - (x1 - x3) * (y0 - y2))


def _bed_area(pm):
    """Area of the bed patch's faces taken as straight-edged quads (exact for a square)."""
    t = mp.topology(pm)
    v = t["vertices"]
    faces = dict((n, f) for n, _, f in t["patches"])["bed"]
    return sum(_quad_area([v[i][:2] for i in f]) for f in faces)


def _cells(pm):
    return sum(n[0] * n[1] * n[2] for _, n, _ in mp.topology(pm)["blocks"])


# ---- the square pier ---------------------------------------------------------------------
def test_square_pier_has_straight_edges_and_its_corners_on_the_diagonals():
    pm = small_mesh(shape="square")
    t = mp.topology(pm)
    assert t["arcs"] == [] and len(t["blocks"]) == 12 and len(t["vertices"]) == 40
    inner = {(round(x, 12), round(y, 12)) for x, y, _ in t["vertices"][16:20]}
    R = D / 2
    assert inner == {(round(pm.x_m + sx * R, 12), round(pm.y_m + sy * R, 12))
                     for sx in (-1, 1) for sy in (-1, 1)}
    # the pier is cut out exactly: bed = channel minus one D x D square
    assert _bed_area(pm) == pytest.approx(pm.L_m * pm.W_m - D * D, rel=1e-12)
    # same blocks and cells as the circle; its faces are parallel to the O-grid square
    assert mp.cell_count(pm) == mp.cell_count(small_mesh()) == _cells(pm)
    h = mp.first_cell_heights(pm)
    assert h["pile_min_m"] == h["pile_max_m"] == mp.first_cell_heights(small_mesh())["pile_min_m"]
    assert h["pile_perimeter_m"] == pytest.approx(D / pm.q)


# ---- two piles in tandem -----------------------------------------------------------------
@pytest.mark.parametrize("shape", ["circle", "square"])
def test_tandem_layout_and_counts(shape):
    s = 4 * D
    pm = small_mesh(L_m=14 * D, count=2, spacing_m=s, n_between=7, shape=shape)
    t = mp.topology(pm)
    q = pm.q
    nx = pm.n_upstream + q + 7 + q + pm.n_downstream
    expected = pm.nz * (2 * pm.n_radial * pm.n_perimeter + nx * (2 * pm.n_side + q) - 2 * q * q)
    assert mp.cell_count(pm) == expected == _cells(pm)
    assert len(t["blocks"]) == 3 * 6 - 2 + 8          # 6 x columns, 2 O-grids of 4
    assert len(t["vertices"]) == 2 * (7 * 4 + 8)
    assert len(t["arcs"]) == (16 if shape == "circle" else 0)
    xs = sorted({round(x, 12) for x, _, _ in t["vertices"][:28]})
    a, x1, x2 = pm.a_m, pm.x_m, pm.x_m + s
    assert xs == sorted(round(v, 12) for v in
                        (0.0, x1 - a, x1 + a, 0.5 * (x1 + x2), x2 - a, x2 + a, pm.L_m))
    if shape == "square":
        assert _bed_area(pm) == pytest.approx(pm.L_m * pm.W_m - 2 * D * D, rel=1e-12)
    else:   # each pile's 4 points on its own circle
        for p, xc in enumerate((x1, x2)):
            for x, y, _ in t["vertices"][28 + 4 * p:32 + 4 * p]:
                assert math.hypot(x - xc, y - pm.y_m) == pytest.approx(D / 2)
    # both piles are the one wall patch `pile`: 4 ring blocks' inner faces each, 2 layers
    # of blocks (bed, top) over 16 + 8 blocks
    patches = {n: f for n, _, f in t["patches"]}
    assert len(patches["pile"]) == 8 and len(patches["bed"]) == len(t["blocks"])
    assert len(patches["inlet"]) == 3 and len(patches["outlet"]) == 3
    # the gap's halves start at the ring's outer cell at each square
    g = mp.outer_gradings(pm)
    ring_last = mp.cell_sizes(a - pm.R_m, pm.n_radial, pm.radial_grading)[-1]
    half = 0.5 * (s - 2 * a)
    assert mp.cell_sizes(half, 3, g["between_first"])[0] == pytest.approx(ring_last, rel=1e-9)
    assert mp.cell_sizes(half, 4, g["between_second"])[0] == pytest.approx(ring_last, rel=1e-9)


# ---- refusals ------------------------------------------------------------------------------
@pytest.mark.parametrize("kw, words", [
    (dict(count=2, spacing_m=2 * D, L_m=14 * D),
     ["spacing_m = 1.072 m", "no room between", "allowed range [1.34, 10000] m"]),
    (dict(count=2, spacing_m=0.0), ["spacing_m = 0.0 m", "allowed range [1.34"]),
    (dict(spacing_m=4 * D), ["spacing_m = 2.144 m", "count = 1", "[0.0, 0.0]"]),
    (dict(count=2, spacing_m=10 * D, L_m=14 * D), ["x_m = ", "outside the channel", "allowed range"]),
    (dict(count=2, spacing_m=8 * D, x_m=1.5 * D), ["L_m = ", "too short for the piles"]),
    (dict(count=3), ["count = 3", "[1, 2]"]),
    (dict(shape="hexagon"), ["shape = 'hexagon'", "'circle', 'square'"]),
    (dict(count=2, spacing_m=4 * D, L_m=14 * D, n_between=1), ["n_between = 1", "[2, 100000]"]),
])
def test_refusals_name_the_parameter_and_the_range(kw, words):
    with pytest.raises(mp.PileMeshError) as e:
        small_mesh(**kw)
    msg = str(e.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg, (w, msg)


PIER = ROOT / "cases" / "script-pier"


@pytest.mark.parametrize("over, words", [
    (["pile.count=2", "pile.spacing_m=0.03"],
     ["pile.spacing_m = 0.03 m", "no room between", "allowed range [0.05, 10000] m"]),
    (["pile.count=2", "pile.spacing_m=0.19"], ["pile.x_m = 0.1 m", "allowed range"]),
    (["pile.shape=\"round\""], ["pile.shape = 'round'", "'circle', 'square'"]),
    (["pile.count=3"], ["pile.count = 3", "[1, 2]"]),
])
def test_case_keys_are_named(over, words):
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(PIER, over)
    msg = str(e.value)
    assert "\n" not in msg and "PileMesh" not in msg
    for w in words:
        assert w in msg, (w, msg)


@pytest.mark.parametrize("over, key", [(["pile.shape=\"square\""], "pile.shape = 'square'"),
                                       (["pile.count=2", "pile.spacing_m=0.1"], "pile.count = 2")])
def test_scour_run_with_a_sand_bed_refuses_them_in_one_line(over, key):
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "scour-tiny", over)
    msg = str(e.value)
    assert "\n" not in msg and msg.startswith(key) and "scour fluid-case" in msg


def test_the_yade_side_and_the_bed_measures_refuse_them_too():
    c = case_mod.load(ROOT / "cases" / "scour-tiny").as_dict()
    c["pile"]["shape"] = "square"
    from postproc.bed.geometry import Pile
    with pytest.raises(case_mod.CaseError, match="one circular pile"):
        Pile.from_case(c)


def test_shipped_fluid_cases_and_their_courant_numbers():
    pier = case_mod.load(PIER)
    assert pier.pile.shape == "square" and pier.n_cells == 6400
    co, u, cell = pier.courant()
    h = mp.first_cell_heights(pier.pile_mesh())
    assert cell in (h["pile_perimeter_m"], h["pile_min_m"]) and co < pier.run.cfl_max
    tandem = case_mod.load(ROOT / "cases" / "script-tandem")
    pm = tandem.pile_mesh()
    assert pm.count == 2 and pm.xs_m == (0.08, 0.16) and tandem.n_cells == mp.cell_count(pm)


# ---- the one-circle mesh is unchanged ------------------------------------------------------
def test_one_circle_dict_names_no_new_field():
    text = block_mesh.render_block_mesh_dict(small_mesh())
    for name in block_mesh.LATER_FIELDS:
        assert f"{name}=" not in text
    assert "shape='square'" in block_mesh.render_block_mesh_dict(small_mesh(shape="square"))
