/* test_dict.c - data dictionary: registration, names, hash and glob lookup, typed access */
#include "dict.h"

#include <float.h>
#include <limits.h>
#include <stdlib.h>

#include "test.h"

static void add_find(void) {
  double v = 1.5, fz[2] = {3000, 3100};
  int gear = 2;
  cmDict* d = cm_dictNew();
  ENSURE(d);
  ENSURE(cm_dictCount(d) == 0);
  ENSURE(cm_dictFind(d, "Car.v") == CM_DICT_ENOENT);
  ENSURE(cm_dictAdd(d, "Car.v", "m/s", CM_QDOUBLE, &v) == 0);
  ENSURE(cm_dictAdd(d, "Car.FzFL", "N", CM_QDOUBLE, &fz[0]) == 1);
  ENSURE(cm_dictAdd(d, "Car.FzFR", "N", CM_QDOUBLE, &fz[1]) == 2);
  ENSURE(cm_dictAdd(d, "DM.GearNo", NULL, CM_QINT, &gear) == 3);
  ENSURE(cm_dictCount(d) == 4);
  ENSURE(cm_dictFind(d, "Car.v") == 0);
  ENSURE(cm_dictFind(d, "Car.FzFR") == 2);
  ENSURE(cm_dictFind(d, "DM.GearNo") == 3);
  ENSURE(cm_dictFind(d, "car.v") == CM_DICT_ENOENT);  /* case-sensitive */
  ENSURE(cm_dictFind(d, "Car.") == CM_DICT_ENOENT);
  ENSURE(cm_dictFind(d, "Car.vx") == CM_DICT_ENOENT);
  ENSURE(cm_dictFind(d, NULL) == CM_DICT_ENOENT);
  /* a token inside a longer text */
  ENSURE(cm_dictFindN(d, "Car.v>3", 5) == 0);
  ENSURE(cm_dictFindN(d, "Car.FzFL*2", 8) == 1);
  ENSURE(cm_dictFindN(d, "Car.v", 4) == CM_DICT_ENOENT);
  ENSURE_STR(cm_dictName(d, 1), "Car.FzFL");
  ENSURE_STR(cm_dictUnit(d, 1), "N");
  ENSURE_STR(cm_dictUnit(d, 3), "");                  /* NULL unit is "" */
  ENSURE(cm_dictType(d, 3) == CM_QINT);
  ENSURE(cm_dictName(d, 4) == NULL && cm_dictUnit(d, -1) == NULL);
  cm_dictFree(d);
  cm_dictFree(NULL);
}

static void names(void) {
  double x = 0;
  static const char* const bad[] = {"", "Car v", "Car\tv", "Car.v ", " Car.v", "Car\nv",
                                    "Car\x7fv", "Car\xc3\xa4v"};
  static const char* const good[] = {"Car.v", "PT.Engine.rotv", "Brake.pWB_FL", "DM.Gas",
                                     "Time", "Qu::LatDyMax", "Car.Fz<pos>", "a"};
  cmDict* d = cm_dictNew();
  ENSURE(d);
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    ENSURE(!cm_dictNameOk(bad[i]));
    ENSURE(cm_dictAdd(d, bad[i], "", CM_QDOUBLE, &x) == CM_DICT_ENAME);
  }
  ENSURE(!cm_dictNameOk(NULL));
  ENSURE(cm_dictAdd(d, NULL, "", CM_QDOUBLE, &x) == CM_DICT_ENAME);
  ENSURE(cm_dictCount(d) == 0);
  for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
    ENSURE(cm_dictNameOk(good[i]));
    ENSURE(cm_dictAdd(d, good[i], "", CM_QDOUBLE, &x) == (int)i);
  }
  cm_dictFree(d);
}

static void dup_name(void) {
  double a = 1, b = 2;
  cmDict* d = cm_dictNew();
  ENSURE(d);
  ENSURE(cm_dictAdd(d, "Car.v", "m/s", CM_QDOUBLE, &a) == 0);
  ENSURE(cm_dictAdd(d, "Car.v", "km/h", CM_QDOUBLE, &b) == CM_DICT_EDUP);
  ENSURE(cm_dictCount(d) == 1);
  ENSURE_STR(cm_dictUnit(d, 0), "m/s");       /* the first registration stays */
  ENSURE(cm_qGet(d, 0) == 1.0);
  ENSURE(cm_dictAdd(d, "car.v", "m/s", CM_QDOUBLE, &b) == 1);
  ENSURE_STR(cm_dictStrError(CM_DICT_EDUP), "quantity already registered");
  cm_dictFree(d);
}

