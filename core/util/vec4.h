/* vec4.h - four double lanes (GCC/clang vector extensions) and branch-free elementary
 * functions on them, for the batched tire model (core/tire/tire_mf52.c evaluates up to four
 * MF 5.2 tires in one pass, one tire a lane).
 *
 * Every operation is lane-wise IEEE double arithmetic (no FMA: ISO C mode implies
 * -ffp-contract=off, and the AVX2 clone of the kernel does not enable FMA), so a lane's
 * result does not depend on the other lanes nor on the instruction set the compiler picked
 * (SSE2: two 2-lane instructions per operation; AVX2: one): lane k of a four-tire batch and
 * a one-tire call give the same bits.
 *
 * Masks are lane vectors of all-ones / all-zeros (what a vector compare yields); C has no
 * vector ?:, so a choice is cmv_sel(mask, a, b), a bitwise blend. NaN compares false, as in
 * the scalar code: cmv_sel(cmv_lt(x, 0), 0, x) keeps a NaN like "if (x < 0) x = 0".
 *
 * Accuracy, measured against libm by tests/test_fastmath_vec.c (dense grid, random points,
 * edge cases 0, -0, subnormal, interval limits, huge, inf, NaN), in ulp of the libm result:
 *   cmv_atan             all doubles within CMV_ULP_ATAN (0, -0, +-inf exact, NaN propagates)
 *   cmv_sincos/sin/cos   |x| <= CMU_FM_TRIGMAX within CMV_ULP_TRIG, libm (per lane) outside
 *   cmv_tan              |x| <= CMU_FM_TRIGMAX within CMV_ULP_TAN, libm outside
 *   cmv_exp              |x| <= CMV_EXPMAX within CMV_ULP_EXP, libm outside
 *   cmv_sqrt             correctly rounded (per lane; (v)sqrtpd with -fno-math-errno)
 * Method: docs/MODELS.md, tire chapter, "Evaluation cost: identities and fast elementary
 * functions"; constants: tools/fastmath_coef.py. CMU_FASTMATH_LIBM (tests/test_tire_libm.c)
 * makes every function libm's, lane by lane. */
#ifndef CMSIM_UTIL_VEC4_H
#define CMSIM_UTIL_VEC4_H

#include <math.h>
#include <string.h>

#include "util/fastmath.h"

#if !defined(__GNUC__)
#error "util/vec4.h needs the GCC/clang vector extensions"
#endif

/* the functions here are all inlined: GCC's note that a 32-byte vector passed by value
 * without AVX has another ABI does not apply (no such call exists). GCC and clang emit it at
 * the call sites, so it stays off for the rest of a file that includes this header. */
#pragma GCC diagnostic ignored "-Wpsabi"

/* no contraction to FMA: a lane's bits must not depend on the instruction set (GCC: ISO C
 * mode implies -ffp-contract=off; clang's default "on" would contract on an FMA target) */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

typedef double cmv4d __attribute__((vector_size(32)));
typedef unsigned long long cmv4u __attribute__((vector_size(32)));   /* masks, bit patterns */
typedef long long cmv4i __attribute__((vector_size(32)));            /* the same, signed */

#define CMV_INLINE static inline __attribute__((always_inline))

/* The functions take their vector arguments by pointer (name_), and a macro of the plain
 * name passes each argument as a one-element compound literal: GCC prints a note ("the ABI
 * for passing parameters with 32-byte alignment has changed in GCC 4.6") for every file
 * that defines a function with a 32-byte vector parameter when AVX is off, and no pragma
 * silences it. All of it is inlined, so the code is the same as with value parameters.
 * (A literal with commas as an argument needs its own parentheses: cmv_atan(((cmv4d){...})).) */

#define CMV_ULP_ATAN 2.0    /* asserted error bounds (tests/test_fastmath_vec.c) */
#define CMV_ULP_TRIG 2.0
#define CMV_ULP_TAN 4.0
#define CMV_ULP_EXP 1.0

