/* tir.c - ADAMS .tir property files and CarMaker MF52 tire infofiles */
#include "tir.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "project.h"
#include "strutil.h"

#define TIR_MAXKEYS 256
#define TIR_MAXFILE ((size_t)16 << 20)   /* property files are KB */

typedef struct Seen {
  unsigned char k[TIR_MAXKEYS];          /* coefficient i was given */
  int side;                              /* TYRESIDE / Side was given */
} Seen;

static double* slot(cmTireMF52Coef* c, const cmTireMF52Key* k) {
  return (double*)(void*)((char*)c + k->off);
}

static int findKey(const char* name, size_t n) {
  int nk;
  const cmTireMF52Key* k = cm_tireMF52Keys(&nk);
  for (int i = 0; i < nk; i++)
    if (strlen(k[i].name) == n && strncasecmp(k[i].name, name, n) == 0) return i;
  return -1;
}

/* "left"/"right" in any case; -1 otherwise */
static int parseSide(const char* s, size_t n) {
  while (n > 0 && cmu_isBlank(*s)) { s++; n--; }
  while (n > 0 && cmu_isBlank(s[n - 1])) n--;
  if (n == 4 && strncasecmp(s, "LEFT", 4) == 0) return CM_TIRE_LEFT;
  if (n == 5 && strncasecmp(s, "RIGHT", 5) == 0) return CM_TIRE_RIGHT;
  return -1;
}

static int isIdStart(int ch) {
  return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || ch == '_';
}

static int isIdChar(int ch) { return isIdStart(ch) || (ch >= '0' && ch <= '9'); }

/* one "KEY = value" line: known keys are stored, others ignored */
static void tirValue(const char* path, int line, const char* key, size_t nkey, const char* v,
                     const char* eol, cmTireMF52Coef* c, Seen* seen, cmiDiag* dg) {
  char kname[64];
  snprintf(kname, sizeof kname, "%.*s", (int)(nkey < 63 ? nkey : 63), key);
  int quoted = 0;
  const char* ve;
  while (v < eol && cmu_isBlank(*v)) v++;
  if (v < eol && *v == '\'') {
    quoted = 1;
    v++;
    ve = memchr(v, '\'', (size_t)(eol - v));
    if (!ve) ve = eol;                    /* lenient: the string runs to the line end */
  } else {
    ve = v;
    while (ve < eol && *ve != '$' && *ve != '!') ve++;
    while (ve > v && cmu_isBlank(ve[-1])) ve--;
  }
  size_t nv = (size_t)(ve - v);
  if (nkey == 8 && strncasecmp(key, "TYRESIDE", 8) == 0) {
    int s = parseSide(v, nv);
    if (s < 0) {
      cmi_error(dg, path, line, kname, "expected 'LEFT' or 'RIGHT', got '%.*s'", (int)nv, v);
      return;
    }
    c->TYRESIDE = s;
    seen->side = 1;
    return;
  }
  int i = findKey(key, nkey);
  if (i < 0) return;
  int nk;
  const cmTireMF52Key* k = cm_tireMF52Keys(&nk);
  if (nv == 0) {
    cmi_error(dg, path, line, kname, "missing value");
    return;
  }
  char buf[128];
  if (quoted || nv >= sizeof buf) {
    cmi_error(dg, path, line, kname, "not a number: '%.*s'", (int)(nv < 60 ? nv : 60), v);
    return;
  }
  memcpy(buf, v, nv);
  buf[nv] = '\0';
  const char* end;
  double d;
  int rc = cmu_parseNum(buf, &end, &d);
  if (rc == -2) {
    cmi_error(dg, path, line, kname, "number out of range: '%s'", buf);
    return;
  }
  if (rc != 0 || *end) {
    cmi_error(dg, path, line, kname, "not a number: '%s'", buf);
    return;
  }
  *slot(c, &k[i]) = d;
  seen->k[i] = 1;
}

static void tirParse(const char* path, const char* text, size_t n, cmTireMF52Coef* c,
                     Seen* seen, cmiDiag* dg) {
  const char* p = text;
  const char* end = text + n;
  int line = 0;
  while (p < end) {
    const char* eol = memchr(p, '\n', (size_t)(end - p));
    const char* next = eol ? eol + 1 : end;
    if (!eol) eol = end;
    line++;
    const char* e = eol;
    if (e > p && e[-1] == '\r') e--;
    const char* s = p;
    while (s < e && cmu_isBlank(*s)) s++;
    p = next;
    /* comments, blank lines, [SECTION] headers, table rows and text blocks */
    if (s >= e || !isIdStart((unsigned char)*s)) continue;
    const char* k = s;
    while (s < e && isIdChar((unsigned char)*s)) s++;
    size_t nkey = (size_t)(s - k);
    while (s < e && cmu_isBlank(*s)) s++;
    if (s >= e || *s != '=') continue;
    tirValue(path, line, k, nkey, s + 1, e, c, seen, dg);
  }
}

