/* test_car.c - the demo car built from its files (data/), checked against statics and
 * a coast-down derived by hand from the vehicle and tire parameters */
#include <stdlib.h>
#include <string.h>

#include "dva.h"
#include "lib_car.h"
#include "test.h"

/* sum of wheel loads = weight; front share from the moment balance about the rear axle */
static void static_loads(void) {
  /* a symmetric variant: the driver's trim load on the centre line */
  const char* vset[] = {"TrimLoad.0.pos", "1.30 0 0.55", NULL};
  const char* tset[] = {"DrivMan.Init.Velocity", "0", NULL};
  Rig r;
  ENSURE(rig(&r, vset, tset) == 0);
  cmCar* c = r.car;
  /* masses and x positions straight from the file */
  static const char* const w[4] = {"fl", "fr", "rl", "rr"};
  double m = rigNum(r.veh, "Body.mass", 0), mx = m * rigNum(r.veh, "Body.pos", 0);
  double mt = rigNum(r.veh, "TrimLoad.0.mass", 0);
  m += mt;
  mx += mt * 1.30;
  for (int k = 0; k < 4; k++) {
    char km[64], kw[64], kp[64];
    snprintf(km, sizeof km, "WheelCarrier.%s.mass", w[k]);
    snprintf(kw, sizeof kw, "Wheel.%s.mass", w[k]);
    snprintf(kp, sizeof kp, "WheelCarrier.%s.pos", w[k]);
    double mk = rigNum(r.veh, km, 0) + rigNum(r.veh, kw, 0);
    m += mk;
    mx += mk * rigNum(r.veh, kp, 0);
  }
  double g = 9.81, xf = rigNum(r.veh, "WheelCarrier.fl.pos", 0), xr = rigNum(r.veh, "WheelCarrier.rl.pos", 0);
  double ffront = m * g * (mx / m - xr) / (xf - xr);
  double sum = c->v.o.fz[0] + c->v.o.fz[1] + c->v.o.fz[2] + c->v.o.fz[3];
  ENSURE_NEAR(sum, m * g, 1e-3 * m * g);
  ENSURE_NEAR(c->v.o.fz[0] + c->v.o.fz[1], ffront, 5e-3 * ffront);
  ENSURE_NEAR(c->v.o.fz[0], c->v.o.fz[1], 1e-4 * ffront);
  ENSURE_NEAR(c->v.o.fz[2], c->v.o.fz[3], 1e-4 * ffront);
  /* parked (the park brake on the rear wheels) it stays put: one second later nothing has
   * moved (free wheels would let the MF force offsets SHx/SVx roll it slowly) */
  static double park = 1.0;
  c->dmBrakePark = &park;
  double z0 = c->tz;
  for (int i = 0; i < 1000; i++) ENSURE(cm_simStep(r.sim) == CM_SIM_RUNNING);
  ENSURE_NEAR(c->tz, z0, 1e-4);               /* 0.1 mm: the tires settle their own states */
  ENSURE(fabs(c->vx) < 1e-4);
  rigFree(&r);
}

/* free wheels at rest (neutral, no brake): the tread's low-speed damping made the explicit
 * spin step alternate and grow (factor -2.4 a step: +-2 kN of Fx and +-0.4 rad/s from one
 * step to the next, found on a parked trailer); cm_vhclSpinInertia takes the tire slope
 * implicitly where it must. Now no step changes a tire force by more than 0.05 N (measured
 * 4e-4 N; it was 4 kN, and 68 N while the force slope was a secant through the origin, which
 * vanishes where the MF offsets put Fx = 0 at kappa' != 0), and the wheels roll with the car
 * (the MF offsets move it slowly: 5e-4 m/s after 2 s) */
static void free_wheels_at_rest(void) {
  const char* tset[] = {"DrivMan.Init.Velocity", "0", "DrivMan.Init.GearNo", "0", NULL};
  Rig r;
  ENSURE(rig(&r, NULL, tset) == 0);
  cmCar* c = r.car;
  double fx0[4] = {0, 0, 0, 0}, dmax = 0, wmax = 0;
  for (int i = 0; i < 2000; i++) {
    ENSURE(cm_simStep(r.sim) == CM_SIM_RUNNING);
    for (int k = 0; k < 4; k++) {
      if (i >= 1000 && fabs(c->Fx[k] - fx0[k]) > dmax) dmax = fabs(c->Fx[k] - fx0[k]);
      if (i >= 1000 && fabs(c->wspd[k]) > wmax) wmax = fabs(c->wspd[k]);
      fx0[k] = c->Fx[k];
    }
  }
  ENSURE(dmax < 0.05);
  ENSURE(wmax < 0.01);
  ENSURE(fabs(c->vx) < 0.003);
  for (int k = 0; k < 4; k++) ENSURE_NEAR(c->wspd[k] * 0.3, c->vx, 0.005);   /* rolling with it */
  rigFree(&r);
}

