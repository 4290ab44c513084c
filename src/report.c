/* report — template parsing, placeholders, tables, pagination and surfaces. */
#include "report.h"
#include "format.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <errno.h>
#include <glib.h>
#include <lapacke.h>
#include <math.h>
#include <pango/pango.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <yaml.h>

#include "case.h"
#include "modal.h"
#include "model.h"
#include "plot.h"
#include "measures.h"
#include "reference.h"
#include "refnote.h"

/* ---- a bump allocator: the report's strings and tables live and die together */

struct arena {
	struct chunk *head;
	bool failed; /* an allocation failed: report VR_E_NOMEM at the end */
};
struct chunk {
	struct chunk *next;
	size_t used, size;
	max_align_t data[];
};

static void *aalloc(struct arena *a, size_t size)
{
	size = (size + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
	if (!a->head || a->head->size - a->head->used < size) {
		size_t cs = size > 65536 ? size : 65536;
		struct chunk *c = malloc(sizeof *c + cs);
		if (!c) {
			a->failed = true;
			return NULL;
		}
		c->next = a->head;
		c->used = 0;
		c->size = cs;
		a->head = c;
	}
	void *p = (char *)a->head->data + a->head->used;
	a->head->used += size;
	memset(p, 0, size);
	return p;
}

static char *astr(struct arena *a, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static char *astr(struct arena *a, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int len = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	char *s = len >= 0 ? aalloc(a, (size_t)len + 1) : NULL;
	if (!s)
		return "";
	va_start(ap, fmt);
	vsnprintf(s, (size_t)len + 1, fmt, ap);
	va_end(ap);
	return s;
}

static void arena_free(struct arena *a)
{
	for (struct chunk *c = a->head, *n; c; c = n) {
		n = c->next;
		free(c);
	}
	a->head = NULL;
}

/* ---- templates ----------------------------------------------------- */

enum section_kind { S_TITLE, S_HEADING, S_PARAGRAPH, S_FIGURE, S_TABLE, S_CONCLUSIONS, S_PROVENANCE, S_PAGEBREAK, S_VALIDATION, S_MEASURES };

static const struct {
	const char *name;       /* type: in the template */
	bool needs_text;        /* text: required */
	bool needs_name;        /* name: required */
	unsigned needs;         /* VR_NEED_* the section shows */
} kinds[] = {
	[S_TITLE] = {"title", false, false},           [S_HEADING] = {"heading", true, false},
	[S_PARAGRAPH] = {"paragraph", true, false},    [S_FIGURE] = {"figure", false, true},
	[S_TABLE] = {"table", false, true},            [S_CONCLUSIONS] = {"conclusions", false, false},
	[S_PROVENANCE] = {"provenance", false, false}, [S_PAGEBREAK] = {"pagebreak", false, false},
	[S_VALIDATION] = {"validation", true, false},  [S_MEASURES] = {"measures", true, false, VR_NEED_MEASURES},
};
#define NKINDS (sizeof kinds / sizeof kinds[0])

/* Tables a template may name. */
static const char *const table_names[] = {"model",	    "matrices",    "frequencies", "modal",
					  "amplitudes",	    "checks",	   "critical_speeds", "transient",
					  "damping",	    "sensitivity", "measures"};
#define NTABLES (sizeof table_names / sizeof table_names[0])
/* What each table needs computed, in table_names' order. */
static const unsigned table_needs[NTABLES] = {[6] = VR_NEED_SPEED, [7] = VR_NEED_TRANSIENT, [9] = VR_NEED_MEASURES,
					      [10] = VR_NEED_MEASURES};

struct section {
	enum section_kind kind;
	char *text;         /* heading or paragraph text, with ${...} */
	char *name;         /* figure or table name */
	char *caption;      /* optional caption */
	size_t line, col;   /* where the section is in the template */
};

struct vr_template {
	char *path;
	double pw, ph;                  /* page size, pt */
	double mt, mr, mb, ml;          /* margins, pt */
	struct vr_fonts fonts;
	struct section *s;
	size_t ns;
	struct arena arena;
};

struct tctx {
	yaml_document_t *doc;
	const char *file;
	struct vr_diag *d;
	struct arena *a;
};

static enum vr_status terr(struct tctx *x, const yaml_node_t *n, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static enum vr_status terr(struct tctx *x, const yaml_node_t *n, const char *fmt, ...)
{
	char msg[600];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	return vr_fail(x->d, VR_E_DATA, x->file, n->start_mark.line + 1, n->start_mark.column + 1, "%s", msg);
}

static yaml_node_t *tget(struct tctx *x, int id)
{
	return yaml_document_get_node(x->doc, id);
}

static const char *sval(const yaml_node_t *n)
{
	return n->type == YAML_SCALAR_NODE ? (const char *)n->data.scalar.value : NULL;
}

/* Walk a mapping, accepting only the keys in allowed[]. */
static enum vr_status tmap(struct tctx *x, yaml_node_t *m, const char *where,
			   const char *const *allowed, size_t nallowed, yaml_node_t **out)
{
	if (m->type != YAML_MAPPING_NODE)
		return terr(x, m, "%s is not a mapping (expected key: value pairs)", where);
	for (size_t i = 0; i < nallowed; i++)
		out[i] = NULL;
	for (yaml_node_pair_t *p = m->data.mapping.pairs.start; p < m->data.mapping.pairs.top; p++) {
		yaml_node_t *k = tget(x, p->key);
		size_t i = 0;
		while (i < nallowed && !(sval(k) && !strcmp(sval(k), allowed[i])))
			i++;
		if (i == nallowed) {
			char list[300] = "";
			for (size_t j = 0; j < nallowed; j++)
				snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", j ? ", " : "", allowed[j]);
			return terr(x, k, "unknown key '%s' in %s (expected one of: %s)", sval(k) ? sval(k) : "?",
				    where, list);
		}
		if (out[i])
			return terr(x, k, "duplicate key '%s' in %s (expected each key once)", allowed[i], where);
		out[i] = tget(x, p->value);
	}
	return VR_OK;
}

static enum vr_status tnum(struct tctx *x, yaml_node_t *n, const char *what, double lo, double hi,
			   double *out)
{
	const char *why = "not a number";
	if (!sval(n) || !vr_parse_number(sval(n), out, &why))
		return terr(x, n, "%s: %s (expected a number)", what, why);
	if (*out < lo || *out > hi)
		return terr(x, n, "%s is %s (expected %g to %g)", what, sval(n), lo, hi);
	return VR_OK;
}

static enum vr_status tstr(struct tctx *x, yaml_node_t *n, const char *what, char **out)
{
	if (!sval(n) || !*sval(n))
		return terr(x, n, "%s is not text (expected a string)", what);
	*out = astr(x->a, "%s", sval(n));
	return VR_OK;
}

static enum vr_status parse_template(struct tctx *x, yaml_node_t *root, struct vr_template *t)
{
	static const char *const top[] = {"name", "page", "fonts", "sections"};
	static const char *const page[] = {"size", "margins"};
	static const char *const margins[] = {"top", "right", "bottom", "left"};
	static const char *const fonts[] = {"family", "small", "body", "heading", "title"};
	static const char *const sec[] = {"type", "text", "name", "caption"};
	yaml_node_t *v[5], *p[2], *m[4], *f[5];
	enum vr_status s;
	if ((s = tmap(x, root, "the template", top, 4, v)))
		return s;
	t->pw = 595.2756;
	t->ph = 841.8898;
	t->mt = t->mr = t->ml = 56.7;
	t->mb = 62;
	t->fonts = vr_fonts_default;
	if (v[1]) {
		if ((s = tmap(x, v[1], "page", page, 2, p)))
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
				return terr(x, p[0], "page size '%s' is not known (expected A4 or Letter)",
					    sz ? sz : "?");
			}
		}
		if (p[1]) {
			if ((s = tmap(x, p[1], "page.margins", margins, 4, m)))
				return s;
			double *dst[4] = {&t->mt, &t->mr, &t->mb, &t->ml};
			for (int i = 0; i < 4; i++)
				if (m[i] && (s = tnum(x, m[i], "margin (pt)", 18, 144, dst[i])))
					return s;
		}
	}
	if (v[2]) {
		if ((s = tmap(x, v[2], "fonts", fonts, 5, f)))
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
	}
	if (!v[3])
		return terr(x, root, "missing key 'sections' in the template (it is required)");
	if (v[3]->type != YAML_SEQUENCE_NODE)
		return terr(x, v[3], "sections is not a list (expected a list of sections)");
	size_t ns = (size_t)(v[3]->data.sequence.items.top - v[3]->data.sequence.items.start);
	t->s = aalloc(x->a, (ns ? ns : 1) * sizeof *t->s);
	if (!t->s)
		return vr_fail(x->d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	for (size_t i = 0; i < ns; i++) {
		yaml_node_t *n = tget(x, v[3]->data.sequence.items.start[i]), *e[4];
		struct section *se = &t->s[i];
		if ((s = tmap(x, n, "a section", sec, 4, e)))
			return s;
		se->line = n->start_mark.line + 1;
		se->col = n->start_mark.column + 1;
		if (!e[0])
			return terr(x, n, "a section has no type (expected type: title, heading, paragraph, ...)");
		size_t k = 0;
		while (k < NKINDS && !(sval(e[0]) && !strcmp(sval(e[0]), kinds[k].name)))
			k++;
		if (k == NKINDS)
			return terr(x, e[0],
				    "unknown section type '%s' (expected title, heading, paragraph, figure, table, "
				    "conclusions, validation, measures, provenance or pagebreak)",
				    sval(e[0]) ? sval(e[0]) : "?");
		se->kind = (enum section_kind)k;
		if (kinds[k].needs_text && !e[1])
			return terr(x, n, "a %s section needs text (expected text: ...)", kinds[k].name);
		if (kinds[k].needs_name && !e[2])
			return terr(x, n, "a %s section needs a name (expected name: ...)", kinds[k].name);
		if ((e[1] && (s = tstr(x, e[1], "text", &se->text))) ||
		    (e[2] && (s = tstr(x, e[2], "name", &se->name))) ||
		    (e[3] && (s = tstr(x, e[3], "caption", &se->caption))))
			return s;
		if (se->kind == S_FIGURE && !vr_figure_find(se->name)) {
			char list[200] = "";
			for (size_t j = 0; j < vr_nfigures; j++)
				snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", j ? ", " : "",
					 vr_figures[j].name);
			return terr(x, e[2], "unknown figure '%s' (expected one of: %s)", se->name, list);
		}
		if (se->kind == S_TABLE) {
			size_t j = 0;
			while (j < NTABLES && strcmp(table_names[j], se->name))
				j++;
			if (j == NTABLES)
				return terr(x, e[2],
					    "unknown table '%s' (expected one of: model, matrices, frequencies, "
					    "modal, amplitudes, checks, critical_speeds, transient, damping, "
					    "sensitivity, measures)",
					    se->name);
		}
	}
	t->ns = ns;
	if (t->ml + t->mr > t->pw - 200 || t->mt + t->mb > t->ph - 200)
		return terr(x, v[1], "margins leave less than 200 pt for the content (expected smaller margins)");
	return VR_OK;
}

enum vr_status vr_template_load(const char *name, const char *dir, struct vr_template **out,
				struct vr_diag *d)
{
	*out = NULL;
	char path[4096];
	size_t len = strlen(name);
	if (strchr(name, '/') || (len > 5 && !strcmp(name + len - 5, ".yaml")))
		snprintf(path, sizeof path, "%s", name);
	else
		snprintf(path, sizeof path, "%s/%s.yaml", dir, name);
	FILE *f = fopen(path, "rb");
	if (!f)
		return vr_fail(d, VR_E_NOINPUT, path, 0, 0, "cannot open template: %s (expected a template name "
			       "such as report or paper, or a path)", strerror(errno));
	struct vr_template *t = calloc(1, sizeof *t);
	yaml_parser_t parser;
	yaml_document_t doc;
	enum vr_status s = VR_OK;
	bool have_doc = false;
	if (!t || !yaml_parser_initialize(&parser)) {
		fclose(f);
		free(t);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	t->path = astr(&t->arena, "%s", path);
	yaml_parser_set_input_file(&parser, f);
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
	struct tctx x = {&doc, t->path, d, &t->arena};
	s = parse_template(&x, root, t);
	if (!s && t->arena.failed)
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
done:
	if (have_doc)
		yaml_document_delete(&doc);
	yaml_parser_delete(&parser);
	fclose(f);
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
		const struct section *se = &t->s[i];
		plan |= kinds[se->kind].needs;
		if (se->kind == S_FIGURE)
			plan |= vr_figure_find(se->name)->needs;
		for (size_t j = 0; se->kind == S_TABLE && j < NTABLES; j++)
			if (!strcmp(table_names[j], se->name))
				plan |= table_needs[j];
	}
	return plan;
}

void vr_template_free(struct vr_template *t)
{
	if (!t)
		return;
	arena_free(&t->arena);
	free(t);
}

/* ---- placeholders --------------------------------------------------- */

static size_t nearest_mode(const struct vr_results *r)
{
	const struct vr_modal *m = r->modes;
	size_t best = m->rigid < m->count ? m->rigid : 0;
	for (size_t k = m->rigid; k < m->count; k++)
		if (fabs(m->omega[k] - r->h->omega) < fabs(m->omega[best] - r->h->omega))
			best = k;
	return best;
}

static void fmt_num(char *buf, size_t size, double v, int sig)
{
	vr_format_num(buf, size, v, 0, sig);
}

/* Largest amplitude with its SI prefix: "34.77 µm". */
static void fmt_len(char *buf, size_t size, double v)
{
	const char *p;
	double sc = vr_format_si(v, &p);
	char n[48];
	vr_format_num(n, sizeof n, v * sc, 0, 4);
	snprintf(buf, size, "%s %sm", n, p);
}

static bool placeholder(const char *key, const struct vr_results *r, char *buf, size_t size)
{
	const struct vr_case *c = r->c;
	const struct vr_harmonic *h = r->h;
	const struct vr_modal *m = r->modes;
	char tmp[512];
	size_t near = nearest_mode(r);
	if (!strcmp(key, "title"))
		vr_format_escape(buf, size, c->title);
	else if (!strcmp(key, "description"))
		vr_format_escape(buf, size, c->description ? c->description : "");
	else if (!strcmp(key, "source"))
		vr_format_escape(buf, size, c->source ? c->source : "");
	else if (!strcmp(key, "case"))
		vr_format_escape(buf, size, c->path);
	else if (!strcmp(key, "dof"))
		snprintf(buf, size, "%zu", c->n);
	else if (!strcmp(key, "springs"))
		snprintf(buf, size, "%zu", c->nsprings);
	else if (!strcmp(key, "omega"))
		fmt_num(buf, size, h->omega, -5);
	else if (!strcmp(key, "speed_rpm"))
		fmt_num(buf, size, h->omega * 60 / (2 * M_PI), -5);
	else if (!strcmp(key, "frequency_hz"))
		fmt_num(buf, size, h->omega / (2 * M_PI), -4);
	else if (!strcmp(key, "zeta")) {
		bool same = true;
		for (size_t k = 1; k < c->n; k++)
			same &= c->zeta[k] == c->zeta[0];
		if (same)
			fmt_num(buf, size, c->zeta[0], -3);
		else
			snprintf(buf, size, "per mode (see the modal table)");
	} else if (!strcmp(key, "largest")) {
		vr_format_escape(buf, size, c->labels[h->largest]);
	} else if (!strcmp(key, "largest_amplitude")) {
		fmt_len(buf, size, h->amp[h->largest]);
	} else if (!strcmp(key, "lowest_frequency")) {
		fmt_num(buf, size, m->omega[m->rigid < m->count ? m->rigid : 0], 6);
	} else if (!strcmp(key, "highest_frequency")) {
		fmt_num(buf, size, m->omega[m->count - 1], 6);
	} else if (!strcmp(key, "nearest_mode")) {
		snprintf(buf, size, "%zu", near + 1);
	} else if (!strcmp(key, "nearest_frequency")) {
		fmt_num(buf, size, m->omega[near], 6);
	} else if (!strcmp(key, "margin")) {
		fmt_num(tmp, sizeof tmp, fabs(h->omega - m->omega[near]) / fmax(m->omega[near], 1e-300) * 100, 3);
		snprintf(buf, size, "%s %%", tmp);
	} else if (!strcmp(key, "method")) { /* how the reported steady state was found */
		char res[48];
		fmt_num(res, sizeof res, h->residual, 2);
		if (h->direct)
			snprintf(buf, size, "the exact solution of (K − ω²M + iωC)X = F");
		else if (m->count == m->n)
			snprintf(buf, size,
				 "the modal sum over all %zu modes, exact for modal damping (the residual of "
				 "(K − ω²M + iωC)X = F is %s)",
				 m->n, res);
		else
			snprintf(buf, size,
				 "the modal sum over the lowest %zu of %zu modes: the others are left out, and the "
				 "residual ‖(K − ω²M + iωC)X − F‖/‖F‖ = %s says by how much",
				 m->count, m->n, res);
	} else if (!strcmp(key, "rigid_modes")) {
		snprintf(buf, size, "%zu", m->rigid);
	} else {
		return false;
	}
	return true;
}

enum vr_status vr_report_expand(const char *text, const struct vr_results *r, char *buf,
				size_t size, const char *file, size_t line, size_t col,
				struct vr_diag *d)
{
	size_t o = 0;
	for (const char *p = text; *p;) {
		if (p[0] == '$' && p[1] == '{') {
			const char *e = strchr(p, '}');
			char key[64], val[1024];
			if (!e || (size_t)(e - p - 2) >= sizeof key)
				return vr_fail(d, VR_E_DATA, file, line, col,
					       "unterminated placeholder in '%.40s' (expected ${name})", p);
			memcpy(key, p + 2, (size_t)(e - p - 2));
			key[e - p - 2] = 0;
			if (!placeholder(key, r, val, sizeof val))
				return vr_fail(d, VR_E_DATA, file, line, col,
					       "unknown placeholder '${%s}' (expected one of title, description, "
					       "source, case, dof, springs, omega, speed_rpm, frequency_hz, zeta, "
					       "largest, largest_amplitude, lowest_frequency, highest_frequency, "
					       "nearest_mode, nearest_frequency, margin, rigid_modes, method)",
					       key);
			size_t l = strlen(val);
			if (o + l + 1 >= size)
				break;
			memcpy(buf + o, val, l);
			o += l;
			p = e + 1;
		} else {
			/* the template's own text is markup-safe only for & < > */
			char one[8];
			char c1[2] = {*p, 0};
			vr_format_escape(one, sizeof one, c1);
			size_t l = strlen(one);
			if (o + l + 1 >= size)
				break;
			memcpy(buf + o, one, l);
			o += l;
			p++;
		}
	}
	buf[o] = 0;
	return VR_OK;
}

/* ---- tables --------------------------------------------------------- */

static char *placeholder_value(struct arena *a, const char *key, const struct vr_results *r)
{
	char buf[256];
	return placeholder(key, r, buf, sizeof buf) ? astr(a, "%s", buf) : "";
}

struct table {
	size_t rows, cols;   /* rows includes the header row */
	char **cell;         /* rows*cols markup strings */
	enum vr_align *align; /* cols */
	double *w;           /* cols, measured */
	double rowh;
	double width;
	double scale;        /* < 1 when even tight padding leaves it wider than the page */
	char *title;         /* "Table k. ..." */
	char *note;          /* optional small print below */
};

static struct table *table_new(struct arena *a, size_t rows, size_t cols)
{
	struct table *t = aalloc(a, sizeof *t);
	if (!t)
		return NULL;
	t->rows = rows;
	t->cols = cols;
	t->cell = aalloc(a, rows * cols * sizeof *t->cell);
	t->align = aalloc(a, cols * sizeof *t->align);
	t->w = aalloc(a, cols * sizeof *t->w);
	if (!t->cell || !t->align || !t->w)
		return NULL;
	for (size_t i = 0; i < rows * cols; i++)
		t->cell[i] = "";
	for (size_t j = 1; j < cols; j++)
		t->align[j] = VR_RIGHT;
	return t;
}

#define CELL(t, i, j) ((t)->cell[(i) * (t)->cols + (j)])

/* The header row from a list of column titles, one per column. */
static void header(struct table *t, const char *const *titles)
{
	for (size_t j = 0; j < t->cols; j++)
		CELL(t, 0, j) = (char *)titles[j];
}

static char *num(struct arena *a, double v, int sig)
{
	char b[64];
	vr_format_num(b, sizeof b, v, 0, sig);
	return astr(a, "%s", b);
}

static char *esc(struct arena *a, const char *s)
{
	char b[600];
	vr_format_escape(b, sizeof b, s);
	return astr(a, "%s", b);
}

/* Scale for printing a matrix: one power of ten taken out ("× 10⁵"). */
static int matrix_exponent(const double *A, size_t n)
{
	double small = (double)INFINITY, big = 0;
	for (size_t i = 0; i < n * n; i++)
		if (A[i] != 0) {
			small = fmin(small, fabs(A[i]));
			big = fmax(big, fabs(A[i]));
		}
	if (big == 0)
		return 0;
	/* the smallest entry's power of ten, as the paper prints K x 10^5,
	 * unless that would make the largest entry unwieldy */
	int e = (int)floor(log10(small) + 1e-9);
	return big / pow(10, e) < 1e4 ? e : (int)floor(log10(big));
}

static struct table *matrix_table(struct arena *a, const struct vr_results *r, const double *A,
				  const char *symbol, const char *unit)
{
	size_t n = r->c->n;
	struct table *t = table_new(a, n + 1, n + 1);
	if (!t)
		return NULL;
	int e = matrix_exponent(A, n);
	if (e >= -2 && e <= 3)
		e = 0;
	double sc = pow(10, -e);
	char sup[80] = "";
	if (e) {
		char tmp[64];
		vr_format_num(tmp, sizeof tmp, pow(10, e), 0, 1);
		snprintf(sup, sizeof sup, " × %s", strstr(tmp, "10") ? strstr(tmp, "10") : tmp);
	}
	CELL(t, 0, 0) = astr(a, "%s (%s%s)", symbol, unit, sup);
	for (size_t j = 0; j < n; j++) {
		char xs[32];
		vr_format_subscript(xs, sizeof xs, "x", j + 1);
		CELL(t, 0, j + 1) = astr(a, "%s", xs);
		CELL(t, j + 1, 0) = astr(a, "%s", xs);
		for (size_t k = 0; k < n; k++)
			CELL(t, j + 1, k + 1) = num(a, A[j * n + k] * sc, -5);
	}
	return t;
}

#define TABLE_ROWS 24 /* rows of a per-mode or per-mass table; the rest are in results.json */

/* What a modes table leaves out, or NULL when it shows every mode of the model. */
static char *modes_note(struct arena *a, const struct vr_modal *m, size_t rows)
{
	if (rows == m->n)
		return NULL;
	if (m->count < m->n)
		return astr(a, "Modes 1–%zu of the %zu solved (analysis.modes) of %zu DOF%s.", rows, m->count, m->n,
			    rows < m->count ? "; all solved modes are in results.json" : "");
	return astr(a, "Modes 1–%zu of %zu; all are in results.json.", rows, m->n);
}

static struct table *make_table(struct arena *a, const char *name, const struct vr_results *r,
				size_t which)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	size_t n = c->n;
	struct table *t = NULL;
	char deg[32];
	if (!strcmp(name, "model") && which == 0) {
		size_t rows = n < TABLE_ROWS ? n : TABLE_ROWS;
		t = table_new(a, rows + 1, 5);
		if (!t)
			return NULL;
		const char *hd[] = {"DOF", "name", "label", "mass (kg)", "force (N)"};
		header(t, hd);
		t->align[1] = t->align[2] = VR_LEFT;
		if (rows < n)
			t->note = astr(a, "The first %zu of %zu masses.", rows, n);
		for (size_t i = 0; i < rows; i++) {
			char xs[32];
			vr_format_subscript(xs, sizeof xs, "x", i + 1);
			CELL(t, i + 1, 0) = astr(a, "%s", xs);
			CELL(t, i + 1, 1) = esc(a, c->names[i]);
			CELL(t, i + 1, 2) = esc(a, c->labels[i]);
			CELL(t, i + 1, 3) = num(a, r->model->M[i * n + i], -5);
			CELL(t, i + 1, 4) = c->force_amp[i] > 0
						    ? astr(a, "%s sin(ωt%s)", num(a, c->force_amp[i], -4),
							   c->force_phase[i] != 0
								   ? astr(a, " + %s", num(a, c->force_phase[i], 3))
								   : "")
						    : "—";
		}
		t->title = "Masses and forces";
	} else if (!strcmp(name, "model") && which == 1 && c->form == VR_FORM_TOPOLOGY) {
		size_t rows = c->nsprings < TABLE_ROWS ? c->nsprings : TABLE_ROWS;
		t = table_new(a, rows + 1, 5);
		if (!t)
			return NULL;
		const char *hd[] = {"spring", "from", "to", "stiffness (N/m)", "damping (N s/m)"};
		header(t, hd);
		t->align[1] = t->align[2] = VR_LEFT;
		if (rows < c->nsprings)
			t->note = astr(a, "The first %zu of %zu springs.", rows, c->nsprings);
		for (size_t i = 0; i < rows; i++) {
			const struct vr_spring *s = &c->springs[i];
			CELL(t, i + 1, 0) = s->name ? esc(a, s->name) : astr(a, "%zu", i + 1);
			CELL(t, i + 1, 1) = s->a == VR_GROUND ? "ground" : esc(a, c->names[s->a]);
			CELL(t, i + 1, 2) = s->b == VR_GROUND ? "ground" : esc(a, c->names[s->b]);
			CELL(t, i + 1, 3) = num(a, s->stiffness, -4);
			CELL(t, i + 1, 4) = s->damping > 0 ? num(a, s->damping, -4) : "—";
		}
		t->title = "Springs and dampers";
	} else if (!strcmp(name, "matrices") && n <= 10) {
		const double *A[3] = {r->model->M, r->model->K, r->model->C};
		static const char *const sym[3] = {"M", "K", "C"}, *const unit[3] = {"kg", "N/m", "N s/m"};
		if (which > 2 || (which == 2 && !r->model->physical_damping))
			return NULL;
		t = matrix_table(a, r, A[which], sym[which], unit[which]);
		if (t)
			t->title = which == 0 ? "Mass matrix" : which == 1 ? "Stiffness matrix" : "Damping matrix (physical dampers)";
	} else if (!strcmp(name, "frequencies") && which == 0) {
		size_t rows = m->count < TABLE_ROWS ? m->count : TABLE_ROWS;
		t = table_new(a, rows + 1, 5);
		if (!t)
			return NULL;
		const char *hd[] = {"mode", "ω (rad/s)", "f (Hz)", "speed (rpm)", "note"};
		header(t, hd);
		t->align[4] = VR_LEFT;
		t->note = modes_note(a, m, rows);
		for (size_t k = 0; k < rows; k++) {
			size_t g = m->group[k], gs = vr_modal_group_size(m, g);
			CELL(t, k + 1, 0) = astr(a, "%zu", k + 1);
			CELL(t, k + 1, 1) = num(a, m->omega[k], 6);
			CELL(t, k + 1, 2) = num(a, m->omega[k] / (2 * M_PI), 5);
			CELL(t, k + 1, 3) = num(a, m->omega[k] * 60 / (2 * M_PI), 5);
			CELL(t, k + 1, 4) = k < m->rigid ? "rigid-body mode"
					    : gs > 1     ? astr(a, "degenerate group %zu–%zu", g + 1, g + gs)
							 : "";
		}
		t->title = "Natural frequencies";
	} else if (!strcmp(name, "modal") && which == 0) {
		size_t rows = m->count < TABLE_ROWS ? m->count : TABLE_ROWS;
		t = table_new(a, rows + 1, 6);
		if (!t)
			return NULL;
		const char *hd[] = {"mode", "ζ", "Q<sub>i0</sub> (N/√kg)", "q<sub>i0</sub> (m√kg)", "φ<sub>i</sub> (rad)", "φ<sub>i</sub> (°)"};
		header(t, hd);
		for (size_t k = 0; k < rows; k++) {
			CELL(t, k + 1, 0) = astr(a, "%zu", k + 1);
			CELL(t, k + 1, 1) = num(a, c->zeta[k], -3);
			CELL(t, k + 1, 2) = num(a, h->modal_force[k], 5);
			CELL(t, k + 1, 3) = num(a, h->modal_amp[k], 5);
			CELL(t, k + 1, 4) = num(a, h->modal_phase[k], 4);
			CELL(t, k + 1, 5) = astr(a, "%s", (vr_format_num(deg, sizeof deg, h->modal_phase[k] * 180 / M_PI, 0.1, 0), deg));
		}
		t->title = "Modal quantities";
		t->note = astr(a, "%s%s", modes_note(a, m, rows) ? astr(a, "%s ", modes_note(a, m, rows)) : "", "Q = ΦᵀF; q<sub>i</sub>(t) = q<sub>i0</sub> sin(ωt − φ<sub>i</sub>) with "
			  "φ<sub>i</sub> = atan2(2ζ<sub>i</sub>r<sub>i</sub>, 1 − r<sub>i</sub>²) ∈ [0, π], "
			  "r<sub>i</sub> = ω/ω<sub>i</sub>. Signs follow the mode-shape sign convention; "
			  "inside a degenerate group single values depend on the chosen basis.");
	} else if (!strcmp(name, "amplitudes") && which == 0) {
		size_t order[VR_KEEP], rows = vr_response_largest(h, VR_KEEP, order);
		t = table_new(a, rows + 1, 5);
		if (!t)
			return NULL;
		const char *hd[] = {"rank", "mass", "amplitude A", "lag φ (°)", "of largest"};
		header(t, hd);
		t->align[1] = VR_LEFT;
		for (size_t i = 0; i < rows; i++) {
			size_t j = order[i];
			char len[64], nm[400];
			fmt_len(len, sizeof len, h->amp[j]);
			vr_figure_dof_name(r, j, nm, sizeof nm);
			CELL(t, i + 1, 0) = astr(a, "%zu", i + 1);
			CELL(t, i + 1, 1) = astr(a, "%s", nm);
			CELL(t, i + 1, 2) = astr(a, "%s", len);
			CELL(t, i + 1, 3) = astr(a, "%s", (vr_format_num(deg, sizeof deg, h->phase[j] * 180 / M_PI, 0.1, 0), deg));
			CELL(t, i + 1, 4) = astr(a, "%s %%", num(a, h->amp[j] / fmax(h->amp[h->largest], 1e-300) * 100, 3));
		}
		t->title = "Response amplitudes, largest first";
		t->note = astr(a, "%s A is 0-to-peak, φ the lag behind sin ωt.%s",
			       h->direct ? "Exact steady state (K − ω²M + iωC)X = F;"
			       : m->count < n ? astr(a, "Modal superposition of the lowest %zu modes (residual |ZX − F|/|F| = %s);",
						     m->count, num(a, h->residual, 2))
					      : "Modal superposition of all modes, exact for modal damping;",
			       rows < n ? astr(a, " The %zu largest of %zu masses; all are in results.json.", rows, n) : "");
	} else if (!strcmp(name, "critical_speeds") && which == 0 && r->speed) {
		double op = h->omega * 60 / (2 * M_PI), mg = c->sweep_margin;
		/* the elastic modes, or the TABLE_ROWS of them around the operating speed */
		size_t elastic = m->count - m->rigid, rows = elastic < TABLE_ROWS ? elastic : TABLE_ROWS;
		size_t near = nearest_mode(r), from = near > m->rigid + rows / 2 ? near - rows / 2 : m->rigid;
		if (from + rows > m->count)
			from = m->count - rows;
		t = table_new(a, rows + 1, 5);
		if (!t)
			return NULL;
		const char *hd[] = {"mode", "critical speed (rpm)", "f (Hz)", "operating speed is", "separation"};
		header(t, hd);
		t->align[4] = VR_LEFT;
		if (rows < elastic)
			t->note = astr(a, "The %zu modes nearest the operating speed, of %zu; all are in results.json.", rows,
				       elastic);
		size_t row = 1;
		for (size_t k = from; k < from + rows; k++, row++) {
			double rpm = m->omega[k] * 60 / (2 * M_PI), sep = (op - rpm) / rpm;
			CELL(t, row, 0) = astr(a, "%zu", k + 1);
			CELL(t, row, 1) = num(a, rpm, 5);
			CELL(t, row, 2) = num(a, m->omega[k] / (2 * M_PI), 5);
			CELL(t, row, 3) = astr(a, "%s %% %s", num(a, fabs(sep) * 100, 3), sep >= 0 ? "above" : "below");
			CELL(t, row, 4) = fabs(sep) < mg ? astr(a, "<b>inside the ±%s %% band</b>", num(a, mg * 100, -3))
							 : astr(a, "outside ±%s %%", num(a, mg * 100, -3));
		}
		t->title = "Critical speeds and the separation margin of the operating speed";
	} else if (!strcmp(name, "transient") && which == 0 && r->transient) {
		const struct vr_transient *tr = r->transient;
		size_t order[VR_MAX_DOF], rows = vr_response_largest(h, n < TABLE_ROWS ? n : VR_KEEP, order);
		if (rows == n) /* all of them, in DOF order */
			for (size_t j = 0; j < n; j++)
				order[j] = j;
		t = table_new(a, rows + 1, 5);
		if (!t)
			return NULL;
		const char *hd[] = {"mass", "steady A", "peak from rest", "peak / steady", "within 5 % after"};
		header(t, hd);
		t->align[0] = VR_LEFT;
		if (rows < n)
			t->note = astr(a, "The %zu largest steady responders of %zu masses; all are in results.json "
					  "(peaks) and transient.csv (histories).", rows, n);
		for (size_t i = 0; i < rows; i++) {
			size_t j = order[i];
			char nm[400], l1[64], l2[64];
			vr_figure_dof_name(r, j, nm, sizeof nm);
			fmt_len(l1, sizeof l1, h->amp[j]);
			fmt_len(l2, sizeof l2, tr->peak[j]);
			CELL(t, i + 1, 0) = astr(a, "%s", nm);
			CELL(t, i + 1, 1) = astr(a, "%s", l1);
			CELL(t, i + 1, 2) = astr(a, "%s", l2);
			CELL(t, i + 1, 3) = num(a, h->amp[j] > 0 ? tr->peak[j] / h->amp[j] : 0, 3);
			CELL(t, i + 1, 4) = tr->settle[j] >= tr->duration * 0.999 ? astr(a, "&gt; %s s", num(a, tr->duration, 3))
									    : astr(a, "%s s", num(a, tr->settle[j], 3));
		}
		t->title = tr->exact ? "Start-up transient (exact modal solution)" : "Start-up transient (Newmark integration)";
	} else if (!strcmp(name, "damping") && which == 0) {
		t = table_new(a, 4, 3);
		if (!t)
			return NULL;
		t->align[0] = t->align[2] = VR_LEFT;
		CELL(t, 0, 0) = "damping model";
		CELL(t, 0, 1) = "value";
		CELL(t, 0, 2) = "reading";
		bool prop = !r->model->physical_damping || r->caughey < 1e-8;
		CELL(t, 1, 0) = "physical dampers";
		CELL(t, 1, 1) = r->model->physical_damping ? "yes" : "none";
		CELL(t, 1, 2) = astr(a, "modal ratio ζ = %s on every mode", placeholder_value(a, "zeta", r));
		CELL(t, 2, 0) = "Caughey ‖KM⁻¹C − CM⁻¹K‖ / ‖KM⁻¹C‖";
		CELL(t, 2, 1) = num(a, r->caughey, 2);
		CELL(t, 2, 2) = prop ? "proportional: the real modes decouple the damping" : "<b>not proportional</b>: real modes do not decouple it";
		CELL(t, 3, 0) = "modal superposition vs exact";
		CELL(t, 3, 1) = num(a, h->modal_difference, 2);
		CELL(t, 3, 2) = prop ? "agree (round-off)" : "modal superposition is off by this much; the exact solve is reported";
		t->title = "Damping model";
	} else if (!strcmp(name, "sensitivity") && which == 0 && r->measures) {
		const struct vr_measures *ms = r->measures;
		size_t rows = ms->nsens < 12 ? ms->nsens : 12;
		t = table_new(a, rows + 1, 4);
		if (!t)
			return NULL;
		const char *hd[] = {"parameter", "value", "dA/dp", "% of A per % of p"};
		header(t, hd);
		t->align[0] = VR_LEFT;
		for (size_t i = 0; i < rows; i++) {
			const struct vr_sensitivity *sv = &ms->sens[i];
			CELL(t, i + 1, 0) = esc(a, sv->name);
			CELL(t, i + 1, 1) = astr(a, "%s %s", num(a, sv->value, -4), sv->unit);
			CELL(t, i + 1, 2) = astr(a, "%s m/(%s)", num(a, sv->dA_dp, 3), sv->unit);
			CELL(t, i + 1, 3) = sv->value != 0 ? num(a, sv->normalized, 3) : "—";
		}
		t->title = astr(a, "Sensitivity of the amplitude at %s, largest first", esc(a, c->labels[ms->target]));
		t->note = "Analytic derivatives of the exact steady state (damping matrix held at its nominal value). "
			  "A normalised sensitivity of −0.5 means 1 % more of the parameter gives 0.5 % less amplitude.";
	} else if (!strcmp(name, "measures") && which == 0 && r->measures) {
		const struct vr_measures *ms = r->measures;
		size_t rows = ms->nmeas < 14 ? ms->nmeas : 14;
		t = table_new(a, rows + 1, 4);
		if (!t)
			return NULL;
		const char *hd[] = {"change", "amplitude at target", "change", "worst elsewhere"};
		header(t, hd);
		t->align[0] = t->align[3] = VR_LEFT;
		for (size_t i = 0; i < rows; i++) {
			const struct vr_measure *me = &ms->meas[i];
			char len[64];
			fmt_len(len, sizeof len, me->amp[ms->target]);
			CELL(t, i + 1, 0) = esc(a, me->what);
			CELL(t, i + 1, 1) = astr(a, "%s", len);
			CELL(t, i + 1, 2) = astr(a, "%s%s %%", me->target_change >= 0 ? "+" : "", num(a, me->target_change * 100, 3));
			CELL(t, i + 1, 3) = me->worst_other > 0.005
						    ? astr(a, "%s +%s %%", esc(a, c->names[me->worst_dof]), num(a, me->worst_other * 100, 3))
						    : "no mass worse";
		}
		t->title = astr(a, "What-if changes, each solved exactly (target: %s)", esc(a, c->labels[ms->target]));
	} else if (!strcmp(name, "checks") && which == 0) {
		t = table_new(a, 6, 3);
		if (!t)
			return NULL;
		t->align[2] = VR_LEFT;
		CELL(t, 0, 0) = "check";
		CELL(t, 0, 1) = "value";
		CELL(t, 0, 2) = "reading";
		CELL(t, 5, 0) = "mass matrix condition number";
		CELL(t, 5, 1) = num(a, r->model->mass_condition, 3);
		CELL(t, 5, 2) = r->model->mass_condition > VR_ILL_CONDITIONED ? "<b>ill-conditioned: digits are lost</b>" : "well conditioned";
		double v[4] = {m->orthonormality, m->residual, r->model->symmetry, h->modal_difference};
		const char *what[4] = {"M-orthonormality max|ΦᵀMΦ − I|", "eigen residual ‖Kφ − ω²Mφ‖ (relative)",
				       "input symmetry defect (relative)", "modal superposition vs direct solve"};
		for (int i = 0; i < 4; i++) {
			CELL(t, i + 1, 0) = (char *)what[i];
			CELL(t, i + 1, 1) = num(a, v[i], 2);
			CELL(t, i + 1, 2) = v[i] < 1e-10 ? "round-off"
					    : i == 3 && r->model->physical_damping
						    ? "non-proportional damping: the direct solve is used"
						    : "larger than round-off: inspect the model";
		}
		t->align[0] = VR_LEFT;
		t->title = "Numerical checks";
	}
	return t;
}

