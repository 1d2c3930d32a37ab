# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Bed surface z_bed(x, y) from the grains: each column's solid-fraction profile and
the height where it falls to the threshold (:func:`bed_surface`). numpy only.

Definition (SI units throughout)
--------------------------------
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
"""
from __future__ import annotations

import math

import numpy as np

from .geometry import Grid, Pile, open_fraction

#: Bed surface: solid fraction at the surface (a third of a poured random packing's ~0.6).
PHI_THRESHOLD = 0.2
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


def _sphere_below(u, r):
    """Volume of a sphere of radius r below the height u above its centre."""
    u = np.clip(u, -r, r)
    # products, not ** 3: numpy's power is 4x slower, and this ran for 4.5 of the
    # 7.3 s of one bed export on the paper bed
    return np.pi * (r * r * (u + r) - (u * u * u + r * r * r) / 3.0)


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
