# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
r"""The O-grid mesh of a circular pile standing on the bed of a rectangular channel
(or of a square pier, or of two of them in tandem).

One job: from plain SI arguments (:class:`PileMesh`) check the mesh, lay out its
blocks (``topology``), and say how many cells it has and how fine it is next to
the walls. scour/foam/block_mesh.py writes it as ``system/blockMeshDict``.

Coordinates: x streamwise (inlet at x = 0, outlet at x = L), y spanwise (side walls
at y = 0 and y = W), z up (bed at z = 0, rigid lid at z = H). The pile axis is the
vertical line x = ``x_m``, y = W/2 (the channel centreline; the pile is always on it,
so both side blocks are the same).

Plan view (one layer; everything is extruded from z = 0 to z = H)::

      y=W +--------+-----------+------------------+
          | (0,2)  |   (1,2)   |      (2,2)       |
          +--------+-----------+------------------+ y = W/2 + a
          |        | \   1   / |                  |
          | (0,1)  | 2 ( O ) 0 |      (2,1)       |     ring blocks 0..3 between
          |        | /   3   \ |                  |     the pile (radius D/2) and
          +--------+-----------+------------------+ y = W/2 - a   the square
          | (0,0)  |   (1,0)   |      (2,0)       |
      y=0 +--------+-----------+------------------+
         x=0   x_m - a     x_m + a               x=L

* an O-grid of four ring blocks between the cylinder (arc edges) and a square of
  half-width a = ``square_half_width_over_D`` * D; the ring block corners sit on
  the diagonals (45, 135, 225, 315 degrees);
* eight H-type blocks fill the rest of the rectangle; the middle column/row share
  the ring's perimeter cells along the square's sides.

Cells: ``n_perimeter`` around the pile (a multiple of 4, >= 16: each ring block
takes a quarter, and each side of the square carries the same quarter into the
H-blocks), ``n_radial`` across the ring, ``nz`` over the depth, ``n_upstream`` /
``n_downstream`` / ``n_side`` in the outer blocks (x before the square, x after it,
y in each side strip).

Gradings are blockMesh expansion ratios (last cell / first cell of a block edge),
always given here as "coarse end / fine end" (>= 1):

* ``radial_grading``: outermost ring cell / cell on the pile;
* ``z_grading``: top cell / bed cell;
* ``upstream_grading``, ``downstream_grading``, ``side_grading``: cell at the channel
  boundary / cell next to the square. ``None`` (default) chooses the ratio so that
  the cell next to the square has the size of the ring's outermost radial cell on
  the pile's axes (no size jump across the square's sides); if the block has
  too few cells to do that (uniform cells already smaller), it is uniform.

Other structures (defaults: one circle, the mesh above exactly):

* ``shape = "square"``: a square pier of side D, faces normal to x and y. The ring
  blocks' inner edges are straight (no arcs) and their inner corners are the pier's
  corners, on the same diagonals as the O-grid square's: each ring block is a
  trapezoid between two parallel lines, so the first cell has the same wall-normal
  size along a whole face;
* ``count = 2``: a second pile ``spacing_m`` behind the first (centre to centre, on
  the centreline, same shape and O-grid). The columns along x are upstream | O-grid
  1 | gap | O-grid 2 | downstream; the gap between the two squares is two columns
  meeting in its middle (``n_between`` cells in all), each graded from its square
  like the outer strips. Both piles are the one wall patch ``pile``.

Patches: ``inlet`` (x = 0), ``outlet`` (x = L), ``sides`` (y = 0 and y = W, type
``symmetry`` by default: one patch with two opposite planes, so not
``symmetryPlane``), ``bed`` (z = 0, wall), ``top`` (z = H, rigid lid, ``symmetry``
by default), ``pile`` (the cylinder, wall). ``sides_type`` / ``top_type`` =
``"patch"`` lets the caller put a slip condition there instead.

Stdlib only, like the rest of scour/case/ (YADE imports the case).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

from scour.core.errors import CaseError

from .params import allowed_range

#: The O-grid square must keep at least this gap (times D) to every channel boundary.
MIN_GAP_OVER_D = 0.25

PATCH_NAMES = ("inlet", "outlet", "sides", "bed", "top", "pile")


class PileMeshError(CaseError):
    """A PileMesh parameter is outside its allowed range (a ValueError: the CLI
    reports it like any other bad case input)."""


@dataclass(frozen=True)
class PileMesh:
    """A pile on the bed of a rectangular channel, all lengths in metres.

    Defaults are the scaled Roulund et al. (2005) rigid-bed case at the 'coarse'
    level of :func:`roulund_preset` (D = 0.536 m, depth 0.54 m, 12 D x 8 D, pile 4 D
    from the inlet). Grading conventions: see the module docstring.
    """
    D_m: float = 0.536                 # pile diameter
    x_m: float = 4 * 0.536             # pile axis: distance from the inlet
    L_m: float = 12 * 0.536            # channel length (x)
    W_m: float = 8 * 0.536             # channel width (y); pile on y = W/2
    H_m: float = 0.54                  # water depth (z)
    n_perimeter: int = 48              # cells around the pile, multiple of 4, >= 16
    n_radial: int = 16                 # cells across the O-grid ring
    square_half_width_over_D: float = 1.0   # O-grid square half-width / D
    radial_grading: float = 8.0        # outer ring cell / cell on the pile
    nz: int = 16                       # cells over the depth
    z_grading: float = 10.0            # top cell / bed cell
    n_upstream: int = 14               # x cells between inlet and square
    n_downstream: int = 24             # x cells between square and outlet
    n_side: int = 12                   # y cells in each side strip
    upstream_grading: Optional[float] = None    # None: match the ring's outer cell
    downstream_grading: Optional[float] = None
    side_grading: Optional[float] = None
    sides_type: str = "symmetry"       # or "patch" (then a slip BC in 0/)
    top_type: str = "symmetry"         # or "patch"
    # Added after the one-circle mesh; at these defaults the mesh (and the
    # blockMeshDict's text, see scour/foam/block_mesh.py) is exactly the old one.
    shape: str = "circle"              # or "square": side D, faces normal to x and y
    count: int = 1                     # piles on the centreline: 1, or 2 in tandem
    spacing_m: float = 0.0             # count = 2: centre to centre along x; 0 for one
    n_between: int = 8                 # count = 2: x cells between the two O-grid squares

    def __post_init__(self):
        check(self)

    # ---- derived geometry ---------------------------------------------------
    @property
    def R_m(self) -> float:
        return 0.5 * self.D_m

    @property
    def a_m(self) -> float:
        """Half-width of the O-grid square."""
        return self.square_half_width_over_D * self.D_m

    @property
    def y_m(self) -> float:
        return 0.5 * self.W_m

    @property
    def xs_m(self) -> tuple:
        """The pile axes' x, upstream first (the second ``spacing_m`` behind x_m)."""
        return tuple(self.x_m + i * self.spacing_m for i in range(self.count))

    @property
    def q(self) -> int:
        """Cells on one side of the square (a quarter of the perimeter)."""
        return self.n_perimeter // 4


