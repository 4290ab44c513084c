/* csv — time-response.csv, the study's CSV and the CSVs of sweeps and
 * histories, written row by row while computed; see csv.h. */
#include "csv.h"
#include "threads.h"
#include "format.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "case.h"
#include "response.h"

/* One CSV row: x, then v at the ncols DOFs cols (NULL: the first ncols),
 * then w likewise (when given).  Returns false when a value is not finite
 * (it is written, and flagged). */
static bool csv_row(FILE *f, double x, const double *v, const double *w, const size_t *cols, size_t ncols)
{
	char buf[4096];
	/* the grid is rpm or Hz back from rad/s: 15 digits give 12000, not
	 * 12000.000000000002, and are exact for every grid a case can ask */
	size_t len = vr_format_shortest(buf, vr_format_round_digits(x, 15));
	bool finite = isfinite(x);
	for (int part = 0; part < 2; part++) {
		const double *a = part ? w : v;
		for (size_t i = 0; a && i < ncols; i++) {
			size_t j = cols ? cols[i] : i;
			if (len > sizeof buf - 40) {
				fwrite(buf, 1, len, f);
				len = 0;
			}
			finite &= isfinite(a[j]) != 0;
			buf[len++] = ',';
			len += vr_format_shortest(buf + len, a[j]);
		}
	}
	buf[len++] = '\n';
	fwrite(buf, 1, len, f);
	return finite;
}

/* study.csv: one row per value. */
static enum vr_status csv_study(struct vr_out *o, const struct vr_case *c, const struct vr_study_result *sr,
				struct vr_diag *d)
{
	FILE *f;
	enum vr_status s = vr_out_open(o, "study.csv", &f, d);
	if (s)
		return s;
	fprintf(f, "%s", sr->parameter);
	for (size_t k = 0; k < sr->nf; k++)
		fprintf(f, ",f%zu_hz", k + 1);
	for (size_t k = 0; k < sr->ntrack; k++)
		fprintf(f, ",amplitude_%s", c->names[sr->track[k]]);
	fputc('\n', f);
	bool bad = false;
	for (size_t i = 0; i < sr->n; i++) {
		double row[VR_STUDY_FREQS + 8];
		memcpy(row, sr->freq + i * sr->nf, sr->nf * sizeof *row);
		if (sr->ntrack)
			memcpy(row + sr->nf, sr->amp + i * sr->ntrack, sr->ntrack * sizeof *row);
		bad |= !csv_row(f, sr->values[i], row, NULL, NULL, sr->nf + sr->ntrack);
	}
	s = vr_out_close(o, f, d);
	if (!s && bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "study.csv: non-finite value (expected finite results; this is a bug)");
	return s;
}

/* transfer-functions.csv: frequency_hz, then |H| of each input-output
 * pair (H_OUTPUT_INPUT), then each one's lag (lag_OUTPUT_INPUT, rad). */
static enum vr_status csv_transfer(struct vr_out *o, const struct vr_case *c, const struct vr_transfer *t,
				   struct vr_diag *d)
{
	FILE *f;
	size_t np = t->nin * t->nout;
	double *row = malloc(2 * np * sizeof *row);
	enum vr_status s = row ? vr_out_open(o, "transfer-functions.csv", &f, d)
			       : vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	if (s) {
		free(row);
		return s;
	}
	fputs("frequency_hz", f);
	for (int lag = 0; lag < 2; lag++)
		for (size_t i = 0; i < t->nin; i++)
			for (size_t k = 0; k < t->nout; k++)
				fprintf(f, ",%s%s_%s", lag ? "lag_" : "H_", c->names[t->out[k]], c->names[t->in[i]]);
	fputc('\n', f);
	bool bad = false;
	for (size_t p = 0; p < t->npts; p++) {
		memcpy(row, t->amp + p * np, np * sizeof *row);
		memcpy(row + np, t->lag + p * np, np * sizeof *row);
		bad |= !csv_row(f, t->omega[p] / (2 * M_PI), row, NULL, NULL, 2 * np);
	}
	free(row);
	s = vr_out_close(o, f, d);
	if (!s && bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "transfer-functions.csv: non-finite value (expected finite results; this is a bug)");
	return s;
}

enum vr_status vr_csv_fits(const char *path, struct vr_loc at, const char *name, size_t rows, size_t cols,
			   struct vr_diag *d)
{
	double bytes = 25.0 * (double)rows * (double)cols;
	if (bytes <= VR_CSV_MAX_BYTES)
		return VR_OK;
	return vr_fail(d, VR_E_DATA, path, at.line, at.col,
		       "%s would take about %.1f GB (%zu rows of %zu numbers; expected at most 4 GiB: fewer samples or "
		       "points, or -f without csv)",
		       name, bytes / 1e9, rows, cols);
}

enum vr_status vr_csv_time_fits(const struct vr_results *r, struct vr_diag *d)
{
	const struct vr_case *c = r->c;
	return vr_csv_fits(c->path, c->loc_samples, "time-response.csv", c->samples, vr_results_csv_ncols(r) + 1, d);
}

