"""Domains: where a sampler's points live, in which measure, and how cells of them are
integrated.

Every domain is described by one or two *bin coordinates*, a column coordinate and (in
2-D) a row coordinate, in which the chi-square cells are rectangles:

=========================  ==================  ====================  ====================
domain                     column              row                   measure element
=========================  ==================  ====================  ====================
interval [a, b]            x                   (one row)             dx
box [lo, hi]               x                   y                     dx dy
disk                       x                   y                     dx dy (clipped)
triangle                   b0                  b1                    dA = 2 area db0 db1
cap about an axis          phi in [0, 2 pi)    t = 1 - cos(theta)    d(omega) = dphi dt
=========================  ==================  ====================  ====================

A cell is integrated as a set of *pieces*: rectangles in a parameter space where the
integrand is smooth, with per coordinate a substitution (``lin`` x = p; ``exp``
x = a + exp(p), which resolves a lobe at the start a of a range; ``tan``
x = a + c tan(p), which maps an infinite range onto a finite one) and, for the disk and
the triangle, the row coordinate spanning the cell's part inside the domain
(y = y_lo(x) + s (y_hi(x) - y_lo(x)), s in [0, 1]).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._cubature import cubature

TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
T_MIN = 1e-30  # start of the logarithmic t-range of cap cells about the axis
_T_BELOW_ANTIPODE = float(np.nextafter(2.0, 0.0))  # largest t at which the pdf is evaluated
_DISK_SLACK = 1e-6  # disk samples may have x^2 + y^2 <= 1 + _DISK_SLACK
_TRIANGLE_SLACK = 1e-6  # barycentric coordinates may be off by this much
_PLANE_SLACK = 1e-6  # points of a triangle in R^3: distance to its plane / its longest edge
_NORM_SLACK = 1e-4  # directions may have | |w| - 1 | <= _NORM_SLACK

LIN, EXP, TAN = 0, 1, 2  # substitutions of a piece's coordinate (module docstring)

_KINDS = {"interval": "length", "square": "area", "box": "area", "disk": "area",
          "triangle": "area", "cap": "solid angle"}


def _bounds(values, n, name):
    """``values`` as a tuple of ``n`` floats (a scalar is accepted for n == 1)."""
    try:
        array = np.array(values, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be {n} number(s), got {values!r}") from None
    if array.shape != (n,):
        raise ValueError(f"{name} must be {n} number(s), got {values!r}")
    return tuple(float(v) for v in array)


def _check_range(lo, hi, what):
    for a, b in zip(lo, hi):
        if math.isnan(a) or math.isnan(b) or not a < b or a == math.inf or b == -math.inf:
            raise ValueError(f"{what} needs lower < upper bounds (either may be infinite), "
                             f"got {lo!r} and {hi!r}")


@dataclass(frozen=True, eq=False, repr=False)
class Domain:
    """Immutable description of where the points of a sampler live, and in which measure.

    Build one with :meth:`interval`, :meth:`line`, :meth:`square`, :meth:`box`,
    :meth:`plane`, :meth:`disk`, :meth:`triangle`, :meth:`sphere`, :meth:`hemisphere` or
    :meth:`cap`.

    Attributes
    ----------
    kind : str
        ``"interval"`` (``[a, b]``, bounds possibly infinite), ``"square"`` (the unit
        square [0, 1]^2, which keeps its kind of earlier versions), ``"box"`` (any other
        axis-aligned rectangle), ``"disk"`` (unit disk), ``"triangle"`` (the reference
        triangle or a triangle in R^3) or ``"cap"`` (directions with
        ``t = 1 - cos(theta) <= t_max`` about ``axis``: sphere, hemisphere and caps).
    dim : int
        Dimension of a point: 1 (interval), 2 (square, box, disk, reference triangle) or
        3 (triangle in R^3, directions).
    axis : numpy.ndarray or None
        Caps only: the unit axis (read-only float64, normalised by the constructor).
    t_max : float or None
        Caps only: the size of the cap in ``t``, in (0, 2]; 2 is the whole sphere.
    lo, hi : tuple of float or None
        Intervals ``(a,)``, ``(b,)`` and boxes ``(x_lo, y_lo)``, ``(x_hi, y_hi)``.
    vertices : numpy.ndarray or None
        Triangles in R^3: the (3, 3) read-only float64 vertices; None for the reference
        triangle.
    measure : str
        ``"length"``, ``"area"`` or ``"solid angle"``: the measure of the pdf.
    """

    kind: str
    axis: np.ndarray | None = None
    t_max: float | None = None
    lo: tuple | None = None
    hi: tuple | None = None
    vertices: np.ndarray | None = None

    def __post_init__(self):
        kind = self.kind
        if kind not in _KINDS:
            raise ValueError(f"kind must be one of {sorted(_KINDS)}, got {kind!r}")
        if kind != "cap" and (self.axis is not None or self.t_max is not None):
            raise ValueError("only a cap has an axis and a t_max")
        if kind not in ("interval", "square", "box") and (self.lo is not None
                                                           or self.hi is not None):
            raise ValueError("only an interval or a box has bounds lo and hi")
        if kind != "triangle" and self.vertices is not None:
            raise ValueError("only a triangle has vertices")
        if kind == "cap":
            self._init_cap()
        elif kind == "interval":
            lo = _bounds(0.0 if self.lo is None else self.lo, 1, "a")
            hi = _bounds(1.0 if self.hi is None else self.hi, 1, "b")
            _check_range(lo, hi, "an interval")
            object.__setattr__(self, "lo", lo)
            object.__setattr__(self, "hi", hi)
        elif kind in ("square", "box"):
            lo = _bounds((0.0, 0.0) if self.lo is None else self.lo, 2, "lo")
            hi = _bounds((1.0, 1.0) if self.hi is None else self.hi, 2, "hi")
            _check_range(lo, hi, "a box")
            unit = lo == (0.0, 0.0) and hi == (1.0, 1.0)
            if kind == "square" and not unit:
                raise ValueError("a square is the unit square; use Domain.box for others")
            object.__setattr__(self, "kind", "square" if unit else "box")
            object.__setattr__(self, "lo", lo)
            object.__setattr__(self, "hi", hi)
        elif kind == "triangle" and self.vertices is not None:
            self._init_triangle()

    def _init_cap(self):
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

    def _init_triangle(self):
        try:
            v = np.array(self.vertices, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"vertices must be a (3, 3) array, got {self.vertices!r}") from None
        if v.shape != (3, 3) or not np.isfinite(v).all():
            raise ValueError(f"vertices must be a finite (3, 3) array (one vertex a row), "
                             f"got {self.vertices!r}")
        e0, e1 = v[0] - v[2], v[1] - v[2]
        size = max(float(np.linalg.norm(e)) for e in (e0, e1, v[1] - v[0]))
        if not float(np.linalg.norm(np.cross(e0, e1))) > 1e-12 * size * size:
            raise ValueError(f"the triangle {v.tolist()} is degenerate (zero area)")
        v.setflags(write=False)
        object.__setattr__(self, "vertices", v)

    # ----------------------------------------------------------------- description

    @property
    def dim(self):
        """Dimension of a point of the domain."""
        if self.kind == "interval":
            return 1
        if self.kind == "cap" or (self.kind == "triangle" and self.vertices is not None):
            return 3
        return 2

    @property
    def measure(self):
        """Measure in which densities on the domain are expressed."""
        return _KINDS[self.kind]

    def _key(self):
        axis = None if self.axis is None else tuple(self.axis.tolist())
        vertices = None if self.vertices is None else tuple(self.vertices.ravel().tolist())
        return (self.kind, axis, self.t_max, self.lo, self.hi, vertices)

    def __eq__(self, other):
        if not isinstance(other, Domain):
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self):
        return hash(self._key())

    def __repr__(self):
        kind = self.kind
        if kind == "cap":
            axis = "(" + ", ".join(repr(c) for c in self.axis.tolist()) + ")"
            if self.t_max == 2.0:
                return f"Domain.sphere(axis={axis})"
            if self.t_max == 1.0:
                return f"Domain.hemisphere(axis={axis})"
            return f"Domain.cap(axis={axis}, t_max={self.t_max!r})"
        if kind == "interval":
            (a,), (b,) = self.lo, self.hi
            if (a, b) == (0.0, 1.0):
                return "Domain.interval()"
            if (a, b) == (-math.inf, math.inf):
                return "Domain.line()"
            return f"Domain.interval(a={a!r}, b={b!r})"
        if kind == "box":
            if self.lo == (-math.inf, -math.inf) and self.hi == (math.inf, math.inf):
                return "Domain.plane()"
            return f"Domain.box(lo={self.lo!r}, hi={self.hi!r})"
        if kind == "triangle" and self.vertices is not None:
            rows = ", ".join("(" + ", ".join(repr(c) for c in row) + ")"
                             for row in self.vertices.tolist())
            return f"Domain.triangle(vertices=({rows}))"
        return f"Domain.{kind}()"

    # ----------------------------------------------------------------- constructors

    @staticmethod
    def interval(a=0.0, b=1.0):
        """The interval ``[a, b]``, ``a < b``, either bound possibly infinite; measure length.

        Points are ``(n,)`` or ``(n, 1)`` arrays. Unbounded ends are binned by tail cells
        (see the package docstring, "Domains").
        """
        return Domain("interval", lo=a, hi=b)

    @staticmethod
    def line():
        """The real line, ``Domain.interval(-inf, inf)``; measure length."""
        return Domain("interval", lo=-math.inf, hi=math.inf)

    @staticmethod
    def square():
        """The unit square [0, 1]^2 (``Domain.box((0, 0), (1, 1))``), measure area."""
        return Domain("square")

    @staticmethod
    def box(lo, hi):
        """The axis-aligned rectangle ``[lo[0], hi[0]] x [lo[1], hi[1]]``, measure area.

        ``lo < hi`` in each coordinate; bounds may be infinite (``Domain.plane()`` is
        the whole plane). ``box((0, 0), (1, 1))`` is ``Domain.square()``.
        """
        return Domain("box", lo=lo, hi=hi)

    @staticmethod
    def plane():
        """The whole plane, ``Domain.box((-inf, -inf), (inf, inf))``; measure area."""
        return Domain("box", lo=(-math.inf, -math.inf), hi=(math.inf, math.inf))

    @staticmethod
    def disk():
        """The unit disk x^2 + y^2 <= 1, measure area."""
        return Domain("disk")

    @staticmethod
    def triangle(vertices=None):
        """A triangle, measure area.

        Without ``vertices``: the reference triangle ``{(x, y): x, y >= 0, x + y <= 1}``
        of barycentric coordinates ``(b0, b1)`` (points ``(n, 2)``; a uniform density is
        2). With ``vertices`` of shape (3, 3), one vertex ``v0, v1, v2`` a row: points
        ``(n, 3)`` on the triangle ``b0 v0 + b1 v1 + (1 - b0 - b1) v2`` in R^3, density
        per unit area there; cells are laid in ``(b0, b1)``, and points farther from the
        triangle's plane than 1e-6 of its longest edge are outside.
        """
        return Domain("triangle", vertices=vertices)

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
        Whatever lies beyond ``t_max`` is counted in one more cell. The default adaptive
        bins resolve a narrow lobe on any cap; with ``bins="uniform"`` choose ``t_max``
        to fit it.
        """
        return Domain("cap", axis, t_max)

    # ----------------------------------------------------------------- geometry

    def _column_range(self):
        """(lo, hi) of the column coordinate over the whole domain."""
        kind = self.kind
        if kind == "cap":
            return 0.0, TWO_PI
        if kind in ("interval", "square", "box"):
            return self.lo[0], self.hi[0]
        if kind == "disk":
            return -1.0, 1.0
        return 0.0, 1.0

    def _row_range(self):
        """(lo, hi) of the row coordinate (2-D domains)."""
        kind = self.kind
        if kind == "cap":
            return 0.0, self.t_max
        if kind in ("square", "box"):
            return self.lo[1], self.hi[1]
        if kind == "disk":
            return -1.0, 1.0
        return 0.0, 1.0

    def _column_extent(self, row_lo, row_hi):
        """(lo, hi) arrays: the column coordinate's range inside the domain in each row."""
        row_lo = np.asarray(row_lo, dtype=np.float64)
        row_hi = np.asarray(row_hi, dtype=np.float64)
        lo, hi = self._column_range()
        lo, hi = np.full(row_lo.shape, lo), np.full(row_lo.shape, hi)
        if self.kind == "disk":
            near = np.where(row_lo * row_hi <= 0.0, 0.0,
                            np.minimum(np.abs(row_lo), np.abs(row_hi)))
            hi = np.sqrt(np.maximum(1.0 - near * near, 0.0))
            lo = -hi
        elif self.kind == "triangle":
            hi = np.maximum(1.0 - row_lo, 0.0)
        return lo, hi

    def _frame(self):
        return frame(self.axis)

    def _coordinates(self, points):
        """Bin coordinates of finite ``(n, dim)`` float64 points.

        Returns ``(inside, column, row)``: the mask of points in the domain (caps: on the
        unit sphere, whatever their t) and the column and row coordinates of those points
        (``row`` None for the interval; for caps ``t`` may exceed ``t_max``).
        """
        kind = self.kind
        if kind == "interval":
            x = points[:, 0]
            inside = (x >= self.lo[0]) & (x <= self.hi[0])
            return inside, x[inside], None
        if kind in ("square", "box"):
            lo, hi = np.array(self.lo), np.array(self.hi)
            inside = ((points >= lo) & (points <= hi)).all(axis=1)
            return inside, points[inside, 0], points[inside, 1]
        if kind == "disk":
            inside = (points * points).sum(axis=1) <= 1.0 + _DISK_SLACK
            p = np.clip(points[inside], -1.0, 1.0)
            return inside, p[:, 0], p[:, 1]
        if kind == "triangle":
            b, inside = self._barycentric(points)
            b = np.clip(b[inside], 0.0, 1.0)
            return inside, b[:, 0], b[:, 1]
        inside = np.abs(np.linalg.norm(points, axis=1) - 1.0) <= _NORM_SLACK
        phi, t = cap_coordinates(points[inside], self._frame())
        return inside, phi, t

    def _barycentric(self, points):
        """(b0, b1) of triangle points and the mask of those on the triangle."""
        if self.vertices is None:
            b = points
        else:
            v = self.vertices
            e0, e1, d = v[0] - v[2], v[1] - v[2], points - v[2]
            gram = np.array([[e0 @ e0, e0 @ e1], [e0 @ e1, e1 @ e1]])
            b = np.linalg.solve(gram, np.stack([d @ e0, d @ e1]))
            b = b.T
            normal = np.cross(e0, e1)
            normal /= np.linalg.norm(normal)
            size = max(float(np.linalg.norm(e)) for e in (e0, e1, v[1] - v[0]))
            on_plane = np.abs(d @ normal) <= _PLANE_SLACK * size
        inside = ((b[:, 0] >= -_TRIANGLE_SLACK) & (b[:, 1] >= -_TRIANGLE_SLACK)
                  & (b[:, 0] + b[:, 1] <= 1.0 + _TRIANGLE_SLACK))
        if self.vertices is not None:
            inside &= on_plane
        return b, inside

    def _outside(self, points):
        """Mask of (finite) points that lie outside the domain, for error messages."""
        finite = np.isfinite(points).all(axis=1)
        out = ~finite
        p = points[finite]
        if self.kind == "cap":
            _, t = cap_coordinates(p, self._frame())
            out[finite] = t > self.t_max
        else:
            inside, _, _ = self._coordinates(p)
            out[finite] = ~inside
        return out

    def _to_points(self, column, row, y0, y1):
        """Points (and measure Jacobians) at coordinates of pieces (disk and triangle: the
        row coordinate is s in [0, 1] across the cell's part [y0, y1] inside the domain)."""
        kind = self.kind
        if kind == "interval":
            return column[:, None], None
        if kind in ("square", "box"):
            return np.stack([column, row], axis=1), None
        if kind == "cap":
            return directions(column, row, self._frame()), None
        x = column
        if kind == "disk":
            h = np.sqrt(np.maximum(1.0 - x * x, 0.0))
            y_lo = np.maximum(y0, -h)
            width = np.maximum(np.minimum(y1, h) - y_lo, 0.0)
        else:
            y_lo = y0
            width = np.maximum(np.minimum(y1, 1.0 - x) - y0, 0.0)
        y = y_lo + row * width
        if kind == "triangle" and self.vertices is not None:
            v = self.vertices
            points = v[2] + x[:, None] * (v[0] - v[2]) + y[:, None] * (v[1] - v[2])
            return points, width * float(np.linalg.norm(np.cross(v[0] - v[2], v[1] - v[2])))
        return np.stack([x, y], axis=1), width


