/* modefig — the "modes" figure of the registry in figures.c.
 *
 * Up to MODE_PANELS modes in a grid of panels of one size, each with every
 * mass: a named bar each up to MODE_BARS masses, else phi against the mass
 * number (a marker at each up to MODE_MARKED), so a chain's half-sines read
 * as such.  Its layout is computed once and read by height and drawing.
 */
#ifndef VR_MODEFIG_H
#define VR_MODEFIG_H

#include "figkit.h"

double vr_modefig_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width);
void vr_modefig_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H);

#endif
