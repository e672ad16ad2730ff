/* tire_mf52.c - Magic Formula 5.2, spec 10.4, with the ADAMS-conformity changes
 * the spec lists. Each line cites its equation; docs/MODELS.md (tire section) says how the
 * flattened equations of the spec text were read. */
#include "tire/tire_mf52.h"

#include "tire/tire_slip.h"
#include "util/fastmath.h"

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

static double sgn(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }

/* epsilon added away from zero, so the sum never vanishes */
static double plusEps(double x) { return x >= 0 ? x + MF_EPS : x - MF_EPS; }

/* the spec marks curvature factors (<= 1) */
static double capE(double e) { return e > 1 ? 1 : e; }

/* D sin[C atan{Bx - E(Bx - atan Bx)}], EQ 93 */
static inline double mfSin(double b, double cc, double d, double e, double x) {
  double bx = b * x;
  return d * cmu_sin(cc * cmu_atan(bx - e * (bx - cmu_atan(bx))));
}

/* cos[C atan{Bx - E(Bx - atan Bx)}], the cosine version of EQ 93 */
static inline double mfCos(double b, double cc, double e, double x) {
  double bx = b * x;
  return cmu_cos(cc * cmu_atan(bx - e * (bx - cmu_atan(bx))));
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

/* the steady state; calpha = cos(alpha) (the caller often knows tan alpha: cos(atan q) =
 * 1/sqrt(1 + q^2)); *cosBr receives cos[atan(Br alpha_r,eq)] for EQ 198. Sets F, T, fx0,
 * fy0, mz0, slip and alpha of *o, nothing else. */
static void steady(const cmTireMF52Coef* c, const cmTireMF52Point* p, double calpha,
                   cmTireOut* o, double* cosBr) {
  double fz = p->fz, kappa = p->kappa, alpha = p->alpha, gamma = p->gamma;
  double r0 = c->UNLOADED_RADIUS;
  double fz0 = c->LFZO * c->FNOMIN;                                       /* EQ 94 */
  o->slip = kappa;
  o->alpha = alpha;
  if (!(fz > 0) || !(fz0 > 0)) {
    o->F[0] = o->F[1] = o->T[0] = o->T[1] = o->T[2] = 0;
    o->F[2] = fz > 0 ? fz : 0;
    o->fx0 = o->fy0 = o->mz0 = 0;
    *cosBr = 1;
    return;
  }
  double dfz = (fz - fz0) / fz0;                                          /* EQ 95 */
  /* EQ 202: mu_road / lambda_mu replaces lambda_mu where the spec lists it */
  double mu = p->mu > 0 ? p->mu : 0;
  double lmux = c->LMUX != 0 ? mu / c->LMUX : 0;                          /* EQ 202 */
  double lmuy = c->LMUY != 0 ? mu / c->LMUY : 0;                          /* EQ 202 */

  /* pure longitudinal slip, 10.4.6 */
  double gx = gamma * c->LGAX;                                            /* EQ 118 */
  double shx = (c->PHX1 + c->PHX2 * dfz) * c->LHX;                        /* EQ 115 */
  double kx = kappa + shx;                                                /* EQ 108 */
  double cx = c->PCX1 * c->LCX;                                           /* EQ 109 */
  double mux = (c->PDX1 + c->PDX2 * dfz) * (1 - c->PDX3 * gx * gx) * lmux; /* EQ 117 */
  if (mux < 0) mux = 0;                                                   /* (> 0) */
  double dx = mux * fz;                                                   /* EQ 110, zeta1 = 1 */
  double ex = capE((c->PEX1 + c->PEX2 * dfz + c->PEX3 * dfz * dfz) *
                   (1 - c->PEX4 * sgn(kx)) * c->LEX);                     /* EQ 112 */
  double kxk = fz * (c->PKX1 + c->PKX2 * dfz) * exp(c->PKX3 * dfz) * c->LKX; /* EQ 113 */
  double bx = kxk / plusEps(cx * dx);                                     /* EQ 114 */
  double svx = fz * (c->PVX1 + c->PVX2 * dfz) * c->LVX * lmux;            /* EQ 116 */
  double fx0 = mfSin(bx, cx, dx, ex, kx) + svx;                           /* EQ 107 */

  /* pure side slip, 10.4.7 */
  double gy = gamma * c->LGAY;                                            /* EQ 131 */
  double shy = (c->PHY1 + c->PHY2 * dfz) * c->LHY + c->PHY3 * gy;         /* EQ 132 */
  double ay = alpha + shy;                                                /* EQ 120 */
  double cy = c->PCY1 * c->LCY;                                           /* EQ 121 */
  double muy = (c->PDY1 + c->PDY2 * dfz) * (1 - c->PDY3 * gy * gy) * lmuy; /* EQ 123 */
  if (muy < 0) muy = 0;
  double dy = muy * fz;                                                   /* EQ 122, zeta2 = 1 */
  double ey = capE((c->PEY1 + c->PEY2 * dfz) *
                   (1 - (c->PEY3 + c->PEY4 * gy) * sgn(ay)) * c->LEY);    /* EQ 124 */
  double kya = c->PKY1 * fz0 * sin2Atan(fz / (c->PKY2 * fz0)) *
               (1 - c->PKY3 * fabs(gy)) * c->LKY;                         /* EQ 130 */
  double by = kya / plusEps(cy * dy);                                     /* EQ 127 */
  double svy = fz * ((c->PVY1 + c->PVY2 * dfz) * c->LVY +
                     (c->PVY3 + c->PVY4 * dfz) * gy) * lmuy;              /* EQ 129 */
  double fy0 = mfSin(by, cy, dy, ey, ay) + svy;                           /* EQ 119 */

  /* aligning torque, pure side slip, 10.4.8 */
  double gz = gamma * c->LGAZ;                                            /* EQ 151 */
  double sht = c->QHZ1 + c->QHZ2 * dfz + (c->QHZ3 + c->QHZ4 * dfz) * gz;  /* EQ 137 */
  double at = alpha + sht;                                                /* EQ 136 */
  double kyap = plusEps(kya);                                             /* EQ 141 */
  double shf = shy + svy / kyap;                                          /* EQ 140 */
  double ar = alpha + shf;                                                /* EQ 139 */
  /* lambda_mu,y -> mu_eff (EQ 202) may be 0 on ice: keep Bt finite */
  double bt = (c->QBZ1 + c->QBZ2 * dfz + c->QBZ3 * dfz * dfz) *
              (1 + c->QBZ4 * gz + c->QBZ5 * fabs(gz)) * c->LKY /
              (lmuy > MF_EPS ? lmuy : MF_EPS);                            /* EQ 150 */
  double ct = c->QCZ1;                                                    /* EQ 143 */
  double dt0 = fz * (r0 / fz0) * (c->QDZ1 + c->QDZ2 * dfz) * c->LTR;      /* EQ 144, no sgn Vcx */
  double dtt = dt0 * (1 + c->QDZ3 * gz + c->QDZ4 * gz * gz);              /* EQ 152, zeta5 = 1 */
  double et = capE((c->QEZ1 + c->QEZ2 * dfz + c->QEZ3 * dfz * dfz) *
                   (1 + (c->QEZ4 + c->QEZ5 * gz) * (2 / MF_PI) *
                            cmu_atan(bt * ct * at)));                     /* EQ 146 */
  double br = c->QBZ9 * c->LKY / (c->LMUY != 0 ? c->LMUY : 1) +
              c->QBZ10 * by * cy;                                         /* EQ 147, zeta6 = 1 */
  double dr = fz * r0 * ((c->QDZ6 + c->QDZ7 * dfz) * c->LRES +
                         (c->QDZ8 + c->QDZ9 * dfz) * gz) * lmuy;          /* EQ 153 */
  double t0 = dtt * mfCos(bt, ct, et, at) * calpha;                       /* EQ 135 */
  double mz0p = -t0 * fy0;                                                /* EQ 134 */
  double mzr0 = dr * cosAtan(br * ar) * calpha;                           /* EQ 149 */
  double mz0 = mz0p + mzr0;                                               /* EQ 133 */

  /* longitudinal force, combined slip, 10.4.9 */
  double shxa = c->RHX1;                                                  /* EQ 161 */
  double as = alpha + shxa;                                               /* EQ 157 */
  double bxa = c->RBX1 * cosAtan(c->RBX2 * kappa) * c->LXAL;              /* EQ 158 */
  double cxa = c->RCX1;                                                   /* EQ 159 */
  double exa = capE(c->REX1 + c->REX2 * dfz);                             /* EQ 160 */
  double gxa0 = mfCos(bxa, cxa, exa, shxa);                               /* EQ 156 */
  double gxa = fabs(gxa0) > MF_EPS ? mfCos(bxa, cxa, exa, as) / gxa0 : 1; /* EQ 155 */
  if (gxa < 0) gxa = 0;                                                   /* (> 0) */
  double fx = gxa * fx0;                                                  /* EQ 154 */

  /* lateral force, combined slip, 10.4.10 */
  double shyk = c->RHY1 + c->RHY2 * dfz;                                  /* EQ 169 */
  double ks = kappa + shyk;                                               /* EQ 165 */
  double byk = c->RBY1 * cosAtan(c->RBY2 * (alpha - c->RBY3)) * c->LYKA;  /* EQ 166 */
  double cyk = c->RCY1;                                                   /* EQ 167 */
  double eyk = capE(c->REY1 + c->REY2 * dfz);                             /* EQ 168 */
  double gyk0 = mfCos(byk, cyk, eyk, shyk);                               /* EQ 164 */
  double gyk = fabs(gyk0) > MF_EPS ? mfCos(byk, cyk, eyk, ks) / gyk0 : 1; /* EQ 163 */
  if (gyk < 0) gyk = 0;
  double dvyk = muy * fz * (c->RVY1 + c->RVY2 * dfz + c->RVY3 * gz) *
                cosAtan(c->RVY4 * alpha);                                 /* EQ 171, zeta2 = 1 */
  double svyk = dvyk * cmu_sin(c->RVY5 * cmu_atan(c->RVY6 * kappa)) * c->LVYKA;   /* EQ 172 */
  double fy = gyk * fy0 + svyk;                                           /* EQ 162 */

  /* aligning torque, combined slip, 10.4.11 */
  double kr = kxk / kyap;
  double ta = cmu_tan(at), tr = cmu_tan(ar);
  double ateq = cmu_atan(sqrt(ta * ta + kr * kr * kappa * kappa)) * sgn(at);  /* EQ 182 */
  double areq = cmu_atan(sqrt(tr * tr + kr * kr * kappa * kappa)) * sgn(ar);  /* EQ 183 */
  double s = r0 * (c->SSZ1 + c->SSZ2 * (fy / fz0) + (c->SSZ3 + c->SSZ4 * dfz) * gz) *
             c->LS;                                                       /* EQ 178 */
  double fyp = fy - svyk;                                                 /* EQ 176 */
  double t = dtt * mfCos(bt, ct, et, ateq) * calpha;                      /* EQ 175 */
  double mzp = -t * fyp;                                                  /* EQ 174 */
  *cosBr = cosAtan(br * areq);
  double mzr = dr * *cosBr * calpha;                                      /* EQ 181 */
  double mz = mzp + mzr + s * fx;                                         /* EQ 173 */

  /* overturning couple, 10.4.12 */
  double mx = fz * r0 * (c->QSX1 * c->LVMX - c->QSX2 * gamma + c->QSX3 * fy / fz0) *
              c->LMX;                                                     /* EQ 185 */

  /* rolling resistance, 10.4.13; it opposes the rolling direction and fades
   * out below VXLOW so that a wheel at rest is not driven backwards */
  double vref = c->LONGVL > 0 ? c->LONGVL : 10;
  double vq = p->vcx / vref;
  double my;
  if (c->QSY1 == 0 && c->QSY2 == 0)
    my = r0 * (svx + kxk * shx);                                          /* EQ 189 */
  else
    my = -fz * r0 * (c->QSY1 + c->QSY2 * fx / fz0 + c->QSY3 * fabs(vq) +
                     c->QSY4 * vq * vq * vq * vq) * c->LMY;               /* EQ 188 */
  double vlow = c->VXLOW > CM_TIRE_VFLOOR ? c->VXLOW : CM_TIRE_VFLOOR;
  double ramp = p->vr / vlow;
  my *= ramp > 1 ? 1 : ramp < -1 ? -1 : ramp;

  o->F[0] = fx;
  o->F[1] = fy;
  o->F[2] = fz;
  o->T[0] = mx;
  o->T[1] = my;
  o->T[2] = mz;
  o->fx0 = fx0;
  o->fy0 = fy0;
  o->mz0 = mz0;
}

void cm_tireMF52Steady(const cmTireMF52Coef* c, const cmTireMF52Point* p, cmTireOut* out) {
  double cosBr;
  memset(out, 0, sizeof *out);
  steady(c, p, cmu_cos(p->alpha), out, &cosBr);                          /* EQ 135/149/175/181 */
}

void cm_tireMF52Init(cmTireMF52* t, const cmTireMF52Coef* c, const cmTireMF52Cfg* cfg) {
  t->c = c;
  if (cfg) t->cfg = *cfg;
  else cm_tireMF52CfgDefaults(&t->cfg);
  t->u = t->v = 0;
}

void cm_tireMF52Eval(cmTireMF52* t, const cmTireIn* in, cmTireOut* out) {
  const cmTireMF52Coef* c = t->c;
  /* every output field is set below: steady (F, T, fx0, fy0, mz0, slip, alpha),
   * cm_tireSlipOut (the rest) and mzGyr here */
  /* mirror a tire fitted for the other side: lateral inputs in, lateral outputs out */
  double m = t->cfg.side != c->TYRESIDE ? -1.0 : 1.0;
  double gamma = m * in->camber;
  double fz = in->fz > 0 ? in->fz : 0;
  double r0 = c->UNLOADED_RADIUS;
  double fz0 = c->LFZO * c->FNOMIN;

  double re = cm_tireMF52Re(c, fz);
  cmTireSlip sl;
  cm_tireSlip(in, m, re, t->cfg.vMinSlip, t->cfg.vMinAlpha, &sl);
  double vx = sl.vx, vr = sl.vr, vsx = sl.vsx, vsy = sl.vsy, ax = sl.ax;
  double kappa = sl.kappa, alpha = sl.alpha;
  double kappaT = kappa, alphaT = alpha, dvdt = 0, tanAlphaT = sl.tanAlpha, dFxdOm = 0, kxkLow = 0;

  if (t->cfg.transient && in->dt > 0 && fz > 0 && fz0 > 0) {
    double dfz = (fz - fz0) / fz0;                                        /* EQ 95 */
    double sk = fz * (c->PTX1 + c->PTX2 * dfz) * exp(-c->PTX3 * dfz) * (r0 / fz0) *
                c->LSGKP;                                                 /* EQ 192 */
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
        kxkLow = fz * (c->PKX1 + c->PKX2 * dfz) * exp(c->PKX3 * dfz) * c->LKX; /* EQ 113 */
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

  cmTireMF52Point p = {kappaT, alphaT, gamma, fz, in->mu, vx, vr};
  double cosBr;
  /* cos(alpha') = cos(atan tan alpha') = 1/sqrt(1 + tan^2 alpha'), EQ 135/149/175/181 */
  steady(c, &p, cosAtan(tanAlphaT), out, &cosBr);
  if (dFxdOm > 0) {
    dFxdOm *= cm_tireSlopeLow(out->F[0], kappaT, kxkLow, (in->mu > 0 ? in->mu : 0) * fz);
  }
  out->mzGyr = 0;
  if (t->cfg.transient && fz > 0) {
    double mzg = c->QTZ1 * c->LGYR * c->MBELT * vr * dvdt * cosBr;       /* EQ 198, EQ 199 */
    out->mzGyr = mzg;
    out->T[2] += mzg;                                                     /* EQ 201 */
  }
  cm_tireSlipOut(&sl, m, re, t->u, t->v, out);
  out->mzGyr *= m;
  out->dFxdOm = dFxdOm;
}
