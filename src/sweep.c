/* sweep — steady state over many forcing frequencies; see sweep.h.
 * Workspaces are sized from n and allocated once per call, never inside the
 * frequency loop. */
#include <cblas.h>
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sweep.h"

#ifndef CMPLX /* glibc hides C11's CMPLX from clang */
#define CMPLX(x, y) __builtin_complex((double)(x), (double)(y))
#endif

static void forcing_at(const struct vr_forcing *f, size_t n, double w, double complex *F)
{
	for (size_t j = 0; j < n; j++) {
		F[j] = CMPLX(f->f_re[j], f->f_im[j]);
		if (f->k_ground)
			F[j] += CMPLX(f->k_ground[j], w * f->c_ground[j]) * CMPLX(f->y_re, f->y_im);
	}
}

void vr_sweep_free(struct vr_sweep *s)
{
	if (!s)
		return;
	free(s->omega);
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

enum vr_status vr_sweep_run(size_t n, const double *M, const double *K, const double *C,
				 const struct vr_modal *modes, const double *zeta,
				 const struct vr_forcing *f, const double *omegas, size_t npts,
				 const struct vr_harmonic *h, const struct vr_rows *rows,
				 const struct vr_progress *progress, struct vr_sweep **out, struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	size_t nm = modes->basis;
	bool direct = vr_response_direct(n, modes, C);
	int ni = (int)n, mi = (int)nm;
	struct vr_sweep *sw = calloc(1, sizeof *sw);
	double *Ct = direct ? calloc(n * n, sizeof *Ct) : NULL, *cmod = calloc(nm, sizeof *cmod),
	       *amp = calloc(n, sizeof *amp), *phase = calloc(n, sizeof *phase), *pr = calloc(4 * (n + nm), sizeof *pr);
	double complex *A = direct ? calloc(n * n, sizeof *A) : NULL, *X = calloc(n, sizeof *X),
		       *F = calloc(n, sizeof *F);
	double *qb = malloc(2 * VR_SWEEP_BLOCK * nm * sizeof *qb), *xb = malloc(2 * VR_SWEEP_BLOCK * n * sizeof *xb);
	lapack_int *ipiv = calloc(n, sizeof *ipiv);
	*out = NULL;
	if (npts < 2) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "a sweep needs at least two points (got %zu)", npts);
		goto fail;
	}
	if (!sw || (direct && (!Ct || !A)) || !cmod || !amp || !phase || !pr || !X || !F || !qb || !xb || !ipiv ||
	    !(sw->keep = calloc(n, sizeof *sw->keep)) || !(sw->omega = calloc(npts, sizeof *sw->omega))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	sw->n = n;
	sw->npts = npts;
	sw->direct = direct;
	sw->nkeep = vr_sweep_keep(h, n, npts, sw->keep);
	if (!(sw->amp = calloc(npts * sw->nkeep, sizeof *sw->amp)) ||
	    !(sw->phase = calloc(npts * sw->nkeep, sizeof *sw->phase))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	if ((s = vr_response_modal_c(n, C, modes, zeta, cmod, d))) /* the modal path's damping */
		goto fail;
	if (direct) {
		if ((s = vr_modal_damping(modes, M, zeta, Ct, d)))
			goto fail;
		if (C)
			for (size_t i = 0; i < n * n; i++)
				Ct[i] += C[i];
	}
	/* Phi^T F(w) = Phi^T f + (Phi^T k_g + i w Phi^T c_g) y, the three
	 * projections once (pr: f_re, f_im, k_g, c_g in, then out) */
	double *in = pr, *proj = pr + 4 * n;
	memcpy(in, f->f_re, n * sizeof *in);
	memcpy(in + n, f->f_im, n * sizeof *in);
	if (f->k_ground) {
		memcpy(in + 2 * n, f->k_ground, n * sizeof *in);
		memcpy(in + 3 * n, f->c_ground, n * sizeof *in);
	}
	cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, mi, 4, ni, 1, modes->phi, ni, in, ni, 0, proj, mi);
	size_t every = npts / 8 > 1 ? npts / 8 : 1; /* residual checks of the modal path */
	for (size_t p0 = 0; p0 < npts; p0 += VR_SWEEP_BLOCK) {
		/* the modal coordinates of a block of points, then X = Phi q for
		 * all of them in one matrix product (re and im as columns): the
		 * sweep streams Phi once per block instead of once per point */
		size_t b = npts - p0 < VR_SWEEP_BLOCK ? npts - p0 : VR_SWEEP_BLOCK;
		double complex y = CMPLX(f->y_re, f->y_im);
		for (size_t i = 0; i < b; i++) {
			double w = omegas[p0 + i];
			for (size_t k = 0; k < nm; k++) {
				double complex qf = CMPLX(proj[k], proj[nm + k]);
				if (f->k_ground)
					qf += CMPLX(proj[2 * nm + k], w * proj[3 * nm + k]) * y;
				double complex den = CMPLX(modes->lambda[k] - w * w, w * cmod[k]);
				if (!direct && cabs(den) == 0) {
					s = undamped(w, d);
					goto fail;
				}
				double complex q = qf / den;
				qb[(2 * i) * nm + k] = creal(q);
				qb[(2 * i + 1) * nm + k] = cimag(q);
			}
		}
		cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ni, (int)(2 * b), mi, 1, modes->phi, ni, qb, mi, 0,
			    xb, ni);
		for (size_t i = 0; i < b; i++) {
			size_t pt = p0 + i;
			double w = omegas[pt];
			const double *xr = xb + 2 * i * n, *xi = xr + n;
			sw->omega[pt] = w;
			if (progress && progress->fn && pt % 64 == 0)
				progress->fn(progress->ctx, "sweep", pt, npts);
			forcing_at(f, n, w, F);
			if (direct) {
				for (size_t j = 0; j < n * n; j++)
					A[j] = CMPLX(K[j] - w * w * M[j], w * Ct[j]);
				memcpy(X, F, n * sizeof *X);
				lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, (lapack_complex_double *)A,
								(lapack_int)n, ipiv, (lapack_complex_double *)X, (lapack_int)n);
				if (info > 0) {
					s = undamped(w, d);
					goto fail;
				}
			}
			double big = 0, diff = 0;
			for (size_t j = 0; j < n; j++) {
				double complex x = CMPLX(xr[j], xi[j]);
				if (direct) {
					diff = fmax(diff, cabs(X[j] - x));
					x = X[j];
				} else {
					X[j] = x;
				}
				big = fmax(big, cabs(x));
				amp[j] = cabs(x);
				phase[j] = amp[j] > 0 ? vr_wrap_pi(-carg(x)) : 0;
			}
			if (direct && big > 0)
				sw->modal_difference = fmax(sw->modal_difference, diff / big);
			if (pt % every == 0 || pt == npts - 1) {
				double r;
				if ((s = vr_response_residual(n, M, K, C, modes, zeta, w, X, F, &r, d)))
					goto fail;
				sw->residual = fmax(sw->residual, r);
			}
			if ((s = emit(sw, pt, amp, phase, rows, w, d)))
				goto fail;
		}
	}
	if (progress && progress->fn)
		progress->fn(progress->ctx, "sweep", npts, npts);
	*out = sw;
	goto done;
fail:
	vr_sweep_free(sw);
done:
	free(Ct);
	free(cmod);
	free(amp);
	free(phase);
	free(pr);
	free(A);
	free(X);
	free(F);
	free(qb);
	free(xb);
	free(ipiv);
	return s;
}
