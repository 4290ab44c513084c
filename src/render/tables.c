/* tables — the table registry and its builders; see tables.h. */
#include "analyse.h"
#include "tables.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "format.h"
#include "participation.h"
#include "tabkit.h"
#include "words.h"

/* What a modes table leaves out, or NULL when it shows every mode of the model. */
static char *modes_note(struct vr_arena *a, const struct vr_modal *m, size_t rows, bool share)
{
	const char *eff = share ? " Effective mass: each mode's share of the mass a unit motion of the supports "
				  "along the axis moves (every translation; Γ² of Γ = φᵀMr)."
				: "";
	if (rows == m->n)
		return *eff ? vr_doc_str(a, "%s", eff + 1) : NULL;
	if (m->count < m->n)
		return vr_doc_str(a, "Modes 1–%zu of the %zu solved (analysis.modes) of %zu DOF%s.%s", rows, m->count,
				  m->n, rows < m->count ? "; all solved modes are in results.json" : "", eff);
	return vr_doc_str(a, "Modes 1–%zu of %zu; all are in results.json.%s", rows, m->n, eff);
}

static struct vr_table *tb_masses(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_case *c = r->c;
	size_t n = r->c->n;
	struct vr_table *t = NULL;
	if (!(which == 0))
		return NULL;
	size_t rows = n < TABLE_ROWS ? n : TABLE_ROWS;
	t = vr_doc_table_new(a, rows + 1, c->excited ? 5 : 4); /* a modal analysis has no forces */
	if (!t)
		return NULL;
	bool mm, fm;
	const char *hd[] = {"DOF", "name", "label",
			    vr_tabkit_input_head(a, r, NULL, rows, VR_DIM_MASS, "mass", "inertia", &mm),
			    vr_tabkit_input_head(a, r, NULL, rows, VR_DIM_FORCE, "force", "torque", &fm)};
	vr_doc_table_header(t, hd);
	t->align[1] = t->align[2] = VR_LEFT;
	if (rows < n)
		t->note = vr_doc_str(a, "The first %zu of %zu masses.", rows, n);
	for (size_t i = 0; i < rows; i++) {
		char xs[32];
		vr_format_subscript(xs, sizeof xs, vr_results_coord(r, i), i + 1);
		CELL(t, i + 1, 0) = vr_doc_str(a, "%s", xs);
		CELL(t, i + 1, 1) = vr_doc_esc(a, c->names[i]);
		CELL(t, i + 1, 2) = vr_doc_esc(a, c->labels[i]);
		CELL(t, i + 1, 3) = vr_tabkit_input_cell(a, r, i, VR_DIM_MASS, r->model->M[i * n + i], mm);
		if (!c->excited)
			continue;
		CELL(t, i + 1, 4) = vr_tabkit_force_cell(a, r, i, fm);
	}
	t->title = c->excited ? "Masses and forces" : "Masses";
	return t;
}

static struct vr_table *tb_springs(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_case *c = r->c;
	struct vr_table *t = NULL;
	if (!(which == 1 && c->form == VR_FORM_TOPOLOGY))
		return NULL;
	size_t rows = c->nsprings < TABLE_ROWS ? c->nsprings : TABLE_ROWS;
	t = vr_doc_table_new(a, rows + 1, 5);
	if (!t)
		return NULL;
	size_t dof[TABLE_ROWS] = {0};
	for (size_t i = 0; i < rows; i++)
		dof[i] = c->springs[i].a != VR_GROUND ? c->springs[i].a : c->springs[i].b;
	bool km, cm;
	const char *hd[] = {
		"spring", "from", "to",
		vr_tabkit_input_head(a, r, dof, rows, VR_DIM_STIFFNESS, "stiffness", "rotational stiffness", &km),
		vr_tabkit_input_head(a, r, dof, rows, VR_DIM_DAMPING, "damping", "rotational damping", &cm)};
	vr_doc_table_header(t, hd);
	t->align[1] = t->align[2] = VR_LEFT;
	if (rows < c->nsprings)
		t->note = vr_doc_str(a, "The first %zu of %zu springs.", rows, c->nsprings);
	for (size_t i = 0; i < rows; i++) {
		const struct vr_spring *s = &c->springs[i];
		CELL(t, i + 1, 0) = s->name ? vr_doc_esc(a, s->name) : vr_doc_str(a, "%zu", i + 1);
		CELL(t, i + 1, 1) = vr_doc_esc(a, vr_case_end_name(c, s->a));
		CELL(t, i + 1, 2) = vr_doc_esc(a, vr_case_end_name(c, s->b));
		CELL(t, i + 1, 3) = vr_tabkit_input_cell(a, r, dof[i], VR_DIM_STIFFNESS, s->stiffness, km);
		CELL(t, i + 1, 4) =
			s->damping > 0 ? vr_tabkit_input_cell(a, r, dof[i], VR_DIM_DAMPING, s->damping, cm) : "—";
	}
	t->title = "Springs and dampers";
	return t;
}

