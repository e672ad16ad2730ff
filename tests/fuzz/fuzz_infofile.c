/* fuzz_infofile.c - libFuzzer target: the infofile reader, every getter on
 * every key, the writer and a re-read of what it wrote, and an edit.
 * Properties checked: no crash, no leak (ASan), and what the writer writes
 * reads back (a failure aborts). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "infofile.h"

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

static void exercise(cmiFile* f, cmiDiag* dg) {
  for (int i = 0; i < f->ne; i++) {
    const char* key = f->e[i].key;
    if (f->e[i].type == CMI_COMMENT) continue;
    const char* s;
    long l;
    double d, v[6];
    int n;
    cmiKind k;
    cmiTable t;
    const char* const* lines;
    cmi_getStr(f, key, NULL, &s, dg);
    cmi_getInt(f, key, 0, &l, dg);
    cmi_getDbl(f, key, 0, &d, dg);
    cmi_getVec(f, key, 3, NULL, v, dg);
    cmi_getNums(f, key, 6, v, &n, dg);
    cmi_getKind(f, key, &k, dg);
    if (cmi_getTable(f, key, 0, &t, dg) > 0) cmi_tableFree(&t);
    if (cmi_getTable(f, key, 2, &t, dg) > 0) cmi_tableFree(&t);
    cmi_getLines(f, key, &lines);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f;
  if (cmi_readMem("fuzz", (const char*)data, size, &dg, &f) == 0) {
    exercise(f, &dg);
    /* named-value overrides */
    const char* names[] = {"a", "Speed"};
    const char* values[] = {"1 2", ""};
    cmiNameSet ns = {2, names, values};
    cmi_setNames(f, &ns, &dg);
    exercise(f, &dg);
    /* the written form reads back */
    char* buf = NULL;
    size_t n = 0;
    FILE* m = open_memstream(&buf, &n);
    if (m) {
      cmi_write(f, m);
      fclose(m);
      cmiDiag dg2;
      cmi_diagInit(&dg2);
      cmiFile* g;
      if (cmi_readMem("written", buf, n, &dg2, &g) != 0) {
        fprintf(stderr, "written form does not read back:\n%s", cmi_diagText(&dg2));
        abort();
      }
      cmi_free(g);
      cmi_diagFree(&dg2);
      free(buf);
    }
    /* an edit of the first key, and of a new one */
    for (int i = 0; i < f->ne; i++) {
      if (f->e[i].type == CMI_COMMENT) continue;
      char* out;
      size_t nout;
      if (cmi_editSet(f, f->e[i].key, "x \"y\" ", &out, &nout) == 0) free(out);
      break;
    }
    char* out;
    size_t nout;
    if (cmi_editSet(f, "New.Key", "1", &out, &nout) == 0) free(out);
    cmi_set(f, "Another.Key", "$x=2 3");
    exercise(f, &dg);
    cmi_free(f);
  }
  cmi_diagFree(&dg);
  return 0;
}
