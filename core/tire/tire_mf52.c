/* tire_mf52.c - Magic Formula 5.2, spec 10.4, with the ADAMS-conformity changes
 * the spec lists. Each line cites its equation; docs/MODELS.md (tire section) says how the
 * flattened equations of the spec text were read. */
#include "tire/tire_mf52.h"

#include "tire/tire_slip.h"
#include "util/fastmath.h"
#include "util/vec4.h"

#include <math.h>
#include <string.h>

#define MF_PI 3.14159265358979323846
#define MF_EPS 1e-6          /* epsilon_x, epsilon_y, epsilon_K of EQ 114/127/141 */

static const cmTireMF52Key keys[] = {
#define CM_MF52_ROW(sect, name, def) {#name, CM_MF52_##sect, offsetof(cmTireMF52Coef, name), def},
    CM_MF52_COEFS(CM_MF52_ROW)
#undef CM_MF52_ROW
};

const cmTireMF52Key* cm_tireMF52Keys(int* n) {
  *n = (int)(sizeof keys / sizeof keys[0]);
  return keys;
}

void cm_tireMF52Defaults(cmTireMF52Coef* c) {
  memset(c, 0, sizeof *c);
#define CM_MF52_DEF(sect, name, def) c->name = def;
  CM_MF52_COEFS(CM_MF52_DEF)
#undef CM_MF52_DEF
  c->TYRESIDE = CM_TIRE_LEFT;
}

const char* cm_tireMF52Check(const cmTireMF52Coef* c) {
  if (!(c->FNOMIN > 0)) return "FNOMIN must be > 0";
  if (!(c->LFZO > 0)) return "LFZO must be > 0";
  if (!(c->UNLOADED_RADIUS > 0)) return "UNLOADED_RADIUS must be > 0";
  if (c->VERTICAL_STIFFNESS < 0) return "VERTICAL_STIFFNESS must be >= 0";
  return NULL;
}

void cm_tireMF52CfgDefaults(cmTireMF52Cfg* cfg) {
  cfg->side = CM_TIRE_LEFT;
  cfg->transient = 0;
  cfg->vMinSlip = 0.25;      /* StandStill.vMax of the corpus MF52 files */
  cfg->vMinAlpha = 0.25;
}

/* cos(atan x) = 1/sqrt(1 + x^2) and sin(2 atan u) = 2u/(1 + u^2) = 2/(u + 1/u): the same
 * functions without two libm calls each (sqrt and division are correctly rounded; the
 * results differ from the composed calls by rounding only, ~1e-16 relative) */
static double cosAtan(double x) { return 1 / sqrt(1 + x * x); }
static double sin2Atan(double u) { return 2 / (u + 1 / u); }

double cm_tireMF52Re(const cmTireMF52Coef* c, double fz) {
  double r0 = c->UNLOADED_RADIUS, cz = c->VERTICAL_STIFFNESS;
  if (!(cz > 0) || !(c->FNOMIN > 0)) return r0;
  double rho = (fz > 0 ? fz : 0) / cz;                                    /* EQ 97 */
  double rhofz0 = c->FNOMIN / cz;                                         /* EQ 99 */
  double rhod = rho / rhofz0;                                             /* EQ 100 */
  return r0 - rhofz0 * (c->FREFF * rhod + c->DREFF * cmu_atan(c->BREFF * rhod)); /* EQ 98 */
}

/* ------------------------------------------------------------ the lane kernel */

/* lane k of the lane block from one coefficient set */
static void lanesSet(cmTireMF52Lanes* L, int k, const cmTireMF52Coef* c) {
#define CM_MF52_LANE_SET(name) L->name[k] = c->name;
  CM_MF52_LANE_COEFS(CM_MF52_LANE_SET)
#undef CM_MF52_LANE_SET
  L->fz0[k] = c->LFZO * c->FNOMIN;                                        /* EQ 94 */
  L->brc[k] = c->QBZ9 * c->LKY / (c->LMUY != 0 ? c->LMUY : 1);            /* EQ 147 */
  L->vref[k] = c->LONGVL > 0 ? c->LONGVL : 10;
  L->vlow[k] = c->VXLOW > CM_TIRE_VFLOOR ? c->VXLOW : CM_TIRE_VFLOOR;
}

