/* test_dva.c - DVA write access (spec A.3): exact arithmetic per mode, durations, ramps,
 * access points, release, replacement, capacity. Expected values are written out here from
 * the rules in dva.h, not computed by the module. */
#include "dva.h"

#include <stdlib.h>

#include "test.h"

/* a dictionary with a few model variables and a DVA table */
typedef struct fix {
  cmDict* d;
  cmDva* v;
  double x, y;
  int gear;
  float f;
  unsigned char sw;
  int qx, qy, qg, qf, qs;
} fix;

static int fixNew(fix* f, int cap) {
  memset(f, 0, sizeof *f);
  f->d = cm_dictNew();
  f->v = cm_dvaNew(cap);
  if (!f->d || !f->v) return 0;
  f->qx = cm_dictAdd(f->d, "Car.v", "m/s", CM_QDOUBLE, &f->x);
  f->qy = cm_dictAdd(f->d, "DM.Gas", "", CM_QDOUBLE, &f->y);
  f->qg = cm_dictAdd(f->d, "DM.GearNo", "", CM_QINT, &f->gear);
  f->qf = cm_dictAdd(f->d, "PT.Engine.rotv", "rad/s", CM_QFLOAT, &f->f);
  f->qs = cm_dictAdd(f->d, "DRS.Switch", "", CM_QUCHAR, &f->sw);
  return f->qx == 0 && f->qy == 1 && f->qg == 2 && f->qf == 3 && f->qs == 4;
}

static void fixFree(fix* f) {
  cm_dvaFree(f->v);
  cm_dictFree(f->d);
}

/* one cycle seen from Car.v: the model computes `model`, then DVA runs at ap */
static double cyc(fix* f, double model, cmDvaAp ap) {
  f->x = model;
  cm_dvaApply(f->v, f->d, ap);
  return f->x;
}

/* check a sequence of cycles at DM with a constant model value */
#define ENSURE_SEQ(f, model, want_)                                         \
  do {                                                                      \
    for (size_t k_ = 0; k_ < sizeof(want_) / sizeof(want_)[0]; k_++) {     \
      double got_ = cyc((f), (model), CM_DVA_DM);                           \
      if (got_ != (want_)[k_]) {                                            \
        cmt_fail(__FILE__, __LINE__, "cycle %zu: got %.17g, expected %.17g", \
                 k_ + 1, got_, (want_)[k_]);                                \
        fixFree(f);                                                         \
        return;                                                             \
      }                                                                     \
    }                                                                       \
  } while (0)

static void names(void) {
  static const char* const m[] = {"Abs", "Off", "Fac", "FacOff",
                                  "AbsRamp", "OffRamp", "FacRamp", "FacOffRamp"};
  for (int i = 0; i < 8; i++) {
    ENSURE(cm_dvaModeFromName(m[i]) == i);
    ENSURE_STR(cm_dvaModeName((cmDvaMode)i), m[i]);
    ENSURE(cm_dvaIsRamp((cmDvaMode)i) == (i >= 4));
  }
  ENSURE(CM_DVA_NMODE == 8 && cm_dvaModeFromName("FacOffRamp") == CM_DVA_FACOFFRAMP);
  ENSURE(cm_dvaModeFromName("abs") == -1 && cm_dvaModeFromName("ABS") == -1);
  ENSURE(cm_dvaModeFromName("Abs ") == -1 && cm_dvaModeFromName("") == -1);
  ENSURE(cm_dvaModeFromName(NULL) == -1);
  ENSURE(cm_dvaModeName(CM_DVA_NMODE) == NULL);
  ENSURE(cm_dvaApFromName("IO_In") == CM_DVA_IO_IN);
  ENSURE(cm_dvaApFromName("IO_Out") == CM_DVA_IO_OUT);
  ENSURE(cm_dvaApFromName("DM") == CM_DVA_DM);
  ENSURE(cm_dvaApFromName("IO_in") == -1 && cm_dvaApFromName("dm") == -1);
  ENSURE(cm_dvaApFromName(NULL) == -1);
  ENSURE_STR(cm_dvaApName(CM_DVA_IO_OUT), "IO_Out");
  ENSURE(cm_dvaApName(CM_DVA_NAP) == NULL);
}

