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
	double omega; /* forcing frequency, rad/s */
	/* modal superposition, the paper's quantities */
	double *modal_force;	   /* n signed Q_i0, N/sqrt(kg): Q_i = Q_i0 e^{i theta_i} */
	double *modal_force_phase; /* n theta_i in (-pi/2, pi/2], rad (0 for in-phase forces) */
	double *modal_amp;	   /* n signed q_i0 = Q_i0 / |w_i^2 - w^2 + i w c_i|, m sqrt(kg) */
	double *modal_phase;	   /* n lag phi_i in [0, pi], rad */
	double *modal_c;	   /* n modal damping 2 zeta_i w_i + phi_i^T C phi_i, 1/s */
	/* exact complex solve */
	double *re, *im;	 /* n response phasors X_j, m */
	double *amp;		 /* n amplitudes A_j = |X_j|, m, 0-to-peak */
	double *phase;		 /* n lags phi_j = -arg X_j in (-pi, pi], rad */
	double modal_difference; /* max_j |X_direct - X_modal| / max_j |X_direct| (0 when !direct) */
	bool direct;		 /* solved directly (else modal superposition is the answer) */
	double residual;	 /* |Z X - F| / |F| for the reported X */
	double backward;	 /* |Z X - F| / (|Z| |X| + |F|): the relative change of the data the reported
				  * X solves exactly (Frobenius norms; round-off ~1e-16 however large the residual) */
	size_t count;		 /* modes in the modal quantities (the modal arrays have n slots) */
	size_t largest;		 /* DOF with the largest amplitude (first on ties) */
};

/* Modal superposition is exact when every mode is known and the damping is
 * modal (no dashpots), and costs O(n count) per frequency against the direct
 * solve's O(n^3); the direct solve stays the answer for dashpots and, as
 * an independent check of the modes, up to VR_DIRECT_MAX degrees of freedom.
 * With the lowest modes only, the modal sum leaves the others out: the
 * residual says by how much. */
#define VR_DIRECT_MAX	  400
#define VR_RESIDUAL_LIMIT 1e-6	/* a steady state whose residual exceeds it is warned about */
#define VR_BACKWARD_LIMIT 1e-10 /* ... and, when its backward error does too, is not the model's answer */
bool vr_response_direct(size_t n, const struct vr_modal *modes, const double *C);

/* The modal sums' damping per basis vector: c_k = 2 zeta_k w_k + phi_k^T C phi_k
 * (C may be NULL), into c (modes->basis values). */
enum vr_status vr_response_modal_c(size_t n, const double *C, const struct vr_modal *modes, const double *zeta,
				   double *c, struct vr_diag *d);

/* |Z(w) X - F| / |F| with Z = K - w^2 M + i w (C + modal damping), by
 * matrix-vector products only (O(n^2)). */
enum vr_status vr_response_residual(size_t n, const double *M, const double *K, const double *C,
				    const struct vr_modal *modes, const double *zeta, double w, const double complex *X,
				    const double complex *F, double *out, struct vr_diag *d);

/* The same at npts frequencies w[p], X and F holding n values per point
 * one after the other, into out[p]: each matrix is read once for all. */
enum vr_status vr_response_residuals(size_t n, const double *M, const double *K, const double *C,
				     const struct vr_modal *modes, const double *zeta, size_t npts, const double *w,
				     const double complex *X, const double complex *F, double *out, struct vr_diag *d);

/* Compute the steady state.  C may be NULL (no physical dampers); zeta has n
 * ratios in mode order.  VR_E_DATA when the forcing meets an undamped natural
 * frequency (message names the mode; no location), VR_E_INTERNAL, VR_E_NOMEM. */
enum vr_status vr_response_harmonic(size_t n, const double *M, const double *K, const double *C,
				    const struct vr_modal *modes, const double *zeta, const double *f_re,
				    const double *f_im, double omega, struct vr_harmonic **out, struct vr_diag *d);

void vr_harmonic_free(struct vr_harmonic *h);

/* Modal and Rayleigh damping under floor motion act on the motion relative
 * to the supports' quasi-static displacement x_s = K^-1 g_k (the relative
 * coordinates of Chopra, Dynamics of Structures, sec. 9.4, and of the
 * seismic codes), not on absolute velocity: the floor then also pushes with
 * C_m x_s, added here to its damping push g_c (both complex: re, im arrays
 * of n).  C_m x_s = M Phi diag(2 zeta_k / w_k) Phi^T g_k over the elastic
 * basis vectors (phi_k^T K x_s = phi_k^T g_k = w_k^2 phi_k^T M x_s), so no
 * solve with K and nothing for rigid modes, which modal damping leaves
 * undamped.  Dashpots carry their own ends' motion and are not touched.
 * VR_E_NOMEM only. */
enum vr_status vr_response_floor_relative(size_t n, const double *M, const struct vr_modal *modes, const double *zeta,
					  const double *gk_re, const double *gk_im, double *gc_re, double *gc_im,
					  struct vr_diag *d);

/* x[j] = A_j sin(w t - phi_j) summed over h and the nh steady states of
 * other forcing orders (hs, each at its own frequency; nh at most
 * VR_MAX_ORDERS): the time history of several orders, at the rows DOFs only
 * (x[rows[i]]; rows NULL: the first nrows; the rest of x left alone). */
void vr_harmonic_rows_at(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, double t,
			 const size_t *rows, size_t nrows, double *x);

/* y[i] += a sin(w t_i) + b cos(w t_i) at t_i = t0 + i dt, i < ns: a
 * sinusoid along an evenly sampled trace.  The sine and cosine advance by a
 * rotation through w dt, taken afresh from libm every 64 samples, so a
 * long trace costs a few multiply-adds per sample (the rotation's round-off
 * stays below 1e-14 of the amplitude). */
void vr_sinusoid_add(double w, double a, double b, double t0, double dt, size_t ns, double *y);

/* DOF j of that sum at the ns instants t0 + i dt, into y. */
void vr_harmonic_dof_series(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, size_t j,
			    double t0, double dt, size_t ns, double *y);

/* Each DOF's largest |x(t)| of that sum, into peak (n), and (p2p not
 * NULL) its peak-to-peak max x - min x: over one period of the running
 * speed when every order is whole (the sum repeats then), else over
 * [t0, t1]; sampled at 64 points per period of the fastest order, each
 * extreme refined by a parabola through the best sample. */
void vr_harmonic_peaks(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, double t0,
		       double t1, double *peak, double *p2p);

/* The (at most) max DOFs with the largest amplitudes, largest first, ties
 * in DOF order, into idx; returns how many. */
size_t vr_response_largest(const struct vr_harmonic *h, size_t max, size_t *idx);

/* The same DOFs in DOF order. */
size_t vr_response_largest_in_order(const struct vr_harmonic *h, size_t max, size_t *idx);

/* Wrap an angle into (-pi, pi]. */
double vr_wrap_pi(double a);

/* Caughey's condition for classical modes: |K M^-1 C - C M^-1 K| relative to
 * |K M^-1 C|, for the physical dampers C (0 when C is NULL or zero). */
double vr_response_caughey(size_t n, const double *M, const double *K, const double *C);

#endif