static struct vr_table *tb_matrices(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	size_t n = r->c->n;
	struct vr_table *t = NULL;
	if (!(n <= 10))
		return NULL;
	const double *A[3] = {r->model->M, r->model->K, r->model->C};
	static const char *const sym[3] = {"M", "K", "C"};
	static const enum vr_dim base[3] = {VR_DIM_MASS, VR_DIM_STIFFNESS, VR_DIM_DAMPING};
	if (which > 2 || (which == 2 && !r->model->physical_damping))
		return NULL;
	/* the units its entries take: one, or (rotations among translations) each kind pair's */
	size_t rot = 0;
	for (size_t j = 0; j < n; j++)
		rot += vr_case_kind(r->c, j) == VR_ROTATION;
	enum vr_kind k0 = rot == n ? VR_ROTATION : VR_TRANSLATION;
	const char *unit = vr_units_si(vr_units_matrix_dim(base[which], k0, k0));
	const double *shown = A[which];
	if (rot && rot < n)
		unit = vr_doc_str(a, "%s; %s; %s", unit,
				  vr_units_si(vr_units_matrix_dim(base[which], VR_TRANSLATION, VR_ROTATION)),
				  vr_units_si(vr_units_matrix_dim(base[which], VR_ROTATION, VR_ROTATION)));
	else if (r->c->shown && r->c->shown->custom) { /* one kind: in the case's units */
		char u[VR_UNIT_NAME + 8];
		double sc = vr_units_pick(r->c->shown, vr_units_matrix_dim(base[which], k0, k0), 1, u, sizeof u);
		double *B = vr_doc_alloc(a, n * n * sizeof *B);
		if (!B)
			return NULL;
		for (size_t i = 0; i < n * n; i++)
			B[i] = A[which][i] * sc;
		shown = B;
		unit = vr_doc_str(a, "%s", u);
	}
	t = vr_tabkit_matrix_table(a, r, shown, sym[which], unit);
	if (t)
		t->title = which == 0	? "Mass matrix"
			   : which == 1 ? "Stiffness matrix"
					: "Damping matrix (physical dampers)";
	return t;
}

static struct vr_table *tb_frequencies(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_modal *m = r->modes;
	struct vr_table *t = NULL;
	if (!(which == 0))
		return NULL;
	size_t rows = m->count < TABLE_ROWS ? m->count : TABLE_ROWS;
	const struct vr_participation *p = r->participation;
	t = vr_doc_table_new(a, rows + 1, 7);
	if (!t)
		return NULL;
	const char *hd[] = {"mode", "ω (rad/s)", "f (Hz)", "speed (rpm)", "eff. mass (%)", "cumulative (%)", "note"};
	vr_doc_table_header(t, hd);
	t->align[6] = VR_LEFT;
	t->note = modes_note(a, m, rows, p && p->total > 0);
	for (size_t k = 0; k < rows; k++) {
		size_t g = m->group[k], gs = vr_modal_group_size(m, g);
		CELL(t, k + 1, 0) = vr_doc_str(a, "%zu", k + 1);
		CELL(t, k + 1, 1) = vr_doc_num(a, m->omega[k], 6);
		CELL(t, k + 1, 2) = vr_doc_num(a, m->omega[k] / (2 * M_PI), 5);
		CELL(t, k + 1, 3) = vr_doc_num(a, m->omega[k] * 60 / (2 * M_PI), 5);
		/* a degenerate group's modes split their mass by an arbitrary
		 * basis: the group's sum, on its first row, is what is unique */
		bool share = p && g + gs <= p->count && isfinite(p->fraction[k]) && k == g;
		double part = 0;
		for (size_t j = g; share && j < g + gs; j++)
			part += p->fraction[j];
		CELL(t, k + 1, 4) =
			!share	 ? "—"
			: gs > 1 ? vr_doc_str(a, "%s (modes %zu–%zu)", vr_doc_num(a, part * 100, 3), g + 1, g + gs)
				 : vr_doc_num(a, part * 100, 3);
		CELL(t, k + 1, 5) = share ? vr_doc_num(a, p->cumulative[g + gs - 1] * 100, 4) : "—";
		CELL(t, k + 1, 6) = k < m->rigid ? "rigid-body mode"
				    : gs > 1	 ? vr_doc_str(a, "degenerate group %zu–%zu", g + 1, g + gs)
						 : "";
	}
	t->title = "Natural frequencies";
	return t;
}

