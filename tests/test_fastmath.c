/* test_fastmath.c - core/util/fastmath.h against libm over each function's whole validated
 * range: a dense grid, random points (fixed seed), and the edge cases (0, -0, subnormal,
 * the table breakpoints of atan and their neighbours, multiples of pi/2 where sin/cos/tan
 * cross zero, the range limit, huge, inf, NaN). The error is counted in ulp of the libm
 * result, and the maximum must stay within the bound the header states. */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>

#include "lib_num.h"
#include "test.h"
#include "util/fastmath.h"

static uint64_t rng = 0x9e3779b97f4a7c15u;

static double urand(void) { return ln_urand(&rng); }

typedef lnWorst Worst;
static void note(Worst* w, double x, double f, double ref) { ln_note(w, x, f, ref, 0); }

static int within(const char* what, const Worst* w, double bound) {
  if (getenv("CMT_FM_VERBOSE")) printf("%s: max %.3f ulp at %.17g\n", what, w->err, w->x);
  if (w->err <= bound) return 1;
  cmt_fail(__FILE__, __LINE__, "%s: %.3g ulp at x = %.17g (bound %g)", what, w->err, w->x, bound);
  return 0;
}

static void checkAtan(Worst* w, double x) {
  note(w, x, cmu_atan(x), atan(x));
  note(w, -x, cmu_atan(-x), atan(-x));
}

static void atan_range(void) {
  Worst w = {0, 0};
  /* dense grid over [-40, 40]: every table interval, both sides of the 1/x reduction */
  for (int i = 0; i <= 800000; i++) checkAtan(&w, -40 + i * 1e-4);
  /* random: uniform in [-2, 2] and log-uniform magnitudes 1e-320 .. 1e300 */
  for (int i = 0; i < 200000; i++) {
    checkAtan(&w, 4 * urand() - 2);
    checkAtan(&w, pow(10, -320 + 620 * urand()));
  }
  /* the breakpoints k/32, the switch points (k + 1/2)/32, their neighbours, and 1/them */
  for (int k = 0; k <= 64; k++) {
    double b = k / 64.0;
    double pts[] = {b, nextafter(b, 0), nextafter(b, 2)};
    for (int j = 0; j < 3; j++) {
      checkAtan(&w, pts[j]);
      if (pts[j] > 0) checkAtan(&w, 1 / pts[j]);
    }
  }
  double edge[] = {DBL_MIN, DBL_MIN / 3, 4.9e-324, 1e-300, 1e-8, 1, 0x1p60,
                   nextafter(0x1p60, INFINITY), 1e20, 1e300, DBL_MAX};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) checkAtan(&w, edge[i]);
  if (!within("cmu_atan", &w, CMU_FM_ULP_ATAN)) return;
  /* exact cases */
  ENSURE(cmu_atan(0.0) == 0 && !signbit(cmu_atan(0.0)));
  ENSURE(cmu_atan(-0.0) == 0 && signbit(cmu_atan(-0.0)));
  ENSURE(cmu_atan(INFINITY) == atan(INFINITY));
  ENSURE(cmu_atan(-INFINITY) == atan(-INFINITY));
  ENSURE(isnan(cmu_atan(NAN)));
  ENSURE(cmu_atan(5e-324) == 5e-324);   /* atan x = x for tiny x */
}

/* one point of the trigonometric functions: sin, cos, sincos, tan */
typedef struct TrigWorst {
  Worst s, c, sc, t;
} TrigWorst;

static void checkTrig(TrigWorst* w, double x) {
  double s, c;
  note(&w->s, x, cmu_sin(x), sin(x));
  note(&w->c, x, cmu_cos(x), cos(x));
  cmu_sincos(x, &s, &c);
  note(&w->sc, x, s, sin(x));
  note(&w->sc, x, c, cos(x));
  note(&w->t, x, cmu_tan(x), tan(x));
}

