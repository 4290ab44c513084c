/* reference — the comparison rules; see reference.h for the contract. */
#include "reference.h"
#include "format.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "modal.h"
#include "results.h"
#include "model.h"

const char *vr_ref_status_name(enum vr_ref_status s)
{
	static const char *const names[] = {"ok", "mismatch", "not comparable"};
	return (size_t)s < 3 ? names[s] : "?";
}

void vr_ref_result_free(struct vr_ref_result *res)
{
	if (!res)
		return;
	free(res->rows);
	free(res);
}

static double rel(double e, double c)
{
	double scale = fabs(c) > 0 ? fabs(c) : fabs(e);
	return scale > 0 ? fabs(e - c) / scale : 0;
}

/* A mismatch that is a power of ten off reads as a misprint. */
static void misprint(struct vr_ref_row *w)
{
	if (w->computed == 0 || w->expected == 0 || w->expected * w->computed < 0)
		return;
	double k = round(log10(w->expected / w->computed));
	if (k == 0 || fabs(k) > 3)
		return;
	double fixed = w->expected / pow(10, k);
	if (rel(fixed, w->computed) <= fmax(w->tolerance, 5e-3)) {
		w->why |= VR_WHY_MISPRINT;
		w->exponent = (int)k;
		w->corrected = fixed;
	}
}

static double principal(double a) /* the branch atan gives: (-pi/2, pi/2] */
{
	a = vr_wrap_pi(a);
	if (a > M_PI / 2)
		a -= M_PI;
	else if (a <= -M_PI / 2)
		a += M_PI;
	return a;
}

static double angle_error(double e, double c)
{
	double d = fabs(vr_wrap_pi(e - c));
	return fabs(c) > 1e-3 ? d / fabs(c) : d;
}

/* Phases: wrap-around first, then the usual ways a printed lag goes wrong. */
static void phase(struct vr_ref_row *w, double c)
{
	static const struct {
		double scale; /* printed value times this = radians */
		bool branch;  /* compare with the principal-branch lag */
		double sign;  /* lead instead of lag */
	} ways[VR_PHASE_WAYS] = {
		[VR_PHASE_DEGREES] = {M_PI / 180, false, 1},
		[VR_PHASE_BRANCH] = {1, true, 1},
		[VR_PHASE_DEGREES_BRANCH] = {M_PI / 180, true, 1},
		[VR_PHASE_LEAD] = {1, false, -1},
		[VR_PHASE_DEGREES_LEAD] = {M_PI / 180, false, -1},
		[VR_PHASE_DEGREES_BRANCH_LEAD] = {M_PI / 180, true, -1},
	};
	w->computed = c;
	w->rel_error = angle_error(w->expected, c);
	w->status = w->rel_error <= w->tolerance ? VR_REF_OK : VR_REF_MISMATCH;
	if (w->status == VR_REF_OK)
		return;
	size_t best = 0;
	double be = (double)INFINITY;
	for (size_t i = 0; i < VR_PHASE_WAYS; i++) {
		double cc = ways[i].branch ? principal(c) : c;
		double e = ways[i].sign * w->expected * ways[i].scale;
		double er = angle_error(e, cc);
		if (er < be) {
			be = er;
			best = i;
		}
	}
	if (be <= fmax(w->tolerance, 0.05)) {
		double cc = ways[best].branch ? principal(c) : c;
		w->why |= VR_WHY_PHASE;
		w->way = (enum vr_phase_way)best;
		w->converted = ways[best].scale == 1 ? cc : cc * 180 / M_PI * ways[best].sign;
		w->off = be;
	}
}

struct rows {
	struct vr_ref_row *v;
	size_t n, cap;
};

