/* Physics checks of model/modal/response against closed forms and invariants,
 * without files: plain arrays in, results out. */
#include "cplx.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "format.h"
#include "refsolve.h"
#include "modal.h"
#include "results.h"

static double *zeros(size_t n)
{
	double *p = calloc(n ? n : 1, sizeof *p);
	if (!p)
		abort();
	return p;
}

/* Chain of n masses m joined by springs k; the ends are grounded when fixed. */
static void chain(size_t n, double m, double k, int fixed, double *M, double *K)
{
	for (size_t i = 0; i < n; i++) {
		M[i * n + i] = m;
		if (i + 1 < n) {
			K[i * n + i] += k;
			K[(i + 1) * n + i + 1] += k;
			K[i * n + i + 1] -= k;
			K[(i + 1) * n + i] -= k;
		}
	}
	if (fixed) {
		K[0] += k;
		K[n * n - 1] += k;
	}
}

static void test_one_dof(void)
{
	double M[1] = {2}, K[1] = {800}, zeta[1] = {0.1}, fr[1] = {3}, fi[1] = {0};
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_harmonic *h;
	CHECK(vr_modal_solve(1, M, K, &m, &d) == VR_OK, "1-DOF solve: %s", d.msg);
	CHECK_CLOSE(m->omega[0], 20, 1e-14, 0, "1-DOF omega = sqrt(k/m)");
	CHECK_CLOSE(m->phi[0], 1 / sqrt(2.0), 1e-14, 0, "1-DOF phi = 1/sqrt(m)");
	double w = 30, r = w / 20;
	CHECK(vr_response_harmonic(1, M, K, NULL, m, zeta, fr, fi, w, &h, &d) == VR_OK, "%s", d.msg);
	double amp = 3 / 800.0 / sqrt((1 - r * r) * (1 - r * r) + (2 * 0.1 * r) * (2 * 0.1 * r));
	double lag = atan2(2 * 0.1 * r, 1 - r * r);
	CHECK_CLOSE(h->amp[0], amp, 1e-13, 0, "1-DOF amplitude X = F/k / sqrt((1-r^2)^2+(2 zeta r)^2)");
	CHECK_CLOSE(h->phase[0], lag, 1e-13, 0, "1-DOF lag atan2(2 zeta r, 1-r^2)");
	CHECK_CLOSE(h->modal_phase[0], lag, 1e-13, 0, "1-DOF modal lag");
	/* x(t) = Im(X e^{iwt}) at a few times */
	for (double t = 0; t < 0.5; t += 0.07) {
		double x;
		vr_harmonic_rows_at(h, NULL, 0, t, NULL, 1, &x);
		double complex X = CMPLX(h->re[0], h->im[0]) * cexp(CMPLX(0, w * t));
		CHECK_CLOSE(x, cimag(X), 1e-12, 1e-18, "x(t) = Im(X e^{iwt})");
	}
	vr_harmonic_free(h);
	vr_modal_free(m);
}

static void test_two_dof(void)
{
	/* m1 grounded by k1, m2 hung from m1 by k2: det(K - l M) = 0 is a quadratic */
	double m1 = 3, m2 = 1.5, k1 = 2000, k2 = 700;
	double M[4] = {m1, 0, 0, m2}, K[4] = {k1 + k2, -k2, -k2, k2};
	double a = m1 * m2, b = -(m1 * k2 + m2 * (k1 + k2)), c = k1 * k2;
	double l1 = (-b - sqrt(b * b - 4 * a * c)) / (2 * a), l2 = c / (a * l1);
	struct vr_diag d = {0};
	struct vr_modal *m;
	CHECK(vr_modal_solve(2, M, K, &m, &d) == VR_OK, "%s", d.msg);
	CHECK_CLOSE(m->lambda[0], l1, 1e-13, 0, "2-DOF lambda1");
	CHECK_CLOSE(m->lambda[1], l2, 1e-13, 0, "2-DOF lambda2");
	/* mode ratio x2/x1 = (k1 + k2 - l m1) / k2 */
	for (int k = 0; k < 2; k++) {
		double ratio = (k1 + k2 - m->lambda[k] * m1) / k2;
		CHECK_CLOSE(m->phi[k * 2 + 1] / m->phi[k * 2], ratio, 1e-12, 0, "2-DOF mode ratio");
	}
	vr_modal_free(m);
}

