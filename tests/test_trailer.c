/* test_trailer.c - the trailer (spec chapter 11) behind the demo car: statics of the hitch,
 * the overrun brake, the kinematic buckling angle in a slow steady turn, snaking; every
 * expected value comes from the geometry, the masses or a second simple evaluation here */
#include <stdlib.h>

#include "build_car.h"
#include "read_trailer.h"
#include "sim.h"
#include "test.h"
#include "trailer/trailer.h"

static int verbose(void) { return getenv("CMT_VERBOSE") != NULL; }

typedef struct TRig {
  cmiFile *tr, *veh, *trl;
  cmiProject proj;
  cmSim* sim;
  cmCar* car;
  cmTrailer* t;               /* NULL: the car alone */
} TRig;

static void trigFree(TRig* r) {
  cm_simFree(r->sim);
  cmi_free(r->tr);
  cmi_free(r->veh);
  cmi_free(r->trl);
}

/* the car without its powertrain (the tests drive the front wheels with Tdrive) */
static const char* const VSET[] = {"PowerTrain.Kind", "none", "Aero.Kind", "", NULL};

/* DemoRun + DemoCar (+ DemoCaravan unless alone) with key = value overrides of the
 * vehicle (VSET), the TestRun (tset) and the trailer (lset); built and started */
static int trig(TRig* r, int alone, double v0, const char* const* lset) {
  memset(r, 0, sizeof *r);
  char p[1024], err[600];
  cmiDiag dg;
  cmi_diagInit(&dg);
  int rc = -1;
  snprintf(p, sizeof p, "%s/..", cmt_datadir());
  if (cmi_projInit(&r->proj, p, NULL, NULL, err, sizeof err) < 0) goto out;
  snprintf(p, sizeof p, "%s/TestRun/DemoRun", cmt_datadir());
  if (cmi_readFile(p, &dg, &r->tr) < 0) goto out;
  snprintf(p, sizeof p, "%s/Vehicle/DemoCar", cmt_datadir());
  if (cmi_readFile(p, &dg, &r->veh) < 0) goto out;
  snprintf(p, sizeof p, "%s/Trailer/DemoCaravan", cmt_datadir());
  if (cmi_readFile(p, &dg, &r->trl) < 0) goto out;
  for (const char* const* s = VSET; *s; s += 2) cmi_set(r->veh, s[0], s[1]);
  for (; lset && *lset; lset += 2) cmi_set(r->trl, lset[0], lset[1]);
  char v[32];
  snprintf(v, sizeof v, "%g", v0 * 3.6);
  cmi_set(r->tr, "DrivMan.Init.Velocity", v);
  if (cmi_buildCar(r->veh, r->tr, &r->proj, NULL, 0.001, &r->car, &dg) < 0) goto out;
  cmSimConfig cfg = {0.001, 0, 0};
  r->sim = cm_simNew(&cfg, err, sizeof err);
  if (!r->sim) goto out;
  if (cm_simAddInstance(r->sim, &cm_familyVehicle, &cm_kindCar, r->car, "", err, sizeof err) < 0)
    goto out;
  if (!alone) {
    if (cmi_buildTrailer(r->trl, r->tr, r->veh, &r->proj, r->car, 0.001, &r->t, &dg) < 0) goto out;
    if (cm_simAddInstance(r->sim, &cm_familyTrailer, &cm_kindTrailer, r->t, "", err, sizeof err) < 0)
      goto out;
  }
  if (cm_simStart(r->sim, err, sizeof err) < 0) goto out;
  rc = 0;
out:
  if (rc < 0) fprintf(stderr, "  %s%s\n", cmi_diagText(&dg), err);
  cmi_diagFree(&dg);
  return rc;
}

/* ------------------------------------------------------------------ statics */

/* At rest the trailer is a body on its axle and the hitch. The moments about the line
 * through the trailer's contact points (y direction) of gravity on every body, and of the
 * hitch force, vanish: Fz_h x_h = sum m_i g x_i + z_h Fx_h (x, z relative to the contact
 * points, Fr0). And the car carries that load on top of its own: the sum of its wheel
 * loads grows by Fz_h, shared by the lever rule between its axles. */
static void tStatic(void) {
  TRig a, b;
  ENSURE(trig(&a, 1, 0, NULL) == 0);
  ENSURE(trig(&b, 0, 0, NULL) == 0);
  cmTrailer* t = b.t;
  cmVhcl* v = &t->v;
  double P[3] = {0, 0, 0}, R[3][3];
  for (int k = 0; k < 2; k++)
    for (int i = 0; i < 3; i++) P[i] += v->o.P0[k][i] / 2;
  cm_quatToMat(v->s.quat, R);
  double g = v->p.g, M = 0;
  double com0[3];
  for (int i = 0; i < 3; i++)
    com0[i] = v->s.r[i] + R[i][0] * v->p.com[0] + R[i][1] * v->p.com[1] + R[i][2] * v->p.com[2];
  M += v->p.mass * g * (com0[0] - P[0]);
  for (int k = 0; k < 2; k++) M += v->p.wheel[k].mass * g * (v->o.wc0[k][0] - P[0]);
  double xh = t->hitchT[0] - P[0], zh = t->hitchT[2] - P[2];
  double Fx = t->v.in.extF[0], Fz = t->v.in.extF[2];
  double expect = (M + zh * Fx) / xh;
  /* the same from the file's design positions (no pitch, no horizontal force) */
  double xa = v->p.wheel[0].pos0[0];
  double design = v->p.mass * g * (v->p.com[0] - xa) / (t->hitchPos[0] - xa);
  if (verbose())
    printf("\n    hitch load %.2f N, statics %.2f N, design statics %.2f N, Fx %.2f N, travel %.3g mm\n",
           Fz, expect, design, Fx, t->dist * 1e3);
  ENSURE(Fz > 100);
  ENSURE_NEAR(Fz, expect, 0.005 * expect);
  ENSURE_NEAR(Fz, design, 0.03 * design);
  ENSURE(t->dist < 0.005);                          /* the hitch travel: a few mm at most */
  /* Hitch.c / Hitch.k override the rule; a 20 times softer spring travels 20 times as far
   * for the same load (the hitch force is c times the travel at rest) */
  TRig s;
  char cs[32];
  snprintf(cs, sizeof cs, "%.17g", t->hitch.c / 20);
  const char* const soft[] = {"Hitch.c", cs, "Hitch.k", "1000", NULL};
  ENSURE(trig(&s, 0, 0, soft) == 0);
  ENSURE(s.t->hitch.c == t->hitch.c / 20 && s.t->hitch.k == 1000);
  double Fs = hypot(hypot(s.t->v.in.extF[0], s.t->v.in.extF[1]), s.t->v.in.extF[2]);
  if (verbose()) printf("    soft hitch: travel %.3f mm for %.1f N (c = %.4g N/m)\n", s.t->dist * 1e3, Fs, s.t->hitch.c);
  ENSURE_NEAR(s.t->dist * s.t->hitch.c, Fs, 0.01 * Fs);
  ENSURE_NEAR(s.t->v.in.extF[2], Fz, 0.01 * Fz);
  trigFree(&s);
  /* the car's wheel loads: + Fz in total, split by the lever of the hitch point */
  double dF = 0, dR = 0;
  for (int k = 0; k < 2; k++) dF += b.car->v.o.fz[k] - a.car->v.o.fz[k];
  for (int k = 2; k < 4; k++) dR += b.car->v.o.fz[k] - a.car->v.o.fz[k];
  double xf = (b.car->v.o.P0[0][0] + b.car->v.o.P0[1][0]) / 2;
  double xr = (b.car->v.o.P0[2][0] + b.car->v.o.P0[3][0]) / 2;
  double xc = t->carHitchT[0];
  /* moments about the front contact line: dR (xr - xf) = -Fz (xc - xf) + z Fx terms */
  double dRexp = Fz * (xf - xc) / (xf - xr);
  if (verbose()) printf("    car: front %+.2f N, rear %+.2f N (lever rule %+.2f N)\n", dF, dR, dRexp);
  ENSURE_NEAR(dF + dR, Fz, 0.005 * Fz);
  ENSURE_NEAR(dR, dRexp, 0.02 * Fz);
  ENSURE(dF < 0);                                    /* the hitch behind the rear axle lifts the front */
  trigFree(&a);
  trigFree(&b);
}

