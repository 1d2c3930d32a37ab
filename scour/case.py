"""One case description, declared once, with SI units and allowed ranges.

Everything downstream reads this: the OpenFOAM dictionaries (scour/render_foam.py),
the YADE script (yade_scripts/run_coupled.py) and post-processing. It is
stdlib-only on purpose, so that YADE's interpreter (/usr/bin/python3.11) imports
it without extra packages.

A case file is TOML with one table per section below; keys carry their unit in
their name (``diameter_m``, ``mu_Pa_s``). Unknown keys and out-of-range values
are refused with the parameter, the value and the allowed range.
"""
from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover
    tomllib = None


class CaseError(ValueError):
    """A case parameter is missing, unknown or outside its allowed range."""


def si(unit: str, default: Any, lo=None, hi=None, lo_open=False, hi_open=False,
       choices=None, doc: str = ""):
    """A declared parameter: unit, default, allowed range (or choices) and meaning."""
    meta = dict(unit=unit, lo=lo, hi=hi, lo_open=lo_open, hi_open=hi_open,
                choices=choices, doc=doc)
    if isinstance(default, (list, dict)):
        return field(default_factory=lambda d=default: type(d)(d), metadata=meta)
    return field(default=default, metadata=meta)


def _range_text(m) -> str:
    if m["choices"]:
        return "one of " + ", ".join(repr(c) for c in m["choices"])
    lo = "-inf" if m["lo"] is None else repr(m["lo"])
    hi = "+inf" if m["hi"] is None else repr(m["hi"])
    left = "(" if (m["lo_open"] or m["lo"] is None) else "["
    right = ")" if (m["hi_open"] or m["hi"] is None) else "]"
    return f"{left}{lo}, {hi}{right}"


def _check_scalar(name: str, value, m) -> None:
    if m["choices"]:
        if value not in m["choices"]:
            raise CaseError(f"{name} = {value!r} is not allowed: must be {_range_text(m)}")
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return
    if not math.isfinite(value):
        raise CaseError(f"{name} = {value!r} is not a finite number")
    lo, hi = m["lo"], m["hi"]
    bad = ((lo is not None and (value < lo or (m["lo_open"] and value == lo)))
           or (hi is not None and (value > hi or (m["hi_open"] and value == hi))))
    if bad:
        unit = f" {m['unit']}" if m["unit"] not in ("", "1") else ""
        raise CaseError(f"{name} = {value!r}{unit} is outside the allowed range "
                        f"{_range_text(m)}{unit}")


class Section:
    """Base of the case sections: construction from a dict and range checks."""

    @classmethod
    def from_dict(cls, section: str, data: dict):
        known = {f.name: f for f in fields(cls)}
        unknown = sorted(set(data) - set(known))
        if unknown:
            raise CaseError(f"[{section}] unknown key(s) {unknown}; known: {sorted(known)}")
        kwargs = {}
        for name, f in known.items():
            if name not in data:
                continue
            value = data[name]
            default = (f.default_factory() if f.default_factory is not dataclasses.MISSING
                       else f.default)
            if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            if isinstance(default, list) and not isinstance(value, list):
                raise CaseError(f"{section}.{name} = {value!r} must be a list like {default!r}")
            if isinstance(default, list) and len(value) != len(default):
                raise CaseError(f"{section}.{name} = {value!r} must have {len(default)} entries")
            kwargs[name] = value
        obj = cls(**kwargs)
        obj.check(section)
        return obj

    def check(self, section: str) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            values = value if isinstance(value, list) else [value]
            for v in values:
                _check_scalar(f"{section}.{f.name}", v, f.metadata)

    def describe(self) -> dict:
        return {f.name: dict(value=getattr(self, f.name), unit=f.metadata["unit"],
                             range=_range_text(f.metadata), doc=f.metadata["doc"])
                for f in fields(self)}


@dataclass(frozen=True)
class Fluid(Section):
    rho_kg_m3: float = si("kg/m^3", 1000.0, lo=1.0, hi=2.0e4, doc="fluid density")
    mu_Pa_s: float = si("Pa s", 1.0e-3, lo=0.0, hi=1.0e3, lo_open=True,
                        doc="dynamic viscosity (ten Cate oils: 0.058-0.373 Pa s)")
    turbulence: str = si("", "laminar", choices=("laminar", "kOmegaSST", "WALE"),
                         doc="turbulence model by name: laminar, k-omega SST (RANS) or "
                             "WALE (LES)")
    convection: str = si("", "limitedLinear", choices=("limitedLinear", "linear", "upwind"),
                         doc="convection scheme of the coupled (volume-averaged) momentum "
                             "equation: limitedLinear (TVD, bounded), linear (central, "
                             "no numerical diffusion) or upwind (first order, for checks)")

    @property
    def nu_m2_s(self) -> float:
        return self.mu_Pa_s / self.rho_kg_m3


