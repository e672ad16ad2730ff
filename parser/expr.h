/* expr.h - the expression language of the mini-maneuver commands and EndCondition
 * (man cmsim-testrun.5 "EXPRESSIONS"): text -> a cmExpr program (core/util/expr_eval.h).
 *
 * Numbers, quantity names (Car.v, DM.ManTime), + - * / % ^, < <= > >= == !=, && || !,
 * c ? a : b, parentheses, abs sqrt sin cos tan atan atan2 exp log min max floor ceil sign
 * deg rad (radians <-> degrees) and pi. Precedence, loosest first: ?: (right), ||, &&,
 * == !=, < <= > >=, + -, * / %, unary - + !, ^ (right; -2^2 is -4). Compiling may look
 * names up; evaluating is cm_exprEval. */
#ifndef CMSIM_EXPR_H
#define CMSIM_EXPR_H

#include <stddef.h>

#include "dict.h"
#include "util/expr_eval.h"

/* name[0..len) -> a dictionary index, or < 0 if there is no such quantity */
typedef int (*cmiExprLookup)(void* user, const char* name, size_t len);

/* compile text[0..len) into *out: 0, or -1 with "position N: message" in err (N 1-based, in
 * the text). With look NULL the names stay unbound (bind them later with cm_exprBind); with
 * a lookup an unknown name is the error "position N: unknown quantity 'X'". */
int cmi_exprCompileN(const char* text, size_t len, cmiExprLookup look, void* user, cmExpr* out,
                     char* err, size_t nerr);
int cmi_exprCompile(const char* text, cmiExprLookup look, void* user, cmExpr* out, char* err,
                    size_t nerr);

/* the same with the names looked up in dict (NULL: unbound) */
int cmi_exprCompileDict(const char* text, const cmDict* dict, cmExpr* out, char* err,
                        size_t nerr);

#endif
