/* export — a tiny JSON writer that refuses non-finite numbers, and the CSV. */
#include "export.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "case.h"
#include "modal.h"
#include "model.h"
#include "measures.h"
#include "reference.h"

#define VR_VERSION_JSON 1

/* ---- numbers ----------------------------------------------------------
 * glibc's printf("%.17g") costs about half a microsecond a number: more than
 * the eigen-solve once a model's CSVs hold 10^7 of them.  Grisu2 (Loitsch,
 * "Printing floating-point numbers quickly and accurately", PLDI 2010) gives
 * digits that always read back to the same double, almost always the
 * shortest such, in integer arithmetic against a table of 10^k; no C library
 * on Debian provides it. */

struct diyfp {
	uint64_t f;
	int e;
};

/* 10^k for k = -348, -340, ..., 340: 64-bit normalised significand and
 * binary exponent, rounded to nearest (computed exactly with rationals) */
static const struct diyfp cached_pow10[87] = {
	{0xfa8fd5a0081c0288ull, -1220}, /* 10^-348 */
	{0xbaaee17fa23ebf76ull, -1193}, /* 10^-340 */
	{0x8b16fb203055ac76ull, -1166}, /* 10^-332 */
	{0xcf42894a5dce35eaull, -1140}, /* 10^-324 */
	{0x9a6bb0aa55653b2dull, -1113}, /* 10^-316 */
	{0xe61acf033d1a45dfull, -1087}, /* 10^-308 */
	{0xab70fe17c79ac6caull, -1060}, /* 10^-300 */
	{0xff77b1fcbebcdc4full, -1034}, /* 10^-292 */
	{0xbe5691ef416bd60cull, -1007}, /* 10^-284 */
	{0x8dd01fad907ffc3cull, -980}, /* 10^-276 */
	{0xd3515c2831559a83ull, -954}, /* 10^-268 */
	{0x9d71ac8fada6c9b5ull, -927}, /* 10^-260 */
	{0xea9c227723ee8bcbull, -901}, /* 10^-252 */
	{0xaecc49914078536dull, -874}, /* 10^-244 */
	{0x823c12795db6ce57ull, -847}, /* 10^-236 */
	{0xc21094364dfb5637ull, -821}, /* 10^-228 */
	{0x9096ea6f3848984full, -794}, /* 10^-220 */
	{0xd77485cb25823ac7ull, -768}, /* 10^-212 */
	{0xa086cfcd97bf97f4ull, -741}, /* 10^-204 */
	{0xef340a98172aace5ull, -715}, /* 10^-196 */
	{0xb23867fb2a35b28eull, -688}, /* 10^-188 */
	{0x84c8d4dfd2c63f3bull, -661}, /* 10^-180 */
	{0xc5dd44271ad3cdbaull, -635}, /* 10^-172 */
	{0x936b9fcebb25c996ull, -608}, /* 10^-164 */
	{0xdbac6c247d62a584ull, -582}, /* 10^-156 */
	{0xa3ab66580d5fdaf6ull, -555}, /* 10^-148 */
	{0xf3e2f893dec3f126ull, -529}, /* 10^-140 */
	{0xb5b5ada8aaff80b8ull, -502}, /* 10^-132 */
	{0x87625f056c7c4a8bull, -475}, /* 10^-124 */
	{0xc9bcff6034c13053ull, -449}, /* 10^-116 */
	{0x964e858c91ba2655ull, -422}, /* 10^-108 */
	{0xdff9772470297ebdull, -396}, /* 10^-100 */
	{0xa6dfbd9fb8e5b88full, -369}, /* 10^-92 */
	{0xf8a95fcf88747d94ull, -343}, /* 10^-84 */
	{0xb94470938fa89bcfull, -316}, /* 10^-76 */
	{0x8a08f0f8bf0f156bull, -289}, /* 10^-68 */
	{0xcdb02555653131b6ull, -263}, /* 10^-60 */
	{0x993fe2c6d07b7facull, -236}, /* 10^-52 */
	{0xe45c10c42a2b3b06ull, -210}, /* 10^-44 */
	{0xaa242499697392d3ull, -183}, /* 10^-36 */
	{0xfd87b5f28300ca0eull, -157}, /* 10^-28 */
	{0xbce5086492111aebull, -130}, /* 10^-20 */
	{0x8cbccc096f5088ccull, -103}, /* 10^-12 */
	{0xd1b71758e219652cull, -77}, /* 10^-4 */
	{0x9c40000000000000ull, -50}, /* 10^4 */
	{0xe8d4a51000000000ull, -24}, /* 10^12 */
	{0xad78ebc5ac620000ull, 3}, /* 10^20 */
	{0x813f3978f8940984ull, 30}, /* 10^28 */
	{0xc097ce7bc90715b3ull, 56}, /* 10^36 */
	{0x8f7e32ce7bea5c70ull, 83}, /* 10^44 */
	{0xd5d238a4abe98068ull, 109}, /* 10^52 */
	{0x9f4f2726179a2245ull, 136}, /* 10^60 */
	{0xed63a231d4c4fb27ull, 162}, /* 10^68 */
	{0xb0de65388cc8ada8ull, 189}, /* 10^76 */
	{0x83c7088e1aab65dbull, 216}, /* 10^84 */
	{0xc45d1df942711d9aull, 242}, /* 10^92 */
	{0x924d692ca61be758ull, 269}, /* 10^100 */
	{0xda01ee641a708deaull, 295}, /* 10^108 */
	{0xa26da3999aef774aull, 322}, /* 10^116 */
	{0xf209787bb47d6b85ull, 348}, /* 10^124 */
	{0xb454e4a179dd1877ull, 375}, /* 10^132 */
	{0x865b86925b9bc5c2ull, 402}, /* 10^140 */
	{0xc83553c5c8965d3dull, 428}, /* 10^148 */
	{0x952ab45cfa97a0b3ull, 455}, /* 10^156 */
	{0xde469fbd99a05fe3ull, 481}, /* 10^164 */
	{0xa59bc234db398c25ull, 508}, /* 10^172 */
	{0xf6c69a72a3989f5cull, 534}, /* 10^180 */
	{0xb7dcbf5354e9beceull, 561}, /* 10^188 */
	{0x88fcf317f22241e2ull, 588}, /* 10^196 */
	{0xcc20ce9bd35c78a5ull, 614}, /* 10^204 */
	{0x98165af37b2153dfull, 641}, /* 10^212 */
	{0xe2a0b5dc971f303aull, 667}, /* 10^220 */
	{0xa8d9d1535ce3b396ull, 694}, /* 10^228 */
	{0xfb9b7cd9a4a7443cull, 720}, /* 10^236 */
	{0xbb764c4ca7a44410ull, 747}, /* 10^244 */
	{0x8bab8eefb6409c1aull, 774}, /* 10^252 */
	{0xd01fef10a657842cull, 800}, /* 10^260 */
	{0x9b10a4e5e9913129ull, 827}, /* 10^268 */
	{0xe7109bfba19c0c9dull, 853}, /* 10^276 */
	{0xac2820d9623bf429ull, 880}, /* 10^284 */
	{0x80444b5e7aa7cf85ull, 907}, /* 10^292 */
	{0xbf21e44003acdd2dull, 933}, /* 10^300 */
	{0x8e679c2f5e44ff8full, 960}, /* 10^308 */
	{0xd433179d9c8cb841ull, 986}, /* 10^316 */
	{0x9e19db92b4e31ba9ull, 1013}, /* 10^324 */
	{0xeb96bf6ebadf77d9ull, 1039}, /* 10^332 */
	{0xaf87023b9bf0ee6bull, 1066}, /* 10^340 */
};

