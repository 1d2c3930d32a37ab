"""The sand bed (yade_scripts/sand_bed.py): gravity deposition around the pile, the
cache, the refusals, and the bed added to a run scene with its deep layers frozen.

A 60 x 40 mm bed of 1.5 mm grains, 6 mm thick, around a 20 mm pile: about 3,300
grains (5,800 deposited, then trimmed), deposition about 10 s (7 s CPU).
The grains are soft (contact time 1 ms) to keep the DEM step large; their contact
overlap is about 2 % of a radius, hence the tolerance on the pile clearance.
The seam tests tile a 60 x 60 mm bed with one periodic 20 x 20 mm tile (655 grains,
about 2-5 s) and, for contrast, the same tile deposited between walls.
"""
import copy
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "yade_scripts"))
import sand_bed  # noqa: E402  (the YADE-free part: key, checks, surface)

from scour.case import CaseError  # noqa: E402

YADE_PYTHON = "/usr/bin/python3"

CASE = {
    "name": "sand-bed-test",
    "grains": {"diameter_m": 1.5e-3, "diameter_spread": 0.1, "rho_kg_m3": 2650.0,
               "contact_time_s": 1.0e-3, "restitution": 0.5, "friction": 0.5},
    "domain": {"kind": "pile_channel", "min_m": [0.0, 0.0, 0.0], "max_m": [0.08, 0.04, 0.03],
               "cells": [10, 10, 10]},
    "pile": {"diameter_m": 0.02, "x_m": 0.04},
    "flow": {"mean_velocity_m_s": 0.3, "average_start_s": 0.0},
    "scene": {"kind": "none", "bed_thickness_m": 6.0e-3, "bed_x_range_m": [0.01, 0.07],
              "frozen_depth_m": 3.0e-3, "seed": 7},
    "fluid": {"rho_kg_m3": 1000.0, "mu_Pa_s": 1.0e-3},
    "coupling": {"added_mass_coefficient": 0.0},
    "run": {"gravity_m_s2": [0.0, 0.0, -9.81], "end_time_s": 1.0},
}