@dataclass(frozen=True)
class Grains(Section):
    diameter_m: float = si("m", 1.0e-3, lo=0.0, hi=1.0, lo_open=True,
                           doc="median grain diameter d50")
    diameter_spread: float = si("1", 0.0, lo=0.0, hi=0.5,
                                doc="relative half-width of the uniform diameter spread")
    rho_kg_m3: float = si("kg/m^3", 2500.0, lo=1.0, hi=2.0e4, doc="grain density")
    contact_time_s: float = si("s", 1.0e-4, lo=0.0, hi=1.0, lo_open=True,
                               doc="duration of a binary spring-dashpot contact; sets k_n "
                                   "and c_n together with the restitution (YADE ViscElMat tc)")
    friction: float = si("1", 0.1, lo=0.0, hi=2.0, doc="Coulomb friction coefficient (paper: 0.1)")
    restitution: float = si("1", 0.98, lo=0.0, hi=1.0, lo_open=True,
                            doc="normal restitution coefficient (paper: 0.98)")
    real_d50_m: float = si("m", 0.0, lo=0.0, hi=1.0,
                           doc="the sand a coarse-grained bed stands for (0: grains are the "
                               "sand); diameter_m must not be smaller")


@dataclass(frozen=True)
class Domain(Section):
    kind: str = si("", "box", choices=("box", "pile_channel"),
                   doc="a closed box meshed uniformly (cells), or a channel with a pile "
                       "on its bed, O-grid mesh from [pile] (inlet x = 0, bed z = 0)")
    min_m: list = si("m", [0.0, 0.0, 0.0], doc="lower corner of the fluid box")
    max_m: list = si("m", [0.1, 0.1, 0.1], doc="upper corner of the fluid box")
    cells: list = si("1", [10, 10, 10], lo=1, hi=100000, doc="cells along x, y, z")

    def check(self, section: str) -> None:
        super().check(section)
        for k in range(3):
            if not self.max_m[k] > self.min_m[k]:
                raise CaseError(f"{section}.max_m[{k}] = {self.max_m[k]} must exceed "
                                f"{section}.min_m[{k}] = {self.min_m[k]}")
            if not isinstance(self.cells[k], int):
                raise CaseError(f"{section}.cells[{k}] = {self.cells[k]!r} must be an integer")

    @property
    def cell_size_m(self) -> list:
        return [(self.max_m[k] - self.min_m[k]) / self.cells[k] for k in range(3)]

    @property
    def n_cells(self) -> int:
        return self.cells[0] * self.cells[1] * self.cells[2]

    def contains(self, p, margin: float = 0.0) -> bool:
        return all(self.min_m[k] + margin <= p[k] <= self.max_m[k] - margin for k in range(3))


@dataclass(frozen=True)
class Pile(Section):
    """The pile and its O-grid (domain.kind = 'pile_channel'); see scour/mesh_pile.py."""
    diameter_m: float = si("m", 0.536, lo=0.0, hi=100.0, lo_open=True, doc="pile diameter D")
    x_m: float = si("m", 2.144, lo=0.0, hi=1.0e4, lo_open=True,
                    doc="pile axis: distance from the inlet (the pile sits on y = W/2)")
    n_perimeter: int = si("1", 48, lo=16, hi=4096,
                          doc="cells around the pile (a multiple of 4; >= 16 to resolve it)")
    n_radial: int = si("1", 16, lo=2, hi=10000, doc="cells across the O-grid ring")
    square_half_width_over_D: float = si("1", 1.0, lo=0.75, hi=10.0,
                                         doc="O-grid square half-width over D")
    radial_grading: float = si("1", 8.0, lo=1.0, hi=1000.0,
                               doc="outer ring cell / cell on the pile")
    nz: int = si("1", 16, lo=1, hi=10000, doc="cells over the depth")
    z_grading: float = si("1", 10.0, lo=1.0, hi=1000.0, doc="top cell / bed cell")
    n_upstream: int = si("1", 14, lo=1, hi=100000, doc="x cells between inlet and O-grid")
    n_downstream: int = si("1", 24, lo=1, hi=100000, doc="x cells between O-grid and outlet")
    n_side: int = si("1", 12, lo=1, hi=100000, doc="y cells in each side strip")