static struct vr_ref_row *push(struct rows *rs)
{
	if (rs->n == rs->cap) {
		size_t cap = rs->cap ? 2 * rs->cap : 32;
		struct vr_ref_row *nv = realloc(rs->v, cap * sizeof *nv);
		if (!nv)
			return NULL;
		rs->v = nv;
		rs->cap = cap;
	}
	struct vr_ref_row *w = &rs->v[rs->n++];
	memset(w, 0, sizeof *w);
	return w;
}

/* The sign that maps our mode k onto the source's: the sign of the
 * correlation of the printed and computed shapes (0 when none printed). */
static double mode_sign(const struct vr_results *r, size_t k)
{
	const struct vr_reference *ref = &r->c->ref;
	size_t n = r->c->n;
	double s = 0;
	for (size_t i = 0; i < ref->nvalues; i++) {
		const struct vr_refvalue *v = &ref->values[i];
		if (v->quantity == VR_Q_MODE_SHAPE && v->mode == k)
			s += v->value * r->modes->phi[k * n + v->dof];
	}
	return s > 0 ? 1 : s < 0 ? -1 : 0;
}

static const double *matrix_of(const struct vr_results *r, enum vr_quantity q)
{
	return q == VR_Q_MASS ? r->model->M : q == VR_Q_STIFFNESS ? r->model->K : r->model->C;
}

static void finish(struct vr_ref_row *w)
{
	if (w->status == VR_REF_NOT_COMPARABLE)
		return;
	w->rel_error = fabs(w->computed) >= w->floor || w->floor == 0 ? rel(w->expected, w->computed)
								      : fabs(w->expected - w->computed) / w->floor;
	w->status = w->rel_error <= w->tolerance ? VR_REF_OK : VR_REF_MISMATCH;
	if (w->status == VR_REF_MISMATCH)
		misprint(w);
}

/* A mode's shape entry, modal force or modal amplitude into w, up to the
 * mode's sign; false when w is complete (a degenerate mode's value, which
 * no printed basis pins down). */
static bool modal_value(const struct vr_results *r, const struct vr_refvalue *v, struct vr_ref_row *w)
{
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	size_t n = r->c->n, k = v->mode, gs = vr_modal_group_size(m, m->group[k]);
	w->has_mode = true;
	w->has_dof = v->quantity == VR_Q_MODE_SHAPE;
	if (w->has_dof)
		snprintf(w->item, sizeof w->item, "mode %zu, %s", k + 1, r->c->names[v->dof]);
	else
		snprintf(w->item, sizeof w->item, "mode %zu", k + 1);
	double our = v->quantity == VR_Q_MODE_SHAPE    ? m->phi[k * n + v->dof]
		     : v->quantity == VR_Q_MODAL_FORCE ? h->modal_force[k]
						       : h->modal_amp[k];
	if (gs > 1) {
		w->computed = our;
		w->status = VR_REF_NOT_COMPARABLE;
		w->rel_error = -1;
		w->why |= VR_WHY_DEGENERATE;
		w->first = m->group[k];
		w->last = m->group[k] + gs - 1;
		return false;
	}
	double sm = mode_sign(r, k);
	if (v->quantity == VR_Q_MODE_SHAPE) {
		/* one sign for the whole printed mode: a single entry of the
		 * wrong sign is then a real mismatch */
		double big = 0;
		for (size_t i = 0; i < n; i++)
			big = fmax(big, fabs(m->phi[k * n + i]));
		w->floor = 1e-3 * big;
		w->computed = (sm < 0 ? -1 : 1) * our;
		if (sm < 0)
			w->why |= VR_WHY_SIGN;
		return true;
	}
	/* Q and q: up to sign, value by value; say when the printed sign
	 * contradicts the printed mode shape */
	double s = v->value * our < 0 ? -1 : 1;
	w->computed = s * our;
	if (s < 0)
		w->why |= VR_WHY_SIGN;
	if (sm != 0 && sm != s)
		w->why |= VR_WHY_CONTRADICTS;
	return true;
}

