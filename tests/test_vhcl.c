/* test_vhcl.c - the car's equations of motion against closed forms:
 * statics, quarter-car frequencies, energy conservation. Test-only hooks:
 * vertical kinematics tz = q0, linear springs and dampers, frictionless tires. */
#include <stdlib.h>

#include "vehicle/vhcl_eom.h"
#include "vehicle/vhcl_static.h"
#include "lib_car.h"
#include "test.h"

typedef struct TestCar {
  double ks[4], cs[4], pre[4];   /* spring rate, damping, preload compression [m] */
  int friction;                  /* 1: a simple linear tire, 0: frictionless */
  double Ckappa, Calpha;         /* linear tire stiffnesses [N], [N/rad] */
} TestCar;

static int kinVertical(void* ud, int k, double q0, double q1, const cmKcLoad* load, cmKcOut* o) {
  (void)ud;
  (void)k;
  (void)q1;
  (void)load;
  memset(o, 0, sizeof *o);
  o->t[2] = q0;                          /* compression lifts the wheel towards the body */
  o->dt[0][2] = 1;
  for (int i = 0; i < CM_KC_NLEN; i++) {
    o->l[i] = -q0;
    o->dl[0][i] = -1;
  }
  return 0;
}

static void suspLinear(void* ud, const cmKcOut kc[4], const double q0[4], const double qd0[4],
                       double Q[4]) {
  const TestCar* t = ud;
  (void)kc;
  for (int k = 0; k < 4; k++) Q[k] = -t->ks[k] * (q0[k] + t->pre[k]) - t->cs[k] * qd0[k];
}

static void tireOne(const TestCar* t, const cmTireIn* in, cmTireOut* out) {
  out->F[2] = in->fz;
  if (!t->friction) return;
  double vx = fabs(in->vP[0]) > 1 ? fabs(in->vP[0]) : 1;
  double slip = (in->omega * 0.3 - in->vP[0]) / vx;
  /* linear up to the friction limit mu Fz (each direction on its own: enough here) */
  double lim = in->mu * in->fz;
  out->F[0] = fmax(-lim, fmin(lim, t->Ckappa * slip));
  out->F[1] = fmax(-lim, fmin(lim, -t->Calpha * atan2(in->vP[1], vx)));
}

static void tireTest(void* ud, unsigned active, const cmTireIn in[4], cmTireOut out[4]) {
  for (int k = 0; k < 4; k++)
    if (active & 1u << k) tireOne(ud, &in[k], &out[k]);
}

static void setup(cmVhcl* c, TestCar* t, double mb, double xc, double mw, double ks, double kt) {
  memset(c, 0, sizeof *c);
  memset(t, 0, sizeof *t);
  c->p.mass = mb;
  c->p.com[0] = xc;
  c->p.com[2] = 0.55;
  c->p.I[0][0] = 450;
  c->p.I[1][1] = 1800;
  c->p.I[2][2] = 2000;
  c->p.g = 9.81;
  const double x[4] = {2.6, 2.6, 0, 0}, y[4] = {0.75, -0.75, 0.75, -0.75};
  for (int k = 0; k < 4; k++) {
    cmVhclWheelPrm* w = &c->p.wheel[k];
    w->pos0[0] = x[k];
    w->pos0[1] = y[k];
    w->pos0[2] = 0.3;
    w->mass = mw;
    w->I[0] = w->I[2] = 0.6;
    w->I[1] = 1.0;
    w->Ispin = 1.0;
    w->R0 = 0.3;
    w->cz = kt;
    w->side = (k & 1) ? CM_TIRE_RIGHT : CM_TIRE_LEFT;
    t->ks[k] = ks;
  }
  c->h = (cmVhclHooks){.ud = t, .kin = kinVertical, .susp = suspLinear, .tires = tireTest};
  c->dt = 0.001;
  c->in.mu = 1;
  cm_vhclPlace(c, 0);
}

