/* trailer.c - the trailer as a model of the run (spec chapter 11): its parts wired into the
 * equations of motion, the coupling with the car, the Tr.* quantities (11.9, 12.6) */
#include "trailer/trailer.h"

#include "sim.h"
#include "vehicle/vhcl_static.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/clones.h"
#include "util/fastatan2.h"
#include "util/fastmath.h"
#include "util/vec4.h"

static const char* const POS[4] = {"FL", "FR", "RL", "RR"};

/* ------------------------------------------------------------------ hooks */

static int hookKin(void* ud, int k, double q0, double q1, const cmKcLoad* load, cmKcOut* out) {
  cmTrailer* t = ud;
  (void)q1;
  (void)load;
  cm_trKinEval(&t->kin[k], q0, out);
  if (t->elasto) {
    /* compliance (11.5.9): lateral displacement and camber / toe rotation from the
     * previous step's wheel load (no algebraic loop); the free directions stay those of
     * the kinematics */
    const double* L = t->wload[k];
    double d[3] = {0, 0, 0};
    for (int j = 0; j < 3; j++)
      for (int i = 0; i < 6; i++) d[j] += t->el[k][j][i] * L[i];
    out->t[1] += d[0];
    out->r[0] += d[1];
    out->r[2] += d[2];
  }
  return 0;
}

/* every wheel a y-axis crank (cmTrKin.yCrank) and no compliance: only the fields that
 * depend on q0 and that the EOM reads (t, ry, dt[0][0], dt[0][2]); the others the EOM reads
 * (rx, rz, dt[0][1], dr[0], dt[1], dr[1]: cm_trKinConstY) were written by cm_trailerBindHooks into
 * its storage v.o.kc, which this hook is always called with and nothing else writes. The
 * lengths l = -tz and their slopes dl[0] = -dtz/dq0 are not stored: hookSuspY takes them
 * from tz and dtz/dq0 */
static int hookKinY(void* ud, int k, double q0, double q1, const cmKcLoad* load, cmKcOut* out) {
  cmTrailer* t = ud;
  (void)q1;
  (void)load;
  /* the EOM (cm_vhclEval, the only caller) asks for wheel 0, 1, ... in turn, each with its
   * state's q0 (v.s.q0[k]) and its storage v.o.kc[k]: at the first, all wheels in one pass
   * (cm_trKinEvalYN, the same values); a call with other storage as asked */
  if (out == &t->v.o.kc[k]) {
    if (k == 0) cm_trKinEvalYN(&t->kinL, t->kin, t->v.s.q0, t->v.o.kc);
    return 0;
  }
  cm_trKinEvalY(&t->kin[k], q0, out);
  return 0;
}

/* the wheel loads for the compliance: the tire force on the wheel and its moment about
 * the wheel centre, in the carrier frame Fr2 (A = Rz Rx Ry of the carrier angles) */
static void wheelLoads(cmTrailer* t) {
  const cmVhclOut* o = &t->v.o;
  const double (*R)[3] = cm_vhclRot(&t->v);
  for (int k = 0; k < 2 * t->nAxle; k++) {
    double d0[3], d1[3], T1[3], A[3][3];
    const double* F1 = o->Ftire1[k];
    for (int i = 0; i < 3; i++) d0[i] = o->P0[k][i] - o->wc0[k][i];
    for (int i = 0; i < 3; i++) d1[i] = R[0][i] * d0[0] + R[1][i] * d0[1] + R[2][i] * d0[2];
    T1[0] = d1[1] * F1[2] - d1[2] * F1[1];
    T1[1] = d1[2] * F1[0] - d1[0] * F1[2];
    T1[2] = d1[0] * F1[1] - d1[1] * F1[0];
    cm_kcRotZXY(o->kc[k].r, A, NULL);
    for (int i = 0; i < 3; i++) {
      t->wload[k][i] = A[0][i] * F1[0] + A[1][i] * F1[1] + A[2][i] * F1[2];
      t->wload[k][3 + i] = A[0][i] * T1[0] + A[1][i] * T1[1] + A[2][i] * T1[2];
    }
  }
}

/* linear force elements of 11.4 through their lengths, Q = F dl/dq0 (EQ 12); F > 0
 * pushes apart. Spring EQ 5 with the relaxed length chosen so that the design position
 * carries the static load F0; damper EQ 6 (push for ldot <= 0); stabilizer EQ 11. */
static void hookSusp(void* ud, const cmKcOut kc[4], const double q0[4], const double qd0[4],
                     double Q[4]) {
  cmTrailer* t = ud;
  (void)q0;
  int nw = 2 * t->nAxle;
  for (int k = 0; k < 4; k++) Q[k] = 0;
  for (int k = 0; k < nw; k++) {
    int ax = k / 2;
    const cmKcOut* o = &kc[k];
    double l = o->l[CM_KC_LSPRING];
    double fs = t->F0[k] + t->cAmp[ax] * t->c[ax] * (0.0 - l);        /* EQ 5 */
    double ld = o->dl[0][CM_KC_LDAMP] * qd0[k];
    double fd = -t->kAmp[ax] * (ld <= 0 ? t->kPush[ax] : t->kPull[ax]) * ld; /* EQ 6 */
    Q[k] = fs * o->dl[0][CM_KC_LSPRING] + fd * o->dl[0][CM_KC_LDAMP];
  }
  for (int ax = 0; ax < t->nAxle; ax++) {
    int l = 2 * ax, r = l + 1;
    double fl = t->cStAmp[ax] * t->cSt[ax] * (kc[r].l[CM_KC_LSTABI] - kc[l].l[CM_KC_LSTABI]); /* EQ 11 */
    Q[l] += fl * kc[l].dl[0][CM_KC_LSTABI];
    Q[r] += -fl * kc[r].dl[0][CM_KC_LSTABI];
  }
}

/* hookSusp with hookKinY: every length is l = -tz with dl/dq0 = -dtz/dq0, the rates
 * multiplied out at the start (cmTrailer.sc; the same products, so the same values), the
 * stabilizer left out when its rate is zero (its generalized forces are then zeros, which
 * the EOM adds to its zero-initialized sums: the same values) */
