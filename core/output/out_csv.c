/* out_csv.c - CSV writer: names line, units line, one line per row; plain or through zlib */
#include "output.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <zlib.h>

#define BUFSIZE 65536         /* bytes buffered before a write */
#define MAXFIELD 33           /* longest formatted value (cmo_fmtReal: < 32) and its comma */

typedef struct csvCol {
  const void* ptr;
  cmtQType type;
} csvCol;

typedef struct csvState {
  csvCol* col;                /* (ncol) */
  int ncol;
  int sync;
  char* buf;                  /* pending text (len of cap) */
  size_t len, cap, maxrow;
  int fd;                     /* plain: the file; gz: kept for fsync after gzclose */
  gzFile gz;                  /* NULL for plain CSV */
  int failed;                 /* an I/O error happened: no more rows, close fails */
  char ioerr[256];
  char *path, *tmp;
} csvState;

static void freeState(csvState* s) {
  free(s->col);
  free(s->buf);
  free(s->path);
  free(s->tmp);
  free(s);
}

static int sink(csvState* s, const char* p, size_t n) {
  if (!s->gz) {
    if (cmo_writeAll(s->fd, p, n) == 0) return 0;
    snprintf(s->ioerr, sizeof s->ioerr, "%s: write: %s", s->tmp, strerror(errno));
    s->failed = 1;
    return -1;
  }
  while (n > 0) {
    unsigned part = n > (1u << 30) ? 1u << 30 : (unsigned)n;
    if (gzwrite(s->gz, p, part) != (int)part) {
      int zerr;
      const char* m = gzerror(s->gz, &zerr);
      snprintf(s->ioerr, sizeof s->ioerr, "%s: write: %s", s->tmp,
               zerr == Z_ERRNO ? strerror(errno) : m);
      s->failed = 1;
      return -1;
    }
    p += part;
    n -= part;
  }
  return 0;
}

static int flush(csvState* s) {
  if (s->len == 0) return 0;
  if (sink(s, s->buf, s->len) != 0) return -1;
  s->len = 0;
  return 0;
}

/* the names or the units line, straight to the file (only at open) */
static int headerLine(csvState* s, const cmColumn* cols, int units) {
  for (int i = 0; i < s->ncol; i++) {
    const char* t = units ? cols[i].unit : cols[i].name;
    if (i > 0 && sink(s, ",", 1) != 0) return -1;
    if (t && sink(s, t, strlen(t)) != 0) return -1;
  }
  return sink(s, "\n", 1);
}

void* cmo_csvOpen(const char* base, const cmColumn* cols, int ncol, const cmoOptions* opt,
                  int flags, char* err, size_t nerr) {
  csvState* s = calloc(1, sizeof *s);
  if (!s) {
    cmo_setErr(err, nerr, "out of memory");
    return NULL;
  }
  s->fd = -1;
  s->ncol = ncol;
  s->sync = opt->sync;
  s->maxrow = (size_t)ncol * MAXFIELD + 1;
  s->cap = BUFSIZE + s->maxrow;
  s->col = malloc((size_t)ncol * sizeof *s->col);
  s->buf = malloc(s->cap);
  if (!s->col || !s->buf) {
    cmo_setErr(err, nerr, "out of memory");
    freeState(s);
    return NULL;
  }
  for (int i = 0; i < ncol; i++) {
    s->col[i].ptr = cols[i].ptr;
    s->col[i].type = cols[i].type;
  }
  int gz = flags & CMO_CSV_GZ;
  if (cmo_paths(base, gz ? ".csv.gz" : ".csv", &s->path, &s->tmp, err, nerr) != 0) {
    freeState(s);
    return NULL;
  }
  s->fd = cmo_createTmp(s->tmp, err, nerr);
  if (s->fd < 0) {
    freeState(s);
    return NULL;
  }
  if (gz) {
    /* zlib's own gzip header has no file name and time stamp 0: deterministic */
    int zfd = dup(s->fd);
    s->gz = zfd >= 0 ? gzdopen(zfd, "wb") : NULL;
    if (!s->gz) {
      if (zfd >= 0) close(zfd);
      cmo_setErr(err, nerr, "%s: cannot start gzip output", s->tmp);
      close(s->fd);
      unlink(s->tmp);
      freeState(s);
      return NULL;
    }
  }
  if (headerLine(s, cols, 0) != 0 || headerLine(s, cols, 1) != 0) {
    cmo_setErr(err, nerr, "%s", s->ioerr);
    cmo_csvAbandon(s);
    return NULL;
  }
  return s;
}

/* decimal integer; returns the length */
static size_t putInt(char* p, long v) {
  char tmp[24];
  size_t n = 0;
  unsigned long u = v < 0 ? 0ul - (unsigned long)v : (unsigned long)v;
  do {
    tmp[n++] = (char)('0' + u % 10);
    u /= 10;
  } while (u);
  size_t k = 0;
  if (v < 0) p[k++] = '-';
  while (n) p[k++] = tmp[--n];
  return k;
}

int cmo_csvRow(void* be) {
  csvState* s = be;
  if (s->failed) return -1;
  if (s->cap - s->len < s->maxrow && flush(s) != 0) return -1;
  char* p = s->buf + s->len;
  for (int i = 0; i < s->ncol; i++) {
    const csvCol* c = &s->col[i];
    if (i > 0) *p++ = ',';
    switch (c->type) {
      case CM_QDOUBLE: p += cmo_fmtReal(p, *(const double*)c->ptr, 0); break;
      case CM_QFLOAT: p += cmo_fmtReal(p, (double)*(const float*)c->ptr, 1); break;
      case CM_QINT: p += putInt(p, *(const int*)c->ptr); break;
      case CM_QUCHAR: p += putInt(p, *(const unsigned char*)c->ptr); break;
    }
  }
  *p++ = '\n';
  s->len = (size_t)(p - s->buf);
  return 0;
}

int cmo_csvClose(void* be, int completed, const char* endmsg, char* err, size_t nerr) {
  (void)completed;
  (void)endmsg;
  csvState* s = be;
  int rc = s->failed ? -1 : flush(s);
  if (s->gz) {
    int zrc = gzclose(s->gz);
    s->gz = NULL;
    if (zrc != Z_OK && rc == 0) {
      snprintf(s->ioerr, sizeof s->ioerr, "%s: gzip close failed (%d)", s->tmp, zrc);
      rc = -1;
    }
  }
  if (rc == 0 && s->sync && fsync(s->fd) != 0) {
    snprintf(s->ioerr, sizeof s->ioerr, "%s: fsync: %s", s->tmp, strerror(errno));
    rc = -1;
  }
  if (close(s->fd) != 0 && rc == 0) {
    snprintf(s->ioerr, sizeof s->ioerr, "%s: close: %s", s->tmp, strerror(errno));
    rc = -1;
  }
  s->fd = -1;
  if (rc == 0 && rename(s->tmp, s->path) != 0) {
    snprintf(s->ioerr, sizeof s->ioerr, "%s: rename to %s: %s", s->tmp, s->path,
             strerror(errno));
    rc = -1;
  }
  if (rc != 0) {
    cmo_setErr(err, nerr, "%s", s->ioerr);
    unlink(s->tmp);
  }
  freeState(s);
  return rc;
}

void cmo_csvAbandon(void* be) {
  csvState* s = be;
  if (s->gz) gzclose(s->gz);
  if (s->fd >= 0) close(s->fd);
  unlink(s->tmp);
  freeState(s);
}
