"""One sphere settling at Re_p << 1 (cells = 6 d, walls 60 d away) reaches the
analytic Stokes terminal velocity; 1 and 2 fluid ranks give the same answer;
the particle forces balance the fluid source at every exchange."""
import numpy as np
import pytest

from postproc import readers
from scour.bench import tolerance

# 144 tau_p; the grain's own wake is removed by its force history. It starts
# 5 um above the processor boundary of the K = 2 decomposition (z = 0), so its
# kernel spans both ranks and its owner changes from world rank 2 to 1.
# The solvers converged to round-off (the tolerance study's tight setting), so that the
# two decompositions can agree to 1e-6: the default stopping rules leave 1e-7 residuals.
OVERRIDES = ["run.end_time_s=0.02", "run.write_interval_s=0.002",
             "scene.centre_m=[0.0, 0.0, 5e-6]"] + tolerance.overrides(tolerance.TIGHT)


@pytest.fixture(scope="module")
def runs(built, tmp_path_factory):
    from scour import case as case_mod
    from scour.launch import run as run_mod
    out = {}
    # K = 1 and 2 with the history in blocks (the default), and K = 1 with every
    # exchange kept apart (the exact sums the blocks stand for)
    for key, extra in ((1, []), (2, []), ("exact", ["coupling.history_exact_blocks=10000000"])):
        K = 1 if key == "exact" else key
        c = case_mod.load(built / "cases" / "stokes_settling",
                          OVERRIDES + [f"run.fluid_ranks={K}"] + extra)
        d = tmp_path_factory.mktemp(f"stokes_{key}")
        run_mod.launch(c, d, echo=False)
        out[key] = d
    return out


def analytic_vt(run_dir):
    c = readers.read_case(run_dir)
    d, mu = c["grains"]["diameter_m"], c["fluid"]["mu_Pa_s"]
    drho = c["grains"]["rho_kg_m3"] - c["fluid"]["rho_kg_m3"]
    return drho * 9.81 * d * d / (18 * mu)


@pytest.mark.parametrize("K", [1, 2])
def test_terminal_velocity_within_2_percent(runs, K):
    tr = readers.read_trajectory(runs[K])
    vt = analytic_vt(runs[K])
    late = tr["t_s"] > 0.5 * tr["t_s"][-1]
    v = -tr["vz_m_s"][late]
    err = np.max(np.abs(v / vt - 1))
    print(f"K={K}: v_end = {v[-1]:.6e} m/s, analytic {vt:.6e}, max rel. error {err:.2e}")
    assert err < 0.02


def test_one_and_two_fluid_ranks_agree(runs):
    a, b = readers.read_trajectory(runs[1]), readers.read_trajectory(runs[2])
    assert len(a) == len(b)
    rel = np.max(np.abs(a["vz_m_s"] - b["vz_m_s"])) / np.max(np.abs(a["vz_m_s"]))
    print(f"max |v_K1 - v_K2| / max|v| = {rel:.2e}")
    assert rel < 1e-6


def test_the_history_in_blocks_stands_for_the_exact_sums(runs):
    """1,400 exchanges: the blocks merge from the 33rd on; the velocity they give stays
    within 1e-4 of the exact sums' (the midpoint rule's error is about 1/(24*32^2))."""
    a, b = readers.read_trajectory(runs["exact"]), readers.read_trajectory(runs[1])
    assert len(a) == len(b)
    rel = np.max(np.abs(a["vz_m_s"] - b["vz_m_s"])) / np.max(np.abs(a["vz_m_s"]))
    print(f"max |v_blocks - v_exact| / max|v| = {rel:.2e}")
    assert 0 < rel < 1e-4


@pytest.mark.parametrize("K", [1, 2])
def test_momentum_balance_every_exchange(runs, K):
    b = readers.read_balance(runs[K])
    n_exchanges = readers.read_final(runs[K])["exchanges"]
    assert len(b) == n_exchanges            # one line per exchange
    assert np.all(b[:, 1] == 1)             # one coupled particle each time
    sumF, sumS = b[:, 2:5], b[:, 5:8]
    # released from rest: no force at the first exchange only (not vacuous)
    assert np.all(np.abs(sumF[1:, 2]) > 0) and sumF[0, 2] == 0
    rel = np.linalg.norm(sumF[1:] + sumS[1:], axis=1) / np.linalg.norm(sumF[1:], axis=1)
    print(f"K={K}: max relative imbalance {rel.max():.2e}")
    assert rel.max() < 1e-8


def test_grain_changed_owner_with_two_ranks(runs):
    log = (runs[2] / "log.scourFoam.1").read_text()
    assert "2 fluid rank(s)" in log
    times = readers.particle_times(runs[2])
    first, last = readers.read_particles(runs[2], times[0]), readers.read_particles(runs[2])
    assert first["z_m"] > 0 and first["owner"] == 2
    assert last["z_m"] < 0 and last["owner"] == 1
    assert readers.read_particles(runs[1])["owner"] == 1
