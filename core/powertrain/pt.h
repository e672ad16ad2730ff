/* pt.h - the powertrain (spec chapter 8): engine, clutch, gearbox, driveline, wheel spin.
 *
 * The powertrain owns the rotation of the four wheels (spec 8.1.3: "four wheels and the
 * engine potentially rotating with different speeds"). The car hands in, per wheel, the tire
 * torque about the axle, the brake torque magnitude and the spin inertia, plus the driver's
 * gas, clutch and gear; the powertrain returns wheel speeds and angles, drive torques and the
 * PT.* quantities of 12.3. Interface of 8.7, Fig. 8.20.
 *
 * Kinds: GenFront, GenRear, Gen4WD and Gen2p2Front / Gen2p2Rear (8.2) with the engine "Mapping" (DragFullLoad or
 * linear2D, 8.3.1) and an optional idle speed controller, the clutch "Manual" (three-plate
 * model, EQ 37-46) or "Converter" (EQ 47-48), the gearbox "Manual" (8.5.1, EQ 50, nFit ramp)
 * or "Automatic" (shift speeds over gas), differentials (8.2.3: front/rear with ratio, a centre one with
 * TrqRatio_front) and their couplings Visco / TrqSensing / Locked (8.2.4, EQ 31-35) at the
 * mountings of Fig. 8.6 (pt_coupling.c).
 *
 * Degrees of freedom: engine + clutch input (omE); clutch output + gearbox input (omC, a
 * free DOF only in neutral, else omC = iG x the gearbox output speed); the four wheels. Every
 * other shaft (differential cages, inputs, outputs, centre differential) turns with a fixed
 * linear combination of these (massless spider and planet gears), so it only adds inertia
 * J v v^T to the mass matrix; couplings act along the relative speed of their two shafts.
 * Integration: one linearly implicit (backward) Euler step of the whole system per call;
 * the clutch spring-damper and an optional tire slope dTauTire are implicit, brakes and the
 * engine's ignition-off drag are Coulomb friction solved by an active set (a wheel can be held
 * at rest), the clutch torque limits by saturation. Stable at 1 ms for any clutch stiffness;
 * no allocation in cm_ptStep. The kinematics, mass matrix and factorizations of the system
 * are kept between calls while their inputs stay (cmPtCache; same results bit for bit).
 * docs/MODELS.md has the equations and readings.
 *
 * Sign conventions: speeds positive rolling forward; tauTire is the torque of the tire force
 * about the wheel axis (negative when the road resists forward rolling, as vhcl_eom's
 * tauSpin); TrqDrive is the torque of the driveline on the wheel. */
#ifndef CMSIM_PT_H
#define CMSIM_PT_H

#include <stddef.h>

#include "dict.h"
#include "util/table.h"

#define CM_PT_MAXGEAR 16
#define CM_PT_MAXSHIFTGAS 8   /* gas values of a gear's shift speeds */

typedef enum cmtPtKind {
  CM_PT_GENFRONT = 0, CM_PT_GENREAR, CM_PT_GEN4WD, CM_PT_GEN2P2FRONT, CM_PT_GEN2P2REAR
} cmtPtKind;
/* couplings of 8.2.4 (DVA_Locked is not modelled) */
typedef enum cmtPtCplKind {
  CM_PT_CPL_NONE = 0, CM_PT_CPL_VISCO, CM_PT_CPL_TRQSENS, CM_PT_CPL_LOCKED
} cmtPtCplKind;
/* mountings of Fig. 8.6: axle differential left2right / in2left / in2right, centre
 * front2rear / in2front / in2rear ("in" read as the differential cage) */
typedef enum cmtPtMount { CM_PT_MNT_A2B = 0, CM_PT_MNT_IN2A, CM_PT_MNT_IN2B } cmtPtMount;
typedef enum cmtPtEtKind { CM_PT_ET_DRAGFULL = 0, CM_PT_ET_LINEAR2D, CM_PT_ET_LINEAR } cmtPtEtKind;

