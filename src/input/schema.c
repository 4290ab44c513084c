/* schema — the YAML schema walker; see schema.h. */
#include "schema.h"
#include "format.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

const struct vr_type vr_schema_t_text = {.kind = VR_TYPE_TEXT}, vr_schema_t_name = {.kind = VR_TYPE_NAME},
		     vr_schema_t_ref = {.kind = VR_TYPE_REF}, vr_schema_t_bool = {.kind = VR_TYPE_BOOL},
		     vr_schema_t_date = {.kind = VR_TYPE_DATE}, vr_schema_t_unit = {.kind = VR_TYPE_UNIT};

enum vr_status vr_schema_vfail(const struct vr_schema *y, const yaml_node_t *n, const char *fmt, va_list ap)
{
	char msg[700];
	vsnprintf(msg, sizeof msg, fmt, ap);
	return vr_fail(y->d, VR_E_DATA, y->file, n ? n->start_mark.line + 1 : 0, n ? n->start_mark.column + 1 : 0, "%s",
		       msg);
}

enum vr_status vr_schema_fail(const struct vr_schema *y, const yaml_node_t *n, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	enum vr_status s = vr_schema_vfail(y, n, fmt, ap);
	va_end(ap);
	return s;
}

yaml_node_t *vr_schema_node(const struct vr_schema *y, int id)
{
	return yaml_document_get_node(y->doc, id);
}

const char *vr_schema_kind(const yaml_node_t *n)
{
	switch (n->type) {
	case YAML_SCALAR_NODE:
		return n->data.scalar.length ? "a scalar" : "an empty value";
	case YAML_SEQUENCE_NODE:
		return "a list";
	case YAML_MAPPING_NODE:
		return "a mapping";
	default:
		return "nothing";
	}
}

const char *vr_schema_scalar(const yaml_node_t *n)
{
	return (const char *)n->data.scalar.value;
}

/* Plain-scalar null ("", "~", "null") counts as absent for optional keys. */
bool vr_schema_is_null(const yaml_node_t *n)
{
	if (n->type != YAML_SCALAR_NODE || n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
		return false;
	const char *s = vr_schema_scalar(n);
	return !*s || !strcmp(s, "~") || !strcmp(s, "null") || !strcmp(s, "Null") || !strcmp(s, "NULL");
}

static size_t min3(size_t a, size_t b, size_t c)
{
	return a < b ? (a < c ? a : c) : (b < c ? b : c);
}

/* Levenshtein distance, capped: only short keys and names are compared. */
static size_t edit_distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b);
	if (la > 63 || lb > 63)
		return SIZE_MAX;
	size_t row[64];
	for (size_t j = 0; j <= lb; j++)
		row[j] = j;
	for (size_t i = 1; i <= la; i++) {
		size_t diag = row[0];
		row[0] = i;
		for (size_t j = 1; j <= lb; j++) {
			size_t up = row[j];
			row[j] = min3(row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1]));
			diag = up;
		}
	}
	return row[lb];
}

/* The candidate closest to s if it is close enough to be a likely typo. */
const char *vr_schema_nearest(const char *s, const char *const *cand, size_t n)
{
	const char *best = NULL;
	size_t bestd = SIZE_MAX;
	size_t limit = strlen(s) <= 4 ? 1 : 2;
	for (size_t i = 0; i < n; i++) {
		size_t dd = edit_distance(s, cand[i]);
		if (dd < bestd) {
			bestd = dd;
			best = cand[i];
		}
	}
	return bestd <= limit ? best : NULL;
}

/* Check a mapping against its key table; out[i] gets the value node of
 * table[i].key or NULL.  where names the mapping in messages. */