/* compliance in the car (spec 5.4): a toe (rz) coefficient on the vertical wheel-centre
 * force, CoeffConstFr1, left parameters projected to the right (rz mirrors). At rest the
 * wheel-centre force is the static wheel load, so the toe change of each front wheel is
 * c times its load: exactly c Fz of the load the compliance saw, and c times the statics
 * share within 0.5 % (the statics of static_loads); Car.Toe (DIN) is symmetric */
static void compliance_static(void) {
  const double cz = 2e-6;   /* [rad/N] */
  const char* tset[] = {"DrivMan.Init.Velocity", "0", NULL};
  Rig r0, r1;
  ENSURE(rig(&r0, NULL, tset) == 0);
  const char* vset[] = {"SuspF.Com.N", "1", "SuspF.Com.0.Kind", "CoeffConstFr1",
                        "SuspF.Com.0.ValidSide", "left+right", "SuspF.Com.0.InputSide", "left",
                        "SuspF.Com.0.L.Data.Name", "rz", "SuspF.Com.0.L.Frc.z", "2e-6", NULL};
  ENSURE(rig(&r1, vset, tset) == 0);
  cmCar *a = r0.car, *b = r1.car;
  ENSURE(b->hasCompliance && !a->hasCompliance);
  for (int k = 0; k < 2; k++) {
    /* rz = c Fz on the left turns the wheel's nose to the left, mirrored on the right to
     * the right: toe-out on both, so the DIN toe (Car.Toe, toe-in positive) drops by c Fz
     * on both. The load the model used: the tire force on the wheel, z in Fr1 (1e-4: the
     * bump steer of the two cars differs a little, their wheel compressions do) */
    double dtoe = b->toe[k] - a->toe[k];
    ENSURE_NEAR(dtoe, -cz * b->kcLoad[k].f[2], 1e-4 * fabs(dtoe));
    ENSURE_NEAR(b->kcLoad[k].f[2], b->v.o.fz[k], 1e-3 * b->v.o.fz[k]);
    ENSURE(fabs(dtoe) > 0.004);           /* ~2.7 kN: 5 mrad, well above noise */
  }
  /* the statics: both front loads together as the moment balance gives them */
  double want = -cz * (a->v.o.fz[0] + a->v.o.fz[1]);
  ENSURE_NEAR((b->toe[0] - a->toe[0]) + (b->toe[1] - a->toe[1]), want, -5e-3 * want);
  /* the rear has no compliance */
  ENSURE_NEAR(b->toe[2], a->toe[2], 1e-9);
  /* the carrier quantities (Car.C<pos>.*): the rz by compliance is the rz the load gave,
   * the contact points lie on the flat ground, the wheel centres the loaded radius
   * R0 - Fz / cz away from them along the wheel plane, which leans by the inclination:
   * height (R0 - Fz / cz) cos(gamma) (the tires' radial damping is idle at rest) */
  for (int k = 0; k < 4; k++) {
    double rzc = k < 2 ? ((k == 0 ? 1 : -1) * cz * b->kcLoad[k].f[2]) : 0;
    ENSURE_NEAR(b->ccom[k][5], rzc, 1e-4 * fabs(rzc) + 1e-12);
    ENSURE_NEAR(b->v.o.P0[k][2], 0, 1e-9);
    const cmVhclWheelPrm* w = &b->v.p.wheel[k];
    ENSURE_NEAR(b->v.o.wc0[k][2], (w->R0 - b->v.o.fz[k] / w->cz) * cos(b->incl[k]), 1e-8);
  }
  /* stable at rest with the park brake: one second later the car has not moved and the
   * toe still follows its load (which moves by ~20 N as the treads find their states again
   * after the start resets them; see static_loads) */
  static double park = 1.0;
  b->dmBrakePark = &park;
  double t0 = b->toe[0];
  for (int i = 0; i < 1000; i++) ENSURE(cm_simStep(r1.sim) == CM_SIM_RUNNING);
  ENSURE(fabs(b->vx) < 1e-4);
  ENSURE_NEAR(b->toe[0], t0, 0.02 * fabs(t0));
  ENSURE_NEAR(b->toe[0] - a->toe[0], -cz * b->kcLoad[0].f[2], 0.02 * fabs(t0));
  rigFree(&r0);
  rigFree(&r1);
}

