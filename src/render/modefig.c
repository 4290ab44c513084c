/* modefig — the mode-shape figure: every mass of every drawn mode, as
 * named bars for a few masses, as phi against the mass number beyond; see
 * modefig.h. */
#include "modefig.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "format.h"
#include "modal.h"
#include "series.h"

#define MODE_PANELS   9	 /* modes drawn (3 x 3 fills a page); all are in results.json */
#define MODE_BARS     8	 /* up to this many masses: a named bar each */
#define MODE_MARKED   40 /* up to this many: phi against the mass number, a marker at each */
#define MODE_BAR_SLOT 12 /* pt per bar: a name's height and a little */
#define MODE_LINE_H   72 /* pt, the plot of a line-style panel */

static size_t mode_cols(size_t n)
{
	return n == 1 ? 1 : n <= 6 ? 2 : 3;
}

/* Panel title of mode k in the given form: 0 long, 1 without f, 2 shortest. */
static void mode_title(const struct vr_modal *m, size_t k, int form, char *buf, size_t size)
{
	char w1[32], f1[32];
	vr_format_num(w1, sizeof w1, m->omega[k], 0, 6);
	vr_format_num(f1, sizeof f1, m->omega[k] / (2 * M_PI), 0, 5);
	if (form == 0)
		snprintf(buf, size, "Mode %zu — ω = %s rad/s (f = %s Hz)", k + 1, w1, f1);
	else if (form == 1)
		snprintf(buf, size, "Mode %zu — ω = %s rad/s", k + 1, w1);
	else
		snprintf(buf, size, "Mode %zu: %s rad/s", k + 1, w1);
}

/* The line under a panel's title (rigid or degenerate), in the longest of
 * its forms that fits width w; "" when it has none. */
static void mode_sub(cairo_t *cr, const struct vr_fonts *f, const struct vr_modal *m, size_t k, double w, char *buf,
		     size_t size)
{
	size_t g0 = m->group[k], gs = vr_modal_group_size(m, g0);
	char forms[3][160];
	if (k < m->rigid) {
		snprintf(forms[0], sizeof forms[0], "rigid-body mode (ω = 0)%s",
			 gs > 1 ? ": any combination of the rigid modes is one too" : "");
		snprintf(forms[1], sizeof forms[1], "rigid-body mode (ω = 0)");
		snprintf(forms[2], sizeof forms[2], "rigid-body mode");
	} else if (gs > 1) {
		snprintf(forms[0], sizeof forms[0], "degenerate modes %zu–%zu: only their span is unique", g0 + 1,
			 g0 + gs);
		snprintf(forms[1], sizeof forms[1], "degenerate modes %zu–%zu", g0 + 1, g0 + gs);
		snprintf(forms[2], sizeof forms[2], "degenerate %zu–%zu", g0 + 1, g0 + gs);
	} else {
		buf[0] = 0;
		return;
	}
	int pick = 2;
	for (int i = 0; i < 2; i++) {
		double tw;
		vr_plot_text_size(cr, f, f->small, false, 0, forms[i], &tw, NULL);
		if (tw <= w) {
			pick = i;
			break;
		}
	}
	size_t len = strlen(forms[pick]); /* forms hold 160 bytes, buf is larger */
	len = len < size ? len : size - 1;
	memcpy(buf, forms[pick], len);
	buf[len] = 0;
}

/* What the modes figure shows and where: read by its height and its
 * drawing alike, so the two cannot disagree.  Every mass is drawn in every
 * panel: a named bar each for a few, else phi against the mass number (with
 * a marker at each up to MODE_MARKED). */
struct modes_layout {
	size_t shown, cols, rows; /* mode panels */
	bool bars;
	double pw, gap; /* panel width and the gap between panels */
	double head_h;	/* title, and the sub line when any panel has one */
	double plot_h;	/* the plot rectangle of every panel */
	double box_h;	/* plot with its tick labels and axis title */
	double namew;	/* bars: the widest mass name */
	double big;	/* largest |phi| over the panels */
	int form;	/* the title form every panel fits */
	char note[700];
	double note_h, height;
};

