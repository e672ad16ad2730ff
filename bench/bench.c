/* bench.c - "make bench": timings that are features, reported as medians.
 * Not part of "make test": wall times on shared machines are noisy; the
 * targets are checked by reading these numbers, never by a timed test. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "infofile.h"
#include "output/output.h"
#include "sim.h"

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

/* the ERG writer: 100 Double quantities every 1 ms for 100 s simulated time */
static void benchWriter(const char* kind, int ergFloat) {
  enum { NCOL = 100, NROW = 100000, NREPW = 5 };
  static double v[NCOL];
  cmColumn cols[NCOL];
  char names[NCOL][16];
  for (int i = 0; i < NCOL; i++) {
    snprintf(names[i], sizeof names[i], i ? "Q.%d" : "Time", i);
    cols[i] = (cmColumn){names[i], "m", CM_QDOUBLE, &v[i]};
  }
  double t[NREPW];
  for (int r = 0; r < NREPW; r++) {
    char err[256];
    cmoWriter* w;
    cmoOptions opt = {ergFloat, "bench", 0.001, 0, NULL, 0, 0};
    if (cmo_open(&w, kind, "/tmp/cmsim-bench-writer", cols, NCOL, &opt, err, sizeof err) != 0) {
      fprintf(stderr, "bench: %s\n", err);
      return;
    }
    double t0 = now();
    for (int k = 0; k < NROW; k++) {
      v[0] = k * 0.001;
      for (int i = 1; i < NCOL; i++) v[i] = v[0] * i;
      cmo_row(w);
    }
    cmo_close(w, 1, NULL, err, sizeof err);
    t[r] = now() - t0;
  }
  qsort(t, NREPW, sizeof t[0], cmpd);
  printf("%-34s %8.1f ns per row (median of %d x %d rows; 10%% of a 2 us step = 200 ns)\n",
         ergFloat ? "ERG writer, 100 Double as Float" : (kind[0] == 'e' ? "ERG writer, 100 Double" : "CSV writer, 100 Double"),
         1e9 * t[NREPW / 2] / NROW, NREPW, NROW);
  remove("/tmp/cmsim-bench-writer.erg");
  remove("/tmp/cmsim-bench-writer.erg.info");
  remove("/tmp/cmsim-bench-writer.csv");
}

/* the step loop itself with no models: the fixed cost per cycle */
static void benchEmptyStep(void) {
  double t[NREP];
  for (int r = 0; r < 5; r++) {
    cmSimConfig cfg = {0.001, 1000.0, 0};
    char err[200];
    cmSim* s = cm_simNew(&cfg, err, sizeof err);
    if (!s || cm_simStart(s, err, sizeof err) != 0) return;
    double t0 = now();
    while (cm_simStep(s) == CM_SIM_RUNNING) {}
    t[r] = (now() - t0) / 1e6;
    cm_simFree(s);
  }
  qsort(t, 5, sizeof t[0], cmpd);
  printf("%-34s %8.1f ns per step (median of 5 x 1e6 steps)\n", "step loop, no models", 1e9 * t[2]);
}

int main(void) {
  const char* corpus = getenv("CMSIM_CORPUS");
  char path[4096];
  snprintf(path, sizeof path, "%s/Anonymous694__System_Identification/Data/Vehicle/"
           "ELF++_2019_r10_s80_n28_v8_original", corpus ? corpus : "../shared/corpus/carmaker");
  printf("cmsim bench (target: largest corpus vehicle file read in under 5 ms)\n");
  benchRead("infofile read, 226 KB vehicle", path);
  benchRead("infofile read, demo vehicle", "data/Vehicle/DemoCar");
  benchWriter("erg", 0);
  benchWriter("erg", 1);
  benchWriter("csv", 0);
  benchEmptyStep();
  return 0;
}
