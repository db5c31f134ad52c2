"""The lecture's pictures with numbers (`make figures`): examples/render.c at equal samples
per pixel and at equal time, each image's RMSE against a high-sample reference rendered
by the same program (cached), and its render time.

(a) glossy reflection without and with importance sampling (uniform hemisphere vs the
    BRDF lobe), at the lecture's 5 and 75 samples per pixel, full scene (sky and light);
(b) direct light from the spherical area source alone (no sky): hemisphere sampling vs
    light sampling (the cone the light subtends) vs MIS (power heuristic).

Writes docs/images/*.png, docs/images/figures.md and figures.json, and the README's block
between the figures markers.  Python 3 standard library only.
"""
import argparse
import hashlib
import json
import os
import re
import statistics
import struct
import subprocess
import sys
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
W, H, SEED, THREADS = 160, 120, 7, 1  # one thread: cleaner times on a shared machine
REF_SPP = 4096  # MIS, rendered on 2 threads (its time is not reported)
REPEATS = 3     # each timed render runs this many times; the median time is reported
CALIBRATE_SPP = 64  # time per sample of each strategy, from a render of this many spp

# (id, title, scene, strategies, equal-spp counts, the equal-time budget's render)
COMPARISONS = [
    ("a", "Glossy reflection: uniform hemisphere vs BRDF-lobe importance sampling", "full",
     ["uniform", "cosine", "brdf", "mis"], [5, 75], ("uniform", 75)),
    ("b", "Direct light from the area sources: hemisphere vs light sampling vs MIS", "area",
     ["uniform", "light", "mis"], [16], ("mis", 64)),
]
IMAGES = {"a": ["uniform", "brdf"], "b": ["uniform", "light", "mis"]}


def render(exe, scene, strategy, spp, ref=None, png=None, pfm=None, repeats=1, threads=THREADS):
    cmd = [exe, "--scene", scene, "--strategy", strategy, "--spp", str(spp), "--seed", str(SEED),
           "--width", str(W), "--height", str(H), "--threads", str(threads)]
    if ref:
        cmd += ["--ref", ref]
    runs = []
    for k in range(repeats):
        extra = (["--png", png] if png else []) + (["--pfm", pfm] if pfm else []) if k == 0 else []
        out = subprocess.run(cmd + extra, check=True, capture_output=True, text=True).stdout
        runs.append(json.loads(out))
    res = runs[0]
    res["seconds"] = statistics.median(r["seconds"] for r in runs)
    res["cpu_seconds"] = statistics.median(r["cpu_seconds"] for r in runs)
    return res


