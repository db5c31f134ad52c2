"""Validation of Monte Carlo sampling warps: chi-square tests, pdf integrals, round trips.

The tools work on plain callables, so they check mcwarp's warps and a user's own samplers
alike, and import nothing from mcwarp:

- ``sampler(n, rng)`` returns an ``(n, dim)`` array of points, ``rng`` being a
  :class:`numpy.random.Generator`;
- ``pdf(points)`` takes an ``(m, dim)`` float64 array and returns the ``(m,)`` densities
  in the measure of the :class:`Domain` (length, area or solid angle), 0 outside the
  support.

Chi-square goodness of fit (:func:`chi2_test`)
    The domain is cut into cells: equal bins of [0, 1] for the interval, equal squares of
    [0, 1]^2 for the square, equal squares of [-1, 1]^2 for the disk, and for a spherical
    cap about an axis equal rectangles in (phi, t), ``t = 1 - cos(theta)``, which are
    equal-area on the sphere because ``d(omega) = d(phi) dt``; a cap smaller than the
    sphere has one more cell holding all directions beyond it. The expected count of each
    cell is ``n_samples`` times the integral of the pdf over the cell, computed by adaptive
    cubature (below), and is *not* renormalised to the sample count, so a pdf with the
    wrong normalisation is rejected. Cells expecting fewer than ``min_expected`` samples
    are pooled (Cochran's rule [3]; unlike [1], a last pool still short of it is merged
    rather than dropped, so every sample counts) and Pearson's statistic is referred to the
    chi-square distribution with (number of bins - 1) degrees of freedom [2]. Samples that
    are not finite, lie outside the domain, or fall in a cell that cannot receive any
    (expected count below 1e-9) are a hard failure, whatever the statistic. When several
    tests are run, :func:`sidak` gives the per-test level that keeps the family-wise one.
    The design follows Mitsuba 3's ``ChiSquareTest`` [1].

Adaptive cubature
    A fixed quadrature rule (such as the trapezoid rule of [1]) falsely rejects correct
    warps wherever the pdf is not smooth within a cell: at the rim of a disk or hemisphere,
    at the edge of a cone, and across narrow lobes. Each cell is therefore integrated in a
    parameter space where its Jacobian is simple ((x) for the interval, (x, y) for the
    square, (phi, t) for caps), by a 7-point tensor Gauss-Lobatto rule on a rectangle
    compared with the same rule on the rectangle's two halves along each coordinate. Lobatto
    rather than Gauss-Legendre nodes, because they include the ends of the range [7]: with
    interior nodes only, a jump lying within about 1% of a rectangle's side (a cone edge,
    say) is seen by none of the rules, which then agree and stop short, silently losing that
    sliver; a Lobatto rule always sees both sides. Its end nodes are pulled 1e-9 of the
    width inside, so the pdf is never evaluated exactly on a cell boundary (where an open or
    closed support edge, or an integrable singularity at a pole, would make the value
    arbitrary or infinite); this perturbs the rule by about 1e-10 relative. Three times the
    largest discrepancy of a rectangle estimates its error (for a jump the finer rule's
    error is a random fraction of the discrepancy, up to about 2.6 times it); while the
    summed error of a cell exceeds its tolerance, the rectangles of that cell whose error is
    at least the cell's mean are bisected across the coordinate with the largest discrepancy
    (so a jump along a coordinate line, such as a cone edge in t, costs one rectangle per
    level, not a row of them). All cells advance together, one vectorised pdf call per level
    (split in chunks of 2**20 points). The tolerance is an absolute error of
    ``max(1e-3, 1e-7 * expected)`` in each expected *count*. Refinement stops at 40
    bisections of one rectangle or 3e7 pdf evaluations; the result says so when that
    happens. Like any adaptive quadrature it can still miss a feature narrower than the
    node spacing that none of the rules touches; :func:`pdf_integral` accepts ``breaks``
    for that, and two substitutions make the usual non-smooth places smooth:

    * disk cells crossing the rim are integrated over the cell's intersection with the
      disk, ``y = y_lo(x) + s (y_hi(x) - y_lo(x))`` with the bounds clipped by the rim and
      the cell split where the clipping changes (the pdf is 0 outside the disk by
      contract, so this is the integral over the whole cell);
    * in t the cap cells touching the axis, the cell beyond the cap and
      :func:`pdf_integral` use ``t = a + exp(v)`` from the start ``a`` of their range, which
      resolves a lobe of width 1e-9 about the axis, or mass just beyond the cap edge or the
      hemisphere rim, with a few dozen rectangles.

Pdf normalisation (:func:`pdf_integral`)
    The integral of the pdf over the whole domain (for caps: the whole sphere, so a
    density leaking beyond its support shows up), with an error estimate, by the same
    cubature: polar coordinates on the disk, ``t = exp(v)`` on the sphere.

Jacobian consistency (:func:`jacobian_ratio`)
    ``pdf(forward(u)) * |det J(u)|`` by central differences in float64, 1 for a pdf that is
    the density of the map, checked point by point and without any histogram.

Round trips (:func:`round_trip`)
    ``max |inverse(forward(u)) - u|`` per sample, with periodic coordinates compared on
    the circle.

References
----------
.. [1] W. Jakob, S. Speierer, N. Roussel, D. Vicini et al., Mitsuba 3 renderer (2022):
   ``mitsuba.chi2.ChiSquareTest`` (``src/python/python/chi2.py``) and the pooling in
   ``mitsuba::math::chi2`` (``include/mitsuba/core/math.h``).
.. [2] W. H. Press, S. A. Teukolsky, W. T. Vetterling, B. P. Flannery, *Numerical
   Recipes: The Art of Scientific Computing*, 3rd ed., Cambridge University Press (2007),
   section 14.3, "Are Two Distributions Different?" (Pearson's chi-square).
.. [3] W. G. Cochran, "Some methods for strengthening the common chi-square tests",
   *Biometrics* 10(4), 417-451 (1954).
.. [4] Z. Sidak, "Rectangular confidence regions for the means of multivariate normal
   distributions", *J. Amer. Statist. Assoc.* 62(318), 626-633 (1967).
.. [5] T. Duff, J. Burgess, P. Christensen, C. Hery, A. Kensler, M. Liani, R. Villemin,
   "Building an Orthonormal Basis, Revisited", *JCGT* 6(1), 1-8 (2017).
.. [6] J. Berntsen, T. O. Espelid, A. Genz, "An adaptive algorithm for the approximate
   calculation of multiple integrals", *ACM TOMS* 17(4), 437-451 (1991).
.. [7] W. Gander, W. Gautschi, "Adaptive quadrature - revisited", *BIT Numerical
   Mathematics* 40(1), 84-101 (2000).
"""
from __future__ import annotations

