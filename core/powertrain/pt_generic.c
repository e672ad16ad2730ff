/* pt_generic.c - powertrain "Generic" GenFront / GenRear / Gen4WD (spec 8.2): the degrees of
 * freedom engine, clutch output and four wheels, every other shaft a linear combination of
 * them (differentials, 8.2.3), couplings (8.2.4) along relative speeds, one implicit step per
 * call. docs/MODELS.md derives the system solved here. */
#include "pt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846
#define NF CM_PT_NF           /* coordinates: E, [C in neutral], wheels FL FR RL RR */
#define NA CM_PT_NA           /* plus one multiplier per sticking coupling */
#define TWOPI (2.0 * PI)
#define MAXIT 24              /* active-set passes (brakes, engine drag, clutch limits) */
#define IC_MIN 1e-5           /* floor of the clutch-out inertia: it is a DOF in neutral */

static int hasDiff(int kind, int d) {
  if (kind == CM_PT_GEN4WD) return d != CM_PT_HANGON;
  if (kind == CM_PT_GEN2P2FRONT || kind == CM_PT_GEN2P2REAR) return d != CM_PT_CDIFF;
  return d == (kind == CM_PT_GENFRONT ? CM_PT_FDIFF : CM_PT_RDIFF);
}

/* the axle the gearbox drives directly: 0 front, 1 rear (not used for Gen4WD) */
static int drivenAxle(int kind) { return kind == CM_PT_GENREAR || kind == CM_PT_GEN2P2REAR ? 1 : 0; }

int cm_ptCheck(const cmPtPrm* p, char* err, size_t nerr) {
  const cmPtEngine* e = &p->eng;
  if (p->kind < CM_PT_GENFRONT || p->kind > CM_PT_GEN2P2REAR) {
    snprintf(err, nerr, "unknown powertrain kind %d", p->kind);
    return -1;
  }
  if (!(e->I > 0.0)) { snprintf(err, nerr, "Engine.I must be > 0"); return -1; }
  if (e->kind == CM_PT_ET_DRAGFULL && (e->drag.n < 1 || e->full.n < 1)) {
    snprintf(err, nerr, "the engine needs DragPower and FullLoadPower");
    return -1;
  }
  if (e->kind == CM_PT_ET_LINEAR2D && e->map.nx < 1) {
    snprintf(err, nerr, "the engine needs Mapping.Data");
    return -1;
  }
  if (e->kind == CM_PT_ET_LINEAR && !(e->powerRatio >= 0.0)) {
    snprintf(err, nerr, "Engine.PowerRatio must be >= 0");
    return -1;
  }
  if (!(e->exponent > 0.0)) { snprintf(err, nerr, "Engine.Exponent must be > 0"); return -1; }
  const double in[] = {p->cl.Iin, p->cl.Iout, p->gb.Iin, p->gb.Iout, p->Idl};
  for (size_t i = 0; i < sizeof in / sizeof in[0]; i++)
    if (!(in[i] >= 0.0)) { snprintf(err, nerr, "inertias must be >= 0"); return -1; }
  if (!(p->cl.trqFric >= 0.0) || !(p->cl.trqKd >= 0.0) || !(p->cl.dFric >= 0.0) ||
      !(p->cl.kFP >= 0.0) || !(p->cl.dFP >= 0.0)) {
    snprintf(err, nerr, "clutch torques, stiffness and damping must be >= 0");
    return -1;
  }
  for (int d = 0; d < CM_PT_NDIFF; d++) {
    if (!hasDiff(p->kind, d)) continue;
    const cmPtDiff* df = &p->diff[d];
    if (!(df->i != 0.0) || !isfinite(df->i)) {
      snprintf(err, nerr, "the differential ratio must be finite and non-zero");
      return -1;
    }
    if (!(df->Iin >= 0.0) || !(df->Iout >= 0.0) || !(df->Icage >= 0.0) || !(df->IoutF >= 0.0) ||
        !(df->IoutR >= 0.0)) {
      snprintf(err, nerr, "inertias must be >= 0");
      return -1;
    }
    if (d == CM_PT_CDIFF && !(df->ratioF > 0.0 && df->ratioF < 1.0)) {
      snprintf(err, nerr, "CDiff.TrqRatio_front must be in (0, 1)");
      return -1;
    }
    const cmPtCpl* c = &df->cpl;
    if (c->kind < CM_PT_CPL_NONE || c->kind > CM_PT_CPL_LOCKED || c->mount < 0 || c->mount > 2) {
      snprintf(err, nerr, "unknown coupling kind or mounting");
      return -1;
    }
    if (c->kind == CM_PT_CPL_VISCO && c->trq.n < 1) {
      snprintf(err, nerr, "a Visco coupling needs Trq_drotv");
      return -1;
    }
    if (d == CM_PT_HANGON && c->kind == CM_PT_CPL_TRQSENS) {
      snprintf(err, nerr, "the hang-on coupling is Visco or Locked");
      return -1;
    }
    if (c->kind == CM_PT_CPL_TRQSENS && !(c->tbDriven >= 1.0 && c->tbDragged >= 1.0)) {
      snprintf(err, nerr, "torque bias ratios must be >= 1");
      return -1;
    }
  }
  if (p->cl.kind == CM_PT_CL_CONVERTER && (p->cl.kE.n < 1 || p->cl.mue.n < 1)) {
    snprintf(err, nerr, "the converter needs k_E and mue");
    return -1;
  }
  if (p->gb.nFwd < 1 || p->gb.nFwd > CM_PT_MAXGEAR || p->gb.nBwd < 0 || p->gb.nBwd > CM_PT_MAXGEAR) {
    snprintf(err, nerr, "1..%d forward and 0..%d backward gears", CM_PT_MAXGEAR, CM_PT_MAXGEAR);
    return -1;
  }
  return 0;
}

void cm_ptInit(cmPt* pt, const cmPtPrm* p) {
  memset(pt, 0, sizeof *pt);
  pt->p = *p;
  cmPtEngine* e = &pt->p.eng;
  double idle = cm_ptEngineIdle(e), stall = cm_ptEngineStallDefault(e);
  /* negative = not given: from the drag line (Fig. 8.12) */
  if (e->rotvOff < 0.0) e->rotvOff = stall;
  if (e->starterOff < 0.0) {
    if (idle > 0.0 && stall > 0.0) e->starterOff = 0.5 * (idle + stall);
    else if (idle > 0.0) e->starterOff = 0.8 * idle;
    else e->starterOff = e->nIdle * PI / 30.0;
  }
  double om0 = idle > 0.0 ? idle : e->nIdle * PI / 30.0;
  pt->omIdle = e->nIdle > 0.0 ? e->nIdle * PI / 30.0 : idle;
  pt->omE = om0;
  pt->on = om0 > 0.0 && om0 > e->rotvOff;
  pt->omC = 0.0;
}

void cm_ptFree(cmPt* pt) {
  cm_ptEngineFree(&pt->p.eng);
  cm_ptClutchFree(&pt->p.cl);
  for (int d = 0; d < CM_PT_NDIFF; d++) cm_ptCplFree(&pt->p.diff[d].cpl);
}

