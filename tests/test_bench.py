"""`make bench` runs for every registry entry and function, both precisions (tiny N: speed
is measured by `make bench`, never asserted in tests), and its baselines compute what they
claim: the naive textbook loops give the same densities as mcwarp, the Python call the
same bits as the C driver's kernel, and the Done-when verdicts can fail."""
import json
import os
import subprocess

import numpy as np
import pytest

import mcwarp
from mcwarp import _bench_docs, _bench_driver, bench


@pytest.fixture(scope="module")
def driver():
    return _bench_driver.Driver()  # builds build/bench/ with make (incremental)


@pytest.fixture(scope="module")
def tiny():
    return bench.run(ns=(1, 64), repeats=1, target_ms=0.02, pointsets=False, check_bits=True)


def _entries():
    out = set()
    for w in mcwarp.registry():
        out |= {w.stem, w.pdf_name} | ({w.inverse_name} if w.has_inverse else set())
    out |= {f.name for f in mcwarp.functions()}
    return out


def test_every_entry_in_both_precisions_with_every_variant(tiny):
    rows = tiny["rows"]
    names = {(r["case"], r["dtype"]) for r in rows}
    assert names == {(e, d) for e in _entries() for d in ("float32", "float64")}
    variants = {}
    for r in rows:
        assert np.isfinite(r["ns_median"]) and r["ns_median"] > 0, r
        assert r["ns_min"] <= r["ns_median"] <= r["ns_max"]
        assert r["status"] == 0, r  # the prepared inputs are valid for the kernel
        variants.setdefault((r["case"], r["dtype"], r["n"]), set()).add(r["variant"])
    naive = {(c["name"], c["dtype"]) for c in tiny["cases"] if c["naive"]}
    assert len(naive) >= 40
    for (case, dtype, n), vs in variants.items():
        assert {"batch", "inline_o2", "inline_native", "inline_proj", "copy", "copy_ref", "python"} <= vs
        assert ("naive_proj" in vs) == ((case, dtype) in naive)
        if n == 64:
            assert {"np_copy", "np_copy_ref"} <= vs
    # the Python call and the driver's kernel are the same code: the same bits
    differ = sorted(k for k, m in tiny["meta"].items() if not m["python_same_bits"])
    assert len(tiny["meta"]) == len(names)
    assert not differ, f"Python and the C driver differ (a stale extension? make all): {differ[:5]}"


def test_transcendental_calls_are_read_from_the_object(tiny):
    calls = tiny["transcendental"]
    assert calls is not None, "objdump missing"
    # the textbook disk calls sin and cos; a pdf of a constant calls nothing
    assert any("sin" in f or "cos" in f for f in calls["naive"]["square_to_uniform_disk|f32"])
    assert calls["naive"]["square_to_uniform_sphere_pdf|f32"] == []
    assert any("pow" in f for f in calls["naive"]["square_to_phong_lobe|f32"])
    # the inline Phong lobe reaches a logarithm (libm's or mcwarp's own); the tent none
    assert any("log" in f for f in calls["inline"]["square_to_phong_lobe|f64"])
    assert calls["inline"]["interval_to_tent|f64"] == []


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_naive_densities_match_mcwarp(driver, dtype):
    """Every naive pdf (and microfacet function) against mcwarp's on the same points."""
    n = 2000
    rtol = 2e-4 if dtype == "float32" else 1e-9
    checked = 0
    for c in driver.cases:
        if c["dtype"] != dtype or c["kind"] not in ("pdf", "function") or not c["naive"]:
            continue
        assert driver.prepare(c, n) == 0
        driver.time("batch", 1, 1)
        ours = driver.output_array(c, n).copy()
        driver.time("naive_proj", 1, 1)
        naive = driver.output_array(c, n).copy()
        assert np.all(np.isfinite(naive)), c["name"]
        # atol: a textbook form may cancel where the value is tiny (Beckmann's Lambda at
        # normal incidence is erf(a) - 1 + ... for large a)
        close = np.isclose(naive, ours, rtol=rtol, atol=1e-5 * np.max(np.abs(ours)))
        # a point on the support's rim may fall either side of the textbook's test
        assert close.mean() > 0.995, (c["name"], float(np.mean(close)))
        checked += 1
    assert checked >= 20


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_naive_forward_maps_land_in_the_support(driver, dtype):
    """Points of every naive forward map have a finite, positive mcwarp density."""
    n = 2000
    checked = 0
    for c in driver.cases:
        if c["dtype"] != dtype or c["kind"] != "forward" or not c["naive"]:
            continue
        driver.prepare(c, n)
        driver.time("naive_proj", 1, 1)
        x = driver.output_array(c, n).copy()
        assert np.all(np.isfinite(x)), c["name"]
        pdf = getattr(mcwarp, c["name"] + "_pdf")
        params = bench._python_params(driver, getattr(mcwarp, c["name"]))
        p = pdf(x, *params)
        assert np.mean(p > 0) > 0.995, c["name"]
        checked += 1
    assert checked >= 15