static struct diyfp diy_mul(struct diyfp a, struct diyfp b)
{
	/* the upper 64 bits of the 128-bit product, rounded, from 32-bit halves */
	const uint64_t m32 = 0xffffffffu;
	uint64_t ah = a.f >> 32, al = a.f & m32, bh = b.f >> 32, bl = b.f & m32;
	uint64_t hh = ah * bh, lh = al * bh, hl = ah * bl, ll = al * bl;
	uint64_t mid = (ll >> 32) + (hl & m32) + (lh & m32) + (1ull << 31);
	return (struct diyfp){hh + (hl >> 32) + (lh >> 32) + (mid >> 32), a.e + b.e + 64};
}

static struct diyfp diy_normalize(struct diyfp x)
{
	int s = __builtin_clzll(x.f);
	return (struct diyfp){x.f << s, x.e - s};
}

static void grisu_round(char *buf, int len, uint64_t delta, uint64_t rest, uint64_t ten_kappa, uint64_t wp_w)
{
	while (rest < wp_w && delta - rest >= ten_kappa &&
	       (rest + ten_kappa < wp_w || wp_w - rest > rest + ten_kappa - wp_w)) {
		buf[len - 1]--;
		rest += ten_kappa;
	}
}

/* The digits of v > 0 (finite) into buf, v = digits x 10^*K; returns their count. */
static int grisu2(double v, char *buf, int *K)
{
	static const uint64_t pow10[20] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull,
					   100000000ull, 1000000000ull, 10000000000ull, 100000000000ull,
					   1000000000000ull, 10000000000000ull, 100000000000000ull,
					   1000000000000000ull, 10000000000000000ull, 100000000000000000ull,
					   1000000000000000000ull, 10000000000000000000ull};
	uint64_t bits;
	memcpy(&bits, &v, sizeof bits);
	uint64_t frac = bits & ((1ull << 52) - 1);
	int bexp = (int)(bits >> 52 & 0x7ff);
	struct diyfp w = bexp ? (struct diyfp){frac | 1ull << 52, bexp - 1075} : (struct diyfp){frac, -1074};
	/* the boundaries halfway to the neighbouring doubles */
	struct diyfp plus = diy_normalize((struct diyfp){(w.f << 1) + 1, w.e - 1});
	struct diyfp minus = w.f == 1ull << 52 && bexp > 1 ? (struct diyfp){(w.f << 2) - 1, w.e - 2}
							   : (struct diyfp){(w.f << 1) - 1, w.e - 1};
	minus.f <<= minus.e - plus.e;
	minus.e = plus.e;
	/* a cached power bringing the exponent into [-60, -32] */
	double dk = (-61 - plus.e) * 0.30102999566398114 + 347;
	int k = (int)dk;
	if (dk - k > 0)
		k++;
	unsigned index = (unsigned)((k >> 3) + 1);
	*K = -(-348 + (int)index * 8);
	struct diyfp c = cached_pow10[index];
	struct diyfp W = diy_mul(diy_normalize(w), c), Wp = diy_mul(plus, c), Wm = diy_mul(minus, c);
	Wm.f++;
	Wp.f--;
	uint64_t delta = Wp.f - Wm.f, wp_w = Wp.f - W.f;
	int shift = -Wp.e;
	uint64_t one = 1ull << shift;
	uint32_t p1 = (uint32_t)(Wp.f >> shift);
	uint64_t p2 = Wp.f & (one - 1);
	int kappa = 10, len = 0;
	while (kappa > 0 && pow10[kappa - 1] > p1)
		kappa--;
	while (kappa > 0) {
		uint32_t d = (uint32_t)(p1 / pow10[kappa - 1]);
		p1 %= (uint32_t)pow10[kappa - 1];
		if (d || len)
			buf[len++] = (char)('0' + d);
		kappa--;
		uint64_t rest = ((uint64_t)p1 << shift) + p2;
		if (rest <= delta) {
			*K += kappa;
			grisu_round(buf, len, delta, rest, pow10[kappa] << shift, wp_w);
			return len;
		}
	}
	for (;;) {
		p2 *= 10;
		delta *= 10;
		char d = (char)(p2 >> shift);
		if (d || len)
			buf[len++] = (char)('0' + d);
		p2 &= one - 1;
		kappa--;
		if (p2 < delta) {
			*K += kappa;
			grisu_round(buf, len, delta, p2, one, -kappa < 20 ? wp_w * pow10[-kappa] : 0);
			return len;
		}
	}
}