static void trig_range(void) {
  TrigWorst w = {{0, 0}, {0, 0}, {0, 0}, {0, 0}};
  /* dense grid over [-10, 10] (the MF arguments are within +-pi) */
  for (int i = 0; i <= 400000; i++) checkTrig(&w, -10 + i * 5e-5);
  /* random: uniform in [-4, 4], in the whole range [-TRIGMAX, TRIGMAX], log-uniform small */
  for (int i = 0; i < 100000; i++) {
    checkTrig(&w, 8 * urand() - 4);
    checkTrig(&w, CMU_FM_TRIGMAX * (2 * urand() - 1));
    checkTrig(&w, (urand() < 0.5 ? -1 : 1) * pow(10, -320 + 320 * urand()));
  }
  /* the doubles nearest to k pi/4 (the branch and quadrant limits, and the zeros of
   * sin, cos and tan at multiples of pi/2) and their neighbours, up to TRIGMAX */
  for (int k = -130000; k <= 130000; k++) {
    double b = k * (M_PI / 4);
    if (fabs(b) > CMU_FM_TRIGMAX) continue;
    checkTrig(&w, b);
    checkTrig(&w, nextafter(b, -INFINITY));
    checkTrig(&w, nextafter(b, INFINITY));
  }
  double edge[] = {0, DBL_MIN, 4.9e-324, 1e-300, 1e-8, CMU_FM_TRIGMAX,
                   nextafter(CMU_FM_TRIGMAX, 0)};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
    checkTrig(&w, edge[i]);
    checkTrig(&w, -edge[i]);
  }
  if (!within("cmu_sin", &w.s, CMU_FM_ULP_TRIG) || !within("cmu_cos", &w.c, CMU_FM_ULP_TRIG) ||
      !within("cmu_sincos", &w.sc, CMU_FM_ULP_TRIG) || !within("cmu_tan", &w.t, CMU_FM_ULP_TAN))
    return;
  /* outside the range: libm's own values; signed zeros kept */
  double out[] = {nextafter(CMU_FM_TRIGMAX, INFINITY), 1e6, 1e22, 1e300, INFINITY};
  for (size_t i = 0; i < sizeof out / sizeof out[0]; i++) {
    for (int sg = -1; sg <= 1; sg += 2) {
      double x = sg * out[i], s, c;
      cmu_sincos(x, &s, &c);
      ENSURE(ln_ulpErr(cmu_sin(x), sin(x)) == 0 && ln_ulpErr(cmu_cos(x), cos(x)) == 0);
      ENSURE(ln_ulpErr(s, sin(x)) == 0 && ln_ulpErr(c, cos(x)) == 0);
      ENSURE(ln_ulpErr(cmu_tan(x), tan(x)) == 0);
    }
  }
  ENSURE(isnan(cmu_sin(NAN)) && isnan(cmu_cos(NAN)) && isnan(cmu_tan(NAN)));
  ENSURE(signbit(cmu_sin(-0.0)) && cmu_sin(-0.0) == 0 && signbit(cmu_tan(-0.0)));
  ENSURE(cmu_cos(0.0) == 1 && cmu_cos(-0.0) == 1);
}

/* the error measure itself: a value one ulp off counts 1, a wrong sign counts many */
static void ulp_measure(void) {
  ENSURE(ln_ulpErr(1, 1) == 0);
  ENSURE(ln_ulpErr(nextafter(1, 2), 1) == 1);
  ENSURE(ln_ulpErr(nextafter(nextafter(1, 0), 0), 1) == 1);   /* below 1 the spacing halves */
  ENSURE(ln_ulpErr(-1, 1) > 1e15);
  ENSURE(ln_ulpErr(NAN, 1) == INFINITY && ln_ulpErr(1, NAN) == INFINITY && ln_ulpErr(NAN, NAN) == 0);
  ENSURE(ln_ulpErr(INFINITY, INFINITY) == 0 && ln_ulpErr(-INFINITY, INFINITY) == INFINITY);
}

const cmtTest test_fastmath[] = {
    {"fastmath.ulp_measure", ulp_measure},
    {"fastmath.atan_range", atan_range},
    {"fastmath.trig_range", trig_range},
    {NULL, NULL},
};
