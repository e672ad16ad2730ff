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
 * results differ from the composed calls by rounding only, ~1e-16 relative). The lane
 * versions vCosAtan, vSin2Atan below. */

/* ------------------------------------------------------------ the lane block */

/* lane k of a mask: all bits set (a NaN pattern, only ever copied and used bitwise) or 0 */
static void lanesMask(double* m, int k, int on) {
  unsigned long long b = on ? ~0ull : 0ull;
  memcpy(&m[k], &b, sizeof b);
}

/* the derived values of lane k (CM_MF52_LANE_DERIVED) from a coefficient set and options */
static void lanesDerived(cmTireMF52Lanes* L, int k, const cmTireMF52Coef* c,
                         const cmTireMF52Cfg* g) {
  L->fz0[k] = c->LFZO * c->FNOMIN;                                        /* EQ 94 */
  L->brc[k] = c->QBZ9 * c->LKY / (c->LMUY != 0 ? c->LMUY : 1);            /* EQ 147 */
  L->vref[k] = c->LONGVL > 0 ? c->LONGVL : 10;
  L->vlow[k] = c->VXLOW > CM_TIRE_VFLOOR ? c->VXLOW : CM_TIRE_VFLOOR;
  L->vlowT[k] = c->VXLOW > 0 ? c->VXLOW : 1.0;
  L->mirror[k] = g->side != c->TYRESIDE ? -1.0 : 1.0;
  L->vmk[k] = g->vMinSlip > CM_TIRE_VFLOOR ? g->vMinSlip : CM_TIRE_VFLOOR;
  L->vma[k] = g->vMinAlpha > CM_TIRE_VFLOOR ? g->vMinAlpha : CM_TIRE_VFLOOR;
  L->cx[k] = c->PCX1 * c->LCX;                                            /* EQ 109 */
  L->cy[k] = c->PCY1 * c->LCY;                                            /* EQ 121 */
  L->r0fz0[k] = c->UNLOADED_RADIUS / L->fz0[k];                           /* EQ 144, 192 */
  L->kyaF[k] = c->PKY1 * L->fz0[k];                                       /* EQ 130 */
  L->kyaD[k] = c->PKY2 * L->fz0[k];                                       /* EQ 130 */
  L->sgaD[k] = c->PTY2 * L->fz0[k];                                       /* EQ 193 */
  L->nPTX3[k] = -c->PTX3;                                                 /* EQ 192 */
  L->qsxv[k] = c->QSX1 * c->LVMX;                                         /* EQ 185 */
  L->gyrc[k] = c->QTZ1 * c->LGYR * c->MBELT;                              /* EQ 198 */
  L->rhofz0[k] = c->FNOMIN / c->VERTICAL_STIFFNESS;                       /* EQ 99 */
  lanesMask(L->reOk, k, c->VERTICAL_STIFFNESS > 0 && c->FNOMIN > 0);      /* EQ 98 */
  lanesMask(L->fz0ok, k, L->fz0[k] > 0);
  lanesMask(L->transient, k, g->transient != 0);
  lanesMask(L->qsy0, k, c->QSY1 == 0 && c->QSY2 == 0);                    /* EQ 189 */
}

/* lane k of the lane block from one coefficient set and the tire's options */
static void lanesSet(cmTireMF52Lanes* L, int k, const cmTireMF52Coef* c, const cmTireMF52Cfg* g) {
#define CM_MF52_LANE_SET(name) L->name[k] = c->name;
  CM_MF52_LANE_COEFS(CM_MF52_LANE_SET)
#undef CM_MF52_LANE_SET
  lanesDerived(L, k, c, g);
}

/* all four lanes from one set (the one-tire paths): a broadcast store a value (lanesFill
 * below picks the AVX2 clone where it can: one broadcast and one store a value) */
CMV_INLINE void lanesFillBody(cmTireMF52Lanes* L, const cmTireMF52Coef* c,
                              const cmTireMF52Cfg* g) {
#define CM_MF52_LANE_FILL(name) cmv_store(L->name, cmv_set1(c->name));
  CM_MF52_LANE_COEFS(CM_MF52_LANE_FILL)
#undef CM_MF52_LANE_FILL
  lanesDerived(L, 0, c, g);
#define CM_MF52_LANE_DUP(name) cmv_store(L->name, cmv_set1(L->name[0]));
  CM_MF52_LANE_DERIVED(CM_MF52_LANE_DUP)
#undef CM_MF52_LANE_DUP
}

static void lanesFill(cmTireMF52Lanes* L, const cmTireMF52Coef* c, const cmTireMF52Cfg* g);

/* the steady-state operating points of the lanes (already in the coefficients' side
 * convention); calpha = cos(alpha), ekx = exp(PKX3 dfz) of EQ 113; for the paired kernel
 * (pr 1) iV = atan(RVY6 kappa) of EQ 172 (evalBody pairs it with the atan of alpha') */
typedef struct MFPts {
  double kappa[4], alpha[4], gamma[4], fz[4], mu[4], vcx[4], vr[4], calpha[4], ekx[4], iV[4];
} MFPts;

/* what the steady state gives: F, T, fx0, fy0, mz0 and cos[atan(Br alpha_r,eq)] for EQ 198 */
typedef struct MFRes {
  double fx[4], fy[4], fz[4], mx[4], my[4], mz[4], fx0[4], fy0[4], mz0[4], cosBr[4];
} MFRes;

/* the interface structures as rows of doubles, four a vector: cmTireIn is two rows (vP,
 * omega | fz, camber, mu, dt), cmTireOut five and dFxdOm (F, T0 | T1, T2, slip, alpha |
 * slipSS, alphaSS, vsx, vsy | vBelt, re, u, v | fx0, fy0, mz0, mzGyr | dFxdOm); the kernel
 * transposes four of them into lanes and back */
#define MF_AT(T, f, i) (offsetof(T, f) == (i) * sizeof(double))
_Static_assert(MF_AT(cmTireIn, vP, 0) && MF_AT(cmTireIn, omega, 3) && MF_AT(cmTireIn, fz, 4) &&
                   MF_AT(cmTireIn, camber, 5) && MF_AT(cmTireIn, mu, 6) &&
                   MF_AT(cmTireIn, dt, 7) && sizeof(cmTireIn) == 8 * sizeof(double),
               "cmTireIn: two rows of four doubles");
