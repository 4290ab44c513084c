/* analyse — the compute half of a run: one function from a case file to
 * everything its report and exports show.
 *
 * load -> model -> modes (the lowest N with residual vectors, when asked)
 * -> steady state -> the reference comparison -> the analyses the plan asks
 * for (frequency response, run-up, start-up transient, measures), each
 * added to what the case itself asks for -> struct vr_results.  main.c, the
 * tests and the fuzzer all call vr_analyse, so their wiring cannot drift.
 * With an output folder, the streamed CSVs of sweeps and histories are
 * written into it while they are computed; nothing is committed here.
 * Warnings go into the diagnostic; nothing is printed.
 */
#ifndef VR_ANALYSE_H
#define VR_ANALYSE_H

#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "csv.h"
#include "export.h"
#include "output.h"
#include "results.h"
#include "run.h"
#include "sweep.h"

struct vr_analyse_opts {
	unsigned plan;		     /* VR_NEED_* bits the template shows; the case's own analyses always run */
	const char *outdir;	     /* output folder to prepare (NULL: write nothing, as --check) */
	bool stream_csv;	     /* write sweeps and histories as CSVs into outdir while computed (no outdir:
				      * refuse what would not fit, as a writing run does) */
	bool draws;		     /* the results will be drawn: prepare the source's overlay */
	struct vr_progress progress; /* told how far a long sweep is (fn NULL: nobody asks) */
	const char *const *sets;     /* nsets PATH=VALUE changes to the case before the run (vr_caseset_assign) */
	size_t nsets;
};

/* Analyse the case file at path, or the bytes given (bytes non-NULL; path
 * then only names them in diagnostics).  On success *out owns a new run
 * (vr_run_free); on failure *out is NULL and d holds the first error with
 * its location.  Warnings accumulate in d either way. */
enum vr_status vr_analyse(const char *path, const unsigned char *bytes, size_t len, const struct vr_analyse_opts *opts,
			  struct vr_run **out, struct vr_diag *d);

/* Wait for the analyses' CSVs to be written and close them, in the order
 * they ran: before run->out is committed.  VR_E_IO when a write failed. */
enum vr_status vr_analyse_streams_close(struct vr_run *run, struct vr_diag *d);

/* The monotonic clock the stages are timed with, s: for timing what
 * follows the analysis in the same units. */
double vr_analyse_wall(void);

/* Free a run; an uncommitted output folder is removed as vr_out_free does.
 * NULL is a no-op. */
/* A steady state that is not the model's answer: its residual above
 * VR_RESIDUAL_LIMIT and its backward error above VR_BACKWARD_LIMIT (the
 * residual of a backward-stable solve can be large from forming Z X alone). */
bool vr_analyse_unbalanced(const struct vr_run *run);

void vr_run_free(struct vr_run *run);

#endif
