/* params.c - declared parameters from infofiles */
#include "params.h"

#include <math.h>
#include <stdio.h>

int cmi_paramCount(const cmParam* p, int np) {
  int n = 0;
  for (int i = 0; i < np; i++) n += p[i].n > 0 ? p[i].n : 1;
  return n;
}

int cmi_readParams(cmiFile* f, const char* prefix, const cmParam* p, int np, double* prm,
                   cmiDiag* dg) {
  int bad = 0, k = 0;
  for (int i = 0; i < np; i++) {
    int n = p[i].n > 0 ? p[i].n : 1;
    char key[200];
    snprintf(key, sizeof key, "%s%s", prefix ? prefix : "", p[i].key);
    double def[64], v[64];
    if (n > 64) { cmi_error(dg, f->path, 0, key, "more than 64 values declared"); return -1; }
    for (int j = 0; j < n; j++) def[j] = p[i].def;
    int rc = cmi_getVec(f, key, n, def, v, dg);
    if (rc < 0) bad = 1;
    else if (rc == 0 && isnan(p[i].def)) {
      cmi_error(dg, f->path, 0, key, "missing required key");
      bad = 1;
    } else if (rc > 0) {
      const cmiEntry* e = cmi_find(f, key);
      for (int j = 0; j < n; j++)
        if (!(v[j] >= p[i].min && v[j] <= p[i].max)) {
          cmi_entryError(f, e, dg, "%g%s%s is outside the allowed range %g..%g", v[j],
                         p[i].unit[0] ? " " : "", p[i].unit, p[i].min, p[i].max);
          bad = 1;
          break;
        }
    }
    for (int j = 0; j < n; j++) prm[k + j] = v[j] * p[i].fac2si;
    k += n;
  }
  return bad ? -1 : 0;
}
