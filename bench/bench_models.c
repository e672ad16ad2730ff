/* bench_models.c - "make bench": the demo run as a whole and the models one call at a
 * time (MF 5.2, road query, HydESP, vehicle right-hand side, loading the demo project).
 * Every figure is the median of several repetitions; each repetition times a loop of
 * many calls, so the clock reads do not count. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>

#include "brake/brake.h"
#include "build_car.h"
#include "drivman/dm_inputs.h"
#include "drivman/drivman.h"
#include "infofile.h"
#include "project.h"
#include "read_brake.h"
#include "read_drivman.h"
#include "road/road.h"
#include "sim.h"
#include "tir.h"
#include "tire/tire_mf52.h"
#include "util/fastmath.h"

void bench_models(void);

static double wall(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmpdbl(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static double median(double* t, int n) {
  qsort(t, (size_t)n, sizeof t[0], cmpdbl);
  return t[n / 2];
}

#define MREP 9                /* repetitions of each timed loop */
static volatile double sink;  /* results go here so no loop is optimized away */

/* ------------------------------------------------------------------ the demo run */

/* one "cmsim run" as a subprocess: 0 and the process wall time and the loop time
 * cmsim reports ("N steps in X s"); -1 if it failed */
static int runCmsim(const char* cmsim, const char* run, const char* extra, double* tproc,
                    double* tloop, long* steps) {
  char cmd[1024];
  snprintf(cmd, sizeof cmd, "%s run --quiet -o /tmp/cmsim-bench-run %s %s 2>&1", cmsim, extra,
           run);
  double t0 = wall();
  FILE* p = popen(cmd, "r");
  if (!p) return -1;
  char line[1024];
  int ok = 0;
  while (fgets(line, sizeof line, p)) {
    const char* s = strstr(line, " steps in ");
    const char* c = strstr(line, "completed at t = ");
    if (s && c) {
      const char* q = s;
      while (q > line && q[-1] != ' ') q--;
      *steps = strtol(q, NULL, 10);
      *tloop = strtod(s + 10, NULL);
      ok = 1;
    }
  }
  int st = pclose(p);
  *tproc = wall() - t0;
  return ok && WIFEXITED(st) && WEXITSTATUS(st) == 0 ? 0 : -1;
}

/* a demo TestRun: startup, whole process, per step; target: "2 us, 500x" */
static void benchRun(const char* run, const char* target) {
  const char* cmsim = getenv("CMSIM");
  if (!cmsim) cmsim = "bin/cmsim";
  enum { NR = 7, NS = 11 };
  double tp[NR], tl[NR], ts[NS], tsl[NS];
  long steps = 0, s1 = 0;
  char label[64];
  for (int r = 0; r < NS; r++)
    if (runCmsim(cmsim, run, "--tend 0.001", &ts[r], &tsl[r], &s1) < 0) {
      fprintf(stderr, "bench: %s run --tend 0.001 %s failed\n", cmsim, run);
      return;
    }
  for (int r = 0; r < NR; r++)
    if (runCmsim(cmsim, run, "", &tp[r], &tl[r], &steps) < 0 || steps <= 1) {
      fprintf(stderr, "bench: %s run %s failed\n", cmsim, run);
      return;
    }
  double start = median(ts, NS), proc = median(tp, NR), loop = median(tl, NR);
  double tsim = 0.001 * (double)steps;
  snprintf(label, sizeof label, "%s startup (--tend 0.001)", run);
  printf("%-34s %8.1f ms median, process start to first step and exit (of %d runs)\n", label,
         1e3 * start, NS);
  snprintf(label, sizeof label, "%s %.0f s, dt 1 ms, 100 Hz out", run, tsim);
  printf("%-34s %8.1f ms median, whole process (of %d runs): %.0fx real time\n", label,
         1e3 * proc, NR, tsim / proc);
  snprintf(label, sizeof label, "%s per step", run);
  printf("%-34s %8.2f us per step, (whole - startup) / steps: %.0fx real time"
         " (target %s)\n", label, 1e6 * (proc - start) / (double)(steps - 1),
         tsim / (proc - start), target);
  snprintf(label, sizeof label, "%s step loop", run);
  printf("%-34s %8.2f us per step, the step loop as cmsim reports it: %.0fx real time\n", label,
         1e6 * loop / (double)steps, tsim / loop);
}