typedef cmPtKin kin;       /* pt.h: every shaft's speed as a vector over y */

static void vset(double* v, const double* a, double fa, const double* b, double fb) {
  for (int i = 0; i < NF; i++) v[i] = fa * a[i] + (b ? fb * b[i] : 0.0);
}

static void spvSet(cmPtSpv* s, const double* v, int n) {
  s->nz = 0;
  for (int i = 0; i < n; i++)
    if (v[i] != 0.0) {
      s->idx[s->nz] = i;
      s->v[s->nz++] = v[i];
    }
}

/* a . y over the non-zero entries of a: the same sum as dot() (the terms left out are zeros
 * added to a sum that starts at +0) */
static double sdot(const cmPtSpv* a, const double* y) {
  double s = 0.0;
  for (int z = 0; z < a->nz; z++) s += a->v[z] * y[a->idx[z]];
  return s;
}

/* a . (y - y0) / dt, the same terms as a . yd with yd[i] = (y[i] - y0[i]) / dt */
static double sdotD(const cmPtSpv* a, const double* y, const double* y0, double dt) {
  double s = 0.0;
  for (int z = 0; z < a->nz; z++) s += a->v[z] * ((y[a->idx[z]] - y0[a->idx[z]]) / dt);
  return s;
}

static double dot(const double* a, const double* b, int n) {
  double s = 0.0;
  for (int i = 0; i < n; i++) s += a[i] * b[i];
  return s;
}

static void kinematics(const cmPt* pt, double iG, int neutral, kin* k) {
  const cmPtPrm* p = &pt->p;
  memset(k, 0, sizeof *k);
  k->n = neutral ? 6 : 5;
  k->w0 = neutral ? 2 : 1;
  for (int j = 0; j < 4; j++) k->w[j][k->w0 + j] = 1.0;
  for (int ax = 0; ax < 2; ax++) {
    vset(k->cage[ax], k->w[2 * ax], 0.5, k->w[2 * ax + 1], 0.5);
    vset(k->in[ax], k->cage[ax], p->diff[ax].i, NULL, 0.0);
  }
  if (p->kind == CM_PT_GEN4WD) {
    /* centre differential: massless planets, torque split r : 1 - r, so its cage turns with
     * r w_front + (1 - r) w_rear (power balance) */
    const cmPtDiff* cd = &p->diff[CM_PT_CDIFF];
    vset(k->cc, k->in[0], cd->ratioF, k->in[1], 1.0 - cd->ratioF);
    vset(k->gb, k->cc, cd->i, NULL, 0.0);
  } else {
    int ax = drivenAxle(p->kind);
    vset(k->gb, k->in[ax], 1.0, NULL, 0.0);
    if (p->kind == CM_PT_GEN2P2FRONT || p->kind == CM_PT_GEN2P2REAR) {
      /* 8.2.4: HangOn.i from the gearbox output to the coupling input; the coupling output
       * is the other axle's differential input */
      vset(k->hin, k->gb, 1.0 / p->diff[CM_PT_HANGON].i, NULL, 0.0);
      vset(k->hout, k->in[1 - ax], 1.0, NULL, 0.0);
    }
  }
  if (neutral) k->c[1] = 1.0;
  else vset(k->c, k->gb, iG, NULL, 0.0);
  k->g[0] = 1.0;
  for (int i = 0; i < NF; i++) k->g[i] -= k->c[i];
}

/* M += J v v^T (over the non-zero entries of v only) */
static void addJ(double M[NF][NF], double J, const double* v, int n) {
  if (J == 0.0) return;
  int nz[NF], k = 0;
  for (int i = 0; i < n; i++)
    if (v[i] != 0.0) nz[k++] = i;
  for (int a = 0; a < k; a++) {
    double jv = J * v[nz[a]];
    for (int b = 0; b < k; b++) M[nz[a]][nz[b]] += jv * v[nz[b]];
  }
}

/* relative speed direction of a coupling: side B minus side A (or minus the cage) */
static void cplDir(const cmPt* pt, const kin* k, int d, double* g) {
  const cmPtCpl* c = &pt->p.diff[d].cpl;
  const double *a, *b, *cage;
  if (d == CM_PT_HANGON) { vset(g, k->hout, 1.0, k->hin, -1.0); return; }
  if (d == CM_PT_CDIFF) { a = k->in[0]; b = k->in[1]; cage = k->cc; }
  else { a = k->w[2 * d]; b = k->w[2 * d + 1]; cage = k->cage[d]; }
  if (c->mount == CM_PT_MNT_IN2A) vset(g, a, 1.0, cage, -1.0);
  else if (c->mount == CM_PT_MNT_IN2B) vset(g, b, 1.0, cage, -1.0);
  else vset(g, b, 1.0, a, -1.0);
}

void cm_ptSetRolling(cmPt* pt, const double om[4], int gear) {
  for (int k = 0; k < 4; k++) pt->om[k] = om[k];
  if (!cm_ptGearValid(&pt->p.gb, gear)) gear = 0;
  pt->gear = gear;
  pt->iG = cm_ptGearRatio(&pt->p.gb, gear);
  pt->shiftLeft = 0;
  pt->phi = 0.0;
  if (gear != 0) {
    kin k;
    kinematics(pt, pt->iG, 0, &k);
    double y[NF] = {0};
    for (int j = 0; j < 4; j++) y[k.w0 + j] = om[j];
    pt->omC = dot(k.c, y, k.n);
    pt->omE = pt->omC;
  }
  /* a run starts with the engine running: at least at idle (the clutch slips if the
   * driveline turns slower) */
  double idle = pt->p.eng.nIdle * (2.0 * M_PI / 60.0);
  if (pt->omE < idle) pt->omE = idle;
  pt->on = pt->omE > pt->p.eng.rotvOff && pt->omE > 0.0;
}

void cm_ptSetOff(cmPt* pt) {
  pt->on = 0;
  /* the engine turns only as fast as an engaged driveline makes it: at rest it stands */
  if (pt->gear == 0 || pt->omC < pt->omE) pt->omE = pt->gear == 0 ? 0.0 : pt->omC;
  if (pt->omE < 0) pt->omE = 0;
}

/* Gauss elimination with partial pivoting of A (n <= NA; A destroyed) into f: the pivot
 * rows, the multipliers (kept in the eliminated lower part) and the upper triangle. The
 * right-hand side is eliminated later (facSolve) with the same operations in the same order,
 * so a kept factorization gives the result of eliminating A and b together, bit for bit */
