#!/usr/bin/env python3
"""samples.py - POV-Ray's own sample scenes (Debian's povray-examples) in POV-Ray and in rt.

    python3 validate/harness/samples.py [options]
    python3 validate/harness/samples.py --shard K/N --out DIR_K ...
    python3 validate/harness/samples.py --merge DIR_1 ... DIR_N --out DIR
    python3 validate/harness/samples.py --merge DIR --out DIR     (the report again, from DIR's results)

For every .pov of the installed samples (sorted by path; --only picks some), both renderers
get the same command line (OPTIONS below, the scene's folder as +L, run in a scratch folder
because Debian's POV-Ray writes only there), each under --timeout. An animation is rendered
as POV-Ray renders it without an ini file (clock 0, frame 0), unless the scene has an ini
file of its own name beside it that sets its frames or clock (Initial_Frame, Final_Frame,
Initial_Clock, Final_Clock): then both renderers get those and render its first frame alone
(+SF and +EF; as one frame is all that is compared), and its detail says so. A scene whose area lights have `jitter` (random sample
positions: POV-Ray differs from itself) is rendered by both from a copy without it, and its
detail says so. build/imgcmp compares rt's image with POV-Ray's. Each
scene ends as exactly one of OUTCOMES:

  matches        rt's image passes the same-settings gates of validate/harness/thresholds.toml
                 ([default] same_min_frac_within_half_step, same_max_frac_flip_above_half);
                 then both renderers also run harness.py's antialiasing ladder, for the
                 error-against-time chart
  differs        rt rendered, the gates fail: the figures and a FLIP map
  rejected       rt stopped with an error (exit status 1): its first message, file:line:column,
                 and the quoted construct of "'X' is not supported by rt"
  beyond         the scene needs more than a Whitted tracer (BEYOND: found as a keyword in the
                 scene or its includes, or named in rt's error), and rt did not match it
  approximation  rt rendered the scene without what is beyond a Whitted tracer (rt gets
                 --approximate and warns "approximation: ..." of each feature it left out):
                 never a match, whatever the figures
  povray-failed  POV-Ray exited non-zero, timed out or wrote no image
  rt-failed      rt crashed, was killed, timed out, exited with another status than 0 or 1, or
                 wrote no image: always a bug, and the run's exit status is 1

results.json, results.csv and report.html (checked in headless Chromium, as harness.py does)
go to --out. Times are the trace times each renderer reports (POV-Ray's "Trace Time", rt's
"Trace Time"), with the wall time of the whole process beside them. Both trace times leave out
the parse and the building of the bounds (POV-Ray's "Parse Time" and "Bounding Time", rt's
"Parse Time" and "Build Time") and the writing of the image: they time the rendering alone.

Speed pass: at the first size (160x120) both renderers trace in a few hundredths of a second,
where the figures are start-up and clock noise. So every matching scene is rendered again by
both, with the same options, at a size chosen from POV-Ray's first trace time so that POV-Ray
traces for about --speed-target seconds (the first size scaled by sqrt(target / its first trace's
processor time), at most
--speed-max-scale times; --speed-size WxH: one size for all; --speed-size off: no pass). The
ratio is POV-Ray's trace time over rt's, in processor seconds (each renderer reports the
CPU-seconds of its trace beside the wall time: on a shared machine the wall time stretches with
the load, the processor time much less); the wall-time ratio is kept beside it.

Sharding: --shard K/N renders every N-th scene of the sorted list from the K-th (1-based), so
the parts are disjoint, cover the list and hold a mix of folders; --merge joins the parts'
--out folders into one report (the parts must have been run with the same options;
the outcomes are decided again from the stored records, by this version's rules).
"""
import argparse
import concurrent.futures
import csv
import datetime
import json
import os
import re
import shlex
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from html import escape

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import harness  # noqa: E402

OUTCOMES = ["matches", "differs", "rejected", "beyond", "approximation", "povray-failed", "rt-failed"]
OUTCOME_LABEL = {"matches": "matches", "differs": "differs", "rejected": "rejected",
                 "beyond": "beyond Whitted", "approximation": "approximation",
                 "povray-failed": "POV-Ray failed", "rt-failed": "rt failed"}
# What a Whitted tracer cannot render: keyword -> what it stands for. Words are matched whole,
# outside comments and strings (no_radiosity, media_interaction are other words).
BEYOND = {"radiosity": "radiosity", "photons": "photons", "media": "media",
          "scattering": "media scattering", "subsurface": "subsurface scattering",
          "aperture": "focal blur"}
# The options both renderers get: the statistics stay on (the trace times), the rest is quiet.
OPTIONS = ["-D", "-V", "-UA", "-GD", "-GR", "-GW"]
SAME_GATES = ("same_min_frac_within_half_step", "same_max_frac_flip_above_half")
TIMING_KEYS = ("wall_s", "trace_s", "trace_cpu_s", "parse_s", "ladder_times_s")
LIBRARY = "/usr/share/povray-3.7/include"

RT_ERROR = re.compile(r"^rt: (?P<loc>[^:\n]+:\d+:\d+): (?P<msg>.*)$", re.M)
# The unsupported construct: the first quoted name in what is not supported ("'X' is not
# supported by rt", "'mandel' as a normal is not supported by rt"), of an identifier whose
# declaration was deferred in what it uses ("'Y' cannot be used: its declaration at F uses
# 'X', which is not supported by rt", the last of a chain), or a bare directive ("#macro").
RT_FEATURE = [re.compile(r".*uses (?P<w>.*?), which is not supported by rt"),   # the last "uses"
              re.compile(r"(?P<d>#\w+) is not supported by rt$"),
              re.compile(r"^(?P<w>.*?) is not supported by rt")]
RT_QUOTED = re.compile(r"(?<![A-Za-z])'([^']+)'")     # not an apostrophe ("a fog's")
# what --approximate left out: "rt: F:L:C: warning: approximation: 'media' (participating
# media, beyond a Whitted tracer) left out"
RT_APPROX = re.compile(r"^rt: (?:.*?: )?warning: approximation: (?P<what>.+?) \((?P<why>[^()]*), "
                       r"beyond a Whitted tracer\) left out$", re.M)
