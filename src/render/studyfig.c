/* studyfig — the parameter study's figure; see studyfig.h.  The values are
 * drawn as given (a log axis when they span more than a factor of 50), one
 * line per mode and per tracked mass, each point marked: a study has few
 * values, and each is a solve. */
#include "studyfig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "format.h"
#include "plot.h"
#include "series.h"

#define PANEL 150 /* pt of each panel */

bool vr_studyfig_available(const struct vr_results *r)
{
	return r->study != NULL && r->study->n > 1;
}

static void note(const struct vr_results *r, char *buf, size_t size)
{
	const struct vr_study_result *sr = r->study;
	char nom[48];
	vr_format_num(nom, sizeof nom, sr->nominal, 0, -4);
	snprintf(buf, size,
		 "Each point a full solve with %s at that value, everything else as in the case; dashed vertical "
		 "line: the case's own value, %s %s.%s",
		 sr->parameter, nom, sr->unit, sr->ntrack ? " Amplitudes 0-to-peak at the operating point." : "");
}

double vr_studyfig_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	char n[600];
	note(r, n, sizeof n);
	return (r->study->ntrack ? 2 : 1) * PANEL + 20 + vr_figkit_footnote_room(cr, f, width, n);
}

/* The parameter axis: log when the values span more than a factor of 50,
 * its labels scaled by a power of ten (in the title) when they are long. */
struct xaxis {
	bool log;
	double scale; /* label factor */
	char title[200];
};

static void x_axis(const struct vr_study_result *sr, struct xaxis *xa)
{
	double big = fmax(fabs(sr->values[0]), fabs(sr->values[sr->n - 1]));
	xa->log = sr->values[0] > 0 && sr->values[sr->n - 1] / sr->values[0] > 50;
	int e = !xa->log && big >= 1e4 ? (int)floor(log10(big) / 3) * 3 : 0;
	xa->scale = pow(10, -e);
	char pw[32] = "";
	if (e) { /* "10ⁿ", the mantissa's "1×" dropped */
		vr_format_sci(pw, sizeof pw, pow(10, e), 1);
		if (!strncmp(pw, "1×", strlen("1×")))
			memmove(pw, pw + strlen("1×"), strlen(pw + strlen("1×")) + 1);
	}
	snprintf(xa->title, sizeof xa->title, "%s (%s%s%s)", sr->parameter, sr->unit, e ? " × " : "", pw);
}

/* Series k of m (values v[i * m + k]) against the parameter. */
struct series {
	const double *v;
	size_t m;
	double lo, hi, yscale;
	const char *ytitle;
	const char *const *names;
	bool dofs; /* the series are DOFs (their styles), else modes */
};

static void layout(cairo_t *cr, const struct vr_fonts *f, const struct vr_study_result *sr, const struct xaxis *xa,
		   double y, double W, bool bottom, struct series *s, struct vr_axes *a)
{
	s->lo = (double)INFINITY;
	s->hi = -(double)INFINITY;
	for (size_t i = 0; i < sr->n * s->m; i++) {
		s->lo = fmin(s->lo, s->v[i]);
		s->hi = fmax(s->hi, s->v[i]);
	}
	if (!(s->hi > s->lo))
		s->hi = s->hi > 0 ? s->hi * 1.1 : 1;
	double x0 = xa->log ? log10(sr->values[0]) : sr->values[0],
	       x1 = xa->log ? log10(sr->values[sr->n - 1]) : sr->values[sr->n - 1];
	*a = (struct vr_axes){.xlog = xa->log};
	vr_plot_axes(cr, f, 0, y + 14, W, PANEL - 14, x0, x1, fmin(s->lo, 0), s->hi * 1.05, true, xa->scale, s->yscale,
		     bottom, true, xa->title, s->ytitle, a);
}

static void legend_line(cairo_t *cr, const struct vr_fonts *f, double *lx, double y, size_t style, const char *name)
{
	double w;
	vr_plot_style(cr, style | VR_SOLID, 1.3);
	cairo_move_to(cr, *lx, y);
	cairo_line_to(cr, *lx + 18, y);
	cairo_stroke(cr);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	vr_plot_text(cr, f, f->small, false, *lx + 22, y, VR_LEFT, VR_MIDDLE, 0, name);
	vr_plot_text_size(cr, f, f->small, false, 0, name, &w, NULL);
	*lx += 36 + w;
}

