/* caseload — YAML case file to struct vr_case.
 *
 * libyaml builds the node tree (its marks give every node's line and column);
 * this file walks the tree against a fixed schema.  Each mapping is checked
 * against a const table of its keys, so unknown keys (with a "did you mean"),
 * duplicates and missing required keys are found in one place.  Values are
 * converted with strict parsers; nothing here interprets the physics beyond
 * ranges that are wrong for every model (negative mass, NaN, ...).
 * This file reads the document and the model (masses and springs, or
 * matrices); caseexcite.c and caseanalysis.c read the other blocks, with the
 * walk's shared checks in casewalk.h.
 */
#include "caseload.h"
#include "caseanalysis.h"
#include "casebody.h"
#include "caseexcite.h"
#include "caseunits.h"
#include "casewalk.h"
#include "mtx.h"
#include "prescan.h"
#include "schema.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>

static enum vr_status check_unique_names(struct vr_casewalk *x, yaml_node_t *const *nodes)
{
	struct vr_case *c = x->c;
	/* n <= VR_MAX_DOF, and the quadratic scan only runs on names, which is
	 * cheap next to the O(n^3) solve that follows. */
	for (size_t i = 1; i < c->n; i++)
		for (size_t j = 0; j < i; j++)
			if (!strcmp(c->names[i], c->names[j]))
				return at(x, nodes[i],
					  "duplicate mass name '%s' (first defined at %zu:%zu; "
					  "expected unique names)",
					  c->names[i], c->dof_loc[j].line, c->dof_loc[j].col);
	return VR_OK;
}

/* masses[].kind and matrices.kinds, in enum vr_kind order */
static const char *const kinds[] = {"translation", "rotation"};

/* ---- the key tables (their types describe the case for caseschema.h) -- */

static const struct vr_type t_kind = VR_T_CHOICE(kinds), t_mass = VR_T_QTY_GT0("kg"), t_stiffness = VR_T_QTY_GE0("N/m"),
			    t_damping = VR_T_QTY_GE0("N s/m");
static const struct vr_field mass_keys[] = {
	{"name", true, &vr_schema_t_name, NULL, "The DOF's name, which springs, forces and the report refer to."},
	{"label", false, &vr_schema_t_text, "the name", "The text the report shows for it."},
	{"mass", true, &t_mass, NULL, "Its mass (kg), or for a rotation its moment of inertia (kg m2)."},
	{"kind", false, &t_kind, "translation", "What the coordinate is: a translation (m) or a rotation (rad)."},
};
static const struct vr_type t_mass_entry = VR_T_MAP(mass_keys), t_masses = VR_T_LIST(&t_mass_entry, 1, VR_MAX_DOF),
			    t_between = VR_T_LIST(&vr_casebody_end_type, 2, 2);
static const struct vr_field spring_keys[] = {
	{"name", false, &vr_schema_t_name, NULL, "The spring's name, for base entries and study parameters."},
	{"between", true, &t_between, NULL,
	 "Its two ends: mass names or labels, ground, or {body: NAME, offset: LENGTH} on a rigid body."},
	{"stiffness", true, &t_stiffness, NULL, "Its stiffness (N/m; N m/rad between rotations)."},
	{"damping", false, &t_damping, "0", "A dashpot beside it (N s/m; N m s/rad between rotations)."},
};
static const struct vr_type t_spring = VR_T_MAP(spring_keys), t_springs = VR_T_LIST(&t_spring, 0, 0);

static const struct vr_field file_keys[] = {
	{"file", true, &vr_schema_t_text, NULL, "A Matrix Market file, its path relative to the case file."},
};
static const struct vr_type t_file = VR_T_MAP(file_keys);
/* Matrix entries are unbounded (off-diagonal terms are negative); each
 * matrix is n rows of n entries or a file, a mass matrix also a diagonal. */
static const struct vr_type t_m_entry = VR_T_QTY("kg"), t_k_entry = VR_T_QTY("N/m"), t_c_entry = VR_T_QTY("N s/m"),
			    t_m_row = VR_T_LIST(&t_m_entry, 1, VR_MAX_DOF),
			    t_k_row = VR_T_LIST(&t_k_entry, 1, VR_MAX_DOF),
			    t_c_row = VR_T_LIST(&t_c_entry, 1, VR_MAX_DOF),
			    t_m_rows = VR_T_LIST(&t_m_row, 1, VR_MAX_DOF),
			    t_k_rows = VR_T_LIST(&t_k_row, 1, VR_MAX_DOF),
			    t_c_rows = VR_T_LIST(&t_c_row, 1, VR_MAX_DOF);
static const struct vr_type *const m_forms[] = {&t_m_rows, &t_m_row, &t_file}, *const k_forms[] = {&t_k_rows, &t_file},
				   *const c_forms[] = {&t_c_rows, &t_file};
static const struct vr_type t_m_matrix = VR_T_ANY(m_forms), t_k_matrix = VR_T_ANY(k_forms),
			    t_c_matrix = VR_T_ANY(c_forms);

