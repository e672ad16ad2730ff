/* dict.c - the data dictionary: registration, hash lookup, glob, typed access by index */
#include "dict.h"

#include <float.h>
#include <fnmatch.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct cmQuant {
  char* name;                 /* "name\0unit\0" in one block */
  const char* unit;           /* points into the name block */
  cmtQType type;
  void* ptr;
  size_t len;                 /* strlen(name) */
  uint32_t hash;              /* hash of name, kept for rehashing */
} cmQuant;

struct cmDict {
  cmQuant* q;                 /* registered quantities                     (n x 1) */
  int n, cap;
  int* slot;                  /* open-addressing hash: index+1, 0 = empty  (nslot x 1) */
  size_t nslot;               /* power of two, kept at least 2*n */
};

/* FNV-1a over len bytes */
static uint32_t hashName(const char* s, size_t len) {
  uint32_t h = 2166136261u;
  for (size_t i = 0; i < len; i++) {
    h ^= (uint32_t)(unsigned char)s[i];
    h *= 16777619u;
  }
  return h;
}

cmDict* cm_dictNew(void) {
  return calloc(1, sizeof(cmDict));
}

void cm_dictFree(cmDict* d) {
  if (!d) return;
  for (int i = 0; i < d->n; i++) free(d->q[i].name);
  free(d->q);
  free(d->slot);
  free(d);
}

int cm_dictNameOk(const char* name) {
  if (!name || !*name) return 0;
  for (const char* c = name; *c; c++) {
    if (*c < 0x21 || *c > 0x7E) return 0;
  }
  return 1;
}

static int unitOk(const char* unit) {
  for (const char* c = unit; *c; c++) {
    if (*c < 0x20 || *c > 0x7E) return 0;
  }
  return 1;
}

/* index of name[0..len) with hash h, or -1 */
static int lookup(const cmDict* d, const char* name, size_t len, uint32_t h) {
  if (!d->nslot) return -1;
  size_t mask = d->nslot - 1;
  for (size_t s = h & mask;; s = (s + 1) & mask) {
    int v = d->slot[s];
    if (!v) return -1;
    const cmQuant* q = &d->q[v - 1];
    if (q->hash == h && q->len == len && memcmp(q->name, name, len) == 0) return v - 1;
  }
}

static void slotInsert(int* slot, size_t nslot, uint32_t h, int i) {
  size_t mask = nslot - 1;
  size_t s = h & mask;
  while (slot[s]) s = (s + 1) & mask;
  slot[s] = i + 1;
}

/* make room for one more quantity in both the array and the hash */
static int reserve(cmDict* d) {
  if (d->n == INT_MAX - 1) return CM_DICT_ENOMEM;
  if (d->n == d->cap) {
    int cap = d->cap ? (d->cap > INT_MAX / 2 ? INT_MAX - 1 : d->cap * 2) : 64;
    cmQuant* q = realloc(d->q, (size_t)cap * sizeof *q);
    if (!q) return CM_DICT_ENOMEM;
    d->q = q;
    d->cap = cap;
  }
  /* load factor at most 1/2 keeps probe chains short */
  if ((size_t)(d->n + 1) * 2 > d->nslot) {
    size_t nslot = d->nslot ? d->nslot * 2 : 128;
    int* slot = calloc(nslot, sizeof *slot);
    if (!slot) return CM_DICT_ENOMEM;
    for (int i = 0; i < d->n; i++) slotInsert(slot, nslot, d->q[i].hash, i);
    free(d->slot);
    d->slot = slot;
    d->nslot = nslot;
  }
  return CM_DICT_OK;
}

int cm_dictAdd(cmDict* d, const char* name, const char* unit, cmtQType type, void* ptr) {
  if (!d || !ptr) return CM_DICT_EINVAL;
  if (type != CM_QDOUBLE && type != CM_QFLOAT && type != CM_QINT && type != CM_QUCHAR) {
    return CM_DICT_EINVAL;
  }
  if (!cm_dictNameOk(name)) return CM_DICT_ENAME;
  if (!unit) unit = "";
  if (!unitOk(unit)) return CM_DICT_EINVAL;
  size_t nlen = strlen(name), ulen = strlen(unit);
  uint32_t h = hashName(name, nlen);
  if (lookup(d, name, nlen, h) >= 0) return CM_DICT_EDUP;
  int rc = reserve(d);
  if (rc) return rc;
  char* blk = malloc(nlen + ulen + 2);
  if (!blk) return CM_DICT_ENOMEM;
  memcpy(blk, name, nlen + 1);
  memcpy(blk + nlen + 1, unit, ulen + 1);
  int i = d->n++;
  d->q[i] = (cmQuant){blk, blk + nlen + 1, type, ptr, nlen, h};
  slotInsert(d->slot, d->nslot, h, i);
  return i;
}

int cm_dictAddGeneral(cmDict* d, double* time, double* deltat, int* cycleno,
                      double* timeglobal, double* timewc) {
  /* spec 12.1 */
  static const struct { const char* name; const char* unit; cmtQType type; } gen[] = {
      {"Time", "s", CM_QDOUBLE}, {"DeltaT", "s", CM_QDOUBLE}, {"CycleNo", "-", CM_QINT},
      {"Time.Global", "s", CM_QDOUBLE}, {"Time.WC", "s", CM_QDOUBLE}};
  void* ptr[] = {time, deltat, cycleno, timeglobal, timewc};
  if (!d) return CM_DICT_EINVAL;
  for (size_t k = 0; k < sizeof gen / sizeof gen[0]; k++) {
    if (!ptr[k]) continue;
    int rc = cm_dictAdd(d, gen[k].name, gen[k].unit, gen[k].type, ptr[k]);
    if (rc < 0) return rc;
  }
  return CM_DICT_OK;
}