/* engine torque, 8.3.1-8.3.2; speeds in the tables in rpm, everything else SI */
typedef struct cmPtEngine {
  int kind;                   /* cmtPtEtKind */
  cmuLut1 drag, full;         /* DragFullLoad: torque [Nm] over speed [rpm], held outside */
  double ampDrag, ampFull;    /* DragPower.Amplify, FullLoadPower.Amplify */
  double exponent;            /* gas exponent (1 = linear) */
  cmuMapSec map;              /* linear2D: torque over (rpm, gas) */
  double ampMap;              /* Mapping.Amplify */
  double powerRatio;          /* Linear (8.3.2): full-gas torque [Nm], T = PowerRatio gas */
  double rangeMin, rangeMax;  /* Linear: SpeedRange [rad/s] (0 0: none) */
  double I;                   /* Engine.I [kg m^2] */
  double nIdle;               /* informational idle speed [rpm] (0: from the drag line) */
  double rotvOff;             /* stall speed [rad/s]: the engine stops below it (0: never) */
  double starterTrq;          /* starter torque [Nm] */
  double starterOff;          /* starter switch-off speed [rad/s] */
  double trqKl15Off;          /* drag with ignition off [Nm] (negative; Coulomb-like) */
  /* idle speed controller (corpus PowerTrain.ECU.ISCtrl.*): gas >= p e + i int e dt,
   * e = idle speed - speed [rad/s], limited to 0..loadMax, off above rotvOff */
  int iscOn;                  /* ISCtrl.Active */
  double iscP, iscI;          /* [1/(rad/s)], [1/rad] */
  double iscLoadMax;          /* [0..1] */
  double iscRotvOff;          /* [rad/s] */
} cmPtEngine;

typedef enum cmtPtClKind { CM_PT_CL_MANUAL = 0, CM_PT_CL_CONVERTER } cmtPtClKind;
typedef enum cmtPtGbKind { CM_PT_GB_MANUAL = 0, CM_PT_GB_AUTO } cmtPtGbKind;

/* clutch: Manual (EQ 37-46; SI units, the file's deg based units converted by the reader) or
 * Converter (EQ 47-48: T_in = Adjust k_E(s) w_in^2, T_out = mue(s) T_in, s = w_out / w_in) */
typedef struct cmPtClutch {
  int kind;                   /* cmtPtClKind */
  cmuLut1 kE, mue;            /* Converter: k_E [Nm s^2] and mue over s */
  double adjust;              /* Converter: Adjust */
  double Iin, Iout;           /* [kg m^2] */
  double conPos, disPos;      /* ConnectPos, DisconnectPos [0..1] */
  double trqFric, trqKd;      /* Trq_max_fric, Trq_max_kd [Nm] */
  double dFric;               /* d_fric [Nm s/rad] */
  double kFP;                 /* k_FP [Nm/rad] */
  double dFP;                 /* d_FP [Nm s/rad] */
} cmPtClutch;

/* gearbox: Manual (8.5.1) or Automatic (the gear chosen by the shift speeds, see MODELS.md) */
typedef struct cmPtGearBox {
  int kind;                   /* cmtPtGbKind */
  /* Automatic: per forward gear the down / up shift speeds [rad/s] of the reference shaft
   * (gearbox input, or output if refOut) at nGas[k] gas values (increasing; linear in
   * between, held outside) */
  int nGas[CM_PT_MAXGEAR];
  double gas[CM_PT_MAXGEAR][CM_PT_MAXSHIFTGAS];
  double nDn[CM_PT_MAXGEAR][CM_PT_MAXSHIFTGAS], nUp[CM_PT_MAXGEAR][CM_PT_MAXSHIFTGAS];
  int refOut;
  double delay;               /* minimum time between two shifts [s] */
  double Iin, Iout;           /* [kg m^2] */
  double iFwd[CM_PT_MAXGEAR]; /* forward ratios, gear 1.. */
  double iBwd[CM_PT_MAXGEAR]; /* backward ratios (stored negative), gear -1.. */
  int nFwd, nBwd;
  int nFit;                   /* synchronisation steps (ratio ramps over nFit calls) */
} cmPtGearBox;