enum vr_status vr_schema_fields(const struct vr_schema *y, yaml_node_t *map, const char *where,
				const struct vr_field *table, size_t ntable, yaml_node_t **out)
{
	if (map->type != YAML_MAPPING_NODE)
		return vr_schema_fail(y, map, "%s is %s (expected a mapping)", where, vr_schema_kind(map));
	for (size_t i = 0; i < ntable; i++)
		out[i] = NULL;
	for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
		yaml_node_t *k = vr_schema_node(y, p->key), *v = vr_schema_node(y, p->value);
		if (k->type != YAML_SCALAR_NODE)
			return vr_schema_fail(y, k, "key in %s is %s (expected a plain name)", where,
					      vr_schema_kind(k));
		size_t i = 0;
		while (i < ntable && strcmp(table[i].key, vr_schema_scalar(k)))
			i++;
		if (i == ntable) {
			const char *cand[24];
			size_t nc = 0;
			char list[400] = "";
			for (size_t j = 0; j < ntable && j < 24; j++) {
				cand[nc++] = table[j].key;
				size_t len = strlen(list);
				snprintf(list + len, sizeof list - len, "%s%s", j ? ", " : "", table[j].key);
			}
			const char *near = vr_schema_nearest(vr_schema_scalar(k), cand, nc);
			if (near)
				return vr_schema_fail(y, k, "unknown key '%s' in %s (did you mean '%s'?)",
						      vr_schema_scalar(k), where, near);
			return vr_schema_fail(y, k, "unknown key '%s' in %s (expected one of: %s)", vr_schema_scalar(k),
					      where, list);
		}
		if (out[i])
			return vr_schema_fail(y, k, "duplicate key '%s' in %s (expected each key once)",
					      vr_schema_scalar(k), where);
		out[i] = v;
	}
	for (size_t i = 0; i < ntable; i++) {
		if (out[i] && !table[i].required && vr_schema_is_null(out[i]))
			out[i] = NULL;
		if (table[i].required && !out[i])
			return vr_schema_fail(y, map, "missing key '%s' in %s (it is required)", table[i].key, where);
	}
	return VR_OK;
}

bool vr_schema_parse_number(const char *s, double *out, const char **why)
{
	const char *p = s;
	if (*p == '+' || *p == '-')
		p++;
	/* strtod would also take hex, "inf", "nan" and leading blanks: the case
	 * format is decimal only, so look at the first character first. */
	if (!(*p >= '0' && *p <= '9') && !(*p == '.' && p[1] >= '0' && p[1] <= '9')) {
		const char *q = p;
		if (!strncasecmp(q, ".inf", 4) || !strncasecmp(q, "inf", 3))
			*why = "infinity is not a finite number";
		else if (!strncasecmp(q, ".nan", 4) || !strncasecmp(q, "nan", 3))
			*why = "NaN is not a number";
		else
			*why = "not a number";
		return false;
	}
	if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
		*why = "hexadecimal is not accepted";
		return false;
	}
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	if (*end) {
		*why = "trailing characters after the number";
		return false;
	}
	if (errno == ERANGE && (v == HUGE_VAL || v == -HUGE_VAL)) {
		*why = "number overflows a double";
		return false;
	}
	if (!isfinite(v)) {
		*why = "not a finite number";
		return false;
	}
	if (errno == ERANGE && v != 0 && fabs(v) < 2.2250738585072014e-308) {
		/* subnormal results are representable: accept them as written */
		errno = 0;
	}
	if (errno == ERANGE) {
		*why = "number underflows to zero";
		return false;
	}
	*out = v;
	return true;
}

/* A number written with an explicit tag (!!str 5) is text the author
 * marked as such: refused, as the tag would be ignored otherwise.  libyaml
 * gives plain scalars the same tag, so the source text is looked at. */
static enum vr_status untagged(const struct vr_schema *y, const yaml_node_t *n, const char *what)
{
	if (!y->bytes || n->start_mark.index >= y->len || y->bytes[n->start_mark.index] != '!')
		return VR_OK;
	const char *tag = (const char *)y->bytes + n->start_mark.index;
	return vr_schema_fail(y, n, "%s carries the tag %.*s (expected an untagged number)", what,
			      (int)strcspn(tag, " \t\r\n,]}"), tag);
}

