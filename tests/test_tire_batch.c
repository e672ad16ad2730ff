/* test_tire_batch.c - the four-lane MF 5.2 evaluation (cm_tireMF52BatchEval) against the
 * one-tire cm_tireMF52Eval, bit for bit: four tires with different coefficient sets (one
 * fitted for the other side, EQ 188 and EQ 189 rolling resistance, lambda_mu = 0, curvature
 * factors above 1, mu_x < 0, the G_xa0 / G_yk0 ~ 0 fallbacks), both mounting sides,
 * transient on and off, driven through random inputs that visit every branch of the model
 * (Fz <= 0, mu = 0, standstill and crawling, reversing, large slip, slip angles near
 * +-pi/2, dt = 0) with random sets of active lanes. Also: inactive lanes keep their outputs
 * and states, lanes beyond n are ignored, a changed coefficient needs BatchInit again, and
 * the AVX2 clone of the kernel gives the bits of the baseline one. */
#include <stdint.h>
#include <stdlib.h>

#include "lib_corpus.h"
#include "lib_num.h"
#include "test.h"
#include "tire/tire_mf52.h"

static uint64_t rng = 0x9e3779b97f4a7c15u;

static double urand(void) { return ln_urand(&rng); }

static double uni(double a, double b) { return a + (b - a) * urand(); }

/* four coefficient sets from the demo .tir; 0 on success */
static int coefSets(cmTireMF52Coef c[4]) {
  char path[4096];
  snprintf(path, sizeof path, "%s/Tire/MagicFormula52_Paramerters.tir", cmt_datadir());
  if (lc_readTir(path, &c[0], __FILE__, __LINE__) != 0) return -1;
  c[1] = c[2] = c[3] = c[0];
  /* fitted for the other side; EQ 189 instead of EQ 188; VXLOW below the floor */
  c[1].TYRESIDE = c[0].TYRESIDE == CM_TIRE_LEFT ? CM_TIRE_RIGHT : CM_TIRE_LEFT;
  c[1].PCX1 *= 1.05;
  c[1].QSY1 = c[1].QSY2 = 0;
  c[1].VXLOW = 0;
  /* lambda_mu 0 (EQ 202 branches), G_xa0 and G_yk0 ~ 0 (B huge: cos(C atan(huge)) ~ 6e-17) */
  c[2].LMUX = c[2].LMUY = 0;
  c[2].RBX1 = 1e20;
  c[2].RHX1 = 0.01;
  c[2].RCX1 = 1;
  c[2].RBY1 = 1e20;
  c[2].RHY1 = 0.01;
  c[2].RCY1 = 1;
  /* curvature factors > 1 capped, mu_x < 0 at camber, LONGVL default */
  c[3].PEX1 = 2;
  c[3].PEY1 = 2;
  c[3].QEZ1 = 2;
  c[3].PDX3 = 400;
  c[3].PDY3 = 400;
  c[3].LONGVL = 0;
  return 0;
}

static void cfgs(cmTireMF52Cfg g[4]) {
  for (int k = 0; k < 4; k++) cm_tireMF52CfgDefaults(&g[k]);
  g[0].transient = 1;
  g[2].transient = 1;
  g[3].transient = 1;
  g[0].side = CM_TIRE_LEFT;
  g[1].side = CM_TIRE_LEFT;
  g[2].side = CM_TIRE_RIGHT;
  g[3].side = CM_TIRE_RIGHT;
  g[3].vMinSlip = 0;   /* below the floor */
}

/* one random input visiting the branches */
static cmTireIn randIn(double re) {
  cmTireIn in;
  double r = urand();
  double vx = r < 0.6 ? uni(-5, 40) : r < 0.8 ? uni(-0.4, 0.4) : r < 0.9 ? 0 : uni(-40, -5);
  double alpha = urand() < 0.2 ? uni(1.4, 1.5707) * (urand() < 0.5 ? -1 : 1) : uni(-0.3, 0.3);
  double kappa = urand() < 0.2 ? uni(-1, 3) : uni(-0.1, 0.1);
  in.vP[0] = vx;
  in.vP[1] = urand() < 0.1 ? uni(-3, 3) : fabs(vx) * tan(alpha);
  in.vP[2] = 0;
  in.omega = urand() < 0.1 ? uni(-50, 150) : vx * (1 + kappa) / re;
  r = urand();
  in.fz = r < 0.1 ? 0 : r < 0.15 ? -uni(0, 500) : r < 0.2 ? uni(0, 50) : uni(100, 12000);
  in.camber = uni(-0.1, 0.1);
  in.mu = urand() < 0.1 ? 0 : urand() < 0.05 ? -0.5 : uni(0.1, 1.3);
  in.dt = urand() < 0.05 ? 0 : 1e-3;
  return in;
}

