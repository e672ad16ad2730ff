/* result_diff.h - compare two results (result_read.h) quantity by quantity.
 *
 * Which quantities: those in both files (all but Time, or those matching a -q glob).
 * Time base: with a "Time" column in both, the compared span is the overlap of the two
 * time ranges and the window [from, to]; every sample of A in the span is compared with B
 * linearly interpolated at its time, and every sample of B with A interpolated (the same
 * step on both sides compares sample by sample, exactly). Without Time in either file the
 * rows are compared by index. A point is within tolerance if
 *   |a - b| <= atol + rtol * max(|a|, |b|)
 * (NaN equals NaN, an infinity only itself). atol/rtol are global or per glob pattern
 * ("PATTERN=ATOL[,RTOL]", the last matching pattern wins; RTOL left out keeps the global).
 * Also a difference: different units (both given), time ranges (within the window) that do
 * not end at the same time, and with strict, a quantity that only one file has.
 *
 * No printing: the CLI prints the report. Status: CMR_SAME 0, CMR_DIFF 1, CMR_FAIL 2
 * (cannot compare; message in err), which are cmsim diff's exit codes. */
#ifndef CMSIM_RESULT_DIFF_H
#define CMSIM_RESULT_DIFF_H

#include <stddef.h>

#include "result_read.h"

#define CMR_SAME 0
#define CMR_DIFF 1
#define CMR_FAIL 2

typedef struct cmrTol {
  char* pattern;              /* glob (fnmatch) over quantity names */
  double atol, rtol;          /* rtol < 0: the global one */
} cmrTol;

typedef struct cmrDiffOpt {
  double atol, rtol;          /* global tolerances */
  cmrTol* tol;                /* per pattern (ntol) */
  int ntol, captol;
  char** pattern;             /* -q globs (npattern); none: every common quantity */
  int npattern, cappat;
  double from, to;            /* time window; -HUGE_VAL / HUGE_VAL for none */
  int strict;                 /* a quantity in only one file is a difference */
} cmrDiffOpt;

typedef struct cmrQDiff {
  const char* name;           /* points into A */
  const char* unitA;
  const char* unitB;
  int ia, ib;                 /* column in A and B */
  double atol, rtol;          /* the tolerance applied */
  int differs;                /* some point outside the tolerance, or the unit differs */
  int unitdiff;
  size_t npts, nout;          /* points compared, points outside */
  double maxdev;              /* largest |a - b| (HUGE_VAL for NaN against a number) */
  double tmax, amax, bmax;    /* where (time or row index) and the two values there */
  double tfirst;              /* first point outside */
} cmrQDiff;

typedef struct cmrDiffReport {
  cmrQDiff* q;                /* compared quantities in A's column order (nq) */
  int nq;
  int ndiff;                  /* quantities that differ */
  const char** onlyA;         /* selected names that only A has (nonlyA), into A */
  int nonlyA;
  const char** onlyB;
  int nonlyB;
  int bytime;                 /* 1: on Time, 0: by row index */
  double a0, a1, b0, b1;      /* time (or row) range of A and B */
  double t0, t1;              /* compared span */
  int rangediff;              /* the ranges within the window do not agree */
  size_t npa, npb;            /* samples of A and B in the span */
  int status;                 /* CMR_SAME, CMR_DIFF */
} cmrDiffReport;

void cmr_diffOptInit(cmrDiffOpt* o);
void cmr_diffOptFree(cmrDiffOpt* o);

/* "Car.a*=0.05,0.01" (atol 0.05, rtol 0.01) or "Car.v=0.1" (rtol the global); several
 * separated by ';'. Appends to o; 0, or -1 with err "bad tolerance 'SPEC': ..." */
int cmr_tolParse(cmrDiffOpt* o, const char* spec, char* err, size_t nerr);
/* a -q glob; 0 or -1 on out of memory */
int cmr_addPattern(cmrDiffOpt* o, const char* pattern);
/* a number >= 0 (finite), the whole text; 0 or -1 */
int cmr_parseTolNum(const char* s, double* out);
/* the tolerance for a quantity name */
void cmr_tolFor(const cmrDiffOpt* o, const char* name, double* atol, double* rtol);

/* compare a (reference) with b; CMR_SAME / CMR_DIFF with rep filled, or CMR_FAIL with a
 * message in err (no common quantity, no common time span, Time in only one file, ...) */
int cmr_diff(const cmrResult* a, const cmrResult* b, const cmrDiffOpt* o, cmrDiffReport* rep,
             char* err, size_t nerr);
void cmr_diffFree(cmrDiffReport* rep);

/* linear interpolation of v over the nondecreasing t[0..n) at x (clamped at the ends); an
 * exact time stamp gives its sample unchanged. *hint speeds up increasing x (may be NULL). */
double cmr_interp(const double* t, const double* v, size_t n, double x, size_t* hint);

#endif
