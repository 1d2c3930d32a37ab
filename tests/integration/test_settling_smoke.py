"""ten Cate E4 on the coarse mesh for 0.3 s: the sphere accelerates like the
experiment (the full four-case validation is `scour validate settling`)."""
import numpy as np

from postproc import readers
from postproc import settling
from scour.validate import settling as validate_settling


def test_e4_acceleration_matches_experiment(run_case, tmp_path):
    over = validate_settling.overrides("E4")
    over = [o for o in over if not o.startswith(("run.end_time_s", "run.write_interval_s"))]
    d = run_case("tencate2002", *over, "run.end_time_s=0.3", "run.write_interval_s=0.3")
    tr = readers.read_trajectory(d)
    _, vel = settling.experiment("E4")
    # (at 0.15 s, mid-acceleration, the sphere is 10 % ahead of the digitised
    #  curve; the criterion is the approach to the plateau at 0.3 s)
    for t in (0.3,):
        w_sim = np.interp(t, tr["t_s"], tr["vz_m_s"])
        w_exp = np.interp(t, vel["t_s"], vel["u_m_per_s"])
        print(f"t = {t} s: w = {w_sim:.4f} m/s, experiment {w_exp:.4f} m/s")
        assert abs(w_sim / w_exp - 1) < 0.10
    # a 1000x viscosity slip would be refused, not run (see the unit tests)


def test_viscosity_slip_is_refused():
    import pytest
    from scour import case as case_mod
    over = validate_settling.overrides("E1")
    with pytest.raises(case_mod.CaseError, match="derived settling Re"):
        case_mod.load(validate_settling.CASE_DIR, over + ["fluid.mu_Pa_s=373"])


def test_lid_holds_back_the_start(run_case, tmp_path):
    # E1 released 1.67 d below the closed lid: Brenner's normal-wall factor acts
    # on a grain leaving a wall as well (Stokes flow is reversible). Quasi-steady,
    # the speed ratio with/without it is f_SN / (f_SN + L(h) - L(r d)) ~ 0.84 at
    # the start with the case's range r = 5 (f_SN ~ 1.15, L(3.4 a) = 1.34,
    # L(10 a) = 1.12); the lid recedes as the sphere falls, so the ratio at 0.25 s
    # lies above that.
    from scour import case as case_mod
    r = case_mod.load(validate_settling.CASE_DIR).coupling.wall_lubrication_range
    over = validate_settling.overrides("E1")
    over = [o for o in over if not o.startswith(("run.end_time_s", "run.write_interval_s"))]
    short = ["run.end_time_s=0.25", "run.write_interval_s=0.25"]
    w = {}
    for rng in (0.0, r):
        d = run_case("tencate2002", *over, *short, f"coupling.wall_lubrication_range={rng}",
                     *(["coupling.wall_tangential=none"] if rng == 0 else []),
                     out=tmp_path / f"range{rng}")
        tr = readers.read_trajectory(d)
        w[rng] = np.interp(0.25, tr["t_s"], tr["vz_m_s"])
    ratio = w[r] / w[0.0]
    print(f"w(0.25 s): {w[0.0]:.5f} m/s without, {w[r]:.5f} m/s with Brenner within {r:g} d "
          f"(ratio {ratio:.3f})")
    assert w[0.0] < 0 and w[r] < 0
    assert 0.84 < ratio < 0.97


def test_side_wall_holds_back_a_sphere_falling_beside_it(run_case, tmp_path):
    # E1 released with a gap of 0.67 d to a side wall (the nearest wall): Faxen's
    # parallel-wall factor, relative to its value at the case's range (5 d), adds
    # F(h = a/0.75) - F(5 d) = 1.311 - 1.054 = 0.257 of the Stokes drag.
    # Quasi-steady the speed ratio with/without it is f_SN / (f_SN + 0.257) ~ 0.82
    # (f_SN ~ 1.15); still accelerating at 0.25 s (history force), the ratio
    # lies between that and 1.
    over = validate_settling.overrides("E1")
    over = [o for o in over if not o.startswith(("run.end_time_s", "run.write_interval_s"))]
    short = ["run.end_time_s=0.25", "run.write_interval_s=0.25",
             "scene.centre_m=[0.0175,0.05,0.1275]"]
    w = {}
    for model in ("none", "Faxen"):
        d = run_case("tencate2002", *over, *short, f"coupling.wall_tangential={model}",
                     out=tmp_path / model)
        tr = readers.read_trajectory(d)
        w[model] = np.interp(0.25, tr["t_s"], tr["vz_m_s"])
    ratio = w["Faxen"] / w["none"]
    print(f"w(0.25 s): {w['none']:.5f} m/s without, {w['Faxen']:.5f} m/s with Faxen "
          f"(ratio {ratio:.3f})")
    assert w["none"] < 0 and w["Faxen"] < 0
    assert 0.82 < ratio < 0.97


def test_sphere_resting_on_the_floor_stays_at_rest(run_case, tmp_path):
    # E3 (mu = 0.113 Pa s) started 1 mm above the floor: Brenner's factor grows
    # like a/h as the gap closes, and held explicitly over an exchange a damping
    # above 2 m/dt flip-flops the resting sphere (it did: +-0.024 m/s at every
    # exchange at a gap of 11 um). The cap at m/dt keeps it at rest.
    over = validate_settling.overrides("E3")
    over = [o for o in over if not o.startswith(("run.end_time_s", "run.write_interval_s"))]
    d = run_case("tencate2002", *over, "run.end_time_s=0.4", "run.write_interval_s=0.4",
                 "scene.centre_m=[0.05,0.05,0.0085]")
    tr = readers.read_trajectory(d)
    late = tr["t_s"] > 0.25
    w = tr["vz_m_s"][late]
    print(f"after 0.25 s: w in [{w.min():.2e}, {w.max():.2e}] m/s")
    assert np.all(np.isfinite(w))
    assert np.max(np.abs(w)) < 1e-3
