"""Bed profiles (postproc/bed/) on synthetic beds: no YADE, no OpenFOAM.

The synthetic bed is a random arrangement of d50 spheres at solid fraction 0.6: one
centre uniformly at random in each cell of a cubic lattice (stratified sampling:
realistic, sub-Poisson density fluctuations); centres kept >= r from the floor, the
side walls and the pile (those that would be nearer the pile are pushed out to r, the
wall layer of a real packing); tops <= T. Overlaps are allowed (the surface sums
volumes). A scour hole is a cone around the pile axis: every grain whose top is above
z_top(rho) = T - S + (rho - D/2) tan(30 deg) is removed, so the scour depth at the pile
face is S and falls off along a 30 degree slope.
"""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from figure_checks import assert_figure_png, kept_figures
from postproc import bed
from scour import case as case_mod

ROOT = Path(__file__).resolve().parents[2]
D50 = 1.0e-3
D = 10 * D50
L, W, H = 0.10, 0.05, 0.03
XP = 0.04
T = 6 * D50
SLOPE = math.tan(math.radians(30.0))


def make_case() -> dict:
    """cases/rigid-pile's structure (as case.json holds it), scaled to a 10 mm pile on a
    6 mm bed of 1 mm grains, with the sand-bed scene keys."""
    c = case_mod.load(ROOT / "cases" / "rigid-pile").as_dict()
    c["name"] = "synthetic-bed"
    c["domain"].update(min_m=[0.0, 0.0, 0.0], max_m=[L, W, H])
    c["pile"].update(diameter_m=D, x_m=XP)
    c["grains"]["diameter_m"] = D50
    c["scene"].update(kind="sand_bed", bed_thickness_m=T, bed_x_range_m=[0.0, L],
                      floor=False)
    return c


CASE = make_case()
GRID = bed.Grid.from_case(CASE)
PILE = bed.Pile.from_case(CASE)


def random_bed(seed=0, phi=0.6, h=T, x0=0.0, x1=L) -> dict:
    rng = np.random.default_rng(seed)
    r = 0.5 * D50
    s = D50 * (math.pi / 6 / phi) ** (1 / 3)
    spans = (x1 - x0, W - 2 * r, h - 2 * r)
    n = [max(1, round(a / s)) for a in spans]
    cell = [a / k for a, k in zip(spans, n)]
    idx = np.stack(np.meshgrid(*(np.arange(k) for k in n), indexing="ij"), -1).reshape(-1, 3)
    p = (idx + rng.random(idx.shape)) * cell + [x0, r, r]
    # the pile: drop centres inside it, push the ones within r of its surface out to r
    dx, dy = p[:, 0] - XP, p[:, 1] - W / 2
    rho = np.hypot(dx, dy)
    p = p[rho >= PILE.radius_m]
    dx, dy, rho = dx[rho >= PILE.radius_m], dy[rho >= PILE.radius_m], rho[rho >= PILE.radius_m]
    near = rho < PILE.radius_m + r
    scale = (PILE.radius_m + r) / rho[near]
    p[near, 0] = XP + dx[near] * scale
    p[near, 1] = W / 2 + dy[near] * scale
    return {"x": p[:, 0], "y": p[:, 1], "z": p[:, 2], "r": np.full(len(p), r)}


def select(g, keep) -> dict:
    return {k: v[keep] for k, v in g.items()}


def cone_hole(g, S) -> dict:
    rho = np.hypot(g["x"] - XP, g["y"] - W / 2)
    z_top = np.minimum(T, T - S + (rho - PILE.radius_m) * SLOPE)
    return select(g, g["z"] + g["r"] <= z_top)


def known_depth(x, y, S):
    rho = np.hypot(np.asarray(x) - XP, np.asarray(y) - W / 2)
    return np.clip(S - (rho - PILE.radius_m) * SLOPE, 0.0, None)


