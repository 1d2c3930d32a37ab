"""A user's own YADE script against scourFoam (issue 18, parts 1-3).

`scour fluid-case` writes an ordinary OpenFOAM case from a case without a scene;
`scour yade SCRIPT.py --fluid ...` runs yade_scripts/examples/plain_foamcoupling.py (a
plain FoamCoupling script that imports nothing of ours) against it at K = 1 and K = 2.
The grains must feel the fluid: 27 sand grains of 1 mm released in still water reach
about their settling speed (0.13 m/s after 0.04 s) instead of free fall (0.39 m/s), and
the two rank counts agree. Before a fix in kernelMap.C, K = 2 ended in a floating-point
trap on this script (an uninitialised list read on the first exchange).
"""
import json
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLE = ROOT / "yade_scripts" / "examples" / "plain_foamcoupling.py"


def _scour(*args, cwd=ROOT):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "scour", *args], cwd=cwd, env=env,
                          capture_output=True, text=True)


def _mean_vz(run_dir):
    m = re.search(r"\[example\] t = ([0-9.e-]+) s: mean vz of 27 grains ([0-9.e+-]+) m/s "
                  r"\(free fall: ([0-9.e+-]+) m/s\)", (run_dir / "log.yade").read_text())
    assert m, (run_dir / "log.yade").read_text()[-2000:]
    return float(m.group(2)), float(m.group(3))


def _edited_example(tmp_path, name, edit):
    """A copy of the example with one mistake made: edit = (old text, new text)."""
    text = EXAMPLE.read_text()
    assert edit[0] in text, edit[0]
    script = tmp_path / f"{name}.py"
    script.write_text(text.replace(edit[0], edit[1], 1))
    return script


