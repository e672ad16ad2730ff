/* diag.h - diagnostics collector: every problem reads "path:line: key: message".
 *
 * Parsers and getters do not print; they append to a cmiDiag that the caller
 * owns and prints (cli/) or inspects (tests). Errors are counted; after
 * CMI_DIAG_MAXMSG messages further ones are only counted. */
#ifndef CMSIM_DIAG_H
#define CMSIM_DIAG_H

#include <stddef.h>

#define CMI_DIAG_MAXMSG 50

typedef struct cmiDiag {
  int nerr;      /* errors reported */
  int nwarn;     /* warnings reported */
  int nmsg;      /* messages stored in buf */
  char* buf;     /* messages, each ending in '\n' (NUL-terminated; NULL if none) */
  size_t len, cap;
} cmiDiag;

void cmi_diagInit(cmiDiag* dg);
void cmi_diagFree(cmiDiag* dg);
void cmi_diagClear(cmiDiag* dg);

/* path may be NULL, line <= 0 omits the line, key NULL omits the key */
void cmi_error(cmiDiag* dg, const char* path, int line, const char* key,
               const char* fmt, ...) __attribute__((format(printf, 5, 6)));
void cmi_warn(cmiDiag* dg, const char* path, int line, const char* key,
              const char* fmt, ...) __attribute__((format(printf, 5, 6)));

/* the stored text ("" if none) */
const char* cmi_diagText(const cmiDiag* dg);

#endif
