/* figures — schematic, modes, responses and the exploded pair view. */
#include "figures.h"
#include "figkit.h"
#include "modefig.h"
#include "schematic.h"
#include "speedmap.h"
#include "studyfig.h"
#include "sweepfig.h"
#include "format.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "modal.h"
#include "model.h"
#include "response.h"
#include "series.h"

/* The largest amplitude, and whether amplitude v is round-off beside it
 * (an absorber's cancelled DOF computes to 1e-17 m, not 0). */
static double largest_amp(const struct vr_results *r)
{
	return r->h->amp[r->h->largest];
}

static bool negligible(const struct vr_results *r, double v)
{
	return fabs(v) <= 1e-12 * largest_amp(r);
}

static void conventions(const struct vr_results *r, char *buf, size_t size)
{
	char w[32], hz[32], rpm[32];
	vr_format_num(w, sizeof w, r->h->omega, 0, -5);
	vr_format_num(hz, sizeof hz, r->h->omega / (2 * M_PI), 0, -4);
	vr_format_num(rpm, sizeof rpm, r->h->omega * 60 / (2 * M_PI), 0, -4);
	snprintf(buf, size,
		 "Steady state at ω = %s rad/s (%s Hz, %s rpm). Amplitudes A are 0-to-peak; "
		 "x(t) = A sin(ωt − φ), φ is the lag behind sin ωt.",
		 w, hz, rpm);
	if (r->c->norders) /* each order is exact at its own frequency: the curves are their sum */
		snprintf(buf + strlen(buf), size - strlen(buf),
			 " With %zu forcing orders the curves are their sum, x(t) = Σ A_k sin(k ωt − φ_k).",
			 r->c->norders + 1);
}

/* ---- responses ------------------------------------------------------ */

static size_t resp_cols(size_t n)
{
	return n == 1 ? 1 : n <= 12 ? 2 : 3;
}

#define RESP_PANELS 12 /* masses drawn: the largest responders */

struct resp_layout {
	size_t shown, idx[RESP_PANELS]; /* the masses drawn */
	size_t cols, rows;
	double height;
};

static void resp_layout(const struct vr_results *r, struct resp_layout *L)
{
	L->shown = vr_figkit_shown_dofs(r, L->idx, RESP_PANELS);
	L->cols = resp_cols(L->shown);
	L->rows = (L->shown + L->cols - 1) / L->cols;
	L->height = (double)L->rows * (L->shown <= 6 ? 150 : 130) + 34;
}

static double responses_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	(void)width;
	struct resp_layout L;
	resp_layout(r, &L);
	return L.height;
}

/* The paper's response, taken literally: x = Phi q with q_i = q_i0 cos(w t
 * - phi_i), at DOF j along the trace t0 + i dt.  The modes share one
 * frequency, so the sum is one sinusoid: sum Phi q0 (sin phi sin wt + cos
 * phi cos wt). */
static void overlay_series(const struct vr_results *r, const struct vr_figure_opts *o, size_t j, double t0, double dt,
			   size_t ns, double *x)
{
	size_t n = r->c->n;
	double a = 0, b = 0;
	for (size_t k = 0; k < n; k++) {
		double q = o->overlay_phi[k * n + j] * o->overlay_modal_amp[k];
		a += q * sin(o->overlay_modal_phase[k]);
		b += q * cos(o->overlay_modal_phase[k]);
	}
	for (size_t i = 0; i < ns; i++)
		x[i] = 0;
	vr_sinusoid_add(r->h->omega, a, b, t0, dt, ns, x);
}

/* DOF j along the trace t0 + i dt: the running speed's steady state, with
 * every other forcing order added. */
static void dof_series(const struct vr_results *r, size_t j, double t0, double dt, size_t ns, double *y)
{
	vr_harmonic_dof_series(r->h, r->oh, r->c->norders, j, t0, dt, ns, y);
}

/* DOF j's largest |x|: its amplitude, or the peak of several orders. */
static double dof_peak(const struct vr_results *r, size_t j)
{
	return r->peak ? r->peak[j] : r->h->amp[j];
}