@pytest.fixture(scope="module")
def fluid_dir(built, tmp_path_factory):
    out = tmp_path_factory.mktemp("user-script") / "box-fluid"
    r = _scour("fluid-case", "script-box", "--out", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    return out


def test_fluid_case_is_an_ordinary_openfoam_case(fluid_dir):
    for f in ("system/controlDict", "system/fvSchemes", "constant/couplingProperties",
              "constant/polyMesh/points", "0/U", "0/p", "case.json"):
        assert (fluid_dir / f).exists(), f
    props = (fluid_dir / "constant" / "couplingProperties").read_text()
    # scourFoam ends on YADE's own killMPI(), which broadcasts 10
    assert re.search(r"terminateSignal\s+ten;", props), props
    assert "scourFoam" in (fluid_dir / "system" / "controlDict").read_text()
    assert not list(fluid_dir.glob("processor*"))


def test_a_plain_foamcoupling_script_feels_the_fluid_on_one_and_two_ranks(fluid_dir, tmp_path):
    runs = {}
    for K, fluid in ((1, str(fluid_dir)), (2, "script-box")):
        out = tmp_path / f"k{K}"
        r = _scour("yade", str(EXAMPLE), "--fluid", fluid, "--fluid-ranks", str(K),
                   "--out", str(out))
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        rec = json.loads((out / "run.json").read_text())
        assert rec["returncode"] == 0 and rec["yade_script"][1] == str(EXAMPLE)
        assert len(list((out / "fluid").glob("processor*"))) == (K if K > 1 else 0)
        runs[K] = _mean_vz(out)
    for K, (vz, free) in runs.items():
        assert free < -0.3
        # settling, not falling: drag and buoyancy from the fluid, the weight in YADE
        assert -0.2 < vz < -0.08, (K, vz)
    assert runs[2][0] == pytest.approx(runs[1][0], rel=1e-3)


def test_script_arguments_after_the_double_dash(fluid_dir, tmp_path):
    out = tmp_path / "short"
    r = _scour("yade", str(EXAMPLE), "--fluid", str(fluid_dir), "--out", str(out), "--", "1000")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    m = re.search(r"\[example\] t = ([0-9.e-]+) s", (out / "log.yade").read_text())
    assert float(m.group(1)) == pytest.approx(0.01, rel=1e-6)


@pytest.mark.parametrize("args, words", [
    (["yade", "no_such_script.py", "--fluid", "script-box"], "no such script file"),
    (["yade", str(EXAMPLE), "--fluid", "no-such-case"], "not found"),
    (["fluid-case", "script-box", "--out", str(ROOT / "cases")], "is not a run directory"),
    (["fluid-case", "script-box", "--out", str(ROOT / "README.md")], "is a file"),
    (["check", "script-box", "--", "1000"], "only for scour yade"),
])
def test_bad_input_is_one_line_and_launches_nothing(args, words):
    r = _scour(*args)
    assert r.returncode == 2, r.stdout + r.stderr
    assert words in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr


def test_env_prints_what_a_by_hand_launch_needs(built):
    r = _scour("env", "my_script.py", "--fluid", "FLUID", "--fluid-ranks", "2")
    assert r.returncode == 0, r.stderr
    assert "foam_env.sh" in r.stdout and "PYTHONPATH=" in r.stdout
    assert "mpiexec -n 1" in r.stdout and "my_script.py : -n 2" in r.stdout
    assert "-case FLUID -parallel" in r.stdout


# (name, (old line, new line) in the example, words of the one-line message)
MISTAKES = [
    ("raises", ("O.run(STEPS, True)", "O.run(STEPS, True)\nraise ValueError('user bug')"),
     ["raised ValueError: user bug at raises.py line"]),
    ("no_kill", ("fluidCoupling.killMPI()", "pass"), ["ended without killMPI()"]),
    ("no_init", ("initMPI()                  # first", "pass  # "),
     ["no_init.py is refused: FoamCoupling was used before initMPI()"]),
    ("mpi4py_first", ("initMPI()                  # first",
                      "from mpi4py import MPI\ninitMPI()  # "),
     ["mpi4py_first.py is refused: mpi4py was imported before initMPI()"]),
    ("wall_id", ("fluidCoupling.setIdList(ids)", "fluidCoupling.setIdList([0] + ids[1:])"),
     ["not a sphere", "ids of spheres only"]),
    ("periodic", ("O.run(STEPS, True)", "O.periodic = True\nO.cell.hSize = Matrix3(0.02, 0, 0, "
                  "0, 0.02, 0, 0, 0, 0.04)\nO.run(STEPS, True)"),
     ["periodic.py is refused: O.periodic = True with FoamCoupling", "walls"]),
    ("ten_grains", ("for i in range(3):\n    for j in range(3):\n        for k in range(3):",
                    "for i in range(2):\n    for j in range(1):\n        for k in range(5):"),
     ["ten_grains.py is refused: exactly 10 coupled grains"]),
]


@pytest.mark.parametrize("name, edit, words", MISTAKES, ids=[m[0] for m in MISTAKES])
def test_script_mistakes_get_a_message_naming_them(fluid_dir, tmp_path, name, edit, words):
    script = _edited_example(tmp_path, name, edit)
    r = _scour("yade", str(script), "--fluid", str(fluid_dir), "--out", str(tmp_path / "run"),
               "--set", "run.stall_timeout_s=10")
    assert r.returncode == 1, r.stdout[-2000:] + r.stderr[-2000:]
    msg = r.stderr.strip().splitlines()[-1]
    assert msg.startswith("scour: run failed: the ") and "Traceback" not in r.stderr, r.stderr
    for w in words:
        assert w in msg, msg


# mistakes a run survives: it ends with rc 0 and a warning naming the mistake
SURVIVED = [
    ("no_ids", ("fluidCoupling.setIdList(ids)", "pass"), "set no id list"),
    ("drifting_clock", ("O.dt = DT_FLUID / N_SUB * (1 - 1e-9)", "O.dt = DT_FLUID / 33.3"),
     "the clocks drift apart"),
]


@pytest.mark.parametrize("name, edit, words", SURVIVED, ids=[m[0] for m in SURVIVED])
def test_survived_mistakes_are_warned_of(fluid_dir, tmp_path, name, edit, words):
    script = _edited_example(tmp_path, name, edit)
    r = _scour("yade", str(script), "--fluid", str(fluid_dir), "--out", str(tmp_path / "run"))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    warned = [ln for ln in r.stdout.splitlines() if ln.startswith("[yade] WARNING")]
    assert len(warned) == 1 and words in warned[0], r.stdout


def test_a_correct_script_gets_no_warning(fluid_dir, tmp_path):
    r = _scour("yade", str(EXAMPLE), "--fluid", str(fluid_dir), "--out", str(tmp_path / "run"))
    assert r.returncode == 0 and "WARNING" not in r.stdout, r.stdout


def test_two_grain_sizes_settle_at_their_own_speeds(fluid_dir, tmp_path):
    out = tmp_path / "two"
    r = _scour("yade", str(EXAMPLE.parent / "two_grain_sizes.py"), "--fluid", str(fluid_dir),
               "--out", str(out))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    vz = {float(d): float(v) for d, v in re.findall(
        r"d = ([0-9.]+) mm: mean vz ([0-9.e+-]+) m/s", (out / "log.yade").read_text())}
    assert set(vz) == {0.6, 1.2}, vz
    # both settle (slower than the free fall's 0.29 m/s at 0.03 s), the coarse faster
    assert -0.2 < vz[1.2] < vz[0.6] < -0.03, vz


def test_a_user_contact_law_brings_the_grains_to_rest_on_the_floor(fluid_dir, tmp_path):
    out = tmp_path / "hm"
    r = _scour("yade", str(EXAMPLE.parent / "hertz_rolling.py"), "--fluid", str(fluid_dir),
               "--out", str(out))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    m = re.search(r"mean height ([0-9.e+-]+) mm, largest speed ([0-9.e+-]+) m/s, (\d+) contacts",
                  (out / "log.yade").read_text())
    assert m, (out / "log.yade").read_text()[-2000:]
    height_mm, speed, contacts = float(m.group(1)), float(m.group(2)), int(m.group(3))
    # 27 grains of 1 mm resting in three layers: mean height about 1.5 mm, at rest
    assert 0.5 < height_mm < 2.5 and speed < 1e-4 and contacts >= 27, m.group(0)
