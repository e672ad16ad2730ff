/* tire_mf52.h - Pacejka Magic Formula 5.2 tire model, spec 10.4 (ADAMS-conform variant).
 *
 * The coefficients are the ADAMS .tir keys (spec 10.4.2 - 10.4.15); the reader
 * lives in parser/tir.c. Evaluation is pure numeric code: no allocation, no
 * strings, no I/O. Units SI, angles in radians.
 *
 * Left/right: the coefficients describe a tire of side TYRESIDE. A tire mounted
 * on the other side is evaluated mirrored (lateral velocity and camber negated
 * on input; Fy, Mx, Mz and the slip angle negated on output) - here and only here. */
#ifndef CMSIM_TIRE_MF52_H
#define CMSIM_TIRE_MF52_H

#include <stddef.h>

#include "tire/tire.h"

/* sections of the .tir file; the infofile form prefixes the keys ("Long.PCX1") */
typedef enum cmtMF52Sect {
  CM_MF52_MODEL = 0,
  CM_MF52_DIMENSION,
  CM_MF52_VERTICAL,
  CM_MF52_RANGE,
  CM_MF52_SCALING,
  CM_MF52_LONG,
  CM_MF52_OVERTURN,
  CM_MF52_LAT,
  CM_MF52_ROLL,
  CM_MF52_ALIGN,
  CM_MF52_NSECT
} cmtMF52Sect;

/* X(section, KEY, default): every coefficient, named as in the .tir file.
 * Defaults for absent keys: scale factors 1 (spec 10.4.3), LONGVL 10 m/s
 * (spec 10.4.13), VXLOW 1 m/s (ADAMS), everything else 0 (no effect). */