# Runs on YADE's Python. Reads the case from $SAND_BED_CASE (YADE eats argv), prints
# one JSON line prefixed RESULT.
DRIVER = r'''
import json, math, os, sys, time
sys.path.insert(0, os.path.join(os.environ["SCOUR_ROOT"], "yade_scripts"))
from yadeimport import O, sphere, FrictMat
import sand_bed, scene, engines

case = json.load(open(os.environ["SAND_BED_CASE"]))
out = {}
# the caller's scene must survive the deposition
O.reset()
O.dt = 1.234e-5
O.materials.append(FrictMat())
O.bodies.append(sphere((1, 1, 1), 0.1))
t0 = time.time()
deposit_calls = []
deposit_any = sand_bed._deposit_any
sand_bed._deposit_any = lambda c: deposit_calls.append(1) or deposit_any(c)
grains, info = sand_bed.load_or_deposit(case, os.environ["SAND_BED_CACHE"])
sand_bed._deposit_any = deposit_any
out["info"] = {k: v for k, v in info.items() if k != "stats"}
out["call_s"] = time.time() - t0
out["deposit_calls"] = len(deposit_calls)
out["caller_scene"] = [len(O.bodies), len(O.materials), O.dt]


def run_scene(case):
    """The coupled run's scene without the fluid: walls, pile, bed, DEM engines, step."""
    O.reset()
    mat = scene.grain_material(case)
    walls = sand_bed.add_channel_walls(case, mat)
    pile = sand_bed.add_pile(case, mat)
    coupled, frozen = sand_bed.add_bed(case, mat, grains)
    O.engines = engines.dem_engines(case)
    collider = sand_bed.exclude_frozen_pairs(O.engines[1])
    O.dt = sand_bed.critical_step(case)
    return walls, pile, coupled, frozen, collider

if os.environ.get("SAND_BED_ADD"):
    walls, pile, coupled, frozen, _ = run_scene(case)
    start = {b: tuple(O.bodies[b].state.pos) for b in frozen}
    top = lambda b: O.bodies[b].state.pos[2] + O.bodies[b].shape.radius
    tops = {"frozen_tops_max": max((top(b) for b in frozen), default=None),
            "coupled_tops_min": min(top(b) for b in coupled)}
    O.run(50, True)
    fz = set(frozen)
    pairs = [(i.id1 in fz) + (i.id2 in fz) for i in O.interactions if i.isReal]
    static = set(frozen) | set(walls) | set(pile)
    out["add"] = {
        "walls": len(walls), "pile_facets": len(pile), "coupled": len(coupled),
        "frozen": len(frozen), **tops,
        "frozen_moved_max": max(max(abs(O.bodies[b].state.pos[k] - start[b][k])
                                    for k in range(3)) for b in frozen),
        "frozen_frozen": sum(1 for n in pairs if n == 2),
        "frozen_other": sum(1 for n in pairs if n == 1),
        "static_static": sum(1 for i in O.interactions if i.isReal
                             and i.id1 in static and i.id2 in static),
        "wall_x": [O.bodies[b].state.pos[0] for b in walls if O.bodies[b].shape.axis == 0],
        "pile_z_top": max(O.bodies[b].shape.vertices[k][2] + O.bodies[b].state.pos[2]
                          for b in pile for k in range(3)),
    }
    # scene.frozen_exclusion_radius_m: none frozen within it of the pile axis
    ex = dict(case, scene=dict(case["scene"], frozen_exclusion_radius_m=0.02))
    _, _, _, frozen_ex, _ = run_scene(ex)
    axis = (case["pile"]["x_m"], 0.5 * case["domain"]["max_m"][1])
    out["add"]["frozen_excluded"] = len(frozen_ex)
    out["add"]["frozen_ex_closest_m"] = min(math.hypot(O.bodies[b].state.pos[0] - axis[0],
                                                       O.bodies[b].state.pos[1] - axis[1])
                                            for b in frozen_ex)

if os.environ.get("SAND_BED_WAKE"):
    # dig a hole down to the frozen layer away from the pile, then let the freezer look
    import freezing
    _, _, coupled, frozen, collider = run_scene(case)
    fr = freezing.Freezer(case, collider, print)
    O.run(1, True)
    first = fr.wake()                      # the rough surface's own adjustment
    hole = [float(v) for v in os.environ["SAND_BED_WAKE"].split(",")]   # x0, x1, y0, y1
    inside = lambda p: hole[0] <= p[0] <= hole[1] and hole[2] <= p[1] <= hole[3]
    for b in list(coupled):
        if O.bodies[b].dynamic and inside(O.bodies[b].state.pos):
            O.bodies.erase(b)
    still = set(fr.frozen)
    n = fr.wake()
    woken = [b for b in still if b not in set(fr.frozen)]
    O.run(20, True)
    wz = set(woken)
    fz = set(fr.frozen)
    out["wake"] = {"first": first, "second": n, "frozen_left": len(fr.frozen),
                   "woken_xy": [list(O.bodies[b].state.pos)[:2] for b in woken],
                   "woken_dynamic": all(O.bodies[b].dynamic for b in woken),
                   "woken_frozen_contacts": sum(1 for i in O.interactions if i.isReal and
                                                ((i.id1 in wz and i.id2 in fz) or
                                                 (i.id2 in wz and i.id1 in fz))),
                   "frozen_frozen": sum(1 for i in O.interactions if i.isReal and
                                        i.id1 in fz and i.id2 in fz)}
if os.environ.get("SAND_BED_SLEEP"):
    # a bed at rest falls asleep; one grain kicked up wakes the sleepers around it
    import freezing
    case["scene"]["frozen_depth_m"] = 0.0
    case["scene"]["sleep_move_d50"] = 0.01
    _, _, coupled, frozen, collider = run_scene(case)
    fr = freezing.Freezer(case, collider, print)
    O.run(100, True)
    before = len(O.interactions)
    every = max(1, int(round(0.05 / O.dt)))   # the run's check interval, 0.05 s
    for _ in range(8):
        fr.check()
        O.run(every, True)
    asleep = set(fr.asleep)
    ids = list(asleep)
    near = [b for b in ids if abs(O.bodies[b].state.pos[0] - 0.025) < 3e-3
            and abs(O.bodies[b].state.pos[1] - 0.01) < 3e-3]
    mid = max(near, key=lambda b: O.bodies[b].state.pos[2])     # a surface grain off the pile
    out["sleep"] = {"grains": len(coupled), "asleep": len(asleep), "interactions_before": before,
                    "interactions_asleep": len(O.interactions),
                    "sleeper_pairs": sum(1 for i in O.interactions
                                         if i.id1 in asleep and i.id2 in asleep),
                    # sleepers with walls too (a sleeper mask unlike theirs let the
                    # collider pair them again after every check)
                    "static_pairs": sum(1 for i in O.interactions if i.isReal
                                        and not O.bodies[i.id1].dynamic
                                        and not O.bodies[i.id2].dynamic),
                    "sleepers_moved_max": 0.0}
    # a resumed run's freezer: the checkpoint's list tells sleepers from frozen grains
    # (both carry the same mask)
    again = freezing.Freezer(case, collider, print, asleep_ids=sorted(fr.asleep))
    out["sleep"]["resumed_same"] = (again.asleep == fr.asleep
                                    and sorted(again.frozen) == sorted(fr.frozen)
                                    and again.moving == fr.moving)
    out["sleep"]["resumed_unnamed_asleep"] = len(
        freezing.Freezer(case, collider, print).asleep)
    rest = [b for b in coupled if O.bodies[b].dynamic]   # the kick is then the only motion
    for b in rest:
        fr._put_to_sleep(b)
    fr._drop_static_pairs(rest)
    fr._fresh_collider()
    out["sleep"]["static_pairs_all_asleep"] = sum(
        1 for i in O.interactions if not O.bodies[i.id1].dynamic and not O.bodies[i.id2].dynamic)
    ids = list(fr.asleep)
    start = {b: O.bodies[b].state.pos for b in ids}
    b = O.bodies[mid]                     # the kick: wake one surface grain, throw it up
    fr._make_dynamic(b)
    fr.asleep.discard(mid)
    fr.moving.add(mid)
    fr.last_pos[mid] = b.state.pos
    b.state.vel = (0, 0, 0.2)
    O.run(every // 4, True)
    fr.check()
    woke = [i for i in ids if i != mid and i not in fr.asleep]
    out["sleep"].update({
        "kicked_xy": list(start[mid])[:2],
        "woke_xy": [list(start[i])[:2] for i in woke],
        "sleepers_moved_max": max((O.bodies[i].state.pos - start[i]).norm()
                                  for i in fr.asleep if i in start),
        "counts": fr.counts()})
    O.run(100, True)
    out["sleep"]["woken_contacts"] = sum(1 for i in O.interactions if i.isReal and
                                         (i.id1 in set(woke) or i.id2 in set(woke)))
    # waking by the flow: a fluid force on one sleeper far from the kick, added
    # where FoamCoupling adds it (between before_fluid and the integrator)
    from yadeimport import PyRunner
    fr.wake_force = 0.3
    kx, ky = start[mid][0], start[mid][1]
    target = max(fr.asleep, key=lambda i: (O.bodies[i].state.pos[0] - kx) ** 2
                 + (O.bodies[i].state.pos[1] - ky) ** 2 + 1e3 * O.bodies[i].state.pos[2])
    r = O.bodies[target].shape.radius
    weight = fr.buoyant_weight_per_m3 * 4.0 / 3.0 * math.pi * r ** 3
    base = list(O.engines)
    def one_step(force):
        fluid = "O.forces.addF(%d, (%r, 0, 0))" % (target, force)
        O.engines = base[:-1] + [PyRunner(command="fr.before_fluid()", iterPeriod=1),
                                 PyRunner(command=fluid, iterPeriod=1), base[-1],
                                 PyRunner(command="fr.check()", iterPeriod=1)]
        O.run(1, True)
        O.engines = base
    globals()["fr"] = fr
    one_step(0.0)                          # first check asleep: the reference force
    one_step(0.2 * weight)                 # below the threshold: stays asleep
    out["sleep"]["flow_below_threshold_asleep"] = target in fr.asleep
    asleep_before = set(fr.asleep)
    by_flow_before = fr.woke_by_flow
    one_step(0.5 * weight)
    out["sleep"].update({
        "flow_target_awake": target not in fr.asleep,
        "flow_woke_others": sorted(asleep_before - set(fr.asleep) - {target})[:20],
        "woke_by_flow": fr.woke_by_flow - by_flow_before})

if os.environ.get("SAND_BED_DEEP_SLEEP"):
    # scene.sleep_exclusion_depth_m: the whole bed inside the exclusion, so only grains
    # deeper than the depth below the surface around may sleep; then a hole dug through
    # the awake grains leaves the sleepers under it at the surface, and they wake
    import freezing
    depth = float(os.environ["SAND_BED_DEEP_SLEEP"])
    deep = dict(case, scene=dict(case["scene"], frozen_depth_m=0.0, sleep_move_d50=0.01,
                                 sleep_exclusion_radius_m=1.0,
                                 sleep_exclusion_depth_m=depth))
    _, _, coupled, _, collider = run_scene(deep)
    fr = freezing.Freezer(deep, collider, print)
    O.run(100, True)
    every = max(1, int(round(0.05 / O.dt)))
    for _ in range(8):
        fr.check()
        O.run(every, True)
    fr.check()     # and once more at once: no grain has moved since, so the dig below
                   # is the only change the next check sees (no waking by motion)
    # the freezer's columns: 2 d50 wide, from the bed's upstream end
    h, x0 = 2.0 * deep["grains"]["diameter_m"], deep["scene"]["bed_x_range_m"][0]
    col = lambda b: (math.floor((O.bodies[b].state.pos[0] - x0) / h),
                     math.floor(O.bodies[b].state.pos[1] / h))
    top = lambda b: O.bodies[b].state.pos[2] + O.bodies[b].shape.radius

    def min_depth_below_own_column():
        """How far the shallowest sleeper lies below the highest grain of its column."""
        highest = {}
        for b in coupled:
            if O.bodies[b] is not None:
                highest[col(b)] = max(highest.get(col(b), -1.0), top(b))
        return min((highest[col(b)] - top(b) for b in fr.asleep), default=None)

    asleep = set(fr.asleep)
    out["deep_sleep"] = {
        "grains": len(coupled), "asleep": len(asleep), "deep_asleep": len(fr.deep_asleep),
        "min_depth_below_own_column": min_depth_below_own_column()}
    # the hole: 8 x 8 mm around the sleeper nearest to the sleepers' centroid (where the
    # bed sleeps depends on where it still settles)
    cx = sum(O.bodies[b].state.pos[0] for b in asleep) / max(1, len(asleep))
    cy = sum(O.bodies[b].state.pos[1] for b in asleep) / max(1, len(asleep))
    mid = min(asleep, key=lambda b: (O.bodies[b].state.pos[0] - cx) ** 2
              + (O.bodies[b].state.pos[1] - cy) ** 2)
    mx, my = O.bodies[mid].state.pos[0], O.bodies[mid].state.pos[1]
    hole = (mx - 4e-3, mx + 4e-3, my - 4e-3, my + 4e-3)
    inside = lambda p: hole[0] <= p[0] <= hole[1] and hole[2] <= p[1] <= hole[3]
    under = [b for b in asleep if inside(O.bodies[b].state.pos)]
    for b in list(coupled):
        if O.bodies[b].dynamic and inside(O.bodies[b].state.pos):
            O.bodies.erase(b)
    fr.check()
    woke = [b for b in asleep if b not in fr.asleep]
    out["deep_sleep"].update({
        "min_depth_after_dig": min_depth_below_own_column(),
        "under_hole": len(under), "under_hole_awake": sum(1 for b in under if b not in fr.asleep),
        "hole": hole, "woke_xy": [list(O.bodies[b].state.pos)[:2] for b in woke],
        "asleep_xy": [list(O.bodies[b].state.pos)[:2] for b in fr.asleep][:2000]})
    # waking by motion, near the pile, is by contact: shift a moving grain that
    # touches deep sleepers by 0.1 d50 (5x the threshold is 0.05 d50), in place, so that
    # its contacts are still there at the check; those sleepers wake, hardly any other
    pairs = [(i.id1, i.id2) if O.bodies[i.id1].dynamic else (i.id2, i.id1)
             for i in O.interactions if i.isReal and O.bodies[i.id1].dynamic
             != O.bodies[i.id2].dynamic and {i.id1, i.id2} & fr.deep_asleep]
    kick = pairs[0][0]
    touched = {j for k, j in pairs if k == kick}
    others = set(fr.deep_asleep) - touched
    p = O.bodies[kick].state.pos
    O.bodies[kick].state.pos = (p[0] + 0.1 * deep["grains"]["diameter_m"], p[1], p[2])
    fr.check()
    out["deep_sleep"].update({"touched": len(touched),
                              "touched_awake": sum(1 for j in touched if j not in fr.asleep),
                              "others": len(others),
                              "others_awake": sum(1 for j in others if j not in fr.asleep)})

if os.environ.get("SAND_BED_WALL_TILES"):
    # the same tile deposited between walls (the first tiled beds), for contrast
    t0 = time.time()
    walls, _ = sand_bed._tiled(case, sand_bed._tile(case), periodic=False)
    out["wall_tiles"] = os.path.join(os.environ["SAND_BED_CACHE"], "wall-tiles.csv")
    open(out["wall_tiles"], "w").write(sand_bed._csv_text(walls))
    out["wall_tiles_s"] = time.time() - t0

out["cut_settle"] = info.get("stats", {}).get("cut_settle")
if os.environ.get("SAND_BED_RESETTLE"):
    # the settled bed's cut faces settled once more: what still moves
    out["resettle"] = sand_bed._cut_settled(case, grains, {"deposit_wall_s": 0.0})[1][
        "cut_settle"]
    # for contrast, the faces of the bed as cut at its thickness settled without headroom
    plain = dict(case, scene=dict(case["scene"], bed_cut_settle_d50=0.0))
    as_cut = sand_bed.load_or_deposit(plain, os.environ["SAND_BED_CACHE"])[0]
    after = sand_bed.settle_cut_faces(case, as_cut, case["scene"]["bed_cut_settle_d50"],
                                      sand_bed._pile_circle(case))[0]
    out["settled_at_thickness"] = os.path.join(os.environ["SAND_BED_CACHE"], "at-T.csv")
    open(out["settled_at_thickness"], "w").write(sand_bed._csv_text(after))

print("RESULT " + json.dumps(out), flush=True)
'''


