/* forces.h - suspension force elements (spec chapter 4): spring, damper, buffer,
 * roll stabilizer of one axle. Each is a characteristic (scalar rate or table)
 * evaluated at the element's length or velocity from the kinematics (kc.h);
 * the equations of motion project the forces with dl/dq (Fig. 4.4, EQ 12).
 *
 * Sign convention (all four elements): F is the force the element exerts on
 * its two attachment points, positive when it pushes them apart (a compressed
 * spring, a push damper, the push buffer). Equivalently F = -dV/dl for an
 * element with potential V(l). The generalized force on a wheel coordinate q
 * is Q = F * dl/dq (EQ 12); with the default length l = -tz (dl/dq = -1) a
 * positive F pushes the wheel down, i.e. resists compression.
 *
 * Lengths: "if no ... length is parametrized, minus wheel compression tz is
 * used" (spec 4.2-4.5): cm_suspDefaultLength. Evaluation allocates nothing and
 * accepts a NULL element (no element: zero force, zero derivative).
 * docs/MODELS.md has the readings of the flattened equations. */
#ifndef CMSIM_FORCES_H
#define CMSIM_FORCES_H

#include <stddef.h>

typedef struct cmSpring cmSpring;     /* defined in spring.c etc. */
typedef struct cmDamper cmDamper;
typedef struct cmBuffer cmBuffer;
typedef struct cmStabi cmStabi;

/* a characteristic f: a table of n points (x strictly increasing, piecewise
 * linear, end segments extended) or, with n = 0, the line f(x) = rate * x */
typedef struct cmSuspChar {
  int n;                      /* table points; 0 = scalar rate form */
  const double* x;            /* (n) compression [m] or velocity [m/s] */
  const double* y;            /* (n) force [N] */
  double rate;                /* n = 0: [N/m] or [N s/m] */
} cmSuspChar;

cmSuspChar cm_suspRate(double rate);
cmSuspChar cm_suspTable(const double* x, const double* y, int n);

/* the element length when the kinematics has none: l = -tz, dl/dtz = -1 */
static inline double cm_suspDefaultLength(double tz) { return -tz; }

/* constructors copy f. Return 0, or -1 with a message in err (size nerr) and
 * *out = NULL: bad table point, non-finite number, out of memory */

/* EQ 5: F = amp * f(x*), x* = -(l - l0) = l0 - l */
int cm_springNew(const cmSuspChar* f, double amp, double l0, cmSpring** out,
                 char* err, size_t nerr);
/* EQ 6: push (ldot <= 0) and pull (ldot > 0) characteristics, both given in the
 * first quadrant (velocity >= 0, force >= 0); either may be NULL (no force) */
int cm_damperNew(const cmSuspChar* push, double ampPush, const cmSuspChar* pull,
                 double ampPull, cmDamper** out, char* err, size_t nerr);
/* EQ 7-8: push and pull buffers, first-quadrant compression -> force; tz0 is
 * the wheel compression where each engages (x0 = -tz0, the default length);
 * either characteristic may be NULL (no such buffer) */
int cm_bufferNew(const cmSuspChar* push, double ampPush, double tz0Push,
                 const cmSuspChar* pull, double ampPull, double tz0Pull, cmBuffer** out,
                 char* err, size_t nerr);
/* the relaxed lengths x0Push = lBuf(tz0Push), x0Pull = lBuf(tz0Pull) when the
 * kinematics parametrizes the buffer length (Fig. 4.10) */
void cm_bufferSetX0(cmBuffer* b, double x0Push, double x0Pull);

/* stabilizer definition (EQ 9 / EQ 10) */
typedef enum cmtStabiUnit {
  CM_STABI_NPM = 0,           /* c in N/m, x* a length difference (EQ 9) */
  CM_STABI_NMPRAD             /* c in Nm/rad, x* an angle difference (EQ 10) */
} cmtStabiUnit;

/* EQ 11: F_l = amp * c * x*, F_r = -F_l, x* = l_r - l_l. With CM_STABI_NMPRAD
 * and lever > 0 the lengths given to cm_stabiForce are metres at the wheel and
 * the bar angle is l / lever: c_eff = c / lever^2 [N/m]; lever = 0 means the
 * lengths are in the definition's unit (radians for Nm/rad). */
int cm_stabiNew(double c, double amp, cmtStabiUnit unit, double lever, cmStabi** out,
                char* err, size_t nerr);
/* EQ 14: c_Stabi = c_alt / 2 for a rate defined on x*_alt = x* / 2 (EQ 13) */
double cm_stabiRateFromAlt(double cAlt);
/* the effective rate k with F_l = k * (l_r - l_l) */
double cm_stabiRate(const cmStabi* s);

/* EQ 5: force [N] for the spring length l [m]; dFdl receives dF/dl (may be NULL) */
double cm_springForce(const cmSpring* s, double l, double* dFdl);
/* EQ 6: force [N] for the length rate ldot [m/s] (pull ldot > 0, push ldot <= 0);
 * dFdv receives dF/dldot (may be NULL) */
double cm_damperForce(const cmDamper* d, double ldot, double* dFdv);
/* EQ 7-8: push and pull buffers at length l; dFdl as for the spring */
double cm_bufferForce(const cmBuffer* b, double l, double* dFdl);
/* EQ 9-14: stabilizer forces on the left and right wheel for their stabi
 * lengths; jac (may be NULL) receives dFl/dll, dFl/dlr, dFr/dll, dFr/dlr */
void cm_stabiForce(const cmStabi* s, double lLeft, double lRight, double* fLeft, double* fRight,
                   double jac[4]);

void cm_springFree(cmSpring* s);
void cm_damperFree(cmDamper* d);
void cm_bufferFree(cmBuffer* b);
void cm_stabiFree(cmStabi* s);

#endif
