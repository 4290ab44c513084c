/* transient — the start-up from rest or from a given state, or a free
 * vibration, as a time history.
 *
 * Input: plain matrices, the modes and modal damping, the force phasors and
 * the steady state they lead to (or none), the initial state (or rest).  Output: the held DOFs' histories, every
 * DOF's peak and settling time, every sample handed to a sink (the CSV).
 * Exact per mode for proportional damping, Newmark otherwise.  Knows nothing
 * of files or drawing.
 */
#ifndef VR_TRANSIENT_H
#define VR_TRANSIENT_H

#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "modal.h"
#include "response.h"
#include "sweep.h"

/* Start-up from rest: the forcing F sin(w t + ...) switches on at t = 0.
 * With proportional damping each mode is solved exactly; otherwise the full
 * system is integrated (Newmark, average acceleration, with a step of at most
 * 1/40 of the shortest period involved), at t = k * duration / (samples - 1);
 * every sample goes to rows, the held DOFs stay in x. */
struct vr_transient {
	size_t n, samples;
	double duration;     /* s */
	bool exact;	     /* modal closed form (else Newmark) */
	bool forced;	     /* a forcing drives it (else a free vibration) */
	bool from_rest;	     /* it starts at rest (else from the given state) */
	size_t nkeep, *keep; /* the DOFs held (vr_sweep_keep) */
	double *x;	     /* samples*nkeep: x[k*nkeep + i] is DOF keep[i], m */
	double *peak;	     /* n largest |x_j| over the run, m */
	double *settle;	     /* n time after which |x_j - steady| stays below 5 % of A_j (free: |x_j|
			      * below 5 % of its peak), s */
};

/* Where a history starts: displacements (m) and velocities (m/s), n each;
 * either NULL: 0. */
struct vr_start {
	const double *x0, *v0;
};

/* steady NULL: no forcing (f_re and f_im are then ignored), a free
 * vibration from start; start NULL: from rest. */
enum vr_status vr_transient_run(size_t n, const double *M, const double *K, const double *C,
				const struct vr_modal *modes, const double *zeta, const double *f_re,
				const double *f_im, const struct vr_harmonic *steady, const struct vr_start *start,
				double duration, size_t samples, bool exact, const struct vr_rows *rows,
				struct vr_transient **out, struct vr_diag *d);
void vr_transient_free(struct vr_transient *t);

#endif
