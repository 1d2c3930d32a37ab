#!/usr/bin/env bash
# Build an OpenFOAM v1912 development environment on top of Debian's binary
# packages (which ship no headers and no wmake tools), then build our apps.
#
#   tools/build_foam.sh            full (idempotent) build; done steps are skipped
#   tools/build_foam.sh solvers    only (re)build our code: the libraries
#                                  foam_coupling/src/*/, then the solvers
#                                  foam_coupling/solvers/*/ and the utilities
#                                  foam_coupling/applications/*/
#
# Everything lands in <repo>/build/ (git-ignored):
#   build/src/OpenFOAM-v1912/   `apt-get source openfoam` (cached) + lnInclude dirs
#   build/wmake/                copy of the source's wmake (tools, rules), with
#                               objects of out-of-tree code sent to build/obj/
#   build/foam_env.sh           source this to use wmake against /usr/lib
#   build/pstream-split/        libPstream.so with foam_coupling/pstream/colour1-split.patch
#   build/bin/, build/lib/      FOAM_USER_APPBIN / FOAM_USER_LIBBIN (libyadeCoupling.so)
#   build/obj/                  object files (mirrors the absolute source path)
# The one thing written next to the sources: a library's lnInclude/ (links to
# its headers, as wmake makes for every OpenFOAM library; git-ignored).
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)"
BUILD="$REPO/build"
SRC="$BUILD/src/OpenFOAM-v1912"        # WM_PROJECT_DIR
ENVFILE="$BUILD/foam_env.sh"
PATCH="$REPO/foam_coupling/pstream/colour1-split.patch"
PSTREAM_OUT="$BUILD/pstream-split"
NPROCS="$(nproc 2>/dev/null || echo 2)"

log()  { echo "[build] $*"; }
die()  { echo "[build] ERROR: $*" >&2; exit 1; }
now()  { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN{printf "%.1fs", b-a}'; }

mode="${1:-all}"
case "$mode" in
    all|solvers) ;;
    -h|--help|help) sed -n '2,21p' "$0"; exit 0 ;;
    *) die "unknown argument '$mode' (use: solvers)" ;;
esac

# ---------------------------------------------------------------------------
# 1. OpenFOAM v1912 source (Debian source package), cached in build/src/
# ---------------------------------------------------------------------------
get_source() {
    if [ -f "$SRC/.unpacked" ]; then
        log "source: cached ($SRC)"
        return
    fi
    local t; t=$(now)
    mkdir -p "$BUILD/src"
    (
        cd "$BUILD/src"
        if ! ls openfoam_*.dsc >/dev/null 2>&1; then
            # Match the source version of the installed binary package.
            local ver
            ver="$(dpkg-query -W -f='${source:Version}' openfoam 2>/dev/null || true)"
            log "source: apt-get source openfoam${ver:+=$ver} (download only)"
            apt-get source -qq --download-only "openfoam${ver:+=$ver}" > apt-get.log 2>&1 \
                || apt-get source -qq --download-only openfoam >> apt-get.log 2>&1 \
                || { cat apt-get.log >&2
                     die "apt-get source openfoam failed (deb-src entry? run tools/install_system.sh)"; }
        else
            log "source: using cached download in build/src/"
        fi
        log "source: unpacking"
        rm -rf OpenFOAM-v1912.tmp
        dpkg-source --no-check -x "$(ls openfoam_*.dsc | head -1)" OpenFOAM-v1912.tmp >/dev/null
        rm -rf OpenFOAM-v1912
        mv OpenFOAM-v1912.tmp OpenFOAM-v1912
        touch OpenFOAM-v1912/.unpacked
    )
    log "source: done ($(since "$t"))"
}

