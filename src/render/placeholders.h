/* placeholders — what a template's ${name} can say, once.
 *
 * A registry (name, whether it needs the steady state, a line for the
 * manual, its text function) in designated initializers: adding a
 * placeholder touches this module alone.  vr_text_expand fills a
 * template's text from it, and vibreport-case(5)'s list of placeholders is
 * written from it by the build (mancase).  Texts are Pango markup, the
 * case's own words escaped.
 */
#ifndef VR_PLACEHOLDERS_H
#define VR_PLACEHOLDERS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "results.h"

struct vr_placeholder {
	const char *name;  /* as in ${name} */
	bool forced;	   /* reads the steady state: a case without an excitation has none */
	const char *about; /* what it says, for the manual (roff-safe plain text) */
	void (*text)(const struct vr_results *r, char *buf, size_t size);
};
extern const struct vr_placeholder vr_placeholders[];
extern const size_t vr_nplaceholders;

/* The placeholder of that name, or NULL. */
const struct vr_placeholder *vr_placeholders_find(const char *name);

/* The names, comma-separated, into buf (cut at size). */
void vr_placeholders_names(char *buf, size_t size);

/* The list as roff (.TP items), for the manual. */
void vr_placeholders_roff(FILE *f);

#endif
