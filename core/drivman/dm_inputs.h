/* dm_inputs.h - the driver's outputs that the car reads (spec 12.1.1 DM.*).
 *
 * cmDmInputs is the output block of the maneuver engine (drivman.h, kind Maneuver).
 * The kind Inputs only holds them at the TestRun's initial values for DVA writes at the
 * DM access point. Family "DrivMan" (kinds Maneuver, Inputs), slot DRIVMAN. */
#ifndef CMSIM_DM_INPUTS_H
#define CMSIM_DM_INPUTS_H

#include "model.h"

typedef struct cmDmInputs {
  double gas, brake, brakePark, clutch;   /* DM.Gas, DM.Brake, DM.BrakePark, DM.Clutch [0..1] */
  double steerAng, steerTrq;              /* DM.Steer.Ang [rad], DM.Steer.Trq [Nm] */
  double vTrgt;                           /* DM.v.Trgt [m/s] */
  int gearNo;                             /* DM.GearNo */
} cmDmInputs;

extern const cmKind cm_kindDmInputs;
extern const cmFamily cm_familyDrivMan;

#endif
