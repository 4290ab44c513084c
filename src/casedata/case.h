/* case — a case: the validated, location-annotated description of a model.
 *
 * The data type every layer above reads (input/caseload.h builds it from
 * a case file; the solver and the pipeline read it, never the YAML): a
 * struct vr_case that names
 * every degree of freedom, holds the raw masses/springs or matrices exactly as
 * written (scaled), the damping ratios, the excitation as complex force phasors
 * and the analysis settings; every value that a later stage may reject keeps
 * its source location.  The case stage checks types, keys, names and ranges;
 * it never assembles or solves (that is model's and modal's job), so it cannot
 * know about, say, positive definiteness.  Errors are VR_E_DATA with
 * FILE:LINE:COL pointing at the offending YAML node.
 */
#ifndef VR_CASE_H
#define VR_CASE_H

#include "quantity.h"
#include <stdbool.h>
#include <stddef.h>

#include "diag.h"
#include "units.h"

/* Limits on what a case file may ask of us, checked while the file is first
 * scanned, before any tree is built: each refusal is quick and bounded. */
#define VR_CASE_MAX_BYTES  ((size_t)16 << 20) /* larger case files are refused */
#define VR_MAX_DEPTH	   64		      /* nesting of lists and mappings */
#define VR_MAX_NODES	   4000000	      /* YAML nodes, counting alias expansion */
#define VR_MAX_SCALAR	   65536	      /* bytes in one scalar */
#define VR_MAX_DOF	   5000		      /* dense O(n^3) solve: refused above */
#define VR_MAX_SAMPLES	   1000000	      /* time-history samples */
#define VR_GROUND	   ((size_t)-1)	      /* spring end fixed to the floor */
#define VR_FRF_TRANSMITTED 3		      /* frequency_response.quantity: transmitted_force */
#define VR_FRF_PAIRS	   8		      /* frequency_response.inputs and .outputs: at most this many each */

struct vr_loc {
	size_t line; /* 1-based */
	size_t col;  /* 1-based */
};

struct vr_spring {
	char *name;	   /* may be NULL (the key is optional) */
	size_t a, b;	   /* DOF indices, b (or a) may be VR_GROUND */
	double stiffness;  /* N/m, >= 0 */
	double damping;	   /* N s/m, >= 0 */
	size_t support;	   /* a grounded spring: the support (index) its floor end moves with, SIZE_MAX: fixed */
	struct vr_loc loc; /* the spring's mapping */
	/* an end on a rigid body off its centre ({body, offset}): the point
	 * moves x + arm theta, with theta the body's rotation DOF ra (rb);
	 * VR_GROUND where the end has no lever */
	size_t ra, rb;
	double arm_a, arm_b; /* m */
};

/* A rigid body of bodies: two DOFs, its centre's translation (dof) and its
 * rotation (dof + 1, named NAME_pitch). */
struct vr_body {
	size_t dof;
	struct vr_loc loc;
};

/* One entry of excitation.forces. */
struct vr_force {
	size_t dof;
	bool unbalance;	   /* amp is m e, kg m (else a fixed amplitude, N) */
	double amp, phase; /* as written (phase rad) */
	double order;	   /* multiple of the running speed it acts at (1: the running speed) */
	struct vr_loc loc;
	size_t rot; /* a force on a body off its centre: the rotation DOF its moment arm * F acts on, else VR_GROUND */
	double arm; /* m */
};

/* The forces at one order besides the running speed, summed like the
 * order-1 phasors of struct vr_case. */
#define VR_MAX_ORDERS 8
struct vr_order {
	double order;	     /* > 0, != 1 */
	double *f_re, *f_im; /* n fixed-amplitude phasors, N */
	double *u_re, *u_im; /* n unbalance phasors, kg m (force u w^2 at w = order x running speed) */
};

/* A support: a part of the floor that moves on its own.  Topology cases
 * have one per base entry (its springs name it); matrix cases one per
 * matrices.ground entry, with the force it puts on each DOF per metre (per
 * m/s) of its motion. */