static struct vr_table *tb_modal(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	struct vr_table *t = NULL;
	char deg[32];
	if (!(which == 0 && h)) /* a modal analysis has no steady state */
		return NULL;
	size_t rows = m->count < TABLE_ROWS ? m->count : TABLE_ROWS;
	t = vr_doc_table_new(a, rows + 1, 6);
	if (!t)
		return NULL;
	bool turning = true; /* every DOF a rotation: the modal units in torques and inertias */
	for (size_t j = 0; j < c->n; j++)
		turning &= vr_case_kind(c, j) == VR_ROTATION;
	const char *hd[] = {"mode",
			    "ζ",
			    turning ? "Q<sub>i0</sub> (N·m/√(kg·m²))" : "Q<sub>i0</sub> (N/√kg)",
			    turning ? "q<sub>i0</sub> (rad·√(kg·m²))" : "q<sub>i0</sub> (m√kg)",
			    "φ<sub>i</sub> (rad)",
			    "φ<sub>i</sub> (°)"};
	vr_doc_table_header(t, hd);
	const double *Q = h->modal_force, *q = h->modal_amp;
	const struct vr_units_shown *u = c->shown;
	if (u && u->custom && !turning && !u->dim[VR_DIM_LENGTH].prefixed) {
		/* in the case's units: Q = Phi^T F in force/sqrt(mass), q in length sqrt(mass) */
		const char *fu, *mu, *lu;
		double fs = vr_units_plain(u, VR_DIM_FORCE, &fu), ms = vr_units_plain(u, VR_DIM_MASS, &mu),
		       ls = vr_units_plain(u, VR_DIM_LENGTH, &lu);
		double *Qs = vr_doc_alloc(a, 2 * (rows ? rows : 1) * sizeof *Qs), *qs = Qs ? Qs + rows : NULL;
		if (!Qs)
			return NULL;
		for (size_t k = 0; k < rows; k++) {
			Qs[k] = Q[k] * fs / sqrt(ms);
			qs[k] = q[k] * ls * sqrt(ms);
		}
		Q = Qs;
		q = qs;
		CELL(t, 0, 2) = vr_doc_str(a, "Q<sub>i0</sub> (%s/√(%s))", fu, mu);
		CELL(t, 0, 3) = vr_doc_str(a, "q<sub>i0</sub> (%s·√(%s))", lu, mu);
	}
	for (size_t k = 0; k < rows; k++) {
		CELL(t, k + 1, 0) = vr_doc_str(a, "%zu", k + 1);
		CELL(t, k + 1, 1) = vr_doc_num(a, c->zeta[k], -3);
		CELL(t, k + 1, 4) = vr_doc_num(a, h->modal_phase[k], 4);
		CELL(t, k + 1, 5) = vr_doc_str(
			a, "%s", (vr_format_num(deg, sizeof deg, h->modal_phase[k] * 180 / M_PI, 0.1, 0), deg));
	}
	vr_tabkit_num_column(a, t, 2, Q, rows, 5);
	vr_tabkit_num_column(a, t, 3, q, rows, 5);
	t->title = "Modal quantities";
	t->note = vr_doc_str(a, "%s%s",
			     modes_note(a, m, rows, false) ? vr_doc_str(a, "%s ", modes_note(a, m, rows, false)) : "",
			     "Q = ΦᵀF; q<sub>i</sub>(t) = q<sub>i0</sub> sin(ωt − φ<sub>i</sub>) with "
			     "φ<sub>i</sub> = atan2(2ζ<sub>i</sub>r<sub>i</sub>, 1 − r<sub>i</sub>²) ∈ [0, π], "
			     "r<sub>i</sub> = ω/ω<sub>i</sub>. Signs follow the mode-shape sign convention; "
			     "inside a degenerate group single values depend on the chosen basis.");
	return t;
}

/* The VR_KEEP largest amplitudes, translations first and then rotations,
 * each largest first (metres and radians are not ranked together), into
 * order; returns how many. */
static size_t by_kind_largest(const struct vr_results *r, size_t *order)
{
	size_t k = 0, n = r->c->n;
	for (int kind = VR_TRANSLATION; kind <= VR_ROTATION; kind++) {
		size_t from = k;
		for (size_t j = 0; j < n; j++) {
			if ((int)vr_case_kind(r->c, j) != kind)
				continue;
			/* insertion into the kept few, largest first, ties in DOF order */
			size_t i = k < VR_KEEP ? k : VR_KEEP;
			if (i == VR_KEEP && !(r->h->amp[j] > r->h->amp[order[VR_KEEP - 1]]))
				continue;
			for (; i > from && r->h->amp[j] > r->h->amp[order[i - 1]]; i--)
				if (i < VR_KEEP)
					order[i] = order[i - 1];
			if (i < VR_KEEP) {
				order[i] = j;
				k += k < VR_KEEP;
			}
		}
	}
	return k;
}

/* The row of the first rotation in order (rows when none). */
static size_t first_rot(const struct vr_results *r, const size_t *order, size_t rows)
{
	for (size_t i = 0; i < rows; i++)
		if (vr_case_kind(r->c, order[i]) == VR_ROTATION)
			return i;
	return rows;
}

