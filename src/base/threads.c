/* threads — workers start with the termination signals blocked (see threads.h). */
#include "threads.h"

#include <signal.h>

bool vr_threads_start(pthread_t *t, void *(*fn)(void *), void *arg)
{
	sigset_t block, old;
	sigemptyset(&block);
	sigaddset(&block, SIGINT);
	sigaddset(&block, SIGTERM);
	sigaddset(&block, SIGHUP);
	/* the new thread inherits the mask in force when it is created */
	pthread_sigmask(SIG_BLOCK, &block, &old);
	bool started = pthread_create(t, NULL, fn, arg) == 0;
	pthread_sigmask(SIG_SETMASK, &old, NULL);
	return started;
}
