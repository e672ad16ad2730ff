/* cli_util.c - shared pieces of the command-line tools */
#include "cli_util.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void cli_error(const char* fmt, ...) {
  va_list ap;
  fputs("cmsim: ", stderr);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
}

void cli_printDiag(const cmiDiag* dg) { fputs(cmi_diagText(dg), stderr); }

const char* cli_builtinData(void) {
  static char dir[CMI_PATHMAX];           /* the CLI's one piece of process state */
  if (dir[0]) return dir;
  char exe[CMI_PATHMAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    char* s = strrchr(exe, '/');
    if (s) {
      *s = '\0';
      snprintf(dir, sizeof dir, "%.3000s/../share/cmsim/data", exe);
      if (cmi_isDir(dir)) return dir;
    }
  }
  snprintf(dir, sizeof dir, "%s", CMSIM_DATADIR);
  /* the search path wants a root holding data/: strip the last component */
  char* s = strrchr(dir, '/');
  if (s && strcmp(s, "/data") == 0) *s = '\0';
  return dir;
}

int cli_project(const cliCommon* c, const char* file_hint, cmiProject* p) {
  char err[CMI_PATHMAX + 100];
  char guess[CMI_PATHMAX];
  const char* proj = c->project;
  if (!proj && file_hint) {
    cmi_projectOf(file_hint, guess, sizeof guess);
    if (guess[0]) proj = guess;
  }
  if (!proj && (cmi_isDir("Data") || cmi_isDir("data"))) proj = ".";
  /* the built-in root holds data/ itself; installed: share/cmsim holds data/ */
  char builtin[CMI_PATHMAX];
  snprintf(builtin, sizeof builtin, "%s", cli_builtinData());
  size_t bl = strlen(builtin);
  if (bl > 5 && strcmp(builtin + bl - 5, "/data") == 0) builtin[bl - 5] = '\0';
  if (cmi_projInit(p, proj, getenv("CMSIM_PATH"), builtin, err, sizeof err) < 0) {
    cli_error("%s", err);
    return -1;
  }
  return 0;
}