static void test_chains(void)
{
	static const size_t sizes[] = {1, 2, 5, 10, 50, 200};
	for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
		for (int fixed = 0; fixed <= 1; fixed++) {
			size_t n = sizes[s];
			if (!fixed && n == 1)
				continue; /* a lone free mass has no spring at all */
			double mm = 2.5, kk = 4e4, *M = zeros(n * n), *K = zeros(n * n);
			chain(n, mm, kk, fixed, M, K);
			struct vr_diag d = {0};
			struct vr_modal *m;
			CHECK(vr_modal_solve(n, M, K, &m, &d) == VR_OK, "chain %zu: %s", n, d.msg);
			for (size_t k = 0; k < n; k++) {
				double w = fixed ? 2 * sqrt(kk / mm) *
							   sin((double)(k + 1) * M_PI / (2.0 * (double)(n + 1)))
						 : 2 * sqrt(kk / mm) * sin((double)k * M_PI / (2.0 * (double)n));
				CHECK_CLOSE(m->omega[k], w, 1e-10, 1e-9 * sqrt(kk / mm),
					    fixed ? "fixed-fixed chain omega_k" : "free-free chain omega_k");
			}
			CHECK(m->rigid == (fixed ? 0u : 1u), "chain n=%zu fixed=%d: %zu rigid modes", n, fixed,
			      m->rigid);
			CHECK(m->orthonormality < 1e-12, "chain orthonormality %g", m->orthonormality);
			CHECK(m->residual < 1e-13, "chain residual %g", m->residual);
			vr_modal_free(m);
			free(M);
			free(K);
		}
	}
}

/* Eigenvalues far below the largest are rigid-body modes only as far as K
 * is singular.  K = diag(9e-16, 1e4) on unit masses is positive definite:
 * omega = 3e-8 and 100 rad/s exactly.  Masses 1e12 apart put lambda1
 * 2e-16 below lambda2 with a well-conditioned K: the lowest root of
 * det(K - lambda M) = 0 comes from the quadratic's product of roots,
 * lambda1 = det K / (det M lambda2), free of cancellation.  A free pair beside the soft mount is one rigid mode that
 * the solve cannot tell from the soft one: both rigid, and said. */
static void test_soft_modes(void)
{
	struct vr_diag d = {0};
	struct vr_modal *m;
	double M1[4] = {1, 0, 0, 1}, K1[4] = {9e-16, 0, 0, 1e4};
	CHECK(vr_modal_solve(2, M1, K1, &m, &d) == VR_OK, "%s", d.msg);
	CHECK(m->rigid == 0 && d.nwarn == 0, "soft mount: %zu rigid, %zu warnings", m->rigid, d.nwarn);
	CHECK_CLOSE(m->omega[0], 3e-8, 1e-14, 0, "soft mount omega1");
	CHECK_CLOSE(m->omega[1], 100, 1e-14, 0, "soft mount omega2");
	vr_modal_free(m);

	/* graded masses, not a soft K: M = [1e12 1; 1 1] (consistent, so the
	 * Cholesky path), K = [2 -1; -1 1e4]; every coefficient of det(K - l M)
	 * is exact in binary */
	double M2[4] = {1e12, 1, 1, 1}, K2[4] = {2, -1, -1, 1e4};
	double a = 1e12 - 1, b = -(1e16 + 4), c = 2e4 - 1;
	double l2 = (-b + sqrt(b * b - 4 * a * c)) / (2 * a), l1 = c / (a * l2);
	CHECK(vr_modal_solve(2, M2, K2, &m, &d) == VR_OK, "%s", d.msg);
	CHECK(m->rigid == 0, "graded masses: %zu rigid", m->rigid);
	CHECK_CLOSE(m->lambda[0], l1, 1e-12, 0, "graded masses lambda1");
	CHECK_CLOSE(m->lambda[1], l2, 1e-12, 0, "graded masses lambda2");
	CHECK(m->orthonormality < 1e-12 && m->residual < 1e-12, "graded masses checks %g %g", m->orthonormality,
	      m->residual);
	vr_modal_free(m);

	double M3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, K3[9] = {1e4, -1e4, 0, -1e4, 1e4, 0, 0, 0, 9e-16};
	CHECK(vr_modal_solve(3, M3, K3, &m, &d) == VR_OK, "%s", d.msg);
	CHECK(m->rigid == 2 && d.nwarn == 1 &&
		      strstr(d.warn[0].msg, "mode 2 has a frequency within roundoff of the 1 rigid-body mode and is "
					    "taken as rigid too"),
	      "free pair beside a soft mount: %zu rigid, %zu warnings", m->rigid, d.nwarn);
	vr_modal_free(m);
	vr_diag_free(&d);
}

