/* kc_setzero.c - "SetZero" (EQ 21 kinematics, EQ 23 compliance): the selected
 * quantities of the displacements of the earlier models of the same chain
 * (kinematics or compliance) are cleared; the chain does the clearing. */
#include "kc_impl.h"

int cm_kcSetZeroMask(const cmKcModel* m, int mask[CM_KC_NQ]) {
  int n = 0;
  for (int q = 0; q < CM_KC_NQ; q++) mask[q] = 0;
  for (int j = 0; j < m->ncol; j++)
    if (m->col[j] >= 0 && !mask[m->col[j]]) {
      mask[m->col[j]] = 1;
      n++;
    }
  return n;
}
