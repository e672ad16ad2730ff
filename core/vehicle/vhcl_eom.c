/* vhcl_eom.c - the car's equations of motion: Kane's method over body and carriers */
#include "vhcl_eom.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "util/fastmath.h"

/* ---------------------------------------------------------------- 3-vectors */

static void cross(double r[3], const double a[3], const double b[3]) {
  double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
  r[0] = x;
  r[1] = y;
  r[2] = z;
}
static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void axpy(double r[3], double s, const double a[3]) {
  r[0] += s * a[0];
  r[1] += s * a[1];
  r[2] += s * a[2];
}
static inline void matVec(double r[3], const double M[3][3], const double a[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = M[i][0] * a[0] + M[i][1] * a[1] + M[i][2] * a[2];
  memcpy(r, t, sizeof t);
}
static inline void matTVec(double r[3], const double M[3][3], const double a[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = M[0][i] * a[0] + M[1][i] * a[1] + M[2][i] * a[2];
  memcpy(r, t, sizeof t);
}
static double norm(const double a[3]) { return sqrt(dot(a, a)); }

void cm_quatToMat(const double q[4], double R[3][3]) {
  double w = q[0], x = q[1], y = q[2], z = q[3];
  R[0][0] = 1 - 2 * (y * y + z * z);
  R[0][1] = 2 * (x * y - w * z);
  R[0][2] = 2 * (x * z + w * y);
  R[1][0] = 2 * (x * y + w * z);
  R[1][1] = 1 - 2 * (x * x + z * z);
  R[1][2] = 2 * (y * z - w * x);
  R[2][0] = 2 * (x * z - w * y);
  R[2][1] = 2 * (y * z + w * x);
  R[2][2] = 1 - 2 * (x * x + y * y);
}

/* sines and cosines of a carrier's cardan angles, computed once per carrier and step
 * (cardanZXY and the two cardanRate calls use the same angles) */
typedef struct cardanSC {
  double cx, sx, cy, sy, cz, sz;
} cardanSC;

/* the two the angular velocity needs (cardanRate): X and Z */
static void cardanSinCosXZ(cardanSC* t, const double r[3]) {
  cmu_sincos(r[0], &t->sx, &t->cx);
  cmu_sincos(r[2], &t->sz, &t->cz);
}

static void cardanSinCos(cardanSC* t, const double r[3]) {
  cardanSinCosXZ(t, r);
  cmu_sincos(r[1], &t->sy, &t->cy);
}

/* carrier rotation relative to Fr1 from cardan angles, sequence Z-X-Y (spec 5.2) */
static void cardanZXY(double Rc[3][3], const cardanSC* t) {
  double cx = t->cx, sx = t->sx, cy = t->cy, sy = t->sy, cz = t->cz, sz = t->sz;
  /* Rz * Rx * Ry */
  Rc[0][0] = cz * cy - sz * sx * sy;
  Rc[0][1] = -sz * cx;
  Rc[0][2] = cz * sy + sz * sx * cy;
  Rc[1][0] = sz * cy + cz * sx * sy;
  Rc[1][1] = cz * cx;
  Rc[1][2] = sz * sy - cz * sx * cy;
  Rc[2][0] = -cx * sy;
  Rc[2][1] = sx;
  Rc[2][2] = cx * cy;
}

/* angular velocity (Fr1) of Z-X-Y cardan angle rates d: dz e_z + dx Rz e_x + dy Rz Rx e_y */
static void cardanRate(double om[3], const cardanSC* t, const double d[3]) {
  double cx = t->cx, sx = t->sx, cz = t->cz, sz = t->sz;
  om[0] = cz * d[0] - sz * cx * d[1];
  om[1] = sz * d[0] + cz * cx * d[1];
  om[2] = sx * d[1] + d[2];
}

/* ------------------------------------------------- the mass matrix by blocks */

/* M = [A B; B' D]: A (6 x 6) couples the body speeds v, w; column k of B couples them with
 * compression speed k, and D is diagonal (a carrier moves only with its own compression,
 * and the carriers meet only through the body). A = [m_tot 1, -[mc]x; [mc]x, J] is summed
 * from the total mass m_tot, the first moment mc = sum m c and J = sum m [c]x'[c]x + I, so a
 * body adds 1 + 3 + 6 numbers instead of 36. */
typedef cmVhclMassSum massSum;

/* --------------------------------------------------- one body's Kane terms */

/* a body whose velocity is v + w x c + a*qd (a = 0 for the vehicle body) and whose
 * angular velocity is w + b*qd: add its share of m V'V + W'IW to the blocks of M and
 * V'(F) + W'(T) to f. slot: index of its compression speed (-1 for the body). */
static void addBody(massSum* ms, cmVhclOut* o, double f[CM_VHCL_NU], double m, const double I[3][3],
                    const double c[3], const double a[3], const double b[3], int slot,
                    const double F[3], const double T[3]) {
  /* generalized force: V'F = [F ; c x F ; a.F], W'T = [0 ; T ; b.T] */
  double cF[3];
  cross(cF, c, F);
  for (int i = 0; i < 3; i++) {
    f[i] += F[i];
    f[3 + i] += cF[i] + T[i];
  }
  /* m [c]x'[c]x + I = m ((c.c) 1 - c c') + I */
  double cc = dot(c, c);
  ms->m += m;
  axpy(ms->mc, m, c);
  ms->J[0] += m * (cc - c[0] * c[0]) + I[0][0];
  ms->J[1] += I[1][0] - m * c[1] * c[0];
  ms->J[2] += m * (cc - c[1] * c[1]) + I[1][1];
  ms->J[3] += I[2][0] - m * c[2] * c[0];
  ms->J[4] += I[2][1] - m * c[2] * c[1];
  ms->J[5] += m * (cc - c[2] * c[2]) + I[2][2];
  if (slot < 0) return;
  /* column of compression speed q: [m a ; m c x a + I b], diagonal m a.a + b.I b */
  double ca[3], Ib[3];
  cross(ca, c, a);
  matVec(Ib, I, b);
  f[6 + slot] += dot(a, F) + dot(b, T);
  double* Bk = o->Mcol[slot];
  for (int i = 0; i < 3; i++) {
    Bk[i] = m * a[i];
    Bk[3 + i] = m * ca[i] + Ib[i];
  }
  o->Mqq[slot] = m * dot(a, a) + dot(b, Ib);
}

/* the body block A of M from the sums (full, symmetric) */
static void bodyBlock(double A[6][6], const massSum* ms) {
  const double* x = ms->mc;
  const double C[3][3] = {{0, -x[2], x[1]}, {x[2], 0, -x[0]}, {-x[1], x[0], 0}};
  const double J[3][3] = {{ms->J[0], ms->J[1], ms->J[3]},
                          {ms->J[1], ms->J[2], ms->J[4]},
                          {ms->J[3], ms->J[4], ms->J[5]}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      A[i][j] = i == j ? ms->m : 0.0;
      A[i][3 + j] = -C[i][j];
      A[3 + i][j] = C[i][j];
      A[3 + i][3 + j] = J[i][j];
    }
}

/* solve M udot = f by the blocks: the compression speeds are eliminated first (D is
 * diagonal), which leaves the 6 x 6 Schur complement S = A - B D^-1 B' for the body speeds
 * (positive definite when M is), solved by Cholesky; then udot_q = (f_q - B_q' udot_b) / D_q.
 * -1 if S is not positive definite. */
static int blockSolve(const cmVhclOut* o, const massSum* ms, const double f[CM_VHCL_NU],
                      double x[CM_VHCL_NU]) {
  double S[6][6], r[6];
  bodyBlock(S, ms);
  for (int i = 0; i < 6; i++) r[i] = f[i];
  for (int k = 0; k < 4; k++) {
    const double* Bk = o->Mcol[k];
    double id = 1.0 / o->Mqq[k];
    for (int i = 0; i < 6; i++) {
      double bi = Bk[i] * id;
      r[i] -= bi * f[6 + k];
      for (int j = 0; j <= i; j++) S[i][j] -= bi * Bk[j];
    }
  }
  /* Cholesky S = L L' in the lower triangle */
  for (int j = 0; j < 6; j++) {
    double s = S[j][j];
    for (int k = 0; k < j; k++) s -= S[j][k] * S[j][k];
    if (!(s > 0)) return -1;
    double d = sqrt(s), id = 1.0 / d;
    S[j][j] = d;
    for (int i = j + 1; i < 6; i++) {
      double t = S[i][j];
      for (int k = 0; k < j; k++) t -= S[i][k] * S[j][k];
      S[i][j] = t * id;
    }
  }
  for (int i = 0; i < 6; i++) {                /* L y = r */
    double t = r[i];
    for (int k = 0; k < i; k++) t -= S[i][k] * r[k];
    r[i] = t / S[i][i];
  }
  for (int i = 5; i >= 0; i--) {               /* L' x = y */
    double t = r[i];
    for (int k = i + 1; k < 6; k++) t -= S[k][i] * r[k];
    r[i] = t / S[i][i];
  }
  for (int i = 0; i < 6; i++) x[i] = r[i];
  for (int k = 0; k < 4; k++) {
    double t = f[6 + k];
    for (int i = 0; i < 6; i++) t -= o->Mcol[k][i] * r[i];
    x[6 + k] = t / o->Mqq[k];
  }
  return 0;
}

void cm_vhclMassMatrix(const cmVhcl* c, double M[CM_VHCL_NU][CM_VHCL_NU]) {
  double A[6][6];
  bodyBlock(A, &c->o.msum);
  memset(M, 0, sizeof(double) * CM_VHCL_NU * CM_VHCL_NU);
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) M[i][j] = A[i][j];
  for (int k = 0; k < 4; k++) {
    for (int i = 0; i < 6; i++) M[i][6 + k] = M[6 + k][i] = c->o.Mcol[k][i];
    M[6 + k][6 + k] = c->o.Mqq[k];
  }
}

/* ------------------------------------------------------------------- public */

int cm_vhclCheck(const cmVhclPrm* p, char* err, size_t nerr) {
  if (!(p->mass > 0)) { snprintf(err, nerr, "body mass %g kg is not positive", p->mass); return -1; }
  if (p->nwheel != 0 && p->nwheel != 2 && p->nwheel != 4) {
    snprintf(err, nerr, "%d wheels: 2 or 4 are possible", p->nwheel);
    return -1;
  }
  int nw = p->nwheel ? p->nwheel : 4;
  for (int k = 0; k < nw; k++) {
    const cmVhclWheelPrm* w = &p->wheel[k];
    if (!(w->mass > 0) || !(w->Ispin > 0) || !(w->R0 > 0) || !(w->cz > 0)) {
      snprintf(err, nerr, "wheel %d: mass, spin inertia, radius and tire stiffness must be positive", k);
      return -1;
    }
  }
  return 0;
}

void cm_vhclPlace(cmVhcl* c, double q0) {
  memset(&c->s, 0, sizeof c->s);
  c->s.quat[0] = 1;
  int nw = c->p.nwheel ? c->p.nwheel : 4;
  for (int k = 0; k < nw; k++) c->s.q0[k] = q0;
  /* the wheel centres at their unloaded radius plus the tire's static deflection guess */
  double z = 0;
  for (int k = 0; k < nw; k++) z += c->p.wheel[k].R0 - c->p.wheel[k].pos0[2];
  c->s.r[2] = z / nw;
}

/* one carrier's kinematics as far as its tire needs them, kept for the second pass */
typedef struct carrierGeo {
  double cpos[3];             /* wheel centre in Fr1 */
  double Ik[3][3];            /* carrier inertia about its centre, Fr1 axes */
  double ey[3];               /* spin axis, Fr1 */
  double a[3], b[3], b1[3];   /* partial velocities of the centre and the angular ones (q0, q1) */
  double cdot[3], omr[3];     /* centre velocity and angular velocity relative to the body */
  double vk[3], omk[3];       /* absolute velocity of the centre and angular velocity */
  double n[3], xH[3], yH[3];  /* road normal and FrH axes, Fr1 */
  double rel1[3];             /* centre to contact point, Fr1 */
  double fz;
} carrierGeo;

/* pass 1 for carrier k: kinematics, the contact geometry, the normal load and the tire's
 * inputs (o->tin[k]); returns 1 if the tire is in contact (fz > 0), else 0 */
static int carrierToTire(cmVhcl* c, int k, carrierGeo* gk) {
  const cmVhclPrm* p = &c->p;
  const cmVhclState* s = &c->s;
  cmVhclOut* o = &c->o;
  const cmVhclInput* in = &c->in;
  double (*R)[3] = o->R;
  const double* v = s->u;
  const double* w = s->u + 3;
  const double* qd0 = s->u + 6;
  const cmVhclWheelPrm* wp = &p->wheel[k];
  const cmKcOut* kc = &o->kc[k];
  double* cpos = gk->cpos;
  double Rc[3][3], *a = gk->a, *b = gk->b, *b1 = gk->b1, *cdot = gk->cdot, *omr = gk->omr;
  for (int i = 0; i < 3; i++) cpos[i] = wp->pos0[i] + kc->t[i];
  cardanSC sc;
  /* inertia in Fr1: Rc diag(I) Rc'; for a carrier symmetric about its axis (Ixx = Izz,
   * as a wheel is) that is Ixx 1 + (Iyy - Ixx) ey ey', which needs only the axis ey, i.e.
   * not the third angle (the axis of the Y turn is the wheel's own) */
  double (*Ik)[3] = gk->Ik, *ey = gk->ey;
  if (wp->I[0] == wp->I[2]) {
    cardanSinCosXZ(&sc, kc->r);
    ey[0] = -sc.sz * sc.cx;                 /* column 1 of cardanZXY */
    ey[1] = sc.cz * sc.cx;
    ey[2] = sc.sx;
    double ia = wp->I[0], ie = wp->I[1] - wp->I[0];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j <= i; j++) Ik[i][j] = Ik[j][i] = ie * ey[i] * ey[j] + (i == j ? ia : 0.0);
  } else {
    cardanSinCos(&sc, kc->r);
    cardanZXY(Rc, &sc);
    for (int i = 0; i < 3; i++) {
      ey[i] = Rc[i][1];
      for (int j = 0; j <= i; j++)
        Ik[i][j] = Ik[j][i] = Rc[i][0] * wp->I[0] * Rc[j][0] + Rc[i][1] * wp->I[1] * Rc[j][1] +
                              Rc[i][2] * wp->I[2] * Rc[j][2];
    }
  }
  memcpy(a, kc->dt[0], 3 * sizeof *a);
  cardanRate(b, &sc, kc->dr[0]);
  cardanRate(b1, &sc, kc->dr[1]);
  for (int i = 0; i < 3; i++) {
    cdot[i] = a[i] * qd0[k] + kc->dt[1][i] * in->qd1[k];
    omr[i] = b[i] * qd0[k] + b1[i] * in->qd1[k];
  }
  double *vk = gk->vk, *omk = gk->omk;
  cross(vk, w, cpos);
  for (int i = 0; i < 3; i++) {
    vk[i] += v[i] + cdot[i];
    omk[i] = w[i] + omr[i];
  }
  /* tire contact: the point of the wheel plane closest to the road plane under the
   * wheel centre (flat ground z = 0 without a road). The road answers in Fr0; the
   * contact geometry is done in Fr1 (the normal turned once), where the carrier's
   * velocities and the Kane terms are. */
  double wc0[3];
  matVec(wc0, R, cpos);
  axpy(wc0, 1, s->r);
  double n0[3] = {0, 0, 1}, *n = gk->n, d[3], zr = 0, mu = in->mu;
  if (c->h.surface) c->h.surface(c->h.ud, k, wc0[0], wc0[1], &zr, n0, &mu);
  matTVec(n, R, n0);
  double ny = dot(n, ey);
  for (int i = 0; i < 3; i++) d[i] = -(n[i] - ny * ey[i]);
  double dn = norm(d);
  dn = 1.0 / dn;
  for (int i = 0; i < 3; i++) d[i] *= dn;
  /* centre to the road plane along d: n.(W + s d - (x, y, zr)) = 0 */
  double nd = dot(n, d), hw = n0[2] * (wc0[2] - zr);
  double dist = nd < -1e-9 ? -hw / nd : 1e9;
  double defl = wp->R0 - dist;
  double *rel1 = gk->rel1, rel0[3], P0[3];  /* wheel centre to contact point, Fr1 and Fr0 */
  for (int i = 0; i < 3; i++) rel1[i] = (defl > 0 ? dist : wp->R0) * d[i];
  matVec(rel0, R, rel1);
  for (int i = 0; i < 3; i++) P0[i] = wc0[i] + rel0[i];
  memcpy(o->wc0[k], wc0, sizeof wc0);
  memcpy(o->P0[k], P0, sizeof P0);
  double *xH = gk->xH, *yH = gk->yH;
  cross(xH, ey, n);
  double nx = norm(xH);
  nx = 1.0 / nx;
  for (int i = 0; i < 3; i++) xH[i] *= nx;
  cross(yH, n, xH);
  /* velocity of the contact point */
  double vP[3], wxr[3];
  cross(wxr, omk, rel1);
  for (int i = 0; i < 3; i++) vP[i] = vk[i] + wxr[i];
  double fz = 0;
  if (defl > 0) {
    fz = wp->cz * defl - wp->dz * dot(vP, n);
    if (fz < 0) fz = 0;
    o->etire += 0.5 * wp->cz * defl * defl;
  }
  o->fz[k] = fz;
  gk->fz = fz;
  cmTireIn* ti = &o->tin[k];
  ti->vP[0] = dot(vP, xH);
  ti->vP[1] = dot(vP, yH);
  ti->vP[2] = 0;
  ti->omega = s->om[k];
  ti->fz = fz;
  /* inclination (ISO 8855, as the MF tire wants it): positive for a positive rotation
   * about FrH x, the top of the wheel to the right; the axis ey then points up: ny > 0 */
  ti->camber = asin(ny);
  ti->mu = mu;
  ti->dt = c->dt;
  return fz > 0;
}

