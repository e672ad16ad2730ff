/* buffer.c - push (upper) and pull (lower) bump stops (spec 4.4, EQ 7-8). */
#include "forces.h"

#include <stdio.h>
#include <stdlib.h>

#include "forces_impl.h"

struct cmBuffer {
  int hasPush, hasPull;
  cmSuspCurve push, pull;     /* buffer compression x* -> force magnitude */
  double ampPush, ampPull;
  double x0Push, x0Pull;      /* relaxed lengths */
};

int cm_bufferNew(const cmSuspChar* push, double ampPush, double tz0Push,
                 const cmSuspChar* pull, double ampPull, double tz0Pull, cmBuffer** out,
                 char* err, size_t nerr) {
  *out = NULL;
  if (cm_suspCheckFinite(ampPush, "Buf_Push.Amplify", err, nerr) < 0 ||
      cm_suspCheckFinite(ampPull, "Buf_Pull.Amplify", err, nerr) < 0 ||
      cm_suspCheckFinite(tz0Push, "Buf_Push.tz0", err, nerr) < 0 ||
      cm_suspCheckFinite(tz0Pull, "Buf_Pull.tz0", err, nerr) < 0)
    return -1;
  cmBuffer* b = calloc(1, sizeof *b);
  if (!b) {
    if (err && nerr) snprintf(err, nerr, "out of memory");
    return -1;
  }
  if (push) {
    if (cm_suspCurveInit(&b->push, push, "push buffer", err, nerr) < 0) goto fail;
    b->hasPush = 1;
  }
  if (pull) {
    if (cm_suspCurveInit(&b->pull, pull, "pull buffer", err, nerr) < 0) goto fail;
    b->hasPull = 1;
  }
  b->ampPush = ampPush;
  b->ampPull = ampPull;
  /* the default length is -tz, so tz = tz0 is the length -tz0 */
  b->x0Push = cm_suspDefaultLength(tz0Push);
  b->x0Pull = cm_suspDefaultLength(tz0Pull);
  *out = b;
  return 0;
fail:
  cm_bufferFree(b);
  return -1;
}

void cm_bufferSetX0(cmBuffer* b, double x0Push, double x0Pull) {
  b->x0Push = x0Push;
  b->x0Pull = x0Pull;
}

/* a buffer only pushes (or only pulls): a table that extrapolates below zero
 * between x* = 0 and its first point gives no force there */
static double engaged(const cmSuspCurve* c, double xs, double* slope) {
  double f = cm_suspCurveEvalSlope(c, xs, slope);
  if (f > 0.0) return f;
  *slope = 0.0;
  return 0.0;
}

double cm_bufferForce(const cmBuffer* b, double l, double* dFdl) {
  double f = 0.0, d = 0.0, slope;
  if (b && b->hasPush) {
    double xs = b->x0Push - l;                       /* EQ 7 */
    if (xs > 0.0) {
      f += b->ampPush * engaged(&b->push, xs, &slope);
      d -= b->ampPush * slope;                       /* dx* / dl = -1 */
    }
  }
  if (b && b->hasPull) {
    double xs = l - b->x0Pull;                       /* EQ 8 */
    if (xs > 0.0) {
      f -= b->ampPull * engaged(&b->pull, xs, &slope);
      d -= b->ampPull * slope;                       /* F = -amp f, dx* / dl = +1 */
    }
  }
  if (dFdl) *dFdl = d;
  return f;
}

void cm_bufferFree(cmBuffer* b) {
  if (!b) return;
  if (b->hasPush) cm_suspCurveFree(&b->push);
  if (b->hasPull) cm_suspCurveFree(&b->pull);
  free(b);
}
