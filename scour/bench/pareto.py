# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""`scour bench settling --pareto`: run time against error over the settings of one case.

Around the validated setting of one ten Cate case (E4 by default: 10x10x16 = 1,600
cells, dt_fluid 5e-4 s, 50 DEM steps per exchange, Gaussian-kernel fluid fraction) it
varies one thing at a time, for our solver:
    mesh              5x5x8 (20 mm cells) and 15x15x24 (6.7 mm cells)
    dt_fluid          1e-3 and 2.5e-4 s (= the exchange interval; 50 DEM steps each)
    coupling interval 25 and 100 DEM steps per exchange at dt_fluid 5e-4 s (scourFoam
                      exchanges every fluid step; the case has no other interval)
    fluid fraction    'centroid' (bench_settling.CENTROID: that also drops the kernel
                      sampling, the undisturbed correction and the history force, which
                      the case ties to the kernel); on the 10 mm cells the cell/grain
                      guard refuses it (the sphere fills its cell), so it runs with
                      allow_unstable, and once more on the 20 mm cells, where the guard
                      admits it (the one row that changes two things)
and the same mesh and dt variations for DPMFoam (alpha_c = 1, as `scour bench settling`).
Each run goes through bench_settling.run_row (the same runner and metrics), one at a time.

Writes under OUT/:
    bench_pareto.csv   solver,case,cells,dt_s,coupling_interval,void_fraction,wall_s,
                       plateau_rel_error,gap_rms_error_d
    bench_pareto.md    the same with the setting's label and which runs are on the
                       Pareto fronts (wall time against |plateau error|, against gap RMS)
    bench_pareto.json  every row with all its fields
    bench_pareto.png   error against wall time (log x), ours and DPMFoam, fronts marked
    <case>/<solver>_<label>/   the run directories
