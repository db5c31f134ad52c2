"""mpmath references and accuracy sweeps of the triangle module (``mcwarp.accuracy``).

Each reference computes, at ``mp.dps = 50``, the exact result of the warp's *documented
definition* (csrc/mcwarp/impl/triangle.inl), including its clamps and support slacks,
from the inputs as the working precision holds them:

* ``square_to_uniform_triangle``: Heitz's map ``b = (u0 - u1/2, u1/2)`` or
  ``(u0/2, u1 - u0/2)``, pdf 2 on the reference triangle widened by 8 ulp, inverse
  ``(b0 + b1, 2 b1)`` or ``(2 b0, b0 + b1)``.
* ``square_to_uniform_triangle_3d``: ``p = b0 p0 + b1 p1 + b2 p2`` with ``b2 = 1 -
  max(u0, u1)``; pdf ``1 / area`` within 16 ulp of the largest vertex coordinate of the
  plane and of the edges; inverse: the barycentrics of the point's projection on the
  plane, then Heitz's inverse.
* ``square_to_spherical_triangle``: Arvo's map with u.x the position on the arc from
  B (1 - cos = u.x (1 - B.C'')) and u.y the area fraction, C'' from the closed-form root
  of the Van Oosterom-Strackee equation (checked against an independent angle-sum
  area in tests/test_triangle.py); pdf ``1 / omega`` inside the three edge great circles
  widened by an angular slack of 8 ulp (and w . (A + B + C) >= 0 when the triangle lies
  in that hemisphere with the margin the C setup uses); inverse as documented.

:func:`solid_angle_rows` measures the solid angle of tiny, distant and degenerate
triangles: ours (``1 / pdf`` at an inside direction) against the textbook forms
computed in the same precision.
"""
from __future__ import annotations

import math

import mpmath
import numpy as np

mp = mpmath.mp
DIGITS = 50

SPHERICAL = "square_to_spherical_triangle"
PLANAR = "square_to_uniform_triangle"
PLANAR_3D = "square_to_uniform_triangle_3d"


# --------------------------------------------------------------------------- helpers

def _flat(q):
    """A 9-value triangle parameter (nested or flat, numbers or mpf) as a list of mpf."""
    out = []

    def walk(x):
        if isinstance(x, (list, tuple, np.ndarray)):
            for y in x:
                walk(y)
        else:
            out.append(mpmath.mpf(float(x)) if not isinstance(x, mpmath.mpf) else x)

    walk(q)
    if len(out) != 9:
        raise ValueError(f"a triangle parameter has 9 values, got {len(out)}")
    return out


def _points(q):
    v = _flat(q)
    return [v[0:3], v[3:6], v[6:9]]


def _sub(a, b):
    return [x - y for x, y in zip(a, b)]


def _add(a, b):
    return [x + y for x, y in zip(a, b)]


def _scale(a, s):
    return [x * s for x in a]


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _norm(a):
    return mpmath.sqrt(_dot(a, a))


def _unit(a):
    return _scale(a, 1 / _norm(a))


def _clamp01(x):
    return min(max(x, mpmath.mpf(0)), mpmath.mpf(1))


def _clamp_open(x, P):
    return min(max(x, mpmath.mpf(0)), P.one_minus)


# --------------------------------------------------------------------------- planar

def _heitz(u):
    u0, u1 = _clamp01(u[0]), _clamp01(u[1])
    if u0 < u1:
        return [u0 / 2, u1 - u0 / 2], 1 - u1
    return [u0 - u1 / 2, u1 / 2], 1 - u0


def _heitz_inverse(b, P):
    if b[0] > b[1]:
        return [_clamp_open(b[0] + b[1], P), _clamp_open(2 * b[1], P)]
    return [_clamp_open(2 * b[0], P), _clamp_open(b[0] + b[1], P)]


def _tri_fwd(u, q, P):
    return _heitz(u)[0]


def _tri_pdf(b, q, P):
    ok = b[0] >= -P.slack and b[1] >= -P.slack and b[0] + b[1] <= 1 + P.slack
    return mpmath.mpf(2) if ok else mpmath.mpf(0)


