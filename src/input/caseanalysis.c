/* caseanalysis — the case file's analysis:, reference: and report: blocks.
 *
 * Part of the case stage (casewalk.h): what to compute (time window, sweeps,
 * transient, measures, modes), the published values to check against, and
 * the deliverable's front matter.  Settings the case leaves out keep the
 * defaults case.c set before the walk.
 */
#include "caseanalysis.h"
#include "caseset.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the key tables (their types describe the case for caseschema.h) -- */

static const struct vr_type t_x0 = VR_T_QTY("m"), t_v0 = VR_T_QTY("m/s"), t_x0s = VR_T_DICT(&t_x0),
			    t_v0s = VR_T_DICT(&t_v0);
static const struct vr_field initial_keys[] = {
	{"displacement", false, &t_x0s, "0", "Each mass's initial displacement, {MASS: m, ...}."},
	{"velocity", false, &t_v0s, "0", "Each mass's initial velocity, {MASS: m/s, ...}."},
};
static const char *const states[] = {"displacement", "velocity"};
static const struct vr_keyset initial_sets[] = {VR_KEYSET(VR_AT_LEAST_ONE, states)};
static const struct vr_type t_duration = VR_T_QTY_GT0("s"), t_samples = VR_T_COUNT(2, VR_MAX_SAMPLES),
			    t_initial = VR_T_MAP_SETS(initial_keys, initial_sets);
static const struct vr_field transient_keys[] = {
	{"duration", false, &t_duration, "a start-up long enough to settle", "How long the history runs (s)."},
	{"samples", false, &t_samples, "4000", "How many instants it is sampled at."},
	{"initial", false, &t_initial, "at rest", "The state it starts from."},
};
/* the last three name the same powers as the first three, as transfer
 * functions are named: receptance X/F, mobility V/F, accelerance A/F */
static const char *const frf_scales[] = {"log", "linear"}, *const frf_quantities[] = {
								   "displacement",	"velocity",   "acceleration",
								   "transmitted_force", "receptance", "mobility",
								   "accelerance"};
static const struct vr_type t_frf_dofs = VR_T_LIST(&vr_schema_t_ref, 1, VR_FRF_PAIRS);
static const struct vr_type t_hz = VR_T_QTY_GT0("Hz"), t_points = VR_T_COUNT(2, 100000),
			    t_frf_scale = VR_T_CHOICE(frf_scales), t_frf_quantity = VR_T_CHOICE(frf_quantities);
static const struct vr_field frf_keys[] = {
	{"from", false, &t_hz, "below the lowest mode", "The sweep's lowest frequency (Hz)."},
	{"to", false, &t_hz, "above the highest mode", "Its highest frequency (Hz)."},
	{"points", false, &t_points, "1000", "How many frequencies it evaluates."},
	{"scale", false, &t_frf_scale, "log", "How they are spaced."},
	{"quantity", false, &t_frf_quantity, "displacement",
	 "What it plots; transmitted_force is the force into the floor (topology cases)."},
	{"inputs", false, &t_frf_dofs, "none: the response to the case's loads",
	 "DOFs driven by a unit force one at a time: the frequency response functions H_kj."},
	{"outputs", false, &t_frf_dofs, "the inputs", "DOFs each H_kj is read at."},
};
static const struct vr_type t_start = VR_T_QTY_GE0("s"), t_end = VR_T_QTY_GT0("s");
static const struct vr_field time_keys[] = {
	{"start", false, &t_start, "0", "The steady-state time window's start (s)."},
	{"end", false, &t_end, "ten forcing periods after start", "Its end (s)."},
	{"samples", false, &t_samples, "2000", "How many instants it is sampled at."},
};
static const struct vr_type
	t_rpm0 = VR_T_QTY_GE0("rpm"),
	t_rpm = VR_T_QTY_GT0("rpm"),
	t_margin = {.kind = VR_TYPE_NUMBER, .lo = 0, .hi = 1, .min = true, .open = true, .max = true, .open_max = true};
