"""The triangle module: planar triangles (Heitz 2019) and spherical triangles (Arvo 1995).

Statistical tests use fixed seeds and the suite's per-test level ``ALPHA_TEST`` (the
Sidak share of 0.01, tests/test_warps.py), so they are deterministic.  References are
50-digit mpmath (python/mcwarp/_accuracy_triangle.py); errors are in ulps of the working
precision.  The stiff cases are the brief's: unit triangles seen from 1 ... 1e4 (and
1e5), slivers, planes passing near the eye, triangles near 2 pi, both windings, -z.
"""
import math

import mpmath
import numpy as np
import pytest

import mcwarp
from mcwarp import _accuracy_triangle as ref
from mcwarp import validate
from mcwarp.accuracy import _Prec

from test_warps import ALPHA_TEST, N_CHI2, seed_of  # noqa: E402

DTYPES = [np.float32, np.float64]
IDS = {np.float32: "f32", np.float64: "f64"}
EDGES = np.array([0.0, 2.0**-24, 0.5, 1 - 2.0**-24, 1.0])
EDGE_U = np.stack(np.meshgrid(EDGES, EDGES), -1).reshape(-1, 2)
TEST_TRIANGLE = np.array([[0.2, -0.1, 1.0], [1.5, 0.3, 0.7], [-0.4, 1.1, 0.9]])


def eps_of(dtype):
    return float(np.finfo(dtype).eps)


def uniform_u(n, seed, dtype):
    return np.concatenate([np.random.default_rng(seed).random((n, 2)), EDGE_U]).astype(dtype)


def classic_inverse(b0, b1):
    """The sqrt map's inverse u = ((1 - b0)^2, b1 / (1 - b0)): uniform barycentrics to the
    uniform square, an independent check of the distribution (0/0 only at b0 = 1)."""
    s = 1 - b0
    return np.stack([s * s, np.clip(b1 / np.where(s > 0, s, 1), 0, 1)], axis=1)


# ============================================================================ planar, reference

@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_triangle_samples_inside_with_pdf_two(dtype):
    u = uniform_u(100_000, 1, dtype)
    b = mcwarp.square_to_uniform_triangle(u)
    assert b.dtype == dtype and np.all(np.isfinite(b))
    assert np.all(b >= 0) and np.all(b.sum(axis=1) <= 1 + 2 * eps_of(dtype))
    p = mcwarp.square_to_uniform_triangle_pdf(b)
    assert np.all(p == 2)
    outside = np.array([[-1e-3, 0.5], [0.5, -1e-3], [0.6, 0.41], [1.1, 0.0]], dtype)
    assert np.all(mcwarp.square_to_uniform_triangle_pdf(outside) == 0)
    with pytest.raises(ValueError, match="finite"):
        mcwarp.square_to_uniform_triangle_pdf(np.array([np.nan, 0.1], dtype))


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_triangle_inverse_at_vertices_has_no_zero_division(dtype):
    """PEER-TRAPS: the sqrt map's inverse divides by 1 - b0 (0/0 at a vertex); Heitz's
    inverse is division-free and exact."""
    b = np.array([[1, 0], [0, 1], [0, 0], [1 - 1e-8, 5e-9], [5e-9, 1 - 1e-8], [5e-9, 5e-9],
                  [0.5, 0.5], [1 / 3, 1 / 3]], dtype)
    u = mcwarp.uniform_triangle_to_square(b)
    assert np.all(np.isfinite(u)) and np.all(u >= 0) and np.all(u < 1)
    back = mcwarp.square_to_uniform_triangle(u)
    assert np.max(np.abs(back.astype(float) - b.astype(float))) <= 2 * eps_of(dtype)
    assert mcwarp.uniform_triangle_to_square(np.array([1.0, 0.0])).tolist() == [1 - 2.0**-53, 0.0]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_triangle_round_trip(dtype):
    u = np.random.default_rng(2).random((100_000, 2)).astype(dtype)
    v = mcwarp.uniform_triangle_to_square(mcwarp.square_to_uniform_triangle(u))
    assert np.max(np.abs(v.astype(float) - u)) <= 2 * eps_of(dtype)
    if dtype is np.float64:
        err = validate.round_trip(mcwarp.square_to_uniform_triangle, mcwarp.uniform_triangle_to_square, u)
        assert np.max(err) <= 1e-15


