/* test_handling.c - the demo car's linear handling and roll in a steady turn, against
 * closed forms built from the car's own parameters: the single-track model (cornering
 * stiffnesses from the MF 5.2 tire at the static loads) and the roll gradient from
 * springs, stabilizers, track widths, centre-of-mass height and tire stiffness */
#include <stdlib.h>

#include "lib_car.h"
#include "test.h"

static int verbose(void) { return getenv("CMT_VERBOSE") != NULL; }

/* K&C neutral: the wheels move straight up relative to the body (tz = q0), no bump
 * steer, camber, caster or track change; the front wheels steer by rz = 5 q1
 * (the chain mirrors rz and q1 for the right wheel, so both steer alike). The driver's
 * trim load sits on the centre line so that the static loads are symmetric. No aero:
 * its lift would move the loads away from the static ones the closed forms use. No
 * powertrain: the test holds the speed with its own drive torque. */
static const char* const VSET[] = {
    "TrimLoad.0.pos", "1.30 0 0.55",
    "SuspF.Kin.0.L.tx", "0 0 0", "SuspF.Kin.0.L.ty", "0 0 0", "SuspF.Kin.0.L.tz", "0 1 0",
    "SuspF.Kin.0.L.rx", "0 0 0", "SuspF.Kin.0.L.ry", "0 0 0", "SuspF.Kin.0.L.rz", "0 0 5",
    "SuspR.Kin.0.L.tx", "0 0 0", "SuspR.Kin.0.L.ty", "0 0 0", "SuspR.Kin.0.L.tz", "0 1 0",
    "SuspR.Kin.0.L.rx", "0 0 0", "SuspR.Kin.0.L.ry", "0 0 0", "SuspR.Kin.0.L.rz", "0 0 0",
    "Aero.Kind", "",
    /* free wheels driven by the test's speed controller (Tdrive), not the powertrain */
    "PowerTrain.Kind", "none",
    NULL};

/* the MF 5.2 scale factors that switch off what the single-track model has no room for:
 * aligning torque (trail, residual torque, Fx arm), the zero-slip shifts (ply steer,
 * conicity), camber thrust, rolling resistance and the overturning couple */
static void cleanTire(cmTireMF52Coef* tc) {
  tc->LTR = tc->LRES = tc->LS = tc->LGAZ = 0;
  tc->LHY = tc->LVY = tc->LGAY = 0;
  tc->LMY = tc->LMX = 0;
}

/* the car's own parameters, as the closed forms need them */
typedef struct Prm {
  double m, a, b, l;             /* total mass; centre of mass to front/rear axle; wheel base */
  double fz[4];                  /* static wheel loads [N] */
  double C[2];                   /* cornering stiffness per axle, > 0 [N/rad] */
  double H;                      /* centre of mass (all bodies) above ground [m] */
  double t[2];                   /* track widths [m] */
  double Kphi[2];                /* roll stiffness per axle, tires in series [Nm/rad] */
  double Mxg;                    /* sum of the tires' dMx/dcamber [Nm/rad] */
  /* per axle, one left-fitted tire at its static load (a right one is its mirror) */
  double dF0dFz[2];              /* load sensitivity of the zero-slip lateral force [-] */
  double dFydg[2];               /* camber thrust [N/rad] */
  double dMzda[2];               /* aligning stiffness [Nm/rad] */
  double dMz0dFz[2];             /* load sensitivity of the zero-slip aligning torque [m] */
  double dMzdg[2];               /* aligning torque per camber [Nm/rad] */
  double dMydFz[2];              /* rolling resistance moment per load [m] */
  double rl[2];                  /* loaded radius [m] */
} Prm;

/* a tire's steady output at a slip angle, camber and load, left-fitted coefficients */
static void tireAt(const cmTireMF52Coef* tc, double fz, double alpha, double gamma, double v,
                   cmTireOut* o) {
  cmTireMF52Point p = {0, alpha, gamma, fz, 1.0, v, v};
  cm_tireMF52Steady(tc, &p, o);
}

/* central difference of output component (F or T, index i) in alpha, gamma or fz */
enum { D_ALPHA, D_GAMMA, D_FZ };
static double slope(const cmTireMF52Coef* tc, double fz, double v, int by, int torque, int i) {
  double h = by == D_FZ ? 1.0 : 1e-4, x[3] = {0, 0, fz}, y[2];
  for (int s = 0; s < 2; s++) {
    double xs[3] = {x[0], x[1], x[2]};
    xs[by] += s ? -h : h;
    cmTireOut o;
    tireAt(tc, xs[2], xs[0], xs[1], v, &o);
    y[s] = torque ? o.T[i] : o.F[i];
  }
  return (y[0] - y[1]) / (2 * h);
}

