/* brake_hydesp.c - the hydraulic ESP brake model HydESP (spec 9.6).
 *
 * Network (per circuit c, Fig. 9.3), nodes of brake.h, connections below:
 *   MC -PV(c)/PVcheck(c)-> Att(c) -Inlet(w)/InCheck(w)-> WB(w) -Outlet(w)-> LPA(c)
 *   LPA(c) -LPAcheck(c)-> SuppL(c) -Pump(c)-> Att(c);  MC -SV(c)-> SuppL(c);
 *   Att(c) -PLim(c)-> MC
 * Every connection moves fluid from one node into another only, so the sum of
 * the node volumes plus the reservoir account is conserved.
 *
 * Integration: the network is stiff (a laminar pipe of qPipe 1e6 cm3/(s bar)
 * on a wheel of 0.04 cm3/bar has a time constant of 4e-8 s), so every sub-step
 * (h <= HMAX) is implicit Euler:
 *   V = V0 + h * sum Q(p(V)), solved by Newton with the analytic Jacobian.
 * Implicit Euler is L-stable for any h, so the stiff parts settle instead of
 * oscillating. Newton stops when its last update moved no node pressure by
 * more than PTOL (or, at rest, when every residual is below RTOL as a pressure).
 * Volume: the Jacobian's columns sum to 1 (below) and the residual's entries to
 * sum(V0) - sum(V), so every Newton update keeps sum(V) = sum(V0) and the final
 * iterate itself conserves the volume, to rounding, whatever the tolerance.
 * The Jacobian I + h dQ/dV has zero column sums off the identity, a non-negative diagonal and non-positive
 * off-diagonal terms (every flow rises with its upstream pressure and falls with
 * its downstream one, the pump included), so it is strictly column diagonally
 * dominant and Gaussian elimination needs no pivoting; the nodes are ordered
 * circuit by circuit with the master cylinder last, so the elimination of one
 * circuit never touches the other. docs/MODELS.md has the convergence study. */
#include "brake/brake.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HMAX 1e-3             /* longest sub-step [s] (convergence study in docs/MODELS.md) */
#define GSTOP 1000.0          /* LPA gradient outside pMin..pMax [bar/cm3] (hard-coded, 9.6.8) */
#define PTOL 1e-6             /* Newton tolerance: pressure change of the last update [bar] */
#define RTOL 1e-8             /* ... or every node residual as a pressure [bar] (at rest) */
#define ETOL 0.1              /* local error of a sub-step as pressure [bar] (see subStep) */
#define HMIN 1e-7             /* shortest sub-step [s] */
#define NEWTON_MAX 30

enum { C_VALVE = 0, C_CHECK, C_PLIM, C_PUMP };

enum {
  Q_PV = CMB_Q_PV, Q_PVCHECK = CMB_Q_PVCHECK, Q_PLIM = CMB_Q_PLIM, Q_IN = CMB_Q_IN,
  Q_INCHECK = CMB_Q_INCHECK, Q_OUT = CMB_Q_OUT, Q_LPACHECK = CMB_Q_LPACHECK, Q_SV = CMB_Q_SV,
  Q_PUMP = CMB_Q_PUMP, NCONN = CMB_NCONN
};

typedef struct conn {
  int type, a, b;             /* flow a -> b positive (node indices) */
  double qV, qP;              /* valve (alpha * qOri) and pipe coefficients */
} conn;

void cm_brakeHydParDefaults(cmBrakeHydPar* p) {
  memset(p, 0, sizeof *p);
  p->pedalRatio = 1.0;
  p->pedal2Frc = 300.0;
  p->booAmpli = 1.0;
  p->booRunOut = 1e9;
  p->puPEdge = -0.8;
  p->puP63 = -0.5;
  p->puGenVMax = 8.0;
  p->attDp2dv = 300.0;
  p->supDp2dv = 50.0;
  cmBrakeOri* o[] = {&p->inlet[0], &p->inlet[1], &p->inCheck[0], &p->inCheck[1], &p->outlet[0],
                     &p->outlet[1], &p->pv_, &p->plim, &p->pvCheck, &p->sv, &p->lpaCheck};
  for (size_t k = 0; k < sizeof o / sizeof o[0]; k++) o[k]->qPipe = 1e6;
  p->plimPOpen = 1e9;
  p->booPMax = 1e9;
}

void cm_brakeHydParFree(cmBrakeHydPar* p) {
  for (int k = 0; k < 4; k++) cmu_lut1Free(&p->ratioMap[k]);
  for (int k = 0; k < 2; k++) cmu_lut1Free(&p->pv[k]);
  cmu_lut1Free(&p->booGrad);
  cmu_lut1Free(&p->puMapStd);
  cmu_mapSecFree(&p->puMapPS);
  for (int k = 0; k < CMB_VD_N; k++) {
    cmu_lut1Free(&p->vdyn[k].tOpen);
    cmu_lut1Free(&p->vdyn[k].tClose);
    cmu_lut1Free(&p->vdyn[k].trStd);
    cmu_mapSecFree(&p->vdyn[k].trPS);
  }
}

void cm_brakeHydFree(cmBrakeHyd* h) { cm_brakeHydParFree(&h->p); }

/* circuits (9.6.2): X: 0 = FR/RL, 1 = FL/RR; II: 0 = FL/FR, 1 = RL/RR */
static void circuits(int ii, int* wc) {
  static const int x[4] = {1, 0, 0, 1}, pp[4] = {0, 0, 1, 1};
  for (int w = 0; w < 4; w++) wc[w] = ii ? pp[w] : x[w];
}

