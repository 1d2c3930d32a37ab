"""The SLURM scripts of docs/studies.md are the files in tools/slurm/ (which `make
test-cluster` submits to a real SLURM, tests/cluster/), and submit_sweep.sh asks for the
right array: here with stand-ins for `scour` and `sbatch` on the PATH, no SLURM."""
import os
import subprocess

from conftest import ROOT

SLURM = ROOT / "tools" / "slurm"
SCRIPTS = ("submit_sweep.sh", "sweep_array.sbatch", "sweep_collect.sbatch")


def test_docs_show_the_tested_scripts_verbatim():
    doc = (ROOT / "docs" / "studies.md").read_text()
    for name in SCRIPTS:
        text = (SLURM / name).read_text()
        assert f"```bash\n{text}```" in doc, f"docs/studies.md does not show {name} as it is"


def test_submit_sweep_asks_for_one_task_per_row_then_a_collect_job(tmp_path):
    bindir = tmp_path / "bin"
    bindir.mkdir()
    calls = tmp_path / "calls"
    # `scour sweep S --list` as spec.describe prints it, for a 3-row study
    (bindir / "scour").write_text(
        "#!/bin/sh\necho 'study s: base b, grid of x (3) = 3 runs'\n"
        "echo '    0  r000'; echo '    1  r001'; echo '    2  r002'\n")
    # sbatch --parsable prints "id;cluster" on a multi-cluster setup: the script strips it
    (bindir / "sbatch").write_text(
        f'#!/bin/sh\necho "$*" >> {calls}\nn=$(wc -l < {calls}); echo "$((100 + n));c1"\n')
    for f in bindir.iterdir():
        f.chmod(0o755)
    env = dict(os.environ, PATH=f"{bindir}:{os.environ['PATH']}")
    r = subprocess.run(["bash", str(SLURM / "submit_sweep.sh"), "my-study", "/o",
                        "--time=01:00:00"], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "array job 101 (rows 0-2), collect job 102"
    array, collect = calls.read_text().splitlines()
    assert array == f"--parsable --array=0-2 --time=01:00:00 {SLURM}/sweep_array.sbatch my-study /o"
    assert collect == (f"--parsable --dependency=afterany:101 {SLURM}/sweep_collect.sbatch "
                       f"my-study /o")


def test_submit_sweep_refuses_a_study_it_cannot_count(tmp_path):
    bindir = tmp_path / "bin"
    bindir.mkdir()
    (bindir / "scour").write_text("#!/bin/sh\necho 'scour: bad input: no such study' >&2\n"
                                  "exit 2\n")
    (bindir / "scour").chmod(0o755)
    env = dict(os.environ, PATH=f"{bindir}:{os.environ['PATH']}")
    r = subprocess.run(["bash", str(SLURM / "submit_sweep.sh"), "nope", "/o"], env=env,
                       capture_output=True, text=True)
    assert r.returncode != 0 and "no such study" in r.stderr