/* A panel's y limit: its own amplitude with a little room, or the
 * largest's for a round-off amplitude. */
static double resp_lim(const struct vr_results *r, size_t j, double hmax)
{
	double big = negligible(r, dof_peak(r, j)) ? hmax : dof_peak(r, j);
	return big > 0 ? big * 1.05 : 1e-6; /* the exact response sets the scale, never the overlay */
}

/* One figure's scale for displacements: the DOFs drawn (their kinds set
 * the units), the multiplier and the largest value it was chosen for. */
struct yscale {
	const size_t *idx;
	size_t k;
	double scale, top;
};

static struct yscale yscale_of(const struct vr_results *r, const size_t *idx, size_t k, double top)
{
	char unit[VR_UNIT_NAME + 8];
	return (struct yscale){idx, k, vr_results_units(r, idx, k, VR_DIM_LENGTH, top, unit, sizeof unit), top};
}

/* DOF j's unit on that scale ("µm", "mrad"). */
static void yunit(const struct vr_results *r, const struct yscale *S, size_t j, char *unit, size_t size)
{
	vr_results_unit_of(r, S->idx, S->k, j, VR_DIM_LENGTH, S->top, unit, size);
}

/* A response panel's name, amplitude line and y title (any may be NULL). */
static void resp_texts(const struct vr_results *r, size_t j, const struct yscale *S, char *name, char *info,
		       char *ytitle)
{
	const struct vr_harmonic *h = r->h;
	char a[32], ph_[32], xs[32], yp[64];
	double ysc = S->scale;
	yunit(r, S, j, yp, sizeof yp);
	if (name)
		vr_figkit_dof_name(r, j, name, 400);
	vr_format_subscript(xs, sizeof xs, vr_results_coord(r, j), j + 1);
	if (ytitle)
		snprintf(ytitle, 128, "%s (%s)", xs, yp);
	vr_format_num(a, sizeof a, h->amp[j] * ysc, 0, 4);
	vr_format_num(ph_, sizeof ph_, h->phase[j] * 180 / M_PI, 0.1, 0);
	if (info && negligible(r, dof_peak(r, j)))
		snprintf(info, 160, "A = 0 (round-off beside the largest)");
	else if (info && r->peak) { /* several orders: no one amplitude and lag */
		vr_format_num(a, sizeof a, r->peak[j] * ysc, 0, 4);
		snprintf(info, 160, "peak %s %s of %zu orders", a, yp, r->c->norders + 1);
	} else if (info)
		snprintf(info, 160, "A = %s %s, φ = %s°", a, yp, ph_);
}

/* Frames aligned across the response grid: one head height for every
 * panel (*head), and in each column the widest tick labels set where the
 * frames start (left per panel, colmax per column). */
static void resp_frames(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const struct resp_layout *L,
			const struct yscale *S, double pw, double ph, double ts, const char *ttitle, double hmax,
			double *head, double *left, double *colmax)
{
	const struct vr_case *c = r->c;
	*head = 13;
	for (size_t p = 0; p < L->shown; p++) {
		char name[400], info[160];
		double nw, iw;
		resp_texts(r, L->idx[p], S, name, info, NULL);
		vr_plot_text_size(cr, f, f->small, true, 0, name, &nw, NULL);
		vr_plot_text_size(cr, f, f->small, false, 0, info, &iw, NULL);
		*head = nw + iw + 8 > pw ? 25 : *head;
	}
	for (size_t p = 0; p < L->shown; p++) {
		char ytitle[128];
		struct vr_axes ax = {0};
		double lim = resp_lim(r, L->idx[p], hmax);
		resp_texts(r, L->idx[p], S, NULL, NULL, ytitle);
		vr_plot_axes(cr, f, 0, *head, pw, ph - *head - 4, c->t_start, c->t_end, -lim, lim, true, ts, S->scale,
			     true, true, ttitle, ytitle, &ax);
		left[p] = ax.x;
		colmax[p % L->cols] = fmax(colmax[p % L->cols], ax.x);
	}
}

/* The response figure's footnote: conventions, a printed response's
 * overshoot, the responders left out. */
