/* test_driver.c - Sinus, VelControl/Driver speed control, Stop, gears, lateral Driver
 * against simple plants simulated here (issue 7) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "drivman/drivman.h"
#include "dva.h"
#include "read_drivman.h"
#include "road/road.h"
#include "test.h"

#define DT 0.01
#define D2R 0.017453292519943295
#define PI 3.14159265358979323846

/* the plant: a point mass (speed) and a kinematic bicycle (pose, rear axle reference) */
typedef struct Plant {
  double vx, tx, ty, yaw, dist, rotv;
  double ax;
  int gearbox;                /* 1: rotv from the gear, drive force by the ratio */
  double under;               /* [rad/(m/s^2)] understeer of the bicycle (0: kinematic) */
  int floatVx;                /* Car.vx registered as a float (vxf, set from vx each cycle) */
  float vxf;
} Plant;

typedef struct Rig {
  cmiDiag dg;
  cmiFile* f;
  cmDrivMan* dm;
  cmDict* dict;
  cmDva* dva;
  Plant p;
  int end;
  char err[400], endmsg[200];
  long cycle;
  int both;                   /* cycles with gas and brake > 0 */
} Rig;

static const double ratio[6] = {0, 3.6, 2.1, 1.4, 1.0, 0.8};

/* 0 built and resolved; -1 read error; -2 resolve error or warning; floatVx: Car.vx is a
 * float quantity */
static int rigNewF(Rig* r, const char* text, int gearbox, int floatVx) {
  memset(r, 0, sizeof *r);
  cmi_diagInit(&r->dg);
  r->p.gearbox = gearbox;
  r->p.floatVx = floatVx;
  if (cmi_readMem("tr", text, strlen(text), &r->dg, &r->f) < 0) return -1;
  if (cmi_buildDrivMan(r->f, &r->dm, &r->dg) < 0) return -1;
  r->dict = cm_dictNew();
  r->dva = cm_dvaNew(0);
  if (cm_kindDrivMan.reg(r->dm, r->dict, "", r->err, sizeof r->err) < 0) return -2;
  cm_dictAdd(r->dict, "Car.Distance", "m", CM_QDOUBLE, &r->p.dist);
  if (floatVx) cm_dictAdd(r->dict, "Car.vx", "m/s", CM_QFLOAT, &r->p.vxf);
  else cm_dictAdd(r->dict, "Car.vx", "m/s", CM_QDOUBLE, &r->p.vx);
  cm_dictAdd(r->dict, "Car.tx", "m", CM_QDOUBLE, &r->p.tx);
  cm_dictAdd(r->dict, "Car.ty", "m", CM_QDOUBLE, &r->p.ty);
  cm_dictAdd(r->dict, "Car.Yaw", "rad", CM_QDOUBLE, &r->p.yaw);
  if (gearbox) cm_dictAdd(r->dict, "PT.Engine.rotv", "rad/s", CM_QDOUBLE, &r->p.rotv);
  if (cm_dmResolve(r->dm, r->dict, r->dva, r->err, sizeof r->err) != 0) return -2;
  if (cm_kindDrivMan.start(r->dm, r->err, sizeof r->err) < 0) return -2;
  return 0;
}

static int rigNew(Rig* r, const char* text, int gearbox) { return rigNewF(r, text, gearbox, 0); }

static void rigFree(Rig* r) {
  cm_dmFree(r->dm);
  cm_dvaFree(r->dva);
  cm_dictFree(r->dict);
  cmi_free(r->f);
  cmi_diagFree(&r->dg);
}

/* a = kg gas - kb brake - c v - d v^2; with a gearbox the drive scales with the ratio and
 * is cut by the clutch; the brake cannot make the car go backwards */
