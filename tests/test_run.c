/* test_run.c - one run to result files: selection, decimation, end status,
 * crash safety, determinism. Uses a test-only model family. */
#include <dirent.h>
#include <stdint.h>
#include <stdlib.h>

#include "run.h"
#include "test.h"

static unsigned char* slurp(const char* path, size_t* n);

/* x(t) = t^2 / 2 exactly on the grid: v integrates 1, x integrates v (trapezoid) */
typedef struct Ramp {
  double x, v, fail_at, q;
} Ramp;
static void* rampCreate(const double* prm, char* err, size_t nerr) {
  (void)err;
  (void)nerr;
  Ramp* r = calloc(1, sizeof *r);
  if (r) r->fail_at = prm[0];
  return r;
}
static int rampReg(void* self, cmDict* d, const char* prefix, char* err, size_t nerr) {
  (void)prefix;
  (void)err;
  (void)nerr;
  Ramp* r = self;
  if (cm_dictAdd(d, "Ramp.x", "m", CM_QDOUBLE, &r->x) < 0) return -1;
  if (cm_dictAdd(d, "Ramp.v", "m/s", CM_QDOUBLE, &r->v) < 0) return -1;
  if (cm_dictAdd(d, "Other.q", "", CM_QDOUBLE, &r->q) < 0) return -1;
  return 0;
}
static int rampCalc(void* self, const cmStepCtx* c) {
  Ramp* r = self;
  if (r->fail_at > 0 && c->t >= r->fail_at - 1e-12) {
    snprintf(c->err, c->nerr, "tire pressure lost");
    return -1;
  }
  double v0 = r->v;
  r->v += c->dt;
  r->x += 0.5 * (v0 + r->v) * c->dt;
  return 0;
}
static const cmParam rampParams[] = {{"fail_at", 1, 0, 0, 1e9, "s", 1, ""}};
static const cmKind rampKind = {"Ramp", rampParams, 1, "", rampCreate, rampReg, NULL, rampCalc, free};
static const cmKind* const rampKinds[] = {&rampKind, NULL};
static const cmFamily rampFamily = {"Test", CM_SLOT_VEHICLE, rampKinds};

static cmSim* mk(double dt, double tend, double fail_at) {
  cmSimConfig cfg = {dt, tend, 0};
  char err[256];
  cmSim* s = cm_simNew(&cfg, err, sizeof err);
  if (!s) return NULL;
  if (cm_simAddModel(s, &rampFamily, &rampKind, &fail_at, "", err, sizeof err) < 0) {
    cm_simFree(s);
    return NULL;
  }
  /* the model's state, for snapshots: x and v of the ramp */
  Ramp* r = s->model[0].self;
  if (cm_simAddState(s, "VhclStartCond.Ramp.xv", &r->x, 2) < 0 || cm_simStart(s, err, sizeof err) < 0) {
    cm_simFree(s);
    return NULL;
  }
  return s;
}

/* run to a snapshot at t1; a second run started from it ends where one long run ends */
static void snapshot_continue(void) {
  char base[600], err[300], p[700];
  snprintf(base, sizeof base, "%s/snap", cmt_tmpdir());
  cmSim* s = mk(0.001, 1.0, 0);
  ENSURE(s != NULL);
  cmRunConfig rc;
  memset(&rc, 0, sizeof rc);
  rc.base = base;
  rc.want_snapshot = 1;
  rc.snapshot_t = 0.4;
  cmRunResult res;
  ENSURE(cm_run(s, &rc, &res, err, sizeof err) == 0 && res.snapshot);
  double xlong = ((Ramp*)s->model[0].self)->x;
  cm_simFree(s);
  /* read the snapshot by hand: the line "VhclStartCond.Ramp.xv = x<TAB>v" */
  snprintf(p, sizeof p, "%s.snapshot.info", base);
  size_t n;
  unsigned char* b = slurp(p, &n);
  ENSURE(b != NULL);
  b[n] = 0;
  const char* l = strstr((char*)b, "VhclStartCond.Ramp.xv = ");
  ENSURE(l != NULL);
  char* e;
  double x = strtod(l + 24, &e), v = strtod(e, NULL);
  ENSURE(strstr((char*)b, "Snapshot.Time = 0.40000000000000002\n") != NULL);
  free(b);
  ENSURE_NEAR(v, 0.4, 1e-12);
  ENSURE_NEAR(x, 0.5 * 0.4 * 0.4, 1e-12);
  /* start from it: 0.6 s more gives the state of the 1 s run */
  s = mk(0.001, 0.6, 0);
  ENSURE(s != NULL);
  Ramp* r = s->model[0].self;
  r->x = x;
  r->v = v;
  while (cm_simStep(s) == CM_SIM_RUNNING) {}
  ENSURE(r->x == xlong);                      /* 17 digits: the state round-trips exactly */
  cm_simFree(s);
}

