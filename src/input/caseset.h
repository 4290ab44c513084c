/* caseset — one scalar of a case, named by a path, read and changed after
 * the case is parsed: what --set and a parameter study vary.
 *
 * Paths: masses.NAME.mass, springs.NAME.stiffness, springs.NAME.damping
 * (topology form, named springs), damping.ratio (every mode),
 * excitation.speed_rpm | omega | frequency_hz (in that unit, whichever the
 * case wrote), forces[I].amplitude | unbalance (I from 0, in file order).
 * A change is checked as the case file's own value would be and the
 * derived fields (force phasors at the running speed, the default time
 * window) follow it.  Messages end with what was expected; the caller adds
 * the location (a YAML node, or the command line).
 */
#ifndef VR_CASESET_H
#define VR_CASESET_H

#include <stdbool.h>
#include <stddef.h>

#include "case.h"

enum vr_param_kind { VR_P_MASS, VR_P_STIFFNESS, VR_P_DAMPING, VR_P_RATIO, VR_P_SPEED, VR_P_FORCE };

struct vr_param {
	enum vr_param_kind kind;
	size_t index;	/* the mass, spring or force */
	double to_si;	/* a speed's unit: rad/s per unit given */
	char path[128]; /* as written */
	char unit[16];	/* of the value, for tables and files */
};

/* Resolve path against c; false with why filled when it names nothing. */
bool vr_caseset_resolve(const struct vr_case *c, const char *path, struct vr_param *p, char *why, size_t size);

/* The current value of p, in its unit. */
double vr_caseset_get(const struct vr_case *c, const struct vr_param *p);

/* Set p to v (its unit): false with why filled when v is out of range;
 * VR_E_NOMEM is not possible (the arrays exist). */
bool vr_caseset_apply(struct vr_case *c, const struct vr_param *p, double v, char *why, size_t size);

/* "PATH=VALUE" as --set gives it, applied to c; failures are VR_E_USAGE at
 * "<command line>", column of the offending part. */
enum vr_status vr_caseset_assign(struct vr_case *c, const char *assignment, struct vr_diag *d);

#endif
