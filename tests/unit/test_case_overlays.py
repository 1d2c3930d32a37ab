"""A case TOML may name a base (`base = "..."`, relative to it): the base is read first,
then the case's tables merge over it key by key; lists and scalars replace."""
import tomllib

import pytest

from scour import case as case_mod
from scour.case.load import merge
from conftest import ROOT

CASES = ROOT / "cases"
BASE = CASES / "scour-base.toml"


def _write(path, text):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def test_merge_tables_by_key_lists_and_scalars_replace():
    base = {"a": {"x": 1, "y": [1, 2, 3], "t": {"p": 1, "q": 2}}, "b": {"z": 5}}
    over = {"a": {"y": [9], "t": {"q": 7}, "new": True}, "c": {"w": 0}}
    assert merge(base, over) == {"a": {"x": 1, "y": [9], "t": {"p": 1, "q": 7}, "new": True},
                                 "b": {"z": 5}, "c": {"w": 0}}
    assert base["a"]["y"] == [1, 2, 3] and base["a"]["t"] == {"p": 1, "q": 2}  # not mutated


def test_overlay_over_base(tmp_path):
    _write(tmp_path / "common.toml", (ROOT / "cases/stokes_settling/case.toml").read_text())
    case = _write(tmp_path / "mine" / "case.toml",
                  'base = "../common.toml"\n[fluid]\nmu_Pa_s = 2.0e-3\n')
    plain = case_mod.load(ROOT / "cases/stokes_settling").as_dict()
    got = case_mod.load(case).as_dict()
    assert got["fluid"]["mu_Pa_s"] == 2.0e-3                             # overlay wins
    assert got["fluid"]["rho_kg_m3"] == plain["fluid"]["rho_kg_m3"]      # rest of the table kept
    assert got["grains"] == plain["grains"]                              # untouched table kept


def test_overlay_replaces_lists_and_name_is_the_overlays(tmp_path):
    _write(tmp_path / "b.toml", 'name = "base-name"\n'
           + (CASES / "scour-tiny/case.toml").read_text().replace(
               'base = "../scour-base.toml"', f'base = "{BASE}"'))
    case = _write(tmp_path / "over" / "case.toml",
                  'base = "../b.toml"\n[scene]\nbed_x_range_m = [0.0, 0.09]\n')
    got = case_mod.load(case, ["run.end_time_s=0.2"])
    assert got.scene.bed_x_range_m == [0.0, 0.09]
    assert got.name == "over"                  # the directory's name, not the base's
    assert got.run.end_time_s == 0.2           # --set applies after the merge


def test_chain_of_bases(tmp_path):
    _write(tmp_path / "a.toml", f'base = "{BASE}"\n'
           + "\n".join(l for l in (CASES / "scour-tiny/case.toml").read_text().splitlines()
                       if not l.startswith("base")) + "\n")
    _write(tmp_path / "b.toml", 'base = "a.toml"\n[coupling]\ndem_steps_per_exchange = 8\n'
           'dt_fluid_s = 4.0e-3\n')
    case = _write(tmp_path / "c" / "case.toml", 'base = "../b.toml"\n[run]\nend_time_s = 0.3\n')
    got = case_mod.load(case)
    assert (got.coupling.dem_steps_per_exchange, got.run.end_time_s, got.coupling.drag) \
        == (8, 0.3, "DiFelice")


def test_missing_base_is_refused_naming_both_files(tmp_path):
    case = _write(tmp_path / "x" / "case.toml", 'base = "../nowhere.toml"\n[fluid]\n')
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(case)
    msg = str(e.value)
    assert "\n" not in msg and str(case) in msg and "nowhere.toml" in msg and "not exist" in msg


@pytest.mark.parametrize("files", [
    {"a.toml": 'base = "a.toml"\n'},                                    # itself
    {"a.toml": 'base = "b.toml"\n', "b.toml": 'base = "a.toml"\n'},     # a -> b -> a
    {"a.toml": 'base = "b.toml"\n', "b.toml": 'base = "c.toml"\n',
     "c.toml": 'base = "b.toml"\n'},                                    # a -> b -> c -> b
])
def test_cycle_is_refused_naming_the_files(tmp_path, files):
    for n, t in files.items():
        _write(tmp_path / n, t)
    with pytest.raises(case_mod.CaseError) as e:
        case_mod.load(tmp_path / "a.toml")
    msg = str(e.value)
    assert "\n" not in msg and "cycle" in msg
    last = list(files)[-1]
    assert str(tmp_path / last) in msg and files[last].split('"')[1] in msg


def test_base_must_be_a_string(tmp_path):
    case = _write(tmp_path / "x" / "case.toml", 'base = 3\n')
    with pytest.raises(case_mod.CaseError, match="base must be a path"):
        case_mod.load(case)


def test_every_sand_bed_case_names_the_shared_base():
    sand = sorted(d.name for d in CASES.iterdir() if (d / "case.toml").exists()
                  and case_mod.load(d).scene.kind == "sand_bed")
    assert sand == ["scour-demo", "scour-paper", "scour-paper-medium", "scour-paper-tiny",
                    "scour-study-base", "scour-tiny"]
    for name in sand:
        # directly, or through another case that does (scour-paper-tiny: scour-paper)
        path = CASES / name / "case.toml"
        for _ in range(3):
            path = (path.parent / tomllib.loads(path.read_text())["base"]).resolve()
            if path == BASE.resolve():
                break
        assert path == BASE.resolve(), name


@pytest.mark.parametrize("name", ["scour-demo", "scour-paper", "scour-study-base", "scour-tiny"])
def test_values_set_only_in_the_base_reach_each_case(name):
    base = tomllib.loads(BASE.read_text())
    own = tomllib.loads((CASES / name / "case.toml").read_text())
    got = case_mod.load(CASES / name).as_dict()
    only_base = [(sec, k) for sec, tab in base.items() for k in tab
                 if k not in own.get(sec, {})]
    assert ("coupling", "drag") in only_base and ("fluid", "mu_Pa_s") in only_base
    for sec, k in only_base:
        assert got[sec][k] == base[sec][k], (name, sec, k)
