/* participation — participation factors and effective modal mass (see participation.h). */
#include "participation.h"

#include <math.h>
#include <stdlib.h>

void vr_participation_free(struct vr_participation *p)
{
	if (!p)
		return;
	free(p->factor);
	free(p->mass);
	free(p->fraction);
	free(p->cumulative);
	free(p);
}

enum vr_status vr_participation_compute(size_t n, const double *M, const double *phi, size_t count, const double *r,
					struct vr_participation **out, struct vr_diag *d)
{
	*out = NULL;
	struct vr_participation *p = calloc(1, sizeof *p);
	double *Mr = calloc(n ? n : 1, sizeof *Mr);
	if (!p || !Mr || !(p->factor = calloc(count ? count : 1, sizeof *p->factor)) ||
	    !(p->mass = calloc(count ? count : 1, sizeof *p->mass)) ||
	    !(p->fraction = calloc(count ? count : 1, sizeof *p->fraction)) ||
	    !(p->cumulative = calloc(count ? count : 1, sizeof *p->cumulative))) {
		free(Mr);
		vr_participation_free(p);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	p->count = count;
	for (size_t i = 0; i < n; i++) /* M r, and r' M r; M is symmetric, stored either way */
		for (size_t j = 0; j < n; j++)
			Mr[i] += M[j * n + i] * r[j];
	for (size_t i = 0; i < n; i++)
		p->total += r[i] * Mr[i];
	double sum = 0;
	for (size_t k = 0; k < count; k++) {
		double g = 0;
		for (size_t i = 0; i < n; i++)
			g += phi[k * n + i] * Mr[i];
		p->factor[k] = g;
		p->mass[k] = g * g;
		sum += p->mass[k];
		p->fraction[k] = p->total > 0 ? p->mass[k] / p->total : (double)NAN;
		p->cumulative[k] = p->total > 0 ? sum / p->total : (double)NAN;
	}
	free(Mr);
	*out = p;
	return VR_OK;
}
