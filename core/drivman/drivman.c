/* drivman.c - the maneuver sequence engine and the mini-maneuver commands (Appendix A) */
#include "drivman/drivman.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/fastmath.h"

/* time comparisons: t is cycle * dt, limits are decimal; keep 0.5 s from being 0.49999 */
#define DM_TEPS 1e-9

cmDrivMan* cm_dmNew(double initSteer, int initGear) {
  cmDrivMan* dm = calloc(1, sizeof *dm);
  if (!dm) return NULL;
  dm->initSteer = initSteer;
  dm->initGear = initGear;
  dm->out.steerAng = initSteer;
  dm->out.gearNo = initGear;
  dm->out.gearNoTrgt = initGear;
  dm->out.ignition = 1;       /* the automatic engine start until a Kl50=0 says otherwise */
  dm->out.autoStart = 1;
  dm->out.vhclOp = CM_DM_OP_DRIVE;
  dm->out.selectorCtrl = 1;
  dm->trapId = -1;
  dm->pendJump = -1;
  dm->errAbort = 1;
  dm->sRoadIdx = -1;
  dm->distIdx = -1;
  dm->vxIdx = dm->txIdx = dm->tyIdx = dm->yawIdx = dm->rotvIdx = -1;
  dm->vxP = dm->txP = dm->tyP = dm->yawP = dm->rotvP = dm->distP = NULL;
  cm_dmDrvInit(&dm->drv);
  return dm;
}

void cm_dmFree(void* p) {
  cmDrivMan* dm = p;
  if (!dm) return;
  for (int i = 0; i < dm->ncmd; i++) {
    free(dm->cmd[i].name);
    free(dm->cmd[i].cond);
    free(dm->cmd[i].ev);
    free(dm->cmd[i].fcond);
    free(dm->cmd[i].args);
    free(dm->cmd[i].econd);
  }
  for (int i = 0; i < dm->nman; i++) {
    free(dm->man[i].endc[0]);
    free(dm->man[i].endc[1]);
  }
  free(dm->cmd);
  free(dm->man);
  free(dm->fileFirst);
  free(dm->owT);
  free(dm->owV);
  free(dm->done);
  free(dm->uq);
  free(dm);
}

/* noinline (with owAt, cm_dmSinusAt, cm_dmSweepAt): inlined by link-time optimization into
 * the step, the forms a maneuver may not use cost every step registers (DM_DLC -7 Ir) */
__attribute__((noinline)) double cm_dmRampAt(const cmDmRamp* r, double v0, double tm) {
  double target = r->offset ? v0 + r->value : r->value;
  if (tm < r->t0 - DM_TEPS) return v0;
  if (r->ramp <= 0.0 || tm >= r->t0 + r->ramp) return target;
  return v0 + (target - v0) * (tm - r->t0) / r->ramp;
}

static int usesDist(const cmDrivMan* dm) {
  for (int i = 0; i < dm->nman; i++)
    if (dm->man[i].dlimit > 0.0) return 1;
  for (int i = 0; i < dm->ncmd; i++)
    if (dm->cmd[i].hasd) return 1;
  return 0;
}

static int usesLong(const cmDrivMan* dm) {
  for (int i = 0; i < dm->nman; i++)
    if (dm->man[i].lon == CM_DM_LONG_SPEED || dm->man[i].lon == CM_DM_LONG_STOP ||
        dm->man[i].lon == CM_DM_LONG_BACK || dm->man[i].lon == CM_DM_LONG_EXTV)
      return 1;
  return 0;
}

static int usesLat(const cmDrivMan* dm) {
  for (int i = 0; i < dm->nman; i++)
    if (dm->man[i].lat == CM_DM_LAT_DRIVER) return 1;
  return 0;
}

void cm_dmSetRoad(cmDrivMan* dm, const cmRoad* road) {
  dm->drv.road = road;
  dm->drv.roadHint = 0;
  dm->lapLen = 0.0;
  if (!road) return;
  /* a closed road (end within 1 m of the start): laps are counted (DM.Lap.*) */
  double x0, y0, x1, y1, len = cm_roadLength(road);
  cm_roadPoint(road, 0.0, 0.0, &x0, &y0, NULL, NULL, NULL);
  cm_roadPoint(road, len, 0.0, &x1, &y1, NULL, NULL, NULL);
  if (len > 10.0 && hypot(x1 - x0, y1 - y0) < 1.0) dm->lapLen = len;
}

cmDmDrvPrm* cm_dmDriverPrm(cmDrivMan* dm) { return &dm->drv.prm; }

/* names of a condition -> indices; -1 with "where: what: unknown quantity 'X'" */
static int bindCond(cmDmCond* c, const cmDict* dict, char* err, size_t nerr) {
  char msg[200];
  if (!c || cm_exprBind(&c->ex, dict, NULL, msg, sizeof msg) == 0) return 0;
  snprintf(err, nerr, "%s: %s: %s", c->where, c->what, msg);
  return -1;
}

/* Eval Qu::name: a new double quantity unless the name exists; before any binding so that
 * every expression can read it */
