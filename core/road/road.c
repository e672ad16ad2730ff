/* road.c - centerline geometry of straights, arcs and clothoids; projection and surface.
 *
 * Clothoid evaluation (exact up to rounding): with the pose (p_j, h_j, k_j) at a
 * node, the point at distance d is p_j + e^(i h_j) F(d), where
 *   F(d) = integral_0^d E(v) dv,  E(v) = exp(i (k_j v + dk v^2 / 2)).
 * E satisfies E' = i (k_j + dk v) E, so its Taylor coefficients obey
 *   (n + 1) e_(n+1) = i (k_j e_n + dk e_(n-1)),  e_0 = 1,
 * and F is the term-by-term integral. Nodes are placed at build so that the
 * phase change over a node interval is at most 0.1 rad; a query is at most half
 * an interval from its node (<= 0.05 rad), so 10 terms reach 3e-20 with no
 * trigonometric call. E(d) also gives the tangent e^(i h) = e^(i h_j) E(d).
 * Each node keeps the 10 Taylor coefficients rotated to the inertial frame, so a
 * query is four Horner sums. The nodes themselves are chained at build with the
 * same series summed until the terms vanish, over whole intervals. */
#include "road.h"

#include "obstacle.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#define TWO_PI 6.283185307179586476925286766559
#define MAX_NODES 50000       /* per clothoid: about 800 full turns */
#define MAX_ALLNODES 200000   /* all clothoids of a road (~100 MB) */
#define NC 10                 /* Taylor terms kept per node: |phase| <= 0.05 -> 0.05^10/10! */
#define HINT_MOVES 3          /* segments walked from the hint before a full search */
#define HINT_BAND 1.0         /* the hint result is kept up to lane + margin + this [m] */

/* clothoid node: local arc length, position, curvature, and the Taylor
 * coefficients of the tangent (E rotated by the node heading) and of the
 * position offset (their integral), so a query is a Horner evaluation */
typedef struct Node {
  double u, x, y, k;
  double tx[NC], ty[NC];       /* T(u + d) = sum t_n d^n; t_0 = the node tangent */
  double ax[NC], ay[NC];       /* c(u + d) - c(u) = sum a_n d^(n+1), a_n = t_n / (n + 1) */
} Node;

typedef struct Seg {
  cmRoadSeg d;
  double s0, len;
  double x0, y0, h0, c0, sn0;  /* start pose, cos / sin of the start heading */
  double z0;                   /* centerline height at the start */
  double k0, dk;               /* curvature at the start and dk/ds */
  double hs;                   /* clothoid node spacing */
  double invLen, kmax;         /* 1 / len; the largest |curvature| on the segment */
  double dslope, dcamber;      /* slope and camber change per metre */
  double bandl, bandr;         /* lane + margin + HINT_BAND, left / right (hintOk) */
  double zflat;                /* flat: the height of the whole segment (z0 + 0.0: no -0) */
  int flat;                    /* a straight with slope and camber +0 at both ends */
  int node0, nnode;            /* clothoid nodes node0 .. node0 + nnode - 1 (both ends) */
} Seg;

/* a placed obstacle: reference point, axis (cos, sin) and the squared footprint reach */
typedef struct Obst {
  cmRoadObst o;
  double x0, y0, c, sn, reach2;
} Obst;

struct cmRoad {
  int n;
  int nobst;
  Obst* obst;                  /* (nobst) */
  Seg* seg;                    /* (n) */
  Node* node;                  /* all clothoid nodes */
  double len, groundMu;
  double xe, ye, he, ce, sne;  /* end pose */
};

/* one projection of a point onto one segment */
typedef struct Proj {
  double u;                    /* local arc length of the foot point */
  double t;                    /* cross(tangent, p - foot): left > 0 */
  double d2;                   /* squared distance to the foot point */
  int clamp;                   /* 0 interior, -1 held at the start, +1 held at the end */
} Proj;

static void setMsg(char* msg, size_t n, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
static void setMsg(char* msg, size_t n, const char* fmt, ...) {
  if (!msg || n == 0) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, n, fmt, ap);
  va_end(ap);
}

cmRoadSeg cm_roadSegDefault(double len) {
  cmRoadSeg d = {0};
  d.kind = CMR_STRAIGHT;
  d.length = len;
  d.wl = d.wr = 1.75;
  d.ml = d.mr = 0.5;
  d.mul = d.mur = 1.0;
  return d;
}

/* --- clothoid series -------------------------------------------------------------- */

/* 1 / n for the series recurrence (divisions are the slow part) */
static const double RECIP[] = {
    0.0,       1.0,       1.0 / 2,   1.0 / 3,   1.0 / 4,   1.0 / 5,   1.0 / 6,   1.0 / 7,
    1.0 / 8,   1.0 / 9,   1.0 / 10,  1.0 / 11,  1.0 / 12,  1.0 / 13,  1.0 / 14,  1.0 / 15,
    1.0 / 16,  1.0 / 17,  1.0 / 18,  1.0 / 19,  1.0 / 20,  1.0 / 21,  1.0 / 22,  1.0 / 23,
    1.0 / 24,  1.0 / 25,  1.0 / 26,  1.0 / 27,  1.0 / 28,  1.0 / 29,  1.0 / 30,  1.0 / 31,
    1.0 / 32,  1.0 / 33,  1.0 / 34,  1.0 / 35,  1.0 / 36,  1.0 / 37,  1.0 / 38,  1.0 / 39,
    1.0 / 40,  1.0 / 41,  1.0 / 42};
