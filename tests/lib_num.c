/* lib_num.c - numeric helpers for the tests (lib_num.h) */
#include "lib_num.h"

#include <math.h>

double ln_urand(uint64_t* state) {
  uint64_t r = *state;
  r ^= r >> 12;
  r ^= r << 25;
  r ^= r >> 27;
  *state = r;
  return (double)((r * 0x2545f4914f6cdd1du) >> 11) * 0x1p-53;
}

double ln_ulpErr(double f, double ref) {
  if (isnan(ref)) return isnan(f) ? 0 : INFINITY;
  if (isinf(ref)) return f == ref ? 0 : INFINITY;
  if (!isfinite(f)) return INFINITY;
  double a = fabs(ref);
  double u = nextafter(a, INFINITY) - a;
  return fabs(f - ref) / u;
}

void ln_note(lnWorst* w, double x, double f, double ref, int zeroSign) {
  double e = ln_ulpErr(f, ref);
  if (e > w->err || e != e) {
    w->err = e;
    w->x = x;
  }
  if (zeroSign && f == 0 && ref == 0 && signbit(f) != signbit(ref)) {
    w->err = INFINITY;
    w->x = x;
  }
}
