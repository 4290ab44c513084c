/* caseschema — the JSON Schema and key reference of the parser's tables;
 * see caseschema.h. */
#include "caseschema.h"
#include "format.h"
#include "jsonw.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

/* The tables are a tree a few levels deep; deeper means a cycle. */
#define MAX_DEPTH 24

static void json_bounds(struct vr_jsonw *w, const struct vr_type *t)
{
	if (t->min)
		vr_jsonw_num(w, t->open ? "exclusiveMinimum" : "minimum", t->lo);
	if (t->max)
		vr_jsonw_num(w, t->open_max ? "exclusiveMaximum" : "maximum", t->hi);
}

/* A number and its unit, as written in quotes or plain: "2e5 N/m",
 * "3000/9.81 kg", "1750 rpm".  udunits2 reads it; this keeps out a bare
 * number in quotes, and words (.inf, .nan) where a number should be. */
#define QUANTITY_PATTERN "^\\s*[-+]?(?:[0-9]|\\.[0-9]).*[A-Za-z%\xc2\xb0\xc2\xb5]"

static enum vr_status json_type(struct vr_jsonw *w, const struct vr_type *t, const char *path, int depth,
				struct vr_diag *d);

/* Each key a rule among a mapping's keys names is one of them, else the
 * error naming it: a rule's words cannot drift from the table either. */
static bool sets_valid(const struct vr_type *t, const char *path, struct vr_diag *d)
{
	for (size_t i = 0; i < t->nsets; i++)
		for (size_t k = 0; k < t->sets[i].n; k++) {
			size_t f = 0;
			while (f < t->n && strcmp(t->fields[f].key, t->sets[i].keys[k]))
				f++;
			if (f == t->n) {
				vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
					"a rule at '%s' names '%s', which is not one of its keys (expected keys of its "
					"table)",
					*path ? path : "the top", t->sets[i].keys[k]);
				return false;
			}
		}
	return true;
}

/* {"required": [a]} or, with b, [a, b]. */
static void json_required(struct vr_jsonw *w, const char *a, const char *b)
{
	const char *k[2] = {a, b};
	vr_jsonw_open(w, NULL, '{');
	vr_jsonw_strs(w, "required", k, b ? 2 : 1);
	vr_jsonw_close(w, '}', true);
}

/* The rules among a mapping's keys, each a subschema of allOf. */
static void json_sets(struct vr_jsonw *w, const struct vr_type *t)
{
	vr_jsonw_open(w, "allOf", '[');
	for (size_t i = 0; i < t->nsets; i++) {
		const struct vr_keyset *ks = &t->sets[i];
		vr_jsonw_open(w, NULL, '{');
		if (ks->rule == VR_AT_MOST_ONE) { /* no two of them */
			vr_jsonw_open(w, "not", '{');
			vr_jsonw_open(w, "anyOf", '[');
			for (size_t a = 0; a < ks->n; a++)
				for (size_t b = a + 1; b < ks->n; b++)
					json_required(w, ks->keys[a], ks->keys[b]);
			vr_jsonw_close(w, ']', true);
			vr_jsonw_close(w, '}', true);
		} else {
			vr_jsonw_open(w, ks->rule == VR_EXACTLY_ONE ? "oneOf" : "anyOf", '[');
			for (size_t a = 0; a < ks->n; a++)
				json_required(w, ks->keys[a], NULL);
			vr_jsonw_close(w, ']', true);
		}
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, ']', true);
}

/* A key has a type and a sentence, else the error naming its path. */
static bool described(const struct vr_field *k, const char *path, struct vr_diag *d)
{
	if (k->type && k->doc)
		return true;
	vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "key '%s' has no %s in the parser's table (expected every key described)",
		path, k->type ? "sentence" : "type");
	return false;
}