def recompress_png(path):
    """The renderer writes stored (uncompressed) deflate blocks; recompress for the repo."""
    data = open(path, "rb").read()
    pos, chunks = 8, []
    while pos < len(data):
        n, = struct.unpack(">I", data[pos:pos + 4])
        chunks.append((data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]))
        pos += 12 + n
    raw = zlib.decompress(b"".join(d for t, d in chunks if t == b"IDAT"))
    out = [b"\x89PNG\r\n\x1a\n"]
    for t, d in [(t, d) for t, d in chunks if t == b"IHDR"] + [(b"IDAT", zlib.compress(raw, 9)), (b"IEND", b"")]:
        out.append(struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF))
    open(path, "wb").write(b"".join(out))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renderer", default=os.path.join(ROOT, "build", "render", "render"))
    ap.add_argument("--cache", default=os.path.join(ROOT, "build", "render"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "images"))
    ap.add_argument("--readme", default=os.path.join(ROOT, "README.md"))
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.cache, exist_ok=True)
    rows = []
    for cid, title, scene, strategies, spps, (budget_strategy, budget_spp) in COMPARISONS:
        # the cache key holds a hash of render.c: an edited scene gets a new reference
        src = hashlib.sha1(open(os.path.join(ROOT, "examples", "render.c"), "rb").read()).hexdigest()[:12]
        ref = os.path.join(args.cache, "ref_%s_%s_%dx%d_seed%d_mis%d.pfm" % (src, scene, W, H, SEED + 1, REF_SPP))
        if not os.path.exists(ref):  # another seed than the images', so its noise is independent
            print("figures: rendering the reference %s (once, cached)" % ref, flush=True)
            cmd = [args.renderer, "--scene", scene, "--strategy", "mis", "--spp", str(REF_SPP),
                   "--seed", str(SEED + 1), "--width", str(W), "--height", str(H), "--threads", "2",
                   "--pfm", ref + ".tmp", "--png", os.path.join(args.out, "%s_reference.png" % cid)]
            subprocess.run(cmd, check=True, capture_output=True)
            os.replace(ref + ".tmp", ref)
            recompress_png(os.path.join(args.out, "%s_reference.png" % cid))
        per_spp = {}
        for spp in spps:
            for s in strategies:
                png = os.path.join(args.out, "%s_%s_%dspp.png" % (cid, s, spp)) if s in IMAGES[cid] else None
                r = render(args.renderer, scene, s, spp, ref=ref, png=png, repeats=REPEATS)
                if png:
                    recompress_png(png)
                r.update(comparison=cid, budget="equal spp", image=os.path.basename(png) if png else None)
                rows.append(r)
                print(json.dumps(r), flush=True)
        for s in strategies:  # time per sample, measured on a render long enough to time
            per_spp[s] = render(args.renderer, scene, s, CALIBRATE_SPP, repeats=REPEATS)["cpu_seconds"] / CALIBRATE_SPP
        budget = per_spp[budget_strategy] * budget_spp  # the equal-time budget, in seconds
        for s in strategies:
            spp = max(1, int(round(budget / per_spp[s])))
            png = os.path.join(args.out, "%s_%s_equal_time.png" % (cid, s)) if s in IMAGES[cid] else None
            r = render(args.renderer, scene, s, spp, ref=ref, png=png, repeats=REPEATS)
            if png:
                recompress_png(png)
            r.update(comparison=cid, budget="equal time (%.3f s CPU)" % budget,
                     image=os.path.basename(png) if png else None)
            rows.append(r)
            print(json.dumps(r), flush=True)
    with open(os.path.join(args.out, "figures.json"), "w") as f:
        json.dump({"width": W, "height": H, "seed": SEED, "threads": THREADS, "reference_spp": REF_SPP,
                   "repeats": REPEATS, "rows": rows}, f, indent=1)
    table = markdown(rows)
    with open(os.path.join(args.out, "figures.md"), "w") as f:
        f.write("# The lecture's pictures with numbers\n\nWritten by `make figures` (examples/figures.py).\n\n"
                + table)
    if args.readme and os.path.exists(args.readme):
        text = open(args.readme).read()
        new = re.sub(r"(<!-- figures:begin -->\n).*?(<!-- figures:end -->)",
                     lambda m: m.group(1) + table + m.group(2), text, flags=re.S)
        if new != text:
            open(args.readme, "w").write(new)
    return 0


def markdown(rows):
    noise = ", ".join("(%s) %.4f" % (r["comparison"], r["rmse"] * (r["spp"] / REF_SPP) ** 0.5) for r in rows
                      if r["strategy"] == "mis" and r["budget"] == "equal spp" and r["spp"] >= 16)
    lines = ["%dx%d pixels, seed %d, threads: %d; RMSE of the linear image (all pixels and channels) "
             "against a %d-spp MIS reference of another seed; CPU seconds of the render (one thread, "
             "so wall time too on an idle machine): median of %d renders. "
             "`light` and `mis` trace three rays per sample (one sample of each light, one BRDF sample; "
             "`light` two where there is no sky), the others one. Equal time: each strategy gets the spp "
             "that fits the budget by its time per sample (measured at %d spp). The reference's own noise, "
             "bounded by MIS's RMSE at equal spp times sqrt(spp / %d): %s.\n"
             % (W, H, SEED, THREADS, REF_SPP, REPEATS, CALIBRATE_SPP, REF_SPP, noise),
             "| figure | budget | strategy | spp | CPU s | RMSE | RMSE / uniform's |",
             "|---|---|---|---:|---:|---:|---:|"]
    for r in rows:
        uni = [q for q in rows if q["comparison"] == r["comparison"] and q["budget"] == r["budget"]
               and q["strategy"] == "uniform" and (q["budget"] != "equal spp" or q["spp"] == r["spp"])]
        lines.append("| (%s) %s | %s | %s | %d | %.3f | %.4f | %.3f |" % (
            r["comparison"], r["scene"], r["budget"], r["strategy"], r["spp"], r["cpu_seconds"], r["rmse"],
            r["rmse"] / uni[0]["rmse"]))
    return "\n".join(lines) + "\n\n"


if __name__ == "__main__":
    sys.exit(main())