RT_OPTIONS = ["--approximate"]
RT_TRACE = re.compile(r"Trace Time:\s+([0-9.]+) s")
RT_PARSE = re.compile(r"Parse Time:\s+([0-9.]+) s")
POV_TRACE = re.compile(r"Trace Time:.*\(([0-9.]+) seconds\)")
# the trace's processor time: "(0.1 s) ... using 1 thread(s) with 0.09 CPU-seconds total" (POV-Ray),
# "Trace Time: 0.1 s  (1 thread, 0.09 CPU-seconds)" (rt)
POV_TRACE_CPU = re.compile(r"Trace Time:.*\([0-9.]+ seconds\)\s*\n\s*using \d+ thread\(s\) with ([0-9.]+) CPU-seconds")
RT_TRACE_CPU = re.compile(r"Trace Time:\s+[0-9.]+ s\s+\(\d+ threads?, ([0-9.]+) CPU-seconds\)")
POV_PARSE = re.compile(r"Parse Time:.*\(([0-9.]+) seconds\)")
POV_ERROR = re.compile(r"^File '(?P<file>[^']*)' line (?P<line>\d+):\s*(?P<msg>.*)$", re.M)


def log(msg):
    print(msg, flush=True)


def find_examples():
    """The installed samples' folder: dpkg's file list of povray-examples, else Debian's path."""
    try:
        p = subprocess.run(["dpkg", "-L", "povray-examples"], capture_output=True, text=True, timeout=60)
        for line in p.stdout.splitlines():
            if line.endswith("/examples") and os.path.isdir(line):
                return line
    except (OSError, subprocess.TimeoutExpired):
        pass
    return "/usr/share/doc/povray/examples"


def list_scenes(examples):
    """Every .pov under examples, as sorted paths relative to it, without .pov."""
    out = []
    for d, _, files in os.walk(examples):
        for f in files:
            if f.endswith(".pov"):
                out.append(os.path.relpath(os.path.join(d, f), examples)[:-4])
    return sorted(out)


def parse_shard(text):
    try:
        k, n = (int(v) for v in text.split("/"))
    except ValueError:
        raise SystemExit(f"samples: --shard {text}: expected K/N, e.g. 2/8")
    if not 1 <= k <= n:
        raise SystemExit(f"samples: --shard {text}: K must be 1..N")
    return k, n


def shard_of(scenes, k, n):
    return [s for i, s in enumerate(scenes) if i % n == k - 1]


def scene_id(scene):
    return scene.replace("/", "__")


# ---------------------------------------------------------------------------------------
# what a scene needs beyond Whitted


def strip_source(text):
    """The text with comments and strings blanked (newlines kept, so lines still count) and the
    #include names returned beside it."""
    out, includes, i, n = [], [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):     # POV-Ray's block comments nest
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"' and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            if re.search(r"#\s*include\s*$", text[max(0, i - 40):i]):
                includes.append(text[i + 1:j])
            out.append(" ")
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out), includes


def find_include(name, dirs):
    for d in dirs:
        for n in (name, name + ".inc") if "." not in os.path.basename(name) else (name,):
            p = n if os.path.isabs(n) else os.path.join(d, n)
            if os.path.isfile(p):
                return p
    return None


def scan_beyond(scene_file, libs):
    """['radiosity (file:line)', ...]: the BEYOND keywords in the scene and the files it includes."""
    found, seen, todo = [], set(), [scene_file]
    dirs = [os.path.dirname(scene_file), *libs]
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        try:
            with open(path, encoding="latin-1") as f:
                text, includes = strip_source(f.read())
        except OSError:
            continue
        for m in re.finditer(r"\b(" + "|".join(BEYOND) + r")\b", text):
            line = text.count("\n", 0, m.start()) + 1
            found.append(f"{BEYOND[m.group(1)]} ({path}:{line})")
        for inc in includes:
            p = find_include(inc, dirs)
            if p:
                todo.append(p)
    return found


# ---------------------------------------------------------------------------------------
# one render


ANIMATION_KEYS = {"initial_frame": "+KFI", "final_frame": "+KFF", "initial_clock": "+KI", "final_clock": "+KF"}


def animation_options(scene_file):
    """The animation options of the ini file of the scene's name beside it (its Initial_Frame,
    Final_Frame, Initial_Clock and Final_Clock; a key left without a value, as the portfolio's
    templates leave Final_Frame for their users to fill in, is left out), with +SF and +EF at
    the first frame; [] when there is none."""
    ini = os.path.splitext(scene_file)[0] + ".ini"
    found = {}
    try:
        with open(ini, encoding="latin-1") as f:
            for line in f:
                key, eq, value = line.split(";", 1)[0].partition("=")
                key, value = key.strip().lower(), value.strip()
                if eq and key in ANIMATION_KEYS and value:
                    found[key] = value
    except OSError:
        return []
    if not found:
        return []
    opts = [ANIMATION_KEYS[k] + v for k, v in found.items()]
    try:
        first = max(int(found.get("initial_frame", "1")), 0)   # POV-Ray's first frame
    except ValueError:
        return opts
    return opts + [f"+SF{first}", f"+EF{first}"]


def frame_files(cwd, out):
    """The files an animation's frame writes for the output name `out`: out's stem, the
    frame's number, out's extension."""
    stem, ext = os.path.splitext(out)
    pattern = re.compile(re.escape(stem) + r"\d+" + re.escape(ext))
    try:
        return [f for f in os.listdir(cwd) if pattern.fullmatch(f)]
    except OSError:
        return []


def render(who, program, scene_file, libdir, out, w, h, opts, cwd, timeout, threads):
    """Runs one renderer; returns its record: command, returncode, wall_s, trace_s, messages.
    An animation's frame (its number in the file name) is renamed to `out`."""
    cmd = [program, f"+I{scene_file}", f"+L{libdir}", f"+O{out}", "+FE", f"+W{w}", f"+H{h}",
           *OPTIONS, *opts, f"+WT{threads}"]
    r = {"command": shlex.join(cmd)}
    for f in [out, *frame_files(cwd, out)]:
        if os.path.exists(os.path.join(cwd, f)):
            os.remove(os.path.join(cwd, f))
    t0 = time.perf_counter()
    try:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, errors="replace", start_new_session=True)
    except OSError as e:
        r.update(returncode=127, wall_s=0.0, stderr=str(e), image=False)
        return r
    try:
        so, se = p.communicate(timeout=timeout)
        r["returncode"] = p.returncode
    except subprocess.TimeoutExpired:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:     # it ended just now
            pass
        so, se = p.communicate()
        r["returncode"], r["timed_out"] = p.returncode, timeout
    r["wall_s"] = round(time.perf_counter() - t0, 4)
    text = (so or "") + "\n" + (se or "")
    tr, pa = (RT_TRACE, RT_PARSE) if who == "rt" else (POV_TRACE, POV_PARSE)
    m = tr.search(text)
    if m:
        r["trace_s"] = float(m.group(1))
    m = pa.search(text)
    if m:
        r["parse_s"] = float(m.group(1))
    m = (RT_TRACE_CPU if who == "rt" else POV_TRACE_CPU).search(text)
    if m:
        r["trace_cpu_s"] = float(m.group(1))
    frames = frame_files(cwd, out)
    if not os.path.exists(os.path.join(cwd, out)) and len(frames) == 1:
        os.replace(os.path.join(cwd, frames[0]), os.path.join(cwd, out))
    r["image"] = os.path.exists(os.path.join(cwd, out)) and r["returncode"] == 0
    if who == "rt":
        r["approximations"] = [f"{m.group('what')} ({m.group('why')})" for m in RT_APPROX.finditer(text)]
    r["stderr"] = "\n".join(text.strip().splitlines()[-12:])
    return r


