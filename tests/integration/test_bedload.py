"""`scour validate bedload`, short: the coupled periodic bed of the demo's grains at a
clear-water and a sheet-flow Shields number, 2 s each (about 10 s of wall time each),
with YADE's HydroForceEngine baseline on the same beds.
The long series and its results are in docs/validation-sediment.md."""
import csv
import json

import numpy as np

from run_control import run

SHORT = ["--set", "run.end_time_s=2.0", "--set", "scene.spinup_time_s=0.2",
         "--set", "run.write_interval_s=0.5"]


def test_validate_bedload_short(tmp_path):
    out = tmp_path / "vb"
    r = run("validate", "bedload", "--grains", "coarse", "--shields", "0.03,0.6",
            "--out", str(out), *SHORT)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    rows = list(csv.DictReader(open(out / "bedload.csv")))
    assert [float(x["shields_target"]) for x in rows] == [0.03, 0.6]
    low, high = ({k: float(v) for k, v in x.items() if v not in ("", "None")} for x in rows)
    for x in (low, high):
        # the Shields number on the measured surface: the deposited top is within a grain
        assert abs(x["shields"] / x["shields_target"] - 1) < 0.1
        assert abs(x["shields_nominal"] / x["shields_target"] - 1) < 1e-12
        assert np.isfinite(x["q_star"]) and x["q_star_stderr"] >= 0
    # clear water (0.9 of Soulsby & Whitehouse): the bed stays put
    assert abs(low["q_star"]) < 1e-3 and low["n_moving_mean"] < 5
    # 19 times critical: the top layers are carried
    assert high["q_star"] > 0.1 and high["n_moving_mean"] > 100
    # YADE's HydroForceEngine on the same bed: at rest, and carried (its own rate)
    assert abs(low["q_star_hydroforce"]) < 1e-3 and high["q_star_hydroforce"] > 0.1
    cfg = json.loads((out / "theta-0.6" / "hydroforce" / "config.json").read_text())
    assert cfg["shields"] == 0.6 and cfg["fixed_base_m"] == 1.8e-3 and not cfg["fluctuations"]
    m = json.loads((out / "metrics.json").read_text())
    assert 0.03 < m["critical_shields"] <= 0.6
    assert abs(m["d_star"] - 28.4) < 0.1 and abs(m["critical_shields_soulsby_whitehouse"] - 0.0324) < 1e-3
    assert "q* = 0.001" in m["criterion"]
    assert (out / "bedload.png").stat().st_size > 10000
    # a second call finds both points done and runs nothing
    r2 = run("validate", "bedload", "--grains", "coarse", "--shields", "0.03,0.6",
             "--out", str(out), *SHORT)
    assert r2.returncode == 0 and r2.stdout.count("done before") == 2
    assert "HydroForceEngine baseline" not in r2.stdout
