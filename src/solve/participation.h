/* participation — modal participation factors and effective modal mass.
 *
 * For a support direction r (the motion of every DOF when the supports
 * move one unit: 1 on each translation along the axis, 0 on rotations),
 * mode k of mass-normalised shape phi_k takes part with the factor
 * Gamma_k = phi_k' M r and carries the effective mass Gamma_k^2 (kg): the
 * share of the base-shake force it transmits.  Over all modes the
 * effective masses sum to r' M r, the total mass moved; their cumulative
 * fraction says how many modes a modal sum needs (ASCE 7 sec. 12.9.1 asks
 * for 90 %).  Plain arrays in, nothing held.
 */
#ifndef VR_PARTICIPATION_H
#define VR_PARTICIPATION_H

#include <stddef.h>

#include "diag.h"

struct vr_participation {
	size_t count;	    /* modes */
	double *factor;	    /* count: Gamma_k = phi_k' M r, sqrt(kg) */
	double *mass;	    /* count: effective modal mass Gamma_k^2, kg */
	double *fraction;   /* count: mass[k] / total (NaN when total is 0) */
	double *cumulative; /* count: the sum of fraction up to k */
	double total;	    /* r' M r, kg: the mass the supports move */
};

/* Of the count modes phi (count*n, phi[k*n + i], M-orthonormal) of an
 * n-DOF model of mass matrix M (n*n) for the support direction r (n).
 * *out owns a new result (vr_participation_free); VR_E_NOMEM otherwise. */
enum vr_status vr_participation_compute(size_t n, const double *M, const double *phi, size_t count, const double *r,
					struct vr_participation **out, struct vr_diag *d);

void vr_participation_free(struct vr_participation *p);

#endif
