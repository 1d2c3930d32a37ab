# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The scour project
"""A parameter study's description: `scour sweep STUDY` reads and expands it (issue 7).

A study is a base case plus the case keys to vary, as TOML (cases/studies/<name>/
study.toml) or CSV (one column per case key, one row per run):

    [study]
    base = "scour-tiny"         # a case name under cases/, or a path
    mode = "grid"               # grid: every combination; zip: the lists side by side
    max_runs = 16               # more runs are refused without --yes
    concurrency = 1             # runs at a time (clamped to the machine's cores)
    [set]                       # fixed overrides for every run
    "run.end_time_s" = 1.0
    [vary]                      # a list, or a range {start, stop, num} (both ends included)
    "grains.diameter_m" = [0.0025, 0.003]
    "flow.mean_velocity_m_s" = {start = 0.16, stop = 0.24, num = 2}
    [ranges]                    # optional limits the study itself declares, [lo, hi]
    "flow.mean_velocity_m_s" = [0.05, 0.4]

A CSV study names its settings in comment lines (`# base = scour-tiny`,
`# max_runs = 16`); each data row is one run.

Everything is checked before anything is launched: every key must be a case key,
every value inside the study's declared range, and every run's case must pass the
case loader's own refusals (scour/case/). Bad input raises case_mod.CaseError.
"""
from __future__ import annotations

import csv
import itertools
import json
import math
import re
from dataclasses import dataclass, field, fields
from pathlib import Path

from scour import case as case_mod
from scour.case.params import allowed_range
from scour.core import files
from scour.core.paths import STUDIES

#: Runs a study may launch without --yes (a guard against an accidental large grid).
DEFAULT_MAX_RUNS = 16
#: Values a {start, stop, num} range may expand to.
MAX_RANGE_NUM = 10000


_RANGE_KEYS = {"start", "stop", "num"}


_STUDY_KEYS = {"base", "mode", "max_runs", "concurrency", "name"}


class Err(case_mod.CaseError):
    """Bad study input (a CaseError, so the CLI reports it with exit code 2)."""


@dataclass
class RunSpec:
    index: int
    run_id: str
    params: dict                   # varied key -> value
    overrides: list                # "section.key=value" for `scour run --set`, fixed first
    case: object = None            # the resolved scour.case.Case
    fresh: bool = False            # a resume failed: start from scratch

    def record(self, study: "Study") -> dict:
        return {"study": study.name, "index": self.index, "run_id": self.run_id,
                "base": str(study.base_path), "params": self.params, "set": study.fixed,
                "overrides": self.overrides}


@dataclass
class Study:
    name: str
    path: Path
    base: str
    base_path: Path
    fixed: dict
    vary: dict                     # key -> list of values (CSV: key -> column)
    mode: str
    ranges: dict
    max_runs: int
    concurrency: int
    runs: list = field(default_factory=list)

    @property
    def keys(self) -> list:
        return list(self.vary)


# ==== reading ========================================================================
def resolve_study(name: str) -> Path:
    """A study file: a path (file, or a folder holding study.toml/study.csv), or a name
    under cases/studies/."""
    for p in (Path(name), STUDIES / name):
        if p.is_file():
            return p
        for f in ("study.toml", "study.csv"):
            if (p / f).is_file():
                return p / f
    known = sorted(q.name for q in STUDIES.iterdir() if q.is_dir()) if STUDIES.is_dir() else []
    # a name with a folder or a suffix was meant as a path: no cases/studies/ guess
    if Path(name).suffix or len(Path(name).parts) > 1:
        raise Err(f"study file {name!r} not found; the studies under cases/studies/: {known}")
    raise Err(f"study {name!r} not found (neither a file nor cases/studies/{name}); "
              f"known: {known}")


