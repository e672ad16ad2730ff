/* test_sim.c - the run context and step loop, exercised with model families that
 * live only in this test: a damped oscillator, a cycle-order probe, a failing model */
#include <float.h>
#include <stdlib.h>

#include "sim.h"
#include "test.h"

/* ---- damped oscillator m x'' + c x' + k x = 0, semi-implicit Euler ---- */
typedef struct Osc {
  double m, c, k, x, v, a;
} Osc;

static const cmParam oscParams[] = {
    {"m", 1, 1.0, 1e-6, 1e6, "kg", 1.0, "mass"},
    {"c", 1, 0.0, 0.0, 1e6, "Ns/m", 1.0, "damping"},
    {"k", 1, 1.0, 0.0, 1e9, "N/m", 1.0, "stiffness"},
    {"x0", 1, 0.0, -1e3, 1e3, "m", 1.0, "initial position"},
};

static void* oscCreate(const double* prm, char* err, size_t nerr) {
  (void)err;
  (void)nerr;
  Osc* o = calloc(1, sizeof *o);
  if (!o) return NULL;
  o->m = prm[0];
  o->c = prm[1];
  o->k = prm[2];
  o->x = prm[3];
  return o;
}

static int oscReg(void* self, cmDict* d, const char* prefix, char* err, size_t nerr) {
  Osc* o = self;
  char n[64];
  snprintf(n, sizeof n, "%s.x", prefix);
  if (cm_dictAdd(d, n, "m", CM_QDOUBLE, &o->x) < 0) { snprintf(err, nerr, "dup %s", n); return -1; }
  snprintf(n, sizeof n, "%s.v", prefix);
  if (cm_dictAdd(d, n, "m/s", CM_QDOUBLE, &o->v) < 0) { snprintf(err, nerr, "dup %s", n); return -1; }
  snprintf(n, sizeof n, "%s.a", prefix);
  if (cm_dictAdd(d, n, "m/s^2", CM_QDOUBLE, &o->a) < 0) { snprintf(err, nerr, "dup %s", n); return -1; }
  return 0;
}

static int oscCalc(void* self, const cmStepCtx* ctx) {
  Osc* o = self;
  o->a = -(o->c * o->v + o->k * o->x) / o->m;
  o->v += ctx->dt * o->a;
  o->x += ctx->dt * o->v;
  return 0;
}

static const cmKind oscKind = {"Damped", oscParams, 4, "test oscillator", oscCreate, oscReg,
                               NULL, oscCalc, free};
static const cmKind* const oscKinds[] = {&oscKind, NULL};
static const cmFamily oscFamily = {"Osc", CM_SLOT_VEHICLE, oscKinds};

/* ---- a probe that logs its slot each cycle (order test) ---- */
typedef struct Probe {
  int slot;
  int* log;
  int* nlog;
} Probe;

static int g_log[64];          /* test-only state: the order the probes ran in */
static int g_nlog;

static void* probeCreate(const double* prm, char* err, size_t nerr) {
  (void)err;
  (void)nerr;
  Probe* p = calloc(1, sizeof *p);
  if (p) p->slot = (int)prm[0];
  return p;
}
static int probeCalc(void* self, const cmStepCtx* ctx) {
  (void)ctx;
  Probe* p = self;
  if (g_nlog < 64) g_log[g_nlog++] = p->slot;
  return 0;
}
static const cmParam probeParams[] = {{"slot", 1, 0, 0, 20, "-", 1, "slot"}};
static const cmKind probeKind = {"Probe", probeParams, 1, "", probeCreate, NULL, NULL, probeCalc, free};
static const cmKind* const probeKinds[] = {&probeKind, NULL};
static const cmFamily probeBrake = {"Brake", CM_SLOT_BRAKE, probeKinds};
static const cmFamily probeDM = {"DrivMan", CM_SLOT_DRIVMAN, probeKinds};
static const cmFamily probeTire = {"Tire", CM_SLOT_TIRE, probeKinds};
static const cmFamily probeIn = {"IO_In", CM_SLOT_IO_IN, probeKinds};

