# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Bed profiles of a scour run (issue 5): grains -> bed surface, profiles, scour depth,
and the files engineers use.

    geometry.py   the case as a dict, the pile, the grid of bed columns, open fraction
    surface.py    the bed surface z_bed from the grains (solid-fraction threshold)
    measures.py   regions, bed level, max scour, sample depths, profiles (definitions)
    run.py        a run's outputs: grain snapshots, BedRun, scour history, metrics_bed
    export.py     export_bed: the CSV, VTK and PNG files under RUN/bed/

Each module imports only from those above it in this list (geometry <- surface <-
measures <- run <- export). Importing the package needs the stdlib and numpy only, so
YADE's Python imports it for its progress line (scour_depth_now) and a CSV export;
pyvista and matplotlib (postproc/plots.py) are imported inside the writers.

The names below are the package's interface: ``from postproc import bed`` then
``bed.metrics_bed(run_dir)``, ``bed.BedRun(run_dir)``, ``bed.export_bed(run_dir)``.
"""
from .geometry import (AREA_SUBSAMPLES, CELL_OVER_D50, Grid, Pile, case_dict, load_case,
                       open_fraction)
from .surface import (BINS_PER_D50, EMPTY_EDGES, GAP_BINS, PHI_EMPTY, PHI_THRESHOLD,
                      WINDOW_D50, bed_surface)
from .measures import (NEAR_PILE_OVER_D, bed_level, far_field_change, far_field_mask,
                       far_field_stats, line_profile, max_scour, near_pile_mask,
                       point_values, profiles, sample_points, scour_at_samples,
                       scour_depth_now)
from .run import HISTORY_COLUMNS, BedRun, metrics_bed, read_grains, scour_history, snapshots
from .export import (FORMATS, PROFILE_COLUMNS, export_bed, figure_bed_change,
                     figure_history, figure_profiles, grains_vtk, surface_vtk,
                     write_history_csv, write_profiles_csv, write_surface_csv)

__all__ = [
    "AREA_SUBSAMPLES", "CELL_OVER_D50", "Grid", "Pile", "case_dict", "load_case",
    "open_fraction",
    "BINS_PER_D50", "EMPTY_EDGES", "GAP_BINS", "PHI_EMPTY", "PHI_THRESHOLD", "WINDOW_D50",
    "bed_surface",
    "NEAR_PILE_OVER_D", "bed_level", "far_field_change", "far_field_mask", "far_field_stats",
    "line_profile", "max_scour", "near_pile_mask", "point_values", "profiles",
    "sample_points", "scour_at_samples", "scour_depth_now",
    "HISTORY_COLUMNS", "BedRun", "metrics_bed", "read_grains", "scour_history", "snapshots",
    "FORMATS", "PROFILE_COLUMNS", "export_bed", "figure_bed_change", "figure_history",
    "figure_profiles", "grains_vtk", "surface_vtk", "write_history_csv",
    "write_profiles_csv", "write_surface_csv",
]
