/* vhcl_car.c - the car's parts wired into the equations of motion, and its quantities */
#include "vehicle/vhcl_car.h"
#include "vehicle/vhcl_static.h"

#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/clones.h"
#include "util/fastatan2.h"

static const char* const POS[4] = {"FL", "FR", "RL", "RR"};

/* ------------------------------------------------------------------ hooks */

/* kinematics, and compliance from the loads of the last evaluation (carLoads): one
 * evaluation late, so the loads need no iteration inside the equations of motion. A prepared
 * chain without compliance has constant derivatives: once cm_kcEval has written them into
 * the equations' v.o.kc[k] (kcDer[k]), only the values are formed (nothing else writes
 * v.o.kc) */
static int hookKin(void* ud, int k, double q0, double q1, const cmKcLoad* load, cmKcOut* out) {
  cmCar* c = ud;
  const int own = out == &c->v.o.kc[k];
  if (own && c->kcDer[k]) return cm_kcEvalValues(&c->kc[k], q0, q1, out);
  if (!load && c->hasCompliance) load = &c->kcLoad[k];
  int rc = cm_kcEval(&c->kc[k], q0, q1, load, out);
  if (own) c->kcDer[k] = rc == 0 && c->kc[k].prep && c->kc[k].ncom == 0;
  return rc;
}

/* the loads the compliance models respond to (spec 5.4: forces and torques at the wheel
 * centre, Fr1): the tire's force on the wheel, and its torque about the wheel centre - the
 * contact force's lever r x F plus the tire torques Mx My Mz (vhcl_eom's Mtire1). The
 * spin-axis part is included: it is what a K&C rig applies with the wheel held. Opposite
 * wheel: the same, and the damper forces of both. */
static void carLoads(cmCar* c) {
  if (!c->hasCompliance) return;
  const cmVhclOut* o = &c->v.o;
  CMU_UNROLL
  for (int k = 0; k < 4; k++) {
    cmKcLoad* L = &c->kcLoad[k];
    memcpy(L->f, o->Ftire1[k], sizeof L->f);
    memcpy(L->m, o->Mtire1[k], sizeof L->m);
    L->fDamp = c->dampF[k];
  }
  CMU_UNROLL
  for (int k = 0; k < 4; k++) {
    const cmKcLoad* opp = &c->kcLoad[k ^ 1];
    memcpy(c->kcLoad[k].fo, opp->f, sizeof opp->f);
    memcpy(c->kcLoad[k].mo, opp->m, sizeof opp->m);
    c->kcLoad[k].fDampOpp = opp->fDamp;
  }
}

/* force elements through their lengths: Q = F dl/dq0 (EQ 12; F > 0 pushes apart) */
static void hookSusp(void* ud, const cmKcOut kc[4], const double q0[4], const double qd0[4],
                     double Q[4]) {
  cmCar* c = ud;
  (void)q0;
  CMU_UNROLL
  for (int k = 0; k < 4; k++) {
    int ax = k / 2;
    const cmKcOut* o = &kc[k];
    double qd1 = c->v.in.qd1[k];
    double fs = cm_springForce(c->spring[ax], o->l[CM_KC_LSPRING], NULL);
    double ld = o->dl[0][CM_KC_LDAMP] * qd0[k] + o->dl[1][CM_KC_LDAMP] * qd1;
    double fd = cm_damperForce(c->damper[ax], ld, NULL);
    double fb = cm_bufferForce(c->buffer[ax], o->l[CM_KC_LBUF], NULL);
    Q[k] = fs * o->dl[0][CM_KC_LSPRING] + fd * o->dl[0][CM_KC_LDAMP] + fb * o->dl[0][CM_KC_LBUF];
    c->springF[k] = fs;
    c->springL[k] = o->l[CM_KC_LSPRING];
    c->dampF[k] = fd;
    c->dampV[k] = ld;
    c->bufF[k] = fb;
  }
  for (int ax = 0; ax < 2; ax++) {
    int l = 2 * ax, r = l + 1;
    double fl = 0, fr = 0;
    if (c->stabi[ax])
      cm_stabiForce(c->stabi[ax], kc[l].l[CM_KC_LSTABI], kc[r].l[CM_KC_LSTABI], &fl, &fr, NULL);
    Q[l] += fl * kc[l].dl[0][CM_KC_LSTABI];
    Q[r] += fr * kc[r].dl[0][CM_KC_LSTABI];
    c->stabiF[l] = fl;
    c->stabiF[r] = fr;
  }
}

