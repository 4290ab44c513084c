/* casebody — rigid bodies of a topology case and the points on them; see
 * casebody.c.  Private to the case stage. */
#ifndef VR_CASEBODY_H
#define VR_CASEBODY_H

#include "casewalk.h"

/* bodies: the list seq, each body's two DOFs from first on (names,
 * labels, masses and kinds already allocated for them). */
enum vr_status vr_casebody_parse(struct vr_casewalk *x, yaml_node_t *seq, size_t first);

/* A spring end: a mass, ground or a body's centre by name, or
 * {body: NAME, offset: a}; *rot and *arm are its lever (VR_GROUND, 0
 * without one). */
enum vr_status vr_casebody_end(struct vr_casewalk *x, yaml_node_t *n, size_t *dof, size_t *rot, double *arm);

/* A force's point: at (a mass or a body) and, when offset is given, the
 * lever along the body at must then name. */
enum vr_status vr_casebody_force_point(struct vr_casewalk *x, yaml_node_t *at_node, yaml_node_t *offset, size_t *dof,
				       size_t *rot, double *arm);

/* The bodies: list and a spring end (a DOF, or a point on a body), for the
 * schema. */
extern const struct vr_type vr_casebody_type, vr_casebody_end_type;

#endif
