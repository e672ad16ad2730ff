/* tire_slip.c - slip, relaxation and mirroring shared by the tire kinds */
#include "tire/tire_slip.h"

#include <math.h>

#include "util/fastmath.h"

static double clampAbs(double x, double lim) { return x > lim ? lim : x < -lim ? -lim : x; }

void cm_tireSlip(const cmTireIn* in, double m, double re, double vMinSlip, double vMinAlpha,
                 cmTireSlip* s) {
  s->vx = in->vP[0];
  s->vy = m * in->vP[1];
  s->vr = re * in->omega;                                                 /* EQ 106 */
  s->vsx = s->vx - s->vr;                                                 /* EQ 101 */
  s->vsy = s->vy;                                                         /* EQ 103 */
  /* |Vcx| with a floor: no division by zero at rest, sign-correct when reversing */
  s->ax = fabs(s->vx);
  s->vmk = vMinSlip > CM_TIRE_VFLOOR ? vMinSlip : CM_TIRE_VFLOOR;
  s->vma = vMinAlpha > CM_TIRE_VFLOOR ? vMinAlpha : CM_TIRE_VFLOOR;
  s->kappa = -s->vsx / (s->ax > s->vmk ? s->ax : s->vmk);                 /* EQ 102 */
  s->tanAlpha = s->vsy / (s->ax > s->vma ? s->ax : s->vma);
  s->alpha = cmu_atan(s->tanAlpha);                                       /* EQ 104, EQ 105 */
}

/* implicit Euler, so that the lags are stable at any speed */
double cm_tireLagLong(double u, double vsx, double ax, double sigma, double h) {
  return clampAbs((u - h * vsx) / (1 + h * ax / sigma), CM_TIRE_MAXSLIP * sigma);
}

double cm_tireLagLat(double v, double vsy, double ax, double sigma, double h) {
  return clampAbs((v + h * vsy) / (1 + h * ax / sigma), CM_TIRE_MAXSLIP * sigma);
}

double cm_tireKappaLag(double u, double u0, double sigma, double ax, double vlow, double h) {
  double k = u / sigma;                                                   /* EQ 194 */
  if (ax < vlow) k += CM_TIRE_TAULOW * (1 - ax / vlow) * (u - u0) / h / sigma;
  return k;
}

double cm_tireKappaLagDOm(double re, double sigma, double ax, double vlow, double h) {
  if (!(ax < vlow)) return 0.0;
  /* u = (u0 - h (vx - re omega)) / (1 + h ax / sigma) */
  double dudom = h * re / (1 + h * ax / sigma);
  return dudom / sigma * (1 + CM_TIRE_TAULOW * (1 - ax / vlow) / h);
}

double cm_tireSlopeLow(double fx, double kappa, double k0, double fpeak) {
  double ka = fabs(kappa), f = fabs(fx) > fpeak ? fabs(fx) : fpeak;
  return ka * k0 > f ? f / ka : k0;
}

void cm_tireSlipOut(const cmTireSlip* s, double m, double re, double u, double v, cmTireOut* out) {
  out->slipSS = s->kappa;
  out->alphaSS = m * s->alpha;
  out->alpha = m * out->alpha;
  out->vsx = s->vsx;
  out->vsy = m * s->vsy;
  out->vBelt = s->vr;
  out->re = re;
  out->u = u;
  out->v = m * v;
  out->F[1] *= m;
  out->fy0 *= m;
  out->T[0] *= m;
  out->T[2] *= m;
  out->mz0 *= m;
}
