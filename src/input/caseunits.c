/* caseunits — the case's units: block, the units its report prints in.
 *
 * units: {length: in, force: kip, mass: kip s2/in} names a unit (any
 * udunits2 name of the right dimension) for some base quantities; the
 * others follow from them (a stiffness in force per length, an inertia in
 * mass times length squared, ...) unless named too.  Everything is
 * resolved here, once, into a scale and a symbol per quantity
 * (struct vr_units_shown): the renderers never call udunits2, and
 * results.json stays SI.
 */
#include "caseunits.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The keys (in the order of keys[] below). */
static const struct vr_field unit_keys[] = {
	{"length", false, &vr_schema_t_unit, "m", "The unit of lengths and displacements (in, mm, ...)."},
	{"angle", false, &vr_schema_t_unit, "rad", "The unit of rotations (degree, ...)."},
	{"mass", false, &vr_schema_t_unit, "kg", "The unit of masses (lb, kip s2/in, ...)."},
	{"force", false, &vr_schema_t_unit, "N", "The unit of forces (lbf, kip, ...)."},
	{"stiffness", false, &vr_schema_t_unit, "force/length", "The unit of stiffnesses."},
	{"damping", false, &vr_schema_t_unit, "force s/length", "The unit of damping coefficients."},
	{"velocity", false, &vr_schema_t_unit, "length/s", "The unit of velocities."},
	{"acceleration", false, &vr_schema_t_unit, "length/s2", "The unit of accelerations."},
	{"torque", false, &vr_schema_t_unit, "force length", "The unit of torques."},
	{"inertia", false, &vr_schema_t_unit, "mass length2", "The unit of moments of inertia."},
	{"rotational_stiffness", false, &vr_schema_t_unit, "force length/angle", "The unit of torsional stiffnesses."},
	{"rotational_damping", false, &vr_schema_t_unit, "force length s/angle", "The unit of torsional damping."},
	{"angular_velocity", false, &vr_schema_t_unit, "angle/s", "The unit of angular velocities."},
	{"angular_acceleration", false, &vr_schema_t_unit, "angle/s2", "The unit of angular accelerations."},
	{"unbalance", false, &vr_schema_t_unit, "mass length", "The unit of unbalances m e."},
};
const struct vr_type vr_caseunits_type = VR_T_MAP(unit_keys);

/* Each key's quantity, and how an unnamed one is made of the others: a
 * udunits2 expression with {L}, {F}, {M}, {A} for the length, force, mass
 * and angle units (blank: SI). */
static const struct {
	enum vr_dim dim;
	const char *of;
} keys[] = {
	{VR_DIM_LENGTH, ""},
	{VR_DIM_ANGLE, ""},
	{VR_DIM_MASS, ""},
	{VR_DIM_FORCE, ""},
	{VR_DIM_STIFFNESS, "{F}/{L}"},
	{VR_DIM_DAMPING, "{F} s/{L}"},
	{VR_DIM_VELOCITY, "{L}/s"},
	{VR_DIM_ACCEL, "{L}/s2"},
	{VR_DIM_TORQUE, "{F} {L}"},
	{VR_DIM_INERTIA, "{M} {L}2"},
	{VR_DIM_RSTIFFNESS, "{F} {L}/{A}"},
	{VR_DIM_RDAMPING, "{F} {L} s/{A}"},
	{VR_DIM_AVELOCITY, "{A}/s"},
	{VR_DIM_AACCEL, "{A}/s2"},
	{VR_DIM_UNBALANCE, "{M} {L}"},
};
_Static_assert(VR_COUNT_OF(keys) == VR_COUNT_OF(unit_keys), "one quantity per units: key");
#define NKEYS (sizeof keys / sizeof keys[0])

/* of with each {X} replaced by the base unit named (or its SI symbol). */
/* The composed unit's name into out; false when it does not fit whole
 * (the unit then stays SI rather than be printed cut). */
