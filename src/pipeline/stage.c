/* stage — the pipeline's steps up to the steady state, shared by a run and
 * by each point of a parameter study; see stage.h. */
#include "stage.h"
#include "participation.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Locate a numerical error the solver could not: it only saw matrices. */
void vr_stage_locate(struct vr_diag *d, const char *file, struct vr_loc loc)
{
	if (d->status == VR_E_DATA && !d->line) {
		snprintf(d->file, sizeof d->file, "%s", file);
		d->line = loc.line;
		d->col = loc.col;
	}
}

static double gap(const struct vr_case *c, const struct vr_modal *modes, size_t k)
{
	return fabs(c->omega - modes->omega[k]) / modes->omega[k];
}

/* Forcing near natural frequencies: a dense spectrum can put dozens of modes
 * within 2 %, so the three nearest are named (nearest first) and the rest
 * counted. */
static void near_resonance(const struct vr_case *c, const struct vr_modal *modes, struct vr_diag *d)
{
	size_t near = 0, best[3];
	for (size_t k = modes->rigid; k < modes->count; k++) {
		if (gap(c, modes, k) > VR_NEAR_RESONANCE)
			continue;
		/* insert into the three nearest; past them, k falls off the end */
		size_t i = near < 3 ? near : 3;
		near++;
		for (; i > 0 && gap(c, modes, k) < gap(c, modes, best[i - 1]); i--)
			if (i < 3)
				best[i] = best[i - 1];
		if (i < 3)
			best[i] = k;
	}
	for (size_t i = 0; i < near && i < 3; i++)
		vr_warn(d, c->path, c->loc_speed.line, c->loc_speed.col,
			"forcing at %.6g rad/s is within %.2g %% of natural frequency %.6g rad/s (mode %zu): "
			"the response is limited by damping alone",
			c->omega, gap(c, modes, best[i]) * 100, modes->omega[best[i]], best[i] + 1);
	if (near > 3)
		vr_warn(d, c->path, c->loc_speed.line, c->loc_speed.col,
			"forcing is within %.2g %% of %zu more natural frequencies", VR_NEAR_RESONANCE * 100, near - 3);
}

/* With the lowest modes only: those left out must lie well above the
 * forcing, and together carry little of the response (the residual). */
static void truncation(const struct vr_case *c, const struct vr_modal *modes, const struct vr_harmonic *h,
		       struct vr_diag *d)
{
	if (modes->count == c->n)
		return;
	if (c->n <= VR_DIRECT_MAX) /* small enough for the exact solve it would otherwise get */
		vr_warn(d, c->path, c->loc_modes.line, c->loc_modes.col,
			"analysis.modes %zu of %zu: the response is the modal sum of the lowest %zu (residual %.2g "
			"%%), "
			"not the exact solve a model of %zu DOFs gets without it",
			modes->count, c->n, modes->count, 100 * h->residual, c->n);
	if (modes->omega[modes->count - 1] < 1.5 * c->omega)
		vr_warn(d, c->path, c->loc_modes.line, c->loc_modes.col,
			"the highest of the %zu modes solved, %.6g rad/s, is below 1.5 times the forcing at %.6g "
			"rad/s: "
			"the modal response misses modes that matter (expected more modes)",
			modes->count, modes->omega[modes->count - 1], c->omega);
	if (h->residual > VR_TRUNCATION_WARN)
		vr_warn(d, c->path, c->loc_modes.line, c->loc_modes.col,
			"the lowest %zu modes leave %.2g %% of the force unbalanced (residual of (K - w^2 M + i w C)X "
			"= F): "
			"the modes left out carry much of the response (expected more modes)",
			modes->count, 100 * h->residual);
}

/* Rayleigh damping as the modal ratios of the modes just solved, its
 * coefficients first fitted to two modes' ratios when the case asks. */
