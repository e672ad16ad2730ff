/* obstacles.c - obstacle management, maneuver evaluation and output (spec Appendix B) */
#include "obstacles.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846
#define MAXEVENTS 1000000     /* events per Calc: a guard against a stuck loop */

/* the superimposed offset in force (one per direction) */
typedef struct Sup {
  int kind;                   /* ObstSup_None (= hold), Sinus, SinusFade, Triangle */
  int bydist;                 /* phase variable: 0 time, 1 distance */
  double u0;                  /* t or s where the phase variable is 0 */
  double p[5];
  double hold;                /* None: the held value */
  double a0, len;             /* SinusFade: initial amplitude, fade length in u */
  double ph0;                 /* sinus phase at u = 0 [rad] */
} Sup;

typedef struct State {
  double t, s, v;             /* time, nominal unwrapped road distance, velocity */
  double a;                   /* commanded acceleration of the step */
  double vt;                  /* ObstLong_v: the end velocity (a stops there) */
  int hasvt;
  int step;                   /* current maneuver; nMan: all done (lifetime over) */
  int bydist;                 /* the step is limited by distance */
  double t0, s0, len;         /* start of the step; its length in t or s (inf: none) */
  double y0, y1;              /* lateral nominal motion from y0 to y1 over the step */
  int active;
  Sup sl, sq;                 /* longitudinal, lateral */
} State;

struct tObsts {
  int n, cap;
  tObstcl* o;                 /* copies, Man owned                         (n) */
  State* st;                  /*                                           (n) */
  int ended;
  const cmRoad* road;
};

/* Table 12.2, date 2005-07-05: l, w, h, zOffset */
static const struct {
  const char* name;
  double l, w, h, z;
} kinds[ObstKind_N] = {
    {"", 0, 0, 0, 0},
    {"LowPerfPassCar", 4.1, 1.7, 1.2, 0.2},
    {"HighPerfPassCar", 4.8, 1.8, 1.2, 0.2},
    {"HeavySnglUnitTruck", 6.8, 2.5, 3.2, 0.3},
    {"TrailerTruck", 18.0, 2.5, 3.2, 0.3},
    {"Bus", 12.0, 2.5, 3.4, 0.2},
    {"Motorcycle", 2.0, 0.6, 1.0, 0.2},
};

int Obsts_KindFromName(const char* name) {
  for (int k = 1; k < ObstKind_N; k++)
    if (name && strcmp(name, kinds[k].name) == 0) return k;
  return -1;
}

const char* Obsts_KindName(int kind) {
  return kind >= 1 && kind < ObstKind_N ? kinds[kind].name : NULL;
}

int Obsts_KindDims(int kind, double* l, double* w, double* h, double* zOff) {
  if (kind < 1 || kind >= ObstKind_N) return -1;
  if (l) *l = kinds[kind].l;
  if (w) *w = kinds[kind].w;
  if (h) *h = kinds[kind].h;
  if (zOff) *zOff = kinds[kind].z;
  return 0;
}

void Obsts_RotZYX(double rx, double ry, double rz, double m[3][3]) {
  double cx = cos(rx), sx = sin(rx), cy = cos(ry), sy = sin(ry), cz = cos(rz), sz = sin(rz);
  /* Rz(rz) * Ry(ry) * Rx(rx) */
  m[0][0] = cz * cy;
  m[0][1] = cz * sy * sx - sz * cx;
  m[0][2] = cz * sy * cx + sz * sx;
  m[1][0] = sz * cy;
  m[1][1] = sz * sy * sx + cz * cx;
  m[1][2] = sz * sy * cx - cz * sx;
  m[2][0] = -sy;
  m[2][1] = cy * sx;
  m[2][2] = cy * cx;
}

/* --- obstacle definitions ------------------------------------------------------- */

tObstcl* Obsts_ObstclNew(void) {
  tObstcl* o = calloc(1, sizeof *o);
  if (!o) return NULL;
  /* a neutral grey passenger car box until Kind or Dimension says otherwise */
  o->Basics.Kind = ObstKind_None;
  o->Basics.l = 4.0;
  o->Basics.w = 1.8;
  o->Basics.h = 1.5;
  o->Color[0] = o->Color[1] = o->Color[2] = 0.5;
  return o;
}

