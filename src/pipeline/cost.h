/* cost — what a case asks of the machine, estimated before anything runs.
 *
 * A count of floating-point operations for the eigen-solve, the steady
 * state, the sweeps, the transient, the measures and the study, from the
 * case's sizes alone (dense kernels: an eigen-solve about 10 n^3, a
 * complex LU about 11 n^3, a sweep point 8 n^2, a transient sample 2 n m).
 * Above VR_COST_CEILING a run is refused with its estimate unless the case
 * says analysis.allow_cost: true, so that a typing slip (a 10^4-point
 * study of a 500-DOF model) is not an hour of a CI machine.
 */
#ifndef VR_COST_H
#define VR_COST_H

#include "case.h"
#include "diag.h"

/* About an hour of one core of the 2-core machine the benchmark runs on
 * (tests/bench/run.sh: fe-2000's 8e10-operation solve takes 1.3 s). */
#define VR_COST_CEILING 1e13

/* The estimate's parts. */
struct vr_cost {
	double solve, steady, frf, speed, transient, measures, study;
	double total;
};

/* The estimate for case c and the analyses plan (VR_NEED_*) adds. */
void vr_cost_estimate(const struct vr_case *c, unsigned plan, struct vr_cost *out);

/* VR_OK, or VR_E_DATA located at the analysis that costs most when the
 * total is above the ceiling and the case does not allow it. */
enum vr_status vr_cost_check(const struct vr_case *c, unsigned plan, struct vr_diag *d);

#endif
