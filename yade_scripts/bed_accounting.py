# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Grains of a sand-bed run: where each one is, and snapshots of the bed.

Every grain is in one of three places: in the bed (still in the scene),
removed (it left through the outlet, x > L, and was erased cleanly), or lost
(it left the fluid box anywhere else, e.g. through a side; must stay 0).
initial = in_bed + removed + lost is checked and logged at each snapshot.

Snapshots: yade/grains/<t>.csv (id, x_m, y_m, z_m, r_m), written atomically so
a kill leaves no half-written file; t is the coupled time (0 = the initial bed).
"""
import os
import shutil

from yadeimport import O, Sphere

from scour.core.atomic import write_text


class BedAccount:
    def __init__(self, case, out_dir, coupling):
        self.L = case["domain"]["max_m"][0]
        self.dom = case["domain"]
        self.fcp = coupling
        self.dir = os.path.join(out_dir, "grains")
        os.makedirs(self.dir, exist_ok=True)
        self.initial = sum(1 for b in O.bodies if isinstance(b.shape, Sphere))
        self.removed = 0
        self.lost = 0
        self.lost_ids = []

    def in_bed(self) -> int:
        return sum(1 for b in O.bodies if b is not None and isinstance(b.shape, Sphere))

    def sweep(self, log, ids=None):
        """On exchange iterations, before FoamCoupling: erase grains past the outlet,
        count grains that escaped elsewhere (un-coupled, kept in the scene).
        ids: the grains that may have moved (a freezer's moving set), else every
        coupled grain."""
        lo, hi = self.dom["min_m"], self.dom["max_m"]
        gone = []
        for b in (list(self.fcp.getIdList()) if ids is None else ids):
            body = O.bodies[b]
            if body is None or not body.dynamic:      # frozen or asleep: has not moved
                continue
            p, r = body.state.pos, body.shape.radius
            if p[0] > self.L + r:
                gone.append(b)
            elif not all(lo[k] - 2 * r <= p[k] <= hi[k] + 2 * r for k in range(3)):
                self.lost += 1
                self.lost_ids.append(b)
                self.fcp.eraseId(b)
                O.bodies.erase(b)
                log(f"WARNING grain {b} escaped the fluid box at ({p[0]:.5g}, {p[1]:.5g}, "
                    f"{p[2]:.5g}) m, not through the outlet: counted as lost")
        for b in gone:
            self.fcp.eraseId(b)
            O.bodies.erase(b)
        self.removed += len(gone)

    def counts(self) -> dict:
        n = self.in_bed()
        return {"grains_initial": self.initial, "grains_in_bed": n,
                "grains_removed": self.removed, "grains_lost": self.lost,
                "balanced": n + self.removed + self.lost == self.initial}

    def snapshot(self, t):
        return write_snapshot(self.dir, t)


def write_snapshot(folder, t):
    """folder/<t>.csv: every sphere of the scene (id, x_m, y_m, z_m, r_m), written
    atomically; returns the file's name. A scene without bed accounts (a user's
    script through scour_yade.recorder) writes the same file."""
    os.makedirs(folder, exist_ok=True)
    rows = ["id,x_m,y_m,z_m,r_m"]
    for b in O.bodies:
        if b is None or not isinstance(b.shape, Sphere):
            continue
        p = b.state.pos
        rows.append(f"{b.id},{p[0]!r},{p[1]!r},{p[2]!r},{b.shape.radius!r}")
    name = _snapshot_name(t)
    write_text(os.path.join(folder, name), "\n".join(rows) + "\n")
    return name


def link_snapshot(folder, name, t):
    """folder/<t>.csv as the same file as folder/<name> (a hard link, else a copy),
    for a scene where nothing has moved since; returns the new file's name."""
    new = _snapshot_name(t)
    src, dst = os.path.join(folder, name), os.path.join(folder, new)
    tmp = dst + ".tmp"
    try:
        os.link(src, tmp)
    except OSError:             # a file system without hard links
        shutil.copyfile(src, tmp)
    os.replace(tmp, dst)
    return new


def _snapshot_name(t):
    return f"{round(t, 6):g}.csv"