static inline __attribute__((always_inline)) void facBuild(double A[NA][NA], int n, cmPtFac* f) {
  f->N = n;
  f->singular = 0;
  for (int c = 0; c < n; c++) {
    int piv = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(A[r][c]) > fabs(A[piv][c])) piv = r;
    f->piv[c] = piv;
    if (!(fabs(A[piv][c]) > 1e-300)) { f->singular = 1; return; }
    if (piv != c)   /* columns < c are dead (they hold multipliers of earlier columns) */
      for (int k = c; k < n; k++) { double t = A[c][k]; A[c][k] = A[piv][k]; A[piv][k] = t; }
    for (int r = c + 1; r < n; r++) {
      double m = A[r][c] / A[c][c];
      if (m != 0.0)
        for (int k = c + 1; k < n; k++) A[r][k] -= m * A[c][k];
      A[r][c] = m;
    }
  }
  /* the solve as a list of operations on the right-hand side, in the order of elimination
   * and back substitution: swap, b[a] -= m b[c] (a non-zero multiplier or upper entry),
   * b[a] /= diagonal */
  int z = 0;
  f->nswap = 0;
  for (int c = 0; c < n; c++) {
    if (f->piv[c] != c) {
      f->opA[z] = c;
      f->opB[z] = -2 - f->piv[c];
      f->opM[z++] = 0.0;
      f->nswap++;
    }
    for (int i = c + 1; i < n; i++)
      if (A[i][c] != 0.0) { f->opA[z] = i; f->opB[z] = c; f->opM[z++] = A[i][c]; }
  }
  f->nel = z;
  for (int r = n - 1; r >= 0; r--) {
    for (int k = r + 1; k < n; k++)
      if (A[r][k] != 0.0) { f->opA[z] = r; f->opB[z] = k; f->opM[z++] = A[r][k]; }
    f->divAt[r] = z;
    f->opA[z] = r;
    f->opB[z] = -1;
    f->opM[z++] = A[r][r];
  }
  f->nop = z;
}

/* solve with a factorization, in place (b: the right-hand side, then the solution). The
 * operations of eliminating A and b together and substituting back, in their order, less
 * those with a zero factor (a zero multiplier is skipped there too; a zero upper entry could
 * only turn a -0 into +0): 0, or -1 if the system is singular */
static inline __attribute__((always_inline)) int facSolve(const cmPtFac* f, double b[NA]) {
  if (f->singular) return -1;
  /* the list in order, by its phases: no test of the kind per operation where the kind is
   * known (elimination without swaps: subtractions only; back substitution: a row's
   * subtractions, then its division) */
  int z = 0;
  if (f->nswap == 0) {
    for (; z < f->nel; z++) b[f->opA[z]] -= f->opM[z] * b[f->opB[z]];
  } else {
    for (; z < f->nel; z++) {
      const int a = f->opA[z], c = f->opB[z];
      if (c >= 0) b[a] -= f->opM[z] * b[c];
      else { double t = b[a]; b[a] = b[-2 - c]; b[-2 - c] = t; }
    }
  }
  for (int r = f->N - 1; r >= 0; r--) {
    double br = b[r];
    for (; z < f->divAt[r]; z++) br -= f->opM[z] * b[f->opB[z]];
    b[r] = br / f->opM[z++];
  }
  return 0;
}

int cm_ptSolveDense(int n, const double A[][CM_PT_NA], double b[CM_PT_NA]) {
  if (n < 1 || n > NA) return -1;
  double W[NA][NA];
  cmPtFac f;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) W[i][j] = A[i][j];
  facBuild(W, n, &f);
  return facSolve(&f, b);
}

/* fmod(x, 2 pi) (exact, so for |x| < 4 pi it is x or x - 2 pi without the library call) */
static double wrap2pi(double x) {
  if (x > -TWOPI && x < TWOPI) return x;
  if (x >= TWOPI && x < 2.0 * TWOPI) return x - TWOPI;   /* Sterbenz: exact */
  return fmod(x, TWOPI);
}

/* fmod(x, 2 pi), then + 2 pi if negative: [0, 2 pi) */
static double wrapPos(double x) {
  if (x >= 0.0 && x < TWOPI) return x;
  double r = wrap2pi(x);
  if (r < 0.0) r += 2.0 * PI;
  return r;
}

static double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/* one clutch part of EQ 41-46: linear (stick) or saturated at +-cap */
typedef struct clPart {
  int sat;
  double tsat;                /* torque while saturated */
  double cap;
} clPart;

/* a coupling in the step: Visco linearized, TrqSensing / Locked stick (0) or slip (+-1) */
typedef struct cplSt {
  int d;                      /* CM_PT_FDIFF .. CM_PT_CDIFF */
  int kind;
  const double* g;            /* relative speed direction (the cache's) */
  const cmPtSpv* sg;          /* the same by its non-zero entries */
  double cap;                 /* TrqSensing: the locking torque limit (Locked: inf) */
  int mode;                   /* 0 stick, +-1 slip with torque +-cap */
  int m;                      /* multiplier index while sticking */
  double t0, s, dw0;          /* Visco: T = t0 + s (dw - dw0) */
} cplSt;

static void gearUpdate(cmPt* pt, int gear) {
  const cmPtGearBox* g = &pt->p.gb;
  if (gear != pt->gear) {
    double inew = cm_ptGearRatio(g, gear);
    if (pt->gear != 0 && gear != 0 && g->nFit > 1) {
      /* 8.5.1: the ratio is adjusted continuously over nFit cycles */
      pt->iFrom = pt->iG;
      pt->iTo = inew;
      pt->shiftLeft = g->nFit;
    } else {
      pt->iG = inew;
      pt->shiftLeft = 0;
    }
    pt->gear = gear;
  }
  if (pt->shiftLeft > 0) {
    pt->shiftLeft--;
    pt->iG = pt->iTo + (pt->iFrom - pt->iTo) * pt->shiftLeft / (double)g->nFit;
  }
}

/* the kinematics K and the mass matrix M (with its non-zero entries) of the gear ratio iG,
 * neutral and the wheel inertias Iw, into the cache; the kept A0 and factorizations go.
 * Out of line, as buildSystem: called only when the configuration changes, and inlined
 * into cm_ptStep their set-up was hoisted into every step (-19 Ir/step on DM_DLC) */
