"""examples/render.c, the example renderer: it builds against only its listed modules,
renders tiny images that are finite and bit-identical for any thread count, and the
importance-sampled strategies beat uniform hemisphere sampling at equal spp."""
import os
import shutil
import subprocess

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.path.join(ROOT, "build", "render", "render")
W, H = 32, 24
STRATEGIES = ["uniform", "cosine", "brdf", "light", "mis"]

pytestmark = pytest.mark.skipif(shutil.which("make") is None or shutil.which("cc") is None,
                                reason="needs make and a C compiler")


@pytest.fixture(scope="module")
def renderer():
    subprocess.run(["make", "-s", "-C", ROOT, "build/render/render"], check=True, capture_output=True)
    return EXE


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline() == b"PF\n"
        w, h = map(int, f.readline().split())
        assert float(f.readline()) < 0  # little-endian
        data = np.frombuffer(f.read(), dtype="<f4")
    assert data.size == w * h * 3
    return data.reshape(h, w, 3)[::-1]


def render(exe, tmp_path, scene, strategy, spp, seed, threads=1, ref=None, name=None):
    pfm = tmp_path / ("%s.pfm" % (name or "%s_%s_%d_%d_%d" % (scene, strategy, spp, seed, threads)))
    cmd = [exe, "--scene", scene, "--strategy", strategy, "--spp", str(spp), "--seed", str(seed),
           "--width", str(W), "--height", str(H), "--threads", str(threads), "--pfm", str(pfm)]
    subprocess.run(cmd, check=True, capture_output=True)
    return pfm


def test_modules_line_is_the_only_list(renderer):
    """Including a module the MODULES: line does not name fails to compile."""
    src = open(os.path.join(ROOT, "examples", "render.c")).read()
    modules = [l for l in src.splitlines() if l.startswith(" * MODULES:")]
    assert len(modules) == 1 and "vmf" not in modules[0] and "rectangle" in modules[0]
    inc = os.path.join(ROOT, "build", "render", "include")
    assert sorted(os.listdir(os.path.join(inc, "mcwarp"))) == sorted(
        ["impl", "common.h", "status.h", "registry.h", "pcg32.h"] + ["%s.h" % m for m in modules[0].split(":")[1].split()])
    bad = subprocess.run(["cc", "-std=c99", "-fsyntax-only", "-I", inc, "-x", "c", "-"],
                         input='#include "mcwarp/vmf.h"\n', capture_output=True, text=True)
    assert bad.returncode != 0 and "vmf.h" in bad.stderr


@pytest.mark.parametrize("scene", ["full", "area"])
def test_finite_and_thread_count_independent(renderer, tmp_path, scene):
    for s in STRATEGIES:
        one = render(renderer, tmp_path, scene, s, 4, 3, threads=1)
        three = render(renderer, tmp_path, scene, s, 4, 3, threads=3)
        assert one.read_bytes() == three.read_bytes(), s  # bit for bit
        img = read_pfm(one)
        assert np.isfinite(img).all() and (img >= 0).all() and img.max() > 0, s
    # and the seed matters
    other = render(renderer, tmp_path, scene, "mis", 4, 4, threads=1)
    assert other.read_bytes() != render(renderer, tmp_path, scene, "mis", 4, 3).read_bytes()


