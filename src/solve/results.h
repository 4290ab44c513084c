/* results — everything computed for one case, as the drawing and writing
 * stages read it.
 *
 * A bundle of borrowed pointers: the pipeline (analyse.c) owns each piece
 * and frees it; renderers and exporters only read.  A NULL analysis was not
 * asked for by the case or the template (or was left out with a warning).
 */
#ifndef VR_RESULTS_H
#define VR_RESULTS_H

#include <stdint.h>

#include "case.h"
#include "cmodes.h"
#include "critical.h"
#include "elements.h"
#include "measures.h"
#include "modal.h"
#include "model.h"
#include "reference.h"
#include "response.h"
#include "sweep.h"
#include "transient.h"

/* Everything computed for one case, as the drawing and writing stages read
 * it.  Borrowed pointers. */
/* A parameter study (the case's study:): at each value, the lowest elastic
 * natural frequencies and the tracked DOFs' steady amplitudes. */
#define VR_STUDY_FREQS 6
struct vr_study_result {
	char parameter[128], unit[16]; /* its path, and the unit of its values */
	size_t n, nf, ntrack;	       /* values; frequencies and tracked DOFs at each */
	size_t track[8];
	double nominal; /* the case's own value (after any --set) */
	double *values; /* n */
	double *freq;	/* n*nf, Hz (0 where a value has fewer elastic modes) */
	double *amp;	/* n*ntrack, m (NULL without excitation) */
};

struct vr_results {
	const struct vr_case *c;
	const struct vr_model *model;
	const struct vr_modal *modes;
	const struct vr_harmonic *h;
	const struct vr_harmonic *const *oh; /* c->norders steady states of the other forcing orders */
	const double *peak;		     /* n: largest |x(t)| of all orders together, or NULL (one order) */
	const double *p2p;		 /* n: max x(t) - min x(t) of all orders together, or NULL (one order: 2 A) */
	const struct vr_ref_result *ref; /* comparison with the case's reference, or NULL */
	const struct vr_sweep *frf;	 /* frequency response, or NULL */
	const struct vr_transfer *transfer;   /* frequency_response.inputs: H_kj, or NULL */
	const struct vr_sweep *speed;	      /* run-up over motor speed, or NULL */
	const struct vr_transient *transient; /* start-up from rest, or NULL */
	const struct vr_measures *measures;   /* sensitivities and what-ifs, or NULL */
	const struct vr_cmodes *cmodes; /* damped modes (dashpots, all modes solved, n <= VR_DIRECT_MAX), or NULL */
	const struct vr_participation *participation; /* participation factors, effective masses */
	const struct vr_elements *elements;  /* each spring's and dashpot's motion and force (topology), or NULL */
	const struct vr_criticals *critical; /* critical speeds and the run-up's resonances (with a run-up), or NULL */
	const struct vr_study_result *study; /* the parameter study, or NULL */
	double caughey;			     /* damping-model check (vr_response_caughey) */
	const size_t *csv_cols;		     /* ncsv DOFs the CSVs hold, ascending (ncsv == c->n: every one) */
	size_t ncsv;
};

/* How many DOFs the CSVs hold: r->csv_cols, or every one when no run chose
 * them (results put together by hand), and the name of the i-th. */
static inline size_t vr_results_csv_ncols(const struct vr_results *r)
{
	return r->csv_cols ? r->ncsv : r->c->n;
}

static inline const char *vr_results_csv_name(const struct vr_results *r, size_t i)
{
	return r->c->names[r->csv_cols ? r->csv_cols[i] : i];
}

/* The DOF that vibrates most: the steady state's largest amplitude, or with
 * several forcing orders the largest peak of their sum; among the
 * translations (metres), a rotation only where no translation moves:
 * radians and metres are never ranked against each other. */
static inline size_t vr_results_largest(const struct vr_results *r)
{
	size_t big = SIZE_MAX;
	for (int pass = 0; pass < 2 && big == SIZE_MAX; pass++)
		for (size_t j = 0; j < r->c->n; j++) {
			double a = r->peak ? r->peak[j] : r->h->amp[j];
			bool kind = vr_case_kind(r->c, j) == (pass ? VR_ROTATION : VR_TRANSLATION);
			if (kind && a > 0 && (big == SIZE_MAX || a > (r->peak ? r->peak[big] : r->h->amp[big])))
				big = j;
		}
	return big == SIZE_MAX ? r->h->largest : big;
}

/* DOF j's quantity dim (a translation's: VR_DIM_LENGTH, ...) as printed
 * for values up to maxabs: the scale, and the unit into unit. */
static inline double vr_results_unit(const struct vr_results *r, size_t j, enum vr_dim dim, double maxabs, char *unit,
				     size_t size)
{
	return vr_units_pick(r->c->shown, vr_case_dim(r->c, j, dim), maxabs, unit, size);
}

/* The same for the k DOFs idx (NULL: 0 .. k-1) on one scale; DOF j's own
 * unit on it comes from vr_results_unit_of. */
static inline double vr_results_units(const struct vr_results *r, const size_t *idx, size_t k, enum vr_dim dim,
				      double maxabs, char *unit, size_t size)
{
	enum vr_dim dims[VR_MAX_DOF];
	for (size_t i = 0; i < k && i < VR_MAX_DOF; i++)
		dims[i] = vr_case_dim(r->c, idx ? idx[i] : i, dim);
	return vr_units_pick_mixed(r->c->shown, dims, k < VR_MAX_DOF ? k : VR_MAX_DOF, maxabs, unit, size);
}

static inline void vr_results_unit_of(const struct vr_results *r, const size_t *idx, size_t k, size_t j,
				      enum vr_dim dim, double maxabs, char *unit, size_t size)
{
	enum vr_dim dims[VR_MAX_DOF];
	for (size_t i = 0; i < k && i < VR_MAX_DOF; i++)
		dims[i] = vr_case_dim(r->c, idx ? idx[i] : i, dim);
	vr_units_member(r->c->shown, dims, k < VR_MAX_DOF ? k : VR_MAX_DOF, vr_case_dim(r->c, j, dim), maxabs, unit,
			size);
}

/* A DOF's coordinate symbol: x for a translation, θ for a rotation. */
static inline const char *vr_results_coord(const struct vr_results *r, size_t j)
{
	return vr_case_kind(r->c, j) == VR_ROTATION ? "θ" : "x";
}

#endif
