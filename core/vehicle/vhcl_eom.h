/* vhcl_eom.h - the car's equations of motion (spec 5.1, Fig. 5.8: M qdd = Q + Q*).
 *
 * Bodies: the vehicle body (with trim and test-run loads merged in) and four wheel
 * carriers, each carrying its wheel's mass. Generalized speeds u (10): the
 * velocity v and angular velocity w of Fr1 (components in Fr1) and the four wheel
 * compression rates qd0. The steering coordinate q1 is prescribed (steer by angle);
 * wheel spin is one more coordinate per wheel, integrated here until the
 * powertrain takes it over (tire, drive and brake torques in, spin rate out).
 *
 * Formulation: Kane's method with the partial velocities of each body from the
 * kinematics (vel = V u + v_t, angvel = W u + w_t); M = sum m V'V + W'IW, the
 * generalized forces collect gravity, tires, aerodynamics and the force elements
 * (through their lengths: Q_q0 += F dl/dq0). M udot = f is solved by blocks (the
 * compression speeds eliminated, then a 6 x 6 Cholesky); the step is semi-implicit (symplectic) Euler. See docs/MODELS.md.
 *
 * The model's parts come in through hooks so that this file knows nothing of
 * files or of a particular kinematics, spring or tire model. */
#ifndef CMSIM_VHCL_EOM_H
#define CMSIM_VHCL_EOM_H

#include <stddef.h>

#include "susp/kc.h"
#include "tire/tire.h"

#define CM_VHCL_NU 10         /* generalized speeds: v(3) w(3) qd0(4) */

enum { CM_FL = 0, CM_FR, CM_RL, CM_RR };

typedef struct cmVhclWheelPrm {
  double pos0[3];             /* wheel centre at q0 = 0 in Fr1 [m] */
  double mass;                /* carrier + wheel [kg] */
  double I[3];                /* inertia of carrier + wheel about the centre, carrier axes [kg m^2] */
  double Ispin;               /* wheel spin inertia [kg m^2] */
  double R0;                  /* unloaded tire radius [m] */
  double cz, dz;              /* tire radial stiffness [N/m] and damping [Ns/m] */
  int side;                   /* CM_TIRE_LEFT / CM_TIRE_RIGHT */
} cmVhclWheelPrm;

typedef struct cmVhclPrm {
  double mass;                /* body with loads [kg] */
  double com[3];              /* its centre of mass in Fr1 [m] */
  double I[3][3];             /* its inertia about the centre of mass, Fr1 axes [kg m^2] */
  cmVhclWheelPrm wheel[4];    /* FL FR RL RR */
  double g;                   /* gravity [m/s^2] */
  int nwheel;                 /* wheels in use: 4, or 2 (one axle: FL FR; a trailer);
                               * 0 means 4. Unused compression speeds stay zero. */
} cmVhclPrm;

typedef struct cmVhclHooks {
  void* ud;
  /* kinematics & compliance of wheel k at (q0, q1) */
  int (*kin)(void* ud, int k, double q0, double q1, const cmKcLoad* load, cmKcOut* out);
  /* generalized forces of the force elements on q0[0..3] (springs, dampers, buffers, stabis) */
  void (*susp)(void* ud, const cmKcOut kc[4], const double q0[4], const double qd0[4], double Q[4]);
  /* the tires of the wheels k with bit k of active set, as one batch: inputs in FrH ->
   * forces/torques in FrH (out[k] of the other wheels untouched) */
  void (*tires)(void* ud, unsigned active, const cmTireIn in[4], cmTireOut out[4]);
  /* aerodynamics: air velocity relative to the body in Fr1 -> force and torque about the
   * Fr1 origin, in Fr1 (may be NULL) */
  void (*aero)(void* ud, const double vair[3], double F[3], double M[3]);
  /* wheel spin (may be NULL): the powertrain integrates the wheels from the tire torques
   * about their axes (8.1.3) and returns the new spin rates; 0 or -1 */
  int (*spin)(void* ud, const double tau[4], double dt, double om[4]);
  /* road surface under wheel k at (x, y) in Fr0 (may be NULL: flat ground z = 0 with the
   * input's mu): height, unit normal, friction */
  void (*surface)(void* ud, int k, double x, double y, double* z, double n[3], double* mu);
} cmVhclHooks;

/* what the rest of the car sets each cycle */
typedef struct cmVhclInput {
  double q1[4];               /* steering coordinate of each wheel (rack travel) [m] */
  double qd1[4], qdd1[4];     /* its rates */
  double Tdrive[4];           /* drive torque on the wheel about its axis [Nm] */
  double Tbrake[4];           /* brake torque magnitude [Nm] (acts against the spin) */
  double mu;                  /* road friction [-] */
  double wind[3];             /* wind velocity in Fr0 [m/s] */
  /* an external point force (the trailer hitch, 11.6): applied when extOn */
  int extOn;
  double extF[3];             /* force on the body, Fr0 components [N] */
  double extT[3];             /* torque on the body, Fr0 components [Nm] */
  double extP[3];             /* its point of application on the body, Fr1 [m] */
} cmVhclInput;

typedef struct cmVhclState {
  double r[3];                /* Fr1 origin in Fr0 [m] */
  double quat[4];             /* orientation Fr1 -> Fr0 (w x y z) */
  double u[CM_VHCL_NU];       /* v(3) w(3) in Fr1, qd0(4) */
  double q0[4];               /* wheel compressions [m] */
  double om[4], rot[4];       /* wheel spin rate [rad/s] and angle [rad] */
} cmVhclState;

