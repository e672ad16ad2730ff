/* kc_mapnl.c - kinematics model "MapNL" (EQ 19-20): a 1D table over q0 or a 2D
 * table over (q0, q1), interpolated (bi)linearly, continued linearly beyond the
 * sample range; each column is value = Fac2SI (Data + Offset + dArg0 q0 + dArg1 q1). */
#include "kc_impl.h"

#include <string.h>

int cm_kcMapNLEval(const cmKcModel* m, double q0, double q1, double v[CM_KC_NQ],
                   double dv[2][CM_KC_NQ]) {
  memset(v, 0, CM_KC_NQ * sizeof v[0]);
  memset(dv, 0, 2 * sizeof dv[0]);
  if (m->n0 < 1) return -1;
  for (int j = 0; j < m->ncol; j++) {
    int q = m->col[j];
    if (q < 0) continue;
    double d, dd0, dd1 = 0;
    if (m->n1 == 0) {
      d = cm_kcInterp(m->arg0, m->n0, m->data + j, m->ncol, q0, &dd0);
    } else {
      /* rows: Arg0 constant, Arg1 varied first (5.3.2) */
      int i0 = cm_kcInterval(m->arg0, m->n0, q0), i1 = cm_kcInterval(m->arg1, m->n1, q1);
      int k0 = m->n0 > 1 ? 1 : 0, k1 = m->n1 > 1 ? 1 : 0;
      double t0 = k0 ? (q0 - m->arg0[i0]) / (m->arg0[i0 + 1] - m->arg0[i0]) : 0;
      double t1 = k1 ? (q1 - m->arg1[i1]) / (m->arg1[i1 + 1] - m->arg1[i1]) : 0;
      double h0 = k0 ? m->arg0[i0 + 1] - m->arg0[i0] : 1;
      double h1 = k1 ? m->arg1[i1 + 1] - m->arg1[i1] : 1;
      const double* D = m->data + j;
      size_t nc = (size_t)m->ncol;
      double d00 = D[(size_t)(i0 * m->n1 + i1) * nc];
      double d01 = D[(size_t)(i0 * m->n1 + i1 + k1) * nc];
      double d10 = D[(size_t)((i0 + k0) * m->n1 + i1) * nc];
      double d11 = D[(size_t)((i0 + k0) * m->n1 + i1 + k1) * nc];
      d = (1 - t0) * (1 - t1) * d00 + (1 - t0) * t1 * d01 + t0 * (1 - t1) * d10 + t0 * t1 * d11;
      dd0 = k0 ? ((1 - t1) * (d10 - d00) + t1 * (d11 - d01)) / h0 : 0;
      dd1 = k1 ? ((1 - t0) * (d01 - d00) + t0 * (d11 - d10)) / h1 : 0;
    }
    v[q] += m->fac[j] * (d + m->off[j] + m->d0[j] * q0 + m->d1[j] * q1);   /* EQ 20 */
    dv[0][q] += m->fac[j] * (dd0 + m->d0[j]);
    dv[1][q] += m->fac[j] * (dd1 + m->d1[j]);
  }
  return 0;
}