double cm_brakeHydCylP(const cmBrakeHyd* h, int wheel, double v) {
  return cmu_lut1Eval(&h->p.pv[wheel / 2], v, NULL);
}

/* the volume at which a monotonic V -> p table gives p (bisection on the
 * linearly extended curve) */
static double cylV(const cmuLut1* t, double p) {
  double lo = -1e3, hi = 1e3;
  for (int k = 0; k < 200; k++) {
    double m = 0.5 * (lo + hi);
    if (cmu_lut1Eval(t, m, NULL) < p) lo = m;
    else hi = m;
  }
  return 0.5 * (lo + hi);
}

static double clip01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

/* EQ 88-89 with the decimal logarithm of EQ 90; nu [mm2/s] > 1 */
static double loglog(double nu) { return log10(log10(nu)); }

double cm_brakeHydTempFactor(const cmBrakeHydPar* p, double T) {
  if (!p->fluidOn) return 1.0;
  double c = (loglog(p->fluidNu[1]) - loglog(p->fluidNu[0])) / (p->fluidT[1] - p->fluidT[0]);
  double k = loglog(p->fluidNu[0]) - c * p->fluidT[0];                 /* EQ 89 */
  double nuRef = pow(10.0, pow(10.0, c * p->fluidTRef + k));           /* EQ 90 */
  double nuT = pow(10.0, pow(10.0, c * T + k));                        /* EQ 88 */
  return nuRef / nuT;                                                  /* EQ 86 */
}

static int posOri(const cmBrakeOri* o) { return o->qOri >= 0.0 && o->qPipe > 0.0; }

static const char* checkPar(const cmBrakeHydPar* p) {
  if (!(p->mcArea > 0.0)) return "MC.area must be > 0";
  if (!(p->mcC >= 0.0) || !(p->mcF0 >= 0.0) || !(p->mcXCB >= 0.0))
    return "MC.springConst, MC.springLoad and MC.xCompBore must be >= 0";
  if (p->pv[0].n < 2 || p->pv[1].n < 2) return "Cyl_f.pv.mapping and Cyl_r.pv.mapping are required";
  if (!(p->attDp2dv > 0.0) || !(p->supDp2dv > 0.0)) return "Att.dp2dv and SuppL.dp2dv must be > 0";
  if (!(p->lpaVMax > 0.0) || !(p->lpaPMax > p->lpaPMin) || !(p->lpaPMin >= 0.0))
    return "LPA needs vMax > 0 and pMax > pMin >= 0";
  if (!(p->puPEdge < p->puP63)) return "Pump.pEdge must be below Pump.p63Prcnt";
  if (!(p->puFull >= 0.0) || !(p->puZero >= 0.0)) return "Pump.Full and Pump.Zero must be >= 0";
  if (!(p->booAmpli >= 1.0)) return "Boo.ampli must be >= 1";
  if (p->booType == CMB_BOO_PRESSUREGRADIENT && (p->booGrad.n < 2 || !(p->booPMax >= 0.0)))
    return "Boo.type PressureGradient needs Boo.pGrad.mapping and Boo.pMax >= 0";
  for (int k = 0; k < 2; k++)
    if (!posOri(&p->inlet[k]) || !posOri(&p->inCheck[k]) || !posOri(&p->outlet[k]))
      return "valve flow coefficients must be >= 0 and pipe coefficients > 0";
  if (!posOri(&p->pv_) || !posOri(&p->plim) || !posOri(&p->pvCheck) || !posOri(&p->sv) ||
      !posOri(&p->lpaCheck))
    return "valve flow coefficients must be >= 0 and pipe coefficients > 0";
  for (int k = 0; k < 2; k++) {
    for (int i = 1; i < p->pv[k].n; i++)
      if (!(p->pv[k].y[i] > p->pv[k].y[i - 1])) return "pv.mapping pressures must rise strictly";
    if (p->inQOriSm[k] > 0.0 && !(p->inPGr2Sm[k] >= p->inPSm2Gr[k]))
      return "Inlet pGr2Sm must not be below pSm2Gr";
  }
  if (p->fluidOn) {
    if (!(p->fluidNu[0] > 1.0) || !(p->fluidNu[1] > 1.0) || !(p->fluidNu[0] != p->fluidNu[1]))
      return "Fluid.P1.nue and Fluid.P2.nue must be > 1 mm2/s and differ";
    if (!(p->fluidT[0] > 0.0) || !(p->fluidT[1] > 0.0) || !(p->fluidT[0] != p->fluidT[1]) ||
        !(p->fluidTRef > 0.0))
      return "Fluid temperatures must be > 0 K and P1, P2 must differ";
  }
  return NULL;
}