static const struct vr_field label_keys[] = {
	{"name", true, &vr_schema_t_name, NULL, "The DOF's name."},
	{"label", false, &vr_schema_t_text, "the name", "The text the report shows for it."},
};
static const struct vr_type t_label_map = VR_T_MAP(label_keys);
static const struct vr_type *const label_forms[] = {&vr_schema_t_name, &t_label_map};
static const struct vr_type t_label = VR_T_ANY(label_forms), t_labels = VR_T_LIST(&t_label, 1, VR_MAX_DOF);

static const struct vr_type t_scale = VR_T_NUM_GT0;
static const struct vr_field scale_keys[] = {
	{"mass", false, &t_scale, "1", "The factor every entry of the mass matrix is multiplied by."},
	{"stiffness", false, &t_scale, "1", "The factor for the stiffness matrix."},
	{"damping", false, &t_scale, "1", "The factor for the damping matrix."},
};
static const struct vr_type t_scales = VR_T_MAP(scale_keys);

static const struct vr_type t_gk_entry = VR_T_QTY("N/m"), t_gc_entry = VR_T_QTY("N s/m"),
			    t_gk = VR_T_LIST(&t_gk_entry, 1, VR_MAX_DOF), t_gc = VR_T_LIST(&t_gc_entry, 1, VR_MAX_DOF);
static const struct vr_field ground_keys[] = {
	{"name", false, &vr_schema_t_name, NULL, "The support's name, for base entries (only in a list of supports)."},
	{"stiffness", true, &t_gk, NULL, "The force on each DOF per metre of this support's motion (N/m), n entries."},
	{"damping", false, &t_gc, "0", "The force on each DOF per m/s of its motion (N s/m), n entries."},
};
static const char *const row_sums[] = {"row_sums"};
static const struct vr_type t_row_sums = VR_T_CHOICE(row_sums), t_support = VR_T_MAP(ground_keys),
			    t_supports = VR_T_LIST(&t_support, 1, VR_MAX_DOF);
static const struct vr_type *const ground_forms[] = {&t_row_sums, &t_support, &t_supports};
static const struct vr_type t_ground = VR_T_ANY(ground_forms), t_kinds = VR_T_LIST(&t_kind, 1, VR_MAX_DOF);

static const struct vr_field matrices_keys[] = {
	{"labels", false, &t_labels, "x1, x2, ...", "The DOFs' names, or {name, label}, in matrix order."},
	{"mass", true, &t_m_matrix, NULL, "M (kg): n rows of n entries, n diagonal entries, or {file: PATH}."},
	{"stiffness", true, &t_k_matrix, NULL, "K (N/m): n rows of n entries, or {file: PATH}; it sets n."},
	{"damping", false, &t_c_matrix, "none (modal damping only)",
	 "C (N s/m): n rows of n entries, or {file: PATH}."},
	{"scale", false, &t_scales, NULL, "Factors the matrices are multiplied by (a unit change)."},
	{"ground", false, &t_ground, "row_sums",
	 "How floor motion pushes the model: row_sums of K and C, one support's vectors, or a list of named supports."},
	{"kinds", false, &t_kinds, "all translation", "translation or rotation for each DOF, in matrix order."},
};
static const struct vr_type t_matrices = VR_T_MAP(matrices_keys);

enum {
	TITLE,
	DESC,
	SOURCE,
	MASSES,
	SPRINGS,
	MATRICES,
	DAMPING,
	EXCITATION,
	ANALYSIS,
	REFERENCE,
	REPORT,
	STUDY,
	BODIES,
	UNITS,
	NF
};
static const struct vr_field case_keys[NF] = {
	[TITLE] = {"title", true, &vr_schema_t_text, NULL, "The model's name, the report's title."},
	[DESC] = {"description", false, &vr_schema_t_text, NULL, "A paragraph on the model, for the report."},
	[SOURCE] = {"source", false, &vr_schema_t_text, NULL, "Where the model comes from (a paper, a drawing)."},
	[MASSES] = {"masses", false, &t_masses, NULL, "The lumped masses, one DOF each (the topology form)."},
	[SPRINGS] = {"springs", false, &t_springs, NULL, "The springs (and dashpots) between masses and ground."},
	[MATRICES] = {"matrices", false, &t_matrices, NULL, "M, K and C given whole (the matrix form)."},
	[DAMPING] = {"damping", false, &vr_caseexcite_damping_type, "none", "Modal damping: ratios or Rayleigh."},
	[EXCITATION] = {"excitation", false, &vr_caseexcite_type, "none (a modal analysis)",
			"The forcing: its speed, forces and base motion."},
	[ANALYSIS] = {"analysis", false, &vr_caseanalysis_type, NULL, "What to compute besides the modes."},
	[REFERENCE] = {"reference", false, &vr_caseanalysis_reference_type, NULL,
		       "Published values to check the results against."},
	[REPORT] = {"report", false, &vr_caseanalysis_front_type, NULL, "The report's front matter."},
	[STUDY] = {"study", false, &vr_caseanalysis_study_type, NULL, "A parameter study: one parameter over values."},
	[BODIES] = {"bodies", false, &vr_casebody_type, NULL, "Rigid bodies, two DOFs each: bounce and pitch."},
	[UNITS] = {"units", false, &vr_caseunits_type, "SI", "The units the report prints in."},
};
static const char *const model_keys[] = {"masses", "bodies", "matrices"}, *const not_masses[] = {"matrices", "masses"},
			 *const not_springs[] = {"matrices", "springs"}, *const not_bodies[] = {"matrices", "bodies"};
