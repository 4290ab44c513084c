/* main — the command line: wires the stages, prints diagnostics, picks the exit code.
 *
 * For each case file: case -> model -> modal -> response -> (figures, report)
 * -> export, all output into one struct vr_out committed only when every
 * file succeeded.  This is the only file that prints or exits.
 */
#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <getopt.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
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
#include <fontconfig/fontconfig.h>
#include <pthread.h>
#include <yaml.h>

#include "analyse.h"
#include "cliopts.h"
#include "fontprobe.h"
#include "rlimits.h"
#include "timings.h"
#include "places.h"
#include "batch.h"
#include "case.h"
#include "caseload.h"
#include "junit.h"
#include "starter.h"
#include "schema.h"
#include "config.h"
#include "diag.h"
#include "csv.h"
#include "export.h"
#include "figures.h"
#include "caseschema.h"
#include "format.h"
#include "report.h"
#include "template.h"
#include "modal.h"
#include "model.h"
#include "output.h"
#include "measures.h"
#include "reference.h"
#include "response.h"

struct options {
	const char *output;	       /* -o, NULL = out/<stem> */
	unsigned formats;	       /* F_* bits */
	bool check;		       /* --check: solve, write nothing */
	bool quiet;		       /* -q */
	bool strict;		       /* --strict: a reference mismatch exits 1 */
	bool timings;		       /* --timings: wall time of each stage on stderr */
	long jobs;		       /* -j: cases processed at once (default: the cores) */
	const char *template_name;     /* -t, default "report" */
	double dpi;		       /* --dpi for PNG figures */
	const struct vr_template *tpl; /* loaded once for all cases */
	long long when;		       /* the report's date: SOURCE_DATE_EPOCH, else now (s since 1970) */
	bool reproducible;	       /* when came from SOURCE_DATE_EPOCH */
	unsigned plan;		       /* VR_NEED_* the template shows */
	const char *sets[64];	       /* --set PATH=VALUE, in order */
	size_t nsets;
	const char *junit;			  /* --junit FILE, or NULL */
	const char *figures;			  /* --figures LIST, or NULL: the template's */
	const struct vr_junit_batch *junit_batch; /* --junit: where each case's suite goes first */
	struct vr_fontprobe *fonts;		  /* whether drawing has a font, asked beside the first case */
};

static void print_diag(const struct vr_diag *d);

/* An error of the program itself (file NULL) or about a file, worded as
 * printf does, said as every diagnostic is. */
