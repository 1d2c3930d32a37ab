# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A cloud of two grain sizes settling in still water (a plain FoamCoupling script, as
plain_foamcoupling.py): 18 grains of 0.6 mm and 18 of 1.2 mm, sand (2500 kg/m3),
released at rest side by side in the 20 x 20 x 40 mm box of cases/script-box.

    scour yade yade_scripts/examples/two_grain_sizes.py --fluid script-box

The coarse grains reach the larger settling speed: the script prints each size's mean
vertical speed at the end (0.03 s by default; the first argument sets the DEM steps).
"""
import sys

ARGS = sys.argv[1:]        # read first: importing YADE strips sys.argv
from yadeimport import *   # noqa: E402,F403

initMPI()

DT_FLUID, N_SUB = 5.0e-4, 50
STEPS = int(ARGS[0]) if ARGS else 3000
SIZES_M = (0.6e-3, 1.2e-3)

sand = O.materials.append(FrictMat(young=1e6, poisson=0.3, frictionAngle=0.5,
                                   density=2500.0, label="sand"))
O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=sand))
by_size = {d: [] for d in SIZES_M}
for n, d in enumerate(SIZES_M):
    # each size in its own half of the box, 3 x 3 x 2 grains, 3 mm apart
    for i in range(3):
        for j in range(3):
            for k in range(2):
                by_size[d].append(O.bodies.append(utils.sphere(
                    (0.004 + 0.003 * i, 0.003 + 0.010 * n + 0.003 * j, 0.026 + 0.003 * k),
                    d / 2, material=sand)))
ids = by_size[SIZES_M[0]] + by_size[SIZES_M[1]]

fluidCoupling = yade.FoamCoupling()
fluidCoupling.getRank()
fluidCoupling.setNumParticles(len(ids))
fluidCoupling.setIdList(ids)
fluidCoupling.isGaussianInterp = False

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    fluidCoupling,
    NewtonIntegrator(damping=0.0, gravity=(0.0, 0.0, -9.81)),
]
O.dt = DT_FLUID / N_SUB * (1 - 1e-9)
O.run(STEPS, True)

for d, group in by_size.items():
    vz = sum(O.bodies[i].state.vel[2] for i in group) / len(group)
    print(f"[example] t = {O.time:.4g} s: d = {d * 1e3:g} mm: mean vz {vz:.4g} m/s "
          f"({len(group)} grains)", flush=True)
fluidCoupling.killMPI()
