/* Benchmark (not a test): vibreport's modal solve against a bare
 * LAPACKE_dsygvd on the same matrices with the same BLAS, for the models of
 * the given case files (tests/bench/gen-case.sh writes large ones).  Medians
 * of RUNS runs; also the lowest LOWEST modes only (default 20).
 * usage: bench-solve CASE.yaml... (pick the BLAS with LD_LIBRARY_PATH, see run.sh) */
#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "case.h"
#include "caseload.h"
#include "modal.h"
#include "model.h"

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

static double median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof *v, cmp);
	return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

int main(int argc, char **argv)
{
	int runs = getenv("RUNS") ? atoi(getenv("RUNS")) : 3;
	size_t lowest = getenv("LOWEST") ? (size_t)atol(getenv("LOWEST")) : 20;
	if (runs < 1 || runs > 16)
		runs = 3;
	char blas[200];
	vr_modal_blas(blas, sizeof blas);
	printf("%s\n%-28s %6s %12s %12s %8s %14s\n", blas, "case", "n", "dsygvd (s)", "solve (s)", "ratio",
	       "lowest (s)");
	for (int a = 1; a < argc; a++) {
		struct vr_diag d = {0};
		struct vr_case *c = NULL;
		struct vr_model *mo = NULL;
		if (vr_caseload_file(argv[a], &c, &d) || vr_model_assemble(c, &mo, &d)) {
			fprintf(stderr, "%s: %s\n", argv[a], d.msg);
			return 1;
		}
		size_t n = c->n;
		double *A = malloc(n * n * sizeof *A), *B = malloc(n * n * sizeof *B), *w = malloc(n * sizeof *w);
		double tb[16], ts[16], tl[16];
		if (!A || !B || !w)
			return 1;
		vr_modal_threads(n);
		for (int r = 0; r < runs; r++) {
			double t0 = now();
			memcpy(A, mo->K, n * n * sizeof *A);
			memcpy(B, mo->M, n * n * sizeof *B);
			LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'L', (lapack_int)n, A, (lapack_int)n, B, (lapack_int)n,
				       w);
			tb[r] = now() - t0;
			struct vr_modal *m = NULL;
			t0 = now();
			vr_modal_solve(n, mo->M, mo->K, &m, &d);
			ts[r] = now() - t0;
			vr_modal_free(m);
			t0 = now();
			vr_modal_solve_lowest(n, mo->M, mo->K, lowest, &m, &d);
			tl[r] = now() - t0;
			vr_modal_free(m);
		}
		const char *base = strrchr(argv[a], '/');
		double b = median(tb, runs), s = median(ts, runs), l = median(tl, runs);
		printf("%-28s %6zu %12.3f %12.3f %8.2f %9.3f (%zu)\n", base ? base + 1 : argv[a], n, b, s, s / b, l,
		       lowest);
		fflush(stdout);
		free(A);
		free(B);
		free(w);
		vr_model_free(mo);
		vr_case_free(c);
	}
	return 0;
}