#define NTERM 40

/* F(d) and E(d) of the header comment for curvature k and rate dk */
static void series(double k, double dk, double d, double* fr, double* fi, double* er,
                   double* ei) {
  double p = k * d, q = dk * d * d;
  double pr = 0.0, pi = 0.0;         /* a_(n-1) */
  double ar = 1.0, ai = 0.0;         /* a_n = e_n d^n */
  double sr = 1.0, si = 0.0;         /* sum a_n / (n + 1) */
  double tr = 1.0, ti = 0.0;         /* sum a_n */
  for (int n = 1; n <= NTERM; n++) {
    /* a_n = i (p a_(n-1) + q a_(n-2)) / n */
    double br = p * ar + q * pr, bi = p * ai + q * pi;
    pr = ar;
    pi = ai;
    ar = -bi * RECIP[n];
    ai = br * RECIP[n];
    sr += ar * RECIP[n + 1];
    si += ai * RECIP[n + 1];
    tr += ar;
    ti += ai;
    if (fabs(ar) + fabs(ai) + fabs(pr) + fabs(pi) < 1e-18) break;
  }
  *fr = d * sr;
  *fi = d * si;
  *er = tr;
  *ei = ti;
}

/* --- evaluation on one segment ----------------------------------------------------- */

/* segPos for arcs and clothoids (out of line: the straight case is inlined) */
static void segPosCurved(const cmRoad* r, const Seg* g, double u, double* x, double* y, double* c,
                         double* sn) {
  if (g->d.kind == CMR_ARC) {
    /* chord 2 sin(k u / 2) / k in the direction h0 + k u / 2 (no cancellation for small k) */
    double half = 0.5 * g->k0 * u;
    double ch = cos(half), sh = sin(half);
    double chord = 2.0 * sh / g->k0;
    double dc = g->c0 * ch - g->sn0 * sh, ds = g->sn0 * ch + g->c0 * sh;
    *x = g->x0 + chord * dc;
    *y = g->y0 + chord * ds;
    *c = dc * ch - ds * sh;
    *sn = ds * ch + dc * sh;
  } else {
    int j = (int)floor(u / g->hs + 0.5);
    if (j < 0) j = 0;
    if (j > g->nnode - 1) j = g->nnode - 1;
    const Node* nd = &r->node[g->node0 + j];
    double d = u - nd->u;
    if (fabs(d) <= 0.51 * g->hs) {
      double px = nd->ax[NC - 1], py = nd->ay[NC - 1], tx = nd->tx[NC - 1], ty = nd->ty[NC - 1];
      for (int n = NC - 2; n >= 0; n--) {
        px = px * d + nd->ax[n];
        py = py * d + nd->ay[n];
        tx = tx * d + nd->tx[n];
        ty = ty * d + nd->ty[n];
      }
      *x = nd->x + px * d;
      *y = nd->y + py * d;
      *c = tx;
      *sn = ty;
    } else {
      /* outside the segment (cm_roadSegEval): the full series */
      double fr, fi, er, ei, nc = nd->tx[0], ns = nd->ty[0];
      series(nd->k, g->dk, d, &fr, &fi, &er, &ei);
      *x = nd->x + nc * fr - ns * fi;
      *y = nd->y + ns * fr + nc * fi;
      *c = nc * er - ns * ei;
      *sn = ns * er + nc * ei;
    }
  }
}

/* position and unit tangent at local u (any u for straights and arcs; clothoids
 * from the nearest node, u within the segment) */
static inline void segPos(const cmRoad* r, const Seg* g, double u, double* x, double* y,
                          double* c, double* sn) {
  if (g->d.kind == CMR_STRAIGHT) {
    *x = g->x0 + u * g->c0;
    *y = g->y0 + u * g->sn0;
    *c = g->c0;
    *sn = g->sn0;
  } else {
    segPosCurved(r, g, u, x, y, c, sn);
  }
}

static double segHeading(const Seg* g, double u) { return g->h0 + u * (g->k0 + 0.5 * g->dk * u); }
static double segCurv(const Seg* g, double u) { return g->k0 + g->dk * u; }

/* --- build -------------------------------------------------------------------------- */

static int isFin(double v) { return isfinite(v) != 0; }
static int isPlusZero(double v) { return v == 0.0 && !signbit(v); }

/* clothoid node intervals: phase change per interval kmax hs + |dk| hs^2 <= 0.1 */
static int clothoidIntervals(double len, double k0, double k1) {
  double kmax = fmax(fabs(k0), fabs(k1)), dk = fabs(k1 - k0) / len;
  double m = ceil(len * kmax / 0.08);
  if (m < 1.0) m = 1.0;
  if (m > (double)MAX_NODES) return -1;
  int n = (int)m;
  for (;;) {
    double hs = len / (double)n;
    if (kmax * hs + dk * hs * hs <= 0.1) return n;
    if (n > MAX_NODES / 2) return -1;
    n *= 2;
  }
}

