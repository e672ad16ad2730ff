/* test_susp.c - suspension force elements (spec chapter 4) and their reader.
 * Expected forces are worked out by hand from EQ 5-14 in the comments next to
 * each check, derivatives against central differences computed here. The
 * corpus is ../shared/corpus/carmaker (CMSIM_CORPUS overrides). */
#include <stdlib.h>

#include "lib_corpus.h"
#include "read_susp.h"
#include "susp/forces.h"
#include "test.h"

#define N(a) ((int)(sizeof(a) / sizeof((a)[0])))


/* central differences of each element, step h */
static double fdSpring(const cmSpring* s, double l, double h) {
  return (cm_springForce(s, l + h, NULL) - cm_springForce(s, l - h, NULL)) / (2 * h);
}
static double fdDamper(const cmDamper* d, double v, double h) {
  return (cm_damperForce(d, v + h, NULL) - cm_damperForce(d, v - h, NULL)) / (2 * h);
}
static double fdBuffer(const cmBuffer* b, double l, double h) {
  return (cm_bufferForce(b, l + h, NULL) - cm_bufferForce(b, l - h, NULL)) / (2 * h);
}

static void spring_scalar(void) {
  cmSuspChar f = cm_suspRate(20000.0);
  cmSpring* s;
  char err[128];
  ENSURE(cm_springNew(&f, 1.5, 0.3, &s, err, sizeof err) == 0);
  double d;
  /* l = 0.25: x* = -(0.25 - 0.3) = 0.05, F = 1.5 * 20000 * 0.05 = 1500 */
  ENSURE_NEAR(cm_springForce(s, 0.25, &d), 1500.0, 1e-9);
  ENSURE_NEAR(d, -30000.0, 1e-9);
  /* l = 0.35: x* = -0.05, F = -1500 (stretched beyond l0: pulls) */
  ENSURE_NEAR(cm_springForce(s, 0.35, NULL), -1500.0, 1e-9);
  ENSURE_NEAR(cm_springForce(s, 0.3, NULL), 0.0, 1e-12);
  ENSURE_NEAR(fdSpring(s, 0.27, 1e-6), d, 1e-3);
  /* default length l = -tz: tz = 0.01 gives x* = 0.3 + 0.01 = 0.31 -> 9300 */
  ENSURE_NEAR(cm_springForce(s, cm_suspDefaultLength(0.01), NULL), 1.5 * 20000 * 0.31, 1e-9);
  /* mirroring: the left and the right wheel of an axle share the element */
  ENSURE(cm_springForce(s, -0.02, NULL) == cm_springForce(s, -0.02, NULL));
  cm_springFree(s);
  ENSURE(cm_springForce(NULL, 0.1, &d) == 0.0 && d == 0.0);
}

static void spring_table(void) {
  const double x[] = {-0.01, 0.0, 0.05, 0.1}, y[] = {-240.0, 0.0, 1000.0, 3000.0};
  cmSuspChar f = cm_suspTable(x, y, N(x));
  cmSpring* s;
  char err[128];
  ENSURE(cm_springNew(&f, 2.0, 0.2, &s, err, sizeof err) == 0);
  /* l = 0.17: x* = 0.03 -> f = 1000 * 0.03 / 0.05 = 600, F = 1200 */
  ENSURE_NEAR(cm_springForce(s, 0.17, NULL), 1200.0, 1e-9);
  /* l = 0.05: x* = 0.15 beyond the table: last slope 40000, f = 3000 + 0.05 * 40000 */
  ENSURE_NEAR(cm_springForce(s, 0.05, NULL), 2.0 * 5000.0, 1e-9);
  /* l = 0.25: x* = -0.05 below: first slope 24000, f = -240 - 0.04 * 24000 = -1200 */
  ENSURE_NEAR(cm_springForce(s, 0.25, NULL), 2.0 * -1200.0, 1e-9);
  /* x* = 0.075 in the third segment: dF/dl = -amp * 40000 */
  double d;
  cm_springForce(s, 0.125, &d);
  ENSURE_NEAR(d, -80000.0, 1e-9);
  const double at[] = {0.25, 0.205, 0.17, 0.125, 0.05};
  for (int i = 0; i < N(at); i++) {
    cm_springForce(s, at[i], &d);
    ENSURE_NEAR(fdSpring(s, at[i], 1e-7), d, 1e-3);
  }
  cm_springFree(s);
  /* bad tables */
  const double xb[] = {0.0, 0.0}, yb[] = {0.0, 1.0};
  f = cm_suspTable(xb, yb, 2);
  ENSURE(cm_springNew(&f, 1.0, 0.0, &s, err, sizeof err) == -1 && s == NULL);
  ENSURE_STR(err, "spring: point 2: x is not finite or not greater than the previous x");
  f = cm_suspRate(NAN);
  ENSURE(cm_springNew(&f, 1.0, 0.0, &s, err, sizeof err) == -1);
}

