/* cli_sweep.c - cmsim sweep [OPTIONS] TESTRUN: the TestRun once per combination of -D values,
 * each variant a "cmsim run" in its own process (the binary itself, at most -j at a time),
 * and a table <outdir>/<name>.sweep.csv of what each variant gave */
#include "cli_sweep.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_plot.h"
#include "cli_util.h"
#include "metric.h"
#include "result_read.h"
#include "testseries.h"

#define SW_MAXPAR 64            /* -D options of one sweep */
#define SW_MAXPASS 256          /* option words handed to every run */
#define SW_MAXVAR 1000000L      /* variants of one sweep */
#define SW_MAXMET 32            /* --metric options */

static const char usage[] =
    "usage: cmsim sweep [OPTIONS] TESTRUN   run TESTRUN once per combination of -D values\n"
    "  -D [CLASS:]KEY=V1,V2,...   values of a key (or '$Name=...'); \\, is a literal comma,\n"
    "                             \\: a literal colon, \\\\ a backslash\n"
    "  -D [CLASS:]KEY=FROM:TO:N   N evenly spaced values from FROM to TO\n"
    "  --zip             pair the lists (all of the same length, or one value) instead of\n"
    "                    their cartesian product\n"
    "  -o DIR            output folder (default .)   --name NAME  (default: TESTRUN's name)\n"
    "                    variant I is <DIR>/<NAME>_<I>, the table <DIR>/<NAME>.sweep.csv\n"
    "  -j N              run N variants at a time (default 1)\n"
    "  --dry-run         print the run command of each variant, run nothing\n"
    "  --list            print the number of variants\n"
    "  --index I         run only variant I (a job array task); its row goes to\n"
    "                    <DIR>/<NAME>_<I>.sweep.csv\n"
    "  --collect         build <DIR>/<NAME>.sweep.csv from the rows of --index runs and the\n"
    "                    .status files of --emit runs (give the same -D and --metric), or\n"
    "  --collect DIR [--name NAME]  the same with the options the sweep left in\n"
    "                    DIR/NAME.sweep.args\n"
    "  --emit make       write <DIR>/<NAME>.mk: one target per run (make -f FILE -j N), the\n"
    "                    table last\n"
    "  --emit slurm      write <DIR>/<NAME>.jobs (one cmsim run a line) and <DIR>/<NAME>.sbatch\n"
    "                    (a job array, one task per run: sbatch FILE), and the collect command\n"
    "                    <DIR>/<NAME>.collect.sh\n"
    "  --plot FILE       the quantities of the metrics over time, every run overlaid, as SVG\n"
    "                    (.html: a page); with the runs themselves, not with --emit/--collect\n"
    "  --metric EXPR     a column of the table: AGG(E), AGG(E, FROM, TO) or at(E, T) with AGG\n"
    "                    max min mean rms integral final initial, E an expression of the\n"
    "                    result's quantities, e.g. 'max(abs(Car.ay))', 'final(Car.Distance)'\n"
    "                    (read from the result of the first -f; an empty field if it cannot\n"
    "                    be had, the exit status then 2)\n"
    "  -p DIR -f FMT -q PATTERN --dt S --dtout S --tend S --start FILE --quiet --float\n"
    "                    passed to every run (see cmsim run)\n"
    "exit status: 0 all variants completed, 1 some ended with a simulation error,\n"
    "2 bad usage, input errors or runs that did not finish\n";

typedef struct swParam {
  char* key;                    /* "[CLASS:]KEY" or "$Name" as given */
  char** val;
  long nval;
} swParam;

typedef struct swOpts {
  swParam par[SW_MAXPAR];
  int npar;
  const char* pass[SW_MAXPASS]; /* run options with their values, in the given order */
  int npass;
  const char* outdir;
  const char* name;
  const char* testrun;
  const char* ext;              /* of the first -f: the result path in the table */
  int jobs, zip, dry, list, collect;
  long index;                   /* --index I, or -1 */
  long count;                   /* variants */
  int width;                    /* digits of the index in the names */
  cmiMetric met[SW_MAXMET];
  int nmet;
  const char* emit;             /* --emit make|slurm, or NULL */
  const char* plot;             /* --plot FILE, or NULL */
  cmiTestSeries* ts;            /* TESTRUN is a TestSeries file: its runs are the variants */
  char tsProject[CMI_PATHMAX];  /* the project folder of the .ts (for -p) */
  int argc;                     /* the sweep's own words, for the collect command */
  char** argv;
} swOpts;

/* ------------------------------------------------------------ the value lists */

static int addVal(swParam* p, const char* s, size_t n) {
  char** v = realloc(p->val, (size_t)(p->nval + 1) * sizeof *v);
  if (!v) return -1;
  p->val = v;
  v[p->nval] = malloc(n + 1);
  if (!v[p->nval]) return -1;
  memcpy(v[p->nval], s, n);
  v[p->nval][n] = '\0';
  p->nval++;
  return 0;
}

/* FROM:TO:N with the two colons at c1 and c2 of s */
static int parseRange(const char* spec, const char* s, size_t c1, size_t c2, swParam* p) {
  char part[3][64];
  size_t beg[3] = {0, c1 + 1, c2 + 1}, end[3] = {c1, c2, strlen(s)};
  for (int k = 0; k < 3; k++) {
    size_t n = end[k] - beg[k];
    if (n == 0 || n >= sizeof part[k]) goto bad;
    memcpy(part[k], s + beg[k], n);
    part[k][n] = '\0';
  }
  char* e;
  errno = 0;
  double a = strtod(part[0], &e);
  if (errno || *e || !isfinite(a)) goto bad;
  double b = strtod(part[1], &e);
  if (errno || *e || !isfinite(b)) goto bad;
  long n = strtol(part[2], &e, 10);
  if (errno || *e || n < 1 || n > SW_MAXVAR) goto bad;
  for (long i = 0; i < n; i++) {
    /* the last value is TO itself, not FROM + (TO - FROM) with its rounding */
    double v = n == 1 ? a : i == n - 1 ? b : a + (b - a) * (double)i / (double)(n - 1);
    if (v == 0) v = 0;          /* no "-0" */
    char txt[40];
    int m = snprintf(txt, sizeof txt, "%.12g", v);
    if (addVal(p, txt, (size_t)m) < 0) return -1;
  }
  return 0;
bad:
  cli_error("sweep: -D %s: bad range (expected FROM:TO:N with numbers FROM, TO and a count "
            "N >= 1; write \\: for a literal colon)", spec);
  return -2;
}

/* the values after '=': a range or a comma list with backslash escapes;
 * 0, -1 out of memory, -2 bad syntax (message printed) */
