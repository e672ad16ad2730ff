/* test_road_obst.c - road obstacles of spec Appendix E (cylinder, beam, wave, cone) on the
 * road surface, the closed circle, projection round trips per segment kind and across
 * joints, the overlap check, and obstacles in the IPGRoad 4.5 reader.
 *
 * Expected heights are written here from the appendix's shapes, each in its own
 * form: the cylinder flank as a straight line through (R0, 0) and (RH, H), the beam as
 * its three pieces, the wave's transitions as half cosines of half a period length
 * (not the single cosine the code evaluates), the cone by constructing a point on
 * the ellipse of a chosen height and asking for that height back. Placement is done
 * by hand: on a straight road along x the point (s, t) is (x0 + s, y0 + t); on a left
 * arc of radius R from the origin it is ((R - t) sin(s/R), R - (R - t) cos(s/R)). */
#include <stdlib.h>

#include "lib_road.h"
#include "road/road.h"
#include "road45.h"
#include "test.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define TOL 1e-12

/* surface height and friction at (x, y) */
static double zAt(const cmRoad* r, double x, double y, double* mu) {
  double z;
  cm_roadSurface(r, x, y, &z, NULL, mu, NULL);
  return z;
}

/* local obstacle frame (u along, v left) at reference (x0, y0) turned by psi -> x, y */
static void local(double x0, double y0, double psi, double u, double v, double* x, double* y) {
  *x = x0 + u * cos(psi) - v * sin(psi);
  *y = y0 + u * sin(psi) + v * cos(psi);
}

static cmRoadObst obst(int kind, double dist, double offset, double angle, double h,
                       double fric) {
  cmRoadObst o;
  memset(&o, 0, sizeof o);
  o.kind = kind;
  o.dist = dist;
  o.offset = offset;
  o.angle = angle;
  o.height = h;
  o.fric = fric;
  return o;
}

static int place(cmRoad* r, const cmRoadObst* o, int n) {
  char msg[200];
  if (cm_roadSetObstacles(r, o, n, NULL, msg, sizeof msg) < 0) {
    fprintf(stderr, "  %s\n", msg);
    return -1;
  }
  return 0;
}

/* E.1.1: flank straight from (RH, H) down to (R0, 0); friction fric inside R0 */
static void cylinder(void) {
  cmRoad* r = lr_straightRoad(100.0, 0.0, 0.0, 0.0);
  ENSURE(r);
  cmRoadObst o = obst(CMR_OBST_CYLINDER, 20.0, 0.5, 0.0, 0.1, 0.3);
  o.r0 = 0.5;
  o.rh = 0.2;
  ENSURE(place(r, &o, 1) == 0);
  double mu;
  const double cx = 20.0, cy = 0.5;
  ENSURE_NEAR(zAt(r, cx, cy, &mu), 0.1, TOL);                     /* top */
  ENSURE_NEAR(mu, 0.3, 0);
  ENSURE_NEAR(zAt(r, cx + 0.2 * cos(1.0), cy + 0.2 * sin(1.0), NULL), 0.1, TOL);
  for (int k = 0; k <= 10; k++) {                                  /* the flank */
    double rr = 0.2 + 0.03 * k, a = 0.7 * k;
    double line = 0.1 + (rr - 0.2) * (0.0 - 0.1) / (0.5 - 0.2);   /* through both ends */
    ENSURE_NEAR(zAt(r, cx + rr * cos(a), cy + rr * sin(a), &mu), line, TOL);
    if (k < 10) ENSURE_NEAR(mu, 0.3, 0);
  }
  ENSURE_NEAR(zAt(r, cx + 0.35, cy, NULL), 0.05, TOL);            /* half way up */
  ENSURE_NEAR(zAt(r, cx, cy - 0.51, &mu), 0.0, 0);                /* outside: road */
  ENSURE_NEAR(mu, 1.0, 0);
  /* normal on the flank: slope H / (R0 - RH) = 1/3 pointing away from the centre */
  double n[3];
  cm_roadSurface(r, cx - 0.35, cy, NULL, n, NULL, NULL);
  ENSURE_NEAR(n[0], -(1.0 / 3) / sqrt(1.0 + 1.0 / 9), 1e-12);
  ENSURE_NEAR(n[1], 0.0, 1e-12);
  ENSURE_NEAR(n[2], 1.0 / sqrt(1.0 + 1.0 / 9), 1e-12);
  cm_roadFree(r);
}

