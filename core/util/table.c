/* table.c - characteristic tables: 1-D lookup tables, regular and sectioned 2-D maps.
 *
 * How spec 8.3.1 (engine torque 'Mapping', kind linear2D) is read here:
 * PowerTrain.ET.Mapping.Data is an "infofile table mapping with 3 columns"
 * <engine speed> <gas> <engine torque>, written in "blocks for equal speed"
 * with gas varying "from min to max" inside a block (example rows 500 0.0 -90,
 * 500 0.5 -70, 500 1 -50, 1000 0.0 0, ...). So a block is a run of triplet rows
 * sharing x, and the map is linear between neighbouring points in both
 * directions ("linear2D"). The text asks for maps "prepared" with extended
 * boundaries above and below the speed range, which is read as: the map is
 * not extrapolated, edge values are held. A complete grid gives cmuMap2
 * (bilinear); blocks with differing gas points give cmuMapSec. The spec shows
 * no matrix layout; cmu_map2FromMatrix uses first row = placeholder + x grid,
 * first column = y grid. */
#include "table.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* --- shared helpers ------------------------------------------------------------- */

/* exact at both ends: t = 0 gives a, t = 1 gives b */
static double lerp(double a, double b, double t) { return (1.0 - t) * a + t * b; }

/* nan passes through so a bad argument shows in the result */
static double clamp01(double t) { return t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t; }

/* segment i with a[i] <= q < a[i+1]; 0 below, n-2 at or above the last node */
static int bsearchSeg(const double* a, int n, double q) {
  int lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    int mid = lo + (hi - lo) / 2;
    if (q < a[mid]) hi = mid;
    else lo = mid;
  }
  return lo;
}

/* try the hinted segment and its neighbours before searching (n >= 2) */
static int findSeg(const double* a, int n, double q, int h) {
  int last = n - 2;
  if (h < 0 || h > last) return bsearchSeg(a, n, q);
  if (q >= a[h]) {
    if (h == last || q < a[h + 1]) return h;
    if (h + 1 == last || q < a[h + 2]) return h + 1;
  } else {
    if (h == 0) return 0;
    if (q >= a[h - 1]) return h - 1;
  }
  return bsearchSeg(a, n, q);
}

static int seg(const double* a, int n, double q, int* hint) {
  int i = findSeg(a, n, q, hint ? *hint : -1);
  if (hint) *hint = i;
  return i;
}

/* segment and held weight of q on axis a (a one-point axis is a constant) */
static void axisPos(const double* a, int n, double q, int* hint, int* i, double* w) {
  if (n < 2) {
    *i = 0;
    *w = 0.0;
    return;
  }
  *i = seg(a, n, q, hint);
  *w = clamp01((q - a[*i]) / (a[*i + 1] - a[*i]));
}

/* first k with a[k] not finite or not above a[k-1]; -1 if strictly increasing */
static int firstBad(const double* a, int n, int stride) {
  for (int k = 0; k < n; k++) {
    double v = a[(size_t)k * (size_t)stride];
    if (!isfinite(v)) return k;
    if (k > 0 && !(v > a[(size_t)(k - 1) * (size_t)stride])) return k;
  }
  return -1;
}

/* --- 1-D tables ------------------------------------------------------------------ */

static int lut1Build(cmuLut1* t, const double* x, const double* y, int stride, int n,
                     cmutExtrap extrap) {
  memset(t, 0, sizeof *t);
  if (n < 1) return CMU_LUT_EMPTY;
  int bad = firstBad(x, n, stride);
  if (bad >= 0) return bad;
  double* buf = malloc(2 * (size_t)n * sizeof *buf);
  if (!buf) return CMU_LUT_NOMEM;
  for (int i = 0; i < n; i++) {
    buf[i] = x[(size_t)i * (size_t)stride];
    buf[n + i] = y[(size_t)i * (size_t)stride];
  }
  t->n = n;
  t->extrap = extrap;
  t->x = buf;
  t->y = buf + n;
  return CMU_LUT_OK;
}

int cmu_lut1Init(cmuLut1* t, const double* x, const double* y, int n, cmutExtrap extrap) {
  return lut1Build(t, x, y, 1, n, extrap);
}

int cmu_lut1InitPairs(cmuLut1* t, const double* xy, int n, cmutExtrap extrap) {
  return lut1Build(t, xy, xy + 1, 2, n, extrap);
}

void cmu_lut1Free(cmuLut1* t) {
  free(t->x);
  memset(t, 0, sizeof *t);
}


/* the segment of x: the hinted one if it holds x (what findSeg answers first), else seg.
 * For a number x the segment is unique (x[i] <= x < x[i+1], 0 below, n - 2 at or above the
 * last node), whatever the hint; NaN takes the hinted path of findSeg (n >= 2) */
