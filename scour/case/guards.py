# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Stability guards before launch: each one names the parameter, its value and the limit.

Five checks keep a case inside the region where the explicit, lagged DEM-CFD scheme
is stable (Case.check() calls enforce(); `scour check` / `scour run` print warnings()):

- ``dem_step``: the DEM step against the contact's critical step (Case.dem_critical_step_s);
- ``relaxation_time``: the exchange interval (CFD step) against the relaxation time of the
  grains and their share of fluid in the scene's densest state (lag_stability.py);
- ``rotational_drag``: the exchange interval against the spin's relaxation time
  rho_p d^2 / (60 mu), the fluid's torque being held for the interval;
- ``cfl``: the CFD step against the Courant limit run.cfl_max (Case.courant());
- ``cell_grain``: the cell/grain volume ratio against the fluid-fraction method: with
  ``centroid`` a lone grain must not push its cell's eps to the floor, and with
  ``kernel`` the same for the Gaussian's volume (2 pi)^1.5 sigma^3.

A refusal raises CaseError unless ``run.allow_unstable = true`` (an expert flag, for
tests that provoke a blow-up on purpose), which turns it into a warning. The same
module gives the velocity bound of the run-time blow-up checks (velocity_limit_m_s).
Stdlib only: YADE's interpreter imports it too.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from scour.core.errors import CaseError

from .cell_volumes import kernel_volume_m3, smallest_cell_volume_m3
from .lag_stability import analyse as analyse_lag
from .params import allowed_range


@dataclass(frozen=True)
class Finding:
    check: str        # dem_step, relaxation_time, cfl, cell_grain
    level: str        # "refuse" or "warn"
    message: str      # parameter, value and limit, in words


def _dem_step(case) -> list:
    c, g = case.coupling, case.grains
    crit = case.dem_critical_step_s
    if c.dt_dem_s <= crit:
        return []
    return [Finding("dem_step", "refuse",
                    f"coupling.dt_fluid_s / coupling.dem_steps_per_exchange = {c.dt_dem_s:.4g} s "
                    f"(the DEM step) is above the DEM critical step {crit:.4g} s "
                    f"(0.3 * 2/omega_n for grains.contact_time_s = {g.contact_time_s:g} s): "
                    f"{allowed_range(0.0, crit, 's', lo_open=True)}; raise "
                    f"coupling.dem_steps_per_exchange or grains.contact_time_s")]


# The slip's gain per exchange G (scour/case/lag_stability.py) below this rings for
# more than a few exchanges: a warning, not a refusal (the stability map's dense
# cloud stayed bounded at G = -0.42 and blew up at G = -1.85).
RINGING_WARN = -0.5


def _relaxation_time(case) -> list:
    c = case.coupling
    r = analyse_lag(case)
    basis = (f"for this scene (fluid fraction {r.eps:.3g}: {r.where}; coupling.drag = "
             f"'{c.drag}', coupling.drag_treatment = '{c.drag_treatment}'; relaxation time of "
             f"the smallest grain tau_p = {r.tau_grain_s:.4g} s, of its fluid share "
             f"{r.tau_fluid_s:.4g} s, at the slip {r.slip_m_s:.3g} m/s that carries its weight)")
    if r.growing:
        return [Finding("relaxation_time", "refuse",
                        f"coupling.dt_fluid_s = {c.dt_fluid_s:g} s is too large for the lagged "
                        f"drag exchange {basis}: the slip grows by {-r.factor:.3g}x and flips sign "
                        f"every exchange; "
                        f"{allowed_range(0.0, r.dt_limit_s, 's', lo_open=True, hi_open=True)}")]
    if r.factor < RINGING_WARN:
        return [Finding("relaxation_time", "warn",
                        f"coupling.dt_fluid_s = {c.dt_fluid_s:g} s is {c.dt_fluid_s / r.dt_limit_s:.2f} "
                        f"of the lagged drag exchange's stability limit {r.dt_limit_s:.4g} s "
                        f"{basis}: the slip overshoots and rings (gain {r.factor:.2f} per "
                        f"exchange); below {RINGING_WARN} the stability map's dense cloud came "
                        f"close to blowing up (docs/performance.md)")]
    return []


def _rotational_lag(case) -> list:
    """The fluid's torque is held for the whole exchange, as the drag is on YADE's
    side, with no implicit option: the spin relaxes in Case.spin_relaxation_time_s,
    0.3 of the Stokes tau_p, and changes by G = 1 - dt / tau_rot per exchange.
    Found by a neutral 0.5 mm sphere in a 0.1 Pa s fluid (dt 1e-4 s, tau_rot
    4.2e-5 s): its spin grew 1.4x per exchange until the force overflowed, 0.11 s
    in (docs/coupled-solver.md)."""
    c = case.coupling
    if not c.rotational_drag:
        return []
    tau = case.spin_relaxation_time_s
    gain = 1.0 - c.dt_fluid_s / tau
    basis = (f"the smallest grain's spin relaxes in tau_rot = rho_p d^2 / (60 mu) = "
             f"{tau:.4g} s, and the fluid's torque on it is held for the exchange")
    if gain <= -1.0:
        return [Finding("rotational_drag", "refuse",
                        f"coupling.dt_fluid_s = {c.dt_fluid_s:g} s is too large for the lagged "
                        f"torque with coupling.rotational_drag = true: {basis}, so the spin "
                        f"grows by {-gain:.3g}x and flips sign every exchange; "
                        f"{allowed_range(0.0, 2.0 * tau, 's', lo_open=True, hi_open=True)}, "
                        f"or coupling.rotational_drag = false")]
    if gain < RINGING_WARN:
        return [Finding("rotational_drag", "warn",
                        f"coupling.dt_fluid_s = {c.dt_fluid_s:g} s is {c.dt_fluid_s / tau:.2f} "
                        f"tau_rot: {basis}; the spin overshoots and rings (gain {gain:.2f} per "
                        f"exchange)")]
    return []


