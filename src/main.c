/* main — the command line: wires the stages, prints diagnostics, picks the exit code.
 *
 * For each case file: case -> model -> modal -> response -> (figures, report)
 * -> export, all output into one struct vr_out committed only when every
 * file succeeded.  This is the only file that prints or exits.
 */
#include <errno.h>
#include <getopt.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cairo.h>
#include <pango/pango.h>
#include <yaml.h>

#include "case.h"
#include "config.h"
#include "diag.h"
#include "export.h"
#include "figures.h"
#include "report.h"
#include "modal.h"
#include "model.h"
#include "output.h"
#include "measures.h"
#include "reference.h"
#include "response.h"

/* Output formats, in the order --help lists them. */
enum { F_PDF = 1, F_SVG = 2, F_PNG = 4, F_JSON = 8, F_CSV = 16 };
static const struct {
	const char *name; /* as given to --format */
	unsigned bit;     /* F_* */
	bool available;   /* in the default set (png only on request) */
} formats[] = {
	{"pdf", F_PDF, true}, {"svg", F_SVG, true}, {"png", F_PNG, false},
	{"json", F_JSON, true}, {"csv", F_CSV, true},
};
#define NFORMATS (sizeof formats / sizeof formats[0])

struct options {
	const char *output; /* -o, NULL = out/<stem> */
	unsigned formats;   /* F_* bits */
	bool check;         /* --check: solve, write nothing */
	bool quiet;         /* -q */
	bool strict;        /* --strict: a reference mismatch exits 1 */
	bool timings;       /* --timings: wall time of each stage on stderr */
	long jobs;          /* -j: cases processed at once (default: the cores) */
	const char *template_name; /* -t, default "report" */
	double dpi;         /* --dpi for PNG figures */
	const struct vr_template *tpl; /* loaded once for all cases */
};

static void usage(FILE *f)
{
	fputs("usage: vibreport [OPTIONS] CASE.yaml...\n"
	      "Vibration analysis of a lumped-mass model: modes, steady-state response, report.\n"
	      "\n"
	      "  -o, --output DIR    output folder (default out/<case file stem>/; with several\n"
	      "                      cases, DIR/<case file stem>/ for each)\n"
	      "  -f, --format LIST   comma list of: ",
	      f);
	for (size_t i = 0; i < NFORMATS; i++)
		fprintf(f, "%s%s", i ? "," : "", formats[i].name);
	fputs("\n                      (default pdf,svg,json,csv)\n"
	      "  -t, --template NAME report template: a name in the templates folder\n"
	      "                      (report, paper) or a path (default report)\n"
	      "      --dpi N         resolution of PNG figures (default 150)\n"
	      "      --strict        exit 1 when a reference value mismatches (after writing)\n"
	      "  -j, --jobs N        with several cases, process N at once (default: the cores)\n"
	      "      --check         validate and solve, write nothing\n"
	      "      --timings       print the wall time of each stage on stderr\n"
	      "  -q, --quiet         print only errors and warnings\n"
	      "  -h, --help          show this help and exit\n"
	      "  -V, --version       show the version and library versions and exit\n"
	      "\n"
	      "Exit status: 0 ok, 1 reference mismatch with --strict, 64 usage, 65 invalid case data, 66 cannot open input,\n"
	      "70 internal error, 73 cannot create output, 74 I/O error (the worst case wins).\n",
	      f);
}

static void print_diag(const struct vr_diag *d)
{
	if (d->file[0] && d->line)
		fprintf(stderr, "%s:%zu:%zu: error: %s\n", d->file, d->line, d->col, d->msg);
	else if (d->file[0])
		fprintf(stderr, "%s: error: %s\n", d->file, d->msg);
	else
		fprintf(stderr, "vibreport: error: %s\n", d->msg);
}

/* This case's warnings, kept for the report's provenance (each case runs in
 * its own process with -j, or one after the other: reset per case). */
