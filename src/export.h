/* export — machine-readable results: results.json, time-response.csv, and
 * the CSVs of sweeps and histories, written row by row while computed.
 *
 * Input: the finished results of one case; output: files in a struct vr_out.
 * Strict JSON (UTF-8, escaped strings, 17 significant digits) and CSV in SI
 * units.  A non-finite number is never written: it is an internal error
 * (VR_E_INTERNAL) because every value here should have been validated
 * upstream.  The field meanings are documented in README.md.
 */
#ifndef VR_EXPORT_H
#define VR_EXPORT_H

#include "diag.h"
#include "output.h"
#include "results.h"

enum vr_status vr_export_json(struct vr_out *o, const struct vr_results *r, struct vr_diag *d);

/* t, x_1..x_n over the case's analysis window, one row per sample. */
enum vr_status vr_export_csv(struct vr_out *o, const struct vr_results *r, struct vr_diag *d);

/* A CSV that a sweep or a history writes while it runs: pass
 * {vr_export_row, rows} as its struct vr_rows.  Columns: the x column (x
 * times xscale), then the value of each DOF the CSVs hold (r->csv_cols),
 * then (lags) each one's lag in rad.
 * vr_export_rows_close finishes the file (VR_E_IO on a failed write,
 * VR_E_INTERNAL on a non-finite value) and frees rows; NULL is a no-op. */
struct vr_export_rows;
/* A CSV of rows x cols numbers is estimated before it is written (25
 * bytes a number, the shortest round trip and a separator): above
 * VR_CSV_MAX_BYTES it is refused (VR_E_DATA at the case file, naming the
 * size and what makes it), not written to fill the disk. */
#define VR_CSV_MAX_BYTES ((double)(4ULL << 30))
enum vr_status vr_export_csv_fits(const char *path, struct vr_loc at, const char *name, size_t rows, size_t cols,
				  struct vr_diag *d);
/* The same for time-response.csv, which vr_export_csv writes after the
 * analyses (so the pipeline asks before them). */
enum vr_status vr_export_time_fits(const struct vr_results *r, struct vr_diag *d);

enum vr_status vr_export_rows_open(struct vr_out *o, const char *name, const char *xhead, double xscale,
				   const struct vr_results *r, bool lags, struct vr_export_rows **out,
				   struct vr_diag *d);
enum vr_status vr_export_row(void *ctx, double x, const double *v, const double *w, struct vr_diag *d);
enum vr_status vr_export_rows_close(struct vr_out *o, struct vr_export_rows *rows, struct vr_diag *d);
/* Drop the file (the analysis was left out) and free rows; NULL is a no-op. */
void vr_export_rows_discard(struct vr_out *o, struct vr_export_rows *rows);

#endif
