"""A run that blows up stops quickly with a message naming where, and does not hang.

DEM side: the resting bed with a DEM step 500x its critical step
(grains.contact_time_s = 1e-7 s: critical 1.9e-8 s against 1e-5 s), let through by
the expert flag run.allow_unstable: the grains on the floor gain energy at every
contact step; YADE's blow-up check (yade_scripts/blowup.py) stops the run at an
exchange (measured: DEM step 240 of 5000, a grain at 262 m/s against 8.9 m/s).

Fluid side: the same bed with a planted 1e30 m/s in one cell of the initial velocity
field, away from the grains (OpenFOAM does not read 'nan'; 1e30 squares without
overflowing, so no floating-point trap fires first); scourFoam's field check
(checkFields.H) stops after the first step, naming the field, the cell, its position,
the time and the limit.
"""
import re
import subprocess
import sys
import time

import pytest

from conftest import ROOT
from scour.core import checkpoint_files
from scour.launch import resume as resume_mod


def _scour(args, timeout_s=90):
    t0 = time.time()
    p = subprocess.run([sys.executable, "-m", "scour"] + args, cwd=ROOT, capture_output=True,
                       text=True, timeout=timeout_s)
    return p, time.time() - t0


def test_dem_blowup_is_named(built, tmp_path):
    out = tmp_path / "run"
    over = ["grains.contact_time_s=1e-7", "scene.settle_time_s=0", "run.end_time_s=0.05",
            "run.allow_unstable=true", "run.stall_timeout_s=30"]
    p, wall = _scour(["run", "resting_bed", "--out", str(out)]
                     + [a for o in over for a in ("--set", o)])
    print(f"{wall:.1f} s: {p.stderr.strip()}")
    assert p.returncode == 1
    assert "would refuse" in p.stdout and "DEM critical step" in p.stdout  # warned first
    err = p.stderr
    assert "YADE stopped on a blow-up: BLOW-UP: grain" in err, err
    at = re.search(r"DEM step (\d+) \(coupled time (\S+) s\)", err)
    assert at, err
    assert re.search(r"grain \d+ (moves at|has a non-finite state)", err), err
    assert "checkpoint" in err
    # stopped promptly: at the step it names, well before the end, nothing saved after it
    from scour import case as case_mod
    c = case_mod.load(ROOT / "cases" / "resting_bed", over)
    step, t = int(at.group(1)), float(at.group(2))
    steps = round(c.run.end_time_s / c.coupling.dt_dem_s)
    assert 0 < step < 0.5 * steps and 0 < t < 0.5 * c.run.end_time_s, (step, steps, t)
    saved = checkpoint_files.names(out / "yade" / "checkpoints")
    assert all(float(n) <= t for n in saved), (saved, t)


def test_refused_without_expert_flag(built, tmp_path):
    p, _ = _scour(["run", "resting_bed", "--out", str(tmp_path / "run"),
                   "--set", "grains.contact_time_s=1e-6"])
    assert p.returncode == 2 and "DEM critical step" in p.stderr
    assert not (tmp_path / "run").exists()


def test_fluid_explosion_is_named(built, tmp_path):
    from scour import case as case_mod
    from scour.core.errors import RunError
    from scour.launch import prepare as prepare_mod
    from scour.launch import run as run_mod
    c = case_mod.load(ROOT / "cases" / "resting_bed", ["run.stall_timeout_s=30"])
    out = tmp_path / "run"
    prepare_mod.prepare(c, out)
    # plant 1e30 m/s in the initial velocity of cell 904 (top layer, centre: no grain
    # samples it, so the exchange passes and the solve carries it)
    u = out / "fluid" / "0" / "U"
    text = u.read_text()
    n = c.n_cells
    values = "\n".join("(1e30 0 0)" if i == 904 else "(0 0 0)" for i in range(n))
    text, k = re.subn(r"internalField\s+uniform\s+\([^)]*\);",
                      f"internalField nonuniform List<vector>\n{n}\n(\n{values}\n);", text)
    assert k == 1, "0/U has no uniform internalField to replace"
    u.write_text(text)
    t0 = time.time()
    try:
        run_mod.launch(c, out, echo=False, resume_t=None, prepared=True)
    except RunError as e:
        msg = str(e)
    else:
        raise AssertionError("the run with 1e30 m/s in U completed")
    print(f"{time.time() - t0:.1f} s: {msg}")
    assert "the fluid solver stopped on a blow-up: exploding U in cell" in msg, msg
    at = re.search(r"at \(\S+ \S+ \S+\) m, time (\S+) s, time step 1\b", msg)
    assert at, msg
    assert "> scourMaxVelocity" in msg, msg
    # stopped promptly: after the first step, and no fluid time was written after it
    assert float(at.group(1)) == pytest.approx(c.coupling.dt_fluid_s)
    assert resume_mod.fluid_times_written(out / "fluid") == {}