static void resp_note(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double W, double H,
		      double over, size_t shown)
{
	const struct vr_case *c = r->c;
	char note[600];
	conventions(r, note, sizeof note);
	if (over > 1.5)
		snprintf(note + strlen(note), sizeof note - strlen(note),
			 " The printed response reaches %.3g× the exact amplitude; it is clipped at the panel's edge.",
			 over);
	if (c->n > shown)
		strncat(note, " Only the largest responders are drawn; all are in time-response.csv.",
			sizeof note - strlen(note) - 1);
	vr_figkit_footnote(cr, f, W, H, note);
}

static void draw_responses(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_case *c = r->c;
	const struct vr_harmonic *h = r->h;
	struct resp_layout L;
	resp_layout(r, &L);
	size_t shown = L.shown, cols = L.cols, rows = L.rows, ns = c->samples;
	const size_t *idx = L.idx;
	double *t = malloc(ns * sizeof *t), *y = malloc(ns * sizeof *y);
	double *yo = o->overlay_modal_amp ? malloc(ns * sizeof *yo) : NULL;
	if (!t || !y || (o->overlay_modal_amp && !yo))
		goto done;
	double top = o->overlay_modal_amp ? 14 : 0;
	if (o->overlay_modal_amp) {
		const char *names[2] = {"exact steady state", o->overlay_label ? o->overlay_label : "as printed"};
		size_t styles[2] = {vr_figkit_dof_style(r, idx[0]) | VR_SOLID, VR_GREY};
		vr_figkit_legend_at(cr, f, 0, 5, names, styles, 2);
	}
	double gap = 18, pw = (W - gap * (double)(cols - 1)) / (double)cols;
	double ph = (H - 34 - top) / (double)rows;
	double dt = (c->t_end - c->t_start) / (double)(ns - 1);
	for (size_t i = 0; i < ns; i++)
		t[i] = c->t_start + (c->t_end - c->t_start) * (double)i / (double)(ns - 1);
	const char *tp;
	double ts = vr_format_si(fmax(fabs(c->t_start), fabs(c->t_end)), &tp);
	char ttitle[32];
	snprintf(ttitle, sizeof ttitle, "t (%ss)", tp);
	/* one unit for the whole figure, from where the largest panel's ticks
	 * will end (974 µm rounds up to a 2 mm tick), so a larger vibration
	 * never reads smaller for its prefix */
	double hmax = fmax(largest_amp(r), 1e-300), over = 0;
	struct vr_ticks probe;
	vr_plot_ticks(-hmax * 1.05, hmax * 1.05, 5, true, &probe);
	struct yscale S = yscale_of(r, idx, shown, probe.hi * 0.999);
	double ysc = S.scale;
	double head, left[RESP_PANELS], colmax[3] = {0, 0, 0};
	resp_frames(cr, f, r, &L, &S, pw, ph, ts, ttitle, hmax, &head, left, colmax);
	for (size_t p = 0; p < shown; p++) {
		size_t j = idx[p];
		double px = (double)(p % cols) * (pw + gap), py = top + (double)(p / cols) * ph;
		if (negligible(r, dof_peak(r, j)))
			memset(y, 0, ns * sizeof *y);
		else
			dof_series(r, j, c->t_start, dt, ns, y);
		if (yo) {
			overlay_series(r, o, j, c->t_start, dt, ns, yo);
			for (size_t i = 0; i < ns; i++)
				over = fmax(over, fabs(yo[i]) / fmax(h->amp[j], 1e-300 + 1e-12 * hmax));
		}
		char name[400], ytitle[128], info[160];
		resp_texts(r, j, &S, name, info, ytitle);
		bool two = head > 13; /* name and amplitude on one line where every panel's fit, else on two */
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		vr_plot_text(cr, f, f->small, true, px, py, VR_LEFT, VR_TOP, 0, name);
		cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
		vr_plot_text(cr, f, f->small, false, two ? px : px + pw, two ? py + 12 : py, two ? VR_LEFT : VR_RIGHT,
			     VR_TOP, 0, info);
		bool bottom = p / cols == rows - 1 || p + cols >= shown;
		struct vr_axes ax = {0};
		double lim = resp_lim(r, j, hmax), shift = colmax[p % cols] - left[p];
		vr_plot_axes(cr, f, px + shift, py + head, pw - shift, ph - head - 4, c->t_start, c->t_end, -lim, lim,
			     true, ts, ysc, true, true, ttitle, ytitle, &ax);
		vr_plot_frame(cr, f, &ax, bottom, true, bottom ? ttitle : NULL, ytitle);
		if (yo)
			vr_series_draw(cr, &ax, t, yo, ns, VR_GREY, 0.9);
		vr_series_draw(cr, &ax, t, y, ns, vr_figkit_dof_style(r, j) | VR_SOLID, 0.9);
	}
	resp_note(cr, f, r, W, H, over, shown);
done:
	free(t);
	free(y);
	free(yo);
}