@dataclass(frozen=True)
class Flow(Section):
    """The current driving a channel case (domain.kind = 'pile_channel')."""
    mean_velocity_m_s: float = si("m/s", 0.0, lo=0.0, hi=100.0,
                                  doc="depth-averaged inflow velocity V (log-law profile "
                                      "over a smooth bed, scour/inflow_profile.py)")
    average_start_s: float = si("s", 0.0, lo=0.0, hi=1.0e5,
                                doc="time-averaging (UMean, bed shear) starts here")
    initial_crossflow_m_s: float = si("m/s", 0.0, lo=-10.0, hi=10.0,
                                      doc="a uniform transverse velocity in the initial "
                                          "field: breaks the exact symmetry of mesh and "
                                          "inflow, so the wake can start shedding")


SCENES = ("none", "single_sphere", "floor_layer", "leaving_grain", "sand_bed")


@dataclass(frozen=True)
class Scene(Section):
    kind: str = si("", "single_sphere", choices=SCENES,
                   doc="what the YADE script builds: nothing (a fluid-only run: no YADE, "
                       "no coupling), one sphere, a layer of grains on the floor, one "
                       "grain launched out of the fluid box, or a deposited sand bed "
                       "around the pile (pile_channel)")
    centre_m: list = si("m", [0.05, 0.05, 0.05], doc="single_sphere/leaving_grain: start centre")
    velocity_m_s: list = si("m/s", [0.0, 0.0, 0.0], doc="initial grain velocity")
    layer_counts: list = si("1", [10, 10, 10], lo=1, hi=10000,
                            doc="floor_layer: grains along x, y and layers in z")
    layer_gap_over_d: float = si("1", 0.05, lo=0.0, hi=10.0,
                                 doc="floor_layer: lateral gap between neighbours, over d")
    lift_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                       doc="floor_layer: start the lattice this far above the floor "
                           "(a settling cloud)")
    settle_time_s: float = si("s", 0.0, lo=0.0, hi=100.0,
                              doc="DEM-only time to let grains settle before coupling starts")
    floor: bool = si("", True, doc="a rigid floor at domain.min_m[2] in DEM")
    bed_thickness_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                                doc="sand_bed: initial bed surface above the floor z = 0")
    bed_x_range_m: list = si("m", [0.0, 0.0], lo=0.0, hi=1.0e4,
                             doc="sand_bed: the bed's extent along the channel [x0, x1] "
                                 "(full width)")
    frozen_depth_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                               doc="sand_bed: grains deeper than this below the bed surface "
                                   "are frozen: not integrated, no contacts among them, still "
                                   "seen by the fluid; they wake when the local surface comes "
                                   "this close (yade_scripts/freezing.py; 0: none frozen)")
    frozen_exclusion_radius_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                                          doc="sand_bed: no grain within this horizontal "
                                              "distance of the pile axis is frozen (the "
                                              "scour hole's slopes fail deeper than "
                                              "frozen_depth_m)")
    sleep_move_d50: float = si("1", 0.0, lo=0.0, hi=0.1,
                               doc="sand_bed: a grain that moved less than this (in d50) over a "
                                   "check interval (0.05 s), twice running, with nothing moving "
                                   "more in the 27 cells (2 d50) around it, sleeps: static, no "
                                   "contacts with other static grains, still seen by the fluid; "
                                   "it wakes when a grain next to it moves "
                                   "(yade_scripts/freezing.py; 0: off)")
    sleep_wake_force: float = si("1", 0.0, lo=0.0, hi=10.0,
                                 doc="sand_bed: a sleeper also wakes when the fluid's force on "
                                     "it has changed by more than this times its submerged "
                                     "weight since it fell asleep (0: off)")
    sleep_exclusion_radius_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                                         doc="sand_bed: no grain within this horizontal "
                                             "distance of the pile axis sleeps (the scour "
                                             "hole stays resolved)")
    seed: int = si("1", 1, lo=0, hi=2 ** 31 - 1, doc="random seed of the deposited bed")
    bed_tile_m: list = si("m", [0.0, 0.0], lo=0.0, hi=1.0e4,
                          doc="sand_bed: deposit one [Lx, Ly] tile (no pile) and repeat it over "
                              "the bed, cutting the pile out, instead of depositing the whole "
                              "bed ([0, 0]: whole bed). For beds too large to deposit here; "
                              "the seams are wall-flat planes every tile")
    spinup_time_s: float = si("s", 0.0, lo=0.0, hi=1.0e4,
                              doc="sand_bed: coupled time with the grains held fixed, so the "
                                  "current develops over the bed before it can move grains "
                                  "(the start from rest kicks the bed otherwise)")
    expected_Re: float = si("1", 0.0, lo=0.0, hi=1.0e6,
                            doc="the settling Reynolds number the source states (0: none); "
                                "a derived Re far from it is refused (unit slips such as "
                                "viscosity in mPa s)")