/* ---- blocks and pages ----------------------------------------------- */

enum bkind { B_TEXT, B_FIGURE, B_TABLE, B_BREAK };

struct block {
	enum bkind kind;
	char *markup;            /* B_TEXT */
	double size;             /* B_TEXT font size */
	bool bold;
	double indent;
	const struct vr_figure *fig; /* B_FIGURE */
	char *caption;           /* B_FIGURE: below; B_TABLE: title above */
	struct table *tab;       /* B_TABLE */
	double h;                /* measured height (figure: with caption) */
	double fig_h;            /* figure drawing height */
	double before;           /* space above */
	char *outline;           /* bookmark text, NULL = none */
	bool keep_next;          /* do not end a page after this block */
};

struct placed {
	size_t block;
	size_t page;
	double y;
	size_t row0, row1; /* table rows [row0, row1) placed here (header repeated) */
};

struct doc {
	struct arena a;
	struct block *b;
	size_t nb, capb;
	struct placed *p;
	size_t np, capp;
	size_t pages;
	int nfig, ntab;
	char sha[65];
};

static struct block *add(struct doc *d)
{
	if (d->nb == d->capb) {
		size_t cap = d->capb ? 2 * d->capb : 64;
		struct block *nb = aalloc(&d->a, cap * sizeof *nb);
		if (!nb)
			return NULL;
		if (d->b)
			memcpy(nb, d->b, d->nb * sizeof *nb);
		d->b = nb;
		d->capb = cap;
	}
	struct block *b = &d->b[d->nb++];
	memset(b, 0, sizeof *b);
	return b;
}