def rt_message(r):
    """rt's first error, its warnings passed over: (file:line:column, message, the unsupported
    construct or None; a macro that cannot be run counts as #macro)."""
    for m in RT_ERROR.finditer(r.get("stderr", "")):
        if m.group("msg").startswith("warning:"):
            continue
        f = next((x for x in (rx.search(m.group("msg")) for rx in RT_FEATURE) if x), None)
        if not f:
            return m.group("loc"), m.group("msg"), None
        if "d" in f.groupdict():
            return m.group("loc"), m.group("msg"), f.group("d")
        q = RT_QUOTED.search(f.group("w"))
        return m.group("loc"), m.group("msg"), q.group(1) if q else None
    return None, None, None


def pov_message(r):
    m = POV_ERROR.search(r.get("stderr", ""))
    if not m:
        return harness.tail(r.get("stderr", ""), 2)
    rest = r["stderr"][m.end():].lstrip("\n").splitlines()   # POV-Ray wraps its message
    msg = " ".join([m.group("msg").strip()] + [x.strip() for x in rest[:1]])
    return f"{m.group('file')}:{m.group('line')}: {msg}"


# ---------------------------------------------------------------------------------------
# one scene


# An area light's jitter moves its samples at random: two POV-Ray renders of such a scene
# differ from each other by about as much as either differs from an unjittered render, so no
# renderer can match one. `jitter` takes no value there; photons' `jitter 0.4` is left alone.
JITTER = re.compile(r"\bjitter\b(?!\s*[-+.0-9])")
# A rainbow's `jitter 0.01` is POV-Ray's random noise on its colour index: taken out too.
RAINBOW = re.compile(r"\brainbow\s*\{")
RAINBOW_JITTER = re.compile(r"\bjitter\s+[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def rainbow_jitter_off(code):
    """code with the jitter of its rainbow blocks taken out (newlines kept, so lines stay)."""
    out, i = [], 0
    for m in RAINBOW.finditer(code):
        if m.start() < i:
            continue
        depth, j = 1, m.end()
        while j < len(code) and depth:
            depth += {"{": 1, "}": -1}.get(code[j], 0)
            j += 1
        block = RAINBOW_JITTER.sub(lambda k: "\n" * k.group(0).count("\n"), code[m.start():j])
        out += [code[i:m.start()], block]
        i = j
    return "".join(out) + code[i:]


def without_jitter(scene_file, work):
    """The path of a copy of the scene in work with its area lights' and rainbows' jitter taken out, or
    None when its text (comments and strings aside) has none. The copy keeps the scene's
    name, and its folder stays the first library path, so its includes are found as before."""
    with open(scene_file, encoding="latin-1") as f:
        text = f.read()
    stripped = strip_source(text)[0]
    if not JITTER.search(stripped) and rainbow_jitter_off(stripped) == stripped:
        return None
    out, code, i, n = [], 0, 0, len(text)      # text[code:i] is code, not yet written
    while i < n:
        if text.startswith("//", i) or text.startswith("/*", i) or text[i] == '"':
            out.append(rainbow_jitter_off(JITTER.sub("", text[code:i])))
            if text.startswith("//", i):
                j = text.find("\n", i)
                j = n if j < 0 else j
            elif text[i] == '"':
                j = i + 1
                while j < n and text[j] != '"' and text[j] != "\n":
                    j += 2 if text[j] == "\\" else 1
                j = min(j + 1, n)
            else:                              # POV-Ray's block comments nest
                depth, j = 1, i + 2
                while j < n and depth:
                    if text.startswith("/*", j):
                        depth, j = depth + 1, j + 2
                    elif text.startswith("*/", j):
                        depth, j = depth - 1, j + 2
                    else:
                        j += 1
            out.append(text[i:j])
            code = i = j
        else:
            i += 1
    out.append(rainbow_jitter_off(JITTER.sub("", text[code:])))
    copy = os.path.join(work, "nojitter", os.path.basename(scene_file))
    os.makedirs(os.path.dirname(copy), exist_ok=True)
    with open(copy, "w", encoding="latin-1") as f:
        f.write("".join(out))
    return copy


def run_scene(args, scene, gates, workroot):
    scene_file = os.path.join(args.examples, scene + ".pov")
    libdir = os.path.dirname(scene_file)
    sid = scene_id(scene)
    work = os.path.join(workroot, sid)
    dest = os.path.join(args.out, "img", sid)
    for d in ("pov", "rt"):
        os.makedirs(os.path.join(work, d), exist_ok=True)
    os.makedirs(dest, exist_ok=True)
    rec = {"scene": scene, "beyond": scan_beyond(scene_file, [LIBRARY]), "images": {}}
    rendered = without_jitter(scene_file, work)
    if rendered:
        rec["jitter_off"] = True
    anim = animation_options(scene_file)
    if anim:
        rec["animation"] = anim
    w, h = args.width, args.height
    rec["pov"] = render("pov", args.povray, rendered or scene_file, libdir, "pov.exr", w, h, ["-A", *anim],
                        os.path.join(work, "pov"), args.timeout, args.threads)
    rec["rt"] = render("rt", args.rt, rendered or scene_file, libdir, "rt.exr", w, h, ["-A", *anim, *RT_OPTIONS],
                       os.path.join(work, "rt"), args.timeout, args.threads)
    if rendered:                       # the messages name the scene, not its copy (same lines)
        for who in ("pov", "rt"):
            rec[who]["stderr"] = rec[who]["stderr"].replace(rendered, scene_file)
    pov_exr, rt_exr = os.path.join(work, "pov", "pov.exr"), os.path.join(work, "rt", "rt.exr")
    try:
        if rec["pov"]["image"] and rec["rt"]["image"]:
            c = harness.imgcmp(args, pov_exr, rt_exr, maps=os.path.join(dest, "m"))
            for k in ("worst_tiles", "ref", "test"):     # the scratch folder's paths, and tiles unused
                c.pop(k, None)
            rec["compare"] = c
            rec["images"] = {"pov": "m-ref.png", "rt": "m-test.png", "flip": "m-flip.png", "diff": "m-diff.png"}
        elif rec["pov"]["image"]:
            harness.imgcmp(args, pov_exr, pov_exr, maps=os.path.join(work, "m"))
            shutil.copy(os.path.join(work, "m-ref.png"), os.path.join(dest, "pov.png"))
            rec["images"] = {"pov": "pov.png"}
        elif rec["rt"]["image"]:
            harness.imgcmp(args, rt_exr, rt_exr, maps=os.path.join(work, "m"))
            shutil.copy(os.path.join(work, "m-ref.png"), os.path.join(dest, "rt.png"))
            rec["images"] = {"rt": "rt.png"}
    except (RuntimeError, ValueError, OSError) as e:    # imgcmp failed or wrote no JSON
        rec["compare_error"] = str(e)
    classify(rec, gates)
    if rec["outcome"] == "matches" and args.ladder:
        ladder(args, rec, rendered or scene_file, libdir, work)
    if rec["outcome"] == "matches" and args.speed_size != "off":
        speed_pass(args, rec, rendered or scene_file, libdir, work)
    shutil.rmtree(work, ignore_errors=True)
    return rec


def classify(rec, gates):
    """Sets rec['rt_error'], rec['outcome'] and rec['detail'] (see OUTCOMES)."""
    rt, pov = rec["rt"], rec["pov"]
    loc, msg, feature = rt_message(rt)
    rec.pop("rt_error", None)
    if loc:
        rec["rt_error"] = {"location": loc, "message": msg, "feature": feature}
    err = rec.get("rt_error")
    if rt.get("timed_out") or rt["returncode"] not in (0, 1) or (rt["returncode"] == 1 and not err) \
            or (rt["returncode"] == 0 and not rt["image"]):
        why = (f"timed out after {rt['timed_out']} s" if rt.get("timed_out") else
               f"killed by signal {-rt['returncode']}" if rt["returncode"] < 0 else
               f"exit status {rt['returncode']}" + ("" if rt["returncode"] else ", no image"))
        rec["outcome"], rec["detail"] = "rt-failed", f"{why}: {harness.tail(rt.get('stderr', ''), 2)}"
    elif not pov["image"]:
        why = f"timed out after {pov['timed_out']} s" if pov.get("timed_out") else f"exit status {pov['returncode']}"
        also = f" (beyond Whitted: {rec['beyond'][0]})" if rec["beyond"] else ""
        rec["outcome"], rec["detail"] = "povray-failed", f"{why}: {pov_message(pov)}{also}"
    elif rt["returncode"] == 1:
        what = f"{err['location']}: {err['message']}"
        beyond = [b for b in BEYOND if err["feature"] == b] or rec["beyond"]
        if beyond:
            named = f"rt: {err['feature']}" if err["feature"] in BEYOND else rec["beyond"][0]
            rec["outcome"], rec["detail"] = "beyond", f"{named}; rt stopped at {what}"
        else:
            rec["outcome"], rec["detail"] = "rejected", what
    elif "compare" not in rec:
        rec["outcome"], rec["detail"] = "rt-failed", f"no comparison: {rec.get('compare_error', '')}"
    else:
        c = rec["compare"]
        within, above = c["frac_within_step"], c["flip_ldr"]["frac_above_half"]
        fails = []
        if within < gates["same_min_frac_within_half_step"]:
            fails.append(f"within one half-float step {100 * within:.3f} % < "
                         f"{100 * gates['same_min_frac_within_half_step']:.3f} %")
        if above > gates["same_max_frac_flip_above_half"]:
            fails.append(f"LDR-FLIP > 0.5 in {100 * above:.3f} % > {100 * gates['same_max_frac_flip_above_half']:.3f} %")
        if rt.get("approximations"):
            rec["outcome"], rec["detail"] = "approximation", "rt left out " + ", ".join(rt["approximations"]) \
                + "; " + ("; ".join(fails) if fails else "within the gates")
        elif not fails:
            rec["outcome"], rec["detail"] = "matches", f"LDR-FLIP mean {c['flip_ldr']['mean']:.5f}"
        elif rec["beyond"]:
            rec["outcome"], rec["detail"] = "beyond", f"{rec['beyond'][0]}; " + "; ".join(fails)
        else:
            rec["outcome"], rec["detail"] = "differs", "; ".join(fails)
    if rec.get("jitter_off") and "compare" in rec:
        rec["detail"] += " (both rendered with the area lights' and rainbows' jitter off: POV-Ray's is random)"
    if rec.get("animation"):
        rec["detail"] += " (the first frame of its ini file's animation: " + " ".join(rec["animation"]) + ")"
    pt, rtt = pov.get("trace_s"), rt.get("trace_s")
    rec["speedup"] = pt / rtt if rec["outcome"] in ("matches", "differs") and pt and rtt else None


def speed_size(args, pov_trace_s):
    """The speed pass's size: --speed-size, or the first size scaled so that POV-Ray traces for
    about --speed-target seconds (the time grows with the pixels), between 1 and
    --speed-max-scale times the first size."""
    if args.speed_size != "auto":
        return tuple(map(int, args.speed_size.lower().split("x")))
    k = (args.speed_target / max(pov_trace_s or 0.0, 0.001)) ** 0.5
    k = min(max(k, 1.0), args.speed_max_scale)
    return max(1, round(args.width * k)), max(1, round(args.height * k))


def ratio(a, b):
    return a / b if a and b else None


def speed_pass(args, rec, scene_file, libdir, work):
    """Both renderers again at the speed size, same options: rec['speed']."""
    w, h = speed_size(args, rec["pov"].get("trace_cpu_s") or rec["pov"].get("trace_s"))
    sp = {"width": w, "height": h}
    anim = rec.get("animation", [])
    for who, program, opts in (("pov", args.povray, ["-A", *anim]), ("rt", args.rt, ["-A", *anim, *RT_OPTIONS])):
        r = render(who, program, scene_file, libdir, "speed.exr", w, h, opts, os.path.join(work, who),
                   args.timeout, args.threads)
        sp[who] = {k: r.get(k) for k in ("trace_s", "trace_cpu_s", "parse_s", "wall_s", "returncode", "timed_out")
                   if r.get(k) is not None}
    sp["ratio"] = ratio(sp["pov"].get("trace_cpu_s"), sp["rt"].get("trace_cpu_s"))
    sp["ratio_wall"] = ratio(sp["pov"].get("trace_s"), sp["rt"].get("trace_s"))
    rec["speed"] = sp


def ladder(args, rec, scene_file, libdir, work):
    """harness.py's antialiasing ladder for a matching scene: error against wall time."""
    pseudo = {"renders": {}, "compare": {}}
    paths = {}
    for who, program in (("pov", args.povray), ("rt", args.rt)):
        for name, opts in harness.LADDER:
            r = render(who, program, scene_file, libdir, f"{name}.exr", args.width, args.height,
                       [*opts, *rec.get("animation", [])],
                       os.path.join(work, who), args.timeout, args.threads)
            if r["image"]:
                pseudo["renders"][f"{who}_{name}"] = {"median_s": r["wall_s"]}
                paths[f"{who}_{name}"] = os.path.join(work, who, f"{name}.exr")
    ref = paths.get(f"pov_{harness.POV_REF}")
    if not ref:
        return
    try:
        for key, p in paths.items():
            if key != f"pov_{harness.POV_REF}":
                pseudo["compare"][f"{key}~pov_ref"] = harness.imgcmp(args, ref, p)
    except (RuntimeError, ValueError, OSError) as e:
        rec["ladder_error"] = str(e)
        return
    harness.derive(pseudo)
    d = pseudo["derived"]
    rec["ladder"] = {k: d.get(k) for k in ("curve_pov", "curve_rt", "floor_pov_flip_ldr_mean",
                                           "equal_time_rt_flip", "equal_error_speedup")}
    rec["ladder"]["ladder_times_s"] = {k: v["median_s"] for k, v in pseudo["renders"].items()}


# ---------------------------------------------------------------------------------------
# outputs

CSV_FIELDS = ["scene", "outcome", "detail", "rt_error_location", "rt_missing_feature", "beyond",
              "flip_ldr_mean", "flip_ldr_max", "flip_ldr_frac_above_half", "frac_within_half_step",
              "lum_delta_pct", "ssim", "povray_trace_s", "rt_trace_s", "speedup", "povray_wall_s", "rt_wall_s",
              "speed_width", "speed_height", "speed_povray_trace_s", "speed_rt_trace_s",
              "speed_povray_trace_cpu_s", "speed_rt_trace_cpu_s", "speed_ratio", "speed_ratio_wall",
              "povray_returncode", "rt_returncode", "command_povray", "command_rt"]


def write_csv(path, results):
    with open(path + ".tmp", "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        wr.writeheader()
        for r in results:
            c, e, sp = r.get("compare"), r.get("rt_error") or {}, r.get("speed") or {}
            wr.writerow({"scene": r["scene"], "outcome": r["outcome"], "detail": r["detail"],
                         "rt_error_location": e.get("location"), "rt_missing_feature": e.get("feature"),
                         "beyond": "; ".join(r["beyond"][:3]),
                         "flip_ldr_mean": c and c["flip_ldr"]["mean"], "flip_ldr_max": c and c["flip_ldr"]["max"],
                         "flip_ldr_frac_above_half": c and c["flip_ldr"]["frac_above_half"],
                         "frac_within_half_step": c and c["frac_within_step"],
                         "lum_delta_pct": c and c["lum_delta_pct"], "ssim": c and c["ssim"],
                         "povray_trace_s": r["pov"].get("trace_s"), "rt_trace_s": r["rt"].get("trace_s"),
                         "speedup": r.get("speedup"), "povray_wall_s": r["pov"].get("wall_s"),
                         "rt_wall_s": r["rt"].get("wall_s"),
                         "speed_width": sp.get("width"), "speed_height": sp.get("height"),
                         "speed_povray_trace_s": sp.get("pov", {}).get("trace_s"),
                         "speed_rt_trace_s": sp.get("rt", {}).get("trace_s"),
                         "speed_povray_trace_cpu_s": sp.get("pov", {}).get("trace_cpu_s"),
                         "speed_rt_trace_cpu_s": sp.get("rt", {}).get("trace_cpu_s"),
                         "speed_ratio": sp.get("ratio"), "speed_ratio_wall": sp.get("ratio_wall"),
                         "povray_returncode": r["pov"]["returncode"],
                         "rt_returncode": r["rt"]["returncode"], "command_povray": r["pov"]["command"],
                         "command_rt": r["rt"]["command"]})
    os.replace(path + ".tmp", path)


def histogram(results):
    """[(feature, count, [scenes], most common location, count among the scenes beyond Whitted)]
    over the rejected scenes, most first; rejections without a quoted construct count under
    their message."""
    h, beyond = {}, {}
    for r in results:
        e = r.get("rt_error") or {}
        key = e.get("feature") or f"(other) {e.get('message', '')}"
        if r["outcome"] == "rejected":
            h.setdefault(key, []).append(r)
        elif r["outcome"] == "beyond" and e:
            beyond[key] = beyond.get(key, 0) + 1
    out = []
    for key, rs in h.items():
        locs = [x["rt_error"]["location"].rsplit(":", 1)[0] for x in rs]
        where = min(set(locs), key=lambda loc: (-locs.count(loc), loc))   # ties: the first by name
        out.append((key, len(rs), [x["scene"] for x in rs], f"{where} ({locs.count(where)}×)", beyond.get(key, 0)))
    return sorted(out, key=lambda t: (-t[1], t[0]))


def speed_summary(results):
    """The speed pass's ratios over the matching scenes that have one; without a speed pass, the
    first size's."""
    m = [r for r in results if r["outcome"] == "matches"]
    sp = [r for r in m if (r.get("speed") or {}).get("ratio")]
    if sp:
        s = sorted(r["speed"]["ratio"] for r in sp)
        worst = min(sp, key=lambda r: r["speed"]["ratio"])["scene"]
        basis = "speed pass, trace CPU-seconds"
    else:
        s = sorted(r["speedup"] for r in m if r.get("speedup"))
        worst = min((r for r in m if r.get("speedup")), key=lambda r: r["speedup"])["scene"] if s else None
        basis = "first size, trace wall time"
    if not s:
        return None
    return {"scenes": len(s), "median": statistics.median(s), "worst": s[0], "worst_scene": worst,
            "best": s[-1], "basis": basis}


CSS_EXTRA = """
.o-matches{background:#2e7d32;color:#fff} .o-rt-failed{background:#c62828;color:#fff}
.o-differs{background:#ef6c00;color:#fff} .o-rejected{background:#607d8b;color:#fff}
.o-beyond{background:#6a1b9a;color:#fff} .o-approximation{background:#00838f;color:#fff} .o-povray-failed{background:#8d6e63;color:#fff}
.badge{padding:1px 7px;border-radius:3px;font-weight:600;white-space:nowrap}
table.sum{min-width:900px} table.rows td{vertical-align:top;white-space:normal}
table.rows img{width:120px;height:90px;image-rendering:pixelated;border:1px solid #bbb}
.bar{background:#607d8b;height:12px;display:inline-block;vertical-align:middle}
.err{font-size:12px;max-width:420px;word-break:break-all}
"""


def shorten(text, meta):
    """Paths in messages, relative to the samples' folder; the standard includes as include/."""
    return text.replace(meta["examples"] + "/", "").replace(LIBRARY + "/", "include/")


def write_html(path, meta, results, outdir):
    order = {o: i for i, o in enumerate(["rt-failed", "differs", "matches", "approximation", "povray-failed", "rejected", "beyond"])}
    results = sorted(results, key=lambda r: (order[r["outcome"]], r["scene"]))
    counts = {o: sum(r["outcome"] == o for r in results) for o in OUTCOMES}
    folders = sorted({r["scene"].split("/")[0] for r in results})
    h = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>rt on POV-Ray's sample scenes</title>",
         f"<style>{harness.CSS}{CSS_EXTRA}</style></head><body>",
         "<h1>rt on POV-Ray's sample scenes</h1>",
         f"<p><b>{counts['matches']} of {len(results)} scenes match</b>, {counts['differs']} differ, "
         f"{counts['rejected']} rejected, {counts['beyond']} beyond Whitted, "
         f"{counts['approximation']} approximations (rendered without what is beyond Whitted), "
         f"{counts['povray-failed']} POV-Ray failed, <b>{counts['rt-failed']} rt failed</b>. "
         f"{meta['width']}x{meta['height']} pixels, −A, {meta['threads']} thread(s) per render, "
         f"{meta['jobs']} scene(s) at a time, timeout {meta['timeout_s']} s per render; "
         f"{'the longest part' if meta.get('merged_parts') else 'the run'} took {meta.get('run_wall_s', 0):.0f} s.</p>"
         "<table class='meta'>"]
    for k in ("date", "commit", "povray", "rt", "examples", "shards"):
        h.append(f"<tr><td>{k}</td><td>{escape(str(meta.get(k, '')))}</td></tr>")
    m = meta["machine"]
    h.append(f"<tr><td>machine</td><td>{escape(m['cpu'])}, {m['cores']} cores, {escape(m['system'])}</td></tr>")
    g = meta["gates"]
    h.append(f"<tr><td>gates</td><td>matches: at least {100 * g['same_min_frac_within_half_step']:.2f} % of the pixels "
             f"within one half-float step and at most {100 * g['same_max_frac_flip_above_half']:.2f} % with LDR-FLIP &gt; 0.5 "
             f"(the same-settings gates of {escape(meta['thresholds'])})</td></tr>")
    h.append(f"<tr><td>command</td><td><code>{escape(meta['command'])}</code></td></tr></table>")

    # the outcome badges come before the tables, within the screenshot test's view
    h.append("<p>" + " ".join(f"<span class='badge o-{o}'>{OUTCOME_LABEL[o]} {counts[o]}</span>"
                              for o in OUTCOMES) + "</p>")
    h.append("<h2>Coverage</h2><table class='sum'><tr><th>folder</th><th>scenes</th>" +
             "".join(f"<th>{OUTCOME_LABEL[o]}</th>" for o in OUTCOMES) + "</tr>")
    for f in folders + [None]:
        rs = [r for r in results if f is None or r["scene"].split("/")[0] == f]
        cells = "".join(f"<td>{sum(r['outcome'] == o for r in rs) or ''}</td>" for o in OUTCOMES)
        name = "<b>all</b>" if f is None else escape(f)
        h.append(f"<tr><td>{name}</td><td>{len(rs)}</td>{cells}</tr>")
    h.append("</table>")

    sp = speed_summary(results)
    h.append("<h2>Speed (matching scenes)</h2>")
    if sp:
        h.append(f"<p>POV-Ray's trace time over rt's ({escape(sp['basis'])}): median {sp['median']:.2f}×, "
                 f"worst {sp['worst']:.2f}× ({escape(sp['worst_scene'])}), best {sp['best']:.2f}× over "
                 f"{sp['scenes']} scene(s).</p><p class='meta'>Both trace times are the rendering alone: "
                 "POV-Ray's \"Trace Time\" leaves out its parse and bounding, rt's its parse and BVH build; "
                 "neither counts writing the image. The speed pass renders each matching scene again, "
                 "same options, at a size where POV-Ray traces for about "
                 f"{meta.get('speed_target_s')} s (column speed pass); its ratio is of the processor "
                 "seconds each renderer reports for its trace (on a shared machine the wall time stretches "
                 "with the load), the wall-time ratio in brackets.</p>")
    else:
        h.append("<p>no matching scene with both trace times</p>")

    hist = histogram(results)
    h.append("<h2>First missing feature (rejected scenes)</h2><p class='meta'>The construct quoted in rt's "
             "first \"'X' is not supported by rt\" error, per rejected scene; the file where it was met most often "
             "beside it. Scenes beyond Whitted are not counted here; the last column says in how many of them rt "
             "stopped at the same construct.</p><table class='small'>"
             "<tr><th>feature</th><th>scenes</th><th></th><th>met most in</th><th>beyond Whitted</th></tr>")
    top = hist[0][1] if hist else 1
    for key, n, scenes, where, nb in hist:
        h.append(f"<tr><td style='text-align:left'>{escape(shorten(key, meta))}</td><td>{n}</td>"
                 f"<td style='text-align:left'><span class='bar' style='width:{max(2, 300 * n // top)}px' "
                 f"title='{escape(', '.join(scenes))}'></span></td><td style='text-align:left'>{escape(shorten(where, meta))}</td><td>{nb or ''}</td></tr>")
    h.append("</table>")

    charts = [r for r in results if r.get("ladder")]
    if charts:
        h.append("<h2>Error against time (matching scenes)</h2><p class='meta'>harness.py's antialiasing ladder "
                 "(−A, +A0.3 +AM1, +AM2 +R2..R4, all −J) in both renderers, LDR-FLIP against POV-Ray's +AM2 +R4 "
                 "image, wall time of the whole process; the dashed red line is POV-Ray's own error at +A0.3.</p>"
                 "<div style='display:flex;gap:20px;flex-wrap:wrap'>")
        for r in charts:
            L = r["ladder"]
            h.append(f"<div><b>{escape(r['scene'])}</b><br>" +
                     harness.svg_chart({"curve_pov": L["curve_pov"], "curve_rt": L["curve_rt"]},
                                       L.get("floor_pov_flip_ldr_mean")) +
                     f"<br><span class='meta'>equal-error speed-up {harness.fmt(L.get('equal_error_speedup'), '.2f')}×</span></div>")
        h.append("</div>")

    h.append("<h2>Scenes</h2><table class='sum rows'><tr><th>scene</th><th>outcome</th><th>POV-Ray</th><th>rt</th>"
             "<th>FLIP map</th><th>LDR-FLIP<br>mean</th><th>&gt;0.5</th><th>within<br>½ step</th>"
             "<th>trace POV-Ray<br>/ rt (s)</th><th>speed-up</th><th>speed pass: size,<br>trace CPU POV-Ray / rt (s)</th>"
             "<th>speed pass<br>ratio (wall)</th><th>detail</th></tr>")
    for r in results:
        dest = os.path.join(outdir, "img", scene_id(r["scene"]))

        def img(k):
            p = os.path.join(dest, r["images"].get(k, "-"))
            return f"<img src='{harness.data_uri(p)}'>" if k in r["images"] and os.path.exists(p) else ""
        c = r.get("compare")
        pt, rtt = r["pov"].get("trace_s"), r["rt"].get("trace_s")
        sp = r.get("speed")
        if sp:
            spc = (f"{sp['width']}x{sp['height']}: {harness.fmt(sp['pov'].get('trace_cpu_s'), '.3f')} / "
                   f"{harness.fmt(sp['rt'].get('trace_cpu_s'), '.3f')}")
            spr = (f"{harness.fmt(sp.get('ratio'), '.2f')}× ({harness.fmt(sp.get('ratio_wall'), '.2f')}×)")
        else:
            spc = spr = "–"
        h.append(f"<tr id='s-{scene_id(r['scene'])}'><td>{escape(r['scene'])}</td>"
                 f"<td><span class='badge o-{r['outcome']}'>{OUTCOME_LABEL[r['outcome']]}</span></td>"
                 f"<td>{img('pov')}</td><td>{img('rt')}</td><td>{img('flip')}</td>"
                 f"<td>{harness.fmt(c and c['flip_ldr']['mean'])}</td>"
                 f"<td>{harness.pct(c and c['flip_ldr']['frac_above_half'])}</td>"
                 f"<td>{harness.pct(c and c['frac_within_step'], '.2f')}</td>"
                 f"<td>{harness.fmt(pt, '.3f')} / {harness.fmt(rtt, '.3f')}</td>"
                 f"<td>{harness.fmt(pt / rtt, '.2f') + '×' if pt and rtt else '–'}</td>"
                 f"<td>{escape(spc)}</td><td>{escape(spr)}</td>"
                 f"<td class='err'>{escape(shorten(r['detail'], meta))}</td></tr>")
    h.append("</table><p class='meta'>All numbers are in results.json and results.csv beside this page.</p></body></html>")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(h))
    os.replace(path + ".tmp", path)