import math
import operator
import warnings
from dataclasses import dataclass

import numpy as np
from scipy.stats import chi2 as _chi2_distribution

__all__ = [
    "Chi2Result",
    "Domain",
    "chi2_test",
    "jacobian_ratio",
    "pdf_integral",
    "plot_chi2",
    "round_trip",
    "sidak",
]

_TWO_PI = 2.0 * math.pi
_RULE_ORDER = 7  # points per coordinate of the Gauss-Lobatto rule
_END_INSET = 1e-9  # its end nodes sit this fraction of the width inside the rectangle
_ERROR_SAFETY = 3.0  # error estimate = this times |rule - rule on halves| (see _cubature)
_MAX_DEPTH = 40  # bisections of one rectangle (each halves one coordinate)
_MAX_EVALS = 30_000_000  # pdf evaluations spent on refinement before it stops
_CHUNK_POINTS = 1 << 20  # at most this many points in one pdf call
_T_MIN = 1e-30  # start of the logarithmic t-range of cap cells about the axis
_T_BELOW_ANTIPODE = float(np.nextafter(2.0, 0.0))  # largest t at which the pdf is evaluated
_ZERO_COUNT = 1e-9  # a cell expecting fewer samples than this is treated as impossible
_DISK_SLACK = 1e-6  # disk samples may have x^2 + y^2 <= 1 + _DISK_SLACK
_NORM_SLACK = 1e-4  # directions may have | |w| - 1 | <= _NORM_SLACK
_DEFAULT_RES = {"interval": 101, "square": 51, "disk": 51, "cap": (31, 31)}
_KINDS = {"interval": (1, "length"), "square": (2, "area"), "disk": (2, "area"),
          "cap": (3, "solid angle")}


# --------------------------------------------------------------------------- arguments

