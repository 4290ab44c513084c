/* export — machine-readable results: results.json (the CSVs are csv.h's).
 *
 * Input: the finished results of one case; output: files in a struct vr_out.
 * Strict JSON (UTF-8, escaped strings, 17 significant digits) and CSV in SI
 * units.  A non-finite number is never written: it is an internal error
 * (VR_E_INTERNAL) because every value here should have been validated
 * upstream.  The field meanings are documented in docs/results.md.
 */
#ifndef VR_EXPORT_H
#define VR_EXPORT_H

#include "diag.h"
#include "output.h"
#include "results.h"

enum vr_status vr_export_json(struct vr_out *o, const struct vr_results *r, struct vr_diag *d);

#endif
