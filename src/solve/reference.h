/* reference — compare computed results with values a source printed.
 *
 * Input: the finished results and the case's reference block.  Output: one
 * row per printed value (plus derived rows for degenerate groups) with the
 * expected and computed value, the relative error, a status and reason codes
 * with their numbers: compared up to a mode's sign; not comparable inside a
 * degenerate group (whose basis-independent invariants are compared
 * instead); a phase that only matches after a unit or branch change; a value
 * that is a power of ten off (a misprint).  Only what is comparable is
 * compared.  No English: refnote.c words the reasons.  Nothing is printed or
 * written here.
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

/* Why a row compares as it does: bits, since one row can carry several (a
 * modal force compared up to its mode's sign whose printed sign also
 * contradicts the printed mode shape).  The numbers behind each are in the
 * row; refnote.c words them, for results.json and the report alike. */
enum vr_ref_why {
	VR_WHY_SIGN = 1u << 0,		 /* compared up to the sign of the row's mode */
	VR_WHY_CONTRADICTS = 1u << 1,	 /* the printed sign of Q or q contradicts the printed mode shape */
	VR_WHY_DEGENERATE = 1u << 2,	 /* a single value inside degenerate modes first..last: not comparable */
	VR_WHY_INVARIANT = 1u << 3,	 /* a group row: a basis-independent invariant of first..last */
	VR_WHY_PHASE = 1u << 4,		 /* a phase that agrees once read the `way` way (converted, off) */
	VR_WHY_MISPRINT = 1u << 5,	 /* the printed value is 10^exponent x ours: it reads as `corrected` */
	VR_WHY_ENTRY_MISPRINT = 1u << 6, /* a group invariant agrees (to entry_error) once the printed entry of
					  * entry_mode, entry_value, is read as `corrected`: a likely misprint */
	VR_WHY_SPRING_SUM = 1u << 7,	 /* a printed K(i,i) equal to the sum of all springs (spring_all);
					  * those attached to DOF i sum to spring_own */
};

/* How a printed phase went wrong: the six readings tried, in that order. */
enum vr_phase_way {
	VR_PHASE_DEGREES,	      /* degrees for radians */
	VR_PHASE_BRANCH,	      /* the principal branch: atan instead of atan2 */
	VR_PHASE_DEGREES_BRANCH,      /* both */
	VR_PHASE_LEAD,		      /* the sign of a lead instead of a lag */
	VR_PHASE_DEGREES_LEAD,	      /* degrees, and a lead */
	VR_PHASE_DEGREES_BRANCH_LEAD, /* all three */
	VR_PHASE_WAYS
};

struct vr_ref_row {
	enum vr_quantity quantity;
	const struct vr_refvalue *src; /* the printed value, NULL for a group row */
	bool has_mode, has_dof, has_rc, group;
	size_t mode, dof, row, col; /* 0-based */
	size_t first, last;	    /* a group's modes, 0-based inclusive (group rows, VR_WHY_DEGENERATE) */
	double expected;	    /* as printed */
	double computed;	    /* ours, sign-matched where that applies */
	double rel_error;	    /* |e - c| / |c|; negative when not comparable */
	double tolerance;
	double floor; /* errors are relative to max(|c|, floor) */
	enum vr_ref_status status;
	unsigned why;		       /* VR_WHY_* bits, 0 when the value needs no explanation */
	enum vr_phase_way way;	       /* VR_WHY_PHASE: the reading that agrees */
	double converted;	       /* VR_WHY_PHASE: ours in that reading's unit (rad or degrees) */
	double off;		       /* VR_WHY_PHASE: the remaining relative difference */
	int exponent;		       /* VR_WHY_MISPRINT: printed = 10^exponent x ours */
	double corrected;	       /* VR_WHY_MISPRINT, VR_WHY_ENTRY_MISPRINT: the value read right */
	size_t entry_mode;	       /* VR_WHY_ENTRY_MISPRINT: the misprinted entry's mode, 0-based */
	double entry_value;	       /* VR_WHY_ENTRY_MISPRINT: that entry as printed */
	double entry_error;	       /* VR_WHY_ENTRY_MISPRINT: the invariant's error once corrected */
	double spring_all, spring_own; /* VR_WHY_SPRING_SUM, N/m */
	char item[96];		       /* "mode 1", "mode 1, headstock", "K(4,4)", "modes 2–5" */
};

struct vr_ref_result {
	struct vr_ref_row *rows;
	size_t nrows;
	size_t count[3]; /* per enum vr_ref_status */
};

/* Compare r against r->c->ref.  *out is NULL when the case has no values. */
enum vr_status vr_reference_compare(const struct vr_results *r, struct vr_ref_result **out, struct vr_diag *d);
void vr_ref_result_free(struct vr_ref_result *res);

const char *vr_ref_status_name(enum vr_ref_status s);

/* The response "as the source printed it": its q_i0 and phi_i (and its modal
 * matrix when every entry is given, else ours in phi).  Returns false when
 * the reference lacks a modal amplitude or phase for some mode. */
bool vr_reference_overlay(const struct vr_case *c, const double *phi_ours, double *amp, double *phase, double *phi);

#endif
