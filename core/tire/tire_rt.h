/* tire_rt.h - RT-Tire, spec 10.3: a tire model evaluated from characteristic tables.
 *
 * The real product keeps the RT-Tire characteristics in an unpublished binary
 * (BinFName). cmsim stores them as readable tables (what tireutil import writes):
 *   LongFrc.Data   rows "Fz kappa Fx"   [N - N]
 *   SideFrc.Data   rows "Fz alpha Fy"   [N rad N]
 *   AlignTrq.Data  rows "Fz alpha Mz"   [N rad Nm]
 * blocks of equal Fz (cmuMapSec). Same interface as MF 5.2 (tire/tire.h), same
 * slip definitions (EQ 101-106), low-speed floors, side mirroring and first-order
 * relaxation. The combined-slip rule and every reading of the spec are in
 * docs/MODELS.md. Evaluation never allocates. */
#ifndef CMSIM_TIRE_RT_H
#define CMSIM_TIRE_RT_H

#include "tire/tire.h"
#include "util/table.h"

/* RollResist.Kind, spec 10.3.1 */
typedef enum cmtTireRTRoll {
  CM_RT_ROLL_NONE = 0,
  CM_RT_ROLL_TRQLOAD,         /* My = -Factor * Fz * R           */
  CM_RT_ROLL_TRQVELOCITY,     /* My = -Factor * |vx|             */
  CM_RT_ROLL_FLOAD,           /* Fx = -Factor * Fz               */
  CM_RT_ROLL_FVELOCITY        /* Fx = -Factor * |vx|             */
} cmtTireRTRoll;

typedef struct cmTireRTPar {
  int side;                   /* cmtTireSide the tables were measured for (Side) */
  double muRoad;              /* friction during the measurement (> 0) */
  double kinRollRadius;       /* KinRollRadius: the effective rolling radius [m] (> 0) */
  double nomRadius, nomWidth, rimRadius, aspectRatio, fLoadMax; /* visualisation only */
  double radialStiffness;     /* Radial.Stiffness [N/m] (for the vehicle's load model) */
  double radialDamping;       /* Radial.Damping [N/(m/s)] */
  double lenLong, lenSide, lenAlign; /* LongFrc/SideFrc/AlignTrq.Length [m]; 0 = no lag */
  double ssCLong, ssCSide;    /* StandStill.cLong/cSide: read, not used (see docs) */
  double sclLong, sclSide, sclAlign; /* LongFrc/SideFrc/AlignTrq.Stiffness [-] */
  double inclin2Alpha;        /* InclinAngle2Alpha [-] */
  int rollKind;               /* cmtTireRTRoll */
  double rollFactor;          /* RollResist.Factor */
  int hasFx, hasFy, hasMz;    /* which tables exist; a missing one gives 0 */
  cmuMapSec fx, fy, mz;       /* owned, freed by cm_tireRTFree */
} cmTireRTPar;

/* every constant to its default (muRoad 1, scale factors 1, the rest 0), no tables */
void cm_tireRTDefaults(cmTireRTPar* p);
void cm_tireRTFree(cmTireRTPar* p);
/* NULL if the set can be evaluated, else why not (a constant string) */
const char* cm_tireRTCheck(const cmTireRTPar* p);

/* model options; vMinSlip/vMinAlpha are the |Vcx| floors of EQ 102/104 */
typedef struct cmTireRTCfg {
  int side;                   /* cmtTireSide of the mounting position */
  int transient;              /* 1: first-order relaxation with the *.Length values */
  double vMinSlip, vMinAlpha; /* [m/s] */
} cmTireRTCfg;

void cm_tireRTCfgDefaults(cmTireRTCfg* cfg);

/* pure-slip table values at load fz (Fz outside the table range: proportional
 * to Fz from the nearest section, so Fz = 0 gives 0). No mu, no scaling. */
double cm_tireRTFx0(const cmTireRTPar* p, double fz, double kappa);
double cm_tireRTFy0(const cmTireRTPar* p, double fz, double alpha);
double cm_tireRTMz0(const cmTireRTPar* p, double fz, double alpha);

/* steady-state forces at (kappa, alpha) in the tables' side convention:
 * fills F, T[2], fx0, fy0, mz0, slip, alpha (combined slip and mu applied,
 * no rolling resistance) */
void cm_tireRTSteady(const cmTireRTPar* p, double kappa, double alpha, double fz, double mu,
                     cmTireOut* out);

/* a tire instance: parameters (not owned), options, relaxation states */
typedef struct cmTireRT {
  const cmTireRTPar* p;
  cmTireRTCfg cfg;
  double u, v, w;             /* long./lateral deformation, lateral state of Mz [m] */
  int hint[3][2];             /* table lookup hints (speed only) */
} cmTireRT;

void cm_tireRTInit(cmTireRT* t, const cmTireRTPar* p, const cmTireRTCfg* cfg);

/* one evaluation from the interface inputs; advances the relaxation states by
 * in->dt when cfg.transient is set. Finite inputs give finite outputs. */
void cm_tireRTEval(cmTireRT* t, const cmTireIn* in, cmTireOut* out);

#endif
