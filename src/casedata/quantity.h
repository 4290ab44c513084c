/* quantity — the quantities a case's reference values may name, with
 * their names as case files write them and the keys that locate each.
 * Pure tables: no parsing, nothing printed.
 */
#ifndef VR_QUANTITY_H
#define VR_QUANTITY_H

#include <stdbool.h>

/* Quantities a reference value may name (reference.values[].quantity). */
enum vr_quantity {
	VR_Q_NATURAL_FREQUENCY, /* rad/s; mode */
	VR_Q_FREQUENCY_HZ,	/* Hz; mode */
	VR_Q_MODE_SHAPE,	/* 1/sqrt(kg); mode, dof */
	VR_Q_MODAL_FORCE,	/* Q_i0, N/sqrt(kg); mode */
	VR_Q_MODAL_AMPLITUDE,	/* q_i0, m sqrt(kg); mode */
	VR_Q_MODAL_PHASE,	/* phi_i, rad; mode */
	VR_Q_AMPLITUDE,		/* A_j, m; dof */
	VR_Q_PHASE,		/* phi_j, rad; dof */
	VR_Q_MASS,		/* M entry, kg; row, col */
	VR_Q_STIFFNESS,		/* K entry, N/m; row, col */
	VR_Q_DAMPING,		/* C entry, N s/m; row, col */
	VR_Q_COUNT
};

/* Name of a quantity as written in case files. */
const char *vr_quantity_name(enum vr_quantity q);

/* The names as written, indexed by quantity (for lookups and "did you mean"). */
extern const char *const vr_quantity_names[VR_Q_COUNT];

/* Which locating keys quantity q takes: mode, dof, row and col. */
void vr_quantity_keys(enum vr_quantity q, bool *mode, bool *dof, bool *rc);

#endif
