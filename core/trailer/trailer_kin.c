/* trailer_kin.c - trailer suspension kinematics (spec 11.5): Sleeve, Crank, SemiTrailingArm */
#include "trailer/trailer.h"

#include "util/fastatan2.h"
#include "util/fastmath.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A = Rz(rz) Rx(rx) Ry(ry), as cm_kcRotZXY (spec 5.2) */
static void rotZXY(const double r[3], double A[3][3]) { cm_kcRotZXY(r, A, NULL); }

int cm_trKinInit(cmTrKin* k, int kind, const double wc[3], const double p1[3], const double p2[3],
                 double rx, double rz, char* err, size_t nerr) {
  memset(k, 0, sizeof *k);
  k->kind = kind;
  k->rd[0] = rx;
  k->rd[2] = rz;
  rotZXY(k->rd, k->Ad);
  if (kind == CM_TRSUSP_SLEEVE) {
    k->rho = 1;
    k->e[2] = 1;
    return 0;
  }
  double e[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  double n = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  if (!(n > 1e-6)) { snprintf(err, nerr, "the two points of the rotation axis coincide"); return -1; }
  for (int i = 0; i < 3; i++) {
    e[i] /= n;
    k->d[i] = wc[i] - p1[i];
  }
  /* rho = (e x d).z: the vertical speed of the wheel centre per unit rotation rate */
  double rho = e[0] * k->d[1] - e[1] * k->d[0];
  if (rho < 0) {
    for (int i = 0; i < 3; i++) e[i] = -e[i];
    rho = -rho;
  }
  if (!(rho > 1e-3)) {
    snprintf(err, nerr, "the rotation axis gives the wheel no vertical travel (lever %.3g m)", rho);
    return -1;
  }
  memcpy(k->e, e, sizeof e);
  k->rho = rho;
  int ident = 1;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) ident &= k->Ad[i][j] == (i == j ? 1.0 : 0.0);
  k->yCrank = ident && e[0] == 0 && e[2] == 0 && fabs(e[1]) == 1;
  k->om1 = e[1] / rho;
  return 0;
}

/* the y-axis crank (cmTrKin.yCrank): Re = [c 0 es; 0 1 0; -es 0 c] with es = e1 s; every
 * product and sum below is the one the general branch computes once its terms of a zero
 * factor (e0, e2, the zeros of Ad) are dropped, which leaves a non-zero value unchanged.
 * In parts: what depends on q0 (cm_trKinEvalY: t, ry, dt[0][0], dt[0][2]), what does not
 * (cm_trKinConstY: rx, rz, dt[0][1], dr[0], dt[1], dr[1], dl[1]), and the lengths l = -tz,
 * dl[0] = -dtz/dq0 (cm_trKinEval) */
void cm_trKinEvalY(const cmTrKin* k, double q0, cmKcOut* o) {
  const double* d = k->d;
  double e1 = k->e[1], th = q0 / k->rho, c, s;
  cmu_sincos(th, &s, &c);
  double C = 1 - c, es = e1 * s;
  double Rd0 = c * d[0] + es * d[2], Rd1 = (c + C) * d[1], Rd2 = -es * d[0] + c * d[2];
  o->t[0] = Rd0 - d[0];
  o->t[1] = Rd1 - d[1];
  o->t[2] = Rd2 - d[2];
  o->dt[0][0] = e1 * Rd2 / k->rho;
  o->dt[0][2] = -(e1 * Rd0) / k->rho;
  o->r[1] = cmu_atan2(es, c);         /* atan2(-A[2][0], A[2][2]) */
}

void cm_trKinConstY(const cmTrKin* k, cmKcOut* o) {
  o->r[0] = o->r[2] = 0.0;
  o->dt[0][1] = 0.0;
  o->dr[0][0] = 0.0;
  o->dr[0][1] = k->om1;
  o->dr[0][2] = 0.0;
  for (int i = 0; i < 3; i++) o->dt[1][i] = o->dr[1][i] = 0.0;
  for (int i = 0; i < CM_KC_NLEN; i++) o->dl[1][i] = 0.0;
}

void cm_trKinLanesInit(cmTrKinLanes* L, const cmTrKin* k, int n) {
  L->n = n;
  for (int l = 0; l < 4; l++) {
    const cmTrKin* x = &k[l < n ? l : 0];
    L->rho[l] = x->rho;
    L->e1[l] = x->e[1];
    L->d0[l] = x->d[0];
    L->d1[l] = x->d[1];
    L->d2[l] = x->d[2];
  }
}

