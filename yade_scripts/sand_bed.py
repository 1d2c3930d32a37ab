# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The sand bed of a scour case: deposit it once under gravity, cache it, add it to a scene.

The bed fills the channel's width (y in [0, W]) over scene.bed_x_range_m = [x0, x1]
from the floor z = 0 up to scene.bed_thickness_m, around the pile (axis at
(pile.x_m, W/2), diameter pile.diameter_m).

Deposition (``deposit``) is a preparation job, not the physics run:
- it runs in a scene of its own (O.addScene), so the caller's scene, materials and
  O.dt are left as they were;
- walls at z = 0, y = 0, y = W, x = x0, x = x1 and the pile as fixed facets (a
  polygon circumscribing the circle, so no grain gets inside radius D/2 but for
  its contact overlap; faces within 0.02 d50 of the circle);
- a loose random cloud (SpherePack.makeCloud, uniform radii d50/2 (1 +- spread),
  seeded with scene.seed) with enough grains for T + 1 d50 at packing
  PACKING_MAX = 0.68 (a poured bed reaches 0.57 with friction 0.5, 0.59 with 0.1:
  measured; the margin covers thin beds of coarse grains), minus the grains that
  would overlap the pile;
- under the full gravity run.gravity_m_s2 (a dry fall, for speed), with the case's
  grains (density, contact time, restitution, friction: ViscElMat) and Cundall's
  local damping 0.3 (NewtonIntegrator.damping; deposition only); once settled, the
  gravity is scaled to the submerged weight, (rho_p - rho_f)/rho_p, and the bed
  settles again: in the run the contacts carry the submerged weight only, and the
  soft contacts' dry overlaps would otherwise spring back after the release;
- DEM step dt = 0.3 * 2/omega_n, omega_n = sqrt(pi^2 + ln^2 e)/t_c, the same rule
  as scour/case/ dem_critical_step_s;
- settled when, checked every CHECK_STEPS steps after the cloud's fall time,
  utils.unbalancedForce() < UNBALANCED_TOL (0.01) and the RMS grain speed is below
  SPEED_TOL * sqrt(g d50) (1 %: kinetic energy < 1e-4 m g d50 / 2 per grain) and
  at most FAST_FRACTION (0.1 %) of the grains are faster than SPEED_MAX_TOL *
  sqrt(g d50) (10 %): rattlers in cages and grains rolling on the surface keep
  moving long after the bed is still (restitution 0.98, friction 0.1, 20k grains:
  the fastest still at 0.25-0.3 sqrt(g d50) 0.05 s after the rest had settled);
- then every grain whose top (z + r) is above T is removed and the bed settles
  again (same criterion), so the top is flat at T within a grain.

Tiling (scene.bed_tile_m = [Lx, Ly], for beds too large to deposit here in one
piece): one Lx x Ly tile is deposited as above, without the pile, in a YADE cell
periodic in x and y (the floor a grid of facets: the periodic collider refuses a
body wider than half the cell, and an infinite wall hangs it), then repeated over
the bed. Copies of a periodic packing join as the packing continues across its
cell faces: the seams are invisible (docs/sand-bed.md has the measured strips).
Grains of the copies that stick out of the bed (x0, x1, y = 0, W) or overlap the
pile circle are dropped.
With scene.bed_cut_settle_d50 > 0 the grains that near a cut face then settle
against it (settle_cut_faces): the drop leaves a void up to a grain wide there. The
bed as assembled keeps its own cache entry, so another band reuses its deposition.

The deposited bed depends only on the parameters in ``bed_parameters`` (their
hash is ``bed_key``); ``load_or_deposit`` reuses <cache_dir>/bed-<key>.csv.

Freezing (``add_bed``): grains whose top is more than scene.frozen_depth_m below
the nominal bed top T are made non-dynamic (Body.dynamic = False: NewtonIntegrator
skips them) and get the group mask 1 | STATIC_MASK, like the walls and the pile of
add_channel_walls/add_pile; with ``exclude_frozen_pairs(collider)`` the collider
never creates contacts among these static bodies, which is what saves the time
(docs/sand-bed.md: dynamic = False or blockedDOFs alone leave every frozen-frozen
contact in the collider and the interaction loop). frozen_depth_m <= 0 freezes
nothing.

