/* Sweeps, transients, orders, critical speeds, complex modes, studies and
 * the frequency response, each against an independent path: closed forms,
 * finite differences, the other algorithm. */
#include "cplx.h"
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "pipeline.h"
#include "refsolve.h"
#include "measures.h"
#include "modal.h"
#include "analyse.h"
#include "results.h"
#include "sweep.h"

static void test_sweep_one_dof(void)
{
	double M[1] = {2}, K[1] = {800}, C[1] = {8}, zeta[1] = {0}, fr[1] = {3}, fi[1] = {0};
	double w[5] = {5, 15, 20, 26, 60};
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_sweep *sw;
	struct vr_forcing f = {.f_re = fr, .f_im = fi};
	CHECK(vr_modal_solve(1, M, K, &m, &d) == VR_OK, "%s", d.msg);
	CHECK(vr_sweep_run(1, M, K, C, NULL, m, zeta, &f, w, 5, NULL, NULL, 0, NULL, NULL, &sw, &d) == VR_OK, "%s",
	      d.msg);
	double z = 8 / (2 * sqrt(800 * 2));
	for (int i = 0; i < 5; i++) {
		double r = w[i] / 20, want = 3 / 800.0 / sqrt((1 - r * r) * (1 - r * r) + (2 * z * r) * (2 * z * r));
		CHECK_CLOSE(sw->amp[i], want, 1e-12, 0, "1-DOF receptance");
		CHECK_CLOSE(sw->phase[i], atan2(2 * z * r, 1 - r * r), 1e-12, 0, "1-DOF phase");
	}
	CHECK(sw->modal_difference < 1e-12, "1-DOF: modal = direct (%g)", sw->modal_difference);
	vr_sweep_free(sw);
	/* base excitation: transmissibility |X/Y| = sqrt((1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2)) */
	double gk[1] = {800 * 1e-3}, gc[1] = {8 * 1e-3}, zero[1] = {0}; /* (k, c) times Y = 1 mm */
	struct vr_forcing b = {.f_re = zero, .f_im = zero, .gk_re = gk, .gk_im = zero, .gc_re = gc, .gc_im = zero};
	CHECK(vr_sweep_run(1, M, K, C, NULL, m, zeta, &b, w, 5, NULL, NULL, 0, NULL, NULL, &sw, &d) == VR_OK, "%s",
	      d.msg);
	for (int i = 0; i < 5; i++) {
		double r = w[i] / 20, q = 2 * z * r;
		CHECK_CLOSE(sw->amp[i] / 1e-3, sqrt((1 + q * q) / ((1 - r * r) * (1 - r * r) + q * q)), 1e-12, 0,
			    "base excitation transmissibility");
	}
	vr_sweep_free(sw);
	vr_modal_free(m);
}

/* 1-DOF from rest, underdamped: closed form of the full solution. */
static void test_transient_one_dof(void)
{
	double M[1] = {1}, K[1] = {400}, zeta[1] = {0.05}, fr[1] = {2}, fi[1] = {0}, w = 13;
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_harmonic *h;
	struct vr_transient *tr, *nm;
	CHECK(vr_modal_solve(1, M, K, &m, &d) == VR_OK &&
		      vr_response_harmonic(1, M, K, NULL, m, zeta, fr, fi, w, &h, &d) == VR_OK,
	      "%s", d.msg);
	CHECK(vr_transient_run(1, M, K, NULL, NULL, m, zeta, &(struct vr_drive){.h = h, .f_re = fr, .f_im = fi}, NULL,
			       3, 3001, true, NULL, &tr, &d) == VR_OK,
	      "%s", d.msg);
	double wn = 20, z = 0.05, wd = wn * sqrt(1 - z * z), sg = z * wn;
	double complex P = 2 / CMPLX(wn * wn - w * w, 2 * z * wn * w);
	double q0 = cimag(P), v0 = cimag(CMPLX(0, w) * P), A = -q0, B = (-v0 + sg * A) / wd;
	double worst = 0;
	for (size_t i = 0; i < tr->samples; i++) {
		double t = 3.0 * (double)i / 3000;
		double x = cimag(P * cexp(CMPLX(0, w * t))) + exp(-sg * t) * (A * cos(wd * t) + B * sin(wd * t));
		worst = fmax(worst, fabs(tr->x[i] - x));
	}
	CHECK(worst < 1e-12 * cabs(P) + 1e-15, "1-DOF transient = closed form (%g)", worst);
	CHECK(fabs(tr->x[0]) < 1e-15, "starts from rest");
	CHECK(vr_transient_run(1, M, K, NULL, NULL, m, zeta, &(struct vr_drive){.h = h, .f_re = fr, .f_im = fi}, NULL,
			       3, 3001, false, NULL, &nm, &d) == VR_OK,
	      "%s", d.msg);
	worst = 0;
	for (size_t i = 0; i < tr->samples; i++)
		worst = fmax(worst, fabs(tr->x[i] - nm->x[i]));
	CHECK(worst < 2e-3 * tr->peak[0], "Newmark agrees with the exact transient (%g of %g)", worst, tr->peak[0]);
	CHECK(tr->settle[0] > 0.5 && tr->settle[0] < 3, "settles after a few time constants (%g s)", tr->settle[0]);
	vr_transient_free(tr);
	vr_transient_free(nm);
	vr_harmonic_free(h);
	vr_modal_free(m);
}