static const struct vr_field sweep_keys[] = {
	{"from_rpm", false, &t_rpm0, "0", "The run-up's lowest speed (rpm)."},
	{"to_rpm", false, &t_rpm, "above the highest mode", "Its highest speed (rpm)."},
	{"points", false, &t_points, "1000", "How many speeds it evaluates."},
	{"margin", false, &t_margin, "0.2",
	 "The band around each critical speed kept clear, a fraction (0.2: +-20 %)."},
};
static const struct vr_field measures_keys[] = {
	{"target", false, &vr_schema_t_ref, "the largest responder", "The mass the design measures aim to quieten."},
};
static const char *const csvs[] = {"drawn", "all"};
static const struct vr_type t_time = VR_T_MAP(time_keys), t_exploded = VR_T_LIST(&vr_schema_t_ref, 2, 2),
			    t_frf = VR_T_MAP(frf_keys), t_sweep = VR_T_MAP(sweep_keys),
			    t_transient = VR_T_MAP(transient_keys), t_measures = VR_T_MAP(measures_keys),
			    t_modes = VR_T_COUNT(1, VR_MAX_DOF), t_csv = VR_T_CHOICE(csvs);
enum { A_TIME, A_EXPLODED, A_FRF, A_SWEEP, A_TRANSIENT, A_MEASURES, A_MODES, A_CSV, A_COST, A_N };
static const struct vr_field analysis_keys[A_N] = {
	[A_TIME] = {"time", false, &t_time, NULL, "The steady-state response's time window."},
	[A_EXPLODED] = {"exploded", false, &t_exploded, NULL, "Two masses whose relative motion a figure shows."},
	[A_FRF] = {"frequency_response", false, &t_frf, "off",
		   "A frequency sweep of the forced response ({} for defaults)."},
	[A_SWEEP] = {"speed_sweep", false, &t_sweep, "off",
		     "A run-up over speed with critical speeds ({} for defaults)."},
	[A_TRANSIENT] = {"transient", false, &t_transient, "off", "A time history from rest or a given state."},
	[A_MEASURES] = {"measures", false, &t_measures, "off", "Design measures: what-ifs that lower the response."},
	[A_MODES] = {"modes", false, &t_modes, "all", "How many of the lowest modes the report shows."},
	[A_CSV] = {"csv", false, &t_csv, "drawn", "Which DOFs the CSVs hold: drawn (and named) ones, or all."},
	[A_COST] = {"allow_cost", false, &vr_schema_t_bool, "false",
		    "Run a case whose estimated operations exceed the ceiling (1e13) instead of refusing it."},
};
const struct vr_type vr_caseanalysis_type = VR_T_MAP(analysis_keys);

static const struct vr_type t_quantity = {.kind = VR_TYPE_CHOICE, .words = vr_quantity_names, .n = VR_Q_COUNT},
			    t_index = VR_T_COUNT(1, VR_MAX_DOF), t_value = {.kind = VR_TYPE_NUMBER},
			    t_tolerance = VR_T_NUM_GT0;
static const struct vr_field value_keys[] = {
	{"quantity", true, &t_quantity, NULL, "What the value is."},
	{"mode", false, &t_index, NULL, "The mode it belongs to, from 1 (for modal quantities)."},
	{"dof", false, &vr_schema_t_ref, NULL, "The mass it is at (for shapes and responses)."},
	{"row", false, &t_index, NULL, "The matrix row, from 1 (for mass, stiffness, damping)."},
	{"col", false, &t_index, NULL, "The matrix column, from 1."},
	{"value", true, &t_value, NULL, "The published value, in SI (rad/s for natural_frequency)."},
	{"tolerance", false, &t_tolerance, "reference.tolerance", "The relative difference allowed."},
	{"note", false, &vr_schema_t_text, NULL, "Where the value comes from (a table, a figure)."},
};
static const struct vr_type t_overlay = {.kind = VR_TYPE_BOOL}, t_refvalue = VR_T_MAP(value_keys),
			    t_refvalues = VR_T_LIST(&t_refvalue, 0, 0);
static const struct vr_field reference_keys[] = {
	{"source", false, &vr_schema_t_text, NULL, "The publication the values come from."},
	{"tolerance", false, &t_tolerance, "1e-3", "The relative difference allowed for every value."},
	{"overlay", false, &t_overlay, "false", "Draw the published response over the computed one."},
	{"values", false, &t_refvalues, NULL, "The values to check."},
};
const struct vr_type vr_caseanalysis_reference_type = VR_T_MAP(reference_keys);

