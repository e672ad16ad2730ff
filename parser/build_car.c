/* build_car.c - the car from its files */
#include "build_car.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "read_aero.h"
#include "read_brake.h"
#include "read_kc.h"
#include "read_pt.h"
#include "road45.h"
#include "read_steer.h"
#include "read_susp.h"
#include "tir.h"
#include "tire_kind.h"
#include "tire_rt_read.h"

static const char* const WPOS[4] = {"fl", "fr", "rl", "rr"};

typedef cmiPart Part;

/* Body.I and TrimLoad.N.I: "Ixx Iyy Izz" or "Ixx Iyy Izz Ixy Ixz Iyz" */
int cmi_readInertia(cmiFile* f, const char* key, double I[3][3], cmiDiag* dg) {
  double v[6];
  int n;
  memset(I, 0, 9 * sizeof(double));
  int rc = cmi_getNums(f, key, 6, v, &n, dg);
  if (rc <= 0) return rc;
  if (n != 3 && n != 6) {
    cmi_entryError(f, cmi_find(f, key), dg, "expected 3 or 6 values, got %d", n);
    return -1;
  }
  I[0][0] = v[0];
  I[1][1] = v[1];
  I[2][2] = v[2];
  if (n == 6) {
    I[0][1] = I[1][0] = v[3];
    I[0][2] = I[2][0] = v[4];
    I[1][2] = I[2][1] = v[5];
  }
  return 1;
}

/* the combined mass, centre and inertia about that centre (parallel axis theorem) */
void cmi_combineParts(const cmiPart* p, int n, cmiPart* out) {
  memset(out, 0, sizeof *out);
  for (int i = 0; i < n; i++) {
    out->m += p[i].m;
    for (int k = 0; k < 3; k++) out->p[k] += p[i].m * p[i].p[k];
  }
  for (int k = 0; k < 3; k++) out->p[k] /= out->m;
  for (int i = 0; i < n; i++) {
    double d[3] = {p[i].p[0] - out->p[0], p[i].p[1] - out->p[1], p[i].p[2] - out->p[2]};
    double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        out->I[a][b] += p[i].I[a][b] + p[i].m * ((a == b ? dd : 0.0) - d[a] * d[b]);
  }
}

int cmi_readLoads(cmiFile* f, const char* fmt, cmiPart* parts, int* np, int max, cmiDiag* dg) {
  int bad = 0;
  for (int i = 0; i < 10 && *np < max; i++) {
    char km[64], kp[64], ki[64];
    snprintf(km, sizeof km, "%s.%d.mass", fmt, i);
    snprintf(kp, sizeof kp, "%s.%d.pos", fmt, i);
    snprintf(ki, sizeof ki, "%s.%d.I", fmt, i);
    double m;
    int rc = cmi_getDbl(f, km, 0, &m, dg);
    if (rc < 0) { bad = 1; continue; }
    if (rc == 0 || m == 0) continue;
    Part* p = &parts[*np];
    memset(p, 0, sizeof *p);
    p->m = m;
    if (cmi_getVec(f, kp, 3, NULL, p->p, dg) < 0 || cmi_readInertia(f, ki, p->I, dg) < 0) bad = 1;
    if (m < 0) { cmi_entryError(f, cmi_find(f, km), dg, "mass must not be negative"); bad = 1; }
    (*np)++;
  }
  return bad ? -1 : 0;
}

static int massGeometry(cmiFile* veh, cmiFile* tr, cmCar* c, cmiDiag* dg) {
  Part parts[24];
  int np = 1, bad = 0;
  memset(&parts[0], 0, sizeof parts[0]);
  if (cmi_reqDbl(veh, "Body.mass", &parts[0].m, dg) < 0) bad = 1;
  if (cmi_getVec(veh, "Body.pos", 3, NULL, parts[0].p, dg) < 0) bad = 1;
  if (cmi_readInertia(veh, "Body.I", parts[0].I, dg) < 0) bad = 1;
  if (cmi_readLoads(veh, "TrimLoad", parts, &np, 24, dg) < 0) bad = 1;
  if (tr && cmi_readLoads(tr, "VehicleLoad", parts, &np, 24, dg) < 0) bad = 1;
  if (bad || !(parts[0].m > 0)) return -1;
  Part all;
  cmi_combineParts(parts, np, &all);
  c->v.p.mass = all.m;
  memcpy(c->v.p.com, all.p, sizeof all.p);
  memcpy(c->v.p.I, all.I, sizeof all.I);
  c->v.p.g = 9.81;
  return 0;
}