static void test_transient_mdof(void)
{
	/* 3 masses, modal damping plus Rayleigh dashpots: proportional, so exact and Newmark agree */
	size_t n = 3;
	double M[9] = {2, 0, 0, 0, 1, 0, 0, 0, 1.5}, K[9] = {3000, -1000, 0, -1000, 2500, -1500, 0, -1500, 1500};
	double C[9], zeta[3] = {0.02, 0.03, 0.04}, fr[3] = {1, 0, -0.5}, fi[3] = {0, 0.3, 0}, w = 30;
	for (int i = 0; i < 9; i++)
		C[i] = 0.2 * M[i] + 1e-3 * K[i];
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_harmonic *h;
	struct vr_transient *ex, *nm;
	CHECK(vr_modal_solve(n, M, K, &m, &d) == VR_OK &&
		      vr_response_harmonic(n, M, K, C, m, zeta, fr, fi, w, &h, &d) == VR_OK,
	      "%s", d.msg);
	CHECK(vr_response_caughey(n, M, K, C) < 1e-12, "Rayleigh damping passes Caughey (%g)",
	      vr_response_caughey(n, M, K, C));
	CHECK(vr_transient_run(n, M, K, C, NULL, m, zeta, &(struct vr_drive){.h = h, .f_re = fr, .f_im = fi}, NULL, 2,
			       2001, true, NULL, &ex, &d) == VR_OK &&
		      vr_transient_run(n, M, K, C, NULL, m, zeta, &(struct vr_drive){.h = h, .f_re = fr, .f_im = fi},
				       NULL, 2, 2001, false, NULL, &nm, &d) == VR_OK,
	      "%s", d.msg);
	double worst = 0, big = 0;
	for (size_t i = 0; i < ex->samples * n; i++) {
		worst = fmax(worst, fabs(ex->x[i] - nm->x[i]));
		big = fmax(big, fabs(ex->x[i]));
	}
	CHECK(worst < 3e-3 * big, "3-DOF exact vs Newmark (%g of %g)", worst, big);
	/* late in the run the transient has decayed to the steady state */
	double late = 0;
	for (size_t j = 0; j < n; j++) {
		double t = 2, xs = h->amp[j] * sin(w * t - h->phase[j]);
		late = fmax(late, fabs(ex->x[(ex->samples - 1) * n + j] - xs));
	}
	CHECK(late < 0.2 * h->amp[0], "approaches the steady state (%g)", late);
	double Cd[9] = {0};
	Cd[0] = 5;
	CHECK(vr_response_caughey(n, M, K, Cd) > 1e-2, "a lone dashpot fails Caughey (%g)",
	      vr_response_caughey(n, M, K, Cd));
	vr_transient_free(ex);
	vr_transient_free(nm);
	vr_harmonic_free(h);
	vr_modal_free(m);
}

/* Dashpots added to the modal sum by the Woodbury identity against the
 * dynamic equation solved by complex LU at every point, written here from
 * K, M and C alone: a free-free chain of 40 masses (a rigid-body mode), no
 * modal damping, three dashpots (one to the floor, two inside).  And a
 * chain without dashpots: the modal sum, three points also solved directly. */