CMV_INLINE cmv4d cmv_set1(double x) { return (cmv4d){x, x, x, x}; }
/* from / to four doubles at any alignment (the lane blocks live in the caller's structs) */
CMV_INLINE cmv4d cmv_load(const double* p) {
  cmv4d v;
  memcpy(&v, p, sizeof v);
  return v;
}
CMV_INLINE void cmv_store_(double* p, const cmv4d* v_p) {
  cmv4d v = *v_p;
  memcpy(p, &v, sizeof v);
}
#define cmv_store(p, v) cmv_store_((p), (const cmv4d[1]){(v)})

CMV_INLINE cmv4u cmv_gt_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4u)(a > b);
}
#define cmv_gt(a, b) cmv_gt_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
CMV_INLINE cmv4u cmv_ge_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4u)(a >= b);
}
#define cmv_ge(a, b) cmv_ge_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
CMV_INLINE cmv4u cmv_lt_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4u)(a < b);
}
#define cmv_lt(a, b) cmv_lt_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
CMV_INLINE cmv4u cmv_le_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4u)(a <= b);
}
#define cmv_le(a, b) cmv_le_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
CMV_INLINE cmv4u cmv_eq_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4u)(a == b);
}
#define cmv_eq(a, b) cmv_eq_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
CMV_INLINE cmv4u cmv_ne_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4u)(a != b);
}
#define cmv_ne(a, b) cmv_ne_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})