def _as_int(value, name, minimum):
    """``value`` as an int >= ``minimum``; integral floats (``1e6``) are accepted."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer, got {value!r}")
    try:
        result = operator.index(value)
    except TypeError:
        try:
            as_float = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{name} must be an integer, got {value!r}") from None
        if not as_float.is_integer():
            raise ValueError(f"{name} must be an integer, got {value!r}") from None
        result = int(as_float)
    if result < minimum:
        raise ValueError(f"{name} must be >= {minimum}, got {result}")
    return result


def _as_level(value, name):
    """``value`` as a float strictly between 0 and 1."""
    try:
        result = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number in (0, 1), got {value!r}") from None
    if not 0.0 < result < 1.0:
        raise ValueError(f"{name} must be in (0, 1), got {value!r}")
    return result


def sidak(alpha, m):
    """Per-test level that keeps the family-wise level ``alpha`` over ``m`` independent tests.

    Returns ``1 - (1 - alpha)**(1/m)`` (Sidak [4]), computed as
    ``-expm1(log1p(-alpha) / m)`` so it stays accurate for small ``alpha``.

    Raises ValueError unless ``0 < alpha < 1`` and ``m`` is an integer >= 1.
    """
    alpha = _as_level(alpha, "alpha")
    m = _as_int(m, "m", 1)
    return -math.expm1(math.log1p(-alpha) / m)


# --------------------------------------------------------------------------- domains

@dataclass(frozen=True, eq=False, repr=False)
class Domain:
    """Immutable description of where the points of a sampler live, and in which measure.

    Build one with :meth:`interval`, :meth:`square`, :meth:`disk`, :meth:`sphere`,
    :meth:`hemisphere` or :meth:`cap`.

    Attributes
    ----------
    kind : str
        ``"interval"`` ([0, 1]), ``"square"`` ([0, 1]^2), ``"disk"`` (unit disk) or
        ``"cap"`` (directions with ``t = 1 - cos(theta) <= t_max`` about ``axis``).
    dim : int
        Dimension of a point: 1, 2, 2, 3.
    axis : numpy.ndarray or None
        Caps only: the unit axis (read-only float64, normalised by the constructor).
    t_max : float or None
        Caps only: the size of the cap in ``t``, in (0, 2]; 2 is the whole sphere.
    measure : str
        ``"length"``, ``"area"`` or ``"solid angle"``: the measure of the pdf.
    """

    kind: str
    axis: np.ndarray | None = None
    t_max: float | None = None

    def __post_init__(self):
        if self.kind not in _KINDS:
            raise ValueError(f"kind must be one of {sorted(_KINDS)}, got {self.kind!r}")
        if self.kind != "cap":
            if self.axis is not None or self.t_max is not None:
                raise ValueError("only a cap has an axis and a t_max")
            return
        if self.axis is None or self.t_max is None:
            raise ValueError("a cap needs an axis and a t_max")
        axis = np.array(self.axis, dtype=np.float64)
        norm = float(np.linalg.norm(axis)) if axis.shape == (3,) else 0.0
        if not (math.isfinite(norm) and norm > 0.0):
            raise ValueError(f"axis must be a finite non-zero 3-vector, got {self.axis!r}")
        axis /= norm
        axis.setflags(write=False)
        try:
            t_max = float(self.t_max)
        except (TypeError, ValueError):
            raise ValueError(f"t_max must be a number in (0, 2], got {self.t_max!r}") from None
        if not 0.0 < t_max <= 2.0:
            raise ValueError(f"t_max must be in (0, 2], got {self.t_max!r}")
        object.__setattr__(self, "axis", axis)
        object.__setattr__(self, "t_max", t_max)

    @property
    def dim(self):
        """Dimension of a point of the domain."""
        return _KINDS[self.kind][0]

    @property
    def measure(self):
        """Measure in which densities on the domain are expressed."""
        return _KINDS[self.kind][1]

    def _key(self):
        axis = None if self.axis is None else tuple(self.axis.tolist())
        return (self.kind, axis, self.t_max)

    def __eq__(self, other):
        if not isinstance(other, Domain):
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self):
        return hash(self._key())

    def __repr__(self):
        if self.kind != "cap":
            return f"Domain.{self.kind}()"
        axis = ", ".join(repr(c) for c in self.axis.tolist())
        return f"Domain.cap(axis=({axis}), t_max={self.t_max!r})"

    @staticmethod
    def interval():
        """The interval [0, 1], measure length."""
        return Domain("interval")

    @staticmethod
    def square():
        """The unit square [0, 1]^2, measure area."""
        return Domain("square")

    @staticmethod
    def disk():
        """The unit disk x^2 + y^2 <= 1, measure area."""
        return Domain("disk")

    @staticmethod
    def sphere(axis=(0.0, 0.0, 1.0)):
        """The unit sphere (a cap with ``t_max = 2``; ``axis`` orients the bins), solid angle."""
        return Domain("cap", axis, 2.0)

    @staticmethod
    def hemisphere(axis=(0.0, 0.0, 1.0)):
        """The hemisphere ``dot(w, axis) >= 0`` (a cap with ``t_max = 1``), solid angle."""
        return Domain("cap", axis, 1.0)

    @staticmethod
    def cap(axis=(0.0, 0.0, 1.0), t_max=None):
        """The cap ``1 - dot(w, axis) <= t_max`` of the unit sphere, measure solid angle.

        ``t_max`` (required) is in (0, 2]. For a half-angle ``theta`` use
        ``t_max = 2 * sin(theta / 2)**2``, which keeps its precision when ``theta`` is tiny.
        Choose it to fit a narrow lobe or cone, so that the bins resolve it; whatever lies
        beyond ``t_max`` is counted in one more cell.
        """
        return Domain("cap", axis, t_max)


def _frame(axis):
    """Orthonormal basis (b1, b2, n) about the unit vector ``n`` (Duff et al. 2017 [5])."""
    nx, ny, nz = (float(c) for c in axis)
    s = math.copysign(1.0, nz)
    a = -1.0 / (s + nz)
    b = nx * ny * a
    b1 = np.array([1.0 + s * nx * nx * a, s * b, -s * nx])
    b2 = np.array([b, s + ny * ny * a, -ny])
    return b1, b2, np.array([nx, ny, nz])


def _directions(phi, t, frame):
    """World unit vectors at azimuth ``phi`` and ``t = 1 - cos(theta)`` in ``frame``.

    ``t`` is clamped to [0, 2 - ulp]: the antipode itself is never produced, so a density
    with an integrable singularity there (1 / sin(theta), say) stays finite at every node.
    """
    t = np.clip(t, 0.0, _T_BELOW_ANTIPODE)
    sin_theta = np.sqrt(t * (2.0 - t))
    b1, b2, n = frame
    return ((sin_theta * np.cos(phi))[:, None] * b1 + (sin_theta * np.sin(phi))[:, None] * b2
            + (1.0 - t)[:, None] * n)


def _cap_coordinates(w, frame):
    """(phi in [0, 2pi), t = 1 - z_l) of directions ``w``, with t stable near the axis."""
    b1, b2, n = frame
    x, y, z = w @ b1, w @ b2, w @ n
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(z > 0.0, (x * x + y * y) / (1.0 + z), 1.0 - z)
    phi = np.mod(np.arctan2(y, x), _TWO_PI)
    return phi, t


# --------------------------------------------------------------------------- cubature

def _checked_pdf(pdf):
    """``pdf`` wrapped to check the shape and values of what it returns."""
    def density(points):
        values = np.asarray(pdf(points))
        if values.shape != (len(points),):
            raise ValueError(f"pdf returned an array of shape {values.shape} for "
                             f"{len(points)} points; expected shape ({len(points)},)")
        values = values.astype(np.float64, copy=False)
        bad = ~np.isfinite(values) | (values < 0.0)
        if bad.any():
            first = int(np.argmax(bad))
            raise ValueError(f"pdf returned {int(bad.sum())} negative or non-finite values, "
                             f"e.g. {values[first]!r} at {points[first].tolist()}")
        return values
    return density


def _lobatto(order):
    """Gauss-Lobatto nodes and weights on [0, 1], the end nodes pulled in by _END_INSET."""
    legendre = np.polynomial.legendre
    top = np.zeros(order)
    top[-1] = 1.0  # P_{order-1}
    roots = np.sort(np.concatenate([[-1.0, 1.0], legendre.legroots(legendre.legder(top))]))
    weights = 2.0 / (order * (order - 1) * legendre.legval(roots, top) ** 2)
    nodes = (roots + 1.0) / 2.0
    nodes[0], nodes[-1] = _END_INSET, 1.0 - _END_INSET
    return nodes, weights / 2.0


class _Rule:
    """Tensor Gauss-Lobatto rule applied to batches of rectangles, counting evaluations."""

    def __init__(self, integrand, dim):
        x, w = _lobatto(_RULE_ORDER)
        if dim == 1:
            self.nodes, self.weights = x[:, None], w
        else:
            gx, gy = np.meshgrid(x, x, indexing="ij")
            self.nodes = np.stack([gx.ravel(), gy.ravel()], axis=1)
            self.weights = np.outer(w, w).ravel()
        self.integrand = integrand
        self.dim = dim
        self.evals = 0
        self.split_cost = 4 * dim * len(self.weights)  # two children, 2*dim halves each

    def integrate(self, lo, hi, piece):
        """Rule values on the rectangles [lo, hi] (shape (m, dim)) of the given pieces."""
        k = len(self.weights)
        size = hi - lo
        inner_lo, inner_hi = np.nextafter(lo, hi), np.nextafter(hi, lo)
        out = np.empty(len(lo))
        step = max(1, _CHUNK_POINTS // k)
        for start in range(0, len(lo), step):
            part = slice(start, start + step)
            points = lo[part, None, :] + size[part, None, :] * self.nodes
            # strictly inside, even where the end nodes' inset is below one ulp
            points = np.clip(points, inner_lo[part, None, :], inner_hi[part, None, :])
            values = self.integrand(points.reshape(-1, self.dim), np.repeat(piece[part], k))
            out[part] = (values.reshape(-1, k) @ self.weights) * np.prod(size[part], axis=1)
        self.evals += len(lo) * k
        return out

    def halves(self, lo, hi):
        """Lower/upper corners of the two halves along each coordinate: (m, dim, 2, dim)."""
        m, d = lo.shape
        mid = (lo + hi) / 2.0
        hlo = np.repeat(lo[:, None, None, :], d, axis=1).repeat(2, axis=2)
        hhi = np.repeat(hi[:, None, None, :], d, axis=1).repeat(2, axis=2)
        for k in range(d):
            hhi[:, k, 0, k] = mid[:, k]
            hlo[:, k, 1, k] = mid[:, k]
        return hlo, hhi

    def integrate_halves(self, lo, hi, piece, with_whole=False):
        """Rule on each half along each coordinate, (m, dim, 2); optionally also on [lo, hi]."""
        m, d = lo.shape
        hlo, hhi = self.halves(lo, hi)
        all_lo, all_hi = hlo.reshape(-1, d), hhi.reshape(-1, d)
        all_piece = np.repeat(piece, 2 * d)
        if with_whole:
            all_lo, all_hi = np.concatenate([lo, all_lo]), np.concatenate([hi, all_hi])
            all_piece = np.concatenate([piece, all_piece])
        values = self.integrate(all_lo, all_hi, all_piece)
        if with_whole:
            return values[:m], values[m:].reshape(m, d, 2)
        return values.reshape(m, d, 2)


def _cubature(integrand, lo, hi, owner, n_owner, tolerance):
    """Adaptive cubature of ``integrand`` over many rectangles ("pieces") at once.

    Parameters
    ----------
    integrand : callable
        ``integrand(points, piece)`` -> values, points ``(m, d)`` in parameter space (the
        Jacobian of the parametrisation included in the values), ``piece`` the index of the
        piece each point belongs to.
    lo, hi : (n_pieces, d) arrays
        Corners of the pieces, d = 1 or 2.
    owner : (n_pieces,) int array
        Index of the integral (cell) each piece contributes to.
    n_owner : int
        Number of integrals.
    tolerance : callable
        ``tolerance(values)`` -> absolute tolerance of each integral given current estimates.

    Returns
    -------
    value, error : (n_owner,) float arrays
        The integrals (sums of the finer, half-rectangle estimates) and their error
        estimates: the summed discrepancies ``|rule - rule on halves|`` times
        ``_ERROR_SAFETY``. For smooth integrands the finer estimate's error is far below
        the discrepancy; for a jump inside a rectangle it is a random fraction of it, up to
        about 2.6 times (measured over jump positions), hence the factor 3.
    converged : (n_owner,) bool array
        False where the depth or evaluation limit stopped refinement before the tolerance.
    """
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    owner = np.asarray(owner, dtype=np.intp)
    rule = _Rule(integrand, lo.shape[1])
    piece = np.arange(len(lo))
    depth = np.zeros(len(lo), dtype=np.intp)
    whole, halves = rule.integrate_halves(lo, hi, piece, with_whole=True)
    initial_evals = rule.evals
    value = np.zeros(n_owner)
    error = np.zeros(n_owner)
    converged = np.ones(n_owner, dtype=bool)
    while len(whole):
        rows = np.arange(len(whole))
        deviation = np.abs(halves.sum(axis=2) - whole[:, None])
        axis = np.argmax(deviation, axis=1)
        err = _ERROR_SAFETY * deviation[rows, axis]
        best = halves[rows, axis].sum(axis=1)
        own = owner[piece]
        cell_err = np.bincount(own, err, n_owner)
        cell_tol = tolerance(np.bincount(own, best, n_owner))
        unfinished = cell_err > cell_tol
        splittable = unfinished[own] & (depth < _MAX_DEPTH) & (err > 0.0)
        n_split = np.bincount(own[splittable], minlength=n_owner)
        err_split = np.bincount(own[splittable], err[splittable], n_owner)
        budget = (_MAX_EVALS + initial_evals - rule.evals) // rule.split_cost
        if budget <= 0:
            stuck = unfinished
        else:  # the error of rectangles at the depth limit alone exceeds the tolerance
            stuck = unfinished & ((n_split == 0) | (cell_err - err_split > cell_tol))
        chosen = np.flatnonzero(splittable & ~stuck[own] & (err * n_split[own] >= err_split[own]))
        if len(chosen) > budget:
            chosen = chosen[np.argsort(err[chosen])[::-1][:max(budget, 0)]]
        converged[stuck] = False
        retire = ~unfinished[own] | stuck[own]
        value += np.bincount(own[retire], best[retire], n_owner)
        error += np.bincount(own[retire], err[retire], n_owner)

        hlo, hhi = rule.halves(lo[chosen], hi[chosen])
        cut = axis[chosen]
        child_lo = hlo[np.arange(len(chosen)), cut].reshape(-1, lo.shape[1])
        child_hi = hhi[np.arange(len(chosen)), cut].reshape(-1, lo.shape[1])
        child_piece = np.repeat(piece[chosen], 2)
        child_whole = halves[chosen, cut].ravel()
        child_halves = rule.integrate_halves(child_lo, child_hi, child_piece)

        keep = ~retire
        keep[chosen] = False
        lo = np.concatenate([lo[keep], child_lo])
        hi = np.concatenate([hi[keep], child_hi])
        piece = np.concatenate([piece[keep], child_piece])
        depth = np.concatenate([depth[keep], np.repeat(depth[chosen] + 1, 2)])
        whole = np.concatenate([whole[keep], child_whole])
        halves = np.concatenate([halves[keep], child_halves])
    return value, error, converged


def _cap_integrand(density, frame, is_log, offset):
    """Integrand over (phi, p) pieces of a cap: t = p, or t = offset + exp(p) with Jacobian."""
    def integrand(points, piece):
        log_piece = is_log[piece]
        e = np.exp(np.where(log_piece, points[:, 1], 0.0))
        t = np.where(log_piece, offset[piece] + e, points[:, 1])
        jacobian = np.where(log_piece, e, 1.0)
        return density(_directions(points[:, 0], t, frame)) * jacobian
    return integrand


class _CapPieces:
    """Builder of (phi, p) pieces for cap integrals, linear in t or logarithmic from a start."""

    def __init__(self):
        self.lo, self.hi, self.owner, self.is_log, self.offset = [], [], [], [], []

    def linear(self, phi0, phi1, t0, t1, owner):
        """The rectangle [phi0, phi1] x [t0, t1] integrated in t."""
        self._add(phi0, phi1, t0, t1, owner, False, 0.0)

    def logarithmic(self, phi0, phi1, v0, v1, owner, offset):
        """The rectangle [phi0, phi1] x [v0, v1] with t = offset + exp(v)."""
        self._add(phi0, phi1, v0, v1, owner, True, offset)

    def from_start(self, phi0, phi1, a, b, owner, tau_min):
        """[phi0, phi1] x [a, b] as t = a + exp(v): a sliver [a, a + tau_min] linear, then log."""
        tau_min = min(tau_min, (b - a) / 2.0)
        self.linear(phi0, phi1, a, a + tau_min, owner)
        self.logarithmic(phi0, phi1, math.log(tau_min), math.log(b - a), owner, a)

    def _add(self, phi0, phi1, p0, p1, owner, is_log, offset):
        phi0, phi1, owner = np.broadcast_arrays(phi0, phi1, owner)
        self.lo.append(np.stack([phi0, np.full(phi0.shape, p0)], axis=-1).reshape(-1, 2))
        self.hi.append(np.stack([phi1, np.full(phi1.shape, p1)], axis=-1).reshape(-1, 2))
        self.owner.append(owner.ravel())
        self.is_log.append(np.full(owner.size, is_log))
        self.offset.append(np.full(owner.size, offset))

    def integrate(self, density, frame, n_owner, tolerance):
        is_log = np.concatenate(self.is_log)
        offset = np.concatenate(self.offset)
        return _cubature(_cap_integrand(density, frame, is_log, offset),
                         np.concatenate(self.lo), np.concatenate(self.hi),
                         np.concatenate(self.owner), n_owner, tolerance)


def _tau_min(a, t_min):
    """Smallest useful offset beyond ``a`` in ``t = a + exp(v)``: below it t rounds to a."""
    return max(t_min, a * np.finfo(float).eps)


def _disk_pieces(res):
    """Pieces (x-ranges) of the planar disk cells, split where the rim clipping changes.

    Returns (lo, hi, owner, y0, y1) with lo/hi in (x, s) space, s in [0, 1] spanning the
    clipped y-range of the cell at x; cells wholly outside the disk have no piece.
    """
    edges = np.linspace(-1.0, 1.0, res + 1)
    lo, hi, owner, y0s, y1s = [], [], [], [], []
    for j in range(res):  # rows: y
        y0, y1 = edges[j], edges[j + 1]
        for i in range(res):
            x0, x1 = edges[i], edges[i + 1]
            near = min(abs(x0), abs(x1)) if x0 * x1 > 0 else 0.0
            far = max(abs(x0), abs(x1))
            near_y = min(abs(y0), abs(y1)) if y0 * y1 > 0 else 0.0
            far_y = max(abs(y0), abs(y1))
            if near * near + near_y * near_y >= 1.0:
                continue
            if far * far + far_y * far_y <= 1.0:
                cuts = [x0, x1]
            else:
                roots = [math.sqrt(1.0 - y * y) for y in (y0, y1) if abs(y) < 1.0]
                inner = {c for r in roots for c in (r, -r) if x0 < c < x1}
                cuts = [x0] + sorted(inner) + [x1]
            for a, b in zip(cuts[:-1], cuts[1:]):
                m = (a + b) / 2.0
                h = math.sqrt(max(1.0 - m * m, 0.0))
                if min(y1, h) > max(y0, -h):
                    lo.append((a, 0.0))
                    hi.append((b, 1.0))
                    owner.append(j * res + i)
                    y0s.append(y0)
                    y1s.append(y1)
    return (np.array(lo), np.array(hi), np.array(owner), np.array(y0s), np.array(y1s))


def _disk_cell_integrand(density, y0, y1):
    """Integrand over (x, s) of a disk piece: y spans the cell's y-range clipped by the rim."""
    def integrand(points, piece):
        x, s = points[:, 0], points[:, 1]
        h = np.sqrt(np.maximum(1.0 - x * x, 0.0))
        y_lo = np.maximum(y0[piece], -h)
        width = np.maximum(np.minimum(y1[piece], h) - y_lo, 0.0)
        return density(np.stack([x, y_lo + s * width], axis=1)) * width
    return integrand


