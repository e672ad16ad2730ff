/* drivman.h - the Driving Manager: a sequence of mini maneuvers and their commands
 * (spec Appendix A, DM.* of 12.1.1; syntax in man/cmsim-testrun.5).
 *
 * One engine for both TestRun structures: the reader (parser/read_drivman.h) turns the
 * old DrivMan.N.* maneuvers and the new DrivMan.Man.N.LongStep/LatStep.M.* steps into one
 * flat list of cmDmMan. Each has a time limit, a distance limit (on Car.Distance), a
 * longitudinal part (Manual pedals, VelControl/Driver speed control, Stop or hold), a
 * lateral part (Step, Sinus, Driver path following or hold) and commands.
 * A maneuver ends when one of its limits is reached or one of its end conditions (EndCondition,
 * EndCond: compiled expressions) becomes non-zero; the run ends after the last one.
 *
 * Build: reader -> cm_dmResolve (names -> dictionary indices, after every model has
 * registered) -> the step loop. calc allocates nothing and looks up no strings. */
#ifndef CMSIM_DRIVMAN_H
#define CMSIM_DRIVMAN_H

#include <stddef.h>

#include "dict.h"
#include "drivman/dm_driver.h"
#include "drivman/dm_inputs.h"
#include "dva.h"
#include "model.h"
#include "util/expr_eval.h"

/* the actuations of Manual, in this order in cmDmMan.ped */
enum { CM_DM_GAS = 0, CM_DM_BRAKE, CM_DM_CLUTCH, CM_DM_BRAKEPARK, CM_DM_GEAR, CM_DM_NPED };

/* "<value> <t> <ramp> abs|offset": from the maneuver start value v0 the output ramps
 * linearly to the target (value, or v0 + value for offset) between t and t + ramp of
 * maneuver time; before t it holds v0. Gear switches at t (no ramp). */
typedef struct cmDmRamp {
  int set;                    /* the key was given */
  int offset;                 /* 1: target = v0 + value */
  double value;               /* SI (steering: rad) */
  double t0, ramp;            /* [s] */
} cmDmRamp;

/* SPEED: VelControl and Driver (speed controller, dm_driver.h); STOP: Stop */
typedef enum cmtDmLong {
  CM_DM_LONG_HOLD = 0, CM_DM_LONG_MANUAL, CM_DM_LONG_SPEED, CM_DM_LONG_STOP,
  CM_DM_LONG_BACK,            /* Backward: reverse gear, speed control on -Car.vx */
  CM_DM_LONG_EXTV             /* VelExtInput: speed control to the external input's Velocity */
} cmtDmLong;
/* DRIVER: path following of the lane centre plus laneOff */
typedef enum cmtDmLat {
  CM_DM_LAT_HOLD = 0, CM_DM_LAT_STEP, CM_DM_LAT_SINUS, CM_DM_LAT_DRIVER, CM_DM_LAT_SWEEP
} cmtDmLat;

typedef enum cmtDmOp {
  CM_DM_NOP = 0,              /* Label: nothing to do at run time */
  CM_DM_DVAWR,
  CM_DM_DVAREL,
  CM_DM_DVARELALL,            /* DVArel * */
  CM_DM_LOG,                  /* Log, LogWrnS, LogErrS */
  CM_DM_JUMP,                 /* DMjmp, DMjmpn */
  CM_DM_EVAL,                 /* Eval: an assignment, Log or jump, guarded or each cycle */
  CM_DM_KL15, CM_DM_KL50,     /* val 0/1 into out.ignition / out.starter */
  CM_DM_VHCLOP,               /* mode CM_DM_OP_* into out.vhclOp */
  CM_DM_EXTINP                /* mode 0 disable, 1 enable, 2 restart */
} cmtDmOp;

#define CM_DM_MAXARGS 4       /* Eval ... Log (fmt, args): at most this many numbers */

/* a compiled condition (EndCondition, EndCond, a "[cond]" prefix) and where it was written */
typedef struct cmDmCond {
  cmExpr ex;                  /* names unbound until cm_dmResolve */
  char what[16];              /* "EndCondition", "EndCond", "condition": for messages */
  char where[200];            /* "path:line: key" (Cmds: "...: line N") */
} cmDmCond;

/* one command line; conditions Time=/Dist= are relative to the maneuver start (A.1); a
 * "[expr]" prefix runs it at each rising edge of expr (false -> true) instead of once */
