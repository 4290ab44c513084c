/* modal — natural frequencies and mass-normalised mode shapes.
 *
 * Solves K phi = lambda M phi for dense symmetric K >= 0 and M > 0 given as
 * plain n*n arrays: reduction to standard form in M's and K's own storage,
 * then divide and conquer (dsyevd) for every mode of a mid-sized model or
 * MRRR (dsyevr) for large ones and for the lowest few.  Returns the modes in
 * ascending order with a deterministic sign, the rigid-body count, the
 * degenerate groups (each given a canonical basis that depends on the
 * subspace alone, so every LAPACK gives the same shapes) and the residual
 * checks; with the lowest modes only, optionally the residual vectors that
 * stand in for the rest.  The solver reports its residuals; it does not
 * judge them.  It never reads files and owns nothing but its result.
 */
#ifndef VR_MODAL_H
#define VR_MODAL_H

#include <stddef.h>

#include "diag.h"

#define VR_RIGID_TOL	  1e-10 /* |lambda| <= tol * max lambda is a rigid-body mode */
#define VR_DEGENERATE_TOL 1e-8	/* relative gap in omega below which modes group */
#define VR_CHECK_MODES	  64	/* above this many modes the checks use a fixed sample */

#define VR_MODES_EXTRA 4    /* modes solved beyond a cut, to complete a group it splits */
#define VR_DC_MAX      1500 /* all modes up to this n: divide and conquer; above, MRRR (less memory) */

struct vr_modal {
	size_t n;	       /* degrees of freedom */
	size_t count;	       /* modes computed: n, or the lowest ones asked for */
	size_t basis;	       /* vectors the modal sums use: count, plus the residual vectors
				* of vr_modal_augment (phi, lambda and omega hold them after the
				* modes; they are not modes and are never reported as such) */
	double *lambda;	       /* count eigenvalues omega^2, ascending, rad^2/s^2; rigid = 0 */
	double *omega;	       /* count natural frequencies, rad/s */
	double *phi;	       /* count*n, phi[k*n + i] = DOF i of mode k, 1/sqrt(kg) */
	size_t rigid;	       /* number of rigid-body modes (they come first) */
	size_t *group;	       /* count: first mode of the degenerate group mode k belongs to */
	double orthonormality; /* max |Phi^T M Phi - I|, dimensionless */
	double residual;       /* max_k |K phi - lambda M phi| / ((|K| + |lambda| |M|) |phi|) */
	size_t checked;	       /* modes the two checks covered: all, or VR_CHECK_MODES of them */
};

/* Solve for all modes.  M and K are the solver's workspace while it runs
 * and are returned bit for bit when exactly symmetric (their lower triangles
 * hold the reduction; the upper ones are untouched), so a large model needs
 * no copy; others are copied.  Not for matrices another thread reads
 * meanwhile.  Errors: VR_E_DATA when M is
 * not positive definite or K is not positive semidefinite (message without a
 * location: the caller knows where the matrices came from), VR_E_INTERNAL when
 * LAPACK fails, VR_E_NOMEM.  *out owns a new result (vr_modal_free). */
enum vr_status vr_modal_solve(size_t n, double *M, double *K, struct vr_modal **out, struct vr_diag *d);

/* Solve for the lowest count modes only (all when count is 0 or >= n); a
 * degenerate group the cut would split is kept whole, so m->count may be a
 * little larger.  Same errors as vr_modal_solve. */
enum vr_status vr_modal_solve_lowest(size_t n, double *M, double *K, size_t count, struct vr_modal **out,
				     struct vr_diag *d);

/* With the lowest modes only, the static response to each load that those
 * modes miss: K^-1 f less its modal part, M-orthonormalised and turned by
 * Rayleigh-Ritz, appended as residual vectors (m->basis grows).  The modal
 * sums then reproduce each load's static deflection exactly and the
 * response below the first omitted mode closely (the mode-acceleration
 * idea).  Nothing is added with all modes, with rigid-body modes (K has no
 * inverse), or for a load the modes carry already.  K is worked in and
 * given back as in the solve.  Errors: VR_E_NOMEM. */
enum vr_status vr_modal_augment(struct vr_modal *m, double *M, double *K, const double *const *loads, size_t nloads,
				struct vr_diag *d);

void vr_modal_free(struct vr_modal *m);

/* The BLAS/LAPACK this process runs on, e.g. "OpenBLAS 0.3.21 ... , 2 threads",
 * into name (size bytes, cut if longer). */
void vr_modal_blas(char *name, size_t size);

/* Use one BLAS thread below VR_THREADS_FROM degrees of freedom and all of them
 * above (OpenBLAS only; a no-op elsewhere).  Call before solving a model,
 * and with 0 after it.  On the 2-core machine all threads gain nothing
 * below 1000 DOF (chains of 300 to 1000: the same solve time) and 7-25 %
 * on dense 1000-2000 DOF models. */
#define VR_THREADS_FROM 1000
void vr_modal_threads(size_t n);

/* Number of modes in the degenerate group that starts at mode k (1 when k is
 * alone or not the first of its group). */
size_t vr_modal_group_size(const struct vr_modal *m, size_t k);

/* Rayleigh damping C = alpha M + beta K as the modal ratios it gives,
 * zeta_k = alpha / (2 w_k) + beta w_k / 2 for the count modes of omega; the
 * rigid modes (the first rigid, w = 0) get 0: modal damping cannot hold
 * alpha's damping of rigid motion. */
void vr_modal_rayleigh(const double *omega, size_t count, size_t rigid, double alpha, double beta, double *zeta);

/* The alpha and beta that give ratio zi at wi and zj at wj (0 < wi < wj):
 * the two equations of vr_modal_rayleigh solved exactly. */
void vr_modal_rayleigh_fit(double wi, double wj, double zi, double zj, double *alpha, double *beta);

/* Modal damping matrix C_m = M Phi diag(2 zeta_k omega_k) Phi^T M (n*n, into C,
 * which is overwritten).  Returns VR_E_NOMEM only. */
enum vr_status vr_modal_damping(const struct vr_modal *m, const double *M, const double *zeta, double *C,
				struct vr_diag *d);

/* The total damping of a model with dashpots Cp (n*n, or NULL: none) and
 * modal damping ratios zeta: C = Cp + C_m, into C.  What a direct solve,
 * Newmark and the damped modes all work with. */
enum vr_status vr_modal_damping_total(const struct vr_modal *m, const double *M, const double *zeta, const double *Cp,
				      double *C, struct vr_diag *d);

#endif
