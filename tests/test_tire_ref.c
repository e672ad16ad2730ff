/* test_tire_ref.c - MF 5.2 against a second, deliberately plain evaluation written here
 * from the equation text of spec 10.4 (EQ 107-172, 185, 188 in their ADAMS-conformity
 * form), for the public example file ../shared/tires/MagicFormula52_Paramerters.tir
 * (CMSIM_TIRES overrides): pure and combined slip, loads 0.5/1/1.5 FNOMIN, camber
 * 0/+-3 deg. Then the checks that need no oracle: slip stiffnesses equal finite-difference
 * slopes, and every MF 5.2 set (example files and corpus) gives finite, bounded forces over
 * alpha +-90 deg, kappa +-1, Fz 0 .. 3 FNOMIN.
 *
 * The reference uses only what the spec writes; every scale factor of the example file
 * is 1 (the test checks that first), so lambda terms are left out, and mu = 1. */
#include <stdlib.h>
#include <string.h>

#include "lib_corpus.h"
#include "test.h"
#include "tir.h"
#include "tire/tire_mf52.h"

static const double PI = 3.14159265358979323846;

static const char* tiresDir(void) { return lc_envOr("CMSIM_TIRES", "../shared/tires"); }

static int loadExample(cmTireMF52Coef* c) {
  char path[4096];
  snprintf(path, sizeof path, "%s/MagicFormula52_Paramerters.tir", tiresDir());
  return lc_readTir(path, c, __FILE__, __LINE__);
}

static double sgnp(double x) { return x >= 0 ? 1 : -1; }
static double atMost1(double e) { return e > 1 ? 1 : e; }

/* D sin[C atan{B x - E (B x - atan B x)}] (EQ 93), and the cosine form of EQ 154/163 */
static double mfs(double b, double cc, double d, double e, double x) {
  return d * sin(cc * atan(b * x - e * (b * x - atan(b * x))));
}
static double mfc(double b, double cc, double e, double x) {
  return cos(cc * atan(b * x - e * (b * x - atan(b * x))));
}

typedef struct Ref {
  double fx0, fy0, fx, fy, mx, my, kx, ky;
} Ref;

