"""Coefficients of the vectorisable float32 erfc in csrc/mcwarp/impl/vmath.inl (its
"erfc" section): erfcx(x) = e^(x^2) erfc(x) on [0, 10.1] as a polynomial in
t = (x - 4) / (x + 4) in [-1, 0.43], by Chebyshev interpolation (mpmath.chebyfit) at
40 digits, degree 14.  Prints the macro and the measured relative error of the double
Horner evaluation (20001 points against mpmath).

Run: ``python -m mcwarp._gen_erfc``.
"""
import mpmath as mp

XMAX = "10.1"  # erfc(10.1) < 2^-150: every larger x is 0 in float
K = 4
DEGREE = 14


def main():
    mp.mp.dps = 40
    xmax, k = mp.mpf(XMAX), mp.mpf(K)
    tmax = (xmax - k) / (xmax + k)

    def erfcx_of_t(t):
        x = k * (1 + t) / (1 - t)
        return mp.erfc(x) * mp.exp(x * x)

    coeffs, err = mp.chebyfit(erfcx_of_t, [-1, tmax], DEGREE + 1, error=True)
    cd = [float(c) for c in coeffs]
    worst = mp.mpf(0)
    for i in range(20001):
        x = xmax * i / 20000
        t = float((x - k) / (x + k))
        p = 0.0
        for c in cd:
            p = p * t + c
        worst = max(worst, abs(mp.mpf(p) / (mp.erfc(x) * mp.exp(x * x)) - 1))
    low_first = cd[::-1]
    body = " + (x) * (".join(c.hex() for c in low_first) + ")" * (len(low_first) - 1)
    print(f"/* erfcx(x) = P(t), t = (x - {K})/(x + {K}), x in [0, {XMAX}]: {len(low_first)} coefficients, "
          f"max rel error {mp.nstr(worst, 3)} (double Horner) */")
    print("#define MCW__VM_ERFCX_32(x) \\\n    (" + body + ")")


if __name__ == "__main__":
    main()
