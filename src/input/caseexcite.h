/* caseexcite — the case file's damping: and excitation: blocks (part of the
 * case stage; see casewalk.h).  Each fills x->c from its mapping or returns
 * one located VR_E_DATA (VR_E_NOMEM) in the walk's diagnostic. */
#ifndef VR_CASEEXCITE_H
#define VR_CASEEXCITE_H

#include "casewalk.h"

/* damping: {ratio: z | [z1..zn]} into c->zeta (n already known). */
enum vr_status vr_caseexcite_damping(struct vr_casewalk *x, yaml_node_t *map);

/* excitation: the speed, forces and base motion; sets c->omega and the
 * net force at the running speed. */
enum vr_status vr_caseexcite_parse(struct vr_casewalk *x, yaml_node_t *map);

/* The damping: and excitation: blocks, for the schema. */
extern const struct vr_type vr_caseexcite_damping_type, vr_caseexcite_type;

#endif
