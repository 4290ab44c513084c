/* The number formatter of results.json and the CSVs: every double it writes
 * reads back (strtod) to the same bits, never with more digits than %.17g
 * needs, for random bit patterns and the edge cases of the format.  And
 * vr_format_fixed, the "%.*f" the program gives Cairo: byte for byte what
 * glibc's printf writes, on random bit patterns, coordinates, exact ties
 * and the range's ends. */
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "format.h"

static uint64_t state = 0x9e3779b97f4a7c15u;

static uint64_t next(void) /* splitmix64 */
{
	uint64_t z = (state += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

/* digits before the exponent, leading zeros not counted, nor the trailing
 * zeros that place a whole number's point (12000 has 2) */
static size_t significant(const char *s)
{
	size_t n = 0, zeros = 0;
	bool lead = true, whole = !strpbrk(s, ".e");
	for (; *s && *s != 'e'; s++) {
		if (*s < '0' || *s > '9')
			continue;
		if (*s == '0' && lead)
			continue;
		lead = false;
		n++;
		zeros = *s == '0' ? zeros + 1 : 0;
	}
	return whole ? n - zeros : n;
}

static int bad_round_trip, too_long, shortest, tried;

static void one(double v)
{
	char buf[32];
	size_t len = vr_format_shortest(buf, v);
	double back = strtod(buf, NULL);
	if (len != strlen(buf) || memcmp(&back, &v, sizeof v)) {
		if (bad_round_trip++ < 5)
			fprintf(stderr, "%.17g written as %s reads back as %.17g\n", v, buf, back);
		return;
	}
	if (significant(buf) > 17 && too_long++ < 5)
		fprintf(stderr, "%.17g written with %zu digits: %s\n", v, significant(buf), buf);
	/* the shortest: no %.{p}g with fewer digits reads back (sampled: it is slow) */
	if (tried++ % 8)
		return;
	char g[40];
	int p = 0;
	do
		snprintf(g, sizeof g, "%.*g", ++p, v);
	while (p < 17 && strtod(g, NULL) != v);
	/* glibc's nearest p digits are the shortest that read back, but at a
	 * power of 2, where the gap below is half the gap above, a p - 1 digit
	 * decimal in the wider half can read back while the nearest does not */
	size_t ours = significant(buf);
	bool pow2 = v == ldexp(1, ilogb(v));
	if ((size_t)p == ours) {
		char a[40], b[40]; /* the same digits: ours the nearest too */
		snprintf(a, sizeof a, "%.*e", p - 1, back);
		snprintf(b, sizeof b, "%.*e", p - 1, strtod(g, NULL));
		shortest += !strcmp(a, b);
	} else {
		shortest += ours < (size_t)p && pow2;
	}
}

static int fixed_differ, fixed_tried;

static void fixed(double v, int prec)
{
	char ours[48], glibc[64];
	size_t len = vr_format_fixed(ours, v, prec);
	if (!len)
		return; /* outside the range: glibc's own */
	fixed_tried++;
	int n = snprintf(glibc, sizeof glibc, "%.*f", prec, v);
	if ((size_t)n != len || strcmp(ours, glibc)) {
		if (fixed_differ++ < 5)
			fprintf(stderr, "%a with %d digits: %s, printf %s\n", v, prec, ours, glibc);
	}
}

static void test_fixed(void)
{
	static const double ends[] = {
		0, 0.5, 1.5, 2.5, 0.125, 0.0625, 1e-300, 5e-324, 0.1, 841.8898, 9007199254740991.0};
	for (size_t i = 0; i < sizeof ends / sizeof ends[0]; i++)
		for (int p = 0; p <= 18; p++) {
			fixed(ends[i], p);
			fixed(-ends[i], p);
		}
	for (int i = 0; i < 1000000; i++) {
		uint64_t r = next();
		int p = i % 3 ? (int)(next() % 19) : 6;
		double v;
		switch (i % 4) {
		case 0: /* any bits */
			memcpy(&v, &r, sizeof v);
			break;
		case 1: /* a PDF's coordinates, in 1/256 of a point (Cairo's fixed point) */
			v = (double)(int64_t)(r % 400000 - 200000) / 256;
			break;
		case 2: /* halves at the last digit: ties to round */
			v = ldexp((double)(r % 4096), -(int)(next() % 20));
			break;
		default: /* any magnitude below 2^53 */
			v = ldexp((double)(r >> 11), (int)(next() % 130) - 120);
		}
		fixed(r & 1 ? -v : v, p);
	}
	char z[48];
	CHECK(vr_format_fixed(z, 0x1p53, 6) == 0 && vr_format_fixed(z, NAN, 6) == 0 && vr_format_fixed(z, 1, 19) == 0,
	      "2^53, NaN and 19 digits are left to printf");
	CHECK(vr_format_fixed(z, -0.0, 2) == 5 && !strcmp(z, "-0.00"), "-0 keeps its sign, as printf's (%s)", z);
	CHECK(vr_format_fixed(z, 2.5, 0) == 1 && !strcmp(z, "2"), "2.5 rounds to even: 2 (%s)", z);
	CHECK(fixed_differ == 0 && fixed_tried > 800000, "%d of %d fixed-point numbers differ from printf's",
	      fixed_differ, fixed_tried);
}

/* vr_format_round_digits against strtod of printf's "%.{sig}g". */
static void test_round_digits(void)
{
	int differ = 0, n = 0;
	for (int i = 0; i < 1000000; i++, n++) {
		uint64_t r = next();
		int sig = i % 8 ? 1 + (int)(next() % 15) : 15;
		double v;
		switch (i % 5) {
		case 0: /* any bits */
			memcpy(&v, &r, sizeof v);
			break;
		case 1: /* a speed grid in rpm, back from rad/s */
			v = (double)(r % 200001) * 0.5 * (2 * M_PI / 60) * 60 / (2 * M_PI);
			break;
		case 2: /* sample times */
			v = 2.5 * (double)(r % 40000) / 39999;
			break;
		case 3: /* ties at the digit after the last kept */
			v = ldexp((double)(2 * (r % 5000) + 1), -(int)(next() % 12));
			sig = 1 + (int)(next() % 4);
			break;
		default: /* any magnitude, and 16 or 17 digits, printf's */
			v = ldexp((double)(r >> 11), (int)(next() % 2000) - 1000);
			sig = 1 + (int)(next() % 17);
		}
		char g[40];
		snprintf(g, sizeof g, "%.*g", sig, v);
		double want = strtod(g, NULL), got = vr_format_round_digits(v, sig);
		if (memcmp(&want, &got, sizeof got) && !(isnan(want) && isnan(got)) && differ++ < 5)
			fprintf(stderr, "%a to %d digits: %.17g, printf's %.17g\n", v, sig, got, want);
	}
	CHECK(differ == 0, "%d of %d roundings to sig digits differ from printf's", differ, n);
	CHECK(vr_format_round_digits(12000.000000000002, 15) == 12000, "12000.000000000002 is 12000 to 15 digits");
	CHECK(vr_format_round_digits(0.125, 2) == 0.12 && vr_format_round_digits(0.375, 2) == 0.38,
	      "a tie rounds to even, as printf's: 0.125 to 0.12, 0.375 to 0.38");
}

int main(void)
{
	test_fixed();
	test_round_digits();
	const double edge[] = {0.05,
			       0.1,
			       0.3,
			       1,
			       2,
			       10,
			       100,
			       1e5,
			       1e16,
			       1e17,
			       1e21,
			       1e22,
			       1e23,
			       123456789012345678.0,
			       5e-324,
			       1e-323,
			       DBL_MIN,
			       DBL_MIN * (1 - DBL_EPSILON),
			       DBL_MAX,
			       DBL_EPSILON,
			       1.0 / 3,
			       2.0 / 3,
			       M_PI,
			       9007199254740993.0,
			       4.35,
			       0.000123,
			       0.00001,
			       41.869393,
			       63.245553,
			       6.67e-5,
			       1750.0 * 2 * M_PI / 60,
			       1e-310,
			       2.2250738585072009e-308,
			       1.7976931348623157e308};
	for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
		one(edge[i]);
		one(-edge[i]);
	}
	for (int e = -1074; e <= 1023; e++) /* every power of two: the asymmetric boundary */
		one(ldexp(1, e));
	int n = 2000000;
	for (int i = 0; i < n; i++) {
		uint64_t bits = next();
		double v;
		memcpy(&v, &bits, sizeof v);
		if (!isfinite(v))
			continue;
		one(v);
	}
	for (int i = 0; i < n / 4; i++) /* engineering magnitudes */
		one(((double)(next() >> 11) / 9007199254740992.0 - 0.5) * pow(10, (double)(int)(next() % 24) - 12));
	char z[32];
	vr_format_shortest(z, 0);
	CHECK(!strcmp(z, "0"), "zero is 0 (%s)", z);
	vr_format_shortest(z, 0.05);
	CHECK(!strcmp(z, "0.05"), "0.05 is 0.05 (%s)", z);
	vr_format_shortest(z, 1.25e-7);
	CHECK(!strcmp(z, "1.25e-07"), "1.25e-7 is 1.25e-07 (%s)", z);
	vr_format_shortest(z, 20e5);
	CHECK(!strcmp(z, "2000000"), "20e5 is 2000000 (%s)", z);
	/* the exponent as printf's "e%+03d": a sign, at least two digits */
	static const double ev[] = {1e20, -4.5e-300, 5e-324, 1.7976931348623157e308, 1e-6};
	static const char *const es[] = {"1e+20", "-4.5e-300", "5e-324", "1.7976931348623157e+308", "1e-06"};
	for (size_t i = 0; i < sizeof ev / sizeof ev[0]; i++) {
		vr_format_shortest(z, ev[i]);
		CHECK(!strcmp(z, es[i]), "%.17g is %s (%s)", ev[i], es[i], z);
	}
	CHECK(bad_round_trip == 0, "every number reads back to the same double (%d did not)", bad_round_trip);
	CHECK(too_long == 0, "never more than 17 significant digits (%d had more)", too_long);
	int sampled = (tried + 7) / 8;
	CHECK(shortest == sampled, "the shortest and nearest form in %d of %d sampled cases", shortest, sampled);
	return check_summary("export-numbers");
}
