"""Pile-channel post-processing (postproc/pile_flow.py): the numeric parts on
synthetic arrays (no OpenFOAM run, no pyvista)."""
from pathlib import Path

import numpy as np
import pytest

from figure_checks import TAB_BLUE, assert_figure_png, kept_figures
from postproc import pile_flow as pf
from scour import case as case_mod

ROOT = Path(__file__).resolve().parents[2]
G = pf.Geometry(D=0.536, x_axis=2.144, y_axis=2.144, L=6.432, W=4.288, H=0.54, V=0.326,
                nu=1.0e-6, average_start_s=10.0)


def test_geometry_from_the_rigid_pile_case():
    g = pf.Geometry.from_case(case_mod.load(ROOT / "cases" / "rigid-pile"))
    assert g == G


def test_polar_convention():
    r, th = pf.polar([G.x_axis - G.D, G.x_axis, G.x_axis + G.D, G.x_axis],
                     [G.y_axis, G.y_axis + G.D, G.y_axis, G.y_axis - 2 * G.D], G)
    np.testing.assert_allclose(r, [1, 1, 1, 2])
    np.testing.assert_allclose(th, [0, 90, 180, -90])


# ---- Strouhal number -------------------------------------------------------------
@pytest.mark.parametrize("cycles", [2.4, 5.0, 12.7])
def test_strouhal_of_a_sine(cycles):
    st_true = 0.21
    f = st_true * G.V / G.D
    t = np.arange(0.0, 10.0 + cycles / f, 0.01)
    cl = np.where(t >= 10.0, 0.3 * np.sin(2 * np.pi * f * t + 0.7) + 0.05,
                  2.0 * np.sin(2 * np.pi * 3.0 * t))          # a start-up transient, ignored
    cd = 1.1 + 0.02 * np.cos(4 * np.pi * f * t)
    out = pf.shedding(t, cl, cd, G)
    assert out["strouhal"] == pytest.approx(st_true, rel=0.01)
    assert out["cycles"] == pytest.approx(cycles, rel=0.02)
    assert out["note"] == "ok"
    assert out["cd_mean"] == pytest.approx(1.1, abs=2e-3)
    assert out["f_zero_crossing_hz"] == pytest.approx(f, rel=0.01)


def test_too_few_cycles_and_no_samples():
    f = 0.12
    t = np.arange(10.0, 10.0 + 1.5 / f, 0.01)
    out = pf.shedding(t, np.sin(2 * np.pi * f * t), np.ones_like(t), G)
    assert out["note"].startswith("too few cycles")
    assert out["cycles"] < pf.MIN_CYCLES
    early = pf.shedding(t - 10.0, np.sin(2 * np.pi * f * t), np.ones_like(t), G, t_start=50.0)
    assert early["strouhal"] is None and early["cd_mean"] is None
    assert early["note"].startswith("no force samples")


def test_no_shedding_and_cd_drift():
    t = np.arange(10.0, 30.0, 0.01)
    cd = 1.0 - 0.01 * (t - 10.0)                      # falls by 0.1 over the window
    out = pf.shedding(t, 1e-4 * np.sin(2 * np.pi * 0.1 * t), cd, G)
    assert out["strouhal"] is None and out["note"].startswith("no shedding")
    assert out["f_hz"] == pytest.approx(0.1, rel=0.02)
    assert out["cd_mean"] == pytest.approx(0.9, rel=1e-3)
    assert out["cd_change"] == pytest.approx(-0.1 / 0.9, rel=0.01)


def test_dominant_frequency_with_uneven_sampling():
    rng = np.random.default_rng(1)
    t = np.sort(rng.uniform(0.0, 40.0, 4000))
    out = pf.dominant_frequency(t, np.cos(2 * np.pi * 0.5 * t))
    assert out["f_hz"] == pytest.approx(0.5, rel=0.01)


def test_read_force_coeffs_header_and_restart(tmp_path):
    head = ("# Force coefficients\n# magUInf         : 3.26e-01\n#\n"
            "# Time            \tCd                \tCs                \tCl                \n")
    for start, times in (("0", [0.01, 0.02, 0.03, 0.04]), ("0.03", [0.03, 0.04, 0.05])):
        d = tmp_path / "pileForces" / start
        d.mkdir(parents=True)
        rows = "".join(f"{t:g}\t{1 + t + (start != '0')}\t0\t{-t}\n" for t in times)
        (d / "coefficient.dat").write_text(head + rows)
    fc = pf.read_force_coeffs(tmp_path / "pileForces")
    np.testing.assert_allclose(fc["Time"], [0.01, 0.02, 0.03, 0.04, 0.05])
    np.testing.assert_allclose(fc["Cd"], [1.01, 1.02, 2.03, 2.04, 2.05])
    np.testing.assert_allclose(fc["Cl"], -fc["Time"])
    with pytest.raises(FileNotFoundError):
        pf.read_force_coeffs(tmp_path / "nothing")


