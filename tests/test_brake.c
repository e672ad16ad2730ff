/* test_brake.c - brake systems (spec ch. 9). Expected numbers are worked out by
 * hand in the comments from EQ 52-62, not from the code. The corpus is
 * ../shared/corpus/carmaker (CMSIM_CORPUS overrides). */
#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "brake/brake.h"
#include "dict.h"
#include "dva.h"
#include "read_brake.h"
#include "test.h"

static cmBrake pdBrake(const cmBrakePDPar* p) {
  cmBrake b;
  memset(&b, 0, sizeof b);
  char msg[128];
  b.pd = calloc(1, sizeof *b.pd);
  if (b.pd && cm_brakePDInit(b.pd, p, msg, sizeof msg) < 0) { free(b.pd); b.pd = NULL; }
  for (int k = 0; k < 4; k++) b.amplify[k] = 1.0;
  return b;
}

static void pd_pedalpos_amplify_park(void) {
  cmBrakePDPar p;
  cm_brakePDParDefaults(&p);
  p.pos2pMC = 150.0;
  const double t[4] = {10, 10, 5, 5};
  memcpy(p.pWB2Trq, t, sizeof t);
  cmBrake b = pdBrake(&p);
  ENSURE(b.pd);
  b.amplify[0] = 1.5;
  b.parkTrq[2] = b.parkTrq[3] = 1000.0;
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 0.4;
  bif.Park = 0.5;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  /* EQ 53: 150 * 0.4 = 60 bar; EQ 54: 600 / 300 Nm; FL amplified 1.5 -> 900 */
  ENSURE_NEAR(bif.pMC, 60.0, 1e-12);
  ENSURE_NEAR(bif.pWB[3], 60.0, 1e-12);
  ENSURE_NEAR(bif.Trq_WB[0], 900.0, 1e-9);
  ENSURE_NEAR(bif.Trq_WB[1], 600.0, 1e-9);
  ENSURE_NEAR(bif.Trq_WB[2], 300.0, 1e-9);
  /* park 0.5 * 1000 on the rear only; tot = 300 + 500 + ext 0 */
  ENSURE_NEAR(bif.Trq_PB[0], 0.0, 0.0);
  ENSURE_NEAR(bif.Trq_PB[2], 500.0, 1e-12);
  ENSURE_NEAR(bif.Trq_tot[2], 800.0, 1e-9);
  /* an external torque adds to the total */
  bif.Trq_ext[1] = 50.0;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  ENSURE_NEAR(bif.Trq_tot[1], 650.0, 1e-9);
  /* pedal beyond 1 is clipped: 150 bar */
  bif.Pedal = 2.0;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  ENSURE_NEAR(bif.pMC, 150.0, 1e-12);
  bif.Pedal = NAN;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) < 0);
  /* so are the park lever, the pressure input and the booster signal */
  bif.Pedal = 0.5;
  double* in4[3] = {&bif.Park, &bif.pMC_in, &bif.BooSignal};
  for (int k = 0; k < 3; k++) {
    double keep = *in4[k];
    const double bad[3] = {NAN, INFINITY, -INFINITY};
    for (int j = 0; j < 3; j++) {
      *in4[k] = bad[j];
      ENSURE(cm_brakeCalc(&b, &bif, 0.001) < 0);
    }
    *in4[k] = keep;
  }
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  /* every valve signal is checked: inf or NaN in any one of the 16 refuses the step, large
   * finite ones do not */
  bif.Pedal = 0.5;
  for (int k = 0; k < 16; k++) {
    const double bad[3] = {NAN, INFINITY, -INFINITY};
    for (int j = 0; j < 3; j++) {
      bif.V[k] = bad[j];
      ENSURE(cm_brakeCalc(&b, &bif, 0.001) < 0);
    }
    bif.V[k] = k % 2 ? -1e308 : 1e308;
    ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  }
  cm_brakeFree(&b);
}

static void pd_force_and_pmc_input(void) {
  cmBrakePDPar p;
  cm_brakePDParDefaults(&p);
  p.base = CMB_PEDALFORCE;
  p.pedal2Frc = 500.0;
  p.frc2pMC = 0.4;
  const double t[4] = {11.063, 11.063, 5.531, 5.531};
  memcpy(p.pWB2Trq, t, sizeof t);
  cmBrake b = pdBrake(&p);
  ENSURE(b.pd);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 0.5;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  /* F = 0.5 * 500 = 250 N; EQ 52: 0.4 * 250 = 100 bar; EQ 54: 1106.3 / 553.1 Nm */
  ENSURE_NEAR(bif.PedFrc, 250.0, 1e-12);
  ENSURE_NEAR(bif.pMC, 100.0, 1e-12);
  ENSURE_NEAR(bif.Trq_WB[0], 1106.3, 1e-9);
  ENSURE_NEAR(bif.Trq_WB[3], 553.1, 1e-9);
  /* Use_pMCInput: pMC_in replaces the pedal */
  bif.Use_pMCInput = 1;
  bif.pMC_in = 20.0;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  ENSURE_NEAR(bif.pMC, 20.0, 0.0);
  ENSURE_NEAR(bif.Trq_WB[2], 110.62, 1e-9);
  cm_brakeFree(&b);
}

/* wheel pressure after n steps of dt with the pedal stepped to 1 at the first */
static double buildUp(double tResp, double tau, double dt, int n) {
  cmBrakePDPar p;
  cm_brakePDParDefaults(&p);
  p.pos2pMC = 100.0;
  p.tResp = tResp;
  p.tBuildUp = tau;
  cmBrake b = pdBrake(&p);
  if (!b.pd) return -1;
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 1.0;
  for (int k = 0; k < n; k++) cm_brakeCalc(&b, &bif, dt);
  cm_brakeFree(&b);
  return bif.pWB[0];
}

static void pd_first_order_buildup(void) {
  /* 100 bar step, tau 0.08 s: at t = tau 100 (1 - e^-1) = 63.212055882855767 bar */
  ENSURE_NEAR(buildUp(0.0, 0.08, 0.001, 80), 63.212055882855767, 1e-9);
  ENSURE_NEAR(buildUp(0.0, 0.08, 0.0001, 800), 63.212055882855767, 1e-9);
  /* the dead time 5 ms: nothing at 5 ms, 63.2% at 5 + 80 ms */
  ENSURE_NEAR(buildUp(0.005, 0.08, 0.001, 5), 0.0, 0.0);
  ENSURE_NEAR(buildUp(0.005, 0.08, 0.001, 85), 63.212055882855767, 1e-9);
  /* at 3 tau: 100 (1 - e^-3) = 95.021293163213605 */
  ENSURE_NEAR(buildUp(0.0, 0.08, 0.001, 240), 95.021293163213605, 1e-9);
}

/* --- reading ------------------------------------------------------------------------ */

static int readText(const char* text, cmBrake* b, cmiDiag* dg) {
  cmiFile* f = NULL;
  if (cmi_readMem("veh", text, strlen(text), dg, &f) < 0) return -2;
  int rc = cmi_brakeRead(f, NULL, b, dg);
  cmi_free(f);
  return rc;
}

static void read_corpus_form(void) {
  const char* text =
      "Brake.Kind = Hyd 1\n"
      "Brake.Torque.Amplify = 1.0 1.0 0.5 1.0\n"
      "Brake.Control.Kind = HydBasic 1\n"
      "Brake.Control.Mode = NoController\n"
      "Brake.System.Kind = PresDistrib 3\n"
      "Brake.System.pMC_based_on = PedalAct\n"
      "Brake.System.PedalAct2pMC = 150.0\n"
      "Brake.System.tResp = 0\n"
      "Brake.System.tBuildUp = 0\n"
      "Brake.System.pWB2Trq = 10.0 10.0 5.0 5.0\n"
      "Brake.System.Park.Torque_max = 0.0 0.0 1000.0 1000.0\n";
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmBrake b;
  int rc = readText(text, &b, &dg);
  if (rc != 1) fprintf(stderr, "%s", cmi_diagText(&dg));
  ENSURE(rc == 1);
  ENSURE(b.kind == CMB_PRESDISTRIB);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 0.2;
  bif.Park = 1.0;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  /* 30 bar; RL: 0.5 * 5 * 30 + 1000 = 1075 */
  ENSURE_NEAR(bif.pMC, 30.0, 1e-12);
  ENSURE_NEAR(bif.Trq_tot[2], 1075.0, 1e-9);
  ENSURE_NEAR(bif.Trq_tot[0], 300.0, 1e-9);
  cm_brakeFree(&b);
  cmi_diagFree(&dg);
}