/* ---- a model that fails at a given cycle: by NaN or by returning an error ---- */
typedef struct Bad {
  double when, how, q, r;
} Bad;
static void* badCreate(const double* prm, char* err, size_t nerr) {
  (void)err;
  (void)nerr;
  Bad* b = calloc(1, sizeof *b);
  if (b) { b->when = prm[0]; b->how = prm[1]; }
  return b;
}
static int badReg(void* self, cmDict* d, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  (void)err;
  (void)nerr;
  Bad* b = self;
  return cm_dictAdd(d, "Bad.q", "", CM_QDOUBLE, &b->q) < 0 ||
                 cm_dictAdd(d, "Bad.r", "", CM_QDOUBLE, &b->r) < 0
             ? -1
             : 0;
}
static int badCalc(void* self, const cmStepCtx* ctx) {
  Bad* b = self;
  if ((double)ctx->cycle < b->when) return 0;
  if (b->how == 0) { b->q = NAN; return 0; }
  if (b->how == 1) { snprintf(ctx->err, ctx->nerr, "pressure out of range"); return -1; }
  if (b->how == 3) { b->q = b->r = DBL_MAX; return 0; }    /* finite, but the sum overflows */
  if (b->how == 4) { b->r = -INFINITY; return 0; }
  snprintf(ctx->err, ctx->nerr, "clamped");
  return 1;
}
static const cmParam badParams[] = {{"when", 1, 0, 0, 1e9, "-", 1, ""}, {"how", 1, 0, 0, 4, "-", 1, ""}};
static const cmKind badKind = {"Bad", badParams, 2, "", badCreate, badReg, NULL, badCalc, free};
static const cmKind* const badKinds[] = {&badKind, NULL};
static const cmFamily badFamily = {"Test", CM_SLOT_TRAILER, badKinds};

/* ---- n <= 23 adjacent quantities (one run: with n = 23 the eight-wide turns and the last
 * eight read again from the end; 4 <= n < 8 two groups of four, n < 4 single doubles);
 * element idx becomes NaN (how 0) or -Inf (how 1) at cycle when ---- */
typedef struct Arr {
  double when, idx, how, n, x[23];
} Arr;
static void* arrCreate(const double* prm, char* err, size_t nerr) {
  (void)err;
  (void)nerr;
  Arr* a = calloc(1, sizeof *a);
  if (a) { a->when = prm[0]; a->idx = prm[1]; a->how = prm[2]; a->n = prm[3]; }
  return a;
}
static int arrReg(void* self, cmDict* d, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  (void)err;
  (void)nerr;
  Arr* a = self;
  for (int i = 0; i < (int)a->n; i++) {
    char name[32];
    snprintf(name, sizeof name, "Arr.x%d", i);
    if (cm_dictAdd(d, name, "", CM_QDOUBLE, &a->x[i]) < 0) return -1;
  }
  return 0;
}
static int arrCalc(void* self, const cmStepCtx* ctx) {
  Arr* a = self;
  for (int i = 0; i < 23; i++) a->x[i] = 1e300;    /* finite; the sum overflows to no error */
  if ((double)ctx->cycle >= a->when) a->x[(int)a->idx] = a->how == 0 ? NAN : -INFINITY;
  return 0;
}
static const cmParam arrParams[] = {{"when", 1, 0, 0, 1e9, "-", 1, ""}, {"idx", 1, 0, 0, 22, "-", 1, ""},
                                    {"how", 1, 0, 0, 1, "-", 1, ""}, {"n", 1, 23, 1, 23, "-", 1, ""}};
static const cmKind arrKind = {"Arr", arrParams, 4, "", arrCreate, arrReg, NULL, arrCalc, free};
static const cmKind* const arrKinds[] = {&arrKind, NULL};
static const cmFamily arrFamily = {"Test", CM_SLOT_TRAILER, arrKinds};

static cmSim* newSim(double dt, double tend) {
  cmSimConfig cfg = {dt, tend, 0};
  char err[256];
  return cm_simNew(&cfg, err, sizeof err);
}