static unsigned long long rng = 88172645463325252ull;
static double uniform(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return (double)(rng >> 11) / 9007199254740992.0;
}

/* A = B B^T + shift I: symmetric positive definite with spread eigenvalues */
static void random_spd(size_t n, double shift, double *A)
{
	double *B = zeros(n * n);
	for (size_t i = 0; i < n * n; i++)
		B[i] = uniform() - 0.5;
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++) {
			double s = 0;
			for (size_t k = 0; k < n; k++)
				s += B[i * n + k] * B[j * n + k];
			A[i * n + j] = s + (i == j ? shift : 0);
		}
	free(B);
}

static void test_random_spd(void)
{
	static const size_t sizes[] = {3, 8, 30, 90};
	for (size_t s = 0; s < 4; s++) {
		size_t n = sizes[s];
		double *M = zeros(n * n), *K = zeros(n * n);
		random_spd(n, 1.0, M);
		random_spd(n, 0.1, K);
		struct vr_diag d = {0};
		struct vr_modal *m;
		CHECK(vr_modal_solve(n, M, K, &m, &d) == VR_OK, "random %zu: %s", n, d.msg);
		double orth = 0, res = 0, kn = 0;
		for (size_t i = 0; i < n * n; i++)
			kn = fmax(kn, fabs(K[i]));
		for (size_t a = 0; a < n; a++) {
			const double *pa = m->phi + a * n;
			CHECK(a == 0 || m->lambda[a] >= m->lambda[a - 1], "ascending");
			/* largest component positive */
			size_t big = 0;
			for (size_t i = 1; i < n; i++)
				if (fabs(pa[i]) > fabs(pa[big]))
					big = i;
			CHECK(pa[big] > 0, "sign convention: largest component positive");
			for (size_t b = 0; b < n; b++) {
				const double *pb = m->phi + b * n;
				double g = 0;
				for (size_t i = 0; i < n; i++)
					for (size_t j = 0; j < n; j++)
						g += pa[i] * M[i * n + j] * pb[j];
				orth = fmax(orth, fabs(g - (a == b)));
			}
			for (size_t i = 0; i < n; i++) {
				double kp = 0, mp = 0;
				for (size_t j = 0; j < n; j++) {
					kp += K[i * n + j] * pa[j];
					mp += M[i * n + j] * pa[j];
				}
				res = fmax(res, fabs(kp - m->lambda[a] * mp) / (kn * (1 + m->lambda[a])));
			}
		}
		CHECK(orth < 1e-11, "random SPD n=%zu: Phi^T M Phi = I to %g", n, orth);
		CHECK(res < 1e-11, "random SPD n=%zu: K phi = w^2 M phi to %g", n, res);
		CHECK(m->orthonormality < 1e-11 && fabs(m->orthonormality - orth) < 1e-11,
		      "reported orthonormality %g agrees with %g", m->orthonormality, orth);
		vr_modal_free(m);
		free(M);
		free(K);
	}
}

/* Proportional damping (modal ratios, or Rayleigh physical C = aM + bK): the
 * modal superposition equals the direct solve.  Non-proportional: it differs. */
