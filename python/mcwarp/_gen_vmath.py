"""Generate the polynomial coefficients of csrc/mcwarp/impl/vmath.inl (a development tool).

The vectorisable exp / expm1 / log / log1p / atan2 of vmath.inl evaluate, after range
reduction, three polynomials.  This script computes them as minimax (Remez exchange, in
mpmath at 60 digits) approximations and prints the block of C macros that vmath.inl holds
between its ``BEGIN GENERATED`` and ``END GENERATED`` lines:

* exp:  e^r = 1 + r + r^2 Q(r) (float32) or 1 + r + r^2/2 + r^3 Q3(r) (float64, whose r^2 is
  exact in double-double), |r| <= ln2/2 (+1 %); uniform error in Q serves exp, whose result
  is ~1, and expm1 near 0, whose result is ~r.
* log:  log(1+f) = f - f^2/2 + s (f^2/2 + R(z)),  s = f/(2+f), z = s^2 <= (3-2sqrt2)^2 (+2 %),
  R(z) = (2 atanh(s) - 2 s)/s = z P(z)  (the fdlibm form; error in R enters as s dR).
* atan: atan(t) = t + t A(z),  z = t^2 <= (7/16)^2 (+2 %),  A(z) = atan(t)/t - 1 = z B(z).

Each comes in two degrees: a "64" set for the float64 functions (target error below 2^-57
relative to the result) and a "32" set for the float32 functions, which evaluate in double
and round once (target below 2^-33, so that the float result is within 0.5 + 2^-9 ulp).
The coefficients are rounded to double; the printed error is that of the rounded ones.

Run: ``.venv/bin/python -m mcwarp._gen_vmath``           print the block
     ``.venv/bin/python -m mcwarp._gen_vmath --write``   replace it in vmath.inl
"""
import os
import sys

import mpmath as mp

mp.mp.dps = 60

LN2_HALF = mp.log(2) / 2
S_MAX = 3 - 2 * mp.sqrt(2)  # |s| = |f/(2+f)| for f in [sqrt(1/2) - 1, sqrt(2) - 1]
T_MAX = mp.mpf(7) / 16  # the widest atan reduction range [0, 7/16)


def q_exp(r):
    """(e^r - 1 - r) / r^2, with its Taylor series near 0."""
    if abs(r) < mp.mpf("1e-12"):
        return mp.mpf(1) / 2 + r / 6 + r * r / 24
    return (mp.expm1(r) - r) / (r * r)


def q3_exp(r):
    """(e^r - 1 - r - r^2/2) / r^3, with its Taylor series near 0."""
    if abs(r) < mp.mpf("1e-12"):
        return mp.mpf(1) / 6 + r / 24 + r * r / 120
    return (mp.expm1(r) - r - r * r / 2) / (r * r * r)


def r_log(z):
    """R(z) = (2 atanh(s) - 2 s)/s with s = sqrt(z)."""
    if z == 0:
        return mp.mpf(0)
    s = mp.sqrt(z)
    return (2 * mp.atanh(s) - 2 * s) / s


def a_atan(z):
    """A(z) = atan(t)/t - 1 with t = sqrt(z)."""
    if z == 0:
        return mp.mpf(0)
    t = mp.sqrt(z)
    return mp.atan(t) / t - 1


def remez(f, pows, a, b, iters=40, grid=6000):
    """Minimax coefficients c of sum c_j x^pows[j] for f on [a, b] (absolute error)."""
    n = len(pows)
    xs = [(a + b) / 2 - (b - a) / 2 * mp.cos(mp.pi * i / n) for i in range(n + 1)]
    dense = [(a + b) / 2 - (b - a) / 2 * mp.cos(mp.pi * i / (grid - 1)) for i in range(grid)]
    fd = [f(x) for x in dense]
    best = None
    for _ in range(iters):
        A = mp.matrix(n + 1, n + 1)
        rhs = mp.matrix(n + 1, 1)
        for i, x in enumerate(xs):
            for j, p in enumerate(pows):
                A[i, j] = x ** p
            A[i, n] = (-1) ** i
            rhs[i] = f(x)
        sol = mp.lu_solve(A, rhs)
        c = [sol[j] for j in range(n)]
        err = [fx - sum(cj * x ** p for cj, p in zip(c, pows)) for x, fx in zip(dense, fd)]
        # one extremum per run of equal sign
        ext = []
        i = 0
        while i < grid:
            j = i
            sgn = err[i] >= 0
            k = i
            while j < grid and (err[j] >= 0) == sgn:
                if abs(err[j]) > abs(err[k]):
                    k = j
                j += 1
            ext.append(k)
            i = j
        while len(ext) > n + 1:  # drop the smaller end
            if abs(err[ext[0]]) < abs(err[ext[-1]]):
                ext.pop(0)
            else:
                ext.pop()
        maxerr = max(abs(e) for e in err)
        best = (c, maxerr)
        if len(ext) < n + 1:
            break
        xs = [dense[k] for k in ext]
        if maxerr <= abs(sol[n]) * (1 + mp.mpf("1e-6")):
            break
    return best


