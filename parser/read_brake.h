/* read_brake.h - the brake system from a vehicle infofile (spec 9.3, 9.5, 9.6).
 *
 * Selection:
 *   Brake.FName or Brake.System.FName = <name>  -> Data/Misc/<name>, whose FileIdent
 *       "CarMaker-Brake-HydESP 3" selects HydESP (Brake.Kind is then not used)
 *   Brake.Kind = PresDistrib                    -> spec keys Brake.pMC_based_on,
 *       Brake.PedalPos2pMC, Brake.PedalForce2pMC, Brake.Pedal2PedalFrc, Brake.pWB2Trq
 *   Brake.Kind = Hyd 1 + Brake.System.Kind = PresDistrib <v>  -> the corpus keys
 *       Brake.System.pMC_based_on (PedalAct|PedalPos|PedalForce), .PedalAct2pMC,
 *       .PedalForce2pMC, .Pedal2PedalFrc, .tResp, .tBuildUp, .pWB2Trq
 * Common: Brake.Torque.Amplify (or Brake.TorqueAmplify; default 1 1 1 1), parking
 * brake Brake.Park.Trq_max (or Brake.System.Park.Torque_max, Brake.Park.Torque_max,
 * Brake.HandTorque.Value; default 0). Brake.Control.Kind/Mode are read; a mode other
 * than NoController/NoRegeneration is a warning (no brake controller in cmsim).
 * Other kinds and unread Brake.* keys are errors "path:line: key: ...". */
#ifndef CMSIM_READ_BRAKE_H
#define CMSIM_READ_BRAKE_H

#include "brake/brake.h"
#include "diag.h"
#include "infofile.h"
#include "project.h"

/* Returns 1 and *out built (free with cm_brakeFree), 0 if the vehicle has no
 * Brake.Kind / Brake.FName (no brake, *out empty), -1 with messages in dg.
 * proj may be NULL (then a Brake.FName cannot be resolved). */
int cmi_brakeRead(cmiFile* veh, const cmiProject* proj, cmBrake* out, cmiDiag* dg);

/* the HydESP parameter file (already read) into p (defaults first). 0 or -1 */
int cmi_brakeHydRead(cmiFile* f, cmBrakeHydPar* p, cmiDiag* dg);

#endif
