/* caseunits — the case's units: block; see caseunits.c.  Private to the
 * case stage. */
#ifndef VR_CASEUNITS_H
#define VR_CASEUNITS_H

#include "casewalk.h"

/* units: into c->shown (allocated here; vr_case_free frees it). */
enum vr_status vr_caseunits_parse(struct vr_casewalk *x, yaml_node_t *map);

/* The units: block, for the schema. */
extern const struct vr_type vr_caseunits_type;

#endif
