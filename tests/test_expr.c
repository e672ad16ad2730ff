/* test_expr.c - the expression compiler (parser/expr.h) and evaluator (util/expr_eval.h) */
#include "dict.h"
#include "expr.h"
#include "test.h"

/* the value of a constant expression; NAN after a compile error */
static double ev(const char* s) {
  cmExpr e;
  char err[200];
  if (cmi_exprCompile(s, NULL, NULL, &e, err, sizeof err) < 0) return NAN;
  return cm_exprEval(&e, NULL);
}

/* the compile error of s ("" if it compiles) */
static const char* errOf(const char* s) {
  static char err[200];
  cmExpr e;
  err[0] = '\0';
  if (cmi_exprCompile(s, NULL, NULL, &e, err, sizeof err) == 0) err[0] = '\0';
  return err;
}

static void t_arith(void) {
  ENSURE(ev("1+2*3^2") == 19.0);
  ENSURE(ev("1+2*3^2 == 19") == 1.0);
  ENSURE(ev("-2^2") == -4.0);
  ENSURE(ev("(-2)^2") == 4.0);
  ENSURE(ev("2^3^2") == 512.0);
  ENSURE(ev("2^-1") == 0.5);
  ENSURE(ev("10-4-3") == 3.0);
  ENSURE(ev("24/4/2") == 3.0);
  ENSURE(ev("7 % 3") == 1.0);
  ENSURE(ev("--3") == 3.0);
  ENSURE(ev("+3") == 3.0);
  ENSURE_NEAR(ev("80/3.6"), 22.222222222222222, 1e-12);
  ENSURE(ev("1.5e2 + .5") == 150.5);
  ENSURE(ev("2e-1*10") == 2.0);
  ENSURE(ev("(1+2)*(3+4)") == 21.0);
}

static void t_ternary(void) {
  ENSURE(ev("1 ? 2 : 3") == 2.0);
  ENSURE(ev("0 ? 2 : 3") == 3.0);
  ENSURE(ev("0 ? 1 : 0 ? 2 : 3") == 3.0);
  ENSURE(ev("1 ? 0 ? 4 : 5 : 6") == 5.0);
  ENSURE(ev("2 > 1 ? 10 : 20") == 10.0);
  ENSURE(ev("(0 ? 1 : 2) + 1") == 3.0);
}

static void t_logic(void) {
  ENSURE(ev("1 < 2") == 1.0 && ev("2 < 2") == 0.0 && ev("2 <= 2") == 1.0);
  ENSURE(ev("3 > 2") == 1.0 && ev("2 >= 3") == 0.0);
  ENSURE(ev("2 == 2") == 1.0 && ev("2 != 2") == 0.0);
  ENSURE(ev("1 && 0") == 0.0 && ev("1 || 0") == 1.0 && ev("2 && 3") == 1.0);
  ENSURE(ev("!0") == 1.0 && ev("!5") == 0.0 && ev("!!5") == 1.0);
  ENSURE(ev("0 || 1 && 0") == 0.0);         /* && binds tighter */
  ENSURE(ev("1 + 1 == 2 && 3 > 2") == 1.0);
  ENSURE(ev("1 < 2 == 1") == 1.0);
}

static void t_functions(void) {
  ENSURE(ev("abs(-3)") == 3.0 && ev("sqrt(16)") == 4.0);
  ENSURE_NEAR(ev("sin(pi/2)"), 1.0, 1e-15);
  ENSURE_NEAR(ev("cos(pi)"), -1.0, 1e-15);
  ENSURE_NEAR(ev("tan(pi/4)"), 1.0, 1e-15);
  ENSURE_NEAR(ev("atan(1)*4"), 3.14159265358979, 1e-13);
  ENSURE_NEAR(ev("atan2(1, -1)"), 2.35619449019234, 1e-13);
  ENSURE_NEAR(ev("exp(log(5))"), 5.0, 1e-14);
  ENSURE(ev("min(3, -1)") == -1.0 && ev("max(3, -1)") == 3.0);
  ENSURE(ev("floor(-1.5)") == -2.0 && ev("ceil(1.2)") == 2.0);
  ENSURE(ev("sign(-7)") == -1.0 && ev("sign(0)") == 0.0 && ev("sign(2)") == 1.0);
  ENSURE_NEAR(ev("deg(pi/2)"), 90.0, 1e-12);
  ENSURE_NEAR(ev("rad(180)"), 3.14159265358979323846, 1e-15);
  ENSURE_NEAR(ev("deg(rad(37.5))"), 37.5, 1e-12);
  ENSURE(ev("max(min(1,2), abs(-5)) * 2") == 10.0);
}