#define CM_MF52_COEFS(X)                                                                 \
  X(MODEL, FITTYP, 0) X(MODEL, USE_MODE, 0) X(MODEL, VXLOW, 1) X(MODEL, LONGVL, 10)      \
  X(DIMENSION, UNLOADED_RADIUS, 0) X(DIMENSION, WIDTH, 0) X(DIMENSION, ASPECT_RATIO, 0)  \
  X(DIMENSION, RIM_RADIUS, 0) X(DIMENSION, RIM_WIDTH, 0)                                 \
  X(VERTICAL, VERTICAL_STIFFNESS, 0) X(VERTICAL, VERTICAL_DAMPING, 0)                    \
  X(VERTICAL, BREFF, 0) X(VERTICAL, DREFF, 0) X(VERTICAL, FREFF, 0)                      \
  X(VERTICAL, FNOMIN, 0)                                                                 \
  X(RANGE, KPUMIN, -1.5) X(RANGE, KPUMAX, 1.5) X(RANGE, ALPMIN, -1.5)                    \
  X(RANGE, ALPMAX, 1.5) X(RANGE, CAMMIN, -1) X(RANGE, CAMMAX, 1)                         \
  X(RANGE, FZMIN, 0) X(RANGE, FZMAX, 0)                                                  \
  X(SCALING, LFZO, 1) X(SCALING, LCX, 1) X(SCALING, LMUX, 1) X(SCALING, LEX, 1)          \
  X(SCALING, LKX, 1) X(SCALING, LHX, 1) X(SCALING, LVX, 1) X(SCALING, LGAX, 1)           \
  X(SCALING, LCY, 1) X(SCALING, LMUY, 1) X(SCALING, LEY, 1) X(SCALING, LKY, 1)           \
  X(SCALING, LHY, 1) X(SCALING, LVY, 1) X(SCALING, LGAY, 1) X(SCALING, LTR, 1)           \
  X(SCALING, LRES, 1) X(SCALING, LGAZ, 1) X(SCALING, LXAL, 1) X(SCALING, LYKA, 1)        \
  X(SCALING, LVYKA, 1) X(SCALING, LS, 1) X(SCALING, LSGKP, 1) X(SCALING, LSGAL, 1)       \
  X(SCALING, LGYR, 1) X(SCALING, LMX, 1) X(SCALING, LVMX, 1) X(SCALING, LMY, 1)          \
  X(LONG, PCX1, 0) X(LONG, PDX1, 0) X(LONG, PDX2, 0) X(LONG, PDX3, 0)                    \
  X(LONG, PEX1, 0) X(LONG, PEX2, 0) X(LONG, PEX3, 0) X(LONG, PEX4, 0)                    \
  X(LONG, PKX1, 0) X(LONG, PKX2, 0) X(LONG, PKX3, 0) X(LONG, PHX1, 0) X(LONG, PHX2, 0)   \
  X(LONG, PVX1, 0) X(LONG, PVX2, 0) X(LONG, RBX1, 0) X(LONG, RBX2, 0) X(LONG, RCX1, 0)   \
  X(LONG, REX1, 0) X(LONG, REX2, 0) X(LONG, RHX1, 0)                                     \
  X(LONG, PTX1, 0) X(LONG, PTX2, 0) X(LONG, PTX3, 0)                                     \
  X(OVERTURN, QSX1, 0) X(OVERTURN, QSX2, 0) X(OVERTURN, QSX3, 0)                         \
  X(LAT, PCY1, 0) X(LAT, PDY1, 0) X(LAT, PDY2, 0) X(LAT, PDY3, 0)                        \
  X(LAT, PEY1, 0) X(LAT, PEY2, 0) X(LAT, PEY3, 0) X(LAT, PEY4, 0)                        \
  X(LAT, PKY1, 0) X(LAT, PKY2, 0) X(LAT, PKY3, 0)                                        \
  X(LAT, PHY1, 0) X(LAT, PHY2, 0) X(LAT, PHY3, 0)                                        \
  X(LAT, PVY1, 0) X(LAT, PVY2, 0) X(LAT, PVY3, 0) X(LAT, PVY4, 0)                        \
  X(LAT, RBY1, 0) X(LAT, RBY2, 0) X(LAT, RBY3, 0) X(LAT, RCY1, 0)                        \
  X(LAT, REY1, 0) X(LAT, REY2, 0) X(LAT, RHY1, 0) X(LAT, RHY2, 0)                        \
  X(LAT, RVY1, 0) X(LAT, RVY2, 0) X(LAT, RVY3, 0) X(LAT, RVY4, 0) X(LAT, RVY5, 0)        \
  X(LAT, RVY6, 0) X(LAT, PTY1, 0) X(LAT, PTY2, 0)                                        \
  X(ROLL, QSY1, 0) X(ROLL, QSY2, 0) X(ROLL, QSY3, 0) X(ROLL, QSY4, 0)                    \
  X(ALIGN, QBZ1, 0) X(ALIGN, QBZ2, 0) X(ALIGN, QBZ3, 0) X(ALIGN, QBZ4, 0)                \
  X(ALIGN, QBZ5, 0) X(ALIGN, QBZ9, 0) X(ALIGN, QBZ10, 0) X(ALIGN, QCZ1, 0)               \
  X(ALIGN, QDZ1, 0) X(ALIGN, QDZ2, 0) X(ALIGN, QDZ3, 0) X(ALIGN, QDZ4, 0)                \
  X(ALIGN, QDZ6, 0) X(ALIGN, QDZ7, 0) X(ALIGN, QDZ8, 0) X(ALIGN, QDZ9, 0)                \
  X(ALIGN, QEZ1, 0) X(ALIGN, QEZ2, 0) X(ALIGN, QEZ3, 0) X(ALIGN, QEZ4, 0)                \
  X(ALIGN, QEZ5, 0) X(ALIGN, QHZ1, 0) X(ALIGN, QHZ2, 0) X(ALIGN, QHZ3, 0)                \
  X(ALIGN, QHZ4, 0) X(ALIGN, SSZ1, 0) X(ALIGN, SSZ2, 0) X(ALIGN, SSZ3, 0)                \
  X(ALIGN, SSZ4, 0) X(ALIGN, QTZ1, 0) X(ALIGN, MBELT, 0)

