"""Every instruction-set level returns the same bits (issue 9: results must not depend on
the machine).

Each registry warp (forward map, pdf, inverse) and each function that is not a warp runs
at every level this CPU supports on the same inputs -- random points, the edges of the
square (0, 1, 1 - ulp, 1/2), directions at the poles and on the horizon -- and the outputs
are compared byte for byte, NaN patterns included, along with the status (the error
raised or not).  The inputs cross several kernel blocks (MCW__BLOCK = 128 points) and end
in a partial one; a second test takes outputs large enough for the streaming stores.
"""
import os
import subprocess
import sys

import numpy as np
import pytest

import mcwarp
from cases import CASES, DEFAULTS, DTYPES, PARAM_VALUES

LEVELS = mcwarp.isa_levels()
N = 6 * 128 + 37


@pytest.fixture(autouse=True)
def _restore_level():
    before = mcwarp.isa()
    yield
    mcwarp.set_isa(before)


def _unit_square(n, dim, dtype, rng):
    u = rng.random((n, dim)) if dim > 1 else rng.random(n)
    edges = np.array([0.0, 1.0, 0.5, 1 - np.finfo(dtype).eps / 2, np.finfo(dtype).tiny, 1e-30])
    flat = u.reshape(-1)
    flat[: edges.size * 3] = np.tile(edges, 3)
    return u.astype(dtype)


def _directions(n, dtype, rng):
    w = rng.normal(size=(n, 3))
    w /= np.linalg.norm(w, axis=1)[:, None]
    special = np.array([[0, 0, 1], [0, 0, -1], [1, 0, 0], [0, 1, 0], [0.6, 0, 0.8],
                        [1, 0, 1e-9], [0, 0, 1 - 1e-12]])
    w[: len(special)] = special
    return w.astype(dtype)


def _points(dim, n, dtype, rng):
    if dim == 3:
        return _directions(n, dtype, rng)
    x = rng.uniform(-1.2, 1.2, size=(n, dim) if dim > 1 else n)
    return x.astype(dtype)


def _run_each_level(fn, *args):
    """fn(*args) at every level: (bytes of the output or None, exception type or None)."""
    results = []
    for level in LEVELS:
        mcwarp.set_isa(level)
        try:
            out = fn(*args)
            results.append((np.ascontiguousarray(out).tobytes(), None))
        except (ValueError, FloatingPointError) as e:
            results.append((None, type(e)))
    return results


def _assert_same(results, what):
    first = results[0]
    for level, r in zip(LEVELS, results):
        assert r[1] == first[1], f"{what}: status differs at level {level}"
        assert r[0] == first[0], f"{what}: bits differ at level {level} vs {LEVELS[0]}"


def test_levels_listed():
    assert LEVELS[0] == "portable"
    assert mcwarp.isa() in LEVELS
    assert set(LEVELS) <= {"portable", "avx2", "avx512"}


def test_set_isa_refuses_unknown():
    with pytest.raises(ValueError, match="set_isa: name must be one of"):
        mcwarp.set_isa("neon9000")


@pytest.mark.skipif(len(LEVELS) < 2, reason="this CPU runs only the portable level")
def test_environment_variable_forces_level():
    code = "import mcwarp; print(mcwarp.isa())"
    for level in ("portable", "sse2", LEVELS[-1]):
        env = dict(os.environ, MCWARP_ISA=level)
        got = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                             text=True, check=True).stdout.strip()
        assert got == ("portable" if level == "sse2" else level)


@pytest.mark.skipif(len(LEVELS) < 2, reason="this CPU runs only the portable level")
@pytest.mark.parametrize("dtype", DTYPES, ids=lambda d: np.dtype(d).name)
@pytest.mark.parametrize("case", CASES, ids=repr)
def test_warp_same_bits_every_level(case, dtype):
    rng = np.random.default_rng(20261214)
    w = case.warp
    u = _unit_square(N, w.dim_in, dtype, rng)
    fwd = _run_each_level(case.forward, u)
    _assert_same(fwd, f"{case.id} forward")
    x = np.frombuffer(fwd[0][0], dtype=dtype).reshape((N, w.dim_out) if w.dim_out > 1 else N)
    # the pdf and inverse at the warp's own samples and at arbitrary points
    for pts in (x, _points(w.dim_out, N, dtype, rng)):
        _assert_same(_run_each_level(case.pdf, pts), f"{case.id} pdf")
        if w.has_inverse:
            _assert_same(_run_each_level(case.inverse, pts), f"{case.id} inverse")


def _function_params(f):
    return [DEFAULTS[p.name][1] if p.name in DEFAULTS else PARAM_VALUES[p.name][0][1]
            for p in f.params]


@pytest.mark.skipif(len(LEVELS) < 2, reason="this CPU runs only the portable level")
@pytest.mark.parametrize("dtype", DTYPES, ids=lambda d: np.dtype(d).name)
@pytest.mark.parametrize("f", mcwarp.functions(), ids=lambda f: f.name)
def test_function_same_bits_every_level(f, dtype):
    rng = np.random.default_rng(7)
    pts = _points(f.dim_in, N, dtype, rng)
    _assert_same(_run_each_level(f.function, pts, *_function_params(f)), f.name)


@pytest.mark.skipif(len(LEVELS) < 2, reason="this CPU runs only the portable level")
@pytest.mark.parametrize("stem", ["square_to_uniform_disk_concentric", "square_to_cosine_hemisphere",
                                  "square_to_uniform_sphere"])
def test_streaming_stores_same_bits(stem):
    """Outputs of 4 MiB and more take the non-temporal store path; an odd offset into the
    output (out is a slice) exercises its unaligned ends."""
    w = {x.stem: x for x in mcwarp.registry()}[stem]
    n = (5 << 20) // (4 * w.dim_out) + 13
    u = np.random.default_rng(3).random((n, 2), dtype=np.float32)
    ref = None
    for level in LEVELS:
        mcwarp.set_isa(level)
        buf = np.zeros(n * w.dim_out + 1, dtype=np.float32)
        out = buf[1:].reshape(n, w.dim_out)  # 4 bytes past an aligned start
        assert out.flags.c_contiguous and out.ctypes.data % 64 != 0
        w.forward(u, out=out)
        got = out.tobytes()
        if ref is None:
            ref = got
            small = w.forward(u[:1000])  # below the threshold: ordinary stores
            assert np.array_equal(np.frombuffer(got, np.float32)[: small.size], small.ravel())
        assert got == ref, f"{stem}: streamed output differs at level {level}"