/* all four lanes from one set (the one-tire paths): a broadcast store a coefficient */
static void lanesFill(cmTireMF52Lanes* L, const cmTireMF52Coef* c) {
#define CM_MF52_LANE_FILL(name) cmv_store(L->name, cmv_set1(c->name));
  CM_MF52_LANE_COEFS(CM_MF52_LANE_FILL)
#undef CM_MF52_LANE_FILL
  cmv_store(L->fz0, cmv_set1(c->LFZO * c->FNOMIN));                       /* EQ 94 */
  cmv_store(L->brc, cmv_set1(c->QBZ9 * c->LKY / (c->LMUY != 0 ? c->LMUY : 1))); /* EQ 147 */
  cmv_store(L->vref, cmv_set1(c->LONGVL > 0 ? c->LONGVL : 10));
  cmv_store(L->vlow, cmv_set1(c->VXLOW > CM_TIRE_VFLOOR ? c->VXLOW : CM_TIRE_VFLOOR));
}

/* the steady-state operating points of the lanes (already in the coefficients' side
 * convention); calpha = cos(alpha) */
typedef struct MFPts {
  double kappa[4], alpha[4], gamma[4], fz[4], mu[4], vcx[4], vr[4], calpha[4];
  double ekx[4];              /* exp(PKX3 dfz) of EQ 113 (ptsExp) */
} MFPts;

/* what the kernel gives: F, T, fx0, fy0, mz0 and cos[atan(Br alpha_r,eq)] for EQ 198 */
typedef struct MFRes {
  double fx[4], fy[4], fz[4], mx[4], my[4], mz[4], fx0[4], fy0[4], mz0[4], cosBr[4];
} MFRes;

/* a benign point for lanes without a tire: unloaded, at rest */
static void ptsIdle(MFPts* P, int k) {
  P->kappa[k] = P->alpha[k] = P->gamma[k] = P->fz[k] = P->mu[k] = P->vcx[k] = P->vr[k] = 0;
  P->calpha[k] = 1;
}

/* the load's exponentials of all lanes in one vector pass, from P->fz: exp(PKX3 dfz) of
 * EQ 113 into P->ekx, exp(-PTX3 dfz) of EQ 192 into etx */
static void ptsExp(const cmTireMF52Lanes* L, MFPts* P, double etx[4]) {
  cmv4d fz0 = cmv_load(L->fz0);
  cmv4d dfz = (cmv_load(P->fz) - fz0) / fz0;                              /* EQ 95 */
  cmv_store(P->ekx, cmv_exp(cmv_load(L->PKX3) * dfz));
  cmv_store(etx, cmv_exp(-cmv_load(L->PTX3) * dfz));
}

#define V1(x) cmv_set1(x)
#define LC(name) cmv_load(L->name)

/* x > 0: 1, x < 0: -1, else 0 (NaN: 0) */
CMV_INLINE cmv4d vSgn(cmv4d x) {
  return (cmv4d)((cmv4u)cmv_and(cmv_gt(x, V1(0)), V1(1)) |
                 (cmv4u)cmv_and(cmv_lt(x, V1(0)), V1(-1)));
}
/* epsilon added away from zero, so the sum never vanishes (x >= 0: x + eps, else x - eps) */
CMV_INLINE cmv4d vPlusEps(cmv4d x) {
  return x + cmv_sel(cmv_ge(x, V1(0)), V1(MF_EPS), V1(-MF_EPS));
}
/* the spec marks curvature factors (<= 1) */
CMV_INLINE cmv4d vCapE(cmv4d e) { return cmv_sel(cmv_gt(e, V1(1)), V1(1), e); }
/* x < 0: 0 (the spec's "(> 0)"; NaN stays) */
CMV_INLINE cmv4d vPos(cmv4d x) { return cmv_andnot(cmv_lt(x, V1(0)), x); }
CMV_INLINE cmv4d vCosAtan(cmv4d x) { return 1.0 / cmv_sqrt(1.0 + x * x); }
CMV_INLINE cmv4d vSin2Atan(cmv4d u) { return 2.0 / (u + 1.0 / u); }

