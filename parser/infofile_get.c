/* infofile_get.c - typed access to infofile values.
 * Numbers: a numeric getter reads the numbers it needs and accepts a trailing
 * "# ..." tail (hand-written comments, FORMATS.md a.5); any other extra text
 * is an error. String getters return the text as written. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "infofile.h"
#include "strutil.h"

void cmi_entryError(const cmiFile* f, const cmiEntry* e, cmiDiag* dg, const char* fmt, ...) {
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (e->line > 0) cmi_error(dg, f->path, e->line, e->key, "%s", msg);
  else cmi_error(dg, f->path, 0, e->key, "(set with -D) %s", msg);
}

/* value text of a KV entry; a block is not a scalar */
static const cmiEntry* kvEntry(cmiFile* f, const char* key, cmiDiag* dg) {
  cmiEntry* e = cmi_find(f, key);
  if (!e) return NULL;
  e->used = 1;
  if (e->type == CMI_BLOCK) {
    cmi_entryError(f, e, dg, "expected 'Key = value', found a 'Key:' block");
    return (const cmiEntry*)-1;
  }
  return e;
}

#define BAD_ENTRY ((const cmiEntry*)-1)

int cmi_getStr(cmiFile* f, const char* key, const char* def, const char** out, cmiDiag* dg) {
  *out = def;
  const cmiEntry* e = kvEntry(f, key, dg);
  if (!e) return 0;
  if (e == BAD_ENTRY) return -1;
  *out = e->val;
  return 1;
}

/* parse up to max numbers of s; returns count, or -1 with a message */
static int parseNums(const char* s, int max, double* out, char* why, size_t nwhy) {
  int n = 0;
  const char* p = s;
  while (1) {
    while (cmu_isBlank(*p)) p++;
    if (*p == '\0' || *p == '#') return n;
    const char* end;
    double v;
    int rc = cmu_parseNum(p, &end, &v);
    if (rc == 0 && (*end == '\0' || *end == '#' || cmu_isBlank(*end))) {
      if (n >= max) {
        snprintf(why, nwhy, "more than %d value%s", max, max == 1 ? "" : "s");
        return -1;
      }
      out[n++] = v;
      p = end;
      continue;
    }
    const char* te = p;
    while (*te && !cmu_isBlank(*te)) te++;
    if (rc == -2) snprintf(why, nwhy, "'%.*s' is out of range", (int)(te - p), p);
    else snprintf(why, nwhy, "'%.*s' is not a number", (int)(te - p > 40 ? 40 : te - p), p);
    return -1;
  }
}

int cmi_getNums(cmiFile* f, const char* key, int max, double* out, int* n, cmiDiag* dg) {
  *n = 0;
  const cmiEntry* e = kvEntry(f, key, dg);
  if (!e) return 0;
  if (e == BAD_ENTRY) return -1;
  char why[96];
  int c = parseNums(e->val, max, out, why, sizeof why);
  if (c < 0) { cmi_entryError(f, e, dg, "%s", why); return -1; }
  *n = c;
  return 1;
}

int cmi_getVec(cmiFile* f, const char* key, int n, const double* def, double* out, cmiDiag* dg) {
  for (int i = 0; i < n; i++) out[i] = def ? def[i] : 0.0;
  const cmiEntry* e = kvEntry(f, key, dg);
  if (!e) return 0;
  if (e == BAD_ENTRY) return -1;
  double tmp[64];
  char why[96];
  int c = parseNums(e->val, 64, tmp, why, sizeof why);
  if (c < 0) { cmi_entryError(f, e, dg, "%s", why); return -1; }
  if (c != n || n > 64) {
    cmi_entryError(f, e, dg, "expected %d value%s, got %d", n, n == 1 ? "" : "s", c);
    return -1;
  }
  memcpy(out, tmp, (size_t)n * sizeof *out);
  return 1;
}

int cmi_getDbl(cmiFile* f, const char* key, double def, double* out, cmiDiag* dg) {
  *out = def;
  const cmiEntry* e = cmi_find(f, key);
  if (e && e->type == CMI_KV && e->val[0] == '\0') {
    cmi_entryError(f, e, dg, "expected a number, the value is empty");
    ((cmiEntry*)e)->used = 1;
    return -1;
  }
  return cmi_getVec(f, key, 1, &def, out, dg);
}

int cmi_getInt(cmiFile* f, const char* key, long def, long* out, cmiDiag* dg) {
  *out = def;
  double v;
  int rc = cmi_getDbl(f, key, (double)def, &v, dg);
  if (rc <= 0) return rc;
  /* range first: converting an out-of-range double to long is undefined */
  if (!(v <= 2147483647.0 && v >= -2147483648.0) || v != (double)(long)v) {
    cmi_entryError(f, cmi_find(f, key), dg, "expected an integer, got '%s'", cmi_find(f, key)->val);
    return -1;
  }
  *out = (long)v;
  return 1;
}

