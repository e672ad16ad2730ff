/* test_aero_steer.c - aerodynamics (spec ch. 6, EQ 24-25) and steering (ch. 7,
 * EQ 26-29). Expected numbers are worked out by hand in the comments from the
 * equations, not from the code. The corpus is ../shared/corpus/carmaker
 * (CMSIM_CORPUS overrides). */
#include <stdlib.h>

#include "lib_corpus.h"
#include "aero/aero.h"
#include "read_aero.h"
#include "read_steer.h"
#include "steer/steer.h"
#include "test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* the table of most corpus vehicles (DemoCar_StrByTrq and friends) */
static const double kCoeff[] = {
    -180, -0.4, 0.0,  0.1, 0.0,   -0.01,  0.0,  -120, -0.2, -1.4, 0.7, -0.2, -0.021, 0.06,
    -90,  0.0,  -1.7, 0.9, -0.2,  0.0,    0.0,  -45,  0.3,  -1.2, 0.6, -0.16, 0.025, -0.1,
    0,    0.2,  0.0,  0.1, 0.0,   -0.03,  0.0,  45,   0.3,  1.2,  0.6, 0.16, 0.025,  0.1,
    90,   0.0,  1.7,  0.9, 0.2,   0.0,    0.0,  120,  -0.2, 1.4,  0.7, 0.2,  -0.021, -0.06,
    180,  -0.4, 0.0,  0.1, 0.0,   -0.01,  0.0};

static int corpusAero(cmAero* a) {
  const double pos[3] = {2.25, 0.0, 0.6};
  char msg[128];
  return cm_aeroInit(a, pos, 2.0, 2.5, kCoeff, 9, msg, sizeof msg);
}

static void aero_drag_tau0(void) {
  cmAero a;
  ENSURE(corpusAero(&a) == 0);
  cmAeroOut o;
  memset(&o, 0, sizeof o);
  /* 20 m/s forward in still air: the air comes from the front at 20 m/s */
  const double vres[3] = {-20.0, 0.0, 0.0};
  cm_aeroEval(&a, vres, 1.2, &o);
  ENSURE_NEAR(o.tau, 0.0, 0.0);
  ENSURE_NEAR(o.vinf, 20.0, 1e-12);
  /* F_D = 0.6 * 400 * 2 * 0.2 = 96 N rearward; F_L = 0.6*400*2*0.1 = 48 N up */
  ENSURE_NEAR(o.sae[0], 96.0, 1e-9);
  ENSURE_NEAR(o.frc[0], -96.0, 1e-9);
  ENSURE_NEAR(o.frc[1], 0.0, 1e-12);
  ENSURE_NEAR(o.frc[2], 48.0, 1e-9);
  /* M_PM = 0.6*400*2*2.5*(-0.03) = -36 Nm (nose down) -> My(Fr1, + = nose down) = +36 */
  ENSURE_NEAR(o.trq[0], 0.0, 1e-12);
  ENSURE_NEAR(o.trq[1], 36.0, 1e-9);
  ENSURE_NEAR(o.trq[2], 0.0, 1e-12);
  cm_aeroFree(&a);
}

static void aero_crosswind_left(void) {
  cmAero a;
  ENSURE(corpusAero(&a) == 0);
  cmAeroOut o;
  memset(&o, 0, sizeof o);
  /* standing car, 10 m/s wind from the left: the air moves to -y */
  const double vres[3] = {0.0, -10.0, 0.0};
  cm_aeroEval(&a, vres, 1.2, &o);
  ENSURE_NEAR(o.tau, 90 * DEG, 1e-12);
  /* F_S = 0.6 * 100 * 2 * 1.7 = 204 N to the right, i.e. Fy(Fr1) = -204 */
  ENSURE_NEAR(o.frc[1], -204.0, 1e-9);
  /* F_L = 0.6*100*2*0.9 = 108 N up; M_RM = 120*2.5*0.2 = 60 Nm right side down = +Mx */
  ENSURE_NEAR(o.frc[2], 108.0, 1e-9);
  ENSURE_NEAR(o.trq[0], 60.0, 1e-9);
  ENSURE_NEAR(o.frc[0], 0.0, 1e-12);
  /* a little from the front left: tau > 0 */
  const double v2[3] = {-20.0, -5.0, 0.0};
  cm_aeroEval(&a, v2, 1.2, &o);
  ENSURE_NEAR(o.tau, atan(5.0 / 20.0), 1e-12);
  ENSURE(o.frc[1] < 0.0);
  cm_aeroFree(&a);
}