/* Abs: value; the cycle after the duration shows the model's value again */
static void abs_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 7.0, 0, 3, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaCount(f.v) == 1 && cm_dvaActive(f.v, f.qx));
  f.x = 5.0;
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 1 && f.x == 7.0);
  ENSURE(cyc(&f, 5.0, CM_DVA_DM) == 7.0);
  ENSURE(cyc(&f, 5.0, CM_DVA_DM) == 7.0);
  ENSURE(cm_dvaCount(f.v) == 0 && !cm_dvaActive(f.v, f.qx));   /* gone after cycle 3 */
  f.x = 5.0;
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 0 && f.x == 5.0);
  ENSURE(cyc(&f, 5.5, CM_DVA_DM) == 5.5);
  fixFree(&f);
}

/* Off: current value + offset, following the model */
static void off_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_OFF, 2.5, 0, 3, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 11.0, CM_DVA_DM) == 13.5);
  ENSURE(cyc(&f, 12.0, CM_DVA_DM) == 14.5);
  ENSURE(cyc(&f, 13.0, CM_DVA_DM) == 15.5);
  ENSURE(cyc(&f, 14.0, CM_DVA_DM) == 14.0);
  fixFree(&f);
}

/* Fac: current value * factor */
static void fac_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_FAC, 0.25, 0, 2, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 8.0, CM_DVA_DM) == 2.0);
  ENSURE(cyc(&f, -6.0, CM_DVA_DM) == -1.5);
  ENSURE(cyc(&f, 8.0, CM_DVA_DM) == 8.0);
  fixFree(&f);
}

/* FacOff: <Val> is the factor, <Val2> the offset: orig * Val + Val2 */
static void facoff_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_FACOFF, 2.0, 3.0, 2, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 4.0, CM_DVA_DM) == 11.0);
  ENSURE(cyc(&f, 5.0, CM_DVA_DM) == 13.0);
  ENSURE(cyc(&f, 6.0, CM_DVA_DM) == 6.0);
  /* the same from command arguments: DVAwr Car.v FacOff 1 -0.5 10 */
  const double extra[1] = {10.0};
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FACOFF, CM_DVA_DM, 1, -0.5, extra, 1) == CM_DVA_OK);
  ENSURE(cyc(&f, 4.0, CM_DVA_DM) == 8.0);
  ENSURE(cyc(&f, 4.0, CM_DVA_DM) == 4.0);
  fixFree(&f);
}

/* AbsRamp: b = k/nramp; (1-b)*orig + b*value; nramp 4, duration 6, model 10, value 2 */
static void absramp_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABSRAMP, 2.0, 0, 6, 4, CM_DVA_DM) == CM_DVA_OK);
  /* 0.75*10+0.25*2, 0.5*10+0.5*2, 0.25*10+0.75*2, 2, 2 (held), 2, then the model */
  static const double want[] = {8.0, 6.0, 4.0, 2.0, 2.0, 2.0, 10.0};
  ENSURE_SEQ(&f, 10.0, want);
  /* the fade starts from the model's current value each cycle: model 10, 20, 30, 40 */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABSRAMP, 0.0, 0, -1, 4, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 10.0, CM_DVA_DM) == 7.5);     /* 0.75*10 */
  ENSURE(cyc(&f, 20.0, CM_DVA_DM) == 10.0);    /* 0.5*20 */
  ENSURE(cyc(&f, 30.0, CM_DVA_DM) == 7.5);     /* 0.25*30 */
  ENSURE(cyc(&f, 40.0, CM_DVA_DM) == 0.0);
  ENSURE(cyc(&f, 50.0, CM_DVA_DM) == 0.0);
  /* a ramp of 3 cycles: b = 1/3, 2/3, 1 */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABSRAMP, 1.0, 0, -1, 3, CM_DVA_DM) == CM_DVA_OK);
  for (int k = 1; k <= 5; k++) {
    double b = k >= 3 ? 1.0 : k / 3.0, m = 0.1 * k;
    ENSURE_NEAR(cyc(&f, m, CM_DVA_DM), (1 - b) * m + b * 1.0, 1e-15);
  }
  fixFree(&f);
}