def surface(g, **kw):
    return bed.bed_surface(g["x"], g["y"], g["z"], g["r"], GRID, PILE, d50=D50, **kw)


@pytest.fixture(scope="module")
def flat():
    g = random_bed()
    return g, surface(g)


@pytest.fixture(scope="module")
def hole(flat):
    g0, z0 = flat
    g = cone_hole(g0, 3 * D50)
    return g, surface(g)


# ---- grid and case ---------------------------------------------------------------
def test_grid_from_the_case():
    g = GRID
    assert g.ny % 2 == 1 and g.hx == pytest.approx(g.hy)
    assert 1.7 * D50 < g.hx < 2.3 * D50
    assert g.y0 == 0.0 and g.y1 == pytest.approx(W)
    assert 0.0 <= g.x0 < g.hx and L - g.hx < g.x1 <= L + 1e-12       # inside the bed
    # the pile axis and the centreline are column centres
    assert np.min(np.abs(g.xc - XP)) < 1e-9 and np.min(np.abs(g.yc - W / 2)) < 1e-9
    assert PILE == bed.Pile(XP, W / 2, D)


def test_case_without_sand_bed_keys_uses_the_channel():
    c = make_case()
    del c["scene"]["bed_x_range_m"]
    g = bed.Grid.from_case(c)
    assert g.x0 >= 0.0 and g.x1 <= L + 1e-12 and g.x1 - g.x0 > L - 2 * g.hx


def test_open_fraction_masks_the_pile():
    f = bed.open_fraction(GRID, PILE)
    X, Y = GRID.centres()
    rho = np.hypot(X - XP, Y - W / 2)
    assert np.isnan(f[rho < PILE.radius_m]).all()
    assert np.all(f[rho >= PILE.radius_m] >= 0.45)
    assert np.all(f[rho > PILE.radius_m + GRID.hx] == 1.0)


# ---- bed surface -----------------------------------------------------------------
def test_flat_random_bed_is_flat_and_unscoured(flat):
    g, z = flat
    X, Y = GRID.centres()
    inside = np.hypot(X - XP, Y - W / 2) < PILE.radius_m
    assert np.isnan(z[inside]).all() and np.isfinite(z[~inside]).all()
    f = z[~inside]
    assert abs(f.mean() - T) < 0.5 * D50            # 0.3-0.5 d50 below the grain tops
    assert f.std() < 0.25 * D50
    assert np.quantile(np.abs(f - f.mean()), 0.99) < 0.5 * D50
    assert np.abs(f - f.mean()).max() < D50         # the extreme of ~1,200 columns
    level = bed.bed_level(z, GRID, PILE)
    depth, _ = bed.max_scour(z, GRID, PILE, level)
    assert depth < 0.75 * D50       # the deepest of ~400 noisy columns (20 seeds: <= 0.65)
    for v in bed.scour_at_samples(z, GRID, PILE, level).values():
        assert abs(v) < 0.5 * D50
    assert bed.far_field_change(z, z, GRID, PILE) == 0.0


def test_scour_hole_depth_and_place(flat, hole):
    _, z0 = flat
    _, z = hole
    S = 3 * D50
    level = bed.bed_level(z0, GRID, PILE)
    depth, (xm, ym) = bed.max_scour(z, GRID, PILE, level)
    assert depth == pytest.approx(S, abs=D50)
    assert math.hypot(xm - XP, ym - W / 2) < PILE.radius_m + 2 * GRID.hx
    # front, sides, back: the column at r = D/2 + 1 column, against the cone there
    pts = bed.sample_points(GRID, PILE)
    got = bed.scour_at_samples(z, GRID, PILE, level)
    X, Y = GRID.centres()
    for name, (px, py) in pts.items():
        c, ok = GRID.column_of(np.array([px]), np.array([py]))
        assert ok[0]
        want = known_depth(X.ravel()[c[0]], Y.ravel()[c[0]], S)
        assert 1.5 * D50 < want < S - 0.5 * D50
        assert got[name] == pytest.approx(want, abs=D50), name
    assert pts["front"][0] < XP and pts["back"][0] > XP and pts["side_left"][1] > W / 2
    # the whole hole: column by column within a grain, unbiased on the slope
    near = bed.near_pile_mask(GRID, PILE) & np.isfinite(z)
    err = (level - z - known_depth(X, Y, S))[near]
    assert np.abs(err).max() < D50
    assert abs(err.mean()) < 0.1 * D50
    # nothing changed beyond 3 D
    assert bed.far_field_change(z0, z, GRID, PILE) == 0.0
    assert bed.far_field_mask(GRID, PILE).sum() > 50


