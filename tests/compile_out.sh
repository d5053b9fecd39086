#!/bin/sh
# Compile-out test. An example built with the RT_NO_* macros of every feature it does not
# use must render bit-identical images from less object code (text + data of its .o); and
# rt.h must compile cleanly under each macro, and all of them at once.
#
#   tests/compile_out.sh [EXAMPLE:MACROS ...]   the examples given, then rt.h under each macro
#   tests/compile_out.sh --list                 the default cases' names, one a line
#   tests/compile_out.sh --case NAME            one of them (make runs them as separate jobs)
#
# Default cases: minray (spheres with refraction) and whitted (spheres and a plane); a case
# named header-M1+M2 compiles rt.h with -DM1 -DM2.
# Environment: EX_CC, EX_CFLAGS, EX_LIBS (as the Makefile builds the examples), OUT.
# Run from the repository root; exits nonzero if any case fails.

set -u
EX_CC=${EX_CC:-cc}
EX_CFLAGS=${EX_CFLAGS:-"-std=c99 -Wall -Wextra -pedantic -Werror -O2 -fopenmp -I. -Iexamples \
$(pkg-config --cflags OpenEXR libpng | sed 's/-I/-isystem /g')"}
EX_LIBS=${EX_LIBS:-"-lm $(pkg-config --libs libpng) -lOpenEXRCore-3_1"}
OUT=${OUT:-build/compile_out}

EXAMPLE_CASES="minray:-DRT_NO_TRIANGLES -DRT_NO_PLANES -DRT_NO_BVH -DRT_NO_USER_GEOMETRY
whitted:-DRT_NO_TRIANGLES -DRT_NO_BVH -DRT_NO_USER_GEOMETRY"
# rt.h under each RT_NO_* macro alone, with no primitive type at all, and with every macro at
# once
HEADER_CASES="RT_NO_TRIANGLES RT_NO_SPHERES RT_NO_PLANES RT_NO_REFRACTION RT_NO_BVH RT_NO_SIMD
RT_NO_USER_GEOMETRY RT_NO_IRID RT_NO_INSIDE_MATERIAL RT_NO_TRIANGLES+RT_NO_SPHERES+RT_NO_PLANES
RT_NO_TRIANGLES+RT_NO_SPHERES+RT_NO_PLANES+RT_NO_USER_GEOMETRY
RT_NO_TRIANGLES+RT_NO_SPHERES+RT_NO_PLANES+RT_NO_REFRACTION+RT_NO_BVH+RT_NO_SIMD+RT_NO_USER_GEOMETRY+RT_NO_IRID+RT_NO_INSIDE_MATERIAL"

# text + data of an object file
objsize() {
    size -B "$1" | awk 'NR == 2 { print $1 + $2 }'
}

# build NAME VARIANT MACROS: compile to .o, link that .o, run it into its own directory
build() {
    d=$OUT/$1/$2
    what=full
    [ "$2" = min ] && what=compiled-out
    rm -rf "$d" && mkdir -p "$d/out" || return 1
    # shellcheck disable=SC2086  # flags are word lists
    $EX_CC $EX_CFLAGS $3 -c "examples/$1.c" -o "$d/$1.o" &&
        $EX_CC $EX_CFLAGS "$d/$1.o" -o "$d/$1" $EX_LIBS || {
        echo "  FAIL    $1: the $what build did not compile"; return 1; }
    "./$d/$1" "$d/out" > "$d/log" 2>&1 || {
        echo "  FAIL    $1: the $what build exited with status $? (see $d/log)"; return 1; }
}

# example NAME:MACROS: the full and the compiled-out build of one example, compared
example() {
    case=$1
    name=${case%%:*}
    macros=${case#*:}
    [ "$macros" = "$case" ] && macros=
    echo "  compile-out $name: ${macros:-(no macros)}"
    if [ ! -f "examples/$name.c" ]; then
        echo "  FAIL    $name: examples/$name.c not found"; return 1
    fi
    build "$name" full "" && build "$name" min "$macros" || return 1

    # the images: every image the full build wrote, bit-identical in the compiled-out one
    full=$OUT/$name/full/out
    min=$OUT/$name/min/out
    images=0
    ok=1
    for f in "$full"/*.exr "$full"/*.pfm "$full"/*.png "$full"/*.ppm; do
        [ -f "$f" ] || continue
        images=$((images + 1))
        b=$(basename "$f")
        if ! cmp -s "$f" "$min/$b"; then
            echo "  FAIL    $name: $b differs between the full and the compiled-out build"
            ok=0
        fi
    done
    if [ $images -eq 0 ]; then
        echo "  FAIL    $name: the full build wrote no image (.exr, .pfm, .png, .ppm) to $full"
        ok=0
    elif [ $ok -eq 1 ]; then
        echo "          images bit-identical:" $(cd "$full" && ls | grep -E '\.(exr|pfm|png|ppm)$')
    fi

    # the object code
    sf=$(objsize "$OUT/$name/full/$name.o")
    sm=$(objsize "$OUT/$name/min/$name.o")
    if [ -n "$sf" ] && [ -n "$sm" ]; then
        echo "          object code (text+data): full $sf bytes, compiled out $sm bytes" \
             "($(awk -v a="$sf" -v b="$sm" 'BEGIN { printf "%+.1f%%", 100 * (b - a) / a }'))"
    fi
    if [ -z "$sf" ] || [ -z "$sm" ] || [ "$sm" -ge "$sf" ]; then
        echo "  FAIL    $name: the compiled-out object code is not smaller"
        ok=0
    fi
    [ $ok -eq 1 ] && echo "  PASS    compile-out $name"
}

# header M1+M2...: rt.h with -DM1 -DM2 ... must compile without a warning (-O2, where flow
# analysis warns)
header() {
    m=$(printf '%s' "$1" | tr + ' ')
    d=$OUT/header-$1
    mkdir -p "$d" && printf '#define RT_IMPLEMENTATION\n#include "rt.h"\n' > "$d/one.c" || return 1
    flags=$(for w in $m; do printf -- '-D%s ' "$w"; done)
    # shellcheck disable=SC2086  # flags are word lists
    if $EX_CC -std=c99 -Wall -Wextra -pedantic -Werror -O2 -I. $flags -c "$d/one.c" -o "$d/one.o"; then
        echo "  PASS    rt.h with $m"
    else
        echo "  FAIL    rt.h with $m: does not compile cleanly"; return 1
    fi
}

case ${1:-} in
--list)
    printf '%s\n' "$EXAMPLE_CASES" | sed 's/:.*//'
    for m in $HEADER_CASES; do echo "header-$m"; done
    exit 0 ;;
--case)
    [ $# -eq 2 ] || { echo "usage: $0 --case NAME" >&2; exit 2; }
    case $2 in
    header-*) header "${2#header-}"; exit $? ;;
    esac
    c=$(printf '%s\n' "$EXAMPLE_CASES" | grep "^$2:")
    [ -n "$c" ] || { echo "compile_out.sh: no case $2 (--list names them)" >&2; exit 2; }
    example "$c"; exit $? ;;
esac

failed=0
if [ $# -eq 0 ]; then
    while IFS= read -r c; do example "$c" || failed=1; done <<EOF
$EXAMPLE_CASES
EOF
else
    for c in "$@"; do example "$c" || failed=1; done
fi
for m in $HEADER_CASES; do header "$m" || failed=1; done
exit $failed