_Static_assert(MF_AT(cmTireOut, F, 0) && MF_AT(cmTireOut, T, 3) && MF_AT(cmTireOut, slip, 6) &&
                   MF_AT(cmTireOut, alpha, 7) && MF_AT(cmTireOut, slipSS, 8) &&
                   MF_AT(cmTireOut, alphaSS, 9) && MF_AT(cmTireOut, vsx, 10) &&
                   MF_AT(cmTireOut, vsy, 11) && MF_AT(cmTireOut, vBelt, 12) &&
                   MF_AT(cmTireOut, re, 13) && MF_AT(cmTireOut, u, 14) &&
                   MF_AT(cmTireOut, v, 15) && MF_AT(cmTireOut, fx0, 16) &&
                   MF_AT(cmTireOut, fy0, 17) && MF_AT(cmTireOut, mz0, 18) &&
                   MF_AT(cmTireOut, mzGyr, 19) && MF_AT(cmTireOut, dFxdOm, 20) &&
                   sizeof(cmTireOut) == 21 * sizeof(double),
               "cmTireOut: the 21 doubles in this order");
#undef MF_AT

#define V1(x) cmv_set1(x)
#define LC(name) cmv_load(L->name)
#define LM(name) ((cmv4u)cmv_load(L->name))   /* a mask of the lane block */
/* sin, cos, tan, exp with the range check of util/vec4.h: chk NULL checks each call, else
 * the lanes out of range are collected in *chk (the kernel evaluates again where any was) */
#define SIN(x) cmv_sinChkB((x), chk, bl)
#define COS(x) cmv_cosChkB((x), chk, bl)
#define TAN(x) cmv_tanChkB((x), chk, bl)
#define EXP(x) cmv_expChk((x), chk)
/* m ? a : b; bl is the kernel's constant: 1 in the AVX2 copies (one vblendvpd), else 0
 * (the bitwise blend; the same bits for masks) */
#define SEL(m, a, b) cmv_selB(bl, (m), (a), (b))

/* Two independent calls of one lane function F (cmv_atan, TAN, EXP) on a and b, results
 * in *ra and *rb. pr is the kernel's constant: 0 (the four-lane kernel) two four-lane
 * calls; 1 (the paired kernel of a batch of at most two tires, whose lanes 2 and 3 repeat
 * lanes 0 and 1: same coefficients, same inputs) one call on [a0 a1 b0 b1] split back as
 * [r0 r1 r0 r1] and [r2 r3 r2 r3] - what the two calls give, bit for bit, as F is lane-wise
 * (util/vec4.h, cmv_lo2). The equations are written once, with these pairs. */
#define PAIR(F, a, b, ra, rb)                \
  do {                                       \
    const cmv4d pa_ = (a), pb_ = (b);        \
    if (pr) {                                \
      const cmv4d pr_ = F(cmv_lo2(pa_, pb_)); \
      *(ra) = cmv_dupLo(pr_);                \
      *(rb) = cmv_dupHi(pr_);                \
    } else {                                 \
      *(ra) = F(pa_);                        \
      *(rb) = F(pb_);                        \
    }                                        \
  } while (0)
/* the same for sine and cosine: ca, cb 1 take the cosine of a, b, 0 the sine (one
 * cmv_sincos gives both) */
#define PAIRSC(a, ca, b, cb, ra, rb)                        \
  do {                                                      \
    const cmv4d pa_ = (a), pb_ = (b);                       \
    cmv4d ps_, pc_;                                         \
    if (pr) {                                               \
      cmv_sincosChkB(cmv_lo2(pa_, pb_), &ps_, &pc_, chk, bl); \
      *(ra) = cmv_dupLo((ca) ? pc_ : ps_);                  \
      *(rb) = cmv_dupHi((cb) ? pc_ : ps_);                  \
    } else {                                                \
      cmv_sincosChkB(pa_, &ps_, &pc_, chk, bl);             \
      *(ra) = (ca) ? pc_ : ps_;                             \
      cmv_sincosChkB(pb_, &ps_, &pc_, chk, bl);             \
      *(rb) = (cb) ? pc_ : ps_;                             \
    }                                                       \
  } while (0)

/* x > 0: 1, x < 0: -1, else 0 (NaN: 0) */
CMV_INLINE cmv4d vSgn_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  return (cmv4d)((cmv4u)cmv_and(cmv_gt(x, V1(0)), V1(1)) |
                 (cmv4u)cmv_and(cmv_lt(x, V1(0)), V1(-1)));
}
#define vSgn(x) vSgn_((const cmv4d[1]){(x)})
/* epsilon added away from zero, so the sum never vanishes (x >= 0: x + eps, else x - eps) */
CMV_INLINE cmv4d vPlusEps_(const cmv4d* x_p, const int bl) {
  cmv4d x = *x_p;
  return x + SEL(cmv_ge(x, V1(0)), V1(MF_EPS), V1(-MF_EPS));
}
#define vPlusEps(x) vPlusEps_((const cmv4d[1]){(x)}, bl)
/* the spec marks curvature factors (<= 1) */
CMV_INLINE cmv4d vCapE_(const cmv4d* e_p) {
  cmv4d e = *e_p;
  return cmv_min(V1(1), e);   /* 1 < e ? 1 : e, i.e. e > 1 ? 1 : e (NaN stays): one minpd */
}
#define vCapE(e) vCapE_((const cmv4d[1]){(e)})
/* x < 0: 0 (the spec's "(> 0)"; NaN stays) */
CMV_INLINE cmv4d vPos_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  return cmv_andnot(cmv_lt(x, V1(0)), x);
}
#define vPos(x) vPos_((const cmv4d[1]){(x)})
CMV_INLINE cmv4d vCosAtan_(const cmv4d* x_p) {
  cmv4d x = *x_p;
  return 1.0 / cmv_sqrt(1.0 + x * x);
}
#define vCosAtan(x) vCosAtan_((const cmv4d[1]){(x)})
CMV_INLINE cmv4d vSin2Atan_(const cmv4d* u_p) {
  cmv4d u = *u_p;
  return 2.0 / (u + 1.0 / u);
}
#define vSin2Atan(u) vSin2Atan_((const cmv4d[1]){(u)})

/* the steady state (EQ 94-189, 202) of four lanes; the scalar model's branches are blends
 * (a lane with Fz <= 0 computes like the others and is zeroed at the end). docs/MODELS.md
 * says how the flattened equations were read. pr (a constant): 1 where lanes 2, 3 repeat
 * lanes 0, 1 (block and points), the independent calls then in pairs (PAIR) */
