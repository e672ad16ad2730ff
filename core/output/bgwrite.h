/* bgwrite.h - a writer thread behind one result writer (for core/output/out_*.c only).
 *
 * The stepping thread appends bytes to the current of nbuf preallocated buffers; a full
 * buffer is handed to the writer's own thread, which passes it to the sink (write(2), CSV
 * formatting, zlib) while the stepping thread fills the next one. The stepping thread waits
 * only when every buffer is still in flight. Buffers reach the sink whole, in order, each
 * holding exactly the bytes appended to it: the output does not depend on the timing.
 *
 * A sink failure is sticky: later buffers are dropped and cmo_bgAppend returns NULL; the
 * sink keeps its own error details, which the owner may read after cmo_bgFinish.
 *
 * Threads and fork: the thread lives from cmo_bgStart to cmo_bgFinish/cmo_bgDiscard. A
 * process must not fork while a writer is open (the child would have the buffers but no
 * thread); cmsim run -j forks first and opens its writers in the child. */
#ifndef CMSIM_BGWRITE_H
#define CMSIM_BGWRITE_H

#include <stddef.h>

typedef struct cmoBg cmoBg;

/* called on the writer thread with one buffer's bytes; 0 or -1 (the sink notes why) */
typedef int (*cmoBgSink)(void* ctx, const unsigned char* p, size_t n);

/* allocate nbuf >= 2 buffers of bufsize bytes and start the thread, which first touches
 * them (so that appending does not page-fault); 0, or -1 with a message in err */
int cmo_bgStart(cmoBg** b, size_t bufsize, int nbuf, cmoBgSink sink, void* ctx, char* err,
                size_t nerr);

/* room for n <= bufsize bytes, counted as appended: the caller fills them before the next
 * call. Hands the current buffer over first if it lacks room. NULL after a sink failure. */
unsigned char* cmo_bgAppend(cmoBg* b, size_t n);

/* hand over the rest, wait until the sink has seen everything, stop the thread and free b;
 * 0, or -1 if a sink call failed */
int cmo_bgFinish(cmoBg* b);

/* stop the thread without passing pending buffers to the sink and free b (NULL ignored) */
void cmo_bgDiscard(cmoBg* b);

#endif