def finish(args, meta, results):
    results = sorted(results, key=lambda r: r["scene"])
    meta["counts"] = {o: sum(r["outcome"] == o for r in results) for o in OUTCOMES}
    meta["speed"] = speed_summary(results)
    meta["histogram"] = [{"feature": k, "scenes": n, "met_most_in": w, "beyond_whitted_scenes": nb}
                         for k, n, _, w, nb in histogram(results)]
    tmp = os.path.join(args.out, "results.json.tmp")
    with open(tmp, "w") as f:
        json.dump({"meta": meta, "scenes": results}, f, indent=1)
    os.replace(tmp, os.path.join(args.out, "results.json"))
    write_csv(os.path.join(args.out, "results.csv"), results)
    report = os.path.join(args.out, "report.html")
    write_html(report, meta, results, args.out)
    log(f"samples: wrote {os.path.join(args.out, 'results.json')}, results.csv, report.html")
    c = meta["counts"]
    log("samples: " + ", ".join(f"{OUTCOME_LABEL[o]} {c[o]}" for o in OUTCOMES) + f" of {len(results)}")
    for k, n, _, w, _ in histogram(results)[:10]:
        log(f"  first missing: {shorten(k, meta):24s} {n:4d}   (most in {shorten(w, meta)})")
    if meta["speed"]:
        s = meta["speed"]
        log(f"samples: speed-up (POV-Ray trace time / rt's, {s['basis']}) over {s['scenes']} matching scene(s): "
            f"median {s['median']:.2f}x, worst {s['worst']:.2f}x ({s['worst_scene']})")
    bad = False
    for r in results:
        if r["outcome"] == "rt-failed":
            log(f"FAIL {r['scene']}: rt failed: {r['detail']}")
            bad = True
        elif args.expect_match and r["outcome"] != "matches":
            log(f"FAIL {r['scene']}: expected to match, {OUTCOME_LABEL[r['outcome']]}: {r['detail']}")
            bad = True
    if not args.no_screenshot:
        if not shutil.which(args.chromium):
            log("FAIL screenshot test: chromium not found (apt-get install chromium)")
            bad = True
        else:
            ok, msg = harness.screenshot_test(report, args.out, args.chromium)
            log(("screenshot test: " if ok else "FAIL screenshot test: ") + msg)
            bad = bad or not ok
    log(f"samples: {c['matches']} of {len(results)} scenes match, {c['rt-failed']} rt failures")
    return 1 if bad else 0


