/* sim.c - the run context and the step loop */
#include "sim.h"

#include "util/clones.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* runs of adjacent checked doubles shorter than this are checked one by one */
#define CM_CHECK_RUNMIN 8
_Static_assert(CM_CHECK_RUNMIN >= 8, "checkSum reads a run's last eight doubles from its end");

cmSim* cm_simNew(const cmSimConfig* cfg, char* err, size_t nerr) {
  if (!(cfg->dt > 0.0) || !(cfg->dt <= 1.0) || !isfinite(cfg->tend)) {
    snprintf(err, nerr, "step %g s outside (0, 1] or end time not finite", cfg->dt);
    return NULL;
  }
  cmSim* s = calloc(1, sizeof *s);
  if (!s) { snprintf(err, nerr, "out of memory"); return NULL; }
  s->cfg = *cfg;
  s->dict = cm_dictNew();
  s->dva = cm_dvaNew(cfg->dva_capacity);
  if (!s->dict || !s->dva) {
    snprintf(err, nerr, "out of memory");
    cm_simFree(s);
    return NULL;
  }
  s->deltat = cfg->dt;
  /* the end as a cycle count: no drift from adding dt up */
  if (cfg->tend > 0) s->nend = (long)ceil(cfg->tend / cfg->dt - 1e-9);
  int rc = cm_dictAddGeneral(s->dict, &s->time, &s->deltat, &s->cycleno, &s->timeglobal, NULL);
  if (rc != CM_DICT_OK) {
    snprintf(err, nerr, "general quantities: %s", cm_dictStrError(rc));
    cm_simFree(s);
    return NULL;
  }
  return s;
}

void cm_simFree(cmSim* s) {
  if (!s) return;
  for (int i = 0; i < s->nmodel; i++)
    if (s->model[i].kind->destroy) s->model[i].kind->destroy(s->model[i].self);
  cm_dvaFree(s->dva);
  cm_dictFree(s->dict);
  free(s->checkidx);
  free(s->checkrun);
  free(s->checkone);
  free(s->checkquad);
  free(s);
}

int cm_simAddModel(cmSim* s, const cmFamily* fam, const cmKind* kind, const double* prm,
                   const char* prefix, char* err, size_t nerr) {
  if (s->started) { snprintf(err, nerr, "%s: models are added before start", kind->name); return -1; }
  if (s->nmodel >= CM_MAXMODEL) { snprintf(err, nerr, "more than %d models", CM_MAXMODEL); return -1; }
  char msg[400] = "";
  void* self = kind->create(prm, msg, sizeof msg);
  if (!self) {
    snprintf(err, nerr, "%s %s: %s", fam->name, kind->name, msg[0] ? msg : "cannot create");
    return -1;
  }
  return cm_simAddInstance(s, fam, kind, self, prefix, err, nerr);
}

int cm_simAddInstance(cmSim* s, const cmFamily* fam, const cmKind* kind, void* self,
                      const char* prefix, char* err, size_t nerr) {
  char msg[400] = "";
  if (s->started || s->nmodel >= CM_MAXMODEL) {
    if (kind->destroy) kind->destroy(self);
    snprintf(err, nerr, "%s %s: cannot add a model now", fam->name, kind->name);
    return -1;
  }
  cmModelInst* m = &s->model[s->nmodel];
  m->kind = kind;
  m->family = fam;
  m->self = self;
  snprintf(m->prefix, sizeof m->prefix, "%s", prefix ? prefix : "");
  s->nmodel++;
  if (kind->reg && kind->reg(self, s->dict, m->prefix, msg, sizeof msg) < 0) {
    snprintf(err, nerr, "%s %s: %s", fam->name, kind->name, msg);
    return -1;
  }
  return 0;
}

int cm_simAddState(cmSim* s, const char* name, double* ptr, int n) {
  if (s->nstate >= CM_MAXSTATE || n < 1 || strlen(name) >= sizeof s->state[0].name ||
      cm_simFindState(s, name))
    return -1;
  cmStateVar* v = &s->state[s->nstate++];
  snprintf(v->name, sizeof v->name, "%s", name);
  v->ptr = ptr;
  v->n = n;
  return 0;
}

cmStateVar* cm_simFindState(cmSim* s, const char* name) {
  for (int i = 0; i < s->nstate; i++)
    if (strcmp(s->state[i].name, name) == 0) return &s->state[i];
  return NULL;
}

/* stable order by cycle slot: insertion sort, the model count is small */
static void orderModels(cmSim* s) {
  for (int i = 1; i < s->nmodel; i++) {
    cmModelInst m = s->model[i];
    int j = i;
    while (j > 0 && s->model[j - 1].family->slot > m.family->slot) {
      s->model[j] = s->model[j - 1];
      j--;
    }
    s->model[j] = m;
  }
}