static void time_and_end(void) {
  cmSim* s = newSim(0.001, 2.5);
  ENSURE(s != NULL);
  char err[256];
  ENSURE(cm_simStart(s, err, sizeof err) == 0);
  int rc, n = 0;
  while ((rc = cm_simStep(s)) == CM_SIM_RUNNING) n++;
  ENSURE(rc == CM_SIM_ENDED);
  ENSURE(n + 1 == 2500);                       /* 2.5 s / 1 ms */
  ENSURE(s->time == 2500 * 0.001);             /* a product, no accumulated error */
  ENSURE(s->cycleno == 2500);
  cmDict* d = cm_simDict(s);
  ENSURE(cm_dictFind(d, "Time") >= 0 && cm_dictFind(d, "DeltaT") >= 0);
  ENSURE(cm_dictFind(d, "CycleNo") >= 0 && cm_dictFind(d, "Time.Global") >= 0);
  ENSURE(cm_qGet(d, cm_dictFind(d, "DeltaT")) == 0.001);
  cm_simFree(s);
}

static void bad_config(void) {
  cmSimConfig cfg = {0.0, 1.0, 0};
  char err[256];
  ENSURE(cm_simNew(&cfg, err, sizeof err) == NULL);
  ENSURE_STR(err, "step 0 s outside (0, 1] or end time not finite");
}

/* the oscillator against its closed form: x(t) = x0 e^{-zeta w t} (cos wd t + zeta w/wd sin wd t) */
static void oscillator_closed_form(void) {
  double m = 2.0, c = 0.8, k = 50.0, x0 = 0.1, dt = 1e-4, T = 3.0;
  cmSim* s = newSim(dt, T);
  ENSURE(s != NULL);
  char err[256];
  double prm[4] = {m, c, k, x0};
  ENSURE(cm_simAddModel(s, &oscFamily, &oscKind, prm, "Osc", err, sizeof err) == 0);
  ENSURE(cm_simStart(s, err, sizeof err) == 0);
  int ix = cm_dictFind(cm_simDict(s), "Osc.x");
  ENSURE(ix >= 0);
  double w = sqrt(k / m), zeta = c / (2 * sqrt(k * m)), wd = w * sqrt(1 - zeta * zeta);
  double maxerr = 0;
  int rc;
  while ((rc = cm_simStep(s)) == CM_SIM_RUNNING || rc == CM_SIM_ENDED) {
    double t = s->time;
    double xe = x0 * exp(-zeta * w * t) * (cos(wd * t) + zeta * w / wd * sin(wd * t));
    double e = fabs(cm_qGet(cm_simDict(s), ix) - xe);
    if (e > maxerr) maxerr = e;
    if (rc == CM_SIM_ENDED) break;
  }
  /* semi-implicit Euler is first order: error ~ x0 * w * dt * (w t) / 2 at most */
  ENSURE(maxerr < x0 * w * dt * w * T);
  ENSURE(maxerr > 0);                         /* it is a numerical solution, not the formula */
  cm_simFree(s);
}

static void cycle_order(void) {
  cmSim* s = newSim(0.01, 0.02);
  ENSURE(s != NULL);
  char err[256];
  /* added in scrambled order; the cycle runs IO_In, DrivMan, Brake, Tire */
  double tire = CM_SLOT_TIRE, brake = CM_SLOT_BRAKE, dm = CM_SLOT_DRIVMAN, in = CM_SLOT_IO_IN;
  ENSURE(cm_simAddModel(s, &probeTire, &probeKind, &tire, "", err, sizeof err) == 0);
  ENSURE(cm_simAddModel(s, &probeBrake, &probeKind, &brake, "", err, sizeof err) == 0);
  ENSURE(cm_simAddModel(s, &probeDM, &probeKind, &dm, "", err, sizeof err) == 0);
  ENSURE(cm_simAddModel(s, &probeIn, &probeKind, &in, "", err, sizeof err) == 0);
  ENSURE(cm_simStart(s, err, sizeof err) == 0);
  g_nlog = 0;
  ENSURE(cm_simStep(s) == CM_SIM_RUNNING);
  ENSURE(cm_simStep(s) == CM_SIM_ENDED);
  ENSURE(g_nlog == 8);
  int want[8] = {CM_SLOT_IO_IN, CM_SLOT_DRIVMAN, CM_SLOT_BRAKE, CM_SLOT_TIRE,
                 CM_SLOT_IO_IN, CM_SLOT_DRIVMAN, CM_SLOT_BRAKE, CM_SLOT_TIRE};
  for (int i = 0; i < 8; i++) ENSURE(g_log[i] == want[i]);
  cm_simFree(s);
}