static void hookTires(void* ud, unsigned active, const cmTireIn in[4], cmTireOut out[4]) {
  cmCar* c = ud;
  cm_tireSetEval(&c->tires, active, in, out);
}

/* the aero model wants the air's velocity relative to the car (wind - car) and
 * gives the moment about Aero.pos; the equations want it about the Fr1 origin */
static void hookAero(void* ud, const double vair[3], double F[3], double M[3]) {
  cmCar* c = ud;
  cm_aeroEvalFr1(&c->aero, vair, c->rho, &c->aout, F, M);
}

/* the powertrain turns the wheels: tire torques and brakes in, spin rates out (8.1.3) */
static int hookSpin(void* ud, const double tau[4], double dt, double om[4]) {
  cmCar* c = ud;
  cmPtIn in;                           /* every field set below */
  for (int k = 0; k < 4; k++) {
    in.tauTire[k] = tau[k];
    in.Tbrake[k] = c->trqB[k];
    in.Iwheel[k] = c->v.p.wheel[k].Ispin;
    /* the tire slope as far as the wheel's own spin step needs it (cm_vhclSpinInertia) */
    in.dTauTire[k] = -(cm_vhclSpinInertia(in.Iwheel[k], c->v.o.dTauSpin[k], dt) - in.Iwheel[k]) / dt;
  }
  in.gas = c->dmGas ? *c->dmGas : 0.0;
  in.clutch = c->dmClutch ? *c->dmClutch : 0.0;
  in.gear = c->dmGear ? *c->dmGear : c->initGear;
  in.ignition = c->dmIgnition ? *c->dmIgnition : 1;
  in.starter = c->dmStarter ? *c->dmStarter : 0;
  in.dt = dt;
  char err[200];
  if (cm_ptStep(&c->pt, &in, err, sizeof err) < 0) return -1;
  CMU_UNROLL
  for (int k = 0; k < 4; k++) om[k] = c->pt.o.rotv[k];
  return 0;
}

/* the road surface under a wheel: height, normal, friction (Appendix E road model) */
static void hookSurface(void* ud, int k, double x, double y, double* z, double n[3], double* mu) {
  cmCar* c = ud;
  cm_roadSurface(c->road, x, y, z, n, mu, &c->roadHint[k]);
  c->mu[k] = *mu;
}

int cm_carAddStates(cmCar* c, cmSim* s) {
  cmVhclState* v = &c->v.s;
  int bad = cm_simAddState(s, "VhclStartCond.Fr1.t_0", v->r, 3) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.Fr1.quat", v->quat, 4) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.Fr1.v_1", v->u, 3) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.Fr1.omega_1", v->u + 3, 3) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.Susp.q", v->q0, 4) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.Susp.qp", v->u + 6, 4) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.W.rotv", v->om, 4) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.W.rot", v->rot, 4) < 0;
  for (int k = 0; k < 4; k++) {
    char n[64];
    int rt = c->tires.kind[k] != CM_TIRESET_MF52;
    double* st[2];
    cm_tireSetTread(&c->tires, k, st);
    snprintf(n, sizeof n, "VhclStartCond.T%s.u", POS[k]);
    bad |= cm_simAddState(s, n, st[0], 1) < 0;
    snprintf(n, sizeof n, "VhclStartCond.T%s.v", POS[k]);
    bad |= cm_simAddState(s, n, st[1], 1) < 0;
    if (rt) {
      snprintf(n, sizeof n, "VhclStartCond.T%s.w", POS[k]);
      bad |= cm_simAddState(s, n, &c->tires.rt[k].w, 1) < 0;
    }
  }
  if (c->hasPt) {
    cmPt* p = &c->pt;
    bad |= cm_simAddState(s, "VhclStartCond.PT.Engine.rotv", &p->omE, 1) < 0;
    bad |= cm_simAddState(s, "VhclStartCond.PT.Engine.rot", &p->rotE, 1) < 0;
    bad |= cm_simAddState(s, "VhclStartCond.PT.Clutch.rotv_out", &p->omC, 1) < 0;
    bad |= cm_simAddState(s, "VhclStartCond.PT.Clutch.rot_out", &p->rotC, 1) < 0;
    bad |= cm_simAddState(s, "VhclStartCond.PT.Clutch.phi", &p->phi, 1) < 0;
    bad |= cm_simAddState(s, "VhclStartCond.PT.W.rotv", p->om, 4) < 0;
    bad |= cm_simAddState(s, "VhclStartCond.PT.W.rot", p->rot, 4) < 0;
  }
  bad |= cm_simAddState(s, "VhclStartCond.Steer.q", c->q1prev, 2) < 0;
  bad |= cm_simAddState(s, "VhclStartCond.Distance", &c->distance, 1) < 0;
  return bad ? -1 : 0;
}

