/* vhcl_car.h - the car as a model of the run: the equations of motion (vhcl_eom.h)
 * with its parts - kinematics & compliance, force elements, MF 5.2 tires,
 * aerodynamics, steering - and the interim brake, wired through the hooks, and
 * the Car.* / Vhcl.* quantities of spec 12.2.
 *
 * The parser builds a cmCar from the vehicle and TestRun files (parser/build_car.c);
 * the run context owns it as a model instance of family "Vehicle". */
#ifndef CMSIM_VHCL_CAR_H
#define CMSIM_VHCL_CAR_H

#include "aero/aero.h"
#include "brake/brake.h"
#include "model.h"
#include "powertrain/pt.h"
#include "road/road.h"
#include "steer/steer.h"
#include "susp/forces.h"
#include "tire/tire_set.h"
#include "vehicle/vhcl_eom.h"

typedef struct cmCar {
  cmVhcl v;                          /* equations of motion, parameters, state */
  cmKcChain kc[4];                   /* FL FR RL RR */
  int kcDer[4];                      /* v.o.kc[k] holds the constant derivatives (hookKin) */
  cmSpring* spring[2];               /* front, rear (NULL: none) */
  cmDamper* damper[2];
  cmBuffer* buffer[2];
  cmStabi* stabi[2];
  cmTireSet tires;                   /* the four wheels' tires */
  int hasAero;
  cmAero aero;
  cmAeroOut aout;
  double rho;                        /* air density [kg/m^3] */
  int hasSteer;
  cmSteer steer;
  cmSteerIF sif;
  double q1prev[2];                  /* rack travel history for its rates */
  /* compliance (spec 5.4): the wheel-centre loads of the last evaluation, in Fr1 */
  int hasCompliance;                 /* any wheel has compliance models */
  cmKcLoad kcLoad[4];
  /* the road under the tires (NULL: flat ground, mu 1) */
  cmRoad* road;
  int roadHint[4];
  /* powertrain (chapter 8): integrates the wheel spin when present */
  int hasPt;
  cmPt pt;
  int initGear;
  /* brake system (chapter 9) through tBrakeIF */
  int hasBrake;
  cmBrake brake;
  tBrakeIF brakeIF;
  double trqB[4];                    /* its torques, the powertrain's input */
  double v0;                         /* initial speed [m/s] */
  int staticIter, settleSteps;       /* start: Newton iterations and damped steps taken */
  /* inputs from DrivMan (bound at build; see dm_inputs.h) */
  const double* dmSteerAng;
  const double* dmBrake;
  const double* dmBrakePark;
  const double* dmGas;
  const double* dmClutch;
  const int* dmGear;
  const int* dmIgnition;             /* Kl15 (1 on), Kl50 (1 cranking), autoStart (0: the */
  const int* dmStarter;              /* engine is off at t = 0 and the maneuver starts it); */
  const int* dmAutoStart;            /* NULL: ignition on, starter off, engine running */
  /* quantities: side by side without other fields between them, so that the run's NaN check
   * reads them as one long run (sim.c) */
  double tx, ty, tz, vx, vy, vz, vabs, ax, ay, az, yawrate, rollvel, pitchvel;
  double roll, pitch, yaw, distance, sideslip;
  double Fx[4], Fy[4], slip[4], alpha[4], wspd[4], wrot[4], camber[4], toe[4];
  double springF[4], springL[4], dampF[4], dampV[4], bufF[4], stabiF[4];
  double mu[4];                      /* Car.muRoad<pos> (hookSurface) */
  /* carrier quantities of 12.x (Car.C<pos>.*): pose in Fr1 (tx ty tz rx ry rz), its parts by
   * kinematics and by compliance, generalized inertia of the compression (the wheel centre
   * and contact point in Fr0, the generalized force and Car.Fz<pos> are v.o's wc0, P0, Qsusp
   * and fz: carReg) */
  double cpose[4][6], ckin[4][6], ccom[4][6], genInert0[4];
  double dampL[4], bufL[4], stabiL[4], incl[4], trqAlign[4], trqSpin[4], vxP[4], vyP[4];
  double wRadius[4], yawAcc;
  double steerAng, rack;
  double aeroF[3];
  double sRoad, tRoad;               /* road coordinates of the Fr1 origin */
  int sHint;
} cmCar;

/* declare the car's state for snapshots (Appendix D): body pose and speeds, suspension,
 * wheel spin, tire deformations, powertrain; 0 or -1 */
struct cmSim;
int cm_carAddStates(cmCar* c, struct cmSim* s);

/* hooks for cm_vhcl*: fill c->v.h (the car is its own user data) */
void cm_carBindHooks(cmCar* c);
/* recompute the Car.* quantities from the current state and evaluation (the trailer's
 * start moves the car: coupled settling, vhcl_eom.h) */
void cm_carUpdateOutputs(cmCar* c);
void cm_carFree(cmCar* c);

/* the model kind of family "Vehicle": instances come prebuilt (cm_simAddInstance) */
extern const cmKind cm_kindCar;
extern const cmFamily cm_familyVehicle;

#endif