def _flatten(d: dict, prefix: str = "") -> dict:
    """{"run": {"end_time_s": 1}} (unquoted TOML dotted keys) -> {"run.end_time_s": 1};
    a range table {start, stop, num} stays a value."""
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and not (set(v) & _RANGE_KEYS):
            out.update(_flatten(v, key + "."))
        else:
            out[key] = v
    return out


def _parse_value(raw: str):
    return case_mod.parse_value(raw.strip())     # JSON, else a bare string such as DiFelice


def _read_toml(path: Path) -> dict:
    data = files.read_toml(path, "study")
    unknown = sorted(set(data) - {"study", "set", "vary", "ranges"})
    if unknown:
        raise Err(f"study {path}: unknown table(s) {unknown}; known: study, set, vary, ranges")
    for t in ("study", "set", "vary", "ranges"):
        if not isinstance(data.get(t, {}), dict):
            raise Err(f"study {path}: {t} = {data[t]!r} must be a table [{t}]")
    return {"study": data.get("study", {}), "set": _flatten(data.get("set", {})),
            "vary": _flatten(data.get("vary", {})), "ranges": _flatten(data.get("ranges", {})),
            "rows": None}


def _read_csv(path: Path) -> dict:
    try:
        return _parse_csv(path, files.read_text(path, "study"))
    except csv.Error as e:
        raise Err(f"study {path}: not a readable CSV table: {e}") from None


def _parse_csv(path: Path, text: str) -> dict:
    settings, lines = {}, []
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("#"):
            m = re.match(r"#\s*([A-Za-z_]+)\s*=\s*(.+)$", s)
            if m and m.group(1) in _STUDY_KEYS:
                settings[m.group(1)] = _parse_value(m.group(2))
            continue
        if s:
            lines.append(line)
    if not lines:
        raise Err(f"study {path}: no header row")
    reader = csv.reader(lines)
    head = [h.strip() for h in next(reader)]
    rows = []
    for n, r in enumerate(reader, start=1):
        if len(r) != len(head) or any(not c.strip() for c in r):
            raise Err(f"study {path}: data row {n} has {len(r)} cells, some empty; "
                      f"the header has {len(head)}: {head}")
        rows.append([_parse_value(c) for c in r])
    if not rows:
        raise Err(f"study {path}: no runs (no data rows under the header {head})")
    settings["mode"] = "rows"
    return {"study": settings, "set": {}, "ranges": {},
            "vary": {h: [r[k] for r in rows] for k, h in enumerate(head)}, "rows": rows}


# ==== checking and expansion =========================================================
def check_value(key: str, value, where: str):
    """A study value checked against the case key's declaration (type, finiteness; the
    same Section.coerce the case loader uses), so a TOML string cannot stand for a number
    on its way through a --set override."""
    sec, _, name = key.partition(".")
    try:
        return case_mod.SECTIONS[sec].coerce(sec, name, value)
    except case_mod.CaseError as e:
        raise Err(f"{where}: {e}") from None


def check_key(key: str, where: str) -> None:
    """A study key must name a declared case parameter, section.key."""
    sec, _, name = key.partition(".")
    if sec not in case_mod.SECTIONS or not name:
        raise Err(f"{where}: {key!r} is not a case key (section.key with a section of "
                  f"{sorted(case_mod.SECTIONS)})")
    known = [f.name for f in fields(case_mod.SECTIONS[sec])]
    if name not in known:
        raise Err(f"{where}: unknown parameter {key!r}: [{sec}] has no key {name!r}; "
                  f"known: {known}")