def test_triangle_jacobian_and_integral():
    u = np.random.default_rng(3).random((4000, 2)) * (1 - 2e-3) + 1e-3
    u = u[np.abs(u[:, 0] - u[:, 1]) > 1e-3]  # the map has a kink on the diagonal
    r = validate.jacobian_ratio(mcwarp.square_to_uniform_triangle, mcwarp.square_to_uniform_triangle_pdf, u)
    assert np.all(np.isfinite(r)) and np.max(np.abs(r - 1)) <= 2e-5
    # the integral over the triangle, mapped onto the square: b = (s, t (1 - s)), |J| = 1 - s
    value, err = validate.pdf_integral(
        lambda x: mcwarp.square_to_uniform_triangle_pdf(np.stack([x[:, 0], x[:, 1] * (1 - x[:, 0])], 1)) * (1 - x[:, 0]),
        validate.Domain.square(), rtol=1e-8)
    assert abs(value - 1) <= 1e-6 and err <= 1e-6


def _triangle_chi2(sampler, pdf_scale=1.0, seed=0):
    """Samples -> barycentrics -> the square by the classic inverse, against pdf_scale."""
    return validate.chi2_test(lambda n, rng: sampler(n, rng), lambda x: np.full(len(x), pdf_scale),
                              validate.Domain.square(), n_samples=N_CHI2, seed=seed, alpha=ALPHA_TEST)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_triangle_chi2(dtype):
    def sampler(n, rng):
        b = mcwarp.square_to_uniform_triangle(rng.random((n, 2), dtype=dtype)).astype(np.float64)
        return classic_inverse(b[:, 0], b[:, 1])
    res = _triangle_chi2(sampler, seed=seed_of("triangle", dtype.__name__))
    assert res.passed and res.dof >= 20, str(res)
    power = _triangle_chi2(sampler, 1.02, seed=seed_of("triangle", dtype.__name__))
    assert not power.passed, "a pdf 2 % high must be rejected: " + str(power)


# ============================================================================ planar, in space

def barycentrics(x, tri):
    """float64 barycentrics (b0, b1, b2) and plane distance of points x."""
    p0, p1, p2 = (np.asarray(v, np.float64) for v in tri)
    e1, e2 = p1 - p0, p2 - p0
    n = np.cross(e1, e2)
    nn = n @ n
    d = np.asarray(x, np.float64) - p0
    b1 = np.cross(d, e2) @ n / nn
    b2 = np.cross(e1, d) @ n / nn
    return np.stack([1 - b1 - b2, b1, b2], 1), d @ n / math.sqrt(nn)


TRIANGLES_3D = {
    "test": TEST_TRIANGLE,
    "distant 1e4": ref.unit_triangle(1e4, rotate=3),
    "sliver 1e-4": np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-4, 0.0]]),
    "clockwise": TEST_TRIANGLE[[0, 2, 1]],
}


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("name", TRIANGLES_3D)
def test_triangle_3d_samples_inside_with_positive_pdf(name, dtype):
    tri = TRIANGLES_3D[name].astype(dtype)
    x = mcwarp.square_to_uniform_triangle_3d(uniform_u(50_000, 4, dtype), tri)
    assert x.dtype == dtype and np.all(np.isfinite(x))
    p = mcwarp.square_to_uniform_triangle_3d_pdf(x, tri)
    t64 = tri.astype(np.float64)
    area = 0.5 * np.linalg.norm(np.cross(t64[1] - t64[0], t64[2] - t64[0]))
    assert np.all(p > 0) and np.max(np.abs(p / (1 / area) - 1)) <= 4 * eps_of(dtype)
    b, dist = barycentrics(x, t64)
    scale = np.max(np.abs(t64)) * eps_of(dtype)
    size = np.linalg.norm(t64[1] - t64[0]) + np.linalg.norm(t64[2] - t64[0])
    assert np.max(np.abs(dist)) <= 4 * scale
    assert np.min(b) >= -4 * scale * size / (2 * area) - 1e-15


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_triangle_3d_vertices_exact_and_near_vertex_precision(dtype):
    tri = np.array([[10.0, 20.0, 30.0], [10.5, 20.25, 30.0], [10.25, 20.75, 30.5]], dtype)
    x = mcwarp.square_to_uniform_triangle_3d(np.array([[1, 0], [0, 1], [0, 0]], dtype), tri)
    assert np.array_equal(x, tri), "u = (1, 0), (0, 1), (0, 0) give p0, p1, p2 exactly"
    # a point 1e-7 of the triangle from vertex 0: the offset keeps relative precision
    u = np.array([[1 - 2e-7, 1e-7]], dtype)
    p = mcwarp.square_to_uniform_triangle_3d(u, tri).astype(np.float64)[0]
    mpmath.mp.dps = 30
    exact = ref._tri3_fwd([mpmath.mpf(float(c)) for c in u[0]], tri.astype(float).ravel().tolist(), None)
    err = max(abs(mpmath.mpf(float(a)) - b) for a, b in zip(p, exact))
    assert err <= 0.5 * 32 * eps_of(dtype), "rounding of the coordinates (32) only"
    # PEER-TRAPS: the inverse at and near a vertex
    near = np.array([tri[0], tri[1], tri[2], (1 - 1e-8) * tri[0].astype(float) + 5e-9 * (tri[1] + tri[2])], dtype)
    v = mcwarp.uniform_triangle_3d_to_square(near, tri)
    assert np.all(np.isfinite(v)) and np.all(v >= 0) and np.all(v < 1)
    back = mcwarp.square_to_uniform_triangle_3d(v, tri)
    assert np.max(np.abs(back.astype(float) - near.astype(float))) <= 64 * eps_of(dtype)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_triangle_3d_pdf_support(dtype):
    tri = TEST_TRIANGLE.astype(dtype)
    t64 = tri.astype(float)
    n = np.cross(t64[1] - t64[0], t64[2] - t64[0])
    n /= np.linalg.norm(n)
    c = t64.mean(axis=0)
    corner = t64[0] + 4 * eps_of(dtype) * np.max(np.abs(t64)) * (t64[0] - c) / np.linalg.norm(t64[0] - c)
    pts = np.array([c, c + 1e-3 * n, c - 1e-3 * n, 2 * t64[0] - c, corner], dtype)
    p = mcwarp.square_to_uniform_triangle_3d_pdf(pts, tri)
    assert p[0] > 0 and p[4] > 0  # inside; within the slack of a vertex
    assert np.all(p[[1, 2, 3]] == 0)
    with pytest.raises(ValueError):
        mcwarp.square_to_uniform_triangle_3d(np.zeros(2), np.array([[0, 0, 0], [1, 1, 1], [2, 2, 2.0]]))
    with pytest.raises(ValueError):
        mcwarp.square_to_uniform_triangle_3d(np.zeros(2), np.array([[0, 0, 0], [1, 1, 1], [np.inf, 2, 2.0]]))


