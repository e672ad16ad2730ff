/* test_road.c - road centerline geometry, projection, surface and the IPGRoad 4.5
 * reader. Expected numbers come from hand formulas (straights, arcs) or from a
 * Simpson integration of the clothoid heading written here, independent of the
 * series the road code uses. The corpus is ../shared/corpus/carmaker
 * (CMSIM_CORPUS overrides). */
#include <stdlib.h>
#include <string.h>

#include "lib_corpus.h"
#include "lib_road.h"
#include "road/road.h"
#include "road45.h"
#include "test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static double rnd(unsigned* s) {
  *s = *s * 1103515245u + 12345u;
  return (double)((*s >> 8) & 0xFFFFu) / 65536.0;
}

/* a winding road that never comes back near itself: straights, arcs, clothoids */
static cmRoad* mixedRoad(void) {
  const cmRoadSeg seg[] = {
      lr_straight(50.0),  lr_clothoid(30.0, 0.0, 1.0 / 30), lr_arc(30.0, 60 * DEG),
      lr_clothoid(40.0, 1.0 / 30, -1.0 / 25),             lr_arc(25.0, -45 * DEG),
      lr_clothoid(30.0, -1.0 / 25, 0.0),                   lr_straight(20.0)};
  return lr_build(seg, (int)(sizeof seg / sizeof seg[0]), 3.0, -2.0, 0.5, 0.4);
}

static void straight_hand(void) {
  const double h = 30 * DEG, L = 100.0;
  cmRoadSeg seg = lr_straight(L);
  cmRoad* r = lr_build(&seg, 1, 10.0, 5.0, 2.0, h);
  ENSURE(r);
  ENSURE_NEAR(cm_roadLength(r), L, 0.0);
  double x, y, z, hd, k, s, t;
  cm_roadPoint(r, 40.0, 3.0, &x, &y, &z, &hd, &k);
  /* 40 m along (cos 30, sin 30), 3 m along the left normal (-sin 30, cos 30) */
  ENSURE_NEAR(x, 10.0 + 40.0 * sqrt(3.0) / 2 - 3.0 * 0.5, 1e-12);
  ENSURE_NEAR(y, 5.0 + 40.0 * 0.5 + 3.0 * sqrt(3.0) / 2, 1e-12);
  ENSURE_NEAR(z, 2.0, 0.0);
  ENSURE_NEAR(hd, h, 0.0);
  ENSURE_NEAR(k, 0.0, 0.0);
  ENSURE(cm_roadToST(r, x, y, &s, &t, NULL) == 0);
  ENSURE_NEAR(s, 40.0, 1e-12);
  ENSURE_NEAR(t, 3.0, 1e-12);
  cm_roadFree(r);
}

static void arc_quarter(void) {
  const double R = 20.0;
  double x, y, hd, k, s, t;
  cmRoadSeg seg = lr_arc(R, 90 * DEG);
  cmRoad* r = lr_build(&seg, 1, 0, 0, 0, 0);
  ENSURE(r);
  ENSURE_NEAR(cm_roadLength(r), R * PI / 2, 1e-12);
  cm_roadPoint(r, R * PI / 2, 0.0, &x, &y, NULL, &hd, &k);
  ENSURE_NEAR(x, R, 1e-12);
  ENSURE_NEAR(y, R, 1e-12);
  ENSURE_NEAR(hd, PI / 2, 1e-15);
  ENSURE_NEAR(k, 1.0 / R, 1e-15);
  /* half way: R (sin 45, 1 - cos 45); 2 m to the left is towards the center (0, R) */
  cm_roadPoint(r, R * PI / 4, 2.0, &x, &y, NULL, NULL, NULL);
  ENSURE_NEAR(x, (R - 2.0) * sqrt(0.5), 1e-12);
  ENSURE_NEAR(y, R - (R - 2.0) * sqrt(0.5), 1e-12);
  cm_roadToST(r, x, y, &s, &t, NULL);
  ENSURE_NEAR(s, R * PI / 4, 1e-12);
  ENSURE_NEAR(t, 2.0, 1e-12);
  cm_roadFree(r);

  seg = lr_arc(R, -90 * DEG);
  r = lr_build(&seg, 1, 0, 0, 0, 0);
  ENSURE(r);
  cm_roadPoint(r, R * PI / 2, 0.0, &x, &y, NULL, &hd, &k);
  ENSURE_NEAR(x, R, 1e-12);
  ENSURE_NEAR(y, -R, 1e-12);
  ENSURE_NEAR(hd, -PI / 2, 1e-15);
  ENSURE_NEAR(k, -1.0 / R, 1e-15);
  cm_roadFree(r);
}