/* a coupling of a differential, 8.2.4; side A = left / front, side B = right / rear */
typedef struct cmPtCpl {
  int kind;                   /* cmtPtCplKind */
  int mount;                  /* cmtPtMount */
  cmuLut1 trq;                /* Visco: Trq_drotv, torque [Nm] over speed difference [rad/s];
                                 a table starting at >= 0 is mirrored (odd) */
  double amp;                 /* Visco: Trq_Amplify */
  double tbDriven, tbDragged; /* TrqSensing: torque bias ratios (>= 1), EQ 32 */
  double k;                   /* Cpl.k (read; stick is solved exactly, see MODELS.md) */
} cmPtCpl;

/* differential, 8.2.3: front / rear (i input to cage, Iout each output) or the centre one of
 * Gen4WD (i = i_in2cent, IoutF / IoutR its outputs, ratioF = TrqRatio_front) */
typedef struct cmPtDiff {
  double i;                   /* input shaft to cage */
  double Iin, Iout, Icage;    /* input, each output shaft, cage [kg m^2] */
  double IoutF, IoutR;        /* centre only: front / rear output shaft [kg m^2] */
  double ratioF;              /* centre only: TrqRatio_front (0..1, both excluded) */
  double rotvOpen;            /* HangOn of Gen2p2Front: disconnect above [rad/s] when dragged */
  cmPtCpl cpl;
} cmPtDiff;

/* the differentials, and the hang-on unit of Gen2p2* (i gearbox to coupling input, I_in,
 * I_out, its coupling between that input and the hang-on axle's differential input) */
enum { CM_PT_FDIFF = 0, CM_PT_RDIFF = 1, CM_PT_CDIFF = 2, CM_PT_HANGON = 3, CM_PT_NDIFF = 4 };

typedef struct cmPtPrm {
  int kind;                   /* cmtPtKind */
  cmPtEngine eng;
  cmPtClutch cl;
  cmPtGearBox gb;
  cmPtDiff diff[CM_PT_NDIFF]; /* CM_PT_FDIFF .. CM_PT_HANGON; only those of the kind */
  double Idl;                 /* DriveLine.I_in [kg m^2] */
} cmPtPrm;

/* the car's inputs for one step */
typedef struct cmPtIn {
  double tauTire[4];          /* tire torque about the axle [Nm] (FL FR RL RR) */
  double dTauTire[4];         /* optional d tauTire / d omega [Nm s/rad] (<= 0); 0 = explicit */
  double Tbrake[4];           /* brake torque magnitude [Nm], against the rotation */
  double Iwheel[4];           /* wheel spin inertia [kg m^2] (> 0) */
  double gas;                 /* DM.Gas [0..1] */
  double clutch;              /* DM.Clutch [0..1], 1 = pedal pressed = open */
  int gear;                   /* DM.GearNo: 0 neutral, 1.. forward, -1.. backward */
  int ignition;               /* DM.Ignition (Kl15) */
  int starter;                /* DM.StarterCtrl (Kl50) */
  double dt;                  /* step [s] */
} cmPtIn;

