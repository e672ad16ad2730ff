/* outquant.c - output quantity lists */
#include "outquant.h"

#include <stdlib.h>
#include <string.h>

#include "infofile.h"
#include "strutil.h"

int cmi_outSelAdd(cmiOutSel* s, const char* pattern) {
  char** np = realloc(s->pattern, (size_t)(s->npattern + 1) * sizeof *np);
  if (!np) return -1;
  s->pattern = np;
  np[s->npattern] = cmu_strndup(pattern, strlen(pattern));
  if (!np[s->npattern]) return -1;
  s->npattern++;
  return 0;
}

void cmi_outSelFree(cmiOutSel* s) {
  for (int i = 0; i < s->npattern; i++) free(s->pattern[i]);
  free(s->pattern);
  memset(s, 0, sizeof *s);
}

/* a name or glob: printable ASCII without blanks */
static int validPattern(const char* p, size_t n) {
  for (size_t i = 0; i < n; i++)
    if ((unsigned char)p[i] <= 0x20 || (unsigned char)p[i] >= 0x7F) return 0;
  return n > 0;
}

/* one line of a plain list: blanks around, '#' to the end is a comment */
static int addListLine(cmiOutSel* s, const char* path, int line, const char* l, cmiDiag* dg) {
  const char* b = l;
  while (cmu_isBlank(*b)) b++;
  const char* e = b;
  while (*e && *e != '#') e++;
  while (e > b && (cmu_isBlank(e[-1]) || e[-1] == '\r')) e--;
  if (e == b) return 0;
  if (!validPattern(b, (size_t)(e - b))) {
    cmi_error(dg, path, line, NULL, "expected one quantity name or pattern, got '%.*s'",
              (int)(e - b > 60 ? 60 : e - b), b);
    return -1;
  }
  char tmp[256];
  if ((size_t)(e - b) >= sizeof tmp) {
    cmi_error(dg, path, line, NULL, "quantity name longer than %zu characters", sizeof tmp - 1);
    return -1;
  }
  memcpy(tmp, b, (size_t)(e - b));
  tmp[e - b] = '\0';
  return cmi_outSelAdd(s, tmp);
}

static int readPlain(const char* path, const char* text, size_t n, cmiOutSel* out, cmiDiag* dg) {
  int line = 0, bad = 0;
  const char* p = text;
  const char* end = text + n;
  while (p < end) {
    const char* nl = memchr(p, '\n', (size_t)(end - p));
    const char* le = nl ? nl : end;
    line++;
    char buf[512];
    size_t len = (size_t)(le - p);
    if (len >= sizeof buf || memchr(p, '\0', len)) {
      cmi_error(dg, path, line, NULL, "line too long or binary");
      bad = 1;
    } else {
      memcpy(buf, p, len);
      buf[len] = '\0';
      if (addListLine(out, path, line, buf, dg) < 0) bad = 1;
    }
    p = nl ? nl + 1 : end;
  }
  return bad ? -1 : 0;
}

/* the new style: groups fast/normal/slow */
static int readInfo(cmiFile* f, cmiOutSel* out, cmiDiag* dg) {
  static const char* const group[] = {"fast", "normal", "slow"};
  int bad = 0;
  const char* fmt;
  cmi_getStr(f, "DStore.Format", "", &fmt, dg);
  snprintf(out->format, sizeof out->format, "%s", fmt);
  for (int g = 0; g < 3; g++) {
    char key[64];
    snprintf(key, sizeof key, "DStore.Quantities.%s", group[g]);
    const char* const* lines;
    int nl = cmi_getLines(f, key, &lines);
    cmiEntry* e = cmi_find(f, key);
    int any = 0;
    for (int i = 0; i < nl; i++) {
      int before = out->npattern;
      if (addListLine(out, f->path, e && e->line > 0 ? e->line + 1 + i : 0, lines[i], dg) < 0) bad = 1;
      any |= out->npattern > before;
    }
    snprintf(key, sizeof key, "DStore.dt.%s", group[g]);
    double dt;
    if (cmi_getDbl(f, key, 0, &dt, dg) < 0) bad = 1;
    if (any && dt > 0 && (out->dtout == 0 || dt < out->dtout)) out->dtout = dt;
  }
  return bad ? -1 : 0;
}

int cmi_readOutQuant(const char* path, cmiOutSel* out, cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  FILE* fp = fopen(path, "rb");
  if (!fp) { cmi_error(dg, path, 0, NULL, "cannot open"); return -1; }
  char* text = malloc(1 << 20);
  size_t n = text ? fread(text, 1, 1 << 20, fp) : 0;
  fclose(fp);
  if (!text) return -1;
  int rc;
  /* a list with trailing comments is not a "plain list" to the sniffer, but a
   * file without any '=' cannot be the infofile format */
  cmitFileKind k = cmi_sniff(text, n);
  if (k == CMI_FILE_PLAINLIST || (k == CMI_FILE_INFOFILE && !memchr(text, '=', n))) {
    rc = readPlain(path, text, n, out, dg);
  } else {
    cmiFile* f;
    rc = cmi_readMem(path, text, n, dg, &f);
    if (rc == 0) {
      rc = readInfo(f, out, dg);
      cmi_free(f);
    }
  }
  free(text);
  if (rc < 0) cmi_outSelFree(out);
  return rc;
}
