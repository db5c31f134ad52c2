"""Accuracy of every warp in ulps, against a 50-digit reference (``make accuracy``).

For every registry entry (forward map, pdf, inverse) and both precisions, mcwarp's
batch kernels and an mpmath reference at 50 significant digits are evaluated on the
same inputs, and the error is expressed in units of the working precision's epsilon
(an "ulp of 1": 2^-23 for float32, 2^-52 for float64):

* forward maps: the angle between result and reference, in ulps of 1 (directions), or
  the distance (disk points); the largest error of one component, in ulps of 1; and the
  relative error of sin(theta) -- the distance from
  the lobe's axis, read from the result's x and y in the lobe's own frame -- or of the
  disk radius, wherever the reference is a normal number;
* pdfs: the relative error, at the (rounded) points the forward map produced;
* inverses: the absolute error of u, at those points, away from the azimuth seam.

Inputs: uniform random u, the edge set u in {0, 2^-24, 2^-53, 0.5 - ulp, 0.5, 0.5 + ulp,
1 - 2^-24, 1 - 2^-53} in every combination (rounded to the precision), and the first 64
unscrambled Sobol points; parameter sweeps of Phong exponents 0 ... 1e12, cone
half-angles 1e-7 ... pi - 1e-6 and the same cones by 1 - cos, and lobe axes near +z and
-z (within 1e-8), on the equator and random; plus the orthonormal frame about normals
within 1e-8 of -z.  The reference implements each warp's documented definition exactly,
including its clamps (u to [0, 1 - ulp], rim samples nudged to z = 2^-63 / 2^-511) and its
8-ulp support slack, so what is measured is rounding, not a difference of definitions.

The references of the lecture's warps are below; each later module keeps its own in
``mcwarp/_accuracy_<family>.py`` (``REFERENCES``, ``SWEEPS``, ``limit``, ``lobe_axis`` and
optionally ``solid_angle_table``), every such file of the package.  For 1-D warps and
points that are not directions (planar profiles, triangles), ``angle`` is the largest error
of one coordinate in ulps of max(1, |x|) and ``sin`` the largest relative error of a
coordinate (where the reference is a normal number): the tails of a normal or exponential
sample, a barycentric near 0, keep their relative precision.

``python -m mcwarp.accuracy`` (or ``make accuracy``) writes ``docs/accuracy.md``.
"""
from __future__ import annotations

import argparse
import dataclasses
import importlib
import math
import os
import sys

import mpmath
import numpy as np

import mcwarp

mp = mpmath.mp

from ._mp import _az_unit, _clamp01, _clamp_open, _cone_t, _frame, _polar, _to_local, _to_world, _unit  # noqa: E402,F401
DIGITS = 50

PHONG_EXPONENTS = (0.0, 1e-6, 0.5, 1.0, 10.0, 1e3, 1e6, 1e9, 1e12)
CONE_HALF_ANGLES = (1e-7, 1e-5, 1e-3, 0.1, math.pi / 2, math.pi - 1e-6)
AXES = {
    "near +z": (1e-8, -2e-8, 1.0),
    "near -z": (1e-8, 0.0, -1.0),
    "equator": (0.6, 0.8, 0.0),
    "random": (0.31, -0.64, 0.70),
}
EDGES = (0.0, 2.0**-24, 2.0**-53, 0.5 - 2.0**-53, 0.5, 0.5 + 2.0**-52, 1 - 2.0**-24, 1 - 2.0**-53)
TYPES = {"f32": np.float32, "f64": np.float64}

# The bounds the tests assert (in ulps of the working precision), per metric.
BOUNDS = {"angle": 4.0, "component": 4.0, "sin": 8.0, "pdf": 16.0, "inverse": 8.0}
METRICS = tuple(BOUNDS)


# --------------------------------------------------------------------------- reference

class _Prec:
    """Working-precision constants as exact mpf values."""

    def __init__(self, tag):
        self.tag = tag
        self.eps = mpmath.mpf(2) ** (-23 if tag == "f32" else -52)
        self.one_minus = 1 - mpmath.mpf(2) ** (-24 if tag == "f32" else -53)
        self.sqrt_min = mpmath.mpf(2) ** (-63 if tag == "f32" else -511)
        self.slack = 8 * self.eps
        self.tiny = mpmath.mpf(2) ** (-126 if tag == "f32" else -1022)