static enum vr_status json_fields(struct vr_jsonw *w, const struct vr_type *t, const char *path, int depth,
				  struct vr_diag *d)
{
	if (!sets_valid(t, path, d))
		return d->status;
	vr_jsonw_text(w, "type", "object");
	vr_jsonw_open(w, "properties", '{');
	const char *req[64];
	size_t nreq = 0;
	for (size_t i = 0; i < t->n; i++) {
		const struct vr_field *k = &t->fields[i];
		char sub[300];
		snprintf(sub, sizeof sub, "%s%s%s", path, *path ? "." : "", k->key);
		if (!described(k, sub, d))
			return d->status;
		if (k->required && nreq < 64)
			req[nreq++] = k->key;
		vr_jsonw_open(w, k->key, '{');
		char text[600];
		snprintf(text, sizeof text, "%s%s%s%s", k->doc, k->dflt ? " Default: " : "", k->dflt ? k->dflt : "",
			 k->dflt ? "." : "");
		vr_jsonw_text(w, "description", text);
		enum vr_status s = json_type(w, k->type, sub, depth + 1, d);
		if (s)
			return s;
		vr_jsonw_close(w, '}', true);
	}
	vr_jsonw_close(w, '}', true);
	if (nreq)
		vr_jsonw_strs(w, "required", req, nreq);
	vr_jsonw_member(w, "additionalProperties", true);
	fputs("false", w->f);
	if (t->nsets)
		json_sets(w, t);
	return VR_OK;
}

/* A quantity: "12 kN/m" always, a bare number too where the key has a
 * default unit. */
static void json_quantity(struct vr_jsonw *w, const struct vr_type *t)
{
	if (!t->unit) { /* only with its unit */
		vr_jsonw_text(w, "type", "string");
		vr_jsonw_text(w, "pattern", QUANTITY_PATTERN);
		return;
	}
	vr_jsonw_open(w, "anyOf", '[');
	vr_jsonw_open(w, NULL, '{');
	vr_jsonw_text(w, "type", "number");
	json_bounds(w, t);
	vr_jsonw_close(w, '}', true);
	vr_jsonw_open(w, NULL, '{');
	vr_jsonw_text(w, "type", "string");
	vr_jsonw_text(w, "pattern", QUANTITY_PATTERN);
	vr_jsonw_close(w, '}', true);
	vr_jsonw_close(w, ']', true);
}

/* The keywords of type t into the object w is in. */
static enum vr_status json_type(struct vr_jsonw *w, const struct vr_type *t, const char *path, int depth,
				struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	if (depth > MAX_DEPTH)
		return vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			       "the key tables nest deeper than %d at '%s' (expected a tree)", MAX_DEPTH, path);
	switch (t->kind) {
	case VR_TYPE_TEXT:
	case VR_TYPE_REF:
	case VR_TYPE_UNIT:
		vr_jsonw_text(w, "type", "string");
		vr_jsonw_num(w, "minLength", 1);
		break;
	case VR_TYPE_NAME:
		vr_jsonw_text(w, "type", "string");
		vr_jsonw_text(w, "pattern", "^[A-Za-z_][A-Za-z0-9_-]{0,63}$");
		vr_jsonw_open(w, "not", '{');
		vr_jsonw_text(w, "const", "ground");
		vr_jsonw_close(w, '}', true);
		break;
	case VR_TYPE_DATE:
		vr_jsonw_text(w, "type", "string");
		vr_jsonw_text(w, "pattern", "^[0-9]{4}-[0-9]{2}-[0-9]{2}$");
		break;
	case VR_TYPE_BOOL:
		vr_jsonw_text(w, "type", "boolean");
		break;
	case VR_TYPE_NUMBER:
	case VR_TYPE_COUNT:
		vr_jsonw_text(w, "type", t->kind == VR_TYPE_COUNT ? "integer" : "number");
		json_bounds(w, t);
		break;
	case VR_TYPE_QUANTITY:
		json_quantity(w, t);
		break;
	case VR_TYPE_CHOICE:
		vr_jsonw_strs(w, "enum", t->words, t->n);
		break;
	case VR_TYPE_MAP:
		s = json_fields(w, t, path, depth, d);
		break;
	case VR_TYPE_DICT:
		vr_jsonw_text(w, "type", "object");
		vr_jsonw_num(w, "minProperties", 1);
		vr_jsonw_open(w, "additionalProperties", '{');
		s = json_type(w, t->item, path, depth + 1, d);
		vr_jsonw_close(w, '}', true);
		break;
	case VR_TYPE_LIST:
		vr_jsonw_text(w, "type", "array");
		if (t->min && t->lo > 0)
			vr_jsonw_num(w, "minItems", t->lo);
		if (t->max)
			vr_jsonw_num(w, "maxItems", t->hi);
		vr_jsonw_open(w, "items", '{');
		s = json_type(w, t->item, path, depth + 1, d);
		vr_jsonw_close(w, '}', true);
		break;
	case VR_TYPE_ANY:
		vr_jsonw_open(w, "anyOf", '[');
		for (size_t i = 0; i < t->n && !s; i++) {
			vr_jsonw_open(w, NULL, '{');
			s = json_type(w, t->alts[i], path, depth + 1, d);
			vr_jsonw_close(w, '}', true);
		}
		vr_jsonw_close(w, ']', true);
		break;
	}
	return s;
}

