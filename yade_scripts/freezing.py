# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Deep-bed freezing during a coupled sand-bed run: what the DEM may skip, and waking.

Grains whose top is more than scene.frozen_depth_m below the bed surface are
frozen by sand_bed.add_bed (Body.dynamic = False, group mask 1 | STATIC_MASK):
NewtonIntegrator skips them, and with sand_bed.exclude_frozen_pairs the collider
and the contact loop never see a frozen-frozen pair. They stay in the coupling:
the fluid must see the deep bed's solid fraction and its resistance (a frozen
layer left out of the exchange would read as open water under the bed).

Waking (``Freezer.wake``, on exchange iterations): the local surface of a column
(cells of COLUMN_D50 * d50) is the highest top of its moving grains; a frozen
grain wakes once it is within frozen_depth_m of the lowest local surface of its
own and the 8 neighbouring columns (a hole next door counts), or when its column
and neighbours have no moving grain left at all. A woken grain gets the group
mask 1 and dynamic = True; the collider is replaced by a fresh one, so the pairs
with its frozen neighbours, never created so far, are found at once.

Grains never freeze again: scour only takes the surface down. Nothing wakes while
the spin-up holds the bed (``paused``): its contact loop is off then.

Sleeping (scene.sleep_move_d50 > 0): a moving grain that moved less than
sleep_move_d50 * d50 over a check interval, twice running, with no grain moving more
than that in its own and the 26 neighbouring cells (cubes of COLUMN_D50 * d50), is
put to sleep: static like a frozen grain, with the same group mask 1 | STATIC_MASK
(the checkpoint lists the sleepers). It wakes as soon as a grain in those 27 cells moves more than
WAKE_FACTOR times the threshold (the activity spreads a cell per check, 2 d50 per
0.05 s), or by the depth rule. No grain sleeps within
scene.sleep_exclusion_radius_m of the pile axis (nor in the wake band) unless it lies
deeper than scene.sleep_exclusion_depth_m below the lowest local surface of its own and
the 8 neighbouring columns: such a deep sleeper also wakes once the surface comes down
to within that depth (the depth rule of the frozen grains), so near the pile every
grain close to the surface stays integrated. Sleepers count as the bed surface
for the depth rule. Cells rather than
columns: with columns every sleeper under a moving surface grain woke with it
(measured: docs/performance.md).

Waking by the flow (scene.sleep_wake_force > 0): a sleeper stays coupled, so the
fluid's force on it is known. ``before_fluid`` (a PyRunner just ahead of
FoamCoupling on check iterations) keeps each sleeper's force so far (contacts
only); the check at the end of the step subtracts it, which leaves the
hydrodynamic force alone. A sleeper wakes when that force has changed by more than
sleep_wake_force times its submerged weight since its first check asleep: the
scour hole or the horseshoe vortex reaching it, with no moving grain next to it.

Dropping the contacts among static grains: the collider never creates a pair of
two static bodies (the group mask: YADE skips a pair only when both masks are equal
and share avoidSelfInteractionMask, so frozen grains, sleepers, walls and pile
facets all carry exactly 1 | STATIC_MASK), but a contact that exists stays, and YADE
2023.02a's ``O.interactions.erase`` only resets it; the next step makes it real
again while the two spheres overlap (erase + insertAtId of a copy does no better:
the container keeps the old pair). So when grains fall asleep the freezer resets each
of their contacts with another static body, removes all non-real pairs
(``eraseNonReal``) and replaces the collider, whose first sort makes the potential
pairs of the moving grains again. Contacts with a moving grain keep their history.
Measured on the demo's 2.5 s state: 5,861 static-static contacts of 19,358 cost
the contact loop 9.3 -> 3.9 ms per step once dropped (docs/performance.md).