/* m ? a : b per lane */
CMV_INLINE cmv4d cmv_sel_(const cmv4u* m_p, const cmv4d* a_p, const cmv4d* b_p) {
  cmv4u m = *m_p;
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4d)(((cmv4u)a & m) | ((cmv4u)b & ~m));
}
#define cmv_sel(m, a, b) \
  cmv_sel_((const cmv4u[1]){(m)}, (const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
/* m ? a : b per lane by the sign bit of m: the value of cmv_sel for a mask (each lane all
 * bits or none). For AVX2 code only: there one vblendvpd where cmv_sel takes three
 * operations (where m is a compare in view; else one more to make the sign a mask); without
 * SSE4.1 GCC lowers it lane by lane. cmv_selB(bl, ...): cmv_blend if the constant bl, else
 * cmv_sel (a kernel compiled twice passes bl 1 in its AVX2 copy). */
CMV_INLINE cmv4d cmv_blend_(const cmv4u* m_p, const cmv4d* a_p, const cmv4d* b_p) {
  cmv4i m = (cmv4i)*m_p;
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  cmv4d r;
  for (int k = 0; k < 4; k++) r[k] = m[k] < 0 ? a[k] : b[k];
  return r;
}
#define cmv_blend(m, a, b) \
  cmv_blend_((const cmv4u[1]){(m)}, (const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
#define cmv_selB(bl, m, a, b) ((bl) ? cmv_blend((m), (a), (b)) : cmv_sel((m), (a), (b)))
/* m ? a : +0 per lane, and m ? +0 : a */
CMV_INLINE cmv4d cmv_and_(const cmv4u* m_p, const cmv4d* a_p) {
  cmv4u m = *m_p;
  cmv4d a = *a_p;
  return (cmv4d)((cmv4u)a & m);
}
#define cmv_and(m, a) cmv_and_((const cmv4u[1]){(m)}, (const cmv4d[1]){(a)})
CMV_INLINE cmv4d cmv_andnot_(const cmv4u* m_p, const cmv4d* a_p) {
  cmv4u m = *m_p;
  cmv4d a = *a_p;
  return (cmv4d)((cmv4u)a & ~m);
}
#define cmv_andnot(m, a) cmv_andnot_((const cmv4u[1]){(m)}, (const cmv4d[1]){(a)})
/* any lane of m set */
CMV_INLINE int cmv_any_(const cmv4u* m_p) {
  cmv4u m = *m_p;
  return (m[0] | m[1] | m[2] | m[3]) != 0;
}
#define cmv_any(m) cmv_any_((const cmv4u[1]){(m)})

/* the rows a, b, c, d of a 4 x 4 matrix replaced by its columns (data moves only) */
CMV_INLINE void cmv_transpose(cmv4d* a, cmv4d* b, cmv4d* c, cmv4d* d) {
  cmv4d t0 = __builtin_shufflevector(*a, *b, 0, 4, 2, 6);   /* a0 b0 a2 b2 */
  cmv4d t1 = __builtin_shufflevector(*a, *b, 1, 5, 3, 7);   /* a1 b1 a3 b3 */
  cmv4d t2 = __builtin_shufflevector(*c, *d, 0, 4, 2, 6);
  cmv4d t3 = __builtin_shufflevector(*c, *d, 1, 5, 3, 7);
  *a = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  *b = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  *c = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  *d = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

/* Two half-filled calls as one (the paired tire kernel): lanes 0, 1 of a and of b packed
 * into one vector [a0 a1 b0 b1], and a result's halves repeated, [r0 r1 r0 r1] and
 * [r2 r3 r2 r3] (data moves only: one vinsertf128 / vperm2f128 with AVX2, register
 * moves with SSE2). Every lane function of this header is lane-wise - a lane's result is
 * the same whatever the other lanes hold or which lane it sits in - so f(cmv_lo2(a, b))
 * split back gives the bits of f(a) and f(b) in lanes 0, 1. */
CMV_INLINE cmv4d cmv_lo2_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return __builtin_shufflevector(a, b, 0, 1, 4, 5);
}
#define cmv_lo2(a, b) cmv_lo2_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
CMV_INLINE cmv4d cmv_dupLo_(const cmv4d* r_p) {
  cmv4d r = *r_p;
  return __builtin_shufflevector(r, r, 0, 1, 0, 1);
}
#define cmv_dupLo(r) cmv_dupLo_((const cmv4d[1]){(r)})
CMV_INLINE cmv4d cmv_dupHi_(const cmv4d* r_p) {
  cmv4d r = *r_p;
  return __builtin_shufflevector(r, r, 2, 3, 2, 3);
}
#define cmv_dupHi(r) cmv_dupHi_((const cmv4d[1]){(r)})

#define CMV_SIGN 0x8000000000000000ull
CMV_INLINE cmv4d cmv_abs_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  return (cmv4d)((cmv4u)x & ~CMV_SIGN);
}
#define cmv_abs(x) cmv_abs_((const cmv4d[1]){(x)})
/* |a| with the sign bit of b */
CMV_INLINE cmv4d cmv_copysign_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  return (cmv4d)(((cmv4u)a & ~CMV_SIGN) | ((cmv4u)b & CMV_SIGN));
}
#define cmv_copysign(a, b) cmv_copysign_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
/* x with its sign flipped where the sign bit of s is set */
CMV_INLINE cmv4d cmv_xorsign_(const cmv4d* x_p, const cmv4u* s_p) {
  cmv4d x = *x_p;
  cmv4u s = *s_p;
  return (cmv4d)((cmv4u)x ^ (s & CMV_SIGN));
}
#define cmv_xorsign(x, s) cmv_xorsign_((const cmv4d[1]){(x)}, (const cmv4u[1]){(s)})
/* a > b ? a : b and a < b ? a : b, the operand order of the scalar "x > y ? x : y" (b where
 * either is NaN or both are zeros): the semantics of the x86 (v)maxpd / (v)minpd, which GCC
 * and clang emit for this per-lane form (one instruction; a compare and a blend otherwise) */
CMV_INLINE cmv4d cmv_max_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  cmv4d r;
  for (int k = 0; k < 4; k++) r[k] = a[k] > b[k] ? a[k] : b[k];
  return r;
}
#define cmv_max(a, b) cmv_max_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})
CMV_INLINE cmv4d cmv_min_(const cmv4d* a_p, const cmv4d* b_p) {
  cmv4d a = *a_p;
  cmv4d b = *b_p;
  cmv4d r;
  for (int k = 0; k < 4; k++) r[k] = a[k] < b[k] ? a[k] : b[k];
  return r;
}
#define cmv_min(a, b) cmv_min_((const cmv4d[1]){(a)}, (const cmv4d[1]){(b)})

/* correctly rounded per lane; with -fno-math-errno the loop becomes (v)sqrtpd */
CMV_INLINE cmv4d cmv_sqrt_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  cmv4d r;
  for (int k = 0; k < 4; k++) r[k] = sqrt(x[k]);
  return r;
}
#define cmv_sqrt(x) cmv_sqrt_((const cmv4d[1]){(x)})

