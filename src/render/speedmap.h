/* speedmap — the critical-speed map (interference diagram): natural
 * frequencies against shaft speed with a line for every forcing order,
 * their crossings marked as critical speeds, the operating speed and its
 * separation band.  Height and drawing for the figure registry. */
#ifndef VR_SPEEDMAP_H
#define VR_SPEEDMAP_H

#include <cairo.h>
#include <stdbool.h>

#include "figkit.h"
#include "results.h"

bool vr_speedmap_available(const struct vr_results *r);
double vr_speedmap_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width);
void vr_speedmap_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H);

#endif
