"""Bed profiles of a scour run (issue 5): grains -> bed surface, profiles, scour depth,
and the files engineers use.

Input: the grain snapshots the coupled run writes, ``RUN/yade/grains/<t>.csv`` with
header ``id,x_m,y_m,z_m,r_m`` (t = simulated time; ``0.csv`` is the initial bed), and
the run's ``case.json`` (a ``domain.kind = 'pile_channel'`` case: inlet x = 0, floor
z = 0, side walls y = 0 and y = W, pile axis at (pile.x_m, W/2); scene.bed_x_range_m,
scene.bed_thickness_m, grains.diameter_m = d50).

Definitions (SI units throughout)
---------------------------------
bed surface z_bed(x, y)
    On a regular grid of square columns (:class:`Grid`; from a case: the bed region,
    columns of about 2 d50, an odd number across the width and one column centred on
    the pile axis), z_bed is the highest height at which the **solid fraction** of the
    column - grain volume over the column's open area (the part outside the pile),
    averaged over one d50 in height - is still ``phi_threshold`` = 0.2 (a third of
    the ~0.6 of a poured random packing). Each grain's volume is split among the
    columns its footprint overlaps (:func:`_footprints`).
    Why a solid-fraction threshold and not the highest grain top per column:
    (1) on the slope of a scour hole (about 30 deg) the highest top of a column is
    that of its upslope part, above the column's mean surface, and the deepest point
    of a hole is on that slope at the pile face; a fraction threshold reads the
    column's mean height (unbiased on a plane);
    (2) one grain in transport over a column reaches a fraction of at most
    pi/24 = 0.13 there, so single moving grains are not bed, where the highest top
    makes a spike; (3) it needs no hole filling: a column with no grains, or too few
    to reach the threshold (a floor swept nearly clean), is eroded down to the
    floor, z_bed = z_floor (0) - which is what an empty column of the bed region is.
    0.2 rather than half the bed's fraction: a loosely packed column by a wall (~0.4)
    still reads its top, and fewer grains are needed near the top (less noise).
    Grains separated from the bed below by clear water are not bed: a vertical gap of
    ``GAP_BINS`` = 3 d50 without grain centres, or 1/4 d50 where the averaged fraction
    is below ``PHI_EMPTY`` = 0.05 above the first height that reaches the threshold.
    Columns whose centre lies inside the pile are NaN (the pile's footprint); columns
    cut by the pile (at least half open) use their open area.
    Accuracy on a synthetic random bed (tests/unit/test_bed.py, worst of 20 seeds):
    the surface sits 0.3-0.4 d50 below the grain tops (this cancels: depths are
    measured from the same surface at t = 0); per-column scatter 0.16 d50, 99 % of the
    columns within 0.44 d50, so the deepest of the ~400 columns near the pile of a
    flat bed reads 0.65 d50 - depths below ~0.7 d50 are within the bed's roughness; a
    30 deg cone hole 3 d50 deep is read column by column within 0.85 d50, its slope
    0.12 d50 shallow on average, its maximum within 0.53 d50. The highest grain top
    per column on the same beds: scatter 0.18 d50, flat-bed maximum 0.78 d50, the
    slope 0.24 d50 shallow.
    Columns much narrower than 2 d50 average over fewer grains and are noisier.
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

Files (``export_bed``, under RUN/bed/; every write atomic)
----------------------------------------------------------
    z_bed_<t>.csv       x_m, y_m, z_bed_m, dz_m for every column (nan in the pile)
    profiles_<t>.csv    profile, s_m, z_bed_m, dz_m (centreline and transverse)
    scour_history.csv   t_s, front_m, side_left_m, side_right_m, back_m, max_m (all t)
    bed_<t>.vts         the surface as a StructuredGrid (points at the column centres,
                        z = z_bed; point data z_bed_m, dz_m, scour_depth_m,
                        z_bed_initial_m; cells in the pile hidden) - ParaView
    grains_<t>.vtp      the grains as points with radius_m, diameter_m, id
    bed_change_<t>.png  map of dz with the pile, the deepest point and the samples
    profiles_<t>.png    the two profiles at t and at t = 0
    scour_history.png   S(t) at the front, sides, back and the maximum
    metrics_bed.json    :func:`metrics_bed`
<t> is the snapshot's own name; by default only the last snapshot's field files are
written (``times='all'``: every snapshot, plus bed.pvd, a ParaView time series);
the history always covers every snapshot.

The numeric core (everything above ``read_grains``) needs numpy only, so YADE's Python
imports it for its progress line (:func:`scour_depth_now`); pyvista and matplotlib are
imported inside the writers.
"""
from __future__ import annotations

import json
import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from scour.atomic import write_json, write_text

from .plots import pyplot, save_fig, tmp_beside