/* polynomials by Estrin's scheme: c0 + c1 z + ... in pairs and powers z^2, z^4, z^8, so the
 * dependent chain is ~7 operations long instead of Horner's 2 a coefficient (the lane
 * kernels are bound by latency, not by the number of operations) */
CMV_INLINE cmv4d cmv_poly6_(const cmv4d* z_p, double c0, double c1, double c2, double c3,
                            double c4, double c5) {
  cmv4d z = *z_p;
  cmv4d z2 = z * z;
  cmv4d p01 = c0 + c1 * z, p23 = c2 + c3 * z, p45 = c4 + c5 * z;
  return (p01 + p23 * z2) + p45 * (z2 * z2);
}
#define cmv_poly6(z, c0, c1, c2, c3, c4, c5) \
  cmv_poly6_((const cmv4d[1]){(z)}, (c0), (c1), (c2), (c3), (c4), (c5))
CMV_INLINE cmv4d cmv_poly11_(const cmv4d* z_p, const double c[11]) {
  cmv4d z = *z_p;
  cmv4d z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  cmv4d q0 = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
  cmv4d q1 = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
  cmv4d q2 = (c[8] + c[9] * z) + c[10] * z2;
  return (q0 + q1 * z4) + q2 * z8;
}
#define cmv_poly11(z, c) cmv_poly11_((const cmv4d[1]){(z)}, (c))

#ifdef CMU_FASTMATH_LIBM
/* libm lane by lane (the reference build of tests/test_tire_libm.c) */
CMV_INLINE cmv4d cmv_atan_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  cmv4d r;
  for (int k = 0; k < 4; k++) r[k] = atan(x[k]);
  return r;
}
#define cmv_atan(x) cmv_atan_((const cmv4d[1]){(x)})
CMV_INLINE void cmv_sincos_(const cmv4d* x_p, cmv4d* s, cmv4d* c) {
  cmv4d x = *x_p;
  for (int k = 0; k < 4; k++) {
    (*s)[k] = sin(x[k]);
    (*c)[k] = cos(x[k]);
  }
}
#define cmv_sincos(x, s, c) cmv_sincos_((const cmv4d[1]){(x)}, (s), (c))
CMV_INLINE cmv4d cmv_tan_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  cmv4d r;
  for (int k = 0; k < 4; k++) r[k] = tan(x[k]);
  return r;
}
#define cmv_tan(x) cmv_tan_((const cmv4d[1]){(x)})
CMV_INLINE cmv4d cmv_exp_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  cmv4d r;
  for (int k = 0; k < 4; k++) r[k] = exp(x[k]);
  return r;
}
#define cmv_exp(x) cmv_exp_((const cmv4d[1]){(x)})
#else

/* atan t = t + t^3 g(t^2) on |t| <= 7/16, g = A0 + z A1 + ... + z^10 A10 */
#define CMV_A0 -0x1.5555555555554p-2
#define CMV_A1 0x1.9999999998863p-3
#define CMV_A2 -0x1.24924923b09bfp-3
#define CMV_A3 0x1.c71c71366bfc2p-4
#define CMV_A4 -0x1.745cff64fb1e8p-4
#define CMV_A5 0x1.3b1161c0261b4p-4
#define CMV_A6 -0x1.10ed20cc03917p-4
#define CMV_A7 0x1.df0bad09fa62cp-5
#define CMV_A8 -0x1.9c616e7e61a95p-5
#define CMV_A9 0x1.35dd3ba3a06adp-5
#define CMV_A10 -0x1.1f7e7048b0a6fp-6

/* atan x, branch-free: a = |x| falls in one of three intervals, and with
 * atan a = atan c + atan t, t = (a - c)/(1 + a c):
 *   a < 7/16              c = 0    t = a
 *   7/16 <= a < 39/16     c = 1    t = (a - 1)/(a + 1)   (-9/23 <= t < 23/55)
 *   39/16 <= a            c = inf  t = -1/a              (atan a = pi/2 + atan(-1/a))
 * so |t| < 7/16 for one polynomial; every lane computes its candidate by masks (0 or 1
 * added, a or 1 chosen) and adds atan c as hi + lo. a - 1 is exact for a >= 1/2 (Sterbenz),
 * rounded below: with the rounding of a + 1 and of the quotient the error stays within
 * CMV_ULP_ATAN (the five-interval reduction with exact numerators, 1 ulp, cost 40 more
 * operations a call). inf gives t = -0 and pi/2; NaN compares false: t = NaN/1 stays NaN. */