/* OffRamp: orig + b*value; until released */
static void offramp_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_OFFRAMP, 8.0, 0, -1, 4, CM_DVA_DM) == CM_DVA_OK);
  static const double want[] = {3.0, 5.0, 7.0, 9.0, 9.0, 9.0};   /* 1 + 8*k/4 */
  ENSURE_SEQ(&f, 1.0, want);
  for (int k = 0; k < 1000; k++) ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 9.0);
  ENSURE(cm_dvaRelease(f.v, f.qx) == CM_DVA_OK);
  ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 1.0);
  fixFree(&f);
}

/* FacRamp: orig * ((1-b) + b*value): the factor fades from 1 to value */
static void facramp_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_FACRAMP, 3.0, 0, 5, 4, CM_DVA_DM) == CM_DVA_OK);
  static const double want[] = {15.0, 20.0, 25.0, 30.0, 30.0, 10.0};  /* 10*1.5, 10*2, ... */
  ENSURE_SEQ(&f, 10.0, want);
  fixFree(&f);
}

/* FacOffRamp: factor 1 -> Val and offset 0 -> Val2 together */
static void facofframp_mode(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  /* DVAwr Car.v FacOffRamp -1 3 4 4: factor 3, offset 4, 4 cycles */
  const double extra[2] = {4.0, 4.0};
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FACOFFRAMP, CM_DVA_DM, -1, 3.0, extra, 2) ==
         CM_DVA_OK);
  /* 10*1.5+1, 10*2+2, 10*2.5+3, 10*3+4, held */
  static const double want[] = {16.0, 22.0, 28.0, 34.0, 34.0};
  ENSURE_SEQ(&f, 10.0, want);
  fixFree(&f);
}

/* nramp 0: full effect in the first cycle; a duration shorter than the ramp cuts it */
static void ramp_edges(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABSRAMP, 2.0, 0, 2, 0, CM_DVA_DM) == CM_DVA_OK);
  static const double e0[] = {2.0, 2.0, 10.0};
  ENSURE_SEQ(&f, 10.0, e0);
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABSRAMP, 2.0, 0, 2, 4, CM_DVA_DM) == CM_DVA_OK);
  static const double e1[] = {8.0, 6.0, 10.0};
  ENSURE_SEQ(&f, 10.0, e1);
  /* nramp 1 (the corpus' `AbsRamp -1 -20 1`): full at cycle 1 */
  const double one[1] = {1.0};
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_ABSRAMP, CM_DVA_DM, -1, -20.0, one, 1) == CM_DVA_OK);
  static const double e2[] = {-20.0, -20.0};
  ENSURE_SEQ(&f, 10.0, e2);
  /* non-ramp modes ignore nramp */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_OFF, 1.0, 0, 1, 100, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 10.0, CM_DVA_DM) == 11.0);
  fixFree(&f);
}

/* the duration counts applications at the write's access point after the write */
static void write_cycle(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  /* issued in DrivMan for IO_In (whose apply already ran this cycle): starts next cycle */
  f.x = 1.0;
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_IO_IN) == 0);
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 9.0, 0, 2, 0, CM_DVA_IO_IN) == CM_DVA_OK);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 0 && f.x == 1.0);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_IO_OUT) == 0 && f.x == 1.0);
  ENSURE(cyc(&f, 1.0, CM_DVA_IO_IN) == 9.0);    /* cycle 2 */
  ENSURE(cyc(&f, 1.0, CM_DVA_IO_IN) == 9.0);    /* cycle 3 */
  ENSURE(cyc(&f, 1.0, CM_DVA_IO_IN) == 1.0);    /* cycle 4: over */
  /* issued in DrivMan for DM: its own cycle is the first of the duration */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 9.0, 0, 1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 9.0);
  ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 1.0);
  fixFree(&f);
}