static __attribute__((noinline, cold)) void buildKinM(cmPt* pt, double iG, int neutral,
                                                      const double Iw[4]) {
  const cmPtPrm* p = &pt->p;
  const cmPtEngine* e = &p->eng;
  cmPtCache* C = &pt->cache;
  kin* K = &C->K;
  kinematics(pt, iG, neutral, K);
  const int n = K->n;
  double JE = e->I + p->cl.Iin;
  double JC = p->cl.Iout + p->gb.Iin;
  if (JC < IC_MIN) JC = IC_MIN;
  double (*M)[NF] = C->M;
  memset(C->M, 0, sizeof C->M);
  const double e0[NF] = {1.0, 0, 0, 0, 0, 0};
  addJ(M, JE, e0, n);
  addJ(M, JC, K->c, n);
  for (int k = 0; k < 4; k++) addJ(M, Iw[k], K->w[k], n);
  if (p->kind == CM_PT_GEN4WD) {
    const cmPtDiff* cd = &p->diff[CM_PT_CDIFF];
    addJ(M, p->gb.Iout + p->Idl + cd->Iin, K->gb, n);
    addJ(M, cd->Icage, K->cc, n);
    addJ(M, cd->IoutF + p->diff[0].Iin, K->in[0], n);
    addJ(M, cd->IoutR + p->diff[1].Iin, K->in[1], n);
    for (int ax = 0; ax < 2; ax++) {
      addJ(M, p->diff[ax].Icage, K->cage[ax], n);
      addJ(M, p->diff[ax].Iout, K->w[2 * ax], n);
      addJ(M, p->diff[ax].Iout, K->w[2 * ax + 1], n);
    }
  } else {
    int ax = drivenAxle(p->kind);
    const cmPtDiff* df = &p->diff[ax];
    addJ(M, p->gb.Iout + p->Idl + df->Iin, K->gb, n);
    addJ(M, df->Icage, K->cage[ax], n);
    addJ(M, df->Iout, K->w[2 * ax], n);
    addJ(M, df->Iout, K->w[2 * ax + 1], n);
    if (p->kind == CM_PT_GEN2P2FRONT || p->kind == CM_PT_GEN2P2REAR) {
      const cmPtDiff *ho = &p->diff[CM_PT_HANGON], *d2 = &p->diff[1 - ax];
      addJ(M, ho->Iin, K->hin, n);
      addJ(M, ho->Iout + d2->Iin, K->hout, n);
      addJ(M, d2->Icage, K->cage[1 - ax], n);
      addJ(M, d2->Iout, K->w[2 * (1 - ax)], n);
      addJ(M, d2->Iout, K->w[2 * (1 - ax) + 1], n);
    }
  }
  for (int ax = 0; ax < 2; ax++) {
    spvSet(&C->sCage[ax], K->cage[ax], n);
    spvSet(&C->sIn[ax], K->in[ax], n);
  }
  spvSet(&C->sCc, K->cc, n);
  spvSet(&C->sHin, K->hin, n);
  spvSet(&C->sHout, K->hout, n);
  spvSet(&C->sGb, K->gb, n);
  spvSet(&C->sC, K->c, n);
  spvSet(&C->sG, K->g, n);
  for (int d = 0; d < CM_PT_NDIFF; d++) {
    memset(C->gcpl[d], 0, sizeof C->gcpl[d]);
    if (hasDiff(p->kind, d) && p->diff[d].cpl.kind != CM_PT_CPL_NONE) cplDir(pt, K, d, C->gcpl[d]);
    spvSet(&C->sCpl[d], C->gcpl[d], n);
  }
  C->gbAxle = p->kind == CM_PT_GEN4WD ? -1 : drivenAxle(p->kind);
  C->ncpl = 0;
  for (int d = 0; d < CM_PT_NDIFF; d++)
    if (hasDiff(p->kind, d) && p->diff[d].cpl.kind != CM_PT_CPL_NONE) C->cplD[C->ncpl++] = d;
  for (int k = 0; k < 4; k++) {
    C->hasW[k] = hasDiff(p->kind, k / 2);
    C->IoutW[k] = p->diff[k / 2].Iout;
  }
  C->nnz = 0;
  for (int i = 0; i < n; i++) {
    C->nzOff[i] = C->nnz;
    for (int j = 0; j < n; j++)
      if (M[i][j] != 0.0) {
        C->nzj[C->nnz] = j;
        C->nzv[C->nnz++] = M[i][j];
      }
  }
  C->nzOff[n] = C->nnz;
  C->iG = iG;
  C->neutral = neutral;
  memcpy(C->Iw, Iw, sizeof C->Iw);
  C->kinOk = 1;
  C->a0Ok = 0;
  C->mdtOk = 0;
}

/* A = M / dt */
static void baseA0(const cmPtCache* C, double dt, double A[NF][NF]) {
  const int n = C->K.n;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) A[i][j] = C->M[i][j] / dt;
}

/* the system of one pass of the active set: A1 = A0 + c g g^T, a multiplier row and column
 * per sticking coupling, held coordinates fixed at 0; factorized into f */
static __attribute__((noinline)) void buildSystem(double A0[NF][NF], int n, int N, double c,
                                                  const double* g, const cplSt* cs, int nc,
                                                  const int* mode, cmPtFac* f) {
  double A[NA][NA];
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) A[i][j] = A0[i][j] + c * g[i] * g[j];
  for (int m = n; m < N; m++)
    for (int j = 0; j < N; j++) A[m][j] = A[j][m] = 0.0;
  for (int q = 0; q < nc; q++) {
    if (cs[q].kind == CM_PT_CPL_VISCO || cs[q].mode != 0) continue;
    int m = cs[q].m;
    for (int i = 0; i < n; i++) A[i][m] = A[m][i] = cs[q].g[i];
  }
  for (int i = 0; i < n; i++) {
    if (mode[i] != 2) continue;
    for (int j = 0; j < N; j++) A[i][j] = 0.0;
    A[i][i] = 1.0;
  }
  /* a multiplier no free coordinate feels (all its shafts held) carries no torque */
  for (int m = n; m < N; m++) {
    int any = 0;
    for (int i = 0; i < n; i++) any |= A[i][m] != 0.0;
    if (!any) {
      for (int j = 0; j < N; j++) A[m][j] = 0.0;
      A[m][m] = 1.0;
    }
  }
  facBuild(A, N, f);
}

/* the friction torque a held coordinate i needs: its row of A1 y - r1 plus the multipliers */
static double heldNeed(double A0[NF][NF], int n, double c, const double* g, const double* r1,
                       const cplSt* cs, int nc, const double* y, int i) {
  double need = -r1[i];
  for (int j = 0; j < n; j++) need += (A0[i][j] + c * g[i] * g[j]) * y[j];
  for (int q = 0; q < nc; q++)
    if (cs[q].kind != CM_PT_CPL_VISCO && cs[q].mode == 0) need += cs[q].g[i] * y[cs[q].m];
  return need;
}

