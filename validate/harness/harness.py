#!/usr/bin/env python3
"""harness.py - render every scene in POV-Ray and in rt, compare, report, gate.

    python3 validate/harness/harness.py [options]

For each scene (scenes/*.pov, with its generated includes):
  1. POV-Ray renders the antialiasing ladder (LADDER below) to half-float EXR; the top rung,
     +A0.0 +AM2 +R4 -J, is its converged reference (with --small, the quick run of make test,
     the ladder stops at +R3, with a third of +R4's samples, and that is the reference).
     Every render is timed (wall clock of the whole process, the median of --repeats runs,
     both programs with the same +WT count).
  2. rt (build/rt, POV-Ray's command line) renders the same ladder the same way, and its own
     converged image (+A0.0 +AM2 +R5 -J; with --small, its top rung: the converged gates then
     hold rt to POV-Ray's reference at the reference's own settings, and rt's convergence past
     them is left to the full run).
  3. build/imgcmp compares each image with POV-Ray's reference, and each rt image with
     POV-Ray's image of the same settings (the ladder is deterministic: no jitter), which
     isolates the shading model from sampling.
  4. results.json, results.csv and a self-contained report.html go to --out.
  5. The gates of --thresholds are applied; the exit status is 1 when any gate fails, and
     every failure is printed as "FAIL scene: metric value > limit".
Then the report is opened in headless Chromium and its screenshot checked (--screenshot).

Only the standard library is used (Python 3.11 or later, for tomllib).
"""
import argparse
import base64
import csv
import datetime
import hashlib
import json
import math
import os
import platform
import shlex
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import tomllib
import zlib
from html import escape

# name, options: the same for both renderers. All deterministic (-J): POV-Ray's jitter comes
# from its own tables and cannot be reproduced.
LADDER = [
    ("noaa", ["-A"]),
    ("aa03", ["+A0.3", "+AM1", "-J"]),
    ("r2", ["+A0.0", "+AM2", "+R2", "-J"]),
    ("r3", ["+A0.0", "+AM2", "+R3", "-J"]),
    ("r4", ["+A0.0", "+AM2", "+R4", "-J"]),
]
POV_REF = "r4"
DEFAULT_AA = "aa03"      # POV-Ray's default antialiasing (+A0.3 +AM1), without jitter
RT_CONV = ("r5", ["+A0.0", "+AM2", "+R5", "-J"])
RUNG_LABEL = {"noaa": "-A", "aa03": "+A0.3 +AM1", "r2": "+AM2 +R2", "r3": "+AM2 +R3",
              "r4": "+AM2 +R4", "r5": "+AM2 +R5"}

# Generated includes: scene -> (include file, gen_scene arguments before the output path)
GENERATED = {
    "bunny": ("bunny.inc", lambda a: ["bunny", a.bunny]),
    "big_mesh": ("big_mesh.inc", lambda a: ["mesh", str(a.mesh_triangles)]),
    "spheres10k": ("spheres10k.inc", lambda a: ["spheres", "10000", "1"]),
}


def log(msg):
    print(msg, flush=True)


def run_timed(cmd, cwd, repeats):
    """Runs cmd repeats times; returns (wall times, last CompletedProcess)."""
    times, proc = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        try:
            proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
        except OSError as e:   # e.g. the program is missing or being rebuilt
            proc = subprocess.CompletedProcess(cmd, 127, "", f"{cmd[0]}: {e}")
        times.append(time.perf_counter() - t0)
        if proc.returncode != 0:
            break
    return times, proc


def tail(text, n=3):
    lines = [l for l in (text or "").strip().splitlines() if l.strip()]
    return " | ".join(lines[-n:])


def version_of(cmd):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    for line in (p.stdout + "\n" + p.stderr).splitlines():
        line = line.strip()
        if line and "cannot open the user configuration" not in line:
            return line
    return "unknown"


def machine_info(threads):
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "threads_used": threads,
            "system": " ".join(platform.uname()[0:3:2]), "python": platform.python_version()}


def git_commit(root):
    try:
        c = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True, text=True)
        d = subprocess.run(["git", "-C", root, "status", "--porcelain"], capture_output=True, text=True)
        if c.returncode == 0:
            return c.stdout.strip() + (" (with uncommitted changes)" if d.stdout.strip() else "")
    except OSError:
        pass
    return "unknown"


# ---------------------------------------------------------------------------------------
# thresholds

GATE_KEYS = {
    "same_min_frac_within_half_step": "same settings: least share of pixels within one half-float step",
    "same_max_frac_flip_above_half": "same settings: largest share of pixels with LDR-FLIP > 0.5",
    "conv_max_flip_ldr_mean_over_floor": "converged: LDR-FLIP mean, at most this times POV-Ray's default-AA noise",
    "conv_max_abs_lum_delta_pct": "converged: largest |change of mean luminance| in %",
    "conv_max_frac_flip_above_half": "converged: largest share of pixels with LDR-FLIP > 0.5",
}


