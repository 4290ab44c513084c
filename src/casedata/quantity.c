/* quantity — names and locating keys of reference quantities; see quantity.h. */
#include "quantity.h"

#include <stddef.h>

const char *const vr_quantity_names[VR_Q_COUNT] = {
	[VR_Q_NATURAL_FREQUENCY] = "natural_frequency",
	[VR_Q_FREQUENCY_HZ] = "frequency_hz",
	[VR_Q_MODE_SHAPE] = "mode_shape",
	[VR_Q_MODAL_FORCE] = "modal_force",
	[VR_Q_MODAL_AMPLITUDE] = "modal_amplitude",
	[VR_Q_MODAL_PHASE] = "modal_phase",
	[VR_Q_AMPLITUDE] = "amplitude",
	[VR_Q_PHASE] = "phase",
	[VR_Q_MASS] = "mass",
	[VR_Q_STIFFNESS] = "stiffness",
	[VR_Q_DAMPING] = "damping",
};

const char *vr_quantity_name(enum vr_quantity q)
{
	return (size_t)q < VR_Q_COUNT ? vr_quantity_names[q] : "?";
}

void vr_quantity_keys(enum vr_quantity q, bool *mode, bool *dof, bool *rc)
{
	*mode = q <= VR_Q_MODAL_PHASE;
	*dof = q == VR_Q_MODE_SHAPE || q == VR_Q_AMPLITUDE || q == VR_Q_PHASE;
	*rc = q >= VR_Q_MASS;
}