/* ------------------------------------------------------- steady slow circle */

static double wrapPi(double x) {
  while (x > M_PI) x -= 2 * M_PI;
  while (x < -M_PI) x += 2 * M_PI;
  return x;
}

/* hold the car's speed with the front wheels' drive torque and its steering wheel at sw */
static int drive(TRig* r, double vt, double sw, double T, double brake) {
  cmCar* c = r->car;
  double ang = 0, br = 0;
  c->dmSteerAng = &ang;
  c->dmBrake = &br;
  int n = (int)(T / 0.001), rc = 0;
  for (int i = 0; i < n && rc == 0; i++) {
    double t = i * 0.001;
    ang = sw * (t < 1.0 ? t : 1.0);
    br = brake;
    double trq = brake > 0 ? 0 : 400.0 * (vt - c->vx);
    c->v.in.Tdrive[CM_FL] = c->v.in.Tdrive[CM_FR] = trq;
    if (cm_simStep(r->sim) != CM_SIM_RUNNING) rc = -1;
  }
  c->dmSteerAng = NULL;
  c->dmBrake = NULL;
  return rc;
}

/* In a slow turn every axle rolls without side slip: the car turns about its instant
 * centre O (from its own velocity and yaw rate), the trailer's axle moves at right angles
 * to O-A. With the hitch H at Rh = |O H| and the drawbar length l (H to the axle A), the
 * triangle O A H has its right angle at A: the trailer axis A->H makes the angle
 * acos(l / Rh) with H->O. The buckling angle is its heading minus the car's. */
static void tCircle(void) {
  TRig r;
  ENSURE(trig(&r, 0, 2.0, NULL) == 0);
  ENSURE(drive(&r, 2.0, 3.0, 40.0, 0) == 0);
  cmCar* c = r.car;
  cmTrailer* t = r.t;
  double Rc[3][3];
  cm_quatToMat(c->v.s.quat, Rc);
  double V[3];
  for (int i = 0; i < 3; i++) V[i] = Rc[i][0] * c->v.s.u[0] + Rc[i][1] * c->v.s.u[1] + Rc[i][2] * c->v.s.u[2];
  double w = c->v.s.u[5];                          /* small roll and pitch: yaw rate about z */
  double O[2] = {c->v.s.r[0] - V[1] / w, c->v.s.r[1] + V[0] / w};
  /* the car's velocity at its origin is not the rear axle's: the instant centre takes it */
  double H[2] = {t->carHitchT[0], t->carHitchT[1]};
  double A[2] = {(t->v.o.wc0[0][0] + t->v.o.wc0[1][0]) / 2, (t->v.o.wc0[0][1] + t->v.o.wc0[1][1]) / 2};
  double l = hypot(A[0] - H[0], A[1] - H[1]);
  double HO[2] = {O[0] - H[0], O[1] - H[1]};
  double Rh = hypot(HO[0], HO[1]);
  double gam = acos(l / Rh), phi = atan2(HO[1], HO[0]);
  double dirA = phi + (w > 0 ? gam : -gam);        /* from H to the axle */
  double psiT = dirA + M_PI;                        /* trailer heading: from the axle to H */
  double psiC = atan2(Rc[1][0], Rc[0][0]);
  double expect = wrapPi(psiT - psiC);
  /* the textbook form with the car's rear axle on radius R: atan(lo/R) + asin(l/Rh) */
  double xr = (c->v.o.wc0[2][0] + c->v.o.wc0[3][0]) / 2, yr = (c->v.o.wc0[2][1] + c->v.o.wc0[3][1]) / 2;
  double Rr = hypot(O[0] - xr, O[1] - yr), lo = hypot(H[0] - xr, H[1] - yr);
  double book = -(atan(lo / Rr) + asin(l / hypot(Rr, lo)));
  if (verbose())
    printf("\n    R %.2f m, drawbar %.3f m, buckling %.4f rad, kinematic %.4f rad, textbook %.4f rad, "
           "ay %.2f\n", Rr, l, t->dyaw, expect, book, c->ay);
  ENSURE(fabs(expect) > 0.1);
  ENSURE_NEAR(t->dyaw, expect, 0.02 * fabs(expect));
  ENSURE_NEAR(t->dyaw, book, 0.03 * fabs(book));
  ENSURE(fabs(t->dyawrate) < 1e-3);                 /* steady */
  trigFree(&r);
}

/* Trapez: the four-bar sets where the trailer sits for a relative yaw phi. In the car's
 * frame (plan view) the car's joints are A = H_c + (ab/2, +-b1/2), the trailer's
 * B = H_t + (-ab/2, +-b2/2) in its own frame; for each phi the trailer's position p solves
 * |A - p - Rot(phi) B| = L for both bars (Newton here, 2 x 2). In the slow steady turn the
 * trailer's axle rolls without side slip: (axle - O) . trailer axis = 0, solved for phi by
 * the secant method. That phi against the simulated buckling angle. */
static void trapezPose(const double Hc[2], const double Ht[2], double ab, double b1, double b2, double phi,
                       double p[2]) {
  double L = hypot(ab, 0.5 * (b2 - b1)), c = cos(phi), s = sin(phi);
  double A[2][2], B[2][2];
  for (int i = 0; i < 2; i++) {
    double sg = i ? -1 : 1;
    A[i][0] = Hc[0] + 0.5 * ab;
    A[i][1] = Hc[1] + sg * 0.5 * b1;
    double bx = Ht[0] - 0.5 * ab, by = Ht[1] + sg * 0.5 * b2;
    B[i][0] = c * bx - s * by;
    B[i][1] = s * bx + c * by;
  }
  p[0] = Hc[0] - (c * Ht[0] - s * Ht[1]);
  p[1] = Hc[1] - (s * Ht[0] + c * Ht[1]);
  for (int it = 0; it < 50; it++) {
    double g[2], J[2][2];
    for (int i = 0; i < 2; i++) {
      double dx = A[i][0] - p[0] - B[i][0], dy = A[i][1] - p[1] - B[i][1];
      g[i] = dx * dx + dy * dy - L * L;
      J[i][0] = -2 * dx;
      J[i][1] = -2 * dy;
    }
    double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    p[0] -= (J[1][1] * g[0] - J[0][1] * g[1]) / det;
    p[1] -= (-J[1][0] * g[0] + J[0][0] * g[1]) / det;
  }
}