/* outputs: the PT.* quantities (12.3) and what the car needs */
typedef struct cmPtOut {
  double rotv[4], rot[4];     /* PT.W<pos>.rotv [rad/s], .rot [rad] (rot in [0, 2 pi)) */
  double trqDrive[4];         /* PT.W<pos>.TrqDrive [Nm] */
  double trqB2W[4];           /* PT.W<pos>.Trq_B2W [Nm] (signed, the applied brake torque) */
  /* the doubles registered for every powertrain side by side from rotv on (no other field
   * between them): the run's NaN check reads them as one run (sim.c) */
  double engRotv, engRot, engTrq; /* PT.Engine.rotv / rot / Trq */
  double clRotvIn, clRotvOut, clRotIn, clRotOut;
  double clTrqE2C, clTrqC2GB; /* PT.Clutch.Trq_E2C, Trq_C2GB [Nm] */
  double gbRotvIn, gbRotvOut, gbRotIn, gbRotOut;
  double gbTrqC2GB, gbTrqGB2DL, gbI; /* PT.GearBox.Trq_C2GB, Trq_GB2DL, i */
  double gbTrqExt;            /* PT.GearBox.Trq_ext2GBout: 0 (no external torques yet) */
  double engGas;              /* gas the engine gets: DM.Gas or the idle controller's */
  int engOn, engStarter;      /* PT.Engine.on, PT.Engine.Starter */
  int clStick;                /* Manual: the spring part of EQ 46 holds (below its limit, or at
                                 it without sliding): the clutch sticks */
  int gbGearNo;               /* PT.GearBox.GearNo */
  double diffRotvIn[3], diffTrqIn[3]; /* PT.Gen.DL.<F|R|C>Diff.rotv_in, Trq_ext2in */
  double cplTrq2B[CM_PT_NDIFF]; /* PT.Gen.DL.<F|R|C>Diff|HangOn.Trq_Cpl2B: coupling torque on side B */
  double hangOnDrotv;         /* PT.Gen.DL.HangOn.drotv_Diff2o: hang-on minus diff input speed */
} cmPtOut;

/* --- the step's caches (pt_generic.c) -------------------------------------------------- */

#define CM_PT_NF 6                          /* coordinates: E, [C in neutral], wheels */
#define CM_PT_NA (CM_PT_NF + CM_PT_NDIFF)   /* plus one multiplier per sticking coupling */
#define CM_PT_NFAC 4                        /* factorizations kept (active sets of a step) */

/* the kinematics of one configuration (gear ratio, neutral): every shaft's speed as a
 * vector over the coordinates y */
typedef struct cmPtKin {
  int n, w0;                  /* coordinates, index of wheel FL */
  double w[4][CM_PT_NF];      /* wheels = diff outputs */
  double cage[2][CM_PT_NF];   /* front / rear axle differential cage */
  double in[2][CM_PT_NF];     /* front / rear axle differential input shaft */
  double cc[CM_PT_NF];        /* centre differential cage (Gen4WD) */
  double hin[CM_PT_NF], hout[CM_PT_NF]; /* hang-on coupling input (gearbox side), output */
  double gb[CM_PT_NF];        /* gearbox output */
  double c[CM_PT_NF];         /* clutch output = gearbox input */
  double g[CM_PT_NF];         /* clutch slip direction: omE - omC */
} cmPtKin;

/* a vector over the coordinates by its non-zero entries (in increasing index order) */
typedef struct cmPtSpv {
  int nz;
  int idx[CM_PT_NF];
  double v[CM_PT_NF];
} cmPtSpv;

/* one Gauss elimination with partial pivoting of the step's system for one active set,
 * kept for the right-hand sides of later steps as what it does to a right-hand side, in
 * order: the row swaps, the non-zero multipliers, then the back substitution with the
 * non-zero upper entries and the diagonal (at most NA swaps + 2 x 45 entries + NA) */
typedef struct cmPtFac {
  int used;
  unsigned key;               /* the active set (held rows, clutch parts, sticking couplings) */
  int N, singular;
  int piv[CM_PT_NA];
  /* the solve as operations on the right-hand side b: opB >= 0: b[opA] -= opM b[opB];
   * -1: b[opA] /= opM; <= -2: swap b[opA] and b[-2 - opB] */
  int nop;
  int opA[CM_PT_NA * (CM_PT_NA + 1)], opB[CM_PT_NA * (CM_PT_NA + 1)];
  double opM[CM_PT_NA * (CM_PT_NA + 1)];
  /* the list's two phases: ops 0 .. nel-1 eliminate (nswap of them swaps), then per row r
   * from N-1 down the subtractions up to divAt[r] and the division at divAt[r] */
  int nel, nswap;
  int divAt[CM_PT_NA];
} cmPtFac;

/* what the step's linear system depends on besides the speeds, built when it changes (a
 * shift, neutral, other wheel inertias, step size or tire slopes, another active set) and
 * reused otherwise; the parameters p must not change after cm_ptInit */