/* a write is applied and counted only at its own access point */
static void access_points(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 3.0, 0, 2, 0, CM_DVA_IO_IN) == CM_DVA_OK);
  ENSURE(cm_dvaWrite(f.v, f.qy, CM_DVA_ABS, 0.5, 0, 2, 0, CM_DVA_IO_OUT) == CM_DVA_OK);
  for (int k = 0; k < 5; k++) {
    ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 1.0);    /* a write for IO_In is not applied at DM */
  }
  ENSURE(cm_dvaCount(f.v) == 2);                /* ... nor does DM count its cycles */
  f.y = 0.0;
  ENSURE(cyc(&f, 1.0, CM_DVA_IO_IN) == 3.0 && f.y == 0.0);
  f.y = 0.0;
  ENSURE(cyc(&f, 1.0, CM_DVA_IO_OUT) == 1.0 && f.y == 0.5);
  ENSURE(cyc(&f, 1.0, CM_DVA_IO_IN) == 3.0);
  ENSURE(cm_dvaCount(f.v) == 1);                /* IO_In's 2 cycles are done */
  ENSURE(cyc(&f, 1.0, CM_DVA_IO_IN) == 1.0);
  f.y = 0.0;
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_IO_OUT) == 1 && f.y == 0.5);
  ENSURE(cm_dvaCount(f.v) == 0);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_NAP) == CM_DVA_EINVAL);
  fixFree(&f);
}

/* a new write to the same quantity replaces the old one (mode, duration, ramp, point) */
static void replace(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 7.0, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 5.0, CM_DVA_DM) == 7.0);
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_OFF, 1.0, 0, 2, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaCount(f.v) == 1);
  static const double e0[] = {6.0, 6.0, 5.0};    /* the Abs write does not come back */
  ENSURE_SEQ(&f, 5.0, e0);
  /* a ramp restarts from k = 1 */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABSRAMP, 2.0, 0, -1, 4, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 10.0, CM_DVA_DM) == 8.0);
  ENSURE(cyc(&f, 10.0, CM_DVA_DM) == 6.0);
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABSRAMP, 2.0, 0, -1, 4, CM_DVA_DM) == CM_DVA_OK);
  static const double e1[] = {8.0, 6.0, 4.0, 2.0};
  ENSURE_SEQ(&f, 10.0, e1);
  /* another access point: DM no longer writes it */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 8.0, 0, -1, 0, CM_DVA_IO_IN) == CM_DVA_OK);
  ENSURE(cm_dvaCount(f.v) == 1);
  ENSURE(cyc(&f, 10.0, CM_DVA_DM) == 10.0);
  ENSURE(cyc(&f, 10.0, CM_DVA_IO_IN) == 8.0);
  /* 0 cycles cancels the earlier write and stores nothing */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 1.0, 0, 0, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaCount(f.v) == 0);
  ENSURE(cyc(&f, 10.0, CM_DVA_IO_IN) == 10.0 && cyc(&f, 10.0, CM_DVA_DM) == 10.0);
  fixFree(&f);
}

static void release(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 7.0, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaWrite(f.v, f.qy, CM_DVA_ABS, 0.5, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaWrite(f.v, f.qg, CM_DVA_ABS, 4.0, 0, 10, 0, CM_DVA_IO_IN) == CM_DVA_OK);
  ENSURE(cm_dvaCount(f.v) == 3);
  ENSURE(cm_dvaRelease(f.v, f.qx) == CM_DVA_OK);
  ENSURE(cm_dvaCount(f.v) == 2 && !cm_dvaActive(f.v, f.qx) && cm_dvaActive(f.v, f.qy));
  f.y = 0.0;
  ENSURE(cyc(&f, 5.0, CM_DVA_DM) == 5.0 && f.y == 0.5);   /* only Car.v is free again */
  ENSURE(cm_dvaRelease(f.v, f.qx) == CM_DVA_ENOENT);
  ENSURE(cm_dvaRelease(f.v, f.qf) == CM_DVA_ENOENT);
  ENSURE(cm_dvaRelease(f.v, -1) == CM_DVA_EINVAL);
  ENSURE(cm_dvaRelease(NULL, 0) == CM_DVA_EINVAL);
  cm_dvaReleaseAll(f.v);                           /* DVArel * */
  ENSURE(cm_dvaCount(f.v) == 0);
  f.y = 0.0;
  f.gear = 1;
  ENSURE(cyc(&f, 5.0, CM_DVA_DM) == 5.0 && f.y == 0.0);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_IO_IN) == 0 && f.gear == 1);
  /* the table is usable after release-all */
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 7.0, 0, 1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 5.0, CM_DVA_DM) == 7.0);
  cm_dvaReleaseAll(NULL);
  fixFree(&f);
}