static void params(Rig* r, double v, Prm* P) {
  cmCar* c = r->car;
  const cmVhclPrm* vp = &c->v.p;
  memset(P, 0, sizeof *P);
  /* mass and centre: body (with loads) plus carriers and wheels */
  double m = vp->mass, mx = vp->mass * vp->com[0];
  for (int k = 0; k < 4; k++) {
    m += vp->wheel[k].mass;
    mx += vp->wheel[k].mass * vp->wheel[k].pos0[0];
  }
  double g = vp->g, xf = vp->wheel[CM_FL].pos0[0], xr = vp->wheel[CM_RL].pos0[0];
  P->m = m;
  P->l = xf - xr;
  P->a = xf - mx / m;
  P->b = mx / m - xr;
  /* static loads by the moment balance about the other axle, split evenly left/right */
  P->fz[CM_FL] = P->fz[CM_FR] = 0.5 * m * g * P->b / P->l;
  P->fz[CM_RL] = P->fz[CM_RR] = 0.5 * m * g * P->a / P->l;
  static const char* const ax[2] = {"SuspF", "SuspR"};
  double zo[2], hw[2];
  for (int i = 0; i < 2; i++) {
    const cmTireMF52Coef* tc = &c->tires.coef[2 * i];
    const cmVhclWheelPrm* w = &vp->wheel[2 * i];
    double fz = P->fz[2 * i];
    /* cornering stiffness C = -dFy/dalpha at zero slip and camber (MF: Fy opposes the
     * lateral slip, so the slope is negative); the mirrored tire has the same slope */
    P->C[i] = -2 * slope(tc, fz, v, D_ALPHA, 0, 1);
    /* overturning couple with camber (QSX2): the same sign on both sides (mirrored) */
    P->Mxg += 2 * slope(tc, fz, v, D_GAMMA, 1, 0);
    P->dF0dFz[i] = slope(tc, fz, v, D_FZ, 0, 1);
    P->dFydg[i] = slope(tc, fz, v, D_GAMMA, 0, 1);
    P->dMzda[i] = slope(tc, fz, v, D_ALPHA, 1, 2);
    P->dMz0dFz[i] = slope(tc, fz, v, D_FZ, 1, 2);
    P->dMzdg[i] = slope(tc, fz, v, D_GAMMA, 1, 2);
    P->dMydFz[i] = slope(tc, fz, v, D_FZ, 1, 1);
    P->rl[i] = w->R0 - fz / w->cz;
    /* static ride height: tire deflection fz/cz and the spring (F = k (l0 + tz) with the
     * default length -tz) carrying the load minus the carrier's weight */
    char key[64];
    snprintf(key, sizeof key, "%s.Spring", ax[i]);
    double ks = rigNum(r->veh, key, 0);
    snprintf(key, sizeof key, "%s.Spring.l0", ax[i]);
    double l0 = rigNum(r->veh, key, 0);
    snprintf(key, sizeof key, "%s.Stabi", ax[i]);
    double cs = rigNum(r->veh, key, 0);
    double tz = (fz - w->mass * g) / ks - l0;
    hw[i] = P->rl[i];                            /* wheel centre above ground */
    zo[i] = hw[i] - (w->pos0[2] + tz);           /* Fr1 origin above ground at this axle */
    /* roll: one wheel up by q, the other down: springs k q each, the stabilizer
     * F = c (x_r - x_l) = 2 c q, so k + 2c per wheel against the body, in series with
     * the tire; the axle's moment is that rate times 2 (t/2)^2 */
    double ksus = ks + 2 * cs, keff = ksus * w->cz / (ksus + w->cz);
    P->t[i] = 2 * w->pos0[1];
    P->Kphi[i] = keff * P->t[i] * P->t[i] / 2;
  }
  /* heights: Fr1 origin interpolated linearly between the axles (the body pitches) */
  double z = zo[1] + (zo[0] - zo[1]) * (vp->com[0] - xr) / P->l;
  double mh = vp->mass * (z + vp->com[2]);
  for (int k = 0; k < 4; k++) mh += vp->wheel[k].mass * hw[k / 2];
  P->H = mh / m;
}

/* roll gradient. Moments about a longitudinal axis on the ground (the tires' lateral
 * forces act there and have none): the kinematics lets the wheels only translate
 * along the body's z, so the roll centres are on the ground and the carriers roll
 * with the body. With roll phi (left side up in a left turn) each axle's loads shift
 * by K_axle phi / t, the inertia force m ay acts at H, the weight of the rolled car
 * adds m g H phi and the tires' overturning couples add Mxg phi: the wheels roll with
 * the body, their tops to the outside of the turn, an inclination (ISO 8855, positive with
 * the top to the right) of +phi on all four, and a leaning tire's couple stands it up
 * (EQ 185: Mx = -QSX2 gamma Fz R0, Mxg = -QSX2 R0 m g < 0):
 *   K phi = m ay H + m g H phi + Mxg phi, so
 *   phi / ay = m H / (K_f + K_r - m g H - Mxg). */
