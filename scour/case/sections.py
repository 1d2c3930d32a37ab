# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The case sections, one dataclass each, every parameter declared once with its unit,
range and meaning (scour/case/params.py). A case file is TOML with one table per
section; keys carry their unit in their name (``diameter_m``, ``mu_Pa_s``).
"""
from __future__ import annotations

from dataclasses import dataclass

from scour.core.errors import CaseError

from .params import Section, si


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
    # The linear solvers' stopping rules (OpenFOAM's normalised residuals). The
    # defaults come from a tolerance study on the ten Cate cases (docs/small-cases.md,
    # "Solver tolerances"); the K = 1 against K = 2 identity checks set them tighter.
    pressure_solver: str = si("", "GAMG", choices=("GAMG", "PCG"),
                              doc="pressure solver: GAMG (multigrid) or PCG "
                                  "(conjugate gradients, DIC preconditioner)")
    pressure_tolerance: float = si("1", 1e-7, lo=0.0, hi=1e-2, lo_open=True,
                                   doc="pressure solver: normalised residual at which "
                                       "the last PISO corrector stops")
    pressure_rel_tol: float = si("1", 0.01, lo=0.0, hi=0.5,
                                 doc="pressure solver: the correctors before the last stop "
                                     "at this fraction of their initial residual (0: all "
                                     "run to pressure_tolerance)")
    velocity_tolerance: float = si("1", 1e-8, lo=0.0, hi=1e-2, lo_open=True,
                                   doc="momentum (and k, omega) solver: normalised residual "
                                       "at which it stops")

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

    @property
    def smallest_diameter_m(self) -> float:
        """The smallest grain of the spread: it has the shortest relaxation times."""
        return self.diameter_m * (1.0 - self.diameter_spread)


AXES = ("x", "y", "z")


@dataclass(frozen=True)
class Domain(Section):
    kind: str = si("", "box", choices=("box", "pile_channel"),
                   doc="a closed box meshed uniformly (cells), or a channel with a pile "
                       "on its bed, O-grid mesh from [pile] (inlet x = 0, bed z = 0)")
    min_m: list = si("m", [0.0, 0.0, 0.0], doc="lower corner of the fluid box")
    max_m: list = si("m", [0.1, 0.1, 0.1], doc="upper corner of the fluid box")
    cells: list = si("1", [10, 10, 10], lo=1, hi=100000, doc="cells along x, y, z")
    # A box's faces are still walls unless joined or moved here (a shear cell, a
    # periodic channel; YADE's FoamCoupling examples are periodic in x and z between
    # two moving walls). A YADE script with a periodic cell needs the fluid joined the
    # same way (yade_scripts/script_guard.py).
    periodic: str = si("", "", doc="box: the axes whose two faces are joined into a cyclic "
                                   "pair (any of 'x', 'y', 'z', e.g. 'xz'; '': none)")
    # an open channel's free surface, as a rigid lid without shear (the pile channel's
    # top is the same): e.g. "zmax" over a bed driven by flow.body_force_m_s2
    slip_faces: str = si("", "", doc="box: faces that are slip walls (symmetry), named "
                                     "among xmin, xmax, ymin, ymax, zmin, zmax, separated "
                                     "by spaces (e.g. 'zmax'; '': none)")
    wall_velocity_xmin_m_s: list = si("m/s", [0.0, 0.0, 0.0], lo=-100.0, hi=100.0,
                                      doc="box: velocity of the wall at x = min_m[0] "
                                          "(tangential only: the box stays closed)")
    wall_velocity_xmax_m_s: list = si("m/s", [0.0, 0.0, 0.0], lo=-100.0, hi=100.0,
                                      doc="box: velocity of the wall at x = max_m[0]")
    wall_velocity_ymin_m_s: list = si("m/s", [0.0, 0.0, 0.0], lo=-100.0, hi=100.0,
                                      doc="box: velocity of the wall at y = min_m[1]")
    wall_velocity_ymax_m_s: list = si("m/s", [0.0, 0.0, 0.0], lo=-100.0, hi=100.0,
                                      doc="box: velocity of the wall at y = max_m[1]")
    wall_velocity_zmin_m_s: list = si("m/s", [0.0, 0.0, 0.0], lo=-100.0, hi=100.0,
                                      doc="box: velocity of the wall at z = min_m[2]")
    wall_velocity_zmax_m_s: list = si("m/s", [0.0, 0.0, 0.0], lo=-100.0, hi=100.0,
                                      doc="box: velocity of the wall at z = max_m[2]")

    def check(self, section: str) -> None:
        super().check(section)
        for k in range(3):
            if not self.max_m[k] > self.min_m[k]:
                raise CaseError(f"{section}.max_m[{k}] = {self.max_m[k]} must exceed "
                                f"{section}.min_m[{k}] = {self.min_m[k]}")
            if not isinstance(self.cells[k], int):
                raise CaseError(f"{section}.cells[{k}] = {self.cells[k]!r} must be an integer")
        axes = self.periodic
        if any(a not in AXES for a in axes) or len(set(axes)) != len(axes):
            raise CaseError(f"{section}.periodic = {axes!r} is not allowed: must be distinct "
                            f"axes among 'x', 'y', 'z' (e.g. 'xz'), or '' for none")
        for face, v in self.wall_velocities.items():
            key = f"{section}.wall_velocity_{face}_m_s"
            if not any(v):
                continue
            if self.kind != "box":
                raise CaseError(f"{key} = {v!r} needs domain.kind = 'box' (the pile "
                                f"channel's walls are the bed and the pile)")
            if face[0] in axes:
                raise CaseError(f"{key} = {v!r} moves a face that domain.periodic = "
                                f"{axes!r} joins to its opposite: a cyclic face is no wall")
            k = AXES.index(face[0])
            if v[k] != 0.0:
                raise CaseError(f"{key}[{k}] = {v[k]!r} m/s would move the wall through the "
                                f"fluid: a wall moves along itself only (0 normal to it)")
        if axes and self.kind != "box":
            raise CaseError(f"{section}.periodic = {axes!r} needs domain.kind = 'box'")
        for face in self.slip_face_list:
            key = f"{section}.slip_faces = {self.slip_faces!r}"
            if face not in self.wall_velocities:
                raise CaseError(f"{key}: {face!r} is no face of the box; allowed: xmin, "
                                f"xmax, ymin, ymax, zmin, zmax")
            if self.kind != "box":
                raise CaseError(f"{key} needs domain.kind = 'box' (the pile channel's top "
                                f"is a slip lid already)")
            if face[0] in axes:
                raise CaseError(f"{key}: {face} is joined to its opposite by "
                                f"domain.periodic = {axes!r}; a cyclic face is no wall")
            if any(self.wall_velocities[face]):
                raise CaseError(f"{key}: {face} also moves (domain.wall_velocity_{face}_m_s); "
                                f"a face is a slip wall or a moving wall, not both")

    @property
    def slip_face_list(self) -> list:
        """The slip faces' names, in the order given."""
        return self.slip_faces.replace(",", " ").split()

    @property
    def wall_velocities(self) -> dict:
        """{face: velocity} for xmin, xmax, ymin, ymax, zmin, zmax."""
        return {f"{a}{e}": getattr(self, f"wall_velocity_{a}{e}_m_s")
                for a in AXES for e in ("min", "max")}

    @property
    def wall_speed_m_s(self) -> float:
        """The fastest wall's speed (0 for a still box)."""
        return max(sum(c * c for c in v) ** 0.5 for v in self.wall_velocities.values())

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
    """The pile and its O-grid (domain.kind = 'pile_channel'); see scour/case/pile_mesh.py."""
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
    shape: str = si("", "circle", choices=("circle", "square"),
                    doc="the pile's cross-section: a circle of diameter D, or a square pier "
                        "of side D with its faces normal to the flow (x) and to y")
    count: int = si("1", 1, lo=1, hi=2,
                    doc="piles on the centreline: 1, or 2 in tandem (the second "
                        "pile.spacing_m behind the first, same shape and mesh)")
    spacing_m: float = si("m", 0.0, lo=0.0, hi=1.0e4,
                          doc="pile.count = 2: centre-to-centre distance along x of the "
                              "second pile behind the first (at pile.x_m); 0 for one pile")
    n_between: int = si("1", 8, lo=2, hi=100000,
                        doc="pile.count = 2: x cells between the two O-grid squares (half "
                            "graded from each square towards the middle)")


