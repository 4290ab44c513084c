/* sweep — steady state over many forcing frequencies; see sweep.h.
 * Workspaces are sized from n and allocated once per call, never inside the
 * frequency loop. */
#include <cblas.h>
#include "cplx.h"
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sweep.h"

static void forcing_at(const struct vr_forcing *f, size_t n, double w, double complex *F)
{
	for (size_t j = 0; j < n; j++) {
		double re, im;
		vr_forcing_at(f, j, w, &re, &im);
		F[j] = CMPLX(re, im);
	}
}

void vr_sweep_free(struct vr_sweep *s)
{
	if (!s)
		return;
	free(s->omega);
	free(s->tf_amp); /* with tf_lag, one block */
	free(s->amp);
	free(s->phase);
	free(s->keep);
	free(s);
}

size_t vr_sweep_keep(const struct vr_harmonic *h, size_t n, size_t rows, size_t *keep)
{
	if (!h || (double)rows * (double)n <= VR_HOLD_VALUES) {
		for (size_t j = 0; j < n; j++)
			keep[j] = j;
		return n;
	}
	return vr_response_largest_in_order(h, VR_KEEP, keep);
}

bool vr_sweep_held(const size_t *keep, size_t nkeep, size_t j, size_t *at)
{
	size_t lo = 0, hi = nkeep;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (keep[mid] < j)
			lo = mid + 1;
		else
			hi = mid;
	}
	if (!(lo < nkeep && keep[lo] == j))
		return false;
	*at = lo;
	return true;
}

/* Hold the kept DOFs of one row and hand the whole row on. */
static enum vr_status emit(struct vr_sweep *sw, size_t pt, const double *amp, const double *phase,
			   const struct vr_rows *rows, double x, struct vr_diag *d)
{
	for (size_t i = 0; i < sw->nkeep; i++) {
		sw->amp[pt * sw->nkeep + i] = amp[sw->keep[i]];
		sw->phase[pt * sw->nkeep + i] = phase[sw->keep[i]];
	}
	return rows && rows->row ? rows->row(rows->ctx, x, amp, phase, d) : VR_OK;
}

#define VR_SWEEP_BLOCK 64 /* frequencies per product Phi q */

static enum vr_status undamped(double w, struct vr_diag *d)
{
	return vr_fail(d, VR_E_DATA, NULL, 0, 0,
		       "the sweep meets an undamped natural frequency at %.6g rad/s (expected damping, or a sweep "
		       "that avoids it)",
		       w);
}

/* One call's inputs and workspaces, all sized from n and the modal basis
 * once; ws_free owns the buffers, the caller the inputs. */
struct ws {
	size_t n, nm;
	const double *M, *K, *C, *zeta;
	const struct vr_modal *modes;
	const struct vr_forcing *f;
	enum vr_sweep_method method;
	bool check;		      /* solve the first, middle and last points directly too */
	double *Ct;		      /* the total damping as a matrix, for a direct solve */
	double *cmod;		      /* nm modal damping coefficients (the modal part alone with the correction) */
	const struct vr_dashpots *dp; /* the caller's factor, or own */
	struct vr_dashpots own;
	size_t p;	     /* the dashpots' rank (VR_SWEEP_DASHPOTS, else 0) */
	double complex *S;   /* p x p + p + 2 nm: the capacitance matrix, its right side, g = 1/den, q */
	lapack_int *ipp;     /* p */
	bool *lu;	     /* per point of a block: a mode the correction cannot take, solved directly */
	double *amp, *phase; /* n, one point */
	double *pr;	     /* 8(n + nm): f_re, f_im, gk_re, gk_im, gc_re, gc_im, u_re, u_im, then their projections */
	double complex *A, *X, *F;
	double *qb, *xb;    /* a block of modal coordinates and their physical motion (at the rows) */
	const size_t *need; /* nx rows formed at every point (NULL: all n) */
	size_t nx;
	double *Ps; /* nx x nm: Phi at those rows (NULL: Phi itself) */
	double *xf; /* 2n: one point's whole motion, where a check needs it */
	lapack_int *ipiv;
};

static void ws_free(struct ws *w)
{
	free(w->Ct);
	free(w->cmod);
	vr_sweep_dashpots_free(&w->own);
	free(w->S);
	free(w->ipp);
	free(w->lu);
	free(w->amp);
	free(w->phase);
	free(w->pr);
	free(w->A);
	free(w->X);
	free(w->F);
	free(w->qb);
	free(w->xb);
	free(w->Ps);
	free(w->xf);
	free(w->ipiv);
}

