"""Bad input to every command is refused in one line, with exit code 2, launching nothing.

Generated (Hypothesis, derandomized) and hand-written bad inputs run through
scour.cli.main in-process: wrong types, out-of-range values, NaN and infinities as
--set overrides and in mutated shipped cases (cases/*/case.toml, with and without a
base) and studies (cases/studies/*, TOML and CSV); unknown sections and keys; broken
TOML; binary files; wrong paths for check, run, run --resume, export-bed, bench profile,
sweep and validate. Every launch path is replaced by a recorder that raises (Popen,
subprocess.run, launch, prepare); a positive control shows a good case reaches it. A
few inputs also go through a real `python3 -m scour` process: no traceback on stderr.
"""
import contextlib
import io
import json
import math
import os
import re
import subprocess
import sys
import tomllib
from dataclasses import fields
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import scour.launch.prepare
import scour.launch.resume
import scour.launch.run
from conftest import ROOT
from scour import cli
from scour.case import SECTIONS, parse_value

CASES = ROOT / "cases"
CASE_FILES = sorted(CASES.glob("*/case.toml")) + [CASES / "scour-base.toml"]
STUDY_FILES = sorted((CASES / "studies").glob("*/study.toml"))
FUZZ = settings(deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow, HealthCheck.filter_too_much])
COUNT = {}          # test name -> bad inputs refused


class Launched(BaseException):
    """A launch was attempted (BaseException: the CLI's catch-all cannot swallow it)."""


@pytest.fixture
def calls(monkeypatch, tmp_path):
    """Every way a command starts a process or a run records itself and raises."""
    seen = []

    def recorder(name):
        def f(*a, **k):
            seen.append(name)
            raise Launched(name)
        return f
    for mod, name in ((subprocess, "Popen"), (subprocess, "run"), (subprocess, "call"),
                      (subprocess, "check_call"), (subprocess, "check_output"),
                      (os, "system"), (os, "posix_spawn"), (os, "execv"), (os, "fork"),
                      (scour.launch.run, "launch"), (scour.launch.resume, "launch"),
                      (scour.launch.run, "prepare"), (scour.launch.prepare, "prepare")):
        monkeypatch.setattr(mod, name, recorder(f"{mod.__name__}.{name}"))
    monkeypatch.chdir(tmp_path)
    return seen