def _grid_rectangles(edges):
    """Corners of the cells of the grid ``edges`` x ``edges``, row-major in y: cell j*n + i."""
    n = len(edges) - 1
    gy, gx = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    lo = np.stack([edges[gx.ravel()], edges[gy.ravel()]], axis=1)
    hi = np.stack([edges[gx.ravel() + 1], edges[gy.ravel() + 1]], axis=1)
    return lo, hi


def _plain_integrand(density):
    """Integrand over the domain's own coordinates (interval and square)."""
    return lambda points, piece: density(points)


def _cell_probabilities(density, domain, res, tolerance):
    """Probabilities of the cells (flat; for caps the outer cell last) and convergence flags."""
    kind = domain.kind
    if kind in ("interval", "square"):
        edges = np.linspace(0.0, 1.0, res[0] + 1)
        if kind == "interval":
            lo, hi = edges[:-1, None], edges[1:, None]
        else:
            lo, hi = _grid_rectangles(edges)
        n_cells = len(lo)
        value, _, ok = _cubature(_plain_integrand(density), lo, hi, np.arange(n_cells),
                                 n_cells, tolerance)
        return value, ok
    if kind == "disk":
        lo, hi, owner, y0, y1 = _disk_pieces(res[0])
        n_cells = res[0] * res[0]
        value, _, ok = _cubature(_disk_cell_integrand(density, y0, y1), lo, hi, owner,
                                 n_cells, tolerance)
        return value, ok
    n_phi, n_t = res
    phi = np.linspace(0.0, _TWO_PI, n_phi + 1)
    t = np.linspace(0.0, domain.t_max, n_t + 1)
    n_grid = n_phi * n_t
    pieces = _CapPieces()
    columns = np.arange(n_phi)
    pieces.from_start(phi[:-1], phi[1:], 0.0, t[1], columns, _tau_min(0.0, _T_MIN))
    for row in range(1, n_t):
        pieces.linear(phi[:-1], phi[1:], t[row], t[row + 1], row * n_phi + columns)
    outer = [b for b in (domain.t_max, 1.0, 2.0) if b >= domain.t_max]
    for a, b in zip(outer[:-1], outer[1:]):
        if b > a:
            pieces.from_start(0.0, _TWO_PI, a, b, n_grid, _tau_min(a, _T_MIN))
    value, _, ok = pieces.integrate(density, _frame(domain.axis), n_grid + 1, tolerance)
    return (value, ok) if domain.t_max < 2.0 else (value[:n_grid], ok[:n_grid])


