/* sweep — the response module's frequency sweeps, start-up transients and the
 * damping-model check.  Workspaces are sized from n and allocated once per
 * call, never inside the frequency or time loop. */
#include <cblas.h>
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "response.h"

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

size_t vr_response_largest(const struct vr_harmonic *h, size_t max, size_t *idx)
{
	size_t k = 0;
	for (size_t j = 0; j < h->n; j++) {
		if (k == max && !(h->amp[j] > h->amp[idx[k - 1]]))
			continue; /* ties keep the earlier DOF */
		size_t i = k < max ? k++ : k - 1;
		for (; i > 0 && h->amp[j] > h->amp[idx[i - 1]]; i--)
			idx[i] = idx[i - 1];
		idx[i] = j;
	}
	return k;
}

size_t vr_response_largest_in_order(const struct vr_harmonic *h, size_t max, size_t *idx)
{
	size_t k = vr_response_largest(h, max, idx);
	for (size_t i = 1; i < k; i++) /* back to DOF order */
		for (size_t j = i; j > 0 && idx[j] < idx[j - 1]; j--) {
			size_t t = idx[j];
			idx[j] = idx[j - 1];
			idx[j - 1] = t;
		}
	return k;
}

size_t vr_response_keep(const struct vr_harmonic *h, size_t n, size_t rows, size_t *keep)
{
	if (!h || (double)rows * (double)n <= VR_HOLD_VALUES) {
		for (size_t j = 0; j < n; j++)
			keep[j] = j;
		return n;
	}
	return vr_response_largest_in_order(h, VR_KEEP, keep);
}