/* the body-speed block of the mass matrix as sums over the bodies (vhcl_eom.c) */
typedef struct cmVhclMassSum {
  double m, mc[3];            /* total mass, first moment sum m c about the Fr1 origin */
  double J[6];                /* sum m [c]x'[c]x + I: J00 J10 J11 J20 J21 J22 */
} cmVhclMassSum;

/* everything computed in one evaluation, kept for the quantities */
typedef struct cmVhclOut {
  double R[3][3];             /* Fr1 -> Fr0 */
  double udot[CM_VHCL_NU];
  /* the mass matrix M = [A B; B' D] by blocks (cm_vhclMassMatrix assembles it) */
  cmVhclMassSum msum;         /* A, the body speeds' block */
  double Mcol[4][6];          /* B: column of each compression speed in the body rows */
  double Mqq[4];              /* D: diagonal, the generalized inertia of each compression */
  double f[CM_VHCL_NU];       /* generalized forces incl. velocity terms */
  double a1[3];               /* acceleration of the Fr1 origin, Fr1 components [m/s^2] */
  cmKcOut kc[4];
  double Qsusp[4];
  double wc0[4][3];           /* wheel centres in Fr0 */
  double P0[4][3];            /* contact points in Fr0 */
  double fz[4];               /* tire normal loads [N] */
  cmTireIn tin[4];
  cmTireOut tout[4];
  double Ftire1[4][3];        /* tire force on the wheel in Fr1 [N] */
  double Mtire1[4][3];        /* its torque about the wheel centre (contact force's lever and
                               * the tire torques, the spin axis included), Fr1 [Nm] */
  double tauSpin[4];          /* tire torque about the wheel axis [Nm] */
  double dTauSpin[4];         /* its slope d tauSpin / d omega (<= 0) where the tire asks for
                               * an implicit spin step (cmTireOut.dFxdOm), else 0 [Nm s] */
  double Faero[3], Maero[3];  /* Fr1 */
  double ekin, epot;          /* kinetic and gravity potential energy [J] (tires' spring extra) */
  double etire;               /* tire radial spring energy [J] */
} cmVhclOut;

typedef struct cmVhcl {
  cmVhclPrm p;
  cmVhclHooks h;
  cmVhclState s;
  cmVhclInput in;
  cmVhclOut o;
  double dt;
  double damp_settle;         /* extra damping of all speeds while settling [1/s] */
  int rotOk;                  /* cm_vhclRot's cache: rotR is the matrix of quaternion rotQ */
  double rotQ[4], rotR[3][3];
} cmVhcl;

/* parameters check: 0 or -1 with a message */
int cm_vhclCheck(const cmVhclPrm* p, char* err, size_t nerr);
/* place the car with its wheels at the given compression on flat ground, at rest */
void cm_vhclPlace(cmVhcl* c, double q0);
/* evaluate everything at the current state (no integration) */
int cm_vhclEval(cmVhcl* c);
/* one step of dt: evaluate, then semi-implicit Euler; 0 or -1 (a hook failed) */
int cm_vhclStep(cmVhcl* c);
/* settle to static equilibrium: heavily damped steps, then all speeds zero;
 * returns the number of steps, or -1 if it did not settle in maxsteps */
int cm_vhclSettle(cmVhcl* c, int maxsteps, double tol);

/* the inertia the wheel spin step uses with the tire torque's slope dtau = dtau/domega <= 0
 * (cmVhclOut.dTauSpin): explicit in the tire torque, the step's factor on a spin deviation
 * is 1 + dt dtau / I - monotone while that is >= 0, alternating and growing below -1 (a
 * wheel at rest on the tread's low-speed damping: -2.4). Linearly implicit,
 * (I - dt c dtau) dom = dt (tau - brake), with the part c just enough to keep the factor
 * >= 0: the inertia max(I, -dt dtau). Where the explicit step is monotone nothing changes;
 * beyond, the spin mode settles in one step (docs/MODELS.md). */
static inline double cm_vhclSpinInertia(double I, double dtau, double dt) {
  double ii = -dt * dtau;
  return ii > I ? ii : I;
}

/* the full mass matrix of the last evaluation (for tests and diagnostics) */
void cm_vhclMassMatrix(const cmVhcl* c, double M[CM_VHCL_NU][CM_VHCL_NU]);

/* small helpers shared with the tests */
void cm_quatToMat(const double q[4], double R[3][3]);
/* q <- q * exp(w dt / 2): the orientation turned by w dt about the body axes (w in Fr1),
 * normalized; w = 0 leaves q */
void cm_quatTurn(double q[4], const double w[3], double dt);

/* the rotation Fr1 -> Fr0 of the current orientation s.quat: computed once per orientation
 * (the evaluation, the outputs after a step and a coupled trailer's hitch all ask for it;
 * the cache compares the quaternion, so any change of the state is seen) */
static inline const double (*cm_vhclRot(cmVhcl* c))[3] {
  const double* q = c->s.quat;
  if (!c->rotOk || q[0] != c->rotQ[0] || q[1] != c->rotQ[1] || q[2] != c->rotQ[2] || q[3] != c->rotQ[3]) {
    cm_quatToMat(q, c->rotR);
    for (int i = 0; i < 4; i++) c->rotQ[i] = q[i];
    c->rotOk = 1;
  }
  return (const double (*)[3])c->rotR;
}

#endif