/* A diagonal stiffness that mismatches but equals the sum of all the
 * springs: say so (the source summed every spring, not the DOF's own). */
static void spring_sum(const struct vr_case *c, struct vr_ref_row *w)
{
	if (!(w->status == VR_REF_MISMATCH && w->quantity == VR_Q_STIFFNESS && w->row == w->col &&
	      c->form == VR_FORM_TOPOLOGY && !w->why))
		return;
	double all = 0, own = 0;
	for (size_t i = 0; i < c->nsprings; i++) {
		all += c->springs[i].stiffness;
		if (c->springs[i].a == w->row || c->springs[i].b == w->row)
			own += c->springs[i].stiffness;
	}
	if (rel(w->expected, all) <= w->tolerance) {
		w->why |= VR_WHY_SPRING_SUM;
		w->spring_all = all;
		w->spring_own = own;
	}
}

static void one(const struct vr_results *r, const struct vr_refvalue *v, struct vr_ref_row *w)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	size_t n = c->n, k = v->mode;
	w->quantity = v->quantity;
	w->src = v;
	w->expected = v->value;
	w->tolerance = v->tolerance;
	w->mode = v->mode;
	w->dof = v->dof;
	w->row = v->row;
	w->col = v->col;
	switch (v->quantity) {
	case VR_Q_NATURAL_FREQUENCY:
	case VR_Q_FREQUENCY_HZ:
		w->has_mode = true;
		w->computed = m->omega[k] / (v->quantity == VR_Q_FREQUENCY_HZ ? 2 * M_PI : 1);
		snprintf(w->item, sizeof w->item, "mode %zu", k + 1);
		break;
	case VR_Q_MODE_SHAPE:
	case VR_Q_MODAL_FORCE:
	case VR_Q_MODAL_AMPLITUDE:
		if (!modal_value(r, v, w))
			return;
		break;
	case VR_Q_MODAL_PHASE:
		w->has_mode = true;
		snprintf(w->item, sizeof w->item, "mode %zu", k + 1);
		phase(w, h->modal_phase[k]);
		return;
	case VR_Q_AMPLITUDE:
		w->has_dof = true;
		snprintf(w->item, sizeof w->item, "%s", c->names[v->dof]);
		w->computed = h->amp[v->dof];
		break;
	case VR_Q_PHASE:
		w->has_dof = true;
		snprintf(w->item, sizeof w->item, "%s", c->names[v->dof]);
		phase(w, h->phase[v->dof]);
		return;
	case VR_Q_MASS:
	case VR_Q_STIFFNESS:
	case VR_Q_DAMPING: {
		static const char sym[] = {[VR_Q_MASS] = 'M', [VR_Q_STIFFNESS] = 'K', [VR_Q_DAMPING] = 'C'};
		w->has_rc = true;
		snprintf(w->item, sizeof w->item, "%c(%zu,%zu)", sym[v->quantity], v->row + 1, v->col + 1);
		const double *A = matrix_of(r, v->quantity); /* NULL: no dashpots, C = 0 */
		w->computed = A ? A[v->row * n + v->col] : 0;
		if (w->computed == 0 && w->expected == 0)
			break;
		if (w->computed == 0) { /* an entry that should be zero: judge against the matrix */
			double big = 0;
			for (size_t i = 0; A && i < n * n; i++)
				big = fmax(big, fabs(A[i]));
			/* an all-zero matrix (no dashpots) has no scale: any printed value is off by 100 % */
			w->rel_error = big > 0 ? fabs(w->expected) / big : 1;
			w->status = w->rel_error <= w->tolerance ? VR_REF_OK : VR_REF_MISMATCH;
			return;
		}
		break;
	}
	case VR_Q_COUNT:
		break;
	}
	finish(w);
	spring_sum(c, w);
}

/* A group invariant that one printed entry, read 10x larger or smaller,
 * would make agree: name that entry (a likely misprint).  e is the printed
 * sum of squares; dof is SIZE_MAX for modal forces and amplitudes. */
