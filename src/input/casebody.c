/* casebody — rigid bodies in the topology form: bodies: [...] and the
 * points on them that springs and forces attach to.
 *
 * A body is two DOFs, its centre's translation (the body's name) and its
 * rotation (NAME_pitch, a rotation), appended after the masses.  A spring
 * end or a force {body: NAME, offset: a} / {at: NAME, offset: a} acts at
 * the point a metres along the body, which moves x + a theta for small
 * angles: the model stamps the lever, nothing here does any physics.
 */
#include "casebody.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct vr_type t_mass = VR_T_QTY_GT0("kg"), t_inertia = VR_T_QTY_GT0("kg m2"), t_offset = VR_T_QTY("m");
static const struct vr_field body_keys[] = {
	{"name", true, &vr_schema_t_name, NULL, "The body's name: its centre's bounce; NAME_pitch is its rotation."},
	{"label", false, &vr_schema_t_text, "the name", "The text the report shows for it."},
	{"mass", true, &t_mass, NULL, "Its mass (kg)."},
	{"inertia", false, &t_inertia, NULL,
	 "Its moment of inertia about its centre (kg m2); a body that does not rotate is a mass."},
};
/* inertia is required, but the walk says why in its own words (a body that
 * does not rotate is a mass) rather than as a missing key: the schema
 * requires it by a rule */
static const char *const inertia[] = {"inertia"};
static const struct vr_keyset body_sets[] = {VR_KEYSET(VR_AT_LEAST_ONE, inertia)};
static const struct vr_type t_body = VR_T_MAP_SETS(body_keys, body_sets);
const struct vr_type vr_casebody_type = VR_T_LIST(&t_body, 1, VR_MAX_DOF / 2);

static const struct vr_field point_keys[] = {
	{"body", true, &vr_schema_t_ref, NULL, "The rigid body the end is on."},
	{"offset", true, &t_offset, NULL, "The point's distance along the body from its centre (m), signed."},
};
static const struct vr_type t_point = VR_T_MAP(point_keys);
static const struct vr_type *const end_forms[] = {&vr_schema_t_ref, &t_point};
const struct vr_type vr_casebody_end_type = VR_T_ANY(end_forms);

/* The body named n (its index), or SIZE_MAX. */
static size_t find_body(const struct vr_case *c, const char *name)
{
	for (size_t i = 0; i < c->nbodies; i++)
		if (!strcmp(c->names[c->bodies[i].dof], name))
			return i;
	return SIZE_MAX;
}

static enum vr_status one_body(struct vr_casewalk *x, yaml_node_t *m, size_t i, size_t dof)
{
	struct vr_case *c = x->c;
	yaml_node_t *v[4];
	enum vr_status s;
	char *label = NULL;
	if ((s = fields(x, m, "a body", body_keys, 4, v)))
		return s;
	if (!v[3])
		return at(x, m,
			  "a body without inertia (expected inertia: its moment of inertia about its centre, "
			  "kg m2, > 0; a body that does not rotate is a mass)");
	c->bodies[i] = (struct vr_body){dof, loc_of(m)};
	c->dof_loc[dof] = c->dof_loc[dof + 1] = loc_of(m);
	c->kind[dof] = VR_TRANSLATION;
	c->kind[dof + 1] = VR_ROTATION;
	if ((s = vr_casewalk_name(x, v[0], "body name", &c->names[dof])) ||
	    (v[1] && (s = text(x, v[1], "label", &label))) ||
	    (s = vr_schema_quantity_range(&x->y, v[2], "mass", VR_DIM_MASS, &c->mass[dof], true)) ||
	    (s = vr_schema_quantity_range(&x->y, v[3], "inertia", VR_DIM_INERTIA, &c->mass[dof + 1], true)))
		goto done;
	const char *shown = label ? label : c->names[dof];
	size_t nl = strlen(c->names[dof]) + 7, ll = strlen(shown) + 9;
	if (!ALLOC(x, c->names[dof + 1], nl) || !ALLOC(x, c->labels[dof + 1], ll) ||
	    !(c->labels[dof] = vr_schema_strdup(&x->y, shown))) {
		s = x->y.d->status;
		goto done;
	}
	snprintf(c->names[dof + 1], nl, "%s_pitch", c->names[dof]);
	snprintf(c->labels[dof + 1], ll, "%s (pitch)", shown);
done:
	free(label);
	return s;
}

enum vr_status vr_casebody_parse(struct vr_casewalk *x, yaml_node_t *seq, size_t first)
{
	struct vr_case *c = x->c;
	enum vr_status s = VR_OK;
	c->nbodies = seq_len(seq);
	if (!ALLOC(x, c->bodies, c->nbodies ? c->nbodies : 1))
		return x->y.d->status;
	for (size_t i = 0; i < c->nbodies && !s; i++)
		s = one_body(x, seq_at(x, seq, i), i, first + 2 * i);
	return s;
}

/* The offset a point sits at along body b, in m. */
static enum vr_status offset_on(struct vr_casewalk *x, yaml_node_t *n, size_t b, size_t *rot, double *arm)
{
	enum vr_status s = vr_schema_quantity(&x->y, n, "offset", VR_DIM_LENGTH, arm);
	if (s)
		return s;
	*rot = x->c->bodies[b].dof + 1;
	return VR_OK;
}

/* A name that must be a body's, for an offset along it. */
static enum vr_status body_ref(struct vr_casewalk *x, yaml_node_t *n, const char *what, size_t *b)
{
	const struct vr_case *c = x->c;
	const char *name = n->type == YAML_SCALAR_NODE ? vr_schema_scalar(n) : "";
	if ((*b = find_body(c, name)) != SIZE_MAX)
		return VR_OK;
	if (vr_case_find_dof(c, name) != SIZE_MAX)
		return at(x, n,
			  "%s '%.40s' is a mass, not a rigid body (expected a body of bodies: an offset is a lever "
			  "arm along a body)",
			  what, name);
	return at(x, n, "%s '%.40s' is not a body (expected one of the names under bodies)", what, name);
}

enum vr_status vr_casebody_end(struct vr_casewalk *x, yaml_node_t *n, size_t *dof, size_t *rot, double *arm)
{
	*rot = VR_GROUND;
	*arm = 0;
	if (n->type != YAML_MAPPING_NODE)
		return vr_casewalk_dof_ref(x, n, "spring end", true, dof);
	yaml_node_t *v[2];
	size_t b;
	enum vr_status s;
	if ((s = fields(x, n, "a spring end", point_keys, 2, v)) || (s = body_ref(x, v[0], "spring end", &b)) ||
	    (s = offset_on(x, v[1], b, rot, arm)))
		return s;
	*dof = x->c->bodies[b].dof;
	return VR_OK;
}

enum vr_status vr_casebody_force_point(struct vr_casewalk *x, yaml_node_t *at_node, yaml_node_t *offset, size_t *dof,
				       size_t *rot, double *arm)
{
	size_t b;
	enum vr_status s;
	*rot = VR_GROUND;
	*arm = 0;
	if (!offset)
		return vr_casewalk_dof_ref(x, at_node, "force location", false, dof);
	if ((s = body_ref(x, at_node, "force location", &b)) || (s = offset_on(x, offset, b, rot, arm)))
		return s;
	*dof = x->c->bodies[b].dof;
	return VR_OK;
}