static void t_quantities(void) {
  cmDict* d = cm_dictNew();
  double v = 10.0, s = 70.0;
  int n = 3;
  ENSURE(d && cm_dictAdd(d, "Car.v", "m/s", CM_QDOUBLE, &v) >= 0);
  ENSURE(cm_dictAdd(d, "Car.Road.sRoad", "m", CM_QDOUBLE, &s) >= 0);
  ENSURE(cm_dictAdd(d, "Test.n", "", CM_QINT, &n) >= 0);
  cmExpr e;
  char err[200];
  ENSURE(cmi_exprCompileDict("Car.v >=80/3.6", d, &e, err, sizeof err) == 0);
  ENSURE(e.nq == 1 && e.qidx[0] == 0);
  ENSURE(cm_exprEval(&e, d) == 0.0);
  v = 80.0 / 3.6;
  ENSURE(cm_exprEval(&e, d) == 1.0);
  ENSURE(cmi_exprCompileDict("(Car.Road.sRoad>=75) ? Car.v*Test.n : -Car.v", d, &e, err,
                             sizeof err) == 0);
  v = 2.0;
  ENSURE(cm_exprEval(&e, d) == -2.0);
  s = 75.0;
  ENSURE(cm_exprEval(&e, d) == 6.0);
  /* a name used twice takes one slot */
  ENSURE(cmi_exprCompileDict("Car.v*Car.v", d, &e, err, sizeof err) == 0 && e.nq == 1);
  ENSURE(cm_exprEval(&e, d) == 4.0);
  ENSURE(cmi_exprCompileDict("1 + Car.w", d, &e, err, sizeof err) == -1);
  ENSURE_STR(err, "position 5: unknown quantity 'Car.w'");
  /* compiled without a dictionary, bound later */
  ENSURE(cmi_exprCompile("Test.n + 1", NULL, NULL, &e, err, sizeof err) == 0);
  ENSURE(e.qidx[0] == -1 && isnan(cm_exprEval(&e, d)));
  ENSURE(cm_exprBind(&e, d, NULL, err, sizeof err) == 0 && cm_exprEval(&e, d) == 4.0);
  ENSURE(cmi_exprCompile("Nope.x", NULL, NULL, &e, err, sizeof err) == 0);
  int bad = -1;
  ENSURE(cm_exprBind(&e, d, &bad, err, sizeof err) == -1 && bad == 0 && e.qpos[0] == 1);
  ENSURE_STR(err, "unknown quantity 'Nope.x'");
  cm_dictFree(d);
}

static void t_errors(void) {
  ENSURE_STR(errOf(""), "position 1: empty expression");
  ENSURE_STR(errOf("1 +"), "position 4: expected a number, a name or '(', got the end of the "
                           "expression");
  ENSURE_STR(errOf("(1 + 2"), "position 7: expected ')', got the end of the expression");
  ENSURE_STR(errOf("1 + 2)"), "position 6: expected an operator or the end, got ')'");
  ENSURE_STR(errOf("2 * * 3"), "position 5: expected a number, a name or '(', got '*'");
  ENSURE_STR(errOf("1 ? 2"), "position 6: expected ':', got the end of the expression");
  ENSURE_STR(errOf("1 @ 2"), "position 3: unexpected character '@'");
  ENSURE_STR(errOf("foo(1)"), "position 1: unknown function 'foo'");
  ENSURE_STR(errOf("1 + min(1)"), "position 5: 'min' takes 2 arguments, got 1");
  ENSURE_STR(errOf("sqrt(1, 2)"), "position 1: 'sqrt' takes 1 argument, got 2");
  ENSURE_STR(errOf("max(1 2)"), "position 7: expected ',' or ')', got '2'");
  ENSURE_STR(errOf("Car.v 3"), "position 7: expected an operator or the end, got '3'");
  ENSURE(errOf("((((((((((((((((((((((((((((((((((((((((1))))))))))))))))))))))))))))))))))))))))")[0]);
  /* deep stacks are refused at compile time, not overflowed at run time */
  char deep[400] = "";
  for (int i = 0; i < 40; i++) strcat(deep, "1+(");
  strcat(deep, "1");
  for (int i = 0; i < 40; i++) strcat(deep, ")");
  ENSURE(strstr(errOf(deep), "nested too deeply"));
  ENSURE(ev("1+(1+(1+(1+1)))") == 5.0);
}

const cmtTest test_expr[] = {
    {"expr arithmetic", t_arith},
    {"expr ternary", t_ternary},
    {"expr logic", t_logic},
    {"expr functions", t_functions},
    {"expr quantities", t_quantities},
    {"expr errors", t_errors},
    {NULL, NULL},
};