/* E.1.2: up ramp l0, plateau l1, down ramp l2, half width b, turned by Angle */
static void beam(void) {
  cmRoad* r = lr_straightRoad(100.0, 5.0, -1.0, 0.0);
  ENSURE(r);
  const double H = 0.08, b = 1.2, l0 = 0.2, l1 = 0.3, l2 = 0.4, ang = 30 * DEG;
  cmRoadObst o = obst(CMR_OBST_BEAM, 10.0, -0.5, ang, H, 0.5);
  o.width = b;
  o.l0 = l0;
  o.l1 = l1;
  o.l2 = l2;
  ENSURE(place(r, &o, 1) == 0);
  const double x0 = 5.0 + 10.0, y0 = -1.0 - 0.5;
  static const double U[] = {1e-9, 0.05, 0.1, 0.2, 0.35, 0.5, 0.6, 0.7, 0.9 - 1e-9};
  static const double V[] = {-1.19, 0.0, 0.8};
  for (size_t i = 0; i < sizeof U / sizeof U[0]; i++)
    for (size_t j = 0; j < sizeof V / sizeof V[0]; j++) {
      double u = U[i], x, y, mu, want;
      if (u <= l0) want = H * u / l0;
      else if (u <= l0 + l1) want = H;
      else want = H - H * (u - l0 - l1) / l2;
      local(x0, y0, ang, u, V[j], &x, &y);
      ENSURE_NEAR(zAt(r, x, y, &mu), want, TOL);
      ENSURE_NEAR(mu, 0.5, 0);
    }
  double x, y, mu;
  local(x0, y0, ang, 0.35, 1.25, &x, &y);                         /* beside: road */
  ENSURE_NEAR(zAt(r, x, y, &mu), 0.0, 0);
  ENSURE_NEAR(mu, 1.0, 0);
  local(x0, y0, ang, -0.01, 0.0, &x, &y);                         /* before the ramp */
  ENSURE_NEAR(zAt(r, x, y, NULL), 0.0, 0);
  local(x0, y0, ang, 0.91, 0.0, &x, &y);                          /* after it */
  ENSURE_NEAR(zAt(r, x, y, NULL), 0.0, 0);
  /* the up ramp's normal: slope H / l0 along the beam axis (cos 30, sin 30) */
  double n[3], g = H / l0, nn = sqrt(1.0 + g * g);
  local(x0, y0, ang, 0.1, 0.0, &x, &y);
  cm_roadSurface(r, x, y, NULL, n, NULL, NULL);
  ENSURE_NEAR(n[0], -g * cos(ang) / nn, 1e-12);
  ENSURE_NEAR(n[1], -g * sin(ang) / nn, 1e-12);
  ENSURE_NEAR(n[2], 1.0 / nn, 1e-12);
  cm_roadFree(r);
}

/* E.1.3 / Fig. 12.5: half-period transitions at both ends, (n - 1) periods between */
static double waveHand(double H, double l, double n, double u) {
  double ue = (n - 0.5) * l;
  if (u < 0.5 * l) return 0.5 * H * (1.0 - cos(PI * u / (0.5 * l)));    /* 0 -> H */
  if (u > ue) return 0.5 * H * (1.0 + cos(PI * (u - ue) / (0.5 * l)));  /* H -> 0 */
  return 0.5 * H * (1.0 + cos(2.0 * PI * (u - 0.5 * l) / l));           /* max at l/2 */
}

