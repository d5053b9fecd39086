#!/usr/bin/env python3
"""samples_test.py - validate/harness/samples.py: its outcomes, its scan, its shards.

    python3 tests/samples_test.py [--rt build/rt] [--imgcmp build/imgcmp]

Checks the outcome of hand-made render records (each of the six, and rt's failures: a
signal, a timeout, another exit status, an exit without a message), the parse of rt's first
error, the scan for what is beyond Whitted (comments, strings and longer words do not count,
includes are followed), the jitter-free copy of a scene with jittered area lights, that the shards of a list are disjoint and cover it, and then runs
samples.py on a few sample scenes at 64x48 three ways, whole and as shards 1/2 and 2/2
merged: the merged results must equal the whole run's, timings aside, and --merge must
refuse a missing shard and a scene in two parts. Prints "samples_test: N checks, M failed".
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
sys.path.insert(0, os.path.join(ROOT, "validate", "harness"))
import samples  # noqa: E402

# one that renders and matches at 64x48, one rejected (an ovus: written here, as rt reads
# nearly every sample scene), one POV-Ray cannot parse (an animation with an ini file of its
# own), one beyond Whitted (rendered as an approximation): copied into a folder of their own
SCENES = "interior/atten1,unsupported/ovus,portfolio/__empty,interior/media/media1"
COPIED = ("interior/atten1.pov", "portfolio/__empty.pov", "portfolio/__empty.ini", "interior/media/media1.pov")
OVUS = ("#version 3.7;\ncamera { location -4*z look_at 0 }\nlight_source { <5, 5, -5> rgb 1 }\n"
        "ovus { 1, 0.5 pigment { rgb 1 } }\n")


def examples_folder(tmp):
    """The test's scenes in a folder laid out as the samples are."""
    real = samples.find_examples()
    ex = os.path.join(tmp, "examples")
    for rel in COPIED:
        os.makedirs(os.path.dirname(os.path.join(ex, rel)), exist_ok=True)
        shutil.copyfile(os.path.join(real, rel), os.path.join(ex, rel))
    os.makedirs(os.path.join(ex, "unsupported"), exist_ok=True)
    with open(os.path.join(ex, "unsupported", "ovus.pov"), "w") as f:
        f.write(OVUS)
    return ex
count = failed = 0


def check(what, cond):
    global count, failed
    count += 1
    if not cond:
        failed += 1
        print(f"FAIL {what}")


GATES = {"same_min_frac_within_half_step": 0.999, "same_max_frac_flip_above_half": 0.0}


def outcome(rt, pov=None, beyond=(), compare=None):
    rec = {"scene": "x/y", "beyond": list(beyond), "rt": rt,
           "pov": pov or {"returncode": 0, "image": True, "stderr": ""}}
    if compare:
        rec["compare"] = compare
    samples.classify(rec, GATES)
    return rec["outcome"]


def cmp(within, above):
    return {"frac_within_step": within, "flip_ldr": {"frac_above_half": above, "mean": 0.01}}


