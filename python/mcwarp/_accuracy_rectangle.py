"""mpmath references of the spherical-rectangle warp (csrc/mcwarp/impl/rectangle.inl).

``REFERENCES = {stem: (forward, pdf, inverse)}`` for ``python/mcwarp/accuracy.py``: each
implements the documented definition exactly, at the working precision of mpmath (the
caller sets ``mp.dps = 50``), from the rectangle as the working precision holds it:

* the rectangle: corner s, edges ex, ey (the 9 parameters, exact), sampled as the exact
  rectangle of edges ex and ey' = ey - (ex.ey / ex.ex) ex in the plane through s; local
  frame X = ex / |ex|, Y = ey' / |ey'|, Z the plane's normal with s.Z > 0; the rectangle is
  [x0, x0 + |ex|] x [y0, y0 + |ey'|] at height z0 = s.Z;
* forward: u clamped to [0, 1 - ulp]; x_u the root of Omega([x0, x_u] x Y) = u0 Omega
  (bisection then Newton, to the full 50 digits); y_v = h_v d / sqrt(1 - h_v^2) with
  h_v = h0 + u1 (h1 - h0); the unit vector of x_u X + y_v Y + z0 Z;
* pdf: 1 / Omega where n.w >= -8 eps |w| for the four unit inward edge-plane normals n, else 0;
* inverse: the point where w meets the plane, clamped to the rectangle (directions not
  towards the plane go to the edge they point at), u0 = Omega([x0, x] x Y) / Omega,
  u1 = (h(y) - h0) / (h1 - h0), clamped to [0, 1 - ulp].

Omega of a rectangle is the closed form F(x1, y1) - F(x0, y1) - F(x1, y0) + F(x0, y0),
F = atan(x y / (z r)); its cancellation (up to ~25 digits for the rows here) is harmless
at 50 digits.

Also: ``SWEEPS`` (the rows of the accuracy table), ``limit`` (where a bound cannot hold),
``lobe_axis`` (None: the warp has no lobe axis), ``solid_angle_rows`` (our solid angle
against the textbook angle-sum form, per row and precision) and ``geometry`` (the exact
local description, for tests).
"""
from __future__ import annotations

import math

import mpmath
import numpy as np

mp = mpmath.mp
from ._mp import _clamp_open  # noqa: F401
STEM = "square_to_spherical_rectangle"
INVERSE = "spherical_rectangle_to_square"


# --------------------------------------------------------------------------- geometry

class Rect:
    """The exact local description of a rectangle given by 9 numbers (mpf)."""

    def __init__(self, q):
        v = [mpmath.mpf(float(c)) for c in np.asarray(q, dtype=np.float64).ravel()]
        s, ex, ey = v[0:3], v[3:6], v[6:9]
        dot = lambda a, b: sum(p * r for p, r in zip(a, b))
        cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        c = dot(ex, ey) / dot(ex, ex)
        eyp = [b - c * a for a, b in zip(ex, ey)]
        n = cross(ex, ey)
        lx, wy, ln = mpmath.sqrt(dot(ex, ex)), mpmath.sqrt(dot(eyp, eyp)), mpmath.sqrt(dot(n, n))
        h = dot(s, n)
        sign = 1 if h > 0 else -1
        self.X = [a / lx for a in ex]
        self.Y = [a / wy for a in eyp]
        self.Z = [sign * a / ln for a in n]
        self.x0, self.y0, self.z0 = dot(s, self.X), dot(s, self.Y), abs(h) / ln
        self.wx, self.wy = lx, wy
        self.x1, self.y1 = self.x0 + lx, self.y0 + wy
        self.omega = solid_angle(self.x0, self.x1, self.y0, self.y1, self.z0)

    def local(self, w):
        return [sum(a * b for a, b in zip(w, axis)) for axis in (self.X, self.Y, self.Z)]

    def world(self, p):
        return [p[0] * self.X[i] + p[1] * self.Y[i] + p[2] * self.Z[i] for i in range(3)]

    def h(self, x, y):
        return y / mpmath.sqrt(x * x + self.z0 ** 2 + y * y)

    def strip(self, a, b):
        """Omega([a, b] x [y0, y1])."""
        return solid_angle(a, b, self.y0, self.y1, self.z0)

    def x_of_u(self, u0):
        """The root of Omega([x0, x] x Y) = u0 Omega."""
        if u0 == 0:
            return self.x0
        target = u0 * self.omega
        lo, hi = self.x0, self.x1
        for _ in range(40):
            mid = (lo + hi) / 2
            if self.strip(self.x0, mid) < target:
                lo = mid
            else:
                hi = mid
        x = (lo + hi) / 2
        for _ in range(8):
            d2 = x * x + self.z0 ** 2
            fp = self.z0 * (self.h(x, self.y1) - self.h(x, self.y0)) / d2
            step = (self.strip(self.x0, x) - target) / fp
            x = min(max(x - step, self.x0), self.x1)
            if abs(step) <= mpmath.mpf(10) ** (-mp.dps + 5) * (abs(x) + self.wx):
                break
        return x

    def y_of_u(self, x, u1):
        d = mpmath.sqrt(x * x + self.z0 ** 2)
        h0, h1 = self.h(x, self.y0), self.h(x, self.y1)
        hv = h0 + u1 * (h1 - h0)
        return hv * d / mpmath.sqrt(1 - hv * hv)

    def normals(self):
        """Unit inward normals of the four edge planes, in local coordinates."""
        z = self.z0
        out = []
        for e, sgn, axis in ((self.x0, 1, 0), (self.x1, -1, 0), (self.y0, 1, 1), (self.y1, -1, 1)):
            n = mpmath.sqrt(z * z + e * e)
            v = [mpmath.mpf(0)] * 3
            v[axis] = sgn * z / n
            v[2] = -sgn * e / n
            out.append(v)
        return out


