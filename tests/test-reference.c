/* The comparison rules, pinned on the paper's cases (the outcome the paper's
 * printed values must give) and on small synthetic cases with known answers. */
#include <stdlib.h>
#include <string.h>

#include "caseload.h"
#include "check.h"
#include "pipeline.h"
#include "reference.h"
#include "refnote.h"
#include "text.h"

/* A row's note as results.json and the report word it (four buffers, so
 * one CHECK can show several). */
static const char *note_of(const struct vr_case *c, const struct vr_ref_row *v)
{
	static char buf[4][1024];
	static size_t next;
	char *b = buf[next++ % 4];
	if (!v)
		return "?";
	vr_refnote(c, v, b, 1024);
	return b;
}

static const struct vr_ref_row *find(const struct vr_ref_result *rr, enum vr_quantity q, bool group, size_t mode,
				     const char *dof, const struct vr_case *c)
{
	for (size_t i = 0; i < rr->nrows; i++) {
		const struct vr_ref_row *v = &rr->rows[i];
		if (v->quantity != q || v->group != group)
			continue;
		if (group ? v->first != mode : (v->has_mode && v->mode != mode))
			continue;
		if (dof && (!v->has_dof || strcmp(c->names[v->dof], dof)))
			continue;
		return v;
	}
	return NULL;
}

static void test_paper(const char *root)
{
	char path[1024];
	snprintf(path, sizeof path, "%s/cases/lathe-paper.yaml", root);
	struct pipeline p;
	struct vr_diag d = {0};
	struct vr_ref_result *rr = NULL;
	CHECK(pipeline_run(path, &p, &d) == VR_OK, "%s", d.msg);
	CHECK(vr_reference_compare(&p.r, &rr, &d) == VR_OK && rr, "%s", d.msg);
	if (!rr)
		return;
	const struct vr_case *c = p.c;
	/* frequencies: all six as printed */
	for (size_t k = 0; k < 6; k++) {
		const struct vr_ref_row *v = find(rr, VR_Q_NATURAL_FREQUENCY, false, k, NULL, c);
		CHECK(v && v->status == VR_REF_OK, "frequency %zu ok", k + 1);
	}
	/* modes 1 and 6: ok up to sign, but the -0.589 misprint */
	static const char *const dofs[] = {"headstock", "toolpost", "tailstock", "bed", "leg_left", "leg_right"};
	for (size_t j = 0; j < 6; j++) {
		const struct vr_ref_row *v1 = find(rr, VR_Q_MODE_SHAPE, false, 0, dofs[j], c);
		const struct vr_ref_row *v6 = find(rr, VR_Q_MODE_SHAPE, false, 5, dofs[j], c);
		CHECK(v6 && v6->status == VR_REF_OK && strstr(note_of(c, v6), "sign"), "mode 6 %s ok up to sign",
		      dofs[j]);
		if (j == 0) {
			CHECK(v1 && v1->status == VR_REF_MISMATCH && (v1->why & VR_WHY_MISPRINT) &&
				      strstr(note_of(c, v1), "misprint of −0.0589"),
			      "-0.589 flagged as a misprint of -0.0589: %s", note_of(c, v1));
		} else {
			CHECK(v1 && v1->status == VR_REF_OK, "mode 1 %s ok up to sign", dofs[j]);
		}
		for (size_t k = 1; k < 5; k++) {
			const struct vr_ref_row *v = find(rr, VR_Q_MODE_SHAPE, false, k, dofs[j], c);
			CHECK(v && v->status == VR_REF_NOT_COMPARABLE && strstr(note_of(c, v), "degenerate modes 2–5"),
			      "mode %zu %s not comparable", k + 1, dofs[j]);
		}
	}
	for (int q = VR_Q_MODAL_FORCE; q <= VR_Q_MODAL_AMPLITUDE; q++) {
		const struct vr_ref_row *a = find(rr, (enum vr_quantity)q, false, 0, NULL, c);
		const struct vr_ref_row *b = find(rr, (enum vr_quantity)q, false, 5, NULL, c);
		CHECK(a && a->status == VR_REF_OK && b && b->status == VR_REF_OK, "%s modes 1 and 6 ok",
		      vr_quantity_name((enum vr_quantity)q));
		for (size_t k = 1; k < 5; k++) {
			const struct vr_ref_row *v = find(rr, (enum vr_quantity)q, false, k, NULL, c);
			CHECK(v && v->status == VR_REF_NOT_COMPARABLE, "%s mode %zu not comparable singly",
			      vr_quantity_name((enum vr_quantity)q), k + 1);
		}
		const struct vr_ref_row *g = find(rr, (enum vr_quantity)q, true, 1, NULL, c);
		CHECK(g && g->status == VR_REF_OK && g->last == 4, "%s group invariant over modes 2-5 ok",
		      vr_quantity_name((enum vr_quantity)q));
	}
	/* Q3 = -0.04784 is -0.4784 misprinted: the invariant then agrees exactly */
	const struct vr_ref_row *gq = find(rr, VR_Q_MODAL_FORCE, true, 1, NULL, c);
	CHECK(gq && strstr(note_of(c, gq), "−0.4784"), "Q3 misprint named: %s", note_of(c, gq));
	/* the printed phases: mismatched, explained as degrees on the principal branch */
	for (size_t k = 0; k < 6; k++) {
		const struct vr_ref_row *v = find(rr, VR_Q_MODAL_PHASE, false, k, NULL, c);
		CHECK(v && v->status == VR_REF_MISMATCH && (v->why & VR_WHY_PHASE) &&
			      strstr(note_of(c, v), "in degrees on the principal branch"),
		      "phase %zu: %s", k + 1, note_of(c, v));
	}
	/* the other modal-matrix misprints, found through the group invariants */
	const struct vr_ref_row *g5 = find(rr, VR_Q_MODE_SHAPE, true, 1, "leg_left", c);
	CHECK(g5 && g5->status == VR_REF_MISMATCH && (g5->why & VR_WHY_ENTRY_MISPRINT) &&
		      strstr(note_of(c, g5), "0.0586"),
	      "0.586 -> 0.0586: %s", note_of(c, g5));
	const struct vr_ref_row *g1 = find(rr, VR_Q_MODE_SHAPE, true, 1, "headstock", c);
	CHECK(g1 && g1->status == VR_REF_OK, "headstock group invariant ok");
	CHECK(rr->count[VR_REF_OK] + rr->count[VR_REF_MISMATCH] + rr->count[VR_REF_NOT_COMPARABLE] == rr->nrows,
	      "counts add up");
	vr_ref_result_free(rr);
	pipeline_free(&p);

	snprintf(path, sizeof path, "%s/cases/lathe.yaml", root);
	CHECK(pipeline_run(path, &p, &d) == VR_OK, "%s", d.msg);
	CHECK(vr_reference_compare(&p.r, &rr, &d) == VR_OK && rr, "%s", d.msg);
	if (!rr)
		return;
	size_t mism = 0;
	for (size_t i = 0; i < rr->nrows; i++) {
		const struct vr_ref_row *v = &rr->rows[i];
		if (v->quantity == VR_Q_STIFFNESS) {
			bool k44 = v->row == 3 && v->col == 3;
			CHECK(k44 ? v->status == VR_REF_MISMATCH && (v->why & VR_WHY_SPRING_SUM) && v->computed == 14e5
				  : v->status == VR_REF_OK,
			      "K(%zu,%zu): %s %s", v->row + 1, v->col + 1, vr_ref_status_name(v->status),
			      note_of(c, v));
			mism += v->status == VR_REF_MISMATCH;
		}
	}
	CHECK(mism == 1, "exactly one stiffness entry differs (%zu)", mism);
	vr_ref_result_free(rr);
	pipeline_free(&p);
}

