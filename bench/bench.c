/* bench.c - "make bench": timings that are features, reported as medians.
 * Not part of "make test": wall times on shared machines are noisy; the
 * targets are checked by reading these numbers, never by a timed test. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "infofile.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmpd(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

#define NREP 31

/* median wall time of reading one file (open, read, parse, index, free) */
static void benchRead(const char* label, const char* path) {
  double t[NREP];
  long bytes = 0;
  int keys = 0;
  for (int r = 0; r < NREP; r++) {
    cmiDiag dg;
    cmi_diagInit(&dg);
    cmiFile* f;
    double t0 = now();
    int rc = cmi_readFile(path, &dg, &f);
    double t1 = now();
    if (rc != 0) {
      fprintf(stderr, "bench: %s: %s", path, cmi_diagText(&dg));
      cmi_diagFree(&dg);
      return;
    }
    bytes = (long)f->ntext;
    keys = f->ne;
    cmi_free(f);
    cmi_diagFree(&dg);
    t[r] = t1 - t0;
  }
  qsort(t, NREP, sizeof t[0], cmpd);
  printf("%-34s %8.3f ms median  (min %.3f, max %.3f; %ld bytes, %d entries, %d runs)\n", label,
         1e3 * t[NREP / 2], 1e3 * t[0], 1e3 * t[NREP - 1], bytes, keys, NREP);
}

int main(void) {
  const char* corpus = getenv("CMSIM_CORPUS");
  char path[4096];
  snprintf(path, sizeof path, "%s/Anonymous694__System_Identification/Data/Vehicle/"
           "ELF++_2019_r10_s80_n28_v8_original", corpus ? corpus : "../shared/corpus/carmaker");
  printf("cmsim bench (target: largest corpus vehicle file read in under 5 ms)\n");
  benchRead("infofile read, 226 KB vehicle", path);
  benchRead("infofile read, demo vehicle", "data/Vehicle/DemoCar");
  return 0;
}
