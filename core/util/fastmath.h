/* fastmath.h - fast elementary functions for the hot model code (the tire models).
 *
 * cmu_atan, cmu_sin, cmu_cos, cmu_sincos, cmu_tan: static inline, no libm call on the
 * validated range, no errno, no floating-point environment save/restore (what makes the
 * glibc versions cost 50-70 instructions a call). Constants: tools/fastmath_coef.py
 * (Chebyshev fits of degree chosen for <= 2e-17 approximation error); method and error
 * budget: docs/MODELS.md "Evaluation cost: identities and fast elementary functions".
 *
 * Accuracy, measured against libm by tests/test_fastmath.c over the whole validated range
 * (dense grid, random points, edge cases):
 *   cmu_atan             all doubles (0, -0, subnormal, huge, +-inf exact; NaN propagates)
 *                        within CMU_FM_ULP_ATAN ulp
 *   cmu_sin/cos/sincos   |x| <= CMU_FM_TRIGMAX within CMU_FM_ULP_TRIG ulp, libm outside
 *   cmu_tan              |x| <= CMU_FM_TRIGMAX within CMU_FM_ULP_TAN ulp, libm outside
 * (ulp of the libm result; libm itself is within 1 ulp of the exact value). They assume
 * IEEE double arithmetic in round-to-nearest without excess precision (SSE2, any 64-bit
 * target); -ffast-math would break the error compensation. */
#ifndef CMSIM_UTIL_FASTMATH_H
#define CMSIM_UTIL_FASTMATH_H

#include <math.h>

/* the functions are small; inlining them into the model code avoids the call overhead and
 * the spills around each call (GCC otherwise outlines cmu_atan when it is used often) */
#if defined(__GNUC__)
#define CMU_FM_INLINE static inline __attribute__((always_inline))
#else
#define CMU_FM_INLINE static inline
#endif

#ifdef CMU_FASTMATH_LIBM
/* every function is libm's: tests/test_tire_libm.c builds the tire model a second time
 * so, to compare the fast build with it */
#define cmu_atan atan
#define cmu_sin sin
#define cmu_cos cos
#define cmu_tan tan
#define cmu_sincos(x, s, c) (*(s) = sin(x), *(c) = cos(x))
#endif

#define CMU_FM_TRIGMAX 1e5    /* |x| up to which sin/cos/tan are evaluated here */
#define CMU_FM_ULP_ATAN 1.0   /* asserted error bounds (tests/test_fastmath.c) */
#define CMU_FM_ULP_TRIG 2.0
#define CMU_FM_ULP_TAN 4.0

/* the polynomial coefficients and reduction constants (tools/fastmath_coef.py), shared with
 * the vector versions of util/vec4.h:
 * sin r = r + r^3 g(r^2), g = S0 + z S1 + ... + z^5 S5; cos r = 1 - r^2/2 + r^4 h(r^2),
 * h = C0 + ... + z^5 C5 on |r| <= pi/4; pi/2 = PIO2_1 + PIO2_2 + PIO2_3 (Cody-Waite, the
 * first two of 33 bits); 2OPI = 2/pi */
#define CMU_FM_S0 -0x1.5555555555555p-3
#define CMU_FM_S1 0x1.1111111110bb2p-7
#define CMU_FM_S2 -0x1.a01a019e83aaep-13
#define CMU_FM_S3 0x1.71de37968a100p-19
#define CMU_FM_S4 -0x1.ae600b02b6262p-26
#define CMU_FM_S5 0x1.5e0b19f8b1451p-33
#define CMU_FM_C0 0x1.5555555555555p-5
#define CMU_FM_C1 -0x1.6c16c16c16967p-10
#define CMU_FM_C2 0x1.a01a019f4eb01p-16
#define CMU_FM_C3 -0x1.27e4fa17da09ep-22
#define CMU_FM_C4 0x1.1eeb68e93b64cp-29
#define CMU_FM_C5 -0x1.907da367a37cbp-37
#define CMU_FM_PIO2_1 0x1.921fb54400000p+0
#define CMU_FM_PIO2_2 0x1.0b4611a600000p-34
#define CMU_FM_PIO2_3 0x1.3198a2e037073p-69
#define CMU_FM_2OPI 0x1.45f306dc9c883p-1