def test_an_empty_column_is_eroded_to_the_floor(flat):
    g, _ = flat
    X, Y = GRID.centres()
    j, i = GRID.ny // 2 + 6, 3 * GRID.nx // 4              # far downstream, off the axis
    xc, yc = X[j, i], Y[j, i]
    # no grain reaches into the column (its footprint)
    clear = ((np.abs(g["x"] - xc) < 0.5 * GRID.hx + g["r"])
             & (np.abs(g["y"] - yc) < 0.5 * GRID.hy + g["r"]))
    z = surface(select(g, ~clear))
    assert z[j, i] == 0.0
    assert np.isfinite(z[j, i + 2]) and z[j, i + 2] > T - D50
    # no grains at all: the floor everywhere but in the pile
    empty = {k: v[:0] for k, v in g.items()}
    ze = surface(empty)
    assert np.nanmax(np.abs(ze)) == 0.0 and np.isnan(ze).sum() == np.isnan(surface(g)).sum()


def test_a_floor_layer_of_scattered_grains_is_not_a_bed(flat):
    g, _ = flat
    rng = np.random.default_rng(3)
    # grains lying on the floor, 1 per 16 d50^2 (a strip swept nearly clean)
    n = int(L * W / (16 * D50 ** 2))
    sparse = {"x": rng.uniform(0, L, n), "y": rng.uniform(D50, W - D50, n),
              "z": np.full(n, 0.5 * D50), "r": np.full(n, 0.5 * D50)}
    z = surface(sparse)
    f = z[np.isfinite(z)]
    assert np.mean(f == 0.0) > 0.95          # a column holding two of them reads < 1 d50
    assert f.max() < D50


def test_suspended_grains_are_not_bed(flat):
    g, z0 = flat
    rng = np.random.default_rng(5)
    # a dense cloud 4 d50 above the bed over x in [0.07, 0.09] m, and single grains
    # hopping 1 d50 above it elsewhere
    m = 600
    cloud = {"x": rng.uniform(0.07, 0.09, m), "y": rng.uniform(D50, W - D50, m),
             "z": rng.uniform(T + 4 * D50, T + 5 * D50, m), "r": np.full(m, 0.5 * D50)}
    k = 30
    hop = {"x": rng.uniform(0.005, 0.025, k), "y": rng.uniform(D50, W - D50, k),
           "z": np.full(k, T + 1.5 * D50), "r": np.full(k, 0.5 * D50)}
    both = {key: np.concatenate([g[key], cloud[key], hop[key]]) for key in g}
    z = surface(both)
    assert np.nanmax(np.abs(z - z0)) < 0.05 * D50


def test_surface_follows_the_bed_height():
    g3 = random_bed(seed=7, h=3 * D50)
    g6 = random_bed(seed=7, h=6 * D50)
    z3, z6 = np.nanmean(surface(g3)), np.nanmean(surface(g6))
    assert z6 - z3 == pytest.approx(3 * D50, abs=0.25 * D50)