static void wave(void) {
  cmRoad* r = lr_straightRoad(100.0, 0.0, 0.0, 0.0);
  ENSURE(r);
  const double H = 0.04, l = 2.0, nper = 3.0, b = 1.0;
  cmRoadObst o[2] = {obst(CMR_OBST_WAVE, 30.0, 0.0, 0.0, H, 0.8),
                     obst(CMR_OBST_WAVE, 60.0, 0.0, 0.0, H, 0.8)};
  o[0].width = o[1].width = b;
  o[0].nper = nper;
  o[0].plen = l;
  o[1].nper = 1.0;                                                 /* transitions only */
  o[1].plen = l;
  ENSURE(place(r, o, 2) == 0);
  /* closed-form points: the start and end at 0, both transitions half way at H/2, the
   * maxima at l/2, 3l/2, 5l/2, the troughs of the middle wave at l, 2l */
  const double pts[][2] = {{0.0, 0.0},         {0.5, 0.5 * H},     {1.0, H},
                           {2.0, 0.0},         {3.0, H},           {4.0, 0.0},
                           {5.0, H},           {5.5, 0.5 * H},     {6.0, 0.0}};
  double mu;
  for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
    ENSURE_NEAR(zAt(r, 30.0 + pts[i][0], 0.3, &mu), pts[i][1], TOL);
    ENSURE_NEAR(mu, 0.8, 0);
  }
  for (int k = 0; k <= 60; k++) {                                  /* dense, both ends */
    double u = 0.1 * k;
    ENSURE_NEAR(zAt(r, 30.0 + u, -0.9, NULL), waveHand(H, l, nper, u), TOL);
  }
  /* n = 1: the two transitions only, the peak in the middle */
  ENSURE_NEAR(zAt(r, 60.0 + 1.0, 0.0, NULL), H, TOL);
  ENSURE_NEAR(zAt(r, 60.0 + 0.5, 0.0, NULL), 0.5 * H, TOL);
  ENSURE_NEAR(zAt(r, 60.0 + 1.5, 0.0, NULL), 0.5 * H, TOL);
  for (int k = 0; k <= 20; k++)
    ENSURE_NEAR(zAt(r, 60.0 + 0.1 * k, 0.5, NULL), waveHand(H, l, 1.0, 0.1 * k), TOL);
  ENSURE_NEAR(zAt(r, 36.01, 0.0, &mu), 0.0, 0);                   /* past the end */
  ENSURE_NEAR(mu, 1.0, 0);
  ENSURE_NEAR(zAt(r, 31.0, 1.01, &mu), 0.0, 0);                   /* beside */
  ENSURE_NEAR(mu, 1.0, 0);
  /* slope of the in-transition at l/4: d/du H/2 (1 - cos(2 pi u / l)) = H pi / l */
  double n[3], g = H * PI / l;
  cm_roadSurface(r, 30.5, 0.0, NULL, n, NULL, NULL);
  ENSURE_NEAR(n[0], -g / sqrt(1.0 + g * g), 1e-9);
  cm_roadSurface(r, 35.5, 0.0, NULL, n, NULL, NULL);               /* out-transition */
  ENSURE_NEAR(n[0], g / sqrt(1.0 + g * g), 1e-9);
  cm_roadFree(r);
}

/* E.1.4: elliptical frustum; a point on the cross-section ellipse at height z has
 * height z */
