#!/usr/bin/env python3
"""metrics_ref.py - build/imgcmp against the reference implementations.

    python3 tests/metrics_ref.py IMGCMP [--pair REF TEST]... [--render SCENE.pov]...

Compares imgcmp's LDR-FLIP and HDR-FLIP with NVIDIA's flip-evaluator (mean within 1e-5,
every pixel within 1e-3, the HDR exposure range within 1e-5), its SSIM with scikit-image's
structural_similarity in Wang's settings (within 1e-6), and PSNR, RMSE, relMSE and the
luminance change with direct numpy formulas, on synthetic pairs, on any --pair of .exr or
.png files, and on POV-Ray renders of each --render scene (96x72, without and with
antialiasing, as EXR and as PNG). Also checks that imgcmp refuses pairs of different sizes,
of different kinds, and EXR files without a G channel, naming the problem.

Prints one line per failure and "metrics_ref: N checks, M failed"; the exit status is 1
when anything failed.
"""
import json
import os
import struct
import subprocess
import sys
import tempfile

import numpy as np
import flip_evaluator as flip
from skimage.metrics import structural_similarity, peak_signal_noise_ratio


class Checks:
    def __init__(self):
        self.count = 0
        self.failed = 0

    def near(self, what, got, expected, tol):
        self.count += 1
        ok = got is not None and expected is not None and abs(got - expected) <= tol
        if not ok:
            self.failed += 1
            print(f"FAIL {what}: got {got}, expected {expected}, tolerance {tol}")
        return ok

    def true(self, what, cond):
        self.count += 1
        if not cond:
            self.failed += 1
            print(f"FAIL {what}")
        return cond


def write_pfm(path, img):
    h, w, _ = img.shape
    with open(path, "wb") as f:
        f.write(b"PF\n%d %d\n-1.0\n" % (w, h))
        f.write(np.ascontiguousarray(np.flipud(img), dtype="<f4").tobytes())


def read_pfm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(b"\n", 3)
    w, h = map(int, parts[1].split())
    scale = float(parts[2])
    arr = np.frombuffer(parts[3], dtype="<f4" if scale < 0 else ">f4").reshape(h, w, 3)
    return np.flipud(arr)[..., 0].astype(np.float64)


def write_exr_rb(path, w, h):
    """An uncompressed scanline OpenEXR file with float channels B and R only (no G)."""
    def attr(name, typ, payload):
        return name.encode() + b"\0" + typ.encode() + b"\0" + struct.pack("<i", len(payload)) + payload
    chans = b"".join(c.encode() + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in "BR") + b"\0"
    box = struct.pack("<4i", 0, 0, w - 1, h - 1)
    header = (struct.pack("<ii", 20000630, 2) + attr("channels", "chlist", chans) +
              attr("compression", "compression", b"\0") + attr("dataWindow", "box2i", box) +
              attr("displayWindow", "box2i", box) + attr("lineOrder", "lineOrder", b"\0") +
              attr("pixelAspectRatio", "float", struct.pack("<f", 1.0)) +
              attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0)) +
              attr("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0")
    line = struct.pack("<%df" % (2 * w), *([0.5] * (2 * w)))
    block = [struct.pack("<ii", y, len(line)) + line for y in range(h)]
    first = len(header) + 8 * h
    offsets = struct.pack("<%dQ" % h, *[first + y * len(block[0]) for y in range(h)])
    with open(path, "wb") as f:
        f.write(header + offsets + b"".join(block))


