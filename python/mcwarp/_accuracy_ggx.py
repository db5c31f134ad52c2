"""mpmath references of the GGX and Blinn-Phong microfacet warps (mcwarp/microfacet.h).

Read by the accuracy harness (:mod:`mcwarp.accuracy`): ``REFERENCES[stem] = (forward,
pdf, inverse)``, each the warp's *documented definition* computed exactly (the harness
sets ``mp.dps = 50``): the clamps of u to [0, 1 - ulp], the view convention (wi.z < 0 is
taken as -wi), the nudge of the visible-normal samplers near the cap point c = -i
(h -> tau i + h |h| / tau for |h| < tau = 2^-10), the support slack of the bounded pdf
(8 eps (1 + 1/(i.n))).  ``forward(u, q, P)`` takes u as a list of two mpf, q = (alpha,)
or (alpha, wi) or (exponent,) as the working precision holds them; ``pdf`` and
``inverse`` take the produced normal as a list of three mpf.  ``SWEEPS`` are the rows of
the accuracy table; ``limit`` names the rows where a bound cannot hold (conditioning);
``lobe_axis`` is +z (None) for all of them: sin(theta) is measured about the normal.

The functions that are not warps (D, Lambda, G1, G2, the reflect pdfs) have references
here too (``FUNCTIONS``), checked by tests/test_ggx.py.
"""
from __future__ import annotations

import math

import mpmath

mp = mpmath.mp
from ._mp import _az_unit, _clamp01, _clamp_open, _polar, _unit  # noqa: F401,E402

TAU = mpmath.mpf(2) ** -10


def _mpf(x):
    return mpmath.mpf(x)


def _alpha(q):
    a = q[0]
    return (_mpf(a[0]), _mpf(a[1])) if isinstance(a, (tuple, list)) else (_mpf(a), _mpf(a))


def _view(q):
    w = _unit([_mpf(c) for c in q[1]])
    return [-c for c in w] if w[2] < 0 else w


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


# --------------------------------------------------------------------------- D, Lambda, G

def ggx_d(m, alpha):
    ax, ay = alpha
    if m[2] <= 0:
        return mpmath.mpf(0)
    s = (m[0] / ax) ** 2 + (m[1] / ay) ** 2 + m[2] ** 2
    return 1 / (mp.pi * ax * ay * s * s)


def _proj(w, alpha):
    return (alpha[0] * w[0]) ** 2 + (alpha[1] * w[1]) ** 2


def ggx_lambda(w, alpha, P=None):
    w = _unit(w)
    z = abs(w[2])
    if P is not None:
        z = max(z, P.sqrt_min)
    p = _proj(w, alpha)
    return (mpmath.sqrt(1 + p / z**2) - 1) / 2


def ggx_g1(w, alpha, P=None):
    return 1 / (1 + ggx_lambda(w, alpha, P))


def ggx_g2(wo, alpha, wi, P=None):
    return 1 / (1 + ggx_lambda(wo, alpha, P) + ggx_lambda(_unit(wi), alpha, P))


def _vis_norm(v, alpha):
    """G1(wi) / wi.z = 2 / (wz + sqrt(wz^2 + P))."""
    return 2 / (v[2] + mpmath.sqrt(v[2] ** 2 + _proj(v, alpha)))


def _stretch(v, alpha):
    w = [alpha[0] * v[0], alpha[1] * v[1], v[2]]
    t = mpmath.sqrt(_dot(w, w))
    return [c / t for c in w], t


def _bound_k(v, alpha):
    a = min(alpha[0], alpha[1], mpmath.mpf(1))
    s = 1 + mpmath.sqrt(v[0] ** 2 + v[1] ** 2)
    return (1 - a * a) * s * s / (s * s + a * a * v[2] ** 2)


def _bisector(wi_v, wo):
    h = [a + b for a, b in zip(wi_v, wo)]
    n = mpmath.sqrt(_dot(h, h))
    return None if n == 0 else [c / n for c in h]


def ggx_visible_reflect_pdf(wo, alpha, wi):
    v = _unit(wi)
    v = [-c for c in v] if v[2] < 0 else v
    m = _bisector(v, wo)
    if m is None:
        return mpmath.mpf(0)
    return ggx_d(m, alpha) * _vis_norm(v, alpha) / 4


def _bounded_density(m, alpha, v, P):
    d = _dot(v, m)
    if not (d > 0 and m[2] > 0):
        return mpmath.mpf(0)
    i, t = _stretch(v, alpha)
    k = _bound_k(v, alpha)
    b = k * i[2]
    n = _unit([m[0] / alpha[0], m[1] / alpha[1], m[2]])
    inn = _dot(i, n)
    slack = 8 * P.eps * (1 + 1 / inn) if P is not None else 0
    if not (inn > 0 and 2 * inn * n[2] - i[2] + b > -slack):
        return mpmath.mpf(0)
    return 2 * d * ggx_d(m, alpha) / (k * v[2] + t)


