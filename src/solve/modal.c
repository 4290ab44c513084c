/* modal — reduction, dsyevd or dsyevr, then sign, rigid-body and degeneracy bookkeeping, checks, residual vectors. */
#define _GNU_SOURCE /* RTLD_DEFAULT */
#include "modal.h"
#include "model.h"

#include <dlfcn.h>
#include <stdio.h>

#include <cblas.h>
#include <lapacke.h>
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

void vr_modal_blas(char *name, size_t size)
{
	/* Debian picks the BLAS/LAPACK at run time (update-alternatives), so ask
	 * the loaded library rather than the build */
	char *(*openblas)(void) = NULL;
	int (*threads)(void) = NULL;
	void *p = dlsym(RTLD_DEFAULT, "openblas_get_config"), *q = dlsym(RTLD_DEFAULT, "openblas_get_num_threads");
	/* POSIX guarantees dlsym's object pointer can carry a function */
	memcpy(&openblas, &p, sizeof p);
	memcpy(&threads, &q, sizeof q);
	int t = threads ? threads() : 1;
	if (openblas)
		snprintf(name, size, "%s, %d thread%s", openblas(), t, t == 1 ? "" : "s");
	else
		snprintf(name, size, "reference BLAS/LAPACK (netlib)");
}

void vr_modal_threads(size_t n)
{
	/* OpenBLAS wakes its threads for every call; on a small model that costs
	 * more than the arithmetic, so small models run on one thread and large
	 * ones on all, through its public openblas_set_num_threads.  Another
	 * BLAS has no such call and is left as it is. */
	void (*set)(int) = NULL;
	int (*procs)(void) = NULL;
	void *p = dlsym(RTLD_DEFAULT, "openblas_set_num_threads"), *q = dlsym(RTLD_DEFAULT, "openblas_get_num_procs");
	memcpy(&set, &p, sizeof p);
	memcpy(&procs, &q, sizeof q);
	if (set)
		set(n >= VR_THREADS_FROM && procs ? procs() : 1);
}

void vr_modal_free(struct vr_modal *m)
{
	if (!m)
		return;
	free(m->lambda);
	free(m->omega);
	free(m->phi);
	free(m->group);
	free(m);
}

size_t vr_modal_group_size(const struct vr_modal *m, size_t k)
{
	if (m->group[k] != k)
		return 1;
	size_t e = k + 1;
	while (e < m->count && m->group[e] == k)
		e++;
	return e - k;
}

/* The largest-magnitude component positive; the first wins near-ties so the
 * choice does not flip with the last bit of round-off. */
static void fix_sign(double *v, size_t n)
{
	size_t best = 0;
	for (size_t i = 1; i < n; i++)
		if (fabs(v[i]) > fabs(v[best]) * (1 + 1e-9))
			best = i;
	if (v[best] < 0)
		for (size_t i = 0; i < n; i++)
			v[i] = -v[i];
}

static double frob(size_t n, const double *A)
{
	double s = 0;
	for (size_t i = 0; i < n * n; i++)
		s += A[i] * A[i];
	return sqrt(s);
}

/* Inside a degenerate group LAPACK may return any orthonormal basis, and
 * different LAPACKs (or thread counts) do.  Replace it by one that depends on
 * the subspace alone: M-orthonormalise the projections of e_1, e_2, ... (DOF
 * order) onto the group's span, keeping the first g independent ones.  With
 * Y the group's columns (Y^T M Y = I), the projection of e_i has coefficients
 * (M Y)[i, :], and M-inner products of combinations of Y are plain dot
 * products of coefficients, so the work is O(n g^2). */
