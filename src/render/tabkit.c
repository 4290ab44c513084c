/* tabkit — the cells and columns of the report's tables (see tabkit.h). */
#include "tabkit.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "analyse.h"
#include "format.h"
#include "words.h"

/* A column of numbers in one format: sig significant digits, all plain
 * decimals when every non-zero value lies in [1e-3, 1e5), else all as
 * m×10ⁿ; values below 1e-12 of the column's largest are round-off and
 * read 0. */
void vr_tabkit_num_column(struct vr_arena *a, struct vr_table *t, size_t col, const double *v, size_t n, int sig)
{
	double big = 0;
	bool sci = false;
	for (size_t i = 0; i < n; i++)
		big = fmax(big, fabs(v[i]));
	for (size_t i = 0; i < n; i++)
		if (fabs(v[i]) > 1e-12 * big)
			sci |= fabs(v[i]) < 1e-3 || fabs(v[i]) >= 1e5;
	for (size_t i = 0; i < n; i++) {
		double x = fabs(v[i]) > 1e-12 * big ? v[i] : 0;
		if (!sci || x == 0) {
			CELL(t, i + 1, col) = x == 0 ? "0" : vr_doc_num(a, x, sig);
			continue;
		}
		char b[64];
		vr_format_sci(b, sizeof b, x, sig);
		CELL(t, i + 1, col) = vr_doc_str(a, "%s", b);
	}
}

/* A column of quantity dim (a translation's) whose row i belongs to DOF
 * dof[i] (dof NULL: every row to DOF one): in one unit in the header when
 * the rows' kinds agree (the SI prefix of the largest for lengths), else
 * each cell with its own unit, "0.4 mrad" under "12 µm". */
void vr_tabkit_unit_column(struct vr_arena *a, struct vr_table *t, size_t col, const double *v, size_t n,
			   const char *head, const struct vr_results *r, enum vr_dim dim, const size_t *dof, size_t one)
{
	double big = 0, *scaled = vr_doc_alloc(a, (n ? n : 1) * sizeof *scaled);
	bool mixed = false;
	for (size_t i = 0; i < n; i++) {
		big = fmax(big, fabs(v[i]));
		mixed |= vr_case_kind(r->c, dof ? dof[i] : one) != vr_case_kind(r->c, dof ? dof[0] : one);
	}
	if (!scaled)
		return;
	if (mixed) {
		CELL(t, 0, col) = (char *)head;
		for (size_t i = 0; i < n; i++) {
			char b[64];
			vr_units_text(r->c->shown, vr_case_dim(r->c, dof[i], dim), v[i], 4, b, sizeof b);
			CELL(t, i + 1, col) = v[i] == 0 ? "0" : vr_doc_str(a, "%s", b);
		}
		return;
	}
	char unit[VR_UNIT_NAME + 8];
	double sc = vr_results_unit(r, dof ? dof[0] : one, dim, big > 0 ? big : 1, unit, sizeof unit);
	CELL(t, 0, col) = vr_doc_str(a, "%s (%s)", head, unit);
	for (size_t i = 0; i < n; i++)
		scaled[i] = v[i] * sc;
	vr_tabkit_num_column(a, t, col, scaled, n, 4);
}

/* An input value of DOF j's kind (mass, stiffness, force): plain in the
 * column's unit, or with its own unit in a mixed column. */
char *vr_tabkit_input_cell(struct vr_arena *a, const struct vr_results *r, size_t j, enum vr_dim dim, double v,
			   bool mixed)
{
	char unit[VR_UNIT_NAME + 8];
	double sc = vr_results_unit(r, j, dim, fabs(v), unit, sizeof unit);
	return mixed ? vr_doc_str(a, "%s %s", vr_doc_num(a, v * sc, -5), unit) : vr_doc_num(a, v * sc, -5);
}

/* Its column's header: "mass (kg)", "inertia (kg·m²)" or, mixed, "mass or
 * inertia"; *mixed says which. */
char *vr_tabkit_input_head(struct vr_arena *a, const struct vr_results *r, const size_t *dof, size_t n, enum vr_dim dim,
			   const char *tr, const char *rot, bool *mixed)
{
	size_t rotations = 0;
	for (size_t i = 0; i < n; i++)
		rotations += vr_case_kind(r->c, dof ? dof[i] : i) == VR_ROTATION;
	*mixed = rotations && rotations < n;
	if (*mixed)
		return vr_doc_str(a, "%s or %s", tr, rot);
	char unit[VR_UNIT_NAME + 8];
	vr_results_unit(r, dof ? dof[0] : 0, dim, 1, unit, sizeof unit);
	return vr_doc_str(a, "%s (%s)", rotations ? rot : tr, unit);
}

