/* caseexcite — the case file's damping: and excitation: blocks.
 *
 * Part of the case stage (casewalk.h): fills the case's modal damping
 * ratios and its forcing (speed, fixed forces and unbalances as phasors,
 * floor motion), checking types and ranges; what the forcing does to the
 * model is model's and response's job.
 */
#include "caseexcite.h"
#include "casebody.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* ---- the key tables (their types describe the case for caseschema.h) -- */

static const struct vr_type t_alpha = {.kind = VR_TYPE_NUMBER, .unit = "1/s", .min = true},
			    t_beta = {.kind = VR_TYPE_NUMBER, .unit = "s", .min = true},
			    t_mode = VR_T_COUNT(1, VR_MAX_DOF),
			    t_ratio = {.kind = VR_TYPE_NUMBER, .lo = 0, .hi = 1000, .min = true, .max = true},
			    t_two_modes = VR_T_LIST(&t_mode, 2, 2), t_two_ratios = VR_T_LIST(&t_ratio, 2, 2),
			    t_ratios = VR_T_LIST(&t_ratio, 1, VR_MAX_DOF);
static const struct vr_field rayleigh_keys[] = {
	{"alpha", false, &t_alpha, "0", "The mass-proportional coefficient: C = alpha M + beta K (1/s)."},
	{"beta", false, &t_beta, "0", "The stiffness-proportional coefficient (s)."},
	{"modes", false, &t_two_modes, NULL, "Two elastic modes to fit alpha and beta to, instead of giving them."},
	{"ratios", false, &t_two_ratios, NULL, "The damping ratios those two modes get."},
};
static const char *const coefficients[] = {"alpha", "beta", "modes", "ratios"}, *const alpha_fit[] = {"alpha", "modes"},
			 *const alpha_ratios[] = {"alpha", "ratios"}, *const beta_fit[] = {"beta", "modes"},
			 *const beta_ratios[] = {"beta", "ratios"};
static const struct vr_keyset rayleigh_sets[] = {
	VR_KEYSET(VR_AT_LEAST_ONE, coefficients), VR_KEYSET(VR_AT_MOST_ONE, alpha_fit),
	VR_KEYSET(VR_AT_MOST_ONE, alpha_ratios),  VR_KEYSET(VR_AT_MOST_ONE, beta_fit),
	VR_KEYSET(VR_AT_MOST_ONE, beta_ratios),
};
static const struct vr_type t_rayleigh = VR_T_MAP_SETS(rayleigh_keys, rayleigh_sets);
static const struct vr_type *const ratio_forms[] = {&t_ratio, &t_ratios};
static const struct vr_type t_ratio_any = VR_T_ANY(ratio_forms);
static const struct vr_field damping_keys[] = {
	{"ratio", false, &t_ratio_any, "0",
	 "The ratio of critical damping of every mode (0.05 for 5 %), or one per mode."},
	{"rayleigh", false, &t_rayleigh, NULL, "Rayleigh damping, instead of ratios."},
};
static const char *const ratio_or_rayleigh[] = {"ratio", "rayleigh"};
static const struct vr_keyset damping_sets[] = {VR_KEYSET(VR_AT_MOST_ONE, ratio_or_rayleigh)};
const struct vr_type vr_caseexcite_damping_type = VR_T_MAP_SETS(damping_keys, damping_sets);

static const struct vr_type t_force = VR_T_QTY_GE0("N"), t_phase = VR_T_QTY("rad"), t_unbalance = VR_T_QTY_GE0("kg m"),
			    t_order =
				    {.kind = VR_TYPE_NUMBER, .lo = 0, .hi = 64, .min = true, .open = true, .max = true},
			    t_offset = VR_T_QTY("m");
