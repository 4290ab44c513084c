/* schema — walking a libyaml document against fixed key tables.
 *
 * The one YAML schema walker of case files and templates: each mapping is
 * checked against a const table of its keys, so unknown keys (with a "did
 * you mean" for a likely typo), duplicates and missing required keys are
 * found in one place and reported at FILE:LINE:COL of the offending node
 * (libyaml's marks).  Nothing here knows what a key means.
 */
#ifndef VR_SCHEMA_H
#define VR_SCHEMA_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <yaml.h>

#include "diag.h"
#include "units.h"

/* The document being walked and where its errors go. */
struct vr_schema {
	yaml_document_t *doc;
	const char *file; /* path, for diagnostics */
	struct vr_diag *d;
	struct vr_units **units;    /* where values with units load the unit system; NULL: bare numbers only */
	const unsigned char *bytes; /* the text parsed (len bytes), to see an explicit tag; NULL: not known */
	size_t len;
};

/* What a key's value may be.  The walk checks values with the functions
 * below; a type only describes them, for the JSON Schema and the
 * vibreport-case(5) page generated from the very tables the walk uses
 * (caseschema.h), so the two cannot drift apart. */
enum vr_type_kind {
	VR_TYPE_TEXT,	  /* non-empty text */
	VR_TYPE_NAME,	  /* a new identifier (vr_schema_identifier), not "ground" */
	VR_TYPE_REF,	  /* a name or label given elsewhere in the file */
	VR_TYPE_UNIT,	  /* a udunits2 unit name */
	VR_TYPE_DATE,	  /* YYYY-MM-DD */
	VR_TYPE_BOOL,	  /* true or false */
	VR_TYPE_NUMBER,	  /* a plain number from lo to hi */
	VR_TYPE_COUNT,	  /* a whole number from lo to hi */
	VR_TYPE_QUANTITY, /* a number in unit, or a number and a unit ("2e5 N/m") */
	VR_TYPE_CHOICE,	  /* one of words */
	VR_TYPE_MAP,	  /* a mapping of the keys in fields */
	VR_TYPE_DICT,	  /* a mapping of REF keys to item values */
	VR_TYPE_LIST,	  /* a list of lo to hi items */
	VR_TYPE_ANY	  /* one of alts */
};

struct vr_field;

/* Keys of one mapping that the walk takes together: at most one of them,
 * exactly one, or at least one (speed_rpm, omega, frequency_hz, speed). */
enum vr_keyset_rule { VR_AT_MOST_ONE, VR_EXACTLY_ONE, VR_AT_LEAST_ONE };
struct vr_keyset {
	enum vr_keyset_rule rule;
	const char *const *keys;
	size_t n;
};
#define VR_KEYSET(r, k)                                                                                                \
	{                                                                                                              \
		r, k, VR_COUNT_OF(k)                                                                                   \
	}

struct vr_type {
	enum vr_type_kind kind;
	const char *unit;		   /* NUMBER, QUANTITY: a bare number's unit; NULL: none */
	double lo, hi;			   /* the range; LIST: the number of items */
	bool min, max;			   /* lo, hi bound it */
	bool open, open_max;		   /* lo (hi) itself is out of range */
	const char *const *words;	   /* CHOICE */
	const struct vr_field *fields;	   /* MAP */
	const struct vr_type *item;	   /* LIST, DICT */
	const struct vr_type *const *alts; /* ANY */
	size_t n;			   /* words, fields or alts */
	const struct vr_keyset *sets;	   /* MAP: the rules among its keys */
	size_t nsets;
};

/* A key allowed in a mapping. */
struct vr_field {
	const char *key;	    /* YAML key */
	bool required;		    /* missing is an error */
	const struct vr_type *type; /* its value; NULL in tables no schema describes */
	const char *dflt;	    /* what leaving it out means, for the manual; NULL: nothing */
	const char *doc;	    /* what it is, one sentence for the manual */
};

/* Types every part of the walk shares. */
extern const struct vr_type vr_schema_t_text, vr_schema_t_name, vr_schema_t_ref, vr_schema_t_bool, vr_schema_t_date,
	vr_schema_t_unit;
#define VR_COUNT_OF(a) (sizeof(a) / sizeof((a)[0]))
/* Shorthands for the tables' types. */
// clang-format off
#define VR_T_QTY(u) {.kind = VR_TYPE_QUANTITY, .unit = u}
#define VR_T_QTY_GE0(u) {.kind = VR_TYPE_QUANTITY, .unit = u, .min = true}
#define VR_T_QTY_GT0(u) {.kind = VR_TYPE_QUANTITY, .unit = u, .min = true, .open = true}
#define VR_T_NUM_GE0 {.kind = VR_TYPE_NUMBER, .min = true}
#define VR_T_NUM_GT0 {.kind = VR_TYPE_NUMBER, .min = true, .open = true}
#define VR_T_COUNT(a, b) {.kind = VR_TYPE_COUNT, .lo = a, .hi = b, .min = true, .max = true}
#define VR_T_LIST(t, a, b) {.kind = VR_TYPE_LIST, .item = t, .lo = a, .hi = b, .min = true, .max = (b) > 0}
#define VR_T_MAP(tab) {.kind = VR_TYPE_MAP, .fields = tab, .n = VR_COUNT_OF(tab)}
#define VR_T_MAP_SETS(tab, s) \
	{.kind = VR_TYPE_MAP, .fields = tab, .n = VR_COUNT_OF(tab), .sets = s, .nsets = VR_COUNT_OF(s)}