static int addUserQuants(cmDrivMan* dm, cmDict* dict, char* err, size_t nerr) {
  int n = 0;
  for (int i = 0; i < dm->ncmd; i++)
    if (dm->cmd[i].op == CM_DM_EVAL && dm->cmd[i].uq) n++;
  if (n == 0) return 0;
  if (!dm->uq) {
    /* one block for all: the dictionary keeps pointers into it */
    dm->uq = calloc((size_t)n, sizeof *dm->uq);
    if (!dm->uq) {
      snprintf(err, nerr, "DrivMan: out of memory");
      return -1;
    }
    dm->nuq = n;
  }
  int k = 0;
  for (int i = 0; i < dm->ncmd; i++) {
    cmDmCmd* c = &dm->cmd[i];
    if (c->op != CM_DM_EVAL || !c->uq || cm_dictFind(dict, c->name) >= 0) continue;
    int rc = k < dm->nuq ? cm_dictAdd(dict, c->name, "", CM_QDOUBLE, &dm->uq[k]) : CM_DICT_ENOMEM;
    if (rc < 0) {
      snprintf(err, nerr, "%s: Eval: cannot create the user quantity '%s': %s", c->where,
               c->name, cm_dictStrError(rc));
      return -1;
    }
    k++;
  }
  return 0;
}

static int bindEval(cmDmCmd* c, const cmDict* dict, char* err, size_t nerr) {
  if (bindCond(c->ev, dict, err, nerr) < 0 || bindCond(c->fcond, dict, err, nerr) < 0 ||
      bindCond(c->econd, dict, err, nerr) < 0)
    return -1;
  for (int k = 0; k < c->nargs; k++)
    if (bindCond(&c->args[k], dict, err, nerr) < 0) return -1;
  if (c->elog || c->ejump) return 0;
  c->qidx = cm_dictFind(dict, c->name);
  if (c->qidx < 0) {
    snprintf(err, nerr, "%s: Eval: unknown quantity '%s'", c->where, c->name);
    return -1;
  }
  return 0;
}

/* the value of quantity i if it is a double (what cm_qGet would read), else NULL */
static const double* dblPtr(const cmDict* dict, int i) {
  cmColumn col;
  if (i < 0 || cm_dictColumn(dict, i, &col) != CM_DICT_OK || col.type != CM_QDOUBLE) return NULL;
  return (const double*)col.ptr;
}

/* cm_qGet(dm->dict, i) through the resolved pointer p when there is one */
static inline double qv(const cmDrivMan* dm, const double* p, int i) {
  return p ? *p : cm_qGet(dm->dict, i);
}

int cm_dmResolve(cmDrivMan* dm, cmDict* dict, cmDva* dva, char* err, size_t nerr) {
  if (!dm || !dict) {
    snprintf(err, nerr, "DrivMan: no dictionary to resolve against");
    return -1;
  }
  dm->dict = dict;
  dm->dva = dva;
  if (addUserQuants(dm, dict, err, nerr) < 0) return -1;
  for (int i = 0; i < dm->nman; i++)
    if (bindCond(dm->man[i].endc[0], dict, err, nerr) < 0 ||
        bindCond(dm->man[i].endc[1], dict, err, nerr) < 0)
      return -1;
  for (int i = 0; i < dm->ncmd; i++) {
    cmDmCmd* c = &dm->cmd[i];
    if (bindCond(c->cond, dict, err, nerr) < 0) return -1;
    if (c->op == CM_DM_EVAL && bindEval(c, dict, err, nerr) < 0) return -1;
    if (c->op != CM_DM_DVAWR && c->op != CM_DM_DVAREL) continue;
    if (!dva) {
      snprintf(err, nerr, "%s: %s: no DVA table in this run", c->where,
               c->op == CM_DM_DVAWR ? "DVAwr" : "DVArel");
      return -1;
    }
    c->qidx = cm_dictFind(dict, c->name);
    if (c->qidx < 0) {
      snprintf(err, nerr, "%s: %s: unknown quantity '%s'", c->where,
               c->op == CM_DM_DVAWR ? "DVAwr" : "DVArel", c->name);
      return -1;
    }
  }
  dm->vxIdx = cm_dictFind(dict, "Car.vx");
  dm->txIdx = cm_dictFind(dict, "Car.tx");
  dm->tyIdx = cm_dictFind(dict, "Car.ty");
  dm->yawIdx = cm_dictFind(dict, "Car.Yaw");
  dm->rotvIdx = cm_dictFind(dict, "PT.Engine.rotv");
  dm->sRoadIdx = cm_dictFind(dict, "Car.Road.sRoad");
  dm->vxP = dblPtr(dict, dm->vxIdx);
  dm->txP = dblPtr(dict, dm->txIdx);
  dm->tyP = dblPtr(dict, dm->tyIdx);
  dm->yawP = dblPtr(dict, dm->yawIdx);
  dm->rotvP = dblPtr(dict, dm->rotvIdx);
  /* any negative index means absent */
  dm->noSpeed = dm->vxIdx < 0;
  dm->noPose = dm->vxIdx < 0 || dm->txIdx < 0 || dm->tyIdx < 0 || dm->yawIdx < 0;
  int rc = 0;
  if (dm->noSpeed && usesLong(dm)) {
    snprintf(err, nerr, "DrivMan: the run has no Car.vx: VelControl, Stop and Driver hold the "
                        "pedals");
    rc = 1;
  } else if (dm->noPose && usesLat(dm)) {
    snprintf(err, nerr, "DrivMan: the run has no Car.tx, Car.ty, Car.Yaw or Car.vx: the "
                        "steering Driver holds the angle");
    rc = 1;
  }
  dm->distIdx = cm_dictFind(dict, "Car.Distance");
  dm->distP = dblPtr(dict, dm->distIdx);
  if (dm->distIdx < 0) {
    dm->distIdx = -1;
    if (usesDist(dm)) {
      snprintf(err, nerr, "DrivMan: the run has no Car.Distance: distance limits and Dist= "
                          "conditions never trigger");
      return 1;
    }
  }
  return rc;
}

