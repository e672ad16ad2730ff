/* tydex.c - Tydex reader and RT-Tire infofile writer (spec 10.3.2) */
#include "tydex.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "infofile.h"
#include "strutil.h"

#define TDX_PI 3.14159265358979323846

/* default column starts (0-based) of comment, unit and value */
static const int defCols[3] = {10, 40, 50};

typedef struct Parser {
  const char* path;
  cmiDiag* dg;
  cmiTydex* t;
  int oom;
} Parser;

static const struct {
  const char* name;
  cmitTdxSect sect;
} sectNames[] = {
    {"HEADER", CMI_TDX_HEADER},
    {"COMMENTS", CMI_TDX_COMMENTS},
    {"CONSTANTS", CMI_TDX_CONSTANTS},
    {"MODELPARAMETERS", CMI_TDX_MODELPARAMETERS},
    {"MEASURCHANNELS", CMI_TDX_MEASURCHANNELS},
    {"MEASURDATA", CMI_TDX_MEASURDATA},
    {"END", CMI_TDX_END},
};

static const struct {
  const char* unit;
  double scale;
} units[] = {
    {"", 1}, {"-", 1}, {"1", 1}, {"N", 1}, {"Nm", 1}, {"N/m", 1}, {"N/m/s", 1},
    {"Ns/m", 1}, {"m", 1}, {"m/s", 1}, {"s", 1}, {"rad", 1}, {"rad/s", 1}, {"1/s", 1},
    {"kg", 1}, {"Pa", 1}, {"deg C", 1}, {"degC", 1}, {"C", 1}, {"mm", 1e-3}, {"cm", 1e-2},
    {"inch", 0.0254}, {"in", 0.0254}, {"deg", TDX_PI / 180}, {"deg/s", TDX_PI / 180},
    {"%", 0.01}, {"bar", 1e5}, {"kPa", 1e3}, {"kN", 1e3}, {"N/mm", 1e3}, {"km/h", 1 / 3.6},
    {"rpm", 2 * TDX_PI / 60}, {"1/m", 1}, {"1/rad", 1}, {"N/rad", 1}, {"Nm/rad", 1},
};

int cmi_tdxUnitSI(const char* unit, double* scale) {
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
    if (strcmp(unit, units[i].unit) == 0) {
      *scale = units[i].scale;
      return 0;
    }
  }
  *scale = 1;
  return -1;
}

/* s[a..b) trimmed into dst (size cap), clipped to the line length n */
static void field(const char* s, int n, int a, int b, char* dst, size_t cap) {
  if (a > n) a = n;
  if (b > n || b < 0) b = n;
  while (a < b && isspace((unsigned char)s[a])) a++;
  while (b > a && isspace((unsigned char)s[b - 1])) b--;
  size_t len = (size_t)(b - a);
  if (len >= cap) len = cap - 1;
  memcpy(dst, s + a, len);
  dst[len] = '\0';
}

/* a token that straddles the column boundary b belongs to the field it starts in
 * (some real files are one column off) */
static int bound(const char* s, int n, int b) {
  while (b > 0 && b < n && !isspace((unsigned char)s[b - 1]) && !isspace((unsigned char)s[b]))
    b++;
  return b;
}

/* a whole token of s is a number */
static int fullNum(const char* s, double* v) {
  const char* end;
  if (cmu_parseNum(s, &end, v) != 0) return 0;
  while (isspace((unsigned char)*end)) end++;
  return *end == '\0';
}

static void* grow(Parser* p, void* ptr, int n, size_t elem) {
  /* doubling at powers of two keeps this O(n) without a capacity field */
  if (n > 0 && (n & (n - 1)) != 0) return ptr;
  size_t cap = n == 0 ? 4 : (size_t)n * 2;
  void* np = realloc(ptr, cap * elem);
  if (!np) p->oom = 1;
  return np;
}