enum vr_status vr_sweep_dashpots(size_t n, const double *C, const struct vr_modal *modes, struct vr_dashpots *out,
				 struct vr_diag *d)
{
	size_t p = 0, nm = modes->basis;
	*out = (struct vr_dashpots){0};
	if (!C || modes->count != n)
		return VR_OK;
	double *V = malloc(n * n * sizeof *V), *e = malloc(n * sizeof *e), top = 0;
	enum vr_status s = VR_OK;
	if (!V || !e) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	memcpy(V, C, n * n * sizeof *V);
	if (LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'L', (lapack_int)n, V, (lapack_int)n, e))
		goto done; /* no factor: the direct solve */
	for (size_t j = 0; j < n; j++)
		top = fmax(top, fabs(e[j]));
	for (size_t j = 0; j < n; j++)
		if (fabs(e[j]) > 1e-12 * top) { /* kept columns packed to the front */
			memmove(V + p * n, V + j * n, n * sizeof *V);
			e[p++] = e[j];
		}
	if (p == 0 || p > n / 2)
		goto done;
	if (!(out->W = malloc(nm * p * sizeof *out->W)) || !(out->c = malloc(p * sizeof *out->c))) {
		vr_sweep_dashpots_free(out);
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)nm, (int)p, (int)n, 1, modes->phi, (int)n, V, (int)n,
		    0, out->W, (int)nm);
	memcpy(out->c, e, p * sizeof *e);
	out->p = p;
	out->nm = nm;
done:
	free(V);
	free(e);
	return s;
}

void vr_sweep_dashpots_free(struct vr_dashpots *dp)
{
	free(dp->W);
	free(dp->c);
	*dp = (struct vr_dashpots){0};
}

double vr_sweep_point_flops(size_t n, const struct vr_modal *modes, const double *C, const struct vr_dashpots *dp)
{
	double nd = (double)n, nm = (double)modes->basis, p = dp ? (double)dp->p : 0;
	if (!C)
		return 0;
	return p > 0 ? 8 * nm * p * (p + 2) + 8.0 / 3 * p * p * p : 8.0 / 3 * nd * nd * nd;
}

/* Which way the points are found (see enum vr_sweep_method), then the
 * workspaces that way needs. */
static enum vr_status ws_alloc(struct ws *w, struct vr_diag *d)
{
	size_t n = w->n, nm = w->nm;
	bool all = w->modes->count == n;
	enum vr_status s;
	w->method = !w->C ? VR_SWEEP_MODAL : VR_SWEEP_DIRECT;
	if (w->C && !w->dp) {
		if ((s = vr_sweep_dashpots(n, w->C, w->modes, &w->own, d)))
			return s;
		w->dp = &w->own;
	}
	if (w->C && all && w->dp->p) {
		w->method = VR_SWEEP_DASHPOTS;
		w->p = w->dp->p;
	}
	w->check = w->method != VR_SWEEP_DIRECT && all && n <= VR_DIRECT_MAX;
	bool solves = w->check || w->C; /* dashpots: a point at an undamped mode is solved directly */
	w->Ct = solves ? calloc(n * n, sizeof *w->Ct) : NULL;
	w->A = solves ? calloc(n * n, sizeof *w->A) : NULL;
	w->S = w->p ? calloc(w->p * w->p + w->p + 2 * nm, sizeof *w->S) : NULL;
	w->ipp = w->p ? calloc(w->p, sizeof *w->ipp) : NULL;
	w->lu = calloc(VR_SWEEP_BLOCK, sizeof *w->lu);
	w->cmod = calloc(nm, sizeof *w->cmod);
	w->amp = calloc(n, sizeof *w->amp);
	w->phase = calloc(n, sizeof *w->phase);
	w->pr = calloc(8 * (n + nm), sizeof *w->pr);
	w->X = calloc(n, sizeof *w->X);
	w->F = calloc(n, sizeof *w->F);
	w->qb = malloc(2 * VR_SWEEP_BLOCK * nm * sizeof *w->qb);
	w->xb = malloc(2 * VR_SWEEP_BLOCK * w->nx * sizeof *w->xb);
	w->xf = malloc(2 * n * sizeof *w->xf);
	if (w->need && (w->Ps = malloc(w->nx * nm * sizeof *w->Ps)))
		for (size_t k = 0; k < nm; k++)
			for (size_t i = 0; i < w->nx; i++)
				w->Ps[k * w->nx + i] = w->modes->phi[k * n + w->need[i]];
	w->ipiv = calloc(n, sizeof *w->ipiv);
	if ((solves && (!w->Ct || !w->A)) || (w->p && (!w->S || !w->ipp)) || !w->lu || !w->cmod || !w->amp ||
	    !w->phase || !w->pr || !w->X || !w->F || !w->qb || !w->xb || !w->ipiv || !w->xf || (w->need && !w->Ps))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	return VR_OK;
}