static void capacity(void) {
  fix f;
  ENSURE(fixNew(&f, 4));
  ENSURE(cm_dvaCapacity(f.v) == 4);
  for (int q = 0; q < 4; q++) {
    ENSURE(cm_dvaWrite(f.v, q, CM_DVA_OFF, 1.0, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  }
  ENSURE(cm_dvaWrite(f.v, 4, CM_DVA_ABS, 1.0, 0, -1, 0, CM_DVA_DM) == CM_DVA_EFULL);
  ENSURE(cm_dvaCount(f.v) == 4 && !cm_dvaActive(f.v, 4));
  ENSURE(cm_dvaWrite(f.v, 2, CM_DVA_ABS, 1.0, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);  /* replace */
  ENSURE(cm_dvaWrite(f.v, 4, CM_DVA_ABS, 1.0, 0, 0, 0, CM_DVA_DM) == CM_DVA_OK);   /* 0 cycles */
  ENSURE(cm_dvaCount(f.v) == 4);
  ENSURE(cm_dvaRelease(f.v, 1) == CM_DVA_OK);
  ENSURE(cm_dvaWrite(f.v, 4, CM_DVA_ABS, 1.0, 0, 1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaWrite(f.v, 1, CM_DVA_ABS, 1.0, 0, 1, 0, CM_DVA_DM) == CM_DVA_EFULL);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 4);
  ENSURE(cm_dvaWrite(f.v, 1, CM_DVA_ABS, 1.0, 0, 1, 0, CM_DVA_DM) == CM_DVA_OK);  /* expired */
  fixFree(&f);
  /* the default table holds CM_DVA_CAPACITY writes */
  cmDict* d = cm_dictNew();
  cmDva* v = cm_dvaNew(0);
  static double x[CM_DVA_CAPACITY + 1];
  char name[16];
  ENSURE(d && v && cm_dvaCapacity(v) == 64);
  for (int q = 0; q <= CM_DVA_CAPACITY; q++) {
    snprintf(name, sizeof name, "Q.%d", q);
    ENSURE(cm_dictAdd(d, name, "", CM_QDOUBLE, &x[q]) == q);
    ENSURE(cm_dvaWrite(v, q, CM_DVA_ABS, q, 0, -1, 0, CM_DVA_DM) ==
           (q < CM_DVA_CAPACITY ? CM_DVA_OK : CM_DVA_EFULL));
  }
  ENSURE(cm_dvaApply(v, d, CM_DVA_DM) == CM_DVA_CAPACITY);
  ENSURE(x[63] == 63.0 && x[64] == 0.0);
  cm_dvaFree(v);
  cm_dictFree(d);
  ENSURE(cm_dvaNew(CM_DVA_MAXCAP + 1) == NULL);
  cm_dvaFree(NULL);
  ENSURE(cm_dvaCapacity(NULL) == 0);
}

static void invalid(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(NULL, 0, CM_DVA_ABS, 1, 0, 1, 0, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, -1, CM_DVA_ABS, 1, 0, 1, 0, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_NMODE, 1, 0, 1, 0, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_ABS, 1, 0, 1, 0, CM_DVA_NAP) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_ABS, 1, 0, -2, 0, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_ABSRAMP, 1, 0, 1, -1, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_ABS, NAN, 0, 1, 0, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_FAC, INFINITY, 0, 1, 0, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_FACOFF, 1, NAN, 1, 0, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_ABS, 1, NAN, 1, 0, CM_DVA_DM) == CM_DVA_OK); /* unused */
  ENSURE(cm_dvaWrite(f.v, 0, CM_DVA_ABS, 1, 0, 1, -1, CM_DVA_DM) == CM_DVA_OK);  /* unused */
  cm_dvaReleaseAll(f.v);
  /* an index the dictionary lacks is dropped at apply; the others are still written */
  ENSURE(cm_dvaWrite(f.v, 99, CM_DVA_ABS, 1, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 2, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  f.x = 0.0;
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == CM_DVA_EQIDX);
  ENSURE(f.x == 2.0 && cm_dvaCount(f.v) == 1 && !cm_dvaActive(f.v, 99));
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 1);
  ENSURE(cm_dvaApply(NULL, f.d, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaApply(f.v, NULL, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE_STR(cm_dvaStrError(CM_DVA_EFULL), "too many simultaneous DVA writes");
  fixFree(&f);
}

/* positional arguments of DVAwr (spec A.3): which extra value means what */
static void write_args(void) {
  fix f;
  const double e1[1] = {3000.0}, e2[2] = {1.0, 2.0};
  const double half[1] = {2.5}, neg[1] = {-1.0}, nan1[1] = {NAN}, off[2] = {1.0, 2.5};
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_ABS, CM_DVA_DM, -1, 0.0, NULL, 0) == CM_DVA_OK);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_ABS, CM_DVA_DM, -1, 0.0, e1, 1) == CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_OFF, CM_DVA_DM, -1, 0.0, e1, 1) == CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FAC, CM_DVA_DM, -1, 0.0, e2, 2) == CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FACOFF, CM_DVA_DM, -1, 0.0, NULL, 0) ==
         CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FACOFF, CM_DVA_DM, -1, 0.0, e2, 2) == CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_ABSRAMP, CM_DVA_DM, -1, 0.0, NULL, 0) ==
         CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_ABSRAMP, CM_DVA_DM, -1, 0.0, NULL, 1) ==
         CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FACRAMP, CM_DVA_DM, -1, 0.0, half, 1) ==
         CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_OFFRAMP, CM_DVA_DM, -1, 0.0, neg, 1) ==
         CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_OFFRAMP, CM_DVA_DM, -1, 0.0, nan1, 1) ==
         CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FACOFFRAMP, CM_DVA_DM, -1, 0.0, e1, 1) ==
         CM_DVA_EARGS);
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_FACOFFRAMP, CM_DVA_DM, -1, 0.0, off, 2) ==
         CM_DVA_EARGS);                                   /* nCyclesRamp 2.5 */
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_NMODE, CM_DVA_DM, -1, 0.0, NULL, 0) ==
         CM_DVA_EINVAL);
  /* the corpus' `DVAwr DM.Steer.Ang AbsRamp -1 8.527 3000.0`: Val2 is the ramp length */
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_ABSRAMP, CM_DVA_DM, -1, 3000.0, e1, 1) ==
         CM_DVA_OK);
  ENSURE_NEAR(cyc(&f, 0.0, CM_DVA_DM), 1.0, 1e-12);      /* b = 1/3000 */
  ENSURE_NEAR(cyc(&f, 0.0, CM_DVA_DM), 2.0, 1e-12);
  /* OffRamp 2 cycles from Val2 */
  const double two[1] = {2.0};
  ENSURE(cm_dvaWriteArgs(f.v, f.qx, CM_DVA_OFFRAMP, CM_DVA_DM, 3, 4.0, two, 1) == CM_DVA_OK);
  static const double want[] = {3.0, 5.0, 5.0, 1.0};
  ENSURE_SEQ(&f, 1.0, want);
  fixFree(&f);
}