A front is over all runs of both solvers: a run is on it when no other run is at once
no slower and no less accurate (and better in one of the two).
"""
from __future__ import annotations

import json
import math
import time
from pathlib import Path

from postproc import plots
from scour.core import tables
from scour.core.atomic import write_json, write_text
from scour.core.errors import CaseError

from . import settling as bs

CASES = ("E4", "E1")
CSV_COLUMNS = ["solver", "case", "cells", "dt_s", "coupling_interval", "void_fraction",
               "wall_s", "plateau_rel_error", "gap_rms_error_d"]
BASE_CELLS, BASE_DT, BASE_DEM = [10, 10, 16], 5e-4, 50
COARSE, FINE = [5, 5, 8], [15, 15, 24]


def settings(case: str) -> list:
    """One at a time around the validated setting (the first row of each solver)."""
    S = bs.Setting
    ours = [S("scourFoam", "base", BASE_CELLS, BASE_DT, BASE_DEM, note="validated setting"),
            S("scourFoam", "cells200", COARSE, BASE_DT, BASE_DEM, note="20 mm cells"),
            S("scourFoam", "dt0.001", BASE_CELLS, 1e-3, BASE_DEM, note="dt_fluid 1e-3 s"),
            S("scourFoam", "dt0.00025", BASE_CELLS, 2.5e-4, BASE_DEM, note="dt_fluid 2.5e-4 s"),
            S("scourFoam", "dem25", BASE_CELLS, BASE_DT, 25, note="25 DEM steps per exchange"),
            S("scourFoam", "dem100", BASE_CELLS, BASE_DT, 100, note="100 DEM steps per exchange"),
            S("scourFoam", "centroid", BASE_CELLS, BASE_DT, BASE_DEM, void_fraction="centroid",
              note="centroid fluid fraction, cellPoint sampling, no history force"),
            S("scourFoam", "centroid_cells200", COARSE, BASE_DT, BASE_DEM,
              void_fraction="centroid", note="centroid on 20 mm cells, where the guard admits it"),
            S("scourFoam", "cells5400", FINE, BASE_DT, BASE_DEM, note="6.7 mm cells")]
    dpm = [S("DPMFoam", "base", BASE_CELLS, BASE_DT, note="alpha_c = 1"),
           S("DPMFoam", "cells200", COARSE, BASE_DT, note="20 mm cells, alpha_c = 1"),
           S("DPMFoam", "dt0.001", BASE_CELLS, 1e-3, note="alpha_c = 1"),
           S("DPMFoam", "dt0.00025", BASE_CELLS, 2.5e-4, note="alpha_c = 1"),
           S("DPMFoam", "cells5400", FINE, BASE_DT, note="6.7 mm cells, alpha_c = 1")]
    # the dearest (finest mesh) last, DPMFoam's cheap runs first
    return dpm[:-1] + ours[:-1] + [dpm[-1], ours[-1]]


# ---- the front and the tables -------------------------------------------------

def error_of(key: str, absolute: bool = False):
    """The error a front is drawn against: row -> row[key] (its size if absolute), or
    None where the row has none. Shared with the scour bench (bench_scour.py)."""
    def error(r):
        v = r.get(key)
        return None if v is None else (abs(v) if absolute else v)
    return error


_abs_plateau = error_of("plateau_rel_error", absolute=True)
_gap = error_of("gap_rms_error_d")


ERRORS = {"plateau": _abs_plateau, "gap": _gap}


def _ok(v) -> bool:
    return isinstance(v, (int, float)) and math.isfinite(v)


def pareto_front(rows: list, error=_abs_plateau, cost="wall_s") -> list:
    """Indices (into rows, ordered by cost) of the runs no other run dominates: none is
    at once no dearer and no less accurate, and strictly better in one. Failed rows and
    rows without a finite cost or error take no part."""
    pts = [(float(r[cost]), float(error(r)), i) for i, r in enumerate(rows)
           if not r.get("failed") and _ok(r.get(cost)) and _ok(error(r))]
    front = []
    for c, e, i in pts:
        if not any((c2 <= c and e2 <= e) and (c2 < c or e2 < e) for c2, e2, _ in pts):
            front.append((c, e, i))
    return [i for _, _, i in sorted(front)]


def mark_fronts(rows: list) -> None:
    """Set front_plateau / front_gap on every row (True on the front)."""
    for key, fn in ERRORS.items():
        on = set(pareto_front(rows, fn))
        for i, r in enumerate(rows):
            r[f"front_{key}"] = i in on


def _cell(k, v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if k == "plateau_rel_error":
        return f"{100 * v:+.1f} %"
    if k == "gap_rms_error_d":
        return f"{v:.3f}"
    if k in ("wall_s", "cpu_s"):
        return f"{v:.1f}"
    if k == "dt_s":
        return f"{v:g}"
    if k.startswith("front_"):
        return "yes" if v else ""
    return tables.fmt(v)


def markdown(rows: list) -> list:
    cols = ["solver", "setting", "case", "cells", "dt_s", "coupling_interval", "void_fraction",
            "wall_s", "cpu_s", "plateau_rel_error", "gap_rms_error_d", "front_plateau",
            "front_gap"]
    out = []
    for r in rows:
        q = dict(r)
        if q.get("failed"):
            q["wall_s"], q["plateau_rel_error"] = None, None
            q["setting"] = f"{q.get('setting')} (failed)"
        out.append(q)
    return tables.markdown(cols, [{k: _cell(k, q.get(k)) for k in cols} for q in out], cell=str)


def write_tables(rows: list, out: Path, end_time: float | None = None) -> None:
    out = Path(out)
    mark_fronts(rows)
    tables.write_csv(out / "bench_pareto.csv", CSV_COLUMNS, rows)
    lines = markdown(rows)
    lines += ["", "wall_s: the whole run on a shared 2-core machine; plateau_rel_error against "
              "the measured maximum speed (+ = too fast); front_*: on the Pareto front of wall "
              "time against |plateau error| / gap RMS over all runs."]
    if end_time:
        lines.append(f"Simulated time capped at {end_time:g} s: the gap RMS covers only that "
                     f"part of the fall; use the plateau error.")
    for r in rows:
        if r.get("failed"):
            lines.append(f"- {r['solver']} {r.get('setting')} failed: {r['failed']}")
    write_text(out / "bench_pareto.md", "\n".join(lines) + "\n")
    write_json(out / "bench_pareto.json", {"rows": rows, "end_time_s": end_time}, default=str)


def figure(rows: list, path: Path, title: str = "") -> None:
    """Two panels, |plateau error| and gap RMS against wall time (log x and y); blue = ours,
    red = DPMFoam; each run labelled, the front over both solvers drawn as a step line
    and its runs ringed."""
    plt = plots.pyplot()
    ok = [r for r in rows if not r.get("failed")]
    panels = [("plateau", "|plateau speed error| vs measured maximum (%)", 100.0),
              ("gap", "gap RMS error (d)", 1.0)]
    panels = [p for p in panels if any(_ok(ERRORS[p[0]](r)) for r in ok)]
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 4.8), squeeze=False)
    style = {"scourFoam": ("tab:blue", "o"), "DPMFoam": ("tab:red", "s")}
    for ax, (key, ylabel, scale) in zip(axes[0], panels):
        fn = ERRORS[key]
        for solver, (col, mk) in style.items():
            sel = [r for r in ok if r["solver"] == solver and _ok(fn(r))]
            ax.plot([r["wall_s"] for r in sel], [scale * fn(r) for r in sel], linestyle="none",
                    marker=mk, color=col, ms=7, label=solver)
            for r in sel:
                ax.annotate(r.get("setting", ""), (r["wall_s"], scale * fn(r)), fontsize=7,
                            xytext=(4, 3), textcoords="offset points", color=col)
        idx = pareto_front(ok, fn)
        if idx:
            fx = [ok[i]["wall_s"] for i in idx]
            fy = [scale * fn(ok[i]) for i in idx]
            ax.step(fx, fy, where="post", color="k", lw=1, ls="--", label="Pareto front")
            ax.plot(fx, fy, linestyle="none", marker="o", ms=13, mfc="none", mec="k")
        ax.set_xscale("log")
        ax.set_yscale("log")     # errors span 3 % to a few 100 %
        ax.set(xlabel="wall-clock time (s), shared 2-core machine", ylabel=ylabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _previous_rows(out: Path) -> dict:
    f = Path(out) / "bench_pareto.json"
    if not f.exists():
        return {}
    return {(r["solver"], r.get("setting")): r for r in json.loads(f.read_text())["rows"]}


def main(case: str, out: Path, end_time: float | None = None, only=None) -> list:
    """Run the Pareto bench for one case; returns its rows. only: labels
    "solver:setting" to run; the other settings keep their rows from OUT's
    bench_pareto.json, if there (all are run if only is None)."""
    if case not in CASES:
        raise ValueError(f"pareto bench case {case!r}: one of {CASES}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    extra = bs.cap_overrides(end_time)
    prev = _previous_rows(out) if only else {}
    rows, t_all = [], time.time()
    for s in settings(case):
        if only and f"{s.solver}:{s.label}" not in only:
            if (s.solver, s.label) in prev:
                rows.append(prev[(s.solver, s.label)])
            continue
        m, _ = bs.run_row(case, s, out, extra)
        m.setdefault("setting", s.label)
        rows.append(m)
        write_tables(rows, out, end_time)
    write_tables(rows, out, end_time)
    if any(not r.get("failed") for r in rows):
        cap = f", simulated time capped at {end_time:g} s" if end_time else ""
        figure(rows, out / "bench_pareto.png",
               title=f"ten Cate {case}: run time against error, scourFoam and DPMFoam "
                     f"(alpha_c = 1), one setting varied at a time{cap}")
    for i in pareto_front(rows):
        r = rows[i]
        print(f"[bench] front (|plateau error|): {r['solver']} {r['setting']} wall "
              f"{r['wall_s']:.1f} s, {100 * r['plateau_rel_error']:+.1f} %", flush=True)
    print(f"[bench] total {time.time() - t_all:.0f} s -> {out}/bench_pareto.csv", flush=True)
    return rows


def command(args) -> int:
    """`scour bench settling --pareto [--case E4|E1]`: 1 if a run failed."""
    if args.case not in (None, "E4", "E1"):
        raise CaseError(f"bench settling --pareto --case {args.case!r}: E4 or E1")
    out = Path(args.out or "runs/bench-settling-pareto")
    rows = main(args.case or "E4", out, end_time=args.end_time)
    print(f"[bench] table: {out}/bench_pareto.md, plot: {out}/bench_pareto.png")
    return 1 if any(r.get("failed") for r in rows) else 0