static int lut1Seg(const cmuLut1* t, double x, int* hint) {
  const int n = t->n;
  const double* xs = t->x;
  int i = hint ? *hint : -1;
  if (!(i >= 0 && i <= n - 2 && x >= xs[i] && (i == n - 2 || x < xs[i + 1])))
    i = seg(xs, n, x, hint);
  return i;
}

int cmu_lut1Seg(const cmuLut1* t, double x, int* hint) { return lut1Seg(t, x, hint); }

double cmu_lut1Eval(const cmuLut1* t, double x, int* hint) {
  const int n = t->n;
  if (n < 2) return n == 1 ? t->y[0] : NAN;
  /* the hinted segment still holds x (findSeg's first answer, without the call) */
  return cmu_lut1OnSeg(t, lut1Seg(t, x, hint), x);
}

double cmu_lut1Slope(const cmuLut1* t, double x, int* hint) {
  if (t->n < 2) return t->n == 1 ? 0.0 : NAN;
  return cmu_lut1SlopeOnSeg(t, lut1Seg(t, x, hint), x);
}

double cmu_lut1EvalSlope(const cmuLut1* t, double x, int* hint, double* slope) {
  if (t->n < 2) {
    *slope = t->n == 1 ? 0.0 : NAN;
    return t->n == 1 ? t->y[0] : NAN;
  }
  int i = lut1Seg(t, x, hint);
  *slope = cmu_lut1SlopeOnSeg(t, i, x);
  return cmu_lut1OnSeg(t, i, x);
}

/* --- errors ------------------------------------------------------------------------ */

static int setErr(cmuTabErr* err, cmutTabErr code, int row, double a, double b) {
  err->code = code;
  err->row = row;
  err->col = 0;
  err->other = -1;
  err->axis = 0;
  err->a = a;
  err->b = b;
  return (int)code;
}

/* axis check with the error filled in; returns 1 if the axis is bad */
static int checkAxis(const double* a, int n, int stride, int axis, cmuTabErr* err) {
  int k = firstBad(a, n, stride);
  if (k < 0) return 0;
  double v = a[(size_t)k * (size_t)stride];
  if (!isfinite(v)) setErr(err, CMU_TAB_NONFINITE, k, v, 0.0);
  else setErr(err, CMU_TAB_ORDER, k, v, a[(size_t)(k - 1) * (size_t)stride]);
  err->axis = axis;
  return 1;
}

/* n rows of ncol values must be finite (skip: leading values ignored) */
static int checkFinite(const double* v, int nrow, int ncol, int skip, cmuTabErr* err) {
  size_t n = (size_t)nrow * (size_t)ncol;
  for (size_t k = (size_t)skip; k < n; k++) {
    if (isfinite(v[k])) continue;
    setErr(err, CMU_TAB_NONFINITE, (int)(k / (size_t)ncol), v[k], 0.0);
    err->col = (int)(k % (size_t)ncol);
    return 1;
  }
  return 0;
}

/* --- regular 2-D maps ----------------------------------------------------------- */

static int map2Alloc(cmuMap2* m, int nx, int ny) {
  size_t n = (size_t)nx + (size_t)ny + (size_t)nx * (size_t)ny;
  double* buf = malloc(n * sizeof *buf);
  if (!buf) return 0;
  m->nx = nx;
  m->ny = ny;
  m->x = buf;
  m->y = buf + nx;
  m->z = buf + nx + ny;
  return 1;
}

int cmu_map2Init(cmuMap2* m, const double* x, int nx, const double* y, int ny,
                 const double* z, cmuTabErr* err) {
  cmuTabErr tmp;
  if (!err) err = &tmp;
  memset(m, 0, sizeof *m);
  setErr(err, CMU_TAB_OK, -1, 0.0, 0.0);
  if (nx < 1 || ny < 1) return setErr(err, CMU_TAB_EMPTY, -1, 0.0, 0.0);
  if (checkAxis(x, nx, 1, 0, err) || checkAxis(y, ny, 1, 1, err)) return (int)err->code;
  if (checkFinite(z, ny, nx, 0, err)) return (int)err->code;
  if (!map2Alloc(m, nx, ny)) return setErr(err, CMU_TAB_NOMEM, -1, 0.0, 0.0);
  memcpy(m->x, x, (size_t)nx * sizeof *x);
  memcpy(m->y, y, (size_t)ny * sizeof *y);
  memcpy(m->z, z, (size_t)nx * (size_t)ny * sizeof *z);
  return CMU_TAB_OK;
}

