/* read_trailer.c - the trailer from its files (spec chapter 11) */
#include "read_trailer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "build_car.h"
#include "read_aero.h"

static const char* const WPOS[4] = {"fl", "fr", "rl", "rr"};
static const char* const AXLE[2] = {"SuspF", "SuspR"};

static const cmiEntry* at(cmiFile* f, const char* key) { return cmi_find(f, key); }

/* a number that must be >= lo (or > lo with strict) */
static int getMin(cmiFile* f, const char* key, double def, double lo, int strict, double* out,
                  cmiDiag* dg) {
  int rc = cmi_getDbl(f, key, def, out, dg);
  if (rc <= 0) return rc;
  if (strict ? !(*out > lo) : !(*out >= lo)) {
    cmi_entryError(f, at(f, key), dg, "must be %s %g", strict ? ">" : ">=", lo);
    return -1;
  }
  return 1;
}

static int massGeometry(cmiFile* f, cmiFile* tr, const double ref[3], cmTrailer* t, cmiDiag* dg) {
  cmiPart parts[24];
  int np = 1, bad = 0;
  memset(&parts[0], 0, sizeof parts[0]);
  if (cmi_reqDbl(f, "Body.mass", &parts[0].m, dg) < 0) bad = 1;
  else if (!(parts[0].m > 0)) {
    cmi_entryError(f, at(f, "Body.mass"), dg, "must be > 0");
    bad = 1;
  }
  if (cmi_getVec(f, "Body.pos", 3, NULL, parts[0].p, dg) < 0) bad = 1;
  if (cmi_readInertia(f, "Body.I", parts[0].I, dg) < 0) bad = 1;
  if (cmi_readLoads(f, "TrimLoad", parts, &np, 24, dg) < 0) bad = 1;
  int n0 = np;
  if (tr && cmi_readLoads(tr, "TrailerLoad", parts, &np, 24, dg) < 0) bad = 1;
  if (bad) return -1;
  for (int i = n0; i < np && t->nLoad < 3; i++, t->nLoad++) {
    t->loadMass[t->nLoad] = parts[i].m;
    for (int j = 0; j < 3; j++) t->loadPos[t->nLoad][j] = parts[i].p[j] - ref[j];
  }
  cmiPart all;
  cmi_combineParts(parts, np, &all);
  t->v.p.mass = all.m;
  for (int i = 0; i < 3; i++) t->v.p.com[i] = all.p[i] - ref[i];
  memcpy(t->v.p.I, all.I, sizeof all.I);
  t->v.p.g = 9.81;
  return 0;
}

static int wheels(cmiFile* f, const double ref[3], cmTrailer* t, cmiDiag* dg) {
  int bad = 0, nw = 2 * t->nAxle;
  for (int k = 0; k < nw; k++) {
    cmVhclWheelPrm* w = &t->v.p.wheel[k];
    char key[64];
    double mc = 0, mw = 0, pc[3] = {0, 0, 0}, Ic[3] = {0, 0, 0}, Iw[3] = {0, 0, 0}, pw[3];
    snprintf(key, sizeof key, "WheelCarrier.%s.mass", WPOS[k]);
    if (cmi_getDbl(f, key, 0, &mc, dg) < 0) bad = 1;
    snprintf(key, sizeof key, "WheelCarrier.%s.pos", WPOS[k]);
    int hasPos = cmi_getVec(f, key, 3, NULL, pc, dg);
    if (hasPos < 0) bad = 1;
    snprintf(key, sizeof key, "WheelCarrier.%s.I", WPOS[k]);
    if (cmi_getVec(f, key, 3, NULL, Ic, dg) < 0) bad = 1;
    snprintf(key, sizeof key, "Wheel.%s.mass", WPOS[k]);
    if (cmi_getDbl(f, key, 0, &mw, dg) < 0) bad = 1;
    snprintf(key, sizeof key, "Wheel.%s.I", WPOS[k]);
    if (cmi_getVec(f, key, 3, NULL, Iw, dg) < 0) bad = 1;
    snprintf(key, sizeof key, "Wheel.%s.pos", WPOS[k]);
    int hasW = cmi_getVec(f, key, 3, pc, pw, dg);
    if (hasW < 0) bad = 1;
    if (hasPos == 0 && hasW == 0) {
      cmi_error(dg, f->path, 0, key, "missing: the wheel centre needs Wheel.%s.pos or "
                "WheelCarrier.%s.pos", WPOS[k], WPOS[k]);
      bad = 1;
    }
    for (int i = 0; i < 3; i++) w->pos0[i] = pw[i] - ref[i];
    w->mass = mc + mw;
    for (int i = 0; i < 3; i++) w->I[i] = Ic[i] + Iw[i];
    w->Ispin = Iw[1] > 0 ? Iw[1] : 1.0;
    w->side = (k & 1) ? CM_TIRE_RIGHT : CM_TIRE_LEFT;
    if (!(w->mass > 0)) {
      snprintf(key, sizeof key, "WheelCarrier.%s.mass", WPOS[k]);
      cmi_error(dg, f->path, 0, key, "the mass of carrier and wheel %s must be positive (WheelCarrier.%s.mass "
                "+ Wheel.%s.mass)", WPOS[k], WPOS[k], WPOS[k]);
      bad = 1;
    }
  }
  return bad ? -1 : 0;
}

