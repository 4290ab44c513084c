/* speedmap — the critical-speed map; see speedmap.h.
 *
 * The model has no speed-dependent terms (gyroscopic, bearing), so each
 * natural frequency is a horizontal line; an order line f = order N / 60
 * crosses it at the critical speed.  The crossings are the circles, filled
 * where the operating speed sits inside the case's separation margin. */
#include "speedmap.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "format.h"
#include "plot.h"

/* The speed and frequency ranges: up to twice the operating speed (the
 * lowest critical speed when it lies above that), within the run-up, and
 * the frequencies up to a little above the highest critical there: what
 * matters is near the operating speed, and a dense spectrum far above it
 * would bury it. */
static void ranges(const struct vr_results *r, double *xmax, double *ymax)
{
	const struct vr_criticals *cs = r->critical;
	double rpm = 60 / (2 * M_PI), top = r->speed->omega[r->speed->npts - 1] * rpm, op = cs->operating * rpm;
	*xmax = fmax(2 * op, 1.2 * cs->c[0].speed * rpm);
	*xmax = fmax(fmin(*xmax, top), op * (1 + cs->margin) * 1.05);
	*ymax = 0;
	for (size_t i = 0; i < cs->count; i++) {
		double f = cs->c[i].speed * cs->c[i].order / (2 * M_PI);
		if (cs->c[i].speed * rpm <= *xmax)
			*ymax = fmax(*ymax, f);
	}
	if (!(*ymax > 0)) /* no crossing in range: the 1x line's top */
		*ymax = *xmax / 60;
	*ymax *= 1.15;
}

bool vr_speedmap_available(const struct vr_results *r)
{
	return r->critical != NULL && r->speed != NULL && r->critical->count > 0;
}

static void note(const struct vr_results *r, char *buf, size_t size)
{
	char mg[32];
	vr_format_num(mg, sizeof mg, r->critical->margin * 100, 0, -3);
	snprintf(buf, size,
		 "Natural frequencies (dashed) against shaft speed, with the line of each forcing order (1×: the "
		 "running speed). Circles: critical speeds, where an order line meets a natural frequency; filled: "
		 "within ±%s %% of the operating speed (API 684's separation, (N_op − N_c)/N_op). Shaded: that band "
		 "around the operating speed. The model has no speed-dependent (gyroscopic or bearing) terms, so the "
		 "frequencies do not change with speed; %s.",
		 mg,
		 r->critical->unbalance ? "the forcing is unbalance, m e (rΩ)² at order r"
					: "forces of fixed amplitude keep it at every speed");
}

double vr_speedmap_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	char n[600];
	note(r, n, sizeof n);
	return 250 + vr_figkit_footnote_room(cr, f, width, n);
}

/* The operating speed's band and line, under everything else. */
static void operating(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double op, double margin)
{
	double x0, x1, y;
	vr_plot_map(a, op * (1 - margin), 0, &x0, &y);
	vr_plot_map(a, fmin(op * (1 + margin), a->xt.hi), 0, &x1, &y);
	cairo_rectangle(cr, x0, a->y, x1 - x0, a->h);
	cairo_set_source_rgb(cr, 0.92, 0.92, 0.92);
	cairo_fill(cr);
	vr_figkit_marker(cr, f, a, op, "operating", true, 0);
}

/* The crossings' labels sit close along an order line: each keeps its
 * whole line box (taller than the ink box vr_plot_label keeps clear), and
 * a label that would touch one already placed is left out. */
struct boxes {
	double b[64][4];
	size_t n;
};

static bool box_free(struct boxes *bx, double x0, double y0, double x1, double y1)
{
	if (bx->n == sizeof bx->b / sizeof bx->b[0]) /* full: no more labels */
		return false;
	for (size_t i = 0; i < bx->n; i++)
		if (x0 < bx->b[i][2] && bx->b[i][0] < x1 && y0 < bx->b[i][3] && bx->b[i][1] < y1)
			return false;
	double *b = bx->b[bx->n++];
	b[0] = x0, b[1] = y0, b[2] = x1, b[3] = y1;
	return true;
}

/* A label at (x, y) aligned (ha, va), inside the plot and clear of every
 * label placed before, or none. */
static bool free_label(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, struct boxes *bx, double x,
		       double y, enum vr_align ha, enum vr_valign va, bool bold, const char *lab)
{
	double w, h;
	vr_plot_text_size(cr, f, f->small, bold, 0, lab, &w, &h);
	double x0 = ha == VR_RIGHT ? x - w : x, y0 = va == VR_BOTTOM ? y - h : y;
	if (x0 < a->x || x0 + w > a->x + a->w || y0 < a->y || y0 + h > a->y + a->h ||
	    !box_free(bx, x0, y0, x0 + w, y0 + h))
		return false;
	if (vr_plot_label(cr, f, f->small, bold, x, y, ha, va, VR_LABEL_AIR, lab))
		return true;
	bx->n--; /* not drawn: not taken */
	return false;
}

