/* lib_num.h - numeric helpers for the tests of the fast functions (test_fastmath.c,
 * test_fastmath_vec.c, test_fastatan2.c, test_tire_batch.c): a reproducible uniform random
 * number, the error of a result in ulp of a reference, the worst case so far */
#ifndef CMSIM_LIB_NUM_H
#define CMSIM_LIB_NUM_H

#include <stdint.h>

/* xorshift64*: uniform in [0, 1); *state is the generator (any non-zero seed) */
double ln_urand(uint64_t* state);
/* |f - ref| in ulp of ref (the spacing of doubles at |ref|, the smallest subnormal at 0);
 * inf/NaN results must match exactly (same class, same sign), else infinity */
double ln_ulpErr(double f, double ref);

/* the largest error noted and where */
typedef struct lnWorst {
  double err, x;
} lnWorst;
/* note the error of f at x against ref; zeroSign: a zero must also have ref's sign */
void ln_note(lnWorst* w, double x, double f, double ref, int zeroSign);

#endif