Wall time: the deposition is a few thousand DEM steps of the whole cloud
(docs/sand-bed.md has the measurements).
"""
import contextlib
import hashlib
import json
import math
import os
import sys
import time

try:
    from yadeimport import (O, ViscElMat, sphere, utils, ForceResetter, InsertionSortCollider,
                            Bo1_Sphere_Aabb, Bo1_Wall_Aabb, Bo1_Facet_Aabb, InteractionLoop,
                            Ig2_Sphere_Sphere_ScGeom, Ig2_Wall_Sphere_ScGeom,
                            Ig2_Facet_Sphere_ScGeom, Ip2_ViscElMat_ViscElMat_ViscElPhys,
                            Law2_ScGeom_ViscElPhys_Basic, NewtonIntegrator)
    from yade import pack
except ImportError:  # no YADE: bed_key, check, surface and the cache files still work
    O = None

from scour.case import CaseError, from_dict
from scour.case.checks import check_bed

# Bump when the deposition procedure changes what it produces: old caches miss.
# 2: settled = at most 0.1 % fast grains (1 required none: rattlers could hang it).
# 3: PACKING_MAX 0.62 -> 0.68 (more grains deposited, then trimmed).
# 4: relaxed under the submerged weight before the trim (was dry weight throughout:
#    the soft contacts' overlaps then sprang back in the run, the far-field bed rose
#    0.85 mm in the demo's first 0.5 s and the frozen lower bed could not follow).
ALGORITHM = 4

DAMPING = 0.3            # Cundall local damping, deposition only
PACKING_MAX = 0.68       # grains for T + TRIM_MARGIN are counted at this packing
TRIM_MARGIN_D50 = 1.0    # deposit this much above T, then trim
CLOUD_PACKING = 0.2      # makeCloud's loose cloud (0.3 already fails to place them all)
CHECK_STEPS = 200        # settling check interval
UNBALANCED_TOL = 0.01    # utils.unbalancedForce()
SPEED_TOL = 0.01         # RMS grain speed over sqrt(g d50)
SPEED_MAX_TOL = 0.1      # a 'fast' grain: speed over sqrt(g d50) above this
FAST_FRACTION = 1e-3     # at most this share of the grains may be fast
RELAX_CONTACT_TIMES = 20  # a relaxed bed settles at least this many of its contact times
PILE_MAX_DEVIATION_D50 = 0.02   # facet polygon vs circle, in d50
STATIC_MASK = 2          # group-mask bit of bodies that never move: frozen grains, walls, pile
# group-mask bit of the grains a freezer lets move: the integrator's mask, so that
# NewtonIntegrator skips static bodies outright (it integrates a non-dynamic body
# kinematically otherwise: 0.1 s per step for 3.5e5 static grains, measured)
MOVING_MASK = 4
# How a tiled bed's tile is deposited, part of the key of tiled beds only. 'periodic':
# in a cell periodic in x and y (the first tiled beds, deposited between walls, had a
# looser wall-flat plane at every seam; they are not reused).
TILING = "periodic"
FLOOR_FACETS_PER_SIDE = 3   # periodic floor: facets a third of the cell (< half: collider)
# scene.bed_cut_settle_d50 settles the grains near a tiled bed's cut faces held by a
# fixed shell this thick behind them (d50): about two grain layers of the bulk, so that
# no settling grain leans on a void where the scene ends
CUT_SHELL_D50 = 3.0
# ... and it settles a bed this much thicker than scene.bed_thickness_m (d50), trimmed
# to it after: a face's grains fall up to 0.43 d50 into the voids the cut left
# (scour-paper-medium, docs/scour.md), so the trim still finds grains above the
# thickness there and the bed starts flat at its faces as elsewhere
CUT_HEADROOM_D50 = 1.0


class BedError(RuntimeError):
    """The deposition did not produce a usable bed (e.g. it did not settle)."""


def log(msg):
    print(f"[sand_bed] {msg}", flush=True)


# ---------------------------------------------------------------- parameters, key
def _bed(case):
    s = case["scene"]
    x0, x1 = (float(v) for v in s["bed_x_range_m"])
    return float(s["bed_thickness_m"]), x0, x1


def _width(case):
    return float(case["domain"]["max_m"][1]) - float(case["domain"]["min_m"][1])


def one_circular_pile(case):
    """Refuse a square pier or tandem piles in one line: this bed, its pile facets and
    its freezing and sleep circles are laid out around one circular pile (the case
    checks refuse them first; this guards a hand-edited case.json)."""
    p = case["pile"]
    shape, count = p.get("shape", "circle"), p.get("count", 1)
    if shape != "circle" or count != 1:
        raise CaseError(f"pile.shape = {shape!r}, pile.count = {count}: the sand bed "
                        f"(yade_scripts/sand_bed.py) is laid out around one circular pile; "
                        f"allowed: pile.shape = 'circle', pile.count = 1")


def pile_axis(case):
    """(x, y) of the pile axis, m: pile.x_m, mid-channel."""
    one_circular_pile(case)
    return float(case["pile"]["x_m"]), 0.5 * _width(case)


def off_pile_axis(axis, x, y, radius):
    """True if (x, y) lies at least radius (m) from the pile axis (x, y) horizontally."""
    return (x - axis[0]) ** 2 + (y - axis[1]) ** 2 >= radius * radius


def _periodic(case):
    """A periodic_bed scene: the bed is one periodic tile as large as the box."""
    return case["scene"]["kind"] == "periodic_bed"


def _periodic_case(case):
    """The case as the tile deposition reads it: the bed over the box's length."""
    sub = json.loads(json.dumps(case))
    sub["scene"]["bed_x_range_m"] = [0.0, float(case["domain"]["max_m"][0])]
    return sub


def bed_parameters(case):
    """Every input the deposited bed depends on (and nothing else)."""
    g, p = case["grains"], case["pile"]
    T = float(case["scene"]["bed_thickness_m"])
    common = {
        "algorithm": ALGORITHM,
        "d50_m": float(g["diameter_m"]), "diameter_spread": float(g["diameter_spread"]),
        "rho_kg_m3": float(g["rho_kg_m3"]), "contact_time_s": float(g["contact_time_s"]),
        "restitution": float(g["restitution"]), "friction": float(g["friction"]),
        "bed_thickness_m": T, "seed": int(case["scene"]["seed"]),
        "gravity_m_s2": [float(v) for v in case["run"]["gravity_m_s2"]],
        "fluid_rho_kg_m3": float(case["fluid"]["rho_kg_m3"]),
    } | ({"relaxed": True, "deposited_contact_time_s": _deposit_contact_time_s(case)}
         if _relax(case) else {})                                    # else keys unchanged
    if _periodic(case):
        return common | {"scene": "periodic_bed",
                         "cell_m": [float(v) for v in case["domain"]["max_m"][:2]]}
    _, x0, x1 = _bed(case)
    return common | {
        "bed_x_range_m": [x0, x1], "width_m": _width(case),
        "pile_diameter_m": float(p["diameter_m"]), "pile_x_m": float(p["x_m"]),
    } | ({"bed_tile_m": _tile(case), "bed_tiling": TILING}     # untiled keys unchanged
         if _tile(case) else {}) | (
        {"bed_cut_settle_d50": _cut_settle_d50(case), "bed_cut_headroom_d50": CUT_HEADROOM_D50}
        if _cut_settle_d50(case) else {})


def _deposit_contact_time_s(case):
    """The contact time the bed is deposited with: scene.bed_contact_time_s, or the
    grains' own when that is 0."""
    return float(case["scene"].get("bed_contact_time_s", 0.0)) or float(
        case["grains"]["contact_time_s"])


def _relax(case):
    """scene.bed_relax (check refuses it on a periodic bed)."""
    return bool(case["scene"].get("bed_relax", False))


def _as_deposited(case):
    """The bed a relaxed case starts from: deposited with the bed's contact time
    (scene.bed_contact_time_s: the deposition's material and step), not relaxed."""
    sub = json.loads(json.dumps(case))
    sub["grains"]["contact_time_s"] = _deposit_contact_time_s(case)
    sub["scene"]["bed_contact_time_s"] = 0.0
    sub["scene"]["bed_relax"] = False
    return sub


