/* sim.h - one run context: parameters (read-only after build) and state.
 *
 * Phases: build (cm_simNew, cm_simAddModel) -> start (cm_simStart) -> simulate
 * (cm_simStep until it returns non-zero) -> end (cm_simFree). Everything a run
 * owns hangs off its cmSim; two runs in one process share nothing. The step
 * never allocates, looks up a string or touches a file. */
#ifndef CMSIM_SIM_H
#define CMSIM_SIM_H

#include <stddef.h>

#include "dict.h"
#include "dva.h"
#include "model.h"

#define CM_MAXMODEL 64
#define CM_MAXSTATE 256

/* a piece of model state that a snapshot saves and a start file restores (Appendix D) */
typedef struct cmStateVar {
  char name[64];              /* key in the snapshot file, e.g. "VhclStartCond.SuspFL.q" */
  double* ptr;                /* n values */
  int n;
} cmStateVar;

/* quantities that lie next to each other in memory, checked as one array */
typedef struct cmCheckRun {
  const double* p;
  int n;
} cmCheckRun;

typedef struct cmSimConfig {
  double dt;                  /* fixed step [s] (default 1 ms) */
  double tend;                /* end of the run [s]; <= 0: no time limit */
  int dva_capacity;           /* simultaneous DVA writes (0 = default) */
} cmSimConfig;

/* step results */
enum {
  CM_SIM_RUNNING = 0,         /* go on */
  CM_SIM_ENDED = 1,           /* the run reached its end (tend) */
  CM_SIM_ERROR = -1           /* a model failed or a quantity became NaN/Inf: cm_simError */
};

typedef struct cmModelInst {
  const cmKind* kind;
  const cmFamily* family;
  void* self;
  char prefix[48];
} cmModelInst;

typedef struct cmSim {
  cmSimConfig cfg;
  cmDict* dict;
  cmDva* dva;
  cmModelInst model[CM_MAXMODEL];    /* in cycle order after cm_simStart (nmodel) */
  int nmodel;
  int slotEnd[3];             /* models 0..slotEnd[0]-1 are IO_In, ..[1] to DrivMan, ..[2] to
                               * the trailer (set by cm_simStart; the rest are IO_Out) */
  int started;
  long cycle;                 /* cycles done */
  long nend;                  /* cycle count at tend (0 = none) */
  double time;                /* Time [s]: cycle * dt */
  double deltat;              /* DeltaT [s] */
  int cycleno;                /* CycleNo */
  double timeglobal;          /* Time.Global [s] (= Time: one TestRun per process run) */
  int nwarn;                  /* recoverable problems reported by models */
  char err[512];              /* why the run ended with an error */
  int endreq;                 /* a model asked to end the run (cmStepCtx.end) */
  char endmsg[256];           /* and why */
  char warn[512];             /* the last warning text */
  int* checkidx;              /* double quantities checked for NaN/Inf each cycle (ncheck) */
  cmCheckRun* checkrun;       /* ... their storage as runs of adjacent doubles (nrun, the
                               * runs of CM_CHECK_RUNMIN and more) */
  const double** checkquad;   /* ... the runs of 4 to CM_CHECK_RUNMIN - 1 as two groups of
                               * four, from their start and from their end (nquad, even) */
  const double** checkone;    /* ... and the doubles of the shorter runs one by one (none) */
  int ncheck, nrun, nquad, none;
  int nfloat;                 /* float quantities checked after the doubles in checkidx */
  cmStateVar state[CM_MAXSTATE];     /* snapshot state (nstate) */
  int nstate;
} cmSim;

/* a new run context with the general quantities (Time, DeltaT, CycleNo, Time.Global)
 * registered; NULL with a message on a bad configuration or out of memory */
cmSim* cm_simNew(const cmSimConfig* cfg, char* err, size_t nerr);
void cm_simFree(cmSim* s);

/* build: instantiate kind of family with its parameters (SI, declaration order)
 * and register its quantities with the name prefix; 0 or -1 with a message */
int cm_simAddModel(cmSim* s, const cmFamily* fam, const cmKind* kind, const double* prm,
                   const char* prefix, char* err, size_t nerr);

/* build: add a model instance that was built elsewhere (e.g. from its files by the
 * parser); the run takes ownership (kind->destroy). 0 or -1 with a message. */
int cm_simAddInstance(cmSim* s, const cmFamily* fam, const cmKind* kind, void* self,
                      const char* prefix, char* err, size_t nerr);

/* build: declare n doubles at ptr as snapshot state under key name; 0 or -1 (full, dup) */
int cm_simAddState(cmSim* s, const char* name, double* ptr, int n);
/* the state variable of that key, NULL if none */
cmStateVar* cm_simFindState(cmSim* s, const char* name);

/* start: order the models by cycle slot, start each, prepare the health check */
int cm_simStart(cmSim* s, char* err, size_t nerr);

/* one cycle in the fixed order of DESIGN.md: IO_In, DVA(IO_In), DrivMan, DVA(DM),
 * steering, brake, powertrain, aerodynamics, tires, vehicle, trailer, DVA(IO_Out),
 * IO_Out; then time advances and the state is checked. CM_SIM_* */
int cm_simStep(cmSim* s);

/* the quantities of this run */
static inline cmDict* cm_simDict(cmSim* s) { return s->dict; }
static inline cmDva* cm_simDva(cmSim* s) { return s->dva; }
static inline const char* cm_simError(const cmSim* s) { return s->err; }

#endif