static void add_text(struct doc *d, const char *markup, double size, bool bold, double before)
{
	struct block *b = add(d);
	if (!b)
		return;
	b->kind = B_TEXT;
	b->markup = astr(&d->a, "%s", markup);
	b->size = size;
	b->bold = bold;
	b->before = before;
}

static void measure_table(cairo_t *cr, const struct vr_fonts *f, struct table *t, double maxw)
{
	double lh;
	vr_plot_text_size(cr, f, f->small, false, 0, "Ag", NULL, &lh);
	t->rowh = lh + 4;
	t->width = 0;
	/* tables repeat their cells ("ok", "not comparable [2]", "—"): measure each
	 * distinct text once */
	GHashTable *seen = g_hash_table_new_full(g_str_hash, g_str_equal, g_free, g_free);
	for (size_t j = 0; j < t->cols; j++) {
		t->w[j] = 0;
		for (size_t i = 0; i < t->rows; i++) {
			char *key = g_strconcat(i == 0 ? "b" : "r", CELL(t, i, j), NULL);
			double *hit = g_hash_table_lookup(seen, key), w;
			if (hit) {
				w = *hit;
				g_free(key);
			} else {
				vr_plot_text_size(cr, f, f->small, i == 0, 0, CELL(t, i, j), &w, NULL);
				double *v = g_new(double, 1);
				*v = w;
				g_hash_table_insert(seen, key, v);
			}
			t->w[j] = fmax(t->w[j], w);
		}
		t->w[j] += 12;
		t->width += t->w[j];
	}
	g_hash_table_destroy(seen);
	t->scale = 1;
	if (t->width > maxw) { /* tighten the padding first */
		double pad = fmax(3, 12 - (t->width - maxw) / (double)t->cols);
		t->width = 0;
		for (size_t j = 0; j < t->cols; j++) {
			t->w[j] -= 12 - pad;
			t->width += t->w[j];
		}
	}
	if (t->width > maxw) /* then shrink it as a whole */
		t->scale = maxw / t->width;
}

