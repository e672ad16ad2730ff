/* damper.c - suspension damper (spec 4.3, EQ 6): separate push and pull
 * characteristics, both defined in the first quadrant. */
#include "forces.h"

#include <stdio.h>
#include <stdlib.h>

#include "forces_impl.h"

struct cmDamper {
  int hasPush, hasPull;
  cmSuspCurve push, pull;     /* |ldot| -> force magnitude */
  double ampPush, ampPull;
};

int cm_damperNew(const cmSuspChar* push, double ampPush, const cmSuspChar* pull,
                 double ampPull, cmDamper** out, char* err, size_t nerr) {
  *out = NULL;
  if (cm_suspCheckFinite(ampPush, "Damp_Push.Amplify", err, nerr) < 0) return -1;
  if (cm_suspCheckFinite(ampPull, "Damp_Pull.Amplify", err, nerr) < 0) return -1;
  cmDamper* d = calloc(1, sizeof *d);
  if (!d) {
    if (err && nerr) snprintf(err, nerr, "out of memory");
    return -1;
  }
  if (push) {
    if (cm_suspCurveInit(&d->push, push, "damper push", err, nerr) < 0) goto fail;
    d->hasPush = 1;
  }
  if (pull) {
    if (cm_suspCurveInit(&d->pull, pull, "damper pull", err, nerr) < 0) goto fail;
    d->hasPull = 1;
  }
  d->ampPush = ampPush;
  d->ampPull = ampPull;
  *out = d;
  return 0;
fail:
  cm_damperFree(d);
  return -1;
}

/* EQ 6 with the first-quadrant tables: pull (getting longer) pulls the ends
 * together (F < 0), push (getting shorter) pushes them apart (F > 0) */
double cm_damperForce(const cmDamper* d, double ldot, double* dFdv) {
  double slope = 0.0, f = 0.0;
  if (d && ldot > 0.0) {
    if (d->hasPull) f = -d->ampPull * cm_suspCurveEvalSlope(&d->pull, ldot, &slope);
    slope *= -d->ampPull;
  } else if (d) {
    if (d->hasPush) f = d->ampPush * cm_suspCurveEvalSlope(&d->push, -ldot, &slope);
    slope *= -d->ampPush;                            /* d(-ldot)/dldot = -1 */
  }
  if (dFdv) *dFdv = slope;
  return f;
}

void cm_damperFree(cmDamper* d) {
  if (!d) return;
  if (d->hasPush) cm_suspCurveFree(&d->push);
  if (d->hasPull) cm_suspCurveFree(&d->pull);
  free(d);
}