typedef struct cmTireMF52Coef {
#define CM_MF52_FIELD(sect, name, def) double name;
  CM_MF52_COEFS(CM_MF52_FIELD)
#undef CM_MF52_FIELD
  int TYRESIDE;               /* cmtTireSide the coefficients were fitted for */
} cmTireMF52Coef;

/* one row of the coefficient table (for readers) */
typedef struct cmTireMF52Key {
  const char* name;           /* .tir key, e.g. "PCX1" */
  cmtMF52Sect sect;
  size_t off;                 /* offsetof(cmTireMF52Coef, name) */
  double def;
} cmTireMF52Key;

/* the table of all coefficients; *n receives the count */
const cmTireMF52Key* cm_tireMF52Keys(int* n);

/* all coefficients to their defaults, TYRESIDE left */
void cm_tireMF52Defaults(cmTireMF52Coef* c);

/* NULL if the set can be evaluated, else why not (a constant string) */
const char* cm_tireMF52Check(const cmTireMF52Coef* c);

/* model options (from the CarMaker tire infofile; defaults by cm_tireMF52CfgDefaults) */
typedef struct cmTireMF52Cfg {
  int side;                   /* cmtTireSide of the mounting position */
  int transient;              /* 1: relaxation EQ 190-197 and gyroscopic couple EQ 198-201 */
  double vMinSlip;            /* |Vcx| floor in the kappa denominator [m/s] */
  double vMinAlpha;           /* |Vcx| floor in the alpha denominator [m/s] */
} cmTireMF52Cfg;

void cm_tireMF52CfgDefaults(cmTireMF52Cfg* cfg);

/* steady-state operating point, already in the coefficients' side convention */
typedef struct cmTireMF52Point {
  double kappa;               /* longitudinal slip [-] */
  double alpha;               /* slip angle [rad] */
  double gamma;               /* camber [rad] */
  double fz;                  /* load [N] */
  double mu;                  /* road friction [-] */
  double vcx;                 /* longitudinal velocity of the contact point, Vcx [m/s] */
  double vr;                  /* rolling speed Re * omega, EQ 106 [m/s] */
} cmTireMF52Point;

/* steady-state forces and torques (EQ 94-189, 202) at a point: fills F, T,
 * fx0, fy0, mz0, slip, alpha; Fz <= 0 gives all zero. No mirroring. */
void cm_tireMF52Steady(const cmTireMF52Coef* c, const cmTireMF52Point* p, cmTireOut* out);

/* effective rolling radius, EQ 97-100 */
double cm_tireMF52Re(const cmTireMF52Coef* c, double fz);

/* a tire instance: coefficients (not owned), options and the relaxation states */
typedef struct cmTireMF52 {
  const cmTireMF52Coef* c;
  cmTireMF52Cfg cfg;
  double u, v;                /* deformations of EQ 190/191 [m] */
} cmTireMF52;

void cm_tireMF52Init(cmTireMF52* t, const cmTireMF52Coef* c, const cmTireMF52Cfg* cfg);

/* one evaluation from the interface inputs; advances the relaxation states by
 * in->dt when cfg.transient is set. Never produces NaN from finite inputs. It is the batch
 * evaluation below with one lane (a lane block built on the stack from t->c each call). */
void cm_tireMF52Eval(cmTireMF52* t, const cmTireIn* in, cmTireOut* out);

/* ---- batches: up to four tires evaluated together, one tire a SIMD lane ----
 * Slip, rolling radius, relaxation, steady state (EQ 94-202) and mirroring run once for all
 * lanes on util/vec4.h (branches as blends); the tires' coefficients and options are copied
 * into a lane block (cmTireMF52Lanes). Lane k gives exactly, bit for bit,
 * what cm_tireMF52Eval(t[k], &in[k], &out[k]) gives: cm_tireMF52Eval is this code with
 * one lane (docs/MODELS.md, tire chapter, "Batches"). */

