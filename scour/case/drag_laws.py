# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The solver's drag laws in Python, for checks before launch (stdlib only).

Each law gives K in F = K (u_f - v_p) for one grain (N s/m), written exactly as in
foam_coupling/src/yadeCoupling/dragModels/*.C, so that a guard computed here
sees the coefficient the solver will use:

- Stokes:          K = 3 pi mu d
- SchillerNaumann: K = 3 pi mu d (1 + 0.15 Re^0.687), Re = |w| d / nu (Cd 0.44 above 1000)
- DiFelice:        K = Cd pi d^2/8 rho eps^2 |w| eps^-chi, Re = eps |w| d / nu,
                   Cd = (0.63 + 4.8/sqrt(Re))^2, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2)
- ErgunWenYu:      Ergun below eps 0.8, K = V_p [150 (1 - eps) mu/(eps d^2) + 1.75 rho |w|/d];
                   Wen-Yu above, K = K_SN(Re = eps |w| d/nu) eps^-1.65 (/eps below Re 1000)

d in m, slip |w| in m/s, nu in m^2/s, rho (fluid) in kg/m^3, eps the fluid fraction.
"""
from __future__ import annotations

import math

LAWS = ("Stokes", "SchillerNaumann", "DiFelice", "ErgunWenYu")


def _schiller_naumann_K(d, slip, nu, rho, Re):
    if Re <= 1000:
        return 3 * math.pi * rho * nu * d * (1 + 0.15 * Re ** 0.687)
    return 0.44 * math.pi * d * d * rho * slip / 8


def coefficient_N_s_m(law: str, d: float, slip: float, eps: float, nu: float,
                      rho: float) -> float:
    """K of one grain (N s/m) for the named law."""
    slip = abs(slip)
    if law == "Stokes":
        return 3 * math.pi * rho * nu * d
    if law == "SchillerNaumann":
        return _schiller_naumann_K(d, slip, nu, rho, slip * d / nu)
    if law == "DiFelice":
        Re = max(eps * slip * d / nu, 1e-30)
        chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(Re)) ** 2)
        cd_w = 0.3969 * slip + 6.048 * math.sqrt(slip * nu / (eps * d)) + 23.04 * nu / (eps * d)
        return math.pi * d * d / 8 * rho * eps * eps * cd_w * eps ** (-chi)
    if law == "ErgunWenYu":
        if eps < 0.8:
            Vp = math.pi * d ** 3 / 6
            return Vp * (150 * (1 - eps) * rho * nu / (eps * d * d) + 1.75 * rho * slip / d)
        Re = eps * slip * d / nu
        return _schiller_naumann_K(d, slip, nu, rho, Re) * eps ** -1.65 * (1 / eps if Re <= 1000 else 1)
    raise ValueError(f"unknown drag law {law!r}; valid: {', '.join(LAWS)}")


def force_N(law, d, slip, eps, nu, rho) -> float:
    """Drag force magnitude K |w| (N)."""
    return coefficient_N_s_m(law, d, slip, eps, nu, rho) * abs(slip)


def stiffness_N_s_m(law, d, slip, eps, nu, rho) -> float:
    """dF/d|w| at the given slip (N s/m): the rate at which the drag answers a change
    of slip, which is what an explicit update must resolve (>= K for these laws)."""
    h = max(1e-6 * abs(slip), 1e-12)
    lo = max(abs(slip) - h, 0.0)
    return (force_N(law, d, abs(slip) + h, eps, nu, rho) - force_N(law, d, lo, eps, nu, rho)) / (abs(slip) + h - lo)


def balancing_slip_m_s(law, d, eps, nu, rho, weight_N) -> float:
    """The slip at which the drag carries the grain's submerged weight (N): the lone
    terminal velocity at eps = 1, the hindered-settling / fluidisation slip below."""
    lo, hi = 0.0, 1.0
    while force_N(law, d, hi, eps, nu, rho) < weight_N and hi < 1e6:
        hi *= 2.0
    for _ in range(100):          # bisection: the drag grows monotonically with slip
        mid = 0.5 * (lo + hi)
        if force_N(law, d, mid, eps, nu, rho) < weight_N:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