static int nwarn;
static void countWarn(void* ud, double t, const char* level, const char* msg) {
  (void)ud;
  (void)t;
  (void)msg;
  if (strcmp(level, "warning") == 0) nwarn++;
}

static void selection(void) {
  cmSim* s = mk(0.001, 1, 0);
  ENSURE(s != NULL);
  const char* pat[] = {"Ramp.*", "Ramp.x", "Nothing.*", "Cycle*"};
  int* idx;
  int n;
  nwarn = 0;
  ENSURE(cm_runSelect(s->dict, pat, 4, &idx, &n, countWarn, NULL) == 0);
  /* Time first, then Ramp.x, Ramp.v in registration order, no duplicate, then CycleNo */
  ENSURE(n == 4);
  ENSURE_STR(cm_dictName(s->dict, idx[0]), "Time");
  ENSURE_STR(cm_dictName(s->dict, idx[1]), "Ramp.x");
  ENSURE_STR(cm_dictName(s->dict, idx[2]), "Ramp.v");
  ENSURE_STR(cm_dictName(s->dict, idx[3]), "CycleNo");
  ENSURE(nwarn == 1);
  free(idx);
  ENSURE(cm_runSelect(s->dict, NULL, 0, &idx, &n, NULL, NULL) == 0);
  ENSURE(n == cm_dictCount(s->dict));
  free(idx);
  cm_simFree(s);
}

/* little-endian doubles of an ERG record, read by hand: 16-byte header then records */
static double rd64(const unsigned char* p) {
  uint64_t u = 0;
  for (int i = 7; i >= 0; i--) u = (u << 8) | p[i];
  double d;
  memcpy(&d, &u, sizeof d);
  return d;
}

static unsigned char* slurp(const char* path, size_t* n) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  unsigned char* b = malloc(1 << 22);
  *n = b ? fread(b, 1, 1 << 22, f) : 0;
  fclose(f);
  return b;
}

static int countTmp(const char* dir) {
  DIR* d = opendir(dir);
  int n = 0;
  struct dirent* e;
  while (d && (e = readdir(d)) != NULL) n += strstr(e->d_name, ".tmp") != NULL;
  if (d) closedir(d);
  return n;
}

static void completed_run(void) {
  cmSim* s = mk(0.001, 2.0, 0);
  ENSURE(s != NULL);
  char base[600], err[300];
  snprintf(base, sizeof base, "%s/ramp", cmt_tmpdir());
  const char* pat[] = {"Ramp.x"};
  cmRunConfig rc;
  memset(&rc, 0, sizeof rc);
  rc.base = base;
  rc.pattern = pat;
  rc.npattern = 1;
  rc.dtout = 0.01;
  rc.wopt.date = 1;
  cmRunResult res;
  ENSURE(cm_run(s, &rc, &res, err, sizeof err) == 0);
  ENSURE(res.completed && res.cycles == 2000 && res.rows == 201 && res.ncol == 2);
  cm_simFree(s);
  char p[700];
  snprintf(p, sizeof p, "%s.erg", base);
  size_t n;
  unsigned char* b = slurp(p, &n);
  ENSURE(b != NULL);
  ENSURE(n == 16 + 201 * 16);                 /* Time + Ramp.x, 8 bytes each */
  for (int r = 0; r <= 200; r += 25) {
    double t = rd64(b + 16 + (size_t)r * 16), x = rd64(b + 16 + (size_t)r * 16 + 8);
    ENSURE(t == r * 10 * 0.001);              /* Time = cycle * dt, as a product */
    ENSURE_NEAR(x, 0.5 * t * t, 1e-12);       /* the trapezoid rule is exact for t^2/2 */
  }
  free(b);
  ENSURE(countTmp(cmt_tmpdir()) == 0);
}

