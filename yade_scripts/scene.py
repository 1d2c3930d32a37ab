# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The DEM scene of a case: materials, grains and rigid boundaries.

Grains are spring-dashpot spheres (YADE ViscElMat: contact time t_c and
restitution e set k_n and c_n per contact). With added mass switched on the
grain density is rho_p + C_m rho_f, the implicit half of the added-mass force;
the fluid side returns -C_m rho_f V g so the weight stays rho_p V g.
"""
import math
import os
import random

from yadeimport import O, ViscElMat, sphere, utils


def grain_material(case):
    g, c, f = case["grains"], case["coupling"], case["fluid"]
    rho = g["rho_kg_m3"] + c["added_mass_coefficient"] * f["rho_kg_m3"]
    mat = ViscElMat(density=rho, tc=g["contact_time_s"], en=g["restitution"],
                    et=g["restitution"], frictionAngle=math.atan(g["friction"]),
                    label="grains")
    return O.materials.append(mat)


def add_floor(case, mat):
    z0 = case["domain"]["min_m"][2]
    return O.bodies.append(utils.wall(z0, axis=2, sense=1, material=mat))


def _diameter(case, rng):
    g = case["grains"]
    s = g["diameter_spread"]
    return g["diameter_m"] * (1.0 + s * (2.0 * rng.random() - 1.0)) if s > 0 else g["diameter_m"]


def single_sphere(case, mat):
    s = case["scene"]
    b = O.bodies.append(sphere(s["centre_m"], 0.5 * case["grains"]["diameter_m"], material=mat))
    O.bodies[b].state.vel = s["velocity_m_s"]
    return [b]


def floor_layer(case, mat):
    """A lattice of grains resting on the floor: counts (nx, ny, nz), centred in x, y."""
    s, dom = case["scene"], case["domain"]
    nx, ny, nz = s["layer_counts"]
    d = case["grains"]["diameter_m"]
    pitch = d * (1.0 + s["layer_gap_over_d"])
    cx = 0.5 * (dom["min_m"][0] + dom["max_m"][0])
    cy = 0.5 * (dom["min_m"][1] + dom["max_m"][1])
    rng = random.Random(12345)
    ids = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                x = cx + (i - 0.5 * (nx - 1)) * pitch
                y = cy + (j - 0.5 * (ny - 1)) * pitch
                di = _diameter(case, rng)
                z = dom["min_m"][2] + s["lift_m"] + 0.5 * di + k * pitch
                ids.append(O.bodies.append(sphere((x, y, z), 0.5 * di, material=mat)))
    return ids


BUILDERS = {"single_sphere": single_sphere, "floor_layer": floor_layer,
            "leaving_grain": single_sphere}

BED_CACHE = os.environ.get("SCOUR_BED_CACHE",
                           os.path.join(os.path.dirname(os.path.dirname(
                               os.path.abspath(__file__))), "runs", "beds"))


def build(case, log=print):
    """Build the scene; returns the ids of the grains coupled to the fluid."""
    if case["scene"]["kind"] == "sand_bed":
        return build_sand_bed(case, log)
    if case["scene"]["kind"] == "periodic_bed":
        return build_periodic_bed(case, log)
    mat = grain_material(case)
    if case["scene"]["floor"]:
        add_floor(case, mat)
    return BUILDERS[case["scene"]["kind"]](case, mat)


def add_outlet_sill(case, mat):
    """A rigid sill at the bed's downstream end, as high as the bed: the bed cannot
    slump out of the channel, grains carried over it leave through the outlet."""
    x1 = case["scene"]["bed_x_range_m"][1]
    W = case["domain"]["max_m"][1]
    top = case["scene"]["bed_thickness_m"]
    a, b, c, d = (x1, 0, 0), (x1, W, 0), (x1, W, top), (x1, 0, top)
    return [O.bodies.append(utils.facet(v, fixed=True, material=mat))
            for v in ((a, b, c), (a, c, d))]


def build_sand_bed(case, log):
    """The deposited bed (cached by its parameters), the pile and the channel walls.
    Deposition runs in a scene of its own, so it comes first."""
    import sand_bed
    grains, info = sand_bed.load_or_deposit(case, BED_CACHE)
    log(f"sand bed: {info}")
    O.reset()
    mat = grain_material(case)
    sand_bed.add_channel_walls(case, mat)
    sand_bed.add_pile(case, mat)
    add_outlet_sill(case, mat)
    coupled, frozen = sand_bed.add_bed(case, mat, grains)
    fixed = sum(1 for i in coupled if sand_bed.is_fixed_base(case, O.bodies[i]))
    log(f"sand bed: {len(coupled) + len(frozen)} grains, {len(frozen)} of them frozen "
        f"(more than {case['scene']['frozen_depth_m']:g} m under the surface), {fixed} "
        f"fixed (the base, centres below {case['scene'].get('fixed_base_m', 0.0):g} m)")
    # frozen grains stay coupled: the fluid sees the deep bed (yade_scripts/freezing.py)
    return coupled + frozen


def build_periodic_bed(case, log):
    """A flat deposited bed over the box, in a YADE cell periodic like the fluid's box
    (x and y): a grain leaving at x = Lx comes back at x = 0, and FoamCoupling sends
    the fluid its position wrapped into the cell. The cell is twice the water depth
    high, so the wrap never moves a grain in z (YADE's cells are periodic in all three
    axes); the floor is a grid of facets (the periodic collider refuses a body wider
    than half the cell)."""
    import sand_bed
    grains, info = sand_bed.load_or_deposit(case, BED_CACHE)
    log(f"periodic bed: {info}")
    O.reset()
    lx, ly, h = (float(v) for v in case["domain"]["max_m"])
    O.periodic = True
    O.cell.setBox(lx, ly, 2.0 * h)
    mat = grain_material(case)
    sand_bed.add_periodic_floor(case, mat)
    coupled, frozen = sand_bed.add_bed(case, mat, grains)
    fixed = sum(1 for i in coupled if sand_bed.is_fixed_base(case, O.bodies[i]))
    log(f"periodic bed: {len(coupled)} grains in a {lx:g} x {ly:g} m cell, {fixed} fixed "
        f"(the base, centres below {case['scene'].get('fixed_base_m', 0.0):g} m)")
    return coupled + frozen
