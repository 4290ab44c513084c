/* schemkit — the schematic's drawing primitives: springs as zigzags,
 * dashpots, hatched ground, arrows and mass blocks, and the words on them.
 *
 * The layout is computed in a canonical frame where the ground is at the
 * bottom and levels rise upwards (u across, v along, v downwards as on a
 * page).  A tall model (a long chain) is drawn turned by 90 degrees, ground
 * on the left; vr_schemkit_pt maps canonical points to the page and every
 * primitive goes through it, so springs, dashpots and hatching turn while
 * text stays upright.
 */
#ifndef VR_SCHEMKIT_H
#define VR_SCHEMKIT_H

#include <cairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "figkit.h"

struct vr_schemkit_orient {
	bool horiz;  /* ground on the left, levels to the right */
	double vmax; /* canonical v of the ground line */
};

/* A canonical point (u, v) on the page. */
void vr_schemkit_pt(const struct vr_schemkit_orient *o, double u, double v, double *x, double *y);
void vr_schemkit_line(cairo_t *cr, const struct vr_schemkit_orient *o, double u0, double v0, double u1, double v1);
/* A spring from (u0, v0) to (u1, v1), dashed for a what-if. */
void vr_schemkit_zigzag(cairo_t *cr, const struct vr_schemkit_orient *o, double u0, double v0, double u1, double v1,
			bool dashed);
/* A dashpot along canonical v at u: a cylinder (open box) and a piston. */
void vr_schemkit_dashpot(cairo_t *cr, const struct vr_schemkit_orient *o, double u, double v0, double v1);
/* The ground, w wide, centred at (u, v). */
void vr_schemkit_hatch(cairo_t *cr, const struct vr_schemkit_orient *o, double u, double v, double w);
/* An arrow from v0 to v1 at u (the head at v1). */
void vr_schemkit_arrow(cairo_t *cr, const struct vr_schemkit_orient *o, double u, double v0, double v1);
/* A force arrow's label: "50 N", a torque "5 N·m", in the display units. */
void vr_schemkit_force_text(const struct vr_results *r, size_t i, char *t, size_t size);
/* DOF i's "x₁ · 50 kg". */
void vr_schemkit_dof_mass(const struct vr_results *r, size_t i, char *buf, size_t size);
/* Is DOF i a rigid body's centre (drawn as a bar, with its rotation)? */
bool vr_schemkit_is_bar(const struct vr_results *r, size_t i);
/* A block's two lines: its name, and its mass (or inertia). */
void vr_schemkit_block_texts(const struct vr_results *r, size_t i, char *name, size_t nsize, char *sub, size_t ssize);
/* The width a block needs for its name and its mass line. */
double vr_schemkit_block_width(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, size_t i);
/* Mass i as a shaded box with its name over its mass line. */
void vr_schemkit_mass_box(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, size_t i, double bx,
			  double by, double bw, double bh);

#endif