/* the four coefficient sets and options, each tire twice (a and s, identical): 0 on success */
static int twins(cmTireMF52Coef c[4], cmTireMF52Cfg g[4], cmTireMF52 a[4], cmTireMF52 s[4]) {
  if (coefSets(c) != 0) return -1;
  cfgs(g);
  for (int k = 0; k < 4; k++) {
    cm_tireMF52Init(&a[k], &c[k], &g[k]);
    cm_tireMF52Init(&s[k], &c[k], &g[k]);
  }
  return 0;
}

/* twins() and a batch of four over each set (ba over a, bs over s): 0 on success */
static int twinBatches(cmTireMF52Coef c[4], cmTireMF52Cfg g[4], cmTireMF52 a[4], cmTireMF52 s[4],
                       cmTireMF52Batch* ba, cmTireMF52Batch* bs) {
  if (twins(c, g, a, s) != 0) return -1;
  cmTireMF52* const ta[4] = {&a[0], &a[1], &a[2], &a[3]};
  cmTireMF52* const ts[4] = {&s[0], &s[1], &s[2], &s[3]};
  cm_tireMF52BatchInit(ba, ta, 4);
  cm_tireMF52BatchInit(bs, ts, 4);
  return 0;
}

static int sameBits(const void* a, const void* b, size_t n) { return memcmp(a, b, n) == 0; }

/* lane k of the batch == the one-tire evaluation of an identical twin, outputs and states */
static void batch_equals_single(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  cmTireMF52 a[4], s[4];
  if (twins(c, g, a, s) != 0) return;
  cmTireMF52* const ta[4] = {&a[0], &a[1], &a[2], &a[3]};
  cmTireMF52Batch b;
  cm_tireMF52BatchInit(&b, ta, 4);
  double re = cm_tireMF52Re(&c[0], 4000);
  int lanes = 0, zeroLoad = 0, transientMoved = 0;
  for (int step = 0; step < 40000; step++) {
    unsigned active = (unsigned)(urand() * 16) & 0xfu;
    cmTireIn in[4];
    cmTireOut ob[4], os[4], keep;
    memset(&keep, 0xa5, sizeof keep);
    for (int k = 0; k < 4; k++) {
      in[k] = randIn(re);
      ob[k] = keep;
    }
    double u0[4], v0[4];
    for (int k = 0; k < 4; k++) u0[k] = a[k].u, v0[k] = a[k].v;
    cm_tireMF52BatchEval(&b, active, in, ob);
    for (int k = 0; k < 4; k++) {
      if (!(active >> k & 1u)) {   /* untouched */
        ENSURE(sameBits(&ob[k], &keep, sizeof keep));
        ENSURE(sameBits(&a[k].u, &u0[k], sizeof u0[k]) && sameBits(&a[k].v, &v0[k], sizeof v0[k]));
        continue;
      }
      cm_tireMF52Eval(&s[k], &in[k], &os[k]);
      if (!sameBits(&ob[k], &os[k], sizeof os[k]) || !sameBits(&a[k].u, &s[k].u, sizeof a[k].u) ||
          !sameBits(&a[k].v, &s[k].v, sizeof a[k].v)) {
        cmt_fail(__FILE__, __LINE__,
                 "step %d lane %d: batch Fx %.17g Fy %.17g Mz %.17g u %.17g, single Fx %.17g "
                 "Fy %.17g Mz %.17g u %.17g",
                 step, k, ob[k].F[0], ob[k].F[1], ob[k].T[2], a[k].u, os[k].F[0], os[k].F[1],
                 os[k].T[2], s[k].u);
        return;
      }
      lanes++;
      if (!(in[k].fz > 0)) zeroLoad++;
      if (a[k].u != 0) transientMoved++;
    }
  }
  /* the random stream did reach the branches it is meant to */
  ENSURE(lanes > 70000 && zeroLoad > 5000 && transientMoved > 10000);
}

