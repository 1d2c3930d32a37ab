# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""What a finished run leaves and says: a sand-bed run's metrics and bed files
(postproc/scour_run.py), a periodic bed's bedload (postproc/bedload.py), the VTK
export of the others, and the closing lines."""
from __future__ import annotations

from postproc import bedload, export, scour_run
from scour.core.atomic import write_json


def measure_text(v) -> str:
    """A measure that may be undefined (None: e.g. no far field beside a bed that fills
    the channel): '-', else 3 digits. The run's summary and `scour export-bed` print it."""
    return "-" if v is None else f"{v:.3g}"


def finish(c, out, rec) -> list:
    """Post-process a finished run in out; returns the lines to print."""
    if c.scene.kind == "sand_bed":
        m = scour_run.finish(out, rec)
        below = m["max_scour_below_far_field_m"]
        eq = m["equilibrium"]
        refs = ", ".join(f"{k} {v:.2f}" for k, v in eq["references_S_over_D"].items())
        return [f"[scour] done in {rec['wall_s']:.1f} s: {out}  max scour "
                f"{m['max_scour_depth_m']:.4g} m ({m['max_scour_depth_m'] / m['d50_m']:.2f} d50) "
                f"at {m['max_scour_location_m']} ({measure_text(below)} m below the far field's "
                f"current level), far-field change "
                f"{measure_text(m['far_field_bed_change_m'])} m; grains {m['grains_initial']} = "
                f"{m['grains_in_bed']} in bed + {m['grains_removed']} removed + "
                f"{m['grains_lost']} lost; bed files: {out}/bed/, metrics: {out}/metrics.json",
                f"[scour] S/D simulated {eq['simulated_S_over_D']:.3f} after "
                f"{m['simulated_s']:.3g} s; equilibrium references (hours of scour): {refs}"]
    if c.scene.kind == "periodic_bed":
        return _bedload_lines(c, out, rec)
    summ = export.export(out)
    if summ.get("fluid_only"):
        return [f"[scour] done in {rec['wall_s']:.1f} s: {out}  (fluid only, "
                f"{len(summ['write_times'])} write times; ParaView: {out}/fluid/fluid.foam)"]
    return [f"[scour] done in {rec['wall_s']:.1f} s: {out}  ({summ['grains']} grains, "
            f"{summ['exchanges']} exchanges, momentum imbalance <= "
            f"{summ['max_momentum_imbalance']:.1e}; ParaView: {out}/vtk/, "
            f"{out}/fluid/fluid.foam)"]


def _bedload_lines(c, out, rec) -> list:
    """A periodic bed: its bedload rate over the second half (metrics.json), or why not."""
    try:
        m = bedload.analyse(out, c)
    except (OSError, ValueError) as e:
        return [f"[scour] done in {rec['wall_s']:.1f} s: {out}  (no bedload rate: {e})"]
    write_json(out / "metrics.json", m)
    return [f"[scour] done in {rec['wall_s']:.1f} s: {out}  q* {m['q_star']:.3g} +- "
            f"{m['q_star_stderr']:.2g} over {m['average_from_s']:.3g}-{m['average_to_s']:.3g} s "
            f"at Shields {m['shields']:.4g} on the measured bed surface "
            f"({m['bed_surface_m']:.4g} m; Wong & Parker {m['q_star_wong_parker']:.3g}, MPM "
            f"{m['q_star_mpm']:.3g}); {m['grains']} grains; metrics: {out}/metrics.json"]