typedef struct cmDmCmd {
  cmtDmOp op;
  int hast, hasd;
  double tcond, dcond;        /* [s], [m] */
  char* name;                 /* DVAwr/DVArel quantity, Log text (owned) */
  int qidx;                   /* name resolved by cm_dmResolve (-1 before) */
  int mode;                   /* cmDvaMode */
  int ap;                     /* DVAwr: cmDvaAp, the access point (DM unless given) */
  long ncycles;
  double val, extra[2];
  int nextra;
  int level;                  /* Log 0, LogWrnS 1, LogErrS 2 */
  int target;                 /* jump: index into cmDrivMan.man */
  char where[200];            /* "path:line: key: line N" for messages after the read */
  cmDmCond* cond;             /* the "[expr]" prefix (owned), NULL: none */
  int condLast;               /* run state: cond was true in the previous cycle */
  /* Eval: "<quant> = <expr>" (name = quant, ev = expr) or "Log (fmt, args)" (name = the
   * checked format, args[nargs]); efirst 0: each cycle, 1: first(), 2: first(fcond) */
  int efirst, elog, uq;       /* uq: the Qu::name form (a user quantity) */
  cmDmCond* ev;               /* owned */
  cmDmCond* fcond;            /* owned */
  cmDmCond* args;             /* owned, nargs of them */
  int nargs;
  cmDmCond* econd;            /* Eval "<cond> ? <stmt>": the statement while cond holds (owned) */
  int mfirst;                 /* mfirst(): once per maneuver also in the global block */
  /* Eval ManJump (1) / StepJump (2): jend "END", jhasrel "+k" (jrel), else name (a label or
   * a step number) resolved into target after the read */
  int ejump, jend, jrel, jhasrel;
} cmDmCmd;

typedef struct cmDmMan {
  double tlimit, dlimit;      /* [s], [m]; <= 0: none */
  char label[64];             /* old: DrivMan.N.Label / Label cmd; new: the step's Label */
  char flabel[64];            /* new structure: DrivMan.Man.N.Label (ManJump targets) */
  cmtDmLong lon;
  cmDmRamp ped[CM_DM_NPED];
  double vTrgt;               /* SPEED [m/s]; < 0: the speed at the maneuver start */
  double decel;               /* STOP [m/s^2] >= 0 (0: from stopDist); BACK: acceleration */
  double stopDist;            /* STOP [m]: stop within this distance when decel is 0 */
  cmtDmLat lat;
  cmDmRamp steer;
  cmDmSinus sinus;
  cmDmSweep sweep;
  double laneOff;             /* DRIVER [m], left > 0 */
  int cmd0, ncmd;             /* its commands: cmd[cmd0 .. cmd0+ncmd) */
  int fileNo, stepNo;         /* DrivMan.N (old) / DrivMan.Man.N.*Step.M (new: stepNo = M) */
  cmDmCond* endc[2];          /* end conditions (owned; new structure: Long and Lat step) */
} cmDmMan;

/* where Log commands go: level 0 info, 1 warning, 2 error; t = simulation time */
typedef void (*cmDmLogFn)(void* user, double t, int level, const char* msg);