static void addItem(Parser* p, cmitTdxSect sect, const char* s, int n, const int* cols,
                    int line) {
  cmiTydex* t = p->t;
  char key[64], unit[64], value[1024];
  int kend = 0;
  while (kend < n && kend < cols[0] && !isspace((unsigned char)s[kend])) kend++;
  field(s, n, 0, kend, key, sizeof key);
  int u0 = bound(s, n, cols[1]), v0 = bound(s, n, cols[2]);
  field(s, n, u0, v0, unit, sizeof unit);
  field(s, n, v0, -1, value, sizeof value);
  if (key[0] == '\0') {
    cmi_error(p->dg, p->path, line, NULL, "no key in columns 1-%d", cols[0]);
    return;
  }
  if (strlen(key) >= sizeof t->item[0].key || strlen(unit) >= sizeof t->item[0].unit) {
    cmi_error(p->dg, p->path, line, NULL, "key or unit too long");
    return;
  }
  void* np = grow(p, t->item, t->nitem, sizeof *t->item);
  if (!np) return;
  t->item = np;
  cmiTdxItem* it = &t->item[t->nitem];
  memset(it, 0, sizeof *it);
  it->sect = sect;
  it->line = line;
  strcpy(it->key, key);
  strcpy(it->unit, unit);
  it->value = cmu_strndup(value, strlen(value));
  if (!it->value) { p->oom = 1; return; }
  t->nitem++;
  if (strcmp(value, "NOTAVAIL") == 0) {
    it->notavail = 1;
    return;
  }
  /* the value may be followed by a factor column (MODELPARAMETERS) */
  char first[256];
  int i = 0;
  while (value[i] && !isspace((unsigned char)value[i]) && i < (int)sizeof first - 1) {
    first[i] = value[i];
    i++;
  }
  first[i] = '\0';
  double v, sc;
  if (first[0] && fullNum(first, &v)) {
    if (cmi_tdxUnitSI(unit, &sc) != 0)
      cmi_warn(p->dg, p->path, line, key, "unknown unit '%s', value taken as is", unit);
    it->isnum = 1;
    it->num = v * sc;
  }
}

static cmiTdxBlock* curBlock(Parser* p) {
  return p->t->nblock ? &p->t->block[p->t->nblock - 1] : NULL;
}

static void addChannel(Parser* p, const char* s, int n, const int* cols, int line,
                       int newBlock) {
  cmiTydex* t = p->t;
  if (newBlock) {
    void* np = grow(p, t->block, t->nblock, sizeof *t->block);
    if (!np) return;
    t->block = np;
    memset(&t->block[t->nblock], 0, sizeof *t->block);
    t->block[t->nblock].line = line;
    t->nblock++;
  }
  cmiTdxBlock* b = curBlock(p);
  char key[64], unit[64], rest[512];
  int kend = 0;
  while (kend < n && kend < cols[0] && !isspace((unsigned char)s[kend])) kend++;
  field(s, n, 0, kend, key, sizeof key);
  int u0 = bound(s, n, cols[1]), v0 = bound(s, n, cols[2]);
  field(s, n, u0, v0, unit, sizeof unit);
  field(s, n, v0, -1, rest, sizeof rest);
  if (key[0] == '\0' || strlen(key) >= sizeof b->ch[0].key ||
      strlen(unit) >= sizeof b->ch[0].unit) {
    cmi_error(p->dg, p->path, line, NULL, "bad channel line (key in columns 1-%d)", cols[0]);
    return;
  }
  double fo[3] = {1, 0, 0};
  const char* q = rest;
  for (int k = 0; k < 3; k++) {
    while (isspace((unsigned char)*q)) q++;
    if (!*q) break;
    const char* end;
    if (cmu_parseNum(q, &end, &fo[k]) != 0 || (*end && !isspace((unsigned char)*end))) {
      int tl = 0;
      while (q[tl] && !isspace((unsigned char)q[tl]) && tl < 20) tl++;
      cmi_error(p->dg, p->path, line, key, "bad %s '%.*s'",
                k == 0 ? "factor" : k == 1 ? "offset1" : "offset2", tl, q);
      return;
    }
    q = end;
  }
  void* np = grow(p, b->ch, b->nch, sizeof *b->ch);
  if (!np) return;
  b->ch = np;
  cmiTdxChannel* c = &b->ch[b->nch++];
  memset(c, 0, sizeof *c);
  strcpy(c->key, key);
  strcpy(c->unit, unit);
  c->factor = fo[0];
  c->offset1 = fo[1];
  c->offset2 = fo[2];
  c->line = line;
  if (cmi_tdxUnitSI(unit, &c->si) != 0)
    cmi_warn(p->dg, p->path, line, key, "unknown unit '%s', values taken as is", unit);
}

