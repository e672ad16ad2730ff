/* read_susp.c - suspension force elements of one axle (spec chapter 4). */
#include "read_susp.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "infofile_table.h"

typedef struct Ctx {
  cmiFile* f;
  const char* prefix;
  cmiDiag* dg;
} Ctx;

/* "SuspF" + ".Spring.l0" */
static const char* key(const Ctx* c, const char* rest, char* buf, size_t n) {
  snprintf(buf, n, "%s.%s", c->prefix, rest);
  return buf;
}

static double getAmp(const Ctx* c, const char* rest, double def) {
  char k[128];
  double v;
  cmi_getDbl(c->f, key(c, rest, k, sizeof k), def, &v, c->dg);
  return v;
}

/* a kind key: empty or absent is fine, else the name must be one we model */
static void checkKind(const Ctx* c, const char* rest, const char* supported, const char* why) {
  char k[128];
  cmiKind kind;
  key(c, rest, k, sizeof k);
  if (cmi_getKind(c->f, k, &kind, c->dg) <= 0) return;
  if (supported && strcmp(kind.name, supported) == 0) return;
  cmi_entryError(c->f, cmi_find(c->f, k), c->dg, "kind '%s%s%s' is not supported (%s)",
                 kind.name, kind.version[0] ? " " : "", kind.version, why);
}

typedef struct Char {
  int present;
  cmSuspChar ch;
  cmuLut1 lut;                /* owns the table points */
  const cmiEntry* e;
} Char;

/* the rate "Key = v" or the table "Key:"; quadrant1: the spec asks for
 * positive arguments and forces (dampers, buffers) */
static int readChar(const Ctx* c, const char* rest, int quadrant1, Char* out) {
  char k[128];
  key(c, rest, k, sizeof k);
  memset(out, 0, sizeof *out);
  out->e = cmi_find(c->f, k);
  if (!out->e) return 0;
  if (out->e->type == CMI_KV) {
    double r;
    if (cmi_getDbl(c->f, k, 0.0, &r, c->dg) < 0) return -1;
    if (quadrant1 && r < 0.0) {
      cmi_entryError(c->f, out->e, c->dg, "rate %g is negative: the characteristic is defined "
                     "in the first quadrant (spec 4.3, 4.4)", r);
      return -1;
    }
    out->ch = cm_suspRate(r);
    out->present = 1;
    return 1;
  }
  if (cmi_getLut1(c->f, k, CMU_EXTRAP_LINEAR, &out->lut, c->dg) <= 0) return -1;
  out->ch = cm_suspTable(out->lut.x, out->lut.y, out->lut.n);
  out->present = 1;
  if (!quadrant1) return 1;
  for (int i = 0; i < out->lut.n; i++) {
    if (out->lut.x[i] >= 0.0 && out->lut.y[i] >= 0.0) continue;
    cmiTable t;
    int line = out->e->line;
    if (cmi_getTable(c->f, k, 2, &t, c->dg) > 0 && i < t.nrow) line = t.line[i];
    cmi_error(c->dg, c->f->path, line, k, "row %d: point (%g, %g) is not in the first quadrant "
              "(spec 4.3, 4.4: positive arguments and forces)", line - out->e->line,
              out->lut.x[i], out->lut.y[i]);
    cmi_tableFree(&t);
    cmu_lut1Free(&out->lut);
    out->present = 0;
    return -1;
  }
  return 1;
}

static void charFree(Char* ch) { cmu_lut1Free(&ch->lut); }

static void built(const Ctx* c, int rc, const cmiEntry* e, const char* err) {
  if (rc < 0) cmi_entryError(c->f, e, c->dg, "%s", err);
}

static void readSpring(const Ctx* c, cmiSuspForces* out) {
  char k[128], err[256];
  checkKind(c, "Spring.Kind", "Hookean", "supported: Hookean");
  double amp = getAmp(c, "Spring.Amplify", 1.0);
  double l0;
  cmi_getDbl(c->f, key(c, "Spring.l0", k, sizeof k), 0.0, &l0, c->dg);
  Char s;
  if (readChar(c, "Spring", 0, &s) > 0)
    built(c, cm_springNew(&s.ch, amp, l0, &out->spring, err, sizeof err), s.e, err);
  charFree(&s);
}