static void plantStep(Plant* p, const cmDmInputs* o) {
  double drive = 3.0 * o->gas;
  if (p->gearbox) {
    int g = o->gearNo >= 1 && o->gearNo <= 5 ? o->gearNo : 0;
    drive = 1.2 * o->gas * ratio[g] * (1.0 - o->clutch);
    p->rotv = g ? fmax(p->vx / 0.3 * ratio[g] * 3.5, 80.0) : 80.0;
  }
  /* in the reverse gear the same point mass mirrored: u = -vx */
  double sg = o->gearNo < 0 ? -1.0 : 1.0, u = sg * p->vx;
  double a = drive - 8.0 * o->brake - 0.01 * u - 0.0004 * u * u;
  double v = u + a * DT;
  if (u >= 0.0 && v < 0.0 && drive < 8.0 * o->brake) v = 0.0;
  if (u == 0.0 && a < 0.0) v = 0.0;
  p->ax = (sg * v - p->vx) / DT;
  p->vx = sg * v;
  /* kinematic bicycle: wheelbase 2.7 m, steering ratio 16; an understeering one loses
   * under * ay of road wheel angle, ay = v^2 curvature of the kinematic path */
  double delta = o->steerAng / 16.0;
  if (p->under > 0.0) {
    double k0 = tan(delta) / 2.7;
    delta = atan(2.7 * k0 / (1.0 + p->under * p->vx * p->vx / 2.7));
  }
  p->tx += p->vx * cos(p->yaw) * DT;
  p->ty += p->vx * sin(p->yaw) * DT;
  p->yaw += p->vx * tan(delta) / 2.7 * DT;
  p->dist += fabs(p->vx) * DT;
}

static void rigStep(Rig* r) {
  cmStepCtx ctx = {(double)r->cycle * DT, DT, r->cycle, r->err, sizeof r->err, &r->end,
                   r->endmsg, sizeof r->endmsg};
  r->p.vxf = (float)r->p.vx;
  cm_kindDrivMan.calc(r->dm, &ctx);
  cm_dvaApply(r->dva, r->dict, CM_DVA_DM);
  if (r->dm->out.gas > 0.0 && r->dm->out.brake > 0.0) r->both++;
  plantStep(&r->p, &r->dm->out);
  r->cycle++;
}

static void rigTo(Rig* r, double t) {
  while ((double)r->cycle * DT <= t + 1e-9 && !r->end) rigStep(r);
}

/* the sine with dwell of ESC_SineWithDwell: 0.75 periods, dwell, 0.25 periods back */
static void t_sinus(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 3\n"
                    "DrivMan.0.TimeLimit = 1.071\n"
                    "DrivMan.0.LatDyn = Sinus $A=170 time 1.428 0.0 0.75 abs 0 0\n"
                    "DrivMan.1.TimeLimit = 0.5\nDrivMan.1.LatDyn = Step 0 0 0.5 offset 0\n"
                    "DrivMan.2.TimeLimit = 0.357\n"
                    "DrivMan.2.LatDyn = Sinus 170 time 1.428 0.0 0.25 offset 1 0\n", 0) == 0);
  rigTo(&r, 0.2);
  ENSURE_NEAR(r.dm->out.steerAng, 170 * D2R * sin(2 * PI * 0.2 / 1.428), 1e-9);
  rigTo(&r, 0.36);                                     /* the peak is at 0.357 s */
  ENSURE_NEAR(r.dm->out.steerAng, 170 * D2R * sin(2 * PI * 0.36 / 1.428), 1e-9);
  ENSURE(r.dm->out.steerAng > 169.9 * D2R);
  rigTo(&r, 1.07);
  ENSURE_NEAR(r.dm->out.steerAng, -170 * D2R, 2e-4);
  rigTo(&r, 1.5);                                      /* dwell */
  ENSURE(r.dm->manNo == 1);
  ENSURE_NEAR(r.dm->out.steerAng, 170 * D2R * sin(2 * PI * 1.07 / 1.428), 1e-9);
  rigTo(&r, 1.92);                                     /* starts at 1.58: tm 0.34 */
  ENSURE(r.dm->manNo == 2);
  double a0 = 170 * D2R * sin(2 * PI * 1.07 / 1.428);
  ENSURE_NEAR(r.dm->out.steerAng, a0 + 170 * D2R * sin(2 * PI * 0.34 / 1.428), 1e-9);
  ENSURE(fabs(r.dm->out.steerAng) < 0.01);
  rigFree(&r);
  /* by hand: delay, end after nper, freq, the 7-token form */
  cmDmSinus s = {0, 10 * D2R, 2.0, 0.5, 1.25, };
  ENSURE_NEAR(cm_dmSinusAt(&s, 0.3, 0.4), 0.3, 0);     /* before t0: the start angle */
  ENSURE_NEAR(cm_dmSinusAt(&s, 0.3, 1.0), 10 * D2R * sin(PI * 0.5), 1e-12);
  ENSURE_NEAR(cm_dmSinusAt(&s, 0.3, 9.0), 10 * D2R, 1e-12);   /* 1.25 periods: holds */
  ENSURE(rigNew(&r, "DrivMan.nDMan = 2\nDrivMan.0.TimeLimit = 1\n"
                    "DrivMan.0.LatDyn = Sinus 20 freq 0.5 0 0 abs 0 0\n"
                    "DrivMan.1.LatDyn = Sinus 4 5.0 0.0 0.5 abs 1\n", 0) == 0);
  ENSURE_NEAR(r.dm->man[0].sinus.period, 2.0, 1e-12);
  ENSURE_NEAR(r.dm->man[1].sinus.period, 5.0, 1e-12);
  ENSURE_NEAR(r.dm->man[1].sinus.amp, 4 * D2R, 1e-12);
  rigTo(&r, 0.5);
  ENSURE_NEAR(r.dm->out.steerAng, 20 * D2R, 1e-9);
  rigFree(&r);
}