def _yade(tmp_path, case, cache, add=False, timeout=240, wake=None, sleep=False,
          wall_tiles=False, resettle=False, deep_sleep=None):
    if not Path("/usr/bin/yade-double").exists():
        pytest.fail("YADE is not installed (/usr/bin/yade-double); run `make deps`")
    from scour.launch.environment import yadeimport_link as _yadeimport_link
    _yadeimport_link()
    (tmp_path / "case.json").write_text(json.dumps(case))
    (tmp_path / "driver.py").write_text(DRIVER)
    env = dict(os.environ, PYTHONPATH=f"{ROOT / 'build' / 'yadeimport'}:{ROOT}",
               SCOUR_ROOT=str(ROOT), SAND_BED_CASE=str(tmp_path / "case.json"),
               SAND_BED_CACHE=str(cache), OMP_NUM_THREADS="1")
    if add:
        env["SAND_BED_ADD"] = "1"
    if wake:
        env["SAND_BED_WAKE"] = ",".join(str(v) for v in wake)
    if sleep:
        env["SAND_BED_SLEEP"] = "1"
    if deep_sleep:
        env["SAND_BED_DEEP_SLEEP"] = str(deep_sleep)
    if wall_tiles:
        env["SAND_BED_WALL_TILES"] = "1"
    if resettle:
        env["SAND_BED_RESETTLE"] = "1"
    r = subprocess.run([YADE_PYTHON, "-u", str(tmp_path / "driver.py")], env=env,
                       capture_output=True, text=True, timeout=timeout, cwd=tmp_path)
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")]
    assert r.returncode == 0 and lines, \
        f"YADE driver failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return json.loads(lines[-1][len("RESULT "):])


