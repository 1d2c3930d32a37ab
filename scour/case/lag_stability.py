# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Stability of the lagged drag exchange, with the scene's fluid fraction (stdlib only).

The fluid and the grains swap drag once per CFD step dt. Linearised about the
slip w that carries the grains' submerged weight, a grain of effective mass m_p
(added mass included) and its share of fluid m_f = rho_f V_p eps/(1 - eps) relax
towards each other with the drag stiffness k = dF/dw. Per exchange the slip is
multiplied by

- explicit drag in the fluid:           G = 1 - a - b
- semi-implicit (fluid side implicit):  G = 1/(1 + a) - b

with a = k dt / m_f and b = k dt / m_p (YADE holds the force for the whole
interval, so its side is always explicit). |G| >= 1 grows without bound; G < 0
overshoots and rings each exchange. The lone-grain tau_p = m_p/(3 pi mu d) misses
both things that make a dense scene stiffer: the crowding factor of the drag law
(Di Felice's eps^-chi: 11x at eps = 0.4) and the mass loading m_p/m_f.

The fluid fraction of a scene (scene_fluid_fraction): the lattice of a floor
layer, the deposited packing of a sand bed (BED_EPS), and for a lone grain the
kernel's (or cell's) volume it shares; never below coupling.eps_min, the solver's
floor. The smallest grain is used: it has the shortest times.

Check against the stability map (docs/performance.md): the dense viscous cloud
(explicit, Di Felice, eps 0.70) stayed bounded at dt = 0.25 tau_p (G = -0.30 here)
and blew up at 0.5 tau_p (G = -1.6).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .cell_volumes import kernel_volume_m3, smallest_cell_volume_m3
from .drag_laws import balancing_slip_m_s, stiffness_N_s_m

BED_EPS = 0.40   # random packing of a deposited sand bed (solid fraction about 0.6)


def scene_fluid_fraction(case) -> tuple:
    """(eps, what it is) of the densest state the scene starts in."""
    s, g, c = case.scene, case.grains, case.coupling
    d = g.diameter_m
    Vp = math.pi / 6 * d ** 3
    if s.kind == "floor_layer":
        pitch = d * (1.0 + s.layer_gap_over_d)
        eps, what = 1.0 - Vp / pitch ** 3, f"floor_layer lattice, pitch {pitch:.3g} m"
    elif s.kind in ("sand_bed", "periodic_bed"):
        eps, what = BED_EPS, "deposited sand bed"
    else:
        Vc, _ = smallest_cell_volume_m3(case)
        if c.void_fraction == "kernel":
            V, what = kernel_volume_m3(case, Vc)[1], "lone grain in its kernel"
        else:
            V, what = Vc, "lone grain in its cell"
        eps = 1.0 - Vp / V
    if eps < c.eps_min:
        return c.eps_min, what + f", floored at coupling.eps_min = {c.eps_min:g}"
    return eps, what


@dataclass(frozen=True)
class LagStability:
    eps: float              # fluid fraction used
    where: str              # what that eps is
    slip_m_s: float         # slip carrying the submerged weight
    stiffness_N_s_m: float  # dF/dw there
    tau_grain_s: float      # m_p / k
    tau_fluid_s: float      # m_f / k
    factor: float           # G, the slip's gain per exchange at the case's dt
    dt_limit_s: float       # the dt at which G = -1

    @property
    def growing(self) -> bool:
        return self.factor <= -1.0

    @property
    def ringing(self) -> bool:
        return self.factor < 0.0


def _gain(dt, tau_p, tau_f, semi_implicit):
    a, b = dt / tau_f, dt / tau_p
    return 1.0 / (1.0 + a) - b if semi_implicit else 1.0 - a - b


def analyse(case) -> LagStability:
    g, f, c = case.grains, case.fluid, case.coupling
    d = g.smallest_diameter_m
    Vp = math.pi / 6 * d ** 3
    nu = f.mu_Pa_s / f.rho_kg_m3
    grav = math.sqrt(sum(x * x for x in case.run.gravity_m_s2))
    eps, where = scene_fluid_fraction(case)
    weight = abs(g.rho_kg_m3 - f.rho_kg_m3) * Vp * grav
    w = balancing_slip_m_s(c.drag, d, eps, nu, f.rho_kg_m3, weight)
    k = stiffness_N_s_m(c.drag, d, w, eps, nu, f.rho_kg_m3)
    m_p = (g.rho_kg_m3 + c.added_mass_coefficient * f.rho_kg_m3) * Vp
    m_f = f.rho_kg_m3 * Vp * eps / (1.0 - eps)
    tau_p, tau_f = m_p / k, m_f / k
    semi = c.drag_treatment == "semiImplicit"
    if semi:
        # G(dt) falls monotonically from 1: bisect for G = -1 (between 1 and 2 tau_p)
        lo, hi = tau_p, 2.0 * tau_p
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if _gain(mid, tau_p, tau_f, True) > -1.0 else (lo, mid)
        limit = 0.5 * (lo + hi)
    else:
        limit = 2.0 / (1.0 / tau_p + 1.0 / tau_f)
    return LagStability(eps, where, w, k, tau_p, tau_f,
                        _gain(c.dt_fluid_s, tau_p, tau_f, semi), limit)