void cm_carBindHooks(cmCar* c) {
  c->v.h.ud = c;
  c->v.h.kin = hookKin;
  c->v.h.susp = hookSusp;
  c->v.h.tires = hookTires;
  c->v.h.aero = c->hasAero ? hookAero : NULL;
  c->v.h.spin = c->hasPt ? hookSpin : NULL;
  c->v.h.surface = c->road ? hookSurface : NULL;
  c->hasCompliance = 0;
  for (int k = 0; k < 4; k++) {
    c->kcDer[k] = 0;          /* v.o.kc[k]'s derivatives written by the next evaluation */
    c->mu[k] = 1.0;
    memset(&c->kcLoad[k], 0, sizeof c->kcLoad[k]);
    if (c->kc[k].ncom > 0) c->hasCompliance = 1;
  }
}

void cm_carFree(cmCar* c) {
  if (!c) return;
  for (int k = 0; k < 4; k++) cm_kcFree(&c->kc[k]);
  cm_tireSetFree(&c->tires);
  for (int a = 0; a < 2; a++) {
    cm_springFree(c->spring[a]);
    cm_damperFree(c->damper[a]);
    cm_bufferFree(c->buffer[a]);
    cm_stabiFree(c->stabi[a]);
  }
  if (c->hasAero) cm_aeroFree(&c->aero);
  if (c->hasSteer) cm_steerFree(&c->steer);
  if (c->hasBrake) cm_brakeFree(&c->brake);
  if (c->hasPt) cm_ptFree(&c->pt);
  cm_roadFree(c->road);
  free(c);
}

/* ------------------------------------------------------------- quantities */

static int add(cmDict* d, const char* name, const char* unit, double* p, char* err, size_t nerr) {
  if (cm_dictAdd(d, name, unit, CM_QDOUBLE, p) >= 0) return 0;
  snprintf(err, nerr, "cannot register %s", name);
  return -1;
}

