/* schematic — the model drawn as an engineer sketches it: masses as
 * blocks, springs as zigzags, dashpots, the floor hatched, forces as arrows;
 * a chain snakes across the page, a network is laid out by levels, and a
 * model too large to draw becomes the sparsity pattern of its stiffness
 * matrix.  One of the figures of figures.c; draws on any cairo_t.
 */
#include "schematic.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "format.h"
#include "modal.h"
#include "model.h"
#include "response.h"
#include "schemkit.h"
#include "schemnet.h"

#define LEVEL_H	 66.0 /* vertical layout: distance between levels */
#define BLOCK_H	 30.0 /* a block's height on the page */
#define MAX_TALL 6    /* more levels than this: lay the model out left to right */

/* Block sizes and canonical positions.  along[i] is a block's extent along
 * the levels, nt->bw[i] across them; pitch is the distance between levels. */
static void layout_net(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, struct vr_net *nt,
		       const struct vr_schemkit_orient *o, double *along, double *pitch, double *span)
{
	size_t n = nt->n;
	double widest = 0;
	nt->bar_px = 60; /* a bar to scale, at most 170 units from its centre to its farthest point */
	for (size_t i = 0; i < n; i++)
		if (nt->role[i] == VR_ROLE_BAR && nt->reach[i] > 0)
			nt->bar_px = fmin(nt->bar_px, 170 / nt->reach[i]);
	for (size_t i = 0; i < n; i++) {
		double w = nt->role[i] == VR_ROLE_HIDDEN ? 0 : vr_schemkit_block_width(cr, f, r, i);
		if (nt->role[i] == VR_ROLE_BAR)
			w = fmax(w, 2 * nt->reach[i] * nt->bar_px + 36);
		widest = fmax(widest, w);
		nt->bw[i] = o->horiz ? BLOCK_H : w;
		along[i] = o->horiz ? w : BLOCK_H;
	}
	*pitch = o->horiz ? widest + 62 : LEVEL_H;
	double gap = o->horiz ? 46 : 70;
	/* positions across: each level evenly over the widest level's span */
	*span = 0;
	for (int L = 1; L <= nt->levels; L++) {
		double sp = 0;
		for (size_t i = 0; i < n; i++)
			if (nt->level[i] == L)
				sp += nt->bw[i] + gap;
		*span = fmax(*span, sp);
	}
	for (int L = 1; L <= nt->levels; L++) {
		size_t cnt = 0, k = 0;
		for (size_t i = 0; i < n; i++)
			cnt += nt->level[i] == L;
		for (size_t i = 0; i < n; i++)
			if (nt->level[i] == L)
				nt->x[i] = *span * ((double)k++ + 0.5) / (double)cnt;
	}
	if (o->horiz)
		return;
	/* a block carrying several others is as wide as what it carries (a bed) */
	for (size_t i = 0; i < n; i++) {
		double lo = nt->x[i] - nt->bw[i] / 2, hi = nt->x[i] + nt->bw[i] / 2;
		size_t above = 0;
		for (size_t e = 0; e < nt->nlinks; e++) {
			const struct vr_link *l = &nt->links[e];
			size_t oth = l->a == i ? l->b : l->b == i ? l->a : VR_GROUND;
			above += oth != VR_GROUND && nt->level[oth] > nt->level[i];
		}
		for (size_t e = 0; e < nt->nlinks && above > 1; e++) {
			const struct vr_link *l = &nt->links[e];
			size_t oth = l->a == i ? l->b : l->b == i ? l->a : VR_GROUND;
			if (oth == VR_GROUND || nt->level[oth] <= nt->level[i])
				continue;
			lo = fmin(lo, nt->x[oth] - 14);
			hi = fmax(hi, nt->x[oth] + 14);
		}
		nt->x[i] = (lo + hi) / 2;
		nt->bw[i] = hi - lo;
	}
}

/* Natural size of the schematic on the page. */
static void schematic_size(const struct vr_net *nt, double span, double pitch, bool horiz, double *w, double *h)
{
	double length = (double)nt->levels * pitch + 20;
	*w = horiz ? length + 60 : span + 150;
	*h = horiz ? span + 50 : length + 50;
}

/* A long chain (one mass per level) turned and folded into rows, like text:
 * left to right, then right to left, the rows joined by a vertical spring. */
struct snake {
	size_t per_row; /* levels per row */
	double pitch;	/* distance between block centres along a row */
	double row_h;	/* distance between rows */
	double blockw;	/* block width */
};

static bool is_chain(const struct vr_net *nt)
{
	for (size_t i = 0; i < nt->n; i++)
		if (nt->role[i] != VR_ROLE_BLOCK)
			return false; /* a rigid body's bar needs the network's room */
	for (int L = 1; L <= nt->levels; L++) {
		size_t cnt = 0;
		for (size_t i = 0; i < nt->n; i++)
			cnt += nt->level[i] == L;
		if (cnt != 1)
			return false;
	}
	return true;
}

