/* jsonw — an indented JSON writer, one member a line, that refuses
 * non-finite numbers.
 *
 * results.json (export.c) and the case files' JSON Schema (caseschema.c)
 * are written with it.  Objects and arrays open and close explicitly;
 * a member's key may be NULL inside an array.  A number that is not
 * finite is written as null and its key kept in bad, for the caller to
 * refuse the file (JSON has no NaN); -0 is written as 0.
 */
#ifndef VR_JSONW_H
#define VR_JSONW_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#define VR_JSONW_DEPTH 32

struct vr_jsonw {
	FILE *f;
	int depth;
	bool first[VR_JSONW_DEPTH]; /* no comma needed before the next member at depth */
	const char *bad;	    /* key of the first non-finite number */
};

/* A new line at the current depth. */
void vr_jsonw_indent(struct vr_jsonw *w);
/* Start a member: its comma, a new line (newline) or a space, its key. */
void vr_jsonw_member(struct vr_jsonw *w, const char *key, bool newline);
/* Open an object or array (c: '{' or '['), a member of the one it is in
 * unless it is the top; close it, on a line of its own (newline). */
void vr_jsonw_open(struct vr_jsonw *w, const char *key, char c);
void vr_jsonw_close(struct vr_jsonw *w, char c, bool newline);

/* A number where a member was started; key names it in bad. */
void vr_jsonw_num_raw(struct vr_jsonw *w, const char *key, double v);
void vr_jsonw_num(struct vr_jsonw *w, const char *key, double v);
void vr_jsonw_integer(struct vr_jsonw *w, const char *key, size_t v);
/* Text, or null for s NULL. */
void vr_jsonw_text(struct vr_jsonw *w, const char *key, const char *s);
/* Flat arrays on one line: x[i * stride], and texts. */
void vr_jsonw_nums(struct vr_jsonw *w, const char *key, const double *x, size_t n, size_t stride);
void vr_jsonw_strs(struct vr_jsonw *w, const char *key, const char *const *s, size_t n);

#endif
