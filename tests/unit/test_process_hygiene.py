"""No test finds the process it signals by a machine-wide search (pgrep, pkill, killall).

On a shared machine the first match of such a search can be another suite's coupled
run. That is how test_exchange_modes failed "under load": test_side_dies of a suite
running beside it killed the lowest-PID YADE rank on the machine, which was the
exchange test's (reproduced 2 of 2 with that old test; README, "Running a case"). Tests find
their job's processes with run_control.job_processes (the run directory in the command
line or in SCOUR_RUN_DIR) instead."""
import ast
from pathlib import Path

TESTS = Path(__file__).resolve().parents[1]
MACHINE_WIDE = ("pgrep", "pkill", "killall")


def machine_wide_searches(source: str) -> list:
    """(line, literal) of every string literal that runs a machine-wide process search:
    the program's name alone (an argv element) or at the start of a shell command."""
    hits = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            words = node.value.split()
            if words and words[0] in MACHINE_WIDE:
                hits.append((node.lineno, node.value))
    return sorted(hits)


def test_no_test_signals_a_process_found_machine_wide():
    found = {}
    for path in sorted(TESTS.rglob("*.py")):
        if path.resolve() == Path(__file__).resolve():
            continue
        hits = machine_wide_searches(path.read_text())
        if hits:
            found[str(path.relative_to(TESTS))] = hits
    assert not found, f"machine-wide process searches in tests: {found}"


def test_the_check_finds_a_machine_wide_search():
    old = 'subprocess.run(["pgrep", "-f", pattern], capture_output=True)\n' \
          'os.system("pkill -9 scourFoam")\n' \
          '"""A docstring that says pgrep -f is not flagged: it does not start with it."""\n'
    assert [v for _, v in machine_wide_searches(old)] == ["pgrep", "pkill -9 scourFoam"]
