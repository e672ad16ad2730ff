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

/* mass geometry shared with the trailer: a body with inertia I about its own centre */
typedef struct cmiPart {
  double m, p[3], I[3][3];
} cmiPart;
/* key = "Ixx Iyy Izz" or "Ixx Iyy Izz Ixy Ixz Iyz": 1 read, 0 absent (I zero), -1 error */
int cmi_readInertia(cmiFile* f, const char* key, double I[3][3], cmiDiag* dg);
/* <fmt>.N.mass/.pos/.I for N = 0..9 with a mass != 0, appended to parts: 0 or -1 */
int cmi_readLoads(cmiFile* f, const char* fmt, cmiPart* parts, int* np, int max, cmiDiag* dg);
/* total mass, centre and inertia about it (parallel axis theorem) */
void cmi_combineParts(const cmiPart* p, int n, cmiPart* out);

/* one wheel's tire (used by the car and the trailer): pointers into the owner's arrays */
typedef struct cmiWheelTire {
  int* tkind;                 /* 0 MF 5.2, 1 RT-Tire owning its tables, 2 sharing */
  cmTireMF52Coef* tcoef;
  cmTireMF52* tire;
  cmTireRTPar* trtp;
  cmTireRT* trt;
} cmiWheelTire;

/* read the tire file at path into w: 0 or -1 (dg) */
int cmi_wheelTireLoad(cmiWheelTire* w, const char* path, cmiDiag* dg);
/* k takes j's tire (read from the same file) */
void cmi_wheelTireShare(cmiWheelTire* k, const cmiWheelTire* j);
/* the loaded tire w mounted on side (CM_TIRE_LEFT/RIGHT: the model mirrors one fitted for the
 * other): its radius, radial stiffness and damping into wp; -1 (dg, at path) without a
 * positive radius and stiffness */
int cmi_wheelTireMount(cmiWheelTire* w, int side, cmVhclWheelPrm* wp, const char* path, cmiDiag* dg);

#endif
