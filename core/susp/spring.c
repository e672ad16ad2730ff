/* spring.c - suspension spring (spec 4.2, EQ 5) and the characteristic that
 * springs, dampers and buffers share. */
#include "forces.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "forces_impl.h"

struct cmSpring {
  cmSuspCurve f;              /* compression x* -> force */
  double amp;
  double l0;                  /* relaxed length x0 */
};

cmSuspChar cm_suspRate(double rate) {
  cmSuspChar c = {0, NULL, NULL, rate};
  return c;
}

cmSuspChar cm_suspTable(const double* x, const double* y, int n) {
  cmSuspChar c = {n, x, y, 0.0};
  return c;
}

int cm_suspCheckFinite(double v, const char* what, char* err, size_t nerr) {
  if (isfinite(v)) return 0;
  if (err && nerr) snprintf(err, nerr, "%s is not a finite number", what);
  return -1;
}

int cm_suspCurveInit(cmSuspCurve* c, const cmSuspChar* f, const char* what, char* err,
                     size_t nerr) {
  c->table = 0;
  c->rate = 0.0;
  c->lut.n = 0;
  c->lut.x = c->lut.y = NULL;
  c->hint = 0;
  if (f->n == 0) {
    c->rate = f->rate;
    return cm_suspCheckFinite(f->rate, what, err, nerr);
  }
  for (int i = 0; i < f->n; i++) {
    if (isfinite(f->y[i])) continue;
    if (err && nerr) snprintf(err, nerr, "%s: point %d: force is not a finite number", what, i + 1);
    return -1;
  }
  /* linear: a spring or damper line goes on beyond its last measured point */
  int k = cmu_lut1Init(&c->lut, f->x, f->y, f->n, CMU_EXTRAP_LINEAR);
  if (k == CMU_LUT_OK) {
    c->table = 1;
    return 0;
  }
  if (!err || !nerr) return -1;
  if (k == CMU_LUT_NOMEM) snprintf(err, nerr, "%s: out of memory", what);
  else if (k == CMU_LUT_EMPTY) snprintf(err, nerr, "%s: empty table", what);
  else snprintf(err, nerr, "%s: point %d: x is not finite or not greater than the previous x",
                what, k + 1);
  return -1;
}

double cm_suspCurveEval(const cmSuspCurve* c, double x, double* slope) {
  if (!c->table) {
    if (slope) *slope = c->rate;
    return c->rate * x;
  }
  if (slope) return cm_suspCurveEvalSlope(c, x, slope);
  return cmu_lut1Eval(&c->lut, x, NULL);
}

void cm_suspCurveFree(cmSuspCurve* c) {
  if (c->table) cmu_lut1Free(&c->lut);
  c->table = 0;
}

int cm_springNew(const cmSuspChar* f, double amp, double l0, cmSpring** out, char* err,
                 size_t nerr) {
  *out = NULL;
  if (cm_suspCheckFinite(amp, "Amplify", err, nerr) < 0) return -1;
  if (cm_suspCheckFinite(l0, "l0", err, nerr) < 0) return -1;
  cmSpring* s = malloc(sizeof *s);
  if (!s) {
    if (err && nerr) snprintf(err, nerr, "out of memory");
    return -1;
  }
  if (cm_suspCurveInit(&s->f, f, "spring", err, nerr) < 0) {
    free(s);
    return -1;
  }
  s->amp = amp;
  s->l0 = l0;
  *out = s;
  return 0;
}

double cm_springForce(const cmSpring* s, double l, double* dFdl) {
  if (!s) {
    if (dFdl) *dFdl = 0.0;
    return 0.0;
  }
  double slope;
  double xs = -(l - s->l0);                          /* EQ 5 */
  double f = s->amp * cm_suspCurveEvalSlope(&s->f, xs, &slope);
  if (dFdl) *dFdl = -s->amp * slope;                 /* dx* / dl = -1 */
  return f;
}

void cm_springFree(cmSpring* s) {
  if (!s) return;
  cm_suspCurveFree(&s->f);
  free(s);
}