@pytest.fixture(scope="module")
def bed(tmp_path_factory):
    """Deposit once (a cache miss), then call again (a hit) and build a run scene."""
    tmp = tmp_path_factory.mktemp("sand_bed")
    cache = tmp / "cache"
    first = _yade(tmp, CASE, cache)
    second = _yade(tmp, CASE, cache, add=True)
    grains = sand_bed._read_csv(first["info"]["path"])
    return {"first": first, "second": second, "grains": grains, "cache": cache}


def test_deposited_bed_is_flat_at_the_thickness(bed):
    g, d50, T = bed["grains"], CASE["grains"]["diameter_m"], CASE["scene"]["bed_thickness_m"]
    info = bed["first"]["info"]
    print(f"deposition: {info['grains']} grains, {info['deposit_wall_s']:.1f} s wall")
    assert 2500 < len(g) < 5000
    tops = [t for _, _, t in sand_bed.surface(CASE, g, cell_d50=2.0, clear_d50=1.0)]
    print(f"surface (2 d50 cells, > 1 d50 from the pile): {min(tops) * 1e3:.3f} .. "
          f"{max(tops) * 1e3:.3f} mm, mean {sum(tops) / len(tops) * 1e3:.3f} mm, T = {T * 1e3} mm")
    assert all(abs(t - T) <= d50 for t in tops)
    assert abs(sum(tops) / len(tops) - T) < 0.5 * d50
    # inside the bed region, above the floor
    x0, x1 = CASE["scene"]["bed_x_range_m"]
    W = CASE["domain"]["max_m"][1]
    for x, y, z, r in g:
        assert x0 <= x - 0.9 * r and x + 0.9 * r <= x1 and 0.9 * r <= y <= W - 0.9 * r
        assert z >= 0.9 * r


def test_no_grain_inside_the_pile(bed):
    R, xp = 0.5 * CASE["pile"]["diameter_m"], CASE["pile"]["x_m"]
    yp = 0.5 * CASE["domain"]["max_m"][1]
    gap = min((math.hypot(x - xp, y - yp) - R - r) / r for x, y, z, r in bed["grains"])
    near = sum(1 for x, y, z, r in bed["grains"] if math.hypot(x - xp, y - yp) < R + 2 * r)
    print(f"closest grain to the pile: centre at R + r {gap:+.4f} r; {near} grains touching it")
    assert gap > -0.05          # contact overlap of the soft test grains (t_c = 1 ms)
    assert near > 20            # the bed does reach the pile


