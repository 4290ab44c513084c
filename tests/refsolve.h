/* A complex linear solve of the tests' own, independent of LAPACK: the
 * reference the program's solves are checked against. */
#ifndef VR_TEST_REFSOLVE_H
#define VR_TEST_REFSOLVE_H

#include <complex.h>
#include <stddef.h>

/* A x = b for n x n row-major A by Gaussian elimination with partial
 * pivoting, in place: b becomes x, A its factors. */
static inline void ref_gauss(size_t n, double complex *A, double complex *b)
{
	for (size_t k = 0; k < n; k++) {
		size_t p = k;
		for (size_t i = k + 1; i < n; i++)
			if (cabs(A[i * n + k]) > cabs(A[p * n + k]))
				p = i;
		for (size_t j = 0; j < n && p != k; j++) {
			double complex t = A[k * n + j];
			A[k * n + j] = A[p * n + j];
			A[p * n + j] = t;
		}
		double complex t = b[k];
		b[k] = b[p];
		b[p] = t;
		for (size_t i = k + 1; i < n; i++) {
			double complex f = A[i * n + k] / A[k * n + k];
			for (size_t j = k; j < n; j++)
				A[i * n + j] -= f * A[k * n + j];
			b[i] -= f * b[k];
		}
	}
	for (size_t k = n; k-- > 0;) {
		for (size_t j = k + 1; j < n; j++)
			b[k] -= A[k * n + j] * b[j];
		b[k] /= A[k * n + k];
	}
}

#endif
