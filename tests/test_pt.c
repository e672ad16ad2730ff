/* test_pt.c - powertrain (spec chapter 8). Expected values are worked out by hand in the
 * comments from the equations of 8.3-8.5 and Newton's law, not taken from the code. */
#include <stdlib.h>

#include "dict.h"
#include "infofile.h"
#include "powertrain/pt.h"
#include "read_pt.h"
#include "test.h"

#define PI 3.14159265358979323846
#define RPM (PI / 30.0)

/* the spec's example drag line (8.3.1) and a full-load line */
static const double kDrag[] = {500, -10, 600, 0, 700, 5, 800, 0, 1000, -10, 2000, -20};
static const double kFull[] = {500, 10, 1000, 140, 2000, 155, 3000, 165};

static void basePrm(cmPtPrm* p, const double* drag, int nd, const double* full, int nf) {
  memset(p, 0, sizeof *p);
  p->kind = CM_PT_GENFRONT;
  cmPtEngine* e = &p->eng;
  e->kind = CM_PT_ET_DRAGFULL;
  cmu_lut1InitPairs(&e->drag, drag, nd, CMU_EXTRAP_HOLD);
  cmu_lut1InitPairs(&e->full, full, nf, CMU_EXTRAP_HOLD);
  e->ampDrag = e->ampFull = 1.0;
  e->exponent = 1.0;
  e->I = 0.2;
  e->rotvOff = -1.0;
  e->starterOff = -1.0;
  e->starterTrq = 10.0;
  e->trqKl15Off = -80.0;
  p->cl.Iin = 0.01;
  p->cl.Iout = 0.01;
  p->cl.conPos = 0.3;
  p->cl.disPos = 0.7;
  p->cl.trqFric = p->cl.trqKd = 300.0;
  p->cl.dFric = 0.0175 * 180.0 / PI;
  p->cl.kFP = 1.6667 * 180.0 / PI;
  p->cl.dFP = 0.1167 * 180.0 / PI;
  p->gb.Iin = 0.005;
  p->gb.Iout = 0.02;
  p->gb.nFwd = 2;
  p->gb.iFwd[0] = 3.5;
  p->gb.iFwd[1] = 2.0;
  p->gb.nBwd = 1;
  p->gb.iBwd[0] = -3.2;
  p->gb.nFit = 50;
  p->diff[0].i = 4.1;
  p->diff[0].Iin = 0.002;
  p->diff[0].Iout = 0.001;
  p->diff[0].Icage = 0.01;
  p->Idl = 0.003;
}

static void baseIn(cmPtIn* in) {
  memset(in, 0, sizeof *in);
  for (int k = 0; k < 4; k++) in->Iwheel[k] = 1.0;
  in->ignition = 1;
  in->dt = 0.001;
  in->clutch = 1.0;
}

static void pt_engine_map(void) {
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  /* 1500 rpm: drag -15, full 147.5; gas 0.5, Exponent 2: w = 0.25
   * x = -15 * 0.75 + 147.5 * 0.25 = 25.625 */
  p.eng.exponent = 2.0;
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 1500 * RPM, 0.5), 25.625, 1e-9);
  /* DragPower.Amplify 2: -30 * 0.75 + 36.875 = 14.375 */
  p.eng.ampDrag = 2.0;
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 1500 * RPM, 0.5), 14.375, 1e-9);
  /* gas 0 and 1 give the lines themselves; out-of-range gas is clamped */
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 1500 * RPM, 0.0), -30.0, 1e-9);
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 1500 * RPM, 1.5), 147.5, 1e-9);
  /* Fig. 8.12: idle at the zero crossing 800 rpm, stall below 600 rpm */
  ENSURE_NEAR(cm_ptEngineIdle(&p.eng), 800 * RPM, 1e-9);
  ENSURE_NEAR(cm_ptEngineStallDefault(&p.eng), 600 * RPM, 1e-9);
  cm_ptEngineFree(&p.eng);
}