static int carReg(void* self, cmDict* d, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  cmCar* c = self;
  /* a run of values of the equations of motion registered as their storage (see outputs) */
  cmVhclOut* o = &c->v.o;
  struct { const char* n; const char* u; double* p; } q[] = {
      {"Car.tx", "m", &c->tx},        {"Car.ty", "m", &c->ty},          {"Car.tz", "m", &c->tz},
      {"Car.vx", "m/s", &c->vx},      {"Car.vy", "m/s", &c->vy},        {"Car.vz", "m/s", &c->vz},
      {"Car.v", "m/s", &c->vabs},        {"Car.ax", "m/s^2", &c->ax},      {"Car.ay", "m/s^2", &c->ay},
      {"Car.az", "m/s^2", &c->az},    {"Car.Roll", "rad", &c->roll},    {"Car.Pitch", "rad", &c->pitch},
      {"Car.Yaw", "rad", &c->yaw},    {"Car.RollVel", "rad/s", &c->rollvel},
      {"Car.PitchVel", "rad/s", &c->pitchvel}, {"Car.YawRate", "rad/s", &c->yawrate},
      {"Car.Distance", "m", &c->distance}, {"Car.SideSlipAngle", "rad", &c->sideslip},
      {"Car.YawAcc", "rad/s^2", &c->yawAcc},
      {"Vhcl.Steer.Ang", "rad", &c->steerAng}, {"Steer.L.q", "m", &c->rack},
      {"Car.Aero.Frc_1.x", "N", &c->aeroF[0]}, {"Car.Aero.Frc_1.y", "N", &c->aeroF[1]},
      {"Car.Aero.Frc_1.z", "N", &c->aeroF[2]},
      /* the Vhcl.* names of 12.2 for the same values, and the road coordinates */
      {"Vhcl.v", "m/s", &c->vabs},    {"Vhcl.Distance", "m", &c->distance},
      {"Vhcl.Roll", "rad", &c->roll}, {"Vhcl.RollVel", "rad/s", &c->rollvel},
      {"Vhcl.Yaw", "rad", &c->yaw},   {"Vhcl.YawRate", "rad/s", &c->yawrate},
      {"Vhcl.sRoad", "m", &c->sRoad}, {"Vhcl.tRoad", "m", &c->tRoad},
      {"Car.Road.sRoad", "m", &c->sRoad}, {"Car.Road.tRoad", "m", &c->tRoad},
  };
  for (size_t i = 0; i < sizeof q / sizeof q[0]; i++)
    if (add(d, q[i].n, q[i].u, q[i].p, err, nerr) < 0) return -1;
  for (int k = 0; k < 4; k++) {
    char n[64];
    /* name = pre + position + post, e.g. Car.Fx + FL, Car.Spring + FL + .Frc */
    struct { const char* pre; const char* post; const char* u; double* p; } w[] = {
        {"Car.Fx", "", "N", &c->Fx[k]},            {"Car.Fy", "", "N", &c->Fy[k]},
        {"Car.Fz", "", "N", &o->fz[k]},            {"Car.LongSlip", "", "", &c->slip[k]},
        {"Car.SlipAngle", "", "rad", &c->alpha[k]}, {"Car.WheelSpd_", "", "rad/s", &c->wspd[k]},
        {"Car.W", ".rot", "rad", &c->wrot[k]},     {"Car.Camber", "", "rad", &c->camber[k]},
        {"Car.Toe", "", "rad", &c->toe[k]},        {"Car.Spring", ".Frc", "N", &c->springF[k]},
        {"Car.Spring", ".l", "m", &c->springL[k]}, {"Car.Damp", ".Frc", "N", &c->dampF[k]},
        {"Car.Damp", ".v", "m/s", &c->dampV[k]},   {"Car.Buffer", ".Frc", "N", &c->bufF[k]},
        {"Car.Stabi", ".Frc", "N", &c->stabiF[k]}, {"Car.muRoad", "", "", &c->mu[k]},
        {"Car.Damp", ".l", "m", &c->dampL[k]},     {"Car.Buffer", ".l", "m", &c->bufL[k]},
        {"Car.Stabi", ".l", "m", &c->stabiL[k]},   {"Car.InclinAngle", "", "rad", &c->incl[k]},
        {"Car.TrqAlign", "", "Nm", &c->trqAlign[k]}, {"Car.T", ".Trq.y", "Nm", &c->trqSpin[k]},
        {"Car.vx", "", "m/s", &c->vxP[k]},          {"Car.vy", "", "m/s", &c->vyP[k]},
        {"Car.W", ".Radius", "m", &c->wRadius[k]},
        {"Car.C", ".GenFrc0", "N", &o->Qsusp[k]},  {"Car.C", ".GenInert0", "kg", &c->genInert0[k]},
        {"Car.C", ".C.t_0.x", "m", &o->wc0[k][0]}, {"Car.C", ".C.t_0.y", "m", &o->wc0[k][1]},
        {"Car.C", ".C.t_0.z", "m", &o->wc0[k][2]}, {"Car.C", ".P.t_0.x", "m", &o->P0[k][0]},
        {"Car.C", ".P.t_0.y", "m", &o->P0[k][1]},  {"Car.C", ".P.t_0.z", "m", &o->P0[k][2]},
    };
    for (size_t i = 0; i < sizeof w / sizeof w[0]; i++) {
      snprintf(n, sizeof n, "%s%s%s", w[i].pre, POS[k], w[i].post);
      if (add(d, n, w[i].u, w[i].p, err, nerr) < 0) return -1;
    }
    /* the carrier pose: Car.C<pos>_tx .. _rz, .tx_kin .. .rz_kin, .tx_com .. .rz_com */
    static const char* const ax[6] = {"tx", "ty", "tz", "rx", "ry", "rz"};
    for (int j = 0; j < 6; j++) {
      const char* u = j < 3 ? "m" : "rad";
      snprintf(n, sizeof n, "Car.C%s_%s", POS[k], ax[j]);
      if (add(d, n, u, &c->cpose[k][j], err, nerr) < 0) return -1;
      snprintf(n, sizeof n, "Car.C%s.%s_kin", POS[k], ax[j]);
      if (add(d, n, u, &c->ckin[k][j], err, nerr) < 0) return -1;
      snprintf(n, sizeof n, "Car.C%s.%s_com", POS[k], ax[j]);
      if (add(d, n, u, &c->ccom[k][j], err, nerr) < 0) return -1;
    }
  }
  if (c->hasPt && cm_ptRegister(&c->pt, d, err, nerr) < 0) return -1;
  if (c->hasBrake && cm_brakeAddQuants(d, &c->brake, &c->brakeIF) < 0) {
    snprintf(err, nerr, "cannot register the brake quantities");
    return -1;
  }
  return 0;
}

