/* reportopts — what a report is asked to write and what it says of the
 * run: the options vr_report_write takes (report.h) and the provenance
 * and dates the report's words read (text.h).  A header alone: the data
 * of one call, no behaviour.
 */
#ifndef VR_REPORTOPTS_H
#define VR_REPORTOPTS_H

#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "figkit.h"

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

#endif