# ---- validation -------------------------------------------------------------------
_INT = {"n_perimeter": (16, 4096), "n_radial": (2, 10000), "nz": (1, 10000),
        "n_upstream": (1, 100000), "n_downstream": (1, 100000), "n_side": (1, 100000),
        "count": (1, 2), "n_between": (2, 100000)}
_POS = {"D_m": 100.0, "L_m": 1.0e4, "W_m": 1.0e4, "H_m": 1.0e4}     # (0, hi] m
_GRADING = {"radial_grading": (1.0, 1000.0), "z_grading": (1.0, 1000.0),
            "upstream_grading": (1.0, 1000.0), "downstream_grading": (1.0, 1000.0),
            "side_grading": (1.0, 1000.0), "square_half_width_over_D": (0.75, 10.0)}
_CHOICES = {"sides_type": ("symmetry", "patch"), "top_type": ("symmetry", "patch"),
            "shape": ("circle", "square")}


def _bad(name, value, unit, allowed, why="is outside the allowed range", context=""):
    u = f" {unit}" if unit else ""
    raise PileMeshError(f"PileMesh.{name} = {value!r}{u} {why} {allowed}{u}"
                        + (f" {context}" if context else ""))


def _fit(name, value, lo, hi, why, context):
    """A bound computed from other parameters: the range, or that nothing fits."""
    raise PileMeshError(f"PileMesh.{name} = {value!r} m {why} "
                        f"{allowed_range(lo, hi, 'm', '.6g', empty='the pile is too large')} "
                        f"{context}")