/* the argument C atan{Bx - E(Bx - atan Bx)} of EQ 93 */
CMV_INLINE cmv4d vMfArg(cmv4d b, cmv4d cc, cmv4d e, cmv4d x) {
  cmv4d bx = b * x;
  return cc * cmv_atan(bx - e * (bx - cmv_atan(bx)));
}
/* D sin[...], EQ 93, and its cosine version */
CMV_INLINE cmv4d vMfSin(cmv4d b, cmv4d cc, cmv4d d, cmv4d e, cmv4d x) {
  return d * cmv_sin(vMfArg(b, cc, e, x));
}
CMV_INLINE cmv4d vMfCos(cmv4d b, cmv4d cc, cmv4d e, cmv4d x) {
  return cmv_cos(vMfArg(b, cc, e, x));
}

/* the steady state (EQ 94-189, 202) of four lanes; the scalar model's branches are blends
 * (a lane with Fz <= 0 computes like the others and is zeroed at the end). docs/MODELS.md says how the flattened equations were read. */
CMV_INLINE void steadyLanes(const cmTireMF52Lanes* L, const MFPts* P, MFRes* R) {
  const cmv4d zero = V1(0), one = V1(1);
  cmv4d fz = cmv_load(P->fz), kappa = cmv_load(P->kappa), alpha = cmv_load(P->alpha);
  cmv4d gamma = cmv_load(P->gamma), calpha = cmv_load(P->calpha);
  cmv4d r0 = LC(UNLOADED_RADIUS);
  cmv4d fz0 = LC(fz0);                                                    /* EQ 94 */
  cmv4u valid = cmv_gt(fz, zero) & cmv_gt(fz0, zero);
  cmv4d dfz = (fz - fz0) / fz0;                                           /* EQ 95 */
  /* EQ 202: mu_road / lambda_mu replaces lambda_mu where the spec lists it */
  cmv4d mu = cmv_max(cmv_load(P->mu), zero);
  cmv4d lmux = cmv_and(cmv_ne(LC(LMUX), zero), mu / LC(LMUX));            /* EQ 202 */
  cmv4d lmuy = cmv_and(cmv_ne(LC(LMUY), zero), mu / LC(LMUY));            /* EQ 202 */

  /* pure longitudinal slip, 10.4.6 */
  cmv4d gx = gamma * LC(LGAX);                                            /* EQ 118 */
  cmv4d shx = (LC(PHX1) + LC(PHX2) * dfz) * LC(LHX);                      /* EQ 115 */
  cmv4d kx = kappa + shx;                                                 /* EQ 108 */
  cmv4d cx = LC(PCX1) * LC(LCX);                                          /* EQ 109 */
  cmv4d mux = vPos((LC(PDX1) + LC(PDX2) * dfz) * (1.0 - LC(PDX3) * gx * gx) * lmux); /* EQ 117 */
  cmv4d dx = mux * fz;                                                    /* EQ 110, zeta1 = 1 */
  cmv4d ex = vCapE((LC(PEX1) + LC(PEX2) * dfz + LC(PEX3) * dfz * dfz) *
                   (1.0 - LC(PEX4) * vSgn(kx)) * LC(LEX));                /* EQ 112 */
  cmv4d kxk = fz * (LC(PKX1) + LC(PKX2) * dfz) * cmv_load(P->ekx) * LC(LKX); /* EQ 113 */
  cmv4d bx = kxk / vPlusEps(cx * dx);                                     /* EQ 114 */
  cmv4d svx = fz * (LC(PVX1) + LC(PVX2) * dfz) * LC(LVX) * lmux;          /* EQ 116 */
  cmv4d fx0 = vMfSin(bx, cx, dx, ex, kx) + svx;                           /* EQ 107 */

  /* pure side slip, 10.4.7 */
  cmv4d gy = gamma * LC(LGAY);                                            /* EQ 131 */
  cmv4d shy = (LC(PHY1) + LC(PHY2) * dfz) * LC(LHY) + LC(PHY3) * gy;      /* EQ 132 */
  cmv4d ay = alpha + shy;                                                 /* EQ 120 */
  cmv4d cy = LC(PCY1) * LC(LCY);                                          /* EQ 121 */
  cmv4d muy = vPos((LC(PDY1) + LC(PDY2) * dfz) * (1.0 - LC(PDY3) * gy * gy) * lmuy); /* EQ 123 */
  cmv4d dy = muy * fz;                                                    /* EQ 122, zeta2 = 1 */
  cmv4d ey = vCapE((LC(PEY1) + LC(PEY2) * dfz) *
                   (1.0 - (LC(PEY3) + LC(PEY4) * gy) * vSgn(ay)) * LC(LEY)); /* EQ 124 */
  cmv4d kya = LC(PKY1) * fz0 * vSin2Atan(fz / (LC(PKY2) * fz0)) *
              (1.0 - LC(PKY3) * cmv_abs(gy)) * LC(LKY);                   /* EQ 130 */
  cmv4d by = kya / vPlusEps(cy * dy);                                     /* EQ 127 */
  cmv4d svy = fz * ((LC(PVY1) + LC(PVY2) * dfz) * LC(LVY) +
                    (LC(PVY3) + LC(PVY4) * dfz) * gy) * lmuy;             /* EQ 129 */
  cmv4d fy0 = vMfSin(by, cy, dy, ey, ay) + svy;                           /* EQ 119 */

  /* aligning torque, pure side slip, 10.4.8 */
  cmv4d gz = gamma * LC(LGAZ);                                            /* EQ 151 */
  cmv4d sht = LC(QHZ1) + LC(QHZ2) * dfz + (LC(QHZ3) + LC(QHZ4) * dfz) * gz; /* EQ 137 */
  cmv4d at = alpha + sht;                                                 /* EQ 136 */
  cmv4d kyap = vPlusEps(kya);                                             /* EQ 141 */
  cmv4d shf = shy + svy / kyap;                                           /* EQ 140 */
  cmv4d ar = alpha + shf;                                                 /* EQ 139 */
  /* lambda_mu,y -> mu_eff (EQ 202) may be 0 on ice: keep Bt finite */
  cmv4d bt = (LC(QBZ1) + LC(QBZ2) * dfz + LC(QBZ3) * dfz * dfz) *
             (1.0 + LC(QBZ4) * gz + LC(QBZ5) * cmv_abs(gz)) * LC(LKY) /
             cmv_max(lmuy, V1(MF_EPS));                                   /* EQ 150 */
  cmv4d ct = LC(QCZ1);                                                    /* EQ 143 */
  cmv4d dt0 = fz * (r0 / fz0) * (LC(QDZ1) + LC(QDZ2) * dfz) * LC(LTR);    /* EQ 144, no sgn Vcx */
  cmv4d dtt = dt0 * (1.0 + LC(QDZ3) * gz + LC(QDZ4) * gz * gz);           /* EQ 152, zeta5 = 1 */
  cmv4d et = vCapE((LC(QEZ1) + LC(QEZ2) * dfz + LC(QEZ3) * dfz * dfz) *
                   (1.0 + (LC(QEZ4) + LC(QEZ5) * gz) * (2 / MF_PI) *
                              cmv_atan(bt * ct * at)));                   /* EQ 146 */
  cmv4d br = LC(brc) + LC(QBZ10) * by * cy;                               /* EQ 147, zeta6 = 1 */
  cmv4d dr = fz * r0 * ((LC(QDZ6) + LC(QDZ7) * dfz) * LC(LRES) +
                        (LC(QDZ8) + LC(QDZ9) * dfz) * gz) * lmuy;         /* EQ 153 */
  cmv4d t0 = dtt * vMfCos(bt, ct, et, at) * calpha;                       /* EQ 135 */
  cmv4d mz0p = -t0 * fy0;                                                 /* EQ 134 */
  cmv4d mzr0 = dr * vCosAtan(br * ar) * calpha;                           /* EQ 149 */
  cmv4d mz0 = mz0p + mzr0;                                                /* EQ 133 */

  /* longitudinal force, combined slip, 10.4.9 */
  cmv4d shxa = LC(RHX1);                                                  /* EQ 161 */
  cmv4d as = alpha + shxa;                                                /* EQ 157 */
  cmv4d bxa = LC(RBX1) * vCosAtan(LC(RBX2) * kappa) * LC(LXAL);           /* EQ 158 */
  cmv4d cxa = LC(RCX1);                                                   /* EQ 159 */
  cmv4d exa = vCapE(LC(REX1) + LC(REX2) * dfz);                           /* EQ 160 */
  cmv4d gxa0 = vMfCos(bxa, cxa, exa, shxa);                               /* EQ 156 */
  cmv4d gxa = vPos(cmv_sel(cmv_gt(cmv_abs(gxa0), V1(MF_EPS)),
                           vMfCos(bxa, cxa, exa, as) / gxa0, one));       /* EQ 155, (> 0) */
  cmv4d fx = gxa * fx0;                                                   /* EQ 154 */

  /* lateral force, combined slip, 10.4.10 */
  cmv4d shyk = LC(RHY1) + LC(RHY2) * dfz;                                 /* EQ 169 */
  cmv4d ks = kappa + shyk;                                                /* EQ 165 */
  cmv4d byk = LC(RBY1) * vCosAtan(LC(RBY2) * (alpha - LC(RBY3))) * LC(LYKA); /* EQ 166 */
  cmv4d cyk = LC(RCY1);                                                   /* EQ 167 */
  cmv4d eyk = vCapE(LC(REY1) + LC(REY2) * dfz);                           /* EQ 168 */
  cmv4d gyk0 = vMfCos(byk, cyk, eyk, shyk);                               /* EQ 164 */
  cmv4d gyk = vPos(cmv_sel(cmv_gt(cmv_abs(gyk0), V1(MF_EPS)),
                           vMfCos(byk, cyk, eyk, ks) / gyk0, one));       /* EQ 163 */
  cmv4d dvyk = muy * fz * (LC(RVY1) + LC(RVY2) * dfz + LC(RVY3) * gz) *
               vCosAtan(LC(RVY4) * alpha);                                /* EQ 171, zeta2 = 1 */
  cmv4d svyk = dvyk * cmv_sin(LC(RVY5) * cmv_atan(LC(RVY6) * kappa)) * LC(LVYKA); /* EQ 172 */
  cmv4d fy = gyk * fy0 + svyk;                                            /* EQ 162 */

  /* aligning torque, combined slip, 10.4.11 */
  cmv4d kr = kxk / kyap;
  cmv4d ta = cmv_tan(at), tr = cmv_tan(ar);
  cmv4d ateq = cmv_atan(cmv_sqrt(ta * ta + kr * kr * kappa * kappa)) * vSgn(at); /* EQ 182 */
  cmv4d areq = cmv_atan(cmv_sqrt(tr * tr + kr * kr * kappa * kappa)) * vSgn(ar); /* EQ 183 */
  cmv4d s = r0 * (LC(SSZ1) + LC(SSZ2) * (fy / fz0) + (LC(SSZ3) + LC(SSZ4) * dfz) * gz) *
            LC(LS);                                                       /* EQ 178 */
  cmv4d fyp = fy - svyk;                                                  /* EQ 176 */
  cmv4d t = dtt * vMfCos(bt, ct, et, ateq) * calpha;                      /* EQ 175 */
  cmv4d mzp = -t * fyp;                                                   /* EQ 174 */
  cmv4d cosBr = vCosAtan(br * areq);
  cmv4d mzr = dr * cosBr * calpha;                                        /* EQ 181 */
  cmv4d mz = mzp + mzr + s * fx;                                          /* EQ 173 */

  /* overturning couple, 10.4.12 */
  cmv4d mx = fz * r0 * (LC(QSX1) * LC(LVMX) - LC(QSX2) * gamma + LC(QSX3) * fy / fz0) *
             LC(LMX);                                                     /* EQ 185 */

  /* rolling resistance, 10.4.13; it opposes the rolling direction and fades
   * out below VXLOW so that a wheel at rest is not driven backwards */
  cmv4d vq = cmv_load(P->vcx) / LC(vref);
  cmv4u qsy0 = cmv_eq(LC(QSY1), zero) & cmv_eq(LC(QSY2), zero);
  cmv4d my = cmv_sel(qsy0, r0 * (svx + kxk * shx),                        /* EQ 189 */
                     -fz * r0 * (LC(QSY1) + LC(QSY2) * fx / fz0 + LC(QSY3) * cmv_abs(vq) +
                                 LC(QSY4) * vq * vq * vq * vq) * LC(LMY)); /* EQ 188 */
  cmv4d ramp = cmv_load(P->vr) / LC(vlow);
  my *= cmv_sel(cmv_gt(ramp, one), one, cmv_sel(cmv_lt(ramp, -one), -one, ramp));

  /* Fz <= 0 (or no nominal load): no force, the load as it is (never negative) */
  cmv_store(R->fx, cmv_and(valid, fx));
  cmv_store(R->fy, cmv_and(valid, fy));
  cmv_store(R->fz, cmv_max(fz, zero));
  cmv_store(R->mx, cmv_and(valid, mx));
  cmv_store(R->my, cmv_and(valid, my));
  cmv_store(R->mz, cmv_and(valid, mz));
  cmv_store(R->fx0, cmv_and(valid, fx0));
  cmv_store(R->fy0, cmv_and(valid, fy0));
  cmv_store(R->mz0, cmv_and(valid, mz0));
  cmv_store(R->cosBr, cmv_sel(valid, cosBr, one));
}