static void read_spec_form_and_errors(void) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmBrake b;
  int rc = readText("Brake.Kind = PresDistrib\nBrake.pMC_based_on = PedalForce\n"
                    "Brake.PedalForce2pMC = 0.2\nBrake.pWB2Trq = 16 16 7 7\n"
                    "Brake.Park.Trq_max = 0 0 1000 1000\n", &b, &dg);
  ENSURE(rc == 1);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 1.0;
  ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  /* default Pedal2PedalFrc 300 N: 0.2 * 300 = 60 bar, FL 960 Nm */
  ENSURE_NEAR(bif.Trq_WB[0], 960.0, 1e-9);
  cm_brakeFree(&b);
  cmi_diagClear(&dg);
  ENSURE(readText("Brake.Kind = Generic 1\n", &b, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg),
                "veh:1: Brake.Kind: kind 'Generic' is not supported (supported: PresDistrib, "
                "HydESP, Hyd)"));
  cmi_diagClear(&dg);
  ENSURE(readText("Brake.Kind = PresDistrib\nBrake.Bogus = 1\n", &b, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "veh:2: Brake.Bogus:"));
  cmi_diagClear(&dg);
  ENSURE(readText("Brake.System.FName = HydESP_DemoParam\n", &b, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "not found in Data/Misc"));
  cmi_diagClear(&dg);
  ENSURE(readText("Body.mass = 1\n", &b, &dg) == 0);
  cmi_diagFree(&dg);
}

/* every corpus vehicle with Brake keys: PresDistrib files read; the HydESP ones
 * name HydESP_DemoParam etc., files of the CarMaker installation that no corpus
 * project holds; the motorcycle has Brake.Kind = Generic */
typedef struct Walk {
  int nread, nfail, nnotfound;
  char failed[2048];
} Walk;

static void tryVehicle(Walk* w, const char* root, const char* path) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  if (cmi_readFile(path, &dg, &f) == 0 && cmi_has(f, "Brake.Kind")) {
    cmiProject pr;
    char err[256];
    cmBrake b;
    if (cmi_projInit(&pr, root, NULL, NULL, err, sizeof err) == 0) {
      int rc = cmi_brakeRead(f, &pr, &b, &dg);
      if (rc == 1) {
        w->nread++;
        cm_brakeFree(&b);
      } else {
        w->nfail++;
        if (strstr(cmi_diagText(&dg), "not found in Data/Misc")) w->nnotfound++;
        else {
          size_t l = strlen(w->failed);
          snprintf(w->failed + l, sizeof w->failed - l, "%s ", path);
        }
      }
    }
  }
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void corpus_brakes(void) {
  const char* dir = getenv("CMSIM_CORPUS");
  if (!dir) dir = "../shared/corpus/carmaker";
  DIR* d = opendir(dir);
  if (!d) return;
  Walk w;
  memset(&w, 0, sizeof w);
  struct dirent* e;
  char root[1024], vdir[1200], path[1600];
  while ((e = readdir(d))) {
    if (e->d_name[0] == '.') continue;
    snprintf(root, sizeof root, "%s/%s", dir, e->d_name);
    snprintf(vdir, sizeof vdir, "%s/Data/Vehicle", root);
    DIR* v = opendir(vdir);
    if (!v) continue;
    struct dirent* f;
    while ((f = readdir(v))) {
      struct stat st;
      snprintf(path, sizeof path, "%s/%s", vdir, f->d_name);
      if (f->d_name[0] != '.' && stat(path, &st) == 0 && S_ISREG(st.st_mode))
        tryVehicle(&w, root, path);
    }
    closedir(v);
  }
  closedir(d);
  if (w.nread + w.nfail == 0) return;
  if (w.nfail != w.nnotfound + 1)
    fprintf(stderr, "  read %d, failed %d (not found %d): %s\n", w.nread, w.nfail,
            w.nnotfound, w.failed);
  ENSURE(w.nread == 8);
  ENSURE(w.nnotfound == 11);
  ENSURE(w.nfail == 12);
  ENSURE(strstr(w.failed, "DemoMC_Ducati_Weave"));
}

/* --- HydESP --------------------------------------------------------------------------- */

/* the demo parameter set data/Misc/HydESP_Demo (bench/bench_models.c reads it too);
 * the hand-worked numbers below assume its values, which hydPinned checks */
static int hydParFile(cmBrakeHydPar* p) {
  char path[1024];
  snprintf(path, sizeof path, "%s/Misc/HydESP_Demo", cmt_datadir());
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  int rc = cmi_readFile(path, &dg, &f);
  if (rc == 0) rc = cmi_brakeHydRead(f, p, &dg);
  if (rc != 0) fprintf(stderr, "%s", cmi_diagText(&dg));
  cmi_free(f);
  cmi_diagFree(&dg);
  return rc;
}

static int hydFromPar(cmBrake* b, cmBrakeHydPar* p) {
  memset(b, 0, sizeof *b);
  for (int k = 0; k < 4; k++) b->amplify[k] = 1.0;
  b->hyd = calloc(1, sizeof *b->hyd);
  char msg[160];
  if (!b->hyd || cm_brakeHydInit(b->hyd, p, msg, sizeof msg) < 0) {
    fprintf(stderr, "%s\n", msg);
    free(b->hyd);
    b->hyd = NULL;
    return -1;
  }
  b->kind = CMB_HYDESP;
  return 0;
}

static int hydBrake(cmBrake* b) {
  cmBrakeHydPar p;
  if (hydParFile(&p) != 0) return -1;
  return hydFromPar(b, &p);
}

static void run(cmBrake* b, tBrakeIF* bif, double dt, double t) {
  int n = (int)(t / dt + 0.5);
  for (int k = 0; k < n; k++) cm_brakeCalc(b, bif, dt);
}

/* the two steps every HydESP scenario runs at; the pressures must agree to 1% */
static const double kDt[2] = {0.001, 0.0001};
#define NPRES 8
static void samePressures(double (*pr)[NPRES], int n, const char* what) {
  for (int k = 0; k < n; k++) {
    double tol = 0.01 * fabs(pr[1][k]) + 1e-3;
    if (!(fabs(pr[0][k] - pr[1][k]) <= tol))
      cmt_fail(__FILE__, __LINE__, "%s: pressure %d at 1 ms %.6g, at 0.1 ms %.6g", what, k,
               pr[0][k], pr[1][k]);
  }
}

static void hyd_demo_file_values(void) {
  cmBrakeHydPar p;
  ENSURE(hydParFile(&p) == 0);
  /* the values the hand-worked numbers of this file use */
  ENSURE(p.pedalRatio == 3.0 && p.pedal2Frc == 300.0 && p.booType == CMB_BOO_MECHANICAL);
  ENSURE(p.booAmpli == 7.0 && p.booRunOut == 90.0);
  ENSURE(p.mcArea == 4.5 && p.mcXCB == 2.0 && p.mcC == 1000.0 && p.mcF0 == 100.0);
  ENSURE(p.pistArea[0] == 23.0 && p.rBrake[0] == 0.1 && p.ratio[0] == 0.7);
  ENSURE(p.attDp2dv == 300.0 && p.lpaPMin == 1.0 && p.plimPOpen == 180.0);
  ENSURE(p.puQMax == 5.0 && p.puCLoss == 0.01 && p.plim.qOri == 5.0 && p.sv.qOri == 10.0);
  ENSURE(p.fluidOn && p.fluidTRef == 293.15);
  cm_brakeHydParFree(&p);
}

