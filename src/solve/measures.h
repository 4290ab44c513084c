/* measures — what to change on the machine, and by how much.
 *
 * Input: the case, its model, modes and steady state, and a target DOF.
 * Output: the sensitivity of the target's amplitude to every mass, spring
 * stiffness and damper (analytic, from the complex solve: dX = -Z^-1 (dZ) X
 * with the damping matrix held at its nominal value), ranked; and concrete
 * what-if changes each evaluated exactly by a new modal solve and direct
 * solve: every spring x0.5 and x2, every damper doubled or added, the speed
 * +-10 %, a tuned vibration absorber on the target sized by Den Hartog's
 * rules (mass ratio 5 %) for the forcing frequency, and the same mass tuned
 * exactly to the forcing frequency (Frahm), the better choice at one speed.
 * Nothing is printed.
 */
#ifndef VR_MEASURES_H
#define VR_MEASURES_H

#include <stddef.h>

#include "case.h"
#include <stdbool.h>

#include "diag.h"
#include "modal.h"
#include "model.h"
#include "response.h"

#define VR_TVA_MASS_RATIO 0.05 /* absorber mass / the target's own mass (its mu against the mode follows) */
#define VR_WHATIF_SPRINGS 12   /* springs given what-ifs above VR_DIRECT_MAX DOF: the most sensitive */
/* What-ifs re-solve the changed model whole (new modes, the modal damping
 * following them) up to this many DOF; above, each is an exact rank-one
 * update of the nominal dynamic stiffness, O(n^2) or O(n N) instead of an
 * eigen-solve and a complex LU for each (on a 300-mass chain, nearly all
 * of the measures' time). */
#define VR_WHATIF_EXACT_MAX 100

struct vr_sensitivity {
	char name[96];	   /* "mass headstock", "spring k1 (headstock–bed)", "damper k1 ..." */
	char unit[16];	   /* of the parameter: kg, N/m, N s/m */
	enum vr_dim dim;   /* what the parameter measures (its unit's quantity) */
	double value;	   /* the parameter now */
	double dA_dp;	   /* d(target amplitude)/d(parameter), m per unit */
	double normalized; /* (p / A) dA/dp: % change of A per % change of p (0 when p = 0) */
	size_t index;	   /* masses, then spring and damper of each spring: the order ties keep */
};

/* What a what-if changed (the report words it from this, not from `what`). */
enum vr_measure_kind {
	VR_MEASURE_SPRING,     /* a spring halved or doubled */
	VR_MEASURE_DAMPER,     /* a damper doubled, or added where there was none */
	VR_MEASURE_SPEED,      /* the running speed -10 % or +10 % */
	VR_MEASURE_DEN_HARTOG, /* Den Hartog's equal-peak absorber on the target against one mode (tva_*) */
	VR_MEASURE_FRAHM,      /* the same mass undamped, tuned to the forcing: the target held still (frahm_*) */
};

struct vr_measure {
	enum vr_measure_kind kind;
	size_t spring;	      /* spring and damper changes: its index in the case's springs */
	double factor;	      /* spring changes: stiffness x (0.5, 2); speed changes: speed x (0.9, 1.1) */
	char what[600];	      /* plain words, the label of its table row (names and units in it) */
	double *amp;	      /* n amplitudes after the change, m */
	double target_change; /* relative change of the target's amplitude (-0.4 = -40 %) */
	double worst_other;   /* largest relative increase at another mass (0 if none) */
	size_t worst_dof;     /* where that increase is */
	double absorber_amp;  /* the absorber's own amplitude (absorber only), m */
};

struct vr_measures {
	size_t n;
	size_t target;		     /* DOF */
	struct vr_sensitivity *sens; /* nsens, largest |normalized| (then |dA/dp|) first */
	size_t nsens;
	struct vr_measure *meas; /* nmeas, best (most negative target_change) first */
	size_t nmeas;
	double tva_mass, tva_k, tva_c; /* Den Hartog's absorber: kg, N/m, N s/m */
	size_t tva_mode;	       /* the mode it is tuned against (0-based) */
	double tva_mode_mass;	       /* that mode's effective mass at the target, 1 / phi_jk^2, kg */
	double tva_mu;		       /* the absorber's mass over it: Den Hartog's mass ratio */
	double frahm_k, frahm_c;       /* the same mass tuned exactly to the forcing: N/m, N s/m (c = 0) */
	size_t springs_tried;	       /* springs given what-ifs: all, or the most sensitive on a large model */
	size_t springs_total;	       /* springs of the model (topology form; 0 for matrices) */
};

enum vr_status vr_measures_compute(const struct vr_case *c, const struct vr_model *m, const struct vr_modal *modes,
				   const struct vr_harmonic *h, size_t target, struct vr_measures **out,
				   struct vr_diag *d);
void vr_measures_free(struct vr_measures *ms);

/* The DOF the measures reduce when the case names none: the forced DOF
 * (the running speed's applied forces) with the largest amplitude, else
 * the largest responder among the translations (an absorber, a small
 * mass on one spring to a mass ten times its own, is never chosen while
 * another DOF is). */
size_t vr_measures_default_target(const struct vr_case *c, const struct vr_harmonic *h);

/* A what-if the report recommends: the target falls by more than 1 % and
 * no other DOF rises by more than 20 %. */
static inline bool vr_measure_accepted(const struct vr_measure *me)
{
	return me->target_change < -0.01 && me->worst_other <= 0.2;
}

/* Den Hartog's equal-peak absorber (Mechanical Vibrations, sec. 3.3) for a
 * main mass m, the mode's effective mass at the attachment, against that
 * mode's natural frequency w (rad/s), with mass ratio mu: m_a = mu m,
 * w_a = w / (1 + mu), k_a = m_a w_a^2, zeta_a = sqrt(3 mu / (8 (1 + mu)^3)),
 * c_a = 2 zeta_a m_a w_a. */
void vr_measures_den_hartog(double mu, double m, double w, double *ma, double *ka, double *ca);

#endif
