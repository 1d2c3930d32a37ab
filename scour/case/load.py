# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Reading a case: a TOML file or a resolved case.json, with --set overrides, into a
checked Case; and writing the resolved case.json that YADE and post-processing read.

A TOML case may name a base (`base = "../scour-base.toml"`, relative to the file that
names it): the base is read first (it may name its own), then this file's tables are
merged over it key by key; lists and scalars replace, they do not merge."""
from __future__ import annotations

import json
from pathlib import Path

from scour.core import files
from scour.core.atomic import write_json
from scour.core.errors import CaseError

from .checks import check as check_case
from .model import Case
from .sections import SECTIONS


def parse_value(raw: str):
    """An override's value: JSON (numbers, true/false, lists, "strings"; NaN and Infinity
    parse too and are refused by the declaration's checks), else the bare string (such
    as DiFelice)."""
    if raw.strip().lower().lstrip("+-") in ("nan", "inf", "infinity"):
        return float(raw)                  # refused as not finite, with its number
    try:
        return json.loads(raw)
    except (ValueError, RecursionError):   # JSONDecodeError, a 5000-digit integer, ...
        return raw


def set_dotted(data: dict, key: str, raw: str) -> None:
    if "." not in key:
        raise CaseError(f"override {key!r} must be section.key=value")
    sec, name = key.split(".", 1)
    if sec not in SECTIONS:
        raise CaseError(f"override {key!r}: unknown section {sec!r}; known: {sorted(SECTIONS)}")
    table = data.setdefault(sec, {})
    if not isinstance(table, dict):
        raise CaseError(f"override {key!r}: the case's {sec} = {table!r} is not a table")
    # type and range are checked with the rest of the case (Section.from_dict)
    table[name] = parse_value(raw)


def from_dict(data: dict, name: str = "case", cross_checks: bool = True) -> Case:
    """A Case from a dict (a TOML's tables or a case.json). Every value is range-checked;
    cross_checks=False leaves the cross-parameter checks to the caller (YADE's sand bed
    asks only the bed's, scour/case/checks.py check_sand_bed)."""
    data = dict(data)
    data.pop("derived", None)
    name = data.pop("name", name)
    if not isinstance(name, str) or not name.strip():
        raise CaseError(f"name = {name!r} must be a non-empty string")
    unknown = sorted(str(k) for k in set(data) - set(SECTIONS))
    if unknown:
        raise CaseError(f"unknown section(s) {unknown}; known: {sorted(SECTIONS)}")
    parts = {sec: cls.from_dict(sec, data.get(sec, {})) for sec, cls in SECTIONS.items()}
    case = Case(name=name, **parts)
    if cross_checks:
        check_case(case)
    return case


def merge(base: dict, over: dict) -> dict:
    """`over` merged into a copy of `base`: tables key by key (recursively), any other
    value (list, scalar, or a table replacing a non-table) replaces."""
    out = dict(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = merge(out[k], v)
        else:
            out[k] = v
    return out


def _case_file(path: Path) -> Path:
    return path / "case.toml" if path.is_dir() else path


def read_toml(path: Path, _chain: tuple = ()) -> dict:
    """A TOML case file with its `base` chain merged in; `name` is left as this file
    sets it (a base's name is not inherited)."""
    data = files.read_toml(path, "case file")
    base = data.pop("base", None)
    if base is None:
        return data
    if not isinstance(base, str):
        raise CaseError(f"case file {path}: base must be a path string, not {base!r}")
    chain = _chain + (path.resolve(),)
    bpath = _case_file(path.parent / base)
    if not bpath.is_file():
        raise CaseError(f"case file {path}: base {bpath} does not exist")
    if bpath.resolve() in chain:
        raise CaseError(f"case file {path}: base {bpath} is a cycle "
                        f"({' -> '.join(str(p) for p in chain + (bpath.resolve(),))})")
    bdata = read_toml(bpath, chain)
    bdata.pop("name", None)
    return merge(bdata, data)


def load(path, overrides=()) -> Case:
    """Read a case: a TOML file (or a directory holding case.toml; its `base` chain merged
    in) or a resolved case.json.

    overrides: iterable of "section.key=value" strings (values parsed as JSON).
    """
    path = _case_file(Path(path))
    if path.suffix == ".json":
        data = files.read_json(path, "case file")
    else:
        data = read_toml(path)
    name = data.pop("name", path.parent.name if path.name == "case.toml" else path.stem)
    for ov in overrides:
        if "=" not in ov:
            raise CaseError(f"override {ov!r} must be section.key=value")
        k, v = ov.split("=", 1)
        set_dotted(data, k.strip(), v.strip())
    return from_dict(data, name=name)


def save_json(case: Case, path) -> None:
    """Write the resolved case atomically (YADE and post-processing read it)."""
    write_json(path, case.as_dict(), sort_keys=True)
