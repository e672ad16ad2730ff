/* pt_coupling.c - couplings of the differentials (spec 8.2.1, 8.2.4): the registry of kinds
 * and mountings, the Visco characteristic (EQ 31) and the TrqSensing locking ratio (EQ 35).
 * Stick/slip of TrqSensing and Locked is solved with the inertias in pt_generic.c. */
#include "pt.h"

#include <math.h>
#include <string.h>

static const struct { const char* name; int kind; } kKinds[] = {
    {"Visco", CM_PT_CPL_VISCO}, {"TrqSensing", CM_PT_CPL_TRQSENS}, {"Locked", CM_PT_CPL_LOCKED}};

static const char* const kMountAxle[] = {"left2right", "in2left", "in2right"};
static const char* const kMountCentre[] = {"front2rear", "in2front", "in2rear"};

int cm_ptCplKindOf(const char* name) {
  for (size_t i = 0; i < sizeof kKinds / sizeof kKinds[0]; i++)
    if (strcmp(name, kKinds[i].name) == 0) return kKinds[i].kind;
  return -1;
}

int cm_ptCplMountOf(const char* name, int centre) {
  const char* const* t = centre ? kMountCentre : kMountAxle;
  for (int i = 0; i < 3; i++)
    if (strcmp(name, t[i]) == 0) return i;
  return -1;
}

double cm_ptCplVisco(const cmPtCpl* c, double dw, double* slope) {
  return cm_ptCplViscoHint(c, dw, slope, NULL);
}

/* noinline: link-time optimization inlined it into cm_ptStep, where its code raised the
 * register pressure of every step, also of the cars that never call it (with the other
 * three of pt_clutch.c, pt_coupling.c, pt_gearbox.c: DM_DLC -44 Ir/step) */
__attribute__((noinline)) double cm_ptCplViscoHint(const cmPtCpl* c, double dw, double* slope,
                                                   int* hint) {
  /* EQ 31: T = f(dw). A table given for dw >= 0 only is read as odd: T(-dw) = -T(dw) */
  double s = 0.0, t = 0.0;
  if (c->trq.n >= 1) {
    if (c->trq.x[0] >= 0.0) {
      double a = fabs(dw);
      t = cmu_lut1Eval(&c->trq, a, hint);
      s = cmu_lut1Slope(&c->trq, a, hint);
      if (dw < 0.0) t = -t;
    } else {
      t = cmu_lut1Eval(&c->trq, dw, hint);
      s = cmu_lut1Slope(&c->trq, dw, hint);
    }
  }
  if (slope) *slope = s > 0.0 ? c->amp * s : 0.0;
  return c->amp * t;
}

/* noinline: link-time optimization inlined it into cm_ptStep, where its code raised the
 * register pressure of every step, also of the cars that never call it (with the other
 * three of pt_clutch.c, pt_coupling.c, pt_gearbox.c: DM_DLC -44 Ir/step) */
__attribute__((noinline)) double cm_ptCplLockRatio(const cmPtCpl* c, double tcage) {
  double tb = tcage >= 0.0 ? c->tbDriven : c->tbDragged;   /* 8.2.1: driven / dragged */
  if (!(tb >= 1.0)) tb = 1.0;
  return (tb - 1.0) / (tb + 1.0);                          /* EQ 35 */
}

void cm_ptCplFree(cmPtCpl* c) {
  cmu_lut1Free(&c->trq);
  memset(&c->trq, 0, sizeof c->trq);
}