@dataclass(frozen=True)
class Coupling(Section):
    dt_fluid_s: float = si("s", 1.0e-4, lo=0.0, hi=1.0, lo_open=True,
                           doc="CFD time step = one exchange")
    dem_steps_per_exchange: int = si("1", 50, lo=1, hi=100000,
                                     doc="DEM steps per CFD step (>= 50 keeps the exchange cheap)")
    drag: str = si("", "SchillerNaumann",
                   choices=("Stokes", "SchillerNaumann", "DiFelice", "ErgunWenYu"),
                   doc="drag law, by name")
    drag_treatment: str = si("", "explicit", choices=("explicit", "semiImplicit"),
                             doc="drag reaction in the fluid: explicit source, or implicit "
                                 "coefficient plus explicit particle-velocity part")
    void_fraction: str = si("", "centroid", choices=("centroid", "kernel"),
                            doc="how grains are mapped to cells: containing cell, or a "
                                "Gaussian kernel (grains comparable to or larger than cells)")
    velocity_sampling: str = si("", "cellPoint", choices=("cell", "cellPoint", "kernel"),
                                doc="fluid velocity seen by a grain")
    kernel_sigma_over_cell: float = si("1", 1.0, lo=0.1, hi=10.0,
                                       doc="Gaussian kernel std over the local cell size")
    kernel_sigma_over_diameter: float = si("1", 0.0, lo=0.0, hi=10.0,
                                           doc="Gaussian kernel std over the grain diameter "
                                               "(the larger of the two rules wins)")
    kernel_reuse_over_sigma: float = si("1", 0.0, lo=0.0, hi=0.5,
                                        doc="keep a grain's kernel weights while it stays "
                                            "within this fraction of the kernel std of where "
                                            "they were made (0: only while it has not moved, "
                                            "which is exact; the kernel centre errs by at "
                                            "most this much otherwise)")
    eps_min: float = si("1", 0.3, lo=0.0, hi=1.0, lo_open=True, hi_open=True,
                        doc="floor of the fluid fraction")
    added_mass_coefficient: float = si("1", 0.0, lo=0.0, hi=2.0,
                                       doc="C_m; 0 switches added mass off")
    pressure_force: bool = si("", True, doc="return -V grad(p) and the buoyancy")
    undisturbed_correction: str = si("", "none", choices=("none", "steady", "history"),
                                     doc="remove the grain's own disturbance from the sampled "
                                         "velocity (kernel sampling only): its steady "
                                         "regularised Stokeslet, or the unsteady response to "
                                         "its force history")
    history_force: str = si("", "none", choices=("none", "MeiAdrian"),
                            doc="unsteady history force: Mei & Adrian's (1992) finite-Re "
                                "kernel; needs undisturbed_correction = 'history'")
    wall_lubrication_range: float = si("1", 0.0, lo=0.0, hi=10.0,
                                       doc="lubrication force of a grain closing on a wall "
                                           "within this many diameters; 0 switches it off")
    wall_lubrication_model: str = si("", "Brenner", choices=("Brenner",),
                                     doc="excess normal drag near a wall: 'Brenner' the full "
                                         "normal-approach factor (Bevan & Prieve 2000 fit), "
                                         "taken relative to its value at the range")
    wall_tangential: str = si("", "none", choices=("none", "Faxen"),
                              doc="excess drag on the motion along the nearest wall within "
                                  "the lubrication range: 'Faxen' (Faxen's series, Goldman, "
                                  "Cox & Brenner's log near contact), relative to its value "
                                  "at the range; 'none' leaves it to the mesh")
    history_length: int = si("1", 4000, lo=1, hi=10000000,
                             doc="exchanges of force history kept per grain ('history')")
    rotational_drag: bool = si("", True, doc="Stokes torque pi mu d^3 (omega_f - omega_p)")
    force_exchange: str = si("", "point", choices=("point", "gaussianSum"),
                             doc="YADE FoamCoupling isGaussianInterp False/True")
    terminate_signal: str = si("", "negative", choices=("negative", "ten"),
                               doc="how YADE ends the run: a negative count (ours; any "
                                   "particle count allowed) or killMPI()'s 10")
    displacement_flow: bool = si("", True,
                                 doc="d(eps)/dt in the fluid's continuity equation (the flow "
                                     "the moving grains displace); off for dense beds whose "
                                     "cells are only a few grains wide, where eps jumps "
                                     "as single grains cross cell faces")
    check_momentum_balance: bool = si("", True,
                                      doc="log sum(F_particles) + integral(source) each exchange")

    @property
    def dt_dem_s(self) -> float:
        # A hair below dt_fluid/N so YADE's truncating (long)(dtF/dtYade) gives N
        # (protocol spec 3.7).
        return self.dt_fluid_s / self.dem_steps_per_exchange * (1.0 - 1e-9)


