/* response — steady-state harmonic response and its time histories.
 *
 * Input: plain matrices (M, K, physical C), the modes, modal damping ratios
 * and force phasors at one forcing frequency.  Two independent paths: the
 * paper's modal superposition (Q = Phi^T F, q_i = Q_i / (w_i^2 - w^2 + i w c_i))
 * and the exact complex solve (K - w^2 M + i w C) X = F with C = physical +
 * modal damping.  The exact one is the reported response; their difference is
 * reported too (round-off for proportional damping, the non-proportional
 * error otherwise).  Conventions: F_j(t) = Im(F_j e^{iwt}); the response is
 * x_j(t) = A_j sin(w t - phi_j), A_j >= 0, phi_j in (-pi, pi] a lag.
 */
#ifndef VR_RESPONSE_H
#define VR_RESPONSE_H

#include <complex.h>
#include <stdbool.h>
#include <stddef.h>

#include "case.h"
#include "diag.h"
#include "modal.h"
#include "model.h"

struct vr_harmonic {
	size_t n;
	double omega;          /* forcing frequency, rad/s */
	/* modal superposition, the paper's quantities */
	double *modal_force;   /* n signed Q_i0, N/sqrt(kg): Q_i = Q_i0 e^{i theta_i} */
	double *modal_force_phase; /* n theta_i in (-pi/2, pi/2], rad (0 for in-phase forces) */
	double *modal_amp;     /* n signed q_i0 = Q_i0 / |w_i^2 - w^2 + i w c_i|, m sqrt(kg) */
	double *modal_phase;   /* n lag phi_i in [0, pi], rad */
	double *modal_c;       /* n modal damping 2 zeta_i w_i + phi_i^T C phi_i, 1/s */
	/* exact complex solve */
	double *re, *im;       /* n response phasors X_j, m */
	double *amp;           /* n amplitudes A_j = |X_j|, m, 0-to-peak */
	double *phase;         /* n lags phi_j = -arg X_j in (-pi, pi], rad */
	double modal_difference; /* max_j |X_direct - X_modal| / max_j |X_direct| (0 when !direct) */
	bool direct;           /* solved directly (else modal superposition is the answer) */
	double residual;       /* |Z X - F| / |F| for the reported X */
	size_t count;          /* modes in the modal quantities (the modal arrays have n slots) */
	size_t largest;        /* DOF with the largest amplitude (first on ties) */
};

/* Modal superposition is exact when every mode is known and the damping is
 * modal (no dashpots), and costs O(n count) per frequency against the direct
 * solve's O(n^3); the direct solve stays the answer for dashpots and, as
 * an independent check of the modes, up to VR_DIRECT_MAX degrees of freedom.
 * With the lowest modes only, the modal sum leaves the others out: the
 * residual says by how much. */
#define VR_DIRECT_MAX 400
bool vr_response_direct(size_t n, const struct vr_modal *modes, const double *C);

/* The modal sums' damping per basis vector: c_k = 2 zeta_k w_k + phi_k^T C phi_k
 * (C may be NULL), into c (modes->basis values). */
enum vr_status vr_response_modal_c(size_t n, const double *C, const struct vr_modal *modes, const double *zeta,
				   double *c, struct vr_diag *d);

/* |Z(w) X - F| / |F| with Z = K - w^2 M + i w (C + modal damping), by
 * matrix-vector products only (O(n^2)). */
enum vr_status vr_response_residual(size_t n, const double *M, const double *K, const double *C,
				    const struct vr_modal *modes, const double *zeta, double w,
				    const double complex *X, const double complex *F, double *out, struct vr_diag *d);

/* Compute the steady state.  C may be NULL (no physical dampers); zeta has n
 * ratios in mode order.  VR_E_DATA when the forcing meets an undamped natural
 * frequency (message names the mode; no location), VR_E_INTERNAL, VR_E_NOMEM. */
enum vr_status vr_response_harmonic(size_t n, const double *M, const double *K, const double *C,
				    const struct vr_modal *modes, const double *zeta,
				    const double *f_re, const double *f_im, double omega,
				    struct vr_harmonic **out, struct vr_diag *d);

void vr_harmonic_free(struct vr_harmonic *h);

/* x[j] = A_j sin(w t - phi_j) for every DOF. */
void vr_harmonic_at(const struct vr_harmonic *h, double t, double *x);

/* The (at most) max DOFs with the largest amplitudes, largest first, ties
 * in DOF order, into idx; returns how many. */
size_t vr_response_largest(const struct vr_harmonic *h, size_t max, size_t *idx);

/* The same DOFs in DOF order. */
size_t vr_response_largest_in_order(const struct vr_harmonic *h, size_t max, size_t *idx);

