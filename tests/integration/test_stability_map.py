"""A small stability sweep (scour bench stability): every run ends bounded or with the
named blow-up message, never with a silent NaN or a hang; the safe corner is bounded
and the extreme corner (DEM step 6x critical, dt_fluid 4x, d/dx 2) blows up."""
import csv
import time

import pytest

from scour.bench import stability as bs

POINTS = ("corner_safe", "base", "dem_safety_6", "corner_extreme")


@pytest.mark.slow
def test_small_sweep_separates(built, tmp_path):
    base = bs.load_base(None, quick=True)
    pts = [p for p in bs.points(base, quick=True) if p["id"] in POINTS]
    assert [p["id"] for p in pts] == ["base", "dem_safety_6", "corner_safe", "corner_extreme"]
    t0 = time.time()
    rows = {r["id"]: r for r in bs.sweep(base, pts, tmp_path, echo=True)}
    print(f"{len(rows)} runs in {time.time() - t0:.0f} s")
    for r in rows.values():
        assert r["status"] in ("bounded", "blew-up-detected"), r
        if r["status"] == "blew-up-detected":
            assert "BLOW-UP" in r["message"] or "fluid solver" in r["message"], r
    assert rows["corner_safe"]["status"] == "bounded"
    assert rows["base"]["status"] == "bounded"
    assert rows["corner_extreme"]["status"] == "blew-up-detected"
    assert rows["dem_safety_6"]["status"] == "blew-up-detected"
    with open(tmp_path / "stability_map.csv") as fh:
        assert len(list(csv.DictReader(fh))) == len(pts)