# ---------------------------------------------------------------------------
# 2a. wmake: a copy of the source's wmake in build/wmake (the source stays
#     pristine). Two edits to the copy:
#       - WMAKE_BIN (wmkdepend, lemon, wmkdep) lives in build/wmake/platforms
#       - code outside WM_PROJECT_DIR puts its objects under $WM_OBJECTS_ROOT
#         instead of <app>/Make/<WM_OPTIONS>, so building in the repo writes
#         nothing next to the sources.
# ---------------------------------------------------------------------------
setup_wmake() {
    local stamp="$BUILD/wmake/.adapted" tag="objects-root+wmake-bin v2"
    if [ "$(cat "$stamp" 2>/dev/null)" = "$tag" ]; then
        log "wmake: cached ($BUILD/wmake)"
        return
    fi
    rm -rf "$BUILD/wmake"
    cp -a "$SRC/wmake" "$BUILD/wmake"

    sed -i 's#^WMAKE_BIN *=.*#WMAKE_BIN       = $(WM_DIR)/platforms/$(WM_ARCH)$(WM_COMPILER)#' \
        "$BUILD/wmake/rules/General/general"

    local f
    for f in wmake wclean; do
        awk '
            { print }
            /^ *objectsDir=\$MakeDir\/\$WM_OPTIONS$/ { armed=1 }
            armed && /^ *esac$/ {
                print "# [build_foam.sh] objects of out-of-tree code go to $WM_OBJECTS_ROOT"
                print "if [ -n \"$WM_OBJECTS_ROOT\" ] && [ \"$objectsDir\" = \"$MakeDir/$WM_OPTIONS\" ]"
                print "then"
                print "    objectsDir=\"$WM_OBJECTS_ROOT$(pwd -P)\""
                print "fi"
                armed=0; done=1
            }
            END { if (!done) exit 3 }
        ' "$SRC/wmake/$f" > "$BUILD/wmake/$f" || die "could not patch wmake/$f"
        grep -q WM_OBJECTS_ROOT "$BUILD/wmake/$f" || die "wmake/$f patch missing"
    done

    awk '
        { print }
        /objectsDir=\$appDir\/Make\/\$\{WM_OPTIONS\}/ {
            print "        [ -z \"$WM_OBJECTS_ROOT\" ] || objectsDir=\"$WM_OBJECTS_ROOT$absdir$(echo $path | sed s%$absdir%% )\""
            done=1
        }
        END { if (!done) exit 3 }
    ' "$SRC/wmake/scripts/wmakeFunctions" > "$BUILD/wmake/scripts/wmakeFunctions" \
        || die "could not patch wmake/scripts/wmakeFunctions"

    grep -q 'platforms/$(WM_ARCH)' "$BUILD/wmake/rules/General/general" || die "WMAKE_BIN patch missing"
    echo "$tag" > "$stamp"
    log "wmake: copied and adapted -> $BUILD/wmake"
}