struct vr_support {
	char *name;	   /* matrix form, ground: [{name, ...}]: its name; NULL otherwise */
	double *k, *c;	   /* matrix form: n each, N/m and N s/m (c may be NULL); NULL: K's and C's row sums */
	double y_re, y_im; /* its motion's phasor in the base quantity (m, m/s or m/s^2); 0 + 0i: fixed */
	bool moved;	   /* a base entry moves it */
	struct vr_loc loc; /* the ground (matrix form) or base (topology) entry */
};

/* damping.rayleigh: C = alpha M + beta K as modal ratios
 * zeta_k = alpha / (2 w_k) + beta w_k / 2, given or fitted to two modes'
 * ratios (the analysis resolves the fit once it has the modes). */
struct vr_rayleigh {
	bool on, fit;
	double alpha, beta; /* 1/s and s; the fit's once resolved */
	size_t mode[2];	    /* the fit: 0-based modes, ascending */
	double ratio[2];    /* and their ratios */
	struct vr_loc loc;  /* the rayleigh mapping */
};

enum vr_form {
	VR_FORM_TOPOLOGY, /* masses: + springs: */
	VR_FORM_MATRICES, /* matrices: */
};

enum vr_speed_kind {
	VR_SPEED_RPM,	/* speed_rpm: omega = 2 pi N / 60 */
	VR_SPEED_OMEGA, /* omega: rad/s */
	VR_SPEED_HZ,	/* frequency_hz: omega = 2 pi f */
};

struct vr_refvalue {
	enum vr_quantity quantity;
	size_t mode;	   /* 0-based, for mode quantities */
	size_t dof;	   /* 0-based, for mode_shape, amplitude, phase */
	size_t row, col;   /* 0-based, for matrix entries */
	double value;	   /* as printed, in the quantity's unit */
	double tolerance;  /* relative */
	char *note;	   /* the case's own note, or NULL */
	struct vr_loc loc; /* the value's mapping */
};

struct vr_reference {
	char *source;	  /* citation, or NULL */
	double tolerance; /* default relative tolerance */
	bool overlay;	  /* draw the printed response over ours */
	struct vr_refvalue *values;
	size_t nvalues;
};

/* The deliverable's front matter (the case's report: block); every field
 * optional, NULL when absent.  date: YYYY-MM-DD as written; absent, the
 * report is dated by the run (SOURCE_DATE_EPOCH, else today). */
struct vr_front {
	char *project, *client, *author, *checker, *revision, *date;
};

/* study: one parameter varied over values, the modes (and the steady
 * state) solved at each. */
struct vr_study {
	bool on;
	char *parameter; /* its path (caseset.h), resolved by the analysis */
	double *values;	 /* nvalues, in the parameter's unit */
	size_t nvalues;
	size_t track[8];     /* DOFs whose amplitude is followed */
	size_t ntrack;	     /* 0: the largest responder */
	struct vr_loc loc;   /* the study mapping */
	struct vr_loc loc_v; /* its values */
};

struct vr_case {
	char *path;	      /* as given on the command line */
	unsigned char *bytes; /* the nbytes parsed (its checksum is the report's footer) */
	size_t nbytes;
	char *title;	   /* required, non-empty */
	char *description; /* optional, NULL when absent */
	char *source;	   /* optional citation, NULL when absent */
	struct vr_front front;
	struct vr_study study;
	enum vr_form form;
	size_t n;		      /* degrees of freedom, 1..VR_MAX_DOF */
	char **names;		      /* n identifiers, DOF order */
	char **labels;		      /* n display texts (= names unless given) */
	struct vr_loc *dof_loc;	      /* n locations of each mass (or label) */
	enum vr_kind *kind;	      /* n: what each coordinate measures (a translation, m, or a rotation, rad) */
	size_t nkinds;		      /* entries of matrices.kinds as read (n once checked) */
	struct vr_units_shown *shown; /* the units the report prints in (the case's units:), NULL: SI */

	/* topology form */
	double *mass;		   /* n masses, kg (topology form; NULL otherwise) */
	struct vr_spring *springs; /* nsprings, in file order */
	size_t nsprings;
	struct vr_body *bodies; /* nbodies rigid bodies, after the masses in DOF order */
	size_t nbodies;