/* pass 2 for carrier k, after the tires: the tire's force and torque in Fr1, the spin
 * torque, and the carrier's Kane terms into the mass sums and generalized forces */
static void carrierForces(cmVhcl* c, int k, const double g1[3], const carrierGeo* gk, massSum* ms,
                          double f[CM_VHCL_NU]) {
  const cmVhclPrm* p = &c->p;
  const cmVhclState* s = &c->s;
  cmVhclOut* o = &c->o;
  const cmVhclInput* in = &c->in;
  const double* w = s->u + 3;
  const cmVhclWheelPrm* wp = &p->wheel[k];
  const cmKcOut* kc = &o->kc[k];
  const double *n = gk->n, *xH = gk->xH, *yH = gk->yH, *rel1 = gk->rel1, *ey = gk->ey;
  const double *cdot = gk->cdot, *vk = gk->vk, *omr = gk->omr, *omk = gk->omk, *b1 = gk->b1;
  double fz = gk->fz;
  const cmTireOut* to = &o->tout[k];
  double Fk1[3], Tk1[3];
  for (int i = 0; i < 3; i++) {
    Fk1[i] = to->F[0] * xH[i] + to->F[1] * yH[i] + fz * n[i];
    Tk1[i] = to->T[0] * xH[i] + to->T[1] * yH[i] + to->T[2] * n[i];
  }
  /* torque about the wheel centre; its part about the axis spins the wheel */
  double Tw[3];
  cross(Tw, rel1, Fk1);
  axpy(Tk1, 1, Tw);
  memcpy(o->Mtire1[k], Tk1, sizeof Tk1);
  double tau = dot(Tk1, ey);
  o->tauSpin[k] = tau;
  o->dTauSpin[k] = 0.0;
  if (to->dFxdOm != 0.0) {          /* the lever of Fx about the axis, (rel1 x xH).ey */
    double lx[3];
    cross(lx, rel1, xH);
    o->dTauSpin[k] = fmin(0.0, dot(lx, ey) * to->dFxdOm);
  }
  /* what the carrier feels: the rest of the tire torque, and the reaction of drive and
   * brake about the axis (the applied brake torque is found in cm_vhclStep) */
  axpy(Tk1, -tau, ey);
  memcpy(o->Ftire1[k], Fk1, sizeof Fk1);
  /* Kane terms of the carrier: F - m a_rem, T - I al_rem - om x I om */
  double arem[3], alrem[3], Iom[3], gyr[3], Fc[3], Tc[3], tmp[3];
  for (int i = 0; i < 3; i++) tmp[i] = cdot[i] + vk[i];
  cross(arem, w, tmp);                     /* w x cdot + w x vk */
  for (int i = 0; i < 3; i++) arem[i] += kc->dt[1][i] * in->qdd1[k];
  cross(alrem, w, omr);
  axpy(alrem, in->qdd1[k], b1);
  matVec(Iom, gk->Ik, omk);
  cross(gyr, omk, Iom);
  double Ial[3];
  matVec(Ial, gk->Ik, alrem);
  for (int i = 0; i < 3; i++) {
    Fc[i] = wp->mass * (g1[i] - arem[i]) + Fk1[i];
    Tc[i] = Tk1[i] - Ial[i] - gyr[i];
  }
  addBody(ms, o, f, wp->mass, gk->Ik, gk->cpos, gk->a, gk->b, k, Fc, Tc);
  o->ekin += 0.5 * (wp->mass * dot(vk, vk) + dot(omk, Iom)) + 0.5 * wp->Ispin * s->om[k] * s->om[k];
  o->epot += wp->mass * p->g * o->wc0[k][2];
}

