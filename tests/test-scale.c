/* The large-model paths, each against an independent one: the lowest modes
 * against the full solve, the modal steady state against a complex LU solve
 * written here, the held DOFs and the streamed rows against each other, and
 * the low-rank what-ifs against the changed system solved from scratch. */
#include "cplx.h"
#include <lapacke.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "caseload.h"
#include "check.h"
#include "measures.h"
#include "modal.h"
#include "model.h"
#include "results.h"

static double *vec(size_t n)
{
	double *p = calloc(n ? n : 1, sizeof *p);
	if (!p)
		abort();
	return p;
}

/* An FE-like model: a chain with random masses and springs plus random
 * cross-links, grounded at the first DOF (deterministic). */
static void fe_model(size_t n, double *M, double *K, unsigned seed)
{
	srand(seed);
	memset(M, 0, n * n * sizeof *M);
	memset(K, 0, n * n * sizeof *K);
	for (size_t i = 0; i < n; i++) {
		M[i * n + i] = 1 + (double)rand() / RAND_MAX;
		size_t links[2] = {i + 1, i + 2 + (size_t)rand() % 9};
		for (int l = 0; l < 2; l++) {
			size_t j = links[l];
			double k = 1e4 * (1 + (double)rand() / RAND_MAX);
			if (j >= n)
				continue;
			vr_model_stamp(K, n, i, j, k);
		}
	}
	vr_model_stamp(K, n, 0, VR_GROUND, 2e4);
}

static void test_lowest_modes(void)
{
	size_t n = 150, want = 12;
	double *M = vec(n * n), *K = vec(n * n);
	fe_model(n, M, K, 3);
	M[1] = M[n] = 0.05; /* a non-diagonal M takes the Cholesky reduction */
	double *M0 = vec(n * n), *K0 = vec(n * n);
	memcpy(M0, M, n * n * sizeof *M);
	memcpy(K0, K, n * n * sizeof *K);
	struct vr_diag d = {0};
	struct vr_modal *all = NULL, *low = NULL;
	CHECK(vr_modal_solve(n, M, K, &all, &d) == VR_OK && vr_modal_solve_lowest(n, M, K, want, &low, &d) == VR_OK,
	      "%s", d.msg);
	CHECK(!memcmp(M, M0, n * n * sizeof *M) && !memcmp(K, K0, n * n * sizeof *K),
	      "the in-place solve gives M and K back bit for bit");
	/* a K symmetric only to round-off is copied, not touched */
	K[2 * n + 5] *= 1 + 1e-15;
	memcpy(K0, K, n * n * sizeof *K);
	struct vr_modal *again = NULL;
	CHECK(vr_modal_solve_lowest(n, M, K, want, &again, &d) == VR_OK && !memcmp(K, K0, n * n * sizeof *K),
	      "a not exactly symmetric K is left alone: %s", d.msg);
	vr_modal_free(again);
	free(M0);
	free(K0);
	if (all && low) {
		CHECK(low->count == want && all->count == n, "counts %zu, %zu", low->count, all->count);
		double wd = 0, sd = 0;
		for (size_t k = 0; k < want; k++) {
			wd = fmax(wd, fabs(low->omega[k] - all->omega[k]) / all->omega[k]);
			for (size_t i = 0; i < n; i++)
				sd = fmax(sd, fabs(low->phi[k * n + i] - all->phi[k * n + i]));
		}
		CHECK(wd < 1e-11, "lowest modes: frequencies as the full solve (%g)", wd);
		CHECK(sd < 1e-8, "lowest modes: shapes as the full solve, sign convention included (%g)", sd);
		CHECK(low->orthonormality < 1e-12 && low->residual < 1e-12, "lowest modes checked (%g, %g)",
		      low->orthonormality, low->residual);
	}
	vr_modal_free(all);
	vr_modal_free(low);
	/* a cut inside a degenerate group completes the group: three equal
	 * oscillators, modes 1-3 at one frequency, ask for 2 */
	double M3[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
	       K3[16] = {100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 100, 0, 0, 0, 0, 400};
	CHECK(vr_modal_solve_lowest(4, M3, K3, 2, &low, &d) == VR_OK, "%s", d.msg);
	if (low)
		CHECK(low->count == 3 && vr_modal_group_size(low, 0) == 3, "the split group is completed: %zu modes",
		      low->count);
	vr_modal_free(low);
	free(M);
	free(K);
}

/* (K - w^2 M + i w Cm) X = F by LU, Cm the modal damping of all modes. */
static void direct(size_t n, const double *M, const double *K, const double *Cm, const double *f, double w,
		   double complex *X)
{
	double complex *A = malloc(n * n * sizeof *A);
	lapack_int *ip = malloc(n * sizeof *ip);
	if (!A || !ip)
		abort();
	for (size_t i = 0; i < n * n; i++)
		A[i] = CMPLX(K[i] - w * w * M[i], w * Cm[i]);
	for (size_t i = 0; i < n; i++)
		X[i] = f[i];
	LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)n, 1, (lapack_complex_double *)A, (lapack_int)n, ip,
		      (lapack_complex_double *)X, (lapack_int)n);
	free(A);
	free(ip);
}

