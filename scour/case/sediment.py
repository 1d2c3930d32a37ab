# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Sediment numbers of a scour case: Shields number, its critical value, Re_D, D/d50.

Far-field bed shear: the rough-bed log law over the water depth h above the bed,
    V = (u*/kappa) (ln(h/z0) - 1),  z0 = k_s/30,  k_s = 2.5 d50
(depth average of u = (u*/kappa) ln(z/z0); Nikuradse roughness of a flat sand bed).
Critical Shields number: Soulsby & Whitehouse (1997),
    theta_cr = 0.30/(1 + 1.2 D*) + 0.055 (1 - exp(-0.020 D*)),
    D* = d50 ((s - 1) g / nu^2)^(1/3).
Clear water means theta < theta_cr far from the pile.
"""
from __future__ import annotations

import math

KAPPA = 0.41


def numbers(case) -> dict:
    g = math.sqrt(sum(c * c for c in case.run.gravity_m_s2))
    d, s = case.grains.diameter_m, case.grains.rho_kg_m3 / case.fluid.rho_kg_m3
    nu, V, D = case.fluid.nu_m2_s, case.flow.mean_velocity_m_s, case.pile.diameter_m
    h = case.domain.max_m[2] - case.scene.bed_thickness_m
    z0 = 2.5 * d / 30.0
    u_star = KAPPA * V / (math.log(h / z0) - 1.0)
    theta = u_star ** 2 / ((s - 1) * g * d)
    d_star = d * ((s - 1) * g / nu ** 2) ** (1.0 / 3.0)
    theta_cr = 0.30 / (1 + 1.2 * d_star) + 0.055 * (1 - math.exp(-0.020 * d_star))
    return {"u_star_m_s": u_star, "shields": theta, "shields_critical": theta_cr,
            "shields_ratio": theta / theta_cr, "d_star": d_star, "Re_D": V * D / nu,
            "D_over_d50": D / d, "h_over_D": h / D, "water_depth_m": h,
            "froude": V / math.sqrt(g * h), "clear_water": theta < theta_cr}


def describe(case) -> str:
    n = numbers(case)
    text = (f"far-field Shields {n['shields']:.4f} vs critical {n['shields_critical']:.4f} "
            f"({n['shields_ratio']:.2f}, {'clear water' if n['clear_water'] else 'LIVE BED'}), "
            f"u* {n['u_star_m_s']:.4f} m/s, Re_D {n['Re_D']:.3g}, D/d50 {n['D_over_d50']:.3g}, "
            f"h/D {n['h_over_D']:.3g}")
    return text