#ifndef CMU_FASTMATH_LIBM
/* k = 0..32: {k/32, atan(k/32) as hi + lo, pi/2 - atan(k/32) as hi + lo} */
static const double cmu_fmAtanTab[33][5] = {
    {0x0.0p+0, 0x0.0p+0, 0x0.0p+0,
     0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54},
    {0x1.0000000000000p-5, 0x1.ffd55bba97625p-6, -0x1.5ec431444912cp-60,
     0x1.8a205fd558740p+0, -0x1.30228c09a91b4p-54},
    {0x1.0000000000000p-4, 0x1.ff55bb72cfdeap-5, -0x1.c934d86d23f1dp-60,
     0x1.82250768ac529p+0, -0x1.e78c96d05afcbp-58},
    {0x1.8000000000000p-4, 0x1.7ee182602f10fp-4, -0x1.cfb654c0c3d98p-58,
     0x1.7a319d1e3fe07p+0, 0x1.775dc87d51fe0p-54},
    {0x1.0000000000000p-3, 0x1.fd5ba9aac2f6ep-4, -0x1.cd37686760c17p-59,
     0x1.7249faa996a21p+0, 0x1.a8cc1e7480c68p-54},
    {0x1.4000000000000p-3, 0x1.3d6eee8c6626cp-3, 0x1.61a3b0ce9281bp-57,
     0x1.6a71d772b60cbp+0, -0x1.11d212e88c8fdp-54},
    {0x1.8000000000000p-3, 0x1.7b97b4bce5b02p-3, 0x1.347b0b4f881cap-58,
     0x1.62acbeaca61b8p+0, 0x1.c6ac9f134fa91p-60},
    {0x1.c000000000000p-3, 0x1.b90d7529260a2p-3, 0x1.17b10d2e0e5abp-61,
     0x1.5afe069f1e104p+0, 0x1.8330116e9a3b9p-58},
    {0x1.0000000000000p-2, 0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57,
     0x1.5368c951e9cfdp+0, -0x1.96f47948a99f1p-54},
    {0x1.2000000000000p-2, 0x1.18bf5a30bf178p-2, 0x1.30ca4748b1bf9p-57,
     0x1.4befdeb8130bap+0, 0x1.e89234905f110p-55},
    {0x1.4000000000000p-2, 0x1.362773707ebccp-2, -0x1.963a544b672d8p-57,
     0x1.4495d86823225p+0, 0x1.4d29adbab2a62p-54},
    {0x1.6000000000000p-2, 0x1.530ad9951cd4ap-2, -0x1.2566480884082p-57,
     0x1.3d5cfedefb9c6p+0, -0x1.81e1a79b537d2p-55},
    {0x1.8000000000000p-2, 0x1.6f61941e4def1p-2, -0x1.c63aae6f6e918p-56,
     0x1.3647503caf55cp+0, 0x1.17e21d9a42c9ap-55},
    {0x1.a000000000000p-2, 0x1.8b24d394a1b25p-2, 0x1.b6d0ba3748fa8p-56,
     0x1.2f56805f1a64fp+0, -0x1.4d472d7231f8dp-56},
    {0x1.c000000000000p-2, 0x1.a64eec3cc23fdp-2, -0x1.24dec1b50b7ffp-56,
     0x1.288bfa3512419p+0, 0x1.8e684e7a2281bp-56},
    {0x1.e000000000000p-2, 0x1.c0db4c94ec9f0p-2, -0x1.cc1ce70934c34p-56,
     0x1.21e8e21f07a9cp+0, 0x1.8d699cf392f14p-54},
    {0x1.0000000000000p-1, 0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56,
     0x1.1b6e192ebbe44p+0, 0x1.b1b466a88828ep-54},
    {0x1.1000000000000p-1, 0x1.f40dd0b541418p-2, -0x1.a3992dc382a23p-57,
     0x1.151c4116f2812p+0, 0x1.4ed588e9b614bp-54},
    {0x1.2000000000000p-1, 0x1.0657e94db30d0p-1, -0x1.d5b495f6349e6p-56,
     0x1.0ef3c09d694b0p+0, 0x1.8fcf88aed2e80p-54},
    {0x1.3000000000000p-1, 0x1.1255d9bfbd2a9p-1, -0x1.2bdaee1c0ee35p-58,
     0x1.08f4c864643c4p+0, -0x1.a5bfdbd9f2a2cp-55},
    {0x1.4000000000000p-1, 0x1.1e00babdefeb4p-1, -0x1.928df287a668fp-58,
     0x1.031f57e54adbep+0, 0x1.338b4259c0270p-54},
    {0x1.5000000000000p-1, 0x1.2958e59308e31p-1, -0x1.09e73b0c6c087p-56,
     0x1.fae684f57cc00p-1, -0x1.46479c173e7afp-55},
    {0x1.6000000000000p-1, 0x1.345f01cce37bbp-1, 0x1.1021137c71102p-55,
     0x1.efe068bba2275p-1, 0x1.24a3b2e61a70bp-55},
    {0x1.7000000000000p-1, 0x1.3f13fb89e96f4p-1, 0x1.ecf8b492644f0p-56,
     0x1.e52b6efe9c33cp-1, 0x1.3e486c1959596p-55},
    {0x1.8000000000000p-1, 0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56,
     0x1.dac670561bb4fp-1, 0x1.a2b7f222f65e2p-55},
    {0x1.9000000000000p-1, 0x1.538f57b89061fp-1, -0x1.1bb74abda520cp-55,
     0x1.d0b012cff5412p-1, -0x1.5f07ddbf9ebccp-56},
    {0x1.a000000000000p-1, 0x1.5d58987169b18p-1, 0x1.0028e4bc5e7cap-57,
     0x1.c6e6d2171bf18p-1, 0x1.f4ba8d3373e1bp-55},
    {0x1.b000000000000p-1, 0x1.66d663923e087p-1, -0x1.6ea6febe8bbbap-56,
     0x1.bd6906f6479aap-1, -0x1.13e7ba3e2ea15p-55},
    {0x1.c000000000000p-1, 0x1.700a7c5784634p-1, -0x1.8c34d25aadef6p-56,
     0x1.b434ee31013fdp-1, -0x1.0520d0701d877p-55},
    {0x1.d000000000000p-1, 0x1.78f6bbd5d315ep-1, 0x1.406a089803740p-55,
     0x1.ab48aeb2b28d2p-1, 0x1.e8b57b951019bp-56},
    {0x1.e000000000000p-1, 0x1.819d0b7158a4dp-1, -0x1.bf76229d3b917p-56,
     0x1.a2a25f172cfe4p-1, -0x1.d700509dad6cep-56},
    {0x1.f000000000000p-1, 0x1.89ff5ff57f1f8p-1, -0x1.55b9a5e177a1bp-55,
     0x1.9a400a9306839p-1, -0x1.d6064eeff375dp-57},
    {0x1.0000000000000p+0, 0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55,
     0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}};