def solid_angle(x0, x1, y0, y1, z):
    """Omega of [x0, x1] x [y0, y1] at height z > 0, closed form (exact in mpmath)."""
    def F(x, y):
        return mpmath.atan(x * y / (z * mpmath.sqrt(x * x + y * y + z * z)))
    return F(x1, y1) - F(x0, y1) - F(x1, y0) + F(x0, y0)


_CACHE = {}


def geometry(q):
    """The exact Rect of the 9 parameters q (cached per value and precision)."""
    key = (tuple(float(c) for c in np.asarray(q, dtype=np.float64).ravel()), mp.dps)
    if key not in _CACHE:
        _CACHE[key] = Rect(q)
    return _CACHE[key]


def _forward(u, q, P):
    r = geometry(q[0])
    x = r.x_of_u(_clamp_open(u[0], P))
    y = r.y_of_u(x, _clamp_open(u[1], P))
    y = min(max(y, r.y0), r.y1)
    p = r.world([x, y, r.z0])
    n = mpmath.sqrt(sum(c * c for c in p))
    return [c / n for c in p]


def _pdf(w, q, P):
    r = geometry(q[0])
    lw = r.local(w)
    length = mpmath.sqrt(sum(c * c for c in lw))
    if length == 0:
        return mpmath.mpf(0)
    ok = all(sum(a * b for a, b in zip(n, lw)) >= -P.slack * length for n in r.normals())
    return 1 / r.omega if ok else mpmath.mpf(0)


def _inverse(w, q, P):
    r = geometry(q[0])
    lx, ly, lz = r.local(w)
    if lz > 0:
        x, y = r.z0 * lx / lz, r.z0 * ly / lz
    else:
        x = r.x1 if lx > 0 else r.x0
        y = r.y1 if ly > 0 else r.y0
    x = min(max(x, r.x0), r.x1)
    y = min(max(y, r.y0), r.y1)
    u0 = r.strip(r.x0, x) / r.omega
    h0, h1 = r.h(x, r.y0), r.h(x, r.y1)
    u1 = (r.h(x, y) - h0) / (h1 - h0)
    return [_clamp_open(u0, P), _clamp_open(u1, P)]


REFERENCES = {STEM: (_forward, _pdf, _inverse)}


# --------------------------------------------------------------------------- sweeps

def _params(s, ex, ey):
    return (np.array([s, ex, ey], dtype=np.float64),)


# A square of side 9/8 in a rotated frame whose edges are exact in binary: ex = (1, 4, 8) / 8,
# ey = (4, 7, -4) / 8 (exactly perpendicular), normal direction (8, -4, 1).  The viewpoint
# is placed with integer multiples of these vectors plus the centre offset, so every
# coordinate is exact in float32 for the distances used.
_EX = np.array([1.0, 4.0, 8.0]) / 8
_EY = np.array([4.0, 7.0, -4.0]) / 8
_N = np.array([8.0, -4.0, 1.0])  # |_N| = 9
_HALF = -(_EX + _EY) / 2         # corner relative to the centre


def _rotated(k_normal, k_side):
    """Corner relative to the viewpoint: the centre at k_normal * _N + k_side * 8 * _EX."""
    centre = k_normal * _N + k_side * 8 * _EX
    return _params(_HALF + centre, _EX, _EY)


def _axis_aligned(x, y, z, size=1.0):
    return _params([x, y, z], [size, 0.0, 0.0], [0.0, size, 0.0])


DISTANCES = (1, 10, 100, 1000, 10000)


