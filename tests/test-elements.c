/* Forces on the supports and on the elements, against closed forms and
 * independent solves: transmitted force and transmissibility, floor motion
 * with modal and Rayleigh damping, unbalance, a quarter and a half car. */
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

int main(void)
{
	test_elements();
	test_transmissibility_kinds();
	test_base_relative_damping();
	test_transmitted_force();
	test_unbalance();
	test_quarter_car();
	test_half_car();
	test_rayleigh();
	return check_summary("elements");
}