/* required keys and derived defaults after everything was read */
static int tirFinish(const char* path, cmTireMF52Coef* c, const Seen* seen, cmiDiag* dg) {
  static const char* const req[] = {"FNOMIN", "UNLOADED_RADIUS"};
  int bad = 0;
  for (size_t r = 0; r < sizeof req / sizeof req[0]; r++) {
    int i = findKey(req[r], strlen(req[r]));
    if (i >= 0 && !seen->k[i]) {
      cmi_error(dg, path, 0, req[r], "missing required key");
      bad = 1;
    }
  }
  if (bad) return -1;
  /* spec 10.4.2 Range.FZMAX: "If this parameter is missing the value from
   * 2*Vertical.FNOMIN is used" */
  if (!seen->k[findKey("FZMAX", 5)]) c->FZMAX = 2 * c->FNOMIN;
  /* MF 6.1/6.2 coefficient sets have other equations (pressure, turn slip): not 5.2 */
  if (c->FITTYP >= 61) {
    cmi_error(dg, path, 0, "FITTYP", "FITTYP = %g (Magic Formula 6.x) is not supported: cmsim "
              "implements the MF 5.2 equations of spec 10.4 (FITTYP 5, 6 or none)", c->FITTYP);
    return -1;
  }
  const char* why = cm_tireMF52Check(c);
  if (why) {
    cmi_error(dg, path, 0, NULL, "%s", why);
    return -1;
  }
  return 0;
}

int cmi_tirReadMem(const char* path, const char* text, size_t n, cmTireMF52Coef* c,
                   cmiDiag* dg) {
  Seen seen;
  memset(&seen, 0, sizeof seen);
  cm_tireMF52Defaults(c);
  int nerr = dg->nerr;
  tirParse(path, text, n, c, &seen, dg);
  if (dg->nerr > nerr) return -1;
  return tirFinish(path, c, &seen, dg);
}

static char* slurp(const char* path, size_t* n, cmiDiag* dg) {
  FILE* fp = fopen(path, "rb");
  if (!fp) {
    cmi_error(dg, path, 0, NULL, "cannot open: %s", strerror(errno));
    return NULL;
  }
  size_t cap = 1 << 16, len = 0;
  char* buf = malloc(cap + 1);
  while (buf) {
    len += fread(buf + len, 1, cap - len, fp);
    if (len < cap) break;
    if (cap >= TIR_MAXFILE) {
      cmi_error(dg, path, 0, NULL, "file is larger than 16 MiB");
      free(buf);
      fclose(fp);
      return NULL;
    }
    cap *= 2;
    char* nb = realloc(buf, cap + 1);
    if (!nb) free(buf);
    buf = nb;
  }
  int rerr = ferror(fp);
  fclose(fp);
  if (!buf) {
    cmi_error(dg, path, 0, NULL, "out of memory");
    return NULL;
  }
  if (rerr) {
    cmi_error(dg, path, 0, NULL, "read error (is it a folder?)");
    free(buf);
    return NULL;
  }
  buf[len] = '\0';
  *n = len;
  return buf;
}

int cmi_tirReadFile(const char* path, cmTireMF52Coef* c, cmiDiag* dg) {
  size_t n;
  cm_tireMF52Defaults(c);
  char* text = slurp(path, &n, dg);
  if (!text) return -1;
  int rc = cmi_tirReadMem(path, text, n, c, dg);
  free(text);
  return rc;
}

/* infofile prefix of each .tir section (CONTINENTAL_FS_205_510_R13_100kPa) */
static const char* const prefix[CM_MF52_NSECT] = {
    "Model.", "Dim.", "Vertical.", "Range.", "Scale.",
    "Long.",  "OverTurn.", "Lat.", "Roll.", "Align."};

/* other spellings the spec uses: Scale.LFZ0 (10.4.3), Roll.LONGVL (10.4.13),
 * Align.PTX1..3 / Align.TY1..2 (10.4.15) */
static const char* const alias[][2] = {
    {"LFZO", "Scale.LFZ0"}, {"LONGVL", "Roll.LONGVL"}, {"PTX1", "Align.PTX1"},
    {"PTX2", "Align.PTX2"}, {"PTX3", "Align.PTX3"},    {"PTY1", "Align.TY1"},
    {"PTY2", "Align.TY2"},  {"PTY1", "Align.PTY1"},    {"PTY2", "Align.PTY2"}};