static struct vr_table *tb_amplitudes(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	size_t n = r->c->n;
	struct vr_table *t = NULL;
	char deg[32];
	if (!(which == 0 && h)) /* a modal analysis has no steady state */
		return NULL;
	size_t order[VR_KEEP], rows = by_kind_largest(r, order);
	t = vr_doc_table_new(a, rows + 1, r->peak ? 6 : 5); /* several orders: their peak together as well */
	double top[2] = {0, 0}; /* the largest translation and rotation: "of largest" within a kind */
	for (size_t j = 0; j < n; j++)
		top[vr_case_kind(r->c, j)] = fmax(top[vr_case_kind(r->c, j)], h->amp[j]);
	if (!t)
		return NULL;
	const char *hd[] = {"rank",	 "mass",       r->peak ? "amplitude A at 1×" : "amplitude A",
			    "lag φ (°)", "of largest", "peak, all orders"};
	vr_doc_table_header(t, hd);
	t->align[1] = VR_LEFT;
	double amp[VR_KEEP] = {0};
	for (size_t i = 0; i < rows; i++) {
		size_t j = order[i];
		char nm[400];
		amp[i] = h->amp[j];
		vr_figkit_dof_name(r, j, nm, sizeof nm);
		CELL(t, i + 1, 0) = vr_doc_str(
			a, "%zu", i + 1 - (i && vr_case_kind(r->c, j) == VR_ROTATION ? first_rot(r, order, rows) : 0));
		CELL(t, i + 1, 1) = vr_doc_str(a, "%s", nm);
		CELL(t, i + 1, 3) =
			vr_doc_str(a, "%s", (vr_format_num(deg, sizeof deg, h->phase[j] * 180 / M_PI, 0.1, 0), deg));
		CELL(t, i + 1, 4) = vr_doc_str(
			a, "%s %%", vr_doc_num(a, h->amp[j] / fmax(top[vr_case_kind(r->c, j)], 1e-300) * 100, 3));
	}
	vr_tabkit_length_column(a, t, 2, amp, rows, hd[2], r, order);
	double pk[VR_KEEP] = {0};
	for (size_t i = 0; r->peak && i < rows; i++)
		pk[i] = r->peak[order[i]];
	if (r->peak)
		vr_tabkit_length_column(a, t, 5, pk, rows, hd[5], r, order);
	t->title = "Response amplitudes, largest first";
	if (top[VR_TRANSLATION] > 0 && top[VR_ROTATION] > 0)
		t->title = "Response amplitudes, largest first: translations, then rotations";
	t->note = vr_doc_str(
		a, "%s A is 0-to-peak, φ the lag behind sin ωt.%s",
		h->direct ? "Exact steady state (K − ω²M + iωC)X = F;"
		: m->count < n
			? vr_doc_str(a, "Modal superposition of the lowest %zu modes (residual |ZX − F|/|F| = %s);",
				     m->count, vr_doc_num(a, h->residual, 2))
			: "Modal superposition of all modes, exact for modal damping;",
		rows < n ? vr_doc_str(a, " The %zu largest of %zu masses; all are in results.json.", rows, n) : "");
	return t;
}

/* The critical speeds nearest the operating speed: each with the run-up's
 * resonance (peak speed and amplification factor, API 684), and the
 * operating speed's separation from it against the case's margin. */
static struct vr_table *tb_critical_speeds(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_criticals *cs = r->critical;
	if (!(which == 0 && cs && cs->count))
		return NULL;
	double rpm = 60 / (2 * M_PI), mg = cs->margin;
	size_t rows = cs->count < TABLE_ROWS ? cs->count : TABLE_ROWS, near = 0;
	for (size_t i = 1; i < cs->count; i++) /* the first row: centred on the operating speed */
		near = fabs(cs->c[i].speed - cs->operating) < fabs(cs->c[near].speed - cs->operating) ? i : near;
	size_t from = near > rows / 2 ? near - rows / 2 : 0;
	if (from + rows > cs->count)
		from = cs->count - rows;
	struct vr_table *t = vr_doc_table_new(a, rows + 1, 7);
	if (!t)
		return NULL;
	const char *hd[] = {"mode",
			    "critical speed (rpm)",
			    "f (Hz)",
			    "run-up peak (rpm)",
			    cs->unbalance ? "AF" : "Q",
			    "separation of N_op",
			    "margin"};
	vr_doc_table_header(t, hd);
	t->align[6] = VR_LEFT;
	for (size_t i = 0; i < rows; i++) {
		const struct vr_critical *k = &cs->c[from + i];
		double sep = k->separation; /* of the operating speed, signed: critical below when > 0 */
		CELL(t, i + 1, 0) = k->group > 1 ? vr_doc_str(a, "%zu–%zu", k->mode + 1, k->mode + k->group)
						 : vr_doc_str(a, "%zu", k->mode + 1);
		CELL(t, i + 1, 1) = vr_doc_num(a, k->speed * rpm, 5);
		CELL(t, i + 1, 2) = vr_doc_num(a, k->speed * k->order / (2 * M_PI), 5);
		CELL(t, i + 1, 3) = k->peaked ? vr_doc_num(a, k->peak * rpm, 5)
				    : k->merged_with != SIZE_MAX
					    ? vr_doc_str(a, "merged with mode %zu", k->merged_with + 1)
				    : k->in_range ? "no peak"
						  : "—";
		CELL(t, i + 1, 4) = k->banded ? vr_doc_num(a, k->af, 3) : "—";
		CELL(t, i + 1, 5) =
			vr_doc_str(a, "%s %% %s", vr_doc_num(a, fabs(sep) * 100, 4), sep >= 0 ? "below" : "above");
		CELL(t, i + 1, 6) =
			k->inside ? vr_doc_str(a, "<b>inside the ±%s %% band</b>", vr_doc_num(a, mg * 100, -3))
				  : vr_doc_str(a, "outside ±%s %%", vr_doc_num(a, mg * 100, -3));
	}
	t->note = vr_doc_str(
		a, "%s%s Separation (API 684): (N_op − N_c)/N_op of the operating speed N_op, N_c the critical speed.",
		rows < cs->count ? vr_doc_str(a,
					      "The %zu critical speeds nearest the operating speed, of "
					      "%zu; all are in results.json. ",
					      rows, cs->count)
				 : "",
		cs->unbalance
			? "AF: API 684's amplification factor, the unbalance response's peak speed over its "
			  "half-power bandwidth."
			: "Q: the run-up peak's speed over its half-power bandwidth, for forces of fixed amplitude "
			  "(API 684's AF is that of an unbalance response).");
	t->title = "Critical speeds and the separation margin of the operating speed";
	return t;
}

