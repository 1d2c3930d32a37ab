# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Run-time blow-up check of the DEM side, cheap enough for every exchange.

The cheap part is YADE's C++ kineticEnergy() over all bodies: a NaN or infinite
velocity anywhere makes it non-finite, and a grain faster than the limit v_max
makes it exceed 0.5 m_min v_max^2. Only then are the grains scanned in Python, to
name the offending one (id, position, velocity, DEM step). The threshold follows
the scene's own energy (4x the last scan), so a bed that is merely moving as a
whole does not trigger a scan on every exchange.

The check runs as the first engine of exchange iterations, ahead of the checkpoint,
so a blown-up state is never saved: the newest checkpoint is the last good one.
"""
import math
import os

from yadeimport import O, Sphere, utils

from scour.core import checkpoint_files


class BlowupError(RuntimeError):
    """The DEM state became non-finite or exploded; the message names the grain."""


class BlowupGuard:
    def __init__(self, case, coupling, out_dir, t_coupling):
        self.v_max = case["derived"]["blowup_velocity_m_s"]
        self.dom = case["domain"]
        self.fcp = coupling
        self.out_dir = out_dir
        self.t0 = t_coupling
        rho = case["grains"]["rho_kg_m3"]
        r_min = min((b.shape.radius for b in O.bodies
                     if b is not None and isinstance(b.shape, Sphere)), default=0.0)
        m_min = rho * 4.0 / 3.0 * math.pi * r_min ** 3
        self.threshold_J = 0.5 * m_min * self.v_max ** 2
        # grains may sit this far outside the fluid box before they count as exploded
        # (leaving grains are un-coupled by guard()/sweep() well before that)
        span = max(self.dom["max_m"][k] - self.dom["min_m"][k] for k in range(3))
        self.margin_m = 0.5 * span
        self.scans = 0

    def check(self):
        ke = utils.kineticEnergy()
        if math.isfinite(ke) and ke <= self.threshold_J:
            return
        self.scans += 1
        bad = self._scan()
        if bad is None:
            # collective motion only: follow it, scan again if it grows 4x
            self.threshold_J = max(self.threshold_J, 4.0 * ke)
            return
        raise BlowupError(bad)

    def _scan(self):
        """The first grain that is non-finite, too fast or far outside, described."""
        lo, hi = self.dom["min_m"], self.dom["max_m"]
        coupled = set(self.fcp.getIdList())
        t = O.time - self.t0
        where = f"DEM step {O.iter} (coupled time {t:.6g} s)"
        for b in O.bodies:
            if b is None or not isinstance(b.shape, Sphere):
                continue
            p, v = b.state.pos, b.state.vel
            vals = (p[0], p[1], p[2], v[0], v[1], v[2])
            at = f"at ({p[0]:.5g}, {p[1]:.5g}, {p[2]:.5g}) m"
            if not all(math.isfinite(x) for x in vals):
                return (f"BLOW-UP: grain {b.id} has a non-finite state at {where}: position "
                        f"({p[0]}, {p[1]}, {p[2]}) m, velocity ({v[0]}, {v[1]}, {v[2]}) m/s")
            speed = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
            if speed > self.v_max:
                return (f"BLOW-UP: grain {b.id} moves at {speed:.4g} m/s {at} at {where}, "
                        f"above the limit {self.v_max:.4g} m/s (run.blowup_velocity_factor "
                        f"times the case's velocity scale)")
            if b.id in coupled and not all(lo[k] - self.margin_m <= p[k] <= hi[k] + self.margin_m
                                           for k in range(3)):
                return (f"BLOW-UP: coupled grain {b.id} is {at} at {where}, more than "
                        f"{self.margin_m:.4g} m outside the fluid box {lo}..{hi} m")
        return None

    def last_checkpoint(self):
        """Path of the newest DEM checkpoint (relative to the run), or None."""
        p = checkpoint_files.newest(os.path.join(self.out_dir, "checkpoints"))
        return None if p is None else f"yade/checkpoints/{os.path.basename(p)}"
