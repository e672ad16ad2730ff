/* pt_generic.c - powertrain "Generic" GenFront / GenRear (spec 8.2): the degrees of freedom
 * engine, clutch output, four wheels with an open differential, one implicit step per call.
 * docs/MODELS.md derives the system solved here. */
#include "pt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define PI 3.14159265358979323846
#define NF 6                  /* full coordinates: E, C, wheels FL FR RL RR */
#define MAXIT 24              /* active-set passes (brakes, engine drag, clutch limits) */
#define IC_MIN 1e-5           /* floor of the clutch-out inertia: it is a DOF in neutral */

enum { FE = 0, FC = 1, FW = 2 };

int cm_ptCheck(const cmPtPrm* p, char* err, size_t nerr) {
  const cmPtEngine* e = &p->eng;
  if (p->kind != CM_PT_GENFRONT && p->kind != CM_PT_GENREAR) {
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
  if (!(e->exponent > 0.0)) { snprintf(err, nerr, "Engine.Exponent must be > 0"); return -1; }
  const double in[] = {p->cl.Iin, p->cl.Iout, p->gb.Iin, p->gb.Iout, p->diff.Iin, p->diff.Iout,
                       p->diff.Icage, p->Idl};
  for (size_t i = 0; i < sizeof in / sizeof in[0]; i++)
    if (!(in[i] >= 0.0)) { snprintf(err, nerr, "inertias must be >= 0"); return -1; }
  if (!(p->cl.trqFric >= 0.0) || !(p->cl.trqKd >= 0.0) || !(p->cl.dFric >= 0.0) ||
      !(p->cl.kFP >= 0.0) || !(p->cl.dFP >= 0.0)) {
    snprintf(err, nerr, "clutch torques, stiffness and damping must be >= 0");
    return -1;
  }
  if (!(p->diff.i != 0.0) || !isfinite(p->diff.i)) {
    snprintf(err, nerr, "the differential ratio must be finite and non-zero");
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
  pt->omE = om0;
  pt->on = om0 > 0.0 && om0 > e->rotvOff;
  pt->omC = 0.0;
}

void cm_ptFree(cmPt* pt) { cm_ptEngineFree(&pt->p.eng); }

static int drivenFirst(const cmPt* pt) { return pt->p.kind == CM_PT_GENFRONT ? 0 : 2; }

void cm_ptSetRolling(cmPt* pt, const double om[4], int gear) {
  for (int k = 0; k < 4; k++) pt->om[k] = om[k];
  if (!cm_ptGearValid(&pt->p.gb, gear)) gear = 0;
  pt->gear = gear;
  pt->iG = cm_ptGearRatio(&pt->p.gb, gear);
  pt->shiftLeft = 0;
  pt->phi = 0.0;
  if (gear != 0) {
    int a = drivenFirst(pt);
    pt->omC = pt->iG * pt->p.diff.i * 0.5 * (om[a] + om[a + 1]);
    pt->omE = pt->omC;
  }
  /* a run starts with the engine running: at least at idle (the clutch slips if the
   * driveline turns slower) */
  double idle = pt->p.eng.nIdle * (2.0 * M_PI / 60.0);
  if (pt->omE < idle) pt->omE = idle;
  pt->on = pt->omE > pt->p.eng.rotvOff && pt->omE > 0.0;
}

/* solve A x = b (n <= NF) by Gauss with partial pivoting; A, b destroyed; 0 or -1 */
static int gauss(double A[NF][NF], double b[NF], int n, double x[NF]) {
  for (int c = 0; c < n; c++) {
    int piv = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(A[r][c]) > fabs(A[piv][c])) piv = r;
    if (!(fabs(A[piv][c]) > 1e-300)) return -1;
    if (piv != c) {
      for (int k = 0; k < n; k++) { double t = A[c][k]; A[c][k] = A[piv][k]; A[piv][k] = t; }
      double t = b[c]; b[c] = b[piv]; b[piv] = t;
    }
    for (int r = c + 1; r < n; r++) {
      double f = A[r][c] / A[c][c];
      if (f == 0.0) continue;
      for (int k = c; k < n; k++) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int r = n - 1; r >= 0; r--) {
    double s = b[r];
    for (int k = r + 1; k < n; k++) s -= A[r][k] * x[k];
    x[r] = s / A[r][r];
  }
  return 0;
}

static double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

/* one clutch part of EQ 41-46: linear (stick) or saturated at +-cap */
typedef struct clPart {
  int sat;
  double tsat;                /* torque while saturated */
  double cap;
} clPart;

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

int cm_ptStep(cmPt* pt, const cmPtIn* in, char* err, size_t nerr) {
  const cmPtPrm* p = &pt->p;
  const cmPtEngine* e = &p->eng;
  const double dt = in->dt;
  if (!(dt > 0.0) || !isfinite(dt)) { snprintf(err, nerr, "step size must be > 0"); return -1; }
  for (int k = 0; k < 4; k++) {
    if (!(in->Iwheel[k] > 0.0)) { snprintf(err, nerr, "wheel %d: spin inertia must be > 0", k); return -1; }
    if (!isfinite(in->tauTire[k]) || !isfinite(in->dTauTire[k]) || !(in->Tbrake[k] >= 0.0)) {
      snprintf(err, nerr, "wheel %d: tire or brake torque not usable", k);
      return -1;
    }
  }
  if (!cm_ptGearValid(&p->gb, in->gear)) {
    snprintf(err, nerr, "gear %d is not available (%d forward, %d backward)", in->gear, p->gb.nFwd,
             p->gb.nBwd);
    return -1;
  }
  gearUpdate(pt, in->gear);

  /* engine state: stall below rotvOff, start with the starter (Kl50) up to starterOff */
  int crank = 0;
  if (pt->on && (!in->ignition || pt->omE < e->rotvOff || pt->omE <= 0.0)) pt->on = 0;
  if (!pt->on && in->ignition && in->starter) {
    crank = 1;
    if (pt->omE >= e->starterOff && pt->omE > e->rotvOff) pt->on = 1;
  }
  double tE = pt->on ? cm_ptEngineMap(e, pt->omE, in->gas) : (crank ? e->starterTrq : 0.0);
  if (pt->on && crank) tE += e->starterTrq;
  double dragOff = (!pt->on && !crank) ? fabs(e->trqKl15Off) : 0.0;

  /* coordinates y: E, [C in neutral], wheels */
  const int neutral = pt->gear == 0;
  const int n = neutral ? 6 : 5;
  const int w0 = neutral ? 2 : 1;
  const int a = drivenFirst(pt);
  const double iD = p->diff.i, iT = pt->iG * iD;
  double JE = e->I + p->cl.Iin;
  double JC = p->cl.Iout + p->gb.Iin;
  if (JC < IC_MIN) JC = IC_MIN;
  double Jcage = (p->gb.Iout + p->Idl + p->diff.Iin) * iD * iD + p->diff.Icage;

  double M[NF][NF], y0[NF], g[NF];
  memset(M, 0, sizeof M);
  memset(g, 0, sizeof g);
  M[0][0] = JE;
  y0[0] = pt->omE;
  g[0] = 1.0;
  if (neutral) { M[1][1] = JC; y0[1] = pt->omC; g[1] = -1.0; }
  for (int k = 0; k < 4; k++) {
    M[w0 + k][w0 + k] = in->Iwheel[k] + ((k == a || k == a + 1) ? p->diff.Iout : 0.0);
    y0[w0 + k] = pt->om[k];
  }
  /* open differential: the cage turns with the mean of its outputs; in gear the clutch
   * output turns with iG iD times the cage */
  double jpair = 0.25 * Jcage + (neutral ? 0.0 : 0.25 * JC * iT * iT);
  for (int i = a; i <= a + 1; i++)
    for (int j = a; j <= a + 1; j++) M[w0 + i][w0 + j] += jpair;
  if (!neutral) g[w0 + a] = g[w0 + a + 1] = -0.5 * iT;

  /* base system A0 y = r0: backward Euler with the implicit tire slope */
  double A0[NF][NF], r0[NF];
  for (int i = 0; i < n; i++) {
    r0[i] = 0.0;
    for (int j = 0; j < n; j++) {
      A0[i][j] = M[i][j] / dt;
      r0[i] += M[i][j] * y0[j] / dt;
    }
  }
  r0[0] += tE;
  for (int k = 0; k < 4; k++) {
    double dtau = in->dTauTire[k] < 0.0 ? in->dTauTire[k] : 0.0;
    A0[w0 + k][w0 + k] -= dtau;
    r0[w0 + k] += in->tauTire[k] - dtau * pt->om[k];
  }

  /* clutch EQ 37-46: friction part (EQ 41-42) and spring-damper part (EQ 45-46) */
  const double lam = cm_ptClutchLambda(&p->cl, in->clutch);
  clPart kd = {0, 0.0, (1.0 - lam) * p->cl.trqKd};
  clPart fr = {0, 0.0, (1.0 - lam) * p->cl.trqFric};
  if (!(kd.cap > 0.0)) kd.sat = 1;
  if (!(fr.cap > 0.0)) fr.sat = 1;

  /* Coulomb friction: brakes on the wheels, the ignition-off drag on the engine */
  double F[NF];
  int mode[NF];               /* 0 none, +-1 slipping that way, 2 held */
  for (int i = 0; i < n; i++) { F[i] = 0.0; mode[i] = 0; }
  F[0] = dragOff;
  for (int k = 0; k < 4; k++) F[w0 + k] = in->Tbrake[k];
  for (int i = 0; i < n; i++)
    if (F[i] > 0.0) mode[i] = y0[i] > 0.0 ? 1 : (y0[i] < 0.0 ? -1 : 2);

  double y[NF], A1[NF][NF], r1[NF];
  for (int it = 0; it < MAXIT; it++) {
    /* clutch terms: T = T0 + c (g . y) on the linear parts, fixed on the saturated ones */
    double c = 0.0, t0 = 0.0;
    if (!kd.sat) { c += p->cl.kFP * dt + p->cl.dFP; t0 += p->cl.kFP * pt->phi; }
    else t0 += kd.tsat;
    if (!fr.sat) c += p->cl.dFric;
    else t0 += fr.tsat;
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < n; j++) A1[i][j] = A0[i][j] + c * g[i] * g[j];
      r1[i] = r0[i] - g[i] * t0;
    }
    double A[NF][NF], r[NF];
    memcpy(A, A1, sizeof A);
    memcpy(r, r1, sizeof r);
    for (int i = 0; i < n; i++) {
      if (mode[i] == 1 || mode[i] == -1) r[i] -= mode[i] * F[i];
      if (mode[i] == 2) {
        for (int j = 0; j < n; j++) A[i][j] = 0.0;
        A[i][i] = 1.0;
        r[i] = 0.0;
      }
    }
    if (gauss(A, r, n, y) < 0) { snprintf(err, nerr, "singular powertrain system"); return -1; }
    int changed = 0;
    double dw = 0.0;
    for (int i = 0; i < n; i++) dw += g[i] * y[i];
    if (!kd.sat) {
      double t = p->cl.kFP * (pt->phi + dt * dw) + p->cl.dFP * dw;
      if (fabs(t) > kd.cap) { kd.sat = 1; kd.tsat = sgn(t) * kd.cap; changed = 1; }
    }
    if (!fr.sat) {
      double t = p->cl.dFric * dw;
      if (fabs(t) > fr.cap) { fr.sat = 1; fr.tsat = sgn(t) * fr.cap; changed = 1; }
    }
    for (int i = 0; i < n; i++) {
      if (mode[i] == 1 || mode[i] == -1) {
        if (y[i] * mode[i] <= 0.0) { mode[i] = 2; changed = 1; }
      } else if (mode[i] == 2) {
        double need = -r1[i];
        for (int j = 0; j < n; j++) need += A1[i][j] * y[j];
        if (fabs(need) > F[i] * (1.0 + 1e-12)) { mode[i] = need > 0.0 ? -1 : 1; changed = 1; }
      }
    }
    if (!changed) break;
  }

  /* friction torques actually applied */
  double fapp[NF];
  for (int i = 0; i < n; i++) {
    fapp[i] = 0.0;
    if (mode[i] == 1 || mode[i] == -1) fapp[i] = -mode[i] * F[i];
    else if (mode[i] == 2) {
      double need = -r1[i];
      for (int j = 0; j < n; j++) need += A1[i][j] * y[j];
      fapp[i] = need;
      y[i] = 0.0;
    }
  }

  /* clutch torque and spring state */
  double dw = 0.0;
  for (int i = 0; i < n; i++) dw += g[i] * y[i];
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
  double omC1 = neutral ? y[1] : iT * 0.5 * (y[w0 + a] + y[w0 + a + 1]);
  double omdE = (omE1 - pt->omE) / dt, omdC = (omC1 - pt->omC) / dt;
  cmPtOut* o = &pt->o;
  for (int k = 0; k < 4; k++) {
    double om1 = y[w0 + k];
    double dtau = in->dTauTire[k] < 0.0 ? in->dTauTire[k] : 0.0;
    double tau = in->tauTire[k] + dtau * (om1 - pt->om[k]);
    double omd = (om1 - pt->om[k]) / dt;
    o->trqB2W[k] = fapp[w0 + k];
    o->trqDrive[k] = in->Iwheel[k] * omd - tau - fapp[w0 + k];
    pt->om[k] = om1;
    pt->rot[k] = fmod(pt->rot[k] + dt * om1, 2.0 * PI);
    if (pt->rot[k] < 0.0) pt->rot[k] += 2.0 * PI;
    o->rotv[k] = om1;
    o->rot[k] = pt->rot[k];
  }
  pt->omE = omE1;
  pt->omC = omC1;
  pt->rotE = fmod(pt->rotE + dt * omE1, 2.0 * PI);
  pt->rotC = fmod(pt->rotC + dt * omC1, 2.0 * PI);
  double omCage = 0.5 * (pt->om[a] + pt->om[a + 1]);
  double omGbOut = iD * omCage;
  pt->rotGbOut = fmod(pt->rotGbOut + dt * omGbOut, 2.0 * PI);

  o->engRotv = omE1;
  o->engRot = pt->rotE;
  o->engTrq = tE + fapp[0];
  o->engOn = pt->on;
  o->engStarter = crank;
  o->clRotvIn = omE1;
  o->clRotvOut = omC1;
  o->clRotIn = pt->rotE;
  o->clRotOut = pt->rotC;
  o->clTrqE2C = o->engTrq - e->I * omdE;
  o->clTrqC2GB = tcl;
  o->gbRotvIn = omC1;
  o->gbRotvOut = omGbOut;
  o->gbRotIn = pt->rotC;
  o->gbRotOut = pt->rotGbOut;
  o->gbTrqC2GB = tcl;
  o->gbTrqGB2DL = neutral ? 0.0 : pt->iG * (tcl - JC * omdC);   /* EQ 50 */
  o->gbI = pt->iG;
  o->gbGearNo = pt->gear;
  o->diffRotvIn = omGbOut;
  o->diffTrqIn = o->gbTrqGB2DL;
  for (int i = 0; i < n; i++)
    if (!isfinite(y[i])) { snprintf(err, nerr, "powertrain speeds not finite"); return -1; }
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
  const char* dl = pt->p.kind == CM_PT_GENFRONT ? "FDiff" : "RDiff";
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
      {"PT.GearBox.i", "", &o->gbI}};
  for (size_t i = 0; i < sizeof q / sizeof q[0]; i++) {
    snprintf(name, sizeof name, "%s", q[i].n);
    if (cm_dictAdd(d, name, q[i].u, CM_QDOUBLE, q[i].p) < 0) goto fail;
  }
  snprintf(name, sizeof name, "PT.Gen.DL.%s.rotv_in", dl);
  if (cm_dictAdd(d, name, "rad/s", CM_QDOUBLE, &o->diffRotvIn) < 0) goto fail;
  snprintf(name, sizeof name, "PT.Gen.DL.%s.Trq_ext2in", dl);
  if (cm_dictAdd(d, name, "Nm", CM_QDOUBLE, &o->diffTrqIn) < 0) goto fail;
  snprintf(name, sizeof name, "PT.Engine.on");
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
