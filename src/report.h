/* report — pages from a template: the PDF report and the standalone figures.
 *
 * A template (YAML, see templates/report.yaml) gives the page size and
 * margins, the fonts, and an ordered list of sections: title block, headings,
 * paragraphs with ${...} placeholders, figures, tables, conclusions written
 * from the numbers, and a provenance block.  Everything is laid out and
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

/* Load a template: name is a path (contains '/' or ends in .yaml) or the
 * name of a file in dir ("report" -> dir/report.yaml).  Errors carry the
 * template's FILE:LINE:COL (VR_E_DATA) or VR_E_NOINPUT. */
enum vr_status vr_template_load(const char *name, const char *dir, struct vr_template **out,
				struct vr_diag *d);
void vr_template_free(struct vr_template *t);

/* The analyses the template's figures, tables and sections show (VR_NEED_*
 * bits), which must run even when the case did not ask for them.  0 for
 * NULL. */
unsigned vr_template_plan(const struct vr_template *t);

struct vr_report_opts {
	bool pdf, svg, png;   /* what to write */
	double dpi;           /* PNG resolution */
	const char *version;  /* program version for the provenance */
	const char *blas;     /* linear-algebra implementation, for the provenance */
	const struct vr_figure_opts *figure; /* overlays etc.; fonts come from the template */
	const struct vr_warning *warnings; /* the run's warnings, for the provenance (may be NULL) */
	size_t nwarnings;
};

/* Write report.pdf (pdf), figures/NAME.svg (svg) and figures/NAME.png (png). */
enum vr_status vr_report_write(struct vr_out *o, const struct vr_template *t,
			       const struct vr_results *r, const struct vr_report_opts *opts,
			       struct vr_diag *d);

/* Expand ${name} placeholders of text for results r into buf (Pango markup,
 * values escaped).  Unknown names are an error at (file, line, col). */
enum vr_status vr_report_expand(const char *text, const struct vr_results *r, char *buf,
				size_t size, const char *file, size_t line, size_t col,
				struct vr_diag *d);

/* The erratum row i of a comparison gives, as one bullet of Pango markup
 * into out, worded from its reason codes; false when it gives none (a phase
 * reading is said once, at its first row, for every row it explains). */
bool vr_report_erratum(const struct vr_case *c, const struct vr_ref_result *rr, size_t i, char *out, size_t size);

#endif