static const struct vr_field force_keys[] = {
	{"at", true, &vr_schema_t_ref, NULL, "The mass (name or label) or rigid body the force acts on."},
	{"amplitude", false, &t_force, NULL, "A fixed amplitude (N; N m on a rotation); this or unbalance."},
	{"phase", false, &t_phase, "0", "Its phase (rad, or an angle with its unit)."},
	{"unbalance", false, &t_unbalance, NULL,
	 "A rotating unbalance m e (kg m), whose force m e w^2 follows the speed."},
	{"order", false, &t_order, "1", "The multiple of the running speed it turns at."},
	{"offset", false, &t_offset, NULL, "On a rigid body: the point's distance from its centre (m)."},
};
static const char *const amplitude_or_unbalance[] = {"amplitude", "unbalance"};
static const struct vr_keyset force_sets[] = {VR_KEYSET(VR_EXACTLY_ONE, amplitude_or_unbalance)};
static const struct vr_type t_disp = VR_T_QTY_GE0("m"), t_vel = VR_T_QTY_GE0("m/s"), t_acc = VR_T_QTY_GE0("m/s2"),
			    t_springs = VR_T_LIST(&vr_schema_t_ref, 1, 0);
/* The motion keys of every form of base entry, in the order base_motion
 * reads them. */
// clang-format off
#define MOTION_KEYS \
	{"displacement", false, &t_disp, NULL, "The floor's displacement amplitude (m); one of the three."}, \
	{"amplitude", false, &t_disp, NULL, "The old name of displacement."}, \
	{"velocity", false, &t_vel, NULL, "The floor's velocity amplitude (m/s)."}, \
	{"acceleration", false, &t_acc, NULL, "The floor's acceleration amplitude (m/s2)."}, \
	{"phase", false, &t_phase, "0", "Its phase (rad)."}
// clang-format on
static const struct vr_field base_topo_keys[] = {
	{"springs", true, &t_springs, NULL, "The grounded springs whose floor end this entry moves."},
	MOTION_KEYS,
};
static const struct vr_field base_matrix_keys[] = {
	{"support", true, &vr_schema_t_ref, NULL, "The matrices.ground entry this entry moves."},
	MOTION_KEYS,
};
static const struct vr_field base_keys[] = {MOTION_KEYS};
static const char *const motions[] = {"displacement", "amplitude", "velocity", "acceleration"};
static const struct vr_keyset motion_sets[] = {VR_KEYSET(VR_EXACTLY_ONE, motions)};
static const struct vr_type t_base_topo = VR_T_MAP_SETS(base_topo_keys, motion_sets),
			    t_base_matrix = VR_T_MAP_SETS(base_matrix_keys, motion_sets),
			    t_base_one = VR_T_MAP_SETS(base_keys, motion_sets);
static const struct vr_type *const entry_forms[] = {&t_base_topo, &t_base_matrix};
static const struct vr_type t_entry = VR_T_ANY(entry_forms), t_entries = VR_T_LIST(&t_entry, 1, 0);
static const struct vr_type *const base_forms[] = {&t_base_one, &t_entries};
static const struct vr_type t_base = VR_T_ANY(base_forms), t_force_entry = VR_T_MAP_SETS(force_keys, force_sets),
			    t_forces = VR_T_LIST(&t_force_entry, 1, 0);

static const struct vr_type t_rpm = VR_T_QTY_GT0("rpm"), t_omega = VR_T_QTY_GT0("rad/s"), t_hz = VR_T_QTY_GT0("Hz"),
			    t_speed = VR_T_QTY_GT0(NULL);
static const struct vr_field excitation_keys[] = {
	{"speed_rpm", false, &t_rpm, NULL, "The running speed (rpm); exactly one of the four speed keys."},
	{"omega", false, &t_omega, NULL, "The running speed (rad/s)."},
	{"frequency_hz", false, &t_hz, NULL, "The running speed (Hz)."},
	{"speed", false, &t_speed, NULL, "The running speed with its unit: '1750 rpm', '29.2 Hz', '183 rad/s'."},
	{"forces", false, &t_forces, NULL, "Forces on masses; forces, base or both."},
	{"base", false, &t_base, NULL, "Floor motion: one for the whole floor, or a list of entries, one per support."},
};
static const char *const speeds[] = {"speed_rpm", "omega", "frequency_hz", "speed"}, *const forcings[] = {"forces",
													  "base"};
static const struct vr_keyset excitation_sets[] = {VR_KEYSET(VR_EXACTLY_ONE, speeds),
						   VR_KEYSET(VR_AT_LEAST_ONE, forcings)};