typedef struct cmPtCache {
  int off;                    /* 1: rebuild everything every step (tests compare both ways) */
  int kinOk;                  /* K and M are built for the key below */
  double iG, Iw[4];
  int neutral;
  cmPtKin K;
  double gcpl[CM_PT_NDIFF][CM_PT_NF];    /* relative speed direction of each coupling */
  /* the same vectors by their non-zero entries */
  cmPtSpv sCage[2], sIn[2], sCc, sHin, sHout, sGb, sC, sG, sCpl[CM_PT_NDIFF];
  int hasW[4];                /* the wheel is an output of a differential of the kind */
  double IoutW[4];            /* then its output shaft inertia */
  int ncpl, cplD[CM_PT_NDIFF];  /* the differentials of the kind with a coupling */
  int gbAxle;                 /* the axle whose input shaft is the gearbox output (-1: Gen4WD) */
  double M[CM_PT_NF][CM_PT_NF];          /* mass matrix */
  /* its non-zero entries: row i has nzj/nzv[nzOff[i] .. nzOff[i+1]) */
  int nnz, nzOff[CM_PT_NF + 1], nzj[CM_PT_NF * CM_PT_NF];
  double nzv[CM_PT_NF * CM_PT_NF];
  int a0Ok;                   /* A0 (and the factorizations) built for K, M and the key below */
  double dt, dtau[4];
  int mdtOk;                  /* Mdt = M / mdtDt (for the converter's A0 of each step) */
  double mdtDt, Mdt[CM_PT_NF][CM_PT_NF];
  unsigned cplOn;             /* the couplings in the step (bit d) */
  double vS[CM_PT_NDIFF];     /* Visco slopes */
  double A0[CM_PT_NF][CM_PT_NF];         /* M / dt - dtau on the wheel diagonal + Visco */
  int nextFac, lastFac;
  cmPtFac fac[CM_PT_NFAC];
  int hint[2];                /* engine drag / full load table segments */
  int cvHint[2];              /* converter k_E / mue table segments */
  int cplHint[CM_PT_NDIFF];   /* Visco Trq_drotv table segments */
  int lamOk;                  /* lam is the clutch weighting (EQ 38-39) of pedal lamPedal */
  double lamPedal, lam;
} cmPtCache;

typedef struct cmPt {
  cmPtPrm p;
  /* state */
  double omE, rotE;           /* engine + clutch input */
  double omC, rotC;           /* clutch output + gearbox input */
  double phi;                 /* clutch spring deflection friction plate -> output [rad] */
  double om[4], rot[4];       /* wheels */
  double rotGbOut;            /* gearbox output angle [rad] */
  int on;                     /* engine running */
  int gear;                   /* gear in force */
  double iG;                  /* gearbox ratio in force (ramps during a shift) */
  double iFrom, iTo;          /* shift ramp */
  double omIdle;              /* idle speed: nIdle, else the drag zero crossing [rad/s] */
  double iscInt;              /* idle speed controller integral part [gas] */
  double tShift;              /* automatic gearbox: time since the last shift [s] */
  int shiftLeft;              /* ramp calls left */
  int cplMode[CM_PT_NDIFF];   /* coupling stick (0) / slip (+-1) of the last step */
  double tCage[CM_PT_NDIFF];  /* torque into each differential cage, last step [Nm] */
  cmPtOut o;
  cmPtCache cache;
} cmPt;

/* --- components (pt_engine.c, pt_clutch.c, pt_gearbox.c) ------------------------------ */

/* engine torque [Nm] from the map at speed om [rad/s] and gas [0..1] (running engine) */
double cm_ptEngineMap(const cmPtEngine* e, double om, double gas);
/* the same with the caller's table segment hints (int[2], drag and full load line; the
 * result does not depend on them) */
double cm_ptEngineMapHint(const cmPtEngine* e, double om, double gas, int hint[2]);
/* the idle speed [rad/s] of Fig. 8.12: the highest speed where the drag line crosses zero
 * from positive to negative; 0 if it never does */