def load_thresholds(path):
    with open(path, "rb") as f:
        data = tomllib.load(f)
    default = data.get("default", {})
    missing = [k for k in GATE_KEYS if k not in default]
    if missing:
        raise SystemExit(f"{path}: [default] lacks {', '.join(missing)}")
    scenes = data.get("scenes", {})
    for name, over in scenes.items():
        unknown = [k for k in over if k not in GATE_KEYS and k not in ("reason", "small")]
        if unknown:
            raise SystemExit(f"{path}: [scenes.{name}] has unknown keys {', '.join(unknown)}")
        if any(k in GATE_KEYS for k in over) and not over.get("reason"):
            raise SystemExit(f"{path}: [scenes.{name}] changes a gate without a reason")
    with open(path, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    return default, scenes, digest


def gates_for(scene, default, scenes, small):
    g = dict(default)
    over = scenes.get(scene, {})
    g.update({k: v for k, v in over.items() if k in GATE_KEYS})
    if small:
        g.update({k: v for k, v in over.get("small", {}).items() if k in GATE_KEYS})
    return g, over.get("reason", "")


# ---------------------------------------------------------------------------------------
# one scene


def imgcmp(args, ref, test, maps=None):
    cmd = [args.imgcmp, ref, test, "--json"]
    if maps:
        cmd += ["--maps", maps]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as e:
        raise RuntimeError(f"imgcmp: {e}")
    if p.returncode != 0:
        raise RuntimeError(f"imgcmp {os.path.basename(ref)} {os.path.basename(test)}: {tail(p.stderr)}")
    return json.loads(p.stdout)


def render_cmd(program, scene_file, out, w, h, threads, opts):
    return [program, f"+I{scene_file}", f"+O{out}", "+FE", f"+W{w}", f"+H{h}",
            "-D", "-V", "-GA", "-UA", *opts, f"+WT{threads}"]


def render_scene(args, scene, workroot, outdir):
    """Renders and compares one scene; returns its result record (without gates)."""
    rec = {"scene": scene, "renders": {}, "compare": {}, "errors": []}
    work = os.path.join(workroot, scene)
    os.makedirs(work, exist_ok=True)
    dest = os.path.join(outdir, scene)
    os.makedirs(dest, exist_ok=True)
    shutil.copy(os.path.join(args.scenes, scene + ".pov"), work)
    for inc in os.listdir(args.scenes):
        if inc.endswith(".inc"):
            shutil.copy(os.path.join(args.scenes, inc), work)
    if scene in GENERATED:
        inc, gen_args = GENERATED[scene]
        try:
            p = subprocess.run([args.gen, *gen_args(args), os.path.join(work, inc)],
                               capture_output=True, text=True)
        except OSError as e:
            p = subprocess.CompletedProcess(args.gen, 127, "", str(e))
        if p.returncode != 0:
            rec["errors"].append(f"gen_scene: {tail(p.stderr)}")
            return rec
        rec["generated"] = [args.gen, *gen_args(args), inc]
    w, h, n = args.width, args.height, args.threads
    jobs = [("pov", name, opts) for name, opts in LADDER]
    jobs += [("rt", name, opts) for name, opts in LADDER]
    if args.conv == RT_CONV[0]:
        jobs.append(("rt", RT_CONV[0], RT_CONV[1]))
    for who, name, opts in jobs:
        program = args.povray if who == "pov" else args.rt
        out = f"{who}_{name}.exr"
        cmd = render_cmd(program, scene + ".pov", out, w, h, n, opts)
        # rt's converged image is not part of the timed ladder: one run
        times, proc = run_timed(cmd, work, 1 if name == RT_CONV[0] else args.repeats)
        key = f"{who}_{name}"
        r = {"command": shlex.join(cmd), "cwd": "(work folder with the scene and its includes)",
             "times_s": [round(t, 4) for t in times], "returncode": proc.returncode}
        if proc.returncode != 0 or not os.path.exists(os.path.join(work, out)):
            r["error"] = tail(proc.stderr) or tail(proc.stdout) or f"exit status {proc.returncode}"
            rec["errors"].append(f"{key}: {r['error']}")
        else:
            r["median_s"] = statistics.median(times)
            r["min_s"] = min(times)
            shutil.copy(os.path.join(work, out), os.path.join(dest, out))
        rec["renders"][key] = r
        log(f"  {scene:24s} {key:9s} {r.get('median_s', float('nan')):8.3f} s"
            f"{'  ERROR ' + r['error'] if 'error' in r else ''}")

    # POV-Ray's PNG against the 8-bit image imgcmp derives from its EXR (the LDR metrics
    # rest on that derivation): one no-AA render.
    cmd = [args.povray, f"+I{scene}.pov", "+Opng_check.png", "+FN", f"+W{w}", f"+H{h}",
           "-D", "-V", "-GA", "-UA", "-A", f"+WT{n}"]
    try:
        p = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
    except OSError as e:
        p = subprocess.CompletedProcess(cmd, 127, "", str(e))
    ok_png = p.returncode == 0 and "pov_noaa" in rec["renders"] and "error" not in rec["renders"]["pov_noaa"]
    if ok_png:
        try:
            imgcmp(args, os.path.join(dest, "pov_noaa.exr"), os.path.join(dest, "pov_noaa.exr"),
                   maps=os.path.join(work, "derived"))
            rec["png_check"] = imgcmp(args, os.path.join(work, "png_check.png"),
                                      os.path.join(work, "derived-ref.png"))
        except RuntimeError as e:
            rec["errors"].append(str(e))

    def have(key):
        return key in rec["renders"] and "error" not in rec["renders"][key]

    def path(key):
        return os.path.join(dest, key + ".exr")

    pov_ref = f"pov_{POV_REF}"
    try:
        if have(pov_ref):
            for name, _ in LADDER:
                if name != POV_REF and have(f"pov_{name}"):
                    rec["compare"][f"pov_{name}~pov_ref"] = imgcmp(args, path(pov_ref), path(f"pov_{name}"))
            for name in [r[0] for r in LADDER] + [RT_CONV[0]]:
                if have(f"rt_{name}"):
                    maps = os.path.join(dest, "conv") if name == args.conv else None
                    rec["compare"][f"rt_{name}~pov_ref"] = imgcmp(args, path(pov_ref), path(f"rt_{name}"), maps)
        for name, _ in LADDER:
            if have(f"rt_{name}") and have(f"pov_{name}"):
                maps = os.path.join(dest, "same_noaa") if name == "noaa" else None
                rec["compare"][f"rt_{name}~pov_{name}"] = imgcmp(args, path(f"pov_{name}"), path(f"rt_{name}"), maps)
        if have(f"rt_{args.conv}"):
            for name, _ in LADDER:
                if have(f"rt_{name}") and name != args.conv:
                    rec["compare"][f"rt_{name}~rt_conv"] = imgcmp(args, path(f"rt_{args.conv}"), path(f"rt_{name}"))
    except RuntimeError as e:
        rec["errors"].append(str(e))
    return rec


# ---------------------------------------------------------------------------------------
# gates and derived readings


def loglog_interp(points, x):
    """y at x on the log-log polyline through points (x, y), sorted by x; None outside."""
    pts = sorted(p for p in points if p[0] > 0 and p[1] > 0)
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= x <= x1 and x1 > x0:
            t = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return math.exp(math.log(y0) + t * (math.log(y1) - math.log(y0)))
    return None


def time_to_reach(points, target):
    """First x at which the log-log polyline (sorted by x) falls to target; None if never."""
    pts = sorted(p for p in points if p[0] > 0 and p[1] > 0)
    if pts and pts[0][1] <= target:
        return pts[0][0]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if y0 > target >= y1:
            t = (math.log(target) - math.log(y0)) / (math.log(y1) - math.log(y0))
            return math.exp(math.log(x0) + t * (math.log(x1) - math.log(x0)))
    return None


def derive(rec, conv_rung=RT_CONV[0]):
    """Summary numbers: floor, mismatch, same-settings extremes, timing readings."""
    c, r = rec["compare"], rec["renders"]
    d = {}
    conv = c.get(f"rt_{conv_rung}~pov_ref")
    floor = c.get(f"pov_{DEFAULT_AA}~pov_ref")
    if conv:
        d["conv_flip_ldr_mean"] = conv["flip_ldr"]["mean"]
        d["conv_flip_hdr_mean"] = conv["flip_hdr"]["mean"] if conv["flip_hdr"] else None
        d["conv_frac_flip_above_half"] = conv["flip_ldr"]["frac_above_half"]
        d["conv_lum_delta_pct"] = conv["lum_delta_pct"]
        for k in ("relmse", "ssim", "psnr_8bit", "frac_within_step"):
            d["conv_" + k] = conv[k]
    if floor:
        d["floor_pov_flip_ldr_mean"] = floor["flip_ldr"]["mean"]
    same = [(name, c[f"rt_{name}~pov_{name}"]) for name, _ in LADDER if f"rt_{name}~pov_{name}" in c]
    if same:
        d["same_min_frac_within_half_step"] = min(s["frac_within_step"] for _, s in same)
        d["same_max_frac_flip_above_half"] = max(s["flip_ldr"]["frac_above_half"] for _, s in same)
        d["same_max_flip_ldr_max"] = max(s["flip_ldr"]["max"] for _, s in same)
        d["same"] = {name: {"frac_within_half_step": s["frac_within_step"],
                            "flip_ldr_mean": s["flip_ldr"]["mean"],
                            "flip_ldr_max": s["flip_ldr"]["max"],
                            "frac_flip_above_half": s["flip_ldr"]["frac_above_half"]} for name, s in same}
    # error against time: FLIP mean against POV-Ray's reference
    pov_pts = [(r[f"pov_{n}"]["median_s"], c[f"pov_{n}~pov_ref"]["flip_ldr"]["mean"])
               for n, _ in LADDER if f"pov_{n}~pov_ref" in c and "median_s" in r.get(f"pov_{n}", {})]
    rt_pts = [(r[f"rt_{n}"]["median_s"], c[f"rt_{n}~pov_ref"]["flip_ldr"]["mean"])
              for n, _ in LADDER if f"rt_{n}~pov_ref" in c and "median_s" in r.get(f"rt_{n}", {})]
    d["curve_pov"], d["curve_rt"] = pov_pts, rt_pts
    pd = r.get(f"pov_{DEFAULT_AA}", {})
    if "median_s" in pd and floor:
        d["equal_time_rt_flip"] = loglog_interp(rt_pts, pd["median_s"])
        t = time_to_reach(rt_pts, floor["flip_ldr"]["mean"])
        d["equal_error_rt_time_s"] = t
        d["equal_error_speedup"] = pd["median_s"] / t if t else None
    speed = {}
    for n, _ in LADDER:
        a, b = r.get(f"pov_{n}", {}), r.get(f"rt_{n}", {})
        if "median_s" in a and "median_s" in b and b["median_s"] > 0:
            speed[n] = a["median_s"] / b["median_s"]
    d["speedup_same_settings"] = speed
    rec["derived"] = d


def apply_gates(rec, gates, reason):
    """Appends failures as (metric, value, comparison, limit) to rec['failures']."""
    d, fails = rec["derived"], []
    rec["gates"], rec["gate_reason"] = gates, reason
    for e in rec["errors"]:
        fails.append(("error", e, "", ""))
    if "same_min_frac_within_half_step" in d:
        v = d["same_min_frac_within_half_step"]
        if v < gates["same_min_frac_within_half_step"]:
            fails.append(("same-settings share within one half-float step", v, "<",
                          gates["same_min_frac_within_half_step"]))
        v = d["same_max_frac_flip_above_half"]
        if v > gates["same_max_frac_flip_above_half"]:
            fails.append(("same-settings share of pixels with LDR-FLIP > 0.5", v, ">",
                          gates["same_max_frac_flip_above_half"]))
    elif not rec["errors"]:
        fails.append(("same-settings comparison", "missing", "", ""))
    if "conv_flip_ldr_mean" in d and "floor_pov_flip_ldr_mean" in d:
        limit = gates["conv_max_flip_ldr_mean_over_floor"] * d["floor_pov_flip_ldr_mean"]
        rec["derived"]["conv_flip_ldr_limit"] = limit
        if d["conv_flip_ldr_mean"] > limit:
            fails.append(("converged LDR-FLIP mean (limit: POV-Ray's default-AA noise x "
                          f"{gates['conv_max_flip_ldr_mean_over_floor']})", d["conv_flip_ldr_mean"], ">", limit))
        lum = d["conv_lum_delta_pct"]
        if lum is None or abs(lum) > gates["conv_max_abs_lum_delta_pct"]:
            fails.append(("converged |mean luminance change| %", lum, ">", gates["conv_max_abs_lum_delta_pct"]))
        v = d["conv_frac_flip_above_half"]
        if v > gates["conv_max_frac_flip_above_half"]:
            fails.append(("converged share of pixels with LDR-FLIP > 0.5", v, ">",
                          gates["conv_max_frac_flip_above_half"]))
    elif not rec["errors"]:
        fails.append(("converged comparison", "missing", "", ""))
    pc = rec.get("png_check")
    if pc and pc["frac_within_step"] < 1.0:
        fails.append(("POV-Ray PNG vs 8-bit image derived from its EXR: share within one 8-bit step",
                      pc["frac_within_step"], "<", 1.0))
    rec["failures"] = fails
    rec["status"] = "FAIL" if fails else "PASS"


# ---------------------------------------------------------------------------------------
# outputs

CSV_FIELDS = ["scene", "kind", "reference", "test", "test_settings", "time_median_s", "time_min_s",
              "flip_ldr_mean", "flip_ldr_weighted_median", "flip_ldr_p99", "flip_ldr_max",
              "flip_ldr_frac_above_half", "flip_hdr_mean", "flip_hdr_frac_above_half", "ssim",
              "psnr_8bit", "rmse", "relmse", "relmse_trimmed", "lum_delta_pct", "frac_within_step",
              "nonfinite_test", "command"]


def write_csv(path, results):
    with open(path, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        wr.writeheader()
        for rec in results:
            for key, m in rec["compare"].items():
                test, ref = key.split("~")
                rd = rec["renders"].get(test, {})
                kind = ("same-settings" if ref.startswith("pov_") and ref != "pov_ref"
                        else ("self-convergence" if ref == "rt_conv" else "vs-reference"))
                wr.writerow({
                    "scene": rec["scene"], "kind": kind, "reference": ref if ref != "pov_ref" else f"pov_{POV_REF}",
                    "test": test, "test_settings": RUNG_LABEL.get(test.split("_", 1)[1], ""),
                    "time_median_s": rd.get("median_s"), "time_min_s": rd.get("min_s"),
                    "flip_ldr_mean": m["flip_ldr"]["mean"], "flip_ldr_weighted_median": m["flip_ldr"]["weighted_median"],
                    "flip_ldr_p99": m["flip_ldr"]["p99"], "flip_ldr_max": m["flip_ldr"]["max"],
                    "flip_ldr_frac_above_half": m["flip_ldr"]["frac_above_half"],
                    "flip_hdr_mean": m["flip_hdr"]["mean"] if m["flip_hdr"] else None,
                    "flip_hdr_frac_above_half": m["flip_hdr"]["frac_above_half"] if m["flip_hdr"] else None,
                    "ssim": m["ssim"], "psnr_8bit": m["psnr_8bit"], "rmse": m["rmse"], "relmse": m["relmse"],
                    "relmse_trimmed": m["relmse_trimmed"], "lum_delta_pct": m["lum_delta_pct"],
                    "frac_within_step": m["frac_within_step"], "nonfinite_test": m["nonfinite_test"],
                    "command": rd.get("command", "")})


def data_uri(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode()


def fmt(v, spec=".4f"):
    if v is None:
        return "–"
    if isinstance(v, str):
        return v
    if isinstance(v, float) and not math.isfinite(v):
        return "–"
    return format(v, spec)


def pct(v, spec=".3f"):
    return "–" if v is None else format(100 * v, spec) + " %"


def svg_chart(d, gate):
    """Log-log error (LDR-FLIP mean vs POV-Ray's reference) against median wall time."""
    W, H, L, R, T, B = 520, 300, 60, 150, 14, 40
    pts = d.get("curve_pov", []) + d.get("curve_rt", [])
    ys = [p[1] for p in pts if p[1] > 0]
    if d.get("conv_flip_ldr_mean"):
        ys.append(d["conv_flip_ldr_mean"])
    if gate:
        ys.append(gate)
    xs = [p[0] for p in pts if p[0] > 0]
    if not xs or not ys:
        return "<p>no timings</p>"
    x0, x1 = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    if x1 == x0:
        x1 += 1
    if y1 == y0:
        y1 += 1

    def X(v):
        return L + (math.log10(v) - x0) / (x1 - x0) * (W - L - R)

    def Y(v):
        return T + (y1 - math.log10(max(v, 10 ** y0))) / (y1 - y0) * (H - T - B)

    s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" class="chart">',
         f'<rect x="{L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="#fff" stroke="#999"/>']
    for e in range(x0, x1 + 1):
        s.append(f'<line x1="{X(10 ** e):.1f}" y1="{T}" x2="{X(10 ** e):.1f}" y2="{H - B}" stroke="#ddd"/>'
                 f'<text x="{X(10 ** e):.1f}" y="{H - B + 14}" text-anchor="middle">{10.0 ** e:g}</text>')
    for e in range(y0, y1 + 1):
        s.append(f'<line x1="{L}" y1="{Y(10 ** e):.1f}" x2="{W - R}" y2="{Y(10 ** e):.1f}" stroke="#ddd"/>'
                 f'<text x="{L - 4}" y="{Y(10 ** e) + 4:.1f}" text-anchor="end">{10.0 ** e:g}</text>')
    s.append(f'<text x="{(L + W - R) / 2}" y="{H - 6}" text-anchor="middle">median wall time (s)</text>')
    s.append(f'<text x="14" y="{(T + H - B) / 2}" transform="rotate(-90 14 {(T + H - B) / 2})" '
             'text-anchor="middle">LDR-FLIP vs POV-Ray reference</text>')
    if d.get("conv_flip_ldr_mean"):
        yv = Y(d["conv_flip_ldr_mean"])
        s.append(f'<line x1="{L}" y1="{yv:.1f}" x2="{W - R}" y2="{yv:.1f}" stroke="#1565c0" stroke-dasharray="2 3"/>')
    if gate:
        s.append(f'<line x1="{L}" y1="{Y(gate):.1f}" x2="{W - R}" y2="{Y(gate):.1f}" stroke="#c62828" stroke-dasharray="6 3"/>')
    for name, col, key in (("POV-Ray", "#e65100", "curve_pov"), ("rt", "#1565c0", "curve_rt")):
        p = sorted(q for q in d.get(key, []) if q[0] > 0 and q[1] > 0)
        if p:
            s.append(f'<polyline fill="none" stroke="{col}" stroke-width="2" points="' +
                     " ".join(f"{X(a):.1f},{Y(b):.1f}" for a, b in p) + '"/>')
            s += [f'<circle cx="{X(a):.1f}" cy="{Y(b):.1f}" r="3.5" fill="{col}"/>' for a, b in p]
    lx = W - R + 10
    s.append(f'<line x1="{lx}" y1="24" x2="{lx + 20}" y2="24" stroke="#e65100" stroke-width="2"/><text x="{lx + 24}" y="28">POV-Ray ladder</text>')
    s.append(f'<line x1="{lx}" y1="42" x2="{lx + 20}" y2="42" stroke="#1565c0" stroke-width="2"/><text x="{lx + 24}" y="46">rt ladder</text>')
    s.append(f'<line x1="{lx}" y1="60" x2="{lx + 20}" y2="60" stroke="#1565c0" stroke-dasharray="2 3"/><text x="{lx + 24}" y="64">rt converged</text>')
    s.append(f'<line x1="{lx}" y1="78" x2="{lx + 20}" y2="78" stroke="#c62828" stroke-dasharray="6 3"/><text x="{lx + 24}" y="82">gate</text>')
    s.append("</svg>")
    return "".join(s)


CSS = """
body{font:14px/1.4 system-ui,sans-serif;margin:16px;color:#222;background:#f4f5f7}
h1{font-size:22px;margin:0 0 4px} h2{font-size:18px;margin:28px 0 6px}
table.sum{border-collapse:collapse;background:#fff;font-size:13px}
table.sum th{background:#34495e;color:#fff;padding:5px 7px;text-align:left;font-weight:600}
table.sum td{padding:4px 7px;border-bottom:1px solid #ddd;white-space:nowrap}
.PASS{background:#2e7d32;color:#fff;padding:1px 7px;border-radius:3px;font-weight:600}
.FAIL{background:#c62828;color:#fff;padding:1px 7px;border-radius:3px;font-weight:600}
.bad{color:#c62828;font-weight:600}
.meta{font-size:12px;color:#555} .meta td{padding:1px 10px 1px 0;vertical-align:top}
.panel{background:#fff;padding:10px 14px;margin:14px 0;border:1px solid #ccc}
.imgs{display:flex;flex-wrap:wrap;gap:10px} .imgs figure{margin:0}
.imgs img{image-rendering:pixelated;display:block;border:1px solid #bbb}
figcaption{font-size:12px;color:#555}
.swap{position:relative;display:inline-block} .swap img.b{position:absolute;left:0;top:0;opacity:0}
.swap:hover img.b{opacity:1}
.tiles{display:flex;gap:14px;flex-wrap:wrap} .tile{display:flex;gap:3px}
.tile div{width:128px;height:128px;background-repeat:no-repeat;image-rendering:pixelated;border:1px solid #bbb}
.chart text{font:11px sans-serif;fill:#333}
table.small{border-collapse:collapse;font-size:12px} table.small td,table.small th{padding:2px 8px;border-bottom:1px solid #eee;text-align:right}
table.small th{text-align:right;background:#eef}
code{font-size:12px}
"""


def write_html(path, meta, results, outdir):
    conv_rung = meta.get("rt_converged_rung", RT_CONV[0])
    results = sorted(results, key=lambda r: (r["status"] != "FAIL", r["scene"]))
    npass = sum(r["status"] == "PASS" for r in results)
    h = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>rt validation</title>",
         f"<style>{CSS}</style></head><body>",
         "<h1>rt against POV-Ray</h1>",
         f"<p><b>{npass} of {len(results)} scenes pass</b>, {len(results) - npass} fail. "
         f"{meta['width']}x{meta['height']} pixels, {meta['repeats']} timed runs per render (median), "
         f"{meta['machine']['threads_used']} threads for both renderers.</p>",
         "<table class='meta'>"]
    for k in ("date", "commit", "povray", "rt", "compiler", "imgcmp"):
        h.append(f"<tr><td>{k}</td><td>{escape(str(meta.get(k, '')))}</td></tr>")
    m = meta["machine"]
    h.append(f"<tr><td>machine</td><td>{escape(m['cpu'])}, {m['cores']} cores, {escape(m['system'])}</td></tr>")
    h.append(f"<tr><td>metrics</td><td>FLIP at {meta['ppd']} pixels per degree, HDR-FLIP with ACES tone mapping and "
             "exposures from the reference; relMSE = mean((t − r)² / (r² + 0.01)) over pixels and channels; "
             "SSIM on 8-bit luma (Wang: 11×11 Gaussian σ 1.5); LDR metrics on the 8-bit sRGB image of each EXR</td></tr>")
    h.append(f"<tr><td>thresholds</td><td>{escape(meta['thresholds'])} (sha256 {meta['thresholds_sha256'][:16]}…)</td></tr>")
    h.append(f"<tr><td>rt converged</td><td>{RUNG_LABEL[conv_rung]} -J"
             f"{' (the quick run: the reference settings)' if conv_rung != RT_CONV[0] else ''}</td></tr>")
    h.append("</table>")

    h.append("<h2>Summary</h2><table class='sum'><tr><th>scene</th><th>status</th>"
             "<th>LDR-FLIP<br>converged</th><th>limit<br>(POV AA noise)</th><th>HDR-FLIP</th>"
             "<th>&gt;0.5</th><th>Δ lum</th><th>relMSE</th><th>SSIM</th><th>PSNR</th>"
             "<th>same settings:<br>within ½-float step</th><th>same:<br>&gt;0.5</th>"
             "<th>rt / POV-Ray<br>+AM2 +R4</th><th>speed-up<br>+A0.3</th><th>equal-error<br>speed-up</th></tr>")
    for r in results:
        d = r.get("derived", {})
        rr = r["renders"]
        t_rt = rr.get(f"rt_{POV_REF}", {}).get("median_s")
        t_pov = rr.get(f"pov_{POV_REF}", {}).get("median_s")
        over = d.get("conv_flip_ldr_mean") is not None and d.get("conv_flip_ldr_limit") is not None and \
            d["conv_flip_ldr_mean"] > d["conv_flip_ldr_limit"]
        same_bad = d.get("same_min_frac_within_half_step") is not None and \
            d["same_min_frac_within_half_step"] < r["gates"]["same_min_frac_within_half_step"]
        h.append(f"<tr><td><a href='#s-{r['scene']}'>{r['scene']}</a></td><td><span class='{r['status']}'>{r['status']}</span></td>"
                 f"<td class='{'bad' if over else ''}'>{fmt(d.get('conv_flip_ldr_mean'))}</td>"
                 f"<td>{fmt(d.get('conv_flip_ldr_limit'))}</td><td>{fmt(d.get('conv_flip_hdr_mean'))}</td>"
                 f"<td>{pct(d.get('conv_frac_flip_above_half'))}</td><td>{fmt(d.get('conv_lum_delta_pct'), '+.3f')} %</td>"
                 f"<td>{fmt(d.get('conv_relmse'), '.2e')}</td><td>{fmt(d.get('conv_ssim'))}</td>"
                 f"<td>{fmt(d.get('conv_psnr_8bit'), '.1f')}</td>"
                 f"<td class='{'bad' if same_bad else ''}'>{pct(d.get('same_min_frac_within_half_step'), '.2f')}</td>"
                 f"<td>{pct(d.get('same_max_frac_flip_above_half'))}</td>"
                 f"<td>{fmt(t_rt, '.3f')} / {fmt(t_pov, '.3f')} s</td>"
                 f"<td>{fmt(d.get('speedup_same_settings', {}).get(DEFAULT_AA), '.2f')}×</td>"
                 f"<td>{fmt(d.get('equal_error_speedup'), '.2f')}×</td></tr>")
    h.append("</table><p class='meta'>Converged: rt at +A0.0 +AM2 +R5 −J against POV-Ray at +A0.0 +AM2 +R4 −J. "
             "Limit: the gate's factor times POV-Ray's own error at its default antialiasing (+A0.3 +AM1, here −J). "
             "Same settings: each rt render against POV-Ray's render with the same options (the worst rung). "
             "Equal-error speed-up: POV-Ray's time at +A0.3 over the time rt needs to reach POV-Ray's error there.</p>")

    for r in results:
        scene, d = r["scene"], r.get("derived", {})
        dest = os.path.join(outdir, scene)
        h.append(f"<div class='panel' id='s-{scene}'><h2>{scene} <span class='{r['status']}'>{r['status']}</span></h2>")
        for f in r["failures"]:
            h.append(f"<p class='bad'>{escape(str(f[0]))}: {escape(fmt(f[1], '.6g') if isinstance(f[1], float) else str(f[1]))} "
                     f"{escape(f[2])} {escape(fmt(f[3], '.6g') if isinstance(f[3], float) else str(f[3]))}</p>")
        if r.get("gate_reason"):
            h.append(f"<p class='meta'>Thresholds for this scene: {escape(r['gate_reason'])}</p>")
        imgs = {k: os.path.join(dest, f"conv-{k}.png") for k in ("ref", "test", "flip", "diff")}
        if all(os.path.exists(p) for p in imgs.values()):
            conv = r["compare"][f"rt_{conv_rung}~pov_ref"]
            uri = {k: data_uri(p) for k, p in imgs.items()}
            sid = "i" + hashlib.md5(scene.encode()).hexdigest()[:8]
            w, hh = conv["width"], conv["height"]
            k = max(1, 320 // w)             # small images are shown enlarged, pixelated
            dw, dh = w * k, hh * k
            h.append(f"<style>.{sid}-t{{background-image:url({uri['test']})}} .{sid}-r{{background-image:url({uri['ref']})}} "
                     f".{sid}-f{{background-image:url({uri['flip']})}}</style>")
            fig = f"<figure style='width:{dw}px'>"
            size = f"width='{dw}' height='{dh}'"
            h.append("<div class='imgs'>"
                     f"{fig}<img src='{uri['test']}' {size}><figcaption>rt (+AM2 +R5)</figcaption></figure>"
                     f"{fig}<img src='{uri['ref']}' {size}><figcaption>POV-Ray (+AM2 +R4)</figcaption></figure>"
                     f"{fig}<img src='{uri['flip']}' {size}><figcaption>LDR-FLIP (magma, 0 to 1), mean {fmt(conv['flip_ldr']['mean'])}</figcaption></figure>"
                     f"{fig}<img src='{uri['diff']}' {size}><figcaption>luminance rt − POV-Ray, blue &lt; 0 &lt; red, full colour at ±{fmt(conv['diff_scale'], '.3g')}</figcaption></figure>"
                     f"{fig}<div class='swap'><img src='{uri['test']}' {size}><img class='b' src='{uri['ref']}' {size}></div>"
                     "<figcaption>rt; hover: POV-Ray</figcaption></figure></div>")
            tiles = conv.get("worst_tiles", [])
            if tiles:
                h.append("<p class='meta'>Worst 32×32 tiles by LDR-FLIP, magnified 4×: rt | POV-Ray | FLIP</p><div class='tiles'>")
                for t in tiles:
                    pos = f"background-position:-{4 * t['x']}px -{4 * t['y']}px;background-size:{4 * w}px {4 * hh}px"
                    h.append(f"<figure style='margin:0'><div class='tile'><div class='{sid}-t' style='{pos}'></div>"
                             f"<div class='{sid}-r' style='{pos}'></div><div class='{sid}-f' style='{pos}'></div></div>"
                             f"<figcaption>({t['x']}, {t['y']}) mean {fmt(t['flip_mean'])}</figcaption></figure>")
                h.append("</div>")
        same = {k: os.path.join(dest, f"same_noaa-{k}.png") for k in ("flip", "diff")}
        if all(os.path.exists(p) for p in same.values()):
            s = r["compare"]["rt_noaa~pov_noaa"]
            k = max(1, 320 // s["width"])
            fig = f"<figure style='width:{k * s['width']}px'>"
            size = f"width='{k * s['width']}' height='{k * s['height']}'"
            h.append("<div class='imgs' style='margin-top:8px'>"
                     f"{fig}<img src='{data_uri(same['flip'])}' {size}>"
                     f"<figcaption>same settings (−A): LDR-FLIP, max {fmt(s['flip_ldr']['max'])}</figcaption></figure>"
                     f"{fig}<img src='{data_uri(same['diff'])}' {size}>"
                     f"<figcaption>same settings (−A): luminance rt − POV-Ray, ±{fmt(s['diff_scale'], '.3g')}</figcaption></figure></div>")
        gate = d.get("conv_flip_ldr_limit")
        h.append("<div style='display:flex;gap:20px;flex-wrap:wrap;margin-top:10px'>" + svg_chart(d, gate) + "<div>")
        et, ee = d.get("equal_time_rt_flip"), d.get("equal_error_rt_time_s")
        pd = r["renders"].get(f"pov_{DEFAULT_AA}", {}).get("median_s")
        h.append(f"<p class='meta'>Equal time: at POV-Ray's +A0.3 time ({fmt(pd, '.3f')} s) rt's ladder has LDR-FLIP "
                 f"{fmt(et) if et is not None else 'outside its measured range'}.<br>"
                 f"Equal error: rt reaches POV-Ray's +A0.3 error ({fmt(d.get('floor_pov_flip_ldr_mean'))}) in "
                 f"{fmt(ee, '.3f') + ' s' if ee is not None else 'none of its rungs'}.</p>")
        h.append("<table class='small'><tr><th>settings</th><th>POV-Ray s</th><th>rt s</th><th>POV vs ref</th>"
                 "<th>rt vs POV ref</th><th>rt vs rt conv</th><th>rt vs POV same</th><th>same: ½-step</th><th>same: max FLIP</th></tr>")
        for n in [x[0] for x in LADDER] + ([RT_CONV[0]] if conv_rung == RT_CONV[0] else []):
            c = r["compare"]
            pv, rv = r["renders"].get(f"pov_{n}", {}), r["renders"].get(f"rt_{n}", {})
            sm = c.get(f"rt_{n}~pov_{n}")
            h.append(f"<tr><td>{RUNG_LABEL[n]}</td><td>{fmt(pv.get('median_s'), '.3f')}</td><td>{fmt(rv.get('median_s'), '.3f')}</td>"
                     f"<td>{fmt(c.get(f'pov_{n}~pov_ref', {}).get('flip_ldr', {}).get('mean')) if n != POV_REF else 'ref'}</td>"
                     f"<td>{fmt(c.get(f'rt_{n}~pov_ref', {}).get('flip_ldr', {}).get('mean'))}</td>"
                     f"<td>{fmt(c.get(f'rt_{n}~rt_conv', {}).get('flip_ldr', {}).get('mean'))}</td>"
                     f"<td>{fmt(sm['flip_ldr']['mean']) if sm else '–'}</td>"
                     f"<td>{pct(sm['frac_within_step'], '.2f') if sm else '–'}</td>"
                     f"<td>{fmt(sm['flip_ldr']['max']) if sm else '–'}</td></tr>")
        h.append("</table></div></div>")
        cmds = [r["renders"][k]["command"] for k in (f"pov_{POV_REF}", f"rt_{conv_rung}") if k in r["renders"]]
        h.append("<p class='meta'>" + "<br>".join(f"<code>{escape(c)}</code>" for c in cmds) + "</p></div>")
    h.append("<p class='meta'>All numbers are in results.json and results.csv beside this page.</p></body></html>")
    with open(path, "w") as f:
        f.write("\n".join(h))


# ---------------------------------------------------------------------------------------
# the screenshot test


def png_rows(path, max_rows):
    """Decodes the first max_rows rows of an 8-bit RGB or RGBA PNG (no interlace)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    pos, idat, ihdr = 8, [], None
    while pos < len(data):
        n, typ = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if typ == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif typ == b"IDAT":
            idat.append(body)
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        raise ValueError(f"unsupported PNG layout (depth {depth}, colour type {ctype})")
    bpp = 3 if ctype == 2 else 4
    stride = w * bpp
    raw = zlib.decompressobj().decompress(b"".join(idat), (stride + 1) * min(h, max_rows))
    rows, prev = [], bytearray(stride)
    for y in range(min(h, max_rows)):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if ft == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif ft == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif ft == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif ft == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else (b if pb <= pc else c))) & 255
        rows.append([tuple(line[i:i + 3]) for i in range(0, stride, bpp)])
        prev = line
    return w, h, rows


def screenshot_test(report, outdir, chromium):
    """Screenshots the report in headless Chromium; it must be non-blank and show the summary
    table (its header band colour across a wide run and a status badge colour)."""
    shot = os.path.join(outdir, "report.png")
    if os.path.exists(shot):
        os.remove(shot)
    profile = tempfile.mkdtemp(prefix="rt-validate-chromium-")
    cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           f"--user-data-dir={profile}", f"--screenshot={shot}", "--window-size=1400,1000",
           "--hide-scrollbars", "file://" + os.path.abspath(report)]
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return False, "chromium timed out"
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if not os.path.exists(shot):
        return False, f"chromium wrote no screenshot (exit {p.returncode}: {tail(p.stderr)})"
    w, h, rows = png_rows(shot, 700)
    colours = set()
    header_rows = 0
    badge = 0
    for row in rows:
        colours.update(row[::7])
        run = best = 0
        for px in row:
            if abs(px[0] - 0x34) <= 3 and abs(px[1] - 0x49) <= 3 and abs(px[2] - 0x5e) <= 3:
                run += 1
                best = max(best, run)
            else:
                run = 0
        if best > 0.3 * w:
            header_rows += 1
        badge += sum(1 for px in row[::2] if (abs(px[0] - 0x2e) <= 3 and abs(px[1] - 0x7d) <= 3 and abs(px[2] - 0x32) <= 3)
                     or (abs(px[0] - 0xc6) <= 3 and abs(px[1] - 0x28) <= 3 and abs(px[2] - 0x28) <= 3))
    if len(colours) < 50:
        return False, f"{shot}: looks blank ({len(colours)} colours in the top {len(rows)} rows)"
    if header_rows < 8:
        return False, f"{shot}: no summary table header found ({header_rows} header rows)"
    if badge < 20:
        return False, f"{shot}: no status badges found"
    return True, f"{shot}: {w}x{h}, {len(colours)} colours sampled, table header {header_rows} rows, badges present"


# ---------------------------------------------------------------------------------------


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rt", default=os.path.join(root, "build", "rt"))
    ap.add_argument("--imgcmp", default=os.path.join(root, "build", "imgcmp"))
    ap.add_argument("--gen", default=os.path.join(root, "build", "validate", "gen_scene"))
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--chromium", default=shutil.which("chromium") or shutil.which("chromium-browser") or "chromium")
    ap.add_argument("--scenes", default=os.path.join(root, "scenes"))
    ap.add_argument("--bunny", default=os.path.join(root, "examples", "data", "bunny.obj"))
    ap.add_argument("--thresholds", default=os.path.join(root, "validate", "harness", "thresholds.toml"))
    ap.add_argument("--out", default=os.path.join(root, "build", "validate"))
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--mesh-triangles", type=int, default=1000000)
    ap.add_argument("--small", action="store_true",
                    help="the quick run of make test: 160x120, 1 timed run, a 50,000-triangle big_mesh")
    ap.add_argument("--only", default="", help="comma-separated scene names")
    ap.add_argument("--no-screenshot", action="store_true")
    ap.add_argument("--from-results", action="store_true",
                    help="render nothing: re-derive, re-gate and rewrite the outputs from --out's results.json")
    args = ap.parse_args()
    global LADDER, POV_REF
    if args.small:
        args.size, args.repeats, args.mesh_triangles = "160x120", 1, 50000
        LADDER, POV_REF = LADDER[:-1], LADDER[-2][0]
    args.conv = POV_REF if args.small else RT_CONV[0]
    args.width, args.height = map(int, args.size.lower().split("x"))
    args.out = os.path.abspath(args.out)
    default, overrides, digest = load_thresholds(args.thresholds)
    if args.from_results:
        with open(os.path.join(args.out, "results.json")) as f:
            old = json.load(f)
        meta, results = old["meta"], old["scenes"]
        LADDER = [r for r in LADDER if r[0] in meta.get("ladder", dict(LADDER))]
        POV_REF = meta.get("pov_reference", POV_REF)
        meta["thresholds_sha256"] = digest
        for rec in results:
            derive(rec, meta.get("rt_converged_rung", RT_CONV[0]))
            g, reason = gates_for(rec["scene"], default, overrides, meta.get("small", False))
            apply_gates(rec, g, reason)
        return finish(args, meta, results)
    for tool in (args.rt, args.imgcmp, args.gen):
        if not os.access(tool, os.X_OK):
            raise SystemExit(f"harness: {tool} is missing (build it first: make validate builds it)")
    if not shutil.which(args.povray):
        raise SystemExit(f"harness: {args.povray} not found (apt-get install povray)")
    scenes = sorted(f[:-4] for f in os.listdir(args.scenes) if f.endswith(".pov"))
    if args.only:
        want = args.only.split(",")
        unknown = [s for s in want if s not in scenes]
        if unknown:
            raise SystemExit(f"harness: no scene {', '.join(unknown)} in {args.scenes}")
        scenes = want
    os.makedirs(args.out, exist_ok=True)
    workroot = tempfile.mkdtemp(prefix="rt-validate-", dir="/tmp")   # POV-Ray writes only to /tmp and .
    meta = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "commit": git_commit(root), "povray": version_of([args.povray, "--version"]),
        "rt": version_of([args.rt, "--version"]), "compiler": version_of([os.environ.get("CC", "cc"), "--version"]),
        "imgcmp": args.imgcmp, "machine": machine_info(args.threads), "width": args.width,
        "height": args.height, "repeats": args.repeats, "small": args.small, "ppd": 67.0206,
        "ladder": {n: o for n, o in LADDER}, "pov_reference": POV_REF, "rt_converged_rung": args.conv,
        "rt_converged": RT_CONV[1] if args.conv == RT_CONV[0] else dict(LADDER)[args.conv],
        "timing": "wall clock of each whole process (parse, build, render, write), median of the runs",
        "relmse_formula": "mean over pixels and channels of (t - r)^2 / (r^2 + 0.01); trimmed: "
                          "without the largest 0.1 % of those values",
        "compare_command": f"{args.imgcmp} REFERENCE.exr TEST.exr --json [--maps PREFIX]",
        "png_check": "POV-Ray's +FN PNG at -A against the 8-bit image imgcmp derives from its -A EXR",
        "thresholds": os.path.relpath(args.thresholds, root), "thresholds_sha256": digest,
        "mesh_triangles": args.mesh_triangles,
    }
    log(f"validate: {len(scenes)} scenes at {args.width}x{args.height}, {args.repeats} run(s) each, "
        f"{args.threads} threads, work folder {workroot}")
    results = []
    try:
        for scene in scenes:
            rec = render_scene(args, scene, workroot, args.out)
            derive(rec, args.conv)
            g, reason = gates_for(scene, default, overrides, args.small)
            apply_gates(rec, g, reason)
            results.append(rec)
            d = rec["derived"]
            log(f"  {scene:24s} {rec['status']}  conv LDR-FLIP {fmt(d.get('conv_flip_ldr_mean'))} "
                f"(limit {fmt(d.get('conv_flip_ldr_limit'))}), same-settings within 1/2-step "
                f"{pct(d.get('same_min_frac_within_half_step'), '.2f')}")
    finally:
        shutil.rmtree(workroot, ignore_errors=True)
    return finish(args, meta, results)


def finish(args, meta, results):
    """Writes results.json, results.csv and report.html, prints the failures, runs the
    screenshot test; returns the exit status."""
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"meta": meta, "scenes": results}, f, indent=1)
    write_csv(os.path.join(args.out, "results.csv"), results)
    report = os.path.join(args.out, "report.html")
    write_html(report, meta, results, args.out)
    log(f"validate: wrote {os.path.join(args.out, 'results.json')}, results.csv, report.html")
    failed = [r for r in results if r["status"] == "FAIL"]
    for r in failed:
        for m, v, op, lim in r["failures"]:
            vs = fmt(v, ".6g") if isinstance(v, float) else str(v)
            ls = fmt(lim, ".6g") if isinstance(lim, float) else str(lim)
            log(f"FAIL {r['scene']}: {m}: {vs} {op} {ls}".rstrip())
    shot_ok = True
    if not args.no_screenshot:
        if not shutil.which(args.chromium):
            log("FAIL screenshot test: chromium not found (apt-get install chromium)")
            shot_ok = False
        else:
            shot_ok, msg = screenshot_test(report, args.out, args.chromium)
            log(("screenshot test: " if shot_ok else "FAIL screenshot test: ") + msg)
    log(f"validate: {len(results) - len(failed)} of {len(results)} scenes pass")
    return 1 if failed or not shot_ok else 0


if __name__ == "__main__":
    sys.exit(main())
