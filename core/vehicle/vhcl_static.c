/* vhcl_static.c - the static equilibrium of a car, or of a car and its trailer, by Newton's
 * method (see vhcl_static.h).
 *
 * At rest (all speeds zero) the generalized forces f of cm_vhclEval are a function of the
 * position alone: gravity, springs, stabilizers, buffers and the tires' radial springs.
 * Gravity loads seven coordinates: the body's height, roll and pitch (along the body axes
 * z, x, y, i.e. the generalized speeds v_z, w_x, w_y) and the four wheel compressions q0.
 * Newton drives those seven components of f to zero; the Jacobian is a central finite
 * difference along each speed direction (the derivative of f along the motion that speed
 * makes). The horizontal coordinates (x, y, yaw) carry no gravity load and are left to the
 * damped settling that follows (cm_vhclSettle), which then has only the tire offsets and
 * the tread springs to damp out.
 *
 * At rest the tire models' relaxation states do not move (EQ 190/191 with Vcx = Vs = 0), so
 * each evaluation is a pure function of the position. */
#include "vehicle/vhcl_static.h"

#include <math.h>
#include <string.h>

#define NS 7
static const int speedOf[NS] = {2, 3, 4, 6, 7, 8, 9};   /* v_z, w_x, w_y, qd0[0..3] */

/* move the state by d along generalized speed j (a position change of d m or d rad) */
static void moveAlong(cmVhclState* s, const double R[3][3], int j, double d) {
  if (j < 3) {
    for (int i = 0; i < 3; i++) s->r[i] += R[i][j] * d;   /* along a body axis (Fr0) */
  } else if (j == 3 || j == 4) {
    double w[3] = {j == 3 ? d : 0, j == 4 ? d : 0, 0};   /* a turn about the body axis */
    cm_quatTurn(s->quat, w, 1.0);
  } else {
    s->q0[j - 6] += d;
  }
}

static int residual(cmVhcl* c, double r[NS]) {
  if (cm_vhclEval(c) < 0) return -1;
  for (int i = 0; i < NS; i++) r[i] = c->o.f[speedOf[i]];
  return 0;
}

/* Gaussian elimination with partial pivoting, A x = b in place (b becomes x); A is n x n,
 * row-major with row stride n */
static int solve(double* A, int n, double* b) {
  for (int k = 0; k < n; k++) {
    int p = k;
    for (int i = k + 1; i < n; i++)
      if (fabs(A[i * n + k]) > fabs(A[p * n + k])) p = i;
    if (!(fabs(A[p * n + k]) > 0)) return -1;
    if (p != k) {
      for (int j = 0; j < n; j++) {
        double t = A[k * n + j];
        A[k * n + j] = A[p * n + j];
        A[p * n + j] = t;
      }
      double t = b[k];
      b[k] = b[p];
      b[p] = t;
    }
    for (int i = k + 1; i < n; i++) {
      double m = A[i * n + k] / A[k * n + k];
      for (int j = k; j < n; j++) A[i * n + j] -= m * A[k * n + j];
      b[i] -= m * b[k];
    }
  }
  for (int k = n - 1; k >= 0; k--) {
    for (int j = k + 1; j < n; j++) b[k] -= A[k * n + j] * b[j];
    b[k] /= A[k * n + k];
  }
  return 0;
}

int cm_vhclStatic(cmVhcl* c, int maxit, double tol) {
  memset(c->s.u, 0, sizeof c->s.u);
  double fref = c->p.mass * c->p.g;   /* the scale of the residual */
  for (int k = 0; k < 4; k++) fref += c->p.wheel[k].mass * c->p.g;
  const double h = 1e-6;              /* finite-difference step [m, rad] */
  for (int it = 0; it < maxit; it++) {
    double r[NS];
    if (residual(c, r) < 0) return -1;
    double big = 0;
    for (int i = 0; i < NS; i++) big = fabs(r[i]) > big ? fabs(r[i]) : big;
    if (big < tol * fref) return it;
    double J[NS][NS], R[3][3];
    memcpy(R, c->o.R, sizeof R);
    cmVhclState s0 = c->s;
    for (int j = 0; j < NS; j++) {
      double rp[NS], rm[NS];
      moveAlong(&c->s, R, speedOf[j], h);
      if (residual(c, rp) < 0) return -1;
      c->s = s0;
      moveAlong(&c->s, R, speedOf[j], -h);
      if (residual(c, rm) < 0) return -1;
      c->s = s0;
      for (int i = 0; i < NS; i++) J[i][j] = (rp[i] - rm[i]) / (2 * h);
    }
    for (int i = 0; i < NS; i++) r[i] = -r[i];
    if (solve(&J[0][0], NS, r) < 0) return -1;
    /* a full Newton step, limited to 5 cm / 0.05 rad so that a bad start cannot jump
     * through a bump stop */
    double lim = 0;
    for (int i = 0; i < NS; i++) lim = fabs(r[i]) > lim ? fabs(r[i]) : lim;
    double scale = lim > 0.05 ? 0.05 / lim : 1;
    for (int j = 0; j < NS; j++) moveAlong(&c->s, R, speedOf[j], scale * r[j]);
  }
  return -1;
}

/* ------------------------------------------------------------ two coupled bodies */

#define NP (2 * NS + 2)

/* the loaded coordinates of both bodies: body (0 = a, 1 = b) and speed index of each; a
 * body with two wheels has no compressions for the absent ones. The second body also moves
 * along its x and y axes: the coupling holds it there (the first body's horizontal
 * position is held by its tires and left to the settling) */