#undef LC
#undef V1

/* the kernel twice: the baseline instruction set, and on x86-64 an AVX2 clone (one
 * instruction per four-lane operation instead of two). Both are lane-wise IEEE arithmetic
 * without FMA (-ffp-contract=off of ISO C; target "avx2" does not enable FMA), so they give
 * the same bits (tests/test_tire_batch.c checks). Chosen per call by the processor's
 * feature bits (one load and test). */
#if defined(__x86_64__) && !defined(__AVX2__) && !defined(CM_MF52_NO_AVX2)
#define CM_MF52_AVX2 1
#else
#define CM_MF52_AVX2 0
#endif

static void kernelBase(const cmTireMF52Lanes* L, const MFPts* P, MFRes* R) {
  steadyLanes(L, P, R);
}

#if CM_MF52_AVX2
__attribute__((target("avx2"))) static void kernelAvx2(const cmTireMF52Lanes* L,
                                                       const MFPts* P, MFRes* R) {
  steadyLanes(L, P, R);
}
#endif

int cm_tireMF52HaveAvx2(void) {
#if CM_MF52_AVX2
  return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
  return 0;
#endif
}

static void kernel(const cmTireMF52Lanes* L, const MFPts* P, MFRes* R, int isa) {
#if CM_MF52_AVX2
  if (isa != 1 && __builtin_cpu_supports("avx2")) {
    kernelAvx2(L, P, R);
    return;
  }
#else
  (void)isa;
#endif
  kernelBase(L, P, R);
}

