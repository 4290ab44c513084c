/* elements — relative motion and force of every spring and dashpot; see
 * elements.h. */
#include "elements.h"

#include "cplx.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

void vr_elements_free(struct vr_elements *el)
{
	if (!el)
		return;
	free(el->e);
	free(el);
}

enum vr_status vr_elements_compute(const struct vr_case *c, const struct vr_harmonic *h, struct vr_elements **out,
				   struct vr_diag *d)
{
	*out = NULL;
	if (c->form != VR_FORM_TOPOLOGY)
		return VR_OK;
	struct vr_elements *el = calloc(1, sizeof *el);
	if (!el || !(el->e = calloc(c->nsprings ? c->nsprings : 1, sizeof *el->e))) {
		vr_elements_free(el);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	double w = h->omega;
	double complex tr = 0, f = 0;
	el->n = c->nsprings;
	for (size_t i = 0; i < c->nsprings; i++) {
		const struct vr_spring *sp = &c->springs[i];
		double yr = 0, yi = 0; /* the floor under it: its support's motion, if it moves */
		if (sp->support != SIZE_MAX)
			vr_case_floor_at(c, sp->support, w, &yr, &yi);
		double complex y = CMPLX(yr, yi);
		double complex xa = sp->a == VR_GROUND ? y : CMPLX(h->re[sp->a], h->im[sp->a]);
		double complex xb = sp->b == VR_GROUND ? y : CMPLX(h->re[sp->b], h->im[sp->b]);
		double complex rel = xa - xb, force = CMPLX(sp->stiffness, w * sp->damping) * rel;
		el->e[i] = (struct vr_element){creal(rel), cimag(rel), creal(force), cimag(force)};
		if (sp->b == VR_GROUND) /* the element pushes the floor with its tension */
			tr += force;
		else if (sp->a == VR_GROUND)
			tr -= force;
	}
	for (size_t j = 0; j < c->n; j++) {
		double fr, fi;
		vr_case_force_at(c, j, w, &fr, &fi);
		f += CMPLX(fr, fi);
	}
	el->tr_re = creal(tr);
	el->tr_im = cimag(tr);
	el->applied = cabs(f);
	*out = el;
	return VR_OK;
}
