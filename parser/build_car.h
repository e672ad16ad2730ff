/* build_car.h - a cmCar (core/vehicle/vhcl_car.h) from its files: the vehicle
 * infofile, the TestRun (loads, tires, environment, initial speed), the tire files.
 *
 * Conventions (docs/MODELS.md "Vehicle"): Fr1 coincides with the design frame
 * FrD of the file (x forward, y left, z up); RefPointInputSystem is read but
 * only a zero offset is supported yet. */
#ifndef CMSIM_BUILD_CAR_H
#define CMSIM_BUILD_CAR_H

#include "infofile.h"
#include "override.h"
#include "project.h"
#include "vehicle/vhcl_car.h"

/* veh: the vehicle file, tr: the TestRun (both with -D applied); dt: the step.
 * Returns 0 and *out, or -1 with every problem in dg. */
int cmi_buildCar(cmiFile* veh, cmiFile* tr, const cmiProject* proj, const cmiOverrides* ov,
                 double dt, cmCar** out, cmiDiag* dg);

#endif
