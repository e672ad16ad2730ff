/* aero.h - aerodynamic wind loads, spec chapter 6, model "Coeff6x1" (EQ 24-25).
 *
 * Frames (docs/MODELS.md has the figure):
 *   SAE J1594 (spec 6.1): X forward, Y right, Z down, origin at Aero.pos.
 *   Fr1 / FrD (cmsim):    x forward, y left,  z up (Aero.pos is given in FrD,
 *                         whose axes are parallel to Fr1 in design position).
 *   SAE -> Fr1 is the half turn about x: (x, y, z)_1 = (X, -Y, -Z)_SAE, for
 *   forces and moments alike (a proper rotation keeps moments as vectors).
 *
 * Input is the resultant air flow vres: the velocity of the air relative to the
 * vehicle at Aero.pos in Fr1 (wind velocity minus vehicle velocity; driving
 * forward in still air vres.x < 0). As spec 12.2.3 Car.Aero.tau defines it:
 *   tau = atan(-vres.y / -vres.x) = atan2(-vres.y, -vres.x)
 * so tau = 0 with the air coming from the front and tau > 0 with air coming from
 * the front left (spec 6.1). v_inf is the horizontal speed |(vres.x, vres.y)|
 * (spec 12.2.3: "horizontal components of resultant wind flow").
 *
 * The coefficient table has 7 columns tau [deg], cD cS cL cRM cPM cYM. It is
 * evaluated with its end rows held outside its range (no wrap: tau never leaves
 * [-180, 180], and a table that covers less, e.g. -5..5 deg, keeps its end rows).
 * Evaluation never allocates. */
#ifndef CMSIM_AERO_H
#define CMSIM_AERO_H

#include <stddef.h>

#include "util/table.h"

enum { CMA_CD = 0, CMA_CS, CMA_CL, CMA_CRM, CMA_CPM, CMA_CYM, CMA_NCOEFF };

typedef struct cmAero {
  double pos[3];              /* Aero.pos: origin of the SAE frame, FrD [m] */
  double marker[3];           /* Aero.Marker.pos, FrD [m] (wind machine trigger; kept only) */
  double area;                /* Aero.Ax: reference area A [m^2] */
  double lref;                /* Aero.lReference: reference length l [m] */
  cmuLut1 c[CMA_NCOEFF];      /* coefficient over tau [deg] */
  int oneX;                   /* 1: the six tables have the same tau points (cm_aeroInit) */
} cmAero;

typedef struct cmAeroOut {
  double frc[3];              /* force on the vehicle, Fr1 [N] */
  double trq[3];              /* moment about Aero.pos, Fr1 [Nm] */
  double tau;                 /* flow angle [rad], in [-pi, pi] */
  double vinf;                /* v_inf [m/s] */
  double coef[CMA_NCOEFF];    /* the interpolated coefficients */
  double sae[6];              /* F_D F_S F_L [N], M_RM M_PM M_YM [Nm] as in EQ 24-25 */
  int hint[CMA_NCOEFF];       /* table interval cache; keep between calls (any value works) */
} cmAeroOut;

/* build from a 7-column row-major table tab[nrow * 7] (tau strictly increasing).
 * Returns 0, or -1 with a reason in msg: area or lref not finite / negative,
 * no rows, tau not increasing (msg names the 0-based row), out of memory.
 * On failure *a is empty (safe to free). */
int cm_aeroInit(cmAero* a, const double pos[3], double area, double lref, const double* tab,
                int nrow, char* msg, size_t nmsg);
void cm_aeroFree(cmAero* a);

/* EQ 24-25 for the air flow vres [m/s] (Fr1, see above) and air density rho
 * [kg/m^3]; out->hint is read and updated. Zero flow gives zero loads, tau = 0. */
void cm_aeroEval(const cmAero* a, const double vres[3], double rho, cmAeroOut* out);

/* the same for the equations of motion (a vehicle's aero hook): vair the air's velocity
 * relative to the vehicle, Fr1 (vres = -vair); F, M the force and its moment about the Fr1
 * origin (the moment moved from Aero.pos) */
void cm_aeroEvalFr1(const cmAero* a, const double vair[3], double rho, cmAeroOut* out, double F[3],
                    double M[3]);

/* SAE J1594 loads (F_D, F_S, F_L, M_RM, M_PM, M_YM) to Fr1 force and moment */
void cm_aeroSaeToFr1(const double sae[6], double frc[3], double trq[3]);

/* the moment of the same load about another point: trqTo = trq + (from - to) x frc;
 * from and to in any frame with axes parallel to Fr1 (FrD, Fr1) */
void cm_aeroMoveTrq(const double frc[3], const double trq[3], const double from[3],
                    const double to[3], double trqTo[3]);

#endif