static int wheels(cmiFile* veh, cmCar* c, cmiDiag* dg) {
  int bad = 0;
  for (int k = 0; k < 4; k++) {
    cmVhclWheelPrm* w = &c->v.p.wheel[k];
    char key[64];
    double mc = 0, mw = 0, pc[3] = {0, 0, 0}, Ic[3] = {0, 0, 0}, Iw[3] = {0, 0, 0};
    snprintf(key, sizeof key, "WheelCarrier.%s.mass", WPOS[k]);
    if (cmi_getDbl(veh, key, 0, &mc, dg) < 0) bad = 1;
    snprintf(key, sizeof key, "WheelCarrier.%s.pos", WPOS[k]);
    int hasPos = cmi_getVec(veh, key, 3, NULL, pc, dg);
    if (hasPos < 0) bad = 1;
    snprintf(key, sizeof key, "WheelCarrier.%s.I", WPOS[k]);
    if (cmi_getVec(veh, key, 3, NULL, Ic, dg) < 0) bad = 1;
    snprintf(key, sizeof key, "Wheel.%s.mass", WPOS[k]);
    if (cmi_getDbl(veh, key, 0, &mw, dg) < 0) bad = 1;
    snprintf(key, sizeof key, "Wheel.%s.I", WPOS[k]);
    if (cmi_getVec(veh, key, 3, NULL, Iw, dg) < 0) bad = 1;
    /* the wheel centre: Wheel.<pos>.pos if given, else the carrier's position */
    snprintf(key, sizeof key, "Wheel.%s.pos", WPOS[k]);
    int hasW = cmi_getVec(veh, key, 3, pc, w->pos0, dg);
    if (hasW < 0) bad = 1;
    if (hasPos == 0 && hasW == 0) {
      cmi_error(dg, veh->path, 0, key, "missing: the wheel centre needs Wheel.%s.pos or "
                "WheelCarrier.%s.pos", WPOS[k], WPOS[k]);
      bad = 1;
    }
    w->mass = mc + mw;
    for (int i = 0; i < 3; i++) w->I[i] = Ic[i] + Iw[i];
    w->Ispin = Iw[1] > 0 ? Iw[1] : 1.0;
    w->side = (k & 1) ? CM_TIRE_RIGHT : CM_TIRE_LEFT;
    if (!(w->mass > 0)) {
      cmi_error(dg, veh->path, 0, key, "the mass of carrier and wheel %s must be positive", WPOS[k]);
      bad = 1;
    }
  }
  return bad ? -1 : 0;
}

/* one wheel's tire from its file: MF 5.2 (.tir or MF52 infofile) or RT-Tire (10.3) */
int cmi_wheelTireLoad(cmiWheelTire* w, const char* path, cmiDiag* dg) {
  cmiFile* f = cmi_tireReadInfo(path);
  int kind = cmi_tireKind(f, dg);
  int rc = -1;
  if (kind < 0) {
    /* TameTire, TASS_MF, ...: the message is out */
  } else if (kind == CMI_TIRE_RT) {
    cmTireRTCfg rcfg;
    rc = cmi_tireRTFromInfo(f, w->trtp, &rcfg, dg);
    if (rc == 0) {
      *w->tkind = 1;
      rcfg.transient = 1;
      cm_tireRTInit(w->trt, w->trtp, &rcfg);
    }
  } else {
    cmTireMF52Cfg cfg;
    if (f) {
      cm_tireMF52Defaults(w->tcoef);
      cm_tireMF52CfgDefaults(&cfg);
      rc = cmi_tirFromInfo(f, w->tcoef, &cfg, dg);
    } else {
      rc = cmi_tirLoad(path, w->tcoef, &cfg, dg);
    }
    if (rc == 0) {
      cfg.transient = 1;
      cm_tireMF52Init(w->tire, w->tcoef, &cfg);
    }
  }
  cmi_free(f);
  return rc;
}

/* wheel k takes the tire already read for wheel j (the same file): MF coefficients are
 * copied, RT-Tire tables are shared (wheel j owns them) */
void cmi_wheelTireShare(cmiWheelTire* k, const cmiWheelTire* j) {
  *k->tkind = *j->tkind;
  if (*j->tkind == 1) {
    cm_tireRTInit(k->trt, j->trtp, &j->trt->cfg);
    *k->tkind = 2;
  } else {
    *k->tcoef = *j->tcoef;
    cm_tireMF52Init(k->tire, k->tcoef, &j->tire->cfg);
  }
}

int cmi_wheelTireMount(cmiWheelTire* w, int side, cmVhclWheelPrm* wp, const char* path, cmiDiag* dg) {
  if (*w->tkind != 0) {
    const cmTireRTPar* rp = w->trt->p;
    w->trt->cfg.side = side;
    wp->R0 = rp->nomRadius > 0 ? rp->nomRadius : rp->kinRollRadius;
    wp->cz = rp->radialStiffness;
    wp->dz = rp->radialDamping;
  } else {
    w->tire->cfg.side = side;
    wp->R0 = w->tcoef->UNLOADED_RADIUS;
    wp->cz = w->tcoef->VERTICAL_STIFFNESS;
    wp->dz = w->tcoef->VERTICAL_DAMPING;
  }
  if (!(wp->R0 > 0) || !(wp->cz > 0)) {
    cmi_error(dg, path, 0, "VERTICAL_STIFFNESS", "the tire needs UNLOADED_RADIUS and "
              "VERTICAL_STIFFNESS > 0");
    return -1;
  }
  return 0;
}

