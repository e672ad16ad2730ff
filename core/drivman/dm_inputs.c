/* dm_inputs.c - DM.* quantities held for DVA only (kind Inputs), and the DrivMan family */
#include "drivman/dm_inputs.h"

#include <stdio.h>
#include <stdlib.h>

#include "drivman/drivman.h"

/* DrivMan.Init.* of the TestRun, in SI */
static const cmParam dmParams[] = {
    {"DrivMan.Init.SteerAng", 1, 0.0, -1e4, 1e4, "deg", 0.017453292519943295, "initial steering wheel angle"},
    {"DrivMan.Init.GearNo", 1, 0.0, -10, 20, "-", 1.0, "initial gear"},
};

static void* dmCreate(const double* prm, char* err, size_t nerr) {
  cmDmInputs* d = calloc(1, sizeof *d);
  if (!d) { snprintf(err, nerr, "out of memory"); return NULL; }
  d->steerAng = prm[0];
  d->gearNo = (int)prm[1];
  return d;
}

static int dmReg(void* self, cmDict* dict, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  cmDmInputs* d = self;
  struct { const char* n; const char* u; cmtQType t; void* p; } q[] = {
      {"DM.Gas", "", CM_QDOUBLE, &d->gas},           {"DM.Brake", "", CM_QDOUBLE, &d->brake},
      {"DM.BrakePark", "", CM_QDOUBLE, &d->brakePark}, {"DM.Clutch", "", CM_QDOUBLE, &d->clutch},
      {"DM.Steer.Ang", "rad", CM_QDOUBLE, &d->steerAng}, {"DM.Steer.Trq", "Nm", CM_QDOUBLE, &d->steerTrq},
      {"DM.v.Trgt", "m/s", CM_QDOUBLE, &d->vTrgt},    {"DM.GearNo", "", CM_QINT, &d->gearNo},
  };
  for (size_t i = 0; i < sizeof q / sizeof q[0]; i++)
    if (cm_dictAdd(dict, q[i].n, q[i].u, q[i].t, q[i].p) < 0) {
      snprintf(err, nerr, "cannot register %s", q[i].n);
      return -1;
    }
  return 0;
}

static int dmCalc(void* self, const cmStepCtx* ctx) {
  (void)self;
  (void)ctx;
  return 0;                   /* the values are what DVA wrote, or the initial ones */
}

const cmKind cm_kindDmInputs = {"Inputs", dmParams, 2, "DM.* held for DVA (no maneuvers yet)",
                                dmCreate, dmReg, NULL, dmCalc, free};
/* Maneuver: the real engine (drivman.c); Inputs stays for callers that only need DM.* */
static const cmKind* const dmKinds[] = {&cm_kindDrivMan, &cm_kindDmInputs, NULL};
const cmFamily cm_familyDrivMan = {"DrivMan", CM_SLOT_DRIVMAN, dmKinds};