tObstcl* Obsts_ObstacleNew(void) { return Obsts_ObstclNew(); }

void Obsts_ObstclDelete(tObstcl* Obst) {
  if (!Obst) return;
  free(Obst->Man);
  free(Obst);
}

void Obsts_ObstacleDelete(tObstcl* Obst) { Obsts_ObstclDelete(Obst); }

tObsts* Obsts_New(void) { return calloc(1, sizeof(tObsts)); }

void Obsts_Delete(tObsts* Obsts) {
  if (!Obsts) return;
  for (int i = 0; i < Obsts->n; i++) free(Obsts->o[i].Man);
  free(Obsts->o);
  free(Obsts->st);
  free(Obsts);
}

static int finite3(double a, double b, double c) {
  return isfinite(a) && isfinite(b) && isfinite(c);
}

static int supValid(const tObstSupDef* d) {
  for (int i = 0; i < 5; i++)
    if (!isfinite(d->p[i])) return 0;
  switch (d->Kind) {
  case ObstSup_None: case ObstSup_Off: case ObstSup_Cont: return 1;
  case ObstSup_Sinus: case ObstSup_SinusFade: return d->p[1] > 0.0;
  case ObstSup_Triangle:
    return d->p[1] >= 0.0 && d->p[3] >= d->p[1] && d->p[4] >= d->p[3] && d->p[4] > 0.0;
  default: return 0;
  }
}

static int manValid(const tObstMan* m) {
  if (m->LimKind < ObstLim_None || m->LimKind > ObstLim_sAbs) return 0;
  if (m->LongKind < ObstLong_None || m->LongKind > ObstLong_sAbs) return 0;
  if (!finite3(m->Lim, m->Long, m->y)) return 0;
  if ((m->LimKind == ObstLim_t || m->LimKind == ObstLim_s) && m->Lim < 0.0) return 0;
  if (m->LongKind == ObstLong_v && m->Long < 0.0) return 0;
  return supValid(&m->SupLong) && supValid(&m->SupLat);
}

int Obsts_ObstclAdd(tObsts* Obsts, const tObstcl* Obst) {
  if (!Obsts || !Obst || Obsts->ended || Obst->nMan < 0 || (Obst->nMan > 0 && !Obst->Man))
    return -1;
  const double b[10] = {Obst->Basics.LongAccMax, Obst->Basics.LongDecMax, Obst->Basics.LatAccMax,
                        Obst->Basics.VelMax,     Obst->Basics.w,          Obst->Basics.h,
                        Obst->Basics.l,          Obst->Basics.zOff,       Obst->Basics.lOff, 0.0};
  for (int i = 0; i < 10; i++)
    if (!isfinite(b[i])) return -1;
  if (Obst->Basics.l < 0.0 || Obst->Basics.w < 0.0 || Obst->Basics.h < 0.0) return -1;
  if (!finite3(Obst->Init.sRoad, Obst->Init.yRoad, Obst->Init.v) || Obst->Init.v < 0.0 ||
      !finite3(Obst->Init.rx, Obst->Init.ry, Obst->Init.rz))
    return -1;
  for (int i = 0; i < Obst->nMan; i++)
    if (!manValid(&Obst->Man[i])) return -1;
  if (Obsts->n == Obsts->cap) {
    int cap = Obsts->cap ? 2 * Obsts->cap : 8;
    tObstcl* o = realloc(Obsts->o, (size_t)cap * sizeof *o);
    if (!o) return -1;
    Obsts->o = o;
    Obsts->cap = cap;
  }
  tObstcl* c = &Obsts->o[Obsts->n];
  *c = *Obst;
  c->Info[sizeof c->Info - 1] = '\0';
  c->Man = NULL;
  if (Obst->nMan > 0) {
    c->Man = malloc((size_t)Obst->nMan * sizeof *c->Man);
    if (!c->Man) return -1;
    memcpy(c->Man, Obst->Man, (size_t)Obst->nMan * sizeof *c->Man);
  }
  return Obsts->n++;
}

int Obsts_ObstclGetInfo(const tObsts* Obsts, int No, tObstcl* Obst) {
  if (!Obsts || !Obst || No < 0 || No >= Obsts->n) return -1;
  *Obst = Obsts->o[No];
  Obst->nMan = 0;
  Obst->Man = NULL;
  return 0;
}

