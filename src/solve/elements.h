/* elements — what each spring and dashpot carries at the operating point.
 *
 * Input: a topology case (its springs with their dashpots and the floor
 * motion) and the steady state.  Output: for every element the relative
 * motion of its ends, X_a - X_b (the floor's phasor y at a grounded end,
 * 0 without base motion), and the force it carries, (k + i w c)(X_a - X_b);
 * what the grounded elements put into each support and into the floor as
 * a whole, forces (N) and torques (N m) apart, never added; and the force
 * transmissibility where it is defined.  Modal damping has no element: the
 * forces are those of the springs and dashpots as written.  Matrix-form
 * cases have no elements (NULL).  Nothing is printed.
 *
 * Force transmissibility T = |F_T| / |F| is defined for applied loads of
 * one kind acting in one phase at the running speed (one force, or forces
 * that all push together): F is their sum, F_T the floor's load of that
 * kind.  Forces in different phases have no single |F| to divide by (two
 * equal forces in antiphase sum to zero), forces and torques do not add,
 * and under floor motion the ratio that means something is the
 * displacement transmissibility |X_j| / |Y| of the response.  Then T is
 * not a number and why says which.
 */
#ifndef VR_ELEMENTS_H
#define VR_ELEMENTS_H

#include <stdbool.h>
#include <stddef.h>

#include "case.h"
#include "diag.h"
#include "response.h"

struct vr_element {
	double rel_re, rel_im;	   /* relative displacement phasor X_a - X_b, m (rad for a torsional one) */
	double force_re, force_im; /* force phasor in the element, N (N m), tension positive */
};

/* Why a force transmissibility is not given. */
enum vr_tr_why {
	VR_TR_DEFINED,	 /* it is: applied, kind and ratio hold it */
	VR_TR_NO_FORCE,	 /* no applied force at the running speed */
	VR_TR_BASE,	 /* the floor moves: the displacement transmissibility applies */
	VR_TR_KINDS,	 /* forces and torques applied together */
	VR_TR_PHASES,	 /* forces in different phases (or directions) */
	VR_TR_NO_GROUND, /* nothing of the forces' kind is grounded: the floor takes none */
};

/* What the grounded elements put into one support (or the fixed floor). */
struct vr_floor_load {
	double f_re, f_im; /* force, N: the translational elements */
	double t_re, t_im; /* torque, N m: the torsional elements */
};

struct vr_elements {
	size_t n;		    /* = the case's springs */
	struct vr_element *e;	    /* n, in the case's order */
	size_t nsup;		    /* the case's supports, then the fixed floor */
	struct vr_floor_load *sup;  /* nsup */
	struct vr_floor_load total; /* the sum over supports */
	bool has_force, has_torque; /* grounded translational / torsional elements exist */
	enum vr_tr_why why;
	enum vr_kind kind; /* of the applied loads (why VR_TR_DEFINED or VR_TR_NO_GROUND) */
	double applied;	   /* |sum of the applied load phasors| of that kind, N or N m */
	double ratio;	   /* |F_T| / applied (why VR_TR_DEFINED), else NaN */
};

/* *out NULL (and VR_OK) for a matrix-form case. */
enum vr_status vr_elements_compute(const struct vr_case *c, const struct vr_harmonic *h, struct vr_elements **out,
				   struct vr_diag *d);
void vr_elements_free(struct vr_elements *el);

/* The kind of load the floor takes: forces when any translational element
 * is grounded, else torques. */
enum vr_kind vr_elements_floor_kind(const struct vr_case *c);

/* The load of that kind the grounded elements put into the floor at w
 * (tr_re + i tr_im, N or N m), from the DOF phasors re + i im: the total
 * above, and the frequency response's transmitted_force at each
 * frequency. */
void vr_elements_floor_force(const struct vr_case *c, enum vr_kind kind, double w, const double *re, const double *im,
			     double *tr_re, double *tr_im);

/* The force transmissibility's divisor at w: the applied loads of one kind
 * in one phase (the case's order-1 forces and unbalances, m e w^2), their
 * kind and |sum|; or the reason there is none (why above). */
enum vr_tr_why vr_elements_applied(const struct vr_case *c, double w, enum vr_kind *kind, double *applied);

#endif
