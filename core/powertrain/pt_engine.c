/* pt_engine.c - engine torque "Mapping" (spec 8.3.1): DragFullLoad and linear2D; "Linear"
 * (8.3.2): PowerRatio x gas with the SpeedRange ramps */
#include "pt.h"

#include <math.h>
#include <string.h>

#define RPM2RADS (3.14159265358979323846 / 30.0)

double cm_ptEngineMap(const cmPtEngine* e, double om, double gas) {
  return cm_ptEngineMapHint(e, om, gas, NULL);
}

double cm_ptEngineMapHint(const cmPtEngine* e, double om, double gas, int hint[2]) {
  double n = om / RPM2RADS;
  double g = gas < 0.0 ? 0.0 : (gas > 1.0 ? 1.0 : gas);
  if (!(n == n)) return 0.0;  /* nan speed: no torque rather than nan */
  if (e->kind == CM_PT_ET_LINEAR) {
    /* 8.3.2: Trq = PowerRatio gas, "regulated down" outside SpeedRange by ramps (read as:
     * linear from 0 at standstill to full at rotv_min, and from full at rotv_max to 0 at
     * 1.1 rotv_max) */
    double t = e->powerRatio * g, f = 1.0;
    if (e->rangeMax > e->rangeMin && e->rangeMin >= 0.0) {
      double w = om < 0.0 ? -om : om;
      if (e->rangeMin > 0.0 && w < e->rangeMin) f = w / e->rangeMin;
      else if (w > e->rangeMax) f = 1.0 - (w - e->rangeMax) / (0.1 * e->rangeMax);
      if (f < 0.0) f = 0.0;
    }
    return t * f;
  }
  if (e->kind == CM_PT_ET_LINEAR2D) {
    if (e->map.nx < 1) return 0.0;
    return e->ampMap * cmu_mapSecEval(&e->map, n, g, NULL);
  }
  double td = 0.0, tf = 0.0;
  if (hint) {
    if (e->drag.n > 0) td = e->ampDrag * cmu_lut1EvalHint(&e->drag, n, &hint[0]);
    if (e->full.n > 0) tf = e->ampFull * cmu_lut1EvalHint(&e->full, n, &hint[1]);
  } else {
    if (e->drag.n > 0) td = e->ampDrag * cmu_lut1Eval(&e->drag, n, NULL);
    if (e->full.n > 0) tf = e->ampFull * cmu_lut1Eval(&e->full, n, NULL);
  }
  /* 8.3.1: x = TDrag (1 - gas^Exponent) + TFull gas^Exponent (pow(g, 1) is g exactly) */
  double w = g > 0.0 ? (e->exponent == 1.0 ? g : pow(g, e->exponent)) : 0.0;
  return td * (1.0 - w) + tf * w;
}

/* the drag line's zero crossings between its points; dir +1: - to +, -1: + to - */
static double crossing(const cmPtEngine* e, int dir, int last) {
  double found = 0.0;
  if (e->kind != CM_PT_ET_DRAGFULL || e->drag.n < 2) {
    /* linear2D: the gas 0 line sampled at the map's sections */
    if (e->kind != CM_PT_ET_LINEAR2D || e->map.nx < 2) return 0.0;
    for (int i = 0; i + 1 < e->map.nx; i++) {
      double x0 = e->map.x[i], x1 = e->map.x[i + 1];
      double y0 = cmu_mapSecEval(&e->map, x0, 0.0, NULL), y1 = cmu_mapSecEval(&e->map, x1, 0.0, NULL);
      if ((dir > 0 && y0 < 0.0 && y1 >= 0.0) || (dir < 0 && y0 > 0.0 && y1 <= 0.0)) {
        found = (x0 + (x1 - x0) * y0 / (y0 - y1)) * RPM2RADS;
        if (!last) return found;
      }
    }
    return found;
  }
  for (int i = 0; i + 1 < e->drag.n; i++) {
    double x0 = e->drag.x[i], x1 = e->drag.x[i + 1], y0 = e->drag.y[i], y1 = e->drag.y[i + 1];
    if ((dir > 0 && y0 < 0.0 && y1 >= 0.0) || (dir < 0 && y0 > 0.0 && y1 <= 0.0)) {
      found = (x0 + (x1 - x0) * y0 / (y0 - y1)) * RPM2RADS;
      if (!last) return found;
    }
  }
  return found;
}

double cm_ptEngineIdle(const cmPtEngine* e) { return crossing(e, -1, 1); }

double cm_ptEngineStallDefault(const cmPtEngine* e) { return crossing(e, +1, 0); }

void cm_ptEngineFree(cmPtEngine* e) {
  cmu_lut1Free(&e->drag);
  cmu_lut1Free(&e->full);
  cmu_mapSecFree(&e->map);
  memset(&e->drag, 0, sizeof e->drag);
  memset(&e->full, 0, sizeof e->full);
  memset(&e->map, 0, sizeof e->map);
}