@pytest.mark.parametrize("name", ["test", "distant 1e4", "sliver 1e-4"])
def test_triangle_3d_jacobian_integral_round_trip(name):
    tri = TRIANGLES_3D[name]
    u = np.random.default_rng(5).random((4000, 2)) * (1 - 2e-3) + 1e-3
    u = u[np.abs(u[:, 0] - u[:, 1]) > 1e-3]
    f = lambda v: mcwarp.square_to_uniform_triangle_3d(v, tri)  # noqa: E731
    r = validate.jacobian_ratio(f, lambda x: mcwarp.square_to_uniform_triangle_3d_pdf(x, tri), u)
    assert np.max(np.abs(r - 1)) <= 2e-5
    p0, p1, p2 = tri
    area2 = np.linalg.norm(np.cross(p1 - p0, p2 - p0))

    def mapped(x):  # the triangle onto the square: p0 + s e1 + t (1 - s) e2 ... |J| = area2 (1 - s)
        s, t = x[:, :1], x[:, 1:]
        pts = p0 + s * (p1 - p0) + t * (1 - s) * (p2 - p0)
        return mcwarp.square_to_uniform_triangle_3d_pdf(pts, tri) * area2 * (1 - x[:, 0])
    value, err = validate.pdf_integral(mapped, validate.Domain.square(), rtol=1e-8)
    assert abs(value - 1) <= 1e-6
    err = validate.round_trip(f, lambda x: mcwarp.uniform_triangle_3d_to_square(x, tri), u)
    scale = np.max(np.abs(tri)) / math.sqrt(area2)  # coordinates' ulp against the size
    assert np.max(err) <= 1e-9 * max(1.0, scale)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_triangle_3d_chi2_and_power(dtype):
    tri = TRIANGLES_3D["distant 1e4"] if dtype is np.float64 else TEST_TRIANGLE
    t32 = tri.astype(dtype)

    def sampler(n, rng, t=t32):
        b, _ = barycentrics(mcwarp.square_to_uniform_triangle_3d(rng.random((n, 2), dtype=dtype), t), tri)
        return classic_inverse(np.clip(b[:, 0], 0, 1), np.clip(b[:, 1], 0, 1))
    res = _triangle_chi2(sampler, seed=seed_of("triangle_3d", dtype.__name__))
    assert res.passed and res.dof >= 20, str(res)
    # power: samples of the triangle with vertex 2 moved by 2 % of its edge, binned as the
    # original's barycentrics, must be rejected
    moved = tri.copy()
    moved[2] = tri[2] + 0.02 * (tri[1] - tri[0])
    res = _triangle_chi2(lambda n, rng: sampler(n, rng, moved.astype(dtype)), seed=seed_of("triangle_3d", dtype.__name__))
    assert not res.passed, str(res)


# ============================================================================ spherical

def sph_exact(tri, dtype):
    """The exact spherical triangle of the vertices rounded to dtype (50 digits)."""
    mpmath.mp.dps = 50
    return ref._Sph(np.asarray(tri, dtype).astype(np.float64).ravel().tolist())