const struct vr_type vr_caseexcite_type = VR_T_MAP_SETS(excitation_keys, excitation_sets);

/* A modal damping ratio: >= 0 and at most 1000 (critical is 1; beyond,
 * the modal equations' products overflow long before it means anything). */
static enum vr_status damping_ratio(struct vr_casewalk *x, yaml_node_t *n, double *z)
{
	enum vr_status s = vr_schema_number_range(&x->y, n, "damping ratio", z, false);
	if (!s && *z > 1000)
		return at(x, n, "damping ratio %s is above 1000 (expected a ratio of critical damping, 0.05 for 5 %%)",
			  vr_schema_scalar(n));
	return s;
}

/* damping.rayleigh: {alpha, beta} (either may be left out: 0), or
 * {modes: [i, j], ratios: [zi, zj]} to fit them to. */
static enum vr_status parse_rayleigh(struct vr_casewalk *x, yaml_node_t *m)
{
	struct vr_case *c = x->c;
	struct vr_rayleigh *ry = &c->rayleigh;
	yaml_node_t *v[4];
	enum vr_status s;
	if ((s = fields(x, m, "damping.rayleigh", rayleigh_keys, 4, v)))
		return s;
	ry->on = true;
	ry->loc = loc_of(m);
	ry->fit = v[2] || v[3];
	if (ry->fit && (v[0] || v[1]))
		return at(x, v[0] ? v[0] : v[1],
			  "rayleigh gives %s and a fit to modes (expected alpha and beta, or modes and ratios)",
			  v[0] ? "alpha" : "beta");
	if (!ry->fit) {
		if (!v[0] && !v[1])
			return at(x, m, "rayleigh gives no coefficient (expected alpha (1/s), beta (s), or both)");
		if ((v[0] && (s = vr_schema_number_range(&x->y, v[0], "rayleigh alpha (1/s)", &ry->alpha, false))) ||
		    (v[1] && (s = vr_schema_number_range(&x->y, v[1], "rayleigh beta (s)", &ry->beta, false))))
			return s;
		return VR_OK;
	}
	if (!v[2] || !v[3])
		return at(x, m, "rayleigh fit needs %s (expected modes: [i, j] and ratios: [zi, zj])",
			  v[2] ? "ratios" : "modes");
	for (int k = 2; k < 4; k++)
		if ((s = list(x, v[k], rayleigh_keys[k].key)) ||
		    (seq_len(v[k]) != 2 && (s = at(x, v[k], "rayleigh %s lists %zu (expected exactly two)",
						   rayleigh_keys[k].key, seq_len(v[k])))))
			return s;
	for (size_t i = 0; i < 2; i++)
		if ((s = vr_schema_count(&x->y, seq_at(x, v[2], i), "rayleigh mode", 1, c->n, &ry->mode[i])) ||
		    (s = vr_schema_number_range(&x->y, seq_at(x, v[3], i), "rayleigh ratio", &ry->ratio[i], false)))
			return s;
	if (ry->mode[0] == ry->mode[1])
		return at(x, seq_at(x, v[2], 1), "rayleigh fit names mode %zu twice (expected two different modes)",
			  ry->mode[0]);
	if (ry->mode[0] > ry->mode[1]) { /* ascending, each with its ratio */
		size_t tm = ry->mode[0];
		double tr = ry->ratio[0];
		ry->mode[0] = ry->mode[1], ry->ratio[0] = ry->ratio[1];
		ry->mode[1] = tm, ry->ratio[1] = tr;
	}
	ry->mode[0]--;
	ry->mode[1]--;
	return VR_OK;
}

