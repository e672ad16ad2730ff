/* kc_impl.h - the K&C model record, shared by the models and the reader.
 *
 * A model holds its parameters as written for its input side plus the signs that
 * project it onto the wheel it is used for (cm_kcMirror): output signs s[] per
 * quantity, input signs sin[] per load component, and the sign of q1. */
#ifndef CMSIM_KC_IMPL_H
#define CMSIM_KC_IMPL_H

#include "kc.h"

/* suspension coordinates in Data.Name order of the spec */
enum {
  CM_KC_TX = 0, CM_KC_TY, CM_KC_TZ, CM_KC_RX, CM_KC_RY, CM_KC_RZ,
  CM_KC_QSPRING, CM_KC_QDAMP, CM_KC_QBUF, CM_KC_QSTABI, CM_KC_NQ
};

/* compliance inputs: Frc.x Frc.y Frc.z Trq.x Trq.y Trq.z FrcDamp */
enum { CM_KC_FX = 0, CM_KC_FY, CM_KC_FZ, CM_KC_MX, CM_KC_MY, CM_KC_MZ, CM_KC_FDAMP, CM_KC_NIN };

enum { CM_KC_LEFT = 1, CM_KC_RIGHT = 2 };

typedef enum cmKcKind {
  CM_KC_LINEAR = 1, CM_KC_LINEAR2D, CM_KC_SETZERO, CM_KC_COEFFCONST, CM_KC_MAPNL,
  CM_KC_COEFFLIN1D, CM_KC_DISPLACELIN
} cmKcKind;

#define CM_KC_MAXCOL 16

struct cmKcModel {
  cmKcKind kind;
  int fr2;                       /* compliance: forces decomposed in Fr2 */
  int q1steer;                   /* q1 is rack travel (changes sign under mirroring) */
  /* projection onto the wheel (all +1 = as written) */
  double s[CM_KC_NQ];            /* output signs */
  double si[CM_KC_NIN];          /* load component signs */
  double q1s;                    /* sign of q1 */
  /* Linear, Linear2D: a = c[q][0] + c[q][1] q0 + c[q][2] q1 (EQ 17-18) */
  double c[CM_KC_NQ][3];
  /* Data.Name columns: quantity of each column, -1 = skipped ("%rx", unknown) */
  int ncol;
  int col[CM_KC_MAXCOL];
  /* CoeffConst: coefficient of column j for self / opposite input i (SI) */
  double cs[CM_KC_MAXCOL][CM_KC_NIN];
  double co[CM_KC_MAXCOL][CM_KC_NIN];
  /* tables: MapNL (n0 x n1 grid, or n1 = 0 for 1D), CoeffLin1D, DisplaceLin */
  int n0, n1;
  double* arg0;                  /* n0, SI */
  double* arg1;                  /* n1, SI */
  double* data;                  /* MapNL/DisplaceLin: rows x ncol; CoeffLin1D: see kc_compliance.c */
  double off[CM_KC_MAXCOL], d0[CM_KC_MAXCOL], d1[CM_KC_MAXCOL], fac[CM_KC_MAXCOL];
  int argIn;                     /* DisplaceLin: the input the map depends on */
};

/* a model of kind with all signs +1 and the kind's defaults; NULL if out of memory */
cmKcModel* cm_kcNew(cmKcKind kind);
void cm_kcModelFree(cmKcModel* m);
/* project parameters given for one side onto the other side (an involution) */
void cm_kcMirror(cmKcModel* m);
/* quantity index of a Data.Name key ("tx" ... "lStabi"), -1 if unknown */
int cm_kcQuantity(const char* name);
extern const char* const cm_kcQuantityName[CM_KC_NQ];

/* model values as parametrized (before the output signs, q1 already signed):
 * v[q], dv[0][q] = dv/dq0, dv[1][q] = dv/dq1, all CM_KC_NQ entries written */
void cm_kcLinearEval(const cmKcModel* m, double q0, double q1, double v[CM_KC_NQ],
                     double dv[2][CM_KC_NQ]);
int cm_kcMapNLEval(const cmKcModel* m, double q0, double q1, double v[CM_KC_NQ],
                   double dv[2][CM_KC_NQ]);
/* compliance: in/inOpp are the load components as the model sees them (signed, in
 * its frame), din[k][i] their derivatives wrt q0/q1 (Fr2 rotation) */
int cm_kcComplEval(const cmKcModel* m, double q0, const double in[CM_KC_NIN],
                   const double din[2][CM_KC_NIN], const double inOpp[CM_KC_NIN],
                   double v[CM_KC_NQ], double dv[2][CM_KC_NQ]);
/* piecewise linear y(at) over increasing x[0..n-1] (y[k * stride]), continued
 * linearly beyond the ends; *slope = dy/dat. n = 1: constant. */
double cm_kcInterp(const double* x, int n, const double* y, int stride, double at, double* slope);
/* index i of the interval x[i] .. x[i+1] used for at (0 .. n-2), 0 if n < 2 */
int cm_kcInterval(const double* x, int n, double at);
/* SetZero: the quantities to clear */
int cm_kcSetZeroMask(const cmKcModel* m, int mask[CM_KC_NQ]);

#endif