static void error_line(const char *file, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void error_line(const char *file, const char *fmt, ...)
{
	char msg[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	struct vr_diag d = {0};
	vr_fail(&d, VR_E_USAGE, file, 0, 0, "%s", msg); /* a diagnostic as any other, its hint kept apart */
	print_diag(&d);
}

/* --init FILE: the starting case, all or nothing: written under a
 * temporary name beside FILE and linked to FILE, which must not exist
 * (link() refuses an existing name, so nothing is ever overwritten). */
static int init_case(const char *path, bool quiet)
{
	const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
	char stem[128], text[8192], tmp[4200];
	snprintf(stem, sizeof stem, "%s", base);
	char *dot = strrchr(stem, '.');
	if (dot && (!strcmp(dot, ".yaml") || !strcmp(dot, ".yml")))
		*dot = 0;
	char schema[4200];
	size_t len = 0;
	if (vr_places_schema(schema, sizeof schema)) /* editors read it from the modeline */
		len = (size_t)snprintf(text, sizeof text, "# yaml-language-server: $schema=%s\n", schema);
	len = len < sizeof text ? len : 0;
	len += vr_starter_case(stem, text + len, sizeof text - len);
	snprintf(tmp, sizeof tmp, "%.*s.init-XXXXXX", (int)(base - path), path);
	int fd = mkstemp(tmp), e = 0;
	bool written = fd >= 0 && write(fd, text, len) == (ssize_t)len && !fsync(fd);
	if (fd < 0 || !written || close(fd) || link(tmp, path))
		e = errno;
	if (fd >= 0)
		unlink(tmp);
	if (e) { /* a write that failed midway (a full disk) is I/O, not a file that could not be made */
		error_line(path, "cannot write the starting case: %s (expected a new file in a folder one can write)",
			   strerror(e));
		return vr_exit_code(fd >= 0 && !written ? VR_E_IO : VR_E_CANTCREAT);
	}
	if (!quiet)
		printf("%s: wrote a starting case; run vibreport %s\n", path, path);
	return 0;
}

/* --schema: the case files' JSON Schema on stdout, whole or not at all. */
static int print_schema(void)
{
	char *buf = NULL;
	size_t len = 0;
	struct vr_diag d = {0};
	FILE *m = open_memstream(&buf, &len);
	enum vr_status s = m ? vr_caseschema_json(m, &vr_caseload_type, "vibreport case file", &d) : VR_E_NOMEM;
	if (m && fclose(m) && !s)
		s = VR_E_NOMEM;
	if (!s && (fwrite(buf, 1, len, stdout) != len || fflush(stdout)))
		s = vr_fail(&d, VR_E_IO, NULL, 0, 0, "cannot write the schema: %s", strerror(errno));
	if (s)
		error_line(NULL, "%s", d.msg[0] ? d.msg : "out of memory");
	free(buf);
	vr_diag_free(&d);
	return s ? vr_exit_code(s) : 0;
}

/* --diagnostics=json: one JSON object a line, for editors and tools.  Set
 * once from the command line before anything is said; main's own, as the
 * signal handler's children are. */
static bool json_diagnostics;

/* One diagnostic line (vr_diag_line), written with one call: the lines of
 * a batch's workers, which share stderr, never interleave. */
static void put_line(const char *file, size_t line, size_t col, const char *kind, const char *msg, const char *hint)
{
	char *text = vr_diag_line(json_diagnostics, file, line, col, kind, msg, hint);
	if (text) {
		fputs(text, stderr);
		fflush(stderr);
	}
	free(text);
}

static void print_diag(const struct vr_diag *d)
{
	put_line(d->file, d->line, d->col, "error", d->msg, d->hint);
}

/* out/<stem> or DIR or DIR/<stem>: the stem is the file name without .yaml/.yml. */
/* The case's output folder; false when its file's stem (the name less
 * .yaml or .yml) names no folder of its own: empty, "." or "..", which
 * would write into the output's parent or itself. */
static bool output_dir(const struct options *opt, const char *path, bool several, char *buf, size_t size)
{
	const char *base = strrchr(path, '/');
	base = base ? base + 1 : path;
	size_t len = strlen(base);
	if (len >= 5 && !strcmp(base + len - 5, ".yaml"))
		len -= 5;
	else if (len >= 4 && !strcmp(base + len - 4, ".yml"))
		len -= 4;
	if (opt->output && !several) {
		snprintf(buf, size, "%s", opt->output);
		return true;
	}
	snprintf(buf, size, "%s/%.*s", opt->output ? opt->output : "out", (int)len, base);
	return len > 0 && strncmp(base, ".", len) && strncmp(base, "..", len);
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

/* results.json and the CSVs; how long they took into *wall. */
struct exports {
	const struct options *opt;
	struct vr_run *run;
	double wall;
};

static enum vr_status export_data(void *ctx, struct vr_diag *d)
{
	struct exports *x = ctx;
	double t0 = vr_analyse_wall();
	enum vr_status s = vr_analyse_streams_close(x->run, d);
	if (!s && (x->opt->formats & VR_F_JSON))
		s = vr_export_json(x->run->out, &x->run->r, d);
	if (!s && (x->opt->formats & VR_F_CSV))
		s = vr_csv_write(x->run->out, &x->run->r, d);
	x->wall = vr_analyse_wall() - t0;
	return s;
}

/* The one commit of a case's folder: stale files go only under the names
 * a run writes (the figure registry's among them). */
static enum vr_status commit(struct vr_run *run, struct vr_diag *d)
{
	const char *names[32];
	size_t n = vr_nfigures < 32 ? vr_nfigures : 32;
	for (size_t i = 0; i < n; i++)
		names[i] = vr_figures[i].name;
	return vr_out_commit(run->out, names, n, d);
}

/* Everything after the analyses: results.json and CSVs, the report and its
 * figures, then the one commit of the folder.  With a report the exports
 * run on its figure thread, beside the PDF's pages, and *data is their own
 * time (already inside the report's); else before, and it is not. */
static enum vr_status write_outputs(const struct options *opt, struct vr_run *run, double *data, bool *beside,
				    struct vr_diag *d)
{
	struct exports x = {opt, run, 0};
	enum vr_status s;
	*beside = opt->formats & (VR_F_PDF | VR_F_SVG | VR_F_PNG);
	if (!*beside) {
		s = export_data(&x, d);
		*data = x.wall;
		return s ? s : commit(run, d);
	}
	size_t n = run->c->n;
	struct vr_figure_opts fo = {0};
	if (run->overlay) {
		fo.overlay_modal_amp = run->overlay;
		fo.overlay_modal_phase = run->overlay + n;
		fo.overlay_phi = run->overlay + 2 * n;
		fo.overlay_label = "as printed in the source (q = q₀ cos(ωt − φ), φ in rad)";
	}
	struct vr_report_opts ro = {.pdf = opt->formats & VR_F_PDF,
				    .svg = opt->formats & VR_F_SVG,
				    .png = opt->formats & VR_F_PNG,
				    .dpi = opt->dpi,
				    .version = VR_VERSION,
				    .blas = run->blas,
				    .figure = &fo,
				    .when = opt->when,
				    .reproducible = opt->reproducible,
				    .warnings = d->warn,
				    .nwarnings = d->nwarn,
				    .figures = opt->figures,
				    .side = {export_data, &x}};
	s = vr_report_write(run->out, opt->tpl, &run->r, &ro, d);
	*data = x.wall;
	return s ? s : commit(run, d);
}

static void print_warnings(const struct vr_diag *d)
{
	for (size_t i = 0; i < d->nwarn; i++) {
		const struct vr_warning *w = &d->warn[i];
		put_line(w->file, w->line, w->col, "warning", w->msg, NULL);
	}
}

static void print_summary(const struct options *opt, const char *path, const char *dir, const struct vr_run *run)
{
	const struct vr_ref_result *ref = run->ref;
	const struct vr_modal *modes = run->modes;
	if (opt->quiet)
		return;
	vr_diag_put_safe(stdout, path); /* a path's controls escaped, as in a diagnostic */
	if (opt->check) {
		printf(": ok (%zu DOF, lowest natural frequency %.6g rad/s)\n", run->c->n,
		       modes->omega[modes->rigid < modes->count ? modes->rigid : 0]);
		return;
	}
	fputs(": wrote ", stdout);
	vr_diag_put_safe(stdout, dir);
	fputs("/\n", stdout);
	if (ref) {
		vr_diag_put_safe(stdout, path);
		printf(": reference: %zu ok, %zu mismatch, %zu not comparable\n", ref->count[VR_REF_OK],
		       ref->count[VR_REF_MISMATCH], ref->count[VR_REF_NOT_COMPARABLE]);
	}
}

/* Case index's JUnit suite, into FILE.PID.INDEX for run_all to gather. */
static void junit_part(const struct options *opt, size_t index, const char *path, const struct vr_run *run,
		       const struct vr_diag *d, double seconds)
{
	char part[4300];
	vr_junit_part(opt->junit_batch, index, part, sizeof part);
	FILE *f = fopen(part, "wx");
	if (!f)
		return; /* gathered as a case without a result */
	if (run)
		vr_junit_suite(f, &run->r, seconds);
	else
		vr_junit_error(f, path, d);
	fclose(f);
}

/* --strict: a mismatched reference value, or a steady state that is not
 * the model's answer (vr_analyse_unbalanced), fails the case. */
static enum vr_status strict(const char *path, const struct vr_run *run)
{
	size_t bad = run->ref ? run->ref->count[VR_REF_MISMATCH] : 0;
	if (bad)
		error_line(path, "%zu reference value%s mismatched (--strict)", bad, bad == 1 ? "" : "s");
	if (vr_analyse_unbalanced(run))
		error_line(path, "the steady state leaves %.2g of the force unbalanced (--strict)", run->h->residual);
	return bad || vr_analyse_unbalanced(run) ? VR_E_STRICT : VR_OK;
}

static enum vr_status run_case(const struct options *opt, const char *path, bool several, size_t index)
{
	double start = vr_analyse_wall();
	struct vr_diag d = {0};
	struct vr_run *run = NULL;
	char dir[4096];
	if (!output_dir(opt, path, several, dir, sizeof dir) && !opt->check) {
		error_line(path, "the file's name gives no folder of its own for the output (expected a case file "
				 "named NAME.yaml, or -o DIR)");
		return VR_E_USAGE;
	}
	struct progress_state ps = {0};
	struct vr_analyse_opts ao = {.plan = opt->check ? 0 : opt->plan,
				     .outdir = opt->check ? NULL : dir,
				     .stream_csv = opt->formats & VR_F_CSV,
				     .draws = opt->formats & (VR_F_PDF | VR_F_SVG | VR_F_PNG),
				     .progress = {isatty(2) && !opt->quiet ? show_progress : NULL, &ps},
				     .sets = opt->sets,
				     .nsets = opt->nsets};
	double data = 0, report = 0;
	bool beside = false;
	enum vr_status s = vr_analyse(path, NULL, 0, &ao, &run, &d);
	if (!s && !opt->check && !(s = vr_fontprobe_usable(opt->fonts, &d))) {
		double t0 = vr_analyse_wall();
		s = write_outputs(opt, run, &data, &beside, &d);
		report = vr_analyse_wall() - t0 - (beside ? 0 : data);
	}
	print_warnings(&d);
	if (opt->junit)
		junit_part(opt, index, path, s ? NULL : run, &d, vr_analyse_wall() - start);
	if (s) {
		print_diag(&d);
	} else {
		char *line = opt->timings ? vr_timings_line(json_diagnostics, path, run, data, beside, report) : NULL;
		if (line) { /* one write: a batch's workers share stderr */
			fputs(line, stderr);
			fflush(stderr);
		}
		free(line);
		print_summary(opt, path, dir, run);
		s = opt->strict ? strict(path, run) : s;
	}
	vr_run_free(run);
	vr_diag_free(&d);
	return s;
}

/* A batch's children, for the signal handler: a SIGTERM to the batch is
 * forwarded to each and waited for, so none commits after the batch
 * ended.  Process-wide because a handler has nothing else to reach; the
 * child clears its copy. */
#define MAX_KIDS 1024
static volatile pid_t kids[MAX_KIDS];
/* --junit's folder of parts and its owner (the batch, never a worker) */
static const struct vr_junit_batch *volatile junit_live;
static volatile pid_t junit_owner;

/* INT, TERM, HUP: pass it on to the batch's children and wait for them,
 * remove this process's uncommitted output, then die of the signal as the
 * caller expects (async-signal-safe calls only). */
static void on_signal(int sig)
{
	for (int i = 0; i < MAX_KIDS; i++)
		if (kids[i] > 0)
			kill(kids[i], sig);
	for (int i = 0; i < MAX_KIDS; i++)
		if (kids[i] > 0)
			waitpid(kids[i], NULL, 0);
	if (junit_live && getpid() == junit_owner)
		vr_junit_on_signal(junit_live);
	vr_out_on_signal();
	signal(sig, SIG_DFL);
	raise(sig);
}

static void handle_signals(void)
{
	struct sigaction sa = {0};
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	const int sigs[3] = {SIGINT, SIGTERM, SIGHUP};
	for (int i = 0; i < 3; i++)
		sigaddset(&sa.sa_mask, sigs[i]);
	for (int i = 0; i < 3; i++)
		sigaction(sigs[i], &sa, NULL);
	signal(SIGXFSZ, SIG_IGN); /* past ulimit -f a write fails with EFBIG: reported, exit 74 */
}

/* Two cases of one stem would share a folder and one would be lost. */
static bool distinct_folders(const struct options *opt, char **cases, size_t ncases)
{
	for (size_t i = 1; i < ncases; i++)
		for (size_t j = 0; j < i; j++) {
			char a[4096], b[4096];
			output_dir(opt, cases[i], true, a, sizeof a);
			output_dir(opt, cases[j], true, b, sizeof b);
			if (!strcmp(a, b)) {
				error_line(NULL,
					   "%s and %s would both write %s/ (expected case files of different names, or "
					   "one run each with its own -o)",
					   cases[j], cases[i], a);
				return false;
			}
		}
	return true;
}

/* A child's end: its exit code, or a signal that killed it, named with
 * its case. */
static int child_code(int status, const char *path)
{
	if (WIFEXITED(status))
		return WEXITSTATUS(status);
	if (WIFSIGNALED(status))
		error_line(path, "killed by signal %d (%s) (expected the run to finish)", WTERMSIG(status),
			   strsignal(WTERMSIG(status)));
	return vr_exit_code(VR_E_INTERNAL);
}

/* A batch's cases for vr_batch_run: run in a worker, reported here. */
struct batch_ctx {
	const struct options *opt;
	char **cases;
	bool several;
	int worst;
};

static int batch_run(void *ctx, size_t i)
{
	struct batch_ctx *c = ctx;
	return vr_exit_code(run_case(c->opt, c->cases[i], c->several, i));
}

static void batch_done(void *ctx, size_t i, int status)
{
	struct batch_ctx *c = ctx;
	int code = child_code(status, c->cases[i]);
	c->worst = code > c->worst ? code : c->worst;
}

/* Every case, each into its own folder: a pure function from case file to
 * folder, so cases run in worker processes, -j at a time, and the worst
 * exit code wins. */
static int run_all(const struct options *opt, char **cases, size_t ncases)
{
	long jobs = opt->jobs > 0 ? opt->jobs : sysconf(_SC_NPROCESSORS_ONLN);
	bool several = ncases > 1;
	handle_signals();
	if (several && !opt->check && !distinct_folders(opt, cases, ncases))
		return vr_exit_code(VR_E_USAGE);
	struct vr_diag fd = {0};
	if (several && vr_fontprobe_usable(opt->fonts, &fd)) { /* once for all, and before the workers fork */
		print_diag(&fd);
		return vr_exit_code(fd.status);
	}
	jobs = jobs > MAX_KIDS ? MAX_KIDS : jobs;
	struct batch_ctx bc = {opt, cases, several, 0};
	struct vr_batch b = {.ncases = ncases,
			     .workers = jobs,
			     .run = batch_run,
			     .done = batch_done,
			     .ctx = &bc,
			     .pids = kids,
			     .npids = MAX_KIDS};
	vr_batch_run(&b);
	return bc.worst;
}

/* The command line into opt: -1 to go on, else the exit code (help and
 * version print and exit 0). */
/* An option's value into opt: -1 to go on, else the exit code. */
static int take_value(int ch, const char *arg, struct options *opt)
{
	switch (ch) {
	case 'o':
		if (!*arg) {
			error_line(NULL, "-o '' names no folder (expected a folder path)");
			return vr_exit_code(VR_E_USAGE);
		}
		opt->output = arg;
		break;
	case 'f': {
		char why[160];
		if (!vr_cliopts_formats(arg, &opt->formats, why, sizeof why)) {
			error_line(NULL, "%s", why);
			return vr_exit_code(VR_E_USAGE);
		}
		break;
	}
	case 't':
		opt->template_name = arg;
		break;
	case VR_OPT_DPI: {
		const char *why;
		if (!vr_schema_parse_number(arg, &opt->dpi, &why) || opt->dpi < 36 || opt->dpi > 1200) {
			error_line(NULL, "--dpi '%s' (expected a number from 36 to 1200)", arg);
			return vr_exit_code(VR_E_USAGE);
		}
		break;
	}
	case VR_OPT_SET:
		if (opt->nsets == sizeof opt->sets / sizeof opt->sets[0]) {
			error_line(NULL, "more than 64 --set options (expected fewer)");
			return vr_exit_code(VR_E_USAGE);
		}
		opt->sets[opt->nsets++] = arg;
		break;
	case 'j': {
		char *end;
		errno = 0;
		opt->jobs = strtol(arg, &end, 10);
		if (*end || errno || opt->jobs < 1 || opt->jobs > 1024) {
			error_line(NULL, "-j '%s' (expected a whole number from 1 to 1024)", arg);
			return vr_exit_code(VR_E_USAGE);
		}
		break;
	}
	case VR_OPT_DIAGNOSTICS: /* taken before the options are read (main), so that their errors come out in
				    it too */
		if (strcmp(arg, "json") && strcmp(arg, "text")) {
			error_line(NULL, "--diagnostics '%s' (expected text or json)", arg);
			return vr_exit_code(VR_E_USAGE);
		}
		break;
	case VR_OPT_FIGURES:
		opt->figures = arg;
		break;
	case VR_OPT_JUNIT:
		opt->junit = arg;
		break;
	}
	return -1;
}

static int parse_options(int argc, char **argv, struct options *opt)
{
	struct option longopts[VR_CLIOPTS_MAX + 1];
	char shortopts[2 * VR_CLIOPTS_MAX + 2];
	vr_cliopts_getopt(longopts, shortopts);
	*opt = (struct options){.template_name = "report", .dpi = 150};
	for (size_t i = 0; i < vr_ncliformats; i++)
		if (vr_cliformats[i].dflt)
			opt->formats |= vr_cliformats[i].bit;
	int ch;
	opterr = 0;
	while ((ch = getopt_long(argc, argv, shortopts, longopts, NULL)) != -1) {
		const struct vr_cliopt *o = NULL;
		for (size_t i = 0; i < vr_ncliopts && !o; i++)
			o = vr_cliopts[i].key == ch && vr_cliopts[i].value ? &vr_cliopts[i] : NULL;
		int code = o ? take_value(ch, optarg, opt) : -1;
		if (code >= 0)
			return code;
		switch (ch) {
		case VR_OPT_CHECK:
			opt->check = true;
			break;
		case 'q':
			opt->quiet = true;
			break;
		case VR_OPT_STRICT:
			opt->strict = true;
			break;
		case VR_OPT_TIMINGS:
			opt->timings = true;
			break;
		case VR_OPT_INIT:
			return init_case(optarg, opt->quiet);
		case VR_OPT_SCHEMA:
			return print_schema();
		case 'h':
			vr_cliopts_usage(stdout);
			return 0;
		case 'V': {
			char blas[200];
			vr_modal_blas(blas, sizeof blas);
			printf("vibreport %s\nlibyaml %s, cairo %s, pango %s\nlinear algebra: %s (built against %s)\n",
			       VR_VERSION, yaml_get_version_string(), cairo_version_string(), pango_version_string(),
			       blas, VR_BLAS);
			return 0;
		}
		case ':':
			error_line(NULL, "option '%s' needs a value (see vibreport --help)", argv[optind - 1]);
			return vr_exit_code(VR_E_USAGE);
		default:
			if (o)
				break;
			error_line(NULL, "unknown option '%s' (see vibreport --help)", argv[optind - 1]);
			return vr_exit_code(VR_E_USAGE);
		}
	}
	if (optind == argc) {
		error_line(NULL, "no case file given (expected vibreport [OPTIONS] CASE.yaml...)");
		vr_cliopts_usage(stderr);
		return vr_exit_code(VR_E_USAGE);
	}
	return -1;
}

static bool address_space_enough(bool draws)
{
	unsigned long long need = vr_rlimits_need(draws), have = vr_rlimits_address();
	if (have >= need)
		return true;
	error_line(NULL,
		   "address space is limited to %llu MiB (ulimit -v), below the %llu MiB a run needs (expected a "
		   "larger limit: the BLAS and the renderer reserve their buffers up front)",
		   have >> 20, need >> 20);
	return false;
}

/* The one clock of the run into opt: SOURCE_DATE_EPOCH (reproducible
 * builds set it), else now; -1 to go on, else the exit code. */
static int run_clock(struct options *opt)
{
	const char *sde = getenv("SOURCE_DATE_EPOCH");
	opt->when = (long long)time(NULL);
	if (sde && *sde) {
		char *end;
		errno = 0;
		long long v = strtoll(sde, &end, 10);
		if (errno || *end || v < 0 || v > 253402300799LL) { /* a PDF date has four digits of year */
			error_line(NULL,
				   "SOURCE_DATE_EPOCH '%.40s' is not a time (expected whole seconds since 1970-01-01 "
				   "UTC, up to the end of 9999)",
				   sde);
			return vr_exit_code(VR_E_USAGE);
		}
		opt->when = v;
		opt->reproducible = true;
	}
	return -1;
}

static int run_main(int argc, char **argv)
{
	json_diagnostics = vr_cliopts_json_diagnostics(argc, argv);
	struct options opt;
	int code = parse_options(argc, argv, &opt);
	if (code >= 0)
		return code;
	if ((code = run_clock(&opt)) >= 0)
		return code;
	if (!address_space_enough(!opt.check && (opt.formats & (VR_F_PDF | VR_F_SVG | VR_F_PNG))))
		return vr_exit_code(VR_E_NOMEM);
	/* one BLAS thread until a model large enough for more is solved */
	vr_modal_threads(0);
	/* fontconfig picks fonts by the environment's language (LANG=he_IL
	 * drops DejaVu Sans Mono): one language, one PDF */
	setenv("FC_LANG", "en", 1);
	struct vr_fontprobe probe;
	vr_fontprobe_start(&probe, !opt.check && (opt.formats & (VR_F_PDF | VR_F_SVG | VR_F_PNG)));
	opt.fonts = &probe;
	/* the template gives the page and fonts for figures too: load it once */
	struct vr_template *tpl = NULL;
	/* the template's plan is what results.json holds too: the formats choose
	 * files, not content (-f json computes what the report would show) */
	if (!opt.check) {
		struct vr_diag d = {0};
		char dir[4096];
		vr_places_templates(dir, sizeof dir);
		if (vr_template_load(opt.template_name, dir, &tpl, &d) ||
		    (opt.figures && vr_template_select(tpl, opt.figures, &d))) {
			vr_template_free(tpl);
			print_diag(&d);
			vr_fontprobe_wait(&probe);
			return vr_exit_code(d.status);
		}
	}
	opt.tpl = tpl;
	opt.plan = vr_template_plan(tpl);
	struct vr_junit_batch jb;
	struct vr_diag jd = {0};
	opt.junit_batch = &jb;
	if (opt.junit && vr_junit_begin(opt.junit, argv + optind, (size_t)(argc - optind), &jb, &jd)) {
		print_diag(&jd);
		vr_fontprobe_wait(&probe);
		vr_template_free(tpl);
		return vr_exit_code(jd.status);
	}
	if (opt.junit) {
		junit_owner = getpid();
		junit_live = &jb;
	}
	int worst = run_all(&opt, argv + optind, (size_t)(argc - optind));
	vr_fontprobe_wait(&probe); /* a case that failed before drawing left it running */
	if (opt.junit && vr_junit_end(&jb, argv + optind, (size_t)(argc - optind), &jd)) {
		print_diag(&jd);
		int jcode = vr_exit_code(jd.status);
		worst = jcode > worst ? jcode : worst;
	}
	junit_live = NULL;
	vr_diag_free(&jd);
	vr_template_free(tpl);
	return worst;
}

/* Under an address-space limit below any run's, a threaded OpenBLAS
 * (-Dblas=system) retries its buffers forever and would join those threads
 * at exit: such a process ends with _exit, its streams flushed. */
int main(int argc, char **argv)
{
	bool tight = vr_rlimits_address() < vr_rlimits_need(false);
	int code = run_main(argc, argv);
	if (tight) {
		fflush(NULL);
		_exit(code);
	}
	return code;
}
