/* override.h - "-D [CLASS:]KEY=VALUE" and "-D '$Name=VALUE'" overrides.
 *
 * CLASS names the file the key belongs to: none = the TestRun, "Vehicle",
 * "Trailer", "Road", "Tire.N" (N = 0..7). An override of a key that no file
 * defines adds the key. */
#ifndef CMSIM_OVERRIDE_H
#define CMSIM_OVERRIDE_H

#include <stddef.h>

#include "infofile.h"

#define CMI_MAXOVR 256

typedef struct cmiOverride {
  char cls[16];               /* "" = TestRun */
  char* key;                  /* NULL for a named value */
  char* name;                 /* named value without '$', or NULL */
  char* value;
} cmiOverride;

typedef struct cmiOverrides {
  int n;
  cmiOverride o[CMI_MAXOVR];
  int nnamed;                 /* the named values as a cmiNameSet */
  const char* nname[CMI_MAXOVR];
  const char* nvalue[CMI_MAXOVR];
  cmiNameSet names;
} cmiOverrides;

void cmi_ovrInit(cmiOverrides* ov);
void cmi_ovrFree(cmiOverrides* ov);
/* parse one -D argument; returns 0, or -1 with a message in err */
int cmi_ovrAdd(cmiOverrides* ov, const char* arg, char* err, size_t nerr);
/* apply the key overrides of class cls and all named values to f */
int cmi_ovrApply(const cmiOverrides* ov, const char* cls, cmiFile* f, cmiDiag* dg);

#endif
