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

A periodic bed (scene.kind periodic_bed) has no inflow: the body force g_b along x
drives it, and the fluid column above the bed top T carries it to the bed, so the
bed shear stress is exact from the momentum balance, whatever the turbulence:
    tau_b = rho_f g_b (H - T),  u* = sqrt(g_b (H - T))
(H the box top, a slip lid). The inverse, the body force of a Shields number, is
``body_force_for_shields``.
"""
from __future__ import annotations

import math

from scour.core.errors import CaseError

KAPPA = 0.41


def roughness_length_m(d50_m: float) -> float:
    """z0 = k_s / 30 with Nikuradse's k_s = 2.5 d50: the flat sand bed's roughness."""
    return 2.5 * d50_m / 30.0


def _gravity(case) -> float:
    return math.sqrt(sum(c * c for c in case.run.gravity_m_s2))


def d_star(case) -> float:
    """Dimensionless grain size D* = d50 ((s - 1) g / nu^2)^(1/3)."""
    s = case.grains.rho_kg_m3 / case.fluid.rho_kg_m3
    return case.grains.diameter_m * ((s - 1) * _gravity(case) / case.fluid.nu_m2_s ** 2) ** (1 / 3)


def critical_shields_soulsby_whitehouse(d_star_: float) -> float:
    """Soulsby & Whitehouse (1997) threshold of motion on a flat bed."""
    return 0.30 / (1 + 1.2 * d_star_) + 0.055 * (1 - math.exp(-0.020 * d_star_))


def _shields(case, u_star: float) -> float:
    s = case.grains.rho_kg_m3 / case.fluid.rho_kg_m3
    return u_star ** 2 / ((s - 1) * _gravity(case) * case.grains.diameter_m)


def body_force_for_shields(case, theta: float) -> float:
    """The body force g_b (m/s2) that puts a periodic bed at Shields number theta."""
    s = case.grains.rho_kg_m3 / case.fluid.rho_kg_m3
    h = case.domain.max_m[2] - case.scene.bed_thickness_m
    return theta * (s - 1) * _gravity(case) * case.grains.diameter_m / h


def numbers(case) -> dict:
    if case.scene.kind == "periodic_bed":
        return _periodic_bed_numbers(case)
    d = case.grains.diameter_m
    nu, V, D = case.fluid.nu_m2_s, case.flow.mean_velocity_m_s, case.pile.diameter_m
    h = case.domain.max_m[2] - case.scene.bed_thickness_m
    z0 = roughness_length_m(d)
    u_star = KAPPA * V / (math.log(h / z0) - 1.0)
    theta = _shields(case, u_star)
    ds = d_star(case)
    theta_cr = critical_shields_soulsby_whitehouse(ds)
    return {"u_star_m_s": u_star, "shields": theta, "shields_critical": theta_cr,
            "shields_ratio": theta / theta_cr, "d_star": ds, "Re_D": V * D / nu,
            "D_over_d50": D / d, "h_over_D": h / D, "water_depth_m": h,
            "froude": V / math.sqrt(_gravity(case) * h), "clear_water": theta < theta_cr}


def _periodic_bed_numbers(case) -> dict:
    g_b = math.sqrt(sum(c * c for c in case.flow.body_force_m_s2))
    h = case.domain.max_m[2] - case.scene.bed_thickness_m
    u_star = math.sqrt(g_b * h)
    theta = _shields(case, u_star)
    ds = d_star(case)
    theta_cr = critical_shields_soulsby_whitehouse(ds)
    return {"u_star_m_s": u_star, "shields": theta, "shields_critical": theta_cr,
            "shields_ratio": theta / theta_cr, "d_star": ds, "water_depth_m": h,
            "h_over_d50": h / case.grains.diameter_m, "body_force_m_s2": g_b,
            "grain_Re": u_star * case.grains.diameter_m / case.fluid.nu_m2_s,
            "clear_water": theta < theta_cr}


def describe(case) -> str:
    n = numbers(case)
    where = "body-force" if case.scene.kind == "periodic_bed" else "far-field"
    text = (f"{where} Shields {n['shields']:.4f} vs critical {n['shields_critical']:.4f} "
            f"({n['shields_ratio']:.2f}, {'clear water' if n['clear_water'] else 'LIVE BED'}), "
            f"u* {n['u_star_m_s']:.4f} m/s, D* {n['d_star']:.3g}")
    if case.scene.kind == "periodic_bed":
        return text + f", h/d50 {n['h_over_d50']:.3g}, u* d50/nu {n['grain_Re']:.3g}"
    return text + (f", Re_D {n['Re_D']:.3g}, D/d50 {n['D_over_d50']:.3g}, "
                   f"h/D {n['h_over_D']:.3g}")


def check_regime(case) -> None:
    """flow.regime, when stated, must be what the Shields number says: a bed that is
    already moving at the start is not clear-water scour, and the other way round."""
    want = case.flow.regime
    if not want or case.scene.kind not in ("sand_bed", "periodic_bed"):
        return
    n = numbers(case)
    where = "body-force" if case.scene.kind == "periodic_bed" else "far-field"
    if want == "clear_water" and not n["clear_water"]:
        raise CaseError(f"flow.regime = 'clear_water', but the {where} Shields number "
                        f"{n['shields']:.4g} is {n['shields_ratio']:.2f} times the critical "
                        f"{n['shields_critical']:.4g} (Soulsby & Whitehouse, D* "
                        f"{n['d_star']:.3g}): the bed moves from the start; allowed below "
                        f"{n['shields_critical']:.4g} (lower the flow or coarsen the grains), "
                        f"or flow.regime = 'live_bed'")
    if want == "live_bed" and n["clear_water"]:
        raise CaseError(f"flow.regime = 'live_bed', but the {where} Shields number "
                        f"{n['shields']:.4g} is only {n['shields_ratio']:.2f} times the critical "
                        f"{n['shields_critical']:.4g} (D* {n['d_star']:.3g}): the far bed "
                        f"stays at rest; allowed above {n['shields_critical']:.4g}, or "
                        f"flow.regime = 'clear_water'")