/* VelControl 60 km/h from standstill, then Driver 1 0 30: settles within 0.05 m/s */
static void t_speed_control(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 3\n"
                    "DrivMan.0.TimeLimit = 40\nDrivMan.0.LongDyn = VelControl 60 0.0 1.0 0 1 0\n"
                    "DrivMan.1.TimeLimit = 30\nDrivMan.1.LongDyn = Driver 1 0 $v=30\n"
                    "DrivMan.2.TimeLimit = 20\nDrivMan.2.LongDyn = Driver 1 0\n", 0) == 0);
  rigTo(&r, 25);
  ENSURE_NEAR(r.p.vx, 60 / 3.6, 0.05);
  double vmax = 0;
  while ((double)r.cycle * DT < 40 - 1e-9) {
    rigStep(&r);
    vmax = fmax(vmax, r.p.vx);
  }
  ENSURE(vmax < 60 / 3.6 + 0.3);                      /* little overshoot */
  ENSURE_NEAR(r.dm->out.vTrgt, 60 / 3.6, 1e-12);
  rigTo(&r, 69.99);
  ENSURE_NEAR(r.p.vx, 30 / 3.6, 0.05);
  rigTo(&r, 89.99);                                    /* no speed: keeps its start speed */
  ENSURE_NEAR(r.p.vx, 30 / 3.6, 0.05);
  ENSURE(r.both == 0);
  rigFree(&r);
  /* SpeedUnit ms */
  ENSURE(rigNew(&r, "DrivMan.SpeedUnit = ms\nDrivMan.nDMan = 1\n"
                    "DrivMan.0.LongDyn = VelControl 10 0 1 0 1 0\n", 0) == 0);
  ENSURE_NEAR(r.dm->man[0].vTrgt, 10, 0);
  rigFree(&r);
}

/* the quantities the driver reads each cycle need not be doubles (drivman.c reads doubles
 * through a pointer, others by cm_qGet): VelControl with a float Car.vx settles as with a
 * double one, and the target speed is the same */
static void t_float_quantities(void) {
  Rig r;
  static const char* const text = "DrivMan.nDMan = 1\n"
                                   "DrivMan.0.LongDyn = VelControl 60 0.0 1.0 0 1 0\n";
  ENSURE(rigNewF(&r, text, 0, 1) == 0);
  ENSURE(r.dm->vxIdx >= 0 && r.dm->vxP == NULL);
  rigTo(&r, 25);
  ENSURE_NEAR(r.p.vx, 60 / 3.6, 0.05);
  double vf = r.p.vx;
  rigFree(&r);
  ENSURE(rigNew(&r, text, 0) == 0);
  ENSURE(r.dm->vxP == &r.p.vx);
  rigTo(&r, 25);
  ENSURE_NEAR(r.p.vx, vf, 1e-3);                       /* float rounding of the speed only */
  rigFree(&r);
}

/* Stop 4 from 20 m/s: about 4 m/s^2, standstill, held by the brake */
static void t_stop(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.TimeLimit = 10\n"
                    "DrivMan.0.LongDyn = Stop 4.0 0\n", 0) == 0);
  r.p.vx = 20;
  double tstop = -1, amean = 0;
  int n = 0;
  while (!r.end && (double)r.cycle * DT < 10 - 1e-9) {
    rigStep(&r);
    if (tstop < 0 && r.p.vx <= 0.0) tstop = (double)r.cycle * DT;
    if ((double)r.cycle * DT > 0.5 && r.p.vx > 2) { amean += r.p.ax; n++; }
    ENSURE(r.dm->out.gas == 0.0);
  }
  ENSURE(tstop > 4.5 && tstop < 6.0);
  ENSURE_NEAR(amean / n, -4.0, 0.3);
  ENSURE(r.p.vx == 0.0 && r.dm->drv.holding);
  ENSURE_NEAR(r.dm->out.brake, 0.3, 0);
  ENSURE(r.both == 0);
  rigFree(&r);
}

