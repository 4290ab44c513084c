/* response — modal superposition and the direct complex solve. */
#include "response.h"

#include <cblas.h>
#include "cplx.h"
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

double vr_wrap_pi(double a)
{
	a = fmod(a, 2 * M_PI);
	if (a <= -M_PI)
		a += 2 * M_PI;
	else if (a > M_PI)
		a -= 2 * M_PI;
	return a;
}

bool vr_response_direct(size_t n, const struct vr_modal *modes, const double *C)
{
	return C || (modes->count == n && n <= VR_DIRECT_MAX);
}

/* Columns 2p and 2p + 1 of a are the real and imaginary parts of point p:
 * every product below then reads each n x n matrix once for all points,
 * the cost at large n being memory traffic, not arithmetic. */
static void product(int n, int cols, const double *A, const double *x, double *y)
{
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, cols, n, 1, A, n, x, n, 0, y, n);
}

enum vr_status vr_response_residuals(size_t n, const double *M, const double *K, const double *C,
				     const struct vr_modal *modes, const double *zeta, size_t npts, const double *w,
				     const double complex *X, const double complex *F, double *out, struct vr_diag *d)
{
	size_t nm = modes->basis, cols = 2 * npts;
	int ni = (int)n, mi = (int)nm, ci = (int)cols;
	double *v = malloc((5 * n + nm) * cols * sizeof *v);
	if (!v)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	double *x = v, *kx = v + n * cols, *mx = v + 2 * n * cols, *cx = v + 3 * n * cols, *z = v + 4 * n * cols,
	       *y = v + 5 * n * cols;
	for (size_t p = 0; p < npts; p++)
		for (size_t i = 0; i < n; i++) {
			x[2 * p * n + i] = creal(X[p * n + i]);
			x[(2 * p + 1) * n + i] = cimag(X[p * n + i]);
		}
	product(ni, ci, K, x, kx);
	product(ni, ci, M, x, mx);
	if (C)
		product(ni, ci, C, x, cx);
	else
		memset(cx, 0, n * cols * sizeof *cx);
	/* the modal damping M Phi diag(2 zeta w) Phi^T M x, as products with Phi */
	cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, mi, ci, ni, 1, modes->phi, ni, mx, ni, 0, y, mi);
	for (size_t c = 0; c < cols; c++)
		for (size_t k = 0; k < nm; k++)
			y[c * nm + k] *= 2 * zeta[k] * modes->omega[k];
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ni, ci, mi, 1, modes->phi, ni, y, mi, 0, x, ni);
	product(ni, ci, M, x, z); /* x is no longer needed: it held Phi y */
	for (size_t p = 0; p < npts; p++) {
		const double *kr = kx + 2 * p * n, *ki = kr + n, *mr = mx + 2 * p * n, *mim = mr + n,
			     *cr = cx + 2 * p * n, *cim = cr + n, *zr = z + 2 * p * n, *zi = zr + n;
		double num = 0, den = 0, wp = w[p];
		for (size_t i = 0; i < n; i++) {
			/* Z x = (K - w^2 M) x + i w (C + C_modal) x */
			double complex zx = CMPLX(kr[i] - wp * wp * mr[i] - wp * (cim[i] + zi[i]),
						  ki[i] - wp * wp * mim[i] + wp * (cr[i] + zr[i]));
			num += pow(cabs(zx - F[p * n + i]), 2);
			den += pow(cabs(F[p * n + i]), 2);
		}
		out[p] = den > 0 ? sqrt(num / den) : sqrt(num);
	}
	free(v);
	return VR_OK;
}

enum vr_status vr_response_residual(size_t n, const double *M, const double *K, const double *C,
				    const struct vr_modal *modes, const double *zeta, double w, const double complex *X,
				    const double complex *F, double *out, struct vr_diag *d)
{
	return vr_response_residuals(n, M, K, C, modes, zeta, 1, &w, X, F, out, d);
}

