/* test.h - the plain-C test harness of cmsim.
 *
 * A test is a void function; a suite is a NULL-terminated table of {name, fn}.
 * ENSURE stops the test at the first failed check and reports file:line.
 * Each test_<module>.c exports one suite, listed in runner.c. */
#ifndef CMSIM_TEST_H
#define CMSIM_TEST_H

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct cmtTest {
  const char* name;
  void (*fn)(void);
} cmtTest;

/* record a failure; the runner counts a test as failed if any check failed */
void cmt_fail(const char* file, int line, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

/* path of the built-in data/ folder and of a scratch folder private to this run */
const char* cmt_datadir(void);
const char* cmt_tmpdir(void);

#define ENSURE(c)                                                   \
  do {                                                              \
    if (!(c)) { cmt_fail(__FILE__, __LINE__, "ENSURE(%s)", #c); return; } \
  } while (0)

#define ENSURE_NEAR(a, b, tol)                                      \
  do {                                                              \
    double a_ = (double)(a), b_ = (double)(b), t_ = (double)(tol);  \
    if (!(fabs(a_ - b_) <= t_)) {                                   \
      cmt_fail(__FILE__, __LINE__, "ENSURE_NEAR(%s, %s, %s): %.17g vs %.17g (diff %.3g)", \
               #a, #b, #tol, a_, b_, a_ - b_);                      \
      return;                                                       \
    }                                                               \
  } while (0)

#define ENSURE_STR(a, b)                                            \
  do {                                                              \
    const char *a_ = (a), *b_ = (b);                                \
    if (!a_ || !b_ || strcmp(a_, b_) != 0) {                        \
      cmt_fail(__FILE__, __LINE__, "ENSURE_STR(%s, %s): \"%s\" vs \"%s\"", \
               #a, #b, a_ ? a_ : "(null)", b_ ? b_ : "(null)");     \
      return;                                                       \
    }                                                               \
  } while (0)

#endif
