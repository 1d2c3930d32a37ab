"""Fluid-only mode on the pile channel: no YADE, no MPI peer, turbulence on."""
import json

import pytest

from conftest import ROOT
from scour import case as case_mod


def _record(d):
    return json.loads((d / "run.json").read_text())


def test_one_rank_runs_the_solver_alone(run_case):
    d = run_case("rigid-pile", "run.end_time_s=0.03", "run.write_interval_s=0.03")
    cmd = _record(d)["command"]
    assert cmd[0].endswith("/scourFluidFoam"), cmd
    assert not any("mpiexec" in a or "python" in a or "yade" in a for a in cmd), cmd
    assert not (d / "yade").exists() and not (d / "log.yade").exists()
    log = (d / "log.scourFoam").read_text()
    assert "Coupling:" not in log   # the fluid-only solver has no coupling
    assert "Selecting RAS turbulence model kOmegaSST" in log
    assert "End" in log.splitlines()[-2:] or log.rstrip().endswith("End")
    # the log-law inflow carries V W H through the inlet (fields written at 0.03 s)
    assert (d / "fluid" / "0.03" / "k").exists()


def test_two_ranks_use_mpiexec_for_the_solver_only(run_case):
    d = run_case("rigid-pile", "run.end_time_s=0.02", "run.write_interval_s=0.02",
                 "run.fluid_ranks=2")
    cmd = _record(d)["command"]
    assert cmd[:2] == ["mpiexec", "--oversubscribe"] and cmd[cmd.index("-n") + 1] == "2"
    assert ":" not in cmd, "an MPMD job means a coupling peer"
    assert not any("python" in a or "yade" in a for a in cmd), cmd
    assert "-parallel" in cmd
    assert (d / "fluid" / "0.02" / "U").exists(), "reconstructPar after a K = 2 run"


@pytest.mark.parametrize("override, words", [
    ("pile.n_perimeter=12", ["pile.n_perimeter", "12", "16"]),
    ("pile.n_perimeter=18", ["pile.n_perimeter", "18", "multiple of 4"]),
    ("coupling.dt_fluid_s=0.02", ["Courant", "1.34", "0.9", "0.01343"]),
    ("run.cfl_max=1.5", ["run.cfl_max", "1.5", "1.0"]),
    ("pile.x_m=0.3", ["pile.x_m", "0.3", "outside the channel"]),
    ("flow.mean_velocity_m_s=0", ["flow.mean_velocity_m_s", "0"]),
])
def test_bad_pile_input_is_refused_with_numbers(override, words):
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(ROOT / "cases" / "rigid-pile",
                      [override])
    for w in words:
        assert w in str(e.value), (w, str(e.value))
