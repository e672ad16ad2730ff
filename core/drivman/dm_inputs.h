/* dm_inputs.h - the driver's outputs that the car reads (spec 12.1.1 DM.*).
 *
 * cmDmInputs is the output block of the maneuver engine (drivman.h, kind Maneuver).
 * The kind Inputs only holds them at the TestRun's initial values for DVA writes at the
 * DM access point. Family "DrivMan" (kinds Maneuver, Inputs), slot DRIVMAN. */
#ifndef CMSIM_DM_INPUTS_H
#define CMSIM_DM_INPUTS_H

#include "model.h"

typedef struct cmDmInputs {
  /* the doubles first, side by side (the run's NaN check reads them as one run, sim.c) */
  double gas, brake, brakePark, clutch;   /* DM.Gas, DM.Brake, DM.BrakePark, DM.Clutch [0..1] */
  double steerAng, steerTrq;              /* DM.Steer.Ang [rad], DM.Steer.Trq [Nm] */
  double vTrgt;                           /* DM.v.Trgt [m/s] */
  /* the rest of 12.1.1 (DrivMan writes them; the car reads only the ones above) */
  double steerAngVel, steerAngAcc;        /* DM.Steer.AngVel [rad/s], DM.Steer.AngAcc [rad/s^2] */
  double axTrgt, vdeltaTrgt;              /* DM.ax.Trgt [m/s^2], DM.vdelta.Trgt [m/s] */
  double laneOffset;                      /* DM.LaneOffset [m] of the steering Driver, left > 0 */
  double brakeLever;                      /* DM.BrakeLever (motorcycles; 0 here) */
  double lapTime;                         /* DM.Lap.Time [s]: time of the running lap */
  int gearNo;                             /* DM.GearNo */
  int gearNoTrgt;                         /* DM.GearNo.Trgt: the gear asked for */
  int shifting;                           /* DM.Shifting: 1 during a gear shift of the driver */
  int selectorCtrl;                       /* DM.SelectorCtrl (automatic selector: -1 R, 0 N, 1 D) */
  int steerBy;                            /* DM.SteerBy: 0 angle, 1 torque */
  int lapNo;                              /* DM.Lap.No: laps completed (racing mode) */
  /* Kl15 / Kl50 commands (A.4), for the powertrain's engine start logic (docs/MODELS.md):
   * ignition 1 on; starter = DM.StarterCtrl 1 cranking; autoStart 0 after "Kl50=0" in the
   * first maneuver (the user starts the engine); vhclOp the VhclOp=<state> command */
  int ignition, starter, autoStart, vhclOp;
} cmDmInputs;

/* VhclOp=<state> (the vehicle operator's state; FORMATS.md b.4) */
enum { CM_DM_OP_ABSENT = 0, CM_DM_OP_POWEROFF, CM_DM_OP_POWERACC, CM_DM_OP_POWERON,
       CM_DM_OP_DRIVE };

extern const cmKind cm_kindDmInputs;
extern const cmFamily cm_familyDrivMan;

#endif
