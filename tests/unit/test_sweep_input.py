"""Study tables (scour/study/): parsing, expansion, refusals; no run is launched."""
import json

import pytest

from scour import case as case_mod
from scour import cli
from scour.study import layout, spec, sweep
from scour.study import aggregate as study_pp


def _toml(tmp_path, text, name="study.toml"):
    d = tmp_path / "s"
    d.mkdir(exist_ok=True)
    (d / name).write_text(text)
    return d / name


BASE = '[study]\nbase = "scour-tiny"\n'


def test_grid_expands_every_combination_with_readable_stable_ids(tmp_path):
    p = _toml(tmp_path, BASE + '[set]\n"run.end_time_s" = 0.2\n'
              '[vary]\n"grains.diameter_m" = [0.0025, 0.003]\n'
              '"flow.mean_velocity_m_s" = [0.12, 0.16]\n')
    st = spec.load_study(p)
    assert len(st.runs) == 4
    assert [r.params for r in st.runs] == [
        {"grains.diameter_m": 0.0025, "flow.mean_velocity_m_s": 0.12},
        {"grains.diameter_m": 0.0025, "flow.mean_velocity_m_s": 0.16},
        {"grains.diameter_m": 0.003, "flow.mean_velocity_m_s": 0.12},
        {"grains.diameter_m": 0.003, "flow.mean_velocity_m_s": 0.16}]
    assert st.runs[1].run_id == "r001-grains.diameter_m=0.0025-flow.mean_velocity_m_s=0.16"
    # fixed overrides first, the varied ones win; every run's case is resolved
    assert st.runs[3].overrides == ["run.end_time_s=0.2", "grains.diameter_m=0.003",
                                    "flow.mean_velocity_m_s=0.16"]
    assert st.runs[3].case.grains.diameter_m == 0.003
    assert st.runs[3].case.run.end_time_s == 0.2
    assert [r.run_id for r in spec.load_study(p).runs] == [r.run_id for r in st.runs]
    assert st.name == "s"


def test_range_and_zip_and_unquoted_dotted_keys(tmp_path):
    p = _toml(tmp_path, BASE + 'mode = "zip"\n[vary]\n'
              'flow.mean_velocity_m_s = {start = 0.1, stop = 0.16, num = 4}\n'
              'scene.seed = [1, 2, 3, 4]\n')
    st = spec.load_study(p)
    assert [r.params["flow.mean_velocity_m_s"] for r in st.runs] == [0.1, 0.12, 0.14, 0.16]
    assert [r.params["scene.seed"] for r in st.runs] == [1, 2, 3, 4]
    p = _toml(tmp_path, BASE + 'mode = "zip"\n[vary]\n"scene.seed" = [1, 2]\n'
              '"flow.mean_velocity_m_s" = [0.1]\n')
    with pytest.raises(case_mod.CaseError, match="zip"):
        spec.load_study(p)


def test_csv_study_one_row_per_run(tmp_path):
    p = _toml(tmp_path, "# base = scour-tiny\n# max_runs = 4\n"
              "flow.mean_velocity_m_s,coupling.drag\n0.12,DiFelice\n0.16,ErgunWenYu\n",
              name="study.csv")
    st = spec.load_study(p)
    assert [r.params for r in st.runs] == [
        {"flow.mean_velocity_m_s": 0.12, "coupling.drag": "DiFelice"},
        {"flow.mean_velocity_m_s": 0.16, "coupling.drag": "ErgunWenYu"}]
    assert st.runs[1].case.coupling.drag == "ErgunWenYu"
    assert st.max_runs == 4


@pytest.mark.parametrize("key, match", [
    ("grains.diameter_mm", r"unknown parameter 'grains.diameter_mm'"),
    ("sand.diameter_m", r"'sand.diameter_m' is not a case key"),
])
def test_unknown_parameter_is_refused_by_name(tmp_path, key, match):
    p = _toml(tmp_path, BASE + f'[vary]\n"{key}" = [0.003]\n')
    with pytest.raises(case_mod.CaseError, match=match):
        spec.load_study(p)