struct rows_seen {
	size_t n, rows;
	double last_x, *last;
};

static enum vr_status count_row(void *ctx, double x, const double *v, const double *w, struct vr_diag *d)
{
	struct rows_seen *r = ctx;
	r->rows++;
	r->last_x = x;
	memcpy(r->last, v, r->n * sizeof *v);
	return VR_OK;
}

static void test_modal_path(void)
{
	size_t n = VR_DIRECT_MAX + 50;
	double *M = vec(n * n), *K = vec(n * n), *Cm = vec(n * n), *zeta = vec(n), *fr = vec(n), *fi = vec(n);
	fe_model(n, M, K, 5);
	for (size_t k = 0; k < n; k++)
		zeta[k] = 0.02 + 0.0001 * (double)k;
	fr[0] = 10;
	fr[n / 2] = 4;
	fi[n / 3] = 3;
	struct vr_diag d = {0};
	struct vr_modal *m = NULL;
	struct vr_harmonic *h = NULL;
	double w = 40;
	CHECK(vr_modal_solve(n, M, K, &m, &d) == VR_OK &&
		      vr_response_harmonic(n, M, K, NULL, m, zeta, fr, fi, w, &h, &d) == VR_OK,
	      "%s", d.msg);
	if (!h)
		return;
	CHECK(!h->direct, "above %d DOF without dashpots the modal sum is the answer", VR_DIRECT_MAX);
	{ /* the diagonal-M path gives K back too */
		double *K0 = vec(n * n);
		memcpy(K0, K, n * n * sizeof *K);
		struct vr_modal *again = NULL;
		CHECK(vr_modal_solve_lowest(n, M, K, 5, &again, &d) == VR_OK && !memcmp(K, K0, n * n * sizeof *K),
		      "diagonal M: K back bit for bit");
		vr_modal_free(again);
		free(K0);
	}
	vr_modal_damping(m, M, zeta, Cm, &d);
	double complex *X = malloc(n * sizeof *X), *F = malloc(n * sizeof *F);
	double *f2 = vec(2 * n);
	if (!X || !F)
		abort();
	/* the direct solve with a complex right-hand side, as two real ones */
	double complex *Xi = malloc(n * sizeof *Xi);
	if (!Xi)
		abort();
	direct(n, M, K, Cm, fr, w, X);
	direct(n, M, K, Cm, fi, w, Xi);
	double err = 0, big = 0;
	for (size_t j = 0; j < n; j++) {
		double complex x = X[j] + CMPLX(0, 1) * Xi[j];
		err = fmax(err, cabs(x - CMPLX(h->re[j], h->im[j])));
		big = fmax(big, cabs(x));
	}
	CHECK(err / big < 1e-9, "modal steady state = complex LU (%g)", err / big);
	CHECK(h->residual < 1e-10, "its residual is round-off (%g)", h->residual);

	/* a sweep beyond the hold budget keeps the largest responders and
	 * streams every row */
	size_t npts = VR_HOLD_VALUES / n + 10;
	double *grid = vec(npts);
	for (size_t p = 0; p < npts; p++)
		grid[p] = 5 + 60.0 * (double)p / (double)(npts - 1);
	struct vr_forcing fc = {.f_re = fr, .f_im = fi};
	struct rows_seen seen = {n, 0, 0, vec(n)};
	struct vr_rows rows = {count_row, &seen};
	struct vr_sweep *sw = NULL;
	CHECK(vr_sweep_run(n, M, K, NULL, NULL, m, zeta, &fc, grid, npts, h, NULL, 0, &rows, NULL, &sw, &d) == VR_OK,
	      "%s", d.msg);
	if (sw) {
		CHECK(sw->nkeep == VR_KEEP, "held: %zu DOFs of %zu", sw->nkeep, n);
		CHECK(seen.rows == npts && seen.last_x == grid[npts - 1], "every row streamed (%zu of %zu)", seen.rows,
		      npts);
		size_t top[VR_KEEP];
		vr_response_largest(h, VR_KEEP, top);
		bool all_held = true, same = true;
		for (size_t i = 0; i < VR_KEEP; i++) {
			size_t at = 0;
			bool held = vr_sweep_held(sw->keep, sw->nkeep, top[i], &at);
			all_held &= held && sw->keep[at] == top[i];
			same &= held && sw->amp[(npts - 1) * sw->nkeep + at] == seen.last[top[i]];
		}
		CHECK(all_held, "the held DOFs are the largest responders");
		CHECK(same, "held values = streamed values");
		size_t small = 0, at = 0;
		while (small < n && vr_sweep_held(sw->keep, sw->nkeep, small, &at))
			small++;
		CHECK(small < n && !vr_sweep_held(sw->keep, sw->nkeep, small, &at), "a DOF that is not held says so");
		CHECK(sw->residual < 1e-10, "sweep residual (%g)", sw->residual);
	}
	vr_sweep_free(sw);
	free(grid);
	free(seen.last);

	/* a transient in blocks: the held values against the sink's last row,
	 * and the run's end against the steady state (long after start-up) */
	struct rows_seen ts = {n, 0, 0, vec(n)};
	struct vr_rows trows = {count_row, &ts};
	struct vr_transient *tr = NULL;
	size_t samples = 1000; /* four blocks, the last one short */
	CHECK(vr_transient_run(n, M, K, NULL, NULL, m, zeta, &(struct vr_drive){.h = h, .f_re = fr, .f_im = fi}, NULL,
			       40, samples, true, &trows, &tr, &d) == VR_OK,
	      "%s", d.msg);
	if (tr) {
		CHECK(ts.rows == samples && ts.last_x == 40, "transient: every sample streamed (%zu)", ts.rows);
		bool same = true;
		for (size_t i = 0; i < tr->nkeep; i++)
			same &= tr->x[(samples - 1) * tr->nkeep + i] == ts.last[tr->keep[i]];
		CHECK(same, "transient: held values = streamed values");
	}
	/* the blocked modal closed form against Newmark on the full system */
	struct vr_transient *nm = NULL, *ex = NULL;
	CHECK(vr_transient_run(n, M, K, NULL, NULL, m, zeta, &(struct vr_drive){.h = h, .f_re = fr, .f_im = fi}, NULL,
			       0.3, 601, true, NULL, &ex, &d) == VR_OK &&
		      vr_transient_run(n, M, K, NULL, NULL, m, zeta, &(struct vr_drive){.h = h, .f_re = fr, .f_im = fi},
				       NULL, 0.3, 601, false, NULL, &nm, &d) == VR_OK,
	      "%s", d.msg);
	if (ex && nm) {
		double dev = 0, peak = 0;
		for (size_t i = 0; i < ex->samples * ex->nkeep; i++) {
			dev = fmax(dev, fabs(ex->x[i] - nm->x[i]));
			peak = fmax(peak, fabs(ex->x[i]));
		}
		CHECK(dev < 1e-2 * peak, "transient: exact modal = Newmark (%g of %g)", dev, peak);
	}
	vr_transient_free(ex);
	vr_transient_free(nm);
	vr_transient_free(tr);
	free(ts.last);

	/* the lowest modes only: the modal sum misses the rest, and the residual says so */
	struct vr_modal *low = NULL;
	struct vr_harmonic *hl = NULL;
	CHECK(vr_modal_solve_lowest(n, M, K, 40, &low, &d) == VR_OK &&
		      vr_response_harmonic(n, M, K, NULL, low, zeta, fr, fi, w, &hl, &d) == VR_OK,
	      "%s", d.msg);
	if (hl) {
		double e2 = 0;
		for (size_t j = 0; j < n; j++)
			e2 = fmax(e2, cabs(X[j] + CMPLX(0, 1) * Xi[j] - CMPLX(hl->re[j], hl->im[j])));
		CHECK(hl->residual > 1e-6 && e2 > 1e-6 * big, "truncation is reported (residual %g, error %g)",
		      hl->residual, e2 / big);
	}
	/* the residual vectors: the static deflection exactly, and a better
	 * answer below the first omitted mode */
	const double *loads[2] = {fr, fi};
	struct vr_harmonic *ha = NULL, *hs = NULL, *hs0 = NULL;
	double wlow = 0.05 * low->omega[0];
	CHECK(vr_modal_augment(low, M, K, loads, 2, &d) == VR_OK && low->basis == low->count + 2,
	      "two residual vectors added (%zu)", low->basis - low->count);
	CHECK(vr_response_harmonic(n, M, K, NULL, low, zeta, fr, fi, w, &ha, &d) == VR_OK &&
		      vr_response_harmonic(n, M, K, NULL, low, zeta, fr, fi, wlow, &hs, &d) == VR_OK &&
		      vr_response_harmonic(n, M, K, NULL, m, zeta, fr, fi, wlow, &hs0, &d) == VR_OK,
	      "%s", d.msg);
	if (ha && hs && hs0 && hl) {
		double ea = 0, es = 0, bs = 0;
		for (size_t j = 0; j < n; j++) {
			ea = fmax(ea, cabs(X[j] + CMPLX(0, 1) * Xi[j] - CMPLX(ha->re[j], ha->im[j])));
			es = fmax(es, cabs(CMPLX(hs0->re[j], hs0->im[j]) - CMPLX(hs->re[j], hs->im[j])));
			bs = fmax(bs, cabs(CMPLX(hs0->re[j], hs0->im[j])));
		}
		CHECK(ha->residual < 0.5 * hl->residual, "residual vectors: residual %g, without %g", ha->residual,
		      hl->residual);
		CHECK(es < 1e-3 * bs, "near-static response of 40 modes + residual vectors = all %zu modes (%g)", n,
		      es / bs);
	}
	vr_harmonic_free(ha);
	vr_harmonic_free(hs);
	vr_harmonic_free(hs0);
	vr_harmonic_free(hl);
	vr_modal_free(low);
	free(Xi);
	free(X);
	free(F);
	free(f2);
	vr_harmonic_free(h);
	vr_modal_free(m);
	free(M);
	free(K);
	free(Cm);
	free(zeta);
	free(fr);
	free(fi);
}

