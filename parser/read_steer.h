/* read_steer.h - the steering system from a vehicle infofile (spec 7.2).
 *
 * Steering.Kind (required): Classic or GenAngle (-> Classic, steer by angle),
 * GenTorque (steer by torque, EQ 27-28); a trailing version ("GenAngle 1") is
 * accepted. Keys:
 *   Steering.Rack2StWhl  scalar [rad/m] or "Key:" table "angle [deg]  q [m]" (required)
 *   Steering.Ratio.Kind  Mapping (the table form) - optional
 *   Steering.Comment:
 *   GenTorque only: Steering.Wheel.I, .Wheel.d, .Rack.mass, .Rack.d, .Rack.travel,
 *   .Amplify (default 1), .SteerByTorque (must be 1)
 * Other kinds and other Steering.* keys are errors "path:line: key: ...". */
#ifndef CMSIM_READ_STEER_H
#define CMSIM_READ_STEER_H

#include "diag.h"
#include "infofile.h"
#include "steer/steer.h"

/* Returns 1 and *out built (free with cm_steerFree), or -1 with messages in dg
 * (*out empty) */
int cmi_steerRead(cmiFile* f, cmSteer* out, cmiDiag* dg);

#endif
