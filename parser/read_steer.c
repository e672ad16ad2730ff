/* read_steer.c - Steering.* of a vehicle */
#include "read_steer.h"

#include <stdlib.h>
#include <string.h>

#include "infofile_table.h"

static int unsupportedKeys(cmiFile* f, const char* kind, cmiDiag* dg) {
  int bad = 0;
  for (int k = 0; k < f->ne; k++) {
    cmiEntry* e = &f->e[k];
    if (e->type == CMI_COMMENT || e->used || strncmp(e->key, "Steering.", 9) != 0) continue;
    cmi_entryError(f, e, dg, "key is not supported by kind '%s'", kind);
    e->used = 1;
    bad++;
  }
  return bad;
}

/* a non-negative double (default def) */
static void getNonNeg(cmiFile* f, const char* key, double def, double* out, cmiDiag* dg) {
  if (cmi_getDbl(f, key, def, out, dg) == 1 && !(*out >= 0.0)) {
    cmi_entryError(f, cmi_find(f, key), dg, "must be >= 0");
    *out = def;
  }
}

int cmi_steerRead(cmiFile* f, cmSteer* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  int nerr = dg->nerr;
  cmiKind kind;
  int rc = cmi_getKind(f, "Steering.Kind", &kind, dg);
  if (rc == 0) cmi_error(dg, f->path, 0, "Steering.Kind", "missing required key");
  if (rc <= 0) return -1;
  cmSteerPar p;
  cm_steerParDefaults(&p);
  if (strcmp(kind.name, "Classic") == 0 || strcmp(kind.name, "GenAngle") == 0) {
    p.kind = CMS_CLASSIC;
  } else if (strcmp(kind.name, "GenTorque") == 0) {
    p.kind = CMS_TORQUE;
  } else {
    cmi_entryError(f, cmi_find(f, "Steering.Kind"), dg,
                   "kind '%s' is not supported (supported: Classic, GenAngle, GenTorque)",
                   kind.name);
    return -1;
  }

  /* the ratio: scalar or table; Ratio.Kind = Mapping asks for the table */
  const char* rk;
  int mapping = 0;
  if (cmi_getStr(f, "Steering.Ratio.Kind", "", &rk, dg) == 1) {
    if (strcmp(rk, "Mapping") == 0) mapping = 1;
    else
      cmi_entryError(f, cmi_find(f, "Steering.Ratio.Kind"), dg,
                     "kind '%s' is not supported (supported: Mapping)", rk);
  }
  const cmiEntry* re = cmi_find(f, "Steering.Rack2StWhl");
  cmuLut1 map;
  memset(&map, 0, sizeof map);
  if (!re) {
    cmi_error(dg, f->path, 0, "Steering.Rack2StWhl", "missing required key");
  } else if (re->type == CMI_BLOCK) {
    if (cmi_getLut1(f, "Steering.Rack2StWhl", CMU_EXTRAP_LINEAR, &map, dg) == 1) {
      if (map.n < 2) {
        cmi_entryError(f, re, dg, "the table needs at least 2 rows 'angle [deg] travel [m]'");
      } else {
        p.mapAng = map.x;
        p.mapQ = map.y;
        p.nmap = map.n;
      }
    }
  } else if (mapping) {
    (void)cmi_getDbl(f, "Steering.Rack2StWhl", 0.0, &p.rack2stwhl, dg);
    cmi_entryError(f, re, dg, "Steering.Ratio.Kind = Mapping needs a 'Key:' table");
  } else if (cmi_getDbl(f, "Steering.Rack2StWhl", 100.0, &p.rack2stwhl, dg) == 1 &&
             p.rack2stwhl == 0.0) {
    cmi_entryError(f, re, dg, "the ratio must not be 0");
  }
  const char* const* lines;
  (void)cmi_getLines(f, "Steering.Comment", &lines);

  if (p.kind == CMS_TORQUE) {
    getNonNeg(f, "Steering.Wheel.I", 0.0, &p.wheelI, dg);
    getNonNeg(f, "Steering.Wheel.d", 0.0, &p.wheelD, dg);
    getNonNeg(f, "Steering.Rack.mass", 0.0, &p.rackMass, dg);
    getNonNeg(f, "Steering.Rack.d", 0.0, &p.rackD, dg);
    getNonNeg(f, "Steering.Rack.travel", 0.0, &p.rackTravel, dg);
    (void)cmi_getDbl(f, "Steering.Amplify", 1.0, &p.amplify, dg);
    long sbt;
    if (cmi_getInt(f, "Steering.SteerByTorque", 1, &sbt, dg) == 1 && sbt != 1)
      cmi_entryError(f, cmi_find(f, "Steering.SteerByTorque"), dg,
                     "value %ld is not supported (supported: 1)", sbt);
  }
  unsupportedKeys(f, kind.name, dg);
  if (dg->nerr == nerr) {
    char msg[160];
    if (cm_steerInit(out, &p, msg, sizeof msg) < 0)
      cmi_error(dg, f->path, re ? re->line : 0, "Steering", "%s", msg);
  }
  cmu_lut1Free(&map);
  if (dg->nerr != nerr) {
    cm_steerFree(out);
    memset(out, 0, sizeof *out);
    return -1;
  }
  return 1;
}