/* a DVA Abs write at DM reaches the vehicle-slot model in the same cycle */
static void dva_in_cycle(void) {
  cmSim* s = newSim(0.001, 0);
  ENSURE(s != NULL);
  char err[256];
  double prm[4] = {1.0, 0.0, 100.0, 0.0};
  ENSURE(cm_simAddModel(s, &oscFamily, &oscKind, prm, "O", err, sizeof err) == 0);
  ENSURE(cm_simStart(s, err, sizeof err) == 0);
  cmDict* d = cm_simDict(s);
  int ix = cm_dictFind(d, "O.x"), iv = cm_dictFind(d, "O.v");
  ENSURE(cm_dvaWrite(cm_simDva(s), ix, CM_DVA_ABS, 0.5, 0, 3, 0, CM_DVA_DM) == CM_DVA_OK);
  /* cycle 1: x forced to 0.5 before calc: a = -k x, v = dt a, x = 0.5 + dt v */
  ENSURE(cm_simStep(s) == CM_SIM_RUNNING);
  double a = -100.0 * 0.5, v = 0.001 * a, x = 0.5 + 0.001 * v;
  ENSURE_NEAR(cm_qGet(d, iv), v, 1e-15);
  ENSURE_NEAR(cm_qGet(d, ix), x, 1e-15);
  cm_simFree(s);
}

static void nan_ends_run(void) {
  cmSim* s = newSim(0.001, 1.0);
  ENSURE(s != NULL);
  char err[256];
  double prm[2] = {5, 0};
  ENSURE(cm_simAddModel(s, &badFamily, &badKind, prm, "", err, sizeof err) == 0);
  ENSURE(cm_simStart(s, err, sizeof err) == 0);
  int rc, n = 0;
  while ((rc = cm_simStep(s)) == CM_SIM_RUNNING) n++;
  ENSURE(rc == CM_SIM_ERROR);
  ENSURE(n == 5);                              /* cycles 0..4 fine, cycle 5 NaN */
  ENSURE_STR(cm_simError(s), "t = 0.006 s: Bad.q became NaN");
  cm_simFree(s);
}

/* the check sums the quantities: huge finite values whose sum overflows are no error; an
 * infinite one is, named as such */
static void huge_finite_is_fine(void) {
  for (int how = 3; how <= 4; how++) {
    cmSim* s = newSim(0.001, 0.05);
    ENSURE(s != NULL);
    char err[256];
    double prm[2] = {5, how};
    ENSURE(cm_simAddModel(s, &badFamily, &badKind, prm, "", err, sizeof err) == 0);
    ENSURE(cm_simStart(s, err, sizeof err) == 0);
    int rc, n = 0;
    while ((rc = cm_simStep(s)) == CM_SIM_RUNNING) n++;
    if (how == 3) {
      ENSURE(rc == CM_SIM_ENDED && n == 49);
    } else {
      ENSURE(rc == CM_SIM_ERROR && n == 5);
      ENSURE_STR(cm_simError(s), "t = 0.006 s: Bad.r became infinite");
    }
    cm_simFree(s);
  }
}

/* every position of a long run is checked (vector lanes and the tail), NaN and Inf */
static void nan_in_long_run(void) {
  static const int lens[] = {23, 8, 9, 15, 16, 17, 7, 6, 5, 4, 3, 2, 1};
  for (int how = 0; how <= 1; how++)
    for (int ln = 0; ln < (int)(sizeof lens / sizeof lens[0]); ln++)
      for (int idx = 0; idx < lens[ln]; idx++) {
        cmSim* s = newSim(0.001, 0.05);
        ENSURE(s != NULL);
        char err[256], want[64];
        double prm[4] = {3, idx, how, lens[ln]};
        ENSURE(cm_simAddModel(s, &arrFamily, &arrKind, prm, "", err, sizeof err) == 0);
        ENSURE(cm_simStart(s, err, sizeof err) == 0);
        int rc, n = 0;
        while ((rc = cm_simStep(s)) == CM_SIM_RUNNING) n++;
        ENSURE(rc == CM_SIM_ERROR && n == 3);
        snprintf(want, sizeof want, "t = 0.004 s: Arr.x%d became %s", idx, how == 0 ? "NaN" : "infinite");
        ENSURE_STR(cm_simError(s), want);
        cm_simFree(s);
      }
}