size_t vr_response_held(const size_t *keep, size_t nkeep, size_t j)
{
	size_t lo = 0, hi = nkeep;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (keep[mid] < j)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo < nkeep && keep[lo] == j ? lo : 0;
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

enum vr_status vr_response_sweep(size_t n, const double *M, const double *K, const double *C,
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
	sw->nkeep = vr_response_keep(h, n, npts, sw->keep);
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

void vr_transient_free(struct vr_transient *t)
{
	if (!t)
		return;
	free(t->x);
	free(t->keep);
	free(t->peak);
	free(t->settle);
	free(t);
}

/* One mode from rest: q'' + c q' + l q = Re(B e^{iwt}) ... written with the
 * steady particular solution qp(t) = Im(P e^{iwt}) and a homogeneous part that
 * cancels qp(0) and qp'(0). */
struct mode_free {
	double complex r1, r2; /* roots of s^2 + c s + l */
	double complex c1, c2; /* coefficients of e^{r1 t}, e^{r2 t} (or c1 + c2 t when equal) */
	bool repeated;
};

static struct mode_free mode_from_rest(double l, double c, double complex P, double w)
{
	struct mode_free m = {0};
	double q0 = cimag(P), v0 = cimag(CMPLX(0, w) * P); /* qp(0), qp'(0) */
	double complex disc = csqrt(CMPLX(c * c / 4 - l, 0));
	m.r1 = -c / 2 + disc;
	m.r2 = -c / 2 - disc;
	if (cabs(m.r1 - m.r2) <= 1e-9 * (cabs(m.r1) + cabs(m.r2) + 1e-300)) {
		/* repeated root r: (c1 + c2 t) e^{rt}; rigid undamped modes have r = 0 */
		m.repeated = true;
		m.c1 = -q0;
		m.c2 = -v0 - m.r1 * m.c1;
	} else {
		/* c1 + c2 = -q0, r1 c1 + r2 c2 = -v0 */
		m.c2 = (-v0 + m.r1 * q0) / (m.r2 - m.r1);
		m.c1 = -q0 - m.c2;
	}
	return m;
}

static double mode_free_at(const struct mode_free *m, double t)
{
	if (m->repeated)
		return creal((m->c1 + m->c2 * t) * cexp(m->r1 * t));
	return creal(m->c1 * cexp(m->r1 * t) + m->c2 * cexp(m->r2 * t));
}

/* One sample of a history: peaks, settling, the held DOFs, the sink. */
static enum vr_status sample(struct vr_transient *tr, const struct vr_harmonic *steady, size_t i, const double *x,
			     const struct vr_rows *rows, struct vr_diag *d)
{
	double t = tr->duration * (double)i / (double)(tr->samples - 1), w = steady->omega;
	for (size_t j = 0; j < tr->n; j++) {
		double xs = steady->amp[j] * sin(w * t - steady->phase[j]);
		tr->peak[j] = fmax(tr->peak[j], fabs(x[j]));
		if (fabs(x[j] - xs) > 0.05 * steady->amp[j])
			tr->settle[j] = t;
	}
	for (size_t k = 0; k < tr->nkeep; k++)
		tr->x[i * tr->nkeep + k] = x[tr->keep[k]];
	return rows && rows->row ? rows->row(rows->ctx, t, x, NULL, d) : VR_OK;
}

static enum vr_status newmark(size_t n, const double *M, const double *K, const double *Ct,
			      const double *f_re, const double *f_im, double w, double dtmax,
			      struct vr_transient *tr, const struct vr_harmonic *steady, const struct vr_rows *rows,
			      struct vr_diag *d)
{
	/* average acceleration: unconditionally stable, second order */
	double duration = tr->duration;
	size_t samples = tr->samples;
	size_t sub = (size_t)ceil(duration / (double)(samples - 1) / dtmax);
	if (sub < 1)
		sub = 1;
	double h = duration / (double)(samples - 1) / (double)sub;
	enum vr_status s = VR_OK;
	double *Keff = malloc(n * n * sizeof *Keff), *u = calloc(n, sizeof *u), *v = calloc(n, sizeof *v),
	       *a = calloc(n, sizeof *a), *r = calloc(n, sizeof *r), *tmp = calloc(n, sizeof *tmp);
	lapack_int *ipiv = calloc(n, sizeof *ipiv);
	if (!Keff || !u || !v || !a || !r || !tmp || !ipiv) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < n * n; i++)
		Keff[i] = K[i] + 2 / h * Ct[i] + 4 / (h * h) * M[i];
	if (LAPACKE_dgetrf(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, Keff, (lapack_int)n, ipiv)) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "the Newmark iteration matrix is singular");
		goto done;
	}
	/* from rest with F(0) = Im(F): a(0) = M^-1 F(0) */
	for (size_t j = 0; j < n; j++)
		a[j] = f_im[j];
	{
		double *Mf = malloc(n * n * sizeof *Mf);
		lapack_int *ip2 = calloc(n, sizeof *ip2);
		if (!Mf || !ip2) {
			free(Mf);
			free(ip2);
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto done;
		}
		memcpy(Mf, M, n * n * sizeof *Mf);
		LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, Mf, (lapack_int)n, ip2, a, (lapack_int)n);
		free(Mf);
		free(ip2);
	}
	if ((s = sample(tr, steady, 0, u, rows, d)))
		goto done;
	int ni = (int)n;
	for (size_t k = 1; k < samples; k++) {
		for (size_t st = 0; st < sub; st++) {
			double t1 = ((double)(k - 1) * (double)sub + (double)st + 1) * h;
			/* r = F(t1) + M (4/h^2 u + 4/h v + a) + C (2/h u + v) */
			for (size_t j = 0; j < n; j++) {
				r[j] = f_re[j] * sin(w * t1) + f_im[j] * cos(w * t1);
				tmp[j] = 4 / (h * h) * u[j] + 4 / h * v[j] + a[j];
			}
			cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, 1, M, ni, tmp, 1, 1, r, 1);
			for (size_t j = 0; j < n; j++)
				tmp[j] = 2 / h * u[j] + v[j];
			cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, 1, Ct, ni, tmp, 1, 1, r, 1);
			LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, Keff, (lapack_int)n, ipiv, r, (lapack_int)n);
			for (size_t j = 0; j < n; j++) {
				double un = r[j], vn = 2 / h * (un - u[j]) - v[j];
				a[j] = 4 / (h * h) * (un - u[j]) - 4 / h * v[j] - a[j];
				u[j] = un;
				v[j] = vn;
			}
		}
		if ((s = sample(tr, steady, k, u, rows, d)))
			goto done;
	}
done:
	free(Keff);
	free(u);
	free(v);
	free(a);
	free(r);
	free(tmp);
	free(ipiv);
	return s;
}

#define VR_BLOCK 256 /* samples formed per product Phi q */