static int pairCoords(cmVhcl* const c[2], int body[NP], int speed[NP]) {
  int n = 0;
  for (int b = 0; b < 2; b++) {
    int nw = c[b]->p.nwheel ? c[b]->p.nwheel : 4;
    for (int i = 0; b == 1 && i < 2; i++) {
      body[n] = b;
      speed[n++] = i;
    }
    for (int i = 0; i < NS; i++) {
      if (speedOf[i] >= 6 + nw) continue;
      body[n] = b;
      speed[n++] = speedOf[i];
    }
  }
  return n;
}

static int pairResidual(cmVhcl* const c[2], cmVhclCouple couple, void* ud, int n, const int body[],
                        const int speed[], double r[]) {
  couple(ud);
  if (cm_vhclEval(c[0]) < 0 || cm_vhclEval(c[1]) < 0) return -1;
  for (int i = 0; i < n; i++) r[i] = c[body[i]]->o.f[speed[i]];
  return 0;
}

int cm_vhclStaticPair(cmVhcl* a, cmVhcl* b, cmVhclCouple couple, cmVhclHold hold, void* ud, int maxit,
                      double tol) {
  cmVhcl* const c[2] = {a, b};
  int body[NP], speed[NP];
  int n = pairCoords(c, body, speed);
  double fref = 0;
  for (int k = 0; k < 2; k++) {
    memset(c[k]->s.u, 0, sizeof c[k]->s.u);
    int nw = c[k]->p.nwheel ? c[k]->p.nwheel : 4;
    fref += c[k]->p.mass * c[k]->p.g;
    for (int w = 0; w < nw; w++) fref += c[k]->p.wheel[w].mass * c[k]->p.g;
  }
  const double h = 1e-6;
  double J[NP * NP], R[2][3][3], prev = HUGE_VAL;
  int haveJ = 0, rounds = 0, cut = 0;
  for (int it = 0; it < maxit; it++) {
    double r[NP];
    if (pairResidual(c, couple, ud, n, body, speed, r) < 0) return -1;
    double big = 0;
    for (int i = 0; i < n; i++) big = fabs(r[i]) > big ? fabs(r[i]) : big;
    if (big < tol * fref) {
      int more = hold && rounds < 8 ? hold(ud) : 0;
      if (more <= 0) return more < 0 ? -1 : it;
      rounds++;
      prev = HUGE_VAL;
      continue;
    }
    /* the Jacobian once, again only when a full step did not shrink the residual to a
     * quarter (chord Newton: the loaded coordinates are nearly linear, a Jacobian costs
     * 2 n evaluations of both bodies; a step cut to 5 cm says nothing about it) */
    if (!haveJ || (!cut && big > 0.25 * prev)) {
      cmVhclState s0[2] = {a->s, b->s};
      for (int k = 0; k < 2; k++) memcpy(R[k], c[k]->o.R, sizeof R[k]);
      for (int j = 0; j < n; j++) {
        double rp[NP];
        cmVhcl* m = c[body[j]];
        moveAlong(&m->s, R[body[j]], speed[j], h);
        if (pairResidual(c, couple, ud, n, body, speed, rp) < 0) return -1;
        m->s = s0[body[j]];
        for (int i = 0; i < n; i++) J[i * n + j] = (rp[i] - r[i]) / h;
      }
      haveJ = 1;
    }
    prev = big;
    double A[NP * NP];
    memcpy(A, J, sizeof(double) * (size_t)(n * n));
    for (int i = 0; i < n; i++) r[i] = -r[i];
    if (solve(A, n, r) < 0) return -1;
    double lim = 0;
    for (int i = 0; i < n; i++) lim = fabs(r[i]) > lim ? fabs(r[i]) : lim;
    double scale = lim > 0.05 ? 0.05 / lim : 1;
    cut = scale < 1;
    for (int j = 0; j < n; j++) moveAlong(&c[body[j]]->s, R[body[j]], speed[j], scale * r[j]);
  }
  return -1;
}

/* the tread deformations that make tire k's forces at rest the targets: at rest a tire's
 * force is a function of its deformation states alone (the relaxation states of EQ 190/191
 * do not move with Vcx = Vs = 0): Newton on each state in turn with its slope by a forward
 * difference, three passes for the coupling of the two (the car's pre-stress, for any
 * vehicle's tire hook) */
void cm_vhclTreadHold(cmVhcl* c, int k, double* const st[2], const double target[2], double tol) {
  cmTireIn in[4];
  in[k] = c->o.tin[k];
  if (!(in[k].fz > 0)) return;
  for (int pass = 0; pass < 3; pass++) {
    for (int d = 0; d < 2; d++) {
      for (int it = 0; it < 4; it++) {
        cmTireOut o[4];
        double x0 = *st[d], h = 1e-6;
        c->h.tires(c->h.ud, 1u << k, in, o);
        double f0 = o[k].F[d] - target[d];
        *st[d] = x0 + h;
        c->h.tires(c->h.ud, 1u << k, in, o);
        double slope = (o[k].F[d] - target[d] - f0) / h;
        *st[d] = x0;
        if (!(fabs(slope) > 0) || fabs(f0) < tol) break;
        double x = x0 - f0 / slope;
        *st[d] = fabs(x) < 0.05 ? x : x0;   /* a tread deformation, never more than 5 cm */
      }
    }
  }
}
