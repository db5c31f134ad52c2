"""Pdf integrals, the Jacobian check of a pdf against its map, and round trips."""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ._args import as_int, as_level, as_positive
from ._cubature import checked_pdf, cubature
from ._domains import EXP, LIN, TWO_PI, Domain, Pieces, cell_pieces


def _cuts(breaks, lo, hi):
    """Sorted breaks inside the open range (lo, hi), plus 0 on the whole line."""
    inner = [b for b in breaks if lo < b < hi]
    if lo == -math.inf and hi == math.inf and 0.0 not in inner:
        inner.append(0.0)
    return np.array([lo] + sorted(inner) + [hi])


def pdf_integral(pdf, domain, *, rtol=1e-6, t_min=1e-30, breaks=()):
    """Integral of ``pdf`` over the whole domain, with an error estimate.

    By the adaptive cubature of the package docstring, to a relative tolerance ``rtol``:
    over ``[a, b]`` for an interval and over a box (an infinite range ``[a, inf)`` as
    ``x = a + tan(p)``, the whole line split at 0, so the cubature sees a finite range),
    over the triangle in its barycentric coordinates (``b1 = s (1 - b0)``), the disk in
    polar coordinates (r in [0, 1], phi in [0, 2pi), Jacobian r, so the rim is no
    discontinuity), and for a cap the *whole sphere* about the domain's axis, whatever
    ``t_max`` (so a pdf leaking beyond its support shows up), with ``t = exp(v)``, ``v``
    in [log t_min, log 2] and integrand ``pdf * t``, which resolves lobes about the axis
    down to widths near ``t_min``; the tiny cap ``t < t_min`` is added by the same rule
    (about ``2 pi t_min pdf(axis)``). The t-range is split at 1 (the hemisphere rim) and
    at ``t_max``.

    Parameters
    ----------
    pdf : callable
        ``pdf(points)`` -> ``(m,)`` densities in ``domain.measure``.
    domain : Domain
    rtol : float
        Relative tolerance, in (0, 1).
    t_min : float
        Caps: start of the logarithmic range in t, in (0, 1e-3].
    breaks : sequence of float
        More places where the pdf may jump or concentrate, to split the range at: x for
        intervals; for the square, boxes and triangles each coordinate whose range holds
        the value; r for the disk (in (0, 1)); t for caps (in (t_min, 2)), e.g. the edge
        ``2 sin(theta/2)**2`` of a cone. On unbounded ranges a break also places the
        tails' substitution, e.g. at the centre of a narrow density far from 0.

    Returns
    -------
    value, error : float
        The integral and an estimate of its absolute error (the summed discrepancies of
        the finest rules, usually an overestimate). A RuntimeWarning is issued when the
        refinement limit stopped short of ``rtol``.
    """
    if not isinstance(domain, Domain):
        raise ValueError(f"domain must be a Domain, got {domain!r}")
    rtol = as_level(rtol, "rtol")
    try:
        t_min = float(t_min)
    except (TypeError, ValueError):
        raise ValueError(f"t_min must be a number in (0, 1e-3], got {t_min!r}") from None
    if not 0.0 < t_min <= 1e-3:
        raise ValueError(f"t_min must be in (0, 1e-3], got {t_min!r}")
    try:
        cuts = sorted({float(b) for b in breaks})
    except (TypeError, ValueError):
        raise ValueError(f"breaks must be a sequence of numbers, got {breaks!r}") from None
    kind = domain.kind
    if kind == "cap":
        ranges = [(t_min, 2.0)]
    elif kind == "disk":
        ranges = [(0.0, 1.0)]
    elif kind == "interval":
        ranges = [(domain.lo[0], domain.hi[0])]
    elif kind == "triangle":
        ranges = [(0.0, 1.0)]
    else:
        ranges = list(zip(domain.lo, domain.hi))
    if any(not math.isfinite(b) or not any(lo < b < hi for lo, hi in ranges) for b in cuts):
        text = " or ".join(f"({lo:g}, {hi:g})" for lo, hi in ranges)
        raise ValueError(f"breaks must lie in {text} for {domain!r}, got {breaks!r}")

    density = checked_pdf(pdf, domain.dim, domain._outside, repr(domain))

    def tolerance(value):
        return rtol * np.abs(value)

    if kind == "disk":
        edges = _cuts(cuts, 0.0, 1.0)

        def polar(points, piece):
            r, phi = points[:, 0], points[:, 1]
            return density(np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1)) * r
        lo = np.stack([edges[:-1], np.zeros(len(edges) - 1)], axis=1)
        hi = np.stack([edges[1:], np.full(len(edges) - 1, TWO_PI)], axis=1)
        value, error, ok = cubature(polar, lo, hi, np.zeros(len(lo), np.intp), 1, tolerance)
    elif kind == "cap":
        rim_and_cap = {1.0} | ({domain.t_max} if t_min < domain.t_max < 2.0 else set())
        ends = [t_min] + sorted(set(cuts) | rim_and_cap) + [2.0]
        pieces = Pieces(2)
        pieces.add([0.0, 0.0], [TWO_PI, t_min], [0], [LIN, LIN], [0.0, 0.0], [1.0, 1.0])
        for a, b in zip(ends[:-1], ends[1:]):
            pieces.add([0.0, math.log(a)], [TWO_PI, math.log(b)], [0], [LIN, EXP],
                       [0.0, 0.0], [1.0, 1.0])
        value, error, ok = pieces.integrate(domain, density, 1, tolerance)
    else:
        col = _cuts(cuts, *ranges[0])
        if kind == "interval":
            pieces = cell_pieces(domain, col[:-1], col[1:], None, None,
                                 np.zeros(len(col) - 1, np.intp), [(0.0, 1.0)])
        else:
            row = _cuts(cuts, *ranges[-1])
            gy, gx = np.meshgrid(np.arange(len(row) - 1), np.arange(len(col) - 1),
                                 indexing="ij")
            gx, gy = gx.ravel(), gy.ravel()
            pieces = cell_pieces(domain, col[gx], col[gx + 1], row[gy], row[gy + 1],
                                 np.zeros(len(gx), np.intp), [(0.0, 1.0), (0.0, 1.0)])
        value, error, ok = pieces.integrate(domain, density, 1, tolerance)
    if not ok[0]:
        warnings.warn(f"pdf_integral on {domain!r} stopped at the refinement limit with "
                      f"estimated error {error[0]:.3g} (rtol {rtol:g})", RuntimeWarning,
                      stacklevel=2)
    return float(value[0]), float(error[0])