static void cone(void) {
  cmRoad* r = lr_straightRoad(100.0, 0.0, 0.0, 0.0);
  ENSURE(r);
  const double H = 0.15, rs0 = 1.0, rt0 = 0.5, rsh = 0.4, rth = 0.2, ang = 20 * DEG;
  cmRoadObst o = obst(CMR_OBST_CONE, 40.0, -0.3, ang, H, 0.45);
  o.rs0 = rs0;
  o.rt0 = rt0;
  o.rsh = rsh;
  o.rth = rth;
  ENSURE(place(r, &o, 1) == 0);
  const double x0 = 40.0, y0 = -0.3;
  double x, y, mu;
  for (int k = 1; k < 10; k++) {
    double z = H * k / 10.0, a = rs0 + (rsh - rs0) * z / H, b = rt0 + (rth - rt0) * z / H;
    for (int m = 0; m < 8; m++) {
      double th = 0.3 + m * PI / 4;
      local(x0, y0, ang, a * cos(th), b * sin(th), &x, &y);
      ENSURE_NEAR(zAt(r, x, y, &mu), z, 1e-10);
      ENSURE_NEAR(mu, 0.45, 0);
    }
  }
  local(x0, y0, ang, 0.3, 0.1, &x, &y);      /* (0.3/0.4)^2 + (0.1/0.2)^2 < 1: on top */
  ENSURE_NEAR(zAt(r, x, y, NULL), H, 0);
  local(x0, y0, ang, 0.0, 0.51, &x, &y);     /* outside the base across */
  ENSURE_NEAR(zAt(r, x, y, &mu), 0.0, 0);
  ENSURE_NEAR(mu, 1.0, 0);
  local(x0, y0, ang, 1.01, 0.0, &x, &y);     /* and along */
  ENSURE_NEAR(zAt(r, x, y, NULL), 0.0, 0);
  /* equal radii: the cylinder of E.1.1 */
  cmRoadObst c = obst(CMR_OBST_CONE, 40.0, -0.3, 0.0, 0.1, 0.45);
  c.rs0 = c.rt0 = 0.5;
  c.rsh = c.rth = 0.2;
  ENSURE(place(r, &c, 1) == 0);
  ENSURE_NEAR(zAt(r, x0 + 0.35 * cos(2.0), y0 + 0.35 * sin(2.0), NULL), 0.05, 1e-12);
  cm_roadFree(r);
}

/* placed on an arc: the reference point at (s, t) by the arc formula, the beam axis along
 * the road heading s/R plus its angle; the highest of two overlapping obstacles counts */
static void on_arc_and_overlap(void) {
  const double R = 50.0;
  cmRoad* r = lr_arcRoad(R, PI / 2);
  ENSURE(r);
  const double s = 30.0, t = 0.8, phi = s / R;
  double x0 = (R - t) * sin(phi), y0 = R - (R - t) * cos(phi);
  cmRoadObst o[2] = {obst(CMR_OBST_BEAM, s, t, 10 * DEG, 0.05, 0.6),
                     obst(CMR_OBST_CYLINDER, s, t, 0.0, 0.02, 0.9)};
  o[0].width = 0.5;
  o[0].l0 = 0.1;
  o[0].l1 = 0.5;
  o[0].l2 = 0.1;
  o[1].r0 = 2.0;
  o[1].rh = 1.5;
  ENSURE(place(r, o, 2) == 0);
  double x, y, mu;
  local(x0, y0, phi + 10 * DEG, 0.3, 0.2, &x, &y);     /* on the beam's plateau */
  ENSURE_NEAR(zAt(r, x, y, &mu), 0.05, 1e-12);
  ENSURE_NEAR(mu, 0.6, 0);
  local(x0, y0, phi + 10 * DEG, 0.3, -0.6, &x, &y);    /* beside the beam: the cylinder */
  ENSURE_NEAR(zAt(r, x, y, &mu), 0.02, 1e-12);
  ENSURE_NEAR(mu, 0.9, 0);
  cm_roadFree(r);
}

