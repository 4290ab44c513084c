/* figures — the named figures of a report, drawn from finished results.
 *
 * Each figure has a natural height for a given width and draws onto any
 * cairo_t in points, from (0, 0) to (width, height); it never knows whether a
 * PDF page, an SVG file or a PNG is behind it, and it computes nothing that
 * the earlier stages should have (only the samples it plots).  The report
 * places figures on pages; standalone files use the same draw function.
 */
#ifndef VR_FIGURES_H
#define VR_FIGURES_H

#include <cairo.h>
#include <stdbool.h>

#include "analyse.h"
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

struct vr_figure {
	const char *name;  /* file stem (figures/<name>.svg) and template name */
	const char *title; /* default caption */
	/* the caption for these results when it must say what is left out (NULL: title) */
	const char *(*caption)(const struct vr_results *r, char *buf, size_t size);
	unsigned needs; /* VR_NEED_* analyses it draws (beyond the steady state) */
	double squeeze; /* the share of its natural height it may be drawn at to finish a page (1: none) */
	bool (*available)(const struct vr_results *r); /* NULL: always drawable */
	/* natural height at this width; cr (never NULL: vr_plot_measurer when
	 * there is no drawing context) only measures text, nothing is drawn */
	double (*height)(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, double width);
	void (*draw)(cairo_t *cr, const struct vr_results *r, const struct vr_figure_opts *o, double width,
		     double height);
};

extern const struct vr_figure vr_figures[];
extern const size_t vr_nfigures;

/* The default caption of fig for these results: its title, or, where the
 * figure draws only some masses of a large model, words that say which. */
const char *vr_figure_title(const struct vr_figure *fig, const struct vr_results *r, char *buf, size_t size);

/* The figure called name, or NULL. */
const struct vr_figure *vr_figure_find(const char *name);

/* Default exploded pair: the case's, else the two largest amplitudes in DOF order. */
void vr_figure_exploded_pair(const struct vr_results *r, size_t pair[2]);

/* The height a footnote takes across width w, with the gap above it. */
double vr_figure_footnote_room(cairo_t *cr, const struct vr_fonts *f, double w, const char *text);

/* A figure's footnote: small grey text across width w, its bottom at y. */
void vr_figure_footnote(cairo_t *cr, const struct vr_fonts *f, double w, double y, const char *text);

/* The readable name of DOF j: "Head stock (x₁)". */
void vr_figure_dof_name(const struct vr_results *r, size_t j, char *buf, size_t size);

/* Shared by the figure modules (figures.c, modefig.c, sweepfig.c). */
#define VR_FIGURE_SERIES 6 /* series in a multi-series plot: the largest responders */
/* A mass's line style in every figure: its rank by steady amplitude. */
size_t vr_figure_dof_style(const struct vr_results *r, size_t j);
/* The DOFs a multi-series plot shows (largest first) and where each is among keep (at). */
size_t vr_figure_series_dofs(const struct vr_results *r, const size_t *keep, size_t nkeep, size_t *idx, size_t *at);
/* The legend of those series along y. */
/* A legend of k named series in the styles given, along the top at y. */
void vr_figure_legend(cairo_t *cr, const struct vr_fonts *f, double y, const char *const *names, const size_t *styles,
		      size_t k);
void vr_figure_series_legend(cairo_t *cr, const struct vr_fonts *f, const struct vr_results *r, const size_t *idx,
			     size_t k, double y);
/* A vertical marker line at x with an optional label in text row `row` below the top edge. */
void vr_figure_marker(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, double x, const char *label,
		      bool strong, int row);

#endif