static const struct vr_field front_keys[] = {
	{"project", false, &vr_schema_t_text, NULL, "The project, on the title page."},
	{"client", false, &vr_schema_t_text, NULL, "Who the report is for."},
	{"author", false, &vr_schema_t_text, NULL, "Who wrote it."},
	{"checker", false, &vr_schema_t_text, NULL, "Who checked it."},
	{"revision", false, &vr_schema_t_text, NULL, "Its revision."},
	{"date", false, &vr_schema_t_date, NULL, "Its date, YYYY-MM-DD."},
};
const struct vr_type vr_caseanalysis_front_type = VR_T_MAP(front_keys);

static const char *const study_scales[] = {"linear", "log"};
static const struct vr_type t_study_points = VR_T_COUNT(2, 10000), t_study_scale = VR_T_CHOICE(study_scales);
static const struct vr_field range_keys[] = {
	{"from", true, &t_value, NULL, "The first value."},
	{"to", true, &t_value, NULL, "The last value."},
	{"points", false, &t_study_points, "21", "How many values, both ends included."},
	{"scale", false, &t_study_scale, "linear", "How they are spaced."},
};
static const struct vr_type t_range = VR_T_MAP(range_keys), t_list = VR_T_LIST(&t_value, 1, 10000),
			    t_track = VR_T_LIST(&vr_schema_t_ref, 1, 8);
static const struct vr_type *const values_forms[] = {&t_list, &t_range};
static const struct vr_type t_values = VR_T_ANY(values_forms);
static const struct vr_field study_keys[] = {
	{"parameter", true, &vr_schema_t_text, NULL,
	 "What varies: masses.NAME.mass, springs.NAME.stiffness or .damping, damping.ratio, excitation.speed_rpm, ..."},
	{"values", true, &t_values, NULL, "The values it takes: a list, or {from, to, points, scale}."},
	{"track", false, &t_track, NULL, "Up to 8 masses whose amplitude the study follows."},
};
const struct vr_type vr_caseanalysis_study_type = VR_T_MAP(study_keys);

/* One part of the initial state: {MASS: value, ...} into a new n-array. */
static enum vr_status initial_part(struct vr_casewalk *x, yaml_node_t *m, const char *what, enum vr_dim dim,
				   double **out)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	if (m->type != YAML_MAPPING_NODE || m->data.mapping.pairs.top == m->data.mapping.pairs.start)
		return at(x, m, "initial %s is %s (expected a mapping of mass names to values, e.g. {%s: 0.01})", what,
			  m->type == YAML_MAPPING_NODE ? "empty" : vr_schema_kind(m), c->names[0]);
	if (!ALLOC(x, *out, c->n))
		return x->y.d->status;
	bool *seen = calloc(c->n, sizeof *seen);
	if (!seen)
		return vr_fail(x->y.d, VR_E_NOMEM, x->y.file, 0, 0, "out of memory");
	char label[64];
	snprintf(label, sizeof label, "initial %s", what);
	s = VR_OK;
	for (yaml_node_pair_t *p = m->data.mapping.pairs.start; !s && p < m->data.mapping.pairs.top; p++) {
		yaml_node_t *k = vr_schema_node(&x->y, p->key), *v = vr_schema_node(&x->y, p->value);
		size_t j;
		if ((s = vr_casewalk_dof_ref(x, k, label, false, &j)))
			break;
		if (seen[j])
			s = at(x, k, "initial %s gives %s twice (expected one value per mass)", what, c->names[j]);
		else
			s = vr_schema_quantity(&x->y, v, label, vr_case_dim(c, j, dim), &(*out)[j]);
		seen[j] = true;
	}
	free(seen);
	return s;
}

/* A frequency key in its own unit (Hz, rpm): a bare number as written, or
 * with a unit ("30 rad/s"); > 0 (positive) or >= 0. */
static enum vr_status frequency_in(struct vr_casewalk *x, yaml_node_t *n, const char *what, double per_si,
				   bool positive, double *out)
{
	enum vr_status s = vr_schema_quantity_in(&x->y, n, what, VR_DIM_FREQUENCY, per_si, out);
	return s ? s : vr_schema_sign(&x->y, n, what, *out, positive);
}

