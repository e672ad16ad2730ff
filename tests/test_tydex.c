/* test_tydex.c - the Tydex reader and the RT-Tire import (spec 10.3.2).
 *
 * Expected values are worked out by hand from the fixture text (units, channel
 * factor and offsets). The corpus import reads
 * ../shared/corpus/carmaker (CMSIM_CORPUS overrides). */
#include <stdlib.h>

#include "diag.h"
#include "infofile.h"
#include "test.h"
#include "tydex.h"

#define PI 3.14159265358979323846

static const char* corpusDir(void) {
  const char* d = getenv("CMSIM_CORPUS");
  return d && *d ? d : "../shared/corpus/carmaker";
}

/* columns: key 1-10, comment 11-40, unit 41-50, value 51- */
static const char small[] =
    "**HEADER\n"
    "!--------!-----------------------------!---------!---------!\n"
    "RELEASE   Release of TYDEX-Format                 1.3\n"
    "SUPPLIER  Data supplier                           Tire Data Set Generator\n"
    "**COMMENTS\n"
    "! first comment\n"
    "**CONSTANTS\n"
    "NOMWIDTH  Nominal section width of tyre mm        205\n"
    "ASPRATIO  Nominal aspect ratio          %         55\n"
    "RIMDIAME  Nominal rim diameter          inch      16\n"
    "PATHRADC  Path radius                   m         NOTAVAIL\n"
    "AMBITEMP  Ambient temperature           deg C     25\n"
    "**MODELPARAMETERS\n"
    "ITVS      Vertikale Reifenfeder                   250000\n"
    "ITVD      Vertikaler Reifendaempfer               3000.5\n"
    "**MEASURCHANNELS\n"
    "FZW       Vertical force                N         1         0\n"
    "SLIPANGL  Slip angle                    deg       1         0\n"
    "FYW       Lateral force                 N         2         10        5\n"
    "**MEASURDATA\n"
    "   2000.00      -4.00        1000.00\n"
    "   1000.00       2.00       NOTAVAIL\n"
    "**MEASURCHANNELS\n"
    "FZC       Wheel Load                    N         1\n"
    "LONGSLIP  Longslip                      %         1\n"
    "FXC       Longforce                     N         1\n"
    "**MEASURDATA\n"
    "   3000.00      10.00        2500.00\n"
    "   3000.00      -5.00       -1800.00\n"
    "   3000.00       0.00           0.00\n"
    "**END\n";

static int readText(const char* text, cmiTydex* t, cmiDiag* dg) {
  return cmi_tdxReadMem("mem.tdx", text, strlen(text), t, dg);
}

static void tdx_items(void) {
  cmiTydex t;
  cmiDiag dg;
  cmi_diagInit(&dg);
  int rc = readText(small, &t, &dg);
  ENSURE(rc == 0);
  ENSURE(dg.nerr == 0);
  const cmiTdxItem* it = cmi_tdxFind(&t, CMI_TDX_HEADER, "SUPPLIER");
  ENSURE(it != NULL);
  ENSURE_STR(it->value, "Tire Data Set Generator");
  ENSURE(!it->isnum);
  it = cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "NOMWIDTH");
  ENSURE(it && it->isnum && it->line == 8);
  ENSURE_STR(it->unit, "mm");
  ENSURE_NEAR(it->num, 0.205, 1e-15);
  it = cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "ASPRATIO");
  ENSURE(it && it->isnum);
  ENSURE_NEAR(it->num, 0.55, 1e-15);
  it = cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "RIMDIAME");
  ENSURE(it && it->isnum);
  ENSURE_NEAR(it->num, 16 * 0.0254, 1e-15);
  it = cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "PATHRADC");
  ENSURE(it && it->notavail && !it->isnum);
  /* "deg C" is a temperature, not an angle */
  it = cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "AMBITEMP");
  ENSURE(it && it->isnum);
  ENSURE_STR(it->unit, "deg C");
  ENSURE_NEAR(it->num, 25, 0);
  it = cmi_tdxFind(&t, CMI_TDX_MODELPARAMETERS, "ITVD");
  ENSURE(it && it->isnum);
  ENSURE_NEAR(it->num, 3000.5, 0);
  ENSURE(cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "ITVS") == NULL);
  ENSURE(t.ncomment == 1);
  ENSURE_STR(t.comment[0], "first comment");
  cmi_tdxFree(&t);
  cmi_diagFree(&dg);
}

