"""Why coupling.terminate_signal = "ten" stays although no shipped case sets it.

YADE 2023.02a's stock FoamCoupling ends a run with killMPI(), which broadcasts the
count 10 in the exchange's first slot (../shared/docs/foam-coupling-protocol.md,
section 3.9). A user's own FoamCoupling script ends that way, so the solver must read
10 as "terminate" when it is told so; our own scripts send a negative count instead,
which lets a scene hold exactly 10 grains. Both endings must leave a finished run.
"""
import pytest

from postproc import readers

OVERRIDES = ["run.end_time_s=0.002", "run.write_interval_s=0.002"]


@pytest.mark.parametrize("signal", ["ten", "negative"])
def test_both_terminate_signals_end_the_run_cleanly(run_case, signal):
    d = run_case("stokes_settling", *OVERRIDES, f'coupling.terminate_signal="{signal}"')
    final = readers.read_final(d)
    c = readers.read_case(d)
    n_expected = round(c["run"]["end_time_s"] / c["coupling"]["dt_fluid_s"])
    assert abs(final["exchanges"] - n_expected) <= 1, (final["exchanges"], n_expected)
    log = (d / "log.scourFoam.1").read_text()
    assert "FOAM FATAL" not in log
    assert log.rstrip().endswith("End"), log[-500:]
