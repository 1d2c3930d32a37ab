# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""What a failed run's output says: which side died or blew up, and where to look."""
from __future__ import annotations

import re
from pathlib import Path

from scour.core import checkpoint_files

_DEATH = re.compile(r"rank (\d+) with PID (\d+) on node \S+ (exited on signal (\d+)|"
                    r"exited with status (\d+)|returned a non-zero exit code)")


def blowup(output: str, run_dir: Path) -> str:
    """The blow-up a side stopped on (YADE's BLOW-UP line, scourFoam's FatalError or a
    floating-point trap), with the last good checkpoint; '' if there was none."""
    what = ""
    m = re.search(r"\[yade\] ERROR (BLOW-UP: .*)", output)
    if m:
        what = "YADE stopped on a blow-up: " + m.group(1).split("; last good")[0]
    for log in sorted(run_dir.glob("log.scourFoam*")):
        text = log.read_text(errors="replace")
        f = re.search(r"scourFoam blow-up: ([^\n]*)", text)
        if f and not what:
            what = "the fluid solver stopped on a blow-up: " + f.group(1).strip().replace('"', "")
        elif "sigFpe" in text and not what:
            times = re.findall(r"^Time = (\S+)", text, re.M)
            what = (f"the fluid solver hit a floating-point trap (NaN or overflow) in the step "
                    f"to t = {times[-1] if times else '?'} s ({log.name})")
    if not what:
        return ""
    ck = checkpoint_files.newest(run_dir / "yade" / "checkpoints")
    last = (f"last good checkpoint: {Path(ck).relative_to(run_dir)} (scour run --resume "
            f"{run_dir} continues from it)" if ck else "no checkpoint was written before it")
    return f"{what}; {last}"


def explain_failure(rc: int, output: str, run_dir: Path, stalled: bool) -> str:
    blown = blowup(output, run_dir)
    if blown:
        return blown + f". Logs: {run_dir}/log.yade, {run_dir}/log.scourFoam.*"
    if stalled:
        return ("the coupled job stalled (no output from either side) and was killed; "
                f"see {run_dir}/log.yade and {run_dir}/log.scourFoam.*")
    side = None
    m = _DEATH.search(output)
    if m:
        rank = int(m.group(1))
        side = "YADE (world rank 0)" if rank == 0 else f"the fluid solver (world rank {rank})"
        how = f"signal {m.group(4)}" if m.group(4) else "a non-zero exit"
        msg = f"{side} died ({how}); mpiexec stopped the other side"
    elif "MPI_ABORT" in output:
        who = re.search(r"MPI_ABORT was invoked on rank (\d+)", output)
        rank = int(who.group(1)) if who else -1
        side = "YADE (world rank 0)" if rank == 0 else "the fluid solver"
        msg = f"{side} aborted the job"
    else:
        msg = f"mpiexec exited with {rc}"
    fatal = []
    for log in sorted(run_dir.glob("log.scourFoam.*")):
        text = log.read_text(errors="replace")
        i = text.find("FOAM FATAL")
        if i >= 0:
            fatal.append(f"{log.name}: " + " ".join(text[i:i + 600].split()))
    return msg + (("; " + " | ".join(fatal)) if fatal else "") + \
        f". Logs: {run_dir}/log.yade, {run_dir}/log.scourFoam.*"


def explain_fluid_failure(rc: int, output: str, run_dir: Path, stalled: bool) -> str:
    blown = blowup(output, run_dir)
    if blown:
        return blown.split("; ")[0] + f". Log: {run_dir}/log.scourFoam"
    if stalled:
        return f"the solver stalled (no output) and was killed; see {run_dir}/log.scourFoam"
    i = output.find("FOAM FATAL")
    detail = (" " + " ".join(output[i:i + 600].split())) if i >= 0 else ""
    return f"scourFoam exited with {rc}.{detail} Log: {run_dir}/log.scourFoam"
