/* figures — schematic, modes, responses and the exploded pair view. */
#include "figures.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "modal.h"
#include "model.h"

#define MAX_PANELS 24 /* beyond this the figures show the largest responders */

void vr_figure_dof_name(const struct vr_results *r, size_t j, char *buf, size_t size)
{
	char esc[256], sub[64];
	vr_plot_escape(esc, sizeof esc, r->c->labels[j]);
	vr_plot_subscript(sub, sizeof sub, "x", j + 1);
	snprintf(buf, size, "%s (%s)", esc, sub);
}

void vr_figure_exploded_pair(const struct vr_results *r, size_t pair[2])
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
static size_t shown_dofs(const struct vr_results *r, size_t *idx, size_t max)
{
	size_t n = r->c->n, k = 0;
	for (size_t j = 0; j < n; j++)
		idx[j] = j;
	if (n <= max)
		return n;
	for (size_t i = 0; i < max; i++) /* partial selection sort by amplitude */
		for (size_t j = i + 1; j < n; j++)
			if (r->h->amp[idx[j]] > r->h->amp[idx[i]]) {
				size_t t = idx[i];
				idx[i] = idx[j];
				idx[j] = t;
			}
	k = max;
	for (size_t i = 0; i < k; i++) /* back to DOF order */
		for (size_t j = i + 1; j < k; j++)
			if (idx[j] < idx[i]) {
				size_t t = idx[i];
				idx[i] = idx[j];
				idx[j] = t;
			}
	return k;
}

static void footnote(cairo_t *cr, const struct vr_fonts *f, double w, double y, const char *text)
{
	cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
	vr_plot_text(cr, f, f->small, false, 0, y, VR_LEFT, VR_BOTTOM, w, text);
}

static void conventions(const struct vr_results *r, char *buf, size_t size)
{
	char w[32], hz[32], rpm[32];
	vr_plot_format(w, sizeof w, r->h->omega, 0, 5);
	vr_plot_format(hz, sizeof hz, r->h->omega / (2 * M_PI), 0, 4);
	vr_plot_format(rpm, sizeof rpm, r->h->omega * 60 / (2 * M_PI), 0, 4);
	snprintf(buf, size,
		 "Steady state at ω = %s rad/s (%s Hz, %s rpm). Amplitudes A are 0-to-peak; "
		 "x(t) = A sin(ωt − φ), φ is the lag behind sin ωt.",
		 w, hz, rpm);
}

/* ---- schematic ------------------------------------------------------ */

struct link {
	size_t a, b;      /* DOF or VR_GROUND; a is the upper end after layout */
	double k, c;      /* N/m, N s/m */
	char name[32];    /* "k1", or "" */
	bool coupling;    /* off-diagonal of the wrong sign: not a spring */
};

struct net {
	size_t n, nlinks;
	struct link *links;
	int *level;       /* n, 1 = on the ground */
	double *x, *bw;   /* n block centre and width, layout units */
	int levels;
};

/* Springs as written (topology) or read off K and C (matrix form): an
 * off-diagonal -K_ij is a spring between i and j, the row sum a spring to
 * ground. */
static bool network(const struct vr_results *r, struct net *nt)
{
	const struct vr_case *c = r->c;
	const struct vr_model *m = r->model;
	size_t n = c->n, cap = c->form == VR_FORM_TOPOLOGY ? c->nsprings : n * (n + 1) / 2;
	nt->n = n;
	nt->nlinks = 0;
	nt->links = calloc(cap ? cap : 1, sizeof *nt->links);
	nt->level = calloc(n, sizeof *nt->level);
	nt->x = calloc(n, sizeof *nt->x);
	nt->bw = calloc(n, sizeof *nt->bw);
	if (!nt->links || !nt->level || !nt->x || !nt->bw)
		return false;
	if (c->form == VR_FORM_TOPOLOGY) {
		for (size_t i = 0; i < c->nsprings; i++) {
			struct link *l = &nt->links[nt->nlinks++];
			l->a = c->springs[i].a;
			l->b = c->springs[i].b;
			l->k = c->springs[i].stiffness;
			l->c = c->springs[i].damping;
			snprintf(l->name, sizeof l->name, "%s", c->springs[i].name ? c->springs[i].name : "");
		}
		return true;
	}
	for (size_t i = 0; i < n; i++) {
		double ks = 0, cs = 0;
		for (size_t j = 0; j < n; j++) {
			ks += m->K[i * n + j];
			cs += m->C[i * n + j];
		}
		for (size_t j = i + 1; j < n; j++)
			if (m->K[i * n + j] != 0 || m->C[i * n + j] != 0) {
				struct link *l = &nt->links[nt->nlinks++];
				l->a = i;
				l->b = j;
				l->k = -m->K[i * n + j];
				l->c = -m->C[i * n + j];
				l->coupling = l->k < 0 || l->c < 0;
			}
		double kscale = fabs(m->K[i * n + i]) + 1e-300, cscale = fabs(m->C[i * n + i]) + 1e-300;
		if (fabs(ks) > 1e-12 * kscale || fabs(cs) > 1e-12 * cscale) {
			struct link *l = &nt->links[nt->nlinks++];
			l->a = i;
			l->b = VR_GROUND;
			l->k = fabs(ks) > 1e-12 * kscale ? ks : 0;
			l->c = fabs(cs) > 1e-12 * cscale ? cs : 0;
			l->coupling = l->k < 0 || l->c < 0;
		}
	}
	return true;
}