	/* matrix form: row-major n*n, already multiplied by the scale factors */
	double *M, *K, *C; /* C may be NULL */
	struct vr_loc loc_M, loc_K, loc_C;

	double *zeta; /* n modal damping ratios in mode order, >= 0 (Rayleigh's, once the modes are known) */
	struct vr_loc loc_zeta;
	struct vr_rayleigh rayleigh;

	bool excited; /* an excitation: block; false: a modal analysis (omega 0, no forces) */
	enum vr_speed_kind speed_kind;
	double speed_value; /* as written, in its own unit */
	double omega;	    /* forcing frequency, rad/s, > 0 (0 when not excited) */
	struct vr_loc loc_speed;
	double *force_re; /* n: F_j(t) = Im((re + i im) e^{i w t}), N: the forces of fixed amplitude */
	double *force_im;
	double *unb_re;		 /* n: rotating unbalance m e, kg m, as a phasor: its force is (re + i im) w^2 */
	double *unb_im;		 /* (both NULL when the case has none) */
	double *force_amp;	 /* n: the net amplitude at each DOF at the running speed (unbalance included), N */
	double *force_phase;	 /* n: the net phase at each DOF, rad */
	struct vr_force *forces; /* nforces, as written: what the phasors above are summed from */
	size_t nforces;
	struct vr_order orders[VR_MAX_ORDERS]; /* the forces at other orders, in first-written order */
	size_t norders;

	double t_start, t_end;	   /* time-history window, s */
	bool t_end_given;	   /* analysis.time.end (else ten forcing periods) */
	size_t samples;		   /* >= 2, both ends included */
	struct vr_loc loc_samples; /* where each count was given, else its analysis (0:0 when neither) */
	struct vr_loc loc_frf_points, loc_sweep_points, loc_transient_samples;
	bool exploded_given;	 /* analysis.exploded was set */
	struct vr_reference ref; /* reference values (nvalues = 0 when none) */

	/* excitation.base: floor motion, one phasor per support in the base
	 * quantity q(t) = Q sin(w t + phase), held at that amplitude at every
	 * frequency; the model turns it into forces (k + i w c) y */
	bool base_given;
	size_t base_power; /* what is given: displacement (0), velocity (1) or acceleration (2) */
	struct vr_support *supports;
	size_t nsupports;
	bool ground_given;	  /* matrix form: matrices.ground said how the floor pushes */
	struct vr_loc loc_ground; /* matrices.ground, or the matrices when absent */

	size_t modes; /* analysis.modes: solve the lowest this many (0 = all n) */
	struct vr_loc loc_modes;

	/* optional analyses (0 in a field means "choose from the modes") */
	bool frf_on;		 /* analysis.frequency_response */
	double frf_from, frf_to; /* Hz */
	size_t frf_points;
	bool frf_log;	  /* log-spaced frequencies (default) */
	size_t frf_power; /* the response it shows: displacement (0), velocity (1), acceleration (2),
			   * or VR_FRF_TRANSMITTED: the force into the floor */
	size_t frf_in[VR_FRF_PAIRS], nfrf_in;	/* frequency_response.inputs: unit forces, one at a time */
	size_t frf_out[VR_FRF_PAIRS], nfrf_out; /* .outputs: where each H_kj is read (default: the inputs) */
	bool sweep_on;				/* analysis.speed_sweep */
	double sweep_from, sweep_to;		/* rpm */
	size_t sweep_points;
	double sweep_margin;	   /* separation band, fraction of each natural frequency */
	bool transient_on;	   /* analysis.transient */
	double transient_duration; /* s */
	size_t transient_samples;
	double *x0, *v0; /* analysis.transient.initial: n each, m and m/s (both NULL: from rest) */
	struct vr_loc loc_initial;
	bool measures_on; /* analysis.measures */
	bool measures_target_given;
	size_t measures_target; /* DOF whose amplitude the measures reduce */
	size_t exploded[2];	/* DOF indices */
	bool csv_all;		/* analysis.csv: all (every DOF in the CSVs; else what the report draws and names) */
	bool allow_cost;	/* analysis.allow_cost: run above the cost ceiling (cost.h) */
};

