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
} cmSuspCurve;

/* copy f into c; 0, or -1 with a message in err ("what" names the curve) */
int cm_suspCurveInit(cmSuspCurve* c, const cmSuspChar* f, const char* what, char* err,
                     size_t nerr);
/* f(x), and df/dx in *slope (may be NULL) */
double cm_suspCurveEval(const cmSuspCurve* c, double x, double* slope);
void cm_suspCurveFree(cmSuspCurve* c);

/* finite amplification factors, lengths, ...; 0 ok, -1 with the message */
int cm_suspCheckFinite(double v, const char* what, char* err, size_t nerr);

#endif
