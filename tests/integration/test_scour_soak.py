"""Soak (slow): a coupled scour run (cases/scour-tiny) killed with SIGKILL at five
random points and resumed after each, ends with the bed of an uninterrupted run
(every column within 0.05 d50, as in test_scour_restart.py), its grain balance
exact and no grain lost.

The kill points are random in time and aimed at the phases where a kill can cut a
file short: a DEM checkpoint being saved (its temporary `.<t>.tmp.yade`), a fluid
time directory being written, one exchange of the coupling, the resume's own
clean-up of what lies beyond its point, or a random wall-time delay (which also
lands in the launch, YADE's O.load or the snapshots). A kill before both sides hold a checkpoint leaves nothing
to resume: `scour run --resume` must refuse it (exit 2, "no checkpoint held by
both sides") and the run is started again, as a user would.

The seed is printed; SCOUR_SOAK_SEED=<seed> replays a failure's kill plan (the
timing of the run itself is not replayed).
"""
import os
import random
import re
import time

import pytest

from run_control import assert_same_bed, kill, run, start
from scour.core.errors import CaseError
from scour.launch import resume as resume_mod

END_S, WRITE_S = 0.2, 0.025
OVERRIDES = ["--set", f"run.end_time_s={END_S}", "--set", f"run.write_interval_s={WRITE_S}"]
WRITES = [f"{round(WRITE_S * k, 6):g}" for k in range(1, round(END_S / WRITE_S) + 1)]
STEPS_PER_WRITE = 5          # write interval / cases/scour-tiny's dt_fluid_s (5 ms)
KINDS = ("wall", "checkpoint", "fluid-write", "exchange", "clean-up")
KILLS = 5
SEGMENT_TIMEOUT_S = 600      # only keeps a broken run from hanging the test


def _resume_index(run_dir):
    """How many write times the run holds whole on both sides (0: none)."""
    try:
        _, _, t = resume_mod.resume_point(run_dir)
    except CaseError:
        return 0
    return WRITES.index(f"{t:g}") + 1


def _newer(path, since):
    try:
        return path.stat().st_mtime > since
    except OSError:
        return False


# Each condition counts only what this segment wrote (mtime after its launch): the
# killed segment before left its own temporary checkpoint, fluid times and log,
# which the resume removes or starts anew only once it runs.
def _tmp_checkpoint(run_dir, name, since):
    d = run_dir / "yade" / "checkpoints"
    return lambda: d.is_dir() and any(f.name.startswith(f".{name}.tmp") and _newer(f, since)
                                      for f in d.iterdir())


def _fluid_time(run_dir, name, since):
    # a file written in it: the directory's own mtime also moves when the resume
    # removes a stale copy of it
    d = run_dir / "fluid" / name
    return lambda: d.is_dir() and any(_newer(f, since) for f in d.iterdir())


def _cleaned(d, since):
    """The resume is removing d (its mtime moves as its files go), or has removed it."""
    return lambda: _newer(d, since) or not d.exists()


def _fluid_steps(run_dir, n, since):
    """n fluid steps done in this segment (its log starts anew with each launch)."""
    log = run_dir / "log.scourFoam.1"
    seen = {"size": -1, "done": False}

    def done():
        try:
            size = log.stat().st_size
            if size != seen["size"] and _newer(log, since):     # read only what changed
                seen["size"] = size
                seen["done"] = len(re.findall(r"^Time = ", log.read_text(errors="replace"),
                                              re.M)) >= n
        except OSError:
            pass
        return seen["done"]
    return done