static cmiWheelTire carWheel(cmCar* c, int k) {
  cmiWheelTire w = {&c->tires.kind[k], &c->tires.coef[k], &c->tires.mf[k], &c->tires.rtp[k], &c->tires.rt[k]};
  return w;
}

static int loadTire(cmCar* c, int k, const char* path, cmiDiag* dg) {
  cmiWheelTire w = carWheel(c, k);
  return cmi_wheelTireLoad(&w, path, dg);
}

static void shareTire(cmCar* c, int k, int j) {
  cmiWheelTire wk = carWheel(c, k), wj = carWheel(c, j);
  cmi_wheelTireShare(&wk, &wj);
}

static int tires(cmiFile* veh, cmiFile* tr, const cmiProject* proj, cmCar* c, cmiDiag* dg) {
  int bad = 0, loaded[4] = {0, 0, 0, 0};
  char paths[4][CMI_PATHMAX];
  for (int k = 0; k < 4; k++) {
    char key[32];
    snprintf(key, sizeof key, "Tire.%d", k);
    const char* name = "";
    cmiFile* from = tr;
    if (tr) cmi_getStr(tr, key, "", &name, dg);
    if (!name[0]) { from = veh; cmi_getStr(veh, key, "", &name, dg); }
    if (!name[0]) {
      cmi_error(dg, veh->path, 0, key, "no tire for wheel %s (neither TestRun nor vehicle names one)",
                WPOS[k]);
      bad = 1;
      continue;
    }
    char path[CMI_PATHMAX], tried[4096];
    if (cmi_resolve(proj, "Tire", name, path, sizeof path, tried, sizeof tried) < 0) {
      cmi_entryError(from, cmi_find(from, key), dg, "cannot find Tire '%s' (tried: %s)", name, tried);
      bad = 1;
      continue;
    }
    cmVhclWheelPrm* w = &c->v.p.wheel[k];
    /* four wheels usually name one file: read it once */
    snprintf(paths[k], sizeof paths[k], "%s", path);
    int j = 0;
    while (j < k && !(loaded[j] && strcmp(paths[j], path) == 0)) j++;
    if (j < k) shareTire(c, k, j);
    else if (loadTire(c, k, path, dg) < 0) { bad = 1; continue; }
    loaded[k] = 1;
    /* mounted on this side (the model mirrors a tire fitted for the other one) */
    cmiWheelTire wt = carWheel(c, k);
    if (cmi_wheelTireMount(&wt, (k & 1) ? CM_TIRE_RIGHT : CM_TIRE_LEFT, w, path, dg) < 0) bad = 1;
  }
  return bad ? -1 : 0;
}

static int suspension(cmiFile* veh, const cmiProject* proj, cmCar* c, cmiDiag* dg) {
  int bad = 0;
  static const char* const axle[2] = {"SuspF", "SuspR"};
  for (int k = 0; k < 4; k++)
    if (cmi_kcRead(veh, proj, axle[k / 2], (k & 1) ? 2 : 1, &c->kc[k], dg) < 0) bad = 1;
  for (int a = 0; a < 2; a++) {
    cmiSuspForces sf;
    if (cmi_readSuspForces(veh, axle[a], &sf, dg) < 0) { bad = 1; continue; }
    c->spring[a] = sf.spring;
    c->damper[a] = sf.damper;
    c->buffer[a] = sf.buffer;
    c->stabi[a] = sf.stabi;
    sf.spring = NULL;
    sf.damper = NULL;
    sf.buffer = NULL;
    sf.stabi = NULL;
    cmi_suspForcesFree(&sf);
  }
  return bad ? -1 : 0;
}

