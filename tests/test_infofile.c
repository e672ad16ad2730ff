/* test_infofile.c - the infofile syntax as the corpus writes it (FORMATS.md a.1-a.7) */
#include <stdlib.h>

#include "infofile.h"
#include "test.h"

/* read a buffer; NULL (and the messages in dg) on error */
static cmiFile* rd(const char* text, cmiDiag* dg) {
  cmiFile* f = NULL;
  cmi_diagInit(dg);
  cmi_readMem("T", text, strlen(text), dg, &f);
  return f;
}

static const char* val(const cmiFile* f, const char* key) {
  const cmiEntry* e = cmi_find(f, key);
  return e && e->type == CMI_KV ? e->val : NULL;
}

static void headers(void) {
  static const char* const heads[] = {
      "#INFOFILE1.1 - Do not remove this line!\n", "#INFOFILE1.1 (UTF-8) - Do not remove this line!\n",
      "#INFOFILE1 - Do not remove this line!\n", "#INFOFILE1\n# Description file\n", ""};
  for (size_t i = 0; i < sizeof heads / sizeof heads[0]; i++) {
    char buf[256];
    snprintf(buf, sizeof buf, "%sFileIdent = CarMaker-Car 10\n", heads[i]);
    cmiDiag dg;
    cmiFile* f = rd(buf, &dg);
    ENSURE(f != NULL);
    ENSURE_STR(val(f, "FileIdent"), "CarMaker-Car 10");
    ENSURE(f->hasheader == (heads[i][0] != '\0'));
    cmi_free(f);
    cmi_diagFree(&dg);
  }
}

static void line_endings(void) {
  const char* texts[] = {"A = 1\nB:\n\tx\n\ty\nC = 3\n", "A = 1\r\nB:\r\n\tx\r\n\ty\r\nC = 3\r\n",
                         "A = 1\r\nB:\n\tx\r\n\ty\nC = 3"};
  for (int i = 0; i < 3; i++) {
    cmiDiag dg;
    cmiFile* f = rd(texts[i], &dg);
    ENSURE(f != NULL);
    ENSURE_STR(val(f, "A"), "1");
    ENSURE_STR(val(f, "C"), "3");
    const cmiEntry* b = cmi_find(f, "B");
    ENSURE(b && b->nlines == 2);
    ENSURE_STR(b->lines[0], "x");
    ENSURE_STR(b->lines[1], "y");
    ENSURE(f->crlf == (i == 1));
    cmi_free(f);
    cmi_diagFree(&dg);
  }
}