static int checkSeg(const cmRoadSeg* d, int i, int* nint, char* msg, size_t nmsg) {
  *nint = 0;
  const double v[] = {d->length, d->radius, d->angle, d->k0,  d->k1,     d->wl,     d->wr,
                      d->ml,     d->mr,     d->mul,   d->mur, d->slope0, d->slope1, d->camber0,
                      d->camber1};
  for (size_t k = 0; k < sizeof v / sizeof v[0]; k++) {
    if (!isFin(v[k])) {
      setMsg(msg, nmsg, "segment %d: value is not finite", i + 1);
      return -1;
    }
  }
  if (d->wl < 0 || d->wr < 0 || d->ml < 0 || d->mr < 0) {
    setMsg(msg, nmsg, "segment %d: negative lane or margin width", i + 1);
    return -1;
  }
  if (d->mul < 0 || d->mur < 0) {
    setMsg(msg, nmsg, "segment %d: negative friction", i + 1);
    return -1;
  }
  switch (d->kind) {
  case CMR_STRAIGHT:
    if (!(d->length > 0)) break;
    return 0;
  case CMR_ARC:
    if (!(d->radius > 0)) {
      setMsg(msg, nmsg, "segment %d: arc radius must be > 0", i + 1);
      return -1;
    }
    if (d->angle == 0.0) {
      setMsg(msg, nmsg, "segment %d: arc angle must not be 0", i + 1);
      return -1;
    }
    if (!isFin(d->radius * fabs(d->angle))) break;
    /* the inner edge must stay on the inner side of the center: else the surface
     * folds over (overlaps itself) */
    if (d->radius <= (d->angle > 0 ? d->wl + d->ml : d->wr + d->mr)) {
      setMsg(msg, nmsg,
             "segment %d: arc radius %g is not larger than the road width inside the turn "
             "(%g m): the road overlaps itself",
             i + 1, d->radius, d->angle > 0 ? d->wl + d->ml : d->wr + d->mr);
      return -1;
    }
    return 0;
  case CMR_CLOTHOID:
    if (!(d->length > 0)) break;
    {
      double kl = fmax(fmax(d->k0, d->k1), 0.0), kr = fmax(fmax(-d->k0, -d->k1), 0.0);
      if (kl * (d->wl + d->ml) >= 1.0 || kr * (d->wr + d->mr) >= 1.0) {
        setMsg(msg, nmsg,
               "segment %d: clothoid radius %g is not larger than the road width inside the "
               "turn: the road overlaps itself",
               i + 1, 1.0 / fmax(kl, kr));
        return -1;
      }
    }
    *nint = clothoidIntervals(d->length, d->k0, d->k1);
    if (*nint < 0) {
      setMsg(msg, nmsg, "segment %d: clothoid turns too much (%.3g rad)", i + 1,
             0.5 * (fabs(d->k0) + fabs(d->k1)) * d->length);
      return -1;
    }
    return 0;
  default:
    setMsg(msg, nmsg, "segment %d: unknown kind %d", i + 1, d->kind);
    return -1;
  }
  setMsg(msg, nmsg, "segment %d: length must be > 0", i + 1);
  return -1;
}

/* Taylor coefficients of E at a node: (n + 1) e_(n+1) = i (k e_n + dk e_(n-1)) */
static void nodeCoef(Node* nd, double c, double sn, double dk) {
  double er = 1.0, ei = 0.0, pr = 0.0, pi = 0.0;
  for (int n = 0; n < NC; n++) {
    nd->tx[n] = c * er - sn * ei;
    nd->ty[n] = sn * er + c * ei;
    nd->ax[n] = nd->tx[n] * RECIP[n + 1];
    nd->ay[n] = nd->ty[n] * RECIP[n + 1];
    double br = nd->k * er + dk * pr, bi = nd->k * ei + dk * pi;
    pr = er;
    pi = ei;
    er = -bi * RECIP[n + 1];
    ei = br * RECIP[n + 1];
  }
}

static void fillNodes(cmRoad* r, Seg* g, int nint) {
  Node* nd = &r->node[g->node0];
  g->hs = g->len / (double)nint;
  nd[0].u = 0.0;
  nd[0].x = g->x0;
  nd[0].y = g->y0;
  nd[0].k = g->k0;
  nodeCoef(&nd[0], g->c0, g->sn0, g->dk);
  for (int j = 1; j <= nint; j++) {
    const Node* a = &nd[j - 1];
    double u = j == nint ? g->len : (double)j * g->hs;
    double fr, fi, er, ei, ac = a->tx[0], as = a->ty[0];
    series(a->k, g->dk, u - a->u, &fr, &fi, &er, &ei);
    double h = segHeading(g, u);
    nd[j].u = u;
    nd[j].x = a->x + ac * fr - as * fi;
    nd[j].y = a->y + as * fr + ac * fi;
    nd[j].k = segCurv(g, u);
    nodeCoef(&nd[j], cos(h), sin(h), g->dk);
  }
}