@dataclass(frozen=True)
class Run(Section):
    end_time_s: float = si("s", 0.01, lo=0.0, hi=1.0e5, lo_open=True,
                           doc="simulated time of the coupled run")
    fluid_ranks: int = si("1", 1, lo=1, hi=4096, doc="OpenFOAM ranks K")
    yade_threads: int = si("1", 1, lo=1, hi=1024,
                           doc="OpenMP threads of the YADE process (yade -j): the deposition "
                               "and the coupled run's DEM")
    write_interval_s: float = si("s", 0.01, lo=0.0, hi=1.0e5, lo_open=True,
                                 doc="field and particle-force output interval")
    progress_interval_s: float = si("s", 5.0, lo=0.1, hi=3600.0,
                                    doc="wall-clock seconds between progress lines")
    stall_timeout_s: float = si("s", 300.0, lo=5.0, hi=1.0e6,
                                doc="kill the job if neither side prints for this long")
    gravity_m_s2: list = si("m/s^2", [0.0, 0.0, -9.81], doc="gravity (YADE applies the weight)")
    checkpoints: bool = si("", True, doc="sand_bed: save the DEM state at every fluid write "
                                          "time, for `scour run --resume`")
    max_grains: int = si("1", 2000000, lo=1, hi=10 ** 9,
                         doc="refuse a sand bed needing more grains (a guard against an "
                             "unintended full-scale run)")
    cfl_max: float = si("1", 0.5, lo=0.0, hi=1.0, lo_open=True,
                        doc="largest Courant number the PISO scheme is run at")
    allow_unstable: bool = si("", False,
                              doc="expert: the stability refusals (DEM step, CFD step vs "
                                  "tau_p, Courant, cell/grain volume; scour/guards.py) only "
                                  "warn; for tests that provoke a blow-up on purpose")
    blowup_velocity_factor: float = si("1", 20.0, lo=1.0, hi=1.0e6,
                                       doc="stop the run when a grain or fluid cell is faster "
                                           "than this times the case's velocity scale "
                                           "(guards.velocity_limit_m_s)")


