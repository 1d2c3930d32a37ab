# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Readers for what a coupled run writes (numpy only; see scour/launch/run.py for the layout)."""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np


def read_case(run_dir) -> dict:
    return json.loads((Path(run_dir) / "case.json").read_text())


def time_dirs(fluid_dir) -> list:
    """Time directories of a serial fluid case, sorted by time (0 excluded)."""
    out = []
    for p in Path(fluid_dir).iterdir():
        try:
            t = float(p.name)
        except ValueError:
            continue
        if p.is_dir() and t > 0:
            out.append((t, p))
    return [p for _, p in sorted(out)]


_HEAD = re.compile(r"internalField\s+(uniform|nonuniform)\s*(List<(scalar|vector)>)?\s*")


def read_internal_field(path) -> np.ndarray:
    """internalField of an ASCII volScalarField/volVectorField (uniform or a list)."""
    text = Path(path).read_text()
    m = _HEAD.search(text)
    if not m:
        raise ValueError(f"{path}: no internalField")
    rest = text[m.end():]
    if m.group(1) == "uniform":
        val = rest[: rest.index(";")].strip().strip("()")
        return np.array([float(v) for v in val.split()])
    n_end = rest.index("(")
    n = int(rest[:n_end].strip())
    body = rest[n_end + 1:]
    body = body[: body.index(";")]
    body = body[: body.rindex(")")]
    nums = np.array(body.replace("(", " ").replace(")", " ").split(), dtype=float)
    return nums.reshape(n, -1) if nums.size != n else nums


def read_field(run_dir, name: str, time: str | None = None) -> np.ndarray:
    """A field of the fluid case at a time (default: the last one), all ranks merged."""
    fluid = Path(run_dir) / "fluid"
    procs = sorted(fluid.glob("processor*"), key=lambda p: int(p.name[9:]))
    parts = procs if procs else [fluid]
    out = []
    for base in parts:
        tdir = base / time if time else time_dirs(base)[-1]
        out.append(read_internal_field(tdir / name))
    return np.concatenate(out)


def particle_times(run_dir) -> list:
    """Write times (names) of the per-grain force files, in order."""
    d = Path(run_dir) / "fluid" / "postProcessing" / "particles"
    return [p.stem for p in sorted(d.glob("*.csv"), key=lambda p: float(p.stem))]


def read_particles(run_dir, time: str | None = None) -> np.ndarray:
    """Per-grain fluid forces written by scourFoam at a write time (default: the last)."""
    d = Path(run_dir) / "fluid" / "postProcessing" / "particles"
    name = time if time else particle_times(run_dir)[-1]
    return np.genfromtxt(d / f"{name}.csv", delimiter=",", names=True)


def read_balance(run_dir) -> np.ndarray:
    """Per-exchange momentum balance (time, n, sumF, sumSource, relErr)."""
    f = Path(run_dir) / "fluid" / "postProcessing" / "momentumBalance.dat"
    return np.loadtxt(f, comments="#", ndmin=2)


def read_trajectory(run_dir) -> np.ndarray:
    return np.genfromtxt(Path(run_dir) / "yade" / "trajectory.csv", delimiter=",", names=True)


def read_final(run_dir) -> dict:
    return json.loads((Path(run_dir) / "yade" / "final.json").read_text())
