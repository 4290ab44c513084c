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
	free(s);
}

enum vr_status vr_response_sweep(size_t n, const double *M, const double *K, const double *C,
				 const struct vr_modal *modes, const double *zeta,
				 const struct vr_forcing *f, const double *omegas, size_t npts,
				 const struct vr_progress *progress, struct vr_sweep **out, struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	struct vr_sweep *sw = calloc(1, sizeof *sw);
	double *Ct = calloc(n * n, sizeof *Ct), *cmod = calloc(n, sizeof *cmod);
	double complex *A = calloc(n * n, sizeof *A), *X = calloc(n, sizeof *X), *F = calloc(n, sizeof *F),
		       *Q = calloc(n, sizeof *Q);
	lapack_int *ipiv = calloc(n, sizeof *ipiv);
	*out = NULL;
	if (npts < 2) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "a sweep needs at least two points (got %zu)", npts);
		goto fail;
	}
	if (!sw || !Ct || !cmod || !A || !X || !F || !Q || !ipiv ||
	    !(sw->omega = calloc(npts, sizeof *sw->omega)) || !(sw->amp = calloc(npts * n, sizeof *sw->amp)) ||
	    !(sw->phase = calloc(npts * n, sizeof *sw->phase))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	sw->n = n;
	sw->npts = npts;
	if ((s = vr_modal_damping(modes, M, zeta, Ct, d)))
		goto fail;
	for (size_t k = 0; k < n; k++) { /* the modal path's damping: diagonal of Phi^T C Phi */
		const double *p = modes->phi + k * n;
		cmod[k] = 2 * zeta[k] * modes->omega[k];
		if (C)
			for (size_t i = 0; i < n; i++)
				for (size_t j = 0; j < n; j++)
					cmod[k] += p[i] * C[i * n + j] * p[j];
	}
	if (C)
		for (size_t i = 0; i < n * n; i++)
			Ct[i] += C[i];
	for (size_t pt = 0; pt < npts; pt++) {
		double w = omegas[pt];
		sw->omega[pt] = w;
		if (progress && progress->fn && pt % 64 == 0)
			progress->fn(progress->ctx, "sweep", pt, npts);
		forcing_at(f, n, w, F);
		for (size_t i = 0; i < n * n; i++)
			A[i] = CMPLX(K[i] - w * w * M[i], w * Ct[i]);
		memcpy(X, F, n * sizeof *X);
		lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, (lapack_complex_double *)A,
						(lapack_int)n, ipiv, (lapack_complex_double *)X, (lapack_int)n);
		if (info > 0) {
			s = vr_fail(d, VR_E_DATA, NULL, 0, 0,
				    "the sweep meets an undamped natural frequency at %.6g rad/s (expected damping, "
				    "or a sweep that avoids it)",
				    w);
			goto fail;
		}
		/* the cross-check: modal superposition at the same frequency */
		double big = 0, diff = 0;
		for (size_t k = 0; k < n; k++) {
			const double *p = modes->phi + k * n;
			double complex qk = 0;
			for (size_t i = 0; i < n; i++)
				qk += p[i] * F[i];
			Q[k] = qk / CMPLX(modes->lambda[k] - w * w, w * cmod[k]);
		}
		for (size_t j = 0; j < n; j++) {
			double complex xm = 0;
			for (size_t k = 0; k < n; k++)
				xm += modes->phi[k * n + j] * Q[k];
			sw->amp[pt * n + j] = cabs(X[j]);
			sw->phase[pt * n + j] = cabs(X[j]) > 0 ? vr_wrap_pi(-carg(X[j])) : 0;
			big = fmax(big, cabs(X[j]));
			diff = fmax(diff, cabs(X[j] - xm));
		}
		if (big > 0)
			sw->modal_difference = fmax(sw->modal_difference, diff / big);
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
	free(A);
	free(X);
	free(F);
	free(Q);
	free(ipiv);
	return s;
}

void vr_transient_free(struct vr_transient *t)
{
	if (!t)
		return;
	free(t->x);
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

static enum vr_status newmark(size_t n, const double *M, const double *K, const double *Ct,
			      const double *f_re, const double *f_im, double w, double duration, size_t samples,
			      double dtmax, double *x, struct vr_diag *d)
{
	/* average acceleration: unconditionally stable, second order */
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
	memset(x, 0, n * sizeof *x);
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
		memcpy(x + k * n, u, n * sizeof *u);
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

enum vr_status vr_response_transient(size_t n, const double *M, const double *K, const double *C,
				     const struct vr_modal *modes, const double *zeta,
				     const double *f_re, const double *f_im, const struct vr_harmonic *steady,
				     double duration, size_t samples, bool exact, struct vr_transient **out,
				     struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	double w = steady->omega;
	struct vr_transient *tr = calloc(1, sizeof *tr);
	struct mode_free *mf = calloc(n, sizeof *mf);
	double complex *P = calloc(n, sizeof *P);
	double *Ct = NULL;
	*out = NULL;
	if ((double)samples * (double)n > 5e7) {
		s = vr_fail(d, VR_E_DATA, NULL, 0, 0,
			    "transient of %zu samples x %zu DOF exceeds the 5e7-value budget (expected fewer samples)",
			    samples, n);
		goto fail;
	}
	if (!tr || !mf || !P || !(tr->x = calloc(samples * n, sizeof *tr->x)) ||
	    !(tr->peak = calloc(n, sizeof *tr->peak)) || !(tr->settle = calloc(n, sizeof *tr->settle))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	tr->n = n;
	tr->samples = samples;
	tr->duration = duration;
	tr->exact = exact;
	if (exact) {
		/* q_k'' + c_k q_k' + l_k q_k = Im(Q_k e^{iwt}) */
		for (size_t k = 0; k < n; k++) {
			double complex Q = steady->modal_force[k] * cexp(CMPLX(0, steady->modal_force_phase[k]));
			P[k] = Q / CMPLX(modes->lambda[k] - w * w, w * steady->modal_c[k]);
			mf[k] = mode_from_rest(modes->lambda[k], steady->modal_c[k], P[k], w);
		}
		for (size_t i = 0; i < samples; i++) {
			double t = duration * (double)i / (double)(samples - 1);
			double complex e = cexp(CMPLX(0, w * t));
			for (size_t k = 0; k < n; k++) {
				double qk = cimag(P[k] * e) + mode_free_at(&mf[k], t);
				for (size_t j = 0; j < n; j++)
					tr->x[i * n + j] += modes->phi[k * n + j] * qk;
			}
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
		double wmax = fmax(w, modes->omega[n - 1]);
		if ((s = newmark(n, M, K, Ct, f_re, f_im, w, duration, samples, 2 * M_PI / wmax / 40, tr->x, d)))
			goto fail;
	}
	/* peaks, and when each mass stays within 5 % of its steady amplitude */
	for (size_t j = 0; j < n; j++) {
		double tol = 0.05 * steady->amp[j], last_bad = 0;
		for (size_t i = 0; i < samples; i++) {
			double t = duration * (double)i / (double)(samples - 1);
			double xs = steady->amp[j] * sin(w * t - steady->phase[j]), x = tr->x[i * n + j];
			tr->peak[j] = fmax(tr->peak[j], fabs(x));
			if (fabs(x - xs) > tol)
				last_bad = t;
		}
		tr->settle[j] = last_bad;
	}
	*out = tr;
	goto done;
fail:
	vr_transient_free(tr);
done:
	free(mf);
	free(P);
	free(Ct);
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