/* lane k of the kernel's result into an interface output (F, T, fx0, fy0, mz0) */
static void resOut(const MFRes* R, int k, cmTireOut* o) {
  o->F[0] = R->fx[k];
  o->F[1] = R->fy[k];
  o->F[2] = R->fz[k];
  o->T[0] = R->mx[k];
  o->T[1] = R->my[k];
  o->T[2] = R->mz[k];
  o->fx0 = R->fx0[k];
  o->fy0 = R->fy0[k];
  o->mz0 = R->mz0[k];
}

void cm_tireMF52Steady(const cmTireMF52Coef* c, const cmTireMF52Point* p, cmTireOut* out) {
  cmTireMF52Lanes L;
  MFPts P;
  MFRes R;
  lanesFill(&L, c);
  for (int k = 1; k < 4; k++) ptsIdle(&P, k);
  P.kappa[0] = p->kappa;
  P.alpha[0] = p->alpha;
  P.gamma[0] = p->gamma;
  P.fz[0] = p->fz;
  P.mu[0] = p->mu;
  P.vcx[0] = p->vcx;
  P.vr[0] = p->vr;
  P.calpha[0] = cmu_cos(p->alpha);                                        /* EQ 135/149/175/181 */
  double etx[4];
  ptsExp(&L, &P, etx);
  kernel(&L, &P, &R, 0);
  memset(out, 0, sizeof *out);
  resOut(&R, 0, out);
  out->slip = p->kappa;
  out->alpha = p->alpha;
}

