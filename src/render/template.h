/* template — what a report shows and in what order, read from YAML.
 *
 * A template (templates/report.yaml) gives the page size and margins, the
 * fonts, and an ordered list of sections: title block, headings, paragraphs
 * with ${...} placeholders, figures, tables, conclusions, validation,
 * measures and a provenance block.  Every figure and table it names is
 * checked against its registry (figures.c, tables.c) when it is loaded, and
 * the template yields the plan: the analyses those need computed.
 */
#ifndef VR_TEMPLATE_H
#define VR_TEMPLATE_H

#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "doc.h"
#include "plot.h"

enum vr_section_kind {
	S_TITLE,
	S_HEADING,
	S_PARAGRAPH,
	S_FIGURE,
	S_TABLE,
	S_CONCLUSIONS,
	S_PROVENANCE,
	S_PAGEBREAK,
	S_VALIDATION,
	S_MEASURES
};

/* Which cases a section is for: every case, one with an excitation, or a
 * modal analysis (no excitation). */
enum vr_section_when { VR_WHEN_ALWAYS, VR_WHEN_EXCITED, VR_WHEN_MODAL };

struct vr_section {
	enum vr_section_kind kind;
	enum vr_section_when when;
	char *text;	  /* heading or paragraph text, with ${...} */
	char *name;	  /* figure or table name */
	char *caption;	  /* optional caption */
	size_t line, col; /* where the section is in the template */
};

struct vr_template {
	char *path;
	double pw, ph;	       /* page size, pt */
	double mt, mr, mb, ml; /* margins, pt */
	struct vr_fonts fonts;
	struct vr_section *s;
	size_t ns;
	struct vr_arena arena;
};

/* Load a template: name is a path (contains '/' or ends in .yaml) or the
 * name of a file in dir ("report" -> dir/report.yaml).  Errors carry the
 * template's FILE:LINE:COL (VR_E_DATA) or VR_E_NOINPUT. */
enum vr_status vr_template_load(const char *name, const char *dir, struct vr_template **out, struct vr_diag *d);
/* The same from the nbytes of a template's text (path names it in
 * diagnostics): the case file's limits, then the schema. */
enum vr_status vr_template_parse(const char *path, const char *bytes, size_t nbytes, struct vr_template **out,
				 struct vr_diag *d);
void vr_template_free(struct vr_template *t);

/* Keep only the figures named in the comma list (--figures): the
 * template's other figure sections go, and a named figure the template
 * does not place comes at its end.  An unknown name is VR_E_USAGE naming
 * the figures there are. */
enum vr_status vr_template_select(struct vr_template *t, const char *list, struct vr_diag *d);
/* Whether figure name is in the comma list (NULL: every figure is). */
bool vr_template_listed(const char *list, const char *name);

/* The analyses the template's figures, tables and sections show (VR_NEED_*
 * bits), which must run even when the case did not ask for them.  0 for
 * NULL. */
unsigned vr_template_plan(const struct vr_template *t);

/* A template's keys and what their values may be (schema.h), for the
 * manual. */
extern const struct vr_type vr_template_type;

#endif
