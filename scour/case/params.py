# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""How a case parameter is declared: unit, default, allowed range or choices, meaning.

A section is a frozen dataclass whose fields are made with si(); Section.from_dict
builds one from a TOML table, refusing unknown keys, values of the wrong type (the
field's annotation: float, int, bool, str, list) and values outside their range, with
the parameter, the value and the range. Stdlib only (YADE imports it).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import field, fields
from typing import Any

from scour.core.errors import CaseError


def si(unit: str, default: Any, lo=None, hi=None, lo_open=False, hi_open=False,
       choices=None, doc: str = ""):
    """A declared parameter: unit, default, allowed range (or choices) and meaning."""
    meta = dict(unit=unit, lo=lo, hi=hi, lo_open=lo_open, hi_open=hi_open,
                choices=choices, doc=doc)
    if isinstance(default, (list, dict)):
        return field(default_factory=lambda d=default: type(d)(d), metadata=meta)
    return field(default=default, metadata=meta)


def _range_text(m) -> str:
    if m["choices"]:
        return "one of " + ", ".join(repr(c) for c in m["choices"])
    lo = "-inf" if m["lo"] is None else repr(m["lo"])
    hi = "+inf" if m["hi"] is None else repr(m["hi"])
    left = "(" if (m["lo_open"] or m["lo"] is None) else "["
    right = ")" if (m["hi_open"] or m["hi"] is None) else "]"
    return f"{left}{lo}, {hi}{right}"


def _check_scalar(name: str, value, m) -> None:
    if m["choices"]:
        if value not in m["choices"]:
            raise CaseError(f"{name} = {value!r} is not allowed: must be {_range_text(m)}")
        return
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return
    if not math.isfinite(value):
        raise CaseError(f"{name} = {value!r} is not a finite number")
    lo, hi = m["lo"], m["hi"]
    bad = ((lo is not None and (value < lo or (m["lo_open"] and value == lo)))
           or (hi is not None and (value > hi or (m["hi_open"] and value == hi))))
    if bad:
        unit = f" {m['unit']}" if m["unit"] not in ("", "1") else ""
        raise CaseError(f"{name} = {value!r}{unit} is outside the allowed range "
                        f"{_range_text(m)}{unit}")


def _kind(f) -> str:
    """The declared type of a field: float, int, bool, str or list (the annotation)."""
    t = f.type if isinstance(f.type, str) else getattr(f.type, "__name__", str(f.type))
    return t


def _default(f):
    return f.default_factory() if f.default_factory is not dataclasses.MISSING else f.default


_TYPE_WORDS = {"float": "a number", "int": "an integer", "bool": "true or false",
               "str": "a string"}


def _what(value) -> str:
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, int):
        return "an integer"
    if isinstance(value, float):
        return "a decimal number"
    return f"a {type(value).__name__}"


def _want(kind: str, m) -> str:
    """'a number in (0.0, 1.0] m', 'a string, one of ...', 'true or false'."""
    text = _TYPE_WORDS[kind]
    if m["choices"]:
        return f"{text}, {_range_text(m)}"
    if kind in ("float", "int") and (m["lo"] is not None or m["hi"] is not None):
        unit = f" {m['unit']}" if m["unit"] not in ("", "1") else ""
        return f"{text} in {_range_text(m)}{unit}"
    return f"{text} (finite)" if kind == "float" else text


def _scalar(name: str, value, kind: str, m):
    """value as the declared scalar kind (an int is a float), or a CaseError."""
    ok = {"float": isinstance(value, (int, float)), "int": isinstance(value, int),
          "bool": isinstance(value, bool), "str": isinstance(value, str)}[kind]
    if kind != "bool" and isinstance(value, bool):
        ok = False
    if not ok:
        raise CaseError(f"{name} = {value!r} is {_what(value)}: must be {_want(kind, m)}")
    if kind == "float":
        if isinstance(value, int):
            try:
                value = float(value)
            except OverflowError:
                raise CaseError(f"{name} = {value!r} is too large: must be "
                                f"{_want(kind, m)}") from None
        if not math.isfinite(value):
            raise CaseError(f"{name} = {value!r} is not a finite number: must be "
                            f"{_want(kind, m)}")
    return value


def _coerce(name: str, value, f):
    """The value of field f checked for its declared type (list: length and element type)."""
    kind, m = _kind(f), f.metadata
    if kind != "list":
        return _scalar(name, value, kind, m)
    default = _default(f)
    elem = "int" if default and all(type(x) is int for x in default) else "float"
    if not isinstance(value, list) or len(value) != len(default):
        raise CaseError(f"{name} = {value!r} must be a list of {len(default)} "
                        f"{'integers' if elem == 'int' else 'numbers'} like {default!r}")
    # elements keep their JSON/TOML type (an int stays an int: case.json is unchanged)
    for k, v in enumerate(value):
        _scalar(f"{name}[{k}]", v, elem, m)
    return list(value)


def allowed_range(lo, hi, unit: str = "", fmt: str = ".4g", lo_open: bool = False,
                  hi_open: bool = False, empty: str = "") -> str:
    """'allowed range [lo, hi] unit' for bounds computed from other parameters; when no
    value fits (hi below lo, or a NaN bound) it says so instead of printing an empty
    or reversed range. empty: why nothing fits, in words."""
    u = f" {unit}" if unit else ""
    fits = lo < hi or (lo == hi and not (lo_open or hi_open))     # False for a NaN
    if not fits:
        why = f": {empty}" if empty else ""
        return (f"no value fits (the lower bound {lo:{fmt}}{u} is not below the upper bound "
                f"{hi:{fmt}}{u}){why}")
    return (f"allowed range {'(' if lo_open else '['}{lo:{fmt}}, {hi:{fmt}}"
            f"{')' if hi_open else ']'}{u}")


class Section:
    """Base of the case sections: construction from a dict, type and range checks."""

    @classmethod
    def coerce(cls, section: str, name: str, value):
        """One key's value checked against its declaration: the key must be known and the
        value of the declared type (a float takes an int or a float, not a bool or a
        string; an int an int; a bool a bool; a str a str; a list a list of the declared
        length and element type), finite where a number is meant. Returns the value
        (an int given for a float becomes a float)."""
        known = {f.name: f for f in fields(cls)}
        if name not in known:
            raise CaseError(f"[{section}] unknown key {name!r}; known: {sorted(known)}")
        return _coerce(f"{section}.{name}", value, known[name])

    @classmethod
    def from_dict(cls, section: str, data: dict):
        if not isinstance(data, dict):
            raise CaseError(f"[{section}] = {data!r} is {_what(data)}: must be a table of "
                            f"keys")
        known = {f.name for f in fields(cls)}
        unknown = sorted(str(k) for k in set(data) - known)
        if unknown:
            raise CaseError(f"[{section}] unknown key(s) {unknown}; known: {sorted(known)}")
        kwargs = {name: cls.coerce(section, name, value) for name, value in data.items()}
        obj = cls(**kwargs)
        obj.check(section)
        return obj

    def check(self, section: str) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            values = value if isinstance(value, list) else [value]
            for v in values:
                _check_scalar(f"{section}.{f.name}", v, f.metadata)

    def describe(self) -> dict:
        return {f.name: dict(value=getattr(self, f.name), unit=f.metadata["unit"],
                             range=_range_text(f.metadata), doc=f.metadata["doc"])
                for f in fields(self)}
