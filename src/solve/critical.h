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
 *
 * A peak belongs to the mode that dominates the response there: of the
 * modal contributions phi_jk q_k(N) at the peak's DOF j and speed N
 * (q_k = phi_k^T F(N) / (w_k^2 - N^2 + i N c_k), the forcing of the
 * run-up, c_k the modal damping), the largest.  So no peak is given to two
 * modes; a mode that dominates no peak of its own (its resonance hidden in
 * a neighbour's) has none, and merged_with names the mode that dominates
 * the peak nearest its critical speed.  The separation is API 684's, a
 * fraction of the operating speed: (N_op - N_c) / N_op with N_c the
 * critical speed, positive for a critical below the operating speed.  AF is API 684's amplification
 * factor when the run-up's forcing is an unbalance; for fixed-amplitude
 * forces it is the same ratio of another response (unbalance says which).
 * Nothing is printed.
 */
#ifndef VR_CRITICAL_H
#define VR_CRITICAL_H

#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "modal.h"
#include "model.h"
#include "sweep.h"

/* API 684's separation of a critical speed nc from the operating speed op:
 * (op - nc) / op, positive when the critical lies below. */
static inline double vr_critical_separation(double op, double nc)
{
	return (op - nc) / op;
}

struct vr_critical {
	size_t mode;	    /* 0-based: the first of its degenerate group */
	size_t group;	    /* modes in that group (equal frequencies: one critical speed) */
	double order;	    /* the forcing order whose line crosses the mode */
	double speed;	    /* critical speed, rad/s of the shaft: omega_mode / order */
	bool in_range;	    /* the run-up passes it */
	bool peaked;	    /* a resonance peak of its own in the run-up */
	size_t dof;	    /* the DOF whose peak it is (peaked) */
	double peak;	    /* the peak's speed, rad/s (peaked) */
	bool banded;	    /* both half-power speeds found (peaked) */
	double n1, n2;	    /* its half-power speeds, rad/s (banded) */
	double af;	    /* amplification factor peak / (n2 - n1) (banded) */
	size_t merged_with; /* in range, no peak of its own: the 0-based mode whose peak hides it, else SIZE_MAX */
	double separation;  /* vr_critical_separation(operating, peak (or critical speed)), signed */
	bool inside;	    /* |separation| below the margin asked for */
};

struct vr_criticals {
	size_t count;
	struct vr_critical *c; /* by critical speed */
	double margin;	       /* the separation margin asked for (fraction) */
	double operating;      /* the operating speed, rad/s */
	bool unbalance;	       /* the run-up's forcing is unbalance alone: AF is API 684's */
};

/* run_up may be NULL (no peaks are read then); f drives it (its forces at
 * any speed), modal_c holds the modes' damping c_k (1/s, m->count values).
 * orders: norders > 0. */
enum vr_status vr_critical_find(const struct vr_modal *m, const struct vr_sweep *run_up, const struct vr_forcing *f,
				const double *modal_c, double operating, const double *orders, size_t norders,
				double margin, struct vr_criticals **out, struct vr_diag *d);
void vr_criticals_free(struct vr_criticals *cs);

#endif