static void snake_pos(const struct snake *sn, int level, double *x, double *y)
{
	size_t k = (size_t)level - 1, row = k / sn->per_row, col = k % sn->per_row;
	if (row % 2)
		col = sn->per_row - 1 - col;
	*x = 40 + sn->blockw / 2 + (double)col * sn->pitch;
	*y = 20 + (double)row * sn->row_h;
}

#define SNAKE_SLOT 84.0 /* block width the rows are planned for (wider labels scale down) */

static void snake_geometry(double W, double blockw, size_t levels_, struct snake *sn)
{
	sn->blockw = fmax(blockw, SNAKE_SLOT);
	sn->pitch = sn->blockw + 64;
	sn->per_row = (size_t)fmax(1, floor((W - 40 - SNAKE_SLOT - 10) / (SNAKE_SLOT + 64)) + 1);
	if (sn->per_row > levels_)
		sn->per_row = levels_;
	sn->row_h = BLOCK_H + 78;
}

static void spring_label(cairo_t *cr, const struct vr_fonts *f, const struct vr_link *l, double x, double y,
			 enum vr_align ha, enum vr_valign va)
{
	char kbuf[48], cbuf[48], text[2 * VR_UNIT_NAME + 160], ku[VR_UNIT_NAME + 8], cu[VR_UNIT_NAME + 8];
	double ks = vr_units_pick(l->shown, l->kd, fabs(l->k), ku, sizeof ku),
	       cs = vr_units_pick(l->shown, l->cd, fabs(l->c), cu, sizeof cu);
	vr_format_num(kbuf, sizeof kbuf, l->k * ks, 0, -3);
	vr_format_num(cbuf, sizeof cbuf, l->c * cs, 0, -3);
	int len = snprintf(text, sizeof text, "%s%s%s %s", l->name, l->name[0] ? " " : "", kbuf, ku);
	if (l->c > 0)
		snprintf(text + len, sizeof text - (size_t)len, "\n%s %s", cbuf, cu);
	cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
	vr_plot_text(cr, f, f->small, false, x, y, ha, va, 0, text);
}

/* A spring (and dashpot beside it) between two page points, horizontal or vertical. */
static void element(cairo_t *cr, const struct vr_link *l, double x0, double y0, double x1, double y1)
{
	bool horiz = fabs(y1 - y0) < 1e-9;
	/* an orient in which the segment runs along canonical v */
	struct vr_schemkit_orient o = {.horiz = horiz, .vmax = horiz ? fmax(x0, x1) - 14 : 0};
	double u = horiz ? y0 : x0, v0 = horiz ? o.vmax + 14 - fmin(x0, x1) : fmin(y0, y1),
	       v1 = horiz ? o.vmax + 14 - fmax(x0, x1) : fmax(y0, y1);
	if (horiz) { /* v runs right to left when turned: swap so v0 < v1 */
		double t = v0;
		v0 = v1;
		v1 = t;
	}
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	cairo_set_line_width(cr, 0.9);
	if (l->k > 0 && l->c > 0) {
		double off = 7;
		vr_schemkit_line(cr, &o, u - off, v0 + 4, u + off, v0 + 4);
		vr_schemkit_line(cr, &o, u - off, v1 - 4, u + off, v1 - 4);
		vr_schemkit_line(cr, &o, u, v0, u, v0 + 4);
		vr_schemkit_line(cr, &o, u, v1 - 4, u, v1);
		cairo_stroke(cr);
		vr_schemkit_zigzag(cr, &o, u - off, v0 + 4, u - off, v1 - 4, l->coupling);
		vr_schemkit_dashpot(cr, &o, u + off, v0 + 4, v1 - 4);
	} else if (l->k != 0 || l->c == 0) {
		vr_schemkit_zigzag(cr, &o, u, v0, u, v1, l->coupling);
	} else {
		vr_schemkit_dashpot(cr, &o, u, v0, v1);
	}
}