static void statics(void) {
  cmVhcl c;
  TestCar t;
  double mb = 1100, xc = 1.1, mw = 40, g = 9.81;
  setup(&c, &t, mb, xc, mw, 25000, 200000);
  ENSURE(cm_vhclSettle(&c, 20000, 1e-9) > 0);
  ENSURE(cm_vhclEval(&c) == 0);
  double sum = c.o.fz[0] + c.o.fz[1] + c.o.fz[2] + c.o.fz[3];
  double mtot = mb + 4 * mw;
  ENSURE_NEAR(sum, mtot * g, 1e-3 * mtot * g);
  /* moments about the rear axle: F_front * l = m_b g x_c + 2 m_w g l */
  double l = 2.6, ffront = (mb * g * xc + 2 * mw * g * l) / l;
  ENSURE_NEAR(c.o.fz[0] + c.o.fz[1], ffront, 5e-3 * ffront);
  ENSURE_NEAR(c.o.fz[0], c.o.fz[1], 1e-6 * ffront);
  ENSURE_NEAR(c.o.fz[2], c.o.fz[3], 1e-6 * ffront);
  /* nothing moves after settling: 1 s later the body is where it was */
  double z0 = c.s.r[2], pitch0 = c.s.quat[2];
  for (int i = 0; i < 1000; i++) ENSURE(cm_vhclStep(&c) == 0);
  ENSURE_NEAR(c.s.r[2], z0, 1e-6);
  ENSURE_NEAR(c.s.quat[2], pitch0, 1e-6);
  ENSURE_NEAR(c.s.u[0], 0, 1e-6);
}

/* the static solve (vhcl_static.c) against the damped settling, a second, independent way
 * to the same equilibrium: the same height, pitch and compressions; and the vertical
 * balance it reaches is exact (no horizontal forces here: sum Fz = weight to round-off) */
static void statics_newton(void) {
  cmVhcl a, b;
  TestCar ta, tb;
  double mb = 1100, xc = 1.1, mw = 40, g = 9.81;
  setup(&a, &ta, mb, xc, mw, 25000, 200000);
  setup(&b, &tb, mb, xc, mw, 25000, 200000);
  a.h.ud = &ta;
  b.h.ud = &tb;
  int it = cm_vhclStatic(&a, 30, 1e-12);
  ENSURE(it >= 1 && it <= 8);
  ENSURE(cm_vhclSettle(&b, 40000, 1e-11) > 0);
  ENSURE(cm_vhclEval(&a) == 0 && cm_vhclEval(&b) == 0);
  double mtot = mb + 4 * mw;
  double sum = a.o.fz[0] + a.o.fz[1] + a.o.fz[2] + a.o.fz[3];
  ENSURE_NEAR(sum, mtot * g, 1e-9 * mtot * g);
  ENSURE_NEAR(a.s.r[2], b.s.r[2], 1e-7);
  ENSURE_NEAR(a.s.quat[2], b.s.quat[2], 1e-7);
  for (int k = 0; k < 4; k++) ENSURE_NEAR(a.s.q0[k], b.s.q0[k], 1e-7);
  /* and it stays: 1 s of free steps moves nothing */
  double z0 = a.s.r[2];
  for (int i = 0; i < 1000; i++) ENSURE(cm_vhclStep(&a) == 0);
  ENSURE_NEAR(a.s.r[2], z0, 1e-9);
  ENSURE_NEAR(a.s.u[2], 0, 1e-9);
}

/* peak of |DFT| of x[0..n) (Hann window) between f0 and f1 [Hz], by a fine scan */
static double peakFreq(const double* x, int n, double dt, double f0, double f1) {
  double mean = 0;
  for (int i = 0; i < n; i++) mean += x[i] / n;
  double best = 0, bf = f0;
  for (double fr = f0; fr <= f1; fr += 0.0005) {
    double re = 0, im = 0;
    for (int i = 0; i < n; i += 4) {
      double wdw = 0.5 - 0.5 * cos(2 * M_PI * i / (n - 1)), ph = 2 * M_PI * fr * i * dt;
      re += wdw * (x[i] - mean) * cos(ph);
      im -= wdw * (x[i] - mean) * sin(ph);
    }
    double mag = re * re + im * im;
    if (mag > best) { best = mag; bf = fr; }
  }
  return bf;
}

