# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""Reading an input file the user named: text, TOML or JSON, refused in one line.

A file that is missing, is a directory, cannot be read, is not UTF-8 text, or does not
parse raises CaseError naming the file (and for a syntax error its line and column).
Stdlib only (YADE's Python imports the case layer, which reads through here).
"""
from __future__ import annotations

import json
import re
from pathlib import Path

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover
    tomllib = None

from .errors import CaseError


def read_text(path, what: str = "file") -> str:
    """The file's text, or a CaseError saying why it cannot be read as text."""
    p = Path(path)
    try:
        if not p.exists():
            raise CaseError(f"{what} {p} does not exist")
        if p.is_dir():
            raise CaseError(f"{what} {p} is a directory, not a file")
        raw = p.read_bytes()
    except (OSError, ValueError) as e:     # permissions, a NUL in the name, ...
        if isinstance(e, CaseError):
            raise
        raise CaseError(f"{what} {p} cannot be read: {e}") from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as e:
        line = raw[:e.start].count(b"\n") + 1
        col = e.start - (raw.rfind(b"\n", 0, e.start) + 1) + 1
        raise CaseError(f"{what} {p}:{line}:{col}: not UTF-8 text (byte 0x{raw[e.start]:02x})"
                        ) from None


def _line_col(text: str, msg: str) -> tuple:
    m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
    if m:
        return int(m.group(1)), int(m.group(2))
    lines = text.split("\n")            # "(at end of document)"
    return len(lines), len(lines[-1]) + 1


def parse_toml(text: str, where: str) -> dict:
    """TOML text -> dict; a syntax error -> CaseError 'where:line:col: message'."""
    if tomllib is None:  # pragma: no cover
        raise CaseError("reading TOML needs Python >= 3.11")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        # Python 3.11's TOMLDecodeError has no lineno/colno: they are in the message
        line, col = _line_col(text, str(e))
        msg = re.sub(r"\s*\((at line \d+, column \d+|at end of document)\)$", "", str(e))
        raise CaseError(f"{where}:{line}:{col}: not valid TOML: {msg}") from None
    except (ValueError, RecursionError) as e:   # e.g. an integer of more than 4300 digits
        raise CaseError(f"{where}: not valid TOML: {e}") from None


def read_toml(path, what: str = "file") -> dict:
    return parse_toml(read_text(path, what), f"{what} {path}")


def read_json(path, what: str = "file", table: bool = True):
    """A JSON file's value (a table unless table=False), or a CaseError with line:col."""
    text = read_text(path, what)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise CaseError(f"{what} {path}:{e.lineno}:{e.colno}: not valid JSON: {e.msg}"
                        ) from None
    except (ValueError, RecursionError) as e:
        raise CaseError(f"{what} {path}: not valid JSON: {e}") from None
    if table and not isinstance(data, dict):
        raise CaseError(f"{what} {path}: holds a JSON {type(data).__name__}, not a table "
                        f"of sections")
    return data