void cm_tireMF52Init(cmTireMF52* t, const cmTireMF52Coef* c, const cmTireMF52Cfg* cfg) {
  t->c = c;
  if (cfg) t->cfg = *cfg;
  else cm_tireMF52CfgDefaults(&t->cfg);
  t->u = t->v = 0;
}

/* what a lane keeps between its slip (before the kernel) and its outputs (after) */
typedef struct MFLane {
  cmTireSlip sl;
  double m, re, fz, vr, kappaT, alphaT, dvdt, dFxdOm, kxkLow;
} MFLane;

/* slip and relaxation of one tire (EQ 95, 101-106, 190-197): its kernel point in lane k */
static void lanePre(cmTireMF52* t, const cmTireIn* in, double etx, MFLane* ln, MFPts* P,
                    int k) {
  const cmTireMF52Coef* c = t->c;
  /* mirror a tire fitted for the other side: lateral inputs in, lateral outputs out */
  double m = t->cfg.side != c->TYRESIDE ? -1.0 : 1.0;
  double gamma = m * in->camber;
  double fz = in->fz > 0 ? in->fz : 0;
  double r0 = c->UNLOADED_RADIUS;
  double fz0 = c->LFZO * c->FNOMIN;

  double re = cm_tireMF52Re(c, fz);
  cm_tireSlip(in, m, re, t->cfg.vMinSlip, t->cfg.vMinAlpha, &ln->sl);
  const cmTireSlip* sl = &ln->sl;
  double vsx = sl->vsx, vsy = sl->vsy, ax = sl->ax;
  double kappaT = sl->kappa, alphaT = sl->alpha, dvdt = 0, tanAlphaT = sl->tanAlpha;
  double dFxdOm = 0, kxkLow = 0;

  if (t->cfg.transient && in->dt > 0 && fz > 0 && fz0 > 0) {
    double dfz = (fz - fz0) / fz0;                                        /* EQ 95 */
    double sk = fz * (c->PTX1 + c->PTX2 * dfz) * etx * (r0 / fz0) * c->LSGKP; /* EQ 192 */
    double sa = c->PTY1 * sin2Atan(fz / (c->PTY2 * fz0)) *
                (1 - c->PKY3 * fabs(gamma)) * r0 * c->LFZO * c->LSGAL;    /* EQ 193 */
    double h = in->dt;
    if (sk > MF_EPS) {
      double u0 = t->u;
      /* EQ 190 sigma du/dt + |Vcx| u = -sigma Vsx, implicit Euler (stable at any speed) */
      t->u = cm_tireLagLong(t->u, vsx, ax, sk, h);
      /* EQ 194, with the low-speed damping below VXLOW (tire_slip.h) */
      double vlow = c->VXLOW > 0 ? c->VXLOW : 1.0;
      kappaT = cm_tireKappaLag(t->u, u0, sk, ax, vlow, h);
      if (ax < vlow) {   /* for the implicit spin step: dkappa'/domega, the force slope below */
        kxkLow = fz * (c->PKX1 + c->PKX2 * dfz) * P->ekx[k] * c->LKX;   /* EQ 113 */
        dFxdOm = cm_tireKappaLagDOm(re, sk, ax, vlow, h);
      }
    }
    if (sa > MF_EPS) {
      double v0 = t->v;
      /* EQ 191 sigma dv/dt + |Vcx| v = sigma Vsy */
      t->v = cm_tireLagLat(t->v, vsy, ax, sa, h);
      tanAlphaT = t->v / sa;
      alphaT = cmu_atan(tanAlphaT);                                       /* EQ 195 */
      dvdt = (t->v - v0) / h;
    }
  }
  ln->m = m;
  ln->re = re;
  ln->fz = fz;
  ln->vr = sl->vr;
  ln->kappaT = kappaT;
  ln->alphaT = alphaT;
  ln->dvdt = dvdt;
  ln->dFxdOm = dFxdOm;
  ln->kxkLow = kxkLow;
  P->kappa[k] = kappaT;
  P->alpha[k] = alphaT;
  P->gamma[k] = gamma;
  P->fz[k] = fz;
  P->mu[k] = in->mu;
  P->vcx[k] = sl->vx;
  P->vr[k] = sl->vr;
  /* cos(alpha') = cos(atan tan alpha') = 1/sqrt(1 + tan^2 alpha'), EQ 135/149/175/181 */
  P->calpha[k] = cosAtan(tanAlphaT);
}