#define MAX_KEPT_WARNINGS 16
static char kept[MAX_KEPT_WARNINGS][600];
static const char *kept_ptr[MAX_KEPT_WARNINGS];
static size_t nkept;

static void print_warning(const char *file, size_t line, size_t col, const char *msg)
{
	if (nkept < MAX_KEPT_WARNINGS) {
		snprintf(kept[nkept], sizeof kept[nkept], "%s", msg);
		kept_ptr[nkept] = kept[nkept];
		nkept++;
	}
	if (file && line)
		fprintf(stderr, "%s:%zu:%zu: warning: %s\n", file, line, col, msg);
	else if (file)
		fprintf(stderr, "%s: warning: %s\n", file, msg);
	else
		fprintf(stderr, "vibreport: warning: %s\n", msg);
}

static bool parse_formats(const char *list, unsigned *out)
{
	*out = 0;
	const char *p = list;
	while (*p) {
		size_t len = strcspn(p, ",");
		size_t i = 0;
		while (i < NFORMATS && !(strlen(formats[i].name) == len && !strncmp(formats[i].name, p, len)))
			i++;
		if (i == NFORMATS) {
			fprintf(stderr, "vibreport: error: unknown format '%.*s' (expected a comma list of",
				(int)len, p);
			for (size_t j = 0; j < NFORMATS; j++)
				fprintf(stderr, " %s", formats[j].name);
			fputs(")\n", stderr);
			return false;
		}
		*out |= formats[i].bit;
		p += len;
		if (*p == ',')
			p++;
	}
	if (!*out) {
		fputs("vibreport: error: empty format list (expected e.g. json,csv)\n", stderr);
		return false;
	}
	return true;
}

/* out/<stem> or DIR or DIR/<stem>: the stem is the file name without .yaml/.yml. */
static void output_dir(const struct options *opt, const char *path, bool several, char *buf,
		       size_t size)
{
	const char *base = strrchr(path, '/');
	base = base ? base + 1 : path;
	size_t len = strlen(base);
	if (len > 5 && !strcmp(base + len - 5, ".yaml"))
		len -= 5;
	else if (len > 4 && !strcmp(base + len - 4, ".yml"))
		len -= 4;
	if (opt->output && !several)
		snprintf(buf, size, "%s", opt->output);
	else
		snprintf(buf, size, "%s/%.*s", opt->output ? opt->output : "out", (int)len, base);
}

/* Locate a numerical error the solver could not: it only saw matrices. */
static void locate(struct vr_diag *d, const char *file, struct vr_loc loc)
{
	if (d->status == VR_E_DATA && !d->line) {
		snprintf(d->file, sizeof d->file, "%s", file);
		d->line = loc.line;
		d->col = loc.col;
	}
}

/* Progress on stderr for a sweep that runs longer than a second, and only
 * when someone is watching (stderr is a terminal). */
struct progress_state {
	struct timespec start;
	bool shown;
};

static void show_progress(void *ctx, const char *what, size_t done, size_t total)
{
	struct progress_state *p = ctx;
	struct timespec now;
	clock_gettime(CLOCK_MONOTONIC, &now);
	if (done == 0 && !p->shown) {
		p->start = now;
		return;
	}
	double elapsed = (double)(now.tv_sec - p->start.tv_sec) + 1e-9 * (double)(now.tv_nsec - p->start.tv_nsec);
	if (elapsed < 1 && !p->shown)
		return;
	p->shown = done < total;
	fprintf(stderr, "\r%s: %zu of %zu points (%.0f %%)%s", what, done, total, 100.0 * (double)done / (double)total,
		done < total ? "" : "\n");
	fflush(stderr);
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
	*d = (struct vr_diag){.warnings = d->warnings};
	vr_warn(d, c->path, 0, 0, "%s left out of the report: %s", what, msg);
	return VR_OK;
}

/* One streamed CSV: opened before its analysis runs (when CSV is asked for),
 * finished after it, dropped when the analysis is left out. */
struct stream {
	struct vr_export_rows *er;
	struct vr_rows rows;
};