CMV_INLINE void steadyLanes(const cmTireMF52Lanes* L, const MFPts* P, MFRes* R, cmv4u* chk,
                            const int pr, const int bl) {
  const cmv4d zero = V1(0), one = V1(1);
  cmv4d fz = cmv_load(P->fz), kappa = cmv_load(P->kappa), alpha = cmv_load(P->alpha);
  cmv4d gamma = cmv_load(P->gamma), calpha = cmv_load(P->calpha);
  cmv4d r0 = LC(UNLOADED_RADIUS);
  cmv4d fz0 = LC(fz0);                                                    /* EQ 94 */
  cmv4u valid = cmv_gt(fz, zero) & LM(fz0ok);
  cmv4d dfz = (fz - fz0) / fz0;                                           /* EQ 95 */
  /* EQ 202: mu_road / lambda_mu replaces lambda_mu where the spec lists it */
  cmv4d mu = cmv_max(cmv_load(P->mu), zero);
  cmv4d lmux = cmv_and(cmv_ne(LC(LMUX), zero), mu / LC(LMUX));            /* EQ 202 */
  cmv4d lmuy = cmv_and(cmv_ne(LC(LMUY), zero), mu / LC(LMUY));            /* EQ 202 */

  /* The Magic Formula curves are written out in waves: first every curve's coefficients,
   * then the inner atan of all curves, the outer atan of all, their sin/cos; independent
   * chains next to each other let the processor overlap their latencies (each wave the
   * same operations as D sin[C atan{Bx - E(Bx - atan Bx)}], EQ 93). */

  /* pure longitudinal slip, 10.4.6 */
  cmv4d gx = gamma * LC(LGAX);                                            /* EQ 118 */
  cmv4d shx = (LC(PHX1) + LC(PHX2) * dfz) * LC(LHX);                      /* EQ 115 */
  cmv4d kx = kappa + shx;                                                 /* EQ 108 */
  cmv4d cx = LC(cx);                                                      /* EQ 109 */
  cmv4d mux = vPos((LC(PDX1) + LC(PDX2) * dfz) * (1.0 - LC(PDX3) * gx * gx) * lmux); /* EQ 117 */
  cmv4d dx = mux * fz;                                                    /* EQ 110, zeta1 = 1 */
  cmv4d ex = vCapE((LC(PEX1) + LC(PEX2) * dfz + LC(PEX3) * dfz * dfz) *
                   (1.0 - LC(PEX4) * vSgn(kx)) * LC(LEX));                /* EQ 112 */
  cmv4d kxk = fz * (LC(PKX1) + LC(PKX2) * dfz) * cmv_load(P->ekx) * LC(LKX); /* EQ 113 */
  cmv4d bx = kxk / vPlusEps(cx * dx);                                     /* EQ 114 */
  cmv4d svx = fz * (LC(PVX1) + LC(PVX2) * dfz) * LC(LVX) * lmux;          /* EQ 116 */

  /* pure side slip, 10.4.7 */
  cmv4d gy = gamma * LC(LGAY);                                            /* EQ 131 */
  cmv4d shy = (LC(PHY1) + LC(PHY2) * dfz) * LC(LHY) + LC(PHY3) * gy;      /* EQ 132 */
  cmv4d ay = alpha + shy;                                                 /* EQ 120 */
  cmv4d cy = LC(cy);                                                      /* EQ 121 */
  cmv4d muy = vPos((LC(PDY1) + LC(PDY2) * dfz) * (1.0 - LC(PDY3) * gy * gy) * lmuy); /* EQ 123 */
  cmv4d dy = muy * fz;                                                    /* EQ 122, zeta2 = 1 */
  cmv4d ey = vCapE((LC(PEY1) + LC(PEY2) * dfz) *
                   (1.0 - (LC(PEY3) + LC(PEY4) * gy) * vSgn(ay)) * LC(LEY)); /* EQ 124 */
  cmv4d kya = LC(kyaF) * vSin2Atan(fz / LC(kyaD)) *
              (1.0 - LC(PKY3) * cmv_abs(gy)) * LC(LKY);                   /* EQ 130 */
  cmv4d by = kya / vPlusEps(cy * dy);                                     /* EQ 127 */
  cmv4d svy = fz * ((LC(PVY1) + LC(PVY2) * dfz) * LC(LVY) +
                    (LC(PVY3) + LC(PVY4) * dfz) * gy) * lmuy;             /* EQ 129 */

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
  cmv4d dt0 = fz * LC(r0fz0) * (LC(QDZ1) + LC(QDZ2) * dfz) * LC(LTR);    /* EQ 144, no sgn Vcx */
  cmv4d dtt = dt0 * (1.0 + LC(QDZ3) * gz + LC(QDZ4) * gz * gz);           /* EQ 152, zeta5 = 1 */
  cmv4d br = LC(brc) + LC(QBZ10) * by * cy;                               /* EQ 147, zeta6 = 1 */
  cmv4d dr = fz * r0 * ((LC(QDZ6) + LC(QDZ7) * dfz) * LC(LRES) +
                        (LC(QDZ8) + LC(QDZ9) * dfz) * gz) * lmuy;         /* EQ 153 */

  /* longitudinal force, combined slip, 10.4.9 */
  cmv4d shxa = LC(RHX1);                                                  /* EQ 161 */
  cmv4d as = alpha + shxa;                                                /* EQ 157 */
  cmv4d bxa = LC(RBX1) * vCosAtan(LC(RBX2) * kappa) * LC(LXAL);           /* EQ 158 */
  cmv4d cxa = LC(RCX1);                                                   /* EQ 159 */
  cmv4d exa = vCapE(LC(REX1) + LC(REX2) * dfz);                           /* EQ 160 */

  /* lateral force, combined slip, 10.4.10 */
  cmv4d shyk = LC(RHY1) + LC(RHY2) * dfz;                                 /* EQ 169 */
  cmv4d ks = kappa + shyk;                                                /* EQ 165 */
  cmv4d byk = LC(RBY1) * vCosAtan(LC(RBY2) * (alpha - LC(RBY3))) * LC(LYKA); /* EQ 166 */
  cmv4d cyk = LC(RCY1);                                                   /* EQ 167 */
  cmv4d eyk = vCapE(LC(REY1) + LC(REY2) * dfz);                           /* EQ 168 */
  cmv4d dvyk = muy * fz * (LC(RVY1) + LC(RVY2) * dfz + LC(RVY3) * gz) *
               vCosAtan(LC(RVY4) * alpha);                                /* EQ 171, zeta2 = 1 */
  cmv4d kr = kxk / kyap;

  /* wave 1: Bx of each curve and its atan; the atan of EQ 146; the tangents (in pairs,
   * PAIR above: one call each in the paired kernel) */
  cmv4d pX = bx * kx, pY = by * ay, pT0 = bt * at;                        /* EQ 107, 119, 135 */
  cmv4d pG0 = bxa * shxa, pG1 = bxa * as, pK0 = byk * shyk, pK1 = byk * ks; /* EQ 156, 155, 164, 163 */
  cmv4d iX, iY, iT0, iG0, iG1, iK0, iK1, iEt, ta, tr;
  PAIR(cmv_atan, pX, pY, &iX, &iY);
  PAIR(cmv_atan, pT0, pG0, &iT0, &iG0);
  PAIR(cmv_atan, pG1, pK0, &iG1, &iK0);
  PAIR(cmv_atan, pK1, bt * ct * at, &iK1, &iEt);
  /* the atan of EQ 172: the paired kernel has it from evalBody / steadyOnly */
  cmv4d iV = pr ? cmv_load(P->iV) : cmv_atan(LC(RVY6) * kappa);
  PAIR(TAN, at, ar, &ta, &tr);
  cmv4d et = vCapE((LC(QEZ1) + LC(QEZ2) * dfz + LC(QEZ3) * dfz * dfz) *
                   (1.0 + (LC(QEZ4) + LC(QEZ5) * gz) * (2 / MF_PI) * iEt)); /* EQ 146 */

  /* wave 2: C atan{Bx - E(Bx - atan Bx)} of each curve, alpha_t,eq and (the four-lane
   * kernel) alpha_r,eq. The results multiplied by C beside their pair, and the three calls
   * that sit elsewhere in the paired kernel (`if (pr)`), keep the four-lane kernel in the
   * source order it had: x86 GCC allocates registers in that order (docs/MODELS.md) */
  cmv4d aX, aY, aT0, aG0, aG1, aK0, aK1, ateq;
  PAIR(cmv_atan, pX - ex * (pX - iX), pY - ey * (pY - iY), &aX, &aY);
  aX = cx * aX, aY = cy * aY;
  PAIR(cmv_atan, pT0 - et * (pT0 - iT0), pG0 - exa * (pG0 - iG0), &aT0, &aG0);
  aT0 = ct * aT0, aG0 = cxa * aG0;
  PAIR(cmv_atan, pG1 - exa * (pG1 - iG1), pK0 - eyk * (pK0 - iK0), &aG1, &aK0);
  aG1 = cxa * aG1, aK0 = cyk * aK0;
  PAIR(cmv_atan, pK1 - eyk * (pK1 - iK1), cmv_sqrt(ta * ta + kr * kr * kappa * kappa), &aK1,
       &ateq);
  aK1 = cyk * aK1;
  ateq = ateq * vSgn(at);                                                 /* EQ 182 */
  cmv4d wReq = cmv_sqrt(tr * tr + kr * kr * kappa * kappa);
  if (!pr) wReq = cmv_atan(wReq);   /* the paired kernel: with the atan of EQ 175 below */

  /* wave 3: the sines and cosines, and the inner atan of EQ 175 (paired kernel: with
   * alpha_r,eq) */
  cmv4d sX, sY, cT0, gxa0, cG1, gyk0, cK1, sV;
  PAIRSC(aX, 0, aY, 0, &sX, &sY);
  cmv4d fx0 = dx * sX + svx;                                              /* EQ 107 */
  cmv4d fy0 = dy * sY + svy;                                              /* EQ 119 */
  PAIRSC(aT0, 1, aG0, 1, &cT0, &gxa0);                                    /* EQ 135, 156 */
  PAIRSC(aG1, 1, aK0, 1, &cG1, &gyk0);                                    /* EQ 155, 164 */
  PAIRSC(aK1, 1, LC(RVY5) * iV, 0, &cK1, &sV);                            /* EQ 163, 172 */
  cmv4d pT = bt * ateq, iT;                                               /* EQ 175 */
  if (pr) PAIR(cmv_atan, pT, wReq, &iT, &wReq);
  else iT = cmv_atan(pT);
  cmv4d areq = wReq * vSgn(ar);                                           /* EQ 183 */

  cmv4d t0 = dtt * cT0 * calpha;                                          /* EQ 135 */
  cmv4d mz0p = -t0 * fy0;                                                 /* EQ 134 */
  cmv4d mzr0 = dr * vCosAtan(br * ar) * calpha;                           /* EQ 149 */
  cmv4d mz0 = mz0p + mzr0;                                                /* EQ 133 */
  cmv4d gxa = vPos(SEL(cmv_gt(cmv_abs(gxa0), V1(MF_EPS)), cG1 / gxa0, one)); /* EQ 155, (> 0) */
  cmv4d fx = gxa * fx0;                                                   /* EQ 154 */
  cmv4d gyk = vPos(SEL(cmv_gt(cmv_abs(gyk0), V1(MF_EPS)), cK1 / gyk0, one)); /* EQ 163 */
  cmv4d svyk = dvyk * sV * LC(LVYKA);                                     /* EQ 172 */
  cmv4d fy = gyk * fy0 + svyk;                                            /* EQ 162 */

  /* aligning torque, combined slip, 10.4.11 (wave 4: the curve of EQ 175) */
  cmv4d s = r0 * (LC(SSZ1) + LC(SSZ2) * (fy / fz0) + (LC(SSZ3) + LC(SSZ4) * dfz) * gz) *
            LC(LS);                                                       /* EQ 178 */
  cmv4d fyp = fy - svyk;                                                  /* EQ 176 */
  cmv4d t = dtt * COS(ct * cmv_atan(pT - et * (pT - iT))) * calpha;   /* EQ 175 */
  cmv4d mzp = -t * fyp;                                                   /* EQ 174 */
  cmv4d cosBr = vCosAtan(br * areq);
  cmv4d mzr = dr * cosBr * calpha;                                        /* EQ 181 */
  cmv4d mz = mzp + mzr + s * fx;                                          /* EQ 173 */

  /* overturning couple, 10.4.12 */
  cmv4d mx = fz * r0 * (LC(qsxv) - LC(QSX2) * gamma + LC(QSX3) * fy / fz0) *
             LC(LMX);                                                     /* EQ 185 */

  /* rolling resistance, 10.4.13; it opposes the rolling direction and fades
   * out below VXLOW so that a wheel at rest is not driven backwards */
  cmv4d vq = cmv_load(P->vcx) / LC(vref);
  cmv4d my = SEL(LM(qsy0), r0 * (svx + kxk * shx),                            /* EQ 189 */
                 -fz * r0 * (LC(QSY1) + LC(QSY2) * fx / fz0 + LC(QSY3) * cmv_abs(vq) +
                             LC(QSY4) * vq * vq * vq * vq) * LC(LMY));     /* EQ 188 */
  cmv4d ramp = cmv_load(P->vr) / LC(vlow);
  my *= cmv_min(one, cmv_max(-one, ramp));   /* ramp clamped to [-1, 1], NaN stays */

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
  cmv_store(R->cosBr, SEL(valid, cosBr, one));
}


