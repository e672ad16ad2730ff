/* outquant.h - Data/Config/OutputQuantities in both real formats, and -q @FILE lists.
 *
 * Old style (CM 5, 6): a plain list, one quantity name or glob per line, '#'
 * comments. New style (CM 8+): an infofile "CarMaker-OutputQuantities 1" with
 * DStore.Quantities.fast/normal/slow blocks and DStore.dt.fast/normal/slow.
 * cmsim writes one result file on one time base: all listed quantities at the
 * step of the fastest non-empty group. */
#ifndef CMSIM_OUTQUANT_H
#define CMSIM_OUTQUANT_H

#include "diag.h"

typedef struct cmiOutSel {
  char** pattern;             /* names and globs in file order (npattern) */
  int npattern;
  double dtout;               /* output step from the file [s]; 0 = not given */
  char format[16];            /* DStore.Format ("" = not given) */
} cmiOutSel;

/* read either format (or a plain -q @FILE list); 0, or -1 with messages in dg */
int cmi_readOutQuant(const char* path, cmiOutSel* out, cmiDiag* dg);
/* append one pattern (copied); 0 or -1 on out of memory */
int cmi_outSelAdd(cmiOutSel* s, const char* pattern);
void cmi_outSelFree(cmiOutSel* s);

#endif