# ---- profiles --------------------------------------------------------------------
def test_profiles(flat, hole):
    _, z0 = flat
    _, z = hole
    level = bed.bed_level(z0, GRID, PILE)
    p = bed.profiles(z, GRID, PILE, z0, level)
    c, t = p["centreline"], p["transverse"]
    np.testing.assert_allclose(c["s_m"], GRID.xc)
    np.testing.assert_allclose(t["s_m"], GRID.yc)
    in_c = np.abs(c["s_m"] - XP) < PILE.radius_m
    in_t = np.abs(t["s_m"] - W / 2) < PILE.radius_m
    assert np.isnan(c["z_bed_m"][in_c]).all() and np.isfinite(c["z_bed_m"][~in_c]).all()
    assert np.isnan(t["dz_m"][in_t]).all() and np.isfinite(t["dz_m"][~in_t]).all()
    # on the centreline row, the profile is the row of the grid
    row = np.argmin(np.abs(GRID.yc - W / 2))
    np.testing.assert_allclose(c["z_bed_m"][~in_c], z[row][~in_c])
    # the hole: dz ~ -known depth at the first column upstream of the pile
    front = np.nonzero(~in_c & (c["s_m"] < XP))[0][-1]
    want = known_depth(c["s_m"][front], W / 2, 3 * D50)
    assert -c["dz_m"][front] == pytest.approx(want, abs=D50)
    # between two rows: linear interpolation
    at = GRID.yc[2] + 0.25 * GRID.hy
    s, v = bed.line_profile(np.add.outer(GRID.yc, 0 * GRID.xc), GRID, "x", at)
    np.testing.assert_allclose(v, at)


def test_scour_depth_now_for_the_progress_line(hole):
    g, z = hole
    got = bed.scour_depth_now(CASE, g["x"], g["y"], g["z"], g["r"])
    assert got == pytest.approx(bed.max_scour(z, GRID, PILE)[0])
    assert got == pytest.approx(3 * D50, abs=D50)


def test_numeric_core_imports_without_plotting_or_vtk():
    code = ("import sys; from postproc import bed; "
            "assert 'pyvista' not in sys.modules and 'matplotlib' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True)


# ---- run directory ---------------------------------------------------------------
def write_snapshot(path: Path, g) -> None:
    n = len(g["x"])
    a = np.column_stack([np.arange(n), g["x"], g["y"], g["z"], g["r"]])
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, a, delimiter=",", header="id,x_m,y_m,z_m,r_m", comments="",
               fmt=["%d", "%.17g", "%.17g", "%.17g", "%.17g"])


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, flat, hole):
    d = tmp_path_factory.mktemp("run")
    (d / "case.json").write_text(json.dumps(CASE))
    write_snapshot(d / "yade" / "grains" / "0.csv", flat[0])
    write_snapshot(d / "yade" / "grains" / "1.0.csv", hole[0])
    return d


def test_snapshots_and_reader(tmp_path):
    g = tmp_path / "yade" / "grains"
    g.mkdir(parents=True)
    for name in ("10.csv", "0.csv", "0.5.csv", "2.csv", "notes.csv", "1.csv.tmp"):
        (g / name).write_text("id,x_m,y_m,z_m,r_m\n")
    assert [s[1] for s in bed.snapshots(tmp_path)] == ["0", "0.5", "2", "10"]
    empty = bed.read_grains(g / "0.csv")
    assert empty["x_m"].shape == (0,)
    (g / "1.csv").write_text("id,x_m,y_m,z_m,r_m\n7,0.1,0.2,0.3,0.0005\n")
    one = bed.read_grains(g / "1.csv")
    assert one["id"].tolist() == [7] and one["r_m"].tolist() == [0.0005]


def test_scour_history(run_dir):
    rows = bed.scour_history(run_dir)
    assert [r[0] for r in rows] == [0.0, 1.0]
    assert len(rows[0]) == len(bed.HISTORY_COLUMNS)
    assert max(abs(v) for v in rows[0][1:]) < 0.6 * D50
    front, left, right, back, smax = rows[1][1:]
    assert smax == pytest.approx(3 * D50, abs=D50)
    assert min(front, left, right, back) > 1.0 * D50 and max(front, left, right, back) <= smax