# ---- horseshoe-vortex separation --------------------------------------------------
def test_first_reversal_and_separation():
    x = np.linspace(0.0, G.x_axis - 0.5 * G.D, 200)
    xs_true = G.x_axis - 1.3 * G.D
    # positive far upstream, negative under the vortex, positive again in the corner
    tau_x = np.where(x < G.x_axis - 0.55 * G.D, 1e-4 * (xs_true - x), 2e-5)
    sep = pf.separation(x, tau_x, G)
    assert sep["x_m"] == pytest.approx(xs_true, rel=1e-9)
    assert sep["from_axis_over_D"] == pytest.approx(1.3)
    assert sep["from_front_over_D"] == pytest.approx(0.8)
    # downstream samples (the wake, reversed too) are not looked at
    x2 = np.concatenate([x, G.x_axis + np.linspace(0.5, 3.0, 20) * G.D])
    t2 = np.concatenate([tau_x, -np.ones(20)])
    assert pf.separation(x2[::-1], t2[::-1], G)["from_axis_over_D"] == pytest.approx(1.3)
    assert pf.separation(x, np.abs(tau_x) + 1e-6, G)["x_m"] is None
    assert pf.first_reversal([0, 1, 2], [-1.0, -1.0, -1.0]) is None
    assert pf.first_reversal([0, 1, 2, 3], [-1.0, 1.0, 1.0, -3.0]) == pytest.approx(2.25)


def test_centreline_uses_the_faces_touching_the_line():
    # two rows of faces either side of y_c (an edge on the line) and one row away from it
    xs = np.arange(5) + 0.5
    rows = [(G.y_axis - 0.1, G.y_axis, 1.0), (G.y_axis, G.y_axis + 0.1, 3.0),
            (G.y_axis + 0.1, G.y_axis + 0.2, 100.0)]
    centres = np.array([[x, 0.5 * (a + b), 0.0] for a, b, _ in rows for x in xs])
    yb = np.array([[a, b] for a, b, _ in rows for _ in xs])
    vals = np.array([v * x for _, _, v in rows for x in xs])
    x, v = pf.centreline(centres, yb, vals, G.y_axis, tol=1e-12)
    np.testing.assert_allclose(x, xs)
    np.testing.assert_allclose(v, 2.0 * xs)
    # a row centred on the line alone
    x, v = pf.centreline(centres[5:], yb[5:] - [0.05, 0.05], vals[5:], G.y_axis, tol=1e-12)
    np.testing.assert_allclose(v, 3.0 * xs)


# ---- bed shear amplification ------------------------------------------------------
def _bed(n=(193, 129)):
    xe = np.linspace(0.0, G.L, n[0])
    ye = np.linspace(0.0, G.W, n[1])
    xc, yc = np.meshgrid(0.5 * (xe[1:] + xe[:-1]), 0.5 * (ye[1:] + ye[:-1]), indexing="ij")
    centres = np.column_stack([xc.ravel(), yc.ravel(), np.zeros(xc.size)])
    areas = np.full(xc.size, (xe[1] - xe[0]) * (ye[1] - ye[0]))
    return centres, areas


def test_tau_inf_and_amplification_max():
    centres, areas = _bed()
    r, th = pf.polar(centres[:, 0], centres[:, 1], G)
    tau0 = 1.7e-4
    # undisturbed far away, a bump of 5x at the +y side of the pile (theta = 90, r = 0.7 D)
    bump = 4.0 * np.exp(-((r * np.cos(np.radians(th))) ** 2
                          + (r * np.sin(np.radians(th)) - 0.7) ** 2) / 0.1)
    tau_mag = tau0 * (1.0 + bump)
    ti = pf.tau_inf(centres, areas, tau_mag, G)
    assert ti["tau_inf"] == pytest.approx(tau0, rel=1e-9)
    assert (ti["x0_over_D"], ti["x1_over_D"]) == (-3.0, -2.0)
    assert ti["change"] == pytest.approx(0.0, abs=1e-9)
    am = pf.amplification_max(centres, tau_mag / ti["tau_inf"], G)
    assert am["max"] == pytest.approx(5.0, rel=0.05)
    assert am["theta_deg"] == pytest.approx(90.0, abs=8.0)
    assert am["r_over_D"] == pytest.approx(0.7, abs=0.06)
    assert am["x_over_D"] == pytest.approx(0.0, abs=0.06)
    assert am["y_over_D"] == pytest.approx(0.7, abs=0.06)
    # a bigger value outside the map window is not the pile's maximum
    far = np.argmin(np.abs(centres[:, 0] - 6.0) + np.abs(centres[:, 1] - 0.2))
    tau_mag[far] = 100 * tau0
    assert pf.amplification_max(centres, tau_mag / tau0, G)["max"] == pytest.approx(5.0, rel=0.05)