enum vr_status vr_caseexcite_damping(struct vr_casewalk *x, yaml_node_t *map)
{
	struct vr_case *c = x->c;
	yaml_node_t *v[2];
	enum vr_status s;
	if ((s = fields(x, map, "damping", damping_keys, 2, v)))
		return s;
	if (v[0] && v[1])
		return at(x, v[1], "damping gives both ratio and rayleigh (expected one of them)");
	if (v[1])
		return parse_rayleigh(x, v[1]);
	if (!v[0])
		return VR_OK;
	c->loc_zeta = loc_of(v[0]);
	if (v[0]->type == YAML_SEQUENCE_NODE) {
		if (seq_len(v[0]) != c->n)
			return at(x, v[0],
				  "damping ratio lists %zu values (expected one number, or %zu: one "
				  "per mode)",
				  seq_len(v[0]), c->n);
		for (size_t i = 0; i < c->n; i++)
			if ((s = damping_ratio(x, seq_at(x, v[0], i), &c->zeta[i])))
				return s;
		return VR_OK;
	}
	double z;
	if ((s = damping_ratio(x, v[0], &z)))
		return s;
	for (size_t i = 0; i < c->n; i++)
		c->zeta[i] = z;
	return VR_OK;
}

/* The case's list of orders besides 1 holds order (it is added when new);
 * false when the list is full. */
static bool order_slot(struct vr_case *c, double order)
{
	for (size_t k = 0; k < c->norders; k++)
		if (c->orders[k].order == order)
			return true;
	if (c->norders == VR_MAX_ORDERS)
		return false;
	c->orders[c->norders++].order = order;
	return true;
}

/* One force: a fixed amplitude (N), or a rotating unbalance m e (kg m)
 * whose force m e w^2 follows the speed; several on one mass add as
 * phasors. */
static enum vr_status parse_force(struct vr_casewalk *x, yaml_node_t *m)
{
	struct vr_case *c = x->c;
	yaml_node_t *f[6];
	size_t j, rot;
	double amp, ph = 0, order = 1, arm;
	enum vr_status s;
	if ((s = fields(x, m, "a force", force_keys, 6, f)) ||
	    (s = vr_casebody_force_point(x, f[0], f[5], &j, &rot, &arm)))
		return s;
	if (!f[1] == !f[3])
		return at(x, m, "%s (expected exactly one of amplitude (N) or unbalance (m e, kg m))",
			  f[1] ? "a force with both amplitude and unbalance"
			       : "a force without amplitude or unbalance");
	if (f[3] && vr_case_kind(c, j) == VR_ROTATION)
		return at(x, f[3],
			  "an unbalance at %s, a rotation (expected a translation: an unbalance m e pushes with the "
			  "force m e w^2; a torque is an amplitude in N m)",
			  c->names[j]);
	if ((s = vr_schema_quantity_range(&x->y, f[1] ? f[1] : f[3],
					  f[1] ? (vr_case_kind(c, j) ? "torque amplitude" : "force amplitude")
					       : "unbalance",
					  f[1] ? vr_case_dim(c, j, VR_DIM_FORCE) : VR_DIM_UNBALANCE, &amp, false)) ||
	    (s = f[2] ? vr_schema_quantity(&x->y, f[2], "force phase", VR_DIM_ANGLE, &ph) : VR_OK) ||
	    (s = f[4] ? vr_schema_number_range(&x->y, f[4], "force order", &order, true) : VR_OK))
		return s;
	if (order > 64)
		return at(x, f[4], "force order %s is above 64 (expected a multiple of the running speed up to 64)",
			  vr_schema_scalar(f[4]));
	if (order != 1 && !order_slot(c, order))
		return at(x, f[4], "a %zuth forcing order (expected at most %d orders besides the running speed)",
			  (size_t)VR_MAX_ORDERS + 1, VR_MAX_ORDERS);
	c->forces[c->nforces++] = (struct vr_force){j, f[3] != NULL, amp, ph, order, loc_of(m), rot, arm};
	return VR_OK;
}

/* ---- base motion -------------------------------------------------- */

/* The motion of one base entry: exactly one of displacement (or its old
 * name amplitude), velocity, acceleration, and a phase; *power says which,
 * and must match the entries before (first: SIZE_MAX). */
