/* infofile_table.c - infofile tables as characteristic tables, with diagnostics.
 * Only the public infofile API is used; the numeric work is in core/util/table.c. */
#include "infofile_table.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* cmi_getTable with ncol = 0 has room for rows of at most this many numbers */
#define MAXCOL 32

/* "row N" as cmi_getTable counts it: the block line, comment lines included */
static int rowNo(const cmiFile* f, const char* key, const cmiTable* t, int i) {
  const cmiEntry* e = cmi_find(f, key);
  if (e && e->line > 0 && t->line[i] > e->line) return t->line[i] - e->line;
  return i + 1;
}

__attribute__((format(printf, 6, 7)))
static void rowError(const cmiFile* f, const char* key, const cmiTable* t, int i, cmiDiag* dg,
                     const char* fmt, ...) {
  char msg[400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  cmi_error(dg, f->path, t->line[i], key, "row %d: %s", rowNo(f, key, t, i), msg);
}

/* the table, an empty block being an error; 1 ok, 0 absent, -1 error */
static int load(cmiFile* f, const char* key, int ncol, cmiTable* t, cmiDiag* dg) {
  int nerr = dg->nerr;
  int rc = cmi_getTable(f, key, ncol, t, dg);
  if (rc < 0 && dg->nerr == nerr) cmi_error(dg, f->path, 0, key, "out of memory");
  if (rc > 0 && t->nrow == 0) {
    cmi_entryError(f, cmi_find(f, key), dg, "empty table");
    cmi_tableFree(t);
    return -1;
  }
  return rc;
}

/* --- 1-D ------------------------------------------------------------------------- */

int cmi_getLut1(cmiFile* f, const char* key, int extrap, cmuLut1* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  cmiTable t;
  int rc = load(f, key, 2, &t, dg);
  if (rc <= 0) return rc;
  cmutExtrap ex = extrap == CMU_EXTRAP_LINEAR ? CMU_EXTRAP_LINEAR : CMU_EXTRAP_HOLD;
  /* the scalar form is one value: a constant */
  int k = t.scalar ? cmu_lut1Init(out, t.v, t.v, 1, ex) : cmu_lut1InitPairs(out, t.v, t.nrow, ex);
  if (k >= 1 && isfinite(t.v[2 * k])) {
    rowError(f, key, &t, k, dg, "x = %.15g is not greater than the previous %.15g",
             t.v[2 * k], t.v[2 * (k - 1)]);
  } else if (k >= 0) {
    rowError(f, key, &t, k, dg, "x is not a finite number");
  } else if (k != CMU_LUT_OK) {
    cmi_error(dg, f->path, 0, key, "%s", k == CMU_LUT_NOMEM ? "out of memory" : "bad table");
  }
  cmi_tableFree(&t);
  return k == CMU_LUT_OK ? 1 : -1;
}

/* --- 2-D --------------------------------------------------------------------------- */

/* messages every map builder shares; 1 if er was one of them */
static int commonError(const cmiFile* f, const char* key, const cmiTable* t,
                       const cmuTabErr* er, cmiDiag* dg) {
  switch (er->code) {
  case CMU_TAB_NOMEM:
    cmi_error(dg, f->path, 0, key, "out of memory");
    return 1;
  case CMU_TAB_NONFINITE:
    rowError(f, key, t, er->row, dg, "column %d is not a finite number", er->col + 1);
    return 1;
  case CMU_TAB_MISSING:
    rowError(f, key, t, er->row, dg,
             "x = %.15g has no point for y = %.15g (the x y z rows must form a complete grid)",
             er->a, er->b);
    return 1;
  case CMU_TAB_DUP:
    rowError(f, key, t, er->row, dg, "duplicate point x = %.15g, y = %.15g (first in row %d)",
             er->a, er->b, rowNo(f, key, t, er->other));
    return 1;
  default:
    return 0;
  }
}

int cmi_getMap2Triplets(cmiFile* f, const char* key, cmuMap2* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  cmiTable t;
  int rc = load(f, key, 3, &t, dg);
  if (rc <= 0) return rc;
  cmuTabErr er;
  const double zero = 0.0;
  /* the scalar form is one value: a constant map */
  if (t.scalar) rc = cmu_map2Init(out, &zero, 1, &zero, 1, t.v, &er);
  else rc = cmu_map2FromTriplets(out, t.v, t.nrow, &er);
  if (rc != CMU_TAB_OK && !commonError(f, key, &t, &er, dg))
    cmi_error(dg, f->path, t.line[0], key, "bad map");
  cmi_tableFree(&t);
  return rc == CMU_TAB_OK ? 1 : -1;
}

/* cmi_getTable(ncol = 0) must not see rows wider than MAXCOL */
static int tooWide(cmiFile* f, const char* key, cmiDiag* dg) {
  const cmiEntry* e = cmi_find(f, key);
  if (!e || e->type != CMI_BLOCK) return 0;
  const char* const* lines;
  int n = cmi_getLines(f, key, &lines);
  for (int i = 0; i < n; i++) {
    int nnum = 0;
    for (const char* p = lines[i]; *p && *p != '#'; p++) {
      if (*p != ' ' && *p != '\t' && (p == lines[i] || p[-1] == ' ' || p[-1] == '\t')) nnum++;
    }
    if (nnum <= MAXCOL) continue;
    cmi_error(dg, f->path, e->line > 0 ? e->line + 1 + i : 0, key,
              "row %d: %d columns, a matrix map has at most %d", i + 1, nnum, MAXCOL);
    return 1;
  }
  return 0;
}

static void matrixError(const cmiFile* f, const char* key, const cmiTable* t,
                        const cmuTabErr* er, cmiDiag* dg) {
  if (commonError(f, key, t, er, dg)) return;
  if (er->code == CMU_TAB_ORDER && er->axis == 0) {
    rowError(f, key, t, er->row, dg, "column %d: x = %.15g is not greater than the previous %.15g",
             er->col + 1, er->a, er->b);
  } else if (er->code == CMU_TAB_ORDER) {
    rowError(f, key, t, er->row, dg, "y = %.15g is not greater than the previous %.15g", er->a,
             er->b);
  } else {
    cmi_error(dg, f->path, t->line[0], key,
              "expected a matrix of at least 2 rows and 2 columns (first row: placeholder and "
              "the x grid; first column: the y grid)");
  }
}

int cmi_getMap2Block(cmiFile* f, const char* key, cmuMap2* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  if (tooWide(f, key, dg)) return -1;
  cmiTable t;
  int rc = load(f, key, 0, &t, dg);
  if (rc <= 0) return rc;
  cmuTabErr er;
  const double zero = 0.0;
  if (t.scalar) rc = cmu_map2Init(out, &zero, 1, &zero, 1, t.v, &er);
  else rc = cmu_map2FromMatrix(out, t.v, t.nrow, t.ncol, &er);
  if (rc != CMU_TAB_OK) matrixError(f, key, &t, &er, dg);
  cmi_tableFree(&t);
  return rc == CMU_TAB_OK ? 1 : -1;
}

static void secError(const cmiFile* f, const char* key, const cmiTable* t, const cmuTabErr* er,
                     cmiDiag* dg) {
  if (commonError(f, key, t, er, dg)) return;
  if (er->code == CMU_TAB_ORDER && er->axis == 0) {
    rowError(f, key, t, er->row, dg,
             "x = %.15g is less than the previous %.15g (rows of equal x must be consecutive, "
             "x increasing)", er->a, er->b);
  } else if (er->code == CMU_TAB_ORDER) {
    rowError(f, key, t, er->row, dg, "y = %.15g is not greater than the previous %.15g", er->a,
             er->b);
  } else {
    cmi_error(dg, f->path, t->line[0], key, "bad map");
  }
}

int cmi_getMapSec(cmiFile* f, const char* key, cmuMapSec* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  cmiTable t;
  int rc = load(f, key, 3, &t, dg);
  if (rc <= 0) return rc;
  cmuTabErr er;
  double pt[3] = {0.0, 0.0, t.v[0]};
  rc = cmu_mapSecFromTriplets(out, t.scalar ? pt : t.v, t.scalar ? 1 : t.nrow, &er);
  if (rc != CMU_TAB_OK) secError(f, key, &t, &er, dg);
  cmi_tableFree(&t);
  return rc == CMU_TAB_OK ? 1 : -1;
}
