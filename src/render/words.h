/* words — phrases shared by the report's prose (text.c) and its tables
 * (tables.c), so that neither needs the other: a length with its unit in
 * the case's units, the mode nearest the operating speed, the damping
 * model in a phrase.  Data in, words out; nothing is drawn.
 */
#ifndef VR_WORDS_H
#define VR_WORDS_H

#include <stddef.h>

#include "results.h"

/* The elastic mode nearest the operating speed (the first elastic mode
 * without a steady state). */
size_t vr_words_nearest_mode(const struct vr_results *r);

/* A displacement of DOF j with its unit: "34.77 µm", "1.2 mrad", "0.0235 in". */
void vr_words_length(const struct vr_results *r, size_t j, char *buf, size_t size, double v);

/* The modal damping as the placeholder ${zeta} and the damping table say
 * it: "0.05", "per mode (see the modal table)" or Rayleigh's formula. */
void vr_words_zeta(const struct vr_results *r, char *buf, size_t size);

/* The operating speed in the case's own terms: rpm for a machine whose
 * speed was given in rpm, else Hz (a building, a test rig): "1450 rpm". */
void vr_words_speed(const struct vr_results *r, char *buf, size_t size);

#endif
