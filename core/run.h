/* run.h - one run from start to result files: quantity selection, the writers,
 * the step loop with output decimation, and how the run ended.
 *
 * The run context (sim.h) knows nothing of files; this layer samples the
 * selected quantities every `dtout` and hands them to the result writers
 * (output/output.h). A run that ends with an error still closes its files with
 * the data up to that time and the end recorded as aborted. */
#ifndef CMSIM_RUN_H
#define CMSIM_RUN_H

#include <stddef.h>

#include "output/output.h"
#include "sim.h"

#define CM_RUN_MAXFMT 4

typedef struct cmRunConfig {
  const char* base;                 /* result path without extension: <outdir>/<name> */
  const char* format[CM_RUN_MAXFMT];/* "erg", "csv", "csv.gz" (nformat; none = erg) */
  int nformat;
  const char* const* pattern;       /* quantity globs in order (npattern; none = all) */
  int npattern;
  double dtout;                     /* output step [s]; <= 0: every step */
  cmoOptions wopt;                  /* writer options (testrun name, date, float) */
  int want_snapshot;                /* write <base>.snapshot.info at snapshot_t */
  double snapshot_t;                /* [s] */
  /* called for warnings and notes (may be NULL): t < 0 for the build phase */
  void (*log)(void* ud, double t, const char* level, const char* msg);
  void* logud;
  /* called about every 0.1 s of wall time for a progress line (may be NULL) */
  void (*progress)(void* ud, double t, double wall);
  void* progressud;
} cmRunConfig;

typedef struct cmRunResult {
  int completed;                    /* 1 = reached its end, 0 = ended with an error */
  double tend;                      /* simulation time at the end [s] */
  long cycles;
  long rows;                        /* result rows written */
  int ncol;                         /* quantities written */
  double wall;                      /* wall-clock time of the step loop [s] */
  char msg[600];                    /* why it ended, if not completed */
  int snapshot;                     /* 1 if the snapshot was written */
} cmRunResult;

/* the selected quantities: patterns in order, each quantity once; Time first.
 * A pattern that matches nothing is reported through log. idx is malloc'd. */
int cm_runSelect(const cmDict* d, const char* const* pattern, int npattern, int** idx, int* n,
                 void (*log)(void*, double, const char*, const char*), void* logud);

/* run s (built and started) to its end. Returns 0 if it completed, 1 if it ended with a
 * simulation error (result files written up to that time), -1 if the result files could
 * not be written (message in err, no files left behind). */
int cm_run(cmSim* s, const cmRunConfig* rc, cmRunResult* res, char* err, size_t nerr);

#endif