/* the coefficients an evaluation reads, a lane per tire */
#define CM_MF52_LANE_COEFS(X)                                                             \
  X(UNLOADED_RADIUS) X(LMUX) X(LMUY) X(LGAX) X(PHX1) X(PHX2) X(LHX) X(PCX1) X(LCX)       \
  X(PDX1) X(PDX2) X(PDX3) X(PEX1) X(PEX2) X(PEX3) X(PEX4) X(LEX) X(PKX1) X(PKX2) X(PKX3) \
  X(LKX) X(PVX1) X(PVX2) X(LVX) X(LGAY) X(PHY1) X(PHY2) X(LHY) X(PHY3) X(PCY1) X(LCY)    \
  X(PDY1) X(PDY2) X(PDY3) X(PEY1) X(PEY2) X(PEY3) X(PEY4) X(LEY) X(PKY1) X(PKY2) X(PKY3) \
  X(LKY) X(PVY1) X(PVY2) X(LVY) X(PVY3) X(PVY4) X(LGAZ) X(QHZ1) X(QHZ2) X(QHZ3) X(QHZ4)  \
  X(QBZ1) X(QBZ2) X(QBZ3) X(QBZ4) X(QBZ5) X(QCZ1) X(QDZ1) X(QDZ2) X(LTR) X(QDZ3) X(QDZ4) \
  X(QEZ1) X(QEZ2) X(QEZ3) X(QEZ4) X(QEZ5) X(QBZ10) X(QDZ6) X(QDZ7) X(LRES) X(QDZ8)      \
  X(QDZ9) X(RHX1) X(RBX1) X(RBX2) X(LXAL) X(RCX1) X(REX1) X(REX2) X(RHY1) X(RHY2) X(RBY1) \
  X(RBY2) X(RBY3) X(LYKA) X(RCY1) X(REY1) X(REY2) X(RVY1) X(RVY2) X(RVY3) X(RVY4) X(RVY5) \
  X(RVY6) X(LVYKA) X(SSZ1) X(SSZ2) X(SSZ3) X(SSZ4) X(LS) X(QSX1) X(LVMX) X(QSX2) X(QSX3) \
  X(LMX) X(QSY1) X(QSY2) X(QSY3) X(QSY4) X(LMY) X(PTX3) X(VERTICAL_STIFFNESS) X(FNOMIN)  \
  X(FREFF) X(DREFF) X(BREFF) X(PTX1) X(PTX2) X(PTY1) X(PTY2) X(LSGKP) X(LSGAL) X(LFZO)    \
  X(QTZ1) X(LGYR) X(MBELT)

/* the values derived from the coefficients and the tire's options, a lane per tire */
#define CM_MF52_LANE_DERIVED(X)                                                           \
  X(fz0) X(brc) X(vref) X(vlow) X(vlowT) X(mirror) X(transient) X(vmk) X(vma) X(cx) X(cy) \
  X(r0fz0) X(kyaF) X(kyaD) X(sgaD) X(nPTX3) X(qsxv) X(gyrc) X(rhofz0) X(reOk) X(fz0ok)   \
  X(qsy0)

/* structure of arrays: name[k] is the coefficient of lane k; plain doubles (any allocator's
 * alignment will do) */