/* one plain evaluation at (kappa, alpha, gamma, Fz), vx the rolling speed for My */
static Ref reference(const cmTireMF52Coef* c, double kappa, double alpha, double gamma,
                     double fz, double vx) {
  Ref r;
  const double fz0 = c->FNOMIN, dfz = (fz - fz0) / fz0;
  /* pure longitudinal: EQ 107-109, 112-117 (mu_x with the camber term of EQ 117) */
  double shx = c->PHX1 + c->PHX2 * dfz;
  double kx = kappa + shx;
  double cx = c->PCX1;
  double dx = (c->PDX1 + c->PDX2 * dfz) * (1 - c->PDX3 * gamma * gamma) * fz;
  double ex = atMost1((c->PEX1 + c->PEX2 * dfz + c->PEX3 * dfz * dfz) *
                      (1 - c->PEX4 * sgnp(kx)));
  r.kx = fz * (c->PKX1 + c->PKX2 * dfz) * exp(c->PKX3 * dfz);
  double bx = r.kx / (cx * dx + 1e-6);
  double svx = fz * (c->PVX1 + c->PVX2 * dfz);
  r.fx0 = mfs(bx, cx, dx, ex, kx) + svx;
  /* pure lateral: EQ 119-123 with gamma_y, EQ 124, 127, 129-131, the ADAMS S_Hy */
  double shy = c->PHY1 + c->PHY2 * dfz + c->PHY3 * gamma;
  double ay = alpha + shy;
  double cy = c->PCY1;
  double muy = (c->PDY1 + c->PDY2 * dfz) * (1 - c->PDY3 * gamma * gamma);
  double dy = muy * fz;
  double ey = atMost1((c->PEY1 + c->PEY2 * dfz) * (1 - (c->PEY3 + c->PEY4 * gamma) * sgnp(ay)));
  r.ky = c->PKY1 * fz0 * sin(2 * atan(fz / (c->PKY2 * fz0))) * (1 - c->PKY3 * fabs(gamma));
  double by = r.ky / (cy * dy + 1e-6);
  double svy = fz * ((c->PVY1 + c->PVY2 * dfz) + (c->PVY3 + c->PVY4 * dfz) * gamma);
  r.fy0 = mfs(by, cy, dy, ey, ay) + svy;
  /* combined Fx: EQ 154-161 */
  double shxa = c->RHX1;
  double bxa = c->RBX1 * cos(atan(c->RBX2 * kappa));
  double exa = atMost1(c->REX1 + c->REX2 * dfz);
  r.fx = mfc(bxa, c->RCX1, exa, alpha + shxa) / mfc(bxa, c->RCX1, exa, shxa) * r.fx0;
  /* combined Fy: EQ 162-169, S_Vyk by EQ 171 (gamma_z = gamma, zeta2 = 1) and EQ 172 */
  double shyk = c->RHY1 + c->RHY2 * dfz;
  double byk = c->RBY1 * cos(atan(c->RBY2 * (alpha - c->RBY3)));
  double eyk = atMost1(c->REY1 + c->REY2 * dfz);
  double gyk = mfc(byk, c->RCY1, eyk, kappa + shyk) / mfc(byk, c->RCY1, eyk, shyk);
  double dvyk = muy * fz * (c->RVY1 + c->RVY2 * dfz + c->RVY3 * gamma) * cos(atan(c->RVY4 * alpha));
  double svyk = dvyk * sin(c->RVY5 * atan(c->RVY6 * kappa));
  r.fy = gyk * r.fy0 + svyk;
  /* overturning couple EQ 185 and rolling resistance EQ 188 (combined Fx, Fy) */
  double r0 = c->UNLOADED_RADIUS, vq = vx / c->LONGVL;
  r.mx = fz * r0 * (c->QSX1 - c->QSX2 * gamma + c->QSX3 * r.fy / fz0);
  r.my = -fz * r0 * (c->QSY1 + c->QSY2 * r.fx / fz0 + c->QSY3 * fabs(vq) + c->QSY4 * pow(vq, 4));
  return r;
}

static cmTireOut model(const cmTireMF52Coef* c, double kappa, double alpha, double gamma,
                       double fz, double vx) {
  /* rolling well above VXLOW so that the rolling resistance is fully on */
  cmTireMF52Point p = {kappa, alpha, gamma, fz, 1.0, vx, vx * (1 + kappa)};
  cmTireOut o;
  cm_tireMF52Steady(c, &p, &o);
  return o;
}

/* |a - b| <= tol * max(1, |b|) */
static void near(const char* what, double a, double b, double tol, double k, double al,
                 double g, double fz) {
  if (!(fabs(a - b) <= tol * (fabs(b) > 1 ? fabs(b) : 1)))
    cmt_fail(__FILE__, __LINE__, "%s at kappa %g alpha %g gamma %g Fz %g: %.12g vs reference %.12g",
             what, k, al, g, fz, a, b);
}

static void example_scale_one(void) {
  cmTireMF52Coef c;
  ENSURE(loadExample(&c) == 0);
  const double l[] = {c.LFZO, c.LCX, c.LMUX, c.LEX, c.LKX, c.LHX, c.LVX, c.LGAX, c.LCY,
                      c.LMUY, c.LEY, c.LKY, c.LHY, c.LVY, c.LGAY, c.LXAL, c.LYKA, c.LVYKA,
                      c.LMX, c.LVMX, c.LMY};
  for (size_t i = 0; i < sizeof l / sizeof l[0]; i++) ENSURE_NEAR(l[i], 1, 0);
  ENSURE(c.FNOMIN > 0 && c.LONGVL > 0);
}

