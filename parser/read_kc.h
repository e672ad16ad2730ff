/* read_kc.h - the K&C chain of one wheel from a vehicle infofile (spec 5.2-5.4).
 *
 * Keys "<Susp>.Kin.N", "<Susp>.Kin.<i>.{Kind|FName|ValidSide|InputSide}" and the
 * model parameters "<Susp>.Kin.<i>.L.<param>" / ".R.<param>", the same for Com.
 * Models whose ValidSide excludes the wheel are skipped; parameters of InputSide
 * are projected onto the wheel (docs/MODELS.md). An FName is looked up in
 * Data/Chassis of the project and read as an infofile with the same keys.
 * Problems go to dg as "path:line: key: message". Nothing here prints or exits. */
#ifndef CMSIM_READ_KC_H
#define CMSIM_READ_KC_H

#include "diag.h"
#include "infofile.h"
#include "project.h"
#include "susp/kc.h"

/* susp: "SuspF" or "SuspR"; side: 1 = left, 2 = right; proj may be NULL (an
 * FName then fails). Returns 0 and *out, or -1 (out empty) with messages in dg.
 * A SuspF Linear2D model takes q1 as rack travel, a SuspR one as the compression
 * of the opposite wheel (this decides its mirroring). */
int cmi_kcRead(cmiFile* f, const cmiProject* proj, const char* susp, int side, cmKcChain* out,
               cmiDiag* dg);

#endif