static void test_sweep_dashpots(void)
{
	enum { N = 40, P = 300 };
	double *M = calloc(N * N, sizeof *M), *K = calloc(N * N, sizeof *K), *C = calloc(N * N, sizeof *C);
	double zeta[N] = {0}, fr[N] = {0}, fi[N] = {0}, w[P];
	double complex *A = calloc(N * N, sizeof *A), X[N];
	lapack_int ipiv[N];
	for (size_t i = 0; i < N; i++)
		M[i * N + i] = 1 + 0.5 * sin((double)i);
	for (size_t i = 0; i + 1 < N; i++) { /* springs i--i+1 */
		double k = 1e4 * (1 + 0.3 * cos((double)i));
		K[i * N + i] += k, K[(i + 1) * N + i + 1] += k, K[i * N + i + 1] -= k, K[(i + 1) * N + i] -= k;
	}
	C[0] = 30;				   /* mass 0 to the floor */
	size_t da[2] = {10, 25}, db[2] = {11, 31}; /* two between masses */
	for (size_t j = 0; j < 2; j++) {
		size_t a = da[j], b = db[j];
		double c = 12 + 5 * (double)j;
		C[a * N + a] += c, C[b * N + b] += c, C[a * N + b] -= c, C[b * N + a] -= c;
	}
	fr[N - 1] = 1, fi[N / 2] = 0.5;
	for (size_t i = 0; i < P; i++)
		w[i] = 0.5 + 250.0 * (double)i / (P - 1);
	struct vr_diag d = {0};
	struct vr_modal *m = NULL;
	struct vr_sweep *sw = NULL;
	struct vr_forcing f = {.f_re = fr, .f_im = fi};
	CHECK(vr_modal_solve(N, M, K, &m, &d) == VR_OK && m->rigid == 1, "%s", d.msg);
	CHECK(vr_sweep_run(N, M, K, C, NULL, m, zeta, &f, w, P, NULL, NULL, 0, NULL, NULL, &sw, &d) == VR_OK, "%s",
	      d.msg);
	CHECK(sw->method == VR_SWEEP_DASHPOTS && sw->rank == 3, "method %d, rank %zu", (int)sw->method, sw->rank);
	double worst = 0;
	for (size_t p = 0; p < P; p++) {
		for (size_t i = 0; i < N * N; i++)
			A[i] = CMPLX(K[i] - w[p] * w[p] * M[i], w[p] * C[i]);
		for (size_t i = 0; i < N; i++)
			X[i] = CMPLX(fr[i], fi[i]);
		LAPACKE_zgesv(LAPACK_COL_MAJOR, N, 1, (lapack_complex_double *)A, N, ipiv, (lapack_complex_double *)X,
			      N);
		double big = 0, err = 0;
		for (size_t i = 0; i < N; i++) {
			big = fmax(big, cabs(X[i]));
			err = fmax(err, fabs(cabs(X[i]) - sw->amp[p * N + i]));
		}
		worst = fmax(worst, err / big);
	}
	CHECK(worst < 1e-9, "dashpots by Woodbury against LU: %.3g", worst);
	CHECK(sw->checked == 3 && sw->modal_difference < 1e-9, "%zu points checked, %.3g", sw->checked,
	      sw->modal_difference);
	vr_sweep_free(sw);
	CHECK(vr_sweep_run(N, M, K, NULL, NULL, m, zeta, &f, w + 1, P - 1, NULL, NULL, 0, NULL, NULL, &sw, &d) == VR_OK,
	      "%s", d.msg);
	CHECK(sw && sw->method == VR_SWEEP_MODAL && sw->checked == 3 && sw->modal_difference < 1e-9,
	      "without dashpots: the modal sum, checked at 3 points (%.3g)", sw ? sw->modal_difference : -1);
	vr_sweep_free(sw);

	/* the start-up from a displaced state: Newmark in modal coordinates (the
	 * dashpots as their 3 directions) against Newmark over the n x n
	 * matrices, which a factor of rank 0 asks for; the same iteration (0.05 s:
	 * short enough for both to take the step of 1e-6 within their budget) */
	double z1[N], x0[N];
	struct vr_harmonic *h = NULL;
	struct vr_transient *tm = NULL, *tp = NULL;
	struct vr_dashpots none = {0};
	for (size_t i = 0; i < N; i++) {
		z1[i] = i < m->rigid ? 0 : 0.01;
		x0[i] = 1e-3 * cos((double)i);
	}
	struct vr_start st = {x0, NULL};
	CHECK(vr_response_harmonic(N, M, K, C, m, z1, fr, fi, 40, &h, &d) == VR_OK, "%s", d.msg);
	struct vr_drive dr = {.h = h, .f_re = fr, .f_im = fi};
	CHECK(vr_transient_run(N, M, K, C, NULL, m, z1, &dr, &st, 0.05, 601, false, NULL, &tm, &d) == VR_OK &&
		      vr_transient_run(N, M, K, C, &none, m, z1, &dr, &st, 0.05, 601, false, NULL, &tp, &d) == VR_OK,
	      "%s", d.msg);
	CHECK(tm && tp && tm->modal && !tp->modal && tm->step == tp->step,
	      "modal Newmark with the factor, physical without, one step");
	double dx = 0, xb = 0;
	for (size_t i = 0; tm && tp && i < tm->samples * tm->nkeep; i++) {
		dx = fmax(dx, fabs(tm->x[i] - tp->x[i]));
		xb = fmax(xb, fabs(tp->x[i]));
	}
	CHECK(dx < 1e-7 * xb, "modal against physical Newmark (round-off of 1.1e7 steps): %.3g of %.3g", dx, xb);
	vr_transient_free(tm);
	vr_transient_free(tp);
	vr_harmonic_free(h);
	vr_modal_free(m);
	vr_diag_free(&d);
	free(M);
	free(K);
	free(C);
	free(A);
}