/* A column of displacements (lengths, or angles at rotations). */
void vr_tabkit_length_column(struct vr_arena *a, struct vr_table *t, size_t col, const double *v, size_t n,
			     const char *head, const struct vr_results *r, const size_t *dof)
{
	vr_tabkit_unit_column(a, t, col, v, n, head, r, VR_DIM_LENGTH, dof, 0);
}

/* Scale for printing a matrix: one power of ten taken out ("× 10⁵"). */
static int matrix_exponent(const double *A, size_t n)
{
	double small = (double)INFINITY, big = 0;
	for (size_t i = 0; i < n * n; i++)
		if (A[i] != 0) {
			small = fmin(small, fabs(A[i]));
			big = fmax(big, fabs(A[i]));
		}
	if (big == 0)
		return 0;
	/* the smallest entry's power of ten, as the paper prints K x 10^5,
	 * unless that would make the largest entry unwieldy */
	int e = (int)floor(log10(small) + 1e-9);
	return big / pow(10, e) < 1e4 ? e : (int)floor(log10(big));
}

struct vr_table *vr_tabkit_matrix_table(struct vr_arena *a, const struct vr_results *r, const double *A,
					const char *symbol, const char *unit)
{
	size_t n = r->c->n;
	struct vr_table *t = vr_doc_table_new(a, n + 1, n + 1);
	if (!t)
		return NULL;
	int e = matrix_exponent(A, n);
	if (e >= -2 && e <= 3)
		e = 0;
	double sc = pow(10, -e);
	char sup[80] = "";
	if (e) {
		char tmp[64];
		vr_format_num(tmp, sizeof tmp, pow(10, e), 0, 1);
		snprintf(sup, sizeof sup, " × %s", strstr(tmp, "10") ? strstr(tmp, "10") : tmp);
	}
	CELL(t, 0, 0) = vr_doc_str(a, "%s (%s%s)", symbol, unit, sup);
	for (size_t j = 0; j < n; j++) {
		char xs[32];
		vr_format_subscript(xs, sizeof xs, vr_results_coord(r, j), j + 1);
		CELL(t, 0, j + 1) = vr_doc_str(a, "%s", xs);
		CELL(t, j + 1, 0) = vr_doc_str(a, "%s", xs);
		for (size_t k = 0; k < n; k++)
			CELL(t, j + 1, k + 1) = vr_doc_num(a, A[j * n + k] * sc, -5);
	}
	return t;
}

/* DOF i's loads at every forcing order, "A sin(ωt + p) + B sin(2ωt + q)":
 * the running speed's (unbalance included at that speed), then each other
 * order's (an unbalance there at its own frequency); "—" without any. */
char *vr_tabkit_force_cell(struct vr_arena *a, const struct vr_results *r, size_t i, bool units)
{
	const struct vr_case *c = r->c;
	char *cell = NULL;
	for (size_t k = 0; k <= c->norders; k++) {
		const struct vr_order *o = k ? &c->orders[k - 1] : NULL;
		double w = k ? o->order * c->omega : c->omega, amp = c->force_amp[i], ph = c->force_phase[i];
		if (o) {
			double re = o->f_re[i] + o->u_re[i] * w * w, im = o->f_im[i] + o->u_im[i] * w * w;
			amp = hypot(re, im);
			ph = atan2(im, re);
		}
		if (!(amp > 0))
			continue;
		char fu[VR_UNIT_NAME + 8] = "", on[32] = "";
		double fs = vr_results_unit(r, i, VR_DIM_FORCE, amp, fu, sizeof fu);
		if (o)
			vr_format_num(on, sizeof on, o->order, 0, -3);
		char *term =
			vr_doc_str(a, "%s%s%s sin(%sωt%s)", vr_doc_num(a, amp * fs, -4), units ? " " : "",
				   units ? fu : "", on, ph != 0 ? vr_doc_str(a, " + %s", vr_doc_num(a, ph, 3)) : "");
		cell = cell ? vr_doc_str(a, "%s + %s", cell, term) : term;
	}
	return cell ? cell : "—";
}
