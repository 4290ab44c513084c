/* analyse — the pipeline; see analyse.h for the contract.
 *
 * Each stage is a call down into its module; what is decided here is only
 * which analyses run, over which ranges (chosen from the modes when the case
 * leaves them open), and which failures of an analysis nobody asked for in
 * the case become a warning instead of an error.
 */
#include "analyse.h"
#include "threads.h"

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "caseload.h"
#include "caseset.h"
#include "cost.h"
#include "participation.h"
#include "stage.h"
#include "cplx.h"
#include "export.h"
#include "transient.h"

/* An analysis only the template asks for is left out, with a warning, when
 * its estimated arithmetic exceeds VR_ANALYSIS_FLOPS: a sweep that needs a
 * complex n x n solve per point (dashpots on a large model), or Newmark on
 * the full system.  Asked for in the case, it runs whatever it costs. */
#define VR_ANALYSIS_FLOPS 1e12

double vr_analyse_wall(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void lap(struct vr_run *run, enum vr_stage st, double *last)
{
	double now = vr_analyse_wall();
	run->stage[st] += now - *last;
	*last = now;
}

/* An analysis the case did not ask for (only the template shows it) that
 * cannot be done, e.g. a sweep through an undamped resonance, is a warning:
 * the report leaves it out. */
static enum vr_status optional(bool asked, enum vr_status s, const struct vr_case *c, const char *what,
			       struct vr_diag *d)
{
	if (!s || asked || s != VR_E_DATA)
		return s;
	char msg[sizeof d->msg];
	snprintf(msg, sizeof msg, "%s", d->msg);
	vr_diag_clear_error(d);
	vr_warn(d, c->path, 0, 0, "%s left out of the report: %s", what, msg);
	return VR_OK;
}

static bool affordable(double flops, const struct vr_case *c, const char *what, struct vr_diag *d)
{
	if (flops <= VR_ANALYSIS_FLOPS)
		return true;
	vr_warn(d, c->path, 0, 0,
		"%s left out of the report: about %.2g floating-point operations with the dashpots of %zu DOF "
		"(ask for it under analysis: to run it anyway, or give fewer points)",
		what, flops, c->n);
	return false;
}

/* What every analysis shares: the run, where its CSVs go, the cost of one
 * sweep point, the sweep grid (one buffer for both sweeps). */
struct ctx {
	struct vr_run *run;
	const struct vr_analyse_opts *o;
	struct vr_out *csv;
	const double *Cp;      /* physical dampers, or NULL */
	struct vr_dashpots dp; /* their directions in modal coordinates, for every sweep */
	struct vr_forcing f;
	double point;	 /* flops of one sweep point (point_cost; -1 until then) */
	double wlo, whi; /* lowest elastic and highest natural frequency (with the forcing), rad/s */
	double *grid;
	struct vr_diag *d;
};

/* One streamed CSV: opened before its analysis runs (when CSV is asked for),
 * finished after it, dropped when the analysis is left out. */
struct stream {
	struct vr_csv_rows *er;
	struct vr_rows rows;
	size_t power, n; /* a sweep shown as velocity (1) or acceleration (2) */
	double *buf;	 /* 2n: one row so scaled */
};

/* A streamed sweep row so converted on its way to the CSV. */
static enum vr_status power_row(void *ctx, double w, const double *v, const double *lag, struct vr_diag *d)
{
	struct stream *st = ctx;
	double *amp = st->buf, *lg = lag ? st->buf + st->n : NULL;
	memcpy(amp, v, st->n * sizeof *amp);
	if (lg)
		memcpy(lg, lag, st->n * sizeof *lg);
	vr_sweep_to_power(w, st->power, amp, lg, st->n);
	return vr_csv_row(st->er, w, amp, lg, d);
}

/* The held arrays of a sweep, likewise. */
static void power_sweep(struct vr_sweep *sw, size_t power)
{
	sw->power = power;
	for (size_t p = 0; power && p < sw->npts; p++)
		vr_sweep_to_power(sw->omega[p], power, sw->amp + p * sw->nkeep, sw->phase + p * sw->nkeep, sw->nkeep);
}

/* A CSV of rows rows streamed as an analysis runs: refused first when it
 * would not fit (located at the count that makes it, as --check does too),
 * then opened when CSV is asked for.  Columns: x, each DOF the CSVs hold,
 * and (lags) each one's lag. */
static enum vr_status stream_open(const struct ctx *x, const char *name, const char *xhead, double xscale, bool lags,
				  size_t power, size_t rows, struct vr_loc at, struct stream *st)
{
	const struct vr_results *r = &x->run->r;
	size_t n = r->c->n;
	enum vr_status s;
	*st = (struct stream){.power = power, .n = n};
	if (x->o->stream_csv && (s = vr_csv_fits(r->c->path, at, name, rows, 1 + (lags ? 2 : 1) * r->ncsv, x->d)))
		return s;
	if (!x->csv)
		return VR_OK;
	if (power && !(st->buf = calloc(2 * n, sizeof *st->buf)))
		return vr_fail(x->d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	s = vr_csv_rows_open(x->csv, name, xhead, xscale, r, lags, &st->er, x->d);
	st->rows = power ? (struct vr_rows){power_row, st} : (struct vr_rows){vr_csv_row, st->er};
	return s;
}

/* Finish the stream of an analysis that returned s (and produced *done). */
static enum vr_status stream_end(struct ctx *x, struct stream *st, enum vr_status s, bool done)
{
	free(st->buf);
	st->buf = NULL;
	if (s || !done) {
		vr_csv_rows_discard(x->csv, st->er);
		return s;
	}
	struct vr_run *run = x->run;
	if (st->er && run->nstreams < sizeof run->streams / sizeof run->streams[0]) {
		run->streams[run->nstreams++] = st->er; /* its rows are written while the run goes on */
		return VR_OK;
	}
	return vr_csv_rows_close(x->csv, st->er, x->d);
}

enum vr_status vr_analyse_streams_close(struct vr_run *run, struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	for (size_t i = 0; i < run->nstreams; i++) {
		enum vr_status s2 = vr_csv_rows_close(run->out, run->streams[i], d);
		s = s ? s : s2;
	}
	run->nstreams = 0;
	return s;
}

/* The force into the floor at every sweep point, read off each whole row
 * (the sweep holds only the largest responders), then the row handed on. */
struct floor_force {
	const struct vr_case *c;
	double *amp, *lag; /* npts */
	double *x;	   /* 2n: the row's phasors */
	size_t p;
	struct vr_rows next;
};

static enum vr_status floor_force_row(void *ctx, double w, const double *amp, const double *lag, struct vr_diag *d)
{
	struct floor_force *ff = ctx;
	size_t n = ff->c->n;
	for (size_t j = 0; j < n; j++) { /* A sin(wt - lag): the phasor A e^{-i lag} */
		ff->x[j] = amp[j] * cos(lag[j]);
		ff->x[n + j] = -amp[j] * sin(lag[j]);
	}
	double tr, ti;
	vr_elements_floor_force(ff->c, vr_elements_floor_kind(ff->c), w, ff->x, ff->x + n, &tr, &ti);
	ff->amp[ff->p] = hypot(tr, ti);
	ff->lag[ff->p] = ff->amp[ff->p] > 0 ? -atan2(ti, tr) : 0;
	ff->p++;
	return ff->next.row ? ff->next.row(ff->next.ctx, w, amp, lag, d) : VR_OK;
}

/* The DOFs a sweep's rows are read at: those it holds and those its CSV
 * writes (ascending, into need; its count).  Every DOF (0) for the force
 * into the floor, which reads the grounded springs' ends. */
static size_t sweep_rows(const struct ctx *x, size_t npts, bool force, size_t *need)
{
	const struct vr_run *run = x->run;
	size_t n = run->c->n, *keep = need + n, nk = force ? n : vr_sweep_keep(run->h, n, npts, keep), a = 0, b = 0,
	       m = 0;
	if (nk == n)
		return 0;
	/* merge the held (ascending) with the CSV's columns (ascending) */
	size_t nc = x->csv ? run->r.ncsv : 0;
	while (a < nk || b < nc) {
		size_t ka = a < nk ? keep[a] : SIZE_MAX, cb = b < nc ? run->r.csv_cols[b] : SIZE_MAX;
		need[m++] = ka < cb ? ka : cb;
		a += ka <= cb;
		b += cb <= ka;
	}
	return m;
}

static enum vr_status sweep(struct ctx *x, bool asked, size_t npts, struct vr_loc at, const char *csv,
			    const char *xhead, double xscale, size_t power, const char *what, struct vr_sweep **out)
{
	struct vr_run *run = x->run;
	const struct vr_case *c = run->c;
	bool force = power == VR_FRF_TRANSMITTED;
	struct stream st;
	enum vr_status s;
	if ((s = stream_open(x, csv, xhead, xscale, true, force ? 0 : power, npts, at, &st)))
		return s;
	struct floor_force ff = {c, force ? calloc(2 * npts + 2 * c->n, sizeof *ff.amp) : NULL, NULL, NULL, 0, st.rows};
	if (force && !ff.amp)
		return stream_end(x, &st, vr_fail(x->d, VR_E_NOMEM, NULL, 0, 0, "out of memory"), false);
	ff.lag = force ? ff.amp + npts : NULL;
	ff.x = force ? ff.amp + 2 * npts : NULL;
	struct vr_rows rows = force ? (struct vr_rows){floor_force_row, &ff} : st.rows;
	size_t *need = malloc(2 * c->n * sizeof *need), nneed = need ? sweep_rows(x, npts, force, need) : 0;
	s = vr_sweep_run(c->n, run->model->M, run->model->K, x->Cp, &x->dp, run->modes, c->zeta, &x->f, x->grid, npts,
			 run->h, nneed ? need : NULL, nneed, &rows, &x->o->progress, out, x->d);
	free(need);
	if (!s && *out && force) { /* the held displacements stay; the figure shows the force */
		(*out)->tf_amp = ff.amp;
		(*out)->tf_lag = ff.lag;
		(*out)->power = VR_FRF_TRANSMITTED;
		ff.amp = NULL;
	} else if (!s && *out) {
		power_sweep(*out, power);
	}
	free(ff.amp);
	return stream_end(x, &st, optional(asked, s, c, what, x->d), *out);
}

/* The cost of a sweep point, the dashpots' factor worked out first (once,
 * and only for a sweep that may run): the correction, one complex LU of
 * order n, or almost nothing. */
static enum vr_status point_cost(struct ctx *x)
{
	const struct vr_run *run = x->run;
	if (x->point >= 0)
		return VR_OK;
	enum vr_status s = vr_sweep_dashpots(run->c->n, x->Cp, run->modes, &x->dp, x->d);
	x->point = s ? 0 : vr_sweep_point_flops(run->c->n, run->modes, x->Cp, &x->dp);
	return s;
}

/* Whether a sweep runs (*run): asked for in the case, or shown by the
 * template (need) and affordable at npts points; the dashpots' factor is
 * ready when it does. */
static enum vr_status sweep_runs(struct ctx *x, bool asked, unsigned need, size_t npts, const char *what, bool *run)
{
	*run = false;
	if (!asked && !(x->o->plan & need))
		return VR_OK;
	enum vr_status s = point_cost(x);
	*run = !s && (asked || affordable(x->point * (double)npts, x->run->c, what, x->d));
	return s;
}

/* The frequency response functions the case asks for, on the frequency
 * response's grid. */
static enum vr_status transfer(struct ctx *x)
{
	struct vr_run *run = x->run;
	const struct vr_case *c = run->c;
	return vr_sweep_transfer(c->n, run->model->M, run->model->K, x->Cp, &x->dp, run->modes, c->zeta,
				 run->frf->omega, run->frf->npts, run->h, c->frf_in, c->nfrf_in, c->frf_out,
				 c->nfrf_out, c->frf_power, &x->o->progress, &run->transfer, x->d);
}

/* With the lowest modes only, a sweep above the highest of them misses
 * the resonances beyond it (and shows none that the model lacks only
 * because the residual vectors stand in): by default it stops there, and
 * a range asked beyond it is warned about. */
static bool truncated(const struct ctx *x)
{
	return x->run->modes->count < x->run->c->n;
}

static void beyond_modes(struct ctx *x, double top, const char *what, bool asked)
{
	const struct vr_modal *m = x->run->modes;
	double wn = m->omega[m->count - 1];
	if (truncated(x) && asked && top > wn * (1 + 1e-9))
		vr_warn(x->d, x->run->c->path, x->run->c->loc_modes.line, x->run->c->loc_modes.col,
			"the %s, %.4g rad/s, lies above the highest of the %zu modes solved, %.4g rad/s: above it the "
			"sweep leaves out the modes not solved (expected more modes, or a lower top)",
			what, top, m->count, wn);
}

static enum vr_status frequency_response(struct ctx *x)
{
	const struct vr_case *c = x->run->c;
	bool run;
	enum vr_status s = sweep_runs(x, c->frf_on, VR_NEED_FRF, c->frf_points, "frequency response", &run);
	if (s || !run)
		return s;
	double a = c->frf_from > 0 ? c->frf_from : 0.25 * x->wlo / (2 * M_PI);
	double b = c->frf_to > 0 ? c->frf_to : (truncated(x) ? 1 : 2) * x->whi / (2 * M_PI);
	beyond_modes(x, b * 2 * M_PI, "frequency response's top", c->frf_to > 0);
	if (!(b > a))
		b = 4 * a;
	for (size_t i = 0; i < c->frf_points; i++) {
		double u = (double)i / (double)(c->frf_points - 1);
		x->grid[i] = 2 * M_PI * (c->frf_log ? a * pow(b / a, u) : a + (b - a) * u);
	}
	s = sweep(x, c->frf_on, c->frf_points, c->loc_frf_points, "frequency-response.csv", "frequency_hz",
		  1 / (2 * M_PI), c->frf_power, "frequency response", &x->run->frf);
	return s || !x->run->frf || !c->nfrf_in ? s : transfer(x);
}

static enum vr_status speed_sweep(struct ctx *x)
{
	const struct vr_case *c = x->run->c;
	bool run;
	enum vr_status s = sweep_runs(x, c->sweep_on, VR_NEED_SPEED, c->sweep_points, "speed sweep", &run);
	if (s || !run)
		return s;
	double b = c->sweep_to > 0 ? c->sweep_to : (truncated(x) ? 1 : 1.5) * x->whi * 60 / (2 * M_PI);
	beyond_modes(x, b * 2 * M_PI / 60, "run-up's top speed", c->sweep_to > 0);
	double a = c->sweep_from > 0 ? c->sweep_from : b / 100; /* not 0: a free body has no static answer */
	for (size_t i = 0; i < c->sweep_points; i++)
		x->grid[i] = 2 * M_PI / 60 * (a + (b - a) * (double)i / (double)(c->sweep_points - 1));
	s = sweep(x, c->sweep_on, c->sweep_points, c->loc_sweep_points, "speed-sweep.csv", "speed_rpm", 60 / (2 * M_PI),
		  0, "speed sweep", &x->run->speed);
	if (s || !x->run->speed)
		return s;
	double orders[VR_MAX_ORDERS + 1] = {1}; /* 1x always, then every order the case forces at */
	for (size_t k = 0; k < c->norders; k++)
		orders[k + 1] = c->orders[k].order;
	return vr_critical_find(x->run->modes, x->run->speed, &x->f, x->run->h->modal_c, c->omega, orders,
				c->norders + 1, c->sweep_margin, &x->run->critical, x->d);
}

/* How long a history runs: as asked, else until the slowest free
 * vibration decays by 1000, within 10..200 periods of the forcing (of the
 * lowest elastic mode for a free vibration). */
static enum vr_status history_length(struct ctx *x, double *dur, struct vr_diag *d)
{
	const struct vr_run *run = x->run;
	const struct vr_case *c = run->c;
	const struct vr_modal *modes = run->modes;
	size_t nm = modes->count, first = modes->rigid < nm ? modes->rigid : 0;
	double *mc = calloc(modes->basis, sizeof *mc), slow = (double)INFINITY;
	if (!mc)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s = vr_response_modal_c(c->n, x->Cp, modes, c->zeta, mc, d);
	for (size_t k = first; !s && k < nm; k++)
		if (mc[k] > 0)
			slow = fmin(slow, mc[k] / 2);
	free(mc);
	double w = run->h ? run->h->omega : modes->omega[first], T = w > 0 ? 2 * M_PI / w : 1;
	*dur = c->transient_duration > 0 ? c->transient_duration : fmin(fmax(log(1000) / slow, 10 * T), 200 * T);
	return s;
}

static enum vr_status start_up(struct ctx *x)
{
	struct vr_run *run = x->run;
	const struct vr_case *c = run->c;
	const struct vr_modal *modes = run->modes;
	const struct vr_harmonic *h = run->h;
	if (!c->transient_on && !(x->o->plan & VR_NEED_TRANSIENT && h))
		return VR_OK;
	size_t nm = modes->count;
	double dur = 0;
	enum vr_status s;
	if ((s = history_length(x, &dur, x->d)))
		return s;
	bool exact = !x->Cp || run->r.caughey < 1e-8;
	if (!exact && (s = point_cost(x))) /* the dashpots' factor, shared with the sweeps */
		return s;
	/* Newmark: the step vr_transient_step picks for its accuracy; in modal
	 * coordinates O(N p) a step and Phi q a sample, else three passes over
	 * n x n matrices a step (counted 10x: memory-bound) */
	double nd = (double)c->n, wmax = fmax(h ? h->omega : 0, modes->omega[nm - 1]), p = (double)x->dp.p;
	for (size_t k = 0; h && k < c->norders; k++)
		wmax = fmax(wmax, run->oh[k]->omega);
	size_t sub;
	double err, per_step = p > 0 ? nd * (8 * p + 20) : 60 * nd * nd;
	vr_transient_step(wmax, dur, c->transient_samples, (double)INFINITY, &sub, &err); /* what 1e-6 would cost */
	double steps = (double)(c->transient_samples - 1) * (double)sub;
	double flops = p > 0 ? steps * per_step + (double)c->transient_samples * 2 * nd * nd
			     : steps * per_step + 2.0 / 3 * nd * nd * nd;
	if (!exact && c->n <= VR_STATE_MAX && nm == c->n) /* the state-space closed form: dgeev, then V e^{Lt} c */
		flops = 10 * 8 * nd * nd * nd + (double)c->transient_samples * 16 * nd * nd;
	if (!exact && !c->transient_on && !affordable(flops, c, "sudden-onset transient", x->d))
		return VR_OK;
	struct stream st;
	if ((s = stream_open(x, "transient.csv", "t", 1, false, 0, c->transient_samples, c->loc_transient_samples,
			     &st)))
		return s;
	struct vr_start start = {c->x0, c->v0};
	const double *hf[VR_MAX_ORDERS];
	for (size_t k = 0; k < c->norders; k++)
		hf[k] = run->order_force + 2 * c->n * k;
	struct vr_drive drive = {
		h,  run->model->f_re, run->model->f_im, c->norders, (const struct vr_harmonic *const *)run->oh,
		hf, run->peak};
	s = vr_transient_run(c->n, run->model->M, run->model->K, x->Cp, exact ? NULL : &x->dp, modes, c->zeta, &drive,
			     &start, dur, c->transient_samples, exact ? VR_TRANSIENT_MODAL : VR_TRANSIENT_STATE,
			     &st.rows, &run->transient, x->d);
	if (!s && run->transient->error > VR_TRANSIENT_TOL)
		vr_warn(x->d, c->path, c->loc_transient_samples.line, c->loc_transient_samples.col,
			"the transient's Newmark step %.3g s leaves an estimated error of %.2g of the peak (its "
			"fastest "
			"content, %.4g rad/s, drifts in phase over %.3g s; expected at most %g: fewer or lower modes, "
			"a "
			"shorter duration, or proportional damping for the exact form)",
			run->transient->step, run->transient->error, wmax, dur, VR_TRANSIENT_TOL);
	return stream_end(x, &st, s, run->transient);
}

/* The optional analyses: what the case asks for, plus what the plan shows.
 * With an output (CSV asked for), sweeps and histories are written while
 * computed. */
static enum vr_status analyses(struct vr_run *run, const struct vr_analyse_opts *o, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	const struct vr_model *m = run->model;
	const struct vr_modal *modes = run->modes;
	const struct vr_harmonic *h = run->h;
	size_t nm = modes->count, first = modes->rigid < nm ? modes->rigid : 0;
	const double *Cp = m->physical_damping ? m->C : NULL;
	struct ctx x = {run,
			o,
			o->stream_csv ? run->out : NULL,
			Cp,
			{0},
			vr_model_forcing(m, c),
			-1,
			modes->omega[first] > 0 || !h ? modes->omega[first] : h->omega,
			fmax(modes->omega[nm - 1], h ? h->omega : 0),
			NULL,
			d};
	size_t pts = c->frf_points > c->sweep_points ? c->frf_points : c->sweep_points;
	if (!(x.grid = calloc(pts, sizeof *x.grid)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s;
	/* the time response is written after the analyses: refused before them */
	if (o->stream_csv && h && (s = vr_csv_time_fits(&run->r, d)))
		goto done;
	if (!c->excited) { /* a modal analysis: at most a free vibration */
		s = start_up(&x);
		goto done;
	}
	if (!(s = frequency_response(&x)) && !(s = speed_sweep(&x)) && !(s = start_up(&x)) &&
	    (c->measures_on || (o->plan & VR_NEED_MEASURES))) {
		size_t target = c->measures_target_given ? c->measures_target : vr_measures_default_target(c, h);
		s = vr_measures_compute(c, m, modes, h, target, &run->measures, d);
	}
	if (!s && c->norders && (run->frf || run->speed || run->measures))
		vr_warn(d, c->path, 0, 0,
			"the sweeps and the what-ifs take the running speed's (1x) forcing only; the other %zu "
			"forcing order%s in the steady state, its time histories and the start-up",
			c->norders, c->norders > 1 ? "s are" : " is");
done:
	vr_sweep_dashpots_free(&x.dp);
	free(x.grid);
	return s;
}

/* The response as the source printed it, drawn over ours when the case asks. */
static enum vr_status overlay(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	size_t n = c->n;
	if (!(run->overlay = calloc(n * n + 2 * n, sizeof *run->overlay)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	if (vr_reference_overlay(c, run->modes->phi, run->overlay, run->overlay + n, run->overlay + 2 * n))
		return VR_OK;
	free(run->overlay);
	run->overlay = NULL;
	vr_warn(d, c->path, 0, 0,
		"reference overlay needs a modal_amplitude and a modal_phase for every mode; drawing without it");
	return VR_OK;
}

/* The damped modes when dashpots make the real ones incomplete: of the total
 * damping (the dashpots and the modal damping as a matrix), while the dense
 * state-space problem stays affordable. */
static enum vr_status damped_modes(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	const struct vr_model *m = run->model;
	size_t n = c->n;
	if (!m->physical_damping || run->modes->count < n || n > VR_DIRECT_MAX)
		return VR_OK;
	double *Ct = calloc(n * n, sizeof *Ct);
	if (!Ct)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s = vr_modal_damping_total(run->modes, m->M, c->zeta, m->C, Ct, d);
	if (!s)
		s = vr_cmodes_solve(n, m->M, m->K, Ct, &run->cmodes, d);
	free(Ct);
	return s;
}

/* The DOFs the CSVs hold: every one with analysis.csv: all, up to VR_KEEP
 * DOFs, or without a steady state; else what the report draws (the VR_KEEP
 * largest responders at the operating point) and what the case names (the
 * forced DOFs, the measures' target, the exploded pair, the study's
 * tracks): a 2000-DOF model wrote 522 MB of columns no figure showed. */
static enum vr_status csv_columns(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	const struct vr_model *m = run->model;
	size_t n = c->n, keep[VR_KEEP], nc = 0;
	bool *on = calloc(n, sizeof *on), all = c->csv_all || n <= VR_KEEP || !run->h;
	if (!on || !(run->csv_cols = malloc(n * sizeof *run->csv_cols))) {
		free(on);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	for (size_t i = 0, nk = all ? 0 : vr_response_largest_in_order(run->h, VR_KEEP, keep); i < nk; i++)
		on[keep[i]] = true;
	for (size_t j = 0; j < n; j++) {
		on[j] |= all || m->f_re[j] != 0 || m->f_im[j] != 0;
		for (size_t k = 0; k < c->norders; k++)
			on[j] |= run->order_force[2 * n * k + j] != 0 || run->order_force[2 * n * k + n + j] != 0;
	}
	if (c->measures_target_given)
		on[c->measures_target] = true;
	for (size_t i = 0; c->exploded_given && i < 2; i++)
		on[c->exploded[i]] = true;
	for (size_t k = 0; k < c->study.ntrack; k++)
		on[c->study.track[k]] = true;
	for (size_t j = 0; j < n; j++)
		if (on[j])
			run->csv_cols[nc++] = j;
	free(on);
	run->r.csv_cols = run->csv_cols;
	run->r.ncsv = nc;
	return VR_OK;
}

/* What the modes and, for an excited case, the steady state give: the
 * checks and the reference comparison.  A modal analysis has no h. */
static enum vr_status steady(struct vr_run *run, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	const struct vr_model *m = run->model;
	const double *Cp = m->physical_damping ? m->C : NULL;
	enum vr_status s;
	if ((c->excited && (s = vr_stage_forced(run, d))) || (s = damped_modes(run, d)) ||
	    (s = vr_stage_participation(run, d)))
		return s;
	run->r = (struct vr_results){.c = c,
				     .model = m,
				     .modes = run->modes,
				     .h = run->h,
				     .oh = (const struct vr_harmonic *const *)run->oh,
				     .peak = run->peak,
				     .p2p = run->p2p,
				     .elements = run->elements,
				     .cmodes = run->cmodes,
				     .participation = run->participation};
	if ((s = vr_reference_compare(&run->r, &run->ref, d)) || (s = csv_columns(run, d)))
		return s;
	run->r.caughey = vr_response_caughey(c->n, m->M, m->K, Cp);
	return VR_OK;
}

/* ---- parameter study --------------------------------------------- */

/* One study point: the case as the run read it (the same bytes, the same
 * --set), the parameter at v, then the run's own stages up to the steady
 * state, so that a point equals a run with one more --set. */
static enum vr_status study_point(const struct vr_run *main_run, const struct vr_analyse_opts *o,
				  const struct vr_param *p, size_t i, struct vr_study_result *sr, struct vr_diag *d)
{
	const struct vr_case *c0 = main_run->c;
	struct vr_run *run = calloc(1, sizeof *run);
	char why[400];
	if (!run)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s = vr_caseload_bytes(c0->path, c0->bytes, c0->nbytes, &run->c, d);
	for (size_t k = 0; !s && k < o->nsets; k++)
		s = vr_caseset_assign(run->c, o->sets[k], d);
	if (!s && !vr_caseset_apply(run->c, p, sr->values[i], why, sizeof why))
		s = vr_fail(d, VR_E_DATA, NULL, 0, 0, "%s", why);
	if (!s && !(s = vr_case_forcing(run->c, d)) && !(s = vr_model_assemble(run->c, &run->model, d)) &&
	    !(s = vr_stage_modes(run, d)) && !(s = vr_stage_rayleigh(run, d)) && !(s = vr_stage_floor(run, d)) &&
	    run->c->excited)
		s = vr_stage_forced(run, d);
	for (size_t k = 0; !s && k < sr->nf; k++) {
		size_t m = run->modes->rigid + k;
		sr->freq[i * sr->nf + k] = m < run->modes->count ? run->modes->omega[m] / (2 * M_PI) : 0;
	}
	for (size_t k = 0; !s && sr->amp && k < sr->ntrack; k++)
		sr->amp[i * sr->ntrack + k] = run->h->amp[sr->track[k]];
	vr_run_free(run);
	return s;
}

struct study_work {
	const struct vr_run *run;
	const struct vr_analyse_opts *o;
	const struct vr_param *p;
	struct vr_study_result *sr;
	size_t first, step; /* the points this worker solves */
	struct vr_diag d;
	size_t failed; /* the first point that failed, or n */
};

static void *study_worker(void *arg)
{
	struct study_work *w = arg;
	w->failed = w->sr->n;
	for (size_t i = w->first; i < w->sr->n; i += w->step)
		if (study_point(w->run, w->o, w->p, i, w->sr, &w->d)) {
			w->failed = i;
			break;
		}
	return NULL;
}

static enum vr_status study_alloc(const struct vr_run *run, struct vr_study_result **out, struct vr_diag *d)
{
	const struct vr_study *st = &run->c->study;
	struct vr_study_result *sr = calloc(1, sizeof *sr);
	*out = sr;
	if (!sr)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	sr->n = st->nvalues;
	sr->nf = run->modes->count - run->modes->rigid < VR_STUDY_FREQS ? run->modes->count - run->modes->rigid
									: VR_STUDY_FREQS;
	sr->ntrack = run->h ? (st->ntrack ? st->ntrack : 1) : 0;
	for (size_t k = 0; k < sr->ntrack; k++)
		sr->track[k] = st->ntrack ? st->track[k] : run->h->largest;
	if (!(sr->values = malloc(sr->n * sizeof *sr->values)) ||
	    !(sr->freq = calloc(sr->n * sr->nf + 1, sizeof *sr->freq)) ||
	    (sr->ntrack && !(sr->amp = calloc(sr->n * sr->ntrack, sizeof *sr->amp))))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	memcpy(sr->values, st->values, sr->n * sizeof *sr->values);
	return VR_OK;
}

/* The study's points on two threads (small models: the BLAS runs one
 * thread each), the first failure located at the study's values. */
static enum vr_status study(struct vr_run *run, const struct vr_analyse_opts *o, struct vr_diag *d)
{
	const struct vr_case *c = run->c;
	struct vr_param p;
	char why[400];
	if (!c->study.on)
		return VR_OK;
	if (!vr_caseset_resolve(c, c->study.parameter, &p, why, sizeof why))
		return vr_fail(d, VR_E_DATA, c->path, c->study.loc.line, c->study.loc.col, "study parameter %s", why);
	enum vr_status s = study_alloc(run, &run->study, d);
	if (s)
		return s;
	snprintf(run->study->parameter, sizeof run->study->parameter, "%s", p.path);
	snprintf(run->study->unit, sizeof run->study->unit, "%s", p.unit);
	run->study->nominal = vr_caseset_get(c, &p);
	size_t nw = c->n <= 200 && run->study->n > 1 ? 2 : 1;
	struct study_work w[2];
	pthread_t th[2];
	bool started[2] = {false, false};
	for (size_t k = 0; k < nw; k++) {
		w[k] = (struct study_work){run, o, &p, run->study, k, nw, {0}, 0};
		started[k] = k > 0 && vr_threads_start(&th[k], study_worker, &w[k]);
	}
	study_worker(&w[0]);
	for (size_t k = 1; k < nw; k++) {
		if (started[k])
			pthread_join(th[k], NULL);
		else /* no thread to spare: its points here */
			study_worker(&w[k]);
	}
	size_t bad = nw > 1 && w[1].failed < w[0].failed ? 1 : 0;
	if (w[bad].failed < run->study->n)
		s = vr_fail(d, w[bad].d.status, c->path, c->study.loc_v.line, c->study.loc_v.col,
			    "study value %.6g: %s", run->study->values[w[bad].failed], w[bad].d.msg);
	for (size_t k = 0; k < nw; k++)
		vr_diag_free(&w[k].d);
	return s;
}

static enum vr_status stages(struct vr_run *run, const char *path, const unsigned char *bytes, size_t len,
			     const struct vr_analyse_opts *o, struct vr_diag *d)
{
	double last = vr_analyse_wall();
	enum vr_status s = bytes ? vr_caseload_bytes(path, bytes, len, &run->c, d) : vr_caseload_file(path, &run->c, d);
	for (size_t i = 0; !s && i < o->nsets; i++)
		s = vr_caseset_assign(run->c, o->sets[i], d);
	if (s || (s = vr_cost_check(run->c, o->plan, d)) || (s = vr_model_assemble(run->c, &run->model, d)))
		return s;
	vr_modal_threads(run->c->n);
	lap(run, VR_ST_LOAD, &last);
	s = vr_stage_modes(run, d);
	/* the eigen-solve is the one call a threaded BLAS speeds up; between
	 * the many small calls that follow its idle threads would spin, so one
	 * thread from here on (the provenance names the BLAS as the solve ran
	 * on it) */
	vr_modal_blas(run->blas, sizeof run->blas);
	vr_modal_threads(0);
	if (s || (s = vr_stage_rayleigh(run, d)) || (s = vr_stage_floor(run, d)))
		return s;
	lap(run, VR_ST_SOLVE, &last);
	if ((s = steady(run, d)))
		return s;
	lap(run, VR_ST_RESPONSE, &last);
	if (o->outdir && (s = vr_out_new(o->outdir, &run->out, d)))
		return s;
	if ((s = analyses(run, o, d)) || (s = study(run, o, d)))
		return s;
	if (o->draws && run->c->ref.overlay && (s = overlay(run, d)))
		return s;
	lap(run, VR_ST_ANALYSES, &last);
	return VR_OK;
}

enum vr_status vr_analyse(const char *path, const unsigned char *bytes, size_t len, const struct vr_analyse_opts *opts,
			  struct vr_run **out, struct vr_diag *d)
{
	*out = NULL;
	struct vr_run *run = calloc(1, sizeof *run);
	if (!run)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s = stages(run, path, bytes, len, opts, d);
	vr_modal_threads(0); /* a stage that failed before the solve's end */
	if (s) {
		vr_run_free(run);
		return s;
	}
	run->r.ref = run->ref;
	run->r.frf = run->frf;
	run->r.transfer = run->transfer;
	run->r.speed = run->speed;
	run->r.transient = run->transient;
	run->r.measures = run->measures;
	run->r.critical = run->critical;
	run->r.study = run->study;
	*out = run;
	return VR_OK;
}

void vr_run_free(struct vr_run *run)
{
	if (!run)
		return;
	free(run->overlay);
	free(run->csv_cols);
	vr_sweep_free(run->frf);
	vr_transfer_free(run->transfer);
	vr_sweep_free(run->speed);
	vr_transient_free(run->transient);
	vr_measures_free(run->measures);
	vr_elements_free(run->elements);
	vr_cmodes_free(run->cmodes);
	vr_participation_free(run->participation);
	vr_criticals_free(run->critical);
	if (run->study) {
		free(run->study->values);
		free(run->study->freq);
		free(run->study->amp);
		free(run->study);
	}
	vr_ref_result_free(run->ref);
	for (size_t i = 0; i < run->nstreams; i++)
		vr_csv_rows_discard(run->out, run->streams[i]);
	vr_out_free(run->out);
	vr_harmonic_free(run->h);
	for (size_t k = 0; k < VR_MAX_ORDERS; k++)
		vr_harmonic_free(run->oh[k]);
	free(run->peak);
	free(run->p2p);
	free(run->order_force);
	vr_modal_free(run->modes);
	vr_model_free(run->model);
	vr_case_free(run->c);
	free(run);
}

bool vr_analyse_unbalanced(const struct vr_run *run)
{
	const struct vr_harmonic *h = run->h;
	return h && h->residual > VR_RESIDUAL_LIMIT && h->backward > VR_BACKWARD_LIMIT;
}