static void draw_snake(cairo_t *cr, const struct vr_results *r, const struct vr_fonts *f, struct vr_net *nt, double W,
		       double H)
{
	size_t n = nt->n;
	double blockw = 0;
	for (size_t i = 0; i < n; i++)
		blockw = fmax(blockw, vr_schemkit_block_width(cr, f, r, i));
	struct snake sn;
	snake_geometry(W, blockw, (size_t)nt->levels, &sn);
	blockw = sn.blockw;
	size_t rows = ((size_t)nt->levels + sn.per_row - 1) / sn.per_row;
	double nh = 20 + (double)rows * sn.row_h, nw = 50 + sn.blockw + (double)(sn.per_row - 1) * sn.pitch;
	double scale = vr_plot_shrink(fmin((H - 24) / nh, W / nw));
	cairo_save(cr);
	cairo_scale(cr, scale, scale);
	for (size_t e = 0; e < nt->nlinks; e++) {
		const struct vr_link *l = &nt->links[e];
		size_t a = l->a == VR_GROUND ? l->b : l->a, b = l->a == VR_GROUND ? VR_GROUND : l->b;
		double xa, ya, xb, yb;
		snake_pos(&sn, nt->level[a], &xa, &ya);
		if (b == VR_GROUND) { /* to a wall on the left of the first block */
			double xw = 12;
			element(cr, l, xw, ya + BLOCK_H / 2, xa - blockw / 2, ya + BLOCK_H / 2);
			struct vr_schemkit_orient wall = {.horiz = true, .vmax = xw - 14};
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			vr_schemkit_hatch(cr, &wall, ya + BLOCK_H / 2, 0, 30);
			spring_label(cr, f, l, xw, ya + BLOCK_H + 4, VR_LEFT, VR_TOP);
			continue;
		}
		snake_pos(&sn, nt->level[b], &xb, &yb);
		if (fabs(ya - yb) < 1e-9) {
			double x0 = fmin(xa, xb) + blockw / 2, x1 = fmax(xa, xb) - blockw / 2, y = ya + BLOCK_H / 2;
			element(cr, l, x0, y, x1, y);
			spring_label(cr, f, l, (x0 + x1) / 2, ya + BLOCK_H + 4, VR_CENTER, VR_TOP);
		} else if (fabs(xa - xb) < 1e-9) {
			double y0 = fmin(ya, yb) + BLOCK_H, y1 = fmax(ya, yb);
			element(cr, l, xa, y0, xa, y1);
			/* on the inner side of the fold, so it never leaves the figure */
			bool right_edge = xa > 40 + sn.blockw;
			spring_label(cr, f, l, xa + (right_edge ? -16 : 16), (y0 + y1) / 2,
				     right_edge ? VR_RIGHT : VR_LEFT, VR_MIDDLE);
		} else { /* a spring across the fold: straight between the blocks */
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			struct vr_schemkit_orient id = {0};
			vr_schemkit_zigzag(cr, &id, xa, ya + BLOCK_H / 2, xb, yb + BLOCK_H / 2, l->coupling);
			spring_label(cr, f, l, (xa + xb) / 2, (ya + yb) / 2 + BLOCK_H / 2, VR_LEFT, VR_BOTTOM);
		}
	}
	for (size_t i = 0; i < n; i++) {
		double x, y;
		snake_pos(&sn, nt->level[i], &x, &y);
		vr_schemkit_mass_box(cr, f, r, i, x - blockw / 2, y, blockw, BLOCK_H);
		if (r->c->force_amp[i] > 0) { /* above the block, pointing along +x (right) */
			struct vr_schemkit_orient turned = {.horiz = true, .vmax = x + blockw / 2 - 14};
			vr_plot_rgb(cr, 1);
			cairo_set_line_width(cr, 1.4);
			vr_schemkit_arrow(cr, &turned, y - 6, blockw, 0);
			char t[VR_UNIT_NAME + 64];
			vr_schemkit_force_text(r, i, t, sizeof t);
			vr_plot_text(cr, f, f->small, true, x - blockw / 2 - 3, y - 6, VR_RIGHT, VR_MIDDLE, 0, t);
		}
	}
	cairo_restore(cr);
}

/* ---- the pattern of a large model ------------------------------------ */

#define MAX_DRAWN 40  /* more masses than this: the stiffness pattern instead of the network */
#define SPY_CELLS 160 /* at most this many cells a side; a cell holds a block of DOFs */

static double spy_side(double width)
{
	return fmin(width - 80, 330);
}

/* The stiffness matrix's sparsity pattern, the picture an FE analyst reads a
 * large model by: a cell is dark where K couples the DOFs it covers (shade:
 * the share of its entries that are non-zero), DOF 1 at the top left, the
 * forced DOFs marked along the top. */