def _tri_inv(b, q, P):
    return _heitz_inverse(b, P)


def _tri3_geometry(q):
    p0, p1, p2 = _points(q)
    e1, e2 = _sub(p1, p0), _sub(p2, p0)
    n = _cross(e1, e2)
    return p0, p1, p2, e1, e2, n


def _tri3_fwd(u, q, P):
    p0, p1, p2 = _points(q)
    (b0, b1), b2 = _heitz(u)
    return [b0 * x + b1 * y + b2 * z for x, y, z in zip(p0, p1, p2)]


def _tri3_coords(x, q):
    """Barycentrics (b0, b1, b2) of x's projection on the plane, signed distance, heights."""
    p0, p1, p2, e1, e2, n = _tri3_geometry(q)
    nn = _dot(n, n)
    d0 = _sub(x, p0)
    b1 = _dot(_cross(d0, e2), n) / nn
    b2 = _dot(_cross(e1, d0), n) / nn
    b0 = 1 - b1 - b2
    dist = _dot(d0, n) / mpmath.sqrt(nn)
    # |g_k| = 1 / height_k = |opposite edge| / |n|
    g = [_norm(_sub(p2, p1)) / mpmath.sqrt(nn), _norm(e2) / mpmath.sqrt(nn), _norm(e1) / mpmath.sqrt(nn)]
    return [b0, b1, b2], dist, g


def _tri3_pdf(x, q, P):
    p0, p1, p2, e1, e2, n = _tri3_geometry(q)
    big = max(abs(c) for c in _flat(q))
    tol = 2 * P.slack * big
    b, dist, g = _tri3_coords(x, q)
    ok = abs(dist) <= tol and all(bk >= -tol * gk for bk, gk in zip(b, g))
    return 2 / _norm(n) if ok else mpmath.mpf(0)


def _tri3_inv(x, q, P):
    b, _, _ = _tri3_coords(x, q)
    return _heitz_inverse(b[:2], P)


# --------------------------------------------------------------------------- spherical

class _Sph:
    """The exact spherical triangle of the (rounded) parameter: unit vertices, T, ..."""

    def __init__(self, q):
        p0, p1, p2 = _points(q)
        self.A, self.B, self.C = _unit(p0), _unit(p1), _unit(p2)
        A, B, C = self.A, self.B, self.C
        self.T = _dot(A, _cross(B, C))
        self.abs_t = abs(self.T)
        self.sign = 1 if self.T > 0 else -1
        self.a1 = 1 + _dot(A, B)
        self.e = _dot(_sub(B, C), _sub(C, A))
        self.q = _dot(_sub(C, A), _sub(C, A))
        self.omega = 2 * mpmath.atan2(self.abs_t, 2 * self.a1 + self.e)
        m = _add(_add(A, B), C)
        m_min = min(_dot(m, A), _dot(m, B), _dot(m, C))
        self.m = m if m_min > _norm(m) / 16 else None
        self.normals = [_scale(_unit(_cross(A, B)), self.sign), _scale(_unit(_cross(B, C)), self.sign),
                        _scale(_unit(_cross(C, A)), self.sign)]

    def s_of(self, u0):
        """C' = A + s (C - A) with area(A, B, C'') = u0 omega (clamped to [0, 1])."""
        half = u0 * self.omega / 2
        sn, cs = mpmath.sin(half), mpmath.cos(half)
        k = self.a1 * sn
        m = self.abs_t * cs - self.e * sn
        d = m * m - self.q * k * k
        if d == 0:
            return mpmath.mpf(0)
        s = k * (2 * m - self.q * k) / d
        return min(max(s, mpmath.mpf(0)), mpmath.mpf(1))

    def arc(self, s):
        cp = _add(self.A, _scale(_sub(self.C, self.A), s))
        return cp, _unit(cp)

    def omega_of(self, s):
        cp, _ = self.arc(s)
        return 2 * mpmath.atan2(s * self.abs_t, self.a1 * (1 + _norm(cp)) + s * self.e)


_SPH_CACHE = {}