int cm_roadBuild(const cmRoadSeg* seg, int n, const cmRoadOrigin* org, double groundMu,
                 cmRoad** out, char* msg, size_t nmsg) {
  *out = NULL;
  if (msg && nmsg) msg[0] = '\0';
  if (!seg || n < 1) {
    setMsg(msg, nmsg, "road has no segments");
    return -1;
  }
  cmRoadOrigin o = org ? *org : (cmRoadOrigin){0, 0, 0, 0};
  if (!isFin(o.x) || !isFin(o.y) || !isFin(o.z) || !isFin(o.heading) || !isFin(groundMu)) {
    setMsg(msg, nmsg, "origin or ground friction is not finite");
    return -1;
  }
  long nnode = 0;
  for (int i = 0; i < n; i++) {
    int nint;
    if (checkSeg(&seg[i], i, &nint, msg, nmsg) < 0) return -1;
    if (nint > 0) nnode += nint + 1;
    if (nnode > MAX_ALLNODES) {
      setMsg(msg, nmsg, "segment %d: too many clothoid nodes", i + 1);
      return -1;
    }
  }
  cmRoad* r = calloc(1, sizeof *r);
  if (!r) goto nomem;
  r->seg = calloc((size_t)n, sizeof *r->seg);
  if (!r->seg) goto nomem;
  if (nnode > 0) {
    r->node = calloc((size_t)nnode, sizeof *r->node);
    if (!r->node) goto nomem;
  }
  r->n = n;
  r->groundMu = groundMu < 0 ? CMR_GROUND_MU : groundMu;

  double x = o.x, y = o.y, h = o.heading, z = o.z, s = 0.0;
  int next = 0;
  for (int i = 0; i < n; i++) {
    Seg* g = &r->seg[i];
    g->d = seg[i];
    const cmRoadSeg* d = &g->d;
    g->s0 = s;
    g->x0 = x;
    g->y0 = y;
    g->h0 = h;
    g->c0 = cos(h);
    g->sn0 = sin(h);
    g->z0 = z;
    if (d->kind == CMR_ARC) {
      g->len = d->radius * fabs(d->angle);
      g->k0 = (d->angle > 0 ? 1.0 : -1.0) / d->radius;
    } else if (d->kind == CMR_CLOTHOID) {
      g->len = d->length;
      g->k0 = d->k0;
      g->dk = (d->k1 - d->k0) / d->length;
      int nint = clothoidIntervals(d->length, d->k0, d->k1);
      g->node0 = next;
      g->nnode = nint + 1;
      next += nint + 1;
      fillNodes(r, g, nint);
    } else {
      g->len = d->length;
    }
    double c, sn;
    g->invLen = 1.0 / g->len;
    g->kmax = fmax(fabs(g->k0), fabs(segCurv(g, g->len)));
    g->dslope = (d->slope1 - d->slope0) * g->invLen;
    g->dcamber = (d->camber1 - d->camber0) * g->invLen;
    g->bandl = d->wl + d->ml + HINT_BAND;
    g->bandr = d->wr + d->mr + HINT_BAND;
    g->flat = d->kind == CMR_STRAIGHT && isPlusZero(d->slope0) && isPlusZero(d->slope1) &&
              isPlusZero(d->camber0) && isPlusZero(d->camber1);
    g->zflat = g->z0 + 0.0;
    segPos(r, g, g->len, &x, &y, &c, &sn);
    h = segHeading(g, g->len);
    z += g->len * (d->slope0 + 0.5 * (d->slope1 - d->slope0));
    s += g->len;
  }
  r->len = s;
  r->xe = x;
  r->ye = y;
  r->he = h;
  r->ce = cos(h);
  r->sne = sin(h);
  *out = r;
  return 0;
nomem:
  cm_roadFree(r);
  setMsg(msg, nmsg, "out of memory");
  return -1;
}

void cm_roadFree(cmRoad* r) {
  if (!r) return;
  free(r->seg);
  free(r->node);
  free(r->obst);
  free(r);
}

int cm_roadNSeg(const cmRoad* r) { return r->n; }
double cm_roadLength(const cmRoad* r) { return r->len; }
double cm_roadSegS0(const cmRoad* r, int i) { return i >= 0 && i < r->n ? r->seg[i].s0 : NAN; }

void cm_roadSegEval(const cmRoad* r, int i, double u, double* x, double* y, double* heading,
                    double* curv) {
  const Seg* g = &r->seg[i < 0 ? 0 : i >= r->n ? r->n - 1 : i];
  double px, py, c, sn;
  segPos(r, g, u, &px, &py, &c, &sn);
  if (x) *x = px;
  if (y) *y = py;
  if (heading) *heading = segHeading(g, u);
  if (curv) *curv = segCurv(g, u);
}

/* --- projection ----------------------------------------------------------------------- */

/* foot point held at local u (an end) */
static void projAt(const cmRoad* r, const Seg* g, double px, double py, double u, int clamp,
                   Proj* p) {
  double x, y, c, sn;
  segPos(r, g, u, &x, &y, &c, &sn);
  double dx = px - x, dy = py - y;
  p->u = u;
  p->t = c * dy - sn * dx;
  p->d2 = dx * dx + dy * dy;
  p->clamp = clamp;
}

static void projStraight(const Seg* g, double px, double py, Proj* p) {
  double dx = px - g->x0, dy = py - g->y0;
  double a = dx * g->c0 + dy * g->sn0;
  p->t = g->c0 * dy - g->sn0 * dx;
  if (a < 0.0) {
    p->u = 0.0;
    p->clamp = -1;
    p->d2 = a * a + p->t * p->t;
  } else if (a > g->len) {
    p->u = g->len;
    p->clamp = 1;
    p->d2 = (a - g->len) * (a - g->len) + p->t * p->t;
  } else {
    p->u = a;
    p->clamp = 0;
    p->d2 = p->t * p->t;
  }
}

