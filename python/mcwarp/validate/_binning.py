"""Cells of the chi-square test: uniform or adapted to the pdf, and the samples in them.

A grid has ``n_rows`` rows in the domain's row coordinate (one row for the interval) and
in each row ``n_cols`` columns in the column coordinate, with edges of their own per row
(see :mod:`._domains` for the coordinates); caps smaller than the sphere have one more
cell beyond ``t_max``.  The adaptive grid puts the row edges at the quantiles of the
pdf's row marginal and, in each row, the column edges at the quantiles of the pdf's
distribution across that row, both computed by the cubature on fine grids (package
docstring, "Adaptive binning").
"""
from __future__ import annotations

import math

import numpy as np

from ._args import as_int
from ._domains import HALF_PI, T_MIN, cell_pieces, outer_cap_pieces

DEFAULT_RES = {"interval": 101, "square": 51, "box": 51, "disk": 51, "triangle": 51,
               "cap": (31, 31)}
COORDINATES = {"interval": ("x",), "square": ("x", "y"), "box": ("x", "y"),
               "disk": ("x", "y"), "triangle": ("b0", "b1"), "cap": ("phi", "t")}

_SNAP = 1.5  # equal bins are kept when none holds more than this times an equal share
# fine grids of the rows (one 1-D distribution) and of each row's columns (many):
# (equal cells in the fine parameter, sample quantiles per bin, refinement until each
# fine cell holds at most 1 / (share * n_bins) of its distribution's mass)
_ROW_GRID = {"base": 64, "base_log_t": 128, "samples": 6, "share": 4}
_COL_GRID = {"base": 8, "base_log_t": 8, "samples": 2, "share": 2}
_EDGE_ORDER = 5  # Lobatto points per coordinate of the cubature of fine cells
_SAMPLE_CAP = 1 << 17  # quantiles from at most this many samples (evenly strided)
_MAX_SPLIT = 16  # a fine cell is split into at most this many parts per round
_ROUNDS = 12  # refinement rounds of a fine grid
_SUPPORT_ROUNDS = 6  # rounds locating the ends of the pdf's support (by eighths)
_WARN_SHARE = 0.10  # warn when one bin holds more than this share of the mass ...
_WARN_FACTOR = 3.0  # ... and more than this times its equal share


def _edge_tolerance(value):
    return np.maximum(1e-3 * np.abs(value), 1e-9)


def resolution(domain, res):
    """Bins per coordinate: (n,) for the interval, (n_cols, n_rows) otherwise."""
    if res is None:
        res = DEFAULT_RES[domain.kind]
    if domain.kind == "interval":
        if np.ndim(res) != 0:
            raise ValueError(f"res for an interval must be an int, got {res!r}")
        return (as_int(res, "res", 1),)
    if np.ndim(res) == 0:
        res = (res, res)
    names = COORDINATES[domain.kind]
    if len(res) != 2:
        raise ValueError(f"res for a {domain.kind} must be an int or a pair "
                         f"(n_{names[0]}, n_{names[1]}), got {res!r}")
    return (as_int(res[0], f"res[0] (n_{names[0]})", 1),
            as_int(res[1], f"res[1] (n_{names[1]})", 1))


class Grid:
    """Edges of the cells: ``row_edges`` (n_rows + 1,) or None (interval) and
    ``col_edges`` (n_rows, n_cols + 1); ``scales`` the (x0, c) of the tan substitution
    per coordinate; ``bins`` "adaptive" or "uniform"."""

    def __init__(self, domain, row_edges, col_edges, scales, bins):
        self.domain = domain
        self.row_edges = None if row_edges is None else np.asarray(row_edges, dtype=np.float64)
        self.col_edges = np.atleast_2d(np.asarray(col_edges, dtype=np.float64))
        self.scales = scales
        self.bins = bins
        self.n_rows, n = self.col_edges.shape
        self.n_cols = n - 1
        self.shape = (self.n_rows, self.n_cols)
        self.n_grid = self.n_rows * self.n_cols
        self.has_outer = domain.kind == "cap" and domain.t_max < 2.0
        self.shared_columns = bool((self.col_edges == self.col_edges[0]).all())
        for e in (self.col_edges,) + (() if row_edges is None else (self.row_edges,)):
            e.setflags(write=False)

    @property
    def edges(self):
        """(x edges,) for the interval, (row edges, column edges) otherwise."""
        if self.row_edges is None:
            return (self.col_edges[0],)
        return (self.row_edges, self.col_edges)