/* a run that fails mid-way keeps a readable result up to that time, says why */
static void aborted_run(void) {
  cmSim* s = mk(0.001, 5.0, 1.5);
  ENSURE(s != NULL);
  char base[600], err[300];
  snprintf(base, sizeof base, "%s/abort", cmt_tmpdir());
  cmRunConfig rc;
  memset(&rc, 0, sizeof rc);
  rc.base = base;
  rc.dtout = 0.1;
  rc.format[0] = "erg";
  rc.format[1] = "csv";
  rc.nformat = 2;
  cmRunResult res;
  ENSURE(cm_run(s, &rc, &res, err, sizeof err) == 1);
  ENSURE(!res.completed);
  ENSURE_STR(res.msg, "t = 1.5 s: Test Ramp: tire pressure lost");
  ENSURE(res.rows == 16);                     /* t = 0, 0.1, ..., 1.5 */
  cm_simFree(s);
  char p[700];
  size_t n;
  snprintf(p, sizeof p, "%s.erg.info", base);
  unsigned char* info = slurp(p, &n);
  ENSURE(info != NULL);
  info[n] = 0;
  ENSURE(strstr((char*)info, "SimEnd.Status = aborted") != NULL);
  free(info);
  snprintf(p, sizeof p, "%s.csv", base);
  unsigned char* csv = slurp(p, &n);
  ENSURE(csv != NULL);
  int lines = 0;
  for (size_t i = 0; i < n; i++) lines += csv[i] == '\n';
  ENSURE(lines == 2 + 16);                    /* names, units, rows */
  free(csv);
  ENSURE(countTmp(cmt_tmpdir()) == 0);
}

/* the same run twice: byte-identical files */
static void determinism(void) {
  unsigned char* b[2];
  size_t n[2];
  for (int k = 0; k < 2; k++) {
    cmSim* s = mk(0.0005, 1.0, 0);
    ENSURE(s != NULL);
    char base[600], err[300], p[700];
    snprintf(base, sizeof base, "%s/det%d", cmt_tmpdir(), k);
    cmRunConfig rc;
    memset(&rc, 0, sizeof rc);
    rc.base = base;
    rc.wopt.date = 1700000000;
    rc.wopt.testrun = "det";
    cmRunResult res;
    ENSURE(cm_run(s, &rc, &res, err, sizeof err) == 0);
    cm_simFree(s);
    snprintf(p, sizeof p, "%s.erg", base);
    b[k] = slurp(p, &n[k]);
    ENSURE(b[k] != NULL);
  }
  ENSURE(n[0] == n[1] && memcmp(b[0], b[1], n[0]) == 0);
  free(b[0]);
  free(b[1]);
}

static void unwritable(void) {
  cmSim* s = mk(0.001, 0.1, 0);
  ENSURE(s != NULL);
  char err[300];
  cmRunConfig rc;
  memset(&rc, 0, sizeof rc);
  rc.base = "/nonexistent-dir/x";
  cmRunResult res;
  ENSURE(cm_run(s, &rc, &res, err, sizeof err) == -1);
  ENSURE(strstr(err, "/nonexistent-dir/x") != NULL);
  cm_simFree(s);
}

const cmtTest test_run[] = {
    {"run.selection", selection},
    {"run.completed_run", completed_run},
    {"run.aborted_run", aborted_run},
    {"run.determinism", determinism},
    {"run.unwritable", unwritable},
    {"run.snapshot_continue", snapshot_continue},
    {NULL, NULL},
};