# ---------------------------------------------------------------------------
# 2b. Environment file
# ---------------------------------------------------------------------------
write_env() {
    mkdir -p "$BUILD/bin" "$BUILD/lib" "$BUILD/obj"
    local tmp="$ENVFILE.tmp"
    sed -e "s#@BUILD@#$BUILD#g" -e "s#@NPROCS@#$NPROCS#g" > "$tmp" <<'ENVEOF'
# Generated by tools/build_foam.sh - do not edit.  Usage (bash):
#     source build/foam_env.sh
# OpenFOAM v1912 from Debian (binaries /usr/bin, libraries /usr/lib) plus the
# unpacked Debian source in build/ for headers, wmake rules and wmake tools.

_foam_env_flags="$-"         # OpenFOAM's scripts are not 'set -eu' clean
set +eu

# Debian's etc/bashrc sets the WM_* build options.  The rest of its setup
# fails (Debian ships no bin/foamEtcFile), hence the silenced output; all
# variables that matter are set explicitly below.
. /usr/share/openfoam/etc/bashrc >/dev/null 2>&1

_foam_build="@BUILD@"
if [ -n "${BASH_SOURCE[0]:-}" ] && [ -f "${BASH_SOURCE[0]}" ]; then
    _foam_build="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
fi

export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
export FOAM_API=1912
export WM_PROJECT_DIR="$_foam_build/src/OpenFOAM-v1912"
export WM_PROJECT_USER_DIR="$_foam_build/user"
export WM_THIRD_PARTY_DIR="$WM_PROJECT_DIR/ThirdParty"
export WM_DIR="$_foam_build/wmake"
export WM_ARCH=linux64
export WM_COMPILER=Gcc
export WM_COMPILER_TYPE=system
export WM_COMPILER_LIB_ARCH=64
export WM_PRECISION_OPTION=DP
export WM_LABEL_SIZE=32
export WM_LABEL_OPTION=Int32
export WM_COMPILE_OPTION=Opt
export WM_MPLIB=SYSTEMOPENMPI
export WM_OSTYPE=POSIX
export WM_OPTIONS=linux64GccDPInt32Opt
export WM_NCOMPPROCS="${WM_NCOMPPROCS:-@NPROCS@}"
# Objects of code outside WM_PROJECT_DIR go here (see build/wmake/wmake),
# never into <app>/Make/linux64GccDPInt32Opt.
export WM_OBJECTS_ROOT="$_foam_build/obj"

export FOAM_SRC="$WM_PROJECT_DIR/src"
export FOAM_ETC="$WM_PROJECT_DIR/etc"
export FOAM_APP="$WM_PROJECT_DIR/applications"
export FOAM_SOLVERS="$FOAM_APP/solvers"
export FOAM_UTILITIES="$FOAM_APP/utilities"
export FOAM_TUTORIALS="$WM_PROJECT_DIR/tutorials"
export FOAM_APPBIN=/usr/bin
export FOAM_LIBBIN=/usr/lib
export FOAM_EXT_LIBBIN=/usr/lib
export FOAM_SITE_APPBIN="$_foam_build/bin"
export FOAM_SITE_LIBBIN="$_foam_build/lib"
export FOAM_USER_APPBIN="$_foam_build/bin"
export FOAM_USER_LIBBIN="$_foam_build/lib"
export FOAM_RUN="$_foam_build/run"
export FOAM_MPI=openmpi-system
unset FOAM_SETTINGS FOAM_CONFIG_ETC

# System OpenMPI.  Make/options is run through cpp, which turns the token
# 'linux' into '1': never write .../x86_64-linux-gnu/... there literally,
# use these make variables instead: $(MPI_ARCH_INC) / $(MPI_ARCH_LIBS).
export MPI_ARCH_PATH=/usr/lib/x86_64-linux-gnu/openmpi
export MPI_ARCH_INC="-DOMPI_SKIP_MPICXX -DMPICH_SKIP_MPICXX -I$MPI_ARCH_PATH/include"
export MPI_ARCH_LIBS="-l:libmpi.so.40"

# Patched libPstream (colour-1 split of MPI_COMM_WORLD).  NOT put on
# LD_LIBRARY_PATH here: prepend it only for the OpenFOAM ranks, e.g.
#   mpiexec ... -x LD_LIBRARY_PATH=$FOAM_PSTREAM_SPLIT:$LD_LIBRARY_PATH scourFoam -parallel
export FOAM_PSTREAM_SPLIT="$_foam_build/pstream-split"

_foam_path() {  # first|last VAR DIR : put DIR first/last in VAR, only once
    local cur
    eval "cur=\${$2:-}"
    cur=":$cur:"; cur="${cur//:$3:/:}"; cur="${cur#:}"; cur="${cur%:}"
    if [ "$1" = first ]; then
        eval "export $2=\"\$3\${cur:+:\$cur}\""
    else
        eval "export $2=\"\${cur:+\$cur:}\$3\""
    fi
}
_foam_path last  PATH "$WM_PROJECT_DIR/bin"     # foamEtcFile, foamCleanTutorials, ...
_foam_path first PATH "$WM_DIR"                 # wmake, wclean, wmakeLnInclude
_foam_path first PATH "$FOAM_USER_APPBIN"       # our applications
_foam_path first LD_LIBRARY_PATH "$FOAM_USER_LIBBIN"
unset -f _foam_path
unset _foam_build

case "$_foam_env_flags" in *e*) set -e ;; esac
case "$_foam_env_flags" in *u*) set -u ;; esac
unset _foam_env_flags
ENVEOF
    if [ -f "$ENVFILE" ] && cmp -s "$tmp" "$ENVFILE"; then
        rm -f "$tmp"
        log "env: up to date ($ENVFILE)"
    else
        mv "$tmp" "$ENVFILE"
        log "env: written ($ENVFILE)"
    fi
}

load_env() {
    set +u
    # shellcheck disable=SC1090
    . "$ENVFILE"
    set -u
}

