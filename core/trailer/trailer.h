/* trailer.h - the trailer (spec chapter 11): a body on one or two axles (2 or 4 wheels)
 * with Sleeve / Crank / SemiTrailingArm kinematics (11.5), linear springs, dampers and
 * stabilizers (11.4), the car's tire models, aerodynamics (11.8), the hitch (11.6) and
 * the overrun brake (11.7); its Tr.* quantities (11.9, 12.6).
 *
 * The equations of motion are the car's (vehicle/vhcl_eom.h, Kane's method) with
 * nwheel = 2 or 4 and the hitch force as the external point force. The hitch is a
 * spring-damper between the car's hitch point and the trailer's coupling point; the
 * trailer model (slot CM_SLOT_TRAILER, after the car) computes it from both states,
 * applies it to the trailer in this step and, equal and opposite, to the car in the
 * car's next step (explicit staggered coupling). docs/MODELS.md "Trailer" has the
 * rules (stiffness from the masses and the step, static preload of the springs). */
#ifndef CMSIM_TRAILER_H
#define CMSIM_TRAILER_H

#include <stddef.h>

#include "aero/aero.h"
#include "model.h"
#include "susp/kc.h"
#include "tire/tire_mf52.h"
#include "tire/tire_rt.h"
#include "vehicle/vhcl_car.h"
#include "vehicle/vhcl_eom.h"

/* ------------------------------------------------------------ kinematics 11.5 */

typedef enum cmtTrSusp { CM_TRSUSP_SLEEVE = 0, CM_TRSUSP_CRANK, CM_TRSUSP_STA } cmtTrSusp;

/* one wheel: a straight vertical guide (Sleeve) or a rotation about a fixed axis
 * (Crank: the y axis through the crank pivot; SemiTrailingArm: the axis through
 * AxlePos.1 and .2). The coordinate q0 is theta * rho with rho = d tz / d theta at
 * the design position, so that q0 is the wheel's vertical travel for small motions. */
typedef struct cmTrKin {
  int kind;
  double e[3];                /* unit rotation axis, Fr1 */
  double d[3];                /* wheel centre minus a point of the axis (design) */
  double rho;                 /* d tz / d theta at theta = 0 [m/rad], > 0 */
  double rd[3];               /* design rotation: rx = camber, rz = toe (Z-X-Y) */
  double Ad[3][3];            /* its matrix */
  /* a crank about the y axis without design camber and toe (e = (0, +-1, 0), Ad = I, the
   * usual trailer axle): cm_trKinEval takes the Rodrigues formulas with the zero terms
   * left out, the same values (up to the sign of a zero); om1 = e[1] / rho */
  int yCrank;
  double om1;
} cmTrKin;

/* the wheel centre wc (FrD), the axis points p1, p2 (Crank, STA), the design angles
 * rx, rz [rad]; 0 or -1 with a message (axis through the wheel centre, vertical, ...) */
int cm_trKinInit(cmTrKin* k, int kind, const double wc[3], const double p1[3], const double p2[3],
                 double rx, double rz, char* err, size_t nerr);
/* pose relative to the design position and its derivatives; l[] = -tz for all elements */
void cm_trKinEval(const cmTrKin* k, double q0, cmKcOut* out);
/* parts of a yCrank's cm_trKinEval: the fields that depend on q0 (t, r[1], dt[0][0],
 * dt[0][2]) and those that do not (r[0], r[2], dt[0][1], dr[0], dt[1], dr[1], dl[1]);
 * cm_trKinEval is both and the lengths l[] = -tz, dl[0][] = -dtz/dq0 */
void cm_trKinEvalY(const cmTrKin* k, double q0, cmKcOut* out);
void cm_trKinConstY(const cmTrKin* k, cmKcOut* out);
/* cm_trKinEvalY of the n = 2 or 4 y-cranks k[0..n-1] at q0[0..n-1] into out[0..n-1], two
 * wheels in the lanes of one vector: the same bits (trailer_kin.c). Their constants in
 * lanes, from cm_trKinLanesInit. */
typedef struct cmTrKinLanes {
  int n;
  double rho[4], e1[4], d0[4], d1[4], d2[4];
} cmTrKinLanes;
void cm_trKinLanesInit(cmTrKinLanes* L, const cmTrKin* k, int n);
void cm_trKinEvalYN(const cmTrKinLanes* L, const cmTrKin* k, const double q0[4], cmKcOut out[]);