static void group_misprint(const struct vr_results *r, struct vr_ref_row *w, enum vr_quantity q, size_t dof, double e)
{
	const struct vr_reference *ref = &r->c->ref;
	double base = rel(w->expected, w->computed);
	for (size_t i = 0; i < ref->nvalues; i++) {
		const struct vr_refvalue *v = &ref->values[i];
		if (v->quantity != q || v->mode < w->first || v->mode > w->last || (dof != SIZE_MAX && v->dof != dof))
			continue;
		for (int up = 0; up < 2; up++) {
			double fixed = up ? v->value * 10 : v->value / 10;
			double err = rel(sqrt(e - v->value * v->value + fixed * fixed), w->computed);
			if (!(err < base / 10 && err <= w->tolerance))
				continue;
			w->why |= VR_WHY_ENTRY_MISPRINT;
			w->entry_mode = v->mode;
			w->entry_value = v->value;
			w->corrected = fixed;
			w->entry_error = err;
			return;
		}
	}
}

/* The sum of squares of the printed values of quantity q over the modes
 * first..first+gs-1 (at dof, for mode shapes; SIZE_MAX otherwise), and the
 * largest of their tolerances; false unless the source printed every one. */
static bool group_printed(const struct vr_reference *ref, enum vr_quantity q, size_t first, size_t gs, size_t dof,
			  double *sumsq, double *tol)
{
	size_t have = 0;
	*sumsq = *tol = 0;
	for (size_t k = first; k < first + gs; k++)
		for (size_t i = 0; i < ref->nvalues; i++) {
			const struct vr_refvalue *v = &ref->values[i];
			if (v->quantity == q && v->mode == k && (dof == SIZE_MAX || v->dof == dof)) {
				*sumsq += v->value * v->value;
				*tol = fmax(*tol, v->tolerance);
				have++;
				break;
			}
		}
	return have == gs;
}

/* A group-invariant row: printed sqrt(sum e^2) against computed sqrt(cc). */
static struct vr_ref_row *group_row(struct rows *rs, enum vr_quantity q, size_t first, size_t gs, double e, double cc,
				    double tol)
{
	struct vr_ref_row *w = push(rs);
	if (!w)
		return NULL;
	w->quantity = q;
	w->group = true;
	w->first = first;
	w->last = first + gs - 1;
	w->expected = sqrt(e);
	w->computed = sqrt(cc);
	w->tolerance = tol;
	return w;
}

/* Invariants of a degenerate group that the source gave in full. */
static enum vr_status groups(const struct vr_results *r, struct rows *rs, struct vr_diag *d)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	const struct vr_reference *ref = &c->ref;
	size_t n = c->n;
	for (size_t g = 0; g < m->count; g++) {
		size_t gs = vr_modal_group_size(m, g);
		if (m->group[g] != g || gs < 2)
			continue;
		/* modal force and amplitude: sqrt(sum over the group) */
		for (int q = VR_Q_MODAL_FORCE; q <= VR_Q_MODAL_AMPLITUDE; q++) {
			double e, cc = 0, tol;
			if (!group_printed(ref, (enum vr_quantity)q, g, gs, SIZE_MAX, &e, &tol))
				continue;
			for (size_t k = g; k < g + gs; k++) {
				double v = q == VR_Q_MODAL_FORCE ? r->h->modal_force[k] : r->h->modal_amp[k];
				cc += v * v;
			}
			struct vr_ref_row *w = group_row(rs, (enum vr_quantity)q, g, gs, e, cc, tol);
			if (!w)
				return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			snprintf(w->item, sizeof w->item, "modes %zu–%zu, √Σ%s²", g + 1, g + gs,
				 q == VR_Q_MODAL_FORCE ? "Q" : "q");
			finish(w);
			w->why |= VR_WHY_INVARIANT;
			group_misprint(r, w, (enum vr_quantity)q, SIZE_MAX, e);
		}
		/* mode shapes: each DOF's participation sqrt(sum_k phi_jk^2) over the group */
		double gmax = 0;
		for (size_t j = 0; j < n; j++) {
			double sq = 0;
			for (size_t k = g; k < g + gs; k++)
				sq += m->phi[k * n + j] * m->phi[k * n + j];
			gmax = fmax(gmax, sqrt(sq));
		}
		for (size_t j = 0; j < n; j++) {
			double e, cc = 0, tol;
			if (!group_printed(ref, VR_Q_MODE_SHAPE, g, gs, j, &e, &tol))
				continue;
			for (size_t k = g; k < g + gs; k++)
				cc += m->phi[k * n + j] * m->phi[k * n + j];
			struct vr_ref_row *w = group_row(rs, VR_Q_MODE_SHAPE, g, gs, e, cc, tol);
			if (!w)
				return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			w->has_dof = true;
			w->dof = j;
			snprintf(w->item, sizeof w->item, "modes %zu–%zu, %s, √Σφ²", g + 1, g + gs, c->names[j]);
			w->floor = 1e-3 * gmax;
			finish(w);
			w->why |= VR_WHY_INVARIANT;
			group_misprint(r, w, VR_Q_MODE_SHAPE, j, e);
		}
	}
	return VR_OK;
}

