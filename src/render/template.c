/* template — the template schema and its loader; see template.h. */
#include "template.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#include "analyse.h"
#include "prescan.h"
#include <unistd.h>
#include "case.h"
#include "figures.h"
#include "schema.h"
#include "tables.h"
static const struct {
	bool needs_text; /* text: required */
	bool needs_name; /* name: required */
	unsigned needs;	 /* VR_NEED_* the section shows */
} kinds[] = {
	[S_TITLE] = {false, false, 0},	    [S_HEADING] = {true, false, 0},
	[S_PARAGRAPH] = {true, false, 0},   [S_FIGURE] = {false, true, 0},
	[S_TABLE] = {false, true, 0},	    [S_CONCLUSIONS] = {false, false, 0},
	[S_PROVENANCE] = {false, false, 0}, [S_PAGEBREAK] = {false, false, 0},
	[S_VALIDATION] = {true, false, 0},  [S_MEASURES] = {true, false, VR_NEED_MEASURES},
};
#define NKINDS		     (sizeof kinds / sizeof kinds[0])
#define VR_TEMPLATE_SECTIONS 200 /* a template with more sections is refused */

/* ---- the key tables (their types describe templates for the manual) --- */

static const char *const section_types[] = {
	[S_TITLE] = "title",	       [S_HEADING] = "heading",	    [S_PARAGRAPH] = "paragraph",
	[S_FIGURE] = "figure",	       [S_TABLE] = "table",	    [S_CONCLUSIONS] = "conclusions",
	[S_PROVENANCE] = "provenance", [S_PAGEBREAK] = "pagebreak", [S_VALIDATION] = "validation",
	[S_MEASURES] = "measures",
};
_Static_assert(VR_COUNT_OF(section_types) == NKINDS, "one word per section kind");
static const char *const whens[] = {"always", "excited", "modal"}, *const sizes[] = {"A4", "Letter"};
static const struct vr_type
	t_section_type = VR_T_CHOICE(section_types),
	t_when = VR_T_CHOICE(whens), t_size = VR_T_CHOICE(sizes),
	t_margin = {.kind = VR_TYPE_NUMBER, .unit = "pt", .lo = 18, .hi = 144, .min = true, .max = true},
	t_font = {.kind = VR_TYPE_NUMBER, .unit = "pt", .lo = 6, .hi = 36, .min = true, .max = true};
static const struct vr_field section_keys[] = {
	{"type", true, &t_section_type, NULL, "What the section is."},
	{"text", false, &vr_schema_t_text, NULL,
	 "Its words, with ${...} placeholders (required for heading, paragraph, validation and measures)."},
	{"name", false, &vr_schema_t_text, NULL, "The figure's or table's name (required for figure and table)."},
	{"caption", false, &vr_schema_t_text, "the figure's own", "A caption of its own, with ${...} placeholders."},
	{"when", false, &t_when, "always", "Which cases it is for: always, excited (a forcing) or modal (none)."},
};
static const struct vr_field margin_keys[] = {
	{"top", false, &t_margin, "56.7", "The top margin (pt)."},
	{"right", false, &t_margin, "56.7", "The right margin (pt)."},
	{"bottom", false, &t_margin, "62", "The bottom margin (pt)."},
	{"left", false, &t_margin, "56.7", "The left margin (pt)."},
};
static const struct vr_type t_margins = VR_T_MAP(margin_keys);
static const struct vr_field page_keys[] = {
	{"size", false, &t_size, "A4", "The paper size."},
	{"margins", false, &t_margins, NULL, "The margins."},
};
static const struct vr_field font_keys[] = {
	{"family", false, &vr_schema_t_text, "DejaVu Sans", "The font family every text is set in."},
	{"small", false, &t_font, "9", "The size of axis numbers and notes (pt)."},
	{"body", false, &t_font, "10", "The size of paragraphs and tables (pt)."},
	{"heading", false, &t_font, "11", "The size of headings (pt)."},
	{"title", false, &t_font, "16", "The size of the title (pt)."},
};
static const struct vr_type t_page = VR_T_MAP(page_keys), t_fonts = VR_T_MAP(font_keys),
			    t_section = VR_T_MAP(section_keys),
			    t_sections = VR_T_LIST(&t_section, 0, VR_TEMPLATE_SECTIONS);
static const struct vr_field template_keys[] = {
	{"name", false, &vr_schema_t_text, NULL, "The template's name."},
	{"page", false, &t_page, NULL, "The page."},
	{"fonts", false, &t_fonts, NULL, "The fonts."},
	{"sections", true, &t_sections, NULL, "The report's sections, in order."},
};
const struct vr_type vr_template_type = VR_T_MAP(template_keys);