static void draw_spy(cairo_t *cr, const struct vr_results *r, const struct vr_fonts *f, double W, double H)
{
	size_t n = r->c->n, g = n < SPY_CELLS ? n : SPY_CELLS, nnz = 0, band = 0, grounded = 0;
	const double *K = r->model->K;
	unsigned *cnt = calloc(g * g, sizeof *cnt);
	if (!cnt)
		return;
	double big = 0;
	for (size_t i = 0; i < n * n; i++) { /* plain compares: fmax is a libm call, 4 million of them at n = 2000 */
		double a = fabs(K[i]);
		big = a > big ? a : big;
	}
	for (size_t i = 0; i < n; i++) {
		grounded += r->model->k_ground[i] > 0;
		for (size_t j = 0; j < n; j++)
			if (fabs(K[i * n + j]) > 1e-14 * big) {
				nnz++;
				band = (i > j ? i - j : j - i) > band ? (i > j ? i - j : j - i) : band;
				cnt[(i * g / n) * g + j * g / n]++;
			}
	}
	double side = spy_side(W), per = (double)n / (double)g;
	struct vr_axes a = {0};
	/* rows run downwards: the y data are -row, labelled back as row */
	vr_plot_axes(cr, f, (W - side) / 2 - 40, 26, side + 40, side + 30, 0.5, (double)n + 0.5, -((double)n + 0.5),
		     -0.5, false, 1, -1, true, true, "DOF j", "DOF i", &a);
	double cw = a.w / (double)g, ch = a.h / (double)g;
	for (size_t bi = 0; bi < g; bi++)
		for (size_t bj = 0; bj < g; bj++) {
			unsigned c = cnt[bi * g + bj];
			if (!c)
				continue;
			double share = fmin(1, (double)c / (per * per)), shade = 0.75 - 0.65 * sqrt(share);
			cairo_set_source_rgb(cr, shade * 0.9, shade * 0.95, 0.35 + 0.65 * shade);
			cairo_rectangle(cr, a.x + (double)bj * cw, a.y + (double)bi * ch, fmax(cw, 0.6), fmax(ch, 0.6));
			cairo_fill(cr);
		}
	vr_plot_frame(cr, f, &a, true, true, "DOF j", "DOF i");
	vr_plot_rgb(cr, 1);
	size_t forced = 0;
	for (size_t j = 0; j < n; j++)
		if (r->c->force_amp[j] > 0) {
			double x = a.x + ((double)j + 0.5) / (double)n * a.w;
			cairo_move_to(cr, x, a.y - 2);
			cairo_line_to(cr, x - 3.5, a.y - 9);
			cairo_line_to(cr, x + 3.5, a.y - 9);
			cairo_close_path(cr);
			cairo_fill(cr);
			forced++;
		}
	char note[600], cells[96] = "";
	if (g < n)
		snprintf(cells, sizeof cells, "; a cell covers %.3g × %.3g DOFs", per, per);
	snprintf(note, sizeof note,
		 "Stiffness matrix K of the %zu masses: %zu non-zero entries, half-bandwidth %zu, %zu DOF%s grounded "
		 "(row sum ≠ 0)%s.%s Vermillion: the %zu forced DOF%s. The network itself is drawn when its labels "
		 "stay legible (at most %d masses).",
		 n, nnz, band, grounded, grounded == 1 ? "" : "s", cells,
		 r->model->physical_damping ? " The model has dashpots too (C)." : "", forced, forced == 1 ? "" : "s",
		 MAX_DRAWN);
	vr_figkit_footnote(cr, f, W, H, note);
	free(cnt);
}

/* How the model is drawn, decided once for its height and its drawing:
 * a sparsity picture of K beyond MAX_DRAWN masses, a chain folded into rows
 * when it is too tall, any other tall network turned on its side, else
 * upright with the ground at the bottom. */
enum view { VIEW_SPY, VIEW_SNAKE, VIEW_TURNED, VIEW_UPRIGHT };

struct plan {
	enum view view;
	struct vr_net nt; /* the network with its levels (not for VIEW_SPY) */
	bool ok;	  /* false: out of memory, nothing to draw */
	double height;
	/* VIEW_UPRIGHT, VIEW_TURNED: the layout the drawing uses (layout_net) */
	double *along, pitch, span, nw, nh;
};

static void plan_free(struct plan *pl)
{
	vr_schemnet_free(&pl->nt);
	free(pl->along);
}

/* The widest level's block count. */
static size_t widest_level(const struct vr_net *nt)
{
	size_t most = 0;
	for (int L = 1; L <= nt->levels; L++) {
		size_t cnt = 0;
		for (size_t i = 0; i < nt->n; i++)
			cnt += nt->level[i] == L;
		most = cnt > most ? cnt : most;
	}
	return most;
}

#define MIN_TEXT 6.5 /* pt: below this a drawn network is not legible; the compact view instead */

/* The scale a network drawing will need to fit width x height, from the
 * same layout the drawing does. */
/* Lay the network out once, for the legibility test and the drawing.
 * False: out of memory. */
static bool network_layout(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, struct plan *pl)
{
	if (!(pl->along = calloc(r->c->n, sizeof *pl->along)))
		return false;
	struct vr_schemkit_orient o = {.horiz = pl->view == VIEW_TURNED};
	layout_net(cr, f, r, &pl->nt, &o, pl->along, &pl->pitch, &pl->span);
	schematic_size(&pl->nt, pl->span, pl->pitch, o.horiz, &pl->nw, &pl->nh);
	return true;
}