static void modes_note(const struct vr_results *r, const struct modes_layout *L, char *note, size_t size)
{
	const struct vr_modal *m = r->modes;
	bool groups = false;
	for (size_t k = 0; k < L->shown; k++)
		groups |= vr_modal_group_size(m, k) > 1;
	snprintf(note, size,
		 "Mode shapes normalised so that ΦᵀMΦ = I; the largest component of each mode is positive%s.%s%s",
		 L->bars ? " (blue ≥ 0, vermillion &lt; 0)" : "; the horizontal axis numbers the masses as x₁ … xₙ",
		 groups ? " In a degenerate group any orthonormal basis is as valid; the one drawn is canonical: each "
			  "mode is the next mass's projection onto the group, so it is zero at the masses before it."
			: "",
		 m->count > L->shown ? " Only the lowest modes are drawn; all are in results.json." : "");
}

static void modes_layout(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double W,
			 struct modes_layout *L)
{
	const struct vr_modal *m = r->modes;
	size_t n = r->c->n;
	*L = (struct modes_layout){.gap = 16};
	L->shown = m->count < MODE_PANELS ? m->count : MODE_PANELS;
	L->cols = mode_cols(L->shown);
	L->rows = (L->shown + L->cols - 1) / L->cols;
	L->bars = n <= MODE_BARS;
	L->pw = (W - L->gap * (double)(L->cols - 1)) / (double)L->cols;
	double lh, th;
	vr_plot_text_size(cr, f, f->small, true, 0, "Ag", NULL, &th);
	vr_plot_text_size(cr, f, f->small, false, 0, "Ag", NULL, &lh);
	bool sub = false;
	for (size_t k = 0; k < L->shown; k++) {
		sub |= k < m->rigid || vr_modal_group_size(m, m->group[k]) > 1;
		for (size_t j = 0; j < n; j++)
			L->big = fmax(L->big, fabs(m->phi[k * n + j]));
	}
	L->head_h = th + 2 + (sub ? lh + 1 : 0);
	for (size_t j = 0; L->bars && j < n; j++) {
		char esc[300];
		double w;
		vr_format_escape(esc, sizeof esc, r->c->labels[j]);
		vr_plot_text_size(cr, f, f->small, false, 0, esc, &w, NULL);
		L->namew = fmax(L->namew, w);
	}
	L->namew = fmin(L->namew, L->pw * 0.45);
	L->plot_h = L->bars ? fmax(30, MODE_BAR_SLOT * (double)n) : MODE_LINE_H;
	/* vr_plot_axes's own reserve: tick labels and a title below, half a line above */
	L->box_h = L->plot_h + (lh + 3) + (lh + 2) + 3 + lh / 2 + 1;
	for (L->form = 0; L->form < 2; L->form++) {
		bool fits = true;
		for (size_t k = 0; k < L->shown && fits; k++) {
			char title[256];
			double tw;
			mode_title(m, k, L->form, title, sizeof title);
			vr_plot_text_size(cr, f, f->small, true, 0, title, &tw, NULL);
			fits = tw <= L->pw;
		}
		if (fits)
			break;
	}
	modes_note(r, L, L->note, sizeof L->note);
	L->note_h = vr_figkit_footnote_room(cr, f, W, L->note);
	L->height = (double)L->rows * (L->head_h + L->box_h) + (double)(L->rows - 1) * 8 + L->note_h;
}

double vr_modefig_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	struct modes_layout L;
	modes_layout(cr, f, r, width, &L);
	return L.height;
}