/* --------------------------------------------------------------- the cycle */

/* cardan angles Z-Y-X (yaw, pitch, roll) of Fr1 in Fr0 for the quantities */
/* the carrier and wheel quantities of wheel k (12.x names, see carReg) */
static void carrierOutputs(cmCar* c, int k) {
  const cmVhclOut* o = &c->v.o;
  const cmKcOut* kc = &o->kc[k];
  for (int j = 0; j < 3; j++) {
    c->cpose[k][j] = kc->t[j];
    c->cpose[k][3 + j] = kc->r[j];
  }
  /* the kinematic part alone (no loads); the rest is compliance (outputs: both for all
   * wheels at once without compliance) */
  cmKcOut kin;
  if (c->hasCompliance) {
    if (cm_kcEval(&c->kc[k], c->v.s.q0[k], c->v.in.q1[k], NULL, &kin) == 0)
      for (int j = 0; j < 3; j++) {
        c->ckin[k][j] = kin.t[j];
        c->ckin[k][3 + j] = kin.r[j];
      }
    else
      memcpy(c->ckin[k], c->cpose[k], sizeof c->ckin[k]);
    for (int j = 0; j < 6; j++) c->ccom[k][j] = c->cpose[k][j] - c->ckin[k][j];
  }
  c->genInert0[k] = o->Mqq[k];
  c->dampL[k] = kc->l[CM_KC_LDAMP];
  c->bufL[k] = kc->l[CM_KC_LBUF];
  c->stabiL[k] = kc->l[CM_KC_LSTABI];
  c->incl[k] = o->tin[k].camber;
  c->trqAlign[k] = o->tout[k].T[2];
  c->trqSpin[k] = o->tauSpin[k];
  c->vxP[k] = o->tin[k].vP[0];
  c->vyP[k] = o->tin[k].vP[1];
  c->wRadius[k] = o->tout[k].re;
}