/* A free vibration: each mass's start, peak and decay, largest peaks first. */
static struct vr_table *tb_free_vibration(struct vr_arena *a, const struct vr_results *r)
{
	const struct vr_transient *tr = r->transient;
	const struct vr_case *c = r->c;
	size_t n = c->n, rows = n < TABLE_ROWS ? n : TABLE_ROWS, *order = vr_doc_alloc(a, n * sizeof *order);
	double *x0 = vr_doc_alloc(a, 3 * rows * sizeof *x0), *v0 = x0 ? x0 + rows : NULL,
	       *pk = x0 ? x0 + 2 * rows : NULL;
	struct vr_table *t = vr_doc_table_new(a, rows + 1, 5);
	if (!order || !x0 || !t)
		return NULL;
	for (size_t j = 0; j < n; j++) /* by peak, descending; ties keep DOF order */
		for (size_t i = order[j] = j; i > 0 && tr->peak[order[i]] > tr->peak[order[i - 1]]; i--) {
			size_t s = order[i];
			order[i] = order[i - 1];
			order[i - 1] = s;
		}
	const char *hd[] = {"mass", "initial x", "initial v", "peak", "below 5 % of the peak after"};
	vr_doc_table_header(t, hd);
	t->align[0] = VR_LEFT;
	for (size_t i = 0; i < rows; i++) {
		size_t j = order[i];
		char nm[400];
		vr_figkit_dof_name(r, j, nm, sizeof nm);
		x0[i] = c->x0 ? c->x0[j] : 0;
		v0[i] = c->v0 ? c->v0[j] : 0;
		pk[i] = tr->peak[j];
		CELL(t, i + 1, 0) = vr_doc_str(a, "%s", nm);
		CELL(t, i + 1, 4) = tr->settle[j] >= tr->duration * 0.999
					    ? vr_doc_str(a, "&gt; %s s", vr_doc_num(a, tr->duration, 3))
					    : vr_doc_str(a, "%s s", vr_doc_num(a, tr->settle[j], 3));
	}
	vr_tabkit_length_column(a, t, 1, x0, rows, "initial x", r, order);
	vr_tabkit_unit_column(a, t, 2, v0, rows, "initial v", r, VR_DIM_VELOCITY, order, 0);
	vr_tabkit_length_column(a, t, 3, pk, rows, "peak", r, order);
	if (rows < n)
		t->note = vr_doc_str(
			a, "The %zu largest peaks of %zu masses; all are in results.json and transient.csv.", rows, n);
	t->title = tr->exact ? "Free vibration (exact modal solution)" : "Free vibration (Newmark integration)";
	return t;
}