static enum vr_status base_motion(struct vr_casewalk *x, yaml_node_t *entry, yaml_node_t *const *q, yaml_node_t *phase,
				  size_t *power, double *yr, double *yi)
{
	static const char *const names[4] = {"displacement", "amplitude", "velocity", "acceleration"};
	static const char *const units[3] = {"m", "m/s", "m/s²"};
	int given = -1;
	for (int i = 0; i < 4; i++) {
		if (q[i] && given >= 0)
			return at(x, q[i],
				  "base gives both %s and %s (expected exactly one of displacement, velocity or "
				  "acceleration)",
				  names[given], names[i]);
		given = q[i] ? i : given;
	}
	if (given < 0)
		return at(x, entry,
			  "base gives no motion (expected one of displacement (m), velocity (m/s) or acceleration "
			  "(m/s²))");
	size_t p = given < 2 ? 0 : (size_t)given - 1;
	if (*power != SIZE_MAX && *power != p)
		return at(x, q[given],
			  "base gives %s where an entry before gives %s (expected one quantity for every support)",
			  names[p ? p + 1 : 0], names[*power ? *power + 1 : 0]);
	*power = p;
	char what[64];
	snprintf(what, sizeof what, "base %s (%s)", names[p ? p + 1 : 0], units[p]);
	double amp, ph = 0;
	enum vr_status s;
	static const enum vr_dim dim[3] = {VR_DIM_LENGTH, VR_DIM_VELOCITY, VR_DIM_ACCEL};
	if ((s = vr_schema_quantity_range(&x->y, q[given], what, dim[p], &amp, false)) ||
	    (phase && (s = vr_schema_quantity(&x->y, phase, "base phase", VR_DIM_ANGLE, &ph))))
		return s;
	*yr = amp * cos(ph);
	*yi = amp * sin(ph);
	return VR_OK;
}

/* The spring a base entry names; it must reach the ground and belong to no
 * other entry. */
static enum vr_status base_spring(struct vr_casewalk *x, yaml_node_t *n, size_t support)
{
	struct vr_case *c = x->c;
	const char *names[VR_MAX_DOF];
	size_t nn = 0;
	if (n->type != YAML_SCALAR_NODE || !*vr_schema_scalar(n))
		return at(x, n, "a base spring is %s (expected a spring name)", vr_schema_kind(n));
	for (size_t i = 0; i < c->nsprings; i++) {
		struct vr_spring *sp = &c->springs[i];
		if (!sp->name)
			continue;
		if (nn < VR_MAX_DOF)
			names[nn++] = sp->name;
		if (strcmp(sp->name, vr_schema_scalar(n)))
			continue;
		if (sp->a != VR_GROUND && sp->b != VR_GROUND)
			return at(x, n,
				  "spring '%s' does not reach the ground (expected a spring between a mass and ground)",
				  sp->name);
		if (sp->support != SIZE_MAX)
			return at(
				x, n,
				"spring '%s' is already in base entry %zu (expected each grounded spring in one entry)",
				sp->name, sp->support + 1);
		sp->support = support;
		return VR_OK;
	}
	const char *near = vr_schema_nearest(vr_schema_scalar(n), names, nn);
	if (near)
		return at(x, n, "base spring '%.40s' is not a spring (did you mean '%s'?)", vr_schema_scalar(n), near);
	return at(x, n, "base spring '%.40s' is not a spring (expected the name of a grounded spring)",
		  vr_schema_scalar(n));
}

/* One entry of a base list: topology {springs: [...], motion}, matrix form
 * {support: NAME, motion}. */