static int parseValues(const char* spec, const char* s, swParam* p) {
  size_t n = strlen(s), ncolon = 0, ncomma = 0, colon[2] = {0, 0};
  for (size_t i = 0; i < n; i++) {
    if (s[i] == '\\' && i + 1 < n) { i++; continue; }
    if (s[i] == ',') ncomma++;
    if (s[i] == ':') { if (ncolon < 2) colon[ncolon] = i; ncolon++; }
  }
  if (ncolon == 2 && ncomma == 0) return parseRange(spec, s, colon[0], colon[1], p);
  char* buf = malloc(n + 1);
  if (!buf) return -1;
  size_t m = 0;
  for (size_t i = 0; i <= n; i++) {
    if (i == n || s[i] == ',') {
      if (m == 0) {
        cli_error("sweep: -D %s: empty value at item %ld (write V1,V2,... or FROM:TO:N)", spec,
                  p->nval + 1);
        free(buf);
        return -2;
      }
      if (addVal(p, buf, m) < 0) { free(buf); return -1; }
      m = 0;
    } else if (s[i] == '\\' && i + 1 < n && strchr(",:\\", s[i + 1])) {
      buf[m++] = s[++i];
    } else {
      buf[m++] = s[i];
    }
  }
  free(buf);
  return 0;
}

/* "KEY=VALUE" of parameter k with value v, malloc'ed */
static char* assignment(const swParam* p, long v) {
  size_t n = strlen(p->key) + strlen(p->val[v]) + 2;
  char* s = malloc(n);
  if (s) snprintf(s, n, "%s=%s", p->key, p->val[v]);
  return s;
}

/* one -D: split, then let the run's own -D parser judge every value */
static int addParam(swOpts* o, const char* spec, cmiOverrides* scratch) {
  const char* eq = strchr(spec, '=');
  if (!eq || eq == spec) {
    cli_error("sweep: -D %s: expected [CLASS:]KEY=V1,V2,... or [CLASS:]KEY=FROM:TO:N", spec);
    return -2;
  }
  if (o->npar >= SW_MAXPAR) {
    cli_error("sweep: too many -D options (max %d)", SW_MAXPAR);
    return -2;
  }
  size_t kn = (size_t)(eq - spec);
  for (int k = 0; k < o->npar; k++)
    if (strlen(o->par[k].key) == kn && memcmp(o->par[k].key, spec, kn) == 0) {
      cli_error("sweep: -D %s: %s is given twice (list all its values in one -D)", spec,
                o->par[k].key);
      return -2;
    }
  swParam* p = &o->par[o->npar++];
  p->key = malloc(kn + 1);
  if (!p->key) return -1;
  memcpy(p->key, spec, kn);
  p->key[kn] = '\0';
  int rc = parseValues(spec, eq + 1, p);
  if (rc < 0) return rc;
  for (long v = 0; v < p->nval; v++) {
    char* a = assignment(p, v);
    char err[600];
    if (!a) return -1;
    cmi_ovrInit(scratch);
    rc = cmi_ovrAdd(scratch, a, err, sizeof err);
    cmi_ovrFree(scratch);
    free(a);
    if (rc < 0) { cli_error("sweep: %s", err); return -2; }
  }
  return 0;
}

static void freeOpts(swOpts* o) {
  for (int k = 0; k < o->npar; k++) {
    for (long v = 0; v < o->par[k].nval; v++) free(o->par[k].val[v]);
    free(o->par[k].val);
    free(o->par[k].key);
  }
}

/* the number of variants; -1 with a message if the lists do not fit together */
static long countVariants(const swOpts* o) {
  if (o->ts) return o->ts->nrun;
  long count = 1;
  for (int k = 0; k < o->npar; k++) {
    long n = o->par[k].nval;
    if (o->zip) {
      if (n == 1) continue;     /* one value is the same for every pair */
      if (count != 1 && count != n) {
        cli_error("sweep: --zip: -D %s has %ld values, an earlier list %ld (the lists must be "
                  "of the same length, or have one value)", o->par[k].key, n, count);
        return -1;
      }
      count = n;
    } else {
      if (count > SW_MAXVAR / n) {
        cli_error("sweep: more than %ld variants", SW_MAXVAR);
        return -1;
      }
      count *= n;
    }
  }
  return count;
}

/* value index of parameter k in variant i: the first -D varies slowest */
static long valueIndex(const swOpts* o, int k, long i) {
  if (o->zip) return o->par[k].nval == 1 ? 0 : i;
  for (int j = o->npar - 1; j > k; j--) i /= o->par[j].nval;
  return i % o->par[k].nval;
}

/* ------------------------------------------------------------------- options */

static int positive(const char* opt, const char* v) {
  char* e;
  errno = 0;
  double x = strtod(v, &e);
  if (errno || e == v || *e || !isfinite(x) || x <= 0) {
    cli_error("sweep: %s: '%s' is not a positive number", opt, v);
    return -1;
  }
  return 0;
}

static int count_(const char* opt, const char* v, long lo, long hi, long* out) {
  char* e;
  errno = 0;
  long x = strtol(v, &e, 10);
  if (errno || e == v || *e || x < lo || x > hi) {
    cli_error("sweep: %s %s: expected a whole number %ld..%ld", opt, v, lo, hi);
    return -1;
  }
  *out = x;
  return 0;
}

static int isOpt(const char* a, const char* const* list) {
  for (; *list; list++)
    if (strcmp(a, *list) == 0) return 1;
  return 0;
}

