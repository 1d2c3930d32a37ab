"""Which fluid times a killed run may resume from (scour/run.py)."""
from scour.core import checkpoint_files
from scour.launch import resume as run_mod


def _time_dir(base, name, fields=("U", "p", "phi"), marker=True):
    d = base / name
    d.mkdir(parents=True)
    for f in fields:
        (d / f).write_text("x")
    if marker:
        (d / run_mod.FLUID_WRITE_MARKER).write_text(name)


def test_a_time_cut_short_by_a_kill_is_not_offered(tmp_path):
    fluid = tmp_path / "fluid"
    _time_dir(fluid, "0.05")
    _time_dir(fluid, "0.1", fields=("U",), marker=False)   # killed while writing
    assert run_mod.fluid_times_written(fluid) == {0.05: "0.05"}


def test_every_rank_must_have_written_the_time(tmp_path):
    fluid = tmp_path / "fluid"
    for k in (0, 1):
        _time_dir(fluid / f"processor{k}", "0.05")
    _time_dir(fluid / "processor0", "0.1")
    _time_dir(fluid / "processor1", "0.1", marker=False)
    assert run_mod.fluid_times_written(fluid) == {0.05: "0.05"}


def test_runs_from_before_the_marker_fall_back_to_U(tmp_path):
    fluid = tmp_path / "fluid"
    _time_dir(fluid, "0.05", marker=False)
    _time_dir(fluid, "0.1", fields=("p",), marker=False)
    assert run_mod.fluid_times_written(fluid) == {0.05: "0.05"}


def test_resume_point_takes_the_newest_time_both_sides_hold(tmp_path):
    fluid = tmp_path / "fluid"
    _time_dir(fluid, "0.05")
    _time_dir(fluid, "0.1", marker=False)
    ck = tmp_path / "yade" / "checkpoints"
    ck.mkdir(parents=True)
    for name in ("0.05", "0.1"):
        (ck / f"{name}.json").write_text("{}")
        (ck / (name + checkpoint_files.SCENE_EXT)).write_text("x")
    assert run_mod.resume_point(tmp_path)[2] == 0.05
