"""A coupled scour run (cases/scour-tiny) on a small tmpfs that fills up mid-write
stops, with one line naming the full disk (ENOSPC) and the file, no process left
and no side waiting; its last complete checkpoint stays as it was, and once the
space is freed `scour run --resume` finishes the run with every grain accounted for.

The disk is made full by shrinking the tmpfs (a remount) right after the 0.05 s
checkpoint and snapshot, leaving either half a DEM checkpoint (YADE's 0.1 s save is
cut, or the fluid's 0.1 s fields if they come first) or a third of a fluid time (the
fluid's 0.1 s fields are cut, unless written already: OpenFOAM goes on without a
word, and YADE's next write stops the job). Sizes from the run's own 0.05 s files.
The message must name the newest checkpoint both sides hold whole (0.05 s, or 0.1 s
when both 0.1 s writes fitted and a later write failed). Needs root (mount).
"""
import hashlib
import subprocess
import time

import pytest

from run_control import assert_balanced, live_processes_of, resize, run, shrink, small_tmpfs, start
from scour.launch import resume as resume_mod

OVERRIDES = ["--set", "run.end_time_s=0.15", "--set", "run.write_interval_s=0.05"]
TIMEOUT_S = 300      # only keeps a broken run from hanging the test


def _digests(d, name):
    return {f.name: hashlib.sha256(f.read_bytes()).hexdigest()
            for f in sorted(d.glob(f"{name}.*"))}


def _leave(where, fluid_bytes, scene_bytes):
    if where == "half-a-checkpoint-free":
        return scene_bytes // 2
    return fluid_bytes // 3


def _what_was_cut(out):
    """For the test's output: the 0.1 s files each side left."""
    fl = out / "fluid" / "0.1"
    fluid = ({f.name: f.stat().st_size for f in fl.iterdir() if f.is_file()}
             if fl.is_dir() else "none")
    ck = sorted(f.name for f in (out / "yade" / "checkpoints").iterdir())
    return f"fluid/0.1: {fluid}; yade/checkpoints: {ck}"


@pytest.mark.parametrize("where", ["half-a-checkpoint-free", "a-third-of-a-fluid-time-free"])
def test_a_full_disk_stops_the_run_and_resume_finishes_it(built, tmp_path, where):
    with small_tmpfs(tmp_path / "disk", 128) as disk, \
            open(tmp_path / "stdout", "w") as so, open(tmp_path / "stderr", "w+") as se:
        out = disk / "run"
        proc = start("run", "scour-tiny", "--out", str(out), *OVERRIDES, stdout=so, stderr=se)
        try:
            # both sides whole at 0.05 s, and the snapshot after the checkpoint done
            ckdir = out / "yade" / "checkpoints"
            whole = [ckdir / "0.05.json", out / "fluid" / "0.05" / resume_mod.FLUID_WRITE_MARKER,
                     out / "bed" / "z_bed_0.05.csv"]
            t0 = time.time()
            while not all(p.exists() for p in whole) and proc.poll() is None \
                    and time.time() - t0 < TIMEOUT_S:
                time.sleep(0.05)
            assert all(p.exists() for p in whole), [p for p in whole if not p.exists()]
            time.sleep(0.2)      # the bed export's last files after z_bed
            kept = _digests(ckdir, "0.05")
            assert set(kept) == {"0.05.json", "0.05.yade"}, kept
            fluid_bytes = sum(f.stat().st_size for f in (out / "fluid" / "0.05").rglob("*")
                              if f.is_file())
            leave = _leave(where, fluid_bytes, (ckdir / "0.05.yade").stat().st_size)
            shrink(disk, leave)
            t_full = time.time()
            try:
                proc.wait(timeout=TIMEOUT_S)
            except subprocess.TimeoutExpired:
                pytest.fail(f"the run did not stop {TIMEOUT_S} s after the disk filled up")
            se.seek(0)
            err = se.read()
            print(f"{leave} bytes left free; stopped {time.time() - t_full:.1f} s after: "
                  f"{err.strip()}\n{_what_was_cut(out)}")
        finally:
            if proc.poll() is None:
                proc.kill()
        assert proc.returncode == 1, err
        said = [line for line in err.splitlines() if line.strip()]
        assert len(said) == 1, err                        # one line, no traceback
        assert said[0].startswith("scour: run failed: disk full (ENOSPC): "), err
        assert str(out) in said[0], err                  # the file (or the run) named
        t = resume_mod.resume_point(out)[2]
        assert t >= 0.05 and f"checkpoint, t = {t:g} s" in said[0], err
        assert f"scour run --resume {out}" in said[0], err
        t0 = time.time()
        while live_processes_of(out) and time.time() - t0 < 10:
            time.sleep(0.1)
        assert not live_processes_of(out), live_processes_of(out)
        assert _digests(ckdir, "0.05") == kept, "the last complete checkpoint changed"

        assert resize(disk, 128 * 1024 ** 2)          # space freed
        r = run("run", "--resume", str(out), timeout=TIMEOUT_S)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        assert f"resuming {out} at t = {t:g} s" in r.stdout, r.stdout[-2000:]
        assert (out / "bed" / "z_bed_0.15.csv").exists()
        assert_balanced(out)
