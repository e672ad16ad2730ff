/* test_brake.c - brake systems (spec ch. 9). Expected numbers are worked out by
 * hand in the comments from EQ 52-62, not from the code. The corpus is
 * ../shared/corpus/carmaker (CMSIM_CORPUS overrides). */
#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "brake/brake.h"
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

static const char* kHyd =
    "FileIdent = CarMaker-Brake-HydESP 3\n"
    "CircuitConfig = X\n"
    "Pedal.ratio = 3.0\n"
    "Brake.Pedal2PedalFrc = 300\n"
    "Boo.type = Mechanical\nBoo.ampli = 7\nBoo.runOut = 90\n"
    "MC.area = 4.5\nMC.xCompBore = 2\nMC.springConst = 1000\nMC.springLoad = 100\n"
    "Pist_f.area = 23.0\nPist_r.area = 10.0\nPist_f.rBrake = 0.1\nPist_r.rBrake = 0.09\n"
    "Pist_fl.ratio = 0.7\nPist_fr.ratio = 0.7\nPist_rl.ratio = 0.6\nPist_rr.ratio = 0.6\n"
    "Cyl_f.pv.mapping:\n\t0 0.00\n\t5 0.20\n\t10 0.39\n\t15 0.56\n\t20 0.72\n\t25 0.87\n"
    "\t40 1.28\n\t60 1.75\n\t80 2.15\n\t80 2.15\n\t200 3.84\n"
    "Cyl_r.pv.mapping:\n\t0 0.00\n\t5 0.09\n\t10 0.16\n\t15 0.25\n\t20 0.31\n\t25 0.38\n"
    "\t40 0.55\n\t60 0.75\n\t80 0.91\n\t200 1.69\n"
    "LPA.vMax = 5.0\nLPA.pMin = 1.0\nLPA.pMax = 5.0\n"
    "Att.dp2dv = 300.0\nSuppL.dp2dv = 50.0\n"
    "Pump.qMax = 5.0\nPump.cLoss = 0.01\nPump.Full = 0.1\nPump.Zero = 0.1\n"
    "Pump.pEdge = -0.8\nPump.p63Prcnt = -0.5\nPump.genVmax = 8.0\n"
    "Inlet_f.qOri = 4.0\nInlet_r.qOri = 4.0\nInCheckV_f.qOri = 6.0\nInCheckV_r.qOri = 6.0\n"
    "Outlet_f.qOri = 4.0\nOutlet_r.qOri = 4.0\n"
    "PV.qOri = 5.0\nPLim.qOri = 5.0\nPLim.pOpen = 180.0\nPVcheckV.qOri = 5.0\n"
    "SV.qOri = 10.0\nLPAcheckV.qOri = 6.0\n";

static int hydBrake(cmBrake* b) {
  memset(b, 0, sizeof *b);
  for (int k = 0; k < 4; k++) b->amplify[k] = 1.0;
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  int rc = cmi_readMem("hyd", kHyd, strlen(kHyd), &dg, &f);
  cmBrakeHydPar p;
  if (rc == 0) rc = cmi_brakeHydRead(f, &p, &dg);
  if (rc != 0) fprintf(stderr, "%s", cmi_diagText(&dg));
  cmi_free(f);
  cmi_diagFree(&dg);
  if (rc != 0) return -1;
  b->hyd = calloc(1, sizeof *b->hyd);
  char msg[160];
  if (!b->hyd || cm_brakeHydInit(b->hyd, &p, msg, sizeof msg) < 0) return -1;
  b->kind = CMB_HYDESP;
  return 0;
}

static void run(cmBrake* b, tBrakeIF* bif, double dt, double t) {
  int n = (int)(t / dt + 0.5);
  for (int k = 0; k < n; k++) cm_brakeCalc(b, bif, dt);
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

static void hyd_pedal_step_settles(void) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  /* small pedal: 0.01 * 300 * 3 * 7 = 63 N < spring load + c xCB = 102 N: bore open */
  bif.Pedal = 0.01;
  run(&b, &bif, 0.001, 0.1);
  ENSURE(b.hyd->mcOpen);
  ENSURE_NEAR(bif.pMC, 0.0, 0.0);
  ENSURE_NEAR(bif.pWB[0], 0.0, 1e-9);
  /* 0.5: F_BooOut = 0.5 * 300 * 3 * 7 = 3150 N (below run-out 4150 N) */
  bif.Pedal = 0.5;
  run(&b, &bif, 0.001, 1.0);
  ENSURE(!b.hyd->mcOpen);
  /* EQ 60 with the piston travel the model reports */
  double pmc = (3150.0 - 100.0 - 1000.0 * bif.PistTravel * 1e-3) / 45.0;
  ENSURE_NEAR(bif.pMC, pmc, 1e-6);
  ENSURE(bif.pMC > 60.0 && bif.pMC < 68.0);
  for (int w = 0; w < 4; w++) ENSURE_NEAR(bif.pWB[w], bif.pMC, 1e-3 * bif.pMC);
  /* p-V met in steady state: the front wheel holds V(p) of the mapping (60..80 bar:
   * 1.75 + (p - 60) * 0.4 / 20) */
  double vf = 1.75 + (bif.pWB[0] - 60.0) * 0.02;
  ENSURE_NEAR(b.hyd->v[CMB_N_WB + 0], vf, 1e-3 * vf);
  /* the piston moved by the delivered volume (wheels + attenuators p / 300): 2 mm + V / 4.5 cm2 */
  double vdel = 2.0 * bif.pMC / 300.0;
  for (int w = 0; w < 4; w++) vdel += b.hyd->v[CMB_N_WB + w];
  ENSURE_NEAR(bif.PistTravel, 2.0 + vdel / 4.5 * 10.0, 1e-3);
  /* EQ 61: FL torque = p * 1e5 * 23e-4 * 0.7 * 0.1 */
  ENSURE_NEAR(bif.Trq_WB[0], bif.pWB[0] * 1e5 * 23e-4 * 0.7 * 0.1, 1e-9);
  /* release: the fluid returns to the reservoir side, pressures back to 0 */
  bif.Pedal = 0.0;
  run(&b, &bif, 0.001, 1.0);
  ENSURE(b.hyd->mcOpen);
  for (int w = 0; w < 4; w++) ENSURE_NEAR(bif.pWB[w], 0.0, 0.05);
  cm_brakeFree(&b);
}

