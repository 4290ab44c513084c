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
#include "reportopts.h"
#include "results.h"

struct vr_template;

/* Write report.pdf (pdf), figures/NAME.svg (svg) and figures/NAME.png (png). */
enum vr_status vr_report_write(struct vr_out *o, const struct vr_template *t, const struct vr_results *r,
			       const struct vr_report_opts *opts, struct vr_diag *d);

#endif