static const struct vr_keyset case_sets[] = {
	VR_KEYSET(VR_AT_LEAST_ONE, model_keys),
	VR_KEYSET(VR_AT_MOST_ONE, not_masses),
	VR_KEYSET(VR_AT_MOST_ONE, not_springs),
	VR_KEYSET(VR_AT_MOST_ONE, not_bodies),
};
const struct vr_type vr_caseload_type = VR_T_MAP_SETS(case_keys, case_sets);

static enum vr_status parse_masses(struct vr_casewalk *x, yaml_node_t *seq, yaml_node_t *bodies)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	if ((seq && (s = list(x, seq, "masses"))) || (bodies && (s = list(x, bodies, "bodies"))))
		return s;
	size_t nm = seq ? seq_len(seq) : 0, nb = bodies ? seq_len(bodies) : 0;
	c->n = c->nkinds = nm + 2 * nb; /* a body is two DOFs */
	if (c->n == 0)
		return at(x, seq ? seq : bodies, "%s is an empty list (expected at least one %s)",
			  seq ? "masses" : "bodies", seq ? "mass" : "body");
	if (c->n > VR_MAX_DOF)
		return at(x, seq ? seq : bodies,
			  "%zu masses exceed the limit of %d degrees of freedom (expected a smaller "
			  "model: the dense solve is O(n^3))",
			  c->n, VR_MAX_DOF);
	yaml_node_t **nodes;
	if (!ALLOC(x, c->names, c->n) || !ALLOC(x, c->labels, c->n) || !ALLOC(x, c->dof_loc, c->n) ||
	    !ALLOC(x, c->mass, c->n) || !ALLOC(x, c->kind, c->n) || !ALLOC(x, nodes, c->n))
		return x->y.d->status;
	s = VR_OK;
	for (size_t i = 0; i < nm; i++) {
		yaml_node_t *v[4], *m = seq_at(x, seq, i);
		size_t kind = VR_TRANSLATION;
		nodes[i] = m;
		c->dof_loc[i] = loc_of(m);
		if ((s = fields(x, m, "a mass", mass_keys, 4, v)) ||
		    (s = vr_casewalk_name(x, v[0], "mass name", &c->names[i])) ||
		    (s = v[1] ? text(x, v[1], "label", &c->labels[i]) : VR_OK) ||
		    (s = v[3] ? vr_schema_choice(&x->y, v[3], "kind", kinds, 2, &kind) : VR_OK))
			break;
		c->kind[i] = (enum vr_kind)kind;
		if ((s = vr_schema_quantity_range(&x->y, v[2], kind ? "inertia" : "mass",
						  vr_units_of_kind(VR_DIM_MASS, c->kind[i]), &c->mass[i], true)))
			break;
		nodes[i] = v[0];
		if (!c->labels[i] && !(c->labels[i] = vr_schema_strdup(&x->y, c->names[i]))) {
			s = x->y.d->status;
			break;
		}
	}
	for (size_t i = 0; !s && i < nb; i++)
		nodes[nm + 2 * i] = nodes[nm + 2 * i + 1] = seq_at(x, bodies, i);
	if (!s && bodies)
		s = vr_casebody_parse(x, bodies, nm);
	if (!s)
		s = check_unique_names(x, nodes);
	free(nodes);
	return s;
}

/* A spring joins coordinates of one kind: a translation pulls on a
 * rotation only through a lever, which a rigid body's offset gives. */
static enum vr_status spring_kind(struct vr_casewalk *x, const struct vr_spring *sp, yaml_node_t *between,
				  enum vr_kind *kind)
{
	const struct vr_case *c = x->c;
	*kind = c->kind[sp->a != VR_GROUND ? sp->a : sp->b];
	if (sp->a != VR_GROUND && sp->b != VR_GROUND && c->kind[sp->a] != c->kind[sp->b])
		return at(x, between,
			  "spring between %s, a %s, and %s, a %s (expected two ends of one kind: a translation acts "
			  "on a rotation through a lever arm, an end {body: NAME, offset: ...} of a rigid body)",
			  c->names[sp->a], kinds[c->kind[sp->a]], c->names[sp->b], kinds[c->kind[sp->b]]);
	return VR_OK;
}