def _one_minus_cos(w, axis):
    w = _unit(w)
    return 1 - sum(a * b for a, b in zip(w, axis))


def _concentric(u, P):
    a, b = 2 * _clamp01(u[0]) - 1, 2 * _clamp01(u[1]) - 1
    if a == 0 and b == 0:
        return [mpmath.mpf(0), mpmath.mpf(0)], mpmath.mpf(0)
    if abs(a) > abs(b):
        r, phi = a, mp.pi / 4 * (b / a)
    else:
        r, phi = b, mp.pi / 2 - mp.pi / 4 * (a / b)
    return [r * mpmath.cos(phi), r * mpmath.sin(phi)], abs(r)


def _concentric_inverse(p, P):
    r = mpmath.sqrt(p[0] ** 2 + p[1] ** 2)
    phi = mpmath.atan2(p[1], p[0])
    if phi < -mp.pi / 4:
        phi += 2 * mp.pi
    q = mp.pi / 4
    if phi < q:
        a = r
        b = phi * a / q
    elif phi < 3 * q:
        b = r
        a = -(phi - mp.pi / 2) * b / q
    elif phi < 5 * q:
        a = -r
        b = (phi - mp.pi) * a / q
    else:
        b = -r
        a = -(phi - 3 * mp.pi / 2) * b / q
    return [_clamp_open((a + 1) / 2, P), _clamp_open((b + 1) / 2, P)]


def _phong_t(u0, n, P):
    c = (1 - _clamp_open(u0, P)) ** (1 / (n + 1))
    return 1 - c


def _phong_pdf(c, n):
    return (n + 1) / (2 * mp.pi) * c**n if c > 0 else mpmath.mpf(0)


def _phong_u(c, n, P):
    return _clamp_open(1 - c ** (n + 1), P) if c > 0 else P.one_minus


def _cap_pdf(w, t_max, P):
    t = _one_minus_cos(w, [0, 0, 1])
    return 1 / (2 * mp.pi * t_max) if t <= t_max * (1 + P.slack) else mpmath.mpf(0)


def _ref_disk(u, P):
    r, phi = mpmath.sqrt(_clamp01(u[0])), 2 * mp.pi * _clamp01(u[1])
    return [r * mpmath.cos(phi), r * mpmath.sin(phi)]


def _disk_pdf(p, P):
    return 1 / mp.pi if p[0] ** 2 + p[1] ** 2 <= 1 + P.slack else mpmath.mpf(0)


def _sphere_fwd(u, P):
    v = _clamp01(u[0])
    return _polar(2 * mpmath.sqrt(v * (1 - v)), 1 - 2 * v, 2 * mp.pi * _clamp01(u[1]))


def _hemi_fwd(u, P):
    t = _clamp_open(u[0], P)
    return _polar(mpmath.sqrt(t * (2 - t)), 1 - t, 2 * mp.pi * _clamp01(u[1]))


def _cosine_fwd(u, P):
    p, r = _concentric(u, P)
    z = mpmath.sqrt(max(1 - r * r, mpmath.mpf(0)))
    return [p[0], p[1], max(z, P.sqrt_min)]


def _phong_fwd(u, n, P):
    t = _phong_t(u[0], n, P)
    return _polar(mpmath.sqrt(t * (2 - t)), 1 - t, 2 * mp.pi * _clamp01(u[1]))


def _axis_fwd(u, n, axis, P):
    t = min(_phong_t(u[0], n, P), 1 - P.slack)
    local = _polar(mpmath.sqrt(t * (2 - t)), 1 - t, 2 * mp.pi * _clamp01(u[1]))
    return _to_world(_frame(axis), local)


def _cap_fwd(u, t_max, P):
    t = _clamp_open(u[0], P) * t_max
    return _polar(mpmath.sqrt(t * (2 - t)), 1 - t, 2 * mp.pi * _clamp01(u[1]))


def _cos_z(w):
    return _unit(w)[2]


def _azimuth(w):
    return mpmath.atan2(w[1], w[0])


# stem -> (forward(u, params, P), pdf(x, params, P), inverse(x, params, P), axis(params))
def _axis_param(params):
    return _unit([mpmath.mpf(c) for c in params[1]])


