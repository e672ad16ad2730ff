/* infofile.h - the CarMaker infofile engine: read, query, write.
 *
 * Syntax (man/cmsim-infofile.5): an optional "#INFOFILE..." first line;
 * "Key = value" lines (split on the first '='); "Key:" followed by TAB-prefixed
 * block lines; whole-line '#' comments; quoted values and block lines keep their
 * blanks; "$Name=default" named values inside any value or block line.
 *
 * A cmiFile owns all its strings. Getters mark the entries they read as used,
 * so that keys nobody read can be listed. Every problem goes to a cmiDiag as
 * "path:line: key: message". Nothing here prints or exits. */
#ifndef CMSIM_INFOFILE_H
#define CMSIM_INFOFILE_H

#include <stddef.h>
#include <stdio.h>

#include "diag.h"

#define CMI_MAXLINE 65536     /* longest accepted line in bytes (corpus max: 471) */
#define CMI_MAXERR 20         /* a reader gives up on a file after this many errors */
#define CMI_MAXCOL 32         /* widest table (Aero.Coeff has 7 columns) */

typedef enum cmitEntry {
  CMI_KV = 0,                 /* Key = value */
  CMI_BLOCK,                  /* Key: + TAB lines */
  CMI_COMMENT                 /* '#' line or blank line, kept for the writer */
} cmitEntry;

typedef struct cmiEntry {
  char* key;                  /* KV/BLOCK: key; COMMENT: the whole line */
  char* raw;                  /* KV: value as written, quotes removed */
  char* val;                  /* KV: value with named values substituted */
  char** lines;               /* BLOCK: lines as written, quotes removed   (nlines) */
  char** xlines;              /* BLOCK: lines with named values substituted (nlines) */
  int nlines;
  int line;                   /* line of the key in the file; 0 = set from outside (-D) */
  unsigned char type;         /* cmitEntry */
  unsigned char quoted;       /* KV: value was written in double quotes */
  unsigned char used;         /* read by a getter */
  unsigned char named;        /* contains $Name=default */
  size_t off, len;            /* source span: whole lines including their line end */
  size_t voff, vlen;          /* KV: span of the value text in the source */
} cmiEntry;

typedef struct cmiNamed {
  char* name;                 /* without '$' */
  char* def;                  /* default as written */
  int line;                   /* first occurrence */
} cmiNamed;

/* named-value overrides (from -D '$Name=VALUE'); owned by the caller */
typedef struct cmiNameSet {
  int n;
  const char* const* name;
  const char* const* value;
} cmiNameSet;

typedef enum cmitFileKind {
  CMI_FILE_INFOFILE = 0,
  CMI_FILE_BINARY,
  CMI_FILE_ERG,
  CMI_FILE_TIR,
  CMI_FILE_TYDEX,
  CMI_FILE_LOG,
  CMI_FILE_PLAINLIST
} cmitFileKind;

typedef struct cmiFile {
  char* path;                 /* as given to the reader (used in messages) */
  char* text;                 /* the source bytes, NUL-terminated */
  size_t ntext;
  cmiEntry* e;                /* entries in file order                      (ne) */
  int ne, cap;
  int* hash;                  /* open addressing over e by key; -1 = empty (nhash) */
  int nhash;
  cmiNamed* named;            /* named values found in the file             (nnamed) */
  int nnamed;
  int hasheader;              /* first line was "#INFOFILE..." */
  int crlf;                   /* most line ends are CRLF */
  const cmiNameSet* names;    /* overrides in force (not owned) */
} cmiFile;

/* classify a buffer: is it an infofile at all? (ERG, .tir, .tdx, logs, lists are not) */
cmitFileKind cmi_sniff(const char* text, size_t n);
const char* cmi_fileKindName(cmitFileKind k);

/* read a file / a buffer. Returns 0 and *out on success; on any error returns
 * -1, *out = NULL, and the messages are in dg. The buffer is copied. */
int cmi_readFile(const char* path, cmiDiag* dg, cmiFile** out);
int cmi_readMem(const char* path, const char* text, size_t n, cmiDiag* dg, cmiFile** out);
void cmi_free(cmiFile* f);

