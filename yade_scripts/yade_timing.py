# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Per-engine wall time of the coupled loop (O.timingEnabled), as yade/timing.json.

`scour bench profile` reads it: DEM = ForceResetter, collider, InteractionLoop and
NewtonIntegrator; exchange (YADE's view) = FoamCoupling, which includes YADE
waiting for the fluid; I/O = the snapshot and checkpoint PyRunners.
"""
from yadeimport import O

from scour.core.atomic import write_json


def write(path, loop_wall_s, process_wall_s):
    engines = [{"label": e.label, "class": type(e).__name__,
                "exec_s": e.execTime * 1e-9, "count": e.execCount} for e in O.engines]
    write_json(path, {"loop_wall_s": loop_wall_s, "process_wall_s": process_wall_s,
                      "iterations": O.iter, "threads": O.numThreads, "engines": engines})