static int infoDbl(cmiFile* f, const char* key, double* v, cmiDiag* dg) {
  if (!cmi_has(f, key)) return 0;
  return cmi_getDbl(f, key, *v, v, dg);
}

int cmi_tirFromInfo(cmiFile* f, cmTireMF52Coef* c, cmTireMF52Cfg* cfg, cmiDiag* dg) {
  Seen seen;
  memset(&seen, 0, sizeof seen);
  cm_tireMF52Defaults(c);
  if (cfg) cm_tireMF52CfgDefaults(cfg);
  int nerr = dg->nerr;
  cmiKind kind;
  if (cmi_getKind(f, "FileIdent", &kind, dg) < 0) return -1;
  if (strcmp(kind.name, "CarMaker-Tire-MF52") != 0) {
    cmiEntry* e = cmi_find(f, "FileIdent");
    if (e) cmi_entryError(f, e, dg, "expected CarMaker-Tire-MF52, got '%s'", kind.name);
    else cmi_error(dg, f->path, 0, "FileIdent", "missing required key");
    return -1;
  }
  /* the property file first: the keys of the infofile override it */
  const char* apf = NULL;
  if (cmi_getStr(f, "AdamsPropertyFile", NULL, &apf, dg) < 0) return -1;
  if (apf && apf[0]) {
    char full[CMI_PATHMAX];
    if (cmi_resolveBeside(f->path, apf, full, sizeof full) != 0) {
      cmi_entryError(f, cmi_find(f, "AdamsPropertyFile"), dg, "file not found: %s", full);
      return -1;
    }
    size_t n;
    char* text = slurp(full, &n, dg);
    if (!text) return -1;
    tirParse(full, text, n, c, &seen, dg);
    free(text);
    if (dg->nerr > nerr) return -1;
  }
  int nk;
  const cmTireMF52Key* k = cm_tireMF52Keys(&nk);
  char key[96];
  for (int i = 0; i < nk && i < TIR_MAXKEYS; i++) {
    double* v = slot(c, &k[i]);
    snprintf(key, sizeof key, "%s%s", prefix[k[i].sect], k[i].name);
    int rc = infoDbl(f, key, v, dg);
    for (size_t a = 0; rc == 0 && a < sizeof alias / sizeof alias[0]; a++)
      if (strcmp(alias[a][0], k[i].name) == 0) rc = infoDbl(f, alias[a][1], v, dg);
    if (rc > 0) seen.k[i] = 1;
  }
  const char* side = NULL;
  const char* sidekey = cmi_has(f, "Side") ? "Side" : "Model.TYRESIDE";
  if (cmi_getStr(f, sidekey, NULL, &side, dg) > 0) {
    int s = parseSide(side, strlen(side));
    if (s < 0) cmi_entryError(f, cmi_find(f, sidekey), dg, "expected left or right, got '%s'",
                              side);
    else c->TYRESIDE = s;
  }
  if (cfg) {
    double vmax = cfg->vMinSlip;
    infoDbl(f, "StandStill.vMax", &vmax, dg);
    cfg->vMinSlip = cfg->vMinAlpha = vmax;
    infoDbl(f, "vMinSlip", &cfg->vMinSlip, dg);
    infoDbl(f, "vMinAlpha", &cfg->vMinAlpha, dg);
  }
  if (dg->nerr > nerr) return -1;
  return tirFinish(f->path, c, &seen, dg);
}

int cmi_tirLoad(const char* path, cmTireMF52Coef* c, cmTireMF52Cfg* cfg, cmiDiag* dg) {
  size_t n;
  cm_tireMF52Defaults(c);
  if (cfg) cm_tireMF52CfgDefaults(cfg);
  char* text = slurp(path, &n, dg);
  if (!text) return -1;
  int rc = -1;
  cmitFileKind kind = cmi_sniff(text, n);
  if (kind == CMI_FILE_TIR) {
    rc = cmi_tirReadMem(path, text, n, c, dg);
  } else if (kind == CMI_FILE_INFOFILE) {
    cmiFile* f;
    if (cmi_readMem(path, text, n, dg, &f) == 0) {
      rc = cmi_tirFromInfo(f, c, cfg, dg);
      cmi_free(f);
    }
  } else {
    cmi_error(dg, path, 1, NULL, "not a tire file: this is %s", cmi_fileKindName(kind));
  }
  free(text);
  return rc;
}