static enum vr_status canonical(struct vr_modal *m, const double *M, size_t k0, size_t g, struct vr_diag *d)
{
	size_t n = m->n;
	double *W = calloc(n * g, sizeof *W), *Q = calloc(g * g, sizeof *Q), *Y = malloc(n * g * sizeof *Y);
	enum vr_status s = VR_OK;
	if (!W || !Q || !Y) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	memcpy(Y, m->phi + k0 * n, n * g * sizeof *Y);
	double big = 0;
	for (size_t i = 0; i < n; i++) {
		for (size_t j = 0; j < g; j++) { /* W[i][j] = (M Y)[i][j] */
			double sum = 0;
			for (size_t l = 0; l < n; l++)
				sum += M[i * n + l] * Y[j * n + l];
			W[i * g + j] = sum;
		}
		double r = 0;
		for (size_t j = 0; j < g; j++)
			r += W[i * g + j] * W[i * g + j];
		big = fmax(big, sqrt(r));
	}
	size_t have = 0;
	for (size_t i = 0; i < n && have < g; i++) {
		double *q = Q + have * g;
		memcpy(q, W + i * g, g * sizeof *q);
		for (int pass = 0; pass < 2; pass++) /* twice is enough (Kahan) */
			for (size_t b = 0; b < have; b++) {
				double dot = 0;
				for (size_t j = 0; j < g; j++)
					dot += Q[b * g + j] * q[j];
				for (size_t j = 0; j < g; j++)
					q[j] -= dot * Q[b * g + j];
			}
		double norm = 0;
		for (size_t j = 0; j < g; j++)
			norm += q[j] * q[j];
		norm = sqrt(norm);
		if (norm <= 1e-6 * big)
			continue; /* e_i adds nothing new to the span */
		for (size_t j = 0; j < g; j++)
			q[j] /= norm;
		have++;
	}
	if (have < g) { /* cannot happen for an M-orthonormal Y: keep LAPACK's basis */
		vr_warn(d, NULL, 0, 0, "degenerate modes %zu-%zu: no canonical basis found, LAPACK's kept", k0 + 1,
			k0 + g);
		goto done;
	}
	for (size_t b = 0; b < g; b++) {
		double *col = m->phi + (k0 + b) * n;
		for (size_t i = 0; i < n; i++) {
			double sum = 0;
			for (size_t j = 0; j < g; j++)
				sum += Y[j * n + i] * Q[b * g + j];
			col[i] = fabs(sum) < 1e-15 * big ? 0 : sum; /* exact zeros stay zeros */
		}
		fix_sign(col, n);
	}
done:
	free(W);
	free(Q);
	free(Y);
	return s;
}

/* Orthonormality and residual: three matrix products, done once. */
/* Orthonormality and residual.  For all modes these cost three n^3 products,
 * more than the solve's own back-transformation; above VR_CHECK_MODES modes a
 * fixed sample is checked (the lowest half of the sample and the rest spread
 * evenly to the top), which costs O(n^2) per checked mode. */
static enum vr_status checks(struct vr_modal *m, const double *M, const double *K, struct vr_diag *d)
{
	size_t n = m->n, count = m->count, ns = count <= VR_CHECK_MODES ? count : VR_CHECK_MODES;
	int ni = (int)n, si = (int)ns;
	double *P = malloc(n * ns * sizeof *P), *KP = malloc(n * ns * sizeof *KP), *MP = malloc(n * ns * sizeof *MP),
	       *G = malloc(ns * ns * sizeof *G), *lam = malloc(ns * sizeof *lam);
	if (!P || !KP || !MP || !G || !lam) {
		free(P);
		free(KP);
		free(MP);
		free(G);
		free(lam);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	for (size_t c = 0; c < ns; c++) {
		size_t k = ns == count || c < ns / 2 ? c
						     : ns / 2 + (c - ns / 2) * (count - ns / 2 - 1) / (ns - ns / 2 - 1);
		memcpy(P + c * n, m->phi + k * n, n * sizeof *P);
		lam[c] = m->lambda[k];
	}
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ni, si, ni, 1, K, ni, P, ni, 0, KP, ni);
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ni, si, ni, 1, M, ni, P, ni, 0, MP, ni);
	cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, si, si, ni, 1, P, ni, MP, ni, 0, G, si);
	double orth = 0, res = 0, nk = frob(n, K), nm = frob(n, M);
	for (size_t k = 0; k < ns; k++)
		for (size_t i = 0; i < ns; i++)
			orth = fmax(orth, fabs(G[k * ns + i] - (i == k)));
	for (size_t k = 0; k < ns; k++) {
		double r = 0, p = 0;
		for (size_t i = 0; i < n; i++) {
			double e = KP[k * n + i] - lam[k] * MP[k * n + i];
			r += e * e;
			p += P[k * n + i] * P[k * n + i];
		}
		double scale = (nk + fabs(lam[k]) * nm) * sqrt(p);
		res = fmax(res, scale > 0 ? sqrt(r) / scale : 0);
	}
	m->orthonormality = orth;
	m->residual = res;
	m->checked = ns;
	free(P);
	free(KP);
	free(MP);
	free(G);
	free(lam);
	return VR_OK;
}