def merge(args):
    """Joins the parts' results and images into args.out."""
    metas, results = [], []
    for d in args.merge:
        try:
            with open(os.path.join(d, "results.json")) as f:
                part = json.load(f)
        except (OSError, ValueError) as e:
            raise SystemExit(f"samples: --merge {d}: {e}")
        metas.append(part["meta"])
        results += part["scenes"]
        if os.path.abspath(d) != args.out:
            for r in part["scenes"]:
                src = os.path.join(d, "img", scene_id(r["scene"]))
                if os.path.isdir(src):
                    shutil.copytree(src, os.path.join(args.out, "img", scene_id(r["scene"])), dirs_exist_ok=True)
    same = ("width", "height", "options", "gates", "examples", "timeout_s", "threads", "ladder", "selection",
            "speed_size", "speed_target_s", "speed_max_scale")
    for m, d in zip(metas[1:], args.merge[1:]):
        diff = [k for k in same if m.get(k) != metas[0].get(k)]
        if diff:
            raise SystemExit(f"samples: --merge: {d} was run with other {', '.join(diff)} than {args.merge[0]}")
    names = [r["scene"] for r in results]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise SystemExit(f"samples: --merge: scenes in more than one part: {', '.join(dup[:5])}")
    shards = sorted(m.get("shard") or "1/1" for m in metas)
    n = {s.split("/")[1] for s in shards}
    if len(n) != 1 or sorted(int(s.split("/")[0]) for s in shards) != list(range(1, int(n.pop()) + 1)):
        raise SystemExit(f"samples: --merge: the parts are shards {', '.join(shards)}, not all of 1..N of one N")
    for r in results:       # the outcomes again from the records, with this version's rules
        classify(r, metas[0]["gates"])
    meta = dict(metas[0])
    if len(metas) > 1:      # one part: the report is rewritten from its results
        meta["shard"] = None
        meta["shards"] = f"merged from {len(metas)} parts ({', '.join(args.merge)})"
        meta["run_wall_s"] = max(m.get("run_wall_s", 0) for m in metas)
        meta["merged_parts"] = len(metas)
        meta["date"] = max(m["date"] for m in metas)
    return finish(args, meta, results)


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rt", default=os.path.join(root, "build", "rt"))
    ap.add_argument("--imgcmp", default=os.path.join(root, "build", "imgcmp"))
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--chromium", default=shutil.which("chromium") or shutil.which("chromium-browser") or "chromium")
    ap.add_argument("--examples", default=None, help="the samples' folder (default: povray-examples' files)")
    ap.add_argument("--thresholds", default=os.path.join(root, "validate", "harness", "thresholds.toml"))
    ap.add_argument("--out", default=os.path.join(root, "build", "samples"))
    ap.add_argument("--size", default="160x120")
    ap.add_argument("--timeout", type=float, default=120, help="seconds per render, each renderer (default 120)")
    ap.add_argument("--threads", type=int, default=1, help="+WT for both renderers (default 1)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="scenes at a time (default: the cores)")
    ap.add_argument("--only", default="", help="comma-separated scenes, e.g. interior/atten1,objects/blob1a")
    ap.add_argument("--shard", default="", help="K/N: the K-th of N parts of the sorted list")
    ap.add_argument("--merge", nargs="+", metavar="DIR", help="join these parts' --out folders into --out")
    ap.add_argument("--no-ladder", dest="ladder", action="store_false",
                    help="no antialiasing ladder for matching scenes")
    ap.add_argument("--speed-size", default="auto",
                    help="the speed pass's size: auto (per scene, see --speed-target), WxH, or off")
    ap.add_argument("--speed-target", type=float, default=1.0,
                    help="auto: POV-Ray's trace time to aim at, seconds (default 1)")
    ap.add_argument("--speed-max-scale", type=float, default=12,
                    help="auto: at most this many times the first size per side (default 12)")
    ap.add_argument("--expect-match", action="store_true", help="every scene must match (the make test subset)")
    ap.add_argument("--no-screenshot", action="store_true")
    args = ap.parse_args()
    args.out = os.path.abspath(args.out)
    args.width, args.height = map(int, args.size.lower().split("x"))
    if args.speed_size not in ("auto", "off") and not re.fullmatch(r"\d+x\d+", args.speed_size.lower()):
        raise SystemExit(f"samples: --speed-size {args.speed_size}: expected auto, off or WxH")
    if not args.speed_target > 0 or not args.speed_max_scale >= 1:
        raise SystemExit("samples: --speed-target must be > 0 and --speed-max-scale >= 1")
    os.makedirs(args.out, exist_ok=True)
    if args.merge:
        return merge(args)
    default, _, digest = harness.load_thresholds(args.thresholds)
    gates = {k: default[k] for k in SAME_GATES}
    for tool in (args.rt, args.imgcmp):
        if not os.access(tool, os.X_OK):
            raise SystemExit(f"samples: {tool} is missing (make validate-samples builds it)")
    if not shutil.which(args.povray):
        raise SystemExit(f"samples: {args.povray} not found (apt-get install povray)")
    args.examples = os.path.abspath(args.examples or find_examples())
    scenes = list_scenes(args.examples)
    if not scenes:
        raise SystemExit(f"samples: no .pov scenes under {args.examples} (apt-get install povray-examples)")
    if args.only:
        want = [s[:-4] if s.endswith(".pov") else s for s in args.only.split(",")]
        unknown = [s for s in want if s not in scenes]
        if unknown:
            raise SystemExit(f"samples: no scene {', '.join(unknown)} under {args.examples}")
        scenes = sorted(set(want))
    selection = len(scenes)
    k, n = parse_shard(args.shard) if args.shard else (1, 1)
    scenes = shard_of(scenes, k, n)
    meta = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "commit": harness.git_commit(root), "povray": harness.version_of([args.povray, "--version"]),
        "rt": harness.version_of([args.rt, "--version"]), "examples": args.examples,
        "machine": harness.machine_info(args.threads), "width": args.width, "height": args.height,
        "options": OPTIONS + ["-A"], "threads": args.threads, "jobs": args.jobs, "timeout_s": args.timeout,
        "gates": gates, "thresholds": os.path.relpath(args.thresholds, root), "thresholds_sha256": digest,
        "ladder": args.ladder, "selection": f"{args.only or 'all'} ({selection} scenes)",
        "shard": f"{k}/{n}" if args.shard else None, "shards": args.shard or "one part",
        "command": shlex.join(sys.argv), "timing": "trace time reported by each renderer (the rendering alone: "
        "no parse, no bounds or BVH build, no image writing); trace_cpu_s: its processor seconds; wall_s: the whole process",
        "speed_size": args.speed_size, "speed_target_s": args.speed_target, "speed_max_scale": args.speed_max_scale,
    }
    log(f"samples: {len(scenes)} scenes of {args.examples} at {args.width}x{args.height} -A, "
        f"{args.jobs} at a time" + (f", shard {k}/{n}" if args.shard else ""))
    workroot = tempfile.mkdtemp(prefix="rt-samples-", dir="/tmp")   # POV-Ray writes only to /tmp and .
    t0 = time.perf_counter()
    results = []
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as ex:
            futs = {ex.submit(run_scene, args, s, gates, workroot): s for s in scenes}
            for i, fut in enumerate(concurrent.futures.as_completed(futs), 1):
                r = fut.result()
                results.append(r)
                log(f"  [{i:3d}/{len(scenes)}] {r['scene']:34s} {OUTCOME_LABEL[r['outcome']]:15s} "
                    f"{r['pov'].get('wall_s', 0):6.2f} s / {r['rt'].get('wall_s', 0):6.2f} s  {shorten(r['detail'], meta)[:110]}")
    finally:
        shutil.rmtree(workroot, ignore_errors=True)
    meta["run_wall_s"] = round(time.perf_counter() - t0, 1)
    return finish(args, meta, results)


if __name__ == "__main__":
    sys.exit(main())
