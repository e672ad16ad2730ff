/* tire_rt.c - RT-Tire, spec 10.3, from the readable tables of tireutil import.
 * Slip, floors, mirroring and relaxation are shared with MF 5.2 (tire_slip.c);
 * the combined-slip rule is written out at rtCombined and in docs/MODELS.md (RT-Tire section). */
#include "tire/tire_rt.h"

#include "tire/tire_slip.h"
#include "util/fastmath.h"

#include <math.h>
#include <string.h>

/* RT-Tire has no VXLOW: the low-speed damping fades out at the MF default, 1 m/s */
#define RT_VLOW 1.0
#define RT_EPS 1e-6          /* smallest relaxation length that counts [m] */

void cm_tireRTDefaults(cmTireRTPar* p) {
  memset(p, 0, sizeof *p);
  p->side = CM_TIRE_LEFT;
  p->muRoad = 1;
  p->sclLong = p->sclSide = p->sclAlign = 1;
  p->rollKind = CM_RT_ROLL_NONE;
}

void cm_tireRTFree(cmTireRTPar* p) {
  cmu_mapSecFree(&p->fx);
  cmu_mapSecFree(&p->fy);
  cmu_mapSecFree(&p->mz);
  p->hasFx = p->hasFy = p->hasMz = 0;
}

const char* cm_tireRTCheck(const cmTireRTPar* p) {
  if (!(p->muRoad > 0)) return "muRoad must be > 0";
  if (!(p->kinRollRadius > 0)) return "KinRollRadius must be > 0";
  if (!p->hasFx && !p->hasFy && !p->hasMz) return "no characteristic tables";
  if (p->lenLong < 0 || p->lenSide < 0 || p->lenAlign < 0)
    return "relaxation lengths must be >= 0";
  return NULL;
}

void cm_tireRTCfgDefaults(cmTireRTCfg* cfg) {
  cfg->side = CM_TIRE_LEFT;
  cfg->transient = 0;
  cfg->vMinSlip = 0.25;      /* the MF 5.2 default: one low-speed behaviour for both models */
  cfg->vMinAlpha = 0.25;
}

static double sgn(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }
static double clampAbs(double x, double lim) { return x > lim ? lim : x < -lim ? -lim : x; }

/* table value at (fz, s); outside the measured loads the force is taken
 * proportional to Fz from the nearest section (constant friction coefficient),
 * so that an unloaded tire gives exactly zero */
static double lookup(const cmuMapSec* m, int has, double fz, double s, int* hint) {
  if (!has || m->nx < 1 || !(fz > 0)) return 0;
  double lo = m->x[0], hi = m->x[m->nx - 1];
  if (fz < lo && lo > 0) return cmu_mapSecEval(m, lo, s, hint) * (fz / lo);
  if (fz > hi && hi > 0) return cmu_mapSecEval(m, hi, s, hint) * (fz / hi);
  return cmu_mapSecEval(m, fz, s, hint);
}

double cm_tireRTFx0(const cmTireRTPar* p, double fz, double kappa) {
  return lookup(&p->fx, p->hasFx, fz, kappa, NULL);
}

double cm_tireRTFy0(const cmTireRTPar* p, double fz, double alpha) {
  return lookup(&p->fy, p->hasFy, fz, alpha, NULL);
}

double cm_tireRTMz0(const cmTireRTPar* p, double fz, double alpha) {
  return lookup(&p->mz, p->hasMz, fz, alpha, NULL);
}

/* combined slip, similarity method with the resultant practical slip
 * (Pacejka, Tire and Vehicle Dynamics, 3rd ed. 2012, ch. 3, brush model at
 * combined slip: one force magnitude from the resultant slip, directed along
 * the slip vector):
 *   sx = kappa, sy = tan(alpha), s = sqrt(sx^2 + sy^2)
 *   Fx = |sx|/s * Fx0(Fz, sgn(kappa) * s)
 *   Fy = |sy|/s * Fy0(Fz, sgn(alpha) * atan(s))
 *   Mz = |sy|/s * Mz0(Fz, sgn(alpha) * atan(s))
 * which is the pure-slip table whenever one slip is zero. The *.Stiffness
 * factors scale the slip argument of their table (the initial slope). */
static void rtCombined(const cmTireRTPar* p, double kappa, double alpha, double fz, double mu,
                       cmTireOut* o, int (*hint)[2]) {
  double scale = (mu > 0 ? mu : 0) / p->muRoad;                /* road mu over muRoad */
  double sx = kappa, sy = cmu_tan(alpha);
  double s = sqrt(sx * sx + sy * sy);
  o->F[0] = o->F[1] = o->T[2] = 0;
  o->fx0 = scale * lookup(&p->fx, p->hasFx, fz, p->sclLong * kappa, hint[0]);
  o->fy0 = scale * lookup(&p->fy, p->hasFy, fz, p->sclSide * alpha, hint[1]);
  o->mz0 = scale * lookup(&p->mz, p->hasMz, fz, p->sclAlign * alpha, hint[2]);
  o->slip = kappa;
  o->alpha = alpha;
  if (!(s > 0) || !(fz > 0)) return;
  double wx = fabs(sx) / s, wy = fabs(sy) / s;
  double ae = cmu_atan(s);
  o->F[0] = scale * wx * lookup(&p->fx, p->hasFx, fz, p->sclLong * sgn(kappa) * s, hint[0]);
  o->F[1] = scale * wy * lookup(&p->fy, p->hasFy, fz, p->sclSide * sgn(alpha) * ae, hint[1]);
  o->T[2] = scale * wy * lookup(&p->mz, p->hasMz, fz, p->sclAlign * sgn(alpha) * ae, hint[2]);
}