int cm_brakeHydInit(cmBrakeHyd* h, cmBrakeHydPar* p, char* msg, size_t nmsg) {
  memset(h, 0, sizeof *h);
  const char* why = checkPar(p);
  if (why) {
    snprintf(msg, nmsg, "%s", why);
    cm_brakeHydParFree(p);
    return -1;
  }
  h->p = *p;
  memset(p, 0, sizeof *p);
  circuits(h->p.circuitII, h->wc);
  /* at rest every node is at 0 bar; the empty LPA rests on its stop */
  for (int w = 0; w < 4; w++) h->v[CMB_N_WB + w] = cylV(&h->p.pv[w / 2], 0.0);
  for (int c = 0; c < 2; c++) h->v[CMB_N_LPA + c] = -h->p.lpaPMin / GSTOP;
  h->mcOpen = 1;
  h->nf = 1.0;
  h->nfT = NAN;
  /* valves at rest: inlets and pilots open, outlets and suction valves closed */
  for (int k = 0; k < 4; k++) h->vpos[k] = 1.0;
  h->vpos[8] = h->vpos[9] = 1.0;
  static const int vd[12] = {CMB_VD_INLET_F, CMB_VD_INLET_F, CMB_VD_INLET_R, CMB_VD_INLET_R,
                             CMB_VD_OUTLET_F, CMB_VD_OUTLET_F, CMB_VD_OUTLET_R, CMB_VD_OUTLET_R,
                             CMB_VD_PV, CMB_VD_PV, CMB_VD_SV, CMB_VD_SV};
  for (int k = 0; k < 12; k++) {
    const cmBrakeValveDyn* d = &h->p.vdyn[vd[k]];
    if (d->trKind == 1) h->vpos[k] = clip01(cmu_lut1Eval(&d->trStd, 0.0, NULL));
    else if (d->trKind == 2) h->vpos[k] = clip01(cmu_mapSecEval(&d->trPS, 0.0, 0.0, NULL));
  }
  return 0;
}

double cm_brakeHydFluid(const cmBrakeHyd* h) {
  double s = h->vRes;
  for (int k = 0; k < CMB_NNODE; k++) s += h->v[k];
  return s;
}

/* EQ 60 in the spec's units: F [N], x [mm], A [cm2], c [N/m] -> p [bar] */
double cm_brakeHydMCp(const cmBrakeHydPar* p, double f, double x) {
  if (x <= p->mcXCB) return 0.0;
  return (f - p->mcF0 - p->mcC * x * 1e-3) / (p->mcArea * 10.0);
}

/* EQ 57: amplified up to the run-out force, ratio 1 above. The run-out force is
 * the force that gives pRunOut by EQ 60 at the bore (spring travel neglected). */
double cm_brakeHydBooOut(const cmBrakeHydPar* p, double fin) {
  if (p->booType == CMB_BOO_NONE) return fin;
  double fro = p->booRunOut * 10.0 * p->mcArea + p->mcF0;
  double fa = p->booAmpli * fin;
  if (fa <= fro) return fa;
  return fro + (fin - fro / p->booAmpli);
}

/* EQ 81 solved for Q: dp = a Q^2 + b Q, a = 1/qV^2, b = 1/qP (|dp| form, stable
 * for small dp); *g = dQ/d(dp), *gs = Q/dp (the secant, see subStep) */
static double oriFlow(double dp, double qV, double qP, double* g, double* gs) {
  if (!(qV > 0.0)) { *g = *gs = 0.0; return 0.0; }
  double a = 1.0 / (qV * qV), b = 1.0 / qP, d = fabs(dp);
  double q = 2.0 * d / (b + sqrt(b * b + 4.0 * a * d));
  *g = 1.0 / (2.0 * a * q + b);
  *gs = 1.0 / (a * q + b);
  return dp < 0.0 ? -q : q;
}

/* node pressure and dp/dV */
typedef struct mcState {
  int fixed;                  /* bore open or pMC input: MC is the reservoir at pfix */
  double pfix, pc0, k;        /* closed: p = pc0 + k V */
} mcState;

/* EQ 64 with the segment hint of the wheel: linear in the segment, extended
 * linearly beyond the first and last point */
static double cylP(const cmuLut1* t, int* hint, double v, double* s) {
  int i = *hint, last = t->n - 2;
  if (i < 0 || i > last) i = 0;
  while (i > 0 && v < t->x[i]) i--;
  while (i < last && v > t->x[i + 1]) i++;
  *hint = i;
  *s = (t->y[i + 1] - t->y[i]) / (t->x[i + 1] - t->x[i]);
  return t->y[i] + *s * (v - t->x[i]);
}

static double nodeP(cmBrakeHyd* h, const mcState* mc, int n, double v, double* s) {
  const cmBrakeHydPar* p = &h->p;
  if (n == CMB_N_MC) {
    if (mc->fixed) { *s = 0.0; return mc->pfix; }
    *s = mc->k;
    return mc->pc0 + mc->k * v;                                     /* EQ 60 */
  }
  if (n < CMB_N_WB) { *s = p->attDp2dv; return p->attDp2dv * v; } /* EQ 65 */
  if (n < CMB_N_LPA) {                                             /* EQ 64 */
    int w = n - CMB_N_WB;
    return cylP(&p->pv[w / 2], &h->hint[w], v, s);
  }
  if (n < CMB_N_SUP) {                                             /* Fig. 9.13 */
    if (v < 0.0) { *s = GSTOP; return p->lpaPMin + GSTOP * v; }
    if (v > p->lpaVMax) { *s = GSTOP; return p->lpaPMax + GSTOP * (v - p->lpaVMax); }
    *s = (p->lpaPMax - p->lpaPMin) / p->lpaVMax;
    return p->lpaPMin + *s * v;
  }
  *s = p->supDp2dv;                                                /* EQ 66 */
  return p->supDp2dv * v;
}

/* valve dynamics (9.6.13): the actual opening moves to the target at the rate
 * 1 / (opening or closing time at the valve's |dp|) of the deltaT mapping */
