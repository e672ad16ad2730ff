/* read_kc.c - build the K&C chain of one wheel from infofile keys (spec 5.2-5.4). */
#include "read_kc.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "susp/kc_impl.h"

#define MAXARG 4096              /* longest Arg0 / Arg1 sample list */

typedef struct ctx {
  cmiFile* f;
  cmiDiag* dg;
  const cmiProject* proj;
  int side;                      /* CM_KC_LEFT / CM_KC_RIGHT */
  int front;                     /* SuspF: Linear2D q1 is rack travel */
  int com;                       /* reading the Com chain */
} ctx;

typedef struct kindInfo {
  const char* name;
  cmKcKind kind;
  int com, fr2;
} kindInfo;

static const kindInfo kinds[] = {
    {"Linear", CM_KC_LINEAR, 0, 0},           {"Linear2D", CM_KC_LINEAR2D, 0, 0},
    {"MapNL", CM_KC_MAPNL, 0, 0},             {"SetZero", CM_KC_SETZERO, 0, 0},
    {"CoeffConstFr1", CM_KC_COEFFCONST, 1, 0}, {"CoeffConstFr2", CM_KC_COEFFCONST, 1, 1},
    {"SetZero", CM_KC_SETZERO, 1, 0},         {"CoeffLin1DFr1", CM_KC_COEFFLIN1D, 1, 0},
    {"CoeffLin1DFr2", CM_KC_COEFFLIN1D, 1, 1}, {"DisplaceLinFr1", CM_KC_DISPLACELIN, 1, 0},
    {"DisplaceLinFr2", CM_KC_DISPLACELIN, 1, 1},
};
#define NKINDS ((int)(sizeof kinds / sizeof kinds[0]))

static const char* const inKey[CM_KC_NIN] = {"Frc.x", "Frc.y", "Frc.z", "Trq.x",
                                             "Trq.y", "Trq.z", "FrcDamp"};
static const char* const oppKey[CM_KC_NIN] = {"FrcOpp.x", "FrcOpp.y", "FrcOpp.z", "TrqOpp.x",
                                              "TrqOpp.y", "TrqOpp.z", "FrcOppDamp"};

static void key2(char* k, size_t n, const char* a, const char* b) {
  snprintf(k, n, "%s%s", a, b);
}

