/* test_outquant.c - OutputQuantities lists in both real formats */
#include <stdlib.h>

#include "outquant.h"
#include "test.h"

static const char* corpus(void) {
  const char* d = getenv("CMSIM_CORPUS");
  return d ? d : "../shared/corpus/carmaker";
}

/* a second, simple count: lines whose first non-blank character starts a name */
static int countNames(const char* path) {
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  char line[512];
  int n = 0;
  while (fgets(line, sizeof line, f)) {
    const char* p = line;
    while (*p == ' ' || *p == '\t' || *p == '\r') p++;
    if (*p && *p != '\n' && *p != '#') n++;
  }
  fclose(f);
  return n;
}

static void old_plain_list(void) {
  char p[1024];
  snprintf(p, sizeof p, "%s/thomaaf__Testing_R18/Data/Config/OutputQuantities", corpus());
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiOutSel s;
  ENSURE(cmi_readOutQuant(p, &s, &dg) == 0);
  ENSURE(s.npattern == countNames(p));
  ENSURE(s.npattern > 100);
  ENSURE_STR(s.pattern[s.npattern - 1], "Vhcl.sRoad");
  int glob = 0;
  for (int i = 0; i < s.npattern; i++) glob += strcmp(s.pattern[i], "Brake.pWB_*") == 0;
  ENSURE(glob == 1);
  ENSURE(s.dtout == 0);
  cmi_outSelFree(&s);
  cmi_diagFree(&dg);
}

static void new_format(void) {
  char p[1024];
  snprintf(p, sizeof p, "%s/IPG-Automotive-UK__Aslan-CarMaker/Data/Config/OutputQuantities", corpus());
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiOutSel s;
  ENSURE(cmi_readOutQuant(p, &s, &dg) == 0);
  ENSURE(s.npattern == countNames(p) - 8);   /* minus the 8 key lines (FileIdent, DStore.*) */
  ENSURE_STR(s.pattern[0], "AccelCtrl.ACC.DesiredAx");
  ENSURE_STR(s.format, "erg");
  ENSURE(s.dtout == 0.01);                    /* fast is empty: the step of "normal" */
  cmi_outSelFree(&s);
  cmi_diagFree(&dg);
}

static void bad_list(void) {
  char p[700];
  snprintf(p, sizeof p, "%s/badlist", cmt_tmpdir());
  FILE* f = fopen(p, "w");
  ENSURE(f != NULL);
  fputs("# list\nCar.v\nCar.ax # comment\n", f);
  fclose(f);
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiOutSel s;
  ENSURE(cmi_readOutQuant(p, &s, &dg) == 0);
  ENSURE(s.npattern == 2);
  ENSURE_STR(s.pattern[1], "Car.ax");
  cmi_outSelFree(&s);
  f = fopen(p, "w");
  ENSURE(f != NULL);
  fputs("FileIdent = CarMaker-OutputQuantities 1\nDStore.Quantities.normal:\n\tCar.v\n\tCar v\n", f);
  fclose(f);
  ENSURE(cmi_readOutQuant(p, &s, &dg) == -1);
  char want[800];
  snprintf(want, sizeof want, "%s:4: expected one quantity name or pattern, got 'Car v'\n", p);
  ENSURE_STR(cmi_diagText(&dg), want);
  cmi_diagFree(&dg);
}

const cmtTest test_outquant[] = {
    {"outquant.old_plain_list", old_plain_list},
    {"outquant.new_format", new_format},
    {"outquant.bad_list", bad_list},
    {NULL, NULL},
};