# ------------------------------------------------------------------------- directions

def frame(axis):
    """Orthonormal basis (b1, b2, n) about the unit vector ``n`` (Duff et al. 2017 [5])."""
    nx, ny, nz = (float(c) for c in axis)
    s = math.copysign(1.0, nz)
    a = -1.0 / (s + nz)
    b = nx * ny * a
    b1 = np.array([1.0 + s * nx * nx * a, s * b, -s * nx])
    b2 = np.array([b, s + ny * ny * a, -ny])
    return b1, b2, np.array([nx, ny, nz])


def directions(phi, t, basis):
    """World unit vectors at azimuth ``phi`` and ``t = 1 - cos(theta)`` in ``basis``.

    ``t`` is clamped to [0, 2 - ulp]: the antipode itself is never produced, so a density
    with an integrable singularity there (1 / sin(theta), say) stays finite at every node.
    """
    t = np.clip(t, 0.0, _T_BELOW_ANTIPODE)
    sin_theta = np.sqrt(t * (2.0 - t))
    b1, b2, n = basis
    return ((sin_theta * np.cos(phi))[:, None] * b1 + (sin_theta * np.sin(phi))[:, None] * b2
            + (1.0 - t)[:, None] * n)


def cap_coordinates(w, basis):
    """(phi in [0, 2pi), t = 1 - z_l) of directions ``w``, with t stable near the axis."""
    b1, b2, n = basis
    x, y, z = w @ b1, w @ b2, w @ n
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(z > 0.0, (x * x + y * y) / (1.0 + z), 1.0 - z)
    phi = np.mod(np.arctan2(y, x), TWO_PI)
    phi[phi >= TWO_PI] = 0.0  # mod of a tiny negative angle rounds up to 2 pi
    return phi, t


