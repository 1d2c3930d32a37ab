"""Parameter studies: `scour sweep STUDY` (issue 7).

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
case loader's own refusals (scour/case.py). Bad input raises case_mod.CaseError.

Each run is an ordinary run directory OUT/runs/<run_id>/ (case.json, metrics.json,
bed/, ...) plus study_params.json (the parameters the sweep gave it) and
sweep_status.json (status, attempts, wall time, error) and sweep.log (the run's
terminal output). A run is finished when its metrics.json exists; a sweep that is
started again skips finished runs, resumes a killed run from its last checkpoint
(`scour run --resume`), and starts the others from scratch. Each run is its own
`python3 -m scour run` process in the sweep's process group, so a crash of one
run cannot stop the sweep, and killing the sweep's group kills its runs.
"""
from __future__ import annotations

import csv
import itertools
import json
import math
import os
import re
import subprocess
import time
from dataclasses import dataclass, field, fields
from pathlib import Path

from . import case as case_mod

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover
    tomllib = None

ROOT = Path(__file__).resolve().parent.parent
STUDIES = ROOT / "cases" / "studies"
#: Runs a study may launch without --yes (a guard against an accidental large grid).
DEFAULT_MAX_RUNS = 16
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
    raw = raw.strip()
    try:
        return json.loads(raw)
    except json.JSONDecodeError:
        return raw                      # a bare string such as DiFelice


def _read_toml(path: Path) -> dict:
    if tomllib is None:  # pragma: no cover
        raise Err("reading TOML needs Python >= 3.11")
    try:
        data = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise Err(f"study {path}: not valid TOML: {e}") from None
    unknown = sorted(set(data) - {"study", "set", "vary", "ranges"})
    if unknown:
        raise Err(f"study {path}: unknown table(s) {unknown}; known: study, set, vary, ranges")
    return {"study": data.get("study", {}), "set": _flatten(data.get("set", {})),
            "vary": _flatten(data.get("vary", {})), "ranges": _flatten(data.get("ranges", {})),
            "rows": None}


def _read_csv(path: Path) -> dict:
    settings, lines = {}, []
    for line in path.read_text().splitlines():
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
        if not (isinstance(n, int) and n >= 1):
            raise Err(f"{where}: {key} range num = {n!r} must be an integer >= 1")
        if n == 1:
            return [float(a)]
        # 12 significant digits: 0.2 stays 0.2 in the run id, not 0.20000000000000004
        return [float(f"{a + (b - a) * k / (n - 1):.12g}") for k in range(n)]
    if isinstance(spec, list):
        if not spec:
            raise Err(f"{where}: {key} has an empty list of values")
        return list(spec)
    return [spec]                      # one value: a fixed parameter in the table


def _check_ranges(key: str, values: list, ranges: dict, where: str) -> None:
    if key not in ranges:
        return
    lim = ranges[key]
    if isinstance(lim, dict):
        lim = [lim.get("min"), lim.get("max")]
    if not (isinstance(lim, list) and len(lim) == 2):
        raise Err(f"{where}: [ranges] {key} = {ranges[key]!r} must be [lo, hi]")
    lo, hi = lim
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
    from .cli import resolve_case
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
    base_path = resolve_case(str(base))
    mode = st.get("mode", "grid")
    max_runs = st.get("max_runs", DEFAULT_MAX_RUNS)
    conc = st.get("concurrency", 1)
    for k, v in (("max_runs", max_runs), ("concurrency", conc)):
        if not (isinstance(v, int) and not isinstance(v, bool) and v >= 1):
            raise Err(f"{where}: [study] {k} = {v!r} must be an integer >= 1")
    for key in list(data["set"]) + list(data["vary"]) + list(data["ranges"]):
        check_key(key, where)
    vary = {k: _values(k, v, where) for k, v in data["vary"].items()}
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


# ==== run directories ================================================================
def run_dir(out: Path, spec: RunSpec) -> Path:
    return Path(out) / "runs" / spec.run_id


def read_json(path: Path):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None


