/* read_drivman.h - the DrivMan section of a TestRun -> a cmDrivMan (Appendix A, man
 * cmsim-testrun.5 "DRIVMAN").
 *
 * Both maneuver structures: old DrivMan.nDMan / DrivMan.N.* and new DrivMan.nMan /
 * DrivMan.Man.N.LongStep.M.* + LatStep.M.* (each step pair is one maneuver of the engine).
 * Reads and compiles everything, registers nothing; quantity names are resolved later by
 * cm_dmResolve (EndCondition, EndCond and [cond] prefixes are compiled here, parser/expr.h,
 * and bound there). Forms that are understood but not simulated yet (Backward, VelExtInput,
 * SinusSweep, SteerControl, Eval, ...) are warnings "not supported
 * yet" (the part holds its values), or errors with CMI_DM_STRICT. Anything else that does
 * not parse is an error "path:line: key: message". */
#ifndef CMSIM_READ_DRIVMAN_H
#define CMSIM_READ_DRIVMAN_H

#include "diag.h"
#include "drivman/drivman.h"
#include "infofile.h"

#define CMI_DM_STRICT 1       /* flags: unsupported forms are errors */

/* 0 and *out (free with cm_dmFree, or hand it to cm_simAddInstance), or -1 with the
 * messages in dg and *out = NULL. Warnings go to dg as well. */
int cmi_buildDrivManEx(cmiFile* tr, int flags, cmDrivMan** out, cmiDiag* dg);
int cmi_buildDrivMan(cmiFile* tr, cmDrivMan** out, cmiDiag* dg);

#endif
