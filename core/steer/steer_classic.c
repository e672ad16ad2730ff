/* steer_classic.c - the steering ratio, the steer-by-angle model "Classic"
 * (spec 7.1.1, 7.2.2: EQ 26, EQ 29, Fig. 7.2) and the Steer.* quantities (12.4) */
#include "steer/steer.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846
#define DEG2RAD (PI / 180.0)
#define RAD2DEG (180.0 / PI)

void cm_steerParDefaults(cmSteerPar* p) {
  memset(p, 0, sizeof *p);
  p->kind = CMS_CLASSIC;
  p->rack2stwhl = 100.0;
  p->amplify = 1.0;
}

/* steering wheel angle [rad] at which the rack reaches q (linear extension outside) */
static double angleOf(const cmSteer* s, double q) {
  if (s->map.n == 0) return q * s->rack2stwhl;
  const double *x = s->map.x, *y = s->map.y;
  int n = s->map.n;
  for (int k = 0; k + 1 < n; k++) {
    double lo = fmin(y[k], y[k + 1]), hi = fmax(y[k], y[k + 1]);
    if (q >= lo && q <= hi)
      return (x[k] + (q - y[k]) * (x[k + 1] - x[k]) / (y[k + 1] - y[k])) * DEG2RAD;
  }
  double a0 = x[0] + (q - y[0]) * (x[1] - x[0]) / (y[1] - y[0]);
  if (a0 <= x[0]) return a0 * DEG2RAD;
  return (x[n - 1] + (q - y[n - 1]) * (x[n - 1] - x[n - 2]) / (y[n - 1] - y[n - 2])) * DEG2RAD;
}

int cm_steerInit(cmSteer* s, const cmSteerPar* p, char* msg, size_t nmsg) {
  memset(s, 0, sizeof *s);
  s->kind = p->kind;
  if (p->nmap == 0) {
    if (!isfinite(p->rack2stwhl) || p->rack2stwhl == 0.0) {
      snprintf(msg, nmsg, "steering ratio %g must be finite and not 0", p->rack2stwhl);
      return -1;
    }
    s->rack2stwhl = p->rack2stwhl;
  } else {
    if (p->nmap < 2 || !p->mapAng || !p->mapQ) {
      snprintf(msg, nmsg, "steering ratio table needs at least 2 rows");
      return -1;
    }
    for (int k = 0; k < p->nmap; k++) {
      if (!isfinite(p->mapQ[k])) {
        snprintf(msg, nmsg, "row %d: rack travel is not a finite number", k);
        return -1;
      }
    }
    int rc = cmu_lut1Init(&s->map, p->mapAng, p->mapQ, p->nmap, CMU_EXTRAP_LINEAR);
    if (rc != CMU_LUT_OK) {
      if (rc >= 0)
        snprintf(msg, nmsg, "row %d: angle %g is not finite or not greater than the previous",
                 rc, p->mapAng[rc]);
      else
        snprintf(msg, nmsg, "out of memory");
      cm_steerFree(s);
      return -1;
    }
  }
  s->wheelI = p->wheelI;
  s->wheelD = p->wheelD;
  s->rackMass = p->rackMass;
  s->rackD = p->rackD;
  s->rackTravel = p->rackTravel;
  s->amplify = p->amplify;
  s->angLo = -INFINITY;
  s->angHi = INFINITY;
  if (p->kind != CMS_TORQUE) return 0;

  const double par[6] = {p->wheelI, p->wheelD, p->rackMass, p->rackD, p->rackTravel, p->amplify};
  for (int k = 0; k < 6; k++) {
    if (!isfinite(par[k]) || (k < 4 && par[k] < 0.0)) {
      snprintf(msg, nmsg, "torque model parameter %g must be finite%s", par[k],
               k < 4 ? " and >= 0" : "");
      cm_steerFree(s);
      return -1;
    }
  }
  /* EQ 28 divides by the ratio: it must not be flat anywhere */
  for (int k = 0; k + 1 < s->map.n; k++) {
    if ((s->map.y[k + 1] - s->map.y[k]) * (s->map.y[1] - s->map.y[0]) <= 0.0) {
      snprintf(msg, nmsg, "row %d: the steer-by-torque model needs a strictly monotonic "
               "rack travel table", k + 1);
      cm_steerFree(s);
      return -1;
    }
  }
  if (p->wheelI <= 0.0 && p->rackMass <= 0.0) {
    snprintf(msg, nmsg, "steer-by-torque model needs Wheel.I > 0 or Rack.mass > 0");
    cm_steerFree(s);
    return -1;
  }
  if (p->rackTravel > 0.0) {
    double a = angleOf(s, p->rackTravel), b = angleOf(s, -p->rackTravel);
    s->angLo = fmin(a, b);
    s->angHi = fmax(a, b);
  }
  return 0;
}

