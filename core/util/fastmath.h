/* fastmath.h - fast elementary functions for the hot model code (the MF 5.2 tire).
 *
 * cmu_atan, cmu_sin, cmu_cos, cmu_sincos, cmu_tan: static inline, no libm call on the
 * validated range, no errno, no floating-point environment save/restore (what makes the
 * glibc versions cost 50-70 instructions a call). Constants: tools/fastmath_coef.py
 * (Chebyshev fits of degree chosen for ~1e-18 approximation error); method and error
 * budget: docs/MODELS.md "Fast elementary functions".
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

#define CMU_FM_TRIGMAX 1e5    /* |x| up to which sin/cos/tan are evaluated here */
#define CMU_FM_ULP_ATAN 2.0   /* asserted error bounds (tests/test_fastmath.c) */
#define CMU_FM_ULP_TRIG 2.0
#define CMU_FM_ULP_TAN 4.0

/* atan(k/16), k = 0..16, as hi + lo (row 0), and pi/2 - atan(k/16) (row 1) */
static const double cmu_fmAtanTab[2][17][2] = {
    {{0x0.0p+0, 0x0.0p+0},
     {0x1.ff55bb72cfdeap-5, -0x1.c934d86d23f1dp-60},
     {0x1.fd5ba9aac2f6ep-4, -0x1.cd37686760c17p-59},
     {0x1.7b97b4bce5b02p-3, 0x1.347b0b4f881cap-58},
     {0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57},
     {0x1.362773707ebccp-2, -0x1.963a544b672d8p-57},
     {0x1.6f61941e4def1p-2, -0x1.c63aae6f6e918p-56},
     {0x1.a64eec3cc23fdp-2, -0x1.24dec1b50b7ffp-56},
     {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},
     {0x1.0657e94db30d0p-1, -0x1.d5b495f6349e6p-56},
     {0x1.1e00babdefeb4p-1, -0x1.928df287a668fp-58},
     {0x1.345f01cce37bbp-1, 0x1.1021137c71102p-55},
     {0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56},
     {0x1.5d58987169b18p-1, 0x1.0028e4bc5e7cap-57},
     {0x1.700a7c5784634p-1, -0x1.8c34d25aadef6p-56},
     {0x1.819d0b7158a4dp-1, -0x1.bf76229d3b917p-56},
     {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}},
    {{0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54},
     {0x1.82250768ac529p+0, -0x1.e78c96d05afcbp-58},
     {0x1.7249faa996a21p+0, 0x1.a8cc1e7480c68p-54},
     {0x1.62acbeaca61b8p+0, 0x1.c6ac9f134fa91p-60},
     {0x1.5368c951e9cfdp+0, -0x1.96f47948a99f1p-54},
     {0x1.4495d86823225p+0, 0x1.4d29adbab2a62p-54},
     {0x1.3647503caf55cp+0, 0x1.17e21d9a42c9ap-55},
     {0x1.288bfa3512419p+0, 0x1.8e684e7a2281bp-56},
     {0x1.1b6e192ebbe44p+0, 0x1.b1b466a88828ep-54},
     {0x1.0ef3c09d694b0p+0, 0x1.8fcf88aed2e80p-54},
     {0x1.031f57e54adbep+0, 0x1.338b4259c0270p-54},
     {0x1.efe068bba2275p-1, 0x1.24a3b2e61a70bp-55},
     {0x1.dac670561bb4fp-1, 0x1.a2b7f222f65e2p-55},
     {0x1.c6e6d2171bf18p-1, 0x1.f4ba8d3373e1bp-55},
     {0x1.b434ee31013fdp-1, -0x1.0520d0701d877p-55},
     {0x1.a2a25f172cfe4p-1, -0x1.d700509dad6cep-56},
     {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}}};

/* atan t = t + t^3 g(t^2) on |t| <= 1/32 */
#define CMU_FM_A0 -0x1.555555555554ap-2
#define CMU_FM_A1 0x1.99999998dfb88p-3
#define CMU_FM_A2 -0x1.24923a9e77a75p-3
#define CMU_FM_A3 0x1.c662795501790p-4

/* atan x: |x| > 1 as pi/2 - atan(1/|x|); then the nearest c = k/16 and
 * atan a = atan c + atan t, t = (a - c) / (1 + a c), |t| <= 1/32 (a - c is exact) */
