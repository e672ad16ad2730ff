/* tire.h - the tire interface of spec 10.1.1 (Figure 10.2), shared by tire models.
 *
 * Everything is expressed in the contact frame FrH (spec 10.1): origin in the
 * contact point P, x forward along the intersection of wheel plane and road
 * plane, y to the left in the road plane, z along the road normal.
 *
 * Inputs: the velocity of P, the belt (wheel spin) motion, the load Fz, the
 * camber, the road friction and the time step. Outputs: forces and torques at P
 * in FrH plus the internal quantities users plot. A model never allocates or
 * prints while it evaluates. */
#ifndef CMSIM_TIRE_H
#define CMSIM_TIRE_H

typedef enum cmtTireSide {
  CM_TIRE_LEFT = 0,
  CM_TIRE_RIGHT = 1
} cmtTireSide;

typedef struct cmTireIn {
  double vP[3];     /* velocity of the contact point P in FrH [m/s] (vP[2] unused) */
  double omega;     /* wheel spin rate about the wheel axis, > 0 rolling forward [rad/s];
                     * the belt velocity of Figure 10.2 is omega * Re (EQ 106) */
  double fz;        /* normal load, > 0 in contact [N] */
  double camber;    /* inclination of the wheel plane to the road normal [rad] */
  double mu;        /* road friction coefficient at P [-] (1 = measurement conditions) */
  double dt;        /* time step [s]; used by the transient states only */
} cmTireIn;

typedef struct cmTireOut {
  double F[3];      /* Fx, Fy, Fz at P in FrH [N] */
  double T[3];      /* Mx, My, Mz at P in FrH [Nm] */
  double slip;      /* longitudinal slip kappa used for the forces [-] */
  double alpha;     /* side slip angle used for the forces [rad] */
  double slipSS;    /* steady-state kappa of EQ 102 [-] */
  double alphaSS;   /* steady-state alpha of EQ 105 [rad] */
  double vsx, vsy;  /* slip velocities EQ 101, EQ 103 [m/s] */
  double vBelt;     /* rolling speed Vr = Re * omega, EQ 106 [m/s] */
  double re;        /* effective rolling radius, EQ 98 [m] */
  double u, v;      /* relaxation states: longitudinal and lateral deformation [m] */
  double fx0, fy0;  /* pure-slip forces before the combined-slip weighting [N] */
  double mz0;       /* pure-slip aligning torque, EQ 133 [Nm] */
  double mzGyr;     /* gyroscopic couple EQ 198 (included in T[2]) [Nm] */
  double dFxdOm;    /* dFx/d omega of this step [N s] where the wheel spin must take it
                     * implicitly (below the low-speed damping's speed), else 0 */
} cmTireOut;

#endif
