/* test_tire_rt.c - RT-Tire (spec 10.3): the reader and the table model.
 *
 * The expected numbers are interpolated by hand from the small tables below
 * (linear in slip inside a section, then linear in Fz between sections), not
 * taken from the model. The corpus test imports a Tydex file through the
 * parser/tydex.h API (not the CLI) and reads the result. */
#include <stdlib.h>

#include "test.h"
#include "tire/tire_rt.h"
#include "vehicle/vhcl_eom.h"
#include "tire_rt_read.h"
#include "tydex.h"

#define R0 0.3
#define VX 20.0
#define MU 0.8

static const char rtText[] =
    "FileIdent = CarMaker-Tire-RTTire 3\n"
    "Side = left\n"
    "muRoad = 0.8\n"
    "KinRollRadius = 0.3\n"
    "Radial.Stiffness = 200000\n"
    "Radial.Damping = 1000\n"
    "LongFrc.Length = 0.05\n"
    "SideFrc.Length = 0.1\n"
    "AlignTrq.Length = 0.1\n"
    "StandStill.cLong = 0.01\n"
    "StandStill.cSide = 0.2\n"
    "RollResist.Kind = TrqLoad\n"
    "RollResist.Factor = 0.01\n"
    "LongFrc.Data:\n"
    "\t1000 -0.1 -1000\n\t1000 0 0\n\t1000 0.1 1000\n\t1000 0.2 900\n"
    "\t3000 -0.1 -2800\n\t3000 0 0\n\t3000 0.1 2800\n\t3000 0.2 2600\n"
    "SideFrc.Data:\n"
    "\t1000 -0.1 900\n\t1000 0 0\n\t1000 0.1 -800\n\t1000 0.2 -850\n"
    "\t3000 -0.1 2700\n\t3000 0 0\n\t3000 0.1 -2400\n\t3000 0.2 -2500\n"
    "AlignTrq.Data:\n"
    "\t1000 -0.1 -20\n\t1000 0 0\n\t1000 0.1 20\n"
    "\t3000 -0.1 -60\n\t3000 0 0\n\t3000 0.1 60\n";

static int load(const char* text, cmTireRTPar* p, cmTireRTCfg* cfg, cmiDiag* dg) {
  cmi_diagInit(dg);
  return cmi_tireRTReadMem("rt.tire", text, strlen(text), p, cfg, dg);
}

/* an evaluation at longitudinal slip kappa and slip angle alpha (via EQ 102/104) */
static cmTireOut evalAt(const cmTireRTPar* p, int side, double kappa, double alpha, double fz,
                        double mu) {
  cmTireRTCfg cfg;
  cm_tireRTCfgDefaults(&cfg);
  cfg.side = side;
  cmTireRT t;
  cm_tireRTInit(&t, p, &cfg);
  double omega = VX * (1 + kappa) / p->kinRollRadius;
  cmTireIn in = {{VX, VX * tan(alpha), 0}, omega, fz, 0, mu, 0.001};
  cmTireOut o;
  cm_tireRTEval(&t, &in, &o);
  return o;
}

static int finiteOut(const cmTireOut* o) {
  for (int i = 0; i < 3; i++)
    if (!isfinite(o->F[i]) || !isfinite(o->T[i])) return 0;
  return isfinite(o->slip) && isfinite(o->alpha);
}

