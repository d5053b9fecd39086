#!/usr/bin/env python3
"""harness_test.py - the parts of validate/harness/harness.py that decide pass or fail.

    python3 tests/harness_test.py

Checks the thresholds file (the checked-in one loads; an override without a reason is
refused), the gates (a record over each limit fails, naming the metric; one inside them
passes), the error-against-time readings, and the PNG reader of the screenshot test on
rows written with each of PNG's five filters. Prints "harness_test: N checks, M failed".
"""
import os
import struct
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validate", "harness"))
import harness  # noqa: E402

count = failed = 0


def check(what, cond):
    global count, failed
    count += 1
    if not cond:
        failed += 1
        print(f"FAIL {what}")


def near(what, got, expected, tol):
    check(f"{what}: got {got}, expected {expected}", got is not None and abs(got - expected) <= tol)


def record(same_within=1.0, same_above=0.0, conv=0.01, floor=0.02, lum=0.1, conv_above=0.0):
    return {"errors": [], "derived": {
        "same_min_frac_within_half_step": same_within, "same_max_frac_flip_above_half": same_above,
        "conv_flip_ldr_mean": conv, "floor_pov_flip_ldr_mean": floor, "conv_lum_delta_pct": lum,
        "conv_frac_flip_above_half": conv_above}}


def failures(rec, gates):
    harness.apply_gates(rec, gates, "")
    return [f[0] for f in rec["failures"]]


def png_file(path, w, rows, filters):
    """An 8-bit RGB PNG whose row y is written with filter type filters[y]."""
    def paeth(a, b, c):
        p = a + b - c
        pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
        return a if pa <= pb and pa <= pc else (b if pb <= pc else c)
    raw, prev = b"", bytes(3 * w)
    for row, ft in zip(rows, filters):
        cur = bytes(v for px in row for v in px)
        out = bytearray()
        for i, x in enumerate(cur):
            a = cur[i - 3] if i >= 3 else 0
            b = prev[i]
            c = prev[i - 3] if i >= 3 else 0
            pred = [0, a, b, (a + b) >> 1, paeth(a, b, c)][ft]
            out.append((x - pred) & 255)
        raw += bytes([ft]) + bytes(out)
        prev = cur

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, len(rows), 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    default, scenes, digest = harness.load_thresholds(os.path.join(root, "validate", "harness", "thresholds.toml"))
    check("thresholds: every gate has a default", all(k in default for k in harness.GATE_KEYS))
    check("thresholds: every override has a reason", all(o.get("reason") for o in scenes.values()))
    check("thresholds: digest", len(digest) == 64)

    with tempfile.TemporaryDirectory() as tmp:
        bad = os.path.join(tmp, "t.toml")
        with open(os.path.join(root, "validate", "harness", "thresholds.toml")) as f:
            text = f.read()
        with open(bad, "w") as f:
            f.write(text + "\n[scenes.x]\nsame_min_frac_within_half_step = 0.5\n")
        try:
            harness.load_thresholds(bad)
            check("an override without a reason is refused", False)
        except SystemExit as e:
            check(f"the refusal names the scene ({e})", "scenes.x" in str(e))
        with open(bad, "w") as f:
            f.write(text + "\n[scenes.x]\nreason = 'r'\nsame_max_flip = 1\n")
        try:
            harness.load_thresholds(bad)
            check("an unknown key is refused", False)
        except SystemExit as e:
            check(f"the refusal names the key ({e})", "same_max_flip" in str(e))

    g = dict(default)
    check("a record inside every limit passes", failures(record(), g) == [])
    f = failures(record(same_within=g["same_min_frac_within_half_step"] - 1e-4), g)
    check(f"same settings below the share fails: {f}", len(f) == 1 and "half-float" in f[0])
    f = failures(record(same_above=1e-4), g)
    check(f"a same-settings pixel over FLIP 0.5 fails: {f}", len(f) == 1 and "> 0.5" in f[0])
    f = failures(record(conv=0.03, floor=0.02), g)
    check(f"converged FLIP over POV-Ray's noise fails: {f}", len(f) == 1 and "converged LDR-FLIP" in f[0])
    f = failures(record(lum=-1.5), g)
    check(f"a luminance change of -1.5 % fails: {f}", len(f) == 1 and "luminance" in f[0])
    f = failures(record(lum=None), g)
    check(f"an unknown luminance change fails: {f}", len(f) == 1)
    rec = record()
    rec["errors"].append("rt_r4: crashed")
    f = failures(rec, g)
    check(f"a render error fails: {f}", f == ["error"])
    gb, reason = harness.gates_for("bunny", default, scenes, False)
    check("the bunny's override applies, with its reason",
          gb["same_min_frac_within_half_step"] < default["same_min_frac_within_half_step"] and reason)
    gw, reason = harness.gates_for("whitted", default, scenes, False)
    check("a scene without an override gets the defaults", gw == default and reason == "")

    pts = [(1.0, 0.1), (10.0, 0.01)]
    near("log-log interpolation", harness.loglog_interp(pts, 3.1622776601683795), 0.031622776601683795, 1e-12)
    check("no interpolation outside the measured times", harness.loglog_interp(pts, 20.0) is None)
    near("time to reach an error", harness.time_to_reach(pts, 0.031622776601683795), 3.1622776601683795, 1e-9)
    check("an error never reached gives None", harness.time_to_reach(pts, 0.001) is None)
    near("an error reached at the first point", harness.time_to_reach(pts, 0.5), 1.0, 0)

    with tempfile.TemporaryDirectory() as tmp:
        w = 7
        rows = [[((x * 37 + y * 11) % 256, (x * y * 5 + 3) % 256, (250 - 9 * x - y) % 256) for x in range(w)]
                for y in range(10)]
        # values from a small set, so that Paeth's predictor often meets ties
        rows += [[(10 * ((x * y + x) % 3), 10 * ((x + 2 * y) % 3), 10 * ((x * x + y) % 3)) for x in range(w)]
                 for y in range(10)]
        path = os.path.join(tmp, "f.png")
        png_file(path, w, rows, [0, 1, 2, 3, 4, 4, 3, 2, 1, 0] + [4] * 10)
        ww, hh, got = harness.png_rows(path, 100)
        check("PNG reader: size", (ww, hh) == (w, 20))
        check("PNG reader: every filter type decodes", got == rows)
        _, _, top = harness.png_rows(path, 3)
        check("PNG reader: stops after max_rows", top == rows[:3])

    print(f"harness_test: {count} checks, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
