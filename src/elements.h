/* elements — what each spring and dashpot carries at the operating point.
 *
 * Input: a topology case (its springs with their dashpots and the floor
 * motion) and the steady state.  Output: for every element the relative
 * motion of its ends, X_a - X_b (the floor's phasor y at a grounded end,
 * 0 without base motion), and the force it carries, (k + i w c)(X_a - X_b);
 * the force the grounded elements put into the floor, and its ratio to the
 * applied force (force transmissibility).  Modal damping has no element:
 * the forces are those of the springs and dashpots as written.  Matrix-form
 * cases have no elements (NULL).  Nothing is printed.
 */
#ifndef VR_ELEMENTS_H
#define VR_ELEMENTS_H

#include <stddef.h>

#include "case.h"
#include "diag.h"
#include "response.h"

struct vr_element {
	double rel_re, rel_im;	   /* relative displacement phasor X_a - X_b, m */
	double force_re, force_im; /* force phasor in the element, N (tension positive) */
};

struct vr_elements {
	size_t n;	      /* = the case's springs */
	struct vr_element *e; /* n, in the case's order */
	double tr_re, tr_im;  /* force into the floor, the sum over grounded elements, N */
	double applied;	      /* |sum of the applied force phasors| at the running speed, N */
};

/* *out NULL (and VR_OK) for a matrix-form case. */
enum vr_status vr_elements_compute(const struct vr_case *c, const struct vr_harmonic *h, struct vr_elements **out,
				   struct vr_diag *d);
void vr_elements_free(struct vr_elements *el);

/* The force the grounded elements put into the floor at w (tr_re + i
 * tr_im, N), from the DOF phasors re + i im: transmitted above, and the
 * frequency response's transmitted_force at each frequency. */
void vr_elements_floor_force(const struct vr_case *c, double w, const double *re, const double *im, double *tr_re,
			     double *tr_im);

#endif