def test_second_call_is_a_cache_hit_with_the_same_grains(bed):
    first, second = bed["first"], bed["second"]
    assert first["info"]["cache"] == "miss" and second["info"]["cache"] == "hit"
    assert first["info"]["key"] == second["info"]["key"] == sand_bed.bed_key(CASE)
    assert second["info"]["path"] == first["info"]["path"]
    assert Path(first["info"]["path"]).name == f"bed-{sand_bed.bed_key(CASE)}.csv"
    assert second["info"]["grains"] == first["info"]["grains"] == len(bed["grains"])
    print(f"miss {first['call_s']:.2f} s, hit {second['call_s']:.3f} s")
    # the hit read the file: no deposition ran and none was timed
    assert first["deposit_calls"] == 1 and second["deposit_calls"] == 0
    assert first["info"]["deposit_wall_s"] > 0 and second["info"]["deposit_wall_s"] == 0
    # the deposition left the caller's scene and time step alone
    assert first["caller_scene"] == [1, 1, 1.234e-5]
    assert second["caller_scene"] == [1, 1, 1.234e-5]
    meta = json.loads(Path(first["info"]["path"]).with_suffix(".json").read_text())
    assert meta["parameters"] == sand_bed.bed_parameters(CASE)


def test_bed_in_a_run_scene_with_frozen_deep_layers(bed):
    a = bed["second"]["add"]
    T, depth = CASE["scene"]["bed_thickness_m"], CASE["scene"]["frozen_depth_m"]
    print(a)
    assert a["coupled"] + a["frozen"] == len(bed["grains"])
    assert a["frozen"] > 0.3 * len(bed["grains"]) and a["coupled"] > 0.2 * len(bed["grains"])
    assert a["frozen_tops_max"] < T - depth <= a["coupled_tops_min"]
    assert a["frozen_moved_max"] == 0.0
    assert a["frozen_frozen"] == 0 and a["static_static"] == 0 and a["frozen_other"] > 0
    assert a["walls"] == 4 and a["wall_x"] == [CASE["scene"]["bed_x_range_m"][0]]
    assert a["pile_z_top"] == pytest.approx(CASE["domain"]["max_m"][2])
    assert a["pile_facets"] % 2 == 0 and a["pile_facets"] >= 32
    # with scene.frozen_exclusion_radius_m = 0.02 m none is frozen that close to the axis
    assert 0 < a["frozen_excluded"] < a["frozen"] and a["frozen_ex_closest_m"] >= 0.02


def test_key_changes_with_the_bed_only():
    key = sand_bed.bed_key(CASE)
    for sec, name, value in [("grains", "diameter_m", 1.6e-3), ("grains", "diameter_spread", 0.2),
                             ("grains", "friction", 0.4), ("grains", "rho_kg_m3", 2500.0),
                             ("grains", "contact_time_s", 2e-3), ("grains", "restitution", 0.6),
                             ("scene", "bed_thickness_m", 7e-3),
                             ("scene", "bed_x_range_m", [0.01, 0.071]), ("scene", "seed", 8),
                             ("pile", "diameter_m", 0.021), ("pile", "x_m", 0.041),
                             ("run", "gravity_m_s2", [0.0, 0.0, -9.8])]:
        c = copy.deepcopy(CASE)
        c[sec][name] = value
        assert sand_bed.bed_key(c) != key, (sec, name)
    c = copy.deepcopy(CASE)
    c["domain"]["max_m"][1] = 0.041
    assert sand_bed.bed_key(c) != key
    # neither the flow, the run time, the fluid, the freezing nor the mesh
    c = copy.deepcopy(CASE)
    c["flow"]["mean_velocity_m_s"] = 0.5
    c["run"]["end_time_s"] = 3.0
    c["fluid"]["mu_Pa_s"] = 2e-3
    c["scene"]["frozen_depth_m"] = 1e-3
    c["domain"]["max_m"][0] = 0.09
    c["domain"]["max_m"][2] = 0.05
    c["domain"]["cells"] = [20, 20, 20]
    assert sand_bed.bed_key(c) == key


def test_a_relaxed_bed_has_a_key_of_its_own_and_shares_its_deposition():
    """scene.bed_relax: the relaxed bed is keyed by the run's contact time and the
    deposition's (scene.bed_contact_time_s); the bed it relaxes keeps the deposition's
    own key, so runs at other contact times share it."""
    key = sand_bed.bed_key(CASE)
    t_bed = CASE["grains"]["contact_time_s"]
    relaxed = copy.deepcopy(CASE)
    relaxed["scene"]["bed_relax"] = True
    assert sand_bed.bed_key(relaxed) != key
    softer = copy.deepcopy(relaxed)
    softer["grains"]["contact_time_s"] = 2.5 * t_bed
    softer["scene"]["bed_contact_time_s"] = t_bed
    plain = copy.deepcopy(CASE)
    plain["grains"]["contact_time_s"] = 2.5 * t_bed
    assert len({sand_bed.bed_key(c) for c in (CASE, relaxed, softer, plain)}) == 4
    # the deposition reads the bed's time (its material and its step), not relaxed
    for c in (relaxed, softer):
        deposited = sand_bed._as_deposited(c)
        assert deposited["grains"]["contact_time_s"] == t_bed
        assert sand_bed.critical_step(deposited) == sand_bed.critical_step(CASE)
        assert sand_bed.bed_key(deposited) == key
    # bed_contact_time_s the grains' own changes nothing
    same = copy.deepcopy(CASE)
    same["scene"]["bed_contact_time_s"] = t_bed
    assert sand_bed.bed_key(same) == key


