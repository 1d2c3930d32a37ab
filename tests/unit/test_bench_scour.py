"""The scour bench's errors against the reference, fronts and tables, on synthetic runs
(run_setting and bed_change replaced: no coupled run)."""
import csv

import numpy as np
import pytest

from scour.bench import scour_case as b

D50 = 1.8e-3
NEAR = np.zeros((4, 5), bool)
NEAR[1:3, 1:3] = True
# bed change of each synthetic run, m; the reference is flat with a hole near the pile
REF = np.zeros((4, 5))
REF[1, 1] = -4e-3
REF[0, 0] = np.nan                     # a column inside the pile: left out
BEDS = {"reference": REF, "base": REF + 0.5 * D50, "seed2": REF.copy(),
        "frozen2d": np.where(NEAR, REF + D50, REF)}
WALL = {"reference": 900.0, "base": 400.0, "seed2": 410.0, "frozen2d": 200.0}
SCOUR = {"reference": 4e-3, "base": 3.6e-3, "seed2": 4.2e-3, "frozen2d": 3.0e-3}


@pytest.fixture
def fake(monkeypatch, tmp_path):
    settings = [s for s in b.SETTINGS if s[0] in BEDS]
    monkeypatch.setattr(b, "SETTINGS", settings + [("broken", [], "fails")])

    def run_setting(case, label, overrides, out, end_s):
        if label == "broken":
            return {"setting": label, "failed": "exit 1: blew up"}
        return {"setting": label, "run_dir": label, "cells": 9728, "wall_s": WALL[label],
                "max_scour_m": SCOUR[label], "seed": 2 if label == "seed2" else 1}

    monkeypatch.setattr(b, "run_setting", run_setting)
    monkeypatch.setattr(b, "check_settings", lambda case, end_s: None)
    monkeypatch.setattr(b, "bed_change", lambda rdir: (BEDS[rdir], D50, NEAR))
    monkeypatch.setattr(b, "figure", lambda rows, path, title: path.write_text("png"))
    return tmp_path


def test_errors_against_the_reference(fake):
    rows = {r["setting"]: r for r in b.main(out=fake)}
    assert rows["reference"]["max_scour_rel_error"] == 0.0
    assert rows["reference"]["bed_rms_d50"] == 0.0
    assert rows["base"]["max_scour_rel_error"] == pytest.approx(-0.1)
    assert rows["base"]["bed_rms_d50"] == pytest.approx(0.5)     # NaN column ignored
    assert rows["seed2"]["bed_rms_d50"] == pytest.approx(0.0)
    # frozen2d differs by 1 d50 on the 4 near-pile columns only (of 19 finite ones)
    assert rows["frozen2d"]["near_rms_d50"] == pytest.approx(1.0)
    assert rows["frozen2d"]["bed_rms_d50"] == pytest.approx(np.sqrt(4 / 19))
    assert "max_scour_rel_error" not in rows["broken"]


def test_fronts_leave_out_the_reference_and_failures(fake):
    rows = {r["setting"]: r for r in b.main(out=fake)}
    # |max scour error|: frozen2d (200 s, 25 %), base (400 s, 10 %); seed2 is another
    # bed (the noise floor), not a setting: never on a front
    assert [k for k in ("base", "seed2", "frozen2d") if rows[k]["front_max_scour"]] == \
        ["base", "frozen2d"]
    # bed RMS: frozen2d (200 s, 0.46 d50) is cheaper and closer than base (400 s, 0.5)
    assert rows["frozen2d"]["front_bed_rms"] and not rows["seed2"]["front_bed_rms"]
    assert not rows["base"]["front_bed_rms"]
    assert not rows["reference"]["front_max_scour"] and not rows["broken"]["front_bed_rms"]


def test_tables_written(fake):
    b.main(out=fake)
    with open(fake / "bench_scour.csv") as fh:
        got = list(csv.DictReader(fh))
    assert [r["setting"] for r in got] == ["reference", "base", "seed2", "frozen2d", "broken"]
    assert list(got[0]) == b.CSV_COLUMNS
    md = (fake / "bench_scour.md").read_text()
    assert "broken failed: exit 1: blew up" in md
    assert "-10.0 %" in md


def test_unknown_only_label_is_refused(fake):
    with pytest.raises(ValueError, match="bench scour --only 'nope'"):
        b.main(out=fake, only=["nope"])


def test_freezing_pairs_and_spread():
    rows = [{"setting": "base", "seed": 1, "wall_s": 400.0, "max_scour_m": 4e-3,
             "max_scour_below_far_field_m": 5e-3},
            {"setting": "frozen2d", "wall_s": 200.0, "max_scour_m": 3.8e-3,
             "max_scour_below_far_field_m": 5.5e-3},
            {"setting": "seed2", "seed": 2, "wall_s": 420.0, "max_scour_m": 5e-3},
            {"setting": "seed2_frozen2d", "failed": "exit 1"},
            {"setting": "seed3", "seed": 3, "wall_s": 410.0, "max_scour_m": 6e-3},
            {"setting": "seed3_frozen_sleep", "wall_s": 205.0, "max_scour_m": 6.3e-3}]
    pairs = b.freezing_pairs(rows)
    assert len(pairs) == 2                      # seed 2's frozen run failed
    p, q = pairs
    assert q["skip"] == "frozen_sleep" and q["seed"] == 3 and q["speed_up"] == pytest.approx(2.0)
    assert q["max_scour_change"] == pytest.approx(0.05)
    assert p["speed_up"] == pytest.approx(2.0)
    assert p["max_scour_change"] == pytest.approx(-0.05)
    assert p["below_far_field_change"] == pytest.approx(0.1)
    sp = b.spread(rows)
    assert sp["n"] == 3 and sp["mean"] == pytest.approx(5e-3)
    assert sp["std"] == pytest.approx(1e-3)     # sample std of 4, 5, 6 mm


def test_bad_input_is_refused_before_any_run():
    from scour.case import CaseError
    with pytest.raises(CaseError, match="run.end_time_s"):
        b.check_settings("scour-demo", -1.0)
    with pytest.raises(CaseError, match="not found"):
        b.check_settings("no-such-case", 2.5)
    b.check_settings("scour-demo", 2.5)          # the shipped settings are all valid