static enum vr_status sweep_alloc(struct vr_sweep **out, size_t n, size_t npts, const struct vr_harmonic *h,
				  struct vr_diag *d)
{
	struct vr_sweep *sw = *out = calloc(1, sizeof *sw);
	if (!sw || !(sw->keep = calloc(n, sizeof *sw->keep)) || !(sw->omega = calloc(npts, sizeof *sw->omega)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	sw->n = n;
	sw->npts = npts;
	sw->nkeep = vr_sweep_keep(h, n, npts, sw->keep);
	if (!(sw->amp = calloc(npts * sw->nkeep, sizeof *sw->amp)) ||
	    !(sw->phase = calloc(npts * sw->nkeep, sizeof *sw->phase)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	return VR_OK;
}

/* The damping the paths use (the modal sum's coefficients: with the
 * correction, the modal damping alone; else diag(Phi^T C Phi) added), and
 * Phi^T F(w) = Phi^T f + (Phi^T k_g + i w Phi^T c_g) y as projections done
 * once. */
static enum vr_status ws_prepare(struct ws *w, struct vr_diag *d)
{
	size_t n = w->n;
	enum vr_status s;
	if ((s = vr_response_modal_c(n, w->method == VR_SWEEP_DASHPOTS ? NULL : w->C, w->modes, w->zeta, w->cmod, d)))
		return s;
	if (w->Ct && (s = vr_modal_damping_total(w->modes, w->M, w->zeta, w->C, w->Ct, d)))
		return s;
	double *in = w->pr, *proj = w->pr + 8 * n;
	const struct vr_forcing *f = w->f;
	const double *cols[8] = {f->f_re, f->f_im, f->gk_re, f->gk_im, f->gc_re, f->gc_im, f->u_re, f->u_im};
	for (size_t c = 0; c < 8; c++)
		if (cols[c])
			memcpy(in + c * n, cols[c], n * sizeof *in);
	cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)w->nm, 8, (int)n, 1, w->modes->phi, (int)n, in,
		    (int)n, 0, proj, (int)w->nm);
	return VR_OK;
}

/* The dashpots' part of one point in modal coordinates, by the Woodbury
 * identity: with D0 = diag(den), g = 1/den and q0 = g q_f,
 *   q = q0 - g W z,  (diag(1/(i w c)) + W^T diag(g) W) z = W^T q0.
 * At w = 0 a dashpot pushes nothing: q = q0.  false: the p x p system is
 * singular (the point is solved directly). */
static bool dashpots(struct ws *w, double om, double complex *q)
{
	size_t nm = w->nm, p = w->p;
	const double *W = w->dp->W, *c = w->dp->c; /* nm x p: Phi^T U; p: diag(c) */
	double complex *S = w->S, *r = S + p * p, *g = r + p;
	if (om == 0)
		return true;
	for (size_t a = 0; a < p; a++) {
		const double *wa = W + a * nm;
		for (size_t b = a; b < p; b++) {
			const double *wb = W + b * nm;
			double complex acc = a == b ? 1 / CMPLX(0, om * c[a]) : 0;
			for (size_t k = 0; k < nm; k++)
				acc += wa[k] * g[k] * wb[k];
			S[b * p + a] = S[a * p + b] = acc;
		}
		double complex acc = 0;
		for (size_t k = 0; k < nm; k++)
			acc += wa[k] * q[k];
		r[a] = acc;
	}
	if (LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)p, 1, (lapack_complex_double *)S, (lapack_int)p, w->ipp,
			  (lapack_complex_double *)r, (lapack_int)p))
		return false;
	for (size_t a = 0; a < p; a++)
		for (size_t k = 0; k < nm; k++)
			q[k] -= g[k] * W[a * nm + k] * r[a];
	return true;
}

/* The modal coordinates of b points, then X = Phi q for all of them in one
 * matrix product (re and im as columns): the sweep streams Phi once per
 * block instead of once per point. */