/* analysis.transient.initial: the state the history starts from. */
static enum vr_status parse_initial(struct vr_casewalk *x, yaml_node_t *m)
{
	struct vr_case *c = x->c;
	yaml_node_t *v[2];
	enum vr_status s;
	if ((s = fields(x, m, "analysis.transient.initial", initial_keys, 2, v)))
		return s;
	c->loc_initial = loc_of(m);
	if (!v[0] && !v[1])
		return at(x, m,
			  "initial gives no state (expected displacement: {...} (m), velocity: {...} (m/s), or both)");
	if ((v[0] && (s = initial_part(x, v[0], "displacement", VR_DIM_LENGTH, &c->x0))) ||
	    (v[1] && (s = initial_part(x, v[1], "velocity", VR_DIM_VELOCITY, &c->v0))))
		return s;
	return VR_OK;
}

/* analysis.transient: its length, samples and initial state. */
static enum vr_status parse_transient(struct vr_casewalk *x, yaml_node_t *m)
{
	struct vr_case *c = x->c;
	yaml_node_t *t[3];
	enum vr_status s;
	c->transient_on = true;
	if ((s = fields(x, m, "analysis.transient", transient_keys, 3, t)))
		return s;
	c->loc_transient_samples = loc_of(t[1] ? t[1] : m);
	if ((t[0] &&
	     (s = vr_schema_quantity_range(&x->y, t[0], "duration", VR_DIM_TIME, &c->transient_duration, true))) ||
	    (t[1] && (s = vr_schema_count(&x->y, t[1], "samples", 2, VR_MAX_SAMPLES, &c->transient_samples))) ||
	    (t[2] && (s = parse_initial(x, t[2]))))
		return s;
	if (!c->excited && !t[2])
		return at(x, m,
			  "analysis.transient needs an excitation or an initial state, and the case has neither "
			  "(expected initial: {displacement: {MASS: m}, velocity: {MASS: m/s}})");
	return VR_OK;
}

/* A list of distinct DOFs, at most VR_FRF_PAIRS. */
static enum vr_status frf_dofs(struct vr_casewalk *x, yaml_node_t *v, const char *what, size_t *dofs, size_t *n)
{
	enum vr_status s;
	if ((s = list(x, v, what)))
		return s;
	*n = seq_len(v);
	for (size_t i = 0; i < *n; i++) {
		if ((s = vr_casewalk_dof_ref(x, seq_at(x, v, i), what, false, &dofs[i])))
			return s;
		for (size_t k = 0; k < i; k++)
			if (dofs[k] == dofs[i])
				return at(x, seq_at(x, v, i), "%s lists %s twice (expected each DOF once)", what,
					  x->c->names[dofs[i]]);
	}
	return VR_OK;
}

/* analysis.frequency_response: its range, points, scale and quantity. */
static enum vr_status parse_frf(struct vr_casewalk *x, yaml_node_t *m)
{
	struct vr_case *c = x->c;
	yaml_node_t *t[7];
	size_t pick;
	enum vr_status s;
	c->frf_on = true;
	if ((s = fields(x, m, "analysis.frequency_response", frf_keys, 7, t)))
		return s;
	c->loc_frf_points = loc_of(t[2] ? t[2] : m);
	if ((t[0] && (s = frequency_in(x, t[0], "from (Hz)", 1 / (2 * M_PI), true, &c->frf_from))) ||
	    (t[1] && (s = frequency_in(x, t[1], "to (Hz)", 1 / (2 * M_PI), true, &c->frf_to))) ||
	    (t[2] && (s = vr_schema_count(&x->y, t[2], "points", 2, 100000, &c->frf_points))))
		return s;
	if (t[0] && t[1] && !(c->frf_to > c->frf_from))
		return at(x, t[1], "to %s is not above from %s (expected to > from)", vr_schema_scalar(t[1]),
			  vr_schema_scalar(t[0]));
	if (t[3] && (s = vr_schema_choice(&x->y, t[3], "scale", frf_scales, 2, &pick)))
		return s;
	c->frf_log = t[3] ? pick == 0 : c->frf_log;
	if (t[4] && (s = vr_schema_choice(&x->y, t[4], "quantity", frf_quantities, 7, &c->frf_power)))
		return s;
	c->frf_power = c->frf_power > VR_FRF_TRANSMITTED ? c->frf_power - 4 : c->frf_power;
	if ((t[5] && (s = frf_dofs(x, t[5], "inputs", c->frf_in, &c->nfrf_in))) ||
	    (t[6] && (s = frf_dofs(x, t[6], "outputs", c->frf_out, &c->nfrf_out))))
		return s;
	if (t[6] && !t[5])
		return at(x, t[6], "outputs without inputs (expected inputs: the DOFs a unit force drives)");
	if (t[5] && c->frf_power == VR_FRF_TRANSMITTED)
		return at(x, t[5],
			  "inputs with quantity transmitted_force (expected receptance, mobility or accelerance)");
	if (t[5] && !t[6]) { /* the driving-point functions */
		memcpy(c->frf_out, c->frf_in, sizeof c->frf_out);
		c->nfrf_out = c->nfrf_in;
	}
	if (c->frf_power == VR_FRF_TRANSMITTED && c->form != VR_FORM_TOPOLOGY)
		return at(x, t[4],
			  "quantity transmitted_force needs springs to the ground (expected a topology case: "
			  "the force into the floor is its grounded springs' and dampers')");
	return VR_OK;
}

