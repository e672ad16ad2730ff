/* test_fastmath_vec.c - the lane functions of core/util/vec4.h against libm, as
 * test_fastmath.c does for the scalar ones: a dense grid, random points (fixed seed) and the
 * edge cases (0, -0, subnormal, the interval limits of the atan reduction and their
 * neighbours, multiples of pi/4, the range limit, huge, inf, NaN), four different points a
 * call so that every lane is exercised; the error in ulp of the libm result must stay within
 * the bounds the header states. Also: a lane's result does not depend on its neighbours,
 * and the blends keep NaN like the scalar comparisons do. */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>

#include "lib_num.h"
#include "test.h"
#include "util/vec4.h"

static uint64_t rng = 0x2545f4914f6cdd1du;

static double urand(void) { return ln_urand(&rng); }

typedef lnWorst Worst;
/* zero signs must match too */
static void note(Worst* w, double x, double f, double ref) { ln_note(w, x, f, ref, 1); }

static int within(const char* what, const Worst* w, double bound) {
  if (getenv("CMT_FM_VERBOSE")) printf("%s: max %.3f ulp at %.17g\n", what, w->err, w->x);
  if (w->err <= bound) return 1;
  cmt_fail(__FILE__, __LINE__, "%s: %.3g ulp at x = %.17g (bound %g)", what, w->err, w->x, bound);
  return 0;
}

/* four points a call: x, -x and two others the caller gives (lanes rotate through them) */
typedef struct AtanAcc {
  Worst w;
  double pend[4];
  int n;
} AtanAcc;

static void atanFlush(AtanAcc* A) {
  if (A->n == 0) return;
  cmv4d x = cmv_set1(0);
  for (int k = 0; k < 4; k++) x[k] = A->pend[k < A->n ? k : 0];
  cmv4d r = cmv_atan(x);
  for (int k = 0; k < A->n; k++) note(&A->w, x[k], r[k], atan(x[k]));
  A->n = 0;
}

static void atanPt(AtanAcc* A, double x) {
  A->pend[A->n++] = x;
  if (A->n == 4) atanFlush(A);
  A->pend[A->n++] = -x;
  if (A->n == 4) atanFlush(A);
}

static void atan_range(void) {
  AtanAcc A = {{0, 0}, {0, 0, 0, 0}, 0};
  for (int i = 0; i <= 800000; i++) atanPt(&A, -40 + i * 1e-4);
  for (int i = 0; i < 200000; i++) {
    atanPt(&A, 4 * urand() - 2);
    atanPt(&A, pow(10, -320 + 620 * urand()));
  }
  /* the interval limits of the reduction, their neighbours; and 1/64 steps through [0, 4] */
  const double lim[] = {0.4375, 0.5, 2.4375, 0x1p60};
  for (size_t i = 0; i < sizeof lim / sizeof lim[0]; i++) {
    double b = lim[i], p = b, q = b;
    for (int j = 0; j < 50; j++) {
      atanPt(&A, p);
      atanPt(&A, q);
      p = nextafter(p, 0);
      q = nextafter(q, INFINITY);
    }
  }
  for (int k = 0; k <= 256; k++) atanPt(&A, k / 64.0);
  double edge[] = {0, DBL_MIN, DBL_MIN / 3, 4.9e-324, 1e-300, 1e-8, 1, 1e20, 1e300, DBL_MAX,
                   INFINITY};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) atanPt(&A, edge[i]);
  atanFlush(&A);
  if (!within("cmv_atan", &A.w, CMV_ULP_ATAN)) return;
  cmv4d e = cmv_atan(((cmv4d){0.0, -0.0, INFINITY, -INFINITY}));
  ENSURE(e[0] == 0 && !signbit(e[0]) && e[1] == 0 && signbit(e[1]));
  ENSURE(e[2] == atan(INFINITY) && e[3] == atan(-INFINITY));
  e = cmv_atan(((cmv4d){NAN, 5e-324, -5e-324, 1}));
  ENSURE(isnan(e[0]) && e[1] == 5e-324 && e[2] == -5e-324 && e[3] == atan(1.0));
}