# ------------------------------------------------------------------------- pieces

class Pieces:
    """Rectangles of parameter space, each with its substitution, owned by integrals."""

    def __init__(self, dim):
        self.dim = dim
        self._parts = []

    def add(self, lo, hi, owner, kind, a, c, y0=0.0, y1=0.0):
        """Pieces with corners ``lo``/``hi`` (each (m, dim) or broadcastable per coordinate
        as a list of dim arrays), ``owner`` (m,), and per coordinate the substitution
        ``kind``, offset ``a`` and scale ``c`` (lists of dim broadcastable arrays)."""
        owner = np.asarray(owner, dtype=np.intp).ravel()
        m = owner.size
        if m == 0:
            return

        def columns(values):
            return np.stack([np.broadcast_to(np.asarray(v, dtype=np.float64), (m,))
                             for v in values], axis=1)
        self._parts.append((columns(lo), columns(hi), owner,
                            columns(kind).astype(np.int8), columns(a), columns(c),
                            np.broadcast_to(np.asarray(y0, dtype=np.float64), (m,)),
                            np.broadcast_to(np.asarray(y1, dtype=np.float64), (m,))))

    def integrate(self, domain, density, n_owner, tolerance, order=None):
        """Integrals of ``density`` over the pieces, summed per owner: (value, error, ok)."""
        if not self._parts:
            return (np.zeros(n_owner), np.zeros(n_owner), np.ones(n_owner, dtype=bool))
        lo, hi, owner, kind, a, c, y0, y1 = (np.concatenate(p) for p in zip(*self._parts))
        keep = (hi > lo).all(axis=1)
        if not keep.all():
            lo, hi, owner, kind, a, c, y0, y1 = (x[keep] for x in (lo, hi, owner, kind, a, c,
                                                                   y0, y1))
        if not len(lo):
            return (np.zeros(n_owner), np.zeros(n_owner), np.ones(n_owner, dtype=bool))
        dim = self.dim
        uses = [(k, np.unique(kind[:, k])) for k in range(dim)]

        def integrand(points, piece):
            coords, jacobian = [], np.ones(len(points))
            for k, kinds in uses:
                p = points[:, k]
                if kinds.size == 1 and kinds[0] == LIN:
                    coords.append(p)
                    continue
                kk, ak, ck = kind[piece, k], a[piece, k], c[piece, k]
                x = p.copy()
                mask = kk == EXP
                if mask.any():
                    e = np.exp(p[mask])
                    x[mask] = ak[mask] + e
                    jacobian[mask] *= e
                mask = kk == TAN
                if mask.any():
                    tn = np.tan(p[mask])
                    x[mask] = ak[mask] + ck[mask] * tn
                    jacobian[mask] *= np.abs(ck[mask]) * (1.0 + tn * tn)
                coords.append(x)
            column = coords[0]
            row = coords[1] if dim > 1 else None
            pts, extra = domain._to_points(column, row, y0[piece], y1[piece])
            values = density(pts) * jacobian
            return values if extra is None else values * extra
        return cubature(integrand, lo, hi, owner, n_owner, tolerance, order)


