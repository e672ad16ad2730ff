/* aero_coeff6x1.c - wind loads "Coeff6x1" (spec 6.3.1, EQ 24-25) */
#include "aero/aero.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/fastatan2.h"

#define RAD2DEG (180.0 / 3.14159265358979323846)

int cm_aeroInit(cmAero* a, const double pos[3], double area, double lref, const double* tab,
                int nrow, char* msg, size_t nmsg) {
  memset(a, 0, sizeof *a);
  if (!(isfinite(area) && area >= 0.0)) {
    snprintf(msg, nmsg, "reference area %g must be finite and >= 0", area);
    return -1;
  }
  if (!(isfinite(lref) && lref >= 0.0)) {
    snprintf(msg, nmsg, "reference length %g must be finite and >= 0", lref);
    return -1;
  }
  if (nrow < 1 || !tab) {
    snprintf(msg, nmsg, "coefficient table has no rows");
    return -1;
  }
  double* x = malloc(2 * (size_t)nrow * sizeof *x);
  if (!x) {
    snprintf(msg, nmsg, "out of memory");
    return -1;
  }
  double* y = x + nrow;
  for (int r = 0; r < nrow; r++) x[r] = tab[r * 7];
  for (int k = 0; k < CMA_NCOEFF; k++) {
    for (int r = 0; r < nrow; r++) {
      y[r] = tab[r * 7 + 1 + k];
      if (!isfinite(y[r])) {
        snprintf(msg, nmsg, "row %d: column %d is not a finite number", r, k + 2);
        free(x);
        cm_aeroFree(a);
        return -1;
      }
    }
    int rc = cmu_lut1Init(&a->c[k], x, y, nrow, CMU_EXTRAP_HOLD);
    if (rc != CMU_LUT_OK) {
      if (rc >= 0)
        snprintf(msg, nmsg, "row %d: tau %g is not finite or not greater than the previous", rc,
                 x[rc]);
      else
        snprintf(msg, nmsg, "out of memory");
      free(x);
      cm_aeroFree(a);
      return -1;
    }
  }
  free(x);
  a->oneX = 1;                /* every table from the same x[] */
  if (pos) memcpy(a->pos, pos, sizeof a->pos);
  a->area = area;
  a->lref = lref;
  return 0;
}

void cm_aeroFree(cmAero* a) {
  for (int k = 0; k < CMA_NCOEFF; k++) cmu_lut1Free(&a->c[k]);
}

void cm_aeroSaeToFr1(const double sae[6], double frc[3], double trq[3]) {
  /* EQ 24: F_D = -F_X, F_S = F_Y, F_L = -F_Z (SAE); then (X, Y, Z) -> (x, -y, -z) */
  frc[0] = -sae[0];
  frc[1] = -sae[1];
  frc[2] = sae[2];
  /* EQ 25: M_RM = M_X, M_PM = M_Y, M_YM = M_Z (SAE); same half turn */
  trq[0] = sae[3];
  trq[1] = -sae[4];
  trq[2] = -sae[5];
}

void cm_aeroEval(const cmAero* a, const double vres[3], double rho, cmAeroOut* out) {
  /* the vehicle's velocity through the air, horizontal part */
  double ux = -vres[0], uy = -vres[1];
  double v2 = ux * ux + uy * uy;
  out->vinf = sqrt(v2);
  out->tau = v2 > 0.0 ? cmu_atan2(uy, ux) : 0.0;
  double taudeg = out->tau * RAD2DEG;
  if (a->oneX && a->c[0].n >= 2) {
    /* one segment search and weight for all six (the same points): the same values */
    const int i = cmu_lut1SegHint(&a->c[0], taudeg, &out->hint[0]);
    const double w = cmu_lut1Weight(&a->c[0], i, taudeg);
    for (int k = 0; k < CMA_NCOEFF; k++) out->coef[k] = cmu_lut1OnSegW(&a->c[k], i, w);
  } else {
    for (int k = 0; k < CMA_NCOEFF; k++)
      out->coef[k] = a->c[k].n > 0 ? cmu_lut1Eval(&a->c[k], taudeg, &out->hint[k]) : 0.0;
  }
  double qa = 0.5 * rho * v2 * a->area;     /* rho/2 A v_inf^2 */
  for (int k = 0; k < 3; k++) out->sae[k] = qa * out->coef[k];                 /* EQ 24 */
  for (int k = 3; k < 6; k++) out->sae[k] = qa * a->lref * out->coef[k];       /* EQ 25 */
  cm_aeroSaeToFr1(out->sae, out->frc, out->trq);
}

void cm_aeroMoveTrq(const double frc[3], const double trq[3], const double from[3],
                    const double to[3], double trqTo[3]) {
  double r[3] = {from[0] - to[0], from[1] - to[1], from[2] - to[2]};
  double m[3] = {trq[0] + r[1] * frc[2] - r[2] * frc[1],
                 trq[1] + r[2] * frc[0] - r[0] * frc[2],
                 trq[2] + r[0] * frc[1] - r[1] * frc[0]};
  memcpy(trqTo, m, sizeof m);
}

void cm_aeroEvalFr1(const cmAero* a, const double vair[3], double rho, cmAeroOut* out, double F[3],
                    double M[3]) {
  double vres[3] = {-vair[0], -vair[1], -vair[2]};
  cm_aeroEval(a, vres, rho, out);
  const double* p = a->pos;
  const double* f = out->frc;
  for (int i = 0; i < 3; i++) F[i] = f[i];
  M[0] = out->trq[0] + p[1] * f[2] - p[2] * f[1];
  M[1] = out->trq[1] + p[2] * f[0] - p[0] * f[2];
  M[2] = out->trq[2] + p[0] * f[1] - p[1] * f[0];
}