def test_value_the_case_loader_refuses_is_refused_before_launch(tmp_path, capsys):
    p = _toml(tmp_path, BASE + '[vary]\n"grains.diameter_m" = [0.003, -0.001]\n')
    with pytest.raises(case_mod.CaseError,
                       match=r"run r001-grains.diameter_m=-0.001: grains.diameter_m = -0.001 m "
                             r"is outside the allowed range"):
        spec.load_study(p)
    # a cross-check of the loader (Courant limit) too, through the CLI: exit code 2
    p = _toml(tmp_path, BASE + '[vary]\n"flow.mean_velocity_m_s" = [0.16, 0.35]\n')
    assert cli.main(["sweep", str(p), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "bad input" in err and "r001-flow.mean_velocity_m_s=0.35" in err and "Courant" in err
    assert not (tmp_path / "o").exists(), "nothing may be launched or written"


def test_value_outside_the_studys_declared_range_is_refused(tmp_path):
    p = _toml(tmp_path, BASE + '[vary]\n"flow.mean_velocity_m_s" = [0.12, 0.19]\n'
              '[ranges]\n"flow.mean_velocity_m_s" = [0.05, 0.18]\n')
    with pytest.raises(case_mod.CaseError,
                       match=r"flow.mean_velocity_m_s = 0.19 is outside the study's declared "
                             r"range \[0.05, 0.18\]"):
        spec.load_study(p)


def test_too_many_runs_need_yes(tmp_path, capsys):
    p = _toml(tmp_path, BASE + 'max_runs = 3\n[vary]\n"scene.seed" = [1, 2]\n'
              '"flow.mean_velocity_m_s" = [0.12, 0.16]\n')
    with pytest.raises(case_mod.CaseError, match=r"= 4 runs is more than max_runs = 3.*--yes"):
        spec.load_study(p)
    assert cli.main(["sweep", str(p), "--list"]) == 2
    assert "max_runs" in capsys.readouterr().err
    assert len(spec.load_study(p, yes=True).runs) == 4
    assert cli.main(["sweep", str(p), "--list", "--yes"]) == 0


def test_default_limit_is_16_runs(tmp_path):
    p = _toml(tmp_path, BASE + '[vary]\n"scene.seed" = {start = 1, stop = 17, num = 17}\n')
    with pytest.raises(case_mod.CaseError, match="17 runs is more than max_runs = 16"):
        spec.load_study(p)


def test_bad_study_tables_and_keys(tmp_path):
    for text, match in ((BASE + '[vary]\n', "names no parameter"),
                        (BASE + 'modes = "grid"\n[vary]\n"scene.seed" = [1]\n',
                         "unknown key"),
                        ('[study]\n[vary]\n"scene.seed" = [1]\n', "no base case"),
                        (BASE + '[vary]\n"scene.seed" = {start = 1, stop = 3}\n',
                         r"start, stop, num"),
                        (BASE + '[vry]\n"scene.seed" = [1]\n', "unknown table")):
        with pytest.raises(case_mod.CaseError, match=match):
            spec.load_study(_toml(tmp_path, text))
    with pytest.raises(case_mod.CaseError, match="not found"):
        spec.load_study("no-such-study")


def test_run_directory_of_other_parameters_is_not_reused(tmp_path):
    p = _toml(tmp_path, BASE + '[vary]\n"scene.seed" = [1]\n')
    st = spec.load_study(p)
    rdir = layout.run_dir(tmp_path / "o", st.runs[0])
    assert layout.state(rdir) == "fresh"
    rdir.mkdir(parents=True)
    (rdir / "study_params.json").write_text(json.dumps({"params": {"scene.seed": 2},
                                                        "set": {}}))
    with pytest.raises(case_mod.CaseError, match="other parameters"):
        layout.check_owner(rdir, st.runs[0], st)
    (rdir / "study_params.json").write_text(json.dumps(st.runs[0].record(st)))
    layout.check_owner(rdir, st.runs[0], st)
    (rdir / "metrics.json").write_text("{}")
    assert layout.state(rdir) == "finished"


def test_concurrency_fits_the_cores(tmp_path, monkeypatch):
    p = _toml(tmp_path, BASE + 'concurrency = 4\n[vary]\n"scene.seed" = [1, 2, 3, 4]\n')
    st = spec.load_study(p)
    monkeypatch.delenv("SCOUR_SWEEP_CORES", raising=False)
    monkeypatch.setattr(sweep.os, "cpu_count", lambda: 2)
    assert sweep.fit_concurrency(st, None, echo=lambda s: None) == 1   # 1 rank + 1 YADE
    # SCOUR_SWEEP_CORES counts more cores than the machine has: oversubscribe on purpose
    monkeypatch.setenv("SCOUR_SWEEP_CORES", "4")
    assert sweep.fit_concurrency(st, 2, echo=lambda s: None) == 2
    for bad in ("0", "two"):
        monkeypatch.setenv("SCOUR_SWEEP_CORES", bad)
        with pytest.raises(case_mod.CaseError, match="SCOUR_SWEEP_CORES"):
            sweep.fit_concurrency(st, 2, echo=lambda s: None)
    monkeypatch.delenv("SCOUR_SWEEP_CORES")
    monkeypatch.setattr(sweep.os, "cpu_count", lambda: 8)
    assert sweep.fit_concurrency(st, None, echo=lambda s: None) == 4
    assert sweep.fit_concurrency(st, 2, echo=lambda s: None) == 2


def test_time_to_half_and_derived_numbers(tmp_path):
    t, s = [0.0, 0.5, 1.0, 1.5], [0.0, 1.0, 3.0, 4.0]
    assert study_pp.time_to_fraction(t, s, 2.0) == pytest.approx(0.75)
    assert study_pp.time_to_fraction(t, s, 5.0) is None
    st = spec.load_study(_toml(tmp_path, BASE + '[vary]\n"scene.seed" = [1]\n'))
    d = study_pp.derived(st.runs[0].case)
    # scour-tiny: V 0.16 m/s, D 20 mm, water 40 - 10 mm, nu 1e-6 m^2/s, d50 3 mm
    assert d["Re_D"] == pytest.approx(3200.0)
    assert d["D_over_d50"] == pytest.approx(20 / 3)
    assert d["froude"] == pytest.approx(0.16 / (9.81 * 0.03) ** 0.5)
    assert 0 < d["shields"] < d["shields_critical"]
