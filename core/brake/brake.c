/* brake.c - the kind registry, the parts common to every brake model (9.3) and
 * the Brake.* quantities (9.4) */
#include "brake/brake.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/clones.h"

const cmBrakeKindInfo cm_brakeKinds[] = {
    {"PresDistrib", CMB_PRESDISTRIB},
    {"HydESP", CMB_HYDESP},
};
const int cm_brakeNKinds = (int)(sizeof cm_brakeKinds / sizeof cm_brakeKinds[0]);

int cm_brakeKindFind(const char* name) {
  for (int k = 0; k < cm_brakeNKinds; k++)
    if (strcmp(cm_brakeKinds[k].name, name) == 0) return (int)cm_brakeKinds[k].kind;
  return -1;
}

void cm_brakeKindList(char* out, size_t n) {
  size_t len = 0;
  if (n == 0) return;
  out[0] = '\0';
  for (int k = 0; k < cm_brakeNKinds && len < n; k++) {
    int w = snprintf(out + len, n - len, "%s%s", k ? ", " : "", cm_brakeKinds[k].name);
    if (w < 0) return;
    len += (size_t)w;
  }
}

void cm_brakeIFInit(tBrakeIF* bif) {
  memset(bif, 0, sizeof *bif);
  bif->T_env = 293.15;
}

static double clip01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

int cm_brakeCalc(cmBrake* b, tBrakeIF* bif, double dt) {
  if (!(dt >= 0.0)) return -1;
  /* the four inputs and the 16 valve signals at once: 0 x is 0 for finite x, NaN for inf
   * and NaN; two sums (even and odd) that the compiler keeps in one vector register */
  double z[2] = {0.0 * bif->Pedal, 0.0 * bif->Park};
  z[0] += 0.0 * bif->pMC_in;
  z[1] += 0.0 * bif->BooSignal;
  for (int k = 0; k < 16; k += 2) {
    z[0] += 0.0 * bif->V[k];
    z[1] += 0.0 * bif->V[k + 1];
  }
  if (!(z[0] == 0.0 && z[1] == 0.0)) return -1;
  bif->Pedal = clip01(bif->Pedal);
  bif->Park = clip01(bif->Park);
  int rc = -1;
  if (b->kind == CMB_PRESDISTRIB && b->pd) rc = cm_brakePDEval(b->pd, bif, dt);
  else if (b->kind == CMB_HYDESP && b->hyd) rc = cm_brakeHydEval(b->hyd, bif, dt);
  if (rc < 0) return -1;
  CMU_UNROLL
  for (int k = 0; k < 4; k++) {
    bif->Trq_WB[k] *= b->amplify[k];
    bif->Trq_PB[k] = bif->Park * b->parkTrq[k];
    bif->Trq_tot[k] = bif->Trq_WB[k] + bif->Trq_PB[k] + bif->Trq_ext[k];
  }
  return 0;
}

void cm_brakeFree(cmBrake* b) {
  free(b->pd);
  if (b->hyd) cm_brakeHydFree(b->hyd);
  free(b->hyd);
  b->pd = NULL;
  b->hyd = NULL;
}

typedef struct qdef {
  const char* name;
  const char* unit;
  double* p;
} qdef;

static int addList(cmDict* d, const qdef* q, size_t n) {
  for (size_t k = 0; k < n; k++) {
    int rc = cm_dictAdd(d, q[k].name, q[k].unit, CM_QDOUBLE, q[k].p);
    if (rc < 0) return rc;
  }
  return CM_DICT_OK;
}

