"""CITATION.cff is valid against the CFF 1.2.0 schema (`cffconvert --validate`, installed
for Debian's Python by tools/install_python.sh), and the check does catch a broken file."""
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CFF = ROOT / "CITATION.cff"


def validate(path: Path) -> subprocess.CompletedProcess:
    exe = shutil.which("cffconvert")
    if exe is None:
        pytest.fail("cffconvert is not installed: run tools/install_python.sh")
    return subprocess.run([exe, "--validate", "-i", str(path)], capture_output=True,
                          text=True, timeout=60)


def test_citation_file_is_valid_cff_1_2():
    r = validate(CFF)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "valid according to schema version 1.2.0" in r.stdout


def test_a_broken_copy_is_refused(tmp_path):
    text = CFF.read_text()
    lines = text.splitlines(keepends=True)
    # without the required top-level title
    no_title = tmp_path / "no_title.cff"
    no_title.write_text("".join(ln for ln in lines if not ln.startswith("title:")))
    assert len(no_title.read_text()) < len(text)
    assert validate(no_title).returncode != 0
    # with a key the schema does not know
    unknown = tmp_path / "unknown_key.cff"
    unknown.write_text(text.replace("cff-version: 1.2.0\n", "cff-version: 1.2.0\nlicence: GPL\n"))
    assert validate(unknown).returncode != 0


def test_citation_names_the_reference_paper_and_the_experiments():
    text = CFF.read_text()
    for words in ("A DEM-CFD coupling method in studying scour around a circular pile",
                  "10.1063/1.1512918", "Roulund", "Lachaussée", "GPL-3.0-or-later"):
        assert words in text