static int tires(cmiFile* f, const cmiProject* proj, cmTrailer* t, cmiDiag* dg) {
  int bad = 0, loaded[4] = {0, 0, 0, 0}, nw = 2 * t->nAxle;
  char paths[4][CMI_PATHMAX];
  for (int k = 0; k < nw; k++) {
    char key[32];
    snprintf(key, sizeof key, "Tire.%d", k);
    const char* name = "";
    cmi_getStr(f, key, "", &name, dg);
    if (!name[0]) {
      cmi_error(dg, f->path, at(f, key) ? at(f, key)->line : 0, key, "no tire for trailer wheel %s",
                WPOS[k]);
      bad = 1;
      continue;
    }
    char path[CMI_PATHMAX], tried[4096];
    if (cmi_resolve(proj, "Tire", name, path, sizeof path, tried, sizeof tried) < 0) {
      cmi_entryError(f, at(f, key), dg, "cannot find Tire '%s' (tried: %s)", name, tried);
      bad = 1;
      continue;
    }
    snprintf(paths[k], sizeof paths[k], "%s", path);
    cmiWheelTire wk = {&t->tires.kind[k], &t->tires.coef[k], &t->tires.mf[k], &t->tires.rtp[k], &t->tires.rt[k]};
    int j = 0;
    while (j < k && !(loaded[j] && strcmp(paths[j], path) == 0)) j++;
    if (j < k) {
      cmiWheelTire wj = {&t->tires.kind[j], &t->tires.coef[j], &t->tires.mf[j], &t->tires.rtp[j], &t->tires.rt[j]};
      cmi_wheelTireShare(&wk, &wj);
    } else if (cmi_wheelTireLoad(&wk, path, dg) < 0) {
      bad = 1;
      continue;
    }
    loaded[k] = 1;
    if (cmi_wheelTireMount(&wk, (k & 1) ? CM_TIRE_RIGHT : CM_TIRE_LEFT, &t->v.p.wheel[k], path, dg) < 0)
      bad = 1;
  }
  return bad ? -1 : 0;
}