static void net_free(struct net *nt)
{
	free(nt->links);
	free(nt->level);
	free(nt->x);
	free(nt->bw);
}

/* Levels by breadth-first search from the ground (level 0). */
static void levels(struct net *nt)
{
	size_t n = nt->n;
	for (size_t i = 0; i < n; i++)
		nt->level[i] = 0;
	int lv = 0;
	for (bool changed = true; changed;) {
		changed = false;
		for (size_t e = 0; e < nt->nlinks; e++) {
			struct link *l = &nt->links[e];
			for (int s = 0; s < 2; s++) {
				size_t u = s ? l->b : l->a, v = s ? l->a : l->b;
				if (u == VR_GROUND || nt->level[u])
					continue;
				int base = v == VR_GROUND ? 0 : nt->level[v];
				if (v == VR_GROUND || base) {
					nt->level[u] = base + 1;
					changed = true;
				}
			}
		}
		if (!changed) /* a floating part: start it on level 1 */
			for (size_t i = 0; i < n; i++)
				if (!nt->level[i]) {
					nt->level[i] = 1;
					changed = true;
					break;
				}
	}
	/* Two connected masses on one level read badly (the printed lathe K ties
	 * the bed to the floor, putting it beside its legs): lift the one with
	 * more neighbours, then keep everything that was above it above it. */
	int *d = malloc(n * sizeof *d);
	size_t *deg = calloc(n, sizeof *deg);
	if (d && deg) {
		memcpy(d, nt->level, n * sizeof *d);
		for (size_t e = 0; e < nt->nlinks; e++)
			if (nt->links[e].a != VR_GROUND && nt->links[e].b != VR_GROUND) {
				deg[nt->links[e].a]++;
				deg[nt->links[e].b]++;
			}
		for (size_t iter = 0; iter <= n; iter++) {
			bool changed = false;
			for (size_t e = 0; e < nt->nlinks; e++) {
				size_t u = nt->links[e].a, v = nt->links[e].b;
				if (u == VR_GROUND || v == VR_GROUND)
					continue;
				if (nt->level[u] == nt->level[v] && deg[u] != deg[v]) {
					nt->level[deg[u] > deg[v] ? u : v]++;
					changed = true;
				}
				if (d[u] > d[v] && nt->level[u] <= nt->level[v]) {
					nt->level[u] = nt->level[v] + 1;
					changed = true;
				} else if (d[v] > d[u] && nt->level[v] <= nt->level[u]) {
					nt->level[v] = nt->level[u] + 1;
					changed = true;
				}
			}
			if (!changed)
				break;
		}
	}
	free(d);
	free(deg);
	for (size_t i = 0; i < n; i++)
		if (nt->level[i] > lv)
			lv = nt->level[i];
	nt->levels = lv;
}

#define LEVEL_H 66.0 /* vertical distance between levels, layout units */
#define BLOCK_H 30.0

static double block_y(const struct net *nt, size_t i, double top)
{
	return top + (double)(nt->levels - nt->level[i]) * LEVEL_H;
}

static void zigzag(cairo_t *cr, double x0, double y0, double x1, double y1, bool dashed)
{
	double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
	if (len < 1)
		return;
	double ux = dx / len, uy = dy / len, nx = -uy, ny = ux;
	double lead = fmin(8, len * 0.2), body = len - 2 * lead, amp = 4.5;
	int teeth = 6;
	cairo_set_dash(cr, dashed ? (double[]){3, 2} : NULL, dashed ? 2 : 0, 0);
	cairo_move_to(cr, x0, y0);
	cairo_line_to(cr, x0 + ux * lead, y0 + uy * lead);
	for (int t = 0; t < 2 * teeth; t++) {
		double s = lead + body * ((double)t + 0.5) / (2 * teeth), side = t % 2 ? -amp : amp;
		cairo_line_to(cr, x0 + ux * s + nx * side, y0 + uy * s + ny * side);
	}
	cairo_line_to(cr, x0 + ux * (len - lead), y0 + uy * (len - lead));
	cairo_line_to(cr, x1, y1);
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
}