static int others(cmiFile* veh, cmiFile* tr, const cmiProject* proj, cmCar* c, cmiDiag* dg) {
  int bad = 0;
  double wb = c->v.p.wheel[0].pos0[0] - c->v.p.wheel[2].pos0[0];
  int ra = cmi_aeroRead(veh, wb, &c->aero, dg);
  if (ra < 0) bad = 1;
  c->hasAero = ra > 0;
  cmiAeroEnv env;
  memset(&env, 0, sizeof env);
  env.rho = 1.205;
  if (tr && cmi_aeroEnvRead(tr, &env, dg) < 0) bad = 1;
  c->rho = env.rho;
  cmi_aeroEnvWind(&env, c->v.in.wind);
  if (cmi_has(veh, "Steering.Kind")) {
    if (cmi_steerRead(veh, &c->steer, dg) < 0) bad = 1;
    else c->hasSteer = 1;
  }
  /* the road: an embedded IPGRoad 4.5 Road.Definition; rd5 files (Road.FName) are not read
   * yet, the car then drives on flat ground */
  if (tr) {
    cmiRoad45 rd;
    int rr = cmi_road45Get(tr, &rd, dg);
    if (rr < 0) bad = 1;
    else if (rr > 0) {
      const cmiEntry* e = cmi_find(tr, "Road.Definition");
      if (cmi_road45Build(&rd, 1.0, tr->path, e ? e->line : 0, &c->road, dg) < 0) bad = 1;
    }
    if (rr != 0) cmi_road45Free(&rd);   /* a malformed definition is filled in too */
    const char* rf = "";
    cmi_getStr(tr, "Road.FName", "", &rf, dg);
    if (rf[0] && !c->road)
      cmi_warn(dg, tr->path, cmi_find(tr, "Road.FName")->line, "Road.FName",
               "road file '%s' is not supported (rd5 / IPGRoad >= 6 roads are not read): the "
               "car drives on flat ground (mu 1)",
               rf);
    /* the flattened rd5 form inside the TestRun (Road.FileIdent = IPGRoad 6.0, Road.Link...) */
    const cmiEntry* fi = cmi_find(tr, "Road.FileIdent");
    if (fi && !c->road) {
      const char* v = "";
      cmi_getStr(tr, "Road.FileIdent", "", &v, dg);
      cmi_warn(dg, tr->path, fi->line, "Road.FileIdent",
               "the flattened road '%s' (Road.Link... keys) is not supported: the car drives on "
               "flat ground (mu 1)",
               v);
    }
  }
  /* the powertrain (chapter 8) */
  cmPtPrm pp;
  int rp = cmi_ptRead(veh, &pp, dg);
  if (rp < 0) bad = 1;
  else if (rp > 0) {
    char e[300];
    if (cm_ptCheck(&pp, e, sizeof e) < 0) {
      cmi_error(dg, veh->path, 0, "PowerTrain", "%s", e);
      cm_ptEngineFree(&pp.eng);
      bad = 1;
    } else {
      cm_ptInit(&c->pt, &pp);
      c->hasPt = 1;
    }
  }
  if (tr) {
    long g = 0;
    if (cmi_getInt(tr, "DrivMan.Init.GearNo", 0, &g, dg) < 0) bad = 1;
    c->initGear = (int)g;
  }
  /* the brake system (chapter 9); HydESP parameter sets come from Data/Misc */
  int rb = cmi_brakeRead(veh, proj, &c->brake, dg);
  if (rb < 0) bad = 1;
  c->hasBrake = rb > 0;
  cm_brakeIFInit(&c->brakeIF);
  /* initial speed: DrivMan.Init.Velocity (old) or DrivMan.Man.Start.Velocity (new), km/h
   * unless DrivMan.SpeedUnit says m/s */
  if (tr) {
    double v = 0;
    const char* unit;
    cmi_getStr(tr, "DrivMan.SpeedUnit", "kmh", &unit, dg);
    if (cmi_getDbl(tr, "DrivMan.Init.Velocity", 0, &v, dg) < 0) bad = 1;
    if (v == 0 && cmi_getDbl(tr, "DrivMan.Man.Start.Velocity", 0, &v, dg) < 0) bad = 1;
    c->v0 = strcmp(unit, "ms") == 0 ? v : v / 3.6;
  }
  return bad ? -1 : 0;
}

int cmi_buildCar(cmiFile* veh, cmiFile* tr, const cmiProject* proj, const cmiOverrides* ov,
                 double dt, cmCar** out, cmiDiag* dg) {
  (void)ov;
  *out = NULL;
  cmCar* c = calloc(1, sizeof *c);
  if (!c) return -1;
  int bad = 0;
  if (massGeometry(veh, tr, c, dg) < 0) bad = 1;
  if (wheels(veh, c, dg) < 0) bad = 1;
  if (tires(veh, tr, proj, c, dg) < 0) bad = 1;
  if (suspension(veh, proj, c, dg) < 0) bad = 1;
  if (others(veh, tr, proj, c, dg) < 0) bad = 1;
  char err[300];
  if (!bad && cm_vhclCheck(&c->v.p, err, sizeof err) < 0) {
    cmi_error(dg, veh->path, 0, NULL, "%s", err);
    bad = 1;
  }
  if (bad) { cm_carFree(c); return -1; }
  c->v.dt = dt;
  c->v.in.mu = 1.0;
  cm_carBindHooks(c);
  cm_vhclPlace(&c->v, 0);
  *out = c;
  return 0;
}