#define TILE 64 /* A[i][j] against A[j][i] tile by tile: the transposed reads stay in cache */

static bool exactly_symmetric(size_t n, const double *A)
{
	return vr_model_asymmetry(n, A) == 0; /* the largest defect is 0 only when every pair is equal */
}

/* The lower triangle again from the untouched strict upper one, and the
 * diagonal from its copy: LAPACK's 'L' routines never read or write above
 * the diagonal, so an exactly symmetric matrix comes back bit for bit. */
static void restore_lower(size_t n, double *A, const double *diag)
{
	for (size_t j0 = 0; j0 < n; j0 += TILE)
		for (size_t i0 = j0; i0 < n; i0 += TILE)
			for (size_t j = j0; j < j0 + TILE && j < n; j++)
				for (size_t i = i0 > j + 1 ? i0 : j + 1; i < i0 + TILE && i < n; i++)
					A[j * n + i] = A[i * n + j];
	for (size_t j = 0; j < n; j++)
		A[j * n + j] = diag[j];
}

/* The solve works in the lower triangles: of K (the reduced matrix, then
 * the tridiagonal reduction) and, for a full M, of M (its Cholesky factor).
 * With exactly symmetric M and K (every model vibreport assembles) those are
 * M's and K's own storage, restored afterwards, so no n x n copy is made;
 * otherwise copies.  work holds what the restore needs. */
struct inplace {
	double *A, *B;	       /* where the reduced K and L live */
	bool ownA, ownB;       /* copies (else M's and K's own storage) */
	double *kdiag, *mdiag; /* n each: the diagonals to restore */
	double *scale;	       /* n: D^-1/2 for a diagonal M */
	bool diagonal;	       /* M is diagonal: scaled, no factor */
};

static void inplace_free(struct inplace *w, size_t n, double *M, double *K)
{
	if (w->A && !w->ownA)
		restore_lower(n, K, w->kdiag);
	if (w->B && !w->ownB)
		restore_lower(n, M, w->mdiag);
	if (w->ownA)
		free(w->A);
	if (w->ownB)
		free(w->B);
	free(w->kdiag);
	free(w->mdiag);
	free(w->scale);
	*w = (struct inplace){0};
}

/* X itself when it may be worked in, else a copy (*copied; NULL: no memory). */
static double *workspace(double *X, size_t n, bool in_place, bool *copied)
{
	if (in_place)
		return X;
	double *c = malloc(n * n * sizeof *c);
	if (c)
		memcpy(c, X, n * n * sizeof *c);
	*copied = c != NULL;
	return c;
}

/* Reduce K phi = lambda M phi to the standard form A y = lambda y (lower
 * triangle of w->A): with a diagonal M (every lumped-mass model) by the
 * scaling D^-1/2 K D^-1/2, otherwise by the Cholesky factor L of M (lower
 * triangle of w->B) and dsygst.  On a non-positive-definite M, *minor is the
 * failing leading minor. */