/* off the road, bad shapes: -1 with the obstacle named, the earlier obstacles kept */
static void set_errors(void) {
  cmRoad* r = lr_straightRoad(100.0, 0.0, 0.0, 0.0);
  ENSURE(r);
  cmRoadObst ok = obst(CMR_OBST_CYLINDER, 50.0, 0.0, 0.0, 0.1, 1.0);
  ok.r0 = 1.0;
  ENSURE(place(r, &ok, 1) == 0);
  struct { cmRoadObst o; const char* msg; } bad[6];
  for (int i = 0; i < 6; i++) bad[i].o = ok;
  bad[0].o.dist = -1.0, bad[0].msg = "obstacle 2 (Cylinder): off the road: Dist -1";
  bad[1].o.dist = 100.5, bad[1].msg = "obstacle 2 (Cylinder): off the road: Dist 100.5";
  bad[2].o.offset = 2.3, bad[2].msg = "obstacle 2 (Cylinder): off the road: offset 2.3";
  bad[3].o.offset = -2.26, bad[3].msg = "(2.25 m right";
  bad[4].o.height = 0.0, bad[4].msg = "obstacle 2 (Cylinder): height must be > 0";
  bad[5].o.kind = 7, bad[5].msg = "obstacle 2 (?): unknown obstacle kind 7";
  for (int i = 0; i < 6; i++) {
    cmRoadObst two[2] = {ok, bad[i].o};
    char msg[200];
    int ib = -5;
    ENSURE(cm_roadSetObstacles(r, two, 2, &ib, msg, sizeof msg) == -1);
    if (!strstr(msg, bad[i].msg)) fprintf(stderr, "  got: %s\n", msg);
    ENSURE(strstr(msg, bad[i].msg));
    ENSURE(ib == 1);
    ENSURE(cm_roadNObst(r) == 1);
  }
  ENSURE_NEAR(zAt(r, 50.0, 0.0, NULL), 0.1, 0);
  ENSURE(cm_roadSetObstacles(r, NULL, 0, NULL, NULL, 0) == 0);
  ENSURE_NEAR(zAt(r, 50.0, 0.0, NULL), 0.0, 0);
  cm_roadFree(r);
}

/* a closed circle of radius R: length 2 pi R, back at its start with its start heading;
 * one 360 deg arc, four quarters, and the 4.5 "TurnLeft R 360" */
static void closed_circle(void) {
  const double R = 9.125;
  cmRoadSeg q = lr_arc(R, PI / 2), full = lr_arc(R, 2 * PI);
  cmRoadSeg four[4] = {q, q, q, q};
  cmRoad* r1 = lr_build(&full, 1, 1.0, 2.0, 0.0, 0.3);
  cmRoad* r4 = lr_build(four, 4, 1.0, 2.0, 0.0, 0.3);
  ENSURE(r1 && r4);
  for (int k = 0; k < 2; k++) {
    const cmRoad* r = k ? r4 : r1;
    double x, y, h;
    ENSURE_NEAR(cm_roadLength(r), 2 * PI * R, 1e-12);
    cm_roadPoint(r, cm_roadLength(r), 0.0, &x, &y, NULL, &h, NULL);
    ENSURE_NEAR(x, 1.0, 1e-9);
    ENSURE_NEAR(y, 2.0, 1e-9);
    ENSURE_NEAR(remainder(h - 0.3, 2 * PI), 0.0, 1e-12);
    /* half way round: the point opposite the start across the centre, 2R away */
    cm_roadPoint(r, PI * R, 0.0, &x, &y, NULL, NULL, NULL);
    ENSURE_NEAR(hypot(x - 1.0, y - 2.0), 2 * R, 1e-9);
  }
  cm_roadFree(r1);
  cm_roadFree(r4);
  static const char* const L[] = {"Origin 0 0 0 0", "TurnLeft 9.125 360 - - - - 0 0 0"};
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiRoad45 rd;
  cmRoad* r = NULL;
  ENSURE(cmi_road45Read(L, 2, "T", 1, &rd, &dg) == 0);
  ENSURE(cmi_road45Build(&rd, -1, "T", 1, &r, &dg) == 0 && r);
  ENSURE_NEAR(cm_roadLength(r), 2 * PI * R, 1e-12);
  double x, y;
  cm_roadPoint(r, 2 * PI * R, 0.0, &x, &y, NULL, NULL, NULL);
  ENSURE_NEAR(hypot(x, y), 0.0, 1e-9);
  cm_roadFree(r);
  cmi_road45Free(&rd);
  cmi_diagFree(&dg);
}

