/* tire_rt_read.h - RT-Tire parameters from a CarMaker tire infofile
 * ("FileIdent = CarMaker-Tire-RTTire 2|3", spec 10.3).
 *
 * Keys: the constants of 10.3 (muRoad, KinRollRadius, Radial.*, *.Length,
 * vMinSlip, vMinAlpha, StandStill.*, *.Stiffness, InclinAngle2Alpha,
 * RollResist.Kind/Factor, Side, the visualisation values) and the readable
 * tables LongFrc.Data / SideFrc.Data / AlignTrq.Data (rows "Fz slip value",
 * blocks of equal Fz, as tireutil import writes them). A missing table gives
 * zero for that quantity and a warning; a file without any table is an error
 * that says how to produce them (tireutil import FILE.tdx) - also when it
 * names the unpublished binary BinFName. Nothing here prints or exits. */
#ifndef CMSIM_TIRE_RT_READ_H
#define CMSIM_TIRE_RT_READ_H

#include <stddef.h>

#include "diag.h"
#include "infofile.h"
#include "tire/tire_rt.h"

/* an open infofile. Returns 0, or -1 with the messages in dg; either way *p
 * must be freed with cm_tireRTFree. cfg may be NULL. */
int cmi_tireRTFromInfo(cmiFile* f, cmTireRTPar* p, cmTireRTCfg* cfg, cmiDiag* dg);
/* the same from a buffer / from disk */
int cmi_tireRTReadMem(const char* path, const char* text, size_t n, cmTireRTPar* p,
                      cmTireRTCfg* cfg, cmiDiag* dg);
int cmi_tireRTLoad(const char* path, cmTireRTPar* p, cmTireRTCfg* cfg, cmiDiag* dg);

#endif
