/* batch — many cases on a pool of worker processes.
 *
 * Each worker is forked once and runs case after case that the parent hands
 * it over a socket, answering with the case's exit code.  A case runs in a
 * process of its own as before (one case's crash or memory never reaches
 * the parent), but the fork, the child's first calls into 50 shared
 * libraries (lazy binding) and its exit are paid per worker, not per case:
 * forked per case, those dominate a batch of small models and -j 2 runs
 * slower than -j 1 (tests/bench/run.sh times a batch of 100).  A worker that
 * dies is reported against the case it held and replaced.  POSIX only; no
 * state outside the struct the caller passes.
 */
#ifndef VR_BATCH_H
#define VR_BATCH_H

#include <stddef.h>
#include <sys/types.h>

struct vr_batch {
	size_t ncases;
	long workers; /* at most this many at once (1 or less, or one case: every case here, in order) */
	/* in a worker (or here): run case i, return its exit code (0..255) */
	int (*run)(void *ctx, size_t i);
	/* here: case i ended with status, as waitpid gives it (an exit code or
	 * the signal that killed its worker) */
	void (*done)(void *ctx, size_t i, int status);
	void *ctx;
	/* the workers' pids while they live, for a signal handler to pass a
	 * signal on; npids slots, 0 where none */
	volatile pid_t *pids;
	size_t npids;
};

/* Run every case once; returns when all are done. */
void vr_batch_run(const struct vr_batch *b);

#endif
