/* model.h - the model registry: families of kinds, each kind with a declared
 * parameter table and new/calc/delete (spec 4.1, 7.4, 8.1.2 "model management").
 *
 * A family (Tire, Brake, PowerTrain, ...) is a static const table of kinds; a kind
 * is one file and one row. The kind declares its parameters: the parser layer
 * reads them from the infofile (key, default, unit conversion, range check) and
 * hands the kind a const double array in declaration order, already in SI units.
 * Kind code never parses text. The same tables drive `cmsim params` and the
 * unknown-key report of `cmsim check`.
 *
 * Call contract (SUNDIALS style): calc returns 0 for OK, > 0 for a recoverable
 * problem (counted as a warning), < 0 for a fatal one (the run ends with the
 * message the model wrote into its error buffer). */
#ifndef CMSIM_MODEL_H
#define CMSIM_MODEL_H

#include <stddef.h>

#include "dict.h"

/* where in the cycle a family is calculated (DESIGN.md "Data flow of one run") */
typedef enum cmtSlot {
  CM_SLOT_IO_IN = 0,
  CM_SLOT_DRIVMAN,
  CM_SLOT_STEER,
  CM_SLOT_BRAKE,
  CM_SLOT_POWERTRAIN,
  CM_SLOT_AERO,
  CM_SLOT_TIRE,
  CM_SLOT_VEHICLE,
  CM_SLOT_TRAILER,
  CM_SLOT_IO_OUT,
  CM_NSLOT
} cmtSlot;

/* one declared parameter; n values (1 = scalar); NaN default = required */
typedef struct cmParam {
  const char* key;            /* key inside the family's file, e.g. "Body.mass" */
  int n;                      /* number of values */
  double def;                 /* default in file units (each of the n values) */
  double min, max;            /* allowed range in file units */
  const char* unit;           /* unit as written in the file, e.g. "kg", "deg" */
  double fac2si;              /* SI value = file value * fac2si */
  const char* desc;           /* one line for `cmsim params` */
} cmParam;

/* what a model sees of the run in calc */
typedef struct cmStepCtx {
  double t;                   /* simulation time at the start of the step [s] */
  double dt;                  /* step [s] */
  long cycle;                 /* cycle number */
  char* err;                  /* message buffer for a fatal or recoverable problem */
  size_t nerr;
  int* end;                   /* a model sets *end = 1 to end the run normally after this
                               * cycle (e.g. DrivMan after its last maneuver), with the
                               * reason in endmsg */
  char* endmsg;
  size_t nendmsg;
} cmStepCtx;

typedef struct cmKind {
  const char* name;           /* as in the file: "MF52", "PresDistrib" */
  const cmParam* param;       /* declared parameters                       (nparam) */
  int nparam;
  const char* desc;
  /* build: state from parameters (SI, declaration order); NULL + message on error */
  void* (*create)(const double* prm, char* err, size_t nerr);
  /* register the quantities of this instance; prefix names the instance ("" if single) */
  int (*reg)(void* self, cmDict* dict, const char* prefix, char* err, size_t nerr);
  /* start: called once after build, before the first step (may be NULL) */
  int (*start)(void* self, char* err, size_t nerr);
  /* one cycle */
  int (*calc)(void* self, const cmStepCtx* ctx);
  void (*destroy)(void* self);
} cmKind;

typedef struct cmFamily {
  const char* name;           /* "Tire", "Brake", ... */
  cmtSlot slot;               /* where in the cycle its models are calculated */
  const cmKind* const* kinds; /* NULL-terminated */
} cmFamily;

/* the built-in families (NULL-terminated); empty until the model issues land */
extern const cmFamily* const cm_families[];

/* a kind of a family by name, NULL if unknown; fills known with "A, B, C" for messages */
const cmKind* cm_findKind(const cmFamily* fam, const char* name, char* known, size_t nknown);
/* a family by name in a NULL-terminated list */
const cmFamily* cm_findFamily(const cmFamily* const* fams, const char* name);

#endif
