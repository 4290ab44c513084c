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
#include "sweep.h"

/* What a template shows that needs an analysis beyond the steady state
 * (registries in the render layer say which entry needs which). */
enum vr_need {
	VR_NEED_FRF = 1u << 0,	     /* frequency response sweep */
	VR_NEED_SPEED = 1u << 1,     /* run-up over motor speed */
	VR_NEED_TRANSIENT = 1u << 2, /* start-up from rest */
	VR_NEED_MEASURES = 1u << 3,  /* sensitivities and what-ifs */
	VR_NEED_ALL = (1u << 4) - 1,
};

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

/* Stages whose wall time a run records, for --timings. */
enum vr_stage { VR_ST_LOAD, VR_ST_SOLVE, VR_ST_RESPONSE, VR_ST_ANALYSES, VR_ST_COUNT };

/* One analysed case: owns every piece that r points at. */
struct vr_run {
	struct vr_case *c;
	struct vr_model *model;
	struct vr_modal *modes;
	struct vr_harmonic *h;
	struct vr_harmonic *oh[VR_MAX_ORDERS]; /* the steady state of each other forcing order (c->orders) */
	double *peak;			       /* n: largest |x(t)| of all orders together (with other orders) */
	double *p2p;			       /* n: their peak-to-peak (with other orders) */
	double *order_force;		       /* 2n per other order: its force phasors, real then imaginary */
	struct vr_ref_result *ref;
	struct vr_sweep *frf, *speed;
	struct vr_transfer *transfer; /* frequency_response.inputs: H_kj, or NULL */
	struct vr_transient *transient;
	struct vr_measures *measures;
	struct vr_elements *elements;
	struct vr_cmodes *cmodes;
	struct vr_criticals *critical;
	struct vr_study_result *study;
	struct vr_out *out; /* the output folder (opts.outdir), uncommitted, or NULL */
	/* the analyses' CSVs, still being written on their own threads (their
	 * rows come faster than they are formatted): vr_analyse_streams_close */
	struct vr_csv_rows *streams[4];
	size_t nstreams;
	double *overlay;	   /* the source's printed q0, phase and modal matrix (n, n, n*n), or NULL */
	size_t *csv_cols;	   /* the DOFs the CSVs hold (r.csv_cols) */
	char blas[200];		   /* the BLAS as the solve ran on it, for the provenance */
	double stage[VR_ST_COUNT]; /* wall time of each stage, s */
	struct vr_results r;	   /* the borrowed view every renderer and exporter reads */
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