/* int, float and uchar quantities go through cm_qSet's rounding */
static void types(void) {
  fix f;
  ENSURE(fixNew(&f, 0));
  ENSURE(cm_dvaWrite(f.v, f.qg, CM_DVA_OFF, 1.0, 0, 1, 0, CM_DVA_DM) == CM_DVA_OK);
  f.gear = 3;
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 1 && f.gear == 4);
  ENSURE(cm_dvaWrite(f.v, f.qg, CM_DVA_FAC, 1.5, 0, 1, 0, CM_DVA_DM) == CM_DVA_OK);
  f.gear = 3;
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 1 && f.gear == 5);   /* 4.5 rounds up */
  /* FacRamp on an int: 4*1.25, 4*1.5, 4*1.75, 4*2 */
  ENSURE(cm_dvaWrite(f.v, f.qg, CM_DVA_FACRAMP, 2.0, 0, -1, 4, CM_DVA_DM) == CM_DVA_OK);
  static const int eg[] = {5, 6, 7, 8, 8};
  for (int k = 0; k < 5; k++) {
    f.gear = 4;
    ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 1 && f.gear == eg[k]);
  }
  ENSURE(cm_dvaWrite(f.v, f.qf, CM_DVA_ABS, 0.1, 0, 1, 0, CM_DVA_IO_OUT) == CM_DVA_OK);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_IO_OUT) == 1 && f.f == 0.1f);
  /* `DVAwr DRS.Switch Abs -1 0` */
  f.sw = 1;
  ENSURE(cm_dvaWriteArgs(f.v, f.qs, CM_DVA_ABS, CM_DVA_DM, -1, 0.0, NULL, 0) == CM_DVA_OK);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 2 && f.sw == 0);
  fixFree(&f);
}