int cmu_map2FromMatrix(cmuMap2* m, const double* v, int nrow, int ncol, cmuTabErr* err) {
  cmuTabErr tmp;
  if (!err) err = &tmp;
  memset(m, 0, sizeof *m);
  setErr(err, CMU_TAB_OK, -1, 0.0, 0.0);
  if (nrow < 2 || ncol < 2) return setErr(err, CMU_TAB_EMPTY, -1, 0.0, 0.0);
  if (checkFinite(v, nrow, ncol, 1, err)) return (int)err->code;
  int nx = ncol - 1, ny = nrow - 1;
  if (checkAxis(v + 1, nx, 1, 0, err)) {
    err->col = err->row + 1;
    err->row = 0;
    return (int)err->code;
  }
  if (checkAxis(v + ncol, ny, ncol, 1, err)) {
    err->row += 1;
    return (int)err->code;
  }
  if (!map2Alloc(m, nx, ny)) return setErr(err, CMU_TAB_NOMEM, -1, 0.0, 0.0);
  memcpy(m->x, v + 1, (size_t)nx * sizeof *v);
  for (int r = 0; r < ny; r++) {
    const double* row = v + (size_t)(r + 1) * (size_t)ncol;
    m->y[r] = row[0];
    memcpy(m->z + (size_t)r * (size_t)nx, row + 1, (size_t)nx * sizeof *v);
  }
  return CMU_TAB_OK;
}

/* a triplet row for sorting by (x, y), then by row so the first occurrence leads */
typedef struct tpt {
  double x, y;
  int row;
} tpt;

static int cmpTpt(const void* pa, const void* pb) {
  const tpt* a = pa;
  const tpt* b = pb;
  if (a->x != b->x) return a->x < b->x ? -1 : 1;
  if (a->y != b->y) return a->y < b->y ? -1 : 1;
  return (a->row > b->row) - (a->row < b->row);
}

static int cmpDbl(const void* pa, const void* pb) {
  double a = *(const double*)pa, b = *(const double*)pb;
  return (a > b) - (a < b);
}

/* sort values in place and drop repeats; returns the distinct count */
static int uniqSorted(double* v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmpDbl);
  int k = 0;
  for (int i = 0; i < n; i++) {
    if (k == 0 || v[i] != v[k - 1]) v[k++] = v[i];
  }
  return k;
}

/* one x group p[0..n) against the y grid: every y exactly once */
static int checkGroup(const tpt* p, int n, const double* yg, int ny, cmuTabErr* err) {
  int first = p[0].row;
  for (int i = 1; i < n; i++) first = p[i].row < first ? p[i].row : first;
  int j = 0;
  for (int i = 0; i < n; i++) {
    if (i > 0 && p[i].y == p[i - 1].y) {
      setErr(err, CMU_TAB_DUP, p[i].row, p[i].x, p[i].y);
      err->other = p[i - 1].row;
      return 1;
    }
    if (p[i].y != yg[j]) {
      setErr(err, CMU_TAB_MISSING, first, p[0].x, yg[j]);
      return 1;
    }
    j++;
  }
  if (j < ny) {
    setErr(err, CMU_TAB_MISSING, first, p[0].x, yg[j]);
    return 1;
  }
  return 0;
}

/* walk the sorted points group by group; on success fill the map */
static int gridFill(cmuMap2* m, const tpt* p, int n, double* yg, int ny, const double* xyz,
                    cmuTabErr* err) {
  int nx = 0;
  for (int i = 0; i < n; i += ny, nx++) {
    int e = i;
    while (e < n && p[e].x == p[i].x) e++;
    if (checkGroup(p + i, e - i, yg, ny, err)) return (int)err->code;
  }
  if (!map2Alloc(m, nx, ny)) return setErr(err, CMU_TAB_NOMEM, -1, 0.0, 0.0);
  memcpy(m->y, yg, (size_t)ny * sizeof *yg);
  for (int ix = 0; ix < nx; ix++) {
    m->x[ix] = p[ix * ny].x;
    for (int iy = 0; iy < ny; iy++) {
      int row = p[ix * ny + iy].row;
      m->z[(size_t)iy * (size_t)nx + (size_t)ix] = xyz[(size_t)row * 3 + 2];
    }
  }
  return CMU_TAB_OK;
}

int cmu_map2FromTriplets(cmuMap2* m, const double* xyz, int n, cmuTabErr* err) {
  cmuTabErr tmp;
  if (!err) err = &tmp;
  memset(m, 0, sizeof *m);
  setErr(err, CMU_TAB_OK, -1, 0.0, 0.0);
  if (n < 1) return setErr(err, CMU_TAB_EMPTY, -1, 0.0, 0.0);
  if (checkFinite(xyz, n, 3, 0, err)) return (int)err->code;
  tpt* p = malloc((size_t)n * sizeof *p);
  double* yg = malloc((size_t)n * sizeof *yg);
  int rc = setErr(err, CMU_TAB_NOMEM, -1, 0.0, 0.0);
  if (p && yg) {
    for (int i = 0; i < n; i++) {
      p[i] = (tpt){xyz[(size_t)i * 3], xyz[(size_t)i * 3 + 1], i};
      yg[i] = p[i].y;
    }
    qsort(p, (size_t)n, sizeof *p, cmpTpt);
    int ny = uniqSorted(yg, n);
    setErr(err, CMU_TAB_OK, -1, 0.0, 0.0);
    rc = gridFill(m, p, n, yg, ny, xyz, err);
  }
  free(p);
  free(yg);
  return rc;
}

