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
#include <stdbool.h>

/* pthread_create with the termination signals blocked in the new thread;
 * true when it started. */
bool vr_threads_start(pthread_t *t, void *(*fn)(void *), void *arg);

#endif
