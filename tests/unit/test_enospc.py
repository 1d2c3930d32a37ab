"""A full disk (ENOSPC) without a coupled run: the atomic writes, the launcher's log,
the failure message, the CLI's line, and which fluid times a resume trusts
(scour/core/disk_full.py, scour/launch/failures.py, scour/launch/resume_point.py)."""
import errno
import os
from pathlib import Path

import pytest

from run_control import shrink, small_tmpfs
from scour import cli
from scour.core import checkpoint_files, disk_full
from scour.core.atomic import write_text
from scour.launch import failures, resume, run

FOAM_FIELD = ('FoamFile\n{\n    version 2.0;\n    class volVectorField;\n}\n'
              'internalField uniform (0 0 0);\n\n\n'
              '// ************************************************************************* //\n')
YADE_LINE = ("[yade] ERROR DISK FULL (ENOSPC): cannot write {p}; 0.0 MB free; last complete "
             "checkpoint: /r/yade/checkpoints/0.05.yade\n")


def _time_dir(base, name, field=FOAM_FIELD, marker=None):
    d = base / name
    d.mkdir(parents=True)
    for f in ("U", "p"):
        (d / f).write_text(field)
    (d / resume.FLUID_WRITE_MARKER).write_text(name if marker is None else marker)


def _checkpoint(run_dir, name):
    ck = run_dir / "yade" / "checkpoints"
    ck.mkdir(parents=True, exist_ok=True)
    (ck / f"{name}.json").write_text("{}")
    (ck / (name + checkpoint_files.SCENE_EXT)).write_text("x")


def test_an_atomic_write_on_a_full_disk_keeps_the_old_file(tmp_path):
    with small_tmpfs(tmp_path / "disk", 1) as disk:
        p = disk / "state.json"
        write_text(p, "old")
        shrink(disk, 0)
        with pytest.raises(OSError) as e:
            write_text(p, "x" * 200_000)
        assert e.value.errno == errno.ENOSPC
        assert p.read_text() == "old"
        assert sorted(f.name for f in disk.iterdir()) == ["state.json"]


def test_the_launchers_log_fails_and_the_reading_goes_on():
    log = run._Log(Path("/dev/full"))      # every write there is ENOSPC
    log.write("[yade] progress\n")
    assert log.error is not None and log.error.errno == errno.ENOSPC
    log.write("[yade] more\n")             # no raise: the pipe is still read
    log.close()


def test_an_engine_error_quoting_enospc_counts_and_names_its_file():
    e = RuntimeError("PyRunner: [Errno 28] No space left on device: '/r/yade/grains/0.1.csv'")
    assert disk_full.is_enospc(e)
    assert disk_full.path_of(e) == "/r/yade/grains/0.1.csv"
    assert not disk_full.is_enospc(RuntimeError("output stream error"))


def test_the_message_names_the_full_disk_the_file_and_the_checkpoint(tmp_path):
    _checkpoint(tmp_path, "0.05")
    _checkpoint(tmp_path, "0.1")                        # its fluid time was cut
    _time_dir(tmp_path / "fluid", "0.05")
    _time_dir(tmp_path / "fluid", "0.1", marker="")
    tmp = tmp_path / "yade" / "checkpoints" / ".0.15.tmp.yade"
    msg = failures.explain_failure(1, YADE_LINE.format(p=tmp), tmp_path, False)
    assert msg.startswith(f"disk full (ENOSPC): YADE could not write {tmp} ("), msg
    assert "t = 0.05 s (yade/checkpoints/0.05.yade and fluid/0.05), is intact" in msg, msg
    assert f"`scour run --resume {tmp_path}`" in msg, msg
    # no full disk in sight: the old classification
    assert "disk full" not in failures.explain_failure(1, "", tmp_path, False)
    assert "disk full" in failures.explain_failure(1, "", tmp_path, False, seen_full=True)


def test_a_cli_write_on_a_full_disk_is_one_line(tmp_path, monkeypatch, capsys):
    target = tmp_path / "metrics.json"

    def full(*a, **kw):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(target))
    monkeypatch.setattr(resume, "resume", full)
    assert cli.main(["run", "--resume", str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"scour: disk full (ENOSPC): cannot write "
                                               f"{target} ("), err


def test_a_fluid_time_with_an_empty_marker_is_not_offered(tmp_path):
    # a full disk creates the marker (an inode) but cannot write its text (a block)
    _time_dir(tmp_path, "0.05")
    _time_dir(tmp_path, "0.1", marker="")
    assert resume.fluid_times_written(tmp_path) == {0.05: "0.05"}


def test_a_fluid_time_with_a_field_cut_short_is_not_offered(tmp_path):
    # space freed between a failed field write and the marker: the field tells
    _time_dir(tmp_path, "0.05")
    _time_dir(tmp_path, "0.1", field=FOAM_FIELD[:60])
    _time_dir(tmp_path, "0.15", field="")
    assert resume.fluid_times_written(tmp_path) == {0.05: "0.05"}


def test_the_resume_drops_the_dem_checkpoints_beyond_its_point(tmp_path):
    # 0.1: the DEM checkpoint whole, the fluid's 0.1 cut by the kill. Kept, it would
    # pair with the resumed run's own fluid 0.1 if that run is killed in between
    for name in ("0.05", "0.1"):
        _checkpoint(tmp_path, name)
    ck = tmp_path / "yade" / "checkpoints"
    (ck / ".0.15.tmp.yade").write_text("cut")
    (ck / "0.15.json.tmp").write_text("cut")
    _time_dir(tmp_path / "fluid", "0.05")
    _time_dir(tmp_path / "fluid", "0.1", marker="")
    assert resume.resume_point(tmp_path)[2] == 0.05
    resume.drop_beyond(tmp_path, 0.05)
    assert sorted(f.name for f in ck.iterdir()) == ["0.05.json", "0.05.yade"]
    assert sorted(f.name for f in (tmp_path / "fluid").iterdir()) == ["0.05"]