static void readDamper(const Ctx* c, cmiSuspForces* out) {
  char err[256];
  checkKind(c, "Damper.Kind", "Newtonian", "supported: Newtonian");
  double ampPush = getAmp(c, "Damp_Push.Amplify", 1.0);
  double ampPull = getAmp(c, "Damp_Pull.Amplify", 1.0);
  Char push, pull;
  int a = readChar(c, "Damp_Push", 1, &push), b = readChar(c, "Damp_Pull", 1, &pull);
  if (a >= 0 && b >= 0 && (a > 0 || b > 0)) {
    for (int i = 0; i < 2; i++) {
      const Char* ch = i ? &pull : &push;
      /* spec 4.3: "F_Damp(0) = 0 should be obeyed" */
      if (ch->present && ch->ch.n > 0 && ch->ch.x[0] == 0.0 && ch->ch.y[0] != 0.0)
        cmi_warn(c->dg, c->f->path, ch->e->line, ch->e->key,
                 "force at velocity 0 is %g, the spec asks for 0", ch->ch.y[0]);
    }
    built(c, cm_damperNew(a > 0 ? &push.ch : NULL, ampPush, b > 0 ? &pull.ch : NULL, ampPull,
                          &out->damper, err, sizeof err), a > 0 ? push.e : pull.e, err);
  }
  charFree(&push);
  charFree(&pull);
}

/* tz0 = val; corpus files also write "0.2 parallel", a mode the spec does not know */
static void getTz0(const Ctx* c, const char* rest, double* out) {
  char k[128];
  key(c, rest, k, sizeof k);
  cmiEntry* e = cmi_find(c->f, k);
  if (e && e->type == CMI_KV && e->val) {
    char* end;
    strtod(e->val, &end);
    while (*end == ' ' || *end == '\t') end++;
    if (end != e->val && *end && *end != '#') {
      cmi_entryError(c->f, e, c->dg, "'%s' after the position is not supported "
                     "(spec 4.4: '%s = val')", end, k);
      e->used = 1;
      *out = 0.0;
      return;
    }
  }
  cmi_getDbl(c->f, k, 0.0, out, c->dg);
}

static void readBuffer(const Ctx* c, cmiSuspForces* out) {
  char err[256];
  checkKind(c, "Buffer.Kind", "Hookean", "supported: Hookean");
  double ampPush = getAmp(c, "Buf_Push.Amplify", 1.0);
  double ampPull = getAmp(c, "Buf_Pull.Amplify", 1.0);
  getTz0(c, "Buf_Push.tz0", &out->tz0Push);
  getTz0(c, "Buf_Pull.tz0", &out->tz0Pull);
  Char push, pull;
  int a = readChar(c, "Buf_Push", 1, &push), b = readChar(c, "Buf_Pull", 1, &pull);
  if (a >= 0 && b >= 0 && (a > 0 || b > 0))
    built(c, cm_bufferNew(a > 0 ? &push.ch : NULL, ampPush, out->tz0Push,
                          b > 0 ? &pull.ch : NULL, ampPull, out->tz0Pull, &out->buffer, err,
                          sizeof err), a > 0 ? push.e : pull.e, err);
  charFree(&push);
  charFree(&pull);
}

static void readStabi(const Ctx* c, cmiSuspForces* out) {
  char k[128], k2[128], err[256];
  checkKind(c, "Stabi.Kind", "Hookean", "supported: Hookean");
  out->stabiAmp = getAmp(c, "Stabi.Amplify", 1.0);
  const char* unit;
  key(c, "Stabi.Unit", k, sizeof k);
  if (cmi_getStr(c->f, k, "N/m", &unit, c->dg) > 0) {
    if (strcmp(unit, "Nm/rad") == 0) out->stabiUnit = CM_STABI_NMPRAD;
    else if (strcmp(unit, "N/m") != 0)
      cmi_entryError(c->f, cmi_find(c->f, k), c->dg,
                     "unit '%s' is not supported (supported: N/m, Nm/rad)", unit);
  }
  /* the spec's example writes the rate as "SuspF.Stabi.c" */
  key(c, "Stabi", k, sizeof k);
  key(c, "Stabi.c", k2, sizeof k2);
  cmiEntry* e = cmi_find(c->f, k);
  cmiEntry* e2 = cmi_find(c->f, k2);
  if (e && e2) {
    cmi_entryError(c->f, e2, c->dg, "give the stabilizer rate once (%s is at line %d)", k,
                   e->line);
    return;
  }
  if (!e) e = e2;
  if (!e) return;
  if (e->type == CMI_BLOCK) {
    cmi_entryError(c->f, e, c->dg, "a stabilizer table is not supported (EQ 11 is linear: "
                   "give the rate c_Stabi as '%s = value')", e->key);
    e->used = 1;
    return;
  }
  if (cmi_getDbl(c->f, e->key, 0.0, &out->stabiC, c->dg) < 0) return;
  built(c, cm_stabiNew(out->stabiC, out->stabiAmp, out->stabiUnit, 0.0, &out->stabi, err,
                       sizeof err), e, err);
}