def test_a_relaxed_bed_starts_from_the_cached_deposition_and_sinks_into_softer_contacts(
        bed, tmp_path):
    """scene.bed_relax with 2.5x softer grains than the bed was deposited with: the
    deposition is found in the cache (not deposited again), the same grains are
    settled again and sink by the softer overlaps, and the relaxed bed is cached."""
    relaxed = copy.deepcopy(CASE)
    relaxed["scene"].update(kind="sand_bed", bed_relax=True,
                            bed_contact_time_s=CASE["grains"]["contact_time_s"])
    relaxed["grains"]["contact_time_s"] = 2.5 * CASE["grains"]["contact_time_s"]
    first = _yade(tmp_path, relaxed, bed["cache"])
    assert first["info"]["cache"] == "miss" and first["deposit_calls"] == 0
    assert first["info"]["key"] == sand_bed.bed_key(relaxed) != sand_bed.bed_key(CASE)
    after = sand_bed._read_csv(first["info"]["path"])
    assert [g[3] for g in after] == [g[3] for g in bed["grains"]]
    sank = sorted(a[2] - b[2] for a, b in zip(bed["grains"], after))
    # these grains are soft (g t_c^2 / d50 = 0.04 at 2.5 ms): overlaps of a few % of d50
    # a contact, summed down the bed's 4 layers; a quarter grain would be a collapse
    assert 0 < sank[len(sank) // 2] < 0.25 * CASE["grains"]["diameter_m"]
    stats = json.loads(Path(first["info"]["path"][:-4] + ".json").read_text())["stats"]
    assert stats["deposited_bed_key"] == sand_bed.bed_key(CASE)
    assert stats["relax"]["time_s"] >= sand_bed.RELAX_CONTACT_TIMES * relaxed["grains"][
        "contact_time_s"]
    assert _yade(tmp_path, relaxed, bed["cache"])["info"]["cache"] == "hit"


def test_a_bed_thinner_than_three_grains_is_refused(tmp_path):
    c = copy.deepcopy(CASE)
    c["scene"]["bed_thickness_m"] = 2 * c["grains"]["diameter_m"]
    with pytest.raises(CaseError, match=r"scene\.bed_thickness_m = 0\.003 m .*3 grain layers"):
        sand_bed.check(c)
    # and deposit() itself refuses it in YADE, before building anything
    from scour.launch.environment import yadeimport_link
    yadeimport_link()                     # build/yadeimport/, as any YADE run makes it
    r = subprocess.run(
        [YADE_PYTHON, "-c", "import json, os, sys; sys.path.insert(0, 'yade_scripts'); "
         "from yadeimport import O; import sand_bed; "
         "sand_bed.deposit(json.loads(os.environ['C']))"],
        cwd=ROOT, capture_output=True, text=True, timeout=60,
        env=dict(os.environ, C=json.dumps(c), PYTHONPATH=f"{ROOT / 'build' / 'yadeimport'}:{ROOT}"))
    assert r.returncode != 0
    assert "CaseError: scene.bed_thickness_m = 0.003 m is thinner than 3 grain layers" in r.stderr


@pytest.mark.parametrize("x_m, match", [(0.015, r"pile\.x_m = 0\.015 m .*outside the bed"),
                                        (0.065, r"pile\.x_m = 0\.065 m .*outside the bed")])
def test_a_pile_outside_the_bed_is_refused(x_m, match):
    c = copy.deepcopy(CASE)
    c["pile"]["x_m"] = x_m
    with pytest.raises(CaseError, match=match):
        sand_bed.check(c)


def test_a_tiled_bed_has_the_whole_beds_grains_and_no_overlaps(bed, tmp_path):
    """scene.bed_tile_m: one 20 x 20 mm tile deposited, repeated 3 x 2 over the bed."""
    import numpy as np
    case = copy.deepcopy(CASE)
    case["scene"]["bed_tile_m"] = [0.02, 0.02]
    assert sand_bed.bed_key(case) != sand_bed.bed_key(CASE)
    out = _yade(tmp_path, case, tmp_path / "cache")
    g = np.array(sand_bed._read_csv(out["info"]["path"]))
    n_whole = len(bed["grains"])
    print(f"tiled bed: {len(g)} grains (whole-bed deposition: {n_whole})")
    assert abs(len(g) - n_whole) < 0.1 * n_whole
    x, y, z, r = g.T
    d = np.sqrt((x[:, None] - x) ** 2 + (y[:, None] - y) ** 2 + (z[:, None] - z) ** 2)
    overlap = (r[:, None] + r - d) / np.minimum(r[:, None], r)
    np.fill_diagonal(overlap, -1.0)
    print(f"largest overlap {overlap.max():.3f} r")
    assert overlap.max() < 0.05          # contact overlap only, also across the seams
    R, xp, yp = 0.5 * CASE["pile"]["diameter_m"], CASE["pile"]["x_m"], 0.02
    assert (np.hypot(x - xp, y - yp) - R - r).min() > -0.05 * r.max()
    x0, x1 = CASE["scene"]["bed_x_range_m"]
    assert (x - 0.95 * r).min() >= x0 and (x + 0.95 * r).max() <= x1   # wall overlap
    d50, T = CASE["grains"]["diameter_m"], CASE["scene"]["bed_thickness_m"]
    tops = [t for _, _, t in sand_bed.surface(CASE, g.tolist(), cell_d50=2.0, clear_d50=1.0)]
    assert all(abs(t - T) <= d50 for t in tops)


# A bed of 3 x 3 periodic 20 x 20 mm tiles (655 grains each; about 5,000 in the bed)
# with a small pile inside the middle column's last tile, clear of the seams: the seam
# strips see no pile.
SEAM_CASE = copy.deepcopy(CASE)
SEAM_CASE["domain"]["max_m"][1] = 0.06
SEAM_CASE["scene"].update(bed_x_range_m=[0.0, 0.06], bed_tile_m=[0.02, 0.02])
SEAM_CASE["pile"].update(diameter_m=0.006, x_m=0.05)


@pytest.fixture(scope="module")
def seam_beds(tmp_path_factory):
    """The periodic tiled bed (load_or_deposit) and the same tile deposited between
    walls and repeated (the first tiled beds), for contrast."""
    tmp = tmp_path_factory.mktemp("seams")
    out = _yade(tmp, SEAM_CASE, tmp / "cache", wall_tiles=True)
    print(f"periodic tile + assembly {out['info']['deposit_wall_s']:.1f} s, "
          f"tile between walls + assembly {out['wall_tiles_s']:.1f} s")
    return {"periodic": sand_bed._read_csv(out["info"]["path"]),
            "walls": sand_bed._read_csv(out["wall_tiles"]), "cache": tmp / "cache"}


def _seams(grains):
    s, d50 = SEAM_CASE["scene"], SEAM_CASE["grains"]["diameter_m"]
    pile = (SEAM_CASE["pile"]["x_m"], 0.03, 0.5 * SEAM_CASE["pile"]["diameter_m"])
    return sand_bed.seam_strips(grains, s["bed_tile_m"], s["bed_x_range_m"], 0.06,
                                s["bed_thickness_m"], d50, pile)


def _show(name, st):
    for k, v in st.items():
        i = v["interior"]
        print(f"{name} {k}-seams: phi {v['seam']['phi']:.3f} against {i['phi_mean']:.3f} "
              f"+- {i['phi_std']:.3f} (z {v['z_phi']:+.2f}), top {v['seam']['top'] * 1e3:.3f} "
              f"against {i['top_mean'] * 1e3:.3f} +- {i['top_std'] * 1e3:.3f} mm "
              f"(z {v['z_top']:+.2f}), {i['n']} interior strips")


def test_periodic_tiles_have_no_visible_seams(seam_beds):
    """Solid fraction and surface height of the 1 d50 strips straddling the seams are
    within the spread of the strips inside the tiles (|z| < 3 standard deviations);
    the same measure finds the seams of tiles deposited between walls."""
    st = _seams(seam_beds["periodic"])
    _show("periodic", st)
    walls = _seams(seam_beds["walls"])
    _show("walls", walls)
    for k in "xy":
        assert st[k]["interior"]["n"] >= 8
        assert abs(st[k]["z_phi"]) < 3 and abs(st[k]["z_top"]) < 3, k
        # the measure can fail: a wall-flat seam is far looser than the bulk
        assert walls[k]["z_phi"] < -3, k


def test_periodic_tiles_do_not_overlap_across_seams(seam_beds):
    """No two grains on either side of a seam overlap by more than the contact overlap
    of these soft grains, and grains do touch across every seam (no gap)."""
    import numpy as np
    g = np.array(seam_beds["periodic"])
    reach = 2 * g[:, 3].max()
    for axis, s in [(0, 0.02), (0, 0.04), (1, 0.02), (1, 0.04)]:
        a = g[(g[:, axis] < s) & (g[:, axis] > s - reach)]
        b = g[(g[:, axis] >= s) & (g[:, axis] < s + reach)]
        d = np.sqrt(((a[:, None, :3] - b[None, :, :3]) ** 2).sum(-1))
        ov = (a[:, None, 3] + b[None, :, 3] - d) / np.minimum(a[:, None, 3], b[None, :, 3])
        print(f"seam {'xy'[axis]} = {s}: largest overlap {ov.max():.4f} r, "
              f"{(ov > 0).sum()} pairs in contact")
        assert ov.max() < 0.05
        assert (ov > 0).sum() > 20


def _face_deficit(case, grains, pile):
    """The bed surface's mean height in the interior (6 d50 or more from every cut
    face) minus its mean in the cells next to a face (centre within 2 d50 of one), m."""
    import numpy as np
    d50 = case["grains"]["diameter_m"]
    cells = sand_bed.surface(case, [tuple(g) for g in grains], cell_d50=2.0, clear_d50=0.0)
    gap = np.array([sand_bed._cut_face_gap(x, y, 0.0, 0.0, 0.06, 0.06, pile)
                    for x, y, _ in cells])
    top = np.array([t for *_, t in cells])
    seen = top > 0.0                        # cells wholly inside the pile hold no grain
    return top[seen & (gap >= 6 * d50)].mean() - top[seen & (gap < 2 * d50)].mean()


def test_cut_faces_settle_into_the_voids_and_then_rest(seam_beds, tmp_path):
    """scene.bed_cut_settle_d50: the grains near the tiled bed's cut faces (walls, ends,
    pile) settle against them, in a bed CUT_HEADROOM_D50 thicker, cut to the thickness
    after: the faces start as high as the interior, where a settle of the bed as cut at
    its thickness leaves them low. The grains farther in keep their places exactly;
    settled once, the faces rest: a second settle moves their grains far less."""
    import numpy as np
    case = copy.deepcopy(SEAM_CASE)
    case["scene"]["bed_cut_settle_d50"] = 3.0
    assert sand_bed.bed_key(case) != sand_bed.bed_key(SEAM_CASE)
    out = _yade(tmp_path, case, seam_beds["cache"], resettle=True)
    first, again = out["cut_settle"], out["resettle"]
    print(f"first settle: {first['moving']} grains, moved median {first['moved_median_m']:.3g}"
          f" max {first['moved_max_m']:.3g} m in {first['wall_s']:.1f} s, {first['trimmed']} "
          f"trimmed; again: median {again['moved_median_m']:.3g} max "
          f"{again['moved_max_m']:.3g} m")
    # one deposition: the thicker bed (the one at the thickness is the fixture's)
    assert out["info"]["cache"] == "miss" and out["deposit_calls"] == 1
    d50, T = case["grains"]["diameter_m"], case["scene"]["bed_thickness_m"]
    thick_case = sand_bed._uncut_case(case)
    assert thick_case["scene"]["bed_thickness_m"] == pytest.approx(
        T + sand_bed.CUT_HEADROOM_D50 * d50)
    thick = np.array(sand_bed._read_csv(
        seam_beds["cache"] / f"bed-{sand_bed.bed_key(thick_case)}.csv"))
    cut = np.array(sand_bed._read_csv(out["info"]["path"]))
    assert len(cut) == len(thick) - first["trimmed"] and first["trimmed"] > 0
    assert (cut[:, 2] + cut[:, 3]).max() <= T
    pile = (case["pile"]["x_m"], 0.03, 0.5 * case["pile"]["diameter_m"])
    gap = np.array([sand_bed._cut_face_gap(x, y, r, 0.0, 0.06, 0.06, pile)
                    for x, y, _, r in thick])
    shell = (3.0 + sand_bed.CUT_SHELL_D50) * d50
    inner = (gap >= shell) & (thick[:, 2] + thick[:, 3] <= T)
    assert inner.sum() > 0.2 * len(thick)
    cut_gap = np.array([sand_bed._cut_face_gap(x, y, r, 0.0, 0.06, 0.06, pile)
                        for x, y, _, r in cut])
    key = lambda a: a[np.lexsort(a.T[::-1])]            # noqa: E731
    assert np.array_equal(key(cut[cut_gap >= shell]), key(thick[inner]))
    assert first["moving"] == int((gap < 3.0 * d50).sum())
    # the voids close: the first settle moves its grains by a tenth of a grain (median;
    # measured 0.15 d50 on the bed at its thickness), the second hardly (0.002 d50; its
    # largest move, a rattler's, is 0.4 of the first's largest, so the median is the measure)
    assert first["moved_median_m"] > 0.05 * d50
    assert again["moved_median_m"] < 0.1 * first["moved_median_m"]
    # the faces' surface against the interior's
    at_T = np.array(sand_bed._read_csv(out["settled_at_thickness"]))
    low_at_T, low = _face_deficit(case, at_T, pile), _face_deficit(case, cut, pile)
    print(f"faces below the interior: {low_at_T / d50:.3f} d50 settled at the thickness, "
          f"{low / d50:.3f} d50 settled with the headroom")
    assert low_at_T > 0.1 * d50
    assert abs(low) < 0.3 * low_at_T


def test_frozen_grains_wake_under_a_hole_and_get_their_contacts(bed, tmp_path):
    """yade_scripts/freezing.py: a hole dug to the frozen layer wakes the frozen
    grains under it (and its neighbour columns), and no others; woken grains move
    and touch their frozen neighbours at once (the collider re-sorts)."""
    hole = (0.055, 0.068, 0.002, 0.012)          # x0, x1, y0, y1: 13 x 10 mm, off the pile
    out = _yade(tmp_path, CASE, bed["cache"], wake=hole)["wake"]
    reach = 2 * 2.0 * CASE["grains"]["diameter_m"]     # two columns of 2 d50
    print({k: v for k, v in out.items() if k != "woken_xy"})
    assert out["second"] > 10
    far = [xy for xy in out["woken_xy"] if not (hole[0] - reach <= xy[0] <= hole[1] + reach
                                                and hole[2] - reach <= xy[1] <= hole[3] + reach)]
    assert not far, far[:5]
    assert out["woken_dynamic"] and out["woken_frozen_contacts"] > 0
    assert out["frozen_frozen"] == 0


def test_resting_grains_sleep_without_contacts_and_wake_next_to_motion(bed, tmp_path):
    """yade_scripts/freezing.py, scene.sleep_move_d50: a bed at rest falls asleep and
    its contacts among sleepers are gone (a static copy at the same id); one grain
    thrown up wakes the sleepers in the 27 cells around it, and no farther ones."""
    out = _yade(tmp_path, CASE, bed["cache"], sleep=True)["sleep"]
    print({k: v for k, v in out.items() if k != "woke_xy"})
    assert out["asleep"] > 0.4 * out["grains"]          # 0.4 s after placing: still settling
    assert out["sleeper_pairs"] == 0 and out["static_pairs_all_asleep"] == 0
    assert out["static_pairs"] == 0
    assert out["resumed_same"] and out["resumed_unnamed_asleep"] == 0
    assert out["interactions_asleep"] < 0.5 * out["interactions_before"]
    assert out["sleepers_moved_max"] == 0.0
    reach = 2 * 2.0 * CASE["grains"]["diameter_m"]     # the kicked grain's column +- one
    kx, ky = out["kicked_xy"]
    assert len(out["woke_xy"]) > 5
    far = [xy for xy in out["woke_xy"] if abs(xy[0] - kx) > reach or abs(xy[1] - ky) > reach]
    assert not far, far[:5]
    assert out["woken_contacts"] > 0
    # a fluid force change of 0.5 submerged weights (threshold 0.3) wakes that
    # sleeper alone; 0.2 does not
    assert out["flow_below_threshold_asleep"]
    assert out["flow_target_awake"] and out["woke_by_flow"] == 1
    assert out["flow_woke_others"] == []


def test_deep_grains_near_the_pile_sleep_and_wake_when_the_surface_comes_down(bed, tmp_path):
    """yade_scripts/freezing.py, scene.sleep_exclusion_depth_m: inside the sleep
    exclusion only grains deeper than the depth below the surface around them sleep
    (none of the surface layer does); digging the awake grains away above some of them
    wakes the sleepers the new surface came within the depth of, leaves the deeper ones
    asleep, and wakes no sleeper farther than a column from the hole."""
    d50 = CASE["grains"]["diameter_m"]
    depth = 1.0 * d50      # of this 4 d50 bed, the lower half or so may sleep
    out = _yade(tmp_path, CASE, bed["cache"], deep_sleep=depth)["deep_sleep"]
    print({k: v for k, v in out.items() if k not in ("woke_xy", "asleep_xy")})
    assert out["asleep"] > 0.05 * out["grains"]
    assert out["deep_asleep"] == out["asleep"]       # the exclusion covers the whole bed
    assert out["min_depth_below_own_column"] > depth
    assert out["under_hole"] > 10 and 10 < out["under_hole_awake"] <= out["under_hole"]
    assert out["min_depth_after_dig"] > depth
    x0, x1, y0, y1 = out["hole"]
    reach = 2 * 2.0 * d50                             # the hole's columns +- one
    far = [xy for xy in out["woke_xy"] if not (x0 - reach <= xy[0] <= x1 + reach
                                               and y0 - reach <= xy[1] <= y1 + reach)]
    assert not far, far[:5]
    # the kick: every deep sleeper it touched woke, almost no other (those whose
    # surface the kick itself lowered may, by depth)
    assert out["touched"] > 0 and out["touched_awake"] == out["touched"]
    assert out["others_awake"] < 0.05 * out["others"]
