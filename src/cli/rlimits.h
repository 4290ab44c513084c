/* rlimits — the address space a run needs, and what the process has.
 *
 * Under ulimit -v below what the libraries reserve up front, GLib aborts
 * mid-report (and a threaded OpenBLAS retries its buffers forever) after
 * temporaries exist: a run checks these floors first.  They were measured
 * (tests/run-world.sh runs under 200 and 300 MB and checks the refusal).
 */
#ifndef VR_RLIMITS_H
#define VR_RLIMITS_H

#include <stdbool.h>

/* The address-space limit in bytes (ULLONG_MAX: none, or not known). */
unsigned long long vr_rlimits_address(void);

/* What a run needs: to compute only, or to draw as well. */
unsigned long long vr_rlimits_need(bool draws);

#endif