static enum vr_status parse_springs(struct vr_casewalk *x, yaml_node_t *seq)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	if ((s = list(x, seq, "springs")))
		return s;
	c->nsprings = seq_len(seq);
	if (!ALLOC(x, c->springs, c->nsprings))
		return x->y.d->status;
	for (size_t i = 0; i < c->nsprings; i++) {
		struct vr_spring *sp = &c->springs[i];
		enum vr_kind kind;
		yaml_node_t *v[4], *m = seq_at(x, seq, i);
		sp->loc = loc_of(m);
		sp->support = SIZE_MAX; /* a fixed floor until a base entry moves it */
		if ((s = fields(x, m, "a spring", spring_keys, 4, v)))
			return s;
		if (v[0] && (s = vr_casewalk_name(x, v[0], "spring name", &sp->name)))
			return s;
		if ((s = list(x, v[1], "between")))
			return s;
		if (seq_len(v[1]) != 2)
			return at(x, v[1],
				  "between lists %zu ends (expected exactly two: two masses, or a "
				  "mass and ground)",
				  seq_len(v[1]));
		if ((s = vr_casebody_end(x, seq_at(x, v[1], 0), &sp->a, &sp->ra, &sp->arm_a)) ||
		    (s = vr_casebody_end(x, seq_at(x, v[1], 1), &sp->b, &sp->rb, &sp->arm_b)))
			return s;
		if (sp->a == sp->b)
			return at(x, v[1],
				  sp->a == VR_GROUND ? "spring connects ground to ground (expected at least one mass)"
						     : "spring connects a mass to itself (expected two different "
						       "masses)");
		if ((s = spring_kind(x, sp, v[1], &kind)) ||
		    (s = vr_schema_quantity_range(&x->y, v[2], "stiffness", vr_units_of_kind(VR_DIM_STIFFNESS, kind),
						  &sp->stiffness, false)))
			return s;
		if (v[3] && (s = vr_schema_quantity_range(&x->y, v[3], "damping",
							  vr_units_of_kind(VR_DIM_DAMPING, kind), &sp->damping, false)))
			return s;
	}
	return VR_OK;
}

/* ---- Matrix Market files -------------------------------------------- */

/* A Matrix Market file (coordinate or array; real or integer; general or
 * symmetric) named relative to the case file, into a row-major n*n array.
 * Errors in the file point at FILE:LINE:COL of the .mtx. */
static enum vr_status mtx_load(struct vr_casewalk *x, yaml_node_t *node, const char *what, double scale, double **out)
{
	struct vr_case *c = x->c;
	yaml_node_t *v[1];
	enum vr_status s;
	if ((s = fields(x, node, what, file_keys, 1, v)))
		return s;
	if (v[0]->type != YAML_SCALAR_NODE || !*vr_schema_scalar(v[0]))
		return at(x, v[0], "%s file is %s (expected a path to a Matrix Market file)", what,
			  vr_schema_kind(v[0]));
	char path[4096];
	const char *slash = strrchr(x->y.file, '/');
	if (vr_schema_scalar(v[0])[0] == '/' || !slash)
		snprintf(path, sizeof path, "%s", vr_schema_scalar(v[0]));
	else
		snprintf(path, sizeof path, "%.*s/%s", (int)(slash - x->y.file), x->y.file, vr_schema_scalar(v[0]));
	char *buf;
	size_t len;
	struct vr_diag fd = {0}; /* the file's own complaint, told at the case's key */
	if ((s = vr_prescan_read_file(path, VR_MTX_MAX_BYTES, "Matrix Market file", &buf, &len, &fd))) {
		s = at(x, v[0], "%s file '%s': %s", what, path, fd.msg);
		vr_diag_free(&fd);
		return s;
	}
	s = vr_mtx_parse(path, buf, len, what, scale, &c->n, out, x->y.d);
	free(buf);
	return s;
}

/* n rows of n numbers (or, when diag_ok, one row of n = a diagonal) into a
 * row-major n*n array.  n = 0 means "this matrix defines n". */
/* Entry (i, j)'s quantity: base (mass, stiffness, damping) between the
 * kinds of DOFs i and j (translations where matrices.kinds is absent or
 * shorter). */
static enum vr_dim entry_dim(const struct vr_casewalk *x, enum vr_dim base, size_t i, size_t j)
{
	const struct vr_case *c = x->c;
	enum vr_kind a = c->kind && i < c->nkinds ? c->kind[i] : VR_TRANSLATION,
		     b = c->kind && j < c->nkinds ? c->kind[j] : VR_TRANSLATION;
	return vr_units_matrix_dim(base, a, b);
}