static struct vr_table *tb_transient(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_harmonic *h = r->h;
	size_t n = r->c->n;
	struct vr_table *t = NULL;
	if (!(which == 0 && r->transient))
		return NULL;
	const struct vr_transient *tr = r->transient;
	if (!h)
		return tb_free_vibration(a, r);
	size_t order[VR_MAX_DOF], rows = vr_response_largest(h, n < TABLE_ROWS ? n : VR_KEEP, order);
	if (rows == n) /* all of them, in DOF order */
		for (size_t j = 0; j < n; j++)
			order[j] = j;
	t = vr_doc_table_new(a, rows + 1, 5);
	if (!t)
		return NULL;
	const char *hd[] = {"mass", r->peak ? "steady peak" : "steady A",
			    tr->from_rest ? "peak from rest" : "peak from the initial state", "peak / steady",
			    "within 5 % after"};
	vr_doc_table_header(t, hd);
	t->align[0] = VR_LEFT;
	if (rows < n)
		t->note = vr_doc_str(a,
				     "The %zu largest steady responders of %zu masses; all are in results.json "
				     "(peaks) and transient.csv (histories).",
				     rows, n);
	double *steady = vr_doc_alloc(a, 2 * rows * sizeof *steady), *peak = steady ? steady + rows : NULL;
	if (!steady)
		return NULL;
	for (size_t i = 0; i < rows; i++) {
		size_t j = order[i];
		char nm[400];
		vr_figkit_dof_name(r, j, nm, sizeof nm);
		steady[i] = r->peak ? r->peak[j] : h->amp[j];
		peak[i] = tr->peak[j];
		CELL(t, i + 1, 0) = vr_doc_str(a, "%s", nm);
		CELL(t, i + 1, 3) = vr_doc_num(a, steady[i] > 0 ? tr->peak[j] / steady[i] : 0, 3);
		CELL(t, i + 1, 4) = tr->settle[j] >= tr->duration * 0.999
					    ? vr_doc_str(a, "&gt; %s s", vr_doc_num(a, tr->duration, 3))
					    : vr_doc_str(a, "%s s", vr_doc_num(a, tr->settle[j], 3));
	}
	vr_tabkit_length_column(a, t, 1, steady, rows, hd[1], r, order);
	vr_tabkit_length_column(a, t, 2, peak, rows, hd[2], r, order);
	t->title = tr->exact ? "Sudden-onset transient (exact modal solution)"
			     : "Sudden-onset transient (Newmark integration)";
	return t;
}

static struct vr_table *tb_damping(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_harmonic *h = r->h;
	struct vr_table *t = NULL;
	if (!(which == 0))
		return NULL;
	t = vr_doc_table_new(a, h ? 4 : 3, 3); /* with a steady state, how the modal sum compares */
	if (!t)
		return NULL;
	t->align[0] = t->align[2] = VR_LEFT;
	CELL(t, 0, 0) = "damping model";
	CELL(t, 0, 1) = "value";
	CELL(t, 0, 2) = "reading";
	bool prop = !r->model->physical_damping || r->caughey < 1e-8;
	CELL(t, 1, 0) = "physical dampers";
	CELL(t, 1, 1) = r->model->physical_damping ? "yes" : "none";
	char zeta[200];
	vr_words_zeta(r, zeta, sizeof zeta);
	CELL(t, 1, 2) = r->c->rayleigh.on ? vr_doc_str(a, "modal ratios ζ = %s", vr_doc_esc(a, zeta))
					  : vr_doc_str(a, "modal ratio ζ = %s on every mode", vr_doc_esc(a, zeta));
	CELL(t, 2, 0) = "Caughey ‖KM⁻¹C − CM⁻¹K‖ / ‖KM⁻¹C‖";
	CELL(t, 2, 1) = vr_doc_num(a, r->caughey, 2);
	CELL(t, 2, 2) = prop ? "proportional: the real modes decouple the damping"
			     : "<b>not proportional</b>: real modes do not decouple it";
	t->title = "Damping model";
	if (!h)
		return t;
	CELL(t, 3, 0) = "modal superposition vs exact";
	CELL(t, 3, 1) = vr_doc_num(a, h->modal_difference, 2);
	CELL(t, 3, 2) =
		prop ? "agree (round-off)" : "modal superposition is off by this much; the exact solve is reported";
	return t;
}

static struct vr_table *tb_sensitivity(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_case *c = r->c;
	struct vr_table *t = NULL;
	if (!(which == 0 && r->measures))
		return NULL;
	const struct vr_measures *ms = r->measures;
	size_t rows = ms->nsens < 12 ? ms->nsens : 12;
	t = vr_doc_table_new(a, rows + 1, 4);
	if (!t)
		return NULL;
	const char *hd[] = {"parameter", "value", "dA/dp", "% of A per % of p"};
	vr_doc_table_header(t, hd);
	t->align[0] = VR_LEFT;
	for (size_t i = 0; i < rows; i++) {
		const struct vr_sensitivity *sv = &ms->sens[i];
		CELL(t, i + 1, 0) = vr_doc_esc(a, sv->name);
		char pu[VR_UNIT_NAME + 8];
		const char *lu; /* a derivative: SI unprefixed, or the case's */
		double ps = vr_units_pick(r->c->shown, sv->dim, 1, pu, sizeof pu),
		       lsc = vr_units_plain(r->c->shown, vr_case_dim(r->c, ms->target, VR_DIM_LENGTH), &lu);
		CELL(t, i + 1, 1) = vr_doc_str(a, "%s %s", vr_doc_num(a, sv->value * ps, -4), pu);
		CELL(t, i + 1, 2) = vr_doc_str(a, "%s %s/(%s)", vr_doc_num(a, sv->dA_dp * lsc / ps, 3), lu, pu);
		CELL(t, i + 1, 3) = sv->value != 0 ? vr_doc_num(a, sv->normalized, 3) : "—";
	}
	t->title = vr_doc_str(a, "Sensitivity of the amplitude at %s, largest first",
			      vr_doc_esc(a, c->labels[ms->target]));
	t->note = "Analytic derivatives of the exact steady state (damping matrix held at its nominal value). "
		  "A normalised sensitivity of −0.5 means 1 % more of the parameter gives 0.5 % less amplitude.";
	return t;
}

