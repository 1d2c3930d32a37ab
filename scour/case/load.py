"""Reading a case: a TOML file or a resolved case.json, with --set overrides, into a
checked Case; and writing the resolved case.json that YADE and post-processing read."""
from __future__ import annotations

import json
from pathlib import Path

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover
    tomllib = None

from scour.core.atomic import write_json
from scour.core.errors import CaseError

from . import checks
from .model import Case
from .sections import SECTIONS


def set_dotted(data: dict, key: str, raw: str) -> None:
    if "." not in key:
        raise CaseError(f"override {key!r} must be section.key=value")
    sec, name = key.split(".", 1)
    if sec not in SECTIONS:
        raise CaseError(f"override {key!r}: unknown section {sec!r}; known: {sorted(SECTIONS)}")
    try:
        value = json.loads(raw)
    except json.JSONDecodeError:
        value = raw  # a bare string such as DiFelice
    data.setdefault(sec, {})[name] = value


def from_dict(data: dict, name: str = "case") -> Case:
    data = dict(data)
    data.pop("derived", None)
    name = data.pop("name", name)
    unknown = sorted(set(data) - set(SECTIONS))
    if unknown:
        raise CaseError(f"unknown section(s) {unknown}; known: {sorted(SECTIONS)}")
    parts = {sec: cls.from_dict(sec, data.get(sec, {})) for sec, cls in SECTIONS.items()}
    case = Case(name=name, **parts)
    checks.check(case)
    return case


def load(path, overrides=()) -> Case:
    """Read a case: a TOML file (or a directory holding case.toml) or a resolved case.json.

    overrides: iterable of "section.key=value" strings (values parsed as JSON).
    """
    path = Path(path)
    if path.is_dir():
        path = path / "case.toml"
    if not path.exists():
        raise CaseError(f"case file {path} does not exist")
    if path.suffix == ".json":
        data = json.loads(path.read_text())
    else:
        if tomllib is None:  # pragma: no cover
            raise CaseError("reading TOML needs Python >= 3.11")
        data = tomllib.loads(path.read_text())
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