/* One mode as bars (named) or as a line against the mass number. */
static void mode_panel(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const struct modes_layout *L,
		       size_t k, double px, double py, bool bottom)
{
	const struct vr_modal *m = r->modes;
	size_t n = r->c->n;
	const double *phi = m->phi + k * n;
	char title[256], sub[200];
	mode_title(m, k, L->form, title, sizeof title);
	mode_sub(cr, f, m, k, L->pw, sub, sizeof sub);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	vr_plot_text(cr, f, f->small, true, px, py, VR_LEFT, VR_TOP, 0, title);
	if (sub[0]) {
		cairo_set_source_rgb(cr, 0.6, 0.2, 0.0);
		vr_plot_text(cr, f, f->small, false, px, py + L->head_h - 1, VR_LEFT, VR_BOTTOM, 0, sub);
	}
	size_t rot = 0;
	for (size_t j = 0; j < r->c->n; j++)
		rot += vr_case_kind(r->c, j) == VR_ROTATION;
	const char *unit = rot == 0 ? "1/√kg" : rot == r->c->n ? "1/√(kg·m²)" : "1/√kg; 1/√(kg·m²) at rotations";
	/* in the case's mass unit: phi^T M phi = 1 holds for phi / sqrt(s) when M is s times larger */
	const char *msym;
	double phs = 1 / sqrt(vr_units_plain(rot == 0 ? r->c->shown : NULL, VR_DIM_MASS, &msym));
	char munit[VR_UNIT_NAME + 8];
	if (phs != 1) {
		snprintf(munit, sizeof munit, "1/√(%s)", msym);
		unit = munit;
	}
	double lim = (L->big > 0 ? L->big * 1.1 : 1) * phs;
	char xt_[VR_UNIT_NAME + 48];
	snprintf(xt_, sizeof xt_, "%s (%s)", L->cols > 2 || rot || phs != 1 ? "φ" : "mass-normalised amplitude", unit);
	const char *xt = L->bars ? xt_ : "mass number";
	struct vr_axes a = {0};
	double bx = px + (L->bars ? L->namew + 4 : 0), by = py + L->head_h;
	if (L->bars) {
		vr_plot_axes(cr, f, bx, by, L->pw - (bx - px), L->box_h, -lim, lim, 0, 1, false, 1, 1, true, false, xt,
			     NULL, &a);
		a.yt.n = 0;
	} else {
		vr_plot_axes(cr, f, bx, by, L->pw, L->box_h, 1, (double)n, -lim, lim, true, 1, 1, true, true, xt, NULL,
			     &a);
	}
	vr_plot_frame(cr, f, &a, true, !L->bars, bottom ? xt : NULL, NULL);
	double x0, y0, x1, y1;
	if (L->bars) {
		double slot = a.h / (double)n, bar = fmin(8, slot * 0.62);
		for (size_t j = 0; j < n; j++) {
			double y = a.y + ((double)j + 0.5) * slot;
			vr_plot_map(&a, 0, 0, &x0, &y0);
			vr_plot_map(&a, phi[j] * phs, 0, &x1, &y1);
			cairo_rectangle(cr, fmin(x0, x1), y - bar / 2, fabs(x1 - x0), bar);
			vr_plot_rgb(cr, phi[j] >= 0 ? 0 : 1);
			cairo_fill(cr);
			char esc[300];
			vr_format_escape(esc, sizeof esc, r->c->labels[j]);
			cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
			vr_plot_text(cr, f, f->small, false, a.x - 4, y, VR_RIGHT, VR_MIDDLE, L->namew, esc);
		}
		return;
	}
	double *x = malloc(n * sizeof *x);
	if (!x)
		return;
	for (size_t j = 0; j < n; j++)
		x[j] = (double)(j + 1);
	vr_series_draw(cr, &a, x, phi, n, 0, 1);
	for (size_t j = 0; n <= MODE_MARKED && j < n; j++) {
		vr_plot_map(&a, x[j], phi[j] * phs, &x0, &y0);
		cairo_arc(cr, x0, y0, 1.8, 0, 2 * M_PI);
		vr_plot_rgb(cr, phi[j] >= 0 ? 0 : 1);
		cairo_fill(cr);
	}
	free(x);
}

void vr_modefig_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	struct modes_layout L;
	modes_layout(cr, f, r, W, &L);
	for (size_t k = 0; k < L.shown; k++) {
		size_t row = k / L.cols;
		double px = (double)(k % L.cols) * (L.pw + L.gap), py = (double)row * (L.head_h + L.box_h + 8);
		mode_panel(cr, f, r, &L, k, px, py, row == L.rows - 1 || k + L.cols >= L.shown);
	}
	vr_figkit_footnote(cr, f, W, H, L.note);
}