# --------------------------------------------------------------------------- chi-square

@dataclass(frozen=True, eq=False)
class Chi2Result:
    """Outcome of :func:`chi2_test`.

    Attributes
    ----------
    statistic : float
        Pearson's statistic over the bins left after pooling (over the valid samples).
    dof : int
        Degrees of freedom: number of bins after pooling minus 1.
    pvalue : float
        ``P(chi2(dof) >= statistic)``; 0 after a hard failure, nan when untestable.
    alpha : float
        Level of the test.
    passed : bool
        ``pvalue >= alpha`` and no hard failure.
    observed : numpy.ndarray of int64
        Counts per cell: shape (1, res) for the interval, (res_y, res_x) for the square and
        the disk (``observed[j, i]`` is x-bin i, y-bin j), (n_t, n_phi) for a cap.
    expected : numpy.ndarray of float64
        Expected counts per cell (``n_samples`` times the pdf's integral), same shape.
    n_samples : int
        Number of samples drawn.
    message : str
        Why the test failed, and notes (pooling, quadrature limits); empty if none.
    observed_outside, expected_outside : int, float
        Caps with ``t_max < 2``: the cell of all directions with ``t > t_max``; else 0.
    domain : Domain
        The domain tested.
    """

    statistic: float
    dof: int
    pvalue: float
    alpha: float
    passed: bool
    observed: np.ndarray
    expected: np.ndarray
    n_samples: int
    message: str
    observed_outside: int = 0
    expected_outside: float = 0.0
    domain: Domain | None = None

    def __str__(self):
        verdict = "passed" if self.passed else "FAILED"
        text = (f"chi-square test {verdict}: statistic {self.statistic:.6g}, {self.dof} dof, "
                f"p-value {self.pvalue:.4g} (alpha {self.alpha:.4g}); "
                f"{self.n_samples} samples, {self.observed.size} cells")
        if self.domain is not None:
            text += f" on {self.domain!r}"
        if self.domain is not None and self.domain.kind == "cap" and self.domain.t_max < 2.0:
            text += (f"\n  beyond t_max: observed {self.observed_outside}, "
                     f"expected {self.expected_outside:.6g}")
        if self.message:
            text += "\n  " + self.message.replace("; ", "\n  ")
        return text


