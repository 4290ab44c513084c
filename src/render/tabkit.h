/* tabkit — the cells and columns the report's tables are built of.
 *
 * Numbers in one format down a column, quantities in one unit (or each
 * with its own when the rows' kinds differ), a matrix with its power of
 * ten taken out, a DOF's loads at every forcing order.  Cells live in the
 * document's arena; tables.c's builders call these.
 */
#ifndef VR_TABKIT_H
#define VR_TABKIT_H

#include <stdbool.h>
#include <stddef.h>

#include "doc.h"
#include "units.h"
#include "results.h"

/* A column of numbers in one format: sig significant digits, all plain
 * decimals when every non-zero value lies in [1e-3, 1e5), else all as
 * m×10ⁿ; values below 1e-12 of the column's largest are round-off and
 * read 0. */
void vr_tabkit_num_column(struct vr_arena *a, struct vr_table *t, size_t col, const double *v, size_t n, int sig);

/* A column of quantity dim (a translation's) whose row i belongs to DOF
 * dof[i] (dof NULL: every row to DOF one): in one unit in the header when
 * the rows' kinds agree (the SI prefix of the largest for lengths), else
 * each cell with its own unit, "0.4 mrad" under "12 µm". */
void vr_tabkit_unit_column(struct vr_arena *a, struct vr_table *t, size_t col, const double *v, size_t n,
			   const char *head, const struct vr_results *r, enum vr_dim dim, const size_t *dof,
			   size_t one);

/* An input value of DOF j's kind (mass, stiffness, force): plain in the
 * column's unit, or with its own unit in a mixed column. */
char *vr_tabkit_input_cell(struct vr_arena *a, const struct vr_results *r, size_t j, enum vr_dim dim, double v,
			   bool mixed);

/* Its column's header: "mass (kg)", "inertia (kg·m²)" or, mixed, "mass or
 * inertia"; *mixed says which. */
char *vr_tabkit_input_head(struct vr_arena *a, const struct vr_results *r, const size_t *dof, size_t n, enum vr_dim dim,
			   const char *tr, const char *rot, bool *mixed);

/* A column of displacements (lengths, or angles at rotations). */
void vr_tabkit_length_column(struct vr_arena *a, struct vr_table *t, size_t col, const double *v, size_t n,
			     const char *head, const struct vr_results *r, const size_t *dof);

/* A matrix as a table, its power of ten taken out into the symbol's
 * header ("K × 10⁵ (N/m)"). */
struct vr_table *vr_tabkit_matrix_table(struct vr_arena *a, const struct vr_results *r, const double *A,
					const char *symbol, const char *unit);

/* DOF i's loads at every forcing order, "A sin(ωt + p) + B sin(2ωt + q)":
 * the running speed's (unbalance included at that speed), then each other
 * order's (an unbalance there at its own frequency); "—" without any. */
char *vr_tabkit_force_cell(struct vr_arena *a, const struct vr_results *r, size_t i, bool units);

#endif