def axis_substitution(lo, hi, x0, c):
    """Parameter ranges and substitution of coordinate ranges ``[lo, hi]`` (arrays):
    ``lin`` where both ends are finite, ``tan`` about the finite end (scale ``c``) where
    one is infinite, ``tan`` about ``x0`` where both are. Returns (p_lo, p_hi, kind, a, c)."""
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    fin_lo, fin_hi = np.isfinite(lo), np.isfinite(hi)
    kind = np.where(fin_lo & fin_hi, LIN, TAN)
    a = np.where(fin_lo & fin_hi, 0.0, np.where(fin_lo, lo, np.where(fin_hi, hi, x0)))
    scale = np.where(fin_lo & fin_hi, 1.0, np.where(~fin_lo & fin_hi, -c, c))
    p_lo = np.where(fin_lo & fin_hi, lo, np.where(fin_lo | fin_hi, 0.0, -HALF_PI))
    p_hi = np.where(fin_lo & fin_hi, hi, HALF_PI)
    return p_lo, p_hi, kind, a, scale


def _cap_rows(pieces, col_lo, col_hi, row_lo, row_hi, owner):
    """Cap cells: phi linear; t linear, or ``t = a + exp(v)`` from the axis (rows from 0)."""
    from_axis = row_lo <= 0.0
    lin = ~from_axis
    pieces.add([col_lo[lin], row_lo[lin]], [col_hi[lin], row_hi[lin]], owner[lin],
               [LIN, LIN], [0.0, 0.0], [1.0, 1.0])
    if from_axis.any():
        from_start(pieces, col_lo[from_axis], col_hi[from_axis], 0.0, row_hi[from_axis],
                   owner[from_axis])


