/* fastatan2.h - atan2 from util/fastmath.h's atan, for the per-step angle outputs (car and
 * trailer yaw/roll/side slip, the aerodynamic flow angle) where glibc's atan2 with its
 * floating-point environment save/restore costs ~100 instructions a call.
 *
 * Both arguments of the atan are within [0, 1] (the smaller magnitude over the larger), so
 * the quotient's rounding moves the result by at most half an ulp and the atan adds its
 * own (CMU_FM_ULP_ATAN); pi/2 and pi enter as hi + lo pairs. Zeros, infinities and NaN go
 * to libm (their signs and quadrants are libm's rules). Within 2 ulp of libm, asserted by
 * tests/test_fastatan2.c. */
#ifndef CMSIM_UTIL_FASTATAN2_H
#define CMSIM_UTIL_FASTATAN2_H

#include <math.h>

#include "util/fastmath.h"

#define CMU_FM_ULP_ATAN2 2.0

#ifdef CMU_FASTMATH_LIBM
#define cmu_atan2 atan2
#else
CMU_FM_INLINE double cmu_atan2(double y, double x) {
  double ax = fabs(x), ay = fabs(y);
  /* zeros, infinities, NaN (the comparisons below fail for NaN) */
  if (!(ax > 0 && ay > 0 && ax < INFINITY && ay < INFINITY)) return atan2(y, x);
  const double pi2hi = 0x1.921fb54442d18p+0, pi2lo = 0x1.1a62633145c07p-54;
  const double pihi = 0x1.921fb54442d18p+1, pilo = 0x1.1a62633145c07p-53;
  double r;
  if (ay <= ax) {
    r = cmu_atan(ay / ax);                          /* [0, pi/4] */
    if (x < 0) r = pihi + (pilo - r);
  } else {
    double t = cmu_atan(ax / ay);                   /* [0, pi/4] */
    r = x < 0 ? pi2hi + (pi2lo + t) : pi2hi + (pi2lo - t);
  }
  return copysign(r, y);
}
#endif

#endif