/* SuspF.SecSpring.Amplify: a factor for a secondary spring; harmless without one */
static void readUnmodelled(const Ctx* c) {
  char k[128];
  double v;
  long on;
  cmi_getDbl(c->f, key(c, "SecSpring.Amplify", k, sizeof k), 1.0, &v, c->dg);
  if (cmi_getInt(c->f, key(c, "Damper.TopMnt.On", k, sizeof k), 0, &on, c->dg) > 0 && on != 0)
    cmi_entryError(c->f, cmi_find(c->f, k), c->dg,
                   "a damper top mount is not supported (supported: TopMnt.On = 0)");
  checkKind(c, "Damper.TopMnt.Kind", NULL, "damper top mounts are not modelled");
  checkKind(c, "Parasitic.Stiffness.Kind", NULL, "parasitic stiffness is not modelled");
  checkKind(c, "Parasitic.Friction.Kind", NULL, "parasitic friction is not modelled");
  checkKind(c, "SK.FrcEl.Kind", NULL, "motorcycle force elements are not modelled");
}

/* the sub-keys this reader knows, after "SuspF." */
static const char* const known[] = {
    "Spring", "Spring.Amplify", "Spring.l0", "Spring.Kind",
    "Damper.Kind", "Damp_Push", "Damp_Push.Amplify", "Damp_Pull", "Damp_Pull.Amplify",
    "Damper.TopMnt.On", "Damper.TopMnt.Kind",
    "Buffer.Kind", "Buf_Push", "Buf_Push.Amplify", "Buf_Push.tz0",
    "Buf_Pull", "Buf_Pull.Amplify", "Buf_Pull.tz0",
    "Stabi", "Stabi.c", "Stabi.Amplify", "Stabi.Unit", "Stabi.Kind",
    "SecSpring.Amplify", "Parasitic.Stiffness.Kind", "Parasitic.Friction.Kind",
    "SK.FrcEl.Kind", NULL};

/* the force element families: every other sub-key of these is not modelled */
static const char* const family[] = {"Spring", "SecSpring", "Damp_", "Damper", "Buf_",
                                     "Buffer", "Stabi", "Parasitic.", "SK.FrcEl", NULL};

static void unknownKeys(const Ctx* c) {
  size_t np = strlen(c->prefix);
  for (int i = 0; i < c->f->ne; i++) {
    cmiEntry* e = &c->f->e[i];
    if (e->type == CMI_COMMENT || strncmp(e->key, c->prefix, np) != 0 || e->key[np] != '.')
      continue;
    const char* rest = e->key + np + 1;
    int fam = 0, kn = 0;
    for (int j = 0; family[j]; j++) fam |= strncmp(rest, family[j], strlen(family[j])) == 0;
    for (int j = 0; known[j]; j++) kn |= strcmp(rest, known[j]) == 0;
    if (!fam || kn) continue;
    /* the parasitic element's own values only matter once its kind is set */
    if (strncmp(rest, "Parasitic.", 10) == 0) {
      e->used = 1;
      continue;
    }
    cmi_entryError(c->f, e, c->dg, "key is not supported (cmsim models Spring, Damp_Push, "
                   "Damp_Pull, Buf_Push, Buf_Pull, Stabi and their Amplify, l0, tz0, Unit, "
                   "Kind)");
    e->used = 1;
  }
}

int cmi_readSuspForces(cmiFile* f, const char* prefix, cmiSuspForces* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  out->stabiAmp = 1.0;
  Ctx c = {f, prefix, dg};
  int nerr = dg->nerr;
  readSpring(&c, out);
  readDamper(&c, out);
  readBuffer(&c, out);
  readStabi(&c, out);
  readUnmodelled(&c);
  unknownKeys(&c);
  if (dg->nerr > nerr) {                /* on error the caller gets nothing to free */
    cmi_suspForcesFree(out);
    return -1;
  }
  return 0;
}

void cmi_suspForcesFree(cmiSuspForces* s) {
  cm_springFree(s->spring);
  cm_damperFree(s->damper);
  cm_bufferFree(s->buffer);
  cm_stabiFree(s->stabi);
  memset(s, 0, sizeof *s);
}
