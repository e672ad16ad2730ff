/* lib_corpus.h - walking the corpus of real CarMaker files for tests (shared by
 * test_infofile_corpus.c, test_road.c, test_aero_steer.c, test_susp.c, test_tire.c), and
 * reading the example .tir files (test_tire_ref.c, test_tire_libm.c) */
#ifndef CMSIM_LIB_CORPUS_H
#define CMSIM_LIB_CORPUS_H

#include <stddef.h>

/* the value of the environment variable name, def if unset */
const char* lc_envOr(const char* name, const char* def);
/* the corpus folder: $CMSIM_CORPUS, else ../shared/corpus/carmaker */
const char* lc_corpusDir(void);

/* called for each regular file: its path (dir/.../name) and its name */
typedef void (*lcFileFn)(void* ctx, const char* path, const char* name);

/* every regular file below dir, depth first in readdir order; entries starting with '.'
 * are skipped; subfolders are entered down to maxdepth levels below dir (< 0: no limit);
 * files of maxsize bytes or more are skipped (maxsize <= 0: no limit). Returns the
 * number of files passed to fn (0 if dir cannot be opened). */
int lc_walk(const char* dir, int maxdepth, long maxsize, lcFileFn fn, void* ctx);

/* the file as NUL-terminated text (malloc'd, *n its length) if it is text (no NUL byte,
 * under 1 MiB) and contains needle; NULL otherwise */
char* lc_readText(const char* path, const char* needle, size_t* n);

/* an MF .tir file read into *c (parser/tir.h); 0, or -1 with the reader's message reported
 * as a test failure at file:line */
struct cmTireMF52Coef;
int lc_readTir(const char* path, struct cmTireMF52Coef* c, const char* file, int line);

#endif
