/* test_diag.c - the diagnostics collector: format, limits, truncation */
#include <stdlib.h>

#include "diag.h"
#include "test.h"

static void format(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmi_error(&dg, "DemoCar", 212, "SuspF.Spring", "row %d has %d columns, expected %d", 3, 3, 2);
  cmi_error(&dg, "DemoCar", 0, "Body.mass", "missing required key");
  cmi_error(&dg, "DemoCar", 5, NULL, "no key");
  cmi_error(&dg, NULL, 0, NULL, "bare");
  cmi_warn(&dg, "f", 1, "k", "w");
  ENSURE_STR(cmi_diagText(&dg),
             "DemoCar:212: SuspF.Spring: row 3 has 3 columns, expected 2\n"
             "DemoCar: Body.mass: missing required key\n"
             "DemoCar:5: no key\n"
             "bare\n"
             "f:1: k: warning: w\n");
  ENSURE(dg.nerr == 4 && dg.nwarn == 1);
  cmi_diagFree(&dg);
  ENSURE_STR(cmi_diagText(&dg), "");
}

static void limits(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  for (int i = 0; i < CMI_DIAG_MAXMSG + 10; i++) cmi_error(&dg, "p", i + 1, "k", "m");
  ENSURE(dg.nerr == CMI_DIAG_MAXMSG + 10);
  ENSURE(dg.nmsg == CMI_DIAG_MAXMSG);
  cmi_diagFree(&dg);
  /* a path longer than the message buffer is cut, one line, still ends in '\n' */
  char* big = malloc(5000);
  ENSURE(big != NULL);
  memset(big, 'p', 4999);
  big[4999] = '\0';
  cmi_diagInit(&dg);
  cmi_error(&dg, big, 7, big, "%s", big);
  const char* t = cmi_diagText(&dg);
  size_t n = strlen(t);
  ENSURE(n > 1000 && n < 5000);
  ENSURE(t[n - 1] == '\n' && strchr(t, '\n') == t + n - 1);
  cmi_diagFree(&dg);
  free(big);
}

const cmtTest test_diag[] = {
    {"diag.format", format},
    {"diag.limits", limits},
    {NULL, NULL},
};
