/* schemnet — the model as the schematic draws it: a network of masses and
 * links (a spring, a dashpot or both) between them and the floor, read off
 * the springs of a topology case or off K and C of a matrix case, and each
 * mass's level above the floor.  No drawing here: schematic.c lays it out.
 */
#ifndef VR_SCHEMNET_H
#define VR_SCHEMNET_H

#include <stdbool.h>
#include <stddef.h>

#include "results.h"

struct vr_link {
	size_t a, b;			    /* DOF or VR_GROUND; a is the upper end after layout */
	double k, c;			    /* N/m, N s/m */
	char name[32];			    /* "k1", or "" */
	bool coupling;			    /* off-diagonal of the wrong sign: not a spring */
	bool moves;			    /* to a moving part of the floor (base excitation) */
	enum vr_dim kd, cd;		    /* what k and c measure, by the kinds of the ends */
	const struct vr_units_shown *shown; /* the case's display units (NULL: SI) */
	double arm_a, arm_b;		    /* where it meets a rigid body's bar, m from its centre (0: the centre) */
};

/* How a DOF is drawn: a block, a rigid body's bar (its translation), or
 * not at all (a body's rotation, which its bar shows). */
enum vr_role { VR_ROLE_BLOCK, VR_ROLE_BAR, VR_ROLE_HIDDEN };

struct vr_net {
	size_t n, nlinks;
	struct vr_link *links;
	int *level;	/* n, 1 = on the ground (0: hidden) */
	double *x, *bw; /* n block centre and width, layout units */
	int levels;
	enum vr_role *role; /* n */
	double *reach;	    /* n: a bar's largest |offset| of what attaches to it, m */
	double bar_px;	    /* layout units per metre along every bar (the layout sets it) */
};

/* Springs as written (topology) or read off K and C (matrix form): an
 * off-diagonal -K_ij is a spring between i and j, the row sum a spring to
 * ground. */
/* Build the network of r (false: out of memory; free it either way). */
bool vr_schemnet_build(const struct vr_results *r, struct vr_net *nt);
void vr_schemnet_free(struct vr_net *nt);

/* Each mass's level: breadth first from the floor (1 = on the ground),
 * connected masses lifted apart; nt->levels the highest. */
void vr_schemnet_levels(struct vr_net *nt);

#endif
