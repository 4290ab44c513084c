/* libFuzzer target: the library's pipeline (vr_analyse) from bytes to every
 * analysis a report can show, with no file output.  Any crash, sanitizer
 * report, leak or hang is a bug; a rejected input is fine (that is the
 * point).  Models above FUZZ_MAX_DOF are parsed and validated but not
 * solved, so the O(n^3) solve does not turn every large input into a
 * time-out. */
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>

#include "analyse.h"

#define FUZZ_MAX_DOF 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct vr_diag d = {0};
	struct vr_case *c = NULL;
	struct vr_run *run = NULL;
	if (vr_case_parse("fuzz.yaml", data, size, &c, &d) || c->n > FUZZ_MAX_DOF)
		goto done;
	struct vr_analyse_opts o = {.plan = VR_NEED_ALL, .draws = true};
	if (vr_analyse("fuzz.yaml", data, size, &o, &run, &d))
		goto done;
	/* every reported number must be finite */
	for (size_t j = 0; run->h && j < run->c->n; j++) /* a modal analysis has no steady state */
		if (!(run->h->amp[j] >= 0) || !isfinite(run->h->amp[j]))
			abort();
done:
	vr_run_free(run);
	vr_case_free(c);
	vr_diag_free(&d);
	return 0;
}