/* 0, 1 help printed, -1 usage error (message printed), -3 out of memory */
static int parseArgs(int argc, char** argv, swOpts* o, cmiOverrides* scratch) {
  static const char* const passv[] = {"-p", "-f", "-q", "--dt", "--dtout", "--tend", "--start",
                                      NULL};
  static const char* const passf[] = {"--quiet", "--float", NULL};
  for (int i = 0; i < argc; i++) {
    const char* a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : NULL;
    int needv = isOpt(a, passv) || strcmp(a, "-D") == 0 || strcmp(a, "-o") == 0 ||
                strcmp(a, "--name") == 0 || strcmp(a, "-j") == 0 || strcmp(a, "--index") == 0 ||
                strcmp(a, "--metric") == 0 || strcmp(a, "--emit") == 0 || strcmp(a, "--plot") == 0;
    if (needv && !v) { cli_error("sweep: option %s needs a value", a); return -1; }
    if (needv) i++;
    long x;
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      fputs(usage, stdout);
      return 1;
    } else if (strcmp(a, "-D") == 0) {
      int rc = addParam(o, v, scratch);
      if (rc < 0) return rc == -1 ? -3 : -1;
    } else if (strcmp(a, "-o") == 0) {
      o->outdir = v;
    } else if (strcmp(a, "--name") == 0) {
      if (!v[0] || strchr(v, '/')) {
        cli_error("sweep: --name '%s': expected a file name", v);
        return -1;
      }
      o->name = v;
    } else if (strcmp(a, "-j") == 0) {
      if (count_(a, v, 1, 256, &x) < 0) return -1;
      o->jobs = (int)x;
    } else if (strcmp(a, "--index") == 0) {
      if (count_(a, v, 0, SW_MAXVAR - 1, &x) < 0) return -1;
      o->index = x;
    } else if (strcmp(a, "--metric") == 0) {
      char err[600];
      if (o->nmet >= SW_MAXMET) { cli_error("sweep: too many --metric (max %d)", SW_MAXMET); return -1; }
      if (cmi_metricCompile(v, &o->met[o->nmet], err, sizeof err) < 0) {
        cli_error("sweep: --metric: %s", err);
        return -1;
      }
      o->nmet++;
    } else if (strcmp(a, "--plot") == 0) {
      o->plot = v;
    } else if (strcmp(a, "--emit") == 0) {
      if (strcmp(v, "make") && strcmp(v, "slurm")) {
        cli_error("sweep: --emit %s: expected make or slurm", v);
        return -1;
      }
      o->emit = v;
    } else if (strcmp(a, "--zip") == 0) {
      o->zip = 1;
    } else if (strcmp(a, "--dry-run") == 0 || strcmp(a, "-n") == 0) {
      o->dry = 1;
    } else if (strcmp(a, "--list") == 0) {
      o->list = 1;
    } else if (strcmp(a, "--collect") == 0) {
      o->collect = 1;
    } else if (isOpt(a, passv) || isOpt(a, passf)) {
      /* checked here so that a typo is one message, not one per variant */
      if (strcmp(a, "-f") == 0) {
        if (strcmp(v, "erg") && strcmp(v, "csv") && strcmp(v, "csv.gz")) {
          cli_error("sweep: -f %s: unknown format (erg, csv, csv.gz)", v);
          return -1;
        }
        if (!o->ext) o->ext = v;
      }
      if (a[1] == '-' && a[2] == 'd' && positive(a, v) < 0) return -1;
      if (strcmp(a, "--tend") == 0 && positive(a, v) < 0) return -1;
      if (o->npass + 2 > SW_MAXPASS) { cli_error("sweep: too many options"); return -1; }
      o->pass[o->npass++] = a;
      if (needv) o->pass[o->npass++] = v;
    } else if (a[0] == '-' && a[1]) {
      cli_error("sweep: unknown option '%s' (see cmsim sweep --help)", a);
      return -1;
    } else if (o->testrun) {
      cli_error("sweep: expected one TESTRUN, got '%s' and '%s'", o->testrun, a);
      return -1;
    } else {
      o->testrun = a;
    }
  }
  if (!o->testrun) { cli_error("sweep: expected a TESTRUN (see cmsim sweep --help)"); return -1; }
  if (o->dry + o->list + o->collect + (o->emit != NULL) > 1) {
    cli_error("sweep: --dry-run, --list, --collect and --emit exclude each other");
    return -1;
  }
  if (o->plot && !o->nmet) {
    cli_error("sweep: --plot draws the quantities of the --metric expressions: give one");
    return -1;
  }
  if (o->plot && (o->emit || o->collect || o->dry || o->list)) {
    cli_error("sweep: --plot goes with the runs themselves (not --emit, --collect, --dry-run, --list)");
    return -1;
  }
  if (o->emit && o->index >= 0) {
    cli_error("sweep: --emit writes all variants: give it without --index");
    return -1;
  }
  if (o->collect && o->index >= 0) {
    cli_error("sweep: --collect gathers all variants: give it without --index");
    return -1;
  }
  return 0;
}

/* ------------------------------------------------------------------ variants */

static void variantName(const swOpts* o, long i, char* out, size_t n) {
  snprintf(out, n, "%s_%0*ld", o->name, o->width, i);
}

static void freeArgv(char** av) {
  if (!av) return;
  for (int i = 0; av[i]; i++) free(av[i]);
  free(av);
}

/* "cmsim run -o DIR --name NAME_I PASS... -D K=V... TESTRUN", every word malloc'ed */
static char** variantArgv(const swOpts* o, long i) {
  int n = 6 + o->npass + 2 * o->npar + 2 + (o->ts ? 2 * o->ts->run[i].nset : 0), m = 0;
  char** av = calloc((size_t)n, sizeof *av);
  if (!av) return NULL;
  char name[CMI_PATHMAX];
  variantName(o, i, name, sizeof name);
  const char* head[6] = {"cmsim", "run", "-o", o->outdir, "--name", name};
  int bad = 0;
  for (int k = 0; k < 6; k++) bad |= !(av[m++] = strdup(head[k]));
  for (int k = 0; k < o->npass; k++) bad |= !(av[m++] = strdup(o->pass[k]));
  for (int k = 0; k < o->npar; k++) {
    bad |= !(av[m++] = strdup("-D"));
    bad |= !(av[m++] = assignment(&o->par[k], valueIndex(o, k, i)));
  }
  if (o->ts) {
    const cmiTsRun* r = &o->ts->run[i];
    for (int k = 0; k < r->nset; k++) {
      bad |= !(av[m++] = strdup("-D"));
      bad |= !(av[m++] = strdup(r->set[k]));
    }
    bad |= !(av[m++] = strdup(r->testrun));
  } else {
    bad |= !(av[m++] = strdup(o->testrun));
  }
  if (bad) { freeArgv(av); return NULL; }
  return av;
}