static void damper_push_pull(void) {
  const double xp[] = {0.0, 0.5, 1.5}, yp[] = {0.0, 1250.0, 2500.0};
  const double xq[] = {0.0, 0.5, 1.5}, yq[] = {0.0, 2500.0, 5000.0};
  cmSuspChar push = cm_suspTable(xp, yp, 3), pull = cm_suspTable(xq, yq, 3);
  cmDamper* d;
  char err[128];
  ENSURE(cm_damperNew(&push, 2.0, &pull, 1.0, &d, err, sizeof err) == 0);
  double k;
  /* push ldot = -0.25: f_push(0.25) = 625, amp 2: F = +1250 (resists compression) */
  ENSURE_NEAR(cm_damperForce(d, -0.25, &k), 1250.0, 1e-9);
  ENSURE_NEAR(k, -2.0 * 2500.0, 1e-9);
  /* pull ldot = 0.25: f_pull(0.25) = 1250, F = -1250 (resists extension) */
  ENSURE_NEAR(cm_damperForce(d, 0.25, &k), -1250.0, 1e-9);
  ENSURE_NEAR(k, -5000.0, 1e-9);
  /* push ldot = -1: f_push(1) = 1250 + 0.5 * 1250 = 1875, F = 3750 */
  ENSURE_NEAR(cm_damperForce(d, -1.0, NULL), 3750.0, 1e-9);
  /* pull ldot = 2 beyond the table: 5000 + 0.5 * 2500 = 6250 */
  ENSURE_NEAR(cm_damperForce(d, 2.0, NULL), -6250.0, 1e-9);
  ENSURE(cm_damperForce(d, 0.0, NULL) == 0.0);
  const double at[] = {-2.0, -1.0, -0.3, 0.3, 0.7, 1.7};
  for (int i = 0; i < N(at); i++) {
    cm_damperForce(d, at[i], &k);
    ENSURE_NEAR(fdDamper(d, at[i], 1e-6), k, 1e-3);
  }
  cm_damperFree(d);
  /* mirroring: equal push and pull characteristics give an odd function */
  ENSURE(cm_damperNew(&push, 1.0, &push, 1.0, &d, err, sizeof err) == 0);
  for (double v = 0.1; v < 2.0; v += 0.3)
    ENSURE_NEAR(cm_damperForce(d, -v, NULL), -cm_damperForce(d, v, NULL), 1e-9);
  cm_damperFree(d);
  /* scalar rates 2000 / 4000 N s/m; pull missing gives no pull force */
  cmSuspChar r1 = cm_suspRate(2000.0), r2 = cm_suspRate(4000.0);
  ENSURE(cm_damperNew(&r1, 1.0, &r2, 1.0, &d, err, sizeof err) == 0);
  ENSURE_NEAR(cm_damperForce(d, -0.1, NULL), 200.0, 1e-9);
  ENSURE_NEAR(cm_damperForce(d, 0.1, NULL), -400.0, 1e-9);
  cm_damperFree(d);
  ENSURE(cm_damperNew(&r1, 1.0, NULL, 1.0, &d, err, sizeof err) == 0);
  ENSURE(cm_damperForce(d, 0.1, &k) == 0.0 && k == 0.0);
  cm_damperFree(d);
}