/* the steady state alone (cm_tireMF52Steady): the point's exponential first; one point in
 * all four lanes, so the paired form */
CMV_INLINE void steadyOnly(const cmTireMF52Lanes* L, MFPts* P, MFRes* R, const int bl) {
  cmv4u* chk = NULL;   /* the range checks at each call */
  cmv4d fz0 = LC(fz0);
  cmv_store(P->ekx, EXP(LC(PKX3) * ((cmv_load(P->fz) - fz0) / fz0)));  /* EQ 95, EQ 113 */
  cmv_store(P->iV, cmv_atan(LC(RVY6) * cmv_load(P->kappa)));              /* EQ 172 */
  steadyLanes(L, P, R, chk, 1, bl);
}

/* |x| <= lim, the sign kept (relaxation states, tire_slip.c) */
CMV_INLINE cmv4d vClampAbs_(const cmv4d* x_p, const cmv4d* lim_p) {
  cmv4d x = *x_p;
  cmv4d lim = *lim_p;
  /* x > lim ? lim : (x < -lim ? -lim : x) as min(lim, max(-lim, x)) in the operand order
   * of cmv_max/min (maxpd/minpd): the same value for every x (NaN stays) where lim > 0,
   * the only lanes whose result is kept (sigma > 1e-6; elsewhere it is blended away) */
  return cmv_min(lim, cmv_max(-lim, x));
}
#define vClampAbs(x, lim) vClampAbs_((const cmv4d[1]){(x)}, (const cmv4d[1]){(lim)})

