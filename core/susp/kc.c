/* kc.c - the K&C chain: superposition of the models in order (EQ 16), the
 * left/right projection of parameter sets and the Z-X-Y joint rotation. */
#include "kc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "kc_impl.h"
#include "util/clones.h"

const char* const cm_kcQuantityName[CM_KC_NQ] = {
    "tx", "ty", "tz", "rx", "ry", "rz", "lSpring", "lDamp", "lBuf", "lStabi",
};

/* mirroring at the vehicle's x-z plane (Fig. 5.2-5.5): ty, rx, rz change sign,
 * tx (Fig. 5.6), tz (Fig. 5.7), ry (Fig. 5.4) and the lengths do not */
static const double mirrorQ[CM_KC_NQ] = {1, -1, 1, -1, 1, -1, 1, 1, 1, 1};
/* loads are mirrored the same way: Fy is a translation, Mx and Mz rotations */
static const double mirrorIn[CM_KC_NIN] = {1, -1, 1, -1, 1, -1, 1};

int cm_kcQuantity(const char* name) {
  for (int q = 0; q < CM_KC_NQ; q++)
    if (strcmp(name, cm_kcQuantityName[q]) == 0) return q;
  return -1;
}

cmKcModel* cm_kcNew(cmKcKind kind) {
  cmKcModel* m = calloc(1, sizeof *m);
  if (!m) return NULL;
  m->kind = kind;
  m->q1s = 1;
  for (int q = 0; q < CM_KC_NQ; q++) m->s[q] = 1;
  for (int i = 0; i < CM_KC_NIN; i++) m->si[i] = 1;
  for (int j = 0; j < CM_KC_MAXCOL; j++) {
    m->col[j] = -1;
    m->fac[j] = 1;
  }
  if (kind == CM_KC_LINEAR || kind == CM_KC_LINEAR2D) {
    m->c[CM_KC_TZ][1] = 1;                               /* tz default 0 1 0 */
    for (int q = CM_KC_QSPRING; q <= CM_KC_QSTABI; q++) m->c[q][1] = -1;  /* 0 -1 0 */
  }
  return m;
}

void cm_kcModelFree(cmKcModel* m) {
  if (!m) return;
  free(m->arg0);
  free(m->arg1);
  free(m->data);
  free(m);
}

void cm_kcMirror(cmKcModel* m) {
  for (int q = 0; q < CM_KC_NQ; q++) m->s[q] *= mirrorQ[q];
  for (int i = 0; i < CM_KC_NIN; i++) m->si[i] *= mirrorIn[i];
  if (m->q1steer) m->q1s = -m->q1s;                    /* rack travel is along y */
}

void cm_kcFree(cmKcChain* c) {
  for (int i = 0; i < c->nkin; i++) cm_kcModelFree(c->kin[i]);
  for (int i = 0; i < c->ncom; i++) cm_kcModelFree(c->com[i]);
  memset(c, 0, sizeof *c);
}

void cm_kcRotZXY(const double r[3], double A[3][3], double dA[3][3][3]) {
  double cx = cos(r[0]), sx = sin(r[0]), cy = cos(r[1]), sy = sin(r[1]);
  double cz = cos(r[2]), sz = sin(r[2]);
  double Rx[3][3] = {{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}};
  double Ry[3][3] = {{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}};
  double Rz[3][3] = {{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}};
  double dRx[3][3] = {{0, 0, 0}, {0, -sx, -cx}, {0, cx, -sx}};
  double dRy[3][3] = {{-sy, 0, cy}, {0, 0, 0}, {-cy, 0, -sy}};
  double dRz[3][3] = {{-sz, -cz, 0}, {cz, -sz, 0}, {0, 0, 0}};
  /* three products Z * X * Y, with one factor replaced by its derivative */
  const double (*f[4][3])[3] = {
      {Rz, Rx, Ry}, {Rz, dRx, Ry}, {Rz, Rx, dRy}, {dRz, Rx, Ry},
  };
  for (int k = 0; k < (dA ? 4 : 1); k++) {
    double T[3][3], (*out)[3] = k == 0 ? A : dA[k - 1];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        T[i][j] = 0;
        for (int n = 0; n < 3; n++) T[i][j] += f[k][0][i][n] * f[k][1][n][j];
      }
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        out[i][j] = 0;
        for (int n = 0; n < 3; n++) out[i][j] += T[i][n] * f[k][2][n][j];
      }
  }
}

typedef struct acc {
  double v[CM_KC_NQ], dv[2][CM_KC_NQ];
} acc;

/* one model's contribution, projected with the model's signs */
static void addSigned(const cmKcModel* m, acc* a, const double v[CM_KC_NQ],
                      const double dv[2][CM_KC_NQ], double dq1s) {
  for (int q = 0; q < CM_KC_NQ; q++) {
    a->v[q] += m->s[q] * v[q];
    a->dv[0][q] += m->s[q] * dv[0][q];
    a->dv[1][q] += m->s[q] * dq1s * dv[1][q];
  }
}

