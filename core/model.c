/* model.c - the built-in family table and lookups */
#include "model.h"

#include <stdio.h>
#include <string.h>

#include "drivman/dm_inputs.h"
#include "traffic/traffic_model.h"
#include "vehicle/vhcl_car.h"

/* one row per model family; the model issues add theirs here */
const cmFamily* const cm_families[] = {
    &cm_familyDrivMan,
    &cm_familyVehicle,
    &cm_familyTraffic,
    NULL,
};

const cmKind* cm_findKind(const cmFamily* fam, const char* name, char* known, size_t nknown) {
  size_t n = 0;
  if (nknown) known[0] = '\0';
  for (const cmKind* const* k = fam->kinds; *k; k++) {
    if (strcmp((*k)->name, name) == 0) return *k;
    if (nknown && n < nknown) {
      int w = snprintf(known + n, nknown - n, "%s%s", n ? ", " : "", (*k)->name);
      if (w > 0) n += (size_t)w;
    }
  }
  return NULL;
}

const cmFamily* cm_findFamily(const cmFamily* const* fams, const char* name) {
  for (; fams && *fams; fams++)
    if (strcmp((*fams)->name, name) == 0) return *fams;
  return NULL;
}