static void tCircleTrapez(void) {
  TRig r;
  const char* const lset[] = {"Hitch.Kind", "Trapez", "Hitch.Trapez.ab", "0.25", "Hitch.Trapez.b1", "0.15",
                              "Hitch.Trapez.b2", "0.35", NULL};
  ENSURE(trig(&r, 0, 2.0, lset) == 0);
  ENSURE(drive(&r, 2.0, 3.0, 40.0, 0) == 0);
  cmCar* c = r.car;
  cmTrailer* t = r.t;
  double Rc[3][3];
  cm_quatToMat(c->v.s.quat, Rc);
  double psi = atan2(Rc[1][0], Rc[0][0]), V[2];
  for (int i = 0; i < 2; i++) V[i] = Rc[i][0] * c->v.s.u[0] + Rc[i][1] * c->v.s.u[1] + Rc[i][2] * c->v.s.u[2];
  double w = c->v.s.u[5];
  double O0[2] = {-V[1] / w, V[0] / w};              /* instant centre relative to the car, Fr0 axes */
  double O[2] = {cos(psi) * O0[0] + sin(psi) * O0[1], -sin(psi) * O0[0] + cos(psi) * O0[1]};
  double Hc[2] = {t->carHitch[0], t->carHitch[1]}, Ht[2] = {t->hitchPos[0], t->hitchPos[1]};
  double xa = t->v.p.wheel[0].pos0[0] + 0.5 * (t->v.o.kc[0].t[0] + t->v.o.kc[1].t[0]);
  double phi[2] = {t->dyaw, t->dyaw * 1.05}, g[2];
  for (int it = 0; it < 30; it++) {
    for (int j = 0; j < 2; j++) {
      double p[2];
      trapezPose(Hc, Ht, 0.25, 0.15, 0.35, phi[j], p);
      double u[2] = {cos(phi[j]), sin(phi[j])};
      double A[2] = {p[0] + u[0] * xa, p[1] + u[1] * xa};
      g[j] = (A[0] - O[0]) * u[0] + (A[1] - O[1]) * u[1];
    }
    if (fabs(g[1] - g[0]) < 1e-15) break;
    double nx = phi[1] - g[1] * (phi[1] - phi[0]) / (g[1] - g[0]);
    phi[0] = phi[1];
    phi[1] = nx;
  }
  if (verbose())
    printf("\n    Trapez: buckling %.4f rad, four-bar kinematics %.4f rad (ball at this radius: see "
           "steady_circle_buckling)\n", t->dyaw, phi[1]);
  ENSURE(fabs(phi[1]) > 0.1);
  ENSURE_NEAR(t->dyaw, phi[1], 0.02 * fabs(phi[1]));
  trigFree(&r);
}

/* ---------------------------------------------------------- overrun brake */

/* braking from 70 km/h: the trailer pushes on the hitch; the overrun brake force follows
 * ratio (F - Fmin) through the first-order delay. The test runs its own copy of that
 * filter on the push force it reads each step, and checks the steady ratio once the
 * delay has passed; the buckling angle stays small (no jack-knife). */
static void tOverrun(void) {
  TRig r;
  ENSURE(trig(&r, 0, 20.0, NULL) == 0);
  cmCar* c = r.car;
  cmTrailer* t = r.t;
  double ratio = t->brk.ratio, fmin = t->brk.fmin, tau = t->brk.delay;
  ENSURE(t->brk.kind == CM_TRBRAKE_OVERRUN && ratio > 0 && tau > 0);
  double br = 0.35, ang = 0, mine = 0, maxBuck = 0, maxErr = 0, maxPush = 0, maxDist = 0;
  c->dmSteerAng = &ang;
  c->dmBrake = &br;
  int n = 3000, ok = 1;
  double steadyErr = 0, steadyRef = 0;
  for (int i = 0; i < n && ok; i++) {
    if (cm_simStep(r.sim) != CM_SIM_RUNNING) ok = 0;
    double fpush = t->fpush;                        /* the push force this step used */
    double target = fpush > fmin ? ratio * (fpush - fmin) : 0;
    mine += (target - mine) * (1 - exp(-0.001 / tau));
    maxErr = fmax(maxErr, fabs(t->fbrake - mine));
    maxBuck = fmax(maxBuck, fabs(t->dyaw));
    maxPush = fmax(maxPush, fpush);
    maxDist = fmax(maxDist, t->dist);
    if (i == n - 1) {
      steadyErr = t->fbrake - target;
      steadyRef = target;
    }
  }
  c->dmSteerAng = NULL;
  c->dmBrake = NULL;
  ENSURE(ok);
  double sumFx = t->v.o.tout[0].F[0] + t->v.o.tout[1].F[0];
  if (verbose())
    printf("\n    push %.1f N (max %.1f), brake %.1f N, ratio(F-Fmin) %.1f N, filter diff %.3g N, "
           "tire Fx %.1f N, car ax %.2f, buckling max %.4f rad\n",
           t->fpush, maxPush, t->fbrake, steadyRef, maxErr, sumFx, c->ax, maxBuck);
  ENSURE(maxPush > fmin + 100);                     /* the device was pushed */
  ENSURE(steadyRef > 100);
  ENSURE_NEAR(maxErr, 0, 1e-6 * steadyRef);          /* ratio (F - Fmin) through the delay */
  ENSURE_NEAR(steadyErr, 0, 0.02 * steadyRef);       /* after the delay: the ratio itself */
  ENSURE_NEAR(-sumFx, t->fbrake, 0.1 * t->fbrake);   /* the tires deliver it */
  ENSURE(maxBuck < 0.5 * M_PI / 180);               /* no jack-knife */
  ENSURE(maxDist < 0.003);                          /* the hitch travel stays at mm */
  if (verbose()) printf("    hitch travel max %.3f mm\n", maxDist * 1e3);
  trigFree(&r);
}

/* Overrun1: the device presses the pads with ratio (F - Fmin); a rolling wheel brakes
 * with the sliding friction myG of that force at its radius */