/* (s, t) -> (x, y) -> (s, t) to 1e-9 m on each kind alone and at every joint of a road of
 * all kinds, from just before to just after each joint and exactly on it */
static void roundtrip_kinds_joints(void) {
  const cmRoadSeg kinds[] = {lr_straight(30.0), lr_arc(12.0, 100 * DEG), lr_arc(12.0, -100 * DEG),
                             lr_clothoid(25.0, 0.0, 0.08), lr_clothoid(25.0, 0.06, -0.07)};
  const double ts[] = {-2.2, -1.0, 0.0, 0.7, 2.2};
  for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
    cmRoad* r = lr_build(&kinds[k], 1, 2.0, -3.0, 0.0, 0.7);
    ENSURE(r);
    double L = cm_roadLength(r);
    for (int i = 0; i <= 50; i++)
      for (size_t j = 0; j < sizeof ts / sizeof ts[0]; j++) ENSURE(lr_roundTrip(r, L * i / 50.0, ts[j]));
    cm_roadFree(r);
  }
  cmRoad* r = lr_build(kinds, 5, 2.0, -3.0, 0.0, 0.7);
  ENSURE(r);
  for (int i = 1; i < 5; i++) {
    double sj = cm_roadSegS0(r, i);
    const double ds[] = {-1e-3, -1e-7, 0.0, 1e-7, 1e-3};
    for (size_t a = 0; a < sizeof ds / sizeof ds[0]; a++)
      for (size_t j = 0; j < sizeof ts / sizeof ts[0]; j++) ENSURE(lr_roundTrip(r, sj + ds[a], ts[j]));
  }
  cm_roadFree(r);
}

/* an arc or clothoid tighter than the road width inside the turn folds the surface over */
static void overlap(void) {
  char msg[200];
  cmRoad* r = NULL;
  cmRoadSeg seg[2] = {lr_straight(10.0), lr_arc(2.25, PI / 2)};   /* inside: 1.75 + 0.5 */
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1);
  ENSURE(strstr(msg, "segment 2: arc radius 2.25 is not larger than the road width inside"));
  ENSURE(strstr(msg, "overlaps itself"));
  seg[1].radius = 2.26;                                            /* just wider: fine */
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == 0);
  cm_roadFree(r);
  seg[1].angle = -PI / 2;                                          /* right turn, right side */
  seg[1].wr = 3.0;
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1);
  seg[1] = lr_clothoid(10.0, 0.0, -0.5);                           /* radius 2 at the end */
  ENSURE(cm_roadBuild(seg, 2, NULL, -1, &r, msg, sizeof msg) == -1);
  ENSURE(strstr(msg, "segment 2: clothoid radius 2"));
}

