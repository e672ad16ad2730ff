#!/usr/bin/env python3
"""fastmath_coef.py - derives the constants of core/util/fastmath.h.

Run: python3 tools/fastmath_coef.py

Needs mpmath (arbitrary precision). Prints every constant as a C hex-float literal, so the
header can be checked against this output digit by digit, and the estimated approximation
error of each polynomial (before rounding of the coefficients and the evaluation in double).

Method (docs/MODELS.md, tire chapter, "Evaluation cost: identities and fast elementary
functions"):
- The polynomials are Chebyshev interpolants (mpmath.chebyfit: interpolation in the
  Chebyshev nodes, near-minimax - within a small factor of the best uniform approximation
  of the same degree) of the smooth remainder functions
      atan:  g(z) = (atan(sqrt z) - sqrt z) / (z sqrt z)    so atan t = t + t^3 g(t^2)
      sin:   g(z) = (sin(sqrt z) - sqrt z) / (z sqrt z)     so sin r  = r + r^3 g(r^2)
      cos:   g(z) = (cos(sqrt z) - 1 + z/2) / z^2           so cos r  = 1 - r^2/2 + r^4 g(r^2)
      exp:   g(r) = (exp r - 1 - r - r^2/2) / r^3           so exp r  = 1 + r + r^2/2 + r^3 g(r)
  on the reduced ranges the headers use (util/vec4.h: the vector atan on |t| <= 7/16 after
  its branch-free three-interval reduction, offsets pi/4 and pi/2); the error of g times
  the leading power is the error of the function, relative to its value at most
  z * err(g).
- The table values atan(k/32) and pi/2 - atan(k/32), k = 0..32, and the constants pi/2,
  2/pi are rounded to double (hi) with the rounding error kept as a second double (lo).
- Cody-Waite splits: pi/2 = P1 + P2 + P3 with P1, P2 of 33 significant bits, so that
  n * P1 and n * P2 are exact for |n| < 2^20.
"""
import mpmath as mp

mp.mp.dps = 60


def h(x):
    """a double as a C hex-float literal"""
    return float(x).hex()


def cut(x, bits):
    """x rounded to a double of `bits` significant bits"""
    m, e = mp.frexp(x)
    return mp.ldexp(mp.nint(mp.ldexp(m, bits)), e - bits)


def fit(name, g, a, b, n):
    poly, err = mp.chebyfit(g, [a, b], n, error=True)
    coef = list(reversed(poly))        # ascending powers
    print("/* %s: %d coefficients on [%s, %s], max |error of g| %s */" %
          (name, n, mp.nstr(a, 6), mp.nstr(b, 6), mp.nstr(err, 3)))
    for i, c in enumerate(coef):
        print("  %s  /* c%d = %s */" % (h(c), i, mp.nstr(c, 20)))
    return coef


def main():
    T = mp.mpf(1) / 64
    fit("atan, t in [-1/64, 1/64]", lambda z: (mp.atan(mp.sqrt(z)) - mp.sqrt(z)) / (z * mp.sqrt(z)),
        mp.mpf(0), T * T, 3)
    fit("atan, x in [-1/4, 1/4] (no reduction)",
        lambda z: (mp.atan(mp.sqrt(z)) - mp.sqrt(z)) / (z * mp.sqrt(z)), mp.mpf(0),
        mp.mpf(1) / 16, 8)
    Q = mp.pi / 4
    fit("sin, r in [-pi/4, pi/4]", lambda z: (mp.sin(mp.sqrt(z)) - mp.sqrt(z)) / (z * mp.sqrt(z)),
        mp.mpf(0), Q * Q, 6)
    fit("cos, r in [-pi/4, pi/4]", lambda z: (mp.cos(mp.sqrt(z)) - 1 + z / 2) / (z * z),
        mp.mpf(0), Q * Q, 6)

    fit("vector atan (util/vec4.h), t in [-7/16, 7/16]",
        lambda z: (mp.atan(mp.sqrt(z)) - mp.sqrt(z)) / (z * mp.sqrt(z)), mp.mpf(0),
        (mp.mpf(7) / 16) ** 2, 11)
    for nm, v in (("pi/4", mp.pi / 4), ("pi/2", mp.pi / 2)):
        hi = mp.mpf(float(v))
        print("/* %s (vector atan offsets) */ hi %s lo %s" % (nm, h(hi), h(v - hi)))

    L2 = mp.log(2) / 2
    fit("vector exp (util/vec4.h), r in [-ln2/2, ln2/2] (widened by 1e-3)",
        lambda r: (mp.exp(r) - 1 - r - r * r / 2) / r ** 3 if r != 0 else mp.mpf(1) / 6,
        -L2 * mp.mpf(1.001), L2 * mp.mpf(1.001), 11)
    l2hi = cut(mp.log(2), 42)
    print("/* ln2 = LN2HI (42 bits) + LN2LO; log2(e) */ LN2HI %s LN2LO %s LOG2E %s" %
          (h(l2hi), h(mp.log(2) - l2hi), h(1 / mp.log(2))))

    print("/* k = 0..32: {k/32, atan(k/32) hi, lo, pi/2 - atan(k/32) hi, lo} (cmu_fmAtanTab) */")
    for k in range(33):
        v = mp.atan(mp.mpf(k) / 32)
        w = mp.pi / 2 - v
        hv, hw = mp.mpf(float(v)), mp.mpf(float(w))
        print("    {%s, %s, %s,\n     %s, %s}," % (h(mp.mpf(k) / 32), h(hv), h(v - hv), h(hw),
                                              h(w - hw)))
    for nm, v in (("pi/2", mp.pi / 2), ("2/pi", 2 / mp.pi)):
        hi = mp.mpf(float(v))
        print("/* %s */ hi %s lo %s" % (nm, h(hi), h(v - hi)))
    p1 = cut(mp.pi / 2, 33)
    p2 = cut(mp.pi / 2 - p1, 33)
    p3 = mp.pi / 2 - p1 - p2
    print("/* pi/2 = P1 + P2 + P3 */ P1 %s P2 %s P3 %s" % (h(p1), h(p2), h(p3)))


if __name__ == "__main__":
    main()
