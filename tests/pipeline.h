/* Test helper: the main pipeline (case -> model -> modal -> response) for one
 * case file, as main.c wires it, without output. */
#ifndef VR_TEST_PIPELINE_H
#define VR_TEST_PIPELINE_H

#include "case.h"
#include "modal.h"
#include "model.h"
#include "results.h"

struct pipeline {
	struct vr_case *c;
	struct vr_model *model;
	struct vr_modal *modes;
	struct vr_harmonic *h;
	struct vr_results r;
};

static inline enum vr_status pipeline_run(const char *path, struct pipeline *p, struct vr_diag *d)
{
	enum vr_status s;
	*p = (struct pipeline){0};
	if ((s = vr_case_load(path, &p->c, d)) || (s = vr_model_assemble(p->c, &p->model, d)) ||
	    (s = vr_modal_solve(p->c->n, p->model->M, p->model->K, &p->modes, d)) ||
	    (s = vr_response_harmonic(p->c->n, p->model->M, p->model->K,
				      p->model->physical_damping ? p->model->C : NULL, p->modes, p->c->zeta,
				      p->model->f_re, p->model->f_im, p->c->omega, &p->h, d)))
		return s;
	p->r = (struct vr_results){p->c, p->model, p->modes, p->h, NULL, NULL, NULL, NULL, NULL, 0};
	return VR_OK;
}

static inline void pipeline_free(struct pipeline *p)
{
	vr_harmonic_free(p->h);
	vr_modal_free(p->modes);
	vr_model_free(p->model);
	vr_case_free(p->c);
}

#endif
