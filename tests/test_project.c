/* test_project.c - reference resolution over the search path, -D overrides */
#include <stdlib.h>
#include <sys/stat.h>

#include "override.h"
#include "project.h"
#include "test.h"

static int mkfile(const char* path) {
  char dir[4096];
  if ((size_t)snprintf(dir, sizeof dir, "%s", path) >= sizeof dir) return -1;
  for (char* s = dir + 1; *s; s++) {
    if (*s != '/') continue;
    *s = '\0';
    mkdir(dir, 0755);
    *s = '/';
  }
  FILE* f = fopen(path, "w");
  if (!f) return -1;
  fputs("FileIdent = x\n", f);
  return fclose(f);
}

static void search_order(void) {
  char a[600], b[600], c[600], p[1200], tried[4096], out[1200];
  snprintf(a, sizeof a, "%s/projA", cmt_tmpdir());
  snprintf(b, sizeof b, "%s/extraB", cmt_tmpdir());
  snprintf(c, sizeof c, "%s/builtinC", cmt_tmpdir());
  snprintf(p, sizeof p, "%s/Data/Vehicle/Examples/DemoCar", a);
  ENSURE(mkfile(p) == 0);
  snprintf(p, sizeof p, "%s/data/Vehicle/Examples/DemoCar", b);   /* shadowed by A */
  ENSURE(mkfile(p) == 0);
  snprintf(p, sizeof p, "%s/data/Tire/T1", b);
  ENSURE(mkfile(p) == 0);
  snprintf(p, sizeof p, "%s/data/Tire/T1", c);                    /* shadowed by B */
  ENSURE(mkfile(p) == 0);
  snprintf(p, sizeof p, "%s/data/TestRun/Only", c);
  ENSURE(mkfile(p) == 0);

  cmiProject pr;
  char err[256];
  char cpath[1300];
  snprintf(cpath, sizeof cpath, "/nonexistent:%s", b);
  ENSURE(cmi_projInit(&pr, a, cpath, c, err, sizeof err) == 0);
  ENSURE(pr.nroot == 4);
  ENSURE(cmi_resolve(&pr, "Vehicle", "Examples/DemoCar", out, sizeof out, tried, sizeof tried) == 0);
  snprintf(p, sizeof p, "%s/Data/Vehicle/Examples/DemoCar", a);
  ENSURE_STR(out, p);
  ENSURE(cmi_resolve(&pr, "Tire", "T1", out, sizeof out, tried, sizeof tried) == 0);
  snprintf(p, sizeof p, "%s/data/Tire/T1", b);
  ENSURE_STR(out, p);
  ENSURE(cmi_resolve(&pr, "TestRun", "Only", out, sizeof out, tried, sizeof tried) == 0);
  /* a failed lookup lists every place tried, in order */
  ENSURE(cmi_resolve(&pr, "Tire", "Nope", out, sizeof out, tried, sizeof tried) == -1);
  char want[4096];
  snprintf(want, sizeof want, "%s/Data/Tire/Nope, /nonexistent/Data/Tire/Nope, %s/data/Tire/Nope, %s/data/Tire/Nope",
           a, b, c);
  ENSURE_STR(tried, want);
  /* a folder without Data/ or data/ is not a project */
  ENSURE(cmi_projInit(&pr, "/nonexistent", NULL, NULL, err, sizeof err) == -1);
  ENSURE_STR(err, "/nonexistent: not a project folder (holds neither Data/ nor data/)");
}

static void beside_and_projectof(void) {
  char t[600], p[1200], out[1300];
  snprintf(t, sizeof t, "%s/projD/Data/Tire/Examples/MF", cmt_tmpdir());
  ENSURE(mkfile(t) == 0);
  snprintf(p, sizeof p, "%s/projD/Data/Tire/Examples/Pacejka/X.tir", cmt_tmpdir());
  ENSURE(mkfile(p) == 0);
  ENSURE(cmi_resolveBeside(t, "Pacejka/X.tir", out, sizeof out) == 0);
  ENSURE_STR(out, p);
  ENSURE(cmi_resolveBeside(t, "missing.bin", out, sizeof out) == -1);
  cmi_projectOf(t, out, sizeof out);
  snprintf(p, sizeof p, "%s/projD", cmt_tmpdir());
  ENSURE_STR(out, p);
  cmi_projectOf("Data/TestRun/X", out, sizeof out);
  ENSURE_STR(out, ".");
  cmi_projectOf("somewhere/else", out, sizeof out);
  ENSURE_STR(out, "");
}

static void overrides(void) {
  cmiOverrides ov;
  cmi_ovrInit(&ov);
  char err[256];
  ENSURE(cmi_ovrAdd(&ov, "DrivMan.0.TimeLimit=5", err, sizeof err) == 0);
  ENSURE(cmi_ovrAdd(&ov, "Vehicle:Body.mass=1600", err, sizeof err) == 0);
  ENSURE(cmi_ovrAdd(&ov, "Tire.0:FLoadMax=9000", err, sizeof err) == 0);
  ENSURE(cmi_ovrAdd(&ov, "$Speed=50", err, sizeof err) == 0);
  ENSURE(cmi_ovrAdd(&ov, "Vehicle:New.Key=a=b", err, sizeof err) == 0);   /* value keeps '=' */
  ENSURE_STR(ov.o[4].value, "a=b");
  ENSURE_STR(ov.o[1].cls, "Vehicle");
  ENSURE(ov.nnamed == 1);
  static const struct { const char* arg; const char* msg; } bad[] = {
      {"NoEquals", "-D NoEquals: expected [CLASS:]KEY=VALUE or $Name=VALUE"},
      {"=1", "-D =1: empty key"},
      {"Car:Body.mass=1", "-D Car:Body.mass=1: unknown class 'Car' (Vehicle, Trailer, Road, Tire.0..Tire.7)"},
      {"Tire.9:x=1", "-D Tire.9:x=1: unknown class 'Tire.9' (Vehicle, Trailer, Road, Tire.0..Tire.7)"},
      {"$=1", "-D $=1: empty name"},
      {"$1x=1", "-D $1x=1: invalid character in name"},
      {"Body mass=1", "-D Body mass=1: invalid character ' ' in key"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    ENSURE(cmi_ovrAdd(&ov, bad[i].arg, err, sizeof err) == -1);
    ENSURE_STR(err, bad[i].msg);
  }
  /* applying: class "" gets the TestRun key, class Vehicle the vehicle keys */
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f;
  const char* txt = "Body.mass = 1500\nDrivMan.0.LongDyn = Driver 1 0 $Speed=80\n";
  ENSURE(cmi_readMem("V", txt, strlen(txt), &dg, &f) == 0);
  ENSURE(cmi_ovrApply(&ov, "Vehicle", f, &dg) == 0);
  double m;
  ENSURE(cmi_getDbl(f, "Body.mass", 0, &m, &dg) == 1 && m == 1600);
  ENSURE(!cmi_has(f, "DrivMan.0.TimeLimit"));
  ENSURE_STR(cmi_find(f, "DrivMan.0.LongDyn")->val, "Driver 1 0 50");
  cmi_free(f);
  cmi_diagFree(&dg);
  cmi_ovrFree(&ov);
}

const cmtTest test_project[] = {
    {"project.search_order", search_order},
    {"project.beside_and_projectof", beside_and_projectof},
    {"project.overrides", overrides},
    {NULL, NULL},
};