static enum vr_status reduce(size_t n, double *M, double *K, struct inplace *w, int *minor, struct vr_diag *d)
{
	*minor = 0;
	w->diagonal = true;
	for (size_t i = 0; i < n && w->diagonal; i++)
		for (size_t j = 0; j < n; j++)
			if (i != j && M[i * n + j] != 0) {
				w->diagonal = false;
				break;
			}
	bool sym = exactly_symmetric(n, K) && (w->diagonal || exactly_symmetric(n, M));
	if (!(w->kdiag = malloc(n * sizeof *w->kdiag)) || !(w->mdiag = malloc(n * sizeof *w->mdiag)) ||
	    !(w->scale = malloc(n * sizeof *w->scale)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	for (size_t i = 0; i < n; i++) {
		w->kdiag[i] = K[i * n + i];
		w->mdiag[i] = M[i * n + i];
	}
	if (!(w->A = workspace(K, n, sym, &w->ownA)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	double *A = w->A;
	if (w->diagonal) {
		for (size_t i = 0; i < n; i++) {
			if (!(M[i * n + i] > 0)) {
				*minor = (int)i + 1;
				return VR_OK;
			}
			w->scale[i] = 1 / sqrt(M[i * n + i]);
		}
		for (size_t j = 0; j < n; j++) /* lower triangle only: the upper one stays K */
			for (size_t i = j; i < n; i++)
				A[j * n + i] *= w->scale[i] * w->scale[j];
		return VR_OK;
	}
	if (!(w->B = workspace(M, n, sym, &w->ownB)))
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', (lapack_int)n, w->B, (lapack_int)n);
	if (info > 0) {
		*minor = (int)info;
		return VR_OK;
	}
	info = info ? info
		    : LAPACKE_dsygst(LAPACK_COL_MAJOR, 1, 'L', (lapack_int)n, A, (lapack_int)n, w->B, (lapack_int)n);
	if (info)
		return vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "the reduction to standard form failed (info %d)",
			       (int)info);
	return VR_OK;
}

/* How many of K's directions carry no stiffness: its rank, judged on K
 * scaled to a unit diagonal so that a soft mount far below the stiffest
 * spring still counts.  Pivoted Cholesky stops at the first pivot within
 * roundoff of zero (100 n eps: the Schur complement of an exactly singular
 * K assembled in floating point grows its roundoff about n-fold); a DOF
 * without a spring is a null direction by itself. */
static enum vr_status nullity(size_t n, const double *K, size_t *null, struct vr_diag *d)
{
	size_t *on = malloc(n * sizeof *on), k = 0;
	double *S = NULL;
	lapack_int *piv = malloc(n * sizeof *piv), rank = 0;
	enum vr_status s = VR_OK;
	if (!on || !piv) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	for (size_t i = 0; i < n; i++)
		if (K[i * n + i] > 0)
			on[k++] = i;
	if (k && !(S = malloc(k * k * sizeof *S))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	for (size_t b = 0; b < k; b++)
		for (size_t a = 0; a < k; a++)
			S[b * k + a] = K[on[b] * n + on[a]] / sqrt(K[on[a] * n + on[a]] * K[on[b] * n + on[b]]);
	if (k && LAPACKE_dpstrf(LAPACK_COL_MAJOR, 'L', (lapack_int)k, S, (lapack_int)k, piv, &rank,
				100.0 * (double)k * DBL_EPSILON) < 0)
		rank = 0;
	*null = n - (size_t)rank;
done:
	free(on);
	free(S);
	free(piv);
	return s;
}

/* The candidates below the rigid tolerance of a positive-definite K solved
 * again from M x = mu K x: its largest mu = 1/lambda come out to full
 * relative precision, where K phi = lambda M phi gives them only to
 * roundoff of the largest lambda.  x^T K x = 1, so phi = x / sqrt(mu).
 * false: K is not positive definite after all (nothing changed). */
static bool soft_modes(struct vr_modal *m, const double *M, const double *K, size_t c, struct vr_diag *d)
{
	size_t n = m->n;
	double *A = malloc(n * n * sizeof *A), *B = malloc(n * n * sizeof *B), *mu = malloc(n * sizeof *mu);
	double *z = malloc(n * c * sizeof *z);
	lapack_int *fail = malloc(n * sizeof *fail), found = 0, info = -1;
	if (A && B && mu && z && fail) {
		memcpy(A, M, n * n * sizeof *A);
		memcpy(B, K, n * n * sizeof *B);
		info = LAPACKE_dsygvx(LAPACK_COL_MAJOR, 1, 'V', 'I', 'L', (lapack_int)n, A, (lapack_int)n, B,
				      (lapack_int)n, 0, 0, (lapack_int)(n - c + 1), (lapack_int)n, 0, &found, mu, z,
				      (lapack_int)n, fail);
	}
	bool ok = info == 0 && (size_t)found == c;
	for (size_t k = 0; ok && k < c; k++)
		ok = mu[k] > 0;
	for (size_t k = 0; ok && k < c; k++) { /* the largest mu is the lowest mode */
		m->lambda[k] = 1 / mu[c - 1 - k];
		for (size_t i = 0; i < n; i++)
			m->phi[k * n + i] = z[(c - 1 - k) * n + i] / sqrt(mu[c - 1 - k]);
	}
	free(A);
	free(B);
	free(mu);
	free(z);
	free(fail);
	return ok;
}

/* Which of the lowest eigenvalues are rigid-body modes.  Those within
 * roundoff of zero next to the largest are candidates; they are rigid
 * only as far as K itself is singular.  When K is positive definite they
 * are modes of their own (a 1e-15 N/m mount under a 1e4 N/m spring),
 * solved again to full precision.  When K is singular and a candidate
 * beyond its null directions is left, the solve cannot tell it from the
 * rigid ones: all are taken as rigid, and the run says so. */
static enum vr_status settle_small(struct vr_modal *m, const double *M, const double *K, size_t want, double top,
				   struct vr_diag *d)
{
	size_t c = 0, null = 0;
	while (c < want && (top == 0 || fabs(m->lambda[c]) <= VR_RIGID_TOL * top))
		c++;
	enum vr_status s = c ? nullity(m->n, K, &null, d) : VR_OK;
	if (s || c == 0 || (null == 0 && soft_modes(m, M, K, c, d)))
		return s;
	if (null < c && null > 0 && null + 1 == c)
		vr_warn(d, NULL, 0, 0,
			"mode %zu has a frequency within roundoff of the %zu rigid-body mode%s and is taken as rigid "
			"too",
			c, null, null == 1 ? "" : "s");
	else if (null < c && null > 0)
		vr_warn(d, NULL, 0, 0,
			"modes %zu to %zu have frequencies within roundoff of the %zu rigid-body mode%s and are taken "
			"as rigid too",
			null + 1, c, null, null == 1 ? "" : "s");
	for (size_t k = 0; k < c; k++)
		m->lambda[k] = 0;
	m->rigid = c;
	return VR_OK;
}

enum vr_status vr_modal_solve(size_t n, double *M, double *K, struct vr_modal **out, struct vr_diag *d)
{
	return vr_modal_solve_lowest(n, M, K, n, out, d);
}

/* |A|_inf of a symmetric A held in its lower triangle (column-major);
 * -1 when out of memory. */
static double lower_inf_norm(size_t n, const double *A)
{
	double *rows = calloc(n, sizeof *rows), top = 0;
	if (!rows)
		return -1;
	for (size_t j = 0; j < n; j++)
		for (size_t i = j; i < n; i++) {
			double a = fabs(A[j * n + i]);
			rows[i] += a;
			if (i != j)
				rows[j] += a;
		}
	for (size_t i = 0; i < n; i++)
		top = fmax(top, rows[i]);
	free(rows);
	return top;
}

/* The want solved modes of m made the answer: near-zero ones settled as
 * rigid, omega and signs, degenerate groups found and given their
 * canonical basis, the count asked for (its last group whole), checked. */
static enum vr_status settle(struct vr_modal *m, const double *M, const double *K, size_t count, size_t want,
			     double top, struct vr_diag *d)
{
	enum vr_status s;
	size_t n = m->n;
	if ((s = settle_small(m, M, K, want, top, d)))
		return s;
	for (size_t k = 0; k < want; k++) {
		if (k >= m->rigid && m->lambda[k] < 0) {
			s = vr_fail(d, VR_E_DATA, NULL, 0, 0,
				    "stiffness matrix is not positive semidefinite: eigenvalue "
				    "omega^2 = %g (expected K >= 0)",
				    m->lambda[k]);
			return s;
		}
		m->omega[k] = sqrt(m->lambda[k]);
		fix_sign(m->phi + k * n, n);
	}
	for (size_t k = 0; k < want; k++) {
		bool same = k > 0 && fabs(m->omega[k] - m->omega[k - 1]) <= VR_DEGENERATE_TOL * m->omega[k];
		m->group[k] = same ? m->group[k - 1] : k;
	}
	m->count = count;
	while (m->count < want && m->group[m->count] != m->count)
		m->count++; /* the group the cut falls into, whole */
	m->basis = m->count;
	if (m->count == want && want < n && m->group[want - 1] != want - 1)
		vr_warn(d, NULL, 0, 0, "a degenerate group of modes extends past mode %zu: its basis is arbitrary",
			want);
	if (m->rigid > m->count)
		m->rigid = m->count;
	for (size_t k = 0; k < m->count; k++)
		if (m->group[k] == k && vr_modal_group_size(m, k) > 1 &&
		    (s = canonical(m, M, k, vr_modal_group_size(m, k), d)))
			return s;
	if ((s = checks(m, M, K, d)))
		return s;
	return VR_OK;
}

enum vr_status vr_modal_solve_lowest(size_t n, double *M, double *K, size_t count, struct vr_modal **out,
				     struct vr_diag *d)
{
	enum vr_status s = VR_OK;
	struct inplace w = {0};
	lapack_int *support = NULL;
	struct vr_modal *m = calloc(1, sizeof *m);
	*out = NULL;
	if (count == 0 || count > n)
		count = n;
	/* a few modes beyond the last asked for, so that a degenerate group the
	 * cut would split is completed rather than given an arbitrary basis */
	size_t want = count + VR_MODES_EXTRA < n ? count + VR_MODES_EXTRA : n;
	if (!m || !(m->lambda = calloc(n, sizeof *m->lambda)) || !(m->omega = calloc(want, sizeof *m->omega)) ||
	    !(m->phi = calloc(n * want, sizeof *m->phi)) || !(m->group = calloc(want, sizeof *m->group)) ||
	    !(support = malloc(2 * want * sizeof *support))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	m->n = n;
	int minor = 0;
	if ((s = reduce(n, M, K, &w, &minor, d)))
		goto fail;
	if (minor) {
		s = vr_fail(d, VR_E_DATA, NULL, 0, 0,
			    "mass matrix is not positive definite: leading minor of order %d "
			    "(expected a positive-definite M)",
			    minor);
		goto fail;
	}
	/* |A|_inf bounds the largest eigenvalue whether or not it is computed */
	double top = lower_inf_norm(n, w.A);
	if (top < 0) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto fail;
	}
	/* MRRR (dsyevr) after the reduction: O(n^2) per mode once tridiagonal,
	 * so the lowest modes cost little more than the reduction, and the
	 * eigenvectors go to their own array with O(n) workspace */
	lapack_int found = 0, info;
	if (want == n && n <= VR_DC_MAX) {
		/* every mode of a mid-sized model: divide and conquer (dsyevd), as
		 * dsygvd does, is faster there than MRRR; it works in phi's storage */
		memcpy(m->phi, w.A, n * n * sizeof *m->phi);
		info = LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'L', (lapack_int)n, m->phi, (lapack_int)n, m->lambda);
		found = info ? 0 : (lapack_int)n;
	} else {
		info = LAPACKE_dsyevr(LAPACK_COL_MAJOR, 'V', want == n ? 'A' : 'I', 'L', (lapack_int)n, w.A,
				      (lapack_int)n, 0, 0, 1, (lapack_int)want, 0, &found, m->lambda, m->phi,
				      (lapack_int)n, support);
	}
	if (info != 0 || (size_t)found != want) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "the eigensolver did not converge (info %d, %d of %zu modes)",
			    (int)info, (int)found, want);
		goto fail;
	}
	if (!w.diagonal) /* phi = L^-T y */
		cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasTrans, CblasNonUnit, (int)n, (int)want, 1, w.B,
			    (int)n, m->phi, (int)n);
	else
		for (size_t k = 0; k < want; k++)
			for (size_t i = 0; i < n; i++)
				m->phi[k * n + i] *= w.scale[i];
	inplace_free(&w, n, M, K); /* M and K are themselves again */
	if ((s = settle(m, M, K, count, want, top, d)))
		goto fail;
	free(support);
	*out = m;
	return VR_OK;
fail:
	inplace_free(&w, n, M, K);
	free(support);
	vr_modal_free(m);
	return s;
}