def _plan(rng, run_dir, start_index, since):
    """(what, the condition to kill on, a wall-time limit, a delay after it) for one
    kill.

    Aimed at a write time at most two ahead of the resume point, and never past a
    DEM checkpoint two ahead: each segment gains at most two write times. A kill
    after a fluid write or step may let both sides finish that write time, so those
    aim at most at the last but one: the resume point stays before the end, and
    the next segment still has a checkpoint to be killed in."""
    last = len(WRITES)
    kind = rng.choice(KINDS if start_index < last - 1 else ("wall", "checkpoint", "clean-up"))
    top = last if kind in ("wall", "checkpoint", "clean-up") else last - 1
    target = min(start_index + rng.choice([1, 2]), top)
    name = WRITES[target - 1]
    cap = _tmp_checkpoint(run_dir, WRITES[min(start_index + 2, last) - 1], since)
    stale = sorted((d for d in (run_dir / "fluid").glob("[0-9]*")
                    if d.name in WRITES[start_index:]), key=lambda d: float(d.name))
    if kind == "clean-up" and stale:
        return (f"in the resume's clean-up of fluid/{stale[0].name}",
                _cleaned(stale[0], since), None, 0.0)
    if kind in ("wall", "clean-up"):
        delay = rng.uniform(0.2, 20.0)
        return f"wall {delay:.2f} s", cap, delay, 0.0
    if kind == "checkpoint":
        return f"mid-checkpoint {name}", _tmp_checkpoint(run_dir, name, since), None, 0.0
    if kind == "fluid-write":
        return f"mid-fluid-write {name}", _fluid_time(run_dir, name, since), None, 0.0
    n = rng.randint(1, STEPS_PER_WRITE * (target - start_index))
    after = rng.uniform(0.0, 0.05)     # inside the step or its exchange
    return (f"{after * 1e3:.0f} ms after fluid step {n} of the segment",
            _fluid_steps(run_dir, n, since), None, after)


def _wait(proc, cond, limit_s):
    """Poll until cond() or limit_s; returns False if the run ended first."""
    t0 = time.time()
    while proc.poll() is None:
        if cond() or (limit_s is not None and time.time() - t0 >= limit_s):
            return True
        if time.time() - t0 > SEGMENT_TIMEOUT_S:
            pytest.fail("a segment of the soak ran for 600 s without reaching its kill point")
        time.sleep(0.002)
    return False


def _launch(cut, log):
    """The next segment: a resume, or the start again if nothing can be resumed."""
    if _resume_index(cut) > 0:
        return start("run", "--resume", str(cut), stdout=log, stderr=log)
    if (cut / "case.json").exists():
        r = run("run", "--resume", str(cut), timeout=120)
        assert r.returncode == 2 and "no checkpoint held by both sides" in r.stderr, \
            r.stdout[-2000:] + r.stderr[-2000:]
    return start("run", "scour-tiny", "--out", str(cut), *OVERRIDES, stdout=log, stderr=log)


@pytest.mark.slow
def test_five_random_kills_and_resumes_end_with_the_uninterrupted_bed(built, tmp_path):
    seed = int(os.environ.get("SCOUR_SOAK_SEED", random.SystemRandom().randrange(2 ** 31)))
    print(f"soak seed {seed} (replay with SCOUR_SOAK_SEED={seed})")
    rng = random.Random(seed)
    ref, cut = tmp_path / "uninterrupted", tmp_path / "killed"
    r = run("run", "scour-tiny", "--out", str(ref), *OVERRIDES)
    assert r.returncode == 0, r.stderr[-3000:]

    history, proc = [], None
    try:
        for i in range(KILLS):
            before = _resume_index(cut)
            since = time.time()
            what, cond, limit, after = _plan(rng, cut, before, since)
            with open(tmp_path / f"segment-{i}.log", "w") as log:
                proc = _launch(cut, log)
                reached = _wait(proc, cond, limit)
                time.sleep(after)
                left = kill(proc, cut)
            out = (tmp_path / f"segment-{i}.log").read_text()[-3000:]
            assert reached, f"kill {i + 1} ({what}): the run ended first (seed {seed}): {out}"
            assert not left, f"kill {i + 1}: processes outlived the kill: {left}"
            assert not (cut / "metrics.json").exists(), f"kill {i + 1}: the run had finished"
            now = _resume_index(cut)
            history.append(f"kill {i + 1}: {what}, {time.time() - since:.1f} s into the "
                           f"segment, resume point {before} -> {now} write times")
            # a kill never costs a checkpoint both sides held whole before it
            assert now >= before, f"seed {seed}: " + "; ".join(history)
            print(history[-1])

        with open(tmp_path / "segment-last.log", "w") as log:
            proc = _launch(cut, log)
            rc = proc.wait(timeout=SEGMENT_TIMEOUT_S)
    finally:
        if proc is not None and proc.poll() is None:
            kill(proc, cut)
    out = (tmp_path / "segment-last.log").read_text()[-3000:]
    assert rc == 0, f"seed {seed}\n" + "\n".join(history) + "\n" + out
    assert_same_bed(ref, cut)