static void aero_interp(void) {
  cmAero a;
  ENSURE(corpusAero(&a) == 0);
  cmAeroOut o;
  memset(&o, 0, sizeof o);
  const double v = 30.0, t = 30 * DEG;
  const double vres[3] = {-v * cos(t), -v * sin(t), 0.0};
  cm_aeroEval(&a, vres, 1.25, &o);
  ENSURE_NEAR(o.tau, t, 1e-12);
  /* 30 deg = 2/3 of the way from the 0 row to the 45 row */
  const double c[6] = {0.2 + (0.3 - 0.2) * 2 / 3.0, 1.2 * 2 / 3.0, 0.1 + 0.5 * 2 / 3.0,
                       0.16 * 2 / 3.0, -0.03 + 0.055 * 2 / 3.0, 0.1 * 2 / 3.0};
  for (int k = 0; k < 6; k++) ENSURE_NEAR(o.coef[k], c[k], 1e-12);
  double qa = 0.5 * 1.25 * v * v * 2.0;
  ENSURE_NEAR(o.frc[0], -qa * c[0], 1e-9);
  ENSURE_NEAR(o.frc[1], -qa * c[1], 1e-9);
  ENSURE_NEAR(o.frc[2], qa * c[2], 1e-9);
  ENSURE_NEAR(o.trq[0], qa * 2.5 * c[3], 1e-9);
  ENSURE_NEAR(o.trq[1], -qa * 2.5 * c[4], 1e-9);
  ENSURE_NEAR(o.trq[2], -qa * 2.5 * c[5], 1e-9);
  cm_aeroFree(&a);
}

static void aero_symmetry(void) {
  cmAero a;
  ENSURE(corpusAero(&a) == 0);
  cmAeroOut p, m;
  memset(&p, 0, sizeof p);
  memset(&m, 0, sizeof m);
  for (int d = 5; d < 180; d += 25) {
    double t = d * DEG;
    const double vp[3] = {-25 * cos(t), -25 * sin(t), 0.0}, vm[3] = {vp[0], -vp[1], 0.0};
    cm_aeroEval(&a, vp, 1.2, &p);
    cm_aeroEval(&a, vm, 1.2, &m);
    ENSURE_NEAR(p.tau, -m.tau, 1e-12);
    ENSURE_NEAR(p.frc[0], m.frc[0], 1e-9);
    ENSURE_NEAR(p.frc[1], -m.frc[1], 1e-9);
    ENSURE_NEAR(p.frc[2], m.frc[2], 1e-9);
    ENSURE_NEAR(p.trq[0], -m.trq[0], 1e-9);
    ENSURE_NEAR(p.trq[1], m.trq[1], 1e-9);
    ENSURE_NEAR(p.trq[2], -m.trq[2], 1e-9);
  }
  cm_aeroFree(&a);
}