/* ---- exploded pair -------------------------------------------------- */

static double exploded_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	(void)r;
	(void)width;
	return 470;
}

static void peaks(cairo_t *cr, const struct vr_axes *a, const struct vr_harmonic *h, size_t j, double t0, double t1,
		  size_t style)
{
	double T = 2 * M_PI / h->omega;
	double first = (h->phase[j] + M_PI / 2) / h->omega;
	first -= floor((first - t0) / T) * T;
	vr_plot_rgb(cr, style);
	for (double tp = first; tp <= t1 + 1e-12; tp += T) {
		double px, py;
		vr_plot_map(a, tp, h->amp[j], &px, &py);
		cairo_move_to(cr, px, py - 1.5);
		cairo_line_to(cr, px - 3, py - 6.5);
		cairo_line_to(cr, px + 3, py - 6.5);
		cairo_close_path(cr);
		cairo_fill(cr);
	}
}

/* What the stacked panels of the exploded view share. */
struct exploded_panel {
	const struct yscale *S;
	const double *t;
	size_t ns;
	double t0, t1, ts, big;
	const char *ttitle;
};

/* Panel k (0 upper, 1 lower) of the stacked pair: DOF j's own scale in the
 * figure's one unit, its amplitude and phase (or peak) over it, at y. */
static void exploded_panel(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r,
			   const struct exploded_panel *P, int k, size_t j, const char *name, const double *y,
			   size_t style, double top, double W, double sh)
{
	const struct vr_harmonic *h = r->h;
	double sc = P->S->scale;
	char yt[128], info[600], xs[32], av[32], pv[32], pp[64];
	yunit(r, P->S, j, pp, sizeof pp);
	vr_format_subscript(xs, sizeof xs, vr_results_coord(r, j), j + 1);
	snprintf(yt, sizeof yt, "%s (%s)", xs, pp);
	vr_format_num(av, sizeof av, h->amp[j] * sc, 0, 4);
	vr_format_num(pv, sizeof pv, h->phase[j] * 180 / M_PI, 0.1, 0);
	snprintf(info, sizeof info, "%s: A = %s %s, φ = %s°", name, av, pp, pv);
	if (r->peak) {
		vr_format_num(av, sizeof av, r->peak[j] * sc, 0, 4);
		snprintf(info, sizeof info, "%s: peak %s %s", name, av, pp);
	}
	struct vr_axes b = {0};
	double lim = negligible(r, dof_peak(r, j)) ? P->big * 1.25 : dof_peak(r, j) * 1.25;
	vr_plot_axes(cr, f, 0, top + 12, W, sh - 12, P->t0, P->t1, -lim, lim, true, P->ts, sc, true, true, P->ttitle,
		     yt, &b);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	vr_plot_text(cr, f, f->small, false, b.x, top, VR_LEFT, VR_TOP, 0, info);
	vr_plot_frame(cr, f, &b, k == 1, true, k == 1 ? P->ttitle : NULL, yt);
	vr_series_draw(cr, &b, P->t, y, P->ns, style | VR_SOLID, 1.2);
	if (!r->peak)
		peaks(cr, &b, h, j, P->t0, P->t1, style);
}