/* Each static response of U (n x nloads) less what the solved modes
 * already carry, M-orthonormalised (twice, against the modes and the
 * earlier ones), into phi after the modes; how many were kept.  MU (n)
 * and y (count + nloads) are scratch. */
static size_t residual_vectors(struct vr_modal *m, const double *M, double *U, size_t nloads, double *MU, double *y)
{
	size_t n = m->n, nm = m->count;
	size_t r = 0;
	for (size_t l = 0; l < nloads; l++) {
		double *u = U + l * n;
		cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, (int)n, 1, M, (int)n, u, 1, 0, MU, 1);
		double before = sqrt(fabs(cblas_ddot((int)n, u, 1, MU, 1)));
		if (!(before > 0))
			continue;
		for (int pass = 0; pass < 2; pass++) {
			int nb = (int)(nm + r);
			cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, (int)n, 1, M, (int)n, u, 1, 0, MU, 1);
			cblas_dgemv(CblasColMajor, CblasTrans, (int)n, nb, 1, m->phi, (int)n, MU, 1, 0, y, 1);
			cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, nb, -1, m->phi, (int)n, y, 1, 1, u, 1);
		}
		cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, (int)n, 1, M, (int)n, u, 1, 0, MU, 1);
		double norm = sqrt(fabs(cblas_ddot((int)n, u, 1, MU, 1)));
		if (norm <= 1e-8 * before)
			continue; /* the solved modes carry this load already */
		for (size_t i = 0; i < n; i++)
			m->phi[(nm + r) * n + i] = u[i] / norm;
		r++;
	}
	return r;
}