/* n < 4: the lanes beyond n are not evaluated even if their bits are set */
static void lanes_beyond_n(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  if (coefSets(c) != 0) return;
  cfgs(g);
  cmTireMF52 a[2], s[2];
  for (int k = 0; k < 2; k++) {
    cm_tireMF52Init(&a[k], &c[k], &g[k]);
    cm_tireMF52Init(&s[k], &c[k], &g[k]);
  }
  cmTireMF52* const ta[2] = {&a[0], &a[1]};
  cmTireMF52Batch b;
  cm_tireMF52BatchInit(&b, ta, 2);
  double re = cm_tireMF52Re(&c[0], 4000);
  for (int step = 0; step < 200; step++) {
    cmTireIn in[4];
    cmTireOut ob[4], os, keep;
    memset(&keep, 0x5a, sizeof keep);
    for (int k = 0; k < 4; k++) {
      in[k] = randIn(re);
      ob[k] = keep;
    }
    cm_tireMF52BatchEval(&b, 0xfu, in, ob);
    for (int k = 0; k < 2; k++) {
      cm_tireMF52Eval(&s[k], &in[k], &os);
      ENSURE(sameBits(&ob[k], &os, sizeof os));
    }
    ENSURE(sameBits(&ob[2], &keep, sizeof keep) && sameBits(&ob[3], &keep, sizeof keep));
  }
  /* nothing at all for active = 0 */
  cmTireIn in[4] = {randIn(re), randIn(re), randIn(re), randIn(re)};
  cmTireOut o[4], keep;
  memset(&keep, 0x5a, sizeof keep);
  o[0] = o[1] = keep;
  double u = a[0].u;
  cm_tireMF52BatchEval(&b, 0, in, o);
  ENSURE(sameBits(&o[0], &keep, sizeof keep) && sameBits(&o[1], &keep, sizeof keep));
  ENSURE(a[0].u == u);
}

/* the lane block is a copy: a coefficient changed after BatchInit is seen once BatchInit
 * runs again (the one-tire path builds its block each call and sees it at once) */
static void reinit_after_change(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  if (coefSets(c) != 0) return;
  cfgs(g);
  g[0].transient = 0;
  cmTireMF52 a, s;
  cm_tireMF52Init(&a, &c[0], &g[0]);
  cm_tireMF52Init(&s, &c[0], &g[0]);
  cmTireMF52* const ta[1] = {&a};
  cmTireMF52Batch b;
  cm_tireMF52BatchInit(&b, ta, 1);
  double re = cm_tireMF52Re(&c[0], 4000);
  cmTireIn in = {{20, 8.0, 0}, 20 / re, 4000, 0.01, 1, 1e-3};   /* alpha 0.38: sliding, Fy ~ D */
  cmTireOut ob, os;
  c[0].PDY1 *= 0.8;   /* less lateral grip */
  cm_tireMF52Eval(&s, &in, &os);
  cm_tireMF52BatchEval(&b, 1u, &in, &ob);
  ENSURE(fabs(ob.F[1]) > fabs(os.F[1]) * 1.05);   /* stale: still the old grip */
  cm_tireMF52BatchInit(&b, ta, 1);
  cm_tireMF52BatchEval(&b, 1u, &in, &ob);
  ENSURE(sameBits(&ob, &os, sizeof os));
}