static void pt_engine_linear(void) {
  static const char txt[] =
      "PowerTrain.Kind = GenFront\n"
      "PowerTrain.ET.Kind = Linear\n"
      "PowerTrain.ET.I = 0.2\n"
      "PowerTrain.ET.PowerRatio = 300\n"
      "PowerTrain.ET.SpeedRange = 500 8000\n"
      "PowerTrain.Clutch.Kind = Manual\n"
      "PowerTrain.GearBox.Kind = Manual\n"
      "PowerTrain.GearBox.iForwardGears = 3.5 2.0\n"
      "PowerTrain.DL.FDiff.i = 4.1\n";
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readMem("V", txt, sizeof txt - 1, &dg, &f) == 0);
  cmPtPrm p;
  int rc = cmi_ptRead(f, &p, &dg);
  if (rc != 1) cmt_fail(__FILE__, __LINE__, "%s", cmi_diagText(&dg));
  ENSURE(rc == 1 && p.eng.kind == CM_PT_ET_LINEAR);
  /* 8.3.2 defaults: nIdle 1200 rpm, starter 15 Nm */
  ENSURE_NEAR(p.eng.nIdle, 1200.0, 0.0);
  ENSURE_NEAR(p.eng.starterTrq, 15.0, 0.0);
  /* Trq = PowerRatio gas in the range; ramps: 250 rpm is half of rotv_min, 8400 rpm is
   * 400 / 800 into the 10 % band above rotv_max */
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 3000 * RPM, 0.5), 150.0, 1e-9);
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 250 * RPM, 1.0), 150.0, 1e-9);
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 8400 * RPM, 1.0), 150.0, 1e-9);
  ENSURE_NEAR(cm_ptEngineMap(&p.eng, 9000 * RPM, 1.0), 0.0, 0.0);
  char err[128];
  ENSURE(cm_ptCheck(&p, err, sizeof err) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  ENSURE_NEAR(pt.omE, 1200 * RPM, 1e-9);           /* starts at nIdle */
  ENSURE(pt.on);
  cm_ptFree(&pt);
  cmi_free(f);
  cmi_diagClear(&dg);
  ENSURE(cmi_readMem("V", txt, sizeof txt - 1, &dg, &f) == 0);
  cmi_set(f, "PowerTrain.ET.SpeedRange", "8000 500");
  ENSURE(cmi_ptRead(f, &p, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "must be rotv_min >= 0 and rotv_max > rotv_min") != NULL);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void pt_idle_and_stall(void) {
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  char err[128];
  pt.omE = 1500 * RPM;
  for (int i = 0; i < 20000; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE(pt.o.engOn);
  ENSURE_NEAR(pt.o.engRotv / (800 * RPM), 1.0, 0.02);
  /* below the lower crossing the drag is negative: it stalls and stops (Coulomb drag) */
  pt.omE = 550 * RPM;
  for (int i = 0; i < 3000; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE(!pt.o.engOn);
  ENSURE_NEAR(pt.o.engRotv, 0.0, 0.0);
  /* starter (Kl50) until running, then it idles at the crossing */
  in.starter = 1;
  for (int i = 0; i < 20000; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE(pt.o.engOn);
  ENSURE_NEAR(pt.o.engRotv / (800 * RPM), 1.0, 0.02);
  cm_ptFree(&pt);
}

/* zero torque engine for the conservation tests */
static const double kZero[] = {0, 0};

static void pt_clutch_momentum(void) {
  cmPtPrm p;
  basePrm(&p, kZero, 1, kZero, 1);
  p.eng.trqKl15Off = 0.0;
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  char err[128];
  pt.omE = 100.0;
  pt.omC = 0.0;
  double JE = 0.2 + 0.01, JC = 0.01 + 0.005;
  double L0 = JE * 100.0;
  /* neutral: release the pedal over 0.5 s; the clutch torque is internal */
  for (int i = 0; i < 3000; i++) {
    in.clutch = i < 500 ? 1.0 - i / 500.0 : 0.0;
    ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    ENSURE_NEAR(JE * pt.omE + JC * pt.omC, L0, 1e-9 * L0);
  }
  /* locked: common speed L0 / (JE + JC) */
  ENSURE_NEAR(pt.omE, L0 / (JE + JC), 1e-6);
  ENSURE_NEAR(pt.omC, L0 / (JE + JC), 1e-6);
  cm_ptFree(&pt);
}

static void pt_brake_holds(void) {
  cmPtPrm p;
  basePrm(&p, kZero, 1, kZero, 1);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  char err[128];
  /* a non-driven wheel at 10 rad/s, I = 1, brake 100 Nm: stops after 0.1 s and stays */
  pt.om[2] = 10.0;
  in.Tbrake[2] = 100.0;
  for (int i = 0; i < 99; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE_NEAR(pt.om[2], 0.1, 1e-9);
  ENSURE_NEAR(pt.o.trqB2W[2], -100.0, 1e-9);
  for (int i = 0; i < 100; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE_NEAR(pt.om[2], 0.0, 0.0);
  /* held against a tire torque smaller than the brake: the brake supplies exactly it */
  in.tauTire[2] = 60.0;
  ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE_NEAR(pt.om[2], 0.0, 0.0);
  ENSURE_NEAR(pt.o.trqB2W[2], -60.0, 1e-9);
  /* a larger one wins by the difference: I omdot = 160 - 100 */
  in.tauTire[2] = 160.0;
  ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE_NEAR(pt.om[2], 0.06, 1e-12);
  cm_ptFree(&pt);
}

static void pt_open_diff(void) {
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  p.diff[0].Iout = 0.0;          /* torque on the output shafts goes to the wheels unchanged */
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.clutch = 0.0;
  in.gas = 1.0;
  in.gear = 1;
  in.tauTire[0] = -50.0;
  in.tauTire[1] = -10.0;
  double om[4] = {20, 20, 20, 20};
  cm_ptSetRolling(&pt, om, 1);
  char err[128];
  for (int i = 0; i < 200; i++) {
    ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    /* open differential: equal torques left and right */
    ENSURE_NEAR(pt.o.trqDrive[0], pt.o.trqDrive[1], 1e-9 * (1 + fabs(pt.o.trqDrive[0])));
    /* gearbox input = iG iD x cage speed, cage = (L + R) / 2 */
    ENSURE_NEAR(pt.o.gbRotvIn, 3.5 * 4.1 * 0.5 * (pt.om[0] + pt.om[1]), 1e-9);
    ENSURE_NEAR(pt.o.gbRotvOut, 4.1 * 0.5 * (pt.om[0] + pt.om[1]), 1e-9);
  }
  /* the wheel with less resistance turns faster */
  ENSURE(pt.om[1] > pt.om[0]);
  /* non-driven wheels free */
  ENSURE_NEAR(pt.om[2], 20.0, 1e-12);
  ENSURE_NEAR(pt.o.trqDrive[2], 0.0, 1e-9);
  cm_ptFree(&pt);
}

/* flat engine lines so that full gas gives 150 Nm at any speed */
static const double kFlatFull[] = {0, 150};
static const double kFlatDrag[] = {0, -20};

static void pt_accel_first_gear(void) {
  cmPtPrm p;
  basePrm(&p, kFlatDrag, 1, kFlatFull, 1);
  p.eng.rotvOff = 0.0;
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.clutch = 0.0;
  in.gas = 1.0;
  in.gear = 1;
  /* a car-less vehicle: mass m on four wheels of radius R, tire Fx = C (om R - v) */
  const double m = 1200.0, R = 0.3, C = 2e4, dt = in.dt;
  double v = 5.0, om[4];
  for (int k = 0; k < 4; k++) om[k] = v / R;
  cm_ptSetRolling(&pt, om, 1);
  char err[128];
  double v1 = 0.0;
  for (int i = 0; i < 1000; i++) {
    for (int k = 0; k < 4; k++) {
      in.tauTire[k] = -R * C * (pt.om[k] * R - v);
      in.dTauTire[k] = -R * R * C;
    }
    ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    double fx = 0.0;
    for (int k = 0; k < 4; k++) fx += C * (pt.om[k] * R - v);
    v += dt * fx / m;
    if (i == 499) v1 = v;
    ENSURE(isfinite(v));
  }
  /* reduced inertia at the wheels: m R^2 + 4 Iw + 2 Iout + Jcage + (JE + JC) (iG iD)^2,
   * Jcage = (GB.I_out + DL.I_in + Diff.I_in) iD^2 + I_cage; a = 150 iG iD R / Jred */
  double iT = 3.5 * 4.1;
  double jcage = (0.02 + 0.003 + 0.002) * 4.1 * 4.1 + 0.01;
  double jred = m * R * R + 4.0 + 2 * 0.001 + jcage + (0.21 + 0.015) * iT * iT;
  double a = 150.0 * iT * R / jred;
  /* the soft clutch spring (k_FP 1.6667 Nm/deg) starts unloaded and settles in ~0.4 s */
  ENSURE_NEAR((v - v1) / 0.5, a, 0.002 * a);
  /* rolling in gear: engine speed = wheel speed x total ratio (clutch stuck) */
  ENSURE_NEAR(pt.o.engRotv / (iT * 0.5 * (pt.om[0] + pt.om[1])), 1.0, 1e-3);
  ENSURE_NEAR(pt.o.gbRotvIn, iT * 0.5 * (pt.om[0] + pt.om[1]), 1e-9);
  ENSURE_NEAR(pt.o.engTrq, 150.0, 1e-9);
  cm_ptFree(&pt);
}

static void pt_zero_speed_no_nan(void) {
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  cmPt pt;
  cm_ptInit(&pt, &p);
  pt.omE = 0.0;
  pt.on = 0;
  cmPtIn in;
  baseIn(&in);
  in.ignition = 0;
  char err[128];
  for (int g = -1; g <= 2; g++) {
    in.gear = g;
    in.clutch = 0.0;
    in.gas = 1.0;
    for (int k = 0; k < 4; k++) in.Tbrake[k] = 10.0;
    for (int i = 0; i < 100; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    ENSURE(pt.o.engRotv == 0.0);
    for (int k = 0; k < 4; k++) ENSURE(pt.om[k] == 0.0 && isfinite(pt.o.trqDrive[k]));
  }
  in.gear = 7;
  ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == -1);
  cm_ptFree(&pt);
}

static void pt_held_locked_no_singular(void) {
  /* every wheel braked and held at rest, the engine off, with locked differentials and a
   * locked centre (Gen4WD): the multipliers of the locks see only held shafts and carry no
   * torque; nothing singular, nothing moves, then the brakes let go and it rolls off */
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  p.kind = CM_PT_GEN4WD;
  p.diff[0].cpl.kind = CM_PT_CPL_LOCKED;
  p.diff[1] = p.diff[0];
  p.diff[1].cpl.kind = CM_PT_CPL_TRQSENS;
  p.diff[1].cpl.tbDriven = p.diff[1].cpl.tbDragged = 2.0;
  p.diff[2].i = 1.0;
  p.diff[2].ratioF = 0.5;
  p.diff[2].cpl.kind = CM_PT_CPL_LOCKED;
  char err[128];
  ENSURE(cm_ptCheck(&p, err, sizeof err) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  pt.omE = 0.0;
  pt.on = 0;
  cmPtIn in;
  baseIn(&in);
  in.ignition = 0;
  in.clutch = 0.0;
  for (int g = -1; g <= 2; g++) {
    in.gear = g;
    for (int k = 0; k < 4; k++) { in.Tbrake[k] = 500.0; in.tauTire[k] = 10.0 * (k - 1.5); }
    for (int i = 0; i < 100; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    for (int k = 0; k < 4; k++) ENSURE(pt.om[k] == 0.0 && isfinite(pt.o.trqDrive[k]));
  }
  /* brakes off, a forward push on every wheel in neutral: all roll, locks hold equal speeds */
  in.gear = 0;
  for (int k = 0; k < 4; k++) { in.Tbrake[k] = 0.0; in.tauTire[k] = 20.0 + 5.0 * k; }
  for (int i = 0; i < 100; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE(pt.om[0] > 0.0);
  ENSURE_NEAR(pt.om[0], pt.om[1], 1e-9 * pt.om[0]);
  ENSURE_NEAR(0.5 * (pt.om[0] + pt.om[1]), 0.5 * (pt.om[2] + pt.om[3]), 1e-9 * pt.om[0]);
  cm_ptFree(&pt);
}

static void pt_shift_ramp(void) {
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.gear = 1;
  char err[128];
  ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE_NEAR(pt.o.gbI, 3.5, 0.0);   /* from neutral: at once */
  in.gear = 2;
  /* 1 -> 2: linear over nFit = 50 steps, 25 steps in: halfway */
  for (int i = 0; i < 25; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE_NEAR(pt.o.gbI, 2.75, 1e-12);
  for (int i = 0; i < 25; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE_NEAR(pt.o.gbI, 2.0, 1e-12);
  ENSURE(pt.o.gbGearNo == 2);
  cm_ptFree(&pt);
}



/* --- engine start, idle, stall (8.3.1 Fig. 8.12, the idle speed controller) ------------ */

static void pt_start_kl50_idle(void) {
  for (int isc = 0; isc <= 1; isc++) {
    cmPtPrm p;
    basePrm(&p, kDrag, 6, kFull, 4);
    p.eng.iscOn = isc;
    p.eng.iscP = 0.1;
    p.eng.iscI = 50.0;
    p.eng.iscLoadMax = 1.0;
    p.eng.iscRotvOff = 1000 * RPM;
    cmPt pt;
    cm_ptInit(&pt, &p);
    pt.omE = 0.0;                                   /* standing, ignition off */
    pt.on = 0;
    cmPtIn in;
    baseIn(&in);
    in.ignition = 0;
    char err[128];
    for (int i = 0; i < 500; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    ENSURE(!pt.o.engOn && pt.o.engRotv == 0.0);
    /* Kl15 alone does not start it */
    in.ignition = 1;
    for (int i = 0; i < 500; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    ENSURE(!pt.o.engOn && pt.o.engRotv == 0.0);
    /* Kl50 for 2 s: the starter (10 Nm on J = 0.21) turns it up to Starter.rotvOff (default
     * 700 rpm, between the zero crossings), then it runs */
    in.starter = 1;
    int started = 0;
    for (int i = 0; i < 2000; i++) {
      ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
      if (pt.o.engOn && !started) {
        started = 1;
        /* 10 Nm / 0.21 kg m^2 from rest: t = J w / T to 700 rpm */
        double t = 0.21 * 700 * RPM / 10.0;
        ENSURE_NEAR((i + 1) * 0.001, t, 0.01 * t + 0.002);
      }
    }
    ENSURE(started);
    in.starter = 0;
    for (int i = 0; i < 10000; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    /* idles at the drag line's + to - zero crossing, 800 rpm */
    ENSURE(pt.o.engOn);
    ENSURE_NEAR(pt.o.engRotv / (800 * RPM), 1.0, 0.02);
    /* ignition off: it stops (Coulomb drag 80 Nm) */
    in.ignition = 0;
    for (int i = 0; i < 1000; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
    ENSURE(!pt.o.engOn && pt.o.engRotv == 0.0);
    cm_ptFree(&pt);
  }
}

/* the engine idling in gear 1 against braked wheels, the clutch pedal giving a slip torque
 * of 2 (1 - lambda) 300 Nm (both parts of EQ 37 at their limits) */
static void idleLoaded(int isc, double load, int* on, double* rpm) {
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  p.eng.iscOn = isc;
  p.eng.iscP = 0.1;
  p.eng.iscI = 50.0;
  p.eng.iscLoadMax = 1.0;
  p.eng.iscRotvOff = 1000 * RPM;
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.gear = 1;
  for (int k = 0; k < 4; k++) in.Tbrake[k] = 5000.0;
  double lam = 1.0 - load / 600.0;
  in.clutch = 0.3 + 0.4 * lam;                      /* EQ 38 inverted */
  char err[128];
  *on = -1;
  for (int i = 0; i < 5000; i++)
    if (cm_ptStep(&pt, &in, err, sizeof err) != 0) { cm_ptFree(&pt); return; }
  *on = pt.o.engOn;
  *rpm = pt.o.engRotv / RPM;
  cm_ptFree(&pt);
}

static void pt_idle_load_and_stall(void) {
  int on;
  double rpm = 0;
  /* 60 Nm: far beyond the drag line's idle hump (5 Nm at 700 rpm): stalls without the
   * controller; with it the engine takes gas (full load 88 Nm at 800 rpm) and holds idle */
  idleLoaded(0, 60.0, &on, &rpm);
  ENSURE(on == 0);
  idleLoaded(1, 60.0, &on, &rpm);
  ENSURE(on == 1);
  ENSURE_NEAR(rpm / 800.0, 1.0, 0.02);
  /* 120 Nm: more than the engine has at any speed below 1000 rpm (full load 10..140 over
   * 500..1000 rpm, 114 Nm at 900 rpm): it stalls with the controller too */
  idleLoaded(1, 120.0, &on, &rpm);
  ENSURE(on == 0);
  ENSURE(rpm <= 0.0);
}

/* --- the DemoCar's powertrain on a car-less rig ------------------------------------------ */

static int demoPt(cmPtPrm* p) {
  char path[1024];
  snprintf(path, sizeof path, "%s/Vehicle/DemoCar", cmt_datadir());
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  int rc = cmi_readFile(path, &dg, &f) == 0 && cmi_ptRead(f, p, &dg) == 1 ? 0 : -1;
  if (rc) fprintf(stderr, "%s", cmi_diagText(&dg));
  cmi_free(f);
  cmi_diagFree(&dg);
  return rc;
}

/* mass m on four wheels of radius R with tire force C (w R - v) each (no slip limit) */
typedef struct sled {
  double m, R, C, v;
  double wTire;               /* energy the tires dissipated [J] */
} sled;

static int sledStep(cmPt* pt, cmPtIn* in, sled* s) {
  char err[128];
  for (int k = 0; k < 4; k++) {
    in->tauTire[k] = -s->R * s->C * (pt->om[k] * s->R - s->v);
    in->dTauTire[k] = -s->R * s->R * s->C;
  }
  if (cm_ptStep(pt, in, err, sizeof err) != 0) return -1;
  double fx = 0.0;
  for (int k = 0; k < 4; k++) {
    double slip = pt->om[k] * s->R - s->v;
    fx += s->C * slip;
    s->wTire += in->dt * s->C * slip * slip;
  }
  s->v += in->dt * fx / s->m;
  return 0;
}

static void pt_clutch_standing_start(void) {
  /* the DemoCar powertrain, 1300 kg: from rest in gear 1, the pedal moved through the
   * engagement range DisconnectPos 0.7 .. ConnectPos 0.3 in 1 s with the gas held. It must
   * not stall, the clutch must go from slip to stick once and stay stuck (no chatter), and
   * after that the engine follows the wheels: w_E = iG iD w_wheel up to the slow wind-up of
   * the soft clutch spring (k_FP 1.6667 Nm/deg, DemoCar default). Full gas: with both parts
   * of EQ 37 the DemoCar's clutch grips with up to 2 Trq_max = 600 Nm, and with 3/4 gas a
   * 1 s engagement pulls the engine below 600 rpm, as it would stall a real one */
  const double gases[1] = {1.0};
  for (int gi = 0; gi < 1; gi++) {
    cmPtPrm p;
    ENSURE(demoPt(&p) == 0);
    cmPt pt;
    cm_ptInit(&pt, &p);
    cmPtIn in;
    baseIn(&in);
    in.gear = 1;
    in.gas = gases[gi];
    sled s = {1300.0, 0.3, 2e5, 0.0, 0.0};
    int nstick = 0, nslip = 0, stick0 = 0, tstick = -1;
    for (int i = 0; i < 3000; i++) {
      in.clutch = i < 1000 ? 0.7 - 0.4 * i / 1000.0 : 0.0;
      ENSURE(sledStep(&pt, &in, &s) == 0);
      ENSURE(pt.o.engOn);
      ENSURE(pt.o.engRotv > 600 * RPM);
      if (pt.o.clStick && !stick0) { nstick++; tstick = i; }
      if (!pt.o.clStick && stick0) nslip++;
      stick0 = pt.o.clStick;
      if (tstick >= 0 && i > tstick + 500) {
        double wref = 3.5 * 4.1 * 0.5 * (pt.om[0] + pt.om[1]);
        ENSURE_NEAR(pt.o.engRotv / wref, 1.0, 0.01);
      }
    }
    ENSURE(nstick == 1 && nslip == 0);
    ENSURE(tstick > 0 && tstick < 1000);
    ENSURE(s.v > 2.0);
    cm_ptFree(&pt);
  }
}

static void pt_stick_slip_1ms(void) {
  /* at 1 ms. Rolling in gear 1, clutch closed, the gas stepped 0 -> 1 -> 0: the clutch
   * spring winds up and the speeds follow without oscillation: the slip speed
   * w_E - w_C never changes sign more than once per gas step and is damped out in 0.3 s */
  cmPtPrm p;
  ENSURE(demoPt(&p) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.gear = 1;
  in.clutch = 0.0;
  sled s = {1300.0, 0.3, 2e5, 5.0, 0.0};
  double om[4];
  for (int k = 0; k < 4; k++) om[k] = s.v / s.R;
  cm_ptSetRolling(&pt, om, 1);
  for (int step = 0; step < 4; step++) {
    in.gas = step % 2 ? 0.0 : 1.0;
    int nflip = 0;
    double slip0 = 0.0, peak = 0.0;
    for (int i = 0; i < 500; i++) {
      ENSURE(sledStep(&pt, &in, &s) == 0);
      double slip = pt.o.clRotvIn - pt.o.clRotvOut;
      if (slip * slip0 < 0.0 && fabs(slip) > 1e-6) nflip++;
      if (fabs(slip) > 1e-6) slip0 = slip;
      if (fabs(slip) > peak) peak = fabs(slip);
      if (i >= 300) ENSURE(fabs(slip) < 0.05 * peak + 1e-6);
    }
    ENSURE(nflip <= 1);
  }
  /* stick <-> slip through the pedal at full gas in gear 1: from 0.62 (limits 2 x 60 Nm
   * < the engine's ~150: it slips once the soft spring has wound up) down to 0.5 (2 x 150 Nm:
   * it sticks) in 0.5 s, held 0.3 s, up to 0.66 (2 x 30 Nm) in 0.5 s: stick -> slip early,
   * slip -> stick on the way down, stick -> slip on the way up, nothing else (no toggling
   * at the limits, where the spring part holds at its limit while the pedal moves) */
  in.gas = 1.0;
  int nst = 0, nsl = 0, st0 = pt.o.clStick, tsw[4] = {-1, -1, -1, -1};
  double pedal = 0.62;
  for (int i = 0; i < 1300; i++) {
    if (i < 500) pedal = 0.62 - 0.12 * i / 500.0;
    else if (i >= 800) pedal = 0.5 + 0.16 * (i - 800) / 500.0;
    in.clutch = pedal;
    ENSURE(sledStep(&pt, &in, &s) == 0);
    if (pt.o.clStick != st0) tsw[nst + nsl < 3 ? nst + nsl : 3] = i;
    if (pt.o.clStick && !st0) nst++;
    if (!pt.o.clStick && st0) nsl++;
    st0 = pt.o.clStick;
  }
  ENSURE(nst == 1 && nsl == 2);
  ENSURE(tsw[0] < 100);                              /* slips */
  ENSURE(tsw[1] > 300 && tsw[1] < 500);              /* sticks on the way down (pedal < 0.55) */
  ENSURE(tsw[2] > 900 && tsw[2] < 1300);             /* slips again on the way up */
  ENSURE(!pt.o.clStick);
  cm_ptFree(&pt);
}

static double lineEval(const double* xy, int n, double x) {
  if (x <= xy[0]) return xy[1];
  for (int i = 0; i + 1 < n; i++)
    if (x <= xy[2 * i + 2])
      return xy[2 * i + 1] + (x - xy[2 * i]) * (xy[2 * i + 3] - xy[2 * i + 1]) / (xy[2 * i + 2] - xy[2 * i]);
  return xy[2 * n - 1];
}

static void pt_democar_accel_first_gear(void) {
  /* the DemoCar's powertrain and mass (Body 1100 + TrimLoad 75 + carriers 94 + wheels 70
   * = 1339 kg), wheel spin inertia 1.0 front / 0.9 rear, full gas in gear 1 at 10 m/s with
   * a stiff tire: a = T(n) iG iD R / (m R^2 + sum I_w + 2 I_out + J_gbout iD^2 + I_cage +
   * (J_E + J_C) (iG iD)^2), T from the DemoCar's full-load line (read here) */
  static const double full[] = {800, 90, 2000, 140, 4000, 160, 6000, 130, 6500, 0};
  cmPtPrm p;
  ENSURE(demoPt(&p) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.Iwheel[0] = in.Iwheel[1] = 1.0;
  in.Iwheel[2] = in.Iwheel[3] = 0.9;
  in.gear = 1;
  in.clutch = 0.0;
  in.gas = 1.0;
  sled s = {1339.0, 0.3, 4e5, 10.0, 0.0};
  double om[4];
  for (int k = 0; k < 4; k++) om[k] = s.v / s.R;
  cm_ptSetRolling(&pt, om, 1);
  const double iT = 3.5 * 4.1;
  const double jred = s.m * s.R * s.R + 3.8 + 2 * 0.001 + (0.02 + 0.0 + 0.002) * 4.1 * 4.1 +
                      (0.2 + 0.01 + 0.01 + 0.005) * iT * iT;
  double v0 = s.v, texp = 0.0;
  for (int i = 0; i < 500; i++) {
    double n = pt.omE / RPM;
    texp += lineEval(full, 5, n) / 500.0;           /* mean engine torque over the interval */
    ENSURE(sledStep(&pt, &in, &s) == 0);
  }
  double a = (s.v - v0) / 0.5;
  double aexp = texp * iT * s.R / jred;
  ENSURE_NEAR(a / aexp, 1.0, 0.02);
  cm_ptFree(&pt);
}

static void pt_energy_balance(void) {
  /* standing start (clutch released over 1 s, full gas) then 2 s locked, DemoCar powertrain:
   * engine work int T_E w_E dt = kinetic energy gain (car, wheels, every shaft) + clutch
   * losses int T_cl (w_E - w_C) dt (incl. its spring energy) + tire slip losses */
  cmPtPrm p;
  ENSURE(demoPt(&p) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.gear = 1;
  in.gas = 1.0;
  in.ignition = 1;
  sled s = {1300.0, 0.3, 2e5, 0.0, 0.0};
  const double JE = 0.2 + 0.01, JC = 0.01 + 0.005, Jgb = 0.02 + 0.002, Iout = 0.001;
  double ke0 = 0.5 * JE * pt.omE * pt.omE, wEng = 0.0, wCl = 0.0;
  for (int i = 0; i < 3000; i++) {
    in.clutch = i < 1000 ? 1.0 - i / 1000.0 : 0.0;
    double omE0 = pt.omE, omC0 = pt.omC;
    ENSURE(sledStep(&pt, &in, &s) == 0);
    /* trapezoidal power of the torques over the step */
    wEng += in.dt * pt.o.engTrq * 0.5 * (omE0 + pt.omE);
    wCl += in.dt * pt.o.clTrqC2GB * 0.5 * ((omE0 - omC0) + (pt.omE - pt.omC));
  }
  double wc = 0.5 * (pt.om[0] + pt.om[1]);
  double ke = 0.5 * JE * pt.omE * pt.omE + 0.5 * JC * pt.omC * pt.omC +
              0.5 * Jgb * (4.1 * wc) * (4.1 * wc) + 0.5 * s.m * s.v * s.v;
  for (int k = 0; k < 4; k++) ke += 0.5 * (1.0 + (k < 2 ? Iout : 0.0)) * pt.om[k] * pt.om[k];
  double rhs = (ke - ke0) + wCl + s.wTire;
  ENSURE(wEng > 1e4);
  ENSURE_NEAR(rhs / wEng, 1.0, 0.01);
  cm_ptFree(&pt);
}


/* --- converter and automatic gearbox ----------------------------------------------------- */

static int autoPt(cmPtPrm* p) {
  char path[1024];
  snprintf(path, sizeof path, "%s/Vehicle/DemoCar_Auto", cmt_datadir());
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  int rc = cmi_readFile(path, &dg, &f) == 0 && cmi_ptRead(f, p, &dg) == 1 ? 0 : -1;
  if (rc) fprintf(stderr, "%s", cmi_diagText(&dg));
  cmi_free(f);
  cmi_diagFree(&dg);
  return rc;
}

static void pt_converter_stall(void) {
  /* DemoCar_Auto at full gas in D against braked wheels: the turbine stands (s = 0), the
   * engine settles where its full-load torque equals the pump torque k_E(0) w^2
   * (k_E(0) = 2e-3 Nm s^2 in the file), and the turbine torque is mue(0) = 2.2 times it */
  static const double full[] = {800, 90, 2000, 140, 4000, 160, 6000, 130, 6500, 0};
  const double k0 = 2.0e-3, mue0 = 2.2;
  cmPtPrm p;
  ENSURE(autoPt(&p) == 0);
  ENSURE(p.cl.kind == CM_PT_CL_CONVERTER && p.gb.kind == CM_PT_GB_AUTO);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.gear = 1;
  in.gas = 1.0;
  for (int k = 0; k < 4; k++) in.Tbrake[k] = 1e4;
  char err[128];
  for (int i = 0; i < 5000; i++) ENSURE(cm_ptStep(&pt, &in, err, sizeof err) == 0);
  ENSURE(pt.o.gbGearNo == 1);
  ENSURE_NEAR(pt.o.clRotvOut, 0.0, 1e-9);
  /* the stall speed by bisection on T_full(w) - k0 w^2 */
  double lo = 800 * RPM, hi = 6500 * RPM;
  for (int it = 0; it < 60; it++) {
    double w = 0.5 * (lo + hi);
    if (lineEval(full, 5, w / RPM) > k0 * w * w) lo = w;
    else hi = w;
  }
  double w = 0.5 * (lo + hi);
  ENSURE_NEAR(pt.o.engRotv / w, 1.0, 1e-4);
  ENSURE_NEAR(pt.o.clTrqE2C, k0 * w * w, 1e-3 * k0 * w * w);
  ENSURE_NEAR(pt.o.clTrqC2GB / pt.o.clTrqE2C, mue0, 1e-6);
  /* the gearbox passes iG times it to the driveline (EQ 50), all held by the brakes */
  ENSURE_NEAR(pt.o.gbTrqGB2DL, 3.5 * pt.o.clTrqC2GB, 1e-6 * pt.o.gbTrqGB2DL);
  cm_ptFree(&pt);
}

static void pt_converter_coupling(void) {
  /* EQ 47-48 at s = 0.9 (k_E 1e-3, mue 0.98) and in overrun at s = 1/0.9 */
  cmPtPrm p;
  ENSURE(autoPt(&p) == 0);
  double tout, tin = cm_ptConverter(&p.cl, 300.0, 270.0, &tout);
  ENSURE_NEAR(tin, 1e-3 * 300.0 * 300.0, 1e-9);
  ENSURE_NEAR(tout, 0.98 * tin, 1e-9);
  tin = cm_ptConverter(&p.cl, 270.0, 300.0, &tout);
  ENSURE_NEAR(tin, -1e-3 * 300.0 * 300.0, 1e-9);
  ENSURE_NEAR(tout, tin, 1e-12);
  cm_ptClutchFree(&p.cl);
  cm_ptEngineFree(&p.eng);
}

static void pt_auto_shift_speeds(void) {
  cmPtPrm p;
  ENSURE(autoPt(&p) == 0);
  const cmPtGearBox* g = &p.gb;
  /* the file: gear 2 down / up 1100 / 2200 rpm at gas 0, 2500 / 5500 at gas 1 */
  ENSURE(cm_ptGearAuto(g, 1, 2, 3800 * RPM, 0.5, 1) == 2);   /* up at gas 0.5: 3850 rpm */
  ENSURE(cm_ptGearAuto(g, 1, 2, 3900 * RPM, 0.5, 1) == 3);
  ENSURE(cm_ptGearAuto(g, 1, 2, 3900 * RPM, 0.5, 0) == 2);   /* within the delay */
  ENSURE(cm_ptGearAuto(g, 1, 2, 1790 * RPM, 0.5, 1) == 1);   /* down at gas 0.5: 1800 rpm */
  ENSURE(cm_ptGearAuto(g, 1, 2, 1810 * RPM, 0.5, 1) == 2);
  ENSURE(cm_ptGearAuto(g, 1, 5, 9000 * RPM, 1.0, 1) == 5);   /* no 6th gear */
  ENSURE(cm_ptGearAuto(g, 1, 1, 0.0, 1.0, 1) == 1);          /* no gear 0 from D */
  ENSURE(cm_ptGearAuto(g, 1, 0, 0.0, 0.0, 0) == 1);          /* N -> D: first gear */
  ENSURE(cm_ptGearAuto(g, 0, 3, 0.0, 0.0, 1) == 0);
  ENSURE(cm_ptGearAuto(g, -1, 0, 0.0, 0.0, 1) == -1);
  /* on the sled at full gas: each up shift comes when the gearbox input passes 5500 rpm,
   * the gear in force is followed by the ratio ramp (nFit 200) and never skips a gear */
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  in.gear = 1;
  in.gas = 1.0;
  sled s = {1300.0, 0.3, 2e5, 0.0, 0.0};
  int gear = 0, nshift = 0;
  double tlast = -10.0;
  for (int i = 0; i < 20000 && gear < 4; i++) {
    double ref = pt.o.gbRotvIn;
    ENSURE(sledStep(&pt, &in, &s) == 0);
    if (pt.o.gbGearNo != gear) {
      if (gear > 0) {
        ENSURE(pt.o.gbGearNo == gear + 1);
        ENSURE(ref > 5500 * RPM && ref < 5600 * RPM);
        ENSURE(i * 0.001 - tlast >= 1.0);                  /* Delay 1 s */
        nshift++;
      }
      gear = pt.o.gbGearNo;
      tlast = i * 0.001;
    }
  }
  ENSURE(nshift == 3);
  cm_ptFree(&pt);
}

/* --- differentials and couplings (8.2.3-8.2.4) ----------------------------------------- */

/* wheels on rollers: tire torque C_k (omRef - om_k), implicit in its slope */
static void rollers(cmPt* pt, cmPtIn* in, const double C[4], double omRef, int steps) {
  char err[128];
  for (int i = 0; i < steps; i++) {
    for (int k = 0; k < 4; k++) {
      in->tauTire[k] = C[k] * (omRef - pt->om[k]);
      in->dTauTire[k] = -C[k];
    }
    if (cm_ptStep(pt, in, err, sizeof err) != 0) {
      cmt_fail(__FILE__, __LINE__, "%s", err);
      return;
    }
  }
}

/* GenFront with massless differential internals: drive torque = output shaft torque */
static void diffPrm(cmPtPrm* p, int cplKind) {
  basePrm(p, kFlatDrag, 1, kFlatFull, 1);
  p->eng.rotvOff = 0.0;
  p->diff[0].Iout = 0.0;
  p->diff[0].Icage = 0.0;
  p->diff[0].cpl.kind = cplKind;
  p->diff[0].cpl.amp = 1.0;
}

static void diffIn(cmPtIn* in, double gas) {
  baseIn(in);
  in->clutch = 0.0;
  in->gas = gas;
  in->gear = 1;
}

static void pt_trqsens_bias(void) {
  /* EQ 32-35: while the coupling slips, T_high / T_low = TB (driven: cage torque >= 0,
   * dragged: < 0). Left wheel weakly held (C 20), right strongly (C 200): locked, the
   * torques would be 1:10, so the coupling must slip and the bias holds exactly. */
  for (int dragged = 0; dragged <= 1; dragged++) {
    cmPtPrm p;
    diffPrm(&p, CM_PT_CPL_TRQSENS);
    p.diff[0].cpl.tbDriven = 3.0;
    p.diff[0].cpl.tbDragged = 1.5;
    cmPt pt;
    cm_ptInit(&pt, &p);
    cmPtIn in;
    diffIn(&in, dragged ? 0.0 : 1.0);
    double om[4] = {20, 20, 20, 20};
    cm_ptSetRolling(&pt, om, 1);
    const double C[4] = {20.0, 200.0, 0.0, 0.0};
    /* dragged: the rollers turn at 25 rad/s, the engine (drag -20 Nm) brakes */
    rollers(&pt, &in, C, dragged ? 25.0 : 0.0, 10000);
    double tl = pt.o.trqDrive[0], tr = pt.o.trqDrive[1];
    double tb = dragged ? 1.5 : 3.0;
    ENSURE(dragged ? (tl + tr < 0.0) : (tl + tr > 0.0));
    ENSURE(fabs(pt.om[0] - pt.om[1]) > 1.0);     /* it slips */
    double hi = fmax(fabs(tl), fabs(tr)), lo = fmin(fabs(tl), fabs(tr));
    ENSURE_NEAR(hi / lo, tb, 1e-3 * tb);
    /* the more strongly held wheel gets the higher torque: driven the right one (slower),
     * dragged also the right one (it is held at the roller speed, the left one is braked) */
    ENSURE(fabs(tr) > fabs(tl));
    /* Trq_Cpl2B: the locking torque on the right side = (T_high - T_low) / 2 in magnitude */
    ENSURE_NEAR(fabs(pt.o.cplTrq2B[0]), 0.5 * (hi - lo), 1e-6 * hi);
    cm_ptFree(&pt);
  }
}

/* the test's own Visco characteristic: the table {0 0, 10 100, 50 200} mirrored, times 2 */
static double viscoRef(double dw) {
  double a = fabs(dw), t;
  if (a <= 10.0) t = 10.0 * a;
  else if (a <= 50.0) t = 100.0 + (a - 10.0) * 2.5;
  else t = 200.0;
  return 2.0 * (dw < 0.0 ? -t : t);
}

static void pt_visco_table(void) {
  static const double tab[] = {0, 0, 10, 100, 50, 200};
  cmPtPrm p;
  diffPrm(&p, CM_PT_CPL_VISCO);
  cmu_lut1InitPairs(&p.diff[0].cpl.trq, tab, 3, CMU_EXTRAP_HOLD);
  p.diff[0].cpl.amp = 2.0;
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  diffIn(&in, 1.0);
  double om[4] = {20, 20, 20, 20};
  cm_ptSetRolling(&pt, om, 1);
  const double C[4] = {20.0, 200.0, 0.0, 0.0};
  int seen = 0;
  for (int i = 0; i < 2000; i++) {
    rollers(&pt, &in, C, 0.0, 2);
    /* left side gets +T, right -T on top of the equal halves: (tL - tR) / 2 = T(wR - wL) */
    double t = 0.5 * (pt.o.trqDrive[0] - pt.o.trqDrive[1]);
    double ref = viscoRef(pt.om[1] - pt.om[0]);
    ENSURE_NEAR(t, ref, 1e-6 * (1.0 + fabs(ref)));
    ENSURE_NEAR(pt.o.cplTrq2B[0], -ref, 1e-6 * (1.0 + fabs(ref)));
    if (fabs(pt.om[1] - pt.om[0]) > 10.0) seen |= 2;
    else if (fabs(pt.om[1] - pt.om[0]) > 0.5) seen |= 1;
  }
  ENSURE(seen == 3);                              /* both segments of the table were used */
  cm_ptFree(&pt);
}

static void pt_locked_equal_speeds(void) {
  for (int mount = 0; mount < 3; mount++) {
    cmPtPrm p;
    diffPrm(&p, CM_PT_CPL_LOCKED);
    p.diff[0].cpl.mount = mount;                  /* any mounting locks the differential */
    cmPt pt;
    cm_ptInit(&pt, &p);
    cmPtIn in;
    diffIn(&in, 1.0);
    double om[4] = {20, 20, 20, 20};
    cm_ptSetRolling(&pt, om, 1);
    const double C[4] = {20.0, 200.0, 0.0, 0.0};
    for (int i = 0; i < 100; i++) {
      rollers(&pt, &in, C, 0.0, 100);
      ENSURE_NEAR(pt.om[0], pt.om[1], 1e-9 * pt.om[0]);
    }
    /* steady state: one speed w, torques C_k w, so their ratio is C_R / C_L = 10 */
    ENSURE_NEAR(pt.o.trqDrive[1] / pt.o.trqDrive[0], 10.0, 1e-6);
    cm_ptFree(&pt);
  }
}

static void pt_gen4wd_split(void) {
  /* massless differential internals: the centre splits the input torque r : 1 - r, each
   * axle multiplies its share by its ratio: front / rear = r iF / ((1 - r) iR) */
  const double r = 0.7, iF = 4.1, iR = 3.9;
  for (int cpl = 0; cpl <= 1; cpl++) {
    cmPtPrm p;
    basePrm(&p, kFlatDrag, 1, kFlatFull, 1);
    p.kind = CM_PT_GEN4WD;
    p.eng.rotvOff = 0.0;
    for (int ax = 0; ax < 2; ax++) {
      memset(&p.diff[ax], 0, sizeof p.diff[ax]);
      p.diff[ax].i = ax ? iR : iF;
    }
    cmPtDiff* cd = &p.diff[CM_PT_CDIFF];
    memset(cd, 0, sizeof *cd);
    cd->i = 1.2;
    cd->ratioF = r;
    if (cpl) cd->cpl.kind = CM_PT_CPL_LOCKED;
    char err[128];
    ENSURE(cm_ptCheck(&p, err, sizeof err) == 0);
    cmPt pt;
    cm_ptInit(&pt, &p);
    cmPtIn in;
    diffIn(&in, 1.0);
    double om[4] = {20, 20, 20 * iF / iR, 20 * iF / iR};
    cm_ptSetRolling(&pt, om, 1);
    const double C[4] = {50.0, 50.0, 50.0, 20.0};
    for (int i = 0; i < 50; i++) {
      rollers(&pt, &in, C, 0.0, 20);
      double tf = pt.o.trqDrive[0] + pt.o.trqDrive[1], tr = pt.o.trqDrive[2] + pt.o.trqDrive[3];
      /* open axles: equal torques left and right */
      ENSURE_NEAR(pt.o.trqDrive[2], pt.o.trqDrive[3], 1e-9 * fabs(tr));
      if (!cpl) ENSURE_NEAR(tf / tr, r * iF / ((1.0 - r) * iR), 1e-9);
      /* gearbox input = iG x i_in2cent x (r wFin + (1 - r) wRin), wXin = iX (L + R) / 2 */
      double wfi = iF * 0.5 * (pt.om[0] + pt.om[1]), wri = iR * 0.5 * (pt.om[2] + pt.om[3]);
      ENSURE_NEAR(pt.o.gbRotvIn, 3.5 * 1.2 * (r * wfi + (1.0 - r) * wri), 1e-9 * pt.o.gbRotvIn);
      ENSURE_NEAR(pt.o.diffRotvIn[0], wfi, 1e-9 * wfi);
      /* a locked centre: both axle inputs turn together */
      if (cpl) ENSURE_NEAR(wfi, wri, 1e-9 * wfi);
    }
    if (cpl) {
      /* locked, the torque follows the grip: no longer the fixed split */
      double tf = pt.o.trqDrive[0] + pt.o.trqDrive[1], tr = pt.o.trqDrive[2] + pt.o.trqDrive[3];
      ENSURE(fabs(tf / tr - r * iF / ((1.0 - r) * iR)) > 0.1);
    }
    cm_ptFree(&pt);
  }
}


static void hangonPrm(cmPtPrm* p, int kind, int cpl) {
  basePrm(p, kFlatDrag, 1, kFlatFull, 1);
  p->kind = kind;
  p->eng.rotvOff = 0.0;
  for (int d = 0; d < CM_PT_NDIFF; d++) memset(&p->diff[d], 0, sizeof p->diff[d]);
  p->diff[CM_PT_FDIFF].i = 4.1;
  p->diff[CM_PT_RDIFF].i = 3.9;
  cmPtDiff* h = &p->diff[CM_PT_HANGON];
  h->i = 1.05;
  h->rotvOpen = 1e38;
  h->cpl.kind = cpl;
  h->cpl.amp = 2.0;
}

static void pt_hangon_visco(void) {
  /* Gen2p2Front, the front wheels weakly held (C 20), the rear strongly (C 200): the front
   * spins, the hang-on coupling's input (gearbox output / HangOn.i) runs faster than its
   * output (the rear differential input iR (RL + RR) / 2), and the rear axle gets the Visco
   * torque of that difference times iR (massless hang-on parts) */
  static const double tab[] = {0, 0, 10, 100, 50, 200};
  cmPtPrm p;
  hangonPrm(&p, CM_PT_GEN2P2FRONT, CM_PT_CPL_VISCO);
  cmu_lut1InitPairs(&p.diff[CM_PT_HANGON].cpl.trq, tab, 3, CMU_EXTRAP_HOLD);
  char err[128];
  ENSURE(cm_ptCheck(&p, err, sizeof err) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  diffIn(&in, 1.0);
  double om[4] = {20, 20, 20 * 4.1 / 3.9 / 1.05, 20 * 4.1 / 3.9 / 1.05};
  cm_ptSetRolling(&pt, om, 1);
  const double C[4] = {20.0, 20.0, 200.0, 200.0};
  int seen = 0;
  double dwPrev = 0.0;
  for (int i = 0; i < 2000; i++) {
    rollers(&pt, &in, C, 0.0, 1);
    double hin = 4.1 * 0.5 * (pt.om[0] + pt.om[1]) / 1.05, hout = 3.9 * 0.5 * (pt.om[2] + pt.om[3]);
    double t = viscoRef(hout - hin);                  /* along hout - hin, on the input side */
    double rear = pt.o.trqDrive[2] + pt.o.trqDrive[3];
    /* exact within a table segment; in the step that crosses a node the slope of the last
     * one is used (linearization), off by at most the slope change x the speed change */
    double tol = 1e-6 * (1.0 + fabs(rear)) + 2.0 * 10.0 * fabs((hout - hin) - dwPrev);
    dwPrev = hout - hin;
    ENSURE_NEAR(rear, -3.9 * t, 3.9 * tol);
    ENSURE_NEAR(pt.o.cplTrq2B[CM_PT_HANGON], -t, tol);
    ENSURE_NEAR(pt.o.hangOnDrotv, hin - hout, 1e-9 * (1.0 + hin));
    if (hin - hout > 50.0) seen |= 2;                  /* the held end of the table */
    else if (hin - hout > 10.0) seen |= 1;             /* its second segment */
  }
  ENSURE(seen == 3);
  ENSURE(pt.o.trqDrive[2] > 0.0);
  cm_ptFree(&pt);
}

static void pt_hangon_locked_and_open(void) {
  /* Gen2p2Rear with a locked hang-on: the front differential input turns with the gearbox
   * output / HangOn.i at every step */
  cmPtPrm p;
  hangonPrm(&p, CM_PT_GEN2P2REAR, CM_PT_CPL_LOCKED);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  diffIn(&in, 1.0);
  double om[4] = {20, 20, 20, 20};
  cm_ptSetRolling(&pt, om, 1);
  const double C[4] = {200.0, 200.0, 20.0, 20.0};
  for (int i = 0; i < 200; i++) {
    rollers(&pt, &in, C, 0.0, 5);
    double gbout = 3.9 * 0.5 * (pt.om[2] + pt.om[3]), fin = 4.1 * 0.5 * (pt.om[0] + pt.om[1]);
    ENSURE_NEAR(fin, gbout / 1.05, 1e-9 * gbout);
  }
  ENSURE(pt.o.trqDrive[0] > 0.0);
  cm_ptFree(&pt);
  /* Gen2p2Front dragged (gas 0, the rollers drive the car at 25 rad/s): with rotv_open below
   * the hang-on speed the rear is disconnected (no torque), without it the lock brakes it too */
  for (int open = 0; open <= 1; open++) {
    hangonPrm(&p, CM_PT_GEN2P2FRONT, CM_PT_CPL_LOCKED);
    if (open) p.diff[CM_PT_HANGON].rotvOpen = 10.0;
    cm_ptInit(&pt, &p);
    diffIn(&in, 0.0);
    double om2[4] = {25, 25, 25 * 4.1 / 3.9 / 1.05, 25 * 4.1 / 3.9 / 1.05};
    cm_ptSetRolling(&pt, om2, 1);
    const double C2[4] = {200.0, 200.0, 200.0, 200.0};
    rollers(&pt, &in, C2, 25.0, 1000);
    double rear = pt.o.trqDrive[2] + pt.o.trqDrive[3];
    ENSURE(pt.o.gbTrqGB2DL < 0.0);                   /* dragged */
    if (open) ENSURE_NEAR(rear, 0.0, 1e-9);
    else ENSURE(rear < -1.0);
    cm_ptFree(&pt);
  }
}

static void pt_genrear_drives_rear(void) {
  cmPtPrm p;
  diffPrm(&p, CM_PT_CPL_NONE);
  p.kind = CM_PT_GENREAR;
  p.diff[1] = p.diff[0];
  memset(&p.diff[0], 0, sizeof p.diff[0]);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  diffIn(&in, 1.0);
  double om[4] = {20, 20, 20, 20};
  cm_ptSetRolling(&pt, om, 1);
  const double C[4] = {50.0, 50.0, 50.0, 50.0};
  rollers(&pt, &in, C, 0.0, 500);
  ENSURE_NEAR(pt.o.trqDrive[0], 0.0, 1e-9);
  ENSURE_NEAR(pt.o.trqDrive[1], 0.0, 1e-9);
  ENSURE(pt.o.trqDrive[2] > 100.0);
  ENSURE_NEAR(pt.o.trqDrive[2], pt.o.trqDrive[3], 1e-9 * pt.o.trqDrive[2]);
  ENSURE_NEAR(pt.o.gbRotvIn, 3.5 * 4.1 * 0.5 * (pt.om[2] + pt.om[3]), 1e-9 * pt.o.gbRotvIn);
  cm_ptFree(&pt);
}

static const char kCorpusPt[] =
    "PowerTrain.Kind = Generic 1\n"
    "PowerTrain.Engine.Kind = Mapping 1\n"
    "PowerTrain.Engine.I = 0.197\n"
    "PowerTrain.Engine.Crankshaft.Orientation = x-axis\n"
    "PowerTrain.Engine.Mapping.Kind = DragFullLoad\n"
    "PowerTrain.Engine.TrqKl15Off = -80.0\n"
    "PowerTrain.Engine.rotvOff = 500.0\n"
    "PowerTrain.Engine.nIdle = 806.23\n"
    "PowerTrain.Engine.Exponent = 0.8\n"
    "PowerTrain.Engine.DragPower.Amplify = 1.0\n"
    "PowerTrain.Engine.DragPower:\n\t500 -10\n\t600 0\n\t700 5\n\t800 0\n\t2000 -20\n"
    "PowerTrain.Engine.FullLoadPower.Amplify = 1.0\n"
    "PowerTrain.Engine.FullLoadPower:\n\t500 10\n\t2000 155\n"
    "PowerTrain.Engine.Turbo.Active = 0\n"
    "PowerTrain.Clutch.Kind = Manual 1\n"
    "PowerTrain.Clutch.I_in = 0.012\n"
    "PowerTrain.Clutch.I_out = 0.012\n"
    "PowerTrain.Clutch.Trq_max = 705.0\n"
    "PowerTrain.Clutch.c.Kind = Linear\n"
    "PowerTrain.Clutch.c = 1500.0\n"
    "PowerTrain.GearBox.Kind = Manual 1\n"
    "PowerTrain.GearBox.I_in = 0.001\n"
    "PowerTrain.GearBox.I_out = 0.087\n"
    "PowerTrain.GearBox.iForwardGears = 4.822 2.82 1.815 1.284 1.0 0.856\n"
    "PowerTrain.GearBox.iBackwardGears = -4.822\n"
    "PowerTrain.GearBox.nFit = 50\n"
    "PowerTrain.GearBox.EtaForwardGears = 0.95 0.95 0.95 0.95 0.95 0.95\n"
    "PowerTrain.DL.Kind = GenRear 1\n"
    "PowerTrain.DL.FlexShaft = 0\n"
    "PowerTrain.DL.RDiff.i = 2.788\n"
    "PowerTrain.DL.RDiff.I_in = 0.001\n"
    "PowerTrain.DL.RDiff.I_out = 0.001\n"
    "PowerTrain.DL.RDiff.I_Cage = 0.0\n"
    "PowerTrain.DL.RDiff.Cpl.Kind =\n"
    "PowerTrain.DL.TrqExt2DiffOn = 0\n"
    "PowerTrain.DL.TrqExt2WheelOn = 0\n";

static void pt_read_corpus(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readMem("V", kCorpusPt, sizeof kCorpusPt - 1, &dg, &f) == 0);
  cmPtPrm p;
  int rc = cmi_ptRead(f, &p, &dg);
  if (rc != 1) cmt_fail(__FILE__, __LINE__, "%s", cmi_diagText(&dg));
  ENSURE(rc == 1);
  ENSURE(p.kind == CM_PT_GENREAR);
  ENSURE_NEAR(p.eng.I, 0.197, 0.0);
  ENSURE_NEAR(p.eng.rotvOff, 500 * RPM, 1e-9);
  ENSURE_NEAR(p.cl.kFP, 1500.0, 0.0);
  ENSURE_NEAR(p.cl.trqKd, 705.0, 0.0);
  ENSURE(p.gb.nFwd == 6 && p.gb.nBwd == 1);
  ENSURE_NEAR(p.gb.iBwd[0], -4.822, 0.0);
  ENSURE_NEAR(p.diff[CM_PT_RDIFF].i, 2.788, 0.0);
  ENSURE(dg.nerr == 0 && dg.nwarn == 1);   /* EtaForwardGears: not modelled */
  char err[128];
  ENSURE(cm_ptCheck(&p, err, sizeof err) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  ENSURE_NEAR(pt.omE, 800 * RPM, 1e-9);
  cm_ptFree(&pt);
  cmi_free(f);
  cmi_diagFree(&dg);
}


static const char k4wd[] =
    "PowerTrain.Kind = Generic 1\n"
    "PowerTrain.DL.Kind = Gen4WD 1\n"
    "PowerTrain.Engine.Kind = Mapping 1\n"
    "PowerTrain.Engine.I = 0.2\n"
    "PowerTrain.Engine.DragPower:\n\t500 -10\n\t800 0\n\t2000 -20\n"
    "PowerTrain.Engine.FullLoadPower:\n\t500 10\n\t2000 155\n"
    "PowerTrain.ECU.Kind = Basic 1\n"
    "PowerTrain.ECU.ISCtrl.Active = 1\n"
    "PowerTrain.ECU.ISCtrl.rotvOff = 1000.0\n"
    "PowerTrain.ECU.ISCtrl.p = 0.2\n"
    "PowerTrain.ECU.TrqCtrl.p = 0.002\n"
    "PowerTrain.Clutch.Kind = Manual 1\n"
    "PowerTrain.GearBox.Kind = Manual 1\n"
    "PowerTrain.GearBox.iForwardGears = 3.5 2.0\n"
    "PowerTrain.DL.FDiff.i = 4.1\n"
    "PowerTrain.DL.FDiff.Cpl.Kind = Visco 1\n"
    "PowerTrain.DL.FDiff.Cpl.Mounting = in2right\n"
    "PowerTrain.DL.FDiff.Cpl.k = 10.0\n"
    "PowerTrain.DL.FDiff.Cpl.Trq_Amplify = 2.0\n"
    "PowerTrain.DL.FDiff.Cpl.Trq_drotv:\n\t0 0\n\t15 150\n\t30 250\n"
    "PowerTrain.DL.RDiff.i = 3.9\n"
    "PowerTrain.DL.RDiff.Cpl.Kind = TrqSensing 1\n"
    "PowerTrain.DL.RDiff.Cpl.TrqBias_Driven = 3.0\n"
    "PowerTrain.DL.RDiff.Cpl.TrqSensing.TrqBias_Dragged = 1.2\n"
    "PowerTrain.DL.CDiff.i_in2cent = 1.1\n"
    "PowerTrain.DL.CDiff.I_out_front = 0.01\n"
    "PowerTrain.DL.CDiff.TrqRatio_front = 0.35\n"
    "PowerTrain.DL.CDiff.Cpl.Kind = Locked\n"
    "PowerTrain.DL.CDiff.Cpl.Mounting = in2rear\n";

static void pt_read_4wd(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readMem("V", k4wd, sizeof k4wd - 1, &dg, &f) == 0);
  cmPtPrm p;
  int rc = cmi_ptRead(f, &p, &dg);
  if (rc != 1) cmt_fail(__FILE__, __LINE__, "%s", cmi_diagText(&dg));
  ENSURE(rc == 1);
  ENSURE(p.kind == CM_PT_GEN4WD);
  ENSURE(p.eng.iscOn == 1);
  ENSURE_NEAR(p.eng.iscP, 0.2, 0.0);
  ENSURE_NEAR(p.eng.iscI, 50.0, 0.0);
  ENSURE_NEAR(p.eng.iscRotvOff, 1000 * RPM, 1e-9);
  const cmPtDiff *fd = &p.diff[CM_PT_FDIFF], *rd = &p.diff[CM_PT_RDIFF], *cd = &p.diff[CM_PT_CDIFF];
  ENSURE(fd->cpl.kind == CM_PT_CPL_VISCO && fd->cpl.mount == CM_PT_MNT_IN2B);
  ENSURE_NEAR(fd->cpl.amp, 2.0, 0.0);
  ENSURE(fd->cpl.trq.n == 3);
  /* mirrored table times the amplification: T(-20) = -2 (150 + 5/15 100) */
  ENSURE_NEAR(cm_ptCplVisco(&fd->cpl, -20.0, NULL), -2.0 * (150.0 + 100.0 / 3.0), 1e-9);
  ENSURE(rd->cpl.kind == CM_PT_CPL_TRQSENS && rd->cpl.mount == CM_PT_MNT_A2B);
  ENSURE_NEAR(rd->cpl.tbDriven, 3.0, 0.0);
  ENSURE_NEAR(rd->cpl.tbDragged, 1.2, 0.0);
  /* EQ 35 */
  ENSURE_NEAR(cm_ptCplLockRatio(&rd->cpl, 100.0), 0.5, 1e-12);
  ENSURE_NEAR(cm_ptCplLockRatio(&rd->cpl, -100.0), 0.2 / 2.2, 1e-12);
  ENSURE_NEAR(rd->i, 3.9, 0.0);
  ENSURE_NEAR(cd->i, 1.1, 0.0);
  ENSURE_NEAR(cd->IoutF, 0.01, 0.0);
  ENSURE_NEAR(cd->ratioF, 0.35, 0.0);
  ENSURE(cd->cpl.kind == CM_PT_CPL_LOCKED && cd->cpl.mount == CM_PT_MNT_IN2B);
  ENSURE(dg.nerr == 0 && dg.nwarn == 1);   /* ECU.TrqCtrl: not modelled */
  char err[128];
  ENSURE(cm_ptCheck(&p, err, sizeof err) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cm_ptFree(&pt);
  cmi_free(f);
  cmi_diagClear(&dg);
  /* a parameter of another coupling kind: read, unused, a warning */
  ENSURE(cmi_readMem("V", k4wd, sizeof k4wd - 1, &dg, &f) == 0);
  cmi_set(f, "PowerTrain.DL.CDiff.Cpl.TrqBias_Driven", "2.0");
  ENSURE(cmi_ptRead(f, &p, &dg) == 1);
  ENSURE(dg.nerr == 0 && dg.nwarn == 2);
  ENSURE(strstr(cmi_diagText(&dg), "PowerTrain.DL.CDiff.Cpl.TrqBias_Driven: warning: not used by Cpl.Kind 'Locked' (ignored)") != NULL);
  cm_ptInit(&pt, &p);
  cm_ptFree(&pt);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void pt_read_bad_driveline(void) {
  /* each a "path:line: key: message" (cmi_set marks the changed value "(set with -D)") */
  static const struct { const char* key; const char* val; const char* msg; } bad[] = {
      {"PowerTrain.DL.FDiff.Cpl.Kind", "Magic 1", "kind 'Magic' is not supported (supported: Visco, TrqSensing, Locked)"},
      {"PowerTrain.DL.FDiff.Cpl.Mounting", "front2rear", "mounting 'front2rear' is not known (left2right, in2left, in2right)"},
      {"PowerTrain.DL.CDiff.Cpl.Mounting", "left2right", "mounting 'left2right' is not known (front2rear, in2front, in2rear)"},
      {"PowerTrain.DL.CDiff.TrqRatio_front", "1.0", "must be between 0 and 1 (both excluded)"},
      {"PowerTrain.DL.RDiff.Cpl.TrqBias_Driven", "0.5", "must be >= 1"},
      {"PowerTrain.ECU.ISCtrl.LoadMax", "2", "must be 0..1"},
      {"PowerTrain.ECU.Kind", "Fancy 1", "kind 'Fancy' is not supported (supported: Basic)"},
      {"PowerTrain.DL.FDiff.Cpl.Trq_drotv", "x", ""},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    cmiDiag dg;
    cmi_diagInit(&dg);
    cmiFile* f = NULL;
    ENSURE(cmi_readMem("V", k4wd, sizeof k4wd - 1, &dg, &f) == 0);
    cmi_set(f, bad[i].key, bad[i].val);
    cmPtPrm p;
    ENSURE(cmi_ptRead(f, &p, &dg) == -1);
    const char* t = cmi_diagText(&dg);
    if (strncmp(t, "V:", 2) != 0 || !strstr(t, bad[i].key) || !strstr(t, bad[i].msg))
      cmt_fail(__FILE__, __LINE__, "%s: got %s", bad[i].key, cmi_diagText(&dg));
    cmi_free(f);
    cmi_diagFree(&dg);
  }
}

static void pt_quantities(void) {
  /* the PT.* names of 12.3 this powertrain has, and Vhcl.Engine.* / Vhcl.GearBox.rotv_in of
   * 12.2: Gen4WD registers all three differentials, couplings only where there is one */
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  p.kind = CM_PT_GEN4WD;
  p.diff[1] = p.diff[0];
  p.diff[2].i = 1.0;
  p.diff[2].ratioF = 0.5;
  p.diff[2].cpl.kind = CM_PT_CPL_LOCKED;
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmDict* d = cm_dictNew();
  char err[128];
  ENSURE(d && cm_ptRegister(&pt, d, err, sizeof err) == 0);
  static const char* const want[] = {
      "PT.WFL.rotv", "PT.WRR.TrqDrive", "PT.WRL.Trq_B2W", "PT.WFR.rot", "PT.Engine.rotv",
      "PT.Engine.on", "PT.Engine.Starter", "PT.Engine.Trq", "PT.Clutch.Trq_E2C",
      "PT.Clutch.rotv_out", "PT.GearBox.GearNo", "PT.GearBox.Trq_GB2DL", "PT.GearBox.i",
      "PT.GearBox.Trq_ext2GBout", "PT.Gen.DL.FDiff.rotv_in", "PT.Gen.DL.RDiff.Trq_ext2in",
      "PT.Gen.DL.CDiff.rotv_in", "PT.Gen.DL.CDiff.Trq_Cpl2B", "Vhcl.Engine.on",
      "Vhcl.Engine.rotv", "Vhcl.GearBox.rotv_in"};
  for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
    if (cm_dictFind(d, want[i]) < 0) cmt_fail(__FILE__, __LINE__, "%s not registered", want[i]);
  ENSURE(cm_dictFind(d, "PT.Gen.DL.FDiff.Trq_Cpl2B") < 0);   /* no coupling there */
  cm_dictFree(d);
  cm_ptFree(&pt);
}

static void pt_read_shift_table(void) {
  static const char txt[] =
      "PowerTrain.Kind = Generic 1\n"
      "PowerTrain.DL.Kind = GenFront 1\n"
      "PowerTrain.Engine.Kind = Mapping 1\n"
      "PowerTrain.Engine.I = 0.2\n"
      "PowerTrain.Engine.DragPower:\n\t500 -10\n\t800 0\n\t2000 -20\n"
      "PowerTrain.Engine.FullLoadPower:\n\t500 10\n\t2000 155\n"
      "PowerTrain.Clutch.Kind = Converter 1\n"
      "PowerTrain.Clutch.k_E:\n\t0 2e-3\n\t1 0\n"
      "PowerTrain.Clutch.mue:\n\t0 2\n\t1 1\n"
      "PowerTrain.Clutch.LockUp.c = 1000.0\n"
      "PowerTrain.GearBox.Kind = Automatic 1\n"
      "PowerTrain.GearBox.iForwardGears = 3 2\n"
      "PowerTrain.TCU.ShiftCtrl.RotvRef = GearBox_Out\n"
      "PowerTrain.TCU.ShiftCtrl.nShift:\n\t1 1000 4000\n\t2 1500 3750\n"
      "PowerTrain.DL.FDiff.i = 4.1\n";
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readMem("V", txt, sizeof txt - 1, &dg, &f) == 0);
  cmPtPrm p;
  int rc = cmi_ptRead(f, &p, &dg);
  if (rc != 1) cmt_fail(__FILE__, __LINE__, "%s", cmi_diagText(&dg));
  ENSURE(rc == 1);
  ENSURE(p.gb.kind == CM_PT_GB_AUTO && p.gb.refOut == 1);
  ENSURE_NEAR(p.gb.delay, 0.5, 0.0);
  ENSURE(p.gb.nGas[0] == 1 && p.gb.nGas[1] == 1);
  /* the 3-column form holds at any gas */
  ENSURE(cm_ptGearAuto(&p.gb, 1, 2, 3700 * RPM, 0.0, 1) == 2);
  ENSURE(cm_ptGearAuto(&p.gb, 1, 1, 4100 * RPM, 1.0, 1) == 2);
  ENSURE(cm_ptGearAuto(&p.gb, 1, 2, 1400 * RPM, 1.0, 1) == 1);
  ENSURE(dg.nerr == 0 && dg.nwarn == 1);   /* Clutch.LockUp.c: not modelled */
  cmPt pt;
  cm_ptInit(&pt, &p);
  cm_ptFree(&pt);
  /* bad tables: each a message at the row */
  static const struct { const char* tab; const char* msg; } bad[] = {
      {"\t1 1000\n\t2 1500\n", "rows of 3 (gear, down, up) or 4 (gear, gas, down, up) numbers"},
      {"\t1 1000 4000\n\t3 1500 3750\n", "V:25: PowerTrain.TCU.ShiftCtrl.nShift: gear 3: not a forward gear (1..2)"},
      {"\t1 1.0 1000 4000\n\t1 0.5 1000 4000\n\t2 0 1 2\n", "V:25: PowerTrain.TCU.ShiftCtrl.nShift: gear 1: gas values must increase"},
      {"\t1 1000 4000\n\t2 3750 1500\n", "V:25: PowerTrain.TCU.ShiftCtrl.nShift: gear 2: the down shift speed must be below"},
      {"\t1 1000 4000\n", "no row for gear 2"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    char buf[2048];
    const char* cut = strstr(txt, "PowerTrain.TCU.ShiftCtrl.nShift:\n");
    int n0 = (int)(cut - txt) + (int)strlen("PowerTrain.TCU.ShiftCtrl.nShift:\n");
    snprintf(buf, sizeof buf, "%.*s%sPowerTrain.DL.FDiff.i = 4.1\n", n0, txt, bad[i].tab);
    cmiDiag d2;
    cmi_diagInit(&d2);
    cmiFile* f2 = NULL;
    ENSURE(cmi_readMem("V", buf, strlen(buf), &d2, &f2) == 0);
    ENSURE(cmi_ptRead(f2, &p, &d2) == -1);
    if (!strstr(cmi_diagText(&d2), bad[i].msg))
      cmt_fail(__FILE__, __LINE__, "%zu: got %s", i, cmi_diagText(&d2));
    cmi_free(f2);
    cmi_diagFree(&d2);
  }
  cmi_free(f);
  cmi_diagFree(&dg);
}


static void pt_read_hangon(void) {
  static const char txt[] =
      "PowerTrain.Kind = Gen2p2Front\n"
      "PowerTrain.ET.Kind = Mapping\n"
      "PowerTrain.ET.I = 0.2\n"
      "PowerTrain.ET.DragPower:\n\t500 -10\n\t800 0\n\t2000 -20\n"
      "PowerTrain.ET.FullLoadPower:\n\t500 10\n\t2000 155\n"
      "PowerTrain.Clutch.Kind = Manual\n"
      "PowerTrain.GearBox.Kind = Manual\n"
      "PowerTrain.GearBox.iForwardGears = 3.5 2.0\n"
      "PowerTrain.DL.FDiff.i = 4.1\n"
      "PowerTrain.DL.RDiff.i = 3.9\n"
      "PowerTrain.DL.HangOn.i = 1.1\n"
      "PowerTrain.DL.HangOn.I_in = 0.01\n"
      "PowerTrain.DL.HangOn.I_out = 0.02\n"
      "PowerTrain.DL.HangOn.rotv_open = 100\n"
      "PowerTrain.DL.HangOn.Cpl.Kind = Visco\n"
      "PowerTrain.DL.HangOn.Cpl.Trq_Amplify = 1.5\n"
      "PowerTrain.DL.HangOn.Cpl.Trq_drotv:\n\t0 0\n\t10 200\n";
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readMem("V", txt, sizeof txt - 1, &dg, &f) == 0);
  cmPtPrm p;
  int rc = cmi_ptRead(f, &p, &dg);
  if (rc != 1) cmt_fail(__FILE__, __LINE__, "%s", cmi_diagText(&dg));
  ENSURE(rc == 1);
  ENSURE(p.kind == CM_PT_GEN2P2FRONT);
  const cmPtDiff* h = &p.diff[CM_PT_HANGON];
  ENSURE_NEAR(h->i, 1.1, 0.0);
  ENSURE_NEAR(h->Iin, 0.01, 0.0);
  ENSURE_NEAR(h->Iout, 0.02, 0.0);
  ENSURE_NEAR(h->rotvOpen, 100.0, 0.0);
  ENSURE(h->cpl.kind == CM_PT_CPL_VISCO && h->cpl.trq.n == 2);
  ENSURE_NEAR(cm_ptCplVisco(&h->cpl, 5.0, NULL), 150.0, 1e-12);
  ENSURE_NEAR(p.diff[CM_PT_RDIFF].i, 3.9, 0.0);
  ENSURE(dg.nerr == 0 && dg.nwarn == 0);
  char err[128];
  ENSURE(cm_ptCheck(&p, err, sizeof err) == 0);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cm_ptFree(&pt);
  cmi_free(f);
  cmi_diagClear(&dg);
  /* TrqSensing is not a hang-on coupling; rotv_open is a key of Gen2p2Front only */
  ENSURE(cmi_readMem("V", txt, sizeof txt - 1, &dg, &f) == 0);
  cmi_set(f, "PowerTrain.DL.HangOn.Cpl.Kind", "TrqSensing");
  ENSURE(cmi_ptRead(f, &p, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "PowerTrain.DL.HangOn.Cpl.Kind: ") != NULL);
  ENSURE(strstr(cmi_diagText(&dg), "kind 'TrqSensing' is not supported (supported: Visco, Locked)") != NULL);
  cmi_free(f);
  cmi_diagClear(&dg);
  ENSURE(cmi_readMem("V", txt, sizeof txt - 1, &dg, &f) == 0);
  cmi_set(f, "PowerTrain.Kind", "Gen2p2Rear");
  ENSURE(cmi_ptRead(f, &p, &dg) == -1);
  if (!strstr(cmi_diagText(&dg), "V:19: PowerTrain.DL.HangOn.rotv_open: key is not supported by this powertrain")) cmt_fail(__FILE__, __LINE__, "%s", cmi_diagText(&dg));
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void pt_read_unsupported(void) {
  static const char txt[] = "PowerTrain.Kind = Generic 1\nPowerTrain.DL.Kind = GenAxle 1\n";
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readMem("V", txt, sizeof txt - 1, &dg, &f) == 0);
  cmPtPrm p;
  ENSURE(cmi_ptRead(f, &p, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "V:2: PowerTrain.DL.Kind: kind 'GenAxle' is not supported") != NULL);
  cmi_free(f);
  cmi_diagClear(&dg);
  /* an electric drive: named as such */
  static const char bev[] = "PowerTrain.Kind = BEV 1\nPowerTrain.Motor.Kind = Mapping 1\n";
  ENSURE(cmi_readMem("V", bev, sizeof bev - 1, &dg, &f) == 0);
  ENSURE(cmi_ptRead(f, &p, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "V:1: PowerTrain.Kind: kind 'BEV' (battery electric drive) is not supported: electric drives are not part of the reference manual") != NULL);
  cmi_free(f);
  cmi_diagClear(&dg);
  /* the old DemoCar guess: FullLoad: is not a key of the model */
  static const char old[] =
      "PowerTrain.Kind = GenFront 1\nPowerTrain.Engine.Kind = Mapping 1\nPowerTrain.Engine.I = 0.2\n"
      "PowerTrain.Engine.FullLoad:\n\t800 90\n";
  ENSURE(cmi_readMem("V", old, sizeof old - 1, &dg, &f) == 0);
  ENSURE(cmi_ptRead(f, &p, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "PowerTrain.Engine.FullLoad: key is not supported") != NULL);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* --- the step's cache (kinematics, mass matrix, factorizations; pt.h cmPtCache) --------- */

/* the same step on two models, one with its cache and one rebuilding everything each step
 * (cache.off): the kept matrices must never be stale, so both must agree bit for bit */
static int sameState(const cmPt* a, const cmPt* b) {
  return memcmp(&a->o, &b->o, sizeof a->o) == 0 && memcmp(a->om, b->om, sizeof a->om) == 0 &&
         a->omE == b->omE && a->omC == b->omC && a->phi == b->phi && a->iG == b->iG &&
         memcmp(a->tCage, b->tCage, sizeof a->tCage) == 0;
}

/* one scripted input set for step i of pt_cache_stale; C: tire slope per wheel. Start in
 * gear 1 (clutch slips, then sticks), shift to 2 (nFit ramp), neutral, gear 1, brakes that
 * stop the car (clutch pressed), one wheel held while driven, then each wheel's tire slope and inertia and the step */
static void staleIn(int i, cmPtIn* in, double C[4]) {
  in->gear = i < 1500 ? 1 : (i < 2000 ? 2 : (i < 2200 ? 0 : 1));
  int pressed = (i >= 1450 && i < 1550) || (i >= 1950 && i < 2250) || (i >= 2500 && i < 2700);
  in->clutch = i < 1000 ? 0.7 - 0.4 * i / 1000.0
               : (pressed ? 1.0 : (i >= 2700 && i < 2900 ? 0.7 - 0.7 * (i - 2700) / 200.0 : 0.0));
  in->gas = pressed ? 0.0 : 1.0;
  /* all four braked to a stop, then the left front wheel alone held while the engine drives
   * the right one through the open differential */
  for (int k = 0; k < 4; k++)
    in->Tbrake[k] = (i >= 2500 && i < 2700) || (i >= 2700 && i < 2900 && k == 0) ? 3000.0 : 0.0;
  for (int k = 0; k < 4; k++) C[k] = i < 3000 + 20 * k ? 2e5 : 1e5;
  for (int k = 0; k < 4; k++) in->Iwheel[k] = i < 3100 + 20 * k ? 1.0 : 1.2;
  in->dt = i < 3200 ? 0.001 : 0.0005;
}

/* sledStep with a tire slope per wheel */
static int staleStep(cmPt* pt, cmPtIn* in, sled* s, const double C[4]) {
  char err[128];
  for (int k = 0; k < 4; k++) {
    in->tauTire[k] = -s->R * C[k] * (pt->om[k] * s->R - s->v);
    in->dTauTire[k] = -s->R * s->R * C[k];
  }
  if (cm_ptStep(pt, in, err, sizeof err) != 0) return -1;
  double fx = 0.0;
  for (int k = 0; k < 4; k++) fx += C[k] * (pt->om[k] * s->R - s->v);
  s->v += in->dt * fx / s->m;
  return 0;
}

/* a cached powertrain and its rebuild-every-step twin (cache.off), rolling at om if given */
static void cachedPair(cmPt* a, cmPt* b, const cmPtPrm* pa, const cmPtPrm* pb, const double* om) {
  cm_ptInit(a, pa);
  cm_ptInit(b, pb);
  b->cache.off = 1;
  if (om) {
    cm_ptSetRolling(a, om, 1);
    cm_ptSetRolling(b, om, 1);
  }
}

static void pt_cache_stale(void) {
  cmPtPrm pa, pb;
  ENSURE(demoPt(&pa) == 0);
  ENSURE(demoPt(&pb) == 0);
  cmPt a, b;
  cachedPair(&a, &b, &pa, &pb, NULL);
  cmPtIn in;
  baseIn(&in);
  sled sa = {1300.0, 0.3, 2e5, 0.0, 0.0}, sb = sa;
  int held = 0, stick = 0, slip = 0, neutral = 0, ramp = 0, sat = 0;
  double C[4];
  for (int i = 0; i < 3400; i++) {
    staleIn(i, &in, C);
    ENSURE(staleStep(&a, &in, &sa, C) == 0);
    ENSURE(staleStep(&b, &in, &sb, C) == 0);
    if (!sameState(&a, &b)) {
      cmt_fail(__FILE__, __LINE__, "step %d: cached %.17g vs rebuilt %.17g (engine speed)", i,
               a.omE, b.omE);
      break;
    }
    ENSURE(sa.v == sb.v);
    if (i == 1500 || i == 2300) ENSURE(a.o.engOn);
    /* the script reaches the states it is meant to */
    held |= a.o.trqB2W[0] != 0.0 && a.om[0] == 0.0;
    stick |= a.o.clStick;
    slip |= !a.o.clStick && a.gear != 0;
    neutral |= a.gear == 0;
    ramp |= a.shiftLeft > 0;
    sat |= a.o.clTrqC2GB != 0.0 && !a.o.clStick;
    /* a fresh cache in the same state gives the same step */
    if (i == 1010 || i == 1520 || i == 2100 || i == 2600 || i == 3110) {
      cmPt f = a;
      memset(&f.cache, 0, sizeof f.cache);
      cmPt g = a;
      cmPtIn in2;
      double C2[4];
      baseIn(&in2);
      staleIn(i + 1, &in2, C2);
      sled s1 = sa, s2 = sa;
      ENSURE(staleStep(&f, &in2, &s1, C2) == 0);
      ENSURE(staleStep(&g, &in2, &s2, C2) == 0);
      ENSURE(sameState(&f, &g));
    }
  }
  ENSURE(held && stick && slip && neutral && ramp && sat);
  cm_ptFree(&a);
  cm_ptFree(&b);
}

static void pt_cache_trqsens(void) {
  /* a TrqSensing coupling switching between stick and slip (its multiplier row comes and
   * goes, another factorization each time): cached = rebuilt, bit for bit, for 3 s */
  cmPtPrm pa, pb;
  diffPrm(&pa, CM_PT_CPL_TRQSENS);
  diffPrm(&pb, CM_PT_CPL_TRQSENS);
  pa.diff[0].cpl.tbDriven = pb.diff[0].cpl.tbDriven = 3.0;
  pa.diff[0].cpl.tbDragged = pb.diff[0].cpl.tbDragged = 1.5;
  cmPt a, b;
  const double om[4] = {20, 20, 20, 20};
  cachedPair(&a, &b, &pa, &pb, om);
  cmPtIn in;
  diffIn(&in, 1.0);
  int modes = 0;
  for (int i = 0; i < 3000; i++) {
    /* the left roller's grip alternates: locked while both grip, slipping while one does not */
    const double C[4] = {(i / 500) % 2 ? 20.0 : 200.0, 200.0, 0.0, 0.0};
    in.gas = (i / 700) % 2 ? 0.2 : 1.0;
    rollers(&a, &in, C, 0.0, 1);
    rollers(&b, &in, C, 0.0, 1);
    if (!sameState(&a, &b)) {
      cmt_fail(__FILE__, __LINE__, "step %d: cached and rebuilt differ", i);
      break;
    }
    modes |= 1 << (a.cplMode[0] + 1);
  }
  ENSURE(modes & 2);                   /* it stuck */
  ENSURE(modes & 5);                   /* and slipped */
  cm_ptFree(&a);
  cm_ptFree(&b);
}

static void pt_cache_visco(void) {
  /* Visco couplings keep A0 while their slope stays (one table segment): cached = rebuilt
   * while the speed difference crosses the 10 rad/s node of the table both ways, and while
   * the hang-on Visco of a Gen2p2Front disconnects (dragged) and connects (driven) */
  static const double tab[] = {0, 0, 10, 100, 50, 200};
  for (int hang = 0; hang <= 1; hang++) {
    cmPtPrm pa, pb;
    cmPtPrm* pp[2] = {&pa, &pb};
    for (int m = 0; m < 2; m++) {
      if (hang) {
        hangonPrm(pp[m], CM_PT_GEN2P2FRONT, CM_PT_CPL_VISCO);
        pp[m]->diff[CM_PT_HANGON].rotvOpen = 10.0;
        cmu_lut1InitPairs(&pp[m]->diff[CM_PT_HANGON].cpl.trq, tab, 3, CMU_EXTRAP_HOLD);
      } else {
        diffPrm(pp[m], CM_PT_CPL_VISCO);
        cmu_lut1InitPairs(&pp[m]->diff[0].cpl.trq, tab, 3, CMU_EXTRAP_HOLD);
        pp[m]->diff[0].cpl.amp = 2.0;
      }
    }
    cmPt a, b;
    const double om[4] = {25, 25, 20, 20};
    cachedPair(&a, &b, &pa, &pb, om);
    cmPtIn in;
    diffIn(&in, 1.0);
    int seen = 0;
    for (int i = 0; i < 3000; i++) {
      const double C[4] = {hang ? 200.0 : 20.0, 200.0, hang ? 20.0 : 0.0, hang ? 20.0 : 0.0};
      in.gas = (i / 400) % 2 ? 0.0 : 1.0;
      rollers(&a, &in, C, 25.0, 1);
      rollers(&b, &in, C, 25.0, 1);
      if (!sameState(&a, &b)) {
        cmt_fail(__FILE__, __LINE__, "hang-on %d, step %d: cached and rebuilt differ", hang, i);
        break;
      }
      double dw = hang ? a.o.hangOnDrotv : a.om[1] - a.om[0];
      int on = !hang || a.o.cplTrq2B[CM_PT_HANGON] != 0.0;
      seen |= !on ? 8 : (fabs(dw) > 10.0 ? 2 : (fabs(dw) > 1e-3 ? 1 : 4));
    }
    if (hang) ENSURE((seen & 8) && (seen & 3));       /* disconnected and coupled */
    else ENSURE((seen & 3) == 3);                     /* both segments */
    cm_ptFree(&a);
    cm_ptFree(&b);
  }
}

static void pt_cache_converter(void) {
  /* converter + automatic gearbox (A0 from the kept M / dt plus the converter's slopes each
   * step): cached = rebuilt through up shifts and a change of the step size */
  cmPtPrm pa, pb;
  ENSURE(autoPt(&pa) == 0);
  ENSURE(autoPt(&pb) == 0);
  cmPt a, b;
  cachedPair(&a, &b, &pa, &pb, NULL);
  cmPtIn in;
  baseIn(&in);
  in.gear = 1;
  in.gas = 1.0;
  sled sa = {1300.0, 0.3, 2e5, 0.0, 0.0}, sb = sa;
  int top = 0;
  for (int i = 0; i < 12000; i++) {
    in.dt = i < 9000 ? 0.001 : 0.0005;
    ENSURE(sledStep(&a, &in, &sa) == 0);
    ENSURE(sledStep(&b, &in, &sb) == 0);
    if (!sameState(&a, &b)) {
      cmt_fail(__FILE__, __LINE__, "step %d: cached and rebuilt differ", i);
      break;
    }
    if (a.gear > top) top = a.gear;
  }
  ENSURE(top >= 2);
  cm_ptFree(&a);
  cm_ptFree(&b);
}

/* the step's solver with pivoting (zero and small diagonals, rows swapped), sparse and
 * dense: the residual of A x = b against the matrix kept here, and the same x from a plain
 * Gauss-Jordan elimination with full row search written in the test */
static void pt_solve_pivot(void) {
  unsigned s = 3;
  for (int t = 0; t < 400; t++) {
    int n = 1 + t % CM_PT_NA;
    double A[CM_PT_NA][CM_PT_NA], b[CM_PT_NA], x[CM_PT_NA], G[CM_PT_NA][CM_PT_NA + 1];
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < n; j++) {
        s = s * 1103515245u + 12345u;
        double r = (double)(s >> 8) / 16777216.0 - 0.5;
        A[i][j] = (t % 3 == 0 && (i + j) % 3 == 1) ? 0.0 : r;   /* some sparse ones */
      }
      if (t % 2) A[i][i] = i == 0 ? 0.0 : 1e-3 * A[i][i];      /* pivoting needed */
      A[i][(i + 1) % n] += 2.0;                                /* but not singular */
      b[i] = x[i] = (double)(i + 1) - 0.3 * (double)t;
    }
    ENSURE(cm_ptSolveDense(n, (const double (*)[CM_PT_NA])A, x) == 0);
    for (int i = 0; i < n; i++) {
      double r = -b[i], sc = fabs(b[i]);
      for (int j = 0; j < n; j++) r += A[i][j] * x[j], sc += fabs(A[i][j] * x[j]);
      ENSURE(fabs(r) <= 1e-12 * sc);
    }
    /* Gauss-Jordan on [A b] */
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < n; j++) G[i][j] = A[i][j];
      G[i][n] = b[i];
    }
    for (int c = 0; c < n; c++) {
      int p = c;
      for (int r = c + 1; r < n; r++)
        if (fabs(G[r][c]) > fabs(G[p][c])) p = r;
      for (int k = 0; k <= n; k++) { double u = G[c][k]; G[c][k] = G[p][k]; G[p][k] = u; }
      for (int r = 0; r < n; r++) {
        if (r == c) continue;
        double m = G[r][c] / G[c][c];
        for (int k = c; k <= n; k++) G[r][k] -= m * G[c][k];
      }
    }
    for (int i = 0; i < n; i++) ENSURE_NEAR(x[i], G[i][n] / G[i][i], 1e-9 * (1.0 + fabs(x[i])));
  }
  double Z[CM_PT_NA][CM_PT_NA] = {{0.0}}, bz[CM_PT_NA] = {1.0, 1.0};
  Z[0][1] = 1.0;
  ENSURE(cm_ptSolveDense(2, (const double (*)[CM_PT_NA])Z, bz) == -1);  /* singular */
}

/* the step refuses tire torques or slopes that are not finite (each of the eight, each of
 * NaN, +inf, -inf) and takes large finite ones whose sum overflows */
static void pt_inputs_finite(void) {
  cmPtPrm p;
  basePrm(&p, kDrag, 6, kFull, 4);
  cmPt pt;
  cm_ptInit(&pt, &p);
  cmPtIn in;
  baseIn(&in);
  char err[128];
  const double bad[3] = {NAN, INFINITY, -INFINITY};
  for (int k = 0; k < 8; k++)
    for (int j = 0; j < 3; j++) {
      cmPtIn b = in;
      if (k < 4) b.tauTire[k] = bad[j];
      else b.dTauTire[k - 4] = bad[j];
      err[0] = '\0';
      ENSURE(cm_ptStep(&pt, &b, err, sizeof err) == -1);
      ENSURE(strstr(err, "not usable") != NULL);
    }
  cmPtIn b = in;
  for (int k = 0; k < 4; k++) b.tauTire[k] = 1e308;
  ENSURE(cm_ptStep(&pt, &b, err, sizeof err) == 0);
  cm_ptFree(&pt);
}

const cmtTest test_pt[] = {
    {"pt_inputs_finite", pt_inputs_finite},
    {"pt_solve_pivot", pt_solve_pivot},
    {"pt_engine_map", pt_engine_map},
    {"pt_engine_linear", pt_engine_linear},
    {"pt_idle_and_stall", pt_idle_and_stall},
    {"pt_clutch_momentum", pt_clutch_momentum},
    {"pt_brake_holds", pt_brake_holds},
    {"pt_open_diff", pt_open_diff},
    {"pt_accel_first_gear", pt_accel_first_gear},
    {"pt_zero_speed_no_nan", pt_zero_speed_no_nan},
    {"pt_held_locked_no_singular", pt_held_locked_no_singular},
    {"pt_shift_ramp", pt_shift_ramp},
    {"pt_start_kl50_idle", pt_start_kl50_idle},
    {"pt_idle_load_and_stall", pt_idle_load_and_stall},
    {"pt_clutch_standing_start", pt_clutch_standing_start},
    {"pt_stick_slip_1ms", pt_stick_slip_1ms},
    {"pt_democar_accel_first_gear", pt_democar_accel_first_gear},
    {"pt_energy_balance", pt_energy_balance},
    {"pt_converter_stall", pt_converter_stall},
    {"pt_converter_coupling", pt_converter_coupling},
    {"pt_auto_shift_speeds", pt_auto_shift_speeds},
    {"pt_trqsens_bias", pt_trqsens_bias},
    {"pt_visco_table", pt_visco_table},
    {"pt_locked_equal_speeds", pt_locked_equal_speeds},
    {"pt_gen4wd_split", pt_gen4wd_split},
    {"pt_genrear_drives_rear", pt_genrear_drives_rear},
    {"pt_hangon_visco", pt_hangon_visco},
    {"pt_hangon_locked_and_open", pt_hangon_locked_and_open},
    {"pt_read_corpus", pt_read_corpus},
    {"pt_read_4wd", pt_read_4wd},
    {"pt_read_bad_driveline", pt_read_bad_driveline},
    {"pt_quantities", pt_quantities},
    {"pt_read_shift_table", pt_read_shift_table},
    {"pt_read_hangon", pt_read_hangon},
    {"pt_read_unsupported", pt_read_unsupported},
    {"pt_cache_stale", pt_cache_stale},
    {"pt_cache_trqsens", pt_cache_trqsens},
    {"pt_cache_visco", pt_cache_visco},
    {"pt_cache_converter", pt_cache_converter},
    {NULL, NULL}};