/* endpoint of a clothoid by composite Simpson on cos / sin of the heading */
static void simpson(double x0, double y0, double h0, double k0, double k1, double len, double u,
                    double* x, double* y) {
  const int n = 200000;
  double dk = (k1 - k0) / len, hstep = u / n, sx = 0, sy = 0;
  for (int i = 0; i <= n; i++) {
    double v = i * hstep, w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    double h = h0 + k0 * v + 0.5 * dk * v * v;
    sx += w * cos(h);
    sy += w * sin(h);
  }
  *x = x0 + sx * hstep / 3.0;
  *y = y0 + sy * hstep / 3.0;
}

static void clothoid_simpson(void) {
  static const double cases[][3] = {
      {60.0, 0.01, 0.1}, {80.0, -0.05, 0.08}, {200.0, 0.0, 0.02}, {25.0, 0.4, 0.0}};
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    double len = cases[c][0], k0 = cases[c][1], k1 = cases[c][2];
    cmRoadSeg seg = lr_clothoid(len, k0, k1);
    cmRoad* r = lr_build(&seg, 1, 1.0, 2.0, 0.0, 0.3);
    ENSURE(r);
    for (int q = 1; q <= 3; q++) {
      double u = len * q / 3.0, x, y, hx, hy, hd, k;
      simpson(1.0, 2.0, 0.3, k0, k1, len, u, &hx, &hy);
      cm_roadPoint(r, u, 0.0, &x, &y, NULL, &hd, &k);
      ENSURE_NEAR(x, hx, 1e-9);
      ENSURE_NEAR(y, hy, 1e-9);
      ENSURE_NEAR(hd, 0.3 + k0 * u + 0.5 * (k1 - k0) / len * u * u, 1e-12);
      ENSURE_NEAR(k, k0 + (k1 - k0) * u / len, 1e-15);
    }
    cm_roadFree(r);
  }
}

static void joints(void) {
  /* 20 segments of every kind, incl. a full circle and a tight arc */
  cmRoadSeg seg[20];
  for (int i = 0; i < 20; i++) {
    switch (i % 5) {
    case 0: seg[i] = lr_straight(10.0 + i); break;
    case 1: seg[i] = lr_clothoid(20.0, 0.0, 0.05); break;
    case 2: seg[i] = lr_arc(20.0, (i % 2 ? -1 : 1) * 120 * DEG); break;
    case 3: seg[i] = lr_clothoid(15.0, 0.05, -0.2); break;
    default: seg[i] = lr_arc(5.0, i == 9 ? 2 * PI : -PI / 3); break;
    }
  }
  cmRoad* r = lr_build(seg, 20, -4.0, 7.0, 0.0, -1.0);
  ENSURE(r);
  ENSURE(cm_roadNSeg(r) == 20);
  for (int i = 0; i + 1 < 20; i++) {
    double len = cm_roadSegS0(r, i + 1) - cm_roadSegS0(r, i);
    double xe, ye, he, ke, xs, ys, hs, ks;
    cm_roadSegEval(r, i, len, &xe, &ye, &he, &ke);
    cm_roadSegEval(r, i + 1, 0.0, &xs, &ys, &hs, &ks);
    ENSURE_NEAR(xe, xs, 1e-9);
    ENSURE_NEAR(ye, ys, 1e-9);
    ENSURE_NEAR(he, hs, 1e-12);
    /* cm_roadPoint a hair either side of the joint */
    double s = cm_roadSegS0(r, i + 1), xa, ya, xb, yb;
    cm_roadPoint(r, s - 1e-9, 1.0, &xa, &ya, NULL, NULL, NULL);
    cm_roadPoint(r, s + 1e-9, 1.0, &xb, &yb, NULL, NULL, NULL);
    ENSURE(hypot(xa - xb, ya - yb) < 1e-8);
  }
  cm_roadFree(r);
}

/* s, t -> point -> s, t -> point on random points of a road */
static int roundTrip(const cmRoad* r, unsigned seed, double tmax, int npts) {
  double L = cm_roadLength(r);
  for (int i = 0; i < npts; i++) {
    double s = rnd(&seed) * L, t = (2 * rnd(&seed) - 1) * tmax;
    if (!lr_roundTrip(r, s, t)) return 0;
  }
  return 1;
}

static void roundtrip_random(void) {
  cmRoad* r = mixedRoad();
  ENSURE(r);
  ENSURE(roundTrip(r, 7u, 3.0, 20000));
  cm_roadFree(r);
  /* a sharp clothoid through zero curvature, and a long spiral with many nodes */
  cmRoadSeg c1 = lr_clothoid(40.0, -0.1, 0.15), c2 = lr_clothoid(1000.0, 0.0, 0.01);
  r = lr_build(&c1, 1, 0, 0, 0, 2.0);
  ENSURE(r);
  ENSURE(roundTrip(r, 5u, 3.0, 5000));
  cm_roadFree(r);
  r = lr_build(&c2, 1, 0, 0, 0, 0);
  ENSURE(r);
  ENSURE(roundTrip(r, 9u, 3.0, 5000));
  cm_roadFree(r);
}