/* analysis.speed_sweep: the run-up's range, points and margin band. */
static enum vr_status parse_sweep(struct vr_casewalk *x, yaml_node_t *node)
{
	struct vr_case *c = x->c;
	yaml_node_t *t[4];
	enum vr_status s;
	c->sweep_on = true;
	if ((s = fields(x, node, "analysis.speed_sweep", sweep_keys, 4, t)))
		return s;
	c->loc_sweep_points = loc_of(t[2] ? t[2] : node);
	if ((t[0] && (s = frequency_in(x, t[0], "from_rpm", 60 / (2 * M_PI), false, &c->sweep_from))) ||
	    (t[1] && (s = frequency_in(x, t[1], "to_rpm", 60 / (2 * M_PI), true, &c->sweep_to))) ||
	    (t[2] && (s = vr_schema_count(&x->y, t[2], "points", 2, 100000, &c->sweep_points))) ||
	    (t[3] && (s = vr_schema_number_range(&x->y, t[3], "margin", &c->sweep_margin, true))))
		return s;
	if (t[1] && !(c->sweep_to > c->sweep_from))
		return at(x, t[1], "to_rpm %s is not above from_rpm (expected to_rpm > from_rpm)",
			  vr_schema_scalar(t[1]));
	if (t[0] && c->sweep_from == 0) /* a free body has no static answer: the run-up starts above 0 */
		vr_warn(x->y.d, x->y.file, t[0]->start_mark.line + 1, t[0]->start_mark.column + 1,
			"from_rpm 0: the run-up starts at 1 %% of to_rpm (a speed of 0 has no steady state)");
	if (c->sweep_margin >= 1)
		return at(x, t[3], "margin %s is a fraction (expected e.g. 0.2 for ±20 %%)", vr_schema_scalar(t[3]));
	return VR_OK;
}

/* analysis.time: the steady state's time window and samples. */
static enum vr_status parse_time(struct vr_casewalk *x, yaml_node_t *node)
{
	struct vr_case *c = x->c;
	yaml_node_t *t[3];
	enum vr_status s;
	if ((s = fields(x, node, "analysis.time", time_keys, 3, t)))
		return s;
	c->loc_samples = loc_of(t[2] ? t[2] : node);
	if (t[0] && (s = vr_schema_quantity_range(&x->y, t[0], "time start", VR_DIM_TIME, &c->t_start, false)))
		return s;
	if (t[1]) {
		if ((s = vr_schema_quantity_range(&x->y, t[1], "time end", VR_DIM_TIME, &c->t_end, true)))
			return s;
		c->t_end_given = true;
		if (!(c->t_end > c->t_start))
			return at(x, t[1], "time end %s is not after start %g (expected end > start)",
				  vr_schema_scalar(t[1]), c->t_start);
	} else {
		c->t_end = c->t_start + 20 * M_PI / c->omega;
	}
	if (t[2] && (s = vr_schema_count(&x->y, t[2], "samples", 2, VR_MAX_SAMPLES, &c->samples)))
		return s;
	return VR_OK;
}

