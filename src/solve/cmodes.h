/* cmodes — the damped (complex) modes of the full damping, from the
 * state-space eigenproblem.
 *
 * Input: plain n x n M, K and the total damping C (dashpots plus the modal
 * damping as a matrix).  Output: the underdamped modes as pole pairs
 * lambda = -zeta w_n +- i w_d, sorted by w_n, each with its displacement
 * shape (normalised so that its largest component is 1 + 0i), and apart
 * from them the overdamped (real) roots.  For proportional damping these
 * are w_i sqrt(1 - zeta_i^2) and zeta_i of the real modes; with
 * non-proportional dashpots they are what the real modes cannot give.
 * Dense: O((2n)^3).  Nothing is printed.
 */
#ifndef VR_CMODES_H
#define VR_CMODES_H

#include <stddef.h>

#include "diag.h"

struct vr_cmode {
	double omega_n;		     /* undamped natural frequency |lambda|, rad/s */
	double omega_d;		     /* damped natural frequency Im lambda, rad/s */
	double zeta;		     /* -Re lambda / |lambda| */
	double *shape_re, *shape_im; /* n each (into one block owned by the set) */
};

struct vr_cmodes {
	size_t n, count;    /* count underdamped modes */
	struct vr_cmode *m; /* count, by omega_n */
	double *overdamped; /* noverdamped real roots (1/s, negative), ascending */
	size_t noverdamped;
	size_t rigid;  /* roots at 0 (rigid-body motion), not listed */
	double *block; /* the shapes */
};

enum vr_status vr_cmodes_solve(size_t n, const double *M, const double *K, const double *C, struct vr_cmodes **out,
			       struct vr_diag *d);
void vr_cmodes_free(struct vr_cmodes *cm);

/* The state matrix [0 I; -M^-1 K  -M^-1 C] of y = (x, x'), column-major
 * 2n x 2n into A, M^-1 K and M^-1 C by one Cholesky factorisation of M.
 * VR_E_INTERNAL when M is not positive definite, VR_E_NOMEM. */
enum vr_status vr_cmodes_state(size_t n, const double *M, const double *K, const double *C, double *A,
			       struct vr_diag *d);

#endif