def test_export_bed_writes_every_file(run_dir):
    import pyvista as pv
    with kept_figures() as figs:
        out = bed.export_bed(run_dir, formats="csv,vtk,png")
        change, profiles, history = figs
        # what the figures drew: the deepest point, each history column, each profile
        (mark,) = [ln for ln in change.axes[0].get_lines()
                   if ln.get_label().startswith("max scour")]
        assert [mark.get_xdata()[0], mark.get_ydata()[0]] == \
            out["metrics"]["max_scour_location_m"]
        hist = np.array(bed.scour_history(run_dir))
        drawn = history.axes[0].get_lines()[:len(bed.HISTORY_COLUMNS) - 1]
        for k, ln in enumerate(drawn, start=1):
            np.testing.assert_allclose(ln.get_xdata(), hist[:, 0])
            np.testing.assert_allclose(ln.get_ydata(), hist[:, k])
        drawn_profiles = {ax.get_title(): [ln for ln in ax.get_lines()
                                           if ln.get_label() == "t = 1 s"][0]
                          for ax in profiles.axes}
    d = run_dir / "bed"
    assert Path(out["out_dir"]) == d and out["times"] == ["1.0"]
    want = {"z_bed_1.0.csv", "profiles_1.0.csv", "scour_history.csv", "bed_1.0.vts",
            "grains_1.0.vtp", "bed_change_1.0.png", "profiles_1.0.png",
            "scour_history.png", "metrics_bed.json"}
    assert want <= {p.name for p in d.iterdir()} and set(out["files"]) == want
    assert not [p for p in d.iterdir() if ".tmp" in p.name]
    # CSV contents
    zc = np.genfromtxt(d / "z_bed_1.0.csv", delimiter=",", names=True)
    assert zc.dtype.names == ("x_m", "y_m", "z_bed_m", "dz_m") and len(zc) == GRID.nx * GRID.ny
    assert np.nanmin(zc["dz_m"]) < -2 * D50
    lines = (d / "profiles_1.0.csv").read_text().splitlines()
    assert lines[0] == "profile,s_m,z_bed_m,dz_m"
    assert {ln.split(",")[0] for ln in lines[1:]} == {"centreline", "transverse"}
    assert set(drawn_profiles) == {"centreline", "transverse"}
    for name, ln in drawn_profiles.items():
        rows = [[float(v) for v in r.split(",")[1:3]] for r in lines[1:] if r.startswith(name)]
        np.testing.assert_allclose(np.column_stack([ln.get_xdata(), ln.get_ydata()]), rows)
    hist = np.genfromtxt(d / "scour_history.csv", delimiter=",", names=True)
    assert hist.dtype.names == bed.HISTORY_COLUMNS and hist["t_s"].tolist() == [0.0, 1.0]
    # VTK and PNG open
    sg = pv.read(d / "bed_1.0.vts")
    assert sg.n_points == GRID.nx * GRID.ny and "dz_m" in sg.point_data
    assert sg.dimensions[:2] == (GRID.nx, GRID.ny)
    np.testing.assert_allclose(np.asarray(sg.point_data["z_bed_m"]), zc["z_bed_m"])
    cloud = pv.read(d / "grains_1.0.vtp")
    assert cloud.n_points == len(bed.read_grains(run_dir / "yade/grains/1.0.csv")["x_m"])
    assert "radius_m" in cloud.point_data
    aspect = (GRID.y1 - GRID.y0) / (GRID.x1 - GRID.x0)
    for png, size in (("bed_change_1.0.png", (10, max(3.0, 10 * aspect) + 1.0)),
                      ("profiles_1.0.png", (9, 7)), ("scour_history.png", (8, 4.5))):
        assert_figure_png(d / png, size, 120)
    # metrics
    m = json.loads((d / "metrics_bed.json").read_text())
    assert m == json.loads(json.dumps(out["metrics"]))
    assert m["max_scour_depth_m"] == pytest.approx(3 * D50, abs=D50)
    assert m["far_field_bed_change_m"] == 0.0 and m["far_field_columns"] > 50
    assert m["d50_m"] == D50 and m["pile_diameter_m"] == D
    x, y = m["max_scour_location_m"]
    assert math.hypot(x - XP, y - W / 2) < PILE.radius_m + 2 * GRID.hx
    assert m["scour_depth_front_m"] == pytest.approx(rows_front(run_dir))
    assert m["bed_level_source"].startswith("far-field mean of the t = 0")
    assert abs(m["bed_level_minus_thickness_m"]) < 0.5 * D50
    assert m["grains_initial"] > m["grains"] > 0