CMV_INLINE cmv4d cmv_atan_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  cmv4d a = cmv_abs(x);
  cmv4u m1 = cmv_ge(a, cmv_set1(0.4375)), m2 = cmv_ge(a, cmv_set1(2.4375));
  /* with c1 = 1 (a >= 7/16) or 0 and c2 = 1 (a >= 39/16) or 0, in as few operations as the
   * blends they replace would take (each exact): numerator (a, not where c2) - c1 (a, a - 1,
   * -1), denominator c1 a + (1 - c2) (1, a + 1, a), atan c = (c1 + c2) pi/4 as hi + lo
   * (0, pi/4, pi/2: the products by 0, 1, 2 are exact) */
  cmv4d c1 = cmv_and(m1, cmv_set1(1.0));
  cmv4d num = cmv_andnot(m2, a) - c1;
  cmv4d den = cmv_and(m1, a) + cmv_andnot(m2, cmv_set1(1.0));
  cmv4d n4 = c1 + cmv_and(m2, cmv_set1(1.0));
  cmv4d hi = n4 * 0x1.921fb54442d18p-1, lo = n4 * 0x1.1a62633145c07p-55;
  cmv4d t = num / den, z = t * t;
  static const double A[11] = {CMV_A0, CMV_A1, CMV_A2, CMV_A3, CMV_A4, CMV_A5,
                               CMV_A6, CMV_A7, CMV_A8, CMV_A9, CMV_A10};
  cmv4d g = cmv_poly11(z, A);
  /* atan c + t + t z g, smallest terms first; c = 0 gives (t z g + 0) + t, never -0; the
   * sign of x set on the nonnegative result */
  cmv4d r = hi + ((t * z * g + lo) + t);
  return (cmv4d)((cmv4u)r | ((cmv4u)x & CMV_SIGN));
}
#define cmv_atan(x) cmv_atan_((const cmv4d[1]){(x)})

/* x = n pi/2 + r, |r| <= pi/4 (slightly more at the rounding ties): n is x 2/pi rounded by
 * adding 1.5 2^52 (round to nearest, valid for |x| < 2^51), whose low bits are n mod 4;
 * Cody-Waite as the scalar cmu_fmReduce (exact products for |n| < 2^20). Returns r, *q the
 * bit patterns holding n in their low bits. */
CMV_INLINE cmv4d cmv_fmReduce_(const cmv4d* x_p, cmv4u* q) {
  cmv4d x = *x_p;
  cmv4d y = x * CMU_FM_2OPI + 0x1.8p52;
  cmv4d fn = y - 0x1.8p52;
  *q = (cmv4u)y;
  return ((x - fn * CMU_FM_PIO2_1) - fn * CMU_FM_PIO2_2) - fn * CMU_FM_PIO2_3;
}
#define cmv_fmReduce(x, q) cmv_fmReduce_((const cmv4d[1]){(x)}, (q))

CMV_INLINE cmv4d cmv_fmSinG_(const cmv4d* z_p) {
  cmv4d z = *z_p;
  return cmv_poly6(z, CMU_FM_S0, CMU_FM_S1, CMU_FM_S2, CMU_FM_S3, CMU_FM_S4, CMU_FM_S5);
}
#define cmv_fmSinG(z) cmv_fmSinG_((const cmv4d[1]){(z)})

CMV_INLINE cmv4d cmv_fmCosPoly_(const cmv4d* z_p) {
  cmv4d z = *z_p;
  cmv4d h = cmv_poly6(z, CMU_FM_C0, CMU_FM_C1, CMU_FM_C2, CMU_FM_C3, CMU_FM_C4, CMU_FM_C5);
  return 1.0 - 0.5 * z + z * z * h;
}
#define cmv_fmCosPoly(z) cmv_fmCosPoly_((const cmv4d[1]){(z)})