static void plan_view(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width, struct plan *pl)
{
	*pl = (struct plan){.view = VIEW_SPY, .ok = true, .height = 200};
	if (r->c->n > MAX_DRAWN) {
		pl->height = spy_side(width) + 26 + 30 + 44;
		return;
	}
	if (!(pl->ok = vr_schemnet_build(r, &pl->nt))) {
		pl->height = fmin(fmax(pl->height, 140), 600);
		return;
	}
	struct vr_net *nt = &pl->nt;
	vr_schemnet_levels(nt);
	double h;
	if (nt->levels > MAX_TALL && is_chain(nt)) {
		struct snake sn;
		snake_geometry(width, SNAKE_SLOT, (size_t)nt->levels, &sn);
		size_t rows = ((size_t)nt->levels + sn.per_row - 1) / sn.per_row;
		pl->view = VIEW_SNAKE;
		h = 20 + (double)rows * sn.row_h + 16;
	} else if (nt->levels > MAX_TALL) {
		/* the across span does not depend on text when turned; the length
		 * needs the label widths: estimate 90 pt a block */
		double w, hh, span = (double)widest_level(nt) * (BLOCK_H + 46);
		schematic_size(nt, span, 90 + 62, true, &w, &hh);
		pl->view = VIEW_TURNED;
		h = hh * fmin(1, width / w) + 40;
	} else {
		pl->view = VIEW_UPRIGHT;
		h = (double)nt->levels * LEVEL_H + 90;
	}
	pl->height = fmin(fmax(h, 140), 600);
	if (pl->view == VIEW_SNAKE)
		return;
	if (!(pl->ok = network_layout(cr, f, r, pl)))
		return;
	if (fmin(1, fmin(width / pl->nw, (pl->height - 24) / pl->nh)) * f->small < MIN_TEXT) {
		pl->view = VIEW_SPY;
		pl->height = spy_side(width) + 26 + 30 + 44;
	}
}

double vr_schematic_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width)
{
	struct plan pl;
	plan_view(cr, f, r, width, &pl);
	plan_free(&pl);
	return pl.height;
}

/* Where the laid-out network sits in canonical (u along a level, v down
 * the levels) coordinates; o turns them onto the page. */
struct place {
	const struct vr_net *nt;
	const double *along; /* each block's length along v */
	double top, pitch, ground_v;
	struct vr_schemkit_orient o;
};

/* Off-diagonal mass terms (a consistent or lumped-rigid-body M): pairs
 * of masses whose inertia couples, as the count. */
static size_t mass_couplings(const struct vr_results *r)
{
	size_t n = r->c->n, k = 0;
	const double *M = r->model->M;
	for (size_t i = 0; i < n; i++)
		for (size_t j = i + 1; j < n; j++)
			k += M[i * n + j] != 0;
	return k;
}

/* A dotted line between the centres of two masses whose inertia couples. */
static void draw_mass_couplings(cairo_t *cr, const struct vr_results *r, const struct vr_net *nt, const double *along,
				const struct vr_schemkit_orient *o, double top, double pitch)
{
	size_t n = r->c->n;
	const double *M = r->model->M;
	cairo_save(cr);
	vr_plot_rgb(cr, 2);
	cairo_set_line_width(cr, 0.9);
	cairo_set_dash(cr, (double[]){1.2, 2.2}, 2, 0);
	for (size_t i = 0; i < n; i++)
		for (size_t j = i + 1; j < n; j++)
			if (M[i * n + j] != 0) {
				/* an arc out to the left of both blocks, clear of the springs between them */
				double vi = top + (double)(nt->levels - nt->level[i]) * pitch + along[i] / 2;
				double vj = top + (double)(nt->levels - nt->level[j]) * pitch + along[j] / 2;
				double ui = nt->x[i] - nt->bw[i] / 2, uj = nt->x[j] - nt->bw[j] / 2;
				double uc = fmin(ui, uj) - 16 - 4 * fabs(vi - vj) / pitch, x0, y0, x1, y1, x2, y2, x3,
				       y3;
				vr_schemkit_pt(o, ui, vi, &x0, &y0);
				vr_schemkit_pt(o, uc, vi, &x1, &y1);
				vr_schemkit_pt(o, uc, vj, &x2, &y2);
				vr_schemkit_pt(o, uj, vj, &x3, &y3);
				cairo_move_to(cr, x0, y0);
				cairo_curve_to(cr, x1, y1, x2, y2, x3, y3);
			}
	cairo_stroke(cr);
	cairo_restore(cr);
}

/* The floor's motion at a grounded element: a double arrow along x beside
 * the hatching, with y(t) where it has room. */
static void floor_motion(cairo_t *cr, const struct vr_fonts *f, const struct vr_schemkit_orient *o, double u, double v)
{
	vr_plot_rgb(cr, 1);
	cairo_set_line_width(cr, 1.1);
	vr_schemkit_arrow(cr, o, u + 21, v, v - 11);
	vr_schemkit_arrow(cr, o, u + 21, v, v + 11);
	double x, y;
	vr_schemkit_pt(o, u + 25, v, &x, &y);
	vr_plot_label(cr, f, f->small, false, x, y, o->horiz ? VR_CENTER : VR_LEFT, o->horiz ? VR_TOP : VR_MIDDLE,
		      VR_LABEL_AIR, "y(t)");
}

static double vtop(const struct place *pl, size_t i)
{
	return pl->top + (double)(pl->nt->levels - pl->nt->level[i]) * pl->pitch;
}

/* Spring, dashpot or both side by side for one link, with its label beside
 * it: right of it upright, below it turned. */
/* Where a link meets the bar at one of its ends: the bar's centre plus
 * the end's offset to scale (the upper end first); u elsewhere. */
static double lever_u(const struct vr_net *nt, const struct vr_link *l, size_t up, size_t lo, double u)
{
	for (int e = 0; e < 2; e++) {
		size_t end = e ? lo : up;
		if (end != VR_GROUND && nt->role[end] == VR_ROLE_BAR)
			return nt->x[end] + (end == l->a ? l->arm_a : l->arm_b) * nt->bar_px;
	}
	return u;
}