static void tight_arc(void) {
  double x, y, s, t;
  const cmRoadSeg seg[] = {lr_arc(5.0, 270 * DEG), lr_straight(10.0), lr_arc(5.0, -200 * DEG)};
  cmRoad* r = lr_build(seg, 3, 0, 0, 0, 0);
  ENSURE(r);
  /* center (0, 5): 90 deg round the circle, 3 m from the center, is (3, 5) */
  cm_roadToST(r, 3.0, 5.0, &s, &t, NULL);
  ENSURE_NEAR(s, 5.0 * PI / 2, 1e-12);
  ENSURE_NEAR(t, 2.0, 1e-12);
  cm_roadPoint(r, 5.0 * PI, -2.0, &x, &y, NULL, NULL, NULL);   /* half way, 7 m from center */
  ENSURE_NEAR(x, 0.0, 1e-12);
  ENSURE_NEAR(y, 12.0, 1e-12);
  ENSURE(roundTrip(r, 11u, 2.0, 5000));
  cm_roadFree(r);
}

static void beyond_ends(void) {
  const double R = 20.0, L = 10.0 + R * PI / 2;
  const cmRoadSeg seg[] = {lr_straight(10.0), lr_arc(R, 90 * DEG)};
  cmRoad* r = lr_build(seg, 2, 0, 0, 0, 0);
  ENSURE(r);
  double s, t, x, y, hd, k;
  /* before the start: the start tangent extended backwards */
  cm_roadToST(r, -5.0, 2.0, &s, &t, NULL);
  ENSURE_NEAR(s, -5.0, 1e-12);
  ENSURE_NEAR(t, 2.0, 1e-12);
  cm_roadPoint(r, -5.0, 2.0, &x, &y, NULL, &hd, &k);
  ENSURE_NEAR(x, -5.0, 1e-12);
  ENSURE_NEAR(y, 2.0, 1e-12);
  ENSURE_NEAR(k, 0.0, 0.0);
  /* the end is (30, 20) heading +y: 7 m further and 1 m left (towards -x) */
  ENSURE(cm_roadToST(r, 29.0, 27.0, &s, &t, NULL) == 1);
  ENSURE_NEAR(s, L + 7.0, 1e-12);
  ENSURE_NEAR(t, 1.0, 1e-12);
  cm_roadPoint(r, L + 7.0, 1.0, &x, &y, NULL, &hd, &k);
  ENSURE_NEAR(x, 29.0, 1e-12);
  ENSURE_NEAR(y, 27.0, 1e-12);
  ENSURE_NEAR(hd, PI / 2, 1e-15);
  ENSURE_NEAR(k, 0.0, 0.0);
  double mu, z, n[3];
  ENSURE(cm_roadSurface(r, 29.0, 27.0, &z, n, &mu, NULL) == CMR_GROUND);
  ENSURE_NEAR(mu, CMR_GROUND_MU, 0.0);
  ENSURE(cm_roadSurface(r, -5.0, 0.0, &z, n, &mu, NULL) == CMR_GROUND);
  ENSURE(cm_roadSurface(r, 5.0, 0.0, &z, n, &mu, NULL) == CMR_LANE);
  cm_roadFree(r);
}

static void surface_zones(void) {
  cmRoadSeg seg[2] = {lr_straight(50.0), lr_arc(30.0, 45 * DEG)};
  for (int i = 0; i < 2; i++) {
    seg[i].wl = 1.5;
    seg[i].wr = 2.0;
    seg[i].ml = 0.5;
    seg[i].mr = 1.0;
    seg[i].mul = 0.8;
    seg[i].mur = 0.7;
  }
  cmRoadOrigin o = {0, 0, 1.25, 0};
  cmRoad* r = NULL;
  ENSURE(cm_roadBuild(seg, 2, &o, 0.6, &r, NULL, 0) == 0);
  static const struct { double s, t; int zone; double mu; } pt[] = {
      {10, 1.0, CMR_LANE, 0.8},   {10, -1.9, CMR_LANE, 0.7},  {10, 1.8, CMR_MARGIN, 0.8},
      {10, -2.9, CMR_MARGIN, 0.7}, {10, 2.1, CMR_GROUND, 0.6}, {10, -3.1, CMR_GROUND, 0.6},
      {60, 1.4, CMR_LANE, 0.8},   {60, -2.5, CMR_MARGIN, 0.7}, {60, 9.0, CMR_GROUND, 0.6}};
  for (size_t i = 0; i < sizeof pt / sizeof pt[0]; i++) {
    double x, y, z, mu, n[3];
    cm_roadPoint(r, pt[i].s, pt[i].t, &x, &y, NULL, NULL, NULL);
    ENSURE(cm_roadSurface(r, x, y, &z, n, &mu, NULL) == pt[i].zone);
    ENSURE_NEAR(mu, pt[i].mu, 0.0);
    ENSURE_NEAR(z, 1.25, 0.0);
    ENSURE_NEAR(n[2], 1.0, 0.0);
  }
  cm_roadFree(r);
}

