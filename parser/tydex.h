/* tydex.h - Tydex 1.3 tire measurement files (.tdx) and their import as an
 * RT-Tire infofile (spec 10.3.2, FORMATS.md d.6).
 *
 * Layout: sections "**HEADER", "**COMMENTS", "**CONSTANTS", "**MODELPARAMETERS",
 * "**MEASURCHANNELS", "**MEASURDATA" (channel/data pairs may repeat), "**END".
 * Lines starting with '!' are comments (the ruler lines too: real files put
 * 9-dash rulers over 8-column keys, so rulers do not move columns). Fixed columns:
 * key 1-10, comment 11-40, unit 41-50, value 51-; a token that straddles a
 * boundary belongs to the field it starts in (files one column off). MEASURCHANNELS rows give
 * "factor offset1 offset2" in the value columns (defaults 1 0 0); MEASURDATA is a
 * whitespace matrix, one column per channel, "NOTAVAIL" for a missing value.
 *
 * Values are converted to SI on reading: physical = factor * (measured + offset1)
 * + offset2, then the unit (mm, inch, deg, %, bar, km/h, ...). Temperatures
 * ("deg C") are kept in deg C. Nothing here prints or exits. */
#ifndef CMSIM_TYDEX_H
#define CMSIM_TYDEX_H

#include <stddef.h>
#include <stdio.h>

#include "diag.h"

typedef enum cmitTdxSect {
  CMI_TDX_NONE = 0,
  CMI_TDX_HEADER,
  CMI_TDX_COMMENTS,
  CMI_TDX_CONSTANTS,
  CMI_TDX_MODELPARAMETERS,
  CMI_TDX_MEASURCHANNELS,
  CMI_TDX_MEASURDATA,
  CMI_TDX_OTHER,            /* a section this reader does not know: skipped */
  CMI_TDX_END
} cmitTdxSect;

/* one "KEY comment unit value" line of HEADER, CONSTANTS or MODELPARAMETERS */
typedef struct cmiTdxItem {
  cmitTdxSect sect;
  char key[16];
  char unit[16];
  char* value;              /* the value columns, trimmed ("" if none) */
  int line;
  int isnum;                /* value is one number: num holds it in SI */
  int notavail;             /* value is NOTAVAIL */
  double num;
} cmiTdxItem;

typedef struct cmiTdxChannel {
  char key[16];
  char unit[16];
  double factor, offset1, offset2;
  double si;                /* unit scale to SI */
  int line;
} cmiTdxChannel;

/* one MEASURCHANNELS / MEASURDATA pair */
typedef struct cmiTdxBlock {
  int nch;
  cmiTdxChannel* ch;
  int nrow;
  double* v;                /* nrow x nch, row-major, physical SI values, NAN = NOTAVAIL */
  int line;                 /* of the **MEASURDATA line */
} cmiTdxBlock;

typedef struct cmiTydex {
  int nitem;
  cmiTdxItem* item;
  int nblock;
  cmiTdxBlock* block;
  int ncomment;
  char** comment;           /* the **COMMENTS lines without the leading "! " */
} cmiTydex;

/* parse a Tydex text; path is used in messages only. Returns 0, or -1 with the
 * errors in dg ("path:line: message"); t must be freed with cmi_tdxFree either way. */
int cmi_tdxReadMem(const char* path, const char* text, size_t n, cmiTydex* t, cmiDiag* dg);
int cmi_tdxReadFile(const char* path, cmiTydex* t, cmiDiag* dg);
void cmi_tdxFree(cmiTydex* t);

/* the item KEY of a section (CMI_TDX_NONE: any section), or NULL */
const cmiTdxItem* cmi_tdxFind(const cmiTydex* t, cmitTdxSect s, const char* key);
/* the column of channel key in a block, or -1 */
int cmi_tdxChannel(const cmiTdxBlock* b, const char* key);
/* scale of a Tydex unit to SI; 0 if known, -1 if not (*scale then 1) */
int cmi_tdxUnitSI(const char* unit, double* scale);

/* import options */
typedef struct cmiTdxImport {
  const char* source;       /* Tydex file name for the Description ("" none) */
  const char* createArgs;   /* the CreateArgs value, NULL to omit */
  const char* creator;      /* FileCreator value */
} cmiTdxImport;

/* write the RT-Tire infofile ("CarMaker-Tire-RTTire 3"): the model parameters of
 * 10.3.2, the dimensions from CONSTANTS and the characteristic tables
 *   LongFrc.Data:  rows "Fz kappa Fx"   [N - N]
 *   SideFrc.Data:  rows "Fz alpha Fy"   [N rad N]
 *   AlignTrq.Data: rows "Fz alpha Mz"   [N rad Nm]
 * built from the measured channels (pure slip, zero inclination rows only,
 * sorted by Fz then slip). Returns 0, or -1 with messages in dg (nothing useful
 * has been written then). Warnings go to dg as well. */
int cmi_tdxWriteRTTire(const cmiTydex* t, const cmiTdxImport* opt, FILE* out, cmiDiag* dg,
                       const char* path);

#endif
