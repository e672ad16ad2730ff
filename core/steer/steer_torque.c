/* steer_torque.c - steer by torque with a stiff rack (spec 7.1.2, EQ 27-28).
 *
 * EQ 27: (m_L + m_R + m_H) q'' = F_L + F_R + F_H, integrated in the steering
 * wheel angle sigma (q = q(sigma), q' = i sigma', EQ 28: sigma'' = q'' / i):
 *   m   = Inert_L + Inert_R + Rack.mass + Wheel.I / i^2      (m_H reduced to the rack)
 *   F_H = (Amplify * T_H - Wheel.d * sigma') / i - Rack.d * q'
 * Damping is taken implicitly (stable for any dt); the rack stops at
 * +-Rack.travel with zero velocity. */
#include "steer/steer.h"

#include <math.h>

int cm_steerTorqueEval(cmSteer* s, cmSteerIF* sif, double dt) {
  if (!isfinite(sif->Ang) || !isfinite(sif->AngVel) || !isfinite(sif->Trq) ||
      !isfinite(sif->L.Frc) || !isfinite(sif->R.Frc) || !isfinite(sif->L.Inert) ||
      !isfinite(sif->R.Inert) || !isfinite(dt))
    return -1;
  double i;
  (void)cm_steerRack(s, sif->Ang, &i);
  double fext = sif->L.Frc + sif->R.Frc;
  double w = sif->AngVel, acc = 0.0;
  if (dt > 0.0) {
    double m = sif->L.Inert + sif->R.Inert + s->rackMass + s->wheelI / (i * i);
    double a = (fext + s->amplify * sif->Trq / i) / (m * i);    /* EQ 27 / i = EQ 28 */
    double c = (s->wheelD / (i * i) + s->rackD) / m;
    double wn = (w + dt * a) / (1.0 + dt * c);
    double ang = sif->Ang + dt * wn;
    if (ang > s->angHi || ang < s->angLo) {
      ang = ang > s->angHi ? s->angHi : s->angLo;
      wn = 0.0;
    }
    acc = (wn - w) / dt;
    w = wn;
    sif->Ang = ang;
  }
  double q = cm_steerRack(s, sif->Ang, &i);
  sif->SteerBy = CMS_STEERBY_TORQUE;
  sif->AngVel = w;
  sif->AngAcc = acc;
  cmSteerIFLR* side[2] = {&sif->L, &sif->R};
  for (int k = 0; k < 2; k++) {
    side[k]->q = q;
    side[k]->qp = i * w;
    side[k]->qpp = i * acc;
    side[k]->iSteer2q = i;
  }
  sif->TrqStatic = i * fext;                                    /* T_H,S, Fig. 7.2 */
  return 0;
}
