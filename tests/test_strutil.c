/* test_strutil.c - number grammar, UTF-8 validation, key characters */
#include "strutil.h"
#include "test.h"

static void num_forms(void) {
  /* every numeric form FORMATS.md a.6 lists */
  static const struct { const char* s; double v; } ok[] = {
      {"0", 0.0}, {"-0.0", -0.0}, {"1e-5", 1e-5}, {"1.0e-05", 1e-5}, {"+2.550e-001", 0.255},
      {".8", 0.8}, {"240.", 240.0}, {"-28.00", -28.0}, {"499.993770891317", 499.993770891317},
      {"+1.111e+001", 11.11}};
  for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
    double v = -1;
    const char* end;
    ENSURE(cmu_parseNum(ok[i].s, &end, &v) == 0);
    ENSURE(*end == '\0');
    ENSURE_NEAR(v, ok[i].v, 1e-12 * fabs(ok[i].v));
  }
}

static void num_rejects(void) {
  double v;
  const char* end;
  ENSURE(cmu_parseNum("abc", &end, &v) == -1);
  ENSURE(cmu_parseNum(".", &end, &v) == -1);
  ENSURE(cmu_parseNum("-", &end, &v) == -1);
  ENSURE(cmu_parseNum("inf", &end, &v) == -1);
  ENSURE(cmu_parseNum("nan", &end, &v) == -1);
  ENSURE(cmu_parseNum("1e999", &end, &v) == -2);
  /* hex: "0x10" reads as 0 followed by text the caller rejects */
  ENSURE(cmu_parseNum("0x10", &end, &v) == 0 && v == 0.0 && *end == 'x');
  /* an exponent without digits is not consumed */
  ENSURE(cmu_parseNum("2e", &end, &v) == 0 && v == 2.0 && *end == 'e');
  /* the number stops at a '#' tail */
  ENSURE(cmu_parseNum("4.5#3.6", &end, &v) == 0 && v == 4.5 && *end == '#');
}

static void utf8(void) {
  ENSURE(cmu_utf8Check((const unsigned char*)"plain", 5) == -1);
  ENSURE(cmu_utf8Check((const unsigned char*)"\xC3\x98", 2) == -1);          /* Ø */
  ENSURE(cmu_utf8Check((const unsigned char*)"\xF0\x9F\x9A\x97", 4) == -1);  /* U+1F697 */
  ENSURE(cmu_utf8Check((const unsigned char*)"ab\xFF", 3) == 2);
  ENSURE(cmu_utf8Check((const unsigned char*)"\xC0\xAF", 2) == 0);           /* overlong */
  ENSURE(cmu_utf8Check((const unsigned char*)"\xED\xA0\x80", 3) == 0);       /* surrogate */
  ENSURE(cmu_utf8Check((const unsigned char*)"x\xC3", 2) == 1);              /* truncated */
  ENSURE(cmu_utf8Check((const unsigned char*)"\xE0\x80\x80", 3) == 0);       /* overlong 3 */
}

static void keychars(void) {
  const char* good = "AZaz09_.-";
  for (const char* c = good; *c; c++) ENSURE(cmu_isKeyChar(*c));
  const char* bad = " \t=:$#\"'[]";
  for (const char* c = bad; *c; c++) ENSURE(!cmu_isKeyChar(*c));
}

const cmtTest test_strutil[] = {
    {"strutil.num_forms", num_forms},
    {"strutil.num_rejects", num_rejects},
    {"strutil.utf8", utf8},
    {"strutil.keychars", keychars},
    {NULL, NULL},
};
