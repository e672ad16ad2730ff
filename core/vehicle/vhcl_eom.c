/* vhcl_eom.c - the car's equations of motion: Kane's method over body and carriers */
#include "vhcl_eom.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "util/clones.h"
#include "util/fastmath.h"
#include "util/vec4.h"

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

/* sines and cosines of a carrier's cardan angles (X and Z come from the carriers' lanes) */
typedef struct cardanSC {
  double cx, sx, cy, sy, cz, sz;
} cardanSC;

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
static void addBody(massSum* restrict ms, cmVhclOut* o, double f[restrict CM_VHCL_NU], double m, const double I[3][3],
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
CMU_CLONES static int blockSolve(const cmVhclOut* o, const massSum* ms, const double f[CM_VHCL_NU],
                                 int nw, double x[CM_VHCL_NU]) {
  /* S = A - sum_k b_k b_k' / D_k over the wheels k, in its lower triangle (all the Cholesky
   * reads): columns 0-3 of each row as one lane vector, held in registers while the wheels'
   * terms come off in the wheels' order (element by element the operations of a plain
   * loop, so the same bits), the three elements right of column 3 alone. A (bodyBlock's
   * lower triangle) is written in directly. Absent wheels (k >= nw: no column, unit
   * diagonal, no force) change nothing. */
  union {
    cmv4d v[6][2];          /* rows padded to 8 doubles: columns 0-3 are one aligned vector */
    double d[6][8];
  } S;
  double r[6];
  {
    const double m = ms->m, *c = ms->mc, *J = ms->J;
    cmv4d row[6] = {{m, 0, 0, 0},          {0, m, 0, -c[2]},       {0, 0, m, c[1]},
                    {0, -c[2], c[1], J[0]}, {c[2], 0, -c[0], J[1]}, {-c[1], c[0], 0, J[3]}};
    double s44 = J[2], s54 = J[4], s55 = J[5];
    for (int i = 0; i < 6; i++) r[i] = f[i];
    for (int k = 0; k < nw; k++) {
      const double* Bk = o->Mcol[k];
      double id = 1.0 / o->Mqq[k];
      cmv4d b;
      memcpy(&b, Bk, sizeof b);
      for (int i = 0; i < 6; i++) {
        double bi = Bk[i] * id;
        r[i] -= bi * f[6 + k];
        row[i] -= cmv_set1(bi) * b;
      }
      double b4 = Bk[4] * id, b5 = Bk[5] * id;
      s44 -= b4 * Bk[4];
      s54 -= b5 * Bk[4];
      s55 -= b5 * Bk[5];
    }
    for (int i = 0; i < 6; i++) S.v[i][0] = row[i];
    S.d[4][4] = s44;
    S.d[5][4] = s54;
    S.d[5][5] = s55;
  }
  /* Cholesky S = L L' in the lower triangle; the loops unrolled whole (GCC does not by
   * itself for triangular bounds): no loop overhead on a 6 x 6 */
  CMU_UNROLL for (int j = 0; j < 6; j++) {
    double s = S.d[j][j];
    CMU_UNROLL for (int k = 0; k < j; k++) s -= S.d[j][k] * S.d[j][k];
    if (!(s > 0)) return -1;
    double d = sqrt(s), id = 1.0 / d;
    S.d[j][j] = d;
    CMU_UNROLL for (int i = j + 1; i < 6; i++) {
      double t = S.d[i][j];
      CMU_UNROLL for (int k = 0; k < j; k++) t -= S.d[i][k] * S.d[j][k];
      S.d[i][j] = t * id;
    }
  }
  CMU_UNROLL for (int i = 0; i < 6; i++) {     /* L y = r */
    double t = r[i];
    CMU_UNROLL for (int k = 0; k < i; k++) t -= S.d[i][k] * r[k];
    r[i] = t / S.d[i][i];
  }
  CMU_UNROLL for (int i = 5; i >= 0; i--) {    /* L' x = y */
    double t = r[i];
    CMU_UNROLL for (int k = i + 1; k < 6; k++) t -= S.d[k][i] * r[k];
    r[i] = t / S.d[i][i];
  }
  for (int i = 0; i < 6; i++) x[i] = r[i];
  for (int k = 0; k < 4; k++) {
    double t = f[6 + k];
    if (k < nw)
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

/* The four carriers side by side: every per-wheel quantity of the carrier pass is an array
 * over the wheels (structure of arrays, x[i][k] = component i of wheel k), and each step of
 * the arithmetic a loop over the four, which the compiler turns into vector instructions
 * (two SSE2 or one AVX2 operation per four wheels). Each wheel's arithmetic is the scalar
 * one, operation for operation, so the results do not depend on the vector width. The
 * hooks (road, tires) and the sums over the wheels (mass sums, forces, energies) stay in
 * wheel order. Lanes of absent wheels (a two-wheel trailer) are computed and ignored. */
#define EACH for (int l = 0; l < 4; l++)

typedef struct carriers4 {
  double cpos[3][4];          /* wheel centre in Fr1 */
  double I[6][4];             /* carrier inertia about its centre, Fr1 axes: 00 10 11 20 21 22 */
  double ey[3][4];            /* spin axis, Fr1 */
  double a[3][4], b[3][4], b1[3][4];  /* partial velocities of the centre, angular ones (q0, q1) */
  double cdot[3][4], omr[3][4];       /* centre and angular velocity relative to the body */
  double vk[3][4], omk[3][4];         /* absolute velocity of the centre, angular velocity */
  double n[3][4], xH[3][4], yH[3][4]; /* road normal and FrH axes, Fr1 */
  double rel1[3][4];                  /* centre to contact point, Fr1 */
  double wc2[4];                      /* height of the centre in Fr0 */
  double fz[4];
} carriers4;

/* r = a x b over the lanes (the operations of cross) */
static inline void cross4(double r[3][4], const double a[3][4], const double b[3][4]) {
  EACH {
    double x = a[1][l] * b[2][l] - a[2][l] * b[1][l], y = a[2][l] * b[0][l] - a[0][l] * b[2][l],
           z = a[0][l] * b[1][l] - a[1][l] * b[0][l];
    r[0][l] = x;
    r[1][l] = y;
    r[2][l] = z;
  }
}
/* the same with a the same vector in every lane (the body's w) */
static inline void cross4s(double r[3][4], const double a[3], const double b[3][4]) {
  EACH {
    double x = a[1] * b[2][l] - a[2] * b[1][l], y = a[2] * b[0][l] - a[0] * b[2][l],
           z = a[0] * b[1][l] - a[1] * b[0][l];
    r[0][l] = x;
    r[1][l] = y;
    r[2][l] = z;
  }
}
static inline void dot4(double r[4], const double a[3][4], const double b[3][4]) {
  EACH r[l] = a[0][l] * b[0][l] + a[1][l] * b[1][l] + a[2][l] * b[2][l];
}
/* R x and R' x for the body's R and a vector per lane */
static inline void matVec4(double r[3][4], const double M[3][3], const double a[3][4]) {
  for (int i = 0; i < 3; i++) EACH r[i][l] = M[i][0] * a[0][l] + M[i][1] * a[1][l] + M[i][2] * a[2][l];
}
static inline void matTVec4(double r[3][4], const double M[3][3], const double a[3][4]) {
  for (int i = 0; i < 3; i++) EACH r[i][l] = M[0][i] * a[0][l] + M[1][i] * a[1][l] + M[2][i] * a[2][l];
}
/* I x for the symmetric inertia per lane (rows as matVec reads the full matrix) */
static inline void inertiaVec4(double r[3][4], const double I[6][4], const double a[3][4]) {
  EACH {
    double x = I[0][l] * a[0][l] + I[1][l] * a[1][l] + I[3][l] * a[2][l];
    double y = I[1][l] * a[0][l] + I[2][l] * a[1][l] + I[4][l] * a[2][l];
    double z = I[3][l] * a[0][l] + I[4][l] * a[1][l] + I[5][l] * a[2][l];
    r[0][l] = x;
    r[1][l] = y;
    r[2][l] = z;
  }
}

/* the carriers' inertias in Fr1 and spin axes from their cardan angles. Rc diag(I) Rc'; for
 * a carrier symmetric about its axis (Ixx = Izz, as a wheel is) that is Ixx 1 + (Iyy - Ixx)
 * ey ey', which needs only the axis ey, i.e. not the third angle (the axis of the Y turn is
 * the wheel's own). ey is column 1 of cardanZXY either way. */
CMU_CLONES static void carrierInertia4(const cmVhcl* c, carriers4* restrict g, const double sx[4], const double cx[4],
                                       const double sz[4], const double cz[4]) {
  const cmVhclWheelPrm* wp = c->p.wheel;
  EACH {
    g->ey[0][l] = -sz[l] * cx[l];
    g->ey[1][l] = cz[l] * cx[l];
    g->ey[2][l] = sx[l];
  }
  int sym = 1;
  EACH sym &= wp[l].I[0] == wp[l].I[2];
  if (sym) {
    double ia[4], ie[4];
    EACH {
      ia[l] = wp[l].I[0];
      ie[l] = wp[l].I[1] - wp[l].I[0];
    }
    const double (*ey)[4] = g->ey;
    EACH {
      g->I[0][l] = ie[l] * ey[0][l] * ey[0][l] + ia[l];
      g->I[1][l] = ie[l] * ey[1][l] * ey[0][l] + 0.0;
      g->I[2][l] = ie[l] * ey[1][l] * ey[1][l] + ia[l];
      g->I[3][l] = ie[l] * ey[2][l] * ey[0][l] + 0.0;
      g->I[4][l] = ie[l] * ey[2][l] * ey[1][l] + 0.0;
      g->I[5][l] = ie[l] * ey[2][l] * ey[2][l] + ia[l];
    }
    return;
  }
  for (int l = 0; l < 4; l++) {
    if (wp[l].I[0] == wp[l].I[2]) {
      double ia = wp[l].I[0], ie = wp[l].I[1] - wp[l].I[0];
      for (int i = 0, m = 0; i < 3; i++)
        for (int j = 0; j <= i; j++, m++) g->I[m][l] = ie * g->ey[i][l] * g->ey[j][l] + (i == j ? ia : 0.0);
    } else {
      /* the full rotation: the lanes' X and Z angles and the third, Y */
      cardanSC sc = {cx[l], sx[l], 0, 0, cz[l], sz[l]};
      cmu_sincos(c->o.kc[l].r[1], &sc.sy, &sc.cy);
      double Rc[3][3];
      cardanZXY(Rc, &sc);
      const double* I = wp[l].I;
      for (int i = 0, m = 0; i < 3; i++)
        for (int j = 0; j <= i; j++, m++)
          g->I[m][l] = Rc[i][0] * I[0] * Rc[j][0] + Rc[i][1] * I[1] * Rc[j][1] + Rc[i][2] * I[2] * Rc[j][2];
    }
  }
}

/* pass 1: the carriers' kinematics, the contact geometry, the normal loads and the tires'
 * inputs (o->tin); returns the wheels in contact (fz > 0) as bits. g (restrict: the
 * caller's own, reached by no other pointer) lets the compiler keep the lane loops free of
 * the overlap checks it would otherwise add against c's arrays. */
CMU_CLONES static unsigned carriersToTires(cmVhcl* c, int nw, carriers4* restrict g) {
  const cmVhclPrm* p = &c->p;
  const cmVhclState* s = &c->s;
  cmVhclOut* o = &c->o;
  const cmVhclInput* in = &c->in;
  double (*R)[3] = o->R;
  const double* v = s->u;
  const double* w = s->u + 3;
  const double* qd0 = s->u + 6;
  const cmVhclWheelPrm* wp = p->wheel;
  const cmKcOut* kc = o->kc;
  double sx[4], cx[4], sz[4], cz[4];
  {                                         /* the cardan angles' sines and cosines in lanes */
    double rx[4], rz[4];
    EACH {
      rx[l] = kc[l].r[0];
      rz[l] = kc[l].r[2];
    }
    cmv4d vs, vc;
    cmv_sincos(cmv_load(rx), &vs, &vc);
    cmv_store(sx, vs);
    cmv_store(cx, vc);
    cmv_sincos(cmv_load(rz), &vs, &vc);
    cmv_store(sz, vs);
    cmv_store(cz, vc);
  }
  for (int i = 0; i < 3; i++) EACH g->cpos[i][l] = wp[l].pos0[i] + kc[l].t[i];
  carrierInertia4(c, g, sx, cx, sz, cz);
  for (int i = 0; i < 3; i++) EACH {
    g->a[i][l] = kc[l].dt[0][i];
  }
  /* cardanRate: angular velocity of the Z-X-Y angle rates d, dz e_z + dx Rz e_x + dy Rz Rx e_y */
  EACH {
    const double* d = kc[l].dr[0];
    const double* e = kc[l].dr[1];
    g->b[0][l] = cz[l] * d[0] - sz[l] * cx[l] * d[1];
    g->b[1][l] = sz[l] * d[0] + cz[l] * cx[l] * d[1];
    g->b[2][l] = sx[l] * d[1] + d[2];
    g->b1[0][l] = cz[l] * e[0] - sz[l] * cx[l] * e[1];
    g->b1[1][l] = sz[l] * e[0] + cz[l] * cx[l] * e[1];
    g->b1[2][l] = sx[l] * e[1] + e[2];
  }
  for (int i = 0; i < 3; i++) EACH {
    g->cdot[i][l] = g->a[i][l] * qd0[l] + kc[l].dt[1][i] * in->qd1[l];
    g->omr[i][l] = g->b[i][l] * qd0[l] + g->b1[i][l] * in->qd1[l];
  }
  cross4s(g->vk, w, g->cpos);
  for (int i = 0; i < 3; i++) EACH {
    g->vk[i][l] += v[i] + g->cdot[i][l];
    g->omk[i][l] = w[i] + g->omr[i][l];
  }
  /* tire contact: the point of the wheel plane closest to the road plane under the
   * wheel centre (flat ground z = 0 without a road). The road answers in Fr0; the
   * contact geometry is done in Fr1 (the normal turned once), where the carrier's
   * velocities and the Kane terms are. */
  double wc0[3][4], n0[3][4], zr[4], mu[4];
  matVec4(wc0, R, g->cpos);
  for (int i = 0; i < 3; i++) EACH wc0[i][l] += 1 * s->r[i];
  EACH {
    n0[0][l] = 0;
    n0[1][l] = 0;
    n0[2][l] = 1;
    zr[l] = 0;
    mu[l] = in->mu;
  }
  if (c->h.surface)
    for (int k = 0; k < nw; k++) {
      double nk[3] = {0, 0, 1};
      c->h.surface(c->h.ud, k, wc0[0][k], wc0[1][k], &zr[k], nk, &mu[k]);
      for (int i = 0; i < 3; i++) n0[i][k] = nk[i];
    }
  double ny[4], d[3][4], dn[4], nd[4], dist[4], defl[4], rel0[3][4];
  double (*n)[4] = g->n, (*ey)[4] = g->ey, (*rel1)[4] = g->rel1;
  matTVec4(n, R, n0);
  dot4(ny, n, ey);
  for (int i = 0; i < 3; i++) EACH d[i][l] = -(n[i][l] - ny[l] * ey[i][l]);
  dot4(dn, d, d);
  EACH dn[l] = 1.0 / sqrt(dn[l]);
  for (int i = 0; i < 3; i++) EACH d[i][l] *= dn[l];
  /* centre to the road plane along d: n.(W + s d - (x, y, zr)) = 0 */
  dot4(nd, n, d);
  EACH {
    double hw = n0[2][l] * (wc0[2][l] - zr[l]);
    dist[l] = nd[l] < -1e-9 ? -hw / nd[l] : 1e9;
    defl[l] = wp[l].R0 - dist[l];
  }
  for (int i = 0; i < 3; i++) EACH rel1[i][l] = (defl[l] > 0 ? dist[l] : wp[l].R0) * d[i][l];
  matVec4(rel0, R, rel1);                   /* wheel centre to contact point in Fr0 */
  for (int k = 0; k < nw; k++)
    for (int i = 0; i < 3; i++) {
      o->wc0[k][i] = wc0[i][k];
      o->P0[k][i] = wc0[i][k] + rel0[i][k];
    }
  EACH g->wc2[l] = wc0[2][l];
  double (*xH)[4] = g->xH, nx[4];
  cross4(xH, ey, n);
  dot4(nx, xH, xH);
  EACH nx[l] = 1.0 / sqrt(nx[l]);
  for (int i = 0; i < 3; i++) EACH xH[i][l] *= nx[l];
  cross4(g->yH, n, xH);
  /* velocity of the contact point */
  double vP[3][4], vPn[4], vx[4], vy[4];
  cross4(vP, g->omk, rel1);
  for (int i = 0; i < 3; i++) EACH vP[i][l] = g->vk[i][l] + vP[i][l];
  dot4(vPn, vP, n);
  dot4(vx, vP, xH);
  dot4(vy, vP, g->yH);
  EACH {
    double fz = wp[l].cz * defl[l] - wp[l].dz * vPn[l];
    fz = fz < 0 ? 0 : fz;
    g->fz[l] = defl[l] > 0 ? fz : 0;
  }
  /* inclination (ISO 8855, as the MF tire wants it): positive for a positive rotation
   * about FrH x, the top of the wheel to the right; the axis ey then points up: ny > 0.
   * asin(ny) = atan(ny / sqrt(1 - ny^2)), |ny| < 1 (ey is a unit vector off the normal) */
  double camber[4];
  {
    double q[4];
    EACH q[l] = ny[l] / sqrt(1 - ny[l] * ny[l]);
    cmv_store(camber, cmv_atan(cmv_load(q)));
  }
  unsigned active = 0;
  for (int k = 0; k < nw; k++) {
    double fz = g->fz[k];
    if (defl[k] > 0) o->etire += 0.5 * wp[k].cz * defl[k] * defl[k];
    o->fz[k] = fz;
    cmTireIn* ti = &o->tin[k];
    ti->vP[0] = vx[k];
    ti->vP[1] = vy[k];
    ti->vP[2] = 0;
    ti->omega = s->om[k];
    ti->fz = fz;
    ti->camber = camber[k];
    ti->mu = mu[k];
    ti->dt = c->dt;
    if (fz > 0) active |= 1u << k;
  }
  return active;
}

/* pass 2, after the tires: the tire forces and torques in Fr1, the spin torques, and the
 * carriers' Kane terms into the mass sums and generalized forces */
CMU_CLONES static void carriersForces(cmVhcl* c, int nw, const double g1[3], const carriers4* restrict g,
                                      massSum* restrict ms, double f[CM_VHCL_NU]) {
  const cmVhclPrm* p = &c->p;
  const cmVhclState* s = &c->s;
  cmVhclOut* o = &c->o;
  const cmVhclInput* in = &c->in;
  const double* w = s->u + 3;
  const cmVhclWheelPrm* wp = p->wheel;
  const cmKcOut* kc = o->kc;
  const cmTireOut* to = o->tout;
  const double (*ey)[4] = g->ey;
  double F[3][4], T[3][4], Tw[3][4], tau[4], lx[3][4], lxe[4];
  for (int i = 0; i < 3; i++) EACH {
    F[i][l] = to[l].F[0] * g->xH[i][l] + to[l].F[1] * g->yH[i][l] + g->fz[l] * g->n[i][l];
    T[i][l] = to[l].T[0] * g->xH[i][l] + to[l].T[1] * g->yH[i][l] + to[l].T[2] * g->n[i][l];
  }
  /* torque about the wheel centre; its part about the axis spins the wheel */
  cross4(Tw, g->rel1, F);
  for (int i = 0; i < 3; i++) EACH T[i][l] += 1 * Tw[i][l];
  dot4(tau, T, ey);
  cross4(lx, g->rel1, g->xH);               /* the lever of Fx about the axis, (rel1 x xH).ey */
  dot4(lxe, lx, ey);
  for (int k = 0; k < nw; k++) {
    for (int i = 0; i < 3; i++) {
      o->Mtire1[k][i] = T[i][k];
      o->Ftire1[k][i] = F[i][k];
    }
    o->tauSpin[k] = tau[k];
    o->dTauSpin[k] = to[k].dFxdOm != 0.0 ? fmin(0.0, lxe[k] * to[k].dFxdOm) : 0.0;
  }
  /* what the carrier feels: the rest of the tire torque, and the reaction of drive and
   * brake about the axis (the applied brake torque is found in cm_vhclStep) */
  for (int i = 0; i < 3; i++) EACH T[i][l] += -tau[l] * ey[i][l];
  /* Kane terms of the carrier: F - m a_rem, T - I al_rem - om x I om */
  double tmp[3][4], arem[3][4], alrem[3][4], Iom[3][4], gyr[3][4], Ial[3][4];
  for (int i = 0; i < 3; i++) EACH tmp[i][l] = g->cdot[i][l] + g->vk[i][l];
  cross4s(arem, w, tmp);                    /* w x cdot + w x vk */
  for (int i = 0; i < 3; i++) EACH arem[i][l] += kc[l].dt[1][i] * in->qdd1[l];
  cross4s(alrem, w, g->omr);
  for (int i = 0; i < 3; i++) EACH alrem[i][l] += in->qdd1[l] * g->b1[i][l];
  inertiaVec4(Iom, g->I, g->omk);
  cross4(gyr, g->omk, Iom);
  inertiaVec4(Ial, g->I, alrem);
  for (int i = 0; i < 3; i++) EACH {
    F[i][l] = wp[l].mass * (g1[i] - arem[i][l]) + F[i][l];
    T[i][l] = T[i][l] - Ial[i][l] - gyr[i][l];
  }
  /* addBody's terms for each carrier (velocity v + w x c + a qd, angular velocity w + b qd):
   * generalized force V'F = [F ; c x F ; a.F], W'T = [0 ; T ; b.T]; mass sums m, m c and
   * m ((c.c) 1 - c c') + I; column of the compression speed [m a ; m c x a + I b], diagonal
   * m a.a + b.I b */
  double cF[3][4], cc[4], J[6][4], ca[3][4], Ib[3][4], aF[4], bT[4], aa[4], bIb[4], ek[4], vv[4], oI[4];
  const double (*cp)[4] = g->cpos;
  cross4(cF, cp, F);
  for (int i = 0; i < 3; i++) EACH cF[i][l] += T[i][l];
  dot4(cc, cp, cp);
  EACH {
    double m = wp[l].mass;
    J[0][l] = m * (cc[l] - cp[0][l] * cp[0][l]) + g->I[0][l];
    J[1][l] = g->I[1][l] - m * cp[1][l] * cp[0][l];
    J[2][l] = m * (cc[l] - cp[1][l] * cp[1][l]) + g->I[2][l];
    J[3][l] = g->I[3][l] - m * cp[2][l] * cp[0][l];
    J[4][l] = g->I[4][l] - m * cp[2][l] * cp[1][l];
    J[5][l] = m * (cc[l] - cp[2][l] * cp[2][l]) + g->I[5][l];
  }
  cross4(ca, cp, g->a);
  inertiaVec4(Ib, g->I, g->b);
  dot4(aF, g->a, F);
  dot4(bT, g->b, T);
  dot4(aa, g->a, g->a);
  dot4(bIb, g->b, Ib);
  dot4(vv, g->vk, g->vk);
  dot4(oI, g->omk, Iom);
  EACH ek[l] = 0.5 * (wp[l].mass * vv[l] + oI[l]) + 0.5 * wp[l].Ispin * s->om[l] * s->om[l];
  for (int k = 0; k < nw; k++) {
    double m = wp[k].mass;
    for (int i = 0; i < 3; i++) {
      f[i] += F[i][k];
      f[3 + i] += cF[i][k];
    }
    ms->m += m;
    for (int i = 0; i < 3; i++) ms->mc[i] += m * cp[i][k];
    for (int j = 0; j < 6; j++) ms->J[j] += J[j][k];
    f[6 + k] += aF[k] + bT[k];
    double* Bk = o->Mcol[k];
    for (int i = 0; i < 3; i++) {
      Bk[i] = m * g->a[i][k];
      Bk[3 + i] = m * ca[i][k] + Ib[i][k];
    }
    o->Mqq[k] = m * aa[k] + bIb[k];
    o->ekin += ek[k];
    o->epot += m * p->g * g->wc2[k];
  }
}

CMU_CLONES int cm_vhclEval(cmVhcl* c) {
  const cmVhclPrm* p = &c->p;
  cmVhclState* s = &c->s;
  cmVhclOut* o = &c->o;
  const cmVhclInput* in = &c->in;
  double (*R)[3] = o->R;
  memcpy(R, cm_vhclRot(c), sizeof o->R);
  const double* v = s->u;
  const double* w = s->u + 3;
  const double* qd0 = s->u + 6;
  massSum ms = {0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  double* restrict f = o->f;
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
  carriers4 geo;
  unsigned active = carriersToTires(c, nw, &geo);
  for (int k = 0; k < nw; k++)
    if (!(active & 1u << k)) memset(&o->tout[k], 0, sizeof o->tout[k]);
  if (active) c->h.tires(c->h.ud, active, o->tin, o->tout);
  carriersForces(c, nw, g1, &geo, &ms, f);
  /* body kinetic energy */
  o->ekin += 0.5 * (p->mass * dot(vb, vb) + dot(w, Iw));

  o->msum = ms;
  if (blockSolve(o, &ms, f, nw, o->udot) < 0) return -1;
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
