/* caseload — read a YAML case file into a struct vr_case (casedata/case.h).
 *
 * Input: the bytes of one case file (read here, with a size limit) and its
 * path as given, used only for diagnostics.  Output: a validated case whose
 * every value that a later stage may reject keeps its source location.
 * Types, keys, names and ranges are checked here; nothing is assembled or
 * solved.  Errors are VR_E_DATA with FILE:LINE:COL at the offending node.
 */
#ifndef VR_CASELOAD_H
#define VR_CASELOAD_H

#include <stddef.h>

#include "case.h"
#include "diag.h"

/* Read and validate the case file at path.  On success *out owns a new case
 * (free with vr_case_free).  On failure *out is NULL and d holds the first
 * error: VR_E_NOINPUT (cannot open), VR_E_IO, VR_E_DATA or VR_E_NOMEM. */
enum vr_status vr_caseload_file(const char *path, struct vr_case **out, struct vr_diag *d);

/* The same from bytes already in memory (used by tests and the fuzzer);
 * path is only used in diagnostics. */
enum vr_status vr_caseload_bytes(const char *path, const unsigned char *bytes, size_t len, struct vr_case **out,
				 struct vr_diag *d);

/* The case file's keys and what their values may be, from the tables the
 * parse walks (schema.h; caseschema.h turns them into a JSON Schema). */
struct vr_type;
extern const struct vr_type vr_caseload_type;

#endif
