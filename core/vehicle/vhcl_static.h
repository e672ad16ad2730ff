/* vhcl_static.h - the car's static equilibrium before t = 0, by Newton's method on the
 * coordinates gravity loads (body height, roll, pitch, the four wheel compressions); the
 * same for a car and its trailer together, and the tread pre-stress of one tire.
 * Replaces most of the damped settling (cm_vhclSettle), which then only damps the
 * horizontal motion the tire offsets cause. */
#ifndef CMSIM_VHCL_STATIC_H
#define CMSIM_VHCL_STATIC_H

#include "vehicle/vhcl_eom.h"

/* all speeds set to zero; Newton until every loaded generalized force is below
 * tol * (total weight). Returns the iterations taken, or -1 (no convergence in maxit, a
 * singular Jacobian, or a hook failed). */
int cm_vhclStatic(cmVhcl* c, int maxit, double tol);

/* two bodies joined by a coupling (a car and its trailer): couple(ud) sets both bodies'
 * external forces (in.ext*) from both positions; it is called before each evaluation.
 * Newton on the loaded coordinates of both bodies together (a body with two wheels has
 * five; the second body also along its x and y, which the coupling holds), until every
 * one of them is below tol * (the total weight of both), with one Jacobian as long as it
 * serves. Then hold(ud) (may be NULL), called at the converged state just evaluated, may
 * change what the positions do not carry (the treads' horizontal forces) and return 1 for
 * another Newton pass (at most 8), 0 when done, -1 on failure. All speeds set to zero;
 * returns the iterations taken, or -1 as cm_vhclStatic. */
typedef void (*cmVhclCouple)(void* ud);
typedef int (*cmVhclHold)(void* ud);
int cm_vhclStaticPair(cmVhcl* a, cmVhcl* b, cmVhclCouple couple, cmVhclHold hold, void* ud, int maxit,
                      double tol);

/* tire k's tread deformation states (st[0] longitudinal, st[1] lateral, those of its
 * model) set so that its forces at rest (o.tin[k], FrH) are target[0], target[1] within
 * tol [N]; a deformation never beyond 5 cm. The contact input is the last evaluation's. */
void cm_vhclTreadHold(cmVhcl* c, int k, double* const st[2], const double target[2], double tol);

#endif