def _finite(name, v, unit):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise PileMeshError(f"PileMesh.{name} = {v!r} must be a finite number ({unit or '1'})")


def check(pm: PileMesh) -> None:
    """Refuse a PileMesh that blockMesh would not mesh sensibly (PileMeshError)."""
    for name, (lo, hi) in _INT.items():
        v = getattr(pm, name)
        if isinstance(v, bool) or not isinstance(v, int):
            raise PileMeshError(f"PileMesh.{name} = {v!r} must be an integer in [{lo}, {hi}]")
        if not lo <= v <= hi:
            _bad(name, v, "", f"[{lo}, {hi}]",
                 context="(a multiple of 4)" if name == "n_perimeter" else "")
    if pm.n_perimeter % 4:
        _bad("n_perimeter", pm.n_perimeter, "", "[16, 4096] in steps of 4",
             "is not a multiple of 4 (one quarter per ring block); allowed:")
    for name, hi in _POS.items():
        v = getattr(pm, name)
        _finite(name, v, "m")
        if not 0.0 < v <= hi:
            _bad(name, v, "m", f"(0, {hi!r}]")
    for name, (lo, hi) in _GRADING.items():
        v = getattr(pm, name)
        if v is None and name.endswith(("stream_grading", "side_grading")):
            continue
        _finite(name, v, "1")
        if not lo <= v <= hi:
            _bad(name, v, "", f"[{lo!r}, {hi!r}]")
    for name, choices in _CHOICES.items():
        v = getattr(pm, name)
        if v not in choices:
            raise PileMeshError(f"PileMesh.{name} = {v!r} is not allowed: must be one of "
                                f"{', '.join(map(repr, choices))}")
    _finite("x_m", pm.x_m, "m")
    _finite("spacing_m", pm.spacing_m, "m")
    gap = MIN_GAP_OVER_D * pm.D_m
    a = pm.a_m
    ctx = (f"(square_half_width_over_D = {pm.square_half_width_over_D!r}, D_m = {pm.D_m!r} m: "
           f"the O-grid square of half-width {a:.6g} m must stay {MIN_GAP_OVER_D} D = "
           f"{gap:.6g} m inside the channel)")
    if pm.count == 1 and pm.spacing_m != 0.0:
        _bad("spacing_m", pm.spacing_m, "m", "[0.0, 0.0]",
             "places a second pile but PileMesh.count = 1: allowed",
             "(set PileMesh.count = 2 for two piles)")
    s_lo = 2 * (a + gap)         # the two O-grid squares and a gap each side of the middle
    if pm.count == 2 and not pm.spacing_m >= s_lo:
        _fit("spacing_m", pm.spacing_m, s_lo, _POS["L_m"],
             "leaves no room between the two piles' O-grid squares:",
             f"(2 (square_half_width_over_D D + {MIN_GAP_OVER_D} D) with "
             f"PileMesh.square_half_width_over_D = {pm.square_half_width_over_D!r}, "
             f"PileMesh.D_m = {pm.D_m!r} m)")
    span = pm.spacing_m * (pm.count - 1)      # first axis to last
    lo, hi = a + gap, pm.L_m - a - gap - span
    if lo > hi:
        _fit("L_m", pm.L_m, 2 * (a + gap) + span, _POS["L_m"],
             "is too short for the pile" + ("s:" if pm.count > 1 else ":"), ctx)
    if not lo <= pm.x_m <= hi:
        what = ("puts the pile's O-grid outside the channel:" if pm.count == 1 else
                f"puts the piles' O-grids (the second spacing_m = {pm.spacing_m!r} m "
                f"behind) outside the channel:")
        _fit("x_m", pm.x_m, lo, hi, what, f"for L_m = {pm.L_m!r} m {ctx}")
    if pm.W_m < 2 * (a + gap):
        _fit("W_m", pm.W_m, 2 * (a + gap), _POS["W_m"], "is too narrow for the pile:", ctx)


