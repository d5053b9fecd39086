#!/bin/sh
# tests/deps.sh - checks that the tools and libraries a make target needs are present; as root
# it installs the missing ones with apt-get, otherwise it prints the command that would.
#
#   sh tests/deps.sh NAME LOG NEED...
#
# NAME prefixes the messages (the make target), LOG receives apt-get's output. A NEED is one of
#   povray  povray-examples  libpng  openexr  freetype  libjpeg  giflib  clang  g++  chromium  python3.11  python3-venv
# (clang, g++ and python3 are $CLANG, $GXX and $PYTHON where set). python3-venv is needed
# only where $PYTHON lacks the metrics' reference packages (flip_evaluator, skimage, numpy),
# which then go into a venv. Exit status 0 when everything is there (in the end).
set -u
[ $# -ge 2 ] || { echo "usage: $0 NAME LOG NEED..." >&2; exit 2; }
name=$1; log=$2; shift 2
CLANG=${CLANG:-clang}; GXX=${GXX:-g++}; PYTHON=${PYTHON:-python3}

has() { command -v "$1" >/dev/null 2>&1; }
has_pc() { has pkg-config && pkg-config --exists "$1"; }

# sets missing (what is missing, as the messages name it) and pkgs (its Debian packages)
check() {
    missing=; pkgs=
    for need in "$@"; do
        case $need in
        povray) has povray || { missing="$missing povray"; pkgs="$pkgs povray"; } ;;
        povray-examples) dpkg -s povray-examples >/dev/null 2>&1 || { missing="$missing povray-examples"; pkgs="$pkgs povray-examples"; } ;;
        libpng) has_pc libpng || { missing="$missing libpng-dev"; pkgs="$pkgs pkg-config libpng-dev"; } ;;
        openexr) has_pc OpenEXR || { missing="$missing libopenexr-dev"; pkgs="$pkgs pkg-config libopenexr-dev"; } ;;
        freetype) has_pc freetype2 || { missing="$missing libfreetype-dev"; pkgs="$pkgs pkg-config libfreetype-dev"; } ;;
        libjpeg) has_pc libjpeg || { missing="$missing libjpeg-dev"; pkgs="$pkgs pkg-config libjpeg-dev"; } ;;
        giflib) printf '#include <gif_lib.h>\n' | "${CC:-cc}" -E - >/dev/null 2>&1 || { missing="$missing libgif-dev"; pkgs="$pkgs libgif-dev"; } ;;
        clang) has "$CLANG" || { missing="$missing clang"; pkgs="$pkgs clang"; } ;;
        g++) has "$GXX" || { missing="$missing g++"; pkgs="$pkgs g++"; } ;;
        chromium) has chromium || { missing="$missing chromium"; pkgs="$pkgs chromium"; } ;;
        python3.11) "$PYTHON" -c 'import tomllib' 2>/dev/null || { missing="$missing python3(3.11+)"; pkgs="$pkgs python3"; } ;;
        python3-venv)
            "$PYTHON" -c 'import flip_evaluator, skimage, numpy' 2>/dev/null ||
                "$PYTHON" -c 'import ensurepip' 2>/dev/null || { missing="$missing python3-venv"; pkgs="$pkgs python3-venv"; } ;;
        *) echo "$name: unknown need '$need'" >&2; exit 2 ;;
        esac
    done
    # each package once, in order
    pkgs=$(printf '%s\n' $pkgs | awk 'NF && !seen[$0]++' | tr '\n' ' ')
    pkgs=${pkgs% }
    [ -z "$missing" ]
}

check "$@" && exit 0
if [ "$(id -u)" != 0 ]; then
    echo "$name: missing:$missing"
    echo "$name: to install them, run as root:  apt-get install -y $pkgs"
    exit 1
fi
echo "  DEPS    missing:$missing; apt-get install -y $pkgs"
mkdir -p "$(dirname "$log")"
export DEBIAN_FRONTEND=noninteractive
# shellcheck disable=SC2086 # pkgs is a list
{ apt-get install -y $pkgs || { apt-get update && apt-get install -y $pkgs; }; } > "$log" 2>&1 ||
    { tail -n 20 "$log"; echo "$name: apt-get failed, see $log"; exit 1; }
check "$@" || { echo "$name: still missing after apt-get:$missing"; exit 1; }
