/* timings — the --timings line: wall time per stage and peak memory.
 *
 * Where a large model's run went.  Peak memory is set against the dense
 * matrices' own size (M, K, C when there are dashpots, and the modes Phi):
 * the budget large models are held to.  Exports that ran beside the
 * report's figures are inside its time, so they are shown but not added.
 * Text, or with --diagnostics json one JSON object, as every line then is.
 */
#ifndef VR_TIMINGS_H
#define VR_TIMINGS_H

#include <stdbool.h>

#include "analyse.h"

/* The line, newline included (malloc'd; NULL without memory). */
char *vr_timings_line(bool json, const char *path, const struct vr_run *run, double data, bool beside, double report);

#endif
