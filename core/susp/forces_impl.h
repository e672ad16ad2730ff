/* forces_impl.h - private to core/susp: the characteristic shared by the
 * spring, damper, buffer (a 1-D table or a line through the origin). */
#ifndef CMSIM_FORCES_IMPL_H
#define CMSIM_FORCES_IMPL_H

#include <stddef.h>

#include "susp/forces.h"
#include "util/table.h"

typedef struct cmSuspCurve {
  int table;                  /* 1: lut, 0: rate * x */
  double rate;
  cmuLut1 lut;                /* extrapolated linearly: the last segment's rate holds on */
  /* the segment of the last evaluation: a cache written by the evaluation although the
   * element is const there (any value gives the same result; an element belongs to one
   * car, evaluated by one thread) */
  int hint;
} cmSuspCurve;

/* copy f into c; 0, or -1 with a message in err ("what" names the curve) */
int cm_suspCurveInit(cmSuspCurve* c, const cmSuspChar* f, const char* what, char* err,
                     size_t nerr);
/* f(x), and df/dx in *slope (may be NULL) */
double cm_suspCurveEval(const cmSuspCurve* c, double x, double* slope);
/* the same with slope (not NULL), the hinted segment of a table tried inline: the bits of
 * cmu_lut1EvalSlope (one segment, the same weight and slope) */
static inline double cm_suspCurveEvalSlope(const cmSuspCurve* c, double x, double* slope) {
  if (!c->table) {
    *slope = c->rate;
    return c->rate * x;
  }
  const cmuLut1* t = &c->lut;
  if (t->n < 2) return cmu_lut1EvalSlope(t, x, NULL, slope);
  int* h = (int*)&c->hint;    /* the cache (see above): the object itself is not const */
  const int i = cmu_lut1SegHint(t, x, h);
  *slope = cmu_lut1SlopeOnSeg(t, i, x);
  return cmu_lut1OnSeg(t, i, x);
}
void cm_suspCurveFree(cmSuspCurve* c);

/* finite amplification factors, lengths, ...; 0 ok, -1 with the message */
int cm_suspCheckFinite(double v, const char* what, char* err, size_t nerr);

#endif