REFERENCES = {
    "square_to_uniform_disk": (
        lambda u, q, P: _ref_disk(u, P),
        lambda p, q, P: _disk_pdf(p, P),
        lambda p, q, P: [_clamp_open(p[0] ** 2 + p[1] ** 2, P), _az_unit(_azimuth(p), P)],
    ),
    "square_to_uniform_disk_concentric": (
        lambda u, q, P: _concentric(u, P)[0],
        lambda p, q, P: _disk_pdf(p, P),
        lambda p, q, P: _concentric_inverse(p, P),
    ),
    "square_to_uniform_sphere": (
        lambda u, q, P: _sphere_fwd(u, P),
        lambda w, q, P: 1 / (4 * mp.pi),
        lambda w, q, P: [_clamp_open((1 - _cos_z(w)) / 2, P), _az_unit(_azimuth(w), P)],
    ),
    "square_to_uniform_hemisphere": (
        lambda u, q, P: _hemi_fwd(u, P),
        lambda w, q, P: 1 / (2 * mp.pi) if w[2] >= 0 else mpmath.mpf(0),
        lambda w, q, P: [_clamp_open(1 - _cos_z(w), P), _az_unit(_azimuth(w), P)],
    ),
    "square_to_cosine_hemisphere": (
        lambda u, q, P: _cosine_fwd(u, P),
        lambda w, q, P: _cos_z(w) / mp.pi if w[2] > 0 else mpmath.mpf(0),
        lambda w, q, P: _concentric_inverse(w[:2], P),
    ),
    "square_to_phong_lobe": (
        lambda u, q, P: _phong_fwd(u, mpmath.mpf(q[0]), P),
        lambda w, q, P: _phong_pdf(_cos_z(w), mpmath.mpf(q[0])),
        lambda w, q, P: [_phong_u(_cos_z(w), mpmath.mpf(q[0]), P), _az_unit(_azimuth(w), P)],
    ),
    "square_to_phong_lobe_axis": (
        lambda u, q, P: _axis_fwd(u, mpmath.mpf(q[0]), _axis_param(q), P),
        lambda w, q, P: _phong_pdf(1 - _one_minus_cos(w, _axis_param(q)), mpmath.mpf(q[0])),
        lambda w, q, P: [_phong_u(1 - _one_minus_cos(w, _axis_param(q)), mpmath.mpf(q[0]), P),
                         _az_unit(_azimuth(_to_local(_frame(_axis_param(q)), _unit(w))), P)],
    ),
    "square_to_uniform_cone": (
        lambda u, q, P: _cap_fwd(u, _cone_t(mpmath.mpf(q[0])), P),
        lambda w, q, P: _cap_pdf(w, _cone_t(mpmath.mpf(q[0])), P),
        lambda w, q, P: [_clamp_open(_one_minus_cos(w, [0, 0, 1]) / _cone_t(mpmath.mpf(q[0])), P),
                         _az_unit(_azimuth(w), P)],
    ),
    "square_to_uniform_cap": (
        lambda u, q, P: _cap_fwd(u, mpmath.mpf(q[0]), P),
        lambda w, q, P: _cap_pdf(w, mpmath.mpf(q[0]), P),
        lambda w, q, P: [_clamp_open(_one_minus_cos(w, [0, 0, 1]) / mpmath.mpf(q[0]), P),
                         _az_unit(_azimuth(w), P)],
    ),
}


#: Warps whose result is a direction about an arbitrary axis, in world coordinates.
WORLD_FRAME = ("square_to_phong_lobe_axis",)


def _module_references():
    """The reference modules mcwarp/_accuracy_<family>.py (one per family of warps)."""
    here = os.path.dirname(os.path.abspath(__file__))
    names = sorted(f[:-3] for f in os.listdir(here) if f.startswith("_accuracy_") and f.endswith(".py"))
    return [importlib.import_module(f"mcwarp.{name}") for name in names]


MODULES = _module_references()
for _m in MODULES:
    REFERENCES.update(_m.REFERENCES)


def _module_of(stem):
    return next((m for m in MODULES if stem in m.REFERENCES), None)


def lobe_axis(stem, params):
    """The axis a warp's directions are measured from (its lobe or cone axis), exact (a
    family's module returns None for +z)."""
    module = _module_of(stem)
    if module is not None:
        axis = module.lobe_axis(stem, params)
        return [mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(1)] if axis is None else axis
    if stem == "square_to_phong_lobe_axis":
        return _axis_param(params)
    return [mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(1)]