static double valveMove(const cmBrakeValveDyn* d, double pos, double tgt, double dp, double dt) {
  if (d->tOpen.n == 0 || tgt == pos) return tgt;
  const cmuLut1* t = tgt > pos ? &d->tOpen : &d->tClose;
  double tv = cmu_lut1Eval(t, fabs(dp), NULL);
  if (!(tv > 0.0)) return tgt;
  double step = dt / tv;
  if (tgt > pos) return pos + step >= tgt ? tgt : pos + step;
  return pos - step <= tgt ? tgt : pos - step;
}

/* the valve positions of this step from the signals: inlet open if 0 (V 0-3),
 * outlet closed if 0 (4-7), pilot open if 0 (8-9), suction closed if 0 (10-11),
 * or the valve's transfer mapping (9.6.13) with its pressure difference as 9.6.12
 * defines it, input side minus output side: inlet p_Att - p_wheel, outlet
 * p_wheel - p_LPA, pilot p_Att - p_MC, suction p_MC - p_SuppL (last pressures) */
static void moveValves(cmBrakeHyd* h, const tBrakeIF* bif, double dt) {
  const cmBrakeHydPar* p = &h->p;
  const double* pn = h->pNode;
  for (int k = 0; k < 12; k++) {
    double sig = clip01(bif->V[k]);
    double tgt = (k < 4 || k == 8 || k == 9) ? 1.0 - sig : sig;
    int d, in, out;
    if (k < 4) { d = CMB_VD_INLET_F + k / 2; in = CMB_N_ATT + h->wc[k]; out = CMB_N_WB + k; }
    else if (k < 8) {
      d = CMB_VD_OUTLET_F + (k - 4) / 2; in = CMB_N_WB + k - 4; out = CMB_N_LPA + h->wc[k - 4];
    } else if (k < 10) { d = CMB_VD_PV; in = CMB_N_ATT + k - 8; out = CMB_N_MC; }
    else { d = CMB_VD_SV; in = CMB_N_MC; out = CMB_N_SUP + k - 10; }
    const cmBrakeValveDyn* vd = &p->vdyn[d];
    double dp = pn[in] - pn[out];
    if (vd->trKind == 1) tgt = clip01(cmu_lut1Eval(&vd->trStd, sig, NULL));
    else if (vd->trKind == 2) tgt = clip01(cmu_mapSecEval(&vd->trPS, dp, sig, NULL));
    h->vpos[k] = valveMove(vd, h->vpos[k], tgt, dp, dt);
  }
}

/* the connections for the valve positions of this step; pipes scaled by nf (EQ 87) */
static void buildConns(const cmBrakeHyd* h, conn* cn) {
  const cmBrakeHydPar* p = &h->p;
  double nf = h->nf;
  for (int c = 0; c < 2; c++) {
    cn[Q_PV + c] = (conn){C_VALVE, CMB_N_MC, CMB_N_ATT + c, h->vpos[8 + c] * p->pv_.qOri,
                          nf * p->pv_.qPipe};
    cn[Q_PVCHECK + c] =
        (conn){C_CHECK, CMB_N_MC, CMB_N_ATT + c, p->pvCheck.qOri, nf * p->pvCheck.qPipe};
    cn[Q_PLIM + c] = (conn){C_PLIM, CMB_N_ATT + c, CMB_N_MC, p->plim.qOri, nf * p->plim.qPipe};
    cn[Q_LPACHECK + c] =
        (conn){C_CHECK, CMB_N_LPA + c, CMB_N_SUP + c, p->lpaCheck.qOri, nf * p->lpaCheck.qPipe};
    cn[Q_SV + c] =
        (conn){C_VALVE, CMB_N_MC, CMB_N_SUP + c, h->vpos[10 + c] * p->sv.qOri, nf * p->sv.qPipe};
    cn[Q_PUMP + c] = (conn){C_PUMP, CMB_N_SUP + c, CMB_N_ATT + c, 0.0, 1.0};
  }
  for (int w = 0; w < 4; w++) {
    int ax = w / 2, c = h->wc[w];
    double qin = h->inSmall[w] ? p->inQOriSm[ax] : p->inlet[ax].qOri;
    cn[Q_IN + w] = (conn){C_VALVE, CMB_N_ATT + c, CMB_N_WB + w, h->vpos[w] * qin,
                          nf * p->inlet[ax].qPipe};
    cn[Q_INCHECK + w] = (conn){C_CHECK, CMB_N_WB + w, CMB_N_ATT + c, p->inCheck[ax].qOri,
                               nf * p->inCheck[ax].qPipe};
    cn[Q_OUT + w] = (conn){C_VALVE, CMB_N_WB + w, CMB_N_LPA + c, h->vpos[4 + w] * p->outlet[ax].qOri,
                           nf * p->outlet[ax].qPipe};
  }
}

/* the pump delivery without cavitation at relative speed n and dp = pd - ps, and
 * d/d(dp) of it: EQ 67-70, n (qMax - cLoss dp) held >= 0, or Pump.Flow.mapping at
 * activation n (the slope by a central difference, held <= 0 for the Jacobian) */
static double pumpDelivery(const cmBrakeHydPar* p, double n, double dp, double* ddp) {
  if (p->puMapKind == 1) {
    *ddp = 0.0;
    return fmax(0.0, cmu_lut1Eval(&p->puMapStd, n, NULL));
  }
  if (p->puMapKind == 2) {
    double q = cmu_mapSecEval(&p->puMapPS, dp, n, NULL);
    double s = (cmu_mapSecEval(&p->puMapPS, dp + 0.5, n, NULL) -
                cmu_mapSecEval(&p->puMapPS, dp - 0.5, n, NULL));
    *ddp = s < 0.0 ? s : 0.0;
    if (q < 0.0) { *ddp = 0.0; q = 0.0; }
    return q;
  }
  double qs = p->puQMax - p->puCLoss * dp;                          /* EQ 67 */
  if (qs < 0.0) { *ddp = 0.0; return 0.0; }
  *ddp = -n * p->puCLoss;
  return n * qs;                                                    /* EQ 70: q ~ n */
}