/* A 1-DOF case with references that are exact, in degrees, signed, or ×10. */
static void test_synthetic(void)
{
	const char *yaml = "title: one mass\n"
			   "masses: [{name: m, mass: 2}]\n"
			   "springs: [{between: [m, ground], stiffness: 800}]\n"
			   "damping: {ratio: 0.1}\n"
			   "excitation: {omega: 30, forces: [{at: m, amplitude: 3}]}\n"
			   "reference:\n"
			   "  values:\n"
			   "    - {quantity: natural_frequency, mode: 1, value: 20}\n"
			   "    - {quantity: frequency_hz, mode: 1, value: 3.183099}\n"
			   "    - {quantity: mode_shape, mode: 1, dof: m, value: -0.7071068}\n"
			   "    - {quantity: amplitude, dof: m, value: 2.9172e-3}\n"
			   "    - {quantity: phase, dof: m, value: 2.9061}\n"
			   "    - {quantity: phase, dof: m, value: 166.5}\n"
			   "    - {quantity: mass, row: 1, col: 1, value: 2}\n"
			   "    - {quantity: stiffness, row: 1, col: 1, value: 8000}\n";
	struct vr_diag d = {0};
	struct vr_case *c = NULL;
	CHECK(vr_caseload_bytes("synthetic.yaml", (const unsigned char *)yaml, strlen(yaml), &c, &d) == VR_OK, "%s",
	      d.msg);
	if (!c)
		return;
	struct vr_model *model = NULL;
	struct vr_modal *m = NULL;
	struct vr_harmonic *h = NULL;
	struct vr_ref_result *rr = NULL;
	CHECK(vr_model_assemble(c, &model, &d) == VR_OK && vr_modal_solve(1, model->M, model->K, &m, &d) == VR_OK &&
		      vr_response_harmonic(1, model->M, model->K, NULL, m, c->zeta, c->force_re, c->force_im, c->omega,
					   &h, &d) == VR_OK,
	      "%s", d.msg);
	struct vr_results r = {.c = c, .model = model, .modes = m, .h = h};
	CHECK(vr_reference_compare(&r, &rr, &d) == VR_OK && rr && rr->nrows == 8, "%s", d.msg);
	if (rr) {
		/* r = 1.5: A = F/k / sqrt((1-r^2)^2 + (2 zeta r)^2) = 3/800/1.28550 = 2.9172e-3,
		 * lag atan2(0.3, -1.25) = 2.9061 rad = 166.50 degrees */
		static const enum vr_ref_status want[8] = {VR_REF_OK, VR_REF_OK,       VR_REF_OK, VR_REF_OK,
							   VR_REF_OK, VR_REF_MISMATCH, VR_REF_OK, VR_REF_MISMATCH};
		for (size_t i = 0; i < 8; i++)
			CHECK(rr->rows[i].status == want[i], "synthetic row %zu (%s %s): %s, %s", i,
			      vr_quantity_name(rr->rows[i].quantity), rr->rows[i].item,
			      vr_ref_status_name(rr->rows[i].status), note_of(c, &rr->rows[i]));
		CHECK(strstr(note_of(c, &rr->rows[2]), "sign") != NULL, "negative mode shape ok up to sign");
		CHECK((rr->rows[5].why & VR_WHY_PHASE) && rr->rows[5].way == VR_PHASE_DEGREES,
		      "phase in degrees explained: %s", note_of(c, &rr->rows[5]));
		/* the whole note, as results.json and the report's footnote carry it */
		CHECK(!strcmp(note_of(c, &rr->rows[5]),
			      "printed 166.5 is the computed lag, 166.5°, in degrees (0.0026 % off)"),
		      "phase note: %s", note_of(c, &rr->rows[5]));
		CHECK((rr->rows[7].why & VR_WHY_MISPRINT) && rr->rows[7].exponent == 1,
		      "×10 stiffness is a misprint: %s", note_of(c, &rr->rows[7]));
	}
	vr_ref_result_free(rr);
	vr_harmonic_free(h);
	vr_modal_free(m);
	vr_model_free(model);
	vr_case_free(c);
}