/* ------------------------------------------------------------------ hitch 11.6 */

typedef enum cmtHitch { CM_HITCH_BALL = 0, CM_HITCH_BALLDAMP, CM_HITCH_BALLFRIC, CM_HITCH_TRAPEZ } cmtHitch;

#define CM_HITCH_RBALL 0.025  /* BallFric: friction radius, the 50 mm coupling ball [m] */

typedef struct cmHitchPrm {
  int kind;
  double c, k;                /* spring [N/m], damper [Ns/m] */
  double dampKonst;           /* BallDamp: [Nm s/rad] */
  double myH, myG, fNorm, adjust; /* BallFric: friction on the ball head */
  double Izz;                 /* BallFric: trailer yaw inertia about the hitch [kg m^2] */
  double IzzCar;              /* BallFric: the car body's yaw inertia [kg m^2] */
  double ab, b1, b2;          /* Trapez: length, car-side and trailer-side widths [m] */
} cmHitchPrm;

/* the default stiffness and damping (docs/MODELS.md "Trailer, hitch"):
 * m_eff = min(mCar, mTrailer) / 10, c = m_eff (0.2 / dt)^2, k = 2 * 0.7 * sqrt(c m_eff) */
void cm_hitchDefaults(double mCar, double mTrailer, double dt, double* c, double* k);

/* the force and torque of the car on the trailer (Fr0) from the relative position dp =
 * p_car - p_trailer and velocity dv (Fr0) and the relative angular velocity dw = w_trailer
 * - w_car (Fr0): Ball no torque, BallDamp T = -DampKonst dw, BallFric a stick/slip
 * friction torque about the vertical (docs/MODELS.md); *stick (BallFric) is set to 1
 * while the friction holds */
void cm_hitchForce(const cmHitchPrm* h, const double dp[3], const double dv[3], const double dw[3],
                   double dt, double F[3], double T[3], int* stick);

/* ------------------------------------------------------------------ brake 11.7 */

typedef enum cmtTrBrake { CM_TRBRAKE_NONE = 0, CM_TRBRAKE_OVERRUN, CM_TRBRAKE_OVERRUN1 } cmtTrBrake;

typedef struct cmTrBrakePrm {
  int kind;
  double ratio, fmin, delay;
  double myH, myG, adjust;    /* Overrun1: friction of the brake pads */
} cmTrBrakePrm;

/* EQ of 11.7: target = ratio (F_push - Fmin) for F_push > Fmin else 0, first order
 * delay with time constant delay, stepped exactly: fb += (target - fb) alpha with
 * alpha = cm_trBrakeAlpha(b, dt) = 1 - exp(-dt / delay) (1 without a delay); returns the
 * new brake force [N] */
double cm_trBrakeAlpha(const cmTrBrakePrm* b, double dt);
double cm_trBrakeStep(const cmTrBrakePrm* b, double fb, double fpush, double alpha);
/* the brake torque on one of nw wheels of radius R0 spinning at om for the total force fb */
double cm_trBrakeTorque(const cmTrBrakePrm* b, double fb, int nw, double R0, double om);

/* --------------------------------------------------------------------- model */