static void addRow(Parser* p, const char* s, int n, int line) {
  cmiTdxBlock* b = curBlock(p);
  if (!b || b->nch == 0) {
    cmi_error(p->dg, p->path, line, NULL, "measured data without **MEASURCHANNELS");
    return;
  }
  double row[64];
  int k = 0, i = 0;
  while (i < n) {
    while (i < n && isspace((unsigned char)s[i])) i++;
    if (i >= n) break;
    int a = i;
    while (i < n && !isspace((unsigned char)s[i])) i++;
    char tok[64];
    field(s, n, a, i, tok, sizeof tok);
    if (k >= b->nch || k >= 64) { k++; continue; }
    cmiTdxChannel* c = &b->ch[k];
    double v;
    if (strcmp(tok, "NOTAVAIL") == 0) {
      row[k] = NAN;
    } else if (fullNum(tok, &v)) {
      row[k] = (c->factor * (v + c->offset1) + c->offset2) * c->si;
    } else {
      cmi_error(p->dg, p->path, line, c->key, "bad number '%s'", tok);
      return;
    }
    k++;
  }
  if (k != b->nch) {
    cmi_error(p->dg, p->path, line, NULL, "%d values, expected %d (one per channel)", k,
              b->nch);
    return;
  }
  /* rows grow one at a time; nrow at powers of two doubles the storage */
  int nr = b->nrow;
  if (nr == 0 || (nr & (nr - 1)) == 0) {
    size_t cap = nr == 0 ? 16 : (size_t)nr * 2;
    double* nv = realloc(b->v, cap * (size_t)b->nch * sizeof *nv);
    if (!nv) { p->oom = 1; return; }
    b->v = nv;
  }
  memcpy(b->v + (size_t)nr * (size_t)b->nch, row, (size_t)b->nch * sizeof *row);
  b->nrow++;
}

static void addComment(Parser* p, const char* s, int n) {
  cmiTydex* t = p->t;
  int a = 0;
  if (a < n && s[a] == '!') a++;
  while (a < n && isspace((unsigned char)s[a])) a++;
  while (n > a && isspace((unsigned char)s[n - 1])) n--;
  void* np = grow(p, t->comment, t->ncomment, sizeof *t->comment);
  if (!np) return;
  t->comment = np;
  char* c = cmu_strndup(s + a, (size_t)(n - a));
  if (!c) { p->oom = 1; return; }
  t->comment[t->ncomment++] = c;
}

