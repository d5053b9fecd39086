# table.awk - the stability suite's rows (run.sh: "variant TAB ROW TAB id TAB criterion TAB
# build TAB verdict TAB figure TAB bar TAB note") into one table, the cross-build comparison
# and the counts. The last line is "N passed, M failed, K known float-build limitations": the
# float rows that miss their bar where robustness.md says float cannot meet it (a note
# "float:") are counted apart from the failures.
function order(id,    l, n) {
    if (id == "--") return "Z99"
    l = substr(id, 1, 1); n = substr(id, 2) + 0
    return sprintf("%s%02d", l, n)
}
function border(b) { return b == "double" ? 1 : b == "float" ? 2 : 3 }
BEGIN { FS = "\t"; nrow = 0; nvar = 0 }
$2 == "TIME" { secs[$1 "/" $3] = $4; next }
$2 != "ROW" { next }
{
    v = $1; key = $3 "\t" $4 "\t" $5
    if (v == "canonical") {
        nrow++
        id[nrow] = $3; crit[nrow] = $4; build[nrow] = $5; verd[nrow] = $6; fig[nrow] = $7
        bar[nrow] = $8; note[nrow] = $9
        sortkey[nrow] = sprintf("%s %d %05d", order($3), border($5), nrow)
        ckey[key] = nrow
    } else if (v == "medium") {
        # the canonical build again at the variants' sizes: what they are compared with
        mv[key] = $6; mf[key] = $7; mnote[key] = $9
    } else {
        if (!(v in seen)) { seen[v] = 1; vars[++nvar] = v }
        vv[v, key] = $6; vf[v, key] = $7; vnote[v, key] = $9; vn[v]++
        vkeys[v, vn[v]] = key
    }
}
END {
    # sort the canonical rows (insertion sort: a few hundred rows)
    for (i = 1; i <= nrow; i++) idx[i] = i
    for (i = 2; i <= nrow; i++) {
        x = idx[i]; j = i - 1
        while (j >= 1 && sortkey[idx[j]] > sortkey[x]) { idx[j + 1] = idx[j]; j-- }
        idx[j + 1] = x
    }
    print "rt numerical-stability suite: the stiff and extreme cases A1-J4 of tests/stability"
    print "builds: double and float (-DRT_FLOAT), gcc -O2 -ffp-contract=off; povray: POV-Ray 3.7 on the same scene"
    print "result: pass / fail against the bar; info: measured, not a test of rt (POV-Ray where it is known to be off,"
    print "        or a float figure where float precision is not held to a bar)"
    print ""
    printf "%-4s %-7s %-6s %s\n", "case", "build", "result", "criterion: figure  [bar]"
    nnote = 0; npass = 0; nfail = 0; nlim = 0; nunexp = 0; last = ""
    for (k = 1; k <= nrow; k++) {
        i = idx[k]
        if (id[i] != last && last != "") print ""
        last = id[i]
        mark = ""
        if (note[i] != "") {
            if (!(note[i] in noteno)) { noteno[note[i]] = ++nnote; notes[nnote] = note[i] }
            mark = sprintf(" (%d)", noteno[note[i]])
        }
        r = verd[i]
        if (r == "pass") npass++
        else if (r == "fail") {
            nfail++
            if (build[i] == "float" && note[i] ~ /^float:/) nlim++
            else { nunexp++; unexp[nunexp] = id[i] " " build[i] ": " crit[i] }
        }
        printf "%-4s %-7s %-6s %s: %s  [%s]%s\n", id[i], build[i], r, crit[i], fig[i], bar[i], mark
    }
    if (nnote) {
        print ""
        print "notes"
        for (n = 1; n <= nnote; n++) printf "  (%d) %s\n", n, notes[n]
    }
    # the other builds against the canonical one
    if (nvar) {
        print ""
        print "the same rows in the other builds, at a tenth of the big sweeps (--medium), against the canonical build"
        print "at those sizes (verdicts must agree; figures are compared too)"
        if (fmafile != "") while ((getline line < fmafile) > 0) print "  " line
        for (a = 1; a <= nvar; a++) {
            v = vars[a]; same = 0; dverd = 0; dfig = 0; extra = 0; fl = 0; ex = ""; exf = ""
            for (k = 1; k <= vn[v]; k++) {
                key = vkeys[v, k]
                split(key, f, "\t")
                if (!(key in mv)) {
                    extra++
                    ex = ex sprintf("\n      %s %s: %s: %s (not in the canonical build)", f[1], f[3], f[2], vf[v, key])
                    continue
                }
                if (vv[v, key] != mv[key]) {
                    # a float row at float's own noise floor (a note "float:" in either build)
                    # may come out either way, and a row without data in one build (info) may
                    # pass in the other; they are listed, not counted
                    if ((f[3] == "float" && (mnote[key] ~ /^float:/ || vnote[v, key] ~ /^float:/)) ||
                        (vv[v, key] == "info" && mv[key] == "pass") || (vv[v, key] == "pass" && mv[key] == "info")) {
                        fl++
                        ex = ex sprintf("\n      %s %s: %s: %s %s, canonical %s %s (not counted)", f[1], f[3], f[2], vv[v, key], vf[v, key], mv[key], mf[key])
                    } else {
                        dverd++
                        ex = ex sprintf("\n      %s %s: %s: %s %s, canonical %s %s", f[1], f[3], f[2], vv[v, key], vf[v, key], mv[key], mf[key])
                    }
                } else same++
                if (vf[v, key] != mf[key]) {
                    dfig++
                    if (dfig <= 4) exf = exf sprintf("\n      %s %s: %s: %s (canonical %s)", f[1], f[3], f[2], vf[v, key], mf[key])
                }
            }
            ok = dverd == 0 && extra == 0 && vn[v] > 0
            if (ok) npass++; else { nfail++; nunexp++; unexp[nunexp] = "build " v ": verdicts differ from the canonical build" }
            printf "  %-8s %s: %d rows, %d verdicts as canonical, %d differ (and %d not counted: float's limit, or no data), %d extra; %d figures differ%s%s%s\n", v,
                ok ? "pass" : "FAIL", vn[v], same, dverd, fl, extra, dfig, ex, dfig ? (dfig > 4 ? sprintf("\n      (first 4 of %d figure differences)", dfig) : "") : "", exf
        }
    }
    print ""
    for (t in secs) tl = tl sprintf(" %s %s s;", t, secs[t])
    printf "time: %d s in all (%s )\n", seconds, tl
    printf "  float-build limitations (notes marked float:): %d\n", nlim
    printf "  unexpected failures: %d\n", nunexp
    for (n = 1; n <= nunexp; n++) printf "    %s\n", unexp[n]
    printf "%d passed, %d failed, %d known float-build limitations\n", npass, nunexp, nlim
}
