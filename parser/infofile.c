/* infofile.c - infofile reader: lines -> entries, hash index, named values.
 * Syntax facts come from shared/corpus/carmaker/FORMATS.md (a); see
 * man/cmsim-infofile.5 for the accepted grammar. */
#include "infofile.h"

#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "strutil.h"

/* ---------------------------------------------------------------- sniffing */

static const char* nextLine(const char* p, const char* end, const char** eol) {
  const char* q = memchr(p, '\n', (size_t)(end - p));
  if (!q) { *eol = end; return end; }
  *eol = q;
  return q + 1;
}

static int startsWith(const char* p, const char* end, const char* s) {
  size_t n = strlen(s);
  return (size_t)(end - p) >= n && memcmp(p, s, n) == 0;
}

static int hasText(const char* text, size_t n, const char* s) {
  size_t m = strlen(s);
  for (size_t i = 0; i + m <= n; i++)
    if (text[i] == s[0] && memcmp(text + i, s, m) == 0) return 1;
  return 0;
}

cmitFileKind cmi_sniff(const char* text, size_t n) {
  const char* end = text + n;
  if (n >= 6 && memcmp(text, "CM-ERG", 6) == 0) return CMI_FILE_ERG;
  /* binary: a NUL first, or a NUL among many control bytes in the first KiB
   * (random data has ~11% of them, text none); a single stray NUL in a text
   * file is reported at its line instead */
  size_t head = n < 1024 ? n : 1024, nnul = 0, nctl = 0;
  for (size_t i = 0; i < head; i++) {
    unsigned char c = (unsigned char)text[i];
    nnul += c == 0;
    nctl += (c > 0 && c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F;
  }
  if ((n > 0 && text[0] == '\0') || nnul >= 4 || (nnul > 0 && nctl * 20 > head))
    return CMI_FILE_BINARY;
  /* look at the first non-blank lines */
  const char* p = text;
  int seen = 0, plain = 1, nplain = 0;
  while (p < end && seen < 40) {
    const char* eol;
    const char* nx = nextLine(p, end, &eol);
    const char* s = p;
    while (s < eol && (cmu_isBlank(*s) || *s == '\r')) s++;
    if (s < eol) {
      if (seen == 0) {
        if (*s == '[' || *s == '$') return CMI_FILE_TIR;
        if (startsWith(s, eol, "**") || startsWith(s, eol, "!#")) return CMI_FILE_TYDEX;
        if (*s == '!') {
          /* "! : FILE_TYPE : TOF" tir headers vs TYDEX rulers: look for **HEADER below */
          return hasText(text, n, "**HEADER") ? CMI_FILE_TYDEX : CMI_FILE_TIR;
        }
        /* session logs: "APPLICATION\t...", "SYSTEM_START\t..." - an upper-case word and a TAB */
        const char* w = s;
        while (w < eol && ((*w >= 'A' && *w <= 'Z') || *w == '_')) w++;
        if (w - s >= 3 && w < eol && *w == '\t') return CMI_FILE_LOG;
        if (startsWith(s, eol, "#INFOFILE")) return CMI_FILE_INFOFILE;
      }
      seen++;
      if (*s != '#') {
        /* a plain list has one bare name per line: no '=', no trailing ':' */
        const char* t = eol;
        while (t > s && (cmu_isBlank(t[-1]) || t[-1] == '\r')) t--;
        int bare = memchr(s, '=', (size_t)(t - s)) == NULL && t[-1] != ':' && s[0] != '\t';
        for (const char* c = s; bare && c < t; c++)
          if (!cmu_isKeyChar((unsigned char)*c) && *c != '*' && *c != '?') bare = 0;
        if (!bare) plain = 0;
        else nplain++;
      }
    }
    p = nx;
  }
  if (plain && nplain > 0) return CMI_FILE_PLAINLIST;
  return CMI_FILE_INFOFILE;
}

const char* cmi_fileKindName(cmitFileKind k) {
  switch (k) {
    case CMI_FILE_INFOFILE: return "infofile";
    case CMI_FILE_BINARY: return "a binary file";
    case CMI_FILE_ERG: return "an ERG result file (binary; its metadata is the .erg.info)";
    case CMI_FILE_TIR: return "an ADAMS tire property file (.tir); a CarMaker tire file refers "
                              "to it with AdamsPropertyFile";
    case CMI_FILE_TYDEX: return "a TYDEX tire measurement file (.tdx); convert it with tireutil";
    case CMI_FILE_LOG: return "a CarMaker session log";
    case CMI_FILE_PLAINLIST: return "a plain list of names (old-style OutputQuantities)";
  }
  return "unknown";
}

/* ------------------------------------------------------------ entry storage */

static uint32_t hashKey(const char* s) {
  uint32_t h = 2166136261u;                /* FNV-1a */
  for (; *s; s++) h = (h ^ (unsigned char)*s) * 16777619u;
  return h;
}

static int rehash(cmiFile* f) {
  int nh = 16;
  while (nh < 2 * f->ne + 2) nh *= 2;
  int* h = malloc((size_t)nh * sizeof *h);
  if (!h) return -1;
  for (int i = 0; i < nh; i++) h[i] = -1;
  for (int i = 0; i < f->ne; i++) {
    if (f->e[i].type == CMI_COMMENT) continue;
    uint32_t k = hashKey(f->e[i].key) & (uint32_t)(nh - 1);
    while (h[k] >= 0) k = (k + 1) & (uint32_t)(nh - 1);
    h[k] = i;
  }
  free(f->hash);
  f->hash = h;
  f->nhash = nh;
  return 0;
}

cmiEntry* cmi_find(const cmiFile* f, const char* key) {
  if (!f->nhash) return NULL;
  uint32_t k = hashKey(key) & (uint32_t)(f->nhash - 1);
  while (f->hash[k] >= 0) {
    cmiEntry* e = &f->e[f->hash[k]];
    if (strcmp(e->key, key) == 0) return e;
    k = (k + 1) & (uint32_t)(f->nhash - 1);
  }
  return NULL;
}

int cmi_has(const cmiFile* f, const char* key) { return cmi_find(f, key) != NULL; }

static cmiEntry* addEntry(cmiFile* f) {
  if (f->ne == f->cap) {
    int cap = f->cap ? 2 * f->cap : 64;
    cmiEntry* ne = realloc(f->e, (size_t)cap * sizeof *ne);
    if (!ne) return NULL;
    f->e = ne;
    f->cap = cap;
  }
  cmiEntry* e = &f->e[f->ne++];
  memset(e, 0, sizeof *e);
  return e;
}

static void freeEntry(cmiEntry* e) {
  if (e->val != e->raw) free(e->val);
  free(e->raw);
  free(e->key);
  for (int i = 0; i < e->nlines; i++) {
    if (e->xlines && e->xlines[i] != e->lines[i]) free(e->xlines[i]);
    free(e->lines[i]);
  }
  free(e->xlines);
  free(e->lines);
}

void cmi_free(cmiFile* f) {
  if (!f) return;
  for (int i = 0; i < f->ne; i++) freeEntry(&f->e[i]);
  for (int i = 0; i < f->nnamed; i++) {
    free(f->named[i].name);
    free(f->named[i].def);
  }
  free(f->named);
  free(f->e);
  free(f->hash);
  free(f->text);
  free(f->path);
  free(f);
}

/* ------------------------------------------------------------ named values */

/* a named value is "$Name=default": Name is [A-Za-z_][A-Za-z0-9_]*, the default
 * runs to the next blank or one of )]},;"' ("$none$" and "$Id:" are not named values) */
static int isNameStart(int c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
static int isNameChar(int c) { return isNameStart(c) || (c >= '0' && c <= '9'); }
static int endsDefault(int c) {
  return c == '\0' || c == ' ' || c == '\t' || strchr(")]},;\"'", c) != NULL;
}

/* find the next named value at or after s; returns its '$' or NULL */
static const char* findNamed(const char* s, const char** name, size_t* nname,
                             const char** def, size_t* ndef, const char** after) {
  for (const char* p = strchr(s, '$'); p; p = strchr(p + 1, '$')) {
    const char* q = p + 1;
    if (!isNameStart((unsigned char)*q)) continue;
    while (isNameChar((unsigned char)*q)) q++;
    if (*q != '=') continue;
    *name = p + 1;
    *nname = (size_t)(q - p - 1);
    const char* d = q + 1;
    const char* de = d;
    while (!endsDefault((unsigned char)*de)) de++;
    *def = d;
    *ndef = (size_t)(de - d);
    *after = de;
    return p;
  }
  return NULL;
}

static const char* lookupName(const cmiNameSet* ns, const char* name, size_t n) {
  if (!ns) return NULL;
  for (int i = ns->n - 1; i >= 0; i--)      /* the last -D wins */
    if (strlen(ns->name[i]) == n && memcmp(ns->name[i], name, n) == 0) return ns->value[i];
  return NULL;
}

/* record the named values of s (first occurrence of each name) */
static int collectNamed(cmiFile* f, const char* s, int line) {
  const char *name, *def, *after;
  size_t nn, nd;
  int found = 0;
  while ((s = findNamed(s, &name, &nn, &def, &nd, &after)) != NULL) {
    found = 1;
    int known = 0;
    for (int i = 0; i < f->nnamed; i++)
      if (strlen(f->named[i].name) == nn && memcmp(f->named[i].name, name, nn) == 0) known = 1;
    if (!known) {
      cmiNamed* nv = realloc(f->named, (size_t)(f->nnamed + 1) * sizeof *nv);
      if (!nv) return -1;
      f->named = nv;
      nv[f->nnamed].name = cmu_strndup(name, nn);
      nv[f->nnamed].def = cmu_strndup(def, nd);
      nv[f->nnamed].line = line;
      f->nnamed++;
    }
    s = after;
  }
  return found;
}

/* s with every $Name=default replaced by the override or the default (malloc) */
static char* expandNamed(const char* s, const cmiNameSet* ns) {
  size_t cap = strlen(s) + 64, len = 0;
  char* out = malloc(cap);
  if (!out) return NULL;
  const char *name, *def, *after, *p = s, *dollar;
  size_t nn, nd;
  while (1) {
    dollar = findNamed(p, &name, &nn, &def, &nd, &after);
    size_t lit = dollar ? (size_t)(dollar - p) : strlen(p);
    const char* ov = dollar ? lookupName(ns, name, nn) : NULL;
    const char* rep = ov ? ov : def;
    size_t nrep = dollar ? (ov ? strlen(ov) : nd) : 0;
    if (len + lit + nrep + 1 > cap) {
      cap = 2 * (len + lit + nrep + 1);
      char* no = realloc(out, cap);
      if (!no) { free(out); return NULL; }
      out = no;
    }
    memcpy(out + len, p, lit);
    len += lit;
    if (!dollar) break;
    memcpy(out + len, rep, nrep);
    len += nrep;
    p = after;
  }
  out[len] = '\0';
  return out;
}

int cmi_setNames(cmiFile* f, const cmiNameSet* names, cmiDiag* dg) {
  (void)dg;
  f->names = names;
  for (int i = 0; i < f->ne; i++) {
    cmiEntry* e = &f->e[i];
    if (!e->named) continue;
    if (e->type == CMI_KV) {
      if (e->val != e->raw) free(e->val);
      e->val = expandNamed(e->raw, names);
      if (!e->val) { e->val = e->raw; return -1; }
    } else if (e->type == CMI_BLOCK) {
      for (int k = 0; k < e->nlines; k++) {
        if (e->xlines[k] != e->lines[k]) free(e->xlines[k]);
        e->xlines[k] = strchr(e->lines[k], '$') ? expandNamed(e->lines[k], names) : e->lines[k];
        if (!e->xlines[k]) { e->xlines[k] = e->lines[k]; return -1; }
      }
    }
  }
  return 0;
}

/* ------------------------------------------------------------------ reader */

typedef struct Reader {
  cmiFile* f;
  cmiDiag* dg;
  int nerr;
  cmiEntry* block;            /* open block or NULL */
} Reader;

static void rdError(Reader* r, int line, const char* key, const char* fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void rdError(Reader* r, int line, const char* key, const char* fmt, ...) {
  r->nerr++;
  if (r->nerr > CMI_MAXERR) return;
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  cmi_error(r->dg, r->f->path, line, key, "%s", msg);
}

/* strip one pair of enclosing double quotes; 1 if stripped, -1 if unterminated */
static int unquote(const char* s, size_t n, size_t* b, size_t* e) {
  *b = 0;
  *e = n;
  if (n == 0 || s[0] != '"') return 0;
  if (n >= 2 && s[n - 1] == '"') { *b = 1; *e = n - 1; return 1; }
  if (memchr(s + 1, '"', n - 1) == NULL) return -1;
  return 0;                       /* "a" b: quotes are part of the text */
}

static int checkKey(Reader* r, int line, const char* k, size_t n) {
  if (n == 0) { rdError(r, line, NULL, "empty key before '%s'", "="); return -1; }
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)k[i];
    if (!cmu_isKeyChar(c)) {
      char key[80];
      size_t m = n < sizeof key - 1 ? n : sizeof key - 1;
      memcpy(key, k, m);
      key[m] = '\0';
      char what[16];
      if (c >= 0x20 && c < 0x7F) snprintf(what, sizeof what, "'%c'", c);
      else snprintf(what, sizeof what, "byte 0x%02X", c);
      rdError(r, line, key, "invalid character %s in key (keys use A-Z a-z 0-9 _ . -)", what);
      return -1;
    }
  }
  return 0;
}

static int addKeyed(Reader* r, cmiEntry** out, int line, const char* k, size_t nk) {
  char* key = cmu_strndup(k, nk);
  if (!key) return -1;
  cmiEntry* e = addEntry(r->f);
  if (!e) { free(key); return -1; }
  e->key = key;
  e->line = line;
  *out = e;
  return 0;
}

/* one line of the file, without its line end */
static void readLine(Reader* r, const char* s, size_t n, int line, size_t off, size_t len) {
  cmiFile* f = r->f;

  /* block continuation */
  if (n > 0 && s[0] == '\t') {
    if (!r->block) {
      rdError(r, line, NULL, "TAB-indented line outside a 'Key:' block%s", "");
      return;
    }
    cmiEntry* e = r->block;
    size_t b, q;
    int u = unquote(s + 1, n - 1, &b, &q);
    if (u < 0) { rdError(r, line, e->key, "unterminated quote in block line%s", ""); return; }
    char** nl = realloc(e->lines, (size_t)(e->nlines + 1) * sizeof *nl);
    if (!nl) return;
    e->lines = nl;
    e->lines[e->nlines] = cmu_strndup(s + 1 + b, q - b);
    if (collectNamed(f, e->lines[e->nlines], line) > 0) e->named = 1;
    e->nlines++;
    e->len = off + len - e->off;
    return;
  }
  r->block = NULL;

  /* blank lines and comments are kept for the writer */
  size_t t = n;
  while (t > 0 && cmu_isBlank(s[t - 1])) t--;
  size_t h = 0;
  while (h < t && cmu_isBlank(s[h])) h++;
  if (h == t || s[h] == '#') {
    cmiEntry* e = addEntry(f);
    if (!e) return;
    e->type = CMI_COMMENT;
    e->key = cmu_strndup(s + h, t - h);
    e->line = line;
    e->off = off;
    e->len = len;
    return;
  }

  const char* eq = memchr(s, '=', n);
  if (eq) {
    size_t ke = (size_t)(eq - s);
    while (ke > h && cmu_isBlank(s[ke - 1])) ke--;
    if (checkKey(r, line, s + h, ke - h) < 0) return;
    size_t vb = (size_t)(eq - s) + 1;
    while (vb < t && cmu_isBlank(s[vb])) vb++;
    size_t ve = t < vb ? vb : t;
    size_t b, q;
    char key[80];
    snprintf(key, sizeof key, "%.*s", (int)(ke - h), s + h);
    int u = unquote(s + vb, ve - vb, &b, &q);
    if (u < 0) { rdError(r, line, key, "unterminated quote in value%s", ""); return; }
    cmiEntry* e;
    if (addKeyed(r, &e, line, s + h, ke - h) < 0) return;
    e->type = CMI_KV;
    e->raw = cmu_strndup(s + vb + b, q - b);
    e->val = e->raw;
    e->quoted = u > 0;
    e->off = off;
    e->len = len;
    e->voff = off + vb;
    e->vlen = ve - vb;
    if (collectNamed(f, e->raw, line) > 0) e->named = 1;
    return;
  }

  if (s[t - 1] == ':') {
    if (checkKey(r, line, s + h, t - 1 - h) < 0) return;
    cmiEntry* e;
    if (addKeyed(r, &e, line, s + h, t - 1 - h) < 0) return;
    e->type = CMI_BLOCK;
    e->off = off;
    e->len = len;
    r->block = e;
    return;
  }

  char shown[48];
  size_t m = t - h < 40 ? t - h : 40;
  snprintf(shown, sizeof shown, "%.*s%s", (int)m, s + h, t - h > 40 ? "..." : "");
  rdError(r, line, NULL, "expected 'Key = value' or 'Key:', got '%s'", shown);
}

/* duplicate keys: no real file has one; report both places */
static void checkDuplicates(Reader* r) {
  cmiFile* f = r->f;
  if (rehash(f) < 0) return;
  for (int i = 0; i < f->ne; i++) {
    if (f->e[i].type == CMI_COMMENT) continue;
    cmiEntry* first = cmi_find(f, f->e[i].key);
    if (first != &f->e[i]) {
      char msg[64];
      snprintf(msg, sizeof msg, "duplicate key (first at line %d)", first->line);
      rdError(r, f->e[i].line, f->e[i].key, "%s", msg);
    }
  }
}

static void fillXlines(cmiFile* f) {
  for (int i = 0; i < f->ne; i++) {
    cmiEntry* e = &f->e[i];
    if (e->type != CMI_BLOCK || e->nlines == 0) continue;
    e->xlines = malloc((size_t)e->nlines * sizeof *e->xlines);
    if (!e->xlines) continue;
    for (int k = 0; k < e->nlines; k++) e->xlines[k] = e->lines[k];
  }
}

int cmi_readMem(const char* path, const char* text, size_t n, cmiDiag* dg, cmiFile** out) {
  *out = NULL;
  cmitFileKind kind = cmi_sniff(text, n);
  if (kind != CMI_FILE_INFOFILE) {
    cmi_error(dg, path, 1, NULL, "not an infofile: this is %s", cmi_fileKindName(kind));
    return -1;
  }
  cmiFile* f = calloc(1, sizeof *f);
  if (!f) return -1;
  f->path = cmu_strndup(path, strlen(path));
  f->text = malloc(n + 1);
  if (!f->path || !f->text) { cmi_free(f); return -1; }
  memcpy(f->text, text, n);
  f->text[n] = '\0';
  f->ntext = n;

  Reader r = {f, dg, 0, NULL};
  const char* p = f->text;
  const char* end = f->text + n;
  int line = 0, ncrlf = 0, nlf = 0;
  if (n >= 3 && memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;   /* tolerate a BOM */
  while (p < end && r.nerr < CMI_MAXERR) {
    const char* eol;
    const char* nx = nextLine(p, end, &eol);
    line++;
    size_t len = (size_t)(eol - p);
    if (len > 0 && p[len - 1] == '\r') { len--; ncrlf++; }
    else if (eol < end) nlf++;
    if (len > CMI_MAXLINE) {
      char lim[32];
      snprintf(lim, sizeof lim, "%d", CMI_MAXLINE);
      rdError(&r, line, NULL, "line is longer than %s bytes", lim);
      p = nx;
      continue;
    }
    const char* nul = memchr(p, '\0', len);
    if (nul) {
      char col[24];
      snprintf(col, sizeof col, "%ld", (long)(nul - p) + 1);
      rdError(&r, line, NULL, "NUL byte at column %s (binary data in a text file?)", col);
      p = nx;
      continue;
    }
    long bad = cmu_utf8Check((const unsigned char*)p, len);
    if (bad >= 0) {
      char what[48];
      snprintf(what, sizeof what, "0x%02X at column %ld", (unsigned char)p[bad], bad + 1);
      rdError(&r, line, NULL, "invalid UTF-8 byte %s", what);
      p = nx;
      continue;
    }
    if (line == 1 && len >= 9 && memcmp(p, "#INFOFILE", 9) == 0) f->hasheader = 1;
    readLine(&r, p, len, line, (size_t)(p - f->text), (size_t)(nx - p));
    p = nx;
  }
  if (r.nerr >= CMI_MAXERR && p < end)
    cmi_error(dg, path, line, NULL, "too many errors, giving up on this file");
  f->crlf = ncrlf > nlf;
  if (r.nerr == 0) checkDuplicates(&r);
  if (r.nerr > 0) { cmi_free(f); return -1; }
  fillXlines(f);
  if (cmi_setNames(f, NULL, dg) < 0) { cmi_free(f); return -1; }
  *out = f;
  return 0;
}

int cmi_readFile(const char* path, cmiDiag* dg, cmiFile** out) {
  *out = NULL;
  FILE* fp = fopen(path, "rb");
  if (!fp) {
    cmi_error(dg, path, 0, NULL, "cannot open: %s", strerror(errno));
    return -1;
  }
  size_t cap = 1 << 16, n = 0;
  char* buf = malloc(cap);
  while (buf) {
    size_t got = fread(buf + n, 1, cap - n, fp);
    n += got;
    if (n < cap) break;
    if (cap >= ((size_t)256 << 20)) {          /* infofiles are KB, not GB */
      cmi_error(dg, path, 0, NULL, "file is larger than 256 MiB");
      free(buf);
      fclose(fp);
      return -1;
    }
    cap *= 2;
    char* nb = realloc(buf, cap);
    if (!nb) { free(buf); buf = NULL; }
    else buf = nb;
  }
  int rerr = ferror(fp);
  fclose(fp);
  if (!buf) { cmi_error(dg, path, 0, NULL, "out of memory"); return -1; }
  if (rerr) {
    cmi_error(dg, path, 0, NULL, "read error (is it a folder?)");
    free(buf);
    return -1;
  }
  int rc = cmi_readMem(path, buf, n, dg, out);
  free(buf);
  return rc;
}

/* ------------------------------------------------------------ set from outside */

int cmi_set(cmiFile* f, const char* key, const char* value) {
  cmiEntry* e = cmi_find(f, key);
  char* raw = cmu_strndup(value, strlen(value));
  if (!raw) return -1;
  if (e) {
    freeEntry(e);
    memset(e, 0, sizeof *e);
    e->key = cmu_strndup(key, strlen(key));
  } else {
    e = addEntry(f);
    if (!e) { free(raw); return -1; }
    e->key = cmu_strndup(key, strlen(key));
    if (rehash(f) < 0) return -1;
  }
  e->type = CMI_KV;
  e->raw = raw;
  e->val = raw;
  e->line = 0;
  if (strchr(raw, '$') && collectNamed(f, raw, 0) > 0) {
    e->named = 1;
    e->val = expandNamed(raw, f->names);
    if (!e->val) e->val = raw;
  }
  return 0;
}