def unit_checks():
    ok = {"returncode": 0, "image": True, "stderr": "", "trace_s": 0.1}
    unsupported = {"returncode": 1, "image": False, "stderr": "rt: /a/b.pov:3:5: 'blob' is not supported by rt"}
    check("matches", outcome(ok, compare=cmp(1.0, 0.0)) == "matches")
    check("differs: share within a half step", outcome(ok, compare=cmp(0.99, 0.0)) == "differs")
    check("differs: FLIP > 0.5", outcome(ok, compare=cmp(1.0, 0.001)) == "differs")
    check("beyond: differs with radiosity in the scene",
          outcome(ok, compare=cmp(0.5, 0.1), beyond=["radiosity (a:1)"]) == "beyond")
    check("matches wins over a detected keyword", outcome(ok, compare=cmp(1.0, 0.0), beyond=["media (a:1)"]) == "matches")
    check("rejected", outcome(unsupported) == "rejected")
    approx = {**ok, "approximations": ["'media' (participating media)"]}
    check("approximation, never a match", outcome(approx, compare=cmp(1.0, 0.0)) == "approximation")
    check("approximation: differs", outcome(approx, compare=cmp(0.5, 0.1), beyond=["media (a:1)"]) == "approximation")
    deferred = {**unsupported, "stderr": "rt: /a.pov:9:5: 'B' cannot be used: its declaration at /s.inc:2:1 uses 'A', "
                "which cannot be used: its declaration at /s.inc:1:1 uses 'quadric', which is not supported by rt"}
    rec = {"scene": "x/y", "beyond": [], "rt": deferred, "pov": {"returncode": 0, "image": True, "stderr": ""}}
    samples.classify(rec, GATES)
    check("rejected: a deferred declaration names the innermost feature",
          rec["outcome"] == "rejected" and rec["rt_error"]["feature"] == "quadric")
    r = {"stderr": "rt: /a.pov:3:1: warning: approximation: 'media' (participating media, beyond a Whitted tracer) left out"}
    check("the approximation warning's pattern", [f"{m.group('what')} ({m.group('why')})" for m in samples.RT_APPROX.finditer(r["stderr"])]
          == ["'media' (participating media)"])
    check("beyond: rt names the construct",
          outcome({**unsupported, "stderr": "rt: /a.pov:1:1: 'photons' is not supported by rt"}) == "beyond")
    check("beyond: rejected, keyword in the scene", outcome(unsupported, beyond=["media (a:1)"]) == "beyond")
    check("rejected: another message", outcome({**unsupported, "stderr": "rt: /a.pov:2:1: expected a number"}) == "rejected")
    check("povray-failed", outcome(unsupported, pov={"returncode": 1, "image": False, "stderr": "Parse Error"}) == "povray-failed")
    check("povray-failed: timeout", outcome(ok, pov={"returncode": -9, "image": False, "timed_out": 5, "stderr": ""}) == "povray-failed")
    check("rt-failed: signal", outcome({"returncode": -11, "image": False, "stderr": ""}) == "rt-failed")
    check("rt-failed: timeout", outcome({"returncode": -9, "image": False, "stderr": "", "timed_out": 5}) == "rt-failed")
    check("rt-failed: exit status 134", outcome({"returncode": 134, "image": False, "stderr": ""}) == "rt-failed")
    check("rt-failed: exit status 2 (its command line)",
          outcome({"returncode": 2, "image": False, "stderr": "rt: +GF: option not supported"}) == "rt-failed")
    check("rt-failed: exit 1 without a message", outcome({"returncode": 1, "image": False, "stderr": "oops"}) == "rt-failed")
    check("rt-failed: exit 0 without an image", outcome({"returncode": 0, "image": False, "stderr": ""}) == "rt-failed")
    check("rt-failed even where POV-Ray failed",
          outcome({"returncode": -6, "image": False, "stderr": ""}, pov={"returncode": 1, "image": False, "stderr": ""}) == "rt-failed")
    loc, msg, feature = samples.rt_message(unsupported)
    check(f"rt_message: {loc} {feature}", loc == "/a/b.pov:3:5" and feature == "blob")
    loc, msg, feature = samples.rt_message({"stderr": "rt: /a.pov:2:1: warning: use the clock\nmore\n"
                                                      "rt: /b.inc:9:4: macro 'M' cannot be run: #macro is not supported by rt"})
    check(f"rt_message passes warnings over, names #macro: {loc} {feature}", loc == "/b.inc:9:4" and feature == "#macro")
    check("a warning alone is no error", samples.rt_message({"stderr": "rt: /a.pov:2:1: warning: x"}) == (None, None, None))

    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, "a.pov"), "w") as f:
            f.write('// radiosity in a comment\n/* photons /* nested */ media */\n#declare S = "media";\n'
                    'object { X no_radiosity }\n#include "b.inc"\n')
        with open(os.path.join(tmp, "b.inc"), "w") as f:
            f.write("\n\ninterior { media { scattering { 1, 1 } } }\n")
        found = samples.scan_beyond(os.path.join(tmp, "a.pov"), [])
        want = [f"media ({tmp}/b.inc:3)", f"media scattering ({tmp}/b.inc:3)"]
        check(f"scan_beyond: {found}", found == want)
        with open(os.path.join(tmp, "a.pov"), "w") as f:
            f.write("sphere { 0, 1 }\n")
        check("scan_beyond: nothing", samples.scan_beyond(os.path.join(tmp, "a.pov"), []) == [])
        check("no jitter, no copy", samples.without_jitter(os.path.join(tmp, "a.pov"), tmp) is None)
        with open(os.path.join(tmp, "a.pov"), "w") as f:
            f.write('// jitter\n#debug "jitter"\nlight_source { 0, 1 area_light x, y, 3, 3 jitter adaptive 1 }\n'
                    'global_settings { photons { count 10 jitter 0.4 } }\n')
        copy = samples.without_jitter(os.path.join(tmp, "a.pov"), os.path.join(tmp, "w"))
        check(f"the jitter-free copy keeps the name: {copy}", copy == os.path.join(tmp, "w", "nojitter", "a.pov"))
        with open(copy) as f:
            text = f.read()
        check(f"area-light jitter out, photons' jitter 0.4 kept: {text!r}",
              "3, 3  adaptive 1" in text and "jitter 0.4" in text and text.count("jitter") == 3)
        with open(os.path.join(tmp, "a.pov"), "w") as f:
            f.write('// area_light x, y, 3, 3 jitter\n#debug "jitter"\n')
        check("jitter in comments and strings only: no copy", samples.without_jitter(os.path.join(tmp, "a.pov"), tmp) is None)
        check("no ini file: no animation options", samples.animation_options(os.path.join(tmp, "a.pov")) == [])
        with open(os.path.join(tmp, "a.ini"), "w") as f:
            f.write("; Initial_Frame=9\nAntialias=On\n initial_frame = 2 ; the first\nFinal_Frame=\nFinal_Clock=4\n")
        anim = samples.animation_options(os.path.join(tmp, "a.pov"))
        check(f"the ini file's frames and clock, its first frame alone: {anim}",
              anim == ["+KFI2", "+KF4", "+SF2", "+EF2"])
        for name in ("o.exr", "o7.exr", "o07.exr", "p7.exr", "o7.png", "o.exr7"):
            open(os.path.join(tmp, name), "w").close()
        found = sorted(samples.frame_files(tmp, "o.exr"))
        check(f"an animation's frame files: {found}", found == ["o07.exr", "o7.exr"])

    names = [f"s{i:03d}" for i in range(23)]
    parts = [samples.shard_of(names, k, 4) for k in range(1, 5)]
    check("shards cover the list", sorted(sum(parts, [])) == names)
    check("shards are disjoint", len(set(sum(parts, []))) == len(names))
    check("shards differ by at most one", max(map(len, parts)) - min(map(len, parts)) <= 1)
    check("shard 1/1 is the list", samples.shard_of(names, 1, 1) == names)


