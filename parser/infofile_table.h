/* infofile_table.h - infofile tables as characteristic tables (core/util/table.h).
 *
 * Each getter reads "Key:" + rows with cmi_getTable and builds a core table;
 * the scalar form "Key = v" gives a constant. Problems name the source line and
 * the row as cmi_getTable counts rows (the block line, comment lines included):
 *   "path:LINE: KEY: row N: x = 0.01 is not greater than the previous 0.02".
 * Returns 1 present and valid, 0 absent, -1 error (message in dg); on 0 and -1
 * *out is empty (safe to free with the matching cmu_*Free). */
#ifndef CMSIM_INFOFILE_TABLE_H
#define CMSIM_INFOFILE_TABLE_H

#include "infofile.h"
#include "util/table.h"

/* 2 columns "x y", x strictly increasing; extrap is a cmutExtrap */
int cmi_getLut1(cmiFile* f, const char* key, int extrap, cmuLut1* out, cmiDiag* dg);

/* 3 columns "x y z" in any order forming a complete grid (FORMATS.md c.1) */
int cmi_getMap2Triplets(cmiFile* f, const char* key, cmuMap2* out, cmiDiag* dg);

/* a matrix: first row a placeholder then the x grid, then one row per y:
 * "y z(x1,y) z(x2,y) ..."; at most 32 columns (cmi_getTable's row limit) */
int cmi_getMap2Block(cmiFile* f, const char* key, cmuMap2* out, cmiDiag* dg);

/* 3 columns "x y z" in blocks of equal x (spec 8.3.1), blocks may differ in y */
int cmi_getMapSec(cmiFile* f, const char* key, cmuMapSec* out, cmiDiag* dg);

#endif