/* A dashpot: a cylinder (open box) and a piston, along a vertical segment. */
static void dashpot(cairo_t *cr, double x, double y0, double y1)
{
	double mid = (y0 + y1) / 2, w = 5.5, hh = fmin(9, fabs(y1 - y0) * 0.3);
	cairo_move_to(cr, x, y0);
	cairo_line_to(cr, x, mid - hh * 0.2);
	cairo_move_to(cr, x - w * 0.75, mid - hh * 0.2);
	cairo_line_to(cr, x + w * 0.75, mid - hh * 0.2);
	cairo_move_to(cr, x - w, mid - hh);
	cairo_line_to(cr, x - w, mid + hh);
	cairo_line_to(cr, x + w, mid + hh);
	cairo_line_to(cr, x + w, mid - hh);
	cairo_move_to(cr, x, mid + hh);
	cairo_line_to(cr, x, y1);
	cairo_stroke(cr);
}

static void hatch(cairo_t *cr, double x, double y, double w)
{
	cairo_set_line_width(cr, 1.1);
	cairo_move_to(cr, x - w / 2, y);
	cairo_line_to(cr, x + w / 2, y);
	cairo_stroke(cr);
	cairo_set_line_width(cr, 0.6);
	for (double s = x - w / 2 + 2; s < x + w / 2; s += 4.5) {
		cairo_move_to(cr, s, y);
		cairo_line_to(cr, s - 4, y + 5);
	}
	cairo_stroke(cr);
}

static void arrow(cairo_t *cr, double x, double y0, double y1)
{
	double d = y1 > y0 ? 1 : -1;
	cairo_move_to(cr, x, y0);
	cairo_line_to(cr, x, y1 - d * 5);
	cairo_stroke(cr);
	cairo_move_to(cr, x, y1);
	cairo_line_to(cr, x - 3.2, y1 - d * 7);
	cairo_line_to(cr, x + 3.2, y1 - d * 7);
	cairo_close_path(cr);
	cairo_fill(cr);
}

static void layout_net(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r,
		       struct net *nt, double *width)
{
	size_t n = nt->n;
	/* block widths from the labels */
	for (size_t i = 0; i < n; i++) {
		char name[300], sub[320];
		double w1, w2;
		vr_plot_escape(name, sizeof name, r->c->labels[i]);
		vr_plot_text_size(cr, f, f->small, true, 0, name, &w1, NULL);
		char m[48];
		vr_plot_format(m, sizeof m, r->model->M[i * n + i], 0, -4);
		char xs[32];
		vr_plot_subscript(xs, sizeof xs, "x", i + 1);
		snprintf(sub, sizeof sub, "%s · %s kg", xs, m);
		vr_plot_text_size(cr, f, f->small, false, 0, sub, &w2, NULL);
		nt->bw[i] = fmax(w1, w2) + 12;
	}
	/* x positions: each level evenly over the widest level's span */
	double span = 0;
	for (int L = 1; L <= nt->levels; L++) {
		double s = 0;
		for (size_t i = 0; i < n; i++)
			if (nt->level[i] == L)
				s += nt->bw[i] + 70;
		span = fmax(span, s);
	}
	for (int L = 1; L <= nt->levels; L++) {
		size_t cnt = 0, k = 0;
		for (size_t i = 0; i < n; i++)
			cnt += nt->level[i] == L;
		for (size_t i = 0; i < n; i++)
			if (nt->level[i] == L)
				nt->x[i] = span * ((double)k++ + 0.5) / (double)cnt;
	}
	/* a block carrying several others is as wide as what it carries (a bed) */
	for (size_t i = 0; i < n; i++) {
		double lo = nt->x[i] - nt->bw[i] / 2, hi = nt->x[i] + nt->bw[i] / 2;
		size_t above = 0;
		for (size_t e = 0; e < nt->nlinks; e++) {
			const struct link *l = &nt->links[e];
			size_t o = l->a == i ? l->b : l->b == i ? l->a : VR_GROUND;
			above += o != VR_GROUND && nt->level[o] > nt->level[i];
		}
		for (size_t e = 0; e < nt->nlinks && above > 1; e++) {
			const struct link *l = &nt->links[e];
			size_t o = l->a == i ? l->b : l->b == i ? l->a : VR_GROUND;
			if (o == VR_GROUND || nt->level[o] <= nt->level[i])
				continue;
			lo = fmin(lo, nt->x[o] - 14);
			hi = fmax(hi, nt->x[o] + 14);
		}
		nt->x[i] = (lo + hi) / 2;
		nt->bw[i] = hi - lo;
	}
	*width = span;
}