static void draw_exploded(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_harmonic *h = r->h;
	size_t pair[2], ns = 600;
	vr_figkit_exploded_pair(r, pair);
	double T = 2 * M_PI / h->omega, t0 = r->c->t_start, t1 = t0 + 3 * T;
	double *t = malloc(ns * sizeof *t), *y0 = malloc(ns * sizeof *y0), *y1 = malloc(ns * sizeof *y1),
	       *x = malloc(r->c->n * sizeof *x);
	if (!t || !y0 || !y1 || !x)
		goto done;
	for (size_t i = 0; i < ns; i++)
		t[i] = t0 + (t1 - t0) * (double)i / (double)(ns - 1);
	double dt = (t1 - t0) / (double)(ns - 1);
	dof_series(r, pair[0], t0, dt, ns, y0);
	dof_series(r, pair[1], t0, dt, ns, y1);
	double big = fmax(dof_peak(r, pair[0]), dof_peak(r, pair[1]));
	const char *tp;
	struct yscale S = yscale_of(r, pair, 2, big > 0 ? big : 1e-6);
	double ysc = S.scale, ts = vr_format_si(t1, &tp);
	char n0[400], n1[400], ytitle[160], ttitle[32], yall[64];
	vr_figkit_dof_name(r, pair[0], n0, sizeof n0);
	vr_figkit_dof_name(r, pair[1], n1, sizeof n1);
	vr_results_units(r, pair, 2, VR_DIM_LENGTH, S.top, yall, sizeof yall);
	const char *c0 = vr_results_coord(r, pair[0]), *c1 = vr_results_coord(r, pair[1]);
	snprintf(ytitle, sizeof ytitle, "%s%s%s (%s)", c0, strcmp(c0, c1) ? ", " : "", strcmp(c0, c1) ? c1 : "", yall);
	snprintf(ttitle, sizeof ttitle, "t (%ss)", tp);
	/* the phase lag between them, and the same as a time */
	double d = vr_wrap_pi(h->phase[pair[0]] - h->phase[pair[1]]);
	char lag[64], lagt[64], a0[32], a1[32], head[1000];
	vr_format_num(lag, sizeof lag, fabs(d) * 180 / M_PI, 0.1, 0);
	vr_format_num(lagt, sizeof lagt, fabs(d) / h->omega * 1e3, 0.01, 0);
	vr_format_num(a0, sizeof a0, h->amp[pair[0]] * ysc, 0, 4);
	vr_format_num(a1, sizeof a1, h->amp[pair[1]] * ysc, 0, 4);
	snprintf(head, sizeof head, "%s %s %s by %s° (%s ms)", d >= 0 ? n0 : n1, "lags", d >= 0 ? n1 : n0, lag, lagt);
	if (r->peak) /* several orders: no one lag between them */
		snprintf(head, sizeof head, "%zu forcing orders together", r->c->norders + 1);
	const char *names[2] = {n0, n1};
	size_t styles[2] = {vr_figkit_dof_style(r, pair[0]), vr_figkit_dof_style(r, pair[1])};
	double lend = vr_figkit_legend_at(cr, f, 0, 5, names, styles, 2), hw;
	vr_plot_text_size(cr, f, f->small, true, 0, head, &hw, NULL);
	double top = lend + 12 + hw > W ? 30 : 16; /* the headline under the legend when both do not fit */
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	vr_plot_text(cr, f, f->small, true, W, top - 16, VR_RIGHT, VR_TOP, 0, head);
	double hover = (H - 40 - (top - 16)) * 0.44;
	struct vr_axes a = {0};
	vr_plot_axes(cr, f, 0, top, W, hover, t0, t1, -big * 1.15, big * 1.15, true, ts, ysc, true, true, ttitle,
		     ytitle, &a);
	vr_plot_frame(cr, f, &a, true, true, ttitle, ytitle);
	vr_series_draw(cr, &a, t, y0, ns, styles[0], 1.2);
	vr_series_draw(cr, &a, t, y1, ns, styles[1], 1.2);
	if (!r->peak) {
		peaks(cr, &a, h, pair[0], t0, t1, styles[0]);
		peaks(cr, &a, h, pair[1], t0, t1, styles[1]);
	}
	/* stacked: each on its own scale, in the figure's one unit */
	double sy = top + hover + 10, sh = (H - 34 - sy) / 2;
	struct exploded_panel P = {
		.S = &S, .t = t, .ns = ns, .t0 = t0, .t1 = t1, .ts = ts, .ttitle = ttitle, .big = big};
	for (int k = 0; k < 2; k++)
		exploded_panel(cr, f, r, &P, k, pair[k], k ? n1 : n0, k ? y1 : y0, styles[k], sy + (double)k * sh, W,
			       sh);
	char note[400];
	conventions(r, note, sizeof note);
	strncat(note,
		r->peak ? " Three periods of the running speed, every forcing order summed."
			: " Three forcing periods; triangles mark the peaks.",
		sizeof note - strlen(note) - 1);
	vr_figkit_footnote(cr, f, W, H, note);
done:
	free(t);
	free(y0);
	free(y1);
	free(x);
}