/* force elements 11.4 and kinematics 11.5 */
static int suspension(cmiFile* f, const double ref[3], cmTrailer* t, cmiDiag* dg) {
  int bad = 0;
  const char* kind = "";
  if (cmi_reqStr(f, "Susp.Kind", &kind, dg) < 0) return -1;
  int sk;
  if (strcmp(kind, "Sleeve") == 0) sk = CM_TRSUSP_SLEEVE;
  else if (strcmp(kind, "Crank") == 0) sk = CM_TRSUSP_CRANK;
  else if (strcmp(kind, "SemiTrailingArm") == 0) sk = CM_TRSUSP_STA;
  else {
    cmi_entryError(f, at(f, "Susp.Kind"), dg, "unknown kind '%s' (Sleeve, Crank, SemiTrailingArm)", kind);
    return -1;
  }
  long ea = 0;
  if (cmi_getInt(f, "Susp.ElastoActive", 0, &ea, dg) < 0) bad = 1;
  if (ea != 0 && ea != 1) {
    cmi_entryError(f, at(f, "Susp.ElastoActive"), dg, "expected 0 or 1, got %ld", ea);
    bad = 1;
  }
  t->elasto = ea == 1;
  static const char* const WN[4] = {"FrontLeft", "FrontRight", "RearLeft", "RearRight"};
  static const char* const DIR[3] = {"ty", "rx", "rz"};
  for (int w = 0; w < 2 * t->nAxle && t->elasto; w++)
    for (int j = 0; j < 3; j++) {
      char k[64];
      snprintf(k, sizeof k, "Elasto.%s.%s", WN[w], DIR[j]);
      if (cmi_getVec(f, k, 6, NULL, t->el[w][j], dg) < 0) bad = 1;
    }
  for (int a = 0; a < t->nAxle; a++) {
    char k[64];
#define KEY(s) (snprintf(k, sizeof k, "%s.%s", AXLE[a], s), k)
    if (cmi_getDbl(f, KEY("c"), NAN, &t->c[a], dg) < 0) bad = 1;
    if (!(t->c[a] > 0)) {
      if (at(f, k)) cmi_entryError(f, at(f, k), dg, "the spring rate must be > 0 N/m");
      else cmi_error(dg, f->path, 0, k, "missing required key (spring rate [N/m])");
      bad = 1;
    }
    if (getMin(f, KEY("cAmplify"), 1.0, 0, 1, &t->cAmp[a], dg) < 0) bad = 1;
    if (getMin(f, KEY("kPush"), 0.0, 0, 0, &t->kPush[a], dg) < 0) bad = 1;
    if (getMin(f, KEY("kPull"), 0.0, 0, 0, &t->kPull[a], dg) < 0) bad = 1;
    if (getMin(f, KEY("kAmplify"), 1.0, 0, 0, &t->kAmp[a], dg) < 0) bad = 1;
    if (getMin(f, KEY("cSt"), 0.0, 0, 0, &t->cSt[a], dg) < 0) bad = 1;
    if (getMin(f, KEY("cStAmplify"), 1.0, 0, 0, &t->cStAmp[a], dg) < 0) bad = 1;
    double incl[2] = {0, 0}, toe[2] = {0, 0}, lCrank = 0;
    if (cmi_getDbl(f, KEY("InclinationL"), 0, &incl[0], dg) < 0) bad = 1;
    if (cmi_getDbl(f, KEY("InclinationR"), 0, &incl[1], dg) < 0) bad = 1;
    if (cmi_getDbl(f, KEY("ToeL"), 0, &toe[0], dg) < 0) bad = 1;
    if (cmi_getDbl(f, KEY("ToeR"), 0, &toe[1], dg) < 0) bad = 1;
    if (sk == CM_TRSUSP_CRANK && cmi_reqDbl(f, KEY("lCrank"), &lCrank, dg) < 0) bad = 1;
    if (sk == CM_TRSUSP_CRANK && lCrank == 0) {
      if (at(f, k)) cmi_entryError(f, at(f, k), dg, "the crank length must not be zero");
      bad = 1;
      continue;
    }
    for (int side = 0; side < 2; side++) {
      int w = 2 * a + side;
      double p1[3] = {0, 0, 0}, p2[3] = {0, 0, 0};
      const double* wc = t->v.p.wheel[w].pos0;
      if (sk == CM_TRSUSP_CRANK) {
        /* the crank pivot lCrank ahead of the wheel centre, axis parallel to y */
        memcpy(p1, wc, sizeof p1);
        p1[0] += lCrank;
        memcpy(p2, p1, sizeof p2);
        p2[1] += 1.0;
      } else if (sk == CM_TRSUSP_STA) {
        char k1[64], k2[64];
        snprintf(k1, sizeof k1, "%s.AxlePos%c.1", AXLE[a], side ? 'R' : 'L');
        snprintf(k2, sizeof k2, "%s.AxlePos%c.2", AXLE[a], side ? 'R' : 'L');
        if (cmi_getVec(f, k1, 3, NULL, p1, dg) <= 0 || cmi_getVec(f, k2, 3, NULL, p2, dg) <= 0) {
          if (!at(f, k1) || !at(f, k2))
            cmi_error(dg, f->path, 0, at(f, k1) ? k2 : k1, "missing required key (SemiTrailingArm)");
          bad = 1;
          continue;
        }
        for (int i = 0; i < 3; i++) {
          p1[i] -= ref[i];
          p2[i] -= ref[i];
        }
      }
      /* camber positive: top of the wheel outwards; toe positive: toe-in (Fig. 11.10) */
      double rx = side ? incl[1] : -incl[0];
      double rz = side ? toe[1] : -toe[0];
      char err[200];
      if (cm_trKinInit(&t->kin[w], sk, wc, p1, p2, rx, rz, err, sizeof err) < 0) {
        snprintf(k, sizeof k, "%s.AxlePos%c.1", AXLE[a], side ? 'R' : 'L');
        cmi_entryError(f, at(f, sk == CM_TRSUSP_STA ? k : KEY("lCrank")), dg, "%s", err);
        bad = 1;
      }
    }
#undef KEY
  }
  return bad ? -1 : 0;
}

