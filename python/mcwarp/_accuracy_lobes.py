"""mpmath references of the lobe warps (vmf, hg, the equal-area sphere, cones about an axis).

Read by the accuracy harness (:mod:`mcwarp.accuracy`): ``REFERENCES[stem] = (forward,
pdf, inverse)``, each implementing the warp's *documented definition* exactly (its clamps
of u to [0, 1 - ulp], its support slack), at the working precision of mpmath (the harness
sets ``mp.dps = 50``).  ``forward(u, q, P)`` takes u as a list of two mpf, ``q`` the
parameters as the working precision holds them (floats, axis tuples), ``P`` the precision
record of mcwarp.accuracy; ``pdf(w, q, P)`` and ``inverse(w, q, P)`` take the produced
point as a list of three mpf.  ``SWEEPS`` lists the accuracy-table rows, stiff ones
included; ``limit`` names the rows where a bound cannot hold (conditioning);
``lobe_axis`` gives the exact unit axis a direction is measured about.
"""
from __future__ import annotations

import math

import mpmath

mp = mpmath.mp
from ._mp import _az_unit, _clamp01, _clamp_open, _cone_t, _frame, _polar, _to_local, _to_world, _unit  # noqa: F401

# --------------------------------------------------------------------------- helpers


def _mpf(x):
    return mpmath.mpf(x)


def _axis_of(q):
    """The unit axis of a parameter tuple whose last entry is the axis (exactly normalised)."""
    return _unit([_mpf(c) for c in q[-1]])


_PLUS_Z = [_mpf(0), _mpf(0), _mpf(1)]


def _t_about(w, axis):
    """1 - cos of the angle between the (normalised) point and the unit axis, and
    1 + cos, both exact."""
    c = sum(a * b for a, b in zip(_unit(w), axis))
    return 1 - c, 1 + c


def _azimuth_about(w, axis):
    if axis is _PLUS_Z:
        return mpmath.atan2(w[1], w[0])
    loc = _to_local(_frame(axis), _unit(w))
    return mpmath.atan2(loc[1], loc[0])


def _dir(t, s, u1, axis):
    """The direction at t = 1 - cos, s = 1 + cos and azimuth sample u1 about the axis."""
    local = _polar(mpmath.sqrt(t * s), 1 - t, 2 * mp.pi * _clamp01(u1))
    return local if axis is _PLUS_Z else _to_world(_frame(axis), local)


# --------------------------------------------------------------------------- vMF

def _vmf_t(u0, kappa, P):
    """The exact inverse cdf of t = 1 - cos(theta) at the clamped sample."""
    v = _clamp_open(u0, P)
    if kappa == 0:
        return 2 * v
    x = v * mpmath.expm1(-2 * kappa)
    if x >= -0.5:
        return -mpmath.log1p(x) / kappa
    return -mpmath.log((1 - v) + v * mpmath.exp(-2 * kappa)) / kappa


def _vmf_fwd(u, kappa, axis, P):
    t = _vmf_t(u[0], kappa, P)
    return _dir(t, 2 - t, u[1], axis)


def _vmf_pdf(w, kappa, axis, P):
    t, _ = _t_about(w, axis)
    if kappa == 0:
        return 1 / (4 * mp.pi)
    return kappa / (2 * mp.pi * -mpmath.expm1(-2 * kappa)) * mpmath.exp(-kappa * t)


def _vmf_inv(w, kappa, axis, P):
    t, _ = _t_about(w, axis)
    u0 = t / 2 if kappa == 0 else mpmath.expm1(-kappa * t) / mpmath.expm1(-2 * kappa)
    return [_clamp_open(u0, P), _az_unit(_azimuth_about(w, axis), P)]


# --------------------------------------------------------------------------- HG

def _hg_ts(u0, g, P):
    """t = 1 - cos and s = 1 + cos of the exact inverse cdf at the clamped sample."""
    v = _clamp_open(u0, P)
    c = 1 + g - 2 * g * v
    t = 2 * v * (1 - g) ** 2 * (1 + g - g * v) / c**2
    s = 2 * (1 - v) * (1 + g) ** 2 * (1 - g * v) / c**2
    return t, s


def _hg_fwd(u, g, axis, P):
    t, s = _hg_ts(u[0], g, P)
    return _dir(t, s, u[1], axis)


def _hg_pdf(w, g, axis, P):
    t, s = _t_about(w, axis)
    d = 1 + g * g - 2 * g * (1 - t)
    return (1 - g * g) / (4 * mp.pi * d * mpmath.sqrt(d))


def _hg_inv(w, g, axis, P):
    t, s = _t_about(w, axis)
    if g == 0:
        u0 = t / 2
    else:
        d = 1 + g * g - 2 * g * (1 - t)
        u0 = (1 + g) / (2 * g) * (1 - (1 - g) / mpmath.sqrt(d))
    return [_clamp_open(u0, P), _az_unit(_azimuth_about(w, axis), P)]


# --------------------------------------------------------------------------- equal-area sphere