static void setZero(const cmKcModel* m, acc* a) {
  int mask[CM_KC_NQ];
  cm_kcSetZeroMask(m, mask);
  for (int q = 0; q < CM_KC_NQ; q++)
    if (mask[q]) a->v[q] = a->dv[0][q] = a->dv[1][q] = 0;
}

/* the self load as the compliance model sees it: Fr1 or Fr2 components (at the
 * current carrier rotation), then the model's signs */
static void modelLoad(const cmKcModel* m, const cmKcLoad* ld, const acc* kin, const acc* com,
                      double in[CM_KC_NIN], double din[2][CM_KC_NIN], double inOpp[CM_KC_NIN]) {
  double raw[CM_KC_NIN] = {ld->f[0], ld->f[1], ld->f[2], ld->m[0], ld->m[1], ld->m[2], ld->fDamp};
  double opp[CM_KC_NIN] = {ld->fo[0], ld->fo[1], ld->fo[2], ld->mo[0], ld->mo[1], ld->mo[2],
                           ld->fDampOpp};
  memset(din, 0, 2 * sizeof din[0]);
  if (m->fr2) {
    double r[3], dr[2][3], A[3][3], dA[3][3][3], x[CM_KC_NIN];
    for (int i = 0; i < 3; i++) {
      r[i] = kin->v[CM_KC_RX + i] + com->v[CM_KC_RX + i];
      for (int k = 0; k < 2; k++) dr[k][i] = kin->dv[k][CM_KC_RX + i] + com->dv[k][CM_KC_RX + i];
    }
    cm_kcRotZXY(r, A, dA);
    memcpy(x, raw, sizeof x);
    for (int v3 = 0; v3 < 2; v3++)           /* force, then torque: x2 = A^T x1 */
      for (int i = 0; i < 3; i++) {
        double s = 0;
        for (int n = 0; n < 3; n++) s += A[n][i] * x[3 * v3 + n];
        raw[3 * v3 + i] = s;
        for (int k = 0; k < 2; k++) {
          double d = 0;
          for (int j = 0; j < 3; j++)
            for (int n = 0; n < 3; n++) d += dA[j][n][i] * dr[k][j] * x[3 * v3 + n];
          din[k][3 * v3 + i] = m->si[3 * v3 + i] * d;
        }
      }
  }
  for (int i = 0; i < CM_KC_NIN; i++) {
    in[i] = m->si[i] * raw[i];
    inOpp[i] = m->si[i] * opp[i];
  }
}

/* Linear / Linear2D (EQ 17-18) evaluated at the model's q1 and added with its signs: the
 * operations of cm_kcLinearEval + addSigned without the intermediate arrays (Linear: the
 * d/dq1 term adds s * 0 to a sum that starts at +0, which changes nothing) */
static void addLinear(const cmKcModel* m, acc* a, double q0, double q1) {
  const double q1m = m->q1s * q1;
  if (m->kind == CM_KC_LINEAR2D) {
    for (int q = 0; q < CM_KC_NQ; q++) {
      const double* k = m->c[q];
      a->v[q] += m->s[q] * (k[0] + k[1] * q0 + k[2] * q1m);   /* EQ 18 */
      a->dv[0][q] += m->s[q] * k[1];
      a->dv[1][q] += m->s[q] * m->q1s * k[2];
    }
  } else {
    for (int q = 0; q < CM_KC_NQ; q++) {
      const double* k = m->c[q];
      a->v[q] += m->s[q] * (k[0] + k[1] * q0);                 /* EQ 17 */
      a->dv[0][q] += m->s[q] * k[1];
    }
  }
}

/* quantities q0 .. q0 + n - 1 of a chain of one Linear / Linear2D model straight into the
 * output arrays: the same values as addLinear on a zeroed sum (0 + x, which turns -0 into +0).
 * Each quantity's parameters are read into locals before its three stores: the outputs may
 * alias the model as far as the compiler knows, so it would read them again after each store */
static inline void linearOut(const cmKcModel* m, int q0i, int n, double q0, double q1m, double* v,
                      double* d0, double* d1) {
  const double q1s = m->q1s;
  if (m->kind == CM_KC_LINEAR2D) {
    for (int i = 0; i < n; i++) {
      const int q = q0i + i;
      const double s = m->s[q], k0 = m->c[q][0], k1 = m->c[q][1], k2 = m->c[q][2];
      const double vi = 0.0 + s * (k0 + k1 * q0 + k2 * q1m);      /* EQ 18 */
      const double d0i = 0.0 + s * k1, d1i = 0.0 + s * q1s * k2;
      v[i] = vi;
      d0[i] = d0i;
      d1[i] = d1i;
    }
  } else {
    for (int i = 0; i < n; i++) {
      const int q = q0i + i;
      const double s = m->s[q], k0 = m->c[q][0], k1 = m->c[q][1];
      const double vi = 0.0 + s * (k0 + k1 * q0);                 /* EQ 17 */
      const double d0i = 0.0 + s * k1;
      v[i] = vi;
      d0[i] = d0i;
      d1[i] = 0.0;
    }
  }
}