static enum vr_status stream_open(struct vr_out *out, const char *name, const char *xhead, double xscale,
				  const struct vr_case *c, bool lags, struct stream *st, struct vr_diag *d)
{
	*st = (struct stream){0};
	if (!out)
		return VR_OK;
	enum vr_status s = vr_export_rows_open(out, name, xhead, xscale, c, lags, &st->er, d);
	st->rows = (struct vr_rows){vr_export_row, st->er};
	return s;
}

/* Finish the stream of an analysis that returned s (and produced *done). */
static enum vr_status stream_end(struct vr_out *out, struct stream *st, enum vr_status s, bool done,
				 struct vr_diag *d)
{
	if (s || !done) {
		vr_export_rows_discard(out, st->er);
		return s;
	}
	return vr_export_rows_close(out, st->er, d);
}

/* An analysis only the template asks for is left out, with a warning, when
 * its estimated arithmetic exceeds VR_ANALYSIS_FLOPS: a sweep that needs a
 * complex n x n solve per point (dashpots on a large model), or Newmark on
 * the full system.  Asked for in the case, it runs whatever it costs. */
#define VR_ANALYSIS_FLOPS 1e12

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

/* The optional analyses: what the case asks for, plus what the template
 * shows.  Ranges left open in the case are chosen from the modes.  With an
 * output (CSV asked for), sweeps and histories are written while computed. */
