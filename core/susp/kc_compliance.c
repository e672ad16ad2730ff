/* kc_compliance.c - compliance models: CoeffConstFr1/Fr2 (EQ 22), CoeffLin1DFr1/Fr2
 * (5.4.3) and DisplaceLinFr1/Fr2 (5.4.4). Inputs arrive already decomposed in the
 * model's frame and signed for the wheel (kc.c). */
#include "kc_impl.h"

#include <string.h>

int cm_kcComplEval(const cmKcModel* m, double q0, const double in[CM_KC_NIN],
                   const double din[2][CM_KC_NIN], const double inOpp[CM_KC_NIN],
                   double v[CM_KC_NQ], double dv[2][CM_KC_NQ]) {
  memset(v, 0, CM_KC_NQ * sizeof v[0]);
  memset(dv, 0, 2 * sizeof dv[0]);
  for (int j = 0; j < m->ncol; j++) {
    int q = m->col[j];
    if (q < 0) continue;
    switch (m->kind) {
    case CM_KC_COEFFCONST:                              /* EQ 22: c_self W_self + c_opp W_opp */
      for (int i = 0; i < CM_KC_NIN; i++) {
        v[q] += m->cs[j][i] * in[i] + m->co[j][i] * inOpp[i];
        dv[0][q] += m->cs[j][i] * din[0][i];
        dv[1][q] += m->cs[j][i] * din[1][i];
      }
      break;
    case CM_KC_COEFFLIN1D:                              /* coefficients c(q0) per input */
      for (int i = 0; i < CM_KC_NIN; i++) {
        double sl, cf = cm_kcInterp(m->arg0, m->n0, m->data + (size_t)i * (size_t)m->n0 *
                                                                 (size_t)m->ncol + j,
                                    m->ncol, q0, &sl);
        v[q] += cf * in[i];
        dv[0][q] += sl * in[i] + cf * din[0][i];
        dv[1][q] += cf * din[1][i];
      }
      break;
    case CM_KC_DISPLACELIN: {                           /* displacement map d(W_arg) */
      double sl, d = cm_kcInterp(m->arg0, m->n0, m->data + j, m->ncol, in[m->argIn], &sl);
      v[q] += m->fac[j] * d;
      dv[0][q] += m->fac[j] * sl * din[0][m->argIn];
      dv[1][q] += m->fac[j] * sl * din[1][m->argIn];
      break;
    }
    default:
      return -1;
    }
  }
  return 0;
}
