/* test_result.c - result reader (ERG, FORTRAN_Binary_Data, CSV, csv.gz) and cmsim diff's
 * comparison: corpus files, write-and-read-back, interpolation, tolerances, windows */
#include "result_diff.h"
#include "result_read.h"
#include "output/output.h"
#include "test.h"

#include <stdint.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#define CORPUS "../shared/corpus/carmaker"

/* ---- helpers ---- */

static const char* tpath(char* out, size_t n, const char* file) {
  snprintf(out, n, "%s/%s", cmt_tmpdir(), file);
  return out;
}

static int writeFile(const char* path, const void* p, size_t n) {
  FILE* f = fopen(path, "wb");
  if (!f) return -1;
  size_t k = fwrite(p, 1, n, f);
  return fclose(f) == 0 && k == n ? 0 : -1;
}

static int writeText(const char* path, const char* s) { return writeFile(path, s, strlen(s)); }

static long fileSize(const char* path) {
  struct stat st;
  return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static char* dupS(const char* s) {
  size_t n = strlen(s) + 1;
  char* p = malloc(n);
  if (p) memcpy(p, s, n);
  return p;
}

/* an in-memory result: names "a,b,c", nrow rows of ncol values row-major */
static void mkResult(cmrResult* r, const char* path, int ncol, const char* const* names,
                     const double* v, size_t nrow) {
  memset(r, 0, sizeof *r);
  r->path = dupS(path);
  r->ncol = ncol;
  r->nrow = nrow;
  r->name = calloc((size_t)ncol, sizeof *r->name);
  r->unit = calloc((size_t)ncol, sizeof *r->unit);
  r->type = calloc((size_t)ncol, sizeof *r->type);
  r->col = calloc((size_t)ncol, sizeof *r->col);
  for (int i = 0; i < ncol; i++) {
    r->name[i] = dupS(names[i]);
    r->unit[i] = dupS("");
    r->type[i] = dupS("");
    r->col[i] = malloc((nrow ? nrow : 1) * sizeof(double));
    for (size_t j = 0; j < nrow; j++) r->col[i][j] = v[j * (size_t)ncol + (size_t)i];
  }
  r->tcol = cmr_find(r, "Time");
}

/* ---- real CarMaker files ---- */

static int haveCorpus(void) { return access(CORPUS, R_OK) == 0; }

static void corpus_erg(void) {
  if (!haveCorpus()) return;                       /* the corpus is beside the repository */
  char err[512];
  cmrResult r;
  const char* aero = CORPUS "/Abd-Alfatah__Collision_avoidance_system/SimOutput/"
                            "DESKTOP-1IEIJRA/ModelCheck/Aero.erg";
  ENSURE(cmr_read(aero, &r, err, sizeof err) == 0);
  /* rows = (size - 16) / record size, 23 Float columns = 92 bytes */
  ENSURE(r.ncol == 23);
  ENSURE(r.nrow == (size_t)(fileSize(aero) - 16) / 92);
  ENSURE(r.nrow == 101);
  ENSURE_STR(r.name[0], "tau");
  ENSURE_STR(r.unit[0], "deg");
  ENSURE_STR(r.name[7], "cDragA");
  ENSURE_STR(r.unit[7], "m^2");
  ENSURE_STR(r.unit[1], "");
  ENSURE_STR(r.type[22], "Float");
  ENSURE_STR(r.name[22], "tau2_1");
  ENSURE(r.tcol == -1);
  ENSURE(r.tail == 0);
  ENSURE_STR(r.format, "erg");
  /* first record: ff ff 33 c3 = -179.99998f */
  ENSURE(r.col[0][0] == (double)-179.99998f);
  cmr_free(&r);

  const char* susp = CORPUS "/often-called-pk__Kia_Niro_EV_carmaker/SimOutput/Kiran_S16/"
                            "ModelCheck/SuspForceEl_VelForce.erg";
  ENSURE(cmr_read(susp, &r, err, sizeof err) == 0);
  ENSURE(r.ncol == 282);
  ENSURE(r.nrow == (size_t)(fileSize(susp) - 16) / 1128);
  ENSURE(r.nrow == 101);
  ENSURE(r.tcol == 0);
  ENSURE_STR(r.name[1], "SuspFL.q0");
  ENSURE_STR(r.unit[1], "mm");
  ENSURE(r.col[0][0] == 10030.0);                 /* 00 b8 1c 46 */
  ENSURE(r.col[2][0] == (double)-1.2f);           /* 9a 99 99 bf */
  cmr_free(&r);

  /* ".erg.info" names its .erg */
  char p[600];
  snprintf(p, sizeof p, "%s.info", susp);
  ENSURE(cmr_read(p, &r, err, sizeof err) == 0);
  ENSURE(r.ncol == 282);
  cmr_free(&r);

  const char* none = CORPUS "/often-called-pk__Kia_Niro_EV_carmaker/SimOutput/Kiran_S16/"
                            "ModelCheck/DriveUnitMount_rigid.erg";
  ENSURE(cmr_read(none, &r, err, sizeof err) == 0);
  ENSURE(r.ncol == 0);
  ENSURE(r.nrow == 0);
  cmr_free(&r);
}

/* the real 143-column CM 10 info (Double, Float, UChar, Char, UInt, UShort, ULongLong and
 * a "4 Bytes" $none$ padding column) over a made-up 2-row .erg of 600-byte records */
static void corpus_padding(void) {
  if (!haveCorpus()) return;
  const char* info = CORPUS "/MallikarjunGM__Submission_IPG/SimOutput/G3/20211125/"
                            "100ft_231627.erg.info";
  char p[600], ip[700], err[1400];
  tpath(p, sizeof p, "100ft.erg");
  snprintf(ip, sizeof ip, "%s.info", p);
  FILE* in = fopen(info, "rb");
  ENSURE(in != NULL);
  static char text[20000];
  size_t n = fread(text, 1, sizeof text, in);
  fclose(in);
  ENSURE(writeFile(ip, text, n) == 0);
  unsigned char erg[16 + 2 * 600] = {'C', 'M', '-', 'E', 'R', 'G', 0, 0, 1, 0, 600 & 255, 600 >> 8};
  ENSURE(writeFile(p, erg, sizeof erg) == 0);
  cmrResult r;
  ENSURE(cmr_read(p, &r, err, sizeof err) == 0);
  ENSURE(r.ncol == 142);                           /* the padding column is dropped */
  ENSURE(r.nrow == 2);
  ENSURE(r.tcol == 5);                             /* Time is column 6 */
  ENSURE(cmr_find(&r, "$none$") < 0);
  cmr_free(&r);
  /* a header record size that does not match the info */
  erg[10] = 0x5c;
  erg[11] = 0x02;
  ENSURE(writeFile(p, erg, sizeof erg) == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  char want[1400];
  snprintf(want, sizeof want, "%s: record size 604 in the header, 600 from %s", p, ip);
  ENSURE_STR(err, want);
}

static void erg_types(void) {
  int pad;
  ENSURE(cmr_ergTypeSize("Double", &pad) == 8 && !pad);
  ENSURE(cmr_ergTypeSize("ULongLong", &pad) == 8 && !pad);
  ENSURE(cmr_ergTypeSize("UShort", &pad) == 2);
  ENSURE(cmr_ergTypeSize("Char", &pad) == 1);
  ENSURE(cmr_ergTypeSize("3 Bytes", &pad) == 3 && pad);
  ENSURE(cmr_ergTypeSize("8 Bytes", &pad) == 8 && pad);
  ENSURE(cmr_ergTypeSize("Double ", &pad) == 0);
  ENSURE(cmr_ergTypeSize("Bytes", &pad) == 0);
}

/* ---- cmsim's own writers, read back ---- */

static void roundtrip(void) {
  double t = 0, d = 0;
  float f = 0;
  int k = 0;
  unsigned char u = 0;
  cmColumn c[] = {
    {"Time", "s", CM_QDOUBLE, &t},  {"Car.d", "m", CM_QDOUBLE, &d}, {"Car.f", "N", CM_QFLOAT, &f},
    {"Gear", "", CM_QINT, &k},      {"Sw", "-", CM_QUCHAR, &u},
  };
  const char* kinds[] = {"erg", "csv", "csv.gz"};
  const char* ext[] = {".erg", ".csv", ".csv.gz"};
  char err[512], base[600], p[700];
  for (int kk = 0; kk < 3; kk++) {
    snprintf(base, sizeof base, "%s/rt%d", cmt_tmpdir(), kk);
    cmoWriter* w;
    ENSURE(cmo_open(&w, kinds[kk], base, c, 5, NULL, err, sizeof err) == 0);
    for (int i = 0; i < 4; i++) {
      t = 0.1 * i;
      d = 1.0 / 3.0 + i;
      f = 0.1f * (float)i - 2.5f;
      k = -3 + i;
      u = (unsigned char)(250 + i);
      ENSURE(cmo_row(w) == 0);
    }
    ENSURE(cmo_close(w, 1, NULL, err, sizeof err) == 0);
    snprintf(p, sizeof p, "%s%s", base, ext[kk]);
    cmrResult r;
    ENSURE(cmr_read(p, &r, err, sizeof err) == 0);
    ENSURE_STR(r.format, kinds[kk]);
    ENSURE(r.ncol == 5);
    ENSURE(r.nrow == 4);
    ENSURE(r.tcol == 0);
    ENSURE_STR(r.name[2], "Car.f");
    ENSURE_STR(r.unit[2], "N");
    ENSURE_STR(r.unit[3], "");
    ENSURE_STR(r.unit[4], "-");
    if (kk == 0) {
      ENSURE_STR(r.type[1], "Double");
      ENSURE_STR(r.type[2], "Float");
      ENSURE_STR(r.type[3], "Int");
      ENSURE_STR(r.type[4], "UChar");
    }
    for (int i = 0; i < 4; i++) {
      ENSURE(r.col[0][i] == 0.1 * i);
      ENSURE(r.col[1][i] == 1.0 / 3.0 + i);
      /* CSV keeps the float's shortest decimal: it reads back as that float */
      ENSURE((float)r.col[2][i] == 0.1f * (float)i - 2.5f);
      if (kk == 0) ENSURE(r.col[2][i] == (double)(0.1f * (float)i - 2.5f));
      ENSURE(r.col[3][i] == -3 + i);
      ENSURE(r.col[4][i] == 250 + i);
    }
    cmr_free(&r);
  }
}

/* a big-endian ERG written by hand: Double, Int, Short, "2 Bytes" padding, UChar */
static void bigendian(void) {
  char p[600], ip[700], err[800];
  tpath(p, sizeof p, "be.erg");
  snprintf(ip, sizeof ip, "%s.info", p);
  ENSURE(writeText(ip, "#INFOFILE1.1 - Do not remove this line!\n\nFile.Format = erg\n"
                       "File.ByteOrder = BigEndian\n\nFile.At.1.Name = Time\n"
                       "File.At.1.Type = Double\nQuantity.Time.Unit = s\n\n"
                       "File.At.2.Name = n\nFile.At.2.Type = Int\n\n"
                       "File.At.3.Name = s\nFile.At.3.Type = Short\n\n"
                       "File.At.4.Name = $none$\nFile.At.4.Type = 2 Bytes\n\n"
                       "File.At.5.Name = c\nFile.At.5.Type = UChar\n\n") == 0);
  /* record 8 + 4 + 2 + 2 + 1 = 17 bytes; one row: 1.5, -2, -300, pad, 7; and 3 bytes extra */
  unsigned char erg[16 + 17 + 3] = {'C', 'M', '-', 'E', 'R', 'G', 0, 0, 1, 1, 0, 17, 0, 0, 0, 0,
                                    0x3f, 0xf8, 0, 0, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0xfe,
                                    0xfe, 0xd4, 0xaa, 0xaa, 7, 1, 2, 3};
  ENSURE(writeFile(p, erg, sizeof erg) == 0);
  cmrResult r;
  ENSURE(cmr_read(p, &r, err, sizeof err) == 0);
  ENSURE(r.bigendian == 1);
  ENSURE(r.ncol == 4);
  ENSURE(r.nrow == 1);
  ENSURE(r.tail == 3);
  ENSURE(r.col[0][0] == 1.5);
  ENSURE(r.col[1][0] == -2);
  ENSURE(r.col[2][0] == -300);
  ENSURE(r.col[3][0] == 7);
  cmr_free(&r);
  /* the header says little endian, the info BigEndian */
  erg[9] = 0;
  ENSURE(writeFile(p, erg, sizeof erg) == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  char want[800];
  snprintf(want, sizeof want, "%s: the header says little endian, File.ByteOrder BigEndian", p);
  ENSURE_STR(err, want);
  /* an unknown type */
  ENSURE(writeText(ip, "File.Format = erg\nFile.At.1.Name = x\nFile.At.1.Type = Double \n"
                       "File.At.2.Name = y\nFile.At.2.Type = Quad\n") == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  snprintf(want, sizeof want, "%s: File.At.2.Type: unknown type 'Quad'", ip);
  ENSURE_STR(err, want);
  tpath(p, sizeof p, "nosuch.erg");
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  snprintf(want, sizeof want, "%s: cannot open: No such file or directory", p);
  ENSURE_STR(err, want);
}

/* IPGKinematics: FORTRAN_Binary_Data, "Key=value" padded with blanks, no types */
static void fortran(void) {
  char p[600], ip[700], err[800];
  tpath(p, sizeof p, "kin.erg");
  snprintf(ip, sizeof ip, "%s.info", p);
  ENSURE(writeText(ip, "#kinematics  Dateibeschreibung\n\nFile.Format=FORTRAN_Binary_Data     \n"
                       "File.ByteOrder=LittleEndian         \n\n"
                       "File.At.1.Name=WheelTravel.Left           \n"
                       "Quantity.WheelTravel.Left.Unit=mm         \n\n"
                       "File.At.2.Name=ToeAngle.Left              \n") == 0);
  unsigned char d[3 * 16];
  for (int i = 0; i < 3; i++) {
    unsigned char* q = d + 16 * i;
    float v[2] = {(float)i * 10.0f - 10.0f, 0.25f * (float)i};
    uint32_t n = 8;
    memcpy(q, &n, 4);                              /* the host is little endian here */
    memcpy(q + 4, v, 8);
    memcpy(q + 12, &n, 4);
  }
  ENSURE(writeFile(p, d, sizeof d) == 0);
  cmrResult r;
  ENSURE(cmr_read(p, &r, err, sizeof err) == 0);
  ENSURE_STR(r.format, "fortran");
  ENSURE(r.ncol == 2);
  ENSURE(r.nrow == 3);
  ENSURE_STR(r.name[0], "WheelTravel.Left");
  ENSURE_STR(r.unit[0], "mm");
  ENSURE_STR(r.type[1], "Float");
  ENSURE(r.col[0][2] == 10.0);
  ENSURE(r.col[1][1] == 0.25);
  cmr_free(&r);
  d[16 + 12] = 9;                                  /* broken frame of record 2 */
  ENSURE(writeFile(p, d, sizeof d) == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  char want[800];
  snprintf(want, sizeof want, "%s: record 2: bad FORTRAN record frame", p);
  ENSURE_STR(err, want);
}

static void csv_plain(void) {
  char p[600], err[800];
  cmrResult r;
  /* no units line, CRLF, ';' separator, nan / inf / empty */
  tpath(p, sizeof p, "plain.csv");
  ENSURE(writeText(p, "Time;x;y\r\n0;1;nan\r\n0.5;-inf;\r\n") == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == 0);
  ENSURE(r.ncol == 3 && r.nrow == 2 && r.tcol == 0);
  ENSURE_STR(r.unit[1], "");
  ENSURE(r.col[1][0] == 1 && isinf(r.col[1][1]) && r.col[1][1] < 0);
  ENSURE(isnan(r.col[2][0]) && isnan(r.col[2][1]));
  cmr_free(&r);
  /* a units line that is all empty */
  ENSURE(writeText(p, "Time,x\n,\n0,1\n") == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == 0);
  ENSURE(r.nrow == 1);
  cmr_free(&r);
  ENSURE(writeText(p, "Time,x\ns,m\n0,1\n1\n") == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  char want[800];
  snprintf(want, sizeof want, "%s:4: 1 fields, the header has 2", p);
  ENSURE_STR(err, want);
  ENSURE(writeText(p, "Time,x\ns,m\n0,1\n1,2x\n") == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  snprintf(want, sizeof want, "%s:4: field 2 (x): '2x' is not a number", p);
  ENSURE_STR(err, want);
  ENSURE(writeText(p, "") == 0);
  ENSURE(cmr_read(p, &r, err, sizeof err) == -1);
  snprintf(want, sizeof want, "%s: empty file", p);
  ENSURE_STR(err, want);
}

/* ---- comparison ---- */

static void interp(void) {
  const double t[] = {0, 1, 2, 2, 4};
  const double v[] = {0, 10, 20, 30, 50};
  size_t h = 0;
  ENSURE(cmr_interp(t, v, 5, 0.25, &h) == 2.5);
  ENSURE(cmr_interp(t, v, 5, 1, &h) == 10);
  ENSURE(cmr_interp(t, v, 5, 3, &h) == 40);        /* after the repeated stamp: its last value */
  ENSURE(cmr_interp(t, v, 5, 0.5, &h) == 5);       /* going back */
  ENSURE(cmr_interp(t, v, 5, -1, NULL) == 0);      /* clamped */
  ENSURE(cmr_interp(t, v, 5, 9, NULL) == 50);
  const double w[] = {0, 0.1, 0.2, 0.30000000000000004, 0.4};
  /* an exact time stamp returns its sample bit for bit */
  ENSURE(cmr_interp(w, v, 5, 0.30000000000000004, NULL) == 30);
}

static void tolparse(void) {
  cmrDiffOpt o;
  cmr_diffOptInit(&o);
  char err[600];
  double a, r;
  ENSURE(cmr_tolParse(&o, "Car.a*=0.05,0.01", err, sizeof err) == 0);
  ENSURE(cmr_tolParse(&o, "Car.ax=1e-3;Car.v=2", err, sizeof err) == 0);
  ENSURE(o.ntol == 3);
  cmr_tolFor(&o, "Car.ay", &a, &r);
  ENSURE(a == 0.05 && r == 0.01);
  cmr_tolFor(&o, "Car.ax", &a, &r);                /* the last match wins, rtol global */
  ENSURE(a == 1e-3 && r == 1e-9);
  cmr_tolFor(&o, "Car.vx", &a, &r);                /* no pattern: the global one */
  ENSURE(a == 1e-12 && r == 1e-9);
  ENSURE(cmr_tolParse(&o, "x", err, sizeof err) == -1);
  ENSURE_STR(err, "bad tolerance 'x': expected PATTERN=ATOL[,RTOL]");
  ENSURE(cmr_tolParse(&o, "=1", err, sizeof err) == -1);
  ENSURE_STR(err, "bad tolerance '=1': expected PATTERN=ATOL[,RTOL]");
  ENSURE(cmr_tolParse(&o, "x=1,2,3", err, sizeof err) == -1);
  ENSURE_STR(err, "bad tolerance 'x=1,2,3': expected PATTERN=ATOL[,RTOL]");
  ENSURE(cmr_tolParse(&o, "x=-1", err, sizeof err) == -1);
  ENSURE_STR(err, "bad tolerance 'x=-1': ATOL '-1' is not a number >= 0");
  ENSURE(cmr_tolParse(&o, "x=", err, sizeof err) == -1);
  ENSURE_STR(err, "bad tolerance 'x=': ATOL '' is not a number >= 0");
  ENSURE(cmr_tolParse(&o, "a=1;x=1,nan", err, sizeof err) == -1);
  ENSURE_STR(err, "bad tolerance 'x=1,nan': RTOL 'nan' is not a number >= 0");
  ENSURE(cmr_tolParse(&o, "", err, sizeof err) == -1);
  ENSURE_STR(err, "bad tolerance '': expected PATTERN=ATOL[,RTOL]");
  ENSURE(cmr_parseTolNum("1e-3", &a) == 0 && a == 1e-3);
  ENSURE(cmr_parseTolNum("inf", &a) == -1);
  ENSURE(cmr_parseTolNum("1x", &a) == -1);
  cmr_diffOptFree(&o);
}

/* A: x = t^2 at 0, 1, 2; B: the same at a 0.5 step. B's samples at 0.5 and 1.5 against A
 * interpolated: 0.5 vs 0.25 and 2.5 vs 2.25, so the largest deviation is 0.25 at t = 0.5 */
static void timebase(void) {
  const char* na[] = {"Time", "x", "y"};
  const double va[] = {0, 0, 1, 1, 1, 1, 2, 4, 1};
  const char* nb[] = {"y", "Time", "x"};
  const double vb[] = {1, 0, 0, 1, 0.5, 0.25, 1, 1, 1, 1, 1.5, 2.25, 1, 2, 4};
  cmrResult a, b;
  mkResult(&a, "A", 3, na, va, 3);
  mkResult(&b, "B", 3, nb, vb, 5);
  cmrDiffOpt o;
  cmr_diffOptInit(&o);
  cmrDiffReport rep;
  char err[600];
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_DIFF);
  ENSURE(rep.nq == 2 && rep.ndiff == 1 && rep.bytime && !rep.rangediff);
  ENSURE_STR(rep.q[0].name, "x");
  ENSURE(rep.q[0].ia == 1 && rep.q[0].ib == 2);
  ENSURE(rep.q[0].npts == 5 && rep.q[0].nout == 2);
  ENSURE(rep.q[0].maxdev == 0.25 && rep.q[0].tmax == 0.5);
  ENSURE(rep.q[0].amax == 0.5 && rep.q[0].bmax == 0.25);
  ENSURE(rep.q[0].tfirst == 0.5);
  ENSURE(!rep.q[1].differs && rep.q[1].maxdev == 0);
  ENSURE(rep.npa == 3 && rep.npb == 5);
  cmr_diffFree(&rep);
  /* atol 0.25 covers it; rtol 0.1 of max(2.5, 2.25) = 0.25 also */
  o.atol = 0.25;
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_SAME);
  cmr_diffFree(&rep);
  o.atol = 0;
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_DIFF);
  ENSURE(rep.q[0].nout == 2);
  cmr_diffFree(&rep);
  ENSURE(cmr_tolParse(&o, "x=0,0.11", err, sizeof err) == 0);
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_DIFF);   /* 0.5 vs 0.25 stays */
  ENSURE(rep.q[0].nout == 1 && rep.q[0].tfirst == 0.5);
  cmr_diffFree(&rep);
  /* window [1, 2]: only 1.5 differs */
  o.from = 1;
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_SAME);
  ENSURE(rep.t0 == 1 && rep.t1 == 2 && rep.npa == 2 && rep.npb == 3);
  ENSURE(rep.q[0].maxdev == 0.25 && rep.q[0].tmax == 1.5);
  cmr_diffFree(&rep);
  o.from = 3;
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_FAIL);
  ENSURE_STR(err, "no common time span: A 0 .. 2 s, B 0 .. 2 s");
  cmr_diffFree(&rep);
  cmr_diffOptFree(&o);
  cmr_free(&a);
  cmr_free(&b);
}

/* -q selection, quantities of one file only, strict, units, time ranges */
static void selection(void) {
  const char* na[] = {"Time", "Car.vx", "Car.ax", "Only.A"};
  const double va[] = {0, 1, 2, 3, 1, 1, 2, 3};
  const char* nb[] = {"Time", "Car.vx", "Car.ax", "Only.B"};
  const double vb[] = {0, 1, 2.5, 3, 1, 1, 2.5, 3};
  cmrResult a, b;
  mkResult(&a, "A", 4, na, va, 2);
  mkResult(&b, "B", 4, nb, vb, 2);
  cmrDiffOpt o;
  cmr_diffOptInit(&o);
  cmrDiffReport rep;
  char err[600];
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_DIFF);
  ENSURE(rep.nq == 2 && rep.ndiff == 1 && rep.nonlyA == 1 && rep.nonlyB == 1);
  ENSURE_STR(rep.onlyA[0], "Only.A");
  ENSURE_STR(rep.onlyB[0], "Only.B");
  ENSURE(rep.q[1].differs && rep.q[1].maxdev == 0.5);
  cmr_diffFree(&rep);
  ENSURE(cmr_addPattern(&o, "Car.v*") == 0);
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_SAME);
  ENSURE(rep.nq == 1 && rep.nonlyA == 0 && rep.nonlyB == 0);
  cmr_diffFree(&rep);
  ENSURE(cmr_addPattern(&o, "Only.*") == 0);
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_SAME);   /* not strict */
  ENSURE(rep.nonlyA == 1);
  cmr_diffFree(&rep);
  o.strict = 1;
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_DIFF);
  cmr_diffFree(&rep);
  cmr_diffOptFree(&o);
  cmr_diffOptInit(&o);
  ENSURE(cmr_addPattern(&o, "No.*") == 0);
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_FAIL);
  ENSURE_STR(err, "no common quantity matches the -q patterns");
  cmr_diffFree(&rep);
  cmr_diffOptFree(&o);
  cmr_diffOptInit(&o);
  /* units differ */
  free(a.unit[1]);
  a.unit[1] = dupS("m/s");
  free(b.unit[1]);
  b.unit[1] = dupS("km/h");
  ENSURE(cmr_addPattern(&o, "Car.vx") == 0);
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_DIFF);
  ENSURE(rep.q[0].unitdiff && rep.q[0].nout == 0);
  cmr_diffFree(&rep);
  free(b.unit[1]);
  b.unit[1] = dupS("");                            /* a CSV without units: not compared */
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_SAME);
  cmr_diffFree(&rep);
  /* B ends earlier: the ranges differ, unless the window stops there */
  b.col[0][1] = 0.5;
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_DIFF);
  ENSURE(rep.rangediff && rep.a1 == 1 && rep.b1 == 0.5);
  cmr_diffFree(&rep);
  o.to = 0.5;
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_SAME);
  cmr_diffFree(&rep);
  cmr_diffOptFree(&o);
  cmr_free(&a);
  cmr_free(&b);
}