def state(rdir: Path) -> str:
    """finished (metrics.json), resumable (a checkpoint both sides hold) or fresh."""
    if (rdir / "metrics.json").exists():
        return "finished"
    if (rdir / "case.json").exists():
        from . import run as run_mod
        try:
            run_mod.resume_point(rdir)
            return "resumable"
        except Exception:            # RunError, or a half-written checkpoint
            return "fresh"
    return "fresh"


def _check_owner(rdir: Path, spec: RunSpec, study: Study) -> None:
    """A run directory of another parameter set must not be reused."""
    old = read_json(rdir / "study_params.json")
    if old is None:
        if rdir.exists() and any(rdir.iterdir()):
            raise Err(f"{rdir} exists but has no study_params.json: not a run of this "
                      f"sweep; choose another --out")
        return
    if old.get("params") != spec.params or old.get("set") != study.fixed:
        raise Err(f"{rdir} holds a run with other parameters (params {old.get('params')}, "
                  f"set {old.get('set')}); the study asks for {spec.params}, set "
                  f"{study.fixed}: choose another --out")


def _others_in(rdir: Path) -> list:
    """PIDs of live processes whose command line names this run directory (e.g. the
    mpiexec of a killed sweep, which lives in its own session until its pipe breaks)."""
    key, me, pids = str(rdir.resolve()).encode(), os.getpid(), []
    for p in Path("/proc").iterdir():
        if not p.name.isdigit() or int(p.name) == me:
            continue
        try:
            cmd = (p / "cmdline").read_bytes()
        except OSError:
            continue
        if key in cmd:
            pids.append(int(p.name))
    return pids


def _error_text(log: Path) -> str:
    """The `scour: ...` message of a failed run (cli.py prints it on stderr), or the
    last lines of its output."""
    try:
        text = log.read_text(errors="replace")
    except OSError:
        return "no output"
    i = text.rfind("\nscour: ")
    tail = text[i + 1:] if i >= 0 else "\n".join(text.splitlines()[-6:])
    return " ".join(tail.split())[:800]


def _status(rdir: Path, **upd) -> dict:
    from .atomic import write_json
    st = read_json(rdir / "sweep_status.json") or {"attempts": 0, "wall_s": 0.0}
    st.update(upd)
    write_json(rdir / "sweep_status.json", st)
    return st


# ==== scheduling =====================================================================
def cores_per_run(case) -> int:
    # run.yade_threads (yade -j) where the case declares it; YADE is single-threaded otherwise
    return case.run.fluid_ranks + int(getattr(case.run, "yade_threads", 1))