def _values(key: str, spec, where: str) -> list:
    if isinstance(spec, dict):
        extra = sorted(set(spec) - _RANGE_KEYS)
        if extra or not _RANGE_KEYS <= set(spec):
            raise Err(f"{where}: {key} range {spec} must be {{start, stop, num}}")
        a, b, n = spec["start"], spec["stop"], spec["num"]
        if isinstance(n, bool) or not (isinstance(n, int) and 1 <= n <= MAX_RANGE_NUM):
            raise Err(f"{where}: {key} range num = {n!r} must be an integer in "
                      f"[1, {MAX_RANGE_NUM}]")
        for k, v in (("start", a), ("stop", b)):
            if not _finite_number(v):
                raise Err(f"{where}: {key} range {k} = {v!r} must be a finite number")
        if n == 1:
            return [float(a)]
        # 12 significant digits: 0.2 stays 0.2 in the run id, not 0.20000000000000004
        return [float(f"{a + (b - a) * k / (n - 1):.12g}") for k in range(n)]
    if isinstance(spec, list):
        if not spec:
            raise Err(f"{where}: {key} has an empty list of values")
        return list(spec)
    return [spec]                      # one value: a fixed parameter in the table


def _finite_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _check_ranges(key: str, values: list, ranges: dict, where: str) -> None:
    if key not in ranges:
        return
    lim = ranges[key]
    if isinstance(lim, dict):
        extra = sorted(set(lim) - {"min", "max"})
        if extra:
            raise Err(f"{where}: [ranges] {key} = {lim!r}: unknown key(s) {extra}; "
                      f"[lo, hi] or {{min, max}}")
        lim = [lim.get("min"), lim.get("max")]
    if not (isinstance(lim, list) and len(lim) == 2):
        raise Err(f"{where}: [ranges] {key} = {ranges[key]!r} must be [lo, hi]")
    lo, hi = lim
    for b in (lo, hi):
        if b is not None and not _finite_number(b):
            raise Err(f"{where}: [ranges] {key} = {ranges[key]!r}: the bounds must be "
                      f"finite numbers, not {b!r}")
    if lo is not None and hi is not None and lo > hi:
        raise Err(f"{where}: [ranges] {key} = {ranges[key]!r}: "
                  f"{allowed_range(lo, hi, fmt='g', empty='the declared range is empty')}")
    for v in values:
        if not isinstance(v, (int, float)) or isinstance(v, bool):
            raise Err(f"{where}: {key} = {v!r} is not a number, but [ranges] declares "
                      f"[{lo}, {hi}]")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise Err(f"{where}: {key} = {v!r} is outside the study's declared range "
                      f"[{lo}, {hi}]")


def _fmt(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, list):
        return "x".join(_fmt(x) for x in v)
    return re.sub(r"[^A-Za-z0-9._+-]", "_", str(v))


def run_id(index: int, params: dict) -> str:
    """Readable and stable: r<index>-key=value-...; long ones keep index + short keys."""
    rid = f"r{index:03d}-" + "-".join(f"{k}={_fmt(v)}" for k, v in params.items())
    if len(rid) > 150:
        rid = f"r{index:03d}-" + "-".join(f"{k.split('.')[-1]}={_fmt(v)}"
                                          for k, v in params.items())
    return rid[:200]


def _combos(vary: dict, mode: str, where: str) -> list:
    keys = list(vary)
    if not keys:
        raise Err(f"{where}: [vary] names no parameter")
    if mode == "grid":
        return [dict(zip(keys, c)) for c in itertools.product(*vary.values())]
    if mode in ("zip", "rows"):
        n = {k: len(v) for k, v in vary.items()}
        if len(set(n.values())) != 1:
            raise Err(f"{where}: mode 'zip' needs lists of one length; got {n}")
        return [{k: vary[k][i] for k in keys} for i in range(len(vary[keys[0]]))]
    raise Err(f"{where}: [study] mode = {mode!r}: 'grid' or 'zip'")


def _ov(key: str, value) -> str:
    return f"{key}={json.dumps(value) if not isinstance(value, str) else value}"


