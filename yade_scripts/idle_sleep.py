# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""YADE's side of sleeping through a wait (coupling.yade_idle_sleep_fraction).

When the fluid's step costs more than YADE's DEM steps between two exchanges (one
sphere, a small bed), YADE waits for the fluid inside FoamCoupling's receive, and
Open MPI polls there: the core stays busy doing nothing. YADE's FoamCoupling is the
Debian package's C++, so the wait itself cannot be made to block. Instead, just ahead
of FoamCoupling on exchange iterations (the guard), YADE sleeps a fraction of the wait
it expects: the smallest of its last 3 cycles of waiting (the FoamCoupling engine's
time per exchange plus what was slept before it). Only timing changes, never the data
exchanged: a sleep shorter than the wait costs no wall time, and a longer one delays
the run by the excess.
"""
import time

from yadeimport import O

KEEP = 3       # waits remembered: the smallest of them is expected next


class YadeIdleSleep:
    def __init__(self, fraction, foam_engine):
        self.fraction = float(fraction)
        self.foam = foam_engine
        self.last_exec_ns = None
        self.last_slept_s = 0.0
        self.cycles = []
        self.slept_s = 0.0

    def before_exchange(self):
        """Called by the guard on exchange iterations, before FoamCoupling runs."""
        if self.fraction <= 0 or not O.timingEnabled:
            return
        now = self.foam.execTime
        if self.last_exec_ns is not None:
            cycle = (now - self.last_exec_ns) * 1e-9 + self.last_slept_s
            self.cycles = (self.cycles + [cycle])[-KEEP:]
        self.last_exec_ns = now
        pause = self.fraction * min(self.cycles) if len(self.cycles) == KEEP else 0.0
        if pause > 0:
            time.sleep(pause)
            self.slept_s += pause
        self.last_slept_s = pause