#: Bed surface: solid fraction at the surface (a third of a poured random packing's ~0.6).
PHI_THRESHOLD = 0.2
#: Nominal column width over d50.
CELL_OVER_D50 = 2.0
#: Vertical bins per d50 of the solid-fraction profile.
BINS_PER_D50 = 8
#: Height of the vertical average of the solid fraction, over d50.
WINDOW_D50 = 1.0
#: A vertical gap of this many d50 without grain centres ends a column's bed.
GAP_BINS = 3
#: ... and so does, above the first height where the column reaches the threshold, a
#: layer EMPTY_EDGES / BINS_PER_D50 d50 thick (1/4 d50) where the averaged solid
#: fraction is below PHI_EMPTY (clear water between the bed and grains above it).
PHI_EMPTY = 0.05
EMPTY_EDGES = 2
#: Near-pile region (max scour) / far field boundary, radius over D.
NEAR_PILE_OVER_D = 3.0
#: Sub-samples per side for a column's area outside the pile.
AREA_SUBSAMPLES = 8

HISTORY_COLUMNS = ("t_s", "front_m", "side_left_m", "side_right_m", "back_m", "max_m")
PROFILE_COLUMNS = ("profile", "s_m", "z_bed_m", "dz_m")
FORMATS = ("csv", "vtk", "png")


# ==== case -> geometry ===============================================================
def case_dict(case) -> dict:
    """The case as the resolved dict of case.json: a dict, a scour.case.Case, a
    case.json path or a run directory."""
    if isinstance(case, dict):
        return case
    if hasattr(case, "as_dict"):
        return case.as_dict()
    path = Path(case)
    if path.is_dir():
        return load_case(path)
    return json.loads(path.read_text())


def load_case(run_dir) -> dict:
    """The run's case.json, read with scour.case.load (validated); if that refuses it
    (e.g. keys of a newer or older schema), the JSON dict as written."""
    path = Path(run_dir) / "case.json"
    try:
        from scour import case as case_mod
        return case_mod.load(path).as_dict()
    except Exception:        # CaseError, or a schema that moved on: the dict as written
        return json.loads(path.read_text())


def _need_channel(c: dict) -> None:
    kind = c.get("domain", {}).get("kind")
    if kind != "pile_channel":
        raise ValueError(f"case {c.get('name', '?')!r}: domain.kind = {kind!r}; the bed "
                         f"analysis needs a 'pile_channel' case")


def _bed_thickness(c: dict):
    t = float(c.get("scene", {}).get("bed_thickness_m", 0.0) or 0.0)
    return t if t > 0 else None


@dataclass(frozen=True)
class Pile:
    """The pile's axis (x_m, y_m) and diameter (m)."""
    x_m: float
    y_m: float
    diameter_m: float

    @property
    def radius_m(self) -> float:
        return 0.5 * self.diameter_m

    @classmethod
    def from_case(cls, case) -> "Pile":
        c = case_dict(case)
        _need_channel(c)
        d = c["domain"]
        W = float(d["max_m"][1]) - float(d["min_m"][1])
        return cls(x_m=float(c["pile"]["x_m"]), y_m=float(d["min_m"][1]) + 0.5 * W,
                   diameter_m=float(c["pile"]["diameter_m"]))


@dataclass(frozen=True)
class Grid:
    """Regular grid of bed columns over [x0, x1] x [y0, y1]: nx = round((x1-x0)/dx)
    columns along x of width hx = (x1-x0)/nx, and the same along y with dx."""
    x0: float
    x1: float
    y0: float
    y1: float
    dx: float

    def __post_init__(self):
        if not (self.x1 > self.x0 and self.y1 > self.y0 and self.dx > 0):
            raise ValueError(f"bad bed grid {self}")

    @property
    def nx(self) -> int:
        return max(1, int(round((self.x1 - self.x0) / self.dx)))

    @property
    def ny(self) -> int:
        return max(1, int(round((self.y1 - self.y0) / self.dx)))

    @property
    def shape(self) -> tuple:
        return (self.ny, self.nx)

    @property
    def hx(self) -> float:
        return (self.x1 - self.x0) / self.nx

    @property
    def hy(self) -> float:
        return (self.y1 - self.y0) / self.ny

    @property
    def xc(self) -> np.ndarray:
        return self.x0 + (np.arange(self.nx) + 0.5) * self.hx

    @property
    def yc(self) -> np.ndarray:
        return self.y0 + (np.arange(self.ny) + 0.5) * self.hy

    def centres(self) -> tuple:
        """(X, Y) of the column centres, each (ny, nx)."""
        return np.meshgrid(self.xc, self.yc)

    def column_of(self, x, y) -> tuple:
        """(flat column index j*nx + i, inside) of points; points on x1 / y1 belong to
        the last column."""
        x, y = np.asarray(x, float), np.asarray(y, float)
        i = np.floor((x - self.x0) / self.hx).astype(np.int64)
        j = np.floor((y - self.y0) / self.hy).astype(np.int64)
        i = np.where((i == self.nx) & (x <= self.x1), self.nx - 1, i)
        j = np.where((j == self.ny) & (y <= self.y1), self.ny - 1, j)
        inside = (i >= 0) & (i < self.nx) & (j >= 0) & (j < self.ny)
        return np.where(inside, j * self.nx + i, -1), inside

    def as_dict(self) -> dict:
        return {"x0_m": self.x0, "x1_m": self.x1, "y0_m": self.y0, "y1_m": self.y1,
                "nx": self.nx, "ny": self.ny, "cell_x_m": self.hx, "cell_y_m": self.hy}

    @classmethod
    def from_case(cls, case, cell_over_d50: float = CELL_OVER_D50) -> "Grid":
        """The bed region of a pile-channel case in square columns of about
        cell_over_d50 * d50: an odd number across the width (the centreline y = W/2 is
        a row of column centres) and columns centred on the pile axis along x, as many
        whole columns as fit in scene.bed_x_range_m (the whole channel if it is unset),
        so the grid ends within one column of the bed's ends."""
        c = case_dict(case)
        _need_channel(c)
        d = c["domain"]
        y0, y1 = float(d["min_m"][1]), float(d["max_m"][1])
        xr = c.get("scene", {}).get("bed_x_range_m") or [0.0, 0.0]
        x0, x1 = float(xr[0]), float(xr[1])
        if not x1 > x0:
            x0, x1 = float(d["min_m"][0]), float(d["max_m"][0])
        d50 = float(c["grains"]["diameter_m"])
        target = cell_over_d50 * d50
        ny = max(1, 2 * int(round(((y1 - y0) / target - 1.0) / 2.0)) + 1)
        h = (y1 - y0) / ny
        xp = float(c["pile"]["x_m"])
        eps = 1e-9
        m0 = math.floor((xp - x0) / h - 0.5 + eps)
        m1 = math.floor((x1 - xp) / h - 0.5 + eps)
        if m0 < 0 or m1 < 0:        # pile outside the bed: plain grid over the bed
            return cls(x0, x1, y0, y1, (x1 - x0) / max(1, round((x1 - x0) / h)))
        return cls(xp - (m0 + 0.5) * h, xp + (m1 + 0.5) * h, y0, y1, h)


