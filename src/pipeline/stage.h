/* stage — the pipeline's steps from the assembled model to the steady
 * state: the modes (the lowest ones completed by residual vectors),
 * Rayleigh damping as modal ratios, the floor's push under modal damping,
 * and the steady state of every forcing order with its warnings and
 * elements.  Each fills its part of a struct vr_run, so that a run
 * (analyse.c) and a parameter study's points take the same steps.  A
 * numerical error is located at the case node it stems from; nothing is
 * printed.
 */
#ifndef VR_STAGE_H
#define VR_STAGE_H

#include "run.h"
#include "diag.h"

#define VR_TRUNCATION_WARN 0.05 /* a truncated modal sum leaving more of F unbalanced is warned about */

/* Give a numerical error the solver could not locate (it saw matrices
 * only) the case file's position loc. */
void vr_stage_locate(struct vr_diag *d, const char *file, struct vr_loc loc);

/* The modes: all, or the lowest ones with residual vectors for what they
 * miss of each load's static deflection. */
enum vr_status vr_stage_modes(struct vr_run *run, struct vr_diag *d);

/* Rayleigh damping as the modal ratios of the modes just solved, its
 * coefficients first fitted when the case asks. */
enum vr_status vr_stage_rayleigh(struct vr_run *run, struct vr_diag *d);

/* Floor motion under modal or Rayleigh damping: the floor's push gains
 * C_m x_s (vr_response_floor_relative) and the running speed's forces are
 * formed again. */
enum vr_status vr_stage_floor(struct vr_run *run, struct vr_diag *d);

/* The steady state at the operating point and of every other forcing
 * order, its warnings (near resonance, truncation, residual) and the
 * elements' forces. */
enum vr_status vr_stage_forced(struct vr_run *run, struct vr_diag *d);

/* Participation factors and effective modal masses of the support
 * direction (1 on every translation, 0 on rotations) into
 * run->participation, with a warning when a truncated set of modes holds
 * under 90 % of the mass the supports move. */
enum vr_status vr_stage_participation(struct vr_run *run, struct vr_diag *d);

#endif
