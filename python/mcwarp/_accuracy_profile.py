"""50-digit references of the profile warps (mcwarp/profile.h), for ``make accuracy``.

Each reference computes the *documented definition* of a warp exactly (mpmath at
``mp.dps = 50``), with the clamps and nudges the C code documents:

* u is clamped to [0, 1 - ulp] (``P.one_minus``); the normal maps clamp it from below to
  ``U_MIN = 2^-122`` as well (Box-Muller: u.x to [2^-122, 1]);
* the tent's |x| is clamped to 1 - ulp, the linear (and bilinear) coordinates to
  [``P.sqrt_min``, 1 - ulp], the exponential's x to x_max;
* ends and corners are used as given (the C code's division by their maximum changes
  nothing in exact arithmetic).

``REFERENCES = {stem: (forward, pdf, inverse)}``: ``forward(u, q, P)`` takes u as a list of
mpf (length dim_in) and the parameters q as the working precision holds them (floats or
tuples of floats), and returns one mpf (1-D warps) or a list; ``pdf(x, q, P)`` and
``inverse(x, q, P)`` take the produced point (an mpf list, length dim_out).
"""
from __future__ import annotations

import math

import mpmath

mp = mpmath.mp
from ._mp import _az_unit, _clamp01, _clamp_open  # noqa: F401
DIGITS = 50

#: The smallest u of the normal maps (u = 0 is clamped to it in both precisions).
U_MIN = mpmath.mpf(2) ** -122


def _mpf(v):
    return mpmath.mpf(float(v))


# --------------------------------------------------------------------------- tent

def _tent(u, P):
    v = _clamp_open(u, P)
    m = min(v, 1 - v)
    a = min(1 - mpmath.sqrt(2 * m), P.one_minus)
    return -a if v < mpmath.mpf(0.5) else a


def _tent_pdf(x):
    return 1 - abs(x) if abs(x) <= 1 else mpmath.mpf(0)


def _tent_cdf(x, P):
    w = max(1 - abs(x), mpmath.mpf(0))
    m = w * w / 2
    return _clamp_open(m if x < 0 else 1 - m, P)


# --------------------------------------------------------------------------- linear

def _linear(u, a, b, P):
    """x of the linear density (1 - x) a + x b on [0, 1] (exact, then the C clamps)."""
    v = _clamp_open(u, P)
    d = a + mpmath.sqrt((1 - v) * a * a + v * b * b)
    x = v * (a + b) / d if d > 0 else mpmath.mpf(0)
    return min(max(x, P.sqrt_min), P.one_minus)


def _linear_pdf(x, a, b):
    return 2 * ((1 - x) * a + x * b) / (a + b) if 0 <= x <= 1 else mpmath.mpf(0)


def _linear_cdf(x, a, b, P):
    c = min(max(x, mpmath.mpf(0)), mpmath.mpf(1))
    return _clamp_open(c * ((2 - c) * a + c * b) / (a + b), P)


def _ends(q):
    return _mpf(q[0][0]), _mpf(q[0][1])


# --------------------------------------------------------------------------- bilinear

def _corners(q):
    return [_mpf(c) for c in q[0]]


def _bilinear(u, q, P):
    v00, v10, v01, v11 = _corners(q)
    y = _linear(u[1], v00 + v10, v01 + v11, P)
    x = _linear(u[0], (1 - y) * v00 + y * v01, (1 - y) * v10 + y * v11, P)
    return [x, y]


def _bilinear_pdf(p, q, P):
    v00, v10, v01, v11 = _corners(q)
    x, y = p
    if not (0 <= x <= 1 and 0 <= y <= 1):
        return mpmath.mpf(0)
    f = (1 - y) * ((1 - x) * v00 + x * v10) + y * ((1 - x) * v01 + x * v11)
    return 4 * f / (v00 + v10 + v01 + v11)