static double schematic_height(const struct vr_results *r, double width)
{
	(void)width;
	struct net nt = {0};
	double h = 200;
	if (network(r, &nt)) {
		levels(&nt);
		h = (double)nt.levels * LEVEL_H + 70;
	}
	net_free(&nt);
	return fmin(h, 600);
}

static void draw_schematic(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o,
			   double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	struct net nt = {0};
	size_t n = r->c->n;
	if (!network(r, &nt))
		goto done;
	levels(&nt);
	double span;
	layout_net(cr, f, r, &nt, &span);
	double natural_w = span + 150, natural_h = (double)nt.levels * LEVEL_H + 70;
	double scale = fmin(1, fmin(W / natural_w, H / natural_h));
	cairo_save(cr);
	cairo_translate(cr, (W - natural_w * scale) / 2 + 40 * scale, 8 * scale);
	cairo_scale(cr, scale, scale);
	double top = 22, ground_y = top + (double)nt.levels * LEVEL_H + 10;
	cairo_set_line_width(cr, 0.9);
	for (size_t e = 0; e < nt.nlinks; e++) {
		struct link *l = &nt.links[e];
		size_t up = l->a, lo = l->b;
		if (up == VR_GROUND || (lo != VR_GROUND && nt.level[lo] > nt.level[up])) {
			up = l->b;
			lo = l->a;
		}
		double x0 = nt.x[up], y0 = block_y(&nt, up, top) + BLOCK_H, x1, y1;
		bool horizontal = lo != VR_GROUND && nt.level[lo] == nt.level[up];
		if (lo == VR_GROUND) {
			x1 = x0;
			y1 = ground_y;
		} else if (horizontal) {
			bool right = nt.x[lo] > nt.x[up];
			x0 = nt.x[up] + (right ? 1 : -1) * nt.bw[up] / 2;
			y0 = block_y(&nt, up, top) + BLOCK_H / 2;
			x1 = nt.x[lo] - (right ? 1 : -1) * nt.bw[lo] / 2;
			y1 = y0;
		} else {
			/* vertical where the blocks overlap, at the narrower one's centre */
			double xl = nt.x[lo] - nt.bw[lo] / 2 + 6, xh = nt.x[lo] + nt.bw[lo] / 2 - 6;
			x0 = fmin(fmax(nt.x[up], xl), xh);
			x1 = x0;
			y1 = block_y(&nt, lo, top);
			if (nt.bw[up] > nt.bw[lo]) {
				x0 = nt.x[lo];
				x1 = x0;
			}
		}
		bool both = l->k > 0 && l->c > 0;
		double off = both && !horizontal ? 7 : 0;
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		if (both && !horizontal) {
			cairo_move_to(cr, x0 - off, y0 + 4);
			cairo_line_to(cr, x0 + off, y0 + 4);
			cairo_move_to(cr, x1 - off, y1 - 4);
			cairo_line_to(cr, x1 + off, y1 - 4);
			cairo_move_to(cr, x0, y0);
			cairo_line_to(cr, x0, y0 + 4);
			cairo_move_to(cr, x1, y1 - 4);
			cairo_line_to(cr, x1, y1);
			cairo_stroke(cr);
			zigzag(cr, x0 - off, y0 + 4, x1 - off, y1 - 4, l->coupling);
			dashpot(cr, x1 + off, y0 + 4, y1 - 4);
		} else if (l->k != 0 || l->c == 0) {
			zigzag(cr, x0, y0, x1, y1, l->coupling);
		} else {
			dashpot(cr, x0, y0, y1);
		}
		if (lo == VR_GROUND)
			hatch(cr, x1, y1, 30);
		/* label beside the element */
		char kbuf[48], cbuf[48], text[200];
		vr_plot_format(kbuf, sizeof kbuf, l->k, 0, -3);
		vr_plot_format(cbuf, sizeof cbuf, l->c, 0, -3);
		int len = snprintf(text, sizeof text, "%s%s%s N/m", l->name, l->name[0] ? " " : "", kbuf);
		if (l->c > 0)
			snprintf(text + len, sizeof text - (size_t)len, "\n%s N s/m", cbuf);
		cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
		double lx = fmax(x0, x1) + off + 7, ly = (y0 + y1) / 2;
		if (horizontal)
			vr_plot_text(cr, f, f->small, false, (x0 + x1) / 2, y0 - 6, VR_CENTER, VR_BOTTOM, 0, text);
		else
			vr_plot_text(cr, f, f->small, false, lx, ly, VR_LEFT, VR_MIDDLE, 0, text);
	}
	for (size_t i = 0; i < n; i++) {
		double y = block_y(&nt, i, top), x = nt.x[i] - nt.bw[i] / 2;
		cairo_rectangle(cr, x, y, nt.bw[i], BLOCK_H);
		cairo_set_source_rgb(cr, 0.93, 0.95, 0.98);
		cairo_fill_preserve(cr);
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		cairo_set_line_width(cr, 1);
		cairo_stroke(cr);
		char name[300], sub[200], m[48], xs[32];
		vr_plot_escape(name, sizeof name, r->c->labels[i]);
		vr_plot_format(m, sizeof m, r->model->M[i * n + i], 0, -4);
		vr_plot_subscript(xs, sizeof xs, "x", i + 1);
		snprintf(sub, sizeof sub, "%s · %s kg", xs, m);
		vr_plot_text(cr, f, f->small, true, nt.x[i], y + BLOCK_H / 2 + 0.5, VR_CENTER, VR_BOTTOM, 0,
			     name);
		vr_plot_text(cr, f, f->small, false, nt.x[i], y + BLOCK_H / 2, VR_CENTER, VR_TOP, 0, sub);
		if (r->c->force_amp[i] > 0) {
			/* force arrow beside the block, pointing along +x (up) */
			double ax = nt.x[i] - nt.bw[i] / 2 - 9;
			vr_plot_rgb(cr, 1);
			cairo_set_line_width(cr, 1.4);
			arrow(cr, ax, y + BLOCK_H + 2, y - 8);
			char fa[48], t[96];
			vr_plot_format(fa, sizeof fa, r->c->force_amp[i], 0, -4);
			snprintf(t, sizeof t, "%s N", fa);
			vr_plot_text(cr, f, f->small, true, ax - 4, y + BLOCK_H / 2, VR_RIGHT, VR_MIDDLE, 0, t);
		}
	}
	cairo_restore(cr);
	char note[400];
	snprintf(note, sizeof note,
		 "x positive upwards. %s Arrows: harmonic forces F sin(ωt + phase), amplitude in N.%s",
		 r->c->form == VR_FORM_MATRICES
			 ? "Springs read off K: −K<sub>ij</sub> between i and j, the row sum to ground."
			 : "Springs as given in the case.",
		 r->model->physical_damping ? " Dashpots: viscous dampers." : "");
	footnote(cr, f, W, H, note);
done:
	net_free(&nt);
}