static void separators(void) {
  cmiDiag dg;
  cmiFile* f = rd("a = v\nb =\tv\nc  = v\nd =  v\ne=v     \nf =\ng = \n"
                  "h = Car.v >=80/3.6\ni = $amp=1\nFileIdent =\tCarMaker-SimParameters\t3\n"
                  "j = trailing blanks   \n", &dg);
  ENSURE(f != NULL);
  const char* keys = "abcde";
  for (const char* k = keys; *k; k++) {
    char key[2] = {*k, 0};
    ENSURE_STR(val(f, key), "v");
  }
  ENSURE_STR(val(f, "f"), "");
  ENSURE_STR(val(f, "g"), "");
  ENSURE_STR(val(f, "h"), "Car.v >=80/3.6");
  ENSURE_STR(cmi_find(f, "i")->raw, "$amp=1");
  ENSURE_STR(val(f, "FileIdent"), "CarMaker-SimParameters\t3");
  ENSURE_STR(val(f, "j"), "trailing blanks");
  cmiKind k;
  ENSURE(cmi_getKind(f, "FileIdent", &k, &dg) == 1);
  ENSURE_STR(k.name, "CarMaker-SimParameters");
  ENSURE_STR(k.version, "3");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void blocks(void) {
  cmiDiag dg;
  cmiFile* f = rd("Description:\nTires.Comment:\n\nCmds:\n\t\"# Activate DRS \"\n\tDVAwr DRS.Switch Abs -1 0\n"
                  "\t\"\"\n\t# a comment that is data\n\t\"  two blanks\"\nAfter = 1\nEnd:\n", &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_find(f, "Description")->type == CMI_BLOCK);
  ENSURE(cmi_find(f, "Description")->nlines == 0);
  ENSURE(cmi_find(f, "Tires.Comment")->nlines == 0);
  const cmiEntry* c = cmi_find(f, "Cmds");
  ENSURE(c->nlines == 5);
  ENSURE_STR(c->lines[0], "# Activate DRS ");
  ENSURE_STR(c->lines[1], "DVAwr DRS.Switch Abs -1 0");
  ENSURE_STR(c->lines[2], "");
  ENSURE_STR(c->lines[3], "# a comment that is data");
  ENSURE_STR(c->lines[4], "  two blanks");
  ENSURE_STR(val(f, "After"), "1");
  ENSURE(cmi_find(f, "End")->type == CMI_BLOCK);
  const char* const* lines;
  ENSURE(cmi_getLines(f, "Cmds", &lines) == 5);
  ENSURE_STR(lines[4], "  two blanks");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void quoted_values(void) {
  cmiDiag dg;
  cmiFile* f = rd("VehicleControl.0.Kind = \"GenLongCtrl \"\nLongDyn = \"Driver  \"\n"
                  "Tcl = Auto {} {} {Toe Angle_Front}\nQ = \"a\" b\n", &dg);
  ENSURE(f != NULL);
  ENSURE_STR(val(f, "VehicleControl.0.Kind"), "GenLongCtrl ");
  ENSURE(cmi_find(f, "VehicleControl.0.Kind")->quoted);
  ENSURE_STR(val(f, "LongDyn"), "Driver  ");
  ENSURE_STR(val(f, "Tcl"), "Auto {} {} {Toe Angle_Front}");
  ENSURE_STR(val(f, "Q"), "\"a\" b");       /* quotes inside the text stay */
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void numeric_tail(void) {
  cmiDiag dg;
  cmiFile* f = rd("Brake.MaxDecel = -9.9     # used for AEB activation\n"
                  "FakeLoDMC.Ctrl.if = 4.5#3.6 #4.5#4 #0.001\n"
                  "CarMaker.Library = win64 15.0.1 #2\n"
                  "VhclStartCond.Fr1.r_zyx = 0.003\t0.386\t327.481  # deg\n"
                  "Bad = 1.5 xyz\n", &dg);
  ENSURE(f != NULL);
  double v;
  ENSURE(cmi_getDbl(f, "Brake.MaxDecel", 0, &v, &dg) == 1);
  ENSURE(v == -9.9);
  ENSURE(cmi_getDbl(f, "FakeLoDMC.Ctrl.if", 0, &v, &dg) == 1);
  ENSURE(v == 4.5);
  const char* s;
  ENSURE(cmi_getStr(f, "CarMaker.Library", NULL, &s, &dg) == 1);
  ENSURE_STR(s, "win64 15.0.1 #2");
  double r[3];
  ENSURE(cmi_getVec(f, "VhclStartCond.Fr1.r_zyx", 3, NULL, r, &dg) == 1);
  ENSURE(r[0] == 0.003 && r[1] == 0.386 && r[2] == 327.481);
  ENSURE(dg.nerr == 0);
  ENSURE(cmi_getDbl(f, "Bad", 7, &v, &dg) == -1);
  ENSURE(v == 7);
  ENSURE_STR(cmi_diagText(&dg), "T:5: Bad: 'xyz' is not a number\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void int_range(void) {
  cmiDiag dg;
  cmiFile* f = rd("big = 1.92e56\nneg = -3e9\nmax = 2147483647\nmin = -2147483648\n", &dg);
  ENSURE(f != NULL);
  long n;
  ENSURE(cmi_getInt(f, "big", 0, &n, &dg) == -1);
  ENSURE(cmi_getInt(f, "neg", 0, &n, &dg) == -1);
  ENSURE(cmi_getInt(f, "max", 0, &n, &dg) == 1 && n == 2147483647L);
  ENSURE(cmi_getInt(f, "min", 0, &n, &dg) == 1 && n == -2147483647L - 1);
  ENSURE_STR(cmi_diagText(&dg), "T:1: big: expected an integer, got '1.92e56'\n"
                                "T:2: neg: expected an integer, got '-3e9'\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void getters(void) {
  cmiDiag dg;
  cmiFile* f = rd("Body.pos = 2.43 0 0.60\nBody.I = 470 1500 1600 -0.0 -0.0 -0.0\nn = 3\nx = 2.5\n"
                  "SuspF.Spring.Kind = Hookean 1\nVehicleModel.Kind = RigidBody\nEmpty.Kind =\n"
                  "Word = abc\nBlk:\n\t1 2\n", &dg);
  ENSURE(f != NULL);
  double p[3], I[6];
  ENSURE(cmi_getVec(f, "Body.pos", 3, NULL, p, &dg) == 1);
  ENSURE(p[0] == 2.43 && p[1] == 0 && p[2] == 0.6);
  ENSURE(cmi_getVec(f, "Body.I", 6, NULL, I, &dg) == 1);
  ENSURE(I[2] == 1600 && signbit(I[3]));
  long n;
  ENSURE(cmi_getInt(f, "n", 0, &n, &dg) == 1 && n == 3);
  ENSURE(cmi_getInt(f, "absent", 42, &n, &dg) == 0 && n == 42);
  ENSURE(cmi_getInt(f, "Body.I", 0, &n, &dg) == -1);      /* 6 values */
  cmi_diagClear(&dg);
  double d;
  ENSURE(cmi_getDbl(f, "absent", 1.25, &d, &dg) == 0 && d == 1.25);
  cmiKind k;
  ENSURE(cmi_getKind(f, "SuspF.Spring.Kind", &k, &dg) == 1);
  ENSURE_STR(k.name, "Hookean");
  ENSURE_STR(k.version, "1");
  ENSURE(cmi_getKind(f, "VehicleModel.Kind", &k, &dg) == 1);
  ENSURE_STR(k.name, "RigidBody");
  ENSURE_STR(k.version, "");
  ENSURE(cmi_getKind(f, "Empty.Kind", &k, &dg) == 0);
  ENSURE(dg.nerr == 0);

  /* each bad value gives one exact message */
  ENSURE(cmi_getVec(f, "Body.pos", 2, NULL, p, &dg) == -1);
  ENSURE(cmi_getInt(f, "x", 0, &n, &dg) == -1);
  ENSURE(cmi_getDbl(f, "Word", 0, &d, &dg) == -1);
  ENSURE(cmi_getDbl(f, "Blk", 0, &d, &dg) == -1);
  ENSURE(cmi_reqDbl(f, "Body.mass", &d, &dg) == -1);
  ENSURE(cmi_getDbl(f, "Empty.Kind", 0, &d, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg),
             "T:1: Body.pos: expected 2 values, got 3\n"
             "T:4: x: expected an integer, got '2.5'\n"
             "T:8: Word: 'abc' is not a number\n"
             "T:9: Blk: expected 'Key = value', found a 'Key:' block\n"
             "T: Body.mass: missing required key\n"
             "T:7: Empty.Kind: expected a number, the value is empty\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void tables(void) {
  cmiDiag dg;
  cmiFile* f = rd("SuspF.Spring = 22000\nSuspR.Spring:\n\t0.0 0.0\n\t# a note\n\t0.1 2200\n\n"
                  "Bad:\n\t0 0\n\t1 1\n\t2 2 2\nAero.Coeff:\n\t-180 1 2 3 4 5 6\n\t180 1 2 3 4 5 6\n",
                  &dg);
  ENSURE(f != NULL);
  cmiTable t;
  ENSURE(cmi_getTable(f, "SuspF.Spring", 2, &t, &dg) == 1);
  ENSURE(t.scalar == 1 && t.nrow == 1 && t.v[0] == 22000);
  cmi_tableFree(&t);
  ENSURE(cmi_getTable(f, "SuspR.Spring", 2, &t, &dg) == 1);
  ENSURE(!t.scalar && t.nrow == 2 && t.ncol == 2);
  ENSURE(t.v[2] == 0.1 && t.v[3] == 2200);
  ENSURE(t.line[0] == 3 && t.line[1] == 5);
  cmi_tableFree(&t);
  ENSURE(cmi_getTable(f, "Aero.Coeff", 0, &t, &dg) == 1);
  ENSURE(t.ncol == 7 && t.nrow == 2);
  cmi_tableFree(&t);
  ENSURE(dg.nerr == 0);
  ENSURE(cmi_getTable(f, "Bad", 2, &t, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:10: Bad: row 3 has 3 columns, expected 2\n");
  ENSURE(cmi_getTable(f, "absent", 2, &t, &dg) == 0);
  cmi_free(f);
  cmi_diagFree(&dg);
  /* too wide: 33 numbers with any column count, 3 where 2 are asked, 40 asked */
  char wide[400] = "W:\n\t";
  for (int i = 0; i < 33; i++) strcat(wide, "1 ");
  strcat(wide, "\nN:\n\t1 2 3\n");
  f = rd(wide, &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_getTable(f, "W", 0, &t, &dg) == -1);
  ENSURE(cmi_getTable(f, "N", 2, &t, &dg) == -1);
  ENSURE(cmi_getTable(f, "N", 40, &t, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T:2: W: row 1 has more than 32 columns\n"
                                "T:4: N: row 1 has 3 columns, expected 2\n"
                                "T:3: N: tables have at most 32 columns\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void named_values(void) {
  cmiDiag dg;
  cmiFile* f = rd("SuspF.Spring.Amplify = $amp=1\nBody.pos = $body_cog_x=-0.882 0 0.054\n"
                  "LatDyn = Sinus $SteerAngle=170 time 1.428\nName = $none$\n"
                  "Cmds:\n\tLog \"Vehicle v: $vFzg=100 km/h\"\n\tEval first() ? X=($OdometryActive=1)\n",
                  &dg);
  ENSURE(f != NULL);
  ENSURE(f->nnamed == 5);
  ENSURE_STR(f->named[0].name, "amp");
  ENSURE_STR(f->named[0].def, "1");
  ENSURE_STR(f->named[1].def, "-0.882");
  double a, p[3];
  ENSURE(cmi_getDbl(f, "SuspF.Spring.Amplify", 0, &a, &dg) == 1 && a == 1.0);
  ENSURE(cmi_getVec(f, "Body.pos", 3, NULL, p, &dg) == 1 && p[0] == -0.882 && p[2] == 0.054);
  ENSURE_STR(val(f, "Name"), "$none$");
  const char* const* l;
  ENSURE(cmi_getLines(f, "Cmds", &l) == 2);
  ENSURE_STR(l[0], "Log \"Vehicle v: 100 km/h\"");
  ENSURE_STR(l[1], "Eval first() ? X=(1)");

  /* overrides replace every occurrence, raw text is kept for the writer */
  const char* names[] = {"amp", "vFzg", "body_cog_x"};
  const char* values[] = {"2.5", "80", "-1"};
  cmiNameSet ns = {3, names, values};
  ENSURE(cmi_setNames(f, &ns, &dg) == 0);
  ENSURE(cmi_getDbl(f, "SuspF.Spring.Amplify", 0, &a, &dg) == 1 && a == 2.5);
  ENSURE(cmi_getVec(f, "Body.pos", 3, NULL, p, &dg) == 1 && p[0] == -1.0);
  ENSURE(cmi_getLines(f, "Cmds", &l) == 2);
  ENSURE_STR(l[0], "Log \"Vehicle v: 80 km/h\"");
  ENSURE_STR(cmi_find(f, "SuspF.Spring.Amplify")->raw, "$amp=1");
  ENSURE_STR(val(f, "LatDyn"), "Sinus 170 time 1.428");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void set_override(void) {
  cmiDiag dg;
  cmiFile* f = rd("Body.mass = 1500\n", &dg);
  ENSURE(f != NULL);
  ENSURE(cmi_set(f, "Body.mass", "1600") == 0);
  ENSURE(cmi_set(f, "New.Key", "x y") == 0);
  double m;
  ENSURE(cmi_getDbl(f, "Body.mass", 0, &m, &dg) == 1 && m == 1600);
  ENSURE_STR(val(f, "New.Key"), "x y");
  ENSURE(cmi_getDbl(f, "New.Key", 0, &m, &dg) == -1);
  ENSURE_STR(cmi_diagText(&dg), "T: New.Key: (set with -D) 'x' is not a number\n");
  cmi_free(f);
  cmi_diagFree(&dg);
}

static void unused_keys(void) {
  cmiDiag dg;
  cmiFile* f = rd("# c\nA = 1\nB = 2\nC:\n\tx\nD = 4\n", &dg);
  ENSURE(f != NULL);
  double v;
  cmi_getDbl(f, "B", 0, &v, &dg);
  const char* const* l;
  cmi_getLines(f, "C", &l);
  const cmiEntry* u[8];
  ENSURE(cmi_unused(f, u, 8) == 2);
  ENSURE_STR(u[0]->key, "A");
  ENSURE_STR(u[1]->key, "D");
  cmi_free(f);
  cmi_diagFree(&dg);
}

/* bad input: each gives exactly one message with the line */
static void bad_input(void) {
  static const struct { const char* text; const char* msg; } cases[] = {
      {"A = 1\nA = 2\n", "T:2: A: duplicate key (first at line 1)\n"},
      {"A = \"open\n", "T:1: A: unterminated quote in value\n"},
      {"B:\n\t\"open\n", "T:2: B: unterminated quote in block line\n"},
      {"A = 1\n\tstray\n", "T:2: TAB-indented line outside a 'Key:' block\n"},
      {"A = 1\njust words here\n", "T:2: expected 'Key = value' or 'Key:', got 'just words here'\n"},
      {"A B = 1\n", "T:1: A B: invalid character ' ' in key (keys use A-Z a-z 0-9 _ . -)\n"},
      {" = 1\n", "T:1: empty key before '='\n"},
      {"A = 1\nB = \xC3\x28\n", "T:2: invalid UTF-8 byte 0xC3 at column 5\n"},
      {"FileIdent = x\nA = 1\nB = \xff\xfe\n", "T:3: invalid UTF-8 byte 0xFF at column 5\n"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    cmiDiag dg;
    cmiFile* f = rd(cases[i].text, &dg);
    ENSURE(f == NULL);
    ENSURE_STR(cmi_diagText(&dg), cases[i].msg);
    cmi_diagFree(&dg);
  }
}

static void bad_binary(void) {
  /* a NUL after the first KiB is a text file with a bad line */
  char buf[4096];
  size_t n = 0;
  for (int i = 1; i <= 40; i++) n += (size_t)snprintf(buf + n, sizeof buf - n, "K%02d = %040d\n", i, i);
  size_t at = 31 * 47 + 10;                       /* inside line 32 (47 bytes a line) */
  ENSURE(at > 1024);
  buf[at] = '\0';
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f;
  ENSURE(cmi_readMem("T", buf, n, &dg, &f) < 0);
  ENSURE_STR(cmi_diagText(&dg), "T:32: NUL byte at column 11 (binary data in a text file?)\n");
  cmi_diagFree(&dg);
  /* several NULs in the first KiB: a binary file */
  for (int i = 10; i < 50; i += 10) buf[i] = '\0';
  cmi_diagInit(&dg);
  ENSURE(cmi_readMem("T", buf, n, &dg, &f) < 0);
  ENSURE_STR(cmi_diagText(&dg), "T:1: not an infofile: this is a binary file\n");
  cmi_diagFree(&dg);
}

static void long_line(void) {
  size_t n = (size_t)1 << 20;
  char* buf = malloc(n + 32);
  ENSURE(buf != NULL);
  memcpy(buf, "A = 1\nB = ", 10);
  memset(buf + 10, '7', n);
  memcpy(buf + 10 + n, "\nC = 3\n", 8);
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f;
  ENSURE(cmi_readMem("T", buf, strlen(buf), &dg, &f) < 0);
  ENSURE_STR(cmi_diagText(&dg), "T:2: line is longer than 65536 bytes\n");
  cmi_diagFree(&dg);
  free(buf);
}

static void too_many_errors(void) {
  char buf[4096] = "";
  for (int i = 0; i < 30; i++) strcat(buf, "no equals here\n");
  cmiDiag dg;
  cmiFile* f = rd(buf, &dg);
  ENSURE(f == NULL);
  ENSURE(dg.nerr == CMI_MAXERR + 1);
  ENSURE(strstr(cmi_diagText(&dg), "too many errors") != NULL);
  cmi_diagFree(&dg);
}

static void sniff_kinds(void) {
  ENSURE(cmi_sniff("[MDI_HEADER]\nFILE_TYPE ='tir'\n", 29) == CMI_FILE_TIR);
  ENSURE(cmi_sniff("$---MDI\n[MDI_HEADER]\n", 20) == CMI_FILE_TIR);
  ENSURE(cmi_sniff("! : FILE_TYPE : TOF\n", 20) == CMI_FILE_TIR);
  ENSURE(cmi_sniff("**HEADER\nRELEASE x\n", 19) == CMI_FILE_TYDEX);
  ENSURE(cmi_sniff("!# $Id: x\n**HEADER\n", 19) == CMI_FILE_TYDEX);
  ENSURE(cmi_sniff("CM-ERG\0\0\1\0", 10) == CMI_FILE_ERG);
  ENSURE(cmi_sniff("\0\0\1\0", 4) == CMI_FILE_BINARY);
  ENSURE(cmi_sniff("A = 1\nB = \0\n", 12) == CMI_FILE_INFOFILE);   /* one NUL: a bad line */
  ENSURE(cmi_sniff("\n\nSYSTEM_START\t-\tG3\n", 20) == CMI_FILE_LOG);
  ENSURE(cmi_sniff("# list\n\nCar.v\nBrake.pWB_*\n", 26) == CMI_FILE_PLAINLIST);
  ENSURE(cmi_sniff("# c\nA = 1\n", 10) == CMI_FILE_INFOFILE);
  ENSURE(cmi_sniff("", 0) == CMI_FILE_INFOFILE);
}

static void many_keys_lookup(void) {
  /* the hash index: 5000 keys, every one found, absent ones not */
  size_t cap = 5000 * 32;
  char* buf = malloc(cap);
  ENSURE(buf != NULL);
  size_t n = 0;
  for (int i = 0; i < 5000; i++) n += (size_t)snprintf(buf + n, cap - n, "K.%d.x = %d\n", i, i * 3);
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f;
  ENSURE(cmi_readMem("T", buf, n, &dg, &f) == 0);
  for (int i = 0; i < 5000; i += 7) {
    char key[32];
    snprintf(key, sizeof key, "K.%d.x", i);
    long v;
    ENSURE(cmi_getInt(f, key, -1, &v, &dg) == 1 && v == i * 3);
  }
  ENSURE(cmi_find(f, "K.5000.x") == NULL);
  cmi_free(f);
  cmi_diagFree(&dg);
  free(buf);
}

const cmtTest test_infofile[] = {
    {"infofile.headers", headers},
    {"infofile.line_endings", line_endings},
    {"infofile.separators", separators},
    {"infofile.blocks", blocks},
    {"infofile.quoted_values", quoted_values},
    {"infofile.numeric_tail", numeric_tail},
    {"infofile.getters", getters},
    {"infofile.int_range", int_range},
    {"infofile.tables", tables},
    {"infofile.named_values", named_values},
    {"infofile.set_override", set_override},
    {"infofile.unused_keys", unused_keys},
    {"infofile.bad_input", bad_input},
    {"infofile.bad_binary", bad_binary},
    {"infofile.long_line", long_line},
    {"infofile.too_many_errors", too_many_errors},
    {"infofile.sniff_kinds", sniff_kinds},
    {"infofile.many_keys_lookup", many_keys_lookup},
    {NULL, NULL},
};