void cm_steerFree(cmSteer* s) { cmu_lut1Free(&s->map); }

double cm_steerRack(cmSteer* s, double ang, double* i) {
  if (s->map.n == 0) {
    if (i) *i = 1.0 / s->rack2stwhl;
    return ang / s->rack2stwhl;                               /* EQ 29 */
  }
  double deg = ang * RAD2DEG;
  if (i) *i = cmu_lut1Slope(&s->map, deg, &s->hint) * RAD2DEG;  /* m/deg -> m/rad */
  return cmu_lut1Eval(&s->map, deg, &s->hint);
}

void cm_steerIFInit(cmSteerIF* sif) { memset(sif, 0, sizeof *sif); }

int cm_steerClassicEval(cmSteer* s, cmSteerIF* sif) {
  if (!isfinite(sif->Ang) || !isfinite(sif->AngVel) || !isfinite(sif->AngAcc) ||
      !isfinite(sif->L.Frc) || !isfinite(sif->R.Frc))
    return -1;
  double i;
  double q = cm_steerRack(s, sif->Ang, &i);
  sif->SteerBy = CMS_STEERBY_ANGLE;
  /* Fig. 7.2: q_L = q_R, velocities and accelerations through i (EQ 26) */
  cmSteerIFLR* side[2] = {&sif->L, &sif->R};
  for (int k = 0; k < 2; k++) {
    side[k]->q = q;
    side[k]->qp = sif->AngVel * i;
    side[k]->qpp = sif->AngAcc * i;
    side[k]->iSteer2q = i;
  }
  sif->TrqStatic = i * (sif->L.Frc + sif->R.Frc);               /* T_H,S, Fig. 7.2 */
  return 0;
}

int cm_steerEval(cmSteer* s, cmSteerIF* sif, double dt) {
  return s->kind == CMS_TORQUE ? cm_steerTorqueEval(s, sif, dt) : cm_steerClassicEval(s, sif);
}

int cm_steerAddQuants(cmDict* d, cmSteerIF* sif) {
  struct {
    const char* name;
    const char* unit;
    double* p;
  } q[] = {
      {"Steer.L.Frc", "N", &sif->L.Frc},       {"Steer.L.Inert", "kg", &sif->L.Inert},
      {"Steer.L.iSteer2q", "m/rad", &sif->L.iSteer2q}, {"Steer.L.q", "m", &sif->L.q},
      {"Steer.L.qp", "m/s", &sif->L.qp},       {"Steer.L.qpp", "m/s^2", &sif->L.qpp},
      {"Steer.R.Frc", "N", &sif->R.Frc},       {"Steer.R.Inert", "kg", &sif->R.Inert},
      {"Steer.R.iSteer2q", "m/rad", &sif->R.iSteer2q}, {"Steer.R.q", "m", &sif->R.q},
      {"Steer.R.qp", "m/s", &sif->R.qp},       {"Steer.R.qpp", "m/s^2", &sif->R.qpp},
      {"Steer.WhlAng", "rad", &sif->Ang},      {"Steer.WhlVel", "rad/s", &sif->AngVel},
      {"Steer.WhlAcc", "rad/s^2", &sif->AngAcc}, {"Steer.WhlTrq", "Nm", &sif->Trq},
      {"Steer.WhlTrqStatic", "Nm", &sif->TrqStatic},
  };
  int rc = cm_dictAdd(d, "Steer.SteerBy", "", CM_QINT, &sif->SteerBy);
  if (rc < 0) return rc;
  for (size_t k = 0; k < sizeof q / sizeof q[0]; k++) {
    rc = cm_dictAdd(d, q[k].name, q[k].unit, CM_QDOUBLE, q[k].p);
    if (rc < 0) return rc;
  }
  return CM_DICT_OK;
}