void cm_dmSetLog(cmDrivMan* dm, cmDmLogFn fn, void* user) {
  dm->logfn = fn;
  dm->loguser = user;
}

/* --- the kind ----------------------------------------------------------------------- */

/* DrivMan.Init.* of the TestRun, in SI (the reader reads the same keys) */
static const cmParam dmParams[] = {
    {"DrivMan.Init.SteerAng", 1, 0.0, -1e4, 1e4, "deg", 0.017453292519943295,
     "initial steering wheel angle"},
    {"DrivMan.Init.GearNo", 1, 0.0, -10, 20, "-", 1.0, "initial gear"},
};

static void* dmCreate(const double* prm, char* err, size_t nerr) {
  cmDrivMan* dm = cm_dmNew(prm[0], (int)prm[1]);
  if (!dm) snprintf(err, nerr, "out of memory");
  return dm;
}

static int dmReg(void* self, cmDict* dict, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  cmDrivMan* dm = self;
  cmDmInputs* d = &dm->out;
  /* names and units of 12.1.1 (DM.Handbrake: the outdated name of DM.BrakePark) */
  struct { const char* n; const char* u; cmtQType t; void* p; } q[] = {
      {"DM.Gas", "", CM_QDOUBLE, &d->gas},
      {"DM.Brake", "", CM_QDOUBLE, &d->brake},
      {"DM.BrakePark", "", CM_QDOUBLE, &d->brakePark},
      {"DM.Handbrake", "", CM_QDOUBLE, &d->brakePark},
      {"DM.BrakeLever", "", CM_QDOUBLE, &d->brakeLever},
      {"DM.Clutch", "", CM_QDOUBLE, &d->clutch},
      {"DM.Steer.Ang", "rad", CM_QDOUBLE, &d->steerAng},
      {"DM.Steer.AngVel", "rad/s", CM_QDOUBLE, &d->steerAngVel},
      {"DM.Steer.AngAcc", "rad/s^2", CM_QDOUBLE, &d->steerAngAcc},
      {"DM.Steer.Trq", "Nm", CM_QDOUBLE, &d->steerTrq},
      {"DM.SteerBy", "", CM_QINT, &d->steerBy},
      {"DM.v.Trgt", "m/s", CM_QDOUBLE, &d->vTrgt},
      {"DM.vdelta.Trgt", "m/s", CM_QDOUBLE, &d->vdeltaTrgt},
      {"DM.ax.Trgt", "m/s^2", CM_QDOUBLE, &d->axTrgt},
      {"DM.GearNo", "", CM_QINT, &d->gearNo},
      {"DM.GearNo.Trgt", "", CM_QINT, &d->gearNoTrgt},
      {"DM.Shifting", "", CM_QINT, &d->shifting},
      {"DM.SelectorCtrl", "", CM_QINT, &d->selectorCtrl},
      {"DM.StarterCtrl", "", CM_QINT, &d->starter},
      {"DM.LaneOffset", "m", CM_QDOUBLE, &d->laneOffset},
      {"DM.Lap.No", "", CM_QINT, &d->lapNo},
      {"DM.Lap.Time", "s", CM_QDOUBLE, &d->lapTime},
      {"DM.SpeedTrap.Id", "", CM_QINT, &dm->trapId},
      {"DM.SpeedTrap.Dist", "m", CM_QDOUBLE, &dm->trapDist},
      {"DM.SpeedTrap.Time", "s", CM_QDOUBLE, &dm->trapTime},
      {"DM.ManNo", "", CM_QINT, &dm->manNo},
      {"DM.ManTime", "s", CM_QDOUBLE, &dm->manTime},
      {"DM.ManDist", "m", CM_QDOUBLE, &dm->manDist},
  };
  for (size_t i = 0; i < sizeof q / sizeof q[0]; i++)
    if (cm_dictAdd(dict, q[i].n, q[i].u, q[i].t, q[i].p) < 0) {
      snprintf(err, nerr, "cannot register %s", q[i].n);
      return -1;
    }
  return 0;
}

