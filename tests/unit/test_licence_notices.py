"""Every source file of foam_coupling/, scour/, postproc/ and yade_scripts/ says its
licence, and LICENSE at the root is the GPL-3.0 text (issue 21).

The rule, by kind of file (git-tracked files only):

- .py and .sh: the first two lines (after a shebang, if any) are
      # SPDX-License-Identifier: GPL-3.0-or-later
      # Copyright (C) 2026 The scour project
- .C and .H of our own: within the first 5 lines the SPDX line, that copyright line
  and "This file is part of scour; see LICENSE.", and nothing longer: no OpenFOAM
  copyright and no full GPL boilerplate.
- .C and .H derived from OpenFOAM (DERIVED below; their history and content trace back
  to OpenFOAM v1912's icoFoam/pisoFoam): OpenFOAM's banner, the copyright of the file
  they derive from, a "Modified (C) 2026 The scour project" line, the GPL-3.0-or-later
  notice and the SPDX line, all before the end of the header box.
- Exempt: Make/files and Make/options (wmake's lists of sources and flags, no code;
  OpenFOAM ships its own without a notice), README.md, and the patch
  foam_coupling/pstream/colour1-split.patch (a diff of OpenFOAM's own files; its
  README says what it changes and under which licence).
Any other kind of file in those folders fails the test until the rule says what it
gets.
"""
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FOLDERS = ("foam_coupling", "scour", "postproc", "yade_scripts")
SPDX = "SPDX-License-Identifier: GPL-3.0-or-later"
COPYRIGHT = "Copyright (C) 2026 The scour project"
OURS_CXX = "This file is part of scour; see LICENSE."
MODIFIED = "Modified (C) 2026 The scour project"
BANNER = "OpenFOAM: The Open Source CFD Toolbox"
FOUNDATION = "Copyright (C) 2011-2017 OpenFOAM Foundation"
OPENCFD = "Copyright (C) 2019 OpenCFD Ltd."

# path -> the copyright lines of the OpenFOAM v1912 file(s) it derives from
# (icoFoam.C: 2011-2016 Foundation, 2019 OpenCFD; pisoFoam.C and its stage files:
# 2011-2017 Foundation)
DERIVED = {
    "foam_coupling/solvers/scourFoam/scourFoam.C": (FOUNDATION, OPENCFD),
    "foam_coupling/solvers/scourFluidFoam/scourFluidFoam.C": (FOUNDATION, OPENCFD),
    "foam_coupling/solvers/scourFoam/UEqn.H": (FOUNDATION,),
    "foam_coupling/solvers/scourFoam/pEqn.H": (FOUNDATION,),
    "foam_coupling/solvers/scourFoam/createFields.H": (FOUNDATION,),
    "foam_coupling/solvers/scourFluidFoam/UEqn.H": (FOUNDATION,),
    "foam_coupling/solvers/scourFluidFoam/pEqn.H": (FOUNDATION,),
    "foam_coupling/solvers/common/createFluidFields.H": (FOUNDATION,),
}
EXEMPT_NAMES = ("files", "options", "README.md")
EXEMPT_PATHS = ("foam_coupling/pstream/colour1-split.patch",)
CHECKED_SUFFIXES = (".py", ".sh", ".C", ".H")


