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

static void vreport(cmiDiag* dg, const char* level, const char* path, int line,
                    const char* key, const char* fmt, va_list ap) {
  if (dg->nmsg >= CMI_DIAG_MAXMSG) return;
  char msg[1024];
  int n = 0;
  if (path) n += snprintf(msg + n, sizeof msg - (size_t)n, "%s:", path);
  if (path && line > 0) n += snprintf(msg + n, sizeof msg - (size_t)n, "%d:", line);
  if (n > 0) n += snprintf(msg + n, sizeof msg - (size_t)n, " ");
  if (key) n += snprintf(msg + n, sizeof msg - (size_t)n, "%s: ", key);
  if (level) n += snprintf(msg + n, sizeof msg - (size_t)n, "%s", level);
  if (n < (int)sizeof msg) vsnprintf(msg + n, sizeof msg - (size_t)n, fmt, ap);
  msg[sizeof msg - 2] = '\0';
  size_t len = strlen(msg);
  msg[len++] = '\n';
  append(dg, msg, len);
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
