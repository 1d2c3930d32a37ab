"""scour/profile.py on a synthetic run directory: the shares follow their definitions."""
import json

import pytest

from scour import case as case_mod
from scour.bench import timings as profile
from conftest import ROOT


def _run_dir(tmp_path, receive_s, solve_s, slept_s=None):
    """3 exchanges of 1,024 grains; YADE: 10 s DEM, 1 s FoamCoupling, 0.5 s I/O, wall 12 s."""
    c = case_mod.load(ROOT / "cases" / "resting_bed")
    tmp_path.mkdir(parents=True, exist_ok=True)
    case_mod.save_json(c, tmp_path / "case.json")
    (tmp_path / "yade").mkdir()
    eng = [("contacts", "InteractionLoop", 9.0, 30), ("newton", "NewtonIntegrator", 1.0, 30),
           ("foam", "FoamCoupling", 1.0, 30), ("checkpoint", "PyRunner", 0.5, 1),
           ("guard", "PyRunner", 0.2, 3)]
    (tmp_path / "yade" / "timing.json").write_text(json.dumps({
        "loop_wall_s": 12.0, "process_wall_s": 13.0, "iterations": 30, "threads": 1,
        "engines": [{"label": l, "class": k, "exec_s": s, "count": n} for l, k, s, n in eng]}))
    lines = []
    for k in range(3):
        # the solver's line since idleWait: the part of receive slept follows it
        slept = "" if slept_s is None else f", slept {slept_s[k]}"
        lines.append(f"Coupling: 1024 grains, stage wall s: receive {receive_s[k]}{slept}, "
                     f"locate 0.1, map+eps 0.1, forces 0.05, send 0.05, sources 0.01, "
                     f"kernel lists rebuilt 0, kernel weights kept 0")
        lines.append(f"Timing: solve {solve_s[k]} s, write 0.001 s")
    (tmp_path / "log.scourFoam.1").write_text("\n".join(lines) + "\n")
    return tmp_path


def test_dem_bound_run(tmp_path):
    # the fluid waits 3 s for YADE after each step: YADE never waits for the solve
    p = profile.analyse(_run_dir(tmp_path, [0.001, 3.0, 3.0], [0.2, 0.2, 0.2]))
    assert p["share_dem"] == pytest.approx(10 / 12)
    assert p["share_cfd"] == 0
    assert p["share_exchange"] == pytest.approx(1 / 12)
    assert p["share_io"] == pytest.approx(0.5 / 12)
    total = p["share_dem"] + p["share_cfd"] + p["share_exchange"] + p["share_io"] + p["share_other"]
    assert total == pytest.approx(1.0)
    assert p["particle_steps_per_s_per_core"] == pytest.approx(1024 * 30 / 10)
    assert p["cell_steps_per_s"] == pytest.approx(1024 * 3 / 0.6)
    assert p["busy_cfd"] == pytest.approx((0.6 + 0.03) / 12)


def test_fluid_bound_steps_move_time_to_cfd(tmp_path):
    # the fluid never waits (receive = packing time only) and works 4.011 s after each
    # exchange, YADE (12 - 1) / 3 s between exchanges: YADE waits the difference
    p = profile.analyse(_run_dir(tmp_path, [0.001, 0.001, 0.001], [4.0, 4.0, 4.0]))
    wait = 2 * (0.01 + 4.0 + 0.001 - 11 / 3)      # the last step has no next exchange
    assert p["seconds"]["wait_for_fluid"] == pytest.approx(wait)
    assert p["share_cfd"] > 0 and p["share_exchange"] == pytest.approx((1.0 - wait) / 12)


def test_slept_part_of_the_wait_is_read(tmp_path):
    # coupling.idle_sleep_fraction: the stage line carries the part of receive slept;
    # the shares are those of the same run spinning, fluid_asleep tells sleep from spin
    spin = profile.analyse(_run_dir(tmp_path / "spin", [0.001, 3.0, 3.0], [0.2] * 3))
    slept = profile.analyse(_run_dir(tmp_path / "slept", [0.001, 3.0, 3.0], [0.2] * 3,
                                     slept_s=[0.0, 2.7, 2.7]))
    assert slept["seconds"]["fluid_slept"] == pytest.approx(5.4)
    assert slept["fluid_asleep"] == pytest.approx(5.4 / 12)
    assert spin["fluid_asleep"] == 0 and spin["seconds"]["fluid_slept"] == 0
    for k in ("share_dem", "share_cfd", "share_exchange", "share_io", "fluid_idle"):
        assert slept[k] == pytest.approx(spin[k])
    assert "(45.0 % asleep)" in profile.table(slept)
    assert "asleep" not in profile.table(spin)


def test_run_without_timing_is_refused(tmp_path):
    d = _run_dir(tmp_path, [0.1] * 3, [0.1] * 3)
    (d / "yade" / "timing.json").unlink()
    with pytest.raises(profile.ProfileError, match="timing.json is missing"):
        profile.analyse(d)