/* the spring preload: the design position carries the sprung body's static share, from
 * the moments about the hitch (the hitch and the axle(s) support the body; two axles
 * share equally, a twin axle being statically indeterminate otherwise) */
static int preload(cmiFile* f, cmTrailer* t, cmiDiag* dg) {
  int nw = 2 * t->nAxle;
  double xa = 0;
  for (int k = 0; k < nw; k++) xa += t->v.p.wheel[k].pos0[0] / nw;
  double lever = t->hitchPos[0] - xa;
  if (!(lever > 0.1)) {
    cmi_entryError(f, at(f, "Hitch.pos"), dg, "the hitch must lie ahead of the axle(s) (%.3g m)", lever);
    return -1;
  }
  double Fax = t->v.p.mass * t->v.p.g * (t->hitchPos[0] - t->v.p.com[0]) / lever;
  if (!(Fax > 0)) {
    cmi_entryError(f, at(f, "Body.pos"), dg, "the body's centre of mass is ahead of the hitch");
    return -1;
  }
  for (int k = 0; k < nw; k++) t->F0[k] = Fax / nw;
  return 0;
}

static int hitchBrake(cmiFile* f, cmiFile* veh, const double ref[3], cmCar* car, double dt,
                      cmTrailer* t, cmiDiag* dg) {
  int bad = 0;
  double hp[3];
  if (cmi_getVec(f, "Hitch.pos", 3, NULL, hp, dg) <= 0) {
    if (!at(f, "Hitch.pos")) cmi_error(dg, f->path, 0, "Hitch.pos", "missing required key");
    bad = 1;
  }
  for (int i = 0; i < 3; i++) t->hitchPos[i] = hp[i] - ref[i];
  if (cmi_getVec(veh, "Hitch.pos", 3, NULL, t->carHitch, dg) <= 0) {
    if (!at(veh, "Hitch.pos"))
      cmi_error(dg, veh->path, 0, "Hitch.pos", "missing: the car needs a hitch to tow the trailer %s",
                f->path);
    bad = 1;
  }
  const char* kind = "Ball";
  cmi_getStr(f, "Hitch.Kind", "Ball", &kind, dg);
  if (!kind[0] || strcmp(kind, "Ball") == 0) t->hitch.kind = CM_HITCH_BALL;
  else if (strcmp(kind, "BallDamp") == 0) {
    t->hitch.kind = CM_HITCH_BALLDAMP;
    if (getMin(f, "Hitch.DampKonst", 0.0, 0, 0, &t->hitch.dampKonst, dg) < 0) bad = 1;
  } else if (strcmp(kind, "BallFric") == 0) {
    cmHitchPrm* h = &t->hitch;
    h->kind = CM_HITCH_BALLFRIC;
    if (getMin(f, "Hitch.Fric.Adjust", 1.0, 0, 1, &h->adjust, dg) < 0) bad = 1;
    if (getMin(f, "Hitch.Fric.myH", NAN, 0, 0, &h->myH, dg) < 0) bad = 1;
    if (getMin(f, "Hitch.Fric.myG", NAN, 0, 0, &h->myG, dg) < 0) bad = 1;
    if (getMin(f, "Hitch.Fric.FNorm", NAN, 0, 0, &h->fNorm, dg) < 0) bad = 1;
    static const char* const need[] = {"Hitch.Fric.myH", "Hitch.Fric.myG", "Hitch.Fric.FNorm"};
    for (int i = 0; i < 3; i++)
      if (!at(f, need[i])) {
        cmi_error(dg, f->path, 0, need[i], "missing required key (Hitch.Kind = BallFric)");
        bad = 1;
      }
    if (!bad && h->myG > h->myH) {
      cmi_entryError(f, at(f, "Hitch.Fric.myG"), dg, "sliding friction %g above the static friction "
                     "myH = %g", h->myG, h->myH);
      bad = 1;
    }
  } else if (strcmp(kind, "Trapez") == 0) {
    cmHitchPrm* h = &t->hitch;
    h->kind = CM_HITCH_TRAPEZ;
    static const char* const need[] = {"Hitch.Trapez.ab", "Hitch.Trapez.b1", "Hitch.Trapez.b2"};
    double* val[] = {&h->ab, &h->b1, &h->b2};
    for (int i = 0; i < 3; i++) {
      if (getMin(f, need[i], NAN, 0, 1, val[i], dg) < 0) bad = 1;
      else if (!at(f, need[i])) {
        cmi_error(dg, f->path, 0, need[i], "missing required key (Hitch.Kind = Trapez)");
        bad = 1;
      }
    }
    if (!bad && !(h->b2 > h->b1)) {
      cmi_entryError(f, at(f, "Hitch.Trapez.b2"), dg, "the long width must exceed the short width "
                     "b1 = %g (parallel bars would not let the trailer turn)", h->b1);
      bad = 1;
    }
  } else {
    cmi_entryError(f, at(f, "Hitch.Kind"), dg, "unknown kind '%s' (Ball, Trapez, BallFric, BallDamp)", kind);
    bad = 1;
  }
  /* the trailer's yaw inertia about the hitch (BallFric's stick torque) */
  {
    const cmVhclPrm* p = &t->v.p;
    double dx = p->com[0] - t->hitchPos[0], dy = p->com[1] - t->hitchPos[1];
    double I = p->I[2][2] + p->mass * (dx * dx + dy * dy);
    for (int k = 0; k < 2 * t->nAxle; k++) {
      const cmVhclWheelPrm* w = &p->wheel[k];
      double ex = w->pos0[0] - t->hitchPos[0], ey = w->pos0[1] - t->hitchPos[1];
      I += w->I[2] + w->mass * (ex * ex + ey * ey);
    }
    t->hitch.Izz = I;
    t->hitch.IzzCar = car->v.p.I[2][2];
  }
  double mcar = car->v.p.mass, mtr = t->v.p.mass;
  for (int k = 0; k < 4; k++) mcar += car->v.p.wheel[k].mass;
  for (int k = 0; k < 2 * t->nAxle; k++) mtr += t->v.p.wheel[k].mass;
  double c, kd;
  cm_hitchDefaults(mcar, mtr, dt, &c, &kd);
  if (getMin(f, "Hitch.c", c, 0, 1, &t->hitch.c, dg) < 0) bad = 1;
  if (getMin(f, "Hitch.k", kd, 0, 0, &t->hitch.k, dg) < 0) bad = 1;
  /* brakes 11.7 */
  const char* bk = "";
  cmi_getStr(f, "Brake.Kind", "", &bk, dg);
  if (!bk[0]) t->brk.kind = CM_TRBRAKE_NONE;
  else if (strcmp(bk, "Overrun") == 0) {
    t->brk.kind = CM_TRBRAKE_OVERRUN;
    if (getMin(f, "Brake.Ratio", 5.0, 0, 0, &t->brk.ratio, dg) < 0) bad = 1;
    if (getMin(f, "Brake.Fmin", 0.0, 0, 0, &t->brk.fmin, dg) < 0) bad = 1;
    if (getMin(f, "Brake.Delay", 0.0, 0, 0, &t->brk.delay, dg) < 0) bad = 1;
  } else if (strcmp(bk, "Overrun1") == 0) {
    t->brk.kind = CM_TRBRAKE_OVERRUN1;
    if (getMin(f, "Brake.Ratio", 5.0, 0, 0, &t->brk.ratio, dg) < 0) bad = 1;
    if (getMin(f, "Brake.Fmin", 0.0, 0, 0, &t->brk.fmin, dg) < 0) bad = 1;
    if (getMin(f, "Brake.Delay", 0.0, 0, 0, &t->brk.delay, dg) < 0) bad = 1;
    if (getMin(f, "Brake.Fric.Adjust", 1.0, 0, 1, &t->brk.adjust, dg) < 0) bad = 1;
    if (getMin(f, "Brake.Fric.myH", NAN, 0, 0, &t->brk.myH, dg) < 0) bad = 1;
    if (getMin(f, "Brake.Fric.myG", NAN, 0, 0, &t->brk.myG, dg) < 0) bad = 1;
    static const char* const need[] = {"Brake.Fric.myH", "Brake.Fric.myG"};
    for (int i = 0; i < 2; i++)
      if (!at(f, need[i])) {
        cmi_error(dg, f->path, 0, need[i], "missing required key (Brake.Kind = Overrun1)");
        bad = 1;
      }
  } else {
    cmi_entryError(f, at(f, "Brake.Kind"), dg, "unknown kind '%s' (empty, Overrun, Overrun1)", bk);
    bad = 1;
  }
  double bmax = 0;
  if (getMin(f, "BucklingAngle_max", 0.0, 0, 0, &bmax, dg) < 0) bad = 1;
  t->bucklingMax = bmax * M_PI / 180.0;
  return bad ? -1 : 0;
}