static int addHyd(cmDict* d, cmBrakeHyd* h) {
  static const char* const pos[4] = {"FL", "FR", "RL", "RR"};
  char name[64];
  for (int c = 0; c < 2; c++) {
    struct { const char* pre; double* p; } e[] = {
        {"Brake.HydESP.Att_", &h->pNode[CMB_N_ATT + c]},
        {"Brake.HydESP.LPA_", &h->pNode[CMB_N_LPA + c]},
        {"Brake.HydESP.SuppL_", &h->pNode[CMB_N_SUP + c]},
    };
    for (size_t k = 0; k < sizeof e / sizeof e[0]; k++) {
      snprintf(name, sizeof name, "%s%d.p", e[k].pre, c);
      int rc = cm_dictAdd(d, name, "bar", CM_QDOUBLE, e[k].p);
      if (rc < 0) return rc;
    }
  }
  for (int c = 0; c < 2; c++) {
    struct { const char* pre; double* p; } e[] = {
        {"Brake.HydESP.qPV_", &h->ua.qPV[c]},
        {"Brake.HydESP.qPu_", &h->ua.qPu[c]},
        {"Brake.HydESP.qSV_", &h->ua.qSV[c]},
    };
    for (size_t k = 0; k < sizeof e / sizeof e[0]; k++) {
      snprintf(name, sizeof name, "%s%d", e[k].pre, c);
      int rc = cm_dictAdd(d, name, "m3/s", CM_QDOUBLE, e[k].p);
      if (rc < 0) return rc;
    }
  }
  for (int w = 0; w < 4; w++) {
    struct { const char *pre, *unit; double* p; } e[] = {
        {"Brake.HydESP.Cyl_p_", "bar", &h->pNode[CMB_N_WB + w]},
        {"Brake.HydESP.Cyl_v_", "m3", &h->ua.cylV[w]},
        {"Brake.HydESP.qIN_", "m3/s", &h->ua.qIN[w]},
        {"Brake.HydESP.qOUT_", "m3/s", &h->ua.qOUT[w]},
    };
    for (size_t k = 0; k < sizeof e / sizeof e[0]; k++) {
      snprintf(name, sizeof name, "%s%s", e[k].pre, pos[w]);
      int rc = cm_dictAdd(d, name, e[k].unit, CM_QDOUBLE, e[k].p);
      if (rc < 0) return rc;
    }
  }
  return cm_dictAdd(d, "Brake.HydESP.nPump", "", CM_QDOUBLE, &h->nPump);
}

int cm_brakeAddQuants(cmDict* d, cmBrake* b, tBrakeIF* bif) {
  static const char* const pos[4] = {"FL", "FR", "RL", "RR"};
  qdef q[] = {
      {"Brake.BooSignal", "", &bif->BooSignal},   {"Brake.DiaphTravel", "mm", &bif->DiaphTravel},
      {"Brake.Pedal", "", &bif->Pedal},           {"Brake.PedFrc", "N", &bif->PedFrc},
      {"Brake.PedTravel", "mm", &bif->PedTravel}, {"Brake.PistTravel", "mm", &bif->PistTravel},
      {"Brake.Park", "", &bif->Park},             {"Brake.pMC", "bar", &bif->pMC},
      {"Brake.pMC_in", "bar", &bif->pMC_in},      {"Brake.PuRetVolt", "V", &bif->PuRetVolt},
      {"Brake.T_env", "K", &bif->T_env},
  };
  int rc = addList(d, q, sizeof q / sizeof q[0]);
  if (rc < 0) return rc;
  if ((rc = cm_dictAdd(d, "Brake.PumpIsOn", "", CM_QINT, &bif->PumpIsOn)) < 0) return rc;
  if ((rc = cm_dictAdd(d, "Brake.Rel_SW", "", CM_QINT, &bif->Rel_SW)) < 0) return rc;
  char name[64];
  for (int w = 0; w < 4; w++) {
    struct { const char *pre, *suf, *unit; double* p; } e[] = {
        {"Brake.pWB_", "", "bar", &bif->pWB[w]},
        {"Brake.Trq_", "", "Nm", &bif->Trq_WB[w]},
        {"Brake.Trq_PB_", "", "Nm", &bif->Trq_PB[w]},
        {"Brake.Trq_", "_ext", "Nm", &bif->Trq_ext[w]},
        {"Brake.Trq_", "_tot", "Nm", &bif->Trq_tot[w]},
        {"Brake.Valve_In_", "", "", &bif->V[w]},
        {"Brake.Valve_Out_", "", "", &bif->V[4 + w]},
    };
    for (size_t k = 0; k < sizeof e / sizeof e[0]; k++) {
      snprintf(name, sizeof name, "%s%s%s", e[k].pre, pos[w], e[k].suf);
      if ((rc = cm_dictAdd(d, name, e[k].unit, CM_QDOUBLE, e[k].p)) < 0) return rc;
    }
  }
  for (int c = 0; c < 2; c++) {
    snprintf(name, sizeof name, "Brake.Valve_PV_%d", c);
    if ((rc = cm_dictAdd(d, name, "", CM_QDOUBLE, &bif->V[8 + c])) < 0) return rc;
    snprintf(name, sizeof name, "Brake.Valve_SV_%d", c);
    if ((rc = cm_dictAdd(d, name, "", CM_QDOUBLE, &bif->V[10 + c])) < 0) return rc;
  }
  if (b->kind == CMB_HYDESP && b->hyd) return addHyd(d, b->hyd);
  return CM_DICT_OK;
}