static enum vr_status matrix(struct vr_casewalk *x, yaml_node_t *m, const char *what, bool diag_ok, double scale,
			     enum vr_dim base, double **out)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	if (m->type == YAML_MAPPING_NODE)
		return mtx_load(x, m, what, scale, out);
	if ((s = list(x, m, what)))
		return s;
	size_t rows = seq_len(m);
	if (rows == 0)
		return at(x, m, "%s is an empty list (expected %s)", what,
			  diag_ok ? "n numbers or n rows of n numbers" : "n rows of n numbers");
	bool diagonal = diag_ok && seq_at(x, m, 0)->type == YAML_SCALAR_NODE;
	if (c->n == 0) {
		if (rows > VR_MAX_DOF)
			return at(x, m,
				  "%s has %zu rows, above the limit of %d degrees of freedom "
				  "(expected a smaller model)",
				  what, rows, VR_MAX_DOF);
		c->n = rows;
	}
	size_t n = c->n;
	if (rows != n)
		return at(x, m, "%s has %zu %s (expected %zu, the size of stiffness)", what, rows,
			  diagonal ? "entries" : "rows", n);
	if (!ALLOC(x, *out, n * n))
		return x->y.d->status;
	for (size_t i = 0; i < n; i++) {
		yaml_node_t *row = seq_at(x, m, i);
		if (diagonal) {
			char w[64];
			snprintf(w, sizeof w, "%s entry %zu", what, i + 1);
			if ((s = vr_schema_quantity_unscaled(&x->y, row, w, entry_dim(x, base, i, i), 1,
							     &(*out)[i * n + i])))
				return s;
			(*out)[i * n + i] *= scale;
			if ((s = vr_schema_physical(&x->y, row, w, entry_dim(x, base, i, i), (*out)[i * n + i])))
				return s;
			continue;
		}
		if (row->type != YAML_SEQUENCE_NODE)
			return at(x, row, "row %zu of %s is %s (expected a list of %zu numbers)", i + 1, what,
				  vr_schema_kind(row), n);
		if (seq_len(row) != n)
			return at(x, row, "row %zu of %s has %zu entr%s (expected %zu)", i + 1, what, seq_len(row),
				  seq_len(row) == 1 ? "y" : "ies", n);
		for (size_t j = 0; j < n; j++) {
			char w[64];
			snprintf(w, sizeof w, "%s[%zu][%zu]", what, i + 1, j + 1);
			if ((s = vr_schema_quantity_unscaled(&x->y, seq_at(x, row, j), w, entry_dim(x, base, i, j), 1,
							     &(*out)[i * n + j])))
				return s;
			(*out)[i * n + j] *= scale;
			if (!isfinite((*out)[i * n + j]))
				return at(x, seq_at(x, row, j),
					  "%s overflows after scaling (expected a finite product)", w);
			if ((s = vr_schema_physical(&x->y, seq_at(x, row, j), w, entry_dim(x, base, i, j),
						    (*out)[i * n + j])))
				return s;
		}
	}
	return VR_OK;
}

/* A matrix-form DOF: a name, or {name, label} for a display text of its
 * own; *n becomes the name's node (for the uniqueness check). */
static enum vr_status matrix_dof(struct vr_casewalk *x, yaml_node_t **n, size_t i)
{
	yaml_node_t *v[2];
	enum vr_status s;
	if ((*n)->type != YAML_MAPPING_NODE)
		return vr_casewalk_name(x, *n, "label", &x->c->names[i]);
	if ((s = fields(x, *n, "a label", label_keys, 2, v)) ||
	    (s = vr_casewalk_name(x, v[0], "label name", &x->c->names[i])) ||
	    (v[1] && (s = text(x, v[1], "label", &x->c->labels[i]))))
		return s;
	*n = v[0];
	return VR_OK;
}

/* n finite numbers (a ground vector) into a new array. */
static enum vr_status ground_vector(struct vr_casewalk *x, yaml_node_t *n, const char *what, enum vr_dim base,
				    double **out)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	if ((s = list(x, n, what)))
		return s;
	if (seq_len(n) != c->n)
		return at(x, n, "%s has %zu entr%s (expected %zu, one per DOF)", what, seq_len(n),
			  seq_len(n) == 1 ? "y" : "ies", c->n);
	if (!ALLOC(x, *out, c->n))
		return x->y.d->status;
	for (size_t i = 0; i < c->n; i++)
		if ((s = vr_schema_quantity(&x->y, seq_at(x, n, i), what,
					    vr_units_matrix_dim(base, vr_case_kind(c, i), VR_TRANSLATION), &(*out)[i])))
			return s;
	return VR_OK;
}

/* One support of matrices.ground: {stiffness: [n], damping: [n]}, named
 * when it is one of several. */
static enum vr_status ground_support(struct vr_casewalk *x, yaml_node_t *n, bool named, struct vr_support *sup)
{
	yaml_node_t *v[3];
	enum vr_status s;
	sup->loc = loc_of(n);
	if ((s = fields(x, n, named ? "a ground entry" : "matrices.ground", ground_keys, 3, v)))
		return s;
	if (named && !v[0])
		return at(x, n, "a ground entry has no name (expected name: ..., for base entries to name)");
	if (!named && v[0])
		return at(x, v[0], "a single ground needs no name (expected stiffness and damping only)");
	if ((v[0] && (s = vr_casewalk_name(x, v[0], "ground name", &sup->name))) ||
	    (s = ground_vector(x, v[1], "ground stiffness", VR_DIM_STIFFNESS, &sup->k)) ||
	    (v[2] && (s = ground_vector(x, v[2], "ground damping", VR_DIM_DAMPING, &sup->c))))
		return s;
	return VR_OK;
}

/* matrices.ground: how floor motion pushes a matrix model: row_sums (K's
 * and C's, right for a chain of translations tied to one floor), one
 * support's force vectors, or a list of named supports. */
