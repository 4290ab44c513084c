/* sweepfig — the "frequency_response" and "speed_sweep" figures of the
 * registry in figures.c: a sweep's largest held responders against
 * frequency or motor speed.  Each computes its layout once (struct
 * sweep_fig) for its height and its drawing.
 */
#ifndef VR_SWEEPFIG_H
#define VR_SWEEPFIG_H

#include "figkit.h"

bool vr_sweepfig_has_frf(const struct vr_results *r);
bool vr_sweepfig_has_speed(const struct vr_results *r);
/* The frequency response figure's caption: what its curves are per unit of. */
const char *vr_sweepfig_frf_caption(const struct vr_results *r, char *buf, size_t size);
double vr_sweepfig_frf_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width);
double vr_sweepfig_speed_height(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width);
void vr_sweepfig_draw_frf(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W, double H);
void vr_sweepfig_draw_speed(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double W,
			    double H);

#endif