static void hookSuspY(void* ud, const cmKcOut kc[4], const double q0[4], const double qd0[4],
                      double Q[4]) {
  cmTrailer* t = ud;
  (void)q0;
  int nw = 2 * t->nAxle;
  Q[2] = Q[3] = 0;                   /* a single axle's (else overwritten) */
  for (int k = 0; k < nw; k++) {
    const double* a = t->sc[k / 2];
    double l = -kc[k].t[2], dl = -kc[k].dt[0][2];
    double fs = t->F0[k] + a[0] * (0.0 - l);                         /* EQ 5 */
    double ld = dl * qd0[k];
    double fd = (ld <= 0 ? a[1] : a[2]) * ld;                        /* EQ 6 */
    Q[k] = fs * dl + fd * dl;
  }
  for (int ax = 0; ax < t->nAxle; ax++) {
    if (t->sc[ax][3] == 0) continue;
    int l = 2 * ax, r = l + 1;
    double fl = t->sc[ax][3] * (-kc[r].t[2] - -kc[l].t[2]);          /* EQ 11 */
    Q[l] += fl * -kc[l].dt[0][2];
    Q[r] += -fl * -kc[r].dt[0][2];
  }
}

static void hookTires(void* ud, unsigned active, const cmTireIn in[4], cmTireOut out[4]) {
  cmTrailer* t = ud;
  cm_tireSetEval(&t->tires, active, in, out);
}

/* the same model as the car's (11.8): moment moved from Aero.pos to the Fr1 origin */
static void hookAero(void* ud, const double vair[3], double F[3], double M[3]) {
  cmTrailer* t = ud;
  cm_aeroEvalFr1(&t->aero, vair, t->rho, &t->aout, F, M);
}

static void hookSurface(void* ud, int k, double x, double y, double* z, double n[3], double* mu) {
  cmTrailer* t = ud;
  cm_roadSurface(t->car->road, x, y, z, n, mu, &t->roadHint[k]);
}

void cm_trailerBindHooks(cmTrailer* t) {
  t->v.h.ud = t;
  int nw = 2 * t->nAxle, y = !t->elasto;
  for (int k = 0; k < nw; k++) y &= t->kin[k].yCrank;
  t->v.h.kin = y ? hookKinY : hookKin;
  t->v.h.susp = y ? hookSuspY : hookSusp;
  for (int k = 0; k < nw && y; k++) cm_trKinConstY(&t->kin[k], &t->v.o.kc[k]);
  if (y) cm_trKinLanesInit(&t->kinL, t->kin, nw);
  for (int ax = 0; ax < t->nAxle; ax++) {
    /* hookSuspY's rates, multiplied as hookSusp multiplies them */
    t->sc[ax][0] = t->cAmp[ax] * t->c[ax];
    t->sc[ax][1] = -t->kAmp[ax] * t->kPush[ax];
    t->sc[ax][2] = -t->kAmp[ax] * t->kPull[ax];
    t->sc[ax][3] = t->cStAmp[ax] * t->cSt[ax];
  }
  t->v.h.tires = hookTires;
  t->v.h.aero = t->hasAero ? hookAero : NULL;
  t->v.h.spin = NULL;
  t->v.h.surface = t->car && t->car->road ? hookSurface : NULL;
}

void cm_trailerFree(cmTrailer* t) {
  if (!t) return;
  cm_tireSetFree(&t->tires);
  if (t->hasAero) cm_aeroFree(&t->aero);
  free(t);
}

/* ------------------------------------------------------------------ coupling */

static void matVec(double r[3], const double M[3][3], const double a[3]) {
  for (int i = 0; i < 3; i++) r[i] = M[i][0] * a[0] + M[i][1] * a[1] + M[i][2] * a[2];
}
static void matTVec(double r[3], const double M[3][3], const double a[3]) {
  for (int i = 0; i < 3; i++) r[i] = M[0][i] * a[0] + M[1][i] * a[1] + M[2][i] * a[2];
}

/* R x with the columns of R in four lanes (the fourth zero): lane i of c0 x0 + c1 x1 + c2 x2
 * is R[i][0] x0 + R[i][1] x1 + R[i][2] x2, matVec's operations in its order (no contraction,
 * util/vec4.h), so the same bits; one AVX2 instruction an operation where the x86-64
 * baseline takes two (CMU_CLONES). add: a vector added after, as "matVec, then += add". */
typedef struct { cmv4d c[3]; } trCols;
CMV_INLINE void trColsOf(trCols* m, const double R[3][3]) {
  for (int j = 0; j < 3; j++) m->c[j] = (cmv4d){R[0][j], R[1][j], R[2][j], 0.0};
}
CMV_INLINE void trRot(const trCols* m, const double x[3], const double* add, double y[3]) {
  cmv4d r = m->c[0] * x[0] + m->c[1] * x[1] + m->c[2] * x[2];
  if (add) r += (cmv4d){add[0], add[1], add[2], 0.0};
  y[0] = r[0];
  y[1] = r[1];
  y[2] = r[2];
}

/* position and velocity (Fr0) of a point p (Fr1) of a body with the rotation R (Fr1 -> Fr0,
 * of s->quat) */
static void pointXV(const cmVhclState* s, const double R[3][3], const double p[3], double x[3], double v[3]) {
  double vb[3];
  const double* u = s->u;
  vb[0] = u[0] + u[4] * p[2] - u[5] * p[1];
  vb[1] = u[1] + u[5] * p[0] - u[3] * p[2];
  vb[2] = u[2] + u[3] * p[1] - u[4] * p[0];
  matVec(x, R, p);
  for (int i = 0; i < 3; i++) x[i] += s->r[i];
  matVec(v, R, vb);
}

/* the same and the body's angular velocity (Fr0) */
static void pointState(const cmVhclState* s, const double R[3][3], const double p[3], double x[3], double v[3],
                       double w[3]) {
  pointXV(s, R, p, x, v);
  matVec(w, R, s->u + 3);
}