enum vr_status vr_modal_augment(struct vr_modal *m, double *M, double *K, const double *const *loads, size_t nloads,
				struct vr_diag *d)
{
	size_t n = m->n, nm = m->count;
	m->basis = nm;
	if (nm == n || m->rigid > 0 || nloads == 0)
		return VR_OK; /* all modes: nothing left out; rigid modes: K has no inverse */
	if (nloads > n - nm)
		nloads = n - nm;
	enum vr_status s = VR_OK;
	bool copied = false;
	double *L = NULL, *U = malloc(n * nloads * sizeof *U), *kdiag = malloc(n * sizeof *kdiag),
	       *y = malloc((nm + nloads) * sizeof *y), *MU = malloc(n * sizeof *MU),
	       *KR = malloc(n * nloads * sizeof *KR), *Kr = malloc(nloads * nloads * sizeof *Kr),
	       *ev = malloc(nloads * sizeof *ev);
	/* lambda already has n slots; omega and phi grow by the residual vectors */
	double *omega = realloc(m->omega, (nm + nloads) * sizeof *omega);
	if (omega)
		m->omega = omega;
	double *phi = realloc(m->phi, n * (nm + nloads) * sizeof *phi);
	if (phi)
		m->phi = phi;
	if (!U || !kdiag || !y || !MU || !KR || !Kr || !ev || !omega || !phi ||
	    !(L = workspace(K, n, exactly_symmetric(n, K), &copied))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	/* the static responses K^-1 f, by a Cholesky factor in K's own lower
	 * triangle (given back afterwards, as in the solve) */
	for (size_t i = 0; i < n; i++)
		kdiag[i] = K[i * n + i];
	for (size_t l = 0; l < nloads; l++)
		memcpy(U + l * n, loads[l], n * sizeof *U);
	lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', (lapack_int)n, L, (lapack_int)n);
	if (!info)
		info = LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', (lapack_int)n, (lapack_int)nloads, L, (lapack_int)n, U,
				      (lapack_int)n);
	if (!copied)
		restore_lower(n, K, kdiag);
	if (info) /* K singular to working precision: no correction, the residual will show it */
		goto done;
	size_t r = residual_vectors(m, M, U, nloads, MU, y);
	if (!r)
		goto done;
	/* Rayleigh-Ritz among the residual vectors, so the modal sums stay
	 * diagonal: they are M-orthonormal, and K-orthogonal to the modes
	 * (K phi = lambda M phi), so only their own block needs turning */
	double *R = m->phi + nm * n;
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)r, (int)n, 1, K, (int)n, R, (int)n, 0, KR,
		    (int)n);
	cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)r, (int)r, (int)n, 1, R, (int)n, KR, (int)n, 0, Kr,
		    (int)r);
	if (LAPACKE_dsyev(LAPACK_COL_MAJOR, 'V', 'L', (lapack_int)r, Kr, (lapack_int)r, ev))
		goto done;
	memcpy(KR, R, n * r * sizeof *KR); /* R <- R Y, through KR as scratch */
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, (int)n, (int)r, (int)r, 1, KR, (int)n, Kr, (int)r, 0, R,
		    (int)n);
	for (size_t k = 0; k < r; k++) {
		m->lambda[nm + k] = ev[k] > 0 ? ev[k] : 0;
		m->omega[nm + k] = sqrt(m->lambda[nm + k]);
	}
	m->basis = nm + r;
