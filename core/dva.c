/* dva.c - DVA write requests and their application per access point (spec A.3) */
#include "dva.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct cmDvaWr {
  int qidx;                   /* dictionary index; -1 = free slot */
  cmDvaMode mode;
  cmDvaAp ap;
  double val;                 /* absolute value, offset or factor */
  double val2;                /* offset of FacOff / FacOffRamp, else 0 */
  long left;                  /* applications still to do; -1 = until released */
  long nramp;                 /* ramp length in cycles (ramp modes) */
  long k;                     /* applications done so far */
} cmDvaWr;

struct cmDva {
  struct cmDvaHead h;         /* h.n: active writes (first: dva.h reads it) */
  int cap;
  cmDvaWr* wr;                /* (cap x 1) */
};

/* spec A.3, in enum order */
static const char* const modeNames[CM_DVA_NMODE] = {
    "Abs", "Off", "Fac", "FacOff", "AbsRamp", "OffRamp", "FacRamp", "FacOffRamp"};
static const char* const apNames[CM_DVA_NAP] = {"IO_In", "IO_Out", "DM"};

cmDva* cm_dvaNew(int capacity) {
  if (capacity <= 0) capacity = CM_DVA_CAPACITY;
  if (capacity > CM_DVA_MAXCAP) return NULL;
  cmDva* v = calloc(1, sizeof *v);
  if (!v) return NULL;
  v->wr = calloc((size_t)capacity, sizeof *v->wr);
  if (!v->wr) { free(v); return NULL; }
  v->cap = capacity;
  for (int i = 0; i < capacity; i++) v->wr[i].qidx = -1;
  return v;
}

void cm_dvaFree(cmDva* v) {
  if (!v) return;
  free(v->wr);
  free(v);
}

int cm_dvaCapacity(const cmDva* v) {
  return v ? v->cap : 0;
}

int cm_dvaModeFromName(const char* name) {
  if (!name) return -1;
  for (int i = 0; i < CM_DVA_NMODE; i++) {
    if (strcmp(name, modeNames[i]) == 0) return i;
  }
  return -1;
}

int cm_dvaApFromName(const char* name) {
  if (!name) return -1;
  for (int i = 0; i < CM_DVA_NAP; i++) {
    if (strcmp(name, apNames[i]) == 0) return i;
  }
  return -1;
}

const char* cm_dvaModeName(cmDvaMode mode) {
  return (unsigned)mode < CM_DVA_NMODE ? modeNames[mode] : NULL;
}

const char* cm_dvaApName(cmDvaAp ap) {
  return (unsigned)ap < CM_DVA_NAP ? apNames[ap] : NULL;
}

int cm_dvaIsRamp(cmDvaMode mode) {
  return mode == CM_DVA_ABSRAMP || mode == CM_DVA_OFFRAMP || mode == CM_DVA_FACRAMP ||
         mode == CM_DVA_FACOFFRAMP;
}

static cmDvaWr* find(cmDva* v, int qidx) {
  for (int i = 0; i < v->cap; i++) {
    if (v->wr[i].qidx == qidx) return &v->wr[i];
  }
  return NULL;
}

static void drop(cmDva* v, cmDvaWr* w) {
  w->qidx = -1;
  v->h.n--;
}

int cm_dvaRelease(cmDva* v, int qidx) {
  if (!v || qidx < 0) return CM_DVA_EINVAL;
  cmDvaWr* w = find(v, qidx);
  if (!w) return CM_DVA_ENOENT;
  drop(v, w);
  return CM_DVA_OK;
}

void cm_dvaReleaseAll(cmDva* v) {
  if (!v) return;
  for (int i = 0; i < v->cap; i++) v->wr[i].qidx = -1;
  v->h.n = 0;
}

int cm_dvaWrite(cmDva* v, int qidx, cmDvaMode mode, double value, double value2, long ncycles,
                long nramp, cmDvaAp ap) {
  if (!v || qidx < 0 || (unsigned)mode >= CM_DVA_NMODE || (unsigned)ap >= CM_DVA_NAP) {
    return CM_DVA_EINVAL;
  }
  int ramp = cm_dvaIsRamp(mode);
  int two = mode == CM_DVA_FACOFF || mode == CM_DVA_FACOFFRAMP;
  if (ncycles < -1 || (ramp && nramp < 0) || !isfinite(value) || (two && !isfinite(value2))) {
    return CM_DVA_EINVAL;
  }
  /* a new write replaces the old one; 0 cycles leaves nothing behind */
  cmDvaWr* w = find(v, qidx);
  if (ncycles == 0) {
    if (w) drop(v, w);
    return CM_DVA_OK;
  }
  if (!w) {
    w = find(v, -1);
    if (!w) return CM_DVA_EFULL;
    v->h.n++;
  }
  *w = (cmDvaWr){qidx, mode, ap, value, two ? value2 : 0.0, ncycles, ramp ? nramp : 0, 0};
  return CM_DVA_OK;
}