/* ---- frequency response, speed sweep, transient ------------------------ */

/* A long sweep or history holds only the VR_KEEP largest responders: a
 * figure that drew more series would ask for DOFs that were not kept. */
_Static_assert(VR_FIGKIT_SERIES <= VR_KEEP, "a sweep figure may not draw more series than a sweep holds");

static void marker(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double x, const char *label,
		   bool strong)
{
	vr_figkit_marker(cr, f, a, x, label, strong, 0);
}

/* A steady state to draw: the case has an excitation. */
static bool has_steady(const struct vr_results *r)
{
	return r->h != NULL;
}

static bool has_transient(const struct vr_results *r)
{
	return r->transient != NULL;
}

#define TRANSIENT_PANELS 4

struct transient_layout {
	size_t k, idx[VR_FIGKIT_SERIES], at[VR_FIGKIT_SERIES]; /* the masses drawn, and where the history holds them */
	char note[500];
	double note_h, height;
};

/* The panels: the held masses with the largest start-up peaks (a start-up
 * can excite most where the steady state is small), in DOF order. */
static void transient_layout(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double W,
			     struct transient_layout *L)
{
	const struct vr_transient *tr = r->transient;
	L->k = 0;
	while (L->k < TRANSIENT_PANELS && L->k < tr->nkeep) { /* the next largest peak not yet taken */
		size_t best = tr->nkeep;
		for (size_t i = 0; i < tr->nkeep; i++) {
			bool have = false;
			for (size_t q = 0; q < L->k; q++)
				have |= L->at[q] == i;
			if (!have && (best == tr->nkeep || tr->peak[tr->keep[i]] > tr->peak[tr->keep[best]]))
				best = i;
		}
		L->at[L->k++] = best;
	}
	for (size_t a = 1; a < L->k; a++) /* back into DOF order (keep is ascending) */
		for (size_t b = a; b > 0 && L->at[b] < L->at[b - 1]; b--) {
			size_t t = L->at[b];
			L->at[b] = L->at[b - 1];
			L->at[b - 1] = t;
		}
	for (size_t i = 0; i < L->k; i++)
		L->idx[i] = tr->keep[L->at[i]];
	snprintf(L->note, sizeof L->note,
		 "%s; %s. Dashed vertical line: from here on the mass stays within 5 %% of %s.%s",
		 !tr->forced	 ? "Free vibration from the case's initial state (no excitation)"
		 : tr->from_rest ? "The forcing switches on at t = 0 with the machine at rest"
				 : "The forcing switches on at t = 0 from the case's initial state",
		 tr->exact ? "exact solution of each damped modal equation"
			   : "Newmark integration (non-proportional damping)",
		 !tr->forced	 ? "its peak"
		 : r->c->norders ? "its steady peak (the steady state of every forcing order)"
				 : "its steady amplitude",
		 r->c->n > L->k ? " Drawn: the masses with the largest transient peaks; every mass's peak and settling "
				  "time are in results.json."
				: "");
	L->note_h = vr_figkit_footnote_room(cr, f, W, L->note);
	L->height = 16 + (double)L->k * 105 + L->note_h;
}

static double transient_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	(void)width;
	struct transient_layout L;
	transient_layout(cr, f, r, width, &L);
	return L.height;
}

