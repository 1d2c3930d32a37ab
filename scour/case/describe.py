# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""What `scour check` and `scour run` say about a case before anything runs: its
stability warnings, the grain and fluid numbers, the sediment regime, the drag
exchange's gain. Lines of text, printed by the CLI."""
from __future__ import annotations

from .guards import warnings as stability_findings
from .lag_stability import analyse as analyse_lag
from .sediment import describe as describe_sediment, numbers as sediment_numbers


SHEET_FLOW_SHIELDS = 1.0


def sheet_flow_warnings(c) -> list:
    """A Shields number beyond the bedload regime: the bed is carried as a sheet down
    to its fixed base, outside every bedload law (fitted to about 0.2-0.3) and every
    scour reference."""
    n = sediment_numbers(c)
    if n["shields"] <= SHEET_FLOW_SHIELDS:
        return []
    return [f"Shields number {n['shields']:.3g} > {SHEET_FLOW_SHIELDS:g}: sheet flow, the "
            f"mobile bed is carried down to its fixed base; the bedload laws (Wong & Parker, "
            f"MPM) hold to about 0.3 (lower the flow or the body force, or coarsen the grains)"]


def stability_warnings(c, prefix: str) -> list:
    return [f"{prefix}{w}" for w in stability_findings(c)]


def check_lines(c) -> list:
    """The report of `scour check`: stability warnings first, then the numbers."""
    out = stability_warnings(c, f"case {c.name}: ")
    if c.fluid_only:
        co, u, dx = c.courant()
        extra = (f", pile Re_D {c.pile_Re:.3g}" if c.domain.kind == "pile_channel" else "")
        out.append(f"case {c.name}: ok (fluid only, {c.n_cells} cells, turbulence "
                   f"{c.fluid.turbulence}, dt {c.coupling.dt_fluid_s:g} s, Courant {co:.2g} "
                   f"(u {u:.3g} m/s, cell {dx:.3g} m){extra})")
        return out
    if c.scene.kind in ("sand_bed", "periodic_bed"):
        out.append(f"case {c.name}: sediment: {describe_sediment(c)}")
        out += [f"case {c.name}: WARNING {w}" for w in sheet_flow_warnings(c)]
    out.append(f"case {c.name}: ok ({c.n_grains} grains, {c.n_cells} cells, "
               f"dt_fluid {c.coupling.dt_fluid_s:g} s, dt_dem {c.coupling.dt_dem_s:.4g} s, "
               f"DEM critical {c.dem_critical_step_s:.4g} s, tau_p "
               f"{c.particle_relaxation_time_s:.4g} s; "
               f"grain settling u_T {c.terminal_velocity_m_s:.4g} m/s, Re {c.settling_Re:.4g}, "
               f"St {c.stokes_number:.3g})")
    r = analyse_lag(c)
    out.append(f"case {c.name}: drag exchange: fluid fraction {r.eps:.3g} ({r.where}), slip "
               f"gain {r.factor:.3g} per exchange, dt_fluid limit {r.dt_limit_s:.4g} s")
    return out


def launch_lines(c, out_dir) -> list:
    """What `scour run` says before it launches: warnings, the regime, the sizes."""
    out = stability_warnings(c, "[scour] ")
    if c.fluid_only:
        out.append(f"[scour] {c.name}: fluid only (no YADE), {c.n_cells} cells, "
                   f"{c.run.fluid_ranks} rank(s), turbulence {c.fluid.turbulence} -> {out_dir}")
        return out
    if c.scene.kind in ("sand_bed", "periodic_bed"):
        n = sediment_numbers(c)
        out.append(f"[scour] {c.name}: {describe_sediment(c)}")
        if not n["clear_water"]:
            out.append(f"[scour] WARNING: far-field Shields {n['shields']:.4f} is above the "
                       f"critical {n['shields_critical']:.4f}: live-bed conditions, the whole "
                       f"bed moves")
        out += [f"[scour] WARNING: {w}" for w in sheet_flow_warnings(c)]
    out.append(f"[scour] {c.name}: {c.n_grains} grains, {c.n_cells} cells, "
               f"{c.run.fluid_ranks} fluid rank(s), grain Re {c.settling_Re:.3g}, "
               f"St {c.stokes_number:.3g} -> {out_dir}")
    return out
