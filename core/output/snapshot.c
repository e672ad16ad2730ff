/* snapshot.c - write the snapshot state file */
#include "snapshot.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

int cmo_snapshotWrite(const cmSim* s, const char* path, const char* testrun, char* err,
                      size_t nerr) {
  char tmp[4200];
  snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
  FILE* f = fopen(tmp, "w");
  if (!f) { snprintf(err, nerr, "%s: cannot write", path); return -1; }
  fprintf(f, "#INFOFILE1.1 (UTF-8) - Do not remove this line!\n");
  fprintf(f, "FileIdent = CarMaker-Snapshot 1\n");
  fprintf(f, "VhclStartCond.Kind = value\n");
  for (int i = 0; i < s->nstate; i++) {
    const cmStateVar* v = &s->state[i];
    fprintf(f, "%s =", v->name);
    for (int k = 0; k < v->n; k++) fprintf(f, "%s%.17g", k ? "\t" : " ", v->ptr[k]);
    fputc('\n', f);
  }
  fprintf(f, "Snapshot.Time = %.17g\n", s->time);
  fprintf(f, "Snapshot.CycleNo = %ld\n", s->cycle);
  if (testrun) fprintf(f, "TestRun = %s\n", testrun);
  int bad = ferror(f) != 0;
  if (fclose(f) != 0) bad = 1;
  if (bad || rename(tmp, path) != 0) {
    unlink(tmp);
    snprintf(err, nerr, "%s: cannot write", path);
    return -1;
  }
  return 0;
}
