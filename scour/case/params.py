# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""How a case parameter is declared: unit, default, allowed range or choices, meaning.

A section is a frozen dataclass whose fields are made with si(); Section.from_dict
builds one from a TOML table, refusing unknown keys and values outside their range
with the parameter, the value and the range. Stdlib only (YADE imports it).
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


class Section:
    """Base of the case sections: construction from a dict and range checks."""

    @classmethod
    def from_dict(cls, section: str, data: dict):
        known = {f.name: f for f in fields(cls)}
        unknown = sorted(set(data) - set(known))
        if unknown:
            raise CaseError(f"[{section}] unknown key(s) {unknown}; known: {sorted(known)}")
        kwargs = {}
        for name, f in known.items():
            if name not in data:
                continue
            value = data[name]
            default = (f.default_factory() if f.default_factory is not dataclasses.MISSING
                       else f.default)
            if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            if isinstance(default, list) and not isinstance(value, list):
                raise CaseError(f"{section}.{name} = {value!r} must be a list like {default!r}")
            if isinstance(default, list) and len(value) != len(default):
                raise CaseError(f"{section}.{name} = {value!r} must have {len(default)} entries")
            kwargs[name] = value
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

