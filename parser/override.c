/* override.c - command-line overrides of keys and named values */
#include "override.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strutil.h"

void cmi_ovrInit(cmiOverrides* ov) { memset(ov, 0, sizeof *ov); }

void cmi_ovrFree(cmiOverrides* ov) {
  for (int i = 0; i < ov->n; i++) {
    free(ov->o[i].key);
    free(ov->o[i].name);
    free(ov->o[i].value);
  }
  memset(ov, 0, sizeof *ov);
}

static int validClass(const char* c, size_t n) {
  static const char* const fixed[] = {"Vehicle", "Trailer", "Road", "TestRun"};
  for (size_t i = 0; i < sizeof fixed / sizeof fixed[0]; i++)
    if (strlen(fixed[i]) == n && memcmp(fixed[i], c, n) == 0) return 1;
  return n == 6 && memcmp(c, "Tire.", 5) == 0 && c[5] >= '0' && c[5] <= '7';
}

int cmi_ovrAdd(cmiOverrides* ov, const char* arg, char* err, size_t nerr) {
  if (ov->n >= CMI_MAXOVR) { snprintf(err, nerr, "too many -D options (max %d)", CMI_MAXOVR); return -1; }
  const char* eq = strchr(arg, '=');
  if (!eq) { snprintf(err, nerr, "-D %s: expected [CLASS:]KEY=VALUE or $Name=VALUE", arg); return -1; }
  if (strchr(eq + 1, '\n')) { snprintf(err, nerr, "-D %s: the value contains a line break", arg); return -1; }
  cmiOverride* o = &ov->o[ov->n];
  memset(o, 0, sizeof *o);
  if (arg[0] == '$') {
    size_t n = (size_t)(eq - arg - 1);
    if (n == 0) { snprintf(err, nerr, "-D %s: empty name", arg); return -1; }
    for (size_t i = 1; i <= n; i++) {
      char c = arg[i];
      int ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' ||
               (i > 1 && c >= '0' && c <= '9');
      if (!ok) { snprintf(err, nerr, "-D %s: invalid character in name", arg); return -1; }
    }
    o->name = cmu_strndup(arg + 1, n);
    o->value = cmu_strndup(eq + 1, strlen(eq + 1));
    ov->nname[ov->nnamed] = o->name;
    ov->nvalue[ov->nnamed] = o->value;
    ov->nnamed++;
    ov->names.n = ov->nnamed;
    ov->names.name = ov->nname;
    ov->names.value = ov->nvalue;
  } else {
    const char* k = arg;
    const char* colon = memchr(arg, ':', (size_t)(eq - arg));
    if (colon) {
      size_t cn = (size_t)(colon - arg);
      if (!validClass(arg, cn) || cn >= sizeof o->cls) {
        snprintf(err, nerr, "-D %s: unknown class '%.*s' (Vehicle, Trailer, Road, Tire.0..Tire.7)",
                 arg, (int)cn, arg);
        return -1;
      }
      memcpy(o->cls, arg, cn);
      o->cls[cn] = '\0';
      if (strcmp(o->cls, "TestRun") == 0) o->cls[0] = '\0';
      k = colon + 1;
    }
    size_t kn = (size_t)(eq - k);
    if (kn == 0) { snprintf(err, nerr, "-D %s: empty key", arg); return -1; }
    for (size_t i = 0; i < kn; i++)
      if (!cmu_isKeyChar((unsigned char)k[i])) {
        snprintf(err, nerr, "-D %s: invalid character '%c' in key", arg, k[i]);
        return -1;
      }
    o->key = cmu_strndup(k, kn);
    o->value = cmu_strndup(eq + 1, strlen(eq + 1));
  }
  if ((!o->key && !o->name) || !o->value) { snprintf(err, nerr, "out of memory"); return -1; }
  ov->n++;
  return 0;
}

int cmi_ovrApply(const cmiOverrides* ov, const char* cls, cmiFile* f, cmiDiag* dg) {
  for (int i = 0; i < ov->n; i++) {
    const cmiOverride* o = &ov->o[i];
    if (!o->key || strcmp(o->cls, cls) != 0) continue;
    if (cmi_set(f, o->key, o->value) < 0) return -1;
  }
  return cmi_setNames(f, &ov->names, dg);
}