/* Critical speeds (API 684 sec. 2.8.2.10, the separation margin as a
 * percentage of the operating speed): two equal grounded masses, lightly
 * coupled (modes sqrt(k/m) and sqrt((k + 2 k_c)/m), 2.5 % apart), with
 * heavy damping: one run-up peak in each mass for the two modes; the peak
 * goes to one mode, the other has none and is merged with it; and each separation is
 * (N_op - N_c)/N_op from the natural frequencies alone. */
static void test_critical_peaks(void)
{
	static const char y[] =
		"title: two close modes\n"
		"masses: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
		"springs: [{between: [a, ground], stiffness: 4000}, {between: [b, ground], stiffness: 4000},\n"
		"  {between: [a, b], stiffness: 100}]\n"
		"damping: {ratio: 0.15}\n"
		"excitation: {speed_rpm: 1200, forces: [{at: a, amplitude: 1}]}\n"
		"analysis: {speed_sweep: {from_rpm: 100, to_rpm: 1500, points: 1401}}\n";
	struct vr_run *run = pipeline_text("close.yaml", y, 0);
	const struct vr_criticals *cs = run ? run->r.critical : NULL;
	CHECK(cs && cs->count == 2, "two critical speeds");
	if (cs && cs->count == 2) {
		const struct vr_critical *k0 = &cs->c[0], *k1 = &cs->c[1];
		CHECK(k0->peaked != k1->peaked, "one peak for the two modes (%d, %d)", k0->peaked, k1->peaked);
		const struct vr_critical *own = k0->peaked ? k0 : k1, *hid = k0->peaked ? k1 : k0;
		CHECK(hid->merged_with == own->mode, "the other mode merged with it (%zu)", hid->merged_with);
		for (int i = 0; i < 2; i++) {
			const struct vr_critical *k = &cs->c[i];
			double nop = 1200, nc = run->modes->omega[k->mode] * 60 / (2 * M_PI);
			CHECK_CLOSE(k->separation, (nop - nc) / nop, 1e-12, 0, "separation of the operating speed");
		}
	}
	vr_run_free(run);
}

/* Damped modes of proportional dashpots (Meirovitch, Fundamentals of
 * Vibrations, sec. 7.15): a chain whose every dashpot is beta times its
 * spring has C = beta K, so each state-space pole pair is the real mode's,
 * zeta_i = beta w_i / 2 and w_d = w_i sqrt(1 - zeta_i^2), and its shape is
 * the real mode's, real. */
static void test_complex_modes(void)
{
	static const char y[] = "title: proportional dashpots\n"
				"masses: [{name: a, mass: 2}, {name: b, mass: 1}, {name: c, mass: 1.5}]\n"
				"springs:\n"
				"  - {between: [a, ground], stiffness: 3000, damping: 6}\n"
				"  - {between: [a, b], stiffness: 2000, damping: 4}\n"
				"  - {between: [b, c], stiffness: 1000, damping: 2}\n"
				"damping: {ratio: 0}\n"
				"excitation: {omega: 10, forces: [{at: c, amplitude: 1}]}\n";
	struct vr_analyse_opts o = {0};
	struct vr_run *run = NULL;
	struct vr_diag d = {0};
	CHECK(vr_analyse("cmodes.yaml", (const unsigned char *)y, sizeof y - 1, &o, &run, &d) == VR_OK, "%s", d.msg);
	const struct vr_cmodes *cm = run ? run->r.cmodes : NULL;
	CHECK(cm && cm->count == 3 && cm->noverdamped == 0, "three underdamped pole pairs (%zu)", cm ? cm->count : 0);
	for (size_t k = 0; cm && k < cm->count && k < 3; k++) { /* beta = 6/3000 = 4/2000 = 2/1000 */
		double wk = run->modes->omega[k], z = 0.002 * wk / 2;
		CHECK_CLOSE(cm->m[k].omega_n, wk, 1e-10, 0, "pole: w_n is the real mode's");
		CHECK_CLOSE(cm->m[k].zeta, z, 1e-9, 0, "pole: zeta = beta w / 2");
		CHECK_CLOSE(cm->m[k].omega_d, wk * sqrt(1 - z * z), 1e-10, 0, "pole: w_d = w sqrt(1 - zeta^2)");
		double im = 0, dot = 0, nrm = 0;
		for (size_t j = 0; j < 3; j++) {
			im = fmax(im, fabs(cm->m[k].shape_im[j]));
			dot += cm->m[k].shape_re[j] * run->modes->phi[k * 3 + j];
			nrm += cm->m[k].shape_re[j] * cm->m[k].shape_re[j];
		}
		CHECK(im < 1e-9, "pole %zu: a real shape (|Im| <= %.1e)", k + 1, im);
		double mm = 0; /* the same direction: |s . phi| = |s| |phi| */
		for (size_t j = 0; j < 3; j++)
			mm += run->modes->phi[k * 3 + j] * run->modes->phi[k * 3 + j];
		CHECK(fabs(fabs(dot) / sqrt(nrm * mm) - 1) < 1e-9, "pole %zu: the real mode's shape", k + 1);
	}
	vr_run_free(run);
	vr_diag_free(&d);
	/* overdamped: zeta = 2 gives the real roots -w_n (zeta -+ sqrt(zeta^2 - 1)) */
	static const char od[] = "title: overdamped\n"
				 "masses: [{name: m, mass: 1}]\n"
				 "springs: [{between: [m, ground], stiffness: 100, damping: 40}]\n"
				 "damping: {ratio: 0}\n"
				 "excitation: {omega: 3, forces: [{at: m, amplitude: 1}]}\n";
	run = NULL;
	d = (struct vr_diag){0};
	CHECK(vr_analyse("overdamped.yaml", (const unsigned char *)od, sizeof od - 1, &o, &run, &d) == VR_OK, "%s",
	      d.msg);
	cm = run ? run->r.cmodes : NULL;
	CHECK(cm && cm->count == 0 && cm->noverdamped == 2, "two real roots, no pole pair");
	if (cm && cm->noverdamped == 2) {
		CHECK_CLOSE(cm->overdamped[0], -10 * (2 + sqrt(3)), 1e-12, 0, "fast overdamped root");
		CHECK_CLOSE(cm->overdamped[1], -10 * (2 - sqrt(3)), 1e-12, 0, "slow overdamped root");
	}
	vr_run_free(run);
	vr_diag_free(&d);
}