/* gear choice of a manual box: moves off in 1, shifts up with the clutch pressed */
static void t_gears(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 2\nDrivMan.0.TimeLimit = 60\n"
                    "DrivMan.0.LongDyn = Driver 1 0 100\n"
                    "DrivMan.1.TimeLimit = 30\nDrivMan.1.LongDyn = Stop 3\n", 1) == 0);
  int g = 0, shifts = 0, shiftok = 1;
  double tshift = 0;
  while ((double)r.cycle * DT < 60 - 1e-9) {
    rigStep(&r);
    const cmDmInputs* o = &r.dm->out;
    if (o->gearNo != g) {
      shifts++;
      g = o->gearNo;
      tshift = (double)r.cycle * DT;
      if (g > 1 && (o->clutch != 1.0 || o->gas != 0.0)) shiftok = 0;
    }
    if ((double)r.cycle * DT - tshift > 0.35 && r.p.vx > 5 && o->clutch != 0.0) shiftok = 0;
  }
  ENSURE(shiftok);
  ENSURE(r.dm->out.gearNo == 4 && shifts == 4);       /* 100 km/h: 3055 rpm in 4th */
  ENSURE_NEAR(r.p.vx, 100 / 3.6, 0.1);
  rigTo(&r, 89.99);
  ENSURE(r.p.vx == 0.0 && r.dm->out.gearNo == 1 && r.dm->out.clutch == 1.0);
  ENSURE(r.both == 0);
  rigFree(&r);
}

/* a straight road from (0,0) to the east, or one with a 100 m arc to the left */
static cmRoad* mkRoad(int arc) {
  cmRoadSeg seg[2] = {cm_roadSegDefault(arc ? 50 : 1000), cm_roadSegDefault(1)};
  seg[1].kind = CMR_ARC;
  seg[1].radius = 100;
  seg[1].angle = PI;
  cmRoad* road = NULL;
  char msg[200];
  if (cm_roadBuild(seg, arc ? 2 : 1, NULL, -1, &road, msg, sizeof msg) < 0) return NULL;
  return road;
}

static void t_lateral_road(void) {
  Rig r;
  cmRoad* road = mkRoad(0);
  ENSURE(road);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 2\nDrivMan.0.TimeLimit = 15\n"
                    "DrivMan.0.LongDyn = Driver 1 0 60\nDrivMan.0.LatDyn = Driver\n"
                    "DrivMan.1.LongDyn = Driver 1 0 60\nDrivMan.1.LatDyn = Driver 0.5\n", 0) == 0);
  cm_dmSetRoad(r.dm, road);
  r.p.vx = 60 / 3.6;
  r.p.ty = 1.0;
  r.p.yaw = 0.05;
  double tmax = 0;
  while ((double)r.cycle * DT < 15 - 1e-9) {
    rigStep(&r);
    tmax = fmax(tmax, fabs(r.p.ty));
  }
  ENSURE(tmax < 1.6);                                  /* no large overshoot */
  ENSURE_NEAR(r.p.ty, 0.0, 0.02);
  ENSURE_NEAR(r.p.yaw, 0.0, 0.005);
  rigTo(&r, 30);
  ENSURE_NEAR(r.p.ty, 0.5, 0.02);
  rigFree(&r);
  cm_roadFree(road);
  /* the arc of 100 m radius: the offset stays small through it */
  road = mkRoad(1);
  ENSURE(road);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.TimeLimit = 30\n"
                    "DrivMan.0.LongDyn = Driver 1 0 50\nDrivMan.0.LatDyn = Driver 0\n", 0) == 0);
  cm_dmSetRoad(r.dm, road);
  r.p.vx = 50 / 3.6;
  double worst = 0;
  int hint = 0;
  while ((double)r.cycle * DT < 20 - 1e-9) {
    rigStep(&r);
    double s, t;
    cm_roadToST(road, r.p.tx, r.p.ty, &s, &t, &hint);
    if (s > 50 + 30 && s < 50 + 100 * PI - 10) worst = fmax(worst, fabs(t));
  }
  /* the rear axle runs inside the front axle's path by about wheelbase^2 / (2 R) = 0.036 m */
  ENSURE(worst > 0.0 && worst < 0.1);
  rigFree(&r);
  cm_roadFree(road);
}

