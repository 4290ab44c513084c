/* series — a data series as a bounded polyline (see series.h). */
#include "series.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>

/* Polyline output with the points dropped that the eye cannot miss: from
 * the last vertex drawn, a run of points is left out while one segment
 * passes within SIMPLIFY_TOL of every one of them.  Each point a distance
 * d away allows the directions within asin(tol / d) of its own; the run
 * goes on while the next point lies in what every point before allows (the
 * wedge) and no nearer than the farthest, so a turning point ends it.  The
 * error is bounded over the whole run, not only each step's, and a straight
 * line of any length is two vertices.  0.1 pt is 0.035 mm on paper, a
 * ninth of a trace's width: at 500 dpi the peaks look as with every sample,
 * where 0.25 pt turned narrow peaks into corners. */
#define SIMPLIFY_TOL 0.1
/* Vertices land on a grid of 1/8 device unit (0.044 mm in a PDF): a
 * binary fraction survives cairo's 24.8 fixed point, so the PDF prints at
 * most three decimals, and equal coordinates repeat, which deflate finds. */
#define SNAP_GRID 0.125

struct poly {
	cairo_t *cr;
	size_t emitted;
	bool open;	       /* a subpath is being drawn */
	bool pending, aimed;   /* a point left out; the wedge has a direction */
	double lx, ly;	       /* last vertex drawn */
	double cx, cy;	       /* the run's end so far */
	double ax, ay, bx, by; /* the wedge's edges (poly_extends) */
	double far;	       /* the run's largest distance from (lx, ly) */
	double r[4];	       /* the clip: x0, y0, x1, y1 */
	bool started;	       /* (qx, qy) holds the previous point */
	double qx, qy;
};

static void poly_emit(struct poly *p, double x, double y)
{
	cairo_user_to_device(p->cr, &x, &y);
	x = round(x / SNAP_GRID) * SNAP_GRID;
	y = round(y / SNAP_GRID) * SNAP_GRID;
	cairo_device_to_user(p->cr, &x, &y);
	if (p->open)
		cairo_line_to(p->cr, x, y);
	else
		cairo_move_to(p->cr, x, y);
	p->open = true;
	p->emitted++;
	p->lx = x;
	p->ly = y;
	p->pending = p->aimed = false;
	p->far = 0;
}

/* Whether (x, y) can end the run, narrowing the wedge if so.  The wedge is
 * held as its two edges' unit vectors, (ax, ay) then (bx, by) turning
 * counterclockwise, less than a half turn apart (each point allows less
 * than a quarter turn either side): a direction is inside when it is left
 * of the first and right of the second, so no angle is ever computed. */
static bool poly_extends(struct poly *p, double x, double y)
{
	double dx = x - p->lx, dy = y - p->ly, d = sqrt(dx * dx + dy * dy);
	if (d < p->far)
		return false; /* it turns back */
	p->far = d;
	if (d <= SIMPLIFY_TOL)
		return true; /* any direction passes this close */
	double ux = dx / d, uy = dy / d, sn = SIMPLIFY_TOL / d, cs = sqrt(1 - sn * sn);
	double lx = ux * cs + uy * sn, ly = uy * cs - ux * sn; /* u turned back by asin(tol / d) */
	double hx = ux * cs - uy * sn, hy = uy * cs + ux * sn; /* and on by as much */
	if (!p->aimed) {
		p->aimed = true;
		p->ax = lx, p->ay = ly, p->bx = hx, p->by = hy;
		return true;
	}
	if (p->ax * uy - p->ay * ux < 0 || ux * p->by - uy * p->bx < 0)
		return false;
	if (p->ax * ly - p->ay * lx > 0)
		p->ax = lx, p->ay = ly;
	if (hx * p->by - hy * p->bx > 0)
		p->bx = hx, p->by = hy;
	return true;
}

static void poly_add(struct poly *p, double x, double y)
{
	if (!p->open) {
		poly_emit(p, x, y);
		return;
	}
	if (p->pending && !poly_extends(p, x, y)) {
		poly_emit(p, p->cx, p->cy);
		poly_extends(p, x, y); /* a fresh run starts at it */
	} else if (!p->pending) {
		poly_extends(p, x, y);
	}
	p->cx = x;
	p->cy = y;
	p->pending = true;
}

static void poly_end(struct poly *p)
{
	if (p->pending)
		poly_emit(p, p->cx, p->cy);
	p->open = false;
}