int Obsts_N(const tObsts* Obsts) { return Obsts ? Obsts->n : 0; }

const tObstcl* Obsts_Get(const tObsts* Obsts, int No) {
  return Obsts && No >= 0 && No < Obsts->n ? &Obsts->o[No] : NULL;
}

/* --- superimposed offsets ------------------------------------------------------- */

/* f(u) and its first two derivatives with respect to the phase variable u */
static void supEval(const Sup* q, double u, double* f, double* f1, double* f2) {
  *f = *f1 = *f2 = 0.0;
  switch (q->kind) {
  case ObstSup_None:
    *f = q->hold;
    break;
  case ObstSup_Sinus: {
    double w = 2.0 * PI / q->p[1], ph = q->ph0 + w * u;
    *f = q->p[0] * sin(ph);
    *f1 = q->p[0] * w * cos(ph);
    *f2 = -q->p[0] * w * w * sin(ph);
    break;
  }
  case ObstSup_SinusFade: {
    /* amplitude a0 (1 - u/len), linear to 0 at the end of the step */
    if (u >= q->len) break;
    double w = 2.0 * PI / q->p[1], ph = q->ph0 + w * u;
    double da = isfinite(q->len) ? -q->a0 / q->len : 0.0, amp = q->a0 + da * u;
    *f = amp * sin(ph);
    *f1 = da * sin(ph) + amp * w * cos(ph);
    *f2 = 2.0 * da * w * cos(ph) - amp * w * w * sin(ph);
    break;
  }
  case ObstSup_Triangle: {
    /* 0 at 0, a1 at u1, a2 at u2, 0 at u3, periodic in u3 */
    const double* p = q->p;
    double x = fmod(u, p[4]);
    if (x < 0.0) x += p[4];
    if (x < p[1]) *f1 = p[0] / p[1], *f = *f1 * x;
    else if (x < p[3]) *f1 = (p[2] - p[0]) / (p[3] - p[1]), *f = p[0] + *f1 * (x - p[1]);
    else if (x < p[4]) *f1 = -p[2] / (p[4] - p[3]), *f = p[2] + *f1 * (x - p[3]);
    break;
  }
  default:
    break;
  }
}

/* value and time derivatives of an offset at the state st (u from t or nominal s) */
static void supAt(const Sup* q, const State* st, double acc, double* f, double* fd, double* fdd) {
  double u = q->bydist ? st->s - q->u0 : st->t - q->u0;
  double ud = q->bydist ? st->v : 1.0, udd = q->bydist ? acc : 0.0, f1, f2;
  supEval(q, u, f, &f1, &f2);
  *fd = f1 * ud;
  *fdd = f2 * ud * ud + f1 * udd;
}

/* the sinus phase and amplitude reached now (for sinus=0, and cont across steps) */
static void supPhase(const Sup* q, const State* st, double* amp, double* ph) {
  double u = q->bydist ? st->s - q->u0 : st->t - q->u0;
  *amp = 0.0;
  *ph = 0.0;
  if (q->kind == ObstSup_Sinus) {
    *amp = q->p[0];
    *ph = q->ph0 + 2.0 * PI / q->p[1] * u;
  } else if (q->kind == ObstSup_SinusFade && u < q->len) {
    *amp = q->a0 * (isfinite(q->len) ? 1.0 - u / q->len : 1.0);
    *ph = q->ph0 + 2.0 * PI / q->p[1] * u;
  }
}

static void supStart(Sup* q, const tObstSupDef* d, const State* st) {
  double f, fd, fdd, amp, ph;
  switch (d->Kind) {
  case ObstSup_Cont:
    return;
  case ObstSup_None:
    supAt(q, st, 0.0, &f, &fd, &fdd);
    memset(q, 0, sizeof *q);
    q->hold = f;
    return;
  case ObstSup_Off:
    memset(q, 0, sizeof *q);
    return;
  default:
    break;
  }
  supPhase(q, st, &amp, &ph);
  memset(q, 0, sizeof *q);
  q->kind = d->Kind;
  memcpy(q->p, d->p, sizeof q->p);
  q->bydist = st->bydist;
  q->u0 = st->bydist ? st->s : st->t;
  if (d->Kind == ObstSup_SinusFade) {
    q->a0 = amp;
    q->ph0 = ph;
    q->len = st->len;
  } else if (d->Kind == ObstSup_Triangle && d->p[4] == 0.0) {
    q->kind = ObstSup_None;
  }
}