size_t vr_export_number(char *out, double v)
{
	char *o = out, digits[24];
	if (!isfinite(v))
		return (size_t)snprintf(out, 32, "%g", v); /* never written: the caller flags it */
	if (v == 0) {
		const char *z = signbit(v) ? "-0" : "0";
		memcpy(out, z, strlen(z) + 1);
		return strlen(z);
	}
	if (v < 0) {
		*o++ = '-';
		v = -v;
	}
	int K, len = grisu2(v, digits, &K), point = len + K; /* value = 0.digits x 10^point */
	if (point > 0 && point <= 17) { /* 1234.5, 12000 */
		for (int i = 0; i < point; i++)
			*o++ = i < len ? digits[i] : '0';
		if (len > point) {
			*o++ = '.';
			for (int i = point; i < len; i++)
				*o++ = digits[i];
		}
	} else if (point <= 0 && point > -5) { /* 0.00123 */
		*o++ = '0';
		*o++ = '.';
		for (int i = point; i < 0; i++)
			*o++ = '0';
		for (int i = 0; i < len; i++)
			*o++ = digits[i];
	} else { /* 1.2345e-07, 1e+20 */
		*o++ = digits[0];
		if (len > 1) {
			*o++ = '.';
			for (int i = 1; i < len; i++)
				*o++ = digits[i];
		}
		o += sprintf(o, "e%+03d", point - 1);
	}
	*o = 0;
	return (size_t)(o - out);
}

