"""numpy versions of some warps: the textbook formulas in numpy ufuncs, the "numpy"
baseline of ``make bench`` (what a user would write without mcwarp).  Keyed by the C
name of the batch entry they stand for; each takes the points and the benchmark's
parameter values (floats, or tuples for vector parameters)."""
from __future__ import annotations

import numpy as np

TWO_PI = 2 * np.pi


def _dir(s, c, phi):
    return np.stack([s * np.cos(phi), s * np.sin(phi), c], axis=-1)


def _azimuth(x, y):
    return np.mod(np.arctan2(y, x), TWO_PI) / TWO_PI


def _frame(axis):
    n = np.asarray(axis, dtype=np.float64)
    n = n / np.linalg.norm(n)
    sign = np.copysign(1.0, n[2])
    a = -1.0 / (sign + n[2])
    b = n[0] * n[1] * a
    t = np.array([1 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]])
    bt = np.array([b, sign + n[1] * n[1] * a, -n[1]])
    return np.stack([t, bt, n])  # rows: t, b, n


# -- disks
def disk(u):
    r, phi = np.sqrt(u[:, 0]), TWO_PI * u[:, 1]
    return np.stack([r * np.cos(phi), r * np.sin(phi)], axis=-1)


def disk_pdf(p):
    return np.where((p * p).sum(-1) <= 1, 1 / np.pi, 0.0).astype(p.dtype)


def disk_inverse(p):
    return np.stack([(p * p).sum(-1), _azimuth(p[:, 0], p[:, 1])], axis=-1)


def concentric(u):
    a, b = 2 * u[:, 0] - 1, 2 * u[:, 1] - 1
    first = np.abs(a) > np.abs(b)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(first, a, b)
        phi = np.where(first, (np.pi / 4) * (b / a), np.pi / 2 - (np.pi / 4) * (a / b))
    phi = np.where((a == 0) & (b == 0), 0, phi)
    return np.stack([r * np.cos(phi), r * np.sin(phi)], axis=-1)


# -- sphere, hemisphere, cosine
def sphere(u):
    z = 1 - 2 * u[:, 0]
    return _dir(np.sqrt(np.maximum(0, 1 - z * z)), z, TWO_PI * u[:, 1])


def sphere_pdf(w):
    return np.full(w.shape[0], 1 / (4 * np.pi), dtype=w.dtype)


def sphere_inverse(w):
    return np.stack([(1 - w[:, 2]) / 2, _azimuth(w[:, 0], w[:, 1])], axis=-1)


def hemisphere(u):
    z = u[:, 0]
    return _dir(np.sqrt(np.maximum(0, 1 - z * z)), z, TWO_PI * u[:, 1])


def hemisphere_pdf(w):
    return np.where(w[:, 2] > 0, 1 / (2 * np.pi), 0.0).astype(w.dtype)


def hemisphere_inverse(w):
    return np.stack([w[:, 2], _azimuth(w[:, 0], w[:, 1])], axis=-1)


def cosine(u):
    r = np.sqrt(u[:, 0])
    return _dir(r, np.sqrt(np.maximum(0, 1 - r * r)), TWO_PI * u[:, 1])


def cosine_pdf(w):
    return np.where(w[:, 2] > 0, w[:, 2] / np.pi, 0.0).astype(w.dtype)


def cosine_inverse(w):
    return np.stack([w[:, 0] ** 2 + w[:, 1] ** 2, _azimuth(w[:, 0], w[:, 1])], axis=-1)


# -- Phong lobe, cones and caps
def phong(u, n):
    c = u[:, 0] ** (1 / (n + 1))
    return _dir(np.sqrt(np.maximum(0, 1 - c * c)), c, TWO_PI * u[:, 1])


def phong_pdf(w, n):
    c = w[:, 2]
    return np.where(c > 0, (n + 1) / (2 * np.pi) * np.maximum(c, 0) ** n, 0.0).astype(w.dtype)


def phong_inverse(w, n):
    return np.stack([np.maximum(w[:, 2], 0) ** (n + 1), _azimuth(w[:, 0], w[:, 1])], axis=-1)


def phong_axis(u, n, axis):
    return phong(u, n) @ _frame(axis).astype(u.dtype)