static void tOverrun1(void) {
  TRig r;
  const char* const lset[] = {"Brake.Kind", "Overrun1", "Brake.Fric.myH", "0.55", "Brake.Fric.myG", "0.45",
                              "Brake.Delay", "0.1", NULL};
  ENSURE(trig(&r, 0, 20.0, lset) == 0);
  cmTrailer* t = r.t;
  ENSURE(t->brk.kind == CM_TRBRAKE_OVERRUN1);
  ENSURE(drive(&r, 0, 0, 2.0, 0.35) == 0);
  double R0 = t->v.p.wheel[0].R0;
  ENSURE(t->v.s.om[0] > 10);                        /* still rolling */
  ENSURE(t->fbrake > 100);
  ENSURE_NEAR(t->v.in.Tbrake[0], 0.45 * t->fbrake / 2 * R0, 1e-9 * t->v.in.Tbrake[0]);
  ENSURE_NEAR(t->v.in.Tbrake[1], t->v.in.Tbrake[0], 1e-12);
  trigFree(&r);
}

/* ----------------------------------------------------------------- snaking */

/* a short steering pulse, then straight: the buckling angle's peaks in the first and the
 * last 3 s. Ratio > 1: the oscillation grows */
static int snake(double comx, double v, const char* const* extra, double* growth) {
  TRig r;
  char pos[64];
  snprintf(pos, sizeof pos, "%g 0 0.95", comx);
  const char* lset[24] = {"Body.pos", pos, "BucklingAngle_max", "0", NULL};
  for (int i = 4; extra && *extra && i < 22; i += 2, extra += 2) {
    lset[i] = extra[0];
    lset[i + 1] = extra[1];
    lset[i + 2] = NULL;
  }
  if (trig(&r, 0, v, lset) < 0) return -1;
  cmCar* c = r.car;
  cmTrailer* t = r.t;
  double ang = 0;
  c->dmSteerAng = &ang;
  int n = 14000;
  double early = 0, late = 0;
  int rc = 0;
  for (int i = 0; i < n && rc == 0; i++) {
    double tm = i * 0.001;
    ang = (tm > 0.5 && tm < 0.8) ? 0.5 : 0.0;
    c->v.in.Tdrive[CM_FL] = c->v.in.Tdrive[CM_FR] = 400.0 * (v - c->vx);
    if (cm_simStep(r.sim) != CM_SIM_RUNNING) rc = -1;
    double a = fabs(t->dyaw);
    if (tm > 2 && tm < 5) early = fmax(early, a);
    if (tm > 11) late = fmax(late, a);
    if (a > 0.5) break;                             /* jack-knifed: clearly unstable */
  }
  c->dmSteerAng = NULL;
  if (fabs(t->dyaw) > 0.5) late = fabs(t->dyaw);
  *growth = early > 0 ? late / early : 0;
  trigFree(&r);
  return rc;
}

static void tSnaking(void) {
  static const double V[2] = {12.0, 25.0};
  double g[2][2];                                   /* [com ahead / behind][speed] */
  for (int s = 0; s < 2; s++) {
    ENSURE(snake(-3.40, V[s], NULL, &g[0][s]) == 0);
    ENSURE(snake(-3.85, V[s], NULL, &g[1][s]) == 0);
  }
  if (verbose())
    printf("\n    growth ahead: %.3g at %g m/s, %.3g at %g m/s; behind: %.3g, %.3g\n", g[0][0], V[0],
           g[0][1], V[1], g[1][0], g[1][1]);
  ENSURE(g[0][0] < 0.5 && g[0][1] < 0.5);           /* ahead of the axle: damped at both */
  ENSURE(g[1][0] < 0.5);                            /* behind: still damped when slow */
  ENSURE(g[1][1] > 2.0);                            /* and unstable when fast */
}

/* the stabilizing hitches damp the same unstable trailer at the same speed: BallDamp
 * (buckling-rate damping) and BallFric (friction on the ball) */
static void tStabilizers(void) {
  const char* const damp[] = {"Hitch.Kind", "BallDamp", "Hitch.DampKonst", "3000", NULL};
  const char* const fric[] = {"Hitch.Kind", "BallFric", "Hitch.Fric.myH", "0.4", "Hitch.Fric.myG", "0.3",
                              "Hitch.Fric.FNorm", "40000", NULL};
  const char* const trap[] = {"Hitch.Kind", "Trapez", "Hitch.Trapez.ab", "0.25", "Hitch.Trapez.b1", "0.15",
                              "Hitch.Trapez.b2", "0.35", NULL};
  double gd, gf, g0, gt;
  ENSURE(snake(-3.85, 25.0, NULL, &g0) == 0);
  ENSURE(snake(-3.85, 25.0, damp, &gd) == 0);
  ENSURE(snake(-3.85, 25.0, fric, &gf) == 0);
  ENSURE(snake(-3.40, 25.0, trap, &gt) == 0);    /* the caravan as it is: stays stable */
  if (verbose())
    printf("\n    growth at 25 m/s, CoM behind: ball %.3g, BallDamp %.3g, BallFric %.3g; CoM ahead: "
           "Trapez %.3g\n", g0, gd, gf, gt);
  ENSURE(g0 > 2.0);
  ENSURE(gd < 1.0);
  ENSURE(gf < 1.0);
  ENSURE(gt < 0.5);
}

/* the torques of the hitch kinds, by hand: BallDamp -k dw; BallFric sticks below myH FNorm r
 * (a quarter of the relative rate per step) and slides with myG FNorm r above */
static void tHitchTorque(void) {
  cmHitchPrm h;
  memset(&h, 0, sizeof h);
  h.c = 1e6;
  h.k = 1e3;
  double dp[3] = {0.001, -0.002, 0.0005}, dv[3] = {0.1, 0, -0.2}, dw[3] = {0.01, 0.02, 0.5}, F[3], T[3];
  int stick = -1;
  h.kind = CM_HITCH_BALL;
  cm_hitchForce(&h, dp, dv, dw, 0.001, F, T, &stick);
  ENSURE_NEAR(F[0], 1e6 * 0.001 + 1e3 * 0.1, 1e-9);
  ENSURE_NEAR(F[2], 1e6 * 0.0005 - 1e3 * 0.2, 1e-9);
  ENSURE(T[0] == 0 && T[1] == 0 && T[2] == 0);
  h.kind = CM_HITCH_BALLDAMP;
  h.dampKonst = 50;
  cm_hitchForce(&h, dp, dv, dw, 0.001, F, T, &stick);
  ENSURE_NEAR(T[1], -50 * 0.02, 1e-12);
  ENSURE_NEAR(T[2], -50 * 0.5, 1e-12);
  h.kind = CM_HITCH_BALLFRIC;
  h.myH = 0.4;
  h.myG = 0.3;
  h.fNorm = 2000;
  h.adjust = 1;
  h.Izz = 3000;
  h.IzzCar = 3000;
  cm_hitchForce(&h, dp, dv, dw, 0.001, F, T, &stick);  /* 0.25 * 1500 * 0.5 / 0.001 >> 20 Nm */
  ENSURE(stick == 0);
  ENSURE_NEAR(T[2], -0.3 * 2000 * 0.025, 1e-12);
  double slow[3] = {0, 0, 1e-5};
  cm_hitchForce(&h, dp, dv, slow, 0.001, F, T, &stick);
  ENSURE(stick == 1);
  ENSURE_NEAR(T[2], -0.25 * 1500 * 1e-5 / 0.001, 1e-12);
}