def ggx_visible_bounded_reflect_pdf(wo, alpha, wi, P=None):
    v = _unit(wi)
    v = [-c for c in v] if v[2] < 0 else v
    m = _bisector(v, wo)
    if m is None:
        return mpmath.mpf(0)
    p = _bounded_density(m, alpha, v, P)
    return p / (4 * _dot(v, m)) if p > 0 else p


def blinn_phong_d(m, n):
    if m[2] <= 0:
        return mpmath.mpf(0)
    c = m[2] / mpmath.sqrt(_dot(m, m))
    return (n + 2) / (2 * mp.pi) * c**n


FUNCTIONS = {"ggx_d": ggx_d, "ggx_lambda": ggx_lambda, "ggx_g1": ggx_g1, "ggx_g2": ggx_g2,
             "ggx_visible_reflect_pdf": ggx_visible_reflect_pdf,
             "ggx_visible_bounded_reflect_pdf": ggx_visible_bounded_reflect_pdf,
             "blinn_phong_d": blinn_phong_d}


# --------------------------------------------------------------------------- warps

def _ggx_fwd(u, q, P):
    ax, ay = _alpha(q)
    ux = _clamp_open(u[0], P)
    phi = 2 * mp.pi * _clamp01(u[1])
    x, y, z = ax * mpmath.sqrt(ux) * mpmath.cos(phi), ay * mpmath.sqrt(ux) * mpmath.sin(phi), mpmath.sqrt(1 - ux)
    return _unit([x, y, z])


def _ggx_pdf(m, q, P):
    return ggx_d(m, _alpha(q)) * m[2]


def _ggx_inv(m, q, P):
    ax, ay = _alpha(q)
    x, y = m[0] / ax, m[1] / ay
    a = x * x + y * y
    ux = a / (a + m[2] ** 2) if m[2] > 0 else P.one_minus
    return [_clamp_open(ux, P), _az_unit(mpmath.atan2(y, x), P)]


def _cap_normal(u, alpha, i, b):
    """Dupuy & Benyoub's cap sampler with the nudge at c ~ -i (exact)."""
    ux = u[0]
    omz = ux * (1 + b)  # 1 - z, formed so that u.x = 0 gives the pole exactly (at 50 digits
    z = 1 - omz         # (1 - ux)(1 + b) - b is 1 +- 1e-50, whose sin 1e-25 is not the map's)
    s = mpmath.sqrt(max(mpmath.mpf(0), omz * (2 - omz)))
    phi = 2 * mp.pi * _clamp01(u[1])
    c = [s * mpmath.cos(phi), s * mpmath.sin(phi), z]
    h = [a + b_ for a, b_ in zip(c, i)]
    hn = mpmath.sqrt(_dot(h, h))
    if hn < TAU:
        g = hn / TAU
        h = [TAU * a + g * b_ for a, b_ in zip(i, h)]
    return _unit([alpha[0] * h[0], alpha[1] * h[1], h[2]])


def _cap_inv(m, alpha, i, b, P):
    n = _unit([m[0] / alpha[0], m[1] / alpha[1], m[2]])
    inn = _dot(i, n)
    c = [2 * inn * a - b_ for a, b_ in zip(n, i)]
    return [_clamp_open((1 - c[2]) / (1 + b), P), _az_unit(mpmath.atan2(c[1], c[0]), P)]


def _vis_fwd(u, q, P):
    alpha, v = _alpha(q), _view(q)
    i, _ = _stretch(v, alpha)
    return _cap_normal([_clamp_open(u[0], P), u[1]], alpha, i, i[2])


def _vis_pdf(m, q, P):
    alpha, v = _alpha(q), _view(q)
    d = _dot(v, m)
    return d * ggx_d(m, alpha) * _vis_norm(v, alpha) if d > 0 else mpmath.mpf(0)


def _vis_inv(m, q, P):
    alpha, v = _alpha(q), _view(q)
    i, _ = _stretch(v, alpha)
    return _cap_inv(m, alpha, i, i[2], P)


def _bvis_fwd(u, q, P):
    alpha, v = _alpha(q), _view(q)
    i, _ = _stretch(v, alpha)
    return _cap_normal([_clamp_open(u[0], P), u[1]], alpha, i, _bound_k(v, alpha) * i[2])


def _bvis_pdf(m, q, P):
    return _bounded_density(m, _alpha(q), _view(q), P)


def _bvis_inv(m, q, P):
    alpha, v = _alpha(q), _view(q)
    i, _ = _stretch(v, alpha)
    return _cap_inv(m, alpha, i, _bound_k(v, alpha) * i[2], P)