/* pump flow with cavitation (EQ 68-69): q* = q (1 - e^(-(ps - pEdge)/(p63 - pEdge))) */
static double pumpFlow(const cmBrakeHydPar* p, double n, double ps, double pd, double* gs,
                       double* gd, double* qs0) {
  double ddp;
  double qs = pumpDelivery(p, n, pd - ps, &ddp);
  *qs0 = qs;
  double cav = 0.0, dcav = 0.0;
  if (ps > p->puPEdge) {                                            /* EQ 69 */
    double e = exp(-(ps - p->puPEdge) / (p->puP63 - p->puPEdge));
    cav = 1.0 - e;
    dcav = e / (p->puP63 - p->puPEdge);
  }
  *gs = -ddp * cav + qs * dcav;
  *gd = ddp * cav;
  return qs * cav;
}

/* EQ 71's qmax: the delivery at dp = 0 at full speed */
static double pumpQMax(const cmBrakeHydPar* p) {
  double d;
  return pumpDelivery(p, 1.0, 0.0, &d);
}

/* flows of all connections at volumes v; dQ/dp of the a and b sides. A check
 * valve or pressure-limiting valve flows (either way, EQ 81 / EQ 84) while it is
 * on[j], else not: the sub-step decides which are open (see subStep) */
static void flows(cmBrakeHyd* h, const mcState* mc, const conn* cn, const unsigned char* on,
                  const double* v, double* q, double* ga, double* gb, double* gsec, double* pn,
                  double* sn, double* qs0) {
  const cmBrakeHydPar* p = &h->p;
  for (int n = 0; n < CMB_NNODE; n++) pn[n] = nodeP(h, mc, n, v[n], &sn[n]);
  for (int j = 0; j < NCONN; j++) {
    const conn* c = &cn[j];
    double dp = pn[c->a] - pn[c->b], g = 0.0, g2 = 0.0;
    q[j] = 0.0;
    if (c->type == C_VALVE) {
      q[j] = oriFlow(dp, c->qV, c->qP, &g, &g2);
    } else if (c->type == C_CHECK) {
      if (on[j]) q[j] = oriFlow(dp, c->qV, c->qP, &g, &g2);
    } else if (c->type == C_PLIM) {                                 /* EQ 83-84 */
      if (on[j]) q[j] = oriFlow(dp - p->plimPOpen, c->qV, c->qP, &g, &g2);
    } else {
      double gs = 0.0, gd = 0.0;
      q[j] = h->nPump > 0.0
                 ? pumpFlow(p, h->nPump, pn[c->a], pn[c->b], &gs, &gd, &qs0[j - Q_PUMP])
                 : 0.0;
      ga[j] = gs;
      gb[j] = gd;
      gsec[j] = 0.0;
      continue;
    }
    ga[j] = g;
    gb[j] = -g;
    gsec[j] = g2;
  }
}

/* the opening pressure difference of a one-way connection (check valve 0, PLim pOpen) */
static double openAt(const cmBrakeHydPar* p, const conn* c) {
  return c->type == C_PLIM ? p->plimPOpen : 0.0;
}

/* the solver's order of the nodes: circuit 0 (Att, its wheels, LPA, SuppL),
 * circuit 1, the master cylinder last */
static void nodeOrder(const int* wc, int* pos) {
  int k = 0;
  for (int c = 0; c < 2; c++) {
    pos[CMB_N_ATT + c] = k++;
    for (int w = 0; w < 4; w++)
      if (wc[w] == c) pos[CMB_N_WB + w] = k++;
    pos[CMB_N_LPA + c] = k++;
    pos[CMB_N_SUP + c] = k++;
  }
  pos[CMB_N_MC] = k;
}

/* a x = b in place, n x n, no pivoting (column diagonally dominant, see the top);
 * rows with a zero in the pivot column are skipped. a keeps the factors (the
 * multipliers below the diagonal) for resolveDD. -1 if a pivot is not > 0 */
static int solveDD(double* a, double* b, int n) {
  for (int k = 0; k < n; k++) {
    double piv = a[k * n + k];
    if (!(piv > 0.0)) return -1;
    double inv = 1.0 / piv;
    for (int i = k + 1; i < n; i++) {
      double f = a[i * n + k];
      if (f == 0.0) continue;
      f *= inv;
      a[i * n + k] = f;
      for (int j = k + 1; j < n; j++) a[i * n + j] -= f * a[k * n + j];
      b[i] -= f * b[k];
    }
  }
  for (int k = n - 1; k >= 0; k--) {
    double s = b[k];
    for (int j = k + 1; j < n; j++) s -= a[k * n + j] * b[j];
    b[k] = s / a[k * n + k];
  }
  return 0;
}

/* another right-hand side with the factors solveDD left in a */
static void resolveDD(const double* a, double* b, int n) {
  for (int k = 0; k < n; k++)
    for (int i = k + 1; i < n; i++) b[i] -= a[i * n + k] * b[k];
  for (int k = n - 1; k >= 0; k--) {
    double s = b[k];
    for (int j = k + 1; j < n; j++) s -= a[k * n + j] * b[j];
    b[k] = s / a[k * n + k];
  }
}