def test_tau_inf_strip_change_and_sign():
    centres, areas = _bed()
    x = centres[:, 0]
    tau_mag = 1.0 + 0.1 * (x - 0.5 * (G.D + G.x_axis - 2 * G.D)) / G.D   # +10 % per D
    ti = pf.tau_inf(centres, areas, tau_mag, G)
    assert ti["change"] == pytest.approx(0.05, rel=0.1)        # halves 0.5 D apart
    wss = np.array([[-3e-4, 1e-5, 0.0]])
    np.testing.assert_allclose(pf.tau_from_wall_shear(wss), [[3e-4, -1e-5, 0.0]])
    with pytest.raises(ValueError, match="too close"):
        pf.tau_inf(centres, areas, tau_mag,
                   pf.Geometry(**{**G.__dict__, "x_axis": 2.5 * G.D}))


# ---- sample lines and figures -----------------------------------------------------
def test_profile_lines():
    lines = pf.profile_lines(G)
    assert sorted(lines) == sorted(f"{s}_z{z}cm" for s in ("symmetry", "side+", "side-")
                                   for z in (5, 10))
    for name, p in lines.items():
        r, _ = pf.polar(p[:, 0], p[:, 1], G)
        assert r.min() >= 0.5 - 1e-12
        assert np.all(p[:, 2] == p[0, 2]) and p[0, 2] in pf.PROFILE_HEIGHTS_M
    s = lines["symmetry_z5cm"]
    assert s[0, 0] == 0.0 and s[-1, 0] == pytest.approx(G.L)
    side = lines["side+_z10cm"]
    assert side[0, 1] == pytest.approx(G.y_axis + 0.5 * G.D) and side[-1, 1] == pytest.approx(G.W)
    assert lines["side-_z10cm"][-1, 1] == pytest.approx(0.0, abs=1e-12)


def test_figures_draw_what_they_are_given(tmp_path):
    centres, _ = _bed((33, 17))
    dx, dy = G.L / 32, G.W / 16
    polys = [np.array([[x - dx / 2, y - dy / 2], [x + dx / 2, y - dy / 2],
                       [x + dx / 2, y + dy / 2], [x - dx / 2, y + dy / 2]])
             for x, y, _ in centres]
    amp = 1.0 + np.exp(-pf.polar(centres[:, 0], centres[:, 1], G)[0])
    am = pf.amplification_max(centres, amp, G)
    sep = {"from_axis_over_D": 1.1}
    xd = np.linspace(-4, 8, 50)
    lines = {"symmetry_z5cm": {"x_over_D": xd, "Ux_over_V": np.ones(50), "z_m": 0.05},
             "side+_z5cm": {"y_over_D": np.linspace(0.5, 4, 9), "Ux_over_V": np.ones(9),
                            "z_m": 0.05}}
    with kept_figures() as figs:
        pf.figure_bed_shear({"centres": centres, "polygons": polys}, amp, G, am, sep,
                            [1.0, 1.5, 2.8], [1.0, -0.2, 0.5], tmp_path / "b.png", "t")
        pf.figure_profiles(lines, G, tmp_path / "p.png", "t")
        shear, prof = figs
        # the map: faces coloured by their amplification, its maximum marked
        (faces,) = shear.axes[0].collections
        shown = np.asarray(faces.get_array())
        assert len(shown) > 100 and np.isin(shown, amp).all()
        assert shown.max() == pytest.approx(am["max"])
        marks = {ln.get_label(): ln for ln in shear.axes[0].get_lines()}
        (mx,) = [ln for k, ln in marks.items() if k.startswith("max")]
        assert list(mx.get_xdata()) == [pytest.approx(am["x_over_D"])]
        cl = shear.axes[1].get_lines()[0]      # then the zero line and the separation
        y = np.asarray(cl.get_ydata())
        assert list(y[np.isfinite(y)]) == [1.0, -0.2, 0.5]
        # the profiles: each line on its panel with its own data
        sym = prof.axes[0].get_lines()[0]
        x = np.asarray(sym.get_xdata())
        np.testing.assert_allclose(x[np.isfinite(x)], xd)
        side = prof.axes[1].get_lines()[0]
        assert side.get_label() == "z = 0.05 m, +y side"
        np.testing.assert_allclose(side.get_xdata(), lines["side+_z5cm"]["y_over_D"])
    assert_figure_png(tmp_path / "b.png", (9, 9), 120, min_colours=64)
    assert_figure_png(tmp_path / "p.png", (9, 7), 120, colours=(TAB_BLUE,))