/* the outputs of lane k: the kernel's forces, the gyroscopic couple, slip and mirroring */
static void lanePost(cmTireMF52* t, const cmTireIn* in, const MFLane* ln, const MFRes* R,
                     int k, cmTireOut* out) {
  const cmTireMF52Coef* c = t->c;
  /* every output field is set here: resOut (F, T, fx0, fy0, mz0), slip and alpha,
   * cm_tireSlipOut (the rest) and mzGyr */
  resOut(R, k, out);
  out->slip = ln->kappaT;
  out->alpha = ln->alphaT;
  double dFxdOm = ln->dFxdOm;
  if (dFxdOm > 0) {
    dFxdOm *= cm_tireSlopeLow(out->F[0], ln->kappaT, ln->kxkLow,
                              (in->mu > 0 ? in->mu : 0) * ln->fz);
  }
  out->mzGyr = 0;
  if (t->cfg.transient && ln->fz > 0) {
    double mzg = c->QTZ1 * c->LGYR * c->MBELT * ln->vr * ln->dvdt * R->cosBr[k]; /* EQ 198, EQ 199 */
    out->mzGyr = mzg;
    out->T[2] += mzg;                                                     /* EQ 201 */
  }
  cm_tireSlipOut(&ln->sl, ln->m, ln->re, t->u, t->v, out);
  out->mzGyr *= ln->m;
  out->dFxdOm = dFxdOm;
}