def _sph(q):
    key = tuple(float(c) for c in _flat(q)) + (mp.dps,)
    if key not in _SPH_CACHE:
        if len(_SPH_CACHE) > 64:
            _SPH_CACHE.clear()
        _SPH_CACHE[key] = _Sph(q)
    return _SPH_CACHE[key]


def _sph_fwd(u, q, P):
    S = _sph(q)
    u_arc, u_area = _clamp01(u[0]), _clamp01(u[1])
    s = S.s_of(u_area)
    _, c2 = S.arc(s)
    B = S.B
    t_max = 1 - _dot(B, c2)
    t = u_arc * t_max
    perp = _sub(c2, _scale(B, _dot(B, c2)))
    lp = _norm(perp)
    sin_t = mpmath.sqrt(max(t * (2 - t), mpmath.mpf(0)))
    if lp == 0:
        return list(B)
    return [b * (1 - t) + sin_t * p / lp for b, p in zip(B, perp)]


def _sph_pdf(w, q, P):
    S = _sph(q)
    ok = all(_dot(w, n) >= -P.slack for n in S.normals)
    if S.m is not None:
        ok = ok and _dot(w, S.m) >= 0
    return 1 / S.omega if ok else mpmath.mpf(0)


def _sph_inv(w, q, P):
    S = _sph(q)
    w = _unit(w)
    A, B, C = S.A, S.B, S.C
    bxw = _cross(B, w)
    den = _dot(bxw, _sub(C, A))
    s = -_dot(A, bxw) / den if den != 0 else mpmath.mpf(0)
    s = min(max(s, mpmath.mpf(0)), mpmath.mpf(1))
    _, c2 = S.arc(s)
    t_max = 1 - _dot(B, c2)
    t = 1 - _dot(B, w)
    u_arc = t / t_max if t_max > 0 else mpmath.mpf(0)
    return [_clamp_open(u_arc, P), _clamp_open(S.omega_of(s) / S.omega, P)]


REFERENCES = {
    PLANAR: (_tri_fwd, _tri_pdf, _tri_inv),
    PLANAR_3D: (_tri3_fwd, _tri3_pdf, _tri3_inv),
    SPHERICAL: (_sph_fwd, _sph_pdf, _sph_inv),
}


# --------------------------------------------------------------------------- sweeps

def _rotation(seed):
    """A fixed random rotation (so that no coordinate difference is trivially exact)."""
    rng = np.random.default_rng(seed)
    qm, r = np.linalg.qr(rng.normal(size=(3, 3)))
    return qm * np.sign(np.diag(r))


#: The unit right triangle (legs 1) facing the viewer at distance d along +z ...
def unit_triangle(d, rotate=None):
    tri = np.array([[0.0, 0.0, d], [1.0, 0.0, d], [0.0, 1.0, d]])
    if rotate is not None:
        tri = tri @ _rotation(rotate).T
    return tri


def spherical_cases():
    """(label, 3x3 vertices) of the spherical-triangle accuracy and test rows."""
    rows = [("octant", np.eye(3)),
            ("test triangle", np.array([[0.2, -0.1, 1.0], [1.5, 0.3, 0.7], [-0.4, 1.1, 0.9]]))]
    for d in (1.0, 10.0, 1e2, 1e3, 1e4):
        rows.append((f"unit at d={d:g}", unit_triangle(d)))
    for d in (1e2, 1e4):
        rows.append((f"unit at d={d:g}, rotated", unit_triangle(d, rotate=7)))
    rows.append(("unit at d=1e4, clockwise", unit_triangle(1e4)[[0, 2, 1]]))
    rows.append(("unit at d=1e4 about -z", unit_triangle(-1e4)))
    # slivers: a unit-long triangle of width 1e-3 and 1e-6 at distance 10
    rows.append(("sliver 1e-3 at d=10", np.array([[0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [0.5, 1e-3, 10.0]])))
    rows.append(("sliver 1e-6 at d=10", np.array([[0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [0.5, 1e-6, 10.0]])))
    # seen almost edge-on: the plane passes 1e-3 from the viewpoint
    rows.append(("edge-on 1e-3", np.array([[1.0, 0.0, 1e-3], [0.0, 1.0, 1e-3], [-1.0, -0.5, 1e-3]])))
    # near a hemisphere: vertices 1e-2 above the equator, 120 degrees apart
    h = 1e-2
    rows.append(("near 2 pi (1e-2)", np.array([[1.0, 0.0, h], [-0.5, math.sqrt(0.75), h],
                                               [-0.5, -math.sqrt(0.75), h]])))
    return rows


def sweeps():
    """(stem, label, params) rows of the accuracy table."""
    out = [(PLANAR, "", ())]
    out.append((PLANAR_3D, "test triangle", (np.array([[0.2, -0.1, 1.0], [1.5, 0.3, 0.7], [-0.4, 1.1, 0.9]]),)))
    out.append((PLANAR_3D, "unit at d=1e4", (unit_triangle(1e4, rotate=3),)))
    out.append((PLANAR_3D, "sliver 1e-4", (np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 1e-4, 0.0]]),)))
    for label, tri in spherical_cases():
        out.append((SPHERICAL, label, (tri,)))
    return out