#define VR_T_DICT(t) {.kind = VR_TYPE_DICT, .item = t}
#define VR_T_CHOICE(w) {.kind = VR_TYPE_CHOICE, .words = w, .n = VR_COUNT_OF(w)}
#define VR_T_ANY(a) {.kind = VR_TYPE_ANY, .alts = a, .n = VR_COUNT_OF(a)}
// clang-format on

/* VR_E_DATA at node n (n NULL: no line and column). */
enum vr_status vr_schema_fail(const struct vr_schema *y, const yaml_node_t *n, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
enum vr_status vr_schema_vfail(const struct vr_schema *y, const yaml_node_t *n, const char *fmt, va_list ap)
	__attribute__((format(printf, 3, 0)));

yaml_node_t *vr_schema_node(const struct vr_schema *y, int id);
/* "a scalar", "an empty value", "a list", "a mapping", "nothing". */
const char *vr_schema_kind(const yaml_node_t *n);
/* A scalar's text (n must be a scalar). */
const char *vr_schema_scalar(const yaml_node_t *n);
/* Plain-scalar null ("", "~", "null") counts as absent for optional keys. */
bool vr_schema_is_null(const yaml_node_t *n);
/* The candidate closest to s if it is close enough to be a likely typo. */
const char *vr_schema_nearest(const char *s, const char *const *cand, size_t n);

/* Check a mapping against its key table; out[i] gets the value node of
 * table[i].key or NULL (an optional key given as null is NULL too).  where
 * names the mapping in messages. */
enum vr_status vr_schema_fields(const struct vr_schema *y, yaml_node_t *map, const char *where,
				const struct vr_field *table, size_t ntable, yaml_node_t **out);

/* Parse a number the way case files must write it: C locale, decimal, finite,
 * nothing after it.  Returns false (and leaves *out alone) otherwise; *why
 * then says what was wrong. */
bool vr_schema_parse_number(const char *s, double *out, const char **why);

/* A plain (unquoted) scalar number at n; number_range: > 0 (positive) or
 * >= 0; count: a whole number in [lo, hi].  what names it in messages. */
enum vr_status vr_schema_number(const struct vr_schema *y, yaml_node_t *n, const char *what, double *out);
enum vr_status vr_schema_number_range(const struct vr_schema *y, yaml_node_t *n, const char *what, double *out,
				      bool positive);
/* A value of dim: a plain number (SI), or with y->units a number with a
 * unit, quoted or not ("2e5 N/m", "3000/9.81 kg"), converted to SI by
 * udunits2; a unit of another quantity is an error that names both. */
enum vr_status vr_schema_quantity(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
				  double *out);

/* A physical value's magnitude in SI (0 aside) lies within these: masses
 * from a MEMS proof mass to a dam, and room for the squares and products
 * the solve forms (omega^2, F/k, x omega^2) in a double. */
#define VR_PHYSICAL_MIN 1e-30
#define VR_PHYSICAL_MAX 1e30
/* vr_schema_quantity_in without that check, for a value a scale factor
 * multiplies (a matrix entry): its caller checks the product. */
enum vr_status vr_schema_quantity_unscaled(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
					   double per_si, double *out);
/* The check of it at n (what and its text name the value). */
enum vr_status vr_schema_physical(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
				  double si);
enum vr_status vr_schema_quantity_range(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
					double *out, bool positive);
/* The same for a key with a unit of its own (speed_rpm, from (Hz)): a bare
 * number is in that unit, a value with a unit is converted to SI and then
 * to the key's unit, per_si of them to one SI unit. */
enum vr_status vr_schema_quantity_in(const struct vr_schema *y, yaml_node_t *n, const char *what, enum vr_dim dim,
				     double per_si, double *out);
/* v > 0 (positive) or >= 0, else "WHAT is X (expected a number > 0)". */
enum vr_status vr_schema_sign(const struct vr_schema *y, yaml_node_t *n, const char *what, double v, bool positive);
enum vr_status vr_schema_count(const struct vr_schema *y, yaml_node_t *n, const char *what, size_t lo, size_t hi,
			       size_t *out);

/* An identifier as case files name masses: [A-Za-z_][A-Za-z0-9_-]*. */
bool vr_schema_identifier(const char *s);
/* A calendar date written YYYY-MM-DD, the day valid for its month. */
bool vr_schema_date(const char *s);

/* strdup that reports running out of memory in the diagnostic. */
char *vr_schema_strdup(struct vr_schema *y, const char *s);
/* A non-empty text scalar without NUL, copied into *out (the caller frees). */
enum vr_status vr_schema_text(struct vr_schema *y, yaml_node_t *n, const char *what, char **out);

/* One of nwords words (its index in *out), else "WHAT is X (expected a, b or c)". */
enum vr_status vr_schema_choice(struct vr_schema *y, yaml_node_t *n, const char *what, const char *const *words,
				size_t nwords, size_t *out);

#endif
