/* pt_gearbox.c - gearbox "Manual" (spec 8.5.1): ratios per gear; "Automatic": the gear from
 * up / down shift speeds over gas */
#include "pt.h"

int cm_ptGearValid(const cmPtGearBox* g, int gear) {
  if (gear == 0) return 1;
  if (gear > 0) return gear <= g->nFwd;
  return -gear <= g->nBwd;
}

double cm_ptGearRatio(const cmPtGearBox* g, int gear) {
  if (gear == 0 || !cm_ptGearValid(g, gear)) return 0.0;
  return gear > 0 ? g->iFwd[gear - 1] : g->iBwd[-gear - 1];
}

/* piecewise linear over the gear's gas points, held outside */
static double overGas(const cmPtGearBox* g, int k, const double* y, double x) {
  const double* gx = g->gas[k];
  int n = g->nGas[k];
  if (n < 1) return 0.0;
  if (x <= gx[0]) return y[0];
  for (int i = 0; i + 1 < n; i++)
    if (x <= gx[i + 1]) return y[i] + (y[i + 1] - y[i]) * (x - gx[i]) / (gx[i + 1] - gx[i]);
  return y[n - 1];
}

/* noinline: link-time optimization inlined it into cm_ptStep, where its code raised the
 * register pressure of every step, also of the cars that never call it (with the other
 * three of pt_clutch.c, pt_coupling.c, pt_gearbox.c: DM_DLC -44 Ir/step) */
__attribute__((noinline)) int cm_ptGearAuto(const cmPtGearBox* g, int sel, int cur, double ref,
                                            double gas, int mayShift) {
  if (sel == 0) return 0;
  if (sel < 0) return g->nBwd > 0 ? -1 : 0;
  if (cur <= 0 || cur > g->nFwd) return 1;          /* D engaged: first gear */
  if (!mayShift) return cur;
  double x = gas < 0.0 ? 0.0 : (gas > 1.0 ? 1.0 : gas);
  int k = cur - 1;
  double up = overGas(g, k, g->nUp[k], x), dn = overGas(g, k, g->nDn[k], x);
  if (ref > up && cur < g->nFwd) return cur + 1;
  if (ref < dn && cur > 1) return cur - 1;
  return cur;
}