int cm_ptStep(cmPt* pt, const cmPtIn* in, char* err, size_t nerr) {
  const cmPtPrm* p = &pt->p;
  const cmPtEngine* e = &p->eng;
  const double dt = in->dt;
  if (!(dt > 0.0) || !isfinite(dt)) { snprintf(err, nerr, "step size must be > 0"); return -1; }
  /* all four wheels at once (0 x is 0 for finite x only), the message from the first bad one */
  int okIn = 1;
  for (int k = 0; k < 4; k++) okIn &= (in->Iwheel[k] > 0.0) & (in->Tbrake[k] >= 0.0);
  /* the torques finite: their sum is (s - s is 0 for finite s; a sum of finite terms that
   * overflows only sends the check to the loop below, which then finds nothing) */
  double finIn = ((in->tauTire[0] + in->tauTire[1]) + (in->tauTire[2] + in->tauTire[3])) +
                 ((in->dTauTire[0] + in->dTauTire[1]) + (in->dTauTire[2] + in->dTauTire[3]));
  if (!okIn || !(finIn - finIn == 0.0))
    for (int k = 0; k < 4; k++) {
      if (!(in->Iwheel[k] > 0.0)) { snprintf(err, nerr, "wheel %d: spin inertia must be > 0", k); return -1; }
      if (!isfinite(in->tauTire[k]) || !isfinite(in->dTauTire[k]) || !(in->Tbrake[k] >= 0.0)) {
        snprintf(err, nerr, "wheel %d: tire or brake torque not usable", k);
        return -1;
      }
    }
  int gearWant = in->gear;
  if (p->gb.kind == CM_PT_GB_AUTO) {
    /* the selector: D (> 0), N, R; the gearbox picks the gear from the last step's speeds */
    pt->tShift += dt;
    double ref = p->gb.refOut ? pt->o.gbRotvOut : pt->omC;
    gearWant = cm_ptGearAuto(&p->gb, in->gear, pt->gear, ref, in->gas, pt->tShift >= p->gb.delay);
    if (gearWant != pt->gear) pt->tShift = 0.0;
  } else if (!cm_ptGearValid(&p->gb, in->gear)) {
    snprintf(err, nerr, "gear %d is not available (%d forward, %d backward)", in->gear, p->gb.nFwd,
             p->gb.nBwd);
    return -1;
  }
  gearUpdate(pt, gearWant);

  /* engine state: stall below rotvOff, start with the starter (Kl50) up to starterOff */
  int crank = 0;
  if (pt->on && (!in->ignition || pt->omE < e->rotvOff || pt->omE <= 0.0)) pt->on = 0;
  if (!pt->on && in->ignition && in->starter) {
    crank = 1;
    if (pt->omE >= e->starterOff && pt->omE > e->rotvOff) pt->on = 1;
  }
  /* idle speed controller (PI on the speed of the last step, anti-windup by the clamp) */
  double gas = in->gas;
  if (e->iscOn && pt->on && pt->omE <= e->iscRotvOff) {
    double er = pt->omIdle - pt->omE;
    double ii = pt->iscInt + e->iscI * er * dt;
    pt->iscInt = ii < 0.0 ? 0.0 : (ii > e->iscLoadMax ? e->iscLoadMax : ii);
    double u = e->iscP * er + pt->iscInt;
    u = u < 0.0 ? 0.0 : (u > e->iscLoadMax ? e->iscLoadMax : u);
    if (u > gas) gas = u;
  } else {
    pt->iscInt = 0.0;
  }
  double tE = pt->on ? cm_ptEngineMapHint(e, pt->omE, gas, pt->cache.hint) : (crank ? e->starterTrq : 0.0);
  if (pt->on && crank) tE += e->starterTrq;
  double dragOff = (!pt->on && !crank) ? fabs(e->trqKl15Off) : 0.0;

  /* coordinates y: E, [C in neutral], wheels; all other shafts from the kinematics */
  const int neutral = pt->gear == 0;
  cmPtCache* C = &pt->cache;
  if (C->off || !C->kinOk || C->iG != pt->iG || C->neutral != neutral || C->Iw[0] != in->Iwheel[0] ||
      C->Iw[1] != in->Iwheel[1] || C->Iw[2] != in->Iwheel[2] || C->Iw[3] != in->Iwheel[3])
    buildKinM(pt, pt->iG, neutral, in->Iwheel);
  const kin* K = &C->K;
  const int n = K->n, w0 = K->w0;
  double JC = p->cl.Iout + p->gb.Iin;
  if (JC < IC_MIN) JC = IC_MIN;
  double y0[NF];
  memset(y0, 0, sizeof y0);
  y0[0] = pt->omE;
  if (neutral) y0[1] = pt->omC;
  for (int k = 0; k < 4; k++) y0[w0 + k] = pt->om[k];
  static const double e0[NF] = {1.0, 0, 0, 0, 0, 0};
  const double* g = K->g;

  /* base system A0 y = r0: backward Euler with the implicit tire slope (the zero entries of
   * M add nothing to r0) */
  double r0[NF];
  for (int i = 0; i < n; i++) {
    double si = 0.0;
    for (int z = C->nzOff[i]; z < C->nzOff[i + 1]; z++) si += C->nzv[z] * y0[C->nzj[z]] / dt;
    r0[i] = si;
  }
  r0[0] += tE;

  /* couplings (8.2.4): generalized force -g_c T along the relative speed g_c . y */
  cplSt cs[CM_PT_NDIFF];
  int nc = 0;
  for (int z = 0; z < C->ncpl; z++) {
    const int d = C->cplD[z];
    const cmPtCpl* c = &p->diff[d].cpl;
    /* the disconnect unit of Gen2p2Front (8.2.4): open while dragged above rotv_open */
    if (d == CM_PT_HANGON && p->kind == CM_PT_GEN2P2FRONT && pt->o.gbTrqGB2DL < 0.0 &&
        fabs(sdot(&C->sHout, y0)) > p->diff[d].rotvOpen)
      continue;
    cplSt* q = &cs[nc++];
    memset(q, 0, sizeof *q);
    q->d = d;
    q->kind = c->kind;
    q->g = C->gcpl[d];
    q->sg = &C->sCpl[d];
    q->dw0 = sdot(q->sg, y0);
    if (c->kind == CM_PT_CPL_VISCO) {
      /* EQ 31, linearized about the last relative speed: implicit in its slope */
      q->t0 = cm_ptCplViscoHint(c, q->dw0, &q->s, &C->cplHint[d]);
    } else if (c->kind == CM_PT_CPL_LOCKED) {
      q->cap = HUGE_VAL;
      q->mode = 0;
    } else {
      /* EQ 33-35: locking torque up to LR |T_cage| (cage torque of the last step) */
      q->cap = cm_ptCplLockRatio(c, pt->tCage[d]) * fabs(pt->tCage[d]);
      /* between the two outputs the torque T makes them differ by 2 T (EQ 34: by T_Lock) */
      if (c->mount == CM_PT_MNT_A2B) q->cap *= 0.5;
      q->mode = pt->cplMode[d];
    }
  }

  /* the converter's slopes change A0 every step; else A0 and the factorizations of the
   * system are kept while M, dt, the tire slopes and the Visco slopes (constant within a
   * segment of the table) stay, and the same couplings take part */
  const int conv = p->cl.kind == CM_PT_CL_CONVERTER;
  const int keep = !conv && !C->off;
  double dtau[4];
  for (int k = 0; k < 4; k++) dtau[k] = in->dTauTire[k] < 0.0 ? in->dTauTire[k] : 0.0;
  double A0s[NF][NF];
  double (*A0)[NF] = A0s;
  int a0New = !keep;          /* A0 assembled in this step (else the kept one is used) */
  if (keep) {
    A0 = C->A0;
    unsigned cplOn = 0;
    int vsame = 1;
    for (int q = 0; q < nc; q++) {
      cplOn |= 1u << cs[q].d;
      if (cs[q].kind == CM_PT_CPL_VISCO) vsame &= C->vS[cs[q].d] == cs[q].s;
    }
    if (!C->a0Ok || C->dt != dt || C->dtau[0] != dtau[0] || C->dtau[1] != dtau[1] ||
        C->dtau[2] != dtau[2] || C->dtau[3] != dtau[3] || C->cplOn != cplOn || !vsame) {
      baseA0(C, dt, C->A0);
      a0New = 1;
      C->dt = dt;
      memcpy(C->dtau, dtau, sizeof dtau);
      C->cplOn = cplOn;
      for (int q = 0; q < nc; q++) C->vS[cs[q].d] = cs[q].s;
      C->a0Ok = 1;
      for (int f = 0; f < CM_PT_NFAC; f++) C->fac[f].used = 0;
    }
  } else {
    C->a0Ok = 0;
    /* M / dt kept (the converter's terms are added to a copy each step) */
    if (C->off || !C->mdtOk || C->mdtDt != dt) {
      baseA0(C, dt, C->Mdt);
      C->mdtOk = 1;
      C->mdtDt = dt;
    }
    memcpy(A0s, C->Mdt, sizeof A0s);
  }
  /* converter (EQ 47-48), linearized about the last step's speeds (implicit in both slopes,
   * by differences): the pump torque brakes the engine, the turbine drives C */
  double cv[6] = {0, 0, 0, 0, 0, 0};   /* Tin, Tout, dTin/dwE, dTin/dwC, dTout/dwE, dTout/dwC */
  if (conv) {
    double wE = pt->omE, wC = pt->omC, hE = 1e-6 * (1.0 + fabs(wE)), hC = 1e-6 * (1.0 + fabs(wC));
    double to1, to2;
    int* h = C->cvHint;
    cv[0] = cm_ptConverterHint(&p->cl, wE, wC, &cv[1], h);
    cv[2] = (cm_ptConverterHint(&p->cl, wE + hE, wC, &to1, h) - cv[0]) / hE;
    cv[4] = (to1 - cv[1]) / hE;
    cv[3] = (cm_ptConverterHint(&p->cl, wE, wC + hC, &to2, h) - cv[0]) / hC;
    cv[5] = (to2 - cv[1]) / hC;
    for (int j = 0; j < n; j++) A0[0][j] += cv[2] * e0[j] + cv[3] * K->c[j];
    r0[0] += -cv[0] + cv[2] * wE + cv[3] * wC;
    for (int i = 0; i < n; i++) {
      if (K->c[i] == 0.0) continue;
      for (int j = 0; j < n; j++) A0[i][j] -= K->c[i] * (cv[4] * e0[j] + cv[5] * K->c[j]);
      r0[i] += K->c[i] * (cv[1] - cv[4] * wE - cv[5] * wC);
    }
  }
  for (int k = 0; k < 4; k++) {
    if (a0New) A0[w0 + k][w0 + k] -= dtau[k];
    r0[w0 + k] += in->tauTire[k] - dtau[k] * pt->om[k];
  }
  for (int q = 0; q < nc; q++) {
    if (cs[q].kind != CM_PT_CPL_VISCO) continue;
    for (int i = 0; i < n; i++) {
      if (a0New)
        for (int j = 0; j < n; j++) A0[i][j] += cs[q].s * cs[q].g[i] * cs[q].g[j];
      r0[i] -= cs[q].g[i] * (cs[q].t0 - cs[q].s * cs[q].dw0);
    }
  }

  /* clutch EQ 37-46: friction part (EQ 41-42) and spring-damper part (EQ 45-46) */
  /* EQ 38-39 only when the pedal moved (NaN never equals: recomputed) */
  if (C->off || !C->lamOk || !(C->lamPedal == in->clutch)) {
    C->lamOk = 1;
    C->lamPedal = in->clutch;
    C->lam = p->cl.kind == CM_PT_CL_CONVERTER ? 1.0 : cm_ptClutchLambda(&p->cl, in->clutch);
  }
  const double lam = C->lam;
  clPart kd = {0, 0.0, (1.0 - lam) * p->cl.trqKd};
  clPart fr = {0, 0.0, (1.0 - lam) * p->cl.trqFric};
  if (!(kd.cap > 0.0)) kd.sat = 1;
  if (!(fr.cap > 0.0)) fr.sat = 1;

  /* Coulomb friction: brakes on the wheels, the ignition-off drag on the engine */
  double F[NF];
  int mode[NF];               /* 0 none, +-1 slipping that way, 2 held */
  /* some friction acts (else the mode loops are skipped and every mode is 0) */
  const int anyF = dragOff > 0.0 || in->Tbrake[0] > 0.0 || in->Tbrake[1] > 0.0 ||
                   in->Tbrake[2] > 0.0 || in->Tbrake[3] > 0.0;
  for (int i = 0; i < NF; i++) {
    F[i] = 0.0;
    mode[i] = 0;
  }
  if (anyF) {
    F[0] = dragOff;
    for (int k = 0; k < 4; k++) F[w0 + k] = in->Tbrake[k];
    for (int i = 0; i < n; i++)
      if (F[i] > 0.0) mode[i] = y0[i] > 0.0 ? 1 : (y0[i] < 0.0 ? -1 : 2);
  }

  double y[NA], r1[NF], c = 0.0, dwIt = 0.0;
  cmPtFac scratch;
  for (int it = 0; it < MAXIT; it++) {
    /* clutch terms: T = T0 + c (g . y) on the linear parts, fixed on the saturated ones;
     * the system matrix A1 = A0 + c g g^T */
    double t0 = 0.0;
    c = 0.0;
    if (!kd.sat) { c += p->cl.kFP * dt + p->cl.dFP; t0 += p->cl.kFP * pt->phi; }
    else t0 += kd.tsat;
    if (!fr.sat) c += p->cl.dFric;
    else t0 += fr.tsat;
    double* r = y;             /* the right-hand side, solved in place */
    int N = n;
    unsigned key = (unsigned)kd.sat << 6 | (unsigned)fr.sat << 7;
    if (!anyF && nc == 0) {
      /* no friction rows, no couplings: r1 is the right-hand side (and not needed later) */
      for (int i = 0; i < n; i++) r[i] = r0[i] - g[i] * t0;
    } else {
      for (int i = 0; i < n; i++) r1[i] = r0[i] - g[i] * t0;
      /* slipping couplings: a fixed torque; sticking ones: a multiplier and g_c . y = 0 */
      for (int q = 0; q < nc; q++) {
        if (cs[q].kind == CM_PT_CPL_VISCO) continue;
        if (cs[q].mode != 0)
          for (int i = 0; i < n; i++) r1[i] -= cs[q].g[i] * cs[q].mode * cs[q].cap;
        else {
          cs[q].m = N++;
          key |= 1u << (8 + cs[q].d);
        }
      }
      for (int i = 0; i < n; i++) {
        double ri = r1[i];
        if (mode[i] == 1 || mode[i] == -1) ri -= mode[i] * F[i];
        else if (mode[i] == 2) {
          ri = 0.0;
          key |= 1u << i;
        }
        r[i] = ri;
      }
      for (int m = n; m < N; m++) r[m] = 0.0;
    }
    /* the factorization of this active set: kept, or built now */
    cmPtFac* fac = NULL;
    if (keep) {
      if (C->fac[C->lastFac].used && C->fac[C->lastFac].key == key) fac = &C->fac[C->lastFac];
      else
        for (int f = 0; f < CM_PT_NFAC; f++)
          if (C->fac[f].used && C->fac[f].key == key) { fac = &C->fac[f]; C->lastFac = f; break; }
    }
    if (!fac) {
      if (keep) {
        C->lastFac = C->nextFac;
        fac = &C->fac[C->nextFac];
        C->nextFac = (C->nextFac + 1) % CM_PT_NFAC;
      } else {
        fac = &scratch;
      }
      buildSystem(A0, n, N, c, g, cs, nc, mode, fac);
      fac->key = key;
      fac->used = 1;
    }
    if (facSolve(fac, r) < 0) { snprintf(err, nerr, "singular powertrain system"); return -1; }
    int changed = 0;
    double dw = dwIt = sdot(&C->sG, y);
    if (!kd.sat) {
      double t = p->cl.kFP * (pt->phi + dt * dw) + p->cl.dFP * dw;
      if (fabs(t) > kd.cap) { kd.sat = 1; kd.tsat = sgn(t) * kd.cap; changed = 1; }
    }
    if (!fr.sat) {
      double t = p->cl.dFric * dw;
      if (fabs(t) > fr.cap) { fr.sat = 1; fr.tsat = sgn(t) * fr.cap; changed = 1; }
    }
    for (int q = 0; q < nc; q++) {
      if (cs[q].kind != CM_PT_CPL_TRQSENS) continue;
      if (cs[q].mode == 0) {
        double lamq = y[cs[q].m];
        if (fabs(lamq) > cs[q].cap * (1.0 + 1e-12)) { cs[q].mode = lamq > 0.0 ? 1 : -1; changed = 1; }
      } else if (sdot(cs[q].sg, y) * cs[q].mode <= 0.0) {
        cs[q].mode = 0;
        changed = 1;
      }
    }
    for (int i = 0; anyF && i < n; i++) {
      if (mode[i] == 1 || mode[i] == -1) {
        if (y[i] * mode[i] <= 0.0) { mode[i] = 2; changed = 1; }
      } else if (mode[i] == 2) {
        double need = heldNeed(A0, n, c, g, r1, cs, nc, y, i);
        if (fabs(need) > F[i] * (1.0 + 1e-12)) { mode[i] = need > 0.0 ? -1 : 1; changed = 1; }
      }
    }
    if (!changed) break;
  }

  /* coupling torques (along g_c: the torque on side A; side B gets its negative) */
  double tq[CM_PT_NDIFF] = {0.0, 0.0, 0.0, 0.0};
  for (int q = 0; q < nc; q++) {
    double t;
    if (cs[q].kind == CM_PT_CPL_VISCO) t = cs[q].t0 + cs[q].s * (sdot(cs[q].sg, y) - cs[q].dw0);
    else if (cs[q].mode == 0) t = y[cs[q].m];
    else t = cs[q].mode * cs[q].cap;
    tq[cs[q].d] = t;
    if (cs[q].kind == CM_PT_CPL_TRQSENS) pt->cplMode[cs[q].d] = cs[q].mode;
  }

  /* friction torques actually applied */
  double fapp[NF] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  int held = 0;
  for (int i = 0; anyF && i < n; i++) {
    if (mode[i] == 1 || mode[i] == -1) fapp[i] = -mode[i] * F[i];
    else if (mode[i] == 2) {
      fapp[i] = heldNeed(A0, n, c, g, r1, cs, nc, y, i);
      y[i] = 0.0;
      held = 1;
    }
  }
  /* stays 0 while every speed is finite (0 inf, 0 nan: nan); the wheels added below */
  double fin = 0.0 * y[0] + (neutral ? 0.0 * y[1] : 0.0);

  /* clutch torque and spring state (the last pass's slip speed unless a row was held) */
  double dw = held ? sdot(&C->sG, y) : dwIt;
  double tkd, tfr;
  if (!kd.sat) {
    tkd = p->cl.kFP * (pt->phi + dt * dw) + p->cl.dFP * dw;
    pt->phi += dt * dw;
  } else {
    tkd = kd.tsat;
    pt->phi = p->cl.kFP > 0.0 ? kd.tsat / p->cl.kFP : 0.0;  /* the spring slips at its limit */
  }
  tfr = fr.sat ? fr.tsat : p->cl.dFric * dw;
  double tcl = tkd + tfr;     /* EQ 37 */

  /* new state */
  double omE1 = y[0];
  double omC1 = sdot(&C->sC, y);
  if (conv) tcl = cv[1] + cv[4] * (omE1 - pt->omE) + cv[5] * (omC1 - pt->omC);
  double omdE = (omE1 - pt->omE) / dt, omdC = (omC1 - pt->omC) / dt;
  cmPtOut* o = &pt->o;
  double outT[4];             /* torque of the spider gears on each output shaft */
  for (int k = 0; k < 4; k++) {
    double om1 = y[w0 + k];
    fin += 0.0 * om1;
    double tau = in->tauTire[k] + dtau[k] * (om1 - pt->om[k]);
    double omd = (om1 - pt->om[k]) / dt;
    o->trqB2W[k] = fapp[w0 + k];
    o->trqDrive[k] = in->Iwheel[k] * omd - tau - fapp[w0 + k];
    outT[k] = o->trqDrive[k] + (C->hasW[k] ? C->IoutW[k] * omd : 0.0);
    pt->om[k] = om1;
    pt->rot[k] = wrapPos(pt->rot[k] + dt * om1);
    o->rotv[k] = om1;
    o->rot[k] = pt->rot[k];
  }
  pt->omE = omE1;
  pt->omC = omC1;
  pt->rotE = wrap2pi(pt->rotE + dt * omE1);
  pt->rotC = wrap2pi(pt->rotC + dt * omC1);
  double omGbOut = sdot(&C->sGb, y);
  pt->rotGbOut = wrap2pi(pt->rotGbOut + dt * omGbOut);

  o->engRotv = omE1;
  o->engRot = pt->rotE;
  o->engTrq = tE + fapp[0];
  o->engOn = pt->on;
  o->engStarter = crank;
  o->engGas = gas;
  o->clRotvIn = omE1;
  o->clRotvOut = omC1;
  o->clRotIn = pt->rotE;
  o->clRotOut = pt->rotC;
  o->clTrqE2C = o->engTrq - e->I * omdE;
  o->clTrqC2GB = tcl;
  /* sticking: the spring part holds, or it is at its limit without sliding (the slip speed
   * not in the direction of its torque - the limit then falls with the pedal) */
  o->clStick = !conv && kd.cap > 0.0 && (!kd.sat || dw * kd.tsat <= 0.0);
  o->gbRotvIn = omC1;
  o->gbRotvOut = omGbOut;
  o->gbRotIn = pt->rotC;
  o->gbRotOut = pt->rotGbOut;
  o->gbTrqC2GB = tcl;
  o->gbTrqGB2DL = neutral ? 0.0 : pt->iG * (tcl - JC * omdC);   /* EQ 50 */
  o->gbI = pt->iG;
  o->gbGearNo = pt->gear;
  /* torque into each cage: what its outputs take plus the cage's own inertia (a coupling
   * between the outputs is internal); the centre cage from the axle inputs */
  double tin[2] = {0.0, 0.0};
  for (int ax = 0; ax < 2; ax++) {
    if (!C->hasW[2 * ax]) continue;   /* GenFront / GenRear: the other axle has none */
    const cmPtDiff* df = &p->diff[ax];
    pt->tCage[ax] = outT[2 * ax] + outT[2 * ax + 1] + df->Icage * sdotD(&C->sCage[ax], y, y0, dt);
    tin[ax] = df->i != 0.0 ? pt->tCage[ax] / df->i : 0.0;
    /* the gearbox output is the driven axle's input shaft (the same vector) but for Gen4WD */
    o->diffRotvIn[ax] = ax == C->gbAxle ? omGbOut : sdot(&C->sIn[ax], y);
    o->diffTrqIn[ax] = tin[ax];
    o->cplTrq2B[ax] = -tq[ax];
  }
  if (p->kind == CM_PT_GEN4WD) {
    const cmPtDiff* cd = &p->diff[CM_PT_CDIFF];
    tin[0] += (cd->IoutF + p->diff[0].Iin) * sdotD(&C->sIn[0], y, y0, dt);
    tin[1] += (cd->IoutR + p->diff[1].Iin) * sdotD(&C->sIn[1], y, y0, dt);
    pt->tCage[2] = tin[0] + tin[1] + cd->Icage * sdotD(&C->sCc, y, y0, dt);
    o->diffRotvIn[2] = omGbOut;
    o->diffTrqIn[2] = o->gbTrqGB2DL;
    o->cplTrq2B[2] = -tq[2];
  } else {
    int ax = drivenAxle(p->kind);
    o->diffTrqIn[ax] = o->gbTrqGB2DL;
    if (p->kind == CM_PT_GEN2P2FRONT || p->kind == CM_PT_GEN2P2REAR) {
      o->cplTrq2B[CM_PT_HANGON] = -tq[CM_PT_HANGON];
      o->hangOnDrotv = sdot(&C->sHin, y) - sdot(&C->sHout, y);
    }
  }
  if (!(fin == 0.0)) { snprintf(err, nerr, "powertrain speeds not finite"); return -1; }
  return 0;
}

