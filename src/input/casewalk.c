/* casewalk — the checks the case stage's files share (see casewalk.h). */
#include "casewalk.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void *vr_casewalk_alloc(struct vr_casewalk *x, size_t count, size_t size)
{
	void *p = calloc(count ? count : 1, size);
	if (!p)
		vr_fail(x->y.d, VR_E_NOMEM, x->y.file, 0, 0, "out of memory");
	return p;
}

enum vr_status vr_casewalk_name(struct vr_casewalk *x, yaml_node_t *n, const char *what, char **out)
{
	if (n->type != YAML_SCALAR_NODE || !*vr_schema_scalar(n))
		return at(x, n, "%s is %s (expected a name like headstock)", what, vr_schema_kind(n));
	if (strlen(vr_schema_scalar(n)) > 64 || !vr_schema_identifier(vr_schema_scalar(n)))
		return at(x, n,
			  "%s '%.40s' is not a valid name (expected up to 64 of A-Z a-z 0-9 _ -, "
			  "not starting with a digit or -)",
			  what, vr_schema_scalar(n));
	if (!strcmp(vr_schema_scalar(n), "ground"))
		return at(x, n, "%s 'ground' is reserved for the floor (expected another name)", what);
	return text(x, n, what, out);
}

enum vr_status vr_casewalk_dof_ref(struct vr_casewalk *x, yaml_node_t *n, const char *what, bool ground_ok, size_t *out)
{
	struct vr_case *c = x->c;
	if (n->type != YAML_SCALAR_NODE || !*vr_schema_scalar(n))
		return at(x, n, "%s is %s (expected a mass name)", what, vr_schema_kind(n));
	if (ground_ok && !strcmp(vr_schema_scalar(n), "ground")) {
		*out = VR_GROUND;
		return VR_OK;
	}
	size_t i = vr_case_find_dof(c, vr_schema_scalar(n));
	for (size_t j = i + 1; i != SIZE_MAX && j < c->n && strcmp(c->names[i], vr_schema_scalar(n)); j++)
		if (c->labels[j] && !strcmp(c->labels[j], vr_schema_scalar(n))) /* a label, and not only i's */
			return at(x, n,
				  "%s '%.40s' is the label of both %s and %s (expected a mass name, or a label "
				  "one mass alone has)",
				  what, vr_schema_scalar(n), c->names[i], c->names[j]);
	if (i != SIZE_MAX) {
		*out = i;
		return VR_OK;
	}
	const char *near = vr_schema_nearest(vr_schema_scalar(n), (const char *const *)c->names, c->n);
	if (near)
		return at(x, n, "%s '%.40s' is not a mass (did you mean '%s'?)", what, vr_schema_scalar(n), near);
	return at(x, n, "%s '%.40s' is not a mass (expected one of the names under masses%s)", what,
		  vr_schema_scalar(n), ground_ok ? " or ground" : "");
}