/* cm_kcEval of any other chain (out of line: the common chain needs no stack frame) */
static __attribute__((noinline)) int evalGeneral(const cmKcChain* c, double q0, double q1,
                                                 const cmKcLoad* load, cmKcOut* out) {
  acc kin, com;
  double v[CM_KC_NQ], dv[2][CM_KC_NQ];
  const int withCom = load && c->ncom > 0;
  memset(&kin, 0, sizeof kin);
  for (int i = 0; i < c->nkin; i++) {
    const cmKcModel* m = c->kin[i];
    if (m->kind == CM_KC_LINEAR || m->kind == CM_KC_LINEAR2D) {
      addLinear(m, &kin, q0, q1);
      continue;
    }
    if (m->kind == CM_KC_SETZERO) {
      setZero(m, &kin);
      continue;
    }
    /* MapNL, or a compliance kind in the Kin chain (an error) */
    if (m->kind != CM_KC_MAPNL || cm_kcMapNLEval(m, q0, m->q1s * q1, v, dv) != 0) {
      memset(out, 0, sizeof *out);
      return -1;
    }
    addSigned(m, &kin, v, (const double (*)[CM_KC_NQ])dv, m->q1s);
  }
  /* compliance: only with loads (without, its models add nothing and SetZero clears zeros) */
  if (withCom) {
    memset(&com, 0, sizeof com);
    for (int i = 0; i < c->ncom; i++) {
      const cmKcModel* m = c->com[i];
      if (m->kind == CM_KC_SETZERO) {
        setZero(m, &com);
        continue;
      }
      double in[CM_KC_NIN], din[2][CM_KC_NIN], inOpp[CM_KC_NIN];
      modelLoad(m, load, &kin, &com, in, din, inOpp);
      if (cm_kcComplEval(m, q0, in, (const double (*)[CM_KC_NIN])din, inOpp, v, dv) != 0) {
        memset(out, 0, sizeof *out);
        return -1;
      }
      addSigned(m, &com, v, (const double (*)[CM_KC_NQ])dv, 1);
    }
    for (int q = 0; q < CM_KC_NQ; q++) {
      kin.v[q] += com.v[q];
      kin.dv[0][q] += com.dv[0][q];
      kin.dv[1][q] += com.dv[1][q];
    }
  }
  /* the sum of both chains (kin alone: adding the +0 of an empty compliance sum changes
   * nothing, a sum that starts at +0 is never -0), split into translations, rotations and
   * lengths */
  for (int q = 0; q < 3; q++) {
    out->t[q] = kin.v[q];
    out->dt[0][q] = kin.dv[0][q];
    out->dt[1][q] = kin.dv[1][q];
    out->r[q] = kin.v[3 + q];
    out->dr[0][q] = kin.dv[0][3 + q];
    out->dr[1][q] = kin.dv[1][3 + q];
  }
  for (int q = 0; q < CM_KC_NLEN; q++) {
    out->l[q] = kin.v[6 + q];
    out->dl[0][q] = kin.dv[0][6 + q];
    out->dl[1][q] = kin.dv[1][6 + q];
  }
  return 0;
}

_Static_assert(sizeof ((cmKcChain*)0)->pk[0] == CM_KC_NQ * sizeof(double), "pk per quantity");