/* lateral-force compliance steer in a turn: DemoCar at 80 km/h (the DemoRun start), a
 * 30 deg steering wheel angle held, with a toe-out coefficient on the front wheels' lateral
 * force. After 4 s, near steady state: on each front wheel the compliance part of the toe
 * (total minus the kinematic toe at the same compressions and rack travel) is c_y times the
 * lateral wheel-centre force it saw. On the right both Fy and rz mirror, so the relation
 * keeps its sign there (a lateral force to the left turns both wheels to the right); the
 * car understeers more, so its yaw rate is lower */
static void compliance_cornering(void) {
  const double cy = -2e-6;   /* [rad/N]: the wheel steers away from its force (understeer) */
  Rig r0, r1;
  ENSURE(rig(&r0, NULL, NULL) == 0);
  const char* vset[] = {"SuspF.Com.N", "1", "SuspF.Com.0.Kind", "CoeffConstFr1",
                        "SuspF.Com.0.ValidSide", "left+right", "SuspF.Com.0.InputSide", "left",
                        "SuspF.Com.0.L.Data.Name", "rz", "SuspF.Com.0.L.Frc.y", "-2e-6", NULL};
  ENSURE(rig(&r1, vset, NULL) == 0);
  static const double ang = 30 * 3.14159265358979323846 / 180;
  r0.car->dmSteerAng = r1.car->dmSteerAng = &ang;
  for (int i = 0; i < 4000; i++) {
    ENSURE(cm_simStep(r0.sim) == CM_SIM_RUNNING);
    ENSURE(cm_simStep(r1.sim) == CM_SIM_RUNNING);
  }
  cmCar *a = r0.car, *b = r1.car;
  for (int k = 0; k < 2; k++) {
    cmKcOut kin;
    ENSURE(cm_kcEval(&b->kc[k], b->v.s.q0[k], b->v.in.q1[k], NULL, &kin) == 0);
    double dtoe = b->v.o.kc[k].r[2] - kin.r[2];   /* rz, Fr1 */
    double fy = b->kcLoad[k].f[1];
    ENSURE(fabs(fy) > 300);                   /* a real cornering load (ay ~ 3.6 m/s^2) */
    ENSURE_NEAR(dtoe, cy * fy, 2e-3 * fabs(dtoe));
  }
  /* turning left: the lateral forces point left (+y), both front wheels turn right */
  ENSURE(b->kcLoad[0].f[1] > 0 && b->kcLoad[1].f[1] > 0);
  ENSURE(a->yawrate > 0.1 && b->yawrate < 0.97 * a->yawrate);
  rigFree(&r0);
  rigFree(&r1);
}

/* the torque path of the compliance loads: braking at 80 km/h, a wind-up coefficient (ry per
 * My at the wheel centre) on the front wheels. The wheel-centre torque about y is mostly the
 * brake force's lever: the contact lies r_l (the centre's height over it) below the centre,
 * r = (0, 0, -r_l), so (r x F)_y = r_z Fx - r_x Fz = -r_l Fx (> 0 braking); the tire's own
 * My (rolling resistance) and the small x offset of the contact are the 3 % left. The
 * compliance ry is c My of that load */
static void compliance_braking(void) {
  const double c = 1e-5;   /* [rad/Nm] */
  const char* vset[] = {"SuspF.Com.N", "1", "SuspF.Com.0.Kind", "CoeffConstFr1",
                        "SuspF.Com.0.ValidSide", "left+right", "SuspF.Com.0.InputSide", "left",
                        "SuspF.Com.0.L.Data.Name", "ry", "SuspF.Com.0.L.Trq.y", "1e-5", NULL};
  Rig r;
  ENSURE(rig(&r, vset, NULL) == 0);
  static const double pedal = 0.3;
  r.car->dmBrake = &pedal;
  for (int i = 0; i < 1500; i++) ENSURE(cm_simStep(r.sim) == CM_SIM_RUNNING);
  cmCar* b = r.car;
  ENSURE(b->ax < -2.0);                        /* really braking */
  for (int k = 0; k < 2; k++) {
    const cmKcLoad* L = &b->kcLoad[k];
    double rl = b->v.o.wc0[k][2] - b->v.o.P0[k][2];
    ENSURE(L->f[0] < -500);
    /* the lever of the brake force, and the rolling resistance and tire Mx/Mz aside */
    ENSURE_NEAR(L->m[1], -rl * L->f[0], 0.03 * fabs(rl * L->f[0]));
    ENSURE_NEAR(b->ccom[k][4], c * L->m[1], 2e-3 * fabs(c * L->m[1]));
  }
  rigFree(&r);
}

