/* kc_linear.c - kinematics models "Linear" (EQ 17) and "Linear2D" (EQ 18). */
#include "kc_impl.h"

void cm_kcLinearEval(const cmKcModel* m, double q0, double q1, double v[CM_KC_NQ],
                     double dv[2][CM_KC_NQ]) {
  if (m->kind == CM_KC_LINEAR2D) {
    for (int q = 0; q < CM_KC_NQ; q++) {
      v[q] = m->c[q][0] + m->c[q][1] * q0 + m->c[q][2] * q1;  /* EQ 17, EQ 18 */
      dv[0][q] = m->c[q][1];
      dv[1][q] = m->c[q][2];
    }
  } else {
    for (int q = 0; q < CM_KC_NQ; q++) {
      v[q] = m->c[q][0] + m->c[q][1] * q0;              /* EQ 17 */
      dv[0][q] = m->c[q][1];
      dv[1][q] = 0;
    }
  }
}
