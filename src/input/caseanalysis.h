/* caseanalysis — the case file's analysis:, reference: and report: blocks
 * (part of the case stage; see casewalk.h).  Each fills x->c from its
 * mapping or returns one located VR_E_DATA (VR_E_NOMEM). */
#ifndef VR_CASEANALYSIS_H
#define VR_CASEANALYSIS_H

#include "casewalk.h"

/* analysis: over the defaults already in c (the time window needs c->omega). */
enum vr_status vr_caseanalysis_parse(struct vr_casewalk *x, yaml_node_t *map);

/* reference: the source, tolerance, overlay and values to check. */
enum vr_status vr_caseanalysis_reference(struct vr_casewalk *x, yaml_node_t *map);

/* study: the parameter (a caseset path, checked against the case), its
 * values (a list, or {from, to, points, scale}) each checked as --set would
 * check it, and the DOFs to track. */
enum vr_status vr_caseanalysis_study(struct vr_casewalk *x, yaml_node_t *map);

/* report: the deliverable's front matter. */
enum vr_status vr_caseanalysis_front(struct vr_casewalk *x, yaml_node_t *map);

/* The analysis:, reference:, report: and study: blocks, for the schema. */
extern const struct vr_type vr_caseanalysis_type, vr_caseanalysis_reference_type, vr_caseanalysis_front_type,
	vr_caseanalysis_study_type;

#endif