/* the AVX2 clone and the baseline kernel: the same bits on the same random stream */
static void isa_identical(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  cmTireMF52 a[4], s[4];
  cmTireMF52Batch ba, bs;
  if (twinBatches(c, g, a, s, &ba, &bs) != 0) return;
  double re = cm_tireMF52Re(&c[0], 4000);
  if (getenv("CMT_FM_VERBOSE"))
    printf("tire_batch.isa_identical: AVX2 clone %s\n",
           cm_tireMF52HaveAvx2() ? "runs" : "not available (baseline twice)");
  for (int step = 0; step < 20000; step++) {
    cmTireIn in[4];
    cmTireOut oa[4], os[4];
    for (int k = 0; k < 4; k++) in[k] = randIn(re);
    cm_tireMF52BatchEvalIsa(&ba, 0xfu, in, oa, 2);
    cm_tireMF52BatchEvalIsa(&bs, 0xfu, in, os, 1);
    for (int k = 0; k < 4; k++) {
      if (!sameBits(&oa[k], &os[k], sizeof os[k]) || !sameBits(&a[k].u, &s[k].u, sizeof a[k].u) ||
          !sameBits(&a[k].v, &s[k].v, sizeof a[k].v)) {
        cmt_fail(__FILE__, __LINE__,
                 "step %d lane %d: AVX2 Fx %.17g Fy %.17g, baseline %.17g %.17g", step, k,
                 oa[k].F[0], oa[k].F[1], os[k].F[0], os[k].F[1]);
        return;
      }
    }
  }
}

/* lanes whose sin, cos, tan or exp arguments leave the polynomials' range (a huge camber:
 * tan of alpha_t, EQ 136-137; a huge load: the exponentials of EQ 113, 192): the kernel
 * collects them and evaluates the batch again with libm for them; the bits are those of the
 * kernel that checks at every call (isa 3), also for the lanes beside them */
static void range_recheck(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  cmTireMF52 a[4], s[4];
  cmTireMF52Batch ba, bs;
  if (twinBatches(c, g, a, s, &ba, &bs) != 0) return;
  double re = cm_tireMF52Re(&c[0], 4000);
  int outLanes = 0;
  for (int step = 0; step < 4000; step++) {
    cmTireIn in[4];
    cmTireOut oa[4], os[4];
    for (int k = 0; k < 4; k++) {
      in[k] = randIn(re);
      double r = urand();
      if (r < 0.1) in[k].camber = uni(1e6, 1e18) * (urand() < 0.5 ? -1 : 1);
      else if (r < 0.2) in[k].fz = uni(1e6, 1e9);
      if (r < 0.2) outLanes++;
    }
    unsigned active = (unsigned)(urand() * 16) & 0xfu;
    cm_tireMF52BatchEvalIsa(&ba, active, in, oa, 0);
    cm_tireMF52BatchEvalIsa(&bs, active, in, os, 3);
    for (int k = 0; k < 4; k++) {
      if (!(active >> k & 1u)) continue;
      if (!sameBits(&oa[k], &os[k], sizeof os[k]) || !sameBits(&a[k].u, &s[k].u, sizeof a[k].u) ||
          !sameBits(&a[k].v, &s[k].v, sizeof a[k].v)) {
        cmt_fail(__FILE__, __LINE__,
                 "step %d lane %d (camber %g, Fz %g): Fx %.17g Mz %.17g, checked %.17g %.17g",
                 step, k, in[k].camber, in[k].fz, oa[k].F[0], oa[k].T[2], os[k].F[0],
                 os[k].T[2]);
        return;
      }
    }
  }
  ENSURE(outLanes > 500);
}

/* the relaxation states held at |kappa'|, |tan alpha'| <= CM_TIRE_MAXSLIP (10): a spinning
 * or locked wheel (steady kappa +-20) and a sideways slide (tan alpha +-30) settle at
 * kappa' = +-10 and alpha' = +-atan 10, a milder slip (kappa 4, tan alpha -3) at its own
 * value, lane by lane in one batch (both clamps of the lane form, their signs and order) */
