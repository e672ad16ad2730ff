/* dm_driver.c - speed controller, gear choice, path-following steering, Sinus */
#include "drivman/dm_driver.h"

#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
#define RPM 0.10471975511965977   /* rad/s per rpm */

void cm_dmDrvDefaults(cmDmDrvPrm* p) {
  p->kp = 1.0;
  p->ki = 0.3;
  p->aGas = 3.0;
  p->aBrake = 9.0;
  p->aUp = 2.0;
  p->aDown = 3.0;
  p->vLead = 3.0;
  p->vStand = 0.05;
  p->holdBrake = 0.3;
  p->vCruise = 50.0 / 3.6;
  p->maxGear = 5;
  p->rotvUp = 3500 * RPM;
  p->rotvDown = 1300 * RPM;
  p->tShift = 0.3;
  p->tShiftMin = 1.0;
  p->vClutch = 3.0;
  p->clutchStart = 0.6;
  p->tPreview = 0.2;
  p->kLat = 0.5;
  p->vSoft = 1.0;
  p->wheelbase = 2.7;
  p->steerRatio = 16.0;
  p->steerMax = 540.0 * PI / 180.0;
  p->steerRateMax = 500.0 * PI / 180.0;
  p->kUnder = 0.004;
  p->understeerMax = 0.05;
}

void cm_dmDrvInit(cmDmDrv* d) {
  memset(d, 0, sizeof *d);
  cm_dmDrvDefaults(&d->prm);
  d->sinceShift = 1e9;
}

