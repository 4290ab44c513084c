/* schemkit — the schematic's drawing primitives (see schemkit.h). */
#include "schemkit.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "case.h"
#include "format.h"
#include "response.h"

void vr_schemkit_pt(const struct vr_schemkit_orient *o, double u, double v, double *x, double *y)
{
	*x = o->horiz ? o->vmax - v + 14 : u;
	*y = o->horiz ? u : v;
}

void vr_schemkit_line(cairo_t *cr, const struct vr_schemkit_orient *o, double u0, double v0, double u1, double v1)
{
	double x, y;
	vr_schemkit_pt(o, u0, v0, &x, &y);
	cairo_move_to(cr, x, y);
	vr_schemkit_pt(o, u1, v1, &x, &y);
	cairo_line_to(cr, x, y);
}

void vr_schemkit_zigzag(cairo_t *cr, const struct vr_schemkit_orient *o, double u0, double v0, double u1, double v1,
			bool dashed)
{
	double x0, y0, x1, y1;
	vr_schemkit_pt(o, u0, v0, &x0, &y0);
	vr_schemkit_pt(o, u1, v1, &x1, &y1);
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
		double sp = lead + body * ((double)t + 0.5) / (2 * teeth), side = t % 2 ? -amp : amp;
		cairo_line_to(cr, x0 + ux * sp + nx * side, y0 + uy * sp + ny * side);
	}
	cairo_line_to(cr, x0 + ux * (len - lead), y0 + uy * (len - lead));
	cairo_line_to(cr, x1, y1);
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
}

/* A dashpot along canonical v at u: a cylinder (open box) and a piston. */
void vr_schemkit_dashpot(cairo_t *cr, const struct vr_schemkit_orient *o, double u, double v0, double v1)
{
	double mid = (v0 + v1) / 2, w = 5.5, hh = fmin(9, fabs(v1 - v0) * 0.3);
	vr_schemkit_line(cr, o, u, v0, u, mid - hh * 0.2);
	vr_schemkit_line(cr, o, u - w * 0.75, mid - hh * 0.2, u + w * 0.75, mid - hh * 0.2);
	vr_schemkit_line(cr, o, u - w, mid - hh, u - w, mid + hh);
	vr_schemkit_line(cr, o, u - w, mid + hh, u + w, mid + hh);
	vr_schemkit_line(cr, o, u + w, mid + hh, u + w, mid - hh);
	vr_schemkit_line(cr, o, u, mid + hh, u, v1);
	cairo_stroke(cr);
}

void vr_schemkit_hatch(cairo_t *cr, const struct vr_schemkit_orient *o, double u, double v, double w)
{
	cairo_set_line_width(cr, 1.1);
	vr_schemkit_line(cr, o, u - w / 2, v, u + w / 2, v);
	cairo_stroke(cr);
	cairo_set_line_width(cr, 0.6);
	for (double sp = u - w / 2 + 2; sp < u + w / 2; sp += 4.5)
		vr_schemkit_line(cr, o, sp, v, sp - 4, v + 5);
	cairo_stroke(cr);
}

/* An arrow from v0 to v1 at u (the head at v1). */
void vr_schemkit_arrow(cairo_t *cr, const struct vr_schemkit_orient *o, double u, double v0, double v1)
{
	double d = v1 > v0 ? 1 : -1, x, y;
	vr_schemkit_line(cr, o, u, v0, u, v1 - d * 5);
	cairo_stroke(cr);
	vr_schemkit_pt(o, u, v1, &x, &y);
	cairo_move_to(cr, x, y);
	vr_schemkit_pt(o, u - 3.2, v1 - d * 7, &x, &y);
	cairo_line_to(cr, x, y);
	vr_schemkit_pt(o, u + 3.2, v1 - d * 7, &x, &y);
	cairo_line_to(cr, x, y);
	cairo_close_path(cr);
	cairo_fill(cr);
}

/* A force arrow's label: "50 N", a torque "5 N·m", in the display units. */
void vr_schemkit_force_text(const struct vr_results *r, size_t i, char *t, size_t size)
{
	char fa[48], fu[VR_UNIT_NAME + 8];
	double v = r->c->force_amp[i], sc = vr_results_unit(r, i, VR_DIM_FORCE, v, fu, sizeof fu);
	vr_format_num(fa, sizeof fa, v * sc, 0, -4);
	snprintf(t, size, "%s %s", fa, fu);
}

/* DOF i's "x₁ · 50 kg". */
void vr_schemkit_dof_mass(const struct vr_results *r, size_t i, char *buf, size_t size)
{
	char m[48], xs[32], mu[VR_UNIT_NAME + 8];
	double v = r->model->M[i * r->c->n + i], sc = vr_results_unit(r, i, VR_DIM_MASS, v, mu, sizeof mu);
	vr_format_num(m, sizeof m, v * sc, 0, -4);
	vr_format_subscript(xs, sizeof xs, vr_results_coord(r, i), i + 1);
	snprintf(buf, size, "%s · %s %s", xs, m, mu);
}

/* Is DOF i a rigid body's centre (drawn as a bar, with its rotation)? */
bool vr_schemkit_is_bar(const struct vr_results *r, size_t i)
{
	for (size_t b = 0; b < r->c->nbodies; b++)
		if (r->c->bodies[b].dof == i)
			return true;
	return false;
}

void vr_schemkit_block_texts(const struct vr_results *r, size_t i, char *name, size_t nsize, char *sub, size_t ssize)
{
	char a[VR_UNIT_NAME + 100], b[VR_UNIT_NAME + 100] = "";
	bool bar = vr_schemkit_is_bar(r, i);
	vr_format_escape(name, nsize, r->c->labels[i]);
	vr_schemkit_dof_mass(r, i, a, sizeof a);
	if (bar)
		vr_schemkit_dof_mass(r, i + 1, b, sizeof b);
	snprintf(sub, ssize, "%s%s%s", a, bar ? ", " : "", b);
}

/* The width a block needs for its name and its mass line. */
double vr_schemkit_block_width(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, size_t i)
{
	char name[300], sub[320];
	double w1, w2;
	vr_schemkit_block_texts(r, i, name, sizeof name, sub, sizeof sub);
	vr_plot_text_size(cr, f, f->small, true, 0, name, &w1, NULL);
	vr_plot_text_size(cr, f, f->small, false, 0, sub, &w2, NULL);
	return fmax(w1, w2) + 12;
}

/* Mass i as a shaded box with its name over its mass line. */
void vr_schemkit_mass_box(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, size_t i, double bx,
			  double by, double bw, double bh)
{
	cairo_rectangle(cr, bx, by, bw, bh);
	cairo_set_source_rgb(cr, 0.93, 0.95, 0.98);
	cairo_fill_preserve(cr);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	cairo_set_line_width(cr, 1);
	cairo_stroke(cr);
	char name[300], sub[200];
	vr_schemkit_block_texts(r, i, name, sizeof name, sub, sizeof sub);
	vr_plot_text(cr, f, f->small, true, bx + bw / 2, by + bh / 2 + 0.5, VR_CENTER, VR_BOTTOM, 0, name);
	vr_plot_text(cr, f, f->small, false, bx + bw / 2, by + bh / 2, VR_CENTER, VR_TOP, 0, sub);
}