/* lanes out of the range (|x| > TRIGMAX, inf, NaN): libm, lane by lane (never in the model) */
CMV_INLINE cmv4u cmv_fmOut_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  return ~cmv_le(cmv_abs(x), cmv_set1(CMU_FM_TRIGMAX));
}
#define cmv_fmOut(x) cmv_fmOut_((const cmv4d[1]){(x)})

/* sin and cos: quadrant n mod 4 picks (sin r, cos r), (cos r, -sin r), (-sin r, -cos r),
 * (-cos r, sin r); sin r as r (1 + z g), so -0 stays -0 */
CMV_INLINE void cmv_sincosChkB_(const cmv4d* x_p, cmv4d* s, cmv4d* c, cmv4u* chk,
                                const int bl) {
  cmv4d x = *x_p;
  cmv4u q;
  cmv4d r = cmv_fmReduce(x, &q), z = r * r;
  cmv4d sr = r * (1.0 + z * cmv_fmSinG(z)), cr = cmv_fmCosPoly(z);
  cmv4u odd = -(q & 1);
  *s = cmv_xorsign(cmv_selB(bl, odd, cr, sr), q << 62);
  *c = cmv_xorsign(cmv_selB(bl, odd, sr, cr), (q + 1) << 62);
  cmv4u out = cmv_fmOut(x);
  if (chk) *chk |= out;
  else if (cmv_any(out))
    for (int k = 0; k < 4; k++)
      if (out[k]) {
        (*s)[k] = sin(x[k]);
        (*c)[k] = cos(x[k]);
      }
}
#define cmv_sincosChkB(x, s, c, chk, bl) \
  cmv_sincosChkB_((const cmv4d[1]){(x)}, (s), (c), (chk), (bl))
#define cmv_sincosChk(x, s, c, chk) cmv_sincosChkB((x), (s), (c), (chk), 0)

/* tan: sin r / cos r, or -cos r / sin r in the odd quadrants; sin r as r + r z g (half an
 * ulp better for the quotient, as cmu_tan); 0 and -0 returned as they are */
CMV_INLINE cmv4d cmv_tanChkB_(const cmv4d* x_p, cmv4u* chk, const int bl) {
  cmv4d x = *x_p;
  cmv4u q;
  cmv4d r = cmv_fmReduce(x, &q), z = r * r;
  cmv4d sr = r + r * z * cmv_fmSinG(z), cr = cmv_fmCosPoly(z);
  cmv4u odd = -(q & 1);
  cmv4d t = cmv_selB(bl, odd, -cr, sr) / cmv_selB(bl, odd, sr, cr);
  t = cmv_selB(bl, cmv_eq(x, cmv_set1(0)), x, t);
  cmv4u out = cmv_fmOut(x);
  if (chk) *chk |= out;
  else if (cmv_any(out))
    for (int k = 0; k < 4; k++)
      if (out[k]) t[k] = tan(x[k]);
  return t;
}
#define cmv_tanChkB(x, chk, bl) cmv_tanChkB_((const cmv4d[1]){(x)}, (chk), (bl))
#define cmv_tanChk(x, chk) cmv_tanChkB((x), (chk), 0)

/* exp r = 1 + r + r^2/2 + r^3 g(r) on |r| <= ln2/2, g = E0 + r E1 + ... + r^10 E10 */
#define CMV_E0 0x1.5555555555555p-3
#define CMV_E1 0x1.5555555555556p-5
#define CMV_E2 0x1.1111111111111p-7
#define CMV_E3 0x1.6c16c16c162c3p-10
#define CMV_E4 0x1.a01a01a019b21p-13
#define CMV_E5 0x1.a01a01a6e1e2ap-16
#define CMV_E6 0x1.71de3a590a1cap-19
#define CMV_E7 0x1.27e4db46cddd1p-22
#define CMV_E8 0x1.ae64342a69544p-26
#define CMV_E9 0x1.1f7340dbc337ep-29
#define CMV_E10 0x1.61b2f90b0b0a6p-33
#define CMV_LN2HI 0x1.62e42fefa3800p-1   /* 42 bits: n LN2HI exact for |n| < 2^11 */
#define CMV_LN2LO 0x1.ef35793c76730p-45
#define CMV_LOG2E 0x1.71547652b82fep+0
#define CMV_EXPMAX 700.0                 /* |x| beyond: libm, lane by lane */

