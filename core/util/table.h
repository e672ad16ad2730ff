/* table.h - characteristic tables: 1-D lookup tables and 2-D maps.
 *
 * Pure numeric code (no parser, no I/O). Builders copy their input into one
 * allocation per table and check it; evaluation never allocates. Every eval
 * takes an optional hint (an interval index cached by the caller, may be NULL):
 * with slowly changing arguments the lookup is O(1), otherwise O(log n). The
 * hint only speeds things up - any value gives the same result.
 *
 * 1-D (cmuLut1): points (x[i], y[i]), x strictly increasing, piecewise linear.
 * Outside [x[0], x[n-1]] the extrapolation mode applies:
 *   CMU_EXTRAP_HOLD    hold the end values (torque curves, limits)
 *   CMU_EXTRAP_LINEAR  extend the first/last segment (spring and damper lines;
 *                      the brake volume curve, spec 9.6: "extrapolated linearly")
 * A one-point table is a constant.
 *
 * 2-D regular map (cmuMap2): z on the grid x[nx] times y[ny], bilinear inside,
 * edge values held outside (spec 8.3.1 asks for maps "prepared" with extended
 * boundaries, i.e. the map itself covers the range; nothing is extrapolated).
 * Built from arrays, from "x y z" triplets forming a complete grid in any order,
 * or from a matrix (first row: placeholder then the x grid; first column: y).
 *
 * 2-D sectioned map (cmuMapSec): spec 8.3.1 PowerTrain.ET.Mapping.Data
 * "specifies blocks for equal speed and vary gas from min to max": consecutive
 * "x y z" rows of equal x form a section, a 1-D line over y; sections may have
 * different y points (real FuelMap.Data files do). Value: each of the two
 * neighbouring sections is evaluated at y (held at its ends), then linear in x
 * (held outside). On a complete grid this equals the bilinear map. */
#ifndef CMSIM_UTIL_TABLE_H
#define CMSIM_UTIL_TABLE_H

typedef enum cmutExtrap {
  CMU_EXTRAP_HOLD = 0,        /* y(x < x0) = y0, y(x > xn) = yn */
  CMU_EXTRAP_LINEAR           /* end segments extended */
} cmutExtrap;

/* cmu_lut1Init results other than a point index */
#define CMU_LUT_OK (-1)
#define CMU_LUT_NOMEM (-2)
#define CMU_LUT_EMPTY (-3)

typedef struct cmuLut1 {
  int n;                      /* points (>= 1 once built) */
  cmutExtrap extrap;
  double* x;                  /* strictly increasing (n); x and y share one malloc */
  double* y;                  /* (n) */
} cmuLut1;

/* build from x[n], y[n]. Returns CMU_LUT_OK (-1); the 0-based index of the first
 * point whose x is not finite or not greater than the previous x; CMU_LUT_EMPTY
 * (n < 1) or CMU_LUT_NOMEM. On any failure *t is empty (safe to free). */
int cmu_lut1Init(cmuLut1* t, const double* x, const double* y, int n, cmutExtrap extrap);
/* the same from n interleaved pairs x0 y0 x1 y1 ... (a 2-column table row-major) */
int cmu_lut1InitPairs(cmuLut1* t, const double* xy, int n, cmutExtrap extrap);
void cmu_lut1Free(cmuLut1* t);

/* y(x); hint may be NULL. NaN in gives NaN out. */
double cmu_lut1Eval(const cmuLut1* t, double x, int* hint);
/* y(x) on segment i (x[i] <= x < x[i+1] or an end segment): the interpolation of
 * cmu_lut1Eval, exact at the nodes */
static inline double cmu_lut1Weight(const cmuLut1* t, int i, double x) {
  double w = (x - t->x[i]) / (t->x[i + 1] - t->x[i]);
  if (t->extrap == CMU_EXTRAP_HOLD) w = w < 0.0 ? 0.0 : w > 1.0 ? 1.0 : w;
  return w;
}
static inline double cmu_lut1OnSegW(const cmuLut1* t, int i, double w) {
  return (1.0 - w) * t->y[i] + w * t->y[i + 1];
}
static inline double cmu_lut1OnSeg(const cmuLut1* t, int i, double x) {
  return cmu_lut1OnSegW(t, i, cmu_lut1Weight(t, i, x));
}
/* the segment cmu_lut1Eval interpolates on for x (n >= 2; hint may be NULL). Tables with the
 * same points share it and the weight: cmu_lut1OnSegW(u, i, cmu_lut1Weight(t, i, x)) is
 * cmu_lut1Eval(u, x, ..) when u has t's points and extrapolation */
