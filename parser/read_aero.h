/* read_aero.h - aerodynamics from a vehicle infofile (spec 6.2-6.3) and the air
 * of the TestRun environment (Env.*, FORMATS.md).
 *
 * Vehicle keys (Aero.Kind = Coeff6x1 [version]):
 *   Aero.pos (required), Aero.Ax (required), Aero.Coeff: (required, 7 columns),
 *   Aero.lReference (default: the wheelbase), Aero.Marker.pos / AeroMarker.pos
 *   (default Aero.pos), Aero.Crosswind.Kind (Step or Linear: accepted, the wind
 *   machine is not modelled), Aero.Comment:.
 * Any other Aero.* key, or another kind, is an error
 *   "path:line: key: kind 'X' is not supported (supported: Coeff6x1)". */
#ifndef CMSIM_READ_AERO_H
#define CMSIM_READ_AERO_H

#include "aero/aero.h"
#include "diag.h"
#include "infofile.h"

/* wheelbase [m] for the lReference default; <= 0: taken from the x of
 * Wheel.fl.pos minus Wheel.rl.pos when the file has both, else an error if
 * Aero.lReference is absent. Returns 1 read (*out built, free with
 * cm_aeroFree), 0 no Aero.Kind (no aerodynamics, *out empty), -1 error. */
int cmi_aeroRead(cmiFile* f, double wheelbase, cmAero* out, cmiDiag* dg);

typedef enum cmitWind { CMI_WIND_NONE = 0 } cmitWind;

typedef struct cmiAeroEnv {
  double rho;                 /* Env.AirDensity [kg/m^3], default 1.205 */
  cmitWind wind;              /* Env.Wind.Kind: only "none" */
  double windVel;             /* Env.Wind.Velocity [m/s] (read, unused with none) */
  double windAngle;           /* Env.Wind.Angle (read, unused with none) */
} cmiAeroEnv;

/* from a TestRun; absent keys give the defaults. Returns 0 or -1 (dg). */
int cmi_aeroEnvRead(cmiFile* tr, cmiAeroEnv* env, cmiDiag* dg);

/* the wind velocity in Fr0 [m/s] for env (zero for "none") */
void cmi_aeroEnvWind(const cmiAeroEnv* env, double wind[3]);

#endif