static void aero_tail_and_hold(void) {
  cmAero a;
  ENSURE(corpusAero(&a) == 0);
  cmAeroOut o;
  memset(&o, 0, sizeof o);
  /* backing up at 10 m/s: the air comes from behind, tau = +-180, cD = -0.4 */
  const double vres[3] = {10.0, 0.0, 0.0};
  cm_aeroEval(&a, vres, 1.2, &o);
  ENSURE_NEAR(fabs(o.tau), PI, 1e-12);
  ENSURE_NEAR(o.frc[0], 0.6 * 100 * 2 * 0.4, 1e-9);  /* F_D < 0: pushes forward (+x) */
  cm_aeroFree(&a);
  /* a table over -5..5 deg holds its end rows */
  const double t[] = {-5, 0.336, -0.03, 0.1025, -0.001, 0.008, -0.01,
                      0,  0.310, 0.0,   0.0475, 0.0,    -0.002, 0.0,
                      5,  0.336, 0.03,  0.1025, 0.001,  0.008, 0.01};
  char msg[128];
  ENSURE(cm_aeroInit(&a, NULL, 2.4, 5.0, t, 3, msg, sizeof msg) == 0);
  const double v30[3] = {-10 * cos(30 * DEG), -10 * sin(30 * DEG), 0.0};
  cm_aeroEval(&a, v30, 1.2, &o);
  ENSURE_NEAR(o.coef[CMA_CS], 0.03, 1e-15);
  ENSURE_NEAR(o.coef[CMA_CYM], 0.01, 1e-15);
  const double zero[3] = {0, 0, 0};
  cm_aeroEval(&a, zero, 1.2, &o);
  ENSURE_NEAR(o.tau, 0.0, 0.0);
  for (int k = 0; k < 3; k++) ENSURE(o.frc[k] == 0.0 && o.trq[k] == 0.0);
  cm_aeroFree(&a);
  /* bad tables */
  const double bad[] = {0, 1, 1, 1, 1, 1, 1, 0, 1, 1, 1, 1, 1, 1};
  ENSURE(cm_aeroInit(&a, NULL, 2.0, 2.0, bad, 2, msg, sizeof msg) == -1);
  ENSURE(strncmp(msg, "row 1:", 6) == 0);
  ENSURE(cm_aeroInit(&a, NULL, -2.0, 2.0, t, 3, msg, sizeof msg) == -1);
  cm_aeroFree(&a);
}

static void aero_move(void) {
  const double f[3] = {-100, 50, 20}, m[3] = {1, 2, 3};
  const double from[3] = {2, 0, 0.5}, to[3] = {0, 0, 0};
  double mt[3];
  cm_aeroMoveTrq(f, m, from, to, mt);
  /* r = (2, 0, 0.5); r x F = (0*20 - 0.5*50, 0.5*-100 - 2*20, 2*50 - 0) = (-25, -90, 100) */
  ENSURE_NEAR(mt[0], -24.0, 1e-12);
  ENSURE_NEAR(mt[1], -88.0, 1e-12);
  ENSURE_NEAR(mt[2], 103.0, 1e-12);
  /* and back */
  double mb[3];
  cm_aeroMoveTrq(f, mt, to, from, mb);
  for (int k = 0; k < 3; k++) ENSURE_NEAR(mb[k], m[k], 1e-12);
}

static void steer_classic_scalar(void) {
  cmSteerPar p;
  cm_steerParDefaults(&p);
  cmSteer s;
  char msg[128];
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == 0);  /* Rack2StWhl = 100 rad/m */
  cmSteerIF sif;
  cm_steerIFInit(&sif);
  sif.Ang = 0.5;
  sif.AngVel = 1.0;
  sif.AngAcc = -2.0;
  sif.L.Frc = 100.0;
  sif.R.Frc = 200.0;
  ENSURE(cm_steerEval(&s, &sif, 0.001) == 0);
  ENSURE(sif.SteerBy == CMS_STEERBY_ANGLE);
  ENSURE_NEAR(sif.L.q, 0.005, 1e-15);                   /* EQ 29: 0.5 / 100 */
  ENSURE_NEAR(sif.R.q, 0.005, 1e-15);
  ENSURE_NEAR(sif.L.qp, 0.01, 1e-15);
  ENSURE_NEAR(sif.R.qpp, -0.02, 1e-15);
  ENSURE_NEAR(sif.L.iSteer2q, 0.01, 1e-15);
  ENSURE_NEAR(sif.TrqStatic, 3.0, 1e-12);                /* 0.01 m/rad * 300 N */
  sif.Ang = NAN;
  ENSURE(cm_steerEval(&s, &sif, 0.001) == -1);
  cm_steerFree(&s);
  p.rack2stwhl = 0.0;
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == -1);
}

