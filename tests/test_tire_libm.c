/* test_tire_libm.c - the MF 5.2 model with the fast elementary functions (the lane versions
 * of util/vec4.h and the scalar ones of util/fastmath.h; the library build) against the same
 * source compiled a second time here with libm's atan/sin/cos/tan/exp lane by lane
 * (CMU_FASTMATH_LIBM): same equations, so the two may differ by rounding only. Steady
 * state over a grid of slip, slip angle, camber, load and friction, and a transient run of
 * 4000 steps through the relaxation states. The bound, 1e-13 of the value (or of 1e-4 Fz
 * where a force or torque crosses zero), is what "the fast functions do not move results"
 * means; a wrong coefficient or table entry in vec4.h or fastmath.h misses it by orders. */
#include <stdlib.h>

#include "lib_corpus.h"
#include "test.h"
#include "tir.h"
#include "tire/tire_mf52.h"
#include "tire/tire_slip.h"

/* the libm build of core/tire/tire_mf52.c and tire_slip.c, under other names */
#define cm_tireMF52Keys libm_tireMF52Keys
#define cm_tireMF52Defaults libm_tireMF52Defaults
#define cm_tireMF52Check libm_tireMF52Check
#define cm_tireMF52CfgDefaults libm_tireMF52CfgDefaults
#define cm_tireMF52Re libm_tireMF52Re
#define cm_tireMF52Steady libm_tireMF52Steady
#define cm_tireMF52Init libm_tireMF52Init
#define cm_tireMF52Eval libm_tireMF52Eval
#define cm_tireMF52BatchInit libm_tireMF52BatchInit
#define cm_tireMF52BatchEval libm_tireMF52BatchEval
#define cm_tireMF52BatchEvalIsa libm_tireMF52BatchEvalIsa
#define cm_tireMF52HaveAvx2 libm_tireMF52HaveAvx2
#define cm_tireSlip libm_tireSlip
#define cm_tireLagLong libm_tireLagLong
#define cm_tireLagLat libm_tireLagLat
#define cm_tireKappaLag libm_tireKappaLag
#define cm_tireKappaLagDOm libm_tireKappaLagDOm
#define cm_tireSlopeLow libm_tireSlopeLow
#define cm_tireSlipOut libm_tireSlipOut
#define CMU_FASTMATH_LIBM
const cmTireMF52Key* cm_tireMF52Keys(int* n);
void cm_tireMF52Defaults(cmTireMF52Coef* c);
const char* cm_tireMF52Check(const cmTireMF52Coef* c);
void cm_tireMF52CfgDefaults(cmTireMF52Cfg* cfg);
double cm_tireMF52Re(const cmTireMF52Coef* c, double fz);
void cm_tireMF52Steady(const cmTireMF52Coef* c, const cmTireMF52Point* p, cmTireOut* out);
void cm_tireMF52Init(cmTireMF52* t, const cmTireMF52Coef* c, const cmTireMF52Cfg* cfg);
void cm_tireMF52Eval(cmTireMF52* t, const cmTireIn* in, cmTireOut* out);
void cm_tireMF52BatchInit(cmTireMF52Batch* b, cmTireMF52* const t[], int n);
void cm_tireMF52BatchEval(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                          cmTireOut out[]);
void cm_tireMF52BatchEvalIsa(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                             cmTireOut out[], int isa);
int cm_tireMF52HaveAvx2(void);
void cm_tireSlip(const cmTireIn* in, double m, double re, double vMinSlip, double vMinAlpha,
                 cmTireSlip* s);
double cm_tireLagLong(double u, double vsx, double ax, double sigma, double h);
double cm_tireLagLat(double v, double vsy, double ax, double sigma, double h);
double cm_tireKappaLag(double u, double u0, double sigma, double ax, double vlow, double h);
double cm_tireKappaLagDOm(double re, double sigma, double ax, double vlow, double h);
double cm_tireSlopeLow(double fx, double kappa, double k0, double fpeak);
void cm_tireSlipOut(const cmTireSlip* s, double m, double re, double u, double v, cmTireOut* out);
#include "../core/tire/tire_mf52.c"
#include "../core/tire/tire_slip.c"
#undef cm_tireMF52Keys
#undef cm_tireMF52Defaults
#undef cm_tireMF52Check
#undef cm_tireMF52CfgDefaults
#undef cm_tireMF52Re
#undef cm_tireMF52Steady
#undef cm_tireMF52Init
#undef cm_tireMF52Eval
#undef cm_tireMF52BatchInit
#undef cm_tireMF52BatchEval
#undef cm_tireMF52BatchEvalIsa
#undef cm_tireMF52HaveAvx2
#undef cm_tireSlip
#undef cm_tireLagLong
#undef cm_tireLagLat
#undef cm_tireKappaLag
#undef cm_tireKappaLagDOm
#undef cm_tireSlopeLow
#undef cm_tireSlipOut

#define REL 1e-13