static int dmStart(void* self, char* err, size_t nerr) {
  cmDrivMan* dm = self;
  if (dm->ncmd > 0 && !dm->done) {
    dm->done = calloc((size_t)dm->ncmd, 1);
    if (!dm->done) {
      snprintf(err, nerr, "out of memory");
      return -1;
    }
  }
  return 0;
}

static double curDist(const cmDrivMan* dm) {
  return dm->distIdx >= 0 ? qv(dm, dm->distP, dm->distIdx) : 0.0;
}

/* a maneuver begins: the ramps start from the values the previous one left */
static void startMan(cmDrivMan* dm, int k, double t, double s) {
  const cmDmInputs* o = &dm->out;
  dm->cur = k;
  dm->tman0 = t;
  dm->dman0 = s;
  dm->v0[CM_DM_GAS] = o->gas;
  dm->v0[CM_DM_BRAKE] = o->brake;
  dm->v0[CM_DM_CLUTCH] = o->clutch;
  dm->v0[CM_DM_BRAKEPARK] = o->brakePark;
  dm->v0[CM_DM_GEAR] = o->gearNo;
  dm->steer0 = o->steerAng;
  dm->laneOff0 = o->laneOffset;
  dm->vStart = dm->vxIdx >= 0 ? qv(dm, dm->vxP, dm->vxIdx) : 0.0;
  cm_dmDrvRestart(&dm->drv);
  const cmDmMan* m = &dm->man[k];
  if (dm->done) memset(dm->done + m->cmd0, 0, (size_t)m->ncmd);
  for (int i = m->cmd0; i < m->cmd0 + m->ncmd; i++) {
    cmDmCmd* c = &dm->cmd[i];
    c->condLast = 0;
    cmDmCond* cs[3] = {c->cond, c->econd, c->fcond};
    for (int j = 0; j < 3; j++)
      if (cs[j]) cm_exprReset(&cs[j]->ex);
    if (c->ev) cm_exprReset(&c->ev->ex);
  }
  for (int j = 0; j < 2; j++)
    if (m->endc[j]) cm_exprReset(&m->endc[j]->ex);
  /* mfirst in the global block: once per maneuver */
  for (int i = dm->gcmd0; dm->done && i < dm->gcmd0 + dm->ngcmd; i++)
    if (dm->cmd[i].mfirst) dm->done[i] = 0;
}

/* a condition holds: non-zero and not NAN (one evaluation of the cycle: the memories of
 * change, pulse, diff and integral advance) */
/* noinline: see cm_dmRampAt (DM_DLC, which has no conditions: -9 Ir/step) */
static __attribute__((noinline)) int condTrue(const cmDrivMan* dm, cmDmCond* c) {
  double v = cm_exprStep(&c->ex, dm->dict, dm->dt);
  return v != 0.0 && !isnan(v);
}

static int manOver(const cmDrivMan* dm, double tm, double sm) {
  cmDmMan* m = &dm->man[dm->cur];
  if (m->tlimit > 0.0 && tm >= m->tlimit - DM_TEPS) return 1;
  if (m->dlimit > 0.0 && dm->distIdx >= 0 && sm >= m->dlimit) return 1;
  for (int k = 0; k < 2; k++)
    if (m->endc[k] && dm->dict && condTrue(dm, m->endc[k])) return 1;
  return 0;
}

/* run the due commands of cmd[c0..c0+n); returns a jump target, -1, or -3 after a LogErrS
 * that aborts the run (its message in ctx->err) */
static int runCmds(cmDrivMan* dm, int c0, int n, double tm, double sm, const cmStepCtx* ctx,
                   int* warn) {
  if (!dm->done) return -1;   /* not started: nothing has been allocated to track them */
  for (int i = c0; i < c0 + n; i++) {
    cmDmCmd* c = &dm->cmd[i];
    if (c->op == CM_DM_EVAL) continue;          /* after the outputs: runEvals */
    if (c->cond) {
      /* [expr]: at each rising edge */
      int now = dm->dict && condTrue(dm, c->cond);
      int rise = now && !c->condLast;
      c->condLast = now;
      if (!rise) continue;
      dm->done[i] = 0;
    }
    if (dm->done[i]) continue;
    /* A.1: either condition triggers; none means at the maneuver start */
    if ((c->hast || c->hasd) && !(c->hast && tm >= c->tcond - DM_TEPS) &&
        !(c->hasd && dm->distIdx >= 0 && sm >= c->dcond))
      continue;
    dm->done[i] = 1;
    int rc = 0;
    switch (c->op) {
    case CM_DM_DVAWR:
      rc = cm_dvaWriteArgs(dm->dva, c->qidx, (cmDvaMode)c->mode, (cmDvaAp)c->ap, c->ncycles,
                           c->val, c->extra, c->nextra);
      break;
    case CM_DM_DVAREL:
      (void)cm_dvaRelease(dm->dva, c->qidx);   /* nothing active is no problem */
      break;
    case CM_DM_DVARELALL:
      cm_dvaReleaseAll(dm->dva);
      break;
    case CM_DM_LOG:
      if (dm->logfn) dm->logfn(dm->loguser, ctx->t, c->level, c->name);
      if (c->level == 2 && dm->errAbort) {
        snprintf(ctx->err, ctx->nerr, "%s: LogErrS \"%s\": ErrorClass.0.Action = abort",
                 c->where, c->name);
        return -3;
      }
      break;
    case CM_DM_JUMP:
      return c->target;
    case CM_DM_KL15:
      dm->out.ignition = c->val != 0.0;
      break;
    case CM_DM_KL50:
      dm->out.starter = c->val != 0.0;
      break;
    case CM_DM_VHCLOP:
      dm->out.vhclOp = c->mode;
      break;
    case CM_DM_EXTINP:
      /* restart, and the first enable, start the file's timeline here */
      if (c->mode == 2 || (c->mode == 1 && !dm->extInpStarted)) {
        dm->extInpT0 = ctx->t;
        dm->owHint = 0;
      }
      if (c->mode >= 1) dm->extInpStarted = 1;
      dm->extInpOn = c->mode >= 1;
      break;
    case CM_DM_NOP:
    case CM_DM_EVAL:
      break;
    }
    if (rc < 0) {
      snprintf(ctx->err, ctx->nerr, "%s: DVAwr %s: %s", c->where, c->name, cm_dvaStrError(rc));
      *warn = 1;
    }
  }
  return -1;
}