/* the effective rolling radius of four lanes (cm_tireMF52Re), EQ 97-100: rho_Fz of EQ 100
 * (vRhod), and Re from it and atan(BREFF rho_Fz) (vReOf; evalBody pairs that atan) */
CMV_INLINE cmv4d vRhod_(const cmTireMF52Lanes* L, const cmv4d* fz_p) {
  cmv4d fz = *fz_p;
  cmv4d cz = LC(VERTICAL_STIFFNESS);
  cmv4d rho = cmv_max(fz, V1(0)) / cz;                                    /* EQ 97 */
  return rho / LC(rhofz0);                                                /* EQ 99, 100 */
}
#define vRhod(L, fz) vRhod_((L), (const cmv4d[1]){(fz)})
CMV_INLINE cmv4d vReOf_(const cmTireMF52Lanes* L, const cmv4d* rhod_p, const cmv4d* at_p,
                        const int bl) {
  cmv4d rhod = *rhod_p;
  cmv4d r0 = LC(UNLOADED_RADIUS);
  return SEL(LM(reOk), r0 - LC(rhofz0) * (LC(FREFF) * rhod + LC(DREFF) * *at_p),
             r0);                                                         /* EQ 98 */
}
#define vReOf(L, rhod, at) vReOf_((L), (const cmv4d[1]){(rhod)}, (const cmv4d[1]){(at)}, bl)
CMV_INLINE cmv4d vRe_(const cmTireMF52Lanes* L, const cmv4d* fz_p) {
  const int bl = 0;
  cmv4d rhod = vRhod(L, *fz_p);
  return vReOf(L, rhod, cmv_atan(LC(BREFF) * rhod));
}
#define vRe(L, fz) vRe_((L), (const cmv4d[1]){(fz)})

/* one evaluation of four lanes from the interface inputs: the lane form of the scalar
 * helpers of tire_slip.c (cm_tireSlip, cm_tireLagLong/Lat, cm_tireKappaLag,
 * cm_tireKappaLagDOm, cm_tireSlopeLow, cm_tireSlipOut, same operations in the same order,
 * branches as blends), the effective rolling radius (EQ 97-100), the relaxation (EQ
 * 190-197), the steady state and the gyroscopic couple (EQ 198-201). Lanes with Fz <= 0 or
 * without the transient option compute the same and keep what the scalar code keeps.
 * pr (a constant): 0 the four-lane kernel; 1 the paired kernel of at most two tires
 * (active < 4, a block whose lanes 2, 3 repeat lanes 0, 1): tires 0, 1 in lanes 0, 1 and
 * again in 2, 3, every lane function called once for two (PAIR). */