def fit_concurrency(study: Study, wanted: int | None, echo=print) -> int:
    """Runs at a time such that (fluid ranks + YADE threads) x runs <= cores. A coupled
    run keeps its YADE process and its fluid ranks on a core each (MPI waits spin)."""
    cores = os.cpu_count() or 1
    per = max(cores_per_run(r.case) for r in study.runs)
    n = wanted or study.concurrency
    fit = max(1, cores // per)
    if n > fit:
        echo(f"[sweep] concurrency {n} x {per} cores per run > {cores} cores: running {fit} "
             f"at a time")
        n = fit
    return max(1, min(n, len(study.runs)))


class _Running:
    def __init__(self, spec, rdir, proc, log, fh, mode):
        self.spec, self.rdir, self.proc, self.log, self.fh, self.mode = \
            spec, rdir, proc, log, fh, mode
        self.t0 = time.time()

    def fraction(self) -> float | None:
        """Share of simulated time done, from the run's last YADE progress line."""
        try:
            with open(self.log, "rb") as f:
                f.seek(max(0, f.seek(0, 2) - 4000))
                tail = f.read().decode(errors="replace")
        except OSError:
            return None
        m = re.findall(r"progress t = ([0-9.eE+-]+) / ([0-9.eE+-]+) s", tail)
        if not m:
            return None
        t, end = map(float, m[-1])
        return min(1.0, t / end) if end > 0 else None


def _start(study: Study, spec: RunSpec, out: Path) -> _Running:
    from . import run as run_mod
    rdir = run_dir(out, spec)
    _check_owner(rdir, spec, study)
    others = _others_in(rdir)
    t_wait = time.time()
    while others and time.time() - t_wait < 60:      # let a killed job's leftovers end
        time.sleep(1.0)
        others = _others_in(rdir)
    if others:
        raise RuntimeError(f"processes {others} still run in {rdir}")
    mode = state(rdir)
    if mode == "resumable" and spec.fresh:
        mode = "fresh"
    rdir.mkdir(parents=True, exist_ok=True)
    from .atomic import write_json
    write_json(rdir / "study_params.json", spec.record(study))
    if mode == "resumable":
        cmd = [run_mod.SYSTEM_PYTHON, "-m", "scour", "run", "--resume", str(rdir)]
    else:
        # a case.json makes the directory a run directory: `scour run --out` then
        # cleans what a killed attempt left instead of refusing the folder
        case_mod.save_json(spec.case, rdir / "case.json")
        cmd = [run_mod.SYSTEM_PYTHON, "-m", "scour", "run", str(study.base_path),
               "--out", str(rdir)]
        for ov in spec.overrides:
            cmd += ["--set", ov]
    st = read_json(rdir / "sweep_status.json") or {}
    _status(rdir, run_id=spec.run_id, status="running", mode=mode, command=cmd,
            attempts=st.get("attempts", 0) + 1, error=None,
            started=time.strftime("%Y-%m-%dT%H:%M:%S"))
    log = rdir / "sweep.log"
    fh = open(log, "a")
    fh.write(f"\n[sweep] {time.strftime('%Y-%m-%dT%H:%M:%S')} {mode}: {' '.join(cmd)}\n")
    fh.flush()
    env = dict(os.environ, PYTHONPATH=f"{ROOT}:{os.environ.get('PYTHONPATH', '')}")
    # same process group as the sweep: killing the sweep's group kills its runs
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=fh, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL)
    return _Running(spec, rdir, proc, log, fh, mode)


def _end(r: _Running) -> str:
    rc = r.proc.returncode
    r.fh.close()
    wall = time.time() - r.t0
    st = read_json(r.rdir / "sweep_status.json") or {}
    ok = rc == 0 and (r.rdir / "metrics.json").exists()
    _status(r.rdir, status="finished" if ok else "failed", returncode=rc,
            wall_s=float(st.get("wall_s", 0.0)) + wall, last_attempt_wall_s=wall,
            ended=time.strftime("%Y-%m-%dT%H:%M:%S"),
            error=None if ok else (_error_text(r.log) if rc != 0 else
                                   "run exited 0 without metrics.json"))
    return "finished" if ok else "failed"


def _eta(walls: list, pending: int, running: list, conc: int) -> float | None:
    now = time.time()
    if walls:
        mean = sum(walls) / len(walls)
    else:
        est = [(now - r.t0) / f for r in running if (f := r.fraction())]
        if not est:
            return None
        mean = sum(est) / len(est)
    left = sum(max(0.0, mean - (now - r.t0)) for r in running) + pending * mean
    return left / conc