enum vr_status vr_response_modal_c(size_t n, const double *C, const struct vr_modal *modes, const double *zeta,
				   double *c, struct vr_diag *d)
{
	size_t nm = modes->basis;
	for (size_t k = 0; k < nm; k++)
		c[k] = 2 * zeta[k] * modes->omega[k];
	if (!C)
		return VR_OK;
	/* diag(Phi^T C Phi) through one product C Phi, in blocks of columns */
	size_t b = 64;
	double *CP = malloc(n * b * sizeof *CP);
	if (!CP)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	for (size_t k0 = 0; k0 < nm; k0 += b) {
		size_t kb = nm - k0 < b ? nm - k0 : b;
		cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)kb, (int)n, 1, C, (int)n,
			    modes->phi + k0 * n, (int)n, 0, CP, (int)n);
		for (size_t k = 0; k < kb; k++)
			c[k0 + k] += cblas_ddot((int)n, modes->phi + (k0 + k) * n, 1, CP + k * n, 1);
	}
	free(CP);
	return VR_OK;
}

void vr_harmonic_free(struct vr_harmonic *h)
{
	if (!h)
		return;
	free(h->modal_force);
	free(h->modal_force_phase);
	free(h->modal_amp);
	free(h->modal_phase);
	free(h->modal_c);
	free(h->re);
	free(h->im);
	free(h->amp);
	free(h->phase);
	free(h);
}

/* A sin(w t - phi) = Re X sin(w t) + Im X cos(w t) with X = A e^{-i phi}:
 * one sine and cosine per order serve every DOF at an instant.  sc gets sin
 * and cos of w t for h and each of hs (2 (1 + nh) values); dof_sc sums DOF
 * j's orders from them. */
static void harmonic_sc(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, double t,
			double *sc)
{
	for (size_t k = 0; k <= nh; k++) {
		double wt = (k ? hs[k - 1] : h)->omega * t;
		sc[2 * k] = sin(wt);
		sc[2 * k + 1] = cos(wt);
	}
}

static double harmonic_dof_sc(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, size_t j,
			      const double *sc)
{
	double x = h->re[j] * sc[0] + h->im[j] * sc[1];
	for (size_t k = 0; k < nh; k++)
		x += hs[k]->re[j] * sc[2 * k + 2] + hs[k]->im[j] * sc[2 * k + 3];
	return x;
}

void vr_harmonic_rows_at(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, double t,
			 const size_t *rows, size_t nrows, double *x)
{
	double sc[2 * (VR_MAX_ORDERS + 1)];
	harmonic_sc(h, hs, nh, t, sc);
	for (size_t i = 0; i < nrows; i++) {
		size_t j = rows ? rows[i] : i;
		x[j] = harmonic_dof_sc(h, hs, nh, j, sc);
	}
}

void vr_sinusoid_add(double w, double a, double b, double t0, double dt, size_t ns, double *y)
{
	double ds = sin(w * dt), dc = cos(w * dt);
	for (size_t i0 = 0; i0 < ns; i0 += 64) {
		double wt = w * (t0 + (double)i0 * dt), s = sin(wt), c = cos(wt);
		size_t end = ns - i0 < 64 ? ns : i0 + 64;
		for (size_t i = i0; i < end; i++) {
			y[i] += a * s + b * c;
			double s1 = s * dc + c * ds;
			c = c * dc - s * ds;
			s = s1;
		}
	}
}

void vr_harmonic_dof_series(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, size_t j,
			    double t0, double dt, size_t ns, double *y)
{
	for (size_t i = 0; i < ns; i++)
		y[i] = 0;
	vr_sinusoid_add(h->omega, h->re[j], h->im[j], t0, dt, ns, y);
	for (size_t k = 0; k < nh; k++)
		vr_sinusoid_add(hs[k]->omega, hs[k]->re[j], hs[k]->im[j], t0, dt, ns, y);
}

/* DOF j of the sum at t (one DOF alone: a sine per order). */
static double harmonic_dof_at(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, size_t j,
			      double t)
{
	double x = h->amp[j] * sin(h->omega * t - h->phase[j]);
	for (size_t k = 0; k < nh; k++)
		x += hs[k]->amp[j] * sin(hs[k]->omega * t - hs[k]->phase[j]);
	return x;
}

/* The sampled extreme of DOF j (sign +1: the largest x, -1: the
 * smallest) refined by a parabola through the best sample and its
 * neighbours. */
static double extreme(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, size_t j, double t0,
		      double dt, size_t ns, double sign)
{
	double best = -(double)INFINITY, tb = t0;
	for (size_t i = 0; i < ns; i++) {
		double t = t0 + (double)i * dt, v = sign * harmonic_dof_at(h, hs, nh, j, t);
		if (v > best) {
			best = v;
			tb = t;
		}
	}
	double y0 = sign * harmonic_dof_at(h, hs, nh, j, tb - dt), y2 = sign * harmonic_dof_at(h, hs, nh, j, tb + dt);
	double den = y0 - 2 * best + y2, u = den < 0 ? 0.5 * (y0 - y2) / den : 0;
	return sign * fmax(best, sign * harmonic_dof_at(h, hs, nh, j, tb + u * dt));
}

