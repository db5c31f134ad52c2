"""Exact (mpmath) building blocks shared by the accuracy references of every family:
clamps to the unit interval as the C code clamps, the azimuth as a unit coordinate, polar
directions, the Duff et al. 2017 frame.  Imports nothing of mcwarp, so the family
reference modules (``_accuracy_<family>.py``) and ``accuracy.py`` can both use it."""
import mpmath

mp = mpmath.mp


def _clamp01(u):
    return min(max(u, mpmath.mpf(0)), mpmath.mpf(1))


def _clamp_open(u, P):
    return min(max(u, mpmath.mpf(0)), P.one_minus)


def _az_unit(phi, P):
    u = phi / (2 * mp.pi)
    return _clamp_open(u + 1 if u < 0 else u, P)


def _polar(s, z, phi):
    return [s * mpmath.cos(phi), s * mpmath.sin(phi), z]


def _unit(w):
    n = mpmath.sqrt(sum(c * c for c in w))
    return [c / n for c in w]


def _frame(n):
    """The Duff et al. 2017 frame (s, t, n), exactly."""
    sign = mpmath.mpf(1) if n[2] >= 0 else mpmath.mpf(-1)
    a = -1 / (sign + n[2])
    b = n[0] * n[1] * a
    return ([1 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]], [b, sign + n[1] * n[1] * a, -n[1]], n)


def _to_world(f, v):
    return [v[0] * f[0][i] + v[1] * f[1][i] + v[2] * f[2][i] for i in range(3)]


def _to_local(f, w):
    return [sum(w[i] * f[k][i] for i in range(3)) for k in range(3)]


def _cone_t(alpha):
    return 2 * mpmath.sin(alpha / 2) ** 2