def _relaxed(case, grains):
    """(grains, stats): the deposited bed settled again, whole, under the submerged
    weight with the grains' contact time (scene.bed_relax), so that it is at rest under
    the run's contact law: its overlaps those of the run's stiffness (the deposition's
    may be another, scene.bed_contact_time_s), its packing consolidated. Unrelaxed, a
    bed of 2.5x softer grains sank 6 um more at the release than the 2e-4 s bed's, in
    0.03 s (scour-paper-medium beyond 1 D); and the bed change counts that as erosion."""
    wall0 = time.time()
    out, st = _settled_in_channel(
        case, grains, range(len(grains)), (),
        RELAX_CONTACT_TIMES * float(case["grains"]["contact_time_s"]), 0.5,
        "relaxing the bed to the grains' contact time")
    sank = sorted(g[2] - o[2] for g, o in zip(grains, out))
    st.update(contact_time_s=float(case["grains"]["contact_time_s"]),
              deposited_contact_time_s=_deposit_contact_time_s(case),
              sank_median_m=sank[len(sank) // 2], sank_max_m=sank[-1],
              wall_s=time.time() - wall0)
    log(f"bed relaxed to contact time {st['contact_time_s']:g} s (deposited at "
        f"{st['deposited_contact_time_s']:g} s) in {st['wall_s']:.1f} s: sank median "
        f"{1e6 * st['sank_median_m']:.2f} um, max {1e6 * st['sank_max_m']:.2f} um")
    return out, st


def _cut_settle_d50(case):
    """scene.bed_cut_settle_d50 of a tiled bed (0: its cut faces are left as cut)."""
    return float(case["scene"].get("bed_cut_settle_d50", 0.0)) if _tile(case) else 0.0


def _tile(case):
    """scene.bed_tile_m as [Lx, Ly], or None when the whole bed is deposited."""
    t = [float(v) for v in case["scene"].get("bed_tile_m", [0.0, 0.0])]
    return t if any(t) else None


def bed_key(case):
    """12 hex digits of the SHA-256 of bed_parameters(case)."""
    text = json.dumps(bed_parameters(case), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def check(case):
    """Refuse a bed that cannot be built, naming the parameter: the case's own bed
    rules (scour/case/checks.py check_sand_bed), so this side and `scour check` refuse
    the same inputs. Only the bed's: a deposition needs no mesh or time step."""
    check_bed(from_dict(case, cross_checks=False))


def surface(case, grains, cell_d50=2.0, clear_d50=1.0):
    """The bed surface: [(x, y, max grain top)] over square cells of cell_d50 * d50
    covering the bed, skipping cells that reach within clear_d50 * d50 of the pile."""
    d50 = float(case["grains"]["diameter_m"])
    _, x0, x1 = _bed(case)
    W = _width(case)
    R, xp = 0.5 * float(case["pile"]["diameter_m"]), float(case["pile"]["x_m"])
    nx = max(1, int((x1 - x0) / (cell_d50 * d50)))
    ny = max(1, int(W / (cell_d50 * d50)))
    hx, hy = (x1 - x0) / nx, W / ny
    tops = {}
    for x, y, z, r in grains:
        k = (min(nx - 1, max(0, int((x - x0) / hx))), min(ny - 1, max(0, int(y / hy))))
        tops[k] = max(tops.get(k, -math.inf), z + r)
    out = []
    for i in range(nx):
        for j in range(ny):
            xc, yc = x0 + (i + 0.5) * hx, (j + 0.5) * hy
            # nearest point of the cell to the pile axis
            dx = max(abs(xc - xp) - 0.5 * hx, 0.0)
            dy = max(abs(yc - 0.5 * W) - 0.5 * hy, 0.0)
            if math.hypot(dx, dy) < R + clear_d50 * d50:
                continue
            out.append((xc, yc, tops.get((i, j), 0.0)))
    return out


def critical_step(case):
    """0.3 * 2/omega_n of the case's spring-dashpot contact (scour/case/'s rule)."""
    g = case["grains"]
    omega = math.sqrt(math.pi ** 2 + math.log(g["restitution"]) ** 2) / g["contact_time_s"]
    return 0.3 * 2.0 / omega


# ---------------------------------------------------------------- geometry
def _pile_polygon(case):
    """(n, R_poly): a polygon circumscribing the pile circle within PILE_MAX_DEVIATION."""
    one_circular_pile(case)
    R = 0.5 * float(case["pile"]["diameter_m"])
    dev = PILE_MAX_DEVIATION_D50 * float(case["grains"]["diameter_m"])
    n = math.ceil(math.pi / math.acos(1.0 / (1.0 + dev / R)))
    n = max(16, 4 * math.ceil(n / 4))
    return n, R / math.cos(math.pi / n)


def _pile_facets(case, mat, z_top):
    n, Rp = _pile_polygon(case)
    xc, yc = pile_axis(case)
    pts = [(xc + Rp * math.cos(2 * math.pi * (i + 0.5) / n),
            yc + Rp * math.sin(2 * math.pi * (i + 0.5) / n)) for i in range(n)]
    facets = []
    for i in range(n):
        (ax, ay), (bx, by) = pts[i], pts[(i + 1) % n]
        a0, b0, a1, b1 = (ax, ay, 0.0), (bx, by, 0.0), (ax, ay, z_top), (bx, by, z_top)
        facets.append(utils.facet([a0, b0, b1], fixed=True, material=mat))
        facets.append(utils.facet([a0, b1, a1], fixed=True, material=mat))
    return O.bodies.append(facets)


def add_pile(case, mat):
    """The pile as fixed facets from z = 0 to the water surface domain.max_m[2]; ids."""
    ids = _pile_facets(case, mat, float(case["domain"]["max_m"][2]))
    for b in ids:
        O.bodies[b].groupMask = 1 | STATIC_MASK
    return ids


def _walls(case, mat, outlet):
    W = _width(case)
    _, x0, x1 = _bed(case)
    walls = [utils.wall(0.0, axis=2, sense=1, material=mat),
             utils.wall(0.0, axis=1, sense=1, material=mat),
             utils.wall(W, axis=1, sense=-1, material=mat),
             utils.wall(x0, axis=0, sense=1, material=mat)]
    if outlet:
        walls.append(utils.wall(x1, axis=0, sense=-1, material=mat))
    return O.bodies.append(walls)


def add_channel_walls(case, mat):
    """Floor z = 0, sides y = 0 and y = W, the bed's upstream end x = x0 (no outlet
    wall: grains leave there); ids. Includes the floor: do not add scene.add_floor too."""
    ids = _walls(case, mat, outlet=False)
    for b in ids:
        O.bodies[b].groupMask = 1 | STATIC_MASK
    return ids


# ---------------------------------------------------------------- deposition
_deposit_scene = None


@contextlib.contextmanager
def _preparation_scene():
    """A YADE scene of its own, reset on entry and exit; the caller's scene and O.dt
    are restored after it (a bed is prepared beside the run, never in its scene)."""
    global _deposit_scene
    caller, caller_dt = O.thisScene, O.dt
    if _deposit_scene is None:
        _deposit_scene = O.addScene()
    O.switchToScene(_deposit_scene)
    try:
        O.resetThisScene()
        yield
    finally:
        O.resetThisScene()
        O.switchToScene(caller)
        O.dt = caller_dt


def _grain_material(gr):
    """The case's grains (the [grains] table) as a ViscElMat of the current scene; id."""
    return O.materials.append(ViscElMat(
        density=float(gr["rho_kg_m3"]), tc=float(gr["contact_time_s"]),
        en=float(gr["restitution"]), et=float(gr["restitution"]),
        frictionAngle=math.atan(float(gr["friction"])), label="bed_grains"))


def _submerged_factor(case):
    """(rho_p - rho_f) / rho_p: the share of the weight the bed's contacts carry in water."""
    rho_p = float(case["grains"]["rho_kg_m3"])
    return (rho_p - float(case["fluid"]["rho_kg_m3"])) / rho_p


def _collider():
    return InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb()])