/* append to buf[*n..cap) what snprintf gave (truncated at cap) */
static void put(char* buf, size_t cap, size_t* n, const char* s, size_t len) {
  if (*n + 1 >= cap) return;
  if (len > cap - 1 - *n) len = cap - 1 - *n;
  memcpy(buf + *n, s, len);
  *n += len;
  buf[*n] = '\0';
}

/* one conversion %[flags][width][.prec](f|g|e|d) of v, the format checked by the reader */
static void putConv(char* buf, size_t cap, size_t* n, const char** pp, double v) {
  const char* p = *pp;
  int left = 0, plus = 0, space = 0, zero = 0, alt = 0, width = 0, prec = -1;
  for (;; p++) {
    if (*p == '-') left = 1;
    else if (*p == '+') plus = 1;
    else if (*p == ' ') space = 1;
    else if (*p == '0') zero = 1;
    else if (*p == '#') alt = 1;
    else break;
  }
  while (*p >= '0' && *p <= '9') width = width * 10 + (*p++ - '0');
  if (*p == '.') {
    prec = 0;
    for (p++; *p >= '0' && *p <= '9'; p++) prec = prec * 10 + (*p - '0');
  }
  char conv = *p;
  *pp = p + 1;
  char t[96];
  int len;
  if (conv == 'd' && !(fabs(v) < 9e18)) {
    /* no integer: nan, inf or beyond long long */
    len = isfinite(v) ? snprintf(t, sizeof t, "%.0f", v)
                      : snprintf(t, sizeof t, "%s", isnan(v) ? "nan" : v < 0 ? "-inf" : "inf");
  } else if (conv == 'd') {
    len = snprintf(t, sizeof t, "%.*lld", prec < 0 ? 1 : prec, llround(v));
  } else {
    if (prec < 0) prec = 6;
    if (conv == 'f')
      len = alt ? snprintf(t, sizeof t, "%#.*f", prec, v) : snprintf(t, sizeof t, "%.*f", prec, v);
    else if (conv == 'e')
      len = alt ? snprintf(t, sizeof t, "%#.*e", prec, v) : snprintf(t, sizeof t, "%.*e", prec, v);
    else
      len = alt ? snprintf(t, sizeof t, "%#.*g", prec, v) : snprintf(t, sizeof t, "%.*g", prec, v);
  }
  if (len < 0) return;
  size_t tl = (size_t)len < sizeof t ? (size_t)len : sizeof t - 1;
  /* sign flags, then padding to width */
  char sign[1];
  size_t ns = 0;
  const char* body = t;
  if (t[0] == '-') { sign[0] = '-'; ns = 1; body++; tl--; }
  else if (plus) { sign[0] = '+'; ns = 1; }
  else if (space) { sign[0] = ' '; ns = 1; }
  size_t w = (size_t)width, used = ns + tl;
  size_t pad = w > used ? w - used : 0;
  int zeros = zero && !left && isfinite(v) && !(conv == 'd' && prec >= 0);
  static const char spaces[] = "                                                                ";
  static const char zerostr[] = "0000000000000000000000000000000000000000000000000000000000000000";
  if (!left && !zeros) put(buf, cap, n, spaces, pad);
  put(buf, cap, n, sign, ns);
  if (zeros) put(buf, cap, n, zerostr, pad);
  put(buf, cap, n, body, tl);
  if (left) put(buf, cap, n, spaces, pad);
}

/* the text of an Eval Log: fmt with its conversions filled from v (checked by the reader:
 * width and precision at most 64) */