enum vr_status vr_csv_write(struct vr_out *o, const struct vr_results *r, struct vr_diag *d)
{
	const struct vr_case *c = r->c;
	double x[VR_MAX_DOF];
	FILE *f;
	enum vr_status s;
	if ((r->study && (s = csv_study(o, c, r->study, d))) ||
	    (r->transfer && (s = csv_transfer(o, c, r->transfer, d))))
		return s;
	if (!r->h) /* a modal analysis has no time response; its modes are in results.json */
		return VR_OK;
	if ((s = vr_csv_time_fits(r, d)))
		return s;
	s = vr_out_open(o, "time-response.csv", &f, d);
	if (s)
		return s;
	fputs("t", f);
	for (size_t i = 0; i < vr_results_csv_ncols(r); i++)
		fprintf(f, ",%s", vr_results_csv_name(r, i));
	fputc('\n', f);
	bool bad = false;
	for (size_t k = 0; k < c->samples; k++) {
		double t = c->t_start + (c->t_end - c->t_start) * (double)k / (double)(c->samples - 1);
		/* every forcing order together, at the DOFs written only */
		vr_harmonic_rows_at(r->h, r->oh, c->norders, t, r->csv_cols, vr_results_csv_ncols(r), x);
		bad |= !csv_row(f, t, x, NULL, r->csv_cols, vr_results_csv_ncols(r));
	}
	s = vr_out_close(o, f, d);
	if (!s && bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "time-response.csv: non-finite sample (expected finite results; this is "
			    "a bug)");
	return s;
}

/* A streamed CSV's rows are formatted and written on a thread of their own,
 * so the analyses go on computing meanwhile: on a small model the writing
 * is two thirds of a sweep's time.  The rows wait raw (x, the written DOFs'
 * values, their lags) in a queue of 32 KiB chunks, up to ROWS_QUEUED bytes,
 * so a long sweep takes little more memory: beyond 8 MiB the caller waits. */
#define ROWS_CHUNK  (32 * 1024)
#define ROWS_QUEUED (8 * 1024 * 1024)

struct rows_chunk {
	struct rows_chunk *next;
	size_t n; /* rows in it */
	double v[];
};

struct vr_csv_rows {
	FILE *f;
	const char *name;
	char path[4096];
	const size_t *cols; /* the DOFs written (vr_results.csv_cols) */
	size_t ncols;
	double xscale;
	bool lags;
	size_t width, cap;	/* doubles a row; rows a chunk */
	struct rows_chunk *cur; /* the one being filled */
	/* between the caller and the thread, under mu */
	pthread_mutex_t mu;
	pthread_cond_t work, room;	 /* a chunk queued; the queue shrank */
	struct rows_chunk *head, **tail; /* the queue */
	size_t queued;			 /* its bytes */
	bool stop, bad;			 /* no more chunks; a non-finite value was written */
	int err;			 /* errno of a failed write, 0 while none */
	bool threaded;
	pthread_t thread;
};

static void rows_write(struct vr_csv_rows *r, const struct rows_chunk *c, bool *bad, int *err)
{
	const double *b = c->v;
	for (size_t k = 0; k < c->n && !*err; k++, b += r->width) {
		*bad |= !csv_row(r->f, b[0], b + 1, r->lags ? b + 1 + r->ncols : NULL, NULL, r->ncols);
		if (ferror(r->f))
			*err = errno ? errno : EIO;
	}
}

static void *rows_thread(void *arg)
{
	struct vr_csv_rows *r = arg;
	pthread_mutex_lock(&r->mu);
	for (;;) {
		while (!r->head && !r->stop)
			pthread_cond_wait(&r->work, &r->mu);
		struct rows_chunk *c = r->head;
		if (!c)
			break;
		if (!(r->head = c->next))
			r->tail = &r->head;
		bool bad = false;
		int err = r->err;
		pthread_mutex_unlock(&r->mu);
		rows_write(r, c, &bad, &err);
		size_t bytes = sizeof *c + c->n * r->width * sizeof(double);
		free(c);
		pthread_mutex_lock(&r->mu);
		r->bad |= bad;
		r->err = err;
		r->queued -= bytes;
		pthread_cond_signal(&r->room);
	}
	pthread_mutex_unlock(&r->mu);
	vr_out_flush(r->f); /* here, not when the analyses' thread closes it */
	return NULL;
}

static struct rows_chunk *rows_chunk_new(const struct vr_csv_rows *r)
{
	struct rows_chunk *c = malloc(sizeof *c + r->cap * r->width * sizeof(double));
	if (c)
		*c = (struct rows_chunk){0};
	return c;
}

/* Queue the filled chunk for the thread (or write it here without one)
 * and start a new one; false when out of memory. */
