/* project.c - reference resolution over the search path */
#include "project.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

int cmi_isFile(const char* path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

int cmi_isDir(const char* path) {
  struct stat st;
  return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* the data folder of a root: Data/ preferred, else data/; NULL if neither */
static const char* dataDir(const char* root) {
  char p[CMI_PATHMAX + 8];
  snprintf(p, sizeof p, "%s/Data", root);
  if (cmi_isDir(p)) return "Data";
  snprintf(p, sizeof p, "%s/data", root);
  if (cmi_isDir(p)) return "data";
  return NULL;
}

static void addRoot(cmiProject* p, const char* r, size_t n) {
  if (p->nroot >= CMI_MAXROOTS || n == 0 || n >= CMI_PATHMAX) return;
  while (n > 1 && r[n - 1] == '/') n--;
  for (int i = 0; i < p->nroot; i++)
    if (strlen(p->root[i]) == n && memcmp(p->root[i], r, n) == 0) return;
  memcpy(p->root[p->nroot], r, n);
  p->root[p->nroot][n] = '\0';
  p->nroot++;
}

int cmi_projInit(cmiProject* p, const char* project, const char* cmsim_path,
                 const char* builtin, char* err, size_t nerr) {
  memset(p, 0, sizeof *p);
  if (project) {
    if (!dataDir(project)) {
      snprintf(err, nerr, "%s: not a project folder (holds neither Data/ nor data/)", project);
      return -1;
    }
    addRoot(p, project, strlen(project));
  }
  for (const char* s = cmsim_path; s && *s;) {
    const char* c = strchr(s, ':');
    size_t n = c ? (size_t)(c - s) : strlen(s);
    addRoot(p, s, n);
    s = c ? c + 1 : s + n;
  }
  if (builtin) addRoot(p, builtin, strlen(builtin));
  return 0;
}

static void appendTried(char* tried, size_t ntried, const char* path) {
  size_t n = strlen(tried);
  if (n + 3 >= ntried) return;
  snprintf(tried + n, ntried - n, "%s%s", n ? ", " : "", path);
}

int cmi_resolve(const cmiProject* p, const char* category, const char* name,
                char* out, size_t nout, char* tried, size_t ntried) {
  if (ntried) tried[0] = '\0';
  if (name[0] == '/') {
    appendTried(tried, ntried, name);
    if (cmi_isFile(name)) { snprintf(out, nout, "%s", name); return 0; }
    return -1;
  }
  for (int i = 0; i < p->nroot; i++) {
    const char* dd = dataDir(p->root[i]);
    char cand[2 * CMI_PATHMAX];
    snprintf(cand, sizeof cand, "%s/%s/%s/%s", p->root[i], dd ? dd : "Data", category, name);
    appendTried(tried, ntried, cand);
    if (cmi_isFile(cand) && strlen(cand) < nout) {
      snprintf(out, nout, "%s", cand);
      return 0;
    }
  }
  return -1;
}

int cmi_resolveBeside(const char* file, const char* name, char* out, size_t nout) {
  if (name[0] == '/') {
    snprintf(out, nout, "%s", name);
  } else {
    const char* slash = strrchr(file, '/');
    if (slash) snprintf(out, nout, "%.*s/%s", (int)(slash - file), file, name);
    else snprintf(out, nout, "%s", name);
  }
  return cmi_isFile(out) ? 0 : -1;
}

void cmi_projectOf(const char* file, char* out, size_t nout) {
  out[0] = '\0';
  const char* hits[] = {"/Data/", "/data/"};
  const char* best = NULL;
  for (int k = 0; k < 2; k++) {
    for (const char* s = strstr(file, hits[k]); s; s = strstr(s + 1, hits[k]))
      if (!best || s > best) best = s;
  }
  if (best) snprintf(out, nout, "%.*s", (int)(best - file), file);
  else if (strncmp(file, "Data/", 5) == 0 || strncmp(file, "data/", 5) == 0)
    snprintf(out, nout, ".");
}