static void projArc(const cmRoad* r, const Seg* g, double px, double py, Proj* p) {
  double k = g->k0, sg = k > 0 ? 1.0 : -1.0, rad = 1.0 / fabs(k);
  double cx = g->x0 - g->sn0 / k, cy = g->y0 + g->c0 / k;
  double vx = px - cx, vy = py - cy;
  /* unit vector center -> start, angle from it in the direction of travel */
  double rx = sg * g->sn0, ry = -sg * g->c0;
  double phi = atan2(sg * (rx * vy - ry * vx), rx * vx + ry * vy);
  if (phi < 0.0) phi += TWO_PI;
  double span = fabs(k) * g->len;
  if (phi <= span) {
    double rho = hypot(vx, vy);
    p->u = phi * rad;
    p->t = sg * (rad - rho);
    p->d2 = p->t * p->t;
    p->clamp = 0;
    return;
  }
  Proj a, b;
  projAt(r, g, px, py, 0.0, -1, &a);
  projAt(r, g, px, py, g->len, 1, &b);
  *p = a.d2 <= b.d2 ? a : b;
}

/* f(u) = (p - c(u)) . T(u), zero at a foot point; Newton kept inside [a, b] where
 * f(a) > 0 >= f(b), started from the osculating circle at the nearer node. Once
 * the error left after a step (quadratic convergence) is below 1e-14 m, that
 * step is taken without another evaluation, t moved by its Taylor terms. */
static void clothoidRoot(const cmRoad* r, const Seg* g, double px, double py, const Node* na,
                         double fa, const Node* nb, double fb, Proj* p) {
  const Node* nd = fa <= -fb ? na : nb;
  double nc = nd->tx[0], ns = nd->ty[0];
  double la = (px - nd->x) * nc + (py - nd->y) * ns;
  double lb = (py - nd->y) * nc - (px - nd->x) * ns;
  double den = 1.0 - nd->k * lb;
  double a = na->u, b = nb->u;
  double u = nd->u + (den > 0.1 ? la / den : la);
  if (!(u > a && u < b)) u = a + (b - a) * fa / (fa - fb);
  double tol = 1e-13 * (1.0 + g->len);
  for (int it = 0; it < 80; it++) {
    double x, y, c, sn;
    segPos(r, g, u, &x, &y, &c, &sn);
    double dx = px - x, dy = py - y;
    double f = dx * c + dy * sn;
    double tt = c * dy - sn * dx;
    if (f > 0) a = u;
    else b = u;
    double k = segCurv(g, u), fp = -1.0 + k * tt;
    double du = fp < 0.0 ? -f / fp : 0.0;
    /* error left after this step: f'' du^2 / (2 |f'|), f'' = dk t - k^2 f */
    if (fp < 0.0 && fabs(du) <= 1e-4 &&
        fabs(g->dk * tt - k * k * f) * du * du <= -2e-14 * fp) {
      double un = u + du;
      p->u = un < na->u ? na->u : un > nb->u ? nb->u : un;
      /* t' = -k f, t'' = -dk f - k f' */
      p->t = tt - k * f * du - 0.5 * (g->dk * f + k * fp) * du * du;
      p->d2 = p->t * p->t;
      p->clamp = 0;
      return;
    }
    double un = u + du;
    if (fp >= 0.0 || !(un > a && un < b)) un = 0.5 * (a + b);
    if (b - a <= tol) break;
    u = un;
  }
  projAt(r, g, px, py, u, 0, p);
}

static void projClothoid(const cmRoad* r, const Seg* g, double px, double py, Proj* p) {
  const Node* nd = &r->node[g->node0];
  int m = g->nnode;
  p->d2 = INFINITY;
  double fprev = 0.0;
  for (int j = 0; j < m; j++) {
    double f = (px - nd[j].x) * nd[j].tx[0] + (py - nd[j].y) * nd[j].ty[0];
    Proj q;
    int have = 0;
    if (j == 0 && f <= 0.0) {
      projAt(r, g, px, py, 0.0, f < 0.0 ? -1 : 0, &q);
      have = 1;
    } else if (j > 0 && fprev > 0.0 && f <= 0.0) {
      clothoidRoot(r, g, px, py, &nd[j - 1], fprev, &nd[j], f, &q);
      have = 1;
    }
    if (have && q.d2 < p->d2) *p = q;
    if (j == m - 1 && f >= 0.0) {
      projAt(r, g, px, py, g->len, f > 0.0 ? 1 : 0, &q);
      if (q.d2 < p->d2) *p = q;
    }
    fprev = f;
  }
}

static void project(const cmRoad* r, int i, double px, double py, Proj* p) {
  const Seg* g = &r->seg[i];
  if (g->d.kind == CMR_STRAIGHT) projStraight(g, px, py, p);
  else if (g->d.kind == CMR_ARC) projArc(r, g, px, py, p);
  else projClothoid(r, g, px, py, p);
}

/* the hint result is kept if it is a foot point inside the road band */
static int hintOk(const cmRoad* r, int i, const Proj* p) {
  const Seg* g = &r->seg[i];
  if (p->clamp < 0 && i > 0) return 0;
  if (p->clamp > 0 && i < r->n - 1) return 0;
  double band = p->t >= 0 ? g->bandl : g->bandr;
  if (g->kmax * fabs(p->t) >= 0.9) return 0;
  return fabs(p->t) <= band;
}

