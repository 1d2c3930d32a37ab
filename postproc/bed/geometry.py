# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Bed geometry of a pile-channel case: the case as a dict, the pile (:class:`Pile`),
the grid of bed columns (:class:`Grid`), distances from the pile axis and each column's
area outside the pile (:func:`open_fraction`).

A ``domain.kind = 'pile_channel'`` case: inlet x = 0, floor z = 0, side walls y = 0 and
y = W, pile axis at (pile.x_m, W/2); the grid covers scene.bed_x_range_m in columns of
about CELL_OVER_D50 * grains.diameter_m (d50). numpy only.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: Nominal column width over d50.
CELL_OVER_D50 = 2.0
#: Sub-samples per side for a column's area outside the pile.
AREA_SUBSAMPLES = 8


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
    from scour import case as case_mod
    from scour.core import files
    from scour.core.paths import existing_run
    path = existing_run(run_dir, "the bed analysis") / "case.json"
    try:
        return case_mod.load(path).as_dict()
    except case_mod.CaseError:   # a schema that moved on: the dict as written, if it parses
        return files.read_json(path, "case file")


def require_channel(c: dict) -> None:
    """Refuse a case that is not a pile channel: the bed analysis needs its geometry."""
    kind = c.get("domain", {}).get("kind")
    if kind != "pile_channel":
        from scour.core.errors import CaseError     # a ValueError
        raise CaseError(f"case {c.get('name', '?')!r}: domain.kind = {kind!r}; the bed "
                         f"analysis needs a 'pile_channel' case")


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
        require_channel(c)
        shape, count = c["pile"].get("shape", "circle"), c["pile"].get("count", 1)
        if shape != "circle" or count != 1:    # the measures are radii from one axis
            from scour.core.errors import CaseError     # a ValueError
            raise CaseError(f"case {c.get('name', '?')!r}: pile.shape = {shape!r}, "
                            f"pile.count = {count}: the bed analysis measures around one "
                            f"circular pile; allowed: pile.shape = 'circle', pile.count = 1")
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
        require_channel(c)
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


def pile_distance(grid: Grid, pile: Pile) -> np.ndarray:
    """Distance of each column centre from the pile axis (ny, nx)."""
    X, Y = grid.centres()
    return np.hypot(X - pile.x_m, Y - pile.y_m)


def open_fraction(grid: Grid, pile: Pile | None = None, n: int = AREA_SUBSAMPLES) -> np.ndarray:
    """Fraction of each column's area outside the pile (ny, nx); NaN where the column
    centre is inside the pile (the masked footprint). At least 1/2 elsewhere."""
    frac = np.ones(grid.shape)
    if pile is None:
        return frac
    R = pile.radius_m
    dist = pile_distance(grid, pile)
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
