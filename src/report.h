/* report — pages from a template: the PDF report and the standalone figures.
 *
 * The template's sections (template.h) become blocks of a document (doc.h)
 * whose words come from text.c and tables from tables.c.  Everything is laid out and
 * paginated before the first page is drawn, so the footer can say "page k of
 * N".  Output goes through struct vr_out (report.pdf, figures/NAME.svg and
 * .png); nothing is written outside it.
 */
#ifndef VR_REPORT_H
#define VR_REPORT_H

#include <stdbool.h>

#include "diag.h"
#include "figures.h"
#include "output.h"
#include "results.h"

struct vr_template;

/* Work to run beside the PDF's pages, on the figure thread before its
 * figures: the data exports, which then leave the PDF's critical path.  run
 * reports into its own diag; its error is returned first, as if it had run
 * before the report.  run may call vr_out_open and vr_out_close. */
struct vr_report_side {
	enum vr_status (*run)(void *ctx, struct vr_diag *d); /* NULL: none */
	void *ctx;
};

struct vr_report_opts {
	bool pdf, svg, png;		     /* what to write */
	double dpi;			     /* PNG resolution */
	const char *version;		     /* program version for the provenance */
	const char *blas;		     /* linear-algebra implementation, for the provenance */
	const struct vr_figure_opts *figure; /* overlays etc.; fonts come from the template */
	const struct vr_warning *warnings;   /* the run's warnings, for the provenance (may be NULL) */
	size_t nwarnings;
	long long when;	     /* the run's date, s since 1970 (the caller reads the clock) */
	bool reproducible;   /* when is SOURCE_DATE_EPOCH: it also dates the PDF */
	const char *figures; /* --figures: the standalone figures written, a comma list (NULL: every one) */
	struct vr_report_side side;
};

/* Write report.pdf (pdf), figures/NAME.svg (svg) and figures/NAME.png (png). */
enum vr_status vr_report_write(struct vr_out *o, const struct vr_template *t, const struct vr_results *r,
			       const struct vr_report_opts *opts, struct vr_diag *d);

#endif