static void draw_link(cairo_t *cr, const struct vr_fonts *f, const struct place *pl, const struct vr_link *l)
{
	const struct vr_net *nt = pl->nt;
	const struct vr_schemkit_orient *o = &pl->o;
	size_t up = l->a, lo = l->b;
	if ((l->a != VR_GROUND && !nt->level[l->a]) || (l->b != VR_GROUND && !nt->level[l->b]))
		return; /* at a body's rotation, which its bar stands for */
	if (up == VR_GROUND || (lo != VR_GROUND && nt->level[lo] > nt->level[up])) {
		up = l->b;
		lo = l->a;
	}
	double u0 = nt->x[up], v0 = vtop(pl, up) + pl->along[up], u1, v1;
	bool across = lo != VR_GROUND && nt->level[lo] == nt->level[up];
	if (lo == VR_GROUND) {
		u1 = u0;
		v1 = pl->ground_v;
	} else if (across) {
		bool right = nt->x[lo] > nt->x[up];
		u0 = nt->x[up] + (right ? 1 : -1) * nt->bw[up] / 2;
		v0 = vtop(pl, up) + pl->along[up] / 2;
		u1 = nt->x[lo] - (right ? 1 : -1) * nt->bw[lo] / 2;
		v1 = v0;
	} else {
		/* straight where the blocks overlap, at the narrower one's centre */
		double ul = nt->x[lo] - nt->bw[lo] / 2 + 6, uh = nt->x[lo] + nt->bw[lo] / 2 - 6;
		u0 = fmin(fmax(nt->x[up], ul), uh);
		if (nt->bw[up] > nt->bw[lo])
			u0 = nt->x[lo];
		u1 = u0;
		v1 = vtop(pl, lo);
	}
	if (!across) /* on a bar: at its point, to scale along the body (the spring stays upright) */
		u0 = u1 = lever_u(nt, l, up, lo, u0);
	bool both = l->k > 0 && l->c > 0;
	double off = both && !across ? 7 : 0;
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	if (both && !across) {
		vr_schemkit_line(cr, o, u0 - off, v0 + 4, u0 + off, v0 + 4);
		vr_schemkit_line(cr, o, u1 - off, v1 - 4, u1 + off, v1 - 4);
		vr_schemkit_line(cr, o, u0, v0, u0, v0 + 4);
		vr_schemkit_line(cr, o, u1, v1 - 4, u1, v1);
		cairo_stroke(cr);
		vr_schemkit_zigzag(cr, o, u0 - off, v0 + 4, u1 - off, v1 - 4, l->coupling);
		vr_schemkit_dashpot(cr, o, u1 + off, v0 + 4, v1 - 4);
	} else if (l->k != 0 || l->c == 0) {
		vr_schemkit_zigzag(cr, o, u0, v0, u1, v1, l->coupling);
	} else {
		vr_schemkit_dashpot(cr, o, u0, v0, v1);
	}
	for (int e = 0; e < 2 && !across; e++) { /* the point it meets a bar at */
		size_t end = e ? lo : up;
		if (end == VR_GROUND || nt->role[end] != VR_ROLE_BAR)
			continue;
		double px, py;
		vr_schemkit_pt(o, e ? u1 : u0, e ? v1 : v0, &px, &py);
		cairo_arc(cr, px, py, 2.2, 0, 2 * M_PI);
		cairo_fill(cr);
	}
	if (lo == VR_GROUND)
		vr_schemkit_hatch(cr, o, u1, v1, 30);
	if (lo == VR_GROUND && l->moves)
		floor_motion(cr, f, o, u1, v1);
	double x, y;
	if (across) {
		vr_schemkit_pt(o, (u0 + u1) / 2, v0 - 6, &x, &y);
		spring_label(cr, f, l, x, y, o->horiz ? VR_LEFT : VR_CENTER, o->horiz ? VR_MIDDLE : VR_BOTTOM);
	} else {
		vr_schemkit_pt(o, fmax(u0, u1) + off + 7, (v0 + v1) / 2, &x, &y);
		spring_label(cr, f, l, x, y, o->horiz ? VR_CENTER : VR_LEFT, o->horiz ? VR_TOP : VR_MIDDLE);
	}
}

/* A mass block with its name and mass, and the force arrow beside it
 * (pointing along +x) when it is forced. */
/* A rigid body's bar: its centre of mass marked, each force on it an
 * arrow at its point along the bar. */