static void slope_camber(void) {
  cmRoadSeg seg[2] = {lr_straight(100.0), lr_straight(50.0)};
  seg[0].slope0 = 0.0;
  seg[0].slope1 = 0.1;       /* z = 0.1 u^2 / 200: 1.25 at 50, 5 at the end */
  seg[0].camber0 = seg[0].camber1 = 0.02;
  seg[1].slope0 = seg[1].slope1 = 0.1;
  cmRoad* r = lr_build(seg, 2, 0, 0, 1.0, 0);
  ENSURE(r);
  double z, n[3], mu;
  cm_roadPoint(r, 50.0, 0.0, NULL, NULL, &z, NULL, NULL);
  ENSURE_NEAR(z, 1.0 + 1.25, 1e-12);
  cm_roadPoint(r, 110.0, 0.0, NULL, NULL, &z, NULL, NULL);
  ENSURE_NEAR(z, 1.0 + 5.0 + 1.0, 1e-12);
  /* at s = 50, t = 1: dz/ds = 0.05, dz/dt = 0.02, heading 0 */
  ENSURE(cm_roadSurface(r, 50.0, 1.0, &z, n, &mu, NULL) == CMR_LANE);
  ENSURE_NEAR(z, 1.0 + 1.25 + 0.02, 1e-12);
  double nn = sqrt(1 + 0.05 * 0.05 + 0.02 * 0.02);
  ENSURE_NEAR(n[0], -0.05 / nn, 1e-12);
  ENSURE_NEAR(n[1], -0.02 / nn, 1e-12);
  ENSURE_NEAR(n[2], 1.0 / nn, 1e-12);
  /* beyond the left edge (2.25 m) the ground keeps the edge height, flat across */
  ENSURE(cm_roadSurface(r, 50.0, 5.0, &z, n, &mu, NULL) == CMR_GROUND);
  ENSURE_NEAR(z, 1.0 + 1.25 + 0.02 * 2.25, 1e-12);
  ENSURE_NEAR(n[1], 0.0, 0.0);
  cm_roadFree(r);
}

static void hint_same(void) {
  cmRoad* r = mixedRoad();
  ENSURE(r);
  double L = cm_roadLength(r);
  unsigned seed = 3u;
  int hint = -1;
  /* a wheel moving along, swerving across lane and margin, then random jumps */
  for (int i = 0; i < 30000; i++) {
    double s, t;
    if (i < 20000) {
      s = -5.0 + (L + 10.0) * i / 20000.0;
      t = 2.2 * sin(i * 0.003);
    } else {
      s = rnd(&seed) * (L + 20.0) - 10.0;
      t = (2 * rnd(&seed) - 1) * 8.0;
    }
    double x, y, s1, t1, s2, t2;
    cm_roadPoint(r, s, t, &x, &y, NULL, NULL, NULL);
    cm_roadToST(r, x, y, &s1, &t1, &hint);
    cm_roadToST(r, x, y, &s2, &t2, NULL);
    ENSURE_NEAR(s1, s2, 1e-9);
    ENSURE_NEAR(t1, t2, 1e-9);
    double z1, z2, m1, m2, n1[3], n2[3];
    int h2 = hint;
    int zone1 = cm_roadSurface(r, x, y, &z1, n1, &m1, &h2);
    ENSURE(zone1 == cm_roadSurface(r, x, y, &z2, n2, &m2, NULL));
    ENSURE_NEAR(m1, m2, 0.0);
    ENSURE_NEAR(z1, z2, 1e-12);
  }
  /* a nonsense hint is ignored */
  double s1, t1;
  hint = 99;
  cm_roadToST(r, 3.0, -2.0, &s1, &t1, &hint);
  ENSURE_NEAR(s1, 0.0, 1e-12);
  ENSURE(hint == 0);
  cm_roadFree(r);
}

/* the hinted query (road.c's fast path for straights: toST, surfaceFlat) gives the same
 * bits as the general one (no hint: a full search): flat and sloped straights, headings in
 * all four quadrants (the signs of cos and sin decide the sign of a zero in the normal),
 * an origin height of -0, points in the lane, the margin, the ground band and beyond */