static void steer_classic_table(void) {
  /* FS_Autonomous (TBReAI): angle [deg] -> rack travel [m] */
  const double ang[] = {-180, -90, -30, -10, 0, 10, 30, 90, 180};
  const double q[] = {0.04715, 0.023575, 0.00785, 0.00261, 0, -0.00261, -0.00785, -0.023575,
                      -0.04715};
  cmSteerPar p;
  cm_steerParDefaults(&p);
  p.mapAng = ang;
  p.mapQ = q;
  p.nmap = 9;
  cmSteer s;
  char msg[128];
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == 0);
  cmSteerIF sif;
  cm_steerIFInit(&sif);
  sif.Ang = 20 * DEG;
  sif.AngVel = 2.0;
  sif.L.Frc = 500.0;
  ENSURE(cm_steerEval(&s, &sif, 0.001) == 0);
  /* halfway between 10 and 30 deg */
  ENSURE_NEAR(sif.L.q, -0.00523, 1e-12);
  double i = (-0.00785 + 0.00261) / (20 * DEG);
  ENSURE_NEAR(sif.L.iSteer2q, i, 1e-12);
  ENSURE_NEAR(sif.R.qp, 2.0 * i, 1e-12);
  ENSURE_NEAR(sif.TrqStatic, 500.0 * i, 1e-9);
  /* beyond the last row: the last segment extended */
  sif.Ang = 200 * DEG;
  ENSURE(cm_steerEval(&s, &sif, 0.001) == 0);
  ENSURE_NEAR(sif.L.q, -0.04715 - 0.023575 * 20 / 90.0, 1e-12);
  cm_steerFree(&s);
  double bad[] = {0, 10, 10};
  p.mapAng = bad;
  p.nmap = 3;
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == -1);
}

static void steer_torque_hand(void) {
  cmSteerPar p;
  cm_steerParDefaults(&p);
  p.kind = CMS_TORQUE;
  p.wheelI = 0.001;
  p.rackMass = 10.0;
  cmSteer s;
  char msg[128];
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == 0);
  cmSteerIF sif;
  cm_steerIFInit(&sif);
  sif.Trq = 1.0;
  /* m = 10 + 0.001 * 100^2 = 20 kg; F_H = 1 Nm * 100 rad/m = 100 N; q'' = 5 m/s^2;
   * EQ 28: sigma'' = 100 * 5 = 500 rad/s^2 */
  ENSURE(cm_steerEval(&s, &sif, 0.001) == 0);
  ENSURE(sif.SteerBy == CMS_STEERBY_TORQUE);
  ENSURE_NEAR(sif.AngAcc, 500.0, 1e-9);
  ENSURE_NEAR(sif.L.qpp, 5.0, 1e-9);
  ENSURE_NEAR(sif.AngVel, 0.5, 1e-12);
  ENSURE_NEAR(sif.Ang, 0.0005, 1e-15);
  ENSURE_NEAR(sif.R.q, 0.000005, 1e-15);
  cm_steerFree(&s);

  /* the static torque balances the suspension: T = -T_H,S / Amplify keeps the wheel still */
  p.amplify = 3.0;
  p.wheelD = 3.0;
  p.rackD = 50.0;
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == 0);
  cm_steerIFInit(&sif);
  sif.Ang = 0.2;
  sif.L.Frc = 60.0;
  sif.R.Frc = 40.0;
  sif.Trq = -(0.01 * 100.0) / 3.0;
  for (int k = 0; k < 100; k++) ENSURE(cm_steerEval(&s, &sif, 0.001) == 0);
  ENSURE_NEAR(sif.TrqStatic, 1.0, 1e-12);
  ENSURE_NEAR(sif.Ang, 0.2, 1e-12);
  ENSURE_NEAR(sif.AngVel, 0.0, 1e-12);
  cm_steerFree(&s);
}

static void steer_torque_travel(void) {
  cmSteerPar p;
  cm_steerParDefaults(&p);
  p.kind = CMS_TORQUE;
  p.wheelI = 0.001;
  p.rackMass = 10.0;
  p.rackD = 50.0;
  p.rackTravel = 0.08;
  cmSteer s;
  char msg[128];
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == 0);
  cmSteerIF sif;
  cm_steerIFInit(&sif);
  sif.Trq = -20.0;
  for (int k = 0; k < 2000; k++) ENSURE(cm_steerEval(&s, &sif, 0.001) == 0);
  ENSURE_NEAR(sif.L.q, -0.08, 1e-12);                    /* the stop */
  ENSURE_NEAR(sif.Ang, -8.0, 1e-12);                     /* 0.08 m * 100 rad/m */
  ENSURE_NEAR(sif.AngVel, 0.0, 0.0);
  cm_steerFree(&s);
  /* a flat ratio table cannot drive EQ 28 */
  const double ang[] = {-10, 0, 10}, q[] = {0.0, 0.0, 0.01};
  p.mapAng = ang;
  p.mapQ = q;
  p.nmap = 3;
  ENSURE(cm_steerInit(&s, &p, msg, sizeof msg) == -1);
}

