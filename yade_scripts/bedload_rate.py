# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""The bedload of a periodic bed, as YADE sees it (scene.kind periodic_bed).

yade/transport.csv, one row per SAMPLE_EVERY_EXCHANGES exchanges after the release:
    t_s           coupled time
    q_m2_s        volumetric transport rate per unit width, sum(V_p u_x) / (Lx Ly)
                  over every grain (the CFD-DEM definition: Maurin et al. 2015), so the
                  creep of the bed under the surface counts too
    n_moving      grains faster than MOVING_OVER_SCALE sqrt((s - 1) g d50)
    u_x_max_m_s   the fastest grain's u_x
yade/bedload/<t>.csv at the fluid's writes: id, x_m, y_m, z_m (wrapped into the cell),
r_m, vx_m_s, vy_m_s, vz_m_s of every grain: the profiles of solid fraction and grain
velocity (scour/validate/bedload.py) are made from them.

The sum is a Python pass over the grains: about 1 us a grain, a few ms an exchange
for the bedload beds (1e3-1e4 grains); every exchange would double that.
"""
import math
import os

from yadeimport import O, Sphere

from scour.core.atomic import write_text

SAMPLE_EVERY_EXCHANGES = 2
MOVING_OVER_SCALE = 0.1


class TransportRecorder:
    def __init__(self, case, out_dir, ids):
        self.ids = list(ids)
        lx, ly = (float(v) for v in case["domain"]["max_m"][:2])
        self.area = lx * ly
        g = math.sqrt(sum(v * v for v in case["run"]["gravity_m_s2"]))
        s = case["grains"]["rho_kg_m3"] / case["fluid"]["rho_kg_m3"]
        self.v_moving = MOVING_OVER_SCALE * math.sqrt((s - 1) * g * case["grains"]["diameter_m"])
        self.vol = {b: 4.0 / 3.0 * math.pi * O.bodies[b].shape.radius ** 3 for b in self.ids}
        self.out = out_dir
        path = os.path.join(out_dir, "transport.csv")
        new = not os.path.exists(path)
        self.fh = open(path, "a", buffering=1)
        if new:
            self.fh.write("t_s,q_m2_s,n_moving,u_x_max_m_s\n")

    def sample(self, t):
        q, n, umax, v2 = 0.0, 0, 0.0, self.v_moving ** 2
        for b in self.ids:
            v = O.bodies[b].state.vel
            q += self.vol[b] * v[0]
            umax = max(umax, v[0])
            n += v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > v2
        self.fh.write(f"{t!r},{q / self.area!r},{n},{umax!r}\n")

    def snapshot(self, t):
        rows = ["id,x_m,y_m,z_m,r_m,vx_m_s,vy_m_s,vz_m_s"]
        for b in O.bodies:
            if b is None or not isinstance(b.shape, Sphere):
                continue
            p, v = O.cell.wrap(b.state.pos), b.state.vel
            rows.append(f"{b.id},{p[0]!r},{p[1]!r},{p[2]!r},{b.shape.radius!r},"
                        f"{v[0]!r},{v[1]!r},{v[2]!r}")
        folder = os.path.join(self.out, "bedload")
        os.makedirs(folder, exist_ok=True)
        write_text(os.path.join(folder, f"{round(t, 6):g}.csv"), "\n".join(rows) + "\n")

    def close(self):
        self.fh.close()