def from_start(pieces, phi0, phi1, a, b, owner):
    """Cap pieces ``[phi0, phi1] x [a, b]`` as ``t = a + exp(v)``: a sliver
    ``[a, a + tau]`` linear, then logarithmic; ``tau`` is the smallest useful offset
    (below it t rounds to a), at least T_MIN, at most half the range."""
    phi0, phi1, a, b, owner = np.broadcast_arrays(np.asarray(phi0, float), np.asarray(phi1, float),
                                                  np.asarray(a, float), np.asarray(b, float),
                                                  np.asarray(owner))
    width = b - a
    ok = width > 0.0
    phi0, phi1, a, b, owner, width = (x[ok] for x in (phi0, phi1, a, b, owner, width))
    tau = np.minimum(np.maximum(T_MIN, a * np.finfo(float).eps), width / 2.0)
    pieces.add([phi0, a], [phi1, a + tau], owner, [LIN, LIN], [0.0, 0.0], [1.0, 1.0])
    pieces.add([phi0, np.log(tau)], [phi1, np.log(width)], owner, [LIN, EXP], [0.0, a],
               [1.0, 1.0])


def _clipped_rows(domain, pieces, col_lo, col_hi, row_lo, row_hi, owner):
    """Disk and triangle cells: x-ranges split where the clipping of the cell's rows by the
    domain changes, each with s in [0, 1] across the clipped y-range."""
    x0, x1 = col_lo, col_hi
    y0, y1 = row_lo, row_hi
    cuts = [x0]
    if domain.kind == "disk":
        for y in (y0, y1):
            root = np.sqrt(np.maximum(1.0 - y * y, 0.0))
            valid = np.abs(y) < 1.0
            cuts += [np.where(valid, -root, x0), np.where(valid, root, x0)]
    else:
        cuts += [1.0 - y1, 1.0 - y0]
    cuts.append(x1)
    cuts = np.sort(np.clip(np.stack(cuts, axis=1), x0[:, None], x1[:, None]), axis=1)
    a, b = cuts[:, :-1], cuts[:, 1:]
    m = (a + b) / 2.0
    yy0, yy1 = np.broadcast_to(y0[:, None], a.shape), np.broadcast_to(y1[:, None], a.shape)
    if domain.kind == "disk":
        h = np.sqrt(np.maximum(1.0 - m * m, 0.0))
        full = np.minimum(yy1, h) > np.maximum(yy0, -h)
    else:
        full = np.minimum(yy1, 1.0 - m) > yy0
    keep = (b > a) & full
    own = np.broadcast_to(owner[:, None], a.shape)
    pieces.add([a[keep], 0.0], [b[keep], 1.0], own[keep], [LIN, LIN], [0.0, 0.0], [1.0, 1.0],
               yy0[keep], yy1[keep])