/* The name of an element's end: a mass, or "ground" (VR_GROUND). */
static inline const char *vr_case_end_name(const struct vr_case *c, size_t j)
{
	return j == VR_GROUND ? "ground" : c->names[j];
}

/* The applied force phasor on DOF j at forcing frequency w (rad/s): the
 * fixed forces plus m e w^2 of any rotating unbalance, N.  (Floor motion
 * pushes through the model's grounded elements, not here.)  Inline: the
 * solver reads the case's data without linking the parser. */
static inline void vr_case_force_at(const struct vr_case *c, size_t j, double w, double *re, double *im)
{
	*re = c->force_re[j] + (c->unb_re ? c->unb_re[j] * (w * w) : 0);
	*im = c->force_im[j] + (c->unb_im ? c->unb_im[j] * (w * w) : 0);
}

/* The displacement phasor of support s at w (rad/s, > 0), m: its given
 * motion over (i w)^p for a velocity (p = 1) or acceleration (p = 2). */
static inline void vr_case_floor_at(const struct vr_case *c, size_t s, double w, double *re, double *im)
{
	double yr = c->supports[s].y_re, yi = c->supports[s].y_im;
	*re = c->base_power == 0 ? yr : c->base_power == 1 ? yi / w : -yr / (w * w);
	*im = c->base_power == 0 ? yi : c->base_power == 1 ? -yr / w : -yi / (w * w);
}

/* Sum the force list into the phasors (force_re/_im, unb_re/_im) and the
 * net amplitude and phase at the running speed; after any change to a
 * force or the speed.  VR_E_NOMEM only. */
enum vr_status vr_case_forcing(struct vr_case *c, struct vr_diag *d);

/* The largest support motion's amplitude, in the base quantity. */
double vr_case_base_peak(const struct vr_case *c);

void vr_case_free(struct vr_case *c);

/* Index of the DOF whose name (or, failing that, label) is s; SIZE_MAX if none. */
size_t vr_case_find_dof(const struct vr_case *c, const char *s);

/* A spring's stretch as a weighted sum of DOFs, sum w[i] x[dof[i]]: end a
 * counts +1, end b -1, and a body end's lever adds arm x its rotation;
 * the floor has no term.  Returns how many terms (at most 4). */
static inline size_t vr_case_spring_terms(const struct vr_spring *sp, size_t dof[4], double w[4])
{
	size_t k = 0;
	const size_t e[4] = {sp->a, sp->ra, sp->b, sp->rb};
	const double v[4] = {1, sp->arm_a, -1, -sp->arm_b};
	for (int i = 0; i < 4; i++)
		if (e[i] != VR_GROUND && (i % 2 == 0 || v[i] != 0)) {
			dof[k] = e[i];
			w[k++] = v[i];
		}
	return k;
}

/* A grounded spring's pull from the floor along its terms: the floor's
 * motion y pushes DOF dof[i] with w[i] (k + i w c) y (signed for whichever
 * end is the floor).  Returns how many terms. */
static inline size_t vr_case_floor_terms(const struct vr_spring *sp, size_t dof[4], double w[4])
{
	size_t nt = vr_case_spring_terms(sp, dof, w);
	for (size_t t = 0; sp->b != VR_GROUND && t < nt; t++)
		w[t] = -w[t]; /* the floor is end a: its stretch counts against end b */
	return nt;
}

/* DOF j's kind (a hand-built case without kinds is all translations). */
static inline enum vr_kind vr_case_kind(const struct vr_case *c, size_t j)
{
	return c->kind ? c->kind[j] : VR_TRANSLATION;
}

/* The quantity dim (a translation's) at DOF j: an angle for a rotation's
 * length, ... */
static inline enum vr_dim vr_case_dim(const struct vr_case *c, size_t j, enum vr_dim dim)
{
	return vr_units_of_kind(dim, vr_case_kind(c, j));
}

#endif