static void evalFormat(char* buf, size_t cap, const char* fmt, const double* v, int nv) {
  size_t n = 0;
  int k = 0;
  buf[0] = '\0';
  for (const char* p = fmt; *p;) {
    if (*p != '%') {
      size_t l = strcspn(p, "%");
      put(buf, cap, &n, p, l);
      p += l;
    } else if (p[1] == '%') {
      put(buf, cap, &n, "%", 1);
      p += 2;
    } else {
      p++;
      putConv(buf, cap, &n, &p, k < nv ? v[k] : NAN);
      k++;
    }
  }
}

/* the engine maneuver an Eval jump goes to: -2 the end of the run, -1 nowhere */
static int evalJump(const cmDrivMan* dm, const cmDmCmd* c) {
  if (c->jend) return -2;
  if (!c->jhasrel) return c->target;
  int f = dm->man[dm->cur].fileNo;
  if (c->ejump == 1) {
    f += c->jrel;
    if (f >= dm->nfile || !dm->fileFirst) return -2;   /* past the last one: the end */
    return dm->fileFirst[f < 0 ? 0 : f];
  }
  if (!dm->fileFirst) return -1;
  int k = dm->fileFirst[f] + c->jrel;
  return k < dm->fileFirst[f + 1] ? k : -1;
}

/* the statement of an Eval command */
static void evalStmt(cmDrivMan* dm, cmDmCmd* c, double t) {
  if (c->ejump) {
    int k = evalJump(dm, c);
    if (k != -1) dm->pendJump = k;
    return;
  }
  if (!c->elog) {
    (void)cm_qSet(dm->dict, c->qidx, cm_exprStep(&c->ev->ex, dm->dict, dm->dt));
    return;
  }
  if (!dm->logfn) return;
  double v[CM_DM_MAXARGS];
  for (int k = 0; k < c->nargs; k++) v[k] = cm_exprStep(&c->args[k].ex, dm->dict, dm->dt);
  char msg[512];
  evalFormat(msg, sizeof msg, c->name, v, c->nargs);
  dm->logfn(dm->loguser, t, 0, msg);
}

/* the Eval commands of cmd[c0..c0+n): each cycle, or once per maneuver (first) */
static void runEvals(cmDrivMan* dm, int c0, int n, double t) {
  if (!dm->done || !dm->dict) return;
  for (int i = c0; i < c0 + n; i++) {
    cmDmCmd* c = &dm->cmd[i];
    if (c->op != CM_DM_EVAL) continue;
    if (c->efirst) {
      if (dm->done[i] || (c->efirst == 2 && !condTrue(dm, c->fcond))) continue;
      dm->done[i] = 1;
    } else if (c->econd && !condTrue(dm, c->econd)) {
      continue;
    }
    evalStmt(dm, c, t);
  }
}

/* the external input's Velocity at file time tf: linear between the rows, the end rows held
 * outside; the hint makes a forward run O(1) per cycle */
static __attribute__((noinline)) double owAt(cmDrivMan* dm, double tf) {
  const double* t = dm->owT;
  int n = dm->owN, i = dm->owHint;
  if (tf <= t[0]) return dm->owV[0];
  if (tf >= t[n - 1]) return dm->owV[n - 1];
  if (i < 0 || i >= n - 1 || t[i] > tf) i = 0;
  while (i < n - 2 && t[i + 1] <= tf) i++;
  dm->owHint = i;
  double u = (tf - t[i]) / (t[i + 1] - t[i]);
  return dm->owV[i] + u * (dm->owV[i + 1] - dm->owV[i]);
}

static double clamp01(double v) { return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v; }

/* the lane offset path of the steering Driver at distance x [m] from the start of the
 * running maneuver, with its slope and curvature: in a Driver maneuver with a distance
 * limit d the offset goes from the one at its start o0 to its own o1 as
 * o0 + (o1 - o0)(1 - cos(pi x/d))/2, otherwise it steps to o1; past the end of a
 * distance-limited maneuver the path continues into the next maneuvers (in their order,
 * jumps are not foreseen) as long as they steer by Driver; curv NULL: not wanted */
static double laneOffAt(const cmDrivMan* dm, double x, double* slope, double* curv) {
  double o0 = dm->laneOff0;
  *slope = 0.0;
  if (curv) *curv = 0.0;
  for (int k = dm->cur; k < dm->nman; k++) {
    const cmDmMan* m = &dm->man[k];
    if (m->lat != CM_DM_LAT_DRIVER) return o0;
    if (!(m->dlimit > 0.0)) return m->laneOff;
    if (x <= m->dlimit) {
      /* a maneuver that keeps the offset (h = +0): o0 + h (1 - cu) is o0 + 0 (1 - cu >= 0)
       * and h w su is +0 (su >= 0 for pi u in [0, pi]), without the sine and cosine; the
       * curvature h w^2 cu would carry the sign of cu, so only when it is not wanted */
      if (!curv && m->laneOff == o0) return o0 + 0.0;
      const double pi = 3.141592653589793;
      double u = x > 0.0 ? x / m->dlimit : 0.0, h = 0.5 * (m->laneOff - o0), w = pi / m->dlimit;
      double su, cu;
      cmu_sincos(pi * u, &su, &cu);
      if (x > 0.0) {
        *slope = h * w * su;
        if (curv) *curv = h * w * w * cu;
      }
      return o0 + h * (1.0 - cu);
    }
    x -= m->dlimit;
    o0 = m->laneOff;
  }
  return o0;
}

