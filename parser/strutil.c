/* strutil.c - small text helpers shared by the parsers */
#include "strutil.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int isDigit(char c) { return c >= '0' && c <= '9'; }

int cmu_parseNum(const char* s, const char** end, double* out) {
  const char* p = s;
  int ndig = 0;
  if (*p == '+' || *p == '-') p++;
  while (isDigit(*p)) { p++; ndig++; }
  if (*p == '.') {
    p++;
    while (isDigit(*p)) { p++; ndig++; }
  }
  if (ndig == 0) return -1;
  if (*p == 'e' || *p == 'E') {
    const char* q = p + 1;
    if (*q == '+' || *q == '-') q++;
    if (isDigit(*q)) {
      while (isDigit(*q)) q++;
      p = q;
    }
  }
  /* the grammar above is a subset of strtod's: convert the same span */
  char tmp[128];
  size_t n = (size_t)(p - s);
  if (n >= sizeof tmp) return -2;
  memcpy(tmp, s, n);
  tmp[n] = '\0';
  errno = 0;
  double v = strtod(tmp, NULL);
  if (errno == ERANGE && isinf(v)) return -2;
  *out = v;
  if (end) *end = p;
  return 0;
}

long cmu_utf8Check(const unsigned char* s, size_t n) {
  size_t i = 0;
  while (i < n) {
    unsigned c = s[i];
    if (c < 0x80) { i++; continue; }
    size_t len;
    unsigned cp;
    if (c >= 0xC2 && c <= 0xDF) { len = 2; cp = c & 0x1F; }
    else if (c >= 0xE0 && c <= 0xEF) { len = 3; cp = c & 0x0F; }
    else if (c >= 0xF0 && c <= 0xF4) { len = 4; cp = c & 0x07; }
    else return (long)i;
    if (i + len > n) return (long)i;
    for (size_t k = 1; k < len; k++) {
      if ((s[i + k] & 0xC0) != 0x80) return (long)i;
      cp = (cp << 6) | (s[i + k] & 0x3Fu);
    }
    if ((len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return (long)i;
    i += len;
  }
  return -1;
}

int cmu_isKeyChar(int c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
         c == '_' || c == '.' || c == '-';
}

char* cmu_strndup(const char* s, size_t n) {
  char* d = malloc(n + 1);
  if (!d) return NULL;
  memcpy(d, s, n);
  d[n] = '\0';
  return d;
}