static void example_pure(void) {
  cmTireMF52Coef c;
  ENSURE(loadExample(&c) == 0);
  const double loads[] = {0.5, 1.0, 1.5}, gammas[] = {0, 3 * PI / 180, -3 * PI / 180};
  const double slips[] = {-0.5, -0.08, -0.01, 0, 0.004, 0.03, 0.12, 0.9};
  const double alphas[] = {-0.6, -0.1, -0.02, 0, 0.005, 0.05, 0.2, 1.2};
  int n = 0;
  for (int i = 0; i < 3; i++)
    for (int g = 0; g < 3; g++)
      for (int j = 0; j < 8; j++) {
        double fz = loads[i] * c.FNOMIN, ga = gammas[g];
        cmTireOut o = model(&c, slips[j], 0, ga, fz, 20);
        Ref r = reference(&c, slips[j], 0, ga, fz, 20);
        near("Fx0", o.fx0, r.fx0, 1e-9, slips[j], 0, ga, fz);
        o = model(&c, 0, alphas[j], ga, fz, 20);
        r = reference(&c, 0, alphas[j], ga, fz, 20);
        near("Fy0", o.fy0, r.fy0, 1e-9, 0, alphas[j], ga, fz);
        near("Fy (kappa 0)", o.F[1], r.fy, 1e-9, 0, alphas[j], ga, fz);
        near("Mx", o.T[0], r.mx, 1e-9, 0, alphas[j], ga, fz);
        n += 3;
      }
  ENSURE(n == 216);
}

static void example_combined(void) {
  cmTireMF52Coef c;
  ENSURE(loadExample(&c) == 0);
  const double loads[] = {0.5, 1.0, 1.5}, gammas[] = {0, 3 * PI / 180, -3 * PI / 180};
  const double ks[] = {-0.2, -0.03, 0.02, 0.1, 0.4}, as[] = {-0.3, -0.04, 0.01, 0.08, 0.25};
  for (int i = 0; i < 3; i++)
    for (int g = 0; g < 3; g++)
      for (int j = 0; j < 5; j++)
        for (int k = 0; k < 5; k++) {
          double fz = loads[i] * c.FNOMIN, ga = gammas[g];
          cmTireOut o = model(&c, ks[j], as[k], ga, fz, 25);
          Ref r = reference(&c, ks[j], as[k], ga, fz, 25);
          near("Fx", o.F[0], r.fx, 1e-9, ks[j], as[k], ga, fz);
          near("Fy", o.F[1], r.fy, 1e-9, ks[j], as[k], ga, fz);
          near("Mx", o.T[0], r.mx, 1e-9, ks[j], as[k], ga, fz);
          near("My", o.T[1], r.my, 1e-9, ks[j], as[k], ga, fz);
        }
  /* the combined-slip weighting really acts at these points (not a pure-slip copy) */
  cmTireOut o = model(&c, 0.1, 0.08, 0, c.FNOMIN, 25);
  ENSURE(fabs(o.F[0]) < 0.95 * fabs(o.fx0) && fabs(o.F[1]) < 0.95 * fabs(o.fy0));
}

/* Kxk (EQ 113) and Kya (EQ 130) are the slopes of the pure curves where their argument is
 * zero (kappa = -S_Hx, alpha = -S_Hy): B C D = K up to the epsilon of EQ 114/127 */
static void example_slopes(void) {
  cmTireMF52Coef c;
  ENSURE(loadExample(&c) == 0);
  const double loads[] = {0.5, 1.0, 1.5}, gammas[] = {0, 0.04};
  for (int i = 0; i < 3; i++)
    for (int g = 0; g < 2; g++) {
      double fz = loads[i] * c.FNOMIN, ga = gammas[g], dfz = (fz - c.FNOMIN) / c.FNOMIN;
      double k0 = -(c.PHX1 + c.PHX2 * dfz), a0 = -(c.PHY1 + c.PHY2 * dfz + c.PHY3 * ga);
      double h = 1e-6;
      double sx = (model(&c, k0 + h, 0, ga, fz, 20).fx0 - model(&c, k0 - h, 0, ga, fz, 20).fx0) / (2 * h);
      double sy = (model(&c, 0, a0 + h, ga, fz, 20).fy0 - model(&c, 0, a0 - h, ga, fz, 20).fy0) / (2 * h);
      Ref r = reference(&c, 0, 0, ga, fz, 20);
      near("dFx0/dkappa", sx, r.kx, 1e-6, k0, 0, ga, fz);
      near("dFy0/dalpha", sy, r.ky, 1e-6, 0, a0, ga, fz);
      ENSURE(r.kx > 0 && r.ky < 0);   /* Fy opposes a positive slip angle */
    }
}