/* nCyclesRamp given as a number: a non-negative integer that fits a long */
static int rampCount(double x, long* out) {
  if (!isfinite(x) || x < 0 || x > 1e15 || floor(x) != x) return CM_DVA_EARGS;
  *out = (long)x;
  return CM_DVA_OK;
}

int cm_dvaWriteArgs(cmDva* v, int qidx, cmDvaMode mode, cmDvaAp ap, long ncycles, double val,
                    const double* extra, int nextra) {
  /* spec A.3: Val2 "used to specify offset or ramp in some modes", nCyclesRamp last */
  static const int need[CM_DVA_NMODE] = {0, 0, 0, 1, 1, 1, 1, 2};
  if ((unsigned)mode >= CM_DVA_NMODE) return CM_DVA_EINVAL;
  if (nextra != need[mode] || (nextra > 0 && !extra)) return CM_DVA_EARGS;
  double val2 = 0.0;
  long nramp = 0;
  int rc = CM_DVA_OK;
  switch (mode) {
  case CM_DVA_FACOFF: val2 = extra[0]; break;
  case CM_DVA_ABSRAMP:
  case CM_DVA_OFFRAMP:
  case CM_DVA_FACRAMP: rc = rampCount(extra[0], &nramp); break;
  case CM_DVA_FACOFFRAMP:
    val2 = extra[0];
    rc = rampCount(extra[1], &nramp);
    break;
  default: break;
  }
  if (rc) return rc;
  return cm_dvaWrite(v, qidx, mode, val, val2, ncycles, nramp, ap);
}

int cm_dvaCount(const cmDva* v) {
  return v ? v->h.n : 0;
}

int cm_dvaActive(const cmDva* v, int qidx) {
  if (!v || qidx < 0) return 0;
  for (int i = 0; i < v->cap; i++) {
    if (v->wr[i].qidx == qidx) return 1;
  }
  return 0;
}

/* value of one write at its k-th application, from the quantity's current value o */
static double target(const cmDvaWr* w, double o) {
  double b = 1.0;
  if (cm_dvaIsRamp(w->mode) && w->k < w->nramp) b = (double)w->k / (double)w->nramp;
  switch (w->mode) {
  case CM_DVA_ABS: return w->val;
  case CM_DVA_OFF: return o + w->val;
  case CM_DVA_FAC: return o * w->val;
  case CM_DVA_FACOFF: return o * w->val + w->val2;
  /* ramps fade the parameter from its neutral value; (1-b)*p0 + b*p1 is exact at b = 1 */
  case CM_DVA_ABSRAMP: return (1.0 - b) * o + b * w->val;
  case CM_DVA_OFFRAMP: return o + b * w->val;
  case CM_DVA_FACRAMP: return o * ((1.0 - b) + b * w->val);
  case CM_DVA_FACOFFRAMP: return o * ((1.0 - b) + b * w->val) + b * w->val2;
  case CM_DVA_NMODE: break;
  }
  return o;
}

int cm_dvaApplyAll(cmDva* v, cmDict* d, cmDvaAp ap) {
  if (!v || !d || (unsigned)ap >= CM_DVA_NAP) return CM_DVA_EINVAL;
  int nw = 0, bad = 0;
  for (int i = 0; i < v->cap && v->h.n > 0; i++) {
    cmDvaWr* w = &v->wr[i];
    if (w->qidx < 0 || w->ap != ap) continue;
    if (w->qidx >= cm_dictCount(d)) { drop(v, w); bad = 1; continue; }
    w->k++;
    cm_qSet(d, w->qidx, target(w, cm_qGet(d, w->qidx)));
    nw++;
    /* the duration is over after this cycle */
    if (w->left > 0 && --w->left == 0) drop(v, w);
  }
  return bad ? CM_DVA_EQIDX : nw;
}

const char* cm_dvaStrError(int code) {
  switch (code) {
  case CM_DVA_OK: return "ok";
  case CM_DVA_EINVAL: return "invalid DVA write (index, mode, access point, duration or value)";
  case CM_DVA_EFULL: return "too many simultaneous DVA writes";
  case CM_DVA_EARGS: return "wrong arguments for the DVA mode";
  case CM_DVA_ENOENT: return "no active DVA write for that quantity";
  case CM_DVA_EQIDX: return "DVA write names a quantity the dictionary lacks";
  }
  return "unknown error";
}