def _ea_fwd(u, P):
    """Clarberg's octahedral map (PBRT-v4 EqualAreaSquareToSphere), exactly."""
    a, b = 2 * _clamp01(u[0]) - 1, 2 * _clamp01(u[1]) - 1
    ap, bp = abs(a), abs(b)
    sd = 1 - (ap + bp)
    r = 1 - abs(sd)
    phi = (1 if r == 0 else (bp - ap) / r + 1) * mp.pi / 4
    z = (1 - r * r) * (1 if sd >= 0 else -1)
    st = r * mpmath.sqrt(2 - r * r)
    return [mpmath.cos(phi) * st * (1 if a >= 0 else -1), mpmath.sin(phi) * st * (1 if b >= 0 else -1), z]


def _ea_inv(w, P):
    """PBRT-v4 EqualAreaSphereToSquare with the exact atan, exactly; on the folded edges
    (x or y = 0 on the lower half) the side u < 1/2, as the C code returns."""
    w = _unit(w)
    x, y, z = abs(w[0]), abs(w[1]), abs(w[2])
    r = mpmath.sqrt(1 - z)
    tau = mpmath.atan2(y, x) / (mp.pi / 2)  # in [0, 1]
    vv = tau * r
    uu = r - vv
    if w[2] < 0:
        uu, vv = 1 - vv, 1 - uu
    ux = (uu if w[0] > 0 else -uu) if w[2] < 0 else (uu if w[0] >= 0 else -uu)
    uy = (vv if w[1] > 0 else -vv) if w[2] < 0 else (vv if w[1] >= 0 else -vv)
    return [_clamp_open((ux + 1) / 2, P), _clamp_open((uy + 1) / 2, P)]


# --------------------------------------------------------------------------- cones about an axis

#: The angular slack of the axis forms' support test, in ulps of 1 (MCW__CONE_ANGLE_SLACK).
CONE_ANGLE_SLACK = 4


def _cap_axis_fwd(u, t_max, two_minus, axis, P):
    v = _clamp_open(u[0], P)
    t = v * t_max
    return _dir(t, two_minus + (1 - v) * t_max, u[1], axis)


def _cap_axis_pdf(w, t_max, axis, P):
    t, _ = _t_about(w, axis)
    d = CONE_ANGLE_SLACK * P.eps
    lim = t_max * (1 + P.slack) + mpmath.sqrt(t_max * (2 - t_max)) * d + d * d / 2
    return 1 / (2 * mp.pi * t_max) if t <= lim else _mpf(0)


def _cap_axis_inv(w, t_max, axis, P):
    t, _ = _t_about(w, axis)
    return [_clamp_open(t / t_max, P), _az_unit(_azimuth_about(w, axis), P)]


REFERENCES = {
    "square_to_von_mises_fisher": (
        lambda u, q, P: _vmf_fwd(u, _mpf(q[0]), _PLUS_Z, P),
        lambda w, q, P: _vmf_pdf(w, _mpf(q[0]), _PLUS_Z, P),
        lambda w, q, P: _vmf_inv(w, _mpf(q[0]), _PLUS_Z, P),
    ),
    "square_to_von_mises_fisher_axis": (
        lambda u, q, P: _vmf_fwd(u, _mpf(q[0]), _axis_of(q), P),
        lambda w, q, P: _vmf_pdf(w, _mpf(q[0]), _axis_of(q), P),
        lambda w, q, P: _vmf_inv(w, _mpf(q[0]), _axis_of(q), P),
    ),
    "square_to_henyey_greenstein": (
        lambda u, q, P: _hg_fwd(u, _mpf(q[0]), _PLUS_Z, P),
        lambda w, q, P: _hg_pdf(w, _mpf(q[0]), _PLUS_Z, P),
        lambda w, q, P: _hg_inv(w, _mpf(q[0]), _PLUS_Z, P),
    ),
    "square_to_henyey_greenstein_axis": (
        lambda u, q, P: _hg_fwd(u, _mpf(q[0]), _axis_of(q), P),
        lambda w, q, P: _hg_pdf(w, _mpf(q[0]), _axis_of(q), P),
        lambda w, q, P: _hg_inv(w, _mpf(q[0]), _axis_of(q), P),
    ),
    "square_to_uniform_sphere_equal_area": (
        lambda u, q, P: _ea_fwd(u, P),
        lambda w, q, P: 1 / (4 * mp.pi),
        lambda w, q, P: _ea_inv(w, P),
    ),
    "square_to_uniform_cone_axis": (
        lambda u, q, P: _cap_axis_fwd(u, _cone_t(_mpf(q[0])), 2 * mpmath.cos(_mpf(q[0]) / 2) ** 2,
                                      _axis_of(q), P),
        lambda w, q, P: _cap_axis_pdf(w, _cone_t(_mpf(q[0])), _axis_of(q), P),
        lambda w, q, P: _cap_axis_inv(w, _cone_t(_mpf(q[0])), _axis_of(q), P),
    ),
    "square_to_uniform_cap_axis": (
        lambda u, q, P: _cap_axis_fwd(u, _mpf(q[0]), 2 - _mpf(q[0]), _axis_of(q), P),
        lambda w, q, P: _cap_axis_pdf(w, _mpf(q[0]), _axis_of(q), P),
        lambda w, q, P: _cap_axis_inv(w, _mpf(q[0]), _axis_of(q), P),
    ),
}