static void quarter_car_frequencies(void) {
  /* symmetric car: CoM midway, equal corners, so bounce does not couple with pitch */
  cmVhcl c;
  TestCar t;
  double mb = 1200, mw = 40, ks = 25000, kt = 200000;
  setup(&c, &t, mb, 1.3, mw, ks, kt);
  ENSURE(cm_vhclSettle(&c, 20000, 1e-9) > 0);
  c.s.u[2] = 0.05;                       /* a vertical push of the body */
  int n = 20000;
  double* zb = malloc((size_t)n * sizeof *zb);
  double* zw = malloc((size_t)n * sizeof *zw);
  ENSURE(zb && zw);
  for (int i = 0; i < n; i++) {
    ENSURE(cm_vhclStep(&c) == 0);
    zb[i] = c.s.r[2];
    zw[i] = c.s.q0[0];
  }
  /* two-mass quarter car: w^2 = (A -+ sqrt(A^2 - 4 ks kt / (ms mu))) / 2 */
  double ms = mb / 4, A = ks / ms + (ks + kt) / mw;
  double w1 = sqrt((A - sqrt(A * A - 4 * ks * kt / (ms * mw))) / 2);
  double w2 = sqrt((A + sqrt(A * A - 4 * ks * kt / (ms * mw))) / 2);
  double f1 = w1 / (2 * M_PI), f2 = w2 / (2 * M_PI);
  double fb = peakFreq(zb, n, 0.001, 0.5 * f1, 1.5 * f1);
  double fh = peakFreq(zw, n, 0.001, 0.7 * f2, 1.3 * f2);
  ENSURE_NEAR(fb, f1, 0.03 * f1);
  ENSURE_NEAR(fh, f2, 0.03 * f2);
  free(zb);
  free(zw);
}

static void energy_conservation(void) {
  cmVhcl c;
  TestCar t;
  setup(&c, &t, 1100, 1.1, 40, 25000, 200000);
  ENSURE(cm_vhclSettle(&c, 20000, 1e-9) > 0);
  /* no damping anywhere, frictionless tires; push body up, pitch and roll it */
  c.s.u[2] = 0.1;
  c.s.u[3] = 0.05;
  c.s.u[4] = 0.05;
  double e0 = 0, e1 = 0, ein = 0;
  int n = 10000, win = 1000;
  for (int i = 0; i < n; i++) {
    ENSURE(cm_vhclStep(&c) == 0);
    ENSURE(cm_vhclEval(&c) == 0);              /* energies of the new state */
    double es = 0;
    for (int k = 0; k < 4; k++) es += 0.5 * t.ks[k] * (c.s.q0[k] + t.pre[k]) * (c.s.q0[k] + t.pre[k]);
    double e = c.o.ekin + c.o.epot + c.o.etire + es;
    if (i == 0) ein = c.o.ekin;
    if (i < win) e0 += e / win;
    if (i >= n - win) e1 += e / win;
  }
  /* the drift of the mean energy over 10 s, relative to the energy put in */
  ENSURE(fabs(e1 - e0) < 1e-3 * ein);
}

static void rolls_forward(void) {
  /* a car let go at 20 m/s with a linear tire rolls on, Car.vx > 0, no yaw */
  cmVhcl c;
  TestCar t;
  setup(&c, &t, 1100, 1.1, 40, 25000, 200000);
  t.friction = 1;
  t.Ckappa = 1e5;
  t.Calpha = 6e4;
  for (int k = 0; k < 4; k++) t.cs[k] = 2500;
  ENSURE(cm_vhclSettle(&c, 20000, 1e-9) > 0);
  c.s.u[0] = 20;
  for (int k = 0; k < 4; k++) c.s.om[k] = 20 / 0.3;
  for (int i = 0; i < 2000; i++) ENSURE(cm_vhclStep(&c) == 0);
  ENSURE(c.s.u[0] > 19.9 && c.s.u[0] < 20.1);
  ENSURE(c.s.r[0] > 39 && c.s.r[0] < 41);          /* 2 s at 20 m/s */
  ENSURE_NEAR(c.s.u[5], 0, 1e-9);                   /* yaw rate */
  ENSURE_NEAR(c.s.r[1], 0, 1e-6);
  /* braking: all four wheels locked by a large brake torque decelerate at about mu g */
  for (int k = 0; k < 4; k++) c.in.Tbrake[k] = 5000;
  double v0 = c.s.u[0];
  for (int i = 0; i < 500; i++) ENSURE(cm_vhclStep(&c) == 0);
  /* all wheels locked: the friction limit mu (Fz sum = m g) decelerates the car at mu g */
  double decel = (v0 - c.s.u[0]) / 0.5;
  ENSURE_NEAR(decel, 9.81, 0.03 * 9.81);
}