enum vr_status vr_caseschema_json(FILE *f, const struct vr_type *root, const char *title, struct vr_diag *d)
{
	struct vr_jsonw w = {.f = f};
	vr_jsonw_open(&w, NULL, '{');
	vr_jsonw_text(&w, "$schema", "https://json-schema.org/draft/2020-12/schema");
	vr_jsonw_text(&w, "title", title);
	enum vr_status s = json_type(&w, root, "", 0, d);
	if (s)
		return s;
	vr_jsonw_close(&w, '}', true);
	fputc('\n', f);
	if (w.bad)
		return vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			       "the schema's '%s' is not a finite number (expected finite bounds)", w.bad);
	return ferror(f) ? vr_fail(d, VR_E_IO, NULL, 0, 0, "cannot write the schema") : VR_OK;
}

/* ---- the manual's key list ------------------------------------------- */

static void put(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void put(char *buf, size_t size, const char *fmt, ...)
{
	size_t len = strlen(buf);
	if (len + 1 >= size)
		return;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf + len, size - len, fmt, ap);
	va_end(ap);
}

static void range(char *buf, size_t size, const struct vr_type *t)
{
	char lo[32], hi[32];
	vr_format_shortest(lo, t->lo);
	vr_format_shortest(hi, t->hi);
	if (t->min && t->max)
		put(buf, size, " from %s%s to %s%s", lo, t->open ? " (not included)" : "", hi,
		    t->open_max ? " (not included)" : "");
	else if (t->min)
		put(buf, size, " %s %s", t->open ? ">" : ">=", lo);
}

