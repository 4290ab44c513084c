/* refnote — the words for a reference comparison's reason codes.
 *
 * The comparison (reference.c) records why a row compares as it does as
 * VR_WHY_* bits with their numbers; this module turns them into the note that
 * results.json carries and the report prints beside the row, the case's own
 * note first.  It decides nothing: every fact it words is in the row.
 */
#ifndef VR_REFNOTE_H
#define VR_REFNOTE_H

#include <stddef.h>

#include "case.h"
#include "reference.h"

/* The note of row w of case c into buf ("" when there is none); returns its
 * length.  buf is cut at size, never mid-character. */
size_t vr_refnote(const struct vr_case *c, const struct vr_ref_row *w, char *buf, size_t size);

/* How a printed phase was read, as the note says it ("in degrees on the
 * principal branch (atan instead of atan2)"). */
const char *vr_refnote_phase_way(enum vr_phase_way way);

#endif
