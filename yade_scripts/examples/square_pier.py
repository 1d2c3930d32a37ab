# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A square pier made of YADE facets in a current, in a plain FoamCoupling script (as
plain_foamcoupling.py): a curtain of 360 light plastic beads (1.5 mm, 1050 kg/m3)
released at rest 5 cm upstream of a 20 mm square pier, in the 0.1 m/s current of
cases/script-pier (whose mesh has the same pier cut out of it).

    scour fluid-case script-pier --out runs/pier-fluid
    scour yade yade_scripts/examples/square_pier.py --fluid runs/pier-fluid

The current carries the beads to the pier; those released in front of it (less than
half a side from the centreline) are turned aside by the flow around the pier and by
its facets, those released beside it go on nearly straight. The script prints, per
band of release, the beads' mean outward shift (away from the centreline), their mean
streamwise speed and how many are past the pier, and how many beads touched the pier. The first argument sets the DEM steps (60000: 1.2 s).

It uses nothing of this project. The pier's position and size are the fluid case's
(pile.x_m, pile.diameter_m, channel width / 2): the script repeats them, as a YADE
script repeats its blockMeshDict's numbers.
"""
import sys

ARGS = sys.argv[1:]        # read first: importing YADE strips sys.argv
from yadeimport import *   # noqa: E402,F403
from yade import geom      # noqa: E402

initMPI()

DT_FLUID, N_SUB = 5.0e-3, 250              # the fluid case's coupling.dt_fluid_s
STEPS = int(ARGS[0]) if ARGS else 60000    # 1.2 s
W, H = 0.12, 0.05                          # channel width and water depth
XP, YP, SIDE = 0.1, 0.5 * W, 0.02          # the pier's axis and side (cases/script-pier)
D, RHO = 1.5e-3, 1050.0                    # beads: they sink at about 2 cm/s
G = -9.81

beads = O.materials.append(FrictMat(young=1e6, poisson=0.3, frictionAngle=0.5,
                                    density=RHO, label="beads"))
O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=beads))          # the bed
# the pier: four vertical faces (wallMask 1|2|4|8: x-, x+, y-, y+; no top, no bottom)
pier = O.bodies.append(geom.facetBox((XP, YP, 0.5 * H), (0.5 * SIDE, 0.5 * SIDE, 0.5 * H),
                                     wallMask=15, material=beads))
ids, y0 = [], {}
for i in range(3):                  # x = 0.035, 0.04, 0.045 m
    for j in range(20):             # y = W/2 -+ 1.5, 4.5, ... 28.5 mm, 3 mm apart (no bead
        for k in range(6):          # on a band's edge); z = 0.015 ... 0.04 m
            y = YP - 0.0285 + 0.003 * j
            b = O.bodies.append(utils.sphere((0.035 + 0.005 * i, y, 0.015 + 0.005 * k),
                                             D / 2, material=beads))
            ids.append(b)
            y0[b] = y

touched = set()             # beads that have touched the pier's facets


def note_pier_contacts():
    for f in pier:
        for i in O.bodies[f].intrs():
            if i.isReal:
                touched.add(i.id1 if i.id2 == f else i.id2)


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
    PyRunner(command="note_pier_contacts()", iterPeriod=5),    # a contact lasts ~8 steps
]
O.dt = DT_FLUID / N_SUB * (1 - 1e-9)       # exactly N_SUB DEM steps per fluid step

O.run(STEPS, True)

# bands by where a bead was released across the flow: in front of the pier, and beside
bands = {"in front (|y0 - yc| < side/2)": lambda a: a < 0.5 * SIDE,
         "beside (side/2 < |y0 - yc| < side)": lambda a: 0.5 * SIDE < a < SIDE,
         "outside (|y0 - yc| > side)": lambda a: a > SIDE}
for name, inside in bands.items():
    sel = [b for b in ids if inside(abs(y0[b] - YP))]
    shift = [(O.bodies[b].state.pos[1] - y0[b]) * (1 if y0[b] > YP else -1) for b in sel]
    vx = [O.bodies[b].state.vel[0] for b in sel]
    past = sum(1 for b in sel if O.bodies[b].state.pos[0] > XP)
    print(f"[example] t = {O.time:.4g} s, {name}: {len(sel)} beads, mean outward shift "
          f"{1e3 * sum(shift) / len(sel):.2f} mm, mean vx {sum(vx) / len(vx):.4f} m/s, "
          f"{past} past the pier's axis", flush=True)
inside_pier = sum(1 for b in ids if abs(O.bodies[b].state.pos[0] - XP) < 0.5 * SIDE
                  and abs(O.bodies[b].state.pos[1] - YP) < 0.5 * SIDE)
front = sum(1 for b in touched if abs(y0[b] - YP) < 0.5 * SIDE)
print(f"[example] beads inside the pier: {inside_pier}; beads that touched its facets: "
      f"{len(touched)} ({front} of them released in front of it)", flush=True)
fluidCoupling.killMPI()