# ==== bed surface ====================================================================
def _sphere_below(u, r):
    """Volume of a sphere of radius r below the height u above its centre."""
    u = np.clip(u, -r, r)
    return np.pi * (r * r * (u + r) - (u ** 3 + r ** 3) / 3.0)


def _pile_distance(grid: Grid, pile: Pile) -> np.ndarray:
    X, Y = grid.centres()
    return np.hypot(X - pile.x_m, Y - pile.y_m)


def open_fraction(grid: Grid, pile: Pile | None = None, n: int = AREA_SUBSAMPLES) -> np.ndarray:
    """Fraction of each column's area outside the pile (ny, nx); NaN where the column
    centre is inside the pile (the masked footprint). At least 1/2 elsewhere."""
    frac = np.ones(grid.shape)
    if pile is None:
        return frac
    R = pile.radius_m
    dist = _pile_distance(grid, pile)
    cut = np.nonzero(dist < R + 0.5 * math.hypot(grid.hx, grid.hy))
    if cut[0].size:
        o = (np.arange(n) + 0.5) / n - 0.5
        X, Y = grid.centres()
        sx = X[cut][:, None, None] + o[None, :, None] * grid.hx
        sy = Y[cut][:, None, None] + o[None, None, :] * grid.hy
        outside = np.hypot(sx - pile.x_m, sy - pile.y_m) >= R
        frac[cut] = outside.reshape(outside.shape[0], -1).mean(axis=1)
    frac[dist < R] = np.nan
    return frac


def _footprints(x, y, r, grid: Grid) -> tuple:
    """(grain index, column, share): each grain's volume split among the columns its
    horizontal footprint overlaps, share = fx * fy with fx the sphere's volume fraction
    between the column's x edges (fy likewise); the shares of a grain sum to 1 inside
    the grid."""
    if x.size == 0:
        z = np.zeros(0, np.int64)
        return z, z, np.zeros(0)
    m = int(math.ceil(float(r.max()) / min(grid.hx, grid.hy)))
    vol = 4.0 / 3.0 * np.pi * r ** 3
    i = np.floor((x - grid.x0) / grid.hx).astype(np.int64)
    j = np.floor((y - grid.y0) / grid.hy).astype(np.int64)

    def shares(c, p, e0, h, n):
        out = []
        for k in range(-m, m + 1):
            ck = c + k
            lo = e0 + ck * h
            f = (_sphere_below(lo + h - p, r) - _sphere_below(lo - p, r)) / vol
            out.append((ck, np.where((ck >= 0) & (ck < n), f, 0.0)))
        return out

    gi, cols, ws = [], [], []
    idx = np.arange(x.size)
    for ci, fx in shares(i, x, grid.x0, grid.hx, grid.nx):
        for cj, fy in shares(j, y, grid.y0, grid.hy, grid.ny):
            w = fx * fy
            s = w > 1e-12
            gi.append(idx[s])
            cols.append(cj[s] * grid.nx + ci[s])
            ws.append(w[s])
    return np.concatenate(gi), np.concatenate(cols), np.concatenate(ws)


