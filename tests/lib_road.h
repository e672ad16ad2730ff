/* lib_road.h - road set-up for tests: segment descriptors with the default cross-section
 * (cm_roadSegDefault) and a build that prints the reason of a failure (shared by
 * test_road.c, test_road_obst.c and test_traffic.c) */
#ifndef CMSIM_LIB_ROAD_H
#define CMSIM_LIB_ROAD_H

#include "road/road.h"

cmRoadSeg lr_straight(double len);
cmRoadSeg lr_arc(double radius, double angle);       /* angle [rad], > 0 left */
cmRoadSeg lr_clothoid(double len, double k0, double k1);
/* the road of n segments from (x, y, z) heading h [rad]; NULL (reason on stderr) if bad */
cmRoad* lr_build(const cmRoadSeg* seg, int n, double x, double y, double z, double h);
/* one straight of length len from (x, y) heading h */
cmRoad* lr_straightRoad(double len, double x, double y, double h);
/* one arc of radius R and angle ang from the origin heading along x (left: centre (0, R)) */
cmRoad* lr_arcRoad(double R, double ang);
/* (s, t) -> (x, y) -> (s, t) -> (x, y) agrees to 1e-9 m; 0 (the point on stderr) if not */
int lr_roundTrip(const cmRoad* r, double s, double t);

#endif