static void bar_marks(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const struct place *pl,
		      size_t i, double v)
{
	const struct vr_net *nt = pl->nt;
	const struct vr_schemkit_orient *o = &pl->o;
	double cx, cy; /* the centre of mass, an open circle on the bar's lower edge: offsets count from here */
	vr_schemkit_pt(o, nt->x[i], v + pl->along[i], &cx, &cy);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_arc(cr, cx, cy, 3, 0, 2 * M_PI);
	cairo_fill_preserve(cr);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	cairo_set_line_width(cr, 0.9);
	cairo_stroke(cr);
	for (size_t k = 0; k < r->c->nforces; k++) {
		const struct vr_force *fo = &r->c->forces[k];
		if (fo->dof != i)
			continue;
		double u = nt->x[i] + fo->arm * nt->bar_px, x, y;
		vr_plot_rgb(cr, 1);
		cairo_set_line_width(cr, 1.4);
		vr_schemkit_arrow(cr, o, u, v - 2, v - 26);
		char t[VR_UNIT_NAME + 64], fa[48], fu[VR_UNIT_NAME + 8];
		double sc = vr_results_unit(r, i, VR_DIM_FORCE, fo->amp, fu, sizeof fu);
		vr_format_num(fa, sizeof fa, fo->amp * sc, 0, -4);
		snprintf(t, sizeof t, fo->unbalance ? "m e %s" : "%s %s", fa, fo->unbalance ? "" : fu);
		vr_schemkit_pt(o, u + 4, v - 18, &x, &y);
		vr_plot_text(cr, f, f->small, true, x, y, VR_LEFT, VR_MIDDLE, 0, t);
		cairo_set_line_width(cr, 0.9);
	}
}

static void draw_block(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const struct place *pl,
		       size_t i)
{
	const struct vr_net *nt = pl->nt;
	const struct vr_schemkit_orient *o = &pl->o;
	if (nt->role[i] == VR_ROLE_HIDDEN)
		return;
	double xa, ya, xb, yb, v = vtop(pl, i);
	vr_schemkit_pt(o, nt->x[i] - nt->bw[i] / 2, v, &xa, &ya);
	vr_schemkit_pt(o, nt->x[i] + nt->bw[i] / 2, v + pl->along[i], &xb, &yb);
	double bx = fmin(xa, xb), by = fmin(ya, yb), bw = fabs(xb - xa), bh = fabs(yb - ya);
	vr_schemkit_mass_box(cr, f, r, i, bx, by, bw, bh);
	if (nt->role[i] == VR_ROLE_BAR) {
		bar_marks(cr, f, r, pl, i, v);
		return;
	}
	if (!(r->c->force_amp[i] > 0))
		return;
	double au = nt->x[i] - nt->bw[i] / 2 - 9;
	vr_plot_rgb(cr, 1);
	cairo_set_line_width(cr, 1.4);
	vr_schemkit_arrow(cr, o, au, v + pl->along[i] + 2, v - 8);
	char t[VR_UNIT_NAME + 64];
	vr_schemkit_force_text(r, i, t, sizeof t);
	double x, y;
	vr_schemkit_pt(o, au - 4, v + pl->along[i] / 2, &x, &y);
	vr_plot_text(cr, f, f->small, true, x, y, o->horiz ? VR_CENTER : VR_RIGHT, o->horiz ? VR_BOTTOM : VR_MIDDLE, 0,
		     t);
}

/* How the floor moves, in the note: one motion under every grounded
 * spring, or each support's. */
static void floor_words(const struct vr_case *c, char *buf, size_t size)
{
	static const char *const what[3] = {"moves", "moves with velocity", "moves with acceleration"};
	static const char *const unit[3] = {"m", "m/s", "m/s²"};
	size_t p = c->base_power, o = 0, moving = 0;
	bool fixed = false; /* a grounded spring or a support that no entry moves */
	for (size_t s = 0; s < c->nsupports; s++)
		moving += c->supports[s].moved;
	for (size_t i = 0; c->form == VR_FORM_TOPOLOGY && i < c->nsprings; i++)
		fixed |= c->springs[i].support == SIZE_MAX &&
			 (c->springs[i].a == VR_GROUND || c->springs[i].b == VR_GROUND);
	fixed |= moving < c->nsupports;
	bool all = !fixed && c->nsupports == 1;
	o += (size_t)snprintf(buf, size, " The floor %s", what[p]);
	for (size_t s = 0; s < c->nsupports && o < size; s++) {
		const struct vr_support *sup = &c->supports[s];
		double a = hypot(sup->y_re, sup->y_im), ph = atan2(sup->y_im, sup->y_re), sc = 1;
		const char *pre = "";
		char y[48], phs[48] = "";
		if (!sup->moved || (all && s > 0))
			continue;
		if (p == 0)
			sc = vr_format_si(a, &pre);
		vr_format_num(y, sizeof y, a * sc, 0, -4);
		if (fabs(ph) > 1e-12)
			vr_format_num(phs, sizeof phs, fabs(ph), 0, 3);
		o += (size_t)snprintf(buf + o, size - o, "%s %s %s%s sin(ωt%s%s)%s", s && !all ? ";" : "", y, pre,
				      unit[p],
				      !phs[0]  ? ""
				      : ph < 0 ? " − "
					       : " + ",
				      phs, all ? " under every grounded spring" : "");
		if (!all && sup->name) /* whose floor this is */
			o += (size_t)snprintf(buf + o, o < size ? size - o : 0, " under %s", sup->name);
		for (size_t i = 0, said = 0; !all && !sup->name && i < c->nsprings && o < size; i++)
			if (c->springs[i].support == s)
				o += (size_t)snprintf(buf + o, size - o, "%s%s", said++ ? ", " : " under ",
						      c->springs[i].name);
	}
	if (o < size)
		snprintf(buf + o, size - o, "%s.", fixed ? "; the rest of the floor is fixed" : "");
}

