/* figkit — what the figure modules share: the options a figure draws
 * with, each DOF's name and line style, the series a multi-series plot
 * shows, legends, footnotes and markers.  The registry of figures
 * (figures.h) lists the modules; the modules need only this, so none of
 * them needs the registry.
 */
#ifndef VR_FIGKIT_H
#define VR_FIGKIT_H

#include <cairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "plot.h"
#include "results.h"

/* What a figure may show besides the results themselves. */
struct vr_figure_opts {
	const struct vr_fonts *fonts;
	const double *overlay_modal_amp;   /* n printed q_i0 to overlay, or NULL */
	const double *overlay_modal_phase; /* n printed phi_i (as printed), or NULL */
	const double *overlay_phi;	   /* n*n printed modal matrix (as modal.h's phi) */
	const char *overlay_label;	   /* legend text of the overlay */
};

/* Default exploded pair: the case's, else the two largest amplitudes in DOF order. */
void vr_figkit_exploded_pair(const struct vr_results *r, size_t pair[2]);

/* The height a footnote takes across width w, with the gap above it. */
double vr_figkit_footnote_room(cairo_t *cr, const struct vr_fonts *f, double w, const char *text);

/* A figure's footnote: small grey text across width w, its bottom at y. */
void vr_figkit_footnote(cairo_t *cr, const struct vr_fonts *f, double w, double y, const char *text);

/* The readable name of DOF j: "Head stock (x₁)". */
void vr_figkit_dof_name(const struct vr_results *r, size_t j, char *buf, size_t size);

#define VR_FIGKIT_SERIES 6 /* series in a multi-series plot: the largest responders */
/* A mass's line style in every figure: its rank by steady amplitude. */
size_t vr_figkit_dof_style(const struct vr_results *r, size_t j);
/* The DOFs a multi-series plot shows (largest first) and where each is among keep (at). */
size_t vr_figkit_series_dofs(const struct vr_results *r, const size_t *keep, size_t nkeep, size_t *idx, size_t *at);
/* The legend of those series along y. */
/* A legend of k named series in the styles given, along the top at y. */
void vr_figkit_legend(cairo_t *cr, const struct vr_fonts *f, double y, const char *const *names, const size_t *styles,
		      size_t k);
void vr_figkit_series_legend(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const size_t *idx,
			     size_t k, double y);
/* A vertical marker line at x with an optional label in text row `row` below the top edge. */
void vr_figkit_marker(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double x, const char *label,
		      bool strong, int row);

/* The DOFs the response figures draw (at most max, largest first), into idx. */
size_t vr_figkit_shown_dofs(const struct vr_results *r, size_t *idx, size_t max);
/* A legend of k names at (x, y); returns where it ends. */
double vr_figkit_legend_at(cairo_t *cr, const struct vr_fonts *f, double x, double y, const char *const *names,
			   const size_t *styles, size_t k);

#endif
