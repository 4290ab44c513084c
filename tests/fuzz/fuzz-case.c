/* libFuzzer target: the whole path from bytes to a validated model and a
 * solved steady state, with no file output.  Any crash, sanitizer report,
 * leak or hang is a bug; a rejected input is fine (that is the point).
 * Models above FUZZ_MAX_DOF are parsed and validated but not solved, so the
 * O(n^3) solve does not turn every large input into a time-out. */
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>

#include "case.h"
#include "measures.h"
#include "modal.h"
#include "model.h"
#include "reference.h"
#include "results.h"

#define FUZZ_MAX_DOF 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	struct vr_diag d = {0};
	struct vr_case *c = NULL;
	struct vr_model *m = NULL;
	struct vr_modal *modes = NULL;
	struct vr_harmonic *h = NULL;
	struct vr_ref_result *ref = NULL;
	struct vr_sweep *sw = NULL;
	struct vr_transient *tr = NULL;
	struct vr_measures *ms = NULL;
	if (vr_case_parse("fuzz.yaml", data, size, &c, &d))
		goto done;
	if (vr_model_assemble(c, &m, &d) || c->n > FUZZ_MAX_DOF)
		goto done;
	if (vr_modal_solve_lowest(c->n, m->M, m->K, c->modes, &modes, &d))
		goto done;
	const double *loads[2] = {c->force_re, c->force_im};
	if (c->modes && vr_modal_augment(modes, m->M, m->K, loads, 2, &d))
		goto done;
	if (vr_response_harmonic(c->n, m->M, m->K, m->physical_damping ? m->C : NULL, modes, c->zeta,
				 m->f_re, m->f_im, c->omega, &h, &d))
		goto done;
	struct vr_results r = {c, m, modes, h, NULL, NULL, NULL, NULL, NULL, 0};
	vr_reference_compare(&r, &ref, &d);
	/* the optional analyses on small grids, with the case's own settings */
	double grid[64];
	for (size_t i = 0; i < 64; i++)
		grid[i] = c->omega * (0.1 + 0.05 * (double)i);
	struct vr_forcing f = {c->force_re, c->force_im, c->base_given ? m->k_ground : NULL, m->c_ground,
			       c->base_amp, 0};
	vr_sweep_run(c->n, m->M, m->K, m->physical_damping ? m->C : NULL, modes, c->zeta, &f, grid, 64, NULL, NULL, NULL, &sw, &d);
	vr_transient_run(c->n, m->M, m->K, m->physical_damping ? m->C : NULL, modes, c->zeta, m->f_re, m->f_im, h,
			      20 * 2 * M_PI / c->omega, 256, !m->physical_damping, NULL, &tr, &d);
	vr_measures_compute(c, m, modes, h, h->largest, &ms, &d);
	/* every reported number must be finite */
	for (size_t j = 0; j < c->n; j++)
		if (!(h->amp[j] >= 0) || h->amp[j] > 1e300)
			abort();
done:
	vr_sweep_free(sw);
	vr_transient_free(tr);
	vr_measures_free(ms);
	vr_ref_result_free(ref);
	vr_harmonic_free(h);
	vr_modal_free(modes);
	vr_model_free(m);
	vr_case_free(c);
	return 0;
}