static double rollGrad(const Prm* P, double g) {
  return P->m * P->H / (P->Kphi[0] + P->Kphi[1] - P->m * g * P->H - P->Mxg);
}

/* single-track model. Lateral force and yaw moment balance at the centre of mass,
 * slip angles positive where they give a positive (leftward) force:
 *   alpha_f = delta - beta - a r / v,  alpha_r = -beta + b r / v,
 *   C_f alpha_f + C_r alpha_r = m v r,  a C_f alpha_f - b C_r alpha_r = 0.
 * Eliminating beta: r / delta = v / (l (1 + K v^2)) with the understeer gradient
 *   K = m (b C_r - a C_f) / (l^2 C_f C_r)  (> 0: understeer, the gain saturates). */
static double yawGain(const Prm* P, double v) {
  double K = P->m * (P->b * P->C[1] - P->a * P->C[0]) / (P->l * P->l * P->C[0] * P->C[1]);
  return v / (P->l * (1 + K * v * v));
}

/* the same model with what the demo tire adds, all linear in ay (per unit ay, axle i,
 * outer = right wheel gaining D_i = K_i G / t_i of load, G the roll gradient; the left
 * tire's functions, the right one mirrored):
 *  - lateral force: the zero-slip force F0(Fz) (ply steer, conicity) no longer cancels
 *    left/right: -2 F0' D_i; inclination +G on both wheels (tops outwards, to the right
 *    in a left turn; the right tire's mirrored functions have the same derivative):
 *    +2 dFy/dgamma G  -> E_i
 *  - yaw moment: aligning torque -N_i alpha_i with N_i = 2 dMz/dalpha, its zero-slip
 *    part -2 Mz0' D_i, inclination +2 dMz/dgamma G, and the rolling resistance differential:
 *    Fx = (T_drive + My) / r_l, Fx_L - Fx_R = -2 D_i My' / r_l, moment t_i D_i My' / r_l
 * With alpha_i = x_i ay:  C_f x_f + C_r x_r = m - E_f - E_r,
 *   (a C_f - N_f) x_f - (b C_r + N_r) x_r = -(a E_f - b E_r + Q),
 * and delta / r = l / v + v (x_f - x_r). */
static double yawGainExt(const Prm* P, double v, double G) {
  double E[2], N[2], Q = 0;
  for (int i = 0; i < 2; i++) {
    double D = P->Kphi[i] * G / P->t[i];
    E[i] = -2 * P->dF0dFz[i] * D + 2 * P->dFydg[i] * G;
    /* dMz/dalpha of the left tire at +alpha; the pair's moment per force-sign alpha */
    N[i] = 2 * P->dMzda[i];
    Q += -2 * P->dMz0dFz[i] * D + 2 * P->dMzdg[i] * G + P->t[i] * D * P->dMydFz[i] / P->rl[i];
  }
  double a11 = P->C[0], a12 = P->C[1], a21 = P->a * P->C[0] - N[0], a22 = -(P->b * P->C[1] + N[1]);
  double r1 = P->m - E[0] - E[1], r2 = -(P->a * E[0] - P->b * E[1] + Q);
  double det = a11 * a22 - a12 * a21;
  double xf = (r1 * a22 - a12 * r2) / det, xr = (a11 * r2 - a21 * r1) / det;
  return 1 / (P->l / v + v * (xf - xr));
}

/* the test loop: hold speed vt with a proportional drive torque on the front wheels,
 * ramp the steering wheel to sw in 0.5 s, run for T seconds; average the last 0.5 s */
typedef struct Meas {
  double vx, r, ay, roll;
} Meas;

static int runTurn(Rig* rg, double vt, double sw, double T, Meas* M) {
  cmCar* c = rg->car;
  double ang = 0;
  c->dmSteerAng = &ang;
  int n = (int)(T / 0.001), navg = 500;
  memset(M, 0, sizeof *M);
  for (int i = 0; i < n; i++) {
    double t = i * 0.001;
    ang = sw * (t < 0.5 ? t / 0.5 : 1.0);
    double trq = 400.0 * (vt - c->vx);
    c->v.in.Tdrive[CM_FL] = c->v.in.Tdrive[CM_FR] = trq;
    if (cm_simStep(rg->sim) != CM_SIM_RUNNING) { c->dmSteerAng = NULL; return -1; }
    if (i >= n - navg) {
      M->vx += c->vx / navg;
      M->r += c->yawrate / navg;
      M->ay += c->ay / navg;
      M->roll += c->roll / navg;
    }
  }
  c->dmSteerAng = NULL;                          /* ang goes out of scope */
  return 0;
}