/* What a value of t may be, in words. */
static void phrase(char *buf, size_t size, const struct vr_type *t, int depth)
{
	if (depth > MAX_DEPTH)
		return;
	switch (t->kind) {
	case VR_TYPE_TEXT:
		put(buf, size, "text");
		break;
	case VR_TYPE_NAME:
		put(buf, size, "a name (up to 64 of A-Z a-z 0-9 _ -, not starting with a digit or -; not ground)");
		break;
	case VR_TYPE_REF:
		put(buf, size, "a name (or label) given in the case");
		break;
	case VR_TYPE_UNIT:
		put(buf, size, "a unit udunits2 knows");
		break;
	case VR_TYPE_DATE:
		put(buf, size, "a date, YYYY-MM-DD");
		break;
	case VR_TYPE_BOOL:
		put(buf, size, "true or false");
		break;
	case VR_TYPE_NUMBER:
	case VR_TYPE_COUNT:
		put(buf, size, "%s", t->kind == VR_TYPE_COUNT ? "a whole number" : "a number");
		range(buf, size, t);
		if (t->unit)
			put(buf, size, " (%s)", t->unit);
		break;
	case VR_TYPE_QUANTITY:
		put(buf, size, "a quantity");
		range(buf, size, t);
		if (t->unit)
			put(buf, size, " (a number in %s, or a number and its unit)", t->unit);
		else
			put(buf, size, " (a number and its unit)");
		break;
	case VR_TYPE_CHOICE:
		for (size_t i = 0; i < t->n; i++)
			put(buf, size, "%s%s",
			    i == 0	   ? (t->n > 1 ? "one of " : "the word ")
			    : i + 1 < t->n ? ", "
					   : " or ",
			    t->words[i]);
		break;
	case VR_TYPE_MAP:
		put(buf, size, "a mapping of the keys below");
		break;
	case VR_TYPE_DICT:
		put(buf, size, "a mapping of mass names to values: ");
		phrase(buf, size, t->item, depth + 1);
		break;
	case VR_TYPE_LIST:
		if (t->min && t->max && t->lo == t->hi)
			put(buf, size, "a list of exactly %g: ", t->lo);
		else
			put(buf, size, "a list, each item ");
		phrase(buf, size, t->item, depth + 1);
		break;
	case VR_TYPE_ANY:
		for (size_t i = 0; i < t->n; i++) {
			put(buf, size, "%s", i == 0 ? "either " : "; or ");
			phrase(buf, size, t->alts[i], depth + 1);
		}
		break;
	}
}

/* The rules among the keys of a mapping (the one t is, or holds). */
static const struct vr_type *map_with_sets(const struct vr_type *t, int depth)
{
	if (!t || depth > MAX_DEPTH)
		return NULL;
	if (t->kind == VR_TYPE_MAP)
		return t->nsets ? t : NULL;
	if (t->kind == VR_TYPE_LIST || t->kind == VR_TYPE_DICT)
		return map_with_sets(t->item, depth + 1);
	for (size_t i = 0; t->kind == VR_TYPE_ANY && i < t->n; i++)
		if (map_with_sets(t->alts[i], depth + 1))
			return map_with_sets(t->alts[i], depth + 1);
	return NULL;
}

static void sets_phrase(char *buf, size_t size, const struct vr_type *m, const char *lead)
{
	static const char *const rule[] = {"at most one of", "exactly one of", "at least one of"};
	for (size_t i = 0; i < m->nsets; i++) {
		const struct vr_keyset *ks = &m->sets[i];
		if (ks->rule == VR_AT_LEAST_ONE && ks->n == 1) {
			put(buf, size, "%s%s is required", i ? "; " : lead, ks->keys[0]);
			continue;
		}
		if (ks->rule == VR_AT_MOST_ONE && ks->n == 2) {
			put(buf, size, "%snot both %s and %s", i ? "; " : lead, ks->keys[0], ks->keys[1]);
			continue;
		}
		put(buf, size, "%s%s", i ? "; " : lead, rule[ks->rule]);
		for (size_t k = 0; k < ks->n; k++)
			put(buf, size, "%s%s", k == 0 ? " " : k + 1 < ks->n ? ", " : " or ", ks->keys[k]);
	}
	put(buf, size, ".");
}

/* Text for roff: a backslash is \e, and no line starts with a control
 * character. */
static void roff_text(FILE *f, const char *s)
{
	if (*s == '.' || *s == '\'')
		fputs("\\&", f);
	for (; *s; s++)
		if (*s == '\\')
			fputs("\\e", f);
		else if (*s == '-')
			fputs("\\-", f);
		else
			fputc(*s, f);
}

/* The roff writer; a key two alternatives share (a base entry's motion,
 * for one support or several) is listed once. */