static void hyd_inlet_holds_outlet_drains(void) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 0.3;
  run(&b, &bif, 0.001, 0.5);
  double hold = bif.pWB[0];
  ENSURE(hold > 30.0);
  /* close the FL inlet, press harder: FL holds, FR follows */
  bif.V[0] = 1.0;
  bif.Pedal = 0.6;
  run(&b, &bif, 0.001, 0.5);
  ENSURE_NEAR(bif.pWB[0], hold, 1e-6 * hold);
  ENSURE(bif.pWB[1] > hold + 20.0);
  ENSURE_NEAR(bif.pWB[1], bif.pMC, 1e-3 * bif.pMC);
  /* open the FL outlet: FL drains into LPA 1 (FL is on circuit 1 in X) */
  double fluid0 = cm_brakeHydFluid(b.hyd);
  bif.V[4] = 1.0;
  run(&b, &bif, 0.001, 0.5);
  ENSURE(bif.pWB[0] < 5.0);
  ENSURE(b.hyd->v[CMB_N_LPA + 1] > 1.0);
  ENSURE_NEAR(b.hyd->v[CMB_N_LPA + 0], -1.0 / 1000.0, 1e-9);
  ENSURE_NEAR(cm_brakeHydFluid(b.hyd), fluid0, 1e-9);
  /* the pump returns it: LPA 1 empties below its stop volume plus a little */
  double lpa = b.hyd->v[CMB_N_LPA + 1];
  bif.V[4] = 0.0;
  bif.PumpIsOn = 1;
  run(&b, &bif, 0.001, 1.0);
  ENSURE(b.hyd->v[CMB_N_LPA + 1] < 0.5 * lpa);
  ENSURE(bif.PuRetVolt > 0.0);
  cm_brakeFree(&b);
}

static void hyd_volume_conserved_abs_cycling(void) {
  cmBrake b;
  ENSURE(hydBrake(&b) == 0);
  tBrakeIF bif;
  cm_brakeIFInit(&bif);
  bif.Pedal = 0.5;
  run(&b, &bif, 0.001, 0.2);
  double fluid0 = cm_brakeHydFluid(b.hyd);
  bif.PumpIsOn = 1;
  /* 10 Hz: 30 ms hold, 30 ms dump, 40 ms build on all four wheels, 3 s */
  for (int k = 0; k < 3000; k++) {
    int ph = k % 100;
    for (int w = 0; w < 4; w++) {
      bif.V[w] = ph < 60 ? 1.0 : 0.0;
      bif.V[4 + w] = ph >= 30 && ph < 60 ? 1.0 : 0.0;
    }
    ENSURE(cm_brakeCalc(&b, &bif, 0.001) == 0);
  }
  ENSURE_NEAR(cm_brakeHydFluid(b.hyd), fluid0, 1e-9);
  cm_brakeFree(&b);
}

static void hyd_step_size_independent(void) {
  double pw[2][4];
  const double dts[2] = {0.001, 0.0001};
  for (int i = 0; i < 2; i++) {
    cmBrake b;
    ENSURE(hydBrake(&b) == 0);
    tBrakeIF bif;
    cm_brakeIFInit(&bif);
    bif.Pedal = 0.5;
    run(&b, &bif, dts[i], 0.05);
    for (int w = 0; w < 4; w++) pw[i][w] = bif.pWB[w];
    cm_brakeFree(&b);
  }
  for (int w = 0; w < 4; w++) {
    ENSURE(pw[1][w] > 5.0);
    ENSURE_NEAR(pw[0][w], pw[1][w], 0.01 * pw[1][w]);
  }
}

const cmtTest test_brake[] = {
    {"pd_pedalpos_amplify_park", pd_pedalpos_amplify_park},
    {"pd_force_and_pmc_input", pd_force_and_pmc_input},
    {"pd_first_order_buildup", pd_first_order_buildup},
    {"read_corpus_form", read_corpus_form},
    {"read_spec_form_and_errors", read_spec_form_and_errors},
    {"corpus_brakes", corpus_brakes},
    {"hyd_parts_by_hand", hyd_parts_by_hand},
    {"hyd_pedal_step_settles", hyd_pedal_step_settles},
    {"hyd_inlet_holds_outlet_drains", hyd_inlet_holds_outlet_drains},
    {"hyd_volume_conserved_abs_cycling", hyd_volume_conserved_abs_cycling},
    {"hyd_step_size_independent", hyd_step_size_independent},
    {NULL, NULL},
};