static void buffer_tz0(void) {
  const double x[] = {0.0, 0.01, 0.03}, y[] = {0.0, 500.0, 5000.0};
  cmSuspChar t = cm_suspTable(x, y, 3);
  cmBuffer* b;
  char err[128];
  ENSURE(cm_bufferNew(&t, 1.0, 0.05, &t, 2.0, -0.08, &b, err, sizeof err) == 0);
  double d;
#define AT(tz) cm_bufferForce(b, cm_suspDefaultLength(tz), NULL)
  /* x0Push = -0.05: tz = 0.04 -> x* = -0.05 + 0.04 < 0: off; tz = tz0: 0 */
  ENSURE(AT(0.04) == 0.0);
  ENSURE(AT(0.05) == 0.0);
  ENSURE(AT(0.0) == 0.0);
  /* tz = 0.06: x* = 0.01 -> 500; tz = 0.07: x* = 0.02 -> 500 + 0.5 * 4500 = 2750 */
  ENSURE_NEAR(AT(0.06), 500.0, 1e-9);
  ENSURE_NEAR(AT(0.07), 2750.0, 1e-9);
  /* tz = 0.09: x* = 0.04 beyond: 5000 + 0.01 * 225000 = 7250 */
  ENSURE_NEAR(AT(0.09), 7250.0, 1e-9);
  /* pull: x0Pull = 0.08; tz = -0.09: x* = 0.09 - 0.08 = 0.01 -> -(2 * 500) */
  ENSURE_NEAR(AT(-0.09), -1000.0, 1e-9);
  ENSURE(AT(-0.08) == 0.0);
  ENSURE(AT(-0.05) == 0.0);
  /* push engaged: dF/dl = -225000 (x* = 0.02 in the second segment) */
  cm_bufferForce(b, -0.07, &d);
  ENSURE_NEAR(d, -225000.0, 1e-9);
  const double at[] = {-0.09, -0.065, -0.055, 0.0, 0.085, 0.1};
  for (int i = 0; i < N(at); i++) {
    cm_bufferForce(b, at[i], &d);
    ENSURE_NEAR(fdBuffer(b, at[i], 1e-7), d, 1e-2);
  }
  cm_bufferFree(b);
  /* mirroring: the same table and amp as pull, tz0 mirrored: F_pull(-tz) = -F_push(tz) */
  ENSURE(cm_bufferNew(&t, 1.0, 0.05, &t, 1.0, -0.05, &b, err, sizeof err) == 0);
  for (double tz = 0.051; tz < 0.1; tz += 0.007) ENSURE_NEAR(AT(-tz), -AT(tz), 1e-9);
  /* a kinematic buffer length: x0 from lBuf(tz0), here l = 0.3 - tz */
  cm_bufferSetX0(b, 0.3 - 0.05, 0.3 + 0.05);
  ENSURE_NEAR(cm_bufferForce(b, 0.3 - 0.06, NULL), 500.0, 1e-9);
  ENSURE_NEAR(cm_bufferForce(b, 0.3 + 0.06, NULL), -500.0, 1e-9);
#undef AT
  cm_bufferFree(b);
  /* the spec's example table starts at 0.002: below it the first segment
   * (slope 28000) is extended until it reaches 0, never pulling */
  const double xs[] = {0.002, 0.004}, ys[] = {32.0, 88.0};
  t = cm_suspTable(xs, ys, 2);
  ENSURE(cm_bufferNew(&t, 1.0, 0.0, NULL, 1.0, 0.0, &b, err, sizeof err) == 0);
  ENSURE_NEAR(cm_bufferForce(b, -0.001, NULL), 32.0 - 0.001 * 28000.0, 1e-9);
  ENSURE(cm_bufferForce(b, -0.0001, &d) == 0.0 && d == 0.0);
  ENSURE(cm_bufferForce(b, 0.5, NULL) == 0.0);              /* no pull buffer */
  cm_bufferFree(b);
  /* scalar rate 50000 N/m */
  cmSuspChar r = cm_suspRate(50000.0);
  ENSURE(cm_bufferNew(&r, 1.0, 0.025, &r, 1.0, -0.02, &b, err, sizeof err) == 0);
  ENSURE_NEAR(cm_bufferForce(b, -0.035, NULL), 500.0, 1e-9);
  ENSURE_NEAR(cm_bufferForce(b, 0.03, NULL), -500.0, 1e-9);
  cm_bufferFree(b);
}