/* kinematics 11.5: the crank wheel centre stays at lCrank from the pivot, q0 is its
 * height for small travel; the derivatives match central differences; a semi-trailing
 * arm (axis not parallel to y) changes the camber, the sleeve only moves up */
static void tKinematics(void) {
  double wc[3] = {-3.6, 0.95, 0.3}, p1[3] = {-3.3, 0.95, 0.3}, p2[3] = {-3.3, 1.95, 0.3};
  cmTrKin k;
  char err[200];
  ENSURE(cm_trKinInit(&k, CM_TRSUSP_CRANK, wc, p1, p2, 0, 0, err, sizeof err) == 0);
  cmKcOut o, a, b;
  for (double q = -0.08; q <= 0.081; q += 0.04) {
    cm_trKinEval(&k, q, &o);
    double d[3] = {wc[0] + o.t[0] - p1[0], wc[1] + o.t[1] - p1[1], wc[2] + o.t[2] - p1[2]};
    ENSURE_NEAR(hypot(d[0], d[2]), 0.3, 1e-12);
    ENSURE_NEAR(o.t[2], 0.3 * sin(q / 0.3), 1e-12);  /* q0 = lCrank * arm angle */
    ENSURE_NEAR(o.t[1], 0, 1e-12);
    ENSURE_NEAR(o.l[CM_KC_LSPRING], -o.t[2], 0);
    double h = 1e-6;
    cm_trKinEval(&k, q + h, &a);
    cm_trKinEval(&k, q - h, &b);
    for (int i = 0; i < 3; i++) {
      ENSURE_NEAR(o.dt[0][i], (a.t[i] - b.t[i]) / (2 * h), 1e-6);
      ENSURE_NEAR(o.dr[0][i], (a.r[i] - b.r[i]) / (2 * h), 1e-6);
    }
  }
  /* semi-trailing arm: the axis swept 20 deg in the plan view */
  double s1[3] = {-3.3, 0.45, 0.3}, s2[3] = {-3.3 - 0.5 * tan(20 * M_PI / 180), 0.95, 0.3};
  ENSURE(cm_trKinInit(&k, CM_TRSUSP_STA, wc, s1, s2, 0.01, -0.002, err, sizeof err) == 0);
  cm_trKinEval(&k, 0, &o);
  ENSURE_NEAR(o.r[0], 0.01, 1e-12);                 /* the design camber and toe */
  ENSURE_NEAR(o.r[2], -0.002, 1e-12);
  ENSURE_NEAR(o.dt[0][2], 1, 1e-12);
  cm_trKinEval(&k, 0.05, &a);
  ENSURE(fabs(a.r[0] - 0.01) > 1e-3);               /* camber changes with travel */
  double h = 1e-6;
  cm_trKinEval(&k, 0.05 + h, &b);
  cm_trKinEval(&k, 0.05 - h, &o);
  for (int i = 0; i < 3; i++) {
    cmKcOut m;
    cm_trKinEval(&k, 0.05, &m);
    ENSURE_NEAR(m.dt[0][i], (b.t[i] - o.t[i]) / (2 * h), 1e-6);
    ENSURE_NEAR(m.dr[0][i], (b.r[i] - o.r[i]) / (2 * h), 1e-6);
  }
  ENSURE(cm_trKinInit(&k, CM_TRSUSP_SLEEVE, wc, NULL, NULL, 0, 0, err, sizeof err) == 0);
  cm_trKinEval(&k, 0.03, &o);
  ENSURE(o.t[0] == 0 && o.t[1] == 0 && o.t[2] == 0.03 && o.r[0] == 0 && o.r[2] == 0);
  /* an axis through the wheel centre gives no travel: an error */
  double q1[3] = {-3.6, 0.0, 0.3}, q2[3] = {-3.6, 1.0, 0.3};
  ENSURE(cm_trKinInit(&k, CM_TRSUSP_STA, wc, q1, q2, 0, 0, err, sizeof err) < 0);
}

/* the y-axis crank's short path (cmTrKin.yCrank) gives the values of the general Rodrigues
 * branch, which the same kinematics takes with the flag cleared: equal to the last bit
 * (== : a zero may differ in sign) for both directions of the axis and travels up to
 * +-0.25 m; design camber or an axis off y (STA) never take it */
static void tKinYCrank(void) {
  double wc[3] = {-3.6, 0.95, 0.3};
  /* pivot ahead (e = +y as given); behind and below (given +y, turned to -y: e0 = e2 = -0);
   * ahead, given -y (turned to +y) */
  double axes[3][2][3] = {{{-3.3, 0.95, 0.3}, {-3.3, 1.95, 0.3}},
                          {{-3.9, 0.95, 0.25}, {-3.9, 1.95, 0.25}},
                          {{-3.3, 1.95, 0.3}, {-3.3, 0.95, 0.3}}};
  char err[200];
  for (int a = 0; a < 3; a++) {
    cmTrKin k, g;
    ENSURE(cm_trKinInit(&k, CM_TRSUSP_CRANK, wc, axes[a][0], axes[a][1], 0, 0, err, sizeof err) == 0);
    ENSURE(k.yCrank == 1);
    g = k;
    g.yCrank = 0;
    for (double q = -0.25; q <= 0.2501; q += 0.0137) {
      cmKcOut o, r;
      memset(&o, 0x7f, sizeof o);          /* every field must be written */
      cm_trKinEval(&k, q, &o);
      cm_trKinEval(&g, q, &r);
      const double* x = &o.t[0];
      const double* y = &r.t[0];
      for (size_t i = 0; i < sizeof o / sizeof(double); i++) ENSURE(x[i] == y[i]);
    }
  }
  cmTrKin k;
  ENSURE(cm_trKinInit(&k, CM_TRSUSP_CRANK, wc, axes[0][0], axes[0][1], 0.01, 0, err, sizeof err) == 0);
  ENSURE(k.yCrank == 0);
  double s1[3] = {-3.3, 0.45, 0.3}, s2[3] = {-3.4, 0.95, 0.3};
  ENSURE(cm_trKinInit(&k, CM_TRSUSP_STA, wc, s1, s2, 0, 0, err, sizeof err) == 0);
  ENSURE(k.yCrank == 0);
}

/* the y-cranks in lanes (cm_trKinEvalYN) give cm_trKinEvalY's bits, field by field, for
 * two and four wheels of different levers and axis directions: travels within +-0.05 m and
 * +-0.3 m (both atan polynomials; the table range beyond 1/4 and |th| > pi/4 taken by the
 * scalar code),
 * the boundaries of the polynomials, zero and -0 (libm's atan2), and pairs mixing them */