static struct vr_table *tb_measures(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_case *c = r->c;
	struct vr_table *t = NULL;
	if (!(which == 0 && r->measures))
		return NULL;
	const struct vr_measures *ms = r->measures;
	size_t rows = ms->nmeas < 14 ? ms->nmeas : 14;
	bool fixed = false, speed = false;
	for (size_t i = 0; i < c->nforces; i++)
		fixed |= !c->forces[i].unbalance && c->forces[i].order == 1;
	for (size_t i = 0; i < rows; i++)
		speed |= ms->meas[i].kind == VR_MEASURE_SPEED;
	t = vr_doc_table_new(a, rows + 1, 4);
	if (!t)
		return NULL;
	const char *hd[] = {"change", "amplitude at target", "change", "worst elsewhere"};
	vr_doc_table_header(t, hd);
	t->align[0] = t->align[3] = VR_LEFT;
	for (size_t i = 0; i < rows; i++) {
		const struct vr_measure *me = &ms->meas[i];
		char len[64];
		vr_words_length(r, ms->target, len, sizeof len, me->amp[ms->target]);
		bool held =
			me->kind == VR_MEASURE_SPEED && fixed; /* a fixed-amplitude force does not follow the speed */
		CELL(t, i + 1, 0) = vr_doc_str(a, "%s%s", vr_doc_esc(a, me->what), held ? " *" : "");
		CELL(t, i + 1, 1) = me->amp[ms->target] == 0 ? "0 (at rest)" : vr_doc_str(a, "%s", len);
		CELL(t, i + 1, 2) = vr_doc_str(a, "%s%s %%", me->target_change >= 0 ? "+" : "",
					       vr_doc_num(a, me->target_change * 100, 3));
		CELL(t, i + 1, 3) = me->worst_other > 0.005
					    ? vr_doc_str(a, "%s +%s %%", vr_doc_esc(a, c->names[me->worst_dof]),
							 vr_doc_num(a, me->worst_other * 100, 3))
					    : "no mass worse";
	}
	if (fixed && speed)
		t->note = "* The case's fixed-amplitude forces are held at their amplitude at the other speed; a force "
			  "that is an unbalance would grow as the speed squared (give it as unbalance: m e).";
	t->title = vr_doc_str(a, "What-if changes, each solved exactly (target: %s)",
			      vr_doc_esc(a, c->labels[ms->target]));
	return t;
}

static struct vr_table *tb_checks(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	struct vr_table *t = NULL;
	if (!(which == 0))
		return NULL;
	int nv = h ? 4 : 3; /* the last check compares two ways to a steady state */
	t = vr_doc_table_new(a, (size_t)nv + 2, 3);
	if (!t)
		return NULL;
	t->align[2] = VR_LEFT;
	CELL(t, 0, 0) = "check";
	CELL(t, 0, 1) = "value";
	CELL(t, 0, 2) = "reading";
	CELL(t, nv + 1, 0) = "mass matrix condition number";
	CELL(t, nv + 1, 1) = vr_doc_num(a, r->model->mass_condition, 3);
	CELL(t, nv + 1, 2) = r->model->mass_condition > VR_ILL_CONDITIONED ? "<b>ill-conditioned: digits are lost</b>"
									   : "well conditioned";
	double v[4] = {m->orthonormality, m->residual, r->model->symmetry, h ? h->modal_difference : 0};
	const char *what[4] = {"M-orthonormality max|ΦᵀMΦ − I|", "eigen residual ‖Kφ − ω²Mφ‖ (relative)",
			       "input symmetry defect (relative)", "modal superposition vs direct solve"};
	for (int i = 0; i < nv; i++) {
		CELL(t, i + 1, 0) = (char *)what[i];
		CELL(t, i + 1, 1) = vr_doc_num(a, v[i], 2);
		CELL(t, i + 1, 2) = v[i] < 1e-10 ? "round-off"
				    : i == 3 && r->model->physical_damping
					    ? "non-proportional damping: the direct solve is used"
					    : "larger than round-off: inspect the model";
	}
	t->align[0] = VR_LEFT;
	t->title = "Numerical checks";
	return t;
}

/* The parameter study: each value's lowest frequencies and tracked
 * amplitudes (evenly thinned to TABLE_ROWS; all are in study.csv). */
