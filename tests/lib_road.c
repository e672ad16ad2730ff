/* lib_road.c - road set-up for tests */
#include "lib_road.h"

#include <math.h>
#include <stdio.h>

cmRoadSeg lr_straight(double len) { return cm_roadSegDefault(len); }

cmRoadSeg lr_arc(double radius, double angle) {
  cmRoadSeg d = cm_roadSegDefault(0.0);
  d.kind = CMR_ARC;
  d.radius = radius;
  d.angle = angle;
  return d;
}

cmRoadSeg lr_clothoid(double len, double k0, double k1) {
  cmRoadSeg d = cm_roadSegDefault(len);
  d.kind = CMR_CLOTHOID;
  d.k0 = k0;
  d.k1 = k1;
  return d;
}

cmRoad* lr_build(const cmRoadSeg* seg, int n, double x, double y, double z, double h) {
  cmRoadOrigin o = {x, y, z, h};
  cmRoad* r = NULL;
  char msg[160];
  if (cm_roadBuild(seg, n, &o, -1.0, &r, msg, sizeof msg) < 0) {
    fprintf(stderr, "  road build: %s\n", msg);
    return NULL;
  }
  return r;
}

cmRoad* lr_straightRoad(double len, double x, double y, double h) {
  cmRoadSeg s = lr_straight(len);
  return lr_build(&s, 1, x, y, 0.0, h);
}

cmRoad* lr_arcRoad(double R, double ang) {
  cmRoadSeg s = lr_arc(R, ang);
  return lr_build(&s, 1, 0.0, 0.0, 0.0, 0.0);
}

int lr_roundTrip(const cmRoad* r, double s, double t) {
  double x, y, s2, t2, x2, y2;
  cm_roadPoint(r, s, t, &x, &y, NULL, NULL, NULL);
  cm_roadToST(r, x, y, &s2, &t2, NULL);
  cm_roadPoint(r, s2, t2, &x2, &y2, NULL, NULL, NULL);
  if (fabs(s - s2) > 1e-9 || fabs(t - t2) > 1e-9 || hypot(x - x2, y - y2) > 1e-9) {
    fprintf(stderr, "  s %.15g t %.15g -> s %.15g t %.15g\n", s, t, s2, t2);
    return 0;
  }
  return 1;
}
