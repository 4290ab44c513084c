/* Values with units (udunits2) and DOF kinds: conversions against the
 * exact definitions of the US customary units, cases written with units
 * against the same cases in SI, and a torsional shaft against its closed
 * form. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analyse.h"
#include "check.h"
#include "units.h"

/* 1 in = 0.0254 m and 1 lbf = 4.4482216152605 N exactly (NIST SP 811,
 * appendix B); a kip is 1000 lbf. */
#define IN  0.0254
#define LBF 4.4482216152605

static void test_conversions(void)
{
	static const struct {
		const char *text;
		enum vr_dim dim;
		double si;
	} t[] = {
		{"1 kip s2/in", VR_DIM_MASS, 1000 * LBF / IN},
		{"3000/9.81 kg", VR_DIM_MASS, 3000 / 9.81},
		{"2e5 N/m", VR_DIM_STIFFNESS, 2e5},
		{"600 kip/in", VR_DIM_STIFFNESS, 600 * 1000 * LBF / IN},
		{"1750 rpm", VR_DIM_FREQUENCY, 1750 * 2 * M_PI / 60},
		{"29.2 Hz", VR_DIM_FREQUENCY, 29.2 * 2 * M_PI},
		{"183 rad/s", VR_DIM_FREQUENCY, 183},
		/* cycles against radians by what the unit is built of: 1/s counts
		 * cycles as Hz does, a cycle is 2 pi rad, rad/min is radians */
		{"4 1/s", VR_DIM_FREQUENCY, 4 * 2 * M_PI},
		{"3 cycle/s", VR_DIM_FREQUENCY, 3 * 2 * M_PI},
		{"120 rad/min", VR_DIM_FREQUENCY, 2},
		{"0.5 in", VR_DIM_LENGTH, 0.5 * IN},
		{"12 N m/rad", VR_DIM_RSTIFFNESS, 12},
		{"5 kg m2", VR_DIM_INERTIA, 5},
		{"3 lbf", VR_DIM_FORCE, 3 * LBF},
		{"20 ms", VR_DIM_TIME, 0.02},
		{"90 arc_degree", VR_DIM_ANGLE, M_PI / 2},
		/* zero of a unit (udunits2 cannot scale by 0), a power written out */
		{"0 N s/m", VR_DIM_DAMPING, 0},
		{"0.0 rad", VR_DIM_ANGLE, 0},
		{"1000 N m^-1 s^0", VR_DIM_STIFFNESS, 1000},
		{"5 kg m^2", VR_DIM_INERTIA, 5},
	};
	struct vr_units *u = NULL;
	for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
		double v = 0;
		const char *given = NULL;
		bool bare = true;
		enum vr_units_why w = vr_units_value(&u, t[i].text, t[i].dim, &v, &given, &bare);
		CHECK(w == VR_UNITS_OK && !bare, "'%s' read (%d)", t[i].text, (int)w);
		CHECK_CLOSE(v, t[i].si, 1e-14, 0, t[i].text);
	}
	double v = 0;
	const char *given = NULL;
	bool bare = false;
	/* udunits2 wraps an exponent at 2^32: refused before it reads one */
	static const char *const wrapped[] = {"1 kg m^4294967296", "1 kg m4294967296", "2 s^-100", "3 N m-0100"};
	for (size_t i = 0; i < sizeof wrapped / sizeof wrapped[0]; i++)
		CHECK(vr_units_value(&u, wrapped[i], VR_DIM_MASS, &v, &given, &bare) == VR_UNITS_POWER,
		      "'%s' refused for its power", wrapped[i]);
	CHECK(vr_units_value(&u, "1e308 Gg", VR_DIM_MASS, &v, &given, &bare) == VR_UNITS_NOT_FINITE,
	      "a value overflowing in SI is not finite, not a unit with an offset");
	CHECK(vr_units_value(&u, "1e300 g", VR_DIM_MASS, &v, &given, &bare) == VR_UNITS_OK && v == 1e297,
	      "a number's own exponent is not a unit's power (%g)", v);
	CHECK(vr_units_value(&u, "3000/9.81", VR_DIM_MASS, &v, &given, &bare) == VR_UNITS_OK && bare &&
		      v == 3000 / 9.81,
	      "a bare expression is a number (%g)", v);
	CHECK(vr_units_value(&u, "2e5 N", VR_DIM_STIFFNESS, &v, &given, &bare) == VR_UNITS_DIMENSION && given &&
		      !strcmp(given, "a force"),
	      "a force is not a stiffness, and is named (%s)", given ? given : "none");
	CHECK(vr_units_value(&u, "2 kgg", VR_DIM_MASS, &v, &given, &bare) == VR_UNITS_SYNTAX, "an unknown unit");
	CHECK(vr_units_value(&u, "2 rad", VR_DIM_MASS, &v, &given, &bare) == VR_UNITS_DIMENSION,
	      "an angle is not a mass though radians are dimensionless");
	vr_units_free(u);
}

