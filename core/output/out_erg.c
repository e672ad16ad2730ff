/* out_erg.c - CarMaker ERG writer: <base>.erg (header + packed LE records) and .erg.info */
#include "output.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "bgwrite.h"

_Static_assert(sizeof(int) == 4, "ERG Int columns are 4 bytes");
_Static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE float and double");

#define HEADER_SIZE 16
#define MAXRECORD 65535       /* the header's record size is a uint16 */
/* the ring of buffers handed to the writer thread (docs/OUTPUT.md, "Writer thread") */
#define ERG_BUFSIZE (1024 * 1024)
#define ERG_NBUF 4
#define MAXMSG 1000           /* longest SimEnd.Message */

/* how one column is sampled and stored */
enum { OP_DOUBLE, OP_D2F, OP_FLOAT, OP_INT, OP_UCHAR };

typedef struct ergCol {
  const void* ptr;
  int op;
} ergCol;

/* a run of n consecutive columns stored the same way (cmo_ergRow: one switch per run) */
typedef struct ergRun {
  int op, n;
} ergRun;

typedef struct ergState {
  ergCol* col;                /* (ncol) */
  const void** ptr;           /* (ncol) the columns' values, in column order */
  ergRun* run;                /* (nrun <= ncol) */
  int nrun;
  const cmColumn* cols;       /* the caller's columns, for names and units at close */
  int ncol;
  cmoOptions opt;             /* strings still owned by the caller */
  size_t rec;                 /* bytes per record */
  cmoBg* bg;                  /* buffers and the thread that writes them to fd */
  int fd;
  int werr;                   /* errno of a failed write, set on the writer thread */
  char ioerr[256];
  char *erg, *ergTmp, *info, *infoTmp;
} ergState;

static const char* const typeName[] = {"Double", "Float", "Float", "Int", "UChar"};
static const size_t typeSize[] = {8, 4, 4, 4, 1};

/* explicit little-endian stores: the host byte order does not matter */
static inline void put32(unsigned char* p, uint32_t v) {
  p[0] = (unsigned char)v;
  p[1] = (unsigned char)(v >> 8);
  p[2] = (unsigned char)(v >> 16);
  p[3] = (unsigned char)(v >> 24);
}

static inline void put64(unsigned char* p, uint64_t v) {
  put32(p, (uint32_t)v);
  put32(p + 4, (uint32_t)(v >> 32));
}

static void freeState(ergState* s) {
  free(s->col);
  free(s->ptr);
  free(s->run);
  free(s->erg);
  free(s->ergTmp);
  free(s->info);
  free(s->infoTmp);
  free(s);
}

/* runs on the writer thread: only fd and werr are touched there */
static int sink(void* ctx, const unsigned char* p, size_t n) {
  ergState* s = ctx;
  if (cmo_writeAll(s->fd, p, n) == 0) return 0;
  s->werr = errno;
  return -1;
}

void* cmo_ergOpen(const char* base, const cmColumn* cols, int ncol, const cmoOptions* opt,
                  int flags, char* err, size_t nerr) {
  (void)flags;
  ergState* s = calloc(1, sizeof *s);
  if (!s) {
    cmo_setErr(err, nerr, "out of memory");
    return NULL;
  }
  s->fd = -1;
  s->cols = cols;
  s->ncol = ncol;
  s->opt = *opt;
  s->col = malloc((size_t)ncol * sizeof *s->col);
  s->ptr = malloc((size_t)ncol * sizeof *s->ptr);
  s->run = malloc((size_t)ncol * sizeof *s->run);
  if (!s->col || (ncol > 0 && (!s->ptr || !s->run))) {
    cmo_setErr(err, nerr, "out of memory");
    freeState(s);
    return NULL;
  }
  for (int i = 0; i < ncol; i++) {
    int op = OP_DOUBLE;
    switch (cols[i].type) {
      case CM_QDOUBLE:
        /* Time stays Double: a Float time loses steps on long runs */
        op = opt->ergFloat && strcmp(cols[i].name, "Time") != 0 ? OP_D2F : OP_DOUBLE;
        break;
      case CM_QFLOAT: op = OP_FLOAT; break;
      case CM_QINT: op = OP_INT; break;
      case CM_QUCHAR: op = OP_UCHAR; break;
    }
    s->col[i].ptr = cols[i].ptr;
    s->col[i].op = op;
    s->rec += typeSize[op];
    s->ptr[i] = cols[i].ptr;
    if (s->nrun > 0 && s->run[s->nrun - 1].op == op) s->run[s->nrun - 1].n++;
    else s->run[s->nrun++] = (ergRun){op, 1};
  }
  if (s->rec > MAXRECORD) {
    cmo_setErr(err, nerr, "%s.erg: record of %zu bytes, ERG allows at most %d (fewer"
               " columns, or Float instead of Double)", base, s->rec, MAXRECORD);
    freeState(s);
    return NULL;
  }
  if (cmo_paths(base, ".erg", &s->erg, &s->ergTmp, err, nerr) != 0 ||
      cmo_paths(base, ".erg.info", &s->info, &s->infoTmp, err, nerr) != 0) {
    freeState(s);
    return NULL;
  }
  s->fd = cmo_createTmp(s->ergTmp, err, nerr);
  if (s->fd < 0) {
    freeState(s);
    return NULL;
  }
  /* whole records per buffer: a buffer holds at least one of the largest (64 KiB); a run
   * known to be short needs no more than its rows (the ring's pages are touched at start) */
  size_t bufsize = cmo_bufSize(ERG_BUFSIZE, MAXRECORD, s->rec, opt ? opt->rowsHint : 0);
  if (cmo_bgStart(&s->bg, bufsize, ERG_NBUF, sink, s, err, nerr) != 0) {
    close(s->fd);
    unlink(s->ergTmp);
    freeState(s);
    return NULL;
  }
  /* header (ERG.md 2.1): it depends only on the columns, so it goes first */
  unsigned char* h = cmo_bgAppend(s->bg, HEADER_SIZE);
  memcpy(h, "CM-ERG\0\0", 8);
  h[8] = 1;                               /* format version */
  h[9] = 0;                               /* little endian */
  h[10] = (unsigned char)(s->rec & 0xff);
  h[11] = (unsigned char)(s->rec >> 8);
  memset(h + 12, 0, 4);
  return s;
}

