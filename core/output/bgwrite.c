/* bgwrite.c - buffers handed from the stepping thread to a writer thread */
#include "bgwrite.h"

#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "output.h"

/* An idle thread looks for handed-over buffers this often by itself, and the stepping
 * thread wakes it only once half the buffers are in flight: a wake-up is a system call, and
 * on a virtual machine whose other CPU sleeps it cost the waker 10 to 30 us (docs/OUTPUT.md).
 * With 1 MiB buffers and 800 bytes every 2 us a buffer lasts 2.6 ms, more than the poll. */
#define POLL_NS 2000000L

/* len of a buffer handed over only to have its pages faulted in by the thread */
#define TOUCH ((size_t)-1)

struct cmoBg {
  cmoBgSink sink;
  void* ctx;
  unsigned char* mem;         /* nbuf buffers of cap bytes, one block */
  size_t cap;
  int nbuf;
  /* the stepping thread's own: the buffer it fills and how much it holds */
  int cur;
  size_t used;
  /* shared, under mu: buffers next .. next + inflight - 1 (mod nbuf) wait for the sink */
  pthread_mutex_t mu;
  pthread_cond_t work;        /* a buffer was handed over, or done was set */
  pthread_cond_t space;       /* the sink finished a buffer */
  size_t* len;                /* bytes handed over per buffer */
  int next, inflight;
  int done;                   /* no more buffers will come: exit when drained */
  int stop;                   /* drop what is pending */
  atomic_int failed;          /* a sink call failed (read without the lock on every row) */
  pthread_t thread;
};

/* wait on work for at most POLL_NS */
static void pollWait(cmoBg* b) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  t.tv_nsec += POLL_NS;
  if (t.tv_nsec >= 1000000000L) {
    t.tv_sec++;
    t.tv_nsec -= 1000000000L;
  }
  pthread_cond_timedwait(&b->work, &b->mu, &t);
}

/* fault the pages of [p, p + n) in by one write each (the kernel hands them out zeroed;
 * a memset would write every byte a second time) */
static void touchPages(unsigned char* p, size_t n) {
  long ps = sysconf(_SC_PAGESIZE);
  size_t step = ps > 0 ? (size_t)ps : 4096;
  volatile unsigned char* v = p;
  for (size_t i = 0; i < n; i += step) v[i] = 0;
  if (n > 0) v[n - 1] = 0;
}

static void* run(void* arg) {
  cmoBg* b = arg;
  pthread_mutex_lock(&b->mu);
  for (;;) {
    while (b->inflight == 0 && !b->done) pollWait(b);
    if (b->inflight == 0) break;
    int i = b->next;
    size_t n = b->len[i];
    int skip = b->stop || atomic_load(&b->failed) || (n == TOUCH && b->done);
    pthread_mutex_unlock(&b->mu);
    /* the slow part runs unlocked: the stepping thread keeps filling its buffer */
    unsigned char* p = b->mem + (size_t)i * b->cap;
    if (!skip && n == TOUCH)
      touchPages(p, b->cap);
    else if (!skip && b->sink(b->ctx, p, n) != 0)
      atomic_store(&b->failed, 1);
    pthread_mutex_lock(&b->mu);
    b->next = (i + 1) % b->nbuf;
    b->inflight--;
    pthread_cond_signal(&b->space);
  }
  pthread_mutex_unlock(&b->mu);
  return NULL;
}

static void freeBg(cmoBg* b) {
  pthread_cond_destroy(&b->space);
  pthread_cond_destroy(&b->work);
  pthread_mutex_destroy(&b->mu);
  free(b->len);
  free(b->mem);
  free(b);
}

int cmo_bgStart(cmoBg** out, size_t bufsize, int nbuf, cmoBgSink sink, void* ctx, char* err,
                size_t nerr) {
  *out = NULL;
  cmoBg* b = calloc(1, sizeof *b);
  if (!b) {
    cmo_setErr(err, nerr, "out of memory");
    return -1;
  }
  b->sink = sink;
  b->ctx = ctx;
  b->cap = bufsize;
  b->nbuf = nbuf < 2 ? 2 : nbuf;
  b->mem = malloc((size_t)b->nbuf * bufsize);
  b->len = calloc((size_t)b->nbuf, sizeof *b->len);
  atomic_init(&b->failed, 0);
  if (!b->mem || !b->len) {
    free(b->len);
    free(b->mem);
    free(b);
    cmo_setErr(err, nerr, "out of memory");
    return -1;
  }
  /* fault the pages in now rather than in cmo_row: the first buffer here, the others on
   * the thread (handed over as touch jobs, so that the ring order stays as it is) */
  touchPages(b->mem, bufsize);
  b->next = 1;
  b->inflight = b->nbuf - 1;
  for (int i = 1; i < b->nbuf; i++) b->len[i] = TOUCH;
  pthread_mutex_init(&b->mu, NULL);
  pthread_condattr_t ca;
  pthread_condattr_init(&ca);
  pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
  pthread_cond_init(&b->work, &ca);
  pthread_condattr_destroy(&ca);
  pthread_cond_init(&b->space, NULL);
  /* the thread blocks all signals: they stay with the program's own threads, and a
   * SIGXFSZ from write(2) turns into a plain EFBIG error */
  sigset_t all, old;
  sigfillset(&all);
  pthread_sigmask(SIG_SETMASK, &all, &old);
  int rc = pthread_create(&b->thread, NULL, run, b);
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  if (rc != 0) {
    cmo_setErr(err, nerr, "cannot start the writer thread: %s", strerror(rc));
    freeBg(b);
    return -1;
  }
  *out = b;
  return 0;
}

/* give the current buffer to the thread and take the next one, waiting until it is free */
static void handOver(cmoBg* b) {
  pthread_mutex_lock(&b->mu);
  b->len[b->cur] = b->used;
  b->inflight++;
  /* otherwise the thread's poll finds it */
  if (2 * b->inflight >= b->nbuf) pthread_cond_signal(&b->work);
  b->cur = (b->cur + 1) % b->nbuf;
  while (b->inflight == b->nbuf) pthread_cond_wait(&b->space, &b->mu);
  pthread_mutex_unlock(&b->mu);
  b->used = 0;
}

unsigned char* cmo_bgAppend(cmoBg* b, size_t n) {
  if (atomic_load_explicit(&b->failed, memory_order_relaxed)) return NULL;
  if (b->cap - b->used < n) {
    handOver(b);
    if (atomic_load_explicit(&b->failed, memory_order_relaxed)) return NULL;
  }
  unsigned char* p = b->mem + (size_t)b->cur * b->cap + b->used;
  b->used += n;
  return p;
}

/* set done (after handing over the rest unless stopping) and join the thread */
static void quit(cmoBg* b, int stop) {
  pthread_mutex_lock(&b->mu);
  if (!stop && b->used > 0) {
    b->len[b->cur] = b->used;
    b->inflight++;
  }
  b->stop = stop;
  b->done = 1;
  pthread_cond_signal(&b->work);
  pthread_mutex_unlock(&b->mu);
  pthread_join(b->thread, NULL);
}

int cmo_bgFinish(cmoBg* b) {
  quit(b, 0);
  int rc = atomic_load(&b->failed) ? -1 : 0;
  freeBg(b);
  return rc;
}

void cmo_bgDiscard(cmoBg* b) {
  if (!b) return;
  quit(b, 1);
  freeBg(b);
}
