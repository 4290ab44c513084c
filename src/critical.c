/* critical — critical speeds and the run-up's resonances; see critical.h. */
#include "critical.h"

#include <math.h>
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

/* The largest local maximum of any held series within 12 %
 * of speed w, its speed refined by a parabola through the three points. */
static bool peak_near(const struct vr_sweep *sw, double w, size_t *dof, size_t *at, double *speed)
{
	double best = 0, lo = w / 1.12, hi = w * 1.12; /* a damped peak moves by 1/sqrt(1 - 2 z^2) */
	for (size_t i = 0; i < sw->nkeep; i++)
		for (size_t p = 1; p + 1 < sw->npts; p++) {
			double a = amp_at(sw, p, i);
			if (sw->omega[p] < lo || sw->omega[p] > hi || a <= best || a < amp_at(sw, p - 1, i) ||
			    a < amp_at(sw, p + 1, i))
				continue;
			best = a;
			*dof = i;
			*at = p;
		}
	if (!(best > 0))
		return false;
	double y0 = amp_at(sw, *at - 1, *dof), y1 = best, y2 = amp_at(sw, *at + 1, *dof), den = y0 - 2 * y1 + y2;
	double h = sw->omega[*at + 1] - sw->omega[*at]; /* the run-up's grid is uniform in speed */
	*speed = sw->omega[*at] + (den < 0 ? 0.5 * (y0 - y2) / den * h : 0);
	return true;
}

/* The resonance at critical speed k->speed, read off the run-up. */
static void read_peak(const struct vr_sweep *sw, struct vr_critical *k)
{
	size_t i = 0, p = 0;
	double n1, n2;
	k->in_range = k->speed >= sw->omega[0] && k->speed <= sw->omega[sw->npts - 1];
	if (!k->in_range || !peak_near(sw, k->speed, &i, &p, &k->peak))
		return;
	double level = amp_at(sw, p, i) / sqrt(2.0);
	if (!half_power(sw, i, p, -1, level, &n1) || !half_power(sw, i, p, +1, level, &n2) || !(n2 > n1))
		return;
	k->peaked = true;
	k->dof = sw->keep[i];
	k->n1 = n1;
	k->n2 = n2;
	k->af = k->peak / (n2 - n1);
}

static int by_speed(const void *a, const void *b)
{
	double x = ((const struct vr_critical *)a)->speed, y = ((const struct vr_critical *)b)->speed;
	return (x > y) - (x < y);
}

enum vr_status vr_critical_find(const struct vr_modal *m, const struct vr_sweep *run_up, double operating,
				const double *orders, size_t norders, double margin, struct vr_criticals **out,
				struct vr_diag *d)
{
	size_t elastic = m->count - m->rigid;
	struct vr_criticals *cs = calloc(1, sizeof *cs);
	*out = NULL;
	size_t cap = elastic * norders;
	if (!cs || !(cs->c = calloc(cap ? cap : 1, sizeof *cs->c))) {
		vr_criticals_free(cs);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	cs->margin = margin;
	cs->operating = operating;
	for (size_t o = 0; o < norders; o++)
		for (size_t k = m->rigid; k < m->count; k++) {
			if (k > m->rigid && m->group[k] == m->group[k - 1])
				continue; /* a degenerate group is one critical speed */
			struct vr_critical *c = &cs->c[cs->count++];
			*c = (struct vr_critical){.mode = k,
						  .group = vr_modal_group_size(m, m->group[k]),
						  .order = orders[o],
						  .speed = m->omega[k] / orders[o]};
			if (run_up && orders[o] == 1) /* the run-up drives at the running speed only */
				read_peak(run_up, c);
			double ref = c->peaked ? c->peak : c->speed;
			c->separation = fabs(operating - ref) / ref;
			c->inside = c->separation < margin;
		}
	qsort(cs->c, cs->count, sizeof *cs->c, by_speed);
	*out = cs;
	return VR_OK;
}