# ---------------------------------------------------------------------------
# 2c. wmake tool binaries (wmkdepend, wmkdep, lemon)
# ---------------------------------------------------------------------------
build_tools() {
    local bin="$WM_DIR/platforms/$WM_ARCH$WM_COMPILER"
    if [ -x "$bin/wmkdepend" ] && [ -x "$bin/wmkdep" ] && [ -x "$bin/lemon" ]; then
        log "tools: cached ($bin)"
        return
    fi
    local t; t=$(now)
    log "tools: building wmkdepend, wmkdep, lemon"
    ( cd "$WM_DIR/src" && make -s all old WMAKE_BIN="$bin" >/dev/null ) \
        || die "building wmake tools failed"
    log "tools: done ($(since "$t")) -> $bin"
}

# ---------------------------------------------------------------------------
# 2d. lnInclude directories for every library of src/ (a superset of what
#     the solvers need: OpenFOAM, OSspecific/POSIX, finiteVolume, meshTools,
#     fileFormats, surfMesh, sampling, fvOptions, TurbulenceModels/*,
#     transportModels/*, dynamicMesh, lagrangian, ...). Links only, fast.
# ---------------------------------------------------------------------------
make_lninclude() {
    local stamp="$SRC/.lnInclude-done"
    if [ -f "$stamp" ]; then
        log "lnInclude: cached"
        return
    fi
    local t; t=$(now)
    log "lnInclude: linking headers of all libraries in src/ (-j$NPROCS)"
    ( cd "$SRC" && wmakeLnIncludeAll -u -j"$NPROCS" src ) > "$BUILD/lnInclude.log" 2>&1 \
        || die "wmakeLnIncludeAll failed (see build/lnInclude.log)"
    local d
    for d in OpenFOAM OSspecific/POSIX finiteVolume meshTools fileFormats surfMesh \
             sampling fvOptions TurbulenceModels/turbulenceModels \
             TurbulenceModels/incompressible transportModels/incompressible; do
        [ -f "$SRC/src/$d/lnInclude/$(ls "$SRC/src/$d/lnInclude" | head -1)" ] \
            || die "lnInclude missing for src/$d"
    done
    touch "$stamp"
    log "lnInclude: done ($(since "$t"))"
}