static void tdx_channels(void) {
  cmiTydex t;
  cmiDiag dg;
  cmi_diagInit(&dg);
  ENSURE(readText(small, &t, &dg) == 0);
  ENSURE(t.nblock == 2);
  const cmiTdxBlock* b = &t.block[0];
  ENSURE(b->nch == 3 && b->nrow == 2);
  ENSURE(cmi_tdxChannel(b, "FYW") == 2);
  ENSURE_NEAR(b->ch[2].factor, 2, 0);
  ENSURE_NEAR(b->ch[2].offset1, 10, 0);
  ENSURE_NEAR(b->ch[2].offset2, 5, 0);
  ENSURE_NEAR(b->v[0], 2000, 0);
  ENSURE_NEAR(b->v[1], -4 * PI / 180, 1e-15);
  ENSURE_NEAR(b->v[2], 2 * (1000 + 10) + 5, 1e-12);   /* factor * (x + offset1) + offset2 */
  ENSURE(isnan(b->v[5]));                             /* NOTAVAIL */
  b = &t.block[1];
  ENSURE(b->nch == 3 && b->nrow == 3);
  ENSURE_STR(b->ch[1].key, "LONGSLIP");
  ENSURE_NEAR(b->ch[0].factor, 1, 0);                 /* offsets absent: 0 */
  ENSURE_NEAR(b->ch[0].offset1, 0, 0);
  ENSURE_NEAR(b->v[1], 0.10, 1e-15);                  /* 10 % */
  ENSURE_NEAR(b->v[4], -0.05, 1e-15);
  ENSURE_NEAR(b->v[5], -1800, 0);
  cmi_tdxFree(&t);
  cmi_diagFree(&dg);
}

/* one column off (as in some real files): the token belongs to the field it starts in */
static void tdx_offByOne(void) {
  static const char text[] =
      "**HEADER\n**CONSTANTS\n"
      "NOMWIDTH  Nominal section width of tyre  mm        195\n"
      "KROLRAD   kinematic roll radius          mm         280\n"
      "**END\n";
  cmiTydex t;
  cmiDiag dg;
  cmi_diagInit(&dg);
  ENSURE(readText(text, &t, &dg) == 0);
  const cmiTdxItem* it = cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "NOMWIDTH");
  ENSURE(it && it->isnum);
  ENSURE_STR(it->unit, "mm");
  ENSURE_NEAR(it->num, 0.195, 1e-15);
  it = cmi_tdxFind(&t, CMI_TDX_CONSTANTS, "KROLRAD");
  ENSURE(it && it->isnum);
  ENSURE_NEAR(it->num, 0.28, 1e-15);
  cmi_tdxFree(&t);
  cmi_diagFree(&dg);
}

static void expectError(const char* text, const char* msg) {
  cmiTydex t;
  cmiDiag dg;
  cmi_diagInit(&dg);
  int rc = readText(text, &t, &dg);
  if (rc != -1 || !strstr(cmi_diagText(&dg), msg))
    cmt_fail(__FILE__, __LINE__, "want '%s', got rc %d: %s", msg, rc, cmi_diagText(&dg));
  cmi_tdxFree(&t);
  cmi_diagFree(&dg);
}

static void tdx_errors(void) {
  static const char chans[] =
      "**HEADER\n**MEASURCHANNELS\n"
      "FZW       Vertical force                N         1         0\n"
      "SLIPANGL  Slip angle                    deg       1         0\n"
      "**MEASURDATA\n";
  char buf[1024];
  snprintf(buf, sizeof buf, "%s   100.0  1.5x\n**END\n", chans);
  expectError(buf, "mem.tdx:6: SLIPANGL: bad number '1.5x'");
  snprintf(buf, sizeof buf, "%s   100.0  1.5\n   200.0\n", chans);
  expectError(buf, "mem.tdx:7: 1 values, expected 2");
  snprintf(buf, sizeof buf, "%s   100.0  1.5\n", chans);
  expectError(buf, "mem.tdx:6: no **END: the file is truncated");
  expectError("**HEADER\n**MEASURDATA\n 1 2\n**END\n", "mem.tdx:2: **MEASURDATA without");
  expectError("hello\n**HEADER\n**END\n", "mem.tdx:1: text before the first section");
  snprintf(buf, sizeof buf, "%s", chans);
  buf[strlen("**HEADER\n**MEASURCHANNELS\nFZW       Vertical force                N         ")] =
      'x';
  expectError(buf, "FZW: bad factor 'x'");
}

/* write the import of t to a scratch file and open it as an infofile */
static cmiFile* importTo(const cmiTydex* t, const char* name, cmiDiag* dg) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", cmt_tmpdir(), name);
  FILE* fp = fopen(path, "w");
  if (!fp) return NULL;
  cmiTdxImport opt = {"x.tdx", "-if x.tdx -of x", "test"};
  int rc = cmi_tdxWriteRTTire(t, &opt, fp, dg, "x.tdx");
  fclose(fp);
  cmiFile* f = NULL;
  if (rc != 0 || cmi_readFile(path, dg, &f) != 0) return NULL;
  return f;
}