static void relax_clamp(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  if (coefSets(c) != 0) return;
  cfgs(g);
  cmTireMF52Cfg cfg = g[0];
  cfg.side = c[0].TYRESIDE;   /* not mirrored */
  cfg.transient = 1;
  cmTireMF52 a[4];
  for (int k = 0; k < 4; k++) cm_tireMF52Init(&a[k], &c[0], &cfg);
  cmTireMF52* const ta[4] = {&a[0], &a[1], &a[2], &a[3]};
  cmTireMF52Batch b;
  cm_tireMF52BatchInit(&b, ta, 4);
  const double vx = 5, fz = 4000, re = cm_tireMF52Re(&c[0], fz);
  const double kap[4] = {20, -20, 4, 0}, tana[4] = {0, 0, -3, 30};
  for (int pass = 0; pass < 2; pass++) {
    cmTireIn in[4];
    cmTireOut o[4];
    for (int k = 0; k < 4; k++) {
      int j = pass ? 3 - k : k;   /* the same cases in other lanes */
      in[k] = (cmTireIn){{vx, vx * tana[j], 0}, vx * (1 + kap[j]) / re, fz, 0, 1, 1e-3};
      a[k].u = a[k].v = 0;
    }
    for (int step = 0; step < 3000; step++) cm_tireMF52BatchEval(&b, 0xfu, in, o);
    for (int k = 0; k < 4; k++) {
      int j = pass ? 3 - k : k;
      double ek = j == 0 ? 10 : j == 1 ? -10 : kap[j];
      double ea = j == 3 ? atan(10) : atan(tana[j]);
      if (!(fabs(o[k].slip - ek) <= 1e-9 && fabs(o[k].alpha - ea) <= 1e-9)) {
        cmt_fail(__FILE__, __LINE__, "pass %d lane %d: kappa' %.17g (expected %g), alpha' %.17g (%.17g)",
                 pass, k, o[k].slip, ek, o[k].alpha, ea);
        return;
      }
    }
  }
}

/* batches of one and two tires run the paired kernel (two lane calls packed into one):
 * its outputs and states, bit for bit, against the four-lane kernel on the same batch
 * (CM_MF52_ISA_FOUR) and against cm_tireMF52Eval, for the baseline and the AVX2 copy, and
 * for the paired kernel that checks the range at each call (isa 3) where a lane's
 * arguments leave the polynomials (a huge camber or load: the paired rerun). Tires of
 * every coefficient set, in every pairing (mirrored, EQ 189, lambda_mu 0, the G ~ 0
 * fallbacks, capped curvature factors), transient on and off, random active lanes. */
static void paired_equals_four(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  if (coefSets(c) != 0) return;
  cfgs(g);
  const int sets[6][2] = {{0, 1}, {2, 3}, {1, 2}, {3, 0}, {2, 2}, {1, 3}};
  double re = cm_tireMF52Re(&c[0], 4000);
  int lanes = 0, zeroLoad = 0, noGrip = 0, moved = 0, outLanes = 0;
  for (int n = 1; n <= 2; n++)
    for (int si = 0; si < 6; si++)
      for (int isa = 1; isa <= 3; isa++) {
        /* p: the paired batch, f: the four-lane kernel on an identical batch, s: one tire
         * at a time; three identical copies of each tire */
        cmTireMF52 p[2], f[2], s1[2];
        for (int k = 0; k < n; k++) {
          int j = sets[si][k];
          cm_tireMF52Init(&p[k], &c[j], &g[j]);
          cm_tireMF52Init(&f[k], &c[j], &g[j]);
          cm_tireMF52Init(&s1[k], &c[j], &g[j]);
        }
        cmTireMF52* const tp[2] = {&p[0], &p[1]};
        cmTireMF52* const tf[2] = {&f[0], &f[1]};
        cmTireMF52Batch bp, bf;
        cm_tireMF52BatchInit(&bp, tp, n);
        cm_tireMF52BatchInit(&bf, tf, n);
        for (int step = 0; step < 3000; step++) {
          cmTireIn in[2];
          cmTireOut op[2], of[2], os, keep;
          memset(&keep, 0xa5, sizeof keep);
          for (int k = 0; k < 2; k++) {
            in[k] = randIn(re);
            if (isa == 3 && urand() < 0.1) {   /* out of the polynomials' range */
              if (urand() < 0.5) in[k].camber = uni(1e6, 1e18) * (urand() < 0.5 ? -1 : 1);
              else in[k].fz = uni(1e6, 1e9);
              outLanes++;
            }
            op[k] = of[k] = keep;
          }
          unsigned active = (unsigned)(urand() * 4) & ((1u << n) - 1u);
          /* isa 3: the paired kernel of the AVX2 / baseline choice (recheck on a lane out
           * of range) against the four-lane one checking at each call */
          cm_tireMF52BatchEvalIsa(&bp, active, in, op, isa == 3 ? 0 : isa);
          cm_tireMF52BatchEvalIsa(&bf, active, in, of, isa | CM_MF52_ISA_FOUR);
          for (int k = 0; k < n; k++) {
            if (!(active >> k & 1u)) {
              ENSURE(sameBits(&op[k], &keep, sizeof keep));
              continue;
            }
            cm_tireMF52Eval(&s1[k], &in[k], &os);
            if (!sameBits(&op[k], &of[k], sizeof of[k]) || !sameBits(&op[k], &os, sizeof os) ||
                !sameBits(&p[k].u, &f[k].u, sizeof p[k].u) ||
                !sameBits(&p[k].v, &f[k].v, sizeof p[k].v) ||
                !sameBits(&p[k].u, &s1[k].u, sizeof p[k].u) ||
                !sameBits(&p[k].v, &s1[k].v, sizeof p[k].v)) {
              cmt_fail(__FILE__, __LINE__,
                       "n %d set %d isa %d step %d lane %d: paired Fx %.17g Fy %.17g Mz %.17g "
                       "u %.17g, four-lane %.17g %.17g %.17g %.17g, single %.17g %.17g %.17g",
                       n, si, isa, step, k, op[k].F[0], op[k].F[1], op[k].T[2], p[k].u,
                       of[k].F[0], of[k].F[1], of[k].T[2], f[k].u, os.F[0], os.F[1], os.T[2]);
              return;
            }
            lanes++;
            if (!(in[k].fz > 0)) zeroLoad++;
            if (!(in[k].mu > 0)) noGrip++;
            if (p[k].u != 0 || p[k].v != 0) moved++;
          }
          if (n == 1) ENSURE(sameBits(&op[1], &keep, sizeof keep));   /* beyond n */
        }
      }
  /* the random stream reached the branches: unloaded, mu = 0, the relaxation, the rerun */
  ENSURE(lanes > 40000 && zeroLoad > 3000 && noGrip > 3000 && moved > 10000 && outLanes > 500);
}