static bool compose(const char *of, const char *const base[4], char *out, size_t size)
{
	static const char tags[4] = {'L', 'F', 'M', 'A'};
	size_t o = 0;
	for (const char *p = of; *p; p++) {
		if (p[0] == '{' && p[1] && p[2] == '}') {
			for (int t = 0; t < 4; t++)
				if (p[1] == tags[t]) {
					int w = snprintf(out + o, size - o, "(%s)", base[t]);
					if (w < 0 || (size_t)w >= size - o)
						return false;
					o += (size_t)w;
				}
			p += 2;
			continue;
		}
		if (o + 1 >= size)
			return false;
		out[o++] = *p;
	}
	out[o] = 0;
	return true;
}

/* One key's unit into u->dim[dim]: given (node), or composed of the bases
 * when one of them is given. */
static enum vr_status one_unit(struct vr_casewalk *x, yaml_node_t *node, size_t k, const char *const base[4],
			       bool any_base, struct vr_units_shown *u)
{
	char text[VR_UNIT_NAME];
	const char *given = NULL;
	if (node) {
		if (node->type != YAML_SCALAR_NODE || !*vr_schema_scalar(node))
			return at(x, node, "units.%s is %s (expected a unit name such as 'in')", unit_keys[k].key,
				  vr_schema_kind(node));
		if (strlen(vr_schema_scalar(node)) >= sizeof text)
			return at(x, node, "units.%s is a name of %zu bytes (expected a unit name of at most %zu)",
				  unit_keys[k].key, strlen(vr_schema_scalar(node)), sizeof text - 1);
		snprintf(text, sizeof text, "%s", vr_schema_scalar(node));
	} else if (any_base && keys[k].of[0]) {
		if (!compose(keys[k].of, base, text, sizeof text))
			return VR_OK; /* a composed name too long to print whole stays SI */
	} else {
		return VR_OK; /* SI, as vr_units_shown_si left it */
	}
	struct vr_show show;
	enum vr_units_why w = vr_units_display(x->y.units, text, keys[k].dim, &show, &given);
	if (w == VR_UNITS_NODB)
		return vr_fail(x->y.d, VR_E_NOINPUT, x->y.file, 0, 0,
			       "the udunits2 unit database could not be read (expected libudunits2-data installed)");
	if (w && node)
		return at(x, node, "units.%s '%.40s' is %s (expected a unit of %s such as %s)", unit_keys[k].key, text,
			  w == VR_UNITS_DIMENSION && given ? given : "not a unit udunits2 knows",
			  vr_units_name(keys[k].dim), vr_units_si(keys[k].dim));
	if (w)
		return VR_OK;					    /* a composed unit udunits2 cannot read stays SI */
	if (!node && !compose(keys[k].of, base, text, sizeof text)) /* printed plainly: "kip/in", "lbf·s/in" */
		return VR_OK;
	u->dim[keys[k].dim] = show;
	snprintf(u->dim[keys[k].dim].symbol, sizeof u->dim[keys[k].dim].symbol, "%s", node ? text : "");
	if (!node) { /* the composition without its parentheses */
		size_t o = 0;
		for (const char *p = text; *p && o + 1 < sizeof show.symbol; p++)
			if (*p != '(' && *p != ')')
				u->dim[keys[k].dim].symbol[o++] = *p;
		u->dim[keys[k].dim].symbol[o] = 0;
	}
	u->custom = true;
	return VR_OK;
}

enum vr_status vr_caseunits_parse(struct vr_casewalk *x, yaml_node_t *map)
{
	yaml_node_t *v[NKEYS];
	enum vr_status s;
	if ((s = fields(x, map, "units", unit_keys, NKEYS, v)))
		return s;
	struct vr_units_shown *u = calloc(1, sizeof *u);
	if (!u)
		return vr_fail(x->y.d, VR_E_NOMEM, x->y.file, 0, 0, "out of memory");
	vr_units_shown_si(u);
	x->c->shown = u;
	const char *base[4] = {"m", "N", "kg", "rad"};
	bool any = false;
	for (size_t k = 0; k < 4; k++)
		if (v[k] && v[k]->type == YAML_SCALAR_NODE) {
			base[k == 0 ? 0 : k == 1 ? 3 : k == 2 ? 2 : 1] = vr_schema_scalar(v[k]);
			any = true;
		}
	for (size_t k = 0; k < NKEYS; k++)
		if ((s = one_unit(x, v[k], k, base, any, u)))
			return s;
	return VR_OK;
}
