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
 * on a wheel of 0.04 cm3/bar has a time constant of 4e-8 s), so each call is
 * cut into sub-steps h <= 1e-4 s and every sub-step is implicit Euler:
 *   V = V0 + h * sum Q(p(V)), solved by Newton with the analytic Jacobian.
 * Implicit Euler is L-stable for any h, so the stiff parts settle instead of
 * oscillating; the final volumes are V0 + h * (flows of the last iterate), which
 * keeps the volume balance exact up to rounding. */
#include "brake/brake.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define HMAX 1e-4             /* longest sub-step [s] */
#define GSTOP 1000.0          /* LPA gradient outside pMin..pMax [bar/cm3] (hard-coded, 9.6.8) */

enum { C_VALVE = 0, C_CHECK, C_PLIM, C_PUMP };

enum {
  Q_PV = 0, Q_PVCHECK = 2, Q_PLIM = 4, Q_IN = 6, Q_INCHECK = 10, Q_OUT = 14,
  Q_LPACHECK = 18, Q_SV = 20, Q_PUMP = 22, NCONN = 24
};

typedef struct conn {
  int type, a, b;             /* flow a -> b positive */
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
}

void cm_brakeHydParFree(cmBrakeHydPar* p) {
  for (int k = 0; k < 4; k++) cmu_lut1Free(&p->ratioMap[k]);
  for (int k = 0; k < 2; k++) cmu_lut1Free(&p->pv[k]);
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

static int posOri(const cmBrakeOri* o) { return o->qOri >= 0.0 && o->qPipe > 0.0; }

int cm_brakeHydInit(cmBrakeHyd* h, cmBrakeHydPar* p, char* msg, size_t nmsg) {
  memset(h, 0, sizeof *h);
  const char* why = NULL;
  if (!(p->mcArea > 0.0)) why = "MC.area must be > 0";
  else if (!(p->mcC >= 0.0) || !(p->mcF0 >= 0.0) || !(p->mcXCB >= 0.0))
    why = "MC.springConst, MC.springLoad and MC.xCompBore must be >= 0";
  else if (p->pv[0].n < 2 || p->pv[1].n < 2)
    why = "Cyl_f.pv.mapping and Cyl_r.pv.mapping are required";
  else if (!(p->attDp2dv > 0.0) || !(p->supDp2dv > 0.0))
    why = "Att.dp2dv and SuppL.dp2dv must be > 0";
  else if (!(p->lpaVMax > 0.0) || !(p->lpaPMax > p->lpaPMin) || !(p->lpaPMin >= 0.0))
    why = "LPA needs vMax > 0 and pMax > pMin >= 0";
  else if (!(p->puPEdge < p->puP63)) why = "Pump.pEdge must be below Pump.p63Prcnt";
  else if (!(p->puFull >= 0.0) || !(p->puZero >= 0.0)) why = "Pump.Full and Pump.Zero must be >= 0";
  else if (!(p->booAmpli >= 1.0)) why = "Boo.ampli must be >= 1";
  for (int k = 0; k < 2 && !why; k++)
    if (!posOri(&p->inlet[k]) || !posOri(&p->inCheck[k]) || !posOri(&p->outlet[k]))
      why = "valve flow coefficients must be >= 0 and pipe coefficients > 0";
  if (!why && (!posOri(&p->pv_) || !posOri(&p->plim) || !posOri(&p->pvCheck) ||
               !posOri(&p->sv) || !posOri(&p->lpaCheck)))
    why = "valve flow coefficients must be >= 0 and pipe coefficients > 0";
  for (int k = 0; k < 2 && !why; k++)
    for (int i = 1; i < p->pv[k].n; i++)
      if (!(p->pv[k].y[i] > p->pv[k].y[i - 1])) why = "pv.mapping pressures must rise strictly";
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
 * for small dp); *g = dQ/d(dp) */
static double oriFlow(double dp, double qV, double qP, double* g) {
  if (!(qV > 0.0)) { *g = 0.0; return 0.0; }
  double a = 1.0 / (qV * qV), b = 1.0 / qP, d = fabs(dp);
  double q = 2.0 * d / (b + sqrt(b * b + 4.0 * a * d));
  *g = 1.0 / (2.0 * a * q + b);
  return dp < 0.0 ? -q : q;
}

/* node pressure and dp/dV */
typedef struct mcState {
  int fixed;                  /* bore open or pMC input: MC is the reservoir at pfix */
  double pfix, pc0, k;        /* closed: p = pc0 + k V */
} mcState;

static double nodeP(const cmBrakeHyd* h, const mcState* mc, int n, double v, double* s) {
  const cmBrakeHydPar* p = &h->p;
  if (n == CMB_N_MC) {
    if (mc->fixed) { *s = 0.0; return mc->pfix; }
    *s = mc->k;
    return mc->pc0 + mc->k * v;                                     /* EQ 60 */
  }
  if (n < CMB_N_WB) { *s = p->attDp2dv; return p->attDp2dv * v; } /* EQ 65 */
  if (n < CMB_N_LPA) {                                             /* EQ 64 */
    const cmuLut1* t = &p->pv[(n - CMB_N_WB) / 2];
    *s = cmu_lut1Slope(t, v, NULL);
    return cmu_lut1Eval(t, v, NULL);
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

/* the connections for the valve signals of this step */
static void buildConns(const cmBrakeHyd* h, const tBrakeIF* bif, conn* cn) {
  const cmBrakeHydPar* p = &h->p;
  for (int c = 0; c < 2; c++) {
    double apv = 1.0 - bif->V[8 + c], asv = bif->V[10 + c];  /* pilot open if 0, suction closed */
    cn[Q_PV + c] = (conn){C_VALVE, CMB_N_MC, CMB_N_ATT + c, apv * p->pv_.qOri, p->pv_.qPipe};
    cn[Q_PVCHECK + c] =
        (conn){C_CHECK, CMB_N_MC, CMB_N_ATT + c, p->pvCheck.qOri, p->pvCheck.qPipe};
    cn[Q_PLIM + c] = (conn){C_PLIM, CMB_N_ATT + c, CMB_N_MC, p->plim.qOri, p->plim.qPipe};
    cn[Q_LPACHECK + c] =
        (conn){C_CHECK, CMB_N_LPA + c, CMB_N_SUP + c, p->lpaCheck.qOri, p->lpaCheck.qPipe};
    cn[Q_SV + c] = (conn){C_VALVE, CMB_N_MC, CMB_N_SUP + c, asv * p->sv.qOri, p->sv.qPipe};
    cn[Q_PUMP + c] = (conn){C_PUMP, CMB_N_SUP + c, CMB_N_ATT + c, 0.0, 1.0};
  }
  for (int w = 0; w < 4; w++) {
    int ax = w / 2, c = h->wc[w];
    double ain = 1.0 - bif->V[w], aout = bif->V[4 + w];          /* inlet open if 0 */
    if (ain < 0.0) ain = 0.0;
    if (ain > 1.0) ain = 1.0;
    if (aout < 0.0) aout = 0.0;
    if (aout > 1.0) aout = 1.0;
    cn[Q_IN + w] = (conn){C_VALVE, CMB_N_ATT + c, CMB_N_WB + w, ain * p->inlet[ax].qOri,
                          p->inlet[ax].qPipe};
    cn[Q_INCHECK + w] = (conn){C_CHECK, CMB_N_WB + w, CMB_N_ATT + c, p->inCheck[ax].qOri,
                               p->inCheck[ax].qPipe};
    cn[Q_OUT + w] = (conn){C_VALVE, CMB_N_WB + w, CMB_N_LPA + c, aout * p->outlet[ax].qOri,
                           p->outlet[ax].qPipe};
  }
  for (int c = 0; c < 2; c++) {
    if (cn[Q_PV + c].qV < 0.0) cn[Q_PV + c].qV = 0.0;
    if (cn[Q_SV + c].qV < 0.0) cn[Q_SV + c].qV = 0.0;
  }
}

/* pump flow EQ 67-70: n * (qMax - cLoss dp) * (1 - e^(-(ps - pEdge)/(p63 - pEdge))) */
static double pumpFlow(const cmBrakeHydPar* p, double n, double ps, double pd, double* gs,
                       double* gd, double* qs0) {
  double qs = p->puQMax - p->puCLoss * (pd - ps);                 /* EQ 67 */
  double dqs = p->puCLoss;
  if (qs < 0.0) { qs = 0.0; dqs = 0.0; }
  *qs0 = qs;
  double cav = 0.0, dcav = 0.0;
  if (ps > p->puPEdge) {                                            /* EQ 69 */
    double e = exp(-(ps - p->puPEdge) / (p->puP63 - p->puPEdge));
    cav = 1.0 - e;
    dcav = e / (p->puP63 - p->puPEdge);
  }
  *gs = n * (dqs * cav + qs * dcav);
  *gd = -n * dqs * cav;
  return n * qs * cav;
}

/* flows of all connections at volumes v; dQ/dp of the a and b sides */
static void flows(const cmBrakeHyd* h, const mcState* mc, const conn* cn, const double* v,
                  double* q, double* ga, double* gb, double* pn, double* sn, double* qs0) {
  const cmBrakeHydPar* p = &h->p;
  for (int n = 0; n < CMB_NNODE; n++) pn[n] = nodeP(h, mc, n, v[n], &sn[n]);
  for (int j = 0; j < NCONN; j++) {
    const conn* c = &cn[j];
    double dp = pn[c->a] - pn[c->b], g = 0.0;
    q[j] = 0.0;
    ga[j] = gb[j] = 0.0;
    if (c->type == C_VALVE) {
      q[j] = oriFlow(dp, c->qV, c->qP, &g);
    } else if (c->type == C_CHECK) {
      if (dp > 0.0) q[j] = oriFlow(dp, c->qV, c->qP, &g);
    } else if (c->type == C_PLIM) {                                 /* EQ 83-84 */
      if (dp > p->plimPOpen) q[j] = oriFlow(dp - p->plimPOpen, c->qV, c->qP, &g);
    } else {
      double gs, gd;
      q[j] = pumpFlow(p, h->nPump, pn[c->a], pn[c->b], &gs, &gd, &qs0[j - Q_PUMP]);
      ga[j] = gs;
      gb[j] = gd;
      continue;
    }
    ga[j] = g;
    gb[j] = -g;
  }
}

static void netChange(const conn* cn, const double* q, double hstep, double* dv) {
  for (int n = 0; n < CMB_NNODE; n++) dv[n] = 0.0;
  for (int j = 0; j < NCONN; j++) {
    dv[cn[j].a] -= hstep * q[j];
    dv[cn[j].b] += hstep * q[j];
  }
}

/* solve a x = b in place (n x n, partial pivoting); -1 if singular */
static int gauss(double* a, double* b, int n) {
  for (int k = 0; k < n; k++) {
    int piv = k;
    for (int i = k + 1; i < n; i++)
      if (fabs(a[i * n + k]) > fabs(a[piv * n + k])) piv = i;
    if (a[piv * n + k] == 0.0) return -1;
    if (piv != k) {
      for (int j = 0; j < n; j++) {
        double t = a[k * n + j];
        a[k * n + j] = a[piv * n + j];
        a[piv * n + j] = t;
      }
      double t = b[k];
      b[k] = b[piv];
      b[piv] = t;
    }
    for (int i = k + 1; i < n; i++) {
      double f = a[i * n + k] / a[k * n + k];
      if (f == 0.0) continue;
      for (int j = k; j < n; j++) a[i * n + j] -= f * a[k * n + j];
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

/* one implicit Euler sub-step of length hs */
static int subStep(cmBrakeHyd* h, const mcState* mc, const conn* cn, double hs) {
  enum { N = CMB_NNODE };
  double v0[N], v[N], q[NCONN], ga[NCONN], gb[NCONN], pn[N], sn[N], dv[N], qs0[2] = {0, 0};
  double jac[N * N], r[N];
  memcpy(v0, h->v, sizeof v0);
  memcpy(v, h->v, sizeof v);
  for (int it = 0; it < 40; it++) {
    flows(h, mc, cn, v, q, ga, gb, pn, sn, qs0);
    netChange(cn, q, hs, dv);
    for (int i = 0; i < N; i++) r[i] = -(v[i] - v0[i] - dv[i]);
    memset(jac, 0, sizeof jac);
    for (int i = 0; i < N; i++) jac[i * N + i] = 1.0;
    for (int j = 0; j < NCONN; j++) {
      int a = cn[j].a, b = cn[j].b;
      double da = hs * ga[j] * sn[a], db = hs * gb[j] * sn[b];  /* h dQ/dV_a, h dQ/dV_b */
      jac[a * N + a] += da;
      jac[a * N + b] += db;
      jac[b * N + a] -= da;
      jac[b * N + b] -= db;
    }
    if (gauss(jac, r, N) < 0) return -1;
    double mx = 0.0;
    for (int i = 0; i < N; i++) {
      v[i] += r[i];
      if (fabs(r[i]) > mx) mx = fabs(r[i]);
    }
    if (!isfinite(mx)) return -1;
    if (mx < 1e-13) break;
  }
  /* volumes from the flows of the final iterate: exact balance */
  flows(h, mc, cn, v, q, ga, gb, pn, sn, qs0);
  netChange(cn, q, hs, dv);
  for (int i = 0; i < N; i++) h->v[i] = v0[i] + dv[i];
  memcpy(h->q, q, sizeof q);
  h->q[NCONN] = qs0[0];
  h->q[NCONN + 1] = qs0[1];
  return 0;
}

int cm_brakeHydEval(cmBrakeHyd* h, tBrakeIF* bif, double dt) {
  const cmBrakeHydPar* p = &h->p;
  /* pedal and booster (EQ 55-58) */
  double fped = bif->Pedal * p->pedal2Frc;                          /* EQ 56 */
  double fin = p->pedalRatio * fped;                                /* EQ 55 */
  double fout = cm_brakeHydBooOut(p, fin);                          /* EQ 57 */
  bif->PedFrc = fped;
  bif->Rel_SW = 0;
  if (p->booType == CMB_BOO_TARGETPRESSURE) {
    /* automatic pressure: after the delay, first order to sign2press * signal */
    h->booT = bif->BooSignal > 0.0 ? h->booT + dt : 0.0;
    double tgt = h->booT >= p->booDelay ? p->booSign2p * bif->BooSignal : 0.0;
    if (p->boo63 > 0.0) h->booP += (tgt - h->booP) * (1.0 - exp(-dt / p->boo63));
    else h->booP = tgt;
    if (h->booP > 0.0) {
      double fa = h->booP * 10.0 * p->mcArea + p->mcF0;
      if (fa > fout) fout = fa;                                     /* EQ 58 */
    }
    bif->Rel_SW = fped > p->booRelF;
  }
  mcState mc;
  mc.k = p->mcC * 1e-3 / (p->mcArea * p->mcArea);                 /* bar per cm3 */
  mc.pc0 = (fout - p->mcF0 - p->mcC * p->mcXCB * 1e-3) / (p->mcArea * 10.0);
  conn cn[NCONN];
  buildConns(h, bif, cn);
  int nsub = (int)ceil(dt / HMAX - 1e-9);
  if (nsub < 1) nsub = 1;
  double hs = dt / nsub;
  double ntgt = bif->PumpIsOn ? 1.0 : 0.0, tau = bif->PumpIsOn ? p->puFull : p->puZero;
  for (int s = 0; s < nsub && dt > 0.0; s++) {
    /* compensation bore (EQ 60): open while no fluid is delivered and the force
     * does not reach the closing point; then MC is the reservoir at 0 bar */
    mc.fixed = bif->Use_pMCInput || (h->v[CMB_N_MC] >= 0.0 && mc.pc0 <= 0.0);
    mc.pfix = bif->Use_pMCInput ? bif->pMC_in : 0.0;
    h->mcOpen = !bif->Use_pMCInput && mc.fixed;
    h->nPump = tau > 0.0 ? h->nPump + (ntgt - h->nPump) * (1.0 - exp(-hs / tau)) : ntgt;
    if (subStep(h, &mc, cn, hs) < 0) return -1;
    /* a fixed MC or a piston back behind the bore exchanges with the reservoir */
    if (mc.fixed || h->v[CMB_N_MC] > 0.0) {
      h->vRes += h->v[CMB_N_MC];
      h->v[CMB_N_MC] = 0.0;
    }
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
  /* EQ 71: the return voltage from the flow of circuit 0 without cavitation */
  bif->PuRetVolt = p->puQMax > 0.0 ? p->puGenVMax * h->nPump * h->q[NCONN] / p->puQMax : 0.0;
  return 0;
}