static void errAt(const ctx* c, const char* key, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void errAt(const ctx* c, const char* key, const char* fmt, ...) {
  char msg[6 * CMI_PATHMAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  const cmiEntry* e = cmi_find(c->f, key);
  if (e)
    cmi_entryError(c->f, e, c->dg, "%s", msg);
  else
    cmi_error(c->dg, c->f->path, 0, key, "%s", msg);
}

static int sideOf(const ctx* c, const char* key, const char* def, int* out) {
  const char* v;
  char w[32] = "", rest[2] = "";
  if (cmi_getStr(c->f, key, def, &v, c->dg) < 0) return -1;
  /* one word; a trailing "# remark" as in the example of spec 5.4.5 is allowed */
  if (sscanf(v, "%31s %1s", w, rest) == 2 && rest[0] != '#') w[0] = 0;
  if (strcmp(w, "left") == 0)
    *out = CM_KC_LEFT;
  else if (strcmp(w, "right") == 0)
    *out = CM_KC_RIGHT;
  else if (strcmp(w, "left+right") == 0)
    *out = CM_KC_LEFT | CM_KC_RIGHT;
  else {
    errAt(c, key, "'%s' is not one of left, right, left+right", v);
    return -1;
  }
  return 0;
}

/* Data.Name: the column list; unknown names skip their column */
static int readNames(const ctx* c, const char* pp, const char* name, cmKcModel* m,
                     int required) {
  char k[512];
  const char* v;
  key2(k, sizeof k, pp, name);
  int rc = cmi_getStr(c->f, k, NULL, &v, c->dg);
  if (rc < 0) return -1;
  if (rc == 0) {
    if (required) cmi_error(c->dg, c->f->path, 0, k, "missing required key");
    return required ? -1 : 0;
  }
  m->ncol = 0;
  const char* p = v;
  while (*p) {
    while (*p == ' ' || *p == '\t') p++;
    if (!*p) break;
    const char* e = p;
    while (*e && *e != ' ' && *e != '\t') e++;
    char w[64];
    size_t n = (size_t)(e - p) < sizeof w - 1 ? (size_t)(e - p) : sizeof w - 1;
    memcpy(w, p, n);
    w[n] = 0;
    if (m->ncol >= CM_KC_MAXCOL) {
      errAt(c, k, "more than %s columns", "16");
      return -1;
    }
    int q = cm_kcQuantity(w);
    if (q < 0 && w[0] != '%')
      cmi_warn(c->dg, c->f->path, cmi_find(c->f, k)->line, k, "unknown coordinate '%s' skipped",
               w);
    m->col[m->ncol++] = q;
    p = e;
  }
  return 0;
}

/* a list of exactly ncol numbers (or one, applied to all); absent: def */
static int readList(const ctx* c, const char* pp, const char* name, int ncol, double def,
                    double* out) {
  char k[512];
  double v[CM_KC_MAXCOL + 1];
  int n;
  key2(k, sizeof k, pp, name);
  for (int j = 0; j < ncol; j++) out[j] = def;
  int rc = cmi_getNums(c->f, k, CM_KC_MAXCOL + 1, v, &n, c->dg);
  if (rc <= 0) return rc;
  if (n == 1 && ncol > 1) {
    for (int j = 0; j < ncol; j++) out[j] = v[0];
  } else if (n == ncol) {
    for (int j = 0; j < ncol; j++) out[j] = v[j];
  } else {
    char want[64];
    snprintf(want, sizeof want, "%d (one per Data.Name entry)", ncol);
    errAt(c, k, "expected %s values", want);
    return -1;
  }
  return 1;
}

/* a strictly increasing sample list times its Fac2SI */
static int readArg(const ctx* c, const char* pp, const char* name, double** out, int* n) {
  char k[512], kf[512];
  key2(k, sizeof k, pp, name);
  snprintf(kf, sizeof kf, "%s%s.Fac2SI", pp, name);
  double* v = malloc(MAXARG * sizeof *v);
  double fac;
  if (!v) return -1;
  int rc = cmi_getNums(c->f, k, MAXARG, v, n, c->dg);
  if (rc == 0) cmi_error(c->dg, c->f->path, 0, k, "missing required key");
  if (rc > 0 && *n == 0) errAt(c, k, "%s", "no values");
  if (rc <= 0 || *n == 0 || cmi_getDbl(c->f, kf, 1.0, &fac, c->dg) < 0) {
    free(v);
    return -1;
  }
  for (int i = 0; i < *n; i++) v[i] *= fac;
  for (int i = 1; i < *n; i++)
    if (!(v[i] > v[i - 1])) {
      errAt(c, k, "%s", "values must increase strictly");
      free(v);
      return -1;
    }
  *out = v;
  return 0;
}

/* a table of nrow x ncol; absent: zeros unless required */
static int readData(const ctx* c, const char* pp, const char* name, int nrow, int ncol,
                    double* out, int required) {
  char k[512];
  cmiTable t;
  key2(k, sizeof k, pp, name);
  int rc = cmi_getTable(c->f, k, ncol, &t, c->dg);
  if (rc < 0) return -1;
  if (rc == 0) {
    if (required) cmi_error(c->dg, c->f->path, 0, k, "missing required key");
    return required ? -1 : 0;
  }
  if (t.nrow != nrow) {
    char want[64];
    snprintf(want, sizeof want, "%d rows, got %d", nrow, t.nrow);
    errAt(c, k, "expected %s", want);
    cmi_tableFree(&t);
    return -1;
  }
  memcpy(out, t.v, (size_t)nrow * (size_t)ncol * sizeof *out);
  cmi_tableFree(&t);
  return 1;
}

static int readLinear(const ctx* c, const char* pp, cmKcModel* m) {
  int want = m->kind == CM_KC_LINEAR2D ? 3 : 2, bad = 0;
  for (int q = 0; q < CM_KC_NQ; q++) {
    char k[512];
    double v[4];
    int n;
    key2(k, sizeof k, pp, cm_kcQuantityName[q]);
    int rc = cmi_getNums(c->f, k, 4, v, &n, c->dg);
    if (rc < 0) {
      bad = 1;
    } else if (rc > 0 && n != want) {
      if (want == 3)
        errAt(c, k, "expected 3 values '%s0 d/dq0 d/dq1' (EQ 18)", cm_kcQuantityName[q]);
      else
        errAt(c, k, "expected 2 values '%s0 d/dq0' (EQ 17)", cm_kcQuantityName[q]);
      bad = 1;
    } else if (rc > 0) {
      for (int i = 0; i < 3; i++) m->c[q][i] = i < n ? v[i] : 0;
    }
  }
  return bad ? -1 : 0;
}

static int readCoeffConst(const ctx* c, const char* pp, cmKcModel* m) {
  double ffac[CM_KC_MAXCOL], tfac[CM_KC_MAXCOL], v[CM_KC_MAXCOL];
  if (readNames(c, pp, "Data.Name", m, 1) < 0) return -1;
  if (readList(c, pp, "Frc.Fac2SI", m->ncol, 1, ffac) < 0) return -1;
  if (readList(c, pp, "Trq.Fac2SI", m->ncol, 1, tfac) < 0) return -1;
  for (int i = 0; i < CM_KC_NIN; i++)
    for (int opp = 0; opp < 2; opp++) {
      int rc = readList(c, pp, opp ? oppKey[i] : inKey[i], m->ncol, 0, v);
      if (rc < 0) return -1;
      for (int j = 0; j < m->ncol; j++) {
        double x = v[j] * (i >= CM_KC_MX && i <= CM_KC_MZ ? tfac[j] : ffac[j]);
        if (opp)
          m->co[j][i] = x;
        else
          m->cs[j][i] = x;
      }
    }
  return 0;
}

static int readCoeffLin1D(const ctx* c, const char* pp, cmKcModel* m) {
  double ffac[CM_KC_MAXCOL], tfac[CM_KC_MAXCOL];
  if (readArg(c, pp, "Arg0", &m->arg0, &m->n0) < 0) return -1;
  if (readNames(c, pp, "Data.Name", m, 1) < 0) return -1;
  if (readList(c, pp, "Frc.Fac2SI", m->ncol, 1, ffac) < 0) return -1;
  if (readList(c, pp, "Trq.Fac2SI", m->ncol, 1, tfac) < 0) return -1;
  size_t blk = (size_t)m->n0 * (size_t)m->ncol;
  m->data = calloc(blk * CM_KC_NIN, sizeof *m->data);
  if (!m->data) return -1;
  for (int i = 0; i < CM_KC_NIN; i++) {
    char name[32];
    snprintf(name, sizeof name, "%s.Data", inKey[i]);
    double* d = m->data + (size_t)i * blk;
    if (readData(c, pp, name, m->n0, m->ncol, d, 0) < 0) return -1;
    for (size_t r = 0; r < blk; r++)
      d[r] *= (i >= CM_KC_MX && i <= CM_KC_MZ ? tfac : ffac)[r % (size_t)m->ncol];
  }
  return 0;
}

static int readDisplaceLin(const ctx* c, const char* pp, cmKcModel* m) {
  char k[512];
  const char* arg;
  key2(k, sizeof k, pp, "Arg");
  if (cmi_reqStr(c->f, k, &arg, c->dg) < 0) return -1;
  m->argIn = -1;
  for (int i = 0; i < CM_KC_NIN; i++)
    if (strcmp(arg, inKey[i]) == 0) m->argIn = i;
  if (m->argIn < 0) {
    errAt(c, k, "'%s' is not one of Frc.x Frc.y Frc.z Trq.x Trq.y Trq.z FrcDamp", arg);
    return -1;
  }
  if (readArg(c, pp, "Arg0", &m->arg0, &m->n0) < 0) return -1;
  if (readNames(c, pp, "Data.Name", m, 1) < 0) return -1;
  if (readList(c, pp, "Data.Fac2SI", m->ncol, 1, m->fac) < 0) return -1;
  m->data = malloc((size_t)m->n0 * (size_t)m->ncol * sizeof *m->data);
  if (!m->data) return -1;
  return readData(c, pp, "Data", m->n0, m->ncol, m->data, 1) < 0 ? -1 : 0;
}

static int readMapNL(const ctx* c, const char* pp, cmKcModel* m) {
  char k[512], a0[32] = "", a1[32] = "";
  const char* arg;
  key2(k, sizeof k, pp, "Arg");
  if (cmi_reqStr(c->f, k, &arg, c->dg) < 0) return -1;
  int na = sscanf(arg, "%31s %31s", a0, a1);
  if (na < 1 || strcmp(a0, "comp") != 0 ||
      (na == 2 && strcmp(a1, "comp") != 0 && strcmp(a1, "steer") != 0)) {
    errAt(c, k, "'%s' is not 'comp', 'comp comp' or 'comp steer'", arg);
    return -1;
  }
  m->q1steer = na == 2 && strcmp(a1, "steer") == 0;
  if (readArg(c, pp, "Arg0", &m->arg0, &m->n0) < 0) return -1;
  if (na == 2 && readArg(c, pp, "Arg1", &m->arg1, &m->n1) < 0) return -1;
  if (readNames(c, pp, "Data.Name", m, 1) < 0) return -1;
  if (readList(c, pp, "Data.Offset", m->ncol, 0, m->off) < 0 ||
      readList(c, pp, "Data.dArg0", m->ncol, 0, m->d0) < 0 ||
      readList(c, pp, "Data.dArg1", m->ncol, 0, m->d1) < 0 ||
      readList(c, pp, "Data.Fac2SI", m->ncol, 1, m->fac) < 0)
    return -1;
  if (na < 2) {
    for (int j = 0; j < m->ncol; j++) m->d1[j] = 0;     /* no Arg1 in 1D */
  }
  int nrow = m->n0 * (m->n1 ? m->n1 : 1);
  m->data = malloc((size_t)nrow * (size_t)m->ncol * sizeof *m->data);
  if (!m->data) return -1;
  return readData(c, pp, "Data", nrow, m->ncol, m->data, 1) < 0 ? -1 : 0;
}

static int readChain(ctx* c, const char* pre, int top, cmKcChain* out);

/* FName: an external parameter set in Data/Chassis */
static int readExternal(ctx* c, const char* key, const char* name, const char* pre,
                        cmKcChain* out) {
  char path[CMI_PATHMAX], tried[4 * CMI_PATHMAX];
  if (!c->proj) {
    errAt(c, key, "cannot look up '%s' without a project", name);
    return -1;
  }
  if (cmi_resolve(c->proj, "Chassis", name, path, sizeof path, tried, sizeof tried) != 0) {
    errAt(c, key, "parameter set '%s' not found in Data/Chassis (tried: %s)", name, tried);
    return -1;
  }
  cmiFile* g;
  if (cmi_readFile(path, c->dg, &g) != 0) return -1;
  ctx sub = *c;
  sub.f = g;
  /* the same keys under the vehicle's prefix ("SuspF.Kin."), else "Kin." */
  char k[512];
  const char* knc = c->com ? "Com." : "Kin.";
  const char* use = pre;
  snprintf(k, sizeof k, "%sN", pre);
  if (!cmi_has(g, k)) {
    snprintf(k, sizeof k, "%s0.Kind", pre);
    if (!cmi_has(g, k)) use = knc;
  }
  int rc = readChain(&sub, use, 0, out);
  cmi_free(g);
  return rc;
}

static int readModel(ctx* c, const char* pre, int i, int n, int top, cmKcChain* out) {
  char p[256], k[512], pp[300];
  snprintf(p, sizeof p, "%s%d.", pre, i);
  const char* fname;
  cmiKind kd;
  key2(k, sizeof k, p, "FName");
  int hasF = cmi_getStr(c->f, k, NULL, &fname, c->dg);
  if (hasF < 0) return -1;
  if (hasF > 0) {
    if (!top || n != 1) {
      errAt(c, k, "%s", top ? "FName is supported only when N = 1"
                            : "FName is not supported inside a referenced parameter set");
      return -1;
    }
    return readExternal(c, k, fname, pre, out);
  }
  key2(k, sizeof k, p, "Kind");
  int rc = cmi_getKind(c->f, k, &kd, c->dg);
  if (rc < 0) return -1;
  if (rc == 0) {
    cmi_error(c->dg, c->f->path, 0, k, "missing required key (Kind or FName)");
    return -1;
  }
  const kindInfo* ki = NULL;
  for (int j = 0; j < NKINDS; j++)
    if (kinds[j].com == c->com && strcasecmp(kd.name, kinds[j].name) == 0) ki = &kinds[j];
  if (!ki) {
    char list[256] = "";
    for (int j = 0; j < NKINDS; j++)
      if (kinds[j].com == c->com) {
        if (list[0]) strcat(list, ", ");
        strcat(list, kinds[j].name);
      }
    char msg[400];
    snprintf(msg, sizeof msg, "kind '%s' is not supported (supported: %s)", kd.name, list);
    errAt(c, k, "%s", msg);
    return -1;
  }
  int valid, input;
  key2(k, sizeof k, p, "ValidSide");
  if (sideOf(c, k, "left+right", &valid) < 0) return -1;
  key2(k, sizeof k, p, "InputSide");
  if (sideOf(c, k, "left", &input) < 0) return -1;
  if (!(valid & c->side)) return 0;                   /* not for this wheel */
  int from = input == (CM_KC_LEFT | CM_KC_RIGHT) ? c->side : input;
  snprintf(pp, sizeof pp, "%s%s", p, from == CM_KC_LEFT ? "L." : "R.");
  int* cnt = c->com ? &out->ncom : &out->nkin;
  cmKcModel** arr = c->com ? out->com : out->kin;
  if (*cnt >= CM_KC_MAXMODEL) {
    errAt(c, k, "more than %s models", "8");
    return -1;
  }
  cmKcModel* m = cm_kcNew(ki->kind);
  if (!m) return -1;
  m->fr2 = ki->fr2;
  arr[(*cnt)++] = m;
  switch (ki->kind) {
  case CM_KC_LINEAR:
  case CM_KC_LINEAR2D:
    m->q1steer = c->front;
    rc = readLinear(c, pp, m);
    break;
  case CM_KC_SETZERO:
    rc = readNames(c, pp, "Data.Name", m, 0);
    if (rc == 0 && m->ncol == 0) rc = readNames(c, pp, "Data.Names", m, 1);
    break;
  case CM_KC_COEFFCONST: rc = readCoeffConst(c, pp, m); break;
  case CM_KC_COEFFLIN1D: rc = readCoeffLin1D(c, pp, m); break;
  case CM_KC_DISPLACELIN: rc = readDisplaceLin(c, pp, m); break;
  case CM_KC_MAPNL: rc = readMapNL(c, pp, m); break;
  }
  if (rc < 0) return -1;
  if (from != c->side) cm_kcMirror(m);                /* InputSide -> this wheel */
  return 0;
}

static int readChain(ctx* c, const char* pre, int top, cmKcChain* out) {
  char k[512];
  long n;
  key2(k, sizeof k, pre, "N");
  int rc = cmi_getInt(c->f, k, 1, &n, c->dg);
  if (rc < 0) return -1;
  if (rc == 0) {                                      /* default 1, if model 0 exists at all */
    char kk[512], kf[512];
    snprintf(kk, sizeof kk, "%s0.Kind", pre);
    snprintf(kf, sizeof kf, "%s0.FName", pre);
    if (!cmi_has(c->f, kk) && !cmi_has(c->f, kf)) return 0;
  }
  if (n < 0 || n > CM_KC_MAXMODEL) {
    char lim[48];
    snprintf(lim, sizeof lim, "%ld is not in 0 .. %d", n, CM_KC_MAXMODEL);
    errAt(c, k, "%s", lim);
    return -1;
  }
  int bad = 0;
  for (int i = 0; i < (int)n; i++)
    if (readModel(c, pre, i, (int)n, top, out) < 0) bad = 1;
  return bad ? -1 : 0;
}

int cmi_kcRead(cmiFile* f, const cmiProject* proj, const char* susp, int side, cmKcChain* out,
               cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  ctx c = {f, dg, proj, side, strcmp(susp, "SuspF") == 0, 0};
  char pre[128];
  int bad = 0;
  if (side != CM_KC_LEFT && side != CM_KC_RIGHT) {
    cmi_error(dg, f->path, 0, susp, "side must be 1 (left) or 2 (right)");
    return -1;
  }
  for (c.com = 0; c.com < 2; c.com++) {
    snprintf(pre, sizeof pre, "%s.%s.", susp, c.com ? "Com" : "Kin");
    if (readChain(&c, pre, 1, out) < 0) bad = 1;
  }
  if (bad) cm_kcFree(out);
  else cm_kcPrepare(out);
  return bad ? -1 : 0;
}