/* the outputs of the running maneuver at maneuver time tm */
static void outputs(cmDrivMan* dm, double tm, double dt) {
  const cmDmMan* m = &dm->man[dm->cur];
  cmDmInputs* o = &dm->out;
  if (m->lon == CM_DM_LONG_MANUAL) {
    double* dst[4] = {&o->gas, &o->brake, &o->clutch, &o->brakePark};
    for (int k = 0; k < 4; k++)
      if (m->ped[k].set) *dst[k] = clamp01(cm_dmRampAt(&m->ped[k], dm->v0[k], tm));
    const cmDmRamp* g = &m->ped[CM_DM_GEAR];
    if (g->set && tm >= g->t0 - DM_TEPS) {
      double v = g->offset ? dm->v0[CM_DM_GEAR] + g->value : g->value;
      o->gearNo = (int)lround(v);
    }
  }
  if ((m->lon == CM_DM_LONG_SPEED || m->lon == CM_DM_LONG_STOP) && !dm->noSpeed) {
    double v = qv(dm, dm->vxP, dm->vxIdx);
    double rotv = dm->rotvIdx >= 0 ? qv(dm, dm->rotvP, dm->rotvIdx) : NAN;
    double vt = m->vTrgt, decel = m->decel;
    /* no speed given: keep the one at the start, or move off at the cruising speed */
    if (vt < 0.0) vt = dm->vStart > dm->drv.prm.vStand ? dm->vStart : dm->drv.prm.vCruise;
    /* Stop 0 <dist>: v0^2 / (2 dist) from the speed at the start */
    if (m->lon == CM_DM_LONG_STOP && !(decel > 0.0))
      decel = dm->vStart > dm->drv.prm.vStand ? dm->vStart * dm->vStart / (2.0 * m->stopDist)
                                              : dm->drv.prm.aDown;
    cm_dmSpeedStep(&dm->drv, m->lon == CM_DM_LONG_STOP ? CM_DM_SPD_STOP : CM_DM_SPD_TRACK, vt,
                   decel, v, rotv, dt, o);
    o->selectorCtrl = 1;
  }
  if (m->lon == CM_DM_LONG_EXTV && !dm->noSpeed && dm->owN > 0) {
    double v = qv(dm, dm->vxP, dm->vxIdx);
    double rotv = dm->rotvIdx >= 0 ? qv(dm, dm->rotvP, dm->rotvIdx) : NAN;
    cm_dmSpeedStep(&dm->drv, CM_DM_SPD_TRACK, dm->owVNow > 0.0 ? dm->owVNow : 0.0, 0.0, v, rotv,
                   dt, o);
    o->selectorCtrl = 1;
  }
  if (m->lon == CM_DM_LONG_BACK && !dm->noSpeed) {
    /* backwards: the speed controller on -vx in the reverse gear, no gear choice; the
     * clutch slips below vClutch as in gear 1 */
    double v = -qv(dm, dm->vxP, dm->vxIdx);
    dm->drv.aUpMan = m->decel;
    cm_dmSpeedStep(&dm->drv, CM_DM_SPD_TRACK, m->vTrgt, 0.0, v, NAN, dt, o);
    const cmDmDrvPrm* p = &dm->drv.prm;
    o->gearNo = -1;
    o->selectorCtrl = -1;
    o->clutch = v < p->vClutch ? p->clutchStart * (1.0 - (v > 0.0 ? v : 0.0) / p->vClutch) : 0.0;
  }
  if (m->lat == CM_DM_LAT_STEP) o->steerAng = cm_dmRampAt(&m->steer, dm->steer0, tm);
  else if (m->lat == CM_DM_LAT_SWEEP) o->steerAng = cm_dmSweepAt(&m->sweep, dm->steer0, tm);
  else if (m->lat == CM_DM_LAT_SINUS) o->steerAng = cm_dmSinusAt(&m->sinus, dm->steer0, tm);
  else if (m->lat == CM_DM_LAT_DRIVER && !dm->noPose) {
    double v = qv(dm, dm->vxP, dm->vxIdx), sl, sl2;
    const cmDmDrvPrm* p = &dm->drv.prm;
    /* the path at the front axle and its curvature at the preview point */
    double xf = dm->manDist + p->wheelbase, xa = xf + cm_dmPreview(p, v);
    cmDmPath path;
    o->laneOffset = laneOffAt(dm, dm->manDist, &sl, NULL);    /* curvatures not used */
    path.off = laneOffAt(dm, xf, &path.slope, NULL);
    double offA = laneOffAt(dm, xa, &sl2, &path.curvAhead);
    path.steady = sl == 0.0 && path.slope == 0.0 && sl2 == 0.0 && offA == path.off;
    o->steerAng = cm_dmSteerStep(&dm->drv, qv(dm, dm->txP, dm->txIdx), qv(dm, dm->tyP, dm->tyIdx),
                                 qv(dm, dm->yawP, dm->yawIdx), v, &path, o->steerAng, dt);
  }
}