/* DemoCar on a 60 s run at 1 ms (issue #6): DemoCurve (speed control and the lateral
 * driver through a 90 deg turn) held for 60 s */
static void benchLong(void) {
  const char* cmsim = getenv("CMSIM");
  if (!cmsim) cmsim = "bin/cmsim";
  enum { N60 = 5 };
  double t60[N60], l60[N60];
  long s60 = 0;
  for (int r = 0; r < N60; r++)
    if (runCmsim(cmsim, "DemoCurve", "-D DrivMan.0.TimeLimit=60", &t60[r], &l60[r], &s60) < 0 ||
        s60 < 60000) {
      fprintf(stderr, "bench: %s run -D DrivMan.0.TimeLimit=60 DemoCurve failed\n", cmsim);
      return;
    }
  double p60 = median(t60, N60), lp60 = median(l60, N60);
  printf("%-34s %8.1f ms median, whole process (of %d runs): %.0fx real time; step loop "
         "%.2f us per step (%.0fx)\n", "DemoCar 60 s (DemoCurve), dt 1 ms", 1e3 * p60, N60,
         60.0 / p60, 1e6 * lp60 / (double)s60, 60.0 / lp60);
}

static void benchDemoRun(void) {
  benchRun("DemoRun", "2 us, 500x");
  benchRun("DM_DLC", "2 us, 500x");             /* the double lane change with the driver (#13) */
  benchLong();
  benchRun("DM_HydESPBrake", "3.3 us, 300x");   /* the HydESP car braking (issue #13) */
  benchRun("DemoTrailerLC", "3.3 us, 300x");    /* car with trailer (issue #13) */
}

/* -------------------------------------------------------------------- MF 5.2 */

/* the elementary functions of util/fastmath.h against libm's, one call on arguments spread
 * like the MF curve arguments (|x| from 1e-3 to 3, both signs; 92 % of the atan arguments of
 * DM_DLC are below 1/4) */
enum { FM_N = 1024, FM_CALL = 2000000 };
static double fmArg[FM_N];

#define FM_TIME(label, expr)                                            \
  do {                                                                  \
    double tt[MREP];                                                    \
    for (int r = 0; r < MREP; r++) {                                    \
      double acc = 0, t0 = wall();                                      \
      for (int k = 0; k < FM_CALL; k++) {                               \
        double x = fmArg[k & (FM_N - 1)];                               \
        acc += (expr);                                                  \
      }                                                                 \
      tt[r] = (wall() - t0) / FM_CALL;                                  \
      sink = acc;                                                       \
    }                                                                   \
    printf("%-34s %8.1f ns per call (median of %d x %d)\n", label,     \
           1e9 * median(tt, MREP), MREP, FM_CALL);                      \
  } while (0)

static void benchFastmath(void) {
  for (int i = 0; i < FM_N; i++)
    fmArg[i] = (i & 1 ? -1 : 1) * 1e-3 * pow(3000, (double)((i * 37) % FM_N) / FM_N);
  FM_TIME("atan (libm)", atan(x));
  FM_TIME("cmu_atan (fastmath.h)", cmu_atan(x));
  FM_TIME("cos (libm)", cos(x));
  FM_TIME("cmu_cos (fastmath.h)", cmu_cos(x));
  FM_TIME("sin (libm)", sin(x));
  FM_TIME("cmu_sin (fastmath.h)", cmu_sin(x));
  FM_TIME("tan (libm)", tan(x));
  FM_TIME("cmu_tan (fastmath.h)", cmu_tan(x));
}