int cm_vhclEval(cmVhcl* c) {
  const cmVhclPrm* p = &c->p;
  cmVhclState* s = &c->s;
  cmVhclOut* o = &c->o;
  const cmVhclInput* in = &c->in;
  double (*R)[3] = o->R;
  cm_quatToMat(s->quat, R);
  const double* v = s->u;
  const double* w = s->u + 3;
  const double* qd0 = s->u + 6;
  massSum ms = {0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  double* f = o->f;
  memset(f, 0, sizeof o->f);
  const int nw = p->nwheel ? p->nwheel : 4;
  /* the compression speeds of absent wheels: a unit mass with no force (udot = 0) */
  for (int k = nw; k < 4; k++) {
    memset(o->Mcol[k], 0, sizeof o->Mcol[k]);
    o->Mqq[k] = 1.0;
  }

  /* gravity in Fr1 */
  double g0[3] = {0, 0, -p->g}, g1[3];
  matTVec(g1, R, g0);

  /* kinematics of the four wheels */
  for (int k = 0; k < nw; k++)
    if (c->h.kin(c->h.ud, k, s->q0[k], in->q1[k], NULL, &o->kc[k]) < 0) return -1;
  c->h.susp(c->h.ud, o->kc, s->q0, qd0, o->Qsusp);
  for (int k = 0; k < nw; k++) f[6 + k] += o->Qsusp[k];

  /* vehicle body: gravity, aerodynamics, velocity terms */
  double vb[3], ab[3], Fb[3], Tb[3], Iw[3];
  cross(vb, w, p->com);
  axpy(vb, 1, v);
  cross(ab, w, vb);                       /* a_rem = w x v_com (Fr1 rotates) */
  for (int i = 0; i < 3; i++) Fb[i] = p->mass * (g1[i] - ab[i]);
  matVec(Iw, p->I, w);
  cross(Tb, w, Iw);
  for (int i = 0; i < 3; i++) Tb[i] = -Tb[i];
  static const double zero[3] = {0, 0, 0};
  addBody(&ms, o, f, p->mass, p->I, p->com, zero, zero, -1, Fb, Tb);
  memset(o->Faero, 0, sizeof o->Faero);
  memset(o->Maero, 0, sizeof o->Maero);
  if (c->h.aero) {
    double w1[3], vair[3];
    matTVec(w1, R, in->wind);
    for (int i = 0; i < 3; i++) vair[i] = v[i] - w1[i];
    c->h.aero(c->h.ud, vair, o->Faero, o->Maero);
    for (int i = 0; i < 3; i++) {
      f[i] += o->Faero[i];
      f[3 + i] += o->Maero[i];
    }
  }
  /* an external point force and torque (the hitch): F in Fr1 at extP, its moment */
  if (in->extOn) {
    double F1[3], T1[3], pF[3];
    matTVec(F1, R, in->extF);
    matTVec(T1, R, in->extT);
    cross(pF, in->extP, F1);
    for (int i = 0; i < 3; i++) {
      f[i] += F1[i];
      f[3 + i] += pF[i] + T1[i];
    }
  }

  o->ekin = 0;
  o->epot = p->mass * p->g * (s->r[2] + dot(R[2], p->com));
  o->etire = 0;
  /* the carriers, in two passes around one call of the tire hook for all wheels (the tires
   * are evaluated as a batch): the kinematics up to the tire inputs, then the forces */
  carrierGeo geo[4];
  unsigned active = 0;
  for (int k = 0; k < nw; k++) {
    if (carrierToTire(c, k, &geo[k]) > 0) active |= 1u << k;
    else memset(&o->tout[k], 0, sizeof o->tout[k]);
  }
  if (active) c->h.tires(c->h.ud, active, o->tin, o->tout);
  for (int k = 0; k < nw; k++) carrierForces(c, k, g1, &geo[k], &ms, f);
  /* body kinetic energy */
  o->ekin += 0.5 * (p->mass * dot(vb, vb) + dot(w, Iw));

  o->msum = ms;
  if (blockSolve(o, &ms, f, o->udot) < 0) return -1;
  double wv[3];
  cross(wv, w, v);
  for (int i = 0; i < 3; i++) o->a1[i] = o->udot[i] + wv[i];
  return 0;
}

/* fmod(x, 2 pi): a rotation angle after one step is within 4 pi, where the subtraction is
 * exact (Sterbenz) and so is fmod's value, without its call */
static double wrapTurn(double x) {
  const double turn = 2 * M_PI;
  if (x < turn && x > -turn) return x;
  if (x < 2 * turn && x > -2 * turn) return x > 0 ? x - turn : x + turn;
  return fmod(x, turn);
}

/* the brake as Coulomb friction on the spin: it stops the wheel but never reverses it.
 * I: the spin inertia of cm_vhclSpinInertia */
static double spinUpdate(double om, double dt, double I, double tau, double Tbrake) {
  double om1 = om + dt * tau / I;
  double dmax = dt * Tbrake / I;
  if (om1 > dmax) return om1 - dmax;
  if (om1 < -dmax) return om1 + dmax;
  return 0.0;
}

int cm_vhclStep(cmVhcl* c) {
  if (cm_vhclEval(c) < 0) return -1;
  cmVhclState* s = &c->s;
  const double dt = c->dt;
  /* speeds first (semi-implicit Euler) */
  for (int i = 0; i < CM_VHCL_NU; i++) {
    double ud = c->o.udot[i] - c->damp_settle * s->u[i];
    s->u[i] += dt * ud;
  }
  /* wheel spin: the powertrain's when there is one, else free wheels with drive and brake */
  int usePt = c->h.spin && c->damp_settle <= 0;
  if (usePt && c->h.spin(c->h.ud, c->o.tauSpin, dt, s->om) < 0) return -1;
  const int nw = c->p.nwheel ? c->p.nwheel : 4;
  for (int k = 0; k < nw; k++) {
    double om = s->om[k];
    if (!usePt) {
      double tau = c->o.tauSpin[k] + c->in.Tdrive[k];
      om = spinUpdate(s->om[k], dt, cm_vhclSpinInertia(c->p.wheel[k].Ispin, c->o.dTauSpin[k], dt), tau,
                      c->in.Tbrake[k]);
    }
    if (c->damp_settle > 0) om = 0;
    s->om[k] = om;
    s->rot[k] = wrapTurn(s->rot[k] + dt * om);
  }
  /* then positions with the new speeds */
  double v0[3];
  matVec(v0, c->o.R, s->u);
  for (int i = 0; i < 3; i++) s->r[i] += dt * v0[i];
  /* orientation: exact rotation by w dt about the body axis */
  cm_quatTurn(s->quat, s->u + 3, dt);
  for (int k = 0; k < nw; k++) s->q0[k] += dt * s->u[6 + k];
  return 0;
}

int cm_vhclSettle(cmVhcl* c, int maxsteps, double tol) {
  double keep = c->damp_settle;
  c->damp_settle = 20.0;                       /* about critical for the body modes */
  int n;
  for (n = 1; n <= maxsteps; n++) {
    if (cm_vhclStep(c) < 0) { c->damp_settle = keep; return -1; }
    double m = 0;
    for (int i = 0; i < CM_VHCL_NU; i++) {
      double a = fabs(c->s.u[i]) + fabs(c->o.udot[i]) * c->dt;
      if (a > m) m = a;
    }
    if (n > 50 && m < tol) break;
  }
  c->damp_settle = keep;
  memset(c->s.u, 0, sizeof c->s.u);
  memset(c->s.om, 0, sizeof c->s.om);
  return n > maxsteps ? -1 : n;
}

void cm_quatTurn(double quat[4], const double w[3], double dt) {
  double ang = norm(w) * dt;
  if (!(ang > 0)) return;
  double h = 0.5 * ang, sh, ch;
  cmu_sincos(h, &sh, &ch);
  sh /= norm(w);
  double e[4] = {ch, w[0] * sh, w[1] * sh, w[2] * sh};
  const double* q = quat;
  double r[4] = {q[0] * e[0] - q[1] * e[1] - q[2] * e[2] - q[3] * e[3],
                 q[0] * e[1] + q[1] * e[0] + q[2] * e[3] - q[3] * e[2],
                 q[0] * e[2] - q[1] * e[3] + q[2] * e[0] + q[3] * e[1],
                 q[0] * e[3] + q[1] * e[2] - q[2] * e[1] + q[3] * e[0]};
  double nq = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  for (int i = 0; i < 4; i++) quat[i] = r[i] / nq;
}