/* analysis.exploded: the two masses the exploded view compares. */
static enum vr_status parse_exploded(struct vr_casewalk *x, yaml_node_t *node)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	if ((s = list(x, node, "exploded")))
		return s;
	if (seq_len(node) != 2)
		return at(x, node, "exploded lists %zu mass%s (expected exactly two)", seq_len(node),
			  seq_len(node) == 1 ? "" : "es");
	for (size_t i = 0; i < 2; i++)
		if ((s = vr_casewalk_dof_ref(x, seq_at(x, node, i), "exploded mass", false, &c->exploded[i])))
			return s;
	if (c->exploded[0] == c->exploded[1])
		return at(x, seq_at(x, node, 1), "exploded lists the same mass twice (expected two different masses)");
	c->exploded_given = true;
	return VR_OK;
}

/* One of reference.values: its quantity, the keys that quantity needs
 * (and no other), the printed value and its tolerance. */
static enum vr_status parse_refvalue(struct vr_casewalk *x, yaml_node_t *m, double tolerance, struct vr_refvalue *rv)
{
	const struct vr_case *c = x->c;
	yaml_node_t *f[8];
	enum vr_status s;
	rv->loc = loc_of(m);
	rv->tolerance = tolerance;
	if ((s = fields(x, m, "a reference value", value_keys, 8, f)))
		return s;
	if (f[0]->type != YAML_SCALAR_NODE)
		return at(x, f[0], "quantity is %s (expected a quantity name)", vr_schema_kind(f[0]));
	size_t q = 0;
	while (q < VR_Q_COUNT && strcmp(vr_quantity_names[q], vr_schema_scalar(f[0])))
		q++;
	if (q == VR_Q_COUNT) {
		const char *near = vr_schema_nearest(vr_schema_scalar(f[0]), vr_quantity_names, VR_Q_COUNT);
		if (near)
			return at(x, f[0], "unknown quantity '%.40s' (did you mean '%s'?)", vr_schema_scalar(f[0]),
				  near);
		return at(x, f[0],
			  "unknown quantity '%.40s' (expected natural_frequency, frequency_hz, mode_shape, "
			  "modal_force, modal_amplitude, modal_phase, amplitude, phase, mass, stiffness or "
			  "damping)",
			  vr_schema_scalar(f[0]));
	}
	rv->quantity = (enum vr_quantity)q;
	if (!c->excited && q >= VR_Q_MODAL_FORCE && q <= VR_Q_PHASE)
		return at(x, f[0],
			  "%s is a response quantity, and the case has no excitation (expected an "
			  "excitation: block, or a modal quantity)",
			  vr_quantity_names[q]);
	bool need_mode, need_dof, need_rc;
	vr_quantity_keys(rv->quantity, &need_mode, &need_dof, &need_rc);
	static const char *const keyname[] = {"mode", "dof", "row", "col"};
	bool need[4] = {need_mode, need_dof, need_rc, need_rc};
	for (int k = 0; k < 4; k++) {
		if (need[k] && !f[k + 1])
			return at(x, m, "%s needs '%s' (expected %s: ...)", vr_quantity_names[q], keyname[k],
				  keyname[k]);
		if (!need[k] && f[k + 1])
			return at(x, f[k + 1], "'%s' does not apply to %s (expected %s)", keyname[k],
				  vr_quantity_names[q],
				  need_rc		  ? "row and col"
				  : need_dof && need_mode ? "mode and dof"
				  : need_mode		  ? "mode"
							  : "dof");
	}
	if (need_mode && (s = vr_schema_count(&x->y, f[1], "mode", 1, c->n, &rv->mode)))
		return s;
	if (need_mode)
		rv->mode--;
	if (need_dof && (s = vr_casewalk_dof_ref(x, f[2], "reference dof", false, &rv->dof)))
		return s;
	if (need_rc && ((s = vr_schema_count(&x->y, f[3], "row", 1, c->n, &rv->row)) ||
			(s = vr_schema_count(&x->y, f[4], "col", 1, c->n, &rv->col))))
		return s;
	if (need_rc) {
		rv->row--;
		rv->col--;
	}
	if ((s = vr_schema_number(&x->y, f[5], "reference value", &rv->value)))
		return s;
	if (f[6] && (s = vr_schema_number_range(&x->y, f[6], "tolerance", &rv->tolerance, true)))
		return s;
	if (f[7] && (s = text(x, f[7], "note", &rv->note)))
		return s;
	return VR_OK;
}