void cmu_map2Free(cmuMap2* m) {
  free(m->x);
  memset(m, 0, sizeof *m);
}

double cmu_map2Eval(const cmuMap2* m, double x, double y, int* hint) {
  if (m->nx < 1 || m->ny < 1) return NAN;
  int ix, iy;
  double wx, wy;
  axisPos(m->x, m->nx, x, hint ? &hint[0] : NULL, &ix, &wx);
  axisPos(m->y, m->ny, y, hint ? &hint[1] : NULL, &iy, &wy);
  size_t sx = m->nx > 1 ? 1 : 0, sy = m->ny > 1 ? (size_t)m->nx : 0;
  const double* z0 = m->z + (size_t)iy * (size_t)m->nx + (size_t)ix;
  const double* z1 = z0 + sy;
  return lerp(lerp(z0[0], z0[sx], wx), lerp(z1[0], z1[sx], wx), wy);
}

/* --- sectioned 2-D maps (spec 8.3.1 blocks of equal speed) ----------------------------- */

/* count sections and check the row order; returns nx, or 0 with err set */
static int secCount(const double* xyz, int n, cmuTabErr* err) {
  int nx = 1;
  for (int r = 1; r < n; r++) {
    const double* p = xyz + (size_t)(r - 1) * 3;
    const double* c = p + 3;
    if (c[0] > p[0]) {
      nx++;
    } else if (c[0] < p[0]) {
      setErr(err, CMU_TAB_ORDER, r, c[0], p[0]);
      return 0;
    } else if (!(c[1] > p[1])) {
      setErr(err, CMU_TAB_ORDER, r, c[1], p[1]);
      err->axis = 1;
      return 0;
    }
  }
  return nx;
}

int cmu_mapSecFromTriplets(cmuMapSec* m, const double* xyz, int n, cmuTabErr* err) {
  cmuTabErr tmp;
  if (!err) err = &tmp;
  memset(m, 0, sizeof *m);
  setErr(err, CMU_TAB_OK, -1, 0.0, 0.0);
  if (n < 1) return setErr(err, CMU_TAB_EMPTY, -1, 0.0, 0.0);
  if (checkFinite(xyz, n, 3, 0, err)) return (int)err->code;
  int nx = secCount(xyz, n, err);
  if (nx == 0) return (int)err->code;
  size_t nd = (size_t)nx + 2 * (size_t)n;
  double* buf = malloc(nd * sizeof *buf + ((size_t)nx + 1) * sizeof(int));
  if (!buf) return setErr(err, CMU_TAB_NOMEM, -1, 0.0, 0.0);
  m->nx = nx;
  m->npt = n;
  m->x = buf;
  m->y = buf + nx;
  m->z = buf + nx + n;
  m->off = (int*)(void*)(buf + nd);
  int s = -1;
  for (int r = 0; r < n; r++) {
    const double* p = xyz + (size_t)r * 3;
    if (r == 0 || p[0] != m->x[s]) {
      m->x[++s] = p[0];
      m->off[s] = r;
    }
    m->y[r] = p[1];
    m->z[r] = p[2];
  }
  m->off[nx] = n;
  return CMU_TAB_OK;
}

void cmu_mapSecFree(cmuMapSec* m) {
  free(m->x);
  memset(m, 0, sizeof *m);
}

/* section s at y, held at its ends */
static double secEval(const cmuMapSec* m, int s, double y, int* hint) {
  int o = m->off[s], n = m->off[s + 1] - o;
  int j;
  double w;
  axisPos(m->y + o, n, y, hint, &j, &w);
  if (n < 2) return m->z[o];
  return lerp(m->z[o + j], m->z[o + j + 1], w);
}

double cmu_mapSecEval(const cmuMapSec* m, double x, double y, int* hint) {
  if (m->nx < 1) return NAN;
  int* hy = hint ? &hint[1] : NULL;
  int i;
  double w;
  axisPos(m->x, m->nx, x, hint ? &hint[0] : NULL, &i, &w);
  double z0 = secEval(m, i, y, hy);
  if (m->nx < 2 || w == 0.0) return z0;
  return lerp(z0, secEval(m, i + 1, y, hy), w);
}
