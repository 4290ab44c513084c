/* figkit — what every figure module shares; see figkit.h. */
#include "figkit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "format.h"
#include "modal.h"
#include "response.h"

/* Returns where the legend ends. */
double vr_figkit_legend_at(cairo_t *cr, const struct vr_fonts *f, double x, double y, const char *const *names,
			   const size_t *styles, size_t count)
{
	for (size_t i = 0; i < count; i++) {
		double w;
		vr_plot_style(cr, styles[i], 1.3);
		cairo_move_to(cr, x, y);
		cairo_line_to(cr, x + 18, y);
		cairo_stroke(cr);
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		vr_plot_text(cr, f, f->small, false, x + 22, y, VR_LEFT, VR_MIDDLE, 0, names[i]);
		vr_plot_text_size(cr, f, f->small, false, 0, names[i], &w, NULL);
		x += 22 + w + 14;
	}
	cairo_set_dash(cr, NULL, 0, 0);
	return x - 14;
}

void vr_figkit_dof_name(const struct vr_results *r, size_t j, char *buf, size_t size)
{
	char esc[256], sub[64];
	vr_format_escape(esc, sizeof esc, r->c->labels[j]);
	vr_format_subscript(sub, sizeof sub, vr_results_coord(r, j), j + 1);
	snprintf(buf, size, "%s (%s)", esc, sub);
}

void vr_figkit_exploded_pair(const struct vr_results *r, size_t pair[2])
{
	const struct vr_harmonic *h = r->h;
	size_t n = r->c->n;
	if (r->c->exploded_given) {
		pair[0] = r->c->exploded[0];
		pair[1] = r->c->exploded[1];
		return;
	}
	size_t a = h->largest, b = a == 0 && n > 1 ? 1 : 0;
	for (size_t j = 0; j < n; j++)
		if (j != a && h->amp[j] > h->amp[b])
			b = j;
	if (n < 2)
		b = a;
	pair[0] = a < b ? a : b;
	pair[1] = a < b ? b : a;
}

/* The DOFs shown when there are too many for one page: the largest responders. */
size_t vr_figkit_shown_dofs(const struct vr_results *r, size_t *idx, size_t max)
{
	return vr_response_largest_in_order(r->h, max, idx);
}

/* The line style (colour and dash) of DOF j in every figure of a report:
 * its rank by steady amplitude (a free vibration's peak when there is no
 * steady state), so the largest responder is always the first colour and a
 * mass never changes colour between figures. */
size_t vr_figkit_dof_style(const struct vr_results *r, size_t j)
{
	const double *a = r->h ? r->h->amp : r->transient ? r->transient->peak : NULL;
	size_t rank = 0;
	if (!a)
		return j;
	for (size_t i = 0; i < r->c->n; i++)
		rank += a[i] > a[j] || (a[i] == a[j] && i < j);
	return rank;
}

void vr_figkit_footnote(cairo_t *cr, const struct vr_fonts *f, double w, double y, const char *text)
{
	cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
	vr_plot_text(cr, f, f->small, false, 0, y, VR_LEFT, VR_BOTTOM, w, text);
}

/* Height a footnote takes across width w, plus the gap above it. */
double vr_figkit_footnote_room(cairo_t *cr, const struct vr_fonts *f, double w, const char *text)
{
	double h;
	vr_plot_text_size(cr, f, f->small, false, w, text, NULL, &h);
	return h + 10;
}

/* The DOFs a multi-series plot shows, largest response at the operating
 * point first, and where each is among the analysis's held DOFs (at). */
size_t vr_figkit_series_dofs(const struct vr_results *r, const size_t *keep, size_t nkeep, size_t *idx, size_t *at)
{
	size_t cand[VR_FIGKIT_SERIES], k = vr_response_largest(r->h, VR_FIGKIT_SERIES, cand), n = 0;
	for (size_t i = 0; i < k; i++)
		if (vr_sweep_held(keep, nkeep, cand[i], &at[n]))
			idx[n++] = cand[i];
	return n;
}

void vr_figkit_legend(cairo_t *cr, const struct vr_fonts *f, double y, const char *const *names, const size_t *styles,
		      size_t k)
{
	vr_figkit_legend_at(cr, f, 0, y, names, styles, k);
}

void vr_figkit_series_legend(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const size_t *idx,
			     size_t k, double y)
{
	char names[VR_FIGKIT_SERIES][64];
	const char *ptr[VR_FIGKIT_SERIES];
	size_t styles[VR_FIGKIT_SERIES];
	for (size_t i = 0; i < k; i++) {
		char esc[64];
		vr_format_escape(esc, sizeof esc, r->c->labels[idx[i]]);
		snprintf(names[i], sizeof names[i], "%s", esc);
		ptr[i] = names[i];
		styles[i] = vr_figkit_dof_style(r, idx[i]);
	}
	vr_figkit_legend_at(cr, f, 0, y, ptr, styles, k);
}

/* The same with the label in text row `row` below the top edge (0, 1, ...). */
void vr_figkit_marker(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double x, const char *label,
		      bool strong, int row)
{
	double px, py;
	vr_plot_map(a, x, a->yt.lo, &px, &py);
	if (px < a->x || px > a->x + a->w)
		return;
	cairo_save(cr);
	if (strong) { /* the operating point: neutral, no series has this colour */
		cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
		cairo_set_line_width(cr, 1.1);
	} else {
		cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
		cairo_set_line_width(cr, 0.6);
		cairo_set_dash(cr, (double[]){2, 2}, 2, 0);
	}
	cairo_move_to(cr, px, a->y);
	cairo_line_to(cr, px, a->y + a->h);
	cairo_stroke(cr);
	cairo_restore(cr);
	if (label) {
		if (strong)
			cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
		else
			cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
		vr_plot_text(cr, f, f->small, strong, px + 2, a->y + 1 + 11 * row, VR_LEFT, VR_TOP, 0, label);
	}
}