static void bad_args(void) {
  double x = 0;
  cmDict* d = cm_dictNew();
  ENSURE(d);
  ENSURE(cm_dictAdd(NULL, "Car.v", "", CM_QDOUBLE, &x) == CM_DICT_EINVAL);
  ENSURE(cm_dictAdd(d, "Car.v", "", CM_QDOUBLE, NULL) == CM_DICT_EINVAL);
  ENSURE(cm_dictAdd(d, "Car.v", "", (cmtQType)7, &x) == CM_DICT_EINVAL);
  ENSURE(cm_dictAdd(d, "Car.v", "m\n", CM_QDOUBLE, &x) == CM_DICT_EINVAL);
  ENSURE(cm_dictCount(d) == 0);
  ENSURE(cm_dictAdd(d, "Car.v", "kg m^2", CM_QDOUBLE, &x) == 0);   /* blanks in a unit */
  ENSURE(cm_dictCount(NULL) == 0);
  ENSURE(cm_dictFind(NULL, "Car.v") == CM_DICT_ENOENT);
  cm_dictFree(d);
}

/* the registration order used by the glob tests */
static const char* const gnames[] = {
    "Time", "Car.v", "Car.FzFL", "Brake.pWB_FL", "Car.FzFR", "Brake.pWB_FR", "Brake.pWB_RL",
    "Brake.pWB_RR", "Brake.pWB", "Car2.v", "Carv", "PT.Engine.rotv", "Car.Fz.FL"};
enum { NG = sizeof gnames / sizeof gnames[0] };

static cmDict* gdict(double* store) {
  cmDict* d = cm_dictNew();
  if (!d) return NULL;
  for (int i = 0; i < NG; i++) {
    if (cm_dictAdd(d, gnames[i], "", CM_QDOUBLE, &store[i]) != i) { cm_dictFree(d); return NULL; }
  }
  return d;
}

/* the names matched by pattern, comma-separated, in result order */
static const char* globstr(const cmDict* d, const char* pattern, char* buf, size_t n) {
  int idx[NG];
  int m = cm_dictGlob(d, pattern, idx, NG);
  buf[0] = '\0';
  if (m < 0) return "ERR";
  for (int k = 0; k < m && k < NG; k++) {
    if (k) strncat(buf, ",", n - strlen(buf) - 1);
    strncat(buf, cm_dictName(d, idx[k]), n - strlen(buf) - 1);
  }
  return buf;
}

static void glob_match(void) {
  double store[NG];
  char buf[512];
  cmDict* d = gdict(store);
  ENSURE(d);
  /* '.' is an ordinary character: "Car.*" is not "Car2.v" or "Carv" */
  ENSURE_STR(globstr(d, "Car.*", buf, sizeof buf), "Car.v,Car.FzFL,Car.FzFR,Car.Fz.FL");
  ENSURE_STR(globstr(d, "Brake.pWB_*", buf, sizeof buf),
             "Brake.pWB_FL,Brake.pWB_FR,Brake.pWB_RL,Brake.pWB_RR");
  ENSURE_STR(globstr(d, "Car.FzF?", buf, sizeof buf), "Car.FzFL,Car.FzFR");
  ENSURE_STR(globstr(d, "Car?v", buf, sizeof buf), "Car.v");
  ENSURE_STR(globstr(d, "Brake.pWB_[FR]L", buf, sizeof buf), "Brake.pWB_FL,Brake.pWB_RL");
  ENSURE_STR(globstr(d, "Brake.pWB_[!F]?", buf, sizeof buf), "Brake.pWB_RL,Brake.pWB_RR");
  ENSURE_STR(globstr(d, "*rotv", buf, sizeof buf), "PT.Engine.rotv");
  ENSURE_STR(globstr(d, "Car\\.v", buf, sizeof buf), "Car.v");
  ENSURE_STR(globstr(d, "Time", buf, sizeof buf), "Time");      /* no wildcard: exact */
  ENSURE_STR(globstr(d, "Car.V*", buf, sizeof buf), "");        /* case-sensitive */
  ENSURE(cm_dictGlob(d, "*", NULL, 0) == NG);                   /* count only */
  ENSURE(cm_dictGlob(d, "Nothing.*", NULL, 0) == 0);
  /* more matches than room: the first ones in registration order, total returned */
  int idx[2] = {-1, -1};
  ENSURE(cm_dictGlob(d, "Brake.*", idx, 2) == 5);
  ENSURE(idx[0] == 3 && idx[1] == 5);
  ENSURE(cm_dictGlob(d, "", idx, 2) == CM_DICT_EINVAL);
  ENSURE(cm_dictGlob(d, NULL, idx, 2) == CM_DICT_EINVAL);
  ENSURE(cm_dictGlob(d, "*", NULL, 2) == CM_DICT_EINVAL);
  cm_dictFree(d);
}

