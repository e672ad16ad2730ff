/* pt_gearbox.c - gearbox "Manual" (spec 8.5.1): ratios per gear */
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