enum vr_status vr_caseanalysis_parse(struct vr_casewalk *x, yaml_node_t *map)
{
	size_t pick;
	struct vr_case *c = x->c;
	yaml_node_t *v[A_N], *t[5];
	enum vr_status s;
	if ((s = fields(x, map, "analysis", analysis_keys, A_N, v)))
		return s;
	for (size_t i = 0; i < 6 && !c->excited; i++) /* all but modes (and a free vibration) respond to a forcing */
		if (v[i] && i != 4)
			return at(x, v[i],
				  "analysis.%s needs an excitation, and the case has none (expected an excitation: "
				  "block, or no %s)",
				  analysis_keys[i].key, analysis_keys[i].key);
	if (v[A_COST]) {
		const char *b = v[A_COST]->type == YAML_SCALAR_NODE ? vr_schema_scalar(v[A_COST]) : "";
		if (strcmp(b, "true") && strcmp(b, "false"))
			return at(x, v[A_COST], "allow_cost is %s (expected true or false)",
				  v[A_COST]->type == YAML_SCALAR_NODE ? b : vr_schema_kind(v[A_COST]));
		c->allow_cost = !strcmp(b, "true");
	}
	if (v[7]) { /* the CSVs: every DOF, or (default) what the report draws and the case names */
		if ((s = vr_schema_choice(&x->y, v[7], "csv", csvs, 2, &pick)))
			return s;
		c->csv_all = pick == 1;
	}
	if (v[6]) {
		if ((s = vr_schema_count(&x->y, v[6], "modes", 1, c->n, &c->modes)))
			return s;
		c->loc_modes = loc_of(v[6]);
	}
	/* an analysis given as "key: {}" or "key: true"-like empty value is on with defaults */
	if (v[2] && (s = parse_frf(x, v[2])))
		return s;
	if (v[3] && (s = parse_sweep(x, v[3])))
		return s;
	if (v[4] && (s = parse_transient(x, v[4])))
		return s;
	if (v[5]) {
		c->measures_on = true;
		if ((s = fields(x, v[5], "analysis.measures", measures_keys, 1, t)))
			return s;
		if (t[0]) {
			if ((s = vr_casewalk_dof_ref(x, t[0], "measures target", false, &c->measures_target)))
				return s;
			c->measures_target_given = true;
		}
	}
	if (v[0] && (s = parse_time(x, v[0])))
		return s;
	if (v[1] && (s = parse_exploded(x, v[1])))
		return s;
	return VR_OK;
}

enum vr_status vr_caseanalysis_reference(struct vr_casewalk *x, yaml_node_t *map)
{
	struct vr_case *c = x->c;
	struct vr_reference *r = &c->ref;
	yaml_node_t *v[4];
	enum vr_status s;
	if ((s = fields(x, map, "reference", reference_keys, 4, v)))
		return s;
	r->tolerance = 1e-3;
	if (v[0] && (s = text(x, v[0], "reference source", &r->source)))
		return s;
	if (v[1] && (s = vr_schema_number_range(&x->y, v[1], "reference tolerance", &r->tolerance, true)))
		return s;
	if (v[2]) {
		if (v[2]->type != YAML_SCALAR_NODE ||
		    (strcmp(vr_schema_scalar(v[2]), "true") && strcmp(vr_schema_scalar(v[2]), "false")))
			return at(x, v[2], "overlay is %s (expected true or false)",
				  v[2]->type == YAML_SCALAR_NODE ? vr_schema_scalar(v[2]) : vr_schema_kind(v[2]));
		r->overlay = !strcmp(vr_schema_scalar(v[2]), "true");
	}
	if (!v[3])
		return VR_OK;
	if ((s = list(x, v[3], "reference values")))
		return s;
	r->nvalues = seq_len(v[3]);
	if (!ALLOC(x, r->values, r->nvalues))
		return x->y.d->status;
	for (size_t i = 0; i < r->nvalues; i++) {
		if ((s = parse_refvalue(x, seq_at(x, v[3], i), r->tolerance, &r->values[i])))
			return s;
	}
	return VR_OK;
}

