"""bench stability's classification: a finished run with a NaN in its outputs is a
silent NaN, a timeout is a hang, a named blow-up is detected, speeds above the
physical bound without a guard stop are unbounded (no MPI, fake run directories)."""
import json

from scour.bench import stability as bs


def _base():
    return bs.load_base(None, quick=True)


def _finished(tmp_path, vel):
    (tmp_path / "yade").mkdir(parents=True)
    (tmp_path / "yade" / "final.json").write_text(json.dumps(
        {"grains": [{"id": 0, "pos": [0.003, 0.003, 0.001], "vel": vel}]}))
    return tmp_path


def _res(rc=0, kind="", message="", timed_out=False):
    return dict(rc=rc, kind=kind, message=message, timed_out=timed_out, wall_s=1.0)


def test_statuses(tmp_path):
    c = _base().case
    ok = _finished(tmp_path / "ok", [0.0, 0.0, -0.05])
    assert bs.classify(c, ok, _res())["status"] == "bounded"
    nan = tmp_path / "nan"
    (nan / "yade").mkdir(parents=True)
    (nan / "yade" / "final.json").write_text('{"grains": [{"id": 0, "pos": [0, 0, 0], '
                                             '"vel": [NaN, 0, 0]}]}')
    row = bs.classify(c, nan, _res())
    assert row["status"] == "silent-NaN" and "final.json" in row["message"]
    fast = _finished(tmp_path / "fast", [0.0, 0.0, -5.0])   # above v_phys, below the guard
    assert bs.classify(c, fast, _res())["status"] == "unbounded"
    assert bs.classify(c, ok, _res(timed_out=True, rc=-9))["status"] == "hung"
    msg = "run failed: YADE stopped on a blow-up: BLOW-UP: grain 3 moves at 20 m/s"
    assert bs.classify(c, ok, _res(1, "RUNERROR", msg))["status"] == "blew-up-detected"
    assert bs.classify(c, ok, _res(1, "RUNERROR", "run failed: the coupled job stalled "
                                   "(no output from either side)"))["status"] == "hung"
    assert bs.classify(c, ok, _res(1, "RUNERROR", "mpiexec exited with 3"))["status"] == \
        "failed-other"


def test_points_cover_the_axes():
    b = _base()
    for quick in (True, False):
        pts = bs.points(b, quick)
        axes = {p["axis"] for p in pts}
        assert axes == {"base", "dem_safety", "stiffness", "coupling_interval", "dt_fluid",
                        "grain_cell", "corner"}
        rows = [bs.derived(b.load(p["set"])) for p in pts]
        r = [x["d_over_dx"] for x in rows]
        assert min(r) <= 0.25 and max(r) >= 2.0
        assert max(x["dt_dem_over_dt_crit"] for x in rows) > 5
        assert max(x["dt_fluid_over_tau_p"] for x in rows) > 2
    assert len(bs.points(b, True)) <= 12