struct jw {
	FILE *f;
	int depth;
	bool first[16];      /* no comma needed before the next member at depth */
	const char *bad;     /* key of the first non-finite number */
};

static void indent(struct jw *w)
{
	fputc('\n', w->f);
	for (int i = 0; i < w->depth; i++)
		fputs("  ", w->f);
}

static void str(FILE *f, const char *s)
{
	fputc('"', f);
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		if (*p == '"' || *p == '\\')
			fprintf(f, "\\%c", *p);
		else if (*p < 0x20)
			fprintf(f, "\\u%04x", *p);
		else
			fputc(*p, f);
	}
	fputc('"', f);
}

/* Start a member (key may be NULL inside arrays). */
static void member(struct jw *w, const char *key, bool newline)
{
	if (!w->first[w->depth])
		fputc(',', w->f);
	w->first[w->depth] = false;
	if (newline)
		indent(w);
	else if (!w->first[w->depth])
		fputc(' ', w->f);
	if (key) {
		str(w->f, key);
		fputs(": ", w->f);
	}
}

static void open_(struct jw *w, const char *key, char c)
{
	if (w->depth > 0)
		member(w, key, true);
	fputc(c, w->f);
	w->depth++;
	w->first[w->depth] = true;
}

static void close_(struct jw *w, char c, bool newline)
{
	w->depth--;
	if (newline)
		indent(w);
	fputc(c, w->f);
}

static void num_raw(struct jw *w, const char *key, double v)
{
	if (!isfinite(v)) {
		if (!w->bad)
			w->bad = key ? key : "(array entry)";
		fputs("null", w->f);
		return;
	}
	if (v == 0)
		v = 0; /* no "-0" */
	char buf[32];
	fwrite(buf, 1, vr_export_number(buf, v), w->f);
}

static void num(struct jw *w, const char *key, double v)
{
	member(w, key, true);
	num_raw(w, key, v);
}

static void integer(struct jw *w, const char *key, size_t v)
{
	member(w, key, true);
	fprintf(w->f, "%zu", v);
}