struct tctx {
	struct vr_schema y; /* the document, its path, the diagnostic */
	struct vr_arena *a;
};

static enum vr_status terr(struct tctx *x, const yaml_node_t *n, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static enum vr_status terr(struct tctx *x, const yaml_node_t *n, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	enum vr_status s = vr_schema_vfail(&x->y, n, fmt, ap);
	va_end(ap);
	return s;
}

static yaml_node_t *tget(struct tctx *x, int id)
{
	return vr_schema_node(&x->y, id);
}

static const char *sval(const yaml_node_t *n)
{
	return n->type == YAML_SCALAR_NODE ? vr_schema_scalar(n) : NULL;
}

/* Walk a mapping with the case files' diagnostics: a likely typo gets
 * "did you mean". */
static enum vr_status tmap(struct tctx *x, yaml_node_t *m, const char *where, const struct vr_field *table, size_t n,
			   yaml_node_t **out)
{
	return vr_schema_fields(&x->y, m, where, table, n, out);
}

static enum vr_status tnum(struct tctx *x, yaml_node_t *n, const char *what, double lo, double hi, double *out)
{
	const char *why = "not a number";
	if (!sval(n) || !vr_schema_parse_number(sval(n), out, &why))
		return terr(x, n, "%s: %s (expected a number)", what, why);
	if (*out < lo || *out > hi)
		return terr(x, n, "%s is %s (expected %g to %g)", what, sval(n), lo, hi);
	return VR_OK;
}

static enum vr_status tstr(struct tctx *x, yaml_node_t *n, const char *what, char **out)
{
	const char *v = sval(n);
	if (!v || !*v)
		return terr(x, n, "%s is not text (expected a string)", what);
	*out = vr_doc_str(x->a, "%s", v);
	return VR_OK;
}

/* when: the kind of case a section is for (a modal analysis has no
 * response to show). */
static enum vr_status section_when(struct tctx *x, yaml_node_t *n, enum vr_section_when *out)
{
	for (size_t i = 0; i < 3; i++)
		if (sval(n) && !strcmp(sval(n), whens[i])) {
			*out = (enum vr_section_when)i;
			return VR_OK;
		}
	return terr(x, n, "when '%s' is not known (expected always, excited or modal)", sval(n) ? sval(n) : "?");
}

static enum vr_status parse_page(struct tctx *x, yaml_node_t *node, struct vr_template *t)
{
	yaml_node_t *p[2], *m[4];
	enum vr_status s;
	if ((s = tmap(x, node, "page", page_keys, 2, p)))
		return s;
	if (p[0]) {
		const char *sz = sval(p[0]);
		if (sz && !strcmp(sz, "A4")) {
			t->pw = 595.2756;
			t->ph = 841.8898;
		} else if (sz && !strcmp(sz, "Letter")) {
			t->pw = 612;
			t->ph = 792;
		} else {
			return terr(x, p[0], "page size '%s' is not known (expected A4 or Letter)", sz ? sz : "?");
		}
	}
	if (p[1]) {
		if ((s = tmap(x, p[1], "page.margins", margin_keys, 4, m)))
			return s;
		double *dst[4] = {&t->mt, &t->mr, &t->mb, &t->ml};
		for (int i = 0; i < 4; i++)
			if (m[i] && (s = tnum(x, m[i], "margin (pt)", 18, 144, dst[i])))
				return s;
	}
	return VR_OK;
}

static enum vr_status parse_fonts(struct tctx *x, yaml_node_t *node, struct vr_template *t)
{
	yaml_node_t *f[5];
	enum vr_status s;
	if ((s = tmap(x, node, "fonts", font_keys, 5, f)))
		return s;
	if (f[0]) {
		if (!sval(f[0]) || strlen(sval(f[0])) >= sizeof t->fonts.family)
			return terr(x, f[0], "font family is not a short name (expected e.g. DejaVu Sans)");
		snprintf(t->fonts.family, sizeof t->fonts.family, "%s", sval(f[0]));
	}
	double *dst[4] = {&t->fonts.small, &t->fonts.body, &t->fonts.heading, &t->fonts.title};
	for (int i = 0; i < 4; i++)
		if (f[i + 1] && (s = tnum(x, f[i + 1], "font size (pt)", 6, 36, dst[i])))
			return s;
	return VR_OK;
}

/* One section of the list: its type, texts and condition. */
static enum vr_status parse_section(struct tctx *x, yaml_node_t *n, struct vr_section *se)
{
	yaml_node_t *e[5];
	enum vr_status s;
	if ((s = tmap(x, n, "a section", section_keys, 5, e)))
		return s;
	se->line = n->start_mark.line + 1;
	se->col = n->start_mark.column + 1;
	if (!e[0])
		return terr(x, n, "a section has no type (expected type: title, heading, paragraph, ...)");
	size_t k = 0;
	while (k < NKINDS && !(sval(e[0]) && !strcmp(sval(e[0]), section_types[k])))
		k++;
	if (k == NKINDS)
		return terr(x, e[0],
			    "unknown section type '%s' (expected title, heading, paragraph, figure, table, "
			    "conclusions, validation, measures, provenance or pagebreak)",
			    sval(e[0]) ? sval(e[0]) : "?");
	se->kind = (enum vr_section_kind)k;
	if (kinds[k].needs_text && !e[1])
		return terr(x, n, "a %s section needs text (expected text: ...)", section_types[k]);
	if (kinds[k].needs_name && !e[2])
		return terr(x, n, "a %s section needs a name (expected name: ...)", section_types[k]);
	if ((e[1] && (s = tstr(x, e[1], "text", &se->text))) || (e[2] && (s = tstr(x, e[2], "name", &se->name))) ||
	    (e[3] && (s = tstr(x, e[3], "caption", &se->caption))))
		return s;
	if (e[4] && (s = section_when(x, e[4], &se->when)))
		return s;
	if (se->kind == S_FIGURE && !vr_figure_find(se->name)) {
		char list[200] = "";
		for (size_t j = 0; j < vr_nfigures; j++)
			snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", j ? ", " : "",
				 vr_figures[j].name);
		return terr(x, e[2], "unknown figure '%s' (expected one of: %s)", se->name, list);
	}
	if (se->kind == S_TABLE && !vr_table_known(se->name)) {
		char list[300];
		vr_table_names(list, sizeof list);
		return terr(x, e[2], "unknown table '%s' (expected one of: %s)", se->name, list);
	}
	return VR_OK;
}