#: The rows of the accuracy table (stem, label, params), stiff rows included.
SWEEPS = sweeps()


def limit(stem, label, tag, metric):
    """Why a bound cannot hold for this row (conditioning), or None."""
    if stem == SPHERICAL and metric == "inverse" and (
            any(f"d={d}" in label for d in ("100", "1000", "10000")) or "sliver" in label):
        return ("the inverse is ill-conditioned in the direction: w is a unit vector in world "
                "coordinates, held to ~eps absolute, and a change of eps in w moves u by ~eps / h, "
                "h the triangle's angular size (its height for a sliver; u.y also near B); the "
                "vertex directions are held to the same eps, so the inverse at the rounded w is "
                "exact only to that: a 1e-8 sr triangle (h = 1e-4) loses ~1e4 ulps of u in float32 "
                "as in float64, while its directions are accurate to an ulp of 1")
    if stem == SPHERICAL and metric == "sin":
        return ("sin(theta) about the vertex B is ~h for a triangle of angular size h (and -> 0 at "
                "u.x = 0), while a unit vector in world coordinates holds it only to ~eps absolute: "
                "relative error eps / h")
    if stem == PLANAR_3D and metric in ("angle", "component"):
        return ("a point is stored to an ulp of its own coordinates, not of 1: a triangle 1e4 from "
                "the origin has ~1e4 ulps of 1 of absolute rounding (the relative point error, the "
                "'sin' column here, is < 1 ulp)")
    if stem == PLANAR_3D and metric == "inverse" and label != "test triangle":
        return ("a point of a small or distant triangle is stored to an ulp of its coordinates, "
                "|p| eps, against the triangle's size: u moves by ~|p| eps / size")
    return None


def lobe_axis(stem, params):
    """The spherical triangle's directions are measured about its vertex B (the pole of
    the map: u.x = 0 gives B for every u.y)."""
    if stem == SPHERICAL:
        return _sph(params[0]).B
    return None


# --------------------------------------------------------------------------- solid angles

def _np_unit(v):
    return v / np.sqrt(np.sum(v * v, axis=-1, keepdims=True))


def textbook_solid_angles(tri, dtype):
    """Solid angle by the textbook forms, every operation in ``dtype``:
    (angle sum via acos, angle sum via pbrt's asin AngleBetween, VOS on unit vertices)."""
    dt = np.dtype(dtype).type
    v = np.asarray(tri, dtype=dtype)
    a, b, c = (_np_unit(v[i]) for i in range(3))
    n_ab, n_bc, n_ca = (_np_unit(np.cross(x, y)) for x, y in ((a, b), (b, c), (c, a)))

    def acos_angle(x, y):
        return np.arccos(np.clip(np.dot(x, y), dt(-1), dt(1)))

    def asin_angle(x, y):  # pbrt-v4 AngleBetween
        if np.dot(x, y) < 0:
            return dt(np.pi) - dt(2) * np.arcsin(np.clip(np.sqrt(np.sum((x + y) ** 2)) / dt(2), dt(-1), dt(1)))
        return dt(2) * np.arcsin(np.clip(np.sqrt(np.sum((y - x) ** 2)) / dt(2), dt(-1), dt(1)))

    sums = []
    for angle in (acos_angle, asin_angle):
        alpha = angle(n_ab, -n_ca)
        beta = angle(n_bc, -n_ab)
        gamma = angle(n_ca, -n_bc)
        sums.append(abs((alpha + beta + gamma) - dt(np.pi)))
    vos = abs(dt(2) * np.arctan2(np.dot(a, np.cross(b, c)), dt(1) + np.dot(a, b) + np.dot(a, c) + np.dot(b, c)))
    return float(sums[0]), float(sums[1]), float(vos)