/* ---- modes ---------------------------------------------------------- */

static size_t mode_cols(size_t n)
{
	return n == 1 ? 1 : n <= 12 ? 2 : 3;
}

static double modes_panel_h(size_t ndof)
{
	return 42 + 12.5 * (double)ndof;
}

static double modes_height(const struct vr_results *r, double width)
{
	(void)width;
	size_t n = r->c->n, shown = n < MAX_PANELS ? n : MAX_PANELS, dofs = n < 16 ? n : 16;
	size_t rows = (shown + mode_cols(shown) - 1) / mode_cols(shown);
	return (double)rows * modes_panel_h(dofs) + 30;
}

static void draw_modes(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o,
		       double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_modal *m = r->modes;
	size_t n = r->c->n, shown = n < MAX_PANELS ? n : MAX_PANELS;
	size_t cols = mode_cols(shown), rows = (shown + cols - 1) / cols;
	size_t idx[VR_MAX_DOF], nd = shown_dofs(r, idx, 16);
	double big = 0, namew = 0;
	for (size_t k = 0; k < shown; k++)
		for (size_t j = 0; j < nd; j++)
			big = fmax(big, fabs(m->phi[k * n + idx[j]]));
	for (size_t j = 0; j < nd; j++) {
		char name[300], esc[300];
		double w;
		vr_plot_escape(esc, sizeof esc, r->c->labels[idx[j]]);
		snprintf(name, sizeof name, "%s", esc);
		vr_plot_text_size(cr, f, f->small, false, 0, name, &w, NULL);
		namew = fmax(namew, w);
	}
	double gap = 16, pw = (W - gap * (double)(cols - 1)) / (double)cols, ph = modes_panel_h(nd);
	for (size_t k = 0; k < shown; k++) {
		double px = (double)(k % cols) * (pw + gap), py = (double)(k / cols) * ph;
		char title[256], w1[32], f1[32], sub[200] = "";
		vr_plot_format(w1, sizeof w1, m->omega[k], 0, 6);
		vr_plot_format(f1, sizeof f1, m->omega[k] / (2 * M_PI), 0, 5);
		snprintf(title, sizeof title, "Mode %zu — ω = %s rad/s (f = %s Hz)", k + 1, w1, f1);
		size_t g0 = m->group[k], gs = vr_modal_group_size(m, g0);
		if (k < m->rigid)
			snprintf(sub, sizeof sub, "rigid-body mode (ω = 0)%s",
				 gs > 1 ? ": any combination of the rigid modes is one too" : "");
		else if (gs > 1)
			snprintf(sub, sizeof sub, "degenerate modes %zu–%zu: only their span is unique",
				 g0 + 1, g0 + gs);
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		vr_plot_text(cr, f, f->small, true, px, py, VR_LEFT, VR_TOP, 0, title);
		if (sub[0]) {
			cairo_set_source_rgb(cr, 0.6, 0.2, 0.0);
			vr_plot_text(cr, f, f->small, false, px, py + 11, VR_LEFT, VR_TOP, 0, sub);
		}
		bool bottom = k / cols == rows - 1 || k + cols >= shown;
		struct vr_axes a;
		vr_plot_axes(cr, f, px + namew + 4, py + 24, pw - namew - 4, ph - 28, -big * 1.08, big * 1.08,
			     0, 1, false, 1, 1, true, false, "mass-normalised amplitude (1/√kg)", NULL, &a);
		a.yt.lo = 0;
		a.yt.hi = (double)nd;
		a.yt.n = 0;
		vr_plot_frame(cr, f, &a, bottom, false, bottom ? "mass-normalised amplitude (1/√kg)" : NULL,
			      NULL);
		double bar = fmin(8, a.h / (double)nd * 0.62);
		for (size_t j = 0; j < nd; j++) {
			double v = m->phi[k * n + idx[j]], x0, x1, y;
			vr_plot_map(&a, 0, (double)(nd - j) - 0.5, &x0, &y);
			vr_plot_map(&a, v, 0, &x1, &y);
			y = a.y + ((double)j + 0.5) * a.h / (double)nd;
			cairo_rectangle(cr, fmin(x0, x1), y - bar / 2, fabs(x1 - x0), bar);
			vr_plot_rgb(cr, v >= 0 ? 0 : 1);
			cairo_fill(cr);
			char esc[300];
			vr_plot_escape(esc, sizeof esc, r->c->labels[idx[j]]);
			cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
			vr_plot_text(cr, f, f->small, false, a.x - 4, y, VR_RIGHT, VR_MIDDLE, 0, esc);
		}
	}
	char note[300];
	snprintf(note, sizeof note,
		 "Mode shapes normalised so that ΦᵀMΦ = I; the largest component of each mode is positive "
		 "(blue ≥ 0, vermillion &lt; 0).%s",
		 n > shown ? " Only the first modes are drawn; all are in results.json." : "");
	footnote(cr, f, W, H, note);
}

