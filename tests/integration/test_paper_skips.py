"""The paper case's skips on a small bed of real grains (cases/scour-paper-tiny).

scour-paper-tiny has scour-paper's 270 um sand, fluid step, frozen depth and sleep
rules around a 4 mm pile: a few thousand grains, 0.01 s after a 5 ms spin-up. The
run must end in balance, put the bed outside 1 D of the pile to sleep at the release
(and leave those grains where they were), keep the grains next to the pile moving,
and give `scour bench paper`'s cost record over the released stretch.
"""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT
from postproc.bed import read_grains


@pytest.fixture(scope="module")
def tiny_run(built, tmp_path_factory):
    out = tmp_path_factory.mktemp("paper-tiny") / "run"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "scour", "run", "scour-paper-tiny", "--out",
                        str(out)], cwd=ROOT, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return out


def _case(run):
    return json.loads((run / "case.json").read_text())


def _run_tiny(tmp_path, *sets):
    """scour-paper-tiny with these --set overrides; its run directory."""
    out = tmp_path / "run"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    args = [a for kv in sets for a in ("--set", kv)]
    r = subprocess.run([sys.executable, "-m", "scour", "run", "scour-paper-tiny", "--out",
                        str(out), *args], cwd=ROOT, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return out


def _moves(out, c):
    """(x, y, z at t = 0, distance moved in x-z by the end), grain by grain."""
    g0 = read_grains(out / "yade" / "grains" / "0.csv")
    g1 = read_grains(out / "yade" / "grains" / f"{c['run']['end_time_s']:g}.csv")
    i0 = {int(i): k for k, i in enumerate(g0["id"])}
    k0 = np.array([i0[int(i)] for i in g1["id"]])
    x, y, z = g0["x_m"][k0], g0["y_m"][k0], g0["z_m"][k0]
    return x, y, z, np.hypot(g1["x_m"] - x, g1["z_m"] - z)


def test_the_bed_outside_the_radius_sleeps_and_stays_put(tiny_run):
    c = _case(tiny_run)
    log = (tiny_run / "log.yade").read_text()
    assert "grains asleep at the release" in log
    final = json.loads((tiny_run / "yade" / "final.json").read_text())["freezing"]
    assert final["fell_asleep"] > 0 and final["asleep"] > 0 and final["frozen"] > 0
    g0 = read_grains(tiny_run / "yade" / "grains" / "0.csv")
    snaps = sorted((tiny_run / "yade" / "grains").glob("*.csv"), key=lambda p: float(p.stem))
    g1 = read_grains(snaps[-1])
    assert float(snaps[-1].stem) == pytest.approx(c["run"]["end_time_s"])
    i0 = {int(i): k for k, i in enumerate(g0["id"])}
    k0 = np.array([i0[int(i)] for i in g1["id"]])
    move = np.sqrt((g1["x_m"] - g0["x_m"][k0]) ** 2 + (g1["y_m"] - g0["y_m"][k0]) ** 2
                   + (g1["z_m"] - g0["z_m"][k0]) ** 2)
    W = c["domain"]["max_m"][1]
    r = np.hypot(g1["x_m"] - c["pile"]["x_m"], g1["y_m"] - 0.5 * W)
    R = c["scene"]["sleep_exclusion_radius_m"]
    d50 = c["grains"]["diameter_m"]
    far, near = r > R + 4 * d50, r < R - 2 * d50
    # most of the far bed never moved (asleep or frozen all along), the near bed did
    assert np.mean(move[far] == 0.0) > 0.5, np.mean(move[far] == 0.0)
    assert np.mean(move[near] > 0.0) > 0.5, np.mean(move[near] > 0.0)
    # the fixed base did not move anywhere, the pile's foot included
    base = g0["z_m"][k0] < c["scene"]["fixed_base_m"]
    assert base.sum() > 100 and np.all(move[base] == 0.0), np.max(move[base])
    assert f"{base.sum()} fixed (the base" in log


def test_grains_balance(tiny_run):
    b = json.loads((tiny_run / "yade" / "grain_balance.json").read_text())
    assert b["balanced"] and b["grains_lost"] == 0


def test_the_cost_record_covers_the_released_stretch(tiny_run):
    from scour.bench import paper
    c = _case(tiny_run)
    cost = paper.cost(tiny_run, c["run"]["end_time_s"] - c["scene"]["spinup_time_s"])
    for k in ("grains", "cells", "simulated_s", "wall_s", "wall_h_per_simulated_s",
              "effective_particle_steps_per_s_per_core", "share_dem", "share_exchange_yade",
              "share_fluid_locate", "share_fluid_kernel", "share_fluid_solve", "share_io",
              "share_other", "peak_rss_gb"):
        assert k in cost, k
    shares = sum(cost[k] for k in ("share_dem", "share_exchange_yade", "share_fluid_locate",
                                   "share_fluid_kernel", "share_fluid_solve", "share_io",
                                   "share_other"))
    assert shares == pytest.approx(1.0, abs=1e-6)
    assert cost["simulated_s"] == pytest.approx(0.01, rel=0.06)
    ty = json.loads((tiny_run / "yade" / "timing.json").read_text())
    assert cost["grains"] == ty["at_release"]["grains"] > 1000
    assert cost["wall_s"] < ty["loop_wall_s"]
    assert cost["peak_rss_gb"]["yade"] > 0 and cost["peak_rss_gb"]["fluid"] > 0
    # the collider the freezer replaced is still counted
    assert any(e.get("replaced") for e in ty["engines"])


def test_a_delayed_sleep_lets_the_released_bed_move_first(built, tmp_path):
    """scene.sleep_delay_s: the bed is integrated for that long after the release, then
    falls asleep as at the release; the grains far from the pile moved meanwhile."""
    out = _run_tiny(tmp_path, "scene.sleep_delay_s=0.004")
    log = (out / "log.yade").read_text()
    i_release = log.index("grains released")
    i_plan = log.index("the bed falls asleep at iteration")
    i_sleep = log.index("grains asleep at the release")
    assert i_release < i_sleep and i_plan < i_sleep
    final = json.loads((out / "yade" / "final.json").read_text())["freezing"]
    assert final["asleep"] > 0
    c = _case(out)
    x, y, z, move = _moves(out, c)
    r_axis = np.hypot(x - c["pile"]["x_m"], y - 0.5 * c["domain"]["max_m"][1])
    far = (r_axis > c["scene"]["sleep_exclusion_radius_m"] + 4 * c["grains"]["diameter_m"]) \
        & (z > c["scene"]["bed_thickness_m"] - c["scene"]["frozen_depth_m"])
    # asleep from the release (the shipped case) most of these never move at all
    assert np.mean(move[far] > 0.0) > 0.5, np.mean(move[far] > 0.0)


def test_no_grain_sleeps_in_the_wake_band(built, tmp_path):
    """scene.sleep_exclusion_wake_m: the band downstream of the axis (as wide as the
    sleep circle) stays awake; ahead of the axis, outside the circle, the bed sleeps."""
    out = _run_tiny(tmp_path, "scene.sleep_exclusion_wake_m=0.008")
    c = _case(out)
    x, y, z, move = _moves(out, c)
    R, xp = c["scene"]["sleep_exclusion_radius_m"], c["pile"]["x_m"]
    surface = z > c["scene"]["bed_thickness_m"] - c["scene"]["frozen_depth_m"]
    wake = surface & (x > xp + R + 4 * c["grains"]["diameter_m"]) & (x < xp + 0.008)
    r_axis = np.hypot(x - xp, y - 0.5 * c["domain"]["max_m"][1])
    ahead = surface & (x < xp) & (r_axis > R + 2 * c["grains"]["diameter_m"])
    assert wake.sum() > 50 and ahead.sum() > 20
    assert np.mean(move[wake] > 0.0) > 0.5, np.mean(move[wake] > 0.0)
    assert np.mean(move[ahead] == 0.0) > 0.3, np.mean(move[ahead] == 0.0)


def test_the_held_bed_costs_an_exchange_not_a_dem_step(tiny_run):
    """While the spin-up holds a bed where nothing moves, FoamCoupling and the integrator
    run on the exchange iterations only, and the hold's snapshots are the first one's
    file (and no body moved in the hold, which the release checks)."""
    c = _case(tiny_run)
    assert "moved during the hold" not in (tiny_run / "log.yade").read_text()
    timing = json.loads((tiny_run / "yade" / "timing.json").read_text())
    at = timing["at_release"]
    counts = {e["label"]: e["count"] for e in at["engines"]}
    n = c["coupling"]["dem_steps_per_exchange"]
    assert at["iter"] == n * at["exchange"] and n > 1
    # iterations 0 .. release (the release's own is an exchange): one in n integrated
    assert counts["foam"] == counts["newton"] == at["exchange"] + 1, counts
    assert counts["reset"] == at["iter"] + 1, counts
    grains = tiny_run / "yade" / "grains"
    spin = c["scene"]["spinup_time_s"]
    held = [p for p in grains.glob("*.csv") if 0 < float(p.stem) <= spin + 1e-12]
    assert held, sorted(p.name for p in grains.glob("*.csv"))
    first = (grains / "0.csv").stat()
    assert all(p.stat().st_ino == first.st_ino for p in held)
    # after the release every step is integrated again
    total = {e["label"]: e["count"] for e in timing["engines"]}
    after = timing["iterations"] - at["iter"] - 1
    assert total["newton"] - counts["newton"] == total["foam"] - counts["foam"] == after > 0