typedef struct TrigWorst {
  Worst s, c, sc, t;
} TrigWorst;

typedef struct TrigAcc {
  TrigWorst w;
  double pend[4];
  int n;
} TrigAcc;

static void trigFlush(TrigAcc* A) {
  if (A->n == 0) return;
  cmv4d x = cmv_set1(0), s, c;
  for (int k = 0; k < 4; k++) x[k] = A->pend[k < A->n ? k : 0];
  cmv_sincos(x, &s, &c);
  cmv4d vs = cmv_sin(x), vc = cmv_cos(x), vt = cmv_tan(x);
  for (int k = 0; k < A->n; k++) {
    note(&A->w.s, x[k], vs[k], sin(x[k]));
    note(&A->w.c, x[k], vc[k], cos(x[k]));
    note(&A->w.sc, x[k], s[k], sin(x[k]));
    note(&A->w.sc, x[k], c[k], cos(x[k]));
    note(&A->w.t, x[k], vt[k], tan(x[k]));
  }
  A->n = 0;
}

static void trigPt(TrigAcc* A, double x) {
  A->pend[A->n++] = x;
  if (A->n == 4) trigFlush(A);
}

static void trig_range(void) {
  TrigAcc A;
  memset(&A, 0, sizeof A);
  for (int i = 0; i <= 400000; i++) trigPt(&A, -10 + i * 5e-5);
  for (int i = 0; i < 100000; i++) {
    trigPt(&A, 8 * urand() - 4);
    trigPt(&A, CMU_FM_TRIGMAX * (2 * urand() - 1));
    trigPt(&A, (urand() < 0.5 ? -1 : 1) * pow(10, -320 + 320 * urand()));
  }
  for (int k = -130000; k <= 130000; k++) {
    double b = k * (M_PI / 4);
    if (fabs(b) > CMU_FM_TRIGMAX) continue;
    trigPt(&A, b);
    trigPt(&A, nextafter(b, -INFINITY));
    trigPt(&A, nextafter(b, INFINITY));
  }
  double edge[] = {0, DBL_MIN, 4.9e-324, 1e-300, 1e-8, CMU_FM_TRIGMAX,
                   nextafter(CMU_FM_TRIGMAX, 0)};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
    trigPt(&A, edge[i]);
    trigPt(&A, -edge[i]);
  }
  /* outside the range: libm's values, lanes in and out mixed */
  double out[] = {nextafter(CMU_FM_TRIGMAX, INFINITY), 1e6, 1e22, 1e300, INFINITY};
  for (size_t i = 0; i < sizeof out / sizeof out[0]; i++) {
    trigPt(&A, out[i]);
    trigPt(&A, 0.5);
    trigPt(&A, -out[i]);
  }
  trigFlush(&A);
  if (!within("cmv_sin", &A.w.s, CMV_ULP_TRIG) || !within("cmv_cos", &A.w.c, CMV_ULP_TRIG) ||
      !within("cmv_sincos", &A.w.sc, CMV_ULP_TRIG) || !within("cmv_tan", &A.w.t, CMV_ULP_TAN))
    return;
  cmv4d x = {1e6, -1e22, INFINITY, 2.0}, s, c;
  cmv_sincos(x, &s, &c);
  cmv4d t = cmv_tan(x);
  for (int k = 0; k < 3; k++)   /* outside: exactly libm's */
    ENSURE(ln_ulpErr(s[k], sin(x[k])) == 0 && ln_ulpErr(c[k], cos(x[k])) == 0 &&
           ln_ulpErr(t[k], tan(x[k])) == 0);
  x = (cmv4d){NAN, -0.0, 0.0, -0.0};
  cmv_sincos(x, &s, &c);
  t = cmv_tan(x);
  ENSURE(isnan(s[0]) && isnan(c[0]) && isnan(t[0]));
  ENSURE(s[1] == 0 && signbit(s[1]) && t[1] == 0 && signbit(t[1]));
  ENSURE(c[1] == 1 && c[2] == 1 && !signbit(s[2]) && !signbit(t[2]));
}

