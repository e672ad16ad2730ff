/* trailer_hitch.c - the hitch (spec 11.6): the default spring-damper from the masses and the
 * step, and the kinds Ball, BallDamp, BallFric (Trapez's bars are in trailer.c, where both
 * bodies' points are at hand); docs/MODELS.md "Trailer, Hitch" */
#include "trailer/trailer.h"

#include <math.h>

void cm_hitchDefaults(double mCar, double mTrailer, double dt, double* c, double* k) {
  double meff = fmin(mCar, mTrailer) / 10.0;
  double w = 0.2 / dt;
  *c = meff * w * w;
  *k = 2.0 * 0.7 * sqrt(*c * meff);
}

void cm_hitchForce(const cmHitchPrm* h, const double dp[3], const double dv[3], const double dw[3],
                   double dt, double F[3], double T[3], int* stick) {
  for (int i = 0; i < 3; i++) F[i] = h->c * dp[i] + h->k * dv[i];
  if (h->kind == CM_HITCH_BALLDAMP)
    for (int i = 0; i < 3; i++) T[i] = -h->dampKonst * dw[i];
  else T[0] = T[1] = T[2] = 0.0;
  if (h->kind == CM_HITCH_BALLFRIC) {
    /* friction pads pressed with FNorm on the ball: about the vertical, while sticking, a
     * stiff rotational damper that takes a quarter of the relative yaw rate out per step
     * (the reduced yaw inertia of trailer about the hitch - its mass scaled by Adjust - and
     * car: Izz = 1 / (1 / (Adjust I_tr) + 1 / I_car)); a quarter keeps the explicit,
     * one-step-late coupling stable. Above the static limit myH FNorm r it slides with
     * myG FNorm r against the relative yaw rate. */
    double Ir = 1.0 / (1.0 / (h->adjust * h->Izz) + 1.0 / h->IzzCar);
    double treq = -0.25 * Ir * dw[2] / dt;
    double tH = h->myH * h->fNorm * CM_HITCH_RBALL, tG = h->myG * h->fNorm * CM_HITCH_RBALL;
    if (fabs(treq) <= tH) {
      T[2] = treq;
      *stick = 1;
    } else {
      T[2] = dw[2] > 0 ? -tG : tG;
      *stick = 0;
    }
  }
}