# --------------------------------------------------------------------------- inputs

def sweeps():
    """(stem, label, params) for every registry warp and parameter sweep."""
    out = []
    for w in mcwarp.registry():
        names = [p.name for p in w.params]
        module = _module_of(w.stem)
        if module is not None:
            out += [row for row in module.SWEEPS if row[0] == w.stem]
        elif not names:
            out.append((w.stem, "", ()))
        elif names == ["exponent"]:
            out += [(w.stem, f"n={n:g}", (n,)) for n in PHONG_EXPONENTS]
        elif names == ["exponent", "axis"]:
            out += [(w.stem, f"n={n:g}, axis {k}", (n, a)) for k, a in AXES.items() for n in PHONG_EXPONENTS]
        elif names == ["half_angle"]:
            out += [(w.stem, f"alpha={a:.3g}", (a,)) for a in CONE_HALF_ANGLES]
        elif names == ["one_minus_cos"]:
            out += [(w.stem, f"t={2 * math.sin(a / 2) ** 2:.3g} (alpha={a:.3g})", (2 * math.sin(a / 2) ** 2,))
                    for a in CONE_HALF_ANGLES]
        else:
            raise KeyError(f"no parameter sweep for {w.stem} {names}")
    return out


def inputs(tag, n_random=256, seed=0):
    """u points of one precision: random, the edge set squared, 64 Sobol points."""
    dt = TYPES[tag]
    edges = np.array(EDGES, dtype=dt)
    grid = np.stack(np.meshgrid(edges, edges, indexing="ij"), -1).reshape(-1, 2)
    rnd = np.random.default_rng(seed).random((n_random, 2)).astype(dt)
    sob = mcwarp.sobol(64, 2, scramble=False, dtype=dt)
    kinds = ["random"] * len(rnd) + ["edge"] * len(grid) + ["sobol"] * len(sob)
    return np.concatenate([rnd, grid, sob]), kinds


# --------------------------------------------------------------------------- measuring

@dataclasses.dataclass
class Errors:
    """Errors of one warp, precision and parameter value, in ulps (None = not defined)."""

    stem: str
    label: str
    tag: str
    angle: np.ndarray     # forward: angle (directions) or distance (disk), in ulps of 1
    component: np.ndarray  # forward: largest error of one component, in ulps of 1
    sin: np.ndarray       # forward: relative error of sin(theta) / disk radius (normal refs)
    pdf: np.ndarray       # pdf: relative error
    inverse: np.ndarray   # inverse: |u - u_ref|, away from the seam
    bad: list             # hard failures: NaN/Inf, pdf 0 or not finite at a sample, u outside [0, 1)


def _f(x):
    return mpmath.mpf(float(x))


def _as_list(v):
    return list(v) if isinstance(v, (list, tuple)) else [v]