#: Warps whose directions are about an arbitrary axis, in world coordinates.
WORLD_FRAME = ("square_to_von_mises_fisher_axis", "square_to_henyey_greenstein_axis",
               "square_to_uniform_cone_axis", "square_to_uniform_cap_axis")

# --------------------------------------------------------------------------- sweeps

KAPPAS = (0.0, 1e-8, 1e-6, 1e-3, 1.0, 10.0, 1e3, 1e5, 1e7)
GS = (-0.9999, -0.999, -0.5, -1e-4, -1e-6, 0.0, 1e-6, 1e-4, 0.5, 0.999, 0.9999)
AXES = {
    "near -z": (1e-8, 0.0, -1.0),
    "oblique": (0.36, 0.48, 0.8),
    "trap": (0.3, 0.2, 0.9),
}

CONE_HALF_ANGLES = (1e-7, 1e-5, 1e-3, 0.1, math.pi / 2, math.pi - 1e-6)
CONE_AXES = dict(AXES, **{"-z": (0.0, 0.0, -1.0)})

SWEEPS = (
    [("square_to_von_mises_fisher", f"kappa={k:g}", (k,)) for k in KAPPAS]
    + [("square_to_von_mises_fisher_axis", f"kappa={k:g}, axis {name}", (k, a))
       for name, a in AXES.items() for k in (0.0, 1e-6, 10.0, 1e7)]
    + [("square_to_uniform_sphere_equal_area", "", ())]
    + [("square_to_uniform_cone_axis", f"alpha={a:.3g}, axis {name}", (a, ax))
       for name, ax in CONE_AXES.items() for a in CONE_HALF_ANGLES]
    + [("square_to_uniform_cap_axis", f"t={2 * math.sin(a / 2) ** 2:.3g} (alpha={a:.3g}), axis {name}",
        (2 * math.sin(a / 2) ** 2, ax)) for name, ax in CONE_AXES.items() for a in CONE_HALF_ANGLES]
    + [("square_to_henyey_greenstein", f"g={g:g}", (g,)) for g in GS]
    + [("square_to_henyey_greenstein_axis", f"g={g:g}, axis {name}", (g, a))
       for name, a in AXES.items() for g in (-0.9999, 0.0, 0.5, 0.9999)]
)


def lobe_axis(stem, params):
    """The exact unit axis the warp's directions are measured about (None: +z)."""
    if stem in WORLD_FRAME:
        return _axis_of(params)
    return None


_PARAMS = {(stem, label): params for stem, label, params in SWEEPS}

_WORLD_NOTE = (
    "a direction about an arbitrary axis is stored in world coordinates, each component to "
    "an ulp of 1, and the axis the C code works with is the parameter normalised in the "
    "working precision, itself a unit vector only to an ulp (its direction differs from the "
    "exactly normalised axis of the reference by up to about eps): the angle to the axis, "
    "hence sin(theta) and t = 1 - cos, and the azimuth about it are known only to ~eps "
    "absolute, so sin(theta) has a relative error ~eps / sin(theta), u.x moves by "
    "2 pi pdf sin(theta) eps and u.y by eps / (2 pi sin(theta)); a narrow lobe or cone "
    "(sin(theta) ~ 1e-7 ... 1e-3) loses that many ulps of u, not of direction")
_VMF_NOTE = (
    "exp(-kappa t) is ill-conditioned in t: a relative error e of the point's t = 1 - cos "
    "becomes kappa t e in the pdf (kappa t up to 16.6 at u = 1 - 2^-24, 36.7 at 1 - 2^-53, "
    "and t from (x^2 + y^2) / (1 + z) or the cross product carries 1 - 3 ulps); about an "
    "arbitrary axis t also carries the axis' rounding, kappa sin(theta) eps relative "
    "(sqrt(2 kappa * kappa t) eps: 1e4 ulps at kappa = 1e7); the pdf is exact to a few "
    "ulps of the rounded point's own t")
_HG_NOTE = (
    "the pdf (1 - g^2) / (4 pi D^1.5), D = (1 - g)^2 + 2 g t, moves by 3 g dt / D relative "
    "when t moves by dt; about an arbitrary axis dt ~ sin(theta) eps (the axis normalised "
    "in the working precision, see the sin/inverse note), which near a sharp lobe "
    "(|g| = 0.9999: D ~ 1e-8, sin(theta) ~ 1e-4) is ~3e4 eps; with the working-precision "
    "axis itself the pdf is within 5 ulps")


def limit(stem, label, tag, metric):
    """Why a bound cannot hold for a row (conditioning, not sloppiness), or None."""
    params = _PARAMS.get((stem, label))
    if stem in WORLD_FRAME and metric in ("sin", "inverse"):
        return _WORLD_NOTE
    if metric == "pdf" and stem.startswith("square_to_von_mises_fisher") and params and params[0] >= 10:
        return _VMF_NOTE
    if metric == "pdf" and stem == "square_to_henyey_greenstein_axis" and params and abs(params[0]) >= 0.99:
        return _HG_NOTE
    return None
