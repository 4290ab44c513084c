/* Benchmark (not a test): vr_modal_solve against a bare LAPACKE_dsygvd on the
 * same matrices and BLAS, for FE-like models: a chain of n masses with random
 * masses and springs plus random cross-links.  Medians of RUNS runs.
 * Also the lowest LOWEST modes only (default 20), vr_modal_solve_lowest.
 * usage: bench-solve N... (pick the BLAS with LD_LIBRARY_PATH, see run.sh) */
#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "modal.h"

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
	int runs = getenv("RUNS") ? atoi(getenv("RUNS")) : 3;
	size_t lowest = getenv("LOWEST") ? (size_t)atol(getenv("LOWEST")) : 20;
	printf("%s\n%6s %12s %12s %8s %14s\n", vr_modal_blas(), "n", "dsygvd (s)", "solve (s)", "ratio", "lowest (s)");
	for (int a = 1; a < argc; a++) {
		size_t n = (size_t)atol(argv[a]);
		double *M = calloc(n * n, sizeof *M), *K = calloc(n * n, sizeof *K), *A = malloc(n * n * sizeof *A),
		       *B = malloc(n * n * sizeof *B), *w = malloc(n * sizeof *w), tb[16], ts[16], tl[16];
		if (!M || !K || !A || !B || !w)
			return 1;
		srand(7);
		for (size_t i = 0; i < n; i++) {
			M[i * n + i] = 1 + (double)rand() / RAND_MAX;
			size_t links[3] = {i + 1, i + 1 + (size_t)rand() % 7, i + 20 + (size_t)rand() % 50};
			for (int l = 0; l < 3; l++) {
				size_t j = links[l];
				double k = 1e4 * (1 + (double)rand() / RAND_MAX);
				if (j >= n)
					j = i; /* to ground */
				K[i * n + i] += k;
				if (j != i) {
					K[j * n + j] += k;
					K[i * n + j] -= k;
					K[j * n + i] -= k;
				}
			}
		}
		for (int r = 0; r < runs && r < 16; r++) {
			double t0 = now();
			memcpy(A, K, n * n * sizeof *A);
			memcpy(B, M, n * n * sizeof *B);
			LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', (lapack_int)n, A, (lapack_int)n, B, (lapack_int)n, w);
			tb[r] = now() - t0;
			struct vr_diag d = {0};
			struct vr_modal *m = NULL;
			t0 = now();
			vr_modal_solve(n, M, K, &m, &d);
			ts[r] = now() - t0;
			vr_modal_free(m);
			t0 = now();
			vr_modal_solve_lowest(n, M, K, lowest, &m, &d);
			tl[r] = now() - t0;
			vr_modal_free(m);
		}
		qsort(tb, (size_t)runs, sizeof *tb, cmp);
		qsort(ts, (size_t)runs, sizeof *ts, cmp);
		qsort(tl, (size_t)runs, sizeof *tl, cmp);
		printf("%6zu %12.3f %12.3f %8.2f %9.3f (%zu)\n", n, tb[runs / 2], ts[runs / 2], ts[runs / 2] / tb[runs / 2],
		       tl[runs / 2], lowest);
		fflush(stdout);
		free(M);
		free(K);
		free(A);
		free(B);
		free(w);
	}
	return 0;
}