/* The errata section is worded from the reason codes alone: pinned on the
 * paper case, whose printed values hold every kind of erratum. */
static void test_errata(const char *root)
{
	char path[1024];
	snprintf(path, sizeof path, "%s/cases/lathe-paper.yaml", root);
	struct pipeline p;
	struct vr_diag d = {0};
	CHECK(pipeline_run(path, &p, &d) == VR_OK && p.run->ref, "%s", d.msg);
	if (!p.run || !p.run->ref)
		return;
	static const char *const want[] = {
		"• mode_shape, mode 1, headstock: printed −0.589 is 10× the computed value: a decimal misprint of "
		"−0.0589.",
		"• modal_force, mode 1: the printed sign contradicts the printed mode shape (value ok up to sign).",
		"• modal_amplitude, mode 1: the printed sign contradicts the printed mode shape (value ok up to sign).",
		"• The printed modal phase values (modes 1–6) are the lags in degrees on the principal branch (atan "
		"instead of atan2), not radians in [0, π] as the formula φ = atan2(2ζr, 1 − r²) gives; taken literally "
		"as radians they put the response out of phase. See notes.",
		"• modal_force, modes 2–5, √ΣQ²: within tolerance, but reading the printed −0.04784 (mode 3) as "
		"−0.4784 "
		"makes it agree to 2.8×10⁻⁷: a likely decimal misprint.",
		"• mode_shape, modes 2–5, tailstock, √Σφ²: group invariant does not agree; reading the printed −0.0062 "
		"(mode 3) as −0.062 makes it agree to 0.0012: a likely decimal misprint.",
		"• mode_shape, modes 2–5, leg_left, √Σφ²: group invariant does not agree; reading the printed 0.586 "
		"(mode 5) as 0.0586 makes it agree to 5.7×10⁻⁴: a likely decimal misprint.",
		"• mode_shape, modes 2–5, leg_right, √Σφ²: group invariant does not agree; reading the printed 0.545 "
		"(mode 4) as 0.0545 makes it agree to 2.6×10⁻⁴: a likely decimal misprint.",
	};
	const struct vr_ref_result *rr = p.run->ref;
	size_t k = 0;
	for (size_t i = 0; i < rr->nrows; i++) {
		char buf[2000];
		if (!vr_text_erratum(p.c, rr, i, buf, sizeof buf))
			continue;
		CHECK(k < 8 && !strcmp(buf, want[k]), "erratum %zu: %s", k + 1, buf);
		k++;
	}
	CHECK(k == 8, "8 errata (%zu)", k);
	/* the same reason, another quantity: a phase read in degrees (no branch) */
	struct vr_ref_row row = rr->rows[0];
	row.quantity = VR_Q_PHASE;
	row.why = VR_WHY_PHASE;
	row.way = VR_PHASE_DEGREES_LEAD;
	snprintf(row.item, sizeof row.item, "bed");
	struct vr_ref_result one = {&row, 1, {0}};
	char buf[2000];
	CHECK(vr_text_erratum(p.c, &one, 0, buf, sizeof buf) &&
		      strstr(buf, "The printed phase values (bed) are the lags in "
				  "degrees, not radians"),
	      "a lead in degrees: %s", buf);
	pipeline_free(&p);
	vr_diag_free(&d);
}

int main(int argc, char **argv)
{
	test_paper(argc > 1 ? argv[1] : ".");
	test_synthetic();
	test_errata(argc > 1 ? argv[1] : ".");
	return check_summary("reference");
}