static void exp_range(void) {
  Worst w = {0, 0};
  double xs[4];
  int n = 0;
  for (int i = 0; i < 1400000 + 4 * 300000 + 4 * 2000; i++) {
    double x;
    if (i < 1400000) x = -700 + i * 1e-3;                     /* dense over [-700, 700] */
    else if (i < 1400000 + 4 * 300000) x = (urand() - 0.5) * (urand() < 0.5 ? 2 : 1400);
    else {   /* around the rounding ties of n: (k + 1/2) ln 2, and the range limit */
      int j = i - 1400000 - 4 * 300000;
      double b = (j / 4 - 1000 + 0.5) * M_LN2;
      x = j % 4 == 0 ? b : j % 4 == 1 ? nextafter(b, 0) : j % 4 == 2 ? nextafter(b, 1e9) : -b;
      if (fabs(x) > CMV_EXPMAX) x = CMV_EXPMAX * (x < 0 ? -1 : 1);
    }
    xs[n++] = x;
    if (n == 4) {
      cmv4d r = cmv_exp(((cmv4d){xs[0], xs[1], xs[2], xs[3]}));
      for (int k = 0; k < 4; k++) note(&w, xs[k], r[k], exp(xs[k]));
      n = 0;
    }
  }
  if (!within("cmv_exp", &w, CMV_ULP_EXP)) return;
  cmv4d r = cmv_exp(((cmv4d){0.0, -0.0, 1e-300, -5e-324}));
  ENSURE(r[0] == 1 && r[1] == 1 && r[2] == 1 && r[3] == 1);
  /* outside: libm's, lanes in and out mixed */
  const double out[] = {700.5, -700.5, 709.7, 710, -745, -746, 1e300, INFINITY, -INFINITY, NAN};
  for (size_t i = 0; i < sizeof out / sizeof out[0]; i++) {
    r = cmv_exp(((cmv4d){0.5, out[i], -0.25, out[i]}));
    ENSURE(ln_ulpErr(r[1], exp(out[i])) == 0 && ln_ulpErr(r[3], exp(out[i])) == 0);
    ENSURE(ln_ulpErr(r[0], exp(0.5)) <= CMV_ULP_EXP && ln_ulpErr(r[2], exp(-0.25)) <= CMV_ULP_EXP);
  }
}

static int sameBits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* a lane's value is the same whatever its neighbours hold (here: values of every kind) */
static void lanes_independent(void) {
  const double xs[] = {0.3, -2.5, 1e-9, 7.0, 40.0, -0.0, 1e6, NAN, INFINITY, 0.4375};
  const int n = (int)(sizeof xs / sizeof xs[0]);
  for (int i = 0; i < n; i++) {
    cmv4d ref = cmv_set1(xs[i]);
    cmv4d ra = cmv_atan(ref), rt = cmv_tan(ref), rs, rc;
    cmv_sincos(ref, &rs, &rc);
    for (int j = 0; j < n; j++)
      for (int lane = 0; lane < 4; lane++) {
        cmv4d x = cmv_set1(xs[j]);
        x[lane] = xs[i];
        cmv4d a = cmv_atan(x), t = cmv_tan(x), s, c;
        cmv_sincos(x, &s, &c);
        ENSURE(sameBits(a[lane], ra[0]) && sameBits(t[lane], rt[0]));
        ENSURE(sameBits(s[lane], rs[0]) && sameBits(c[lane], rc[0]));
      }
  }
}

/* the packing of the paired tire kernel: cmv_lo2 takes lanes 0, 1 of each argument, dupLo /
 * dupHi repeat a half; a function of the packed pair split back gives, in lanes 0, 1, the
 * bits of the function of each argument (what lets two half-filled calls be one) */