def measure(stem, label, params, tag, n_random=256):
    """Errors of one warp / parameter / precision against the reference."""
    mp.dps = DIGITS
    warp = next(w for w in mcwarp.registry() if w.stem == stem)
    fwd_ref, pdf_ref, inv_ref = REFERENCES[stem]
    P = _Prec(tag)
    u, kinds = inputs(tag, n_random)
    if warp.dim_in == 1:
        u = u[:, 0]
    direction = warp.domain in ("sphere", "hemisphere")
    x = warp.forward(u, *params)
    # the reference gets the parameters as the working precision holds them: the C
    # function receives them rounded (a cap of 1 - cos = 2 - 4e-13 is the whole sphere in
    # float32; the half-angle pi - 1e-6 is not)
    dt = TYPES[tag]
    def held(q):  # a parameter as the working precision holds it, as (nested) tuples of floats
        a = np.asarray(q, dt).astype(np.float64)
        return float(a) if a.ndim == 0 else tuple(held(row) for row in a) if a.ndim > 1 else tuple(a.tolist())

    params = tuple(held(q) for q in params)
    p = warp.pdf(x, *params)
    v = warp.inverse(x, *params)
    bad = []
    if not np.all(np.isfinite(x)):
        bad.append(f"forward not finite at {int(np.sum(~np.isfinite(x).all(axis=1)))} inputs")
    if not np.all(np.isfinite(p) & (p > 0)):
        bad.append(f"pdf 0 or not finite at {int(np.sum(~(np.isfinite(p) & (p > 0))))} samples")
    if not np.all(np.isfinite(v) & (v >= 0) & (v < 1)):
        bad.append("inverse outside [0, 1)")
    axis = lobe_axis(stem, params)
    frame = _frame(axis) if axis is not None else None
    ang, comp, sin_err, pdf_err, inv_err = [], [], [], [], []
    for i in range(len(u)):
        polar_r = None
        ui = [_f(c) for c in np.atleast_1d(u[i])]
        ref = _as_list(fwd_ref(ui, params, P))
        ours = [_f(c) for c in np.atleast_1d(x[i])]
        comp.append(float(max(abs(a - b) for a, b in zip(ours, ref)) / P.eps))
        s_ours = s_ref = None
        if not direction and warp.domain != "disk":
            # points of 1-D and planar warps and of triangles: error in ulps of max(1, |x|),
            # and the relative error of each coordinate
            size = max([mpmath.mpf(1)] + [abs(c) for c in ref])
            ang.append(float(max(abs(a - b) for a, b in zip(ours, ref)) / size / P.eps))
            # (coordinates below 1e-40 of the point are at the reference's own rounding:
            # sin(pi) at 50 digits is 1e-50, not 0)
            rel = [abs(a - b) / abs(b) for a, b in zip(ours, ref)
                   if abs(b) >= max(P.tiny, mpmath.mpf("1e-40") * size)]
            if rel and warp.domain != "triangle_3d":  # (a point in space: its coordinates
                # are not each held relatively -- a coordinate near 0 is a cancellation)
                sin_err.append(float(max(rel) / P.eps))
            if warp.domain == "plane":  # polar maps of the plane: u.y is the azimuth
                polar_r = mpmath.sqrt(ref[0] ** 2 + ref[1] ** 2)
        elif direction:
            cross = [ours[1] * ref[2] - ours[2] * ref[1], ours[2] * ref[0] - ours[0] * ref[2],
                     ours[0] * ref[1] - ours[1] * ref[0]]
            angle = mpmath.atan2(mpmath.sqrt(sum(c * c for c in cross)), sum(a * b for a, b in zip(ours, ref)))
            ang.append(float(angle / P.eps))
            if frame is not None:
                lo, lr = _to_local(frame, ours), _to_local(frame, ref)
                s_ours, s_ref = mpmath.sqrt(lo[0] ** 2 + lo[1] ** 2), mpmath.sqrt(lr[0] ** 2 + lr[1] ** 2)
        else:
            ang.append(float(mpmath.sqrt(sum((a - b) ** 2 for a, b in zip(ours, ref))) / P.eps))
            s_ours, s_ref = mpmath.sqrt(ours[0] ** 2 + ours[1] ** 2), mpmath.sqrt(ref[0] ** 2 + ref[1] ** 2)
        # relative error where the reference is a normal number (about an arbitrary axis the
        # result is in world coordinates: see the limit note of WORLD_FRAME warps)
        if s_ref is not None and s_ref >= P.tiny:
            sin_err.append(float(abs(s_ours - s_ref) / s_ref / P.eps))
        # the pdf and the inverse at the point the forward map produced
        pr = pdf_ref(ours, params, P)
        if pr > 0:
            pdf_err.append(float(abs(_f(p[i]) - pr) / pr / P.eps))
        elif p[i] != 0:
            bad.append(f"pdf {p[i]} outside the support at u = {np.atleast_1d(u[i]).tolist()}")
        vr = _as_list(inv_ref(ours, params, P))
        vi = [_f(c) for c in np.atleast_1d(v[i])]
        d0 = abs(vi[0] - vr[0])
        if warp.dim_in == 1:
            inv_err.append(float(d0 / P.eps))
            continue
        d1 = abs(vi[1] - vr[1])
        if s_ref is not None or warp.domain == "disk" or polar_r is not None:
            # the azimuth: away from its seam (the wrap) and from the poles, where the
            # azimuth of the point is undefined or set by its rounding
            d1 = min(d1, 1 - d1)
            r = s_ref if polar_r is None else polar_r
            near_seam = (min(vr[1], 1 - vr[1]) < mpmath.mpf("1e-3")
                         or (r is not None and r < mpmath.mpf("1e-3")))
            d1 = 0 if near_seam else d1
        inv_err.append(float(max(d0, d1) / P.eps))
    return Errors(stem, label, tag, np.array(ang), np.array(comp), np.array(sin_err), np.array(pdf_err),
                  np.array(inv_err), bad)