def _cfl(case) -> list:
    c = case.coupling
    co, u, dx = case.courant()
    if co <= case.run.cfl_max:
        return []
    return [Finding("cfl", "refuse",
                    f"coupling.dt_fluid_s = {c.dt_fluid_s:g} s gives a Courant number "
                    f"{co:.3g} (velocity scale {u:.3g} m/s, cell {dx:.3g} m), "
                    f"above run.cfl_max = {case.run.cfl_max} (PISO); "
                    f"{allowed_range(0.0, case.run.cfl_max * dx / u, 's', lo_open=True)}")]


def _cell_grain(case) -> list:
    c, g = case.coupling, case.grains
    d_max = g.diameter_m * (1 + g.diameter_spread)
    Vp = math.pi / 6 * d_max ** 3
    Vc, where = smallest_cell_volume_m3(case)
    floor_ratio = 1.0 / (1.0 - c.eps_min)   # one grain alone reaches eps_min
    if c.void_fraction == "centroid":
        r = Vc / Vp
        if r < floor_ratio:
            return [Finding("cell_grain", "refuse",
                            f"cell/grain volume {r:.3g} ({where} {Vc:.3g} m^3, largest grain "
                            f"{Vp:.3g} m^3) with coupling.void_fraction = 'centroid': one grain "
                            f"fills its cell below coupling.eps_min = {c.eps_min:g}; allowed "
                            f">= {floor_ratio:.3g}; use coupling.void_fraction = 'kernel' or "
                            f"coarser cells")]
        if r < 10.0:
            return [Finding("cell_grain", "warn",
                            f"cell/grain volume {r:.3g} ({where}) with coupling.void_fraction = "
                            f"'centroid' is below 10 (cells under ~1.7 d): eps jumps by "
                            f"{1 / r:.2g} as one grain crosses a face; 'kernel' is smoother")]
        return []
    sigma, Vk = kernel_volume_m3(case, Vc)      # the Gaussian's peak is 1/Vk
    r = Vk / Vp
    if r < 1.0:
        return [Finding("cell_grain", "refuse",
                        f"kernel/grain volume {r:.3g} (sigma {sigma:.3g} m in the {where}): a "
                        f"lone grain's solid fraction at the kernel centre exceeds 1; allowed "
                        f">= 1; raise coupling.kernel_sigma_over_cell = "
                        f"{c.kernel_sigma_over_cell:g} or coupling.kernel_sigma_over_diameter = "
                        f"{c.kernel_sigma_over_diameter:g}")]
    if r < floor_ratio:
        return [Finding("cell_grain", "warn",
                        f"kernel/grain volume {r:.3g} (sigma {sigma:.3g} m in the {where}) is "
                        f"below {floor_ratio:.3g}: a lone grain there takes eps to "
                        f"coupling.eps_min = {c.eps_min:g}")]
    return []


CHECKS = {"dem_step": _dem_step, "relaxation_time": _relaxation_time,
          "rotational_drag": _rotational_lag, "cfl": _cfl, "cell_grain": _cell_grain}


def findings(case, names=tuple(CHECKS)) -> list:
    out = []
    for n in names:
        out += CHECKS[n](case)
    return out


def enforce(case, names) -> None:
    """Raise the first refusal among the named checks (unless run.allow_unstable)."""
    if case.run.allow_unstable:
        return
    for f in findings(case, names):
        if f.level == "refuse":
            raise CaseError(f.message)


def applicable(case) -> tuple:
    if case.fluid_only:
        return ("cfl",)
    return tuple(CHECKS)


def warnings(case) -> list:
    """Lines to print before launch: the warnings, and the refusals that
    run.allow_unstable let through."""
    out = []
    for f in findings(case, applicable(case)):
        if f.level == "warn":
            out.append(f"WARNING stability ({f.check}): {f.message}")
        else:
            out.append(f"WARNING stability ({f.check}) would refuse, run.allow_unstable = true "
                       f"lets it run: {f.message}")
    return out


def velocity_limit_m_s(case) -> float:
    """Speed no grain or fluid cell should reach: run.blowup_velocity_factor times the
    case's physical scale (twice the current, for the pile's side flow; the fastest
    moving wall; the grains' terminal velocity; the initial grain velocity; free fall
    over the domain height)."""
    dom = case.domain
    H = dom.max_m[2] - dom.min_m[2]
    g = math.sqrt(sum(x * x for x in case.run.gravity_m_s2))
    scale = max(2 * case.flow.mean_velocity_m_s, dom.wall_speed_m_s,
                abs(case.terminal_velocity_m_s) if not case.fluid_only else 0.0,
                math.sqrt(sum(v * v for v in case.scene.velocity_m_s)),
                math.sqrt(2 * g * H), 1e-3)
    return case.run.blowup_velocity_factor * scale