def bed_surface(x, y, z, r, grid: Grid, pile: Pile | None = None, *, d50: float | None = None,
                z_floor: float = 0.0, phi_threshold: float = PHI_THRESHOLD,
                window_d50: float = WINDOW_D50) -> np.ndarray:
    """Bed elevation z_bed (ny, nx) on ``grid`` from grain centres (x, y, z) and radii r.

    The solid-fraction definition of the module docstring: per column, the highest
    height at which the grains' volume over the column's open area, averaged over
    window_d50 * d50 vertically, is phi_threshold; z_floor where it never is (an
    empty, eroded column). A grain's volume is split among the columns its footprint
    overlaps. Grains above clear water (GAP_BINS d50 without grain centres in the
    column, or 1/4 d50 below PHI_EMPTY above the bed) are left out. NaN in the pile's
    footprint (pile given). d50 defaults to twice the median radius. numpy only.
    """
    x, y, z, r = (np.asarray(a, float).ravel() for a in (x, y, z, r))
    area = grid.hx * grid.hy * open_fraction(grid, pile)
    out = np.full(grid.shape, float(z_floor))
    out[np.isnan(area)] = np.nan
    ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(z) & (r > 0)
    x, y, z, r = x[ok], y[ok], z[ok], r[ok]
    if d50 is None and x.size:
        d50 = 2.0 * float(np.median(r))
    g, col, w = _footprints(x, y, r, grid)
    if col.size == 0:
        return out
    ncol = grid.nx * grid.ny

    # Suspended clouds: the first gap of GAP_BINS d50-bins above the floor without a
    # grain centre (of the grains the column holds a part of) ends the column's bed.
    kc = np.clip(np.floor((z[g] - z_floor) / d50), 0, None).astype(np.int64)
    nbc = int(kc.max()) + 1 + GAP_BINS
    occ = np.zeros(ncol * nbc, bool)
    occ[col * nbc + kc] = True
    empty = ~occ.reshape(ncol, nbc)
    ce = np.concatenate([np.zeros((ncol, 1), np.int64), np.cumsum(empty, axis=1)], axis=1)
    gap = (ce[:, GAP_BINS:] - ce[:, :-GAP_BINS]) == GAP_BINS
    first_gap = np.argmax(gap, axis=1)          # exists: the top GAP_BINS bins are empty
    keep = kc < first_gap[col]
    g, col, w = g[keep], col[keep], w[keep]
    if col.size == 0:
        return out
    zg, rg = z[g], r[g]

    # Grain volume in vertical bins of d50/BINS_PER_D50, per column (each grain's share
    # of a column, w, spread over the grain's height like the whole sphere).
    dz = d50 / BINS_PER_D50
    half = max(1, int(round(0.5 * window_d50 * BINS_PER_D50)))
    nb = int(math.ceil((float(np.max(zg + rg)) - z_floor) / dz)) + half + 2
    k0 = np.clip(np.floor((zg - rg - z_floor) / dz), 0, None).astype(np.int64)
    span = int(math.ceil(2.0 * float(rg.max()) / dz)) + 2
    vol = np.zeros(ncol * nb)
    for m in range(span):
        k = k0 + m
        lo = z_floor + k * dz
        v = w * (_sphere_below(lo + dz - zg, rg) - _sphere_below(lo - zg, rg))
        s = (v > 0) & (k < nb)
        vol += np.bincount(col[s] * nb + k[s], v[s], minlength=ncol * nb)
    vol = vol.reshape(ncol, nb)
    # cumulative volume below edge k (k = 0..nb), padded by `half` on both sides
    cum = np.zeros((ncol, nb + 1 + 2 * half))
    cum[:, half + 1:half + 1 + nb] = np.cumsum(vol, axis=1)
    cum[:, half + 1 + nb:] = cum[:, half + nb:half + nb + 1]
    a = area.ravel()[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        phi = (cum[:, 2 * half:] - cum[:, :-2 * half]) / (a * 2 * half * dz)   # edges 0..nb
    # clear water above the bed: the first EMPTY_EDGES edges in a row below PHI_EMPTY
    # above the first edge that reaches the threshold (the bed, found from the floor)
    dense = phi >= phi_threshold                  # NaN (pile) compares False
    first_dense = np.argmax(dense, axis=1)
    clear = ~(phi >= PHI_EMPTY)
    clear[np.arange(nb + 1)[None, :] <= first_dense[:, None]] = False
    cc = np.concatenate([np.zeros((ncol, 1), np.int64), np.cumsum(clear, axis=1)], axis=1)
    run = (cc[:, EMPTY_EDGES:] - cc[:, :-EMPTY_EDGES]) == EMPTY_EDGES
    run[:, -1] = True                            # the top edges are empty in any case
    first_clear = np.argmax(run, axis=1)
    above = dense & (np.arange(nb + 1)[None, :] < first_clear[:, None])
    has = above.any(axis=1)
    kmax = nb - np.argmax(above[:, ::-1], axis=1)  # last edge at or above the threshold
    rows = np.nonzero(has)[0]
    k = kmax[rows]
    p0, p1 = phi[rows, k], phi[rows, np.minimum(k + 1, nb)]
    frac = np.where(p0 > p1, (p0 - phi_threshold) / np.where(p0 > p1, p0 - p1, 1.0), 0.0)
    flat = out.ravel()
    flat[rows] = z_floor + dz * (k + np.clip(frac, 0.0, 1.0))
    return flat.reshape(grid.shape)


# ==== regions, depths, profiles ======================================================
def near_pile_mask(grid: Grid, pile: Pile, radius_over_D: float = NEAR_PILE_OVER_D) -> np.ndarray:
    """Columns whose centre is within radius_over_D * D of the pile axis (pile
    included: callers drop NaN)."""
    return _pile_distance(grid, pile) <= radius_over_D * pile.diameter_m


def far_field_mask(grid: Grid, pile: Pile, radius_over_D: float = NEAR_PILE_OVER_D,
                   end_margin_m: float | None = None) -> np.ndarray:
    """Columns whose centre is farther than radius_over_D * D from the pile axis and at
    least end_margin_m (default: one nominal column, 2 d50 for Grid.from_case) from the
    grid's x ends (the bed's ends)."""
    m = grid.dx if end_margin_m is None else end_margin_m
    X, _ = grid.centres()
    return ((_pile_distance(grid, pile) > radius_over_D * pile.diameter_m)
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
    same surface (the initial surface is not at hand); :func:`metrics_bed` measures from
    the t = 0 surface instead."""
    c = case_dict(case)
    grid, pile = Grid.from_case(c), Pile.from_case(c)
    zb = bed_surface(x, y, z, r, grid, pile, d50=float(c["grains"]["diameter_m"]),
                     z_floor=float(c["domain"]["min_m"][2]))
    return max_scour(zb, grid, pile)[0]


# ==== run directory ==================================================================
def read_grains(path) -> dict:
    """A grain snapshot: {'id', 'x_m', 'y_m', 'z_m', 'r_m'} arrays (empty if no rows)."""
    path = Path(path)
    with path.open() as fh:
        head = [h.strip() for h in fh.readline().strip().split(",")]
    need = ("x_m", "y_m", "z_m", "r_m")
    missing = [k for k in need if k not in head]
    if missing:
        raise ValueError(f"{path}: header {head} lacks {missing}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")          # a header-only file: no rows
        a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if a.size == 0:
        a = np.zeros((0, len(head)))
    out = {k: a[:, head.index(k)].astype(float) for k in need}
    out["id"] = (a[:, head.index("id")].astype(np.int64) if "id" in head
                 else np.arange(a.shape[0]))
    return out


def snapshots(run_dir) -> list:
    """[(t_s, name, path)] of RUN/yade/grains/<t>.csv, by time."""
    d = Path(run_dir) / "yade" / "grains"
    out = []
    for p in d.glob("*.csv") if d.is_dir() else ():
        try:
            out.append((float(p.stem), p.stem, p))
        except ValueError:
            continue
    return sorted(out)


class BedRun:
    """A run's bed: grid, pile, initial surface and level, surfaces by snapshot."""

    def __init__(self, run_dir, *, phi_threshold: float = PHI_THRESHOLD,
                 cell_over_d50: float = CELL_OVER_D50,
                 radius_over_D: float = NEAR_PILE_OVER_D):
        self.run_dir = Path(run_dir)
        self.case = load_case(self.run_dir)
        _need_channel(self.case)
        self.grid = Grid.from_case(self.case, cell_over_d50)
        self.pile = Pile.from_case(self.case)
        self.d50 = float(self.case["grains"]["diameter_m"])
        self.z_floor = float(self.case["domain"]["min_m"][2])
        self.phi_threshold = phi_threshold
        self.radius_over_D = radius_over_D
        self.bed_thickness = _bed_thickness(self.case)
        self.snaps = snapshots(self.run_dir)
        if not self.snaps:
            raise FileNotFoundError(f"{self.run_dir / 'yade' / 'grains'}: no grain snapshots "
                                    f"(<t>.csv)")
        self._z, self.counts = {}, {}
        t0 = self.snaps[0]
        self.initial = t0[1] if t0[0] == 0.0 else None
        if self.initial is not None:
            self.z0 = self.surface(self.initial)
            self.level = bed_level(self.z0, self.grid, self.pile, radius_over_D=radius_over_D)
            self.level_source = "far-field mean of the t = 0 surface"
        else:
            self.z0 = None
            self.level = self.bed_thickness
            self.level_source = ("scene.bed_thickness_m (no t = 0 snapshot)"
                                 if self.level is not None else
                                 "far-field mean of each snapshot (no t = 0 snapshot, no "
                                 "scene.bed_thickness_m)")

    @property
    def names(self) -> list:
        return [s[1] for s in self.snaps]

    def time_of(self, name: str) -> float:
        return {s[1]: s[0] for s in self.snaps}[name]

    def grains(self, name: str) -> dict:
        return read_grains({s[1]: s[2] for s in self.snaps}[name])

    def surface(self, name: str) -> np.ndarray:
        if name not in self._z:
            g = self.grains(name)
            self.counts[name] = int(len(g["x_m"]))
            self._z[name] = bed_surface(g["x_m"], g["y_m"], g["z_m"], g["r_m"], self.grid,
                                        self.pile, d50=self.d50, z_floor=self.z_floor,
                                        phi_threshold=self.phi_threshold)
        return self._z[name]

    def level_for(self, z) -> float:
        return self.level if self.level is not None else bed_level(
            z, self.grid, self.pile, radius_over_D=self.radius_over_D)

    def dz(self, z) -> np.ndarray:
        return z - self.z0 if self.z0 is not None else z - self.level_for(z)

    def history_row(self, name: str) -> tuple:
        z = self.surface(name)
        lev = self.level_for(z)
        s = scour_at_samples(z, self.grid, self.pile, lev)
        smax = max_scour(z, self.grid, self.pile, lev, radius_over_D=self.radius_over_D)[0]
        return (self.time_of(name), s["front"], s["side_left"], s["side_right"], s["back"],
                smax)


def scour_history(run_dir, **options) -> list:
    """Rows (t_s, front_m, side_left_m, side_right_m, back_m, max_m) of scour depth over
    every snapshot (HISTORY_COLUMNS); options as for :class:`BedRun`."""
    bed = run_dir if isinstance(run_dir, BedRun) else BedRun(run_dir, **options)
    return [bed.history_row(n) for n in bed.names]


def _num(v):
    return None if v is None or not math.isfinite(v) else float(v)


def metrics_bed(run_dir, time: str | None = None, **options) -> dict:
    """Bed metrics at a snapshot (default: the last), SI units; definitions in the
    module docstring."""
    bed = run_dir if isinstance(run_dir, BedRun) else BedRun(run_dir, **options)
    name = time if time is not None else bed.names[-1]
    z = bed.surface(name)
    g, p, D = bed.grid, bed.pile, bed.pile.diameter_m
    lev = bed.level_for(z)
    smax, (xm, ym) = max_scour(z, g, p, lev, radius_over_D=bed.radius_over_D)
    samples = scour_at_samples(z, g, p, lev)
    pts = sample_points(g, p)
    near = near_pile_mask(g, p, bed.radius_over_D) & np.isfinite(z)
    depth = np.where(near, lev - z, np.nan)
    dep = float(np.nanmax(-depth)) if near.any() else float("nan")
    cell_area = g.hx * g.hy * np.nan_to_num(open_fraction(g, p))
    hole = float(np.nansum(np.clip(depth, 0.0, None) * cell_area))
    ff = (far_field_stats(bed.z0, z, g, p, radius_over_D=bed.radius_over_D)
          if bed.z0 is not None else far_field_stats(np.full(g.shape, lev), z, g, p,
                                                      radius_over_D=bed.radius_over_D))
    n0 = bed.counts[bed.initial] if bed.initial is not None else None
    theta = (math.degrees(math.atan2(ym - p.y_m, -(xm - p.x_m))) if math.isfinite(xm)
             else None)
    return {
        "time_s": bed.time_of(name), "snapshot": name, "snapshots": len(bed.snaps),
        "d50_m": bed.d50, "pile_diameter_m": D, "pile_axis_m": [p.x_m, p.y_m],
        "grid": g.as_dict(),
        "surface_definition": (f"solid fraction {bed.phi_threshold:g} over a column, "
                               f"averaged over 1 d50 in height (postproc/bed.py)"),
        "phi_threshold": bed.phi_threshold,
        "bed_level_initial_m": _num(lev), "bed_level_source": bed.level_source,
        "bed_thickness_m": bed.bed_thickness,
        "bed_level_minus_thickness_m": (_num(lev - bed.bed_thickness)
                                        if bed.bed_thickness and lev is not None else None),
        "max_scour_depth_m": _num(smax),
        "max_scour_location_m": [_num(xm), _num(ym)],
        "max_scour_over_D": _num(smax / D),
        "max_scour_location_over_D": [_num((xm - p.x_m) / D), _num((ym - p.y_m) / D)],
        "max_scour_theta_deg": _num(theta),
        "scour_depth_front_m": _num(samples["front"]),
        "scour_depth_side_left_m": _num(samples["side_left"]),
        "scour_depth_side_right_m": _num(samples["side_right"]),
        "scour_depth_back_m": _num(samples["back"]),
        "sample_radius_m": _num(math.hypot(pts["front"][0] - p.x_m, pts["front"][1] - p.y_m)),
        "max_deposition_near_pile_m": _num(dep),
        "scour_hole_volume_m3": hole,
        "near_pile_radius_m": bed.radius_over_D * D,
        "far_field_bed_change_m": _num(ff["max_abs_m"]),
        "far_field_bed_change_mean_m": _num(ff["mean_m"]),
        "far_field_bed_change_rms_m": _num(ff["rms_m"]),
        # below the far field's current mean level (the 'undisturbed bed' of flume
        # practice): the whole bed's settling or rise after release drops out
        "max_scour_below_far_field_m": (_num(smax + ff["mean_m"])
                                        if smax is not None and ff["mean_m"] is not None
                                        else None),
        "far_field_columns": ff["columns"],
        "far_field_region": (f"column centres farther than {bed.radius_over_D:g} D from the "
                             f"pile axis and at least {g.dx:.4g} m (one column) from the "
                             f"bed's ends x = {g.x0:.4g}, {g.x1:.4g} m"),
        "dz_reference": ("t = 0 surface" if bed.z0 is not None else "bed level"),
        "grains": bed.counts[name], "grains_initial": n0,
    }


# ==== writers ========================================================================
def _f(v) -> str:
    return f"{float(v):.9g}"


def write_surface_csv(path, grid: Grid, z_bed, dz) -> None:
    X, Y = grid.centres()
    rows = ["x_m,y_m,z_bed_m,dz_m"]
    rows += [f"{_f(a)},{_f(b)},{_f(c)},{_f(d)}"
             for a, b, c, d in zip(X.ravel(), Y.ravel(), np.ravel(z_bed), np.ravel(dz))]
    write_text(path, "\n".join(rows) + "\n")


def write_profiles_csv(path, prof: dict) -> None:
    rows = [",".join(PROFILE_COLUMNS)]
    for name, p in prof.items():
        rows += [f"{name},{_f(s)},{_f(zb)},{_f(d)}"
                 for s, zb, d in zip(p["s_m"], p["z_bed_m"], p["dz_m"])]
    write_text(path, "\n".join(rows) + "\n")


def write_history_csv(path, rows) -> None:
    lines = [",".join(HISTORY_COLUMNS)] + [",".join(_f(v) for v in r) for r in rows]
    write_text(path, "\n".join(lines) + "\n")


def _save_mesh(mesh, path: Path) -> None:
    tmp = tmp_beside(path)
    mesh.save(str(tmp))
    os.replace(tmp, path)


def surface_vtk(grid: Grid, z_bed, dz, level: float, z_bed0=None, t_s: float | None = None):
    """pyvista.StructuredGrid of the bed surface: points at the column centres,
    z = z_bed (the level inside the pile, whose cells are hidden)."""
    import pyvista as pv
    X, Y = grid.centres()
    z = np.asarray(z_bed, float)
    pile = ~np.isfinite(z)
    Z = np.where(pile, level, z)
    sg = pv.StructuredGrid(X.T[:, :, None], Y.T[:, :, None], Z.T[:, :, None])
    sg.point_data["z_bed_m"] = z.ravel()
    sg.point_data["dz_m"] = np.asarray(dz, float).ravel()
    sg.point_data["scour_depth_m"] = (level - z).ravel()
    if z_bed0 is not None:
        sg.point_data["z_bed_initial_m"] = np.asarray(z_bed0, float).ravel()
    if t_s is not None:
        sg.field_data["time_s"] = np.array([t_s])
    if grid.nx > 1 and grid.ny > 1:
        hide = pile[:-1, :-1] | pile[1:, :-1] | pile[:-1, 1:] | pile[1:, 1:]
        if hide.any():
            sg = sg.hide_cells(np.flatnonzero(hide.ravel()))
    return sg


def grains_vtk(grains: dict):
    import pyvista as pv
    pts = np.column_stack([grains["x_m"], grains["y_m"], grains["z_m"]])
    cloud = pv.PolyData(pts if len(pts) else np.zeros((0, 3)))
    cloud.point_data["radius_m"] = grains["r_m"]
    cloud.point_data["diameter_m"] = 2.0 * grains["r_m"]
    cloud.point_data["id"] = grains["id"]
    return cloud


def figure_bed_change(path, grid: Grid, pile: Pile, dz, metrics: dict, title: str = "") -> None:
    plt = pyplot()
    from matplotlib.patches import Circle
    X, Y = grid.centres()
    d = np.ma.masked_invalid(np.asarray(dz, float))
    lim = float(np.nanmax(np.abs(dz))) if np.isfinite(dz).any() else 0.0
    lim = max(lim, 1e-6 * pile.diameter_m)
    aspect = (grid.y1 - grid.y0) / (grid.x1 - grid.x0)
    fig, ax = plt.subplots(figsize=(10, max(3.0, 10 * aspect) + 1.0))
    from matplotlib.ticker import MaxNLocator
    levels = np.linspace(-lim, lim, 22)          # an odd number of bands: 0 in the middle one
    ticks = MaxNLocator(nbins=8, symmetric=True).tick_values(-lim, lim)
    cs = ax.contourf(X, Y, d, levels=levels, cmap="RdBu", extend="neither")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")      # a flat field has no contour lines
        ax.contour(X, Y, d, levels=ticks[ticks != 0], colors="k", linewidths=0.4)
    fig.colorbar(cs, ax=ax, ticks=ticks[np.abs(ticks) <= lim],
                 label="bed change dz (m): < 0 erosion, > 0 deposition")
    ax.add_patch(Circle((pile.x_m, pile.y_m), pile.radius_m, fc="0.6", ec="k", zorder=3))
    xm, ym = metrics["max_scour_location_m"]
    if xm is not None:
        ax.plot(xm, ym, "kx", ms=9, mew=2,
                label=f"max scour {metrics['max_scour_depth_m']:.4g} m "
                      f"({metrics['max_scour_over_D']:.3g} D)")
    for name, (px, py) in sample_points(grid, pile).items():
        ax.plot(px, py, "k.", ms=5)
    ax.set(xlim=(grid.x0, grid.x1), ylim=(grid.y0, grid.y1), aspect="equal",
           xlabel="x (m), from the inlet", ylabel="y (m)",
           title=title or f"bed change at t = {metrics['time_s']:g} s")
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save_fig(fig, path)
    plt.close(fig)


def figure_profiles(path, pile: Pile, prof: dict, prof0: dict | None, level, t_s: float,
                    title: str = "") -> None:
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(9, 7))
    spans = {"centreline": (pile.x_m, "x (m), from the inlet, at y = W/2"),
             "transverse": (pile.y_m, "y (m), at x = pile axis")}
    for ax, (name, p) in zip(axes, prof.items()):
        c, xlabel = spans[name]
        if prof0 is not None:
            ax.plot(prof0[name]["s_m"], prof0[name]["z_bed_m"], "0.5", lw=1, label="t = 0")
        ax.plot(p["s_m"], p["z_bed_m"], "b.-", ms=3, label=f"t = {t_s:g} s")
        if level is not None:
            ax.axhline(level, color="k", lw=0.6, ls="--", label="initial bed level")
        ax.axvspan(c - pile.radius_m, c + pile.radius_m, color="0.8", label="pile")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set(xlabel=xlabel, ylabel="z_bed (m)", title=name)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title or f"bed profiles at t = {t_s:g} s")
    fig.tight_layout()
    save_fig(fig, path)
    plt.close(fig)


