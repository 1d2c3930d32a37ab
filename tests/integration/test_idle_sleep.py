"""coupling.idle_sleep_fraction: the fluid ranks sleep most of their expected wait for
YADE before the count broadcast (foam_coupling/src/yadeCoupling/idleWait.H) instead of
busy-polling in it. That changes when a rank enters the broadcast, never what it
receives: the run must be the same bit for bit as the spinning one."""
import json

import pytest

from scour.bench import timings

FIELDS = ("U", "p", "alpha", "phi", "fPart")


def _slept(d):
    ex = timings.parse_fluid_log(timings._fluid_log(d))["exchanges"]
    return [e["slept"] for e in ex]


def _fluid_files(d, t):
    """The fluid's fields at time t (per processor when decomposed), the grains'
    forces and the momentum balance: name -> bytes."""
    fluid = d / "fluid"
    roots = sorted(fluid.glob("processor*")) or [fluid]
    out = {f"{r.name}/{t}/{f}": (r / t / f).read_bytes() for r in roots for f in FIELDS}
    out[f"particles/{t}.csv"] = (fluid / "postProcessing" / "particles" / f"{t}.csv").read_bytes()
    out["momentumBalance.dat"] = (fluid / "postProcessing" / "momentumBalance.dat").read_bytes()
    return out


@pytest.mark.parametrize("ranks,end", [(1, "0.02"), (2, "0.01")])
def test_sleeping_before_the_broadcast_changes_no_result(run_case, tmp_path, ranks, end):
    # the settling cloud (2,000 grains, 50 DEM steps per exchange): the fluid waits for
    # YADE at every exchange, so the sleeping run sleeps from the fourth one on
    short = [f"run.end_time_s={end}", f"run.write_interval_s={end}", f"run.fluid_ranks={ranks}"]
    spin = run_case("settling_cloud", *short, out=tmp_path / "spin")
    sleep = run_case("settling_cloud", *short, "coupling.idle_sleep_fraction=0.9",
                     out=tmp_path / "sleep")
    s0, s9 = _slept(spin), _slept(sleep)
    print(f"K = {ranks}: slept {sum(s9):.3f} s over {len(s9)} exchanges "
          f"(first three {s9[:3]}), spinning run {sum(s0)} s")
    assert len(s0) == len(s9) > 3
    assert all(s == 0 for s in s0) and all(s == 0 for s in s9[:3])
    assert all(s > 0 for s in s9[3:])
    a, b = (json.loads((d / "yade" / "final.json").read_text()) for d in (spin, sleep))
    assert a["iterations"] == b["iterations"] and a["exchanges"] == b["exchanges"]
    assert len(a["grains"]) == 2000 and a["grains"] == b["grains"]
    assert any(g["vel"][2] < 0 for g in a["grains"])          # the cloud did move
    fa, fb = _fluid_files(spin, end), _fluid_files(sleep, end)
    assert fa.keys() == fb.keys()
    assert [k for k in fa if fa[k] != fb[k]] == []