static double table_rows_h(const struct table *t, size_t rows)
{
	return (t->rowh * (double)rows + 4) * t->scale;
}

static void draw_table(cairo_t *cr, const struct vr_fonts *f, const struct table *t, double x0, double y0,
		       size_t row0, size_t row1, const char *title, bool continued)
{
	double y = y0, maxw = t->width;
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	char head[400];
	snprintf(head, sizeof head, "%s%s", title, continued ? " (continued)" : "");
	vr_plot_text(cr, f, f->small, true, x0, y, VR_LEFT, VR_TOP, 0, head);
	double th;
	vr_plot_text_size(cr, f, f->small, true, 0, head, NULL, &th);
	y += th + 3;
	cairo_set_line_width(cr, 0.8);
	cairo_move_to(cr, x0, y);
	cairo_line_to(cr, x0 + maxw, y);
	cairo_stroke(cr);
	for (size_t pass = 0; pass < 2; pass++) {
		size_t from = pass ? row0 : 0, to = pass ? row1 : 1;
		for (size_t i = from; i < to; i++) {
			double x = x0;
			if (pass && (i - row0) % 2 == 1) {
				cairo_set_source_rgb(cr, 0.955, 0.955, 0.955);
				cairo_rectangle(cr, x0, y, maxw, t->rowh);
				cairo_fill(cr);
			}
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			for (size_t j = 0; j < t->cols; j++) {
				double cx = t->align[j] == VR_LEFT ? x + 6 : t->align[j] == VR_RIGHT ? x + t->w[j] - 6
													 : x + t->w[j] / 2;
				vr_plot_text(cr, f, f->small, i == 0, cx, y + t->rowh / 2, t->align[j], VR_MIDDLE, 0,
					     CELL(t, i, j));
				x += t->w[j];
			}
			y += t->rowh;
		}
		if (!pass) {
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			cairo_set_line_width(cr, 0.5);
			cairo_move_to(cr, x0, y);
			cairo_line_to(cr, x0 + maxw, y);
			cairo_stroke(cr);
		}
	}
	cairo_set_line_width(cr, 0.8);
	cairo_move_to(cr, x0, y);
	cairo_line_to(cr, x0 + maxw, y);
	cairo_stroke(cr);
	if (t->note && row1 == t->rows) {
		cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
		vr_plot_text(cr, f, f->small, false, x0, y + 3, VR_LEFT, VR_TOP, fmax(maxw, 400), t->note);
	}
}