/* one implicit Euler sub-step of length hs. Newton with the tangent dQ/d(dp)
 * converges quadratically while the flows run one way, but cycles where a
 * connection's pressure difference goes through zero (Q ~ sqrt(dp): the tangent
 * step overshoots to -dp). A connection whose dp changed sign between iterates
 * therefore uses the secant Q/dp for the next iterations (exact for a pure square
 * root at its zero), and the tangent again once its sign has held for three. The one-way valves (check valves,
 * PLim) make the flows kinked at their opening point, where Newton would cycle;
 * so they are an active set: open if dp is above the opening point at the start
 * (within ONBAND of it: as the last sub-step ended), Newton on the smooth system, then any open one with dp below its
 * opening point by more than DPTOL closes, any closed one above it opens, and
 * Newton continues from there (at most NSET rounds). The switched inlet apertures
 * are decided the same way from the pressure difference at the step's end. */
#define DPTOL 1e-5
#define NSET 6
#define ONBAND 0.1            /* [bar] */
static int subStep(cmBrakeHyd* h, const mcState* mc, conn* cn, const int* pos, double hs,
                   double* err) {
  enum { N = CMB_NNODE };
  double v0[N], v[N], q[NCONN], ga[NCONN], gb[NCONN], pn[N], sn[N], dv[N], qs0[2] = {0, 0};
  double jac[N * N], r[N], gsec[NCONN], dpPrev[NCONN], dv0[N] = {0}; /* set on the first iteration */
  unsigned char on[NCONN], sec[NCONN];
  int haveLU = 0;
  const cmBrakeHydPar* p = &h->p;
  memcpy(v0, h->v, sizeof v0);
  memcpy(v, h->v, sizeof v);
  for (int n = 0; n < N; n++) pn[n] = nodeP(h, mc, n, v[n], &sn[n]);
  for (int j = 0; j < NCONN; j++) {
    double d = pn[cn[j].a] - pn[cn[j].b] - openAt(p, &cn[j]);
    /* near its opening point a one-way valve starts as the last sub-step left it */
    on[j] = (cn[j].type == C_CHECK || cn[j].type == C_PLIM) &&
            (fabs(d) < ONBAND ? h->on[j] : d > 0.0);
  }
  for (int j = 0; j < NCONN; j++) {
    sec[j] = 0;
    dpPrev[j] = pn[cn[j].a] - pn[cn[j].b];
  }
  for (int set = 0;; set++) {
    for (int it = 0;; it++) {
      flows(h, mc, cn, on, v, q, ga, gb, gsec, pn, sn, qs0);
      for (int n = 0; n < N; n++) dv[n] = 0.0;
      for (int j = 0; j < NCONN; j++) {
        dv[cn[j].a] -= hs * q[j];
        dv[cn[j].b] += hs * q[j];
      }
      if (set == 0 && it == 0) memcpy(dv0, dv, sizeof dv0);
      double mx = 0.0;
      for (int i = 0; i < N; i++) {
        double ri = v0[i] + dv[i] - v[i];
        r[pos[i]] = ri;
        double e = fabs(ri) * sn[i];
        if (e > mx) mx = e;
      }
      if (!isfinite(mx)) return -1;
      h->nIter++;
      if (mx <= RTOL || it == NEWTON_MAX) break;
      memset(jac, 0, sizeof jac);
      for (int i = 0; i < N; i++) jac[i * N + i] = 1.0;
      for (int j = 0; j < NCONN; j++) {
        double dpj = pn[cn[j].a] - pn[cn[j].b];
        if (dpj * dpPrev[j] < 0.0) sec[j] = 3;
        else if (sec[j] > 0) sec[j]--;
        dpPrev[j] = dpj;
        if (sec[j] && cn[j].type != C_PUMP) {
          ga[j] = gsec[j];
          gb[j] = -gsec[j];
        }
        int a = pos[cn[j].a], b = pos[cn[j].b];
        double da = hs * ga[j] * sn[cn[j].a], db = hs * gb[j] * sn[cn[j].b];
        if (da == 0.0 && db == 0.0) continue;
        jac[a * N + a] += da;
        jac[a * N + b] += db;
        jac[b * N + a] -= da;
        jac[b * N + b] -= db;
      }
      if (solveDD(jac, r, N) < 0) return -1;
      haveLU = 1;
      double upd = 0.0;
      for (int i = 0; i < N; i++) {
        v[i] += r[pos[i]];
        double e = fabs(r[pos[i]]) * sn[i];
        if (e > upd) upd = e;
      }
      if (upd <= PTOL) break;
    }
    int flip = 0;
    for (int j = 0; j < NCONN; j++) {
      if (cn[j].type != C_CHECK && cn[j].type != C_PLIM) continue;
      double d = pn[cn[j].a] - pn[cn[j].b] - openAt(p, &cn[j]);
      if (on[j] && d < -DPTOL) { on[j] = 0; flip = 1; }
      else if (!on[j] && d > DPTOL && cn[j].qV > 0.0) { on[j] = 1; flip = 1; }
    }
    /* switched inlet apertures (Fig. 9.17) with the pressures at the step's end */
    for (int w = 0; w < 4; w++) {
      int ax = w / 2;
      if (!(p->inQOriSm[ax] > 0.0)) continue;
      double d = pn[CMB_N_ATT + h->wc[w]] - pn[CMB_N_WB + w];
      int sm = h->inSmall[w];
      if (!sm && d > p->inPGr2Sm[ax]) sm = 1;
      else if (sm && d < p->inPSm2Gr[ax]) sm = 0;
      if (sm != h->inSmall[w]) {
        h->inSmall[w] = sm;
        cn[Q_IN + w].qV = h->vpos[w] * (sm ? p->inQOriSm[ax] : p->inlet[ax].qOri);
        flip = 1;
      }
    }
    if (!flip || set == NSET) break;
  }
  memcpy(h->on, on, sizeof on);
  /* the final iterate: its sum is the sum of V0 (see the top); h->q are the
   * flows of the last evaluation, one update before it */
  /* the local error h/2 (Q_end - Q_start) per node, filtered through the last
   * Newton matrix (I - h dQ/dV)^-1 so that the stiff, quickly settling parts do
   * not count (Shampine's estimate), as a pressure */
  double e = 0.0, ev[N];
  for (int i = 0; i < N; i++) {
    h->v[i] = v[i];
    ev[pos[i]] = 0.5 * (dv[i] - dv0[i]);
  }
  if (haveLU) resolveDD(jac, ev, N);
  for (int i = 0; i < N; i++) {
    double ei = fabs(ev[pos[i]]) * sn[i];
    if (ei > e) e = ei;
  }
  *err = e;
  memcpy(h->q, q, sizeof q);
  h->q[NCONN] = qs0[0];
  h->q[NCONN + 1] = qs0[1];
  return 0;
}

