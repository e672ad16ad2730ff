/* trailer_brake.c - the trailer's brakes (spec 11.7): none, Overrun, Overrun1 */
#include "trailer/trailer.h"

#include <math.h>

double cm_trBrakeAlpha(const cmTrBrakePrm* b, double dt) {
  return b->delay > 0 ? 1.0 - exp(-dt / b->delay) : 1.0;
}

double cm_trBrakeStep(const cmTrBrakePrm* b, double fb, double fpush, double alpha) {
  if (b->kind == CM_TRBRAKE_NONE) return 0.0;
  double target = fpush > b->fmin ? b->ratio * (fpush - b->fmin) : 0.0;
  if (!(b->delay > 0)) return target;
  return fb + (target - fb) * alpha;
}

double cm_trBrakeTorque(const cmTrBrakePrm* b, double fb, int nw, double R0, double om) {
  /* the total brake force at the contact points, shared equally, times the radius */
  double f = fb / nw;
  /* Overrun1: the device presses the pads with that force; they brake with the sliding
   * friction myG, a wheel that stands still is held up to the static friction myH */
  if (b->kind == CM_TRBRAKE_OVERRUN1) f *= om == 0.0 ? b->myH : b->myG;
  return f * R0;
}
