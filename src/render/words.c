/* words — the few phrases that the report's prose and its tables both
 * use; see words.h. */
#include "words.h"

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "format.h"

size_t vr_words_nearest_mode(const struct vr_results *r)
{
	const struct vr_modal *m = r->modes;
	size_t best = m->rigid < m->count ? m->rigid : 0;
	for (size_t k = m->rigid; r->h && k < m->count; k++)
		if (fabs(m->omega[k] - r->h->omega) < fabs(m->omega[best] - r->h->omega))
			best = k;
	return best;
}

/* A displacement of DOF j with its unit: "34.77 µm", "1.2 mrad", "0.0235 in". */
void vr_words_length(const struct vr_results *r, size_t j, char *buf, size_t size, double v)
{
	vr_units_text(r->c->shown, vr_case_dim(r->c, j, VR_DIM_LENGTH), v, 4, buf, size);
}

void vr_words_zeta(const struct vr_results *r, char *buf, size_t size)
{
	const struct vr_case *c = r->c;
	if (c->rayleigh.on) {
		char al[48], be[48];
		vr_format_num(al, sizeof al, c->rayleigh.alpha, 0, -4);
		vr_format_num(be, sizeof be, c->rayleigh.beta, 0, -4);
		snprintf(buf, size, "α/(2ω) + βω/2 (Rayleigh: α = %s 1/s, β = %s s)", al, be);
		return;
	}
	bool same = true;
	for (size_t k = 1; k < c->n; k++)
		same &= c->zeta[k] == c->zeta[0];
	if (same)
		vr_format_num(buf, size, c->zeta[0], 0, -3);
	else
		snprintf(buf, size, "per mode (see the modal table)");
}

void vr_words_speed(const struct vr_results *r, char *buf, size_t size)
{
	bool rpm = r->c->speed_kind == VR_SPEED_RPM;
	vr_format_num(buf, size, r->h->omega * (rpm ? 60 : 1) / (2 * M_PI), 0, -5);
	size_t len = strlen(buf);
	snprintf(buf + len, size > len ? size - len : 0, " %s", rpm ? "rpm" : "Hz");
}
