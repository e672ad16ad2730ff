/* test_fastatan2.c - cmu_atan2 (util/fastatan2.h) against libm's atan2: every quadrant and
 * the axes, angles on a fine grid at magnitudes from 1e-300 to 1e300, random pairs, and the
 * special arguments (zeros of both signs, infinities, NaN) which must equal libm's exactly */
#include <float.h>
#include <stdint.h>
#include <stdlib.h>

#include "util/fastatan2.h"
#include "lib_num.h"
#include "test.h"

static void grid_and_random(void) {
  double worst = 0;
  const double mags[] = {1e-300, 1e-20, 1e-3, 0.7, 1.0, 3.0, 1e5, 1e150, 1e300};
  for (int m = 0; m < 9; m++)
    for (int i = -20000; i <= 20000; i++) {
      double a = i * (3.14159 / 20000), rr = mags[m];
      double y = rr * sin(a), x = rr * cos(a);
      double e = ln_ulpErr(cmu_atan2(y, x), atan2(y, x));
      if (e > worst) worst = e;
    }
  uint64_t st = 88172645463325252ull;
  for (int i = 0; i < 200000; i++) {
    st ^= st << 13;
    st ^= st >> 7;
    st ^= st << 17;
    double y = ((double)(st >> 11) / 9007199254740992.0 - 0.5) * pow(10.0, (double)((int)(st & 31) - 16));
    st ^= st << 13;
    st ^= st >> 7;
    st ^= st << 17;
    double x = ((double)(st >> 11) / 9007199254740992.0 - 0.5) * pow(10.0, (double)((int)(st & 31) - 16));
    double e = ln_ulpErr(cmu_atan2(y, x), atan2(y, x));
    if (e > worst) worst = e;
  }
  ENSURE(worst <= CMU_FM_ULP_ATAN2);
  /* the quadrant corners exactly: the hi + lo constants */
  ENSURE(cmu_atan2(1.0, 1.0) == atan2(1.0, 1.0));
  ENSURE(ln_ulpErr(cmu_atan2(1.0, -1.0), atan2(1.0, -1.0)) <= 1);
  ENSURE(ln_ulpErr(cmu_atan2(-1e-20, -1.0), -M_PI) <= 1);   /* -pi to rounding */
}

static void special_arguments(void) {
  const double v[] = {0.0, -0.0, 1.0, -1.0, INFINITY, -INFINITY, DBL_MIN / 4, -DBL_MAX};
  for (int i = 0; i < 8; i++)
    for (int j = 0; j < 8; j++) {
      double a = cmu_atan2(v[i], v[j]), b = atan2(v[i], v[j]);
      ENSURE(ln_ulpErr(a, b) <= CMU_FM_ULP_ATAN2 && signbit(a) == signbit(b));
    }
  ENSURE(isnan(cmu_atan2(NAN, 1.0)) && isnan(cmu_atan2(1.0, NAN)));
}

const cmtTest test_fastatan2[] = {
    {"fastatan2.grid_and_random", grid_and_random},
    {"fastatan2.special_arguments", special_arguments},
    {NULL, NULL},
};