/* The frequency response as mobility and accelerance (Ewins, Modal Testing,
 * sec. 2.7): V = i w X and A = -w^2 X, so |V| = w |X| leading X by 90
 * degrees, |A| = w^2 |X| leading by 180, for the 1-DOF receptance. */
static void test_frf_quantity(void)
{
	static const char *const q[2] = {"velocity", "acceleration"};
	for (int p = 1; p <= 2; p++) {
		char y[600];
		snprintf(y, sizeof y,
			 "title: mobility\nmasses: [{name: m, mass: 2}]\nsprings: [{between: [m, ground], stiffness: "
			 "800}]\n"
			 "damping: {ratio: 0.1}\nexcitation: {omega: 15, forces: [{at: m, amplitude: 3}]}\n"
			 "analysis: {frequency_response: {from: 0.5, to: 10, points: 50, quantity: %s}}\n",
			 q[p - 1]);
		struct vr_analyse_opts o = {0};
		struct vr_run *run = NULL;
		struct vr_diag d = {0};
		CHECK(vr_analyse("frf.yaml", (const unsigned char *)y, strlen(y), &o, &run, &d) == VR_OK, "%s", d.msg);
		const struct vr_sweep *sw = run ? run->frf : NULL;
		CHECK(sw && sw->power == (size_t)p && sw->npts == 50, "%s sweep", q[p - 1]);
		double worst = 0, worst_lag = 0;
		for (size_t i = 0; sw && i < sw->npts; i++) {
			double w = sw->omega[i], r = w / 20,
			       x = 3 / 800.0 / sqrt((1 - r * r) * (1 - r * r) + (0.2 * r) * (0.2 * r));
			double lag = vr_wrap_pi(atan2(0.2 * r, 1 - r * r) - p * M_PI / 2);
			worst = fmax(worst, fabs(sw->amp[i] / (pow(w, p) * x) - 1));
			worst_lag = fmax(worst_lag, fabs(vr_wrap_pi(sw->phase[i] - lag)));
		}
		CHECK(worst < 1e-12 && worst_lag < 1e-12, "%s: amplitude and lag against w^p X (%.1e, %.1e)", q[p - 1],
		      worst, worst_lag);
		vr_run_free(run);
		vr_diag_free(&d);
	}
}

/* A modal analysis (no excitation): the two-storey shear frame with m1 =
 * 2m2 = 2000 kg, k1 = 2k2 = 4 MN/m (Chopra, Dynamics of Structures, ex. 10.4
 * in other numbers): det(K - w^2 M) = 0 gives w^2 = k2/m2 (1, 4) = 1000 and
 * 4000 rad^2/s^2, and the shapes (1, 2) and (1, -1) relative to m1.  Nothing
 * forced is computed, even when the plan asks for every analysis. */