def run_cli(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli.main([str(a) for a in argv])
        except Launched as e:
            rc = f"launched {e}"
        except SystemExit as e:
            rc = f"SystemExit {e.code}"
    return rc, out.getvalue(), err.getvalue()


def refused(calls, argv, *words, name="hand"):
    """argv is refused: nothing launched, exit 2, one line on stderr, no traceback."""
    del calls[:]
    rc, out, err = run_cli(argv)
    assert not calls, f"{argv}: launched {calls}"
    assert "Traceback" not in out + err, f"{argv}: traceback\n{err}"
    assert rc == 2, f"{argv}: exit {rc!r}, stderr {err!r}"
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("scour: bad input: "), (argv, err)
    for w in words:
        assert w in lines[0], (argv, w, lines[0])
    COUNT[name] = COUNT.get(name, 0) + 1
    return lines[0]


# ---- what a declared key must not take ------------------------------------------------
KEYS = [(sec, f) for sec, cls in SECTIONS.items() for f in fields(cls)]
JUNK = st.text(alphabet="abcxyz_ -.", min_size=1, max_size=8)


def _elem(f):
    d = f.default_factory()
    return "int" if all(type(x) is int for x in d) else "float"


def out_of_range(m, integer):
    """Numbers outside a declared [lo, hi] (none if the key has no bound)."""
    opts = []
    num = (st.integers(-10 ** 12, 10 ** 12) if integer else
           st.floats(-1e12, 1e12, allow_nan=False, allow_infinity=False))
    if m["hi"] is not None:
        opts.append(num.filter(lambda v: v > m["hi"] or (m["hi_open"] and v == m["hi"])))
    if m["lo"] is not None:
        opts.append(num.filter(lambda v: v < m["lo"] or (m["lo_open"] and v == m["lo"])))
    return opts


NON_FINITE = st.sampled_from([math.nan, math.inf, -math.inf])


def bad_values(f):
    """Python values the field f must refuse."""
    kind, m = f.type, f.metadata
    strings = JUNK | st.sampled_from(["1.0", "0", "true", "nan", ""])
    if kind == "float":
        return st.one_of(strings, st.booleans(), NON_FINITE, st.lists(st.floats(0, 1), max_size=3),
                         st.just({"a": 1}), *out_of_range(m, False))
    if kind == "int":
        return st.one_of(strings, st.booleans(), NON_FINITE,
                         st.floats(-1e6, 1e6).filter(lambda v: v != int(v)),
                         st.lists(st.integers(1, 9), max_size=3), *out_of_range(m, True))
    if kind == "bool":
        return st.one_of(strings, st.integers(-2, 2), st.floats(0, 1), st.lists(st.booleans(),
                                                                                max_size=2))
    if kind == "str" and not m["choices"]:
        # a free string (domain.periodic: letters of 'xyz'): wrong types, other letters
        return st.one_of(JUNK.filter(lambda s: not set(s) <= set("xyz")), st.integers(),
                         st.booleans(), st.floats(allow_nan=False), st.just(["x"]))
    if kind == "str":
        return st.one_of(JUNK.filter(lambda s: s not in m["choices"]), st.integers(),
                         st.booleans(), st.floats(allow_nan=False), st.just(list(m["choices"])))
    n = len(f.default_factory())
    elem = st.integers(1, 5) if _elem(f) == "int" else st.floats(0, 1)
    wrong_elem = (st.one_of(JUNK, st.booleans(), NON_FINITE, st.floats(0.1, 0.9))
                  if _elem(f) == "int" else st.one_of(JUNK, st.booleans(), NON_FINITE))
    return st.one_of(
        st.lists(elem, max_size=5).filter(lambda v: len(v) != n), JUNK, st.floats(0, 1),
        st.tuples(st.integers(0, n - 1), wrong_elem).map(
            lambda t: [t[1] if k == t[0] else (1 if _elem(f) == "int" else 0.5)
                       for k in range(n)]),
        *[st.integers(0, n - 1).flatmap(lambda k, o=o: o.map(
            lambda v, k=k: [v if j == k else f.default_factory()[j] for j in range(n)]))
          for o in out_of_range(m, _elem(f) == "int")])


@st.composite
def key_and_bad_value(draw):
    sec, f = draw(st.sampled_from(KEYS))
    return sec, f, draw(bad_values(f))


def as_override(v) -> str:
    """The text a user would type for the value v after --set key=."""
    if isinstance(v, float) and not math.isfinite(v):
        return draw_nonfinite_text(v)
    if isinstance(v, str):
        return v if parse_value(v) == v else json.dumps(v)
    return json.dumps(v)


def draw_nonfinite_text(v) -> str:
    return "NaN" if math.isnan(v) else ("Infinity" if v > 0 else "-Infinity")


# ---- 1. --set overrides of every declared key -----------------------------------------
@settings(FUZZ, max_examples=140)
@given(kv=key_and_bad_value(), base=st.sampled_from(["stokes_settling", "scour-tiny"]),
       cmd=st.sampled_from(["check", "run", "bench"]))
def test_bad_override_values(calls, kv, base, cmd):
    sec, f, v = kv
    text = as_override(v)
    parsed = parse_value(text.strip())
    assume(not (f.type == "str" and parsed in (f.metadata["choices"] or ())))
    argv = {"check": ["check", base], "run": ["run", base, "--out", "r"],
            "bench": ["bench", "profile", base, "--out", "p"]}[cmd]
    refused(calls, argv + ["--set", f"{sec}.{f.name}={text}"], f"{sec}.{f.name}",
            name="override")


# ---- 2. unknown sections and keys, malformed overrides -------------------------------
IDENT = st.text(alphabet="abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=10)


@settings(FUZZ, max_examples=30)
@given(sec=st.one_of(st.sampled_from(sorted(SECTIONS)), IDENT), key=IDENT,
       form=st.sampled_from(["key", "noeq", "nodot"]))
def test_unknown_keys(calls, sec, key, form):
    known = {f.name for f in fields(SECTIONS[sec])} if sec in SECTIONS else set()
    assume(key not in known)
    ov = {"key": f"{sec}.{key}=1", "noeq": f"{sec}.{key}", "nodot": f"{sec}=1"}[form]
    refused(calls, ["check", "stokes_settling", "--set", ov], name="unknown")


# ---- 3. mutated shipped cases ---------------------------------------------------------
def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v == math.inf else
                                            "-inf" if v == -math.inf else repr(v))
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(v)


def dump_toml(data: dict) -> str:
    top = [f"{k} = {toml_value(v)}" for k, v in data.items() if not isinstance(v, dict)]
    tables = [f"[{k}]\n" + "\n".join(f"{kk} = {toml_value(vv)}" for kk, vv in v.items())
              for k, v in data.items() if isinstance(v, dict)]
    return "\n".join(top + [""] + tables) + "\n"


def shipped(path: Path) -> dict:
    data = tomllib.loads(path.read_text())
    if "base" in data:          # the copy lives elsewhere: its base by absolute path
        data["base"] = str((path.parent / data["base"]).resolve())
    return data


@settings(FUZZ, max_examples=90)
@given(case=st.sampled_from(CASE_FILES), kv=key_and_bad_value(),
       what=st.sampled_from(["value", "value", "value", "unknown-key", "unknown-section",
                             "section-scalar", "date"]), junk=IDENT)
def test_mutated_shipped_cases(calls, tmp_path, case, kv, what, junk):
    sec, f, v = kv
    assume(not (f.type == "str" and v in (f.metadata["choices"] or ())))
    data = shipped(case)
    words = []
    if what in ("value", "date"):
        data.setdefault(sec, {})[f.name] = v
        if what == "date":
            data[sec][f.name] = "@DATE@"
        words = [f"{sec}.{f.name}"]
    elif what == "unknown-key":
        assume(junk not in {g.name for g in fields(SECTIONS[sec])})
        data.setdefault(sec, {})[junk] = 1
        words = [junk]
    elif what == "unknown-section":
        assume(junk not in SECTIONS and junk not in ("base", "name"))
        data[junk] = {"x": 1}
        words = [junk]
    else:
        data[sec] = 3
        words = [sec]
    d = tmp_path / "mut"
    d.mkdir(exist_ok=True)
    text = dump_toml(data).replace('"@DATE@"', "1979-05-27")
    (d / "case.toml").write_text(text)
    refused(calls, ["check", d], *words, name="mutated case")


# ---- 4. broken TOML syntax, binary files ----------------------------------------------
@settings(FUZZ, max_examples=45)
@given(case=st.sampled_from(CASE_FILES + STUDY_FILES), pos=st.floats(0, 1),
       junk=st.text(alphabet="=[]{}\"'#.,\n abc1", min_size=1, max_size=4),
       cut=st.booleans())
def test_broken_toml(calls, tmp_path, case, pos, junk, cut):
    text = case.read_text()
    k = int(pos * len(text))
    bad = text[:k] if cut else text[:k] + junk + text[k:]
    try:
        tomllib.loads(bad)
        assume(False)           # still valid TOML: not this test's input
    except tomllib.TOMLDecodeError:
        pass
    study = case.name == "study.toml"
    p = tmp_path / ("study.toml" if study else "case.toml")
    p.write_text(bad)
    msg = refused(calls, ["sweep", p, "--list"] if study else ["check", p], name="syntax")
    assert re.search(rf"{re.escape(str(p))}:\d+:\d+: not valid TOML", msg), msg


@settings(FUZZ, max_examples=25)
@given(data=st.binary(min_size=1, max_size=64),
       where=st.sampled_from(["case.toml", "study.toml", "study.csv", "run/case.json"]))
def test_binary_files(calls, tmp_path, data, where):
    try:
        data.decode("utf-8")
        assume(False)
    except UnicodeDecodeError:
        pass
    p = tmp_path / where
    p.parent.mkdir(exist_ok=True)
    p.write_bytes(data)
    argv = {"case.toml": [["check", p]], "study.toml": [["sweep", p, "--list"]],
            "study.csv": [["sweep", p]],
            "run/case.json": [["export-bed", p.parent], ["run", "--resume", p.parent],
                              ["bench", "profile", p.parent]]}[where]
    for a in argv:
        refused(calls, a, "not UTF-8", name="binary")


# ---- 5. mutated shipped studies (TOML) and CSV studies --------------------------------
@settings(FUZZ, max_examples=60)
@given(study=st.sampled_from(STUDY_FILES), kv=key_and_bad_value(),
       what=st.sampled_from(["vary", "set", "vary-range", "ranges", "study", "unknown"]),
       bad_study=st.sampled_from([("max_runs", 0), ("max_runs", "a"), ("max_runs", 1.5),
                                  ("concurrency", True), ("mode", "spiral"), ("mode", 3),
                                  ("base", "no-such-case"), ("base", 5), ("colour", 1)]),
       rng=st.sampled_from([{"start": "a", "stop": 1, "num": 2},
                            {"start": 0.1, "stop": 0.2, "num": 0},
                            {"start": 0.1, "stop": 0.2, "num": 10 ** 9},
                            {"start": math.nan, "stop": 0.2, "num": 2},
                            {"start": 0.1, "stop": 0.2}]),
       cmd=st.sampled_from([[], ["--list"], ["--collect"]]))
def test_mutated_studies(calls, tmp_path, study, kv, what, bad_study, rng, cmd):
    sec, f, v = kv
    assume(not (f.type == "str" and v in (f.metadata["choices"] or ())))
    data = tomllib.loads(study.read_text())
    key = f"{sec}.{f.name}"
    if what == "vary":
        data["vary"][key] = [v]
    elif what == "set":
        data.setdefault("set", {})[key] = v
    elif what == "vary-range":
        data["vary"]["flow.mean_velocity_m_s"] = rng
    elif what == "ranges":
        k = next(iter(data["vary"]))
        data.setdefault("ranges", {})[k] = [1.0, 0.5]
    elif what == "study":
        data["study"][bad_study[0]] = bad_study[1]
    else:
        data["vary"]["grains.colour"] = [1]
    text = "\n".join(f'[{t}]\n' + "\n".join(f'"{k}" = {toml_value(x)}' if "." in k else
                                             f"{k} = {toml_value(x)}" for k, x in tab.items())
                     for t, tab in data.items())
    p = tmp_path / "study.toml"
    p.write_text(text + "\n")
    refused(calls, ["sweep", p, "--out", tmp_path / "out"] + cmd, name="study")


@settings(FUZZ, max_examples=25)
@given(kv=key_and_bad_value())
def test_bad_csv_studies(calls, tmp_path, kv):
    sec, f, v = kv
    text = as_override(v)
    assume("," not in text and "\n" not in text and text.strip() and
           not text.strip().startswith("#"))
    # a CSV cell's double quotes are CSV quoting: '"1.0"' (the string 1.0 as a --set
    # override) is the number 1.0 there, which may be a good value
    assume(not text.strip().startswith('"'))
    parsed = parse_value(text.strip())
    assume(not (f.type == "str" and parsed in (f.metadata["choices"] or ())))
    p = tmp_path / "study.csv"
    p.write_text(f"# base = scour-tiny\nflow.mean_velocity_m_s,{sec}.{f.name}\n0.12,{text}\n")
    refused(calls, ["sweep", p, "--list"], name="csv")


# ---- 6. wrong paths and options for every command (hand list) -------------------------
def _run_dirs(tmp: Path) -> dict:
    d = {}
    d["missing"] = tmp / "no-such-run"
    d["file"] = tmp / "a-file.txt"
    d["file"].write_text("not a run\n")
    d["empty"] = tmp / "empty"
    d["empty"].mkdir()
    d["corrupt"] = tmp / "corrupt"
    d["corrupt"].mkdir()
    (d["corrupt"] / "case.json").write_text("{not json")
    d["list-json"] = tmp / "list-json"
    d["list-json"].mkdir()
    (d["list-json"] / "case.json").write_text("[1, 2]")
    d["bad-case-json"] = tmp / "bad-case-json"
    d["bad-case-json"].mkdir()
    (d["bad-case-json"] / "case.json").write_text('{"grains": {"diameter_m": "abc"}}')
    from scour import case as case_mod
    for name, case in (("box-run", "stokes_settling"), ("bed-run", "scour-tiny")):
        d[name] = tmp / name
        d[name].mkdir()
        case_mod.save_json(case_mod.load(CASES / case), d[name] / "case.json")
    return d


def test_wrong_paths_every_command(calls, tmp_path):
    d = _run_dirs(tmp_path)
    for key in ("missing", "file", "empty", "corrupt", "list-json", "bad-case-json",
                "box-run", "bed-run"):
        refused(calls, ["export-bed", d[key]], name="paths")
        refused(calls, ["run", "--resume", d[key]], name="paths")
        refused(calls, ["bench", "profile", d[key]], name="paths")
    for key in ("missing", "file", "empty", "corrupt"):
        refused(calls, ["check", d[key]], name="paths")
        refused(calls, ["run", d[key], "--out", tmp_path / "o"], name="paths")
        refused(calls, ["sweep", d[key], "--list"], name="paths")
    example = CASES.parent / "yade_scripts" / "examples" / "plain_foamcoupling.py"
    for key in ("missing", "file", "empty", "corrupt", "list-json", "bad-case-json"):
        refused(calls, ["fluid-case", d[key], "--out", tmp_path / "fc"], name="paths")
        refused(calls, ["yade", example, "--fluid", d[key], "--out", tmp_path / "y"],
                name="paths")
    for key in ("missing", "empty"):
        refused(calls, ["yade", d[key], "--fluid", "stokes_settling"], name="paths")
    refused(calls, ["fluid-case", "stokes_settling", "--out", d["file"]], name="paths")
    run_json = d["box-run"] / "run.json"
    run_json.write_text("{}")
    refused(calls, ["fluid-case", "stokes_settling", "--out", d["box-run"]], "run directory",
            name="paths")
    assert run_json.exists()          # refused before anything was removed
    refused(calls, ["export-bed", d["bed-run"], "--format", "gif"], "gif", name="paths")
    for argv in (["check", "no-such-case"], ["run", "no-such-case"], ["run"],
                 ["run", "stokes_settling", "--out", d["file"]],
                 ["run", "stokes_settling", "--out", d["file"] / "below"],
                 ["run", "stokes_settling", "--out", d["corrupt"].parent],
                 ["bench", "profile"], ["bench", "profile", "stokes_settling", "--out",
                                        d["file"]],
                 ["bench", "settling", "--repeat", "0"],
                 ["bench", "settling", "--case", "E5"],
                 ["bench", "settling", "--tolerances", "--case", "E5"],
                 ["bench", "paper", "--accuracy", "--case", "scour-demo"],
                 ["bench", "exchange", "--grains", "abc"],
                 ["bench", "exchange", "--grains", "1e400"],
                 ["bench", "exchange", "--set", "grains.diameter_m=abc"],
                 ["sweep", "no-such-study"], ["sweep", "scour-tiny-2run", "--concurrency", "0"],
                 ["sweep", "scour-tiny-2run", "--only-run", "7", "--out", tmp_path / "s"],
                 ["sweep", "scour-tiny-2run", "--out", d["file"]],
                 ["sweep", "scour-tiny-2run", "--base", "no-such-case", "--list"],
                 ["validate", "settling", "--out", d["file"]],
                 ["validate", "settling", "--set", "fluid.mu_Pa_s=abc"],
                 ["validate", "rigid-pile", "--levels", "xcoarse,nope"],
                 ["validate", "rigid-pile", "--fluid-ranks", "0"],
                 ["validate", "rigid-pile", "--out", d["file"] / "x"],
                 ["validate", "nothing"], ["check"], ["frobnicate"], [],
                 ["check", "stokes_settling", "--fluid-ranks", "abc"],
                 ["check", "stokes_settling", "--fluid-ranks", "0"],
                 ["check", "stokes_settling", "--end-time", "nan"],
                 ["check", "stokes_settling", "--end-time", "-1"],
                 ["check", "scour-paper-tiny", "--set", "flow.mean_velocity_m_s=0.005"],
                 ["run", "scour-paper-tiny", "--set", "flow.mean_velocity_m_s=0.005",
                  "--out", tmp_path / "slow"],
                 ["check", "stokes_settling", "--set", "fluid.rho_kg_m3=1" + "0" * 5000],
                 ["check", "stokes_settling", "--set", "fluid.rho_kg_m3=" + "[" * 5000]):
        refused(calls, argv, name="paths")


def test_no_empty_or_reversed_range(calls):
    """A pile too big for its bed: no value fits, said so (not '[0.2536, -0.0936]')."""
    msg = refused(calls, ["check", "scour-tiny", "--set", "pile.diameter_m=0.3"],
                  "pile.x_m", "no value fits", name="ranges")
    assert not re.search(r"allowed range \[[-0-9.e]+, -", msg), msg
    for argv in (["--set", "grains.diameter_m=0.02"],
                 ["--set", "domain.max_m=[0.05, 0.05, 0.04]"],
                 ["--set", "scene.frozen_depth_m=0.001", "--set", "grains.diameter_m=0.006"]):
        msg = refused(calls, ["check", "scour-tiny"] + argv, name="ranges")
        for lo, hi in re.findall(r"range [\[(]([-0-9.e+]+), ([-0-9.e+]+)[\])]", msg):
            assert float(lo) < float(hi), msg


# ---- positive controls: a good input is seen launching ---------------------------------
def test_good_case_reaches_the_launcher(calls, tmp_path):
    rc, out, err = run_cli(["run", "scour-tiny", "--out", tmp_path / "tmp"])
    assert rc == "launched scour.launch.run.launch" and calls == ["scour.launch.run.launch"]
    del calls[:]
    rc, out, err = run_cli(["sweep", "scour-tiny-2run", "--out", tmp_path / "sweep"])
    assert rc.startswith("launched") and calls == ["subprocess.Popen"], (rc, calls, err)


# ---- a real process: nothing reaches stderr but the one line ---------------------------
def test_subprocess_one_line_no_traceback(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[grains]\ndiameter_m = [1,\n")
    binary = tmp_path / "bin.toml"
    binary.write_bytes(b"\xff\xfe\x00\x81")
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for argv in (["check", "stokes_settling", "--set", "fluid.rho_kg_m3=abc"],
                 ["check", bad], ["check", binary], ["export-bed", tmp_path],
                 ["run", "--resume", tmp_path / "nope"],
                 ["sweep", binary]):
        p = subprocess.run([sys.executable, "-m", "scour"] + [str(a) for a in argv],
                           cwd=ROOT, env=env, capture_output=True, text=True, timeout=60)
        assert p.returncode == 2, (argv, p.returncode, p.stderr)
        assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    p = subprocess.run([sys.executable, "-m", "scour", "--debug", "check", str(bad)],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=60)
    assert "Traceback" in p.stderr and "CaseError" in p.stderr


def test_count_of_inputs():
    """Run last (file order): at least 300 bad inputs were refused."""
    if len(COUNT) < 8:
        pytest.skip(f"only part of the file ran: {COUNT}")
    assert sum(COUNT.values()) >= 300, COUNT
    print(f"bad inputs refused: {sum(COUNT.values())} {COUNT}")
