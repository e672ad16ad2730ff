/* road45.c - IPGRoad 4.5 "Road.Definition:" lines -> road segment descriptors.
 *
 * Field meanings are inferred from the corpus (see docs/MODELS.md):
 * the FS skidpad TestRun has "TurnRight 9.125 360" (the skidpad centerline
 * radius, a full circle) and "Default 1.5 1.5 1.5 2.0 1 1" (a 3 m track), the
 * low-mu TestRun "Default 1000 1000 1000 1000 0.66 0.66", FS_Braking overrides
 * the lane widths in "Straight 400 3.0 3.0 - -". Fields whose meaning cannot be
 * inferred (the three numbers after the widths, Default fields 7-12) are zero or
 * '-' in every corpus file; a non-zero value there is warned about and ignored. */
#include "road45.h"

#include <stdlib.h>
#include <string.h>

#include "strutil.h"

#define MAXTOK 64
#define DEG2RAD 0.017453292519943295769236907684886

typedef struct Tok {
  const char* s;
  int n;
} Tok;

typedef struct Ctx {
  const char* path;
  int line;
  cmiDiag* dg;
  int nerr;
} Ctx;

/* split on blanks; a {...} Tcl list (may hold blanks) is one token */
static int split(const char* s, Tok* tok, int max) {
  int n = 0;
  while (*s) {
    while (cmu_isBlank(*s)) s++;
    if (!*s) break;
    const char* b = s;
    if (*s == '{') {
      int depth = 0;
      for (; *s; s++) {
        if (*s == '{') depth++;
        else if (*s == '}' && --depth == 0) { s++; break; }
      }
    } else {
      while (*s && !cmu_isBlank(*s)) s++;
    }
    if (n < max) tok[n] = (Tok){b, (int)(s - b)};
    n++;
  }
  return n;
}

static int tokIs(const Tok* t, const char* w) {
  return t->n == (int)strlen(w) && memcmp(t->s, w, (size_t)t->n) == 0;
}

/* an empty value: '-' or the Tcl lists {} and {-} */
static int tokDefault(const Tok* t) { return tokIs(t, "-") || tokIs(t, "{}") || tokIs(t, "{-}"); }

/* one number: 1 = number, 0 = '-', -1 = not a number (error reported) */
static int num(Ctx* c, const Tok* t, const char* what, double* v) {
  if (tokIs(t, "-")) return 0;
  char buf[64];
  const char* end = NULL;
  if (t->n < (int)sizeof buf) {
    memcpy(buf, t->s, (size_t)t->n);
    buf[t->n] = '\0';
    if (cmu_parseNum(buf, &end, v) == 0 && *end == '\0') return 1;
  }
  cmi_error(c->dg, c->path, c->line, CMI_ROAD45_KEY, "%s: expected a number, got '%.*s'", what,
            t->n > 40 ? 40 : t->n, t->s);
  c->nerr++;
  return -1;
}

/* a required positive number */
static int positive(Ctx* c, const Tok* tok, int ntok, int k, const char* elem, const char* what,
                    double* v) {
  if (k >= ntok) {
    cmi_error(c->dg, c->path, c->line, CMI_ROAD45_KEY, "%s: missing %s", elem, what);
    c->nerr++;
    return -1;
  }
  int r = num(c, &tok[k], what, v);
  if (r < 0) return -1;
  if (r == 0 || !(*v > 0)) {
    cmi_error(c->dg, c->path, c->line, CMI_ROAD45_KEY, "%s: %s must be a number > 0, got '%.*s'",
              elem, what, tok[k].n > 40 ? 40 : tok[k].n, tok[k].s);
    c->nerr++;
    return -1;
  }
  return 0;
}

/* optional non-negative fields tok[k..k+m) into dst[]; '-' or absent keeps dst */
static int overrides(Ctx* c, const Tok* tok, int ntok, int k, int m, const char* const* what,
                     double* const* dst) {
  for (int i = 0; i < m && k + i < ntok; i++) {
    double v;
    int r = num(c, &tok[k + i], what[i], &v);
    if (r < 0) return -1;
    if (r == 0) continue;
    if (v < 0) {
      cmi_error(c->dg, c->path, c->line, CMI_ROAD45_KEY, "%s must be >= 0, got %g", what[i], v);
      c->nerr++;
      return -1;
    }
    *dst[i] = v;
  }
  return 0;
}

