/* tire_rt_read.c - the RT-Tire infofile reader (spec 10.3, tables of tireutil import) */
#include "tire_rt_read.h"

#include <string.h>
#include <strings.h>

#include "infofile_table.h"

typedef struct RTKey {
  const char* key;
  size_t off;
} RTKey;

#define RTK(name, field) {name, offsetof(cmTireRTPar, field)}
static const RTKey dblKeys[] = {
    RTK("muRoad", muRoad),
    RTK("KinRollRadius", kinRollRadius),
    RTK("NomRadius", nomRadius),
    RTK("NomWidth", nomWidth),
    RTK("RimRadius", rimRadius),
    RTK("AspectRatio", aspectRatio),
    RTK("FLoadMax", fLoadMax),
    RTK("Radial.Stiffness", radialStiffness),
    RTK("Radial.Damping", radialDamping),
    RTK("LongFrc.Length", lenLong),
    RTK("SideFrc.Length", lenSide),
    RTK("AlignTrq.Length", lenAlign),
    RTK("StandStill.cLong", ssCLong),
    RTK("StandStill.cSide", ssCSide),
    RTK("LongFrc.Stiffness", sclLong),
    RTK("SideFrc.Stiffness", sclSide),
    RTK("AlignTrq.Stiffness", sclAlign),
    RTK("InclinAngle2Alpha", inclin2Alpha),
    RTK("RollResist.Factor", rollFactor),
};
#undef RTK

static const char* const rollNames[] = {"none", "TrqLoad", "TrqVelocity", "FLoad",
                                        "FVelocity"};

static const char howto[] =
    "write the readable tables LongFrc.Data, SideFrc.Data, AlignTrq.Data into the tire file "
    "with 'tireutil import FILE.tdx' (from the tire's Tydex measurement)";

static int readTable(cmiFile* f, const char* key, cmuMapSec* m, int* has, cmiDiag* dg) {
  int rc = cmi_getMapSec(f, key, m, dg);
  *has = rc > 0;
  return rc;
}

int cmi_tireRTFromInfo(cmiFile* f, cmTireRTPar* p, cmTireRTCfg* cfg, cmiDiag* dg) {
  cm_tireRTDefaults(p);
  if (cfg) cm_tireRTCfgDefaults(cfg);
  int nerr = dg->nerr;
  cmiKind kind;
  if (cmi_getKind(f, "FileIdent", &kind, dg) < 0) return -1;
  if (strcmp(kind.name, "CarMaker-Tire-RTTire") != 0) {
    cmiEntry* e = cmi_find(f, "FileIdent");
    if (e) cmi_entryError(f, e, dg, "expected CarMaker-Tire-RTTire, got '%s'", kind.name);
    else cmi_error(dg, f->path, 0, "FileIdent", "missing required key");
    return -1;
  }
  if (kind.version[0] && strcmp(kind.version, "2") != 0 && strcmp(kind.version, "3") != 0)
    cmi_warn(dg, f->path, cmi_find(f, "FileIdent")->line, "FileIdent",
             "RT-Tire version %s is not 2 or 3; read as 3", kind.version);
  for (size_t i = 0; i < sizeof dblKeys / sizeof dblKeys[0]; i++) {
    double* v = (double*)(void*)((char*)p + dblKeys[i].off);
    cmi_getDbl(f, dblKeys[i].key, *v, v, dg);
  }
  const char* s = NULL;
  if (cmi_getStr(f, "Side", NULL, &s, dg) > 0) {
    if (strcasecmp(s, "left") == 0) p->side = CM_TIRE_LEFT;
    else if (strcasecmp(s, "right") == 0) p->side = CM_TIRE_RIGHT;
    else cmi_entryError(f, cmi_find(f, "Side"), dg, "expected left or right, got '%s'", s);
  }
  if (cmi_getStr(f, "RollResist.Kind", NULL, &s, dg) > 0 && s[0]) {
    int k = -1;
    for (int i = 0; i < (int)(sizeof rollNames / sizeof rollNames[0]); i++)
      if (strcasecmp(s, rollNames[i]) == 0) k = i;
    if (k < 0)
      cmi_entryError(f, cmi_find(f, "RollResist.Kind"), dg,
                     "expected none, TrqLoad, TrqVelocity, FLoad or FVelocity, got '%s'", s);
    else p->rollKind = k;
  }
  if (cfg) {
    cmi_getDbl(f, "vMinSlip", cfg->vMinSlip, &cfg->vMinSlip, dg);
    cmi_getDbl(f, "vMinAlpha", cfg->vMinAlpha, &cfg->vMinAlpha, dg);
  }
  readTable(f, "LongFrc.Data", &p->fx, &p->hasFx, dg);
  readTable(f, "SideFrc.Data", &p->fy, &p->hasFy, dg);
  readTable(f, "AlignTrq.Data", &p->mz, &p->hasMz, dg);
  if (dg->nerr > nerr) return -1;

  const char* bin = NULL;
  cmi_getStr(f, "BinFName", NULL, &bin, dg);
  if (!p->hasFx && !p->hasFy && !p->hasMz) {
    if (bin && bin[0])
      cmi_entryError(f, cmi_find(f, "BinFName"), dg,
                     "the binary RT-Tire characteristics '%s' are not supported (unpublished "
                     "format); %s", bin, howto);
    else
      cmi_error(dg, f->path, 0, NULL, "no RT-Tire characteristic tables; %s", howto);
    return -1;
  }
  static const char* const tab[] = {"LongFrc.Data (Fx = 0)", "SideFrc.Data (Fy = 0)",
                                    "AlignTrq.Data (Mz = 0)"};
  int has[3] = {p->hasFx, p->hasFy, p->hasMz};
  for (int i = 0; i < 3; i++)
    if (!has[i]) cmi_warn(dg, f->path, 0, NULL, "no table %s", tab[i]);

  const char* why = cm_tireRTCheck(p);
  if (why) {
    cmi_error(dg, f->path, 0, NULL, "%s", why);
    return -1;
  }
  return 0;
}

int cmi_tireRTReadMem(const char* path, const char* text, size_t n, cmTireRTPar* p,
                      cmTireRTCfg* cfg, cmiDiag* dg) {
  cm_tireRTDefaults(p);
  cmiFile* f = NULL;
  if (cmi_readMem(path, text, n, dg, &f) != 0) return -1;
  int rc = cmi_tireRTFromInfo(f, p, cfg, dg);
  cmi_free(f);
  return rc;
}

int cmi_tireRTLoad(const char* path, cmTireRTPar* p, cmTireRTCfg* cfg, cmiDiag* dg) {
  cm_tireRTDefaults(p);
  cmiFile* f = NULL;
  if (cmi_readFile(path, dg, &f) != 0) return -1;
  int rc = cmi_tireRTFromInfo(f, p, cfg, dg);
  cmi_free(f);
  return rc;
}