/* entry lookup (does not mark used); NULL if absent */
cmiEntry* cmi_find(const cmiFile* f, const char* key);
int cmi_has(const cmiFile* f, const char* key);

/* apply named-value overrides: recomputes every value that contains $Name=... */
int cmi_setNames(cmiFile* f, const cmiNameSet* names, cmiDiag* dg);

/* set or add a key from outside (the -D override): a KV entry with line 0 */
int cmi_set(cmiFile* f, const char* key, const char* value);

/* --- typed getters ------------------------------------------------------------
 * Each returns 1 if the key was present and valid, 0 if absent (the default is
 * stored), -1 on a bad value (message in dg, the default is stored). */
int cmi_getStr(cmiFile* f, const char* key, const char* def, const char** out, cmiDiag* dg);
int cmi_getInt(cmiFile* f, const char* key, long def, long* out, cmiDiag* dg);
int cmi_getDbl(cmiFile* f, const char* key, double def, double* out, cmiDiag* dg);
/* exactly n numbers; def may be NULL (zeros) */
int cmi_getVec(cmiFile* f, const char* key, int n, const double* def, double* out, cmiDiag* dg);
/* any number of numbers, up to max; *n receives the count */
int cmi_getNums(cmiFile* f, const char* key, int max, double* out, int* n, cmiDiag* dg);

/* "<ModelName> [<ModelVersion>]" kind values, e.g. "Hookean 1", "RigidBody" */
typedef struct cmiKind {
  char name[96];
  char version[32];           /* "" if none */
} cmiKind;
int cmi_getKind(cmiFile* f, const char* key, cmiKind* out, cmiDiag* dg);

/* a table: rows of ncol numbers from a Key: block, or the scalar form
 * "Key = v" (scalar = 1, nrow = 1, ncol = 1). ncol = 0 accepts any count that
 * is the same in every row, at most CMI_MAXCOL. '#' lines and blank lines inside the block are
 * skipped. The caller frees with cmi_tableFree. */
typedef struct cmiTable {
  int nrow, ncol;
  double* v;                  /* row-major                               (nrow x ncol) */
  int* line;                  /* source line of each row                 (nrow) */
  int scalar;                 /* written as Key = value */
} cmiTable;
int cmi_getTable(cmiFile* f, const char* key, int ncol, cmiTable* out, cmiDiag* dg);
void cmi_tableFree(cmiTable* t);

/* text block: the lines (with named values substituted); returns the count,
 * 0 if absent or empty. A KV entry counts as a one-line text. */
int cmi_getLines(cmiFile* f, const char* key, const char* const** lines);

/* required variants: a missing key is an error "path: key: missing required key" */
int cmi_reqStr(cmiFile* f, const char* key, const char** out, cmiDiag* dg);
int cmi_reqDbl(cmiFile* f, const char* key, double* out, cmiDiag* dg);

/* report a problem about an entry's value at its place: "path:line: key: msg" */
void cmi_entryError(const cmiFile* f, const cmiEntry* e, cmiDiag* dg, const char* fmt, ...)
    __attribute__((format(printf, 4, 5)));

/* keys never read by a getter, in file order; returns the count */
int cmi_unused(const cmiFile* f, const cmiEntry** out, int max);

/* --- writer ---------------------------------------------------------------------
 * canonical form: "#INFOFILE1.1 (UTF-8)" header, LF line ends, "Key = value",
 * blocks with one TAB, quotes where blanks or quotes would otherwise be lost,
 * comments kept in place. Raw values (named values unexpanded) are written. */
int cmi_write(const cmiFile* f, FILE* out);
/* write one value / one block line, quoted when needed */
void cmi_writeValue(const char* v, FILE* out);
void cmi_writeBlockLine(const char* v, FILE* out);

/* --- in-place edit ----------------------------------------------------------------
 * new text with key set to value, everything else byte-for-byte unchanged.
 * An existing "Key = v" keeps its separator and line end; a block becomes
 * "Key = value"; a new key is appended. *out is malloc'd. */
int cmi_editSet(const cmiFile* f, const char* key, const char* value, char** out, size_t* nout);

#endif