def _bilinear_inv(p, q, P):
    v00, v10, v01, v11 = _corners(q)
    y = min(max(p[1], mpmath.mpf(0)), mpmath.mpf(1))
    uy = _linear_cdf(y, v00 + v10, v01 + v11, P)
    c0, c1 = (1 - y) * v00 + y * v01, (1 - y) * v10 + y * v11
    ux = _linear_cdf(p[0], c0, c1, P) if c0 + c1 > 0 else _clamp_open(max(p[0], mpmath.mpf(0)), P)
    return [ux, uy]


# --------------------------------------------------------------------------- exponential

def _rate(q):
    return _mpf(q[0]), (mpmath.inf if math.isinf(q[1]) else _mpf(q[1]))


def _exponential(u, q, P):
    lam, x_max = _rate(q)
    v = _clamp_open(u, P)
    tail = mpmath.exp(-lam * x_max) if x_max != mpmath.inf else mpmath.mpf(0)
    x = -mpmath.log((1 - v) + v * tail) / lam
    return min(x, x_max)


def _exponential_pdf(x, q, P):
    lam, x_max = _rate(q)
    if not 0 <= x <= x_max:
        return mpmath.mpf(0)
    norm = -mpmath.expm1(-lam * x_max) if x_max != mpmath.inf else mpmath.mpf(1)
    return lam * mpmath.exp(-lam * x) / norm


def _exponential_cdf(x, q, P):
    lam, x_max = _rate(q)
    c = min(max(x, mpmath.mpf(0)), x_max)
    norm = -mpmath.expm1(-lam * x_max) if x_max != mpmath.inf else mpmath.mpf(1)
    return _clamp_open(-mpmath.expm1(-lam * c) / norm, P)


# --------------------------------------------------------------------------- normal

def normal_quantile(p):
    """The standard normal quantile of p in (0, 1), to the working precision: Newton on
    log Phi(x) = log p (lower half) or log Phi(-x) = log(1 - p), from a float start."""
    p = mpmath.mpf(p)
    lower = p < mpmath.mpf(0.5)
    m = p if lower else 1 - p
    # start: the asymptotic tail form or the central one, then Newton in log space
    if m < mpmath.mpf("0.1"):
        t = mpmath.sqrt(-2 * mpmath.log(m))
        x = -(t - (mpmath.log(t) + mpmath.log(2 * mp.pi) / 2) / t)
    else:
        x = mpmath.sqrt(2) * mpmath.erfinv(2 * m - 1)
    for _ in range(100):
        f = mpmath.log(mpmath.ncdf(x)) - mpmath.log(m)
        step = f * mpmath.ncdf(x) / mpmath.npdf(x)
        x -= step
        if abs(step) <= abs(x) * mpmath.mpf(10) ** (-mp.dps + 3) or step == 0:
            break
    return x if lower else -x


def _normal_u(u, P):
    return min(max(u, U_MIN), P.one_minus)


def _std_normal(u, q, P):
    return normal_quantile(_normal_u(u, P))


def _std_normal_pdf(x, q, P):
    return mpmath.npdf(x)


def _std_normal_cdf(x, q, P):
    return _clamp_open(mpmath.ncdf(x), P)


def _box_muller(u, q, P):
    ux = min(max(u[0], U_MIN), mpmath.mpf(1))
    r = mpmath.sqrt(-2 * mpmath.log(ux))
    phi = 2 * mp.pi * _clamp01(u[1])
    return [r * mpmath.cos(phi), r * mpmath.sin(phi)]


def _box_muller_pdf(p, q, P):
    return mpmath.exp(-(p[0] ** 2 + p[1] ** 2) / 2) / (2 * mp.pi)


def _box_muller_inv(p, q, P):
    return [_clamp_open(mpmath.exp(-(p[0] ** 2 + p[1] ** 2) / 2), P),
            _az_unit(mpmath.atan2(p[1], p[0]), P)]


# --------------------------------------------------------------------------- table

def _one(f):
    """Adapt a 1-D function of a point to the list convention of the harness."""
    return lambda x, q, P: f(x[0] if isinstance(x, (list, tuple)) else x, q, P)