/* ---- responses ------------------------------------------------------ */

static size_t resp_cols(size_t n)
{
	return n == 1 ? 1 : n <= 12 ? 2 : 3;
}

static double responses_height(const struct vr_results *r, double width)
{
	(void)width;
	size_t n = r->c->n < MAX_PANELS ? r->c->n : MAX_PANELS;
	size_t rows = (n + resp_cols(n) - 1) / resp_cols(n);
	return (double)rows * (n <= 6 ? 150 : 118) + 34;
}

/* The paper's response, taken literally: x = Phi q with q_i = q_i0 cos(w t - phi_i). */
static void overlay_at(const struct vr_results *r, const struct vr_figure_opts *o, size_t j,
		       double t, double *x)
{
	size_t n = r->c->n;
	double s = 0;
	for (size_t k = 0; k < n; k++)
		s += o->overlay_phi[k * n + j] * o->overlay_modal_amp[k] *
		     cos(r->h->omega * t - o->overlay_modal_phase[k]);
	*x = s;
}

static void legend(cairo_t *cr, const struct vr_fonts *f, double x, double y, const char *const *names,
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
}

static void draw_responses(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o,
			   double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_case *c = r->c;
	const struct vr_harmonic *h = r->h;
	size_t idx[VR_MAX_DOF], shown = shown_dofs(r, idx, MAX_PANELS);
	size_t cols = resp_cols(shown), rows = (shown + cols - 1) / cols, ns = c->samples;
	double *t = malloc(ns * sizeof *t), *y = malloc(ns * sizeof *y), *x = malloc(c->n * sizeof *x);
	double *yo = o->overlay_modal_amp ? malloc(ns * sizeof *yo) : NULL;
	if (!t || !y || !x || (o->overlay_modal_amp && !yo))
		goto done;
	double top = o->overlay_modal_amp ? 14 : 0;
	if (o->overlay_modal_amp) {
		const char *names[2] = {"exact steady state", o->overlay_label ? o->overlay_label : "as printed"};
		size_t styles[2] = {0, 1};
		legend(cr, f, 0, 5, names, styles, 2);
	}
	double gap = 18, pw = (W - gap * (double)(cols - 1)) / (double)cols;
	double ph = (H - 34 - top) / (double)rows;
	for (size_t i = 0; i < ns; i++)
		t[i] = c->t_start + (c->t_end - c->t_start) * (double)i / (double)(ns - 1);
	const char *tp;
	double ts = vr_plot_si(fmax(fabs(c->t_start), fabs(c->t_end)), &tp);
	char ttitle[32];
	snprintf(ttitle, sizeof ttitle, "t (%ss)", tp);
	for (size_t p = 0; p < shown; p++) {
		size_t j = idx[p];
		double px = (double)(p % cols) * (pw + gap), py = top + (double)(p / cols) * ph;
		double big = h->amp[j];
		for (size_t i = 0; i < ns; i++) {
			vr_harmonic_at(h, t[i], x);
			y[i] = x[j];
			if (yo) {
				overlay_at(r, o, j, t[i], &yo[i]);
				big = fmax(big, fabs(yo[i]));
			}
		}
		const char *yp;
		double ysc = vr_plot_si(big > 0 ? big : 1e-6, &yp);
		char name[400], ytitle[64], info[160], a[32], ph_[32], xs[32];
		vr_figure_dof_name(r, j, name, sizeof name);
		vr_plot_subscript(xs, sizeof xs, "x", j + 1);
		snprintf(ytitle, sizeof ytitle, "%s (%sm)", xs, yp);
		vr_plot_format(a, sizeof a, h->amp[j] * ysc, 0, 4);
		vr_plot_format(ph_, sizeof ph_, h->phase[j] * 180 / M_PI, 0.1, 0);
		snprintf(info, sizeof info, "A = %s %sm, φ = %s°", a, yp, ph_);
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		vr_plot_text(cr, f, f->small, true, px, py, VR_LEFT, VR_TOP, 0, name);
		cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
		vr_plot_text(cr, f, f->small, false, px + pw, py, VR_RIGHT, VR_TOP, 0, info);
		bool bottom = p / cols == rows - 1 || p + cols >= shown;
		struct vr_axes ax;
		double lim = big > 0 ? big * 1.05 : 1e-6;
		vr_plot_axes(cr, f, px, py + 13, pw, ph - 17, c->t_start, c->t_end, -lim, lim, true, ts, ysc,
			     true, true, ttitle, ytitle, &ax);
		vr_plot_frame(cr, f, &ax, bottom, true, bottom ? ttitle : NULL, ytitle);
		if (yo)
			vr_plot_series(cr, &ax, t, yo, ns, 1, 0.9);
		vr_plot_series(cr, &ax, t, y, ns, 0, 0.9);
	}
	char note[400];
	conventions(r, note, sizeof note);
	if (c->n > shown)
		strncat(note, " Only the largest responders are drawn; all are in time-response.csv.",
			sizeof note - strlen(note) - 1);
	footnote(cr, f, W, H, note);
done:
	free(t);
	free(y);
	free(x);
	free(yo);
}