# ---- grading arithmetic (blockMesh's simpleGrading: geometric cells) ----------------
def cell_sizes(length: float, n: int, expansion: float) -> list:
    """Sizes of the n cells of an edge of this length with blockMesh expansion ratio
    ``expansion`` = last cell / first cell (geometric progression)."""
    if n == 1 or expansion == 1.0:
        return [length / n] * n
    r = expansion ** (1.0 / (n - 1))
    first = length * (r - 1.0) / (r ** n - 1.0)
    return [first * r ** i for i in range(n)]


def node_positions(start: float, length: float, n: int, expansion: float) -> list:
    """The n + 1 node coordinates along such an edge, from ``start``."""
    out, s = [start], start
    for h in cell_sizes(length, n, expansion):
        s += h
        out.append(s)
    out[-1] = start + length
    return out


def grading_for_first_cell(length: float, n: int, first: float) -> float:
    """The expansion ratio (last / first, >= 1) that gives a first cell of size
    ``first`` on an edge of ``length`` with n cells; 1.0 when uniform cells are
    already no larger than ``first``. Use it to turn a wanted bed or pile first-cell
    size (y+) into ``z_grading`` / ``radial_grading``."""
    if not (length > 0 and first > 0 and n >= 1):
        raise ValueError(f"grading_for_first_cell: need length > 0, n >= 1, first > 0 "
                         f"(got {length!r}, {n!r}, {first!r})")
    if n == 1 or first * n >= length:
        return 1.0
    lo, hi = 1.0, 2.0
    while first * (hi ** n - 1.0) / (hi - 1.0) < length:   # total length grows with r
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if first * (mid ** n - 1.0) / (mid - 1.0) < length:
            lo = mid
        else:
            hi = mid
    return (0.5 * (lo + hi)) ** (n - 1)


def _between_counts(pm: PileMesh) -> tuple:
    """x cells of the two halves of the gap between two O-grid squares (each half is
    graded from its square towards the middle)."""
    return pm.n_between // 2, pm.n_between - pm.n_between // 2


def outer_gradings(pm: PileMesh) -> dict:
    """The expansion ratios (far cell / cell next to the square) used for the outer
    strips (and, for two piles, each half of the gap between them, ``between_first``
    and ``between_second``); ``None`` parameters are matched to the ring's outermost cell."""
    h_match = cell_sizes(pm.a_m - pm.R_m, pm.n_radial, pm.radial_grading)[-1]
    lengths = {"upstream": pm.x_m - pm.a_m, "downstream": pm.L_m - pm.xs_m[-1] - pm.a_m,
               "side": pm.y_m - pm.a_m}
    counts = {"upstream": pm.n_upstream, "downstream": pm.n_downstream, "side": pm.n_side}
    out = {}
    for key in lengths:
        given = getattr(pm, f"{key}_grading")
        out[key] = (given if given is not None
                    else grading_for_first_cell(lengths[key], counts[key], h_match))
    if pm.count == 2:
        half = 0.5 * (pm.spacing_m - 2 * pm.a_m)
        for key, n in zip(("between_first", "between_second"), _between_counts(pm)):
            out[key] = grading_for_first_cell(half, n, h_match)
    return out


# ---- counts and resolution -------------------------------------------------------
def _x_columns(pm: PileMesh) -> list:
    """The x columns of blocks, inlet to outlet: (kind, x start, x end, cells, grading
    along +x); kind is "square" for a pile's O-grid column."""
    q, a, g = pm.q, pm.a_m, outer_gradings(pm)
    xs = pm.xs_m
    cols = [("outer", 0.0, xs[0] - a, pm.n_upstream, 1.0 / g["upstream"])]
    for i, xc in enumerate(xs):
        cols.append(("square", xc - a, xc + a, q, 1.0))
        if i + 1 < len(xs):            # the gap to the next pile, fine at both squares
            mid = 0.5 * (xc + xs[i + 1])
            n1, n2 = _between_counts(pm)
            cols.append(("outer", xc + a, mid, n1, g["between_first"]))
            cols.append(("outer", mid, xs[i + 1] - a, n2, 1.0 / g["between_second"]))
    cols.append(("outer", xs[-1] + a, pm.L_m, pm.n_downstream, g["downstream"]))
    return cols


