/* traffic_model.h - the traffic obstacles (Appendix B) as a model of the run: family
 * "Traffic", calculated at IO_In so that everything after it sees the obstacles of the
 * current time. Quantities per obstacle i: Traffic.<i>.sRoad, .tRoad, .LongVel, .LongAcc,
 * .tx, .ty, .tz, .rz, .vx, .vy, .isActive. */
#ifndef CMSIM_TRAFFIC_MODEL_H
#define CMSIM_TRAFFIC_MODEL_H

#include "model.h"
#include "road/road.h"
#include "traffic/obstacles.h"

typedef struct cmTraffic {
  tObsts* os;                 /* owned */
  tObstVec* vec;              /* owned (n) */
  int n;
  const cmRoad* road;         /* borrowed: the car owns the road */
} cmTraffic;

/* take over os (EndOfInput done here against road); NULL with a message on error */
cmTraffic* cm_trafficNew(tObsts* os, const cmRoad* road, char* err, size_t nerr);

extern const cmKind cm_kindTraffic;
extern const cmFamily cm_familyTraffic;

#endif