def _resolution(domain, res):
    """Bins per coordinate: (res,) for interval/square/disk, (n_phi, n_t) for caps."""
    if res is None:
        res = _DEFAULT_RES[domain.kind]
    if domain.kind == "cap":
        if np.ndim(res) == 0:
            res = (res, res)
        if len(res) != 2:
            raise ValueError(f"res for a cap must be an int or a pair (n_phi, n_t), got {res!r}")
        return (_as_int(res[0], "res[0] (n_phi)", 1), _as_int(res[1], "res[1] (n_t)", 1))
    if np.ndim(res) != 0:
        raise ValueError(f"res for a {domain.kind} must be an int, got {res!r}")
    return (_as_int(res, "res", 1),)


def _draw(sampler, domain, n, seed):
    """Samples as an (n, dim) float64 array; ValueError naming the shape if it is wrong."""
    points = np.asarray(sampler(n, np.random.default_rng(seed)))
    if domain.dim == 1 and points.shape == (n,):
        points = points[:, None]
    if points.shape != (n, domain.dim):
        raise ValueError(f"sampler returned an array of shape {points.shape}; expected "
                         f"({n}, {domain.dim}) for {n} points of {domain!r}")
    if points.dtype.kind not in "fiu":
        raise ValueError(f"sampler returned an array of dtype {points.dtype}; "
                         "expected real numbers")
    return points.astype(np.float64, copy=False)


def _bin(points, domain, res):
    """Flat cell index of each valid sample (caps: the outer cell is n_grid), and counts
    of non-finite samples and of samples outside the domain."""
    finite = np.isfinite(points).all(axis=1)
    p = points[finite]
    kind = domain.kind
    if kind in ("interval", "square"):
        inside = ((p >= 0.0) & (p <= 1.0)).all(axis=1)
        cell = np.minimum((p[inside] * res[0]).astype(np.intp), res[0] - 1)
    elif kind == "disk":
        inside = (p * p).sum(axis=1) <= 1.0 + _DISK_SLACK
        cell = np.clip(((p[inside] + 1.0) * (res[0] / 2.0)).astype(np.intp), 0, res[0] - 1)
    else:
        inside = np.abs(np.linalg.norm(p, axis=1) - 1.0) <= _NORM_SLACK
        n_phi, n_t = res
        phi, t = _cap_coordinates(p[inside], _frame(domain.axis))
        i_phi = np.minimum((phi * (n_phi / _TWO_PI)).astype(np.intp), n_phi - 1)
        i_t = np.minimum((t * (n_t / domain.t_max)).astype(np.intp), n_t - 1)
        flat = i_t * n_phi + i_phi
        if domain.t_max < 2.0:
            flat = np.where(t > domain.t_max, n_phi * n_t, flat)
        return flat, int((~finite).sum()), int((~inside).sum())
    flat = cell[:, 0] if kind == "interval" else cell[:, 1] * res[0] + cell[:, 0]
    return flat, int((~finite).sum()), int((~inside).sum())


def _pearson(observed, expected, min_expected):
    """Pearson's statistic after pooling cells expecting fewer than ``min_expected``.

    Cells are taken in increasing order of expected count; small ones are accumulated
    into a pooled bin until it expects at least ``min_expected`` (Mitsuba 3's rule [1]).
    A last pooled bin still short of that is merged into the previous pooled bin, or if
    there is none into the smallest regular cell, so every sample is counted and every
    bin expects at least ``min_expected`` (when the total does). The pooling depends on
    the expected counts only, never on the data.

    Returns (statistic, number of bins, number of cells pooled).
    """
    order = np.argsort(expected, kind="stable")
    obs, exp = observed[order].astype(np.float64), expected[order]
    n_small = int(np.searchsorted(exp, min_expected, side="left"))
    bins_o, bins_e = [], []
    acc_o = acc_e = 0.0
    for o, e in zip(obs[:n_small].tolist(), exp[:n_small].tolist()):
        acc_o, acc_e = acc_o + o, acc_e + e
        if acc_e >= min_expected:
            bins_o.append(acc_o)
            bins_e.append(acc_e)
            acc_o = acc_e = 0.0
    regular_o, regular_e = obs[n_small:].copy(), exp[n_small:].copy()
    if acc_e > 0.0 or acc_o > 0.0:
        if bins_e:
            bins_o[-1] += acc_o
            bins_e[-1] += acc_e
        elif len(regular_e):
            regular_o[0] += acc_o
            regular_e[0] += acc_e
        else:
            bins_o.append(acc_o)
            bins_e.append(acc_e)
    all_o = np.concatenate([regular_o, bins_o])
    all_e = np.concatenate([regular_e, bins_e])
    statistic = float(np.sum((all_o - all_e) ** 2 / all_e)) if len(all_e) else 0.0
    return statistic, len(all_e), n_small