@dataclass(frozen=True)
class Flow(Section):
    """The current driving a channel case (domain.kind = 'pile_channel')."""
    mean_velocity_m_s: float = si("m/s", 0.0, lo=0.0, hi=100.0,
                                  doc="depth-averaged inflow velocity V (log-law profile "
                                      "over a smooth bed, scour/foam/inflow_profile.py)")
    average_start_s: float = si("s", 0.0, lo=0.0, hi=1.0e5,
                                doc="time-averaging (UMean, bed shear) starts here")
    body_force_m_s2: list = si("m/s2", [0.0, 0.0, 0.0], lo=-100.0, hi=100.0,
                               doc="a uniform body force on the fluid per unit mass: "
                                   "the slope's share of gravity driving a box channel "
                                   "periodic along it (domain.periodic); the fluid's p "
                                   "has no hydrostatic part, so this is all the gravity "
                                   "it feels")
    # what the user means to simulate: a stated regime the far-field Shields number
    # contradicts is refused (scour/case/checks.py), so a bed that moves from the start
    # is not mistaken for clear-water scour
    regime: str = si("", "", choices=("", "clear_water", "live_bed"),
                     doc="the sediment regime the case is meant to be in: 'clear_water' "
                         "(far-field Shields number below critical, refused otherwise), "
                         "'live_bed' (above it, refused otherwise), '' (not stated)")
    initial_crossflow_m_s: float = si("m/s", 0.0, lo=-10.0, hi=10.0,
                                      doc="a uniform transverse velocity in the initial "
                                          "field: breaks the exact symmetry of mesh and "
                                          "inflow, so the wake can start shedding")


