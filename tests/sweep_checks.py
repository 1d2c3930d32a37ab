"""Two sweeps of one study must give the same results, however their runs were
scheduled (one at a time, two at a time, a SLURM job array): the runs are deterministic
(bit-identical reruns, docs/scour.md), so every result column is compared as written,
to the last digit. tests/ is on sys.path, as for conftest."""
import csv
import os
import sys
from pathlib import Path

# Columns that depend on the schedule, not the physics: wall_s (the sweep's wall time for
# the run) and run_wall_s (the coupled job's). results.csv has no host or date column.
SCHEDULE_COLUMNS = ("wall_s", "run_wall_s")


def read_results(out: Path) -> tuple:
    with open(Path(out) / "results.csv") as f:
        r = csv.DictReader(f)
        return r.fieldnames, list(r)


def assert_same_results(a: Path, b: Path) -> list:
    """results.csv of sweep folders a and b: same columns, same rows, every column but
    SCHEDULE_COLUMNS equal as text; bed_profiles.csv equal byte for byte. Returns the
    columns compared."""
    cols_a, rows_a = read_results(a)
    cols_b, rows_b = read_results(b)
    assert cols_a == cols_b, f"columns differ:\n{cols_a}\n{cols_b}"
    assert [r["run_id"] for r in rows_a] == [r["run_id"] for r in rows_b]
    compared = [c for c in cols_a if c not in SCHEDULE_COLUMNS]
    diffs = [(ra["run_id"], c, ra[c], rb[c])
             for ra, rb in zip(rows_a, rows_b) for c in compared if ra[c] != rb[c]]
    assert not diffs, "results differ (run, column, a, b):\n" + \
        "\n".join(f"  {d}" for d in diffs)
    for r in rows_a:
        assert r["status"] == "finished" and r["attempts"] == "1", r
        assert float(r["scour_depth_end_m"]) > 0
    pa, pb = (Path(x) / "bed_profiles.csv" for x in (a, b))
    assert pa.read_bytes() == pb.read_bytes(), f"{pa} and {pb} differ"
    return compared


def scour_env(root: Path, **extra) -> dict:
    """The environment of a `python -m scour` child that uses this checkout."""
    return dict(os.environ, PYTHONPATH=f"{root}:{os.environ.get('PYTHONPATH', '')}",
                **extra)


def sweep_cmd(study, out, *args) -> list:
    return [sys.executable, "-m", "scour", "sweep", str(study), "--out", str(out), *args]