def frame_errors(tag):
    """The frame about normals within 1e-8 (and less) of -z: orthonormality and
    deviation from the exact Duff frame, in ulps of 1."""
    mp.dps = DIGITS
    dt = TYPES[tag]
    P = _Prec(tag)
    worst_orth, worst_dev = 0.0, 0.0
    rng = np.random.default_rng(1)
    for eps_off in (1e-8, 1e-10, 1e-12, 1e-16, 0.0):
        for beta in rng.random(8) * 2 * math.pi:
            n = np.array([eps_off * math.cos(beta), eps_off * math.sin(beta), -1.0])
            n = (n / np.linalg.norm(n)).astype(dt)
            basis = mcwarp.frame_to_world(np.eye(3, dtype=dt), n).astype(np.float64)
            b = [[_f(c) for c in row] for row in basis]
            for i in range(3):
                for j in range(3):
                    dot = sum(b[i][k] * b[j][k] for k in range(3)) - (1 if i == j else 0)
                    worst_orth = max(worst_orth, float(abs(dot) / P.eps))
            exact = _frame(_unit([_f(c) for c in n]))
            for i in range(3):
                for k in range(3):
                    worst_dev = max(worst_dev, float(abs(b[i][k] - exact[i][k]) / P.eps))
    return worst_orth, worst_dev


# --------------------------------------------------------------------------- known limits

def limit(stem, label, tag, metric):
    """Why a bound cannot hold for this row, or None if it must hold."""
    module = _module_of(stem)
    if module is not None:
        return module.limit(stem, label, tag, metric)
    if metric == "pdf" and stem in ("square_to_phong_lobe", "square_to_phong_lobe_axis"):
        return ("cos^n is ill-conditioned: a relative error e of the point's 1 - cos(theta) = t "
                "becomes n t e in the pdf (n t up to 17 at u = 1 - 2^-24, 37 at 1 - 2^-53), and "
                "near the lobe's horizon an absolute error d of cos(theta) becomes n d / cos; "
                "the pdf is exact to a few ulps of the rounded point's own t")
    if metric == "pdf" and stem == "square_to_cosine_hemisphere":
        return ("the pdf z/pi of a sample near the rim has the relative error of z, which the "
                "rounded point holds only to ulp(1)/z (the nudged rim samples, z = 2^-63 or "
                "2^-511, are exact)")
    if stem in WORLD_FRAME and metric in ("sin", "inverse"):
        return ("a direction about an arbitrary axis is stored in world coordinates, each "
                "component to an ulp of 1: its angle to the axis, hence sin(theta) and t, and "
                "its azimuth about the axis are known only to ~eps absolute, so u.x moves by "
                "2 pi pdf sin(theta) eps and u.y by eps / (2 pi sin(theta)); a sharp lobe "
                "(n = 1e9: sin(theta) ~ 3e-5) loses thousands of ulps of u, not of direction")
    return None


# --------------------------------------------------------------------------- output

def _stats(a):
    if a.size == 0:
        return None, None
    return float(np.max(a)), float(np.quantile(a, 0.999))


def run(n_random=256, progress=False):
    """Errors of every sweep in both precisions, and the frame's."""
    work = [(s, lab, q, tag) for (s, lab, q) in sweeps() for tag in TYPES]
    bar = None
    if progress:
        try:
            from tqdm import tqdm

            bar = tqdm(total=len(work), desc="accuracy", file=sys.stderr, disable=None)
        except ImportError:
            pass
    results = []
    for s, lab, q, tag in work:
        results.append(measure(s, lab, q, tag, n_random))
        if bar:
            bar.update()
    if bar:
        bar.close()
    frames = {tag: frame_errors(tag) for tag in TYPES}
    return results, frames


def _fmt(x):
    return "-" if x is None else (f"{x:.3g}" if x < 1e4 else f"{x:.2e}")