void cm_dmDrvRestart(cmDmDrv* d) {
  d->refSet = 0;
  d->holding = 0;
  d->aUpMan = 0.0;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* the gear of a manual box by engine speed; returns 1 while a shift is running */
static int gears(cmDmDrv* d, cmtDmSpd mode, double v, double rotv, double acmd, double dt,
                 cmDmInputs* o) {
  const cmDmDrvPrm* p = &d->prm;
  d->sinceShift += dt;
  if (d->shiftLeft > 0.0) {
    d->shiftLeft -= dt;
    return 1;
  }
  if (mode == CM_DM_SPD_STOP || acmd < 0.0) {
    /* braking: no up shifts; the clutch opens before the engine would stall */
    if (o->gearNo > 1 && rotv < p->rotvDown && d->sinceShift >= p->tShiftMin) {
      o->gearNo--;
      d->shiftLeft = p->tShift;
      d->sinceShift = 0.0;
      return 1;
    }
    o->clutch = o->gearNo == 1 && v < p->vClutch ? 1.0 : 0.0;
    return 0;
  }
  if (o->gearNo <= 0) {
    o->gearNo = 1;            /* moving off from neutral */
    d->sinceShift = 0.0;
  } else if (d->sinceShift >= p->tShiftMin) {
    int g = o->gearNo;
    if (rotv > p->rotvUp && g < p->maxGear) g++;
    else if (rotv < p->rotvDown && g > 1) g--;
    if (g != o->gearNo) {
      o->gearNo = g;
      d->shiftLeft = p->tShift;
      d->sinceShift = 0.0;
      return 1;
    }
  }
  /* start-up: the clutch slips, closing linearly up to vClutch */
  o->clutch = o->gearNo == 1 && v < p->vClutch ? p->clutchStart * (1.0 - v / p->vClutch) : 0.0;
  return 0;
}

void cm_dmSpeedStep(cmDmDrv* d, cmtDmSpd mode, double vt, double decel, double v, double rotv,
                    double dt, cmDmInputs* o) {
  const cmDmDrvPrm* p = &d->prm;
  if (!d->refSet) {
    d->vref = v;
    d->refSet = 1;
  }
  double old = d->vref, aff;
  if (mode == CM_DM_SPD_STOP) {
    if (d->holding) {
      d->integ = 0.0;
      o->gas = 0.0;
      o->brake = p->holdBrake;
      o->vTrgt = 0.0;
      if (isfinite(rotv) && p->maxGear > 0 && o->gearNo >= 1) o->clutch = 1.0;
      return;
    }
    d->vref = old - decel * dt > 0.0 ? old - decel * dt : 0.0;
  } else if (old < vt) {
    double up = d->aUpMan > 0.0 ? d->aUpMan : p->aUp;
    d->vref = old + up * dt < vt ? old + up * dt : vt;
  } else {
    d->vref = old - p->aDown * dt > vt ? old - p->aDown * dt : vt;
  }
  /* a reference the car cannot follow (full gas, 1000 km/h) stays near the speed */
  if (mode == CM_DM_SPD_TRACK) d->vref = clamp(d->vref, v - p->vLead, v + p->vLead);
  aff = (d->vref - old) / dt;
  if (mode == CM_DM_SPD_TRACK && fabs(aff) > (p->aUp > p->aDown ? p->aUp : p->aDown))
    aff = 0.0;                /* a jump from the vLead clamp is no demand */
  double e = d->vref - v;
  double acmd = aff + p->kp * e + d->integ;
  double hi = mode == CM_DM_SPD_STOP ? 0.0 : p->aGas;
  /* anti-windup: integrate only while the demand is not saturated in the error's direction */
  if (!((acmd >= hi && e > 0.0) || (acmd <= -p->aBrake && e < 0.0))) {
    d->integ = clamp(d->integ + p->ki * e * dt, -p->aBrake, hi);
  }
  acmd = clamp(acmd, -p->aBrake, hi);
  o->vTrgt = mode == CM_DM_SPD_STOP ? 0.0 : vt;
  o->axTrgt = acmd;
  o->vdeltaTrgt = d->vref - v;
  o->gas = acmd > 0.0 ? clamp(acmd / p->aGas, 0.0, 1.0) : 0.0;
  o->brake = acmd < 0.0 ? clamp(-acmd / p->aBrake, 0.0, 1.0) : 0.0;
  if (isfinite(rotv) && p->maxGear > 0 && gears(d, mode, v, rotv, acmd, dt, o)) {
    o->gas = 0.0;             /* shifting: gas off, clutch pressed */
    o->clutch = 1.0;
  }
  if (mode == CM_DM_SPD_STOP && d->vref <= 0.0 && fabs(v) < p->vStand) d->holding = 1;
}

static double wrapPi(double a) {
  while (a > PI) a -= 2.0 * PI;
  while (a < -PI) a += 2.0 * PI;
  return a;
}

double cm_dmPreview(const cmDmDrvPrm* p, double v) { return p->tPreview * fabs(v); }

/* atan and asin without the call for a zero argument (a straight road, a steady lane offset):
 * C11 F.10.1.1-2 (IEC 60559) fixes atan(+-0) = asin(+-0) = +-0, so the result is the same */
static double atanZ(double x) { return x == 0.0 ? x : atan(x); }
static double asinZ(double x) { return x == 0.0 ? x : asin(x); }

double cm_dmSteerStep(cmDmDrv* d, double x, double y, double yaw, double v, const cmDmPath* path,
                      double prev, double dt) {
  const cmDmDrvPrm* p = &d->prm;
  double l = cm_dmPreview(p, v);
  /* the front axle against the path: its lateral position t, the road's heading and
   * curvature there and the road's curvature l ahead of it */
  double xf = x + p->wheelbase * cos(yaw), yf = y + p->wheelbase * sin(yaw);
  double tf, head, kFront = 0.0, kRoad = 0.0;
  if (d->road) {
    double s;
    cm_roadToST(d->road, xf, yf, &s, &tf, &d->roadHint);
    cm_roadPoint(d->road, s, 0.0, NULL, NULL, NULL, &head, &kFront);
    cm_roadPoint(d->road, s + l, 0.0, NULL, NULL, NULL, NULL, &kRoad);
  } else {
    if (!d->lineSet) {
      d->lineSet = 1;
      d->x0 = x;
      d->y0 = y;
      d->psi0 = yaw;
    }
    tf = -(xf - d->x0) * sin(d->psi0) + (yf - d->y0) * cos(d->psi0);
    head = d->psi0;
  }
  /* (Hoffmann et al. 2007): heading error + atan(k e / (v + vSoft)) with e at the front
   * axle, plus the feed-forward of the path's curvature ahead (road + lane offset path) */
  double e = path->off - tf;
  /* on a circle of curvature k the body of a car whose front axle is on it turns
   * asin(wheelbase k) less than the tangent there: that part is no heading error (the road's
   * curvature only: inside a lane change the offset path's curvature changes too fast for a
   * steady state, and taking it made the double lane change worse) */
  double kF = clamp(p->wheelbase * kFront, -1.0, 1.0);
  double psiErr = wrapPi(head + atanZ(path->slope) - yaw - asinZ(kF));
  double kPath = kRoad + path->curvAhead;
  double delta = atanZ(p->wheelbase * kPath) + psiErr + atan(p->kLat * e / (fabs(v) + p->vSoft));
  /* understeer: the road wheel angle grows by U ay with ay = v^2 kappa the lateral
   * acceleration the path asks for ahead; U [rad/(m/s^2)] is learned from the lateral
   * error while the lane offset path is steady and the road curves, within
   * [0, understeerMax]; a straight road (kappa 0) needs no correction */
  double ay = v * v * kPath;
  if (p->kUnder > 0.0 && dt > 0.0 && fabs(ay) > 0.1 && path->steady) {
    d->understeer += p->kUnder * e * (ay > 0.0 ? 1.0 : -1.0) * dt;
    d->understeer = clamp(d->understeer, 0.0, p->understeerMax);
  }
  delta += d->understeer * ay;
  double sw = clamp(p->steerRatio * delta, -p->steerMax, p->steerMax);
  if (p->steerRateMax > 0.0 && dt > 0.0)
    sw = clamp(sw, prev - p->steerRateMax * dt, prev + p->steerRateMax * dt);
  return sw;
}

/* noinline: see cm_dmRampAt (drivman.c) */
__attribute__((noinline)) double cm_dmSinusAt(const cmDmSinus* s, double steer0, double tm) {
  double base = s->offset ? steer0 : 0.0;
  if (tm < s->t0) return steer0;
  double u = tm - s->t0;
  if (s->nper > 0.0 && u > s->nper * s->period) u = s->nper * s->period;
  return base + s->amp * sin(2.0 * PI * u / s->period);
}

/* noinline: see cm_dmRampAt (drivman.c) */
__attribute__((noinline)) double cm_dmSweepAt(const cmDmSweep* w, double steer0, double tm) {
  double base = w->offset ? steer0 : 0.0;
  if (tm < w->t0) return steer0;
  double u = tm - w->t0;
  if (u > w->dur) u = w->dur;
  double amp = w->amp0 + (w->amp1 - w->amp0) * u / w->dur, phi;
  if (w->expo && fabs(w->f1 - w->f0) > 1e-12 * w->f0) {
    double k = w->f1 / w->f0;
    phi = 2.0 * PI * w->f0 * w->dur * (pow(k, u / w->dur) - 1.0) / log(k);
  } else {
    phi = 2.0 * PI * (w->f0 * u + (w->f1 - w->f0) * u * u / (2.0 * w->dur));
  }
  return base + amp * sin(phi);
}