/* two DVA tables (two runs) do not see each other's writes */
static void independent(void) {
  fix a, b;
  ENSURE(fixNew(&a, 0));
  if (!fixNew(&b, 0)) { fixFree(&a); fixFree(&b); ENSURE(0); }
  ENSURE(cm_dvaWrite(a.v, a.qx, CM_DVA_ABS, 7.0, 0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cm_dvaCount(b.v) == 0);
  ENSURE(cyc(&b, 1.0, CM_DVA_DM) == 1.0 && cyc(&a, 1.0, CM_DVA_DM) == 7.0);
  /* the same table applied to another dictionary writes that dictionary's storage */
  b.x = 1.0;
  ENSURE(cm_dvaApply(a.v, b.d, CM_DVA_DM) == 1 && b.x == 7.0 && a.x == 7.0);
  fixFree(&a);
  fixFree(&b);
}

/* cm_dvaApply's inline test for no active writes: nothing written, 0; bad arguments still
 * CM_DVA_EINVAL; a write made, counted out or released switches between both paths */
static void apply_none(void) {
  fix f;
  ENSURE(fixNew(&f, 4));
  for (int ap = 0; ap < CM_DVA_NAP; ap++) ENSURE(cyc(&f, 3.5, (cmDvaAp)ap) == 3.5);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 0);
  ENSURE(cm_dvaApply(f.v, f.d, (cmDvaAp)CM_DVA_NAP) == CM_DVA_EINVAL);
  ENSURE(cm_dvaApply(f.v, NULL, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaApply(NULL, f.d, CM_DVA_DM) == CM_DVA_EINVAL);
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_ABS, 7.0, 0.0, 2, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 7.0);
  ENSURE(cm_dvaApply(f.v, f.d, CM_DVA_DM) == 1);       /* the second and last cycle */
  ENSURE(cm_dvaCount(f.v) == 0);
  ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 1.0);
  ENSURE(cm_dvaWrite(f.v, f.qx, CM_DVA_OFF, 1.0, 0.0, -1, 0, CM_DVA_DM) == CM_DVA_OK);
  ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 2.0);
  ENSURE(cm_dvaRelease(f.v, f.qx) == CM_DVA_OK);
  ENSURE(cyc(&f, 1.0, CM_DVA_DM) == 1.0 && cm_dvaApply(f.v, f.d, CM_DVA_DM) == 0);
  fixFree(&f);
}

const cmtTest test_dva[] = {
    {"dva.apply_none", apply_none},
    {"dva.names", names},
    {"dva.abs", abs_mode},
    {"dva.off", off_mode},
    {"dva.fac", fac_mode},
    {"dva.facoff", facoff_mode},
    {"dva.absramp", absramp_mode},
    {"dva.offramp", offramp_mode},
    {"dva.facramp", facramp_mode},
    {"dva.facofframp", facofframp_mode},
    {"dva.ramp_edges", ramp_edges},
    {"dva.write_cycle", write_cycle},
    {"dva.access_points", access_points},
    {"dva.replace", replace},
    {"dva.release", release},
    {"dva.capacity", capacity},
    {"dva.invalid", invalid},
    {"dva.write_args", write_args},
    {"dva.types", types},
    {"dva.independent", independent},
    {NULL, NULL},
};
