/* tables — the tables a template may name: a registry of name, what each
 * needs computed, and its builder.
 *
 * A builder turns finished results into a struct vr_table of markup cells
 * in the report's arena; one table name may give several tables (the model
 * table: masses, then springs; the matrices: M, K and C), asked for by
 * `which` until it returns NULL.  Adding a table touches this file only.
 */
#ifndef VR_TABLES_H
#define VR_TABLES_H

#include <stdbool.h>
#include <stddef.h>

#include "doc.h"
#include "results.h"

#define TABLE_ROWS 24 /* rows of a per-mode or per-mass table; the rest are in results.json */

bool vr_table_known(const char *name);
/* VR_NEED_* bits the named table shows (0 for an unknown name). */
unsigned vr_table_needs(const char *name);
/* Every table name, comma-separated, for a diagnostic. */
void vr_table_names(char *buf, size_t size);

/* Part `which` (0, 1, ...) of the named table, or NULL when it has no such
 * part (or no such name). */
struct vr_table *vr_table_make(struct vr_arena *a, const char *name, const struct vr_results *r, size_t which);

#endif