static void pack_pairs(void) {
  cmv4d a = {1.0, 2.0, 3.0, 4.0}, b = {5.0, 6.0, 7.0, 8.0};
  cmv4d p = cmv_lo2(a, b), lo = cmv_dupLo(p), hi = cmv_dupHi(p);
  ENSURE(p[0] == 1 && p[1] == 2 && p[2] == 5 && p[3] == 6);
  ENSURE(lo[0] == 1 && lo[1] == 2 && lo[2] == 1 && lo[3] == 2);
  ENSURE(hi[0] == 5 && hi[1] == 6 && hi[2] == 5 && hi[3] == 6);
  /* lanes 2, 3 of a and b (dropped by the packing) hold other values, some out of range */
  const double xs[] = {0.3, -2.5, 1e-9, 7.0, 40.0, -0.0, 1e6, NAN, INFINITY, 0.4375, -650.0,
                       3e5, 2.4375, -1e-300};
  const int n = (int)(sizeof xs / sizeof xs[0]);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      cmv4d x = {xs[i], xs[j], xs[(i + 3) % n], xs[(j + 5) % n]};
      cmv4d y = {xs[j], xs[(i + 1) % n], xs[(i + 7) % n], xs[(j + 2) % n]};
      cmv4d q = cmv_lo2(x, y);
      cmv4d fa[4] = {cmv_atan(x), cmv_tan(x), cmv_exp(x), cmv_sin(x)};
      cmv4d fb[4] = {cmv_atan(y), cmv_tan(y), cmv_exp(y), cmv_cos(y)};
      cmv4d s, c;
      cmv_sincos(q, &s, &c);
      cmv4d fq[4] = {cmv_atan(q), cmv_tan(q), cmv_exp(q), s};
      cmv4d fqc = c;
      for (int f = 0; f < 4; f++) {
        cmv4d ra = cmv_dupLo(fq[f]), rb = cmv_dupHi(f == 3 ? fqc : fq[f]);
        for (int k = 0; k < 4; k++)
          ENSURE(sameBits(ra[k], fa[f][k & 1]) && sameBits(rb[k], fb[f][k & 1]));
      }
    }
}

/* the helpers: blends, NaN through compares, min/max operand order, sqrt, exp's lanes */
static void helpers(void) {
  cmv4d x = {-1.5, NAN, 2.0, -0.0}, z = cmv_set1(0);
  cmv4d r = cmv_sel(cmv_lt(x, z), z, x);   /* "if (x < 0) x = 0" */
  ENSURE(r[0] == 0 && isnan(r[1]) && r[2] == 2 && r[3] == 0 && signbit(r[3]));
  r = cmv_max(x, cmv_set1(1.0));
  ENSURE(r[0] == 1 && r[1] == 1 && r[2] == 2 && r[3] == 1);   /* NaN > 1 false: 1 */
  r = cmv_abs(x);
  ENSURE(r[0] == 1.5 && isnan(r[1]) && r[2] == 2 && !signbit(r[3]));
  r = cmv_copysign(cmv_set1(3.0), x);
  ENSURE(r[0] == -3 && r[2] == 3 && r[3] == -3);
  r = cmv_sqrt(((cmv4d){2.0, 0.25, 0.0, 1e300}));
  ENSURE(r[0] == sqrt(2.0) && r[1] == 0.5 && r[2] == 0 && r[3] == 1e150);
  ENSURE(cmv_any(cmv_gt(x, cmv_set1(1.9))) && !cmv_any(cmv_gt(x, cmv_set1(2.0))));
  /* the sign-bit blend of the AVX2 kernels: cmv_sel's bits for every mask of lanes all
   * set or all clear, NaN, -0 and inf kept as they are */
  cmv4d a = {NAN, -0.0, INFINITY, 1e-310}, b = {-2.0, 0.0, -INFINITY, NAN};
  for (unsigned pat = 0; pat < 16; pat++) {
    cmv4u m;
    for (int k = 0; k < 4; k++) m[k] = pat >> k & 1u ? ~0ull : 0ull;
    cmv4d r1 = cmv_sel(m, a, b), r2 = cmv_blend(m, a, b), r3 = cmv_selB(1, m, a, b);
    ENSURE(memcmp(&r1, &r2, sizeof r1) == 0 && memcmp(&r1, &r3, sizeof r1) == 0);
    for (int k = 0; k < 4; k++) ENSURE(sameBits(r2[k], pat >> k & 1u ? a[k] : b[k]));
  }
}

