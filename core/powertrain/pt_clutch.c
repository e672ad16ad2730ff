/* pt_clutch.c - clutch "Manual" (spec 8.4.1): the pedal weighting of EQ 38-39.
 * The torque itself (EQ 37, 41-46) is solved together with the inertias in pt_generic.c. */
#include "pt.h"

double cm_ptClutchLambda(const cmPtClutch* c, double pedal) {
  /* EQ 38: normalized within ConnectPos .. DisconnectPos, clamped to [0, 1] */
  double span = c->disPos - c->conPos;
  if (!(pedal == pedal)) return 1.0;
  if (span <= 0.0) return pedal >= c->disPos ? 1.0 : 0.0;
  double x = (pedal - c->conPos) / span;
  return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);   /* EQ 39 */
}
