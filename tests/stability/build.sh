#!/bin/sh
# tests/stability/build.sh OUT CC FLAGS... : builds the suite into OUT (run from the repository root)
out=$1; cc=$2; shift 2
img="$(pkg-config --cflags OpenEXR libpng 2>/dev/null | sed 's/-I/-isystem /g')"
libs="-pthread -lm $(pkg-config --libs libpng 2>/dev/null) -lOpenEXRCore-3_1"
mkdir -p "$(dirname "$out")"
# GCC 12's SLP vectorizer (-O2 and up) was seen to drop a double -> float rounding in the
# suite's own code (the inputs of a case no longer equal their references), so stab.c is
# built without it; rt.h itself (rt_impl.c, brute.c) gets exactly the flags under test.
extra=""
if $cc --version 2>/dev/null | head -n 1 | grep -qi 'gcc\|g++\|free software'; then extra="-fno-tree-slp-vectorize"; fi
set -e
$cc -std=c99 -Wall -Wextra -pedantic -Werror "$@" -I. -Iexamples -c tests/stability/rt_impl.c -o "$out-rt.o"
$cc -std=c99 -Wall -Wextra -pedantic -Werror "$@" -I. -c tests/stability/brute.c -o "$out-brute.o"
$cc -std=c99 -Wall -Wextra -pedantic -Werror "$@" $extra -I. -Iexamples $img -c tests/stability/stab.c -o "$out-stab.o"
$cc "$@" "$out-stab.o" "$out-rt.o" "$out-brute.o" -o "$out" $libs
rm -f "$out-rt.o" "$out-brute.o" "$out-stab.o"