# ------------------------------------------------------------------------- Jacobian

def _jacobian(forward, pdf, u, h):
    """``pdf(forward(u)) * |det J(u)|`` by central differences, and u as (n, d)."""
    h = as_positive(h, "h")
    u_in = np.asarray(u, dtype=np.float64)
    one_d = u_in.ndim == 1 or (u_in.ndim == 2 and u_in.shape[1] == 1)
    if not (one_d or (u_in.ndim == 2 and u_in.shape[1] == 2)):
        raise ValueError(f"u must have shape (n,), (n, 1) or (n, 2), got {u_in.shape}")
    if not (np.all(u_in - h >= 0) and np.all(u_in + h <= 1)):
        raise ValueError(f"u must lie at least h inside [0, 1]^{1 if one_d else 2}")
    n = len(u_in)

    def image(v):
        x = np.asarray(forward(v), dtype=np.float64)
        if one_d:
            if x.shape not in ((n,), (n, 1)):
                raise ValueError(f"forward must return (n,) or (n, 1) points for 1-D u, "
                                 f"got {x.shape}")
            return x.reshape(n, 1)
        if x.ndim != 2 or x.shape[0] != n or x.shape[1] not in (2, 3):
            raise ValueError(f"forward must return (n, 2) or (n, 3) points, got {x.shape}")
        return x

    if one_d:
        det = np.abs(image(u_in + h) - image(u_in - h))[:, 0] / (2 * h)
    else:
        e0, e1 = np.array([h, 0.0]), np.array([0.0, h])
        d0 = (image(u_in + e0) - image(u_in - e0)) / (2 * h)
        d1 = (image(u_in + e1) - image(u_in - e1)) / (2 * h)
        if d0.shape[1] == 2:
            det = np.abs(d0[:, 0] * d1[:, 1] - d0[:, 1] * d1[:, 0])
        else:
            det = np.linalg.norm(np.cross(d0, d1), axis=1)
    values = np.asarray(pdf(np.asarray(forward(u_in), np.float64)), np.float64)
    if values.shape == (n, 1):
        values = values[:, 0]
    if values.shape != (n,):
        raise ValueError(f"pdf returned an array of shape {values.shape} for {n} points; "
                         f"expected shape ({n},)")
    return values * det, u_in.reshape(n, -1)


def jacobian_ratio(forward, pdf, u, *, h=1e-6):
    """``pdf(forward(u)) * |det J(u)|`` per sample: 1 wherever the pdf is the density of
    the warp, checked without any histogram (see :func:`jacobian_test` for a verdict).

    ``J`` is the Jacobian of ``forward`` from the unit square (or interval) to the measure
    of its target, by central differences of step ``h`` in float64: for 1-D maps (``u``
    of shape ``(n,)`` or ``(n, 1)``, results ``(n,)`` or ``(n, 1)``) ``|dx/du|``; for
    planar points (``(n, 2)`` results) the determinant of the 2 x 2 matrix; for ``(n,
    3)`` results the area element ``|dx/du0 x dx/du1|`` (of a direction on the sphere,
    per unit solid angle, or of a point on a surface in R^3, per unit area). Pick u at
    least ``h`` away from the edges of [0, 1]^d and from places where the map is not
    differentiable (the concentric map's diagonals); the truncation error is O(h^2).
    ``forward`` is called with ``u`` in the shape given, ``pdf`` with what it returns.
    """
    return _jacobian(forward, pdf, u, h)[0]