done:
	if (copied)
		free(L);
	free(U);
	free(kdiag);
	free(y);
	free(MU);
	free(KR);
	free(Kr);
	free(ev);
	return s;
}

enum vr_status vr_modal_damping(const struct vr_modal *m, const double *M, const double *zeta, double *C,
				struct vr_diag *d)
{
	size_t n = m->n, nm = m->basis;
	int ni = (int)n, mi = (int)nm;
	double *MP = malloc(n * nm * sizeof *MP), *W = malloc(n * nm * sizeof *W);
	if (!MP || !W) {
		free(MP);
		free(W);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ni, mi, ni, 1, M, ni, m->phi, ni, 0, MP, ni);
	for (size_t k = 0; k < nm; k++)
		for (size_t i = 0; i < n; i++)
			W[k * n + i] = MP[k * n + i] * 2 * zeta[k] * m->omega[k];
	cblas_dgemm(CblasColMajor, CblasNoTrans, CblasTrans, ni, ni, mi, 1, W, ni, MP, ni, 0, C, ni);
	free(MP);
	free(W);
	return VR_OK;
}

enum vr_status vr_modal_damping_total(const struct vr_modal *m, const double *M, const double *zeta, const double *Cp,
				      double *C, struct vr_diag *d)
{
	enum vr_status s = vr_modal_damping(m, M, zeta, C, d);
	for (size_t i = 0; !s && Cp && i < m->n * m->n; i++)
		C[i] += Cp[i];
	return s;
}

void vr_modal_rayleigh(const double *omega, size_t count, size_t rigid, double alpha, double beta, double *zeta)
{
	for (size_t k = 0; k < count; k++)
		zeta[k] = k < rigid ? 0 : alpha / (2 * omega[k]) + beta * omega[k] / 2;
}

void vr_modal_rayleigh_fit(double wi, double wj, double zi, double zj, double *alpha, double *beta)
{
	double den = wj * wj - wi * wi;
	*alpha = 2 * wi * wj * (zi * wj - zj * wi) / den;
	*beta = 2 * (zj * wj - zi * wi) / den;
}