static int sameBits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static void hint_bitwise(void) {
  static const double head[] = {0.0, 1.0, PI / 2, 2.5, PI, -2.0, -PI / 2, -0.3};
  static const double z0[] = {0.0, -0.0, 1.5};
  int nfast = 0;
  for (size_t ih = 0; ih < sizeof head / sizeof head[0]; ih++) {
    for (size_t iz = 0; iz < sizeof z0 / sizeof z0[0]; iz++) {
      for (int sloped = 0; sloped < 2; sloped++) {
        cmRoadSeg seg[2] = {lr_straight(40.0), lr_straight(30.0)};
        seg[1].slope0 = sloped ? 0.05 : 0.0;
        seg[1].slope1 = sloped ? -0.02 : 0.0;
        seg[1].camber0 = sloped ? 0.03 : 0.0;
        if (sloped) seg[0].camber1 = -0.01;
        cmRoad* r = lr_build(seg, 2, 3.0, -1.0, z0[iz], head[ih]);
        ENSURE(r);
        for (int k = 0; k < 200; k++) {
          double s = 0.5 + 0.345 * k, t = -4.2 + 0.0437 * k * (k % 7);
          if (fabs(s - 40.0) < 0.2) continue;  /* near the joint either segment may win */
          double x, y;
          cm_roadPoint(r, s, t, &x, &y, NULL, NULL, NULL);
          int hint = s < 40.0 ? 0 : 1, h0 = hint;
          double s1, t1, s2, t2;
          int i1 = cm_roadToST(r, x, y, &s1, &t1, &hint);
          ENSURE(i1 == cm_roadToST(r, x, y, &s2, &t2, NULL));
          ENSURE(sameBits(s1, s2) && sameBits(t1, t2));
          double z1, z2, m1, m2, n1[3], n2[3];
          hint = h0;
          int zone = cm_roadSurface(r, x, y, &z1, n1, &m1, &hint);
          ENSURE(zone == cm_roadSurface(r, x, y, &z2, n2, &m2, NULL));
          ENSURE(hint == i1);
          ENSURE(sameBits(z1, z2) && sameBits(m1, m2));
          ENSURE(sameBits(n1[0], n2[0]) && sameBits(n1[1], n2[1]) && sameBits(n1[2], n2[2]));
          if (fabs(t) < 2.25 + 1.0 && !sloped) nfast++;
        }
        cm_roadFree(r);
      }
    }
  }
  ENSURE(nfast > 1000);  /* the flat segments' points inside the band took the fast path */
}

/* cm_roadPointAll: the bits of cm_roadPoint + cm_roadPointGrad, on every kind of segment,
 * sloped and cambered, and beyond both ends */
static void point_all(void) {
  const cmRoadSeg seg0[] = {
      lr_straight(50.0),  lr_clothoid(30.0, 0.0, 1.0 / 30), lr_arc(30.0, 60 * DEG),
      lr_clothoid(40.0, 1.0 / 30, -1.0 / 25),             lr_arc(25.0, -45 * DEG),
      lr_clothoid(30.0, -1.0 / 25, 0.0),                   lr_straight(20.0)};
  cmRoadSeg seg[sizeof seg0 / sizeof seg0[0]];
  const int n = (int)(sizeof seg / sizeof seg[0]);
  for (int i = 0; i < n; i++) {
    seg[i] = seg0[i];
    seg[i].slope0 = 0.01 * (i % 3);
    seg[i].slope1 = 0.01 * ((i + 1) % 3);
    seg[i].camber0 = seg[i].camber1 = i % 2 ? 0.02 : -0.01;
  }
  cmRoad* r = lr_build(seg, n, 3.0, -2.0, 0.5, 0.4);
  ENSURE(r);
  double L = cm_roadLength(r);
  for (int k = 0; k <= 400; k++) {
    double s = -10.0 + (L + 20.0) * k / 400.0, t = -4.0 + 0.02 * (k % 400);
    double x, y, z, h, c, a, b, d;
    cmRoadPt p;
    cm_roadPoint(r, s, t, &x, &y, &z, &h, &c);
    cm_roadPointGrad(r, s, t, &a, &b, &d);
    cm_roadPointAll(r, s, t, &p);
    ENSURE(sameBits(p.x, x) && sameBits(p.y, y) && sameBits(p.z, z));
    ENSURE(sameBits(p.heading, h) && sameBits(p.curv, c));
    ENSURE(sameBits(p.dzds, a) && sameBits(p.dzdt, b) && sameBits(p.dkds, d));
  }
  cm_roadFree(r);
}

static void build_errors(void) {
  cmRoad* r = (cmRoad*)&r;
  char msg[128];
  cmRoadSeg seg[2] = {lr_straight(10.0), lr_arc(0.0, 1.0)};
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1 && r == NULL);
  ENSURE(strstr(msg, "segment 2") && strstr(msg, "radius"));
  seg[1] = lr_arc(10.0, 0.0);
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1);
  seg[1] = lr_straight(-1.0);
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1);
  ENSURE(strstr(msg, "length"));
  seg[1] = lr_straight(1.0);
  seg[1].wl = -1.0;
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1);
  seg[1] = lr_clothoid(1e9, 0.0, 1.0);
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1);
  ENSURE(cm_roadBuild(seg, 0, NULL, -1, &r, msg, sizeof msg) == -1);
}

/* --- IPGRoad 4.5 ------------------------------------------------------------------- */

