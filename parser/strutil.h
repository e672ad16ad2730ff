/* strutil.h - small text helpers shared by the parsers (no allocation unless noted) */
#ifndef CMSIM_STRUTIL_H
#define CMSIM_STRUTIL_H

#include <stddef.h>

/* parse one decimal number at s (CarMaker files: [+-]digits[.digits][e[+-]digits],
 * also ".8" and "240."). No hex, inf or nan. On success stores the value, sets
 * *end past the number and returns 0; returns -1 if s does not start with a
 * number, -2 if the number is out of the double range. */
int cmu_parseNum(const char* s, const char** end, double* out);

/* check that s[0..n) is valid UTF-8 (no overlongs, no surrogates, <= U+10FFFF);
 * returns -1 if valid, else the offset of the first bad byte */
long cmu_utf8Check(const unsigned char* s, size_t n);

/* 1 if c may appear in an infofile key ([A-Za-z0-9_.-]) */
int cmu_isKeyChar(int c);

/* strdup of s[0..n) (malloc; NULL on out of memory) */
char* cmu_strndup(const char* s, size_t n);

/* 1 for blank and TAB */
static inline int cmu_isBlank(int c) { return c == ' ' || c == '\t'; }

#endif