static void test_modal_only(void)
{
	static const char y[] = "title: frame\nmasses: [{name: m1, mass: 2000}, {name: m2, mass: 1000}]\n"
				"springs: [{between: [m1, ground], stiffness: 4.0e6}, {between: [m1, m2], "
				"stiffness: 2.0e6}]\n";
	struct vr_analyse_opts o = {.plan = VR_NEED_ALL};
	struct vr_run *run = NULL;
	struct vr_diag d = {0};
	CHECK(vr_analyse("frame.yaml", (const unsigned char *)y, strlen(y), &o, &run, &d) == VR_OK, "%s", d.msg);
	if (!run)
		return;
	const struct vr_modal *m = run->modes;
	CHECK(!run->c->excited && run->c->omega == 0, "no excitation: not excited");
	CHECK_CLOSE(m->omega[0], sqrt(1000.0), 1e-13, 0, "frame mode 1");
	CHECK_CLOSE(m->omega[1], sqrt(4000.0), 1e-13, 0, "frame mode 2");
	CHECK_CLOSE(m->phi[1] / m->phi[0], 2, 1e-12, 0, "mode 1 shape (1, 2)");
	CHECK_CLOSE(m->phi[3] / m->phi[2], -1, 1e-12, 0, "mode 2 shape (1, -1)");
	CHECK(!run->h && !run->frf && !run->speed && !run->transient && !run->measures && !run->elements,
	      "a modal analysis computes nothing forced");
	vr_run_free(run);
	vr_diag_free(&d);
}

/* The amplification factor of a 1-DOF run-up (API 684: AF = N_peak / (N2 -
 * N1) at the half-power speeds): with r = N / N_c, |X| ~ 1 / sqrt((1 - r^2)^2
 * + (2 z r)^2) peaks at r_p^2 = 1 - 2 z^2 and falls to 1/sqrt(2) of it at
 * r^2 = 1 - 2 z^2 -+ 2 z sqrt(1 - z^2), so AF = r_p / (r_2 - r_1), about
 * 1 / (2 z). */
static void test_amplification_factor(void)
{
	static const char y[] =
		"title: rotor on a spring\nmasses: [{name: m, mass: 1}]\nsprings: [{between: [m, ground], "
		"stiffness: 10000}]\ndamping: {ratio: 0.02}\n"
		"excitation: {speed_rpm: 1750, forces: [{at: m, amplitude: 1}]}\n"
		"analysis: {speed_sweep: {from_rpm: 500, to_rpm: 1500, points: 20001, margin: 0.15}}\n";
	struct vr_run *run = pipeline_text("af.yaml", y, 0);
	if (!run || !run->critical || run->critical->count != 1) {
		CHECK(false, "one critical speed");
		vr_run_free(run);
		return;
	}
	const struct vr_critical *k = &run->critical->c[0];
	double z = 0.02, rp = sqrt(1 - 2 * z * z), r1 = sqrt(1 - 2 * z * z - 2 * z * sqrt(1 - z * z)),
	       r2 = sqrt(1 - 2 * z * z + 2 * z * sqrt(1 - z * z)), wn = 100;
	CHECK_CLOSE(k->speed, wn, 1e-12, 0, "critical speed = the natural frequency");
	CHECK(k->peaked && fabs(k->peak / (wn * rp) - 1) < 1e-5, "peak speed r_p wn (%.8g vs %.8g)", k->peak, wn * rp);
	CHECK(fabs(k->af / (rp / (r2 - r1)) - 1) < 1e-3,
	      "AF = r_p / (r2 - r1) to the sweep's resolution (%.6g vs %.6g)", k->af, rp / (r2 - r1));
	CHECK(fabs(k->af * 2 * z - 1) < 0.01, "AF about 1/(2 zeta) (%.4g)", k->af);
	double op = 1750 * 2 * M_PI / 60;
	CHECK(fabs(k->separation - (op - wn) / op) < 1e-12 && !k->inside,
	      "separation (N_op - N_c)/N_op of the operating speed (API 684)");
	vr_run_free(run);
}

/* A study is separate runs with --set, value by value: the same
 * frequencies and amplitudes, bit for bit; a stiffer first storey raises
 * both frequencies (monotone, as det(K - w^2 M) says). */
