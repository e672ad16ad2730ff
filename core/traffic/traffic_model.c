/* traffic_model.c - obstacles moving along the road during a run */
#include "traffic/traffic_model.h"

#include <stdio.h>
#include <stdlib.h>

static void trafficFree(void* self) {
  cmTraffic* t = self;
  if (!t) return;
  Obsts_ObstVecDelete(t->vec);
  Obsts_Delete(t->os);
  free(t);
}

cmTraffic* cm_trafficNew(tObsts* os, const cmRoad* road, char* err, size_t nerr) {
  cmTraffic* t = calloc(1, sizeof *t);
  if (!t) { Obsts_Delete(os); snprintf(err, nerr, "out of memory"); return NULL; }
  t->os = os;
  t->road = road;
  int n = Obsts_EndOfInput(os, road);
  if (n < 0 || Obsts_ObstVecNew(os, &t->vec) < 0) {
    snprintf(err, nerr, "%s", n == -2 ? "traffic obstacles need a road (Road.Definition)"
                                      : "the obstacles cannot be set up");
    trafficFree(t);
    return NULL;
  }
  t->n = n;
  return t;
}

static int trafficReg(void* self, cmDict* d, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  cmTraffic* t = self;
  for (int i = 0; i < t->n; i++) {
    tObstVec* v = &t->vec[i];
    struct { const char* n; const char* u; double* p; } q[] = {
        {"sRoad", "m", &v->sRoad},     {"tRoad", "m", &v->yRoad},   {"LongVel", "m/s", &v->LongVel},
        {"LongAcc", "m/s^2", &v->LongAcc}, {"tx", "m", &v->Pos[0]}, {"ty", "m", &v->Pos[1]},
        {"tz", "m", &v->Pos[2]},       {"rz", "rad", &v->Rot[2]},   {"vx", "m/s", &v->Vel[0]},
        {"vy", "m/s", &v->Vel[1]},
    };
    char name[64];
    for (size_t k = 0; k < sizeof q / sizeof q[0]; k++) {
      snprintf(name, sizeof name, "Traffic.%d.%s", i, q[k].n);
      if (cm_dictAdd(d, name, q[k].u, CM_QDOUBLE, q[k].p) < 0) {
        snprintf(err, nerr, "cannot register %s", name);
        return -1;
      }
    }
    snprintf(name, sizeof name, "Traffic.%d.isActive", i);
    if (cm_dictAdd(d, name, "", CM_QUCHAR, &v->isActive) < 0) {
      snprintf(err, nerr, "cannot register %s", name);
      return -1;
    }
  }
  return 0;
}

/* the obstacles at the end of this cycle, when the car will be there too */
static int trafficCalc(void* self, const cmStepCtx* ctx) {
  cmTraffic* t = self;
  if (Obsts_Calc(t->os, t->road, ctx->t + ctx->dt, -1.0) < 0 || Obsts_GetObstsAbs(t->os, t->vec) < 0) {
    snprintf(ctx->err, ctx->nerr, "the traffic obstacles cannot be calculated");
    return -1;
  }
  return 0;
}

static int trafficStart(void* self, char* err, size_t nerr) {
  cmTraffic* t = self;
  if (Obsts_Calc(t->os, t->road, 0.0, -1.0) < 0 || Obsts_GetObstsAbs(t->os, t->vec) < 0) {
    snprintf(err, nerr, "the traffic obstacles cannot be calculated at t = 0");
    return -1;
  }
  return 0;
}

static void* trafficCreate(const double* prm, char* err, size_t nerr) {
  (void)prm;
  snprintf(err, nerr, "traffic is built from the TestRun (parser/read_traffic.c)");
  return NULL;
}

const cmKind cm_kindTraffic = {"Obstacles", NULL, 0, "traffic obstacles (Appendix B)",
                               trafficCreate, trafficReg, trafficStart, trafficCalc, trafficFree};
static const cmKind* const trafficKinds[] = {&cm_kindTraffic, NULL};
const cmFamily cm_familyTraffic = {"Traffic", CM_SLOT_IO_IN, trafficKinds};