/* coast-down: m_eff a = -(D + sum QSY1 R0 Fz / r_l) with the drag
 * D = rho/2 v^2 A cx (Aero.Coeff at tau = 0), the MF rolling resistance
 * My = -QSY1 Fz R0 (QSY3 = 0 in the demo tire) carried to the ground through the loaded
 * radius r_l = R0 - Fz/cz, and the spinning wheels adding I/(r_l Re) each */
static void coast_down(void) {
  const double speeds[3] = {30, 20, 10};
  for (int s = 0; s < 3; s++) {
    char v0[32];
    snprintf(v0, sizeof v0, "%g", speeds[s] * 3.6);
    const char* tset[] = {"DrivMan.Init.Velocity", v0, NULL};
    Rig r;
    ENSURE(rig(&r, NULL, tset) == 0);
    cmCar* c = r.car;
    for (int i = 0; i < 1000; i++) ENSURE(cm_simStep(r.sim) == CM_SIM_RUNNING);   /* settle 1 s */
    double va = c->vx;
    double fsum = 0, msum = 0;
    int n = 200;
    for (int i = 0; i < n; i++) {
      ENSURE(cm_simStep(r.sim) == CM_SIM_RUNNING);
      for (int k = 0; k < 4; k++) {
        double R0 = c->tires.coef[k].UNLOADED_RADIUS, rl = R0 - c->v.o.fz[k] / c->tires.coef[k].VERTICAL_STIFFNESS;
        double re = c->vx / c->wspd[k];
        fsum += c->tires.coef[k].QSY1 * R0 * c->v.o.fz[k] / rl / n;
        msum += c->v.p.wheel[k].Ispin / (rl * re) / n;
      }
    }
    double vb = c->vx, v = 0.5 * (va + vb);
    double a = (vb - va) / (n * 0.001);
    double m = c->v.p.mass;
    for (int k = 0; k < 4; k++) m += c->v.p.wheel[k].mass;
    double D = 0.5 * c->rho * v * v * 2.1 * 0.30;
    double aexp = -(D + fsum) / (m + msum);
    ENSURE_NEAR(a, aexp, 0.01 * fabs(aexp));
    rigFree(&r);
  }
}

/* the road's friction reaches the tires: all four wheels locked, the deceleration on a
 * mu = 0.3 road is 0.3 of the one on mu = 1 (deep in the sliding region the MF curve is
 * nearly flat, so the ratio of the sliding forces is the ratio of the road frictions) */
static double lockedDecel(double mu) {
  char p[700];
  snprintf(p, sizeof p, "%s/lowmu%g", cmt_tmpdir(), mu);
  FILE* f = fopen(p, "w");
  if (!f) return -1;
  fprintf(f, "FileIdent = CarMaker-TestRun 10\nVehicle = DemoCar\nRoad.Definition:\n"
             "\tOrigin 0 0 0 0\n\tDefault 1.5 1.5 1.5 2.0 %g %g - 0 0 - 0 0\n"
             "\tStraight 1000 - - - - 0 0 0\nDrivMan.Init.Velocity = 72\n", mu, mu);
  fclose(f);
  Rig r;
  memset(&r, 0, sizeof r);
  char err[600];
  cmiDiag dg;
  cmi_diagInit(&dg);
  snprintf(err, sizeof err, "%s/..", cmt_datadir());
  double a = -1;
  if (cmi_projInit(&r.proj, err, NULL, NULL, err, sizeof err) == 0 && cmi_readFile(p, &dg, &r.tr) == 0) {
    snprintf(p, sizeof p, "%s/Vehicle/DemoCar", cmt_datadir());
    if (cmi_readFile(p, &dg, &r.veh) == 0) {
      cmi_set(r.veh, "PowerTrain.Kind", "none");
      cmi_set(r.veh, "Brake.System.pWB2Trq", "100 100 100 100");
      cmSimConfig cfg = {0.001, 0, 0};
      static double pedal = 1.0;
      if (cmi_buildCar(r.veh, r.tr, &r.proj, NULL, 0.001, &r.car, &dg) == 0 &&
          (r.sim = cm_simNew(&cfg, err, sizeof err)) != NULL &&
          cm_simAddInstance(r.sim, &cm_familyVehicle, &cm_kindCar, r.car, "", err, sizeof err) == 0 &&
          cm_simStart(r.sim, err, sizeof err) == 0) {
        r.car->dmBrake = &pedal;
        for (int i = 0; i < 500; i++) cm_simStep(r.sim);          /* the wheels lock */
        double v0 = r.car->vx;
        for (int i = 0; i < 500; i++) cm_simStep(r.sim);
        a = (v0 - r.car->vx) / 0.5;
      }
    }
  }
  if (dg.nerr) fprintf(stderr, "%s", cmi_diagText(&dg));
  cmi_diagFree(&dg);
  rigFree(&r);
  return a;
}