/* cm_roadToST without the fast path of toST (out of line, as surfaceGeneral) */
static __attribute__((noinline)) int toSTGeneral(const cmRoad* r, double x, double y, double* s, double* t, int* hint) {
  Proj p;
  int i = -1;
  if (hint && *hint >= 0 && *hint < r->n) {
    int j = *hint, dir = 0;
    for (int mv = 0;; mv++) {
      project(r, j, x, y, &p);
      if (p.clamp > 0 && j < r->n - 1 && dir >= 0 && mv < HINT_MOVES) {
        j++;
        dir = 1;
      } else if (p.clamp < 0 && j > 0 && dir <= 0 && mv < HINT_MOVES) {
        j--;
        dir = -1;
      } else {
        break;
      }
    }
    if (hintOk(r, j, &p)) i = j;
  }
  if (i < 0) {
    /* full search: the nearest foot point, the first segment on ties. A projection
     * held at a segment end (clamp) that ties with a true foot point to rounding is
     * the neighbour's foot point seen from outside: the true one wins */
    Proj q;
    for (int j = 0; j < r->n; j++) {
      project(r, j, x, y, &q);
      double tie = 1e-12 * (1.0 + (i < 0 ? 0.0 : p.d2));
      int better = i < 0 || (q.clamp == 0 && p.clamp != 0 ? q.d2 <= p.d2 + tie
                             : q.clamp != 0 && p.clamp == 0 ? q.d2 < p.d2 - tie
                                                            : q.d2 < p.d2);
      if (better) {
        p = q;
        i = j;
      }
    }
  }
  const Seg* g = &r->seg[i];
  double ss = g->s0 + p.u, tt = p.t;
  if (i == 0 && p.clamp < 0) {
    double dx = x - g->x0, dy = y - g->y0;
    ss = dx * g->c0 + dy * g->sn0;
    tt = g->c0 * dy - g->sn0 * dx;
  } else if (i == r->n - 1 && p.clamp > 0) {
    double dx = x - r->xe, dy = y - r->ye;
    ss = r->len + dx * r->ce + dy * r->sne;
    tt = r->ce * dy - r->sne * dx;
  }
  if (s) *s = ss;
  if (t) *t = tt;
  if (hint) *hint = i;
  return i;
}

/* cm_roadToST. Fast path (a wheel on a straight, the common case): the hint's segment is
 * a straight and the point projects inside it and inside its band - what the hint walk
 * and hintOk of toSTGeneral accept at once (kmax = 0 on a straight), with the same
 * arithmetic as projStraight, so the result is the same to the bit */
static inline int toST(const cmRoad* r, double x, double y, double* s, double* t, int* hint) {
  if (hint && *hint >= 0 && *hint < r->n) {
    const Seg* g = &r->seg[*hint];
    if (g->d.kind == CMR_STRAIGHT) {
      double dx = x - g->x0, dy = y - g->y0;
      double a = dx * g->c0 + dy * g->sn0;
      double tt = g->c0 * dy - g->sn0 * dx;
      if (a >= 0.0 && a <= g->len && fabs(tt) <= (tt >= 0 ? g->bandl : g->bandr)) {
        if (s) *s = g->s0 + a;
        if (t) *t = tt;
        return *hint;
      }
    }
  }
  return toSTGeneral(r, x, y, s, t, hint);
}

int cm_roadToST(const cmRoad* r, double x, double y, double* s, double* t, int* hint) {
  return toST(r, x, y, s, t, hint);
}

/* --- surface --------------------------------------------------------------------------- */