static enum vr_status parse_ground(struct vr_casewalk *x, yaml_node_t *g)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	c->ground_given = true;
	c->loc_ground = loc_of(g);
	bool many = g->type == YAML_SEQUENCE_NODE;
	if (g->type == YAML_SCALAR_NODE && strcmp(vr_schema_scalar(g), "row_sums"))
		return at(x, g,
			  "ground '%.40s' is not known (expected row_sums, {stiffness: [...]} or a list of named "
			  "supports)",
			  vr_schema_scalar(g));
	c->nsupports = many ? seq_len(g) : 1;
	if (!c->nsupports || c->nsupports > VR_MAX_DOF)
		return at(x, g, "ground lists %zu supports (expected 1 to %d)", c->nsupports, VR_MAX_DOF);
	if (!ALLOC(x, c->supports, c->nsupports))
		return x->y.d->status;
	if (g->type == YAML_SCALAR_NODE) {
		c->supports[0].loc = c->loc_ground;
		return VR_OK;
	}
	for (size_t i = 0; i < c->nsupports; i++) {
		if ((s = ground_support(x, many ? seq_at(x, g, i) : g, many, &c->supports[i])))
			return s;
		for (size_t j = 0; j < i; j++)
			if (!strcmp(c->supports[i].name, c->supports[j].name))
				return at(x, seq_at(x, g, i), "duplicate ground name '%s' (expected unique names)",
					  c->supports[i].name);
	}
	return VR_OK;
}

/* matrices.kinds: one word per DOF, read before the matrices so that
 * their entries' units can be checked. */
static enum vr_status matrix_kinds(struct vr_casewalk *x, yaml_node_t *list_)
{
	struct vr_case *c = x->c;
	enum vr_status s;
	if ((s = list(x, list_, "kinds")))
		return s;
	c->nkinds = seq_len(list_);
	if (c->nkinds == 0 || c->nkinds > VR_MAX_DOF)
		return at(x, list_, "kinds has %zu entr%s (expected one per DOF: translation or rotation)", c->nkinds,
			  c->nkinds == 1 ? "y" : "ies");
	if (!ALLOC(x, c->kind, c->nkinds))
		return x->y.d->status;
	for (size_t i = 0; i < c->nkinds; i++) {
		size_t k;
		if ((s = vr_schema_choice(&x->y, seq_at(x, list_, i), "kind", kinds, 2, &k)))
			return s;
		c->kind[i] = (enum vr_kind)k;
	}
	return VR_OK;
}

static enum vr_status parse_matrices(struct vr_casewalk *x, yaml_node_t *map)
{
	struct vr_case *c = x->c;
	yaml_node_t *v[7], *sv[3];
	double scale[3] = {1, 1, 1};
	enum vr_status s;
	if ((s = fields(x, map, "matrices", matrices_keys, 7, v)) || (v[6] && (s = matrix_kinds(x, v[6]))))
		return s;
	c->loc_ground = loc_of(map);
	if (v[4]) {
		if ((s = fields(x, v[4], "matrices.scale", scale_keys, 3, sv)))
			return s;
		for (int i = 0; i < 3; i++)
			if (sv[i] && (s = vr_schema_number_range(&x->y, sv[i], "scale factor", &scale[i], true)))
				return s;
	}
	c->loc_M = loc_of(v[1]);
	c->loc_K = loc_of(v[2]);
	if ((s = matrix(x, v[2], "stiffness", false, scale[1], VR_DIM_STIFFNESS, &c->K)) ||
	    (s = matrix(x, v[1], "mass", true, scale[0], VR_DIM_MASS, &c->M)))
		return s;
	if (v[3]) {
		c->loc_C = loc_of(v[3]);
		if ((s = matrix(x, v[3], "damping", false, scale[2], VR_DIM_DAMPING, &c->C)))
			return s;
	}
	size_t n = c->n;
	if (v[6] && c->nkinds != n)
		return at(x, v[6], "kinds has %zu entr%s (expected %zu, the size of stiffness)", c->nkinds,
			  c->nkinds == 1 ? "y" : "ies", n);
	if (!v[6] && !ALLOC(x, c->kind, n))
		return x->y.d->status; /* all translations */
	if (!ALLOC(x, c->names, n) || !ALLOC(x, c->labels, n) || !ALLOC(x, c->dof_loc, n))
		return x->y.d->status;
	yaml_node_t **nodes = NULL;
	if (v[0]) {
		if ((s = list(x, v[0], "labels")))
			return s;
		if (seq_len(v[0]) != n)
			return at(x, v[0], "labels has %zu entr%s (expected %zu, the size of stiffness)", seq_len(v[0]),
				  seq_len(v[0]) == 1 ? "y" : "ies", n);
		if (!ALLOC(x, nodes, n))
			return x->y.d->status;
	}
	for (size_t i = 0; i < n; i++) {
		if (v[0]) {
			nodes[i] = seq_at(x, v[0], i);
			c->dof_loc[i] = loc_of(nodes[i]);
			if ((s = matrix_dof(x, &nodes[i], i)))
				break;
		} else {
			char buf[32];
			snprintf(buf, sizeof buf, "x%zu", i + 1);
			c->dof_loc[i] = c->loc_K;
			if (!(c->names[i] = vr_schema_strdup(&x->y, buf))) {
				s = x->y.d->status;
				break;
			}
		}
		if (!c->labels[i] && !(c->labels[i] = vr_schema_strdup(&x->y, c->names[i]))) {
			s = x->y.d->status;
			break;
		}
	}
	if (!s && nodes)
		s = check_unique_names(x, nodes);
	free(nodes);
	if (!s && v[5])
		s = parse_ground(x, v[5]);
	return s;
}