def _sweeps():
    rows = []
    for d in DISTANCES:
        k = max(d // 9, 1) if d > 1 else 1 / 8
        rows.append((STEM, f"face-on, d~{d:g}", _rotated(k, 0)))
        rows.append((STEM, f"oblique 45deg, d~{d:g}", _rotated(k, k)))
    for d in DISTANCES:
        for h in (1e-3, 1e-6):
            rows.append((STEM, f"edge-on h={h:g}, d={d:g}", _axis_aligned(d, -0.5, h)))
    rows.append((STEM, "edge-on h=1e-6 below, d=10", _axis_aligned(10.0, -0.5, -1e-6)))
    rows.append((STEM, "above the centre, h=1e-6", _axis_aligned(-0.5, -0.5, 1e-6)))
    rows.append((STEM, "near an edge, h=1e-6, 1e-3 outside", _axis_aligned(1e-3, -0.5, 1e-6)))
    rows.append((STEM, "default test rectangle", _params([-0.5, -0.3, 1.2], [1.0, 0.0, 0.2], [0.0, 0.8, 0.0])))
    return rows


SWEEPS = _sweeps()


def _rows():
    return {label: params for _, label, params in SWEEPS}


def limit(stem, label, tag, metric):
    """Why a bound cannot hold for a row (conditioning), or None."""
    if stem != STEM:
        return None
    if metric == "sin":
        return ("no lobe axis: a direction into a rectangle 1e-4 rad across cannot hold its "
                "offset from any axis to better than ~eps absolute (see lobe_axis)")
    params = _rows().get(label)
    if metric == "inverse" and params is not None:
        q = np.asarray(params[0], dtype=np.float64)
        rotated = np.count_nonzero(q[1:]) > 2   # edges not along coordinate axes
        distance = np.linalg.norm(q[0] + 0.5 * (q[1] + q[2])) / np.linalg.norm(q[1])
        if rotated and distance > 5:
            return ("the inverse is backward stable (the exact inverse of a direction within a "
                    "few ulps of 1 of the given one); in a rotated frame the direction's local "
                    "coordinates carry ~eps absolute error, so u moves by ~eps times the "
                    "distance in rectangle sizes (1e4 ulps at 1e4); in an exact frame (edges "
                    "along the axes) the bound holds at any distance")
    return None


def lobe_axis(stem, params):
    """None: the rectangle has no lobe axis to measure sin(theta) about."""
    return None


# --------------------------------------------------------------------------- textbook

def _textbook_solid_angle(q, dt):
    """g0 + g1 + g2 + g3 - 2 pi (angles between edge-plane normals; PBRT-v4's
    SampleSphericalRectangle, after Urena et al.), every step in the precision dt."""
    q = np.asarray(q, dtype=dt).reshape(3, 3)
    s, ex, ey = q[0], q[1], q[2]
    exl, eyl = np.sqrt(np.dot(ex, ex)), np.sqrt(np.dot(ey, ey))
    x_axis, y_axis = ex / exl, ey / eyl
    z_axis = np.cross(x_axis, y_axis)
    x0, y0, z0 = np.dot(s, x_axis), np.dot(s, y_axis), np.dot(s, z_axis)
    if z0 > 0:
        z0 = -z0
    x1, y1 = x0 + exl, y0 + eyl
    v00, v01 = np.array([x0, y0, z0], dt), np.array([x0, y1, z0], dt)
    v10, v11 = np.array([x1, y0, z0], dt), np.array([x1, y1, z0], dt)

    def unit(v):
        return v / np.sqrt(np.dot(v, v))

    n0, n1 = unit(np.cross(v00, v10)), unit(np.cross(v10, v11))
    n2, n3 = unit(np.cross(v11, v01)), unit(np.cross(v01, v00))

    def angle(a, b):
        return np.arccos(np.clip(np.dot(a, b), dt(-1), dt(1)))

    g = angle(-n0, n1) + angle(-n1, n2) + angle(-n2, n3) + angle(-n3, n0)
    return dt(g - dt(2 * math.pi))


def solid_angle_rows():
    """(label, tag, ours_ulps, textbook_ulps) per sweep row and precision: the relative
    error of our solid angle (1 / pdf at the rectangle's centre direction) and of the
    textbook angle sum in the same precision, in ulps, against 50 digits."""
    import mcwarp

    old = mp.dps
    mp.dps = 50
    try:
        rows = []
        for stem, label, params in SWEEPS:
            for tag, dt in (("f32", np.float32), ("f64", np.float64)):
                q = np.asarray(params[0], dtype=dt)
                eps = float(np.finfo(dt).eps)
                exact = geometry(q).omega
                centre = mcwarp.square_to_spherical_rectangle(np.array([0.5, 0.5], dt), q)
                ours = 1 / mpmath.mpf(float(mcwarp.square_to_spherical_rectangle_pdf(centre, q)))
                with np.errstate(all="ignore"):
                    book = mpmath.mpf(float(_textbook_solid_angle(q, dt)))
                rows.append((label, tag, float(abs(ours - exact) / exact / eps),
                             float(abs(book - exact) / exact / eps)))
        return rows
    finally:
        mp.dps = old
