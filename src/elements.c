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

/* Element i at w: the relative motion X_a - X_b of its ends (its support's
 * motion at a grounded end, 0 where the floor stands) and the force it
 * carries, (k + i w c)(X_a - X_b), from the DOF phasors re + i im. */
static void element_at(const struct vr_case *c, size_t i, double w, const double *re, const double *im,
		       double complex *rel, double complex *force)
{
	const struct vr_spring *sp = &c->springs[i];
	double yr = 0, yi = 0;
	if (sp->support != SIZE_MAX)
		vr_case_floor_at(c, sp->support, w, &yr, &yi);
	double complex y = CMPLX(yr, yi), st = 0;
	size_t dof[4];
	double wt[4];
	for (size_t t = 0, nt = vr_case_spring_terms(sp, dof, wt); t < nt; t++) /* a body end's lever included */
		st += wt[t] * CMPLX(re[dof[t]], im[dof[t]]);
	*rel = st + (sp->a == VR_GROUND ? y : 0) - (sp->b == VR_GROUND ? y : 0);
	*force = CMPLX(sp->stiffness, w * sp->damping) * *rel;
}

void vr_elements_floor_force(const struct vr_case *c, double w, const double *re, const double *im, double *tr_re,
			     double *tr_im)
{
	double complex tr = 0;
	for (size_t i = 0; i < c->nsprings; i++) {
		const struct vr_spring *sp = &c->springs[i];
		double complex rel, force;
		if (sp->a != VR_GROUND && sp->b != VR_GROUND)
			continue;
		element_at(c, i, w, re, im, &rel, &force);
		tr += sp->b == VR_GROUND ? force : -force; /* the element pushes the floor with its tension */
	}
	*tr_re = creal(tr);
	*tr_im = cimag(tr);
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
	double complex f = 0;
	el->n = c->nsprings;
	for (size_t i = 0; i < c->nsprings; i++) {
		double complex rel, force;
		element_at(c, i, w, h->re, h->im, &rel, &force);
		el->e[i] = (struct vr_element){creal(rel), cimag(rel), creal(force), cimag(force)};
	}
	vr_elements_floor_force(c, w, h->re, h->im, &el->tr_re, &el->tr_im);
	for (size_t j = 0; j < c->n; j++) {
		double fr, fi;
		vr_case_force_at(c, j, w, &fr, &fi);
		f += CMPLX(fr, fi);
	}
	el->applied = cabs(f);
	*out = el;
	return VR_OK;
}