def cells_per_layer(pm: PileMesh) -> int:
    q = pm.q
    ring = pm.count * pm.n_radial * pm.n_perimeter
    nx = sum(c[3] for c in _x_columns(pm))
    outer = nx * (2 * pm.n_side + q) - pm.count * q * q
    return ring + outer


def cell_count(pm: PileMesh) -> int:
    """nz * (count n_radial n_perimeter + n_x (2 n_side + q) - count q^2),
    q = n_perimeter / 4, n_x the x cells of all columns (n_up + q + n_down for one
    pile; + n_between + q for two)."""
    return pm.nz * cells_per_layer(pm)


def first_cell_heights(pm: PileMesh) -> dict:
    """First-cell sizes next to the walls, in m (cell sizes, not centre distances:
    the first cell centre sits at half of these).

    ``bed_m``: bed-normal height of the bottom cell layer (the same everywhere).
    ``pile_min_m`` / ``pile_max_m``: pile-normal size of the first ring cell, on the
    pile's axes (the O-grid's radial line is shortest there, a - D/2) and on the
    diagonals (a sqrt(2) - D/2, the ring block corners); for a square pier both are
    (a - D/2) times the first fraction (its faces are parallel to the O-grid
    square's sides). ``pile_perimeter_m``: the cell width along the pile surface,
    pi D / n_perimeter (circle) or D / q (square).
    """
    first_ring = cell_sizes(1.0, pm.n_radial, pm.radial_grading)[0]
    square = pm.shape == "square"
    return {
        "bed_m": cell_sizes(pm.H_m, pm.nz, pm.z_grading)[0],
        "pile_min_m": (pm.a_m - pm.R_m) * first_ring,
        "pile_max_m": ((pm.a_m - pm.R_m) if square
                       else (math.sqrt(2.0) * pm.a_m - pm.R_m)) * first_ring,
        "pile_perimeter_m": (pm.D_m / pm.q if square
                             else math.pi * pm.D_m / pm.n_perimeter),
    }


def describe(pm: PileMesh) -> dict:
    """Everything a caller may want to report about the mesh (plain numbers)."""
    g = outer_gradings(pm)
    sq_side = 2 * pm.a_m / pm.q
    ring_last = cell_sizes(pm.a_m - pm.R_m, pm.n_radial, pm.radial_grading)[-1]
    return {
        "cells": cell_count(pm),
        "cells_per_layer": cells_per_layer(pm),
        "first_cell_heights_m": first_cell_heights(pm),
        "outer_gradings": g,
        "largest_cell_m": {
            "upstream_x": cell_sizes(pm.x_m - pm.a_m, pm.n_upstream, g["upstream"])[-1],
            "downstream_x": cell_sizes(pm.L_m - pm.xs_m[-1] - pm.a_m, pm.n_downstream,
                                       g["downstream"])[-1],
            "side_y": cell_sizes(pm.y_m - pm.a_m, pm.n_side, g["side"])[-1],
            "top_z": cell_sizes(pm.H_m, pm.nz, pm.z_grading)[-1],
        },
        "square_side_cell_m": sq_side,
        # The outer strips start with the ring's outermost axis cell (None gradings),
        # while the middle strips keep the perimeter spacing 2a/q: across the lines
        # that continue the square's sides the cell size jumps by this factor.
        "ring_outer_cell_m": ring_last,
        "size_jump_at_square": sq_side / ring_last,
    }


def z_nodes(pm: PileMesh) -> list:
    """The nz + 1 z-coordinates of the cell layers (the same in every block)."""
    return node_positions(0.0, pm.H_m, pm.nz, pm.z_grading)