static void panel(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const struct xaxis *xa, double y,
		  bool bottom, const struct series *s, const struct vr_axes *a)
{
	const struct vr_study_result *sr = r->study;
	double *x = malloc(sr->n * sizeof *x), *yy = malloc(sr->n * sizeof *yy), lx = 0;
	if (!x || !yy)
		goto done;
	vr_plot_frame(cr, f, a, bottom, true, bottom ? xa->title : NULL, s->ytitle);
	for (size_t i = 0; i < sr->n; i++)
		x[i] = xa->log ? log10(sr->values[i]) : sr->values[i];
	for (size_t k = 0; k < s->m; k++) {
		size_t style = s->dofs ? vr_figkit_dof_style(r, sr->track[k]) : k;
		for (size_t i = 0; i < sr->n; i++)
			yy[i] = s->v[i * s->m + k];
		vr_series_draw(cr, a, x, yy, sr->n, style | VR_SOLID, 1.1);
		vr_plot_rgb(cr, style);
		for (size_t i = 0; i < sr->n; i++) { /* each value is a solve: mark it */
			double px, py;
			vr_plot_map(a, x[i], yy[i], &px, &py);
			cairo_new_sub_path(cr);
			cairo_arc(cr, px, py, 1.8, 0, 2 * M_PI);
		}
		cairo_fill(cr);
		legend_line(cr, f, &lx, y + 5, style, s->names[k]);
	}
	vr_figkit_marker(cr, f, a, xa->log ? log10(sr->nominal) : sr->nominal, NULL, false, 0);
done:
	free(x);
	free(yy);
}

void vr_studyfig_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_study_result *sr = r->study;
	char fn[VR_STUDY_FREQS][32], dn[8][96], n[600];
	const char *fp[VR_STUDY_FREQS], *dp[8];
	for (size_t k = 0; k < sr->nf; k++) {
		vr_format_subscript(fn[k], sizeof fn[k], "f", k + 1);
		fp[k] = fn[k];
	}
	double big = 0;
	for (size_t k = 0; k < sr->ntrack; k++) {
		vr_format_escape(dn[k], sizeof dn[k], r->c->labels[sr->track[k]]);
		dp[k] = dn[k];
	}
	for (size_t i = 0; i < sr->n * sr->ntrack; i++)
		big = fmax(big, sr->amp[i]);
	struct xaxis xa;
	x_axis(sr, &xa);
	struct series s[2] = {{sr->freq, sr->nf, 0, 0, 1, "natural frequency (Hz)", fp, false},
			      {sr->amp, sr->ntrack, 0, 0, 1, NULL, dp, true}};
	char yt[96], unit[64];
	s[1].yscale = vr_results_units(r, sr->track, sr->ntrack, VR_DIM_LENGTH, big > 0 ? big : 1, unit, sizeof unit);
	snprintf(yt, sizeof yt, "amplitude (%s)", unit);
	s[1].ytitle = yt;
	size_t np = sr->ntrack ? 2 : 1;
	struct vr_axes a[2];
	for (size_t p = 0; p < np; p++)
		layout(cr, f, sr, &xa, (double)p * (PANEL + 6), W, p + 1 == np, &s[p], &a[p]);
	if (np == 2) { /* one parameter axis for both: the narrower plot rectangle */
		double x0 = fmax(a[0].x, a[1].x), x1 = fmin(a[0].x + a[0].w, a[1].x + a[1].w);
		for (size_t p = 0; p < 2; p++) {
			a[p].x = x0;
			a[p].w = x1 - x0;
		}
	}
	for (size_t p = 0; p < np; p++)
		panel(cr, f, r, &xa, (double)p * (PANEL + 6), p + 1 == np, &s[p], &a[p]);
	note(r, n, sizeof n);
	vr_figkit_footnote(cr, f, W, H, n);
}