/* CMR_SAME 0 / CMR_DIFF 1 / CMR_FAIL 2 are cmsim diff's exit codes */
static void status(void) {
  ENSURE(CMR_SAME == 0 && CMR_DIFF == 1 && CMR_FAIL == 2);
  const char* nt[] = {"Time", "x"};
  const char* nr[] = {"x", "y"};
  const double v[] = {0, 1, 1, 2, 2, 3};
  cmrResult a, b, c, e;
  mkResult(&a, "A", 2, nt, v, 3);
  mkResult(&b, "B", 2, nr, v, 3);
  mkResult(&c, "C", 2, nr, v, 2);
  mkResult(&e, "E", 2, nt, v, 0);
  cmrDiffOpt o;
  cmr_diffOptInit(&o);
  cmrDiffReport rep;
  char err[600];
  ENSURE(cmr_diff(&a, &b, &o, &rep, err, sizeof err) == CMR_FAIL);
  ENSURE_STR(err, "A has a Time column, B has none");
  cmr_diffFree(&rep);
  ENSURE(cmr_diff(&a, &e, &o, &rep, err, sizeof err) == CMR_FAIL);
  ENSURE_STR(err, "E has no rows");
  cmr_diffFree(&rep);
  /* no Time: rows by index; a different row count differs */
  ENSURE(cmr_diff(&b, &b, &o, &rep, err, sizeof err) == CMR_SAME);
  ENSURE(!rep.bytime && rep.nq == 2 && rep.npa == 3);
  cmr_diffFree(&rep);
  ENSURE(cmr_diff(&b, &c, &o, &rep, err, sizeof err) == CMR_DIFF);
  ENSURE(rep.rangediff && rep.ndiff == 0);
  cmr_diffFree(&rep);
  o.to = 1;
  ENSURE(cmr_diff(&b, &b, &o, &rep, err, sizeof err) == CMR_FAIL);
  ENSURE_STR(err, "a time window needs a Time column in both files");
  cmr_diffFree(&rep);
  o.to = HUGE_VAL;
  /* NaN equals NaN, not a number */
  a.col[1][1] = NAN;
  ENSURE(cmr_diff(&a, &a, &o, &rep, err, sizeof err) == CMR_SAME);
  cmr_diffFree(&rep);
  a.col[0][2] = 0.5;
  ENSURE(cmr_diff(&a, &a, &o, &rep, err, sizeof err) == CMR_FAIL);
  ENSURE_STR(err, "A: Time decreases at row 3");
  cmr_diffFree(&rep);
  cmr_diffOptFree(&o);
  cmr_free(&a);
  cmr_free(&b);
  cmr_free(&c);
  cmr_free(&e);
}

const cmtTest test_result[] = {
    {"result.corpus_erg", corpus_erg},
    {"result.corpus_padding", corpus_padding},
    {"result.erg_types", erg_types},
    {"result.roundtrip", roundtrip},
    {"result.bigendian", bigendian},
    {"result.fortran", fortran},
    {"result.csv_plain", csv_plain},
    {"result.interp", interp},
    {"result.tolparse", tolparse},
    {"result.timebase", timebase},
    {"result.selection", selection},
    {"result.status", status},
    {NULL, NULL},
};
