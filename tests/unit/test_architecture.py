"""The layers of docs/architecture.md, kept by two checks:

1. imports go one way: no module imports a layer above its own, nothing imports the
   CLI, and the project's import graph has no cycle, function-level imports included;
2. the modules YADE's Python imports (from yade_scripts/, followed transitively) load
   under /usr/bin/python3 with the standard library and numpy only.
"""
import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("scour", "postproc")

# Lowest first. A module may import its own layer or one below, never one above.
LAYERS = {
    "scour": 0, "scour.core": 0,
    "scour.case": 1,
    "scour.foam": 2,
    "postproc": 3,
    "scour.launch": 4,
    "scour.study": 5, "scour.validate": 5,
    "scour.bench": 6,
    "scour.cli": 7,
    "scour.__main__": 8,
}
# What YADE's side may use of the project (it runs on Debian's Python with YADE only).
YADE_MAY_IMPORT = ("scour.core", "scour.case", "postproc.bed", "postproc.plots")


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def project_modules() -> dict:
    """{module name: path} of scour/ and postproc/."""
    out = {}
    for pkg in PACKAGES:
        for p in sorted((ROOT / pkg).rglob("*.py")):
            out[module_name(p)] = p
    return out


MODULES = project_modules()


def imports_of(path: Path, name: str, known: dict) -> list:
    """(imported project module, line) for every import in the file, at any depth."""
    is_pkg = path.name == "__init__.py"
    here = name if is_pkg else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = here.split(".")
                anchor = anchor[:len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([base] if base else []))
            # `from pkg import sub` imports the module pkg.sub when there is one, and
            # runs pkg/__init__.py too: a package's own module that imports it that way
            # closes a cycle through the package's re-exports
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base
                       for a in node.names]
            if any(t != base for t in targets) and base in known:
                targets.append(base)
        else:
            continue
        for t in targets:
            while t and t not in known:          # `import scour.case.x` -> its module
                t = t.rpartition(".")[0]
            if t:
                found.append((t, node.lineno))
    return found


def layer_of(mod: str) -> int:
    while mod not in LAYERS:
        mod = mod.rpartition(".")[0]
    return LAYERS[mod]


def graph() -> dict:
    return {m: imports_of(p, m, MODULES) for m, p in MODULES.items()}


def test_every_module_has_a_layer():
    missing = [m for m in MODULES if not any(m == k or m.startswith(k + ".")
                                             for k in LAYERS if k not in ("scour",))
               and m != "scour"]
    assert not missing, f"modules outside every layer of LAYERS: {missing}"


def test_imports_go_one_way_and_nothing_imports_the_cli():
    upward = []
    for m, deps in graph().items():
        for d, line in deps:
            if d == m:
                continue
            if layer_of(d) > layer_of(m):
                upward.append(f"{MODULES[m].relative_to(ROOT)}:{line}: {m} imports {d}")
            if d == "scour.cli" and m != "scour.__main__":
                upward.append(f"{MODULES[m].relative_to(ROOT)}:{line}: {m} imports the CLI")
    assert not upward, "\n".join(upward)


def find_cycle(g: dict):
    """One cycle of the graph as a list of modules, or None (iterative DFS)."""
    colour = dict.fromkeys(g, 0)                  # 0 new, 1 on the stack, 2 done
    for start in g:
        if colour[start]:
            continue
        stack = [(start, iter(g[start]))]
        colour[start], path = 1, [start]
        while stack:
            node, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                colour[node] = 2
                stack.pop()
                path.pop()
                continue
            if nxt not in g or nxt == node:
                continue
            if colour[nxt] == 1:
                return path[path.index(nxt):] + [nxt]
            if colour[nxt] == 0:
                colour[nxt] = 1
                path.append(nxt)
                stack.append((nxt, iter(g[nxt])))
    return None


def test_the_import_graph_has_no_cycle():
    g = {m: sorted({d for d, _ in deps}) for m, deps in graph().items()}
    cycle = find_cycle(g)
    assert cycle is None, " -> ".join(cycle)


def test_the_checks_find_an_upward_import_and_a_cycle(tmp_path):
    """The two checks can fail: a planted cycle and a planted upward import."""
    assert find_cycle({"a": ["b"], "b": ["c"], "c": ["a"]}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": ["b"], "b": [], "c": ["a"]}) is None
    assert layer_of("scour.case.guards") < layer_of("scour.launch.run")
    # relative and function-level imports are seen (a function of a case module that
    # imported the launcher would be reported), and `from . import sibling` counts as
    # importing the package, whose __init__ imports its modules
    planted = tmp_path / "planted.py"
    planted.write_text("from . import guards\n\ndef f():\n    from scour.launch import run\n")
    found = {d for d, _ in imports_of(planted, "scour.case.planted", MODULES)}
    assert found == {"scour.case", "scour.case.guards", "scour.launch", "scour.launch.run"}, found


def yade_side_modules() -> list:
    """Project modules that yade_scripts/ import, followed transitively."""
    seen, todo = set(), []
    for p in sorted((ROOT / "yade_scripts").glob("*.py")):
        todo += [d for d, _ in imports_of(p, p.stem, MODULES)]
    g = graph()
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        todo += [d for d, _ in g[m]]
    return sorted(seen)


def test_yade_side_imports_only_what_it_may():
    bad = [m for m in yade_side_modules()
           if not any(m == k or m.startswith(k + ".") for k in YADE_MAY_IMPORT)
           and m not in ("scour", "postproc")]           # the packages' own __init__
    assert not bad, f"YADE's side reaches {bad}; allowed: {YADE_MAY_IMPORT}"


GUARD = r"""
import importlib, importlib.abc, json, sys
allowed = set(sys.stdlib_module_names) | {"numpy", "scour", "postproc"}
class Refuse(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        top = name.partition(".")[0]
        if top not in allowed:
            raise ImportError(f"{name} is neither the stdlib nor numpy")
        return None
sys.meta_path.insert(0, Refuse())
for m in json.loads(sys.argv[1]):
    importlib.import_module(m)
print("ok")
"""


@pytest.mark.skipif(not Path("/usr/bin/python3").exists(), reason="Debian's Python")
def test_the_modules_yade_imports_load_with_the_stdlib_and_numpy_only():
    mods = yade_side_modules()
    assert "scour.case" in mods and "scour.core.atomic" in mods, mods
    r = subprocess.run(["/usr/bin/python3", "-c", GUARD, json.dumps(mods)], cwd=ROOT,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr[-2000:]
    # and the guard refuses a module outside the set, so the check can fail
    r = subprocess.run(["/usr/bin/python3", "-c", GUARD, json.dumps(["scour.foam.render_foam"])],
                       cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode != 0 and "PyFoam" in r.stderr, r.stderr[-2000:]


if __name__ == "__main__":      # print the graph, for docs/architecture.md
    for m, deps in sorted(graph().items()):
        print(m, "->", ", ".join(sorted({d for d, _ in deps if d != m})), file=sys.stdout)