int cmu_lut1Seg(const cmuLut1* t, double x, int* hint);
/* the same, the hinted segment tried without the call */
static inline int cmu_lut1SegHint(const cmuLut1* t, double x, int* hint) {
  int i = *hint;
  if (i >= 0 && i <= t->n - 2 && x >= t->x[i] && (i == t->n - 2 || x < t->x[i + 1])) return i;
  return cmu_lut1Seg(t, x, hint);
}
/* cmu_lut1Eval with a hint (not NULL) for a slowly moving x: the hinted segment is tried
 * without the call; the same result */
static inline double cmu_lut1EvalHint(const cmuLut1* t, double x, int* hint) {
  if (t->n < 2) return cmu_lut1Eval(t, x, hint);
  return cmu_lut1OnSeg(t, cmu_lut1SegHint(t, x, hint), x);
}
/* the slope cmu_lut1Slope gives for x on segment i (n >= 2) */
static inline double cmu_lut1SlopeOnSeg(const cmuLut1* t, int i, double x) {
  if (t->extrap == CMU_EXTRAP_HOLD && (x < t->x[0] || x > t->x[t->n - 1])) return 0.0;
  return (t->y[i + 1] - t->y[i]) / (t->x[i + 1] - t->x[i]);
}
/* dy/dx at x: the slope of the segment holding x (at a node the one to its
 * right, at the last node the last one); 0 where the value is held */
double cmu_lut1Slope(const cmuLut1* t, double x, int* hint);
/* cmu_lut1Eval and (*slope) cmu_lut1Slope at x with one segment search: the same values */
double cmu_lut1EvalSlope(const cmuLut1* t, double x, int* hint, double* slope);

/* --- 2-D maps ------------------------------------------------------------------ */

typedef enum cmutTabErr {
  CMU_TAB_OK = 0,
  CMU_TAB_NOMEM,
  CMU_TAB_EMPTY,              /* too few points / rows / columns */
  CMU_TAB_NONFINITE,          /* a value is inf or nan */
  CMU_TAB_ORDER,              /* argument a not greater than the previous b */
  CMU_TAB_MISSING,            /* grid point (a, b) has no row */
  CMU_TAB_DUP                 /* grid point (a, b) given twice */
} cmutTabErr;

/* where a builder failed; rows and columns are 0-based input positions */
typedef struct cmuTabErr {
  cmutTabErr code;
  int row;                    /* the offending row (MISSING: first row with x = a); -1 none */
  int col;                    /* matrix column, else 0 */
  int other;                  /* DUP: row of the first occurrence; else -1 */
  int axis;                   /* ORDER: 0 = x argument, 1 = y argument */
  double a, b;                /* see cmutTabErr */
} cmuTabErr;

typedef struct cmuMap2 {
  int nx, ny;                 /* >= 1 each once built */
  double* x;                  /* strictly increasing (nx); x, y, z share one malloc */
  double* y;                  /* strictly increasing (ny) */
  double* z;                  /* z[iy * nx + ix] = f(x[ix], y[iy])  (nx * ny) */
} cmuMap2;

/* every builder returns CMU_TAB_OK or a code with details in *err (err may be NULL);
 * on failure *m is empty (safe to free) */
int cmu_map2Init(cmuMap2* m, const double* x, int nx, const double* y, int ny,
                 const double* z, cmuTabErr* err);
/* n rows "x y z" (row-major n x 3), any order, every x with every y exactly once */
int cmu_map2FromTriplets(cmuMap2* m, const double* xyz, int n, cmuTabErr* err);
/* nrow x ncol row-major: v[0] ignored, v[1..ncol-1] the x grid, v[r*ncol] the y
 * grid (r >= 1), v[r*ncol + c] = f(x[c-1], y[r-1]) */
int cmu_map2FromMatrix(cmuMap2* m, const double* v, int nrow, int ncol, cmuTabErr* err);
void cmu_map2Free(cmuMap2* m);

/* bilinear z(x, y), edge values held; hint: NULL or int[2] (x and y interval) */
double cmu_map2Eval(const cmuMap2* m, double x, double y, int* hint);

typedef struct cmuMapSec {
  int nx;                     /* sections (>= 1 once built) */
  int npt;                    /* points in all sections */
  double* x;                  /* section arguments, strictly increasing (nx); one malloc */
  double* y;                  /* (npt) strictly increasing within each section */
  double* z;                  /* (npt) */
  int* off;                   /* section i: points off[i] .. off[i+1]-1  (nx + 1) */
} cmuMapSec;

/* n rows "x y z" (row-major n x 3): rows of equal x consecutive, x increasing
 * from section to section, y strictly increasing inside a section */
int cmu_mapSecFromTriplets(cmuMapSec* m, const double* xyz, int n, cmuTabErr* err);
void cmu_mapSecFree(cmuMapSec* m);
/* z(x, y), held outside; hint: NULL or int[2] (section interval, y interval) */
double cmu_mapSecEval(const cmuMapSec* m, double x, double y, int* hint);

#endif
