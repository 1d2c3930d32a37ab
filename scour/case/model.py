# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The Case: a run's sections together, and every number derived from them, computed
in one place (relaxation time, settling velocity, Re, Stokes number, the DEM's critical
step, the pile mesh, cell and grain counts, the Courant number).

Everything downstream reads it: the OpenFOAM dictionaries (scour/foam/render_foam.py),
the YADE script (yade_scripts/run_coupled.py, through case.json) and post-processing.
Stdlib only, so that YADE's interpreter (/usr/bin/python3.11) imports it.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from scour.core.errors import CaseError

from .guards import velocity_limit_m_s
from .pile_mesh import PileMesh, PileMeshError, cell_count, first_cell_heights
from .sections import SECTIONS, Coupling, Domain, Flow, Fluid, Grains, Pile, Run, Scene


@dataclass(frozen=True)
class Case:
    name: str
    fluid: Fluid
    grains: Grains
    domain: Domain
    pile: Pile
    flow: Flow
    scene: Scene
    coupling: Coupling
    run: Run

    # ---- derived numbers, computed in one place -------------------------------
    @property
    def particle_relaxation_time_s(self) -> float:
        """tau_p = (rho_p + C_m rho_f) d^2 / (18 mu), for the smallest grain."""
        d = self.grains.smallest_diameter_m
        rho_eff = self.grains.rho_kg_m3 + self.coupling.added_mass_coefficient * self.fluid.rho_kg_m3
        return rho_eff * d * d / (18.0 * self.fluid.mu_Pa_s)

    @property
    def spin_relaxation_time_s(self) -> float:
        """tau_rot = I / (pi mu d^3) = rho_p d^2 / (60 mu) (I = m d^2 / 10; a sphere's
        spin has no added mass), for the smallest grain: how fast the fluid's torque
        pi mu d^3 (Omega_f - omega) brings its spin to the fluid's."""
        d = self.grains.smallest_diameter_m
        return self.grains.rho_kg_m3 * d * d / (60.0 * self.fluid.mu_Pa_s)

    @property
    def stokes_velocity_m_s(self) -> float:
        """Unbounded Stokes settling velocity of the median grain, (rho_p - rho_f) g d^2/(18 mu)."""
        g = math.sqrt(sum(c * c for c in self.run.gravity_m_s2))
        d = self.grains.diameter_m
        return (self.grains.rho_kg_m3 - self.fluid.rho_kg_m3) * g * d * d / (18.0 * self.fluid.mu_Pa_s)

    @property
    def terminal_velocity_m_s(self) -> float:
        """Unbounded terminal velocity of the median grain with Schiller-Naumann drag
        (fixed-point iteration of u = (rho_p - rho_f) g d^2 / (18 mu (1 + 0.15 Re^0.687)))."""
        u = abs(self.stokes_velocity_m_s)
        nu, d = self.fluid.nu_m2_s, self.grains.diameter_m
        for _ in range(200):
            re = u * d / nu
            u_new = abs(self.stokes_velocity_m_s) / (1 + 0.15 * re ** 0.687)
            if abs(u_new - u) < 1e-12 * max(u, 1e-30):
                break
            u = 0.5 * (u + u_new)
        return u

    @property
    def settling_Re(self) -> float:
        return self.fluid.rho_kg_m3 * self.terminal_velocity_m_s * self.grains.diameter_m / self.fluid.mu_Pa_s

    @property
    def stokes_number(self) -> float:
        """St = rho_p u_T d / (9 mu) (ten Cate et al.'s definition)."""
        return (self.grains.rho_kg_m3 * self.terminal_velocity_m_s * self.grains.diameter_m
                / (9 * self.fluid.mu_Pa_s))

    @property
    def dem_critical_step_s(self) -> float:
        """Stability limit of the explicit DEM step for the spring-dashpot contact.

        A binary contact of duration t_c has omega_n = sqrt(pi^2 + ln^2 e)/t_c; leapfrog
        is stable below 2/omega_n. A grain in a bed has several contacts in series, so
        a safety factor 0.3 is applied (about t_c/5 for e near 1).
        """
        e = self.grains.restitution
        omega = math.sqrt(math.pi ** 2 + math.log(e) ** 2) / self.grains.contact_time_s
        return 0.3 * 2.0 / omega

    def pile_mesh(self):
        """The O-grid mesh of a pile channel (scour/case/pile_mesh.py PileMesh), or None."""
        if self.domain.kind != "pile_channel":
            return None
        p, L = self.pile, self.domain.max_m
        try:
            return self._pile_mesh(PileMesh, p, L)
        except PileMeshError as e:
            # name the case's keys, not the mesh module's
            msg = str(e)
            for a, b in (("PileMesh.D_m", "pile.diameter_m"), ("PileMesh.L_m", "domain.max_m[0]"),
                         ("PileMesh.W_m", "domain.max_m[1]"), ("PileMesh.H_m", "domain.max_m[2]"),
                         ("PileMesh.", "pile.")):
                msg = msg.replace(a, b)
            raise CaseError(msg) from None

    @staticmethod
    def _pile_mesh(PileMesh, p, L):
        return PileMesh(D_m=p.diameter_m, x_m=p.x_m, L_m=L[0], W_m=L[1], H_m=L[2],
                        n_perimeter=p.n_perimeter, n_radial=p.n_radial,
                        square_half_width_over_D=p.square_half_width_over_D,
                        radial_grading=p.radial_grading, nz=p.nz, z_grading=p.z_grading,
                        n_upstream=p.n_upstream, n_downstream=p.n_downstream,
                        n_side=p.n_side, shape=p.shape, count=p.count,
                        spacing_m=p.spacing_m, n_between=p.n_between)

    @property
    def n_cells(self) -> int:
        pm = self.pile_mesh()
        if pm is None:
            return self.domain.n_cells
        return cell_count(pm)

    @property
    def pile_Re(self) -> float:
        """V D / nu of a pile channel."""
        return self.flow.mean_velocity_m_s * self.pile.diameter_m / self.fluid.nu_m2_s

    @property
    def bed_grain_estimate(self) -> int:
        """Grains of a sand bed at packing 0.6 (the deposit decides the exact count)."""
        s, g = self.scene, self.grains
        if s.kind not in ("sand_bed", "periodic_bed"):
            return 0
        W = self.domain.max_m[1] - self.domain.min_m[1]
        d = g.diameter_m
        mean_d3 = d ** 3 * (1 + g.diameter_spread ** 2)     # uniform spread, to 2nd order
        if s.kind == "periodic_bed":
            L = self.domain.max_m[0] - self.domain.min_m[0]
            return int(0.6 * L * W * s.bed_thickness_m / (math.pi / 6 * mean_d3))
        vol = (s.bed_x_range_m[1] - s.bed_x_range_m[0]) * W * s.bed_thickness_m
        D = self.pile.diameter_m
        vol -= (self.pile.count * (D * D if self.pile.shape == "square" else math.pi * 0.25 * D * D)
                * s.bed_thickness_m)
        return int(0.6 * vol / (math.pi / 6 * mean_d3))

    @property
    def blowup_velocity_m_s(self) -> float:
        """Run-time blow-up bound on grain and fluid speeds (scour/case/guards.py)."""
        return velocity_limit_m_s(self)

    @property
    def bed_top_m(self) -> float:
        """The top of the sand bed the channel's current runs over (m; 0: none): a
        sand_bed scene's, and also a fluid case's written for a user's script that
        deposits the bed itself (`scour fluid-case` of a bed case, scene.kind none)."""
        if self.domain.kind != "pile_channel" and self.scene.kind != "periodic_bed":
            return 0.0
        return self.scene.bed_thickness_m

    @property
    def fluid_only(self) -> bool:
        """No grains: the solver runs alone (no YADE process, no MPI peer)."""
        return self.scene.kind == "none"

    @property
    def n_grains(self) -> int:
        s = self.scene
        if s.kind == "none":
            return 0
        if s.kind in ("sand_bed", "periodic_bed"):
            return self.bed_grain_estimate
        if s.kind == "floor_layer":
            return s.layer_counts[0] * s.layer_counts[1] * s.layer_counts[2]
        return 1

    def as_dict(self) -> dict:
        out = {"name": self.name}
        for sec in SECTIONS:
            out[sec] = dataclasses.asdict(getattr(self, sec))
        out["derived"] = {
            "nu_m2_s": self.fluid.nu_m2_s,
            "dt_dem_s": self.coupling.dt_dem_s,
            "particle_relaxation_time_s": self.particle_relaxation_time_s,
            "stokes_velocity_m_s": self.stokes_velocity_m_s,
            "dem_critical_step_s": self.dem_critical_step_s,
            "n_grains": self.n_grains,
            "terminal_velocity_m_s": self.terminal_velocity_m_s,
            "settling_Re": self.settling_Re,
            "stokes_number": self.stokes_number,
            "cell_size_m": self.domain.cell_size_m,
            "blowup_velocity_m_s": self.blowup_velocity_m_s,
        }
        return out

    def courant(self) -> tuple:
        """(Courant number, velocity scale m/s, cell m) the case is run at."""
        c = self.coupling
        pm = self.pile_mesh()
        if pm is None:
            dx = min(self.domain.cell_size_m)
            u = max(abs(self.stokes_velocity_m_s) if not self.fluid_only else 0.0,
                    math.sqrt(sum(v * v for v in self.scene.velocity_m_s)),
                    self.domain.wall_speed_m_s, 1e-30)
            return u * c.dt_fluid_s / dx, u, dx
        h = first_cell_heights(pm)
        V = self.flow.mean_velocity_m_s
        # Potential flow doubles V along the pile's sides (tangential, across the
        # perimeter cells); the approach flow V meets the first radial cells.
        co_t = 2 * V * c.dt_fluid_s / h["pile_perimeter_m"]
        co_r = V * c.dt_fluid_s / h["pile_min_m"]
        if co_t >= co_r:
            return co_t, 2 * V, h["pile_perimeter_m"]
        return co_r, V, h["pile_min_m"]