# ------------------------------------------------------------------------- parameters

class _Map:
    """Fine parameter p of a coordinate: ``lin`` (p = x), ``log`` (caps' t: p = log t,
    the start of the range standing for t = 0) or ``tan`` (x = x0 + c tan p)."""

    def __init__(self, kind, x0=0.0, c=1.0):
        self.kind, self.x0, self.c = kind, float(x0), float(c)

    def p(self, x):
        x = np.asarray(x, dtype=np.float64)
        if self.kind == "lin":
            return x.copy()
        if self.kind == "log":
            with np.errstate(divide="ignore"):
                return np.log(np.maximum(x, T_MIN))
        with np.errstate(invalid="ignore"):
            return np.arctan((x - self.x0) / self.c)

    def x(self, p):
        p = np.asarray(p, dtype=np.float64)
        if self.kind == "lin":
            return p.copy()
        if self.kind == "log":
            return np.where(p <= math.log(T_MIN), 0.0, np.exp(p))
        x = self.x0 + self.c * np.tan(p)
        return np.where(p >= HALF_PI, np.inf, np.where(p <= -HALF_PI, -np.inf, x))

    def uniform_edges(self, lo, hi, n):
        """Edges of n equal bins of [lo, hi]: equal in x when finite, else equal in p."""
        lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
        finite = np.isfinite(lo) & np.isfinite(hi)
        with np.errstate(invalid="ignore"):
            edges = np.linspace(np.where(finite, lo, 0.0), np.where(finite, hi, 1.0), n + 1,
                                axis=-1)
        if not finite.all():
            angular = self.x(np.linspace(self.p(lo), self.p(hi), n + 1, axis=-1))
            edges = np.where(finite[..., None], edges, angular)
        edges[..., 0], edges[..., -1] = lo, hi
        return edges