typedef struct cmTireMF52Lanes {
#define CM_MF52_LANE_FIELD(name) double name[4];
  CM_MF52_LANE_COEFS(CM_MF52_LANE_FIELD)
#undef CM_MF52_LANE_FIELD
  double fz0[4];              /* LFZO FNOMIN, EQ 94 */
  double brc[4];              /* QBZ9 LKY / LMUY (LMUY 0: 1), the constant part of EQ 147 */
  double vref[4];             /* LONGVL (<= 0: 10 m/s), EQ 188 */
  double vlow[4];             /* VXLOW floored at CM_TIRE_VFLOOR, the rolling-resistance ramp */
  double vlowT[4];            /* VXLOW (<= 0: 1 m/s), the low-speed damping of the relaxation */
  double mirror[4];           /* -1: cfg.side differs from TYRESIDE (mirrored), else 1 */
  double transient[4];        /* a mask: all bits set where cfg.transient, else 0 */
  double vmk[4], vma[4];      /* cfg.vMinSlip, cfg.vMinAlpha floored at CM_TIRE_VFLOOR */
  /* products and quotients of coefficients alone, the same operation on the same operands
   * as in the equations (so the same bits), computed here once instead of every call */
  double cx[4], cy[4];        /* PCX1 LCX (EQ 109), PCY1 LCY (EQ 121) */
  double r0fz0[4];            /* UNLOADED_RADIUS / fz0 (EQ 144, EQ 192) */
  double kyaF[4], kyaD[4];    /* PKY1 fz0, PKY2 fz0 (EQ 130) */
  double sgaD[4];             /* PTY2 fz0 (EQ 193) */
  double nPTX3[4];            /* -PTX3 (EQ 192) */
  double qsxv[4];             /* QSX1 LVMX (EQ 185) */
  double gyrc[4];             /* QTZ1 LGYR MBELT (EQ 198) */
  double rhofz0[4];           /* FNOMIN / VERTICAL_STIFFNESS (EQ 99) */
  /* masks (all bits set or 0): EQ 97-100 apply (stiffness and FNOMIN > 0); fz0 > 0;
   * QSY1 = QSY2 = 0 (EQ 189 instead of 188) */
  double reOk[4], fz0ok[4], qsy0[4];
} cmTireMF52Lanes;

/* coefficient lanes (structure of arrays), prepared once, and the tires of the lanes */
typedef struct cmTireMF52Batch {
  cmTireMF52Lanes L;
  cmTireMF52* t[4];
  int n;
  /* the kernel for this processor (AVX2 clone or baseline), chosen by BatchInit */
  void (*kern)(const cmTireMF52Lanes* L, cmTireMF52* const t[], unsigned active,
               const cmTireIn in[], cmTireOut out[]);
} cmTireMF52Batch;

/* lanes 0..n-1 are tires t[0..n-1] (n <= 4; the tires keep their own cfg and relaxation
 * states u, v; lane k >= n holds tire k mod n). n <= 2 picks the paired kernel (lanes 2, 3
 * repeat 0, 1; each elementary function called once for two arguments, the same bits).
 * Call after the tires are initialised and again whenever a tire's coefficients or cfg
 * change. */
void cm_tireMF52BatchInit(cmTireMF52Batch* b, cmTireMF52* const t[], int n);

/* evaluates lane k for every bit k set in active (active < 1u << n): exactly what
 * cm_tireMF52Eval(t[k], &in[k], &out[k]) gives, bit for bit (out[k] of inactive lanes
 * untouched, their relaxation states untouched) */
void cm_tireMF52BatchEval(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                          cmTireOut out[]);

/* for tests and benchmarks: the same with the kernel's instruction set chosen, isa 0 as
 * cm_tireMF52BatchEval (AVX2 where the processor has it), 1 the baseline (SSE2 on x86-64),
 * 2 AVX2 (the baseline where there is no AVX2 clone or processor support), 3 the baseline
 * kernel with the range check of sin, cos, tan, exp at each call (the others test the lanes
 * out of range once and evaluate again with this one where there was any);
 * cm_tireMF52HaveAvx2() says whether isa 2 runs the AVX2 clone. A batch of at most two
 * tires runs the paired kernel (each elementary function called once for two, the same
 * bits); isa | CM_MF52_ISA_FOUR runs the four-lane kernel instead (tests) */
#define CM_MF52_ISA_FOUR 4
void cm_tireMF52BatchEvalIsa(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                             cmTireOut out[], int isa);
int cm_tireMF52HaveAvx2(void);

#endif
