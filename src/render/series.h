/* series — a data series as a polyline a reader cannot tell from every sample.
 *
 * Clipped to the axes, bounded in vertices by the plot's width, simplified
 * within a tolerance the eye cannot see and snapped to a grid Cairo's
 * fixed point keeps: a 10^6-sample history costs the PDF no more than a
 * plot's width of vertices.
 */
#ifndef VR_SERIES_H
#define VR_SERIES_H

#include <cairo.h>
#include <stddef.h>

#include "plot.h"

/* A polyline of n samples (x ascending), clipped to the plot.  When n exceeds
 * two points per column of 0.1 pt, each column is drawn as its first, min,
 * max and last sample: the picture is the same, the size is bounded by the
 * plot width.  Vertices that move the line by less than 0.03 pt are dropped.
 * Returns the number of vertices emitted. */
size_t vr_series_draw(cairo_t *cr, const struct vr_axes *a, const double *x, const double *y, size_t n, size_t style,
		      double width);

#endif
