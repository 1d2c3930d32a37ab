# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A contact law of the user's choice: Hertz-Mindlin with rolling resistance, in a plain
FoamCoupling script (as plain_foamcoupling.py). 27 sand grains of 1 mm settle in still
water onto the floor of the box of cases/script-box and come to rest there.

    scour yade yade_scripts/examples/hertz_rolling.py --fluid script-box

The contact law is the script's alone: the fluid side does not know it. The script
prints the grains' mean height above the floor and their largest speed at the end
(0.25 s by default; the first argument sets the DEM steps).
"""
import sys

ARGS = sys.argv[1:]        # read first: importing YADE strips sys.argv
from yadeimport import *   # noqa: E402,F403

initMPI()

DT_FLUID, N_SUB = 5.0e-4, 50
STEPS = int(ARGS[0]) if ARGS else 25000
D = 1.0e-3

# Hertz-Mindlin needs the real material's stiffness only through the time step: a soft
# sand (E = 10 MPa) keeps O.dt = 1e-5 s below its Rayleigh step
sand = O.materials.append(FrictMat(young=1e7, poisson=0.25, frictionAngle=0.5,
                                   density=2500.0, label="sand"))
O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=sand))
ids = []
for i in range(3):
    for j in range(3):
        for k in range(3):
            ids.append(O.bodies.append(utils.sphere(
                (0.008 + 0.0015 * i, 0.008 + 0.0015 * j, 0.004 + 0.0015 * k), D / 2,
                material=sand)))

fluidCoupling = yade.FoamCoupling()
fluidCoupling.getRank()
fluidCoupling.setNumParticles(len(ids))
fluidCoupling.setIdList(ids)
fluidCoupling.isGaussianInterp = False

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Wall_Sphere_ScGeom()],
        # rolling resistance: a rotational stiffness, plastic beyond eta * r * Fn
        [Ip2_FrictMat_FrictMat_MindlinPhys(krot=1e-4, eta=0.2, en=0.3, es=0.3)],
        [Law2_ScGeom_MindlinPhys_Mindlin(includeMoment=True)]),
    fluidCoupling,
    NewtonIntegrator(damping=0.0, gravity=(0.0, 0.0, -9.81)),
]
O.dt = DT_FLUID / N_SUB * (1 - 1e-9)
O.run(STEPS, True)

z = sum(O.bodies[i].state.pos[2] for i in ids) / len(ids)
vmax = max(O.bodies[i].state.vel.norm() for i in ids)
print(f"[example] t = {O.time:.4g} s: mean height {z * 1e3:.4g} mm, largest speed "
      f"{vmax:.3g} m/s, {len(O.interactions)} contacts", flush=True)
fluidCoupling.killMPI()
