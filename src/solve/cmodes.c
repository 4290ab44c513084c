/* cmodes — damped modes from the state-space eigenproblem; see cmodes.h.
 * A = [0 I; -M^-1 K  -M^-1 C], its eigenvalues by LAPACK dgeev. */
#include "cmodes.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void vr_cmodes_free(struct vr_cmodes *cm)
{
	if (!cm)
		return;
	free(cm->m);
	free(cm->overdamped);
	free(cm->block);
	free(cm);
}

enum vr_status vr_cmodes_state(size_t n, const double *M, const double *K, const double *C, double *A,
			       struct vr_diag *d)
{
	size_t N = 2 * n;
	double *L = malloc(n * n * sizeof *L), *B = malloc(2 * n * n * sizeof *B);
	if (!L || !B) {
		free(L);
		free(B);
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	}
	memcpy(L, M, n * n * sizeof *L);
	memcpy(B, K, n * n * sizeof *B);
	memcpy(B + n * n, C, n * n * sizeof *B);
	lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'L', (lapack_int)n, (lapack_int)(2 * n), L, (lapack_int)n, B,
					(lapack_int)n);
	if (info == 0) {
		memset(A, 0, N * N * sizeof *A);
		for (size_t j = 0; j < n; j++) {
			A[(n + j) * N + j] = 1; /* d(x)/dt = v */
			for (size_t i = 0; i < n; i++) {
				A[j * N + n + i] = -B[j * n + i];		/* -M^-1 K */
				A[(n + j) * N + n + i] = -B[n * n + j * n + i]; /* -M^-1 C */
			}
		}
	}
	free(L);
	free(B);
	return info ? vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "mass matrix not positive definite in the damped modes")
		    : VR_OK;
}

static int by_omega(const void *a, const void *b)
{
	const struct vr_cmode *x = a, *y = b;
	return x->omega_n < y->omega_n ? -1 : x->omega_n > y->omega_n;
}

static int ascending(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* Mode from the eigenvector columns (re, im): its displacement half, scaled
 * so that the largest component is 1 + 0i. */
static void shape(size_t n, const double *vr, const double *vi, double *sr, double *si)
{
	size_t big = 0;
	for (size_t i = 1; i < n; i++)
		if (hypot(vr[i], vi[i]) > hypot(vr[big], vi[big]))
			big = i;
	double ar = vr[big], ai = vi[big], s = ar * ar + ai * ai;
	for (size_t i = 0; i < n; i++) { /* (vr + i vi) / (ar + i ai) */
		sr[i] = s > 0 ? (vr[i] * ar + vi[i] * ai) / s : 0;
		si[i] = s > 0 ? (vi[i] * ar - vr[i] * ai) / s : 0;
	}
}

enum vr_status vr_cmodes_solve(size_t n, const double *M, const double *K, const double *C, struct vr_cmodes **out,
			       struct vr_diag *d)
{
	size_t N = 2 * n;
	struct vr_cmodes *cm = calloc(1, sizeof *cm);
	double *A = malloc(N * N * sizeof *A), *wr = malloc(N * sizeof *wr), *wi = malloc(N * sizeof *wi),
	       *V = malloc(N * N * sizeof *V);
	enum vr_status s = VR_OK;
	*out = NULL;
	if (!cm || !A || !wr || !wi || !V || !(cm->m = calloc(n, sizeof *cm->m)) ||
	    !(cm->overdamped = calloc(N, sizeof *cm->overdamped)) ||
	    !(cm->block = calloc(2 * n * n, sizeof *cm->block))) {
		s = vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
		goto done;
	}
	if ((s = vr_cmodes_state(n, M, K, C, A, d)))
		goto done;
	if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', (lapack_int)N, A, (lapack_int)N, wr, wi, NULL, 1, V,
			  (lapack_int)N)) {
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0, "the damped eigenproblem did not converge");
		goto done;
	}
	double scale = 0;
	for (size_t k = 0; k < N; k++)
		scale = fmax(scale, hypot(wr[k], wi[k]));
	cm->n = n;
	for (size_t k = 0; k < N; k++) {
		double mag = hypot(wr[k], wi[k]);
		if (mag <= 1e-9 * scale) {
			cm->rigid++;
		} else if (wi[k] > 0 && cm->count < n) { /* one of a conjugate pair: columns k (re), k + 1 (im) */
			struct vr_cmode *m = &cm->m[cm->count];
			m->omega_n = mag;
			m->omega_d = wi[k];
			m->zeta = -wr[k] / mag;
			m->shape_re = cm->block + 2 * n * cm->count;
			m->shape_im = m->shape_re + n;
			shape(n, V + k * N, V + (k + 1) * N, m->shape_re, m->shape_im);
			cm->count++;
		} else if (wi[k] == 0) {
			cm->overdamped[cm->noverdamped++] = wr[k];
		}
	}
	/* each mode's shape pointers move with it: the block needs no reordering */
	qsort(cm->m, cm->count, sizeof *cm->m, by_omega);
	qsort(cm->overdamped, cm->noverdamped, sizeof *cm->overdamped, ascending);
	*out = cm;
	cm = NULL;
done:
	vr_cmodes_free(cm);
	free(A);
	free(wr);
	free(wi);
	free(V);
	return s;
}