/* FS_Competition_SkidPad (bjornwilliam/TV_2016_Matlab, CM 5.0) */
static const char* const SKIDPAD[] = {
    "FileIdent IPGRoad 4.5", "Origin    0 0 0 0", "Default 1.5 1.5 1.5 2.0 1 1 - 0 0 - 0 0",
    "Straight  15 - - - -  0 0 0", "TurnRight  9.125 360 - - - -  0 0 0",
    "TurnRight  9.125 360 - - - -  0 0 0", "+Marker TriggerPoint 0 0 1 0",
    "TurnLeft  9.125 360 - - - -  0 0 0", "+Marker TriggerPoint 0 0 3 1",
    "TurnLeft  9.125 360 - - - -  0 0 0", "+Marker TriggerPoint 0 0 1 2",
    "Straight  25 - - - -  0 0 0", "+Marker TriggerPoint 0 0 3 3"};

static void r45_skidpad(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiRoad45 rd;
  ENSURE(cmi_road45Read(SKIDPAD, 13, "T", 10, &rd, &dg) == 0);
  ENSURE(dg.nerr == 0 && dg.nwarn == 4 && rd.nskipped == 4);
  ENSURE(strstr(cmi_diagText(&dg), "T:16: Road.Definition: warning: '+Marker' "));
  ENSURE(rd.nseg == 6);
  ENSURE(rd.seg[1].kind == CMR_ARC && rd.seg[1].angle < 0 && rd.seg[3].angle > 0);
  ENSURE_NEAR(rd.seg[1].angle, -2 * PI, 1e-15);
  ENSURE_NEAR(rd.seg[0].wl, 1.5, 0);
  ENSURE_NEAR(rd.seg[0].mr, 2.0, 0);
  ENSURE_NEAR(rd.seg[5].mul, 1.0, 0);
  ENSURE(rd.line[0] == 13 && rd.line[5] == 21);
  cmRoad* r;
  ENSURE(cmi_road45Build(&rd, -1, "T", 9, &r, &dg) == 0);
  ENSURE_NEAR(cm_roadLength(r), 40.0 + 4 * 2 * PI * 9.125, 1e-9);
  /* two right circles, two left circles: back on the x axis, 40 m on */
  double x, y, hd;
  cm_roadPoint(r, cm_roadLength(r), 0.0, &x, &y, NULL, &hd, NULL);
  ENSURE_NEAR(x, 40.0, 1e-9);
  ENSURE_NEAR(y, 0.0, 1e-9);
  ENSURE_NEAR(hd, 0.0, 1e-12);
  /* the right circle's far point: center (15, -9.125) */
  cm_roadPoint(r, 15.0 + PI * 9.125, 0.0, &x, &y, NULL, NULL, NULL);
  ENSURE_NEAR(x, 15.0, 1e-9);
  ENSURE_NEAR(y, -18.25, 1e-9);
  /* on the overlapping circles the hint keeps the wheel on its own lap */
  int hint = 2;
  double s, t;
  cm_roadToST(r, x, y - 0.5, &s, &t, &hint);
  ENSURE(hint == 2);
  ENSURE_NEAR(s, 15.0 + 3 * PI * 9.125, 1e-9);
  ENSURE_NEAR(t, 0.5, 1e-9);   /* outside a right turn is left */
  cm_roadFree(r);
  cmi_road45Free(&rd);
  cmi_diagFree(&dg);
}

static void r45_fields(void) {
  static const char* const L[] = {
      "Origin    1.5 -2 0.25 90", "Default 2.5 2.5 2.5 1.0 1 1 0.0 0.0 0.0 0.0 0.0 0.0",
      "Straight  400 3.0 3.0 - -  0.0 0.0 0.0  - -  - - -  - - - {-}", "",
      "# a comment", "TurnLeft 50 45 - 1 - - 0 0 0"};
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiRoad45 rd;
  ENSURE(cmi_road45Read(L, 6, "T", 1, &rd, &dg) == 0);
  ENSURE(dg.nerr == 0 && dg.nwarn == 0);
  ENSURE(rd.nseg == 2);
  ENSURE_NEAR(rd.origin.x, 1.5, 0);
  ENSURE_NEAR(rd.origin.y, -2.0, 0);
  ENSURE_NEAR(rd.origin.z, 0.25, 0);
  ENSURE_NEAR(rd.origin.heading, PI / 2, 1e-15);
  ENSURE_NEAR(rd.seg[0].length, 400, 0);
  ENSURE_NEAR(rd.seg[0].wl, 3.0, 0);
  ENSURE_NEAR(rd.seg[0].wr, 3.0, 0);
  ENSURE_NEAR(rd.seg[0].ml, 2.5, 0);
  ENSURE_NEAR(rd.seg[0].mr, 1.0, 0);
  ENSURE_NEAR(rd.seg[1].radius, 50, 0);
  ENSURE_NEAR(rd.seg[1].angle, PI / 4, 1e-15);
  ENSURE_NEAR(rd.seg[1].wl, 2.5, 0);
  ENSURE_NEAR(rd.seg[1].wr, 1.0, 0);
  cmi_road45Free(&rd);
  /* a non-zero value in a field of unknown meaning is noted, not an error; the two
   * fields before it are slope and camber; known but unsupported elements are noted */
  static const char* const U[] = {"Straight 10 - - - - 0.02 -0.03 0.5", "DigRoad x.road",
                                  "+Marker TriggerPoint 0 0 1 0",
                                  "TurnLeft 20 30 - - - - 0.01 0.04"};
  cmi_diagClear(&dg);
  ENSURE(cmi_road45Read(U, 4, "T", 5, &rd, &dg) == 0);
  ENSURE(dg.nerr == 0 && dg.nwarn == 3);
  ENSURE_STR(rd.digroad, "x.road");
  ENSURE(strstr(cmi_diagText(&dg), "T:5: Road.Definition: warning: Straight: field 8 (0.5)"));
  ENSURE(strstr(cmi_diagText(&dg), "T:7: Road.Definition: warning: '+Marker'"));
  ENSURE(rd.nseg == 2);
  ENSURE(rd.seg[0].slope0 == 0.02 && rd.seg[0].slope1 == 0.02);
  ENSURE(rd.seg[0].camber0 == -0.03 && rd.seg[0].camber1 == -0.03);
  ENSURE(rd.seg[1].slope0 == 0.01 && rd.seg[1].camber1 == 0.04);
  cmi_road45Free(&rd);
  cmi_diagFree(&dg);
}