static void stabi_eq11(void) {
  cmStabi* s;
  char err[128];
  ENSURE(cm_stabiNew(15000.0, 1.0, CM_STABI_NPM, 0.0, &s, err, sizeof err) == 0);
  double fl, fr, jac[4];
  /* left compressed 0.02, right extended 0.02: l_l = -0.02, l_r = 0.02,
   * x* = 0.04, F_l = 600, F_r = -600 */
  cm_stabiForce(s, -0.02, 0.02, &fl, &fr, jac);
  ENSURE_NEAR(fl, 600.0, 1e-9);
  ENSURE_NEAR(fr, -600.0, 1e-9);
  /* Q_l = F_l * dl/dtz = -600: pushes the compressed wheel back down */
  ENSURE(fl * -1.0 < 0.0 && fr * -1.0 > 0.0);
  /* mirrored: swapping the sides swaps the forces */
  double gl, gr;
  cm_stabiForce(s, 0.02, -0.02, &gl, &gr, NULL);
  ENSURE_NEAR(gl, fr, 1e-12);
  ENSURE_NEAR(gr, fl, 1e-12);
  /* equal compressions: no force */
  cm_stabiForce(s, -0.03, -0.03, &gl, &gr, NULL);
  ENSURE(gl == 0.0 && gr == 0.0);
  /* jacobian against central differences */
  const double h = 1e-6;
  double a1, a2, b1, b2;
  cm_stabiForce(s, -0.02 + h, 0.02, &a1, &a2, NULL);
  cm_stabiForce(s, -0.02 - h, 0.02, &b1, &b2, NULL);
  ENSURE_NEAR((a1 - b1) / (2 * h), jac[0], 1e-3);
  ENSURE_NEAR((a2 - b2) / (2 * h), jac[2], 1e-3);
  cm_stabiForce(s, -0.02, 0.02 + h, &a1, &a2, NULL);
  cm_stabiForce(s, -0.02, 0.02 - h, &b1, &b2, NULL);
  ENSURE_NEAR((a1 - b1) / (2 * h), jac[1], 1e-3);
  ENSURE_NEAR((a2 - b2) / (2 * h), jac[3], 1e-3);
  cm_stabiFree(s);
  /* amp 0.5 */
  ENSURE(cm_stabiNew(15000.0, 0.5, CM_STABI_NPM, 0.0, &s, err, sizeof err) == 0);
  cm_stabiForce(s, -0.02, 0.02, &fl, &fr, NULL);
  ENSURE_NEAR(fl, 300.0, 1e-9);
  cm_stabiFree(s);
}