static bool crossing_label(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, struct boxes *bx, double px,
			   double py, const char *lab)
{
	return free_label(cr, f, a, bx, px + 5, py + 2, VR_LEFT, VR_TOP, false, lab) ||
	       free_label(cr, f, a, bx, px - 5, py - 2, VR_RIGHT, VR_BOTTOM, false, lab);
}

/* A natural frequency's dashed line with its label at the right end. */
static void frequency_line(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double hz, size_t mode,
			   struct boxes *bx)
{
	double x0, x1, y;
	vr_plot_map(a, a->xt.lo, hz, &x0, &y);
	vr_plot_map(a, a->xt.hi, hz, &x1, &y);
	cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
	cairo_set_line_width(cr, 0.6);
	double dash[2] = {3, 2};
	cairo_set_dash(cr, dash, 2, 0);
	cairo_move_to(cr, x0, y);
	cairo_line_to(cr, x1, y);
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	char lab[32];
	vr_format_subscript(lab, sizeof lab, "f", mode + 1);
	free_label(cr, f, a, bx, x1 - 2, y - 1, VR_RIGHT, VR_BOTTOM, false, lab);
}

/* The order line f = order N / 60 from the origin to the edge of the plot. */
static void order_line(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double order, struct boxes *bx)
{
	double xe = fmin(a->xt.hi, a->yt.hi * 60 / order), x0, y0, x1, y1;
	vr_plot_map(a, 0, 0, &x0, &y0);
	vr_plot_map(a, xe, xe * order / 60, &x1, &y1);
	cairo_set_source_rgb(cr, 0.0, 0.45, 0.70);
	cairo_set_line_width(cr, 1.2);
	cairo_move_to(cr, x0, y0);
	cairo_line_to(cr, x1, y1);
	cairo_stroke(cr);
	char lab[32];
	vr_format_num(lab, sizeof lab, order, 0, -3);
	strncat(lab, "×", sizeof lab - strlen(lab) - 1);
	free_label(cr, f, a, bx, x1 - 3, y1 + 2, VR_RIGHT, VR_TOP, true, lab);
}

/* A critical speed's circle, labelled with its speed where there is room. */
static void crossing(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, const struct vr_critical *k,
		     struct boxes *bx)
{
	double rpm = k->speed * 60 / (2 * M_PI), px, py;
	vr_plot_map(a, rpm, k->speed * k->order / (2 * M_PI), &px, &py);
	if (px > a->x + a->w + 0.5)
		return;
	cairo_new_path(cr);
	cairo_arc(cr, px, py, 3.2, 0, 2 * M_PI);
	if (k->inside) {
		cairo_set_source_rgb(cr, 0.84, 0.37, 0.0); /* vermillion: too close */
		cairo_fill_preserve(cr);
	} else {
		cairo_set_source_rgb(cr, 1, 1, 1);
		cairo_fill_preserve(cr);
	}
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	cairo_set_line_width(cr, 0.8);
	cairo_stroke(cr);
	char lab[48];
	vr_format_num(lab, sizeof lab, rpm, 0, -4);
	crossing_label(cr, f, a, bx, px, py, lab);
}

void vr_speedmap_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_criticals *cs = r->critical;
	double xmax, ymax, rpm = 60 / (2 * M_PI);
	char n[600];
	note(r, n, sizeof n);
	ranges(r, &xmax, &ymax);
	struct vr_axes a = {0};
	double nh = vr_figkit_footnote_room(cr, f, W, n);
	vr_plot_axes(cr, f, 0, 4, W, H - 4 - nh, 0, xmax, 0, ymax, false, 1, 1, true, true, "shaft speed (rpm)",
		     "frequency (Hz)", &a);
	operating(cr, f, &a, cs->operating * rpm, cs->margin);
	vr_plot_frame(cr, f, &a, true, true, "shaft speed (rpm)", "frequency (Hz)");
	cairo_save(cr);
	cairo_rectangle(cr, a.x, a.y, a.w, a.h);
	cairo_clip(cr);
	struct boxes bx = {.n = 0};
	for (size_t i = 0; i < cs->count; i++)
		if (cs->c[i].order == 1 && cs->c[i].speed * cs->c[i].order / (2 * M_PI) <= ymax)
			frequency_line(cr, f, &a, cs->c[i].speed / (2 * M_PI), cs->c[i].mode, &bx);
	double drawn[8];
	size_t nd = 0;
	for (size_t i = 0; i < cs->count; i++) { /* each order once */
		bool seen = false;
		for (size_t q = 0; q < nd; q++)
			seen |= drawn[q] == cs->c[i].order;
		if (!seen && nd < 8)
			order_line(cr, f, &a, drawn[nd++] = cs->c[i].order, &bx);
	}
	for (size_t i = 0; i < cs->count; i++)
		crossing(cr, f, &a, &cs->c[i], &bx);
	cairo_restore(cr);
	vr_figkit_footnote(cr, f, W, H, n);
}