enum vr_status vr_reference_compare(const struct vr_results *r, struct vr_ref_result **out, struct vr_diag *d)
{
	const struct vr_reference *ref = &r->c->ref;
	*out = NULL;
	if (!ref->nvalues)
		return VR_OK;
	struct rows rs = {0};
	enum vr_status s = VR_OK;
	for (size_t i = 0; i < ref->nvalues; i++) {
		struct vr_ref_row *w = push(&rs);
		if (!w) {
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto fail;
		}
		one(r, &ref->values[i], w);
	}
	if ((s = groups(r, &rs, d)))
		goto fail;
	struct vr_ref_result *res = calloc(1, sizeof *res);
	if (!res) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	res->rows = rs.v;
	res->nrows = rs.n;
	for (size_t i = 0; i < rs.n; i++)
		res->count[rs.v[i].status]++;
	*out = res;
	return VR_OK;
fail:
	free(rs.v);
	return s;
}

bool vr_reference_overlay(const struct vr_case *c, const double *phi_ours, double *amp, double *phase_, double *phi)
{
	size_t n = c->n, have_a = 0, have_p = 0, have_s = 0;
	const struct vr_reference *ref = &c->ref;
	memcpy(phi, phi_ours, n * n * sizeof *phi);
	bool *seen = calloc(n * n + 2 * n, sizeof *seen);
	if (!seen)
		return false;
	for (size_t i = 0; i < ref->nvalues; i++) {
		const struct vr_refvalue *v = &ref->values[i];
		if (v->quantity == VR_Q_MODAL_AMPLITUDE && !seen[n * n + v->mode]) {
			amp[v->mode] = v->value;
			seen[n * n + v->mode] = true;
			have_a++;
		} else if (v->quantity == VR_Q_MODAL_PHASE && !seen[n * n + n + v->mode]) {
			phase_[v->mode] = v->value;
			seen[n * n + n + v->mode] = true;
			have_p++;
		} else if (v->quantity == VR_Q_MODE_SHAPE && !seen[v->mode * n + v->dof]) {
			seen[v->mode * n + v->dof] = true;
			have_s++;
		}
	}
	if (have_s == n * n) /* the source's whole modal matrix, misprints and all */
		for (size_t i = 0; i < ref->nvalues; i++)
			if (ref->values[i].quantity == VR_Q_MODE_SHAPE)
				phi[ref->values[i].mode * n + ref->values[i].dof] = ref->values[i].value;
	free(seen);
	return have_a == n && have_p == n;
}