static void test_study(void)
{
	static const char y[] =
		"title: frame\nmasses: [{name: m1, mass: 2000}, {name: m2, mass: 1000}]\n"
		"springs: [{name: k1, between: [m1, ground], stiffness: 4.0e6}, {name: k2, between: [m1, "
		"m2], stiffness: 2.0e6}]\ndamping: {ratio: 0.03}\n"
		"excitation: {frequency_hz: 6, forces: [{at: m2, amplitude: 1000}]}\n"
		"study: {parameter: springs.k1.stiffness, values: [1.0e6, 2.5e6, 8.0e6], track: [m1, m2]}\n";
	struct vr_run *run = pipeline_text("study.yaml", y, 0);
	const struct vr_study_result *sr = run ? run->study : NULL;
	CHECK(sr && sr->n == 3 && sr->nf == 2 && sr->ntrack == 2, "a study of three values, two modes, two masses");
	for (size_t i = 0; sr && i < sr->n; i++) {
		char set[64];
		snprintf(set, sizeof set, "springs.k1.stiffness=%.17g", sr->values[i]);
		const char *sets[1] = {set};
		struct vr_analyse_opts o = {.sets = sets, .nsets = 1};
		struct vr_run *one = NULL;
		struct vr_diag d = {0};
		CHECK(vr_analyse("study.yaml", (const unsigned char *)y, strlen(y), &o, &one, &d) == VR_OK, "%s",
		      d.msg);
		for (size_t k = 0; one && k < 2; k++) {
			CHECK(sr->freq[i * 2 + k] == one->modes->omega[k] / (2 * M_PI),
			      "value %zu, f%zu = the --set run's", i, k + 1);
			CHECK(sr->amp[i * 2 + k] == one->h->amp[k], "value %zu, amplitude of m%zu = the --set run's", i,
			      k + 1);
		}
		CHECK(i == 0 || (sr->freq[i * 2] > sr->freq[(i - 1) * 2] &&
				 sr->freq[i * 2 + 1] > sr->freq[(i - 1) * 2 + 1]),
		      "frequencies rise with k1");
		vr_run_free(one);
		vr_diag_free(&d);
	}
	vr_run_free(run);
}

/* The rotor model with three forcings: orders 1 and 2 together at 1500
 * rpm, the order-2 forces alone at 3000 rpm, the order-1 force alone. */
static void three_runs(const char *model, struct vr_run *run[3])
{
	static const char *const exc[3] = {
		"{speed_rpm: 1500, forces: [{at: rotor, amplitude: 30}, {at: rotor, amplitude: 80, order: 2, phase: "
		"0.4}, {at: frame, unbalance: 0.001, order: 2}]}",
		"{speed_rpm: 3000, forces: [{at: rotor, amplitude: 80, phase: 0.4}, {at: frame, unbalance: 0.001}]}",
		"{speed_rpm: 1500, forces: [{at: rotor, amplitude: 30}]}"};
	static const char *const name[3] = {"orders.yaml", "twice.yaml", "once.yaml"};
	for (int i = 0; i < 3; i++) {
		char y[1200];
		snprintf(y, sizeof y, "%sexcitation: %s\n", model, exc[i]);
		run[i] = pipeline_text(name[i], y, 0);
	}
}

/* Forcing orders: a force at order 2 is the same force at twice the speed
 * on its own (so is an unbalance, whose force m e (2w)^2 follows the
 * order's frequency), and two orders superpose in time. */
static void test_orders(void)
{
	static const char model[] =
		"title: rotor\nmasses: [{name: rotor, mass: 50}, {name: frame, mass: 200}]\n"
		"springs: [{between: [rotor, frame], stiffness: 2.0e6, damping: 300}, {between: [frame, "
		"ground], stiffness: 4.0e6}]\ndamping: {ratio: 0.03}\n";
	struct vr_run *run[3];
	three_runs(model, run);
	struct vr_run *both = run[0], *twice = run[1], *once = run[2];
	if (!both || !twice || !once || both->c->norders != 1 || !both->oh[0] || !both->peak) {
		CHECK(false, "three runs, one with a second order");
		goto done;
	}
	const struct vr_harmonic *o2 = both->oh[0];
	for (size_t j = 0; j < 2; j++)
		CHECK(cabs(CMPLX(o2->re[j], o2->im[j]) - CMPLX(twice->h->re[j], twice->h->im[j])) <
			      1e-12 * twice->h->amp[j],
		      "order 2 at 1500 rpm = the same forces at 3000 rpm (DOF %zu)", j);
	double worst = 0, peak[2] = {0, 0};
	for (int i = 0; i <= 4000; i++) { /* one period of 1500 rpm, finely */
		double t = 0.04 * i / 4000, x[2], a[2], b[2];
		vr_harmonic_rows_at(both->h, (const struct vr_harmonic *const *)both->oh, 1, t, NULL, 2, x);
		vr_harmonic_rows_at(once->h, NULL, 0, t, NULL, 2, a);
		vr_harmonic_rows_at(twice->h, NULL, 0, t, NULL, 2, b);
		for (size_t j = 0; j < 2; j++) {
			worst = fmax(worst, fabs(x[j] - a[j] - b[j]));
			peak[j] = fmax(peak[j], fabs(a[j] + b[j]));
		}
	}
	CHECK(worst < 1e-15, "two orders superpose in time (%g)", worst);
	double series[2][4001], dev = 0;
	for (size_t j = 0; j < 2; j++)
		vr_harmonic_dof_series(both->h, (const struct vr_harmonic *const *)both->oh, 1, j, 0, 0.04 / 4000, 4001,
				       series[j]);
	for (int i = 0; i <= 4000; i++) {
		double x[2];
		vr_harmonic_rows_at(both->h, (const struct vr_harmonic *const *)both->oh, 1, 0.04 * i / 4000, NULL, 2,
				    x);
		for (size_t j = 0; j < 2; j++)
			dev = fmax(dev, fabs(series[j][i] - x[j]) / peak[j]);
	}
	CHECK(dev < 1e-13, "a DOF's trace of two orders = the sum at each instant (%g of the peak)", dev);
	for (size_t j = 0; j < 2; j++)
		CHECK(fabs(both->peak[j] / peak[j] - 1) < 1e-6, "peak of the sum, DOF %zu (%.9g vs %.9g)", j,
		      both->peak[j], peak[j]);
done:
	vr_run_free(both);
	vr_run_free(twice);
	vr_run_free(once);
}