/* ---- exploded pair -------------------------------------------------- */

static double exploded_height(const struct vr_results *r, double width)
{
	(void)r;
	(void)width;
	return 470;
}

static void peaks(cairo_t *cr, const struct vr_axes *a, const struct vr_harmonic *h, size_t j,
		  double t0, double t1, size_t style)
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

static void draw_exploded(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o,
			  double W, double H)
{
	const struct vr_fonts *f = o->fonts;
	const struct vr_harmonic *h = r->h;
	size_t pair[2], ns = 600;
	vr_figure_exploded_pair(r, pair);
	double T = 2 * M_PI / h->omega, t0 = r->c->t_start, t1 = t0 + 3 * T;
	double *t = malloc(ns * sizeof *t), *y0 = malloc(ns * sizeof *y0), *y1 = malloc(ns * sizeof *y1),
	       *x = malloc(r->c->n * sizeof *x);
	if (!t || !y0 || !y1 || !x)
		goto done;
	for (size_t i = 0; i < ns; i++) {
		t[i] = t0 + (t1 - t0) * (double)i / (double)(ns - 1);
		vr_harmonic_at(h, t[i], x);
		y0[i] = x[pair[0]];
		y1[i] = x[pair[1]];
	}
	double big = fmax(h->amp[pair[0]], h->amp[pair[1]]);
	const char *yp, *tp;
	double ysc = vr_plot_si(big > 0 ? big : 1e-6, &yp), ts = vr_plot_si(t1, &tp);
	char n0[400], n1[400], ytitle[64], ttitle[32];
	vr_figure_dof_name(r, pair[0], n0, sizeof n0);
	vr_figure_dof_name(r, pair[1], n1, sizeof n1);
	snprintf(ytitle, sizeof ytitle, "x (%sm)", yp);
	snprintf(ttitle, sizeof ttitle, "t (%ss)", tp);
	/* the phase lag between them, and the same as a time */
	double d = vr_wrap_pi(h->phase[pair[0]] - h->phase[pair[1]]);
	char lag[64], lagt[64], a0[32], a1[32], head[600];
	vr_plot_format(lag, sizeof lag, fabs(d) * 180 / M_PI, 0.1, 0);
	vr_plot_format(lagt, sizeof lagt, fabs(d) / h->omega * 1e3, 0.01, 0);
	vr_plot_format(a0, sizeof a0, h->amp[pair[0]] * ysc, 0, 4);
	vr_plot_format(a1, sizeof a1, h->amp[pair[1]] * ysc, 0, 4);
	snprintf(head, sizeof head, "%s %s %s by %s° (%s ms)", d >= 0 ? n0 : n1, "lags", d >= 0 ? n1 : n0,
		 lag, lagt);
	const char *names[2] = {n0, n1};
	size_t styles[2] = {0, 1};
	legend(cr, f, 0, 5, names, styles, 2);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	vr_plot_text(cr, f, f->small, true, W, 0, VR_RIGHT, VR_TOP, 0, head);
	double hover = (H - 40) * 0.44;
	struct vr_axes a;
	vr_plot_axes(cr, f, 0, 16, W, hover, t0, t1, -big * 1.15, big * 1.15, true, ts, ysc, true, true,
		     ttitle, ytitle, &a);
	vr_plot_frame(cr, f, &a, true, true, ttitle, ytitle);
	vr_plot_series(cr, &a, t, y0, ns, 0, 1.2);
	vr_plot_series(cr, &a, t, y1, ns, 1, 1.2);
	peaks(cr, &a, h, pair[0], t0, t1, 0);
	peaks(cr, &a, h, pair[1], t0, t1, 1);
	/* stacked: each on its own scale */
	double sy = 16 + hover + 10, sh = (H - 34 - sy) / 2;
	for (int k = 0; k < 2; k++) {
		size_t j = pair[k];
		const char *pp;
		double sc = vr_plot_si(h->amp[j] > 0 ? h->amp[j] : 1e-6, &pp);
		char yt[64], info[128], xs[32], av[32], pv[32];
		vr_plot_subscript(xs, sizeof xs, "x", j + 1);
		snprintf(yt, sizeof yt, "%s (%sm)", xs, pp);
		vr_plot_format(av, sizeof av, h->amp[j] * sc, 0, 4);
		vr_plot_format(pv, sizeof pv, h->phase[j] * 180 / M_PI, 0.1, 0);
		snprintf(info, sizeof info, "%s: A = %s %sm, φ = %s°", k ? n1 : n0, av, pp, pv);
		struct vr_axes b;
		double lim = h->amp[j] > 0 ? h->amp[j] * 1.25 : 1e-6;
		vr_plot_axes(cr, f, 0, sy + (double)k * sh + 12, W, sh - 12, t0, t1, -lim, lim, true, ts, sc,
			     true, true, ttitle, yt, &b);
		cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
		vr_plot_text(cr, f, f->small, false, b.x, sy + (double)k * sh, VR_LEFT, VR_TOP, 0, info);
		vr_plot_frame(cr, f, &b, k == 1, true, k == 1 ? ttitle : NULL, yt);
		vr_plot_series(cr, &b, t, k ? y1 : y0, ns, (size_t)k, 1.2);
		peaks(cr, &b, h, j, t0, t1, (size_t)k);
	}
	char note[400];
	conventions(r, note, sizeof note);
	strncat(note, " Three forcing periods; triangles mark the peaks.", sizeof note - strlen(note) - 1);
	footnote(cr, f, W, H, note);
done:
	free(t);
	free(y0);
	free(y1);
	free(x);
}

const struct vr_figure vr_figures[] = {
	{"schematic", "Lumped-mass model", schematic_height, draw_schematic},
	{"modes", "Natural modes", modes_height, draw_modes},
	{"responses", "Steady-state response of every mass", responses_height, draw_responses},
	{"exploded", "Exploded view of the two most excited masses", exploded_height, draw_exploded},
};
const size_t vr_nfigures = sizeof vr_figures / sizeof vr_figures[0];

const struct vr_figure *vr_figure_find(const char *name)
{
	for (size_t i = 0; i < vr_nfigures; i++)
		if (!strcmp(vr_figures[i].name, name))
			return &vr_figures[i];
	return NULL;
}