static enum vr_status base_entry(struct vr_casewalk *x, yaml_node_t *e, size_t i, size_t *power)
{
	struct vr_case *c = x->c;
	bool topo = c->form == VR_FORM_TOPOLOGY;
	yaml_node_t *v[6];
	enum vr_status s;
	if ((s = fields(x, e, "a base entry", topo ? base_topo_keys : base_matrix_keys, 6, v)))
		return s;
	size_t k = i;
	if (topo) {
		if ((s = list(x, v[0], "base springs")))
			return s;
		if (!seq_len(v[0]))
			return at(x, v[0], "base springs is an empty list (expected the grounded springs it moves)");
		for (size_t j = 0; j < seq_len(v[0]); j++)
			if ((s = base_spring(x, seq_at(x, v[0], j), i)))
				return s;
		c->supports[i].loc = loc_of(e);
	} else {
		const char *names[VR_MAX_DOF];
		if (v[0]->type != YAML_SCALAR_NODE)
			return at(x, v[0], "support is %s (expected the name of a matrices.ground entry)",
				  vr_schema_kind(v[0]));
		for (k = 0; k < c->nsupports; k++)
			names[k] = c->supports[k].name ? c->supports[k].name : "";
		for (k = 0; k < c->nsupports && strcmp(names[k], vr_schema_scalar(v[0])); k++)
			;
		if (k == c->nsupports) {
			const char *near = vr_schema_nearest(vr_schema_scalar(v[0]), names, c->nsupports);
			return near ? at(x, v[0], "support '%.40s' is not a matrices.ground entry (did you mean '%s'?)",
					 vr_schema_scalar(v[0]), near)
				    : at(x, v[0],
					 "support '%.40s' is not a matrices.ground entry (expected one of its names)",
					 vr_schema_scalar(v[0]));
		}
		if (c->supports[k].moved)
			return at(x, v[0], "support '%s' is moved by two base entries (expected one entry per support)",
				  names[k]);
	}
	c->supports[k].moved = true;
	return base_motion(x, e, v + 1, v[5], power, &c->supports[k].y_re, &c->supports[k].y_im);
}

/* excitation.base: one motion for the whole floor (a mapping), or one per
 * support (a list).  Topology cases make their supports here; matrix cases
 * move those matrices.ground made, and must have said how the floor pushes. */
static enum vr_status parse_base(struct vr_casewalk *x, yaml_node_t *b)
{
	struct vr_case *c = x->c;
	bool topo = c->form == VR_FORM_TOPOLOGY, many = b->type == YAML_SEQUENCE_NODE;
	size_t power = SIZE_MAX;
	enum vr_status s;
	c->base_given = true;
	if (!topo && !c->ground_given)
		return at(
			x, b,
			"base motion on a matrix case needs matrices.ground: K's row sums tie every DOF to the floor, "
			"which is wrong where a DOF rotates or no spring reaches the floor (expected ground: row_sums, "
			"or the force per metre of floor motion, ground: {stiffness: [...]})");
	if (many && !seq_len(b))
		return at(x, b, "base is an empty list (expected one entry per moving support)");
	if (!topo && many && c->nsupports == 1 && !c->supports[0].name)
		return at(x, b,
			  "base lists supports, but matrices.ground is one floor (expected base: {displacement: ...}, "
			  "or ground: [{name: ..., stiffness: [...]}, ...])");
	if (topo) {
		c->nsupports = many ? seq_len(b) : 1;
		if (!ALLOC(x, c->supports, c->nsupports))
			return x->y.d->status;
	}
	for (size_t i = 0; many && i < seq_len(b); i++)
		if ((s = base_entry(x, seq_at(x, b, i), i, &power)))
			return s;
	if (many) {
		c->base_power = power;
		return VR_OK;
	}
	yaml_node_t *v[5];
	double yr, yi;
	if ((s = fields(x, b, "excitation.base", base_keys, 5, v)) ||
	    (s = base_motion(x, b, v, v[4], &power, &yr, &yi)))
		return s;
	for (size_t k = 0; k < c->nsupports; k++) { /* the whole floor moves as one */
		c->supports[k].moved = true;
		c->supports[k].y_re = yr;
		c->supports[k].y_im = yi;
		c->supports[k].loc = topo ? loc_of(b) : c->supports[k].loc;
	}
	for (size_t i = 0; topo && i < c->nsprings; i++)
		if (c->springs[i].a == VR_GROUND || c->springs[i].b == VR_GROUND)
			c->springs[i].support = 0;
	c->base_power = power;
	return VR_OK;
}

static const double to_omega[] = {[VR_SPEED_RPM] = 2 * M_PI / 60, [VR_SPEED_OMEGA] = 1, [VR_SPEED_HZ] = 2 * M_PI};

/* speed: a speed with its unit ("1750 rpm", "29.2 Hz", "183 rad/s"),
 * kept in the unit it was written in for the report. */