static void text(struct jw *w, const char *key, const char *s)
{
	member(w, key, true);
	if (s)
		str(w->f, s);
	else
		fputs("null", w->f);
}

/* A flat array on one line (x[i*stride]). */
static void nums(struct jw *w, const char *key, const double *x, size_t n, size_t stride)
{
	member(w, key, true);
	fputc('[', w->f);
	for (size_t i = 0; i < n; i++) {
		if (i)
			fputs(", ", w->f);
		num_raw(w, key, x[i * stride]);
	}
	fputc(']', w->f);
}

static void strs(struct jw *w, const char *key, char *const *s, size_t n)
{
	member(w, key, true);
	fputc('[', w->f);
	for (size_t i = 0; i < n; i++) {
		if (i)
			fputs(", ", w->f);
		str(w->f, s[i]);
	}
	fputc(']', w->f);
}

/* The DOFs a sweep's arrays hold (by name); beyond the memory budget only
 * the largest responders are held, and the CSV has the others. */
static void held(struct jw *w, const struct vr_case *c, const size_t *keep, size_t nkeep, const char *csv)
{
	member(w, "dofs", true);
	fputc('[', w->f);
	for (size_t i = 0; i < nkeep; i++) {
		if (i)
			fputs(", ", w->f);
		str(w->f, c->names[keep[i]]);
	}
	fputc(']', w->f);
	member(w, "all_dofs", true);
	if (nkeep < c->n)
		str(w->f, csv);
	else
		fputs("null", w->f);
}

enum vr_status vr_export_json(struct vr_out *o, const struct vr_results *r, struct vr_diag *d)
{
	const struct vr_case *c = r->c;
	const struct vr_modal *m = r->modes;
	const struct vr_harmonic *h = r->h;
	size_t n = c->n;
	FILE *f;
	enum vr_status s = vr_out_open(o, "results.json", &f, d);
	if (s)
		return s;
	struct jw w = {.f = f};
	open_(&w, NULL, '{');
	text(&w, "format", "vibreport-results");
	integer(&w, "version", VR_VERSION_JSON);
	text(&w, "title", c->title);
	text(&w, "case", c->path);
	integer(&w, "dof", n);
	strs(&w, "names", c->names, n);
	strs(&w, "labels", c->labels, n);

	integer(&w, "modes", m->count);
	open_(&w, "natural_frequencies", '{');
	nums(&w, "rad_s", m->omega, m->count, 1);
	member(&w, "hz", true);
	fputc('[', f);
	for (size_t k = 0; k < m->count; k++) {
		if (k)
			fputs(", ", f);
		num_raw(&w, "hz", m->omega[k] / (2 * M_PI));
	}
	fputc(']', f);
	close_(&w, '}', true);
	integer(&w, "rigid_body_modes", m->rigid);
	member(&w, "degenerate_groups", true);
	fputc('[', f);
	bool firstg = true;
	for (size_t k = 0; k < m->count; k++) {
		size_t g = vr_modal_group_size(m, k);
		if (g < 2)
			continue;
		fputs(firstg ? "[" : ", [", f);
		firstg = false;
		for (size_t j = 0; j < g; j++)
			fprintf(f, "%s%zu", j ? ", " : "", k + j + 1);
		fputc(']', f);
	}
	fputc(']', f);
	open_(&w, "mode_shapes", '[');
	for (size_t k = 0; k < m->count; k++)
		nums(&w, NULL, m->phi + k * n, n, 1);
	close_(&w, ']', true);

	open_(&w, "excitation", '{');
	num(&w, "omega_rad_s", h->omega);
	num(&w, "frequency_hz", h->omega / (2 * M_PI));
	num(&w, "speed_rpm", h->omega * 60 / (2 * M_PI));
	nums(&w, "force_amplitude", c->force_amp, n, 1);
	nums(&w, "force_phase_rad", c->force_phase, n, 1);
	close_(&w, '}', true);

