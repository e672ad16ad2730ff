/* tire_set.h - the tires of one vehicle's wheels (the car's four, a trailer's two or four):
 * each wheel's model kind, parameters and state, and their evaluation as one batch for the
 * equations of motion (cmVhclHooks.tires). The car and the trailer hold one each; the
 * parser fills it (parser/build_car.c cmi_wheelTire*). */
#ifndef CMSIM_TIRE_SET_H
#define CMSIM_TIRE_SET_H

#include "tire/tire.h"
#include "tire/tire_mf52.h"
#include "tire/tire_rt.h"

enum {
  CM_TIRESET_MF52 = 0,        /* Magic Formula 5.2: coef, mf */
  CM_TIRESET_RT = 1,          /* RT-Tire owning its tables: rtp, rt */
  CM_TIRESET_RT_SHARED = 2    /* RT-Tire evaluating another wheel's tables (rt.p) */
};

typedef struct cmTireSet {
  int kind[4];                /* CM_TIRESET_* of each wheel */
  cmTireMF52Coef coef[4];
  cmTireMF52 mf[4];
  cmTireRTPar rtp[4];
  cmTireRT rt[4];
  int batched;                /* 1: every wheel MF 5.2, evaluated as one batch (batch) */
  cmTireMF52Batch batch;
} cmTireSet;

/* after the tires are set up, and again after any change of their coefficients or options:
 * n wheels (0..n-1) of MF 5.2 become one batch (four lanes in one pass, bit for bit what
 * the wheels give one by one); a set with an RT-Tire, or never prepared, is evaluated
 * wheel by wheel */
void cm_tireSetPrepare(cmTireSet* s, int n);

/* wheels k with bit k of active set (k < n of cm_tireSetPrepare): inputs in FrH ->
 * forces/torques in FrH; out[k] of the other wheels untouched */
void cm_tireSetEval(cmTireSet* s, unsigned active, const cmTireIn in[4], cmTireOut out[4]);
/* the tread deformation states of wheel k (longitudinal, lateral) */
void cm_tireSetTread(cmTireSet* s, int k, double* st[2]);
/* after the tread states were set from outside: the RT-Tire's second lateral state follows */
void cm_tireSetTreadSet(cmTireSet* s, int k);
/* every relaxation state of wheel k zero */
void cm_tireSetRelax(cmTireSet* s, int k);
/* the radius a free-rolling wheel turns with at load fz [m] */
double cm_tireSetRollRadius(const cmTireSet* s, int k, double fz);
/* the tables an RT-Tire owns */
void cm_tireSetFree(cmTireSet* s);

#endif