/* enough names to rehash several times; every one still found at its index */
static void many(void) {
  enum { N = 5000 };
  static double x[N];
  char name[32];
  cmDict* d = cm_dictNew();
  ENSURE(d);
  for (int i = 0; i < N; i++) {
    snprintf(name, sizeof name, "Q.%d.x", i);
    ENSURE(cm_dictAdd(d, name, "m", CM_QDOUBLE, &x[i]) == i);
  }
  for (int i = N - 1; i >= 0; i--) {
    snprintf(name, sizeof name, "Q.%d.x", i);
    ENSURE(cm_dictFind(d, name) == i);
    ENSURE(cm_dictAdd(d, name, "m", CM_QDOUBLE, &x[i]) == CM_DICT_EDUP);
  }
  ENSURE(cm_dictFind(d, "Q.5000.x") == CM_DICT_ENOENT);
  ENSURE(cm_dictGlob(d, "Q.1??.x", NULL, 0) == 100);
  ENSURE(cm_dictCount(d) == N);
  cm_dictFree(d);
}

static void get_set(void) {
  double dv = 0.25;
  float fv = 0.5f;
  int iv = -3;
  unsigned char uv = 7;
  cmDict* d = cm_dictNew();
  ENSURE(d);
  ENSURE(cm_dictAdd(d, "D", "", CM_QDOUBLE, &dv) == 0);
  ENSURE(cm_dictAdd(d, "F", "", CM_QFLOAT, &fv) == 1);
  ENSURE(cm_dictAdd(d, "I", "", CM_QINT, &iv) == 2);
  ENSURE(cm_dictAdd(d, "U", "", CM_QUCHAR, &uv) == 3);
  ENSURE(cm_qGet(d, 0) == 0.25 && cm_qGet(d, 1) == 0.5 && cm_qGet(d, 2) == -3.0);
  ENSURE(cm_qGet(d, 3) == 7.0);
  ENSURE(isnan(cm_qGet(d, 4)) && isnan(cm_qGet(d, -1)) && isnan(cm_qGet(NULL, 0)));
  ENSURE(cm_qSet(d, 0, 0.1) == CM_DICT_OK && dv == 0.1);
  ENSURE(cm_qSet(d, 1, 0.1) == CM_DICT_OK && fv == 0.1f);
  ENSURE(cm_qSet(d, 1, 1e300) == CM_DICT_OK && isinf(fv) && fv > 0);
  ENSURE(cm_qSet(d, 1, -1e300) == CM_DICT_OK && isinf(fv) && fv < 0);
  ENSURE(cm_qSet(d, 1, (double)FLT_MAX) == CM_DICT_OK && fv == FLT_MAX);
  /* int and uchar: nearest, halves away from zero, saturated, NaN -> 0 */
  static const struct { double in; int i; unsigned char u; } cv[] = {
      {2.4, 2, 2}, {2.5, 3, 3}, {2.6, 3, 3}, {-2.5, -3, 0}, {-0.4, 0, 0}, {254.5, 255, 255},
      {300.0, 300, 255}, {1e300, INT_MAX, 255}, {-1e300, INT_MIN, 0}, {NAN, 0, 0}};
  for (size_t k = 0; k < sizeof cv / sizeof cv[0]; k++) {
    ENSURE(cm_qSet(d, 2, cv[k].in) == CM_DICT_OK);
    ENSURE(iv == cv[k].i);
    ENSURE(cm_qSet(d, 3, cv[k].in) == CM_DICT_OK);
    ENSURE(uv == cv[k].u);
  }
  ENSURE(cm_qSet(d, 4, 1.0) == CM_DICT_ERANGE);
  ENSURE(cm_qSet(d, -1, 1.0) == CM_DICT_ERANGE);
  /* the model's storage is the quantity */
  dv = 42.0;
  ENSURE(cm_qGet(d, 0) == 42.0);
  cm_dictFree(d);
}