CMV_INLINE int evalBody(const cmTireMF52Lanes* L, cmTireMF52* const t[], unsigned active,
                        const cmTireIn in[], cmTireOut out[], cmv4u* chk, const int pr,
                        const int bl) {
  const cmv4d zero = V1(0);
  /* the inputs of the active lanes (the others: an unloaded tire at rest), two rows a tire
   * transposed into lanes: vx, vy, (vz), omega and fz, camber, mu, dt */
  cmv4d iA[4], iB[4], u0 = zero, v0 = zero;
  /* every tire active (the car's four wheels, the paired kernel's two): no lane tests;
   * the paired kernel reads tires 0, 1 into lanes 0, 1 and again into 2, 3 */
  const unsigned all = pr ? 0x3u : 0xfu;
  if (active == all) {
    for (int k = 0; k < 4; k++) {
      const double* row = (const double*)(const void*)&in[pr ? k & 1 : k];
      iA[k] = cmv_load(row);
      iB[k] = cmv_load(row + 4);
    }
    const int k2 = pr ? 0 : 2, k3 = pr ? 1 : 3;
    u0 = (cmv4d){t[0]->u, t[1]->u, t[k2]->u, t[k3]->u};
    v0 = (cmv4d){t[0]->v, t[1]->v, t[k2]->v, t[k3]->v};
  } else if (pr) {   /* the same for the active one */
    for (int k = 0; k < 2; k++) {
      iA[k] = iB[k] = zero;
      if (active >> k & 1u) {
        const double* row = (const double*)(const void*)&in[k];
        iA[k] = cmv_load(row);
        iB[k] = cmv_load(row + 4);
        u0[k] = t[k]->u;
        v0[k] = t[k]->v;
      }
      iA[k + 2] = iA[k];
      iB[k + 2] = iB[k];
    }
    u0 = cmv_dupLo(u0);
    v0 = cmv_dupLo(v0);
  } else {
    for (int k = 0; k < 4; k++) {
      iA[k] = iB[k] = zero;
      if (!(active >> k & 1u)) continue;
      const double* row = (const double*)(const void*)&in[k];
      iA[k] = cmv_load(row);
      iB[k] = cmv_load(row + 4);
      u0[k] = t[k]->u;
      v0[k] = t[k]->v;
    }
  }
  cmv_transpose(&iA[0], &iA[1], &iA[2], &iA[3]);
  cmv_transpose(&iB[0], &iB[1], &iB[2], &iB[3]);
  const cmv4d inMu = iB[2];
  /* mirror a tire fitted for the other side: lateral inputs in, lateral outputs out */
  cmv4d m = LC(mirror);
  cmv4d gamma = m * iB[1];
  cmv4d fz = cmv_max(iB[0], zero);
  cmv4d r0 = LC(UNLOADED_RADIUS), fz0 = LC(fz0);

  /* the rolling radius (EQ 97-100) and the slip angle (EQ 104, 105): one pair of atan */
  cmv4d vx = iA[0], vy = m * iA[1];
  cmv4d vsy = vy;                                                         /* EQ 103 */
  cmv4d ax = cmv_abs(vx);
  cmv4d tanAlpha = vsy / cmv_max(ax, LC(vma));
  cmv4d rhod = vRhod(L, fz), atRe, alpha;
  PAIR(cmv_atan, LC(BREFF) * rhod, tanAlpha, &atRe, &alpha);
  cmv4d re = vReOf(L, rhod, atRe);                                        /* EQ 97-100 */

  /* slip, EQ 101-106 (cm_tireSlip) */
  cmv4d vr = re * iA[3];                                                  /* EQ 106 */
  cmv4d vsx = vx - vr;                                                    /* EQ 101 */
  cmv4d kappa = -vsx / cmv_max(ax, LC(vmk));                              /* EQ 102 */

  /* relaxation, EQ 190-197 */
  cmv4d h = iB[3];
  cmv4u trOpt = LM(transient);
  cmv4u tr = trOpt & cmv_gt(h, zero) & cmv_gt(fz, zero) & LM(fz0ok);
  cmv4d dfz = (fz - fz0) / fz0;                                           /* EQ 95 */
  cmv4d ekx, ePtx;                                           /* of EQ 113, of EQ 192 */
  PAIR(EXP, LC(PKX3) * dfz, LC(nPTX3) * dfz, &ekx, &ePtx);
  cmv4d sk = fz * (LC(PTX1) + LC(PTX2) * dfz) * ePtx * LC(r0fz0) * LC(LSGKP); /* EQ 192 */
  cmv4d sa = LC(PTY1) * vSin2Atan(fz / LC(sgaD)) *
             (1.0 - LC(PKY3) * cmv_abs(gamma)) * r0 * LC(LFZO) * LC(LSGAL); /* EQ 193 */
  /* EQ 190 sigma du/dt + |Vcx| u = -sigma Vsx, implicit Euler (stable at any speed) */
  cmv4u trk = tr & cmv_gt(sk, V1(MF_EPS));
  cmv4d uN = vClampAbs((u0 - h * vsx) / (1.0 + h * ax / sk), CM_TIRE_MAXSLIP * sk);
  /* EQ 194, with the low-speed damping below VXLOW (tire_slip.h) */
  cmv4d vlowT = LC(vlowT);
  cmv4u low = cmv_lt(ax, vlowT);
  cmv4d kL = uN / sk;
  kL = SEL(low, kL + CM_TIRE_TAULOW * (1.0 - ax / vlowT) * (uN - u0) / h / sk, kL);
  cmv4d kappaT = SEL(trk, kL, kappa);
  cmv4d u = SEL(trk, uN, u0);
  /* for the implicit spin step: dkappa'/domega and the force slope below */
  cmv4u lowk = trk & low;
  cmv4d kxkLow = cmv_and(lowk, fz * (LC(PKX1) + LC(PKX2) * dfz) * ekx * LC(LKX)); /* EQ 113 */
  cmv4d dudom = h * re / (1.0 + h * ax / sk);
  cmv4d dFxdOm = cmv_and(lowk, dudom / sk * (1.0 + CM_TIRE_TAULOW * (1.0 - ax / vlowT) / h));
  /* EQ 191 sigma dv/dt + |Vcx| v = sigma Vsy */
  cmv4u tra = tr & cmv_gt(sa, V1(MF_EPS));
  cmv4d vN = vClampAbs((v0 + h * vsy) / (1.0 + h * ax / sa), CM_TIRE_MAXSLIP * sa);
  cmv4d v = SEL(tra, vN, v0);
  cmv4d tanAlphaT = SEL(tra, vN / sa, tanAlpha);
  /* the paired kernel: the atan of alpha' and that of EQ 172 (the steady state's, at
   * kappa') as a pair */
  cmv4d atT, iV = zero;
  if (pr) PAIR(cmv_atan, tanAlphaT, LC(RVY6) * kappaT, &atT, &iV);
  else atT = cmv_atan(tanAlphaT);
  cmv4d alphaT = SEL(tra, atT, alpha);                                    /* EQ 195 */
  cmv4d dvdt = cmv_and(tra, (vN - v0) / h);

  /* the steady state at the relaxed slips; cos(alpha') = 1/sqrt(1 + tan^2 alpha') */
  MFPts P;
  MFRes R;
  cmv_store(P.kappa, kappaT);
  cmv_store(P.alpha, alphaT);
  cmv_store(P.gamma, gamma);
  cmv_store(P.fz, fz);
  cmv_store(P.mu, inMu);
  cmv_store(P.vcx, vx);
  cmv_store(P.vr, vr);
  cmv_store(P.calpha, vCosAtan(tanAlphaT));                               /* EQ 135/149/175/181 */
  cmv_store(P.ekx, ekx);
  cmv_store(P.iV, iV);   /* read by the paired kernel only */
  steadyLanes(L, &P, &R, chk, pr, bl);

  cmv4d fx = cmv_load(R.fx);
  /* cm_tireSlopeLow: Kxk in the linear range, max(|Fx|, mu Fz) / |kappa'| once sliding */
  cmv4d ka = cmv_abs(kappaT), afx = cmv_abs(fx);
  cmv4d fpeak = cmv_max(inMu, zero) * fz;
  cmv4d f = cmv_max(afx, fpeak);
  cmv4d slope = SEL(cmv_gt(ka * kxkLow, f), f / ka, kxkLow);
  dFxdOm = SEL(cmv_gt(dFxdOm, zero), dFxdOm * slope, dFxdOm);
  /* gyroscopic couple, EQ 198-201 */
  cmv4u gyr = trOpt & cmv_gt(fz, zero);
  cmv4d mzg = cmv_and(gyr, LC(gyrc) * vr * dvdt *
                               cmv_load(R.cosBr));                        /* EQ 198, EQ 199 */
  cmv4d mz = cmv_load(R.mz);
  mz = SEL(gyr, mz + mzg, mz);                                            /* EQ 201 */

  /* the outputs, lateral ones mirrored back (cm_tireSlipOut) */
  /* lanes out of range for the polynomials: nothing written, the caller evaluates again */
  if (chk && cmv_any(*chk)) return 0;
  /* the outputs, lateral ones mirrored back (cm_tireSlipOut), five rows of four a tire
   * (cmTireOut in order) transposed from lanes; the states */
  cmv4d o[5][4] = {{fx, cmv_load(R.fy) * m, cmv_load(R.fz), cmv_load(R.mx) * m},
                   {cmv_load(R.my), mz * m, kappaT, m * alphaT},
                   {kappa, m * alpha, vsx, m * vsy},
                   {vr, re, u, m * v},
                   {cmv_load(R.fx0), cmv_load(R.fy0) * m, cmv_load(R.mz0) * m, mzg * m}};
  for (int g = 0; g < 5; g++) cmv_transpose(&o[g][0], &o[g][1], &o[g][2], &o[g][3]);
  for (int k = 0; k < (pr ? 2 : 4); k++) {   /* paired: lanes 2, 3 repeat 0, 1 */
    if (active != all && !(active >> k & 1u)) continue;
    double* row = (double*)(void*)&out[k];
    for (int g = 0; g < 5; g++) cmv_store(row + 4 * g, o[g][k]);
    row[20] = dFxdOm[k];
    t[k]->u = u[k];
    t[k]->v = v[k];
  }
  return 1;
}