/* pointXV of the car's point pc and the trailer's pt, in lanes (trRot) */
CMU_CLONES static void pointXV2(const cmVhclState* sc, const double Rc[3][3], const double pc[3],
                                const cmVhclState* st, const double Rt[3][3], const double pt[3],
                                double xc[3], double vc[3], double xt[3], double vt[3]) {
  const cmVhclState* b[2] = {sc, st};
  const double (*Rb[2])[3] = {Rc, Rt};
  const double* pb[2] = {pc, pt};
  double* xb[2] = {xc, xt};
  double* vb[2] = {vc, vt};
  for (int k = 0; k < 2; k++) {
    const double* u = b[k]->u;
    const double* p = pb[k];
    double w[3] = {u[0] + u[4] * p[2] - u[5] * p[1], u[1] + u[5] * p[0] - u[3] * p[2],
                   u[2] + u[3] * p[1] - u[4] * p[0]};
    trCols m;
    trColsOf(&m, Rb[k]);
    trRot(&m, p, b[k]->r, xb[k]);
    trRot(&m, w, NULL, vb[k]);
  }
}

/* outputs()'s rotations to Fr0 (trRot): Tr.Fr1.v, Tr.CoM.t, v, a, Tr.Fr1.a */
CMU_CLONES static void outputsRot(cmTrailer* t, const double R[3][3], const double v1[3], const double a1[3]) {
  trCols m;
  trColsOf(&m, R);
  trRot(&m, t->v.s.u, NULL, t->fr1v);
  trRot(&m, t->v.p.com, t->v.s.r, t->comT);
  trRot(&m, v1, NULL, t->comV);
  trRot(&m, a1, NULL, t->comA);
  trRot(&m, t->v.o.a1, NULL, t->fr1a);
}

static double yawOf(const double q[4]) {
  double R[3][3];
  cm_quatToMat(q, R);
  return cmu_atan2(R[1][0], R[0][0]);
}

static double wrapPi(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

/* Trapez (Fig. 11.14): a four-bar in the horizontal plane. The car's joints A1, A2 lie
 * ab/2 ahead of its hitch point, b1/2 to either side; the trailer's joints B1, B2 ab/2
 * behind its coupling point, b2/2 to either side. Each bar is a stiff rod (the hitch's c, k
 * along the bar); the vertical load goes through the centre (the ball spring's z part).
 * With b2 > b1 the bars meet ahead of the car's joints: the trailer turns about that
 * virtual pivot. Force on the trailer F at its coupling point with the torque T about it,
 * the car's torque Tc about its hitch point. */
static void trapez(cmTrailer* t, const double Rc[3][3], const double Rt[3][3], double back,
                   const double dp[3], const double dv[3], double F[3], double T[3], double Tc[3]) {
  const cmHitchPrm* h = &t->hitch;
  double xc[3], vc[3], wc[3], xt[3], vt[3], wt[3];
  pointState(&t->car->v.s, Rc, t->carHitch, xc, vc, wc);
  pointState(&t->v.s, Rt, t->hitchPos, xt, vt, wt);
  for (int i = 0; i < 3; i++) {
    xc[i] -= back * vc[i];
    F[i] = T[i] = Tc[i] = 0;
  }
  F[2] = h->c * dp[2] + h->k * dv[2];
  double L = hypot(h->ab, 0.5 * (h->b2 - h->b1));
  for (int s = -1; s <= 1; s += 2) {
    double pa[3] = {t->carHitch[0] + 0.5 * h->ab, t->carHitch[1] + s * 0.5 * h->b1, t->carHitch[2]};
    double pb[3] = {t->hitchPos[0] - 0.5 * h->ab, t->hitchPos[1] + s * 0.5 * h->b2, t->hitchPos[2]};
    double xa[3], va[3], xb[3], vb[3], w[3];
    pointState(&t->car->v.s, Rc, pa, xa, va, w);
    pointState(&t->v.s, Rt, pb, xb, vb, w);
    double d[3], len = 0, rate = 0;
    for (int i = 0; i < 3; i++) {
      xa[i] -= back * va[i];
      d[i] = xa[i] - xb[i];
      len += d[i] * d[i];
    }
    len = sqrt(len);
    for (int i = 0; i < 3; i++) {
      d[i] /= len;
      rate += d[i] * (va[i] - vb[i]);
    }
    double f = h->c * (len - L) + h->k * rate, Fi[3] = {f * d[0], f * d[1], f * d[2]};
    double rb[3] = {xb[0] - xt[0], xb[1] - xt[1], xb[2] - xt[2]};
    double ra[3] = {xa[0] - xc[0], xa[1] - xc[1], xa[2] - xc[2]};
    for (int i = 0; i < 3; i++) F[i] += Fi[i];
    T[0] += rb[1] * Fi[2] - rb[2] * Fi[1];
    T[1] += rb[2] * Fi[0] - rb[0] * Fi[2];
    T[2] += rb[0] * Fi[1] - rb[1] * Fi[0];
    Tc[0] -= ra[1] * Fi[2] - ra[2] * Fi[1];
    Tc[1] -= ra[2] * Fi[0] - ra[0] * Fi[2];
    Tc[2] -= ra[0] * Fi[1] - ra[1] * Fi[0];
  }
}


/* the hitch force from both states; applied to the trailer now and to the car next step.
 * The car has already made this cycle's step (its slot comes first): its hitch point is
 * taken back by one step along its velocity (symplectic Euler moved it by dt v), so that
 * both points are compared at the same time - else the car runs dt v ahead (2 cm at
 * 72 km/h) and the trailer's coupling sits that far inside the car's ball. The force and
 * torque on the trailer go straight into its input (Tr.Hitch.Frc2Tr, Trq2Tr are that
 * storage), the points' states into their quantities. The points of application
 * (v.in.extP) and extOn are set by cm_trailerCouple. */
static void hitch(cmTrailer* t, double back) {
  double* xc = t->carHitchT;
  double* vc = t->carHitchV;
  double* xt = t->hitchT;
  double* vt = t->hitchV;
  double dp[3], dv[3], dw[3] = {0, 0, 0};
  cmVhclInput* ti = &t->v.in;
  cmVhclInput* ci = &t->car->v.in;
  double* F = ti->extF;
  double* T = ti->extT;
  const double (*Rc)[3] = cm_vhclRot(&t->car->v);   /* the car's new orientation */
  const double (*R)[3] = cm_vhclRot(&t->v);
  pointXV2(&t->car->v.s, Rc, t->carHitch, &t->v.s, R, t->hitchPos, xc, vc, xt, vt);
  for (int i = 0; i < 3; i++) xc[i] -= back * vc[i];
  for (int i = 0; i < 3; i++) {
    dp[i] = xc[i] - xt[i];
    dv[i] = vc[i] - vt[i];
  }
  double* Tc = t->carHitchT0;
  if (t->hitch.kind == CM_HITCH_TRAPEZ) trapez(t, Rc, R, back, dp, dv, F, T, Tc);
  else {
    if (t->hitch.kind != CM_HITCH_BALL) {
      /* the relative angular velocity (Fr0) for BallDamp and BallFric's torques */
      double wc[3], wt[3];
      matVec(wc, Rc, t->car->v.s.u + 3);
      matVec(wt, R, t->v.s.u + 3);
      for (int i = 0; i < 3; i++) dw[i] = wt[i] - wc[i];
    }
    cm_hitchForce(&t->hitch, dp, dv, dw, t->v.dt, F, T, &t->stick);
    for (int i = 0; i < 3; i++) Tc[i] = -T[i];
  }
  for (int i = 0; i < 3; i++) {
    t->hitchF0[i] = F[i];
    t->hitchTq0[i] = T[i];
    t->carHitchF0[i] = -F[i];
    ci->extF[i] = -F[i];
    ci->extT[i] = Tc[i];
  }
  matTVec(t->hitchF1, R, F);
  if (t->hitch.kind != CM_HITCH_BALL) matTVec(t->hitchT1, R, T);   /* Ball: T = 0 */
  t->dist = sqrt(dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2]);
  /* the overrun device is pushed when the car pulls the trailer backwards (F.x_1 < 0) */
  t->fpush = -t->hitchF1[0];
}