static int cmpAddr(const void* a, const void* b) {
  uintptr_t x = *(const uintptr_t*)a, y = *(const uintptr_t*)b;
  return (x > y) - (x < y);
}

int cm_simStart(cmSim* s, char* err, size_t nerr) {
  orderModels(s);
  /* where the DVA writes go in between (cm_simStep) */
  static const cmtSlot last[3] = {CM_SLOT_IO_IN, CM_SLOT_DRIVMAN, CM_SLOT_TRAILER};
  for (int j = 0, k = 0; j < 3; j++) {
    while (k < s->nmodel && s->model[k].family->slot <= last[j]) k++;
    s->slotEnd[j] = k;
  }
  char msg[400];
  for (int i = 0; i < s->nmodel; i++) {
    const cmModelInst* m = &s->model[i];
    msg[0] = '\0';
    if (m->kind->start && m->kind->start(m->self, msg, sizeof msg) < 0) {
      snprintf(err, nerr, "%s %s: %s", m->family->name, m->kind->name, msg);
      return -1;
    }
  }
  /* every double quantity is checked for NaN/Inf after each cycle: their addresses sorted
   * and joined into runs of adjacent doubles (the models' quantities are mostly fields
   * side by side: DM_DLC's 340 are 17 runs), read as arrays in the loop */
  int n = cm_dictCount(s->dict);
  size_t cap = (size_t)(n > 0 ? n : 1);
  s->checkidx = malloc(cap * sizeof *s->checkidx);
  s->checkrun = malloc(cap * sizeof *s->checkrun);
  s->checkone = malloc(cap * sizeof *s->checkone);
  s->checkquad = malloc(cap * sizeof *s->checkquad);
  uintptr_t* addr = malloc(cap * sizeof *addr);
  if (!s->checkidx || !s->checkrun || !s->checkone || !s->checkquad || !addr) {
    free(addr);
    snprintf(err, nerr, "out of memory");
    return -1;
  }
  s->ncheck = 0;
  for (int i = 0; i < n; i++) {
    cmColumn col;
    /* doubles by address (the loop reads them directly); floats through cm_qGet */
    if (cm_dictType(s->dict, i) == CM_QDOUBLE && cm_dictColumn(s->dict, i, &col) == CM_DICT_OK) {
      addr[s->ncheck] = (uintptr_t)col.ptr;
      s->checkidx[s->ncheck++] = i;
    }
  }
  qsort(addr, (size_t)s->ncheck, sizeof *addr, cmpAddr);
  s->nrun = 0;
  for (int i = 0; i < s->ncheck; i++) {
    if (i > 0 && addr[i] == addr[i - 1]) continue;            /* an alias */
    cmCheckRun* r = s->nrun > 0 ? &s->checkrun[s->nrun - 1] : NULL;
    if (r && addr[i] == (uintptr_t)(r->p + r->n)) r->n++;
    else s->checkrun[s->nrun++] = (cmCheckRun){(const double*)addr[i], 1};
  }
  free(addr);
  /* a short run costs more as a run (the loop's set-up) than as two groups of four (4 to
   * 7 doubles, the middle ones read twice) or as single doubles (1 to 3) */
  int nlong = 0;
  s->nquad = s->none = 0;
  for (int r = 0; r < s->nrun; r++) {
    cmCheckRun run = s->checkrun[r];
    if (run.n >= CM_CHECK_RUNMIN) s->checkrun[nlong++] = run;
    else if (run.n >= 4) {
      s->checkquad[s->nquad++] = run.p;
      s->checkquad[s->nquad++] = run.p + run.n - 4;
    } else
      for (int i = 0; i < run.n; i++) s->checkone[s->none++] = run.p + i;
  }
  s->nrun = nlong;
  s->nfloat = 0;
  for (int i = 0; i < n; i++)
    if (cm_dictType(s->dict, i) == CM_QFLOAT) s->checkidx[s->ncheck + s->nfloat++] = i;
  s->started = 1;
  return 0;
}

/* calculate models k0..k1-1 (in slot order); a fatal problem ends the run */
static int calcModels(cmSim* s, int k0, int k1, const cmStepCtx* ctx) {
  for (int k = k0; k < k1; k++) {
    const cmModelInst* m = &s->model[k];
    ctx->err[0] = '\0';
    int rc = m->kind->calc(m->self, ctx);
    if (rc < 0) {
      snprintf(s->err, sizeof s->err, "t = %.6g s: %s %s: %s", ctx->t, m->family->name,
               m->kind->name, ctx->err[0] ? ctx->err : "failed");
      return -1;
    }
    if (rc > 0) {
      s->nwarn++;
      snprintf(s->warn, sizeof s->warn, "%s", ctx->err);
    }
  }
  return 0;
}