/* ---- every MF 5.2 set: finite and bounded over the whole input range ---------------- */

static int isTir(const char* name) {
  size_t n = strlen(name);
  return n > 4 && strcasecmp(name + n - 4, ".tir") == 0;
}

typedef struct Sweep {
  int nsets, nbad;
} Sweep;

static void sweepSet(Sweep* s, const char* path, const cmTireMF52Coef* c) {
  cmTireMF52Cfg cfg;
  cm_tireMF52CfgDefaults(&cfg);
  cmTireMF52 t;
  cm_tireMF52Init(&t, c, &cfg);
  double fmax = 0;   /* max |Fx|, |Fy| over Fz */
  int bad = 0;
  for (int i = 0; i <= 12; i++) {
    double fz = 3 * c->FNOMIN * i / 12;
    for (int a = -9; a <= 9; a++) {
      double alpha = a * 10 * PI / 180;
      for (int k = -10; k <= 10; k++) {
        double kappa = k * 0.1;
        cmTireOut o;
        cmTireMF52Point p = {kappa, alpha, 0.05, fz, 1.0, 15, 15 * (1 + kappa)};
        cm_tireMF52Steady(c, &p, &o);
        /* the same through the interface: |alpha| = 90 deg is a purely lateral contact
         * velocity, so build the velocity from the angle instead of tan() */
        cmTireIn in = {{15 * cos(alpha), -15 * sin(alpha), 0}, 0, fz, 0.05, 1, 0.001};
        double re = cm_tireMF52Re(c, fz);
        in.omega = re > 0 ? in.vP[0] * (1 + kappa) / re : 0;
        cmTireOut e;
        cm_tireMF52Eval(&t, &in, &e);
        for (int j = 0; j < 3; j++) {
          if (!isfinite(o.F[j]) || !isfinite(o.T[j]) || !isfinite(e.F[j]) || !isfinite(e.T[j]))
            bad = 1;
          if (j < 2 && fz > 0 && fabs(o.F[j]) / fz > fmax) fmax = fabs(o.F[j]) / fz;
          if (j < 2 && fz > 0 && fabs(e.F[j]) / fz > fmax) fmax = fabs(e.F[j]) / fz;
        }
      }
    }
  }
  /* bounded: no force component above 5 Fz (racing-tire fits reach ~3.7 when their
   * curves are extrapolated to 3 FNOMIN and full slip) */
  if (bad || !(fmax < 5)) {
    cmt_fail(__FILE__, __LINE__, "%s: %s (max |F|/Fz %g)", path,
             bad ? "non-finite output" : "force too large", fmax);
    s->nbad++;
  }
  s->nsets++;
}

static void sweepFile(void* ctx, const char* path, const char* name) {
  Sweep* s = ctx;
  if (!isTir(name)) return;
  cmTireMF52Coef c;
  cmTireMF52Cfg cfg;
  cmiDiag dg;
  cmi_diagInit(&dg);
  /* MF 6.x files are refused by the reader (tested in test_tire.c): not swept */
  if (cmi_tirLoad(path, &c, &cfg, &dg) == 0 && !cm_tireMF52Check(&c)) sweepSet(s, path, &c);
  cmi_diagFree(&dg);
}

static void range_finite(void) {
  Sweep s = {0, 0};
  lc_walk(tiresDir(), -1, 0, sweepFile, &s);
  int nshared = s.nsets;
  lc_walk(lc_corpusDir(), -1, 0, sweepFile, &s);
  ENSURE(nshared == 1);          /* the MF 5.2 example (the MF 6.1 one is refused) */
  ENSURE(s.nsets >= 6);          /* and the corpus MF 5.x .tir files */
  ENSURE(s.nbad == 0);
}

const cmtTest test_tire_ref[] = {
    {"tire_ref.example_scale_one", example_scale_one},
    {"tire_ref.example_pure", example_pure},
    {"tire_ref.example_combined", example_combined},
    {"tire_ref.example_slopes", example_slopes},
    {"tire_ref.range_finite", range_finite},
    {NULL, NULL},
};