def strip(rec):
    """A scene record without what depends on timing or on the run's own folders."""
    r = json.loads(json.dumps(rec))
    for who in ("pov", "rt"):
        for k in samples.TIMING_KEYS:
            r[who].pop(k, None)
        r[who].pop("stderr", None)      # POV-Ray's statistics hold times
    r.pop("speedup", None)
    r.pop("speed", None)                # the speed pass: its size follows POV-Ray's first time
    if "ladder" in r:
        r["ladder"] = {k: [p[1] for p in r["ladder"][k]] for k in ("curve_pov", "curve_rt")}
    return r


def run(args, what, should_fail=False):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "validate", "harness", "samples.py"), *args],
                       capture_output=True, text=True)
    if (p.returncode != 0) != should_fail:
        print(f"{what}: exit status {p.returncode}\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def end_to_end(rt, imgcmp):
    with tempfile.TemporaryDirectory() as tmp:
        common = ["--rt", rt, "--imgcmp", imgcmp, "--examples", examples_folder(tmp), "--only", SCENES,
                  "--size", "64x48", "--jobs", "2"]
        whole, a, b, merged = (os.path.join(tmp, n) for n in ("whole", "a", "b", "merged"))
        check("whole run", run(common + ["--out", whole, "--no-screenshot"], "whole").returncode == 0)
        check("shard 1/2", run(common + ["--out", a, "--shard", "1/2", "--no-screenshot"], "1/2").returncode == 0)
        check("shard 2/2", run(common + ["--out", b, "--shard", "2/2", "--no-screenshot"], "2/2").returncode == 0)
        check("merge", run(["--merge", a, b, "--out", merged], "merge").returncode == 0)
        try:
            with open(os.path.join(whole, "results.json")) as f:
                w = json.load(f)
            with open(os.path.join(merged, "results.json")) as f:
                m = json.load(f)
        except (OSError, ValueError) as e:
            check(f"results: {e}", False)
            return
        outcomes = {r["scene"]: r["outcome"] for r in w["scenes"]}
        print("samples_test: outcomes " + ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items())))
        check(f"outcomes {outcomes}", outcomes == {"interior/atten1": "matches", "unsupported/ovus": "rejected",
                                                   "portfolio/__empty": "povray-failed",
                                                   "interior/media/media1": "approximation"})
        check("atten1 has its error-against-time ladder",
              len(next(r for r in w["scenes"] if r["scene"] == "interior/atten1").get("ladder", {}).get("curve_rt", [])) == 5)
        ws = sorted((strip(r) for r in w["scenes"]), key=lambda r: r["scene"])
        ms = sorted((strip(r) for r in m["scenes"]), key=lambda r: r["scene"])
        check("merged scenes equal the whole run's, timings aside", ws == ms)
        for x, y in zip(ws, ms):
            if x != y:
                print(f"  differs: {x['scene']}: " + ", ".join(k for k in x if x.get(k) != y.get(k)))
        check("merged counts", m["meta"]["counts"] == w["meta"]["counts"])
        check("merged histogram", m["meta"]["histogram"] == w["meta"]["histogram"])
        for part in ("a", "b"):
            for f in ("results.json", "results.csv", "report.html"):
                check(f"{part}/{f} written", os.path.exists(os.path.join(tmp, part, f)))
        with open(os.path.join(merged, "results.csv")) as f:
            check("merged CSV: a header and one row a scene", len(f.read().strip().splitlines()) == 1 + len(outcomes))
        check("merged report shows every scene's images", all(
            os.path.exists(os.path.join(merged, "img", samples.scene_id(r["scene"]), p))
            for r in m["scenes"] for p in r["images"].values()))
        check("merge refuses a missing shard",
              run(["--merge", a, "--out", os.path.join(tmp, "bad1")], "merge 1 of 2", True).returncode != 0)
        check("merge refuses a scene in two parts",
              run(["--merge", whole, a, "--out", os.path.join(tmp, "bad2")], "merge twice", True).returncode != 0)


def main():
    rt, imgcmp = os.path.join(ROOT, "build", "rt"), os.path.join(ROOT, "build", "imgcmp")
    argv = sys.argv[1:]
    while argv:
        opt = argv.pop(0)
        if opt in ("--rt", "--imgcmp") and argv:
            rt, imgcmp = (argv.pop(0), imgcmp) if opt == "--rt" else (rt, argv.pop(0))
        else:
            raise SystemExit(__doc__)
    unit_checks()
    end_to_end(rt, imgcmp)
    print(f"samples_test: {count} checks, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