def solid_angle_ulps(tri, dtype):
    v = np.asarray(tri, dtype)
    w = mcwarp.square_to_spherical_triangle(np.array([[0.5, 0.5], [0.25, 0.75]], dtype), v)
    p = mcwarp.square_to_spherical_triangle_pdf(w, v)
    S = sph_exact(tri, dtype)
    eps = mpmath.mpf(eps_of(dtype))
    return (max(float(abs(1 / (mpmath.mpf(float(q)) * S.omega) - 1) / eps) for q in p),
            max(float(abs(mpmath.mpf(float(q)) * S.omega - 1) / eps) for q in p))


def sph_inside_ulps(w, tri, dtype):
    """How far produced directions are outside the exact edges, in ulps (<= 0 inside):
    float64 for float32 samples, mpmath for float64 ones."""
    S = sph_exact(tri, dtype)
    if dtype is np.float32:
        n = np.array([[float(c) for c in nv] for nv in S.normals])
        return float(np.max(-(w.astype(np.float64) @ n.T))) / eps_of(dtype)
    worst = -1.0
    for x in w:
        xm = [mpmath.mpf(float(c)) for c in x]
        worst = max(worst, float(max(-ref._dot(xm, nv) for nv in S.normals)) / eps_of(dtype))
    return worst


STIFF = [(f"unit at d={d:g}{', rotated' if rot else ''}", ref.unit_triangle(d, rotate=7 if rot else None))
         for d in (1.0, 10.0, 1e2, 1e3, 1e4, 1e5) for rot in (False, True)]
DEGENERATE = [
    ("sliver 1e-3 at d=10", np.array([[0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [0.5, 1e-3, 10.0]]) @ ref._rotation(2).T),
    ("sliver 1e-6 at d=10", np.array([[0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [0.5, 1e-6, 10.0]]) @ ref._rotation(2).T),
    ("sliver 1e-9 at d=1", np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.5, 1e-9, 1.0]])),
    ("plane 1e-6 from the eye", np.array([[1.0, 0.2, 1e-6], [0.3, 1.0, 1e-6], [0.9, 0.8, 1e-6]]) @ ref._rotation(4).T),
    ("edge near 180 degrees", np.array([[1.0, 0.0, 1e-5], [-1.0, 1e-4, 1e-5], [0.1, 1.0, 0.5]])),
    ("near 2 pi, 1e-2", np.array([[1.0, 0.0, 1e-2], [-0.5, 0.8660254, 1e-2], [-0.5, -0.8660254, 1e-2]])),
    ("near 2 pi, 1e-4", np.array([[1.0, 0.0, 1e-4], [-0.5, 0.8660254, 1e-4], [-0.5, -0.8660254, 1e-4]]) @ ref._rotation(6).T),
    ("octant", np.eye(3)),
    ("test triangle", TEST_TRIANGLE),
    ("about -z", ref.unit_triangle(-1e3)),
    ("around the pole", np.array([[1.0, 0.0, 1.0], [-0.5, 0.87, 1.0], [-0.5, -0.87, 1.0]])),
    ("clockwise", ref.unit_triangle(1e4)[[0, 2, 1]]),
]


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label, tri", STIFF + DEGENERATE, ids=[r[0] for r in STIFF + DEGENERATE])
def test_spherical_solid_angle_and_pdf_within_8_ulps(label, tri, dtype):
    """The issue's headline: 1 / pdf and the pdf against the mpmath solid angle of the
    rounded vertices, unit triangles at distance 1 ... 1e5 (5e-11 sr), slivers, planes
    through near the eye, edges near 180 degrees, near 2 pi: within 8 ulps (measured
    <= 1.5)."""
    omega_err, pdf_err = solid_angle_ulps(tri, dtype)
    assert omega_err <= 8 and pdf_err <= 8, (omega_err, pdf_err)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label, tri", STIFF + DEGENERATE, ids=[r[0] for r in STIFF + DEGENERATE])
def test_spherical_samples_inside_with_positive_pdf(label, tri, dtype):
    n = 20_000 if dtype is np.float32 else 400
    u = uniform_u(n, seed_of("inside", label), dtype)
    v = np.asarray(tri, dtype)
    w = mcwarp.square_to_spherical_triangle(u, v)
    assert w.dtype == dtype and np.all(np.isfinite(w))
    assert np.max(np.abs(np.linalg.norm(w.astype(np.float64), axis=1) - 1)) <= 4 * eps_of(dtype)
    p = mcwarp.square_to_spherical_triangle_pdf(w, v)
    assert np.all(np.isfinite(p)) and np.all(p > 0), "a produced sample has pdf 0"
    assert sph_inside_ulps(w, tri, dtype) <= 4, "samples stay within 4 ulps of the exact edges"
    back = mcwarp.spherical_triangle_to_square(w, v)
    assert np.all(np.isfinite(back)) and np.all(back >= 0) and np.all(back < 1)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("label", ["unit at d=10000, rotated", "near 2 pi, 1e-2", "edge near 180 degrees",
                                   "sliver 1e-6 at d=10", "test triangle"])