static void steer_quants(void) {
  cmDict* d = cm_dictNew();
  ENSURE(d);
  cmSteerIF sif;
  cm_steerIFInit(&sif);
  ENSURE(cm_steerAddQuants(d, &sif) == CM_DICT_OK);
  ENSURE(cm_dictCount(d) == 18);                           /* spec 12.4.1 lists 18 */
  ENSURE(cm_dictFind(d, "Steer.WhlTrqStatic") >= 0);
  ENSURE(cm_dictFind(d, "Steer.R.iSteer2q") >= 0);
  ENSURE(cm_dictFind(d, "Steer.SteerBy") >= 0);
  ENSURE(cm_steerAddQuants(d, &sif) == CM_DICT_EDUP);
  cm_dictFree(d);
}

/* --- readers ------------------------------------------------------------------------ */

static cmiFile* mem(const char* text, cmiDiag* dg) {
  cmiFile* f = NULL;
  if (cmi_readMem("v.car", text, strlen(text), dg, &f) < 0) return NULL;
  return f;
}

static void steer_read_democar(void) {
  char path[1024];
  snprintf(path, sizeof path, "%s/Vehicle/DemoCar", cmt_datadir());
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readFile(path, &dg, &f) == 0);
  cmSteer s;
  cmAero a;
  ENSURE(cmi_steerRead(f, &s, &dg) == 1);
  ENSURE(s.kind == CMS_CLASSIC);
  ENSURE_NEAR(s.rack2stwhl, 100.0, 0.0);
  ENSURE(cmi_aeroRead(f, 0.0, &a, &dg) == 1);
  ENSURE_NEAR(a.pos[0], 1.30, 0.0);
  ENSURE_NEAR(a.pos[2], 0.50, 0.0);
  ENSURE_NEAR(a.marker[0], 2.90, 0.0);
  ENSURE_NEAR(a.area, 2.1, 0.0);
  ENSURE_NEAR(a.lref, 2.6, 0.0);
  ENSURE(a.c[CMA_CD].n == 3);
  ENSURE(dg.nerr == 0);
  cm_steerFree(&s);
  cm_aeroFree(&a);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void steer_read_kinds(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmSteer s;
  cmiFile* f = mem("Steering.Kind = GenAngle 1\nSteering.Comment:\n"
                   "Steering.Ratio.Kind = Mapping\nSteering.Rack2StWhl:\n\t-28 .05\n\t0 0\n"
                   "\t28 -0.05\n", &dg);
  ENSURE(f);
  ENSURE(cmi_steerRead(f, &s, &dg) == 1);
  ENSURE(s.kind == CMS_CLASSIC && s.map.n == 3);
  cm_steerFree(&s);
  cmi_free(f);

  f = mem("#INFOFILE1.1\n\nSteering.Kind = Servo 2\n", &dg);
  ENSURE(f);
  ENSURE(cmi_steerRead(f, &s, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "v.car:3: Steering.Kind: kind 'Servo' is not supported "
                                   "(supported: Classic, GenAngle, GenTorque)"));
  cmi_free(f);
  cmi_diagClear(&dg);

  f = mem("Steering.Kind = Classic\nSteering.Rack2StWhl = 90\nSteering.Wheel.I = 0.01\n", &dg);
  ENSURE(f);
  ENSURE(cmi_steerRead(f, &s, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg),
                "v.car:3: Steering.Wheel.I: key is not supported by kind 'Classic'"));
  cmi_free(f);
  cmi_diagClear(&dg);

  f = mem("Steering.Kind = GenAngle 1\nSteering.Ratio.Kind = Mapping\n"
          "Steering.Rack2StWhl = 90\n", &dg);
  ENSURE(f);
  ENSURE(cmi_steerRead(f, &s, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "v.car:3: Steering.Rack2StWhl: Steering.Ratio.Kind"));
  cmi_free(f);
  cmi_diagClear(&dg);

  f = mem("Steering.Kind = GenTorque 1\nSteering.Rack2StWhl = 100.0\nSteering.Wheel.I = 0.001\n"
          "Steering.Wheel.d = 0.1\nSteering.Rack.mass = 10.0\nSteering.Rack.d = 50.0\n"
          "Steering.Rack.travel = 0.25\nSteering.Amplify = 3.0\nSteering.SteerByTorque = 1\n",
          &dg);
  ENSURE(f);
  ENSURE(cmi_steerRead(f, &s, &dg) == 1);
  ENSURE(s.kind == CMS_TORQUE);
  ENSURE_NEAR(s.amplify, 3.0, 0.0);
  ENSURE_NEAR(s.angHi, 25.0, 1e-12);
  cm_steerFree(&s);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void aero_read_forms(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmAero a;
  cmiFile* f = mem("Wheel.fl.pos = 3.40 0.789 0.29\nWheel.rl.pos = 0.863 0.772 0.29\n"
                   "Aero.Kind = Coeff6x1 1\nAero.pos = 2.25 0.0 0.6\nAero.Ax = 2.0\n"
                   "Aero.Crosswind.Kind = Step\nAero.Coeff:\n\t0 0.467 0 0 0 0 0\n", &dg);
  ENSURE(f);
  ENSURE(cmi_aeroRead(f, 0.0, &a, &dg) == 1);
  ENSURE_NEAR(a.lref, 3.40 - 0.863, 1e-12);               /* default: the wheelbase */
  ENSURE_NEAR(a.marker[0], 2.25, 0.0);                    /* default: Aero.pos */
  cm_aeroFree(&a);
  ENSURE(cmi_aeroRead(f, 2.7, &a, &dg) == 1);
  ENSURE_NEAR(a.lref, 2.7, 0.0);
  cm_aeroFree(&a);
  cmi_free(f);

  f = mem("Aero.Kind = Coeff12x2 1\n", &dg);
  ENSURE(f);
  ENSURE(cmi_aeroRead(f, 2.7, &a, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg),
                "v.car:1: Aero.Kind: kind 'Coeff12x2' is not supported (supported: Coeff6x1)"));
  cmi_free(f);
  cmi_diagClear(&dg);

  f = mem("Aero.Kind = Coeff6x1\nAero.pos = 0 0 0\nAero.Ax = 2\nAero.lReference = 2\n"
          "Aero.Coeff:\n\t0 0.3 0 0 0 0 0\n\t0 0.3 0 0 0 0 0\nAero.Foo = 1\n", &dg);
  ENSURE(f);
  ENSURE(cmi_aeroRead(f, 0.0, &a, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "v.car:7: Aero.Coeff: row 1"));
  ENSURE(strstr(cmi_diagText(&dg), "v.car:8: Aero.Foo: key is not supported by kind"));
  cmi_free(f);
  cmi_diagClear(&dg);

  f = mem("Env.AirDensity = 1.1\nEnv.Wind.Kind = none\nEnv.Wind.Velocity = 0.0\n"
          "Env.Wind.Angle = 0.0\n", &dg);
  ENSURE(f);
  cmiAeroEnv env;
  ENSURE(cmi_aeroEnvRead(f, &env, &dg) == 0);
  ENSURE_NEAR(env.rho, 1.1, 0.0);
  double w[3];
  cmi_aeroEnvWind(&env, w);
  ENSURE(w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0);
  cmi_free(f);
  f = mem("Env.Wind.Kind = Gust\n", &dg);
  ENSURE(f);
  ENSURE(cmi_aeroEnvRead(f, &env, &dg) == -1);
  ENSURE_NEAR(env.rho, 1.205, 0.0);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* --- corpus ------------------------------------------------------------------------- */