/* --- longitudinal motion -------------------------------------------------------- */

static double yNom(const State* st, double* yd) {
  double u = st->bydist ? st->s - st->s0 : st->t - st->t0;
  *yd = 0.0;
  if (!(st->len > 0.0) || !isfinite(st->len) || u >= st->len) return st->y1;
  if (u <= 0.0) u = 0.0;
  *yd = (st->y1 - st->y0) / st->len * (st->bydist ? st->v : 1.0);
  return st->y0 + (st->y1 - st->y0) * u / st->len;
}

static double clampAcc(const tObstcl* o, double a) {
  if (o->Basics.LongAccMax > 0.0 && a > o->Basics.LongAccMax) a = o->Basics.LongAccMax;
  if (o->Basics.LongDecMax > 0.0 && a < -o->Basics.LongDecMax) a = -o->Basics.LongDecMax;
  return a;
}

static void stepStart(const tObstcl* o, State* st, int k) {
  double yd;
  double ynow = st->step >= 0 ? yNom(st, &yd) : o->Init.yRoad;
  st->step = k;
  st->t0 = st->t;
  st->s0 = st->s;
  st->y0 = st->y1 = ynow;
  st->a = 0.0;
  st->hasvt = 0;
  if (k >= o->nMan) {
    st->len = INFINITY;
    if (o->nMan > 0) st->active = 0;  /* the last maneuver ended: lifetime over */
    return;
  }
  const tObstMan* m = &o->Man[k];
  st->bydist = !(m->LimKind == ObstLim_t || m->LimKind == ObstLim_tAbs);
  switch (m->LimKind) {
  case ObstLim_t: st->len = m->Lim; break;
  case ObstLim_tAbs: st->len = fmax(m->Lim - st->t, 0.0); break;
  case ObstLim_s: st->len = m->Lim; break;
  case ObstLim_sAbs: st->len = fmax(m->Lim - st->s, 0.0); break;
  default: st->len = INFINITY; break;
  }
  if (m->hasY) st->y1 = m->y;
  double v0 = st->v, a = 0.0, len = st->len;
  int fin = isfinite(len) && len > 0.0;
  switch (m->LongKind) {
  case ObstLong_v:
    st->vt = m->Long;
    st->hasvt = 1;
    if (fin) a = st->bydist ? (m->Long * m->Long - v0 * v0) / (2.0 * len) : (m->Long - v0) / len;
    else if (len == 0.0) st->v = m->Long;  /* a step of no length: a jump */
    else a = m->Long > v0 ? (o->Basics.LongAccMax > 0.0 ? o->Basics.LongAccMax : 1.0)
                          : -(o->Basics.LongDecMax > 0.0 ? o->Basics.LongDecMax : 1.0);
    break;
  case ObstLong_a:
    a = m->Long;
    break;
  case ObstLong_s:
  case ObstLong_sAbs: {
    double dist = m->LongKind == ObstLong_s ? m->Long : m->Long - st->s;
    if (fin && !st->bydist) a = 2.0 * (dist - v0 * len) / (len * len);
    break;
  }
  default:
    break;
  }
  st->a = clampAcc(o, a);
  supStart(&st->sl, &m->SupLong, st);
  supStart(&st->sq, &m->SupLat, st);
}

/* the acceleration in effect: 0 at the end velocity, the speed limit and standstill */
static double effAcc(const tObstcl* o, const State* st, double* vlim) {
  double a = st->a;
  *vlim = a > 0.0 ? (o->Basics.VelMax > 0.0 ? o->Basics.VelMax : INFINITY) : 0.0;
  if (st->hasvt) *vlim = a > 0.0 ? fmin(*vlim, st->vt) : fmax(*vlim, st->vt);
  if ((a > 0.0 && st->v >= *vlim) || (a < 0.0 && st->v <= *vlim)) return 0.0;
  return a;
}

static void stateInit(const tObstcl* o, State* st) {
  memset(st, 0, sizeof *st);
  st->s = o->Init.sRoad;
  st->v = o->Init.v;
  st->active = 1;
  st->step = -1;
  stepStart(o, st, 0);
}