def test_spherical_forward_against_mpmath(label, dtype):
    """Directions within 4 ulps of 1 of the exact map (measured <= 2 on these rows; the
    accuracy table has the full sweep)."""
    tri = dict(STIFF + DEGENERATE)[label]
    P = _Prec(IDS[dtype])
    u = uniform_u(60, seed_of("mpmath", label), dtype)
    w = mcwarp.square_to_spherical_triangle(u, np.asarray(tri, dtype))
    q = np.asarray(tri, dtype).astype(float).ravel().tolist()
    mpmath.mp.dps = 40
    worst = 0.0
    for i in range(len(u)):
        exact = ref._sph_fwd([mpmath.mpf(float(c)) for c in u[i]], q, P)
        ours = [mpmath.mpf(float(c)) for c in w[i]]
        worst = max(worst, float(ref._norm(ref._sub(ours, exact)) / P.eps))
    assert worst <= 4, worst


def test_reference_map_is_arvos():
    """The reference itself: the closed-form root gives the sub-triangle A B C'' the
    solid angle u.y omega (checked by Girard's angle sum at 40 digits, independent of the
    Van Oosterom-Strackee algebra), and the map's two constructions of C'' (the chord
    root of the reference, the arc angle psi of the C code) agree."""
    mpmath.mp.dps = 40
    rng = np.random.default_rng(7)
    for tri in (TEST_TRIANGLE, ref.unit_triangle(1e2, rotate=1), dict(DEGENERATE)["near 2 pi, 1e-2"]):
        S = ref._Sph(tri.ravel().tolist())
        A, B, C = S.A, S.B, S.C

        def angle(P, Q, R):
            t1 = ref._unit(ref._sub(Q, ref._scale(P, ref._dot(P, Q))))
            t2 = ref._unit(ref._sub(R, ref._scale(P, ref._dot(P, R))))
            return mpmath.acos(ref._dot(t1, t2))
        for u in rng.random(5) * 0.9 + 0.05:
            _, X = S.arc(S.s_of(mpmath.mpf(u)))
            girard = angle(A, B, X) + angle(B, X, A) + angle(X, A, B) - mpmath.pi
            assert abs(girard / (u * S.omega) - 1) < 1e-25
            alpha = angle(A, B, C)
            c = mpmath.acos(ref._dot(A, B))
            E = u * S.omega
            psi = 2 * mpmath.atan2(mpmath.cot(c / 2) * mpmath.sin(E / 2), mpmath.sin(alpha - E / 2))
            assert abs(psi - mpmath.acos(ref._dot(A, X))) < 1e-30


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_spherical_vertices_and_edges(dtype):
    tri = TEST_TRIANGLE.astype(dtype)
    S = sph_exact(TEST_TRIANGLE, dtype)
    w = mcwarp.square_to_spherical_triangle(np.array([[0, 0.3], [1, 0], [1, 1]], dtype), tri).astype(np.float64)
    for x, vtx in zip(w, (S.B, S.A, S.C)):
        assert np.max(np.abs(x - np.array([float(c) for c in vtx]))) <= 4 * eps_of(dtype)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_spherical_windings_agree(dtype):
    tri = ref.unit_triangle(1e3, rotate=5)
    a = np.asarray(tri, dtype)
    b = np.asarray(tri[[0, 2, 1]], dtype)
    c = np.asarray(tri[[1, 2, 0]], dtype)
    w = mcwarp.square_to_spherical_triangle(uniform_u(5000, 9, dtype), a)
    pa = mcwarp.square_to_spherical_triangle_pdf(w, a)
    pb = mcwarp.square_to_spherical_triangle_pdf(w, b)
    pc = mcwarp.square_to_spherical_triangle_pdf(w, c)
    assert np.all(pa > 0) and np.all(pb > 0) and np.all(pc > 0)
    assert np.max(np.abs(pb / pa - 1)) <= 4 * eps_of(dtype) and np.max(np.abs(pc / pa - 1)) <= 4 * eps_of(dtype)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_spherical_pdf_zero_outside_and_antipode(dtype):
    for tri in (ref.unit_triangle(1e4), ref.unit_triangle(1e7), TEST_TRIANGLE, dict(DEGENERATE)["near 2 pi, 1e-2"]):
        v = np.asarray(tri, dtype)
        S = sph_exact(tri, dtype)
        c = np.array([float(x) for x in ref._unit(ref._add(ref._add(S.A, S.B), S.C))])
        # the antipodes of the vertices and of the centroid, and points beyond each edge
        pts = [-c] + [-np.array([float(x) for x in V]) for V in (S.A, S.B, S.C)]
        for n in S.normals:
            nn = np.array([float(x) for x in n])
            q = c - 1e-3 * nn * max(1e-3, float(S.omega) ** 0.5)
            pts.append(q / np.linalg.norm(q))  # pdfs take unit directions
        p = mcwarp.square_to_spherical_triangle_pdf(np.array(pts, dtype), v)
        assert np.all(p[:4] == 0), "the antipodal triangle gets no density"
        outside = [i + 4 for i, n in enumerate(S.normals)
                   if float(max(-ref._dot([mpmath.mpf(float(x)) for x in np.array(pts[i + 4], dtype)], m)
                                for m in S.normals)) > 16 * eps_of(dtype)]
        assert np.all(p[outside] == 0)


