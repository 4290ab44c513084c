/* reference — compare computed results with values a source printed.
 *
 * Input: the finished results and the case's reference block.  Output: one
 * row per printed value (plus derived rows for degenerate groups) with the
 * expected and computed value, the relative error, a status and a note that
 * says why: compared up to a mode's sign; not comparable inside a degenerate
 * group (whose basis-independent invariants are compared instead); a phase
 * that only matches after a unit or branch change; a value that is a power
 * of ten off (a misprint).  Only what is comparable is compared.  Nothing is
 * printed or written here.
 */
#ifndef VR_REFERENCE_H
#define VR_REFERENCE_H

#include <stdbool.h>
#include <stddef.h>

#include "case.h"
#include "diag.h"
#include "response.h"

struct vr_results;

enum vr_ref_status {
	VR_REF_OK,
	VR_REF_MISMATCH,
	VR_REF_NOT_COMPARABLE,
};

/* What kind of explanation a mismatch got, so errata can be grouped. */
enum vr_ref_why {
	VR_WHY_NONE,
	VR_WHY_MISPRINT,     /* a power of ten off */
	VR_WHY_PHASE_UNITS,  /* degrees / principal branch / sign */
	VR_WHY_SPRING_SUM,   /* a diagonal stiffness that sums every spring */
};

struct vr_ref_row {
	enum vr_quantity quantity;
	const struct vr_refvalue *src; /* the printed value, NULL for a group row */
	bool has_mode, has_dof, has_rc, group;
	size_t mode, dof, row, col;    /* 0-based */
	size_t first, last;            /* a group row's modes, 0-based inclusive */
	double expected;               /* as printed */
	double computed;               /* ours, sign-matched where that applies */
	double rel_error;              /* |e - c| / |c|; negative when not comparable */
	double tolerance;
	double floor;                  /* errors are relative to max(|c|, floor) */
	enum vr_ref_status status;
	enum vr_ref_why why;
	char item[96];                 /* "mode 1", "mode 1, headstock", "K(4,4)", "modes 2–5" */
	char note[400];                /* plain-language explanation, "" when none */
};

struct vr_ref_result {
	struct vr_ref_row *rows;
	size_t nrows;
	size_t count[3]; /* per enum vr_ref_status */
};

/* Compare r against r->c->ref.  *out is NULL when the case has no values. */
enum vr_status vr_reference_compare(const struct vr_results *r, struct vr_ref_result **out,
				    struct vr_diag *d);
void vr_ref_result_free(struct vr_ref_result *res);

const char *vr_ref_status_name(enum vr_ref_status s);

/* The response "as the source printed it": its q_i0 and phi_i (and its modal
 * matrix when every entry is given, else ours in phi).  Returns false when
 * the reference lacks a modal amplitude or phase for some mode. */
bool vr_reference_overlay(const struct vr_case *c, const double *phi_ours, double *amp,
			  double *phase, double *phi);

#endif