/* into the EOM's input and Tr.TrqBrake*; a missing axle's stay zero */
static void brakeTorques(cmTrailer* t) {
  int nw = 2 * t->nAxle;
  for (int k = 0; k < nw; k++)
    t->w[k].tb = t->v.in.Tbrake[k] = cm_trBrakeTorque(&t->brk, t->fbrake, nw, t->v.p.wheel[k].R0, t->v.s.om[k]);
}

/* the Tr.* quantities after the step: the state and the EOM's values copied into the
 * quantities' block (cmTrailer; a DVA write of Tr.vx changes the quantity, not the
 * trailer's state) */
static void outputs(cmTrailer* t) {
  const cmVhclState* s = &t->v.s;
  const cmVhclOut* o = &t->v.o;
  const double (*R)[3] = cm_vhclRot(&t->v);
  for (int i = 0; i < 3; i++) t->fr1t[i] = s->r[i];
  t->vx = s->u[0];
  t->vy = s->u[1];
  t->vz = s->u[2];
  t->yawrate = s->u[5];
  /* Tr.Fr1.r = roll, pitch, yaw (Tr.Roll, Tr.Pitch, Tr.Yaw) */
  double yaw = cmu_atan2(R[1][0], R[0][0]);
  t->fr1r[2] = yaw;
  double r20 = R[2][0];                /* fmax(-1, fmin(1, r20)), NaN to 1 as there */
  t->fr1r[1] = -asin(!(r20 <= 1.0) ? 1.0 : r20 < -1.0 ? -1.0 : r20);
  t->fr1r[0] = cmu_atan2(R[2][1], R[2][2]);
  if (t->hasAero) {
    t->aeroTau = t->aout.tau;
    t->aeroTau2 = t->aout.tau < 0 ? t->aout.tau + 2 * M_PI : t->aout.tau;
    double w1[3];
    matTVec(w1, R, t->v.in.wind);
    for (int i = 0; i < 3; i++) t->aeroVres[i] = w1[i] - s->u[i];
  }
  int nw = 2 * t->nAxle;
  for (int k = 0; k < nw; k++) {
    t->w[k].spd = s->om[k];
    t->w[k].rot = s->rot[k];
    t->w[k].v = s->om[k] * t->v.p.wheel[k].R0;
    t->w[k].F[0] = o->tout[k].F[0];
    t->w[k].F[1] = o->tout[k].F[1];
    t->w[k].fz = o->fz[k];
    t->w[k].slip = o->tout[k].slip;
    memcpy(t->w[k].tr, o->kc[k].t, sizeof t->w[k].tr);      /* t[3], r[3] side by side */
    memcpy(t->w[k].wc, o->wc0[k], sizeof t->w[k].wc);
    memcpy(t->w[k].P, o->P0[k], sizeof t->w[k].P);
  }
  memcpy(t->a1, o->a1, sizeof t->a1);
  memcpy(t->aeroF, o->Faero, sizeof t->aeroF);
  memcpy(t->aeroM, o->Maero, sizeof t->aeroM);
  /* the body's centre of mass: a = a1 + wdot x c + w x (w x c) (Fr1) */
  const double* c = t->v.p.com;
  const double* w = s->u + 3;
  const double* wd = o->udot + 3;
  double wc[3] = {w[1] * c[2] - w[2] * c[1], w[2] * c[0] - w[0] * c[2], w[0] * c[1] - w[1] * c[0]};
  double* v1 = t->comV1;
  double* a1 = t->comA1;
  for (int i = 0; i < 3; i++) v1[i] = s->u[i] + wc[i];
  a1[0] = o->a1[0] + wd[1] * c[2] - wd[2] * c[1] + w[1] * wc[2] - w[2] * wc[1];
  a1[1] = o->a1[1] + wd[2] * c[0] - wd[0] * c[2] + w[2] * wc[0] - w[0] * wc[2];
  a1[2] = o->a1[2] + wd[0] * c[1] - wd[1] * c[0] + w[0] * wc[1] - w[1] * wc[0];
  outputsRot(t, R, v1, a1);
  double cy, sy;
  cmu_sincos(yaw, &sy, &cy);
  t->atHori = t->comA[0] * cy + t->comA[1] * sy;
  t->alHori = -t->comA[0] * sy + t->comA[1] * cy;
  double prev = t->sideslip;
  t->sideslip = (t->vx == 0 && t->vy == 0) ? 0 : cmu_atan2(t->vy, fabs(t->vx));
  t->sideslip2 = t->sideslip < 0 ? t->sideslip + 2 * M_PI : t->sideslip;
  t->sideslipVel = t->v.dt > 0 ? (t->sideslip - prev) / t->v.dt : 0;
  t->dyaw = wrapPi(yaw - t->car->yaw);        /* the car's outputs are this cycle's */
  t->dyawrate = t->yawrate - t->car->v.s.u[5];
  if (t->car->road) cm_roadToST(t->car->road, s->r[0], s->r[1], &t->sRoad, &t->tRoad, &t->sHint);
  else {
    t->sRoad = s->r[0];
    t->tRoad = s->r[1];
  }
}

