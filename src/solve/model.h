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
	double *k_ground;      /* n stiffness to the floor at each DOF (K's row sums), N/m */
	double *c_ground;      /* n physical damping to the floor (C's row sums), N s/m */
	/* floor motion's push, every support's motion summed: F_j(w) = (gk_j + i w gc_j) / (i w)^p,
	 * gk and gc complex (re, im arrays, n each); NULL without base motion */
	double *gk_re, *gk_im, *gc_re, *gc_im;
	size_t base_power; /* p: the base motion is given as displacement (0), velocity (1), acceleration (2) */
};

/* What drives the machine at any frequency, as plain arrays: applied force
 * phasors, rotating unbalances and the floor's push,
 * F_j(w) = f_j + u_j w^2 + (gk_j + i w gc_j) / (i w)^p. */
struct vr_forcing {
	const double *f_re, *f_im; /* n applied force phasors, N */
	const double *gk_re, *gk_im, *gc_re,
		*gc_im;		   /* n each, N/m and N s/m times the motion (NULL: no floor motion) */
	size_t power;		   /* of the floor motion, as in struct vr_model */
	const double *u_re, *u_im; /* n rotating unbalances m e, kg m: force (u_re + i u_im) w^2 (NULL: none) */
};

/* The floor's push (a + i w b) / (i w)^p for complex a and b: the one
 * formula every path (exact, modal projections, what-ifs) evaluates. */
static inline void vr_forcing_floor(double ar, double ai, double br, double bi, size_t p, double w, double *re,
				    double *im)
{
	double xr = ar - w * bi, xi = ai + w * br; /* a + i w b */
	*re = p == 0 ? xr : p == 1 ? xi / w : -xr / (w * w);
	*im = p == 0 ? xi : p == 1 ? -xr / w : -xi / (w * w);
}

/* F_j(w) of f, N. */
void vr_forcing_at(const struct vr_forcing *f, size_t j, double w, double *re, double *im);

/* The model's forcing (the case's forces and unbalances, the model's floor push). */
struct vr_forcing vr_model_forcing(const struct vr_model *m, const struct vr_case *c);

#define VR_ILL_CONDITIONED 1e10 /* a mass matrix worse than this is warned about */
#define VR_NEAR_RESONANCE  0.02 /* forcing this close to a natural frequency is warned about */

/* Build the matrices of c.  *out owns a new model (vr_model_free); a matrix
 * case's c->M, c->K and c->C move into it (they are NULL afterwards). */
enum vr_status vr_model_assemble(struct vr_case *c, struct vr_model **out, struct vr_diag *d);

/* The total force phasors at forcing frequency w (rad/s): vr_forcing_at of
 * the model's forcing for every DOF.  f_re/f_im hold them at the case's own
 * speed. */
void vr_model_forces_at(const struct vr_model *m, const struct vr_case *c, double w, double *fr, double *fi);

void vr_model_free(struct vr_model *m);

/* Adds an element of value v between DOFs a and b (either may be VR_GROUND)
 * of a row-major N x N matrix: the way springs and dampers enter K and C. */
void vr_model_stamp(double *A, size_t N, size_t a, size_t b, double v);
/* A spring's v (its stiffness or damping) into A along its stretch
 * (vr_case_spring_terms): v w w^T, the lever of a body end included. */
void vr_model_stamp_spring(double *A, size_t N, const struct vr_spring *sp, double v);

/* Largest |A_ij - A_ji| relative to the largest |A_ij| (0 for a zero matrix). */
double vr_model_asymmetry(size_t n, const double *A);

#endif