static enum vr_status modal_block(struct ws *w, const double *omegas, size_t b, struct vr_diag *d)
{
	size_t nm = w->nm;
	const double *proj = w->pr + 8 * w->n;
	double complex *g = w->S ? w->S + w->p * w->p + w->p : NULL, *q = g ? g + nm : NULL;
	for (size_t i = 0; i < b; i++) {
		double om = omegas[i];
		double *qr = w->qb + (2 * i) * nm, *qi = w->qb + (2 * i + 1) * nm;
		w->lu[i] = false;
		for (size_t k = 0; k < nm; k++) {
			double complex qf = CMPLX(proj[k], proj[nm + k]);
			double gr, gi;
			vr_forcing_floor(proj[2 * nm + k], proj[3 * nm + k], proj[4 * nm + k], proj[5 * nm + k],
					 w->f->power, om, &gr, &gi);
			qf += CMPLX(gr, gi) + CMPLX(proj[6 * nm + k], proj[7 * nm + k]) * (om * om);
			double complex den = CMPLX(w->modes->lambda[k] - om * om, om * w->cmod[k]);
			if (cabs(den) == 0 && w->method == VR_SWEEP_MODAL)
				return undamped(om, d);
			w->lu[i] |= cabs(den) == 0; /* undamped but for the dashpots: solved directly */
			double complex qk = cabs(den) == 0 ? 0 : qf / den;
			if (g) {
				g[k] = cabs(den) == 0 ? 0 : 1 / den;
				q[k] = qk;
			}
			qr[k] = creal(qk);
			qi[k] = cimag(qk);
		}
		if (w->method != VR_SWEEP_DASHPOTS || w->lu[i])
			continue;
		w->lu[i] = !dashpots(w, om, q);
		for (size_t k = 0; k < nm && !w->lu[i]; k++) {
			qr[k] = creal(q[k]);
			qi[k] = cimag(q[k]);
		}
	}
	int nx = (int)w->nx; /* only the rows asked for: 13 of 2000 on a large model */
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nx, (int)(2 * b), (int)nm, 1,
		    w->Ps ? w->Ps : w->modes->phi, nx, w->qb, (int)nm, 0, w->xb, nx);
	return VR_OK;
}

/* (K - w^2 M + i w C) X = F by LU, into w->X. */
static enum vr_status solve_direct(struct ws *w, double om, struct vr_diag *d)
{
	size_t n = w->n;
	for (size_t j = 0; j < n * n; j++)
		w->A[j] = CMPLX(w->K[j] - om * om * w->M[j], om * w->Ct[j]);
	memcpy(w->X, w->F, n * sizeof *w->X);
	lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, (lapack_complex_double *)w->A,
					(lapack_int)n, w->ipiv, (lapack_complex_double *)w->X, (lapack_int)n);
	return info > 0 ? undamped(om, d) : VR_OK;
}

/* Whether the rows asked for (ascending) take in every held DOF: a sweep
 * that holds every DOF, or one asked for fewer, forms them all. */
static bool rows_cover(const size_t *need, size_t nneed, const size_t *keep, size_t nkeep)
{
	size_t at;
	for (size_t i = 0; i < nkeep; i++)
		if (!vr_sweep_held(need, nneed, keep[i], &at))
			return false;
	return true;
}

/* Point i of the block as the modal sum: at the rows asked for, or (whole)
 * at every DOF, formed from its modal coordinates for a check. */
static void modal_point(struct ws *w, size_t i, bool whole, const double **xr, const double **xi)
{
	size_t n = w->n, nm = w->nm;
	if (!whole || !w->need) {
		*xr = w->xb + 2 * i * w->nx;
		*xi = *xr + w->nx;
		return;
	}
	for (int part = 0; part < 2; part++)
		cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, (int)nm, 1, w->modes->phi, (int)n,
			    w->qb + (2 * i + (size_t)part) * nm, 1, 0, w->xf + (size_t)part * n, 1);
	*xr = w->xf;
	*xi = w->xf + n;
}

/* One point: the modal sum, or the direct solve where the method or the
 * point asks for it (compared with the modal sum when both are there:
 * *diff), amplitudes and lags into w->amp/phase.  whole: every DOF (a
 * check or the residual reads them), else the rows asked for. */