def test_threads_split_the_batch_to_the_same_bits(driver):
    c = next(c for c in driver.cases if c["name"] == "square_to_cosine_hemisphere" and c["prec"] == 32)
    driver.set_threads(2)
    try:
        driver.prepare(c, 10_001)
        driver.time("batch", 1, 1)
        one = driver.output_array(c, 10_001).copy()
        driver.output_array(c, 10_001)[:] = np.nan
        driver.time("batch", 2, 1)
        assert np.array_equal(one.view(np.uint32), driver.output_array(c, 10_001).view(np.uint32))
    finally:
        driver.set_threads(1)


def test_docs_and_verdicts(tiny, tmp_path):
    res = dict(tiny, machine=bench.machine_info([]), mode="test")
    # a fake peer column: one row faster than mcwarp, one slower, one constant
    res["peers"] = {"rows": [
        {"mcwarp": "square_to_uniform_disk", "peer": "p.disk", "mcwarp_ns": 1.0, "peer_ns": 2.0},
        {"mcwarp": "square_to_uniform_sphere", "peer": "p.sphere", "mcwarp_ns": 3.0, "peer_ns": 2.0},
        {"mcwarp": "square_to_uniform_sphere_pdf", "peer": "p.pdf", "mcwarp_ns": 3.0, "peer_ns": 0.1,
         "peer_constant": True}]}
    path = tmp_path / "performance.md"
    _bench_docs.write(res, str(path))
    text = path.read_text()
    assert "## Done when" in text and "not measured" in text
    assert (tmp_path / "performance.png").stat().st_size > 1000
    pr = _bench_docs.peer_rows(res)
    assert [r[-1] for r in pr] == [True, False, None]
    # a target row passes at its limit and fails above it
    t = _bench_docs.Table(res)
    key = ("square_to_uniform_disk", "float32", 10**7)
    for ratio, verdict in ((0.99, True), (1.01, False)):
        t.by[key + ("batch", t.default_isa, 1)] = {"ns_min": ratio, "ns_median": ratio}
        t.by[key + ("copy_ref", "", 1)] = {"ns_min": 1.0, "ns_median": 1.0}
        row = next(r for r in _bench_docs.target_rows(t) if r[0] == "square_to_uniform_disk")
        assert row[6] is verdict


def test_command_line_driver(driver):
    exe = os.path.join(_bench_driver.ROOT, "build", "bench", "mcwbench")
    out = subprocess.run([exe, "time", "square_to_uniform_sphere", "32", "1000", "batch", "1", "3"],
                         capture_output=True, text=True, check=True).stdout
    row = json.loads(out)
    assert row["n"] == 1000 and row["ns_min"] <= row["ns_median"] <= row["ns_max"]
    assert subprocess.run([exe, "time", "no_such_warp", "32", "10", "batch"], capture_output=True).returncode == 2


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_naive_inverses_undo_the_naive_forward_maps(driver, dtype):
    """naive inverse(naive forward(u)) == u where both textbook loops exist (the inverse is
    fed the naive forward map's points through the driver's buffers)."""
    n = 2000
    names = {c["name"]: c for c in driver.cases if c["dtype"] == dtype}
    checked = 0
    for c in names.values():
        if c["kind"] != "inverse" or not c["naive"] or not names[c["stem"]]["naive"]:
            continue
        fwd = names[c["stem"]]
        driver.prepare(fwd, n)
        u = driver.input_array(fwd, n).copy()
        driver.time("naive_proj", 1, 1)
        x = driver.output_array(fwd, n).copy()
        driver.prepare(c, n)
        driver.input_array(c, n)[...] = x
        driver.time("naive_proj", 1, 1)
        back = driver.output_array(c, n).reshape(u.shape)
        assert np.all(np.isfinite(back)), c["name"]
        err = np.abs(back - u)
        err = np.minimum(err, 1 - err)  # the azimuth wraps around
        tol = 2e-3 if dtype == "float32" else 1e-7
        assert np.mean(err < tol) > 0.99, (c["name"], float(np.median(err)))
        checked += 1
    assert checked >= 15
