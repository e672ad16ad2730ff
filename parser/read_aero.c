/* read_aero.c - Aero.* of a vehicle, Env.* air of a TestRun */
#include "read_aero.h"

#include <stdlib.h>
#include <string.h>

/* every prefix.* key nobody read: not part of the chosen model */
static int unsupportedKeys(cmiFile* f, const char* prefix, const char* kind, cmiDiag* dg) {
  size_t n = strlen(prefix);
  int bad = 0;
  for (int k = 0; k < f->ne; k++) {
    cmiEntry* e = &f->e[k];
    if (e->type == CMI_COMMENT || e->used || strncmp(e->key, prefix, n) != 0) continue;
    cmi_entryError(f, e, dg, "key is not supported by kind '%s'", kind);
    e->used = 1;
    bad++;
  }
  return bad;
}

/* x of the first number of a key's value, without marking it read */
static int firstNum(const cmiFile* f, const char* key, double* x) {
  const cmiEntry* e = cmi_find(f, key);
  if (!e || e->type != CMI_KV || !e->val) return 0;
  char* end;
  *x = strtod(e->val, &end);
  return end != e->val;
}

int cmi_aeroRead(cmiFile* f, double wheelbase, cmAero* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  cmiKind kind;
  int rc = cmi_getKind(f, "Aero.Kind", &kind, dg);
  if (rc <= 0) return rc;
  if (strcmp(kind.name, "Coeff6x1") != 0) {
    cmi_entryError(f, cmi_find(f, "Aero.Kind"), dg,
                   "kind '%s' is not supported (supported: Coeff6x1)", kind.name);
    return -1;
  }
  int nerr = dg->nerr;
  double pos[3], marker[3], area = 0.0, lref = 0.0;
  if (cmi_getVec(f, "Aero.pos", 3, NULL, pos, dg) == 0)
    cmi_error(dg, f->path, 0, "Aero.pos", "missing required key");
  /* corpus spelling first, then the spec's "AeroMarker.pos" */
  double spec[3];
  (void)cmi_getVec(f, "AeroMarker.pos", 3, pos, spec, dg);
  if (cmi_getVec(f, "Aero.Marker.pos", 3, spec, marker, dg) == 0) memcpy(marker, spec, sizeof spec);
  (void)cmi_reqDbl(f, "Aero.Ax", &area, dg);
  if (cmi_getDbl(f, "Aero.lReference", 0.0, &lref, dg) == 0) {
    double xf, xr;
    if (wheelbase <= 0.0 && firstNum(f, "Wheel.fl.pos", &xf) && firstNum(f, "Wheel.rl.pos", &xr))
      wheelbase = xf - xr;
    if (wheelbase > 0.0) lref = wheelbase;
    else cmi_error(dg, f->path, 0, "Aero.lReference", "missing and no wheelbase known");
  }
  const char* cw;
  if (cmi_getStr(f, "Aero.Crosswind.Kind", "", &cw, dg) == 1 && strcmp(cw, "Step") != 0 &&
      strcmp(cw, "Linear") != 0) {
    cmi_entryError(f, cmi_find(f, "Aero.Crosswind.Kind"), dg,
                   "kind '%s' is not supported (supported: Step, Linear)", cw);
  }
  const char* const* lines;
  (void)cmi_getLines(f, "Aero.Comment", &lines);
  cmiTable t;
  rc = cmi_getTable(f, "Aero.Coeff", 7, &t, dg);
  if (rc == 0) cmi_error(dg, f->path, 0, "Aero.Coeff", "missing required key");
  if (rc > 0 && t.scalar) {
    cmi_entryError(f, cmi_find(f, "Aero.Coeff"), dg,
                   "expected a 'Key:' table of 7 columns (tau cD cS cL cRM cPM cYM)");
  } else if (rc > 0 && t.nrow == 0) {
    cmi_entryError(f, cmi_find(f, "Aero.Coeff"), dg, "the table has no rows");
  } else if (rc > 0 && dg->nerr == nerr) {
    char msg[160];
    if (cm_aeroInit(out, pos, area, lref, t.v, t.nrow, msg, sizeof msg) < 0) {
      /* point at the row a message names */
      int row = strncmp(msg, "row ", 4) == 0 ? atoi(msg + 4) : -1;
      if (row >= 0 && row < t.nrow) cmi_error(dg, f->path, t.line[row], "Aero.Coeff", "%s", msg);
      else cmi_error(dg, f->path, 0, "Aero", "%s", msg);
    } else {
      memcpy(out->marker, marker, sizeof marker);
    }
  }
  if (rc > 0) cmi_tableFree(&t);
  unsupportedKeys(f, "Aero.", kind.name, dg);
  if (dg->nerr != nerr) {
    cm_aeroFree(out);
    memset(out, 0, sizeof *out);
    return -1;
  }
  return 1;
}

int cmi_aeroEnvRead(cmiFile* tr, cmiAeroEnv* env, cmiDiag* dg) {
  memset(env, 0, sizeof *env);
  int nerr = dg->nerr;
  (void)cmi_getDbl(tr, "Env.AirDensity", 1.205, &env->rho, dg);
  if (!(env->rho >= 0.0)) cmi_entryError(tr, cmi_find(tr, "Env.AirDensity"), dg, "must be >= 0");
  cmiKind kind;
  if (cmi_getKind(tr, "Env.Wind.Kind", &kind, dg) == 1 && strcmp(kind.name, "none") != 0) {
    cmi_entryError(tr, cmi_find(tr, "Env.Wind.Kind"), dg,
                   "kind '%s' is not supported (supported: none)", kind.name);
  }
  env->wind = CMI_WIND_NONE;
  (void)cmi_getDbl(tr, "Env.Wind.Velocity", 0.0, &env->windVel, dg);
  (void)cmi_getDbl(tr, "Env.Wind.Angle", 0.0, &env->windAngle, dg);
  return dg->nerr == nerr ? 0 : -1;
}

void cmi_aeroEnvWind(const cmiAeroEnv* env, double wind[3]) {
  (void)env;                  /* "none" is the only kind */
  wind[0] = wind[1] = wind[2] = 0.0;
}