static void benchTire(void) {
  cmTireMF52Coef c;
  cmTireMF52Cfg cfg;
  cmiDiag dg;
  cmi_diagInit(&dg);
  const char* path = "data/Tire/MagicFormula52_Paramerters.tir";
  if (cmi_tirLoad(path, &c, &cfg, &dg) != 0) {
    fprintf(stderr, "bench: %s: %s", path, cmi_diagText(&dg));
    cmi_diagFree(&dg);
    return;
  }
  cmi_diagFree(&dg);
  cfg.transient = 1;
  /* 64 operating points of combined slip around the demo run's: 20 m/s, kappa up to
   * +-5 %, alpha up to +-5 deg, load 2.5 .. 5.5 kN, camber +-1 deg */
  enum { NP = 64, NCALL = 200000 };
  cmTireIn in[NP];
  double re = cm_tireMF52Re(&c, 4000);
  for (int i = 0; i < NP; i++) {
    double ph = 2 * 3.14159265358979 * i / NP;
    double kappa = 0.05 * sin(ph), alpha = 0.087 * cos(3 * ph);
    in[i] = (cmTireIn){{20, 20 * tan(alpha), 0}, 20 * (1 + kappa) / re, 4000 + 1500 * sin(2 * ph),
                       0.017 * cos(ph), 1, 0.001};
  }
  double t[MREP], tss[MREP], tb[MREP], tb1[MREP], tb2[MREP];
  for (int r = 0; r < MREP; r++) {
    cmTireMF52 tire;
    cm_tireMF52Init(&tire, &c, &cfg);
    cmTireOut o;
    double acc = 0, t0 = wall();
    for (int k = 0; k < NCALL; k++) {
      cm_tireMF52Eval(&tire, &in[k & (NP - 1)], &o);
      acc += o.F[0];
    }
    t[r] = (wall() - t0) / NCALL;
    /* the same points four at a time through one batch (the car's four wheels) */
    cmTireMF52 tb4[4];
    for (int j = 0; j < 4; j++) cm_tireMF52Init(&tb4[j], &c, &cfg);
    cmTireMF52* const tp[4] = {&tb4[0], &tb4[1], &tb4[2], &tb4[3]};
    cmTireMF52Batch batch;
    cm_tireMF52BatchInit(&batch, tp, 4);
    cmTireOut o4[4];
    t0 = wall();
    for (int k = 0; k < NCALL / 4; k++) {
      cm_tireMF52BatchEval(&batch, 0xfu, &in[(4 * k) & (NP - 4)], o4);
      acc += o4[0].F[0] + o4[3].F[0];
    }
    tb[r] = (wall() - t0) / NCALL;   /* per tire */
    /* the baseline (SSE2) kernel, for the gain of the AVX2 clone */
    t0 = wall();
    for (int k = 0; k < NCALL / 4; k++) {
      cm_tireMF52BatchEvalIsa(&batch, 0xfu, &in[(4 * k) & (NP - 4)], o4, 1);
      acc += o4[0].F[0] + o4[3].F[0];
    }
    tb1[r] = (wall() - t0) / NCALL;
    /* two tires (the trailer's axle): the paired kernel */
    cmTireMF52Batch batch2;
    cm_tireMF52BatchInit(&batch2, tp, 2);
    t0 = wall();
    for (int k = 0; k < NCALL / 2; k++) {
      cm_tireMF52BatchEval(&batch2, 0x3u, &in[(2 * k) & (NP - 2)], o4);
      acc += o4[0].F[0] + o4[1].F[0];
    }
    tb2[r] = (wall() - t0) / NCALL;   /* per tire */
    cmTireMF52Point pt = {0.03, 0.05, 0.0, 4000, 1, 20, 20.6};
    t0 = wall();
    for (int k = 0; k < NCALL; k++) {
      pt.alpha = 0.05 * (double)(k & 63) / 63.0;
      cm_tireMF52Steady(&c, &pt, &o);
      acc += o.F[1];
    }
    tss[r] = (wall() - t0) / NCALL;
    sink = acc;
  }
  printf("%-34s %8.1f ns per call (median of %d x %d; target < 1000 ns)\n",
         "MF 5.2 combined slip + transient", 1e9 * median(t, MREP), MREP, NCALL);
#if defined(__AVX2__)
  const char* isa = "the whole build is AVX2 (ARCH)";     /* one copy of the kernel */
  const char* base = "MF 5.2 batch of 4, isa 1 (AVX2 too)";
#else
  const char* isa = cm_tireMF52HaveAvx2() ? "AVX2 clone in use" : "AVX2 clone not available";
  const char* base = "MF 5.2 batch of 4, SSE2 kernel";
#endif
  printf("%-34s %8.1f ns per tire (median of %d x %d; %s)\n", "MF 5.2 batch of 4 (BatchEval)",
         1e9 * median(tb, MREP), MREP, NCALL, isa);
  printf("%-34s %8.1f ns per tire (median of %d x %d)\n", base, 1e9 * median(tb1, MREP), MREP,
         NCALL);
  printf("%-34s %8.1f ns per tire (median of %d x %d)\n", "MF 5.2 batch of 2 (paired kernel)",
         1e9 * median(tb2, MREP), MREP, NCALL);
  printf("%-34s %8.1f ns per call (median of %d x %d)\n", "MF 5.2 steady state only",
         1e9 * median(tss, MREP), MREP, NCALL);
}

