/* expr_eval.c - binding and evaluation of a compiled expression (a small stack machine) */
#include "util/expr_eval.h"

#include <math.h>
#include <stdio.h>

int cm_exprBind(cmExpr* e, const cmDict* dict, int* bad, char* err, size_t nerr) {
  for (int i = 0; i < e->nq; i++) {
    e->qidx[i] = cm_dictFind(dict, e->qname[i]);
    if (e->qidx[i] < 0) {
      e->qidx[i] = -1;
      if (bad) *bad = i;
      snprintf(err, nerr, "unknown quantity '%s'", e->qname[i]);
      return -1;
    }
  }
  return 0;
}

static double sgn(double x) { return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : x; }

double cm_exprEval(const cmExpr* e, const cmDict* dict) {
  double st[CM_EXPR_MAXSTACK];
  int sp = 0;
  for (int pc = 0; pc < e->ncode; pc++) {
    const cmExprIns* in = &e->code[pc];
    double* a = sp >= 2 ? &st[sp - 2] : NULL;   /* binary: a[0] op a[1] */
    double* x = sp >= 1 ? &st[sp - 1] : NULL;   /* unary */
    switch ((cmtExprOp)in->op) {
    case CM_EX_CONST:
      if (sp == CM_EXPR_MAXSTACK) return NAN;
      st[sp++] = e->k[in->arg];
      continue;
    case CM_EX_QUANT:
      if (sp == CM_EXPR_MAXSTACK) return NAN;
      st[sp++] = e->qidx[in->arg] >= 0 ? cm_qGet(dict, e->qidx[in->arg]) : NAN;
      continue;
    default:
      break;
    }
    if (!x) return NAN;       /* the compiler never emits this */
    switch ((cmtExprOp)in->op) {
    case CM_EX_NEG: *x = -*x; continue;
    case CM_EX_NOT: *x = *x == 0.0; continue;
    case CM_EX_ABS: *x = fabs(*x); continue;
    case CM_EX_SQRT: *x = sqrt(*x); continue;
    case CM_EX_SIN: *x = sin(*x); continue;
    case CM_EX_COS: *x = cos(*x); continue;
    case CM_EX_TAN: *x = tan(*x); continue;
    case CM_EX_ATAN: *x = atan(*x); continue;
    case CM_EX_EXP: *x = exp(*x); continue;
    case CM_EX_LOG: *x = log(*x); continue;
    case CM_EX_FLOOR: *x = floor(*x); continue;
    case CM_EX_CEIL: *x = ceil(*x); continue;
    case CM_EX_SIGN: *x = sgn(*x); continue;
    case CM_EX_DEG: *x = *x * (180.0 / 3.14159265358979323846); continue;
    case CM_EX_RAD: *x = *x * (3.14159265358979323846 / 180.0); continue;
    default: break;
    }
    if (!a) return NAN;
    double l = a[0], r = a[1], v;
    if (in->op == CM_EX_SEL) {
      if (sp < 3) return NAN;
      st[sp - 3] = st[sp - 3] != 0.0 ? l : r;
      sp -= 2;
      continue;
    }
    switch ((cmtExprOp)in->op) {
    case CM_EX_ADD: v = l + r; break;
    case CM_EX_SUB: v = l - r; break;
    case CM_EX_MUL: v = l * r; break;
    case CM_EX_DIV: v = l / r; break;
    case CM_EX_MOD: v = fmod(l, r); break;
    case CM_EX_POW: v = pow(l, r); break;
    case CM_EX_LT: v = l < r; break;
    case CM_EX_LE: v = l <= r; break;
    case CM_EX_GT: v = l > r; break;
    case CM_EX_GE: v = l >= r; break;
    case CM_EX_EQ: v = l == r; break;
    case CM_EX_NE: v = l != r; break;
    case CM_EX_AND: v = l != 0.0 && r != 0.0; break;
    case CM_EX_OR: v = l != 0.0 || r != 0.0; break;
    case CM_EX_ATAN2: v = atan2(l, r); break;
    case CM_EX_MIN: v = l < r ? l : r; break;
    case CM_EX_MAX: v = l > r ? l : r; break;
    default: return NAN;
    }
    a[0] = v;
    sp--;
  }
  return sp == 1 ? st[0] : NAN;
}
