/* stabi.c - roll stabilizer / anti-roll bar (spec 4.5, EQ 9-14). */
#include "forces.h"

#include <stdio.h>
#include <stdlib.h>

#include "forces_impl.h"

struct cmStabi {
  double k;                   /* amp * c_eff: F_l = k * (l_r - l_l) */
};

double cm_stabiRateFromAlt(double cAlt) { return cAlt / 2.0; }   /* EQ 14 */

int cm_stabiNew(double c, double amp, cmtStabiUnit unit, double lever, cmStabi** out,
                char* err, size_t nerr) {
  *out = NULL;
  if (cm_suspCheckFinite(c, "Stabi", err, nerr) < 0 ||
      cm_suspCheckFinite(amp, "Stabi.Amplify", err, nerr) < 0 ||
      cm_suspCheckFinite(lever, "stabilizer lever", err, nerr) < 0)
    return -1;
  if (lever < 0.0 || (lever > 0.0 && unit != CM_STABI_NMPRAD)) {
    if (err && nerr) snprintf(err, nerr, "a stabilizer lever > 0 needs the unit Nm/rad");
    return -1;
  }
  cmStabi* s = malloc(sizeof *s);
  if (!s) {
    if (err && nerr) snprintf(err, nerr, "out of memory");
    return -1;
  }
  /* bar angle = wheel-side length / lever: torque c*da acts as force M / lever */
  double ceff = lever > 0.0 ? c / (lever * lever) : c;
  s->k = amp * ceff;
  *out = s;
  return 0;
}

double cm_stabiRate(const cmStabi* s) { return s ? s->k : 0.0; }

void cm_stabiForce(const cmStabi* s, double lLeft, double lRight, double* fLeft, double* fRight,
                   double jac[4]) {
  double k = s ? s->k : 0.0;
  double xs = lRight - lLeft;                        /* EQ 9 / EQ 10 */
  *fLeft = k * xs;                                   /* EQ 11 */
  *fRight = -*fLeft;
  if (jac) {
    jac[0] = -k;
    jac[1] = k;
    jac[2] = k;
    jac[3] = -k;
  }
}

void cm_stabiFree(cmStabi* s) { free(s); }