static inline double cmu_atan(double x) {
  double a = fabs(x);
  if (!(a <= 0x1p60)) return a != a ? x + x : copysign(0x1.921fb54442d18p+0, x);
  int inv = a > 1;
  if (inv) a = 1 / a;
  int k = (int)(a * 16 + 0.5);
  double c = k * 0.0625;
  double t = (a - c) / (1 + a * c);
  double z = t * t;
  double p = t + t * z * (CMU_FM_A0 + z * (CMU_FM_A1 + z * (CMU_FM_A2 + z * CMU_FM_A3)));
  const double* e = cmu_fmAtanTab[inv][k];
  double r = inv ? e[0] + (e[1] - p) : e[0] + (e[1] + p);
  return copysign(r, x);
}

/* sin r = r + r^3 g(r^2), cos r = 1 - r^2/2 + r^4 h(r^2) on |r| <= pi/4 */
static inline double cmu_fmSinPoly(double r, double z) {
  return r + r * z * (-0x1.5555555555555p-3 +
                      z * (0x1.1111111110bb2p-7 +
                           z * (-0x1.a01a019e83aaep-13 +
                                z * (0x1.71de37968a100p-19 +
                                     z * (-0x1.ae600b02b6262p-26 + z * 0x1.5e0b19f8b1451p-33)))));
}

static inline double cmu_fmCosPoly(double z) {
  return 1 - 0.5 * z +
         z * z * (0x1.5555555555555p-5 +
                  z * (-0x1.6c16c16c16967p-10 +
                       z * (0x1.a01a019f4eb01p-16 +
                            z * (-0x1.27e4fa17da09ep-22 +
                                 z * (0x1.1eeb68e93b64cp-29 + z * -0x1.907da367a37cbp-37)))));
}

/* x = n pi/2 + r, |r| <= pi/4 (Cody-Waite: pi/2 = P1 + P2 + P3, n P1 and n P2 exact for
 * |n| < 2^20); returns n */
static inline int cmu_fmReduce(double x, double* r) {
  int n = (int)(x * 0x1.45f306dc9c883p-1 + (x >= 0 ? 0.5 : -0.5));
  double fn = n;
  *r = ((x - fn * 0x1.921fb54400000p+0) - fn * 0x1.0b4611a600000p-34) - fn * 0x1.3198a2e037073p-69;
  return n;
}

static inline void cmu_sincos(double x, double* s, double* c) {
  if (fabs(x) <= 0x1.921fb54442d18p-1) {   /* |x| <= pi/4: no reduction */
    double z = x * x;
    *s = fabs(x) < 0x1p-26 ? x : cmu_fmSinPoly(x, z);   /* sin x = x there, and -0 stays -0 */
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

static inline double cmu_sin(double x) {
  if (fabs(x) <= 0x1.921fb54442d18p-1) return fabs(x) < 0x1p-26 ? x : cmu_fmSinPoly(x, x * x);
  if (!(fabs(x) <= CMU_FM_TRIGMAX)) return sin(x);
  double r;
  int n = cmu_fmReduce(x, &r);
  double z = r * r;
  double v = n & 1 ? cmu_fmCosPoly(z) : cmu_fmSinPoly(r, z);
  return n & 2 ? -v : v;
}

static inline double cmu_cos(double x) {
  if (fabs(x) <= 0x1.921fb54442d18p-1) return cmu_fmCosPoly(x * x);
  if (!(fabs(x) <= CMU_FM_TRIGMAX)) return cos(x);
  double r;
  int n = cmu_fmReduce(x, &r);
  double z = r * r;
  double v = n & 1 ? cmu_fmSinPoly(r, z) : cmu_fmCosPoly(z);
  return (n + 1) & 2 ? -v : v;
}

static inline double cmu_tan(double x) {
  if (fabs(x) < 0x1p-26) return x;          /* tan x = x there, and -0 stays -0 */
  if (!(fabs(x) <= CMU_FM_TRIGMAX)) return tan(x);
  double r;
  int n = cmu_fmReduce(x, &r);
  double z = r * r, sr = cmu_fmSinPoly(r, z), cr = cmu_fmCosPoly(z);
  return n & 1 ? -cr / sr : sr / cr;
}

#endif
