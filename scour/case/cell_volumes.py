# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The smallest cell a grain can sit in and the Gaussian kernel's volume there: shared by
the cell/grain stability guard and the lag stability's lone-grain fluid fraction."""
from __future__ import annotations

import math

from .pile_mesh import first_cell_heights


def smallest_cell_volume_m3(case) -> tuple:
    """(volume m^3, where) of the smallest cell grains can sit in."""
    pm = case.pile_mesh()
    if pm is None:
        dx = case.domain.cell_size_m
        return dx[0] * dx[1] * dx[2], "uniform box cell"
    h = first_cell_heights(pm)
    return (h["pile_min_m"] * h["pile_perimeter_m"] * h["bed_m"],
            "first ring cell at the pile, bed layer")


def kernel_volume_m3(case, cell_volume_m3: float) -> tuple:
    """(sigma m, (2 pi)^1.5 sigma^3 m^3) of the Gaussian kernel in a cell of this
    volume: the larger of the cell rule and the diameter rule."""
    c = case.coupling
    sigma = max(c.kernel_sigma_over_cell * cell_volume_m3 ** (1 / 3),
                c.kernel_sigma_over_diameter * case.grains.diameter_m)
    return sigma, (2 * math.pi) ** 1.5 * sigma ** 3