	open_(&w, "modal", '{');
	nums(&w, "damping_ratio", c->zeta, m->count, 1);
	nums(&w, "force", h->modal_force, m->count, 1);
	nums(&w, "force_phase_rad", h->modal_force_phase, m->count, 1);
	nums(&w, "amplitude", h->modal_amp, m->count, 1);
	nums(&w, "phase_rad", h->modal_phase, m->count, 1);
	close_(&w, '}', true);

	open_(&w, "response", '{');
	text(&w, "method", h->direct ? "direct" : "modal");
	nums(&w, "amplitude", h->amp, n, 1);
	nums(&w, "phase_rad", h->phase, n, 1);
	text(&w, "largest", c->names[h->largest]);
	num(&w, "modal_superposition_difference", h->modal_difference);
	num(&w, "residual", h->residual);
	member(&w, "physical_damping", true);
	fputs(r->model->physical_damping ? "true" : "false", f);
	close_(&w, '}', true);

	open_(&w, "damping_check", '{');
	member(&w, "proportional", true);
	fputs(!r->model->physical_damping || r->caughey < 1e-8 ? "true" : "false", f);
	num(&w, "caughey_residual", r->caughey);
	num(&w, "modal_superposition_difference", h->modal_difference);
	close_(&w, '}', true);
	const struct vr_sweep *sweeps[2] = {r->frf, r->speed};
	for (int k = 0; k < 2; k++) {
		const struct vr_sweep *sw = sweeps[k];
		if (!sw)
			continue;
		open_(&w, k ? "speed_sweep" : "frequency_response", '{');
		member(&w, k ? "speed_rpm" : "frequency_hz", true);
		fputc('[', f);
		for (size_t p = 0; p < sw->npts; p++) {
			if (p)
				fputs(", ", f);
			num_raw(&w, "sweep", sw->omega[p] * (k ? 60 : 1) / (2 * M_PI));
		}
		fputc(']', f);
		text(&w, "method", sw->direct ? "direct" : "modal");
		held(&w, c, sw->keep, sw->nkeep, k ? "speed-sweep.csv" : "frequency-response.csv");
		open_(&w, "amplitude", '[');
		for (size_t p = 0; p < sw->npts; p++)
			nums(&w, NULL, sw->amp + p * sw->nkeep, sw->nkeep, 1);
		close_(&w, ']', true);
		open_(&w, "phase_rad", '[');
		for (size_t p = 0; p < sw->npts; p++)
			nums(&w, NULL, sw->phase + p * sw->nkeep, sw->nkeep, 1);
		close_(&w, ']', true);
		num(&w, "modal_superposition_difference", sw->modal_difference);
		num(&w, "residual", sw->residual);
		if (k) {
			num(&w, "separation_margin", c->sweep_margin);
			member(&w, "critical_speeds_rpm", true);
			fputc('[', f);
			for (size_t kk = m->rigid; kk < m->count; kk++)
			{
				char buf[32];
				vr_export_number(buf, m->omega[kk] * 60 / (2 * M_PI));
				fprintf(f, "%s%s", kk > m->rigid ? ", " : "", buf);
			}
			fputc(']', f);
		}
		close_(&w, '}', true);
	}
	if (r->transient) {
		const struct vr_transient *tr = r->transient;
		open_(&w, "transient", '{');
		text(&w, "method", tr->exact ? "exact modal" : "newmark");
		num(&w, "duration_s", tr->duration);
		integer(&w, "samples", tr->samples);
		nums(&w, "peak", tr->peak, n, 1);
		nums(&w, "settling_time_s", tr->settle, n, 1);
		close_(&w, '}', true);
	}
	if (r->measures) {
		const struct vr_measures *ms = r->measures;
		open_(&w, "measures", '{');
		text(&w, "target", c->names[ms->target]);
		open_(&w, "sensitivity", '[');
		for (size_t i = 0; i < ms->nsens; i++) {
			open_(&w, NULL, '{');
			text(&w, "parameter", ms->sens[i].name);
			text(&w, "unit", ms->sens[i].unit);
			num(&w, "value", ms->sens[i].value);
			num(&w, "d_amplitude_d_parameter", ms->sens[i].dA_dp);
			num(&w, "normalized", ms->sens[i].normalized);
			close_(&w, '}', true);
		}
		close_(&w, ']', true);
		open_(&w, "changes", '[');
		for (size_t i = 0; i < ms->nmeas; i++) {
			open_(&w, NULL, '{');
			text(&w, "change", ms->meas[i].what);
			nums(&w, "amplitude", ms->meas[i].amp, n, 1);
			num(&w, "target_change", ms->meas[i].target_change);
			num(&w, "worst_other_change", ms->meas[i].worst_other);
			if (ms->meas[i].absorber_amp > 0)
				num(&w, "absorber_amplitude", ms->meas[i].absorber_amp);
			close_(&w, '}', true);
		}
		close_(&w, ']', true);
		open_(&w, "absorber", '{');
		num(&w, "mass_kg", ms->tva_mass);
		num(&w, "stiffness_n_m", ms->tva_k);
		num(&w, "damping_n_s_m", ms->tva_c);
		close_(&w, '}', true);
		close_(&w, '}', true);
	}
	if (r->ref) {
		const struct vr_ref_result *rr = r->ref;
		open_(&w, "reference", '[');
		for (size_t i = 0; i < rr->nrows; i++) {
			const struct vr_ref_row *v = &rr->rows[i];
			open_(&w, NULL, '{');
			text(&w, "quantity", vr_quantity_name(v->quantity));
			if (v->group) {
				member(&w, "modes", true);
				fprintf(f, "[%zu, %zu]", v->first + 1, v->last + 1);
				text(&w, "invariant", v->quantity == VR_Q_MODE_SHAPE ? "sqrt(sum phi^2) over the group"
										     : "sqrt(sum of squares) over the group");
			}
			if (v->has_mode)
				integer(&w, "mode", v->mode + 1);
			if (v->has_dof)
				text(&w, "dof", c->names[v->dof]);
			if (v->has_rc) {
				integer(&w, "row", v->row + 1);
				integer(&w, "col", v->col + 1);
			}
			num(&w, "expected", v->expected);
			num(&w, "computed", v->computed);
			if (v->status == VR_REF_NOT_COMPARABLE)
				text(&w, "relative_error", NULL);
			else
				num(&w, "relative_error", v->rel_error);
			num(&w, "tolerance", v->tolerance);
			text(&w, "status", v->status == VR_REF_NOT_COMPARABLE ? "not_comparable" : vr_ref_status_name(v->status));
			text(&w, "note", v->note);
			close_(&w, '}', true);
		}
		close_(&w, ']', true);
		open_(&w, "reference_summary", '{');
		text(&w, "source", c->ref.source);
		integer(&w, "ok", rr->count[VR_REF_OK]);
		integer(&w, "mismatch", rr->count[VR_REF_MISMATCH]);
		integer(&w, "not_comparable", rr->count[VR_REF_NOT_COMPARABLE]);
		close_(&w, '}', true);
	}