void vr_harmonic_peaks(const struct vr_harmonic *h, const struct vr_harmonic *const *hs, size_t nh, double t0,
		       double t1, double *peak, double *p2p)
{
	double wmax = h->omega;
	bool whole = true;
	for (size_t k = 0; k < nh; k++) {
		double r = hs[k]->omega / h->omega;
		wmax = fmax(wmax, hs[k]->omega);
		whole &= fabs(r - round(r)) < 1e-9;
	}
	if (whole) {
		t0 = 0;
		t1 = 2 * M_PI / h->omega;
	}
	double dt = 2 * M_PI / wmax / 64;
	size_t ns = (size_t)fmin(ceil((t1 - t0) / dt), 1e7) + 1;
	for (size_t j = 0; j < h->n; j++) {
		double hi = extreme(h, hs, nh, j, t0, dt, ns, 1), lo = extreme(h, hs, nh, j, t0, dt, ns, -1);
		peak[j] = fmax(fabs(hi), fabs(lo));
		if (p2p)
			p2p[j] = hi - lo;
	}
}

/* Modal superposition; fills the paper's quantities and X_modal (xm). */
static enum vr_status modal(struct vr_harmonic *h, const struct vr_modal *m, const double *zeta, const double *f_re,
			    const double *f_im, double complex *xm, struct vr_diag *d)
{
	size_t n = h->n;
	double w = h->omega;
	for (size_t k = 0; k < m->basis; k++) {
		const double *p = m->phi + k * n;
		double complex Q = 0;
		for (size_t i = 0; i < n; i++)
			Q += p[i] * CMPLX(f_re[i], f_im[i]);
		double c = h->modal_c[k]; /* vr_response_modal_c, filled by the caller */
		double complex den = CMPLX(m->lambda[k] - w * w, w * c);
		if (cabs(den) <= 1e-12 * fmax(m->lambda[k], w * w))
			return vr_fail(d, VR_E_DATA, NULL, 0, 0,
				       "forcing at %.6g rad/s meets the undamped natural frequency "
				       "of mode %zu (%.6g rad/s): the response is unbounded (expected "
				       "damping or another speed)",
				       w, k + 1, m->omega[k]);
		/* Signed amplitude with a phase in (-pi/2, pi/2], as the paper prints
		 * Q_i0: for in-phase forces the phase is 0 and the sign carries it. */
		double th = cabs(Q) > 0 ? carg(Q) : 0, q0 = cabs(Q);
		if (th > M_PI / 2) {
			th -= M_PI;
			q0 = -q0;
		} else if (th <= -M_PI / 2) {
			th += M_PI;
			q0 = -q0;
		}
		h->modal_force[k] = q0;
		h->modal_force_phase[k] = th;
		h->modal_c[k] = c;
		h->modal_amp[k] = q0 / cabs(den);
		h->modal_phase[k] = atan2(cimag(den), creal(den));
		double complex q = Q / den;
		for (size_t i = 0; i < n; i++)
			xm[i] += p[i] * q;
	}
	return VR_OK;
}

/* r = F - Z X with Z = K - w^2 M + i w (Cm + C), O(n^2). */
static void residual_vec(size_t n, const double *M, const double *K, const double *C, const double *Cm, double w,
			 const double complex *F, const double complex *X, double complex *r)
{
	for (size_t i = 0; i < n; i++) {
		double complex z = F[i];
		for (size_t j = 0; j < n; j++)
			z -= CMPLX(K[i * n + j] - w * w * M[i * n + j], w * (Cm[i * n + j] + (C ? C[i * n + j] : 0))) *
			     X[j];
		r[i] = z;
	}
}

static double vec_norm(size_t n, const double complex *v)
{
	double s = 0;
	for (size_t i = 0; i < n; i++)
		s += creal(v[i]) * creal(v[i]) + cimag(v[i]) * cimag(v[i]);
	return sqrt(s);
}

