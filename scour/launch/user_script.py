# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A user's own YADE script as the DEM side: `scour fluid-case` writes the OpenFOAM case
scourFoam runs, `scour yade SCRIPT.py` launches the MPMD job with the script in place of
yade_scripts/run_coupled.py, and `scour env` prints what a by-hand launch needs.

    fluid-case dir/     an ordinary OpenFOAM case (0/ constant/ system/, processor*/ for
                        K >= 2) plus case.json, the resolved case it came from
    script run dir/     as `scour run`: case.json, run.json, fluid/ (a copy), log.yade,
                        log.scourFoam.R; the script runs with this folder as its cwd
"""
from __future__ import annotations

import shlex
import shutil
from pathlib import Path

from scour import case as case_mod
from scour.core.paths import BUILD, ROOT, SYSTEM_PYTHON, YADE_SCRIPTS, resolve_case
from scour.foam import render_foam

from . import prepare as prepare_mod
from .environment import foam_env, solver_binary, yadeimport_link

# The fluid side of a user's script knows nothing of its scene: the case is read as a
# fluid (scene.kind none skips every DEM check), and scourFoam ends on YADE's own
# killMPI() (it broadcasts 10). A script that sends a negative count instead sets
# coupling.terminate_signal = "negative" with --set.
FLUID_DEFAULTS = ["scene.kind=none", "coupling.terminate_signal=ten"]
CASE_FILE = "case.json"


def fluid_case_dir(case_ref: str) -> Path | None:
    """case_ref as a folder that `scour fluid-case` wrote (case.json, no case.toml), or
    None (a case name, folder or TOML)."""
    p = Path(case_ref)
    if p.is_dir() and (p / CASE_FILE).exists() and not (p / "case.toml").exists():
        return p
    return None


def load_fluid(case_ref: str, overrides=()) -> case_mod.Case:
    """A case for the fluid side alone: a case name, folder or TOML, or a folder that
    `scour fluid-case` wrote (its case.json)."""
    d = fluid_case_dir(case_ref)
    if d is not None:
        return case_mod.load(d / CASE_FILE, list(overrides))
    return case_mod.load(resolve_case(case_ref), FLUID_DEFAULTS + list(overrides))


def fluid_case(case: case_mod.Case, out: Path) -> Path:
    """`scour fluid-case`: the OpenFOAM case of `case` in out (logs there too)."""
    # a file, a folder under a file, a non-empty folder without case.json: refused; and
    # a run directory (it has case.json too, and would be wiped below)
    out = prepare_mod.check_out(out)
    if (out / "run.json").exists() or (out / "fluid").is_dir():
        raise case_mod.CaseError(f"--out {out} is a run directory, not a fluid case: choose "
                                 f"another --out (scour fluid-case replaces the folder)")
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    case_mod.save_json(case, out / CASE_FILE)
    prepare_mod.make_fluid(case, out, out, coupled=True)
    if case.run.fluid_ranks > 1:
        prepare_mod.decompose(out, out)
    return out


def prepare_run(case: case_mod.Case, fluid_src: Path | None, run_dir: Path) -> Path:
    """The run directory of a script run: case.json and fluid/, written from the case
    or copied from a fluid-case folder (never run in place: the solver writes its time
    folders into the case)."""
    run_dir = prepare_mod.fresh_run_dir(run_dir)
    case_mod.save_json(case, run_dir / CASE_FILE)
    fluid = run_dir / "fluid"
    if fluid_src is None:
        prepare_mod.make_fluid(case, fluid, run_dir, coupled=True)
    else:
        shutil.copytree(fluid_src, fluid, ignore=shutil.ignore_patterns(
            "log.*", "processor*", CASE_FILE))
    if case.run.fluid_ranks > 1:
        # a fluid-case folder may have been written for another K
        render_foam.write_decomposition(fluid, case.run.fluid_ranks)
        prepare_mod.decompose(fluid, run_dir)
    return fluid


def run_script(script: Path, args, fluid_ref: str, overrides, run_dir: Path, echo=print):
    """`scour yade`: the script against the fluid of fluid_ref in run_dir, to the end;
    (run.json's record, warnings of mistakes the run survived). Raises RunError."""
    from . import run, script_mistakes
    argv = script_argv(script, args)
    case = load_fluid(fluid_ref, overrides)
    prepare_run(case, fluid_case_dir(fluid_ref), run_dir)
    echo(f"[yade] {script} : scourFoam on {case.n_cells} cells, K = {case.run.fluid_ranks} "
         f"-> {run_dir}")
    rec = run.launch(case, run_dir, prepared=True, yade_argv=argv)
    return rec, script_mistakes.warnings(run_dir, script)


def resume_script(run_dir: Path, echo=print):
    """`scour yade --resume RUN`: a killed script run continued from its newest
    checkpoint (a script that calls scour_yade.checkpointer and reads the checkpoint
    back with scour_yade.resume_checkpoint), with the script and arguments run.json
    recorded; (run.json's record, warnings)."""
    import json
    from scour.core.paths import existing_run
    from . import resume, script_mistakes
    run_dir = existing_run(run_dir, "scour yade --resume").resolve()
    try:
        argv = json.loads((run_dir / "run.json").read_text()).get("yade_script")
    except (OSError, ValueError) as e:
        raise case_mod.CaseError(f"scour yade --resume {run_dir}: run.json unreadable ({e})")
    if not argv:
        raise case_mod.CaseError(f"scour yade --resume {run_dir}: not a scour yade run (its "
                                 f"run.json names no script): resume it with scour run --resume")
    if not Path(argv[1]).is_file():
        raise case_mod.CaseError(f"scour yade --resume {run_dir}: the script {argv[1]} is gone")
    case = case_mod.load(run_dir / CASE_FILE)
    rec = resume.continue_run(run_dir, case, echo=bool(echo), yade_argv=argv)
    return rec, script_mistakes.warnings(run_dir, Path(argv[1]))


GUARD = YADE_SCRIPTS / "script_guard.py"


def script_argv(script: Path, args) -> list:
    """The DEM side's argv: the guard (yade_scripts/script_guard.py: refuses a periodic
    cell the fluid is not joined to match, then runs the script unchanged), the script,
    its arguments."""
    script = Path(script)
    if not script.is_file():
        raise case_mod.CaseError(f"scour yade {script}: no such script file")
    return [str(GUARD), str(script.resolve()), *args]


def env_lines(fluid_dir: str = "FLUID_CASE_DIR", K: int = 1,
              script: str = "script.py") -> list:
    """`scour env`: the exports and the by-hand command line of a coupled job."""
    yadeimport_link()
    foam_env()                      # refuses a missing build with its one-line message
    par = " -parallel" if K > 1 else ""
    # yade_scripts/ too: `import scour_yade` (the library; scour yade's guard has it)
    pythonpath = f"{BUILD / 'yadeimport'}:{ROOT}:{YADE_SCRIPTS}"
    return [
        "# the environment of a coupled job YADE : scourFoam (paste it, or eval \"$(scour env)\")",
        "# OpenFOAM v1912 and our build (scourFoam, libyadeCoupling, the split Pstream):",
        f"source {shlex.quote(str(BUILD / 'foam_env.sh'))}",
        "# `from yadeimport import *` (YADE as a module, yade-double) and `import scour_yade`:",
        f"export PYTHONPATH={shlex.quote(pythonpath)}",
        "# Open MPI as root; waiting ranks yield their core:",
        "export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
        "export OMPI_MCA_mpi_yield_when_idle=1",
        "# then, from the run folder: YADE first and exactly one YADE rank; -x after the ':'"
        " gives only the fluid ranks our Pstream",
        f"# mpiexec -n 1 {SYSTEM_PYTHON} -u {script} : -n {K} -x "
        f"LD_LIBRARY_PATH=$FOAM_PSTREAM_SPLIT:$LD_LIBRARY_PATH {solver_binary()} -case "
        f"{fluid_dir}{par}",
    ]