/* finite inputs give finite outputs on every lane, also where a branch of the scalar model
 * would have skipped the computation (the blended-away lanes may hold inf or NaN inside) */
static void finite_outputs(void) {
  cmTireMF52Coef c[4];
  cmTireMF52Cfg g[4];
  if (coefSets(c) != 0) return;
  cfgs(g);
  cmTireMF52 a[4];
  for (int k = 0; k < 4; k++) cm_tireMF52Init(&a[k], &c[k], &g[k]);
  cmTireMF52* const ta[4] = {&a[0], &a[1], &a[2], &a[3]};
  cmTireMF52Batch b;
  cm_tireMF52BatchInit(&b, ta, 4);
  double re = cm_tireMF52Re(&c[0], 4000);
  for (int step = 0; step < 20000; step++) {
    cmTireIn in[4];
    cmTireOut o[4];
    for (int k = 0; k < 4; k++) in[k] = randIn(re);
    cm_tireMF52BatchEval(&b, 0xfu, in, o);
    for (int k = 0; k < 4; k++) {
      const double* d = &o[k].F[0];
      for (size_t i = 0; i < sizeof o[k] / sizeof(double); i++) ENSURE(isfinite(d[i]));
      if (!(in[k].fz > 0)) {   /* unloaded: no force, no torque, Fz 0 */
        ENSURE(o[k].F[0] == 0 && o[k].F[1] == 0 && o[k].F[2] == 0);
        ENSURE(o[k].T[0] == 0 && o[k].T[1] == 0 && o[k].T[2] == 0);
      }
    }
  }
}

const cmtTest test_tire_batch[] = {
    {"tire_batch.batch_equals_single", batch_equals_single},
    {"tire_batch.lanes_beyond_n", lanes_beyond_n},
    {"tire_batch.reinit_after_change", reinit_after_change},
    {"tire_batch.isa_identical", isa_identical},
    {"tire_batch.finite_outputs", finite_outputs},
    {"tire_batch.range_recheck", range_recheck},
    {"tire_batch.relax_clamp", relax_clamp},
    {"tire_batch.paired_equals_four", paired_equals_four},
    {NULL, NULL},
};