/* no road: the straight line through the first Driver cycle's pose */
static void t_lateral_line(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.TimeLimit = 20\n"
                    "DrivMan.0.LongDyn = Driver 1 0 40\nDrivMan.0.LatDyn = Driver -1.5\n", 0) == 0);
  r.p.vx = 40 / 3.6;
  r.p.tx = 10;
  r.p.ty = 2;
  r.p.yaw = 0.1;
  rigTo(&r, 19.99);
  double lat = -(r.p.tx - 10) * sin(0.1) + (r.p.ty - 2) * cos(0.1);
  ENSURE_NEAR(lat, -1.5, 0.02);
  ENSURE_NEAR(r.p.yaw, 0.1, 0.005);
  ENSURE(r.p.tx > 150);
  rigFree(&r);
}

static void t_forms(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LongDyn = Stop 0\n", 0) == -1);
  ENSURE(strstr(cmi_diagText(&r.dg), "tr:2: DrivMan.0.LongDyn: expected 'Stop <deceleration >= "
                                     "0 m/s^2> [<distance >= 0 m>]' (deceleration 0 needs a "
                                     "distance), got 'Stop 0'\n"));
  rigFree(&r);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LatDyn = Sinus 10 time 0 0 1 abs 0 0\n", 0) ==
         -1);
  ENSURE(strstr(cmi_diagText(&r.dg), "expected 'Sinus <amplitude deg> [time|freq]"));
  rigFree(&r);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LongDyn = VelControl\n", 0) == -1);
  rigFree(&r);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LatDyn = Driver left\n", 0) == -1);
  rigFree(&r);
  ENSURE(rigNew(&r, "DrivMan.SpeedUnit = mph\nDrivMan.nDMan = 1\n", 0) == -1);
  rigFree(&r);
  /* no Car.vx in the run: usable with a warning, the pedals hold */
  const char* txt = "DrivMan.nDMan = 1\nDrivMan.0.LongDyn = Driver 1 0 50\n";
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  cmDrivMan* dm = NULL;
  char err[300];
  ENSURE(cmi_readMem("tr", txt, strlen(txt), &dg, &f) == 0 && cmi_buildDrivMan(f, &dm, &dg) == 0);
  cmDict* d = cm_dictNew();
  ENSURE(cm_kindDrivMan.reg(dm, d, "", err, sizeof err) == 0);
  ENSURE(cm_dmResolve(dm, d, NULL, err, sizeof err) == 1);
  ENSURE_STR(err, "DrivMan: the run has no Car.vx: VelControl, Stop and Driver hold the pedals");
  ENSURE(cm_kindDrivMan.start(dm, err, sizeof err) == 0);
  int end = 0;
  char em[100];
  cmStepCtx ctx = {0, DT, 0, err, sizeof err, &end, em, sizeof em};
  ENSURE(cm_kindDrivMan.calc(dm, &ctx) == 0 && dm->out.gas == 0.0);
  cm_dmFree(dm);
  cm_dictFree(d);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* Backward <accel> <speed>: reverse gear, the speed reached backwards, the accel limit */
static void t_backward(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.TimeLimit = 20\n"
                    "DrivMan.0.LongDyn = Backward 1.0 7.2\n", 0) == 0);
  ENSURE(r.dm->man[0].lon == CM_DM_LONG_BACK && r.dm->man[0].decel == 1.0);
  ENSURE_NEAR(r.dm->man[0].vTrgt, 2.0, 1e-12);              /* 7.2 km/h */
  double vmax = 0.0;
  rigTo(&r, 1.0);
  double v1 = -r.p.vx;
  while ((double)r.cycle * DT < 20 - 1e-9) {
    rigStep(&r);
    vmax = fmax(vmax, -r.p.vx);
  }
  ENSURE(r.dm->out.gearNo == -1 && r.dm->out.selectorCtrl == -1);
  ENSURE(r.p.vx < 0.0 && r.p.tx < -30.0);                  /* it went backwards */
  ENSURE_NEAR(-r.p.vx, 2.0, 0.05);
  ENSURE(vmax < 2.3);
  /* the reference rises at 1 m/s^2: after 1 s not much more than 1 m/s */
  ENSURE(v1 > 0.3 && v1 < 1.3);
  rigFree(&r);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LongDyn = Backward 0 2\n", 0) == -1);
  ENSURE(strstr(cmi_diagText(&r.dg), "tr:2: DrivMan.0.LongDyn: expected 'Backward <acceleration "
                                     "> 0 m/s^2> <speed >= 0>', got 'Backward 0 2'\n"));
  rigFree(&r);
}