def chi2_test(sampler, pdf, domain, *, n_samples=1_000_000, res=None, seed=0,
              alpha=0.01, min_expected=5.0):
    """Pearson chi-square test that ``sampler`` draws from the density ``pdf`` on ``domain``.

    Parameters
    ----------
    sampler : callable
        ``sampler(n, rng)`` -> ``(n, domain.dim)`` array of points (any real dtype; for the
        interval ``(n,)`` is accepted too); ``rng = numpy.random.default_rng(seed)``.
    pdf : callable
        ``pdf(points)`` -> ``(m,)`` densities at the ``(m, domain.dim)`` float64 points, in
        ``domain.measure``, 0 outside the support.
    domain : Domain
        Where the points live; it sets the binning (see the module docstring).
    n_samples : int
        Number of samples.
    res : int or (int, int), optional
        Bins per coordinate: interval 101, square 51 (x 51), disk 51 (x 51 cells on
        [-1, 1]^2), cap ``(n_phi, n_t) = (31, 31)`` (an int n means (n, n)). Odd
        resolutions are the default (no bin edge on a symmetry line); even ones work.
    seed : int, Generator or None
        Seed of the generator handed to the sampler; fixed by default, so the result is
        deterministic.
    alpha : float
        Level of the test, in (0, 1); see :func:`sidak` when running several.
    min_expected : float
        Cells expecting fewer samples are pooled.

    Returns
    -------
    Chi2Result
        ``passed`` is ``pvalue >= alpha`` and no hard failure (non-finite samples, samples
        outside the domain, or samples in a cell expecting fewer than 1e-9). A normalisation
        error of the pdf by a factor ``1 + eps`` raises the statistic by about
        ``n_samples * eps**2``; :func:`pdf_integral` checks normalisation directly.

    Raises
    ------
    ValueError
        On invalid arguments, a sampler output of the wrong shape or type, or a pdf that
        returns the wrong shape, negative or non-finite values.
    """
    if not isinstance(domain, Domain):
        raise ValueError(f"domain must be a Domain, got {domain!r}")
    n = _as_int(n_samples, "n_samples", 1)
    alpha = _as_level(alpha, "alpha")
    try:
        min_expected = float(min_expected)
    except (TypeError, ValueError):
        raise ValueError(f"min_expected must be a positive number, got {min_expected!r}") from None
    if not (math.isfinite(min_expected) and min_expected > 0.0):
        raise ValueError(f"min_expected must be a positive number, got {min_expected!r}")
    res = _resolution(domain, res)

    points = _draw(sampler, domain, n, seed)
    flat, n_nonfinite, n_outside = _bin(points, domain, res)
    if domain.kind == "cap":
        shape = (res[1], res[0])
    else:
        shape = (1, res[0]) if domain.kind == "interval" else (res[0], res[0])
    n_grid = shape[0] * shape[1]
    has_outer = domain.kind == "cap" and domain.t_max < 2.0
    counts = np.bincount(flat, minlength=n_grid + has_outer).astype(np.int64)

    def tolerance(probability):
        return np.maximum(1e-3, 1e-7 * n * probability) / n

    probability, converged = _cell_probabilities(_checked_pdf(pdf), domain, res, tolerance)
    expected = n * probability

    failures, notes = [], []
    if n_nonfinite:
        failures.append(f"{n_nonfinite} samples were not finite")
    if n_outside:
        failures.append(f"{n_outside} samples were outside the domain {domain!r}")
    impossible = expected < _ZERO_COUNT
    n_stray = int(counts[impossible].sum())
    if n_stray:
        failures.append(f"{n_stray} samples fell in cells of zero expected count "
                        f"({int((impossible & (counts > 0)).sum())} such cells)")
    statistic, n_bins, n_pooled = _pearson(counts[~impossible], expected[~impossible],
                                           min_expected)
    dof = n_bins - 1
    if n_pooled:
        notes.append(f"pooled {n_pooled} cells expecting < {min_expected:g} samples")
    if not converged.all():
        notes.append(f"expected counts of {int((~converged).sum())} cells stopped short of "
                     "the quadrature tolerance (refinement limit)")
    if dof < 1:
        pvalue = math.nan
        failures.append(f"only {n_bins} bin(s) after pooling: too few samples, or bins too "
                        "coarse for this distribution, for a test")
    elif failures:
        pvalue = 0.0
    else:
        pvalue = float(_chi2_distribution.sf(statistic, dof))
    passed = not failures and pvalue >= alpha
    if not failures and not passed:
        failures.append(f"p-value {pvalue:.4g} < alpha {alpha:.4g}")

    observed_grid = counts[:n_grid].reshape(shape)
    expected_grid = expected[:n_grid].reshape(shape)
    observed_grid.setflags(write=False)
    expected_grid.setflags(write=False)
    return Chi2Result(
        statistic=statistic, dof=dof, pvalue=pvalue, alpha=alpha, passed=passed,
        observed=observed_grid, expected=expected_grid, n_samples=n,
        message="; ".join(failures + notes),
        observed_outside=int(counts[n_grid]) if has_outer else 0,
        expected_outside=float(expected[n_grid]) if has_outer else 0.0,
        domain=domain)


# --------------------------------------------------------------------------- integrals

def pdf_integral(pdf, domain, *, rtol=1e-6, t_min=1e-30, breaks=()):
    """Integral of ``pdf`` over the whole domain, with an error estimate.

    By the adaptive cubature of the module docstring, to a relative tolerance ``rtol``:
    over [0, 1] for the interval, [0, 1]^2 for the square, the disk in polar coordinates
    (r in [0, 1], phi in [0, 2pi), Jacobian r, so the rim is no discontinuity), and for a
    cap the *whole sphere* about the domain's axis, whatever ``t_max`` (so a pdf leaking
    beyond its support shows up), with ``t = exp(v)``, ``v`` in [log t_min, log 2] and
    integrand ``pdf * t``, which resolves lobes about the axis down to widths near
    ``t_min``; the tiny cap ``t < t_min`` is added by the same rule (about
    ``2 pi t_min pdf(axis)``). The t-range is split at 1 (the hemisphere rim) and at
    ``t_max``.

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
        More places where the pdf may jump, to split the range at: x for the interval and
        both coordinates of the square (in (0, 1)), r for the disk (in (0, 1)), t for caps
        (in (t_min, 2)), e.g. the edge ``2 sin(theta/2)**2`` of a cone.

    Returns
    -------
    value, error : float
        The integral and an estimate of its absolute error (the summed discrepancies of
        the finest rules, usually an overestimate). A RuntimeWarning is issued when the
        refinement limit stopped short of ``rtol``.
    """
    if not isinstance(domain, Domain):
        raise ValueError(f"domain must be a Domain, got {domain!r}")
    rtol = _as_level(rtol, "rtol")
    t_min = float(t_min)
    if not 0.0 < t_min <= 1e-3:
        raise ValueError(f"t_min must be in (0, 1e-3], got {t_min!r}")
    try:
        cuts = sorted({float(b) for b in breaks})
    except (TypeError, ValueError):
        raise ValueError(f"breaks must be a sequence of numbers, got {breaks!r}") from None
    top = 2.0 if domain.kind == "cap" else 1.0
    bottom = t_min if domain.kind == "cap" else 0.0
    if any(not bottom < b < top for b in cuts):
        raise ValueError(f"breaks must lie in ({bottom:g}, {top:g}) for {domain!r}, got {breaks!r}")

    density = _checked_pdf(pdf)

    def tolerance(value):
        return rtol * np.abs(value)

    edges = np.array([0.0] + cuts + [1.0])
    if domain.kind == "interval":
        value, error, ok = _cubature(_plain_integrand(density), edges[:-1, None],
                                     edges[1:, None], np.zeros(len(edges) - 1, np.intp), 1,
                                     tolerance)
    elif domain.kind == "square":
        lo, hi = _grid_rectangles(edges)
        value, error, ok = _cubature(_plain_integrand(density), lo, hi,
                                     np.zeros(len(lo), np.intp), 1, tolerance)
    elif domain.kind == "disk":
        def polar(points, piece):
            r, phi = points[:, 0], points[:, 1]
            return density(np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1)) * r
        lo = np.stack([edges[:-1], np.zeros(len(edges) - 1)], axis=1)
        hi = np.stack([edges[1:], np.full(len(edges) - 1, _TWO_PI)], axis=1)
        value, error, ok = _cubature(polar, lo, hi, np.zeros(len(lo), np.intp), 1, tolerance)
    else:
        rim_and_cap = {1.0} | ({domain.t_max} if t_min < domain.t_max < 2.0 else set())
        t_cuts = sorted(set(cuts) | rim_and_cap)
        ends = [t_min] + t_cuts + [2.0]
        pieces = _CapPieces()
        pieces.linear(0.0, _TWO_PI, 0.0, t_min, 0)
        for a, b in zip(ends[:-1], ends[1:]):
            pieces.logarithmic(0.0, _TWO_PI, math.log(a), math.log(b), 0, 0.0)
        value, error, ok = pieces.integrate(density, _frame(domain.axis), 1, tolerance)
    if not ok[0]:
        warnings.warn(f"pdf_integral on {domain!r} stopped at the refinement limit with "
                      f"estimated error {error[0]:.3g} (rtol {rtol:g})", RuntimeWarning,
                      stacklevel=2)
    return float(value[0]), float(error[0])


