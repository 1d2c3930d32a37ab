"""Test tiers: unit (no MPI), integration (real YADE <-> scourFoam runs), slow."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def pytest_report_header(config):
    def ver(pkg):
        r = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True, text=True)
        return r.stdout or "missing"
    return [f"yade {ver('yade')}, openfoam {ver('openfoam')}, python {sys.version.split()[0]}"]


@pytest.fixture(scope="session")
def built():
    """The coupled stack must be built (`make test` builds it first). Missing
    pieces fail the test instead of skipping it, so CI cannot go green empty."""
    missing = [p for p in (ROOT / "build/bin/scourFoam", ROOT / "build/foam_env.sh",
                           ROOT / "build/pstream-split/libPstream.so") if not p.exists()]
    if missing or not shutil.which("mpiexec") or not Path("/usr/bin/yade-double").exists():
        pytest.fail(f"coupled stack not built/installed (missing {missing}); run `make build`")
    return ROOT


@pytest.fixture
def run_case(built, tmp_path):
    """Run a case from cases/ with overrides; returns the run directory."""
    from scour import case as case_mod
    from scour.launch import run as run_mod

    def _run(name, *overrides, out=None):
        c = case_mod.load(ROOT / "cases" / name, overrides)
        d = out or tmp_path / name
        run_mod.launch(c, d, echo=False)
        return d
    return _run


def pytest_collection_modifyitems(config, items):
    """tests/cluster/ installs slurm-wlm and starts SLURM daemons as root: it runs only
    when a -m expression names it (`make test-cluster`: -m cluster), never from a bare
    `pytest tests`."""
    if "cluster" in (config.getoption("markexpr") or ""):
        return
    dropped = [i for i in items if i.get_closest_marker("cluster")]
    if dropped:
        config.hook.pytest_deselected(items=dropped)
        items[:] = [i for i in items if not i.get_closest_marker("cluster")]