/* Stop 0 <dist>: the deceleration v0^2 / (2 dist) stops the car near dist */
static void t_stop_distance(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.TimeLimit = 30\n"
                    "DrivMan.0.LongDyn = Stop 0 50\n", 0) == 0);
  r.p.vx = 20.0;                                           /* 20^2 / (2 50) = 4 m/s^2 */
  rigTo(&r, 29.0);
  ENSURE(fabs(r.p.vx) < 0.05);
  ENSURE_NEAR(r.p.dist, 50.0, 3.0);
  rigFree(&r);
}

/* SinusSweep: the angle against the phase integrated here numerically */
static void t_sweep(void) {
  Rig r;
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.TimeLimit = 20\n"
                    "DrivMan.0.LatDyn = SinusSweep 20 10 freq 0.25 4.0 1 16 abs exp\n", 0) == 0);
  const cmDmSweep* w = &r.dm->man[0].sweep;
  ENSURE(r.dm->man[0].lat == CM_DM_LAT_SWEEP && w->expo == 1);
  for (int lin = 0; lin < 2; lin++) {
    cmDmSweep ws = *w;
    ws.expo = !lin;
    /* phase = 2 pi * integral of f, by the midpoint rule with 200000 steps */
    double tm = 1.0 + 11.3, u = tm - 1.0, ph = 0.0, n = 200000;
    for (int k = 0; k < (int)n; k++) {
      double x = (k + 0.5) * u / n, fr;
      fr = lin ? 0.25 + (4.0 - 0.25) * x / 16.0 : 0.25 * pow(16.0, x / 16.0);
      ph += 2 * PI * fr * u / n;
    }
    double amp = (20.0 + (10.0 - 20.0) * u / 16.0) * D2R;
    ENSURE_NEAR(cm_dmSweepAt(&ws, 0.1, tm), amp * sin(ph), 1e-6);
    ENSURE_NEAR(cm_dmSweepAt(&ws, 0.1, 0.5), 0.1, 0);       /* before t0: the start angle */
  }
  rigTo(&r, 2.0);                                          /* u = 1 s */
  double k = 16.0, ph1 = 2 * PI * 0.25 * 16.0 * (pow(k, 1.0 / 16.0) - 1.0) / log(k);
  ENSURE_NEAR(r.dm->out.steerAng, (20.0 - 10.0 / 16.0) * D2R * sin(ph1), 1e-9);
  rigFree(&r);
  /* the 8-token form: no freq|time word, linear */
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LatDyn = SinusSweep 5 5 0.5 1 0 10 offset\n",
                0) == 0);
  ENSURE(r.dm->man[0].sweep.offset == 1 && r.dm->man[0].sweep.expo == 0);
  rigFree(&r);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LatDyn = SinusSweep 5 5 freq 0 1 0 10 abs exp\n",
                0) == -1);
  ENSURE(strstr(cmi_diagText(&r.dg), "tr:2: DrivMan.0.LatDyn: expected 'SinusSweep <amp0 deg> "
                                     "<amp1 deg> [freq|time] <f0> <f1> (Hz or s, > 0)"));
  rigFree(&r);
}

/* the lane offset path of distance-limited Driver maneuvers: a half cosine over each, the
 * next one previewed; DM.LaneOffset at the car */