/* steady turns at 60, 80, 100 km/h with about 0.4 m/s^2.
 * clean: the tire without the effects of cleanTire; the plain single-track model holds
 * (measured +0.1/+0.2/+0.3 %).
 * demo tire: the plain single-track model is NOT met - the car measures -1.4/-2.5/-3.9 %
 * below it, growing with v^2. The car is nearly neutral by the bicycle formula
 * (b C_r ~ a C_f) while the aligning torques and the rolling resistance of the loaded
 * outer wheels yaw it out of the turn, partly offset by ply steer/conicity under load
 * transfer and the roll camber (the tops lean outwards). Real tire physics, not a model
 * error: the demo check is against yawGainExt, which adds these from the tire at the
 * static loads (measured +0.9/+1.6/+2.5 %). The residual is camber that the slopes at
 * zero slip and camber cannot carry: the measured camber forces per axle are 25 % (front)
 * and 45 % (rear) above 2 dFy/dgamma G ay - PKY3 cuts the cornering stiffness by |gamma|,
 * a kink at gamma = 0 that acts only with slip (~0.7 N per axle here), and the offset tire
 * works at +-alpha on the two sides. With the tire's lateral camber terms switched off the
 * same comparison gives +0.3/+0.5/+0.7 %. */
static void turns(int clean) {
  const double speeds[3] = {60, 80, 100};
  const double aytarget = 0.4;   /* m/s^2: well inside the tires' linear range */
  for (int s = 0; s < 3; s++) {
    char v0[32];
    snprintf(v0, sizeof v0, "%g", speeds[s]);
    const char* tset[] = {"DrivMan.Init.Velocity", v0, NULL};
    Rig rg;
    ENSURE(rig(&rg, VSET, tset) == 0);
    cmCar* c = rg.car;
    ENSURE(!c->hasAero && c->hasSteer);
    if (clean) {
      for (int k = 0; k < 4; k++) cleanTire(&c->tires.coef[k]);   /* the tires point at these */
      cm_tireSetPrepare(&c->tires, 4);                           /* the batch holds a copy */
    }
    double v = speeds[s] / 3.6;
    Prm P;
    params(&rg, v, &P);
    /* wheel steer per steering wheel angle: rack travel (chapter 7), then rz(q1) */
    double i = 0;
    cm_steerRack(&c->steer, 0.0, &i);
    cmKcOut kl, kr;
    ENSURE(cm_kcEval(&c->kc[CM_FL], 0, i, NULL, &kl) == 0);
    ENSURE(cm_kcEval(&c->kc[CM_FR], 0, i, NULL, &kr) == 0);
    ENSURE_NEAR(kl.r[2], kr.r[2], 1e-12);       /* both wheels steer alike */
    double dPerSw = kl.r[2];                     /* wheel angle per steering wheel rad */
    double G = rollGrad(&P, c->v.p.g);
    double sw = aytarget / (v * yawGain(&P, v)) / dPerSw;
    Meas M;
    ENSURE(runTurn(&rg, v, sw, 4.0, &M) == 0);
    double delta = dPerSw * sw, ay = M.vx * M.r;
    double gmeas = M.r / delta, gbic = yawGain(&P, M.vx), gext = yawGainExt(&P, M.vx, G);
    double rmeas = M.roll / ay;
    if (verbose())
      printf("  %s v %.3f ay %.4f r/delta %.5f bicycle %.5f (%+.2f%%) extended %.5f (%+.2f%%) "
             "roll/ay %.6f vs %.6f (%+.2f%%)\n", clean ? "clean" : "demo ", M.vx, ay, gmeas, gbic,
             100 * (gmeas / gbic - 1), gext, 100 * (gmeas / gext - 1), rmeas, G,
             100 * (rmeas / G - 1));
    ENSURE(fabs(M.vx - v) < 0.02 * v);
    ENSURE(ay > 0.2 && ay < 1.0);                /* small lateral acceleration */
    ENSURE_NEAR(M.ay, ay, 0.02 * ay);            /* steady: ay = v r */
    if (clean) ENSURE_NEAR(gmeas, gbic, 0.03 * gbic);
    ENSURE_NEAR(gmeas, gext, 0.03 * gext);
    ENSURE_NEAR(rmeas, G, 0.05 * G);
    rigFree(&rg);
  }
}

static void yaw_roll_clean(void) { turns(1); }
static void yaw_roll_demo(void) { turns(0); }

const cmtTest test_handling[] = {
    {"handling.steady_turn_clean_tire", yaw_roll_clean},
    {"handling.steady_turn_demo_tire", yaw_roll_demo},
    {NULL, NULL},
};
