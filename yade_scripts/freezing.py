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

Why only deep grains, decided at the start: the collider never creates a pair of
two static bodies, but a contact that exists stays. YADE 2023.02a's
``O.interactions.erase`` only resets a real contact, which the next step makes real
again while the two spheres overlap, so grains frozen later (resting grains "put to
sleep") would keep their contacts in the loop. Measured: docs/performance.md.
"""
import math

from yadeimport import O, InsertionSortCollider

import sand_bed

COLUMN_D50 = 2.0     # column width of the local surface, in d50
# A wake check costs a pass over the grains in Python (about 0.05 s at 2.4e4);
# the surface comes down about a grain in tenths of a second of scour.
WAKE_EVERY_EXCHANGES = 10


class Freezer:
    def __init__(self, case, collider, log):
        s = case["scene"]
        self.depth = float(s["frozen_depth_m"])
        self.d50 = float(case["grains"]["diameter_m"])
        self.x0 = float(s["bed_x_range_m"][0])
        self.h = COLUMN_D50 * self.d50
        self.collider = collider
        self.log = log
        self.woken = 0
        self.paused = False       # set while the spin-up holds every grain
        # frozen = grains (spheres) that carry the static mask bit
        grains = [b for b in O.bodies
                  if b is not None and b.shape.__class__.__name__ == "Sphere"]
        self.frozen = [b.id for b in grains if b.groupMask & sand_bed.STATIC_MASK]
        # columns that hold grains at all (not the pile's inside): only these
        # can tell that the surface came down
        self.bed_columns = {self._column(b.state.pos[0], b.state.pos[1]) for b in grains}

    def _column(self, x, y):
        return int(math.floor((x - self.x0) / self.h)), int(math.floor(y / self.h))

    def wake(self):
        """Wake the frozen grains the surface has come down to; returns how many."""
        if self.paused or not self.frozen:
            return 0
        top = {}
        frozen = set(self.frozen)
        for b in O.bodies:
            if b is None or b.id in frozen or b.shape.__class__.__name__ != "Sphere":
                continue
            p, r = b.state.pos, b.shape.radius
            k = self._column(p[0], p[1])
            z = p[2] + r
            if z > top.get(k, -math.inf):
                top[k] = z
        keep, woke = [], []
        for i in self.frozen:
            b = O.bodies[i]
            p, r = b.state.pos, b.shape.radius
            cx, cy = self._column(p[0], p[1])
            # the lowest surface around: a column with no moving grain is -inf
            low = min(top.get(k, -math.inf) for k in
                      ((cx + a, cy + c) for a in (-1, 0, 1) for c in (-1, 0, 1))
                      if k in self.bed_columns)
            if p[2] + r > low - self.depth:
                b.dynamic = True
                b.groupMask = 1
                woke.append(i)
            else:
                keep.append(i)
        if woke:
            self.frozen = keep
            self.woken += len(woke)
            self._fresh_collider()
            self.log(f"freezing: {len(woke)} deep grains woke at t = {O.time:.5g} s "
                     f"({len(keep)} still frozen)")
        return len(woke)

    def _fresh_collider(self):
        """Replace the collider by a new one with the same settings: a new collider
        sorts from scratch and so creates the pairs of the woken grains with their
        frozen neighbours, which the old one rejected once (by mask) and, their
        bounds overlapping all along, would never look at again."""
        old = self.collider
        new = InsertionSortCollider(list(old.boundDispatcher.functors), label=old.label,
                                    verletDist=old.verletDist)
        sand_bed.exclude_frozen_pairs(new)
        O.engines = [new if e is old else e for e in O.engines]
        self.collider = new

    def counts(self):
        return {"frozen": len(self.frozen), "woken": self.woken}