/* time to the end of the current step, from now */
static double stepEndDt(const tObstcl* o, const State* st, double a) {
  if (st->step >= o->nMan || !isfinite(st->len)) return INFINITY;
  if (!st->bydist) return fmax(st->t0 + st->len - st->t, 0.0);
  double rem = st->s0 + st->len - st->s;
  if (rem <= 0.0) return 0.0;
  double disc = st->v * st->v + 2.0 * a * rem;
  if (disc < 0.0) return INFINITY;
  double den = st->v + sqrt(disc);
  return den > 0.0 ? 2.0 * rem / den : INFINITY;
}

static int advance(const tObstcl* o, State* st, double T) {
  for (long ev = 0; ev < MAXEVENTS; ev++) {
    if (!st->active) {
      st->t = T;
      return 0;
    }
    double vlim, a = effAcc(o, st, &vlim);
    double dtT = T - st->t, dtE = stepEndDt(o, st, a), dtV = INFINITY;
    if (a != 0.0 && isfinite(vlim)) dtV = fmax((vlim - st->v) / a, 0.0);
    double dt = fmin(dtT, fmin(dtE, dtV));
    if (dt > 0.0) {
      st->s += st->v * dt + 0.5 * a * dt * dt;
      st->v += a * dt;
      if (st->v < 0.0) st->v = 0.0;
      st->t += dt;
    }
    if (dt == dtE) {
      if (st->bydist) st->s = st->s0 + st->len;   /* exactly at the limit */
      else st->t = st->t0 + st->len;
      stepStart(o, st, st->step + 1);
    } else if (dt == dtV) {
      st->v = vlim;
    } else {
      st->t = T;
      return 0;
    }
  }
  return -1;
}

/* --- management ------------------------------------------------------------------ */

int Obsts_EndOfInput(tObsts* Obsts, const cmRoad* road) {
  if (!Obsts || Obsts->ended) return -1;
  if (!road) return -2;
  if (Obsts->n > 0) {
    Obsts->st = calloc((size_t)Obsts->n, sizeof *Obsts->st);
    if (!Obsts->st) return -1;
  }
  for (int i = 0; i < Obsts->n; i++) stateInit(&Obsts->o[i], &Obsts->st[i]);
  Obsts->ended = 1;
  Obsts->road = road;
  return Obsts->n;
}

int Obsts_ObstVecNew(const tObsts* Obsts, tObstVec** ObstVec) {
  if (!Obsts || !ObstVec || !Obsts->ended) return -1;
  *ObstVec = calloc((size_t)(Obsts->n > 0 ? Obsts->n : 1), sizeof **ObstVec);
  return *ObstVec ? Obsts->n : -1;
}

void Obsts_ObstVecDelete(tObstVec* ObstVec) { free(ObstVec); }

int Obsts_Calc(tObsts* Obsts, const cmRoad* road, double T, double SsRoad) {
  (void)SsRoad;               /* every obstacle is visible (restrictions of B) */
  if (!Obsts || !Obsts->ended || !isfinite(T) || T < 0.0) return -1;
  if (road && road != Obsts->road) return -1;
  for (int i = 0; i < Obsts->n; i++) {
    State* st = &Obsts->st[i];
    if (T < st->t) stateInit(&Obsts->o[i], st);
    if (advance(&Obsts->o[i], st, T) != 0) return -1;
  }
  return 0;
}