def rows_front(run_dir):
    return bed.scour_history(run_dir)[-1][1]


def test_export_all_times_and_formats(run_dir, tmp_path):
    out = bed.export_bed(run_dir, formats=("csv",), out_dir=tmp_path / "o", times="all")
    names = {p.name for p in (tmp_path / "o").iterdir()}
    assert {"z_bed_0.csv", "z_bed_1.0.csv", "profiles_0.csv", "scour_history.csv"} <= names
    assert not any(n.endswith((".png", ".vts", ".vtp")) for n in names)
    assert out["times"] == ["0", "1.0"]
    z0 = np.genfromtxt(tmp_path / "o" / "z_bed_0.csv", delimiter=",", names=True)
    assert np.nanmax(np.abs(z0["dz_m"])) == 0.0
    with pytest.raises(ValueError, match="unknown"):
        bed.export_bed(run_dir, formats="csv,stl")


def test_not_a_pile_channel(tmp_path):
    c = case_mod.load(ROOT / "cases" / "settling_cloud").as_dict()
    (tmp_path / "case.json").write_text(json.dumps(c))
    with pytest.raises(ValueError, match="pile_channel"):
        bed.metrics_bed(tmp_path)


def test_without_an_initial_snapshot_the_level_is_the_bed_thickness(tmp_path, hole):
    (tmp_path / "case.json").write_text(json.dumps(CASE))
    write_snapshot(tmp_path / "yade" / "grains" / "1.0.csv", hole[0])
    m = bed.metrics_bed(tmp_path)
    assert m["bed_level_source"].startswith("scene.bed_thickness_m")
    assert m["bed_level_initial_m"] == T and m["dz_reference"] == "bed level"
    # the grain tops: the surface's 0.3-0.4 d50 below them adds to the depth
    assert 3 * D50 < m["max_scour_depth_m"] < 4.5 * D50


def test_scour_below_the_far_field_ignores_a_whole_bed_rise(tmp_path, flat, hole):
    """A bed that rises as a whole after release (the demo's deposited bed does, by
    about 0.5 d50) makes the scour below the initial level shallower; the scour below
    the far field's current level keeps the hole's own depth."""
    (tmp_path / "case.json").write_text(json.dumps(CASE))
    write_snapshot(tmp_path / "yade" / "grains" / "0.csv", flat[0])
    raised = dict(hole[0], z=hole[0]["z"] + 1.0 * D50)
    write_snapshot(tmp_path / "yade" / "grains" / "1.0.csv", raised)
    m = bed.metrics_bed(tmp_path)
    assert m["far_field_bed_change_mean_m"] == pytest.approx(D50, abs=0.1 * D50)
    assert m["max_scour_depth_m"] == pytest.approx(2 * D50, abs=D50)
    assert m["max_scour_below_far_field_m"] == pytest.approx(3 * D50, abs=D50)
    assert m["max_scour_below_far_field_m"] - m["max_scour_depth_m"] == pytest.approx(
        D50, abs=0.1 * D50)