static void r45_errors(void) {
  static const struct { const char* line; const char* msg; } bad[] = {
      {"Straight abc", "T:4: Road.Definition: length: expected a number, got 'abc'"},
      {"Straight -5", "T:4: Road.Definition: Straight: length must be a number > 0"},
      {"Straight", "T:4: Road.Definition: Straight: missing length"},
      {"Straight 10 -1", "T:4: Road.Definition: lane width left must be >= 0"},
      {"TurnLeft 10", "T:4: Road.Definition: TurnLeft: missing angle"},
      {"TurnRight 0 90", "T:4: Road.Definition: TurnRight: radius must be"},
      {"TurnRight 10 -", "T:4: Road.Definition: TurnRight: angle must be"},
      {"Origin 1 2", "T:4: Road.Definition: Origin: expected x y z heading"},
      {"Origin 1 2 x 0", "T:4: Road.Definition: origin z: expected a number"},
      {"Default 1 1 1 1 1 1 - 0 zz", "T:4: Road.Definition: field: expected a number"},
      {"Default", "T:4: Road.Definition: Default: no values"},
      {"Bump 1 2 3", "T:4: Road.Definition: 'Bump' is not a known IPGRoad 4.5 element"},
      {"+Bump 1 2 3", "T:4: Road.Definition: '+Bump' is not a known IPGRoad 4.5 element"},
      {"Straight 0", "T:4: Road.Definition: Straight: length must be a number > 0, got '0'"},
      {"TurnLeft -5 90", "T:4: Road.Definition: TurnLeft: radius must be a number > 0, got '-5'"},
      {"Straight 10 - - - - x", "T:4: Road.Definition: slope: expected a number"},
      {"+Beam 10 0 0 0.1 1 0.5 0.5", "T:4: Road.Definition: Beam: expected 9 values"},
      {"+Cylinder 10 0 0.1 0.5 0.6 1", "T:4: Road.Definition: Cylinder: top radius RadiusH"},
      {"+Wave 10 0 0 0.1 1 2.5 1 1", "T:4: Road.Definition: Wave: nPeriods must be a whole"},
      {"+Cone 10 0 0 0.1 1 1 0.5 0.5 -", "T:4: Road.Definition: Cone: fric: a number is"},
      {"+Beam 10 0 0 -0.1 1 0.5 0.5 0.5 1", "T:4: Road.Definition: Beam: height must be > 0"}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    const char* lines[] = {"FileIdent IPGRoad 4.5", bad[i].line};
    cmiDiag dg;
    cmi_diagInit(&dg);
    cmiRoad45 rd;
    ENSURE(cmi_road45Read(lines, 2, "T", 3, &rd, &dg) == -1);
    if (!strstr(cmi_diagText(&dg), bad[i].msg)) fprintf(stderr, "  got: %s", cmi_diagText(&dg));
    ENSURE(strstr(cmi_diagText(&dg), bad[i].msg));
    cmi_road45Free(&rd);
    cmi_diagFree(&dg);
  }
}

/* every Road.Definition block of the corpus reads without error and builds a road, or
 * (no segments) warns */
typedef struct Walk {
  int nfile, nseg, nfail, nroad, nflat;
} Walk;