/* the automatic booster force of TargetPressure / PressureGradient [N] (0: none) */
static double booAuto(cmBrakeHyd* h, const tBrakeIF* bif, double dt) {
  const cmBrakeHydPar* p = &h->p;
  if (p->booType == CMB_BOO_TARGETPRESSURE) {
    /* after the delay, first order to sign2press * signal (Fig. 9.8) */
    h->booT = bif->BooSignal > 0.0 ? h->booT + dt : 0.0;
    double tgt = h->booT >= p->booDelay ? p->booSign2p * bif->BooSignal : 0.0;
    if (p->boo63 > 0.0) h->booP += (tgt - h->booP) * (1.0 - exp(-dt / p->boo63));
    else h->booP = tgt;
  } else if (p->booType == CMB_BOO_PRESSUREGRADIENT) {
    /* dp/dt = pGrad(signal), held in 0..pMax (Fig. 9.9) */
    h->booP += dt * cmu_lut1Eval(&p->booGrad, bif->BooSignal, NULL);
    if (h->booP < 0.0) h->booP = 0.0;
    if (h->booP > p->booPMax) h->booP = p->booPMax;
  } else {
    return 0.0;
  }
  return h->booP > 0.0 ? h->booP * 10.0 * p->mcArea + p->mcF0 : 0.0;
}