# --------------------------------------------------------------------------- round trips

def jacobian_ratio(forward, pdf, u, *, h=1e-6):
    """``pdf(forward(u)) * |det J(u)|`` per sample: 1 wherever the pdf is the density of
    the warp, checked without any histogram.

    ``J`` is the Jacobian of ``forward`` from the unit square to the measure of its
    target, by central differences of step ``h`` in float64: for planar points (``(n,
    2)`` results) the determinant of the 2 x 2 matrix, for directions (``(n, 3)``) the
    area element ``|dw/du0 x dw/du1|`` per unit solid angle.  Pick u at least ``h`` away
    from the edges of [0, 1]^2 and from places where the map is not differentiable (the
    concentric map's diagonals); the truncation error is O(h^2).
    """
    u = np.asarray(u, dtype=np.float64)
    if u.ndim != 2 or u.shape[1] != 2:
        raise ValueError(f"u must have shape (n, 2), got {u.shape}")
    if not (np.all(u - h >= 0) and np.all(u + h <= 1)):
        raise ValueError("u must lie at least h inside [0, 1]^2")
    e0, e1 = np.array([h, 0.0]), np.array([0.0, h])
    d0 = (np.asarray(forward(u + e0), np.float64) - np.asarray(forward(u - e0), np.float64)) / (2 * h)
    d1 = (np.asarray(forward(u + e1), np.float64) - np.asarray(forward(u - e1), np.float64)) / (2 * h)
    if d0.shape[1] == 2:
        det = np.abs(d0[:, 0] * d1[:, 1] - d0[:, 1] * d1[:, 0])
    elif d0.shape[1] == 3:
        det = np.linalg.norm(np.cross(d0, d1), axis=1)
    else:
        raise ValueError(f"forward must return (n, 2) or (n, 3) points, got {d0.shape}")
    return np.asarray(pdf(np.asarray(forward(u), np.float64)), np.float64) * det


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
    periodic = [_as_int(k, "periodic index", -d) for k in periodic]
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


# --------------------------------------------------------------------------- picture

def plot_chi2(result, path):
    """Save a picture of a :class:`Chi2Result` to ``path``.

    Three panels side by side: observed counts, expected counts, and the standardised
    difference ``(observed - expected) / sqrt(expected)`` (cells expecting nothing but
    holding samples in a highlight colour). Needs matplotlib, imported here only; no
    pyplot state is touched.
    """
    try:
        from matplotlib import colormaps
        from matplotlib.figure import Figure
    except ImportError as exc:
        raise ImportError("plot_chi2 needs matplotlib (pip install matplotlib)") from exc
    observed = np.asarray(result.observed, dtype=np.float64)
    expected = np.asarray(result.expected, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        residual = np.where(expected > 0.0, (observed - expected) / np.sqrt(expected),
                            np.where(observed > 0.0, np.nan, 0.0))
    domain = result.domain
    if domain is not None and domain.kind == "cap":
        extent, labels = (0.0, _TWO_PI, 0.0, domain.t_max), ("phi", "t = 1 - cos(theta)")
    elif domain is not None and domain.kind == "disk":
        extent, labels = (-1.0, 1.0, -1.0, 1.0), ("x", "y")
    else:
        extent, labels = (0.0, 1.0, 0.0, 1.0), ("x", "y")
    fig = Figure(figsize=(15.0, 4.6), layout="constrained")
    axes = fig.subplots(1, 3)
    finite = np.isfinite(residual)
    limit = max(float(np.abs(residual[finite]).max()) if finite.any() else 1.0, 1e-12)
    top = max(float(observed.max()), float(expected.max()), 1.0)
    panels = [("observed", observed, "viridis", (0.0, top)),  # one scale for both counts
              ("expected", expected, "viridis", (0.0, top)),
              ("(obs - exp) / sqrt(exp)", residual,
               colormaps["RdBu_r"].with_extremes(bad="lime"), (-limit, limit))]
    for ax, (title, table, cmap, (low, high)) in zip(axes, panels):
        ax.set_title(title)
        ax.set_xlabel(labels[0])
        if table.shape[0] == 1:
            edges = np.linspace(0.0, 1.0, table.shape[1] + 1)
            centres = (edges[:-1] + edges[1:]) / 2.0
            ax.stairs(np.nan_to_num(table[0]), edges, color="tab:blue")
            ax.axhline(0.0, color="grey", linewidth=0.8)
            ax.set_ylim(1.05 * low, 1.05 * high)
            stray = np.isnan(table[0])
            ax.plot(centres[stray], np.zeros(int(stray.sum())), "o", color="lime")
            continue
        ax.set_ylabel(labels[1])
        image = ax.imshow(table, origin="lower", extent=extent, aspect="auto", cmap=cmap,
                          interpolation="nearest", vmin=low, vmax=high)
        fig.colorbar(image, ax=ax)
    lines = str(result).splitlines()
    fig.suptitle("\n".join(lines[:2] if "beyond t_max" in str(result) else lines[:1]))
    fig.savefig(path, dpi=100)