enum vr_status vr_caseanalysis_front(struct vr_casewalk *x, yaml_node_t *map)
{
	struct vr_front *fr = &x->c->front;
	char **dst[] = {&fr->project, &fr->client, &fr->author, &fr->checker, &fr->revision, &fr->date};
	yaml_node_t *v[6];
	enum vr_status s = fields(x, map, "report", front_keys, 6, v);
	for (size_t i = 0; i < 6 && !s; i++)
		s = v[i] ? text(x, v[i], front_keys[i].key, dst[i]) : VR_OK;
	if (s)
		return s;
	if (fr->date && !vr_schema_date(fr->date))
		return at(x, v[5], "report date '%.40s' is not a date (expected YYYY-MM-DD, e.g. 2026-12-15)",
			  fr->date);
	return VR_OK;
}

/* study.values: a list, or {from, to, points (default 21), scale: linear | log}. */
static enum vr_status study_values(struct vr_casewalk *x, yaml_node_t *n, struct vr_study *st)
{
	enum vr_status s;
	st->loc_v = loc_of(n);
	if (n->type == YAML_SEQUENCE_NODE) {
		if (!(st->nvalues = seq_len(n)) || st->nvalues > 10000)
			return at(x, n, "study values lists %zu (expected 1 to 10000 values)", st->nvalues);
		if (!ALLOC(x, st->values, st->nvalues))
			return x->y.d->status;
		for (size_t i = 0; i < st->nvalues; i++)
			if ((s = vr_schema_number(&x->y, seq_at(x, n, i), "study value", &st->values[i])))
				return s;
		return VR_OK;
	}
	yaml_node_t *v[4];
	double a, b;
	size_t pick = 0;
	st->nvalues = 21;
	if ((s = fields(x, n, "study.values", range_keys, 4, v)) ||
	    (s = vr_schema_number(&x->y, v[0], "study from", &a)) ||
	    (s = vr_schema_number(&x->y, v[1], "study to", &b)) ||
	    (v[2] && (s = vr_schema_count(&x->y, v[2], "study points", 2, 10000, &st->nvalues))) ||
	    (v[3] && (s = vr_schema_choice(&x->y, v[3], "scale", study_scales, 2, &pick))))
		return s;
	if (!(b > a))
		return at(x, v[1], "study to %s is not above from %s (expected to > from)", vr_schema_scalar(v[1]),
			  vr_schema_scalar(v[0]));
	if (pick == 1 && !(a > 0))
		return at(x, v[0], "a log scale from %s (expected from > 0)", vr_schema_scalar(v[0]));
	if (!ALLOC(x, st->values, st->nvalues))
		return x->y.d->status;
	for (size_t i = 0; i < st->nvalues; i++) {
		double u = (double)i / (double)(st->nvalues - 1);
		st->values[i] = pick ? a * pow(b / a, u) : a + (b - a) * u;
	}
	return VR_OK;
}

enum vr_status vr_caseanalysis_study(struct vr_casewalk *x, yaml_node_t *map)
{
	struct vr_case *c = x->c;
	struct vr_study *st = &c->study;
	yaml_node_t *v[3];
	struct vr_param p;
	char why[400];
	enum vr_status s;
	if ((s = fields(x, map, "study", study_keys, 3, v)) || (s = text(x, v[0], "study parameter", &st->parameter)))
		return s;
	st->on = true;
	st->loc = loc_of(map);
	if (!vr_caseset_resolve(c, st->parameter, &p, why, sizeof why))
		return at(x, v[0], "study parameter %s", why);
	if ((s = study_values(x, v[1], st)))
		return s;
	double nominal = vr_caseset_get(c, &p);
	for (size_t i = 0; i < st->nvalues; i++) /* each value as --set would take it, then back */
		if (!vr_caseset_apply(c, &p, st->values[i], why, sizeof why) ||
		    !vr_caseset_apply(c, &p, nominal, why, sizeof why))
			return at(x, v[1], "study value %zu: %s", i + 1, why);
	if (!v[2])
		return VR_OK;
	if ((s = list(x, v[2], "study track")))
		return s;
	if (!(st->ntrack = seq_len(v[2])) || st->ntrack > 8)
		return at(x, v[2], "study track lists %zu masses (expected 1 to 8)", st->ntrack);
	for (size_t i = 0; i < st->ntrack; i++)
		if ((s = vr_casewalk_dof_ref(x, seq_at(x, v[2], i), "study track", false, &st->track[i])))
			return s;
	if (!c->excited)
		return at(x, v[2],
			  "study track follows amplitudes, and the case has no excitation (expected an "
			  "excitation: block, or no track)");
	return VR_OK;
}