struct rw {
	FILE *f;
	struct vr_diag *d;
	char seen[400][300]; /* a key path (sub[300]) */
	size_t nseen;
};

static bool seen_before(struct rw *r, const char *path)
{
	for (size_t i = 0; i < r->nseen; i++)
		if (!strcmp(r->seen[i], path))
			return true;
	if (r->nseen < 400)
		snprintf(r->seen[r->nseen++], sizeof r->seen[0], "%s", path);
	return false;
}

static enum vr_status roff_type(struct rw *r, const struct vr_type *t, const char *path, int depth);

static enum vr_status roff_fields(struct rw *r, const struct vr_type *t, const char *path, int depth)
{
	FILE *f = r->f;
	struct vr_diag *d = r->d;
	for (size_t i = 0; i < t->n; i++) {
		const struct vr_field *k = &t->fields[i];
		char sub[300], what[2000] = "";
		snprintf(sub, sizeof sub, "%s%s%s", path, *path ? "." : "", k->key);
		if (!described(k, sub, d))
			return d->status;
		if (seen_before(r, sub))
			continue;
		phrase(what, sizeof what, k->type, depth);
		fputs(".TP\n.B ", f);
		roff_text(f, sub);
		fputc('\n', f);
		roff_text(f, k->doc);
		fputc('\n', f);
		fputs("Value: ", f);
		roff_text(f, what);
		fputs(k->required ? ". Required.\n" : ".\n", f);
		const struct vr_type *m = map_with_sets(k->type, depth);
		if (m) {
			char rules[600] = "";
			sets_phrase(rules, sizeof rules, m, "Of its keys, ");
			roff_text(f, rules);
			fputc('\n', f);
		}
		if (k->dflt) {
			fputs("Default: ", f);
			roff_text(f, k->dflt);
			fputs(k->dflt[strlen(k->dflt) - 1] == '.' ? "\n" : ".\n", f);
		}
		enum vr_status s = roff_type(r, k->type, sub, depth + 1);
		if (s)
			return s;
	}
	return VR_OK;
}

/* The keys a value of t holds, under path. */
static enum vr_status roff_type(struct rw *r, const struct vr_type *t, const char *path, int depth)
{
	if (depth > MAX_DEPTH)
		return vr_fail(r->d, VR_E_INTERNAL, NULL, 0, 0,
			       "the key tables nest deeper than %d at '%s' (expected a tree)", MAX_DEPTH, path);
	char sub[300];
	enum vr_status s = VR_OK;
	switch (t->kind) {
	case VR_TYPE_MAP:
		return roff_fields(r, t, path, depth);
	case VR_TYPE_LIST:
		snprintf(sub, sizeof sub, "%s[]", path);
		return roff_type(r, t->item, sub, depth + 1);
	case VR_TYPE_DICT:
		snprintf(sub, sizeof sub, "%s.MASS", path);
		return roff_type(r, t->item, sub, depth + 1);
	case VR_TYPE_ANY:
		for (size_t i = 0; i < t->n && !s; i++)
			s = roff_type(r, t->alts[i], path, depth + 1);
		return s;
	default:
		return VR_OK;
	}
}

enum vr_status vr_caseschema_roff(FILE *f, const struct vr_type *root, struct vr_diag *d)
{
	struct rw *r = calloc(1, sizeof *r);
	if (!r)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	r->f = f;
	r->d = d;
	if (root->kind == VR_TYPE_MAP && root->nsets) { /* the top's own rules, before its keys */
		char rules[600] = "";
		sets_phrase(rules, sizeof rules, root, "Of the top keys, ");
		fputs(".PP\n", f);
		roff_text(f, rules);
		fputc('\n', f);
	}
	enum vr_status s = roff_type(r, root, "", 0);
	free(r);
	if (!s && ferror(f))
		s = vr_fail(d, VR_E_IO, NULL, 0, 0, "cannot write the key list");
	return s;
}