/* lanes of active (bit k: tire t[k], in[k], out[k]) through the kernel with block L */
static void evalLanes(cmTireMF52* const t[], const cmTireMF52Lanes* L, unsigned active,
                      const cmTireIn in[], cmTireOut out[], int isa) {
  MFPts P;
  MFRes R;
  MFLane ln[4];
  double etx[4];
  active &= 0xfu;
  if (!active) return;
  for (int k = 0; k < 4; k++) {
    ptsIdle(&P, k);
    if (active >> k & 1u) P.fz[k] = in[k].fz > 0 ? in[k].fz : 0;
  }
  ptsExp(L, &P, etx);
  for (int k = 0; k < 4; k++)
    if (active >> k & 1u) lanePre(t[k], &in[k], etx[k], &ln[k], &P, k);
  kernel(L, &P, &R, isa);
  for (int k = 0; k < 4; k++)
    if (active >> k & 1u) lanePost(t[k], &in[k], &ln[k], &R, k, &out[k]);
}

void cm_tireMF52Eval(cmTireMF52* t, const cmTireIn* in, cmTireOut* out) {
  cmTireMF52Lanes L;
  lanesFill(&L, t->c);
  cmTireMF52* const one[4] = {t, t, t, t};
  evalLanes(one, &L, 1u, in, out, 0);
}

void cm_tireMF52BatchInit(cmTireMF52Batch* b, cmTireMF52* const t[], int n) {
  memset(b, 0, sizeof *b);
  if (n < 0) n = 0;
  if (n > 4) n = 4;
  b->n = n;
  for (int k = 0; k < 4; k++) {
    b->t[k] = n > 0 ? t[k < n ? k : 0] : NULL;
    if (n > 0) lanesSet(&b->L, k, b->t[k]->c);   /* lanes beyond n: copies of lane 0 */
  }
}

void cm_tireMF52BatchEvalIsa(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                             cmTireOut out[], int isa) {
  evalLanes(b->t, &b->L, active & ((1u << b->n) - 1u), in, out, isa);
}

void cm_tireMF52BatchEval(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                          cmTireOut out[]) {
  evalLanes(b->t, &b->L, active & ((1u << b->n) - 1u), in, out, 0);
}