static void columns(void) {
  double v = 0, fz = 0;
  int gear = 0;
  cmColumn col[3];
  cmDict* d = cm_dictNew();
  ENSURE(d);
  ENSURE(cm_dictAdd(d, "Car.v", "m/s", CM_QDOUBLE, &v) == 0);
  ENSURE(cm_dictAdd(d, "Car.FzFL", "N", CM_QDOUBLE, &fz) == 1);
  ENSURE(cm_dictAdd(d, "DM.GearNo", "", CM_QINT, &gear) == 2);
  const int idx[3] = {2, 0, 1};
  ENSURE(cm_dictColumns(d, idx, 3, col) == CM_DICT_OK);
  ENSURE_STR(col[0].name, "DM.GearNo");
  ENSURE(col[0].type == CM_QINT && col[0].ptr == &gear);
  ENSURE_STR(col[1].name, "Car.v");
  ENSURE_STR(col[1].unit, "m/s");
  ENSURE(col[1].ptr == &v && col[1].type == CM_QDOUBLE);
  ENSURE_STR(col[2].unit, "N");
  const int badidx[2] = {1, 3};
  ENSURE(cm_dictColumns(d, badidx, 2, col) == CM_DICT_ERANGE);
  ENSURE(cm_dictColumns(d, NULL, 0, NULL) == CM_DICT_OK);
  ENSURE(cm_dictColumn(d, 0, &col[0]) == CM_DICT_OK);
  ENSURE_STR(col[0].name, "Car.v");
  ENSURE(cm_dictColumn(d, 3, &col[0]) == CM_DICT_ERANGE);
  ENSURE_STR(cm_qTypeName(CM_QDOUBLE), "double");
  ENSURE_STR(cm_qTypeName(CM_QFLOAT), "float");
  ENSURE_STR(cm_qTypeName(CM_QINT), "int");
  ENSURE_STR(cm_qTypeName(CM_QUCHAR), "uchar");
  cm_dictFree(d);
}

/* spec 12.1 built-ins */
static void general(void) {
  double t = 1.25, dt = 0.001, tg = 2.0, wc = 3.0;
  int cyc = 1250;
  cmDict* d = cm_dictNew();
  ENSURE(d);
  ENSURE(cm_dictAddGeneral(d, &t, &dt, &cyc, &tg, &wc) == CM_DICT_OK);
  ENSURE(cm_dictCount(d) == 5);
  ENSURE(cm_qGet(d, cm_dictFind(d, "Time")) == 1.25);
  ENSURE(cm_qGet(d, cm_dictFind(d, "DeltaT")) == 0.001);
  ENSURE(cm_dictType(d, cm_dictFind(d, "CycleNo")) == CM_QINT);
  ENSURE(cm_qGet(d, cm_dictFind(d, "CycleNo")) == 1250.0);
  ENSURE(cm_qGet(d, cm_dictFind(d, "Time.Global")) == 2.0);
  ENSURE(cm_qGet(d, cm_dictFind(d, "Time.WC")) == 3.0);
  ENSURE_STR(cm_dictUnit(d, cm_dictFind(d, "Time")), "s");
  ENSURE_STR(cm_dictUnit(d, cm_dictFind(d, "CycleNo")), "-");
  ENSURE(cm_dictAddGeneral(d, &t, NULL, NULL, NULL, NULL) == CM_DICT_EDUP);
  cm_dictFree(d);
  d = cm_dictNew();
  ENSURE(d);
  ENSURE(cm_dictAddGeneral(d, &t, &dt, &cyc, NULL, NULL) == CM_DICT_OK);
  ENSURE(cm_dictCount(d) == 3 && cm_dictFind(d, "Time.WC") == CM_DICT_ENOENT);
  cm_dictFree(d);
}

/* two runs in one process share nothing */
static void independent(void) {
  double a = 1, b = 2, c = 3;
  cmDict* d1 = cm_dictNew();
  cmDict* d2 = cm_dictNew();
  ENSURE(d1 && d2);
  ENSURE(cm_dictAdd(d1, "Car.v", "m/s", CM_QDOUBLE, &a) == 0);
  ENSURE(cm_dictAdd(d2, "Car.v", "km/h", CM_QDOUBLE, &b) == 0);  /* no EDUP across dicts */
  ENSURE(cm_dictAdd(d2, "Car.ax", "m/s^2", CM_QDOUBLE, &c) == 1);
  ENSURE(cm_dictCount(d1) == 1 && cm_dictCount(d2) == 2);
  ENSURE(cm_dictFind(d1, "Car.ax") == CM_DICT_ENOENT);
  ENSURE(cm_qSet(d1, 0, 10.0) == CM_DICT_OK);
  ENSURE(a == 10.0 && b == 2.0);
  ENSURE_STR(cm_dictUnit(d1, 0), "m/s");
  ENSURE_STR(cm_dictUnit(d2, 0), "km/h");
  cm_dictFree(d1);
  ENSURE(cm_dictFind(d2, "Car.v") == 0 && cm_qGet(d2, 0) == 2.0);
  cm_dictFree(d2);
}

const cmtTest test_dict[] = {
    {"dict.add_find", add_find},
    {"dict.names", names},
    {"dict.dup", dup_name},
    {"dict.bad_args", bad_args},
    {"dict.glob", glob_match},
    {"dict.many", many},
    {"dict.get_set", get_set},
    {"dict.columns", columns},
    {"dict.general", general},
    {"dict.independent", independent},
    {NULL, NULL},
};