static void stabi_eq14(void) {
  /* EQ 13-14: 30000 N/m on x*_alt = x* / 2 is 15000 N/m on x* */
  ENSURE_NEAR(cm_stabiRateFromAlt(30000.0), 15000.0, 1e-12);
  cmStabi* s;
  char err[128];
  double fl, fr;
  /* 287 Nm/rad with a 0.25 m lever: wheel travel difference 0.02 m is a bar
   * angle difference 0.02 / 0.25 = 0.08 rad, torque 287 * 0.08 = 22.96 Nm,
   * at the wheel 22.96 / 0.25 = 91.84 N */
  ENSURE(cm_stabiNew(287.0, 1.0, CM_STABI_NMPRAD, 0.25, &s, err, sizeof err) == 0);
  cm_stabiForce(s, -0.01, 0.01, &fl, &fr, NULL);
  ENSURE_NEAR(fl, 91.84, 1e-9);
  ENSURE_NEAR(fr, -91.84, 1e-9);
  ENSURE_NEAR(cm_stabiRate(s), 287.0 / 0.0625, 1e-9);
  cm_stabiFree(s);
  /* without a lever the lengths are the bar angles: torque 287 * 0.08 */
  ENSURE(cm_stabiNew(287.0, 1.0, CM_STABI_NMPRAD, 0.0, &s, err, sizeof err) == 0);
  cm_stabiForce(s, -0.04, 0.04, &fl, &fr, NULL);
  ENSURE_NEAR(fl, 22.96, 1e-9);
  cm_stabiFree(s);
  ENSURE(cm_stabiNew(287.0, 1.0, CM_STABI_NPM, 0.25, &s, err, sizeof err) == -1);
  ENSURE_STR(err, "a stabilizer lever > 0 needs the unit Nm/rad");
}

static cmiFile* mem(const char* text, cmiDiag* dg) {
  cmiFile* f = NULL;
  cmi_readMem("T", text, strlen(text), dg, &f);
  return f;
}

