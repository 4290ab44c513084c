/* mtx — read the Matrix Market exchange format (NIST): coordinate or array,
 * real or integer, general or symmetric, the formats FE programs export.
 *
 * Input: the bytes of one file and its path for diagnostics.  Output: a
 * row-major n*n array of doubles, each entry times a scale factor.  Errors
 * are VR_E_DATA at FILE:LINE:COL of the .mtx, saying what was expected.
 * Knows nothing of YAML or of what the matrix is for.
 */
#ifndef VR_MTX_H
#define VR_MTX_H

#include <stddef.h>

#include "diag.h"

#define VR_MTX_MAX_BYTES ((size_t)1 << 30) /* a dense 5000 x 5000 array is ~0.5 GiB of text */

/* Parse len bytes of buf (NUL-terminated) as the matrix `what` ("stiffness"):
 * *np = 0 lets the file define n, else it must be *np x *np.  On success
 * *out owns a new calloc'd array (free()). */
enum vr_status vr_mtx_parse(const char *path, const char *buf, size_t len, const char *what, double scale, size_t *np,
			    double **out, struct vr_diag *d);

#endif