SECTIONS = {"fluid": Fluid, "grains": Grains, "domain": Domain, "pile": Pile, "flow": Flow,
            "scene": Scene, "coupling": Coupling, "run": Run}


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
        d = self.grains.diameter_m * (1.0 - self.grains.diameter_spread)
        rho_eff = self.grains.rho_kg_m3 + self.coupling.added_mass_coefficient * self.fluid.rho_kg_m3
        return rho_eff * d * d / (18.0 * self.fluid.mu_Pa_s)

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
        """The O-grid mesh of a pile channel (scour.mesh_pile.PileMesh), or None."""
        if self.domain.kind != "pile_channel":
            return None
        from .mesh_pile import PileMesh, PileMeshError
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
                        n_side=p.n_side)

    @property
    def n_cells(self) -> int:
        pm = self.pile_mesh()
        if pm is None:
            return self.domain.n_cells
        from .mesh_pile import cell_count
        return cell_count(pm)

    @property
    def pile_Re(self) -> float:
        """V D / nu of a pile channel."""
        return self.flow.mean_velocity_m_s * self.pile.diameter_m / self.fluid.nu_m2_s

    @property
    def bed_grain_estimate(self) -> int:
        """Grains of a sand bed at packing 0.6 (the deposit decides the exact count)."""
        s, g = self.scene, self.grains
        if s.kind != "sand_bed":
            return 0
        W = self.domain.max_m[1] - self.domain.min_m[1]
        vol = (s.bed_x_range_m[1] - s.bed_x_range_m[0]) * W * s.bed_thickness_m
        vol -= math.pi * 0.25 * self.pile.diameter_m ** 2 * s.bed_thickness_m
        d = g.diameter_m
        mean_d3 = d ** 3 * (1 + g.diameter_spread ** 2)     # uniform spread, to 2nd order
        return int(0.6 * vol / (math.pi / 6 * mean_d3))

    @property
    def blowup_velocity_m_s(self) -> float:
        """Run-time blow-up bound on grain and fluid speeds (scour/guards.py)."""
        from . import guards
        return guards.velocity_limit_m_s(self)

    @property
    def fluid_only(self) -> bool:
        """No grains: the solver runs alone (no YADE process, no MPI peer)."""
        return self.scene.kind == "none"

    @property
    def n_grains(self) -> int:
        s = self.scene
        if s.kind == "none":
            return 0
        if s.kind == "sand_bed":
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

    # ---- cross-parameter checks, all before launch -----------------------------
    def check(self) -> None:
        if self.fluid_only:
            self._check_fluid_only()
            return
        c, g = self.coupling, self.grains
        # First: a unit slip in the fluid shows here before it upsets the time steps.
        exp_re = self.scene.expected_Re
        if exp_re > 0 and not (0.5 < self.settling_Re / exp_re < 2.0):
            raise CaseError(
                f"the derived settling Re = {self.settling_Re:.4g} (rho_f u_T d / mu with "
                f"fluid.mu_Pa_s = {self.fluid.mu_Pa_s:g} Pa s) disagrees with "
                f"scene.expected_Re = {exp_re:g}: check the viscosity unit (mPa s vs Pa s) "
                f"and the densities; allowed: within a factor 2")
        if self.scene.kind == "sand_bed":   # geometry and grain size before the steps
            self._check_sand_bed()
        elif self.scene.sleep_move_d50 > 0:
            raise CaseError(f"scene.sleep_move_d50 = {self.scene.sleep_move_d50:g} puts resting "
                            f"grains of a sand bed to sleep, but scene.kind = "
                            f"'{self.scene.kind}': allowed 0 here")
        if self.scene.frozen_exclusion_radius_m > 0 and self.scene.frozen_depth_m <= 0:
            raise CaseError(f"scene.frozen_exclusion_radius_m = "
                            f"{self.scene.frozen_exclusion_radius_m:g} m keeps grains near the "
                            f"pile from freezing, but scene.frozen_depth_m = 0 freezes none: "
                            f"set scene.frozen_depth_m or frozen_exclusion_radius_m = 0")
        if self.scene.sleep_wake_force > 0 and self.scene.sleep_move_d50 <= 0:
            raise CaseError(f"scene.sleep_wake_force = {self.scene.sleep_wake_force:g} wakes "
                            f"sleeping grains, but scene.sleep_move_d50 = 0 puts none to sleep: "
                            f"set scene.sleep_move_d50 in (0, 0.1] or sleep_wake_force = 0")
        from . import guards   # stability limits: one place, with numbers
        guards.enforce(self, ("dem_step", "relaxation_time"))
        self._check_channel()
        guards.enforce(self, ("cfl", "cell_grain"))
        if c.velocity_sampling == "kernel" and c.void_fraction != "kernel":
            raise CaseError("coupling.velocity_sampling = 'kernel' needs coupling.void_fraction = 'kernel'")
        if c.undisturbed_correction != "none" and c.velocity_sampling != "kernel":
            raise CaseError(f"coupling.undisturbed_correction = {c.undisturbed_correction!r} "
                            f"needs coupling.velocity_sampling = 'kernel'")
        if c.history_force != "none" and c.undisturbed_correction != "history":
            raise CaseError(f"coupling.history_force = {c.history_force!r} needs "
                            f"coupling.undisturbed_correction = 'history' (the undisturbed slip)")
        if c.wall_tangential != "none" and c.wall_lubrication_range <= 0:
            raise CaseError(f"coupling.wall_tangential = {c.wall_tangential!r} acts within "
                            f"coupling.wall_lubrication_range, which is 0 (off): give it a "
                            f"range in diameters, e.g. 5")
        if c.terminate_signal == "ten" and self.n_grains == 10:
            raise CaseError("exactly 10 coupled grains reads as 'terminate' in YADE 2023.02a's "
                            "killMPI() protocol: use coupling.terminate_signal = 'negative' or "
                            "another grain count")
        if self.scene.kind in ("single_sphere", "leaving_grain"):
            if not self.domain.contains(self.scene.centre_m, 0.5 * g.diameter_m * 0.999) \
                    and self.scene.kind == "single_sphere":
                raise CaseError(f"scene.centre_m = {self.scene.centre_m} puts the sphere outside "
                                f"the fluid box {self.domain.min_m}..{self.domain.max_m}")
        if self.run.write_interval_s < c.dt_fluid_s:
            raise CaseError(f"run.write_interval_s = {self.run.write_interval_s:g} s is below "
                            f"coupling.dt_fluid_s = {c.dt_fluid_s:g} s")


    def _check_sand_bed(self) -> None:
        s, g, d = self.scene, self.grains, self.domain
        if d.kind != "pile_channel":
            raise CaseError("scene.kind = 'sand_bed' needs domain.kind = 'pile_channel'")
        if not g.rho_kg_m3 > self.fluid.rho_kg_m3:
            raise CaseError(f"grains.rho_kg_m3 = {g.rho_kg_m3:g} kg/m3 is not above "
                            f"fluid.rho_kg_m3 = {self.fluid.rho_kg_m3:g} kg/m3: such grains "
                            f"float, no bed can be deposited (allowed: rho_grains > rho_fluid)")
        if s.bed_thickness_m < 3 * g.diameter_m * (1 - 1e-9):
            raise CaseError(f"scene.bed_thickness_m = {s.bed_thickness_m:g} m is thinner than "
                            f"3 grain layers (3 d50 = {3 * g.diameter_m:g} m): allowed range "
                            f"[{3 * g.diameter_m:g}, {d.max_m[2]:g}) m")
        if s.bed_thickness_m >= 0.8 * d.max_m[2]:
            raise CaseError(f"scene.bed_thickness_m = {s.bed_thickness_m:g} m leaves under "
                            f"20 % of domain.max_m[2] = {d.max_m[2]:g} m for the water above")
        x0, x1 = s.bed_x_range_m
        if not (0.0 <= x0 < x1 <= d.max_m[0]):
            raise CaseError(f"scene.bed_x_range_m = {s.bed_x_range_m} m must satisfy "
                            f"0 <= x0 < x1 <= domain.max_m[0] = {d.max_m[0]:g} m")
        R = 0.5 * self.pile.diameter_m
        if not (x0 + R + 2 * g.diameter_m <= self.pile.x_m <= x1 - R - 2 * g.diameter_m):
            raise CaseError(f"pile.x_m = {self.pile.x_m:g} m puts the pile outside the bed "
                            f"scene.bed_x_range_m = {s.bed_x_range_m} m: allowed range "
                            f"[{x0 + R + 2 * g.diameter_m:.4g}, {x1 - R - 2 * g.diameter_m:.4g}] m")
        if not s.frozen_depth_m < s.bed_thickness_m and s.frozen_depth_m != 0:
            raise CaseError(f"scene.frozen_depth_m = {s.frozen_depth_m:g} m must be below "
                            f"scene.bed_thickness_m = {s.bed_thickness_m:g} m")
        if 0 < s.frozen_depth_m < 2 * g.diameter_m:
            raise CaseError(f"scene.frozen_depth_m = {s.frozen_depth_m:g} m freezes grains within "
                            f"2 d50 of the surface: allowed 0 or >= {2 * g.diameter_m:g} m")
        tile = s.bed_tile_m
        if len(tile) != 2 or (any(tile) and not all(t >= 10 * g.diameter_m for t in tile)):
            raise CaseError(f"scene.bed_tile_m = {tile} m: two lengths [Lx, Ly], each at least "
                            f"10 d50 = {10 * g.diameter_m:g} m, or [0, 0] for no tiling")
        if g.real_d50_m > 0 and g.diameter_m < g.real_d50_m:
            raise CaseError(f"grains.diameter_m = {g.diameter_m:g} m is smaller than the sand it "
                            f"stands for (grains.real_d50_m = {g.real_d50_m:g} m): "
                            f"coarse-graining allows d50 >= real_d50_m")
        n = self.bed_grain_estimate
        if n > self.run.max_grains:
            raise CaseError(f"the bed needs about {n} grains of grains.diameter_m = "
                            f"{g.diameter_m:g} m, above run.max_grains = {self.run.max_grains}: "
                            f"coarse-grain (larger grains.diameter_m) or raise run.max_grains")

    def _check_channel(self) -> None:
        d = self.domain
        if d.kind != "pile_channel":
            if self.flow.mean_velocity_m_s > 0:
                raise CaseError(f"flow.mean_velocity_m_s = {self.flow.mean_velocity_m_s:g} m/s "
                                f"needs domain.kind = 'pile_channel' (a box has no inlet)")
            return
        if any(v != 0.0 for v in d.min_m):
            raise CaseError(f"domain.min_m = {d.min_m}: a pile channel starts at [0, 0, 0] "
                            f"(inlet x = 0, side y = 0, bed z = 0)")
        if not self.flow.mean_velocity_m_s > 0:
            raise CaseError("flow.mean_velocity_m_s = 0: a pile channel needs a current, "
                            "allowed range (0, 100] m/s")
        self.pile_mesh()   # the mesh's own range and fit checks, with numbers

    def courant(self) -> tuple:
        """(Courant number, velocity scale m/s, cell m) the case is run at."""
        c = self.coupling
        pm = self.pile_mesh()
        if pm is None:
            dx = min(self.domain.cell_size_m)
            u = max(abs(self.stokes_velocity_m_s) if not self.fluid_only else 0.0,
                    math.sqrt(sum(v * v for v in self.scene.velocity_m_s)), 1e-30)
            return u * c.dt_fluid_s / dx, u, dx
        from .mesh_pile import first_cell_heights
        h = first_cell_heights(pm)
        V = self.flow.mean_velocity_m_s
        # Potential flow doubles V along the pile's sides (tangential, across the
        # perimeter cells); the approach flow V meets the first radial cells.
        co_t = 2 * V * c.dt_fluid_s / h["pile_perimeter_m"]
        co_r = V * c.dt_fluid_s / h["pile_min_m"]
        if co_t >= co_r:
            return co_t, 2 * V, h["pile_perimeter_m"]
        return co_r, V, h["pile_min_m"]

    def _check_fluid_only(self) -> None:
        from . import guards
        c = self.coupling
        self._check_channel()
        guards.enforce(self, ("cfl",))
        if self.run.write_interval_s < c.dt_fluid_s:
            raise CaseError(f"run.write_interval_s = {self.run.write_interval_s:g} s is below "
                            f"coupling.dt_fluid_s = {c.dt_fluid_s:g} s")