static void outputs(cmCar* c) {
  const cmVhclState* s = &c->v.s;
  const cmVhclOut* o = &c->v.o;
  const double (*R)[3] = cm_vhclRot(&c->v);
  c->tx = s->r[0];
  c->ty = s->r[1];
  c->tz = s->r[2];
  c->vx = s->u[0];
  c->vy = s->u[1];
  c->vz = s->u[2];
  c->vabs = sqrt(c->vx * c->vx + c->vy * c->vy);
  c->ax = o->a1[0];
  c->ay = o->a1[1];
  c->az = o->a1[2];
  c->rollvel = s->u[3];
  c->pitchvel = s->u[4];
  c->yawrate = s->u[5];
  c->yaw = cmu_atan2(R[1][0], R[0][0]);
  /* fmax(-1, fmin(1, x)) as comparisons (the same values, NaN included: it gives 1; the
   * library calls cost more than the clamp) */
  double sp = R[2][0] < 1.0 ? R[2][0] : 1.0;
  c->pitch = -asin(sp > -1.0 ? sp : -1.0);
  c->roll = cmu_atan2(R[2][1], R[2][2]);
  c->sideslip = (c->vx == 0 && c->vy == 0) ? 0 : cmu_atan2(c->vy, fabs(c->vx));
  CMU_UNROLL
  for (int k = 0; k < 4; k++) {
    c->Fx[k] = o->tout[k].F[0];
    c->Fy[k] = o->tout[k].F[1];
    c->slip[k] = o->tout[k].slip;
    c->alpha[k] = o->tout[k].alpha;
    c->wspd[k] = s->om[k];
    c->wrot[k] = s->rot[k];
    /* DIN 70000 camber: positive with the top of the wheel outwards (left wheels: the
     * negative inclination); toe: positive toe-in (left wheels: nose to the right, rz < 0) */
    double out = (k & 1) ? 1.0 : -1.0;
    c->camber[k] = out * o->tin[k].camber;
    c->toe[k] = out * o->kc[k].r[2];
    carrierOutputs(c, k);
  }
  if (!c->hasCompliance) {
    /* all kinematics: the pose, and pose - pose (+0, or NaN for a pose that is not finite),
     * as whole arrays */
    memcpy(c->ckin, c->cpose, sizeof c->ckin);
    const double* a = &c->cpose[0][0];
    double* d = &c->ccom[0][0];
    for (int j = 0; j < 24; j++) d[j] = a[j] - a[j];
  }
  c->yawAcc = o->udot[5];
  for (int i = 0; i < 3; i++) c->aeroF[i] = o->Faero[i];
  if (c->road) cm_roadToST(c->road, c->tx, c->ty, &c->sRoad, &c->tRoad, &c->sHint);
  else {
    c->sRoad = c->tx;                 /* flat ground: the x axis of Fr0 is the road */
    c->tRoad = c->ty;
  }
}

void cm_carUpdateOutputs(cmCar* c) { outputs(c); }

/* steering by angle: rack travel from the steering wheel angle (chapter 7) */
static void steering(cmCar* c, double dt) {
  double ang = c->dmSteerAng ? *c->dmSteerAng : 0.0;
  double q = 0, i = 0;
  if (c->hasSteer) q = cm_steerRack(&c->steer, ang, &i);
  double qd = (q - c->q1prev[0]) / dt;
  double qdd = (qd - c->q1prev[1]) / dt;
  c->q1prev[0] = q;
  c->q1prev[1] = qd;
  for (int k = 0; k < 2; k++) {
    c->v.in.q1[k] = q;
    c->v.in.qd1[k] = qd;
    c->v.in.qdd1[k] = qdd;
  }
  c->steerAng = ang;
  c->rack = q;
}

/* the brake system: pedal and park lever in, the total torque per wheel out (chapter 9) */
static int brakes(cmCar* c) {
  c->brakeIF.Pedal = c->dmBrake ? *c->dmBrake : 0.0;
  c->brakeIF.Park = c->dmBrakePark ? *c->dmBrakePark : 0.0;
  if (c->hasBrake && cm_brakeCalc(&c->brake, &c->brakeIF, c->v.dt) < 0) return -1;
  CMU_UNROLL
  for (int k = 0; k < 4; k++) {
    c->trqB[k] = c->hasBrake ? c->brakeIF.Trq_tot[k] : 0.0;
    c->v.in.Tbrake[k] = c->trqB[k];
  }
  return 0;
}

/* the tread deformation (relaxation states) of wheel k that makes its tire's Fx and Fy
 * the targets at rest: a parked car's tires carry their zero-slip offsets (S_Vx, S_Vy,
 * ply-steer) in the tread instead of creeping until the tread springs hold them, which the
 * damped settling would otherwise have to wait for (its slowest part) */
static void tirePrestress(cmCar* c, int k, const double target[2]) {
  double* st[2];
  cm_tireSetTread(&c->tires, k, st);
  cm_vhclTreadHold(&c->v, k, st, target, 1e-9);
  cm_tireSetTreadSet(&c->tires, k);
}