static void schematic_note(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const struct vr_net *nt,
			   bool horiz, double W, double H)
{
	char note[600], floor_[400] = "";
	if (r->c->base_given)
		floor_words(r->c, floor_, sizeof floor_);
	size_t mc = mass_couplings(r);
	if (mc)
		snprintf(floor_ + strlen(floor_), sizeof floor_ - strlen(floor_),
			 " Dotted: the %zu pair%s of masses the mass matrix couples (off-diagonal M).", mc,
			 mc == 1 ? "" : "s");
	bool forced = false;
	for (size_t j = 0; j < r->c->n; j++)
		forced |= r->c->force_amp[j] > 0;
	size_t rot = 0;
	for (size_t j = 0; j < r->c->n; j++)
		rot += vr_case_kind(r->c, j) == VR_ROTATION;
	const char *dir =
		horiz ? (is_chain(nt) ? "to the right (the chain is folded into rows to fit)" : "to the right")
		      : "upwards";
	char sense[200];
	if (rot == r->c->n)
		snprintf(sense, sizeof sense, "θ: rotations, positive counter-clockwise");
	else
		snprintf(sense, sizeof sense, "x positive %s%s", dir, rot ? "; θ: rotations, counter-clockwise" : "");
	snprintf(note, sizeof note, "%s. %s%s%s%s", sense,
		 r->c->form == VR_FORM_MATRICES
			 ? "Springs read off K: −K<sub>ij</sub> between i and j, the row sum to ground."
			 : "Springs as given in the case.",
		 !forced	 ? ""
		 : rot == 0	 ? " Arrows: harmonic forces F sin(ωt + phase)."
		 : rot < r->c->n ? " Arrows: harmonic forces and torques F sin(ωt + phase)."
				 : " Arrows: harmonic torques T sin(ωt + phase).",
		 r->model->physical_damping ? " Dashpots: viscous dampers." : "", floor_);
	if (r->c->nbodies && strlen(note) + 120 < sizeof note)
		snprintf(note + strlen(note), sizeof note - strlen(note),
			 " Bars: rigid bodies, with their springs and forces at their offsets to scale and the centre "
			 "of mass circled.");
	vr_figkit_footnote(cr, f, W, H, note);
}

/* The laid-out network, scaled to fit W x H. */
static void draw_network(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, struct plan *plan, double W,
			 double H)
{
	size_t n = r->c->n;
	struct vr_net *nt = &plan->nt;
	const double *along = plan->along;
	double pitch = plan->pitch, nw = plan->nw, nh = plan->nh;
	struct vr_schemkit_orient o = {.horiz = plan->view == VIEW_TURNED};
	struct place pl = {.nt = nt, .along = along, .top = 22, .pitch = pitch};
	pl.ground_v = pl.top + (double)(nt->levels - 1) * pitch;
	for (size_t i = 0; i < n; i++) /* the ground sits below the lowest block's foot */
		if (nt->level[i] == 1)
			pl.ground_v = fmax(pl.ground_v,
					   pl.top + (double)(nt->levels - 1) * pitch + along[i] + (o.horiz ? 40 : 36));
	o.vmax = pl.ground_v;
	pl.o = o;
	double scale = vr_plot_shrink(fmin(W / nw, (H - 24) / nh));
	cairo_save(cr);
	cairo_translate(cr, (W - nw * scale) / 2 + (o.horiz ? 0 : 40 * scale), (o.horiz ? 14 : 8) * scale);
	cairo_scale(cr, scale, scale);
	cairo_set_line_width(cr, 0.9);
	if (mass_couplings(r))
		draw_mass_couplings(cr, r, nt, along, &pl.o, pl.top, pitch);
	for (size_t e = 0; e < nt->nlinks; e++)
		draw_link(cr, f, &pl, &nt->links[e]);
	for (size_t i = 0; i < n; i++)
		draw_block(cr, f, r, &pl, i);
	cairo_restore(cr);
}

void vr_schematic_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *fo, double W, double H)
{
	const struct vr_fonts *f = fo->fonts;
	struct plan pl;
	plan_view(cr, f, r, W, &pl);
	if (pl.view == VIEW_SPY)
		draw_spy(cr, r, f, W, H);
	else if (pl.ok) {
		if (pl.view == VIEW_SNAKE)
			draw_snake(cr, r, f, &pl.nt, W, H);
		else
			draw_network(cr, f, r, &pl, W, H);
		schematic_note(cr, f, r, &pl.nt, pl.view != VIEW_UPRIGHT, W, H);
	}
	plan_free(&pl);
}