void cm_kcPrepare(cmKcChain* c) {
  c->prep = 0;
  if (c->nkin != 1) return;
  const cmKcModel* m = c->kin[0];
  if (m->kind != CM_KC_LINEAR && m->kind != CM_KC_LINEAR2D) return;
  /* s (a + b) = s a + s b and s (k q) = (s k) q exactly for s = +-1 only (rounding to
   * nearest is symmetric); other signs keep the direct path */
  if (!(m->q1s == 1.0 || m->q1s == -1.0)) return;
  for (int q = 0; q < CM_KC_NQ; q++)
    if (!(m->s[q] == 1.0 || m->s[q] == -1.0)) return;
  /* the derivatives as linearOut forms them (any q0, q1: they do not depend on them) */
  const double q1m = m->q1s * 0.0;
  linearOut(m, CM_KC_TX, 3, 0.0, q1m, c->pre.t, c->pre.dt[0], c->pre.dt[1]);
  linearOut(m, CM_KC_RX, 3, 0.0, q1m, c->pre.r, c->pre.dr[0], c->pre.dr[1]);
  linearOut(m, CM_KC_QSPRING, CM_KC_NLEN, 0.0, q1m, c->pre.l, c->pre.dl[0], c->pre.dl[1]);
  for (int q = 0; q < CM_KC_NQ; q++) {
    c->pk[0][q] = m->s[q] * m->c[q][0];
    c->pk[1][q] = m->s[q] * m->c[q][1];
    c->pk[2][q] = m->s[q] * m->q1s * m->c[q][2];
  }
  c->prep = m->kind == CM_KC_LINEAR2D ? 2 : 1;
  /* Linear2D at q1 = +-0 (a wheel without steering) takes the Linear path: there k2 q1 is a
   * zero, and a + (+-0) is a except for a = -0, which the 0 + turns into +0 either way - for
   * finite k2 only (inf 0 is NaN) */
  c->q1zero = 1;
  for (int q = 0; q < CM_KC_NQ; q++) c->q1zero &= isfinite(c->pk[2][q]) != 0;
}

/* the values of a prepared chain: 0 + s (k0 + k1 q0 + k2 q1m) (EQ 17-18) as (s k0 + (s k1)
 * q0) + (s q1s k2) q1, the same bits for s, q1s = +-1 (the 0 + still turns -0 into +0), all
 * ten in one loop over a local array (no store can alias the coefficients: it vectorizes) */
static inline __attribute__((always_inline)) void prepValues(const cmKcChain* c, double q0, double q1,
                                                             cmKcOut* out) {
  const double *k0 = c->pk[0], *k1 = c->pk[1], *k2 = c->pk[2];
  double v[CM_KC_NQ];
  if (c->prep == 2 && !(q1 == 0.0 && c->q1zero))
    for (int q = 0; q < CM_KC_NQ; q++) v[q] = 0.0 + ((k0[q] + k1[q] * q0) + k2[q] * q1);
  else
    for (int q = 0; q < CM_KC_NQ; q++) v[q] = 0.0 + (k0[q] + k1[q] * q0);
  memcpy(out->t, v + CM_KC_TX, sizeof out->t);
  memcpy(out->r, v + CM_KC_RX, sizeof out->r);
  memcpy(out->l, v + CM_KC_QSPRING, sizeof out->l);
}

/* AVX2 clone: the ten values four to an instruction (the same operations, so the same
 * bits: util/clones.h) */
CMU_CLONES int cm_kcEvalValues(const cmKcChain* c, double q0, double q1, cmKcOut* out) {
  if (!c->prep || c->ncom > 0) return -1;
  prepValues(c, q0, q1, out);
  return 0;
}

int cm_kcEval(const cmKcChain* c, double q0, double q1, const cmKcLoad* load, cmKcOut* out) {
  if (c->prep && c->nkin == 1 && !(load && c->ncom > 0)) {
    /* the common chain, prepared: the values, the derivatives copied */
    prepValues(c, q0, q1, out);
    memcpy(out->dt, c->pre.dt, sizeof out->dt);
    memcpy(out->dr, c->pre.dr, sizeof out->dr);
    memcpy(out->dl, c->pre.dl, sizeof out->dl);
    return 0;
  }
  if (c->nkin == 1 && !(load && c->ncom > 0) &&
      (c->kin[0]->kind == CM_KC_LINEAR || c->kin[0]->kind == CM_KC_LINEAR2D)) {
    /* the common chain: one linear kinematics model, no compliance loads */
    const cmKcModel* m = c->kin[0];
    const double q1m = m->q1s * q1;
    linearOut(m, CM_KC_TX, 3, q0, q1m, out->t, out->dt[0], out->dt[1]);
    linearOut(m, CM_KC_RX, 3, q0, q1m, out->r, out->dr[0], out->dr[1]);
    linearOut(m, CM_KC_QSPRING, CM_KC_NLEN, q0, q1m, out->l, out->dl[0], out->dl[1]);
    return 0;
  }
  return evalGeneral(c, q0, q1, load, out);
}

int cm_kcInterval(const double* x, int n, double at) {
  if (n < 2) return 0;
  int lo = 0, hi = n - 2;
  while (lo < hi) {                                 /* last i with x[i] <= at, at least 0 */
    int mid = (lo + hi + 1) / 2;
    if (x[mid] <= at)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

double cm_kcInterp(const double* x, int n, const double* y, int stride, double at,
                   double* slope) {
  if (n < 2) {
    *slope = 0;
    return n == 1 ? y[0] : 0;
  }
  int i = cm_kcInterval(x, n, at);
  double y0 = y[i * stride], y1 = y[(i + 1) * stride];
  *slope = (y1 - y0) / (x[i + 1] - x[i]);
  return y0 + *slope * (at - x[i]);
}