def _engines(gravity):
    return [
        ForceResetter(),
        _collider(),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
            [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
            [Law2_ScGeom_ViscElPhys_Basic()]),
        NewtonIntegrator(gravity=gravity, damping=DAMPING),
    ]


def _cloud(case, n_grains, z_min, z_top_guess, periodic=False):
    """makeCloud of n_grains in [x0, x1] x [0, W] x [z_min, z]: grows z until they fit.
    periodic: centres anywhere in x and y, no overlap with the periodic images (the
    cloud is periodic in z too: its centres from z_min + the largest radius to z)."""
    g = case["grains"]
    _, x0, x1 = _bed(case)
    W, r50 = _width(case), 0.5 * float(g["diameter_m"])
    z = z_top_guess
    lo = z_min + r50 * (1 + float(g["diameter_spread"])) if periodic else z_min
    for _ in range(8):
        sp = pack.SpherePack()
        kw = {"periodic": True} if periodic else {}
        got = sp.makeCloud((x0, 0.0, lo), (x1, W, z), rMean=r50,
                           rRelFuzz=float(g["diameter_spread"]), num=n_grains,
                           seed=int(case["scene"]["seed"]), **kw)
        if got >= n_grains:
            return [(c[0], c[1], c[2], r) for c, r in sp], z
        z = z_min + 1.25 * (z - z_min)
    raise BedError(f"makeCloud placed only {got} of {n_grains} grains")


def _speeds(ids, v_fast):
    """(RMS speed, max speed, number of grains faster than v_fast)."""
    v2sum, v2max, n_fast, v2fast = 0.0, 0.0, 0, v_fast * v_fast
    for b in ids:
        v = O.bodies[b].state.vel
        v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
        v2sum += v2
        v2max = max(v2max, v2)
        n_fast += v2 > v2fast
    return math.sqrt(v2sum / max(len(ids), 1)), math.sqrt(v2max), n_fast


def _settle(ids, t_min, t_max, v_scale, what):
    """Run until settled (module docstring); v_scale = sqrt(g d50)."""
    t0, steps0 = O.time, O.iter
    v_rms_tol, v_fast = SPEED_TOL * v_scale, SPEED_MAX_TOL * v_scale
    n_fast_tol = int(FAST_FRACTION * len(ids))
    while True:
        O.run(CHECK_STEPS, True)
        t = O.time - t0
        if t < t_min:
            continue
        unb = utils.unbalancedForce()
        vrms, vmax, n_fast = _speeds(ids, v_fast)
        if os.environ.get("SAND_BED_DEBUG"):
            log(f"{what}: t = {t:.4g} s, unbalanced {unb:.3g}, v_rms {vrms:.3g} m/s, "
                f"v_max {vmax:.3g} m/s, {n_fast} faster than {v_fast:.3g} m/s")
        if unb < UNBALANCED_TOL and vrms < v_rms_tol and n_fast <= n_fast_tol:
            return {"time_s": t, "steps": O.iter - steps0, "unbalanced": unb,
                    "v_rms_m_s": vrms, "v_max_m_s": vmax, "n_fast": n_fast}
        if t > t_max:
            raise BedError(f"{what}: not settled after {t:.3g} s simulated ({O.iter - steps0} "
                           f"steps): unbalancedForce = {unb:.3g} (limit {UNBALANCED_TOL}), "
                           f"RMS speed {vrms:.3g} m/s (limit {v_rms_tol:.3g} m/s), {n_fast} "
                           f"grains faster than {v_fast:.3g} m/s (limit {n_fast_tol})")


def _slice_volume(zc, r, a, b):
    """Volume of the sphere (centre height zc, radius r) between z = a and z = b."""
    lo, hi = max(a, zc - r), min(b, zc + r)
    if hi <= lo:
        return 0.0
    f = lambda z: math.pi * (r * r * (z - zc) - (z - zc) ** 3 / 3.0)  # noqa: E731
    return f(hi) - f(lo)


def add_periodic_floor(case, mat):
    """The floor of a periodic_bed's cell (the box's lx x ly), static like the walls."""
    lx, ly = (float(v) for v in case["domain"]["max_m"][:2])
    ids = _floor_facets(lx, ly, mat)
    for b in ids:
        O.bodies[b].groupMask = 1 | STATIC_MASK
    return ids


def _floor_facets(lx, ly, mat):
    """The floor z = 0 of a periodic lx x ly cell: FLOOR_FACETS_PER_SIDE^2 squares of
    two fixed facets each, every one narrower than half the cell."""
    n = FLOOR_FACETS_PER_SIDE
    facets = []
    for i in range(n):
        for j in range(n):
            xa, xb, ya, yb = i * lx / n, (i + 1) * lx / n, j * ly / n, (j + 1) * ly / n
            a, b, c, d = (xa, ya, 0.0), (xb, ya, 0.0), (xb, yb, 0.0), (xa, yb, 0.0)
            facets.append(utils.facet([a, b, c], fixed=True, material=mat))
            facets.append(utils.facet([a, c, d], fixed=True, material=mat))
    return O.bodies.append(facets)


