/* transient — the start-up from rest or from a given state, or a free
 * vibration, as a time history.
 *
 * Input: plain matrices, the modes and modal damping, the force phasors and
 * the steady state they lead to, per forcing order (or none), the initial
 * state (or rest).  Output: the held DOFs' histories, every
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

/* Start-up from rest: the forcing (every order's F sin(w t + ...)) switches
 * on at t = 0.
 * With proportional damping each mode is solved exactly; otherwise the full
 * system is integrated (Newmark, average acceleration, with a step of at most
 * 1/40 of the shortest period involved) — in modal coordinates when every
 * mode is known and the dashpots are a few directions, O(N p) a step, else
 * over the n x n matrices — at t = k * duration / (samples - 1); every
 * sample goes to rows, the held DOFs stay in x. */
struct vr_transient {
	size_t n, samples;
	double duration; /* s */
	bool exact;	 /* a closed form: the real modes' (proportional damping) or the state space's (else Newmark) */
	bool state;	 /* the closed form of the state-space modes (dashpots, n <= VR_STATE_MAX) */
	bool modal;	 /* Newmark in modal coordinates, the dashpots as a few directions (else physical) */
	bool forced;	 /* a forcing drives it (else a free vibration) */
	bool from_rest;	 /* it starts at rest (else from the given state) */
	size_t nkeep, *keep; /* the DOFs held (vr_sweep_keep) */
	double *x;	     /* samples*nkeep: x[k*nkeep + i] is DOF keep[i], m */
	double *peak;	     /* n largest |x_j| over the run, m */
	double *settle;	     /* n time after which |x_j - steady| stays below 5 % of the steady
			      * peak (free: |x_j| below 5 % of its peak), s */
	double step;	     /* Newmark's step, s (0 for the exact form) */
	double error;	     /* its estimated error relative to the peak (vr_transient_step; 0: exact) */
};

/* Newmark's accuracy: the average-acceleration rule is exact in amplitude
 * and lengthens each period by (w h)^2 / 12, so over a history of
 * duration D the phase of its fastest content w drifts by
 * e = w D (w h)^2 / 12 radians, which is the error relative to the peak.
 * The step is chosen for e <= VR_TRANSIENT_TOL, each sample interval cut
 * into whole steps; where that would take more than max_steps steps, the
 * step is the largest that max_steps allows and *err says what it costs.
 * Never fewer than 40 steps a period of w.  Returns the step, *sub the
 * steps per sample interval. */
#define VR_TRANSIENT_TOL 1e-6
#define VR_STATE_MAX	 400  /* dashpots: the state-space closed form up to this many DOFs, O((2n)^3) */
#define VR_NEWMARK_FLOPS 2e10 /* a history's Newmark work: above it, the step's error is reported instead */
double vr_transient_step(double w, double duration, size_t samples, double max_steps, size_t *sub, double *err);

/* Where a history starts: displacements (m) and velocities (m/s), n each;
 * either NULL: 0. */
struct vr_start {
	const double *x0, *v0;
};

/* What drives a history: the running speed's steady state h and the force
 * phasors f_re + i f_im behind it, and nh other forcing orders, each a
 * steady state hs[k] at its own frequency with its force phasors hf[k]
 * (2n values: real parts, then imaginary).  The forcing is their sum;
 * each order's particular solution is its own steady state.  peak: each
 * DOF's largest |x| of the steady sum (vr_harmonic_peaks), which settling
 * is judged against when nh > 0; with one order the amplitude is the peak. */
struct vr_drive {
	const struct vr_harmonic *h;
	const double *f_re, *f_im;
	size_t nh;
	const struct vr_harmonic *const *hs;
	const double *const *hf;
	const double *peak;
};

/* drive NULL: no forcing, a free vibration from start; start NULL: from
 * rest; dp: the dashpots' factor (vr_sweep_dashpots) when C is given, or
 * NULL to have it worked out here. */
/* How a history is found: Newmark (0: what `false` asked before), the
 * real modes' closed form for proportional damping (1), or, with
 * dashpots, the state-space modes' closed form up to VR_STATE_MAX DOFs
 * with every mode known, Newmark where those modes are defective. */
enum vr_transient_method { VR_TRANSIENT_NEWMARK, VR_TRANSIENT_MODAL, VR_TRANSIENT_STATE };

enum vr_status vr_transient_run(size_t n, const double *M, const double *K, const double *C,
				const struct vr_dashpots *dp, const struct vr_modal *modes, const double *zeta,
				const struct vr_drive *drive, const struct vr_start *start, double duration,
				size_t samples, enum vr_transient_method method, const struct vr_rows *rows,
				struct vr_transient **out, struct vr_diag *d);
void vr_transient_free(struct vr_transient *t);

#endif