enum vr_status vr_schema_number(const struct vr_schema *y, yaml_node_t *n, const char *what, double *out)
{
	enum vr_status s;
	if (n->type != YAML_SCALAR_NODE)
		return vr_schema_fail(y, n, "%s is %s (expected a number)", what, vr_schema_kind(n));
	if (n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
		return vr_schema_fail(y, n, "%s is a quoted string \"%.40s\" (expected an unquoted number)", what,
				      vr_schema_scalar(n));
	if ((s = untagged(y, n, what)))
		return s;
	const char *why = NULL;
	if (!*vr_schema_scalar(n))
		return vr_schema_fail(y, n, "%s is empty (expected a number)", what);
	if (!vr_schema_parse_number(vr_schema_scalar(n), out, &why))
		return vr_schema_fail(y, n, "%s '%.40s': %s (expected a finite decimal number)", what,
				      vr_schema_scalar(n), why);
	return VR_OK;
}

enum vr_status vr_schema_sign(const struct vr_schema *y, yaml_node_t *n, const char *what, double v, bool positive)
{
	if (positive && !(v > 0))
		return vr_schema_fail(y, n, "%s is %s (expected a number > 0)", what, vr_schema_scalar(n));
	if (!positive && v < 0)
		return vr_schema_fail(y, n, "%s is %s (expected a number >= 0)", what, vr_schema_scalar(n));
	return VR_OK;
}

enum vr_status vr_schema_number_range(const struct vr_schema *y, yaml_node_t *n, const char *what, double *out,
				      bool positive)
{
	enum vr_status s = vr_schema_number(y, n, what, out);
	return s ? s : vr_schema_sign(y, n, what, *out, positive);
}

/* Worth handing to udunits2: a unit symbol or an operator, and not one of
 * the non-numbers the plain reader words better (inf, nan, hex). */
static bool unit_text(const char *s)
{
	const char *p = s + (*s == '+' || *s == '-');
	if (!strncasecmp(p, "inf", 3) || !strncasecmp(p, ".inf", 4) || !strncasecmp(p, "nan", 3) ||
	    !strncasecmp(p, ".nan", 4) || !strncasecmp(p, "0x", 2))
		return false;
	char *end;
	(void)strtod(s, &end);
	if (!*end)
		return false; /* a decimal number out of range: the plain reader says so */
	for (; *p; p++)
		if (isalpha((unsigned char)*p) || strchr("/*^()", *p) || (unsigned char)*p >= 0x80)
			return true;
	return false;
}

enum vr_status vr_schema_physical(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
				  double si)
{
	if (dim == VR_DIM_NONE || si == 0 || (fabs(si) >= VR_PHYSICAL_MIN && fabs(si) <= VR_PHYSICAL_MAX))
		return VR_OK;
	return vr_schema_fail(y, n,
			      "%s %s is %.3g %s in SI, outside 1e-30 to 1e30 (expected a physical value: beyond, the "
			      "solve's squares and products overflow or vanish)",
			      what, vr_schema_scalar(n), si, vr_units_si(dim));
}

enum vr_status vr_schema_quantity(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
				  double *out)
{
	return vr_schema_quantity_in(y, n, what, dim, 1, out);
}

enum vr_status vr_schema_quantity_in(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
				     double per_si, double *out)
{
	enum vr_status s = vr_schema_quantity_unscaled(y, n, what, dim, per_si, out);
	return s ? s : vr_schema_physical(y, n, what, dim, *out / per_si);
}

enum vr_status vr_schema_quantity_unscaled(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
					   double per_si, double *out)
{
	const char *t = n->type == YAML_SCALAR_NODE ? vr_schema_scalar(n) : "", *why = NULL, *given = NULL;
	bool bare = true;
	enum vr_status s = n->type == YAML_SCALAR_NODE ? untagged(y, n, what) : VR_OK;
	if (s)
		return s;
	if (n->type == YAML_SCALAR_NODE && n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE &&
	    vr_schema_parse_number(t, out, &why))
		return VR_OK;
	if (!y->units || !unit_text(t))
		return vr_schema_number(y, n, what, out);
	const char *name = vr_units_name(dim), *si = vr_units_si(dim);
	switch (vr_units_value(y->units, t, dim, out, &given, &bare)) {
	case VR_UNITS_OK:
		*out *= bare ? 1 : per_si;
		if (!isfinite(*out))
			return vr_schema_fail(y, n, "%s '%.40s' overflows (expected a finite value)", what, t);
		return VR_OK;
	case VR_UNITS_NODB:
		return vr_fail(y->d, VR_E_NOINPUT, y->file, n->start_mark.line + 1, n->start_mark.column + 1,
			       "%s '%.40s': the udunits2 unit database could not be read (expected libudunits2-data "
			       "installed, or UDUNITS2_XML_PATH naming its udunits2.xml)",
			       what, t);
	case VR_UNITS_NOMEM:
		return vr_fail(y->d, VR_E_NOMEM, y->file, 0, 0, "out of memory");
	case VR_UNITS_DIMENSION:
		if (given)
			return vr_schema_fail(y, n, "%s '%.40s' is %s (expected %s, in %s or another unit of it)", what,
					      t, given, name, si);
		return vr_schema_fail(y, n, "%s '%.40s' is not %s (expected %s, in %s or another unit of it)", what, t,
				      name, name, si);
	case VR_UNITS_OFFSET:
		return vr_schema_fail(y, n,
				      "%s '%.40s' has a unit with an offset (expected %s, in %s or another unit "
				      "proportional to it)",
				      what, t, name, si);
	case VR_UNITS_NOT_FINITE:
		return vr_schema_fail(y, n, "%s '%.40s' overflows in SI units (expected a finite value)", what, t);
	case VR_UNITS_POWER:
		return vr_schema_fail(
			y, n,
			"%s '%.40s' raises a unit to a power beyond 99 (expected %s, in %s or another unit of it)",
			what, t, name, si);
	default:
		return vr_schema_fail(y, n,
				      "%s '%.40s' is not a number with a unit udunits2 knows (expected %s: a number "
				      "in %s, or a number and a unit such as '2.5 %s')",
				      what, t, name, si, si);
	}
}

enum vr_status vr_schema_quantity_range(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
					double *out, bool positive)
{
	enum vr_status s = vr_schema_quantity(y, n, what, dim, out);
	return s ? s : vr_schema_sign(y, n, what, *out, positive);
}

enum vr_status vr_schema_count(const struct vr_schema *y, yaml_node_t *n, const char *what, size_t lo, size_t hi,
			       size_t *out)
{
	double v;
	enum vr_status s = vr_schema_number(y, n, what, &v);
	if (s)
		return s;
	if (v != floor(v) || v < (double)lo || v > (double)hi)
		return vr_schema_fail(y, n, "%s is %s (expected a whole number from %zu to %zu)", what,
				      vr_schema_scalar(n), lo, hi);
	*out = (size_t)v;
	return VR_OK;
}

bool vr_schema_identifier(const char *s)
{
	if (!((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') || *s == '_'))
		return false;
	for (s++; *s; s++)
		if (!((*s >= 'A' && *s <= 'Z') || (*s >= 'a' && *s <= 'z') || *s == '_' || *s == '-' ||
		      (*s >= '0' && *s <= '9')))
			return false;
	return true;
}

/* A calendar date as YYYY-MM-DD (the form ISO 8601 and the PDF
 * metadata share), month and day in range for that month. */
bool vr_schema_date(const char *s)
{
	int y, m, d, end = 0;
	if (strlen(s) != 10 || sscanf(s, "%4d-%2d-%2d%n", &y, &m, &d, &end) != 3 || end != 10 || s[4] != '-' ||
	    s[7] != '-')
		return false;
	static const int days[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
	bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
	return y >= 1900 && m >= 1 && m <= 12 && d >= 1 && d <= (m == 2 && !leap ? 28 : days[m - 1]);
}

char *vr_schema_strdup(struct vr_schema *y, const char *s)
{
	char *r = strdup(s);
	if (!r)
		vr_fail(y->d, VR_E_NOMEM, y->file, 0, 0, "out of memory");
	return r;
}

enum vr_status vr_schema_text(struct vr_schema *y, yaml_node_t *n, const char *what, char **out)
{
	if (n->type != YAML_SCALAR_NODE)
		return vr_schema_fail(y, n, "%s is %s (expected text)", what, vr_schema_kind(n));
	if (strlen(vr_schema_scalar(n)) != n->data.scalar.length)
		return vr_schema_fail(y, n, "%s contains a NUL character (expected text)", what);
	if (!*vr_schema_scalar(n))
		return vr_schema_fail(y, n, "%s is empty (expected text)", what);
	/* what a terminal or a PDF viewer would act on: C0 controls (but line
	 * breaks and tabs), DEL, and the bidi overrides and isolates that
	 * reorder what the reader sees */
	for (const char *p = vr_schema_scalar(n); *p; p++) {
		size_t len;
		unsigned cp = vr_format_control(p, &len);
		if (cp && cp != '\n' && cp != '\t')
			return vr_schema_fail(y, n,
					      "%s holds the control character U+%04X at byte %zu (expected printable "
					      "text: no terminal controls or bidi overrides)",
					      what, cp, (size_t)(p - vr_schema_scalar(n)));
	}
	*out = vr_schema_strdup(y, vr_schema_scalar(n));
	return *out ? VR_OK : y->d->status;
}

enum vr_status vr_schema_choice(struct vr_schema *y, yaml_node_t *n, const char *what, const char *const *words,
				size_t nwords, size_t *out)
{
	for (size_t i = 0; n->type == YAML_SCALAR_NODE && i < nwords; i++)
		if (!strcmp(vr_schema_scalar(n), words[i])) {
			*out = i;
			return VR_OK;
		}
	char list[200] = "";
	for (size_t i = 0; i < nwords; i++)
		snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s",
			 i ? (i + 1 < nwords ? ", " : " or ") : "", words[i]);
	return vr_schema_fail(y, n, "%s is %s (expected %s)", what,
			      n->type == YAML_SCALAR_NODE ? vr_schema_scalar(n) : vr_schema_kind(n), list);
}