@dataclass(frozen=True, eq=False)
class JacobianResult:
    """Outcome of :func:`jacobian_test`.

    Attributes
    ----------
    ratio : numpy.ndarray
        ``pdf(forward(u)) * |det J(u)|`` per point (read-only).
    max_error : float
        ``max |ratio - 1|``; inf if any ratio is not finite.
    worst_u : numpy.ndarray
        The u (a row of the ``(n, d)`` input) where the error is largest.
    tol : float
        The tolerance on ``max_error``.
    passed : bool
        ``max_error <= tol`` (so every ratio is finite).
    """

    ratio: np.ndarray
    max_error: float
    worst_u: np.ndarray
    tol: float
    passed: bool

    def __str__(self):
        verdict = "passed" if self.passed else "FAILED"
        worst = ", ".join(f"{v:.17g}" for v in np.atleast_1d(self.worst_u))
        n_bad = int(np.count_nonzero(~np.isfinite(self.ratio)))
        text = (f"Jacobian test {verdict}: max |pdf(forward(u)) |det J(u)| - 1| = "
                f"{self.max_error:.3g} (tol {self.tol:.3g}) over {self.ratio.size} points, "
                f"worst at u = ({worst}), ratio {self.ratio.flat[self._worst]:.17g}")
        if n_bad:
            text += f"\n  {n_bad} ratios were not finite"
        return text

    @property
    def _worst(self):
        error = np.abs(self.ratio - 1.0)
        error[~np.isfinite(error)] = np.inf
        return int(np.argmax(error))


def jacobian_test(forward, pdf, u, *, h=1e-6, tol=2e-5):
    """Check ``pdf(forward(u)) * |det J(u)| == 1`` to ``tol`` at every point of ``u``.

    The ratio is that of :func:`jacobian_ratio` (same arguments, 1-D or 2-D maps). The
    default tolerance fits central differences of step 1e-6 in float64 (truncation about
    1e-10, rounding about 1e-16 / 1e-6 times the map's conditioning) with room for warps
    whose derivatives vary fast. Returns a :class:`JacobianResult`.
    """
    tol = as_positive(tol, "tol")
    ratio, u2 = _jacobian(forward, pdf, u, h)
    error = np.abs(ratio - 1.0)
    error[~np.isfinite(error)] = np.inf
    worst = int(np.argmax(error)) if len(error) else 0
    max_error = float(error[worst]) if len(error) else 0.0
    ratio.setflags(write=False)
    worst_u = u2[worst].copy() if len(error) else np.empty(u2.shape[1])
    worst_u.setflags(write=False)
    return JacobianResult(ratio=ratio, max_error=max_error, worst_u=worst_u, tol=tol,
                          passed=bool(max_error <= tol))


# ------------------------------------------------------------------------- round trips

def round_trip(forward, inverse, u, *, periodic=()):
    """Per-sample ``max_k |inverse(forward(u))[:, k] - u[:, k]|``.

    Parameters
    ----------
    forward, inverse : callable
        ``forward(u)`` maps the ``(n, d)`` points ``u`` to the target; ``inverse`` maps them
        back to an ``(n, d)`` array.
    u : array_like, shape (n, d)
        Points of the unit square (or cube); converted to float64.
    periodic : sequence of int
        Coordinates compared on the circle of circumference 1: ``min(|d|, 1 - |d|)`` of the
        difference taken modulo 1 (for the azimuthal coordinate of a polar map, where u = 0
        and u = 1 are the same point).

    Returns
    -------
    numpy.ndarray, shape (n,)
        The largest difference over coordinates of each sample; ``inf`` where the round
        trip gave a non-finite value.
    """
    u = np.asarray(u, dtype=np.float64)
    if u.ndim != 2 or u.shape[1] == 0:
        raise ValueError(f"u must be an (n, d) array with d >= 1, got shape {u.shape}")
    d = u.shape[1]
    periodic = [as_int(k, "periodic index", -d) for k in periodic]
    if any(k >= d for k in periodic):
        raise ValueError(f"periodic indices must be in [-{d}, {d}), got {periodic}")
    back = np.asarray(inverse(np.asarray(forward(u))), dtype=np.float64)
    if back.shape != u.shape:
        raise ValueError(f"inverse(forward(u)) has shape {back.shape}; expected {u.shape}")
    finite = np.isfinite(back).all(axis=1)
    with np.errstate(invalid="ignore"):
        diff = np.abs(back - u)
        for k in periodic:
            wrapped = np.mod(diff[:, k], 1.0)
            diff[:, k] = np.minimum(wrapped, 1.0 - wrapped)
    error = diff.max(axis=1)
    error[~finite | ~np.isfinite(error)] = np.inf
    return error
