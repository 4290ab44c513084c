/* rlimits — the address space a run needs (see rlimits.h). */
#include "rlimits.h"

#include <limits.h>
#include <sys/resource.h>

unsigned long long vr_rlimits_address(void)
{
	struct rlimit rl;
	return getrlimit(RLIMIT_AS, &rl) || rl.rlim_cur == RLIM_INFINITY ? ULLONG_MAX : (unsigned long long)rl.rlim_cur;
}

unsigned long long vr_rlimits_need(bool draws)
{
	return draws ? 560ULL << 20 : 384ULL << 20;
}
