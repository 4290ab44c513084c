/* threads — starting a worker thread the way every one here starts.
 *
 * A worker starts with the termination signals (INT, TERM, HUP) blocked,
 * so that the program's handler, which removes the uncommitted output,
 * only ever runs on the main thread and never beside a worker it could
 * find mid-update.  The caller owns the thread and joins it.
 */
#ifndef VR_THREADS_H
#define VR_THREADS_H

#include <pthread.h>
#include <signal.h>
#include <stdbool.h>

/* pthread_create with the termination signals blocked in the new thread;
 * true when it started. */
bool vr_threads_start(pthread_t *t, void *(*fn)(void *), void *arg);

/* Hold the termination signals off the calling thread until
 * vr_threads_release(old): what must not stop halfway (a commit's renames)
 * runs whole, and a signal that came meanwhile is delivered after. */
void vr_threads_hold(sigset_t *old);
void vr_threads_release(const sigset_t *old);

#endif