REFERENCES = {
    "interval_to_tent": (
        _one(lambda u, q, P: _tent(u, P)),
        _one(lambda x, q, P: _tent_pdf(x)),
        _one(lambda x, q, P: _tent_cdf(x, P)),
    ),
    "interval_to_linear": (
        _one(lambda u, q, P: _linear(u, *_ends(q), P)),
        _one(lambda x, q, P: _linear_pdf(x, *_ends(q))),
        _one(lambda x, q, P: _linear_cdf(x, *_ends(q), P)),
    ),
    "interval_to_exponential": (
        _one(_exponential),
        _one(_exponential_pdf),
        _one(_exponential_cdf),
    ),
    "interval_to_std_normal": (
        _one(_std_normal),
        _one(_std_normal_pdf),
        _one(_std_normal_cdf),
    ),
    "square_to_tent": (
        lambda u, q, P: [_tent(u[0], P), _tent(u[1], P)],
        lambda p, q, P: _tent_pdf(p[0]) * _tent_pdf(p[1]),
        lambda p, q, P: [_tent_cdf(p[0], P), _tent_cdf(p[1], P)],
    ),
    "square_to_bilinear": (_bilinear, _bilinear_pdf, _bilinear_inv),
    "square_to_std_normal": (_box_muller, _box_muller_pdf, _box_muller_inv),
}

#: Parameter rows of the accuracy table, stiff ones included.
ENDS = {
    "v0=v1": (1.0, 1.0),
    "v0~v1 (1e-9)": (1.0, 1.0 + 1e-9),
    "v0~v1 (1e-4)": (1.0, 1.0001),
    "v0=0": (0.0, 1.0),
    "v1=0": (1.0, 0.0),
    "v0=1e-30 v1": (1e-30, 1.0),
    "0.25, 1.5": (0.25, 1.5),
    "1e30, 3e30": (1e30, 3e30),
}
CORNERS = {
    "equal": (1.0, 1.0, 1.0, 1.0),
    "0.5, 2, 1, 0.25": (0.5, 2.0, 1.0, 0.25),
    "v00 only": (1.0, 0.0, 0.0, 0.0),
    "v11 only": (0.0, 0.0, 0.0, 1.0),
    "zero row y=0": (0.0, 0.0, 1.0, 2.0),
    "zero column x=1": (3.0, 0.0, 1.0, 0.0),
    "nearly equal": (1.0, 1.0 + 1e-9, 1.0 - 1e-9, 1.0),
}
RATES = [  # (label, rate, x_max)
    ("rate=1, untruncated", 1.0, math.inf),
    ("rate=1e-8, untruncated", 1e-8, math.inf),
    ("rate=1e8, untruncated", 1e8, math.inf),
    ("rate x_max=1e-8", 1.0, 1e-8),
    ("rate x_max=1e-4", 1.0, 1e-4),
    ("rate x_max=1", 2.0, 0.5),
    ("rate x_max=30", 1.0, 30.0),
    ("rate x_max=1e3", 1.0, 1e3),
    ("rate=1e-8, x_max=1", 1e-8, 1.0),
    ("rate=1e8, x_max=1e-7", 1e8, 1e-7),
]

SWEEPS = (
    [("interval_to_tent", "", ())]
    + [("interval_to_linear", k, (v,)) for k, v in ENDS.items()]
    + [("interval_to_exponential", k, (r, m)) for k, r, m in RATES]
    + [("interval_to_std_normal", "", ())]
    + [("square_to_tent", "", ())]
    + [("square_to_bilinear", k, (v,)) for k, v in CORNERS.items()]
    + [("square_to_std_normal", "", ())]
)

UNBOUNDED = ("interval_to_exponential", "interval_to_std_normal", "square_to_std_normal")


def limit(stem, label, tag, metric):
    """Why a bound cannot hold for this row (conditioning, not sloppiness), or None."""
    if stem in UNBOUNDED and metric in ("angle", "component"):
        return ("points of the unbounded domains reach |x| = 13 (normal) or 36.7 / rate "
                "(exponential); a point of magnitude |x| is held only to ulp(|x|), so its "
                "absolute error in ulps of 1 grows with |x|: the relative error (sin "
                "column) is the bound that holds")
    return None


def lobe_axis(stem, params):
    """None: no profile warp produces directions."""
    return None