enum vr_status vr_response_transient(size_t n, const double *M, const double *K, const double *C,
				     const struct vr_modal *modes, const double *zeta,
				     const double *f_re, const double *f_im, const struct vr_harmonic *steady,
				     double duration, size_t samples, bool exact, const struct vr_rows *rows,
				     struct vr_transient **out, struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	double w = steady->omega;
	size_t nm = modes->basis;
	struct vr_transient *tr = calloc(1, sizeof *tr);
	struct mode_free *mf = calloc(nm, sizeof *mf);
	double complex *P = calloc(nm, sizeof *P);
	double *Ct = NULL, *q = NULL, *xb = NULL;
	*out = NULL;
	if (!tr || !mf || !P || !(tr->keep = calloc(n, sizeof *tr->keep)) || !(tr->peak = calloc(n, sizeof *tr->peak)) ||
	    !(tr->settle = calloc(n, sizeof *tr->settle))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	tr->n = n;
	tr->samples = samples;
	tr->duration = duration;
	tr->exact = exact;
	tr->nkeep = vr_response_keep(steady, n, samples, tr->keep);
	if (!(tr->x = calloc(samples * tr->nkeep, sizeof *tr->x))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	if (exact) {
		/* q_k'' + c_k q_k' + l_k q_k = Im(Q_k e^{iwt}), formed VR_BLOCK
		 * samples at a time and turned into x by one product with Phi */
		if (!(q = malloc(nm * VR_BLOCK * sizeof *q)) || !(xb = malloc(n * VR_BLOCK * sizeof *xb))) {
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto fail;
		}
		for (size_t k = 0; k < nm; k++) {
			double complex Q = steady->modal_force[k] * cexp(CMPLX(0, steady->modal_force_phase[k]));
			P[k] = Q / CMPLX(modes->lambda[k] - w * w, w * steady->modal_c[k]);
			mf[k] = mode_from_rest(modes->lambda[k], steady->modal_c[k], P[k], w);
		}
		for (size_t i0 = 0; i0 < samples; i0 += VR_BLOCK) {
			size_t b = samples - i0 < VR_BLOCK ? samples - i0 : VR_BLOCK;
			for (size_t i = 0; i < b; i++) {
				double t = duration * (double)(i0 + i) / (double)(samples - 1);
				double complex e = cexp(CMPLX(0, w * t));
				for (size_t k = 0; k < nm; k++)
					q[i * nm + k] = cimag(P[k] * e) + mode_free_at(&mf[k], t);
			}
			cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)b, (int)nm, 1, modes->phi,
				    (int)n, q, (int)nm, 0, xb, (int)n);
			for (size_t i = 0; i < b; i++)
				if ((s = sample(tr, steady, i0 + i, xb + i * n, rows, d)))
					goto fail;
		}
	} else {
		if (!(Ct = calloc(n * n, sizeof *Ct))) {
			s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
			goto fail;
		}
		if ((s = vr_modal_damping(modes, M, zeta, Ct, d)))
			goto fail;
		if (C)
			for (size_t i = 0; i < n * n; i++)
				Ct[i] += C[i];
		double wmax = fmax(w, modes->omega[nm - 1]);
		if ((s = newmark(n, M, K, Ct, f_re, f_im, w, 2 * M_PI / wmax / 40, tr, steady, rows, d)))
			goto fail;
	}
	*out = tr;
	goto done;
fail:
	vr_transient_free(tr);
done:
	free(mf);
	free(P);
	free(Ct);
	free(q);
	free(xb);
	return s;
}

double vr_response_caughey(size_t n, const double *M, const double *K, const double *C)
{
	if (!C)
		return 0;
	double big = 0;
	for (size_t i = 0; i < n * n; i++)
		big = fmax(big, fabs(C[i]));
	if (big == 0)
		return 0;
	/* K M^-1 C and C M^-1 K = (K M^-1 C)^T for symmetric K, C, M */
	double *Mf = malloc(n * n * sizeof *Mf), *B = malloc(n * n * sizeof *B), *P = malloc(n * n * sizeof *P);
	lapack_int *ipiv = calloc(n, sizeof *ipiv);
	double r = -1;
	if (Mf && B && P && ipiv) {
		memcpy(Mf, M, n * n * sizeof *Mf);
		memcpy(B, C, n * n * sizeof *B);
		if (!LAPACKE_dgesv(LAPACK_COL_MAJOR, (lapack_int)n, (lapack_int)n, Mf, (lapack_int)n, ipiv, B,
				   (lapack_int)n)) {
			int ni = (int)n;
			cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ni, ni, ni, 1, K, ni, B, ni, 0, P, ni);
			double num = 0, den = 0;
			for (size_t i = 0; i < n; i++)
				for (size_t j = 0; j < n; j++) {
					double dd = P[i * n + j] - P[j * n + i];
					num += dd * dd;
					den += P[i * n + j] * P[i * n + j];
				}
			r = den > 0 ? sqrt(num / den) : 0;
		}
	}
	free(Mf);
	free(B);
	free(P);
	free(ipiv);
	return r;
}
