/* read_pt.h - PowerTrain.* of a vehicle infofile (spec 8.2-8.5, FORMATS.md (c)).
 *
 * Both spellings are read where the meaning is the same: the spec's
 *   PowerTrain.Kind = GenFront | GenRear, PowerTrain.ET.*
 * and the corpus'
 *   PowerTrain.Kind = Generic 1 with PowerTrain.DL.Kind = GenFront 1 | GenRear 1,
 *   PowerTrain.Engine.*.
 * Engine: Kind = Mapping with Mapping.Kind = DragFullLoad (DragPower:, FullLoadPower:,
 *   their .Amplify, Exponent) or linear2D (Mapping.Data:, Mapping.Amplify); I (required),
 *   nIdle [rpm], rotvOff [rpm] (stall speed), Starter.Trq, Starter.rotvOff [rpm], TrqKl15Off.
 * Clutch: Kind = Manual: I_in, I_out, ConnectPos, DisconnectPos, Trq_max (both limits),
 *   Trq_max_fric, Trq_max_kd, d_fric [Nm/(deg/s)], k_FP [Nm/deg], d_FP [Nm s/deg] (converted
 *   to rad), the corpus' c [Nm/rad] (the stiffness k_FP) with c.Kind = Linear.
 * GearBox: Kind = Manual: I_in, I_out, iForwardGears, iBackwardGears, nFit.
 * Differential of the driven axle: PowerTrain.DL.FDiff.* / RDiff.*: i (or PowerTrain.DL.
 *   iDiff_mean), I_in, I_out, I_Cage, Cpl.Kind empty; PowerTrain.DriveLine.I_in.
 * Read and not modelled (a warning): GearBox/Diff efficiencies (Eta*), Clutch.slope;
 * silently accepted: body mountings, fuel, tank, turbo, build-up, crankshaft keys.
 * Other kinds: "path:line: key: kind 'X' is not supported (supported: ...)"; any other
 * PowerTrain.{Engine,ET,Clutch,GearBox,DL,DriveLine}.* key is an error. */
#ifndef CMSIM_READ_PT_H
#define CMSIM_READ_PT_H

#include "diag.h"
#include "infofile.h"
#include "powertrain/pt.h"

/* 1 read (*out owns tables: hand to cm_ptInit, or free with cm_ptEngineFree), 0 no
 * PowerTrain.Kind (or Kind = none: no powertrain), -1 error (messages in dg, *out empty) */
int cmi_ptRead(cmiFile* f, cmPtPrm* out, cmiDiag* dg);

#endif