static void tdx_importSmall(void) {
  char text[4096];
  /* the dimensions and model parameters the writer needs */
  snprintf(text, sizeof text, "%s", small);
  char* end = strstr(text, "**MEASURCHANNELS");
  ENSURE(end != NULL);
  const char* extra =
      "KROLRAD   kinematic roll radius         mm        300\n"
      "OVALLDIA  Overall diameter              mm        632\n"
      "TYWHASSB  Tyre-wheel assembly                     REFSWRIGHT\n";
  char tail[4096];
  snprintf(tail, sizeof tail, "%s", end);
  snprintf(end, sizeof text - (size_t)(end - text), "**CONSTANTS\n%s%s", extra, tail);
  cmiTydex t;
  cmiDiag dg;
  cmi_diagInit(&dg);
  ENSURE(readText(text, &t, &dg) == 0);
  cmiFile* f = importTo(&t, "small.rt", &dg);
  cmi_tdxFree(&t);
  if (!f) cmt_fail(__FILE__, __LINE__, "import: %s", cmi_diagText(&dg));
  ENSURE(f != NULL);
  const char* s;
  double v;
  ENSURE(cmi_getStr(f, "FileIdent", "", &s, &dg) == 1);
  ENSURE_STR(s, "CarMaker-Tire-RTTire 3");
  ENSURE(cmi_getStr(f, "Side", "", &s, &dg) == 1);
  ENSURE_STR(s, "right");
  ENSURE(cmi_getDbl(f, "Radial.Stiffness", 0, &v, &dg) == 1);
  ENSURE_NEAR(v, 250000, 0);
  ENSURE(cmi_getDbl(f, "Radial.Damping", 0, &v, &dg) == 1);
  ENSURE_NEAR(v, 3000.5, 0);
  ENSURE(cmi_getDbl(f, "KinRollRadius", 0, &v, &dg) == 1);
  ENSURE_NEAR(v, 0.3, 1e-12);
  ENSURE(cmi_getDbl(f, "NomRadius", 0, &v, &dg) == 1);
  ENSURE_NEAR(v, 0.316, 1e-12);
  ENSURE(cmi_getDbl(f, "FLoadMax", 0, &v, &dg) == 1);
  ENSURE_NEAR(v, 3000, 0);
  ENSURE(!cmi_has(f, "LongFrc.Length"));                /* no ITRLLO in the fixture */
  cmiTable tab;
  ENSURE(cmi_getTable(f, "LongFrc.Data", 3, &tab, &dg) == 1);
  /* sorted by Fz then kappa */
  ENSURE(tab.nrow == 3);
  ENSURE_NEAR(tab.v[1], -0.05, 1e-12);
  ENSURE_NEAR(tab.v[2], -1800, 0);
  ENSURE_NEAR(tab.v[4], 0, 0);
  ENSURE_NEAR(tab.v[7], 0.1, 1e-12);
  ENSURE_NEAR(tab.v[8], 2500, 0);
  cmi_tableFree(&tab);
  /* the NOTAVAIL row is left out */
  ENSURE(cmi_getTable(f, "SideFrc.Data", 3, &tab, &dg) == 1);
  ENSURE(tab.nrow == 1);
  ENSURE_NEAR(tab.v[0], 2000, 0);
  ENSURE_NEAR(tab.v[1], -4 * PI / 180, 1e-9);
  ENSURE_NEAR(tab.v[2], 2025, 1e-9);
  cmi_tableFree(&tab);
  ENSURE(!cmi_has(f, "AlignTrq.Data"));
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void tdx_importCorpus(void) {
  char path[1024];
  snprintf(path, sizeof path,
           "%s/SDS-RC-FEE-CTU-in-Prague__FormulaCarMaker/eForce_Formula/Data/Tire/Examples/"
           "RT_195_65R15_p2.50.tdx",
           corpusDir());
  FILE* probe = fopen(path, "r");
  if (!probe) return;                    /* corpus not present: nothing to compare */
  fclose(probe);
  cmiTydex t;
  cmiDiag dg;
  cmi_diagInit(&dg);
  ENSURE(cmi_tdxReadFile(path, &t, &dg) == 0);
  ENSURE(t.nblock == 1 && t.block[0].nrow == 36 && t.block[0].nch == 4);
  cmiFile* f = importTo(&t, "rt195.rt", &dg);
  cmi_tdxFree(&t);
  if (!f) cmt_fail(__FILE__, __LINE__, "import: %s", cmi_diagText(&dg));
  ENSURE(f != NULL);
  /* the values typed in the .tdx (ITVS 367240.1, KROLRAD 308 mm, OVALLDIA 635 mm, ...) */
  static const struct {
    const char* key;
    double v;
  } want[] = {
      {"Radial.Stiffness", 367240.1}, {"Radial.Damping", 4508.5}, {"LongFrc.Length", 0.05},
      {"SideFrc.Length", 0.1},        {"StandStill.cLong", 0.01}, {"StandStill.cSide", 0.2},
      {"RollResist.Factor", 0.0214},  {"KinRollRadius", 0.308},   {"NomRadius", 0.3175},
      {"NomWidth", 0.195},            {"AspectRatio", 0.65},      {"FLoadMax", 5720},
      {"muRoad", 1},
  };
  for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
    double v = -1;
    ENSURE(cmi_getDbl(f, want[i].key, -1, &v, &dg) == 1);
    if (fabs(v - want[i].v) > 1e-12 * fabs(want[i].v))
      cmt_fail(__FILE__, __LINE__, "%s = %.17g, want %.17g", want[i].key, v, want[i].v);
  }
  const char* s;
  ENSURE(cmi_getStr(f, "RollResist.Kind", "", &s, &dg) == 1);
  ENSURE_STR(s, "TrqLoad");
  cmiTable tab;
  ENSURE(cmi_getTable(f, "SideFrc.Data", 3, &tab, &dg) == 1);
  ENSURE(tab.nrow == 36);
  ENSURE_NEAR(tab.v[0], 1430, 0);                  /* first row: 1430 N, -12 deg, 1713.77 N */
  ENSURE_NEAR(tab.v[1], -12 * PI / 180, 1e-9);
  ENSURE_NEAR(tab.v[2], 1713.77, 1e-9);
  cmi_tableFree(&tab);
  ENSURE(cmi_getTable(f, "AlignTrq.Data", 3, &tab, &dg) == 1);
  ENSURE(tab.nrow == 36);
  ENSURE_NEAR(tab.v[3 * 35 + 2], -28.22, 1e-9);    /* last: 5720 N, 12 deg, -28.22 Nm */
  cmi_tableFree(&tab);
  ENSURE(!cmi_has(f, "LongFrc.Data"));
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* every corpus .tdx imports (list as of the corpus copy, FORMATS.md d.6) */
static void tdx_corpusAll(void) {
  static const char* const files[] = {
      "bjornwilliam__TV_2016_Matlab/Data/Tire/Examples/TUTO_TYDEX_TEST.tdx",
      "shashiRS__FFL_CL_simulation/mf_sil/contrib/vCUS-Phen-Mod/vCUS_Phys_CM/Data/Tire/"
      "IPG_RT_Tire/RT_215_55R17_p2.20.tdx",
      "SDS-RC-FEE-CTU-in-Prague__FormulaCarMaker/eForce_Formula/Data/Tire/FS_205_40R10_Lagg.tdx",
      "SDS-RC-FEE-CTU-in-Prague__FormulaCarMaker/eForce_Formula/Data/Tire/"
      "FS_205_40R10_TYDEX.tdx",
      "MallikarjunGM__Submission_IPG/Data/Tire/80_BajaNitkRacing.tdx",
  };
  for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", corpusDir(), files[i]);
    FILE* probe = fopen(path, "r");
    if (!probe) continue;
    fclose(probe);
    cmiTydex t;
    cmiDiag dg;
    cmi_diagInit(&dg);
    int rc = cmi_tdxReadFile(path, &t, &dg);
    cmiFile* f = rc == 0 ? importTo(&t, "corpus.rt", &dg) : NULL;
    if (!f) cmt_fail(__FILE__, __LINE__, "%s: %s", files[i], cmi_diagText(&dg));
    if (f && i == 2) {
      /* the file with two channel blocks: Fx over LONGSLIP in %, first row 400 N, -80 % */
      cmiTable tab;
      if (cmi_getTable(f, "LongFrc.Data", 3, &tab, &dg) != 1 || tab.nrow < 1 ||
          fabs(tab.v[1] + 0.8) > 1e-12 || fabs(tab.v[2] + 450) > 1e-9)
        cmt_fail(__FILE__, __LINE__, "Lagg LongFrc.Data");
      else
        cmi_tableFree(&tab);
    }
    cmi_free(f);
    cmi_tdxFree(&t);
    cmi_diagFree(&dg);
  }
}

const cmtTest test_tydex[] = {
    {"tydex.items", tdx_items},
    {"tydex.channels", tdx_channels},
    {"tydex.off_by_one", tdx_offByOne},
    {"tydex.errors", tdx_errors},
    {"tydex.import_small", tdx_importSmall},
    {"tydex.import_corpus", tdx_importCorpus},
    {"tydex.corpus_all", tdx_corpusAll},
    {NULL, NULL},
};