/* fields whose meaning is not known: numbers or '-'; non-zero ones are noted */
static int unknownFields(Ctx* c, const Tok* tok, int ntok, int k, int m, const char* elem) {
  for (int i = k; i < k + m && i < ntok; i++) {
    double v;
    int r = num(c, &tok[i], "field", &v);
    if (r < 0) return -1;
    if (r > 0 && v != 0.0)
      cmi_warn(c->dg, c->path, c->line, CMI_ROAD45_KEY,
               "%s: field %d (%g) has no known meaning, ignored", elem, i, v);
  }
  /* anything after those: ignored, noted unless it is only defaults */
  int extra = 0;
  for (int i = k + m; i < ntok; i++) extra += !tokDefault(&tok[i]);
  if (extra)
    cmi_warn(c->dg, c->path, c->line, CMI_ROAD45_KEY, "%s: %d trailing fields ignored", elem,
             extra);
  return 0;
}

static const char* const WIDTHS[] = {"lane width left", "lane width right", "margin width left",
                                     "margin width right", "friction left", "friction right"};

static int widths(Ctx* c, const Tok* tok, int ntok, int k, int m, cmRoadSeg* d) {
  double* const dst[] = {&d->wl, &d->wr, &d->ml, &d->mr, &d->mul, &d->mur};
  return overrides(c, tok, ntok, k, m, WIDTHS, dst);
}

static int addSeg(cmiRoad45* rd, const cmRoadSeg* d, int line) {
  cmRoadSeg* ns = realloc(rd->seg, (size_t)(rd->nseg + 1) * sizeof *ns);
  if (!ns) return -1;
  rd->seg = ns;
  int* nl = realloc(rd->line, (size_t)(rd->nseg + 1) * sizeof *nl);
  if (!nl) return -1;
  rd->line = nl;
  rd->seg[rd->nseg] = *d;
  rd->line[rd->nseg] = line;
  rd->nseg++;
  return 0;
}

/* a line read but not modelled */
static void skipped(Ctx* c, cmiRoad45* rd, const Tok* t, const char* why) {
  cmi_warn(c->dg, c->path, c->line, CMI_ROAD45_KEY, "'%.*s' %s, skipped", t->n > 60 ? 60 : t->n,
           t->s, why);
  rd->nskipped++;
}

static int readLine(Ctx* c, cmiRoad45* rd, const char* s) {
  Tok tok[MAXTOK];
  int ntok = split(s, tok, MAXTOK);
  if (ntok == 0 || tok[0].s[0] == '#') return 0;
  if (ntok > MAXTOK) {
    cmi_error(c->dg, c->path, c->line, CMI_ROAD45_KEY, "more than %d fields", MAXTOK);
    c->nerr++;
    return -1;
  }
  const Tok* k = &tok[0];
  if (tokIs(k, "FileIdent")) {
    if (ntok < 3 || !tokIs(&tok[1], "IPGRoad") || !tokIs(&tok[2], "4.5"))
      cmi_warn(c->dg, c->path, c->line, CMI_ROAD45_KEY,
               "FileIdent '%s' is not IPGRoad 4.5, read as 4.5", s);
    return 0;
  }
  if (tokIs(k, "Origin")) {
    double v[4] = {0, 0, 0, 0};
    static const char* const what[] = {"origin x", "origin y", "origin z", "origin heading"};
    if (ntok < 5) {
      cmi_error(c->dg, c->path, c->line, CMI_ROAD45_KEY,
                "Origin: expected x y z heading, got %d values", ntok - 1);
      c->nerr++;
      return -1;
    }
    for (int i = 0; i < 4; i++)
      if (num(c, &tok[1 + i], what[i], &v[i]) < 0) return -1;
    if (ntok > 5)
      cmi_warn(c->dg, c->path, c->line, CMI_ROAD45_KEY, "Origin: %d trailing fields ignored",
               ntok - 5);
    rd->origin = (cmRoadOrigin){v[0], v[1], v[2], v[3] * DEG2RAD};
    return 0;
  }
  if (tokIs(k, "Default")) {
    if (ntok < 2) {
      cmi_error(c->dg, c->path, c->line, CMI_ROAD45_KEY, "Default: no values");
      c->nerr++;
      return -1;
    }
    cmRoadSeg d = rd->def;
    if (widths(c, tok, ntok, 1, 6, &d) < 0) return -1;
    if (unknownFields(c, tok, ntok, 7, 6, "Default") < 0) return -1;
    rd->def = d;
    return 0;
  }
  if (tokIs(k, "Straight")) {
    cmRoadSeg d = rd->def;
    d.kind = CMR_STRAIGHT;
    if (positive(c, tok, ntok, 1, "Straight", "length", &d.length) < 0) return -1;
    if (widths(c, tok, ntok, 2, 4, &d) < 0) return -1;
    if (unknownFields(c, tok, ntok, 6, 3, "Straight") < 0) return -1;
    return addSeg(rd, &d, c->line);
  }
  if (tokIs(k, "TurnLeft") || tokIs(k, "TurnRight")) {
    const char* elem = tokIs(k, "TurnLeft") ? "TurnLeft" : "TurnRight";
    cmRoadSeg d = rd->def;
    double ang;
    d.kind = CMR_ARC;
    if (positive(c, tok, ntok, 1, elem, "radius", &d.radius) < 0) return -1;
    if (positive(c, tok, ntok, 2, elem, "angle", &ang) < 0) return -1;
    d.angle = (elem[4] == 'L' ? 1.0 : -1.0) * ang * DEG2RAD;
    if (widths(c, tok, ntok, 3, 4, &d) < 0) return -1;
    if (unknownFields(c, tok, ntok, 7, 3, elem) < 0) return -1;
    return addSeg(rd, &d, c->line);
  }
  if (tokIs(k, "DigRoad")) {
    if (ntok > 1 && !rd->digroad[0] && tok[1].n < (int)sizeof rd->digroad) {
      memcpy(rd->digroad, tok[1].s, (size_t)tok[1].n);
      rd->digroad[tok[1].n] = '\0';
    }
    skipped(c, rd, &tok[ntok > 1], "(DigRoad: digitized road files are not supported)");
    return 0;
  }
  if (k->s[0] == '+') {
    skipped(c, rd, k, "(marker / road attachment) is not supported");
    return 0;
  }
  skipped(c, rd, k, "is not a known IPGRoad 4.5 element");
  return 0;
}