/* ---------------------------------------------------------------------- road */

static cmRoadSeg segArc(double radius, double angle) {
  cmRoadSeg d = cm_roadSegDefault(0.0);
  d.kind = CMR_ARC;
  d.radius = radius;
  d.angle = angle;
  return d;
}

static cmRoadSeg segClothoid(double len, double k0, double k1) {
  cmRoadSeg d = cm_roadSegDefault(len);
  d.kind = CMR_CLOTHOID;
  d.k0 = k0;
  d.k1 = k1;
  return d;
}

static void benchRoad(void) {
  const double deg = 3.14159265358979 / 180;
  cmRoadSeg seg[20];
  for (int i = 0; i < 20; i++) {
    switch (i % 4) {
    case 0: seg[i] = cm_roadSegDefault(50.0 + i); break;
    case 1: seg[i] = segClothoid(30.0, 0.0, 0.02); break;
    case 2: seg[i] = segArc(50.0, (i % 8 == 2 ? 1 : -1) * 40 * deg); break;
    default: seg[i] = segClothoid(30.0, 0.02, 0.0); break;
    }
    if (i % 4 == 3 && i % 8 == 7) seg[i] = segClothoid(30.0, -0.02, 0.0);
    if (i % 8 == 5) seg[i] = segClothoid(30.0, 0.0, -0.02);
  }
  cmRoad* road = NULL;
  char msg[200];
  if (cm_roadBuild(seg, 20, NULL, -1.0, &road, msg, sizeof msg) < 0) {
    fprintf(stderr, "bench: road: %s\n", msg);
    return;
  }
  /* a wheel at 30 m/s sampled every 1 ms, 0.8 m left of the centerline, over the road */
  enum { NPT = 4096, NCALL = 400000 };
  static double px[NPT], py[NPT];
  double len = cm_roadLength(road);
  for (int i = 0; i < NPT; i++)
    cm_roadPoint(road, fmod(0.03 * i * (len / (0.03 * NPT)), len), 0.8, &px[i], &py[i], NULL,
                 NULL, NULL);
  double t[MREP], tn[MREP], tsurf[MREP];
  for (int r = 0; r < MREP; r++) {
    int hint = 0;
    double s, tt, acc = 0, t0 = wall();
    for (int k = 0; k < NCALL; k++) {
      cm_roadToST(road, px[k & (NPT - 1)], py[k & (NPT - 1)], &s, &tt, &hint);
      acc += s;
    }
    t[r] = (wall() - t0) / NCALL;
    t0 = wall();
    for (int k = 0; k < NCALL / 10; k++) {
      cm_roadToST(road, px[k & (NPT - 1)], py[k & (NPT - 1)], &s, &tt, NULL);
      acc += s;
    }
    tn[r] = (wall() - t0) / (NCALL / 10);
    hint = 0;
    t0 = wall();
    for (int k = 0; k < NCALL; k++) {
      double z, nrm[3], mu;
      cm_roadSurface(road, px[k & (NPT - 1)], py[k & (NPT - 1)], &z, nrm, &mu, &hint);
      acc += z;
    }
    tsurf[r] = (wall() - t0) / NCALL;
    sink = acc;
  }
  /* the same with 20 road obstacles (5 of each Appendix E kind) spread along the road,
   * the wheel's track crossing all of them */
  cmRoadObst ob[20];
  memset(ob, 0, sizeof ob);
  for (int i = 0; i < 20; i++) {
    cmRoadObst* o = &ob[i];
    o->kind = i % 4;
    o->dist = len * (i + 0.5) / 20;
    o->offset = 0.8;
    o->height = 0.05;
    o->fric = 0.8;
    o->r0 = 0.6, o->rh = 0.3;
    o->width = 1.0, o->l0 = 0.3, o->l1 = 0.4, o->l2 = 0.3;
    o->nper = 4, o->plen = 1.5;
    o->rs0 = 1.5, o->rt0 = 1.0, o->rsh = 0.6, o->rth = 0.4;
  }
  double tobst[MREP];
  if (cm_roadSetObstacles(road, ob, 20, NULL, msg, sizeof msg) == 0) {
    for (int r = 0; r < MREP; r++) {
      int hint = 0;
      double acc = 0, t0 = wall();
      for (int k = 0; k < NCALL; k++) {
        double z, nrm[3], mu;
        cm_roadSurface(road, px[k & (NPT - 1)], py[k & (NPT - 1)], &z, nrm, &mu, &hint);
        acc += z;
      }
      tobst[r] = (wall() - t0) / NCALL;
      sink = acc;
    }
  } else {
    fprintf(stderr, "bench: road obstacles: %s\n", msg);
    for (int r = 0; r < MREP; r++) tobst[r] = 0;
  }
  printf("%-34s %8.1f ns per call (median of %d x %d; 20 segments, %.0f m)\n",
         "road cm_roadToST with hint", 1e9 * median(t, MREP), MREP, NCALL, len);
  printf("%-34s %8.1f ns per call\n", "road cm_roadToST without hint", 1e9 * median(tn, MREP));
  printf("%-34s %8.1f ns per call\n", "road cm_roadSurface with hint", 1e9 * median(tsurf, MREP));
  printf("%-34s %8.1f ns per call (20 obstacles)\n", "road cm_roadSurface + obstacles",
         1e9 * median(tobst, MREP));
  cm_roadFree(road);
}