#undef LC
#undef LM
#undef SIN
#undef SEL
#undef COS
#undef TAN
#undef EXP
#undef V1

/* the kernels twice: the baseline instruction set, and on x86-64 an AVX2 clone (one
 * instruction per four-lane operation instead of two). Both are lane-wise IEEE arithmetic
 * without FMA (-ffp-contract=off of ISO C, STDC FP_CONTRACT OFF for clang in util/vec4.h;
 * target "avx2" does not enable FMA), so they give the same bits (tests/test_tire_batch.c
 * checks; the AVX2 copies select by vblendvpd, bl 1, the same bits for masks). Chosen by
 * the processor's feature bits. Each of the four-lane kernel (pr 0) and the paired one
 * (pr 1) has the two copies. */
#if defined(__x86_64__) && !defined(__AVX2__) && !defined(CM_MF52_NO_AVX2)
#define CM_MF52_AVX2 1
#else
#define CM_MF52_AVX2 0
#endif
/* a build for AVX2 as a whole (the Makefile's ARCH = -mavx2): the one copy blends too */
#if defined(__AVX2__)
#define CM_MF52_BASE_BL 1
#else
#define CM_MF52_BASE_BL 0
#endif

/* the kernels with the range check at each call of sin, cos, tan, exp (four-lane and
 * paired): the rare path of the kernels below, which collect the lanes out of range and
 * test them once */
__attribute__((noinline)) static void evalSafe(const cmTireMF52Lanes* L, cmTireMF52* const t[],
                                               unsigned active, const cmTireIn in[],
                                               cmTireOut out[]) {
  (void)evalBody(L, t, active, in, out, NULL, 0, 0);
}
__attribute__((noinline)) static void evalSafe2(const cmTireMF52Lanes* L,
                                                cmTireMF52* const t[], unsigned active,
                                                const cmTireIn in[], cmTireOut out[]) {
  (void)evalBody(L, t, active, in, out, NULL, 1, 0);
}
/* a kernel: evalBody with the range collected (0: a lane out of range, nothing written
 * yet: again with the check at each call), four-lane (pr 0) or paired (pr 1) */
#define CM_MF52_KERNEL(name, attr, pr, bl, safe)                                      \
  attr static void name(const cmTireMF52Lanes* L, cmTireMF52* const t[], unsigned active, \
                        const cmTireIn in[], cmTireOut out[]) {                        \
    cmv4u chk = {0, 0, 0, 0};                                                         \
    if (!evalBody(L, t, active, in, out, &chk, pr, bl)) safe(L, t, active, in, out);  \
  }
CM_MF52_KERNEL(evalBase, , 0, CM_MF52_BASE_BL, evalSafe)
CM_MF52_KERNEL(evalBase2, , 1, CM_MF52_BASE_BL, evalSafe2)
static void steadyBase(const cmTireMF52Lanes* L, MFPts* P, MFRes* R) {
  steadyOnly(L, P, R, CM_MF52_BASE_BL);
}

#if CM_MF52_AVX2
CM_MF52_KERNEL(evalAvx2, __attribute__((target("avx2"))), 0, 1, evalSafe)
CM_MF52_KERNEL(evalAvx2_2, __attribute__((target("avx2"))), 1, 1, evalSafe2)
__attribute__((target("avx2"))) static void steadyAvx2(const cmTireMF52Lanes* L, MFPts* P,
                                                       MFRes* R) {
  steadyOnly(L, P, R, 1);
}
#endif

static void lanesFillBase(cmTireMF52Lanes* L, const cmTireMF52Coef* c,
                          const cmTireMF52Cfg* g) {
  lanesFillBody(L, c, g);
}
#if CM_MF52_AVX2
__attribute__((target("avx2"))) static void lanesFillAvx2(cmTireMF52Lanes* L,
                                                          const cmTireMF52Coef* c,
                                                          const cmTireMF52Cfg* g) {
  lanesFillBody(L, c, g);
}
#endif