/* the trailer level in roll, pitched so that its coupling point lies on the car's hitch
 * and its wheels on the ground (tire deflected by its share of the weight) */
static void place(cmTrailer* t) {
  cmVhcl* v = &t->v;
  cm_vhclPlace(v, 0);
  int nw = 2 * t->nAxle;
  double mtot = v->p.mass;
  for (int k = 0; k < nw; k++) mtot += v->p.wheel[k].mass;
  double xa = 0, za = 0, zw = 0;
  for (int k = 0; k < nw; k++) {
    const cmVhclWheelPrm* w = &v->p.wheel[k];
    xa += w->pos0[0] / nw;
    za += w->pos0[2] / nw;
    zw += (w->R0 - mtot * v->p.g / nw / w->cz) / nw;
  }
  double xc[3], vc[3], wc[3], Rc[3][3];
  cm_quatToMat(t->car->v.s.quat, Rc);
  pointState(&t->car->v.s, Rc, t->carHitch, xc, vc, wc);
  double dx = t->hitchPos[0] - xa, dz = t->hitchPos[2] - za, target = xc[2] - zw;
  double th = 0;                      /* z_h - z_a = -sin(th) dx + cos(th) dz (pitch th) */
  for (int i = 0; i < 30; i++) {
    double g = -sin(th) * dx + cos(th) * dz - target, gd = -cos(th) * dx - sin(th) * dz;
    if (fabs(gd) < 1e-12) break;
    th -= g / gd;
  }
  double yaw = yawOf(t->car->v.s.quat);
  /* q = q_yaw * q_pitch */
  double cy = cos(yaw / 2), sy = sin(yaw / 2), cp = cos(th / 2), sp = sin(th / 2);
  v->s.quat[0] = cy * cp;
  v->s.quat[1] = -sy * sp;
  v->s.quat[2] = cy * sp;
  v->s.quat[3] = sy * cp;
  double R[3][3], ph[3];
  cm_quatToMat(v->s.quat, R);
  matVec(ph, R, t->hitchPos);
  for (int i = 0; i < 3; i++) v->s.r[i] = xc[i] - ph[i];
}

static void coupleAtRest(void* ud) { hitch(ud, 0.0); }

/* the horizontal balance at rest, held by the treads (docs/MODELS.md "Trailer", Start):
 * the trailer's tires roll free (Fx = 0) and carry its yaw moment by an equal lateral force
 * on each wheel against the hitch; the car's tires take what is left on the car (the hitch's
 * horizontal force, its own offsets at the new wheel loads): an equal share of the
 * longitudinal force each, the lateral force and the yaw moment by the two axles. The
 * increments come from the residual generalized forces of the last evaluation. */
static void holdTreads(cmTrailer* t) {
  cmVhcl* tv = &t->v;
  cmVhcl* cv = &t->car->v;
  int nw = 2 * t->nAxle;
  double lever = 0;
  for (int k = 0; k < nw; k++) lever += tv->p.wheel[k].pos0[0] - t->hitchPos[0];
  double dyT = lever != 0 ? -tv->o.f[5] / lever : 0;
  for (int k = 0; k < nw; k++) {
    double* st[2], target[2] = {0.0, tv->o.tout[k].F[1] + dyT};
    cm_tireSetTread(&t->tires, k, st);
    cm_vhclTreadHold(tv, k, st, target, 1e-6);
    cm_tireSetTreadSet(&t->tires, k);
  }
  cmCar* c = t->car;
  double xf = 0.5 * (cv->p.wheel[CM_FL].pos0[0] + cv->p.wheel[CM_FR].pos0[0]);
  double xr = 0.5 * (cv->p.wheel[CM_RL].pos0[0] + cv->p.wheel[CM_RR].pos0[0]);
  double f0 = cv->o.f[0], f1 = cv->o.f[1], f5 = cv->o.f[5];
  /* per wheel: front a, rear b with 2 (a + b) = -f1 and 2 (a xf + b xr) = -f5 */
  double a = xf != xr ? (f1 * xr - f5) / (2.0 * (xf - xr)) : -0.25 * f1;
  double b = -0.5 * f1 - a;
  for (int k = 0; k < 4; k++) {
    double* st[2], target[2] = {cv->o.tout[k].F[0] - 0.25 * f0, cv->o.tout[k].F[1] + (k < 2 ? a : b)};
    cm_tireSetTread(&c->tires, k, st);
    cm_vhclTreadHold(cv, k, st, target, 1e-6);
    cm_tireSetTreadSet(&c->tires, k);
  }
}

/* the damped steps of car and trailer together until every speed is below tol; the first
 * nfree steps with free-rolling tires (no longitudinal tread deformation). Returns the
 * steps taken, or -1 (no settling in maxsteps, EOM failure). */
static int settlePair(cmTrailer* t, int nfree, int nmin, double tol, int maxsteps) {
  cmVhcl* cv = &t->car->v;
  double keepC = cv->damp_settle;
  cv->damp_settle = t->v.damp_settle = 20.0;
  int n, ok = 0;
  for (n = 1; n <= maxsteps; n++) {
    for (int k = 0; k < 4 && n <= nfree; k++) {
      t->tires.mf[k].u = t->tires.rt[k].u = 0;
      t->car->tires.mf[k].u = t->car->tires.rt[k].u = 0;
    }
    hitch(t, 0.0);
    if (cm_vhclStep(&t->v) < 0 || cm_vhclStep(cv) < 0) break;
    if (t->elasto) wheelLoads(t);
    double m = 0;
    for (int i = 0; i < CM_VHCL_NU; i++) {
      double a = fabs(t->v.s.u[i]) + fabs(t->v.o.udot[i]) * t->v.dt;
      double b = fabs(cv->s.u[i]) + fabs(cv->o.udot[i]) * cv->dt;
      m = fmax(m, fmax(a, b));
    }
    if (n >= nmin && m < tol) { ok = 1; break; }
  }
  cv->damp_settle = keepC;
  t->v.damp_settle = 0;
  return ok ? n : -1;
}

