#!/usr/bin/env bash
# Install the Debian packages the project needs (idempotent).
# YADE 2023.02a and OpenFOAM v1912 come from Debian bookworm; the OpenFOAM
# headers come from the Debian source package (see tools/build_foam.sh).
set -euo pipefail

PKGS=(yade openfoam libopenmpi-dev openmpi-bin python3-mpi4py python3-numpy
      python3-pip python3-setuptools python3-venv build-essential flex bison dpkg-dev
      libscotch-dev libptscotch-dev zlib1g-dev libfftw3-dev libboost-system-dev
      util-linux)   # util-linux: setpriv, so a killed run takes its job along (scour/core/lifeline.py)

missing=()
for p in "${PKGS[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
        || missing+=("$p")
done

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo

# A deb-src entry for bookworm main, needed by `apt-get source openfoam`.
need_src=1
if grep -rqs "^Types:.*deb-src" /etc/apt/sources.list.d/ \
   || grep -qs "^deb-src .*bookworm" /etc/apt/sources.list; then
    need_src=0
fi
if [ "$need_src" -eq 1 ]; then
    echo "[install] adding a deb-src entry for bookworm main"
    $SUDO tee /etc/apt/sources.list.d/scour-deb-src.sources >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    missing+=(__update__)
fi

if [ "${#missing[@]}" -gt 0 ]; then
    echo "[install] apt-get install: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq
    pk=()
    for p in "${missing[@]}"; do [ "$p" = __update__ ] || pk+=("$p"); done
    [ "${#pk[@]}" -eq 0 ] || $SUDO apt-get install -y -qq --no-install-recommends "${pk[@]}"
else
    echo "[install] Debian packages present"
fi