def srgb_encode(x):
    x = np.clip(x, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def luma(a):
    return 0.2126 * a[..., 0] + 0.7152 * a[..., 1] + 0.0722 * a[..., 2]


class Runner:
    def __init__(self, imgcmp, tmp, checks):
        self.imgcmp, self.tmp, self.c, self.n = imgcmp, tmp, checks, 0

    def run(self, ref_path, test_path, *opts):
        raw = os.path.join(self.tmp, "flip.pfm")
        hraw = os.path.join(self.tmp, "hflip.pfm")
        for p in (raw, hraw):
            if os.path.exists(p):
                os.remove(p)
        cmd = [self.imgcmp, ref_path, test_path, "--json", "--flip-raw", raw, "--hdr-flip-raw", hraw, *opts]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if not self.c.true(f"{' '.join(cmd)} exits 0 ({out.stderr.strip()})", out.returncode == 0):
            return None, None, None
        res = json.loads(out.stdout)
        return res, read_pfm(raw), (read_pfm(hraw) if os.path.exists(hraw) else None)

    def files(self, ref, test):
        self.n += 1
        a = os.path.join(self.tmp, f"r{self.n}.pfm")
        b = os.path.join(self.tmp, f"t{self.n}.pfm")
        write_pfm(a, ref)
        write_pfm(b, test)
        return a, b

    def flip_case(self, name, ref, test, mode, opts, **kw):
        """ref/test: arrays written as PFM; opts: imgcmp options; kw: flip.evaluate options."""
        a, b = self.files(ref, test)
        res, m, hm = self.run(a, b, *opts)
        if res is None:
            return None
        e, mean, params = flip.evaluate(ref, test, mode, applyMagma=False, **kw)
        e = e[..., 0].astype(np.float64)
        if mode == "HDR":
            ours, ours_map = res["flip_hdr"], hm
            self.c.near(f"{name}: exposure start", res["hdr_exposure_start"], params["startExposure"], 1e-5)
            self.c.near(f"{name}: exposure stop", res["hdr_exposure_stop"], params["stopExposure"], 1e-5)
            self.c.near(f"{name}: exposure count", res["hdr_exposure_count"], params["numExposures"], 0)
        else:
            ours, ours_map = res["flip_ldr"], m
        self.c.near(f"{name}: FLIP mean", ours["mean"], float(mean), 1e-5)
        self.c.near(f"{name}: FLIP max per-pixel difference", float(np.max(np.abs(ours_map - e))), 0.0, 1e-3)
        self.c.near(f"{name}: FLIP max", ours["max"], float(e.max()), 1e-3)
        return res


def render_pairs(c, scene, tmp):
    """POV-Ray renders of scene (and the .inc files beside it): -A against +A0.3 +AM1 -J."""
    work = os.path.join(tmp, os.path.basename(scene)[:-4])
    os.makedirs(work, exist_ok=True)
    folder = os.path.dirname(scene)
    for f in os.listdir(folder):
        if f.endswith(".inc") or f == os.path.basename(scene):
            with open(os.path.join(folder, f), "rb") as src, open(os.path.join(work, f), "wb") as dst:
                dst.write(src.read())
    out = []
    for ext, flag in (("exr", "+FE"), ("png", "+FN")):
        names = []
        for tag, aa in (("a", ["-A"]), ("b", ["+A0.3", "+AM1", "-J"])):
            name = f"{tag}.{ext}"
            p = subprocess.run(["povray", "+I" + os.path.basename(scene), "+O" + name, flag, "+W96", "+H72",
                                "-D", "-V", "-GA", "-UA", *aa], cwd=work, capture_output=True, text=True)
            if not c.true(f"povray renders {scene} ({p.stderr.strip()[-200:]})", p.returncode == 0):
                return out
            names.append(os.path.join(work, name))
        out.append(tuple(names))
    return out


def synthetic():
    W, H = 48, 32
    y, x = np.mgrid[0:H, 0:W]
    ref = np.empty((H, W, 3))
    ref[..., 0] = (x + 0.5) / W
    ref[..., 1] = (y + 0.5) / H
    ref[..., 2] = 0.25 + 0.5 * (((x // 8) + (y // 8)) % 2)
    noise = 0.08 * ((((x * 37 + y * 91) % 17) / 16.0) - 0.5)
    test = np.clip(ref + noise[..., None], 0.0, 1.0)
    test[10:18, 30:38, :] = (1.0, 0.0, 0.0)
    ref, test = ref.astype(np.float32), test.astype(np.float32)
    disc = (x - 36) ** 2 + (y - 20) ** 2 < 16
    ref_h = 8.0 * ref.astype(np.float64) ** 2
    ref_h[disc] = 50.0
    test_h = 8.0 * test.astype(np.float64) ** 2
    test_h[disc] = 40.0
    return ref, test, ref_h.astype(np.float32), test_h.astype(np.float32)


def random_pair(rng, w, h, hdr):
    """A smooth image with edges, and a perturbed copy (noise, a shifted edge, a blob)."""
    y, x = np.mgrid[0:h, 0:w] / max(w, h)
    base = np.stack([0.5 + 0.4 * np.sin(6 * x + 2 * y + k) for k in range(3)], -1)
    base *= (((x * 7).astype(int) + (y * 5).astype(int)) % 2 * 0.6 + 0.4)[..., None]
    test = base + rng.normal(0.0, 0.03, base.shape)
    test[int(h * 0.3):int(h * 0.5), int(w * 0.6):int(w * 0.8)] *= (1.3, 0.7, 1.0)
    if hdr:
        base = 4.0 * base ** 2
        test = 4.0 * np.clip(test, 0, None) ** 2
        base[int(h * 0.7):int(h * 0.8), int(w * 0.2):int(w * 0.3)] = 30.0
        test[int(h * 0.7):int(h * 0.8), int(w * 0.2):int(w * 0.3)] = 25.0
    else:
        test = np.clip(test, 0.0, 1.0)
    return base.astype(np.float32), test.astype(np.float32)


def check_simple(c, name, res, ref_lin, test_lin, ref_enc, test_enc):
    """SSIM, PSNR, RMSE, relMSE and luminance against direct formulas (relative 1e-5 for
    those on linear values: imgcmp stores decoded values as float)."""
    r, t = ref_lin.astype(np.float64), test_lin.astype(np.float64)
    re, te = ref_enc.astype(np.float64), test_enc.astype(np.float64)
    ssim = structural_similarity(luma(re), luma(te), data_range=1.0, gaussian_weights=True,
                                 sigma=1.5, use_sample_covariance=False)
    c.near(f"{name}: SSIM (scikit-image, Wang settings)", res["ssim"], float(ssim), 1e-6)
    if np.any(re != te):
        psnr = peak_signal_noise_ratio(re, te, data_range=1.0)
        c.near(f"{name}: PSNR (scikit-image)", res["psnr_8bit"], float(psnr), 1e-6 * abs(psnr))
    rmse = float(np.sqrt(np.mean((t - r) ** 2)))
    c.near(f"{name}: RMSE", res["rmse"], rmse, 1e-5 * max(rmse, 1e-6))
    v = ((t - r) ** 2 / (r ** 2 + 0.01)).ravel()
    rel = float(np.mean(v))
    c.near(f"{name}: relMSE", res["relmse"], rel, 1e-5 * max(rel, 1e-6))
    drop = v.size // 1000
    trim = float(np.mean(np.sort(v)[:v.size - drop]))
    c.near(f"{name}: relMSE trimmed", res["relmse_trimmed"], trim, 1e-5 * max(trim, 1e-6))
    lr, lt = float(np.mean(luma(r))), float(np.mean(luma(t)))
    c.near(f"{name}: luminance change %", res["lum_delta_pct"], 100 * (lt - lr) / lr, 1e-4)


def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__)
        return 2
    imgcmp, pairs, renders = args[0], [], []
    i = 1
    while i < len(args):
        if args[i] == "--pair" and i + 2 < len(args):
            pairs.append((args[i + 1], args[i + 2]))
            i += 3
        elif args[i] == "--render" and i + 1 < len(args):
            renders.append(os.path.abspath(args[i + 1]))
            i += 2
        else:
            print(f"metrics_ref: unknown argument {args[i]}")
            return 2
    c = Checks()
    with tempfile.TemporaryDirectory(dir="/tmp") as tmp:   # POV-Ray writes only to /tmp and .
        run = Runner(imgcmp, tmp, c)
        for scene in renders:
            pairs += render_pairs(c, scene, tmp)
        ref, test, ref_h, test_h = synthetic()

        # the synthetic pair of the check values, in every mode
        res = run.flip_case("synthetic LDR sRGB", ref, test, "LDR", ["--encoded", "--no-hdr"])
        if res:
            check_simple(c, "synthetic LDR sRGB", res, srgb_decode(ref), srgb_decode(test), ref, test)
        run.flip_case("synthetic LDR linear", ref, test, "LDR", ["--ldr-exact", "--no-hdr"], inputsRGB=False)
        run.flip_case("synthetic LDR 30 ppd", ref, test, "LDR", ["--encoded", "--no-hdr", "--ppd", "30"],
                      parameters={"ppd": 30.0})
        res = run.flip_case("synthetic HDR ACES", ref_h, test_h, "HDR", [])
        if res:
            check_simple(c, "synthetic HDR", res, ref_h, test_h,
                         np.round(srgb_encode(ref_h.astype(np.float64)) * 255) / 255,
                         np.round(srgb_encode(test_h.astype(np.float64)) * 255) / 255)
        run.flip_case("synthetic HDR Hable", ref_h, test_h, "HDR", ["--tonemapper", "hable"],
                      parameters={"tonemapper": "hable"})
        run.flip_case("synthetic HDR Reinhard", ref_h, test_h, "HDR", ["--tonemapper", "reinhard"],
                      parameters={"tonemapper": "reinhard"})
        run.flip_case("synthetic HDR fixed exposures", ref_h, test_h, "HDR", ["--exposures", "-3", "1", "5"],
                      parameters={"startExposure": -3.0, "stopExposure": 1.0, "numExposures": 5})
        rb, tb = ref_h.copy(), test_h.copy()
        rb[:20] = 0
        tb[:20] = 0
        run.flip_case("synthetic HDR dark median", rb, tb, "HDR", [])

        # random pairs of odd sizes, seeded
        rng = np.random.default_rng(20240611)
        for w, h in ((61, 37), (128, 96), (203, 151)):
            r, t = random_pair(rng, w, h, False)
            res = run.flip_case(f"random {w}x{h} LDR", r, t, "LDR", ["--encoded", "--no-hdr"])
            if res:
                check_simple(c, f"random {w}x{h} LDR", res, srgb_decode(r), srgb_decode(t), r, t)
            r, t = random_pair(rng, w, h, True)
            run.flip_case(f"random {w}x{h} HDR", r, t, "HDR", [])
            run.flip_case(f"random {w}x{h} LDR from linear", np.clip(r, 0, 1), np.clip(t, 0, 1), "LDR",
                          ["--ldr-exact", "--no-hdr"], inputsRGB=False)

        # renders given on the command line, as files, through the default (8-bit LDR) path
        for a, b in pairs:
            name = f"{os.path.basename(a)} vs {os.path.basename(b)}"
            res, m, hm = run.run(a, b)
            if res is None:
                continue
            ra, rb2 = flip.load(a).astype(np.float64), flip.load(b).astype(np.float64)
            if a.endswith(".exr"):
                ea = np.round(srgb_encode(ra) * 255) / 255
                eb = np.round(srgb_encode(rb2) * 255) / 255
                e, mean, params = flip.evaluate(ra, rb2, "HDR", applyMagma=False)
                c.near(f"{name}: HDR-FLIP mean", res["flip_hdr"]["mean"], float(mean), 1e-5)
                c.near(f"{name}: HDR-FLIP per pixel", float(np.max(np.abs(hm - e[..., 0]))), 0.0, 1e-3)
                lin_a, lin_b = ra, rb2
            else:
                ea, eb = ra, rb2
                lin_a, lin_b = srgb_decode(ra), srgb_decode(rb2)
            e, mean, _ = flip.evaluate(ea.astype(np.float32), eb.astype(np.float32), "LDR", applyMagma=False)
            c.near(f"{name}: LDR-FLIP mean", res["flip_ldr"]["mean"], float(mean), 1e-5)
            c.near(f"{name}: LDR-FLIP per pixel", float(np.max(np.abs(m - e[..., 0]))), 0.0, 1e-3)
            check_simple(c, name, res, lin_a, lin_b, ea, eb)

        # errors that must name the problem
        a, _ = run.files(ref, test)
        small = os.path.join(tmp, "small.pfm")
        write_pfm(small, ref[:16, :20])
        out = subprocess.run([imgcmp, a, small], capture_output=True, text=True)
        c.true("different sizes: exit status 2", out.returncode == 2)
        c.true(f"different sizes: message names both sizes ({out.stderr.strip()})",
               "48x32" in out.stderr and "20x16" in out.stderr)
        rb_exr = os.path.join(tmp, "rb.exr")
        write_exr_rb(rb_exr, 48, 32)
        out = subprocess.run([imgcmp, a.replace(".pfm", ".pfm"), rb_exr], capture_output=True, text=True)
        c.true("EXR without G: exit status 2", out.returncode == 2)
        c.true(f"EXR without G: message names the channel ({out.stderr.strip()})",
               "G" in out.stderr and "rb.exr" in out.stderr)
        png = os.path.join(tmp, "x.png")
        out = subprocess.run([imgcmp, a, a, "--maps", os.path.join(tmp, "m")], capture_output=True, text=True)
        c.true("identical pair: exit status 0", out.returncode == 0)
        out = subprocess.run([imgcmp, os.path.join(tmp, "m-ref.png"), a], capture_output=True, text=True)
        c.true(f"PNG against PFM: refused ({out.stderr.strip()})", out.returncode == 2 and "one kind" in out.stderr)
        out = subprocess.run([imgcmp, a, png], capture_output=True, text=True)
        c.true(f"missing file: refused, named ({out.stderr.strip()})", out.returncode == 2 and "x.png" in out.stderr)

    print(f"metrics_ref: {c.count} checks, {c.failed} failed")
    return 1 if c.failed else 0


def srgb_decode(c):
    c = np.clip(np.asarray(c, dtype=np.float64), 0.0, 1.0)
    return np.where(c <= 0.04045, c / 12.92, np.power((c + 0.055) / 1.055, 2.4))


if __name__ == "__main__":
    sys.exit(main())
