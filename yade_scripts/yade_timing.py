# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Per-engine wall time of the coupled loop (O.timingEnabled), as yade/timing.json.

`scour bench profile` reads it: DEM = ForceResetter, collider, InteractionLoop and
NewtonIntegrator; exchange (YADE's view) = FoamCoupling, which includes YADE
waiting for the fluid; I/O = the snapshot and checkpoint PyRunners.

The freezer replaces the collider whenever grains wake or fall asleep (a fresh one
finds their new pairs); a replaced engine's time would vanish with it, so
``retire(engine)`` keeps it and the file lists it as a row of its own. ``engines()``
at the release (the end of the spin-up) lets `scour bench paper` measure the
released stretch alone.
"""
import resource

from yadeimport import O

from scour.core.atomic import write_json

_retired = {}     # class name -> [seconds, calls] of engines replaced during the run


def retire(engine):
    """engine leaves O.engines: keep its time."""
    row = _retired.setdefault(type(engine).__name__, [0.0, 0])
    row[0] += engine.execTime * 1e-9
    row[1] += engine.execCount


def engines():
    """Rows of the engines' time so far, replaced ones included."""
    rows = [{"label": e.label, "class": type(e).__name__,
             "exec_s": e.execTime * 1e-9, "count": e.execCount} for e in O.engines]
    rows += [{"label": f"{cls} (replaced)", "class": cls, "exec_s": s, "count": n,
              "replaced": True} for cls, (s, n) in sorted(_retired.items())]
    return rows


def peak_rss_kib():
    """This process's peak resident memory (Linux: ru_maxrss in KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def write(path, loop_wall_s, process_wall_s, at_release=None, slept_s=0.0):
    """slept_s: YADE's sleep ahead of the exchanges (idle_sleep), inside the guard's
    clock: part of its wait for the fluid."""
    write_json(path, {"loop_wall_s": loop_wall_s, "process_wall_s": process_wall_s,
                      "iterations": O.iter, "threads": O.numThreads, "engines": engines(),
                      "peak_rss_kib": peak_rss_kib(), "at_release": at_release,
                      "yade_slept_s": slept_s})