/* the sum of the checked doubles (the runs of adjacent quantities); NaN or Inf if one is.
 * Lanes of four in vector registers (GCC/clang vector extensions, as in util/vec4.h: two
 * SSE2 or one AVX2 add per four doubles; the loads are memcpy, so no alignment is
 * assumed); a chain of ~400 dependent scalar additions would cost its latency,
 * ~4 cycles each, every step. Eight doubles a turn; a run's last eight are read again
 * from its end (every run has at least CM_CHECK_RUNMIN = 8): a double counted twice is
 * still finite if it is, and the run needs no scalar tail. */
typedef double checkLanes __attribute__((vector_size(32)));
CMU_CLONES
static double checkSum(const cmSim* s) {
  checkLanes a0 = {0, 0, 0, 0}, a1 = {0, 0, 0, 0}, u, v;
  for (int r = 0; r < s->nrun; r++) {
    const double* x = s->checkrun[r].p;
    const double* last = x + s->checkrun[r].n - 8;
    for (; x < last; x += 8) {
      memcpy(&u, x, sizeof u);
      memcpy(&v, x + 4, sizeof v);
      a0 += u;
      a1 += v;
    }
    memcpy(&u, last, sizeof u);
    memcpy(&v, last + 4, sizeof v);
    a0 += u;
    a1 += v;
  }
  for (int i = 0; i < s->nquad; i += 2) {
    memcpy(&u, s->checkquad[i], sizeof u);
    memcpy(&v, s->checkquad[i + 1], sizeof v);
    a0 += u;
    a1 += v;
  }
  a0 += a1;
  return (a0[0] + a0[1]) + (a0[2] + a0[3]);
}

/* the state after the cycle: every double quantity finite */
static int healthy(cmSim* s) {
  /* a sum is finite if every term is: one test per cycle, the search only when it is not
   * (NaN and Inf propagate; a sum of finite terms that overflows only sends the check to the
   * search, which then finds nothing) */
  double s1 = checkSum(s), s2 = 0.0;
  int i;
  for (i = 0; i + 1 < s->none; i += 2) {
    s1 += *s->checkone[i];
    s2 += *s->checkone[i + 1];
  }
  if (i < s->none) s1 += *s->checkone[i];
  s1 += s2;
  for (i = 0; i < s->nfloat; i++) s1 += cm_qGet(s->dict, s->checkidx[s->ncheck + i]);
  if (isfinite(s1)) return 1;
  for (i = 0; i < s->ncheck + s->nfloat; i++) {
    double v = cm_qGet(s->dict, s->checkidx[i]);
    if (!isfinite(v)) {
      snprintf(s->err, sizeof s->err, "t = %.6g s: %s became %s", s->time,
               cm_dictName(s->dict, s->checkidx[i]), isnan(v) ? "NaN" : "infinite");
      return 0;
    }
  }
  return 1;
}

int cm_simStep(cmSim* s) {
  char msg[400];
  cmStepCtx ctx = {s->time, s->cfg.dt, s->cycle, msg, sizeof msg, &s->endreq, s->endmsg,
                   sizeof s->endmsg};
  /* DESIGN.md: IO_In -> DVA(IO_In) -> DrivMan -> DVA(DM) -> steering, brake,
   * powertrain, aerodynamics, tires, vehicle body, trailer -> DVA(IO_Out) -> IO_Out */
  if (calcModels(s, 0, s->slotEnd[0], &ctx) < 0) return CM_SIM_ERROR;
  cm_dvaApply(s->dva, s->dict, CM_DVA_IO_IN);
  if (calcModels(s, s->slotEnd[0], s->slotEnd[1], &ctx) < 0) return CM_SIM_ERROR;
  cm_dvaApply(s->dva, s->dict, CM_DVA_DM);
  if (calcModels(s, s->slotEnd[1], s->slotEnd[2], &ctx) < 0) return CM_SIM_ERROR;
  cm_dvaApply(s->dva, s->dict, CM_DVA_IO_OUT);
  if (calcModels(s, s->slotEnd[2], s->nmodel, &ctx) < 0) return CM_SIM_ERROR;
  /* the cycle is done: time advances (as a product, so it never drifts) */
  s->cycle++;
  s->cycleno = (int)(s->cycle & 0x7FFFFFFF);
  s->time = (double)s->cycle * s->cfg.dt;
  s->timeglobal = s->time;
  if (!healthy(s)) return CM_SIM_ERROR;
  if (s->endreq) return CM_SIM_ENDED;
  if (s->nend > 0 && s->cycle >= s->nend) {
    snprintf(s->endmsg, sizeof s->endmsg, "time limit %g s", s->cfg.tend);
    return CM_SIM_ENDED;
  }
  return CM_SIM_RUNNING;
}