def _scale_of(values, lo, hi):
    """Centre and scale of the tan substitution of a coordinate: the samples' median and
    half inter-quartile range (they only place the integration grid)."""
    values = values[np.isfinite(values)] if values is not None else np.empty(0)
    if len(values) > _SAMPLE_CAP:
        values = values[::-(-len(values) // _SAMPLE_CAP)]
    if len(values):
        q25, x0, q75 = np.quantile(values, [0.25, 0.5, 0.75])
        c = (q75 - q25) / 2.0
        if not (math.isfinite(c) and c > 0.0):
            c = (values.max() - values.min()) / 2.0
    else:
        x0, c = 0.0, 1.0
    x0 = float(np.clip(x0, lo, hi)) if math.isfinite(np.clip(x0, lo, hi)) else 0.0
    if not (math.isfinite(c) and c > 0.0):
        c = max(abs(x0), 1.0)
    return x0, float(c)


def _maps(domain, col, row, adaptive):
    """Fine-parameter maps and tan scales of the column and row coordinates."""
    kind = domain.kind
    if kind == "cap":
        return (_Map("lin"), _Map("log")), ((0.0, 1.0), (0.0, 1.0))
    if kind in ("disk", "triangle"):
        return (_Map("lin"), _Map("lin")), ((0.0, 1.0), (0.0, 1.0))
    maps, scales = [], []
    for k, values in enumerate((col, row)[:domain.dim]):
        lo, hi = domain.lo[k], domain.hi[k]
        if adaptive:
            x0, c = _scale_of(values, lo, hi)
        else:  # uniform bins: unit scale about the finite end, or 0 on the line
            x0 = lo if math.isfinite(lo) else (hi if math.isfinite(hi) else 0.0)
            c = 1.0
        maps.append(_Map("tan", x0, c))
        scales.append((x0, c))
    return tuple(maps), tuple(scales)


# ------------------------------------------------------------------------- grids

def uniform_grid(domain, res):
    """Equal bins: in x for intervals and boxes (equal in the angle of x = x0 + tan p on
    unbounded coordinates), the [-1, 1]^2 grid for the disk, the [0, 1]^2 grid for the
    triangle, and equal-area (phi, t) rectangles for caps."""
    maps, scales = _maps(domain, None, None, adaptive=False)
    cols = maps[0].uniform_edges(*domain._column_range(), res[0])
    if domain.kind == "interval":
        return Grid(domain, None, cols[None, :], scales, "uniform")
    n_rows = res[1]
    rows = maps[1].uniform_edges(*domain._row_range(), n_rows)
    return Grid(domain, rows, np.repeat(cols[None, :], n_rows, axis=0), scales, "uniform")


def adaptive_grid(domain, res, density, col, row, tolerance):
    """Edges at the pdf's quantiles (see the module docstring); ``col``, ``row`` are the
    coordinates of the samples inside the domain, used only to place the fine grids.

    Rows of equal columns are integrated at the final ``tolerance`` while they are
    checked, and their cell probabilities kept in ``grid.known``."""
    if domain.kind == "cap" and domain.t_max < 2.0:
        keep = row <= domain.t_max
        if not keep.all():
            col, row = col[keep], row[keep]
    maps, scales = _maps(domain, col, row, adaptive=True)
    if domain.kind == "interval":
        lo, hi = domain._column_range()

        def mass(problem, a, b, tol=_edge_tolerance):
            pieces = cell_pieces(domain, a, b, None, None, np.arange(len(a)), scales)
            value, _, ok = pieces.integrate(domain, density, len(a), tol, _EDGE_ORDER)
            return value, ok
        edges, _ = _find_edges(mass, res[0], np.array([lo]), np.array([hi]), maps[0],
                               lambda i: col, two_stage=False, spec=_ROW_GRID)
        return Grid(domain, None, edges, scales, "adaptive")

    n_cols, n_rows = res
    row_lo, row_hi = domain._row_range()
    special = [1.0] if domain.kind == "cap" and domain.t_max > 1.0 else []

    # A fine row cell spans the whole column range: split it where the samples are, so
    # that a density narrow in the column coordinate is not missed between the nodes.
    splits = _sample_splits(col)

    def row_mass(problem, a, b, tol=_edge_tolerance):
        ext_lo, ext_hi = domain._column_extent(a, b)
        cuts = np.concatenate([ext_lo[:, None],
                               np.clip(splits[None, :], ext_lo[:, None], ext_hi[:, None]),
                               ext_hi[:, None]], axis=1)
        seg_lo, seg_hi = cuts[:, :-1], cuts[:, 1:]
        keep = seg_hi > seg_lo
        owner = np.broadcast_to(np.arange(len(a))[:, None], keep.shape)[keep]
        pieces = cell_pieces(domain, seg_lo[keep], seg_hi[keep], a[owner], b[owner], owner,
                             scales)
        value, _, ok = pieces.integrate(domain, density, len(a), tol, _EDGE_ORDER)
        return value, ok
    rows, _ = _find_edges(row_mass, n_rows, np.array([row_lo]), np.array([row_hi]), maps[1],
                          lambda i: row, two_stage=True, special=special, spec=_ROW_GRID)
    rows = rows[0]

    r_lo, r_hi = rows[:-1], rows[1:]
    ext_lo, ext_hi = domain._column_extent(r_lo, r_hi)
    groups = []

    def samples_of_row(j):
        if not groups:  # sort the samples by row once, when a row first needs them
            which = _locate(rows, row).astype(np.int16 if n_rows < 32767 else np.intp)
            order = np.argsort(which, kind="stable")
            groups.append((order, np.searchsorted(which[order], np.arange(n_rows + 1))))
        order, bounds = groups[0]
        return col[order[bounds[j]:bounds[j + 1]]]

    def col_mass(problem, a, b, tol=_edge_tolerance):
        pieces = cell_pieces(domain, a, b, r_lo[problem], r_hi[problem], np.arange(len(a)),
                             scales)
        value, _, ok = pieces.integrate(domain, density, len(a), tol,
                                        _EDGE_ORDER if tol is _edge_tolerance else None)
        return value, ok
    cols, known = _find_edges(col_mass, n_cols, ext_lo, ext_hi, maps[0], samples_of_row,
                              two_stage=True, periodic=domain.kind == "cap",
                              stage_tolerance=tolerance, spec=_COL_GRID)
    grid = Grid(domain, rows, cols, scales, "adaptive")
    grid.known = known
    return grid


def _sample_splits(values, count=4):
    """The ``count - 1`` inner quantiles of (at most _SAMPLE_CAP of) the samples' values."""
    if len(values) < 10 * count:
        return np.empty(0)
    if len(values) > _SAMPLE_CAP:
        values = values[::-(-len(values) // _SAMPLE_CAP)]
    return np.unique(np.quantile(values, np.arange(1, count) / count))


def _find_edges(mass, n, lo, hi, pmap, samples, *, two_stage, spec, periodic=False,
                special=(), stage_tolerance=None):
    """Edges (P, n + 1) of n bins for each of P 1-D distributions on ``[lo, hi]``, and
    the masses of the problems whose equal bins were kept in a first stage.

    ``mass(problem, a, b[, tolerance])`` integrates the pdf over the fine cells ``[a, b]``
    of the given problems, returning (values, converged); ``samples(i)`` gives the sample
    coordinates of problem i.

    Equal bins are kept where none holds more than _SNAP equal shares (finite ranges
    only); with ``two_stage`` they are integrated and checked first (to
    ``stage_tolerance``), and ``known`` is (problems, masses (k, n), converged (k, n))
    of those kept, else None. Otherwise the edges are the quantiles of a fine grid
    (``spec``: equal cells in the fine parameter, the equal bins' edges, sample
    quantiles, ``special`` points), refined until every fine cell holds at most
    1/(share n) of the problem's mass, the quantile interpolated linearly in the fine
    parameter within its fine cell. Zero-mass ends of the support (not on periodic
    coordinates) get a bin of their own, their edge located by splitting the fine cell
    at the end of the support into eighths, _SUPPORT_ROUNDS times.
    """
    n_problems = len(lo)
    finite = np.isfinite(lo) & np.isfinite(hi)
    uniform = pmap.uniform_edges(lo, hi, n)
    edges = uniform.copy()
    todo = np.arange(n_problems)
    known = None
    if two_stage and finite.any():
        rows = np.flatnonzero(finite)
        a, b = uniform[rows, :-1].ravel(), uniform[rows, 1:].ravel()
        m, ok = mass(np.repeat(rows, n), a, b, stage_tolerance or _edge_tolerance)
        m, ok = m.reshape(len(rows), n), ok.reshape(len(rows), n)
        total = m.sum(axis=1)
        snapped = (total <= 0.0) | (m.max(axis=1) <= _SNAP * total / n)
        todo = np.setdiff1d(todo, rows[snapped])
        known = (rows[snapped], m[snapped], ok[snapped])
    if not len(todo):
        return edges, known

    # fine grids, in the fine parameter
    p_lo, p_hi = pmap.p(lo), pmap.p(hi)
    cell_lo, cell_hi, owner = [], [], []
    for i in todo:
        base = spec["base_log_t"] if pmap.kind == "log" else spec["base"]
        pts = [np.linspace(p_lo[i], p_hi[i], base + 1), pmap.p(uniform[i])]
        values = samples(i)
        if len(values) >= 10:
            if len(values) > _SAMPLE_CAP:
                values = values[::-(-len(values) // _SAMPLE_CAP)]
            probs = np.arange(1, spec["samples"] * n) / (spec["samples"] * n)
            pts.append(pmap.p(np.quantile(values, probs)))
        if len(special):
            pts.append(pmap.p(np.asarray(special, dtype=np.float64)))
        grid = np.unique(np.clip(np.concatenate(pts), p_lo[i], p_hi[i]))
        grid[0], grid[-1] = p_lo[i], p_hi[i]
        cell_lo.append(grid[:-1])
        cell_hi.append(grid[1:])
        owner.append(np.full(len(grid) - 1, i))
    cell_lo, cell_hi, owner = (np.concatenate(x) for x in (cell_lo, cell_hi, owner))

    def to_x(p, which):
        return np.clip(pmap.x(p), lo[which], hi[which])
    m = mass(owner, to_x(cell_lo, owner), to_x(cell_hi, owner))[0]

    for round_ in range(_ROUNDS):
        total = np.bincount(owner, m, n_problems)
        target = total / (spec["share"] * n)
        width_ok = (cell_hi - cell_lo) > 64 * np.finfo(float).eps * np.maximum(
            np.maximum(np.abs(cell_lo), np.abs(cell_hi)), 1e-300)
        split = np.zeros(len(m), dtype=np.intp)
        big = (m > target[owner]) & width_ok
        with np.errstate(divide="ignore", invalid="ignore"):
            parts = np.ceil(m / np.where(target[owner] > 0, target[owner], 1.0))
        split[big] = np.clip(parts[big], 2, _MAX_SPLIT).astype(np.intp)
        if not periodic and round_ < _SUPPORT_ROUNDS:
            for end in _support_ends(m, owner):
                if width_ok[end] and split[end] == 0:
                    split[end] = 8
        if not split.any():
            break
        chosen = np.flatnonzero(split)
        k = split[chosen]
        start = np.repeat(cell_lo[chosen], k)
        step = np.repeat((cell_hi[chosen] - cell_lo[chosen]) / k, k)
        index = np.arange(k.sum()) - np.repeat(np.cumsum(k) - k, k)
        new_lo = start + index * step
        new_hi = np.where(index == np.repeat(k, k) - 1, np.repeat(cell_hi[chosen], k),
                          start + (index + 1) * step)
        new_owner = np.repeat(owner[chosen], k)
        new_m = mass(new_owner, to_x(new_lo, new_owner), to_x(new_hi, new_owner))[0]
        keep = split == 0
        cell_lo = np.concatenate([cell_lo[keep], new_lo])
        cell_hi = np.concatenate([cell_hi[keep], new_hi])
        owner = np.concatenate([owner[keep], new_owner])
        m = np.concatenate([m[keep], new_m])
        order = np.lexsort((cell_lo, owner))
        cell_lo, cell_hi, owner, m = cell_lo[order], cell_hi[order], owner[order], m[order]

    starts = np.searchsorted(owner, np.arange(n_problems + 1))
    for i in todo:
        s = slice(starts[i], starts[i + 1])
        edges[i] = _quantiles(m[s], cell_lo[s], cell_hi[s], n, pmap, lo[i], hi[i],
                              uniform[i], finite[i], periodic)
    return edges, known


def _support_ends(m, owner):
    """Indices of fine cells at the ends of each problem's support that border zero-mass
    cells (ordered by owner, then position)."""
    ends = []
    if not len(m):
        return ends
    starts = np.flatnonzero(np.r_[True, owner[1:] != owner[:-1]])
    stops = np.r_[starts[1:], len(m)]
    for a, b in zip(starts, stops):
        nz = np.flatnonzero(m[a:b] > 0.0)
        if not len(nz):
            continue
        if nz[0] > 0:
            ends.append(a + nz[0])
        if nz[-1] < b - a - 1:
            ends.append(a + nz[-1])
    return ends


def _quantiles(m, c_lo, c_hi, n, pmap, lo, hi, uniform, finite, periodic):
    """Bin edges of one problem from its fine cells (masses ``m``, parameter ranges)."""
    total = float(m.sum())
    if not total > 0.0:
        return uniform
    if finite:  # equal bins when they are even enough
        cum = np.concatenate([[0.0], np.cumsum(m)])
        at = np.searchsorted(np.concatenate([c_lo, c_hi[-1:]]), pmap.p(uniform))
        at = np.clip(at, 0, len(m))
        shares = np.diff(cum[at])
        if shares.max() <= _SNAP * total / n:
            return uniform
    nz = np.flatnonzero(m > 0.0)
    margin_lo = not periodic and n >= 3 and nz[0] > 0
    margin_hi = not periodic and n - margin_lo >= 3 and nz[-1] < len(m) - 1
    if margin_lo:
        m, c_lo, c_hi = m[nz[0]:], c_lo[nz[0]:], c_hi[nz[0]:]
        nz = nz - nz[0]
    if margin_hi:
        m, c_lo, c_hi = m[:nz[-1] + 1], c_lo[:nz[-1] + 1], c_hi[:nz[-1] + 1]
    n_q = n - margin_lo - margin_hi
    cum = np.cumsum(m)
    targets = total * np.arange(1, n_q) / n_q
    idx = np.clip(np.searchsorted(cum, targets, side="left"), 0, len(m) - 1)
    before = cum[idx] - m[idx]
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = np.clip(np.where(m[idx] > 0, (targets - before) / m[idx], 0.0), 0.0, 1.0)
    inner = pmap.x(c_lo[idx] + frac * (c_hi[idx] - c_lo[idx]))
    parts = [[lo]]
    if margin_lo:
        parts.append(pmap.x(c_lo[:1]))
    parts.append(inner)
    if margin_hi:
        parts.append(pmap.x(c_hi[-1:]))
    parts.append([hi])
    edges = np.concatenate([np.asarray(p, dtype=np.float64) for p in parts])
    edges = np.clip(np.maximum.accumulate(edges), lo, hi)
    edges[0], edges[-1] = lo, hi
    return edges


# ------------------------------------------------------------------------- samples

def _equal_rows(edges):
    """Mask of the rows of ``edges`` (r, n + 1) that are (nearly) equal bins."""
    lo, hi = edges[:, :1], edges[:, -1:]
    n = edges.shape[1] - 1
    with np.errstate(invalid="ignore"):
        spacing = (hi - lo) / n
        even = np.abs(edges - (lo + spacing * np.arange(n + 1))).max(axis=1) < 0.25 * spacing[:, 0]
    return np.isfinite(lo[:, 0]) & np.isfinite(hi[:, 0]) & (spacing[:, 0] > 0) & even


def _locate_arithmetic(edges, which, x):
    """Bin of each x in the (nearly) equal bins ``edges[which]``, checked against them."""
    n = edges.shape[1] - 1
    flat = edges.ravel()
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = n / (edges[:, -1] - edges[:, 0])
    index = ((x - edges[:, 0].take(which)) * scale.take(which)).astype(np.intp)
    np.clip(index, 0, n - 1, out=index)
    base = which * (n + 1)
    index -= x < flat.take(base + index)
    index += x >= flat.take(base + index + 1)
    return np.clip(index, 0, n - 1, out=index)


def _locate(edges, x):
    """Bin index of each x among ``edges`` (bins [e_i, e_i+1), values beyond the ends in
    the end bins): arithmetic for (nearly) equal bins, checked against the edges (one step
    either way suffices), else a binary search."""
    n = len(edges) - 1
    if n > 1 and _equal_rows(edges[None, :])[0]:
        index = ((x - edges[0]) * (n / (edges[-1] - edges[0]))).astype(np.intp)
        np.clip(index, 0, n - 1, out=index)
        index -= x < edges.take(index)
        index += x >= edges.take(index + 1)
        return np.clip(index, 0, n - 1, out=index)
    index = np.searchsorted(edges, x, side="right")
    index -= 1
    return np.clip(index, 0, n - 1, out=index)


def assign(grid, col, row):
    """Flat cell index of each sample (caps: beyond t_max is the cell n_grid)."""
    domain = grid.domain
    if grid.row_edges is None:
        which = np.zeros(len(col), dtype=np.intp)
    else:
        which = _locate(grid.row_edges, row)
    if grid.shared_columns:
        index = _locate(grid.col_edges[0], col)
    else:
        index = np.empty(len(col), dtype=np.intp)
        equal = _equal_rows(grid.col_edges) if grid.n_cols > 1 else np.zeros(grid.n_rows, bool)
        easy = equal[which]
        index[easy] = _locate_arithmetic(grid.col_edges, which[easy], col[easy])
        rest = np.flatnonzero(~easy)
        if len(rest):
            rows = which[rest]
            order = np.argsort(rows.astype(np.int16 if grid.n_rows < 32767 else np.intp),
                               kind="stable")
            bounds = np.searchsorted(rows[order], np.arange(grid.n_rows + 1))
            for j in np.flatnonzero(~equal):
                part = rest[order[bounds[j]:bounds[j + 1]]]
                index[part] = _locate(grid.col_edges[j], col[part])
    flat = which * grid.n_cols + index
    if grid.has_outer:
        flat = np.where(row > domain.t_max, grid.n_grid, flat)
    return flat


# ------------------------------------------------------------------------- expected counts

def cell_probabilities(grid, density, tolerance):
    """Probabilities of the cells (flat; for caps the outer cell last) and convergence."""
    domain = grid.domain
    n_grid = grid.n_grid
    todo = np.ones(grid.shape, dtype=bool)
    value = np.zeros(n_grid + grid.has_outer)
    ok = np.ones(n_grid + grid.has_outer, dtype=bool)
    known = getattr(grid, "known", None)
    if known is not None and len(known[0]):
        rows, masses, converged = known
        todo[rows] = False
        value[:n_grid].reshape(grid.shape)[rows] = masses
        ok[:n_grid].reshape(grid.shape)[rows] = converged
    todo = todo.ravel()
    cells = np.flatnonzero(todo)
    j, i = np.divmod(cells, grid.n_cols)
    col_lo, col_hi = grid.col_edges[j, i], grid.col_edges[j, i + 1]
    owner = np.arange(len(cells))
    if grid.row_edges is None:
        pieces = cell_pieces(domain, col_lo, col_hi, None, None, owner, grid.scales)
    else:
        pieces = cell_pieces(domain, col_lo, col_hi, grid.row_edges[j], grid.row_edges[j + 1],
                             owner, grid.scales)
    if grid.has_outer:
        outer_cap_pieces(domain, pieces, len(cells))
    v, _, o = pieces.integrate(domain, density, len(cells) + grid.has_outer, tolerance)
    value[cells], ok[cells] = v[:len(cells)], o[:len(cells)]
    if grid.has_outer:
        value[n_grid], ok[n_grid] = v[-1], o[-1]
    return value, ok


def concentration(grid, probability):
    """A warning text when one cell, row or column holds too much of the mass, else None."""
    total = float(probability.sum())
    if not total > 0.0:
        return None
    cells = probability[:grid.n_grid].reshape(grid.shape) / total
    names = COORDINATES[grid.domain.kind]
    worst = []  # (excess, share, description)

    def consider(shares, n, describe):
        if n <= 1:
            return
        k = int(np.argmax(shares))
        share = float(shares[k])
        limit = max(_WARN_SHARE, _WARN_FACTOR / n)
        if share > limit:
            worst.append((share / limit, share, describe(k)))

    def span(edges, k):
        return f"[{edges[k]:.4g}, {edges[k + 1]:.4g}]"

    if grid.row_edges is not None:
        def cell(k):
            j, i = divmod(k, grid.n_cols)
            return (f"the cell {names[0]} in {span(grid.col_edges[j], i)}, {names[1]} in "
                    f"{span(grid.row_edges, j)}")
        consider(cells.ravel(), cells.size, cell)
        consider(cells.sum(axis=1), grid.n_rows,
                 lambda k: f"the row of cells {names[1]} in {span(grid.row_edges, k)}")
        if grid.shared_columns:
            consider(cells.sum(axis=0), grid.n_cols,
                     lambda k: f"the column of cells {names[0]} in "
                               f"{span(grid.col_edges[0], k)}")
    else:
        consider(cells.ravel(), cells.size,
                 lambda k: f"the bin {names[0]} in {span(grid.col_edges[0], k)}")
    if not worst:
        return None
    _, share, where = max(worst)
    if grid.bins == "uniform":
        return (f"{where} holds {100 * share:.3g} % of the pdf's mass on {grid.domain!r}: "
                "the uniform bins do not resolve this distribution and the test loses "
                "power; use bins='adaptive' (the default), which sizes the cells from the pdf")
    return (f"{where} holds {100 * share:.3g} % of the pdf's mass on {grid.domain!r} even "
            "with adaptive bins: the mass is concentrated beyond their resolution (a spike "
            "or point mass?), and the test loses power there")