def _bp_t(u0, n, P):
    return -mpmath.expm1(mpmath.log1p(-_clamp_open(u0, P)) / (n + 2))


def _bp_fwd(u, q, P):
    n = _mpf(q[0])
    t = _bp_t(u[0], n, P)
    return _polar(mpmath.sqrt(t * (2 - t)), 1 - t, 2 * mp.pi * _clamp01(u[1]))


def _bp_pdf(m, q, P):
    n = _mpf(q[0])
    if m[2] <= 0:
        return mpmath.mpf(0)
    c = m[2] / mpmath.sqrt(_dot(m, m))
    return (n + 2) / (2 * mp.pi) * c ** (n + 1)


def _bp_inv(m, q, P):
    n = _mpf(q[0])
    w = _unit(m)
    u0 = -mpmath.expm1((n + 2) * mpmath.log(w[2])) if w[2] > 0 else P.one_minus
    return [_clamp_open(u0, P), _az_unit(mpmath.atan2(w[1], w[0]), P)]


REFERENCES = {
    "square_to_ggx": (_ggx_fwd, _ggx_pdf, _ggx_inv),
    "square_to_ggx_visible": (_vis_fwd, _vis_pdf, _vis_inv),
    "square_to_ggx_visible_bounded": (_bvis_fwd, _bvis_pdf, _bvis_inv),
    "square_to_blinn_phong": (_bp_fwd, _bp_pdf, _bp_inv),
}

ALPHAS = {"a=1e-4": (1e-4, 1e-4), "a=1e-2": (1e-2, 1e-2), "a=0.3": (0.3, 0.3), "a=1": (1.0, 1.0),
          "a=0.3,0.05": (0.3, 0.05), "a=1e4": (1e4, 1e4)}
VIEWS = {"0deg": (0.0, 0.0, 1.0), "45deg": (math.sqrt(0.5), 0.0, math.sqrt(0.5)),
         "89.99deg": (math.cos(math.radians(0.01)), 0.0, math.sin(math.radians(0.01))),
         "grazing": (1.0, 0.0, 0.0), "-z": (0.0, 0.0, -1.0), "oblique-az": (0.36, 0.48, 0.8)}
VISIBLE = ("square_to_ggx_visible", "square_to_ggx_visible_bounded")

SWEEPS = (
    [("square_to_ggx", k, (a,)) for k, a in ALPHAS.items()]
    + [(stem, f"{ka}, wi {kw}", (a, w)) for stem in VISIBLE
       for ka, a in ALPHAS.items() if ka in ("a=1e-4", "a=1e-2", "a=0.3", "a=1", "a=0.3,0.05")
       for kw, w in VIEWS.items()
       if ka == "a=0.3" or kw in ("45deg", "89.99deg", "-z")]
    + [("square_to_blinn_phong", f"n={n:g}", (n,)) for n in (0.0, 1.0, 100.0, 1e4, 1e8)]
)


def lobe_axis(stem, params):
    """+z for every microfacet warp (sin(theta) of the normal)."""
    return None


_PARAMS = {(stem, label): params for stem, label, params in SWEEPS}


_CAP_POLE_NOTE = (
    "u.y is the azimuth of the cap point about the cap's pole, which for a view off the normal "
    "is not the normal's pole (+z, where the harness leaves the azimuth out): at u.x = 0 every "
    "u.y maps to the same normal (the inverse's u.y is that of the rounding), and near it the "
    "azimuth's condition number is 1/(2 pi sin_c), sin_c ~ sqrt(2 u.x): the edge inputs "
    "u.x = 2^-53, 2^-24 lose ~1e7 / ~500 ulps of u.y; away from the cap's pole (u.x >= 1e-3) "
    "the inverse holds 8 ulps (tests/test_ggx.py)")
_BP_NOTE = (
    "cos^(n+1) is ill-conditioned: a relative error e of the point's 1 - cos(theta) = t becomes "
    "(n + 1) t e in the pdf ((n + 1) t up to 17 at u = 1 - 2^-24, 37 at 1 - 2^-53), and so does "
    "an error of log(cos) itself, times (n + 1) |log cos| (36 at n = 100, u = 1 - 2^-53: the "
    "0.8 ulp of the vectorised float64 log1p are 28 ulps of pdf there); the pdf is exact to a "
    "few ulps of the rounded point's own t (as for the Phong lobe)")


def limit(stem, label, tag, metric):
    """Why a bound cannot hold for a row (conditioning, not sloppiness), or None."""
    if metric == "inverse" and stem in VISIBLE and not (label.endswith("wi 0deg") or label.endswith("wi -z")):
        return _CAP_POLE_NOTE
    if metric == "pdf" and stem == "square_to_blinn_phong" and _PARAMS[(stem, label)][0] >= 100:
        return _BP_NOTE
    return None
