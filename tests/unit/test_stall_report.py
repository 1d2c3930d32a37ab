"""The stall message names the side that hung (scour/launch/failures.explain_stall),
from the job's processes as scour/launch/processes.py reads them; a stopped process
ends by processes.kill. The coupled case: tests/integration/test_side_hangs.py."""
import os
import signal
import subprocess
import sys
import time

from scour.launch import failures, processes
from scour.launch.processes import Proc

MPIEXEC = Proc(100, 1, "S", "mpiexec", None, "mpiexec --oversubscribe -n 1 ...")
YADE = Proc(101, 2, "S", "yade", 0, "/usr/bin/python3 -u yade_scripts/run_coupled.py -j 1")
FLUID = Proc(102, 3, "R", "fluid", 1, "/b/scourFoam -case /r/fluid")


def _stopped(p):
    return Proc(p.pid, p.start, "T", p.role, p.rank, p.cmd)


def test_a_stopped_side_is_named_with_its_pid_and_log(tmp_path):
    (tmp_path / "log.scourFoam.1").write_text("Time = 1\n")
    now = time.time()
    msg = failures.explain_stall([MPIEXEC, _stopped(YADE), FLUID], tmp_path, "log.yade",
                                 now - 6, 5, False, now=now)
    assert "YADE (world rank 0, PID 101) was stopped (process state T" in msg
    assert f"look at {tmp_path}/log.yade (its last line at " in msg and "6.0 s before" in msg
    assert msg.count("was stopped") == 1 and "stalled" in msg
    msg = failures.explain_stall([MPIEXEC, YADE, _stopped(FLUID)], tmp_path, "log.yade",
                                 now, 5, False, now=now)
    assert "the fluid solver (world rank 1, PID 102) was stopped" in msg
    assert f"look at {tmp_path}/log.scourFoam.1" in msg and msg.count("was stopped") == 1
    # the message is what the run error says
    assert failures.explain_failure(1, "", tmp_path, msg) == msg


def test_a_hang_without_a_stopped_process_says_who_printed_last(tmp_path):
    log = tmp_path / "log.scourFoam.1"
    log.write_text("Time = 1\n")
    now = time.time()
    os.utime(log, (now - 20, now - 20))
    msg = failures.explain_stall([MPIEXEC, YADE, FLUID], tmp_path, "log.yade", now - 6, 5,
                                 False, now=now)
    assert "was stopped" not in msg and "none of its processes had been stopped" in msg
    assert "stalled" in msg       # scour/bench/stability.py files it as a hang
    yade, fluid = msg.index("YADE (world rank 0, PID 101), sleeping, printed last at"), \
        msg.index("the fluid solver (world rank 1, PID 102), running, printed at")
    assert yade < fluid and "20.0 s before" in msg[fluid:] and str(log) in msg[fluid:]


def test_a_lone_solver_stopped(tmp_path):
    solver = Proc(7, 1, "T", "fluid", None, "/b/scourFluidFoam -case /r/fluid")
    msg = failures.explain_stall([solver], tmp_path, "log.scourFoam", time.time(), 5, True)
    assert msg.startswith("the solver stalled: the fluid solver (PID 7) was stopped")
    assert f"look at {tmp_path}/log.scourFoam " in msg and "other side" not in msg


def test_the_process_tree_shows_a_stopped_child_and_sigkill_ends_it():
    parent = subprocess.Popen([sys.executable, "-c",
                               "import subprocess, sys; subprocess.Popen(['sleep', '60']); "
                               "sys.stdin.read()"], stdin=subprocess.PIPE)
    try:
        t0 = time.time()
        while len(processes.of_job(parent.pid)) < 2 and time.time() - t0 < 10:
            time.sleep(0.05)
        tree = processes.of_job(parent.pid)
        assert [p.pid for p in tree][0] == parent.pid and len(tree) == 2
        child = tree[1]
        assert child.cmd == "sleep 60" and child.role == "other" and not child.stopped
        os.kill(child.pid, signal.SIGSTOP)
        t0 = time.time()
        while not processes.of_job(parent.pid)[1].stopped and time.time() - t0 < 5:
            time.sleep(0.05)
        assert processes.of_job(parent.pid)[1].stopped
        assert processes.kill([child]) == []      # SIGTERM would wait for a SIGCONT
    finally:
        parent.kill()
        parent.wait()