/* -------------------------------------------------------------------- brakes */

/* median ns per cm_brakeCalc over a 2 s pedal cycle (apply, hold, release); with abs
 * set, the FL inlet and outlet valves cycle at 10 Hz and the pump runs (ABS-like) */
static double brakeLoop(cmBrake* b, int abs) {
  enum { NCALL = 20000 };
  double t[MREP];
  for (int r = 0; r < MREP; r++) {
    tBrakeIF bif;
    cm_brakeIFInit(&bif);
    double acc = 0, t0 = wall();
    for (int k = 0; k < NCALL; k++) {
      int ph = k % 2000;
      bif.Pedal = ph < 300 ? ph / 600.0 : ph < 1200 ? 0.5 : ph < 1500 ? (1500 - ph) / 600.0 : 0;
      if (abs) {
        int on = (k / 50) & 1;
        bif.V[0] = on;
        bif.V[4] = on;
        bif.PumpIsOn = 1;
      }
      if (cm_brakeCalc(b, &bif, 0.001) < 0) return -1;
      acc += bif.Trq_tot[0];
    }
    t[r] = (wall() - t0) / NCALL;
    sink = acc;
  }
  return median(t, MREP);
}

static void benchBrake(void) {
  cmBrake b;
  memset(&b, 0, sizeof b);
  for (int k = 0; k < 4; k++) b.amplify[k] = 1.0;
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  cmBrakeHydPar p;
  char msg[200];
  /* the demo parameter set, also the one of tests/test_brake.c */
  int rc = cmi_readFile(CMSIM_DATADIR "/Misc/HydESP_Demo", &dg, &f);
  if (rc == 0) rc = cmi_brakeHydRead(f, &p, &dg);
  if (rc != 0) fprintf(stderr, "bench: HydESP: %s", cmi_diagText(&dg));
  cmi_free(f);
  cmi_diagFree(&dg);
  if (rc == 0) {
    b.hyd = calloc(1, sizeof *b.hyd);
    if (!b.hyd || cm_brakeHydInit(b.hyd, &p, msg, sizeof msg) < 0) rc = -1;
  }
  if (rc == 0) {
    b.kind = CMB_HYDESP;
    double t0 = brakeLoop(&b, 0), t1 = brakeLoop(&b, 1);
    printf("%-34s %8.1f ns per step (median of %d x 20000; pedal apply/hold/release; "
           "data/Misc/HydESP_Demo)\n", "HydESP step", 1e9 * t0, MREP);
    printf("%-34s %8.1f ns per step (FL valves cycling at 10 Hz, pump on)\n",
           "HydESP step, ABS-like", 1e9 * t1);
  } else {
    fprintf(stderr, "bench: HydESP could not be set up\n");
  }
  cm_brakeFree(&b);
  memset(&b, 0, sizeof b);
  for (int k = 0; k < 4; k++) b.amplify[k] = 1.0;
  cmBrakePDPar pd;
  cm_brakePDParDefaults(&pd);
  pd.tResp = 0.02;
  pd.tBuildUp = 0.05;
  b.pd = calloc(1, sizeof *b.pd);
  if (b.pd && cm_brakePDInit(b.pd, &pd, msg, sizeof msg) == 0) {
    b.kind = CMB_PRESDISTRIB;
    printf("%-34s %8.1f ns per step (dead time 20 ms, build-up 50 ms)\n", "PresDistrib step",
           1e9 * brakeLoop(&b, 0));
  }
  cm_brakeFree(&b);
}

