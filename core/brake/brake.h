/* brake.h - brake systems, spec chapter 9: the interface tBrakeIF (9.2), the
 * general parameters (9.3: Torque.Amplify, parking brake), the simple model
 * PresDistrib (9.5, EQ 52-54) and the hydraulic model HydESP (9.6).
 *
 * Every model fills pMC, pWB[4] and Trq_WB[4] (torque of the service brake,
 * before Amplify). cm_brakeCalc then applies what is common to all kinds:
 *   Trq_WB[i] *= Amplify[i]                (9.3 "multiplies the specific torque")
 *   Trq_PB[i]  = Park * Park.Trq_max[i]    (9.3 parking brake, outside the model)
 *   Trq_tot[i] = Trq_WB[i] + Trq_PB[i] + Trq_ext[i]   (9.4 "trq+trq_park+trq_ext")
 * Trq_ext is an input the caller may set (0 otherwise). Wheel order FL FR RL RR.
 *
 * Units inside HydESP are the spec's: p [bar], V [cm3], Q [cm3/s], areas [cm2]. */
#ifndef CMSIM_BRAKE_H
#define CMSIM_BRAKE_H

#include <stddef.h>

#include "dict.h"
#include "util/table.h"

/* spec 9.2 Listing 9.1: all its fields, with its names and types, but not in its order:
 * the doubles registered as Brake.* side by side (inputs, outputs, then the valves, whose
 * last four are not quantities), so the run's NaN check reads them as one run (sim.c).
 * No code outside cmsim sees this struct (no brake plug-ins), so the order is free. */
typedef struct tBrakeIF {
  /* input quantities */
  double Pedal;               /* brake pedal actuation [0..1] */
  double Park;                /* park brake actuation [0..1] */
  double pMC_in;              /* optional input: master cylinder pressure [bar] */
  double BooSignal;           /* booster input signal [0..1] */
  double T_env;               /* temperature of the environment [K] */
  /* output quantities */
  double pMC;                 /* pressure actuation unit (master cylinder) [bar] */
  double pWB[4];              /* pressures wheel brakes FL/FR/RL/RR [bar] */
  double Trq_WB[4];           /* wheel brake torques [Nm] */
  double Trq_PB[4];           /* parking brake torques [Nm] */
  double Trq_ext[4];          /* external (or additional) brake torques [Nm] (input) */
  double Trq_tot[4];          /* total brake torques (used for wheel rotation) [Nm] */
  double PuRetVolt;           /* induced voltage of the hydraulic pump [V] */
  double PedFrc;              /* force on the brake pedal [N] */
  double PedTravel;           /* travel of the brake pedal [mm] */
  double PistTravel;          /* travel of the master cylinder [mm] */
  double DiaphTravel;         /* travel of the booster diaphragm [mm] */
  /* input */
  double V[16];               /* relative valve signals [0..1]
                               * 0-3: inlet FL/FR/RL/RR, opened if 0
                               * 4-7: outlet FL/FR/RL/RR, closed if 0
                               * 8: pilot valve circuit 0, opened if 0
                               * 9: pilot valve circuit 1, opened if 0
                               * 10: suction valve circuit 0, closed if 0
                               * 11: suction valve circuit 1, closed if 0 */
  int Use_pMCInput;           /* input: use pressure input instead of force */
  int PumpIsOn;               /* input: hydraulic pump */
  int Rel_SW;                 /* output: booster release switch */
  /* optional input/output quantities */
  double OptDblIO[8];         /* HydESP: [0] := pump pwm control */
  long OptLngIO[4];
  void* OptPtrIO;
} tBrakeIF;
typedef tBrakeIF cmBrakeIF;

typedef enum cmtBrakeKind {
  CMB_PRESDISTRIB = 0,
  CMB_HYDESP = 1
} cmtBrakeKind;

/* the registry of brake kinds (name as written in Brake.Kind / Brake.System.Kind) */
typedef struct cmBrakeKindInfo {
  const char* name;
  cmtBrakeKind kind;
} cmBrakeKindInfo;
extern const cmBrakeKindInfo cm_brakeKinds[];
extern const int cm_brakeNKinds;
/* -1 if unknown */
int cm_brakeKindFind(const char* name);
/* "PresDistrib, HydESP" */
void cm_brakeKindList(char* out, size_t n);

