/* dict.h - the data dictionary of one run: every quantity a model exposes (spec ch. 12).
 *
 * A quantity is a name ("Car.v", "Brake.pWB_FL"), a unit, a storage type and a pointer to
 * the model's variable. Models register at build time; everything that needs a quantity in
 * the step loop (DVA, expressions, output) resolves its name once to an index (or, for the
 * output writer, to a cmColumn) and then reads/writes through cm_qGet/cm_qSet: no strings,
 * no allocation. A cmDict belongs to one run context; dictionaries share nothing.
 *
 * Indices are dense, 0..cm_dictCount()-1, in registration order, and never change. */
#ifndef CMSIM_DICT_H
#define CMSIM_DICT_H

#include <stddef.h>

#include "cm_types.h"

/* return codes (negative); functions returning an index return it as a value >= 0 */
enum {
  CM_DICT_OK = 0,
  CM_DICT_EINVAL = -1,        /* NULL argument, unknown type, NULL data pointer, bad unit */
  CM_DICT_ENAME = -2,         /* name empty or not printable ASCII without blanks */
  CM_DICT_EDUP = -3,          /* a quantity of that name is already registered */
  CM_DICT_ENOMEM = -4,        /* out of memory (build time only) */
  CM_DICT_ENOENT = -5,        /* no quantity of that name */
  CM_DICT_ERANGE = -6         /* index outside 0..count-1 */
};

typedef struct cmDict cmDict;

/* new empty dictionary (NULL on out of memory); free with cm_dictFree (NULL is fine) */
cmDict* cm_dictNew(void);
void cm_dictFree(cmDict* d);

/* 1 if name is a valid quantity name: non-empty, only printable ASCII 0x21..0x7E */
int cm_dictNameOk(const char* name);

/* register a quantity; name and unit are copied (unit NULL means "", it must be printable
 * ASCII, blanks allowed). ptr must point to storage of the given type that outlives the
 * dictionary's use. Returns the new index, or CM_DICT_ENAME / CM_DICT_EDUP / CM_DICT_EINVAL /
 * CM_DICT_ENOMEM (the dictionary is unchanged on error). */
int cm_dictAdd(cmDict* d, const char* name, const char* unit, cmtQType type, void* ptr);

/* the general quantities of spec 12.1 that the run context owns: Time [s], DeltaT [s],
 * CycleNo [-] (int), Time.Global [s], Time.WC [s]. NULL pointers are skipped.
 * Returns CM_DICT_OK or the first error of cm_dictAdd. */
int cm_dictAddGeneral(cmDict* d, double* time, double* deltat, int* cycleno,
                      double* timeglobal, double* timewc);

/* number of registered quantities */
int cm_dictCount(const cmDict* d);

/* exact, case-sensitive lookup through the hash (build time): index or CM_DICT_ENOENT.
 * cm_dictFindN looks up name[0..len) (for tokens inside a longer text). */
int cm_dictFind(const cmDict* d, const char* name);
int cm_dictFindN(const cmDict* d, const char* name, size_t len);

/* glob lookup (fnmatch rules without flags: '*', '?', '[..]', '[!..]', '\' escapes; '.' is
 * an ordinary character, so "Car.*" matches "Car.v" and "Car.Fz.FL"). Stores up to max
 * matching indices in registration order into idx (idx may be NULL if max is 0) and returns
 * the total number of matches (which may exceed max), or CM_DICT_EINVAL. */
int cm_dictGlob(const cmDict* d, const char* pattern, int* idx, int max);

/* name, unit and type of quantity i, or NULL / NULL / CM_QDOUBLE if i is out of range */
const char* cm_dictName(const cmDict* d, int i);
const char* cm_dictUnit(const cmDict* d, int i);
cmtQType cm_dictType(const cmDict* d, int i);

/* "double", "float", "int", "uchar" (for `cmsim quantities`); "?" for an unknown type */
const char* cm_qTypeName(cmtQType t);

/* fill col from quantity i (for listing and the output writer); CM_DICT_OK or ERANGE.
 * The strings point into the dictionary and live as long as it does. */
int cm_dictColumn(const cmDict* d, int i, cmColumn* col);

/* fill cols[0..n) from the indices idx[0..n); CM_DICT_OK, or CM_DICT_ERANGE (cols is then
 * filled up to the first bad index) */
int cm_dictColumns(const cmDict* d, const int* idx, int n, cmColumn* cols);

/* step-loop access by index, converting through double. cm_qGet returns NAN for an index
 * out of range. cm_qSet stores v in the quantity's type: float by C conversion (beyond the
 * float range: +-inf); int and uchar by rounding to nearest (halves away from zero),
 * saturating at the type's range (uchar 0..255), NaN stores 0.
 * Returns CM_DICT_OK or CM_DICT_ERANGE. */
double cm_qGet(const cmDict* d, int i);
int cm_qSet(cmDict* d, int i, double v);

/* short English text of a CM_DICT_* code */
const char* cm_dictStrError(int code);

#endif