int cmi_tdxReadMem(const char* path, const char* text, size_t n, cmiTydex* t, cmiDiag* dg) {
  memset(t, 0, sizeof *t);
  Parser p = {path, dg, t, 0};
  int nerr0 = dg->nerr;
  cmitTdxSect sect = CMI_TDX_NONE;
  const int* cols = defCols;
  int line = 0, newBlock = 1, seenHeader = 0, lastData = 0;
  size_t pos = 0;
  while (pos < n && sect != CMI_TDX_END && !p.oom) {
    size_t e = pos;
    while (e < n && text[e] != '\n') e++;
    const char* s = text + pos;
    size_t len = e - pos;
    pos = e < n ? e + 1 : n;
    line++;
    if (len > 0 && s[len - 1] == '\r') len--;
    if (len > 4096) {
      cmi_error(dg, path, line, NULL, "line longer than 4096 characters");
      break;
    }
    int ln = (int)len;
    for (int i = 0; i < ln; i++) {
      if (s[i] == '\0') {
        cmi_error(dg, path, line, NULL, "NUL byte: not a Tydex text file");
        goto done;
      }
    }
    int a = 0;
    while (a < ln && isspace((unsigned char)s[a])) a++;
    if (a == ln) continue;
    if (ln - a >= 2 && s[a] == '*' && s[a + 1] == '*') {
      char name[32];
      field(s, ln, a + 2, ln, name, sizeof name);
      sect = CMI_TDX_OTHER;
      for (size_t k = 0; k < sizeof sectNames / sizeof sectNames[0]; k++)
        if (strcmp(name, sectNames[k].name) == 0) sect = sectNames[k].sect;
      if (sect == CMI_TDX_OTHER)
        cmi_warn(dg, path, line, NULL, "section **%s not supported, skipped", name);
      if (sect == CMI_TDX_HEADER) seenHeader = 1;
      if (sect == CMI_TDX_MEASURCHANNELS) newBlock = 1;
      if (sect == CMI_TDX_MEASURDATA) {
        cmiTdxBlock* b = curBlock(&p);
        if (newBlock || !b) {
          cmi_error(dg, path, line, NULL, "**MEASURDATA without **MEASURCHANNELS before it");
          goto done;
        }
        b->line = line;
      }
      continue;
    }
    if (s[0] == '!') {
      /* rulers and comments; rulers are not trusted for the columns: real files
       * have 9-dash rulers over 8-column keys */
      int rule = ln >= 3 && s[1] == '-' && s[2] == '-';
      if (sect == CMI_TDX_COMMENTS && !rule) addComment(&p, s, ln);
      continue;
    }
    switch (sect) {
      case CMI_TDX_NONE:
        cmi_error(dg, path, line, NULL, "text before the first section (not a Tydex file?)");
        goto done;
      case CMI_TDX_HEADER:
      case CMI_TDX_CONSTANTS:
      case CMI_TDX_MODELPARAMETERS:
        addItem(&p, sect, s, ln, cols, line);
        break;
      case CMI_TDX_COMMENTS:
        addComment(&p, s, ln);
        break;
      case CMI_TDX_MEASURCHANNELS:
        addChannel(&p, s, ln, cols, line, newBlock);
        newBlock = 0;
        break;
      case CMI_TDX_MEASURDATA:
        addRow(&p, s, ln, line);
        lastData = line;
        break;
      case CMI_TDX_OTHER:
      case CMI_TDX_END:
        break;
    }
    if (dg->nerr - nerr0 >= 20) {
      cmi_error(dg, path, line, NULL, "too many errors, giving up");
      goto done;
    }
  }
  if (p.oom) {
    cmi_error(dg, path, line, NULL, "out of memory");
  } else if (sect != CMI_TDX_END) {
    cmi_error(dg, path, line, NULL, "no **END: the file is truncated%s",
              lastData == line ? " (in the measured data)" : "");
  } else if (!seenHeader && dg->nerr == nerr0) {
    cmi_warn(dg, path, 1, NULL, "no **HEADER section");
  }
  for (int k = 0; k < t->nblock && dg->nerr == nerr0; k++)
    if (t->block[k].nrow == 0)
      cmi_warn(dg, path, t->block[k].line, NULL, "measured data block without rows");
done:
  return dg->nerr > nerr0 ? -1 : 0;
}

int cmi_tdxReadFile(const char* path, cmiTydex* t, cmiDiag* dg) {
  memset(t, 0, sizeof *t);
  FILE* fp = fopen(path, "rb");
  if (!fp) {
    cmi_error(dg, path, 0, NULL, "cannot open: %s", strerror(errno));
    return -1;
  }
  size_t len = 0, cap = 65536;
  char* buf = malloc(cap);
  while (buf) {
    len += fread(buf + len, 1, cap - len, fp);
    if (len < cap) break;
    if (cap >= ((size_t)64 << 20)) { free(buf); buf = NULL; break; }
    char* nb = realloc(buf, cap * 2);
    if (!nb) { free(buf); buf = NULL; break; }
    buf = nb;
    cap *= 2;
  }
  int rerr = ferror(fp);
  fclose(fp);
  if (!buf || rerr) {
    free(buf);
    cmi_error(dg, path, 0, NULL, rerr ? "read error" : "too large or out of memory");
    return -1;
  }
  int rc = cmi_tdxReadMem(path, buf, len, t, dg);
  free(buf);
  return rc;
}