static int hydEval(cmBrakeHyd* h, tBrakeIF* bif, double dt) {
  const cmBrakeHydPar* p = &h->p;
  if (!isfinite(bif->T_env) || !(bif->T_env > 0.0)) return -1;
  /* pedal and booster (EQ 55-59) */
  double fped = bif->Pedal * p->pedal2Frc;                          /* EQ 56 */
  double fin = p->pedalRatio * fped;                                /* EQ 55 */
  double fout = cm_brakeHydBooOut(p, fin);                          /* EQ 57 */
  double fa = booAuto(h, bif, dt);
  bif->PedFrc = fped;
  bif->Rel_SW = 0;
  if (p->booType == CMB_BOO_TARGETPRESSURE) bif->Rel_SW = fped > p->booRelF;
  else if (p->booType == CMB_BOO_PRESSUREGRADIENT) bif->Rel_SW = fped > 0.0 && fout > fa;
  if (fa > fout) fout = fa;                                         /* EQ 58 / 59 */
  /* EQ 86-90 only when the temperature changes */
  if (!(bif->T_env == h->nfT)) {
    h->nf = cm_brakeHydTempFactor(p, bif->T_env);
    h->nfT = bif->T_env;
  }
  mcState mc;
  mc.k = p->mcC * 1e-3 / (p->mcArea * p->mcArea);                 /* bar per cm3 */
  mc.pc0 = (fout - p->mcF0 - p->mcC * p->mcXCB * 1e-3) / (p->mcArea * 10.0);
  moveValves(h, bif, dt);
  conn cn[NCONN];
  buildConns(h, cn);
  int pos[CMB_NNODE];
  nodeOrder(h->wc, pos);
  double ntgt = bif->PumpIsOn ? 1.0 : 0.0, tau = bif->PumpIsOn ? p->puFull : p->puZero;
  h->nIter = 0;
  int nsub = 0;
  /* hplan: the step the error control asks for; hs: that, cut to the call's end */
  double t = 0.0, hplan = h->hNext > 0.0 ? h->hNext : HMAX;
  while (dt > 0.0 && t < dt * (1.0 - 1e-12)) {
    double hs = hplan;
    if (hs > dt - t || dt - t - hs < 1e-3 * hs) hs = dt - t;
    /* compensation bore (EQ 60): open while no fluid is delivered and the force
     * does not reach the closing point; then MC is the reservoir at 0 bar */
    mc.fixed = bif->Use_pMCInput || (h->v[CMB_N_MC] >= 0.0 && mc.pc0 <= 0.0);
    mc.pfix = bif->Use_pMCInput ? bif->pMC_in : 0.0;
    h->mcOpen = !bif->Use_pMCInput && mc.fixed;
    double vSave[CMB_NNODE], nSave = h->nPump, err;
    int smSave[4];
    memcpy(vSave, h->v, sizeof vSave);
    memcpy(smSave, h->inSmall, sizeof smSave);
    h->nPump = tau > 0.0 ? h->nPump + (ntgt - h->nPump) * (1.0 - exp(-hs / tau)) : ntgt; /* EQ 70 */
    if (subStep(h, &mc, cn, pos, hs, &err) < 0) return -1;
    double fac = err > 0.0 ? 0.9 * sqrt(ETOL / err) : 2.0;
    if (err > ETOL && hs > HMIN) {
      /* local error too large: the same sub-step again, shorter */
      memcpy(h->v, vSave, sizeof vSave);
      memcpy(h->inSmall, smSave, sizeof smSave);
      h->nPump = nSave;
      buildConns(h, cn);
      hplan = fmax(HMIN, hs * fmax(0.2, fac));
      continue;
    }
    /* a fixed MC or a piston back behind the bore exchanges with the reservoir */
    if (mc.fixed || h->v[CMB_N_MC] > 0.0) {
      h->vRes += h->v[CMB_N_MC];
      h->v[CMB_N_MC] = 0.0;
    }
    t += hs;
    nsub++;
    double hn = hs * fmin(2.0, fac);
    if (hs < hplan) hplan = fac < 1.0 ? fmin(hplan, hn) : hplan;  /* a cut step: keep the plan */
    else hplan = fmin(HMAX, hn);
    h->hNext = hplan;
  }
  h->nsub = nsub;
  mc.fixed = bif->Use_pMCInput || (h->v[CMB_N_MC] >= 0.0 && mc.pc0 <= 0.0);
  mc.pfix = bif->Use_pMCInput ? bif->pMC_in : 0.0;
  for (int n = 0; n < CMB_NNODE; n++) {
    double sl;
    h->pNode[n] = nodeP(h, &mc, n, h->v[n], &sl);
  }
  bif->pMC = h->pNode[CMB_N_MC];
  /* piston travel: behind the bore it follows the springs, beyond it the fluid */
  double x;
  if (h->v[CMB_N_MC] < 0.0) x = p->mcXCB - h->v[CMB_N_MC] / p->mcArea * 10.0;
  else if (p->mcC > 0.0) x = fmax(0.0, fmin(p->mcXCB, (fout - p->mcF0) / p->mcC * 1e3));
  else x = fout > p->mcF0 ? p->mcXCB : 0.0;
  bif->PistTravel = x;
  bif->DiaphTravel = x;
  bif->PedTravel = x * p->pedalRatio;
  for (int w = 0; w < 4; w++) {
    double pw = h->pNode[CMB_N_WB + w];
    int ax = w / 2;
    double ratio = h->p.ratioMap[w].n > 0 ? cmu_lut1Eval(&h->p.ratioMap[w], pw, NULL)
                                          : p->ratio[w];           /* EQ 62 */
    bif->pWB[w] = pw;
    /* EQ 61: p [bar] * 1e5 * A [cm2] * 1e-4 * ratio * r [m] */
    bif->Trq_WB[w] = pw > 0.0 ? 10.0 * pw * p->pistArea[ax] * ratio * p->rBrake[ax] : 0.0;
  }
  for (int w = 0; w < 4; w++) {
    h->ua.qIN[w] = 1e-6 * h->q[Q_IN + w];
    h->ua.qOUT[w] = 1e-6 * h->q[Q_OUT + w];
    h->ua.cylV[w] = 1e-6 * h->v[CMB_N_WB + w];
  }
  for (int c = 0; c < 2; c++) {
    h->ua.qPV[c] = 1e-6 * h->q[Q_PV + c];
    h->ua.qPu[c] = 1e-6 * h->q[Q_PUMP + c];
    h->ua.qSV[c] = 1e-6 * h->q[Q_SV + c];
  }
  /* EQ 71: the return voltage from the flow of circuit 0 without cavitation (the
   * delivery already carries the speed n) */
  double qm = pumpQMax(p);
  bif->PuRetVolt = qm > 0.0 && h->nPump > 0.0 ? p->puGenVMax * h->q[NCONN] / qm : 0.0;
  return 0;
}

/* the state region of cmBrakeHyd: wc up to the memo */
#define HYD_STATE0 offsetof(cmBrakeHyd, wc)
#define HYD_NSTATE (offsetof(cmBrakeHyd, memo) - offsetof(cmBrakeHyd, wc))

int cm_brakeHydEval(cmBrakeHyd* h, tBrakeIF* bif, double dt) {
  /* a deterministic function of (interface, state, dt): a fixed point repeats */
  if (h->memo.ok && !h->memo.off && dt == h->memo.dt && memcmp(bif, &h->memo.in, sizeof *bif) == 0) {
    memcpy(bif, &h->memo.out, sizeof *bif);
    h->memo.hits++;
    return 0;
  }
  /* memcpy, not assignment: the padding bytes too, which the memcmp above compares */
  unsigned char s0[HYD_NSTATE];
  tBrakeIF in;
  memcpy(&in, bif, sizeof in);
  memcpy(s0, (const unsigned char*)h + HYD_STATE0, HYD_NSTATE);
  int rc = hydEval(h, bif, dt);
  h->memo.ok = rc == 0 && memcmp(s0, (const unsigned char*)h + HYD_STATE0, HYD_NSTATE) == 0;
  if (h->memo.ok) {
    memcpy(&h->memo.in, &in, sizeof in);
    memcpy(&h->memo.out, bif, sizeof *bif);
    h->memo.dt = dt;
  }
  return rc;
}