def cell_pieces(domain, col_lo, col_hi, row_lo, row_hi, owner, scales, pieces=None):
    """Pieces of the cells ``[col_lo, col_hi] x [row_lo, row_hi]`` (arrays; rows None for
    the interval) owned by ``owner``; ``scales`` gives, per coordinate, the centre and
    scale ``(x0, c)`` of the ``tan`` substitution of infinite ranges."""
    col_lo = np.asarray(col_lo, dtype=np.float64).ravel()
    col_hi = np.asarray(col_hi, dtype=np.float64).ravel()
    owner = np.asarray(owner, dtype=np.intp).ravel()
    if pieces is None:
        pieces = Pieces(domain.dim if domain.kind == "interval" else 2)
    kind = domain.kind
    if kind == "interval":
        p_lo, p_hi, sub, a, c = axis_substitution(col_lo, col_hi, *scales[0])
        pieces.add([p_lo], [p_hi], owner, [sub], [a], [c])
        return pieces
    row_lo = np.asarray(row_lo, dtype=np.float64).ravel()
    row_hi = np.asarray(row_hi, dtype=np.float64).ravel()
    if kind in ("square", "box"):
        cx = axis_substitution(col_lo, col_hi, *scales[0])
        cy = axis_substitution(row_lo, row_hi, *scales[1])
        pieces.add([cx[0], cy[0]], [cx[1], cy[1]], owner, [cx[2], cy[2]], [cx[3], cy[3]],
                   [cx[4], cy[4]])
    elif kind == "cap":
        _cap_rows(pieces, col_lo, col_hi, row_lo, row_hi, owner)
    else:
        _clipped_rows(domain, pieces, col_lo, col_hi, row_lo, row_hi, owner)
    return pieces


def outer_cap_pieces(domain, pieces, owner):
    """The cell of all directions beyond ``t_max`` (split at the hemisphere rim)."""
    ends = [b for b in (domain.t_max, 1.0, 2.0) if b >= domain.t_max]
    for a, b in zip(ends[:-1], ends[1:]):
        if b > a:
            from_start(pieces, 0.0, TWO_PI, a, b, owner)
    return pieces