static void tKinYLanes(void) {
  double wc[4][3] = {{-3.6, 0.95, 0.3}, {-3.6, -0.95, 0.3}, {-4.4, 0.95, 0.28}, {-4.4, -0.95, 0.28}};
  double piv[4][3] = {{-3.3, 0.95, 0.3}, {-3.9, -0.95, 0.25}, {-4.1, 0.95, 0.3}, {-4.0, -0.95, 0.35}};
  cmTrKin k[4];
  char err[200];
  for (int w = 0; w < 4; w++) {
    double p2[3] = {piv[w][0], piv[w][1] + (w == 3 ? -1.0 : 1.0), piv[w][2]};
    ENSURE(cm_trKinInit(&k[w], CM_TRSUSP_CRANK, wc[w], piv[w], p2, 0, 0, err, sizeof err) == 0);
    ENSURE(k[w].yCrank == 1);
  }
  double special[] = {0.0, -0.0, 1e-300, -1e-12, 0.3 * 0x1p-6, -0.3 * 0x1p-6, 0.3 * 0.25, 0.3 * 0.2499,
                      0.3 * 0.7853981633974483, 0.31, -0.29, 0.004, -0.0047, 0.0046875};
  int ns = (int)(sizeof special / sizeof special[0]), nfast = 0;
  for (int n = 2; n <= 4; n += 2)
    for (int i = 0; i < 400 + ns * ns; i++) {
      double q[4];
      for (int l = 0; l < 4; l++) {
        int j = i - 400;
        q[l] = j >= 0 ? special[(l & 1 ? j / ns : j % ns)] * (l < 2 ? 1 : 1.3)
                      : (i % 4 ? 0.05 : 0.3) * (-1 + 2 * ((i * 37 + l * 101) % 400) / 400.0) + 1e-4 * l;
      }
      cmTrKinLanes L;
      cm_trKinLanesInit(&L, k, n);
      cmKcOut a[4], b[4];
      memset(a, 0x5a, sizeof a);
      memcpy(b, a, sizeof b);
      cm_trKinEvalYN(&L, k, q, a);
      for (int l = 0; l < n; l++) cm_trKinEvalY(&k[l], q[l], &b[l]);
      ENSURE(memcmp(a, b, sizeof a) == 0);
      nfast += fabs(q[0] / k[0].rho) < 0.2 && fabs(q[1] / k[1].rho) < 0.2 && q[0] != 0 && q[1] != 0;
    }
  ENSURE(nfast > 100);                /* the lanes' own path is taken */
}

/* the short hooks of a y-crank trailer without compliance (hookKinY, hookSuspY: fields
 * that do not change written once, lengths from tz) against the general ones, which the same
 * trailer takes with the compliance switched on and every compliance zero (it adds zeros):
 * the two pairs run a steered, braked stretch to the same bits, with and without a
 * stabilizer (the short hook leaves a zero rate out) */
static void tFastHooks(void) {
  for (int st = 0; st < 2; st++) {
    const char* const fast[] = {"SuspF.cSt", st ? "20000" : "0", NULL};
    const char* const gen[] = {"SuspF.cSt", st ? "20000" : "0", "Susp.ElastoActive", "1", NULL};
    TRig a, b;
    ENSURE(trig(&a, 0, 12, fast) == 0);
    ENSURE(trig(&b, 0, 12, gen) == 0);
    ENSURE(a.t->v.h.kin != b.t->v.h.kin && a.t->v.h.susp != b.t->v.h.susp);
    ENSURE(drive(&a, 12, 1.5, 1.0, 0) == 0 && drive(&b, 12, 1.5, 1.0, 0) == 0);
    ENSURE(drive(&a, 12, 0, 0.5, 0.3) == 0 && drive(&b, 12, 0, 0.5, 0.3) == 0);
    ENSURE(fabs(a.t->v.s.q0[0] - a.t->v.s.q0[1]) > 1e-4);     /* rolled: the stabilizer works */
    ENSURE(memcmp(&a.t->v.s, &b.t->v.s, sizeof a.t->v.s) == 0);
    ENSURE(memcmp(a.t->v.o.udot, b.t->v.o.udot, sizeof a.t->v.o.udot) == 0);
    for (int k = 0; k < 2; k++) {
      const cmKcOut *x = &a.t->v.o.kc[k], *y = &b.t->v.o.kc[k];
      ENSURE(memcmp(x->t, y->t, sizeof x->t) == 0 && memcmp(x->r, y->r, sizeof x->r) == 0);
      ENSURE(memcmp(x->dt, y->dt, sizeof x->dt) == 0 && memcmp(x->dr, y->dr, sizeof x->dr) == 0);
      ENSURE(a.t->v.o.Qsusp[k] == b.t->v.o.Qsusp[k]);
    }
    trigFree(&a);
    trigFree(&b);
  }
}

/* the hitch reuses the rotation matrix of the last outputs only while the quaternion is the
 * one it was computed from: after a step, the trailer turned by 0.02 rad about its vertical
 * (as a restored snapshot would), the next step's coupling point Tr.Hitch.t is r + R(q) p
 * of the new quaternion, R written out here from the quaternion formula (a matrix kept
 * from the start, the mutation tried, puts it 3 mm aside) */
