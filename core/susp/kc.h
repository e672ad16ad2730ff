/* kc.h - suspension kinematics and compliance of one wheel (spec chapter 5).
 *
 * The chain of models of one suspension side (SuspF/SuspR, left/right) is
 * evaluated at the generalized coordinates q0 (wheel compression [m]) and q1
 * (steering: rack travel [m]; twist-beam rear axles: compression of the opposite
 * wheel), and, for the compliance models, the wheel forces. Results superimpose
 * in model order (EQ 16): all kinematics models, then all compliance models.
 * Everything the equations of motion need comes out analytically: the pose of
 * the wheel carrier relative to its design position and its partial derivatives
 * (the "free directions of motion" of Fig. 5.8), and the force element lengths
 * with their derivatives. Evaluation allocates nothing.
 *
 * A chain holds the models valid for its wheel only, with parameters already
 * projected onto that wheel (InputSide -> wheel side, docs/MODELS.md). */
#ifndef CMSIM_KC_H
#define CMSIM_KC_H

#define CM_KC_MAXMODEL 8

/* component lengths, index into l[] */
enum { CM_KC_LSPRING = 0, CM_KC_LDAMP, CM_KC_LBUF, CM_KC_LSTABI, CM_KC_NLEN };

typedef struct cmKcOut {
  double t[3];                /* carrier translation tx ty tz [m], Fr1, from design position */
  double r[3];                /* carrier rotation rx ry rz [rad], cardan Z-X-Y */
  double dt[2][3];            /* dt/dq0, dt/dq1 */
  double dr[2][3];            /* dr/dq0, dr/dq1 */
  double l[CM_KC_NLEN];       /* lSpring lDamp lBuf lStabi [m] (or as parametrized) */
  double dl[2][CM_KC_NLEN];   /* dl/dq0, dl/dq1 */
} cmKcOut;

/* wheel forces and torques the compliance models respond to, in Fr1 at the wheel
 * centre: Fx Fy Fz Mx My Mz [N, Nm]; the same of the opposite wheel (fo, mo, in
 * Fr1 also for the Fr2 models); the damper forces of this and the opposite wheel */
typedef struct cmKcLoad {
  double f[3], m[3];
  double fo[3], mo[3];
  double fDamp, fDampOpp;
} cmKcLoad;

typedef struct cmKcModel cmKcModel;   /* defined in kc_impl.h: one model of the chain */

typedef struct cmKcChain {
  int nkin, ncom;
  cmKcModel* kin[CM_KC_MAXMODEL];
  cmKcModel* com[CM_KC_MAXMODEL];
  /* cm_kcPrepare (0 = not prepared): a chain of one Linear (1) / Linear2D (2) model whose
   * signs are +-1 keeps the model's constant derivatives (in pre) and its coefficients with
   * the signs applied (pk: s k0, s k1, s q1s k2 per quantity); cm_kcEval then forms only the
   * values. Zeroed by the reader; a chain changed after cm_kcPrepare must call it again */
  int prep;
  int q1zero;                 /* Linear2D: at q1 = 0 the Linear path gives the same bits */
  double pk[3][10];
  cmKcOut pre;
} cmKcChain;

/* q0, q1 -> out; load may be NULL (compliance models then add nothing).
 * 0, or -1 if a model failed (out then holds zeros) */
int cm_kcEval(const cmKcChain* c, double q0, double q1, const cmKcLoad* load, cmKcOut* out);
/* the values alone (t, r, l) of a prepared chain without compliance models (prep != 0,
 * ncom == 0), the same bits as cm_kcEval's; the derivatives in out are left as they are:
 * those a cm_kcEval of this chain wrote there before (constant for such a chain). 0, or -1
 * (out untouched) for any other chain */
int cm_kcEvalValues(const cmKcChain* c, double q0, double q1, cmKcOut* out);
void cm_kcFree(cmKcChain* c);
/* after the chain is complete (cmi_kcRead calls it): the constant parts of the common chain
 * computed once (see prep above); the same bits from cm_kcEval either way */
void cm_kcPrepare(cmKcChain* c);

/* the joint rotation Z-X-Y (spec 5.2): A = Rz(rz) Rx(rx) Ry(ry) maps Fr2 components
 * to Fr1; r = {rx, ry, rz}. dA (may be NULL) receives dA/drx, dA/dry, dA/drz. */
void cm_kcRotZXY(const double r[3], double A[3][3], double dA[3][3][3]);

#endif