/* The direct solve made accurate: a few steps of iterative refinement with
 * the LU factors (A, ipiv; factored: false when zgesv found them
 * singular), each kept only while it lowers |F - Z X|; then, every mode
 * known, the modal sum xm where it balances F better (a free body forced
 * slowly: the rigid modes' -w^2 M is below the round-off of K's entries in
 * the LU, but exact in modal coordinates).  *direct false when xm is
 * taken. */
static enum vr_status refine(size_t n, const double *M, const double *K, const double *C, const double *Cm, double w,
			     const double complex *A, const lapack_int *ipiv, bool factored, const double complex *F,
			     double complex *X, const double complex *xm, const struct vr_modal *modes,
			     const double *zeta, bool *direct, struct vr_diag *d)
{
	double complex *r = malloc(2 * n * sizeof *r), *X1 = r + n;
	if (!r)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	double fn = vec_norm(n, F), res = (double)INFINITY;
	if (factored) {
		residual_vec(n, M, K, C, Cm, w, F, X, r);
		res = vec_norm(n, r);
	}
	for (int it = 0; factored && it < 3 && res > 1e-15 * fn; it++) {
		LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', (lapack_int)n, 1, (const lapack_complex_double *)A, (lapack_int)n,
			       ipiv, (lapack_complex_double *)r, (lapack_int)n);
		for (size_t i = 0; i < n; i++)
			X1[i] = X[i] + r[i];
		residual_vec(n, M, K, C, Cm, w, F, X1, r);
		double r1 = vec_norm(n, r);
		if (!(r1 < res))
			break;
		res = r1;
		memcpy(X, X1, n * sizeof *X);
	}
	if (modes->count == n && !(res <= 1e-12 * fn)) {
		residual_vec(n, M, K, C, Cm, w, F, xm, r);
		if (vec_norm(n, r) < res) {
			memcpy(X, xm, n * sizeof *X);
			*direct = false;
		}
	}
	free(r);
	return VR_OK;
}

/* The normwise backward error of X from its residual res = |Z X - F| / |F|:
 * |Z| bounded by |K| + w^2 |M| + w (|C| + max_k 2 zeta_k w_k |M|) (the
 * modal damping M Phi D Phi^T M has norm at most max D |M|). */
static double backward_error(size_t n, const double *M, const double *K, const double *C, const struct vr_modal *modes,
			     const double *zeta, double w, const double complex *X, const double complex *F, double res)
{
	double nk = 0, nm = 0, nc = 0, dmax = 0;
	for (size_t i = 0; i < n * n; i++) {
		nk += K[i] * K[i];
		nm += M[i] * M[i];
		nc += C ? C[i] * C[i] : 0;
	}
	for (size_t k = 0; k < modes->basis; k++)
		dmax = fmax(dmax, 2 * zeta[k] * modes->omega[k]);
	double z = sqrt(nk) + w * w * sqrt(nm) + w * (sqrt(nc) + dmax * sqrt(nm)), fn = vec_norm(n, F);
	return res * fn / (z * vec_norm(n, X) + fn);
}

/* The answer X into h: parts, amplitudes, phases (lag positive), the
 * largest, and how far an answer solved directly lies from the modal sum
 * xm. */
static void take_answer(struct vr_harmonic *h, const double complex *X, const double complex *xm, bool direct)
{
	size_t n = h->n;
	double big = 0, diff = 0;
	for (size_t j = 0; j < n; j++) {
		h->re[j] = creal(X[j]);
		h->im[j] = cimag(X[j]);
		h->amp[j] = cabs(X[j]);
		h->phase[j] = h->amp[j] > 0 ? vr_wrap_pi(-carg(X[j])) : 0;
		if (h->amp[j] > h->amp[h->largest])
			h->largest = j;
		big = fmax(big, h->amp[j]);
		diff = fmax(diff, cabs(X[j] - xm[j]));
	}
	h->modal_difference = !direct ? 0 : big > 0 ? diff / big : diff;
}