static double table_title_h(cairo_t *cr, const struct vr_fonts *f)
{
	double th;
	vr_plot_text_size(cr, f, f->small, true, 0, "Ag", NULL, &th);
	return th + 3;
}

static double table_note_h(cairo_t *cr, const struct vr_fonts *f, const struct table *t)
{
	double h = 0;
	if (t->note)
		vr_plot_text_size(cr, f, f->small, false, fmax(t->width, 400), t->note, NULL, &h);
	return t->note ? h + 4 : 0;
}

/* Conclusions written from the numbers, as the paper's are. */
static void conclusions(struct doc *d, const struct vr_results *r, const struct vr_fonts *f)
{
	const struct vr_case *c = r->c;
	const struct vr_harmonic *h = r->h;
	const struct vr_modal *m = r->modes;
	size_t order[3], top = vr_response_largest(h, 3, order), nm = m->count;
	char a0[64], buf[2000], name[400];
	fmt_len(a0, sizeof a0, h->amp[order[0]]);
	vr_figure_dof_name(r, order[0], name, sizeof name);
	int o = snprintf(buf, sizeof buf, "• The largest vibration is at %s: %s (0-to-peak)", name, a0);
	for (size_t i = 1; i < top; i++) {
		char ai[64], ni[400];
		fmt_len(ai, sizeof ai, h->amp[order[i]]);
		vr_figure_dof_name(r, order[i], ni, sizeof ni);
		o += snprintf(buf + o, sizeof buf - (size_t)o, "%s %s (%s, %s of the largest)",
			      i == 1 ? "; next come" : " and", ni, ai,
			      astr(&d->a, "%s %%", num(&d->a, h->amp[order[i]] / h->amp[order[0]] * 100, 2)));
	}
	snprintf(buf + o, sizeof buf - (size_t)o, ".");
	add_text(d, buf, f->body, false, 4);

	size_t near = nearest_mode(r), below = 0;
	for (size_t k = m->rigid; k < nm; k++)
		below += m->omega[k] < h->omega;
	double margin = (h->omega - m->omega[near]) / fmax(m->omega[near], 1e-300) * 100;
	snprintf(buf, sizeof buf,
		 "• The forcing frequency %s rad/s (%s rpm) lies %s %% %s the nearest natural frequency, "
		 "%s rad/s of mode %zu. %s",
		 num(&d->a, h->omega, -5), num(&d->a, h->omega * 60 / (2 * M_PI), -5), num(&d->a, fabs(margin), 3),
		 margin >= 0 ? "above" : "below", num(&d->a, m->omega[near], 6), near + 1,
		 below == nm - m->rigid && nm < c->n
			 ? astr(&d->a, "The machine runs above all %zu modes solved (analysis.modes): more are needed to "
				       "tell which lie above it.", nm)
		 : below == nm - m->rigid ? "The machine runs above all its natural frequencies: every resonance is "
					    "passed during run-up and coast-down."
		 : below == 0		  ? "The machine runs below all its natural frequencies."
					  : astr(&d->a, "%zu of the %zu elastic modes%s lie below the operating speed.",
						 below, nm - m->rigid, nm < c->n ? " solved" : ""));
	add_text(d, buf, f->body, false, 3);
	if (fabs(margin) <= VR_NEAR_RESONANCE * 100)
		add_text(d,
			 astr(&d->a,
			      "• <b>Warning: near resonance.</b> The forcing is within %s %% of mode %zu: the "
			      "amplitudes are limited by damping alone and react strongly to any change of speed, "
			      "stiffness or damping.",
			      num(&d->a, fabs(margin), 2), near + 1),
			 f->body, false, 3);
	else if (fabs(margin) < 20)
		add_text(d,
			 astr(&d->a,
			      "• The separation margin is below the customary 20 %%: moving the operating speed or "
			      "retuning mode %zu lowers the risk of resonant amplification.",
			      near + 1),
			 f->body, false, 3);
	snprintf(buf, sizeof buf,
		 "• The paper's modal superposition and the exact complex solve agree to %s (relative)%s.",
		 num(&d->a, h->modal_difference, 2),
		 r->model->physical_damping ? "; the dampers make the damping non-proportional, so the exact solve is reported"
					    : ", as they must for proportional damping");
	add_text(d, buf, f->body, false, 3);
}