static void t_lane_path(void) {
  Rig r;
  cmRoad* road = mkRoad(0);
  ENSURE(road);
  ENSURE(rigNew(&r, "DrivMan.nDMan = 3\n"
                    "DrivMan.0.DistLimit = 20\nDrivMan.0.LongDyn = Driver 1 0 36\n"
                    "DrivMan.0.LatDyn = Driver 0\n"
                    "DrivMan.1.DistLimit = 40\nDrivMan.1.LongDyn = Driver 1 0 36\n"
                    "DrivMan.1.LatDyn = Driver 2\n"
                    "DrivMan.2.DistLimit = 60\nDrivMan.2.LongDyn = Driver 1 0 36\n"
                    "DrivMan.2.LatDyn = Driver 2\n", 0) == 0);
  cm_dmSetRoad(r.dm, road);
  r.p.vx = 10.0;
  int at = 0;
  double maxt = 0.0;
  while (!r.end && r.cycle < 20000) {
    rigStep(&r);
    if (r.dm->manNo == 1 && !at && r.dm->manDist >= 20.0) {
      /* half way: 2 (1 - cos(pi/2)) / 2 = 1 m (one cycle of 0.1 m distance off) */
      ENSURE_NEAR(r.dm->out.laneOffset, 1.0, 0.02);
      at = 1;
    }
    maxt = fmax(maxt, r.p.ty);
    /* the first maneuver keeps its offset 0: exactly +0 (not -0) */
    if (r.dm->manNo == 0) ENSURE(r.dm->out.laneOffset == 0.0 && !signbit(r.dm->out.laneOffset));
  }
  ENSURE(at);
  ENSURE_NEAR(r.dm->out.laneOffset, 2.0, 1e-9);
  ENSURE_NEAR(r.p.ty, 2.0, 0.05);
  ENSURE(maxt < 2.15);                                    /* the kinematic car: no overshoot */
  rigFree(&r);
  cm_roadFree(road);
}

/* a circle of 40 m with an understeering bicycle: the learned correction takes the radius
 * error away; without learning the car runs outside */
static double circleErr(double kUnder, double* learned) {
  cmRoadSeg seg[2] = {cm_roadSegDefault(20), cm_roadSegDefault(1)};
  seg[1].kind = CMR_ARC;
  seg[1].radius = 40;
  seg[1].angle = 6 * PI;
  cmRoad* road = NULL;
  char msg[200];
  if (cm_roadBuild(seg, 2, NULL, -1, &road, msg, sizeof msg) < 0) return NAN;
  Rig r;
  if (rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.TimeLimit = 60\n"
                 "DrivMan.0.LongDyn = Driver 1 0 45.5\nDrivMan.0.LatDyn = Driver 0\n", 0) != 0)
    return NAN;
  cm_dmSetRoad(r.dm, road);
  cm_dmDriverPrm(r.dm)->kUnder = kUnder;
  r.p.vx = 45.5 / 3.6;
  r.p.under = 0.004;
  rigTo(&r, 59.0);
  /* the driver steers the front axle onto the path */
  double s, t;
  int hint = 0;
  cm_roadToST(road, r.p.tx + 2.7 * cos(r.p.yaw), r.p.ty + 2.7 * sin(r.p.yaw), &s, &t, &hint);
  *learned = r.dm->drv.understeer;
  rigFree(&r);
  cm_roadFree(road);
  return t;
}

static void t_understeer(void) {
  double u0, u1;
  double t0 = circleErr(0.0, &u0), t1 = circleErr(0.002, &u1);
  ENSURE(t0 < -0.3);                                      /* outside without learning */
  ENSURE(u0 == 0.0);
  ENSURE(fabs(t1) < 0.05);
  /* the plant loses under * ay of road wheel angle: the correction learns about that */
  ENSURE(u1 > 0.5 * 0.004 && u1 < 1.5 * 0.004);
}

/* VelExtInput with the external input file (DrivMan.OW.*): the target speed is the file's
 * Velocity column interpolated in time; ExtInp commands start, hold and rewind it */