def exact_solid_angle(tri, dtype):
    """The solid angle of the triangle whose vertices are ``tri`` rounded to ``dtype``."""
    mp.dps = DIGITS
    v = np.asarray(tri, dtype=dtype).astype(np.float64)
    return _Sph(v.ravel().tolist()).omega


def ours_solid_angle(tri, dtype):
    """mcwarp's solid angle, as 1 / pdf at the sample u = (0.5, 0.5) (inside)."""
    import mcwarp

    v = np.asarray(tri, dtype=dtype)
    w = mcwarp.square_to_spherical_triangle(np.array([0.5, 0.5], dtype=dtype), v)
    return 1.0 / float(mcwarp.square_to_spherical_triangle_pdf(w, v))


def ulps(value, exact, dtype):
    eps = float(np.finfo(dtype).eps)
    return float(abs(mpmath.mpf(value) - exact) / exact / eps) if exact > 0 else math.inf


def solid_angle_cases():
    """(label, vertices) of the solid-angle table: tiny and distant unit triangles (in a
    general orientation, so that no coordinate difference is trivially exact), slivers,
    a plane through near the eye, large triangles."""
    rows = []
    for d, text in ((1.0, "1"), (10.0, "10"), (1e2, "1e2"), (1e3, "1e3"), (1e4, "1e4"), (1e5, "1e5")):
        rows.append((f"unit triangle at d={text} ({0.5 / d**2:.0e} sr)", unit_triangle(d, rotate=11)))
    rows.append(("unit triangle at d=1e4, facing the eye along +z", unit_triangle(1e4)))
    rot = _rotation(2)
    rows.append(("sliver 1 x 1e-4 at d=10", np.array([[0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [0.5, 1e-4, 10.0]]) @ rot.T))
    rows.append(("sliver 1 x 1e-6 at d=10", np.array([[0.0, 0.0, 10.0], [1.0, 0.0, 10.0], [0.5, 1e-6, 10.0]]) @ rot.T))
    rows.append(("plane 1e-4 from the eye, seen edge-on",
                 np.array([[1.0, 0.2, 1e-4], [0.3, 1.0, 1e-4], [0.9, 0.8, 1e-4]]) @ rot.T))
    rows.append(("octant (pi/2 sr)", np.eye(3) @ rot.T))
    rows.append(("near 2 pi (vertices 1e-3 above a great circle)",
                 np.array([[1.0, 0.0, 1e-3], [-0.5, math.sqrt(0.75), 1e-3], [-0.5, -math.sqrt(0.75), 1e-3]]) @ rot.T))
    return rows


def solid_angle_rows():
    """(label, tag, ours_ulps, textbook_acos_ulps, textbook_asin_ulps, vos_normalised_ulps)
    for tiny, distant and degenerate triangles: relative errors of the solid angle in ulps
    of the precision, against the exact solid angle of the rounded vertices."""
    out = []
    for label, tri in solid_angle_cases():
        for tag, dt in (("f32", np.float32), ("f64", np.float64)):
            exact = exact_solid_angle(tri, dt)
            ours = ours_solid_angle(tri, dt)
            acos_, asin_, vos = textbook_solid_angles(tri, dt)
            out.append((label, tag, ulps(ours, exact, dt), ulps(acos_, exact, dt), ulps(asin_, exact, dt),
                        ulps(vos, exact, dt)))
    return out