int cmo_ergRow(void* be) {
  ergState* s = be;
  unsigned char* p = cmo_bgAppend(s->bg, s->rec);
  if (!p) return -1;
  const void* const* ptr = s->ptr;
  for (const ergRun *r = s->run, *rend = r + s->nrun; r < rend; r++) {
    const void* const* end = ptr + r->n;
    switch (r->op) {
      case OP_DOUBLE:
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        /* a little-endian host stores a double as its record bytes: plain copies, four at a
         * time (the loop's own instructions are most of the cost of a column) */
        for (; end - ptr >= 4; ptr += 4, p += 32) {
          memcpy(p, ptr[0], 8);
          memcpy(p + 8, ptr[1], 8);
          memcpy(p + 16, ptr[2], 8);
          memcpy(p + 24, ptr[3], 8);
        }
#endif
        for (; ptr < end; ptr++, p += 8) {
          uint64_t u;
          memcpy(&u, *ptr, 8);
          put64(p, u);
        }
        break;
      case OP_D2F:
        for (; ptr < end; ptr++, p += 4) {
          float f = (float)*(const double*)*ptr;
          uint32_t u;
          memcpy(&u, &f, 4);
          put32(p, u);
        }
        break;
      case OP_FLOAT:
      case OP_INT:
        for (; ptr < end; ptr++, p += 4) {
          uint32_t u;
          memcpy(&u, *ptr, 4);
          put32(p, u);
        }
        break;
      default:
        for (; ptr < end; ptr++) *p++ = *(const unsigned char*)*ptr;
        break;
    }
  }
  return 0;
}

/* growable text for the info file (allocation is fine at close) */
typedef struct strBuf {
  char* p;
  size_t len, cap;
  int oom;
} strBuf;

static void sbAdd(strBuf* b, const char* s, size_t n) {
  if (b->oom) return;
  if (b->len + n + 1 > b->cap) {
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + n + 1) cap *= 2;
    char* np = realloc(b->p, cap);
    if (!np) {
      b->oom = 1;
      return;
    }
    b->p = np;
    b->cap = cap;
  }
  memcpy(b->p + b->len, s, n);
  b->len += n;
  b->p[b->len] = '\0';
}

static void sbStr(strBuf* b, const char* s) { sbAdd(b, s, strlen(s)); }

/* "Key = Value\n" */
static void sbKV(strBuf* b, const char* k1, const char* k2, const char* k3, const char* v) {
  sbStr(b, k1);
  sbStr(b, k2);
  sbStr(b, k3);
  sbStr(b, " = ");
  sbStr(b, v);
  sbStr(b, "\n");
}

/* the end message as one safe value: no splitting characters, ASCII, single blanks */
static void cleanMessage(char* out, const char* msg) {
  size_t n = 0;
  int blank = 0;
  for (const char* m = msg ? msg : ""; *m && n < MAXMSG; m++) {
    unsigned char c = (unsigned char)*m;
    if (c <= ' ' || c >= 0x7f || c == '=' || c == '#' || c == ':') {
      blank = n > 0;
      continue;
    }
    if (blank && n < MAXMSG - 1) out[n++] = ' ';
    blank = 0;
    out[n++] = (char)c;
  }
  out[n] = '\0';
}

