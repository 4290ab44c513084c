/* case — the operations of a case's data (struct vr_case); see case.h.
 * Nothing here reads YAML: input/caseload.c builds the case, the solver
 * and the pipeline read it. */
#include "case.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

size_t vr_case_find_dof(const struct vr_case *c, const char *s)
{
	for (size_t i = 0; i < c->n; i++)
		if (!strcmp(c->names[i], s))
			return i;
	for (size_t i = 0; i < c->n; i++)
		if (c->labels[i] && !strcmp(c->labels[i], s))
			return i;
	return SIZE_MAX;
}

enum vr_status vr_case_forcing(struct vr_case *c, struct vr_diag *d)
{
	size_t n = c->n;
	bool unbalance = false;
	for (size_t i = 0; i < c->nforces; i++)
		unbalance |= c->forces[i].unbalance;
	if (unbalance && !c->unb_re &&
	    (!(c->unb_re = calloc(n, sizeof *c->unb_re)) || !(c->unb_im = calloc(n, sizeof *c->unb_im))))
		return vr_fail(d, VR_E_NOMEM, c->path, 0, 0, "out of memory");
	for (size_t j = 0; j < n; j++) {
		c->force_re[j] = c->force_im[j] = 0;
		if (c->unb_re)
			c->unb_re[j] = c->unb_im[j] = 0;
	}
	for (size_t k = 0; k < c->norders; k++) {
		struct vr_order *o = &c->orders[k];
		if (!o->f_re && !(o->f_re = calloc(4 * n, sizeof *o->f_re)))
			return vr_fail(d, VR_E_NOMEM, c->path, 0, 0, "out of memory");
		memset(o->f_re, 0, 4 * n * sizeof *o->f_re);
		o->f_im = o->f_re + n;
		o->u_re = o->f_re + 2 * n;
		o->u_im = o->f_re + 3 * n;
	}
	for (size_t i = 0; i < c->nforces; i++) { /* several on one mass add as phasors */
		const struct vr_force *f = &c->forces[i];
		double *re = f->unbalance ? c->unb_re : c->force_re, *im = f->unbalance ? c->unb_im : c->force_im;
		for (size_t k = 0; f->order != 1 && k < c->norders; k++)
			if (c->orders[k].order == f->order) {
				re = f->unbalance ? c->orders[k].u_re : c->orders[k].f_re;
				im = f->unbalance ? c->orders[k].u_im : c->orders[k].f_im;
			}
		re[f->dof] += f->amp * cos(f->phase);
		im[f->dof] += f->amp * sin(f->phase);
		if (f->rot != VR_GROUND) { /* off a body's centre: its moment about the centre as well */
			re[f->rot] += f->arm * f->amp * cos(f->phase);
			im[f->rot] += f->arm * f->amp * sin(f->phase);
		}
	}
	for (size_t j = 0; j < n; j++) { /* at the running speed, with m e w^2 */
		double fr, fi;
		vr_case_force_at(c, j, c->omega, &fr, &fi);
		c->force_amp[j] = hypot(fr, fi);
		c->force_phase[j] = c->force_amp[j] > 0 ? atan2(fi, fr) : 0;
	}
	return VR_OK;
}

double vr_case_base_peak(const struct vr_case *c)
{
	double p = 0;
	for (size_t s = 0; s < c->nsupports; s++)
		p = fmax(p, hypot(c->supports[s].y_re, c->supports[s].y_im));
	return p;
}

static void free_strings(char **v, size_t n)
{
	if (!v)
		return;
	for (size_t i = 0; i < n; i++)
		free(v[i]);
	free(v);
}

void vr_case_free(struct vr_case *c)
{
	if (!c)
		return;
	free(c->bytes);
	free(c->path);
	free(c->title);
	free(c->description);
	free(c->source);
	char *front[] = {c->front.project, c->front.client,   c->front.author,
			 c->front.checker, c->front.revision, c->front.date};
	for (size_t i = 0; i < 6; i++)
		free(front[i]);
	free_strings(c->names, c->n);
	free_strings(c->labels, c->n);
	free(c->dof_loc);
	free(c->mass);
	free(c->kind);
	free(c->bodies);
	free(c->shown);
	for (size_t i = 0; i < c->nsprings && c->springs; i++)
		free(c->springs[i].name);
	free(c->springs);
	for (size_t i = 0; i < c->nsupports && c->supports; i++) {
		free(c->supports[i].name);
		free(c->supports[i].k);
		free(c->supports[i].c);
	}
	free(c->supports);
	free(c->M);
	free(c->K);
	free(c->C);
	free(c->zeta);
	free(c->x0);
	free(c->v0);
	free(c->force_re);
	free(c->unb_re);
	free(c->unb_im);
	free(c->force_im);
	free(c->force_amp);
	free(c->force_phase);
	free(c->forces);
	for (size_t k = 0; k < c->norders; k++)
		free(c->orders[k].f_re); /* the four arrays are one block */
	free(c->study.parameter);
	free(c->study.values);
	free(c->ref.source);
	for (size_t i = 0; i < c->ref.nvalues && c->ref.values; i++)
		free(c->ref.values[i].note);
	free(c->ref.values);
	free(c);
}