/* the Chk forms: in range the bits of the plain forms, and exactly the lanes out of range
 * (|x| > CMU_FM_TRIGMAX, |x| > CMV_EXPMAX, inf, NaN) or-ed into the mask, which they never
 * clear; the plain forms give libm's values there */
static void chk_forms(void) {
  const double in[] = {0.3, -2.5, 1e-9, 700.0, -0.0, 4.0e4, 0.4375, -699.9};
  const double out[] = {1e6, -1e22, INFINITY, -INFINITY, NAN, 700.5, -1e300, 2.5e5};
  for (size_t i = 0; i < 8; i++) {
    for (unsigned pat = 0; pat < 16; pat++) {   /* lanes out where pat has a bit */
      cmv4d x;
      for (int k = 0; k < 4; k++) {
        size_t j = (i + (size_t)k) % 8;
        x[k] = pat >> k & 1u ? out[j] : in[j];
      }
      cmv4u chk = {0, 0, 0, 0};
      cmv4d s, c, sp, cp;
      cmv_sincosChk(x, &s, &c, &chk);
      cmv_sincos(x, &sp, &cp);
      cmv4d t = cmv_tanChk(x, &chk), tp = cmv_tan(x);
      cmv4d s2 = cmv_sinChk(x, &chk), c2 = cmv_cosChk(x, &chk);
      cmv4u chkE = {0, 0, 0, 0};
      cmv4d e = cmv_expChk(x, &chkE), ep = cmv_exp(x);
      for (int k = 0; k < 4; k++) {
        int trigOut = !(fabs(x[k]) <= CMU_FM_TRIGMAX), expOut = !(fabs(x[k]) <= CMV_EXPMAX);
        ENSURE((chk[k] != 0) == trigOut && (chk[k] == 0 || chk[k] == ~0ull));
        ENSURE((chkE[k] != 0) == expOut && (chkE[k] == 0 || chkE[k] == ~0ull));
        if (!trigOut)
          ENSURE(sameBits(s[k], sp[k]) && sameBits(c[k], cp[k]) && sameBits(t[k], tp[k]) &&
                 sameBits(s2[k], sp[k]) && sameBits(c2[k], cp[k]));
        else
          ENSURE(ln_ulpErr(sp[k], sin(x[k])) == 0 && ln_ulpErr(tp[k], tan(x[k])) == 0);
        if (!expOut) ENSURE(sameBits(e[k], ep[k]));
        else ENSURE(ln_ulpErr(ep[k], exp(x[k])) == 0);
      }
      /* an or: a set lane stays set */
      cmv4u all = {~0ull, ~0ull, ~0ull, ~0ull};
      (void)cmv_expChk(x, &all);
      ENSURE(all[0] == ~0ull && all[1] == ~0ull && all[2] == ~0ull && all[3] == ~0ull);
    }
  }
}

const cmtTest test_fastmath_vec[] = {
    {"fastmath_vec.helpers", helpers},
    {"fastmath_vec.atan_range", atan_range},
    {"fastmath_vec.trig_range", trig_range},
    {"fastmath_vec.exp_range", exp_range},
    {"fastmath_vec.lanes_independent", lanes_independent},
    {"fastmath_vec.pack_pairs", pack_pairs},
    {"fastmath_vec.chk_forms", chk_forms},
    {NULL, NULL},
};