static struct vr_table *tb_study(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	const struct vr_study_result *sr = r->study;
	if (!(which == 0 && sr))
		return NULL;
	size_t rows = sr->n < TABLE_ROWS ? sr->n : TABLE_ROWS, nf = sr->nf < 3 ? sr->nf : 3;
	struct vr_table *t = vr_doc_table_new(a, rows + 1, 1 + nf + sr->ntrack);
	double *col = vr_doc_alloc(a, (rows ? rows : 1) * sizeof *col);
	if (!t || !col)
		return NULL;
	CELL(t, 0, 0) = vr_doc_str(a, "%s (%s)", vr_doc_esc(a, sr->parameter), sr->unit[0] ? sr->unit : "–");
	t->align[0] = VR_LEFT;
	for (size_t i = 0; i < rows; i++) {
		size_t v = rows > 1 ? i * (sr->n - 1) / (rows - 1) : 0;
		CELL(t, i + 1, 0) = vr_doc_num(a, sr->values[v], -4);
	}
	for (size_t k = 0; k < nf; k++) {
		for (size_t i = 0; i < rows; i++)
			col[i] = sr->freq[(rows > 1 ? i * (sr->n - 1) / (rows - 1) : 0) * sr->nf + k];
		vr_tabkit_num_column(a, t, 1 + k, col, rows, 5);
		char fk[32];
		vr_format_subscript(fk, sizeof fk, "f", k + 1);
		CELL(t, 0, 1 + k) = vr_doc_str(a, "%s (Hz)", fk);
	}
	for (size_t k = 0; k < sr->ntrack; k++) {
		for (size_t i = 0; i < rows; i++)
			col[i] = sr->amp[(rows > 1 ? i * (sr->n - 1) / (rows - 1) : 0) * sr->ntrack + k];
		vr_tabkit_unit_column(a, t, 1 + nf + k, col, rows, vr_doc_esc(a, r->c->labels[sr->track[k]]), r,
				      VR_DIM_LENGTH, NULL, sr->track[k]);
	}
	t->title = vr_doc_str(a, "Parameter study: %s", vr_doc_esc(a, sr->parameter));
	t->note = vr_doc_str(
		a, "%sFrequencies of the lowest elastic modes; amplitudes 0-to-peak at the operating point.%s",
		rows < sr->n
			? vr_doc_str(a, "%zu of the %zu values, evenly spaced; all are in study.csv. ", rows, sr->n)
			: "",
		sr->ntrack ? "" : " The case has no excitation: no amplitudes.");
	return t;
}

/* The model table is two: masses and forces, then (topology form) springs. */
static struct vr_table *tb_model(struct vr_arena *a, const struct vr_results *r, size_t which)
{
	return which == 0 ? tb_masses(a, r, 0) : which == 1 ? tb_springs(a, r, 1) : NULL;
}

/* What a template's table: entry may name, what each needs computed, and
 * its builder.  A builder returns NULL for a part it does not have (the
 * damping matrix without dashpots, a run-up that was left out). */
static const struct {
	const char *name; /* table: in the template */
	unsigned needs;	  /* VR_NEED_* */
	struct vr_table *(*build)(struct vr_arena *a, const struct vr_results *r, size_t which);
} tables[] = {
	{.name = "model", .build = tb_model},
	{.name = "matrices", .build = tb_matrices},
	{.name = "frequencies", .build = tb_frequencies},
	{.name = "modal", .build = tb_modal},
	{.name = "amplitudes", .build = tb_amplitudes},
	{.name = "checks", .build = tb_checks},
	{.name = "critical_speeds", .needs = VR_NEED_SPEED, .build = tb_critical_speeds},
	{.name = "transient", .needs = VR_NEED_TRANSIENT, .build = tb_transient},
	{.name = "damping", .build = tb_damping},
	{.name = "sensitivity", .needs = VR_NEED_MEASURES, .build = tb_sensitivity},
	{.name = "measures", .needs = VR_NEED_MEASURES, .build = tb_measures},
	{.name = "study", .build = tb_study},
};
#define NTABLES (sizeof tables / sizeof tables[0])

static size_t lookup(const char *name)
{
	size_t i = 0;
	while (i < NTABLES && strcmp(tables[i].name, name))
		i++;
	return i;
}

bool vr_table_known(const char *name)
{
	return lookup(name) < NTABLES;
}

unsigned vr_table_needs(const char *name)
{
	size_t i = lookup(name);
	return i < NTABLES ? tables[i].needs : 0;
}

void vr_table_names(char *buf, size_t size)
{
	buf[0] = 0;
	for (size_t i = 0; i < NTABLES; i++)
		snprintf(buf + strlen(buf), size - strlen(buf), "%s%s", i ? ", " : "", tables[i].name);
}

struct vr_table *vr_table_make(struct vr_arena *a, const char *name, const struct vr_results *r, size_t which)
{
	size_t i = lookup(name);
	return i < NTABLES ? tables[i].build(a, r, which) : NULL;
}
