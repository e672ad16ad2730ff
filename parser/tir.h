/* tir.h - Magic Formula 5.2 tire parameters: ADAMS .tir property files and
 * CarMaker "CarMaker-Tire-MF52" tire infofiles (spec 10.4.2).
 *
 * .tir syntax (FORMATS.md d.5): "[SECTION]" headers, "KEY = value" with any
 * spacing, strings in single quotes, comments from '$' or '!' (whole line or
 * trailing), CRLF or LF. Other lines (the {radial width} table of [SHAPE],
 * comment blocks) are skipped. Keys are matched case-insensitively by name;
 * unknown keys are ignored; a bad value of a known key is an error
 * "path:line: KEY: message". Absent coefficients keep the MF 5.2 defaults
 * (cm_tireMF52Defaults); FNOMIN and UNLOADED_RADIUS are required.
 *
 * The infofile form reads "AdamsPropertyFile" (relative to the tire file's
 * folder) first, then every coefficient given as "Prefix.KEY" (Long.PCX1,
 * Lat.PKY1, Scale.LMUX, ...) overrides it (spec 10.4.2: "parameters from
 * AdamsPropertyFile have lower priority"). Nothing here prints or exits. */
#ifndef CMSIM_TIR_H
#define CMSIM_TIR_H

#include <stddef.h>

#include "diag.h"
#include "infofile.h"
#include "tire/tire_mf52.h"

/* an ADAMS property file from memory / from disk. Returns 0, or -1 with the
 * messages in dg (the coefficients then hold whatever was read). */
int cmi_tirReadMem(const char* path, const char* text, size_t n, cmTireMF52Coef* c,
                   cmiDiag* dg);
int cmi_tirReadFile(const char* path, cmTireMF52Coef* c, cmiDiag* dg);

/* an open CarMaker-Tire-MF52 infofile: coefficients and model options
 * (Side, vMinSlip / vMinAlpha or StandStill.vMax). cfg may be NULL. */
int cmi_tirFromInfo(cmiFile* f, cmTireMF52Coef* c, cmTireMF52Cfg* cfg, cmiDiag* dg);

/* either kind, told apart by content (a .tir named file may hold an infofile) */
int cmi_tirLoad(const char* path, cmTireMF52Coef* c, cmTireMF52Cfg* cfg, cmiDiag* dg);

#endif