/* cm_trKinEvalY in lanes, two wheels at a time (SSE2 vectors, the x86-64 baseline). Each
 * lane takes the operations of the scalar code in its order: cmu_sincos's branch for
 * |th| <= pi/4 (no reduction), cmu_atan2's for finite non-zero arguments with |y| <= x, there
 * cmu_atan's two polynomials (argument <= 2^-6, <= 1/4; the second only where a lane needs
 * it, the one of each lane chosen by a blend). A pair with a lane outside these branches (a table argument of the
 * atan, th = 0, NaN, ...) takes the scalar cm_trKinEvalY. */
typedef double tr2d __attribute__((vector_size(16)));
typedef long long tr2m __attribute__((vector_size(16)));
#define TR2(x) ((tr2d){(x), (x)})

static void evalY2(const cmTrKinLanes* L, const cmTrKin* k, int l0, const double q0[], cmKcOut o[]) {
  tr2d q, rho, e1, d0, d1, d2;
  memcpy(&q, q0 + l0, sizeof q);
  memcpy(&rho, L->rho + l0, sizeof q);
  memcpy(&e1, L->e1 + l0, sizeof q);
  memcpy(&d0, L->d0 + l0, sizeof q);
  memcpy(&d1, L->d1 + l0, sizeof q);
  memcpy(&d2, L->d2 + l0, sizeof q);
  const tr2m sign = {(long long)0x8000000000000000ull, (long long)0x8000000000000000ull};
  tr2d th = q / rho;
  /* cmu_sincos, |th| <= pi/4 */
  tr2d z = th * th, g = TR2(CMU_FM_S5), h = TR2(CMU_FM_C5);
  g = CMU_FM_S4 + z * g;
  g = CMU_FM_S3 + z * g;
  g = CMU_FM_S2 + z * g;
  g = CMU_FM_S1 + z * g;
  g = CMU_FM_S0 + z * g;
  tr2d s = th * (1 + z * g);
  h = CMU_FM_C4 + z * h;
  h = CMU_FM_C3 + z * h;
  h = CMU_FM_C2 + z * h;
  h = CMU_FM_C1 + z * h;
  h = CMU_FM_C0 + z * h;
  tr2d c = 1 - 0.5 * z + z * z * h;
  /* the kinematics (cm_trKinEvalY) */
  tr2d C = 1 - c, es = e1 * s;
  tr2d Rd0 = c * d0 + es * d2, Rd1 = (c + C) * d1, Rd2 = -es * d0 + c * d2;
  tr2d t0 = Rd0 - d0, t1 = Rd1 - d1, t2 = Rd2 - d2;
  tr2d dt00 = e1 * Rd2 / rho, dt02 = -(e1 * Rd0) / rho;
  /* cmu_atan2(es, c) for 0 < |es| <= c < inf: cmu_atan(|es| / c) with the sign of es */
  tr2d ay = (tr2d)((tr2m)es & ~sign), a = ay / c;
  tr2d x2 = a * a;
  tr2d p1 = a * (1 + x2 * (CMU_FM_A0 + x2 * (CMU_FM_A1 + x2 * CMU_FM_A2))), r1 = p1;
  tr2m small = a <= TR2(0x1p-6);
  if (!(small[0] & small[1])) {
    tr2d m = CMU_FM_ATANMID_G(x2);           /* cmu_fmAtanMid's g, lane-wise */
    tr2d p2 = a + a * x2 * m;
    r1 = (tr2d)(((tr2m)p1 & small) | ((tr2m)p2 & ~small));
  }
  r1 = (tr2d)((tr2m)r1 | ((tr2m)es & sign));
  /* both lanes on those branches (NaN fails every comparison) */
  tr2d ath = (tr2d)((tr2m)th & ~sign);
  tr2m ok = (ath <= TR2(0x1.921fb54442d18p-1)) & (ay > TR2(0.0)) & (ay <= c) & (c < TR2(INFINITY)) &
            (a <= TR2(0.25));
  if (!(ok[0] & ok[1])) {
    for (int l = l0; l < l0 + 2; l++) cm_trKinEvalY(&k[l], q0[l], &o[l]);
    return;
  }
  for (int l = 0; l < 2; l++) {
    cmKcOut* x = &o[l0 + l];
    x->t[0] = t0[l];
    x->t[1] = t1[l];
    x->t[2] = t2[l];
    x->dt[0][0] = dt00[l];
    x->dt[0][2] = dt02[l];
    x->r[1] = r1[l];
  }
}

