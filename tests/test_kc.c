/* test_kc.c - suspension kinematics and compliance (spec chapter 5) and its reader.
 *
 * Expected numbers are worked out by hand from EQ 17-22 and written as literals;
 * the right-wheel numbers use the mirroring rule of docs/MODELS.md (Fig. 5.2-5.5:
 * ty, rx, rz change sign; q1 = rack travel changes sign). Derivatives are checked
 * against central differences. The corpus walk reads ../shared/corpus/carmaker
 * (CMSIM_CORPUS overrides). */
#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "read_kc.h"
#include "susp/kc_impl.h"
#include "test.h"

static const char* envOr(const char* name, const char* def) {
  const char* v = getenv(name);
  return v && *v ? v : def;
}

static cmiFile* memFile(const char* text, cmiDiag* dg) {
  cmiFile* f = NULL;
  cmi_diagInit(dg);
  if (cmi_readMem("kc.test", text, strlen(text), dg, &f) != 0) return NULL;
  return f;
}

/* all ten outputs in Data.Name order */
static void flat(const cmKcOut* o, double v[CM_KC_NQ], double dv[2][CM_KC_NQ]) {
  for (int i = 0; i < 3; i++) {
    v[i] = o->t[i], v[3 + i] = o->r[i];
    for (int k = 0; k < 2; k++) dv[k][i] = o->dt[k][i], dv[k][3 + i] = o->dr[k][i];
  }
  for (int i = 0; i < CM_KC_NLEN; i++) {
    v[6 + i] = o->l[i];
    for (int k = 0; k < 2; k++) dv[k][6 + i] = o->dl[k][i];
  }
}

/* analytic derivatives vs central differences at (q0, q1) */
static int derivOk(const cmKcChain* c, double q0, double q1, const cmKcLoad* ld, double tol) {
  cmKcOut o, p, m;
  double v[CM_KC_NQ], dv[2][CM_KC_NQ], vp[CM_KC_NQ], vm[CM_KC_NQ], dd[2][CM_KC_NQ];
  const double h = 1e-6;
  if (cm_kcEval(c, q0, q1, ld, &o) != 0) return 0;
  flat(&o, v, dv);
  for (int k = 0; k < 2; k++) {
    if (cm_kcEval(c, q0 + (k ? 0 : h), q1 + (k ? h : 0), ld, &p) != 0) return 0;
    if (cm_kcEval(c, q0 - (k ? 0 : h), q1 - (k ? h : 0), ld, &m) != 0) return 0;
    flat(&p, vp, dd);
    flat(&m, vm, dd);
    for (int q = 0; q < CM_KC_NQ; q++)
      if (fabs((vp[q] - vm[q]) / (2 * h) - dv[k][q]) > tol) return 0;
  }
  return 1;
}

static const char demoText[] =
    "SuspF.Kin.N = 1\n"
    "SuspF.Kin.0.Kind = Linear2D 1\n"
    "SuspF.Kin.0.ValidSide = left+right\n"
    "SuspF.Kin.0.InputSide = left\n"
    "SuspF.Kin.0.L.tx = 0.0 0.02 -0.30\n"
    "SuspF.Kin.0.L.ty = 0.0 -0.01 -0.015\n"
    "SuspF.Kin.0.L.tz = 0.0 1.0 -0.03\n"
    "SuspF.Kin.0.L.rx = 0.0 0.25 -0.45\n"
    "SuspF.Kin.0.L.ry = 0.0 -0.05 -1.30\n"
    "SuspF.Kin.0.L.rz = 0.0 0.13 5.0\n"
    "SuspF.Kin.0.L.lSpring = 0.1 -1.0 0.2\n"
    "SuspF.Kin.0.L.lDamp = 0.2 -0.9 0.0\n"
    "SuspF.Kin.0.L.lBuf = 0.3 -0.8 0.0\n"
    "SuspF.Kin.0.L.lStabi = 0.0 1.0 -0.5\n";