# ---- topology -----------------------------------------------------------------------
_HEX_FACES = {"x0": (0, 4, 7, 3), "x1": (1, 2, 6, 5), "y0": (0, 1, 5, 4),
              "y1": (3, 7, 6, 2), "z0": (0, 3, 2, 1), "z1": (4, 5, 6, 7)}


def topology(pm: PileMesh) -> dict:
    """The mesh as plain Python: vertices [(x, y, z)], blocks [(8 vertex ids,
    (n1, n2, n3), (g1, g2, g3))], arcs [(v_start, v_end, (x, y, z) on the arc)],
    patches [(name, type, [4 vertex ids per face])].

    Numbering (one pile: 16 grid points + 4 on the pile per layer, as it always was):
    per layer the grid points i + nX j (nX x lines, 4 y lines), then 4 points on
    each pile; the outer blocks row by row, then each pile's 4 ring blocks. Two piles
    in tandem put two more x lines (the middle of the gap is one too) and a second
    O-grid in the same y band. A square pier's 4 points are its corners (on the
    diagonals, like the O-grid square's) and its ring blocks have straight edges."""
    yc, R, a, q = pm.y_m, pm.R_m, pm.a_m, pm.q
    cols = _x_columns(pm)
    X = [c[1] for c in cols] + [pm.L_m]
    nX = len(X)
    Y = (0.0, yc - a, yc + a, pm.W_m)
    Z = (0.0, pm.H_m)
    angles = [math.radians(-45.0 + 90.0 * m) for m in range(4)]
    # a circle's ring points sit at radius R on the diagonals; a square's at its corners
    r_in = R * math.sqrt(2.0) if pm.shape == "square" else R
    squares = [i for i, c in enumerate(cols) if c[0] == "square"]     # column of each pile
    n_layer = 4 * nX + 4 * pm.count

    def P(i, j, k):                       # grid point i (0..nX-1), j (0..3) on layer k
        return i + nX * j + n_layer * k

    def C(p, m, k):                       # pile p's point at angles[m] on layer k
        return 4 * nX + 4 * p + (m % 4) + n_layer * k

    def S(p, m, k):
        # O-grid corner at angles[m]: -45 -> (i+1, 1), 45 -> (i+1, 2), 135 -> (i, 2),
        # 225 -> (i, 1), with i the pile's square column
        i = squares[p]
        di, j = ((1, 1), (1, 2), (0, 2), (0, 1))[m % 4]
        return P(i + di, j, k)

    verts = []
    for k in range(2):
        for j in range(4):
            for i in range(nX):
                verts.append((X[i], Y[j], Z[k]))
        for xc in pm.xs_m:
            for t in angles:
                verts.append((xc + r_in * math.cos(t), yc + r_in * math.sin(t), Z[k]))

    g = outer_gradings(pm)
    NY = (pm.n_side, q, pm.n_side)
    GY = (1.0 / g["side"], 1.0, g["side"])

    blocks, kinds = [], []
    for j in range(3):
        for i, col in enumerate(cols):
            if j == 1 and col[0] == "square":
                continue
            v = [P(i, j, 0), P(i + 1, j, 0), P(i + 1, j + 1, 0), P(i, j + 1, 0)]
            v += [p + n_layer for p in v]
            blocks.append((tuple(v), (col[3], NY[j], pm.nz), (col[4], GY[j], pm.z_grading)))
            kinds.append(("outer", i, j))
    for p in range(pm.count):
        for m in range(4):
            # local x1 radial (pile -> square), x2 counter-clockwise, x3 up: right-handed
            v = [C(p, m, 0), S(p, m, 0), S(p, m + 1, 0), C(p, m + 1, 0)]
            v += [c + n_layer for c in v]
            blocks.append((tuple(v), (pm.n_radial, q, pm.nz),
                           (pm.radial_grading, 1.0, pm.z_grading)))
            kinds.append(("ring", m))

    arcs = []
    if pm.shape == "circle":
        for k in range(2):
            for p, xc in enumerate(pm.xs_m):
                for m in range(4):
                    t = angles[m] + math.radians(45.0)
                    arcs.append((C(p, m, k), C(p, m + 1, k),
                                 (xc + R * math.cos(t), yc + R * math.sin(t), Z[k])))

    def face(b, key):
        return tuple(blocks[b][0][n] for n in _HEX_FACES[key])

    faces = {name: [] for name in PATCH_NAMES}
    for b, kind in enumerate(kinds):
        faces["bed"].append(face(b, "z0"))
        faces["top"].append(face(b, "z1"))
        if kind[0] == "ring":
            faces["pile"].append(face(b, "x0"))     # both piles of a tandem: one patch
            continue
        _, i, j = kind
        if i == 0:
            faces["inlet"].append(face(b, "x0"))
        if i == len(cols) - 1:
            faces["outlet"].append(face(b, "x1"))
        if j == 0:
            faces["sides"].append(face(b, "y0"))
        if j == 2:
            faces["sides"].append(face(b, "y1"))
    types = {"inlet": "patch", "outlet": "patch", "sides": pm.sides_type, "bed": "wall",
             "top": pm.top_type, "pile": "wall"}
    patches = [(name, types[name], faces[name]) for name in PATCH_NAMES]
    return {"vertices": verts, "blocks": blocks, "arcs": arcs, "patches": patches}


