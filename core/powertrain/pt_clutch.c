/* pt_clutch.c - clutch "Manual" (spec 8.4.1): the pedal weighting of EQ 38-39 (the torque
 * itself, EQ 37, 41-46, is solved together with the inertias in pt_generic.c); clutch
 * "Converter" (8.4.2): the torques of EQ 47-48. */
#include "pt.h"

#include <math.h>
#include <string.h>

/* noinline: link-time optimization inlined it into cm_ptStep, where its code raised the
 * register pressure of every step, also of the cars that never call it (with the other
 * three of pt_clutch.c, pt_coupling.c, pt_gearbox.c: DM_DLC -44 Ir/step) */
__attribute__((noinline)) double cm_ptClutchLambda(const cmPtClutch* c, double pedal) {
  /* EQ 38: normalized within ConnectPos .. DisconnectPos, clamped to [0, 1] */
  double span = c->disPos - c->conPos;
  if (!(pedal == pedal)) return 1.0;
  if (span <= 0.0) return pedal >= c->disPos ? 1.0 : 0.0;
  double x = (pedal - c->conPos) / span;
  return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);   /* EQ 39 */
}

double cm_ptConverter(const cmPtClutch* c, double win, double wout, double* tout) {
  return cm_ptConverterHint(c, win, wout, tout, NULL);
}

double cm_ptConverterHint(const cmPtClutch* c, double win, double wout, double* tout, int hint[2]) {
  int* hk = hint ? &hint[0] : NULL;
  *tout = 0.0;
  if (!(fabs(win) > 1e-3) && !(fabs(wout) > 1e-3)) return 0.0;
  if (fabs(wout) <= fabs(win)) {
    /* EQ 47-48: pump torque from the engine, the turbine gets mue times it */
    double s = wout / win;
    double tin = c->adjust * cmu_lut1Eval(&c->kE, s, hk) * win * fabs(win);
    *tout = cmu_lut1Eval(&c->mue, s, hint ? &hint[1] : NULL) * tin;
    return tin;
  }
  /* overrun (s > 1, read as the converter driven backwards): the turbine pumps with
   * k_E(1 / s) w_out^2 and the torque passes without multiplication */
  double s = win / wout;
  double t = c->adjust * cmu_lut1Eval(&c->kE, s, hk) * wout * fabs(wout);
  *tout = -t;
  return -t;
}

void cm_ptClutchFree(cmPtClutch* c) {
  cmu_lut1Free(&c->kE);
  cmu_lut1Free(&c->mue);
  memset(&c->kE, 0, sizeof c->kE);
  memset(&c->mue, 0, sizeof c->mue);
}