/* EQ 18 at q0 = 0.05, q1 = 0.01, each output by hand */
static void linear2d_eq18(void) {
  cmiDiag dg;
  cmiFile* f = memFile(demoText, &dg);
  cmKcChain c;
  cmKcOut o;
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(c.nkin == 1 && c.ncom == 0);
  ENSURE(cm_kcEval(&c, 0.05, 0.01, NULL, &o) == 0);
  ENSURE_NEAR(o.t[0], 0.001 - 0.003, 1e-15);          /* 0.02*0.05 - 0.30*0.01 */
  ENSURE_NEAR(o.t[1], -0.0005 - 0.00015, 1e-15);
  ENSURE_NEAR(o.t[2], 0.05 - 0.0003, 1e-15);
  ENSURE_NEAR(o.r[0], 0.0125 - 0.0045, 1e-15);
  ENSURE_NEAR(o.r[1], -0.0025 - 0.013, 1e-15);
  ENSURE_NEAR(o.r[2], 0.0065 + 0.05, 1e-15);
  ENSURE_NEAR(o.l[0], 0.1 - 0.05 + 0.002, 1e-15);
  ENSURE_NEAR(o.l[1], 0.2 - 0.045, 1e-15);
  ENSURE_NEAR(o.l[2], 0.3 - 0.04, 1e-15);
  ENSURE_NEAR(o.l[3], 0.05 - 0.005, 1e-15);
  ENSURE_NEAR(o.dt[0][0], 0.02, 0);
  ENSURE_NEAR(o.dr[1][2], 5.0, 0);
  ENSURE_NEAR(o.dl[1][3], -0.5, 0);
  ENSURE(derivOk(&c, 0.05, 0.01, NULL, 1e-8));
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* InputSide = left projected to the right wheel: a_R(q0, q1) = s a_L(q0, -q1) with
 * s = -1 for ty, rx, rz (Fig. 5.2, 5.3, 5.5), +1 otherwise; q1 is rack travel */
static void mirror_right(void) {
  cmiDiag dg;
  cmiFile* f = memFile(demoText, &dg);
  cmKcChain c;
  cmKcOut o;
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(c.nkin == 1);
  ENSURE(cm_kcEval(&c, 0.05, 0.01, NULL, &o) == 0);
  ENSURE_NEAR(o.t[0], 0.001 + 0.003, 1e-15);
  ENSURE_NEAR(o.t[1], -(-0.0005 + 0.00015), 1e-15);
  ENSURE_NEAR(o.t[2], 0.05 + 0.0003, 1e-15);
  ENSURE_NEAR(o.r[0], -(0.0125 + 0.0045), 1e-15);
  ENSURE_NEAR(o.r[1], -0.0025 + 0.013, 1e-15);
  ENSURE_NEAR(o.r[2], -(0.0065 - 0.05), 1e-15);
  ENSURE_NEAR(o.l[0], 0.1 - 0.05 - 0.002, 1e-15);
  ENSURE_NEAR(o.l[3], 0.05 + 0.005, 1e-15);
  /* both wheels steer the same way on rack travel: drz/dq1 equal */
  ENSURE_NEAR(o.dr[1][2], 5.0, 0);
  /* toe from compression: left rz = +0.13 q0 means toe-out (Fig. 5.2: toe = -rz on
   * the left), the right wheel toes out alike: rz = -0.13 q0 */
  ENSURE_NEAR(o.dr[0][2], -0.13, 0);
  ENSURE(derivOk(&c, 0.05, 0.01, NULL, 1e-8));
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
  /* a rear Linear2D: q1 is the opposite compression and keeps its sign */
  f = memFile("SuspR.Kin.0.Kind = Linear2D\nSuspR.Kin.0.L.rz = 0.001 0.1 0.2\n", &dg);
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspR", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.01, 0.02, NULL, &o) == 0);
  ENSURE_NEAR(o.r[2], -(0.001 + 0.001 + 0.004), 1e-15);
  ENSURE_NEAR(o.t[2], 0.01, 0);                         /* tz default 0 1 0 */
  ENSURE_NEAR(o.l[1], -0.01, 0);                        /* lengths default 0 -1 0 */
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* ValidSide, InputSide=right / left+right, "L."/"R." prefixes, superposition and
 * SetZero, Linear with 2 numbers */
static void chain_sides(void) {
  static const char text[] =
      "SuspR.Kin.N = 4\n"
      "SuspR.Kin.0.Kind = Linear 1\n"
      "SuspR.Kin.0.ValidSide = left\n"
      "SuspR.Kin.0.L.ty = 0.001 0.1\n"
      "SuspR.Kin.1.Kind = Linear\n"
      "SuspR.Kin.1.ValidSide = left+right\n"
      "SuspR.Kin.1.InputSide = right\n"
      "SuspR.Kin.1.R.ty = 0.002 0.2\n"
      "SuspR.Kin.1.R.rz = 0.003 0.3\n"
      "SuspR.Kin.1.R.tz = 0 0\n"
      "SuspR.Kin.2.Kind = SetZero\n"
      "SuspR.Kin.2.ValidSide = right\n"
      "SuspR.Kin.2.InputSide = right\n"
      "SuspR.Kin.2.R.Data.Name = rz %ry lDamp\n"
      "SuspR.Kin.3.Kind = Linear\n"
      "SuspR.Kin.3.InputSide = left+right\n"
      "SuspR.Kin.3.L.rx = 0.01 0.5\n"
      "SuspR.Kin.3.R.rx = 0.02 0.7\n";
  cmiDiag dg;
  cmiFile* f = memFile(text, &dg);
  cmKcChain c;
  cmKcOut o;
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspR", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(c.nkin == 3);                                  /* SetZero is right only */
  ENSURE(cm_kcEval(&c, 0.1, 0.5, NULL, &o) == 0);
  /* ty: model 0 (0.001 + 0.01) + model 1 mirrored from right: -(0.002 + 0.02) */
  ENSURE_NEAR(o.t[1], 0.011 - 0.022, 1e-15);
  ENSURE_NEAR(o.r[2], -(0.003 + 0.03), 1e-15);
  ENSURE_NEAR(o.r[0], 0.01 + 0.05, 1e-15);              /* own L. set, not mirrored */
  ENSURE_NEAR(o.t[2], 0.1 + 0 + 0.1, 1e-15);            /* defaults of models 0 and 3 */
  ENSURE_NEAR(o.l[1], -0.3, 1e-15);                     /* three times 0 -1 0 */
  ENSURE_NEAR(o.dl[1][1], 0, 0);                        /* Linear ignores q1 */
  cm_kcFree(&c);
  ENSURE(cmi_kcRead(f, NULL, "SuspR", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(c.nkin == 3);                                  /* model 0 is left only */
  ENSURE(cm_kcEval(&c, 0.1, 0.5, NULL, &o) == 0);
  ENSURE_NEAR(o.t[1], 0.022, 1e-15);
  ENSURE_NEAR(o.r[2], 0, 0);                            /* cleared by SetZero */
  ENSURE_NEAR(o.dr[0][2], 0, 0);
  ENSURE_NEAR(o.l[1], -0.1, 1e-15);                     /* cleared, then model 3 */
  ENSURE_NEAR(o.l[0], -0.2, 1e-15);
  ENSURE_NEAR(o.r[0], 0.02 + 0.07, 1e-15);
  ENSURE_NEAR(o.t[2], 0.1, 1e-15);
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* the joint rotation Z-X-Y: A = Rz Rx Ry, with derivatives */
static void rot_zxy(void) {
  double A[3][3], dA[3][3][3], B[3][3], C[3][3], dB[3][3][3];
  double r[3] = {0.3, -0.2, 0.5};
  cm_kcRotZXY((double[3]){0, 0, 0.5}, B, NULL);
  ENSURE_NEAR(B[0][0], cos(0.5), 1e-15);
  ENSURE_NEAR(B[1][0], sin(0.5), 1e-15);               /* x axis turns towards y */
  cm_kcRotZXY(r, A, dA);
  /* by hand: x axis of Fr2 in Fr1 = Rz Rx Ry e_x = Rz Rx (cy, 0, -sy) */
  double cx = cos(0.3), sx = sin(0.3), cy = cos(-0.2), sy = sin(-0.2), cz = cos(0.5),
         sz = sin(0.5);
  double v1 = cy, v2 = sx * sy, v3 = -cx * sy;           /* Rx (cy, 0, -sy) */
  ENSURE_NEAR(A[0][0], cz * v1 - sz * v2, 1e-15);
  ENSURE_NEAR(A[1][0], sz * v1 + cz * v2, 1e-15);
  ENSURE_NEAR(A[2][0], v3, 1e-15);
  for (int k = 0; k < 3; k++) {
    double rp[3] = {r[0], r[1], r[2]}, rm[3] = {r[0], r[1], r[2]};
    rp[k] += 1e-6, rm[k] -= 1e-6;
    cm_kcRotZXY(rp, B, dB);
    cm_kcRotZXY(rm, C, NULL);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) ENSURE_NEAR((B[i][j] - C[i][j]) / 2e-6, dA[k][i][j], 1e-8);
  }
}

/* CoeffConstFr1 (EQ 22): displacement = coefficient x force, by hand */
static void coeffconst(void) {
  static const char text[] =
      "SuspF.Com.N = 2\n"
      "SuspF.Com.0.Kind = CoeffConstFr1\n"
      "SuspF.Com.0.L.Data.Name = tx ty %tz rz\n"
      "SuspF.Com.0.L.Frc.x = 1.0 2.0 9.0 3.0\n"
      "SuspF.Com.0.L.Frc.y = 0.0 4.0 9.0 5.0\n"
      "SuspF.Com.0.L.Trq.z = 0.0 0.0 9.0 6.0\n"
      "SuspF.Com.0.L.FrcOpp.y = 0.0 7.0 9.0 0.0\n"
      "SuspF.Com.0.L.FrcDamp = 0.5 0.0 0.0 0.0\n"
      "SuspF.Com.0.L.Frc.Fac2SI = 1e-6\n"
      "SuspF.Com.0.L.Trq.Fac2SI = 1e-5 1e-5 1e-5 1e-5\n"
      "SuspF.Com.1.Kind = SetZero\n"
      "SuspF.Com.1.ValidSide = right\n"
      "SuspF.Com.1.InputSide = right\n"
      "SuspF.Com.1.R.Data.Names = tx\n";
  cmiDiag dg;
  cmiFile* f = memFile(text, &dg);
  cmKcChain c;
  cmKcOut o;
  cmKcLoad ld = {{1000, -2000, 5000}, {0, 0, 100}, {0, 300, 0}, {0, 0, 0}, 400, 0};
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(c.ncom == 1 && c.nkin == 0);
  ENSURE(cm_kcEval(&c, 0.0, 0.0, NULL, &o) == 0);
  ENSURE_NEAR(o.t[0], 0, 0);                            /* no load, no compliance */
  ENSURE(cm_kcEval(&c, 0.0, 0.0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[0], 1e-6 * 1000 + 1e-6 * 0.5 * 400, 1e-15);
  ENSURE_NEAR(o.t[1], 1e-6 * (2 * 1000 - 4 * 2000 + 7 * 300), 1e-15);
  ENSURE_NEAR(o.t[2], 0, 0);                            /* "%tz" skipped */
  ENSURE_NEAR(o.r[2], 1e-6 * (3 * 1000 - 5 * 2000) + 1e-5 * 6 * 100, 1e-15);
  ENSURE(derivOk(&c, 0.01, 0.02, &ld, 1e-8));
  cm_kcFree(&c);
  /* right wheel from left parameters: Fy, Mz, ty, rz mirror; tx then cleared */
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(c.ncom == 2);
  ENSURE(cm_kcEval(&c, 0.0, 0.0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[0], 0, 0);
  ENSURE_NEAR(o.t[1], -1e-6 * (2 * 1000 + 4 * 2000 - 7 * 300), 1e-15);
  ENSURE_NEAR(o.r[2], -(1e-6 * (3 * 1000 + 5 * 2000) - 1e-5 * 6 * 100), 1e-15);
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* CoeffConstFr2: forces decomposed in the carrier frame turned by the kinematics */
static void coeffconst_fr2(void) {
  static const char text[] =
      "SuspF.Kin.0.Kind = Linear2D\n"
      "SuspF.Kin.0.L.rz = 0.1 2.0 5.0\n"
      "SuspF.Kin.0.L.rx = 0.0 1.0 0.0\n"
      "SuspF.Com.0.Kind = CoeffConstFr2\n"
      "SuspF.Com.0.L.Data.Name = ty tx\n"
      "SuspF.Com.0.L.Frc.x = 1e-6 0\n"
      "SuspF.Com.0.L.Frc.y = 0 1e-6\n";
  cmiDiag dg;
  cmiFile* f = memFile(text, &dg);
  cmKcChain c;
  cmKcOut o;
  cmKcLoad ld = {{1000, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0, 0};
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.0, 0.0, &ld, &o) == 0);
  /* rz = 0.1, rx = 0: Fx2 = cos(0.1) Fx, Fy2 = -sin(0.1) Fx */
  ENSURE_NEAR(o.t[1], 1e-3 * cos(0.1), 1e-15);
  ENSURE_NEAR(o.t[0], -1e-3 * sin(0.1), 1e-15);
  ENSURE(derivOk(&c, 0.02, 0.01, &ld, 1e-8));
  cm_kcFree(&c);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(derivOk(&c, 0.02, 0.01, &ld, 1e-8));
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* DisplaceLinFr1, the example of 5.4.4: Arg0 in kN, ty and rz */
static void displacelin(void) {
  static const char text[] =
      "SuspF.Com.0.Kind = DisplaceLinFr1\n"
      "SuspF.Com.0.ValidSide = left\n"
      "SuspF.Com.0.InputSide = left\n"
      "SuspF.Com.0.L.Arg = Frc.x\n"
      "SuspF.Com.0.L.Arg0 = 0.0 1.0 2.0 3.0 4.0 4.5 4.6 4.7\n"
      "SuspF.Com.0.L.Arg0.Fac2SI = 1.0e3\n"
      "SuspF.Com.0.L.Data.Name = ty rz\n"
      "SuspF.Com.0.L.Data.Fac2SI = 1.0 1.32456\n"
      "SuspF.Com.0.L.Data:\n"
      "\t0.000 0.000\n\t0.001 0.006\n\t0.002 0.011\n\t0.004 0.015\n"
      "\t0.008 0.018\n\t0.016 0.020\n\t0.032 0.021\n\t0.032 0.021\n";
  cmiDiag dg;
  cmiFile* f = memFile(text, &dg);
  cmKcChain c;
  cmKcOut o;
  cmKcLoad ld = {{2500, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0, 0};
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(c.ncom == 1);
  ENSURE(cm_kcEval(&c, 0, 0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[1], 0.003, 1e-15);                    /* half way 0.002 .. 0.004 */
  ENSURE_NEAR(o.r[2], 0.013 * 1.32456, 1e-15);
  ld.f[0] = 4550;                                       /* 4.5 .. 4.6 kN */
  ENSURE(cm_kcEval(&c, 0, 0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[1], 0.024, 1e-12);
  cm_kcFree(&c);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(c.ncom == 0);                                  /* left only */
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* CoeffLin1DFr1: coefficients interpolated over the compression */
static void coefflin1d(void) {
  static const char text[] =
      "SuspR.Com.0.Kind = CoeffLin1DFr1\n"
      "SuspR.Com.0.L.Arg0 = -50 0 50\n"
      "SuspR.Com.0.L.Arg0.Fac2SI = 1e-3\n"
      "SuspR.Com.0.L.Data.Name = ty rz\n"
      "SuspR.Com.0.L.Frc.Fac2SI = 1e-6 1e-6\n"
      "SuspR.Com.0.L.Frc.y.Data:\n\t1 2\n\t2 4\n\t4 8\n";
  cmiDiag dg;
  cmiFile* f = memFile(text, &dg);
  cmKcChain c;
  cmKcOut o;
  cmKcLoad ld = {{0, 1000, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0, 0};
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspR", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.025, 0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[1], 3e-6 * 1000, 1e-15);              /* coefficient 3 at 25 mm */
  ENSURE_NEAR(o.r[2], 6e-6 * 1000, 1e-15);
  ENSURE(derivOk(&c, 0.025, 0, &ld, 1e-7));
  cm_kcFree(&c);
  ENSURE(cmi_kcRead(f, NULL, "SuspR", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.025, 0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[1], 3e-6 * 1000, 1e-15);              /* (-1)(-1): Fy and ty mirror */
  ENSURE_NEAR(o.r[2], 6e-6 * 1000, 1e-15);
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* MapNL 2D (EQ 19-20): bilinear over (comp, steer), offsets and gradients */
static void mapnl(void) {
  static const char text[] =
      "SuspF.Kin.0.Kind = MapNL\n"
      "SuspF.Kin.0.L.Arg = comp steer\n"
      "SuspF.Kin.0.L.Arg0 = -10 0 10\n"
      "SuspF.Kin.0.L.Arg0.Fac2SI = 1e-3\n"
      "SuspF.Kin.0.L.Arg1 = -0.02 0.02\n"
      "SuspF.Kin.0.L.Data.Name = rz %x tz\n"
      "SuspF.Kin.0.L.Data.Offset = 0.5 0 0\n"
      "SuspF.Kin.0.L.Data.dArg1 = 0 0 2\n"
      "SuspF.Kin.0.L.Data.Fac2SI = 0.01 1 1\n"
      "SuspF.Kin.0.L.Data:\n"
      "\t1 0 0\n\t3 0 0.01\n"       /* comp -10 mm: steer -0.02, 0.02 */
      "\t2 0 0\n\t6 0 0.02\n"       /* comp 0 */
      "\t4 0 0\n\t8 0 0.03\n";      /* comp 10 mm */
  cmiDiag dg;
  cmiFile* f = memFile(text, &dg);
  cmKcChain c;
  cmKcOut o;
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.005, 0.01, NULL, &o) == 0);
  /* rz: t0 = 0.5 between comp 0 and 10 mm, t1 = 0.75: rows (2,6) and (4,8)
   * -> 0.5 (2 + 0.75 4) + 0.5 (4 + 0.75 4) = 6; 0.01 (6 + 0.5) */
  ENSURE_NEAR(o.r[2], 0.065, 1e-15);
  /* tz: 0.5 (0 + 0.75 0.02) + 0.5 (0 + 0.75 0.03) = 0.01875, + 2 q1 */
  ENSURE_NEAR(o.t[2], 0.01875 + 0.02, 1e-15);
  ENSURE_NEAR(o.dr[1][2], 0.01 * (0.5 * 100 + 0.5 * 100), 1e-12);
  ENSURE(derivOk(&c, 0.005, 0.01, NULL, 1e-7));
  ENSURE(derivOk(&c, -0.013, -0.03, NULL, 1e-7));       /* continued beyond the samples */
  cm_kcFree(&c);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.005, -0.01, NULL, &o) == 0);   /* steer mirrored: lookup at +0.01 */
  ENSURE_NEAR(o.r[2], -0.065, 1e-15);
  ENSURE_NEAR(o.t[2], 0.01875 + 0.02, 1e-15);
  ENSURE(derivOk(&c, 0.005, -0.01, NULL, 1e-7));
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* spec 5.4.5 with its "....." filled in: five compliance models, sides as written */
static void example_545(void) {
  static const char text[] =
      "SuspF.Com.N = 5\n"
      "#--- \"basic\" compliance parameters by Model 0\n"
      "SuspF.Com.0.Kind = CoeffconstFr1\n"
      "SuspF.Com.0.ValidSide =left+right\n"
      "SuspF.Com.0.InputSide =left\n"
      "SuspF.Com.0.L.Data.Name =tx ty tz ry\n"
      "SuspF.Com.0.L.Frc.x = 1e-6 0 0 0\n"
      "SuspF.Com.0.L.Trq.y = 0 0 0 1e-5\n"
      "SuspF.Com.1.Kind = DisplaceLinFr1\n"
      "SuspF.Com.1.ValidSide =left+right  # Model 1 is used for left and right\n"
      "SuspF.Com.1.InputSide =left\n"
      "SuspF.Com.1.L.Arg = Frc.x\n"
      "SuspF.Com.1.L.Arg0 = -1000 1000\n"
      "SuspF.Com.1.L.Data.Name = rz\n"
      "SuspF.Com.1.L.Data:\n\t-0.001\n\t0.001\n"
      "SuspF.Com.2.Kind = DisplaceLinFr1\n"
      "SuspF.Com.2.ValidSide =left\n"
      "SuspF.Com.2.InputSide =left\n"
      "SuspF.Com.2.L.Arg = Frc.y\n"
      "SuspF.Com.2.L.Arg0 = -1000 1000\n"
      "SuspF.Com.2.L.Data.Name = ty\n"
      "SuspF.Com.2.L.Data:\n\t-0.002\n\t0.002\n"
      "SuspF.Com.3.Kind = DisplaceLinFr1\n"
      "SuspF.Com.3.ValidSide =right\n"
      "SuspF.Com.3.InputSide =right\n"
      "SuspF.Com.3.R.Arg = Frc.y\n"
      "SuspF.Com.3.R.Arg0 = -1000 1000\n"
      "SuspF.Com.3.R.Data.Name = ty\n"
      "SuspF.Com.3.R.Data:\n\t-0.003\n\t0.003\n"
      "SuspF.Com.4.Kind = DisplaceLinFr1\n"
      "SuspF.Com.4.ValidSide =left+right\n"
      "SuspF.Com.4.InputSide =left+right\n"
      "SuspF.Com.4.L.Arg = Trq.z\n"
      "SuspF.Com.4.L.Arg0 = -100 100\n"
      "SuspF.Com.4.L.Data.Name = rz\n"
      "SuspF.Com.4.L.Data:\n\t-0.01\n\t0.01\n"
      "SuspF.Com.4.R.Arg = Trq.z\n"
      "SuspF.Com.4.R.Arg0 = -100 100\n"
      "SuspF.Com.4.R.Data.Name = rz\n"
      "SuspF.Com.4.R.Data:\n\t-0.02\n\t0.02\n";
  cmiDiag dg;
  cmiFile* f = memFile(text, &dg);
  cmKcChain c;
  cmKcOut o;
  cmKcLoad ld = {{500, 250, 0}, {0, 20, 10}, {0, 0, 0}, {0, 0, 0}, 0, 0};
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(c.ncom == 4);                                  /* models 0 1 2 4 */
  ENSURE(cm_kcEval(&c, 0, 0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[0], 500e-6, 1e-15);
  ENSURE_NEAR(o.r[1], 20e-5, 1e-15);
  ENSURE_NEAR(o.t[1], 0.0005, 1e-15);                   /* model 2: 250 N of 1000 */
  ENSURE_NEAR(o.r[2], 0.0005 + 0.001, 1e-15);           /* model 1 + model 4 (L.) */
  cm_kcFree(&c);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(c.ncom == 4);                                  /* models 0 1 3 4 */
  ENSURE(cm_kcEval(&c, 0, 0, &ld, &o) == 0);
  ENSURE_NEAR(o.t[0], 500e-6, 1e-15);
  ENSURE_NEAR(o.r[1], 20e-5, 1e-15);                    /* My and ry keep their sign */
  ENSURE_NEAR(o.t[1], 0.00075, 1e-15);                  /* model 3, own R. set */
  ENSURE_NEAR(o.r[2], -0.0005 + 0.002, 1e-15);          /* model 1 mirrored + model 4 (R.) */
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void errors(void) {
  cmiDiag dg;
  cmKcChain c;
  cmiFile* f = memFile("SuspF.Kin.0.Kind = Pendulum 2\nSuspF.Com.N = 1\n"
                       "SuspF.Com.0.Kind = CoeffConst\n", &dg);
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == -1);
  ENSURE(c.nkin == 0 && c.ncom == 0);
  ENSURE(strstr(cmi_diagText(&dg), "kc.test:1: SuspF.Kin.0.Kind: kind 'Pendulum' is not "
                                   "supported (supported: Linear, Linear2D, MapNL, SetZero)"));
  ENSURE(strstr(cmi_diagText(&dg), "kc.test:3: SuspF.Com.0.Kind: kind 'CoeffConst' is not"));
  cmi_free(f);
  cmi_diagFree(&dg);
  f = memFile("SuspF.Kin.0.Kind = Linear2D\nSuspF.Kin.0.ValidSide = both\n"
              "SuspF.Kin.1.Kind = Linear2D\nSuspF.Kin.N = 2\nSuspF.Kin.1.L.tx = 1 2\n",
              &dg);
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "kc.test:2: SuspF.Kin.0.ValidSide: 'both' is not one of"));
  ENSURE(strstr(cmi_diagText(&dg), "kc.test:5: SuspF.Kin.1.L.tx: expected 3 values"));
  cmi_free(f);
  cmi_diagFree(&dg);
  f = memFile("SuspF.Kin.N = 1\nSuspF.Kin.0.FName = Examples/Nope.skc\n", &dg);
  ENSURE(f);
  ENSURE(cmi_kcRead(f, NULL, "SuspF", CM_KC_LEFT, &c, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "kc.test:2: SuspF.Kin.0.FName: cannot look up"));
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void mkdirs(const char* path) {
  char p[2048];
  snprintf(p, sizeof p, "%s", path);
  for (char* s = p + 1; *s; s++)
    if (*s == '/') {
      *s = 0;
      mkdir(p, 0755);
      *s = '/';
    }
  mkdir(p, 0755);
}

/* FName: resolved in Data/Chassis and read with the same keys; or the tried paths */
static void fname(void) {
  char root[1024], dir[1100], file[1200], err[256];
  snprintf(root, sizeof root, "%s/kcproj", cmt_tmpdir());
  snprintf(dir, sizeof dir, "%s/Data/Chassis/Examples", root);
  mkdirs(dir);
  snprintf(file, sizeof file, "%s/Front.skc", dir);
  FILE* o = fopen(file, "w");
  ENSURE(o);
  fputs("FileIdent = CarMaker-SuspKnC-* 1\nKin.N = 1\nKin.0.Kind = Linear2D 1\n"
        "Kin.0.L.ty = 0.01 0.1 0.2\n", o);
  fclose(o);
  cmiProject pr;
  ENSURE(cmi_projInit(&pr, root, NULL, NULL, err, sizeof err) == 0);
  cmiDiag dg;
  cmKcChain c;
  cmKcOut out;
  cmiFile* f = memFile("SuspF.Kin.N = 1\nSuspF.Kin.0.FName = Examples/Front.skc\n", &dg);
  ENSURE(f);
  ENSURE(cmi_kcRead(f, &pr, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(c.nkin == 1);
  ENSURE(cm_kcEval(&c, 0.1, 0.05, NULL, &out) == 0);
  ENSURE_NEAR(out.t[1], -(0.01 + 0.01 - 0.01), 1e-15);
  cm_kcFree(&c);
  cmi_free(f);
  cmi_diagFree(&dg);
  f = memFile("SuspF.Kin.N = 1\nSuspF.Kin.0.FName = Examples/Missing.skc\n", &dg);
  ENSURE(f);
  ENSURE(cmi_kcRead(f, &pr, "SuspF", CM_KC_LEFT, &c, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "kc.test:2: SuspF.Kin.0.FName: parameter set "
                                   "'Examples/Missing.skc' not found in Data/Chassis (tried: "));
  ENSURE(strstr(cmi_diagText(&dg), "Data/Chassis/Examples/Missing.skc"));
  cmi_free(f);
  cmi_diagFree(&dg);
}

static int readWheel(const char* path, const char* susp, int side, cmKcChain* c, cmiDiag* dg) {
  cmiFile* f;
  cmi_diagInit(dg);
  if (cmi_readFile(path, dg, &f) != 0) return -2;
  char root[CMI_PATHMAX], err[256];
  cmiProject pr;
  cmi_projectOf(path, root, sizeof root);
  int rc = cmi_projInit(&pr, root[0] ? root : NULL, NULL, NULL, err, sizeof err) != 0
               ? -2
               : cmi_kcRead(f, &pr, susp, side, c, dg);
  cmi_free(f);
  return rc;
}

static void vehicles(void) {
  char path[2048];
  cmiDiag dg;
  cmKcChain c;
  cmKcOut o;
  snprintf(path, sizeof path, "%s/Vehicle/DemoCar", cmt_datadir());
  ENSURE(readWheel(path, "SuspF", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.05, 0.01, NULL, &o) == 0);
  ENSURE_NEAR(o.r[0], -(0.0125 + 0.0045), 1e-15);
  ENSURE_NEAR(o.r[2], -(0.0065 - 0.05), 1e-15);
  ENSURE_NEAR(o.l[0], -0.05, 1e-15);
  cm_kcFree(&c);
  cmi_diagFree(&dg);
  ENSURE(readWheel(path, "SuspR", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(cm_kcEval(&c, 0.05, 0.01, NULL, &o) == 0);
  ENSURE_NEAR(o.t[2], 0.05, 0);
  ENSURE_NEAR(o.r[2], 0, 0);
  cm_kcFree(&c);
  cmi_diagFree(&dg);
  snprintf(path, sizeof path, "%s/often-called-pk__Kia_Niro_EV_carmaker/Data/Vehicle/"
           "Kia_niro_ev_1.car", envOr("CMSIM_CORPUS", "../shared/corpus/carmaker"));
  ENSURE(readWheel(path, "SuspF", CM_KC_LEFT, &c, &dg) == 0);
  ENSURE(c.nkin == 1 && c.ncom == 0);
  ENSURE(cm_kcEval(&c, 0.02, 0.01, NULL, &o) == 0);
  ENSURE_NEAR(o.t[0], 0.00046 - 0.0031, 1e-15);         /* 0.0 0.023 -0.31 */
  ENSURE_NEAR(o.r[0], 0.013 + 0.00482 - 0.00473, 1e-15); /* 0.013 0.241 -0.473 */
  ENSURE_NEAR(o.r[2], 0.00262 + 0.05, 1e-15);           /* -0.0 0.131 5.0 */
  ENSURE_NEAR(o.l[3], 0.02, 1e-15);                     /* lStabi 0 1 0 */
  cm_kcFree(&c);
  cmi_diagFree(&dg);
  ENSURE(readWheel(path, "SuspR", CM_KC_RIGHT, &c, &dg) == 0);
  ENSURE(c.nkin == 1);
  cm_kcFree(&c);
  cmi_diagFree(&dg);
}

typedef struct walkSt {
  int nveh, nok, nmissing, nbad;
  char bad[512];
} walkSt;

static void walk(walkSt* w, const char* dir) {
  DIR* d = opendir(dir);
  struct dirent* e;
  if (!d) return;
  while ((e = readdir(d))) {
    char p[2048];
    struct stat st;
    if (e->d_name[0] == '.') continue;
    snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
    if (stat(p, &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) {
      walk(w, p);
      continue;
    }
    if (!strstr(p, "/Data/Vehicle/")) continue;
    w->nveh++;
    int ok = 1;
    for (int k = 0; k < 4; k++) {
      cmKcChain c;
      cmiDiag dg;
      int rc = readWheel(p, k < 2 ? "SuspF" : "SuspR", k % 2 ? CM_KC_RIGHT : CM_KC_LEFT, &c, &dg);
      if (rc == 0) {
        cmKcOut o;
        if (cm_kcEval(&c, 0.01, 0.0, NULL, &o) != 0) rc = -3;
        cm_kcFree(&c);
      }
      if (rc == -1 && strstr(cmi_diagText(&dg), "not found in Data/Chassis (tried: ")) {
        ok = 0;
      } else if (rc != 0 && rc != -2) {
        ok = 0;
        w->nbad++;
        snprintf(w->bad, sizeof w->bad, "%.200s: %.300s", p, cmi_diagText(&dg));
      }
      cmi_diagFree(&dg);
    }
    if (ok) w->nok++;
    else w->nmissing++;
  }
  closedir(d);
}

/* every corpus vehicle reads, or fails because its .skc file is not there */
static void corpus(void) {
  walkSt w;
  memset(&w, 0, sizeof w);
  walk(&w, envOr("CMSIM_CORPUS", "../shared/corpus/carmaker"));
  if (w.nbad) cmt_fail(__FILE__, __LINE__, "%d unexpected failures, last %s", w.nbad, w.bad);
  ENSURE(w.nveh >= 25);
  ENSURE(w.nok >= 5);                 /* 5 vehicles have inline Linear/Linear2D only */
  ENSURE(w.nmissing >= 20);           /* the rest name .skc files not in the corpus */
}

/* a chain of one linear model is evaluated by a short path (kc.c linearOut); with a
 * SetZero that clears nothing behind it, or compliance loads, the general path runs. Both
 * must give the same bits, including +0 (not -0) for a zero quantity of a mirrored model,
 * which is what the sum starting at +0 gives */
static void linear_paths(void) {
  static const char* const txt[2] = {
      demoText, "SuspR.Kin.0.Kind = Linear2D\nSuspR.Kin.0.L.rz = 0.001 0.1 0.2\n"};
  static const char* const susp[2] = {"SuspF", "SuspR"};
  for (int t = 0; t < 2; t++)
    for (int side = CM_KC_LEFT; side <= CM_KC_RIGHT; side++) {
      cmiDiag dg;
      cmiFile* f = memFile(txt[t], &dg);
      cmKcChain c;
      ENSURE(f);
      ENSURE(cmi_kcRead(f, NULL, susp[t], side, &c, &dg) == 0);
      ENSURE(c.nkin == 1 && c.ncom == 0);
      cmKcModel* sz = cm_kcNew(CM_KC_SETZERO);     /* ncol 0: clears nothing */
      ENSURE(sz);
      cmKcChain g = c, h = c;
      g.kin[g.nkin++] = sz;                        /* general path, kinematics */
      h.com[h.ncom++] = sz;                        /* general path, compliance with loads */
      cmKcLoad ld;
      memset(&ld, 0, sizeof ld);
      ld.f[2] = 4000.0;
      const double q[4][2] = {{0.05, 0.01}, {-0.03, -0.02}, {0.0, 0.0}, {0.1, -0.004}};
      for (int i = 0; i < 4; i++) {
        cmKcOut o1, o2, o3, o4;
        ENSURE(cm_kcEval(&c, q[i][0], q[i][1], NULL, &o1) == 0);
        ENSURE(cm_kcEval(&g, q[i][0], q[i][1], NULL, &o2) == 0);
        ENSURE(cm_kcEval(&h, q[i][0], q[i][1], &ld, &o3) == 0);
        ENSURE(cm_kcEval(&c, q[i][0], q[i][1], &ld, &o4) == 0);
        ENSURE(memcmp(&o1, &o2, sizeof o1) == 0);
        ENSURE(memcmp(&o1, &o3, sizeof o1) == 0);
        ENSURE(memcmp(&o1, &o4, sizeof o1) == 0);
      }
      if (t == 1) {
        /* the rear model has ty = 0 0 0: mirrored (s = -1) it is still +0 */
        cmKcOut o;
        ENSURE(cm_kcEval(&c, 0.02, 0.01, NULL, &o) == 0);
        ENSURE(o.t[1] == 0.0 && !signbit(o.t[1]) && !signbit(o.dt[0][1]) && !signbit(o.dt[1][1]));
        ENSURE(o.r[0] == 0.0 && !signbit(o.r[0]));
      }
      cm_kcModelFree(sz);
      cm_kcFree(&c);
      cmi_free(f);
      cmi_diagFree(&dg);
    }
}

/* cm_kcPrepare: the prepared chain (constant derivatives copied, signed coefficients) gives
 * the bits of the direct path (prep = 0), both sides, Linear and Linear2D, signed zeros
 * included; signs other than +-1 are not prepared */
static void prepared(void) {
  static const char* const txt[3] = {
      demoText, "SuspR.Kin.0.Kind = Linear2D\nSuspR.Kin.0.L.rz = 0.001 0.1 0.2\n"
                "SuspR.Kin.0.L.ty = 0 -0.0 0\nSuspR.Kin.0.L.tz = -0.0 1.0 -0.0\n",
      "SuspR.Kin.0.Kind = Linear\nSuspR.Kin.0.L.rx = 0.01 -0.3\nSuspR.Kin.0.L.tx = -0.0 0.07\n"};
  static const char* const susp[3] = {"SuspF", "SuspR", "SuspR"};
  static const double q[][2] = {{0.05, 0.01}, {-0.03, -0.02}, {0.0, 0.0},  {-0.0, -0.0},
                                {0.1, -0.004}, {1e-300, 3.0}, {-7.0, 1e-9}, {0.0, -0.0}};
  for (int t = 0; t < 3; t++)
    for (int side = CM_KC_LEFT; side <= CM_KC_RIGHT; side++) {
      cmiDiag dg;
      cmiFile* f = memFile(txt[t], &dg);
      cmKcChain c;
      ENSURE(f);
      ENSURE(cmi_kcRead(f, NULL, susp[t], side, &c, &dg) == 0);
      ENSURE(c.prep == (t == 2 ? 1 : 2));
      cmKcChain u = c;
      u.prep = 0;
      for (size_t i = 0; i < sizeof q / sizeof q[0]; i++) {
        cmKcOut o1, o2;
        memset(&o1, 0x55, sizeof o1);
        memset(&o2, 0xaa, sizeof o2);
        ENSURE(cm_kcEval(&c, q[i][0], q[i][1], NULL, &o1) == 0);
        ENSURE(cm_kcEval(&u, q[i][0], q[i][1], NULL, &o2) == 0);
        ENSURE(memcmp(&o1, &o2, sizeof o1) == 0);
        /* the values alone over an output another point left (its derivatives stay): the
         * same bytes; an unprepared chain is refused and its output untouched */
        cmKcOut o3;
        const size_t j = (i + 3) % (sizeof q / sizeof q[0]);
        ENSURE(cm_kcEval(&c, q[j][0], q[j][1], NULL, &o3) == 0);
        ENSURE(cm_kcEvalValues(&c, q[i][0], q[i][1], &o3) == 0);
        ENSURE(memcmp(&o1, &o3, sizeof o1) == 0);
        memcpy(&o3, &o2, sizeof o3);
        ENSURE(cm_kcEvalValues(&u, 0.3, 0.2, &o3) == -1);
        ENSURE(memcmp(&o3, &o2, sizeof o3) == 0);
      }
      if (t < 2) {
        /* Linear2D at q1 = +-0 takes the Linear formula only for finite q1 coefficients:
         * with an infinite one inf 0 = NaN, as on the direct path */
        ENSURE(c.q1zero == 1);
        cmKcModel* m = c.kin[0];
        double keep = m->c[CM_KC_TZ][2];
        m->c[CM_KC_TZ][2] = INFINITY;
        cm_kcPrepare(&c);
        ENSURE(c.prep == 2 && c.q1zero == 0);
        u = c;
        u.prep = 0;
        cmKcOut o1, o2;
        ENSURE(cm_kcEval(&c, 0.02, 0.0, NULL, &o1) == 0);
        ENSURE(cm_kcEval(&u, 0.02, 0.0, NULL, &o2) == 0);
        ENSURE(isnan(o1.t[2]) && memcmp(&o1, &o2, sizeof o1) == 0);
        m->c[CM_KC_TZ][2] = keep;
        cm_kcPrepare(&c);
      }
      /* a sign that is not +-1: not prepared, the direct path */
      c.kin[0]->s[3] = 0.5;
      cm_kcPrepare(&c);
      ENSURE(c.prep == 0);
      c.kin[0]->s[3] = 1.0;
      c.kin[0]->q1s = 2.0;
      cm_kcPrepare(&c);
      ENSURE(c.prep == 0);
      cm_kcFree(&c);
      cmi_free(f);
      cmi_diagFree(&dg);
    }
}

const cmtTest test_kc[] = {
    {"kc.linear2d_eq18", linear2d_eq18},
    {"kc.mirror_right", mirror_right},
    {"kc.linear_paths", linear_paths},
    {"kc.prepared", prepared},
    {"kc.chain_sides", chain_sides},
    {"kc.rot_zxy", rot_zxy},
    {"kc.coeffconst", coeffconst},
    {"kc.coeffconst_fr2", coeffconst_fr2},
    {"kc.displacelin", displacelin},
    {"kc.coefflin1d", coefflin1d},
    {"kc.mapnl", mapnl},
    {"kc.example_545", example_545},
    {"kc.errors", errors},
    {"kc.fname", fname},
    {"kc.vehicles", vehicles},
    {"kc.corpus", corpus},
    {NULL, NULL},
};
