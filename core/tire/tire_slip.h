/* tire_slip.h - what every tire kind computes the same way: slip from the contact-point
 * velocity (spec 10.4.5, EQ 101-106, with the low-speed floors), the first-order
 * relaxation of the tread deformations (EQ 190/191, implicit Euler), and the mirroring of
 * the outputs of a tire fitted for the other side. Used by tire_mf52.c and tire_rt.c. */
#ifndef CMSIM_TIRE_SLIP_H
#define CMSIM_TIRE_SLIP_H

#include "tire/tire.h"

#define CM_TIRE_VFLOOR 1e-3   /* smallest |Vcx| floor accepted from the options [m/s] */
#define CM_TIRE_MAXSLIP 10.0  /* relaxation states are held within |kappa'|, |tan alpha'| <= this */

typedef struct cmTireSlip {
  double vx, vy;              /* contact-point velocity, lateral mirrored by m [m/s] */
  double ax;                  /* |Vcx| [m/s] */
  double vmk, vma;            /* the floors in force for kappa and alpha [m/s] */
  double vr;                  /* rolling speed Re * omega, EQ 106 [m/s] */
  double vsx, vsy;            /* slip velocities, EQ 101 / EQ 103 [m/s] */
  double kappa, alpha;        /* steady-state slips, EQ 102 / EQ 104-105 */
  double tanAlpha;            /* tan alpha, the argument of the atan of EQ 104 */
} cmTireSlip;

/* m = -1 mirrors a tire fitted for the other side, re the effective rolling radius */
void cm_tireSlip(const cmTireIn* in, double m, double re, double vMinSlip, double vMinAlpha,
                 cmTireSlip* s);

/* EQ 190 sigma du/dt + |Vcx| u = -sigma Vsx: the new u after a step h */
double cm_tireLagLong(double u, double vsx, double ax, double sigma, double h);
/* EQ 191 sigma dv/dt + |Vcx| v = sigma Vsy: the new v after a step h */
double cm_tireLagLat(double v, double vsy, double ax, double sigma, double h);

/* low-speed damping of the longitudinal tread deformation (cmsim, not in the spec):
 * EQ 190 damps the deformation with |Vcx|/sigma only, which vanishes at rest, so a braked
 * car would rock on its tires forever. Below vlow the deformation rate adds
 * CM_TIRE_TAULOW du/dt to the deflection (a damper parallel to the tread spring), fading
 * out linearly at vlow. Returns the slip kappa' = u/sigma (EQ 194) with that term; u0 is
 * the deformation before the step h. */
#define CM_TIRE_TAULOW 0.05   /* [s] */
double cm_tireKappaLag(double u, double u0, double sigma, double ax, double vlow, double h);
/* d kappa'/d omega of that step (cm_tireLagLong, then cm_tireKappaLag) below vlow, 0 at and
 * above it. The damping term makes the tread's answer to the spin stiff at rest: a spin step
 * explicit in the tire force is unstable once h re^2 Kxk TAULOW / (sigma I) > 2 (a trailer's
 * 0.8 kg m^2 wheel: ~3, its spin alternated and doubled each step); the spin integrators
 * (vhcl_eom.c, the powertrain's dTauTire) take this slope implicitly. Above vlow the explicit
 * step is stable (the lag alone: h^2 re^2 Kxk / (sigma I) ~ 0.05). */
double cm_tireKappaLagDOm(double re, double sigma, double ax, double vlow, double h);
/* the force's slope dFx/dkappa' to go with it: the initial slope k0 (Kxk) in the linear
 * range, max(|Fx|, fpeak) / |kappa'| once the tire slides (a secant: there the explicit step
 * is stable, and k0 would act as a false spin inertia at a launch). fpeak (~ mu Fz) rather
 * than Fx alone: with force offsets Fx passes zero at a kappa' != 0, where a secant through
 * the origin would vanish - the step went explicit and burst in a growing alternation. */
double cm_tireSlopeLow(double fx, double kappa, double k0, double fpeak);

/* the interface outputs of the slip, and the lateral outputs mirrored back by m */
void cm_tireSlipOut(const cmTireSlip* s, double m, double re, double u, double v, cmTireOut* out);

#endif