SCENES = ("none", "single_sphere", "floor_layer", "leaving_grain", "sand_bed", "periodic_bed")


@dataclass(frozen=True)
class Scene(Section):
    kind: str = si("", "single_sphere", choices=SCENES,
                   doc="what the YADE script builds: nothing (a fluid-only run: no YADE, "
                       "no coupling), one sphere, a layer of grains on the floor, one "
                       "grain launched out of the fluid box, a deposited sand bed "
                       "around the pile (pile_channel), or a flat deposited bed over a "
                       "box periodic in x and y (no pile: the bedload channel)")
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
                                doc="sand_bed, periodic_bed: initial bed surface above the "
                                    "floor z = 0")
    bed_x_range_m: list = si("m", [0.0, 0.0], lo=0.0, hi=1.0e4,
                             doc="sand_bed: the bed's extent along the channel [x0, x1] "
                                 "(full width)")
    frozen_depth_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                               doc="sand_bed: grains deeper than this below the bed surface "
                                   "are frozen: not integrated, no contacts among them, still "
                                   "seen by the fluid; they wake when the local surface comes "
                                   "this close (yade_scripts/freezing.py; 0: none frozen)")
    fixed_base_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                             doc="sand_bed, periodic_bed: grains whose centre is below this "
                                 "height above "
                                 "the floor are fixed for the whole run: a rough base standing "
                                 "for the sand under the modelled bed (on the smooth floor a "
                                 "thin bed slides as a sheet, docs/scour.md); still seen by the "
                                 "fluid, never woken (0: none)")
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
    sleep_exclusion_wake_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                                       doc="sand_bed: nor does any grain sleep in the pile's "
                                           "wake: downstream of the axis up to this distance, "
                                           "within sleep_exclusion_radius_m of the centreline "
                                           "(0: the circle alone)")
    sleep_exclusion_depth_m: float = si("m", 0.0, lo=0.0, hi=100.0,
                                        doc="sand_bed: within the circle and the wake band, "
                                            "a grain deeper than this below the lowest "
                                            "local surface around it (columns of 2 d50) may "
                                            "sleep after all, and wakes when a grain next "
                                            "to it moves or the surface comes down to "
                                            "within this depth (0: none sleeps there). "
                                            "Measured to spoil the hole on "
                                            "scour-paper-medium: the bed near the pile "
                                            "creeps through its depth (docs/scour.md); "
                                            "0 in every shipped case")
    sleep_at_release: bool = si("", False,
                                doc="sand_bed: at the end of the spin-up every grain outside "
                                    "sleep_exclusion_radius_m starts asleep (the settled bed is "
                                    "at rest) and wakes by the sleep rules; without it the whole "
                                    "bed is integrated until it has fallen asleep "
                                    "(needs sleep_move_d50 > 0)")
    sleep_delay_s: float = si("s", 0.0, lo=0.0, hi=1.0e4,
                              doc="sand_bed, with sleep_at_release: the bed falls asleep this "
                                  "long after the release, not at it; meanwhile every grain "
                                  "above the frozen layer is integrated, so the released bed "
                                  "can yield to the flow's load first (docs/scour.md)")
    seed: int = si("1", 1, lo=0, hi=2 ** 31 - 1, doc="random seed of the deposited bed")
    bed_tile_m: list = si("m", [0.0, 0.0], lo=0.0, hi=1.0e4,
                          doc="sand_bed: deposit one [Lx, Ly] tile (no pile) and repeat it over "
                              "the bed, cutting the pile out, instead of depositing the whole "
                              "bed ([0, 0]: whole bed). For beds too large to deposit here; "
                              "the tile is deposited periodic in x and y, so its copies join "
                              "without a seam")
    bed_contact_time_s: float = si("s", 0.0, lo=0.0, hi=1.0,
                                   doc="sand_bed, with bed_relax: the contact time the bed is "
                                       "deposited (and its cut faces settled) with, if not "
                                       "grains.contact_time_s (0: the grains'). The packing "
                                       "does not depend on the stiffness while overlaps stay "
                                       "well under 1 % of d50 (docs/sand-bed.md), so runs "
                                       "that differ in contact time share one deposition: "
                                       "the same grains")
    bed_relax: bool = si("", False,
                         doc="sand_bed: the deposited bed is settled again, whole, under the "
                             "submerged weight with the grains' contact time before it is "
                             "cached: the bed is at rest under the run's contact law when it "
                             "is released, instead of consolidating then (docs/sand-bed.md)")
    bed_cut_settle_d50: float = si("1", 0.0, lo=0.0, hi=50.0,
                                   doc="sand_bed, with bed_tile_m: the grains within this "
                                       "many d50 of a cut face (side walls, bed ends, pile) "
                                       "settle against it under the submerged weight, in the "
                                       "tiled bed 1 d50 thicker, then trimmed to "
                                       "bed_thickness_m: the released bed does not slump into "
                                       "the cut's voids, and its faces start level (0: off)")
    spinup_time_s: float = si("s", 0.0, lo=0.0, hi=1.0e4,
                              doc="sand_bed, periodic_bed: coupled time with the grains held "
                                  "fixed, so the "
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
                            doc="unsteady history force with Mei & Adrian's (1992) finite-Re "
                                "kernel; needs undisturbed_correction = 'history'")
    wall_lubrication_range: float = si("1", 0.0, lo=0.0, hi=10.0,
                                       doc="lubrication force of a grain closing on a wall "
                                           "within this many diameters; 0 switches it off")
    wall_lubrication_model: str = si("", "Brenner", choices=("Brenner",),
                                     doc="excess normal drag near a wall: 'Brenner' the full "
                                         "normal-approach factor (Bevan & Prieve 2000 fit), "
                                         "relative to its value at the range")
    wall_tangential: str = si("", "none", choices=("none", "Faxen"),
                              doc="excess drag on the motion along the nearest wall within "
                                  "the lubrication range: 'Faxen' (Faxen's series, Goldman, "
                                  "Cox & Brenner's log near contact), relative to its value "
                                  "at the range; 'none' leaves it to the mesh")
    history_length: int = si("1", 4000, lo=1, hi=10000000,
                             doc="exchanges of force history kept per grain ('history')")
    history_exact_blocks: int = si("1", 32, lo=1, hi=10000000,
                                   doc="the history's blocks of each length before two "
                                       "merge (older exchanges are summed in longer "
                                       "blocks: O(log N) per exchange); above "
                                       "history_length every exchange stays apart (exact)")
    rotational_drag: bool = si("", True, doc="Stokes torque pi mu d^3 (omega_f - omega_p)")
    near_bed_profile: str = si("", "none", choices=("none", "logLaw"),
                               doc="the fluid velocity a bed grain samples below the first "
                                   "clear-fluid cell above it: the resolved one ('none'), "
                                   "or the rough-bed log law (u*/kappa) ln((z - z_d)/z0) "
                                   "from the local bed surface, u* from the k of that "
                                   "cell (kOmegaSST only); the cells of about a grain "
                                   "cannot resolve the rise of the velocity through the "
                                   "top grain layer (docs/validation-sediment.md)")
    near_bed_zero_plane_d50: float = si("1", 0.25, lo=0.0, hi=2.0,
                                        doc="logLaw: the log law's origin z_d this many "
                                            "grain diameters below the bed surface (where "
                                            "the fluid fraction crosses 0.7); 0.25 from "
                                            "HydroForceEngine's mean flow profile over the "
                                            "coarse bed at Shields 0.2")
    near_bed_fluctuations: bool = si("", False,
                                     doc="logLaw: add the eddies' random walk to the "
                                         "log-law grains' velocity (Ornstein-Uhlenbeck, "
                                         "variance 2k/3 and Lagrangian time 0.3 k/eps of "
                                         "the reference cell; its reaction returned to "
                                         "the fluid); seeded by scene.seed, restarted "
                                         "from zero on a resume")
    turbulence_drag_damping: float = si("1", 0.0, lo=0.0, hi=1.0,
                                        doc="C = 1 - t_mf of a sink -C 2 (K/eps) k on the "
                                            "RANS k where grains drag on the fluid (the "
                                            "fluctuations relative to grains at rest decay "
                                            "at 2 K/eps; 1: a bed at rest, 0: off). The "
                                            "closure's k otherwise enters the bed "
                                            "(docs/validation-sediment.md); needs "
                                            "drag_treatment = 'semiImplicit' and kOmegaSST")
    force_exchange: str = si("", "point", choices=("point", "gaussianSum"),
                             doc="YADE FoamCoupling isGaussianInterp False/True")
    idle_sleep_fraction: float = si("1", 0.0, lo=0.0, hi=0.99,
                                    doc="the fluid ranks sleep this part of their expected "
                                        "wait for YADE's DEM steps (the smallest of the "
                                        "last 3 waits) before the blocking count "
                                        "broadcast, instead of busy-polling in it: frees "
                                        "the core, changes only timing (0: off, always "
                                        "spin)")
    yade_idle_sleep_fraction: float = si("1", 0.0, lo=0.0, hi=0.99,
                                         doc="YADE sleeps this part of its expected wait "
                                             "for the fluid (the smallest of its last 3) "
                                             "before each exchange, instead of polling in "
                                             "FoamCoupling's receive: frees the core when "
                                             "the fluid step is the longer one; changes "
                                             "only timing (0: off)")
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
    checkpoint_in_background: bool = si(
        "", True, doc="a forked copy of the YADE process saves each checkpoint while the "
                      "run goes on (copy-on-write: up to about half YADE's memory more "
                      "while it saves); false: the run waits for the save. Set false "
                      "where fork is unsafe beside MPI (InfiniBand across nodes)")
    max_grains: int = si("1", 2000000, lo=1, hi=10 ** 9,
                         doc="refuse a sand bed needing more grains (a guard against an "
                             "unintended full-scale run)")
    cfl_max: float = si("1", 0.5, lo=0.0, hi=1.0, lo_open=True,
                        doc="largest Courant number the PISO scheme is run at")
    allow_unstable: bool = si("", False,
                              doc="expert: the stability refusals (DEM step, CFD step vs "
                                  "tau_p, Courant, cell/grain volume; scour/case/guards.py) only "
                                  "warn; for tests that provoke a blow-up on purpose")
    blowup_velocity_factor: float = si("1", 20.0, lo=1.0, hi=1.0e6,
                                       doc="stop the run when a grain or fluid cell is faster "
                                           "than this times the case's velocity scale "
                                           "(guards.velocity_limit_m_s)")


SECTIONS = {"fluid": Fluid, "grains": Grains, "domain": Domain, "pile": Pile, "flow": Flow,
            "scene": Scene, "coupling": Coupling, "run": Run}

