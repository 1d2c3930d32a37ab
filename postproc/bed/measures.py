# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Measures of a bed surface: near-pile and far-field regions, the bed level, the
maximum scour depth, the depths beside the pile, far-field change and the two profiles;
:func:`scour_depth_now` for YADE's progress line. numpy only.

Definitions (SI units throughout; z_bed from postproc/bed/surface.py)
---------------------------------------------------------------------
initial bed level z0
    Mean of the t = 0 surface over the far field (below). scene.bed_thickness_m (the
    grains' top after the bed was trimmed) is the fallback when there is no t = 0
    snapshot; metrics report both.
scour depth S = z0 - z_bed (positive: eroded); bed change dz = z_bed(t) - z_bed(0)
    per column (negative: erosion; z_bed - z0 without a t = 0 snapshot).
near the pile / far field
    near: column centres within ``NEAR_PILE_OVER_D`` = 3 D of the pile axis. far:
    column centres farther than 3 D from the axis and at least one nominal column
    (2 d50) from the ends of the grid (the bed's ends x0, x1; the side walls are kept).
max scour
    The largest S over the near region, with the column centre (x, y).
front / sides / back
    S of the first column wholly outside the pile on the ray from the pile axis (its
    centre D/2 + h/2 to D/2 + 3h/2 from the axis, h the column size): front
    (upstream, -x), back (+x), side_left (+y: left looking downstream), side_right (-y).
profiles
    centreline: along x at y = W/2 (s = x from the inlet); transverse: along y at
    x = pile.x_m (s = y from the y = 0 wall); linear between the two nearest rows /
    columns of the grid, NaN inside the pile.
"""
from __future__ import annotations

import math

import numpy as np

from .geometry import Grid, Pile, case_dict, pile_distance
from .surface import bed_surface

#: Near-pile region (max scour) / far field boundary, radius over D.
NEAR_PILE_OVER_D = 3.0


def near_pile_mask(grid: Grid, pile: Pile, radius_over_D: float = NEAR_PILE_OVER_D) -> np.ndarray:
    """Columns whose centre is within radius_over_D * D of the pile axis (pile
    included: callers drop NaN)."""
    return pile_distance(grid, pile) <= radius_over_D * pile.diameter_m


def far_field_mask(grid: Grid, pile: Pile, radius_over_D: float = NEAR_PILE_OVER_D,
                   end_margin_m: float | None = None) -> np.ndarray:
    """Columns whose centre is farther than radius_over_D * D from the pile axis and at
    least end_margin_m (default: one nominal column, 2 d50 for Grid.from_case) from the
    grid's x ends (the bed's ends)."""
    m = grid.dx if end_margin_m is None else end_margin_m
    X, _ = grid.centres()
    return ((pile_distance(grid, pile) > radius_over_D * pile.diameter_m)
            & (X >= grid.x0 + m) & (X <= grid.x1 - m))


def _nanmean(a) -> float:
    a = np.asarray(a, float)
    a = a[np.isfinite(a)]
    return float(a.mean()) if a.size else float("nan")


def bed_level(z_bed, grid: Grid, pile: Pile, **region) -> float:
    """Mean bed elevation over the far field; if the far field is empty (a short bed),
    over everything outside the near-pile region, then over the whole grid."""
    z = np.asarray(z_bed, float)
    for mask in (far_field_mask(grid, pile, **region),
                 ~near_pile_mask(grid, pile, region.get("radius_over_D", NEAR_PILE_OVER_D)),
                 np.ones(grid.shape, bool)):
        v = _nanmean(z[mask])
        if math.isfinite(v):
            return v
    return float("nan")


def max_scour(z_bed, grid: Grid, pile: Pile, level: float | None = None, *,
              radius_over_D: float = NEAR_PILE_OVER_D) -> tuple:
    """(depth, (x, y)): the largest scour depth level - z_bed among the columns within
    radius_over_D * D of the pile axis, and that column's centre. level defaults to the
    far-field mean of z_bed itself (:func:`bed_level`)."""
    z = np.asarray(z_bed, float)
    if level is None:
        level = bed_level(z, grid, pile, radius_over_D=radius_over_D)
    s = np.where(near_pile_mask(grid, pile, radius_over_D) & np.isfinite(z), level - z, np.nan)
    if not np.isfinite(s).any():
        return float("nan"), (float("nan"), float("nan"))
    j, i = np.unravel_index(np.nanargmax(s), s.shape)
    return float(s[j, i]), (float(grid.xc[i]), float(grid.yc[j]))


def far_field_stats(z_bed0, z_bed, grid: Grid, pile: Pile, **region) -> dict:
    """Bed change z_bed - z_bed0 over the far field: max |change|, mean, RMS, columns."""
    dzf = (np.asarray(z_bed, float) - np.asarray(z_bed0, float))[far_field_mask(grid, pile,
                                                                                **region)]
    dzf = dzf[np.isfinite(dzf)]
    if not dzf.size:
        return {"max_abs_m": float("nan"), "mean_m": float("nan"), "rms_m": float("nan"),
                "columns": 0}
    return {"max_abs_m": float(np.abs(dzf).max()), "mean_m": float(dzf.mean()),
            "rms_m": float(np.sqrt(np.mean(dzf ** 2))), "columns": int(dzf.size)}


def far_field_change(z_bed0, z_bed, grid: Grid, pile: Pile, **region) -> float:
    """max |z_bed - z_bed0| over the far field (:func:`far_field_mask`: farther than
    3 D from the pile axis, one column from the bed's ends)."""
    return far_field_stats(z_bed0, z_bed, grid, pile, **region)["max_abs_m"]


def sample_points(grid: Grid, pile: Pile) -> dict:
    """Centres (x, y) of the front / side_left / side_right / back columns: along each
    ray from the pile axis (front -x, upstream; back +x; side_left +y; side_right -y),
    the first column whose centre is at least D/2 + h/2 from the axis (h the column
    size along the ray), i.e. the first column wholly outside the pile on the ray:
    its centre is between D/2 + h/2 and D/2 + 3h/2 from the axis (for the case grid,
    pile axis on a column centre). NaN if the ray leaves the grid first."""
    out = {}
    X, Y = grid.centres()
    for name, (ux, uy), h in (("front", (-1.0, 0.0), grid.hx), ("side_left", (0.0, 1.0), grid.hy),
                              ("side_right", (0.0, -1.0), grid.hy), ("back", (1.0, 0.0), grid.hx)):
        rho = pile.radius_m + np.arange(0.0, 2.0 * h, h / 16.0)
        c, inside = grid.column_of(pile.x_m + ux * rho, pile.y_m + uy * rho)
        c = c[inside]
        dist = np.hypot(X.ravel()[c] - pile.x_m, Y.ravel()[c] - pile.y_m)
        ok = np.nonzero(dist >= pile.radius_m + 0.5 * h * (1.0 - 1e-9))[0]
        out[name] = ((float(X.ravel()[c[ok[0]]]), float(Y.ravel()[c[ok[0]]])) if ok.size
                     else (float("nan"), float("nan")))
    return out


def point_values(field, grid: Grid, points: dict) -> dict:
    """The value of the column containing each point (NaN outside the grid)."""
    f = np.asarray(field, float).ravel()
    out = {}
    for name, (px, py) in points.items():
        if not (math.isfinite(px) and math.isfinite(py)):
            out[name] = float("nan")
            continue
        c, inside = grid.column_of(np.array([px]), np.array([py]))
        out[name] = float(f[c[0]]) if inside[0] else float("nan")
    return out


def scour_at_samples(z_bed, grid: Grid, pile: Pile, level: float) -> dict:
    """Scour depth level - z_bed at the front, sides and back (:func:`sample_points`)."""
    return {k: level - v for k, v in point_values(z_bed, grid, sample_points(grid, pile)).items()}


def _interp_line(field, centres, at):
    """Values along a grid line at coordinate `at` across the rows `centres`: linear
    between the two nearest rows, the finite one where the other is NaN."""
    f = np.asarray(field, float)          # (n_across, n_along)
    n = f.shape[0]
    h = centres[1] - centres[0] if n > 1 else 1.0
    q = (at - centres[0]) / h
    j0 = int(np.clip(math.floor(q), 0, n - 1))
    j1 = min(j0 + 1, n - 1)
    w1 = float(np.clip(q - j0, 0.0, 1.0)) if j1 != j0 else 0.0
    a, b = f[j0], f[j1]
    wa = np.where(np.isfinite(a), 1.0 - w1, 0.0)
    wb = np.where(np.isfinite(b), w1, 0.0)
    wsum = wa + wb
    with np.errstate(invalid="ignore"):
        v = (wa * np.nan_to_num(a) + wb * np.nan_to_num(b)) / wsum
    return np.where(wsum > 0, v, np.where(np.isfinite(a), a, b))


def line_profile(field, grid: Grid, along: str, at: float) -> tuple:
    """(s, values): the field (ny, nx) along x at y = at ('x') or along y at x = at
    ('y'), at the column centres of that direction."""
    f = np.asarray(field, float)
    if along == "x":
        return grid.xc.copy(), _interp_line(f, grid.yc, at)
    if along == "y":
        return grid.yc.copy(), _interp_line(f.T, grid.xc, at)
    raise ValueError(f"along = {along!r}: 'x' or 'y'")


def profiles(z_bed, grid: Grid, pile: Pile, z_bed0=None, level: float | None = None) -> dict:
    """The centreline (along x at y = W/2, s = x) and transverse (along y at x = pile
    axis, s = y) profiles: {'centreline': {'s_m', 'z_bed_m', 'dz_m'}, 'transverse':
    {...}}; dz = z_bed - z_bed0, or z_bed - level without z_bed0 (level defaults to
    the far-field mean); NaN inside the pile."""
    z = np.asarray(z_bed, float)
    if z_bed0 is None and level is None:
        level = bed_level(z, grid, pile)
    out = {}
    for name, along, at in (("centreline", "x", pile.y_m), ("transverse", "y", pile.x_m)):
        s, zb = line_profile(z, grid, along, at)
        if z_bed0 is not None:
            dz = zb - line_profile(z_bed0, grid, along, at)[1]
        else:
            dz = zb - level
        px, py = (s, np.full_like(s, at)) if along == "x" else (np.full_like(s, at), s)
        inside = np.hypot(px - pile.x_m, py - pile.y_m) < pile.radius_m
        out[name] = {"s_m": s, "z_bed_m": np.where(inside, np.nan, zb),
                     "dz_m": np.where(inside, np.nan, dz)}
    return out


def scour_depth_now(case, x, y, z, r) -> float:
    """Maximum scour depth near the pile (m) from the current grains, for a progress
    line (YADE's Python: numpy only). The reference level is the far-field mean of this
    same surface (the initial surface is not at hand); run.metrics_bed measures from
    the t = 0 surface instead."""
    c = case_dict(case)
    grid, pile = Grid.from_case(c), Pile.from_case(c)
    zb = bed_surface(x, y, z, r, grid, pile, d50=float(c["grains"]["diameter_m"]),
                     z_floor=float(c["domain"]["min_m"][2]))
    return max_scour(zb, grid, pile)[0]