int cm_tireMF52HaveAvx2(void) {
#if CM_MF52_AVX2
  return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
  return 0;
#endif
}

#if CM_MF52_AVX2
/* isa 1: the baseline; else AVX2 where the processor has it */
static int useAvx2(int isa) { return isa != 1 && __builtin_cpu_supports("avx2"); }
#endif

static void lanesFill(cmTireMF52Lanes* L, const cmTireMF52Coef* c, const cmTireMF52Cfg* g) {
#if CM_MF52_AVX2
  if (useAvx2(0)) {
    lanesFillAvx2(L, c, g);
    return;
  }
#endif
  lanesFillBase(L, c, g);
}

/* the kernel for isa (0-3, cm_tireMF52BatchEvalIsa), paired or four-lane */
static void kernelEval(const cmTireMF52Lanes* L, cmTireMF52* const t[], unsigned active,
                       const cmTireIn in[], cmTireOut out[], int isa, int pr) {
  if (isa == 3) {   /* tests: the range checked at each call */
    (pr ? evalSafe2 : evalSafe)(L, t, active, in, out);
    return;
  }
#if CM_MF52_AVX2
  if (useAvx2(isa)) {
    (pr ? evalAvx2_2 : evalAvx2)(L, t, active, in, out);
    return;
  }
#endif
  (pr ? evalBase2 : evalBase)(L, t, active, in, out);
}

static void kernelSteady(const cmTireMF52Lanes* L, MFPts* P, MFRes* R) {
#if CM_MF52_AVX2
  if (useAvx2(0)) {
    steadyAvx2(L, P, R);
    return;
  }
#endif
  steadyBase(L, P, R);
}

double cm_tireMF52Re(const cmTireMF52Coef* c, double fz) {
  cmTireMF52Lanes L;
  cmTireMF52Cfg g;
  cm_tireMF52CfgDefaults(&g);
  lanesFill(&L, c, &g);
  return vRe(&L, cmv_set1(fz))[0];
}

void cm_tireMF52Steady(const cmTireMF52Coef* c, const cmTireMF52Point* p, cmTireOut* out) {
  cmTireMF52Lanes L;
  MFPts P;
  MFRes R;
  cmTireMF52Cfg g;
  cm_tireMF52CfgDefaults(&g);
  lanesFill(&L, c, &g);
  cmv_store(P.kappa, cmv_set1(p->kappa));
  cmv_store(P.alpha, cmv_set1(p->alpha));
  cmv_store(P.gamma, cmv_set1(p->gamma));
  cmv_store(P.fz, cmv_set1(p->fz));
  cmv_store(P.mu, cmv_set1(p->mu));
  cmv_store(P.vcx, cmv_set1(p->vcx));
  cmv_store(P.vr, cmv_set1(p->vr));
  cmv_store(P.calpha, cmv_set1(cmu_cos(p->alpha)));                       /* EQ 135/149/175/181 */
  kernelSteady(&L, &P, &R);
  memset(out, 0, sizeof *out);
  out->F[0] = R.fx[0];
  out->F[1] = R.fy[0];
  out->F[2] = R.fz[0];
  out->T[0] = R.mx[0];
  out->T[1] = R.my[0];
  out->T[2] = R.mz[0];
  out->fx0 = R.fx0[0];
  out->fy0 = R.fy0[0];
  out->mz0 = R.mz0[0];
  out->slip = p->kappa;
  out->alpha = p->alpha;
}

void cm_tireMF52Init(cmTireMF52* t, const cmTireMF52Coef* c, const cmTireMF52Cfg* cfg) {
  t->c = c;
  if (cfg) t->cfg = *cfg;
  else cm_tireMF52CfgDefaults(&t->cfg);
  t->u = t->v = 0;
}

/* the lanes of active (bit k: tire t[k], in[k], out[k]) through the kernel with block L;
 * the other lanes evaluate an unloaded tire at rest and are dropped (in[k], out[k] and t[k]
 * of an inactive lane are not accessed). pr: the paired kernel (active < 4, lanes 2, 3 of
 * L repeat lanes 0, 1) */
static void evalLanes(cmTireMF52* const t[], const cmTireMF52Lanes* L, unsigned active,
                      const cmTireIn in[], cmTireOut out[], int isa, int pr) {
  active &= pr ? 0x3u : 0xfu;
  if (!active) return;
  kernelEval(L, t, active, in, out, isa, pr);
}

/* one tire: the block holds it in all four lanes, so the paired kernel */
void cm_tireMF52Eval(cmTireMF52* t, const cmTireIn* in, cmTireOut* out) {
  cmTireMF52Lanes L;
  lanesFill(&L, t->c, &t->cfg);
  cmTireMF52* const one[4] = {t, t, t, t};
  evalLanes(one, &L, 1u, in, out, 0, 1);
}

void cm_tireMF52BatchInit(cmTireMF52Batch* b, cmTireMF52* const t[], int n) {
  memset(b, 0, sizeof *b);
  if (n < 0) n = 0;
  if (n > 4) n = 4;
  b->n = n;
  /* at most two tires: the paired kernel (lanes 2, 3 repeat lanes 0, 1) */
  int pr = n <= 2;
#if CM_MF52_AVX2
  if (useAvx2(0)) b->kern = pr ? evalAvx2_2 : evalAvx2;
  else b->kern = pr ? evalBase2 : evalBase;
#else
  b->kern = pr ? evalBase2 : evalBase;
#endif
  for (int k = 0; k < 4; k++) {
    b->t[k] = n > 0 ? t[k % n] : NULL;
    if (n > 0) lanesSet(&b->L, k, b->t[k]->c, &b->t[k]->cfg);   /* beyond n: lane k mod n */
  }
}

void cm_tireMF52BatchEvalIsa(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                             cmTireOut out[], int isa) {
  int pr = b->n <= 2 && !(isa & CM_MF52_ISA_FOUR);
  evalLanes(b->t, &b->L, active & ((1u << b->n) - 1u), in, out, isa & 3, pr);
}

void cm_tireMF52BatchEval(cmTireMF52Batch* b, unsigned active, const cmTireIn in[],
                          cmTireOut out[]) {
  active &= (1u << b->n) - 1u;
  if (active) b->kern(&b->L, b->t, active, in, out);   /* the kernel chosen by BatchInit */
}