static void test_superposition(void)
{
	size_t n = 7;
	double *M = zeros(n * n), *K = zeros(n * n), *C = zeros(n * n), *zeta = zeros(n), *fr = zeros(n),
	       *fi = zeros(n);
	chain(n, 1, 1, 1, M, K);
	for (size_t i = 0; i < n; i++) {
		M[i * n + i] = 1 + 0.3 * (double)i;
		K[i * n + i] *= 1e4;
		for (size_t j = 0; j < n; j++)
			if (i != j)
				K[i * n + j] *= 1e4;
		zeta[i] = 0.02 + 0.01 * (double)i;
		fr[i] = (double)i - 2;
		fi[i] = 0.5 * (double)(i % 3);
	}
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_harmonic *h;
	CHECK(vr_modal_solve(n, M, K, &m, &d) == VR_OK, "%s", d.msg);
	for (double w = 5; w < 300; w *= 1.7) {
		CHECK(vr_response_harmonic(n, M, K, NULL, m, zeta, fr, fi, w, &h, &d) == VR_OK, "%s", d.msg);
		CHECK(h->modal_difference < 1e-11, "modal ratios: superposition = direct at w=%g (%g)", w,
		      h->modal_difference);
		vr_harmonic_free(h);
	}
	double *none = zeros(n);
	for (size_t i = 0; i < n * n; i++)
		C[i] = 0.01 * M[i] + 2e-4 * K[i];
	CHECK(vr_response_harmonic(n, M, K, C, m, none, fr, fi, 80, &h, &d) == VR_OK, "%s", d.msg);
	CHECK(h->modal_difference < 1e-11, "Rayleigh damping: superposition = direct (%g)", h->modal_difference);
	/* the direct solve agrees with an independent complex Gaussian elimination */
	{
		double complex A[49], b[7];
		for (size_t i = 0; i < n; i++) {
			b[i] = CMPLX(fr[i], fi[i]);
			for (size_t j = 0; j < n; j++)
				A[i * n + j] = CMPLX(K[i * n + j] - 6400 * M[i * n + j], 80 * C[i * n + j]);
		}
		ref_gauss(n, A, b);
		for (size_t i = 0; i < n; i++) {
			CHECK_CLOSE(h->re[i], creal(b[i]), 1e-9, 1e-15, "direct solve re vs elimination");
			CHECK_CLOSE(h->im[i], cimag(b[i]), 1e-9, 1e-15, "direct solve im vs elimination");
		}
	}
	vr_harmonic_free(h);
	memset(C, 0, n * n * sizeof *C);
	C[0] = 40; /* one dashpot at mass 1 to ground: not proportional */
	CHECK(vr_response_harmonic(n, M, K, C, m, none, fr, fi, 80, &h, &d) == VR_OK, "%s", d.msg);
	CHECK(h->modal_difference > 1e-3, "non-proportional damping: difference reported (%g)", h->modal_difference);
	vr_harmonic_free(h);
	vr_modal_free(m);
	free(none);
	free(M);
	free(K);
	free(C);
	free(zeta);
	free(fr);
	free(fi);
}

