/* tire_set.c - one vehicle's tires (tire_set.h) */
#include "tire/tire_set.h"

void cm_tireSetPrepare(cmTireSet* s, int n) {
  s->batched = n > 0 && n <= 4;
  for (int k = 0; k < n && s->batched; k++) s->batched = s->kind[k] == CM_TIRESET_MF52;
  if (!s->batched) return;
  cmTireMF52* t[4];
  for (int k = 0; k < n; k++) t[k] = &s->mf[k];
  cm_tireMF52BatchInit(&s->batch, t, n);
}

/* the tires one by one (RT-Tire or a mix): out of line, so that the batch's path, inlined
 * into the vehicles' tire hooks, saves no registers for this loop */
__attribute__((noinline)) static void evalEach(cmTireSet* s, unsigned active, const cmTireIn in[4],
                                               cmTireOut out[4]) {
  for (int k = 0; k < 4; k++) {
    if (!(active & 1u << k)) continue;
    if (s->kind[k] != CM_TIRESET_MF52) cm_tireRTEval(&s->rt[k], &in[k], &out[k]);
    else cm_tireMF52Eval(&s->mf[k], &in[k], &out[k]);
  }
}

void cm_tireSetEval(cmTireSet* s, unsigned active, const cmTireIn in[4], cmTireOut out[4]) {
  if (s->batched) cm_tireMF52BatchEval(&s->batch, active, in, out);
  else evalEach(s, active, in, out);
}

void cm_tireSetTread(cmTireSet* s, int k, double* st[2]) {
  if (s->kind[k] != CM_TIRESET_MF52) {
    st[0] = &s->rt[k].u;
    st[1] = &s->rt[k].v;
  } else {
    st[0] = &s->mf[k].u;
    st[1] = &s->mf[k].v;
  }
}

void cm_tireSetTreadSet(cmTireSet* s, int k) {
  if (s->kind[k] != CM_TIRESET_MF52) s->rt[k].w = s->rt[k].v;
}

void cm_tireSetRelax(cmTireSet* s, int k) {
  s->mf[k].u = s->mf[k].v = 0;
  s->rt[k].u = s->rt[k].v = s->rt[k].w = 0;
}

double cm_tireSetRollRadius(const cmTireSet* s, int k, double fz) {
  return s->kind[k] != CM_TIRESET_MF52 ? s->rt[k].p->kinRollRadius : cm_tireMF52Re(&s->coef[k], fz);
}

void cm_tireSetFree(cmTireSet* s) {
  for (int k = 0; k < 4; k++)
    if (s->kind[k] == CM_TIRESET_RT) cm_tireRTFree(&s->rtp[k]);
}
