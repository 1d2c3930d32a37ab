"""The bed models of the coupled RANS on the demo's periodic bed at Shields 0.1
(2 s, about 15 s of wall time each): the drag's damping of k in the bed
(coupling.turbulence_drag_damping), the log law at a bed grain's own height
(coupling.near_bed_profile) and the eddies' walk on it (coupling.near_bed_fluctuations). The series they give is in docs/validation-sediment.md."""
import numpy as np

from postproc import bedload as pb
from postproc import readers
from scour import case as case_mod
from scour.validate import bedload
from conftest import ROOT

SHORT = ["run.end_time_s=2.0", "scene.spinup_time_s=0.5", "run.write_interval_s=0.5"]
DAMPED = ["coupling.turbulence_drag_damping=1"]
PROFILE = ['coupling.near_bed_profile="logLaw"']
WALK = ["coupling.near_bed_fluctuations=true"]


def _point(run_case, tmp_path, name, extra):
    base = case_mod.load(ROOT / "cases" / "bedload-coarse", [])
    over = bedload.point_overrides(base, 0.1) + SHORT + extra
    d = run_case("bedload-coarse", *over, out=tmp_path / name)
    return d, pb.analyse(d, case_mod.load(ROOT / "cases" / "bedload-coarse", over))


def _k_in_bed_over_k_above(m, d50):
    f, z_b = m["flow"], m["bed_surface_m"]
    z, k = np.array(f["z_m"]), np.array(f["k"])
    return k[z < z_b - 2 * d50].mean() / k[z > z_b + d50].max()


def test_drag_damps_k_in_the_bed_and_the_bed_is_less_rough(run_case, tmp_path):
    d50 = 1.8e-3
    _, plain = _point(run_case, tmp_path, "plain", [])
    _, damped = _point(run_case, tmp_path, "damped", DAMPED)
    print("k in the bed / above: plain %.3g, damped %.3g; lid speed / u*: plain %.2f, damped "
          "%.2f, log law %.2f" % (_k_in_bed_over_k_above(plain, d50),
                                   _k_in_bed_over_k_above(damped, d50),
                                   plain["flow"]["u_lid_over_u_star"],
                                   damped["flow"]["u_lid_over_u_star"],
                                   damped["flow"]["u_lid_over_u_star_log_law"]))
    # the SST k enters the bed undamped (docs: sqrt(2k/3) 0.55-1.0 u* inside it)
    assert _k_in_bed_over_k_above(plain, d50) > 0.05
    # the drag takes it out within a grain or two of the surface
    assert _k_in_bed_over_k_above(damped, d50) < 1e-3
    # and the flow over the bed gets nearer the rough-bed log law (k_s 2.5 d50)
    target = damped["flow"]["u_lid_over_u_star_log_law"]
    assert abs(damped["flow"]["u_lid_over_u_star"] - target) \
        < 0.8 * abs(plain["flow"]["u_lid_over_u_star"] - target)


def test_near_bed_profile_acts_on_the_top_grains_and_keeps_the_balance(run_case, tmp_path):
    # with the eddies' walk, so that both of its terms are in the balance: the gain on
    # the sampled flow (implicit) and the walk velocity (explicit)
    d, m = _point(run_case, tmp_path, "profile", DAMPED + PROFILE + WALK)
    log = "".join(p.read_text() for p in sorted(d.glob("log.scourFoam*")))
    counts = [int(line.split()[2]) for line in log.splitlines()
              if line.startswith("Near-bed profile:") and "sample the log law" in line]
    print("grains on the log law at the writes:", counts)
    assert counts and max(counts) > 0, "no grain sampled the log law"
    # the fluid's implicit coefficient a K balances the grains' drag K (a u_s - v)
    bal = readers.read_balance(d)
    assert np.abs(bal[:, -1]).max() < 1e-8
    assert np.isfinite(m["q_star"])
    log = "".join(p.read_text() for p in sorted(d.glob("log.scourFoam*")))
    assert "with the eddies' random walk" in log