int cm_dictCount(const cmDict* d) {
  return d ? d->n : 0;
}

int cm_dictFindN(const cmDict* d, const char* name, size_t len) {
  if (!d || !name) return CM_DICT_ENOENT;
  int i = lookup(d, name, len, hashName(name, len));
  return i >= 0 ? i : CM_DICT_ENOENT;
}

int cm_dictFind(const cmDict* d, const char* name) {
  if (!name) return CM_DICT_ENOENT;
  return cm_dictFindN(d, name, strlen(name));
}

int cm_dictGlob(const cmDict* d, const char* pattern, int* idx, int max) {
  if (!d || !pattern || !*pattern || max < 0 || (max > 0 && !idx)) return CM_DICT_EINVAL;
  int nmatch = 0;
  for (int i = 0; i < d->n; i++) {
    /* no FNM_PERIOD / FNM_PATHNAME: '.' and '/' are ordinary characters */
    if (fnmatch(pattern, d->q[i].name, 0) != 0) continue;
    if (nmatch < max) idx[nmatch] = i;
    if (nmatch < INT_MAX) nmatch++;
  }
  return nmatch;
}

static int inRange(const cmDict* d, int i) {
  return d && i >= 0 && i < d->n;
}

const char* cm_dictName(const cmDict* d, int i) {
  return inRange(d, i) ? d->q[i].name : NULL;
}

const char* cm_dictUnit(const cmDict* d, int i) {
  return inRange(d, i) ? d->q[i].unit : NULL;
}

cmtQType cm_dictType(const cmDict* d, int i) {
  return inRange(d, i) ? d->q[i].type : CM_QDOUBLE;
}

const char* cm_qTypeName(cmtQType t) {
  switch (t) {
  case CM_QDOUBLE: return "double";
  case CM_QFLOAT: return "float";
  case CM_QINT: return "int";
  case CM_QUCHAR: return "uchar";
  }
  return "?";
}

int cm_dictColumn(const cmDict* d, int i, cmColumn* col) {
  if (!inRange(d, i) || !col) return CM_DICT_ERANGE;
  const cmQuant* q = &d->q[i];
  *col = (cmColumn){q->name, q->unit, q->type, q->ptr};
  return CM_DICT_OK;
}

int cm_dictColumns(const cmDict* d, const int* idx, int n, cmColumn* cols) {
  if (n < 0 || (n > 0 && (!idx || !cols))) return CM_DICT_ERANGE;
  for (int k = 0; k < n; k++) {
    int rc = cm_dictColumn(d, idx[k], &cols[k]);
    if (rc) return rc;
  }
  return CM_DICT_OK;
}

double cm_qGet(const cmDict* d, int i) {
  if (!inRange(d, i)) return NAN;
  const cmQuant* q = &d->q[i];
  switch (q->type) {
  case CM_QDOUBLE: return *(const double*)q->ptr;
  case CM_QFLOAT: return (double)*(const float*)q->ptr;
  case CM_QINT: return (double)*(const int*)q->ptr;
  case CM_QUCHAR: return (double)*(const unsigned char*)q->ptr;
  }
  return NAN;
}

/* round to nearest, halves away from zero, saturate to [lo, hi]; NaN gives 0 */
static double roundSat(double v, double lo, double hi) {
  if (isnan(v)) return 0.0;
  v = v < 0 ? -floor(-v + 0.5) : floor(v + 0.5);
  return v < lo ? lo : v > hi ? hi : v;
}

int cm_qSet(cmDict* d, int i, double v) {
  if (!inRange(d, i)) return CM_DICT_ERANGE;
  cmQuant* q = &d->q[i];
  switch (q->type) {
  case CM_QDOUBLE: *(double*)q->ptr = v; break;
  case CM_QFLOAT:
    /* out-of-range double to float is undefined in C: saturate to +-inf as IEEE would */
    *(float*)q->ptr = v > FLT_MAX ? HUGE_VALF : v < -FLT_MAX ? -HUGE_VALF : (float)v;
    break;
  case CM_QINT: *(int*)q->ptr = (int)roundSat(v, (double)INT_MIN, (double)INT_MAX); break;
  case CM_QUCHAR: *(unsigned char*)q->ptr = (unsigned char)roundSat(v, 0.0, 255.0); break;
  }
  return CM_DICT_OK;
}

const char* cm_dictStrError(int code) {
  switch (code) {
  case CM_DICT_OK: return "ok";
  case CM_DICT_EINVAL: return "invalid argument";
  case CM_DICT_ENAME: return "invalid quantity name (empty, blank or non-printable character)";
  case CM_DICT_EDUP: return "quantity already registered";
  case CM_DICT_ENOMEM: return "out of memory";
  case CM_DICT_ENOENT: return "no such quantity";
  case CM_DICT_ERANGE: return "quantity index out of range";
  }
  return "unknown error";
}