/* the mass matrix the block solve uses, checked two ways on the demo car (real K&C: the
 * carriers turn with their compression, so B and D have every term) at arbitrary speeds:
 * M udot = f for the assembled matrix (the block elimination against the plain product),
 * and 1/2 u'M u = the kinetic energy summed from the bodies' velocities (an independent
 * computation; spin and steering speeds zero, so the velocities are linear in u) */
static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void massMatrixCheck(const char* const* vset) {
  Rig r;
  ENSURE(rig(&r, vset, NULL) == 0);
  cmVhcl* c = &r.car->v;
  const double u[CM_VHCL_NU] = {12.0, -0.7, 0.2, 0.05, -0.11, 0.3, 0.4, -0.25, 0.15, -0.6};
  memcpy(c->s.u, u, sizeof u);
  memset(c->s.om, 0, sizeof c->s.om);
  memset(c->in.qd1, 0, sizeof c->in.qd1);
  memset(c->in.qdd1, 0, sizeof c->in.qdd1);
  c->s.q0[0] += 0.02;                    /* off the design position: turned carriers */
  c->s.q0[3] -= 0.03;
  ENSURE(cm_vhclEval(c) == 0);
  double M[CM_VHCL_NU][CM_VHCL_NU];
  cm_vhclMassMatrix(c, M);
  double e2 = 0, fmax = 0;
  for (int i = 0; i < CM_VHCL_NU; i++) {
    double Mu = 0, Ma = 0;
    for (int j = 0; j < CM_VHCL_NU; j++) {
      ENSURE_NEAR(M[i][j], M[j][i], 1e-12);
      Mu += M[i][j] * u[j];
      Ma += M[i][j] * c->o.udot[j];
    }
    e2 += u[i] * Mu;
    if (fabs(c->o.f[i]) > fmax) fmax = fabs(c->o.f[i]);
    ENSURE_NEAR(Ma, c->o.f[i], 1e-11 * fmax + 1e-9);
  }
  ENSURE_NEAR(0.5 * e2, c->o.ekin, 1e-12 * c->o.ekin);
  ENSURE(c->o.Mqq[0] > 0 && c->o.Mcol[0][3] != 0);   /* a carrier that turns: I b terms */
  /* the rotational block from its definition: sum m ((c.c) 1 - c c') + A diag(I) A' over
   * body and carriers, A the carrier's Z-X-Y rotation (kc.h), c its centre */
  double J[3][3];
  const cmVhclPrm* p = &c->p;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      J[i][j] = p->I[i][j] + p->mass * ((i == j ? dot3(p->com, p->com) : 0) - p->com[i] * p->com[j]);
  for (int k = 0; k < 4; k++) {
    double A[3][3], ck[3];
    cm_kcRotZXY(c->o.kc[k].r, A, NULL);
    for (int i = 0; i < 3; i++) ck[i] = p->wheel[k].pos0[i] + c->o.kc[k].t[i];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double Iij = 0;
        for (int l = 0; l < 3; l++) Iij += A[i][l] * p->wheel[k].I[l] * A[j][l];
        J[i][j] += Iij + p->wheel[k].mass * ((i == j ? dot3(ck, ck) : 0) - ck[i] * ck[j]);
      }
  }
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) ENSURE_NEAR(M[3 + i][3 + j], J[i][j], 1e-12 * J[2][2]);
  rigFree(&r);
}

static void mass_matrix_blocks(void) {
  /* the demo car's wheels are symmetric about their axes (Ixx = Izz: the inertia from the
   * axis alone); carriers with three different inertias take the full rotation */
  massMatrixCheck(NULL);
  static const char* const asym[] = {"WheelCarrier.fl.I", "0.35 0.2 0.1", "WheelCarrier.fr.I", "0.3 0.25 0.05",
                                     "WheelCarrier.rl.I", "0.2 0.1 0.4", "WheelCarrier.rr.I", "0.1 0.3 0.2", NULL};
  massMatrixCheck(asym);
}

const cmtTest test_vhcl[] = {
    {"vhcl.mass_matrix_blocks", mass_matrix_blocks},
    {"vhcl.statics", statics},
    {"vhcl.statics_newton", statics_newton},
    {"vhcl.quarter_car_frequencies", quarter_car_frequencies},
    {"vhcl.energy_conservation", energy_conservation},
    {"vhcl.rolls_forward", rolls_forward},
    {NULL, NULL},
};
