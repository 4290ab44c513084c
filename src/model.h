/* model — assemble the mass, stiffness and damping matrices of a case.
 *
 * Input: a validated struct vr_case.  Output: struct vr_model with dense,
 * symmetric n*n matrices (row- and column-major coincide).  Topology cases are
 * assembled spring by spring (parallel springs add); matrix cases hand their
 * matrices over (held once, however large), checked for symmetry (then
 * symmetrised exactly), and M is checked to be
 * positive definite and C positive semidefinite.  Errors point at the case
 * node that caused them.  The model holds only physical dampers: modal
 * damping needs the modes and is added by the response stage.
 */
#ifndef VR_MODEL_H
#define VR_MODEL_H

#include <stdbool.h>
#include <stddef.h>

#include "case.h"
#include "diag.h"

#define VR_SYMMETRY_TOL 1e-9 /* relative asymmetry accepted (and removed) */

struct vr_model {
	size_t n;	       /* degrees of freedom */
	double *M;	       /* n*n mass matrix, kg */
	double *K;	       /* n*n stiffness matrix, N/m */
	double *C;	       /* n*n physical damping matrix, N s/m, or NULL: no dashpots */
	bool physical_damping; /* C has a non-zero entry */
	double symmetry;       /* largest relative asymmetry of M, K, C as given */
	double mass_condition; /* 1-norm condition estimate of M (dpocon) */
	double *f_re, *f_im;   /* n total force phasors, N: the case's forces plus the
				* base motion through the grounded springs and dampers */
	double *k_ground;      /* n stiffness to the floor at each DOF, N/m */
	double *c_ground;      /* n physical damping to the floor, N s/m */
};

#define VR_ILL_CONDITIONED 1e10 /* a mass matrix worse than this is warned about */
#define VR_NEAR_RESONANCE  0.02 /* forcing this close to a natural frequency is warned about */

/* Build the matrices of c.  *out owns a new model (vr_model_free); a matrix
 * case's c->M, c->K and c->C move into it (they are NULL afterwards). */
enum vr_status vr_model_assemble(struct vr_case *c, struct vr_model **out, struct vr_diag *d);

/* The total force phasors at forcing frequency w (rad/s): the applied forces
 * plus, for floor motion, (k_ground + i w c_ground) y.  f_re/f_im hold them
 * at the case's own speed. */
void vr_model_forces_at(const struct vr_model *m, const struct vr_case *c, double w, double *fr, double *fi);

void vr_model_free(struct vr_model *m);

/* Adds an element of value v between DOFs a and b (either may be VR_GROUND)
 * of a row-major N x N matrix: the way springs and dampers enter K and C. */
void vr_model_stamp(double *A, size_t N, size_t a, size_t b, double v);

/* Largest |A_ij - A_ji| relative to the largest |A_ij| (0 for a zero matrix). */
double vr_model_asymmetry(size_t n, const double *A);

#endif