static void hyd_parts_by_hand(void) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  const cmBrakeHydPar* p = &b.hyd->p;
  /* EQ 60: (1000 N - 100 N - 1000 N/m * 5 mm) / 4.5 cm2 = 895 N / 4.5e-4 m2 = 19.8889 bar */
  ENSURE_NEAR(cm_brakeHydMCp(p, 1000.0, 5.0), 895.0 / 45.0, 1e-12);
  /* compensation bore open at and behind xCompBore */
  ENSURE_NEAR(cm_brakeHydMCp(p, 1000.0, 2.0), 0.0, 0.0);
  ENSURE_NEAR(cm_brakeHydMCp(p, 1000.0, 1.0), 0.0, 0.0);
  /* EQ 57: 7 * 300 = 2100 N; run-out force 90 bar * 45 N/bar + 100 = 4150 N; above it
   * ratio 1: 1000 N in -> 4150 + (1000 - 4150 / 7) = 4557.142857 N */
  ENSURE_NEAR(cm_brakeHydBooOut(p, 300.0), 2100.0, 1e-9);
  ENSURE_NEAR(cm_brakeHydBooOut(p, 1000.0), 4150.0 + 1000.0 - 4150.0 / 7.0, 1e-9);
  /* EQ 64: front 0.39 cm3 -> 10 bar; linear above the last point: 3.84 + 1.69/120*... */
  ENSURE_NEAR(cm_brakeHydCylP(b.hyd, 0, 0.39), 10.0, 1e-12);
  ENSURE_NEAR(cm_brakeHydCylP(b.hyd, 2, 1.69 + 0.78), 200.0 + 120.0, 1e-9);
  /* X circuits: circuit 0 = FR/RL, 1 = FL/RR */
  ENSURE(b.hyd->wc[0] == 1 && b.hyd->wc[1] == 0 && b.hyd->wc[2] == 0 && b.hyd->wc[3] == 1);
  cm_brakeFree(&b);
}

/* the volume of a wheel at pressure pr by the p-V mapping of the demo file (EQ 64),
 * interpolated here from the file's own points */
static double pvVolume(int rear, double pr) {
  static const double pp[10] = {0, 5, 10, 15, 20, 25, 40, 60, 80, 200};
  static const double vf[10] = {0, 0.20, 0.39, 0.56, 0.72, 0.87, 1.28, 1.75, 2.15, 3.84};
  static const double vr[10] = {0, 0.09, 0.16, 0.25, 0.31, 0.38, 0.55, 0.75, 0.91, 1.69};
  const double* v = rear ? vr : vf;
  int i = 0;
  while (i < 8 && pr > pp[i + 1]) i++;
  return v[i] + (pr - pp[i]) * (v[i + 1] - v[i]) / (pp[i + 1] - pp[i]);
}

static void pedalStep(double dt, double* pr) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  /* small pedal: 0.01 * 300 * 3 * 7 = 63 N < spring load + c xCB = 102 N: bore open */
  bif.Pedal = 0.01;
  run(&b, &bif, dt, 0.1);
  ENSURE(b.hyd->mcOpen);
  ENSURE_NEAR(bif.pMC, 0.0, 0.0);
  ENSURE_NEAR(bif.pWB[0], 0.0, 1e-9);
  /* 0.5: F_BooOut = 0.5 * 300 * 3 * 7 = 3150 N (below run-out 4150 N) */
  bif.Pedal = 0.5;
  run(&b, &bif, dt, 0.05);
  for (int w = 0; w < 4; w++) pr[w] = bif.pWB[w];  /* mid build-up, for the dt check */
  run(&b, &bif, dt, 0.95);
  ENSURE(!b.hyd->mcOpen);
  /* EQ 60 with the piston travel the model reports */
  double pmc = (3150.0 - 100.0 - 1000.0 * bif.PistTravel * 1e-3) / 45.0;
  ENSURE_NEAR(bif.pMC, pmc, 1e-6);
  ENSURE(bif.pMC > 60.0 && bif.pMC < 68.0);
  /* settled: every wheel at the master-cylinder pressure */
  for (int w = 0; w < 4; w++) ENSURE_NEAR(bif.pWB[w], bif.pMC, 1e-4 * bif.pMC);
  /* p-V met in steady state: each wheel holds V(p) of its mapping */
  for (int w = 0; w < 4; w++) {
    double vw = pvVolume(w >= 2, bif.pWB[w]);
    ENSURE_NEAR(b.hyd->v[CMB_N_WB + w], vw, 1e-6);
  }
  /* the piston moved by the delivered volume (wheels + attenuators p / 300): 2 mm + V / 4.5 cm2 */
  double vdel = 2.0 * bif.pMC / 300.0;
  for (int w = 0; w < 4; w++) vdel += b.hyd->v[CMB_N_WB + w];
  ENSURE_NEAR(bif.PistTravel, 2.0 + vdel / 4.5 * 10.0, 1e-3);
  /* EQ 61: FL torque = p * 1e5 * 23e-4 * 0.7 * 0.1 */
  ENSURE_NEAR(bif.Trq_WB[0], bif.pWB[0] * 1e5 * 23e-4 * 0.7 * 0.1, 1e-9);
  for (int w = 0; w < 4; w++) pr[4 + w] = bif.pWB[w];
  /* release: the fluid returns to the reservoir side, pressures back to 0 */
  bif.Pedal = 0.0;
  run(&b, &bif, dt, 1.0);
  ENSURE(b.hyd->mcOpen);
  for (int w = 0; w < 4; w++) ENSURE_NEAR(bif.pWB[w], 0.0, 0.05);
  cm_brakeFree(&b);
}

static void hyd_pedal_step_settles(void) {
  double pr[2][NPRES];
  for (int i = 0; i < 2; i++) {
    memset(pr[i], 0, sizeof pr[i]);
    pedalStep(kDt[i], pr[i]);
  }
  ENSURE(pr[1][0] > 5.0);
  samePressures(pr, NPRES, "pedal step");
}

static void inletOutlet(double dt, double* pr) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 0.3;
  run(&b, &bif, dt, 0.5);
  double hold = bif.pWB[0];
  ENSURE(hold > 30.0);
  /* close the FL inlet, press harder: FL holds, the others follow the pedal */
  bif.V[0] = 1.0;
  bif.Pedal = 0.6;
  run(&b, &bif, dt, 0.5);
  ENSURE_NEAR(bif.pWB[0], hold, 1e-6 * hold);
  for (int w = 1; w < 4; w++) {
    ENSURE(bif.pWB[w] > hold + 20.0);
    ENSURE_NEAR(bif.pWB[w], bif.pMC, 1e-3 * bif.pMC);
  }
  pr[0] = bif.pWB[0];
  pr[1] = bif.pWB[1];
  /* open the FL outlet: FL drains into LPA 1 (FL is on circuit 1 in X) */
  double fluid0 = cm_brakeHydFluid(b.hyd);
  double vwb0 = b.hyd->v[CMB_N_WB + 0], vlpa0 = b.hyd->v[CMB_N_LPA + 1];
  double vsup0 = b.hyd->v[CMB_N_SUP + 1];
  bif.V[4] = 1.0;
  run(&b, &bif, dt, 0.5);
  ENSURE(bif.pWB[0] < 5.0);
  /* what left the wheel is in LPA 1 and, through the LPA check valve, in suction line 1
   * (pump off, suction valve closed: nowhere else), which then has the LPA's pressure;
   * circuit 0 untouched */
  double drained = vwb0 - b.hyd->v[CMB_N_WB + 0];
  ENSURE(drained > 1.0);
  ENSURE_NEAR(b.hyd->v[CMB_N_LPA + 1] - vlpa0 + b.hyd->v[CMB_N_SUP + 1] - vsup0, drained, 1e-6);
  ENSURE_NEAR(b.hyd->pNode[CMB_N_SUP + 1], b.hyd->pNode[CMB_N_LPA + 1], 1e-4);
  ENSURE(b.hyd->pNode[CMB_N_LPA + 1] > 1.0);
  ENSURE_NEAR(b.hyd->v[CMB_N_LPA + 0], -1.0 / 1000.0, 1e-9);
  ENSURE_NEAR(cm_brakeHydFluid(b.hyd), fluid0, 1e-9);
  pr[2] = bif.pWB[0];
  pr[3] = b.hyd->pNode[CMB_N_LPA + 1];
  /* the pump returns it: LPA 1 back to its stop, the fluid into circuit 1 */
  double lpa = b.hyd->v[CMB_N_LPA + 1];
  bif.V[4] = 0.0;
  bif.PumpIsOn = 1;
  run(&b, &bif, dt, 1.0);
  ENSURE(lpa > 1.0);
  ENSURE(b.hyd->v[CMB_N_LPA + 1] < 0.0);
  ENSURE(bif.PuRetVolt > 0.0);
  ENSURE_NEAR(cm_brakeHydFluid(b.hyd), fluid0, 1e-9);
  pr[4] = bif.pWB[1];
  pr[5] = bif.pMC;
  cm_brakeFree(&b);
}