/* exp x = 2^n exp r, n = x log2(e) rounded (by adding 1.5 2^52), r = x - n ln2 with ln2 in
 * two parts (Cody-Waite); 2^n built in the exponent bits, |n| <= 1010 so never subnormal.
 * |x| > CMV_EXPMAX, inf and NaN: libm */
CMV_INLINE cmv4d cmv_expChk_(const cmv4d* x_p, cmv4u* chk) {
  cmv4d x = *x_p;
  cmv4d y = x * CMV_LOG2E + 0x1.8p52;
  cmv4d fn = y - 0x1.8p52;
  cmv4d r = (x - fn * CMV_LN2HI) - fn * CMV_LN2LO;
  static const double E[11] = {CMV_E0, CMV_E1, CMV_E2, CMV_E3, CMV_E4, CMV_E5,
                               CMV_E6, CMV_E7, CMV_E8, CMV_E9, CMV_E10};
  cmv4d g = cmv_poly11(r, E);
  cmv4d e = 1.0 + (r + r * r * (0.5 + r * g));
  cmv4u n = (cmv4u)y - (cmv4u)cmv_set1(0x1.8p52);   /* n, two's complement */
  e *= (cmv4d)((n + 1023u) << 52);
  cmv4u out = ~cmv_le(cmv_abs(x), cmv_set1(CMV_EXPMAX));
  if (chk) *chk |= out;
  else if (cmv_any(out))
    for (int k = 0; k < 4; k++)
      if (out[k]) e[k] = exp(x[k]);
  return e;
}
#define cmv_expChk(x, chk) cmv_expChk_((const cmv4d[1]){(x)}, (chk))

#endif /* CMU_FASTMATH_LIBM */

/* The range check of sin/cos/tan/exp: the plain names (chk NULL) give lanes out of range
 * to libm at once, a cmv_any test a call. The Chk forms with a mask chk instead OR the
 * lanes out of range into *chk and leave them as the polynomial gave them (garbage): a
 * kernel that calls many of them tests its mask once at the end and, where a lane was out,
 * evaluates again with the plain forms (in range both give the same bits). */
#ifdef CMU_FASTMATH_LIBM
#define cmv_sincosChk(x, s, c, chk) ((void)(chk), cmv_sincos((x), (s), (c)))
#define cmv_sincosChkB(x, s, c, chk, bl) ((void)(bl), cmv_sincosChk((x), (s), (c), (chk)))
#define cmv_tanChk(x, chk) ((void)(chk), cmv_tan(x))
#define cmv_tanChkB(x, chk, bl) ((void)(bl), cmv_tanChk((x), (chk)))
#define cmv_expChk(x, chk) ((void)(chk), cmv_exp(x))
#else
#define cmv_sincos(x, s, c) cmv_sincosChk((x), (s), (c), NULL)
#define cmv_tan(x) cmv_tanChk((x), NULL)
#define cmv_exp(x) cmv_expChk((x), NULL)
#endif

CMV_INLINE cmv4d cmv_sinChkB_(const cmv4d* x_p, cmv4u* chk, const int bl) {
  cmv4d x = *x_p;
  cmv4d s, c;
  cmv_sincosChkB(x, &s, &c, chk, bl);
  return s;
}
#define cmv_sinChkB(x, chk, bl) cmv_sinChkB_((const cmv4d[1]){(x)}, (chk), (bl))
#define cmv_sinChk(x, chk) cmv_sinChkB((x), (chk), 0)
#define cmv_sin(x) cmv_sinChk((x), NULL)

CMV_INLINE cmv4d cmv_cosChkB_(const cmv4d* x_p, cmv4u* chk, const int bl) {
  cmv4d x = *x_p;
  cmv4d s, c;
  cmv_sincosChkB(x, &s, &c, chk, bl);
  return c;
}
#define cmv_cosChkB(x, chk, bl) cmv_cosChkB_((const cmv4d[1]){(x)}, (chk), (bl))
#define cmv_cosChk(x, chk) cmv_cosChkB((x), (chk), 0)
#define cmv_cos(x) cmv_cosChk((x), NULL)

#endif
