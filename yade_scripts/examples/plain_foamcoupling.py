# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A plain FoamCoupling script, written the way YADE's own coupling examples are, that
runs unchanged against scourFoam: 27 sand grains (1 mm, 2500 kg/m3) released in still
water settle onto the floor of a 20 x 20 x 40 mm box.

    scour fluid-case script-box --out runs/box-fluid
    scour yade yade_scripts/examples/plain_foamcoupling.py --fluid runs/box-fluid
    scour yade yade_scripts/examples/plain_foamcoupling.py --fluid script-box --fluid-ranks 2

It uses nothing of this project, only YADE and its FoamCoupling engine. The fluid gives each grain
drag, the pressure gradient's force (buoyancy) and no weight: gravity stays in
NewtonIntegrator. The last line printed is the grains' mean vertical speed, against the
speed they would have in free fall.
"""
import sys

ARGS = sys.argv[1:]        # read first: importing YADE strips sys.argv (and eats -j)
from yadeimport import *   # noqa: E402,F403  YADE as a module (yade-double)

initMPI()                  # first: splits MPI_COMM_WORLD from the fluid's ranks

DT_FLUID = 5.0e-4          # the fluid case's coupling.dt_fluid_s
N_SUB = 50                 # DEM steps per fluid step
STEPS = int(ARGS[0]) if ARGS else 4000    # DEM steps; 4000: 0.04 s
D, RHO = 1.0e-3, 2500.0
G = -9.81

sand = O.materials.append(FrictMat(young=1e6, poisson=0.3, frictionAngle=0.5,
                                   density=RHO, label="sand"))
O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=sand))        # the box floor
ids = []
for i in range(3):
    for j in range(3):
        for k in range(3):
            ids.append(O.bodies.append(utils.sphere(
                (0.006 + 0.004 * i, 0.006 + 0.004 * j, 0.020 + 0.004 * k), D / 2,
                material=sand)))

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
    fluidCoupling,                               # after any time stepper, before Newton
    NewtonIntegrator(damping=0.0, gravity=(0.0, 0.0, G)),
]
# a fixed step: exactly N_SUB DEM steps per fluid step (a hair below, so that
# FoamCoupling's floor(dtF / dtYade) cannot come out one short)
O.dt = DT_FLUID / N_SUB * (1 - 1e-9)

O.run(STEPS, True)

vz = sum(O.bodies[i].state.vel[2] for i in ids) / len(ids)
print(f"[example] t = {O.time:.4g} s: mean vz of {len(ids)} grains {vz:.4g} m/s "
      f"(free fall: {G * O.time:.4g} m/s)", flush=True)
fluidCoupling.killMPI()
