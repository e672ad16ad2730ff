/* params.h - read a kind's declared parameters (core/model.h cmParam) from an infofile.
 *
 * The one place where model parameters meet text: each key is read with its
 * count of values, checked against its range in file units, converted to SI
 * with fac2si and stored in declaration order. Kind code gets numbers only. */
#ifndef CMSIM_PARAMS_H
#define CMSIM_PARAMS_H

#include "infofile.h"
#include "model.h"

/* the number of doubles the table needs (the sum of the counts) */
int cmi_paramCount(const cmParam* p, int np);

/* read p[0..np) with keys "<prefix><key>" (prefix may be ""); prm receives
 * cmi_paramCount doubles. Absent keys take their default; a NaN default means
 * required. Returns 0, or -1 with every problem in dg. */
int cmi_readParams(cmiFile* f, const char* prefix, const cmParam* p, int np, double* prm,
                   cmiDiag* dg);

#endif