static void rt_read(void) {
  cmTireRTPar p;
  cmTireRTCfg cfg;
  cmiDiag dg;
  ENSURE(load(rtText, &p, &cfg, &dg) == 0);
  ENSURE(dg.nwarn == 0);
  ENSURE(p.hasFx && p.hasFy && p.hasMz);
  ENSURE_NEAR(p.muRoad, 0.8, 0);
  ENSURE_NEAR(p.kinRollRadius, 0.3, 0);
  ENSURE_NEAR(p.radialStiffness, 200000, 0);
  ENSURE_NEAR(p.lenLong, 0.05, 0);
  ENSURE_NEAR(p.ssCSide, 0.2, 0);
  ENSURE(p.rollKind == CM_RT_ROLL_TRQLOAD);
  ENSURE(p.side == CM_TIRE_LEFT);
  ENSURE(p.fx.nx == 2 && p.mz.npt == 6);
  ENSURE_NEAR(cfg.vMinSlip, 0.25, 0);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void expectErr(const char* text, const char* part) {
  cmTireRTPar p;
  cmiDiag dg;
  int rc = load(text, &p, NULL, &dg);
  const char* msg = cmi_diagText(&dg);
  int found = strstr(msg, part) != NULL;
  if (rc != -1 || !found) cmt_fail(__FILE__, __LINE__, "want '%s', got rc %d: %s", part, rc, msg);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_errors(void) {
  expectErr("FileIdent = CarMaker-Tire-RTTire 3\nKinRollRadius = 0.3\n"
            "BinFName = RT_195_65R15\n",
            "rt.tire:3: BinFName: the binary RT-Tire characteristics 'RT_195_65R15' are not "
            "supported");
  expectErr("FileIdent = CarMaker-Tire-RTTire 3\nKinRollRadius = 0.3\nBinFName = x\n",
            "with 'tireutil import FILE.tdx'");
  expectErr("FileIdent = CarMaker-Tire-RTTire 3\nKinRollRadius = 0.3\n",
            "no RT-Tire characteristic tables; write the readable tables");
  expectErr("FileIdent = CarMaker-Tire-MF52 2\n", "expected CarMaker-Tire-RTTire");
  expectErr("FileIdent = CarMaker-Tire-RTTire 3\nKinRollRadius = 0.3\nRollResist.Kind = Foo\n"
            "SideFrc.Data:\n\t1000 0 0\n\t1000 0.1 -800\n",
            "expected none, TrqLoad");
  expectErr("FileIdent = CarMaker-Tire-RTTire 3\nSideFrc.Data:\n\t1000 0 0\n\t1000 0.1 -800\n",
            "KinRollRadius must be > 0");
  expectErr("FileIdent = CarMaker-Tire-RTTire 3\nKinRollRadius = 0.3\n"
            "SideFrc.Data:\n\t1000 0.1 0\n\t1000 0 -800\n",
            "SideFrc.Data");
  /* one table only: usable, the others are zero with a warning each */
  cmTireRTPar p;
  cmiDiag dg;
  ENSURE(load("FileIdent = CarMaker-Tire-RTTire 2\nKinRollRadius = 0.3\n"
              "SideFrc.Data:\n\t1000 0 0\n\t1000 0.1 -800\n", &p, NULL, &dg) == 0);
  ENSURE(dg.nwarn == 2);
  ENSURE(strstr(cmi_diagText(&dg), "no table LongFrc.Data (Fx = 0)") != NULL);
  cmTireOut o = evalAt(&p, CM_TIRE_LEFT, 0.05, 0.05, 1000, 1);
  ENSURE_NEAR(o.F[0], 0, 0);
  ENSURE(o.F[1] < 0);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_pure(void) {
  cmTireRTPar p;
  cmiDiag dg;
  ENSURE(load(rtText, &p, NULL, &dg) == 0);
  /* Fz 2000 is halfway between the sections: kappa 0.05 -> (500 + 1400) / 2 */
  ENSURE_NEAR(cm_tireRTFx0(&p, 2000, 0.05), 950, 1e-9);
  /* Fz 1500, kappa 0.15: 1000 section 950, 3000 section 2700, weight 1/4 */
  ENSURE_NEAR(cm_tireRTFx0(&p, 1500, 0.15), 950 + 0.25 * (2700 - 950), 1e-9);
  cmTireOut o = evalAt(&p, CM_TIRE_LEFT, 0.05, 0, 2000, MU);
  ENSURE_NEAR(o.slip, 0.05, 1e-12);
  ENSURE_NEAR(o.F[0], 950, 1e-6);
  ENSURE_NEAR(o.F[1], 0, 1e-9);
  ENSURE_NEAR(o.F[2], 2000, 0);
  o = evalAt(&p, CM_TIRE_LEFT, -0.05, 0, 2000, MU);
  ENSURE_NEAR(o.F[0], -950, 1e-6);
  /* alpha 0.05 at Fz 2000: Fy (-400 - 1200) / 2, Mz (10 + 30) / 2 */
  o = evalAt(&p, CM_TIRE_LEFT, 0, 0.05, 2000, MU);
  ENSURE_NEAR(o.alpha, 0.05, 1e-12);
  ENSURE_NEAR(o.F[0], 0, 1e-9);
  ENSURE_NEAR(o.F[1], -800, 1e-6);
  ENSURE_NEAR(o.T[2], 20, 1e-6);
  /* alpha -0.05 uses the other (larger) half of the table */
  o = evalAt(&p, CM_TIRE_LEFT, 0, -0.05, 2000, MU);
  ENSURE_NEAR(o.F[1], 900, 1e-6);
  ENSURE_NEAR(o.T[2], -20, 1e-6);
  /* slip beyond the table: held end value */
  ENSURE_NEAR(cm_tireRTFy0(&p, 1000, 0.5), -850, 1e-9);
  /* loads outside the table: proportional to Fz from the nearest section */
  ENSURE_NEAR(cm_tireRTFx0(&p, 500, 0.1), 500, 1e-9);
  ENSURE_NEAR(cm_tireRTFx0(&p, 6000, 0.1), 5600, 1e-9);
  ENSURE_NEAR(cm_tireRTMz0(&p, 6000, 0.1), 120, 1e-9);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_combined(void) {
  cmTireRTPar p;
  cmiDiag dg;
  ENSURE(load(rtText, &p, NULL, &dg) == 0);
  /* kappa 0.1, tan(alpha) 0.1: s = 0.1 sqrt 2, weights 1/sqrt 2 each */
  double s = 0.1 * sqrt(2.0), w = 1 / sqrt(2.0), ae = atan(s);
  double fx1 = 1000 + (s - 0.1) / 0.1 * (900 - 1000);
  double fx3 = 2800 + (s - 0.1) / 0.1 * (2600 - 2800);
  double fy1 = -800 + (ae - 0.1) / 0.1 * (-850 + 800);
  double fy3 = -2400 + (ae - 0.1) / 0.1 * (-2500 + 2400);
  double mz1 = 20, mz3 = 60;              /* held beyond alpha 0.1 */
  cmTireOut o = evalAt(&p, CM_TIRE_LEFT, 0.1, atan(0.1), 2000, MU);
  ENSURE_NEAR(o.F[0], w * (fx1 + fx3) / 2, 1e-6);
  ENSURE_NEAR(o.F[1], w * (fy1 + fy3) / 2, 1e-6);
  ENSURE_NEAR(o.T[2], w * (mz1 + mz3) / 2, 1e-6);
  ENSURE_NEAR(o.fx0, 1900, 1e-6);          /* pure-slip values before the weighting */
  ENSURE_NEAR(o.fy0, (-800 - 2400) / 2.0 * atan(0.1) / 0.1, 1e-6);
  /* linear region: the combined rule keeps Fx = Ckappa * kappa */
  o = evalAt(&p, CM_TIRE_LEFT, 0.02, atan(0.03), 2000, MU);
  ENSURE_NEAR(o.F[0], 19000 * 0.02, 1e-6);
  /* the resultant never exceeds the larger pure-slip magnitude at s */
  o = evalAt(&p, CM_TIRE_LEFT, -0.3, atan(-0.3), 3000, MU);
  ENSURE(hypot(o.F[0], o.F[1]) <= 2800 + 1e-9);
  ENSURE(o.F[0] < 0 && o.F[1] > 0);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_mirror(void) {
  cmTireRTPar p;
  cmiDiag dg;
  ENSURE(load(rtText, &p, NULL, &dg) == 0);
  /* left tables on a right wheel: Fy(alpha) = -Fy_left(-alpha) */
  cmTireOut l = evalAt(&p, CM_TIRE_LEFT, 0.03, 0.05, 2000, MU);
  cmTireOut r = evalAt(&p, CM_TIRE_RIGHT, 0.03, 0.05, 2000, MU);
  cmTireOut lm = evalAt(&p, CM_TIRE_LEFT, 0.03, -0.05, 2000, MU);
  ENSURE_NEAR(r.F[1], -lm.F[1], 1e-9);
  ENSURE_NEAR(r.T[2], -lm.T[2], 1e-9);
  ENSURE_NEAR(r.F[0], l.F[0], 1e-9);
  ENSURE_NEAR(r.alpha, l.alpha, 1e-12);
  r = evalAt(&p, CM_TIRE_RIGHT, 0, 0.05, 2000, MU);
  ENSURE_NEAR(r.F[1], -900, 1e-6);
  ENSURE_NEAR(r.T[2], 20, 1e-6);
  /* tables measured on the right side, wheel on the right: no mirroring */
  p.side = CM_TIRE_RIGHT;
  r = evalAt(&p, CM_TIRE_RIGHT, 0, 0.05, 2000, MU);
  ENSURE_NEAR(r.F[1], -800, 1e-6);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_zero(void) {
  cmTireRTPar p;
  cmiDiag dg;
  ENSURE(load(rtText, &p, NULL, &dg) == 0);
  /* free rolling: no force, rolling resistance My = -Factor * Fz * R */
  cmTireOut o = evalAt(&p, CM_TIRE_LEFT, 0, 0, 2000, MU);
  ENSURE_NEAR(o.F[0], 0, 1e-9);
  ENSURE_NEAR(o.F[1], 0, 1e-9);
  ENSURE_NEAR(o.T[2], 0, 1e-9);
  ENSURE_NEAR(o.T[1], -0.01 * 2000 * R0, 1e-9);
  ENSURE_NEAR(o.re, R0, 0);
  ENSURE_NEAR(o.vBelt, VX, 1e-9);
  /* rolling backwards: the torque turns */
  cmTireRT t;
  cm_tireRTInit(&t, &p, NULL);
  cmTireIn in = {{-VX, 0, 0}, -VX / R0, 2000, 0, MU, 0.001};
  cm_tireRTEval(&t, &in, &o);
  ENSURE_NEAR(o.T[1], 0.01 * 2000 * R0, 1e-9);
  /* unloaded: nothing at all, whatever the slip */
  o = evalAt(&p, CM_TIRE_LEFT, 0.1, 0.1, 0, MU);
  for (int i = 0; i < 3; i++) {
    ENSURE_NEAR(o.F[i], 0, 0);
    ENSURE_NEAR(o.T[i], 0, 0);
  }
  o = evalAt(&p, CM_TIRE_LEFT, 0.1, 0.1, -50, MU);
  ENSURE_NEAR(o.F[0], 0, 0);
  ENSURE_NEAR(o.F[2], 0, 0);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_mu(void) {
  cmTireRTPar p;
  cmiDiag dg;
  ENSURE(load(rtText, &p, NULL, &dg) == 0);
  /* forces scale with mu / muRoad (muRoad 0.8) */
  cmTireOut a = evalAt(&p, CM_TIRE_LEFT, 0.1, atan(0.05), 2000, MU);
  cmTireOut b = evalAt(&p, CM_TIRE_LEFT, 0.1, atan(0.05), 2000, 0.4);
  ENSURE_NEAR(b.F[0], 0.5 * a.F[0], 1e-9);
  ENSURE_NEAR(b.F[1], 0.5 * a.F[1], 1e-9);
  ENSURE_NEAR(b.T[2], 0.5 * a.T[2], 1e-9);
  ENSURE_NEAR(b.T[1], a.T[1], 1e-12);      /* rolling resistance does not depend on mu */
  a = evalAt(&p, CM_TIRE_LEFT, 0.05, 0, 2000, 1.0);
  ENSURE_NEAR(a.F[0], 950 / 0.8, 1e-6);
  a = evalAt(&p, CM_TIRE_LEFT, 0.05, 0.05, 2000, 0);
  ENSURE_NEAR(a.F[0], 0, 0);
  ENSURE_NEAR(a.F[1], 0, 0);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_standstill(void) {
  cmTireRTPar p;
  cmTireRTCfg cfg;
  cmiDiag dg;
  ENSURE(load(rtText, &p, &cfg, &dg) == 0);
  cmTireRT t;
  cm_tireRTInit(&t, &p, &cfg);
  cmTireOut o;
  /* at rest and creeping: the floors keep everything finite */
  cmTireIn in = {{0, 0, 0}, 0, 3000, 0, MU, 0.001};
  cm_tireRTEval(&t, &in, &o);
  ENSURE(finiteOut(&o));
  ENSURE_NEAR(o.F[0], 0, 0);
  ENSURE_NEAR(o.T[1], 0, 0);
  in.vP[0] = 0.01;
  in.vP[1] = -0.02;
  cm_tireRTEval(&t, &in, &o);
  ENSURE(finiteOut(&o));
  ENSURE_NEAR(o.slip, -0.01 / 0.25, 1e-12);
  ENSURE(o.F[0] < 0 && o.F[1] > 0);
  /* with relaxation: a tire held at rest builds a bounded spring force */
  cfg.transient = 1;
  cm_tireRTInit(&t, &p, &cfg);
  in.vP[0] = 0;
  in.vP[1] = 0.01;
  for (int i = 0; i < 20000; i++) {
    cm_tireRTEval(&t, &in, &o);
    ENSURE(finiteOut(&o));
  }
  ENSURE(fabs(o.F[1]) <= 2700 * 1.0 + 1e-9);
  ENSURE(fabs(t.v) <= 10 * p.lenSide + 1e-12);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_transient(void) {
  cmTireRTPar p;
  cmTireRTCfg cfg;
  cmiDiag dg;
  ENSURE(load(rtText, &p, &cfg, &dg) == 0);
  cfg.transient = 1;
  cmTireRT t;
  cm_tireRTInit(&t, &p, &cfg);
  /* kappa 0.05 at VX: Vsx = -1; one implicit step u = h / (1 + h VX / sigma) */
  cmTireIn in = {{VX, 0, 0}, VX * 1.05 / R0, 2000, 0, MU, 0.001};
  cmTireOut o;
  cm_tireRTEval(&t, &in, &o);
  double u = 0.001 / (1 + 0.001 * VX / 0.05);
  ENSURE_NEAR(o.u, u, 1e-12);
  ENSURE_NEAR(o.slip, u / 0.05, 1e-12);
  ENSURE_NEAR(o.F[0], 19000 * u / 0.05, 1e-6);   /* slope (10000 + 28000) / 2 */
  ENSURE_NEAR(o.slipSS, 0.05, 1e-12);
  for (int i = 0; i < 2000; i++) cm_tireRTEval(&t, &in, &o);
  ENSURE_NEAR(o.F[0], 950, 1e-6);
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

static void rt_corpus(void) {
  const char* d = getenv("CMSIM_CORPUS");
  char src[1024], dst[1024];
  snprintf(src, sizeof src, "%s/SDS-RC-FEE-CTU-in-Prague__FormulaCarMaker/eForce_Formula/Data/"
           "Tire/FS_205_40R10_Lagg.tdx", d && *d ? d : "../shared/corpus/carmaker");
  FILE* probe = fopen(src, "r");
  if (!probe) return;                    /* corpus not present: nothing to read */
  fclose(probe);
  cmiTydex tdx;
  cmiDiag dg;
  cmi_diagInit(&dg);
  int rc = cmi_tdxReadFile(src, &tdx, &dg);
  snprintf(dst, sizeof dst, "%s/rt_lagg.tire", cmt_tmpdir());
  FILE* fp = fopen(dst, "w");
  cmiTdxImport opt = {"FS_205_40R10_Lagg.tdx", NULL, "test"};
  if (rc == 0 && fp) rc = cmi_tdxWriteRTTire(&tdx, &opt, fp, &dg, src);
  if (fp) fclose(fp);
  cmi_tdxFree(&tdx);
  ENSURE(rc == 0 && fp);
  cmTireRTPar p;
  cmi_diagClear(&dg);
  rc = cmi_tireRTLoad(dst, &p, NULL, &dg);
  if (rc != 0) cmt_fail(__FILE__, __LINE__, "%s", cmi_diagText(&dg));
  ENSURE(rc == 0 && dg.nwarn == 0);
  ENSURE(p.hasFx && p.hasFy && p.hasMz);
  ENSURE_NEAR(p.kinRollRadius, 0.195, 1e-12);
  ENSURE(p.rollKind == CM_RT_ROLL_TRQLOAD);
  /* rows of the 400 N section: kappa 0.03 -> 291 N, alpha 3 deg -> -359 N, 9.8 Nm */
  ENSURE_NEAR(cm_tireRTFx0(&p, 400, 0.03), 291, 1e-6);
  ENSURE_NEAR(cm_tireRTFx0(&p, 400, 0.015), 145.5, 1e-6);
  ENSURE_NEAR(cm_tireRTFy0(&p, 400, 0.05235987756), -359, 1e-6);
  ENSURE_NEAR(cm_tireRTMz0(&p, 400, 0.05235987756), 9.8, 1e-6);
  cmTireOut o = evalAt(&p, CM_TIRE_RIGHT, 0.05, 0.05, 1200, 1);
  ENSURE(finiteOut(&o) && o.F[0] > 0 && o.F[1] < 0);  /* Tydex signs: alpha > 0, Fy < 0 */
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

/* a locked wheel carrying 300 kg rolls to a stop and stays there: the tread spring
 * (Ck / sigma = 28000 N / 0.05 m at 3000 N) with the low-speed damping CM_TIRE_TAULOW
 * (damper Ck tau / sigma = 28000 Ns/m, damping ratio 28000 / (2 sqrt(560000 * 300)) = 1.08)
 * is overdamped; without it EQ 190 alone damps with |Vcx| / sigma, which vanishes at rest,
 * and the mass rocks on the tire */
static void rt_stop(void) {
  cmTireRTPar p;
  cmTireRTCfg cfg;
  cmiDiag dg;
  ENSURE(load(rtText, &p, &cfg, &dg) == 0);
  cfg.transient = 1;
  cmTireRT t;
  cm_tireRTInit(&t, &p, &cfg);
  const double M = 300, h = 0.001;
  double v = 0.3, vmaxLate = 0;
  int signChanges = 0;
  for (int i = 0; i < 3000; i++) {
    cmTireIn in = {{v, 0, 0}, 0, 3000, 0, MU, h};
    cmTireOut o;
    cm_tireRTEval(&t, &in, &o);
    double vn = v + h * o.F[0] / M;
    if ((vn > 0) != (v > 0) && fabs(vn - v) > 0) signChanges++;
    v = vn;
    if (i >= 2000 && fabs(v) > vmaxLate) vmaxLate = fabs(v);
  }
  ENSURE(vmaxLate < 1e-6);
  ENSURE(signChanges <= 1);   /* overdamped: at most the one crossing of the lag */
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

/* a free wheel at rest on an RT-Tire (spin inertia 1 kg m^2, 3 kN): started with a small
 * spin, explicit in the tire torque the spin alternates and grows (the tread's low-speed
 * damping, tire_slip.h); with the tire's dFxdOm taken as the equations of motion take it
 * (cm_vhclSpinInertia) it settles without a sign change. Lever = KinRollRadius. */
static double freeWheel(const cmTireRTPar* p, const cmTireRTCfg* cfg, int implicit, int* flips) {
  cmTireRT t;
  cm_tireRTInit(&t, p, cfg);
  const double I = 1.0, R = 0.3, h = 0.001;
  double om = 0.01, big = 0;
  *flips = 0;
  for (int i = 0; i < 400; i++) {
    cmTireIn in = {{0, 0, 0}, om, 3000, 0, MU, h};
    cmTireOut o;
    cm_tireRTEval(&t, &in, &o);
    double dtau = -R * o.dFxdOm;
    double Ie = implicit ? cm_vhclSpinInertia(I, dtau, h) : I;
    double om1 = om + h * (-R * o.F[0]) / Ie;
    if ((om1 > 0) != (om > 0) && i > 0) (*flips)++;
    om = om1;
    if (fabs(om) > big) big = fabs(om);
  }
  return big;
}

static void rt_free_wheel_at_rest(void) {
  cmTireRTPar p;
  cmTireRTCfg cfg;
  cmiDiag dg;
  ENSURE(load(rtText, &p, &cfg, &dg) == 0);
  cfg.transient = 1;
  int fe, fi;
  double be = freeWheel(&p, &cfg, 0, &fe), bi = freeWheel(&p, &cfg, 1, &fi);
  ENSURE(fe > 100 && be > 0.1);              /* explicit: alternating, grown tenfold */
  ENSURE(fi <= 1 && bi <= 0.0100001);        /* implicit: at most the lag's one crossing */
  cm_tireRTFree(&p);
  cmi_diagFree(&dg);
}

const cmtTest test_tire_rt[] = {
    {"rt_free_wheel_at_rest", rt_free_wheel_at_rest},
    {"rt_read", rt_read},
    {"rt_errors", rt_errors},
    {"rt_pure", rt_pure},
    {"rt_combined", rt_combined},
    {"rt_mirror", rt_mirror},
    {"rt_zero", rt_zero},
    {"rt_mu", rt_mu},
    {"rt_standstill", rt_standstill},
    {"rt_transient", rt_transient},
    {"rt_corpus", rt_corpus},
    {"rt_stop", rt_stop},
    {NULL, NULL},
};