/* atan t = t + t^3 g(t^2) on |t| <= 1/64 */
#define CMU_FM_A0 -0x1.55555555551c7p-2
#define CMU_FM_A1 0x1.99999919a30d7p-3
#define CMU_FM_A2 -0x1.247cf5095a941p-3

CMU_FM_INLINE double cmu_fmAtanPoly(double t) {
  double z = t * t;
  return t + t * z * (CMU_FM_A0 + z * (CMU_FM_A1 + z * CMU_FM_A2));
}

/* atan x = x + x^3 g(x^2) on |x| <= 1/4, without reduction; g by Horner from its highest
 * coefficient (CMU_FM_ATANMID_G: also for a vector z, as trailer_kin.c's lanes use it) */
#define CMU_FM_G7 0x1.832cd1c0d67b8p-5
#define CMU_FM_G6 -0x1.0c76e1ede1b78p-4
#define CMU_FM_G5 0x1.3ad6b411934cap-4
#define CMU_FM_G4 -0x1.745b535dfbc67p-4
#define CMU_FM_G3 0x1.c71c6aa40998ep-4
#define CMU_FM_G2 -0x1.2492491d772adp-3
#define CMU_FM_G1 0x1.999999999432bp-3
#define CMU_FM_G0 -0x1.5555555555550p-2
#define CMU_FM_ATANMID_G(z)                                                                 \
  (CMU_FM_G0 +                                                                              \
   (z) * (CMU_FM_G1 +                                                                       \
          (z) * (CMU_FM_G2 +                                                                \
                 (z) * (CMU_FM_G3 +                                                         \
                        (z) * (CMU_FM_G4 + (z) * (CMU_FM_G5 + (z) * (CMU_FM_G6 + (z) * CMU_FM_G7)))))))
CMU_FM_INLINE double cmu_fmAtanMid(double x) {
  double z = x * x, g = CMU_FM_ATANMID_G(z);
  return x + x * z * g;
}

/* atan x: |x| <= 1/64 and |x| <= 1/4 directly by a polynomial (most MF arguments are that
 * small); else with a = |x| <= 1 and the nearest c = k/32, atan a = atan c + atan t,
 * t = (a - c) / (1 + a c), |t| <= 1/64 (a - c is exact); a > 1 the same for b = 1/a and
 * atan a = (pi/2 - atan c) - atan t */
CMU_FM_INLINE double cmu_atan(double x) {
  double a = fabs(x), r;
  if (a <= 0x1p-6) {   /* x (1 + z g): the same polynomial, and -0 stays -0 */
    double z = x * x;
    return x * (1 + z * (CMU_FM_A0 + z * (CMU_FM_A1 + z * CMU_FM_A2)));
  }
  if (a <= 0.25) return cmu_fmAtanMid(x);
  if (a <= 1) {
    const double* e = cmu_fmAtanTab[(int)(a * 32 + 0.5)];
    r = e[1] + (e[2] + cmu_fmAtanPoly((a - e[0]) / (1 + a * e[0])));
  } else if (a <= 0x1p60) {
    double b = 1 / a;
    const double* e = cmu_fmAtanTab[(int)(b * 32 + 0.5)];
    r = e[3] + (e[4] - cmu_fmAtanPoly((b - e[0]) / (1 + b * e[0])));
  } else {   /* NaN; beyond 2^60 atan x rounds to +-pi/2 */
    return a != a ? x + x : copysign(0x1.921fb54442d18p+0, x);
  }
  return copysign(r, x);
}