/* --- PresDistrib (9.5) ------------------------------------------------------------ */

typedef enum cmtPMCBase {
  CMB_PEDALPOS = 0,           /* EQ 53: pMC = PedalPos2pMC * x_ped (also "PedalAct") */
  CMB_PEDALFORCE = 1          /* EQ 52: pMC = PedalForce2pMC * F_ped */
} cmtPMCBase;

typedef struct cmBrakePDPar {
  cmtPMCBase base;
  double pos2pMC;             /* [bar] per pedal actuation 1 */
  double frc2pMC;             /* [bar/N] */
  double pedal2Frc;           /* F_ped = Pedal * pedal2Frc [N] (EQ 56 form; default 300) */
  double pWB2Trq[4];          /* EQ 54 [Nm/bar] */
  double tResp;               /* dead time from pMC to the wheel pressures [s] (0: none) */
  double tBuildUp;            /* first-order time constant of the build-up [s] (0: none) */
} cmBrakePDPar;

#define CMB_PD_HIST 4096      /* dead-time history (samples) */

typedef struct cmBrakePD {
  cmBrakePDPar p;
  double t;                   /* model time [s] */
  double pLag;                /* wheel pressure after delay and lag [bar] */
  int nh, ih;                 /* dead-time ring: count, next write index */
  double ht[CMB_PD_HIST], hp[CMB_PD_HIST];
} cmBrakePD;

void cm_brakePDParDefaults(cmBrakePDPar* p);
int cm_brakePDInit(cmBrakePD* b, const cmBrakePDPar* p, char* msg, size_t nmsg);
/* pMC, pWB, Trq_WB, PedFrc from Pedal (or pMC_in) over dt */
int cm_brakePDEval(cmBrakePD* b, tBrakeIF* bif, double dt);

/* --- HydESP (9.6) ----------------------------------------------------------------- */

typedef enum cmtBooType {
  CMB_BOO_NONE = 0,
  CMB_BOO_MECHANICAL,
  CMB_BOO_TARGETPRESSURE,
  CMB_BOO_PRESSUREGRADIENT
} cmtBooType;

/* the solenoid valves with a drive signal, index of cmBrakeHydPar.vdyn and
 * cmBrakeHyd.vpos (per axle for inlet/outlet, shared by both circuits for PV/SV) */
enum { CMB_VD_INLET_F = 0, CMB_VD_INLET_R, CMB_VD_OUTLET_F, CMB_VD_OUTLET_R, CMB_VD_PV,
       CMB_VD_SV, CMB_VD_N };

/* valve dynamics (9.6.13 <valve>.deltaT.mapping: dp [bar] -> opening time, closing
 * time [s] for full travel); n == 0: the valve follows its signal at once. Owned */
typedef struct cmBrakeValveDyn {
  cmuLut1 tOpen, tClose;
  /* 9.6.13 <valve>.transfer.mapping: the target opening from the signal (Standard,
   * kind 1) or from the valve's dp [bar] and the signal (PressureSignal, kind 2, a
   * sectioned map over dp); kind 0: the digital relation of tBrakeIF.V. Owned */
  int trKind;
  cmuLut1 trStd;
  cmuMapSec trPS;
} cmBrakeValveDyn;

/* one valve with its pipe, EQ 81: dp = (Q/(alpha qOri))^2 + Q/qPipe */
typedef struct cmBrakeOri {
  double qOri;                /* [cm3/(s sqrt(bar))] */
  double qPipe;               /* [cm3/(s bar)] default 1e6 */
} cmBrakeOri;