void cmi_tdxFree(cmiTydex* t) {
  for (int i = 0; i < t->nitem; i++) free(t->item[i].value);
  free(t->item);
  for (int i = 0; i < t->nblock; i++) {
    free(t->block[i].ch);
    free(t->block[i].v);
  }
  free(t->block);
  for (int i = 0; i < t->ncomment; i++) free(t->comment[i]);
  free(t->comment);
  memset(t, 0, sizeof *t);
}

const cmiTdxItem* cmi_tdxFind(const cmiTydex* t, cmitTdxSect s, const char* key) {
  for (int i = 0; i < t->nitem; i++)
    if ((s == CMI_TDX_NONE || t->item[i].sect == s) && strcmp(t->item[i].key, key) == 0)
      return &t->item[i];
  return NULL;
}

int cmi_tdxChannel(const cmiTdxBlock* b, const char* key) {
  for (int i = 0; i < b->nch; i++)
    if (strcmp(b->ch[i].key, key) == 0) return i;
  return -1;
}

/* --- RT-Tire writer ------------------------------------------------------------ */

/* the first of the axis-system variants (W wheel, H hub, C contact) a block has */
static int chanAny(const cmiTdxBlock* b, const char* base) {
  static const char sfx[] = "WHC";
  char k[16];
  for (int i = 0; i < 3; i++) {
    snprintf(k, sizeof k, "%s%c", base, sfx[i]);
    int c = cmi_tdxChannel(b, k);
    if (c >= 0) return c;
  }
  return -1;
}

typedef struct Rows {
  int n, cap;
  double* v;                /* n x 3 */
} Rows;

static int rowsAdd(Rows* r, double a, double b, double c) {
  if (r->n == r->cap) {
    int cap = r->cap ? r->cap * 2 : 64;
    double* nv = realloc(r->v, (size_t)cap * 3 * sizeof *nv);
    if (!nv) return -1;
    r->v = nv;
    r->cap = cap;
  }
  r->v[3 * r->n] = a;
  r->v[3 * r->n + 1] = b;
  r->v[3 * r->n + 2] = c;
  r->n++;
  return 0;
}

static int rowCmp(const void* pa, const void* pb) {
  const double *a = pa, *b = pb;
  for (int k = 0; k < 2; k++) {
    if (a[k] < b[k]) return -1;
    if (a[k] > b[k]) return 1;
  }
  return 0;
}

/* collect (Fz, x, y) from every block with the channels; rows measured with
 * inclination or with the other slip quantity nonzero are left out */
static int collect(const cmiTydex* t, const char* xKey, const char* otherKey,
                   const char* yBase, Rows* r, int* skipped) {
  for (int k = 0; k < t->nblock; k++) {
    const cmiTdxBlock* b = &t->block[k];
    int cz = chanAny(b, "FZ"), cx = cmi_tdxChannel(b, xKey), cy = chanAny(b, yBase);
    int cg = cmi_tdxChannel(b, "INCLANGL"), co = cmi_tdxChannel(b, otherKey);
    if (cz < 0 || cx < 0 || cy < 0) continue;
    for (int i = 0; i < b->nrow; i++) {
      const double* v = b->v + (size_t)i * (size_t)b->nch;
      if (isnan(v[cz]) || isnan(v[cx]) || isnan(v[cy])) { (*skipped)++; continue; }
      if ((cg >= 0 && !(fabs(v[cg]) < 1e-9)) || (co >= 0 && !(fabs(v[co]) < 1e-12))) {
        (*skipped)++;
        continue;
      }
      if (rowsAdd(r, v[cz], v[cx], v[cy]) != 0) return -1;
    }
  }
  if (r->n > 1) qsort(r->v, (size_t)r->n, 3 * sizeof *r->v, rowCmp);
  return 0;
}

static void putNum(FILE* out, const char* key, double v) {
  fprintf(out, "%s = %.10g\n", key, v);
}

