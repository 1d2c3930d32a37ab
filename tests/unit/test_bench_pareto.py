"""The Pareto bench's front extraction and tables, on synthetic rows (no runs)."""
import csv
import json

import numpy as np
import pytest

from figure_checks import TAB_BLUE, TAB_RED, assert_figure_png, kept_figures
from scour.bench import pareto as bp
from scour.bench import settling as bs


def row(solver, setting, wall, err, gap=None, **kw):
    r = {"solver": solver, "setting": setting, "case": "E4", "cells": 1600, "dt_s": 5e-4,
         "coupling_interval": 50 if solver == "scourFoam" else 1,
         "void_fraction": "kernel" if solver == "scourFoam" else "alpha_c=1",
         "wall_s": wall, "plateau_rel_error": err, "gap_rms_error_d": gap}
    r.update(kw)
    return r


ROWS = [
    row("scourFoam", "base", 50.0, 0.039, 0.40),
    row("scourFoam", "dt0.001", 20.0, 0.040, 0.41),       # front: cheaper, barely worse
    row("scourFoam", "dt0.00025", 120.0, 0.039, 0.40, dt_s=2.5e-4),  # dominated by base
    row("scourFoam", "centroid", 30.0, -0.02, 0.90),      # front on |plateau| (sign ignored)
    row("DPMFoam", "base", 10.0, 0.24, 1.37),             # front: the cheapest
    row("DPMFoam", "dt0.00025", 25.0, 0.24, 1.37),        # dominated
    row("scourFoam", "broken", None, None, failed="RunError: blew up"),
    row("DPMFoam", "nan", 5.0, float("nan")),             # no finite error: no part
]


def test_front_on_plateau_error():
    front = bp.pareto_front(ROWS)
    assert [ROWS[i]["setting"] for i in front] == ["base", "dt0.001", "centroid"]
    assert [ROWS[i]["solver"] for i in front] == ["DPMFoam", "scourFoam", "scourFoam"]


def test_front_on_gap_error_and_ties():
    front = bp.pareto_front(ROWS, bp.ERRORS["gap"])
    assert [(ROWS[i]["solver"], ROWS[i]["setting"]) for i in front] == \
        [("DPMFoam", "base"), ("scourFoam", "dt0.001"), ("scourFoam", "base")]
    # two identical points do not dominate each other: both stay
    twins = [row("a", "x", 1.0, 0.1), row("b", "y", 1.0, 0.1), row("c", "z", 2.0, 0.1)]
    assert bp.pareto_front(twins) == [0, 1]
    assert bp.pareto_front([]) == []


def test_tables(tmp_path):
    rows = [dict(r) for r in ROWS]
    bp.write_tables(rows, tmp_path, end_time=0.8)
    with open(tmp_path / "bench_pareto.csv") as fh:
        got = list(csv.DictReader(fh))
    assert list(got[0].keys()) == bp.CSV_COLUMNS == [
        "solver", "case", "cells", "dt_s", "coupling_interval", "void_fraction", "wall_s",
        "plateau_rel_error", "gap_rms_error_d"]
    assert len(got) == len(ROWS)
    assert got[0]["solver"] == "scourFoam" and float(got[0]["wall_s"]) == 50.0
    assert got[6]["wall_s"] == "" and got[4]["void_fraction"] == "alpha_c=1"
    md = (tmp_path / "bench_pareto.md").read_text().splitlines()
    head = [c.strip() for c in md[0].strip("|").split("|")]
    assert head[:3] == ["solver", "setting", "case"] and head[-2:] == ["front_plateau", "front_gap"]
    body = {tuple(c.strip() for c in ln.strip("|").split("|"))[:2]: ln for ln in md[2:2 + len(ROWS)]}
    dt1 = [c.strip() for c in body[("scourFoam", "dt0.001")].strip("|").split("|")]
    assert dt1[head.index("plateau_rel_error")] == "+4.0 %"
    assert dt1[head.index("front_plateau")] == "yes" and dt1[head.index("front_gap")] == "yes"
    fine = [c.strip() for c in body[("scourFoam", "dt0.00025")].strip("|").split("|")]
    assert fine[head.index("front_plateau")] == "" and fine[head.index("dt_s")] == "0.00025"
    assert ("scourFoam", "broken (failed)") in body
    text = "\n".join(md)
    assert "capped at 0.8 s" in text and "broken failed: RunError: blew up" in text
    js = json.loads((tmp_path / "bench_pareto.json").read_text())
    assert js["end_time_s"] == 0.8 and js["rows"][1]["front_plateau"] is True


def test_figure_draws_each_solvers_runs_and_the_fronts(tmp_path):
    with kept_figures() as figs:
        bp.figure([dict(r) for r in ROWS], tmp_path / "p.png", title="synthetic")
        (fig,) = figs
        plateau, gap = fig.axes
        assert "plateau" in plateau.get_ylabel() and "gap" in gap.get_ylabel()
        for ax, front in ((plateau, [(10.0, 24.0), (20.0, 4.0), (30.0, 2.0)]),
                          (gap, [(10.0, 1.37), (20.0, 0.41), (50.0, 0.40)])):
            lines = {ln.get_label(): ln for ln in ax.get_lines()}
            # the failed run and the one without a finite error are not drawn
            assert list(lines["scourFoam"].get_xdata()) == [50.0, 20.0, 120.0, 30.0]
            assert list(lines["DPMFoam"].get_xdata()) == [10.0, 25.0]
            step = lines["Pareto front"]
            np.testing.assert_allclose(np.column_stack([step.get_xdata(), step.get_ydata()]),
                                       front)
        assert [abs(y) for y in plateau.get_lines()[0].get_ydata()] == \
            pytest.approx([3.9, 4.0, 3.9, 2.0])
    assert_figure_png(tmp_path / "p.png", (2 * 6.2, 4.8), 120, colours=(TAB_BLUE, TAB_RED))


def test_settings_vary_one_thing_at_a_time():
    base = {"scourFoam": None, "DPMFoam": None}
    ss = bp.settings("E4")
    for s in ss:
        if s.label == "base":
            base[s.solver] = s
    for s in ss:
        b = base[s.solver]
        diff = [k for k in ("cells", "dt_s", "dem_steps", "void_fraction")
                if getattr(s, k) != getattr(b, k)]
        want = 0 if s.label == "base" else 2 if s.label == "centroid_cells200" else 1
        assert len(diff) == want, (s.solver, s.label, diff)
    cen = [s for s in ss if s.void_fraction == "centroid"][0]
    assert set(bs.CENTROID) <= set(cen.overrides())
    assert all(s.fluid_fraction == "alpha_c=1" for s in ss if s.solver == "DPMFoam")
