/* Sweeps, transients, the damping check, sensitivities, the absorber and base
 * excitation, each against an independent path: closed forms, finite
 * differences, the other algorithm. */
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

static double *vec(size_t n)
{
	double *p = calloc(n ? n : 1, sizeof *p);
	if (!p)
		abort();
	return p;
}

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

/* Den Hartog's classic problem: main mass on a spring, absorber tuned to the
 * main resonance; the optimum flattens the response to sqrt(1 + 2/mu). */
static void test_den_hartog(void)
{
	double mu = 0.05, ma, ka, ca;
	vr_measures_den_hartog(mu, 1, 1, &ma, &ka, &ca);
	CHECK_CLOSE(ma, 0.05, 1e-15, 0, "absorber mass");
	CHECK_CLOSE(sqrt(ka / ma), 1 / 1.05, 1e-14, 0, "optimal tuning f = 1/(1+mu)");
	CHECK_CLOSE(ca / (2 * ma * sqrt(ka / ma)), sqrt(3 * mu / (8 * pow(1.05, 3))), 1e-14, 0, "optimal damping");
	double M[4] = {1, 0, 0, ma}, K[4] = {1 + ka, -ka, -ka, ka}, C[4] = {ca, -ca, -ca, ca}, zeta[2] = {0, 0};
	double fr[2] = {1, 0}, fi[2] = {0, 0}, w[4001];
	for (int i = 0; i <= 4000; i++)
		w[i] = 0.6 + 0.8 * i / 4000.0;
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_sweep *sw;
	struct vr_forcing f = {.f_re = fr, .f_im = fi};
	CHECK(vr_modal_solve(2, M, K, &m, &d) == VR_OK &&
		      vr_sweep_run(2, M, K, C, NULL, m, zeta, &f, w, 4001, NULL, NULL, 0, NULL, NULL, &sw, &d) == VR_OK,
	      "%s", d.msg);
	double peak = 0;
	for (int i = 0; i <= 4000; i++)
		peak = fmax(peak, sw->amp[i * 2]);
	CHECK_CLOSE(peak, sqrt(1 + 2 / mu), 0.03, 0, "Den Hartog: peak amplification sqrt(1 + 2/mu)");
	vr_sweep_free(sw);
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

/* Analytic sensitivities against central finite differences of the exact solve. */
static void test_sensitivity(void)
{
	struct vr_case c = {0};
	char *names[3] = {"a", "b", "c"};
	double mass[3] = {2, 1, 3}, zeta[3] = {0, 0, 0}, fre[3] = {1, 0, 0.5}, fim[3] = {0, 0, 0};
	struct vr_spring sp[4] = {
		{"k1", 0, VR_GROUND, 4000, 3, SIZE_MAX, {0, 0}, VR_GROUND, VR_GROUND, 0, 0},
		{"k2", 0, 1, 2500, 0, SIZE_MAX, {0, 0}, VR_GROUND, VR_GROUND, 0, 0},
		{"k3", 1, 2, 1800, 2, SIZE_MAX, {0, 0}, VR_GROUND, VR_GROUND, 0, 0},
		{"k4", 2, VR_GROUND, 900, 0, SIZE_MAX, {0, 0}, VR_GROUND, VR_GROUND, 0, 0},
	};
	c.n = 3;
	c.names = c.labels = names;
	c.form = VR_FORM_TOPOLOGY;
	c.mass = mass;
	c.springs = sp;
	c.nsprings = 4;
	c.zeta = zeta;
	c.force_re = fre;
	c.force_im = fim;
	c.omega = 41;
	struct vr_diag d = {0};
	double *Mv = vec(9), *Kv = vec(9), *Cv = vec(9);
	/* the exact amplitude of DOF t for given parameters */
	for (int pass = 0; pass < 1; pass++) {
		struct vr_model mod = {0};
		struct vr_modal *m = NULL;
		struct vr_harmonic *h = NULL;
		struct vr_measures *ms = NULL;
		for (size_t i = 0; i < 3; i++)
			Mv[i * 4] = mass[i];
		for (size_t s = 0; s < 4; s++) {
			size_t a = sp[s].a, b = sp[s].b;
			double kv = sp[s].stiffness, cv = sp[s].damping;
			Kv[a * 3 + a] += kv;
			Cv[a * 3 + a] += cv;
			if (b != VR_GROUND) {
				Kv[b * 3 + b] += kv;
				Kv[a * 3 + b] -= kv;
				Kv[b * 3 + a] -= kv;
				Cv[b * 3 + b] += cv;
				Cv[a * 3 + b] -= cv;
				Cv[b * 3 + a] -= cv;
			}
		}
		mod.n = 3;
		mod.M = Mv;
		mod.K = Kv;
		mod.C = Cv;
		mod.physical_damping = true;
		CHECK(vr_modal_solve(3, Mv, Kv, &m, &d) == VR_OK &&
			      vr_response_harmonic(3, Mv, Kv, Cv, m, zeta, fre, fim, c.omega, &h, &d) == VR_OK &&
			      vr_measures_compute(&c, &mod, m, h, 2, &ms, &d) == VR_OK,
		      "%s", d.msg);
		if (!ms)
			break;
		CHECK(ms->nsens == 3 + 8, "11 parameters (%zu)", ms->nsens);
		for (size_t i = 0; i < ms->nsens; i++) {
			const struct vr_sensitivity *sv = &ms->sens[i];
			/* perturb the named parameter by +-h and re-solve exactly */
			double amp2[2];
			for (int sgn = 0; sgn < 2; sgn++) {
				double *M2 = vec(9), *K2 = vec(9), *C2 = vec(9),
				       hstep = 1e-6 * fmax(fabs(sv->value), 1);
				memcpy(M2, Mv, 9 * sizeof *M2);
				memcpy(K2, Kv, 9 * sizeof *K2);
				memcpy(C2, Cv, 9 * sizeof *C2);
				double dv = sgn ? hstep : -hstep;
				if (!strncmp(sv->name, "mass ", 5)) {
					size_t j = (size_t)(sv->name[5] - 'a');
					M2[j * 4] += dv;
				} else {
					size_t s = (size_t)(strstr(sv->name, " k")[2] - '1');
					double *A = strncmp(sv->name, "damper", 6) ? K2 : C2;
					size_t a = sp[s].a, b = sp[s].b;
					A[a * 3 + a] += dv;
					if (b != VR_GROUND) {
						A[b * 3 + b] += dv;
						A[a * 3 + b] -= dv;
						A[b * 3 + a] -= dv;
					}
				}
				struct vr_modal *m2 = NULL;
				struct vr_harmonic *h2 = NULL;
				vr_modal_solve(3, M2, K2, &m2, &d);
				vr_response_harmonic(3, M2, K2, C2, m2, zeta, fre, fim, c.omega, &h2, &d);
				amp2[sgn] = h2 ? h2->amp[2] : (double)NAN;
				vr_harmonic_free(h2);
				vr_modal_free(m2);
				free(M2);
				free(K2);
				free(C2);
				if (sgn)
					CHECK_CLOSE(sv->dA_dp, (amp2[1] - amp2[0]) / (2 * hstep), 1e-5,
						    1e-9 * fabs(h->amp[2]) / fmax(fabs(sv->value), 1), sv->name);
			}
		}
		CHECK(ms->nmeas == 3 * 4 + 4, "16 what-if changes (%zu)", ms->nmeas);
		for (size_t i = 1; i < ms->nmeas; i++)
			CHECK(ms->meas[i].target_change >= ms->meas[i - 1].target_change, "measures sorted best first");
		vr_measures_free(ms);
		vr_harmonic_free(h);
		vr_modal_free(m);
	}
	free(Mv);
	free(Kv);
	free(Cv);
}

/* Rotating unbalance (Thomson, Theory of Vibration, sec. 3.3; Rao, Mechanical
 * Vibrations, sec. 3.7): a machine of total mass M on a spring k with an
 * unbalance m e turning at w, X = (m e / M) r^2 / sqrt((1 - r^2)^2 + (2 z r)^2),
 * r = w / w_n, lag atan2(2 z r, 1 - r^2); far above resonance X -> m e / M.
 * Checked through the whole pipeline: the case's force at the running speed,
 * the steady state, and every point of the run-up, whose force grows as w^2
 * (a constant force there gave 1/158 of the answer at 12 000 rpm). */
static void test_unbalance(void)
{
	static const char y[] = "title: unbalanced machine\n"
				"masses: [{name: machine, mass: 50}]\n"
				"springs: [{name: k, between: [machine, ground], stiffness: 2.0e5}]\n"
				"damping: {ratio: 0.1}\n"
				"excitation: {speed_rpm: 12000, forces: [{at: machine, unbalance: 0.04}]}\n"
				"analysis: {speed_sweep: {from_rpm: 100, to_rpm: 12000, points: 240}}\n";
	struct vr_analyse_opts o = {.plan = VR_NEED_SPEED | VR_NEED_MEASURES};
	struct vr_run *run = NULL;
	struct vr_diag d = {0};
	CHECK(vr_analyse("unbalance.yaml", (const unsigned char *)y, sizeof y - 1, &o, &run, &d) == VR_OK, "%s", d.msg);
	if (!run) {
		vr_diag_free(&d);
		return;
	}
	double me = 0.04, M = 50, wn = sqrt(2.0e5 / M), z = 0.1, w = 12000 * 2 * M_PI / 60;
	CHECK_CLOSE(run->c->force_amp[0], me * w * w, 1e-12, 0, "force at the running speed is m e w^2");
	double worst = 0;
	for (size_t p = 0; run->speed && p < run->speed->npts; p++) {
		double r = run->speed->omega[p] / wn;
		double want = me / M * r * r / sqrt((1 - r * r) * (1 - r * r) + (2 * z * r) * (2 * z * r));
		worst = fmax(worst, fabs(run->speed->amp[p] - want) / want);
	}
	CHECK(run->speed && worst < 1e-10, "run-up against the closed form at %zu speeds (worst %.1e)",
	      run->speed ? run->speed->npts : 0, worst);
	double r = w / wn, want = me / M * r * r / sqrt((1 - r * r) * (1 - r * r) + (2 * z * r) * (2 * z * r));
	CHECK_CLOSE(run->h->amp[0], want, 1e-10, 0, "steady state at 12 000 rpm");
	CHECK(fabs(run->h->amp[0] / (me / M) - 1) < 3e-3, "far above resonance X -> m e / M = 0.8 mm (%.4g mm)",
	      run->h->amp[0] * 1e3);
	CHECK_CLOSE(run->h->phase[0], atan2(2 * z * r, 1 - r * r), 1e-10, 0, "lag of the unbalance response");
	size_t speeds = 0; /* the what-ifs at another speed push with that speed's m e w^2 */
	for (size_t i = 0; run->measures && i < run->measures->nmeas; i++) {
		const struct vr_measure *me_ = &run->measures->meas[i];
		if (me_->kind != VR_MEASURE_SPEED)
			continue;
		double f = me_->factor, rs = r * f;
		double want_s = me / M * rs * rs / sqrt((1 - rs * rs) * (1 - rs * rs) + (2 * z * rs) * (2 * z * rs));
		CHECK(fabs(me_->amp[0] / want_s - 1) < 1e-9, "what-if at %g x the speed: %g (closed form %g)", f,
		      me_->amp[0], want_s);
		speeds++;
	}
	CHECK(speeds == 2, "two speed what-ifs (%zu)", speeds);
	vr_run_free(run);
	vr_diag_free(&d);
}

/* Force transmissibility and relative motion (Rao, Mechanical Vibrations,
 * sec. 9.10; Thomson sec. 3.5), a mass on a spring and a dashpot:
 * |F_T|/F0 = sqrt(1 + (2 z r)^2) / sqrt((1 - r^2)^2 + (2 z r)^2), and under
 * a floor moving Y the spring's stretch |X - Y|/Y = r^2 / sqrt(...). */
static void test_elements(void)
{
	static const char force[] = "title: isolator\n"
				    "masses: [{name: m, mass: 20}]\n"
				    "springs: [{name: k, between: [m, ground], stiffness: 8.0e4, damping: 160}]\n"
				    "damping: {ratio: 0}\n"
				    "excitation: {omega: 110, forces: [{at: m, amplitude: 50}]}\n";
	static const char base[] = "title: isolator on a moving floor\n"
				   "masses: [{name: m, mass: 20}]\n"
				   "springs: [{name: k, between: [m, ground], stiffness: 8.0e4, damping: 160}]\n"
				   "damping: {ratio: 0}\n"
				   "excitation: {omega: 110, base: {amplitude: 0.002}}\n";
	double wn = sqrt(8.0e4 / 20), z = 160 / (2 * sqrt(8.0e4 * 20)), r = 110 / wn;
	double den = sqrt((1 - r * r) * (1 - r * r) + (2 * z * r) * (2 * z * r));
	for (int k = 0; k < 2; k++) {
		struct vr_analyse_opts o = {0};
		struct vr_run *run = NULL;
		struct vr_diag d = {0};
		const char *y = k ? base : force;
		CHECK(vr_analyse("isolator.yaml", (const unsigned char *)y, strlen(y), &o, &run, &d) == VR_OK, "%s",
		      d.msg);
		const struct vr_elements *el = run ? run->r.elements : NULL;
		CHECK(el && el->n == 1, "one element");
		if (el && !k) {
			CHECK(el->why == VR_TR_DEFINED, "one force: a transmissibility (%d)", (int)el->why);
			CHECK_CLOSE(el->ratio, sqrt(1 + (2 * z * r) * (2 * z * r)) / den, 1e-12, 0,
				    "force transmissibility");
		}
		if (el && k)
			CHECK(el->why == VR_TR_BASE && isnan(el->ratio), "floor motion: no force transmissibility");
		if (el && k)
			CHECK_CLOSE(hypot(el->e[0].rel_re, el->e[0].rel_im) / 0.002, r * r / den, 1e-12, 0,
				    "spring stretch under floor motion");
		vr_run_free(run);
		vr_diag_free(&d);
	}
}

/* The floor's force from a rigid body on two mounts, one force at a lever
 * (bounce and pitch, Rao, Mechanical Vibrations, sec. 5.9): with
 * Z = K - w^2 M + i w C of the body's two DOFs (x, theta), the 2 x 2
 * system solved here by Cramer's rule, F_T = sum_i (k_i + i w c_i)(x + a_i
 * theta) and T = |F_T| / F.  The force's moment F e (N m, on theta) is no
 * force and does not count in F.  Two equal forces in antiphase, and a
 * force with a torque, have no transmissibility. */
static void test_transmissibility_kinds(void)
{
	static const char body[] = "title: body on mounts\n"
				   "bodies: [{name: b, mass: 120, inertia: 30}]\n"
				   "springs:\n"
				   "  - {between: [{body: b, offset: -0.5}, ground], stiffness: 4e4, damping: 300}\n"
				   "  - {between: [{body: b, offset: 0.8}, ground], stiffness: 6e4, damping: 200}\n"
				   "excitation: {omega: 40, forces: [{at: b, amplitude: 1000, offset: 1.2}]}\n";
	double m = 120, J = 30, w = 40, a[2] = {-0.5, 0.8}, k[2] = {4e4, 6e4}, cd[2] = {300, 200}, F = 1000, e = 1.2;
	double complex z11 = -w * w * m, z12 = 0, z22 = -w * w * J;
	for (int i = 0; i < 2; i++) {
		double complex s = CMPLX(k[i], w * cd[i]);
		z11 += s;
		z12 += s * a[i];
		z22 += s * a[i] * a[i];
	}
	double complex det = z11 * z22 - z12 * z12, x = (F * z22 - z12 * F * e) / det,
		       th = (z11 * F * e - z12 * F) / det;
	double complex ft = 0;
	for (int i = 0; i < 2; i++)
		ft += CMPLX(k[i], w * cd[i]) * (x + a[i] * th);
	struct vr_run *run = pipeline_text("body.yaml", body, 0);
	const struct vr_elements *el = run ? run->r.elements : NULL;
	CHECK(el && el->why == VR_TR_DEFINED && el->kind == VR_TRANSLATION, "a force at a lever: defined");
	if (el)
		CHECK_CLOSE(el->ratio, cabs(ft) / F, 1e-12, 0, "body on mounts: |F_T|/|F|");
	vr_run_free(run);

	static const char *const none[] = {
		"title: antiphase\nmasses: [{name: a, mass: 1}, {name: b, mass: 1}]\n"
		"springs: [{between: [a, ground], stiffness: 100}, {between: [b, ground], stiffness: 100},\n"
		"  {between: [a, b], stiffness: 50}]\ndamping: {ratio: 0.05}\n"
		"excitation: {omega: 3, forces: [{at: a, amplitude: 10}, {at: b, amplitude: 10, phase: "
		"3.141592653589793}]}\n",
		"title: force and torque\nbodies: [{name: b, mass: 2, inertia: 1}]\n"
		"springs: [{between: [{body: b, offset: -1}, ground], stiffness: 100},\n"
		"  {between: [{body: b, offset: 1}, ground], stiffness: 100}]\ndamping: {ratio: 0.05}\n"
		"excitation: {omega: 3, forces: [{at: b, amplitude: 10}, {at: b_pitch, amplitude: 4}]}\n",
	};
	const enum vr_tr_why want[] = {VR_TR_PHASES, VR_TR_KINDS};
	for (size_t i = 0; i < 2; i++) {
		run = pipeline_text("none.yaml", none[i], 0);
		el = run ? run->r.elements : NULL;
		CHECK(el && el->why == want[i] && isnan(el->ratio), "case %zu: no transmissibility (%d)", i,
		      el ? (int)el->why : -1);
		vr_run_free(run);
	}
}

/* Modal and Rayleigh damping under floor motion act on the motion relative
 * to the floor.  The isolator with modal ratio z on a floor moving Y gives
 * the textbook's |X/Y| = sqrt((1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2))
 * and lag atan2(2 z r^3, 1 - r^2 + (2 z r)^2) (Rao, Mechanical
 * Vibrations, sec. 3.6.2; r = w/w_n); a 5-storey shear building with
 * Rayleigh damping under ground acceleration a_g gives Chopra's
 * relative-coordinate solution (Dynamics of Structures, sec. 9.4):
 * (K - w^2 M + i w (alpha M + beta K)) u = -M 1 a_g, x = u + 1 y with
 * y = -a_g / w^2, solved here by Gaussian elimination. */
static void test_base_relative_damping(void)
{
	static const char iso[] = "title: isolator, modal damping\n"
				  "masses: [{name: m, mass: 1}]\n"
				  "springs: [{name: mount, between: [m, ground], stiffness: 1600}]\n"
				  "damping: {ratio: 0.1}\n"
				  "excitation: {frequency_hz: 10, base: [{springs: [mount], displacement: 0.001}]}\n";
	struct vr_run *run = pipeline_text("iso.yaml", iso, 0);
	double z = 0.1, r = 2 * M_PI * 10 / 40, q = 2 * z * r;
	if (run) {
		CHECK_CLOSE(run->h->amp[0] / 1e-3, sqrt((1 + q * q) / ((1 - r * r) * (1 - r * r) + q * q)), 1e-12, 0,
			    "isolator |X/Y| with modal damping");
		CHECK_CLOSE(run->h->phase[0], atan2(q * r * r, 1 - r * r + q * q), 1e-12, 0, "isolator lag");
		CHECK(fabs(run->h->amp[0] / 1e-3 - 0.6985) < 5e-5 && fabs(run->h->phase[0] - 2.6263) < 5e-5,
		      "isolator at r = 10 Hz / f_n: 0.6985, lag 2.6263 rad (%.6g, %.6g)", run->h->amp[0] / 1e-3,
		      run->h->phase[0]);
	}
	vr_run_free(run);

	static const char bldg[] =
		"title: five storeys\n"
		"masses: [{name: f1, mass: 2e4}, {name: f2, mass: 2e4}, {name: f3, mass: 2e4},\n"
		"  {name: f4, mass: 2e4}, {name: f5, mass: 1.5e4}]\n"
		"springs: [{name: s1, between: [f1, ground], stiffness: 3e7}, {between: [f1, f2], stiffness: 2.6e7},\n"
		"  {between: [f2, f3], stiffness: 2.2e7}, {between: [f3, f4], stiffness: 1.8e7},\n"
		"  {between: [f4, f5], stiffness: 1.2e7}]\n"
		"damping: {rayleigh: {alpha: 0.45, beta: 0.0021}}\n"
		"excitation: {frequency_hz: 2.3, base: [{springs: [s1], acceleration: 1.5}]}\n";
	run = pipeline_text("bldg.yaml", bldg, 0);
	double m[5] = {2e4, 2e4, 2e4, 2e4, 1.5e4}, k[5] = {3e7, 2.6e7, 2.2e7, 1.8e7, 1.2e7}, w = 2 * M_PI * 2.3;
	double complex A[25] = {0}, b[5];
	for (size_t i = 0; i < 5; i++) {
		double kk = k[i] + (i < 4 ? k[i + 1] : 0);
		for (size_t j = 0; j < 5; j++) {
			double K = i == j ? kk : (j == i + 1 || i == j + 1) ? -k[i > j ? i : j] : 0;
			double M = i == j ? m[i] : 0;
			A[i * 5 + j] = CMPLX(K - w * w * M, w * (0.45 * M + 0.0021 * K));
		}
		b[i] = -m[i] * 1.5; /* a_g = 1.5 sin(w t): phasor 1.5 */
	}
	ref_gauss(5, A, b);
	double worst = 0;
	for (size_t i = 0; run && i < 5; i++) {
		double complex x = b[i] + (-1.5 / (w * w));
		worst = fmax(worst, cabs(CMPLX(run->h->re[i], run->h->im[i]) - x) / cabs(x));
	}
	CHECK(run && worst < 1e-12, "building under ground acceleration: Chopra's relative solution (%.2g)", worst);
	vr_run_free(run);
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

/* The absorbers of the measures (Den Hartog, Mechanical Vibrations,
 * sec. 3.3).  Two masses on springs, forced at the first: the target is
 * the forced mass; Den Hartog's absorber is tuned against the mode nearest
 * the forcing that moves it, with mu = m_a / m_kj and m_kj = 1/phi_jk^2
 * (computed here from the 2 x 2 eigenproblem in closed form), f_a =
 * f_k/(1 + mu), zeta_a = sqrt(3 mu / (8 (1 + mu)^3)); the undamped
 * absorber tuned to the forcing holds the target still: 0, -100 %.  On a
 * model that carries an absorber already (a 1 kg mass on one spring to a
 * 100 kg one), the target is the machine, not the absorber, although the
 * absorber moves most. */
static void test_absorbers(void)
{
	static const char y[] = "title: two masses\n"
				"masses: [{name: a, mass: 10}, {name: b, mass: 4}]\n"
				"springs: [{between: [a, ground], stiffness: 4e4}, {between: [a, b], stiffness: 1e4}]\n"
				"damping: {ratio: 0.02}\n"
				"excitation: {omega: 40, forces: [{at: a, amplitude: 100}]}\n"
				"analysis: {measures: {}}\n";
	struct vr_run *run = pipeline_text("two.yaml", y, 0);
	const struct vr_measures *ms = run ? run->measures : NULL;
	CHECK(ms && ms->target == 0, "the forced mass is the target");
	if (ms) {
		/* K = [5e4 -1e4; -1e4 1e4], M = diag(10, 4): l^2 - (5e3 + 2.5e3) l + (5e4*1e4 - 1e8)/40 = 0 */
		double b = 5e3 + 2.5e3, cc = (5e4 * 1e4 - 1e8) / 40, l1 = (b - sqrt(b * b - 4 * cc)) / 2,
		       l2 = (b + sqrt(b * b - 4 * cc)) / 2;
		size_t km = fabs(log(sqrt(l1) / 40)) < fabs(log(sqrt(l2) / 40)) ? 0 : 1;
		double l = km ? l2 : l1, ra = (5e4 - l * 10) / 1e4; /* x_b / x_a of that mode */
		double mkj = 10 + 4 * ra * ra;			    /* phi normalised: phi_a^2 = 1 / (10 + 4 ra^2) */
		double mu = 0.05 * 10 / mkj, wa = sqrt(l) / (1 + mu);
		CHECK(ms->tva_mode == km, "tuned against mode %zu (%zu)", km + 1, ms->tva_mode + 1);
		CHECK_CLOSE(ms->tva_mode_mass, mkj, 1e-10, 0, "the mode's effective mass 1/phi_jk^2");
		CHECK_CLOSE(ms->tva_mu, mu, 1e-10, 0, "mu = m_a / m_kj");
		CHECK_CLOSE(ms->tva_mass, 0.5, 1e-12, 0, "m_a = 5 % of the target's mass");
		CHECK_CLOSE(ms->tva_k, 0.5 * wa * wa, 1e-10, 0, "f_a = f_k / (1 + mu)");
		CHECK_CLOSE(ms->tva_c / (2 * 0.5 * wa), sqrt(3 * mu / (8 * pow(1 + mu, 3))), 1e-10, 0, "zeta_a");
		CHECK_CLOSE(ms->frahm_k, 0.5 * 40 * 40, 1e-12, 0, "the fixed-frequency absorber tuned to the forcing");
		CHECK(ms->frahm_c == 0, "undamped");
		bool still = false;
		for (size_t i = 0; i < ms->nmeas; i++)
			if (ms->meas[i].kind == VR_MEASURE_FRAHM)
				still = ms->meas[i].amp[0] == 0 && ms->meas[i].target_change == -1;
		CHECK(still, "the tuned undamped absorber holds the target at rest (0, -100 %%)");
	}
	vr_run_free(run);
	static const char z[] = "title: machine with an absorber\n"
				"masses: [{name: machine, mass: 100}, {name: tva, mass: 1}]\n"
				"springs: [{between: [machine, ground], stiffness: 1e6}, {between: [machine, tva], "
				"stiffness: 9.5e3, damping: 8}]\n"
				"excitation: {omega: 98, forces: [{at: machine, amplitude: 100}]}\n"
				"analysis: {measures: {}}\n";
	run = pipeline_text("tva.yaml", z, 0);
	CHECK(run && run->measures && run->h->largest == 1 && run->measures->target == 0,
	      "the absorber moves most, the machine is the target");
	vr_run_free(run);
}

/* A free-free pair of 1 g masses on a 1e12 N/m link with a dashpot,
 * forced with 1 N at 0.001 rad/s: the pair moves as a rigid body,
 * X = F / (2 m (i w)^2) = 5e8 m in antiphase with the force (the elastic
 * mode, 4.5e7 rad/s, adds 1e-12 m).  The direct LU loses -w^2 M (1e-9)
 * under K's 1e12; the modal sum keeps it, and the backward error says the
 * answer is exact for the data though |ZX - F|/|F| is the round-off of
 * forming K X = 1e12 (X_a - X_b). */
static void test_free_pair_slow(void)
{
	static const char y[] = "title: free-free pair\n"
				"masses: [{name: a, mass: 0.001}, {name: b, mass: 0.001}]\n"
				"springs: [{between: [a, b], stiffness: 1e12, damping: 1}]\n"
				"excitation: {omega: 0.001, forces: [{at: a, amplitude: 1}]}\n";
	struct vr_run *run = pipeline_text("pair.yaml", y, 0);
	CHECK(run != NULL, "the pair runs");
	for (size_t j = 0; run && j < 2; j++) {
		CHECK_CLOSE(run->h->amp[j], 1 / (2 * 0.001 * 1e-6), 1e-9, 0, "rigid-body amplitude F / (2 m w^2)");
		CHECK(fabs(fabs(run->h->phase[j]) - M_PI) < 1e-9, "in antiphase with the force (%g)", run->h->phase[j]);
	}
	CHECK(run && run->h->backward < 1e-15, "backward error at round-off (%g)", run ? run->h->backward : -1);
	vr_run_free(run);
}

/* The quarter car (Gillespie, Fundamentals of Vehicle Dynamics, ch. 5): body
 * ms on ks, cs over the wheel mu on the tyre kt to the road y.  Body
 * transmissibility X_s/Y = kt (ks + i w cs) / det Z with
 * Z = [[ks - w^2 ms + i w cs, -(ks + i w cs)], [-(ks + i w cs), ks + kt - w^2 mu + i w cs]].
 * The road given as a displacement, a velocity V = w0 Y (y = V/(i w), a
 * quarter period later) or an acceleration A = w0^2 Y (phase pi: y = A e^{i
 * pi}/(i w)^2 = Y at w0), under every grounded spring or
 * named by the tyre's base entry, drives the same body motion; the sweep
 * holds the given quantity's amplitude, so a velocity-given road is
 * Y(w) = V / w along the frequency response. */
static void test_quarter_car(void)
{
	const double ms = 250, mu = 40, ks = 16e3, cs = 1000, kt = 160e3, w0 = 2 * M_PI * 1.5, Y = 0.01;
	static const char *const road[4] = {"{displacement: 0.01}", "[{springs: [tyre], displacement: 0.01}]",
					    "{velocity: ", "{acceleration: "};
	for (int form = 0; form < 4; form++) {
		char base[200], y[1000];
		snprintf(base, sizeof base, "%s", road[form]);
		if (form >= 2)
			snprintf(base, sizeof base, "%s%.17g%s}", road[form], form == 2 ? Y * w0 : Y * w0 * w0,
				 form == 3 ? ", phase: 3.141592653589793" : "");
		snprintf(y, sizeof y,
			 "title: quarter car\nmasses: [{name: body, mass: %g}, {name: wheel, mass: %g}]\n"
			 "springs:\n  - {name: suspension, between: [body, wheel], stiffness: %g, damping: %g}\n"
			 "  - {name: tyre, between: [wheel, ground], stiffness: %g}\n"
			 "excitation: {frequency_hz: 1.5, base: %s}\n"
			 "analysis: {frequency_response: {from: 0.2, to: 30, points: 40}}\n",
			 ms, mu, ks, cs, kt, base);
		struct vr_run *run = pipeline_text("quarter-car.yaml", y, 0);
		if (!run)
			continue;
		double worst = 0;
		for (size_t p = 0; p <= run->frf->npts; p++) { /* p = npts: the operating point */
			double w = p < run->frf->npts ? run->frf->omega[p] : w0;
			/* the road's displacement phasor: V / (i w), A e^{i pi} / (i w)^2 */
			double complex yw = form < 2 ? Y : form == 2 ? Y * w0 / CMPLX(0, w) : Y * w0 * w0 / (w * w);
			double complex s = CMPLX(ks, w * cs), z11 = ks - w * w * ms + CMPLX(0, w * cs),
				       z22 = ks + kt - w * w * mu + CMPLX(0, w * cs);
			double complex want =
				kt * s * yw / (z11 * z22 - s * s); /* lags are behind sin wt: A e^{-i lag} */
			const struct vr_sweep *sw = run->frf;
			double complex got =
				p < sw->npts ? sw->amp[p * sw->nkeep] * cexp(CMPLX(0, -sw->phase[p * sw->nkeep]))
					     : CMPLX(run->h->re[0], run->h->im[0]);
			worst = fmax(worst, cabs(got - want) / cabs(want));
		}
		CHECK(worst < 1e-10, "quarter car, road %s: body amplitude against the closed form (%.1e)", road[form],
		      worst);
		vr_run_free(run);
	}
}

/* A bounce-pitch car in matrix form (Rao, Mechanical Vibrations, ex. 5.9
 * numbers: m = 1000 kg, J = 810 kg m^2, front axle l1 = 1.0 m ahead of the
 * centre of mass, rear l2 = 1.5 m behind, k1 = 18 kN/m, k2 = 22 kN/m, plus
 * dampers) on a road that reaches the rear wheel later (phase -0.8): each
 * support pushes bounce and pitch with its own vector, and the steady state
 * equals an independent complex solve of (K - w^2 M + i w C) X = sum_s
 * (k_s + i w c_s) Y_s. */
static void test_half_car(void)
{
	const double m = 1000, J = 810, l1 = 1.0, l2 = 1.5, k1 = 18e3, k2 = 22e3, c1 = 1200, c2 = 1500,
		     w = 2 * M_PI * 1.2;
	char y[1500];
	snprintf(y, sizeof y,
		 "title: half car\nmatrices:\n  labels: [bounce, pitch]\n  mass: [%g, %g]\n"
		 "  stiffness: [[%.17g, %.17g], [%.17g, %.17g]]\n  damping: [[%.17g, %.17g], [%.17g, %.17g]]\n"
		 "  ground:\n    - {name: front, stiffness: [%.17g, %.17g], damping: [%.17g, %.17g]}\n"
		 "    - {name: rear, stiffness: [%.17g, %.17g], damping: [%.17g, %.17g]}\n"
		 "excitation:\n  frequency_hz: 1.2\n  base: [{support: front, displacement: 0.01}, "
		 "{support: rear, displacement: 0.01, phase: -0.8}]\n",
		 m, J, k1 + k2, -k1 * l1 + k2 * l2, -k1 * l1 + k2 * l2, k1 * l1 * l1 + k2 * l2 * l2, c1 + c2,
		 -c1 * l1 + c2 * l2, -c1 * l1 + c2 * l2, c1 * l1 * l1 + c2 * l2 * l2, k1, -k1 * l1, c1, -c1 * l1, k2,
		 k2 * l2, c2, c2 * l2);
	struct vr_run *run = pipeline_text("half-car.yaml", y, 0);
	if (!run)
		return;
	double complex Z[4] = {k1 + k2 - w * w * m + CMPLX(0, w * (c1 + c2)),
			       -k1 * l1 + k2 * l2 + CMPLX(0, w * (-c1 * l1 + c2 * l2)), 0,
			       k1 * l1 * l1 + k2 * l2 * l2 - w * w * J + CMPLX(0, w * (c1 * l1 * l1 + c2 * l2 * l2))};
	Z[2] = Z[1];
	double complex yf = 0.01, yr = 0.01 * cexp(CMPLX(0, -0.8));
	double complex F[2] = {CMPLX(k1, w * c1) * yf + CMPLX(k2, w * c2) * yr,
			       CMPLX(-k1 * l1, -w * c1 * l1) * yf + CMPLX(k2 * l2, w * c2 * l2) * yr};
	double complex det = Z[0] * Z[3] - Z[1] * Z[2];
	double complex X[2] = {(Z[3] * F[0] - Z[1] * F[1]) / det, (Z[0] * F[1] - Z[2] * F[0]) / det};
	for (int j = 0; j < 2; j++)
		CHECK(cabs(CMPLX(run->h->re[j], run->h->im[j]) - X[j]) < 1e-12 * cabs(X[j]),
		      "half car, DOF %d: per-support road against the complex solve (%.3g vs %.3g)", j, run->h->amp[j],
		      cabs(X[j]));
	vr_run_free(run);
}

/* Rayleigh damping C = aM + bK (Chopra, Dynamics of Structures, sec.
 * 11.4): the modal ratios are a/(2 w_i) + b w_i/2, and the steady state is
 * the direct solve with that C; fitted to two modes it meets both ratios. */
static void test_rayleigh(void)
{
	static const char model[] =
		"title: chain\nmasses: [{name: a, mass: 2}, {name: b, mass: 1}, {name: c, mass: 3}]\n"
		"springs: [{between: [a, ground], stiffness: 4000}, {between: [a, b], stiffness: "
		"2500}, {between: [b, c], stiffness: 1800}]\n"
		"excitation: {omega: 30, forces: [{at: a, amplitude: 1}, {at: c, amplitude: 0.5}]}\n";
	char y[800];
	const double al = 0.8, be = 2e-4, M[3] = {2, 1, 3};
	snprintf(y, sizeof y, "%sdamping: {rayleigh: {alpha: %g, beta: %g}}\n", model, al, be);
	struct vr_run *run = pipeline_text("rayleigh.yaml", y, 0);
	if (run) {
		const struct vr_modal *m = run->modes;
		for (size_t k = 0; k < 3; k++)
			CHECK(fabs(run->c->zeta[k] / (al / (2 * m->omega[k]) + be * m->omega[k] / 2) - 1) < 1e-14,
			      "Rayleigh ratio of mode %zu", k + 1);
		double K[9] = {6500, -2500, 0, -2500, 4300, -1800, 0, -1800, 1800}, w = 30;
		double complex Z[9], F[3] = {1, 0, 0.5};
		for (int i = 0; i < 9; i++)
			Z[i] = K[i] - (i % 4 == 0 ? w * w * M[i / 4] : 0) +
			       CMPLX(0, w * (be * K[i] + (i % 4 == 0 ? al * M[i / 4] : 0)));
		lapack_int ip[3];
		LAPACKE_zgesv(LAPACK_ROW_MAJOR, 3, 1, (lapack_complex_double *)Z, 3, ip, (lapack_complex_double *)F, 1);
		for (size_t j = 0; j < 3; j++)
			CHECK(cabs(CMPLX(run->h->re[j], run->h->im[j]) - F[j]) < 1e-12 * cabs(F[j]),
			      "Rayleigh steady state of DOF %zu against the direct solve with C = aM + bK", j + 1);
		vr_run_free(run);
	}
	snprintf(y, sizeof y, "%sdamping: {rayleigh: {modes: [3, 1], ratios: [0.05, 0.02]}}\n", model);
	if (!(run = pipeline_text("rayleigh-fit.yaml", y, 0)))
		return;
	CHECK_CLOSE(run->c->zeta[0], 0.02, 1e-13, 0, "fitted Rayleigh meets mode 1's ratio");
	CHECK_CLOSE(run->c->zeta[2], 0.05, 1e-13, 0, "fitted Rayleigh meets mode 3's ratio");
	const struct vr_rayleigh *ry = &run->c->rayleigh;
	CHECK_CLOSE(run->c->zeta[1], ry->alpha / (2 * run->modes->omega[1]) + ry->beta * run->modes->omega[1] / 2,
		    1e-14, 0, "mode 2 between them");
	vr_run_free(run);
}

/* Free vibration from an initial state (Rao, Mechanical Vibrations, sec.
 * 2.6): x(t) = e^{-z wn t} (x0 cos wd t + (v0 + z wn x0)/wd sin wd t) for
 * one DOF, through the whole pipeline of a case without excitation. */
static void test_free_one_dof(void)
{
	static const char y[] =
		"title: free\nmasses: [{name: m, mass: 2}]\nsprings: [{between: [m, ground], stiffness: "
		"800}]\ndamping: {ratio: 0.05}\n"
		"analysis: {transient: {duration: 2, samples: 2001, initial: {displacement: {m: 0.01}, "
		"velocity: {m: -0.5}}}}\n";
	struct vr_run *run = pipeline_text("free.yaml", y, 0);
	if (!run || !run->transient) {
		CHECK(false, "a free vibration without excitation");
		vr_run_free(run);
		return;
	}
	const struct vr_transient *tr = run->transient;
	double wn = 20, z = 0.05, wd = wn * sqrt(1 - z * z), x0 = 0.01, v0 = -0.5, worst = 0;
	for (size_t i = 0; i < tr->samples; i++) {
		double t = 2.0 * (double)i / 2000;
		double x = exp(-z * wn * t) * (x0 * cos(wd * t) + (v0 + z * wn * x0) / wd * sin(wd * t));
		worst = fmax(worst, fabs(tr->x[i] - x));
	}
	CHECK(!tr->forced && !tr->from_rest && worst < 1e-15, "1-DOF free vibration = closed form (%g)", worst);
	vr_run_free(run);
}

/* Three masses from an initial state: the exact solution is the sum of the
 * modes' free vibrations, each from q_k(0) = phi_k^T M x0, q_k'(0) =
 * phi_k^T M v0, with the modes from an independent dsygv; Newmark on the
 * same system agrees to its step. */
static void test_free_three_dof(void)
{
	size_t n = 3;
	double M[9] = {2, 0, 0, 0, 1, 0, 0, 0, 1.5}, K[9] = {3000, -1000, 0, -1000, 2500, -1500, 0, -1500, 1500};
	double zeta[3] = {0.02, 0.02, 0.02}, x0[3] = {0.01, 0, -0.02}, v0[3] = {0, 0.3, 0};
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_transient *ex = NULL, *nm = NULL;
	struct vr_start st = {x0, v0};
	CHECK(vr_modal_solve(n, M, K, &m, &d) == VR_OK, "%s", d.msg);
	CHECK(vr_transient_run(n, M, K, NULL, NULL, m, zeta, NULL, &st, 1.5, 1501, true, NULL, &ex, &d) == VR_OK &&
		      vr_transient_run(n, M, K, NULL, NULL, m, zeta, NULL, &st, 1.5, 1501, false, NULL, &nm, &d) ==
			      VR_OK,
	      "%s", d.msg);
	double A[9], B[9], w2[3];
	memcpy(A, K, sizeof A);
	memcpy(B, M, sizeof B);
	LAPACKE_dsygv(LAPACK_COL_MAJOR, 1, 'V', 'U', 3, A, 3, B, 3, w2); /* columns of A: M-normalised modes */
	double worst = 0, wnm = 0, big = 0;
	for (size_t i = 0; ex && nm && i < ex->samples; i++) {
		double t = 1.5 * (double)i / 1500;
		for (size_t j = 0; j < n; j++) {
			double x = 0;
			for (size_t k = 0; k < n; k++) {
				double wn = sqrt(w2[k]), wd = wn * sqrt(1 - 0.02 * 0.02), q0 = 0, qd = 0;
				for (size_t l = 0; l < n; l++) {
					q0 += A[k * 3 + l] * M[l * 4] * x0[l];
					qd += A[k * 3 + l] * M[l * 4] * v0[l];
				}
				x += A[k * 3 + j] * exp(-0.02 * wn * t) *
				     (q0 * cos(wd * t) + (qd + 0.02 * wn * q0) / wd * sin(wd * t));
			}
			worst = fmax(worst, fabs(ex->x[i * n + j] - x));
			wnm = fmax(wnm, fabs(nm->x[i * n + j] - x));
			big = fmax(big, fabs(x));
		}
	}
	CHECK(worst < 1e-12 * big, "3-DOF free vibration = sum of modal free vibrations (%g of %g)", worst, big);
	CHECK(wnm < 3e-3 * big, "Newmark from the same state (%g of %g)", wnm, big);
	vr_transient_free(ex);
	vr_transient_free(nm);
	vr_modal_free(m);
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

/* The frequency response as the force into the floor: for one mass on an
 * isolator, F_T/F = sqrt((1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2)) (Rao,
 * Mechanical Vibrations, sec. 9.10, force transmissibility) at every
 * frequency. */
static void test_transmitted_force(void)
{
	static const char y[] = "title: isolator\nmasses: [{name: m, mass: 100}]\nsprings: [{between: [m, ground], "
				"stiffness: 1.0e5, damping: 400}]\nexcitation: {frequency_hz: 10, forces: [{at: m, "
				"amplitude: 200}]}\nanalysis: {frequency_response: {from: 0.5, to: 50, points: 60, "
				"quantity: transmitted_force}}\n";
	struct vr_run *run = pipeline_text("isolator.yaml", y, 0);
	const struct vr_sweep *sw = run ? run->frf : NULL;
	CHECK(sw && sw->tf_amp && sw->power == VR_FRF_TRANSMITTED, "a frequency response of the floor force");
	double wn = sqrt(1000.0), z = 400 / (2 * sqrt(1e5 * 100)), worst = 0;
	for (size_t p = 0; sw && sw->tf_amp && p < sw->npts; p++) {
		double r = sw->omega[p] / wn, q = 2 * z * r;
		worst = fmax(worst,
			     fabs(sw->tf_amp[p] / 200 / sqrt((1 + q * q) / ((1 - r * r) * (1 - r * r) + q * q)) - 1));
	}
	CHECK(worst < 1e-12, "force transmissibility against the closed form (%.1e)", worst);
	vr_run_free(run);
}

int main(void)
{
	test_transmitted_force();
	test_orders();
	test_orders_start_up();
	test_study();
	test_amplification_factor();
	test_free_one_dof();
	test_free_three_dof();
	test_rayleigh();
	test_quarter_car();
	test_half_car();
	test_modal_only();
	test_frf_quantity();
	test_complex_modes();
	test_elements();
	test_transmissibility_kinds();
	test_base_relative_damping();
	test_critical_peaks();
	test_free_pair_slow();
	test_absorbers();
	test_unbalance();
	test_sweep_one_dof();
	test_transient_one_dof();
	test_transient_mdof();
	test_den_hartog();
	test_sweep_dashpots();
	test_sensitivity();
	return check_summary("analyses");
}
