/* road45.h - reader of the IPGRoad 4.5 text in a TestRun's "Road.Definition:" block.
 *
 * The block (CM 5.0 and CM 7 TestRuns) lists one element a line:
 *   FileIdent IPGRoad 4.5
 *   Origin    <x> <y> <z> <heading deg>
 *   Default   <wl> <wr> <ml> <mr> <mu l> <mu r> <6 more, not understood>
 *   Straight  <length> <wl> <wr> <ml> <mr> <3 numbers, not understood> [more]
 *   TurnLeft  <radius> <angle deg> <wl> <wr> <ml> <mr> <3 numbers> [more]
 *   TurnRight (as TurnLeft)
 * '-' stands for "the Default value". The format is not documented in the
 * manual; every reading is an inference from the corpus (docs/MODELS.md).
 * Elements that are read but not modelled (DigRoad, "+Marker ..." and other
 * '+' attachments, unknown keywords, non-zero values in fields whose meaning is
 * unknown) give a warning and are skipped. Malformed lines are errors
 * "path:line: Road.Definition: message". */
#ifndef CMSIM_ROAD45_H
#define CMSIM_ROAD45_H

#include "diag.h"
#include "infofile.h"
#include "road/road.h"

#define CMI_ROAD45_KEY "Road.Definition"

typedef struct cmiRoad45 {
  cmRoadOrigin origin;        /* heading converted to rad */
  cmRoadSeg def;              /* the Default element in force at the end */
  cmRoadSeg* seg;             /* segments in order, '-' fields from the Default (nseg) */
  int* line;                  /* source line of each segment, 0 if unknown (nseg) */
  int nseg;
  char digroad[256];          /* the first DigRoad file name, "" if none */
  int nskipped;               /* lines skipped with a warning */
} cmiRoad45;

/* read n block lines; line0 is the file line of lines[0] (0 = unknown, no
 * line numbers in messages). Returns 0 (warnings possible) or -1 if any line
 * was malformed; out is filled in either case and freed with cmi_road45Free. */
int cmi_road45Read(const char* const* lines, int n, const char* path, int line0, cmiRoad45* out,
                   cmiDiag* dg);
void cmi_road45Free(cmiRoad45* rd);

/* the Road.Definition block of f (marked used): 0 absent (out empty), 1 read,
 * -1 malformed */
int cmi_road45Get(cmiFile* f, cmiRoad45* out, cmiDiag* dg);

/* the road of a read definition: 0 and *out, or -1 with an error at line
 * (no segments, e.g. a DigRoad-only definition, is an error here) */
int cmi_road45Build(const cmiRoad45* rd, double groundMu, const char* path, int line,
                    cmRoad** out, cmiDiag* dg);

#endif