static void test_paper(void)
{
	/* The paper's printed M and K (K x 1e5) */
	static const double k[36] = {2,	 0,  0,	 -2, 0,	 0,  0, 1, 0, -1, 0, 0, 0, 0, 1, -1, 0, 0,
				     -2, -1, -1, 20, -5, -5, 0, 0, 0, -5, 8, 0, 0, 0, 0, -5, 0, 8};
	static const double mass[6] = {50, 25, 25, 100, 200, 200};
	static const double printed[6] = {41.8694, 63.2456, 63.2456, 63.2456, 63.2456, 149.1541};
	double M[36] = {0}, K[36], zeta[6], fr[6] = {50, 0, 0, 0, 20, 20}, fi[6] = {0};
	for (int i = 0; i < 36; i++)
		K[i] = k[i] * 1e5;
	for (int i = 0; i < 6; i++) {
		M[i * 7] = mass[i];
		zeta[i] = 0.05;
	}
	struct vr_diag d = {0};
	struct vr_modal *m;
	struct vr_harmonic *h;
	CHECK(vr_modal_solve(6, M, K, &m, &d) == VR_OK, "%s", d.msg);
	for (int i = 0; i < 6; i++)
		CHECK_CLOSE(m->omega[i], printed[i], 1e-6, 0, "paper natural frequency (4 decimals)");
	CHECK(m->group[1] == 1 && m->group[4] == 1 && m->group[5] == 5 && m->group[0] == 0,
	      "paper: modes 2-5 form one degenerate group");
	CHECK(vr_modal_group_size(m, 1) == 4, "group of 4");
	/* the degenerate group gets the canonical basis: each mode is the projection
	 * of the next DOF, M-orthonormalised, so it is zero at the DOFs before it */
	for (int md = 1; md < 5; md++)
		for (int i = 0; i < md - 1; i++)
			CHECK(m->phi[md * 6 + i] == 0, "canonical mode %d is zero at DOF %d (%g)", md + 1, i + 1,
			      m->phi[md * 6 + i]);
	CHECK_CLOSE(m->phi[4 * 6 + 4], 0.05, 1e-14, 0, "mode 5: the legs in antiphase, 1/sqrt(400)");
	CHECK_CLOSE(m->phi[4 * 6 + 5], -0.05, 1e-14, 0, "mode 5: the other leg");
	CHECK(m->orthonormality < 1e-14, "still M-orthonormal (%g)", m->orthonormality);
	CHECK(m->residual < 1e-14, "still eigenvectors (%g)", m->residual);
	/* 63.2456 = sqrt(k1/m1) = sqrt(k2/m2) = sqrt((k4+k6)/m5): four decoupled oscillators */
	CHECK_CLOSE(m->omega[1], sqrt(4000.0), 1e-13, 0, "degenerate omega = sqrt(4000)");
	double w = 2 * M_PI * 1750 / 60;
	CHECK(vr_response_harmonic(6, M, K, NULL, m, zeta, fr, fi, w, &h, &d) == VR_OK, "%s", d.msg);
	CHECK_CLOSE(fabs(h->modal_force[0]), 4.4209, 5e-5, 0, "paper Q1");
	CHECK_CLOSE(fabs(h->modal_force[5]), 1.5514, 5e-5, 0, "paper Q6");
	double g = 0;
	for (int i = 1; i < 5; i++)
		g += h->modal_force[i] * h->modal_force[i];
	double pg = sqrt(5.2983 * 5.2983 + 0.04784 * 0.04784 + 1.8270 * 1.8270 + 0.6403 * 0.6403);
	/* the paper computed Q from mode shapes printed to 2-3 digits: 0.5 % */
	CHECK_CLOSE(sqrt(g), pg, 5e-3, 0, "paper: |Q2..Q5| group invariant");
	CHECK_CLOSE(fabs(h->modal_amp[5]), 1.3302e-4, 1e-4, 0, "paper q6 (printed truncated)");
	CHECK(h->modal_difference < 1e-12, "paper: superposition = direct (%g)", h->modal_difference);
	CHECK(h->largest == 0, "paper: head stock vibrates most");
	vr_harmonic_free(h);
	vr_modal_free(m);
}