static void tHitchRotation(void) {
  TRig r;
  ENSURE(trig(&r, 0, 0, NULL) == 0);
  cmTrailer* t = r.t;
  char err[200];
  ENSURE(cm_trailerStep(t, 0.001, err, sizeof err) == 0);
  double* q = t->v.s.quat;
  double h = 0.01, qz[4] = {cos(h), 0, 0, sin(h)}, n[4];   /* n = qz * q (turn in Fr0) */
  n[0] = qz[0] * q[0] - qz[3] * q[3];
  n[1] = qz[0] * q[1] - qz[3] * q[2];
  n[2] = qz[0] * q[2] + qz[3] * q[1];
  n[3] = qz[0] * q[3] + qz[3] * q[0];
  memcpy(q, n, sizeof n);
  double w = n[0], x = n[1], y = n[2], z = n[3];
  double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                    {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                    {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  double rr[3];
  memcpy(rr, t->v.s.r, sizeof rr);
  ENSURE(cm_trailerStep(t, 0.001, err, sizeof err) == 0);
  for (int i = 0; i < 3; i++) {
    double p = rr[i] + R[i][0] * t->hitchPos[0] + R[i][1] * t->hitchPos[1] + R[i][2] * t->hitchPos[2];
    ENSURE_NEAR(t->hitchT[i], p, 1e-12);
  }
  trigFree(&r);
}

/* compliance (11.5.9): at rest the carrier is displaced by the compliance vectors times
 * the wheel load in Fr2 - here only Fz (the tire's vertical load, Fr2 z at zero camber) */
static void tCompliance(void) {
  TRig r;
  const char* const lset[] = {"Susp.ElastoActive", "1", "Elasto.FrontLeft.ty", "0 0 1e-6 0 0 0",
                              "Elasto.FrontLeft.rx", "0 0 2e-6 0 0 0", "Elasto.FrontRight.rz", "0 0 -3e-6 0 0 0",
                              NULL};
  ENSURE(trig(&r, 0, 0, lset) == 0);
  cmTrailer* t = r.t;
  double fl = t->v.o.fz[0], fr = t->v.o.fz[1];
  if (verbose())
    printf("\n    FL ty %.4g m (1e-6 Fz = %.4g), rx %.4g rad (%.4g); FR rz %.4g rad (%.4g)\n", t->v.o.kc[0].t[1],
           1e-6 * fl, t->v.o.kc[0].r[0], 2e-6 * fl, t->v.o.kc[1].r[2], -3e-6 * fr);
  ENSURE(fl > 3000 && fr > 3000);
  ENSURE_NEAR(t->v.o.kc[0].t[1], 1e-6 * fl, 0.01 * 1e-6 * fl);
  ENSURE_NEAR(t->v.o.kc[0].r[0], 2e-6 * fl, 0.01 * 2e-6 * fl);
  ENSURE_NEAR(t->v.o.kc[1].r[2], -3e-6 * fr, 0.01 * 3e-6 * fr);
  ENSURE_NEAR(t->v.o.kc[1].t[1], 0, 1e-12);               /* FR has no ty compliance */
  trigFree(&r);
}

/* a twin-axle trailer at rest: its statics are indeterminate (springs decide the shares),
 * but the forces and the moments balance: sum Fz + hitch Fz = total weight, and about the
 * hitch sum x_i Fz_i = sum m_i g x_i (x along Fr0 from the coupling point) */
static const char* const TWIN[] = {
    "nAxle", "2", "WheelCarrier.fl.pos", "-3.20 0.95 0.30", "WheelCarrier.fr.pos", "-3.20 -0.95 0.30",
    "WheelCarrier.rl.mass", "20", "WheelCarrier.rl.pos", "-4.00 0.95 0.30",
    "WheelCarrier.rr.mass", "20", "WheelCarrier.rr.pos", "-4.00 -0.95 0.30",
    "Wheel.rl.mass", "15", "Wheel.rl.I", "0.5 0.8 0.5", "Wheel.rr.mass", "15", "Wheel.rr.I", "0.5 0.8 0.5",
    "Tire.2", "DemoTire_MF52", "Tire.3", "DemoTire_MF52", "SuspR.c", "50000", "SuspR.kPush", "3000",
    "SuspR.kPull", "5000", "Susp.Kind", "Sleeve", NULL};

static void tTwinAxle(void) {
  TRig r;
  ENSURE(trig(&r, 0, 0, TWIN) == 0);
  cmTrailer* t = r.t;
  cmVhcl* v = &t->v;
  ENSURE(v->p.nwheel == 4);
  double g = v->p.g, W = v->p.mass * g, Fz = t->v.in.extF[2], sum = Fz, R[3][3];
  cm_quatToMat(v->s.quat, R);
  double com0 = v->s.r[0] + R[0][0] * v->p.com[0] + R[0][1] * v->p.com[1] + R[0][2] * v->p.com[2];
  double xh = t->hitchT[0], zh = t->hitchT[2];
  double Mg = v->p.mass * g * (com0 - xh), Mt = 0;
  for (int k = 0; k < 4; k++) {
    W += v->p.wheel[k].mass * g;
    sum += v->o.fz[k];
    Mg += v->p.wheel[k].mass * g * (v->o.wc0[k][0] - xh);
    Mt += v->o.fz[k] * (v->o.P0[k][0] - xh) - t->v.o.tout[k].F[0] * (v->o.P0[k][2] - zh);
  }
  if (verbose())
    printf("\n    twin axle: hitch %.1f N, wheels %.1f %.1f %.1f %.1f N, sum %.1f N vs weight %.1f N; "
           "moments %.1f vs %.1f Nm\n", Fz, v->o.fz[0], v->o.fz[1], v->o.fz[2], v->o.fz[3], sum, W, Mt, Mg);
  ENSURE_NEAR(sum, W, 0.001 * W);
  ENSURE_NEAR(Mt, Mg, 0.005 * fabs(Mg));
  ENSURE(v->o.fz[2] > 1000 && v->o.fz[0] > 1000);
  /* and it runs: 3 s straight at 20 m/s, all four wheels rolling */
  trigFree(&r);
  ENSURE(trig(&r, 0, 20.0, TWIN) == 0);
  ENSURE(drive(&r, 20.0, 0, 3.0, 0) == 0);
  for (int k = 0; k < 4; k++) ENSURE_NEAR(r.t->w[k].spd * r.t->v.p.wheel[k].R0, 20.0, 0.5);
  ENSURE(fabs(r.t->dyaw) < 0.01);
  trigFree(&r);
}

/* RefPointInputSystem: the same trailer with every position written 0.5 m further
 * forward and the reference point there gives the same hitch load */
static void tRefPoint(void) {
  TRig a, b;
  const char* const shifted[] = {"RefPointInputSystem", "0.5 0 0.1", "Body.pos", "-2.90 0 1.05",
                                 "WheelCarrier.fl.pos", "-3.10 0.95 0.40", "WheelCarrier.fr.pos", "-3.10 -0.95 0.40",
                                 "Hitch.pos", "0.5 0 0.55", "Aero.pos", "-2.70 0 1.40", NULL};
  ENSURE(trig(&a, 0, 0, NULL) == 0);
  ENSURE(trig(&b, 0, 0, shifted) == 0);
  if (verbose()) printf("\n    hitch load %.6f N, shifted input %.6f N\n", a.t->v.in.extF[2], b.t->v.in.extF[2]);
  ENSURE_NEAR(b.t->v.in.extF[2], a.t->v.in.extF[2], 1e-6 * a.t->v.in.extF[2]);
  trigFree(&a);
  trigFree(&b);
}

/* a semi-trailing arm axle: the camber changes as the loaded wheel sinks in, and it runs */
static void tSemiTrailing(void) {
  TRig r;
  const char* const lset[] = {"Susp.Kind", "SemiTrailingArm", "SuspF.AxlePosL.1", "-3.10 0.35 0.30",
                              "SuspF.AxlePosL.2", "-3.30 0.95 0.30", "SuspF.AxlePosR.1", "-3.10 -0.35 0.30",
                              "SuspF.AxlePosR.2", "-3.30 -0.95 0.30", NULL};
  ENSURE(trig(&r, 0, 20.0, lset) == 0);
  ENSURE(drive(&r, 20.0, 0.3, 3.0, 0) == 0);
  cmTrailer* t = r.t;
  ENSURE(t->v.s.q0[0] != 0);
  /* an axis swept in the plan view tilts the wheel with its travel: for a small rotation
   * theta = q0 / rho about the unit axis e, rx = theta e_x, with rho = (e x d)_z the lever
   * of the wheel centre (d from the axis point); e from the two points, here by hand */
  double wc[2][3] = {{-3.6, 0.95, 0.3}, {-3.6, -0.95, 0.3}};
  double p1[2][3] = {{-3.10, 0.35, 0.3}, {-3.10, -0.35, 0.3}}, p2[2][3] = {{-3.30, 0.95, 0.3}, {-3.30, -0.95, 0.3}};
  for (int k = 0; k < 2; k++) {
    double e[3], d[3], n = 0;
    for (int i = 0; i < 3; i++) {
      e[i] = p2[k][i] - p1[k][i];
      d[i] = wc[k][i] - p1[k][i];
      n += e[i] * e[i];
    }
    for (int i = 0; i < 3; i++) e[i] /= sqrt(n);
    double rho = e[0] * d[1] - e[1] * d[0];
    if (rho < 0) { rho = -rho; e[0] = -e[0]; }
    double q0 = t->v.s.q0[k], rx = q0 / rho * e[0];
    if (verbose()) printf("%s    wheel %d: q0 %.4g m, rx %.4g rad, small-angle %.4g rad\n", k ? "" : "\n", k, q0,
                          t->v.o.kc[k].r[0], rx);
    ENSURE(fabs(q0) > 1e-3);
    ENSURE_NEAR(t->v.o.kc[k].r[0], rx, 0.05 * fabs(rx));
  }
  ENSURE(fabs(t->dyaw) < 0.2);
  trigFree(&r);
}

/* ------------------------------------------------------- static coupled start */

/* The coupled start is the static solution (docs/MODELS.md "Trailer", Start): at rest the
 * hitch carries what the moments about the trailer's contact line give, the trailer's
 * tires roll free (no horizontal hitch force), the car's axles carry its weight and the
 * hitch load by the moments about its rear contact line - all from the masses and the
 * settled positions, here by hand - and the damped steps after it are few. Nothing
 * accelerates at the start. */
static double axleX(const cmVhcl* v, int k0) { return 0.5 * (v->o.P0[k0][0] + v->o.P0[k0 + 1][0]); }

/* the sum of m g (x - x0) over the body and the wheels of a vehicle, Fr0 */
static double gravityMoment(const cmVhcl* v, int nw, double x0) {
  double R[3][3];
  cm_quatToMat(v->s.quat, R);
  double xc = v->s.r[0] + R[0][0] * v->p.com[0] + R[0][1] * v->p.com[1] + R[0][2] * v->p.com[2];
  double M = v->p.mass * v->p.g * (xc - x0);
  for (int k = 0; k < nw; k++) M += v->p.wheel[k].mass * v->p.g * (v->o.wc0[k][0] - x0);
  return M;
}

static void tStaticStart(void) {
  TRig r;
  ENSURE(trig(&r, 0, 0, NULL) == 0);
  cmTrailer* t = r.t;
  const cmVhcl* v = &t->v;
  const cmVhcl* cv = &r.car->v;
  double g = v->p.g;
  /* the trailer: moments about its contact line; its weight on hitch and wheels */
  double xP = axleX(v, 0), Wt = (v->p.mass + v->p.wheel[0].mass + v->p.wheel[1].mass) * g;
  double Fz = t->v.in.extF[2], Fzexp = gravityMoment(v, 2, xP) / (t->hitchT[0] - xP);
  double wexp = 0.5 * (Wt - Fzexp);
  /* the car: moments about its rear contact line with the hitch load at its hitch point */
  double xf = axleX(cv, CM_FL), xr = axleX(cv, CM_RL);
  double Wc = cv->p.mass * g;
  for (int k = 0; k < 4; k++) Wc += cv->p.wheel[k].mass * g;
  double front = cv->o.fz[CM_FL] + cv->o.fz[CM_FR], rear = cv->o.fz[CM_RL] + cv->o.fz[CM_RR];
  double fexp = (gravityMoment(cv, 4, xr) + Fzexp * (t->carHitchT[0] - xr)) / (xf - xr);
  double rexp = Wc + Fzexp - fexp;
  if (verbose())
    printf("\n    Newton %d iterations, %d damped steps; hitch %.3f N (moments %.3f N), Fx %.2g N, Fy %.2g N;"
           "\n    trailer wheels %.2f %.2f N (%.2f N); car axles %.2f %.2f N (moments %.2f %.2f N)\n",
           t->staticIter, t->settleSteps, Fz, Fzexp, t->v.in.extF[0], t->v.in.extF[1], v->o.fz[0], v->o.fz[1],
           wexp, front, rear, fexp, rexp);
  ENSURE(t->staticIter >= 0 && t->staticIter <= 40);  /* the static solution, not the fallback */
  ENSURE(t->settleSteps >= 1 && t->settleSteps <= 20);
  ENSURE(Fz > 100);
  ENSURE_NEAR(Fz, Fzexp, 0.005 * Fzexp);
  ENSURE(fabs(t->v.in.extF[0]) < 1.0 && fabs(t->v.in.extF[1]) < 1.0);
  for (int k = 0; k < 2; k++) ENSURE_NEAR(v->o.fz[k], wexp, 0.005 * wexp);
  ENSURE_NEAR(front, fexp, 0.005 * fexp);
  ENSURE_NEAR(rear, rexp, 0.005 * rexp);
  /* and it is at rest: no body or suspension accelerates (m/s^2, rad/s^2) */
  double acc = 0;
  for (int i = 0; i < CM_VHCL_NU; i++) acc = fmax(acc, fmax(fabs(v->o.udot[i]), fabs(cv->o.udot[i])));
  if (verbose()) printf("    largest acceleration at the start %.3g\n", acc);
  ENSURE(acc < 1e-3);
  trigFree(&r);
  /* the hitch kinds, the compliance and a tandem start the same way */
  const char* const trap[] = {"Hitch.Kind", "Trapez", "Hitch.Trapez.ab", "0.25", "Hitch.Trapez.b1", "0.15",
                              "Hitch.Trapez.b2", "0.35", NULL};
  const char* const fric[] = {"Hitch.Kind", "BallFric", "Hitch.Fric.myH", "0.4", "Hitch.Fric.myG", "0.3",
                              "Hitch.Fric.FNorm", "40000", NULL};
  const char* const elas[] = {"Susp.ElastoActive", "1", "Elasto.FrontLeft.rz", "0 1e-6 0 0 0 0",
                              "Elasto.FrontRight.rz", "0 1e-6 0 0 0 0", NULL};
  const char* const* sets[] = {trap, fric, elas, TWIN};
  for (int i = 0; i < 4; i++) {
    ENSURE(trig(&r, 0, 0, sets[i]) == 0);
    if (verbose()) printf("    variant %d: Newton %d, %d damped steps\n", i, r.t->staticIter, r.t->settleSteps);
    ENSURE(r.t->staticIter >= 0 && r.t->settleSteps <= 20);
    trigFree(&r);
  }
}

const cmtTest test_trailer[] = {
    {"kinematics", tKinematics},
    {"kin_ycrank_exact", tKinYCrank},
    {"fast_hooks_same", tFastHooks},
    {"kin_ycrank_lanes", tKinYLanes},
    {"hitch_torques", tHitchTorque},
    {"hitch_rotation_reuse", tHitchRotation},
    {"static_hitch_load", tStatic},
    {"steady_circle_buckling", tCircle},
    {"steady_circle_trapez", tCircleTrapez},
    {"overrun_brake", tOverrun},
    {"snaking", tSnaking},
    {"stabilizing_hitches", tStabilizers},
    {"overrun1_brake", tOverrun1},
    {"compliance", tCompliance},
    {"twin_axle", tTwinAxle},
    {"ref_point", tRefPoint},
    {"semi_trailing_arm", tSemiTrailing},
    {"static_coupled_start", tStaticStart},
    {NULL, NULL},
};