static void matTVec(const double m[3][3], const double v[3], double r[3]) {
  for (int i = 0; i < 3; i++) r[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
}

static void cross(const double a[3], const double b[3], double r[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

static void obstAbs(const tObstcl* o, const State* st, const cmRoad* road, tObstVec* v) {
  double vlim, a = st->active ? effAcc(o, st, &vlim) : 0.0;
  double vel = st->active ? st->v : 0.0;
  State sv = *st;
  sv.v = vel;
  double ds, dsd, dsdd, dy, dyd, dydd, yd;
  supAt(&st->sl, &sv, a, &ds, &dsd, &dsdd);
  supAt(&st->sq, &sv, a, &dy, &dyd, &dydd);
  double y = yNom(&sv, &yd) + dy;
  double s = st->s + ds, sd = vel + dsd, sdd = a + dsdd, ydot = yd + dyd, ydd = dydd;
  double len = cm_roadLength(road);
  if (o->DriveEndless && len > 0.0 && s >= len) s = fmod(s, len);
  cmRoadPt rp;
  cm_roadPointAll(road, s, y, &rp);   /* one segment search for both */
  const double x = rp.x, yy = rp.y, z = rp.z, psi = rp.heading, k = rp.curv;
  const double zs = rp.dzds, zy = rp.dzdt, ks = rp.dkds;
  double c = cos(psi), sn = sin(psi), f = 1.0 - k * y;
  /* P = c(s) + y n(s): velocity and acceleration in the tangent / normal directions */
  double vt = sd * f, vn = ydot;
  double at = sdd * f - sd * (ks * sd * y + k * ydot) - ydot * k * sd;
  double an = sd * sd * k * f + ydd;
  v->isActive = (char)(st->active ? 1 : 0);
  v->sRoad = s;
  v->yRoad = y;
  v->LongVel = sd;
  v->LongAcc = sdd;
  v->t_0[0] = x;
  v->t_0[1] = yy;
  v->t_0[2] = z;
  v->v_0[0] = vt * c - vn * sn;
  v->v_0[1] = vt * sn + vn * c;
  v->v_0[2] = zs * sd + zy * ydot;
  v->a_0[0] = at * c - an * sn;
  v->a_0[1] = at * sn + an * c;
  v->a_0[2] = zs * sdd + zy * ydd;
  /* lower border parallel to the road surface (B.1), then the initial orientation */
  v->Rot[0] = o->Init.rx + atan(zy);
  v->Rot[1] = o->Init.ry - atan(zs);
  v->Rot[2] = o->Init.rz + psi;
  Obsts_RotZYX(v->Rot[0], v->Rot[1], v->Rot[2], v->Tr2Fr0);
}

int Obsts_GetObstsAbs(const tObsts* Obsts, tObstVec* ObstVec) {
  if (!Obsts || !ObstVec || !Obsts->ended) return -1;
  for (int i = 0; i < Obsts->n; i++)
    obstAbs(&Obsts->o[i], &Obsts->st[i], Obsts->road, &ObstVec[i]);
  return 0;
}

int Obsts_GetObstsRel(const tObsts* Obsts, tObstVec* ObstVec, const tObstSensIF* IF) {
  if (!Obsts || !ObstVec || !IF || !Obsts->ended) return -1;
  const double* w = IF->omega;
  for (int i = 0; i < Obsts->n; i++) {
    tObstVec* v = &ObstVec[i];
    double r[3], rd[3], rdd[3], wr[3], wrd[3], wwr[3], ar[3], x[3];
    for (int j = 0; j < 3; j++) {
      r[j] = v->t_0[j] - IF->t_0[j];
      rd[j] = v->v_0[j] - IF->v_0[j];
      rdd[j] = v->a_0[j] - IF->a_0[j];
    }
    /* derivatives seen from the rotating sensor frame:
     * dr_S = R^T (r' - w x r),  ddr_S = R^T (r'' - alpha x r - 2 w x r' + w x (w x r)) */
    cross(w, r, wr);
    cross(w, rd, wrd);
    cross(w, wr, wwr);
    cross(IF->alpha, r, ar);
    matTVec(IF->Tr2Fr0, r, v->dt_S);
    for (int j = 0; j < 3; j++) x[j] = rd[j] - wr[j];
    matTVec(IF->Tr2Fr0, x, v->dv_S);
    for (int j = 0; j < 3; j++) x[j] = rdd[j] - ar[j] - 2.0 * wrd[j] + wwr[j];
    matTVec(IF->Tr2Fr0, x, v->da_S);
  }
  return 0;
}

int Obsts_CalcObstsRel(const tObsts* Obsts, tObstVec* ObstVec, const tObstSensIF* IF) {
  return Obsts_GetObstsRel(Obsts, ObstVec, IF);
}

void Obsts_BoxCorners(const tObstcl* o, double c[8][3]) {
  for (int i = 0; i < 8; i++) {
    c[i][0] = (i & 1) ? o->Basics.l : 0.0;
    c[i][1] = (i & 2) ? 0.5 * o->Basics.w : -0.5 * o->Basics.w;
    c[i][2] = o->Basics.zOff + ((i & 4) ? o->Basics.h : 0.0);
  }
}
