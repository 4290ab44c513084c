/* prescan — refuse what no case file can be, before a tree is built.
 *
 * Input: the bytes of a case file.  Checked in one bounded pass over them
 * and over libyaml's events: encoding (UTF-8, no NUL, no BOM quirks), tab
 * indentation, nesting depth, scalar size and the node count with alias
 * expansion (VR_MAX_* in case.h), so a hostile file is refused quickly and
 * at its FILE:LINE:COL.  Also the words and position for libyaml's own
 * errors.  Knows nothing of the schema.
 */
#ifndef VR_PRESCAN_H
#define VR_PRESCAN_H

#include <stddef.h>
#include <yaml.h>

#include "diag.h"

enum vr_status vr_prescan(const char *path, const unsigned char *bytes, size_t len, struct vr_diag *d);

/* The whole of a regular file of at most max bytes into *buf (malloc'd,
 * NUL-terminated, *len bytes), what naming it in messages ("template").
 * Anything else (a FIFO, a device, a folder) is refused without blocking on
 * it: VR_E_NOINPUT, VR_E_DATA when too large, with the path. */
enum vr_status vr_prescan_read_file(const char *path, size_t max, const char *what, char **buf, size_t *len,
				    struct vr_diag *d);

/* The 1-based line and column of byte offset off. */
void vr_prescan_line_col(const unsigned char *b, size_t len, size_t off, size_t *line, size_t *col);

/* What a libyaml parser error is expected to mean, as "(expected ...)". */
const char *vr_prescan_hint(const yaml_parser_t *p);

#endif
