/* diag.c - diagnostics collector */
#include "diag.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void cmi_diagInit(cmiDiag* dg) { memset(dg, 0, sizeof *dg); }

void cmi_diagFree(cmiDiag* dg) {
  free(dg->buf);
  memset(dg, 0, sizeof *dg);
}

void cmi_diagClear(cmiDiag* dg) {
  cmi_diagFree(dg);
}

static void append(cmiDiag* dg, const char* s, size_t n) {
  if (dg->len + n + 1 > dg->cap) {
    size_t cap = dg->cap ? dg->cap : 256;
    while (cap < dg->len + n + 1) cap *= 2;
    char* nb = realloc(dg->buf, cap);
    if (!nb) return;                       /* out of memory: drop the text, keep counts */
    dg->buf = nb;
    dg->cap = cap;
  }
  memcpy(dg->buf + dg->len, s, n);
  dg->len += n;
  dg->buf[dg->len] = '\0';
}

/* append formatted text to msg, never past its end */
static void addf(char* msg, size_t cap, size_t* n, const char* fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void addf(char* msg, size_t cap, size_t* n, const char* fmt, ...) {
  if (*n >= cap - 1) return;
  va_list ap;
  va_start(ap, fmt);
  int w = vsnprintf(msg + *n, cap - *n, fmt, ap);
  va_end(ap);
  if (w > 0) *n = *n + (size_t)w < cap - 1 ? *n + (size_t)w : cap - 1;
}

static void vreport(cmiDiag* dg, const char* level, const char* path, int line,
                    const char* key, const char* fmt, va_list ap)
    __attribute__((format(printf, 6, 0)));
static void vreport(cmiDiag* dg, const char* level, const char* path, int line,
                    const char* key, const char* fmt, va_list ap) {
  if (dg->nmsg >= CMI_DIAG_MAXMSG) return;
  char msg[2048];
  size_t n = 0, cap = sizeof msg - 1;       /* keep one byte for the '\n' */
  msg[0] = '\0';
  if (path) addf(msg, cap, &n, "%s:", path);
  if (path && line > 0) addf(msg, cap, &n, "%d:", line);
  if (n > 0) addf(msg, cap, &n, " ");
  if (key) addf(msg, cap, &n, "%s: ", key);
  if (level) addf(msg, cap, &n, "%s", level);
  if (n < cap - 1) {
    int w = vsnprintf(msg + n, cap - n, fmt, ap);
    if (w > 0) n = n + (size_t)w < cap - 1 ? n + (size_t)w : cap - 1;
  }
  msg[n++] = '\n';
  append(dg, msg, n);
  dg->nmsg++;
}

void cmi_error(cmiDiag* dg, const char* path, int line, const char* key, const char* fmt, ...) {
  va_list ap;
  dg->nerr++;
  va_start(ap, fmt);
  vreport(dg, NULL, path, line, key, fmt, ap);
  va_end(ap);
}

void cmi_warn(cmiDiag* dg, const char* path, int line, const char* key, const char* fmt, ...) {
  va_list ap;
  dg->nwarn++;
  va_start(ap, fmt);
  vreport(dg, "warning: ", path, line, key, fmt, ap);
  va_end(ap);
}

const char* cmi_diagText(const cmiDiag* dg) { return dg->buf ? dg->buf : ""; }