static void model_error_and_warning(void) {
  cmSim* s = newSim(0.001, 1.0);
  ENSURE(s != NULL);
  char err[256];
  double prm[2] = {3, 1};
  ENSURE(cm_simAddModel(s, &badFamily, &badKind, prm, "", err, sizeof err) == 0);
  ENSURE(cm_simStart(s, err, sizeof err) == 0);
  int rc;
  while ((rc = cm_simStep(s)) == CM_SIM_RUNNING) {}
  ENSURE(rc == CM_SIM_ERROR);
  ENSURE_STR(cm_simError(s), "t = 0.003 s: Test Bad: pressure out of range");
  cm_simFree(s);
  /* a recoverable problem is counted, the run goes on */
  s = newSim(0.001, 0.01);
  ENSURE(s != NULL);
  prm[1] = 2;
  ENSURE(cm_simAddModel(s, &badFamily, &badKind, prm, "", err, sizeof err) == 0);
  ENSURE(cm_simStart(s, err, sizeof err) == 0);
  while ((rc = cm_simStep(s)) == CM_SIM_RUNNING) {}
  ENSURE(rc == CM_SIM_ENDED);
  ENSURE(s->nwarn == 7);                       /* cycles 3..9 */
  ENSURE_STR(s->warn, "clamped");
  cm_simFree(s);
}

/* two runs in one process do not influence each other */
static void two_runs_independent(void) {
  cmSim* a = newSim(0.001, 1.0);
  cmSim* b = newSim(0.001, 1.0);
  ENSURE(a && b);
  char err[256];
  double pa[4] = {1, 0.1, 10, 1.0}, pb[4] = {1, 0.1, 10, 1.0};
  ENSURE(cm_simAddModel(a, &oscFamily, &oscKind, pa, "O", err, sizeof err) == 0);
  ENSURE(cm_simAddModel(b, &oscFamily, &oscKind, pb, "O", err, sizeof err) == 0);
  ENSURE(cm_simStart(a, err, sizeof err) == 0 && cm_simStart(b, err, sizeof err) == 0);
  /* interleaved stepping, and a DVA write in a only */
  ENSURE(cm_dvaWrite(cm_simDva(a), cm_dictFind(cm_simDict(a), "O.x"), CM_DVA_OFF, 0.0, 0, -1, 0,
                     CM_DVA_DM) == CM_DVA_OK);
  int ra, rb;
  do {
    ra = cm_simStep(a);
    rb = cm_simStep(b);
  } while (ra == CM_SIM_RUNNING && rb == CM_SIM_RUNNING);
  ENSURE(ra == CM_SIM_ENDED && rb == CM_SIM_ENDED);
  ENSURE(cm_qGet(cm_simDict(a), cm_dictFind(cm_simDict(a), "O.x")) ==
         cm_qGet(cm_simDict(b), cm_dictFind(cm_simDict(b), "O.x")));   /* offset 0: same bits */
  ENSURE(cm_dvaCount(cm_simDva(b)) == 0);
  cm_simFree(a);
  cm_simFree(b);
}

const cmtTest test_sim[] = {
    {"sim.time_and_end", time_and_end},
    {"sim.bad_config", bad_config},
    {"sim.oscillator_closed_form", oscillator_closed_form},
    {"sim.cycle_order", cycle_order},
    {"sim.dva_in_cycle", dva_in_cycle},
    {"sim.nan_ends_run", nan_ends_run},
    {"sim.nan_in_long_run", nan_in_long_run},
    {"sim.huge_finite_is_fine", huge_finite_is_fine},
    {"sim.model_error_and_warning", model_error_and_warning},
    {"sim.two_runs_independent", two_runs_independent},
    {NULL, NULL},
};