/* ------------------------------------------- the demo project: load, build, RHS */

static const double* quantPtr(cmSim* s, const char* name) {
  cmColumn col;
  int i = cm_dictFind(cm_simDict(s), name);
  if (i < 0 || cm_dictColumn(cm_simDict(s), i, &col) != 0 || col.type != CM_QDOUBLE) return NULL;
  return col.ptr;
}

typedef struct Demo {
  cmiProject proj;
  cmiFile *tr, *veh;
  cmSim* sim;
  cmCar* car;
  double tread, tcar, tstart;
} Demo;

static void demoFree(Demo* d) {
  cm_simFree(d->sim);
  cmi_free(d->tr);
  cmi_free(d->veh);
  memset(d, 0, sizeof *d);
}

/* read DemoRun and DemoCar, build DrivMan and the car, start (settle) the run */
static int demoBuild(Demo* d) {
  memset(d, 0, sizeof *d);
  char err[600], path[CMI_PATHMAX], tried[4096];
  cmiDiag dg;
  cmi_diagInit(&dg);
  int bad = 0;
  cmDrivMan* dm = NULL;
  double t0 = wall();
  if (cmi_projInit(&d->proj, ".", NULL, NULL, err, sizeof err) < 0 ||
      cmi_resolve(&d->proj, "TestRun", "DemoRun", path, sizeof path, tried, sizeof tried) < 0 ||
      cmi_readFile(path, &dg, &d->tr) < 0 ||
      cmi_resolve(&d->proj, "Vehicle", "DemoCar", path, sizeof path, tried, sizeof tried) < 0 ||
      cmi_readFile(path, &dg, &d->veh) < 0)
    bad = 1;
  double t1 = wall();
  if (!bad && cmi_buildCar(d->veh, d->tr, &d->proj, NULL, 0.001, &d->car, &dg) < 0) bad = 1;
  if (!bad && cmi_buildDrivMan(d->tr, &dm, &dg) < 0) bad = 1;
  double t2 = wall();
  cmSimConfig cfg = {0.001, 20.0, 0};
  if (!bad && !(d->sim = cm_simNew(&cfg, err, sizeof err))) bad = 1;
  if (!bad && cm_simAddInstance(d->sim, &cm_familyDrivMan, &cm_kindDrivMan, dm, "", err,
                                sizeof err) < 0) {
    dm = NULL;
    bad = 1;
  }
  if (!bad && cm_simAddInstance(d->sim, &cm_familyVehicle, &cm_kindCar, d->car, "", err,
                                sizeof err) < 0)
    bad = 1;
  if (!bad) {                 /* the DrivMan inputs of the car, as cli/cli_run.c binds them */
    d->car->dmSteerAng = quantPtr(d->sim, "DM.Steer.Ang");
    d->car->dmBrake = quantPtr(d->sim, "DM.Brake");
    d->car->dmBrakePark = quantPtr(d->sim, "DM.BrakePark");
    d->car->dmGas = quantPtr(d->sim, "DM.Gas");
    d->car->dmClutch = quantPtr(d->sim, "DM.Clutch");
    cmColumn gc;
    int gi = cm_dictFind(cm_simDict(d->sim), "DM.GearNo");
    if (gi >= 0 && cm_dictColumn(cm_simDict(d->sim), gi, &gc) == 0 && gc.type == CM_QINT)
      d->car->dmGear = gc.ptr;
    if (cm_dmResolve(dm, cm_simDict(d->sim), cm_simDva(d->sim), err, sizeof err) < 0) bad = 1;
  }
  if (!bad && cm_simStart(d->sim, err, sizeof err) < 0) bad = 1;
  double t3 = wall();
  if (bad) fprintf(stderr, "bench: demo project: %s%s\n", cmi_diagText(&dg), err);
  cmi_diagFree(&dg);
  d->tread = t1 - t0;
  d->tcar = t2 - t1;
  d->tstart = t3 - t2;
  if (bad) demoFree(d);
  return bad ? -1 : 0;
}