static void checkFile(Walk* w, const char* path) {
  size_t n;
  char* text = lc_readText(path, "\nRoad.Definition:", &n);
  if (!text) return;
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  cmiRoad45 rd;
  w->nfile++;
  if (cmi_readMem(path, text, n, &dg, &f) != 0 || cmi_road45Get(f, &rd, &dg) != 1 || dg.nerr) {
    fprintf(stderr, "  %s:\n%s", path, cmi_diagText(&dg));
    w->nfail++;
  } else {
    w->nseg += rd.nseg;
    cmRoad* r = NULL;
    int nw = dg.nwarn;
    if (cmi_road45Build(&rd, -1, path, 0, &r, &dg) != 0) {
      fprintf(stderr, "  %s:\n%s", path, cmi_diagText(&dg));
      w->nfail++;
    } else if (r) {
      w->nroad++;
    } else if (dg.nwarn == nw + 1) {
      w->nflat++;                 /* no segments: warned, flat ground */
    } else {
      w->nfail++;                 /* no road and no message */
    }
    cm_roadFree(r);
  }
  if (f) {
    cmi_road45Free(&rd);
    cmi_free(f);
  }
  cmi_diagFree(&dg);
  free(text);
}

static void onFile(void* ctx, const char* path, const char* name) {
  (void)name;
  checkFile(ctx, path);
}

static void r45_corpus(void) {
  Walk w = {0, 0, 0, 0, 0};
  lc_walk(lc_corpusDir(), -1, 1 << 20, onFile, &w);
  ENSURE(w.nfail == 0);
  ENSURE(w.nroad >= 5);   /* every block with segments builds */
  ENSURE(w.nflat == 1);   /* the DigRoad-only CM 7 block: a warning, flat ground */
  ENSURE(w.nfile >= 6);
  ENSURE(w.nseg >= 11);   /* 1 + 1 + 6 + 1 + 2 + 0 (DigRoad only) */
}

/* cm_roadPointGrad against central differences of cm_roadPoint (exact to rounding for the
 * quadratic height in s, the linear camber and the clothoid's linear curvature), inside
 * the segments, across a sloped straight, a cambered clothoid and an arc; and the held
 * directions: beyond the edges dz/dt = 0, before the start dz/ds = dk/ds = 0 */
static void point_gradient(void) {
  cmRoadSeg seg[3] = {lr_straight(60.0), lr_clothoid(40.0, 0.0, 1.0 / 50), lr_arc(50.0, 30 * DEG)};
  seg[0].slope0 = 0.01;
  seg[0].slope1 = 0.05;
  seg[1].slope0 = seg[1].slope1 = 0.05;
  seg[1].camber0 = 0.0;
  seg[1].camber1 = 0.04;
  seg[2].slope0 = 0.05;
  seg[2].slope1 = -0.02;
  seg[2].camber0 = seg[2].camber1 = 0.04;
  cmRoad* r = lr_build(seg, 3, 0, 0, 0, 0);
  ENSURE(r != NULL);
  const double h = 1e-4;
  int n = 0;
  for (double s = 2.0; s < 124.0; s += 3.7) {
    if (fabs(s - 60.0) < 0.1 || fabs(s - 100.0) < 0.1) continue;    /* not across a joint */
    for (double t = -2.5; t <= 2.5; t += 1.25) {
      double zp, zm, zl, zr, kp, km, a, b, dk;
      cm_roadPoint(r, s + h, t, NULL, NULL, &zp, NULL, &kp);
      cm_roadPoint(r, s - h, t, NULL, NULL, &zm, NULL, &km);
      cm_roadPoint(r, s, t + h, NULL, NULL, &zl, NULL, NULL);
      cm_roadPoint(r, s, t - h, NULL, NULL, &zr, NULL, NULL);
      cm_roadPointGrad(r, s, t, &a, &b, &dk);
      ENSURE_NEAR(a, (zp - zm) / (2 * h), 1e-9);
      ENSURE_NEAR(b, (zl - zr) / (2 * h), 1e-9);
      ENSURE_NEAR(dk, (kp - km) / (2 * h), 1e-9);
      n++;
    }
  }
  ENSURE(n > 100);
  double a, b, dk;
  cm_roadPointGrad(r, 70.0, 20.0, &a, &b, &dk);       /* far beyond the left edge */
  ENSURE(b == 0.0 && a != 0.0);
  ENSURE_NEAR(dk, 1.0 / 50 / 40.0, 1e-15);
  cm_roadPointGrad(r, -5.0, 0.0, &a, &b, &dk);
  ENSURE(a == 0.0 && dk == 0.0);
  cm_roadFree(r);
}

const cmtTest test_road[] = {
    {"road.point_gradient", point_gradient},
    {"road.straight", straight_hand},
    {"road.arc_quarter", arc_quarter},
    {"road.clothoid_simpson", clothoid_simpson},
    {"road.joints", joints},
    {"road.roundtrip", roundtrip_random},
    {"road.tight_arc", tight_arc},
    {"road.beyond_ends", beyond_ends},
    {"road.surface_zones", surface_zones},
    {"road.slope_camber", slope_camber},
    {"road.hint", hint_same},
    {"road.hint_bitwise", hint_bitwise},
    {"road.point_all", point_all},
    {"road.build_errors", build_errors},
    {"road.r45_skidpad", r45_skidpad},
    {"road.r45_fields", r45_fields},
    {"road.r45_errors", r45_errors},
    {"road.r45_corpus", r45_corpus},
    {NULL, NULL}};
