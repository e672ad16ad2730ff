/* project.h - where referenced files are found.
 *
 * A project root holds Data/ (CarMaker projects) or data/ (this repository).
 * A reference "Examples/DemoCar" of category "Vehicle" is looked up as
 * <root>/Data/Vehicle/Examples/DemoCar (or data/...) in each root of the search
 * path: the project, then every folder of CMSIM_PATH (':'-separated), then the
 * built-in data/ of cmsim. Absolute names are taken as they are. */
#ifndef CMSIM_PROJECT_H
#define CMSIM_PROJECT_H

#include <stddef.h>

#define CMI_MAXROOTS 16
#define CMI_PATHMAX 4096

typedef struct cmiProject {
  int nroot;
  char root[CMI_MAXROOTS][CMI_PATHMAX];   /* search path, first wins */
} cmiProject;

/* project: root folder or NULL (then no project root, only the rest);
 * cmsim_path: the CMSIM_PATH value or NULL; builtin: the built-in data root or NULL.
 * Returns 0, or -1 if a folder given explicitly holds neither Data/ nor data/
 * (message in err). */
int cmi_projInit(cmiProject* p, const char* project, const char* cmsim_path,
                 const char* builtin, char* err, size_t nerr);

/* resolve name of category (Vehicle, Tire, TestRun, Road, Chassis, Misc, Config,
 * Trailer) to an existing regular file. Returns 0 and the path in out; -1 if not
 * found, with every place tried listed in tried ("a, b, c"). */
int cmi_resolve(const cmiProject* p, const char* category, const char* name,
                char* out, size_t nout, char* tried, size_t ntried);

/* a payload next to a file: name relative to the folder of `file` */
int cmi_resolveBeside(const char* file, const char* name, char* out, size_t nout);

/* the folder that holds Data/ or data/ above a file path, if any ("" if none) */
void cmi_projectOf(const char* file, char* out, size_t nout);

/* 1 if path is an existing regular file */
int cmi_isFile(const char* path);
int cmi_isDir(const char* path);

#endif