static void provenance(struct doc *d, const struct vr_results *r, const struct vr_report_opts *o,
		       const struct vr_fonts *f)
{
	int maj = 0, min = 0, pat = 0;
	LAPACKE_ilaver(&maj, &min, &pat);
	const char *sde = getenv("SOURCE_DATE_EPOCH");
	char date[64] = "";
	if (sde && *sde) {
		time_t t = (time_t)strtoll(sde, NULL, 10);
		struct tm tm;
		if (gmtime_r(&t, &tm))
			strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", &tm);
	}
	char p[1200];
	snprintf(p, sizeof p,
		 "Case file: %s\nSHA-256: <tt>%s</tt>\nProgram: vibreport %s\nLibraries: cairo %s, Pango %s, "
		 "libyaml %s, LAPACK %d.%d.%d\nLinear algebra: %s%s%s",
		 esc(&d->a, r->c->path), d->sha, o->version, cairo_version_string(), pango_version_string(),
		 yaml_get_version_string(), maj, min, pat, o->blas, date[0] ? "\nDate (SOURCE_DATE_EPOCH): " : "",
		 date);
	add_text(d, p, f->small, false, 4);
	if (o->nwarnings) { /* what the run warned about belongs with the report, not only on a terminal */
		char *w = astr(&d->a, "Warnings of this run:");
		for (size_t i = 0; i < o->nwarnings && w; i++)
			w = astr(&d->a, "%s\n• %s", w, esc(&d->a, o->warnings[i].msg));
		if (w)
			add_text(d, w, f->small, false, 4);
	}
}

/* "Precautionary measures": the best few changes in plain words. */
static void measures_section(struct doc *d, const struct vr_results *r, const struct section *se,
			     const struct vr_fonts *f)
{
	const struct vr_measures *ms = r->measures;
	if (!ms)
		return;
	const struct vr_case *c = r->c;
	add_text(d, esc(&d->a, se->text), f->heading, true, 14);
	d->b[d->nb - 1].keep_next = true;
	d->b[d->nb - 1].outline = astr(&d->a, "%s", se->text);
	char base[64];
	fmt_len(base, sizeof base, r->h->amp[ms->target]);
	add_text(d,
		 astr(&d->a,
		      "The steady-state amplitude at %s is %s. Of the changes tried (%s spring halved and "
		      "doubled, %s damper doubled or added, the speed ±10 %%, and a tuned absorber), these "
		      "lower it most without making another mass worse by more than 20 %%:",
		      esc(&d->a, c->labels[ms->target]), base,
		      c->n > VR_DIRECT_MAX && c->nsprings > VR_WHATIF_SPRINGS ? "each of the 12 most sensitive" : "every",
		      c->n > VR_DIRECT_MAX && c->nsprings > VR_WHATIF_SPRINGS ? "their" : "every"),
		 f->body, false, 5);
	d->b[d->nb - 1].keep_next = true;
	size_t said = 0;
	for (size_t i = 0; i < ms->nmeas && said < 4; i++) {
		const struct vr_measure *me = &ms->meas[i];
		if (me->target_change >= -0.01 || me->worst_other > 0.2)
			continue;
		char len[64];
		fmt_len(len, sizeof len, me->amp[ms->target]);
		char extra[300] = "";
		if (me->absorber_amp > 0) {
			char la[64];
			bool frahm = strstr(me->what, "tuned to") != NULL;
			fmt_len(la, sizeof la, me->absorber_amp);
			snprintf(extra, sizeof extra,
				 " The absorber (k = %s N/m, c = %s N s/m) itself moves %s: its mounting must take that.",
				 num(&d->a, frahm ? ms->frahm_k : ms->tva_k, 3), num(&d->a, frahm ? ms->frahm_c : ms->tva_c, 3),
				 la);
		}
		add_text(d,
			 astr(&d->a, "%zu. %s: the amplitude falls to %s (%s %%)%s.%s", ++said, esc(&d->a, me->what), len,
			      num(&d->a, me->target_change * 100, 3),
			      me->worst_other > 0.005 ? astr(&d->a, "; %s rises by %s %%", esc(&d->a, c->names[me->worst_dof]),
							     num(&d->a, me->worst_other * 100, 2))
						      : "",
			      extra),
			 f->body, false, 3);
	}
	if (!said)
		add_text(d, "None of the changes tried lowers it by more than 1 % without harm elsewhere.", f->body, false, 3);
	if (ms->nsens) {
		const struct vr_sensitivity *sv = &ms->sens[0];
		add_text(d,
			 astr(&d->a,
			      "The amplitude is most sensitive to the %s: 1 %% more of it changes the amplitude by %s %%.",
			      esc(&d->a, sv->name), num(&d->a, sv->normalized, 2)),
			 f->body, false, 3);
	}
}

/* The modes of every row from i on that a printed phase of the same
 * quantity got wrong: "modes 1–6" when they run consecutively, else their
 * items. */
static void phase_rows(const struct vr_ref_result *rr, size_t i, char *modes, size_t size)
{
	const struct vr_ref_row *v = &rr->rows[i];
	size_t first = SIZE_MAX, last = 0, count = 0;
	bool run = true;
	modes[0] = 0;
	for (size_t j = i; j < rr->nrows; j++) {
		const struct vr_ref_row *u = &rr->rows[j];
		if (!(u->why & VR_WHY_PHASE) || u->quantity != v->quantity)
			continue;
		snprintf(modes + strlen(modes), size - strlen(modes), "%s%s", modes[0] ? ", " : "", u->item);
		if (!u->has_mode || (count && u->mode != last + 1))
			run = false;
		if (!count)
			first = u->mode;
		last = u->mode;
		count++;
	}
	if (run && count > 1)
		snprintf(modes, size, "modes %zu–%zu", first + 1, last + 1);
}

/* How the errata word the reading of a printed phase. */
static const char *phase_how(enum vr_phase_way w)
{
	switch (w) {
	case VR_PHASE_DEGREES_BRANCH:
	case VR_PHASE_DEGREES_BRANCH_LEAD:
		return "in degrees on the principal branch (atan instead of atan2)";
	case VR_PHASE_DEGREES:
	case VR_PHASE_DEGREES_LEAD:
		return "in degrees";
	default:
		return "on another branch or sign";
	}
}

bool vr_report_erratum(const struct vr_case *c, const struct vr_ref_result *rr, size_t i, char *out, size_t size)
{
	const struct vr_ref_row *v = &rr->rows[i];
	const char *q = vr_quantity_name(v->quantity);
	char e[48], cv[48], re[48], note[1024], en[1100], item[200], modes[400];
	vr_format_num(e, sizeof e, v->expected, 0, -5);
	vr_format_num(cv, sizeof cv, v->computed, 0, 5);
	vr_format_num(re, sizeof re, v->rel_error, 0, 2);
	vr_refnote(c, v, note, sizeof note);
	vr_format_escape(en, sizeof en, note);
	vr_format_escape(item, sizeof item, v->item);
	if (v->why & VR_WHY_PHASE) {
		for (size_t j = 0; j < i; j++) /* said once, for every row of this quantity */
			if ((rr->rows[j].why & VR_WHY_PHASE) && rr->rows[j].quantity == v->quantity)
				return false;
		char m[400];
		phase_rows(rr, i, m, sizeof m);
		vr_format_escape(modes, sizeof modes, m);
		snprintf(out, size,
			 "• The printed %s values (%s) are the lags %s, not radians in [0, π] as the formula "
			 "φ = atan2(2ζr, 1 − r²) gives; taken literally as radians they put the response out of phase. "
			 "See notes.",
			 v->quantity == VR_Q_MODAL_PHASE ? "modal phase" : "phase", modes, phase_how(v->way));
	} else if ((v->why & (VR_WHY_MISPRINT | VR_WHY_SPRING_SUM)) ||
		   ((v->why & VR_WHY_ENTRY_MISPRINT) && v->status == VR_REF_MISMATCH)) {
		snprintf(out, size, "• %s, %s: %s.", q, item, en);
	} else if (v->status == VR_REF_MISMATCH) {
		snprintf(out, size, "• %s, %s: printed %s, computed %s (relative error %s)%s%s.", q, item, e, cv, re,
			 note[0] ? "; " : "", en);
	} else if (v->why & VR_WHY_ENTRY_MISPRINT) {
		const char *reading = strstr(note, "reading");
		char rd[1100];
		vr_format_escape(rd, sizeof rd, reading ? reading : note);
		snprintf(out, size, "• %s, %s: within tolerance, but %s.", q, item, rd);
	} else if (v->why & VR_WHY_CONTRADICTS) {
		snprintf(out, size, "• %s, %s: the printed sign contradicts the printed mode shape (value ok up to sign).", q,
			 item);
	} else {
		return false;
	}
	return true;
}

/* "Validation against the source": the comparison table, its notes, and the
 * errata in plain words.  Nothing when the case gives no reference. */