typedef struct Walk {
  int nveh, nfail, nenv, nenvfail;
  char failed[2048];
} Walk;

static void checkVehicle(Walk* w, const char* path) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  if (cmi_readFile(path, &dg, &f) < 0) {
    cmi_diagFree(&dg);
    return;                                    /* not an infofile: not ours to judge */
  }
  w->nveh++;
  cmAero a;
  cmSteer s;
  int ra = cmi_aeroRead(f, 0.0, &a, &dg), rs = cmi_steerRead(f, &s, &dg);
  if (ra < 0 || rs < 0) {
    w->nfail++;
    const char* b = strrchr(path, '/');
    size_t n = strlen(w->failed);
    snprintf(w->failed + n, sizeof w->failed - n, "%s ", b ? b + 1 : path);
    fprintf(stderr, "  (expected) %s", cmi_diagText(&dg));
  }
  if (ra > 0) cm_aeroFree(&a);
  if (rs > 0) cm_steerFree(&s);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void checkTestRun(Walk* w, const char* path) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  if (cmi_readFile(path, &dg, &f) < 0 || !cmi_has(f, "Env.AirDensity")) {
    cmi_free(f);
    cmi_diagFree(&dg);
    return;
  }
  w->nenv++;
  cmiAeroEnv env;
  if (cmi_aeroEnvRead(f, &env, &dg) < 0) {
    w->nenvfail++;
    fprintf(stderr, "  %s", cmi_diagText(&dg));
  }
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* a file below a folder named Vehicle or TestRun (the nearer one counts) */
static void onFile(void* ctx, const char* path, const char* name) {
  (void)name;
  const char *v = NULL, *t = NULL, *q;
  for (q = path; (q = strstr(q, "/Vehicle/")) != NULL; q++) v = q;
  for (q = path; (q = strstr(q, "/TestRun/")) != NULL; q++) t = q;
  if (v && (!t || v > t)) checkVehicle(ctx, path);
  else if (t) checkTestRun(ctx, path);
}

