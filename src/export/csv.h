/* csv — the CSVs: time-response.csv, the study's and those of the sweeps
 * and histories, written row by row while computed.
 *
 * Input: the finished results of one case (or a sweep's rows as they come);
 * output: files in a struct vr_out.  SI units, the shortest round-trip
 * digits; a non-finite number is never written (VR_E_INTERNAL), and a file
 * that would outgrow VR_CSV_MAX_BYTES is refused before it is begun.
 */
#ifndef VR_CSV_H
#define VR_CSV_H

#include <stdbool.h>

#include "diag.h"
#include "output.h"
#include "results.h"

/* t, x_1..x_n over the case's analysis window, one row per sample. */
enum vr_status vr_csv_write(struct vr_out *o, const struct vr_results *r, struct vr_diag *d);

/* A CSV that a sweep or a history writes while it runs: pass
 * {vr_csv_row, rows} as its struct vr_rows.  Columns: the x column (x
 * times xscale), then the value of each DOF the CSVs hold (r->csv_cols),
 * then (lags) each one's lag in rad.
 * vr_csv_rows_close finishes the file (VR_E_IO on a failed write,
 * VR_E_INTERNAL on a non-finite value) and frees rows; NULL is a no-op. */
struct vr_csv_rows;
/* A CSV of rows x cols numbers is estimated before it is written (25
 * bytes a number, the shortest round trip and a separator): above
 * VR_CSV_MAX_BYTES it is refused (VR_E_DATA at the case file, naming the
 * size and what makes it), not written to fill the disk. */
#define VR_CSV_MAX_BYTES ((double)(4ULL << 30))
enum vr_status vr_csv_fits(const char *path, struct vr_loc at, const char *name, size_t rows, size_t cols,
			   struct vr_diag *d);
/* The same for time-response.csv, which vr_csv_write writes after the
 * analyses (so the pipeline asks before them). */
enum vr_status vr_csv_time_fits(const struct vr_results *r, struct vr_diag *d);

enum vr_status vr_csv_rows_open(struct vr_out *o, const char *name, const char *xhead, double xscale,
				const struct vr_results *r, bool lags, struct vr_csv_rows **out, struct vr_diag *d);
enum vr_status vr_csv_row(void *ctx, double x, const double *v, const double *w, struct vr_diag *d);
enum vr_status vr_csv_rows_close(struct vr_out *o, struct vr_csv_rows *rows, struct vr_diag *d);
/* Drop the file (the analysis was left out) and free rows; NULL is a no-op. */
void vr_csv_rows_discard(struct vr_out *o, struct vr_csv_rows *rows);

#endif