def figure_history(path, rows, title: str = "") -> None:
    plt = pyplot()
    a = np.array(rows, float).reshape(-1, len(HISTORY_COLUMNS))
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for k, name in enumerate(HISTORY_COLUMNS[1:], start=1):
        ax.plot(a[:, 0], a[:, k], "o-" if name == "max_m" else ".-", ms=4,
                lw=2 if name == "max_m" else 1, label=name[:-2].replace("_", " "))
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set(xlabel="t (s)", ylabel="scour depth (m)", title=title or "scour depth at the pile")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_fig(fig, path)
    plt.close(fig)


def _pvd(path: Path, entries) -> None:
    body = "\n".join(f'    <DataSet timestep="{t!r}" group="" part="0" file="{f}"/>'
                     for t, f in entries)
    write_text(path, '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                     f"  <Collection>\n{body}\n  </Collection>\n</VTKFile>\n")


def export_bed(run_dir, formats=FORMATS, out_dir=None, times: str = "last",
               **options) -> dict:
    """Write the bed files (module docstring) under RUN/bed/ (or out_dir).

    formats: any of 'csv', 'vtk', 'png' (a list or 'csv,vtk,png'); times: 'last' (the
    field files of the last snapshot) or 'all' (of every snapshot); metrics_bed.json is
    always written. Returns {'out_dir', 'times', 'files', 'metrics'}.
    """
    if isinstance(formats, str):
        formats = [f.strip() for f in formats.split(",") if f.strip()]
    bad = sorted(set(formats) - set(FORMATS))
    if bad:
        raise ValueError(f"format(s) {bad} unknown; known: {', '.join(FORMATS)}")
    if times not in ("last", "all"):
        raise ValueError(f"times = {times!r}: 'last' or 'all'")
    bed = BedRun(run_dir, **options)
    out = Path(out_dir) if out_dir is not None else bed.run_dir / "bed"
    out.mkdir(parents=True, exist_ok=True)
    names = bed.names if times == "all" else bed.names[-1:]
    files, series = [], []
    prof0 = (profiles(bed.z0, bed.grid, bed.pile, bed.z0) if bed.z0 is not None else None)
    for name in names:
        z = bed.surface(name)
        t = bed.time_of(name)
        dz = bed.dz(z)
        lev = bed.level_for(z)
        prof = profiles(z, bed.grid, bed.pile, bed.z0, lev)
        if "csv" in formats:
            write_surface_csv(out / f"z_bed_{name}.csv", bed.grid, z, dz)
            write_profiles_csv(out / f"profiles_{name}.csv", prof)
            files += [f"z_bed_{name}.csv", f"profiles_{name}.csv"]
        if "vtk" in formats:
            _save_mesh(surface_vtk(bed.grid, z, dz, lev, bed.z0, t), out / f"bed_{name}.vts")
            _save_mesh(grains_vtk(bed.grains(name)), out / f"grains_{name}.vtp")
            files += [f"bed_{name}.vts", f"grains_{name}.vtp"]
            series.append((t, f"bed_{name}.vts"))
        if "png" in formats:
            m = metrics_bed(bed, name)
            figure_bed_change(out / f"bed_change_{name}.png", bed.grid, bed.pile, dz, m)
            figure_profiles(out / f"profiles_{name}.png", bed.pile, prof, prof0, lev, t)
            files += [f"bed_change_{name}.png", f"profiles_{name}.png"]
    if len(series) > 1:
        _pvd(out / "bed.pvd", series)
        files.append("bed.pvd")
    rows = scour_history(bed)
    if "csv" in formats:
        write_history_csv(out / "scour_history.csv", rows)
        files.append("scour_history.csv")
    if "png" in formats:
        figure_history(out / "scour_history.png", rows)
        files.append("scour_history.png")
    metrics = metrics_bed(bed)
    write_json(out / "metrics_bed.json", metrics)
    files.append("metrics_bed.json")
    return {"out_dir": str(out), "times": names, "files": files, "metrics": metrics}
