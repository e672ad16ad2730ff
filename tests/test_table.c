/* test_table.c - characteristic tables: 1-D lookup, regular and sectioned 2-D maps,
 * and the infofile bridge. Expected values are worked out by hand from the
 * interpolation formula or from a naive reference evaluation in this file. */
#include "util/table.h"
#include "infofile_table.h"
#include "test.h"

#include <stdlib.h>

static cmiFile* mem(const char* text, cmiDiag* dg) {
  cmiFile* f = NULL;
  cmi_diagInit(dg);
  cmi_readMem("T", text, strlen(text), dg, &f);
  return f;
}

/* naive reference: linear scan, end values held */
static double refHold(const double* x, const double* y, int n, double q) {
  if (q <= x[0]) return y[0];
  if (q >= x[n - 1]) return y[n - 1];
  for (int i = 0; i + 1 < n; i++) {
    if (q <= x[i + 1]) return y[i] + (y[i + 1] - y[i]) * (q - x[i]) / (x[i + 1] - x[i]);
  }
  return y[n - 1];
}

static void appendInt(char* buf, size_t cap, int v) {
  size_t n = strlen(buf);
  snprintf(buf + n, cap - n, " %d", v);
}

/* deterministic pseudo-random numbers in [0, 1) */
static double rnd(unsigned* s) {
  *s = *s * 1103515245u + 12345u;
  return (double)((*s >> 8) & 0xFFFFu) / 65536.0;
}

/* x = 0 1 3, y = 2 4 0: slopes 2 and -2 */
static const double X3[] = {0.0, 1.0, 3.0}, Y3[] = {2.0, 4.0, 0.0};