static void hyd_inlet_holds_outlet_drains(void) {
  double pr[2][NPRES];
  for (int i = 0; i < 2; i++) {
    memset(pr[i], 0, sizeof pr[i]);
    inletOutlet(kDt[i], pr[i]);
  }
  samePressures(pr, 6, "inlet/outlet");
}

/* EQ 84 at the pump's delivery: the steady state of pump -> Att -> PLim -> MC with
 * the pump fed from the MC (0 bar, bore open) through the open suction valve,
 * solved here by fixed-point iteration of the three relations:
 *   pS = -(Q/qSV)^2 - Q/qPipe            (EQ 81, suction valve, MC -> SuppL)
 *   pA = pOpen + (Q/qPL)^2 + Q/qPipe     (EQ 84, Att -> MC)
 *   Q  = (qMax - cLoss (pA - pS)) (1 - e^-((pS - pEdge)/(p63 - pEdge)))   (EQ 67, 69) */
static double plimSteady(double* pS) {
  double q = 0.0, ps = 0.0, pa = 180.0;
  for (int k = 0; k < 200; k++) {
    ps = -(q / 10.0) * (q / 10.0) - q / 1e6;
    pa = 180.0 + (q / 5.0) * (q / 5.0) + q / 1e6;
    q = (5.0 - 0.01 * (pa - ps)) * (1.0 - exp(-(ps + 0.8) / 0.3));
  }
  *pS = ps;
  return pa;
}

static void plimBuildUp(double dt, double* pr) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  /* no pedal; both pilot valves closed, both suction valves open, the pump on */
  bif.V[8] = bif.V[9] = 1.0;
  bif.V[10] = bif.V[11] = 1.0;
  bif.PumpIsOn = 1;
  double pmax = 0.0;
  int n = (int)(4.0 / dt + 0.5);
  for (int k = 0; k < n; k++) {
    ENSURE(cm_brakeCalc(&b, &bif, dt) == 0);
    for (int w = 0; w < 4; w++) pmax = fmax(pmax, bif.pWB[w]);
    pmax = fmax(pmax, fmax(b.hyd->pNode[CMB_N_ATT], b.hyd->pNode[CMB_N_ATT + 1]));
    if (k == n / 8) pr[0] = bif.pWB[0];
  }
  double ps, pa = plimSteady(&ps);
  /* the pump's delivery 3.2 cm3/s through PLim (5 cm3/(s sqrt bar)) adds 0.4 bar to pOpen */
  ENSURE(pa > 180.3 && pa < 180.5);
  for (int c = 0; c < 2; c++) {
    ENSURE_NEAR(b.hyd->pNode[CMB_N_ATT + c], pa, 1e-3);
    ENSURE_NEAR(b.hyd->pNode[CMB_N_SUP + c], ps, 1e-3);
  }
  /* the wheels reach the attenuator pressure and no more */
  for (int w = 0; w < 4; w++) ENSURE_NEAR(bif.pWB[w], pa, 1e-3);
  ENSURE(pmax <= pa + 1e-3);
  ENSURE(b.hyd->mcOpen && bif.pMC == 0.0);
  pr[1] = bif.pWB[0];
  pr[2] = bif.pWB[2];
  pr[3] = b.hyd->pNode[CMB_N_SUP];
  cm_brakeFree(&b);
}

static void hyd_plim_limits_buildup(void) {
  double pr[2][NPRES];
  for (int i = 0; i < 2; i++) {
    memset(pr[i], 0, sizeof pr[i]);
    plimBuildUp(kDt[i], pr[i]);
  }
  ENSURE(pr[1][0] > 20.0 && pr[1][0] < 170.0);  /* still building at 0.5 s */
  samePressures(pr, 4, "PLim build-up");
}

/* 10 s of a 10 Hz ABS-like pattern on all wheels driven through DVA, as an ECU would
 * set the valves: every 100 ms DVAwr Brake.Valve_In_* Abs 60 ms 1 then 40 ms 0 (hold
 * and dump, then build), Brake.Valve_Out_* Abs 30 ms 0, 30 ms 1 (dump), 40 ms 0 */
static void absCycling(double dt, double* pr, double* dvol) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  cmDict* d = cm_dictNew();
  cmDva* v = cm_dvaNew(0);
  ENSURE(d && v);
  ENSURE(cm_brakeAddQuants(d, &b, &bif) >= 0);
  static const char* const pos[4] = {"FL", "FR", "RL", "RR"};
  int qin[4], qout[4];
  char name[64];
  for (int w = 0; w < 4; w++) {
    snprintf(name, sizeof name, "Brake.Valve_In_%s", pos[w]);
    qin[w] = cm_dictFind(d, name);
    snprintf(name, sizeof name, "Brake.Valve_Out_%s", pos[w]);
    qout[w] = cm_dictFind(d, name);
    ENSURE(qin[w] >= 0 && qout[w] >= 0);
  }
  bif.Pedal = 0.5;
  run(&b, &bif, dt, 0.2);
  double fluid0 = cm_brakeHydFluid(b.hyd);
  bif.PumpIsOn = 1;
  long per = (long)(0.1 / dt + 0.5), c30 = (long)(0.03 / dt + 0.5), c60 = 2 * c30;
  long n = (long)(10.0 / dt + 0.5);
  for (long k = 0; k < n; k++) {
    long ph = k % per;
    for (int w = 0; w < 4; w++) {
      if (ph == 0) {
        ENSURE(cm_dvaWrite(v, qin[w], CM_DVA_ABS, 1.0, 0, c60, 0, CM_DVA_DM) == 0);
        ENSURE(cm_dvaWrite(v, qout[w], CM_DVA_ABS, 0.0, 0, c30, 0, CM_DVA_DM) == 0);
      }
      if (ph == c30) ENSURE(cm_dvaWrite(v, qout[w], CM_DVA_ABS, 1.0, 0, c30, 0, CM_DVA_DM) == 0);
      if (ph == c60) {
        ENSURE(cm_dvaWrite(v, qin[w], CM_DVA_ABS, 0.0, 0, per - c60, 0, CM_DVA_DM) == 0);
        ENSURE(cm_dvaWrite(v, qout[w], CM_DVA_ABS, 0.0, 0, per - c60, 0, CM_DVA_DM) == 0);
      }
    }
    ENSURE(cm_dvaApply(v, d, CM_DVA_DM) >= 0);
    if (ph == c30) ENSURE(bif.V[0] == 1.0 && bif.V[4] == 1.0);
    if (ph == c60) ENSURE(bif.V[3] == 0.0 && bif.V[7] == 0.0);
    ENSURE(cm_brakeCalc(&b, &bif, dt) == 0);
    /* pressures at the end of the last dump and of the last build */
    if (k == n - per + c60 - 1) { pr[0] = bif.pWB[0]; pr[1] = bif.pWB[2]; }
    if (k == n - 1) { pr[2] = bif.pWB[0]; pr[3] = bif.pWB[2]; pr[4] = bif.pMC; }
  }
  *dvol = cm_brakeHydFluid(b.hyd) - fluid0;
  cm_dvaFree(v);
  cm_dictFree(d);
  cm_brakeFree(&b);
}

static void hyd_volume_conserved_abs_cycling(void) {
  double pr[2][NPRES], dvol[2];
  for (int i = 0; i < 2; i++) {
    memset(pr[i], 0, sizeof pr[i]);
    absCycling(kDt[i], pr[i], &dvol[i]);
    ENSURE_NEAR(dvol[i], 0.0, 1e-9);
  }
  /* the dump lowers the pressure, the build restores it */
  ENSURE(pr[1][0] < pr[1][2] - 5.0);
  samePressures(pr, 5, "ABS cycling");
}

