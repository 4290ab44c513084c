/* critical — critical speeds and the run-up's resonances; see critical.h. */
#include "critical.h"

#include "cplx.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>

void vr_criticals_free(struct vr_criticals *cs)
{
	if (!cs)
		return;
	free(cs->c);
	free(cs);
}

static double amp_at(const struct vr_sweep *sw, size_t p, size_t i)
{
	return sw->amp[p * sw->nkeep + i];
}

/* Where held series i crosses level going away from the peak at p in
 * direction dir (-1, +1), linearly interpolated; false if it turns up
 * again first (another resonance) or the run-up ends. */
static bool half_power(const struct vr_sweep *sw, size_t i, size_t p, int dir, double level, double *at)
{
	for (size_t q = p; dir < 0 ? q > 0 : q + 1 < sw->npts; q = dir < 0 ? q - 1 : q + 1) {
		size_t nq = dir < 0 ? q - 1 : q + 1;
		double a = amp_at(sw, q, i), b = amp_at(sw, nq, i);
		if (b > a)
			return false;
		if (b <= level) {
			double u = (a - level) / (a - b);
			*at = sw->omega[q] + u * (sw->omega[nq] - sw->omega[q]);
			return true;
		}
	}
	return false;
}

/* A local maximum of one held series, and the mode group dominating it. */
struct peak {
	size_t i, p;  /* series and point */
	double speed; /* refined by a parabola through the three points, rad/s */
	size_t mode;  /* first mode of the dominating group, SIZE_MAX: none */
	double share; /* that group's contribution over the sum of all groups' */
};

/* The group whose modal contribution phi_jk q_k at DOF j and speed w is
 * largest (critical.h), and its share; F is n values of workspace. */
static size_t dominant(const struct vr_modal *m, const struct vr_forcing *f, const double *mc, size_t j, double w,
		       double complex *F, double *share)
{
	size_t n = m->n, best = SIZE_MAX;
	for (size_t i = 0; i < n; i++) {
		double re, im;
		vr_forcing_at(f, i, w, &re, &im);
		F[i] = CMPLX(re, im);
	}
	double top = 0, sum = 0;
	double complex g = 0;
	for (size_t k = m->rigid; k < m->count; k++) {
		const double *phi = m->phi + k * n;
		double complex Q = 0;
		for (size_t i = 0; i < n; i++)
			Q += phi[i] * F[i];
		g += phi[j] * Q / CMPLX(m->lambda[k] - w * w, w * mc[k]);
		if (k + 1 < m->count && m->group[k + 1] == m->group[k])
			continue; /* a degenerate group contributes as one */
		double v = cabs(g);
		sum += v;
		if (v > top) {
			top = v;
			best = m->group[k];
		}
		g = 0;
	}
	*share = sum > 0 ? top / sum : 0;
	return best;
}

/* Every local maximum of every held series, each with its dominating
 * group; *np of them (NULL with np 0 when there is no memory). */
static struct peak *peaks_of(const struct vr_sweep *sw, const struct vr_modal *m, const struct vr_forcing *f,
			     const double *mc, size_t *np)
{
	size_t cap = 16, k = 0;
	struct peak *pk = malloc(cap * sizeof *pk);
	double complex *F = malloc(m->n * sizeof *F);
	for (size_t i = 0; pk && F && i < sw->nkeep; i++)
		for (size_t p = 1; p + 1 < sw->npts; p++) {
			double y0 = amp_at(sw, p - 1, i), y1 = amp_at(sw, p, i), y2 = amp_at(sw, p + 1, i);
			if (!(y1 > 0) || y1 < y0 || y1 <= y2)
				continue;
			if (k == cap) {
				struct peak *g = realloc(pk, 2 * cap * sizeof *pk);
				if (!g)
					break;
				pk = g;
				cap *= 2;
			}
			double den = y0 - 2 * y1 + y2, h = sw->omega[p + 1] - sw->omega[p]; /* a uniform grid */
			double w = sw->omega[p] + (den < 0 ? 0.5 * (y0 - y2) / den * h : 0);
			pk[k] = (struct peak){i, p, w, SIZE_MAX, 0};
			pk[k].mode = dominant(m, f, mc, sw->keep[i], w, F, &pk[k].share);
			k++;
		}
	free(F);
	*np = pk ? k : 0;
	return pk;
}