/* The what-ifs of a model above VR_DIRECT_MAX DOF are low-rank updates; each
 * against the changed system solved here from scratch with the nominal
 * damping matrix, as documented. */
static void test_large_measures(bool dashpot)
{
	size_t n = VR_DIRECT_MAX + 20, len = 160 * n + 1024, o = 0; /* a mass and a spring line each */
	char *y = malloc(len);
	if (!y)
		abort();
	o += (size_t)snprintf(y + o, len - o, "title: chain\nmasses:\n");
	for (size_t i = 0; i < n; i++)
		o += (size_t)snprintf(y + o, len - o, "  - {name: m%zu, mass: %g}\n", i + 1,
				      1 + 0.01 * (double)(i % 7));
	o += (size_t)snprintf(y + o, len - o, "springs:\n  - {name: k1, between: [m1, ground], stiffness: 2.0e4}\n");
	for (size_t i = 1; i < n; i++)
		o += (size_t)snprintf(y + o, len - o, "  - {name: k%zu, between: [m%zu, m%zu], stiffness: %g%s}\n",
				      i + 1, i, i + 1, 1e4 * (1 + 0.1 * (double)(i % 5)),
				      i == 3 && dashpot ? ", damping: 5" : "");
	snprintf(y + o, len - o,
		 "damping: {ratio: 0.03}\nexcitation:\n  speed_rpm: 300\n  forces: [{at: m2, amplitude: 10}]\n"
		 "  base: {amplitude: 1.0e-5}\n");
	struct vr_diag d = {0};
	struct vr_case *c = NULL;
	struct vr_model *mo = NULL;
	struct vr_modal *m = NULL;
	struct vr_harmonic *h = NULL;
	struct vr_measures *ms = NULL;
	CHECK(vr_caseload_bytes("chain.yaml", (const unsigned char *)y, strlen(y), &c, &d) == VR_OK &&
		      vr_model_assemble(c, &mo, &d) == VR_OK && vr_modal_solve(n, mo->M, mo->K, &m, &d) == VR_OK &&
		      vr_response_harmonic(n, mo->M, mo->K, mo->physical_damping ? mo->C : NULL, m, c->zeta, mo->f_re,
					   mo->f_im, c->omega, &h, &d) == VR_OK &&
		      vr_measures_compute(c, mo, m, h, 1, &ms, &d) == VR_OK,
	      "%s", d.msg);
	free(y);
	if (!ms)
		goto done;
	size_t N1 = n + 1;
	double *Cm = vec(n * n), *K2 = vec(N1 * N1), *M2 = vec(N1 * N1), *C2 = vec(N1 * N1), *F = vec(N1);
	vr_modal_damping(m, mo->M, c->zeta, Cm, &d);
	double w = c->omega, worst = 0;
	size_t checked = 0, spring_whatifs = 0;
	for (size_t i = 0; i < ms->nmeas; i++) {
		const struct vr_measure *me = &ms->meas[i];
		/* which change: a spring (kN) scaled, or an absorber; speed changes are plain re-solves */
		bool absorber = me->kind == VR_MEASURE_DEN_HARTOG || me->kind == VR_MEASURE_FRAHM,
		     stiffen = me->kind == VR_MEASURE_SPRING && me->factor > 1,
		     soften = me->kind == VR_MEASURE_SPRING && me->factor < 1, damper = me->kind == VR_MEASURE_DAMPER;
		size_t kn = me->spring + 1;
		if (!absorber && !stiffen && !soften && !damper)
			continue;
		spring_whatifs += !absorber;
		size_t N = absorber ? N1 : n;
		memset(K2, 0, N1 * N1 * sizeof *K2);
		memset(M2, 0, N1 * N1 * sizeof *M2);
		memset(C2, 0, N1 * N1 * sizeof *C2);
		for (size_t a = 0; a < n; a++)
			for (size_t b = 0; b < n; b++) {
				K2[a * N + b] = mo->K[a * n + b];
				M2[a * N + b] = mo->M[a * n + b];
				C2[a * N + b] = (mo->C ? mo->C[a * n + b] : 0) + Cm[a * n + b];
			}
		memset(F, 0, N1 * sizeof *F);
		double complex *Fc = malloc(N1 * sizeof *Fc), *A = malloc(N1 * N1 * sizeof *A);
		lapack_int *ip = malloc(N1 * sizeof *ip);
		if (!Fc || !A || !ip)
			abort();
		for (size_t j = 0; j < n; j++)
			Fc[j] = CMPLX(mo->f_re[j], mo->f_im[j]);
		if (!absorber) {
			const struct vr_spring *sp = &c->springs[kn - 1];
			double mref = (double)INFINITY; /* the lighter mass on the spring */
			if (sp->a != VR_GROUND)
				mref = fmin(mref, mo->M[sp->a * n + sp->a]);
			if (sp->b != VR_GROUND)
				mref = fmin(mref, mo->M[sp->b * n + sp->b]);
			double complex dz =
				stiffen	 ? sp->stiffness
				: soften ? -0.5 * sp->stiffness
					 : CMPLX(0, w * (sp->damping > 0 ? sp->damping
									 : 0.2 * sqrt(sp->stiffness * mref)));
			double complex *Zc = malloc(N * N * sizeof *Zc);
			if (!Zc)
				abort();
			for (size_t k = 0; k < N * N; k++)
				Zc[k] = CMPLX(K2[k] - w * w * M2[k], w * C2[k]);
			/* the element's change, and the floor pushing through it when it is grounded */
			size_t a = sp->a, b = sp->b;
			if (a != VR_GROUND)
				Zc[a * N + a] += dz;
			if (b != VR_GROUND)
				Zc[b * N + b] += dz;
			if (a != VR_GROUND && b != VR_GROUND) {
				Zc[a * N + b] -= dz;
				Zc[b * N + a] -= dz;
			} else {
				Fc[a != VR_GROUND ? a : b] += dz * vr_case_base_peak(c); /* one floor, in phase */
			}
			LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)N, 1, (lapack_complex_double *)Zc, (lapack_int)N,
				      ip, (lapack_complex_double *)Fc, (lapack_int)N);
			free(Zc);
		} else {
			bool den_hartog = me->kind == VR_MEASURE_DEN_HARTOG;
			M2[n * N + n] = ms->tva_mass;
			vr_model_stamp(K2, N, 1, n, den_hartog ? ms->tva_k : ms->frahm_k);
			vr_model_stamp(C2, N, 1, n, den_hartog ? ms->tva_c : ms->frahm_c);
			Fc[n] = 0;
		}
		if (absorber) {
			for (size_t k = 0; k < N * N; k++)
				A[k] = CMPLX(K2[k] - w * w * M2[k], w * C2[k]);
			LAPACKE_zgesv(LAPACK_COL_MAJOR, (lapack_int)N, 1, (lapack_complex_double *)A, (lapack_int)N, ip,
				      (lapack_complex_double *)Fc, (lapack_int)N);
		}
		double e = 0, big = 0; /* against the largest amplitude: a target held still is 0 to round-off */
		for (size_t j = 0; j < n; j++)
			big = fmax(big, cabs(Fc[j]));
		for (size_t j = 0; j < N; j++)
			e = fmax(e, fabs(cabs(Fc[j]) - me->amp[j]) / fmax(j < n ? big : cabs(Fc[j]), 1e-300));
		worst = fmax(worst, e);
		checked++;
		free(Fc);
		free(A);
		free(ip);
	}
	CHECK(spring_whatifs == 3 * VR_WHATIF_SPRINGS && checked == spring_whatifs + 2,
	      "what-ifs for the %d most sensitive springs of %zu, and two absorbers, checked (%zu, %zu)",
	      VR_WHATIF_SPRINGS, n, spring_whatifs, checked);
	CHECK(h->direct == dashpot, "dashpots take the LU path, modal damping the modal one");
	CHECK(worst < 1e-8, "low-rank what-ifs (%s) = the changed system solved from scratch (%g)",
	      dashpot ? "LU" : "modal", worst);
	free(Cm);
	free(K2);
	free(M2);
	free(C2);
	free(F);
done:
	vr_measures_free(ms);
	vr_harmonic_free(h);
	vr_modal_free(m);
	vr_model_free(mo);
	vr_case_free(c);
}

int main(void)
{
	test_lowest_modes();
	test_modal_path();
	test_large_measures(true);
	test_large_measures(false);
	return check_summary("scale");
}