static void validation(struct doc *d, const struct vr_results *r, const struct section *se,
		       const struct vr_fonts *f, double cw, cairo_t *cr)
{
	const struct vr_ref_result *rr = r->ref;
	if (!rr)
		return;
	add_text(d, esc(&d->a, se->text), f->heading, true, 14);
	d->b[d->nb - 1].keep_next = true;
	d->b[d->nb - 1].outline = astr(&d->a, "%s", se->text);
	const struct vr_reference *ref = &r->c->ref;
	add_text(d,
		 astr(&d->a,
		      "Every value the case file quotes from %s is compared with the computed one (relative "
		      "tolerance %s unless a value carries its own). Mode shapes and modal quantities are "
		      "compared up to each mode's sign; inside a degenerate group single values are not "
		      "comparable, and basis-independent invariants are compared instead. Result: "
		      "<b>%zu ok, %zu mismatch, %zu not comparable</b>.",
		      ref->source ? esc(&d->a, ref->source) : "the source", num(&d->a, ref->tolerance, -3),
		      rr->count[VR_REF_OK], rr->count[VR_REF_MISMATCH], rr->count[VR_REF_NOT_COMPARABLE]),
		 f->body, false, 5);
	struct table *t = table_new(&d->a, rr->nrows + 1, 6);
	if (!t)
		return;
	const char *hd[] = {"quantity", "item", "printed", "computed", "rel. error", "status"};
		header(t, hd);
	t->align[1] = t->align[5] = VR_LEFT;
	/* notes numbered in order of first use; a repeated note keeps its number */
	size_t *num_of = aalloc(&d->a, rr->nrows * sizeof *num_of), nnote = 0;
	char **note = aalloc(&d->a, rr->nrows * sizeof *note);
	if (!num_of || !note)
		return;
	for (size_t i = 0; i < rr->nrows; i++) {
		char buf[1024];
		vr_refnote(r->c, &rr->rows[i], buf, sizeof buf);
		note[i] = astr(&d->a, "%s", buf);
	}
	for (size_t i = 0; i < rr->nrows; i++) {
		if (!note[i][0])
			continue;
		for (size_t j = 0; j < i && !num_of[i]; j++)
			if (num_of[j] && !strcmp(note[j], note[i]))
				num_of[i] = num_of[j];
		if (!num_of[i])
			num_of[i] = ++nnote;
	}
	for (size_t i = 0; i < rr->nrows; i++) {
		const struct vr_ref_row *v = &rr->rows[i];
		CELL(t, i + 1, 0) = astr(&d->a, "%s", vr_quantity_name(v->quantity));
		CELL(t, i + 1, 1) = esc(&d->a, v->item);
		CELL(t, i + 1, 2) = num(&d->a, v->expected, v->src ? -6 : 5); /* printed digits, as printed */
		CELL(t, i + 1, 3) = num(&d->a, v->computed, 5);
		CELL(t, i + 1, 4) = v->status == VR_REF_NOT_COMPARABLE ? "—" : num(&d->a, v->rel_error, 2);
		const char *st = v->status == VR_REF_OK ? "ok" : v->status == VR_REF_MISMATCH ? "<b>mismatch</b>" : "not comparable";
		CELL(t, i + 1, 5) = num_of[i] ? astr(&d->a, "%s [%zu]", st, num_of[i]) : (char *)st;
	}
	t->title = "Comparison with the source";
	struct block *b = add(d);
	if (!b)
		return;
	b->kind = B_TABLE;
	b->tab = t;
	b->caption = astr(&d->a, "Table %d. Comparison with the source", ++d->ntab);
	b->before = 8;
	measure_table(cr, f, t, cw);
	for (size_t k = 1, i = 0; k <= nnote; k++) {
		while (num_of[i] != k)
			i++;
		add_text(d, astr(&d->a, "[%zu] %s", k, esc(&d->a, note[i])), f->small, false, 1.5);
	}
	/* errata, in plain words */
	add_text(d, "<b>Errata found in the source</b>", f->body, false, 10);
	d->b[d->nb - 1].keep_next = true;
	size_t found = 0;
	for (size_t i = 0; i < rr->nrows; i++) {
		char buf[2000];
		if (vr_report_erratum(r->c, rr, i, buf, sizeof buf)) {
			add_text(d, buf, f->body, false, 3);
			found++;
		}
	}
	if (!found)
		add_text(d, "None: every comparable value agrees within its tolerance.", f->body, false, 3);
}

static bool sha256_file(const char *path, char out[65])
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return false;
	GChecksum *cs = g_checksum_new(G_CHECKSUM_SHA256);
	unsigned char buf[65536];
	size_t n;
	while ((n = fread(buf, 1, sizeof buf, f)) > 0)
		g_checksum_update(cs, buf, (gssize)n);
	bool ok = !ferror(f);
	fclose(f);
	snprintf(out, 65, "%s", g_checksum_get_string(cs));
	g_checksum_free(cs);
	return ok;
}

static enum vr_status build(struct doc *d, cairo_t *cr, const struct vr_template *t,
			    const struct vr_results *r, const struct vr_report_opts *o, struct vr_diag *dg)
{
	const struct vr_fonts *f = &t->fonts;
	double cw = t->pw - t->ml - t->mr, ch = t->ph - t->mt - t->mb;
	char buf[8192];
	enum vr_status s;
	for (size_t i = 0; i < t->ns; i++) {
		const struct section *se = &t->s[i];
		struct block *b;
		switch (se->kind) {
		case S_TITLE:
			add_text(d, esc(&d->a, r->c->title), f->title, true, 0);
			if (r->c->description)
				add_text(d, esc(&d->a, r->c->description), f->body, false, 6);
			if (r->c->source)
				add_text(d, astr(&d->a, "<i>Source:</i> %s", esc(&d->a, r->c->source)), f->small, false, 4);
			add_text(d, astr(&d->a, "Case file <tt>%s</tt> · %zu degrees of freedom · vibreport %s",
					 esc(&d->a, r->c->path), r->c->n, o->version),
				 f->small, false, 4);
			break;
		case S_HEADING:
			if ((s = vr_report_expand(se->text, r, buf, sizeof buf, t->path, se->line, se->col, dg)))
				return s;
			add_text(d, buf, f->heading, true, 14);
			d->b[d->nb - 1].keep_next = true;
			d->b[d->nb - 1].outline = astr(&d->a, "%s", se->text);
			break;
		case S_PARAGRAPH:
			if ((s = vr_report_expand(se->text, r, buf, sizeof buf, t->path, se->line, se->col, dg)))
				return s;
			add_text(d, buf, f->body, false, 5);
			break;
		case S_FIGURE:
			if (!(b = add(d)))
				break;
			if (vr_figure_find(se->name)->available && !vr_figure_find(se->name)->available(r)) {
				d->nb--; /* that analysis did not run: nothing to show */
				break;
			}
			b->kind = B_FIGURE;
			b->fig = vr_figure_find(se->name);
			b->fig_h = fmin(b->fig->height(r, cw), ch - 40);
			b->caption = astr(&d->a, "<b>Figure %d.</b> %s", ++d->nfig,
					  se->caption ? esc(&d->a, se->caption) : b->fig->title);
			b->before = 8;
			break;
		case S_TABLE:
			for (size_t which = 0; which < 3; which++) {
				struct table *tb = make_table(&d->a, se->name, r, which);
				if (!tb)
					continue;
				if (!(b = add(d)))
					break;
				b->kind = B_TABLE;
				b->tab = tb;
				b->caption = astr(&d->a, "Table %d. %s", ++d->ntab,
						  se->caption && which == 0 ? esc(&d->a, se->caption) : tb->title);
				b->before = 8;
				measure_table(cr, f, tb, cw);
			}
			if (!strcmp(se->name, "matrices") && r->c->n > 10)
				add_text(d, astr(&d->a, "<i>The %zu×%zu matrices are too large to print; they are "
							"in the case file.</i>", r->c->n, r->c->n),
					 f->small, false, 6);
			break;
		case S_CONCLUSIONS:
			conclusions(d, r, f);
			break;
		case S_PROVENANCE:
			provenance(d, r, o, f);
			break;
		case S_VALIDATION:
			validation(d, r, se, f, cw, cr);
			break;
		case S_MEASURES:
			measures_section(d, r, se, f);
			break;
		case S_PAGEBREAK:
			if ((b = add(d)))
				b->kind = B_BREAK;
			break;
		}
	}
	if (d->a.failed)
		return vr_fail(dg, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	/* measure */
	for (size_t i = 0; i < d->nb; i++) {
		struct block *b = &d->b[i];
		double h = 0;
		if (b->kind == B_TEXT) {
			vr_plot_text_size(cr, f, b->size, b->bold, cw, b->markup, NULL, &h);
		} else if (b->kind == B_FIGURE) {
			double capth;
			vr_plot_text_size(cr, f, f->small, false, cw, b->caption, NULL, &capth);
			h = b->fig_h + 4 + capth;
		} else if (b->kind == B_TABLE) {
			h = table_title_h(cr, f) + table_rows_h(b->tab, b->tab->rows) + table_note_h(cr, f, b->tab);
		}
		b->h = h;
	}
	return VR_OK;
}

static bool place(struct doc *d, size_t block, size_t page, double y, size_t r0, size_t r1)
{
	if (d->np == d->capp) {
		size_t cap = d->capp ? 2 * d->capp : 64;
		struct placed *np = aalloc(&d->a, cap * sizeof *np);
		if (!np)
			return false;
		if (d->p)
			memcpy(np, d->p, d->np * sizeof *np);
		d->p = np;
		d->capp = cap;
	}
	d->p[d->np++] = (struct placed){block, page, y, r0, r1};
	return true;
}

static void paginate(struct doc *d, cairo_t *cr, const struct vr_template *t)
{
	double top = t->mt, bottom = t->ph - t->mb, y = top;
	size_t page = 0;
	for (size_t i = 0; i < d->nb; i++) {
		struct block *b = &d->b[i];
		if (b->kind == B_BREAK) {
			if (y > top) {
				page++;
				y = top;
			}
			continue;
		}
		double before = y > top ? b->before : 0;
		double need = b->h;
		if (b->keep_next && i + 1 < d->nb) /* a heading stays with what follows */
			need += d->b[i + 1].before +
				(d->b[i + 1].kind == B_TABLE	? table_title_h(cr, &t->fonts) + 4 * d->b[i + 1].tab->rowh
				 : d->b[i + 1].kind == B_FIGURE ? d->b[i + 1].h /* a figure cannot split */
								: fmin(d->b[i + 1].h, 120));
		/* short tables move whole; long ones split at rows */
		if (b->kind == B_TABLE && b->tab->rows > 10 && y + before + b->h > bottom) {
			/* split at rows, repeating the header on the next page */
			const struct table *tb = b->tab;
			double head = table_title_h(cr, &t->fonts);
			size_t row = 1;
			while (row < tb->rows) {
				double avail = bottom - (y + before) - head - 4 - tb->rowh;
				size_t fit = avail > 0 ? (size_t)(avail / tb->rowh) : 0;
				if (fit < 3 && y > top) {
					page++;
					y = top;
					before = 0;
					continue;
				}
				if (fit < 1)
					fit = 1;
				size_t end = row + fit < tb->rows ? row + fit : tb->rows;
				place(d, i, page, y + before, row, end);
				y += before + head + table_rows_h(tb, end - row + 1);
				if (end == tb->rows)
					y += table_note_h(cr, &t->fonts, tb);
				row = end;
				if (row < tb->rows) {
					page++;
					y = top;
					before = 0;
				}
			}
			continue;
		}
		if (y + before + need > bottom && y > top) {
			page++;
			y = top;
			before = 0;
		}
		place(d, i, page, y + before, 1, b->kind == B_TABLE ? b->tab->rows : 0);
		y += before + b->h;
	}
	d->pages = page + 1;
}

static void draw_page(cairo_t *cr, struct doc *d, const struct vr_template *t, const struct vr_results *r,
		      const struct vr_report_opts *o, size_t page)
{
	const struct vr_fonts *f = &t->fonts;
	double cw = t->pw - t->ml - t->mr;
	vr_plot_prepare(cr);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	for (size_t i = 0; i < d->np; i++) {
		const struct placed *p = &d->p[i];
		if (p->page != page)
			continue;
		const struct block *b = &d->b[p->block];
		cairo_set_source_rgb(cr, 0.08, 0.08, 0.08);
		if (b->kind == B_TEXT) {
			if (b->outline) {
				char link[64];
				snprintf(link, sizeof link, "page=%zu pos=[%g %g]", page + 1, t->ml, p->y);
				cairo_pdf_surface_add_outline(cairo_get_target(cr), CAIRO_PDF_OUTLINE_ROOT, b->outline,
							      link, 0);
			}
			vr_plot_text(cr, f, b->size, b->bold, t->ml, p->y, VR_LEFT, VR_TOP, cw, b->markup);
		} else if (b->kind == B_FIGURE) {
			struct vr_figure_opts fo = *o->figure;
			fo.fonts = f;
			cairo_save(cr);
			cairo_translate(cr, t->ml, p->y);
			b->fig->draw(cr, r, &fo, cw, b->fig_h);
			cairo_restore(cr);
			cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
			vr_plot_text(cr, f, f->small, false, t->ml, p->y + b->fig_h + 4, VR_LEFT, VR_TOP, cw, b->caption);
		} else if (b->kind == B_TABLE) {
			cairo_save(cr);
			cairo_translate(cr, t->ml, p->y);
			cairo_scale(cr, b->tab->scale, b->tab->scale);
			draw_table(cr, f, b->tab, 0, 0, p->row0, p->row1, b->caption, p->row0 > 1);
			cairo_restore(cr);
		}
	}
	/* footer: where this came from, and where we are */
	char left[600], right[64], name[400];
	const char *base = strrchr(r->c->path, '/');
	vr_format_escape(name, sizeof name, base ? base + 1 : r->c->path);
	snprintf(left, sizeof left, "%s · SHA-256 %.12s · vibreport %s", name, d->sha, o->version);
	snprintf(right, sizeof right, "page %zu of %zu", page + 1, d->pages);
	cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
	cairo_set_line_width(cr, 0.4);
	cairo_move_to(cr, t->ml, t->ph - t->mb + 14);
	cairo_line_to(cr, t->pw - t->mr, t->ph - t->mb + 14);
	cairo_stroke(cr);
	vr_plot_text(cr, f, f->small, false, t->ml, t->ph - t->mb + 18, VR_LEFT, VR_TOP, 0, left);
	vr_plot_text(cr, f, f->small, false, t->pw - t->mr, t->ph - t->mb + 18, VR_RIGHT, VR_TOP, 0, right);
}

static cairo_status_t write_fn(void *closure, const unsigned char *data, unsigned int len)
{
	return fwrite(data, 1, len, (FILE *)closure) == len ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

static enum vr_status surface_done(cairo_surface_t *s, cairo_t *cr, const char *what, struct vr_diag *d)
{
	cairo_status_t st = cr ? cairo_status(cr) : CAIRO_STATUS_SUCCESS;
	if (cr)
		cairo_destroy(cr);
	cairo_surface_finish(s);
	if (st == CAIRO_STATUS_SUCCESS)
		st = cairo_surface_status(s);
	cairo_surface_destroy(s);
	if (st == CAIRO_STATUS_WRITE_ERROR)
		return vr_fail(d, VR_E_IO, what, 0, 0, "write failed (expected room on the disk)");
	if (st != CAIRO_STATUS_SUCCESS)
		return vr_fail(d, VR_E_INTERNAL, what, 0, 0, "cairo: %s", cairo_status_to_string(st));
	return VR_OK;
}

static enum vr_status write_pdf(struct vr_out *out, struct doc *d, const struct vr_template *t,
				const struct vr_results *r, const struct vr_report_opts *o, struct vr_diag *dg)
{
	FILE *f;
	enum vr_status s = vr_out_open(out, "report.pdf", &f, dg);
	if (s)
		return s;
	cairo_surface_t *surf = cairo_pdf_surface_create_for_stream(write_fn, f, t->pw, t->ph);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_TITLE, r->c->title);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_SUBJECT, "Vibration analysis report");
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_CREATOR, "vibreport");
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_KEYWORDS, "modal analysis, steady-state response");
	/* no wall-clock date: SOURCE_DATE_EPOCH if set, else a fixed one, so
	 * the same inputs give the same bytes */
	const char *sde = getenv("SOURCE_DATE_EPOCH");
	time_t when = sde && *sde ? (time_t)strtoll(sde, NULL, 10) : 0;
	struct tm tm;
	char iso[32] = "1970-01-01T00:00:00Z";
	if (gmtime_r(&when, &tm))
		strftime(iso, sizeof iso, "%Y-%m-%dT%H:%M:%SZ", &tm);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_CREATE_DATE, iso);
	cairo_pdf_surface_set_metadata(surf, CAIRO_PDF_METADATA_MOD_DATE, iso);
	cairo_t *cr = cairo_create(surf);
	for (size_t p = 0; p < d->pages; p++) {
		draw_page(cr, d, t, r, o, p);
		cairo_show_page(cr);
	}
	s = surface_done(surf, cr, "report.pdf", dg);
	enum vr_status s2 = vr_out_close(out, f, dg);
	return s ? s : s2;
}