/* the 4.5 reader: obstacle lines, their values, and errors at the obstacle's line */
static void r45_obstacles(void) {
  static const char* const L[] = {
      "FileIdent IPGRoad 4.5", "Origin 0 0 0 0", "Default 1.5 1.5 0.5 0.5 1 1",
      "Straight 100 - - - - 0 0 0", "+Cylinder 20 0.5 0.1 0.5 0.2 0.3",
      "+Beam 30 -0.5 15 0.08 1.2 0.2 0.3 0.4 0.5", "+Wave 40 0 0 0.04 1 3 2 0.8",
      "+Cone 60 0 -10 0.15 1 0.5 0.4 0.2 0.45"};
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiRoad45 rd;
  ENSURE(cmi_road45Read(L, 8, "T", 1, &rd, &dg) == 0);
  ENSURE(dg.nerr == 0 && dg.nwarn == 0);
  ENSURE(rd.nobst == 4);
  ENSURE(rd.obst[0].kind == CMR_OBST_CYLINDER && rd.obst[0].dist == 20 &&
         rd.obst[0].offset == 0.5 && rd.obst[0].height == 0.1 && rd.obst[0].r0 == 0.5 &&
         rd.obst[0].rh == 0.2 && rd.obst[0].fric == 0.3);
  ENSURE(rd.obst[1].kind == CMR_OBST_BEAM && rd.obst[1].width == 1.2 && rd.obst[1].l0 == 0.2 &&
         rd.obst[1].l1 == 0.3 && rd.obst[1].l2 == 0.4 && rd.obst[1].fric == 0.5);
  ENSURE_NEAR(rd.obst[1].angle, 15 * DEG, 1e-15);
  ENSURE(rd.obst[2].kind == CMR_OBST_WAVE && rd.obst[2].nper == 3 && rd.obst[2].plen == 2 &&
         rd.obst[2].width == 1);
  ENSURE(rd.obst[3].kind == CMR_OBST_CONE && rd.obst[3].rs0 == 1 && rd.obst[3].rt0 == 0.5 &&
         rd.obst[3].rsh == 0.4 && rd.obst[3].rth == 0.2 && rd.obst[3].fric == 0.45);
  ENSURE(rd.obstLine[3] == 8);
  cmRoad* r = NULL;
  ENSURE(cmi_road45Build(&rd, -1, "T", 1, &r, &dg) == 0 && r);
  double mu;
  ENSURE_NEAR(zAt(r, 20.0, 0.5, &mu), 0.1, 0);                    /* cylinder top */
  ENSURE_NEAR(mu, 0.3, 0);
  ENSURE_NEAR(zAt(r, 41.0, 0.0, &mu), 0.04, 1e-12);               /* first wave crest */
  ENSURE_NEAR(mu, 0.8, 0);
  cm_roadFree(r);
  cmi_road45Free(&rd);
  /* off the road: the error names the line and the element */
  static const char* const B[] = {"Straight 100", "+Beam 30 3 0 0.1 1 0.2 0.3 0.4 1"};
  cmi_diagClear(&dg);
  ENSURE(cmi_road45Read(B, 2, "T", 11, &rd, &dg) == 0);
  ENSURE(cmi_road45Build(&rd, -1, "T", 10, &r, &dg) == -1 && !r);
  ENSURE(strstr(cmi_diagText(&dg),
                "T:12: Road.Definition: obstacle 1 (Beam): off the road: offset 3 is beyond"));
  cmi_road45Free(&rd);
  /* a segment error names its line and element */
  static const char* const C[] = {"Straight 10", "TurnRight 1.5 90"};
  cmi_diagClear(&dg);
  ENSURE(cmi_road45Read(C, 2, "T", 21, &rd, &dg) == 0);
  ENSURE(cmi_road45Build(&rd, -1, "T", 20, &r, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "T:22: Road.Definition: TurnRight: segment 2: arc radius 1.5"));
  cmi_road45Free(&rd);
  /* a DigRoad-only definition: a warning, no road (flat ground) */
  static const char* const D[] = {"FileIdent IPGRoad 4.5", "DigRoad x.road", "Origin 0 0 0 0"};
  cmi_diagClear(&dg);
  ENSURE(cmi_road45Read(D, 3, "T", 1, &rd, &dg) == 0);
  ENSURE(cmi_road45Build(&rd, -1, "T", 1, &r, &dg) == 0 && !r);
  ENSURE(dg.nerr == 0 && dg.nwarn == 2);
  ENSURE(strstr(cmi_diagText(&dg), "only the digitized road 'x.road' (not supported): flat"));
  cmi_road45Free(&rd);
  cmi_diagFree(&dg);
}

const cmtTest test_road_obst[] = {
    {"road_obst.cylinder", cylinder},
    {"road_obst.beam", beam},
    {"road_obst.wave", wave},
    {"road_obst.cone", cone},
    {"road_obst.on_arc_and_overlap", on_arc_and_overlap},
    {"road_obst.set_errors", set_errors},
    {"road_obst.closed_circle", closed_circle},
    {"road_obst.roundtrip_kinds_joints", roundtrip_kinds_joints},
    {"road_obst.overlap", overlap},
    {"road_obst.r45_obstacles", r45_obstacles},
    {NULL, NULL},
};
