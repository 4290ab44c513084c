/* critical — critical speeds, the run-up's resonances and their separation
 * margin: the rotating-machinery engineer's first look.
 *
 * Input: the modes, the run-up (a speed sweep of held DOFs), the operating
 * speed, the orders the case forces at (1x always) and the separation margin
 * the case asks for.  Output: for every elastic mode and order, the critical
 * speed (where order x speed meets the natural frequency); for those the
 * run-up passes, the resonance peak read off the run-up, its half-power
 * speeds and amplification factor AF = N_peak / (N2 - N1) (API 684), and
 * the operating speed's separation from it against the margin asked for.
 * No damping reaches this module but through the run-up, so AF is what the
 * model's damping gives.  Nothing is printed.
 */
#ifndef VR_CRITICAL_H
#define VR_CRITICAL_H

#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "modal.h"
#include "sweep.h"

struct vr_critical {
	size_t mode;	   /* 0-based: the first of its degenerate group */
	size_t group;	   /* modes in that group (equal frequencies: one critical speed) */
	double order;	   /* the forcing order whose line crosses the mode */
	double speed;	   /* critical speed, rad/s of the shaft: omega_mode / order */
	bool in_range;	   /* the run-up passes it */
	bool peaked;	   /* a resonance peak was found near it, with both half-power speeds */
	size_t dof;	   /* the DOF whose peak it is (peaked) */
	double peak;	   /* the peak's speed, rad/s (peaked) */
	double n1, n2;	   /* its half-power speeds, rad/s (peaked) */
	double af;	   /* amplification factor peak / (n2 - n1) (peaked) */
	double separation; /* |operating - peak (or critical)| / that speed */
	bool inside;	   /* separation below the margin asked for */
};

struct vr_criticals {
	size_t count;
	struct vr_critical *c; /* by critical speed */
	double margin;	       /* the separation margin asked for (fraction) */
	double operating;      /* the operating speed, rad/s */
};

/* run_up may be NULL (no peaks are read then).  orders: norders > 0. */
enum vr_status vr_critical_find(const struct vr_modal *m, const struct vr_sweep *run_up, double operating,
				const double *orders, size_t norders, double margin, struct vr_criticals **out,
				struct vr_diag *d);
void vr_criticals_free(struct vr_criticals *cs);

#endif