def _set_dotted(data: dict, key: str, raw: str) -> None:
    if "." not in key:
        raise CaseError(f"override {key!r} must be section.key=value")
    sec, name = key.split(".", 1)
    if sec not in SECTIONS:
        raise CaseError(f"override {key!r}: unknown section {sec!r}; known: {sorted(SECTIONS)}")
    try:
        value = json.loads(raw)
    except json.JSONDecodeError:
        value = raw  # a bare string such as DiFelice
    data.setdefault(sec, {})[name] = value


def from_dict(data: dict, name: str = "case") -> Case:
    data = dict(data)
    data.pop("derived", None)
    name = data.pop("name", name)
    unknown = sorted(set(data) - set(SECTIONS))
    if unknown:
        raise CaseError(f"unknown section(s) {unknown}; known: {sorted(SECTIONS)}")
    parts = {sec: cls.from_dict(sec, data.get(sec, {})) for sec, cls in SECTIONS.items()}
    case = Case(name=name, **parts)
    case.check()
    return case


def load(path, overrides=()) -> Case:
    """Read a case: a TOML file (or a directory holding case.toml) or a resolved case.json.

    overrides: iterable of "section.key=value" strings (values parsed as JSON).
    """
    path = Path(path)
    if path.is_dir():
        path = path / "case.toml"
    if not path.exists():
        raise CaseError(f"case file {path} does not exist")
    if path.suffix == ".json":
        data = json.loads(path.read_text())
    else:
        if tomllib is None:  # pragma: no cover
            raise CaseError("reading TOML needs Python >= 3.11")
        data = tomllib.loads(path.read_text())
    name = data.pop("name", path.parent.name if path.name == "case.toml" else path.stem)
    for ov in overrides:
        if "=" not in ov:
            raise CaseError(f"override {ov!r} must be section.key=value")
        k, v = ov.split("=", 1)
        _set_dotted(data, k.strip(), v.strip())
    return from_dict(data, name=name)


def save_json(case: Case, path) -> None:
    """Write the resolved case atomically (YADE and post-processing read it)."""
    from .atomic import write_json
    write_json(path, case.as_dict(), sort_keys=True)