static void lut1_nodes(void) {
  cmuLut1 t;
  ENSURE(cmu_lut1Init(&t, X3, Y3, 3, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
  for (int i = 0; i < 3; i++) ENSURE_NEAR(cmu_lut1Eval(&t, X3[i], NULL), Y3[i], 0.0);
  ENSURE_NEAR(cmu_lut1Eval(&t, 0.5, NULL), 3.0, 1e-15);   /* (2 + 4) / 2 */
  ENSURE_NEAR(cmu_lut1Eval(&t, 2.0, NULL), 2.0, 1e-15);   /* (4 + 0) / 2 */
  ENSURE_NEAR(cmu_lut1Eval(&t, 1.5, NULL), 3.0, 1e-15);   /* 4 + 0.25 * (0 - 4) */
  ENSURE_NEAR(cmu_lut1Eval(&t, 0.25, NULL), 2.5, 1e-15);  /* 2 + 0.25 * 2 */
  cmu_lut1Free(&t);
  ENSURE(t.x == NULL && t.n == 0);
}

static void lut1_extrap(void) {
  cmuLut1 h, l;
  ENSURE(cmu_lut1Init(&h, X3, Y3, 3, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
  ENSURE(cmu_lut1Init(&l, X3, Y3, 3, CMU_EXTRAP_LINEAR) == CMU_LUT_OK);
  ENSURE_NEAR(cmu_lut1Eval(&h, -1.0, NULL), 2.0, 0.0);
  ENSURE_NEAR(cmu_lut1Eval(&h, 5.0, NULL), 0.0, 0.0);
  ENSURE_NEAR(cmu_lut1Eval(&l, -1.0, NULL), 0.0, 1e-15);  /* 2 + (-1) * 2 */
  ENSURE_NEAR(cmu_lut1Eval(&l, 5.0, NULL), -4.0, 1e-15);  /* 0 + 2 * (-2) */
  ENSURE_NEAR(cmu_lut1Eval(&l, 2.0, NULL), 2.0, 1e-15);   /* inside: no difference */
  cmu_lut1Free(&h);
  cmu_lut1Free(&l);
}

static void lut1_const(void) {
  static const double x = 7.0, y = -3.5;
  cmuLut1 t;
  ENSURE(cmu_lut1Init(&t, &x, &y, 1, CMU_EXTRAP_LINEAR) == CMU_LUT_OK);
  int hint = 99;
  ENSURE_NEAR(cmu_lut1Eval(&t, -100.0, &hint), -3.5, 0.0);
  ENSURE_NEAR(cmu_lut1Eval(&t, 7.0, NULL), -3.5, 0.0);
  ENSURE_NEAR(cmu_lut1Eval(&t, 1e9, NULL), -3.5, 0.0);
  ENSURE_NEAR(cmu_lut1Slope(&t, 3.0, NULL), 0.0, 0.0);
  cmu_lut1Free(&t);
  ENSURE(cmu_lut1Init(&t, &x, &y, 0, CMU_EXTRAP_HOLD) == CMU_LUT_EMPTY);
}

static void lut1_hint(void) {
  enum { N = 50 };
  double x[N], y[N];
  for (int i = 0; i < N; i++) {
    x[i] = 0.1 * i * i + i;
    y[i] = sin(0.7 * i);
  }
  cmuLut1 t;
  ENSURE(cmu_lut1Init(&t, x, y, N, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
  unsigned s = 1;
  int hint = -7;
  for (int k = 0; k < 2000; k++) {
    double q = -20.0 + 340.0 * rnd(&s);
    double a = cmu_lut1Eval(&t, q, &hint), b = cmu_lut1Eval(&t, q, NULL);
    ENSURE(hint >= 0 && hint <= N - 2);
    ENSURE_NEAR(a, b, 0.0);
    ENSURE_NEAR(a, refHold(x, y, N, q), 1e-12);
  }
  /* a slow sweep with a stale hint from the far end */
  hint = N - 2;
  for (double q = -1.0; q < 300.0; q += 0.37) {
    ENSURE_NEAR(cmu_lut1Eval(&t, q, &hint), refHold(x, y, N, q), 1e-12);
    ENSURE_NEAR(cmu_lut1Slope(&t, q, &hint), cmu_lut1Slope(&t, q, NULL), 0.0);
  }
  hint = 100000;
  ENSURE_NEAR(cmu_lut1Eval(&t, x[10], &hint), y[10], 0.0);
  ENSURE(hint == 10);
  cmu_lut1Free(&t);
}

/* cmu_lut1EvalHint (inline, table.h) gives cmu_lut1Eval's bits for any hint, both modes,
 * on nodes, between them, outside, with a one-point table, and keeps the hint valid */
static void lut1_eval_hint(void) {
  enum { N = 12 };
  double x[N], y[N];
  for (int i = 0; i < N; i++) {
    x[i] = 0.5 * i * i - 3.0;
    y[i] = cos(0.9 * i) * 10.0;
  }
  for (int mode = 0; mode < 2; mode++) {
    cmuLut1 t;
    ENSURE(cmu_lut1Init(&t, x, y, N, mode ? CMU_EXTRAP_LINEAR : CMU_EXTRAP_HOLD) == CMU_LUT_OK);
    unsigned s = 7;
    int hint = 3;
    for (int k = 0; k < 3000; k++) {
      /* a slow walk with jumps, now and then exactly on a node */
      double q = k % 97 == 0 ? x[k % N] : -10.0 + 80.0 * rnd(&s);
      if (k % 3) q = 0.25 * k - 12.0 - (double)(k / 300) * 30.0;
      int h0 = k % 11 == 0 ? -5 : (k % 13 == 0 ? 99 : hint);
      hint = h0;
      double a = cmu_lut1EvalHint(&t, q, &hint), b = cmu_lut1Eval(&t, q, NULL);
      ENSURE(memcmp(&a, &b, sizeof a) == 0);
      ENSURE(hint >= 0 && hint <= N - 2);
      if (!mode) ENSURE_NEAR(a, refHold(x, y, N, q), 1e-12);
    }
    cmu_lut1Free(&t);
  }
  static const double x1 = 2.0, y1 = 5.5;
  cmuLut1 c;
  ENSURE(cmu_lut1Init(&c, &x1, &y1, 1, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
  int h = 0;
  ENSURE(cmu_lut1EvalHint(&c, 3.0, &h) == 5.5);
  cmu_lut1Free(&c);
}

/* cmu_lut1EvalSlope gives the bits of cmu_lut1Slope then cmu_lut1Eval with the same hint
 * (how the spring curves called them) and leaves the same hint; without a hint those of the
 * two calls without one; both modes, nodes, outside, NaN, a one-point table */
static void lut1_eval_slope(void) {
  enum { N = 9 };
  double x[N], y[N];
  for (int i = 0; i < N; i++) {
    x[i] = 0.7 * i * i - 5.0;
    y[i] = sin(1.3 * i) * 4.0 + 0.5 * i;
  }
  for (int mode = 0; mode < 2; mode++) {
    cmuLut1 t;
    ENSURE(cmu_lut1Init(&t, x, y, N, mode ? CMU_EXTRAP_LINEAR : CMU_EXTRAP_HOLD) == CMU_LUT_OK);
    unsigned s = 11;
    int hint = 2;
    for (int k = 0; k < 2000; k++) {
      double q = k % 89 == 0 ? x[k % N] : -12.0 + 70.0 * rnd(&s);
      if (k % 4) q = 0.03 * k - 8.0;
      if (k % 501 == 0) q = NAN;
      int h0 = k % 7 == 0 ? -3 : (k % 17 == 0 ? 50 : hint);
      int h1 = h0, h2 = h0;
      double sl1, v1 = cmu_lut1EvalSlope(&t, q, &h1, &sl1);
      double sl2 = cmu_lut1Slope(&t, q, &h2), v2 = cmu_lut1Eval(&t, q, &h2);
      ENSURE(memcmp(&v1, &v2, sizeof v1) == 0 && memcmp(&sl1, &sl2, sizeof sl1) == 0);
      ENSURE(h1 == h2);
      double sl3, v3 = cmu_lut1EvalSlope(&t, q, NULL, &sl3);
      double sl4 = cmu_lut1Slope(&t, q, NULL), v4 = cmu_lut1Eval(&t, q, NULL);
      ENSURE(memcmp(&v3, &v4, sizeof v3) == 0 && memcmp(&sl3, &sl4, sizeof sl3) == 0);
      hint = h1;
    }
    cmu_lut1Free(&t);
  }
  static const double x1 = 2.0, y1 = 5.5;
  cmuLut1 c;
  ENSURE(cmu_lut1Init(&c, &x1, &y1, 1, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
  double sl;
  ENSURE(cmu_lut1EvalSlope(&c, 3.0, NULL, &sl) == 5.5 && sl == 0.0);
  cmu_lut1Free(&c);
}

/* a segment shared by tables with the same points: cmu_lut1SegHint / cmu_lut1Seg, the weight
 * of one table and cmu_lut1OnSegW of another give that table's cmu_lut1Eval bits, and the
 * hint moves as cmu_lut1Eval moves it (both modes, outside, nodes, NaN, bad hints) */
static void lut1_shared_seg(void) {
  enum { N = 7 };
  double x[N], y[N], z[N];
  for (int i = 0; i < N; i++) {
    x[i] = 1.5 * i * i - 10.0;
    y[i] = cos(0.9 * i) * 3.0;
    z[i] = 0.25 * i - sin(2.1 * i);
  }
  for (int mode = 0; mode < 2; mode++) {
    cmuLut1 t, u;
    cmutExtrap ex = mode ? CMU_EXTRAP_LINEAR : CMU_EXTRAP_HOLD;
    ENSURE(cmu_lut1Init(&t, x, y, N, ex) == CMU_LUT_OK);
    ENSURE(cmu_lut1Init(&u, x, z, N, ex) == CMU_LUT_OK);
    unsigned s = 5;
    int hint = 0;
    for (int k = 0; k < 1500; k++) {
      double q = k % 3 ? 0.04 * k - 20.0 : -30.0 + 110.0 * rnd(&s);
      if (k % 97 == 0) q = x[k % N];
      if (k % 401 == 0) q = NAN;
      int h0 = k % 11 == 0 ? -1 : (k % 13 == 0 ? 99 : hint), h1 = h0, h2 = h0;
      int i = cmu_lut1SegHint(&t, q, &h1);
      double w = cmu_lut1Weight(&t, i, q), vu = cmu_lut1OnSegW(&u, i, w);
      double vt = cmu_lut1OnSegW(&t, i, w), et = cmu_lut1Eval(&t, q, &h2);
      double eu = cmu_lut1Eval(&u, q, NULL);
      ENSURE(memcmp(&vu, &eu, sizeof vu) == 0 && memcmp(&vt, &et, sizeof vt) == 0);
      ENSURE(h1 == h2 && i == cmu_lut1Seg(&t, q, NULL));
      hint = h1;
    }
    cmu_lut1Free(&t);
    cmu_lut1Free(&u);
  }
}

static void lut1_slope(void) {
  cmuLut1 h, l;
  ENSURE(cmu_lut1Init(&h, X3, Y3, 3, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
  ENSURE(cmu_lut1Init(&l, X3, Y3, 3, CMU_EXTRAP_LINEAR) == CMU_LUT_OK);
  ENSURE_NEAR(cmu_lut1Slope(&h, 0.5, NULL), 2.0, 1e-15);   /* (4 - 2) / 1 */
  ENSURE_NEAR(cmu_lut1Slope(&h, 2.5, NULL), -2.0, 1e-15);  /* (0 - 4) / 2 */
  ENSURE_NEAR(cmu_lut1Slope(&h, 1.0, NULL), -2.0, 1e-15);  /* a node: the segment right of it */
  ENSURE_NEAR(cmu_lut1Slope(&h, 3.0, NULL), -2.0, 1e-15);  /* last node: the last segment */
  ENSURE_NEAR(cmu_lut1Slope(&h, -1.0, NULL), 0.0, 0.0);
  ENSURE_NEAR(cmu_lut1Slope(&h, 4.0, NULL), 0.0, 0.0);
  ENSURE_NEAR(cmu_lut1Slope(&l, -1.0, NULL), 2.0, 1e-15);
  ENSURE_NEAR(cmu_lut1Slope(&l, 4.0, NULL), -2.0, 1e-15);
  /* central differences away from the nodes agree */
  for (double q = 0.05; q < 3.0; q += 0.1) {
    double d = (cmu_lut1Eval(&l, q + 1e-6, NULL) - cmu_lut1Eval(&l, q - 1e-6, NULL)) / 2e-6;
    if (fabs(q - 1.0) > 1e-3) ENSURE_NEAR(cmu_lut1Slope(&l, q, NULL), d, 1e-6);
  }
  cmu_lut1Free(&h);
  cmu_lut1Free(&l);
}

static void lut1_order(void) {
  static const double xa[] = {0.0, 0.02, 0.01}, xb[] = {0.0, 1.0, 1.0, 2.0}, y[4] = {0};
  cmuLut1 t;
  ENSURE(cmu_lut1Init(&t, xa, y, 3, CMU_EXTRAP_HOLD) == 2);
  ENSURE(t.x == NULL && t.n == 0);
  ENSURE(cmu_lut1Init(&t, xb, y, 4, CMU_EXTRAP_HOLD) == 2);
  double xn[] = {0.0, 1.0, NAN};
  ENSURE(cmu_lut1Init(&t, xn, y, 3, CMU_EXTRAP_HOLD) == 2);
  /* pairs: x0 y0 x1 y1 ... */
  static const double xy[] = {0.0, 2.0, 1.0, 4.0, 3.0, 0.0}, bad[] = {1.0, 0.0, 0.5, 0.0};
  ENSURE(cmu_lut1InitPairs(&t, xy, 3, CMU_EXTRAP_HOLD) == CMU_LUT_OK);
  ENSURE_NEAR(cmu_lut1Eval(&t, 2.0, NULL), 2.0, 1e-15);
  cmu_lut1Free(&t);
  ENSURE(cmu_lut1InitPairs(&t, bad, 2, CMU_EXTRAP_HOLD) == 1);
}

static void lut1_bridge(void) {
  cmiDiag dg;
  cmiFile* f = mem("#INFOFILE1.1 (UTF-8)\nC = 5\nT:\n\t0 2\n\t1 4\n\t3 0\n", &dg);
  ENSURE(f != NULL);
  cmuLut1 t;
  ENSURE(cmi_getLut1(f, "C", CMU_EXTRAP_LINEAR, &t, &dg) == 1);
  ENSURE(t.n == 1);
  ENSURE_NEAR(cmu_lut1Eval(&t, 123.0, NULL), 5.0, 0.0);
  cmu_lut1Free(&t);
  ENSURE(cmi_getLut1(f, "T", CMU_EXTRAP_LINEAR, &t, &dg) == 1);
  ENSURE(t.n == 3 && t.extrap == CMU_EXTRAP_LINEAR);
  ENSURE_NEAR(cmu_lut1Eval(&t, 5.0, NULL), -4.0, 1e-15);
  cmu_lut1Free(&t);
  ENSURE(cmi_getLut1(f, "Absent", CMU_EXTRAP_HOLD, &t, &dg) == 0);
  ENSURE(t.x == NULL);
  ENSURE(dg.nerr == 0);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void lut1_bridge_order(void) {
  cmiDiag dg;
  cmiFile* f = mem("#INFOFILE1.1 (UTF-8)\nKey:\n\t0 0\n\t0.02 1\n\t0.01 2\n", &dg);
  ENSURE(f != NULL);
  cmuLut1 t;
  ENSURE(cmi_getLut1(f, "Key", CMU_EXTRAP_HOLD, &t, &dg) == -1);
  ENSURE(t.x == NULL);
  ENSURE_STR(cmi_diagText(&dg),
             "T:5: Key: row 3: x = 0.01 is not greater than the previous 0.02\n");
  cmi_free(f);
  cmi_diagFree(&dg);
  /* a comment line inside the block counts as a row, as in cmi_getTable */
  f = mem("Key:\n\t0 0\n\t# measured\n\t1 1\n\t1 2\n", &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_getLut1(f, "Key", CMU_EXTRAP_HOLD, &t, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:5: Key: row 4: x = 1 is not greater than the previous 1\n");
  cmi_free(f);
  cmi_diagFree(&dg);
  f = mem("Key:\n", &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_getLut1(f, "Key", CMU_EXTRAP_HOLD, &t, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:1: Key: empty table\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* grid x = 0 2 4, y = 0 1; row y = 0: 1 3 9, row y = 1: 5 7 1 */
static const double GX[] = {0.0, 2.0, 4.0}, GY[] = {0.0, 1.0};
static const double GZ[] = {1.0, 3.0, 9.0, 5.0, 7.0, 1.0};

static void map2_bilinear(void) {
  cmuMap2 m;
  cmuTabErr er;
  ENSURE(cmu_map2Init(&m, GX, 3, GY, 2, GZ, &er) == CMU_TAB_OK);
  /* (1, 0.25): along x (1+3)/2 = 2 and (5+7)/2 = 6, along y 2 + 0.25 * 4 = 3 */
  ENSURE_NEAR(cmu_map2Eval(&m, 1.0, 0.25, NULL), 3.0, 1e-14);
  /* (3, 0.5): (3+9)/2 = 6 and (7+1)/2 = 4, middle 5 */
  ENSURE_NEAR(cmu_map2Eval(&m, 3.0, 0.5, NULL), 5.0, 1e-14);
  for (int iy = 0; iy < 2; iy++) {
    for (int ix = 0; ix < 3; ix++) {
      ENSURE_NEAR(cmu_map2Eval(&m, GX[ix], GY[iy], NULL), GZ[iy * 3 + ix], 0.0);
    }
  }
  cmu_map2Free(&m);
  /* a bilinear function is reproduced exactly inside a cell */
  double z[6];
  for (int iy = 0; iy < 2; iy++) {
    for (int ix = 0; ix < 3; ix++) {
      z[iy * 3 + ix] = 1.0 + 2.0 * GX[ix] - 3.0 * GY[iy] + 0.5 * GX[ix] * GY[iy];
    }
  }
  ENSURE(cmu_map2Init(&m, GX, 3, GY, 2, z, NULL) == CMU_TAB_OK);
  ENSURE_NEAR(cmu_map2Eval(&m, 3.3, 0.7, NULL), 1.0 + 6.6 - 2.1 + 0.5 * 3.3 * 0.7, 1e-13);
  cmu_map2Free(&m);
}

static void map2_clamp(void) {
  cmuMap2 m;
  ENSURE(cmu_map2Init(&m, GX, 3, GY, 2, GZ, NULL) == CMU_TAB_OK);
  ENSURE_NEAR(cmu_map2Eval(&m, -1.0, 0.25, NULL), 2.0, 1e-14);  /* x held at 0: 1 + 0.25 * 4 */
  ENSURE_NEAR(cmu_map2Eval(&m, 10.0, 5.0, NULL), 1.0, 0.0);     /* corner (4, 1) */
  ENSURE_NEAR(cmu_map2Eval(&m, 1.0, -3.0, NULL), 2.0, 1e-14);   /* y held at 0: (1 + 3) / 2 */
  ENSURE_NEAR(cmu_map2Eval(&m, -5.0, -5.0, NULL), 1.0, 0.0);
  ENSURE_NEAR(cmu_map2Eval(&m, 5.0, 0.5, NULL), 5.0, 1e-14);    /* (9 + 1) / 2 */
  cmu_map2Free(&m);
  /* one y only: a line in x, y ignored */
  ENSURE(cmu_map2Init(&m, GX, 3, GY, 1, GZ, NULL) == CMU_TAB_OK);
  ENSURE_NEAR(cmu_map2Eval(&m, 3.0, 42.0, NULL), 6.0, 1e-14);
  cmu_map2Free(&m);
  cmuTabErr er;
  static const double xbad[] = {0.0, 2.0, 2.0};
  ENSURE(cmu_map2Init(&m, xbad, 3, GY, 2, GZ, &er) == CMU_TAB_ORDER);
  ENSURE(er.axis == 0 && er.row == 2 && er.a == 2.0 && er.b == 2.0);
  ENSURE(m.z == NULL);
}

static void map2_hint(void) {
  enum { NX = 9, NY = 6 };
  double x[NX], y[NY], z[NX * NY];
  for (int i = 0; i < NX; i++) x[i] = i * i;
  for (int j = 0; j < NY; j++) y[j] = 0.2 * j;
  for (int k = 0; k < NX * NY; k++) z[k] = cos(0.3 * k);
  cmuMap2 m;
  ENSURE(cmu_map2Init(&m, x, NX, y, NY, z, NULL) == CMU_TAB_OK);
  unsigned s = 7;
  int hint[2] = {-1, 1000};
  for (int k = 0; k < 2000; k++) {
    double qx = -5.0 + 75.0 * rnd(&s), qy = -0.2 + 1.4 * rnd(&s);
    ENSURE_NEAR(cmu_map2Eval(&m, qx, qy, hint), cmu_map2Eval(&m, qx, qy, NULL), 0.0);
    ENSURE(hint[0] >= 0 && hint[0] <= NX - 2 && hint[1] >= 0 && hint[1] <= NY - 2);
  }
  cmu_map2Free(&m);
}

static void map2_triplets(void) {
  /* the grid of map2_bilinear, rows shuffled */
  static const double xyz[] = {4, 1, 1, 0, 0, 1, 2, 1, 7, 4, 0, 9, 0, 1, 5, 2, 0, 3};
  cmuMap2 m;
  cmuTabErr er;
  ENSURE(cmu_map2FromTriplets(&m, xyz, 6, &er) == CMU_TAB_OK);
  ENSURE(m.nx == 3 && m.ny == 2);
  for (int i = 0; i < 3; i++) ENSURE(m.x[i] == GX[i]);
  for (int j = 0; j < 2; j++) ENSURE(m.y[j] == GY[j]);
  for (int k = 0; k < 6; k++) ENSURE(m.z[k] == GZ[k]);
  ENSURE_NEAR(cmu_map2Eval(&m, 1.0, 0.25, NULL), 3.0, 1e-14);
  cmu_map2Free(&m);
  /* (2, 1) left out; (0, 0) twice */
  static const double miss[] = {0, 0, 1, 0, 1, 5, 2, 0, 3, 4, 0, 9, 4, 1, 1, 2, 0.5, 6};
  ENSURE(cmu_map2FromTriplets(&m, miss, 5, &er) == CMU_TAB_MISSING);
  ENSURE(er.a == 2.0 && er.b == 1.0 && er.row == 2);
  static const double dup[] = {0, 0, 1, 0, 1, 5, 0, 0, 2};
  ENSURE(cmu_map2FromTriplets(&m, dup, 3, &er) == CMU_TAB_DUP);
  ENSURE(er.row == 2 && er.other == 0 && er.a == 0.0 && er.b == 0.0);
  /* a y that only one x has: the others miss it */
  ENSURE(cmu_map2FromTriplets(&m, miss, 6, &er) == CMU_TAB_MISSING);
  ENSURE(er.a == 0.0 && er.b == 0.5 && er.row == 0);
  ENSURE(m.z == NULL);
}

static void map2_triplets_bridge(void) {
  cmiDiag dg;
  cmiFile* f = mem("Map:\n\t500 0 -90\n\t500 1 -50\n\t1000 0 0\nDup:\n\t500 0 -90\n\t500 1 -50\n"
                   "\t1000 0 0\n\t1000 1 150\n\t500 0 -80\nOk:\n\t1000 1 150\n\t500 0 -90\n"
                   "\t1000 0 0\n\t500 1 -50\nS = 3\n", &dg);
  ENSURE(f != NULL);
  cmuMap2 m;
  ENSURE(cmi_getMap2Triplets(f, "Map", &m, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:4: Map: row 3: x = 1000 has no point for y = 1 "
                                "(the x y z rows must form a complete grid)\n");
  cmi_diagFree(&dg);
  ENSURE(cmi_getMap2Triplets(f, "Dup", &m, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg),
             "T:10: Dup: row 5: duplicate point x = 500, y = 0 (first in row 1)\n");
  cmi_diagFree(&dg);
  ENSURE(cmi_getMap2Triplets(f, "Ok", &m, &dg) == 1);
  /* (750, 0.5): at x 500 (-90-50)/2 = -70, at x 1000 (0+150)/2 = 75, middle 2.5 */
  ENSURE_NEAR(cmu_map2Eval(&m, 750.0, 0.5, NULL), 2.5, 1e-12);
  cmu_map2Free(&m);
  ENSURE(cmi_getMap2Triplets(f, "S", &m, &dg) == 1);
  ENSURE_NEAR(cmu_map2Eval(&m, -1.0, 9.0, NULL), 3.0, 0.0);
  cmu_map2Free(&m);
  ENSURE(cmi_getMap2Triplets(f, "None", &m, &dg) == 0);
  ENSURE(dg.nerr == 0);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void map2_matrix(void) {
  cmiDiag dg;
  cmiFile* f = mem("M:\n\t0 0 2 4\n\t0 1 3 9\n\t1 5 7 1\nBx:\n\t0 0 2 2\n\t0 1 3 9\n"
                   "By:\n\t0 0 2\n\t1 1 3\n\t1 5 7\nSmall:\n\t0 1\n", &dg);
  ENSURE(f != NULL);
  cmuMap2 m;
  ENSURE(cmi_getMap2Block(f, "M", &m, &dg) == 1);
  ENSURE(m.nx == 3 && m.ny == 2);
  for (int k = 0; k < 6; k++) ENSURE(m.z[k] == GZ[k]);
  ENSURE_NEAR(cmu_map2Eval(&m, 1.0, 0.25, NULL), 3.0, 1e-14);
  cmu_map2Free(&m);
  ENSURE(cmi_getMap2Block(f, "Bx", &m, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg),
             "T:6: Bx: row 1: column 4: x = 2 is not greater than the previous 2\n");
  cmi_diagFree(&dg);
  ENSURE(cmi_getMap2Block(f, "By", &m, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:11: By: row 3: y = 1 is not greater than the previous 1\n");
  cmi_diagFree(&dg);
  ENSURE(cmi_getMap2Block(f, "Small", &m, &dg) == -1);
  ENSURE(strstr(cmi_diagText(&dg), "T:13: Small: expected a matrix of at least 2 rows") != NULL);
  ENSURE(m.z == NULL);
  cmi_free(f);
  cmi_diagFree(&dg);
  /* 33 numbers in a row: more than cmi_getTable can hold, refused before reading */
  char text[400] = "W:\n\t0";
  for (int i = 1; i <= 32; i++) appendInt(text, sizeof text, i);
  strcat(text, "\n\t1");
  for (int i = 1; i <= 32; i++) strcat(text, " 0");
  strcat(text, "\n");
  f = mem(text, &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_getMap2Block(f, "W", &m, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:2: W: row 1: 33 columns, a matrix map has at most 32\n");
  cmi_free(f);
  cmi_diagFree(&dg);
  /* 32 columns are fine: 31 x points, z = x at y = 1 */
  strcpy(text, "W:\n\t0");
  for (int i = 1; i <= 31; i++) appendInt(text, sizeof text, i);
  strcat(text, "\n\t1");
  for (int i = 1; i <= 31; i++) appendInt(text, sizeof text, i);
  strcat(text, "\n");
  f = mem(text, &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_getMap2Block(f, "W", &m, &dg) == 1);
  ENSURE(m.nx == 31 && m.ny == 1);
  ENSURE_NEAR(cmu_map2Eval(&m, 17.25, 0.0, NULL), 17.25, 1e-12);
  cmu_map2Free(&m);
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void mapsec_blocks(void) {
  /* spec 8.3.1 example shape: blocks of equal speed, gas from min to max;
   * the 1000 rpm block has no point at gas 0.5 */
  static const double xyz[] = {500, 0, -90, 500, 0.5, -70, 500, 1, -50, 1000, 0, 0, 1000, 1, 150};
  cmuMapSec m;
  cmuTabErr er;
  ENSURE(cmu_mapSecFromTriplets(&m, xyz, 5, &er) == CMU_TAB_OK);
  ENSURE(m.nx == 2 && m.npt == 5 && m.off[0] == 0 && m.off[1] == 3 && m.off[2] == 5);
  ENSURE_NEAR(cmu_mapSecEval(&m, 500.0, 0.25, NULL), -80.0, 1e-12);
  ENSURE_NEAR(cmu_mapSecEval(&m, 1000.0, 0.25, NULL), 37.5, 1e-12);
  /* (750, 0.5): -70 and 75, middle 2.5 */
  ENSURE_NEAR(cmu_mapSecEval(&m, 750.0, 0.5, NULL), 2.5, 1e-12);
  /* (625, 0.25): -80 + 0.25 * (37.5 + 80) */
  ENSURE_NEAR(cmu_mapSecEval(&m, 625.0, 0.25, NULL), -50.625, 1e-12);
  ENSURE_NEAR(cmu_mapSecEval(&m, 2000.0, 2.0, NULL), 150.0, 0.0);
  ENSURE_NEAR(cmu_mapSecEval(&m, 0.0, -1.0, NULL), -90.0, 0.0);
  cmu_mapSecFree(&m);
  static const double back[] = {500, 0, 1, 1000, 0, 2, 500, 1, 3};
  ENSURE(cmu_mapSecFromTriplets(&m, back, 3, &er) == CMU_TAB_ORDER);
  ENSURE(er.axis == 0 && er.row == 2 && er.a == 500.0 && er.b == 1000.0);
  static const double ydown[] = {500, 0, 1, 500, 1, 2, 500, 0.5, 3};
  ENSURE(cmu_mapSecFromTriplets(&m, ydown, 3, &er) == CMU_TAB_ORDER);
  ENSURE(er.axis == 1 && er.row == 2 && er.a == 0.5 && er.b == 1.0);
  ENSURE(m.x == NULL);
}

static void mapsec_grid(void) {
  /* on a complete grid the sectioned map equals the bilinear one */
  enum { NX = 5, NY = 4 };
  double xyz[NX * NY * 3], x[NX], y[NY], z[NX * NY];
  for (int i = 0; i < NX; i++) x[i] = 100.0 * i + 3.0 * i * i;
  for (int j = 0; j < NY; j++) y[j] = 0.25 * j * j;
  for (int i = 0; i < NX; i++) {
    for (int j = 0; j < NY; j++) {
      double v = sin(0.9 * i + 1.7 * j);
      z[j * NX + i] = v;
      double* p = xyz + 3 * (i * NY + j);
      p[0] = x[i];
      p[1] = y[j];
      p[2] = v;
    }
  }
  cmuMap2 g;
  cmuMapSec s;
  ENSURE(cmu_map2Init(&g, x, NX, y, NY, z, NULL) == CMU_TAB_OK);
  ENSURE(cmu_mapSecFromTriplets(&s, xyz, NX * NY, NULL) == CMU_TAB_OK);
  unsigned r = 3;
  int hint[2] = {0, 0};
  for (int k = 0; k < 1000; k++) {
    double qx = -50.0 + 550.0 * rnd(&r), qy = -0.5 + 3.0 * rnd(&r);
    double a = cmu_mapSecEval(&s, qx, qy, hint);
    ENSURE_NEAR(a, cmu_mapSecEval(&s, qx, qy, NULL), 0.0);
    ENSURE_NEAR(a, cmu_map2Eval(&g, qx, qy, NULL), 1e-12);
  }
  cmu_map2Free(&g);
  cmu_mapSecFree(&s);
}

static void mapsec_bridge(void) {
  cmiDiag dg;
  cmiFile* f = mem("PowerTrain.Engine.FuelMap.Data:\n\t500.0 -10.0 0.0\n\t500.0 10.0 0.10472\n"
                   "\t800.0 -10.0 0.0\n\t800.0 3.0 0.17453\n\t800.0 40 0.47\n"
                   "Bad:\n\t500 0 1\n\t800 0 1\n\t500 1 1\n", &dg);
  ENSURE(f != NULL);
  cmuMapSec m;
  ENSURE(cmi_getMapSec(f, "PowerTrain.Engine.FuelMap.Data", &m, &dg) == 1);
  ENSURE(m.nx == 2 && m.npt == 5);
  /* (650, 0): at 500 0.10472 / 2, at 800 0.17453 * 10 / 13, middle of both */
  double want = 0.5 * (0.5 * 0.10472 + 0.17453 * 10.0 / 13.0);
  ENSURE_NEAR(cmu_mapSecEval(&m, 650.0, 0.0, NULL), want, 1e-12);
  cmu_mapSecFree(&m);
  ENSURE(cmi_getMapSec(f, "Bad", &m, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:10: Bad: row 3: x = 500 is less than the previous 800 "
                                "(rows of equal x must be consecutive, x increasing)\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

const cmtTest test_table[] = {
    {"table.lut1_nodes", lut1_nodes},
    {"table.lut1_extrap", lut1_extrap},
    {"table.lut1_const", lut1_const},
    {"table.lut1_hint", lut1_hint},
    {"table.lut1_eval_hint", lut1_eval_hint},
    {"table.lut1_slope", lut1_slope},
    {"table.lut1_eval_slope", lut1_eval_slope},
    {"table.lut1_shared_seg", lut1_shared_seg},
    {"table.lut1_order", lut1_order},
    {"table.lut1_bridge", lut1_bridge},
    {"table.lut1_bridge_order", lut1_bridge_order},
    {"table.map2_bilinear", map2_bilinear},
    {"table.map2_clamp", map2_clamp},
    {"table.map2_hint", map2_hint},
    {"table.map2_triplets", map2_triplets},
    {"table.map2_triplets_bridge", map2_triplets_bridge},
    {"table.map2_matrix", map2_matrix},
    {"table.mapsec_blocks", mapsec_blocks},
    {"table.mapsec_grid", mapsec_grid},
    {"table.mapsec_bridge", mapsec_bridge},
    {NULL, NULL},
};
