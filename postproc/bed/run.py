# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A run's bed, read from its outputs: the grain snapshots, the surface of each
(:class:`BedRun`, cached), the scour history and the bed metrics (:func:`metrics_bed`).

Input: the grain snapshots the coupled run writes, ``RUN/yade/grains/<t>.csv`` with
header ``id,x_m,y_m,z_m,r_m`` (t = simulated time; ``0.csv`` is the initial bed), and
the run's ``case.json`` (a ``domain.kind = 'pile_channel'`` case: inlet x = 0, floor
z = 0, side walls y = 0 and y = W, pile axis at (pile.x_m, W/2); scene.bed_x_range_m,
scene.bed_thickness_m, grains.diameter_m = d50). numpy only.
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from .geometry import CELL_OVER_D50, Grid, Pile, load_case, open_fraction, require_channel
from .measures import (NEAR_PILE_OVER_D, bed_level, far_field_stats, max_scour,
                       near_pile_mask, sample_points, scour_at_samples)
from .surface import PHI_THRESHOLD, bed_surface

#: The columns of a scour_history row (and of scour_history.csv).
HISTORY_COLUMNS = ("t_s", "front_m", "side_left_m", "side_right_m", "back_m", "max_m")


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


def _bed_thickness(c: dict):
    t = float(c.get("scene", {}).get("bed_thickness_m", 0.0) or 0.0)
    return t if t > 0 else None


class BedRun:
    """A run's bed: grid, pile, initial surface and level, surfaces by snapshot."""

    def __init__(self, run_dir, *, phi_threshold: float = PHI_THRESHOLD,
                 cell_over_d50: float = CELL_OVER_D50,
                 radius_over_D: float = NEAR_PILE_OVER_D):
        self.run_dir = Path(run_dir)
        self.case = load_case(self.run_dir)
        require_channel(self.case)
        self.grid = Grid.from_case(self.case, cell_over_d50)
        self.pile = Pile.from_case(self.case)
        self.d50 = float(self.case["grains"]["diameter_m"])
        self.z_floor = float(self.case["domain"]["min_m"][2])
        self.phi_threshold = phi_threshold
        self.radius_over_D = radius_over_D
        self.bed_thickness = _bed_thickness(self.case)
        self.snaps = snapshots(self.run_dir)
        if not self.snaps:
            from scour.core.errors import CaseError
            raise CaseError(f"{self.run_dir / 'yade' / 'grains'}: no grain snapshots "
                            f"(<t>.csv): not a sand-bed run, or it has not written one yet")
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
    docstrings of postproc/bed/surface.py and measures.py."""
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
        # names the module before it became a package (now postproc/bed/surface.py):
        # left as written, this string is output and the split changes no output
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
