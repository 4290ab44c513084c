/* casewalk — what the case stage's files share while they walk one tree.
 *
 * Private to case.c, caseexcite.c and caseanalysis.c: the walk's context
 * (the document, its path, the diagnostic, the case being filled) and the
 * small checks every part of the walk makes.  Each check either fills its
 * output or records one located error in the diagnostic and returns it.
 */
#ifndef VR_CASEWALK_H
#define VR_CASEWALK_H

#include "case.h"
#include "schema.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <yaml.h>

struct vr_casewalk {
	struct vr_schema y; /* the document, its path, the diagnostic */
	struct vr_case *c;
};

static inline enum vr_status at(struct vr_casewalk *x, const yaml_node_t *n, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static inline enum vr_status at(struct vr_casewalk *x, const yaml_node_t *n, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	enum vr_status s = vr_schema_vfail(&x->y, n, fmt, ap);
	va_end(ap);
	return s;
}

static inline struct vr_loc loc_of(const yaml_node_t *n)
{
	return (struct vr_loc){n->start_mark.line + 1, n->start_mark.column + 1};
}

static inline enum vr_status fields(struct vr_casewalk *x, yaml_node_t *map, const char *where,
				    const struct vr_field *table, size_t ntable, yaml_node_t **out)
{
	return vr_schema_fields(&x->y, map, where, table, ntable, out);
}

static inline enum vr_status text(struct vr_casewalk *x, yaml_node_t *n, const char *what, char **out)
{
	return vr_schema_text(&x->y, n, what, out);
}

static inline size_t seq_len(const yaml_node_t *n)
{
	return (size_t)(n->data.sequence.items.top - n->data.sequence.items.start);
}

static inline yaml_node_t *seq_at(struct vr_casewalk *x, const yaml_node_t *n, size_t i)
{
	return vr_schema_node(&x->y, n->data.sequence.items.start[i]);
}

static inline enum vr_status list(struct vr_casewalk *x, yaml_node_t *n, const char *what)
{
	return n->type == YAML_SEQUENCE_NODE ? VR_OK : at(x, n, "%s is %s (expected a list)", what, vr_schema_kind(n));
}

/* calloc that records "out of memory" in the diagnostic; never NULL for count 0 */
void *vr_casewalk_alloc(struct vr_casewalk *x, size_t count, size_t size);
#define ALLOC(x, p, cnt) ((p) = vr_casewalk_alloc((x), (cnt), sizeof *(p)))

/* A new name (an identifier other than "ground") into *out. */
enum vr_status vr_casewalk_name(struct vr_casewalk *x, yaml_node_t *n, const char *what, char **out);

/* The DOF a reference (mass name or label) points at, or an error that
 * suggests the nearest name; "ground" (VR_GROUND) when ground_ok. */
enum vr_status vr_casewalk_dof_ref(struct vr_casewalk *x, yaml_node_t *n, const char *what, bool ground_ok,
				   size_t *out);

#endif