void cm_tireRTSteady(const cmTireRTPar* p, double kappa, double alpha, double fz, double mu,
                     cmTireOut* out) {
  int hint[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  memset(out, 0, sizeof *out);
  out->F[2] = fz > 0 ? fz : 0;
  rtCombined(p, kappa, alpha, fz > 0 ? fz : 0, mu, out, hint);
}

void cm_tireRTInit(cmTireRT* t, const cmTireRTPar* p, const cmTireRTCfg* cfg) {
  memset(t, 0, sizeof *t);
  t->p = p;
  if (cfg) t->cfg = *cfg;
  else cm_tireRTCfgDefaults(&t->cfg);
}


void cm_tireRTEval(cmTireRT* t, const cmTireIn* in, cmTireOut* out) {
  const cmTireRTPar* p = t->p;
  memset(out, 0, sizeof *out);
  /* mirror tables measured for the other side: lateral inputs in, lateral outputs out */
  double m = t->cfg.side != p->side ? -1.0 : 1.0;
  double gamma = m * in->camber;
  double fz = in->fz > 0 ? in->fz : 0;

  double re = p->kinRollRadius;                       /* effective radius = KinRollRadius */
  cmTireSlip sl;
  cm_tireSlip(in, m, re, t->cfg.vMinSlip, t->cfg.vMinAlpha, &sl);
  double vx = sl.vx, vr = sl.vr, vsx = sl.vsx, vsy = sl.vsy, ax = sl.ax, vmk = sl.vmk;
  double kappa = sl.kappa, alpha = sl.alpha;
  double kappaT = kappa, alphaT = alpha, alphaM = alpha, dFxdOm = 0;

  if (t->cfg.transient && in->dt > 0 && fz > 0) {
    double h = in->dt;
    if (p->lenLong > RT_EPS) {
      /* EQ 190 sigma du/dt + |Vcx| u = -sigma Vsx */
      double sk = p->lenLong, u0 = t->u;
      t->u = cm_tireLagLong(t->u, vsx, ax, sk, h);
      /* EQ 194, with the low-speed damping below RT_VLOW (tire_slip.h) */
      kappaT = cm_tireKappaLag(t->u, u0, sk, ax, RT_VLOW, h);
      dFxdOm = cm_tireKappaLagDOm(re, sk, ax, RT_VLOW, h);   /* 0 at speed */
    }
    if (p->lenSide > RT_EPS) {
      t->v = cm_tireLagLat(t->v, vsy, ax, p->lenSide, h);
      alphaT = cmu_atan(t->v / p->lenSide);                               /* EQ 195 */
    }
    /* Mz lags with its own length (AlignTrq.Length); same equation as EQ 191 */
    if (p->lenAlign > RT_EPS) {
      t->w = cm_tireLagLat(t->w, vsy, ax, p->lenAlign, h);
      alphaM = cmu_atan(t->w / p->lenAlign);
    } else {
      alphaM = alphaT;
    }
  }
  /* spec 10.3: camber times InclinAngle2Alpha is added to the slip angle */
  alphaT += p->inclin2Alpha * gamma;
  alphaM += p->inclin2Alpha * gamma;

  out->F[2] = fz;
  rtCombined(p, kappaT, alphaT, fz, in->mu, out, t->hint);
  if (dFxdOm > 0) {
    /* the force's slope in kappa' for the implicit spin step (as MF 5.2), the table's
     * initial slope (its secant over 1e-3 of slip) in the linear range */
    const double k1 = 1e-3;
    double mu = in->mu > 0 ? in->mu : 0;
    double k0 = mu / p->muRoad * fabs(lookup(&p->fx, p->hasFx, fz, p->sclLong * k1, t->hint[0])) / k1;
    dFxdOm *= cm_tireSlopeLow(out->F[0], kappaT, k0, mu * fz);
  }
  if (alphaM != alphaT) {
    /* Mz from its own lagged angle, with the same combined-slip weight */
    cmTireOut tmp;
    memset(&tmp, 0, sizeof tmp);
    rtCombined(p, kappaT, alphaM, fz, in->mu, &tmp, t->hint);
    out->T[2] = tmp.T[2];
    out->mz0 = tmp.mz0;
  }

  /* rolling resistance, 10.3.1; it opposes the rolling direction and fades out
   * below vMinSlip so that a wheel at rest is not driven backwards */
  double rk = vr / vmk, rx = vx / vmk;
  rk = clampAbs(rk, 1);
  rx = clampAbs(rx, 1);
  switch (p->rollKind) {
  case CM_RT_ROLL_TRQLOAD: out->T[1] = -p->rollFactor * fz * re * rk; break;
  case CM_RT_ROLL_TRQVELOCITY: out->T[1] = -p->rollFactor * ax * rk; break;
  case CM_RT_ROLL_FLOAD: out->F[0] -= p->rollFactor * fz * rx; break;
  case CM_RT_ROLL_FVELOCITY: out->F[0] -= p->rollFactor * vx; break;
  default: break;
  }
  if (!(fz > 0)) out->T[1] = out->F[0] = 0;

  cm_tireSlipOut(&sl, m, re, t->u, t->v, out);
  out->dFxdOm = dFxdOm;
}