/* Wrap an angle into (-pi, pi]. */
double vr_wrap_pi(double a);


struct vr_ref_result;
struct vr_measures;
struct vr_sweep;
struct vr_transient;

/* Everything computed for one case, as the drawing and writing stages read
 * it.  Borrowed pointers: main owns each piece. */
struct vr_results {
	const struct vr_case *c;
	const struct vr_model *model;
	const struct vr_modal *modes;
	const struct vr_harmonic *h;
	const struct vr_ref_result *ref; /* comparison with the case's reference, or NULL */
	const struct vr_sweep *frf;      /* frequency response, or NULL */
	const struct vr_sweep *speed;    /* run-up over motor speed, or NULL */
	const struct vr_transient *transient; /* start-up from rest, or NULL */
	const struct vr_measures *measures;   /* sensitivities and what-ifs, or NULL */
	double caughey;                  /* damping-model check (vr_response_caughey) */
};



/* ---- sweeps and transients (sweep.c) -------------------------------- */

/* What drives the machine at any frequency: applied force phasors plus, for
 * base excitation, the floor motion y through the grounded springs and
 * dampers, F_j(w) = f_j + (k_j + i w c_j) y. */
struct vr_forcing {
	const double *f_re, *f_im;  /* n applied force phasors, N */
	const double *k_ground;     /* n, N/m (NULL when no base motion) */
	const double *c_ground;     /* n, N s/m */
	double y_re, y_im;          /* floor displacement phasor, m */
};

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
#define VR_KEEP 12

/* The DOFs held for `rows` rows (ascending DOF indices into keep, n slots);
 * returns their count.  h NULL: all. */
size_t vr_response_keep(const struct vr_harmonic *h, size_t n, size_t rows, size_t *keep);

/* Where DOF j is among the held ones (0 if it is not: callers ask only for
 * the largest responders, which are always held). */
size_t vr_response_held(const size_t *keep, size_t nkeep, size_t j);

/* Steady state over many forcing frequencies, by the exact complex solve
 * (one workspace for all points) with modal superposition as a cross-check,
 * or by modal superposition alone (vr_response_direct). */
struct vr_sweep {
	size_t n, npts;
	size_t nkeep, *keep;      /* the DOFs held: amp[p*nkeep + i] is DOF keep[i] */
	double *omega;            /* npts forcing frequencies, rad/s */
	double *amp;              /* npts*nkeep, m */
	double *phase;            /* npts*nkeep lags, rad */
	bool direct;
	double modal_difference;  /* largest relative modal-vs-direct difference (direct only) */
	double residual;          /* largest |Z X - F| / |F| over 8 or more sampled points */
};

/* Told how far a long computation is; the caller decides whether to show it. */
struct vr_progress {
	void (*fn)(void *ctx, const char *what, size_t done, size_t total);
	void *ctx;
};

enum vr_status vr_response_sweep(size_t n, const double *M, const double *K, const double *C,
				 const struct vr_modal *modes, const double *zeta,
				 const struct vr_forcing *f, const double *omegas, size_t npts,
				 const struct vr_harmonic *h, const struct vr_rows *rows,
				 const struct vr_progress *progress, struct vr_sweep **out, struct vr_diag *d);
void vr_sweep_free(struct vr_sweep *s);

/* Start-up from rest: the forcing F sin(w t + ...) switches on at t = 0.
 * With proportional damping each mode is solved exactly; otherwise the full
 * system is integrated (Newmark, average acceleration, with a step of at most
 * 1/40 of the shortest period involved), at t = k * duration / (samples - 1);
 * every sample goes to rows, the held DOFs stay in x. */
struct vr_transient {
	size_t n, samples;
	double duration;          /* s */
	bool exact;               /* modal closed form (else Newmark) */
	size_t nkeep, *keep;      /* the DOFs held (vr_response_keep) */
	double *x;                /* samples*nkeep: x[k*nkeep + i] is DOF keep[i], m */
	double *peak;             /* n largest |x_j| over the run, m */
	double *settle;           /* n time after which |x_j - steady| stays below 5 % of A_j, s */
};

enum vr_status vr_response_transient(size_t n, const double *M, const double *K, const double *C,
				     const struct vr_modal *modes, const double *zeta,
				     const double *f_re, const double *f_im, const struct vr_harmonic *steady,
				     double duration, size_t samples, bool exact, const struct vr_rows *rows,
				     struct vr_transient **out, struct vr_diag *d);
void vr_transient_free(struct vr_transient *t);

/* Caughey's condition for classical modes: |K M^-1 C - C M^-1 K| relative to
 * |K M^-1 C|, for the physical dampers C (0 when C is NULL or zero). */
double vr_response_caughey(size_t n, const double *M, const double *K, const double *C);

#endif