static enum vr_status parse_template(struct tctx *x, yaml_node_t *root, struct vr_template *t)
{
	yaml_node_t *v[5];
	enum vr_status s;
	if ((s = tmap(x, root, "the template", template_keys, 4, v)))
		return s;
	t->pw = 595.2756;
	t->ph = 841.8898;
	t->mt = t->mr = t->ml = 56.7;
	t->mb = 62;
	t->fonts = vr_fonts_default;
	if ((v[1] && (s = parse_page(x, v[1], t))) || (v[2] && (s = parse_fonts(x, v[2], t))))
		return s;
	if (!v[3])
		return terr(x, root, "missing key 'sections' in the template (it is required)");
	if (v[3]->type != YAML_SEQUENCE_NODE)
		return terr(x, v[3], "sections is not a list (expected a list of sections)");
	size_t ns = (size_t)(v[3]->data.sequence.items.top - v[3]->data.sequence.items.start);
	if (ns > VR_TEMPLATE_SECTIONS)
		return terr(x, v[3], "%zu sections (expected at most %d: a report, not a book)", ns,
			    VR_TEMPLATE_SECTIONS);
	t->s = vr_doc_alloc(x->a, (ns ? ns : 1) * sizeof *t->s);
	if (!t->s)
		return vr_fail(x->y.d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	for (size_t i = 0; i < ns; i++) {
		if ((s = parse_section(x, tget(x, v[3]->data.sequence.items.start[i]), &t->s[i])))
			return s;
	}
	t->ns = ns;
	if (t->ml + t->mr > t->pw - 200 || t->mt + t->mb > t->ph - 200)
		return terr(x, v[1], "margins leave less than 200 pt for the content (expected smaller margins)");
	return VR_OK;
}

enum vr_status vr_template_load(const char *name, const char *dir, struct vr_template **out, struct vr_diag *d)
{
	*out = NULL;
	char path[4096];
	size_t len = strlen(name);
	if (strchr(name, '/') || (len > 5 && !strcmp(name + len - 5, ".yaml")))
		snprintf(path, sizeof path, "%s", name);
	else
		snprintf(path, sizeof path, "%s/%s.yaml", dir, name);
	char *bytes;
	size_t nbytes;
	/* a regular file under the case file's limits: a template is as
	 * untrusted as a case (an alias bomb made thousands of pages) */
	enum vr_status s = vr_prescan_read_file(path, VR_CASE_MAX_BYTES, "template", &bytes, &nbytes, d);
	if (s == VR_E_NOINPUT && access(path, F_OK))
		snprintf(d->msg, sizeof d->msg,
			 "cannot open template: %s (expected a template name such as report or paper, or a path)",
			 strerror(ENOENT));
	if (s) {
		free(bytes);
		return s;
	}
	s = vr_template_parse(path, bytes, nbytes, out, d);
	free(bytes);
	return s;
}

enum vr_status vr_template_parse(const char *path, const char *bytes, size_t nbytes, struct vr_template **out,
				 struct vr_diag *d)
{
	*out = NULL;
	enum vr_status s = vr_prescan(path, (const unsigned char *)bytes, nbytes, d);
	if (s)
		return s;
	struct vr_template *t = calloc(1, sizeof *t);
	yaml_parser_t parser;
	yaml_document_t doc;
	bool have_doc = false;
	if (!t || !yaml_parser_initialize(&parser)) {
		free(t);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	t->path = vr_doc_str(&t->arena, "%s", path);
	yaml_parser_set_input_string(&parser, (const unsigned char *)bytes, nbytes);
	if (!yaml_parser_load(&parser, &doc)) {
		s = vr_fail(d, VR_E_DATA, path, parser.problem_mark.line + 1, parser.problem_mark.column + 1,
			    "YAML: %s (expected a well-formed template)", parser.problem ? parser.problem : "error");
		goto done;
	}
	have_doc = true;
	yaml_node_t *root = yaml_document_get_root_node(&doc);
	if (!root) {
		s = vr_fail(d, VR_E_DATA, path, 1, 1, "the template is empty (expected page, fonts, sections)");
		goto done;
	}
	struct tctx x = {{&doc, t->path, d, NULL, (const unsigned char *)bytes, nbytes}, &t->arena};
	s = parse_template(&x, root, t);
	if (!s && t->arena.failed)
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
done:
	if (have_doc)
		yaml_document_delete(&doc);
	yaml_parser_delete(&parser);
	if (s) {
		vr_template_free(t);
		return s;
	}
	*out = t;
	return VR_OK;
}

unsigned vr_template_plan(const struct vr_template *t)
{
	unsigned plan = 0;
	for (size_t i = 0; t && i < t->ns; i++) {
		const struct vr_section *se = &t->s[i];
		plan |= kinds[se->kind].needs;
		if (se->kind == S_FIGURE)
			plan |= vr_figure_find(se->name)->needs;
		if (se->kind == S_TABLE)
			plan |= vr_table_needs(se->name);
	}
	return plan;
}

void vr_template_free(struct vr_template *t)
{
	if (!t)
		return;
	vr_doc_arena_free(&t->arena);
	free(t);
}

/* The comma list's item at p: its length into *n, and where the next
 * one starts (NULL after the last). */
static const char *list_item(const char *p, size_t *n)
{
	const char *e = strchr(p, ',');
	*n = e ? (size_t)(e - p) : strlen(p);
	return e ? e + 1 : NULL;
}

bool vr_template_listed(const char *list, const char *name)
{
	size_t len = strlen(name), n;
	for (const char *p = list, *next; p; p = next) {
		next = list_item(p, &n);
		if (n == len && !strncmp(p, name, n))
			return true;
	}
	return !list;
}

enum vr_status vr_template_select(struct vr_template *t, const char *list, struct vr_diag *d)
{
	char names[512] = "";
	for (size_t i = 0; i < vr_nfigures; i++)
		snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", i ? ", " : "",
			 vr_figures[i].name);
	size_t want = 0;
	for (const char *p = list, *next; p; p = next, want++) { /* every name known */
		size_t n;
		char one[64];
		next = list_item(p, &n);
		snprintf(one, sizeof one, "%.*s", (int)n, p);
		if (!vr_figure_find(one))
			return vr_fail(d, VR_E_USAGE, NULL, 0, 0,
				       "--figures: unknown figure '%s' (expected some of %s)", one, names);
	}
	struct vr_section *s = vr_doc_alloc(&t->arena, (t->ns + want) * sizeof *s);
	if (!s)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	size_t n = 0;
	for (size_t i = 0; i < t->ns; i++)
		if (t->s[i].kind != S_FIGURE || vr_template_listed(list, t->s[i].name))
			s[n++] = t->s[i];
	for (size_t i = 0; i < vr_nfigures; i++) {
		bool placed = false;
		for (size_t k = 0; k < n; k++)
			placed |= s[k].kind == S_FIGURE && !strcmp(s[k].name, vr_figures[i].name);
		if (!placed && vr_template_listed(list, vr_figures[i].name))
			s[n++] = (struct vr_section){
				.kind = S_FIGURE, .when = VR_WHEN_ALWAYS, .name = (char *)vr_figures[i].name};
	}
	t->s = s;
	t->ns = n;
	return VR_OK;
}
