/* test_infofile_write.c - the canonical writer and the byte-preserving edit */
#include <stdlib.h>

#include "infofile.h"
#include "test.h"

static cmiFile* rd(const char* text) {
  cmiDiag dg;
  cmi_diagInit(&dg);
  cmiFile* f = NULL;
  cmi_readMem("T", text, strlen(text), &dg, &f);
  cmi_diagFree(&dg);
  return f;
}

static char* fmt(const cmiFile* f) {
  char* buf = NULL;
  size_t n;
  FILE* m = open_memstream(&buf, &n);
  if (!m) return NULL;
  cmi_write(f, m);
  fclose(m);
  return buf;
}

static void canonical(void) {
  cmiFile* f = rd("#INFOFILE1.1 - Do not remove this line!\r\nFileIdent =\tCarMaker-Car 10\r\n"
                  "## General ###\r\nA=1   \r\nB =\r\nQ = \"x \"\r\nC:\r\n\t\"\"\r\n\t  \r\n\t\"q\" w\r\n"
                  "\t\"  lead\"\r\nD:\r\n");
  ENSURE(f != NULL);
  char* out = fmt(f);
  ENSURE_STR(out,
             "#INFOFILE1.1 (UTF-8) - Do not remove this line!\n"
             "FileIdent = CarMaker-Car 10\n"
             "## General ###\n"
             "A = 1\n"
             "B =\n"
             "Q = \"x \"\n"
             "C:\n"
             "\t\"\"\n"
             "\t\"  \"\n"
             "\t\"\"q\" w\"\n"
             "\t\"  lead\"\n"
             "D:\n");
  /* and it reads back to the same values */
  cmiFile* g = rd(out);
  ENSURE(g != NULL);
  const cmiEntry* c = cmi_find(g, "C");
  ENSURE(c->nlines == 4);
  ENSURE_STR(c->lines[1], "  ");
  ENSURE_STR(c->lines[2], "\"q\" w");
  ENSURE_STR(cmi_find(g, "Q")->raw, "x ");
  free(out);
  cmi_free(g);
  cmi_free(f);
}

static char* edit(const char* text, const char* key, const char* value) {
  cmiFile* f = rd(text);
  if (!f) return NULL;
  char* out = NULL;
  size_t n;
  if (cmi_editSet(f, key, value, &out, &n) != 0) out = NULL;
  cmi_free(f);
  return out;
}

static void edit_in_place(void) {
  const char* src = "#INFOFILE1.1 - Do not remove this line!\r\n# keep   me\r\n"
                    "Body.mass =\t1500   # kg\r\nSuspF.Spring:\r\n\t0 0\r\n\t0.1 2200\r\nEmpty =\r\nLast = 1";
  char* out = edit(src, "Body.mass", "1600");
  /* the separator (TAB) stays, the value text and its tail are replaced, CRLF stays */
  ENSURE_STR(out, "#INFOFILE1.1 - Do not remove this line!\r\n# keep   me\r\n"
                  "Body.mass =\t1600\r\nSuspF.Spring:\r\n\t0 0\r\n\t0.1 2200\r\nEmpty =\r\nLast = 1");
  free(out);
  out = edit(src, "SuspF.Spring", "30000");
  ENSURE_STR(out, "#INFOFILE1.1 - Do not remove this line!\r\n# keep   me\r\n"
                  "Body.mass =\t1500   # kg\r\nSuspF.Spring = 30000\r\nEmpty =\r\nLast = 1");
  free(out);
  out = edit(src, "Empty", "now set");
  ENSURE(out && strstr(out, "\r\nEmpty = now set\r\nLast = 1"));
  free(out);
  /* a new key is appended, after a line end added to the unterminated last line */
  out = edit(src, "New.Key", " padded");
  ENSURE(out && strstr(out, "\r\nLast = 1\r\nNew.Key = \" padded\"\r\n"));
  free(out);
  out = edit("A = 1\n", "A", "");
  ENSURE_STR(out, "A =\n");
  free(out);
}

const cmtTest test_infofile_write[] = {
    {"write.canonical", canonical},
    {"write.edit_in_place", edit_in_place},
    {NULL, NULL},
};
