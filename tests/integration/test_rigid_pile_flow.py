"""Roulund et al. (2005) rigid-bed pile flow: the approach flow decelerates towards
the pile and reverses under the horseshoe vortex in front of it (xcoarse mesh, 12 s
simulated: about 1 min on 2 idle cores)."""
import numpy as np

from postproc import pile_flow
from scour import case as case_mod
from scour.launch import run as run_mod
from scour.validate import rigid_pile as validate_pile

from conftest import ROOT


def test_approach_flow_decelerates_and_reverses_at_the_bed(built, tmp_path):
    base = case_mod.load(ROOT / "cases" / "rigid-pile")
    c = case_mod.load(ROOT / "cases" / "rigid-pile",
                      validate_pile.level_overrides("xcoarse", base)
                      + ["run.end_time_s=12", "run.write_interval_s=12",
                         "flow.average_start_s=6", "run.fluid_ranks=2"])
    run_mod.launch(c, tmp_path / "run", echo=False)
    m = pile_flow.analyse(tmp_path / "run", tmp_path / "out")
    # reversed near-bed flow ahead of the pile: separation 0.3-1.5 D ahead of its
    # front (horseshoe-vortex separation for delta/D ~ 1; docs/rigid-pile.md)
    assert m["separation_x_over_D_from_front"] is not None, m
    assert 0.3 <= m["separation_x_over_D_from_front"] <= 1.5, m
    # U_x at z = 5 cm on the plane of symmetry falls towards the pile
    rows = np.genfromtxt(tmp_path / "out" / "profiles.csv", delimiter=",", names=True,
                         dtype=None, encoding=None)
    up = [(r["x_over_D"], r["Ux_over_V"]) for r in rows
          if str(r["line"]) == "symmetry_z5cm" and r["x_over_D"] < 0
          and np.isfinite(r["Ux_over_V"])]
    up.sort()
    far = [u for x, u in up if x < -2.5]
    near = [u for x, u in up if -0.7 < x < -0.5]
    assert far and near, up[:5]
    assert np.mean(near) < 0.8 * np.mean(far), (np.mean(near), np.mean(far))
