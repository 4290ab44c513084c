/* threads — workers start with the termination signals blocked (see threads.h). */
#include "threads.h"

#include <signal.h>

void vr_threads_hold(sigset_t *old)
{
	sigset_t block;
	sigemptyset(&block);
	sigaddset(&block, SIGINT);
	sigaddset(&block, SIGTERM);
	sigaddset(&block, SIGHUP);
	pthread_sigmask(SIG_BLOCK, &block, old);
}

void vr_threads_release(const sigset_t *old)
{
	pthread_sigmask(SIG_SETMASK, old, NULL);
}

bool vr_threads_start(pthread_t *t, void *(*fn)(void *), void *arg)
{
	sigset_t old;
	vr_threads_hold(&old); /* the new thread inherits the mask in force when it is created */
	bool started = pthread_create(t, NULL, fn, arg) == 0;
	vr_threads_release(&old);
	return started;
}
