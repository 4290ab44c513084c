/* caseschema — the case file's JSON Schema and key reference, made from the
 * parser's own key tables.
 *
 * The case walk checks every mapping against a fixed table of its keys
 * (schema.h), and each key there carries the type of its value, a default
 * and a sentence.  This turns such a tree of tables (vr_caseload_type, or a
 * template's) into a JSON Schema (draft 2020-12), which editors read
 * through the yaml-language-server modeline, and into the roff key list
 * of vibreport-case(5).  A key without a type is an error here rather than
 * a hole in the schema, so neither can miss a key the parser knows.
 */
#ifndef VR_CASESCHEMA_H
#define VR_CASESCHEMA_H

#include <stdio.h>

#include "diag.h"
#include "schema.h"

/* The schema of documents of type root, titled title, into f. */
enum vr_status vr_caseschema_json(FILE *f, const struct vr_type *root, const char *title, struct vr_diag *d);

/* Every key under root as a roff tagged paragraph (.TP): its path from the
 * top (analysis.speed_sweep.points, masses[].name), what its value may be,
 * its default and its sentence. */
enum vr_status vr_caseschema_roff(FILE *f, const struct vr_type *root, struct vr_diag *d);

#endif