# ---------------------------------------------------------------------------
# 3. Patched libPstream -> build/pstream-split/libPstream.so
#    Built from a fresh copy of src/Pstream/mpi with our patch applied.
# ---------------------------------------------------------------------------
build_pstream() {
    [ -f "$PATCH" ] || die "missing $PATCH"
    local sum stamp="$PSTREAM_OUT/.patch.sha256"
    sum="$(sha256sum "$PATCH" | cut -d' ' -f1)"
    if [ -f "$PSTREAM_OUT/libPstream.so" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$sum" ]; then
        log "pstream: cached ($PSTREAM_OUT/libPstream.so)"
        return
    fi
    local t; t=$(now)
    local work="$BUILD/pstream-src/mpi"
    rm -rf "$BUILD/pstream-src" "$WM_OBJECTS_ROOT$BUILD/pstream-src"
    mkdir -p "$BUILD/pstream-src"
    cp -a "$SRC/src/Pstream/mpi" "$work"
    log "pstream: applying $(basename "$PATCH") to a copy of src/Pstream/mpi"
    patch -s -p1 --no-backup-if-mismatch -d "$work" < "$PATCH" || die "patch failed"
    # Make/files says LIB = $(FOAM_LIBBIN)/$(FOAM_MPI)/libPstream: redirect it.
    # MPI: link the runtime soname explicitly (no need for the dev symlink).
    sed -i 's#^LIB_LIBS *=.*#LIB_LIBS = $(MPI_ARCH_LIBS)#' "$work/Make/options"
    log "pstream: compiling"
    mkdir -p "$PSTREAM_OUT"
    ( cd "$work" && FOAM_LIBBIN="$BUILD" FOAM_MPI="$(basename "$PSTREAM_OUT")" \
        wmake -s -j"$NPROCS" libso ) > "$BUILD/pstream-build.log" 2>&1 \
        || { tail -30 "$BUILD/pstream-build.log" >&2; die "libPstream build failed (see build/pstream-build.log)"; }
    [ -f "$PSTREAM_OUT/libPstream.so" ] || die "libPstream.so not produced"
    nm -D --defined-only "$PSTREAM_OUT/libPstream.so" | grep -q MPI_COMM_FOAM \
        || die "patched symbol MPI_COMM_FOAM not found in libPstream.so"
    echo "$sum" > "$stamp"
    log "pstream: done ($(since "$t"))"
}

# ---------------------------------------------------------------------------
# 4. Our code, each a folder with Make/files + Make/options:
#    libraries foam_coupling/src/*/ first (libyadeCoupling), then what links
#    them, the solvers foam_coupling/solvers/*/ and the utilities
#    foam_coupling/applications/*/. wmake is incremental: a rerun is quick.
# ---------------------------------------------------------------------------
_wmake_in() {  # DIR TARGET LOG (the caller sends the output to LOG)
    # a library's lnInclude/ is made once by wmake: link headers added since
    if [ "$2" = libso ] && [ -d "$1/lnInclude" ]; then
        ( cd "$1" && wmakeLnInclude -u . )
    fi
    ( cd "$1" && FOAM_APPBIN="$FOAM_USER_APPBIN" wmake -j"$NPROCS" $2 ) && return
    # A header the sources no longer include (a renamed or removed stage file)
    # stays in wmake's .dep files: "No rule to make target". Start that
    # folder's objects afresh, once.
    grep -q "No rule to make target" "$3" || return 1
    echo "[build] stale dependencies: wclean $1 and again"
    ( cd "$1" && wclean ) && ( cd "$1" && FOAM_APPBIN="$FOAM_USER_APPBIN" wmake -j"$NPROCS" $2 )
}

# wmake_each KIND TARGET DIR...: wmake TARGET in each DIR that has a Make/
wmake_each() {
    local kind=$1 target=$2 d name failed=()
    shift 2
    for d in "$@"; do
        [ -f "$d/Make/files" ] && [ -f "$d/Make/options" ] || continue
        name="$(basename "$d")"
        local t; t=$(now)
        log "$kind: wmake${target:+ $target} $name"
        # FOAM_APPBIN is /usr/bin: never let an EXE = $(FOAM_APPBIN)/... land
        # there (our libraries say LIB = $(FOAM_USER_LIBBIN)/...)
        local logfile="$BUILD/$kind-$name.log"
        if _wmake_in "$d" "$target" "$logfile" > "$logfile" 2>&1; then
            log "$kind: $name ok ($(since "$t")) log: build/$kind-$name.log"
        else
            tail -40 "$BUILD/$kind-$name.log" >&2
            log "$kind: $name FAILED (see build/$kind-$name.log)"
            failed+=("$name")
        fi
    done
    [ "${#failed[@]}" -eq 0 ] || die "failed to build: ${failed[*]}"
}

build_ours() {
    local src="$REPO/foam_coupling"
    wmake_each library libso "$src"/src/*/
    wmake_each solver "" "$src"/solvers/*/
    wmake_each utility "" "$src"/applications/*/
    [ -x "$FOAM_USER_APPBIN/scourFoam" ] || die "scourFoam was not built"
}

summary() {
    log "env:         source $ENVFILE"
    local f
    for f in "$BUILD"/bin/* "$BUILD"/lib/*.so; do
        [ -f "$f" ] && log "built:       $f"
    done
    [ -n "$(ls "$BUILD/bin" 2>/dev/null)" ] || log "built:       (nothing yet) $BUILD/bin/"
    log "pstream:     $PSTREAM_OUT/libPstream.so (fluid ranks: -x LD_LIBRARY_PATH=$PSTREAM_OUT:\$LD_LIBRARY_PATH)"
}

T0=$(now)
if [ "$mode" = solvers ]; then
    [ -f "$ENVFILE" ] && [ -f "$SRC/.lnInclude-done" ] \
        || die "no environment yet: run tools/build_foam.sh once without arguments"
    write_env
    load_env
    build_ours
else
    command -v dpkg-source >/dev/null || die "dpkg-source missing (install dpkg-dev)"
    [ -d /usr/share/openfoam/etc ] || die "Debian openfoam not installed (tools/install_system.sh)"
    get_source
    setup_wmake
    write_env
    load_env
    build_tools
    make_lninclude
    build_pstream
    build_ours
fi
summary
log "total $(since "$T0")"