static int loadDemo(cmTireMF52Coef* c) {
  char path[4096];
  snprintf(path, sizeof path, "%s/Tire/MagicFormula52_Paramerters.tir", cmt_datadir());
  return lc_readTir(path, c, __FILE__, __LINE__);
}

static double worst;   /* largest |fast - libm| / scale seen, for the message */

/* every output of the two; scale: the value, for forces and torques at least 1e-4 Fz */
static int same(const char* what, const cmTireOut* a, const cmTireOut* b, double fz, int step) {
  const double av[] = {a->F[0], a->F[1], a->F[2], a->T[0], a->T[1], a->T[2], a->fx0, a->fy0,
                       a->mz0, a->slip, a->alpha, a->re, a->u, a->v, a->mzGyr};
  const double bv[] = {b->F[0], b->F[1], b->F[2], b->T[0], b->T[1], b->T[2], b->fx0, b->fy0,
                       b->mz0, b->slip, b->alpha, b->re, b->u, b->v, b->mzGyr};
  for (size_t i = 0; i < sizeof av / sizeof av[0]; i++) {
    double floor = i < 9 || i == 14 ? 1e-4 * fz : 1e-12;   /* forces, torques; slips, lengths */
    double sc = fabs(bv[i]) > floor ? fabs(bv[i]) : floor;
    double e = fabs(av[i] - bv[i]) / sc;
    if (e > worst) worst = e;
    if (!(e <= REL)) {
      cmt_fail(__FILE__, __LINE__,
               "%s: output %zu (step %d): fast %.17g libm %.17g (%.3g relative)", what, i, step,
               av[i], bv[i], e);
      return 0;
    }
  }
  return 1;
}

static void steady_grid(void) {
  cmTireMF52Coef c;
  if (loadDemo(&c) != 0) return;
  const double ks[] = {-1, -0.3, -0.1, -0.03, -0.01, -1e-4, 0, 0.005, 0.02, 0.08, 0.2, 0.5, 1};
  const double as[] = {-1.4, -0.5, -0.2, -0.08, -0.02, -0.003, 0, 0.004, 0.03, 0.1, 0.3, 0.7, 1.2};
  const double gs[] = {-0.1, 0, 0.05};
  const double fzs[] = {100, 1000, 4000, 8000, 15000};
  const double mus[] = {1, 0.3};
  int n = 0;
  worst = 0;
  for (size_t i = 0; i < sizeof ks / sizeof ks[0]; i++)
    for (size_t j = 0; j < sizeof as / sizeof as[0]; j++)
      for (size_t g = 0; g < sizeof gs / sizeof gs[0]; g++)
        for (size_t f = 0; f < sizeof fzs / sizeof fzs[0]; f++)
          for (size_t m = 0; m < sizeof mus / sizeof mus[0]; m++) {
            cmTireMF52Point p = {ks[i], as[j], gs[g], fzs[f], mus[m], 20, 20 * (1 + ks[i])};
            cmTireOut a, b;
            cm_tireMF52Steady(&c, &p, &a);
            libm_tireMF52Steady(&c, &p, &b);
            if (!same("steady", &a, &b, fzs[f], n)) return;
            n++;
          }
  ENSURE(n == 13 * 13 * 3 * 5 * 2);
  if (getenv("CMT_FM_VERBOSE")) printf("tire_libm.steady_grid: %d points, worst %.3g\n", n, worst);
}

/* both builds through the same input history, transient (relaxation and gyroscopic couple),
 * mounted on the mirrored side; the states must stay together too */
static void transient_run(void) {
  cmTireMF52Coef c;
  if (loadDemo(&c) != 0) return;
  cmTireMF52Cfg cfg;
  cm_tireMF52CfgDefaults(&cfg);
  cfg.transient = 1;
  cfg.side = CM_TIRE_RIGHT;
  cmTireMF52 a, b;
  cm_tireMF52Init(&a, &c, &cfg);
  libm_tireMF52Init(&b, &c, &cfg);
  worst = 0;
  for (int k = 0; k < 4000; k++) {
    double t = k * 1e-3, v = 25 - 5 * t;   /* braking from 25 m/s while steering */
    double al = 0.12 * sin(2.1 * t), ka = 0.15 * sin(0.9 * t) * sin(0.9 * t);
    double fz = 4000 + 2500 * sin(3.3 * t);
    double re = cm_tireMF52Re(&c, fz);
    cmTireIn in = {{v, v * tan(al), 0}, v * (1 - ka) / re, fz, 0.03 * sin(1.7 * t), 1, 1e-3};
    cmTireOut oa, ob;
    cm_tireMF52Eval(&a, &in, &oa);
    libm_tireMF52Eval(&b, &in, &ob);
    if (!same("transient", &oa, &ob, fz, k)) return;
  }
  if (getenv("CMT_FM_VERBOSE")) printf("tire_libm.transient_run: worst %.3g\n", worst);
}

const cmtTest test_tire_libm[] = {
    {"tire_libm.steady_grid", steady_grid},
    {"tire_libm.transient_run", transient_run},
    {NULL, NULL},
};