static char* infoText(const ergState* s, int completed, const char* endmsg) {
  strBuf b = {NULL, 0, 0, 0};
  char num[64];
  sbStr(&b, "#INFOFILE1.1 (UTF-8) - Do not remove this line!\n\n");
  sbStr(&b, "File.Format = erg\nFile.ByteOrder = LittleEndian\n");
  snprintf(num, sizeof num, "%lld", s->opt.date);
  sbKV(&b, "File.DateInSeconds", "", "", num);
  /* UTC, not local time: the time zone must not change the file */
  time_t t = (time_t)s->opt.date;
  struct tm tm;
  if ((long long)t == s->opt.date && gmtime_r(&t, &tm) &&
      strftime(num, sizeof num, "%Y-%m-%d %H:%M:%S UTC", &tm) > 0)
    sbKV(&b, "File.DateLocal", "", "", num);
  sbStr(&b, "\n");
  for (int i = 0; i < s->ncol; i++) {
    const cmColumn* c = &s->cols[i];
    char at[32];
    snprintf(at, sizeof at, "File.At.%d", i + 1);
    sbKV(&b, at, ".Name", "", c->name);
    sbKV(&b, at, ".Type", "", typeName[s->col[i].op]);
    if (c->unit && c->unit[0]) sbKV(&b, "Quantity.", c->name, ".Unit", c->unit);
    sbStr(&b, "\n");    /* cmerg needs a blank line after every column block */
  }
  if (s->opt.testrun && s->opt.testrun[0]) sbKV(&b, "Testrun", "", "", s->opt.testrun);
  if (s->opt.dt > 0) {
    cmo_fmtReal(num, s->opt.dt, 0);
    sbKV(&b, "SimParam.DeltaT", "", "", num);
  }
  for (int i = 0; i < s->opt.nextra; i++)
    sbKV(&b, s->opt.extra[i].key, "", "", s->opt.extra[i].value);
  sbKV(&b, "SimEnd.Status", "", "", completed ? "completed" : "aborted");
  char msg[MAXMSG + 1];
  cleanMessage(msg, endmsg);
  if (msg[0]) sbKV(&b, "SimEnd.Message", "", "", msg);
#ifdef CMSIM_VERSION
  sbKV(&b, "FileCreator", "", "", "cmsim " CMSIM_VERSION);
#else
  sbKV(&b, "FileCreator", "", "", "cmsim");
#endif
  if (b.oom) {
    free(b.p);
    return NULL;
  }
  return b.p;
}

static int writeInfo(const ergState* s, int completed, const char* endmsg, char* err,
                     size_t nerr) {
  char* text = infoText(s, completed, endmsg);
  if (!text) {
    cmo_setErr(err, nerr, "out of memory");
    return -1;
  }
  int fd = cmo_createTmp(s->infoTmp, err, nerr);
  if (fd < 0) {
    free(text);
    return -1;
  }
  int rc = cmo_writeAll(fd, text, strlen(text));
  if (rc == 0 && s->opt.sync) rc = fsync(fd);
  int e = errno;
  if (close(fd) != 0 && rc == 0) {
    rc = -1;
    e = errno;
  }
  free(text);
  if (rc != 0) {
    cmo_setErr(err, nerr, "%s: write: %s", s->infoTmp, strerror(e));
    unlink(s->infoTmp);
  }
  return rc;
}

int cmo_ergClose(void* be, int completed, const char* endmsg, char* err, size_t nerr) {
  ergState* s = be;
  int rc = cmo_bgFinish(s->bg);
  s->bg = NULL;
  if (rc != 0)
    snprintf(s->ioerr, sizeof s->ioerr, "%s: write: %s", s->ergTmp, strerror(s->werr));
  if (rc == 0 && s->opt.sync && fsync(s->fd) != 0) {
    snprintf(s->ioerr, sizeof s->ioerr, "%s: fsync: %s", s->ergTmp, strerror(errno));
    rc = -1;
  }
  if (close(s->fd) != 0 && rc == 0) {
    snprintf(s->ioerr, sizeof s->ioerr, "%s: close: %s", s->ergTmp, strerror(errno));
    rc = -1;
  }
  s->fd = -1;
  if (rc != 0) {
    cmo_setErr(err, nerr, "%s", s->ioerr);
    unlink(s->ergTmp);
    freeState(s);
    return -1;
  }
  if (writeInfo(s, completed, endmsg, err, nerr) != 0) {
    unlink(s->ergTmp);
    freeState(s);
    return -1;
  }
  /* info first: whoever sees the .erg also finds its .erg.info */
  if (rename(s->infoTmp, s->info) != 0) {
    cmo_setErr(err, nerr, "%s: rename to %s: %s", s->infoTmp, s->info, strerror(errno));
    unlink(s->infoTmp);
    unlink(s->ergTmp);
    rc = -1;
  } else if (rename(s->ergTmp, s->erg) != 0) {
    cmo_setErr(err, nerr, "%s: rename to %s: %s", s->ergTmp, s->erg, strerror(errno));
    unlink(s->info);
    unlink(s->ergTmp);
    rc = -1;
  }
  freeState(s);
  return rc;
}

void cmo_ergAbandon(void* be) {
  ergState* s = be;
  cmo_bgDiscard(s->bg);
  if (s->fd >= 0) close(s->fd);
  unlink(s->ergTmp);
  freeState(s);
}