static struct vr_run *run_text(const char *name, const char *y)
{
	struct vr_analyse_opts o = {0};
	struct vr_run *run = NULL;
	struct vr_diag d = {0};
	CHECK(vr_analyse(name, (const unsigned char *)y, strlen(y), &o, &run, &d) == VR_OK, "%s: %s", name, d.msg);
	vr_diag_free(&d);
	return run;
}

/* A three-storey shear frame in kip-inch (the proportions of Clough &
 * Penzien's examples): m = 1.0, 1.5, 2.0 kip s2/in, k = 600, 1200, 1800
 * kip/in.  Written with units it equals the same frame in SI to 1e-12, and
 * each omega^2 is a root of the characteristic polynomial worked in
 * kip-inch: det(K - w^2 M) = 0. */
static void test_kip_inch(void)
{
	static const char kips[] =
		"title: frame\nmasses: [{name: roof, mass: 1.0 kip s2/in}, {name: f2, mass: 1.5 kip s2/in}, {name: f1, "
		"mass: 2.0 kip s2/in}]\nsprings: [{between: [roof, f2], stiffness: 600 kip/in}, {between: [f2, f1], "
		"stiffness: 1200 kip/in}, {between: [f1, ground], stiffness: 1800 kip/in}]\ndamping: {ratio: 0.05}\n"
		"excitation: {speed: 2 Hz, forces: [{at: roof, amplitude: 10 kip}]}\n";
	char si[1000];
	double m = 1000 * LBF / IN, k = 1000 * LBF / IN;
	snprintf(si, sizeof si,
		 "title: frame\nmasses: [{name: roof, mass: %.17g}, {name: f2, mass: %.17g}, {name: f1, mass: %.17g}]\n"
		 "springs: [{between: [roof, f2], stiffness: %.17g}, {between: [f2, f1], stiffness: %.17g}, "
		 "{between: [f1, ground], stiffness: %.17g}]\ndamping: {ratio: 0.05}\nexcitation: {frequency_hz: 2, "
		 "forces: [{at: roof, amplitude: %.17g}]}\n",
		 m, 1.5 * m, 2 * m, 600 * k, 1200 * k, 1800 * k, 1000 * 10 * LBF);
	struct vr_run *a = run_text("kips.yaml", kips), *b = run_text("si.yaml", si);
	for (size_t i = 0; a && b && i < 3; i++) {
		CHECK_CLOSE(a->modes->omega[i], b->modes->omega[i], 1e-12, 0, "a mode: kip-inch = SI");
		/* tridiagonal determinant, kip and inch: k1 = 600 (roof-f2), k2 = 1200, k3 = 1800 */
		double l = a->modes->omega[i] * a->modes->omega[i], d1 = 600 - l, d2 = 1800 - 1.5 * l,
		       d3 = 3000 - 2 * l, det = d1 * (d2 * d3 - 1200.0 * 1200) - 600.0 * 600 * d3;
		CHECK(fabs(det) < 1e-9 * 600 * 1800 * 3000, "mode %zu: det(K - w^2 M) = %g (kip/in)^3", i + 1, det);
		CHECK_CLOSE(a->h->amp[i], b->h->amp[i], 1e-12, 0, "a storey's amplitude: kip-inch = SI");
	}
	CHECK(a && fabs(a->c->omega - 4 * M_PI) < 1e-12, "speed '2 Hz' is 4 pi rad/s");
	vr_run_free(a);
	vr_run_free(b);
}

/* A free-free shaft of discs J, 2J, J on two shafts kt: omega = 0,
 * sqrt(kt/J), sqrt(2 kt/J) (the antisymmetric and symmetric modes). */
static void test_torsional_shaft(void)
{
	static const char y[] =
		"title: shaft\nmasses: [{name: d1, kind: rotation, mass: 0.2 kg m2}, {name: d2, kind: rotation, mass: "
		"0.4 kg m2}, {name: d3, kind: rotation, mass: 0.2 kg m2}]\nsprings: [{between: [d1, d2], stiffness: "
		"5000 N m/rad}, {between: [d2, d3], stiffness: 5000 N m/rad}]\n";
	struct vr_run *r = run_text("shaft.yaml", y);
	if (!r)
		return;
	double J = 0.2, kt = 5000;
	CHECK(fabs(r->modes->omega[0]) < 1e-6, "a rigid-body rotation (%g)", r->modes->omega[0]);
	CHECK_CLOSE(r->modes->omega[1], sqrt(kt / J), 1e-12, 0, "sqrt(kt/J)");
	CHECK_CLOSE(r->modes->omega[2], sqrt(2 * kt / J), 1e-12, 0, "sqrt(2 kt/J)");
	for (size_t j = 0; j < 3; j++)
		CHECK(r->c->kind[j] == VR_ROTATION, "disc %zu is a rotation", j + 1);
	vr_run_free(r);
}