def test_spherical_refused_triangles():
    """Status (ValueError in Python) for: non-finite, a vertex at the origin, vertices
    coplanar with the origin or collinear, a solid angle below 16 x the smallest normal
    number, triangles within ~2e-5 (float32) / ~3e-14 (float64) of a hemisphere, and an
    edge within ~6e-6 (float32) / ~1e-14 (float64) rad of 180 degrees; just short of
    those, every sample has pdf > 0."""
    bad = [np.array([[1.0, 0, 0], [2.0, 0, 0], [3.0, 0, 0]]),          # collinear with the eye
           np.array([[1.0, 0, 0], [0, 1.0, 0], [-1.0, -1.0, 0]]),       # coplanar with the eye
           np.array([[0.0, 0, 0], [0, 1.0, 0], [1.0, 1.0, 1.0]]),       # vertex at the eye
           np.array([[np.nan, 0, 1], [0, 1.0, 1], [1.0, 1.0, 1.0]])]
    for tri in bad:
        for dt in DTYPES:
            with pytest.raises(ValueError, match="triangle"):
                mcwarp.square_to_spherical_triangle(np.zeros(2, dt), tri.astype(dt))
    for dt, h_ok, h_bad in ((np.float32, 1e-5, 1e-7), (np.float64, 1e-13, 1e-16)):
        def hemi(h):
            return np.array([[1.0, 0.0, h], [-0.5, math.sqrt(0.75), h], [-0.5, -math.sqrt(0.75), h]], dt)
        w = mcwarp.square_to_spherical_triangle(uniform_u(2000, 1, dt), hemi(h_ok))
        assert np.all(mcwarp.square_to_spherical_triangle_pdf(w, hemi(h_ok)) > 0)
        with pytest.raises(ValueError):
            mcwarp.square_to_spherical_triangle(np.zeros(2, dt), hemi(h_bad))
    for dt, d_ok, d_bad in ((np.float32, 1e-5, 1e-6), (np.float64, 3e-14, 1e-15)):
        def lune(d):
            return np.array([[1.0, 0, 0], [-1.0, d, 0], [0.1, 1.0, 0.5]], dt)
        w = mcwarp.square_to_spherical_triangle(uniform_u(2000, 1, dt), lune(d_ok))
        assert np.all(mcwarp.square_to_spherical_triangle_pdf(w, lune(d_ok)) > 0)
        with pytest.raises(ValueError):
            mcwarp.square_to_spherical_triangle(np.zeros(2, dt), lune(d_bad))
    # a float32 triangle 1e-21 sr small is still served; one of 1e-40 sr is not representable
    tiny = ref.unit_triangle(3e10)
    w = mcwarp.square_to_spherical_triangle(uniform_u(100, 2, np.float32), tiny.astype(np.float32))
    assert np.all(mcwarp.square_to_spherical_triangle_pdf(w, tiny.astype(np.float32)) > 0)
    with pytest.raises(ValueError):
        mcwarp.square_to_spherical_triangle(np.zeros(2, np.float32), ref.unit_triangle(1e20).astype(np.float32))


SIZE_CLASSES = {
    "unit at d=1": ref.unit_triangle(1.0, rotate=1),
    "unit at d=1e2": ref.unit_triangle(1e2, rotate=1),
    "unit at d=1e4 (5e-9 sr)": ref.unit_triangle(1e4, rotate=1),
    "sliver 1e-3": dict(DEGENERATE)["sliver 1e-3 at d=10"],
    "near 2 pi": dict(DEGENERATE)["near 2 pi, 1e-2"],
}


