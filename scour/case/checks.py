# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The cross-parameter checks of a case, all made before launch, in one place.

Each refusal names the parameters, their values and what is allowed. The stability
limits (time steps, Courant, cell/grain volume) are in guards.py; the pile mesh's own
fit checks in pile_mesh.py. YADE's side (yade_scripts/sand_bed.py) asks these same
checks, so there is one rule set per input.
"""
from __future__ import annotations

from scour.core.errors import CaseError

from .guards import enforce
from .params import allowed_range
from .sediment import check_regime


def _needs_sleep_circle(case, name: str, does: str) -> None:
    """scene.<name> (m) refines the sleep exclusion: it needs the sleep rules
    (sleep_move_d50 > 0) and the circle (sleep_exclusion_radius_m > 0) to mean anything."""
    value = getattr(case.scene, name)
    if value > 0 and not (case.scene.sleep_move_d50 > 0 and
                          case.scene.sleep_exclusion_radius_m > 0):
        raise CaseError(f"scene.{name} = {value:g} m {does}, but "
                        f"scene.sleep_move_d50 = {case.scene.sleep_move_d50:g} and "
                        f"sleep_exclusion_radius_m = {case.scene.sleep_exclusion_radius_m:g} m: "
                        f"both must be > 0, or {name} = 0")


def check(case) -> None:
    """Every cross-parameter check of a case, before anything is launched."""
    if case.fluid_only:
        _check_fluid_only(case)
        return
    _check_one_circular_pile(case)
    c, g = case.coupling, case.grains
    # First: a unit slip in the fluid shows here before it upsets the time steps.
    exp_re = case.scene.expected_Re
    if exp_re > 0 and not (0.5 < case.settling_Re / exp_re < 2.0):
        raise CaseError(
            f"the derived settling Re = {case.settling_Re:.4g} (rho_f u_T d / mu with "
            f"fluid.mu_Pa_s = {case.fluid.mu_Pa_s:g} Pa s) disagrees with "
            f"scene.expected_Re = {exp_re:g}: check the viscosity unit (mPa s vs Pa s) "
            f"and the densities; allowed: within a factor 2")
    if case.scene.kind in ("sand_bed", "periodic_bed"):   # geometry, grains before the steps
        check_bed(case)
    elif case.scene.sleep_move_d50 > 0:
        raise CaseError(f"scene.sleep_move_d50 = {case.scene.sleep_move_d50:g} puts resting "
                        f"grains of a sand bed to sleep, but scene.kind = "
                        f"'{case.scene.kind}': allowed 0 here")
    if case.scene.frozen_exclusion_radius_m > 0 and case.scene.frozen_depth_m <= 0:
        raise CaseError(f"scene.frozen_exclusion_radius_m = "
                        f"{case.scene.frozen_exclusion_radius_m:g} m keeps grains near the "
                        f"pile from freezing, but scene.frozen_depth_m = 0 freezes none: "
                        f"set scene.frozen_depth_m or frozen_exclusion_radius_m = 0")
    if case.scene.sleep_delay_s > 0 and not case.scene.sleep_at_release:
        raise CaseError(f"scene.sleep_delay_s = {case.scene.sleep_delay_s:g} s delays the "
                        f"bed's sleep at the release, but scene.sleep_at_release = false: set "
                        f"sleep_at_release = true or sleep_delay_s = 0")
    _needs_sleep_circle(case, "sleep_exclusion_wake_m",
                        "keeps a band behind the pile awake, as wide as the sleep circle")
    _needs_sleep_circle(case, "sleep_exclusion_depth_m", "lets deep grains sleep near the pile")
    if case.scene.sleep_at_release and case.scene.sleep_move_d50 <= 0:
        raise CaseError("scene.sleep_at_release = true puts the bed to sleep at the release, "
                        "but scene.sleep_move_d50 = 0 has no sleep rules to wake it by: set "
                        "scene.sleep_move_d50 in (0, 0.1] or sleep_at_release = false")
    if case.scene.sleep_wake_force > 0 and case.scene.sleep_move_d50 <= 0:
        raise CaseError(f"scene.sleep_wake_force = {case.scene.sleep_wake_force:g} wakes "
                        f"sleeping grains, but scene.sleep_move_d50 = 0 puts none to sleep: "
                        f"set scene.sleep_move_d50 in (0, 0.1] or sleep_wake_force = 0")
    enforce(case, ("dem_step", "relaxation_time", "rotational_drag"))
    _check_channel(case)
    check_regime(case)
    enforce(case, ("cfl", "cell_grain"))
    if c.velocity_sampling == "kernel" and c.void_fraction != "kernel":
        raise CaseError("coupling.velocity_sampling = 'kernel' needs coupling.void_fraction = 'kernel'")
    if c.undisturbed_correction != "none" and c.velocity_sampling != "kernel":
        raise CaseError(f"coupling.undisturbed_correction = {c.undisturbed_correction!r} "
                        f"needs coupling.velocity_sampling = 'kernel'")
    if c.history_force != "none" and c.undisturbed_correction != "history":
        raise CaseError(f"coupling.history_force = {c.history_force!r} needs "
                        f"coupling.undisturbed_correction = 'history' (the undisturbed slip)")
    if c.turbulence_drag_damping > 0 and (c.drag_treatment != "semiImplicit"
                                          or case.fluid.turbulence != "kOmegaSST"):
        raise CaseError(f"coupling.turbulence_drag_damping = {c.turbulence_drag_damping:g} "
                        f"damps the RANS k with the implicit drag coefficient: it needs "
                        f"coupling.drag_treatment = 'semiImplicit' (is "
                        f"{c.drag_treatment!r}) and fluid.turbulence = 'kOmegaSST' (is "
                        f"{case.fluid.turbulence!r}), or 0 (off)")
    if c.near_bed_profile != "none" and case.fluid.turbulence != "kOmegaSST":
        raise CaseError(f"coupling.near_bed_profile = {c.near_bed_profile!r} takes the log "
                        f"law's u* from the RANS k: it needs fluid.turbulence = 'kOmegaSST' "
                        f"(is {case.fluid.turbulence!r}), or 'none'")
    if c.near_bed_fluctuations and c.near_bed_profile == "none":
        raise CaseError("coupling.near_bed_fluctuations = true walks the log-law grains' "
                        "velocity: it needs coupling.near_bed_profile = 'logLaw'")
    if c.wall_tangential != "none" and c.wall_lubrication_range <= 0:
        raise CaseError(f"coupling.wall_tangential = {c.wall_tangential!r} acts within "
                        f"coupling.wall_lubrication_range, which is 0 (off): give it a "
                        f"range in diameters, e.g. 5")
    if c.terminate_signal == "ten" and case.n_grains == 10:
        raise CaseError("exactly 10 coupled grains reads as 'terminate' in YADE 2023.02a's "
                        "killMPI() protocol: use coupling.terminate_signal = 'negative' or "
                        "another grain count")
    if case.scene.kind in ("single_sphere", "leaving_grain"):
        if not case.domain.contains(case.scene.centre_m, 0.5 * g.diameter_m * 0.999) \
                and case.scene.kind == "single_sphere":
            raise CaseError(f"scene.centre_m = {case.scene.centre_m} puts the sphere outside "
                            f"the fluid box {case.domain.min_m}..{case.domain.max_m}")
    _check_write_interval(case)


def check_bed(case) -> None:
    """The deposited bed of a sand_bed or periodic_bed scene (YADE's sand_bed.py asks
    here, so both sides refuse the same beds)."""
    s = case.scene
    if s.bed_relax and s.kind == "periodic_bed":
        raise CaseError("scene.bed_relax = true relaxes a deposited channel bed; scene.kind = "
                        "'periodic_bed' deposits and relaxes its bed its own way: set false, "
                        "or scene.kind = 'sand_bed'")
    if s.bed_contact_time_s not in (0.0, case.grains.contact_time_s) and not s.bed_relax:
        raise CaseError(f"scene.bed_contact_time_s = {s.bed_contact_time_s:g} s deposits the "
                        f"bed with other contacts than grains.contact_time_s = "
                        f"{case.grains.contact_time_s:g} s, and scene.bed_relax = false would "
                        f"release it with their overlaps: set scene.bed_relax = true, or 0")
    (check_periodic_bed if case.scene.kind == "periodic_bed" else check_sand_bed)(case)


def check_periodic_bed(case) -> None:
    """A flat bed over a box periodic in x and y under a slip lid: the bedload channel
    (scour validate bedload). Its Shields number comes from flow.body_force_m_s2 along
    x (scour/case/sediment.py), so the box must be the open channel that formula is."""
    s, g, d = case.scene, case.grains, case.domain
    if d.kind != "box" or sorted(d.periodic) != ["x", "y"]:
        raise CaseError(f"scene.kind = 'periodic_bed' needs domain.kind = 'box' with "
                        f"domain.periodic = 'xy' (got {d.kind!r}, {d.periodic!r}): the bed "
                        f"repeats along and across the flow")
    if any(v != 0.0 for v in d.min_m):
        raise CaseError(f"domain.min_m = {d.min_m}: a periodic bed's box starts at [0, 0, 0] "
                        f"(the YADE cell's origin)")
    if "zmax" not in d.slip_face_list:
        raise CaseError(f"domain.slip_faces = {d.slip_faces!r}: a periodic bed needs "
                        f"'zmax' there, the free surface as a shear-free lid (its bed shear "
                        f"is the body force times the water column only then)")
    bf = case.flow.body_force_m_s2
    if bf[1] != 0.0 or bf[2] != 0.0 or bf[0] < 0.0:
        raise CaseError(f"flow.body_force_m_s2 = {bf}: a periodic bed is driven along +x "
                        f"only, by a slope no bed of grains can balance otherwise (a "
                        f"vertical part is a hydrostatic pressure, a transverse one turns the "
                        f"flow off the bed's axes); allowed [g_b, 0, 0] with g_b >= 0")
    for k, axis in ((0, "x"), (1, "y")):
        L = d.max_m[k]
        if L < 10 * g.diameter_m * (1 - 1e-9):
            raise CaseError(f"domain.max_m[{k}] = {L:g} m: a periodic bed is at least 10 d50 "
                            f"= {10 * g.diameter_m:g} m long in {axis} (a grain meets its own "
                            f"image otherwise); allowed >= {10 * g.diameter_m:g} m")
    if s.frozen_depth_m > 0:
        raise CaseError(f"scene.frozen_depth_m = {s.frozen_depth_m:g} m: a periodic bed is "
                        f"not frozen (every grain may move; use scene.fixed_base_m for a "
                        f"rough base); allowed 0")
    _check_bed_layers(case)


def check_sand_bed(case) -> None:
    """A sand bed that can be deposited and run (YADE's sand_bed.py asks here too)."""
    s, g, d = case.scene, case.grains, case.domain
    if d.kind != "pile_channel":
        raise CaseError("scene.kind = 'sand_bed' needs domain.kind = 'pile_channel'")
    _check_bed_layers(case)
    x0, x1 = s.bed_x_range_m
    if not (0.0 <= x0 < x1 <= d.max_m[0]):
        raise CaseError(f"scene.bed_x_range_m = {s.bed_x_range_m} m must satisfy "
                        f"0 <= x0 < x1 <= domain.max_m[0] = {d.max_m[0]:g} m")
    R = 0.5 * case.pile.diameter_m
    if not (x0 + R + 2 * g.diameter_m <= case.pile.x_m <= x1 - R - 2 * g.diameter_m):
        fit = allowed_range(x0 + R + 2 * g.diameter_m, x1 - R - 2 * g.diameter_m, "m",
                            empty=f"the bed is shorter than the pile plus 2 d50 on each side "
                                  f"(pile.diameter_m + 4 d50 = "
                                  f"{case.pile.diameter_m + 4 * g.diameter_m:.4g} m): a longer "
                                  f"bed or a smaller pile")
        raise CaseError(f"pile.x_m = {case.pile.x_m:g} m puts the pile outside the bed "
                        f"scene.bed_x_range_m = {s.bed_x_range_m} m: {fit}")
    if not case.pile.diameter_m + 2 * g.diameter_m < d.max_m[1] - d.min_m[1]:
        W = d.max_m[1] - d.min_m[1]
        fit = (f"allowed below {W - 2 * g.diameter_m:.4g} m (2 d50 of bed beside it)"
               if W - 2 * g.diameter_m > 0 else
               f"no pile fits: the channel is not wider than 2 d50 = {2 * g.diameter_m:.4g} m")
        raise CaseError(f"pile.diameter_m = {case.pile.diameter_m:g} m leaves no room for "
                        f"grains across the channel width domain.max_m[1] = {W:g} m: {fit}")
    if not s.frozen_depth_m < s.bed_thickness_m and s.frozen_depth_m != 0:
        raise CaseError(f"scene.frozen_depth_m = {s.frozen_depth_m:g} m must be below "
                        f"scene.bed_thickness_m = {s.bed_thickness_m:g} m")
    if 0 < s.frozen_depth_m < 2 * g.diameter_m:
        deep = allowed_range(2 * g.diameter_m, s.bed_thickness_m, "m", "g", hi_open=True,
                             empty="the bed is not thicker than 2 d50")
        raise CaseError(f"scene.frozen_depth_m = {s.frozen_depth_m:g} m freezes grains within "
                        f"2 d50 of the surface: allowed 0, or {deep.replace('allowed ', '')}")
    tile = s.bed_tile_m
    if len(tile) != 2 or (any(tile) and not all(t >= 10 * g.diameter_m for t in tile)):
        raise CaseError(f"scene.bed_tile_m = {tile} m: two lengths [Lx, Ly], each at least "
                        f"10 d50 = {10 * g.diameter_m:g} m, or [0, 0] for no tiling")
    if s.bed_cut_settle_d50 > 0 and not any(tile):
        raise CaseError(f"scene.bed_cut_settle_d50 = {s.bed_cut_settle_d50:g} settles a tiled "
                        f"bed's cut faces, and scene.bed_tile_m = {tile} m tiles nothing (a "
                        f"bed deposited whole rests against its walls): set bed_tile_m or 0")


def _check_bed_layers(case) -> None:
    """What every deposited bed needs: grains that sink, at least 3 layers under the
    water, a free bed above the fixed base, no finer than the sand, not too many."""
    s, g, d = case.scene, case.grains, case.domain
    if not g.rho_kg_m3 > case.fluid.rho_kg_m3:
        raise CaseError(f"grains.rho_kg_m3 = {g.rho_kg_m3:g} kg/m3 is not above "
                        f"fluid.rho_kg_m3 = {case.fluid.rho_kg_m3:g} kg/m3: such grains "
                        f"float, no bed can be deposited (allowed: rho_grains > rho_fluid)")
    thick = allowed_range(3 * g.diameter_m, 0.8 * d.max_m[2], "m", "g", hi_open=True,
                          empty=f"3 grain layers (3 d50) must stay below 80 % of "
                                f"domain.max_m[2] = {d.max_m[2]:g} m: smaller grains or a "
                                f"deeper channel")
    if s.bed_thickness_m < 3 * g.diameter_m * (1 - 1e-9):
        raise CaseError(f"scene.bed_thickness_m = {s.bed_thickness_m:g} m is thinner than "
                        f"3 grain layers (3 d50 = {3 * g.diameter_m:g} m): {thick}")
    if s.bed_thickness_m >= 0.8 * d.max_m[2]:
        raise CaseError(f"scene.bed_thickness_m = {s.bed_thickness_m:g} m leaves under "
                        f"20 % of domain.max_m[2] = {d.max_m[2]:g} m for the water above: "
                        f"{thick}")
    if not s.fixed_base_m < s.bed_thickness_m - 2 * g.diameter_m and s.fixed_base_m != 0:
        fit = allowed_range(0.0, s.bed_thickness_m - 2 * g.diameter_m, "m", "g", hi_open=True,
                            empty="the bed is not thicker than 2 d50")
        raise CaseError(f"scene.fixed_base_m = {s.fixed_base_m:g} m leaves less than 2 d50 of "
                        f"free bed under scene.bed_thickness_m = {s.bed_thickness_m:g} m: {fit}")
    if g.real_d50_m > 0 and g.diameter_m < g.real_d50_m:
        raise CaseError(f"grains.diameter_m = {g.diameter_m:g} m is smaller than the sand it "
                        f"stands for (grains.real_d50_m = {g.real_d50_m:g} m): "
                        f"coarse-graining allows d50 >= real_d50_m")
    n = case.bed_grain_estimate
    if n > case.run.max_grains:
        raise CaseError(f"the bed needs about {n} grains of grains.diameter_m = "
                        f"{g.diameter_m:g} m, above run.max_grains = {case.run.max_grains}: "
                        f"coarse-grain (larger grains.diameter_m) or raise run.max_grains")


def _check_channel(case) -> None:
    d = case.domain
    if any(case.flow.body_force_m_s2) and d.kind != "box":
        raise CaseError(f"flow.body_force_m_s2 = {case.flow.body_force_m_s2} drives a box "
                        f"channel, but domain.kind = {d.kind!r} (its inlet sets the flow): "
                        f"use domain.kind = 'box' with domain.periodic, or [0, 0, 0]")
    if d.kind != "pile_channel":
        if case.flow.mean_velocity_m_s > 0:
            raise CaseError(f"flow.mean_velocity_m_s = {case.flow.mean_velocity_m_s:g} m/s "
                            f"needs domain.kind = 'pile_channel' (a box has no inlet)")
        return
    if any(v != 0.0 for v in d.min_m):
        raise CaseError(f"domain.min_m = {d.min_m}: a pile channel starts at [0, 0, 0] "
                        f"(inlet x = 0, side y = 0, bed z = 0)")
    if not case.flow.mean_velocity_m_s > 0:
        raise CaseError("flow.mean_velocity_m_s = 0: a pile channel needs a current, "
                        "allowed range (0, 100] m/s")
    case.pile_mesh()   # the mesh's own range and fit checks, with numbers


def _check_one_circular_pile(case) -> None:
    """A square pier and tandem piles are meshed for the fluid (scour fluid-case, a
    user's script through scour yade), but scour run's own grain side (the pile's
    facets, the bed deposited around it, freezing and sleep circles in
    yade_scripts/) and the bed measures (postproc/bed/) know one circular pile."""
    p = case.pile
    if case.domain.kind != "pile_channel" or (p.shape == "circle" and p.count == 1):
        return
    key, value = ("pile.shape", repr(p.shape)) if p.shape != "circle" else ("pile.count", p.count)
    raise CaseError(f"{key} = {value} with scene.kind = {case.scene.kind!r}: scour run's "
                    f"grains and bed measures know one circular pile only (allowed here: "
                    f"pile.shape = 'circle', pile.count = 1); for a square pier or two piles "
                    f"write the fluid with scour fluid-case and couple your own YADE script "
                    f"with scour yade (docs/user-scripts.md)")


def _check_fluid_only(case) -> None:
    _check_channel(case)
    enforce(case, ("cfl",))
    _check_write_interval(case)




def _check_write_interval(case) -> None:
    dt = case.coupling.dt_fluid_s
    if case.run.write_interval_s < dt:
        raise CaseError(f"run.write_interval_s = {case.run.write_interval_s:g} s is below "
                        f"coupling.dt_fluid_s = {dt:g} s")