static bool rows_hand(struct vr_csv_rows *r)
{
	struct rows_chunk *c = r->cur;
	r->cur = NULL;
	if (c && !r->threaded) {
		rows_write(r, c, &r->bad, &r->err);
		c->n = 0;
		r->cur = c;
		return true;
	}
	if (c) {
		pthread_mutex_lock(&r->mu);
		*r->tail = c;
		r->tail = &c->next;
		r->queued += sizeof *c + c->n * r->width * sizeof(double);
		pthread_cond_signal(&r->work);
		while (r->queued > ROWS_QUEUED)
			pthread_cond_wait(&r->room, &r->mu);
		pthread_mutex_unlock(&r->mu);
	}
	return (r->cur = rows_chunk_new(r)) != NULL;
}

/* Hand the last rows over and wait for the thread to end. */
static void rows_finish(struct vr_csv_rows *r)
{
	if (r->cur && r->cur->n)
		rows_hand(r);
	if (!r->threaded)
		return;
	pthread_mutex_lock(&r->mu);
	r->stop = true;
	pthread_cond_signal(&r->work);
	pthread_mutex_unlock(&r->mu);
	pthread_join(r->thread, NULL);
	r->threaded = false;
}

static void rows_free(struct vr_csv_rows *r)
{
	for (struct rows_chunk *c = r->head, *n; c; c = n) {
		n = c->next;
		free(c);
	}
	free(r->cur);
	pthread_mutex_destroy(&r->mu);
	pthread_cond_destroy(&r->work);
	pthread_cond_destroy(&r->room);
	free(r);
}

/* The header, then the thread starts (without one the rows are written as they come). */
static void rows_head(struct vr_csv_rows *r, const char *xhead, const struct vr_results *res)
{
	fputs(xhead, r->f);
	for (size_t i = 0; i < r->ncols; i++)
		fprintf(r->f, ",%s", vr_results_csv_name(res, i));
	for (size_t i = 0; r->lags && i < r->ncols; i++)
		fprintf(r->f, ",lag_%s", vr_results_csv_name(res, i));
	fputc('\n', r->f);
	r->threaded = vr_threads_start(&r->thread, rows_thread, r);
}

enum vr_status vr_csv_rows_open(struct vr_out *o, const char *name, const char *xhead, double xscale,
				const struct vr_results *res, bool lags, struct vr_csv_rows **out, struct vr_diag *d)
{
	*out = NULL;
	struct vr_csv_rows *r = calloc(1, sizeof *r);
	if (!r)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	*r = (struct vr_csv_rows){.name = name,
				  .cols = res->csv_cols,
				  .ncols = vr_results_csv_ncols(res),
				  .xscale = xscale,
				  .lags = lags};
	pthread_mutex_init(&r->mu, NULL);
	pthread_cond_init(&r->work, NULL);
	pthread_cond_init(&r->room, NULL);
	r->tail = &r->head;
	r->width = 1 + r->ncols * (lags ? 2 : 1);
	r->cap = ROWS_CHUNK / (r->width * sizeof(double));
	r->cap = r->cap ? r->cap : 1;
	if (!(r->cur = rows_chunk_new(r))) {
		rows_free(r);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	enum vr_status s = vr_out_open(o, name, &r->f, d);
	if (s) {
		rows_free(r);
		return s;
	}
	snprintf(r->path, sizeof r->path, "%s/%s", vr_out_dir(o), name);
	rows_head(r, xhead, res);
	*out = r;
	return VR_OK;
}

static enum vr_status rows_failed(const struct vr_csv_rows *r, int err, struct vr_diag *d)
{
	return vr_fail(d, VR_E_IO, r->path, 0, 0, "write failed: %s (expected room on the disk)", strerror(err));
}

enum vr_status vr_csv_row(void *ctx, double x, const double *v, const double *w, struct vr_diag *d)
{
	struct vr_csv_rows *r = ctx;
	double *b = r->cur->v + r->cur->n * r->width;
	b[0] = x * r->xscale;
	for (size_t i = 0; i < r->ncols; i++) {
		size_t j = r->cols ? r->cols[i] : i;
		b[1 + i] = v[j];
		if (r->lags)
			b[1 + r->ncols + i] = w[j];
	}
	if (++r->cur->n == r->cap && !rows_hand(r))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	/* a full disk shows up a chunk later, rather than after hours of computing */
	pthread_mutex_lock(&r->mu);
	int err = r->err;
	pthread_mutex_unlock(&r->mu);
	return err ? rows_failed(r, err, d) : VR_OK;
}

void vr_csv_rows_discard(struct vr_out *o, struct vr_csv_rows *r)
{
	if (!r)
		return;
	if (r->cur)
		r->cur->n = 0; /* nothing more to write */
	rows_finish(r);
	vr_out_discard(o, r->f);
	rows_free(r);
}

enum vr_status vr_csv_rows_close(struct vr_out *o, struct vr_csv_rows *r, struct vr_diag *d)
{
	if (!r)
		return VR_OK;
	rows_finish(r);
	enum vr_status s = r->err ? rows_failed(r, r->err, d) : VR_OK;
	enum vr_status s2 = vr_out_close(o, r->f, d);
	s = s ? s : s2;
	if (!s && r->bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "%s: non-finite value (expected finite results; this is a bug)", r->name);
	rows_free(r);
	return s;
}
