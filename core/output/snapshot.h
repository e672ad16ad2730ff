/* snapshot.h - the state of a run at one time as an infofile (spec Appendix D).
 *
 * Keys in the style of CarMaker's Snapshot.info: "VhclStartCond.Kind = value",
 * one key per state variable with its values separated by TABs, written with
 * 17 significant digits so that a start from the file continues bit for bit. */
#ifndef CMSIM_SNAPSHOT_H
#define CMSIM_SNAPSHOT_H

#include <stddef.h>

#include "sim.h"

/* write path (through a temporary name); testrun may be NULL. 0 or -1 with err */
int cmo_snapshotWrite(const cmSim* s, const char* path, const char* testrun, char* err,
                      size_t nerr);

#endif
