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
	free(el->sup);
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

/* A grounded element's kind: that of the DOF at its other end (a body
 * end's translation: a lever makes it no torsional spring). */
static bool grounded(const struct vr_case *c, size_t i, enum vr_kind *kind)
{
	const struct vr_spring *sp = &c->springs[i];
	if (sp->a != VR_GROUND && sp->b != VR_GROUND)
		return false;
	*kind = vr_case_kind(c, sp->a == VR_GROUND ? sp->b : sp->a);
	return true;
}

enum vr_kind vr_elements_floor_kind(const struct vr_case *c)
{
	enum vr_kind k;
	for (size_t i = 0; i < c->nsprings; i++)
		if (grounded(c, i, &k) && k == VR_TRANSLATION)
			return VR_TRANSLATION;
	for (size_t i = 0; i < c->nsprings; i++)
		if (grounded(c, i, &k))
			return VR_ROTATION;
	return VR_TRANSLATION;
}

void vr_elements_floor_force(const struct vr_case *c, enum vr_kind kind, double w, const double *re, const double *im,
			     double *tr_re, double *tr_im)
{
	double complex tr = 0;
	enum vr_kind k;
	for (size_t i = 0; i < c->nsprings; i++) {
		const struct vr_spring *sp = &c->springs[i];
		double complex rel, force;
		if (!grounded(c, i, &k) || k != kind)
			continue;
		element_at(c, i, w, re, im, &rel, &force);
		tr += sp->b == VR_GROUND ? force : -force; /* the element pushes the floor with its tension */
	}
	*tr_re = creal(tr);
	*tr_im = cimag(tr);
}

enum vr_tr_why vr_elements_applied(const struct vr_case *c, double w, enum vr_kind *kind, double *applied)
{
	*applied = 0;
	*kind = VR_TRANSLATION;
	bool any = false, moved = false;
	double complex first = 0, sum = 0;
	for (size_t s = 0; s < c->nsupports; s++)
		moved |= c->supports[s].moved;
	if (moved)
		return VR_TR_BASE;
	for (size_t i = 0; i < c->nforces; i++) {
		const struct vr_force *f = &c->forces[i];
		if (f->order != 1)
			continue;
		double a = f->unbalance ? f->amp * w * w : f->amp;
		double complex p = a * cexp(CMPLX(0, f->phase));
		enum vr_kind k = vr_case_kind(c, f->dof);
		if (!(a > 0))
			continue;
		if (any && k != *kind)
			return VR_TR_KINDS;
		/* one phase: every phasor a positive multiple of the first (a
		 * force of the opposite sign is the same line in antiphase) */
		if (any && (fabs(cimag(p * conj(first))) > 1e-9 * cabs(p) * cabs(first) || creal(p * conj(first)) <= 0))
			return VR_TR_PHASES;
		if (!any)
			first = p;
		any = true;
		*kind = k;
		sum += p;
	}
	if (!any)
		return VR_TR_NO_FORCE;
	*applied = cabs(sum);
	return VR_TR_DEFINED;
}

/* Every grounded element's load into its support, and their total. */
static void floor_loads(const struct vr_case *c, const struct vr_elements *el, struct vr_elements *out)
{
	for (size_t i = 0; i < c->nsprings; i++) {
		const struct vr_spring *sp = &c->springs[i];
		enum vr_kind k;
		if (!grounded(c, i, &k))
			continue;
		double sg = sp->b == VR_GROUND ? 1 : -1, fr = sg * el->e[i].force_re, fi = sg * el->e[i].force_im;
		struct vr_floor_load *s = &out->sup[sp->support == SIZE_MAX ? c->nsupports : sp->support];
		double *re = k == VR_TRANSLATION ? &s->f_re : &s->t_re, *im = k == VR_TRANSLATION ? &s->f_im : &s->t_im;
		*re += fr;
		*im += fi;
		*(k == VR_TRANSLATION ? &out->total.f_re : &out->total.t_re) += fr;
		*(k == VR_TRANSLATION ? &out->total.f_im : &out->total.t_im) += fi;
		*(k == VR_TRANSLATION ? &out->has_force : &out->has_torque) = true;
	}
}

enum vr_status vr_elements_compute(const struct vr_case *c, const struct vr_harmonic *h, struct vr_elements **out,
				   struct vr_diag *d)
{
	*out = NULL;
	if (c->form != VR_FORM_TOPOLOGY)
		return VR_OK;
	struct vr_elements *el = calloc(1, sizeof *el);
	if (!el || !(el->e = calloc(c->nsprings ? c->nsprings : 1, sizeof *el->e)) ||
	    !(el->sup = calloc(c->nsupports + 1, sizeof *el->sup))) {
		vr_elements_free(el);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	double w = h->omega;
	el->n = c->nsprings;
	el->nsup = c->nsupports + 1;
	for (size_t i = 0; i < c->nsprings; i++) {
		double complex rel, force;
		element_at(c, i, w, h->re, h->im, &rel, &force);
		el->e[i] = (struct vr_element){creal(rel), cimag(rel), creal(force), cimag(force)};
	}
	floor_loads(c, el, el);
	el->why = vr_elements_applied(c, w, &el->kind, &el->applied);
	el->ratio = (double)NAN;
	if (el->why == VR_TR_DEFINED && !(el->kind == VR_TRANSLATION ? el->has_force : el->has_torque))
		el->why = VR_TR_NO_GROUND;
	if (el->why == VR_TR_DEFINED)
		el->ratio = el->kind == VR_TRANSLATION ? hypot(el->total.f_re, el->total.f_im) / el->applied
						       : hypot(el->total.t_re, el->total.t_im) / el->applied;
	*out = el;
	return VR_OK;
}
