/* The design measures and free vibration, against closed forms and
 * independent solves: absorbers (Den Hartog, Frahm), sensitivities against
 * finite differences, free decay from an initial state. */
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

int main(void)
{
	test_den_hartog();
	test_sensitivity();
	test_absorbers();
	test_free_one_dof();
	test_free_three_dof();
	test_free_pair_slow();
	return check_summary("measures");
}
