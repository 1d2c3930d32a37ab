# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""What a launch needs from the machine: OpenFOAM's environment from our build, the solver
binary, the yadeimport link, the versions a run records, and a tool run with its log."""
from __future__ import annotations

import shlex
import subprocess
import sys
from pathlib import Path

from scour.core.errors import RunError
from scour.core.paths import BUILD, ROOT

_foam_env_cache: dict | None = None


def foam_env() -> dict:
    """The environment of build/foam_env.sh (OpenFOAM v1912 plus our build)."""
    global _foam_env_cache
    if _foam_env_cache is None:
        env_file = BUILD / "foam_env.sh"
        if not env_file.exists():
            raise RunError(f"{env_file} is missing: run `make build` (tools/build_foam.sh)")
        out = subprocess.run(["bash", "-c", f"source {shlex.quote(str(env_file))} && env -0"],
                             check=True, capture_output=True).stdout
        env = dict(item.split("=", 1) for item in out.decode().split("\0") if "=" in item)
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
        _foam_env_cache = env
    return dict(_foam_env_cache)


def solver_binary(name: str = "scourFoam") -> Path:
    """Our built application: scourFoam (coupled) or scourFluidFoam (fluid only)."""
    exe = BUILD / "bin" / name
    if not exe.exists():
        raise RunError(f"{exe} is missing: run `make build`")
    return exe


def run_tool(args, cwd: Path, log: Path, env: dict) -> None:
    with open(log, "w") as fh:
        rc = subprocess.run(args, cwd=cwd, stdout=fh, stderr=subprocess.STDOUT, env=env).returncode
    if rc != 0:
        tail = "".join(log.read_text().splitlines(True)[-15:])
        raise RunError(f"{args[0]} failed (exit {rc}); see {log}:\n{tail}")


def yadeimport_link() -> None:
    """`from yadeimport import *` imports YADE from a plain script (spec 6)."""
    d = BUILD / "yadeimport"
    d.mkdir(parents=True, exist_ok=True)
    link = d / "yadeimport.py"
    if not link.exists():
        link.symlink_to("/usr/bin/yade-double")   # double only: the wire is MPI_DOUBLE


def versions() -> dict:
    def out(args):
        try:
            return subprocess.run(args, capture_output=True, text=True, cwd=ROOT).stdout.strip()
        except OSError:
            return ""
    return {"git_commit": out(["git", "rev-parse", "HEAD"]),
            "yade": out(["dpkg-query", "-W", "-f=${Version}", "yade"]),
            "openfoam": out(["dpkg-query", "-W", "-f=${Version}", "openfoam"]),
            "python": sys.version.split()[0]}