The checks walk the moving grains (``self.moving``) and the sleepers, not every
body, and the frozen grains by column, highest first (they never move).
"""
import math

from yadeimport import O, InsertionSortCollider

import sand_bed
import yade_timing

COLUMN_D50 = 2.0     # column width of the local surface, in d50
# A wake check costs a pass over the grains in Python (about 0.05 s at 2.4e4);
# the surface comes down about a grain in tenths of a second of scour.
WAKE_EVERY_EXCHANGES = 10
# Hysteresis: a neighbour's move above the sleep threshold keeps a grain awake, but
# only a move WAKE_FACTOR times larger wakes a sleeper. Without it the jitter of
# grains just woken (their contacts with sleepers start without tangential history)
# woke their neighbours in turn: 1,400 woke and 1,600 fell asleep at every check.
WAKE_FACTOR = 5.0
# Waking by the flow looks at the sleepers whose top is within this of their column's
# highest sleeper top: a grain buried deeper is shielded by the ones above it, which
# must move (and wake it by motion) first. At paper scale (3.9e5 grains, 5.9 d50 deep)
# this keeps the per-check force scan to the bed's top layers.
EXPOSED_D50 = 1.5
# Static grains far from every moving grain leave the collider (no bound): at paper
# scale its bounds update and sort over all 3.5e5 bodies took 2 s a run (measured,
# 38 runs in 800 steps). A static grain keeps its bound while a moving grain is in its
# block of BOUND_BLOCK_D50 on a side or the 26 around it: 1.6 mm of margin at 270 um,
# against at most 0.5 mm a grain moves in a check interval at 0.1 m/s.
BOUND_BLOCK_D50 = 6.0


class Freezer:
    def __init__(self, case, collider, log, asleep_ids=None):
        s = case["scene"]
        self.depth = float(s["frozen_depth_m"])
        self.d50 = float(case["grains"]["diameter_m"])
        self.x0 = float(s["bed_x_range_m"][0])
        self.h = COLUMN_D50 * self.d50
        self.collider = collider
        self.log = log
        self.woken = 0
        self.paused = False       # set while the spin-up holds every grain
        self.sleep_move = float(s.get("sleep_move_d50", 0.0)) * self.d50
        # no grain sleeps within this horizontal distance of the pile axis: the
        # scour hole, where the answer is, stays fully resolved
        self.awake_r = float(s.get("sleep_exclusion_radius_m", 0.0))
        # and none in the wake band behind it (the downstream shear layers reach
        # farther than the horseshoe vortex does ahead: docs/rigid-pile.md)
        self.awake_wake = float(s.get("sleep_exclusion_wake_m", 0.0))
        # but grains deeper than this below the local surface may sleep there too (0: none)
        self.awake_depth = float(s.get("sleep_exclusion_depth_m", 0.0))
        self.deep_asleep = set()   # sleepers inside that exclusion (woken by depth as well)
        self.pile_xy = sand_bed.pile_axis(case)
        self.slept = self.woke_from_sleep = self.woke_by_flow = 0
        # waking by the flow: hydrodynamic force change over submerged weight
        self.wake_force = float(s.get("sleep_wake_force", 0.0))
        g = math.sqrt(sum(float(v) ** 2 for v in case["run"]["gravity_m_s2"]))
        self.buoyant_weight_per_m3 = g * (float(case["grains"]["rho_kg_m3"])
                                          - float(case["fluid"]["rho_kg_m3"]))
        self.flow_change = None   # median, 99th percentile, max of the last check
        self.contact_force = {}   # sleeper id -> its force before FoamCoupling added
        self.fluid_force0 = {}    # sleeper id -> hydrodynamic force at its first check
        # static grains (spheres with the static bit) are asleep if the checkpoint
        # lists them so; the others are frozen
        spheres = [b for b in O.bodies
                   if b is not None and b.shape.__class__.__name__ == "Sphere"]
        named = set(asleep_ids or ())
        # the fixed base (scene.fixed_base_m) is neither frozen nor asleep: static for
        # good; only its bound is managed like theirs (none far from motion)
        fixed = [b for b in spheres if b.id not in named and sand_bed.is_fixed_base(case, b)]
        fixed_ids = {b.id for b in fixed}
        grains = [b for b in spheres if b.id not in fixed_ids]
        static = [b for b in grains if b.groupMask & sand_bed.STATIC_MASK]
        self.asleep = set()
        # sleepers by 3-D cell (waking by motion looks up the cells next to motion)
        # and by column (the column's sleeper top for the depth rule, and which
        # sleepers are exposed to the flow): kept as grains fall asleep and wake, so
        # a check costs what the moving grains cost, not what the bed costs
        self._sleep_cells, self._sleep_columns = {}, {}
        self._sleep_top, self._dirty_columns = {}, set()
        self._refreshed_columns = set()   # refreshed since the last wake(): it looks there
        self.exposed = set()
        self.frozen = [b.id for b in static if b.id not in named]
        for b in static:      # one static mask for all: see _put_to_sleep
            b.groupMask = 1 | sand_bed.STATIC_MASK
        for b in grains:      # the rest move: the integrator looks at these only
            if not b.groupMask & sand_bed.STATIC_MASK:
                b.groupMask = 1 | sand_bed.MOVING_MASK
        newton = next((e for e in O.engines if e.label == "newton"), None)
        if newton is not None:
            newton.mask = sand_bed.MOVING_MASK
        self.fixtures = [b.id for b in O.bodies        # walls and pile facets
                         if b is not None and b.shape.__class__.__name__ != "Sphere"]
        # the moving grains (neither frozen nor asleep): the checks walk these
        # rather than every body (a Python pass over 2e4 bodies is 0.05-0.1 s)
        self.moving = {b.id for b in grains} - set(self.frozen) - {b.id for b in static
                                                                   if b.id in named}
        for b in static:
            if b.id in named:
                self._index_sleeper(b)
        self._moving_columns = set()   # columns that held moving grains at the last wake
        self._first_wake = True
        # static grains by bound block, and those without a bound now
        self._block_statics = {}
        for i in self.frozen:
            self._add_block_static(O.bodies[i])
        for i in self.asleep:
            self._add_block_static(O.bodies[i])
        for b in fixed:
            self._add_block_static(b)
        self._unbounded = {b.id for b in static + fixed if not b.bounded}
        self._frozen_columns = None   # column -> [(top z, id)], highest first
        self.last_pos = {}        # moving grain id -> position at the last check
        self.quiet = set()        # moving grains quiet at the last check
        # columns that hold surface grains (moving or asleep; not the pile's inside):
        # only these can tell that the surface came down. Not the frozen ones: a
        # column cut by the side wall or the pile may hold a deep grain only, and
        # read as eroded to the floor it woke every frozen grain of its neighbours
        # (measured on the paper's bed: 34,356 at the release)
        frozen = set(self.frozen)
        self.bed_columns = {self._column(b.state.pos[0], b.state.pos[1]) for b in grains
                            if b.id not in frozen}

    def _column(self, x, y):
        return int(math.floor((x - self.x0) / self.h)), int(math.floor(y / self.h))

    # ------------------------------------------------------------ bounds
    def _block(self, p):
        h = BOUND_BLOCK_D50 * self.d50
        return (int(math.floor((p[0] - self.x0) / h)), int(math.floor(p[1] / h)),
                int(math.floor(p[2] / h)))

    def _add_block_static(self, b):
        self._block_statics.setdefault(self._block(b.state.pos), set()).add(b.id)

    def _remove_block_static(self, b):
        """b moves again: out of the static blocks, and bounded."""
        self._block_statics.get(self._block(b.state.pos), set()).discard(b.id)
        if b.id in self._unbounded:
            b.bounded = True
            self._unbounded.discard(b.id)

    def _update_bounds(self):
        """Bound the static grains near moving ones, unbind the rest; True if any
        changed (the collider must then be a fresh one)."""
        near = {(bx + a, by + c, bz + e)
                for bx, by, bz in {self._block(b.state.pos) for b in self._moving_bodies()}
                for a in (-1, 0, 1) for c in (-1, 0, 1) for e in (-1, 0, 1)}
        changed = 0
        for k, ids in self._block_statics.items():
            if k in near:
                for i in ids & self._unbounded:
                    O.bodies[i].bounded = True
                    self._unbounded.discard(i)
                    changed += 1
            else:
                for i in ids - self._unbounded:
                    b = O.bodies[i]
                    if b is None or b.dynamic:
                        continue
                    b.bounded = False
                    b.bound = None
                    self._unbounded.add(i)
                    changed += 1
        return changed > 0

    # ------------------------------------------------------------ sleeper index
    def _index_sleeper(self, b):
        """b is asleep: into the set and the cell and column indexes."""
        p = b.state.pos
        self.asleep.add(b.id)
        if not self._outside_exclusion(p):
            self.deep_asleep.add(b.id)
        self._sleep_cells.setdefault(self._cell(p), set()).add(b.id)
        k = self._column(p[0], p[1])
        self._sleep_columns.setdefault(k, set()).add(b.id)
        self._dirty_columns.add(k)

    def _unindex_sleeper(self, i):
        """Sleeper i woke (or was erased): out of the set and the indexes."""
        self.asleep.discard(i)
        self.deep_asleep.discard(i)
        self.exposed.discard(i)
        b = O.bodies[i]
        if b is None:
            return
        p = b.state.pos
        self._sleep_cells.get(self._cell(p), set()).discard(i)
        k = self._column(p[0], p[1])
        self._sleep_columns.get(k, set()).discard(i)
        self._dirty_columns.add(k)

    def _refresh_columns(self):
        """The sleeper top and the exposed sleepers of every column whose sleepers
        changed since the last call (sleepers do not move: the others stand)."""
        margin = EXPOSED_D50 * self.d50
        for k in self._dirty_columns:
            ids = [i for i in self._sleep_columns.get(k, ()) if i in self.asleep
                   and O.bodies[i] is not None]
            if not ids:
                self._sleep_top.pop(k, None)
                self._sleep_columns.pop(k, None)
                continue
            tops = [(O.bodies[i].state.pos[2] + O.bodies[i].shape.radius, i) for i in ids]
            top = max(t for t, _ in tops)
            self._sleep_top[k] = top
            for t, i in tops:
                if t > top - margin:
                    self.exposed.add(i)
                else:
                    self.exposed.discard(i)
        changed = self._dirty_columns
        self._dirty_columns = set()
        # before_fluid and the sleep check refresh too: wake() must still see these
        self._refreshed_columns |= changed
        return changed

    def _surface(self, bodies):
        """The bed surface by column (the highest top of its moving grains and
        sleepers) and the columns that hold moving grains."""
        top = {}
        for b in bodies:
            p, r = b.state.pos, b.shape.radius
            k = self._column(p[0], p[1])
            z = p[2] + r
            if z > top.get(k, -math.inf):
                top[k] = z
        moving_columns = set(top)
        self._refresh_columns()
        for k, z in self._sleep_top.items():
            if z > top.get(k, -math.inf):
                top[k] = z
        return top, moving_columns

    def _lowest_around(self, k, top):
        """The lowest surface of column k and its 8 neighbours (a hole next door
        counts); a bed column with no moving or sleeping grain left is -inf."""
        cx, cy = k
        return min((top.get(n, -math.inf) for n in
                    ((cx + a, cy + c) for a in (-1, 0, 1) for c in (-1, 0, 1))
                    if n in self.bed_columns), default=-math.inf)

    def _deep(self, b, top):
        """b's top lies more than sleep_exclusion_depth_m below the lowest surface
        around its column."""
        p = b.state.pos
        low = self._lowest_around(self._column(p[0], p[1]), top)
        return p[2] + b.shape.radius < low - self.awake_depth

    def fall_asleep_at_release(self):
        """scene.sleep_at_release: at the end of the spin-up the settled bed is at
        rest, so every moving grain outside scene.sleep_exclusion_radius_m starts
        asleep and wakes by the usual rules (motion next to it, the flow's force on
        it changing). Without this the whole bed is integrated for the two checks a
        grain needs to fall asleep: at paper scale (3.9e5 grains) that costs more
        than the scour itself.
        The depth rule runs first: its first pass wakes the frozen grains within
        frozen_depth_m of the rough surface's low points (a quarter of the frozen
        grains on the paper's bed), and those outside the radius sleep too."""
        self.wake(defer=True)
        bodies = self._moving_bodies()
        top = self._surface(bodies)[0] if self.awake_depth > 0 else None
        ids = [b.id for b in bodies if self._may_sleep(b, top)]
        for i in ids:
            self._put_to_sleep(i)
        # the grains left moving start from here: with no position at hand each one
        # would count as having moved (inf) and wake the sleepers next to it
        self.last_pos.update({b.id: b.state.pos for b in bodies if b.id in self.moving})
        self._drop_static_pairs(ids)
        self.slept += len(ids)
        self._update_bounds()
        self._fresh_collider()
        deep = (f", {len(self.deep_asleep)} asleep there more than {self.awake_depth:g} m "
                f"below the surface" if self.awake_depth > 0 else "")
        self.log(f"sleeping: {len(ids)} grains asleep at the release ({len(self.moving)} "
                 f"moving within {self.awake_r:g} m of the pile axis{deep}, "
                 f"{len(self.frozen)} frozen)")
        return len(ids)

    def before_fluid(self):
        """On check iterations, just ahead of FoamCoupling: each sleeper's force so
        far (its contacts), so that check() can tell the fluid's part."""
        if self.paused or self.wake_force <= 0:
            return
        f = O.forces.f
        self._refresh_columns()
        self.contact_force = {i: f(i) for i in self.exposed if i in self.asleep}

    def _woken_by_flow(self):
        """Sleepers whose hydrodynamic force changed by more than sleep_wake_force
        times their submerged weight since their first check asleep."""
        woke, f = [], O.forces.f
        ratios = []
        for i, fc in self.contact_force.items():
            if i not in self.asleep:
                continue
            fh = f(i) - fc
            f0 = self.fluid_force0.get(i)
            if f0 is None:
                self.fluid_force0[i] = fh
                continue
            r = O.bodies[i].shape.radius
            weight = self.buoyant_weight_per_m3 * 4.0 / 3.0 * math.pi * r ** 3
            ratio = (fh - f0).norm() / weight
            ratios.append(ratio)
            if ratio > self.wake_force:
                woke.append(i)
        self.contact_force = {}
        if ratios:
            ratios.sort()
            self.flow_change = (ratios[len(ratios) // 2], ratios[int(0.99 * (len(ratios) - 1))],
                                ratios[-1])
        return woke

    def check(self):
        """The periodic check: sleeping (if on), then waking by depth."""
        if self.paused:
            return 0
        changed = self.sleep_and_wake() if self.sleep_move > 0 else False
        woke = self.wake(defer=True)
        if self._update_bounds() or changed or woke:
            self._fresh_collider()
        return woke

    def _cell(self, p):
        """The 3-D cell (COLUMN_D50 * d50 on a side) of a position, for sleeping."""
        return (*self._column(p[0], p[1]), int(math.floor(p[2] / self.h)))

    def _may_sleep(self, b, top):
        """Outside the sleep exclusion, or inside it deeper than
        scene.sleep_exclusion_depth_m below the surface (top: _surface's columns)."""
        if self._outside_exclusion(b.state.pos):
            return True
        return self.awake_depth > 0 and self._deep(b, top)

    def _may_fall_asleep(self, b, top, busy_near, busy_ids):
        """A quiet grain may fall asleep where it may sleep (_may_sleep) and nothing next
        to it moved more than the threshold: no such grain in the 27 cells around, or,
        for a deep grain near the pile, none touching it."""
        if self._outside_exclusion(b.state.pos):
            return self._cell(b.state.pos) not in busy_near
        return (self.awake_depth > 0 and self._deep(b, top)
                and not self._touching((b.id,), busy_ids))

    @staticmethod
    def _touching(ids, among):
        """The grains of `among` in a real contact with any of ids."""
        found = set()
        for i in ids:
            for I in O.interactions.withBody(i):
                if I.isReal:
                    j = I.id2 if I.id1 == i else I.id1
                    if j in among:
                        found.add(j)
        return found

    def _outside_exclusion(self, p):
        """Outside scene.sleep_exclusion_radius_m of the pile axis, and outside the wake
        band (scene.sleep_exclusion_wake_m downstream, as wide as that circle)."""
        dx, dy = p[0] - self.pile_xy[0], p[1] - self.pile_xy[1]
        in_wake = 0.0 <= dx <= self.awake_wake and abs(dy) < self.awake_r
        return not in_wake and sand_bed.off_pile_axis(self.pile_xy, p[0], p[1], self.awake_r)

    def _make_dynamic(self, b):
        """A frozen or sleeping grain moves again: the moving bit, not the static one.
        Its mask still shares bit 1 with the static bodies (the collider pairs
        bodies whose masks share a bit) and differs from theirs (pairs of equal
        masks with the static bit are skipped)."""
        b.dynamic = True
        b.groupMask = 1 | sand_bed.MOVING_MASK
        self._remove_block_static(b)

    def _moving_bodies(self):
        """The moving grains' bodies; grains erased since (left the domain) drop out."""
        bodies = []
        for i in list(self.moving):
            b = O.bodies[i]
            if b is None:
                self.moving.discard(i)
            else:
                bodies.append(b)
        return bodies

    def sleep_and_wake(self):
        """Put quiet grains to sleep and wake sleepers next to motion; True if any changed.
        "Next to" is the 27 cells around a moving grain's cell: the grains under a
        moving surface grain stay asleep until the motion comes down to them. For the
        deep sleepers near the pile it is a contact: the 27 cells reach 2-4 d50 down,
        and the surface grains moving there after the release woke 10,466 of 14,276
        deep sleepers at the first check (scour-paper-medium, seed 1)."""
        active, busy, moves = set(), set(), {}
        active_ids, busy_ids = set(), set()
        bodies = self._moving_bodies()
        for b in bodies:
            p = b.state.pos
            q = self.last_pos.get(b.id)
            moved = math.inf if q is None else (p - q).norm()
            moves[b.id] = moved
            self.last_pos[b.id] = p
            if moved > self.sleep_move:
                busy.add(self._cell(p))
                busy_ids.add(b.id)
                if moved > WAKE_FACTOR * self.sleep_move:
                    active.add(self._cell(p))
                    active_ids.add(b.id)
        around = lambda cells: {(cx + a, cy + c, cz + e) for cx, cy, cz in cells
                                for a in (-1, 0, 1) for c in (-1, 0, 1) for e in (-1, 0, 1)}
        near, busy_near = around(active), around(busy)
        woke = [i for c in near for i in self._sleep_cells.get(c, ())
                if i in self.asleep and i not in self.deep_asleep]
        top = None
        if self.awake_depth > 0:
            # deep sleepers near the pile: touched by motion, or the surface has come
            # down to them (the grains above left between two checks)
            top = self._surface(bodies)[0]
            touched = self._touching(active_ids, self.deep_asleep)
            woke += sorted(touched)
            woke += [i for i in self.deep_asleep - touched if not self._deep(O.bodies[i], top)]
        by_motion = set(woke)
        by_flow = [i for i in self._woken_by_flow() if i not in by_motion] \
            if self.wake_force > 0 else []
        woke += by_flow
        for i in woke:
            b = O.bodies[i]
            self._make_dynamic(b)
            self._unindex_sleeper(i)
            self.moving.add(i)
            self.fluid_force0.pop(i, None)
            self.last_pos[i] = b.state.pos
        quiet_now = {i for i, m in moves.items() if m <= self.sleep_move}
        sleep = [i for i in quiet_now & self.quiet
                 if self._may_fall_asleep(O.bodies[i], top, busy_near, busy_ids)]
        for i in sleep:
            self._put_to_sleep(i)
        self._drop_static_pairs(sleep)
        self.quiet = quiet_now - set(sleep)
        self.slept += len(sleep)
        self.woke_from_sleep += len(woke)
        self.woke_by_flow += len(by_flow)
        if sleep or woke:
            flow = ""
            if self.wake_force > 0 and self.flow_change:
                flow = (f" ({len(by_flow)} by the flow; force change over submerged weight: "
                        "median %.3g, 99th percentile %.3g, max %.3g)" % self.flow_change)
            self.log(f"sleeping: {len(sleep)} grains fell asleep, {len(woke)} woke{flow} at "
                     f"t = {O.time:.5g} s ({len(self.asleep)} asleep, {len(self.frozen)} frozen)")
        return bool(sleep or woke)

    def _put_to_sleep(self, i):
        b = O.bodies[i]
        b.dynamic = False
        b.state.vel = (0, 0, 0)
        b.state.angVel = (0, 0, 0)
        # the very mask of frozen grains and fixtures: YADE's collider skips a pair
        # for avoidSelfInteractionMask only when the two masks are EQUAL, so a
        # sleep bit of its own let the collider pair every sleeper with its frozen
        # neighbours and the walls (measured at 4 s of the demo: 6,107 frozen-asleep
        # and 842 wall-asleep contacts, 38 % of all, computed for nothing)
        b.groupMask = 1 | sand_bed.STATIC_MASK
        self._index_sleeper(b)
        self._add_block_static(b)
        self.moving.discard(i)
        self.last_pos.pop(i, None)

    def wake(self, refresh=False, defer=False):
        """Wake the frozen grains the surface has come down to; returns how many.
        refresh: a new collider is needed anyway (grains slept or woke); defer: the
        caller makes the fresh collider (check(), after the bounds)."""
        if self.paused or not self.frozen:
            if refresh and not defer:
                self._fresh_collider()
            return 0
        # moving grains and sleepers make the surface: the moving ones walked now,
        # the sleepers' column tops kept (_refresh_columns)
        top, moving_columns = self._surface(self._moving_bodies())
        changed = self._refreshed_columns | self._moving_columns | moving_columns
        self._refreshed_columns = set()
        self._moving_columns = moving_columns
        if self._frozen_columns is None:
            # frozen grains do not move: their columns and tops are fixed
            self._frozen_columns = {}
            for i in self.frozen:
                b = O.bodies[i]
                p, r = b.state.pos, b.shape.radius
                self._frozen_columns.setdefault(self._column(p[0], p[1]), []).append(
                    (p[2] + r, i))
            for col in self._frozen_columns.values():
                col.sort(reverse=True)
        woke = []
        if self._first_wake:
            look = list(self._frozen_columns)
            self._first_wake = False
        else:
            # a frozen column's lowest surface around can only have changed if a
            # column next to it did
            look = {(cx + a, cy + c) for cx, cy in changed
                    for a in (-1, 0, 1) for c in (-1, 0, 1)} & self._frozen_columns.keys()
        for cx, cy in look:
            col = self._frozen_columns[(cx, cy)]
            if not col:
                continue
            low = self._lowest_around((cx, cy), top)
            n = 0   # highest first: the grains that wake are a prefix
            while n < len(col) and col[n][0] > low - self.depth:
                n += 1
            woke += [i for _, i in col[:n]]
            del col[:n]
        for i in woke:
            self._make_dynamic(O.bodies[i])
            self.moving.add(i)
            # from where it woke: with no position at hand the next sleep check
            # counts it as moved without bound and wakes every sleeper next to it
            # (measured on a real-grain bed: all 3,645 sleepers at the next check)
            self.last_pos[i] = O.bodies[i].state.pos
        if woke:
            gone = set(woke)
            keep = [i for i in self.frozen if i not in gone]
            self.frozen = keep
            self.woken += len(woke)
            self.log(f"freezing: {len(woke)} deep grains woke at t = {O.time:.5g} s "
                     f"({len(keep)} still frozen)")
        if (woke or refresh) and not defer:
            self._fresh_collider()
        return len(woke)

    def _drop_static_pairs(self, ids):
        """Reset every contact of these (now static) grains with another static body,
        then remove all non-real pairs; the fresh collider remakes the legitimate ones."""
        if not ids:
            return
        # withBody(grain) misses pairs listed under a wall or facet (lower ids):
        # those few bodies are walked too
        for i in list(ids) + self.fixtures:
            for I in O.interactions.withBody(i):
                j = I.id2 if I.id1 == i else I.id1
                if not O.bodies[j].dynamic:
                    O.interactions.erase(I.id1, I.id2)
        O.interactions.eraseNonReal()

    def _fresh_collider(self):
        """Replace the collider by a new one with the same settings: a new collider
        sorts from scratch and so creates the pairs of woken grains with their static
        neighbours, which the old one rejected once (by mask) and, their bounds
        overlapping all along, would never look at again."""
        old = self.collider
        yade_timing.retire(old)
        new = InsertionSortCollider(list(old.boundDispatcher.functors), label=old.label,
                                    verletDist=old.verletDist)
        sand_bed.exclude_frozen_pairs(new)
        O.engines = [new if e is old else e for e in O.engines]
        self.collider = new

    def counts(self):
        return {"frozen": len(self.frozen), "woken": self.woken, "asleep": len(self.asleep),
                "asleep_near_pile": len(self.deep_asleep),
                "fell_asleep": self.slept, "woke_from_sleep": self.woke_from_sleep,
                "woke_by_flow": self.woke_by_flow}