static void corpus_vehicles(void) {
  Walk w;
  memset(&w, 0, sizeof w);
  lc_walk(lc_corpusDir(), -1, 1L << 22, onFile, &w);
  if (w.nveh == 0) return;                     /* no corpus here */
  /* the only failure: a motorcycle (no Steering.Kind, steering damper keys) */
  if (w.nfail != 1 || !strstr(w.failed, "DemoMC_Ducati_Weave"))
    fprintf(stderr, "  %d of %d vehicles failed: %s\n", w.nfail, w.nveh, w.failed);
  ENSURE(w.nveh >= 30);
  ENSURE(w.nfail == 1);
  ENSURE(strstr(w.failed, "DemoMC_Ducati_Weave"));
  ENSURE(w.nenv >= 50);
  ENSURE(w.nenvfail == 0);
}

/* the six tables share their tau points: one segment search and weight (oneX) give the bits
 * of six separate lookups, over and beyond the table, for any hints */
static void aero_one_search(void) {
  cmAero a;
  ENSURE(corpusAero(&a) == 0);
  ENSURE(a.oneX == 1);
  cmAero b = a;
  b.oneX = 0;
  cmAeroOut o1, o2;
  memset(&o1, 0, sizeof o1);
  memset(&o2, 0, sizeof o2);
  for (int i = 0; i <= 720; i++) {
    double ang = (i - 360) * 0.5 * 3.14159265358979323846 / 180.0 * 1.01;
    const double vres[3] = {-25.0 * cos(ang), -25.0 * sin(ang), 0.3};
    if (i % 7 == 0) o1.hint[0] = (i * 5) % 13 - 2;  /* stale or invalid hints */
    cm_aeroEval(&a, vres, 1.2, &o1);
    cm_aeroEval(&b, vres, 1.2, &o2);
    ENSURE(memcmp(o1.coef, o2.coef, sizeof o1.coef) == 0);
    ENSURE(memcmp(o1.frc, o2.frc, sizeof o1.frc) == 0 && memcmp(o1.trq, o2.trq, sizeof o1.trq) == 0);
  }
  cm_aeroFree(&a);
}

const cmtTest test_aero_steer[] = {
    {"aero.drag_tau0", aero_drag_tau0},
    {"aero.crosswind_left", aero_crosswind_left},
    {"aero.interp", aero_interp},
    {"aero.one_search", aero_one_search},
    {"aero.symmetry", aero_symmetry},
    {"aero.tail_and_hold", aero_tail_and_hold},
    {"aero.move", aero_move},
    {"aero.read_forms", aero_read_forms},
    {"steer.classic_scalar", steer_classic_scalar},
    {"steer.classic_table", steer_classic_table},
    {"steer.torque_hand", steer_torque_hand},
    {"steer.torque_travel", steer_torque_travel},
    {"steer.quants", steer_quants},
    {"steer.read_democar", steer_read_democar},
    {"steer.read_kinds", steer_read_kinds},
    {"steer.corpus", corpus_vehicles},
    {NULL, NULL}};