def to_markdown(results, frames, n_random):
    lines = ["# mcwarp accuracy, in ulps", "",
             f"Generated by `make accuracy` (`python -m mcwarp.accuracy`) from mcwarp "
             f"{mcwarp.__version__}: every registry warp against an mpmath reference at {DIGITS} "
             f"digits, on {n_random} random u, the {len(EDGES)}x{len(EDGES)} edge set and 64 Sobol "
             "points per row (see the module docstring for the metrics). Errors are in units "
             "of the precision's epsilon (2^-23 float32, 2^-52 float64): `angle`, the angle "
             "between result and reference (for the disks, their distance) in ulps of 1; "
             "`component`, the largest error of one component, in ulps of 1; "
             "`sin`, the relative error of sin(theta) about the lobe axis (disk: the radius); "
             "`pdf`, the relative error of the density at the produced sample; `inverse`, the "
             "error of u away from the azimuth seam and the poles. Bounds asserted by "
             "`tests/test_accuracy.py`: angle <= {angle:g}, component <= {component:g}, "
             "sin <= {sin:g}, pdf <= {pdf:g}, "
             "inverse <= {inverse:g}; a row marked with a note is a documented limit, not "
             "asserted. Every row also has no NaN/Inf, no sample with pdf 0 and no u outside "
             "[0, 1) (\"hard failures\").".format(**BOUNDS), ""]
    notes = {}
    lines.append("| function | precision | parameters | angle max / p99.9 | component max / p99.9 | "
                 "sin max / p99.9 | pdf max / p99.9 | inverse max / p99.9 | hard failures |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for r in results:
        cells = []
        for metric in METRICS:
            mx, q = _stats(getattr(r, metric))
            why = limit(r.stem, r.label, r.tag, metric)
            mark = ""
            if why is not None and mx is not None and mx > BOUNDS[metric]:
                key = notes.setdefault(why, len(notes) + 1)
                mark = f" [{key}]"
            cells.append(f"{_fmt(mx)} / {_fmt(q)}{mark}")
        lines.append(f"| `{r.stem}` | {r.tag} | {r.label or '-'} | " + " | ".join(cells)
                     + f" | {'; '.join(r.bad) or 'none'} |")
    lines += ["", "Notes (why a bound does not hold there):", ""]
    for why, k in notes.items():
        lines.append(f"{k}. {why}")
    lines += ["", "Orthonormal frame (Duff et al. 2017) about normals within 1e-8, 1e-10, 1e-12, "
              "1e-16 and 0 of -z, 8 azimuths each:", "",
              "| precision | orthonormality error (ulps of 1) | deviation from the exact frame (ulps of 1) |",
              "|---|---|---|"]
    for tag, (orth, dev) in frames.items():
        lines.append(f"| {tag} | {orth:.3g} | {dev:.3g} |")
    for module in MODULES:
        if hasattr(module, "solid_angle_rows"):
            lines += [""] + solid_angle_table(module)
    return "\n".join(lines) + "\n"


#: Column titles of the families' solid-angle comparisons (rows: label, precision, errors).
SOLID_ANGLE_COLUMNS = {
    "mcwarp._accuracy_triangle": ("spherical triangles", "mcwarp (Van Oosterom-Strackee on the exact "
                                  "vertices, compensated)", "angle sum, acos of the angles",
                                  "angle sum, pbrt/Arvo form", "Van Oosterom-Strackee on normalised vertices"),
    "mcwarp._accuracy_rectangle": ("spherical rectangles", "mcwarp (quadrant-split Van Oosterom-Strackee)",
                                   "textbook angle sum g0 + g1 + g2 + g3 - 2 pi"),
}


def solid_angle_table(module):
    """Markdown lines comparing a family's solid angle with the textbook forms, in ulps."""
    title, *columns = SOLID_ANGLE_COLUMNS[module.__name__]
    lines = [f"Solid angle of {title}: relative error in ulps of the precision against 50 "
             "digits (the exact solid angle of the rounded vertices), ours next to the "
             "textbook forms evaluated in the same precision:", "",
             "| case | precision | " + " | ".join(columns) + " |",
             "|---|---|" + "---|" * len(columns)]
    for label, tag, *errors in module.solid_angle_rows():
        lines.append(f"| {label} | {tag} | " + " | ".join(_fmt(e) for e in errors) + " |")
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m mcwarp.accuracy", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=os.path.join("docs", "accuracy.md"))
    parser.add_argument("--random", type=int, default=256, help="random u per row (default 256)")
    args = parser.parse_args(argv)
    results, frames = run(args.random, progress=True)
    text = to_markdown(results, frames, args.random)
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    with open(args.out, "w") as fh:
        fh.write(text)
    print(f"wrote {args.out}: {len(results)} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