def _hms(s) -> str:
    if s is None:
        return "?"
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def run_sweep(study: Study, out, *, concurrency: int | None = None, only: int | None = None,
              echo=print, progress_s: float = 30.0, poll_s: float = 0.5) -> dict:
    """Run the study's unfinished runs; returns {run_id: status}."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    from .atomic import write_json
    if only is None:
        write_json(out / "study.json", {"name": study.name, "file": str(study.path),
                                        "base": str(study.base_path), "mode": study.mode,
                                        "set": study.fixed, "vary": study.vary,
                                        "runs": [r.record(study) for r in study.runs]})
    elif not 0 <= only < len(study.runs):
        raise Err(f"--only-run {only}: the study has runs 0..{len(study.runs) - 1}")
    todo = study.runs if only is None else [study.runs[only]]
    conc = fit_concurrency(study, concurrency, echo) if only is None else 1
    status, pending = {}, []
    for spec in todo:
        rdir = run_dir(out, spec)
        _check_owner(rdir, spec, study)
        if state(rdir) == "finished":
            status[spec.run_id] = "finished"
        else:
            pending.append(spec)
    skipped = len(status)
    echo(f"[sweep] {study.name}: {len(todo)} runs, {skipped} already finished, "
         f"{len(pending)} to run, {conc} at a time -> {out}")
    running, walls, last = [], [], 0.0

    def report(force=False):
        nonlocal last
        if not force and time.time() - last < progress_s:
            return
        last = time.time()
        done = sum(1 for v in status.values() if v == "finished")
        failed = sum(1 for v in status.values() if v == "failed")
        now = ", ".join(f"{r.spec.run_id} {100 * (r.fraction() or 0):.0f} %" for r in running)
        echo(f"[sweep] {done}/{len(todo)} done ({skipped} skipped), {len(running)} running"
             f"{' (' + now + ')' if now else ''}, {failed} failed, {len(pending)} queued; "
             f"ETA {_hms(_eta(walls, len(pending), running, conc))}")

    try:
        while pending or running:
            while pending and len(running) < conc:
                spec = pending.pop(0)
                try:
                    r = _start(study, spec, out)
                except (RuntimeError, OSError) as e:
                    rdir = run_dir(out, spec)
                    rdir.mkdir(parents=True, exist_ok=True)
                    _status(rdir, run_id=spec.run_id, status="failed", error=str(e))
                    status[spec.run_id] = "failed"
                    echo(f"[sweep] {spec.run_id}: FAILED to start: {e}")
                    continue
                running.append(r)
                status[spec.run_id] = "running"
                echo(f"[sweep] start {spec.run_id} ({r.mode}); log {r.log}")
                report(force=True)
            time.sleep(poll_s)
            for r in [r for r in running if r.proc.poll() is not None]:
                running.remove(r)
                s = _end(r)
                status[r.spec.run_id] = s
                wall = time.time() - r.t0
                if s == "failed" and r.mode == "resumable":
                    # a checkpoint that does not restart: once more from scratch
                    echo(f"[sweep] resume of {r.spec.run_id} failed "
                         f"({_error_text(r.log)[:200]}); starting it again from scratch")
                    r.spec.fresh = True
                    pending.insert(0, r.spec)
                    continue
                if s == "finished":
                    walls.append(wall)
                    echo(f"[sweep] finished {r.spec.run_id} in {wall:.0f} s")
                else:
                    err = (read_json(r.rdir / "sweep_status.json") or {}).get("error")
                    echo(f"[sweep] FAILED {r.spec.run_id} after {wall:.0f} s: {err}")
                report(force=True)
            report()
    finally:
        for r in running:           # an exception or Ctrl-C: do not leave runs behind
            if r.proc.poll() is None:
                r.proc.terminate()
    return status


# ==== command line ===================================================================
def command(args) -> int:
    """`scour sweep STUDY ...` (scour/cli.py): 0 all finished, 1 a run failed or is
    unfinished, 2 bad input (CaseError)."""
    study = load_study(args.study, yes=args.yes, base=args.base)
    out = Path(args.out) if args.out else ROOT / "runs" / "studies" / study.name
    if args.list:
        print(describe(study))
        return 0
    if not args.collect:
        status = run_sweep(study, out, concurrency=args.concurrency, only=args.only_run)
        if args.only_run is not None:          # one job of an array: the collect job aggregates
            return 0 if all(v == "finished" for v in status.values()) else 1
    from postproc import study as study_pp
    res = study_pp.aggregate(study, out)
    n_ok = sum(1 for r in res["rows"] if r["status"] == "finished")
    print(f"[sweep] {study.name}: {n_ok}/{len(res['rows'])} runs finished; "
          f"results {res['results_csv']}; plots {', '.join(res['plots']) or '-'}; "
          f"bed profiles {res['profiles_csv']}, {res['profiles_vtm']}")
    return 0 if n_ok == len(res["rows"]) else 1