int cmi_buildTrailer(cmiFile* f, cmiFile* tr, cmiFile* veh, const cmiProject* proj, cmCar* car,
                     double dt, cmTrailer** out, cmiDiag* dg) {
  *out = NULL;
  cmTrailer* t = calloc(1, sizeof *t);
  if (!t) return -1;
  t->car = car;
  int bad = 0;
  double ref[3] = {0, 0, 0};
  if (cmi_getVec(f, "RefPointInputSystem", 3, NULL, ref, dg) < 0) bad = 1;
  long na = 0;
  if (cmi_getInt(f, "nAxle", 0, &na, dg) < 0) bad = 1;
  else if (na != 1 && na != 2) {
    if (at(f, "nAxle")) cmi_entryError(f, at(f, "nAxle"), dg, "expected 1 or 2, got %ld", na);
    else cmi_error(dg, f->path, 0, "nAxle", "missing required key (1 or 2)");
    bad = 1;
  }
  if (bad) { cm_trailerFree(t); return -1; }
  t->nAxle = (int)na;
  t->v.p.nwheel = 2 * t->nAxle;
  if (massGeometry(f, tr, ref, t, dg) < 0) bad = 1;
  int badW = wheels(f, ref, t, dg) < 0;
  if (badW) bad = 1;
  if (!badW && tires(f, proj, t, dg) < 0) bad = 1;
  if (!badW && suspension(f, ref, t, dg) < 0) bad = 1;
  if (hitchBrake(f, veh, ref, car, dt, t, dg) < 0) bad = 1;
  if (!bad && preload(f, t, dg) < 0) bad = 1;
  /* aerodynamics 11.8: the reference length defaults to the hitch-to-axle length */
  if (!bad) {
    double xa = 0;
    for (int k = 0; k < 2 * t->nAxle; k++) xa += t->v.p.wheel[k].pos0[0] / (2 * t->nAxle);
    int ra = cmi_aeroRead(f, t->hitchPos[0] - xa, &t->aero, dg);
    if (ra < 0) bad = 1;
    t->hasAero = ra > 0;
    if (t->hasAero) for (int i = 0; i < 3; i++) t->aero.pos[i] -= ref[i];
  }
  t->rho = car->rho;
  char err[300];
  if (!bad && cm_vhclCheck(&t->v.p, err, sizeof err) < 0) {
    cmi_error(dg, f->path, 0, NULL, "%s", err);
    bad = 1;
  }
  if (bad) { cm_trailerFree(t); return -1; }
  t->v.dt = dt;
  t->v.in.mu = 1.0;
  cm_trailerBindHooks(t);
  *out = t;
  return 0;
}
