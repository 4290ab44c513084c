/* libFuzzer target: the library's pipeline (vr_analyse) from bytes to every
 * analysis a report can show, with no file output.  Any crash, sanitizer
 * report, leak or hang is a bug; a rejected input is fine (that is the
 * point).  Models above FUZZ_MAX_DOF are parsed and validated but not
 * solved, so the O(n^3) solve does not turn every large input into a
 * time-out.  An input starting with byte 1 is a Matrix Market file, with
 * byte 2 a template (no case file starts with a control character): the
 * readers of everything around a case are fuzzed too. */
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analyse.h"
#include "caseload.h"
#include "mtx.h"
#include "template.h"

#define FUZZ_MAX_DOF 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct vr_diag d = {0};
	struct vr_case *c = NULL;
	struct vr_run *run = NULL;
	if (size && (data[0] == 1 || data[0] == 2)) {
		char *text = malloc(size); /* NUL-terminated, as the readers get it */
		if (!text)
			return 0;
		memcpy(text, data + 1, size - 1);
		text[size - 1] = 0;
		if (data[0] == 1) {
			size_t n = 0;
			double *A = NULL;
			vr_mtx_parse("fuzz.mtx", text, size - 1, "stiffness", 1, &n, &A, &d);
			free(A);
		} else {
			struct vr_template *t = NULL;
			vr_template_parse("fuzz-template.yaml", text, size - 1, &t, &d);
			vr_template_free(t);
		}
		free(text);
		vr_diag_free(&d);
		return 0;
	}
	if (vr_caseload_bytes("fuzz.yaml", data, size, &c, &d) || c->n > FUZZ_MAX_DOF)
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