class PlaneBins:
    """Binning adapted to the triangle, exact at any size and shape: a direction w meets
    the triangle's plane at x = w (n.p0) / (n.w); its barycentrics go to the unit square
    by the inverse of the classic sqrt map, (s, t) = ((1 - b0)^2, b1 / (1 - b0)), which
    takes the uniform planar triangle to the uniform square.  A direction density
    1 / omega becomes, on the square, area |n.x| / |x|^3 / omega (dA = area ds dt,
    d(omega) = |n.x| / |x|^3 dA): smooth, so the cubature resolves every cell, and
    independent of mcwarp (omega from mpmath)."""

    def __init__(self, tri, omega=None):
        self.tri = np.asarray(tri, np.float64)
        p0, p1, p2 = self.tri
        n = np.cross(p1 - p0, p2 - p0)
        self.area = 0.5 * np.linalg.norm(n)
        self.n = n / np.linalg.norm(n)
        self.omega = float(ref._Sph(self.tri.ravel().tolist()).omega) if omega is None else omega

    def to_square(self, w):
        w = np.asarray(w, np.float64)
        x = w * ((self.n @ self.tri[0]) / (w @ self.n))[:, None]
        b, _ = barycentrics(x, self.tri)
        s = np.clip(1 - b[:, 0], 0, 1)  # rounding of the direction puts a few ulps outside
        return np.stack([s * s, np.clip(b[:, 1] / np.where(s > 0, s, 1), 0, 1)], axis=1)

    def points(self, st):
        r = np.sqrt(st[:, :1])
        return (1 - r) * self.tri[0] + r * st[:, 1:] * self.tri[1] + r * (1 - st[:, 1:]) * self.tri[2]

    def density(self, st, direction_pdf=None):
        """The square density of directions of density direction_pdf (1 / omega)."""
        x = self.points(st)
        jac = self.area * np.abs(x @ self.n) / np.linalg.norm(x, axis=1) ** 3
        if direction_pdf is None:
            return jac / self.omega
        return jac * direction_pdf(x / np.linalg.norm(x, axis=1)[:, None])


def _plane_chi2(tri_sampled, bins, dtype, seed, scale=1.0):
    ts = np.asarray(tri_sampled, dtype)
    return validate.chi2_test(
        lambda n, rng: bins.to_square(mcwarp.square_to_spherical_triangle(rng.random((n, 2), dtype=dtype), ts)),
        lambda st: scale * bins.density(st), validate.Domain.square(), n_samples=N_CHI2, seed=seed,
        alpha=ALPHA_TEST)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("name", SIZE_CLASSES)
def test_spherical_chi2(name, dtype):
    """Per size class, against the exact density of the (rounded) vertices, binned on the
    triangle's own plane (PlaneBins)."""
    tri = np.asarray(SIZE_CLASSES[name], dtype).astype(np.float64)
    res = _plane_chi2(tri, PlaneBins(tri), dtype, seed_of("spherical", name, dtype.__name__))
    assert res.passed and res.dof >= 20, str(res)


def _cap_of(tri):
    """The cap about the centroid direction that just covers the triangle."""
    S = ref._Sph(np.asarray(tri, float).ravel().tolist())
    c = ref._unit(ref._add(ref._add(S.A, S.B), S.C))
    t_max = max(1 - ref._dot(c, V) for V in (S.A, S.B, S.C))
    return tuple(float(x) for x in c), min(2.0, float(t_max) * (1 + 1e-6))


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
@pytest.mark.parametrize("name", ["unit at d=1", "near 2 pi"])
def test_spherical_chi2_cap_bins(name, dtype):
    """The same on equal-area cap bins about the centroid direction, t_max just covering
    the triangle.  Only for triangles that fill their cap: for smaller or thinner ones
    the adaptive cubature misses the support in cells the triangle only grazes (a corner,
    a sliver crossing many cells) and reports their samples as impossible; PlaneBins
    resolve those."""
    tri = np.asarray(SIZE_CLASSES[name], dtype).astype(np.float64)
    axis, t_max = _cap_of(tri)
    res = validate.chi2_test(
        lambda n, rng: mcwarp.square_to_spherical_triangle(rng.random((n, 2), dtype=dtype), tri.astype(dtype)),
        lambda x: mcwarp.square_to_spherical_triangle_pdf(x, tri), validate.Domain.cap(axis=axis, t_max=t_max),
        n_samples=N_CHI2, seed=seed_of("spherical cap", name, dtype.__name__), alpha=ALPHA_TEST)
    assert res.passed and res.dof >= 20, str(res)