static void read_demo(void) {
  char path[1024];
  snprintf(path, sizeof path, "%s/Vehicle/DemoCar", cmt_datadir());
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readFile(path, &dg, &f) == 0);
  cmiSuspForces fr, rr;
  int a = cmi_readSuspForces(f, "SuspF", &fr, &dg), b = cmi_readSuspForces(f, "SuspR", &rr, &dg);
  if (dg.nmsg) fprintf(stderr, "%s", cmi_diagText(&dg));
  ENSURE(a == 0 && b == 0 && dg.nmsg == 0);
  ENSURE(fr.spring && fr.damper && fr.buffer && fr.stabi);
  /* SuspF.Spring = 28000, l0 = 0.11: at tz = 0, x* = 0.11, F = 3080 */
  ENSURE_NEAR(cm_springForce(fr.spring, 0.0, NULL), 28000.0 * 0.11, 1e-9);   /* rate * l0 */
  /* Damp_Push 0.5 -> 1250: ldot = -0.25 gives 625; Damp_Pull 0.5 -> 2500 */
  ENSURE_NEAR(cm_damperForce(fr.damper, -0.25, NULL), 625.0, 1e-9);
  ENSURE_NEAR(cm_damperForce(fr.damper, 0.25, NULL), -1250.0, 1e-9);
  /* SuspR scalar 2000 / 4000 */
  ENSURE_NEAR(cm_damperForce(rr.damper, -0.1, NULL), 200.0, 1e-9);
  ENSURE_NEAR(cm_damperForce(rr.damper, 0.1, NULL), -400.0, 1e-9);
  /* Buf_Push without tz0 engages at tz = 0: tz = 0.02 -> 500 + 0.5 * 4500 */
  ENSURE_NEAR(cm_bufferForce(fr.buffer, -0.02, NULL), 2750.0, 1e-9);
  ENSURE(cm_bufferForce(fr.buffer, 0.02, NULL) == 0.0);
  ENSURE(fr.stabiUnit == CM_STABI_NPM);
  ENSURE_NEAR(cm_stabiRate(fr.stabi), 15000.0, 1e-12);
  ENSURE_NEAR(cm_stabiRate(rr.stabi), 5000.0, 1e-12);
  cmi_suspForcesFree(&fr);
  cmi_suspForcesFree(&rr);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void read_corpus_democar(void) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", lc_corpusDir(),
           "SDS-RC-FEE-CTU-in-Prague__DrivingEnvelopeProtection/Data/Vehicle/DemoCar");
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  ENSURE(cmi_readFile(path, &dg, &f) == 0);
  cmiSuspForces s;
  int rc = cmi_readSuspForces(f, "SuspF", &s, &dg);
  if (dg.nmsg) fprintf(stderr, "%s", cmi_diagText(&dg));
  ENSURE(rc == 0 && dg.nmsg == 0);
  /* Spring: -0.01 -240, 0 0, 1 24000, l0 = 0.3541: tz = 0 -> 24000 * 0.3541 */
  ENSURE_NEAR(cm_springForce(s.spring, 0.0, NULL), 24000.0 * 0.3541, 1e-6);
  /* Damp_Push amp 2: f(0.1) = 100 + 50 * 0.05 / 0.08 = 131.25 */
  ENSURE_NEAR(cm_damperForce(s.damper, -0.1, NULL), 262.5, 1e-9);
  /* Damp_Pull amp 2: f(0.2) = 350 + 300 * 0.07 / 0.13 */
  ENSURE_NEAR(cm_damperForce(s.damper, 0.2, NULL), -2.0 * (350.0 + 300.0 * 0.07 / 0.13), 1e-9);
  /* Buf_Push tz0 0.055: tz = 0.06 -> x* = 0.005 -> 88 + 0.5 * 79 = 127.5 */
  ENSURE_NEAR(cm_bufferForce(s.buffer, -0.06, NULL), 127.5, 1e-9);
  /* Buf_Pull tz0 -0.09: tz = -0.093 -> x* = 0.003 -> 32 + 0.5 * 56 = 60 */
  ENSURE_NEAR(cm_bufferForce(s.buffer, 0.093, NULL), -60.0, 1e-9);
  ENSURE_NEAR(cm_stabiRate(s.stabi), 15000.0, 1e-12);
  cmi_suspForcesFree(&s);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void read_errors(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = mem("SuspF.Spring.Kind = Tabular 2\n"
                   "SuspF.Spring = 1000\n"
                   "SuspF.Damper.Kind = Hookean\n"
                   "SuspF.Damp_Push:\n"
                   "\t0 0\n"
                   "\t0.5 -10\n"
                   "SuspF.Stabi.Unit = deg\n"
                   "SuspF.Stabi = 100\n"
                   "SuspF.SecSpring:\n"
                   "\t0 0\n"
                   "SuspF.Parasitic.Stiffness.Kind = Hookean 1\n"
                   "SuspF.Parasitic.Stiffness = 5110\n"
                   "SuspF.Damper.TopMnt.On = 1\n"
                   "SuspR.Spring.Kind = Hookean\n"
                   "SuspR.Spring = 1000\n",
                   &dg);
  ENSURE(f);
  cmiSuspForces s;
  ENSURE(cmi_readSuspForces(f, "SuspF", &s, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg),
             "T:1: SuspF.Spring.Kind: kind 'Tabular 2' is not supported (supported: Hookean)\n"
             "T:3: SuspF.Damper.Kind: kind 'Hookean' is not supported (supported: Newtonian)\n"
             "T:6: SuspF.Damp_Push: row 2: point (0.5, -10) is not in the first quadrant "
             "(spec 4.3, 4.4: positive arguments and forces)\n"
             "T:7: SuspF.Stabi.Unit: unit 'deg' is not supported (supported: N/m, Nm/rad)\n"
             "T:13: SuspF.Damper.TopMnt.On: a damper top mount is not supported "
             "(supported: TopMnt.On = 0)\n"
             "T:11: SuspF.Parasitic.Stiffness.Kind: kind 'Hookean 1' is not supported "
             "(parasitic stiffness is not modelled)\n"
             "T:9: SuspF.SecSpring: key is not supported (cmsim models Spring, Damp_Push, "
             "Damp_Pull, Buf_Push, Buf_Pull, Stabi and their Amplify, l0, tz0, Unit, Kind)\n");
  /* on error nothing is left to free */
  ENSURE(s.spring == NULL && s.damper == NULL && s.buffer == NULL && s.stabi == NULL);
  /* a version-less kind is the same model; the other axle is independent */
  cmi_diagClear(&dg);
  ENSURE(cmi_readSuspForces(f, "SuspR", &s, &dg) == 0 && dg.nmsg == 0);
  ENSURE_NEAR(cm_springForce(s.spring, -0.01, NULL), 10.0, 1e-12);
  ENSURE(s.damper == NULL && s.buffer == NULL && s.stabi == NULL);
  cmi_suspForcesFree(&s);
  cmi_free(f);
  /* a table stabilizer, the spec's Stabi.c, a bad amplify, a bad table row */
  cmi_diagClear(&dg);
  f = mem("SuspF.Stabi:\n\t0 0\n\t1 10\nSuspR.Stabi.c = 2000\nSuspR.Stabi.Unit = Nm/rad\n"
          "SuspR.Spring.Amplify = x\nSuspR.Spring:\n\t0 0\n\t0 1\n", &dg);
  ENSURE(f);
  ENSURE(cmi_readSuspForces(f, "SuspF", &s, &dg) == -1);
  cmi_suspForcesFree(&s);
  ENSURE(cmi_readSuspForces(f, "SuspR", &s, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg),
             "T:1: SuspF.Stabi: a stabilizer table is not supported (EQ 11 is linear: give the "
             "rate c_Stabi as 'SuspF.Stabi = value')\n"
             "T:6: SuspR.Spring.Amplify: 'x' is not a number\n"
             "T:9: SuspR.Spring: row 2: x = 0 is not greater than the previous 0\n");
  ENSURE(s.stabi == NULL);                    /* on error nothing is left to free */
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* every corpus vehicle: both axles read, or every message says "not supported" */
typedef struct Walk {
  int nfile, nok, nunsup, nbad;
} Walk;

static void readVehicle(Walk* w, const char* path) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  if (cmi_readFile(path, &dg, &f) < 0) {
    cmi_diagFree(&dg);
    return;
  }
  const char* id;
  if (cmi_getStr(f, "FileIdent", "", &id, &dg) <= 0 || strncmp(id, "CarMaker-", 9) != 0 ||
      !cmi_has(f, "SuspF.Spring")) {
    cmi_free(f);
    cmi_diagFree(&dg);
    return;
  }
  w->nfile++;
  cmiSuspForces s;
  int rc = 0;
  for (int ax = 0; ax < 2; ax++) {
    rc |= cmi_readSuspForces(f, ax ? "SuspR" : "SuspF", &s, &dg);
    cmi_suspForcesFree(&s);
  }
  int bad = 0;
  for (const char* p = cmi_diagText(&dg); *p;) {
    const char* e = strchr(p, '\n');
    size_t n = e ? (size_t)(e - p) : strlen(p);
    char line[600];
    snprintf(line, sizeof line, "%.*s", (int)(n < 599 ? n : 599), p);
    if (!strstr(line, "is not supported")) bad = 1;
    p += n + (e ? 1 : 0);
  }
  if (rc == 0 && dg.nmsg == 0) w->nok++;
  else if (!bad) w->nunsup++;
  else w->nbad++;
  if (dg.nmsg) fprintf(stderr, "  %s", cmi_diagText(&dg));
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void onFile(void* ctx, const char* path, const char* name) {
  (void)name;
  if (strstr(path, "/Data/Vehicle/")) readVehicle(ctx, path);
}

static void corpus_all(void) {
  Walk w = {0, 0, 0, 0};
  lc_walk(lc_corpusDir(), 6, 0, onFile, &w);
  fprintf(stderr, "  susp: %d vehicles, %d read, %d not supported, %d other errors\n", w.nfile,
          w.nok, w.nunsup, w.nbad);
  ENSURE(w.nfile >= 20);
  ENSURE(w.nbad == 0);
  ENSURE(w.nok >= w.nfile - 4);
}

/* a deliberately simple evaluation of a linearly extrapolated table: linear search for the
 * segment, then the interpolation written out (the operations the table code documents) */
static double simpleLut(const double* x, const double* y, int n, double q, double* slope) {
  int i = 0;
  while (i < n - 2 && q >= x[i + 1]) i++;
  double w = (q - x[i]) / (x[i + 1] - x[i]);
  *slope = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  return (1.0 - w) * y[i] + w * y[i + 1];
}

/* the curves keep the last segment (a cache in the const element): slow sweeps, jumps,
 * beyond both ends, back again - the bits of the simple evaluation every time */
static void curve_hint(void) {
  const double x[] = {-0.02, 0.0, 0.01, 0.03, 0.06, 0.1}, y[] = {-300.0, 0.0, 150.0, 600.0,
                                                                 1500.0, 4000.0};
  cmSuspChar f = cm_suspTable(x, y, N(x));
  cmSpring* s;
  cmDamper* d;
  cmBuffer* b;
  char err[128];
  ENSURE(cm_springNew(&f, 1.5, 0.2, &s, err, sizeof err) == 0);
  ENSURE(cm_damperNew(&f, 2.0, &f, 0.5, &d, err, sizeof err) == 0);
  ENSURE(cm_bufferNew(&f, 1.0, -0.05, NULL, 1.0, 0.0, &b, err, sizeof err) == 0);
  unsigned seed = 7;
  double l = 0.2;
  for (int k = 0; k < 3000; k++) {
    seed = seed * 1103515245u + 12345u;
    double r = (double)(seed >> 8) / 16777216.0;
    l = k % 50 == 0 ? 0.05 + 0.3 * r : l + 0.002 * (r - 0.45);   /* drift, sometimes a jump */
    double sl, dF, want = 1.5 * simpleLut(x, y, N(x), -(l - 0.2), &sl);
    double got = cm_springForce(s, l, &dF);
    ENSURE(got == want && dF == -1.5 * sl);
    double v = 0.3 - l;       /* a velocity of both signs */
    got = cm_damperForce(d, v, &dF);
    if (v > 0.0) want = -0.5 * simpleLut(x, y, N(x), v, &sl), sl *= -0.5;
    else want = 2.0 * simpleLut(x, y, N(x), -v, &sl), sl *= -2.0;
    ENSURE(got == want && dF == sl);
    got = cm_bufferForce(b, l, &dF);
    double xs = 0.05 - l;     /* x0Push = -tz0 = 0.05 */
    want = 0.0, sl = 0.0;
    if (xs > 0.0) {
      want = simpleLut(x, y, N(x), xs, &sl);
      if (!(want > 0.0)) want = 0.0, sl = 0.0;
    }
    ENSURE(got == want && dF == -sl);
  }
  cm_springFree(s);
  cm_damperFree(d);
  cm_bufferFree(b);
}

const cmtTest test_susp[] = {
    {"susp.spring_scalar", spring_scalar},
    {"susp.spring_table", spring_table},
    {"susp.damper_push_pull", damper_push_pull},
    {"susp.curve_hint", curve_hint},
    {"susp.buffer_tz0", buffer_tz0},
    {"susp.stabi_eq11", stabi_eq11},
    {"susp.stabi_eq14", stabi_eq14},
    {"susp.read_demo", read_demo},
    {"susp.read_corpus_democar", read_corpus_democar},
    {"susp.read_errors", read_errors},
    {"susp.corpus_all", corpus_all},
    {NULL, NULL},
};