def load_study(name, *, yes: bool = False, base: str | None = None) -> Study:
    """Read, check and expand a study; every run's case is loaded (and so checked)."""
    from scour.core.paths import resolve_case
    path = resolve_study(str(name))
    where = f"study {path}"
    data = _read_csv(path) if path.suffix == ".csv" else _read_toml(path)
    st = data["study"]
    unknown = sorted(set(st) - _STUDY_KEYS)
    if unknown:
        raise Err(f"{where}: [study] unknown key(s) {unknown}; known: {sorted(_STUDY_KEYS)}")
    base = base or st.get("base")
    if not base:
        raise Err(f"{where}: no base case ([study] base = \"scour-tiny\", or `# base = ...` "
                  f"in a CSV, or --base)")
    for k in ("base", "mode", "name"):
        if k in st and not isinstance(st[k], str):
            raise Err(f"{where}: [study] {k} = {st[k]!r} must be a string")
    base_path = resolve_case(str(base))
    mode = st.get("mode", "grid")
    max_runs = st.get("max_runs", DEFAULT_MAX_RUNS)
    conc = st.get("concurrency", 1)
    for k, v in (("max_runs", max_runs), ("concurrency", conc)):
        if not (isinstance(v, int) and not isinstance(v, bool) and v >= 1):
            raise Err(f"{where}: [study] {k} = {v!r} must be an integer >= 1")
    for key in list(data["set"]) + list(data["vary"]) + list(data["ranges"]):
        check_key(key, where)
    if mode not in ("grid", "zip", "rows"):
        raise Err(f"{where}: [study] mode = {mode!r}: 'grid' or 'zip'")
    vary = {k: _values(k, v, where) for k, v in data["vary"].items()}
    n_runs = (math.prod(len(v) for v in vary.values()) if mode == "grid"
              else max((len(v) for v in vary.values()), default=0))
    if n_runs > max_runs and not yes:     # before the combinations are built
        raise Err(f"{where}: {mode} of {' x '.join(str(len(v)) for v in vary.values())} "
                  f"= {n_runs} runs is more than max_runs = {max_runs}; pass --yes to "
                  f"launch them all, or set [study] max_runs")
    for k, vals in list(vary.items()) + [(k, [v]) for k, v in data["set"].items()]:
        for v in vals:      # checked only: the values are recorded as the study gives them
            check_value(k, v, where)
    for k, vals in list(vary.items()) + [(k, [v]) for k, v in data["set"].items()]:
        _check_ranges(k, vals, data["ranges"], where)
    combos = _combos(vary, mode, where)
    if len(combos) > max_runs and not yes:
        raise Err(f"{where}: {mode} of {' x '.join(str(len(v)) for v in vary.values())} "
                  f"= {len(combos)} runs is more than max_runs = {max_runs}; pass --yes to "
                  f"launch them all, or set [study] max_runs")
    study = Study(name=str(st.get("name") or (path.parent.name if path.stem == "study"
                                                else path.stem)),
                  path=path, base=str(base), base_path=base_path, fixed=data["set"],
                  vary=vary, mode=mode, ranges=data["ranges"], max_runs=max_runs,
                  concurrency=conc)
    fixed_ov = [_ov(k, v) for k, v in data["set"].items()]
    for i, params in enumerate(combos):
        rid = run_id(i, params)
        ov = fixed_ov + [_ov(k, v) for k, v in params.items()]
        try:   # the case loader's own refusals, before anything is launched
            c = case_mod.load(base_path, ov)
        except case_mod.CaseError as e:
            raise Err(f"{where}, run {rid}: {e}") from None
        study.runs.append(RunSpec(i, rid, params, ov, c))
    ids = [r.run_id for r in study.runs]
    if len(set(ids)) != len(ids):
        raise Err(f"{where}: two runs have the same parameters: {ids}")
    return study


def describe(study: Study) -> str:
    lines = [f"study {study.name}: base {study.base}, {study.mode} of "
             f"{', '.join(f'{k} ({len(v)})' for k, v in study.vary.items())} = "
             f"{len(study.runs)} runs"]
    lines += [f"  {r.index:3d}  {r.run_id}" for r in study.runs]
    return "\n".join(lines)