enum vr_status vr_response_harmonic(size_t n, const double *M, const double *K, const double *C,
				    const struct vr_modal *modes, const double *zeta, const double *f_re,
				    const double *f_im, double omega, struct vr_harmonic **out, struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	bool direct = vr_response_direct(n, modes, C);
	double complex *A = NULL, *X = NULL, *xm = NULL, *F = NULL;
	double *Cm = NULL;
	lapack_int *ipiv = NULL;
	struct vr_harmonic *h = calloc(1, sizeof *h);
	*out = NULL;
	if (!h || !(h->modal_force = calloc(n, sizeof(double))) ||
	    !(h->modal_force_phase = calloc(n, sizeof(double))) || !(h->modal_amp = calloc(n, sizeof(double))) ||
	    !(h->modal_phase = calloc(n, sizeof(double))) || !(h->modal_c = calloc(n, sizeof(double))) ||
	    !(h->re = calloc(n, sizeof(double))) || !(h->im = calloc(n, sizeof(double))) ||
	    !(h->amp = calloc(n, sizeof(double))) || !(h->phase = calloc(n, sizeof(double))) ||
	    !(X = calloc(n, sizeof *X)) || !(xm = calloc(n, sizeof *xm)) || !(F = calloc(n, sizeof *F)) ||
	    (direct && (!(ipiv = calloc(n, sizeof *ipiv)) || !(A = calloc(n * n, sizeof *A)) ||
			!(Cm = calloc(n * n, sizeof *Cm))))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	h->n = n;
	h->count = modes->count;
	h->omega = omega;
	h->direct = direct;
	for (size_t i = 0; i < n; i++)
		F[i] = CMPLX(f_re[i], f_im[i]);
	if ((s = vr_response_modal_c(n, C, modes, zeta, h->modal_c, d)) ||
	    (s = modal(h, modes, zeta, f_re, f_im, xm, d)))
		goto fail;
	if (direct) {
		if ((s = vr_modal_damping(modes, M, zeta, Cm, d)))
			goto fail;
		/* The matrices are symmetric, so the storage order does not matter. */
		for (size_t i = 0; i < n * n; i++)
			A[i] = CMPLX(K[i] - omega * omega * M[i], omega * (Cm[i] + (C ? C[i] : 0)));
		memcpy(X, F, n * sizeof *X);
		lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, (lapack_complex_double *)A,
						(lapack_int)n, ipiv, (lapack_complex_double *)X, (lapack_int)n);
		if (info < 0) {
			s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "zgesv argument %d invalid", (int)-info);
			goto fail;
		}
		if (info > 0 && modes->count < n) {
			s = vr_fail(d, VR_E_DATA, NULL, 0, 0,
				    "the dynamic stiffness K - w^2 M + i w C is singular at %.6g rad/s "
				    "(expected damping or a speed away from the natural frequencies)",
				    omega);
			goto fail;
		}
		if ((s = refine(n, M, K, C, Cm, omega, A, ipiv, info == 0, F, X, xm, modes, zeta, &h->direct, d)))
			goto fail;
	} else {
		memcpy(X, xm, n * sizeof *X); /* the modal sum is the answer */
	}
	if ((s = vr_response_residual(n, M, K, C, modes, zeta, omega, X, F, &h->residual, d)))
		goto fail;
	h->backward = backward_error(n, M, K, C, modes, zeta, omega, X, F, h->residual);
	take_answer(h, X, xm, direct);
	*out = h;
	goto done;
fail:
	vr_harmonic_free(h);
done:
	free(A);
	free(X);
	free(xm);
	free(F);
	free(Cm);
	free(ipiv);
	return s;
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

enum vr_status vr_response_floor_relative(size_t n, const double *M, const struct vr_modal *modes, const double *zeta,
					  const double *gk_re, const double *gk_im, double *gc_re, double *gc_im,
					  struct vr_diag *d)
{
	size_t nm = modes->basis;
	int ni = (int)n, mi = (int)nm;
	double *t = calloc(nm, sizeof *t), *v = calloc(n, sizeof *v);
	if (!t || !v) {
		free(t);
		free(v);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	const double *g[2] = {gk_re, gk_im};
	double *out[2] = {gc_re, gc_im};
	for (int part = 0; part < 2; part++) {
		cblas_dgemv(CblasColMajor, CblasTrans, ni, mi, 1, modes->phi, ni, g[part], 1, 0, t, 1);
		for (size_t k = 0; k < nm; k++)
			t[k] = k < modes->rigid || !(modes->omega[k] > 0) ? 0 : t[k] * 2 * zeta[k] / modes->omega[k];
		cblas_dgemv(CblasColMajor, CblasNoTrans, ni, mi, 1, modes->phi, ni, t, 1, 0, v, 1);
		cblas_dgemv(CblasColMajor, CblasNoTrans, ni, ni, 1, M, ni, v, 1, 1, out[part], 1);
	}
	free(t);
	free(v);
	return VR_OK;
}
