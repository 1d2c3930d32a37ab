# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Two circular piles in tandem, YADE facet cylinders where the fluid mesh of
cases/script-tandem has its two piles (D = 20 mm, 4 D apart, in a 0.1 m/s current), in a
plain FoamCoupling script (as plain_foamcoupling.py). 400 light plastic beads (1.5 mm,
1050 kg/m3) stand in the gap between the piles, held while the flow and the first
pile's wake develop (0.4 s, two passes of the current over the gap), then let go.

    scour fluid-case script-tandem --out runs/tandem-fluid
    scour yade yade_scripts/examples/tandem_piles.py --fluid runs/tandem-fluid

The beads in the first pile's wake (less than D/2 from the centreline) move much more
slowly than those beside it. The script prints, per band across the flow, the beads'
mean streamwise speed and shift since the release. The arguments set the held and the
free DEM steps (20000 and 10000: 0.4 s and 0.2 s).

It uses nothing of this project; the piles' positions and size repeat the fluid case's
(pile.x_m, pile.spacing_m, pile.diameter_m, channel width / 2).
"""
import sys

ARGS = sys.argv[1:]        # read first: importing YADE strips sys.argv
from yadeimport import *   # noqa: E402,F403
from yade import geom      # noqa: E402

initMPI()

DT_FLUID, N_SUB = 5.0e-3, 250              # the fluid case's coupling.dt_fluid_s
HELD = int(ARGS[0]) if ARGS else 20000     # 0.4 s: the wake forms, the beads held
FREE = int(ARGS[1]) if len(ARGS) > 1 else 10000    # 0.2 s free
W, H = 0.12, 0.05                          # channel width and water depth
X1, SPACING, DP = 0.08, 0.08, 0.02         # first pile's axis, centre to centre, D
YC = 0.5 * W
D, RHO = 1.5e-3, 1050.0                    # beads: they sink at about 2 cm/s
G = -9.81

beads = O.materials.append(FrictMat(young=1e6, poisson=0.3, frictionAngle=0.5,
                                    density=RHO, label="beads"))
O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=beads))          # the bed
piles = []
for xc in (X1, X1 + SPACING):
    # side only (wallMask 4); 16 segments: the fluid mesh's pile has its 16 faces'
    # corners at the same angles (multiples of 22.5 degrees)
    piles += O.bodies.append(geom.facetCylinder((xc, YC, 0.5 * H), 0.5 * DP, H,
                                                segmentsNumber=16, wallMask=4,
                                                material=beads))
ids, start = [], {}
for i in range(4):                  # x = 0.1 ... 0.115 m: the gap is 0.09 - 0.15 m
    for j in range(20):             # y = W/2 -+ 1.5, 4.5, ... 28.5 mm, 3 mm apart
        for k in range(5):          # z = 0.015 ... 0.035 m
            p = (0.1 + 0.005 * i, YC - 0.0285 + 0.003 * j, 0.015 + 0.005 * k)
            b = O.bodies.append(utils.sphere(p, D / 2, material=beads))
            O.bodies[b].state.blockedDOFs = "xyzXYZ"     # held until the wake is there
            ids.append(b)
            start[b] = p

fluidCoupling = yade.FoamCoupling()
fluidCoupling.getRank()
fluidCoupling.setNumParticles(len(ids))
fluidCoupling.setIdList(ids)
fluidCoupling.isGaussianInterp = False

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb(), Bo1_Facet_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom(),
                     Ig2_Facet_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    fluidCoupling,
    NewtonIntegrator(damping=0.0, gravity=(0.0, 0.0, G)),
]
O.dt = DT_FLUID / N_SUB * (1 - 1e-9)       # exactly N_SUB DEM steps per fluid step

O.run(HELD, True)
for b in ids:
    O.bodies[b].state.blockedDOFs = ""
t_release = O.time
O.run(FREE, True)

bands = {"wake (|y0 - yc| < D/2)": lambda a: a < 0.5 * DP,
         "shear layer (D/2 < |y0 - yc| < D)": lambda a: 0.5 * DP < a < DP,
         "beside (|y0 - yc| > D)": lambda a: a > DP}
for name, inside in bands.items():
    sel = [b for b in ids if inside(abs(start[b][1] - YC))]
    vx = sum(O.bodies[b].state.vel[0] for b in sel) / len(sel)
    dx = sum(O.bodies[b].state.pos[0] - start[b][0] for b in sel) / len(sel)
    print(f"[example] t = {O.time:.4g} s ({O.time - t_release:.3g} s free), {name}: "
          f"{len(sel)} beads, mean vx {vx:.4f} m/s, mean x shift {1e3 * dx:.2f} mm",
          flush=True)
fluidCoupling.killMPI()