/* The start-up of several orders from rest is the sum of each order's
 * start-up on its own (linearity; the order-2 part is the same forces at
 * twice the speed), for the state-space closed form (the dashpot makes the
 * damping non-proportional) and for the real modes' closed form (without
 * it); each sum is checked once more against Newmark on the same drive,
 * whose step vr_transient_step picks for 1e-6 of the peak. */
static void test_orders_start_up(void)
{
	for (int dashpot = 1; dashpot >= 0; dashpot--) {
		char model[400];
		snprintf(model, sizeof model,
			 "title: rotor\nmasses: [{name: rotor, mass: 50}, {name: frame, mass: 200}]\nsprings: "
			 "[{between: [rotor, frame], stiffness: 2.0e6%s}, {between: [frame, ground], stiffness: "
			 "4.0e6}]\ndamping: {ratio: 0.03}\nanalysis: {transient: {duration: 0.2, samples: 1001}}\n",
			 dashpot ? ", damping: 300" : "");
		struct vr_run *run[3];
		three_runs(model, run);
		struct vr_run *both = run[0], *twice = run[1], *once = run[2];
		const struct vr_transient *tb = both ? both->transient : NULL, *t1 = once ? once->transient : NULL,
					  *t2 = twice ? twice->transient : NULL;
		if (!tb || !t1 || !t2 || tb->nkeep != 2 || t1->nkeep != 2 || t2->nkeep != 2 || !tb->exact ||
		    tb->state != dashpot) {
			CHECK(false, "three start-ups of both masses, %s", dashpot ? "state space" : "real modes");
			goto next;
		}
		double worst = 0, big = 0;
		for (size_t i = 0; i < tb->samples * 2; i++) {
			worst = fmax(worst, fabs(tb->x[i] - t1->x[i] - t2->x[i]));
			big = fmax(big, fabs(tb->x[i]));
		}
		CHECK(worst < 1e-12 * big, "%s start-up of two orders = the sum of each alone (%.1e of %.1e)",
		      dashpot ? "state-space" : "real modes'", worst, big);
		CHECK(fabs(tb->x[0]) + fabs(tb->x[1]) <= 1e-12 * big, "from rest");
		{ /* the same drive through Newmark */
			const struct vr_model *m = both->model;
			const double *hf[1] = {both->order_force};
			struct vr_drive dr = {
				both->h, m->f_re,   m->f_im, 1, (const struct vr_harmonic *const *)both->oh,
				hf,	 both->peak};
			struct vr_transient *nm = NULL;
			struct vr_diag d = {0};
			CHECK(vr_transient_run(2, m->M, m->K, m->physical_damping ? m->C : NULL, NULL, both->modes,
					       both->c->zeta, &dr, NULL, 0.2, 1001, VR_TRANSIENT_NEWMARK, NULL, &nm,
					       &d) == VR_OK,
			      "%s", d.msg);
			worst = 0;
			for (size_t i = 0; nm && i < tb->samples * 2; i++)
				worst = fmax(worst, fabs(tb->x[i] - nm->x[i]));
			CHECK(nm && nm->error <= VR_TRANSIENT_TOL && worst < 2 * VR_TRANSIENT_TOL * big,
			      "two orders: %s closed form vs Newmark (%.1e of %.1e, estimated %.1e)",
			      dashpot ? "state-space" : "real modes'", worst, big, nm ? nm->error : -1);
			vr_transient_free(nm);
			vr_diag_free(&d);
		}
	next:
		vr_run_free(both);
		vr_run_free(twice);
		vr_run_free(once);
	}
}

int main(void)
{
	test_sweep_one_dof();
	test_transient_one_dof();
	test_transient_mdof();
	test_sweep_dashpots();
	test_critical_peaks();
	test_complex_modes();
	test_frf_quantity();
	test_modal_only();
	test_amplification_factor();
	test_study();
	test_orders();
	test_orders_start_up();
	return check_summary("analyses");
}
