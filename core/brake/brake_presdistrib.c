/* brake_presdistrib.c - the simple brake model PresDistrib (spec 9.5, EQ 52-54).
 *
 * pMC follows the pedal at once (EQ 52 or 53). The wheel pressure is pMC seen
 * through a dead time tResp and a first-order lag of time constant tBuildUp
 * (the corpus keys Brake.System.tResp / tBuildUp), so that after a step of pMC
 * the wheel pressure reaches 63% of the step tBuildUp after tResp. The lag is
 * integrated exactly for an input held over the step: p += (u - p)(1 - e^(-dt/tau)).
 * With tResp = tBuildUp = 0 the wheel pressure is pMC and EQ 54 holds exactly. */
#include "brake/brake.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "util/clones.h"

void cm_brakePDParDefaults(cmBrakePDPar* p) {
  memset(p, 0, sizeof *p);
  p->base = CMB_PEDALPOS;
  p->pedal2Frc = 300.0;
}

int cm_brakePDInit(cmBrakePD* b, const cmBrakePDPar* p, char* msg, size_t nmsg) {
  memset(b, 0, sizeof *b);
  if (!(p->tResp >= 0.0) || !(p->tBuildUp >= 0.0) || !isfinite(p->tResp) ||
      !isfinite(p->tBuildUp)) {
    snprintf(msg, nmsg, "tResp and tBuildUp must be finite and >= 0");
    return -1;
  }
  if (!isfinite(p->pos2pMC) || !isfinite(p->frc2pMC) || !isfinite(p->pedal2Frc)) {
    snprintf(msg, nmsg, "the pedal to pressure factors must be finite");
    return -1;
  }
  b->p = *p;
  return 0;
}

/* the input tResp ago. A sample at time t_i stands for the step (t_i - dt, t_i]
 * (held input), so the value at tq is the oldest sample with t_i >= tq; before
 * the start (tq <= 0) the system was at rest. A ring too short for tResp/dt
 * gives its oldest sample (documented limit: CMB_PD_HIST steps). */
static double delayed(const cmBrakePD* b, double tq) {
  if (tq <= 1e-9) return 0.0;
  double v = 0.0;
  for (int k = 0; k < b->nh; k++) {
    int i = (b->ih - 1 - k + 2 * CMB_PD_HIST) % CMB_PD_HIST;
    if (b->ht[i] < tq - 1e-9) break;
    v = b->hp[i];
  }
  return v;
}

int cm_brakePDEval(cmBrakePD* b, tBrakeIF* bif, double dt) {
  const cmBrakePDPar* p = &b->p;
  bif->PedFrc = bif->Pedal * p->pedal2Frc;
  double pmc;
  if (bif->Use_pMCInput) pmc = bif->pMC_in;
  else if (p->base == CMB_PEDALFORCE) pmc = p->frc2pMC * bif->PedFrc;  /* EQ 52 */
  else pmc = p->pos2pMC * bif->Pedal;                                 /* EQ 53 */
  bif->pMC = pmc;
  /* input of the lag over this step: pMC delayed by tResp */
  b->t += dt;
  double u = pmc;
  if (p->tResp > 0.0) {
    b->ht[b->ih] = b->t;
    b->hp[b->ih] = pmc;
    b->ih = (b->ih + 1) % CMB_PD_HIST;
    if (b->nh < CMB_PD_HIST) b->nh++;
    u = delayed(b, b->t - p->tResp);
  }
  if (p->tBuildUp > 0.0) b->pLag += (u - b->pLag) * (1.0 - exp(-dt / p->tBuildUp));
  else b->pLag = u;
  CMU_UNROLL
  for (int k = 0; k < 4; k++) {
    bif->pWB[k] = b->pLag;
    bif->Trq_WB[k] = p->pWB2Trq[k] * bif->pWB[k];  /* EQ 54 */
  }
  return 0;
}
