"""Fit the float32 polynomials of ``mcw_sincos_turns`` (csrc/mcwarp/impl/common.inl).

sin(2 pi r) = r P(r^2) and cos(2 pi r) = Q(r^2) on |r| <= 1/8, P of degree 3 and Q of
degree 4, by iteratively reweighted least squares on the relative error (a near-minimax
fit; references from mpmath at 40 digits).  Prints the coefficients rounded to float32
and the error of the float32 Horner evaluation on a dense grid, in ulps of 1.
Run: ``.venv/bin/python -m mcwarp._gen_sincos``.
"""
import mpmath as mp
import numpy as np


def fit(f, degree, iterations=60):
    x = np.cos(np.linspace(0, np.pi, 4000)) * 0.5 + 0.5
    r = x[x > 8e-6] / 8
    s = r * r
    y = np.array([float(f(mp.mpf(float(v)))) for v in r])
    w = np.ones_like(r)
    for _ in range(iterations):
        a = np.vander(s, degree + 1, increasing=True)
        c, *_ = np.linalg.lstsq(a * (w / np.abs(y))[:, None], y * w / np.abs(y), rcond=None)
        e = (a @ c - y) / np.abs(y)
        w = w * (np.abs(e) / np.abs(e).max()) ** 0.5 + 1e-3
    return c.astype(np.float32), float(np.abs(e).max())


def main():
    mp.mp.dps = 40
    cs, es = fit(lambda r: mp.sin(2 * mp.pi * r) / r, 3)
    cc, ec = fit(lambda r: mp.cos(2 * mp.pi * r), 4)
    r = np.linspace(-0.125, 0.125, 2_000_001).astype(np.float32)
    r2 = r * r
    sp = cs[3]
    for k in (2, 1, 0):
        sp = sp * r2 + cs[k]
    cp = cc[4]
    for k in (3, 2, 1, 0):
        cp = cp * r2 + cc[k]
    rd = r.astype(np.float64)
    print("sin coefficients (r^1, r^3, ...):", [f"{v:.17g}" for v in cs], f"fit error {es:.2g}")
    print("cos coefficients (1, r^2, ...):", [f"{v:.17g}" for v in cc], f"fit error {ec:.2g}")
    print("float32 error, ulps of 1: sin %.3f cos %.3f" % (
        np.abs(sp * r - np.sin(2 * np.pi * rd)).max() / 2**-24,
        np.abs(cp - np.cos(2 * np.pi * rd)).max() / 2**-24))


if __name__ == "__main__":
    main()