	open_(&w, "checks", '{');
	num(&w, "orthonormality", m->orthonormality);
	num(&w, "eigen_residual", m->residual);
	integer(&w, "checked_modes", m->checked);
	num(&w, "symmetry", r->model->symmetry);
	close_(&w, '}', true);
	close_(&w, '}', true);
	fputc('\n', f);
	s = vr_out_close(o, f, d);
	if (!s && w.bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "results.json: non-finite value in '%s' (expected finite results; "
			    "this is a bug)",
			    w.bad);
	return s;
}

/* One CSV row: x, then the n values of v, then those of w (when given).
 * Returns false when a value is not finite (it is written, and flagged). */
static bool csv_row(FILE *f, double x, const double *v, const double *w, size_t n)
{
	char buf[4096];
	size_t len = vr_export_number(buf, x);
	bool finite = isfinite(x);
	for (int part = 0; part < 2; part++) {
		const double *a = part ? w : v;
		for (size_t j = 0; a && j < n; j++) {
			if (len > sizeof buf - 40) {
				fwrite(buf, 1, len, f);
				len = 0;
			}
			finite &= isfinite(a[j]) != 0;
			buf[len++] = ',';
			len += vr_export_number(buf + len, a[j]);
		}
	}
	buf[len++] = '\n';
	fwrite(buf, 1, len, f);
	return finite;
}

