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
#include "figkit.h"
#include "plot.h"
#include "results.h"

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

#endif