# ---- suggested meshes ----------------------------------------------------------------
ROULUND_D_M = 0.536
ROULUND_H_M = 0.54
ROULUND_V_M_S = 0.326

_LEVELS = {
    # each level refines the one before by about 4/3 in every direction
    #          n_perimeter n_radial nz n_up n_down n_side
    "xcoarse": (36, 12, 12, 10, 18, 9),
    "coarse":  (48, 16, 16, 14, 24, 12),     # the PileMesh defaults
    "medium":  (64, 21, 21, 19, 32, 16),
    "fine":    (84, 28, 28, 25, 43, 21),
}


def roulund_preset(level: str = "coarse") -> PileMesh:
    """Suggested meshes for the Roulund et al. (2005) rigid-bed flow (D = 0.536 m,
    h = 0.54 m, V = 0.326 m/s).

    ``xcoarse`` / ``coarse`` (the default, = the PileMesh defaults) / ``medium`` / ``fine``: a
    scaled-down channel, 12 D long x 8 D wide, pile axis 4 D from the inlet, about
    39k / 90k / 211k cells, each level 4/3 finer than the one before in every
    direction (a grid-convergence series).
    ``paper``: the full-size channel, 120 D x 80 D, pile axis 40 D from the inlet
    (our choice), 32 cells around the pile, about 853,000 cells (a size preset, not
    the paper's grid).

    All levels are meshes for wall functions: the bed's first cell centre sits at
    z+ = 32-55 for the undisturbed u* = 0.0132 m/s (scour.foam.inflow_profile), i.e.
    bed cells of 4.9-8.4 mm; the pile's first cell is 2.8-8.9 mm. For a wall-resolved
    (z+ ~ 1) mesh use grading_for_first_cell for z_grading / radial_grading (and
    expect checkMesh's aspect-ratio warning far from the pile on the paper domain).
    """
    D, H = ROULUND_D_M, ROULUND_H_M
    if level == "paper":
        return PileMesh(D_m=D, x_m=40 * D, L_m=120 * D, W_m=80 * D, H_m=H,
                        n_perimeter=32, n_radial=16, square_half_width_over_D=1.0,
                        radial_grading=16.0, nz=40, z_grading=5.6,
                        n_upstream=56, n_downstream=110, n_side=56)
    if level not in _LEVELS:
        raise PileMeshError(f"roulund_preset level = {level!r} is not allowed: must be one of "
                            f"{', '.join(map(repr, (*_LEVELS, 'paper')))}")
    npm, nr, nz, nu, nd, ns = _LEVELS[level]
    return PileMesh(D_m=D, x_m=4 * D, L_m=12 * D, W_m=8 * D, H_m=H, n_perimeter=npm,
                    n_radial=nr, nz=nz, n_upstream=nu, n_downstream=nd, n_side=ns)