static void draw_transient(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_transient *tr = r->transient;
	const struct vr_harmonic *h = r->h;
	struct transient_layout L;
	transient_layout(cr, f, r, W, &L);
	size_t ns = tr->samples, k = L.k;
	const size_t *idx = L.idx, *at = L.at;
	double *t = malloc(ns * sizeof *t), *y = malloc(ns * sizeof *y), *ys = malloc(ns * sizeof *ys);
	if (!t || !y || !ys)
		goto done;
	for (size_t i = 0; i < ns; i++)
		t[i] = tr->duration * (double)i / (double)(ns - 1);
	const char *names[2] = {!tr->forced	? "free vibration"
				: tr->from_rest ? "sudden onset from rest"
						: "start-up",
				"steady state"};
	size_t styles[2] = {vr_figkit_dof_style(r, idx[0]) | VR_SOLID, VR_GREY};
	vr_figkit_legend_at(cr, f, 0, 5, names, styles, h ? 2 : 1);
	const char *tp;
	double ts = vr_format_si(tr->duration, &tp);
	char ttitle[32];
	snprintf(ttitle, sizeof ttitle, "t (%ss)", tp);
	double ph = (H - 16 - L.note_h) / (double)k, most = 0;
	for (size_t p = 0; p < k; p++)
		most = fmax(most, fmax(tr->peak[idx[p]], h ? dof_peak(r, idx[p]) : 0));
	struct vr_ticks probe; /* one unit for every panel */
	vr_plot_ticks(-most * 1.05, most * 1.05, 5, true, &probe);
	struct yscale S = yscale_of(r, idx, k, probe.hi * 0.999);
	double ysc = S.scale;
	for (size_t p = 0; p < k; p++) {
		size_t j = idx[p];
		double aj = h ? dof_peak(r, j) : 0;
		char yp[64];
		yunit(r, &S, j, yp, sizeof yp);
		for (size_t i = 0; i < ns; i++)
			y[i] = tr->x[i * tr->nkeep + at[p]];
		if (h)
			dof_series(r, j, 0, tr->duration / (double)(ns - 1), ns, ys);
		else
			memset(ys, 0, ns * sizeof *ys);
		double big = fmax(tr->peak[j], aj);
		if (!(big > 1e-12 * most))
			big = most;
		char name[400], info[200], pk[32], st[32], ratio[48] = "", yt[128], xs[32];
		vr_figkit_dof_name(r, j, name, sizeof name);
		vr_format_num(pk, sizeof pk, tr->peak[j] * ysc, 0, 4);
		vr_format_num(st, sizeof st, tr->settle[j] * ts, 0, 3);
		if (h) {
			char q[32];
			vr_format_num(q, sizeof q, aj > 0 ? tr->peak[j] / aj : 0, 0, 3);
			snprintf(ratio, sizeof ratio, " (%s× steady)", q);
		}
		if (tr->settle[j] >= tr->duration * 0.999)
			snprintf(info, sizeof info, "peak %s %s%s, not within 5 %% by the end", pk, yp, ratio);
		else
			snprintf(info, sizeof info, "peak %s %s%s, within 5 %% after %s %ss", pk, yp, ratio, st, tp);
		vr_format_subscript(xs, sizeof xs, vr_results_coord(r, j), j + 1);
		snprintf(yt, sizeof yt, "%s (%s)", xs, yp);
		double py = 16 + (double)p * ph;
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		vr_plot_text(cr, f, f->small, true, 0, py, VR_LEFT, VR_TOP, 0, name);
		cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
		vr_plot_text(cr, f, f->small, false, W, py, VR_RIGHT, VR_TOP, 0, info);
		bool bottom = p == k - 1;
		struct vr_axes a = {0};
		vr_plot_axes(cr, f, 0, py + 13, W, ph - 17, 0, tr->duration, -big * 1.05, big * 1.05, true, ts, ysc,
			     true, true, ttitle, yt, &a);
		vr_plot_frame(cr, f, &a, bottom, true, bottom ? ttitle : NULL, yt);
		if (h)
			vr_series_draw(cr, &a, t, ys, ns, VR_GREY, 0.7);
		vr_series_draw(cr, &a, t, y, ns, vr_figkit_dof_style(r, j) | VR_SOLID, 0.8);
		marker(cr, f, &a, tr->settle[j], NULL, false);
	}
	vr_figkit_footnote(cr, f, W, H, L.note);
done:
	free(t);
	free(y);
	free(ys);
}