/* Critical k's own peak among the run-up's (the one its mode dominates
 * most), its half-power band; or the mode whose peak lies nearest. */
static void read_peak(const struct vr_sweep *sw, const struct peak *pk, size_t np, struct vr_critical *k)
{
	k->in_range = k->speed >= sw->omega[0] && k->speed <= sw->omega[sw->npts - 1];
	if (!k->in_range)
		return;
	const struct peak *own = NULL, *near = NULL;
	for (size_t q = 0; q < np; q++) {
		const struct peak *p = &pk[q];
		if (p->mode == k->mode && (!own || p->share > own->share))
			own = p;
		if (p->mode != SIZE_MAX && (!near || fabs(p->speed - k->speed) < fabs(near->speed - k->speed)))
			near = p;
	}
	if (!own) {
		k->merged_with = near ? near->mode : SIZE_MAX;
		return;
	}
	k->peaked = true;
	k->dof = sw->keep[own->i];
	k->peak = own->speed;
	double n1, n2, level = amp_at(sw, own->p, own->i) / sqrt(2.0);
	if (!half_power(sw, own->i, own->p, -1, level, &n1) || !half_power(sw, own->i, own->p, +1, level, &n2) ||
	    !(n2 > n1))
		return;
	k->banded = true;
	k->n1 = n1;
	k->n2 = n2;
	k->af = k->peak / (n2 - n1);
}

static int by_speed(const void *a, const void *b)
{
	double x = ((const struct vr_critical *)a)->speed, y = ((const struct vr_critical *)b)->speed;
	return (x > y) - (x < y);
}

/* Whether the run-up's forcing is unbalance alone. */
static bool unbalance_only(const struct vr_forcing *f, size_t n)
{
	bool any = false;
	for (size_t j = 0; j < n; j++) {
		if (f->f_re[j] != 0 || f->f_im[j] != 0 ||
		    (f->gk_re && (f->gk_re[j] != 0 || f->gk_im[j] != 0 || f->gc_re[j] != 0 || f->gc_im[j] != 0)))
			return false;
		any |= f->u_re && (f->u_re[j] != 0 || f->u_im[j] != 0);
	}
	return any;
}

enum vr_status vr_critical_find(const struct vr_modal *m, const struct vr_sweep *run_up, const struct vr_forcing *f,
				const double *modal_c, double operating, const double *orders, size_t norders,
				double margin, struct vr_criticals **out, struct vr_diag *d)
{
	size_t elastic = m->count - m->rigid, np = 0;
	struct vr_criticals *cs = calloc(1, sizeof *cs);
	*out = NULL;
	size_t cap = elastic * norders;
	struct peak *pk = run_up ? peaks_of(run_up, m, f, modal_c, &np) : NULL;
	if (!cs || !(cs->c = calloc(cap ? cap : 1, sizeof *cs->c)) || (run_up && !pk)) {
		free(pk);
		vr_criticals_free(cs);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	cs->margin = margin;
	cs->operating = operating;
	cs->unbalance = unbalance_only(f, m->n);
	for (size_t o = 0; o < norders; o++)
		for (size_t k = m->rigid; k < m->count; k++) {
			if (k > m->rigid && m->group[k] == m->group[k - 1])
				continue; /* a degenerate group is one critical speed */
			struct vr_critical *c = &cs->c[cs->count++];
			*c = (struct vr_critical){.mode = k,
						  .group = vr_modal_group_size(m, m->group[k]),
						  .order = orders[o],
						  .speed = m->omega[k] / orders[o],
						  .merged_with = SIZE_MAX};
			if (run_up && orders[o] == 1) /* the run-up drives at the running speed only */
				read_peak(run_up, pk, np, c);
			c->separation = vr_critical_separation(operating, c->speed);
			c->inside = fabs(c->separation) < margin;
		}
	free(pk);
	qsort(cs->c, cs->count, sizeof *cs->c, by_speed);
	*out = cs;
	return VR_OK;
}
