/* text — the report's words, chosen from what the case has.
 *
 * Placeholders ${name} expanded for a template's headings and paragraphs;
 * the conclusions written from the numbers; the validation section with its
 * comparison table, notes and errata worded from the reason codes; the
 * precautionary measures; the provenance block.  Each adds blocks to the
 * document (doc.h); nothing here draws.
 */
#ifndef VR_TEXT_H
#define VR_TEXT_H

#include <stdbool.h>
#include <stddef.h>

#include "doc.h"
#include "plot.h"
#include "reportopts.h"
#include "results.h"

/* Expand ${name} placeholders of text for results r into buf (Pango markup,
 * values escaped).  Unknown names are an error at (file, line, col). */
enum vr_status vr_text_expand(const char *text, const struct vr_results *r, char *buf, size_t size, const char *file,
			      size_t line, size_t col, struct vr_diag *d);

void vr_text_conclusions(struct vr_doc *d, const struct vr_results *r, const struct vr_fonts *f);
/* The title block: title, description, source, the front matter of the
 * case's report: block with the report's date, the case file; then a
 * one-paragraph summary of the findings. */
void vr_text_front(struct vr_doc *d, const struct vr_results *r, const struct vr_report_opts *o,
		   const struct vr_fonts *f);
void vr_text_summary(struct vr_doc *d, const struct vr_results *r, const struct vr_fonts *f);
/* The report's date, YYYY-MM-DD: the case's report.date, else the run's. */
void vr_text_report_date(const struct vr_results *r, const struct vr_report_opts *o, char *buf, size_t size);
/* The PDF's creation date (ISO 8601): SOURCE_DATE_EPOCH to the second when
 * the run is reproducible, else the report's date at midnight UTC. */
void vr_text_pdf_date(const struct vr_results *r, const struct vr_report_opts *o, char *buf, size_t size);
void vr_text_provenance(struct vr_doc *d, const struct vr_results *r, const struct vr_report_opts *o,
			const struct vr_fonts *f);
void vr_text_measures(struct vr_doc *d, const struct vr_results *r, const char *heading, const struct vr_fonts *f);
void vr_text_validation(struct vr_doc *d, const struct vr_results *r, const char *heading, const struct vr_fonts *f,
			double cw, cairo_t *cr);

/* The erratum row i of a comparison gives, as one bullet of Pango markup
 * into out, worded from its reason codes; false when it gives none (a phase
 * reading is said once, at its first row, for every row it explains). */
bool vr_text_erratum(const struct vr_case *c, const struct vr_ref_result *rr, size_t i, char *out, size_t size);

#endif
