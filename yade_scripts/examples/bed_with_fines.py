# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A user's scour script built on the library (yade_scripts/scour_yade.py): the sand bed
and the pile of the case, as `scour run` builds them, plus the user's own twist, a
patch of finer grains (half the bed's d50) dropped onto the bed upstream of the pile.

    scour fluid-case scour-tiny --out runs/tiny-fluid
    scour yade yade_scripts/examples/bed_with_fines.py --fluid runs/tiny-fluid --out runs/fines
    scour export-bed runs/fines

Arguments after `--`: the number of fines across the channel and along it (default
16 8). Besides what the library records (yade/grains/<t>.csv, grain_balance.json,
timing.json, checkpoints), the script writes yade/fines.json: where the fines went.
"""
import json
import os
import sys

from yadeimport import *  # noqa: F401,F403  (YADE's names, as YADE's own examples do)

initMPI()                 # before FoamCoupling and before anything imports mpi4py

import scour_yade as sy  # noqa: E402  (scour yade puts yade_scripts/ on sys.path)

args = [int(a) for a in sys.argv[1:]] or [16, 8]
if len(args) != 2 or min(args) < 1:
    raise ValueError(f"bed_with_fines.py: arguments = {sys.argv[1:]}: give two counts "
                     f"(fines across and along the channel), e.g. -- 16 8")
n_across, n_along = args

case = sy.load_case()                      # the fluid case's case.json ($SCOUR_CASE)
resumed = sy.resume_checkpoint()           # scour yade --resume: the checkpoint's counters
if resumed is None:
    grains = sy.deposited_bed(case)        # first: a deposition runs in a scene of its own
    O.reset()
    mat = sy.grain_material(case)
    sy.add_channel_walls(case, mat)
    sy.add_pile(case, mat)
    sy.add_outlet_sill(case, mat)
    coupled, frozen = sy.add_bed(case, mat, grains)

    # The twist: fines of d50 / 2 on a lattice one d50 above the bed top, between the
    # inlet wall and the pile; the current carries them downstream as they settle.
    d50 = case["grains"]["diameter_m"]
    r_f = 0.25 * d50
    T = case["scene"]["bed_thickness_m"]
    x_pile = case["pile"]["x_m"] - 0.5 * case["pile"]["diameter_m"]
    W = case["domain"]["max_m"][1]
    pitch_y = W / n_across
    pitch_x = (x_pile - 2 * d50) / n_along
    fines = [O.bodies.append(sphere((d50 + (i + 0.5) * pitch_x, (j + 0.5) * pitch_y,
                                     T + d50 + r_f), r_f, material=mat))
             for i in range(n_along) for j in range(n_across)]
    ids = coupled + frozen + fines
    start = {b: tuple(O.bodies[b].state.pos) for b in fines}
else:
    ids = resumed["ids"]       # the scene is the checkpoint's; the fines' start is on file
    start = None

O.dt = case["derived"]["dt_dem_s"]         # dt_fluid / N: the fluid's clock and YADE's agree
fc = sy.coupling_engine(case, ids)          # FoamCoupling from the case's [coupling]
run = sy.CoupledRun(case, fc, resumed=resumed)
sy.coupled_engines(run)                     # DEM, guard, FoamCoupling, integrator, monitor
sy.bed_account(run)                         # outlet removal and the grain balance
sy.recorder(run)                            # yade/grains/<t>.csv: scour export-bed reads them
sy.spin_up(run, ids)                        # hold everything while the current develops
sy.freezing(run)
sy.checkpointer(run)                        # scour yade --resume continues from these
sy.blowup_guard(run)

# where the fines started: kept in the run, so a resumed run knows them too
info_path = os.path.join(run.out, "fines_start.json")
if start is not None:
    with open(info_path, "w") as fh:
        json.dump({str(b): p for b, p in start.items()}, fh)
with open(info_path) as fh:
    start = {int(b): p for b, p in json.load(fh).items()}

sy.run_to_end(run)
sy.finish(run)                              # timing.json, the last snapshot and balance

T = case["scene"]["bed_thickness_m"]
left = [b for b in start if O.bodies[b] is not None]
dx = [O.bodies[b].state.pos[0] - start[b][0] for b in left]
z = [O.bodies[b].state.pos[2] for b in left]
speed = [O.bodies[b].state.vel.norm() for b in left]
result = {"fines": len(start), "in_scene": len(left),
          "mean_dx_m": sum(dx) / len(dx), "min_dx_m": min(dx),
          "mean_z_m": sum(z) / len(z), "max_z_m": max(z), "z_start_m": start[left[0]][2],
          "bed_top_m": T, "max_speed_m_s": max(speed),
          "grain_balance": run.bed.counts()}
with open(os.path.join(run.out, "fines.json"), "w") as fh:
    json.dump(result, fh, indent=1)
sy.log(f"fines: {len(left)} of {len(start)} (d = {2e3 * O.bodies[left[0]].shape.radius:.2f} mm) "
       f"moved {1e3 * result['mean_dx_m']:.2f} mm downstream on average (the least "
       f"{1e3 * result['min_dx_m']:.2f} mm); their centres from the bed top: "
       f"{1e3 * (result['z_start_m'] - T):+.2f} mm at the start, "
       f"{1e3 * (result['mean_z_m'] - T):+.2f} mm now (mean); fastest "
       f"{result['max_speed_m_s']:.3g} m/s")
sy.end_mpi(run)                             # killMPI(): the fluid ends too
