/* lib_corpus.c - walking the corpus of real CarMaker files for tests */
#include "lib_corpus.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "test.h"
#include "tir.h"
#include "tire/tire_mf52.h"

const char* lc_envOr(const char* name, const char* def) {
  const char* v = getenv(name);
  return v ? v : def;
}

const char* lc_corpusDir(void) { return lc_envOr("CMSIM_CORPUS", "../shared/corpus/carmaker"); }

static int walk(const char* dir, int depth, int maxdepth, long maxsize, lcFileFn fn, void* ctx) {
  DIR* d = opendir(dir);
  if (!d) return 0;
  int n = 0;
  struct dirent* e;
  while ((e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.') continue;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    struct stat st;
    if (stat(path, &st) != 0) continue;
    if (S_ISDIR(st.st_mode)) {
      if (maxdepth < 0 || depth < maxdepth) n += walk(path, depth + 1, maxdepth, maxsize, fn, ctx);
    } else if (S_ISREG(st.st_mode) && (maxsize <= 0 || (long)st.st_size < maxsize)) {
      fn(ctx, path, e->d_name);
      n++;
    }
  }
  closedir(d);
  return n;
}

int lc_walk(const char* dir, int maxdepth, long maxsize, lcFileFn fn, void* ctx) {
  return walk(dir, 0, maxdepth, maxsize, fn, ctx);
}

char* lc_readText(const char* path, const char* needle, size_t* n) {
  FILE* fp = fopen(path, "rb");
  if (!fp) return NULL;
  char* text = malloc(1 << 20);
  size_t len = text ? fread(text, 1, (1 << 20) - 1, fp) : 0;
  fclose(fp);
  if (!text) return NULL;
  text[len] = '\0';
  if (strlen(text) != len || !strstr(text, needle)) {
    free(text);
    return NULL;
  }
  *n = len;
  return text;
}

int lc_readTir(const char* path, struct cmTireMF52Coef* c, const char* file, int line) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  int rc = cmi_tirReadFile(path, c, &dg);
  if (rc != 0) cmt_fail(file, line, "%s", cmi_diagText(&dg));
  cmi_diagFree(&dg);
  return rc;
}
