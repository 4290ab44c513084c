/* studyfig — the parameter study's figure: the lowest natural frequencies
 * and the tracked amplitudes against the parameter, the case's own value
 * marked.  Height and drawing for the figure registry. */
#ifndef VR_STUDYFIG_H
#define VR_STUDYFIG_H

#include <cairo.h>
#include <stdbool.h>

#include "figkit.h"
#include "results.h"

bool vr_studyfig_available(const struct vr_results *r);
double vr_studyfig_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width);
void vr_studyfig_draw(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H);

#endif