def _cone(u, cos_max):
    c = 1 - u[:, 0] * (1 - cos_max)
    return _dir(np.sqrt(np.maximum(0, 1 - c * c)), c, TWO_PI * u[:, 1])


def _cone_pdf(w, cos_max):
    return np.where(w[:, 2] >= cos_max, 1 / (2 * np.pi * (1 - cos_max)), 0.0).astype(w.dtype)


def cone(u, half_angle):
    return _cone(u, np.cos(half_angle))


def cone_pdf(w, half_angle):
    return _cone_pdf(w, np.cos(half_angle))


def cap(u, t):
    return _cone(u, 1 - t)


def cap_pdf(w, t):
    return _cone_pdf(w, 1 - t)


# -- profiles and the rest
def std_normal(u):
    r, phi = np.sqrt(-2 * np.log1p(-u[:, 0])), TWO_PI * u[:, 1]
    return np.stack([r * np.cos(phi), r * np.sin(phi)], axis=-1)


def std_normal_pdf(p):
    return np.exp(-0.5 * (p * p).sum(-1)) / TWO_PI


def tent(u):
    return np.where(u < 0.5, np.sqrt(2 * u) - 1, 1 - np.sqrt(2 - 2 * u))


def exponential(u, rate, x_max):
    return -np.log1p(-u * -np.expm1(-rate * x_max)) / rate


def ggx(u, alpha):
    a2 = alpha[0] ** 2
    c = 1 / np.sqrt(1 + a2 * u[:, 0] / (1 - u[:, 0]))
    return _dir(np.sqrt(np.maximum(0, 1 - c * c)), c, TWO_PI * u[:, 1])


def ggx_pdf(w, alpha):
    a2, c = alpha[0] ** 2, w[:, 2]
    d = (a2 - 1) * c * c + 1
    return np.where(c > 0, a2 * c / (np.pi * d * d), 0.0).astype(w.dtype)


def beckmann(u, alpha):
    c = 1 / np.sqrt(1 - alpha[0] ** 2 * np.log1p(-u[:, 0]))
    return _dir(np.sqrt(np.maximum(0, 1 - c * c)), c, TWO_PI * u[:, 1])


def vmf(u, kappa):
    c = 1 + np.log(u[:, 0] + (1 - u[:, 0]) * np.exp(-2 * kappa)) / kappa
    return _dir(np.sqrt(np.maximum(0, 1 - c * c)), c, TWO_PI * u[:, 1])


NUMPY = {
    "square_to_uniform_disk": disk,
    "square_to_uniform_disk_pdf": disk_pdf,
    "uniform_disk_to_square": disk_inverse,
    "square_to_uniform_disk_concentric": concentric,
    "square_to_uniform_disk_concentric_pdf": disk_pdf,
    "square_to_uniform_sphere": sphere,
    "square_to_uniform_sphere_pdf": sphere_pdf,
    "uniform_sphere_to_square": sphere_inverse,
    "square_to_uniform_hemisphere": hemisphere,
    "square_to_uniform_hemisphere_pdf": hemisphere_pdf,
    "uniform_hemisphere_to_square": hemisphere_inverse,
    "square_to_cosine_hemisphere": cosine,
    "square_to_cosine_hemisphere_pdf": cosine_pdf,
    "cosine_hemisphere_to_square": cosine_inverse,
    "square_to_phong_lobe": phong,
    "square_to_phong_lobe_pdf": phong_pdf,
    "phong_lobe_to_square": phong_inverse,
    "square_to_phong_lobe_axis": phong_axis,
    "square_to_uniform_cone": cone,
    "square_to_uniform_cone_pdf": cone_pdf,
    "square_to_uniform_cap": cap,
    "square_to_uniform_cap_pdf": cap_pdf,
    "square_to_std_normal": std_normal,
    "square_to_std_normal_pdf": std_normal_pdf,
    "interval_to_tent": tent,
    "interval_to_exponential": exponential,
    "square_to_ggx": ggx,
    "square_to_ggx_pdf": ggx_pdf,
    "square_to_beckmann": beckmann,
    "square_to_von_mises_fisher": vmf,
}
