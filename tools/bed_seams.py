# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Are the seams of a tiled bed visible? (yade_scripts/sand_bed.py, scene.bed_tile_m)

Runs on YADE's Python (YADE eats argv, so the inputs are environment variables):

    SAND_BED_CASE=case.json SAND_BED_CACHE=dir [SEAMS_WALLS=1] \\
    PYTHONPATH=build/yadeimport:. OMP_NUM_THREADS=1 /usr/bin/python3 tools/bed_seams.py

The bed comes from the cache (deposited first if missing). SEAMS_WALLS=1 also
deposits the tile between walls, as the first tiled beds did, and measures that bed
too (not cached): the contrast. For each bed: grains, packing (whole thickness and
bulk, over the bed area less the pile), sand_bed.seam_strips (solid fraction and
surface height of 1 d50 strips straddling the seams against the strips inside the
tiles), and the largest overlap of two grains on either side of a seam, in radii of
the smaller. Prints a summary and a JSON line prefixed RESULT.
"""
import json
import math
import os
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "yade_scripts"))
from yadeimport import O  # noqa: E402,F401  (YADE first: sand_bed deposits with it)
import sand_bed  # noqa: E402


def seam_overlap(g, tile, x0, x1, W):
    """Largest (r_i + r_j - d) / min(r_i, r_j) over pairs of grains on either side of a
    seam (centres within 2 r_max of it), and the number of pairs overlapping at all."""
    reach = 2 * g[:, 3].max()
    worst, n_touch = -math.inf, 0
    seams = [(0, x0 + i * tile[0]) for i in range(1, round((x1 - x0) / tile[0]))]
    seams += [(1, j * tile[1]) for j in range(1, round(W / tile[1]))]
    for axis, s in seams:
        left = g[(g[:, axis] < s) & (g[:, axis] > s - reach)]
        right = g[(g[:, axis] >= s) & (g[:, axis] < s + reach)]
        for k in range(0, len(left), 500):
            a = left[k:k + 500]
            d = np.sqrt(((a[:, None, :3] - right[None, :, :3]) ** 2).sum(-1))
            ov = (a[:, None, 3] + right[None, :, 3] - d) / np.minimum(a[:, None, 3],
                                                                      right[None, :, 3])
            worst = max(worst, float(ov.max()))
            n_touch += int((ov > 0).sum())
    return worst, n_touch


def measure(case, grains):
    T, x0, x1 = sand_bed._bed(case)
    W, d50 = sand_bed._width(case), float(case["grains"]["diameter_m"])
    tile = sand_bed._tile(case)
    pile = (*sand_bed.pile_axis(case), 0.5 * float(case["pile"]["diameter_m"]))
    g = np.asarray(grains, dtype=float)
    area = (x1 - x0) * W - math.pi * pile[2] ** 2
    vol = float((4.0 / 3.0 * math.pi * g[:, 3] ** 3).sum())
    vol_bulk = sum(sand_bed._slice_volume(z, r, d50, T - d50) for _, _, z, r in grains)
    t0 = time.time()
    seams = sand_bed.seam_strips(grains, tile, (x0, x1), W, T, d50, pile)
    worst, n_touch = seam_overlap(g, tile, x0, x1, W)
    out = {"grains": len(grains), "packing": vol / (area * T),
           "packing_bulk": vol_bulk / (area * (T - 2 * d50)),
           "seam_overlap_max_r": worst, "seam_contacts": n_touch,
           "measure_wall_s": time.time() - t0,
           "seams": {k: {kk: vv for kk, vv in v.items() if kk != "profile"}
                     for k, v in seams.items()}}
    return out


def show(name, m):
    print(f"{name}: {m['grains']} grains, packing {m['packing']:.4f} (bulk "
          f"{m['packing_bulk']:.4f}); largest overlap across a seam "
          f"{m['seam_overlap_max_r']:.4f} r ({m['seam_contacts']} pairs in contact)")
    for k, s in m["seams"].items():
        i = s["interior"]
        print(f"  {k}-seams: phi {s['seam']['phi']:.4f} against {i['phi_mean']:.4f} +- "
              f"{i['phi_std']:.4f} [{i['phi_min']:.4f}, {i['phi_max']:.4f}] (z {s['z_phi']:+.2f}); "
              f"top {s['seam']['top'] * 1e3:.4f} mm against {i['top_mean'] * 1e3:.4f} +- "
              f"{i['top_std'] * 1e3:.4f} mm (z {s['z_top']:+.2f}); {i['n']} interior strips")


def main():
    case = json.load(open(os.environ["SAND_BED_CASE"]))
    if not sand_bed._tile(case):
        print("the case has no scene.bed_tile_m: nothing is tiled")
        return 2
    grains, info = sand_bed.load_or_deposit(case, os.environ["SAND_BED_CACHE"])
    res = {"periodic": dict(measure(case, grains), path=info["path"], cache=info["cache"],
                            deposit_wall_s=info["deposit_wall_s"])}
    show("periodic tile", res["periodic"])
    if os.environ.get("SEAMS_WALLS"):
        cpu = time.process_time()
        walls, stats = sand_bed._tiled(case, sand_bed._tile(case), periodic=False)
        res["walls"] = dict(measure(case, walls), tile_grains=stats["tile_grains"],
                            deposit_wall_s=stats["deposit_wall_s"],
                            deposit_cpu_s=time.process_time() - cpu)
        show("tile between walls", res["walls"])
    print("RESULT " + json.dumps(res), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
