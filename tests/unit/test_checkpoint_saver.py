"""yade_scripts/checkpoint_saver.py: a checkpoint saved by a forked child while the
run goes on. The saver needs no YADE (the child runs whatever write() it is given),
so these run under any Python on Linux."""
import errno
import os
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "yade_scripts"))
sys.path.insert(0, str(ROOT))
import checkpoint_saver  # noqa: E402


class Saver(checkpoint_saver.BackgroundSaver):
    """The saver with one write() as the slow part and nothing to publish."""

    def save(self, write, what, path):
        super().save(write, lambda: None, lambda: None, what, path)


def saver(lines):
    return Saver(lambda s: lines.append(s) or print(s, flush=True))


def test_the_child_writes_while_the_parent_goes_on(tmp_path):
    target = tmp_path / "scene"
    lines = []
    s = saver(lines)

    def write():
        time.sleep(0.5)
        target.write_text("state at the fork")

    t0 = time.perf_counter()
    s.save(write, "checkpoint 1", str(target))
    returned_after = time.perf_counter() - t0
    assert returned_after < 0.4          # the parent did not wait for the save
    assert not target.exists()
    s.wait()
    assert target.read_text() == "state at the fork"
    assert s.pid is None
    s.wait()                             # nothing under way: returns


def test_the_child_saves_the_state_of_the_fork_not_later_changes(tmp_path):
    state = {"x": 1}
    target = tmp_path / "scene"
    s = saver([])

    def write():
        time.sleep(0.3)
        target.write_text(str(state["x"]))

    s.save(write, "checkpoint", str(target))
    state["x"] = 2                        # the parent moves on at once
    s.wait()
    assert target.read_text() == "1"


def test_one_save_at_a_time(tmp_path):
    order = tmp_path / "order"
    s = saver([])

    def write(tag, pause):
        def w():
            time.sleep(pause)
            with open(order, "a") as fh:
                fh.write(tag)
        return w

    s.save(write("a", 0.4), "first", str(order))
    s.save(write("b", 0.0), "second", str(order))   # waits for the first child
    s.wait()
    assert order.read_text() == "ab"
    assert s.waited_s > 0.2


def test_a_failed_save_is_an_error_in_the_parent(tmp_path):
    s = saver([])

    def write():
        raise ValueError("the archive could not be written")

    s.save(write, "checkpoint t = 0.1 s", str(tmp_path / "x"))
    with pytest.raises(RuntimeError, match="checkpoint t = 0.1 s: the background save failed"):
        s.wait()


def test_a_full_disk_in_the_child_is_the_parents_enospc_with_the_file(tmp_path):
    s = saver([])
    path = str(tmp_path / "0.1.yade")

    def write():
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), path)

    s.save(write, "checkpoint", path)
    with pytest.raises(OSError) as e:
        s.wait()
    assert e.value.errno == errno.ENOSPC and e.value.filename == path


def test_a_killed_child_is_said(tmp_path):
    s = saver([])
    s.save(lambda: time.sleep(30), "checkpoint", str(tmp_path / "x"))
    os.kill(s.pid, 9)
    with pytest.raises(RuntimeError, match="killed by signal 9"):
        s.wait()


def test_the_saver_of_a_killed_yade_publishes_nothing(tmp_path):
    """YADE killed while its saver writes: the saver removes its temporary file and
    renames or prunes nothing (a resume may be reading the checkpoints by then)."""
    import subprocess
    tmp, published = tmp_path / ".0.1.tmp.yade", tmp_path / "0.1.yade"
    script = f"""
import os, sys, time
sys.path[:0] = [{str(ROOT / 'yade_scripts')!r}, {str(ROOT)!r}]
import checkpoint_saver
s = checkpoint_saver.BackgroundSaver(print)
tmp, out = {str(tmp)!r}, {str(published)!r}
s.save(lambda: (open(tmp, "w").write("scene"), time.sleep(1.5)),
       lambda: os.replace(tmp, out), lambda: os.remove(tmp), "checkpoint", out)
print(s.pid, flush=True)
time.sleep(0.3)
os.kill(os.getpid(), 9)
"""
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    child = int(r.stdout.split()[0])

    def running():      # a zombie left for an init that does not reap is dead too
        try:
            return open(f"/proc/{child}/stat").read().rsplit(")", 1)[1].split()[0] != "Z"
        except OSError:
            return False
    t0 = time.time()
    while running() and time.time() - t0 < 10:
        time.sleep(0.05)
    assert not running()
    assert not published.exists() and not tmp.exists()


def test_a_live_yade_gets_its_checkpoint_published(tmp_path):
    tmp, published = tmp_path / ".0.1.tmp.yade", tmp_path / "0.1.yade"
    s = checkpoint_saver.BackgroundSaver(print)
    s.save(lambda: tmp.write_text("scene"), lambda: os.replace(tmp, published),
           lambda: os.remove(tmp), "checkpoint", str(published))
    s.wait()
    assert published.read_text() == "scene" and not tmp.exists()


def test_a_hung_save_is_killed_after_the_timeout(tmp_path):
    s = saver([])
    s.save(lambda: time.sleep(60), "checkpoint t = 0.2 s", str(tmp_path / "x"))
    pid = s.pid
    with pytest.raises(RuntimeError, match="had not finished after 0.5 s and was killed"):
        s.wait(timeout_s=0.5)
    assert not os.path.exists(f"/proc/{pid}")