static void putTable(FILE* out, const char* key, const char* what, const Rows* r) {
  if (r->n == 0) return;
  fprintf(out, "# %s\n%s:\n", what, key);
  for (int i = 0; i < r->n; i++)
    fprintf(out, "\t%.10g %.10g %.10g\n", r->v[3 * i], r->v[3 * i + 1], r->v[3 * i + 2]);
}

/* a numeric item, or an error / warning when absent or not a number */
static int numItem(const cmiTydex* t, const char* path, cmitTdxSect s, const char* key,
                   int required, double* v, cmiDiag* dg) {
  const cmiTdxItem* it = cmi_tdxFind(t, s, key);
  if (!it || it->notavail) {
    if (required)
      cmi_error(dg, path, it ? it->line : 0, key, "required %s %s", it ? "value is" : "key",
                it ? "NOTAVAIL" : "missing");
    return -1;
  }
  if (!it->isnum) {
    cmi_error(dg, path, it->line, key, "'%s' is not a number", it->value);
    return -1;
  }
  *v = it->num;
  return 0;
}

int cmi_tdxWriteRTTire(const cmiTydex* t, const cmiTdxImport* opt, FILE* out, cmiDiag* dg,
                       const char* path) {
  int nerr0 = dg->nerr;
  const cmitTdxSect MP = CMI_TDX_MODELPARAMETERS, CO = CMI_TDX_CONSTANTS;
  /* the model parameters of 10.3.2 and their RT-Tire keys */
  static const struct {
    const char* tdx;
    const char* key;
    int required;
  } mp[] = {
      {"ITVS", "Radial.Stiffness", 1}, {"ITVD", "Radial.Damping", 1},
      {"ITRLLO", "LongFrc.Length", 0}, {"ITRLLA", "SideFrc.Length", 0},
      {"ITSSCLO", "StandStill.cLong", 0}, {"ITSSCLA", "StandStill.cSide", 0},
      {"ITRORETL", "RollResist.Factor", 0},
  };
  double mv[7];
  int mhave[7];
  for (int i = 0; i < 7; i++) {
    mhave[i] = numItem(t, path, MP, mp[i].tdx, mp[i].required, &mv[i], dg) == 0;
    if (!mhave[i] && !mp[i].required && !cmi_tdxFind(t, MP, mp[i].tdx))
      cmi_warn(dg, path, 0, mp[i].tdx, "missing, %s left to the model default", mp[i].key);
  }
  double krol = 0, dia = 0, width = 0, asp = 0, rim = 0;
  int hKrol = numItem(t, path, CO, "KROLRAD", 1, &krol, dg) == 0;
  int hDia = numItem(t, path, CO, "OVALLDIA", 0, &dia, dg) == 0;
  if (!hDia) hDia = numItem(t, path, CO, "NOMDIAME", 0, &dia, dg) == 0;
  int hWidth = numItem(t, path, CO, "NOMWIDTH", 0, &width, dg) == 0;
  int hAsp = numItem(t, path, CO, "ASPRATIO", 0, &asp, dg) == 0;
  int hRim = numItem(t, path, CO, "RIMDIAME", 0, &rim, dg) == 0;
  const char* side = "left";
  const cmiTdxItem* as = cmi_tdxFind(t, CO, "TYWHASSB");
  if (as && strcmp(as->value, "REFSWRIGHT") == 0) side = "right";

  Rows lx = {0, 0, NULL}, sy = {0, 0, NULL}, az = {0, 0, NULL};
  int skipped = 0, skY = 0, skZ = 0;
  if (collect(t, "LONGSLIP", "SLIPANGL", "FX", &lx, &skipped) != 0 ||
      collect(t, "SLIPANGL", "LONGSLIP", "FY", &sy, &skY) != 0 ||
      collect(t, "SLIPANGL", "LONGSLIP", "MZ", &az, &skZ) != 0) {
    cmi_error(dg, path, 0, NULL, "out of memory");
  }
  if (skY > skipped) skipped = skY;
  if (skZ > skipped) skipped = skZ;
  if (lx.n + sy.n + az.n == 0)
    cmi_error(dg, path, 0, NULL,
              "no characteristic: the measured channels give none of Fz/LONGSLIP/Fx, "
              "Fz/SLIPANGL/Fy, Fz/SLIPANGL/Mz");
  else if (skipped)
    cmi_warn(dg, path, 0, NULL,
             "%d measured rows left out (NOTAVAIL, inclination or combined slip)", skipped);
  if (dg->nerr > nerr0) {
    free(lx.v);
    free(sy.v);
    free(az.v);
    return -1;
  }
  double fmax = 0;
  const Rows* all[3] = {&lx, &sy, &az};
  for (int k = 0; k < 3; k++)
    for (int i = 0; i < all[k]->n; i++)
      if (all[k]->v[3 * i] > fmax) fmax = all[k]->v[3 * i];

  fputs("#INFOFILE1.1 (UTF-8) - Do not remove this line!\n", out);
  fputs("FileIdent = CarMaker-Tire-RTTire 3\n", out);
  fputs("FileCreator = ", out);
  cmi_writeValue(opt && opt->creator ? opt->creator : "cmsim tireutil", out);
  fputc('\n', out);
  if (opt && opt->createArgs) {
    fputs("CreateArgs = ", out);
    cmi_writeValue(opt->createArgs, out);
    fputc('\n', out);
  }
  fputs("Description:\n", out);
  char buf[512];
  snprintf(buf, sizeof buf, "Imported from Tydex file '%s'",
           opt && opt->source ? opt->source : "");
  fputc('\t', out);
  cmi_writeBlockLine(buf, out);
  fputc('\n', out);
  static const char* const descKeys[] = {"IDENTITY", "MANUFACT", "PARTNUM", "SUPPLIER", "DATE"};
  for (size_t k = 0; k < sizeof descKeys / sizeof descKeys[0]; k++) {
    const cmiTdxItem* it = cmi_tdxFind(t, CMI_TDX_NONE, descKeys[k]);
    if (!it || !it->value[0]) continue;
    snprintf(buf, sizeof buf, "%s: %s", descKeys[k], it->value);
    fputc('\t', out);
    cmi_writeBlockLine(buf, out);
    fputc('\n', out);
  }
  for (int k = 0; k < t->ncomment; k++) {
    if (!t->comment[k][0]) continue;
    fputc('\t', out);
    cmi_writeBlockLine(t->comment[k], out);
    fputc('\n', out);
  }
  fprintf(out, "\nSide = %s\nmuRoad = 1\n", side);
  for (int i = 0; i < 2; i++)
    if (mhave[i]) putNum(out, mp[i].key, mv[i]);
  if (hKrol) putNum(out, "KinRollRadius", krol);
  if (hDia) putNum(out, "NomRadius", dia / 2);
  if (hWidth) putNum(out, "NomWidth", width);
  if (hAsp) putNum(out, "AspectRatio", asp);
  if (hRim) putNum(out, "RimRadius", rim / 2);
  if (fmax > 0) putNum(out, "FLoadMax", fmax);
  for (int i = 2; i < 4; i++)
    if (mhave[i]) putNum(out, mp[i].key, mv[i]);
  if (mhave[3]) putNum(out, "AlignTrq.Length", mv[3]);
  for (int i = 4; i < 6; i++)
    if (mhave[i]) putNum(out, mp[i].key, mv[i]);
  if (mhave[6]) {
    fputs("RollResist.Kind = TrqLoad\n", out);
    putNum(out, mp[6].key, mv[6]);
  }
  fputc('\n', out);
  putTable(out, "LongFrc.Data", "Fz [N]  kappa [-]  Fx [N]", &lx);
  putTable(out, "SideFrc.Data", "Fz [N]  alpha [rad]  Fy [N]", &sy);
  putTable(out, "AlignTrq.Data", "Fz [N]  alpha [rad]  Mz [Nm]", &az);
  free(lx.v);
  free(sy.v);
  free(az.v);
  if (ferror(out)) {
    cmi_error(dg, path, 0, NULL, "write error");
    return -1;
  }
  return 0;
}
