"""Adaptive cubature over batches of rectangles, and the checked pdf it integrates.

The method (tensor Gauss-Lobatto rule, error from the rule on halves, bisection of the
worst rectangles, all integrals advanced together) is described in the package
docstring, section "Adaptive cubature".  The limits below are module globals read at
each call, so a test may lower them.
"""
from __future__ import annotations

import numpy as np

_RULE_ORDER = 7  # points per coordinate of the Gauss-Lobatto rule
_END_INSET = 1e-9  # its end nodes sit this fraction of the width inside the rectangle
_ERROR_SAFETY = 3.0  # error estimate = this times |rule - rule on halves| (see _cubature)
_MAX_DEPTH = 40  # bisections of one rectangle (each halves one coordinate)
_MAX_EVALS = 30_000_000  # pdf evaluations spent on refinement before it stops
_CHUNK_POINTS = 1 << 20  # at most this many points in one pdf call


def checked_pdf(pdf, dim, outside=None, where=None):
    """``pdf`` wrapped to check the shape and values of what it returns.

    ``dim`` is the dimension of a point (for ``dim == 1`` an ``(m, 1)`` result, as a
    ufunc-like 1-D pdf returns for ``(m, 1)`` points, is accepted and flattened).
    ``outside(points)``, if given, marks the points that lie outside the domain tested
    (``where`` names it), so that an error about negative values can say how many of
    them the pdf returned there.
    """
    def density(points):
        values = np.asarray(pdf(points))
        if dim == 1 and values.shape == (len(points), 1):
            values = values[:, 0]
        if values.shape != (len(points),):
            raise ValueError(f"pdf returned an array of shape {values.shape} for "
                             f"{len(points)} points; expected shape ({len(points)},)")
        if values.dtype.kind not in "fiub":
            raise ValueError(f"pdf returned an array of dtype {values.dtype}; expected "
                             "real numbers")
        values = values.astype(np.float64, copy=False)
        bad = ~np.isfinite(values) | (values < 0.0)
        if bad.any():
            first = int(np.argmax(bad))
            detail = ""
            if outside is not None:
                n_out = int(np.count_nonzero(outside(points[bad])))
                detail = (f" ({n_out} of them at points outside {where}, which the test "
                          "probes too: its integrals reach beyond the domain to catch mass "
                          "leaking out of it)")
            raise ValueError(
                f"pdf returned {int(bad.sum())} negative or non-finite values{detail}, "
                f"e.g. {values[first]!r} at {points[first].tolist()}; a pdf must be finite "
                "and >= 0 everywhere, and 0 outside its support")
        return values
    return density


def lobatto(order):
    """Gauss-Lobatto nodes and weights on [0, 1], the end nodes pulled in by _END_INSET."""
    legendre = np.polynomial.legendre
    top = np.zeros(order)
    top[-1] = 1.0  # P_{order-1}
    roots = np.sort(np.concatenate([[-1.0, 1.0], legendre.legroots(legendre.legder(top))]))
    weights = 2.0 / (order * (order - 1) * legendre.legval(roots, top) ** 2)
    nodes = (roots + 1.0) / 2.0
    nodes[0], nodes[-1] = _END_INSET, 1.0 - _END_INSET
    return nodes, weights / 2.0


class Rule:
    """Tensor Gauss-Lobatto rule applied to batches of rectangles, counting evaluations."""

    def __init__(self, integrand, dim, order=None):
        x, w = lobatto(_RULE_ORDER if order is None else order)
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


def cubature(integrand, lo, hi, owner, n_owner, tolerance, order=None):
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

    ``order`` (default _RULE_ORDER) is the number of Lobatto points per coordinate; the
    bin-edge search uses a cheaper 5-point rule, its masses needing only ~1e-3.
    """
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    owner = np.asarray(owner, dtype=np.intp)
    rule = Rule(integrand, lo.shape[1], order)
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