static enum vr_status analyses(const struct options *opt, const struct vr_case *c, const struct vr_model *m,
			       const struct vr_modal *modes, const struct vr_harmonic *h, double caughey,
			       struct vr_out *out, struct vr_sweep **frf, struct vr_sweep **speed,
			       struct vr_transient **tr, struct vr_measures **meas, double **grid, struct vr_diag *d)
{
	const struct vr_template *t = opt->check ? NULL : opt->tpl;
	size_t n = c->n, nm = modes->count, first = modes->rigid < nm ? modes->rigid : 0;
	const double *Cp = m->physical_damping ? m->C : NULL;
	double wlo = modes->omega[first] > 0 ? modes->omega[first] : h->omega, whi = fmax(modes->omega[nm - 1], h->omega);
	struct vr_forcing f = {c->force_re, c->force_im, c->base_given ? m->k_ground : NULL, m->c_ground,
			       c->base_amp * cos(c->base_phase), c->base_amp * sin(c->base_phase)};
	enum vr_status s = VR_OK;
	struct progress_state ps = {0};
	struct vr_progress prog = {isatty(2) && !opt->quiet ? show_progress : NULL, &ps};
	struct stream st;
	size_t pts = c->frf_points > c->sweep_points ? c->frf_points : c->sweep_points;
	if (!(*grid = calloc(pts, sizeof **grid)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	/* a sweep point: one complex LU of order n, or almost nothing */
	double nd = (double)n, point = vr_response_direct(n, modes, Cp) ? 8.0 / 3 * nd * nd * nd : 0;
	if (c->frf_on || (vr_template_uses(t, "frequency_response") &&
			  affordable(point * (double)c->frf_points, c, "frequency response", d))) {
		double a = c->frf_from > 0 ? c->frf_from : 0.25 * wlo / (2 * M_PI);
		double b = c->frf_to > 0 ? c->frf_to : 2 * whi / (2 * M_PI);
		if (!(b > a))
			b = 4 * a;
		for (size_t i = 0; i < c->frf_points; i++) {
			double u = (double)i / (double)(c->frf_points - 1);
			(*grid)[i] = 2 * M_PI * (c->frf_log ? a * pow(b / a, u) : a + (b - a) * u);
		}
		if ((s = stream_open(out, "frequency-response.csv", "frequency_hz", 1 / (2 * M_PI), c, true, &st, d)))
			return s;
		s = vr_sweep_run(n, m->M, m->K, Cp, modes, c->zeta, &f, *grid, c->frf_points, h, &st.rows, &prog, frf, d);
		if ((s = stream_end(out, &st, optional(c->frf_on, s, c, "frequency response", d), *frf, d)))
			return s;
	}
	if (c->sweep_on || ((vr_template_uses(t, "speed_sweep") || vr_template_uses(t, "critical_speeds")) &&
			    affordable(point * (double)c->sweep_points, c, "speed sweep", d))) {
		double b = c->sweep_to > 0 ? c->sweep_to : 1.5 * whi * 60 / (2 * M_PI);
		double a = c->sweep_from > 0 ? c->sweep_from : b / 100; /* not 0: a free body has no static answer */
		for (size_t i = 0; i < c->sweep_points; i++)
			(*grid)[i] = 2 * M_PI / 60 * (a + (b - a) * (double)i / (double)(c->sweep_points - 1));
		if ((s = stream_open(out, "speed-sweep.csv", "speed_rpm", 60 / (2 * M_PI), c, true, &st, d)))
			return s;
		s = vr_sweep_run(n, m->M, m->K, Cp, modes, c->zeta, &f, *grid, c->sweep_points, h, &st.rows, &prog,
				      speed, d);
		if ((s = stream_end(out, &st, optional(c->sweep_on, s, c, "speed sweep", d), *speed, d)))
			return s;
	}
	if (c->transient_on || vr_template_uses(t, "transient")) {
		/* long enough for the slowest free vibration to decay by 1000, within 10..200 periods */
		double slow = (double)INFINITY;
		for (size_t k = first; k < nm; k++)
			if (h->modal_c[k] > 0)
				slow = fmin(slow, h->modal_c[k] / 2);
		double T = 2 * M_PI / h->omega, dur = c->transient_duration > 0 ? c->transient_duration : log(1000) / slow;
		if (!(c->transient_duration > 0))
			dur = fmin(fmax(dur, 10 * T), 200 * T);
		bool exact = !Cp || caughey < 1e-8;
		/* Newmark: a step of at most 1/40 of the shortest period, three
		 * passes over n x n matrices a step (counted 10x: memory-bound) */
		double dt = dur / (double)(c->transient_samples - 1), wmax = fmax(h->omega, modes->omega[nm - 1]);
		double steps = (double)c->transient_samples * ceil(dt / (2 * M_PI / wmax / 40));
		if (exact || c->transient_on ||
		    affordable(steps * 60 * nd * nd + 2.0 / 3 * nd * nd * nd, c, "start-up transient", d)) {
			if ((s = stream_open(out, "transient.csv", "t", 1, c, false, &st, d)))
				return s;
			s = vr_transient_run(n, m->M, m->K, Cp, modes, c->zeta, m->f_re, m->f_im, h, dur,
						  c->transient_samples, exact, &st.rows, tr, d);
			if ((s = stream_end(out, &st, s, *tr, d)))
				return s;
		}
	}
	if (c->measures_on || vr_template_uses(t, "measures") || vr_template_uses(t, "sensitivity")) {
		size_t target = c->measures_target_given ? c->measures_target : h->largest;
		if ((s = vr_measures_compute(c, m, modes, h, target, meas, d)))
			return s;
	}
	return VR_OK;
}

#define VR_TRUNCATION_WARN 0.05 /* a truncated modal sum leaving more of F unbalanced is warned about */

static double gap(const struct vr_case *c, const struct vr_modal *modes, size_t k)
{
	return fabs(c->omega - modes->omega[k]) / modes->omega[k];
}

/* Forcing near natural frequencies: a dense spectrum can put dozens of modes
 * within 2 %, so the three nearest are named (nearest first) and the rest
 * counted. */
static void near_resonance(const char *path, const struct vr_case *c, const struct vr_modal *modes,
			   struct vr_diag *d)
{
	size_t near = 0, best[3];
	for (size_t k = modes->rigid; k < modes->count; k++) {
		if (gap(c, modes, k) > VR_NEAR_RESONANCE)
			continue;
		/* insert into the three nearest; past them, k falls off the end */
		size_t i = near < 3 ? near : 3;
		near++;
		for (; i > 0 && gap(c, modes, k) < gap(c, modes, best[i - 1]); i--)
			if (i < 3)
				best[i] = best[i - 1];
		if (i < 3)
			best[i] = k;
	}
	for (size_t i = 0; i < near && i < 3; i++)
		vr_warn(d, path, c->loc_speed.line, c->loc_speed.col,
			"forcing at %.6g rad/s is within %.2g %% of natural frequency %.6g rad/s (mode %zu): "
			"the response is limited by damping alone",
			c->omega, gap(c, modes, best[i]) * 100, modes->omega[best[i]], best[i] + 1);
	if (near > 3)
		vr_warn(d, path, c->loc_speed.line, c->loc_speed.col,
			"forcing is within %.2g %% of %zu more natural frequencies", VR_NEAR_RESONANCE * 100, near - 3);
}

/* With the lowest modes only: those left out must lie well above the
 * forcing, and together carry little of the response (the residual). */
static void truncation(const char *path, const struct vr_case *c, const struct vr_modal *modes,
		       const struct vr_harmonic *h, struct vr_diag *d)
{
	if (modes->count == c->n)
		return;
	if (modes->omega[modes->count - 1] < 1.5 * c->omega)
		vr_warn(d, path, c->loc_modes.line, c->loc_modes.col,
			"the highest of the %zu modes solved, %.6g rad/s, is below 1.5 times the forcing at %.6g rad/s: "
			"the modal response misses modes that matter (expected more modes)",
			modes->count, modes->omega[modes->count - 1], c->omega);
	if (h->residual > VR_TRUNCATION_WARN)
		vr_warn(d, path, c->loc_modes.line, c->loc_modes.col,
			"the lowest %zu modes leave %.2g %% of the force unbalanced (residual of (K - w^2 M + i w C)X = F): "
			"the modes left out carry much of the response (expected more modes)",
			modes->count, 100 * h->residual);
}

/* Wall time per stage, for --timings: where a large model's run goes. */
enum { ST_LOAD, ST_SOLVE, ST_RESPONSE, ST_ANALYSES, ST_DATA, ST_REPORT, ST_COUNT };
struct stages {
	double t[ST_COUNT], last;
};

static double wall(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void lap(struct stages *st, int stage)
{
	double now = wall();
	st->t[stage] += now - st->last;
	st->last = now;
}

/* Peak memory against the dense matrices' own size (M, K, C when there are
 * dashpots, and the modes Phi): the budget large models are held to. */
static void print_stages(const char *path, const struct stages *st, const struct vr_model *m,
			 const struct vr_modal *modes)
{
	static const char *const names[ST_COUNT] = {"load", "solve", "response", "analyses (with their CSVs)",
						    "json+csv", "report"};
	double total = 0;
	for (int i = 0; i < ST_COUNT; i++)
		total += st->t[i];
	fprintf(stderr, "%s: timings:", path);
	for (int i = 0; i < ST_COUNT; i++)
		fprintf(stderr, " %s %.3f s%s", names[i], st->t[i], i + 1 < ST_COUNT ? "," : "");
	struct rusage ru;
	getrusage(RUSAGE_SELF, &ru);
	double n = (double)m->n, dense = 8 * n * (n * (m->C ? 3 : 2) + (double)modes->count) / 1048576,
	       peak = (double)ru.ru_maxrss / 1024;
	fprintf(stderr, "; total %.3f s, solve %.1f %%; peak memory %.0f MiB, %.2f x the dense matrices (%.0f MiB)\n",
		total, total > 0 ? 100 * st->t[ST_SOLVE] / total : 0, peak, dense > 0 ? peak / dense : 0, dense);
}

static enum vr_status run_case(const struct options *opt, const char *path, bool several)
{
	struct stages st = {.last = wall()};
	nkept = 0;
	struct vr_diag d = {0};
	struct vr_case *c = NULL;
	struct vr_model *model = NULL;
	struct vr_modal *modes = NULL;
	struct vr_harmonic *h = NULL;
	struct vr_out *out = NULL;
	struct vr_ref_result *ref = NULL;
	struct vr_sweep *frf = NULL, *speed = NULL;
	struct vr_transient *tr = NULL;
	struct vr_measures *meas = NULL;
	double *ov = NULL, *grid = NULL;
	char dir[4096];
	enum vr_status s;

	if ((s = vr_case_load(path, &c, &d)) || (s = vr_model_assemble(c, &model, &d)))
		goto fail;
	vr_modal_threads(c->n);
	lap(&st, ST_LOAD);
	if ((s = vr_modal_solve_lowest(c->n, model->M, model->K, c->modes, &modes, &d))) {
		locate(&d, path, c->form == VR_FORM_MATRICES ? c->loc_K : c->dof_loc[0]);
		goto fail;
	}
	if (c->modes) {
		/* the lowest modes only: add what they miss of each load's static
		 * deflection (the applied forces, and the floor's push when the
		 * floor moves) */
		const double *cand[4] = {c->force_re, c->force_im, c->base_given ? model->k_ground : NULL,
					 c->base_given ? model->c_ground : NULL},
			     *loads[4];
		size_t nl = 0;
		for (size_t l = 0; l < 4; l++) {
			bool any = false;
			for (size_t j = 0; cand[l] && j < c->n; j++)
				any |= cand[l][j] != 0;
			if (any)
				loads[nl++] = cand[l];
		}
		if ((s = vr_modal_augment(modes, model->M, model->K, loads, nl, &d)))
			goto fail;
	}
	lap(&st, ST_SOLVE);
	if ((s = vr_response_harmonic(c->n, model->M, model->K,
				      model->physical_damping ? model->C : NULL, modes, c->zeta,
				      model->f_re, model->f_im, c->omega, &h, &d))) {
		locate(&d, path, c->loc_speed);
		goto fail;
	}
	near_resonance(path, c, modes, &d);
	truncation(path, c, modes, h, &d);
	if ((s = vr_reference_compare(&(struct vr_results){c, model, modes, h, NULL, NULL, NULL, NULL, NULL, 0}, &ref, &d)))
		goto fail;
	const double *Cp = model->physical_damping ? model->C : NULL;
	double caughey = vr_response_caughey(c->n, model->M, model->K, Cp);
	lap(&st, ST_RESPONSE);
	if (!opt->check) {
		output_dir(opt, path, several, dir, sizeof dir);
		if ((s = vr_out_new(dir, &out, &d)))
			goto fail;
	}
	if ((s = analyses(opt, c, model, modes, h, caughey, opt->formats & F_CSV ? out : NULL, &frf, &speed, &tr,
			  &meas, &grid, &d)))
		goto fail;
	lap(&st, ST_ANALYSES);
	/* what follows draws and writes: OpenBLAS threads left spinning for the
	 * next call would take the second core from the figure worker (the
	 * provenance names the BLAS as the solve ran on it) */
	char blas[200];
	snprintf(blas, sizeof blas, "%s", vr_modal_blas());
	vr_modal_threads(0);
	struct vr_results r = {c, model, modes, h, ref, frf, speed, tr, meas, caughey};
	if (opt->check) {
		if (opt->timings)
			print_stages(path, &st, model, modes);
		if (!opt->quiet)
			printf("%s: ok (%zu DOF, lowest natural frequency %.6g rad/s)\n", path, c->n,
			       modes->omega[modes->rigid < modes->count ? modes->rigid : 0]);
		goto done;
	}
	if ((opt->formats & F_JSON) && (s = vr_export_json(out, &r, &d)))
		goto fail;
	if ((opt->formats & F_CSV) && (s = vr_export_csv(out, &r, &d)))
		goto fail;
	lap(&st, ST_DATA);
	if (opt->formats & (F_PDF | F_SVG | F_PNG)) {
		struct vr_figure_opts fo = {0};
		size_t n = c->n;
		/* the response as the source printed it, drawn over ours when asked */
		if (c->ref.overlay) {
			if (!(ov = calloc(n * n + 2 * n, sizeof *ov))) {
				s = vr_fail(&d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
				goto fail;
			}
			if (vr_reference_overlay(c, modes->phi, ov, ov + n, ov + 2 * n)) {
				fo.overlay_modal_amp = ov;
				fo.overlay_modal_phase = ov + n;
				fo.overlay_phi = ov + 2 * n;
				fo.overlay_label = "as printed in the source (q = q₀ cos(ωt − φ), φ in rad)";
			} else {
				vr_warn(&d, path, 0, 0,
					"reference overlay needs a modal_amplitude and a modal_phase for every mode; "
					"drawing without it");
			}
		}
		struct vr_report_opts ro = {.pdf = opt->formats & F_PDF,
					    .svg = opt->formats & F_SVG,
					    .png = opt->formats & F_PNG,
					    .dpi = opt->dpi,
					    .version = VR_VERSION,
					    .blas = blas,
					    .figure = &fo,
					    .warnings = kept_ptr,
					    .nwarnings = nkept};
		if ((s = vr_report_write(out, opt->tpl, &r, &ro, &d)))
			goto fail;
	}
	if ((s = vr_out_commit(out, &d)))
		goto fail;
	lap(&st, ST_REPORT);
	if (opt->timings)
		print_stages(path, &st, model, modes);
	if (!opt->quiet) {
		printf("%s: wrote %s/\n", path, dir);
		if (ref)
			printf("%s: reference: %zu ok, %zu mismatch, %zu not comparable\n", path,
			       ref->count[VR_REF_OK], ref->count[VR_REF_MISMATCH], ref->count[VR_REF_NOT_COMPARABLE]);
	}
	if (opt->strict && ref && ref->count[VR_REF_MISMATCH]) {
		fprintf(stderr, "%s: error: %zu reference value%s mismatched (--strict)\n", path,
			ref->count[VR_REF_MISMATCH], ref->count[VR_REF_MISMATCH] == 1 ? "" : "s");
		s = VR_E_STRICT;
	}
	goto done;
fail:
	print_diag(&d);
done:
	free(ov);
	free(grid);
	vr_sweep_free(frf);
	vr_sweep_free(speed);
	vr_transient_free(tr);
	vr_measures_free(meas);
	vr_ref_result_free(ref);
	vr_out_free(out);
	vr_harmonic_free(h);
	vr_modal_free(modes);
	vr_model_free(model);
	vr_case_free(c);
	return s;
}

/* Every case, each into its own folder: a pure function from case file to
 * folder, so cases run in separate processes, -j at a time, and the worst
 * exit code wins. */
static int run_all(const struct options *opt, char **cases, size_t ncases)
{
	long jobs = opt->jobs > 0 ? opt->jobs : sysconf(_SC_NPROCESSORS_ONLN);
	bool several = ncases > 1;
	int worst = 0;
	if (jobs <= 1 || ncases == 1) {
		for (size_t i = 0; i < ncases; i++) {
			int code = vr_exit_code(run_case(opt, cases[i], several));
			worst = code > worst ? code : worst;
		}
		return worst;
	}
	long running = 0;
	for (size_t i = 0; i < ncases || running > 0;) {
		if (i < ncases && running < jobs) {
			fflush(stdout);
			fflush(stderr);
			pid_t pid = fork();
			if (pid == 0)
				_exit(vr_exit_code(run_case(opt, cases[i], several)));
			if (pid < 0) { /* no process to spare: do it here */
				int code = vr_exit_code(run_case(opt, cases[i], several));
				worst = code > worst ? code : worst;
			} else {
				running++;
			}
			i++;
			continue;
		}
		int status;
		if (wait(&status) < 0)
			break;
		running--;
		int code = WIFEXITED(status) ? WEXITSTATUS(status) : vr_exit_code(VR_E_INTERNAL);
		worst = code > worst ? code : worst;
	}
	return worst;
}

int main(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"output", required_argument, NULL, 'o'}, {"format", required_argument, NULL, 'f'},
		{"check", no_argument, NULL, 'c'},        {"quiet", no_argument, NULL, 'q'},
		{"help", no_argument, NULL, 'h'},         {"version", no_argument, NULL, 'V'},
		{"template", required_argument, NULL, 't'}, {"dpi", required_argument, NULL, 'd'},
		{"strict", no_argument, NULL, 's'},       {"jobs", required_argument, NULL, 'j'},
		{"timings", no_argument, NULL, 'T'},      {NULL, 0, NULL, 0},
	};
	struct options opt = {.template_name = "report", .dpi = 150};
	for (size_t i = 0; i < NFORMATS; i++)
		if (formats[i].available)
			opt.formats |= formats[i].bit;
	int ch;
	opterr = 0;
	while ((ch = getopt_long(argc, argv, ":o:f:t:j:qhV", longopts, NULL)) != -1) {
		switch (ch) {
		case 'o':
			opt.output = optarg;
			break;
		case 'f':
			if (!parse_formats(optarg, &opt.formats))
				return vr_exit_code(VR_E_USAGE);
			break;
		case 'c':
			opt.check = true;
			break;
		case 't':
			opt.template_name = optarg;
			break;
		case 'd': {
			const char *why;
			if (!vr_parse_number(optarg, &opt.dpi, &why) || opt.dpi < 36 || opt.dpi > 1200) {
				fprintf(stderr, "vibreport: error: --dpi '%s' (expected a number from 36 to 1200)\n",
					optarg);
				return vr_exit_code(VR_E_USAGE);
			}
			break;
		}
		case 'q':
			opt.quiet = true;
			break;
		case 's':
			opt.strict = true;
			break;
		case 'T':
			opt.timings = true;
			break;
		case 'j': {
			char *end;
			errno = 0;
			opt.jobs = strtol(optarg, &end, 10);
			if (*end || errno || opt.jobs < 1 || opt.jobs > 1024) {
				fprintf(stderr, "vibreport: error: -j '%s' (expected a whole number from 1 to 1024)\n", optarg);
				return vr_exit_code(VR_E_USAGE);
			}
			break;
		}
		case 'h':
			usage(stdout);
			return 0;
		case 'V':
			printf("vibreport %s\nlibyaml %s, cairo %s, pango %s\nlinear algebra: %s (built against %s)\n",
			       VR_VERSION, yaml_get_version_string(), cairo_version_string(), pango_version_string(),
			       vr_modal_blas(), VR_BLAS);
			return 0;
		case ':':
			fprintf(stderr, "vibreport: error: option '%s' needs a value (see vibreport --help)\n",
				argv[optind - 1]);
			return vr_exit_code(VR_E_USAGE);
		default:
			fprintf(stderr, "vibreport: error: unknown option '%s' (see vibreport --help)\n",
				argv[optind - 1]);
			return vr_exit_code(VR_E_USAGE);
		}
	}
	if (optind == argc) {
		fputs("vibreport: error: no case file given (expected vibreport [OPTIONS] CASE.yaml...)\n",
		      stderr);
		usage(stderr);
		return vr_exit_code(VR_E_USAGE);
	}
	vr_warn_set_handler(print_warning);
	/* the template gives the page and fonts for figures too: load it once */
	struct vr_template *tpl = NULL;
	if (!opt.check && (opt.formats & (F_PDF | F_SVG | F_PNG))) {
		struct vr_diag d = {0};
		const char *dir = getenv("VIBREPORT_TEMPLATES");
		if (vr_template_load(opt.template_name, dir && *dir ? dir : VR_TEMPLATE_DIR, &tpl, &d)) {
			print_diag(&d);
			return vr_exit_code(d.status);
		}
	}
	opt.tpl = tpl;
	int worst = run_all(&opt, argv + optind, (size_t)(argc - optind));
	vr_template_free(tpl);
	return worst;
}