static enum vr_status parse_root(struct vr_casewalk *x, yaml_node_t *root)
{
	struct vr_case *c = x->c;
	yaml_node_t *v[NF];
	enum vr_status s;
	if (root->type != YAML_MAPPING_NODE)
		return at(x, root, "the case file is %s (expected a mapping with title, masses, ...)",
			  vr_schema_kind(root));
	if ((s = fields(x, root, "the case", case_keys, NF, v)))
		return s;
	if ((s = text(x, v[TITLE], "title", &c->title)) ||
	    (v[DESC] && (s = text(x, v[DESC], "description", &c->description))) ||
	    (v[SOURCE] && (s = text(x, v[SOURCE], "source", &c->source))) ||
	    (v[REPORT] && (s = vr_caseanalysis_front(x, v[REPORT]))) ||
	    (v[UNITS] && (s = vr_caseunits_parse(x, v[UNITS]))))
		return s;
	if (v[MATRICES] && (v[MASSES] || v[SPRINGS] || v[BODIES]))
		return at(x, v[MATRICES],
			  "matrices given together with %s (expected either masses/springs or "
			  "matrices, not both)",
			  v[MASSES]   ? "masses"
			  : v[BODIES] ? "bodies"
				      : "springs");
	if (v[MATRICES]) {
		c->form = VR_FORM_MATRICES;
		s = parse_matrices(x, v[MATRICES]);
	} else if (v[MASSES] || v[BODIES]) {
		c->form = VR_FORM_TOPOLOGY;
		s = parse_masses(x, v[MASSES], v[BODIES]);
		if (!s && v[SPRINGS])
			s = parse_springs(x, v[SPRINGS]);
		if (!s && !v[SPRINGS])
			return at(x, root,
				  "missing key 'springs' (masses need springs to the ground "
				  "or each other)");
	} else if (v[SPRINGS]) {
		return at(x, v[SPRINGS], "springs given without masses (expected a masses list)");
	} else {
		return at(x, root, "no model (expected masses and springs, or matrices)");
	}
	if (s)
		return s;
	size_t n = c->n;
	if (!ALLOC(x, c->zeta, n) || !ALLOC(x, c->force_re, n) || !ALLOC(x, c->force_im, n) ||
	    !ALLOC(x, c->force_amp, n) || !ALLOC(x, c->force_phase, n))
		return x->y.d->status;
	if (v[DAMPING] && (s = vr_caseexcite_damping(x, v[DAMPING])))
		return s;
	c->excited = v[EXCITATION] != NULL; /* without one, the run is a modal analysis */
	if (c->excited && (s = vr_caseexcite_parse(x, v[EXCITATION])))
		return s;
	c->t_start = 0;
	c->t_end = c->excited ? 20 * M_PI / c->omega : 0; /* ten forcing periods */
	c->samples = 2000;
	/* the optional analyses' defaults, also when only a template asks for them */
	c->frf_points = 1000;
	c->frf_log = true;
	c->sweep_points = 1000;
	c->sweep_margin = 0.2;
	c->transient_samples = 4000;
	if (v[ANALYSIS] && (s = vr_caseanalysis_parse(x, v[ANALYSIS])))
		return s;
	if ((v[REFERENCE] && (s = vr_caseanalysis_reference(x, v[REFERENCE]))) ||
	    (v[STUDY] && (s = vr_caseanalysis_study(x, v[STUDY]))))
		return s;
	for (size_t i = 0; c->modes && i < c->ref.nvalues; i++) {
		const struct vr_refvalue *r = &c->ref.values[i];
		if (r->quantity <= VR_Q_MODAL_PHASE && r->mode >= c->modes)
			return vr_fail(x->y.d, VR_E_DATA, x->y.file, r->loc.line, r->loc.col,
				       "reference names mode %zu, but analysis.modes solves only the lowest %zu "
				       "(expected modes: %zu or more)",
				       r->mode + 1, c->modes, r->mode + 1);
	}
	return VR_OK;
}