/* EQ 86-90 evaluated here: c, k of the log10(log10 nu) line through the two points */
static double tempFactor(double T) {
  double l1 = log10(log10(1500.0)), l2 = log10(log10(2.0));
  double c = (l2 - l1) / (373.15 - 233.15), k = l1 - c * 233.15;
  return pow(10.0, pow(10.0, c * 293.15 + k)) / pow(10.0, pow(10.0, c * T + k));
}

static void tempRun(double dt, double T, double* pr, double* ratio) {
  cmBrakeHydPar p;
  ENSURE(hydParFile(&p) == 0);
  /* inlets of pipe only: the orifice term of EQ 81 is negligible, Q = qPipe * dp */
  for (int a = 0; a < 2; a++) {
    p.inlet[a].qOri = 1e9;
    p.inlet[a].qPipe = 2.0;
  }
  cmBrake b;
  ENSURE(hydFromPar(&b, &p) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.T_env = T;
  bif.Use_pMCInput = 1;
  bif.pMC_in = 50.0;
  run(&b, &bif, dt, 0.02);
  ENSURE_NEAR(b.hyd->nf, cm_brakeHydTempFactor(&b.hyd->p, T), 0.0);
  for (int w = 0; w < 4; w++) {
    double dp = b.hyd->pNode[CMB_N_ATT + b.hyd->wc[w]] - b.hyd->pNode[CMB_N_WB + w];
    ENSURE(dp > 1.0);
    ratio[w] = b.hyd->q[CMB_Q_IN + w] / dp / 2.0;   /* the pipe factor the flow shows */
    pr[w] = bif.pWB[w];
  }
  cm_brakeFree(&b);
}

static void hyd_temperature_scales_pipes(void) {
  cmBrakeHydPar p;
  ENSURE(hydParFile(&p) == 0);
  /* EQ 86 at the two given points: nf(T1) / nf(T2) = nu2 / nu1 whatever the fit */
  double f1 = cm_brakeHydTempFactor(&p, 233.15), f2 = cm_brakeHydTempFactor(&p, 373.15);
  ENSURE_NEAR(f1 / f2, 2.0 / 1500.0, 1e-12);
  ENSURE_NEAR(cm_brakeHydTempFactor(&p, 293.15), 1.0, 1e-12);
  ENSURE_NEAR(cm_brakeHydTempFactor(&p, 253.15), tempFactor(253.15), 1e-12);
  cm_brakeHydParFree(&p);
  double cold = tempFactor(253.15);
  ENSURE(cold < 0.2 && cold > 0.01);   /* -20 C brake fluid: several times more viscous */
  double pr[2][2][NPRES], ratio[2][2][4];
  static const double T[2] = {293.15, 253.15};
  for (int i = 0; i < 2; i++)
    for (int t = 0; t < 2; t++) {
      memset(pr[i][t], 0, sizeof pr[i][t]);
      tempRun(kDt[i], T[t], pr[i][t], ratio[i][t]);
      for (int w = 0; w < 4; w++)
        ENSURE_NEAR(ratio[i][t][w], t ? cold : 1.0, 1e-4 * (t ? cold : 1.0));
    }
  /* cold fluid builds the wheel pressure more slowly */
  ENSURE(pr[1][1][0] < pr[1][0][0] - 1.0);
  double a[2][NPRES], c[2][NPRES];
  for (int i = 0; i < 2; i++) {
    memcpy(a[i], pr[i][0], sizeof a[i]);
    memcpy(c[i], pr[i][1], sizeof c[i]);
  }
  samePressures(a, 4, "temperature, reference");
  samePressures(c, 4, "temperature, cold");
}

static void hyd_pressure_gradient_booster(void) {
  for (int i = 0; i < 2; i++) {
    double dt = kDt[i];
    cmBrakeHydPar p;
    ENSURE(hydParFile(&p) == 0);
    /* the spec's example mapping: below 0.15 -1000 bar/s, 0.8 and above +400 bar/s */
    static const double x[6] = {0.0, 0.15, 0.3, 0.4, 0.8, 1.0};
    static const double y[6] = {-1000.0, -1000.0, 0.0, 0.0, 400.0, 400.0};
    p.booType = CMB_BOO_PRESSUREGRADIENT;
    p.booPMax = 90.0;
    ENSURE(cmu_lut1Init(&p.booGrad, x, y, 6, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
    cmBrake b;
    ENSURE(hydFromPar(&b, &p) == 0);
    tBrakeIF bif;
    cm_brakeIFInit(&bif);
    bif.BooSignal = 1.0;
    run(&b, &bif, dt, 0.1);
    /* 400 bar/s for 0.1 s */
    ENSURE_NEAR(b.hyd->booP, 40.0, 1e-9);
    /* EQ 60 for the force of 40 bar at the bore: (40 * 45 + 100 - 100 - c x) / 45 */
    ENSURE_NEAR(bif.pMC, (40.0 * 45.0 - 1000.0 * bif.PistTravel * 1e-3) / 45.0, 1e-6);
    ENSURE(bif.Rel_SW == 0);
    /* 0.35: gradient 0 (held); 0.55: (0.55 - 0.4) / 0.4 * 400 = 150 bar/s */
    bif.BooSignal = 0.35;
    run(&b, &bif, dt, 0.1);
    ENSURE_NEAR(b.hyd->booP, 40.0, 1e-9);
    bif.BooSignal = 0.55;
    run(&b, &bif, dt, 0.1);
    ENSURE_NEAR(b.hyd->booP, 55.0, 1e-9);
    /* held at pMax */
    bif.BooSignal = 1.0;
    run(&b, &bif, dt, 0.5);
    ENSURE_NEAR(b.hyd->booP, 90.0, 0.0);
    /* the driver presses harder than the automatic force: release switch; EQ 59 max */
    bif.Pedal = 1.0;
    run(&b, &bif, dt, 0.01);
    ENSURE(bif.Rel_SW == 1);
    bif.Pedal = 0.0;
    bif.BooSignal = 0.0;
    run(&b, &bif, dt, 0.05);
    ENSURE_NEAR(b.hyd->booP, 40.0, 1e-9);
    run(&b, &bif, dt, 0.05);
    ENSURE_NEAR(b.hyd->booP, 0.0, 0.0);
    cm_brakeFree(&b);
  }
}

static void hyd_valve_dynamics(void) {
  for (int i = 0; i < 2; i++) {
    double dt = kDt[i];
    cmBrakeHydPar p;
    ENSURE(hydParFile(&p) == 0);
    /* front inlets: 10 ms to open, 4 ms to close at every pressure difference */
    static const double dp[2] = {0.0, 100.0}, to[2] = {0.01, 0.01}, tc[2] = {0.004, 0.004};
    ENSURE(cmu_lut1Init(&p.vdyn[CMB_VD_INLET_F].tOpen, dp, to, 2, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
    ENSURE(cmu_lut1Init(&p.vdyn[CMB_VD_INLET_F].tClose, dp, tc, 2, CMU_EXTRAP_HOLD) ==
           CMU_LUT_OK);
    cmBrake b;
    ENSURE(hydFromPar(&b, &p) == 0);
    tBrakeIF bif;
    cm_brakeIFInit(&bif);
    bif.Pedal = 0.3;
    run(&b, &bif, dt, 0.3);
    bif.V[0] = 1.0;   /* close FL inlet */
    bif.V[2] = 1.0;   /* close RL inlet: rear, no dynamics */
    run(&b, &bif, dt, 0.002);
    ENSURE_NEAR(b.hyd->vpos[0], 0.5, 1e-9);
    ENSURE_NEAR(b.hyd->vpos[2], 0.0, 0.0);
    run(&b, &bif, dt, 0.002);
    ENSURE_NEAR(b.hyd->vpos[0], 0.0, 1e-9);
    bif.V[0] = 0.0;
    run(&b, &bif, dt, 0.005);
    ENSURE_NEAR(b.hyd->vpos[0], 0.5, 1e-9);
    run(&b, &bif, dt, 0.01);
    ENSURE_NEAR(b.hyd->vpos[0], 1.0, 0.0);
    cm_brakeFree(&b);
  }
}

static void switchedRun(double dt, int* small, double* pr) {
  cmBrakeHydPar p;
  ENSURE(hydParFile(&p) == 0);
  p.inQOriSm[0] = 1.0;   /* big 4.0 (Inlet_f.qOri), small 1.0 */
  p.inPSm2Gr[0] = 14.0;
  p.inPGr2Sm[0] = 18.0;
  cmBrake b;
  ENSURE(hydFromPar(&b, &p) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Use_pMCInput = 1;
  bif.pMC_in = 100.0;
  run(&b, &bif, dt, 0.01);
  /* Fig. 9.17: a pressure difference above pGr2Sm switches to the small aperture */
  double dpf = b.hyd->pNode[CMB_N_ATT + b.hyd->wc[0]] - b.hyd->pNode[CMB_N_WB + 0];
  ENSURE(dpf > 18.0);
  small[0] = b.hyd->inSmall[0];
  small[1] = b.hyd->inSmall[2];
  pr[0] = bif.pWB[0];
  pr[1] = bif.pWB[2];
  run(&b, &bif, dt, 1.0);
  small[2] = b.hyd->inSmall[0];
  pr[2] = bif.pWB[0];
  cm_brakeFree(&b);
}

static void hyd_switched_inlet_apertures(void) {
  double pr[2][NPRES];
  for (int i = 0; i < 2; i++) {
    int sm[3];
    memset(pr[i], 0, sizeof pr[i]);
    switchedRun(kDt[i], sm, pr[i]);
    ENSURE(sm[0] == 1 && sm[1] == 0);   /* front switched, rear has no switching */
    ENSURE(sm[2] == 0);                 /* settled: back to the big aperture */
    ENSURE_NEAR(pr[i][2], 100.0, 1e-3);
  }
  samePressures(pr, 3, "switched apertures");
}

/* EQ 81 solved for Q here, by bisection on dp(Q) = (Q/qV)^2 + Q/qP */
static double eq81Q(double dp, double qV, double qP) {
  double lo = 0.0, hi = 1e4;
  for (int k = 0; k < 200; k++) {
    double m = 0.5 * (lo + hi);
    if ((m / qV) * (m / qV) + m / qP < dp) lo = m;
    else hi = m;
  }
  return 0.5 * (lo + hi);
}

static void hyd_transfer_mappings(void) {
  for (int i = 0; i < 2; i++) {
    double dt = kDt[i];
    cmiDiag dg;
    cmi_diagInit(&dg);
    char path[1024];
    snprintf(path, sizeof path, "%s/Misc/HydESP_Demo", cmt_datadir());
    /* the demo file plus transfer mappings, as a file would give them */
    FILE* fp = fopen(path, "r");
    ENSURE(fp);
    static char buf[16384];
    size_t n = fread(buf, 1, sizeof buf - 512, fp);
    fclose(fp);
    static const char extra[] =
        "Outlet_f.transfer.mapping:\n\t0 0\n\t0.5 0.25\n\t1 1\n"
        "PV.transfer.mapping.Kind = PressureSignal\n"
        "PV.transfer.mapping:\n\t0.0 0.3 1.0\n\t0.0 0.5 0.0\n\t100 0.5 1.0\n\t100 0.8 0.0\n";
    memcpy(buf + n, extra, sizeof extra - 1);
    n += sizeof extra - 1;
    cmiFile* f = NULL;
    ENSURE(cmi_readMem("hyd", buf, n, &dg, &f) == 0);
    cmBrakeHydPar p;
    int rc = cmi_brakeHydRead(f, &p, &dg);
    if (rc) fprintf(stderr, "%s", cmi_diagText(&dg));
    cmi_free(f);
    cmi_diagFree(&dg);
    ENSURE(rc == 0);
    cmBrake b;
    ENSURE(hydFromPar(&b, &p) == 0);
    tBrakeIF bif;
    cm_brakeIFInit(&bif);
    /* PressureSignal at rest (dp 0): signal 0 -> the dp = 0 section at its first point 1.0 */
    ENSURE_NEAR(b.hyd->vpos[8], 1.0, 0.0);
    bif.Pedal = 0.3;
    run(&b, &bif, dt, 0.5);
    /* held brake, pilot valve dp ~ 0: signal 0.4 is half way from (0.3, 1) to (0.5, 0) */
    bif.V[8] = 0.4;
    run(&b, &bif, dt, 0.01);
    ENSURE_NEAR(b.hyd->vpos[8], 0.5, 1e-6);
    bif.V[8] = 0.7;
    run(&b, &bif, dt, 0.01);
    ENSURE_NEAR(b.hyd->vpos[8], 0.0, 1e-6);   /* held beyond the section's last point */
    bif.V[8] = 0.0;
    run(&b, &bif, dt, 0.2);
    /* Standard on the front outlets: signal 0.5 -> opening 0.25 */
    bif.V[4] = 0.5;
    run(&b, &bif, dt, 0.01);
    ENSURE_NEAR(b.hyd->vpos[4], 0.25, 1e-12);
    ENSURE_NEAR(b.hyd->vpos[6], 0.0, 0.0);   /* rear outlet: digital, closed */
    /* the outlet flow is EQ 81 with alpha = 0.25 (qOri 4, qPipe 1e6) */
    double dp = b.hyd->pNode[CMB_N_WB + 0] - b.hyd->pNode[CMB_N_LPA + b.hyd->wc[0]];
    ENSURE(dp > 5.0);
    double q = b.hyd->q[CMB_Q_OUT + 0];
    ENSURE_NEAR(q, eq81Q(dp, 0.25 * 4.0, 1e6), 1e-3 * q);
    cm_brakeFree(&b);
  }
}

/* --- every model: Amplify and the parking brake ---------------------------------------- */

static void pd_eq52_54_exact(void) {
  cmBrakePDPar p;
  cm_brakePDParDefaults(&p);
  p.pos2pMC = 137.5;
  const double t[4] = {11.3, 11.3, 6.7, 6.7};
  memcpy(p.pWB2Trq, t, sizeof t);
  cmBrake b = pdBrake(&p);
  ENSURE(b.pd);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  for (int k = 0; k <= 20; k++) {
    double ped = 0.05 * k;
    bif.Pedal = ped;
    ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
    ENSURE(bif.pMC == 137.5 * ped);                        /* EQ 53 */
    for (int w = 0; w < 4; w++) ENSURE(bif.Trq_WB[w] == t[w] * (137.5 * ped));  /* EQ 54 */
  }
  b.pd->p.base = CMB_PEDALFORCE;
  b.pd->p.frc2pMC = 0.31;
  b.pd->p.pedal2Frc = 450.0;
  for (int k = 0; k <= 20; k++) {
    double ped = 0.05 * k;
    bif.Pedal = ped;
    ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
    ENSURE(bif.pMC == 0.31 * (ped * 450.0));               /* EQ 52 with EQ 56 */
    for (int w = 0; w < 4; w++) ENSURE(bif.Trq_WB[w] == t[w] * (0.31 * (ped * 450.0)));
  }
  cm_brakeFree(&b);
}

/* the service-brake torque of each model without Amplify, evaluated here */
static double serviceTrq(const cmBrake* b, const tBrakeIF* bif, int w) {
  if (b->kind == CMB_PRESDISTRIB) return b->pd->p.pWB2Trq[w] * bif->pWB[w];  /* EQ 54 */
  static const double a[2] = {23.0, 10.0}, r[2] = {0.1, 0.09}, m[4] = {0.7, 0.7, 0.6, 0.6};
  return bif->pWB[w] * 1e5 * a[w / 2] * 1e-4 * m[w] * r[w / 2];              /* EQ 61 */
}

static void park_and_amplify_every_model(void) {
  static const double amp[4] = {1.5, 1.0, 0.5, 2.0}, park[4] = {0.0, 0.0, 800.0, 900.0};
  for (int k = 0; k < cm_brakeNKinds; k++) {
    cmBrake b;
    if (cm_brakeKinds[k].kind == CMB_PRESDISTRIB) {
      cmBrakePDPar p;
      cm_brakePDParDefaults(&p);
      p.pos2pMC = 120.0;
      p.tBuildUp = 0.05;
      const double t[4] = {12, 12, 6, 6};
      memcpy(p.pWB2Trq, t, sizeof t);
      b = pdBrake(&p);
      ENSURE(b.pd);
    } else {
      ENSURE(hydBrake(&b) == 0);
    }
    memcpy(b.amplify, amp, sizeof amp);
    memcpy(b.parkTrq, park, sizeof park);
    tBrakeIF bif;
    cm_brakeIFInit(&bif);
    /* parking brake alone */
    bif.Park = 0.25;
    ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
    for (int w = 0; w < 4; w++) {
      ENSURE_NEAR(bif.Trq_PB[w], 0.25 * park[w], 1e-12);
      ENSURE_NEAR(bif.Trq_tot[w], 0.25 * park[w], 1e-9);
    }
    /* with the service brake */
    bif.Pedal = 0.4;
    bif.Park = 1.0;
    bif.Trq_ext[1] = 30.0;
    run(&b, &bif, 0.001, 0.5);
    for (int w = 0; w < 4; w++) {
      double s = serviceTrq(&b, &bif, w);
      ENSURE(s > 100.0);
      ENSURE_NEAR(bif.Trq_WB[w], amp[w] * s, 1e-9 * s);
      ENSURE_NEAR(bif.Trq_PB[w], park[w], 1e-12);
      ENSURE_NEAR(bif.Trq_tot[w], amp[w] * s + park[w] + (w == 1 ? 30.0 : 0.0), 1e-9 * s);
    }
    cm_brakeFree(&b);
  }
}

/* --- reading errors of the HydESP file ------------------------------------------------- */

static int hydParText(const char* extra, const char* drop, const char* drop2, cmiDiag* dg,
                      cmBrakeHydPar* out) {
  char path[1024];
  snprintf(path, sizeof path, "%s/Misc/HydESP_Demo", cmt_datadir());
  FILE* fp = fopen(path, "r");
  if (!fp) return -9;
  static char buf[16384];
  size_t n = 0;
  char line[512];
  while (fgets(line, sizeof line, fp)) {
    if (drop && strncmp(line, drop, strlen(drop)) == 0) continue;
    if (drop2 && strncmp(line, drop2, strlen(drop2)) == 0) continue;
    size_t l = strlen(line);
    if (n + l < sizeof buf - 512) { memcpy(buf + n, line, l); n += l; }
  }
  fclose(fp);
  size_t l = strlen(extra);
  memcpy(buf + n, extra, l);
  n += l;
  cmiFile* f = NULL;
  if (cmi_readMem("hyd", buf, n, dg, &f) < 0) return -2;
  int rc = cmi_brakeHydRead(f, out, dg);
  cmi_free(f);
  return rc;
}

static int hydReadText(const char* extra, const char* drop, cmiDiag* dg) {
  cmBrakeHydPar p;
  int rc = hydParText(extra, drop, NULL, dg, &p);
  if (rc == 0) cm_brakeHydParFree(&p);
  return rc;
}

/* the PLim steady state of plimSteady with the pump of the spec's Pump.Flow.mapping
 * example at full activation, interpolated here between its dp = 100 and 200 sections
 * (6.3 and 5.1 cm3/s): Q = (6.3 + (dp - 100) / 100 * (5.1 - 6.3)) * (1 - e^...) */
static double plimSteadyMap(int standard, double* pS, double* qOut) {
  double q = 0.0, ps = 0.0, pa = 180.0;
  for (int k = 0; k < 200; k++) {
    ps = -(q / 10.0) * (q / 10.0) - q / 1e6;
    pa = 180.0 + (q / 5.0) * (q / 5.0) + q / 1e6;
    double dp = pa - ps;
    double q0 = standard ? 4.0 : 6.3 + (dp - 100.0) / 100.0 * (5.1 - 6.3);
    q = q0 * (1.0 - exp(-(ps + 0.8) / 0.3));
  }
  *pS = ps;
  *qOut = q;
  return pa;
}

static void hyd_pump_flow_mapping(void) {
  static const char map[] =
      "Pump.Flow.mapping.Kind = PressureSignal\n"
      "Pump.Flow.mapping:\n"
      "\t0 0 0\n\t0 0.25 6.4\n\t0 0.5 6.8\n\t0 1 7.0\n"
      "\t50 0 0\n\t50 0.25 5.3\n\t50 0.5 6.1\n\t50 1 6.6\n"
      "\t100 0 0\n\t100 0.25 4.0\n\t100 0.5 5.3\n\t100 1 6.3\n"
      "\t200 0 0\n\t200 0.25 1.8\n\t200 0.5 3.6\n\t200 1 5.1\n";
  double pr[2][NPRES];
  for (int i = 0; i < 2; i++) {
    double dt = kDt[i];
    cmiDiag dg;
    cmi_diagInit(&dg);
    cmBrakeHydPar p;
    int rc = hydParText(map, "Pump.qMax", "Pump.cLoss", &dg, &p);
    if (rc) fprintf(stderr, "%s", cmi_diagText(&dg));
    cmi_diagFree(&dg);
    ENSURE(rc == 0);
    ENSURE(p.puMapKind == 2);
    cmBrake b;
    ENSURE(hydFromPar(&b, &p) == 0);
    tBrakeIF bif;
    cm_brakeIFInit(&bif);
    bif.V[8] = bif.V[9] = 1.0;
    bif.V[10] = bif.V[11] = 1.0;
    bif.PumpIsOn = 1;
    run(&b, &bif, dt, 0.5);
    pr[i][0] = bif.pWB[0];
    run(&b, &bif, dt, 3.5);
    double ps, q, pa = plimSteadyMap(0, &ps, &q);
    ENSURE(pa > 180.5 && pa < 181.0);   /* about 4.4 cm3/s through PLim: + 0.77 bar */
    for (int c = 0; c < 2; c++) {
      ENSURE_NEAR(b.hyd->pNode[CMB_N_ATT + c], pa, 1e-3);
      ENSURE_NEAR(b.hyd->q[CMB_Q_PUMP + c], q, 1e-4);
    }
    /* EQ 71 with qmax = the map at dp 0, full speed (7.0): 8 V * delivery / 7 */
    ENSURE_NEAR(bif.PuRetVolt, 8.0 * b.hyd->q[CMB_NCONN] / 7.0, 1e-12);
    pr[i][1] = bif.pWB[0];
    pr[i][2] = bif.pWB[3];
    cm_brakeFree(&b);
  }
  samePressures(pr, 3, "pump flow mapping");
  /* Standard: activation -> flow only, "0 0 / 1 4": 4 cm3/s at full speed whatever dp */
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmBrakeHydPar p;
  int rc = hydParText("Pump.Flow.mapping:\n\t0 0\n\t1 4\n", "Pump.qMax", "Pump.cLoss", &dg, &p);
  cmi_diagFree(&dg);
  ENSURE(rc == 0 && p.puMapKind == 1);
  cmBrake b;
  ENSURE(hydFromPar(&b, &p) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.V[8] = bif.V[9] = 1.0;
  bif.V[10] = bif.V[11] = 1.0;
  bif.PumpIsOn = 1;
  run(&b, &bif, 0.001, 5.0);
  double ps, q, pa = plimSteadyMap(1, &ps, &q);
  ENSURE_NEAR(b.hyd->pNode[CMB_N_ATT], pa, 1e-3);
  ENSURE_NEAR(b.hyd->q[CMB_Q_PUMP], q, 1e-4);
  ENSURE_NEAR(bif.PuRetVolt, 8.0 * b.hyd->q[CMB_NCONN] / 4.0, 1e-12);
  cm_brakeFree(&b);
}

static void read_hyd_errors(void) {
  static const struct { const char *extra, *drop, *msg; } c[] = {
      {"", NULL, NULL},
      {"", "Fluid.P2.nue", "hyd: Fluid.P2.nue: missing required key"},
      {"Fluid.P2.nue = 0.9\n", "Fluid.P2.nue", ": Fluid.P2.nue: must be > 1 mm2/s"},
      {"Fluid.P2.Temp = 233.15\n", "Fluid.P2.Temp", ": Fluid.P2.Temp: must differ from Fluid.P1.Temp"},
      {"Boo.pMax = 90\n", "Boo.type", ": Boo.pMax: key is not supported by HydESP in cmsim"},
      {"Boo.type = PressureGradient\nBoo.pMax = 90\n", "Boo.type",
       "hyd: Boo.pGrad.mapping: missing required key (PressureGradient)"},
      {"Boo.type = Electric\n", "Boo.type", ": Boo.type: kind 'Electric' is not supported"},
      {"Inlet_f.deltaT.mapping:\n\t0 0.01 -0.01\n\t100 0.002 0.01\n", NULL,
       ": Inlet_f.deltaT.mapping: opening and closing times must be >= 0"},
      {"PV.deltaT.mapping:\n\t100 0.01 0.01\n\t0 0.002 0.01\n", NULL,
       ": PV.deltaT.mapping: pressure differences must rise strictly"},
      {"Inlet_r.qOriGr = 4\nInlet_r.qOriSm = 2\nInlet_r.pSm2Gr = 14\nInlet_r.pGr2Sm = 18\n", NULL,
       ": Inlet_r.qOri: give either qOri or qOriGr/qOriSm, not both"},
      {"Inlet_r.qOriGr = 4\nInlet_r.qOriSm = 2\nInlet_r.pSm2Gr = 14\nInlet_r.pGr2Sm = 12\n",
       "Inlet_r.qOri", ": Inlet_r.pGr2Sm: must not be below pSm2Gr"},
      {"Inlet_r.qOriGr = 4\nInlet_r.pSm2Gr = 14\nInlet_r.pGr2Sm = 18\n", "Inlet_r.qOri",
       "hyd: Inlet_r.qOriSm: missing required key"},
      {"Fluid.P2.nue = 1500\n", "Fluid.P2.nue", ": Fluid.P2.nue: must differ from Fluid.P1.nue"},
      {"Fluid.Ref.Temp = 0\n", "Fluid.Ref.Temp", ": Fluid.Ref.Temp: must be > 0 K"},
      {"Fluid.P1.Temp = -3\n", "Fluid.P1.Temp", ": Fluid.P1.Temp: must be > 0 K"},
      {"Inlet_f.qOriGr = 4\nInlet_f.qOriSm = 0\nInlet_f.pSm2Gr = 14\nInlet_f.pGr2Sm = 18\n",
       "Inlet_f.qOri", ": Inlet_f.qOriSm: must be > 0"},
      {"Inlet_f.qOriGr = -4\nInlet_f.qOriSm = 1\nInlet_f.pSm2Gr = 14\nInlet_f.pGr2Sm = 18\n",
       "Inlet_f.qOri", ": Inlet_f.qOriGr: must be >= 0"},
      {"Pump.Flow.mapping:\n\t0 5\n\t1 5\n", NULL,
       ": Pump.qMax: give either Pump.qMax/Pump.cLoss or Pump.Flow.mapping, not both"},
      {"Pump.Flow.mapping.Kind = PressureSignal\n", NULL,
       "hyd: Pump.Flow.mapping: missing required key (Pump.Flow.mapping.Kind)"},
      {"SV.transfer.mapping.Kind = Quadratic\n", NULL,
       ": SV.transfer.mapping.Kind: kind 'Quadratic' is not supported (supported: Standard, "
       "PressureSignal)"},
      {"SV.transfer.mapping.Kind = PressureSignal\n", NULL,
       "hyd: SV.transfer.mapping: missing required key (SV.transfer.mapping.Kind)"},
      {"SV.transfer.mapping:\n\t0 0\n\t0 1\n", NULL, ": SV.transfer.mapping:"},
  };
  for (size_t k = 0; k < sizeof c / sizeof c[0]; k++) {
    cmiDiag dg;
    cmi_diagInit(&dg);
    int rc = hydReadText(c[k].extra, c[k].drop, &dg);
    if (!c[k].msg) {
      if (rc != 0) fprintf(stderr, "%s", cmi_diagText(&dg));
      ENSURE(rc == 0);
    } else {
      if (!strstr(cmi_diagText(&dg), c[k].msg))
        fprintf(stderr, "case %zu: want '%s', got: %s", k, c[k].msg, cmi_diagText(&dg));
      ENSURE(rc == -1);
      ENSURE(strstr(cmi_diagText(&dg), c[k].msg));
    }
    cmi_diagFree(&dg);
  }
  /* a good switched-aperture set reads */
  cmiDiag dg;
  cmi_diagInit(&dg);
  ENSURE(hydReadText("Inlet_r.qOriGr = 4\nInlet_r.qOriSm = 2\nInlet_r.pSm2Gr = 14\n"
                     "Inlet_r.pGr2Sm = 18\n", "Inlet_r.qOri", &dg) == 0);
  cmi_diagFree(&dg);
}

/* the memo of a call that changed no state (brake.h): a memo-answering model and one that
 * always computes run side by side through apply, hold, a valve cycle with the pump, hold
 * again and release - every output and the whole state bit for bit the same each step; the
 * holds are answered from memo, the valve cycling is not */
static void hyd_memo_exact(void) {
  cmBrake a, b;
  ENSURE(hydBrake(&a) == 0 && hydBrake(&b) == 0);
  b.hyd->memo.off = 1;
  tBrakeIF ia, ib;
  memset(&ia, 0, sizeof ia);
  ia.T_env = 293.15;
  ib = ia;
  long hitsHold = 0, hitsCycle = 0;
  for (int i = 0; i < 6000; i++) {
    double ped = i < 200 ? 0.002 * i : i < 5000 ? 0.4 : 0.0;
    int cyc = i >= 2000 && i < 3000;
    ia.Pedal = ib.Pedal = ped;
    ia.V[0] = ib.V[0] = cyc && (i / 50) % 2 ? 1.0 : 0.0;   /* inlet FL closed */
    ia.V[4] = ib.V[4] = cyc && (i / 50) % 2 ? 1.0 : 0.0;   /* outlet FL open */
    ia.PumpIsOn = ib.PumpIsOn = cyc;
    long h0 = a.hyd->memo.hits;
    ENSURE(cm_brakeCalc(&a, &ia, 0.001) == 0 && cm_brakeCalc(&b, &ib, 0.001) == 0);
    ENSURE(memcmp(&ia, &ib, sizeof ia) == 0);
    ENSURE(memcmp(a.hyd->v, b.hyd->v, sizeof a.hyd->v) == 0 && a.hyd->nPump == b.hyd->nPump &&
           memcmp(a.hyd->vpos, b.hyd->vpos, sizeof a.hyd->vpos) == 0);
    if (a.hyd->memo.hits > h0) {
      if (cyc) hitsCycle++;
      else hitsHold++;
    }
  }
  ENSURE(hitsHold > 1500);   /* the first hold: 1,745 (after the cycle the pump speed decays for long) */
  ENSURE(hitsCycle == 0);
  ENSURE(b.hyd->memo.hits == 0);
  cm_brakeFree(&a);
  cm_brakeFree(&b);
}

const cmtTest test_brake[] = {
    {"pd_pedalpos_amplify_park", pd_pedalpos_amplify_park},
    {"pd_force_and_pmc_input", pd_force_and_pmc_input},
    {"pd_first_order_buildup", pd_first_order_buildup},
    {"pd_eq52_54_exact", pd_eq52_54_exact},
    {"park_and_amplify_every_model", park_and_amplify_every_model},
    {"read_corpus_form", read_corpus_form},
    {"read_spec_form_and_errors", read_spec_form_and_errors},
    {"read_hyd_errors", read_hyd_errors},
    {"corpus_brakes", corpus_brakes},
    {"hyd_demo_file_values", hyd_demo_file_values},
    {"hyd_memo_exact", hyd_memo_exact},
    {"hyd_parts_by_hand", hyd_parts_by_hand},
    {"hyd_pedal_step_settles", hyd_pedal_step_settles},
    {"hyd_inlet_holds_outlet_drains", hyd_inlet_holds_outlet_drains},
    {"hyd_plim_limits_buildup", hyd_plim_limits_buildup},
    {"hyd_volume_conserved_abs_cycling", hyd_volume_conserved_abs_cycling},
    {"hyd_temperature_scales_pipes", hyd_temperature_scales_pipes},
    {"hyd_pressure_gradient_booster", hyd_pressure_gradient_booster},
    {"hyd_valve_dynamics", hyd_valve_dynamics},
    {"hyd_switched_inlet_apertures", hyd_switched_inlet_apertures},
    {"hyd_transfer_mappings", hyd_transfer_mappings},
    {"hyd_pump_flow_mapping", hyd_pump_flow_mapping},
    {NULL, NULL},
};