/* A standalone figure file.  The main thread opens the file and creates the
 * surface (cairo numbers surfaces from a global counter that SVG output
 * shows, so creation order must not depend on thread timing); the worker
 * draws and finishes it. */
struct figjob {
	const struct vr_figure *fig;
	bool png;
	FILE *f;
	char rel[128];
	cairo_surface_t *surf;
	double w, h, m, sc;
	struct vr_diag d;
	enum vr_status s;
};

struct figwork {
	struct figjob *jobs;
	size_t n;
	const struct vr_template *t;
	const struct vr_results *r;
	const struct vr_report_opts *o;
};

static void figure_render(struct figjob *j, const struct vr_template *t, const struct vr_results *r,
			  const struct vr_report_opts *o)
{
	cairo_t *cr = cairo_create(j->surf);
	cairo_scale(cr, j->sc, j->sc);
	vr_plot_prepare(cr);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	cairo_translate(cr, j->m, j->m);
	struct vr_figure_opts fo = *o->figure;
	fo.fonts = &t->fonts;
	j->fig->draw(cr, r, &fo, j->w, j->h);
	cairo_status_t st = cairo_status(cr);
	if (j->png && st == CAIRO_STATUS_SUCCESS) {
		cairo_surface_flush(j->surf);
		st = cairo_surface_write_to_png_stream(j->surf, write_fn, j->f);
	}
	if (st != CAIRO_STATUS_SUCCESS) {
		cairo_destroy(cr);
		cairo_surface_destroy(j->surf);
		j->s = vr_fail(&j->d, st == CAIRO_STATUS_WRITE_ERROR ? VR_E_IO : VR_E_INTERNAL, j->rel, 0, 0,
			       "cairo: %s", cairo_status_to_string(st));
	} else {
		j->s = surface_done(j->surf, cr, j->rel, &j->d);
	}
	j->surf = NULL;
}

static void *figure_worker(void *arg)
{
	struct figwork *w = arg;
	for (size_t i = 0; i < w->n; i++)
		figure_render(&w->jobs[i], w->t, w->r, w->o);
	return NULL;
}

static enum vr_status figure_open(struct vr_out *out, struct figjob *j, const struct vr_template *t,
				  const struct vr_results *r, const struct vr_report_opts *o, struct vr_diag *dg)
{
	j->w = t->pw - t->ml - t->mr;
	j->h = j->fig->height(r, j->w) + 8;
	j->m = 8;
	j->sc = j->png ? o->dpi / 72 : 1;
	snprintf(j->rel, sizeof j->rel, "figures/%s.%s", j->fig->name, j->png ? "png" : "svg");
	enum vr_status s = vr_out_open(out, j->rel, &j->f, dg);
	if (s)
		return s;
	if (j->png)
		j->surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil((j->w + 2 * j->m) * j->sc),
						     (int)ceil((j->h + 2 * j->m) * j->sc));
	else
		j->surf = cairo_svg_surface_create_for_stream(write_fn, j->f, j->w + 2 * j->m, j->h + 2 * j->m);
	return VR_OK;
}

enum vr_status vr_report_write(struct vr_out *o, const struct vr_template *t,
			       const struct vr_results *r, const struct vr_report_opts *opts,
			       struct vr_diag *dg)
{
	struct doc d = {0};
	enum vr_status s = VR_OK;
	if (!sha256_file(r->c->path, d.sha))
		return vr_fail(dg, VR_E_IO, r->c->path, 0, 0, "cannot read the case file again for its checksum");
	/* a scratch surface to measure text before anything is drawn */
	cairo_surface_t *scratch = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
	cairo_t *cr = cairo_create(scratch);
	vr_plot_prepare(cr);
	/* standalone figures on the second core while the PDF is laid out */
	struct figjob jobs[2 * 16];
	struct figwork work = {jobs, 0, t, r, opts};
	pthread_t worker;
	bool threaded = false;
	memset(jobs, 0, sizeof jobs);
	for (size_t i = 0; i < vr_nfigures && i < 16; i++)
		for (int png = 0; png < 2 && (!vr_figures[i].available || vr_figures[i].available(r)); png++)
			if (png ? opts->png : opts->svg) {
				struct figjob *j = &jobs[work.n++];
				j->fig = &vr_figures[i];
				j->png = png;
				if ((s = figure_open(o, j, t, r, opts, dg)))
					goto done;
			}
	threaded = pthread_create(&worker, NULL, figure_worker, &work) == 0;
	if (!threaded)
		figure_worker(&work);
	if (opts->pdf) {
		if ((s = build(&d, cr, t, r, opts, dg)))
			goto done;
		paginate(&d, cr, t);
		if (d.a.failed) {
			s = vr_fail(dg, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto done;
		}
		if ((s = write_pdf(o, &d, t, r, opts, dg)))
			goto done;
	}
done:
	if (threaded)
		pthread_join(worker, NULL);
	for (size_t i = 0; i < work.n; i++) {
		struct figjob *j = &jobs[i];
		if (j->surf) /* never drawn: an earlier step failed */
			cairo_surface_destroy(j->surf);
		if (!s && j->s)
			s = vr_fail(dg, j->s, j->d.file, j->d.line, j->d.col, "%s", j->d.msg);
		if (j->f) {
			enum vr_status s2 = vr_out_close(o, j->f, dg);
			s = s ? s : s2;
		}
	}
	cairo_destroy(cr);
	cairo_surface_destroy(scratch);
	arena_free(&d.a);
	return s;
}