def _deposit(case, with_pile=True, periodic=False):
    """deposit() plus statistics; with_pile=False deposits a tile (no pile facets);
    periodic=True (a tile only) deposits it in a cell periodic in x and y, and the
    grains' positions are wrapped into [0, Lx) x [0, Ly)."""
    if periodic and (with_pile or _bed(case)[1] != 0.0):
        raise ValueError("a periodic deposition is a tile from x = 0, without the pile")
    if with_pile:
        check(case)
    wall0 = time.time()
    T, x0, x1 = _bed(case)
    gr = case["grains"]
    d50, s = float(gr["diameter_m"]), float(gr["diameter_spread"])
    W = _width(case)
    R = 0.5 * float(case["pile"]["diameter_m"]) if with_pile else 0.0
    xp, yp = float(case["pile"]["x_m"]), 0.5 * W
    gravity = tuple(float(v) for v in case["run"]["gravity_m_s2"])
    gmag = math.sqrt(sum(v * v for v in gravity))
    if gmag <= 0:
        raise CaseError("run.gravity_m_s2 = [0, 0, 0]: a bed cannot be deposited without gravity")

    # grains for T + margin at the densest packing, then the cloud box that holds them
    h = T + TRIM_MARGIN_D50 * d50
    v_grain = math.pi / 6 * d50 ** 3 * (1 + s * s)       # mean volume, uniform radii
    area_box = (x1 - x0) * W
    n_bed = math.ceil(PACKING_MAX * (area_box - math.pi * R * R) * h / v_grain)
    n_cloud = math.ceil(n_bed * area_box / (area_box - math.pi * R * R))
    z_cloud = n_cloud * v_grain / (CLOUD_PACKING * area_box)
    Rp = _pile_polygon(case)[1] if with_pile else -math.inf

    with _preparation_scene():
        mat = _grain_material(gr)
        cloud, z_cloud = _cloud(case, n_cloud, 0.0, z_cloud, periodic)
        if periodic:
            # high enough that the falling cloud never meets its image below the floor
            cell_h = 2.0 * z_cloud + 4.0 * d50
            O.periodic = True
            O.cell.setBox(x1, W, cell_h)
            _floor_facets(x1, W, mat)
        else:
            _walls(case, mat, outlet=True)
        if with_pile:
            _pile_facets(case, mat, z_cloud + 2 * d50)
        ids = []
        for x, y, z, r in cloud:
            if math.hypot(x - xp, y - yp) < Rp + 1.05 * r:
                continue
            ids.append(O.bodies.append(sphere((x, y, z), r, material=mat)))
        O.engines = _engines(gravity)
        O.dt = critical_step(case)
        # the top of the cloud falls z_cloud under (1 - damping) g: settle no earlier
        t_fall = math.sqrt(2 * z_cloud / ((1 - DAMPING) * gmag))
        v_scale = math.sqrt(gmag * d50)
        st1 = _settle(ids, t_fall, 20 * t_fall + 1.0, v_scale, "deposition")
        # In the run the contacts carry the submerged weight only: relax the soft
        # contacts' overlaps to it here, not after the release
        sub = _submerged_factor(case)
        O.engines[-1].gravity = tuple(sub * v for v in gravity)
        v_sub = math.sqrt(sub) * v_scale
        t_sub = t_fall / math.sqrt(sub)
        st_sub = _settle(ids, 0.25 * t_sub, 0.5 + 10 * t_sub, v_sub,
                         "relaxing under the submerged weight")
        if periodic:
            wrapped = lambda b: O.cell.wrap(O.bodies[b].state.pos)   # noqa: E731
        else:
            wrapped = lambda b: O.bodies[b].state.pos                # noqa: E731
        pre = [(*wrapped(b), O.bodies[b].shape.radius) for b in ids]
        # state.pos is not wrapped: a grain that flew through the cell top is above it
        if periodic and max(O.bodies[b].state.pos[2] for b in ids) > cell_h:
            raise BedError(f"a grain left the periodic cell's height {cell_h:g} m")
        low = min(top for _, _, top in surface(case, pre, clear_d50=1.0 if with_pile else -1e9))
        # a column a quarter grain low is the surface's own roughness
        if low < T - 0.25 * d50:
            raise BedError(f"the deposited bed's surface is as low as {low:.4g} m, below "
                           f"scene.bed_thickness_m = {T:g} m: raise sand_bed.PACKING_MAX "
                           f"(the packing the grain count assumes, {PACKING_MAX})")
        n_deposited = len(ids)
        keep = []
        for b in ids:
            if O.bodies[b].state.pos[2] + O.bodies[b].shape.radius > T:
                O.bodies.erase(b)
            else:
                keep.append(b)
        ids = keep
        if periodic:
            # YADE 2023.02a's periodic collider hangs in its next step after bodies
            # were erased (the whole tile's trim: its first pass never returned); a
            # fresh one sorts the bodies left from scratch (the contacts are kept)
            O.engines = [O.engines[0], _collider()] + O.engines[2:]
        st2 = _settle(ids, 0.25 * t_sub, 0.5 + 10 * t_sub, v_sub,
                      "settling after the trim")
        grains = []
        for b in ids:
            p = wrapped(b)
            grains.append((p[0], p[1], p[2], O.bodies[b].shape.radius))
        steps, sim_t = O.iter, O.time
    vol = sum(4.0 / 3.0 * math.pi * r ** 3 for *_, r in grains)
    a, b = d50, T - d50       # bulk: away from the floor and the trimmed top
    vol_bulk = sum(_slice_volume(z, r, a, b) for _, _, z, r in grains)
    stats = {"grains": len(grains), "cloud": len(cloud), "deposited": n_deposited,
             "dt_s": critical_step(case), "steps": steps, "simulated_s": sim_t,
             "fall_time_s": t_fall, "settle": st1, "submerged": st_sub, "resettle": st2,
             "submerged_weight_factor": sub,
             "packing": vol / ((area_box - math.pi * R * R) * T),
             "packing_bulk": vol_bulk / ((area_box - math.pi * R * R) * (b - a)),
             "deposit_wall_s": time.time() - wall0}
    if periodic:
        stats["periodic_cell_m"] = [x1, W, cell_h]
    return grains, stats


def repeat_tile(one, tile, x0, x1, W, pile=None, periodic=True):
    """The bed [x0, x1] x [0, W] covered by copies of the tile one (grains (x, y, z, r)
    in [0, Lx) x [0, Ly)), tile = [Lx, Ly], copy (i, j) shifted by (x0 + i Lx, j Ly).
    Dropped: grains sticking out of the bed, and with pile = (x, y, R) those within
    r of the pile circle. periodic=False: a tile deposited between walls (no grain
    sticks out below x = 0 or y = 0 but for its wall contact overlap, kept as it was)."""
    lx, ly = tile
    grains = []
    for i in range(math.ceil((x1 - x0) / lx)):
        for j in range(math.ceil(W / ly)):
            for x, y, z, r in one:
                x, y = x + x0 + i * lx, y + j * ly
                if x + r > x1 or y + r > W:
                    continue
                if periodic and (x - r < x0 or y - r < 0.0):
                    continue
                if pile and math.hypot(x - pile[0], y - pile[1]) < pile[2] + r:
                    continue
                grains.append((x, y, z, r))
    return grains


def _pile_circle(case):
    """(x, y, R): the pile's axis and radius, the circle the tiling cuts out."""
    return (*pile_axis(case), 0.5 * float(case["pile"]["diameter_m"]))


def _cut_face_gap(x, y, r, x0, x1, W, pile):
    """The gap (m) between a grain's surface and the nearest face the tiling cut: the
    side walls y = 0 and W, the bed's ends x0 and x1, and the pile circle (x, y, R)."""
    gap = min(y, W - y, x - x0, x1 - x)
    if pile:
        gap = min(gap, math.hypot(x - pile[0], y - pile[1]) - pile[2])
    return gap - r