int cm_ptRegister(cmPt* pt, cmDict* d, char* err, size_t nerr) {
  static const char* const pos[4] = {"FL", "FR", "RL", "RR"};
  cmPtOut* o = &pt->o;
  char name[64];
  for (int k = 0; k < 4; k++) {
    struct { const char* n; const char* u; double* p; } w[] = {
        {"rot", "rad", &o->rot[k]}, {"rotv", "rad/s", &o->rotv[k]},
        {"TrqDrive", "Nm", &o->trqDrive[k]}, {"Trq_B2W", "Nm", &o->trqB2W[k]}};
    for (int i = 0; i < 4; i++) {
      snprintf(name, sizeof name, "PT.W%s.%s", pos[k], w[i].n);
      if (cm_dictAdd(d, name, w[i].u, CM_QDOUBLE, w[i].p) < 0) goto fail;
    }
  }
  struct { const char* n; const char* u; double* p; } q[] = {
      {"PT.Engine.rot", "rad", &o->engRot}, {"PT.Engine.rotv", "rad/s", &o->engRotv},
      {"PT.Engine.Trq", "Nm", &o->engTrq},
      {"PT.Clutch.rot_in", "rad", &o->clRotIn}, {"PT.Clutch.rot_out", "rad", &o->clRotOut},
      {"PT.Clutch.rotv_in", "rad/s", &o->clRotvIn}, {"PT.Clutch.rotv_out", "rad/s", &o->clRotvOut},
      {"PT.Clutch.Trq_E2C", "Nm", &o->clTrqE2C}, {"PT.Clutch.Trq_C2GB", "Nm", &o->clTrqC2GB},
      {"PT.GearBox.rot_in", "rad", &o->gbRotIn}, {"PT.GearBox.rot_out", "rad", &o->gbRotOut},
      {"PT.GearBox.rotv_in", "rad/s", &o->gbRotvIn},
      {"PT.GearBox.rotv_out", "rad/s", &o->gbRotvOut},
      {"PT.GearBox.Trq_C2GB", "Nm", &o->gbTrqC2GB}, {"PT.GearBox.Trq_GB2DL", "Nm", &o->gbTrqGB2DL},
      {"PT.GearBox.i", "", &o->gbI}, {"PT.GearBox.Trq_ext2GBout", "Nm", &o->gbTrqExt},
      /* the vehicle's view of the powertrain (12.2) */
      {"Vhcl.Engine.rotv", "rad/s", &o->engRotv}, {"Vhcl.GearBox.rotv_in", "rad/s", &o->gbRotvIn}};
  for (size_t i = 0; i < sizeof q / sizeof q[0]; i++) {
    snprintf(name, sizeof name, "%s", q[i].n);
    if (cm_dictAdd(d, name, q[i].u, CM_QDOUBLE, q[i].p) < 0) goto fail;
  }
  if (hasDiff(pt->p.kind, CM_PT_HANGON)) {
    snprintf(name, sizeof name, "PT.Gen.DL.HangOn.Trq_Cpl2B");
    if (cm_dictAdd(d, name, "Nm", CM_QDOUBLE, &o->cplTrq2B[CM_PT_HANGON]) < 0) goto fail;
    snprintf(name, sizeof name, "PT.Gen.DL.HangOn.drotv_Diff2o");
    if (cm_dictAdd(d, name, "rad/s", CM_QDOUBLE, &o->hangOnDrotv) < 0) goto fail;
  }
  static const char* const dn[3] = {"FDiff", "RDiff", "CDiff"};
  for (int x = 0; x < 3; x++) {
    if (!hasDiff(pt->p.kind, x)) continue;
    snprintf(name, sizeof name, "PT.Gen.DL.%s.rotv_in", dn[x]);
    if (cm_dictAdd(d, name, "rad/s", CM_QDOUBLE, &o->diffRotvIn[x]) < 0) goto fail;
    snprintf(name, sizeof name, "PT.Gen.DL.%s.Trq_ext2in", dn[x]);
    if (cm_dictAdd(d, name, "Nm", CM_QDOUBLE, &o->diffTrqIn[x]) < 0) goto fail;
    if (pt->p.diff[x].cpl.kind == CM_PT_CPL_NONE) continue;
    snprintf(name, sizeof name, "PT.Gen.DL.%s.Trq_Cpl2B", dn[x]);
    if (cm_dictAdd(d, name, "Nm", CM_QDOUBLE, &o->cplTrq2B[x]) < 0) goto fail;
  }
  snprintf(name, sizeof name, "PT.Engine.on");
  if (cm_dictAdd(d, name, "", CM_QINT, &o->engOn) < 0) goto fail;
  snprintf(name, sizeof name, "Vhcl.Engine.on");
  if (cm_dictAdd(d, name, "", CM_QINT, &o->engOn) < 0) goto fail;
  snprintf(name, sizeof name, "PT.Engine.Starter");
  if (cm_dictAdd(d, name, "", CM_QINT, &o->engStarter) < 0) goto fail;
  snprintf(name, sizeof name, "PT.GearBox.GearNo");
  if (cm_dictAdd(d, name, "", CM_QINT, &o->gbGearNo) < 0) goto fail;
  return 0;
fail:
  snprintf(err, nerr, "cannot register %s", name);
  return -1;
}