typedef struct cmTrailer {
  cmVhcl v;                          /* equations of motion (nwheel 2 or 4) */
  cmTrKin kin[4];
  cmTrKinLanes kinL;                 /* hookKinY: the y-cranks' constants in lanes */
  int nAxle;
  /* compliance 11.5.9 (Susp.ElastoActive): ty, rx, rz = el[k][0..2] . (F, T) of the wheel
   * load in the carrier frame Fr2, taken from the previous step */
  int elasto;
  double el[4][3][6];
  double wload[4][6];
  double c[2], cAmp[2];              /* springs per axle [N/m] */
  double kPush[2], kPull[2], kAmp[2];/* dampers [Ns/m] */
  double cSt[2], cStAmp[2];          /* stabilizers [N/m] */
  double F0[4];                      /* spring preload: static load at design [N] */
  double sc[2][4];                   /* per axle cAmp c, -kAmp kPush, -kAmp kPull, cStAmp cSt
                                      * (cm_trailerBindHooks, for hookSuspY) */
  cmTireSet tires;                   /* the wheels' tires */
  int hasAero;
  cmAero aero;
  cmAeroOut aout;
  double rho;
  cmHitchPrm hitch;
  double hitchPos[3];                /* coupling point, trailer Fr1 [m] */
  double carHitch[3];                /* the car's hitch point, car Fr1 [m] */
  cmTrBrakePrm brk;
  double bucklingMax;                /* [rad], <= 0: no limit */
  int nLoad;                         /* TrailerLoad.N (Tr.Load.N.*, N = 0..2) */
  int stick;                         /* BallFric: the friction holds */
  double brkDt, brkAlpha;            /* the brake's delay factor for the step brkDt */
  int staticIter, settleSteps;       /* start: Newton iterations of the pair (-1: failed,
                                      * settled by damped steps alone) and damped steps */
  cmCar* car;                        /* the towing car (not owned) */
  int roadHint[4];
  double tRoad;                      /* the t road coordinate (not a quantity) */
  int sHint;
  /* quantities, side by side: the run's NaN check reads adjacent doubles as one array and
   * checks a double outside a run of 8 and more by itself, at several times the cost of a
   * copy into the run (docs/MODELS.md "Trailer, Cost per step"). So the values of the EOM
   * that lie scattered in its storage are copied here after the step (a1, kc, wc0, P0,
   * tout, fz, Faero, Maero; extF, extT and Tbrake where they are set); Tr.tx, ty, tz are
   * fr1t, Tr.Roll, Pitch, Yaw fr1r */
  double loadMass[3], loadPos[3][3];
  double active;
  double vx, vy, vz, yawrate, sideslip;
  double fr1t[3], fr1v[3];
  double hitchF1[3], hitchT1[3], hitchT[3], hitchV[3];
  double carHitchF0[3], carHitchT0[3], carHitchT[3], carHitchV[3];
  double dyaw, dyawrate;              /* Tr.dr_z_0 buckling angle, its rate */
  double fbrake, fpush;               /* Tr.Brake.Frc (total), hitch push force [N] */
  double sRoad;
  double comT[3], comV[3], comV1[3], comA[3], comA1[3], fr1a[3], fr1r[3];
  double aeroTau, aeroTau2, aeroVres[3];
  double sideslip2, sideslipVel, alHori, atHori, simPhase;
  double zero3[3];                   /* Tr.Virtual.*: no virtual forces act in cmsim */
  double dist;                        /* |dp|: hitch relative travel [m] */
  double a1[3];                       /* Tr.ax, ay, az: v.o.a1 */
  double hitchF0[3], hitchTq0[3];     /* Tr.Hitch.Frc2Tr, Trq2Tr: v.in.extF, extT */
  double aeroF[3], aeroM[3];          /* Tr.Aero.Frc_1, Trq_1: v.o.Faero, Maero */
  /* per wheel (0..2 nAxle - 1): Tr.WheelSpd_*, Tr.W*.rot, Tr.v*, Tr.TrqBrake* (v.in.Tbrake),
   * Tr.Fx, Fy (v.o.tout F), Tr.Fz (v.o.fz), Tr.LongSlip (tout slip), Tr.C*.tx..rz (v.o.kc t,
   * r), Tr.C*.C.t_0 (v.o.wc0), Tr.C*.P.t_0 (v.o.P0) */
  struct { double spd, rot, v, tb, F[2], fz, slip, tr[6], wc[3], P[3]; } w[4];
} cmTrailer;

void cm_trailerBindHooks(cmTrailer* t);
/* declare the trailer's state for snapshots (Appendix D, TrStartCond.*); 0 or -1 */
struct cmSim;
int cm_trailerAddStates(cmTrailer* t, struct cmSim* s);
void cm_trailerFree(cmTrailer* t);
/* place the trailer behind the car (coupling point on the car's hitch point, same heading)
 * and settle car and trailer together to their static equilibrium; 0 or -1 */
int cm_trailerCouple(cmTrailer* t, int maxsteps, char* err, size_t nerr);
/* one step of the coupled pair after the car's step: hitch force, brake, trailer step;
 * 0 or -1 with a message (buckling angle beyond BucklingAngle_max, EOM failure) */
int cm_trailerStep(cmTrailer* t, double dt, char* err, size_t nerr);

extern const cmKind cm_kindTrailer;
extern const cmFamily cm_familyTrailer;

#endif
