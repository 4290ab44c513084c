/* plot — the drawing primitives every figure and table shares.
 *
 * Text (through Pango, so shaping, Unicode sub/superscripts and measurement
 * are real), "nice" 1-2-5 ticks, the one number formatter, SI prefixes, the
 * colour-blind-safe palette with line styles, axes laid out from measured
 * labels, and series drawn with a bounded per-column min/max envelope.  Every
 * function draws on a cairo_t in points and never knows the surface behind it.
 * Nothing here knows about vibration: that is the figures module.
 */
#ifndef VR_PLOT_H
#define VR_PLOT_H

#include <cairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "format.h"

#define VR_TICKS_MAX 24

struct vr_fonts {
	char family[64]; /* Pango family, e.g. "DejaVu Sans" */
	double small;	 /* tick labels, legends, table cells, pt */
	double body;	 /* paragraphs, panel titles, pt */
	double heading;	 /* section headings, figure titles, pt */
	double title;	 /* the report title, pt */
};

/* DejaVu Sans 9/10/11/16: on every Debian machine, good for A4 print. */
extern const struct vr_fonts vr_fonts_default;

enum vr_align { VR_LEFT, VR_CENTER, VR_RIGHT };
enum vr_valign { VR_TOP, VR_MIDDLE, VR_BOTTOM };

/* Measure (cr may be any context; nothing is drawn) or draw one line or a
 * wrapped block of text.  markup is Pango markup (escape & < >); width <= 0
 * means no wrapping.  Returns the extent in *w and *h (either may be NULL). */
void vr_plot_text_size(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double width, const char *markup,
		       double *w, double *h);
void vr_plot_text(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double x, double y, enum vr_align ha,
		  enum vr_valign va, double width, const char *markup);

/* Placement by construction: between vr_plot_place_begin and the end of
 * the cairo_t, every text vr_plot_text draws is recorded with its ink box,
 * and vr_plot_label draws an optional label only where it overprints none
 * of them and keeps air pt clear of them across (returns whether it did:
 * the caller tries another spot, or leaves the label out and says so).
 * vr_plot_place_overlaps counts the overprinting pairs recorded (first:
 * the first of them, for a message). */
void vr_plot_place_begin(cairo_t *cr);
size_t vr_plot_place_overlaps(cairo_t *cr, char *first, size_t size);
#define VR_LABEL_AIR 2.5 /* pt: ink boxes are tighter than glyph boxes */
bool vr_plot_label(cairo_t *cr, const struct vr_fonts *f, double size, bool bold, double x, double y, enum vr_align ha,
		   enum vr_valign va, double air, const char *markup);

/* A drawing shrunk to fit (a wide table, a long schematic) at s or the
 * next step below on a ladder of 1/32: on a PNG every text size under a
 * scale is a font of its own to find and load, and on the
 * ladder the shrunk drawings share them.  1 when s >= 1. */
double vr_plot_shrink(double s);

/* Fixed font options so text measures the same on PDF, SVG and PNG. */
void vr_plot_prepare(cairo_t *cr);

/* A context for measuring text where no drawing context is at hand (a
 * figure's height before its file exists): prepared as above; the caller
 * cairo_destroy()s it.  Never NULL (cairo returns an error object that
 * measures nothing instead). */
cairo_t *vr_plot_measurer(void);

/* cr draws with the measurer's laid-out texts: a text measured or drawn on
 * either, at any matrix, is laid out once.  cr's surface must give
 * the measurer's font options (a PDF's or an SVG's), and both stay on one
 * thread; the texts live until both are destroyed. */
void vr_plot_share_layouts(cairo_t *measurer, cairo_t *cr);

/* Ticks: multiples of a 1-2-5 step inside [lo, hi] (expand: widen lo/hi to
 * the enclosing ticks first), at most max of them, at least two. */
struct vr_ticks {
	double lo, hi;		/* axis range after expansion */
	double step;		/* tick spacing */
	size_t n;		/* number of ticks */
	double v[VR_TICKS_MAX]; /* tick values, ascending */
};
void vr_plot_ticks(double lo, double hi, size_t max, bool expand, struct vr_ticks *t);

/* Okabe–Ito palette and line styles: series i gets colour i and dash i, so
 * series stay apart in greyscale too. */
void vr_plot_style(cairo_t *cr, size_t i, double width);
void vr_plot_rgb(cairo_t *cr, size_t i);
#define VR_SOLID 0x1000 /* or'ed into a style: its colour, drawn solid (a panel's only series) */
#define VR_GREY	 100	/* the neutral grey of grids and frames; as a line style, dashed: a reference curve */

/* A plot area: data range, ticks and where it sits on the page. */
struct vr_axes {
	double x, y, w, h;	/* plot rectangle, pt (y downwards) */
	struct vr_ticks xt, yt; /* ticks, in data units */
	double xscale, yscale;	/* display factor for tick labels (SI prefix) */
	bool xlog, ylog;	/* set before vr_plot_axes: the data given are log10 of
				 * the values, ticks fall on decades labelled 10ⁿ */
};

/* Ask for ticks and room: given the outer box and data ranges, choose ticks
 * (measured so labels never overlap) and the plot rectangle inside the box.
 * xlabels/ylabels: whether tick labels are drawn; titles may be NULL. */
void vr_plot_axes(cairo_t *cr, const struct vr_fonts *f, double bx, double by, double bw, double bh, double xlo,
		  double xhi, double ylo, double yhi, bool yexpand, double xscale, double yscale, bool xlabels,
		  bool ylabels, const char *xtitle, const char *ytitle, struct vr_axes *a);

/* The one map from data to page coordinates. */
void vr_plot_map(const struct vr_axes *a, double x, double y, double *px, double *py);

/* Grid, frame, tick labels and titles for axes laid out by vr_plot_axes. */
void vr_plot_frame(cairo_t *cr, const struct vr_fonts *f, const struct vr_axes *a, bool xlabels, bool ylabels,
		   const char *xtitle, const char *ytitle);

#endif