def settle_cut_faces(case, grains, band_d50, pile, t_min_d50_falls=2.0):
    """(grains, stats): the assembled tiled bed with its grains within band_d50 * d50
    of a cut face (_cut_face_gap) settled against it under the submerged weight, for
    at least t_min_d50_falls times a grain's fall by one d50.

    The copies' grains that stuck out of a cut face were dropped, which leaves a void
    up to a grain wide along it; released, the full model's bed slumped into it
    (scour-paper-medium: -115 um within 0.5 mm of a side wall in 0.03 s, docs/scour.md).
    Only those grains move, in a scene of their own with the walls, the bed's ends and
    the pile as in a deposition; the CUT_SHELL_D50 of grains behind them are fixed, and
    the rest of the bed is not in that scene (its packing is already settled)."""
    T, x0, x1 = _bed(case)
    W = _width(case)
    d50 = float(case["grains"]["diameter_m"])
    band, shell = band_d50 * d50, (band_d50 + CUT_SHELL_D50) * d50
    gaps = [_cut_face_gap(x, y, r, x0, x1, W, pile) for x, y, _, r in grains]
    moving = [k for k, gap in enumerate(gaps) if gap < band]
    fixed = [k for k, gap in enumerate(gaps) if band <= gap < shell]
    wall0 = time.time()
    t_d50 = _fall_time_d50(case)
    out, st = _settled_in_channel(case, grains, moving, fixed, t_min_d50_falls * t_d50,
                                  0.5 + 20 * t_d50, "settling the tiled bed's cut faces")
    moved = [math.dist(out[k][:3], grains[k][:3]) for k in moving]
    moved.sort()
    st.update(band_d50=band_d50, shell_d50=CUT_SHELL_D50, moving=len(moving), fixed=len(fixed),
              moved_median_m=moved[len(moved) // 2] if moved else 0.0,
              moved_max_m=moved[-1] if moved else 0.0, wall_s=time.time() - wall0)
    log(f"cut faces: {len(moving)} grains within {band_d50:g} d50 settled ({len(fixed)} "
        f"fixed behind them) in {st['wall_s']:.1f} s, moved median "
        f"{st['moved_median_m'] / d50:.3f} d50, max {st['moved_max_m'] / d50:.2f} d50")
    return out, st


def _fall_time_d50(case):
    """The time a grain takes to fall one d50 under the submerged weight, damped as in
    a deposition."""
    d50 = float(case["grains"]["diameter_m"])
    gmag = math.sqrt(sum(float(v) ** 2 for v in case["run"]["gravity_m_s2"]))
    return math.sqrt(2 * d50 / ((1 - DAMPING) * _submerged_factor(case) * gmag))


def _settled_in_channel(case, grains, moving, fixed, t_min, t_max, what):
    """(grains, settle stats): the grains[k] for k in moving settled under the submerged
    weight between the channel's walls, bed ends and pile (the deposition's engines and
    step), for t_min at least and t_max at most (_settle); those in fixed are held, the
    rest are left out of the scene (and returned as they were)."""
    T, _, _ = _bed(case)
    d50 = float(case["grains"]["diameter_m"])
    gravity = tuple(float(v) for v in case["run"]["gravity_m_s2"])
    sub = _submerged_factor(case)
    gmag = math.sqrt(sum(v * v for v in gravity))
    out = list(grains)
    z_top = max((z + r for _, _, z, r in grains), default=T)
    with _preparation_scene():
        mat = _grain_material(case["grains"])
        _walls(case, mat, outlet=True)
        _pile_facets(case, mat, max(T, z_top) + 2 * d50)
        ids = [O.bodies.append(sphere(grains[k][:3], grains[k][3], material=mat))
               for k in moving]
        for k in fixed:
            b = sphere(grains[k][:3], grains[k][3], material=mat)
            b.dynamic = False
            O.bodies.append(b)
        O.engines = _engines(tuple(sub * v for v in gravity))
        O.dt = critical_step(case)
        st = _settle(ids, t_min, t_max, math.sqrt(sub * gmag * d50), what)
        for k, b in zip(moving, ids):
            p = O.bodies[b].state.pos
            out[k] = (p[0], p[1], p[2], grains[k][3])
    return out, st


def trim(grains, T):
    """The grains whose tops are at most T: the bed cut to the thickness T."""
    return [g for g in grains if g[2] + g[3] <= T]


def _tile_case(case, tile):
    """The case of one tile: bed [0, Lx] x [0, Ly], the rest as the case's."""
    sub = json.loads(json.dumps(case))
    sub["scene"]["bed_x_range_m"] = [0.0, tile[0]]
    sub["domain"]["min_m"][1], sub["domain"]["max_m"][1] = 0.0, tile[1]
    return sub


def _tiled(case, tile, periodic=True):
    """Deposit one tile of tile = [Lx, Ly] without the pile, in a cell periodic in x
    and y, then repeat it over the bed (repeat_tile): a copy's grains continue its
    neighbour's packing across the seam. periodic=False deposits the tile between
    walls instead (the first tiled beds: a wall-flat, looser seam every tile; kept
    to measure the difference, tools/bed_seams.py)."""
    check(case)
    lx, ly = tile
    T, x0, x1 = _bed(case)
    W = _width(case)
    log(f"depositing one {lx:g} x {ly:g} m tile ({'periodic' if periodic else 'walls'}), "
        f"to repeat over {x1 - x0:g} x {W:g} m")
    one, stats = _deposit(_tile_case(case, tile), with_pile=False, periodic=periodic)
    t0 = time.time()
    pile = _pile_circle(case)
    grains = repeat_tile(one, tile, x0, x1, W, pile, periodic)
    t_assembly = time.time() - t0
    log(f"tile: {len(one)} grains in {stats['deposit_wall_s']:.1f} s; bed: {len(grains)} "
        f"grains assembled in {t_assembly:.2f} s")
    d50 = float(case["grains"]["diameter_m"])
    area = (x1 - x0) * W - math.pi * pile[2] ** 2
    vol = sum(4.0 / 3.0 * math.pi * r ** 3 for *_, r in grains)
    vol_bulk = sum(_slice_volume(z, r, d50, T - d50) for _, _, z, r in grains)
    stats = dict(stats, tile_m=[lx, ly], tile_grains=len(one), grains=len(grains),
                 tile_packing=stats["packing"], tile_packing_bulk=stats["packing_bulk"],
                 packing=vol / (area * T), packing_bulk=vol_bulk / (area * (T - 2 * d50)),
                 tiling=TILING if periodic else "walls",
                 tile_deposit_wall_s=stats["deposit_wall_s"], assembly_wall_s=t_assembly,
                 deposit_wall_s=stats["deposit_wall_s"] + t_assembly)
    return grains, stats


def deposit(case):
    """Gravity-deposit the bed of a case; a list of (x, y, z, r) in metres.

    Runs in its own YADE scene: the current scene and O.dt are left untouched.
    Raises CaseError (bad parameters, named) or BedError (did not settle).
    """
    return _deposit_any(case)[0]


def _uncut_case(case):
    """The bed the cut-face settle starts from: the case's tiled bed CUT_HEADROOM_D50
    thicker, as assembled (scene.bed_cut_settle_d50 = 0)."""
    sub = json.loads(json.dumps(case))
    d50 = float(case["grains"]["diameter_m"])
    sub["scene"]["bed_cut_settle_d50"] = 0.0
    sub["scene"]["bed_thickness_m"] = _bed(case)[0] + CUT_HEADROOM_D50 * d50
    return sub


def _cut_settled(case, grains, stats):
    """(grains, stats) of the case's bed from the grains of its thicker uncut bed
    (_uncut_case): the cut faces settled, the bed trimmed to its thickness, and the
    faces settled again, shortly, as a deposition resettles after its trim (the trim
    took the weight of the grains above off the ones below)."""
    pile = _pile_circle(case)
    band = _cut_settle_d50(case)
    settled, cut = settle_cut_faces(case, grains, band, pile)
    trimmed = trim(settled, _bed(case)[0])
    out, again = settle_cut_faces(case, trimmed, band, pile, t_min_d50_falls=0.25)
    cut.update(headroom_d50=CUT_HEADROOM_D50, trimmed=len(settled) - len(trimmed),
               after_trim=again, wall_s=cut["wall_s"] + again["wall_s"])
    return out, dict(stats, cut_settle=cut,
                     deposit_wall_s=stats["deposit_wall_s"] + cut["wall_s"])


def _deposit_any(case):
    if _cut_settle_d50(case):
        return _cut_settled(case, *_deposit_any(_uncut_case(case)))
    if _periodic(case):
        check(case)
        return _deposit(_periodic_case(case), with_pile=False, periodic=True)
    tile = _tile(case)
    return _tiled(case, tile) if tile else _deposit(case)


# ---------------------------------------------------------------- seams
def seam_strips(grains, tile, x_range, W, T, d50, pile=None, strip_d50=1.0, bin_d50=2.0,
                clear_d50=2.0):
    """Solid fraction and surface height of a tiled bed in strips across it, the
    strips straddling the seams against those inside the tiles (numpy; no YADE).

    For each direction ('x': seams at x = x0 + i Lx, strips along y; 'y': seams at
    y = j Ly, strips along x) the strips are strip_d50 * d50 wide, at offsets
    u = k * width from the seam (k = 0, 1, ...; u = 0 straddles it); each strip is cut
    along its length into bins of about bin_d50 * d50, and bins within clear_d50 * d50
    of the bed's ends or of the pile circle (pile = (x, y, R)) are left out. Per offset,
    over every copy (u = 0: every seam inside the bed):
    - phi: volume of the grains (by centre in the kept bins; each sliced exactly by the
      strip's two faces) over the kept bins' volume, full thickness 0..T;
    - top: mean over the kept bins of the highest solid point in the bin's column.
    'interior': the offsets at least 1 d50 from the seam, their mean, standard
    deviation (the bulk spread), min and max; 'seam': u = 0; 'z_phi', 'z_top':
    (seam - interior mean) / interior std. 'profile': [(u, phi, top)] of every offset.
    """
    import numpy as np
    g = np.asarray(grains, dtype=float)
    x0, x1 = x_range
    w, clear = strip_d50 * d50, clear_d50 * d50
    out = {}
    for a, name, (lo_b, hi_b), (o_lo, o_hi) in [(0, "x", (x0, x1), (0.0, W)),
                                                 (1, "y", (0.0, W), (x0, x1))]:
        L = tile[a]
        c, co, z, r = g[:, a], g[:, 1 - a], g[:, 2], g[:, 3]
        nb = max(1, round((o_hi - o_lo) / (bin_d50 * d50)))
        edges = np.linspace(o_lo, o_hi, nb + 1)
        jc = np.clip(np.searchsorted(edges, co, side="right") - 1, 0, nb - 1)
        ends_ok = (edges[:-1] >= o_lo + clear) & (edges[1:] <= o_hi - clear)

        def strip(lo, hi):
            """(grain volume, kept volume, tops of the kept bins) of the strip [lo, hi]."""
            keep = ends_ok.copy()
            if pile:
                pa, po = (pile[0], pile[1]) if a == 0 else (pile[1], pile[0])
                da = max(lo - pa, 0.0, pa - hi)
                do = np.maximum.reduce([edges[:-1] - po, np.zeros(nb), po - edges[1:]])
                keep &= np.hypot(da, do) >= pile[2] + clear
            sel = (c + r > lo) & (c - r < hi)
            cs, cos, zs, rs, js = c[sel], co[sel], z[sel], r[sel], jc[sel]
            t_hi = np.clip(hi - cs, -rs, rs)
            t_lo = np.clip(lo - cs, -rs, rs)
            f = lambda t: np.pi * (rs * rs * t - t ** 3 / 3.0)   # noqa: E731
            vol = (f(t_hi) - f(t_lo))[keep[js]].sum()
            tops = np.zeros(nb)
            da = np.maximum.reduce([lo - cs, np.zeros(len(cs)), cs - hi])
            for shift in (-1, 0, 1):
                jj = js + shift
                ok = (jj >= 0) & (jj < nb)
                jj = np.where(ok, jj, 0)
                do = np.maximum.reduce([edges[jj] - cos, np.zeros(len(cs)), cos - edges[jj + 1]])
                h2 = rs * rs - da * da - do * do
                ok &= h2 > 0
                np.maximum.at(tops, jj[ok], zs[ok] + np.sqrt(h2[ok]))
            kept_vol = (hi - lo) * np.diff(edges)[keep].sum() * T
            return vol, kept_vol, tops[keep]

        n_copies = round((hi_b - lo_b) / L)
        rows = []
        for k in range(max(1, round(L / w))):
            u = k * w
            dist = min(u, L - u)
            if 0 < dist < 0.5 * w + d50:
                continue                      # neither the seam nor clear of it
            vol = kept = 0.0
            tops = []
            for i in range(n_copies + 1):
                s_c = lo_b + i * L + u
                lo, hi = s_c - 0.5 * w, s_c + 0.5 * w
                if u == 0 and not 0 < i < n_copies:
                    continue                  # the bed's ends are not seams
                if lo < lo_b + clear or hi > hi_b - clear:
                    continue
                v, kv, t = strip(lo, hi)
                vol, kept = vol + v, kept + kv
                tops.extend(t.tolist())
            if kept > 0:
                rows.append((u, vol / kept, float(np.mean(tops))))
        seam = [row for row in rows if row[0] == 0]
        inner = np.array([row[1:] for row in rows if row[0] != 0])
        st = {"seam": {"phi": seam[0][1], "top": seam[0][2]} if seam else None,
              "interior": {"n": len(inner),
                           "phi_mean": float(inner[:, 0].mean()),
                           "phi_std": float(inner[:, 0].std(ddof=1)),
                           "phi_min": float(inner[:, 0].min()),
                           "phi_max": float(inner[:, 0].max()),
                           "top_mean": float(inner[:, 1].mean()),
                           "top_std": float(inner[:, 1].std(ddof=1)),
                           "top_min": float(inner[:, 1].min()),
                           "top_max": float(inner[:, 1].max())},
              "profile": rows}
        if seam:
            i_ = st["interior"]
            st["z_phi"] = (st["seam"]["phi"] - i_["phi_mean"]) / i_["phi_std"]
            st["z_top"] = (st["seam"]["top"] - i_["top_mean"]) / i_["top_std"]
        out[name] = st
    return out


# ---------------------------------------------------------------- cache
def _read_csv(path):
    grains = []
    with open(path) as fh:
        if fh.readline().strip() != "x_m,y_m,z_m,r_m":
            raise ValueError(f"{path}: not a bed file")
        for line in fh:
            x, y, z, r = (float(v) for v in line.split(","))
            grains.append((x, y, z, r))
    return grains


def _csv_text(grains):
    return "x_m,y_m,z_m,r_m\n" + "".join(f"{x!r},{y!r},{z!r},{r!r}\n" for x, y, z, r in grains)


def load_or_deposit(case, cache_dir):
    """(grains, info): the bed from <cache_dir>/bed-<key>.csv, or deposited and saved there.

    info: key, path, cache ('hit' or 'miss'), grains, deposit_wall_s (0 on a hit;
    the deposition's own wall time on a miss, also kept in bed-<key>.json), wall_s.
    """
    from scour.core.atomic import write_json, write_text
    t0 = time.time()
    check(case)
    key = bed_key(case)
    os.makedirs(cache_dir, exist_ok=True)
    path = os.path.join(cache_dir, f"bed-{key}.csv")
    info = {"key": key, "path": path}
    if os.path.exists(path):
        try:
            grains = _read_csv(path)
        except (OSError, ValueError) as e:
            log(f"WARNING unreadable cache {path} ({e}): depositing again")
        else:
            info.update(cache="hit", grains=len(grains), deposit_wall_s=0.0,
                        wall_s=time.time() - t0)
            return grains, info
    if _relax(case):
        # the bed as deposited keeps its own cache entry: runs at other contact times
        # share it
        stiff, stiff_info = load_or_deposit(_as_deposited(case), cache_dir)
        grains, relax = _relaxed(case, stiff)
        stats = {"deposited_bed_key": stiff_info["key"], "relax": relax,
                 "deposit_wall_s": stiff_info["deposit_wall_s"] + relax["wall_s"]}
    elif _cut_settle_d50(case):
        # the bed as assembled keeps its own cache entry: another band reuses it
        uncut, uncut_info = load_or_deposit(_uncut_case(case), cache_dir)
        grains, stats = _cut_settled(case, uncut, {
            "uncut_bed_key": uncut_info["key"], "deposit_wall_s": uncut_info["deposit_wall_s"]})
    else:
        grains, stats = _deposit_any(case)
    write_text(path, _csv_text(grains))
    write_json(os.path.join(cache_dir, f"bed-{key}.json"),
               {"key": key, "parameters": bed_parameters(case), "stats": stats})
    info.update(cache="miss", grains=len(grains), deposit_wall_s=stats["deposit_wall_s"],
                stats=stats, wall_s=time.time() - t0)
    return grains, info


# ---------------------------------------------------------------- the run's scene
def add_bed(case, mat, grains):
    """Add the bed's grains to the current scene; (coupled_ids, frozen_ids).

    A grain whose centre is below scene.fixed_base_m is fixed: dynamic = False, group
    mask 1 | STATIC_MASK, coupled, never woken (a freezer tells it from a frozen grain
    by its height: is_fixed_base).
    A grain whose top z + r is more than scene.frozen_depth_m below the bed top
    scene.bed_thickness_m, and not within scene.frozen_exclusion_radius_m of the
    pile axis, is frozen: dynamic = False, group mask 1 | STATIC_MASK
    (frozen_depth_m <= 0: none); the coupled run keeps it in the coupling and
    wakes it (yade_scripts/freezing.py). Call exclude_frozen_pairs(collider)
    on the run's collider so that frozen grains never get contacts among themselves
    (they cannot move anyway).
    """
    T = float(case["scene"]["bed_thickness_m"])
    depth = float(case["scene"].get("frozen_depth_m", 0.0))
    z_freeze = T - depth if depth > 0 else -math.inf
    # none frozen within scene.frozen_exclusion_radius_m of the pile axis: the
    # scour hole's slopes fail deeper than the freezing depth
    r_ex = float(case["scene"].get("frozen_exclusion_radius_m", 0.0))
    axis = pile_axis(case)
    # the fixed base: on the smooth floor a thin bed slides as a sheet under the
    # pile's pressure gradient (scour-paper-tiny, no freezing: the bottom layer moved
    # 0.6-0.8 mm in 0.03 s); the sand under a real bed does not
    z_base = float(case["scene"].get("fixed_base_m", 0.0))
    coupled, frozen = [], []
    for x, y, z, r in grains:
        b = sphere((x, y, z), r, material=mat)
        base = z < z_base
        if base or (z + r < z_freeze and off_pile_axis(axis, x, y, r_ex)):
            b.dynamic = False
            b.groupMask = 1 | STATIC_MASK
        # the base is static but not frozen: no freezer ever wakes it
        (frozen if not b.dynamic and not base else coupled).append(O.bodies.append(b))
    return coupled, frozen


def is_fixed_base(case, b):
    """b is a grain of the fixed base (scene.fixed_base_m): static, centre below the
    base. No frozen grain is that low (add_bed fixes those first); a sleeper can be,
    so a freezer asks this of the static grains that are not asleep."""
    return not b.dynamic and b.state.pos[2] < float(case["scene"].get("fixed_base_m", 0.0))


def exclude_frozen_pairs(collider):
    """No contacts among static bodies: frozen grains, walls and pile facets of
    add_bed/add_channel_walls/add_pile (all have the group mask 1 | STATIC_MASK).

    Sets collider.avoidSelfInteractionMask (per collider in YADE 2023.02a).
    Returns the collider.
    """
    collider.avoidSelfInteractionMask = STATIC_MASK
    return collider


def main():
    """Deposit (or find) the bed of a case and print the cache info (YADE eats argv):

        SAND_BED_CASE=case.json SAND_BED_CACHE=dir PYTHONPATH=build/yadeimport:. \\
            /usr/bin/python3 yade_scripts/sand_bed.py
    """
    if not (os.environ.get("SAND_BED_CASE") and os.environ.get("SAND_BED_CACHE")):
        print(main.__doc__)
        return 2
    with open(os.environ["SAND_BED_CASE"]) as fh:
        case = json.load(fh)
    grains, info = load_or_deposit(case, os.environ["SAND_BED_CACHE"])
    log(json.dumps(info))
    return 0


if __name__ == "__main__":
    sys.exit(main())