/* DM.Steer.AngVel/AngAcc by differences of the cycles, the gear asked for, DM.Shifting,
 * the laps of a closed road */
static void derived(cmDrivMan* dm, double dt) {
  cmDmInputs* o = &dm->out;
  if (dm->nstep > 0 && dt > 0.0) {
    double w = (o->steerAng - dm->steerPrev) / dt;
    o->steerAngAcc = dm->nstep > 1 ? (w - o->steerAngVel) / dt : 0.0;
    o->steerAngVel = w;
  }
  dm->steerPrev = o->steerAng;
  if (dm->nstep < 2) dm->nstep++;
  o->gearNoTrgt = o->gearNo;
  o->shifting = dm->drv.shiftLeft > 0.0;
  o->lapTime += dt;
  if (dm->lapLen > 0.0 && dm->sRoadIdx >= 0) {
    double sr = cm_qGet(dm->dict, dm->sRoadIdx);
    if (dm->sRoadSet && dm->sRoadPrev > 0.75 * dm->lapLen && sr < 0.25 * dm->lapLen) {
      o->lapNo++;
      o->lapTime = 0.0;
    }
    dm->sRoadPrev = sr;
    dm->sRoadSet = 1;
  }
}

static int dmCalc(void* self, const cmStepCtx* ctx) {
  cmDrivMan* dm = self;
  double t = ctx->t, s = curDist(dm);
  int warn = 0;
  dm->dt = ctx->dt;
  if (!dm->started) {
    dm->started = 1;
    dm->tglob0 = t;
    dm->dglob0 = s;
    if (dm->extInpStarted) dm->extInpT0 = t;   /* no ExtInp commands: from the start */
    if (dm->nman > 0) startMan(dm, 0, t, s);
  }
  /* the jump an Eval asked for in the previous cycle */
  if (dm->pendJump != -1 && !dm->ended && dm->nman > 0) {
    int k = dm->pendJump;
    dm->pendJump = -1;
    if (k == -2) {
      dm->ended = 1;
      if (ctx->end) {
        *ctx->end = 1;
        snprintf(ctx->endmsg, ctx->nendmsg, "ManJump(\"END\") (DrivMan %d)", dm->cur);
      }
      return 0;
    }
    startMan(dm, k, t, s);
  }
  if (dm->ended || dm->nman == 0) {
    if (dm->ngcmd > 0) {
      if (runCmds(dm, dm->gcmd0, dm->ngcmd, t - dm->tglob0, s - dm->dglob0, ctx, &warn) == -3)
        return -1;
      runEvals(dm, dm->gcmd0, dm->ngcmd, t);
    }
    return warn;
  }
  if (manOver(dm, t - dm->tman0, s - dm->dman0)) {
    if (dm->cur + 1 >= dm->nman) {
      dm->ended = 1;
      if (ctx->end) {
        *ctx->end = 1;
        snprintf(ctx->endmsg, ctx->nendmsg, "end of the last maneuver (DrivMan %d)", dm->cur);
      }
      dm->manTime = t - dm->tman0;
      dm->manDist = s - dm->dman0;
      return 0;
    }
    startMan(dm, dm->cur + 1, t, s);
  }
  /* a jump starts the target at once; bounded so that a jump loop cannot hang a cycle */
  /* no commands: runCmds would return -1 (nothing to run) */
  int jmp = dm->ngcmd > 0
                ? runCmds(dm, dm->gcmd0, dm->ngcmd, t - dm->tglob0, s - dm->dglob0, ctx, &warn)
                : -1;
  for (int guard = 0; guard <= dm->nman && jmp != -3; guard++) {
    if (jmp >= 0) startMan(dm, jmp, t, s);
    const cmDmMan* m = &dm->man[dm->cur];
    jmp = m->ncmd > 0 ? runCmds(dm, m->cmd0, m->ncmd, t - dm->tman0, s - dm->dman0, ctx, &warn)
                      : -1;
    if (jmp < 0) break;
  }
  if (jmp == -3) return -1;   /* LogErrS with ErrorClass abort */
  dm->manNo = dm->cur;
  dm->manTime = t - dm->tman0;
  dm->manDist = s - dm->dman0;
  if (dm->owN > 0 && dm->extInpOn) dm->owVNow = owAt(dm, t - dm->extInpT0);
  outputs(dm, dm->manTime, ctx->dt);
  derived(dm, ctx->dt);
  /* Eval last: its writes win over the maneuver's outputs */
  runEvals(dm, dm->gcmd0, dm->ngcmd, t);
  const cmDmMan* m = &dm->man[dm->cur];
  runEvals(dm, m->cmd0, m->ncmd, t);
  return warn;
}

const cmKind cm_kindDrivMan = {"Maneuver", dmParams, 2,
                               "maneuver sequence: Manual pedals, speed control, Stop, Step/Sinus/Driver "
                               "steering, commands",
                               dmCreate, dmReg, dmStart, dmCalc, cm_dmFree};