double cm_ptEngineIdle(const cmPtEngine* e);
/* the stall speed of Fig. 8.12: the lower zero crossing (negative to positive); 0 if none */
double cm_ptEngineStallDefault(const cmPtEngine* e);
void cm_ptEngineFree(cmPtEngine* e);

/* clutch weighting lambda of EQ 38-39 for the pedal (0 = closed .. 1 = open) */
double cm_ptClutchLambda(const cmPtClutch* c, double pedal);

/* converter torques (EQ 47-48): pump torque T_in taken from the engine, turbine torque
 * *tout given to the gearbox input, at speeds win, wout */
double cm_ptConverter(const cmPtClutch* c, double win, double wout, double* tout);
/* the same with the caller's table segment hints (int[2]: k_E, mue; same result) */
double cm_ptConverterHint(const cmPtClutch* c, double win, double wout, double* tout, int hint[2]);
void cm_ptClutchFree(cmPtClutch* c);
/* automatic gearbox: the gear for the selector sel (> 0 drive, 0 neutral, < 0 reverse),
 * the gear in force cur, the reference speed ref [rad/s], gas, and whether a shift is
 * allowed now (the delay since the last one is over) */
int cm_ptGearAuto(const cmPtGearBox* g, int sel, int cur, double ref, double gas, int mayShift);

/* ratio of a gear (0 for neutral or a gear the box does not have) */
double cm_ptGearRatio(const cmPtGearBox* g, int gear);
/* 1 if the box has the gear (0 always) */
int cm_ptGearValid(const cmPtGearBox* g, int gear);

/* couplings (pt_coupling.c): the kind of a name ("Visco", ...; -1 unknown), the mounting
 * of a name for an axle (centre = 0) or the centre differential (centre = 1; -1 unknown) */
int cm_ptCplKindOf(const char* name);
int cm_ptCplMountOf(const char* name, int centre);
/* Visco torque amp f(dw) and its slope d/d dw (>= 0) */
double cm_ptCplVisco(const cmPtCpl* c, double dw, double* slope);
/* the same with the caller's table segment hint (may be NULL; same result) */
double cm_ptCplViscoHint(const cmPtCpl* c, double dw, double* slope, int* hint);
/* TrqSensing locking ratio of EQ 35 for a cage torque of that sign: (TB - 1) / (TB + 1) */
double cm_ptCplLockRatio(const cmPtCpl* c, double tcage);
void cm_ptCplFree(cmPtCpl* c);

/* --- the powertrain (pt_generic.c) --------------------------------------------------- */

/* check parameters: 0, or -1 with a reason */
int cm_ptCheck(const cmPtPrm* p, char* err, size_t nerr);
/* take over p (tables are owned by pt from now on) and set the state: engine running at
 * its idle speed (nIdle, else the drag zero crossing), neutral, wheels at rest */
void cm_ptInit(cmPt* pt, const cmPtPrm* p);
void cm_ptFree(cmPt* pt);
/* start rolling: wheels at om [rad/s] each, gearbox in gear with the clutch closed and the
 * engine following (gear 0: engine keeps its speed) */
void cm_ptSetRolling(cmPt* pt, const double om[4], int gear);
/* the engine off at the start (no automatic start): not running; at rest it stands */
void cm_ptSetOff(cmPt* pt);
/* one step of in->dt; 0, or -1 if the inputs are not usable (message in err) */
int cm_ptStep(cmPt* pt, const cmPtIn* in, char* err, size_t nerr);
/* the step's linear solver on its own (for tests): A (n x n, n <= CM_PT_NA, rows of
 * CM_PT_NA) x = b by Gauss elimination with partial pivoting, factorized and solved as the
 * step does (b becomes x); 0, or -1 if A is singular */
int cm_ptSolveDense(int n, const double A[][CM_PT_NA], double b[CM_PT_NA]);
/* register the PT.* quantities of pt->o in d; 0 or -1 (message in err) */
int cm_ptRegister(cmPt* pt, cmDict* d, char* err, size_t nerr);

#endif