static void benchDemoProject(void) {
  double tr[MREP], tc[MREP], ts[MREP], te[MREP], tst[MREP];
  for (int r = 0; r < MREP; r++) {
    Demo d;
    if (demoBuild(&d) < 0) return;
    tr[r] = d.tread;
    tc[r] = d.tcar;
    ts[r] = d.tstart;
    /* the vehicle right-hand side at the settled state at 80 km/h */
    enum { NCALL = 20000 };
    double acc = 0, t0 = wall();
    for (int k = 0; k < NCALL; k++) {
      cm_vhclEval(&d.car->v);
      acc += d.car->v.o.udot[0];
    }
    te[r] = (wall() - t0) / NCALL;
    /* whole cycles of the run context (DrivMan, car with all its parts, checks) */
    t0 = wall();
    int k = 0;
    for (; k < 5000 && cm_simStep(d.sim) == CM_SIM_RUNNING; k++) {}
    tst[r] = (wall() - t0) / (k > 0 ? k : 1);
    sink = acc;
    demoFree(&d);
  }
  printf("%-34s %8.3f ms median (project, TestRun and vehicle files; of %d)\n",
         "demo project: read infofiles", 1e3 * median(tr, MREP), MREP);
  printf("%-34s %8.3f ms median (cmi_buildCar with tire files, DrivMan)\n",
         "demo project: build models", 1e3 * median(tc, MREP));
  printf("%-34s %8.3f ms median (cm_simStart: settling to static equilibrium)\n",
         "demo project: start", 1e3 * median(ts, MREP));
  printf("%-34s %8.2f us per call (cm_vhclEval of DemoCar: K&C, 4 MF 5.2, EoM)\n",
         "vehicle right-hand side", 1e6 * median(te, MREP));
  printf("%-34s %8.2f us per step (cm_simStep, first 5 s of DemoRun, no output)\n",
         "DemoRun cycle in-process", 1e6 * median(tst, MREP));
}

void bench_models(void) {
  benchTire();
  benchFastmath();
  benchRoad();
  benchBrake();
  benchDemoProject();
  benchDemoRun();
}