static enum vr_status point(struct ws *w, size_t i, double om, bool whole, bool lu, bool check, double *diff,
			    struct vr_diag *d)
{
	size_t n = w->n;
	enum vr_status s;
	bool direct = w->method == VR_SWEEP_DIRECT || lu;
	if (direct || check || whole) /* the force vector: for a solve or a residual only (n values a point) */
		forcing_at(w->f, n, om, w->F);
	if ((direct || check) && (s = solve_direct(w, om, d)))
		return s;
	whole |= direct || check || !w->need;
	const double *xr, *xi;
	modal_point(w, i, whole, &xr, &xi);
	if (!whole) /* the other DOFs are not formed: nothing reads them */
		for (size_t j = 0; j < n; j++)
			w->X[j] = w->amp[j] = w->phase[j] = 0;
	double big = 0, dmax = 0;
	for (size_t r = 0; r < (whole ? n : w->nx); r++) {
		size_t j = whole ? r : w->need[r];
		double complex x = CMPLX(xr[r], xi[r]);
		if (direct || check)
			dmax = fmax(dmax, cabs(w->X[j] - x));
		if (direct)
			x = w->X[j];
		w->X[j] = x;
		big = fmax(big, cabs(x));
		w->amp[j] = cabs(x);
		w->phase[j] = w->amp[j] > 0 ? vr_wrap_pi(-carg(x)) : 0;
	}
	*diff = (direct && !lu) || check ? (big > 0 ? dmax / big : dmax) : 0;
	return VR_OK;
}

/* The points whose residual is checked, kept until the sweep ends so that
 * one batched product reads K, M and C once for all of them. */
struct checks {
	size_t n, count, cap;
	double *w;
	double complex *X, *F;
};

static enum vr_status checks_alloc(struct checks *k, size_t n, size_t cap, struct vr_diag *d)
{
	*k = (struct checks){.n = n, .cap = cap};
	k->w = malloc(cap * sizeof *k->w);
	k->X = malloc(cap * n * sizeof *k->X);
	k->F = malloc(cap * n * sizeof *k->F);
	return k->w && k->X && k->F ? VR_OK : vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
}

static void checks_add(struct checks *k, double om, const double complex *X, const double complex *F)
{
	if (k->count == k->cap)
		return;
	k->w[k->count] = om;
	memcpy(k->X + k->count * k->n, X, k->n * sizeof *X);
	memcpy(k->F + k->count * k->n, F, k->n * sizeof *F);
	k->count++;
}

/* The largest residual of the points kept. */
static enum vr_status checks_run(struct checks *k, const struct ws *w, double *largest, struct vr_diag *d)
{
	double *r = malloc((k->count ? k->count : 1) * sizeof *r);
	if (!r)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s =
		vr_response_residuals(k->n, w->M, w->K, w->C, w->modes, w->zeta, k->count, k->w, k->X, k->F, r, d);
	for (size_t i = 0; !s && i < k->count; i++)
		*largest = fmax(*largest, r[i]);
	free(r);
	return s;
}

static void checks_free(struct checks *k)
{
	free(k->w);
	free(k->X);
	free(k->F);
}

enum vr_status vr_sweep_run(size_t n, const double *M, const double *K, const double *C, const struct vr_dashpots *dp,
			    const struct vr_modal *modes, const double *zeta, const struct vr_forcing *f,
			    const double *omegas, size_t npts, const struct vr_harmonic *h, const size_t *need,
			    size_t nneed, const struct vr_rows *rows, const struct vr_progress *progress,
			    struct vr_sweep **out, struct vr_diag *d)
{
	struct ws w = {.n = n,
		       .nm = modes->basis,
		       .M = M,
		       .K = K,
		       .C = C,
		       .zeta = zeta,
		       .modes = modes,
		       .f = f,
		       .dp = dp,
		       .nx = n};
	struct vr_sweep *sw = NULL;
	struct checks chk = {0};
	enum vr_status s;
	*out = NULL;
	if (npts < 2) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "a sweep needs at least two points (got %zu)", npts);
		goto done;
	}
	if ((s = sweep_alloc(&sw, n, npts, h, d)))
		goto done;
	if (need && rows_cover(need, nneed, sw->keep, sw->nkeep) && nneed < n) {
		w.need = need;
		w.nx = nneed;
	}
	if ((s = ws_alloc(&w, d)) || (s = ws_prepare(&w, d)))
		goto done;
	sw->method = w.method;
	sw->rank = w.p;
	size_t every = npts / 8 > 1 ? npts / 8 : 1; /* residual checks */
	if ((s = checks_alloc(&chk, n, (npts - 1) / every + 2, d)))
		goto done;
	for (size_t p0 = 0; p0 < npts && !s; p0 += VR_SWEEP_BLOCK) {
		size_t b = npts - p0 < VR_SWEEP_BLOCK ? npts - p0 : VR_SWEEP_BLOCK;
		if ((s = modal_block(&w, omegas + p0, b, d)))
			break;
		for (size_t i = 0; i < b && !s; i++) {
			size_t pt = p0 + i;
			double om = omegas[pt], diff = 0;
			bool check = w.check && (pt == 0 || pt == npts / 2 || pt == npts - 1);
			sw->omega[pt] = om;
			if (progress && progress->fn && pt % 64 == 0)
				progress->fn(progress->ctx, "sweep", pt, npts);
			bool residual = pt % every == 0 || pt == npts - 1;
			if ((s = point(&w, i, om, residual, w.lu[i], check, &diff, d)))
				break;
			sw->checked += check || w.method == VR_SWEEP_DIRECT;
			sw->modal_difference = fmax(sw->modal_difference, diff);
			if (residual)
				checks_add(&chk, om, w.X, w.F);
			s = emit(sw, pt, w.amp, w.phase, rows, om, d);
		}
	}
	if (!s)
		s = checks_run(&chk, &w, &sw->residual, d);
	if (!s && progress && progress->fn)
		progress->fn(progress->ctx, "sweep", npts, npts);
