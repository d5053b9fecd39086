#!/bin/sh
# tests/stability/run.sh - builds and runs rt's numerical-stability suite and prints one table.
#
#   sh tests/stability/run.sh [--quick] [--no-pov] [--no-variants] [OUT]
#
# Run from the repository root. OUT (default build/stability) receives the binaries, the
# raw rows of every run (*.rows) and the table (table.txt).
#
# Builds, each in double and in float (-DRT_FLOAT):
#   canonical  gcc -O2 -ffp-contract=off        the table, at full size; with POV-Ray (the
#                                               double build) unless --no-pov
#   O0         gcc -O0
#   native     gcc -O2 -march=native            (ISO C: no contraction; fma() inline)
#   fma        gcc -O2 -march=native -ffp-contract=fast   (FMA contraction)
#   clang      clang -O2 -march=native          (clang's default contraction: on)
#   asan       gcc -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all
# These five run the sweeps of 1e5 rays and more at a tenth (--medium) and must give every
# row the verdict the canonical build gives it at that size (run once more for them); their
# figures are compared too. --quick: smaller ray counts, the canonical builds only, no
# POV-Ray (what make test runs, in about a minute).
# Exit status 1 if any row failed, other than the float build's documented limitations
# (rows whose note starts with "float:").
set -u
quick=0; pov=1; variants=1; out=build/stability
for a in "$@"; do
    case $a in
    --quick) quick=1; variants=0; pov=0 ;;
    --no-pov) pov=0 ;;
    --no-variants) variants=0 ;;
    -*) echo "usage: $0 [--quick] [--no-pov] [--no-variants] [OUT]" >&2; exit 2 ;;
    *) out=$a ;;
    esac
done
GCC=${GCC:-gcc}; CLANG=${CLANG:-clang}
here=$(dirname "$0")
mkdir -p "$out" || exit 2
t0=$(date +%s)
if [ $pov = 1 ] && ! command -v povray >/dev/null 2>&1; then
    echo "stability: povray not found; running without the POV-Ray comparisons" >&2; pov=0
fi
args=""; [ $quick = 1 ] && args="--quick"

# build NAME CC FLAGS...: both precisions
build() {
    n=$1; cc=$2; shift 2
    sh "$here/build.sh" "$out/$n-double" "$cc" "$@" || return 1
    sh "$here/build.sh" "$out/$n-float" "$cc" -DRT_FLOAT "$@" || return 1
}
# run NAME BIN ARGS: both precisions side by side, rows to NAME-*.rows, the log to NAME-*.log;
# POV-Ray (--pov in ARGS) with the double build only
run() {
    n=$1; b=$2; shift 2
    for p in double float; do
        e=""
        for a in "$@"; do [ "$a" = --pov ] && [ $p = float ] || e="$e $a"; done
        ( ASAN_OPTIONS=detect_leaks=0 "./$out/$b-$p" $e > "$out/$n-$p.rows" 2> "$out/$n-$p.log";
          echo $? > "$out/$n-$p.rc" ) &
    done
    wait
    for p in double float; do
        rc=$(cat "$out/$n-$p.rc")
        if [ "$rc" != 0 ]; then
            printf 'ROW\t--\tthe %s %s run exited normally\t%s\tfail\texit status %s (see %s)\t0\t\n' \
                "$n" "$p" "$p" "$rc" "$out/$n-$p.log" >> "$out/$n-$p.rows"
        fi
    done
}

names="canonical"
build canonical "$GCC" -O2 -ffp-contract=off || exit 1
if [ $pov = 1 ]; then run canonical canonical $args --pov; else run canonical canonical $args; fi
if [ $variants = 1 ]; then
    # the other builds run the sweeps of 1e5 rays and more at a tenth, and are compared with
    # the canonical build at those sizes
    run medium canonical --medium && names="$names medium"
    build O0 "$GCC" -O0 && run O0 O0 --medium && names="$names O0"
    build native "$GCC" -O2 -march=native && run native native --medium && names="$names native"
    build fma "$GCC" -O2 -march=native -ffp-contract=fast && run fma fma --medium && names="$names fma"
    if command -v "$CLANG" >/dev/null 2>&1; then
        build clang "$CLANG" -O2 -march=native && run clang clang --medium && names="$names clang"
    fi
    build asan "$GCC" -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all && run asan asan --medium &&
        names="$names asan"
    # the fused multiply-adds the FMA builds really contain
    for n in fma clang; do
        [ -x "$out/$n-double" ] || continue
        c=$(objdump -d "$out/$n-double" 2>/dev/null | grep -c 'vfmadd\|vfmsub\|vfnmadd\|vfnmsub')
        echo "$n-double: $c FMA instructions" >> "$out/fma.txt"
    done
fi
t1=$(date +%s)
for n in $names; do
    for p in double float; do sed "s/^/$n\t/" "$out/$n-$p.rows"; done
done | awk -F '\t' -v seconds=$((t1 - t0)) -v fmafile="$out/fma.txt" -f "$here/table.awk" | tee "$out/table.txt"
rm -f "$out/fma.txt"
tail -n 1 "$out/table.txt" | grep -q '^[0-9]* passed, [0-9]* failed, [0-9]* known float-build limitations$' || exit 1
grep -q '^  unexpected failures: 0$' "$out/table.txt"
