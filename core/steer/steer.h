/* steer.h - steering systems, spec chapter 7: the interface tSteerIF (7.4), the
 * steer-by-angle model "Classic" (7.2.2, EQ 26 and 29) and a steer-by-torque
 * model after EQ 27-28 (7.1.2), plus the Steer.* quantities of spec 12.4.
 *
 * Signs: the steering wheel angle sigma_H comes with the driver's sign; the rack
 * travel q follows the ratio: q = sigma_H / Rack2StWhl (EQ 29) or the table (the
 * corpus has tables of both signs). Frc is the force the suspension puts on the
 * rack along +q. TrqStatic = i (F_L + F_R) as Fig. 7.2 writes it: the torque
 * the suspension forces put on the steering wheel; a driver holds the wheel
 * still with -TrqStatic (see steer_torque.c, where that balance is exact).
 *
 * Ratio (spec 7.2.2, FORMATS.md): either the scalar Rack2StWhl [rad/m]
 * (StWhlAngle = Rack2StWhl * RackTranslation) or a table "steering wheel angle
 * [deg]  rack travel [m]" (the corpus form, e.g. "180.00 -0.04715"), piecewise
 * linear and extended linearly outside its rows.
 * i = iSteer2q = dq/dsigma_H [m/rad] = 1 / i_{q->sigma_H} of EQ 26. */
#ifndef CMSIM_STEER_H
#define CMSIM_STEER_H

#include <stddef.h>

#include "dict.h"
#include "util/table.h"

typedef enum cmtSteerBy {
  CMS_STEERBY_NONE = 0,
  CMS_STEERBY_ANGLE = 1,      /* Steer.SteerBy = 1 */
  CMS_STEERBY_TORQUE = 2      /* Steer.SteerBy = 2 */
} cmtSteerBy;

/* one side of the steering system (spec 7.4 struct tSteerIFLR) */
typedef struct cmSteerIFLR {
  double Frc;                 /* in: force from the suspension on the rack [N] */
  double Inert;               /* in: suspension mass seen at the rack [kg] */
  double q, qp, qpp;          /* out: tie rod (rack) travel [m], [m/s], [m/s^2] */
  double iSteer2q;            /* out: dq/dsigma_H [m/rad] */
} cmSteerIFLR;

/* spec 7.4 tSteerIF */
typedef struct cmSteerIF {
  int SteerBy;                /* cmtSteerBy, set by the model (int for the dictionary) */
  double Ang;                 /* steering wheel angle [rad]: in (angle) / out (torque) */
  double AngVel;              /* [rad/s] */
  double AngAcc;              /* [rad/s^2] */
  double Trq;                 /* in: driver torque on the steering wheel [Nm] (torque models) */
  double TrqStatic;           /* out: EQ in Fig. 7.2, T_H,S = i (F_L + F_R) [Nm] */
  cmSteerIFLR L, R;
} cmSteerIF;
typedef cmSteerIF tSteerIF;   /* the spec's name */

typedef enum cmtSteerKind {
  CMS_CLASSIC = 0,            /* steer by angle (Steering.Kind Classic / GenAngle) */
  CMS_TORQUE                  /* steer by torque, EQ 27-28 (Steering.Kind GenTorque) */
} cmtSteerKind;

/* build-time parameters */
typedef struct cmSteerPar {
  cmtSteerKind kind;
  double rack2stwhl;          /* scalar ratio [rad/m]; used when nmap == 0 */
  const double* mapAng;       /* table: steering wheel angle [deg], increasing (nmap) */
  const double* mapQ;         /* table: rack travel [m] (nmap) */
  int nmap;                   /* 0 = scalar ratio, else >= 2 rows */
  /* torque model (corpus GenTorque keys; see docs/MODELS.md) */
  double wheelI;              /* Steering.Wheel.I: steering wheel inertia [kg m^2] */
  double wheelD;              /* Steering.Wheel.d: steering wheel damping [Nm s/rad] */
  double rackMass;            /* Steering.Rack.mass [kg] */
  double rackD;               /* Steering.Rack.d: rack damping [N s/m] */
  double rackTravel;          /* Steering.Rack.travel: |q| limit [m]; <= 0 none */
  double amplify;             /* Steering.Amplify: driver torque factor (assist) [-] */
} cmSteerPar;

typedef struct cmSteer {
  cmtSteerKind kind;
  double rack2stwhl;          /* scalar ratio [rad/m] (0 with a table) */
  cmuLut1 map;                /* rack travel [m] over angle [deg]; n == 0 for the scalar */
  double wheelI, wheelD, rackMass, rackD, rackTravel, amplify;
  double angLo, angHi;        /* steering wheel angle range of the rack travel [rad] */
  int hint;                   /* table interval cache (any value works) */
} cmSteer;

/* fill p with the defaults: Classic, Rack2StWhl 100 rad/m (the spec example),
 * no table, Amplify 1, no travel limit, other torque parameters 0 */
void cm_steerParDefaults(cmSteerPar* p);
/* build; returns 0 or -1 with a reason in msg (zero or non-finite ratio, table
 * not increasing, torque model with a ratio that is flat somewhere or with no
 * mass at all). On failure *s is empty (safe to free). */
int cm_steerInit(cmSteer* s, const cmSteerPar* p, char* msg, size_t nmsg);
void cm_steerFree(cmSteer* s);

/* rack travel q(sigma_H) [m] for the angle [rad] (EQ 29 / the table); i receives
 * dq/dsigma_H [m/rad] (may be NULL) */
double cm_steerRack(cmSteer* s, double ang, double* i);

/* zero interface */
void cm_steerIFInit(cmSteerIF* sif);

/* one step. Classic: Ang, AngVel, AngAcc in; q, qp, qpp, iSteer2q, TrqStatic out
 * (dt unused). Torque: Trq, Frc, Inert in, the angle state integrated over dt.
 * Returns 0, or -1 for a non-finite input (outputs unchanged). */
int cm_steerEval(cmSteer* s, cmSteerIF* sif, double dt);
int cm_steerClassicEval(cmSteer* s, cmSteerIF* sif);
int cm_steerTorqueEval(cmSteer* s, cmSteerIF* sif, double dt);

/* the Steer.* quantities of spec 12.4 pointing into sif; CM_DICT_OK or the
 * first cm_dictAdd error */
int cm_steerAddQuants(cmDict* d, cmSteerIF* sif);

#endif