/* between the Newton passes of the pair's statics (docs/MODELS.md "Trailer", Start): done
 * when the horizontal residuals (x, y, yaw: f[0], f[1], f[5]) of both bodies are below 1e-6
 * of the weight, else the treads take them and the compliance its new loads */
static int holdPass(void* ud) {
  cmTrailer* t = ud;
  const cmVhcl* cv = &t->car->v;
  const cmVhcl* tv = &t->v;
  double fref = (cv->p.mass + tv->p.mass) * cv->p.g, big = 0;
  for (int i = 0; i < 6; i += (i == 1 ? 4 : 1))
    big = fmax(big, fmax(fabs(cv->o.f[i]), fabs(tv->o.f[i])));
  if (big < 1e-6 * fref) return 0;
  holdTreads(t);
  if (t->elasto) wheelLoads(t);
  return 1;
}

int cm_trailerCouple(cmTrailer* t, int maxsteps, char* err, size_t nerr) {
  cmCar* car = t->car;
  cmVhcl* cv = &car->v;
  /* the hitch force's points of application, for every hitch() from here on */
  t->v.in.extOn = cv->in.extOn = 1;
  memcpy(t->v.in.extP, t->hitchPos, sizeof t->v.in.extP);
  memcpy(cv->in.extP, t->carHitch, sizeof cv->in.extP);
  cm_tireSetPrepare(&t->tires, 2 * t->nAxle);   /* the parameters are final now */
  double ukeep[CM_VHCL_NU], omkeep[4];
  memcpy(ukeep, cv->s.u, sizeof ukeep);
  memcpy(omkeep, cv->s.om, sizeof omkeep);
  /* at rest: no speeds, wheels held (a spinning wheel would slip its tread while Newton
   * evaluates) */
  memset(cv->s.u, 0, sizeof cv->s.u);
  memset(cv->s.om, 0, sizeof cv->s.om);
  cmVhclState car0 = cv->s;
  cmTireMF52 mf0[4];
  cmTireRT rt0[4];
  memcpy(mf0, car->tires.mf, sizeof mf0);
  memcpy(rt0, car->tires.rt, sizeof rt0);
  place(t);
  t->staticIter = cm_vhclStaticPair(cv, &t->v, coupleAtRest, holdPass, t, 80, 1e-12);
  /* then damped steps for what is left (nothing, when the static solution holds) */
  int n = t->staticIter >= 0 ? settlePair(t, 0, 10, 5e-5, maxsteps) : -1;
  if (n < 0) {
    /* the static solution failed: from the placed start, damped steps alone, first
     * 2000 with free-rolling tires (the wheels are held still while settling, so a crank
     * axle sinking in would otherwise pull the hitch with kN), then the tires hold the
     * pair where it is; the tires creep laterally at standstill, slowly */
    cv->s = car0;
    memcpy(car->tires.mf, mf0, sizeof mf0);
    memcpy(car->tires.rt, rt0, sizeof rt0);
    for (int k = 0; k < 4; k++) cm_tireSetRelax(&t->tires, k);
    memset(t->v.s.u, 0, sizeof t->v.s.u);
    memset(t->v.s.q0, 0, sizeof t->v.s.q0);
    place(t);
    t->staticIter = -1;
    n = settlePair(t, 2000, 2101, 5e-5, maxsteps);
  }
  t->settleSteps = n;
  if (n < 0) {
    snprintf(err, nerr, "car and trailer do not settle to a static equilibrium in %d steps", maxsteps);
    return -1;
  }
  /* both move off at the car's initial speed, horizontally along their headings (the
   * settled bodies are pitched a little: a speed along Fr1 x would start them bouncing),
   * wheels rolling, and the treads of both relaxed (a rolling tire carries no standstill
   * deformation; the car's own start does the same). A pair that starts at rest keeps
   * them: it stays in the static equilibrium. */
  int rolling = ukeep[0] != 0;
  memset(t->v.s.u, 0, sizeof t->v.s.u);
  memset(cv->s.u, 0, sizeof cv->s.u);
  memcpy(cv->s.om, omkeep, sizeof omkeep);
  cmVhclState* ss[2] = {&cv->s, &t->v.s};
  for (int b = 0; b < 2; b++) {
    double R[3][3], psi = yawOf(ss[b]->quat), v0[3] = {ukeep[0] * cos(psi), ukeep[0] * sin(psi), 0};
    cm_quatToMat(ss[b]->quat, R);
    matTVec(ss[b]->u, R, v0);
  }
  for (int k = 0; k < 2 * t->nAxle; k++) {
    double re = cm_tireSetRollRadius(&t->tires, k, t->v.o.fz[k]);
    t->v.s.om[k] = re > 0 ? ukeep[0] / re : 0;
  }
  for (int k = 0; k < 4 && rolling; k++) {
    cm_tireSetRelax(&t->tires, k);
    cm_tireSetRelax(&car->tires, k);
  }
  hitch(t, 0.0);
  if (cm_vhclEval(&t->v) < 0 || cm_vhclEval(cv) < 0) {
    snprintf(err, nerr, "the mass matrix is not positive definite");
    return -1;
  }
  cm_carUpdateOutputs(t->car);
  outputs(t);
  return 0;
}

int cm_trailerStep(cmTrailer* t, double dt, char* err, size_t nerr) {
  t->v.dt = dt;
  hitch(t, dt);
  if (dt != t->brkDt) {
    t->brkDt = dt;
    t->brkAlpha = cm_trBrakeAlpha(&t->brk, dt);
  }
  t->fbrake = cm_trBrakeStep(&t->brk, t->fbrake, t->fpush, t->brkAlpha);
  brakeTorques(t);
  for (int i = 0; i < 3; i++) t->v.in.wind[i] = t->car->v.in.wind[i];
  if (cm_vhclStep(&t->v) < 0) {
    snprintf(err, nerr, "the trailer's equations of motion failed (mass matrix not positive definite)");
    return -1;
  }
  if (t->elasto) wheelLoads(t);
  outputs(t);
  if (t->bucklingMax > 0 && fabs(t->dyaw) > t->bucklingMax) {
    snprintf(err, nerr, "buckling angle %.1f deg exceeds BucklingAngle_max = %.1f deg: the run is aborted",
             t->dyaw * 180 / M_PI, t->bucklingMax * 180 / M_PI);
    return -1;
  }
  return 0;
}

/* ------------------------------------------------------------- the model */

