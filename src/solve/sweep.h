/* sweep — the steady state over many forcing frequencies.
 *
 * Input: plain matrices, the modes and modal damping, what drives the
 * machine at any frequency (applied forces and floor motion), a frequency
 * grid.  Output: amplitudes and lags of the held DOFs at every point, every
 * row handed to a sink (the CSV) as it is computed, and the sweep's own
 * checks.  By the exact complex solve (one workspace for all points) with
 * modal superposition as a cross-check, or by modal superposition alone
 * (vr_response_direct).  Knows nothing of files or drawing.
 */
#ifndef VR_SWEEP_H
#define VR_SWEEP_H

#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "modal.h"
#include "response.h"

/* Where a sweep or a history hands each row as it is computed, so that a
 * long one is written out without being held: x is the frequency (rad/s) or
 * the time (s), v and w hold n values each (w: the lags, or NULL). */
struct vr_rows {
	enum vr_status (*row)(void *ctx, double x, const double *v, const double *w, struct vr_diag *d);
	void *ctx;
};

/* The memory budget for long outputs: a sweep or a history holds every DOF
 * while rows * n stays within VR_HOLD_VALUES values per array (2 MiB), and
 * beyond that only the VR_KEEP largest responders at the operating point,
 * which is what the figures draw and results.json repeats; every row still
 * goes to the vr_rows sink (the CSV). */
#define VR_HOLD_VALUES (1u << 18)
#define VR_KEEP	       12

/* The DOFs held for `rows` rows (ascending DOF indices into keep, n slots);
 * returns their count.  h NULL: all. */
size_t vr_sweep_keep(const struct vr_harmonic *h, size_t n, size_t rows, size_t *keep);

/* Whether DOF j is among the held ones, and where (*at).  A figure asks
 * for the largest responders, which are always held; anything else may not
 * be, and must be told so rather than given another DOF's values. */
bool vr_sweep_held(const size_t *keep, size_t nkeep, size_t j, size_t *at);

/* How a sweep found its points.  Every point is a modal sum when every mode
 * is known: exact for modal damping, and with dashpots exact too, their few
 * directions added per point by the Woodbury identity (C_p = U diag(c) U^T
 * of rank p: a p x p solve where the direct solve is n x n).  The direct
 * complex solve at every point remains for dashpots of high rank or with
 * the lowest modes only. */
enum vr_sweep_method {
	VR_SWEEP_MODAL,	   /* the modal sum (with the lowest modes only: the residual says how far) */
	VR_SWEEP_DASHPOTS, /* the modal sum with the dashpots' low-rank correction */
	VR_SWEEP_DIRECT,   /* (K - w^2 M + i w C) X = F solved at every point */
};

/* Steady state over many forcing frequencies. */
struct vr_sweep {
	size_t n, npts;
	size_t nkeep, *keep; /* the DOFs held: amp[p*nkeep + i] is DOF keep[i] */
	double *omega;	     /* npts forcing frequencies, rad/s */
	double *amp;	     /* npts*nkeep, m */
	double *phase;	     /* npts*nkeep lags, rad */
	enum vr_sweep_method method;
	size_t rank;  /* VR_SWEEP_DASHPOTS: the dashpots' rank p */
	size_t power; /* what amp holds: displacement (0), velocity (1, m/s), acceleration (2, m/s^2) */
	double *tf_amp,
		*tf_lag; /* npts: the force into the floor, N, and its lag (quantity transmitted_force), or NULL */
	size_t checked;	 /* points also solved directly (up to VR_DIRECT_MAX DOF; every one when direct) */
	double modal_difference; /* largest relative difference between the two at those points */
	double residual;	 /* largest |Z X - F| / |F| over 8 or more sampled points */
};

/* Told how far a long computation is; the caller decides whether to show it. */
struct vr_progress {
	void (*fn)(void *ctx, const char *what, size_t done, size_t total);
	void *ctx;
};

/* The dashpots C_p = U diag(c) U^T as p directions in modal coordinates,
 * W = Phi^T U (nm x p), eigenvalues of C_p within 1e-12 of the largest left
 * out.  p = 0 when there are none, when not every mode is known, or when
 * the rank is above n/2 (the correction would cost more than the direct
 * solve).  One eigen-solve of C_p, O(n^3), shared by every sweep. */
struct vr_dashpots {
	size_t p, nm;
	double *W, *c;
};
enum vr_status vr_sweep_dashpots(size_t n, const double *C, const struct vr_modal *modes, struct vr_dashpots *out,
				 struct vr_diag *d);
void vr_sweep_dashpots_free(struct vr_dashpots *dp);
/* The arithmetic of one sweep point beyond the modal sum: 0 without
 * dashpots, O(N p^2) with the correction, O(n^3) for the direct solve. */
double vr_sweep_point_flops(size_t n, const struct vr_modal *modes, const double *C, const struct vr_dashpots *dp);

/* dp: the dashpots' factor (vr_sweep_dashpots) when C is given, or NULL to
 * have it worked out for this call.  need (ascending, nneed of them, or
 * NULL): the DOFs rows->row reads; the others are formed only at the
 * points a check reads (the residual, the direct solve) and are 0 in the
 * rows otherwise.  Ignored unless it takes in every held DOF. */
enum vr_status vr_sweep_run(size_t n, const double *M, const double *K, const double *C, const struct vr_dashpots *dp,
			    const struct vr_modal *modes, const double *zeta, const struct vr_forcing *f,
			    const double *omegas, size_t npts, const struct vr_harmonic *h, const size_t *need,
			    size_t nneed, const struct vr_rows *rows, const struct vr_progress *progress,
			    struct vr_sweep **out, struct vr_diag *d);
void vr_sweep_free(struct vr_sweep *s);

/* n amplitudes and lags at w, in place, as velocity (p = 1) or
 * acceleration (p = 2): each amplitude times w^p, each lag p quarter
 * periods less (velocity leads displacement); lag may be NULL. */
void vr_sweep_to_power(double w, size_t p, double *amp, double *lag, size_t n);

/* Frequency response functions H_kj(w) = X_k / F_j: a unit force at each
 * input j alone, read at each output k, over a sweep's frequencies, as
 * displacement (receptance), velocity (mobility, i w H) or acceleration
 * (accelerance, -w^2 H) per newton. */
struct vr_transfer {
	size_t nin, nout, npts, power;
	size_t in[8], out[8]; /* DOFs */
	const double *omega;  /* npts, rad/s: the sweep's (not owned) */
	double *amp, *lag;    /* [p (nin nout) + i nout + o]: |H| (m/N, m/(N s), m/(N s^2)) and its lag, rad */
};
void vr_transfer_free(struct vr_transfer *t);

/* H_kj at the npts frequencies omegas (kept by reference): one sweep of a
 * unit force at each of the nin inputs (at most 8) alone, every output
 * read off each row; power 0, 1 or 2 for receptance, mobility or
 * accelerance.  C, dp, h as for vr_sweep_run. */
enum vr_status vr_sweep_transfer(size_t n, const double *M, const double *K, const double *C,
				 const struct vr_dashpots *dp, const struct vr_modal *modes, const double *zeta,
				 const double *omegas, size_t npts, const struct vr_harmonic *h, const size_t *in,
				 size_t nin, const size_t *out, size_t nout, size_t power,
				 const struct vr_progress *progress, struct vr_transfer **result, struct vr_diag *d);

#endif