int cmi_getKind(cmiFile* f, const char* key, cmiKind* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  const cmiEntry* e = kvEntry(f, key, dg);
  if (!e) return 0;
  if (e == BAD_ENTRY) return -1;
  const char* p = e->val;
  while (cmu_isBlank(*p)) p++;
  const char* ne = p;
  while (*ne && !cmu_isBlank(*ne)) ne++;
  const char* v = ne;
  while (cmu_isBlank(*v)) v++;
  const char* ve = v;
  while (*ve && !cmu_isBlank(*ve)) ve++;
  const char* rest = ve;
  while (cmu_isBlank(*rest)) rest++;
  if ((size_t)(ne - p) >= sizeof out->name || (size_t)(ve - v) >= sizeof out->version) {
    cmi_entryError(f, e, dg, "kind name or version too long");
    return -1;
  }
  if (*rest && *rest != '#') {
    cmi_entryError(f, e, dg, "expected '<Kind> [<Version>]', got '%s'", e->val);
    return -1;
  }
  memcpy(out->name, p, (size_t)(ne - p));
  memcpy(out->version, v, (size_t)(ve - v));
  return out->name[0] ? 1 : 0;              /* "Key =" means not set */
}

void cmi_tableFree(cmiTable* t) {
  free(t->v);
  free(t->line);
  memset(t, 0, sizeof *t);
}

int cmi_getTable(cmiFile* f, const char* key, int ncol, cmiTable* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  cmiEntry* e = cmi_find(f, key);
  if (!e) return 0;
  e->used = 1;
  char why[96];
  if (e->type == CMI_KV) {
    double v;
    int c = parseNums(e->val, 1, &v, why, sizeof why);
    if (c < 0 && strstr(why, "more than")) {
      cmi_entryError(f, e, dg, "expected one value or a 'Key:' table");
      return -1;
    }
    if (c < 0) { cmi_entryError(f, e, dg, "%s", why); return -1; }
    if (c == 0) { cmi_entryError(f, e, dg, "expected a number or a 'Key:' table"); return -1; }
    out->v = malloc(sizeof *out->v);
    out->line = malloc(sizeof *out->line);
    if (!out->v || !out->line) { cmi_tableFree(out); return -1; }
    out->v[0] = v;
    out->line[0] = e->line;
    out->nrow = out->ncol = out->scalar = 1;
    return 1;
  }
  if (ncol > CMI_MAXCOL) {
    cmi_entryError(f, e, dg, "tables have at most %d columns", CMI_MAXCOL);
    return -1;
  }
  int cap = ncol > 0 ? ncol : CMI_MAXCOL;
  out->v = malloc((size_t)(e->nlines ? e->nlines : 1) * (size_t)cap * sizeof *out->v);
  out->line = malloc((size_t)(e->nlines ? e->nlines : 1) * sizeof *out->line);
  if (!out->v || !out->line) { cmi_tableFree(out); return -1; }
  out->ncol = ncol;
  double row[CMI_MAXCOL + 1];
  for (int i = 0; i < e->nlines; i++) {
    const char* s = e->xlines[i];
    int line = e->line > 0 ? e->line + 1 + i : 0;
    const char* p = s;
    while (cmu_isBlank(*p)) p++;
    if (*p == '\0' || *p == '#') continue;
    /* one more than the widest table, so that a too wide row is told apart */
    int c = parseNums(s, CMI_MAXCOL + 1, row, why, sizeof why);
    if (c > CMI_MAXCOL || (c < 0 && strncmp(why, "more than", 9) == 0)) {
      cmi_error(dg, f->path, line, key, "row %d has more than %d columns", i + 1, CMI_MAXCOL);
      cmi_tableFree(out);
      return -1;
    }
    if (c < 0) {
      cmi_error(dg, f->path, line, key, "row %d: %s", i + 1, why);
      cmi_tableFree(out);
      return -1;
    }
    if (out->ncol == 0) out->ncol = c;
    if (c != out->ncol) {
      cmi_error(dg, f->path, line, key, "row %d has %d column%s, expected %d", i + 1, c,
                c == 1 ? "" : "s", out->ncol);
      cmi_tableFree(out);
      return -1;
    }
    memcpy(out->v + (size_t)out->nrow * (size_t)out->ncol, row, (size_t)c * sizeof *row);
    out->line[out->nrow++] = line;
  }
  if (out->ncol == 0) out->ncol = ncol;
  return 1;
}

int cmi_getLines(cmiFile* f, const char* key, const char* const** lines) {
  cmiEntry* e = cmi_find(f, key);
  *lines = NULL;
  if (!e) return 0;
  e->used = 1;
  if (e->type == CMI_KV) {
    *lines = (const char* const*)&e->val;
    return e->val[0] ? 1 : 0;
  }
  *lines = (const char* const*)e->xlines;
  return e->nlines;
}

int cmi_reqStr(cmiFile* f, const char* key, const char** out, cmiDiag* dg) {
  int rc = cmi_getStr(f, key, "", out, dg);
  if (rc == 0) cmi_error(dg, f->path, 0, key, "missing required key");
  return rc > 0 ? 1 : -1;
}

int cmi_reqDbl(cmiFile* f, const char* key, double* out, cmiDiag* dg) {
  int rc = cmi_getDbl(f, key, 0.0, out, dg);
  if (rc == 0) cmi_error(dg, f->path, 0, key, "missing required key");
  return rc > 0 ? 1 : -1;
}

int cmi_unused(const cmiFile* f, const cmiEntry** out, int max) {
  int n = 0;
  for (int i = 0; i < f->ne; i++) {
    const cmiEntry* e = &f->e[i];
    if (e->type == CMI_COMMENT || e->used) continue;
    if (n < max) out[n] = e;
    n++;
  }
  return n;
}