@pytest.mark.parametrize("name", list(SIZE_CLASSES))
def test_spherical_chi2_power(name):
    """The same test must reject a 2 % error: samples of the triangle with vertex 2 moved
    by 2 % of the edge from vertex 1 (small triangles); for the triangle near 2 pi, whose
    directions hardly depend on where its vertices are, a pdf 2 % high, on the cap bins
    of test_spherical_chi2_cap_bins (on PlaneBins most samples fall in the few cells
    about the foot of the eye, and a normalisation error is only marginally visible)."""
    tri = SIZE_CLASSES[name]
    bins = PlaneBins(tri)
    if name == "near 2 pi":
        axis, t_max = _cap_of(tri)
        res = validate.chi2_test(
            lambda n, rng: mcwarp.square_to_spherical_triangle(rng.random((n, 2)), tri),
            lambda x: 1.02 * mcwarp.square_to_spherical_triangle_pdf(x, tri),
            validate.Domain.cap(axis=axis, t_max=t_max), n_samples=N_CHI2,
            seed=seed_of("spherical cap", name, "float64"), alpha=ALPHA_TEST)
    else:
        moved = tri.copy()
        moved[2] = tri[2] + 0.02 * (tri[2] - tri[1])
        res = _plane_chi2(moved, bins, np.float64, seed_of("spherical", name, "float64"))
    assert not res.passed, str(res)


@pytest.mark.parametrize("name", list(SIZE_CLASSES) + ["sliver 1e-6 at d=10", "edge near 180 degrees"])
def test_spherical_jacobian_integral_round_trip(name):
    """pdf x |det J| == 1 (central differences, steps of 1e-6 in u; not for the 1e-7 rad
    sliver: its directions move by ~1e-13 per step in u.y, so float64 rounding leaves
    ~1e-3 in the differences, and a larger step meets the sqrt(u.x) of the arc near B);
    the pdf integrates to 1 over the triangle (1e-6, on PlaneBins' square, with mcwarp's
    own pdf) and is 0 at directions beyond the edges; the round trip holds to the
    conditioning."""
    tri = SIZE_CLASSES.get(name, dict(DEGENERATE).get(name))
    u = np.random.default_rng(11).random((3000, 2)) * (1 - 2e-3) + 1e-3
    u = u[np.abs(u[:, 1] - 0.5) > 1e-3]  # u.y = 1/2 switches the side the map measures from
    f = lambda v: mcwarp.square_to_spherical_triangle(v, tri)  # noqa: E731
    pdf = lambda x: mcwarp.square_to_spherical_triangle_pdf(x, tri)  # noqa: E731
    if "1e-6" not in name:
        r = validate.jacobian_ratio(f, pdf, u)
        assert np.all(np.isfinite(r)) and np.max(np.abs(r - 1)) <= 2e-5, np.max(np.abs(r - 1))
    bins = PlaneBins(tri)
    value, err = validate.pdf_integral(lambda st: bins.density(st, pdf), validate.Domain.square(), rtol=1e-8)
    assert abs(value - 1) <= 1e-6, (value, err)
    S = ref._Sph(np.asarray(tri, float).ravel().tolist())
    c = np.array([float(x) for x in ref._unit(ref._add(ref._add(S.A, S.B), S.C))])
    beyond = [c - (float(S.omega) ** 0.5 + 1e-3) * np.array([float(x) for x in n]) for n in S.normals]
    beyond = [b / np.linalg.norm(b) for b in beyond]  # pdfs take unit directions
    assert np.all(pdf(np.array(beyond)) == 0)
    # round trip: limited by the conditioning eps / h, h the triangle's smallest angular
    # height (~ omega / its longest edge)
    h = float(S.omega) / max(float(ref._norm(ref._sub(X, Y))) for X, Y in ((S.A, S.B), (S.B, S.C), (S.C, S.A)))
    err = validate.round_trip(f, lambda x: mcwarp.spherical_triangle_to_square(x, tri), u)
    assert np.max(err) <= max(1e-9, 100 * eps_of(np.float64) / h), np.max(err)


@pytest.mark.parametrize("dtype", DTYPES, ids=IDS.get)
def test_spherical_f32_matches_f64(dtype):
    tri = TEST_TRIANGLE
    u = np.random.default_rng(12).random((20_000, 2)).astype(np.float32)
    w32 = mcwarp.square_to_spherical_triangle(u, tri.astype(np.float32)).astype(np.float64)
    w64 = mcwarp.square_to_spherical_triangle(u.astype(np.float64), tri.astype(np.float32).astype(np.float64))
    assert np.max(np.abs(w32 - w64)) <= 4 * eps_of(np.float32)


def test_solid_angle_table_rows():
    """The rows the accuracy document prints: ours within 8 ulps everywhere; the textbook
    forms lose digits on the tiny triangles (and are not asserted beyond that)."""
    rows = ref.solid_angle_rows()
    assert rows and all(len(r) == 6 for r in rows)
    for label, tag, ours, acos_, asin_, vos in rows:
        assert ours <= 8, (label, tag, ours)
    tiny32 = [r for r in rows if r[1] == "f32" and r[0].startswith("unit triangle at d=1e4 (")]
    assert tiny32 and tiny32[0][3] > 1e6 and tiny32[0][4] > 1e6 and tiny32[0][5] > 1e4