/* The part of the segment (x0, y0)-(x1, y1) inside rectangle r, as the
 * parameters t0 <= t1 along it (Liang and Barsky); false when none. */
static bool clip_segment(const double r[4], double x0, double y0, double x1, double y1, double *t0, double *t1)
{
	if (x0 >= r[0] && x1 >= r[0] && x0 <= r[2] && x1 <= r[2] && y0 >= r[1] && y1 >= r[1] && y0 <= r[3] &&
	    y1 <= r[3]) {
		*t0 = 0; /* inside, as most of a trace is: what the loop gives, without its divisions */
		*t1 = 1;
		return true;
	}
	double dx = x1 - x0, dy = y1 - y0;
	double pe[4] = {-dx, dx, -dy, dy}, qe[4] = {x0 - r[0], r[2] - x0, y0 - r[1], r[3] - y0};
	double a = 0, b = 1;
	for (int i = 0; i < 4; i++) {
		if (pe[i] == 0) {
			if (qe[i] < 0)
				return false; /* parallel to this edge and beyond it */
			continue;
		}
		double t = qe[i] / pe[i];
		if (pe[i] < 0)
			a = fmax(a, t);
		else
			b = fmin(b, t);
	}
	*t0 = a;
	*t1 = b;
	return a <= b;
}

/* A point of the trace, clipped: where the trace leaves the rectangle (the
 * panel widened by more than the stroke's half width, so no ink of what is
 * left out could reach into the panel) its subpath ends, and it starts anew
 * where the trace comes back.  A curve far off scale (the paper's printed
 * response at 25 times the exact one) costs the file nothing. */
static void poly_point(struct poly *p, double x, double y)
{
	double t0 = 0, t1 = 1, x0 = p->qx, y0 = p->qy;
	p->qx = x;
	p->qy = y;
	if (!p->started) {
		p->started = true;
		if (clip_segment(p->r, x, y, x, y, &t0, &t1))
			poly_add(p, x, y);
		return;
	}
	if (!clip_segment(p->r, x0, y0, x, y, &t0, &t1))
		return;
	double dx = x - x0, dy = y - y0;
	if (t0 > 0 || !p->open) {
		poly_end(p);
		poly_add(p, x0 + t0 * dx, y0 + t0 * dy);
	}
	poly_add(p, x0 + t1 * dx, y0 + t1 * dy);
	if (t1 < 1)
		poly_end(p);
}

size_t vr_series_draw(cairo_t *cr, const struct vr_axes *a, const double *x, const double *y, size_t n, size_t style,
		      double width)
{
	if (n == 0)
		return 0;
	double m = width + 1;
	struct poly p = {.cr = cr, .r = {a->x - m, a->y - m, a->x + a->w + m, a->y + a->h + m}};
	cairo_save(cr);
	cairo_rectangle(cr, a->x, a->y, a->w, a->h);
	cairo_clip(cr);
	vr_plot_style(cr, style, width);
	double per = 4.0; /* columns per point: no sample is drawn more than 0.25 pt (a thin line's width) from where it
			     is */
	size_t columns = (size_t)ceil(a->w * per);
	double px, py;
	if (n <= 4 * columns) { /* the envelope keeps up to 4 a column: no saving below that */
		for (size_t i = 0; i < n; i++) {
			vr_plot_map(a, x[i], y[i], &px, &py);
			poly_point(&p, px, py);
		}
	} else {
		/* per column: first, min and max in the order they occur, last */
		size_t i = 0;
		while (i < n) {
			vr_plot_map(a, x[i], y[i], &px, &py);
			long col = lround(floor((px - a->x) * per));
			size_t first = i, lo = i, hi = i, last = i;
			for (i++; i < n; i++) {
				double qx, qy;
				vr_plot_map(a, x[i], y[i], &qx, &qy);
				if (lround(floor((qx - a->x) * per)) != col)
					break;
				if (y[i] < y[lo])
					lo = i;
				if (y[i] > y[hi])
					hi = i;
				last = i;
			}
			size_t pick[4] = {first, lo < hi ? lo : hi, lo < hi ? hi : lo, last};
			for (int k = 0; k < 4; k++) {
				if (k && pick[k] == pick[k - 1])
					continue;
				vr_plot_map(a, x[pick[k]], y[pick[k]], &px, &py);
				poly_point(&p, px, py);
			}
		}
	}
	poly_end(&p);
	cairo_stroke(cr);
	cairo_restore(cr);
	return p.emitted;
}