/* a word the shell reads back as it is */
static void putWord(FILE* f, const char* s) {
  if (*s && strspn(s, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./:=,+-@%")
                == strlen(s)) {
    fputs(s, f);
    return;
  }
  fputc('\'', f);
  for (; *s; s++) {
    if (*s == '\'') fputs("'\\''", f);
    else fputc(*s, f);
  }
  fputc('\'', f);
}

static void putCsv(FILE* f, const char* s) {
  if (!strpbrk(s, ",\"\n\r")) { fputs(s, f); return; }
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"') fputc('"', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

/* st: the exit status of the run (128 + signal if killed), -1 not run */
static const char* statusWord(int st) {
  switch (st) {
  case -1: return "missing";
  case EXIT_OK: return "completed";
  case EXIT_SIMERR: return "aborted";
  case EXIT_INPUT: return "error";
  default: return st >= 128 ? "killed" : "error";
  }
}

/* the sweep's exit status for one run's */
static int sweepStatus(int st) { return st == EXIT_OK || st == EXIT_SIMERR ? st : EXIT_INPUT; }

static void putHeader(FILE* f, const swOpts* o) {
  fputs("index", f);
  if (o->ts) fputs(",step,testrun,variation,settings", f);
  for (int k = 0; k < o->npar; k++) { fputc(',', f); putCsv(f, o->par[k].key); }
  for (int k = 0; k < o->nmet; k++) { fputc(',', f); putCsv(f, o->met[k].text); }
  fputs(",result,status,exit\n", f);
}

static void resultPath(const swOpts* o, long i, char* path, size_t n) {
  char name[CMI_PATHMAX];
  variantName(o, i, name, sizeof name);
  snprintf(path, n, "%s/%s.%s", o->outdir, name, o->ext);
}

/* the metrics of variant i into mv[0..nmet) (NaN where one cannot be had: the message says
 * why); the result is only read if the run left one (st completed or aborted) */
static int evalMetrics(const swOpts* o, long i, int st, double* mv) {
  for (int k = 0; k < o->nmet; k++) mv[k] = NAN;
  if (o->nmet == 0 || (st != EXIT_OK && st != EXIT_SIMERR)) return 0;
  char path[2 * CMI_PATHMAX], err[1024];
  resultPath(o, i, path, sizeof path);
  cmrResult r;
  if (cmr_read(path, &r, err, sizeof err) < 0) {
    cli_error("sweep: variant %ld: metrics: %s", i, err);
    return -1;
  }
  int rc = 0;
  for (int k = 0; k < o->nmet; k++)
    if (cmi_metricEval(&o->met[k], &r, &mv[k], err, sizeof err) < 0) {
      mv[k] = NAN;
      cli_error("sweep: variant %ld: %s", i, err);
      rc = -1;
    }
  cmr_free(&r);
  return rc;
}

/* one table row; mv: the metrics (NaN is an empty field) */
static void putRow(FILE* f, const swOpts* o, long i, int st, const double* mv) {
  char path[2 * CMI_PATHMAX];
  resultPath(o, i, path, sizeof path);
  fprintf(f, "%ld", i);
  if (o->ts) {
    const cmiTsRun* r = &o->ts->run[i];
    fprintf(f, ",%s,", r->step);
    putCsv(f, r->testrun);
    fputc(',', f);
    putCsv(f, r->var);
    fputc(',', f);
    size_t len = 1;
    for (int k = 0; k < r->nset; k++) len += strlen(r->set[k]) + 1;
    char* all = calloc(len, 1);
    if (all)
      for (int k = 0; k < r->nset; k++) {
        if (k) strcat(all, " ");
        strcat(all, r->set[k]);
      }
    putCsv(f, all ? all : "");
    free(all);
  }
  for (int k = 0; k < o->npar; k++) {
    fputc(',', f);
    putCsv(f, o->par[k].val[valueIndex(o, k, i)]);
  }
  for (int k = 0; k < o->nmet; k++) {
    fputc(',', f);
    if (mv && !isnan(mv[k])) fprintf(f, "%.10g", mv[k]);
  }
  fputc(',', f);
  putCsv(f, path);
  fprintf(f, ",%s,", statusWord(st));
  if (st >= 0) fprintf(f, "%d", st);
  fputc('\n', f);
}

/* text to path through a temporary name, so that a reader never sees half a table */
static int writeAtomic(const char* path, const char* text, size_t n) {
  char tmp[2 * CMI_PATHMAX + 32];
  snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
  FILE* fp = fopen(tmp, "wb");
  int bad = !fp || fwrite(text, 1, n, fp) != n;
  if (fp && fclose(fp) != 0) bad = 1;
  if (bad || rename(tmp, path) != 0) {
    unlink(tmp);
    cli_error("sweep: %s: cannot write: %s", path, strerror(errno));
    return -1;
  }
  return 0;
}

/* the table of variants first..last with their statuses st[i - first] */
static int writeTable(const swOpts* o, const char* path, long first, long last, const int* st,
                      const double* mv) {
  char* buf = NULL;
  size_t n = 0;
  FILE* f = open_memstream(&buf, &n);
  if (!f) { cli_error("sweep: out of memory"); return -1; }
  putHeader(f, o);
  for (long i = first; i <= last; i++)
    putRow(f, o, i, st[i - first], mv + (size_t)(i - first) * (size_t)o->nmet);
  fclose(f);
  int rc = writeAtomic(path, buf, n);
  free(buf);
  return rc;
}

/* run variants first..last, at most o->jobs at a time; st[] gets each exit status */
static void runVariants(const swOpts* o, long first, long last, int* st) {
  pid_t* pid = calloc((size_t)o->jobs, sizeof *pid);
  long* who = calloc((size_t)o->jobs, sizeof *who);
  if (!pid || !who) {
    cli_error("sweep: out of memory");
    for (long i = first; i <= last; i++) st[i - first] = EXIT_INPUT;
    free(pid);
    free(who);
    return;
  }
  long next = first;
  int running = 0;
  while (next <= last || running > 0) {
    if (next <= last && running < o->jobs) {
      long i = next++;
      char** av = variantArgv(o, i);
      if (!av) { cli_error("sweep: out of memory"); st[i - first] = EXIT_INPUT; continue; }
      fflush(stdout);
      fflush(stderr);
      pid_t p = fork();
      if (p == 0) {
        /* a fresh process image per run; where there is no /proc, run it in this child */
        execv("/proc/self/exe", av);
        int ac = 0;
        while (av[ac]) ac++;
        int rc = cli_run(ac - 2, av + 2);
        fflush(stdout);
        _exit(rc);
      }
      freeArgv(av);
      if (p < 0) {
        cli_error("sweep: fork: %s", strerror(errno));
        st[i - first] = EXIT_INPUT;
        continue;
      }
      for (int s = 0; s < o->jobs; s++)
        if (pid[s] == 0) { pid[s] = p; who[s] = i; break; }
      running++;
      continue;
    }
    int ws;
    pid_t p = wait(&ws);
    if (p < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int s = 0; s < o->jobs; s++)
      if (pid[s] == p) {
        st[who[s] - first] = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + WTERMSIG(ws);
        pid[s] = 0;
        running--;
      }
  }
  free(pid);
  free(who);
}

/* the exit field of a row file's data line, or -1 */
static int readRow(const char* path, char* line, size_t n) {
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  int ok = fgets(line, (int)n, f) && fgets(line, (int)n, f);
  fclose(f);
  size_t l = ok ? strlen(line) : 0;
  if (l < 2 || line[l - 1] != '\n') return -1;
  line[l - 1] = '\0';
  const char* c = strrchr(line, ',');
  char* e;
  long st = c ? strtol(c + 1, &e, 10) : -1;
  if (!c || e == c + 1 || *e || st < 0 || st > 255) return -1;
  line[l - 1] = '\n';
  return (int)st;
}

/* the exit status in a .status file (a number 0..255 and a newline), or -1 */
static int readStatus(const char* path) {
  FILE* f = fopen(path, "r");
  if (!f) return -1;
  char line[32];
  int ok = fgets(line, sizeof line, f) != NULL;
  fclose(f);
  char* e;
  long st = ok ? strtol(line, &e, 10) : -1;
  if (!ok || e == line || (*e && *e != '\n') || st < 0 || st > 255) return -1;
  return (int)st;
}

/* --collect: the table from the rows the --index runs left, or else from the .status files
 * of the runs of an --emit'ed Makefile or job array and their results */
static int collect(const swOpts* o, const char* table) {
  char* buf = NULL;
  size_t n = 0;
  FILE* f = open_memstream(&buf, &n);
  if (!f) { cli_error("sweep: out of memory"); return EXIT_INPUT; }
  putHeader(f, o);
  int status = EXIT_OK;
  long nmiss = 0;
  for (long i = 0; i < o->count; i++) {
    char name[CMI_PATHMAX], path[2 * CMI_PATHMAX], line[8192];
    variantName(o, i, name, sizeof name);
    snprintf(path, sizeof path, "%s/%s.sweep.csv", o->outdir, name);
    int st = readRow(path, line, sizeof line);
    if (st < 0) {
      snprintf(path, sizeof path, "%s/%s.status", o->outdir, name);
      st = readStatus(path);
      if (st >= 0) {
        double mv[SW_MAXMET];
        if (evalMetrics(o, i, st, mv) < 0) status = EXIT_INPUT;
        putRow(f, o, i, st, mv);
        if (sweepStatus(st) > status) status = sweepStatus(st);
        continue;
      }
      putRow(f, o, i, -1, NULL);
      nmiss++;
      status = EXIT_INPUT;
    } else {
      fputs(line, f);
      if (sweepStatus(st) > status) status = sweepStatus(st);
    }
  }
  fclose(f);
  if (writeAtomic(table, buf, n) < 0) status = EXIT_INPUT;
  free(buf);
  if (nmiss)
    cli_error("sweep: %ld of %ld variants have no row (not run or not finished)", nmiss,
              o->count);
  printf("sweep: %ld variants collected, %ld missing -> %s\n", o->count - nmiss, nmiss, table);
  return status;
}

/* ------------------------------------------------- DIR/NAME.sweep.args */

/* one word, a newline and a backslash escaped */
static void putEsc(FILE* f, const char* s) {
  for (; *s; s++) {
    if (*s == '\\') fputs("\\\\", f);
    else if (*s == '\n') fputs("\\n", f);
    else fputc(*s, f);
  }
}

static void collectArgv(const swOpts* o, char** av, int max);

/* the sweep's words and working folder, so that "cmsim sweep --collect DIR" can rebuild the
 * table without them; 0 or -1 (message printed) */
static int writeArgs(const swOpts* o) {
  char cwd[CMI_PATHMAX], path[2 * CMI_PATHMAX];
  if (!getcwd(cwd, sizeof cwd)) { cli_error("sweep: getcwd: %s", strerror(errno)); return -1; }
  char** av = calloc((size_t)o->argc + 4, sizeof *av);
  char* buf = NULL;
  size_t n = 0;
  FILE* f = av ? open_memstream(&buf, &n) : NULL;
  if (!f) { free(av); cli_error("sweep: out of memory"); return -1; }
  collectArgv(o, av, o->argc + 4);
  fputs("# cmsim sweep: the sweep's folder and words, for cmsim sweep --collect DIR\ncwd ", f);
  putEsc(f, cwd);
  fputc('\n', f);
  for (int k = 3; av[k]; k++) {
    fputs("arg ", f);
    putEsc(f, av[k]);
    fputc('\n', f);
  }
  fclose(f);
  free(av);
  snprintf(path, sizeof path, "%s/%s.sweep.args", o->outdir, o->name);
  int rc = writeAtomic(path, buf, n);
  free(buf);
  return rc;
}

/* "cmsim sweep --collect DIR [--name NAME]": the table from DIR/NAME.sweep.args */
static int collectDir(const char* dir, const char* name) {
  char path[2 * CMI_PATHMAX];
  if (name) {
    snprintf(path, sizeof path, "%s/%s.sweep.args", dir, name);
  } else {
    DIR* d = opendir(dir);
    if (!d) { cli_error("sweep: --collect %s: %s", dir, strerror(errno)); return EXIT_INPUT; }
    int nfound = 0;
    struct dirent* e;
    while ((e = readdir(d)) != NULL) {
      size_t l = strlen(e->d_name);
      if (l > 11 && strcmp(e->d_name + l - 11, ".sweep.args") == 0) {
        if (nfound++ == 0) snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
      }
    }
    closedir(d);
    if (nfound != 1) {
      cli_error("sweep: --collect %s: %s (give --name NAME, or the sweep's options)", dir,
                nfound ? "more than one sweep here" : "no NAME.sweep.args of a sweep here");
      return EXIT_INPUT;
    }
  }
  FILE* f = fopen(path, "r");
  if (!f) { cli_error("sweep: --collect: %s: %s", path, strerror(errno)); return EXIT_INPUT; }
  char** av = NULL;
  int ac = 0, bad = 0;
  char cwd[CMI_PATHMAX] = "";
  char* line = NULL;
  size_t cap = 0;
  ssize_t len;
  av = calloc(2, sizeof *av);
  if (av) av[ac++] = strdup("--collect");
  while (av && (len = getline(&line, &cap, f)) > 0) {
    if (line[len - 1] == '\n') line[--len] = '\0';
    if (line[0] == '#' || line[0] == '\0') continue;
    /* unescape in place */
    size_t m = 0;
    for (ssize_t i = 0; i < len; i++) {
      if (line[i] == '\\' && i + 1 < len) {
        i++;
        line[m++] = line[i] == 'n' ? '\n' : line[i];
      } else {
        line[m++] = line[i];
      }
    }
    line[m] = '\0';
    if (strncmp(line, "cwd ", 4) == 0) {
      snprintf(cwd, sizeof cwd, "%s", line + 4);
    } else if (strncmp(line, "arg ", 4) == 0) {
      char** nav = realloc(av, (size_t)(ac + 2) * sizeof *av);
      if (!nav) { bad = 1; break; }
      av = nav;
      av[ac++] = strdup(line + 4);
    } else {
      cli_error("sweep: --collect: %s: not a sweep.args line: '%s'", path, line);
      bad = 2;
      break;
    }
  }
  free(line);
  fclose(f);
  int status = EXIT_INPUT;
  if (!av || bad == 1) cli_error("sweep: out of memory");
  else if (!bad && !cwd[0]) cli_error("sweep: --collect: %s: no cwd line", path);
  else if (!bad && chdir(cwd) != 0)
    cli_error("sweep: --collect: %s: cannot enter %s: %s", path, cwd, strerror(errno));
  else if (!bad) {
    av[ac] = NULL;
    status = cli_sweep(ac, av);
  }
  for (int i = 0; av && i < ac; i++) free(av[i]);
  free(av);
  return status;
}

/* ---------------------------------------------------------------- --emit */

/* an absolute form of path (relative ones to the working folder cwd) */
static void absPath(const char* cwd, const char* path, char* out, size_t n) {
  if (path[0] == '/') snprintf(out, n, "%s", path);
  else if (strcmp(path, ".") == 0) snprintf(out, n, "%s", cwd);
  else snprintf(out, n, "%s/%s", cwd, path);
}

/* words as shell words into f; av[0] replaced by first; dollar doubled for make */
static void putCommand(FILE* f, char** av, const char* first, int make) {
  fputs(first, f);
  for (int k = 1; av[k]; k++) {
    char* b = NULL;
    size_t n = 0;
    FILE* m = open_memstream(&b, &n);
    if (!m) continue;
    putWord(m, av[k]);
    fclose(m);
    fputc(' ', f);
    for (const char* c = b; *c; c++) {
      if (make && *c == '$') fputc('$', f);
      fputc(*c, f);
    }
    free(b);
  }
}

/* "sweep --collect" with the sweep's own words less --emit, -j, --dry-run */
static void collectArgv(const swOpts* o, char** av, int max) {
  int m = 0;
  av[m++] = (char*)"cmsim";
  av[m++] = (char*)"sweep";
  av[m++] = (char*)"--collect";
  for (int i = 0; i < o->argc && m < max - 1; i++) {
    const char* a = o->argv[i];
    if (strcmp(a, "--emit") == 0 || strcmp(a, "-j") == 0 || strcmp(a, "--plot") == 0 ||
        strcmp(a, "--index") == 0) { i++; continue; }
    if (strcmp(a, "--collect") == 0 || strcmp(a, "--dry-run") == 0 || strcmp(a, "-n") == 0)
      continue;
    av[m++] = o->argv[i];
  }
  av[m] = NULL;
}

/* the text of the memory stream f (*buf, *n) to OUTDIR/NAME<ext> (path receives it) unless an
 * earlier step failed; the stream is closed and *buf freed. The new status. */
static int emitOne(FILE* f, char** buf, size_t* n, const swOpts* o, const char* ext, char* path,
                   size_t npath, int status) {
  fclose(f);
  snprintf(path, npath, "%s/%s%s", o->outdir, o->name, ext);
  if (status == EXIT_OK && writeAtomic(path, *buf, *n) < 0) status = EXIT_INPUT;
  free(*buf);
  *buf = NULL;
  return status;
}

static int emitFiles(const swOpts* o) {
  char cwd[CMI_PATHMAX], exe[CMI_PATHMAX], dir[2 * CMI_PATHMAX + 2];
  if (!getcwd(cwd, sizeof cwd)) { cli_error("sweep: getcwd: %s", strerror(errno)); return EXIT_INPUT; }
  ssize_t ne = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (ne <= 0) snprintf(exe, sizeof exe, "cmsim");
  else exe[ne] = '\0';
  absPath(cwd, o->outdir, dir, sizeof dir);
  int make = strcmp(o->emit, "make") == 0;
  if (strpbrk(dir, " \t\n'\"$#%:\\") || strpbrk(cwd, " \t\n'\"$#%:\\") ||
      strpbrk(exe, " \t\n'\"$#%:\\")) {
    cli_error("sweep: --emit: the folders (%s, %s) and the binary (%s) must not contain blanks, "
              "quotes or any of $ # %% : \\", cwd, dir, exe);
    return EXIT_INPUT;
  }
  char** cav = calloc((size_t)o->argc + 4, sizeof *cav);
  char* buf = NULL;
  size_t n = 0;
  FILE* f = cav ? open_memstream(&buf, &n) : NULL;
  if (!f) { free(cav); cli_error("sweep: out of memory"); return EXIT_INPUT; }
  collectArgv(o, cav, o->argc + 4);
  char path[3 * CMI_PATHMAX], name[CMI_PATHMAX];
  int status = EXIT_OK;
  if (make) {
    fprintf(f, "# %s.mk - written by cmsim sweep --emit make: %ld runs of %s, one target each.\n"
            "# make -f %s/%s.mk -j N   runs them and then writes %s/%s.sweep.csv;\n"
            "# a run's target is its .status file (its exit status), so make redoes only\n"
            "# the runs that have none. make CMSIM=... picks another binary.\n",
            o->name, o->count, o->testrun, dir, o->name, dir, o->name);
    fprintf(f, "CMSIM = %s\nRUNDIR = %s\nSWEEPDIR = %s\n\nRUNS =", exe, cwd, dir);
    for (long i = 0; i < o->count; i++) {
      variantName(o, i, name, sizeof name);
      fprintf(f, " \\\n  $(SWEEPDIR)/%s.status", name);
    }
    fprintf(f, "\n\n.PHONY: all runs\nall: $(SWEEPDIR)/%s.sweep.csv\nruns: $(RUNS)\n\n"
            "$(SWEEPDIR)/%s.sweep.csv: $(RUNS)\n\tcd $(RUNDIR) && ", o->name, o->name);
    putCommand(f, cav, "$(CMSIM)", 1);
    fputs("\n", f);
    for (long i = 0; i < o->count && status == EXIT_OK; i++) {
      char** av = variantArgv(o, i);
      if (!av) { status = EXIT_INPUT; break; }
      variantName(o, i, name, sizeof name);
      fprintf(f, "\n$(SWEEPDIR)/%s.status:\n\tcd $(RUNDIR) && { ", name);
      putCommand(f, av, "$(CMSIM)", 1);
      fputs("; echo $$? > $@.tmp; } && mv $@.tmp $@\n", f);
      freeArgv(av);
    }
    status = emitOne(f, &buf, &n, o, ".mk", path, sizeof path, status);
    if (status == EXIT_OK)
      printf("sweep: %ld runs -> %s (make -f %s -j N)\n", o->count, path, path);
  } else {
    /* the job list: line I + 1 is run I */
    for (long i = 0; i < o->count && status == EXIT_OK; i++) {
      char** av = variantArgv(o, i);
      if (!av) { status = EXIT_INPUT; break; }
      putCommand(f, av, "\"$CMSIM\"", 0);
      fputc('\n', f);
      freeArgv(av);
    }
    status = emitOne(f, &buf, &n, o, ".jobs", path, sizeof path, status);
    f = open_memstream(&buf, &n);
    if (!f) { free(cav); cli_error("sweep: out of memory"); return EXIT_INPUT; }
    fprintf(f, "#!/bin/sh\n"
            "# %s.sbatch - written by cmsim sweep --emit slurm: %ld runs of %s as one job\n"
            "# array, task I runs line I + 1 of %s/%s.jobs and leaves its exit status in\n"
            "# %s/%s_<I>.status. Submit: sbatch [-p PARTITION ...] %s/%s.sbatch\n"
            "# When all tasks are done: sh %s/%s.collect.sh writes %s/%s.sweep.csv\n"
            "# (e.g. sbatch --dependency=afterany:JOBID --wrap 'sh %s/%s.collect.sh').\n"
            "# The folders and the binary must be the same paths on every node.\n",
            o->name, o->count, o->testrun, dir, o->name, dir, o->name, dir, o->name, dir,
            o->name, dir, o->name, dir, o->name);
    fprintf(f, "#SBATCH --job-name=%s\n#SBATCH --array=0-%ld\n#SBATCH --ntasks=1\n"
            "#SBATCH --cpus-per-task=1\n#SBATCH --output=%s/%s_%%%da.slurm.log\n",
            o->name, o->count - 1, dir, o->name, o->width);
    fprintf(f, "CMSIM=${CMSIM:-%s}\n"
            "cd %s || exit 2\n"
            "i=${SLURM_ARRAY_TASK_ID:?not a Slurm array task}\n"
            "job=$(sed -n \"$((i + 1))p\" %s/%s.jobs)\n"
            "[ -n \"$job\" ] || { echo \"%s.sbatch: no job $i in %s/%s.jobs\" >&2; exit 2; }\n"
            "eval \"$job\"\n"
            "st=$?\n"
            "s=%s/$(printf '%s_%%0%dd' \"$i\").status\n"
            "echo \"$st\" > \"$s.tmp\" && mv \"$s.tmp\" \"$s\"\n"
            "exit \"$st\"\n",
            exe, cwd, dir, o->name, o->name, dir, o->name, dir, o->name, o->width);
    status = emitOne(f, &buf, &n, o, ".sbatch", path, sizeof path, status);
    f = open_memstream(&buf, &n);
    if (!f) { free(cav); cli_error("sweep: out of memory"); return EXIT_INPUT; }
    fprintf(f, "#!/bin/sh\n# %s.collect.sh - the table of the sweep's finished runs\n"
            "CMSIM=${CMSIM:-%s}\ncd %s || exit 2\n", o->name, exe, cwd);
    putCommand(f, cav, "exec \"$CMSIM\"", 0);
    fputc('\n', f);
    status = emitOne(f, &buf, &n, o, ".collect.sh", path, sizeof path, status);
    if (status == EXIT_OK) {
      printf("sweep: %ld runs -> %s/%s.jobs, %s/%s.sbatch (sbatch it), then sh %s\n", o->count,
             o->outdir, o->name, o->outdir, o->name, path);
      if (o->count > 1000)
        printf("sweep: note: %ld array tasks; Slurm's MaxArraySize is 1001 unless the cluster "
               "sets more\n", o->count);
    }
  }
  free(buf);
  free(cav);
  if (status != EXIT_OK) cli_error("sweep: --emit %s failed", o->emit);
  return status;
}

/* --plot: the metrics' quantities of every run that left a result, overlaid */
static int plotSweep(const swOpts* o, long first, long last, const int* st) {
  const char* names[SW_MAXMET * CM_EXPR_MAXQ];
  int nname = 0;
  for (int k = 0; k < o->nmet; k++)
    for (int q = 0; q < o->met[k].e.nq; q++) {
      int dup = 0;
      for (int j = 0; j < nname; j++) dup |= strcmp(names[j], o->met[k].e.qname[q]) == 0;
      if (!dup && strcmp(o->met[k].e.qname[q], "Time") != 0) names[nname++] = o->met[k].e.qname[q];
    }
  long n = last - first + 1;
  cmrResult* r = calloc((size_t)n, sizeof *r);
  char(*lab)[200] = calloc((size_t)n, sizeof *lab);
  const char** labp = calloc((size_t)n, sizeof *labp);
  int nr = 0, rc = -1;
  char err[1200];
  if (!r || !lab || !labp) { cli_error("sweep: out of memory"); goto done; }
  for (long i = first; i <= last; i++) {
    if (st[i - first] != EXIT_OK && st[i - first] != EXIT_SIMERR) continue;
    char path[2 * CMI_PATHMAX];
    resultPath(o, i, path, sizeof path);
    if (cmr_read(path, &r[nr], err, sizeof err) < 0) {
      cli_error("sweep: --plot: %s", err);
      continue;
    }
    cli_plotKeep(&r[nr], names, nname, NULL);
    /* "3: 1500, 80": the index and the values */
    size_t m = (size_t)snprintf(lab[nr], sizeof lab[nr], "%ld:", i);
    for (int k = 0; k < o->npar && m < sizeof lab[nr]; k++)
      m += (size_t)snprintf(lab[nr] + m, sizeof lab[nr] - m, "%s %s", k ? "," : "",
                            o->par[k].val[valueIndex(o, k, i)]);
    labp[nr] = lab[nr];
    nr++;
  }
  if (nr == 0) { cli_error("sweep: --plot: no run left a result"); goto done; }
  cliPlotOpt po = {NULL, 0, 0, o->name, -INFINITY, INFINITY};
  size_t l = strlen(o->plot);
  po.html = l > 5 && strcmp(o->plot + l - 5, ".html") == 0;
  if (cli_plotWrite(o->plot, &po, r, labp, nr, names, nname, err, sizeof err) < 0) {
    cli_error("sweep: --plot: %s", err);
    goto done;
  }
  printf("sweep: %d runs plotted -> %s\n", nr, o->plot);
  rc = 0;
done:
  for (int k = 0; k < nr; k++) cmr_free(&r[k]);
  free(r);
  free(lab);
  free(labp);
  return rc;
}

static int sweep(swOpts* o) {
  o->count = countVariants(o);
  if (o->count < 0) return EXIT_INPUT;
  if (o->index >= o->count) {
    cli_error("sweep: --index %ld: the sweep has %ld variants (0..%ld)", o->index, o->count,
              o->count - 1);
    return EXIT_INPUT;
  }
  for (long c = o->count - 1; c >= 10; c /= 10) o->width++;
  o->width++;
  if (o->list) { printf("%ld\n", o->count); return EXIT_OK; }
  long first = o->index >= 0 ? o->index : 0, last = o->index >= 0 ? o->index : o->count - 1;
  if (o->dry) {
    for (long i = first; i <= last; i++) {
      char** av = variantArgv(o, i);
      if (!av) { cli_error("sweep: out of memory"); return EXIT_INPUT; }
      for (int k = 0; av[k]; k++) {
        if (k) putchar(' ');
        putWord(stdout, av[k]);
      }
      putchar('\n');
      freeArgv(av);
    }
    return EXIT_OK;
  }
  /* parallel runs would race to create it; the table needs it even if every run fails */
  if (!cmi_isDir(o->outdir) && mkdir(o->outdir, 0777) != 0 && errno != EEXIST) {
    cli_error("sweep: %s: cannot create the output folder: %s", o->outdir, strerror(errno));
    return EXIT_INPUT;
  }
  char table[2 * CMI_PATHMAX];
  if (o->index >= 0) {
    char name[CMI_PATHMAX];
    variantName(o, o->index, name, sizeof name);
    snprintf(table, sizeof table, "%s/%s.sweep.csv", o->outdir, name);
  } else {
    snprintf(table, sizeof table, "%s/%s.sweep.csv", o->outdir, o->name);
  }
  if (o->collect) return collect(o, table);
  if (writeArgs(o) < 0) return EXIT_INPUT;
  if (o->emit) return emitFiles(o);
  long nrun = last - first + 1;
  int* st = malloc((size_t)nrun * sizeof *st);
  if (!st) { cli_error("sweep: out of memory"); return EXIT_INPUT; }
  for (long i = 0; i < nrun; i++) st[i] = -1;
  runVariants(o, first, last, st);
  int status = EXIT_OK;
  long ncomp = 0, nabort = 0;
  for (long i = 0; i < nrun; i++) {
    if (st[i] == EXIT_OK) ncomp++;
    else if (st[i] == EXIT_SIMERR) nabort++;
    if (sweepStatus(st[i]) > status) status = sweepStatus(st[i]);
  }
  double* mv = calloc((size_t)nrun * (size_t)o->nmet + 1, sizeof *mv);
  if (!mv) { cli_error("sweep: out of memory"); free(st); return EXIT_INPUT; }
  long nmetbad = 0;
  for (long i = 0; i < nrun; i++)
    if (evalMetrics(o, first + i, st[i], mv + (size_t)i * (size_t)o->nmet) < 0) nmetbad++;
  if (nmetbad) status = EXIT_INPUT;    /* a metric that cannot be had is an input error */
  if (writeTable(o, table, first, last, st, mv) < 0) status = EXIT_INPUT;
  if (o->plot && plotSweep(o, first, last, st) < 0) status = EXIT_INPUT;
  free(mv);
  printf("sweep: %ld runs: %ld completed, %ld aborted, %ld failed -> %s\n", nrun, ncomp, nabort,
         nrun - ncomp - nabort, table);
  free(st);
  return status;
}

/* TESTRUN ending in .ts: read the TestSeries, list what it cannot map, take its project
 * folder (the part before Data/TestRun/) as -p unless one is given; 0, or -1 (printed) */
static int loadSeries(swOpts* o) {
  size_t l = strlen(o->testrun);
  if (l < 4 || strcmp(o->testrun + l - 3, ".ts") != 0) return 0;
  if (o->npar || o->zip) {
    cli_error("sweep: %s: a TestSeries brings its own variations: no -D or --zip", o->testrun);
    return -1;
  }
  o->ts = calloc(1, sizeof *o->ts);
  if (!o->ts) { cli_error("sweep: out of memory"); return -1; }
  cmiDiag dg;
  cmi_diagInit(&dg);
  int rc = cmi_tsRead(o->testrun, o->ts, &dg);
  cli_printDiag(&dg);
  cmi_diagFree(&dg);
  if (rc < 0) return -1;
  for (int k = 0; k < o->ts->nun; k++)
    fprintf(stderr, "cmsim: sweep: %s:%d: %s: not mapped: %s\n", o->testrun, o->ts->un[k].line,
            o->ts->un[k].key, o->ts->un[k].why);
  if (o->ts->nrun == 0) {
    cli_error("sweep: %s: the TestSeries has no TestRun step", o->testrun);
    return -1;
  }
  int haveP = 0;
  for (int k = 0; k < o->npass; k++) haveP |= strcmp(o->pass[k], "-p") == 0;
  const char* d = NULL;
  for (const char* p = o->testrun; (p = strstr(p, "ata/TestRun/")) != NULL; p++)
    if (p > o->testrun && (p[-1] == 'D' || p[-1] == 'd') && (p - 1 == o->testrun || p[-2] == '/'))
      d = p - 1;
  if (!haveP && d) {
    size_t n = (size_t)(d - o->testrun);
    snprintf(o->tsProject, sizeof o->tsProject, "%.*s", n ? (int)n - 1 : 1, n ? o->testrun : ".");
    if (o->npass + 2 > SW_MAXPASS) { cli_error("sweep: too many options"); return -1; }
    o->pass[o->npass++] = "-p";
    o->pass[o->npass++] = o->tsProject;
  }
  if (!o->name) {
    static char base[CMI_PATHMAX];
    const char* b = strrchr(o->testrun, '/');
    b = b ? b + 1 : o->testrun;
    snprintf(base, sizeof base, "%.*s", (int)(strlen(b) - 3), b);
    o->name = base;
  }
  return 0;
}

int cli_sweep(int argc, char** argv) {
  /* "--collect DIR [--name NAME]": the sweep's words from DIR */
  if (argc >= 2 && strcmp(argv[0], "--collect") == 0 && cmi_isDir(argv[1]) &&
      (argc == 2 || (argc == 4 && strcmp(argv[2], "--name") == 0)))
    return collectDir(argv[1], argc == 4 ? argv[3] : NULL);
  swOpts* o = calloc(1, sizeof *o);
  cmiOverrides* scratch = malloc(sizeof *scratch);
  int status = EXIT_INPUT;
  if (!o || !scratch) {
    cli_error("sweep: out of memory");
  } else {
    o->jobs = 1;
    o->index = -1;
    o->outdir = ".";
    o->argc = argc;
    o->argv = argv;
    int rc = parseArgs(argc, argv, o, scratch);
    if (rc == 1) status = EXIT_OK;
    else if (rc == -3) cli_error("sweep: out of memory");
    else if (rc == 0 && loadSeries(o) < 0) status = EXIT_INPUT;
    else if (rc == 0) {
      if (!o->ext) o->ext = "erg";
      if (!o->name) {
        const char* s = strrchr(o->testrun, '/');
        o->name = s && s[1] ? s + 1 : o->testrun;
      }
      status = sweep(o);
    }
    freeOpts(o);
    if (o->ts) cmi_tsFree(o->ts);
    free(o->ts);
  }
  free(o);
  free(scratch);
  return status;
}