static void t_ext_input(void) {
  char path[300], txt[1500];
  snprintf(path, sizeof path, "%s/ow.txt", cmt_tmpdir());
  FILE* fp = fopen(path, "w");
  ENSURE(fp != NULL);
  if (!fp) return;
  fputs("# speed profile\nt, other, speed\n0, 9, 10\n2, 9, 10\n4, 9, 14\n10, 9, 14\n", fp);
  fclose(fp);
  const char* ow = "DrivMan.OW.Active = 1\nDrivMan.OW.Quantities = Time Velocity\n"
                   "DrivMan.OW.Time.Name = t\nDrivMan.OW.Velocity.Name = speed\n"
                   "DrivMan.OW.Velocity.Factor = 0.5\nDrivMan.OW.Velocity.Offset = 1\n";
  snprintf(txt, sizeof txt, "%sDrivMan.OW.FName = %s\nDrivMan.nDMan = 1\n"
           "DrivMan.0.TimeLimit = 10\nDrivMan.0.LongDyn = VelExtInput 0 1 0\n", ow, path);
  Rig r;
  ENSURE(rigNew(&r, txt, 0) == 0);
  ENSURE(r.dm->owN == 4 && r.dm->extInpOn);
  r.p.vx = 6.0;
  rigTo(&r, 3.0);                      /* 0.5 * (10 + (14 - 10) * 1/2) + 1 = 7 */
  ENSURE_NEAR(r.dm->out.vTrgt, 7.0, 1e-9);
  rigTo(&r, 9.0);
  ENSURE_NEAR(r.dm->out.vTrgt, 8.0, 1e-9);
  ENSURE_NEAR(r.p.vx, 8.0, 0.1);
  rigFree(&r);
  /* with ExtInp commands: from the first enable (its own time 0), held while disabled,
   * rewound by restart */
  snprintf(txt, sizeof txt, "%sDrivMan.OW.FName = %s\nDrivMan.nDMan = 1\n"
           "DrivMan.0.TimeLimit = 20\nDrivMan.0.LongDyn = VelExtInput\nDrivMan.0.Cmds:\n"
           "\tTime=1 ExtInp enable\n\tTime=4 ExtInp disable\n\tTime=6 ExtInp enable\n"
           "\tTime=8 ExtInp restart\n", ow, path);
  ENSURE(rigNew(&r, txt, 0) == 0);
  rigTo(&r, 0.5);
  ENSURE_NEAR(r.dm->out.vTrgt, 6.0, 1e-9);            /* not started: the first row */
  rigTo(&r, 3.5);                                      /* file time 2.5: 0.5 * 11 + 1 */
  ENSURE_NEAR(r.dm->out.vTrgt, 6.5, 1e-9);
  rigTo(&r, 5.5);                                      /* disabled at 4 (file time 3) */
  ENSURE_NEAR(r.dm->out.vTrgt, 0.5 * 12.0 + 1.0, 0.01);
  rigTo(&r, 6.5);                                      /* enabled: file time 5.5 */
  ENSURE_NEAR(r.dm->out.vTrgt, 8.0, 1e-9);
  rigTo(&r, 9.0);                                      /* restarted at 8: file time 1 */
  ENSURE_NEAR(r.dm->out.vTrgt, 6.0, 1e-9);
  rigFree(&r);
  /* errors */
  ENSURE(rigNew(&r, "DrivMan.nDMan = 1\nDrivMan.0.LongDyn = VelExtInput 0 1 0\n", 0) == -1);
  ENSURE(strstr(cmi_diagText(&r.dg), "tr:2: DrivMan.0.LongDyn: VelExtInput needs the external "
                                     "input's Velocity channel"));
  rigFree(&r);
  snprintf(txt, sizeof txt, "%sDrivMan.OW.FName = %s.none\nDrivMan.nDMan = 0\n", ow, path);
  ENSURE(rigNew(&r, txt, 0) == -1);
  ENSURE(strstr(cmi_diagText(&r.dg), "DrivMan.OW.FName: cannot open the external input file"));
  rigFree(&r);
  fp = fopen(path, "w");
  if (fp) {
    fputs("t speed\n0 1\n0 2\n", fp);
    fclose(fp);
  }
  snprintf(txt, sizeof txt, "%sDrivMan.OW.FName = %s\nDrivMan.nDMan = 0\n", ow, path);
  ENSURE(rigNew(&r, txt, 0) == -1);
  ENSURE(strstr(cmi_diagText(&r.dg), "ow.txt:3: t 0 does not increase"));
  rigFree(&r);
}

const cmtTest test_driver[] = {
    {"float quantities", t_float_quantities},
    {"external input", t_ext_input},
    {"backward", t_backward},
    {"stop distance", t_stop_distance},
    {"sinus sweep", t_sweep},
    {"lane offset path", t_lane_path},
    {"understeer learning", t_understeer},
    {"sinus", t_sinus},
    {"speed control", t_speed_control},
    {"stop", t_stop},
    {"gears", t_gears},
    {"lateral road", t_lateral_road},
    {"lateral line", t_lateral_line},
    {"forms", t_forms},
    {NULL, NULL},
};