static int add(cmDict* d, const char* name, const char* unit, double* p, char* err, size_t nerr) {
  if (cm_dictAdd(d, name, unit, CM_QDOUBLE, p) >= 0) return 0;
  snprintf(err, nerr, "cannot register %s", name);
  return -1;
}

static int addVec(cmDict* d, const char* pre, const char* post, const char* unit, double* p,
                  char* err, size_t nerr) {
  static const char xyz[] = "xyz";
  for (int i = 0; i < 3; i++) {
    char n[80];
    snprintf(n, sizeof n, "%s%c%s", pre, xyz[i], post);
    if (add(d, n, unit, &p[i], err, nerr) < 0) return -1;
  }
  return 0;
}

static int trReg(void* self, cmDict* d, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  cmTrailer* t = self;
  struct { const char* n; const char* u; double* p; } q[] = {
      /* the same storage as Tr.Fr1.t, Tr.Fr1.r */
      {"Tr.Active", "", &t->active},   {"Tr.tx", "m", &t->fr1t[0]},  {"Tr.ty", "m", &t->fr1t[1]},
      {"Tr.tz", "m", &t->fr1t[2]},     {"Tr.vx", "m/s", &t->vx},     {"Tr.vy", "m/s", &t->vy},
      {"Tr.vz", "m/s", &t->vz},        {"Tr.ax", "m/s^2", &t->a1[0]}, {"Tr.ay", "m/s^2", &t->a1[1]},
      {"Tr.az", "m/s^2", &t->a1[2]}, {"Tr.Roll", "rad", &t->fr1r[0]}, {"Tr.Pitch", "rad", &t->fr1r[1]},
      {"Tr.Yaw", "rad", &t->fr1r[2]},  {"Tr.YawVel", "rad/s", &t->yawrate},
      {"Tr.SideSlipAngle", "rad", &t->sideslip},
      {"Tr.dr_z_0", "rad", &t->dyaw},  {"Tr.drv_z_0", "rad/s", &t->dyawrate},
      {"Tr.sRoad", "m", &t->sRoad},    {"Tr.Brake.Frc", "N", &t->fbrake},
      {"Tr.Hitch.FrcPush", "N", &t->fpush}, {"Tr.Hitch.dist", "m", &t->dist},
  };
  for (size_t i = 0; i < sizeof q / sizeof q[0]; i++)
    if (add(d, q[i].n, q[i].u, q[i].p, err, nerr) < 0) return -1;
  if (addVec(d, "Tr.Fr1.t", "", "m", t->fr1t, err, nerr) < 0 ||
      addVec(d, "Tr.Fr1.v", "", "m/s", t->fr1v, err, nerr) < 0 ||
      addVec(d, "Tr.Hitch.Frc2Tr.", "", "N", t->hitchF0, err, nerr) < 0 ||
      addVec(d, "Tr.Hitch.Frc2Tr.", "_1", "N", t->hitchF1, err, nerr) < 0 ||
      addVec(d, "Tr.Hitch.Trq2Tr.", "", "Nm", t->hitchTq0, err, nerr) < 0 ||
      addVec(d, "Tr.Hitch.Trq2Tr.", "_1", "Nm", t->hitchT1, err, nerr) < 0 ||
      addVec(d, "Tr.Hitch.t", "", "m", t->hitchT, err, nerr) < 0 ||
      addVec(d, "Tr.Hitch.v", "", "m/s", t->hitchV, err, nerr) < 0 ||
      addVec(d, "Tr.Aero.Frc_1.", "", "N", t->aeroF, err, nerr) < 0 ||
      addVec(d, "Tr.Aero.Trq_1.", "", "Nm", t->aeroM, err, nerr) < 0 ||
      addVec(d, "Car.Hitch.Frc2Car.", "", "N", t->carHitchF0, err, nerr) < 0 ||
      addVec(d, "Car.Hitch.Trq2Car.", "", "Nm", t->carHitchT0, err, nerr) < 0 ||
      addVec(d, "Car.Hitch.t", "", "m", t->carHitchT, err, nerr) < 0 ||
      addVec(d, "Car.Hitch.v", "", "m/s", t->carHitchV, err, nerr) < 0 ||
      addVec(d, "Vhcl.Hitch.", "", "m", t->carHitchT, err, nerr) < 0 ||
      addVec(d, "Tr.Aero.vres_1.", "", "m/s", t->aeroVres, err, nerr) < 0 ||
      addVec(d, "Tr.CoM.t", "", "m", t->comT, err, nerr) < 0 ||
      addVec(d, "Tr.CoM.v", "", "m/s", t->comV, err, nerr) < 0 ||
      addVec(d, "Tr.CoM.v", "_1", "m/s", t->comV1, err, nerr) < 0 ||
      addVec(d, "Tr.CoM.a", "", "m/s^2", t->comA, err, nerr) < 0 ||
      addVec(d, "Tr.CoM.a", "_1", "m/s^2", t->comA1, err, nerr) < 0 ||
      /* 11.9 also lists them as Tr.Con.* (the CM 2.0 names of 12.7) */
      addVec(d, "Tr.Con.t", "", "m", t->comT, err, nerr) < 0 ||
      addVec(d, "Tr.Con.v", "", "m/s", t->comV, err, nerr) < 0 ||
      addVec(d, "Tr.Con.a", "", "m/s^2", t->comA, err, nerr) < 0 ||
      addVec(d, "Tr.Con.a", "_1", "m/s^2", t->comA1, err, nerr) < 0 ||
      addVec(d, "Tr.Fr1.a", "", "m/s^2", t->fr1a, err, nerr) < 0 ||
      addVec(d, "Tr.Fr1.r", "", "rad", t->fr1r, err, nerr) < 0 ||
      addVec(d, "Tr.Virtual.Frc_0.", "", "N", t->zero3, err, nerr) < 0 ||
      addVec(d, "Tr.Virtual.Frc_1.", "", "N", t->zero3, err, nerr) < 0 ||
      addVec(d, "Tr.Virtual.Trq_0.", "", "Nm", t->zero3, err, nerr) < 0 ||
      addVec(d, "Tr.Virtual.Trq_1.", "", "Nm", t->zero3, err, nerr) < 0)
    return -1;
  struct { const char* n; const char* u; double* p; } q2[] = {
      {"Tr.Aero.tau_1", "rad", &t->aeroTau}, {"Tr.Aero.tau2_1", "rad", &t->aeroTau2},
      {"Tr.SideSlipAngle2", "rad", &t->sideslip2}, {"Tr.SideSlipAngleVel", "rad/s", &t->sideslipVel},
      {"Tr.alHori", "m/s^2", &t->alHori}, {"Tr.atHori", "m/s^2", &t->atHori},
      {"Tr.SimPhase", "", &t->simPhase},
  };
  for (size_t i = 0; i < sizeof q2 / sizeof q2[0]; i++)
    if (add(d, q2[i].n, q2[i].u, q2[i].p, err, nerr) < 0) return -1;
  for (int i = 0; i < 3; i++) {                      /* 11.9: i = 0..2, zero when absent */
    char n[64];
    snprintf(n, sizeof n, "Tr.Load.%d.mass", i);
    if (add(d, n, "kg", &t->loadMass[i], err, nerr) < 0) return -1;
    snprintf(n, sizeof n, "Tr.Load.%d.t", i);
    if (addVec(d, n, "", "m", t->loadPos[i], err, nerr) < 0) return -1;
  }
  for (int k = 0; k < 2 * t->nAxle; k++) {
    char n[64];
    /* the tire forces, the carrier's pose, wheel centre and contact point: the EOM's
     * results of the step (v.o), copied by outputs() */
    struct { const char* pre; const char* post; const char* u; double* p; } w[] = {
        {"Tr.Fx", "", "N", &t->w[k].F[0]},       {"Tr.Fy", "", "N", &t->w[k].F[1]},
        {"Tr.Fz", "", "N", &t->w[k].fz},         {"Tr.LongSlip", "", "", &t->w[k].slip},
        {"Tr.WheelSpd_", "", "rad/s", &t->w[k].spd}, {"Tr.W", ".rot", "rad", &t->w[k].rot},
        {"Tr.TrqBrake", "", "Nm", &t->w[k].tb},  {"Tr.v", "", "m/s", &t->w[k].v},
        {"Tr.C", ".tx", "m", &t->w[k].tr[0]},    {"Tr.C", ".ty", "m", &t->w[k].tr[1]},
        {"Tr.C", ".tz", "m", &t->w[k].tr[2]},    {"Tr.C", ".rx", "rad", &t->w[k].tr[3]},
        {"Tr.C", ".ry", "rad", &t->w[k].tr[4]},  {"Tr.C", ".rz", "rad", &t->w[k].tr[5]},
        {"Tr.C", ".C.t_0.x", "m", &t->w[k].wc[0]}, {"Tr.C", ".C.t_0.y", "m", &t->w[k].wc[1]},
        {"Tr.C", ".C.t_0.z", "m", &t->w[k].wc[2]}, {"Tr.C", ".P.t_0.x", "m", &t->w[k].P[0]},
        {"Tr.C", ".P.t_0.y", "m", &t->w[k].P[1]},  {"Tr.C", ".P.t_0.z", "m", &t->w[k].P[2]},
    };
    for (size_t i = 0; i < sizeof w / sizeof w[0]; i++) {
      snprintf(n, sizeof n, "%s%s%s", w[i].pre, POS[k], w[i].post);
      if (add(d, n, w[i].u, w[i].p, err, nerr) < 0) return -1;
    }
  }
  return 0;
}