enum vr_status vr_export_csv(struct vr_out *o, const struct vr_results *r, struct vr_diag *d)
{
	const struct vr_case *c = r->c;
	size_t n = c->n;
	double x[VR_MAX_DOF];
	FILE *f;
	enum vr_status s = vr_out_open(o, "time-response.csv", &f, d);
	if (s)
		return s;
	fputs("t", f);
	for (size_t j = 0; j < n; j++)
		fprintf(f, ",%s", c->names[j]);
	fputc('\n', f);
	bool bad = false;
	for (size_t k = 0; k < c->samples; k++) {
		double t = c->t_start + (c->t_end - c->t_start) * (double)k / (double)(c->samples - 1);
		vr_harmonic_at(r->h, t, x);
		bad |= !csv_row(f, t, x, NULL, n);
	}
	s = vr_out_close(o, f, d);
	if (!s && bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "time-response.csv: non-finite sample (expected finite results; this is "
			    "a bug)");
	return s;
}

struct vr_export_rows {
	FILE *f;
	const char *name;
	char path[4096];
	size_t n;
	double xscale;
	bool lags, bad;
};

enum vr_status vr_export_rows_open(struct vr_out *o, const char *name, const char *xhead, double xscale,
				   const struct vr_case *c, bool lags, struct vr_export_rows **out, struct vr_diag *d)
{
	struct vr_export_rows *r = calloc(1, sizeof *r);
	*out = NULL;
	if (!r)
		return vr_fail(d, VR_E_NOMEM, NULL, 0, 0, "out of memory");
	enum vr_status s = vr_out_open(o, name, &r->f, d);
	if (s) {
		free(r);
		return s;
	}
	*r = (struct vr_export_rows){.f = r->f, .name = name, .n = c->n, .xscale = xscale, .lags = lags};
	snprintf(r->path, sizeof r->path, "%s/%s", vr_out_dir(o), name);
	fputs(xhead, r->f);
	for (size_t j = 0; j < c->n; j++)
		fprintf(r->f, ",%s", c->names[j]);
	for (size_t j = 0; lags && j < c->n; j++)
		fprintf(r->f, ",lag_%s", c->names[j]);
	fputc('\n', r->f);
	*out = r;
	return VR_OK;
}

enum vr_status vr_export_row(void *ctx, double x, const double *v, const double *w, struct vr_diag *d)
{
	struct vr_export_rows *r = ctx;
	r->bad |= !csv_row(r->f, x * r->xscale, v, r->lags ? w : NULL, r->n);
	/* a full disk shows up here rather than after hours of computing */
	if (ferror(r->f))
		return vr_fail(d, VR_E_IO, r->path, 0, 0, "write failed: %s (expected room on the disk)", strerror(errno));
	return VR_OK;
}

void vr_export_rows_discard(struct vr_out *o, struct vr_export_rows *r)
{
	if (r)
		vr_out_discard(o, r->f);
	free(r);
}

enum vr_status vr_export_rows_close(struct vr_out *o, struct vr_export_rows *r, struct vr_diag *d)
{
	if (!r)
		return VR_OK;
	enum vr_status s = vr_out_close(o, r->f, d);
	if (!s && r->bad)
		s = vr_fail(d, VR_E_INTERNAL, NULL, 0, 0,
			    "%s: non-finite value (expected finite results; this is a bug)", r->name);
	free(r);
	return s;
}
