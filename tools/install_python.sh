#!/usr/bin/env bash
# Python dependencies for Debian's /usr/bin/python3 (the interpreter YADE runs on).
# numpy and mpi4py come from Debian (they must match YADE's build); the rest from PyPI.
set -euo pipefail
PY=/usr/bin/python3
need=()
# cffconvert: validates CITATION.cff against the CFF schema (tests/unit/test_citation.py).
# hypothesis: generates the bad inputs of tests/unit/test_bad_input_fuzz.py.
for mod in PyFoam:PyFoam pyvista:pyvista pytest:pytest matplotlib:matplotlib cffconvert:cffconvert \
           hypothesis:hypothesis; do
    imp=${mod%%:*}; pkg=${mod##*:}
    "$PY" -c "import $imp" 2>/dev/null || need+=("$pkg")
done
if [ "${#need[@]}" -gt 0 ]; then
    echo "[install] pip install for $PY: ${need[*]}"
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO "$PY" -m pip install --quiet --break-system-packages \
        --root-user-action=ignore "${need[@]}"
else
    echo "[install] Python packages present"
fi

# The `scour` command (editable: it runs this checkout's code).
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
# Checked from / so that the current directory's scour/ does not answer for it.
if ! (cd / && "$PY" -c "import scour, os, sys; sys.exit(os.path.dirname(os.path.realpath(scour.__file__)) != '$ROOT/scour')") 2>/dev/null \
   || ! command -v scour >/dev/null; then
    echo "[install] pip install -e $ROOT (the scour command)"
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
    (cd /tmp && $SUDO "$PY" -m pip install --quiet --break-system-packages --root-user-action=ignore \
        --no-build-isolation --no-deps -e "$ROOT")
fi