/* not inlined into the kinematics hook, which the EOM calls for every wheel: the hook's
 * other calls stay short */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
void cm_trKinEvalYN(const cmTrKinLanes* L, const cmTrKin* k, const double q0[4], cmKcOut o[]) {
  for (int l0 = 0; l0 < L->n; l0 += 2) evalY2(L, k, l0, q0, o);
}

void cm_trKinEval(const cmTrKin* k, double q0, cmKcOut* o) {
  if (k->yCrank) {
    cm_trKinEvalY(k, q0, o);
    cm_trKinConstY(k, o);
    for (int i = 0; i < CM_KC_NLEN; i++) {
      o->l[i] = -o->t[2];
      o->dl[0][i] = -o->dt[0][2];
    }
    return;
  }
  memset(o, 0, sizeof *o);
  if (k->kind == CM_TRSUSP_SLEEVE) {
    /* a straight vertical guide: no change of camber or toe (11.5.2) */
    o->t[2] = q0;
    o->dt[0][2] = 1;
    memcpy(o->r, k->rd, sizeof o->r);
  } else {
    /* rotation by theta about e (Rodrigues): t = Re d - d, A = Re Ad */
    const double* e = k->e;
    double th = q0 / k->rho, c, s;
    cmu_sincos(th, &s, &c);
    double C = 1 - c;
    double Re[3][3] = {
        {c + e[0] * e[0] * C, e[0] * e[1] * C - e[2] * s, e[0] * e[2] * C + e[1] * s},
        {e[1] * e[0] * C + e[2] * s, c + e[1] * e[1] * C, e[1] * e[2] * C - e[0] * s},
        {e[2] * e[0] * C - e[1] * s, e[2] * e[1] * C + e[0] * s, c + e[2] * e[2] * C}};
    double Rd[3], A[3][3];
    for (int i = 0; i < 3; i++) {
      Rd[i] = Re[i][0] * k->d[0] + Re[i][1] * k->d[1] + Re[i][2] * k->d[2];
      o->t[i] = Rd[i] - k->d[i];
      for (int j = 0; j < 3; j++) A[i][j] = Re[i][0] * k->Ad[0][j] + Re[i][1] * k->Ad[1][j] + Re[i][2] * k->Ad[2][j];
    }
    /* d t / d q0 = (e x Re d) / rho */
    o->dt[0][0] = (e[1] * Rd[2] - e[2] * Rd[1]) / k->rho;
    o->dt[0][1] = (e[2] * Rd[0] - e[0] * Rd[2]) / k->rho;
    o->dt[0][2] = (e[0] * Rd[1] - e[1] * Rd[0]) / k->rho;
    /* Z-X-Y cardan angles of A (A[2][1] = sin rx, A[2][0] = -cos rx sin ry, ...) */
    double sx = fmax(-1.0, fmin(1.0, A[2][1]));
    /* a crank about the y axis without design camber and toe keeps rx = rz = 0: the zero
     * cases without the library calls, with the same values (asin, sin of +-0 = +-0, cos
     * of it 1, atan2(+-0, x > 0) = +-0) */
    int rx0 = sx == 0, rz0 = A[0][1] == 0 && A[1][1] > 0;
    o->r[0] = rx0 ? sx : asin(sx);
    o->r[1] = cmu_atan2(-A[2][0], A[2][2]);
    o->r[2] = rz0 ? -A[0][1] : cmu_atan2(-A[0][1], A[1][1]);
    /* angle rates for the angular velocity e / rho per unit q0: the inverse of
     * om = (cz drx - sz cx dry, sz drx + cz cx dry, sx dry + drz) */
    double cx = rx0 ? 1.0 : cmu_cos(o->r[0]), cz = 1.0, sz = o->r[2];
    if (!rz0) cmu_sincos(o->r[2], &sz, &cz);
    double om[3] = {e[0] / k->rho, e[1] / k->rho, e[2] / k->rho};
    double drx = cz * om[0] + sz * om[1];
    double dry = (-sz * om[0] + cz * om[1]) / cx;
    o->dr[0][0] = drx;
    o->dr[0][1] = dry;
    o->dr[0][2] = om[2] - sx * dry;
  }
  /* every force element acts along the wheel travel: l = -tz (spec 4.2-4.5 default) */
  for (int i = 0; i < CM_KC_NLEN; i++) {
    o->l[i] = -o->t[2];
    o->dl[0][i] = -o->dt[0][2];
  }
}
