/* schematic — the "schematic" figure: the model as a sketch, or the
 * stiffness pattern of a large one.  Registered in figures.c. */
#ifndef VR_SCHEMATIC_H
#define VR_SCHEMATIC_H

#include <cairo.h>

#include "figkit.h"

double vr_schematic_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width);
void vr_schematic_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double width,
		       double height);

#endif