int cmi_road45Read(const char* const* lines, int n, const char* path, int line0, cmiRoad45* out,
                   cmiDiag* dg) {
  memset(out, 0, sizeof *out);
  out->def = cm_roadSegDefault(1.0);
  Ctx c = {path, 0, dg, 0};
  for (int i = 0; i < n; i++) {
    c.line = line0 > 0 ? line0 + i : 0;
    int before = c.nerr;
    if (readLine(&c, out, lines[i] ? lines[i] : "") < 0 && c.nerr == before) {
      cmi_error(dg, path, c.line, CMI_ROAD45_KEY, "out of memory");
      c.nerr++;
    }
    if (c.nerr >= CMI_MAXERR) break;
  }
  return c.nerr ? -1 : 0;
}

void cmi_road45Free(cmiRoad45* rd) {
  if (!rd) return;
  free(rd->seg);
  free(rd->line);
  rd->seg = NULL;
  rd->line = NULL;
  rd->nseg = 0;
}

int cmi_road45Get(cmiFile* f, cmiRoad45* out, cmiDiag* dg) {
  const cmiEntry* e = cmi_find(f, CMI_ROAD45_KEY);
  const char* const* lines;
  int n = cmi_getLines(f, CMI_ROAD45_KEY, &lines);
  if (!e) {
    memset(out, 0, sizeof *out);
    return 0;
  }
  int line0 = e->line <= 0 ? 0 : e->type == CMI_BLOCK ? e->line + 1 : e->line;
  return cmi_road45Read(lines, n, f->path, line0, out, dg) < 0 ? -1 : 1;
}

int cmi_road45Build(const cmiRoad45* rd, double groundMu, const char* path, int line,
                    cmRoad** out, cmiDiag* dg) {
  char msg[160];
  *out = NULL;
  if (rd->nseg == 0) {
    cmi_error(dg, path, line, CMI_ROAD45_KEY, "no road segments%s%s%s",
              rd->digroad[0] ? " (digitized road '" : "", rd->digroad,
              rd->digroad[0] ? "' not supported)" : "");
    return -1;
  }
  if (cm_roadBuild(rd->seg, rd->nseg, &rd->origin, groundMu, out, msg, sizeof msg) < 0) {
    cmi_error(dg, path, line, CMI_ROAD45_KEY, "%s", msg);
    return -1;
  }
  return 0;
}