static const char *responses_caption(const struct vr_results *r, char *buf, size_t size)
{
	if (r->c->n <= RESP_PANELS)
		return NULL;
	snprintf(buf, size, "Steady-state response of the %d largest responders of the %zu masses", RESP_PANELS,
		 r->c->n);
	return buf;
}

static const char *transient_caption(const struct vr_results *r, char *buf, size_t size)
{
	const char *what = r->transient->forced ? "Sudden-onset transient" : "Free vibration";
	if (r->c->n <= TRANSIENT_PANELS)
		snprintf(buf, size, "%s", what);
	else
		snprintf(buf, size, "%s of the %d masses with the largest %speaks", what, TRANSIENT_PANELS,
			 r->transient->forced ? "transient " : "");
	return buf;
}

const struct vr_figure vr_figures[] = {
	{.name = "schematic",
	 .title = "Lumped-mass model",
	 .squeeze = 1,
	 .height = vr_schematic_height,
	 .draw = vr_schematic_draw},
	{.name = "modes", .title = "Natural modes", .squeeze = 1, .height = vr_modefig_height, .draw = vr_modefig_draw},
	{.name = "responses",
	 .title = "Steady-state response of every mass",
	 .caption = responses_caption,
	 .squeeze = 0.8,
	 .available = has_steady,
	 .height = responses_height,
	 .draw = draw_responses},
	{.name = "exploded",
	 .title = "Exploded view of the two most excited masses",
	 .squeeze = 0.8,
	 .available = has_steady,
	 .height = exploded_height,
	 .draw = draw_exploded},
	{.name = "frequency_response",
	 .title = "Frequency response",
	 .caption = vr_sweepfig_frf_caption,
	 .needs = VR_NEED_FRF,
	 .squeeze = 0.8,
	 .available = vr_sweepfig_has_frf,
	 .height = vr_sweepfig_frf_height,
	 .draw = vr_sweepfig_draw_frf},
	{.name = "speed_sweep",
	 .title = "Run-up: amplitude versus motor speed",
	 .needs = VR_NEED_SPEED,
	 .squeeze = 0.8,
	 .available = vr_sweepfig_has_speed,
	 .height = vr_sweepfig_speed_height,
	 .draw = vr_sweepfig_draw_speed},
	{.name = "transient",
	 .title = "Sudden-onset transient",
	 .caption = transient_caption,
	 .needs = VR_NEED_TRANSIENT,
	 .squeeze = 0.8,
	 .available = has_transient,
	 .height = transient_height,
	 .draw = draw_transient},
	{.name = "study",
	 .title = "Parameter study: natural frequencies and amplitudes against the parameter",
	 .squeeze = 0.8,
	 .available = vr_studyfig_available,
	 .height = vr_studyfig_height,
	 .draw = vr_studyfig_draw},
	{.name = "critical_speed_map",
	 .title = "Critical-speed map: natural frequencies and forcing orders against speed",
	 .needs = VR_NEED_SPEED,
	 .squeeze = 0.8,
	 .available = vr_speedmap_available,
	 .height = vr_speedmap_height,
	 .draw = vr_speedmap_draw},
};
const size_t vr_nfigures = sizeof vr_figures / sizeof vr_figures[0];

const char *vr_figure_title(const struct vr_figure *fig, const struct vr_results *r, char *buf, size_t size)
{
	const char *c = fig->caption ? fig->caption(r, buf, size) : NULL;
	return c ? c : fig->title;
}

const struct vr_figure *vr_figure_find(const char *name)
{
	for (size_t i = 0; i < vr_nfigures; i++)
		if (!strcmp(vr_figures[i].name, name))
			return &vr_figures[i];
	return NULL;
}
