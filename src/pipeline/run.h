/* run — one analysed case as the pipeline holds it: every piece it
 * computed (the case, the model, the modes, the steady states, each
 * analysis and the output folder), owned here and lent to the results
 * bundle (results.h) that the writers read.  A header alone: the stages
 * (stage.h) and the run (analyse.h) fill it; vr_run_free (analyse.h)
 * frees it.
 */
#ifndef VR_RUN_H
#define VR_RUN_H

#include <stddef.h>

#include "csv.h"
#include "output.h"
#include "results.h"
#include "sweep.h"

/* Stages whose wall time a run records, for --timings. */
enum vr_stage { VR_ST_LOAD, VR_ST_SOLVE, VR_ST_RESPONSE, VR_ST_ANALYSES, VR_ST_COUNT };

/* One analysed case: owns every piece that r points at. */
/* What a template shows that needs an analysis beyond the steady state
 * (registries in the render layer say which entry needs which). */
enum vr_need {
	VR_NEED_FRF = 1u << 0,	     /* frequency response sweep */
	VR_NEED_SPEED = 1u << 1,     /* run-up over motor speed */
	VR_NEED_TRANSIENT = 1u << 2, /* start-up from rest */
	VR_NEED_MEASURES = 1u << 3,  /* sensitivities and what-ifs */
	VR_NEED_ALL = (1u << 4) - 1,
};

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
	struct vr_participation *participation; /* of the support direction: translations 1 */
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

#endif
