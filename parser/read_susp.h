/* read_susp.h - one axle's suspension force elements from a vehicle infofile
 * (spec chapter 4): Spring (EQ 5), Damp_Push / Damp_Pull (EQ 6), Buf_Push /
 * Buf_Pull (EQ 7-8), Stabi (EQ 9-14), with their Amplify, l0, tz0, Unit, Kind.
 *
 * Characteristics are either a rate ("SuspF.Spring = 22000") or a 2-column
 * table ("SuspF.Spring:" + rows). Kinds: Hookean (spring, buffer, stabi) and
 * Newtonian (damper), any version ("Hookean 1"). Keys of these families that
 * cmsim does not model (SecSpring, damper top mount, parasitic stiffness and
 * friction, motorcycle SK.FrcEl, unknown sub-keys) give
 * "path:line: key: ... is not supported (...)". Nothing here prints. */
#ifndef CMSIM_READ_SUSP_H
#define CMSIM_READ_SUSP_H

#include "diag.h"
#include "infofile.h"
#include "susp/forces.h"

typedef struct cmiSuspForces {
  cmSpring* spring;           /* NULL: no Spring key */
  cmDamper* damper;           /* NULL: neither Damp_Push nor Damp_Pull */
  cmBuffer* buffer;           /* NULL: neither Buf_Push nor Buf_Pull */
  cmStabi* stabi;             /* NULL: no Stabi key */
  cmtStabiUnit stabiUnit;     /* Stabi.Unit (default N/m) */
  double stabiC, stabiAmp;    /* as read, to rebuild the stabi with a lever */
  double tz0Push, tz0Pull;    /* Buf_Push.tz0, Buf_Pull.tz0 [m] (default 0) */
} cmiSuspForces;

/* prefix is "SuspF" or "SuspR". Returns 0, or -1 with messages in dg (the
 * elements that did read are kept in *out; free with cmi_suspForcesFree) */
int cmi_readSuspForces(cmiFile* f, const char* prefix, cmiSuspForces* out, cmiDiag* dg);
void cmi_suspForcesFree(cmiSuspForces* s);

#endif
