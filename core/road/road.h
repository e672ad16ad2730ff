/* road.h - the road model: a centerline of segments and the queries a wheel needs.
 *
 * Pure geometry (no parser, no I/O). Frames (docs/MODELS.md): the inertial
 * frame has x and y in the ground plane, z up; a heading is measured from the x
 * axis counter-clockwise [rad]; t (lateral) is positive to the left of the
 * direction of travel; curvature is positive for a left turn.
 *
 * A road is built from an array of segment descriptors and an origin. Each
 * segment is a straight, a circular arc or a clothoid (curvature linear in s);
 * poses are chained so positions and headings are continuous at the joints.
 * Clothoids are evaluated exactly: poses at nodes precomputed at build, between
 * nodes a power series of exp(i phase) integrated term by term (no tables of
 * Fresnel integrals, no numerical quadrature).
 *
 * Cross-section at s: lane of width wl to the left and wr to the right of the
 * centerline, then a margin of ml / mr, both with the friction of their side;
 * beyond the margin and beyond both road ends a ground with the road's ground
 * friction. Height: zc(s) + q(s) * t with the longitudinal slope dz/ds and the
 * cross slope q = dz/dt linear over each segment; the ground holds the height
 * of the nearest road edge (so the surface is continuous everywhere).
 *
 * Road obstacles (spec Appendix E, obstacle.h) sit on top of the surface: placed with
 * cm_roadSetObstacles, seen by cm_roadSurface (height, normal, friction).
 *
 * Queries never allocate. The int* hint (may be NULL) caches the segment of the
 * last query: with slowly moving points the projection is O(1); on a road that
 * does not overlap itself within its width the result equals the no-hint one. */
#ifndef CMSIM_ROAD_H
#define CMSIM_ROAD_H

#include <stddef.h>

#include "obstacle.h"

typedef enum cmrtSegKind {
  CMR_STRAIGHT = 0,           /* length */
  CMR_ARC,                    /* radius and signed angle; length = radius * |angle| */
  CMR_CLOTHOID                /* length, curvature k0 at the start, k1 at the end */
} cmrtSegKind;

/* where a point lies (cm_roadSurface result) */
typedef enum cmrtZone {
  CMR_LANE = 0,
  CMR_MARGIN,
  CMR_GROUND                  /* beside the margin or beyond an end of the road */
} cmrtZone;

#define CMR_GROUND_MU 1.0     /* ground friction when the caller has none */

typedef struct cmRoadSeg {
  int kind;                   /* cmrtSegKind */
  double length;              /* straight, clothoid [m] > 0 (arc: ignored) */
  double radius;              /* arc [m] > 0 */
  double angle;               /* arc [rad] != 0: > 0 left turn, < 0 right turn */
  double k0, k1;              /* clothoid curvature at start / end [1/m], > 0 left */
  double wl, wr;              /* lane width left / right of the centerline [m] >= 0 */
  double ml, mr;              /* margin width beyond the lane, left / right [m] >= 0 */
  double mul, mur;            /* friction left / right of the centerline (lane and margin) */
  double slope0, slope1;      /* dz/ds at start / end, linear in between [-] */
  double camber0, camber1;    /* cross slope dz/dt at start / end (> 0: left side higher) */
} cmRoadSeg;

typedef struct cmRoadOrigin {
  double x, y, z;             /* start of the centerline [m] */
  double heading;             /* start heading [rad] */
} cmRoadOrigin;

typedef struct cmRoad cmRoad;

/* a straight of length len with the defaults: lanes 1.75 m, margins 0.5 m,
 * friction 1, flat */
cmRoadSeg cm_roadSegDefault(double len);

/* build from n >= 1 descriptors (copied). Returns 0 and *out, or -1 with a
 * message "segment N: ..." (1-based) in msg (may be NULL) and *out = NULL.
 * org NULL = all zero; groundMu < 0 = CMR_GROUND_MU. */
int cm_roadBuild(const cmRoadSeg* seg, int n, const cmRoadOrigin* org, double groundMu,
                 cmRoad** out, char* msg, size_t nmsg);
void cm_roadFree(cmRoad* r);

int cm_roadNSeg(const cmRoad* r);
double cm_roadLength(const cmRoad* r);       /* total centerline length */
double cm_roadSegS0(const cmRoad* r, int i); /* s at the start of segment i */
/* pose of segment i at local arc length u in [0, len_i] by that segment's own
 * formula (u = len_i: its end, to check joints); outputs may be NULL */
void cm_roadSegEval(const cmRoad* r, int i, double u, double* x, double* y, double* heading,
                    double* curv);

/* point -> road coordinates: s of the nearest centerline point and t, the
 * signed distance to it (left > 0). Before the start / beyond the end the
 * first / last tangent is extended: s < 0 / s > length. Returns the segment
 * index used (0 .. n-1) and stores it in *hint. */
int cm_roadToST(const cmRoad* r, double x, double y, double* s, double* t, int* hint);

/* road coordinates -> point, surface height, heading and curvature of the
 * centerline at s (outside [0, length]: the end tangents, curvature 0);
 * outputs may be NULL */
void cm_roadPoint(const cmRoad* r, double s, double t, double* x, double* y, double* z,
                  double* heading, double* curv);

/* derivatives of the surface height without obstacles at road coordinates (s, t) - dz/ds
 * along the centerline, dz/dt across, as cm_roadPoint's z holds them (0 in a held direction:
 * beyond the ends or the road's edges) - and of the centerline curvature dk/ds (0 outside
 * [0, length]); outputs may be NULL */
void cm_roadPointGrad(const cmRoad* r, double s, double t, double* dzds, double* dzdt, double* dkds);

/* cm_roadPoint and cm_roadPointGrad of one (s, t) with one search for the segment of s:
 * the same values */
typedef struct cmRoadPt {
  double x, y, z, heading, curv;   /* cm_roadPoint */
  double dzds, dzdt, dkds;         /* cm_roadPointGrad */
} cmRoadPt;
void cm_roadPointAll(const cmRoad* r, double s, double t, cmRoadPt* p);

/* surface at (x, y): height, unit normal (z component > 0), friction; any
 * output may be NULL. Returns the cmrtZone (of the road below; an obstacle does not
 * change the zone). Obstacles (cm_roadSetObstacles): the highest one whose footprint
 * holds (x, y) adds its height and slope and gives its friction. cm_roadPoint is the
 * road surface without obstacles. */
int cm_roadSurface(const cmRoad* r, double x, double y, double* z, double normal[3], double* mu,
                   int* hint);

/* place n obstacles (copied; replaces earlier ones; n = 0 removes them). Each is
 * checked (its kind's parameter check, and "off the road": Dist outside [0, length]
 * or the offset beyond lane + margin of that side). Returns 0, or -1 with
 * "obstacle N (Kind): ..." in msg and the 0-based index in *ibad (may be NULL);
 * the road keeps its earlier obstacles then. */
int cm_roadSetObstacles(cmRoad* r, const cmRoadObst* o, int n, int* ibad, char* msg,
                        size_t nmsg);
int cm_roadNObst(const cmRoad* r);

#endif