static void test_errors(void)
{
	struct vr_diag d = {0};
	struct vr_modal *m = NULL;
	struct vr_harmonic *h = NULL;
	double M[4] = {1, 0, 0, 1}, K[4] = {1, 2, 2, 1}; /* eigenvalues 3 and -1 */
	CHECK(vr_modal_solve(2, M, K, &m, &d) == VR_E_DATA && !m, "indefinite K refused");
	CHECK(strstr(d.msg, "not positive semidefinite") != NULL, "message: %s", d.msg);
	struct vr_diag d2 = {0};
	double Mb[4] = {1, 0, 0, -1}, Kb[4] = {1, 0, 0, 1};
	CHECK(vr_modal_solve(2, Mb, Kb, &m, &d2) == VR_E_DATA && !m, "indefinite M refused");
	CHECK(strstr(d2.msg, "mass matrix is not positive definite") != NULL, "message: %s", d2.msg);
	struct vr_diag d3 = {0};
	double M1[1] = {1}, K1[1] = {1e4}, z[1] = {0}, f[1] = {1}, f0[1] = {0};
	CHECK(vr_modal_solve(1, M1, K1, &m, &d3) == VR_OK, "%s", d3.msg);
	CHECK(vr_response_harmonic(1, M1, K1, NULL, m, z, f, f0, 100, &h, &d3) == VR_E_DATA && !h,
	      "undamped resonance refused");
	CHECK(strstr(d3.msg, "unbounded") != NULL, "message: %s", d3.msg);
	vr_modal_free(m);
	/* the first error is kept */
	struct vr_diag d4 = {0};
	vr_fail(&d4, VR_E_DATA, "a", 1, 2, "first");
	vr_fail(&d4, VR_E_IO, "b", 3, 4, "second");
	CHECK(d4.status == VR_E_DATA && !strcmp(d4.msg, "first") && d4.line == 1, "first error kept");
	CHECK(!d4.hint[0], "no hint without a closing '(expected ...)': '%s'", d4.hint);
	/* the hint: what was expected, the closing balanced parentheses */
	struct vr_diag d5 = {0};
	vr_fail(&d5, VR_E_DATA, "c", 1, 1, "mass %s is negative (expected a mass (in kg) above 0)", "-2 kg");
	CHECK(!strcmp(d5.hint, "expected a mass (in kg) above 0"), "hint '%s'", d5.hint);
	char *line = vr_diag_line(true, d5.file, d5.line, d5.col, "error", d5.msg, d5.hint);
	CHECK(line && strstr(line, "\"message\": \"mass -2 kg is negative\", \"hint\": \"expected a mass (in kg) "
				   "above 0\"}"),
	      "JSON line: %s", line ? line : "(none)");
	free(line);
	/* a message longer than the diag ends in an ellipsis on a whole character */
	struct vr_diag d6 = {0};
	char big[3000];
	memset(big, 'x', sizeof big - 1);
	big[sizeof big - 1] = 0;
	memcpy(big + sizeof d6.msg - 5, "\u00b5", 2); /* a µ where the cut falls */
	vr_fail(&d6, VR_E_DATA, big, 1, 1, "%s", big);
	size_t n = strlen(d6.msg);
	CHECK(n < sizeof d6.msg && n >= 3 && !strcmp(d6.msg + n - 3, "\u2026"), "cut message ends '%s'",
	      d6.msg + (n > 8 ? n - 8 : 0));
	CHECK(vr_format_utf8_len(d6.msg + n - 3) == 3, "the ellipsis is whole UTF-8");
	CHECK(vr_exit_code(VR_E_DATA) == 65 && vr_exit_code(VR_E_CANTCREAT) == 73 && vr_exit_code(VR_E_NOINPUT) == 66 &&
		      vr_exit_code(VR_E_USAGE) == 64 && vr_exit_code(VR_E_IO) == 74 &&
		      vr_exit_code(VR_E_INTERNAL) == 70,
	      "sysexits codes");
}

/* A sinusoid along a long evenly sampled trace (the response figures' 10^6
 * samples): the rotation that advances sin and cos against libm at every
 * instant, over 2 x 10^5 samples and about 9000 periods, with a start
 * that is not a sample of the period and a partial last block. */
static void test_sinusoid(void)
{
	size_t ns = 200001;
	double w = 2 * M_PI * 37.3, t0 = -0.137, dt = 1.2e-6 * 1.0000001, a = 3e-4, b = -1.7e-4, worst = 0;
	double *y = zeros(ns);
	for (size_t i = 0; i < ns; i++)
		y[i] = a / 2; /* it adds to what is there */
	vr_sinusoid_add(w, a, b, t0, dt, ns, y);
	for (size_t i = 0; i < ns; i++) {
		double t = t0 + (double)i * dt;
		worst = fmax(worst, fabs(y[i] - a / 2 - (a * sin(w * t) + b * cos(w * t))));
	}
	CHECK(worst < 1e-14 * hypot(a, b) + 1e-16, "rotation against libm: %g of the amplitude", worst / hypot(a, b));
	free(y);
}

static void test_wrap(void)
{
	static const struct {
		double in, out;
	} t[] = {{0, 0}, {M_PI, M_PI}, {-M_PI, M_PI}, {3 * M_PI, M_PI}, {-0.5, -0.5}, {7, 7 - 2 * M_PI}};
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
		CHECK_CLOSE(vr_wrap_pi(t[i].in), t[i].out, 1e-12, 1e-15, "wrap into (-pi, pi]");
}

int main(void)
{
	test_one_dof();
	test_two_dof();
	test_chains();
	test_soft_modes();
	test_random_spd();
	test_superposition();
	test_paper();
	test_errors();
	test_wrap();
	test_sinusoid();
	return check_summary("numerics");
}
