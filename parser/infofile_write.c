/* infofile_write.c - canonical writer and byte-preserving in-place edit */
#include <stdlib.h>
#include <string.h>

#include "infofile.h"
#include "strutil.h"

/* a value needs quotes if blanks at either end or a leading quote would
 * otherwise be lost when it is read again */
static int needsQuotes(const char* v) {
  size_t n = strlen(v);
  if (n == 0) return 0;
  return cmu_isBlank(v[0]) || cmu_isBlank(v[n - 1]) || v[0] == '"';
}

void cmi_writeValue(const char* v, FILE* out) {
  if (needsQuotes(v)) fprintf(out, "\"%s\"", v);
  else fputs(v, out);
}

void cmi_writeBlockLine(const char* v, FILE* out) {
  if (v[0] == '\0' || needsQuotes(v)) fprintf(out, "\"%s\"", v);
  else fputs(v, out);
}

int cmi_write(const cmiFile* f, FILE* out) {
  fputs("#INFOFILE1.1 (UTF-8) - Do not remove this line!\n", out);
  for (int i = 0; i < f->ne; i++) {
    const cmiEntry* e = &f->e[i];
    switch (e->type) {
      case CMI_COMMENT:
        /* the old header line is replaced by the canonical one */
        if (e->line == 1 && strncmp(e->key, "#INFOFILE", 9) == 0) break;
        fprintf(out, "%s\n", e->key);
        break;
      case CMI_KV:
        fprintf(out, "%s =", e->key);
        if (e->raw[0]) {
          fputc(' ', out);
          cmi_writeValue(e->raw, out);
        }
        fputc('\n', out);
        break;
      case CMI_BLOCK:
        fprintf(out, "%s:\n", e->key);
        for (int k = 0; k < e->nlines; k++) {
          fputc('\t', out);
          cmi_writeBlockLine(e->lines[k], out);
          fputc('\n', out);
        }
        break;
    }
  }
  return ferror(out) ? -1 : 0;
}

/* growable byte buffer */
typedef struct Buf {
  char* p;
  size_t n, cap;
  int oom;
} Buf;

static void put(Buf* b, const char* s, size_t n) {
  if (b->oom) return;
  if (n > ((size_t)-1) / 4 - b->n) { b->oom = 1; return; }   /* no size can overflow below */
  if (b->n + n + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 1024;
    while (cap < b->n + n + 1) cap *= 2;
    char* np = realloc(b->p, cap);
    if (!np) { b->oom = 1; return; }
    b->p = np;
    b->cap = cap;
  }
  memcpy(b->p + b->n, s, n);
  b->n += n;
  b->p[b->n] = '\0';
}

static void puts_(Buf* b, const char* s) { put(b, s, strlen(s)); }

static void putValue(Buf* b, const char* v) {
  if (needsQuotes(v)) { puts_(b, "\""); puts_(b, v); puts_(b, "\""); }
  else puts_(b, v);
}

/* the line end of the source span [off, off+len) */
static const char* lineEnd(const cmiFile* f, size_t off, size_t len) {
  if (len >= 2 && f->text[off + len - 2] == '\r' && f->text[off + len - 1] == '\n') return "\r\n";
  if (len >= 1 && f->text[off + len - 1] == '\n') return "\n";
  return "";
}

int cmi_editSet(const cmiFile* f, const char* key, const char* value, char** out, size_t* nout) {
  Buf b = {0};
  const cmiEntry* e = cmi_find(f, key);
  if (e && e->line > 0 && e->type == CMI_KV) {
    /* keep "Key =<sep>" as written, replace only the value text */
    size_t sepEnd = e->voff;
    if (!value[0])                          /* "Key =" for an empty value, no trailing blank */
      while (sepEnd > e->off && cmu_isBlank(f->text[sepEnd - 1])) sepEnd--;
    put(&b, f->text, sepEnd);
    if (value[0] && (e->vlen == 0)) {
      /* "Key =" had no separator after '=': add one blank */
      if (sepEnd == 0 || !cmu_isBlank(f->text[sepEnd - 1])) puts_(&b, " ");
    }
    putValue(&b, value);
    size_t rest = e->voff + e->vlen;
    put(&b, f->text + rest, f->ntext - rest);
  } else if (e && e->line > 0 && e->type == CMI_BLOCK) {
    const char* le = lineEnd(f, e->off, e->len);
    put(&b, f->text, e->off);
    puts_(&b, key);
    puts_(&b, " =");
    if (value[0]) { puts_(&b, " "); putValue(&b, value); }
    puts_(&b, le[0] ? le : (f->crlf ? "\r\n" : "\n"));
    size_t rest = e->off + e->len;
    put(&b, f->text + rest, f->ntext - rest);
  } else {
    put(&b, f->text, f->ntext);
    const char* le = f->crlf ? "\r\n" : "\n";
    if (f->ntext > 0 && f->text[f->ntext - 1] != '\n') puts_(&b, le);
    puts_(&b, key);
    puts_(&b, " =");
    if (value[0]) { puts_(&b, " "); putValue(&b, value); }
    puts_(&b, le);
  }
  if (b.oom) { free(b.p); return -1; }
  if (!b.p) put(&b, "", 0);
  *out = b.p;
  *nout = b.n;
  return b.oom ? -1 : 0;
}