typedef struct cmBrakeHydPar {
  int circuitII;              /* 0: X (diagonal), 1: II (front/rear) */
  double pedalRatio;          /* Pedal.ratio, EQ 55 (default 1) */
  double pedal2Frc;           /* Brake.Pedal2PedalFrc, EQ 56 (default 300 N) */
  cmtBooType booType;
  double booAmpli, booRunOut; /* EQ 57 ratio, run-out pressure [bar] */
  double booDelay, boo63, booSign2p, booRelF; /* TargetPressure */
  double booPMax;             /* PressureGradient: Boo.pMax [bar] */
  cmuLut1 booGrad;            /* PressureGradient: signal -> dp/dt [bar/s]. Owned */
  double mcArea;              /* MC.area [cm2] */
  double mcXCB;               /* MC.xCompBore [mm] */
  double mcC;                 /* MC.springConst [N/m] */
  double mcF0;                /* MC.springLoad [N] */
  double pistArea[2];         /* Pist_f/r.area [cm2] */
  double rBrake[2];           /* Pist_f/r.rBrake [m] */
  double ratio[4];            /* Pist_fl...rr.ratio [-] */
  cmuLut1 ratioMap[4];        /* optional ratio over pressure (EQ 62); n == 0 none. Owned */
  cmuLut1 pv[2];              /* Cyl_f/r.pv.mapping as V [cm3] -> p [bar] (EQ 64). Owned */
  double lpaVMax, lpaPMin, lpaPMax;
  double attDp2dv, supDp2dv;  /* EQ 65-66 [bar/cm3] */
  double puQMax, puCLoss;     /* EQ 67 */
  double puFull, puZero;      /* EQ 70 time constants [s] */
  double puPEdge, puP63;      /* EQ 68-69 [bar] */
  double puGenVMax;           /* EQ 71 [V] (default 8) */
  /* Pump.Flow.mapping instead of qMax/cLoss: kind 1 Standard (activation -> flow),
   * 2 PressureSignal (dp [bar], activation -> flow [cm3/s], sections of equal dp);
   * the activation is the relative pump speed of EQ 70. Owned */
  int puMapKind;
  cmuLut1 puMapStd;
  cmuMapSec puMapPS;
  cmBrakeOri inlet[2], inCheck[2], outlet[2];  /* front, rear */
  cmBrakeOri pv_, plim, pvCheck, sv, lpaCheck;
  double plimPOpen;           /* PLim.pOpen [bar] */
  /* switched inlet apertures (Fig. 9.17) per axle: qOriSm > 0 switches them on */
  double inQOriSm[2], inPSm2Gr[2], inPGr2Sm[2];
  cmBrakeValveDyn vdyn[CMB_VD_N];
  /* brake-fluid temperature (EQ 85-90): on if Fluid.Ref.Temp is given */
  int fluidOn;
  double fluidTRef;           /* [K] */
  double fluidT[2], fluidNu[2]; /* the two viscosity points [K], [mm2/s] */
} cmBrakeHydPar;

/* nodes of the hydraulic network */
enum {
  CMB_N_MC = 0,               /* master cylinder chamber (both circuits, equal pressure) */
  CMB_N_ATT = 1,              /* + c: attenuator of circuit c */
  CMB_N_WB = 3,               /* + wheel 0..3 */
  CMB_N_LPA = 7,              /* + c */
  CMB_N_SUP = 9,              /* + c: suction line */
  CMB_NNODE = 11
};

/* connections, index of cmBrakeHyd.q (+ circuit c or wheel w); q[CMB_NCONN + c] is
 * the pump delivery of circuit c without cavitation (EQ 67, for EQ 71) */
enum {
  CMB_Q_PV = 0, CMB_Q_PVCHECK = 2, CMB_Q_PLIM = 4, CMB_Q_IN = 6, CMB_Q_INCHECK = 10,
  CMB_Q_OUT = 14, CMB_Q_LPACHECK = 18, CMB_Q_SV = 20, CMB_Q_PUMP = 22, CMB_NCONN = 24
};

/* the flows and volumes of 9.6.19 in their SI units (m3/s, m3) */
typedef struct cmBrakeHydUAQ {
  double qIN[4], qOUT[4], qPV[2], qPu[2], qSV[2], cylV[4];
} cmBrakeHydUAQ;