done:
	checks_free(&chk);
	ws_free(&w);
	if (s)
		vr_sweep_free(sw);
	else
		*out = sw;
	return s;
}

void vr_transfer_free(struct vr_transfer *t)
{
	if (!t)
		return;
	free(t->amp);
	free(t->lag);
	free(t);
}

/* One input's row of H: each output's amplitude and lag at point p. */
struct transfer_row {
	struct vr_transfer *t;
	size_t i, p;
};

static enum vr_status transfer_row(void *ctx, double w, const double *amp, const double *lag, struct vr_diag *d)
{
	struct transfer_row *tr = ctx;
	struct vr_transfer *t = tr->t;
	size_t at = tr->p * t->nin * t->nout + tr->i * t->nout;
	for (size_t o = 0; o < t->nout; o++) {
		t->amp[at + o] = amp[t->out[o]];
		t->lag[at + o] = lag[t->out[o]];
	}
	vr_sweep_to_power(w, t->power, t->amp + at, t->lag + at, t->nout);
	tr->p++;
	return VR_OK;
}

enum vr_status vr_sweep_transfer(size_t n, const double *M, const double *K, const double *C,
				 const struct vr_dashpots *dp, const struct vr_modal *modes, const double *zeta,
				 const double *omegas, size_t npts, const struct vr_harmonic *h, const size_t *in,
				 size_t nin, const size_t *out, size_t nout, size_t power,
				 const struct vr_progress *progress, struct vr_transfer **result, struct vr_diag *d)
{
	*result = NULL;
	struct vr_transfer *t = calloc(1, sizeof *t);
	double *unit = calloc(2 * n, sizeof *unit);
	enum vr_status s = VR_OK;
	if (!t || !unit || nin > 8 || nout > 8 || !(t->amp = calloc(nin * nout * npts, sizeof *t->amp)) ||
	    !(t->lag = calloc(nin * nout * npts, sizeof *t->lag))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	t->nin = nin;
	t->nout = nout;
	t->npts = npts;
	t->power = power;
	t->omega = omegas;
	memcpy(t->in, in, nin * sizeof *in);
	memcpy(t->out, out, nout * sizeof *out);
	for (size_t i = 0; !s && i < nin; i++) {
		memset(unit, 0, 2 * n * sizeof *unit);
		unit[in[i]] = 1;
		struct vr_forcing f = {.f_re = unit, .f_im = unit + n};
		struct transfer_row tr = {t, i, 0};
		struct vr_rows rows = {transfer_row, &tr};
		struct vr_sweep *sw = NULL;
		s = vr_sweep_run(n, M, K, C, dp, modes, zeta, &f, omegas, npts, h, NULL, 0, &rows, progress, &sw, d);
		vr_sweep_free(sw);
	}
	if (!s) {
		*result = t;
		t = NULL;
	}
done:
	vr_transfer_free(t);
	free(unit);
	return s;
}

/* n amplitudes and lags at w, in place, as velocity (p = 1) or acceleration
 * (p = 2): each amplitude times w^p, each lag p quarter periods less
 * (velocity leads displacement). */
void vr_sweep_to_power(double w, size_t p, double *amp, double *lag, size_t n)
{
	double k = pow(w, (double)p);
	for (size_t j = 0; j < n; j++) {
		amp[j] *= k;
		if (lag)
			lag[j] = vr_wrap_pi(lag[j] - (double)p * M_PI / 2);
	}
}
