#!/bin/sh
# tests/summary.sh - judges the results of the test runs and prints one table.
#
#   sh tests/summary.sh [--name NAME] [--compile-out RC] [--only-gcc "TESTS"] [--skip "CONFIGS" "TESTS"]
#                       DIR "CONFIGS" "TESTS" [RC...]
#
# Each test run left DIR/<config>/<test>.rc (its exit status) and .log (its output, which
# ends with "<prog>: N checks, M failed"). A run that did not build, exited nonzero or
# reported a failed check is a failure. --compile-out names the compile-out test's rc file;
# each further RC is another test's (its log beside it, named after its directory).
# --only-gcc names the tests that run in the gcc configuration alone (those of build/rt);
# --skip, the configurations in which TESTS do not run (those of the scene reader, in the
# configurations that vary rt.h alone).
# NAME heads the last line (default "make test"). Exit status 1 if anything failed.
set -u
name="make test"; co=; only_gcc=; skip=
while [ $# -gt 0 ]; do
    case $1 in
    --name) name=$2; shift 2 ;;
    --compile-out) co=$2; shift 2 ;;
    --only-gcc) only_gcc=$2; shift 2 ;;
    --skip) for c in $2; do for t in $3; do skip="$skip $c:$t"; done; done; shift 3 ;;
    *) break ;;
    esac
done
[ $# -ge 3 ] || { echo "usage: $0 [--name NAME] [--compile-out RC] [--only-gcc TESTS] [--skip CONFIGS TESTS] DIR CONFIGS TESTS [RC...]" >&2; exit 2; }
dir=$1; configs=$2; tests=$3; shift 3
others=$*    # the loop below reuses the positional parameters

fail=0; failed=; total_t=0; total_c=0; total_f=0; nconf=0
echo; echo "  config      tests  failed   checks   passed   failed"
for c in $configs; do
    nconf=$((nconf + 1)); n=0; bad=0; checks=0; cfail=0
    for t in $tests; do
        if [ "$c" != gcc ]; then
            case " $only_gcc " in *" $t "*) continue ;; esac
        fi
        case "$skip " in *" $c:$t "*) continue ;; esac
        n=$((n + 1)); r=$dir/$c/$t
        rc=$(cat "$r.rc" 2>/dev/null || echo none)
        # shellcheck disable=SC2046 # two numbers, or none
        set -- $(sed -n 's/.*: \([0-9][0-9]*\) checks, \([0-9][0-9]*\) failed.*/\1 \2/p' "$r.log" 2>/dev/null | tail -n 1)
        if [ $# -eq 2 ]; then checks=$((checks + $1)); cfail=$((cfail + $2)); fi
        if [ "$rc" != 0 ] || [ $# -ne 2 ] || [ "$2" != 0 ]; then
            bad=$((bad + 1))
            if [ "$rc" = none ]; then why="did not build"
            elif [ $# -ne 2 ]; then why="exit status $rc, no summary line"
            else why="exit status $rc, $2 of $1 checks failed"; fi
            failed="$failed
    $c/$t: $why"
        fi
    done
    printf '  %-10s %6d %7d %8d %8d %8d\n' "$c" $n $bad $checks $((checks - cfail)) $cfail
    total_t=$((total_t + n)); total_c=$((total_c + checks)); total_f=$((total_f + cfail))
    [ $bad -eq 0 ] || fail=1
done
if [ -n "$co" ]; then
    if [ "$(cat "$co" 2>/dev/null || echo none)" = 0 ]; then echo "  compile-out test: passed"
    else echo "  compile-out test: FAILED (see $(dirname "$co")/log)"; fail=1; fi
fi
for v in $others; do
    d=$(dirname "$v"); r=$(cat "$v" 2>/dev/null || echo none)
    if [ "$r" = 0 ]; then echo "  $(basename "$d"): passed"
    elif [ "$r" = none ]; then echo "  $(basename "$d"): FAILED (did not run, see above)"; fail=1
    else echo "  $(basename "$d"): FAILED (see $d/log)"; fail=1; fi
done
if [ $total_t -eq 0 ]; then echo "  no tests found (tests/test_*.c)"; fail=1; fi
[ -z "$failed" ] || echo "  failed:$failed"
if [ $fail -ne 0 ]; then
    echo "$name: FAILED ($total_t test runs in $nconf configurations, $total_c checks, $total_f failed)"
    exit 1
fi
echo "$name: passed ($total_t test runs in $nconf configurations, $total_c checks, all passed)"
