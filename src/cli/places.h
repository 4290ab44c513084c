/* places — where the program's installed files are.
 *
 * The named templates and the case files' JSON Schema: in the checkout for
 * a binary in its build tree, else installed next to the binary
 * (bindir/../share/vibreport, so a moved prefix or a DESTDIR works), else
 * at the configured datadir.  Paths only: nothing is opened or printed.
 */
#ifndef VR_PLACES_H
#define VR_PLACES_H

#include <stdbool.h>
#include <stddef.h>

/* The templates' folder into dir: VIBREPORT_TEMPLATES; the checkout's for
 * a binary in its build tree; the installed ones next to the binary, then
 * at the configured datadir; the checkout's as the last try (its error
 * names that path). */
void vr_places_templates(char *dir, size_t size);

/* The case files' JSON Schema beside the templates found (installed as
 * share/vibreport/case.schema.json, in the checkout as docs/), as an
 * absolute path; false when there is none or it does not fit. */
bool vr_places_schema(char *path, size_t size);

#endif