enum vr_status vr_stage_rayleigh(struct vr_run *run, struct vr_diag *d)
{
	struct vr_case *c = run->c;
	struct vr_rayleigh *ry = &c->rayleigh;
	const struct vr_modal *m = run->modes;
	if (!ry->on)
		return VR_OK;
	if (ry->fit && ry->mode[1] >= m->count)
		return vr_fail(d, VR_E_DATA, c->path, ry->loc.line, ry->loc.col,
			       "rayleigh fit names mode %zu, but analysis.modes solves only the lowest %zu (expected "
			       "modes: %zu or more)",
			       ry->mode[1] + 1, m->count, ry->mode[1] + 1);
	if (ry->fit && ry->mode[0] < m->rigid)
		return vr_fail(d, VR_E_DATA, c->path, ry->loc.line, ry->loc.col,
			       "rayleigh fit names mode %zu, a rigid-body mode (expected elastic modes, from %zu on)",
			       ry->mode[0] + 1, m->rigid + 1);
	if (ry->fit) {
		size_t i = ry->mode[0], j = ry->mode[1];
		vr_modal_rayleigh_fit(m->omega[i], m->omega[j], ry->ratio[0], ry->ratio[1], &ry->alpha, &ry->beta);
		if (ry->alpha < 0 || ry->beta < 0 || !(m->omega[j] > m->omega[i]))
			return vr_fail(
				d, VR_E_DATA, c->path, ry->loc.line, ry->loc.col,
				"ratios %g at mode %zu and %g at mode %zu need alpha = %.4g, beta = %.4g (expected "
				"ratios a Rayleigh damping can meet: the second over the first between %.4g and "
				"%.4g, at distinct frequencies)",
				ry->ratio[0], i + 1, ry->ratio[1], j + 1, ry->alpha, ry->beta,
				m->omega[i] / m->omega[j], m->omega[j] / m->omega[i]);
	}
	vr_modal_rayleigh(m->omega, m->basis < c->n ? m->basis : c->n, m->rigid, ry->alpha, ry->beta,
			  c->zeta); /* the residual vectors too */
	if (m->rigid && ry->alpha > 0)
		vr_warn(d, c->path, ry->loc.line, ry->loc.col,
			"rayleigh alpha would damp the %zu rigid-body mode%s; as modal damping it leaves %s undamped",
			m->rigid, m->rigid > 1 ? "s" : "", m->rigid > 1 ? "them" : "it");
	return VR_OK;
}

/* Floor motion under modal or Rayleigh damping: that damping acts on the
 * motion relative to the supports (response.h), so the floor's push gains
 * C_m x_s and the forces at the running speed are formed again. */
enum vr_status vr_stage_floor(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	struct vr_model *m = run->model;
	bool damped = false;
	for (size_t k = 0; k < run->modes->basis; k++)
		damped |= c->zeta[k] > 0;
	if (!m->gk_re || !damped)
		return VR_OK;
	enum vr_status s =
		vr_response_floor_relative(c->n, m->M, run->modes, c->zeta, m->gk_re, m->gk_im, m->gc_re, m->gc_im, d);
	if (!s)
		vr_model_forces_at(m, c, c->omega, m->f_re, m->f_im);
	return s;
}

/* The modes: all, or the lowest ones with what they miss of each load's
 * static deflection (the applied forces, and the floor's push when the
 * floor moves). */
enum vr_status vr_stage_modes(struct vr_run *run, struct vr_diag *d)
{
	struct vr_case *c = run->c;
	struct vr_model *m = run->model;
	enum vr_status s = vr_modal_solve_lowest(c->n, m->M, m->K, c->modes, &run->modes, d);
	if (s) {
		vr_stage_locate(d, c->path, c->form == VR_FORM_MATRICES ? c->loc_K : c->dof_loc[0]);
		return s;
	}
	if (!c->modes)
		return VR_OK;
	const double *cand[8] = {c->force_re, c->force_im, m->gk_re,  m->gk_im,
				 m->gc_re,    m->gc_im,	   c->unb_re, c->unb_im},
		     *loads[8];
	size_t nl = 0;
	for (size_t l = 0; l < 8; l++) {
		bool any = false;
		for (size_t j = 0; cand[l] && j < c->n; j++)
			any |= cand[l][j] != 0;
		if (any)
			loads[nl++] = cand[l];
	}
	return vr_modal_augment(run->modes, m->M, m->K, loads, nl, d);
}

/* The steady state of each other forcing order, each exact at its own
 * frequency, and the peak of them all together. */