typedef struct cmDrivMan {
  double trapDist, trapTime;  /* DM.SpeedTrap.*: no speed traps on cmsim roads: -1, 0, 0 */
  double manTime, manDist;    /* DM.ManTime [s], DM.ManDist [m] */
  cmDmInputs out;             /* DM.* (the car reads them through pointers); its doubles right
                               * after the four above: one run for the NaN check (sim.c) */
  int manNo;                  /* DM.ManNo: index of the running maneuver */
  int trapId;
  double initSteer;           /* DrivMan.Init.SteerAng / Man.Start.SteerAng [rad] */
  int initGear;
  cmDmMan* man;               /* (nman) */
  int nman;
  cmDmCmd* cmd;               /* all commands, maneuvers' and global (ncmd) */
  int ncmd;
  int gcmd0, ngcmd;           /* the global DrivMan.Cmds: block */
  int* fileFirst;             /* file maneuver N -> its first engine maneuver (nfile + 1) */
  int nfile;
  int extInpOn, extInpStarted;   /* ExtInp: input from file enabled / ever enabled */
  double* owT;                /* the external input (DrivMan.OW.*): times [s] (owN, owned) */
  double* owV;                /* its Velocity channel [m/s] (owN, owned) */
  int owN, owVel, owHint;
  double owVNow;              /* [m/s] the Velocity channel now (held while disabled) */
  double extInpT0;            /* [s] simulation time where its timeline started */
  int pendJump;               /* an Eval jump for the next cycle: engine maneuver, -1 none,
                               * -2 the end of the run */
  unsigned char* done;        /* per command: fired in this maneuver (ncmd) */
  /* run state */
  int started, ended, cur;
  double dt;                  /* [s] the cycle's step (the memories of expressions) */
  double tman0, dman0, tglob0, dglob0;
  double v0[CM_DM_NPED], steer0;
  double laneOff0;            /* DM.LaneOffset at the maneuver start [m] */
  /* resolved by cm_dmResolve */
  cmDict* dict;
  double* uq;                 /* storage of the Qu:: user quantities (nuq) */
  int nuq;
  cmDva* dva;
  int distIdx;                /* Car.Distance, -1 if the run has none */
  int sRoadIdx;               /* Car.Road.sRoad (laps), -1: none */
  double lapLen;              /* [m] of a closed road, 0: laps are not counted */
  double sRoadPrev, steerPrev;
  int sRoadSet, nstep;
  int vxIdx, txIdx, tyIdx, yawIdx, rotvIdx;   /* Car.*, PT.Engine.rotv; -1: none */
  /* the same quantities' values where they are doubles (NULL: read by cm_qGet), read every
   * cycle without the call, as the output writer reads its columns */
  const double *vxP, *txP, *tyP, *yawP, *rotvP, *distP;
  int noSpeed, noPose;        /* a speed / steering controller lacks its inputs: holds */
  double vStart;              /* Car.vx at the maneuver start */
  cmDmDrv drv;                /* controller parameters and state */
  cmDmLogFn logfn;
  void* loguser;
  int errAbort;               /* LogErrS ends the run with an error (ErrorClass.0.Action) */
} cmDrivMan;

/* an empty Driving Manager (no maneuvers: DM.* hold their initial values); NULL if out of
 * memory. cm_dmFree(NULL) is fine. */
cmDrivMan* cm_dmNew(double initSteer, int initGear);
void cm_dmFree(void* dm);

/* after all models registered and before the run: quantity names of DVAwr/DVArel, Eval and
 * of the conditions (EndCondition, EndCond, [cond]) -> indices; each "Eval Qu::name = ..."
 * first registers name as a new double (0 at the start) unless it exists. Car.Distance
 * for DistLimit and Dist= conditions, Car.vx (speed control), Car.tx/ty/Yaw (steering
 * Driver), PT.Engine.rotv (gear choice, optional), the DVA table that commands write into.
 * 0 OK; 1 usable with a warning in err (no Car.Distance but distances are used: they
 * never trigger; no Car.vx or pose for a controller: it holds its outputs); -1 error in err ("path:line: key: line N: DVAwr: unknown quantity 'X'",
 * "path:line: DrivMan.1.EndCondition: EndCondition: unknown quantity 'X'") */
int cm_dmResolve(cmDrivMan* dm, cmDict* dict, cmDva* dva, char* err, size_t nerr);

/* the road the lateral Driver follows (the car's; NULL: the straight line through the
 * position and heading of the first Driver cycle). Not owned; call before the run. */
void cm_dmSetRoad(cmDrivMan* dm, const cmRoad* road);

/* the controller parameters (defaults: cm_dmDrvDefaults), to tune before the run; maxGear
 * should be the car's number of forward gears (0: DrivMan never touches DM.GearNo) */
cmDmDrvPrm* cm_dmDriverPrm(cmDrivMan* dm);

/* where Log/LogWrnS/LogErrS go (none: they are dropped) */
void cm_dmSetLog(cmDrivMan* dm, cmDmLogFn fn, void* user);

/* "<value> <t> <ramp>" evaluated at maneuver time tm from the start value v0 */
double cm_dmRampAt(const cmDmRamp* r, double v0, double tm);

/* the kind "Maneuver" of family DrivMan; cm_simAddInstance(s, &cm_familyDrivMan,
 * &cm_kindDrivMan, dm, "", ...) adds a reader-built instance */
extern const cmKind cm_kindDrivMan;

#endif