/* The bounce-pitch car of Rao, Mechanical Vibrations, example 5.9 (m =
 * 1000 kg, J = 810 kg m2, front axle 1.0 m ahead of the centre, rear 1.5 m
 * behind, k1 = 18 kN/m, k2 = 22 kN/m, with dampers) written as a rigid body
 * on two levered springs equals the same car written as matrices, road
 * inputs per axle included, to 1e-12: frequencies, modes, steady state. */
static void test_half_car_body(void)
{
	static const char body[] =
		"title: car\nbodies: [{name: car, mass: 1000, inertia: 810}]\nsprings: [{name: front, between: [{body: "
		"car, offset: -1.0}, ground], stiffness: 18000, damping: 1200}, {name: rear, between: [ground, {body: "
		"car, offset: 1.5}], stiffness: 22000, damping: 1500}]\nexcitation: {frequency_hz: 1.2, base: "
		"[{springs: [front], displacement: 0.01}, {springs: [rear], displacement: 0.01, phase: -0.8}], "
		"forces: [{at: car, offset: 2.0, amplitude: 300}]}\n";
	static const char matrices[] =
		"title: car\nmatrices:\n  kinds: [translation, rotation]\n  mass: [1000, 810]\n  stiffness: [[40000, "
		"15000], [15000, 67500]]\n  damping: [[2700, 1050], [1050, 4575]]\n  ground: [{name: front, stiffness: "
		"[18000, -18000], damping: [1200, -1200]}, {name: rear, stiffness: [22000, 33000], damping: [1500, "
		"2250]}]\nexcitation: {frequency_hz: 1.2, base: [{support: front, displacement: 0.01}, {support: "
		"rear, displacement: 0.01, phase: -0.8}], forces: [{at: x1, amplitude: 300}, {at: x2, amplitude: "
		"600}]}\n";
	struct vr_run *a = run_text("body.yaml", body), *b = run_text("matrices.yaml", matrices);
	if (!a || !b)
		goto done;
	CHECK(a->c->n == 2 && a->c->kind[0] == VR_TRANSLATION && a->c->kind[1] == VR_ROTATION &&
		      !strcmp(a->c->names[1], "car_pitch"),
	      "a body is a translation and its pitch");
	for (size_t i = 0; i < 4; i++)
		CHECK_CLOSE(a->model->K[i], b->model->K[i], 1e-12, 0, "K: body = matrices");
	for (size_t k = 0; k < 2; k++) {
		CHECK_CLOSE(a->modes->omega[k], b->modes->omega[k], 1e-12, 0, "omega: body = matrices");
		for (size_t j = 0; j < 2; j++)
			CHECK_CLOSE(a->modes->phi[k * 2 + j], b->modes->phi[k * 2 + j], 1e-12, 1e-15,
				    "mode shape: body = matrices");
	}
	for (size_t j = 0; j < 2; j++) {
		CHECK_CLOSE(a->h->re[j], b->h->re[j], 1e-12, 0, "response (re): body = matrices");
		CHECK_CLOSE(a->h->im[j], b->h->im[j], 1e-12, 0, "response (im): body = matrices");
	}
done:
	vr_run_free(a);
	vr_run_free(b);
}

/* A unit written into a buffer too small for it ends at a whole
 * character: N·m ("·" is two bytes) into 3 bytes is "N", never "N" and
 * the first byte of "·" (which is no UTF-8, and Pango drops the text
 * around it); into 4 it is "N·". */
static void test_unit_cut(void)
{
	struct vr_units_shown u;
	vr_units_shown_si(&u);
	char buf[3], buf4[4];
	vr_units_pick(&u, VR_DIM_TORQUE, 1, buf, sizeof buf);
	CHECK(!strcmp(buf, "N"), "N·m cut at a whole character ('%s')", buf);
	vr_units_pick(&u, VR_DIM_TORQUE, 1, buf4, sizeof buf4);
	CHECK(!strcmp(buf4, "N·"), "N·m cut after a whole character ('%s')", buf4);
	char wide[VR_UNIT_NAME + 8];
	vr_units_pick(&u, VR_DIM_TORQUE, 1, wide, sizeof wide);
	CHECK(!strcmp(wide, "N·m"), "N·m whole where it fits ('%s')", wide);
}

int main(void)
{
	test_unit_cut();
	test_conversions();
	test_kip_inch();
	test_torsional_shaft();
	test_half_car_body();
	return check_summary("units");
}