/* segment holding s (the first for s < 0, the last beyond the end) */
static int segOf(const cmRoad* r, double s) {
  int lo = 0, hi = r->n - 1;
  while (lo < hi) {
    int mid = (lo + hi + 1) / 2;
    if (r->seg[mid].s0 <= s) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/* height at (s, t) on segment g and its gradient in s and t; beyond the edges and
 * the ends the edge value is held (gradient 0 across the held direction) */
static inline double height(const cmRoad* r, const Seg* g, double s, double t, double* dzds,
                            double* dzdt) {
  const cmRoadSeg* d = &g->d;
  int ins = s >= 0.0 && s <= r->len;
  double u = s - g->s0;
  if (u < 0.0) u = 0.0;
  if (u > g->len) u = g->len;
  double el = d->wl + d->ml, er = d->wr + d->mr;
  int intt = t >= -er && t <= el;
  double tc = t < -er ? -er : t > el ? el : t;
  double dq = g->dcamber;
  double slope = d->slope0 + g->dslope * u;
  double q = d->camber0 + dq * u;
  double zc = g->z0 + u * (d->slope0 + 0.5 * g->dslope * u);
  if (dzds) *dzds = ins ? slope + dq * tc : 0.0;
  if (dzdt) *dzdt = intt ? q : 0.0;
  return zc + q * tc;
}

/* cm_roadPoint on segment i = segOf(s) (out of line: the straight case is inlined) */
static __attribute__((noinline)) void pointGeneral(const cmRoad* r, int i, double s, double t,
                                                   double* x, double* y, double* z,
                                                   double* heading, double* curv) {
  double px, py, c, sn, h, k;
  const Seg* g = &r->seg[i];
  if (s < 0.0) {
    px = g->x0 + s * g->c0;
    py = g->y0 + s * g->sn0;
    c = g->c0;
    sn = g->sn0;
    h = g->h0;
    k = 0.0;
  } else if (s > r->len) {
    px = r->xe + (s - r->len) * r->ce;
    py = r->ye + (s - r->len) * r->sne;
    c = r->ce;
    sn = r->sne;
    h = r->he;
    k = 0.0;
  } else {
    double u = s - g->s0;
    if (u > g->len) u = g->len;
    segPos(r, g, u, &px, &py, &c, &sn);
    h = segHeading(g, u);
    k = segCurv(g, u);
  }
  if (x) *x = px - t * sn;
  if (y) *y = py + t * c;
  if (z) *z = height(r, g, s, t, NULL, NULL);
  if (heading) *heading = h;
  if (curv) *curv = k;
}

/* cm_roadPoint on segment i = segOf(s) */
static inline void pointOn(const cmRoad* r, int i, double s, double t, double* x, double* y,
                           double* z, double* heading, double* curv) {
  const Seg* g = &r->seg[i];
  if (g->d.kind != CMR_STRAIGHT || !(s >= 0.0 && s <= r->len)) {
    pointGeneral(r, i, s, t, x, y, z, heading, curv);
    return;
  }
  /* a straight, s on the road: pointGeneral's last branch with segPos's straight case */
  double u = s - g->s0;
  if (u > g->len) u = g->len;
  if (x) *x = (g->x0 + u * g->c0) - t * g->sn0;
  if (y) *y = (g->y0 + u * g->sn0) + t * g->c0;
  if (z) *z = height(r, g, s, t, NULL, NULL);
  if (heading) *heading = segHeading(g, u);
  if (curv) *curv = segCurv(g, u);
}

/* cm_roadPointGrad on segment i = segOf(s) */
static inline void gradOn(const cmRoad* r, int i, double s, double t, double* dzds, double* dzdt,
                          double* dkds) {
  const Seg* g = &r->seg[i];
  double a, b;
  height(r, g, s, t, &a, &b);
  if (dzds) *dzds = a;
  if (dzdt) *dzdt = b;
  if (dkds) *dkds = s >= 0.0 && s <= r->len ? g->dk : 0.0;
}

void cm_roadPoint(const cmRoad* r, double s, double t, double* x, double* y, double* z,
                  double* heading, double* curv) {
  pointOn(r, segOf(r, s), s, t, x, y, z, heading, curv);
}

void cm_roadPointGrad(const cmRoad* r, double s, double t, double* dzds, double* dzdt, double* dkds) {
  gradOn(r, segOf(r, s), s, t, dzds, dzdt, dkds);
}

void cm_roadPointAll(const cmRoad* r, double s, double t, cmRoadPt* p) {
  int i = segOf(r, s);
  pointOn(r, i, s, t, &p->x, &p->y, &p->z, &p->heading, &p->curv);
  gradOn(r, i, s, t, &p->dzds, &p->dzdt, &p->dkds);
}

/* lane, margin or the ground beside the road at (s, t) of segment d */
static inline int zoneOf(const cmRoad* r, const cmRoadSeg* d, double s, double t) {
  double w = t >= 0 ? d->wl : d->wr, m = t >= 0 ? d->ml : d->mr, at = fabs(t);
  if (s < 0.0 || s > r->len || at > w + m) return CMR_GROUND;
  if (at > w) return CMR_MARGIN;
  return CMR_LANE;
}

/* cm_roadSurface on a flat straight without obstacles, the hint's segment, the point
 * inside it and its band (toST's fast path). There the general code below gives, to the
 * bit: z = z0 + 0.0 (u * (+0) = +0 for the finite u of such a point; + 0.0 turns a -0 into
 * +0); dz/ds = dz/dt = +0; the normal's gx, gy: +0 after "+= ogx" with ogx = +0 (whatever
 * the sign of c * 0 and sn * 0), nn = 1, so the normal is (-0, -0, 1); the zone and the
 * friction as below. Returns the zone, or -1: the general path. */
static inline int surfaceFlat(const cmRoad* r, double x, double y, double* z, double normal[3],
                              double* mu, const int* hint) {
  if (r->nobst > 0 || !hint || *hint < 0 || *hint >= r->n) return -1;
  const Seg* g = &r->seg[*hint];
  if (!g->flat) return -1;
  double dx = x - g->x0, dy = y - g->y0;
  double a = dx * g->c0 + dy * g->sn0;
  double t = g->c0 * dy - g->sn0 * dx;
  if (!(a >= 0.0 && a <= g->len && fabs(t) <= (t >= 0 ? g->bandl : g->bandr))) return -1;
  double s = g->s0 + a;
  const cmRoadSeg* d = &g->d;
  int zone = zoneOf(r, d, s, t);
  if (z) *z = g->zflat;
  if (mu) *mu = zone == CMR_GROUND ? r->groundMu : t >= 0 ? d->mul : d->mur;
  if (normal) {
    normal[0] = -0.0;
    normal[1] = -0.0;
    normal[2] = 1.0;
  }
  return zone;
}

/* cm_roadSurface without the fast path (out of line: the fast path needs no stack frame) */
static __attribute__((noinline)) int surfaceGeneral(const cmRoad* r, double x, double y,
                                                    double* z, double normal[3], double* mu,
                                                    int* hint) {
  double s, t;
  int i = toST(r, x, y, &s, &t, hint);
  const Seg* g = &r->seg[i];
  const cmRoadSeg* d = &g->d;
  int zone = zoneOf(r, d, s, t);
  double dzds, dzdt;
  double zz = height(r, g, s, t, &dzds, &dzdt);
  double mm = zone == CMR_GROUND ? r->groundMu : t >= 0 ? d->mul : d->mur;
  double gx = 0.0, gy = 0.0;
  if (normal) {
    double u = s - g->s0, c = r->ce, sn = r->sne, k = 0.0;
    if (s < 0.0) {
      c = g->c0;
      sn = g->sn0;
    } else if (s <= r->len) {
      double px, py;
      if (u > g->len) u = g->len;
      segPos(r, g, u, &px, &py, &c, &sn);
      k = segCurv(g, u);
    }
    /* a step ds on the centerline moves the point at t by (1 - k t) ds */
    double metric = 1.0 - k * t;
    if (metric < 0.1) metric = 0.1;
    double a = dzds / metric;
    gx = c * a - sn * dzdt;
    gy = sn * a + c * dzdt;
  }
  /* obstacles on top (Appendix E): the highest one whose footprint holds the point gives
   * the height, its slope and its friction */
  double hob = -1.0, ogx = 0.0, ogy = 0.0;
  for (int j = 0; j < r->nobst; j++) {
    const Obst* ob = &r->obst[j];
    double dx = x - ob->x0, dy = y - ob->y0;
    if (dx * dx + dy * dy > ob->reach2) continue;
    double h, hu, hv;
    if (!cm_roadObstHeight(&ob->o, ob->c * dx + ob->sn * dy, ob->c * dy - ob->sn * dx, &h, &hu,
                           &hv) ||
        h <= hob)
      continue;
    if (hob < 0.0) hob = 0.0;
    ogx = ob->c * hu - ob->sn * hv;
    ogy = ob->sn * hu + ob->c * hv;
    hob = h;
    mm = ob->o.fric;
  }
  if (z) *z = zz + (hob > 0.0 ? hob : 0.0);
  if (mu) *mu = mm;
  if (normal) {
    gx += ogx;
    gy += ogy;
    double nn = 1.0 / sqrt(1.0 + gx * gx + gy * gy);
    normal[0] = -gx * nn;
    normal[1] = -gy * nn;
    normal[2] = nn;
  }
  return zone;
}

int cm_roadSurface(const cmRoad* r, double x, double y, double* z, double normal[3], double* mu,
                   int* hint) {
  int zone = surfaceFlat(r, x, y, z, normal, mu, hint);
  return zone >= 0 ? zone : surfaceGeneral(r, x, y, z, normal, mu, hint);
}

int cm_roadSetObstacles(cmRoad* r, const cmRoadObst* o, int n, int* ibad, char* msg,
                        size_t nmsg) {
  if (ibad) *ibad = -1;
  if (msg && nmsg) msg[0] = '\0';
  if (n < 0 || (n > 0 && !o)) {
    setMsg(msg, nmsg, "no obstacles given");
    return -1;
  }
  Obst* ob = n > 0 ? calloc((size_t)n, sizeof *ob) : NULL;
  if (n > 0 && !ob) {
    setMsg(msg, nmsg, "out of memory");
    return -1;
  }
  for (int i = 0; i < n; i++) {
    const cmRoadObstKind* k = cm_roadObstKind(o[i].kind);
    char why[160];
    int bad = 0;
    if (!k) {
      snprintf(why, sizeof why, "unknown obstacle kind %d", o[i].kind);
      bad = 1;
    } else if (k->check(&o[i], why, sizeof why) < 0) {
      bad = 1;
    } else {
      /* off the road: the reference point must lie on the road, lane or margin */
      double s = o[i].dist, t = o[i].offset;
      int j = s >= 0.0 && s <= r->len ? segOf(r, s) : 0;
      const cmRoadSeg* d = &r->seg[j].d;
      double wmax = t >= 0 ? d->wl + d->ml : d->wr + d->mr;
      if (!(s >= 0.0 && s <= r->len)) {
        snprintf(why, sizeof why, "off the road: Dist %g is outside the road [0, %g]", s,
                 r->len);
        bad = 1;
      } else if (fabs(t) > wmax) {
        snprintf(why, sizeof why,
                 "off the road: offset %g is beyond the road edge (%g m %s of the centerline)", t,
                 wmax, t >= 0 ? "left" : "right");
        bad = 1;
      }
    }
    if (bad) {
      setMsg(msg, nmsg, "obstacle %d (%s): %s", i + 1, k ? k->name : "?", why);
      if (ibad) *ibad = i;
      free(ob);
      return -1;
    }
    double h;
    ob[i].o = o[i];
    cm_roadPoint(r, o[i].dist, o[i].offset, &ob[i].x0, &ob[i].y0, NULL, &h, NULL);
    h += o[i].kind == CMR_OBST_CYLINDER ? 0.0 : o[i].angle;
    ob[i].c = cos(h);
    ob[i].sn = sin(h);
    double re = k->reach(&o[i]) * (1.0 + 1e-12);
    ob[i].reach2 = re * re;
  }
  free(r->obst);
  r->obst = ob;
  r->nobst = n;
  return 0;
}

int cm_roadNObst(const cmRoad* r) { return r->nobst; }