enum vr_status vr_caseload_bytes(const char *path, const unsigned char *bytes, size_t len, struct vr_case **out,
				 struct vr_diag *d)
{
	yaml_parser_t parser;
	yaml_document_t doc, extra;
	bool have_doc = false, have_extra = false;
	struct vr_case *c = NULL;
	struct vr_units *units = NULL; /* loaded by the first value with a unit */
	enum vr_status s = VR_OK;
	*out = NULL;
	if ((s = vr_prescan(path, bytes, len, d)))
		return s;
	if (!yaml_parser_initialize(&parser))
		return vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
	yaml_parser_set_input_string(&parser, bytes, len);
	if (!(c = calloc(1, sizeof *c)) || !(c->path = strdup(path))) {
		s = vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
		goto fail;
	}
	if (!yaml_parser_load(&parser, &doc))
		goto yaml_error;
	have_doc = true;
	yaml_node_t *root = yaml_document_get_root_node(&doc);
	if (!root) {
		s = vr_fail(d, VR_E_DATA, path, 1, 1,
			    "the case file is empty (expected a mapping with title, masses, ...)");
		goto fail;
	}
	if (!yaml_parser_load(&parser, &extra))
		goto yaml_error;
	have_extra = true;
	if (yaml_document_get_root_node(&extra)) {
		s = vr_fail(d, VR_E_DATA, path, extra.start_mark.line + 1, extra.start_mark.column + 1,
			    "a second YAML document (expected exactly one document per case file)");
		goto fail;
	}
	struct vr_casewalk x = {{&doc, path, d, &units, bytes, len}, c};
	s = parse_root(&x, root);
	vr_units_free(units);
	units = NULL;
	if (s)
		goto fail;
	/* the bytes parsed, for the report's checksum: a pipe cannot be read twice */
	if (!(c->bytes = malloc(len ? len : 1))) {
		s = vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
		goto fail;
	}
	memcpy(c->bytes, bytes, len);
	c->nbytes = len;
	yaml_document_delete(&doc);
	yaml_document_delete(&extra);
	yaml_parser_delete(&parser);
	*out = c;
	return VR_OK;

yaml_error:;
	/* Reader errors (encoding, control characters) carry only a byte offset. */
	size_t line = parser.problem_mark.line + 1, col = parser.problem_mark.column + 1;
	if (parser.error == YAML_READER_ERROR)
		vr_prescan_line_col(bytes, len, parser.problem_offset, &line, &col);
	size_t off = parser.error == YAML_READER_ERROR ? parser.problem_offset : parser.problem_mark.index;
	if (off < len && bytes[off] == '\t')
		s = vr_fail(d, VR_E_DATA, path, line, col,
			    "YAML: a tab character here (expected spaces: YAML forbids tabs for indentation)");
	else if (off < len && bytes[off] == 0)
		s = vr_fail(d, VR_E_DATA, path, line, col, "YAML: a NUL byte (expected UTF-8 text)");
	else
		s = vr_fail(d, VR_E_DATA, path, line, col, "YAML: %s%s%s (%s)",
			    parser.problem ? parser.problem : "unreadable input", parser.context ? " " : "",
			    parser.context ? parser.context : "", vr_prescan_hint(&parser));
fail:
	if (have_doc)
		yaml_document_delete(&doc);
	if (have_extra)
		yaml_document_delete(&extra);
	yaml_parser_delete(&parser);
	vr_case_free(c);
	return s;
}

enum vr_status vr_caseload_file(const char *path, struct vr_case **out, struct vr_diag *d)
{
	*out = NULL;
	FILE *f = fopen(path, "rb");
	if (!f)
		return vr_fail(d, VR_E_NOINPUT, path, 0, 0, "cannot open: %s (expected a readable case file)",
			       strerror(errno));
	/* a regular file says its size: refuse a huge one without reading it */
	struct stat st;
	if (!fstat(fileno(f), &st) && S_ISREG(st.st_mode) && (uintmax_t)st.st_size > VR_CASE_MAX_BYTES) {
		fclose(f);
		return vr_fail(d, VR_E_DATA, path, 0, 0,
			       "file is %ju bytes, larger than %zu MiB (expected a case file within the limit)",
			       (uintmax_t)st.st_size, VR_CASE_MAX_BYTES >> 20);
	}
	if (!fstat(fileno(f), &st) && S_ISDIR(st.st_mode)) {
		fclose(f);
		return vr_fail(d, VR_E_NOINPUT, path, 0, 0, "is a directory (expected a case file)");
	}
	unsigned char *buf = malloc(VR_CASE_MAX_BYTES + 1);
	if (!buf) {
		fclose(f);
		return vr_fail(d, VR_E_NOMEM, path, 0, 0, "out of memory");
	}
	/* read one byte past the limit to tell "exactly at" from "above" */
	size_t len = fread(buf, 1, VR_CASE_MAX_BYTES + 1, f);
	enum vr_status s = VR_OK;
	if (ferror(f))
		s = vr_fail(d, VR_E_IO, path, 0, 0, "read failed: %s (expected a readable file)", strerror(errno));
	else if (len > VR_CASE_MAX_BYTES)
		s = vr_fail(d, VR_E_DATA, path, 0, 0,
			    "file is larger than %zu MiB (expected a case file within the limit)",
			    VR_CASE_MAX_BYTES >> 20);
	fclose(f);
	if (!s)
		s = vr_caseload_bytes(path, buf, len, out, d);
	free(buf);
	return s;
}
