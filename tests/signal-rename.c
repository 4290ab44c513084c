/* Test shim (LD_PRELOAD, tests only): the first rename into place of a
 * run's output raises SIGTERM in the process, as a user's kill would land
 * between two of the commit's renames.  Renames of other names pass. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

int rename(const char *from, const char *to)
{
	static int (*real)(const char *, const char *);
	static int fired;
	if (!real)
		*(void **)&real = dlsym(RTLD_NEXT, "rename");
	int r = real(from, to);
	if (!r && !fired && strstr(from, ".tmp-")) {
		fired = 1;
		kill(getpid(), SIGTERM);
	}
	return r;
}