static int carStart(void* self, char* err, size_t nerr) {
  cmCar* c = self;
  cm_tireSetPrepare(&c->tires, 4);     /* the parameters are final now */
  /* the initial steering angle as a position, at rest: no rack speed or acceleration from
   * a jump out of zero (with them a car starting with the wheels turned never settled) */
  steering(c, c->v.dt);
  c->q1prev[1] = 0;
  for (int k = 0; k < 2; k++) c->v.in.qd1[k] = c->v.in.qdd1[k] = 0;
  /* the loaded coordinates by Newton, the tread pre-stress that holds the tire offsets,
   * Newton again for the little that changed, then damped steps for what is left */
  int nn = cm_vhclStatic(&c->v, 30, 1e-12);
  /* the yaw moment of the aligning-torque offsets is held by a lateral force couple of the
   * axles, +dy on each front tire and -dy on each rear one: 2 dy (x_f - x_r) against the
   * residual yaw moment f[5] (the forces' sum stays zero) */
  double dy = 0.0, lx = c->v.p.wheel[CM_FL].pos0[0] - c->v.p.wheel[CM_RL].pos0[0];
  for (int round = 0; round < 3 && nn >= 0; round++) {
    for (int k = 0; k < 4; k++) {
      double target[2] = {0.0, k < 2 ? dy : -dy};
      tirePrestress(c, k, target);
    }
    carLoads(c);                       /* the compliance sees the static loads */
    int n2 = cm_vhclStatic(&c->v, 30, 1e-12);
    nn = n2 < 0 ? n2 : nn + n2;
    if (lx > 0) dy -= c->v.o.f[5] / (2.0 * lx);
  }
  c->staticIter = nn;
  int n = cm_vhclSettle(&c->v, 20000, 1e-8);
  c->settleSteps = n;
  if (n < 0) { snprintf(err, nerr, "the car does not settle to a static equilibrium in 20 s"); return -1; }
  carLoads(c);
  c->v.s.u[0] = c->v0;
  for (int k = 0; k < 4; k++) {
    double re = cm_tireSetRollRadius(&c->tires, k, c->v.o.fz[k]);
    c->v.s.om[k] = re > 0 ? c->v0 / re : 0;
    cm_tireSetRelax(&c->tires, k);
  }
  if (c->hasPt) {
    cm_ptSetRolling(&c->pt, c->v.s.om, c->dmGear ? *c->dmGear : c->initGear);
    /* "Kl50=0" in the first maneuver: no automatic start, the engine stands until the
     * maneuver cranks it (Kl50=1); a car rolling at the start keeps it turning with the
     * driveline, off */
    if (c->dmAutoStart && !*c->dmAutoStart) cm_ptSetOff(&c->pt);
  }
  if (cm_vhclEval(&c->v) < 0) { snprintf(err, nerr, "the mass matrix is not positive definite"); return -1; }
  outputs(c);
  return 0;
}

static int carCalc(void* self, const cmStepCtx* ctx) {
  cmCar* c = self;
  c->v.dt = ctx->dt;
  steering(c, ctx->dt);
  if (brakes(c) < 0) {
    snprintf(ctx->err, ctx->nerr, "the brake inputs are not finite");
    return -1;
  }
  if (cm_vhclStep(&c->v) < 0) {
    snprintf(ctx->err, ctx->nerr, "the equations of motion failed (mass matrix not positive "
             "definite, or the powertrain step failed)");
    return -1;
  }
  c->distance += ctx->dt * c->vabs;
  outputs(c);
  carLoads(c);
  return 0;
}

static void* carCreate(const double* prm, char* err, size_t nerr) {
  (void)prm;
  snprintf(err, nerr, "a car is built from its files (parser/build_car.c)");
  return NULL;
}

static void carDestroy(void* self) { cm_carFree(self); }

const cmKind cm_kindCar = {"Car", NULL, 0, "multibody car (chapters 4-7, 10)", carCreate, carReg,
                           carStart, carCalc, carDestroy};
static const cmKind* const carKinds[] = {&cm_kindCar, NULL};
const cmFamily cm_familyVehicle = {"Vehicle", CM_SLOT_VEHICLE, carKinds};