def tracked_files() -> list:
    out = subprocess.run(["git", "ls-files", *FOLDERS], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.split()
    return sorted(out)


def exempt(rel: str) -> bool:
    p = Path(rel)
    return rel in EXEMPT_PATHS or (p.name in EXEMPT_NAMES and
                                   (p.name == "README.md" or p.parent.name == "Make"))


def header_box(lines: list) -> list:
    """A C++ file's lines up to the end of its first comment box (or its first 40)."""
    for i, ln in enumerate(lines[:40]):
        if ln.startswith("\\*---"):
            return lines[:i + 1]
    return lines[:40]


def notice_problem(rel: str, text: str):
    """Why the file's licence notice does not follow the rule, or None."""
    lines = text.splitlines()
    suffix = Path(rel).suffix
    if suffix in (".py", ".sh"):
        body = lines[1:] if lines and lines[0].startswith("#!") else lines
        if body[:2] != ["# " + SPDX, "# " + COPYRIGHT]:
            return f"first lines are not '# {SPDX}' and '# {COPYRIGHT}'"
        return None
    if rel in DERIVED:
        box = " ".join(" ".join(header_box(lines)).split())      # words, not line breaks
        wanted = (BANNER, *DERIVED[rel], MODIFIED, SPDX, "GNU General Public License",
                  "version 3", "any later version", "WITHOUT ANY WARRANTY")
        missing = [w for w in wanted if w not in box]
        return f"derived-file notice lacks {missing}" if missing else None
    head = "\n".join(lines[:5])
    missing = [w for w in (SPDX, COPYRIGHT, OURS_CXX) if w not in head]
    if missing:
        return f"first 5 lines lack {missing}"
    if "OpenFOAM Foundation" in text or "MERCHANTABILITY" in text:
        return ("carries OpenFOAM's copyright or the full GPL boilerplate: if it is derived "
                "from OpenFOAM, list it in DERIVED; if not, the short notice is enough")
    return None


def offenders(files, root: Path = ROOT) -> list:
    """(path, problem) for each file of `files` (paths relative to root) that breaks the rule."""
    out = []
    for rel in files:
        if exempt(rel):
            continue
        if Path(rel).suffix not in CHECKED_SUFFIXES:
            out.append((rel, "a kind of file the licence rule does not cover"))
            continue
        why = notice_problem(rel, (root / rel).read_text())
        if why:
            out.append((rel, why))
    return out


def test_every_source_file_carries_its_notice():
    files = tracked_files()
    assert len([f for f in files if f.endswith((".py", ".C", ".H"))]) > 100
    bad = offenders(files)
    assert not bad, "licence notice missing or wrong:\n" + "\n".join(
        f"  {p}: {why}" for p, why in bad)


def test_derived_list_names_real_files():
    missing = [p for p in DERIVED if not (ROOT / p).exists()]
    assert not missing


def test_a_file_without_the_line_is_named(tmp_path):
    # The checker itself fails on a file without the SPDX line, and on our short notice
    # in a file listed as derived from OpenFOAM; it passes the right notices.
    assert notice_problem("scour/x.py", '"""Doc."""\n') is not None
    assert notice_problem("scour/x.py", f"# {SPDX}\n# {COPYRIGHT}\n\"\"\"Doc.\"\"\"\n") is None
    assert notice_problem("foam_coupling/run.sh",
                          f"#!/usr/bin/env bash\n# {SPDX}\n# {COPYRIGHT}\necho\n") is None
    own = f"/*---\\\n    {SPDX}\n    {COPYRIGHT}\n    {OURS_CXX}\n---\n"
    assert notice_problem("foam_coupling/src/a.H", own) is None
    assert notice_problem("foam_coupling/src/a.H", own.replace(SPDX, "")) is not None
    old_gpl = own + "    WITHOUT ANY WARRANTY; without even the implied warranty of MERCHANTABILITY\n"
    assert notice_problem("foam_coupling/src/a.H", old_gpl) is not None
    assert notice_problem("foam_coupling/solvers/scourFoam/UEqn.H", own) is not None
    # ... and offenders() names the files on disk that lack it, and only those
    (tmp_path / "scour").mkdir()
    (tmp_path / "scour" / "bare.py").write_text('"""No notice."""\n')
    (tmp_path / "scour" / "good.py").write_text(f"# {SPDX}\n# {COPYRIGHT}\n")
    bad = offenders(["scour/bare.py", "scour/good.py"], root=tmp_path)
    assert [p for p, _ in bad] == ["scour/bare.py"]


def test_unknown_kinds_of_file_and_exemptions():
    assert exempt("foam_coupling/solvers/scourFoam/Make/files")
    assert exempt("foam_coupling/pstream/colour1-split.patch")
    assert not exempt("foam_coupling/solvers/scourFoam/files.H")
    assert offenders(["scour/data.json"]) == [
        ("scour/data.json", "a kind of file the licence rule does not cover")]


def test_the_pstream_patch_readme_says_its_licence():
    text = (ROOT / "foam_coupling" / "pstream" / "README.md").read_text()
    for words in ("GPL-3.0-or-later", "PstreamGlobals.H", "PstreamGlobals.C", "UPstream.C",
                  "derived work"):
        assert words in text


def test_licence_file_is_the_gpl3_text():
    text = (ROOT / "LICENSE").read_text()
    first = [ln.strip() for ln in text.splitlines()[:2]]
    assert first == ["GNU GENERAL PUBLIC LICENSE", "Version 3, 29 June 2007"]
    assert "END OF TERMS AND CONDITIONS" in text and "How to Apply These Terms" in text
    debian = Path("/usr/share/common-licenses/GPL-3")
    if debian.exists():
        assert text == debian.read_text()
    # the packaging metadata says the same licence
    assert "license = GPL-3.0-or-later" in (ROOT / "setup.cfg").read_text()