static enum vr_status other_orders(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	const struct vr_model *m = run->model;
	size_t n = c->n;
	if (!c->norders)
		return VR_OK;
	enum vr_status s = VR_OK;
	if (!(run->order_force = calloc(2 * n * c->norders, sizeof *run->order_force)) ||
	    !(run->peak = calloc(n, sizeof *run->peak)) || !(run->p2p = calloc(n, sizeof *run->p2p)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	for (size_t k = 0; !s && k < c->norders; k++) {
		const struct vr_order *o = &c->orders[k];
		double w = o->order * c->omega, *fr = run->order_force + 2 * n * k;
		for (size_t j = 0; j < n; j++) { /* an unbalance pushes with m e w^2 at its own frequency */
			fr[j] = o->f_re[j] + o->u_re[j] * w * w;
			fr[n + j] = o->f_im[j] + o->u_im[j] * w * w;
		}
		s = vr_response_harmonic(n, m->M, m->K, m->physical_damping ? m->C : NULL, run->modes, c->zeta, fr,
					 fr + n, w, &run->oh[k], d);
	}
	if (s) {
		vr_stage_locate(d, c->path, c->loc_speed);
		return s;
	}
	vr_harmonic_peaks(run->h, (const struct vr_harmonic *const *)run->oh, c->norders, c->t_start, c->t_end,
			  run->peak, run->p2p);
	return VR_OK;
}

/* The steady state at the operating point and what is read from it. */
enum vr_status vr_stage_forced(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	const struct vr_model *m = run->model;
	const double *Cp = m->physical_damping ? m->C : NULL;
	enum vr_status s =
		vr_response_harmonic(c->n, m->M, m->K, Cp, run->modes, c->zeta, m->f_re, m->f_im, c->omega, &run->h, d);
	if (s) {
		vr_stage_locate(d, c->path, c->loc_speed);
		return s;
	}
	near_resonance(c, run->modes, d);
	truncation(c, run->modes, run->h, d);
	const struct vr_harmonic *h = run->h;
	if (h->residual > VR_RESIDUAL_LIMIT && run->modes->count == c->n)
		vr_warn(d, c->path, c->loc_speed.line, c->loc_speed.col,
			h->backward > VR_BACKWARD_LIMIT
				? "the steady state leaves %.2g of the force unbalanced (|ZX - F|/|F|; backward error "
				  "%.2g, "
				  "after iterative refinement): it is not the model's answer to the digits shown "
				  "(expected "
				  "a better-conditioned model: stiffnesses and masses of like scale)"
				: "the steady state's residual |ZX - F|/|F| is %.2g, but its backward error is %.2g: "
				  "the "
				  "answer is exact for the data to round-off, and the residual is the round-off of "
				  "forming "
				  "Z X from entries of very different sizes",
			h->residual, h->backward);
	if ((s = other_orders(run, d)))
		return s;
	return vr_elements_compute(c, run->h, &run->elements, d);
}

/* Participation factors and effective modal masses for a unit motion of
 * the supports along the axis: 1 on every translation (a rigid body's by
 * its centre's), 0 on rotations; and a warning when the modes a modal sum
 * uses hold less than 90 % of the mass the supports move. */
enum vr_status vr_stage_participation(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	const struct vr_modal *m = run->modes;
	double *r = malloc(c->n * sizeof *r);
	if (!r)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	for (size_t i = 0; i < c->n; i++)
		r[i] = vr_case_kind(c, i) == VR_TRANSLATION;
	enum vr_status s = vr_participation_compute(c->n, run->model->M, m->phi, m->count, r, &run->participation, d);
	free(r);
	const struct vr_participation *p = run->participation;
	if (!s && m->count < c->n && p->total > 0 && p->cumulative[m->count - 1] < 0.9) {
		char which[48] = "mode holds";
		if (m->count > 1)
			snprintf(which, sizeof which, "%zu modes hold", m->count);
		vr_warn(d, c->path, c->loc_modes.line, c->loc_modes.col,
			"the lowest %s %.1f %% of the mass the supports move: a modal sum misses the rest (ASCE 7 "
			"sec. 12.9.1 asks for 90 %%; more modes)",
			which, p->cumulative[m->count - 1] * 100);
	}
	return s;
}