def test_outputs_and_bad_options(renderer, tmp_path):
    png, ppm = tmp_path / "a.png", tmp_path / "a.ppm"
    subprocess.run([renderer, "--spp", "1", "--width", "8", "--height", "6", "--png", str(png),
                    "--ppm", str(ppm)], check=True, capture_output=True)
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR" and data.endswith(b"IEND\xaeB`\x82")
    import zlib
    raw = zlib.decompress(data[data.index(b"IDAT") + 4:data.index(b"IEND") - 8])  # checks adler32
    assert len(raw) == 6 * (1 + 8 * 3)
    assert ppm.read_bytes()[len(b"P6\n8 6\n255\n"):] == b"".join(raw[r * 25 + 1:(r + 1) * 25] for r in range(6))
    for bad in (["--strategy", "nope"], ["--spp", "0"], ["--threads", "0"], ["--scene", "x"], ["--spp"]):
        r = subprocess.run([renderer] + bad, capture_output=True, text=True)
        assert r.returncode == 2, bad


# One tiny image's RMSE is dominated by a few pixels (the glossy sphere's highlight, where a
# uniform or light sample finding the sharp lobe is a rare, huge contribution), so each
# strategy is rated by the median of its RMSEs over five seeds, against a reference of
# another seed (MIS, 4096 spp).  Ratio of medians to uniform's at 16 spp, measured over 8
# disjoint groups of five seeds (seeds 1-40), worst of both scenes: cosine 0.77-0.92,
# brdf 0.62-0.73, light 0.15-0.52, mis 0.04-0.17.  The bounds leave a margin above the
# worst group (0.08 for cosine, 0.12 for brdf, a factor 1.4 for light and 2 for mis); the
# seeds are fixed, so the test is deterministic, and the margin says the ordering is not
# the seed's luck.  cosine is only required not to lose: the lights dominate the integrand.
BOUNDS = {"cosine": 1.0, "brdf": 0.85, "light": 0.75, "mis": 0.35}
SEEDS = [1, 2, 3, 4, 5]


def rmse(a, b):
    return float(np.sqrt(np.mean((a.astype(np.float64) - b) ** 2)))


@pytest.mark.parametrize("scene", ["full", "area"])
def test_importance_sampling_beats_uniform_at_equal_spp(renderer, tmp_path, scene):
    ref = read_pfm(render(renderer, tmp_path, scene, "mis", 4096, 999, threads=2, name="ref"))
    med = {s: float(np.median([rmse(read_pfm(render(renderer, tmp_path, scene, s, 16, seed)), ref)
                               for seed in SEEDS])) for s in STRATEGIES}
    for s, bound in BOUNDS.items():
        assert med[s] < bound * med["uniform"], (s, med)


def test_brdf_sampling_converges_to_the_mis_reference(renderer, tmp_path):
    """Two different estimators agree: brdf sampling's error against the MIS reference falls
    as N^-1/2 (ratio 0.25 expected from 64 to 1024 spp; 0.22-0.29 measured over seeds 1-8,
    both scenes); a bias of either would make it level off."""
    ref = read_pfm(render(renderer, tmp_path, "area", "mis", 4096, 999, threads=2, name="ref"))
    lo = rmse(read_pfm(render(renderer, tmp_path, "area", "brdf", 64, 1, threads=2)), ref)
    hi = rmse(read_pfm(render(renderer, tmp_path, "area", "brdf", 1024, 1, threads=2)), ref)
    assert hi < 0.45 * lo, (lo, hi)


def test_strategies_agree_pixel_by_pixel(renderer, tmp_path):
    """Unbiased estimators converge to the same image: at 1024 spp each strategy's pixels
    match the MIS reference (4096 spp, another seed) in the median of the relative
    difference over the shaded pixels (summed RGB > 0.03; pixels that see the sky or a
    light directly are identical in every image and left out).  Measured (seed 1):
    median rel / median |rel| = -0.008 / 0.099 cosine, -0.006 / 0.086 brdf, 0.0003 / 0.0044
    light (full scene), 0.0002 / 0.0009 light (area scene).  A diffuse pdf off by 20 %
    (tried) moves the median to +0.071 for cosine and -0.069 for brdf: the bound 0.03 on
    |median rel| is 4x the measured value and under half of that shift."""
    def rel(scene, s):
        ref = read_pfm(render(renderer, tmp_path, scene, "mis", 4096, 999, threads=2, name="ref")).sum(2)
        img = read_pfm(render(renderer, tmp_path, scene, s, 1024, 1, threads=2)).sum(2)
        keep = (ref > 0.03) & (img != ref)
        return (img[keep] - ref[keep]) / ref[keep]

    for scene, s, med, spread in (("full", "cosine", 0.03, 0.15), ("full", "brdf", 0.03, 0.13),
                                  ("full", "light", 0.005, 0.01), ("area", "light", 0.002, 0.003)):
        r = rel(scene, s)
        assert abs(np.median(r)) < med and np.median(np.abs(r)) < spread, (scene, s, np.median(r), np.median(np.abs(r)))