static enum vr_status speed_with_unit(struct vr_casewalk *x, yaml_node_t *n)
{
	struct vr_case *c = x->c;
	const char *t = n->type == YAML_SCALAR_NODE ? vr_schema_scalar(n) : "";
	double v;
	bool bare = false;
	const char *given;
	/* a bare number, or a bare expression ("3000/60"), says no unit either */
	if (n->type == YAML_SCALAR_NODE &&
	    (vr_schema_parse_number(t, &v, &(const char *){NULL}) ||
	     (x->y.units && vr_units_value(x->y.units, t, VR_DIM_FREQUENCY, &v, &given, &bare) == VR_UNITS_OK && bare)))
		return at(x, n,
			  "speed %s has no unit (expected a speed and its unit, such as '1750 rpm', '29.2 Hz' or "
			  "'183 rad/s', or speed_rpm: %s)",
			  t, t);
	enum vr_status s = vr_schema_quantity_range(&x->y, n, "speed", VR_DIM_FREQUENCY, &c->omega, true);
	if (s)
		return s;
	c->speed_kind = strstr(t, "rpm") || strstr(t, "rev")	? VR_SPEED_RPM
			: strstr(t, "Hz") || strstr(t, "hertz") ? VR_SPEED_HZ
								: VR_SPEED_OMEGA;
	c->speed_value = c->omega / to_omega[c->speed_kind];
	return VR_OK;
}

/* Exactly one of speed_rpm, omega, frequency_hz (bare numbers in their
 * units, or with a unit) or speed (with its unit). */
static enum vr_status parse_speed(struct vr_casewalk *x, yaml_node_t *map, yaml_node_t *const *v)
{
	struct vr_case *c = x->c;
	int given = -1;
	for (int i = 0; i < 4; i++) {
		if (!v[i])
			continue;
		if (given >= 0)
			return at(x, v[i],
				  "both %s and %s are given (expected exactly one of speed_rpm, omega, "
				  "frequency_hz, speed)",
				  excitation_keys[given].key, excitation_keys[i].key);
		given = i;
	}
	if (given < 0)
		return at(x, map, "no forcing speed (expected exactly one of speed_rpm, omega, frequency_hz, speed)");
	c->loc_speed = loc_of(v[given]);
	if (given == 3)
		return speed_with_unit(x, v[3]);
	c->speed_kind = (enum vr_speed_kind)given;
	enum vr_status s = vr_schema_quantity_in(&x->y, v[given], excitation_keys[given].key, VR_DIM_FREQUENCY,
						 1 / to_omega[given], &c->speed_value);
	if (s || (s = vr_schema_sign(&x->y, v[given], excitation_keys[given].key, c->speed_value, true)))
		return s;
	c->omega = c->speed_value * to_omega[given];
	if (!isfinite(c->omega))
		return at(x, v[given], "%s overflows (expected a finite speed)", excitation_keys[given].key);
	return VR_OK;
}

enum vr_status vr_caseexcite_parse(struct vr_casewalk *x, yaml_node_t *map)
{
	struct vr_case *c = x->c;
	yaml_node_t *v[6], **vf = v + 1; /* vf[3]: forces, vf[4]: base (v[3]: speed) */
	enum vr_status s;
	if ((s = fields(x, map, "excitation", excitation_keys, 6, v)))
		return s;
	if (!vf[3] && !vf[4])
		return at(x, map, "no forces and no base motion (expected forces: [...] or base: {displacement: ...})");
	if ((vf[4] && (s = parse_base(x, vf[4]))) || (s = parse_speed(x, map, v)))
		return s;
	if (vf[3] && (s = list(x, vf[3], "forces")))
		return s;
	if (vf[3] && seq_len(vf[3]) == 0)
		return at(x, vf[3], "forces is an empty list (expected at least one force)");
	if (vf[3] && !ALLOC(x, c->forces, seq_len(vf[3])))
		return x->y.d->status;
	for (size_t i = 0; vf[3] && i < seq_len(vf[3]) && !s; i++)
		s = parse_force(x, seq_at(x, vf[3], i));
	return s ? s : vr_case_forcing(c, x->y.d);
}