def rounded_error(f, pows, c, a, b, pts=4000):
    """Max error of the coefficients rounded to double (evaluated exactly)."""
    cd = [mp.mpf(float(x)) for x in c]
    xs = [a + (b - a) * i / (pts - 1) for i in range(pts)]
    return max(abs(f(x) - sum(cj * x ** p for cj, p in zip(cd, pows))) for x in xs), cd


# name, function, lowest power, interval, degree (number of coefficients) per precision
POLYS = [
    ("EXP_Q", q_exp, 0, (-LN2_HALF * mp.mpf("1.01"), LN2_HALF * mp.mpf("1.01")), {"32": 7},
     "float32: e^r = 1 + r + r^2 Q(r) on |r| <= 0.35: Q(r) = (e^r - 1 - r)/r^2"),
    ("EXP_Q3", q3_exp, 0, (-LN2_HALF * mp.mpf("1.01"), LN2_HALF * mp.mpf("1.01")), {"64": 10},
     "float64: e^r = 1 + r + r^2/2 + r^3 Q3(r) on |r| <= 0.35 (r^2 exact in double-double)"),
    ("LOG_R", r_log, 1, (mp.mpf(0), (S_MAX * mp.mpf("1.02")) ** 2), {"32": 4, "64": 7},
     "log(1+f) = f - f^2/2 + s (f^2/2 + R(z)), s = f/(2+f), z = s^2 <= 0.0306"),
    ("ATAN_A", a_atan, 1, (mp.mpf(0), (T_MAX * mp.mpf("1.02")) ** 2), {"32": 7, "64": 12},
     "atan(t) = t + t A(z), z = t^2 <= 0.1991: A(z) = atan(t)/t - 1"),
]


def fmt(x):
    return float(x).hex()


def horner(var, coeffs, lowest):
    """A Horner expression in var with the double literals of coeffs (powers lowest...)."""
    expr = fmt(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        expr = f"{fmt(c)} + {var} * ({expr})"
    expr = f"({expr})"
    for _ in range(lowest):
        expr = f"({var} * {expr})"
    return expr


def split_hi(x, bits):
    """x rounded to a double whose significand has at most `bits` bits (for exact k * hi)."""
    m, e = mp.frexp(x)
    return mp.ldexp(mp.nint(mp.ldexp(m, bits)), e - bits)


def constants():
    """The reduction constants: (name, value, comment) with value a double."""
    ln2 = mp.log(2)
    ln2_hi = split_hi(ln2, 32)  # k ln2_hi exact for |k| < 2^21
    rows = [
        ("LN2_HI", ln2_hi, "ln2 to 32 bits: k LN2_HI is exact for |k| < 2^21"),
        ("LN2_LO", ln2 - ln2_hi, "ln2 - LN2_HI"),
        ("INVLN2", 1 / ln2, "1/ln2"),
    ]
    for name, v, what in (("PI", mp.pi, "pi"), ("PI_2", mp.pi / 2, "pi/2"), ("PI_4", mp.pi / 4, "pi/4"),
                          ("ATAN_HALF", mp.atan(0.5), "atan(1/2)")):
        hi = mp.mpf(float(v))
        rows.append((name + "_HI", hi, what + " rounded to double"))
        rows.append((name + "_LO", v - hi, what + " - " + name + "_HI"))
    return rows


def block():
    out = ["/* BEGIN GENERATED by python/mcwarp/_gen_vmath.py (minimax, Remez in mpmath); do not edit. */",
           "#ifndef MCW__VMATH_COEFFS",
           "#define MCW__VMATH_COEFFS"]
    for name, v, what in constants():
        out.append(f"#define MCW__VM_{name} {fmt(v)} /* {what} */")
    for name, f, low, (a, b), degs, what in POLYS:
        out.append(f"/* {what} */")
        for prec in sorted(degs):
            n = degs[prec]
            pows = list(range(low, low + n))
            lo = a if low == 0 else b * mp.mpf("1e-8")
            c, err = remez(f, pows, lo, b)
            rerr, cd = rounded_error(f, pows, c, lo, b)
            out.append(f"/*   {prec}: {n} coefficients, max abs error {mp.nstr(rerr, 3)}"
                       f" (2^{mp.nstr(mp.log(rerr, 2), 4)}) */")
            out.append(f"#define MCW__VM_{name}_{prec}(x) \\\n    {horner('(x)', cd, low)}")
    out.append("#endif /* MCW__VMATH_COEFFS */")
    out.append("/* END GENERATED */")
    return "\n".join(out)


def main():
    text = block()
    if "--write" in sys.argv[1:]:
        path = os.path.join(os.path.dirname(__file__), "..", "..", "csrc", "mcwarp", "impl", "vmath.inl")
        src = open(path).read()
        start = src.index("/* BEGIN GENERATED")
        end = src.index("/* END GENERATED */") + len("/* END GENERATED */")
        open(path, "w").write(src[:start] + text + src[end:])
    else:
        print(text)


if __name__ == "__main__":
    main()