typedef struct cmBrakeHyd {
  cmBrakeHydPar p;
  int wc[4];                  /* circuit of each wheel */
  double v[CMB_NNODE];        /* fluid volume of each node [cm3] (MC: relative to bore closure) */
  double vRes;                /* fluid that went into the reservoir [cm3] */
  double nPump;               /* relative pump speed [0..1] */
  double booP;                /* automatic booster pressure (TargetPressure) [bar] */
  double booT;                /* time the booster signal has been on [s] */
  double q[CMB_NCONN + 2];    /* last flow of every connection [cm3/s] (CMB_Q_*) */
  cmBrakeHydUAQ ua;           /* Brake.HydESP.q* and Cyl_v_* */
  double pNode[CMB_NNODE];    /* last node pressures [bar] */
  int mcOpen;                 /* compensation bore open */
  int nsub;                   /* sub-steps used in the last call */
  double hNext;               /* length of the next sub-step [s] (error control) */
  int nIter;                  /* Newton iterations of the last call (all sub-steps) */
  double nf;                  /* EQ 86 pipe factor at the temperature nfT */
  double nfT;                 /* temperature nf was computed for [K] */
  double vpos[12];            /* actual relative openings: inlet FL..RR, outlet FL..RR,
                               * PV 0/1, SV 0/1 (index of the valve signal V[]) */
  int inSmall[4];             /* switched inlet aperture: small (Fig. 9.17) */
  int hint[4];                /* p-V table segment of each wheel */
  unsigned char on[CMB_NCONN]; /* one-way valves open at the end of the last sub-step */
  /* everything above from wc on is the model's state. A call that left it as it was, bit
   * for bit, is kept here: the next call with the same interface contents and step does
   * the same again (a held pedal), so it is answered from memo (exact) */
  struct {
    int ok, off;              /* off: never answer from memo (tests) */
    long hits;
    double dt;
    tBrakeIF in, out;
  } memo;
} cmBrakeHyd;

/* defaults of 9.6 (qPipe 1e6, Pedal2PedalFrc 300, genVmax 8, ...) with no tables */
void cm_brakeHydParDefaults(cmBrakeHydPar* p);
void cm_brakeHydParFree(cmBrakeHydPar* p);
/* takes over the tables of p (p is emptied). 0 or -1 with msg */
int cm_brakeHydInit(cmBrakeHyd* h, cmBrakeHydPar* p, char* msg, size_t nmsg);
void cm_brakeHydFree(cmBrakeHyd* h);
int cm_brakeHydEval(cmBrakeHyd* h, tBrakeIF* bif, double dt);
/* pressure of a wheel cylinder at volume v (EQ 64); wheel 0..3 */
double cm_brakeHydCylP(const cmBrakeHyd* h, int wheel, double v);
/* master cylinder pressure by EQ 60 for booster output force f [N] and piston
 * travel x [mm]; 0 while x <= xCompBore (bore open) */
double cm_brakeHydMCp(const cmBrakeHydPar* p, double f, double x);
/* booster output force for input force fin [N] (EQ 57, run-out) */
double cm_brakeHydBooOut(const cmBrakeHydPar* p, double fin);
/* EQ 86-90: nf = nu(TRef) / nu(T) of the parameter set (1 if Fluid.Ref.Temp is not given) */
double cm_brakeHydTempFactor(const cmBrakeHydPar* p, double T);
/* total fluid in the system including the reservoir account [cm3] */
double cm_brakeHydFluid(const cmBrakeHyd* h);

/* --- the brake of a car ------------------------------------------------------------ */

typedef struct cmBrake {
  cmtBrakeKind kind;
  double amplify[4];          /* Brake.Torque.Amplify */
  double parkTrq[4];          /* Brake.Park.Trq_max [Nm] */
  cmBrakePD* pd;              /* kind PresDistrib */
  cmBrakeHyd* hyd;            /* kind HydESP */
} cmBrake;

/* zero interface, T_env 293.15 K */
void cm_brakeIFInit(tBrakeIF* bif);
/* one step: the model, then Amplify, parking brake and totals. Pedal and Park are
 * clipped to 0..1. Returns 0, or -1 for a non-finite input (outputs unchanged). */
int cm_brakeCalc(cmBrake* b, tBrakeIF* bif, double dt);
void cm_brakeFree(cmBrake* b);
/* the Brake.* quantities of 9.4 (and Brake.HydESP.* of 9.6.19 for HydESP) */
int cm_brakeAddQuants(cmDict* d, cmBrake* b, tBrakeIF* bif);

#endif