int cm_trailerAddStates(cmTrailer* t, cmSim* s) {
  cmVhclState* v = &t->v.s;
  int bad = cm_simAddState(s, "TrStartCond.Fr1.t_0", v->r, 3) < 0;
  bad |= cm_simAddState(s, "TrStartCond.Fr1.quat", v->quat, 4) < 0;
  bad |= cm_simAddState(s, "TrStartCond.Fr1.v_1", v->u, 3) < 0;
  bad |= cm_simAddState(s, "TrStartCond.Fr1.omega_1", v->u + 3, 3) < 0;
  bad |= cm_simAddState(s, "TrStartCond.Susp.q", v->q0, 4) < 0;
  bad |= cm_simAddState(s, "TrStartCond.Susp.qp", v->u + 6, 4) < 0;
  bad |= cm_simAddState(s, "TrStartCond.W.rotv", v->om, 4) < 0;
  bad |= cm_simAddState(s, "TrStartCond.W.rot", v->rot, 4) < 0;
  bad |= cm_simAddState(s, "TrStartCond.Brake.Frc", &t->fbrake, 1) < 0;
  for (int k = 0; k < 2 * t->nAxle; k++) {
    char n[64];
    int rt = t->tires.kind[k] != CM_TIRESET_MF52;
    double* st[2];
    cm_tireSetTread(&t->tires, k, st);
    snprintf(n, sizeof n, "TrStartCond.T%s.u", POS[k]);
    bad |= cm_simAddState(s, n, st[0], 1) < 0;
    snprintf(n, sizeof n, "TrStartCond.T%s.v", POS[k]);
    bad |= cm_simAddState(s, n, st[1], 1) < 0;
    if (rt) {
      snprintf(n, sizeof n, "TrStartCond.T%s.w", POS[k]);
      bad |= cm_simAddState(s, n, &t->tires.rt[k].w, 1) < 0;
    }
  }
  return bad ? -1 : 0;
}

static int trStart(void* self, char* err, size_t nerr) {
  cmTrailer* t = self;
  t->active = 1;
  t->simPhase = 0;
  int rc = cm_trailerCouple(t, 20000, err, nerr);
  t->simPhase = 1;
  return rc;
}

static int trCalc(void* self, const cmStepCtx* ctx) {
  return cm_trailerStep(self, ctx->dt, ctx->err, ctx->nerr);
}

static void* trCreate(const double* prm, char* err, size_t nerr) {
  (void)prm;
  snprintf(err, nerr, "a trailer is built from its files (parser/read_trailer.c)");
  return NULL;
}

static void trDestroy(void* self) { cm_trailerFree(self); }

const cmKind cm_kindTrailer = {"Trailer", NULL, 0, "multibody trailer (chapter 11)", trCreate, trReg,
                               trStart, trCalc, trDestroy};
static const cmKind* const trKinds[] = {&cm_kindTrailer, NULL};
const cmFamily cm_familyTrailer = {"Trailer", CM_SLOT_TRAILER, trKinds};