static void road_friction(void) {
  double a1 = lockedDecel(1.0), a03 = lockedDecel(0.3);
  ENSURE(a1 > 5 && a03 > 0);
  if (getenv("CMT_VERBOSE")) fprintf(stderr, "  locked: a(mu 1) = %g, a(mu 0.3) = %g m/s^2\n", a1, a03);
  ENSURE_NEAR(a03 / a1, 0.3, 0.05 * 0.3);
}

/* quantities registered as the storage of the equations of motion (carReg: Car.Fz<pos>,
 * Car.C<pos>.GenFrc0, .C.t_0.*, .P.t_0.*) behave under DVA as the copies did: a write at the
 * DM access point (before the car's step) is overwritten by the step and moves nothing, a
 * write at IO_Out (after it) shows until the next step and moves nothing either. Two rigs
 * side by side, one with the writes: the states stay equal bit for bit, the quantities read
 * the written value exactly while an IO_Out write lasts and the other rig's value otherwise */
static void alias_dva(void) {
  Rig a, b;
  ENSURE(rig(&a, NULL, NULL) == 0);
  ENSURE(rig(&b, NULL, NULL) == 0);
  static const char* const name[] = {"Car.FzFL", "Car.CFR.GenFrc0", "Car.CRL.C.t_0.z",
                                     "Car.CRR.P.t_0.x", "Car.FzRR", "Car.CFL.C.t_0.x"};
  enum { NQ = sizeof name / sizeof name[0], NW = 50 };
  int ia[NQ], ib[NQ];
  for (int q = 0; q < NQ; q++) {
    ia[q] = cm_dictFind(cm_simDict(a.sim), name[q]);
    ib[q] = cm_dictFind(cm_simDict(b.sim), name[q]);
    ENSURE(ia[q] >= 0 && ib[q] >= 0);
    /* even: at DM, odd: at IO_Out; values no step produces */
    ENSURE(cm_dvaWrite(cm_simDva(b.sim), ib[q], CM_DVA_ABS, 1234.5 + q, 0, NW, 0,
                       q % 2 ? CM_DVA_IO_OUT : CM_DVA_DM) == CM_DVA_OK);
  }
  /* the storage is the equations' (a write to the quantity is a write to v.o) */
  ENSURE(cm_qGet(cm_simDict(a.sim), ia[0]) == a.car->v.o.fz[0]);
  for (int i = 0; i < 3 * NW; i++) {
    ENSURE(cm_simStep(a.sim) == CM_SIM_RUNNING);
    ENSURE(cm_simStep(b.sim) == CM_SIM_RUNNING);
    ENSURE(memcmp(&a.car->v.s, &b.car->v.s, sizeof a.car->v.s) == 0);
    ENSURE(memcmp(&a.car->pt.om, &b.car->pt.om, sizeof a.car->pt.om) == 0);
    for (int q = 0; q < NQ; q++) {
      double va = cm_qGet(cm_simDict(a.sim), ia[q]), vb = cm_qGet(cm_simDict(b.sim), ib[q]);
      if (q % 2 && i < NW) ENSURE(vb == 1234.5 + q);
      else ENSURE(memcmp(&va, &vb, sizeof va) == 0);
    }
  }
  rigFree(&a);
  rigFree(&b);
}

const cmtTest test_car[] = {
    {"car.road_friction", road_friction},
    {"car.static_loads", static_loads},
    {"car.free_wheels_at_rest", free_wheels_at_rest},
    {"car.compliance_static", compliance_static},
    {"car.compliance_cornering", compliance_cornering},
    {"car.compliance_braking", compliance_braking},
    {"car.coast_down", coast_down},
    {"car.alias_dva", alias_dva},
    {NULL, NULL},
};