/* sin r = r + r^3 g(r^2), cos r = 1 - r^2/2 + r^4 h(r^2) on |r| <= pi/4 */
CMU_FM_INLINE double cmu_fmSinG(double z) {
  double g = CMU_FM_S5;
  g = CMU_FM_S4 + z * g;
  g = CMU_FM_S3 + z * g;
  g = CMU_FM_S2 + z * g;
  g = CMU_FM_S1 + z * g;
  return CMU_FM_S0 + z * g;
}

/* sin r as r (1 + z g): -0 stays -0 */
CMU_FM_INLINE double cmu_fmSinPoly(double r, double z) { return r * (1 + z * cmu_fmSinG(z)); }

CMU_FM_INLINE double cmu_fmCosPoly(double z) {
  double h = CMU_FM_C5;
  h = CMU_FM_C4 + z * h;
  h = CMU_FM_C3 + z * h;
  h = CMU_FM_C2 + z * h;
  h = CMU_FM_C1 + z * h;
  h = CMU_FM_C0 + z * h;
  return 1 - 0.5 * z + z * z * h;
}

/* x = n pi/2 + r, |r| <= pi/4 (Cody-Waite: pi/2 = P1 + P2 + P3, n P1 and n P2 exact for
 * |n| < 2^20); returns n */
CMU_FM_INLINE int cmu_fmReduce(double x, double* r) {
  int n = (int)(x * CMU_FM_2OPI + copysign(0.5, x));   /* no branch on the sign */
  double fn = n;
  *r = ((x - fn * CMU_FM_PIO2_1) - fn * CMU_FM_PIO2_2) - fn * CMU_FM_PIO2_3;
  return n;
}

CMU_FM_INLINE void cmu_sincos(double x, double* s, double* c) {
  if (fabs(x) <= 0x1.921fb54442d18p-1) {   /* |x| <= pi/4: no reduction */
    double z = x * x;
    *s = cmu_fmSinPoly(x, z);
    *c = cmu_fmCosPoly(z);
    return;
  }
  if (!(fabs(x) <= CMU_FM_TRIGMAX)) {
    *s = sin(x);
    *c = cos(x);
    return;
  }
  double r;
  int n = cmu_fmReduce(x, &r);
  double z = r * r, sr = cmu_fmSinPoly(r, z), cr = cmu_fmCosPoly(z);
  switch (n & 3) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
  }
}

CMU_FM_INLINE double cmu_sin(double x) {
  if (fabs(x) <= 0x1.921fb54442d18p-1) return cmu_fmSinPoly(x, x * x);
  if (!(fabs(x) <= CMU_FM_TRIGMAX)) return sin(x);
  double r;
  int n = cmu_fmReduce(x, &r);
  double z = r * r;
  double v = n & 1 ? cmu_fmCosPoly(z) : cmu_fmSinPoly(r, z);
  return n & 2 ? -v : v;
}

CMU_FM_INLINE double cmu_cos(double x) {
  if (fabs(x) <= 0x1.921fb54442d18p-1) return cmu_fmCosPoly(x * x);
  if (!(fabs(x) <= CMU_FM_TRIGMAX)) return cos(x);
  double r;
  int n = cmu_fmReduce(x, &r);
  double z = r * r;
  double v = n & 1 ? cmu_fmSinPoly(r, z) : cmu_fmCosPoly(z);
  return (n + 1) & 2 ? -v : v;
}

CMU_FM_INLINE double cmu_tan(double x) {
  if (x == 0) return x;   /* -0 stays -0 */
  if (fabs(x) <= 0x1.921fb54442d18p-1) {   /* |x| <= pi/4: no reduction */
    double z = x * x;
    return (x + x * z * cmu_fmSinG(z)) / cmu_fmCosPoly(z);
  }
  if (!(fabs(x) <= CMU_FM_TRIGMAX)) return tan(x);
  double r;
  int n = cmu_fmReduce(x, &r);
  /* sin r as r + r z g here: half an ulp better than r (1 + z g), the quotient needs it */
  double z = r * r, sr = r + r * z * cmu_fmSinG(z), cr = cmu_fmCosPoly(z);
  return n & 1 ? -cr / sr : sr / cr;
}

#endif /* CMU_FASTMATH_LIBM */

#endif
