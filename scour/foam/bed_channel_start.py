# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The initial flow of a periodic bed (scene.kind periodic_bed): the rough-bed log law
of its body force, so the spin-up starts near the steady channel instead of from rest.

From rest, the body force accelerates the whole column and the bed's friction has to
reach the surface by turbulent diffusion: h^2 / nu_t, about 15 s for the coarse grains
at threshold. Started from the equilibrium it only adjusts. Above the bed top T
(s = z - T, h = H - T, u* = sqrt(g_b h), z0 = k_s / 30, k_s = 2.5 d50):
    u = (u*/kappa) ln(1 + s / z0),  nu_t = kappa u* (s + z0) (1 - s/h),
    k = u*^2 / sqrt(C_mu) (1 - s/h) (floored at 10 %),  omega = k / nu_t;
in the bed the fluid is at rest, with the bed top's k and omega.
"""
from __future__ import annotations

import math

import numpy as np

from scour.case.sediment import KAPPA, roughness_length_m

CMU = 0.09
K_FLOOR = 0.1


def cell_heights(case) -> np.ndarray:
    """z of every cell centre of the box, in blockMesh's order (x fastest, z slowest)."""
    nx, ny, nz = case.domain.cells
    z0, z1 = case.domain.min_m[2], case.domain.max_m[2]
    zc = z0 + (np.arange(nz) + 0.5) * (z1 - z0) / nz
    return np.repeat(zc, nx * ny)


def fields(case) -> dict:
    """{U: (N, 3), k, omega, nut: (N,)} at the cell centres."""
    T, H = case.scene.bed_thickness_m, case.domain.max_m[2]
    h = H - T
    u_star = math.sqrt(case.flow.body_force_m_s2[0] * h)
    z0 = roughness_length_m(case.grains.diameter_m)
    s = np.clip(cell_heights(case) - T, 0.0, h)
    u = np.where(s > 0, u_star / KAPPA * np.log1p(s / z0), 0.0)
    taper = np.maximum(1.0 - s / h, K_FLOOR)
    nut = KAPPA * u_star * (s + z0) * taper
    k = u_star ** 2 / math.sqrt(CMU) * taper
    omega = k / np.maximum(nut, 1e-300)
    U = np.zeros((len(u), 3))
    U[:, 0] = u
    return {"U": U, "k": k, "omega": omega, "nut": nut}
